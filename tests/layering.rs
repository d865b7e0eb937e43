//! The rooms of `src/` and which may name which (docs/architecture.md): the core (`fmu`) names
//! no standard and no model, FMI 2.0 (`fmi2`) and FMI 3.0 (`fmi3`) do not name each other (nor
//! any model), and a model (`plant`, `controller`, `guidance`) names the core only, never a
//! standard. Only `lib.rs`, the composition root, names both. The check reads every `crate::`,
//! `$crate::` and `super::` path of the code (comments and string literals left out).
use std::path::{Path, PathBuf};

/// The standards, beside the core.
const STANDARDS: &[&str] = &["fmi2", "fmi3"];
/// The models, which plug into the core.
const MODELS: &[&str] = &["plant", "controller", "guidance"];

/// What a room of `src/` may not name.
fn forbidden(room: &str) -> Vec<&'static str> {
    let mut out = Vec::new();
    match room {
        "fmu" => {
            out.extend(STANDARDS);
            out.extend(MODELS);
            out.push("harness");
        }
        "fmi2" => {
            out.push("fmi3");
            out.extend(MODELS);
        }
        "fmi3" => {
            out.push("fmi2");
            out.extend(MODELS);
        }
        r if MODELS.contains(&r) => out.extend(STANDARDS),
        _ => {}
    }
    // The layer before the split: no facade of it is left.
    out.push("fmi");
    out
}

/// The code of a Rust file without comments and the contents of string and char literals.
fn code_only(src: &str) -> String {
    let b: Vec<char> = src.chars().collect();
    let (mut out, mut i) = (String::with_capacity(b.len()), 0);
    while i < b.len() {
        let c = b[i];
        let next = b.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == '/' && b.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if b[i] == '*' && b.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
            out.push(' ');
        } else if c == 'r'
            && (next == Some('"') || next == Some('#'))
            && !ident_char(b.get(i.wrapping_sub(1)))
        {
            // A raw string r"..." or r#"..."#.
            let mut j = i + 1;
            let mut hashes = 0;
            while b.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if b.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            while j < b.len() {
                if b[j] == '"' && (0..hashes).all(|k| b.get(j + 1 + k) == Some(&'#')) {
                    j += 1 + hashes;
                    break;
                }
                j += 1;
            }
            out.push_str("\"\"");
            i = j;
        } else if c == '"' {
            i += 1;
            while i < b.len() && b[i] != '"' {
                i += if b[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
            out.push_str("\"\"");
        } else if c == '\'' && next == Some('\\') {
            i += 2;
            while i < b.len() && b[i] != '\'' {
                i += 1;
            }
            i += 1;
            out.push_str("' '");
        } else if c == '\'' && b.get(i + 2) == Some(&'\'') {
            i += 3;
            out.push_str("' '");
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

fn ident_char(c: Option<&char>) -> bool {
    c.is_some_and(|c| c.is_alphanumeric() || *c == '_')
}

/// The identifier at the start of `s`.
fn ident(s: &str) -> &str {
    let end = s
        .find(|c: char| !(c.is_alphanumeric() || c == '_'))
        .unwrap_or(s.len());
    &s[..end]
}

/// The top-level rooms a path after `crate::` names: one, or each of a `{a, b::c}` group.
fn rooms_after(rest: &str) -> Vec<String> {
    let rest = rest.trim_start();
    let Some(group) = rest.strip_prefix('{') else {
        return vec![ident(rest).to_string()];
    };
    let (mut depth, mut item, mut out) = (0, String::new(), Vec::new());
    for c in group.chars() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => break,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                out.push(ident(item.trim()).to_string());
                item.clear();
                continue;
            }
            _ => {}
        }
        if depth == 0 {
            item.push(c);
        }
    }
    out.push(ident(item.trim()).to_string());
    out.retain(|s| !s.is_empty());
    out
}

/// Every top-level room that the code of the module `module` (its path below the crate root,
/// e.g. `["fmu", "instance", "snapshot"]`) names, with the line it is named on.
fn named_rooms(module: &[String], code: &str) -> Vec<(String, usize)> {
    let mut out = Vec::new();
    for (n, line) in code.lines().enumerate() {
        let mut at = 0;
        while let Some(k) = line[at..].find("crate::").map(|k| k + at) {
            let before = line[..k].chars().last();
            if !ident_char(before.as_ref()) || before == Some('$') {
                for r in rooms_after(&line[k + "crate::".len()..]) {
                    out.push((r, n + 1));
                }
            }
            at = k + "crate::".len();
        }
        // `super::super::x` from deep enough names the room `x`.
        let mut at = 0;
        while let Some(k) = line[at..].find("super::").map(|k| k + at) {
            if ident_char(line[..k].chars().last().as_ref()) {
                at = k + 1;
                continue;
            }
            let mut rest = &line[k..];
            let mut ups = 0;
            while let Some(r) = rest.strip_prefix("super::") {
                ups += 1;
                rest = r.trim_start();
            }
            // A file's module is `module`; `super` of it is one level up.
            if ups >= module.len() {
                for r in rooms_after(rest) {
                    out.push((r, n + 1));
                }
            }
            at = line.len() - rest.len();
        }
    }
    out
}

/// The module path of a file below `src/` (`fmu/instance/mod.rs` is `fmu::instance`).
fn module_of(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if matches!(parts.last().map(String::as_str), Some("mod" | "lib")) {
        parts.pop();
    }
    parts
}

/// The breaches of the rules in one file, as `file:line: room names x`.
fn breaches(rel: &Path, src: &str) -> Vec<String> {
    let module = module_of(rel);
    let Some(room) = module.first() else {
        return Vec::new(); // lib.rs: the composition root names everything.
    };
    let bad = forbidden(room);
    named_rooms(&module, &code_only(src))
        .into_iter()
        .filter(|(r, _)| bad.contains(&r.as_str()))
        .map(|(r, line)| format!("src/{}:{line}: {room} names {r}", rel.display()))
        .collect()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn each_room_names_only_what_it_may() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    assert!(files.len() > 50, "found {} files under src", files.len());
    let mut all = Vec::new();
    for f in &files {
        let rel = f.strip_prefix(&src).unwrap();
        all.extend(breaches(rel, &std::fs::read_to_string(f).unwrap()));
    }
    assert!(all.is_empty(), "layering breaches:\n{}", all.join("\n"));
    for room in ["fmu", "fmi2", "fmi3"] {
        assert!(
            src.join(room).join("mod.rs").exists(),
            "src/{room} is missing"
        );
    }
    assert!(!src.join("fmi").exists(), "src/fmi is left");
}

#[test]
fn the_check_finds_a_planted_breach_in_every_form() {
    let planted = [
        (
            "fmi3/exports.rs",
            "use crate::fmi2::types::Status;",
            "fmi3 names fmi2",
        ),
        (
            "fmi2/xml.rs",
            "let x = crate::fmi3::xml::f();",
            "fmi2 names fmi3",
        ),
        (
            "fmu/ffi.rs",
            "use crate::{num, fmi2::exports};",
            "fmu names fmi2",
        ),
        (
            "fmu/instance/snapshot.rs",
            "use super::super::super::plant::X;",
            "fmu names plant",
        ),
        (
            "fmu/mod.rs",
            "macro_rules! m { () => { $crate::controller::x() } }",
            "fmu names controller",
        ),
        (
            "plant/fmu.rs",
            "use crate::fmi3::exports;",
            "plant names fmi3",
        ),
        (
            "guidance/fmu.rs",
            "use crate::fmi::params;",
            "guidance names fmi",
        ),
    ];
    for (file, line, what) in planted {
        let found = breaches(Path::new(file), &format!("//! doc\n{line}\n"));
        assert_eq!(found.len(), 1, "{file}: {line}: {found:?}");
        assert!(found[0].ends_with(what), "{found:?}");
        assert!(found[0].starts_with(&format!("src/{file}:2:")), "{found:?}");
    }
    // Neither a comment, a string, an allowed room nor a shallow `super` is a breach.
    let fine = [
        ("fmi3/exports.rs", "// see crate::fmi2::exports"),
        ("fmi3/exports.rs", "let s = \"crate::fmi2\";"),
        ("fmi3/exports.rs", "use crate::fmu::ffi::{self, put};"),
        (
            "fmu/instance/snapshot.rs",
            "use super::super::encoding::decode;",
        ),
        ("plant/fmu.rs", "use crate::{fmu::params, marine};"),
        ("lib.rs", "pub mod fmi2; use crate::fmi3::types;"),
    ];
    for (file, line) in fine {
        assert_eq!(
            breaches(Path::new(file), line),
            Vec::<String>::new(),
            "{file}: {line}"
        );
    }
}
