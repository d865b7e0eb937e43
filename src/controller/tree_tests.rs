//! The imports between the controller's files form a tree (no circle), and the laws see the
//! engine only through [`super::law_api`]. Read from the sources: every `super::name` and
//! `crate::controller::name` path outside comments and the files' test modules, with the
//! names re-exported by `mod.rs` (`use super::{Controller, ..}`) resolved to their files.
use std::collections::{BTreeMap, BTreeSet};

type Graph = BTreeMap<String, BTreeSet<String>>;

/// The module a re-exported name of `mod.rs` comes from (`pub use law::Controller;`).
fn re_exports(mod_rs: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    for line in mod_rs.lines() {
        let Some(rest) = line.strip_prefix("pub use ") else {
            continue;
        };
        let rest = rest.trim_end_matches(';');
        let Some((module, names)) = rest.split_once("::") else {
            continue;
        };
        for name in names.trim_matches(|c| c == '{' || c == '}').split(',') {
            out.insert(name.trim().to_string(), module.to_string());
        }
    }
    out
}

/// The code of a file without its comments and without its test module.
fn code(src: &str) -> String {
    let src = match src.find("#[cfg(test)]\nmod tests") {
        Some(i) => &src[..i],
        None => src,
    };
    src.lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The controller modules a file's code names.
fn deps(code: &str, modules: &BTreeSet<String>, re: &BTreeMap<String, String>) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for prefix in ["super::", "crate::controller::"] {
        for (i, _) in code.match_indices(prefix) {
            // `crate::controller::` also contains `super::`-free text; skip `super::super::`.
            let rest = &code[i + prefix.len()..];
            if rest.starts_with("super::") {
                continue;
            }
            if let Some(inner) = rest.strip_prefix('{') {
                let group = &inner[..inner.find('}').unwrap_or(inner.len())];
                for item in group.split(',') {
                    let item = item.trim();
                    let head = item.split("::").next().unwrap_or("");
                    if modules.contains(head) {
                        out.insert(head.to_string());
                    } else if let Some(m) = re.get(head) {
                        out.insert(m.clone());
                    }
                }
                continue;
            }
            let head: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if modules.contains(&head) {
                out.insert(head);
            } else if let Some(m) = re.get(&head) {
                out.insert(m.clone());
            }
        }
    }
    out
}

fn graph() -> Graph {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/controller");
    let mod_rs = std::fs::read_to_string(dir.join("mod.rs")).unwrap();
    let re = re_exports(&mod_rs);
    // The modules `mod.rs` declares (test files included by `#[path]` belong to their parent).
    let modules: BTreeSet<String> = mod_rs
        .lines()
        .filter_map(|l| {
            l.strip_prefix("pub mod ")
                .or_else(|| l.strip_prefix("mod "))
        })
        .map(|m| m.trim_end_matches(';').to_string())
        .collect();
    assert!(modules.len() > 15, "{modules:?}");
    modules
        .iter()
        .map(|m| {
            let src = std::fs::read_to_string(dir.join(format!("{m}.rs"))).unwrap();
            let mut d = deps(&code(&src), &modules, &re);
            d.remove(m);
            (m.clone(), d)
        })
        .collect()
}

/// A circle of `g` as the path around it, if there is one.
fn circle(g: &Graph) -> Option<Vec<String>> {
    fn visit(g: &Graph, m: &str, path: &mut Vec<String>, done: &mut BTreeSet<String>) -> bool {
        if let Some(i) = path.iter().position(|p| p == m) {
            path.drain(..i);
            path.push(m.to_string());
            return true;
        }
        if done.contains(m) {
            return false;
        }
        path.push(m.to_string());
        for d in g.get(m).into_iter().flatten() {
            if visit(g, d, path, done) {
                return true;
            }
        }
        path.pop();
        done.insert(m.to_string());
        false
    }
    let mut done = BTreeSet::new();
    for m in g.keys() {
        let mut path = Vec::new();
        if visit(g, m, &mut path, &mut done) {
            return Some(path);
        }
    }
    None
}

#[test]
fn the_controllers_imports_form_a_tree() {
    let g = graph();
    assert_eq!(circle(&g), None, "{g:#?}");
    // The laws depend on the leaf, never on the engine or on each other.
    let laws = ["proposed", "r28", "r31"];
    for law in laws {
        let d = &g[law];
        assert!(d.contains("law_api"), "{law}: {d:?}");
        for other in laws.iter().chain(&["law", "fmu", "snapshot"]) {
            assert!(
                !d.contains(*other) || *other == law,
                "{law} depends on {other}"
            );
        }
    }
    for engine_part in ["law", "proposed", "r28", "r31", "fmu", "snapshot"] {
        assert!(
            !g["law_api"].contains(engine_part),
            "law_api on {engine_part}"
        );
    }
    assert!(g["law"].is_superset(&laws.iter().map(|s| s.to_string()).collect()));
}

#[test]
fn the_check_finds_a_circle() {
    // The form the laws had: the engine imports the law, the law the engine's types back.
    let modules: BTreeSet<String> = ["law", "proposed"].map(String::from).into();
    let re = BTreeMap::from([("Controller".to_string(), "law".to_string())]);
    let g: Graph = [
        ("law", "use super::proposed::Proposed;"),
        (
            "proposed",
            "use super::{Controller, law::Eval};\n// super::nothing",
        ),
    ]
    .into_iter()
    .map(|(m, src)| (m.to_string(), deps(&code(src), &modules, &re)))
    .collect();
    assert_eq!(g["proposed"], BTreeSet::from(["law".to_string()]));
    assert!(circle(&g).is_some());
}
