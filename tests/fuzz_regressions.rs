//! The findings of the fuzz campaigns (docs/fuzzing.md), replayed on stable Rust: each saved
//! input in `fuzz/regressions/<target>/` goes through the same harness as the fuzz target
//! (fuzz/src/lib.rs, included here as a module), which panics where an FMU answer breaks what a
//! host may rely on. A replay that panics or does not return in time fails. Also the
//! seed states and the committed corpus of every target replay clean, and every saved finding
//! has its test here.
#[path = "../fuzz/src/lib.rs"]
mod harness;

use harness::Standard;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

/// The time a replay of a saved finding may take. Each of them, answered as a correct FMU
/// answers (refusing the forged state, say), takes milliseconds in the tests' build; the hang
/// found took 6 s of CPU there (over 10 s, libFuzzer's limit, in the sanitized build).
const FINDING_LIMIT: Duration = Duration::from_secs(3);

/// The time a replay of a corpus input may take: an input can legitimately ask for up to 1e6
/// inner steps in a call (the FMU's work limit).
const CORPUS_LIMIT: Duration = Duration::from_secs(20);

fn dir(kind: &str, target: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz")
        .join(kind)
        .join(target)
}

/// Runs the input through the target's harness in a thread: `Err` with the panic message, or
/// with "no answer" where it does not return in time (the thread is then left behind).
fn run(target: &str, data: Vec<u8>, limit: Duration) -> Result<(), String> {
    let (std, f): (Standard, fn(Standard, &[u8])) = match target {
        "fmi2_state" => (Standard::Fmi2, harness::state),
        "fmi3_state" => (Standard::Fmi3, harness::state),
        "fmi2_calls" => (Standard::Fmi2, harness::calls),
        "fmi3_calls" => (Standard::Fmi3, harness::calls),
        "fmi2_params" => (Standard::Fmi2, harness::params),
        "fmi3_params" => (Standard::Fmi3, harness::params),
        _ => panic!("unknown fuzz target {target}"),
    };
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let r = std::panic::catch_unwind(|| f(std, &data)).map_err(|e| {
            e.downcast_ref::<String>()
                .cloned()
                .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "a panic".into())
        });
        let _ = tx.send(r);
    });
    match rx.recv_timeout(limit) {
        Ok(r) => r,
        Err(_) => Err(format!("no answer within {} s (a hang)", limit.as_secs())),
    }
}

/// Replays the saved finding `fuzz/regressions/<target>/<name>`.
fn replay(target: &str, name: &str) {
    let path = dir("regressions", target).join(name);
    let data = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    if let Err(why) = run(target, data, FINDING_LIMIT) {
        panic!("{target}/{name}: {why}");
    }
}

const TARGETS: [&str; 6] = [
    "fmi2_state",
    "fmi3_state",
    "fmi2_calls",
    "fmi3_calls",
    "fmi2_params",
    "fmi3_params",
];

/// Every input of `fuzz/<kind>/<target>/` for every target, sorted.
fn inputs(kind: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for t in TARGETS {
        let Ok(entries) = std::fs::read_dir(dir(kind, t)) else {
            continue;
        };
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            if !name.starts_with('.') && e.path().is_file() {
                out.push((t.to_string(), name));
            }
        }
    }
    out.sort();
    out
}

/// The seed states are real states: the harness takes each, steps it and takes it back
/// (so a change of the state format that forgot the seeds shows here, not as a silently weak
/// corpus), and the harness's own checks do not fire on them.
#[test]
fn seed_states_are_accepted_and_replay_clean() {
    for std in [Standard::Fmi2, Standard::Fmi3] {
        let seeds = harness::state_seeds(std);
        assert_eq!(seeds.len(), 18, "6 phases of 3 models");
        for (name, input) in seeds {
            let target = if std == Standard::Fmi2 {
                "fmi2_state"
            } else {
                "fmi3_state"
            };
            let committed = dir("seeds", target).join(format!("seed-{name}"));
            assert!(
                committed.is_file(),
                "{} is missing: cargo run --example fuzz_seeds",
                committed.display()
            );
            let mut f = harness::Fmu::new(std, harness::model_of(input[0]));
            let framed = f.frame(&input[1..]);
            assert_eq!(
                f.deserialize(&framed, None),
                harness::OK,
                "{target} seed {name} is refused"
            );
            run(target, input, CORPUS_LIMIT)
                .unwrap_or_else(|e| panic!("{target} seed {name}: {e}"));
        }
    }
}

/// A seed state with one byte of its checksum changed is refused (the framing the harness
/// recomputes is the FMU's: otherwise the `state` targets would fuzz only the framing).
#[test]
fn state_framing_matches_the_fmu() {
    let info = harness::model_of(0);
    let real = harness::real_state(Standard::Fmi2, info, 2).expect("a state");
    let input = harness::state_input(0, &real);
    // Reframed by the harness: the very bytes the FMU serialized.
    let mut f = harness::Fmu::new(Standard::Fmi2, info);
    assert_eq!(f.deserialize(&real, None), harness::OK);
    let mut forged = real.clone();
    let n = forged.len();
    forged[n - 1] ^= 1;
    assert_eq!(f.deserialize(&forged, None), harness::ERROR);
    assert_eq!(&input[1..], &real[16..n - 8]);
    assert_eq!(
        harness::fnv1a(&input[1..]).to_le_bytes(),
        real[n - 8..],
        "the harness's checksum is the FMU's"
    );
}

/// Every committed corpus input and seed replays clean (what the campaigns kept, the fuzz smoke
/// starts from; a change that breaks one shows here on stable Rust too).
#[test]
fn committed_corpus_replays_clean() {
    let mut all: Vec<(&str, String, String)> = Vec::new();
    for kind in ["corpus", "seeds"] {
        all.extend(inputs(kind).into_iter().map(|(t, n)| (kind, t, n)));
    }
    assert!(
        all.len() >= 600,
        "the corpus is missing: {} inputs",
        all.len()
    );
    let mut failures = Vec::new();
    for (kind, t, name) in &all {
        let data = std::fs::read(dir(kind, t).join(name)).unwrap();
        if let Err(why) = run(t, data, CORPUS_LIMIT) {
            failures.push(format!("{t}/{name}: {why}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The saved findings, each with its test below (a file without one fails here).
const FINDINGS: &[(&str, &str)] = &[
    ("fmi2_state", "controller-nan-output-a"),
    ("fmi2_state", "controller-nan-output-b"),
    ("fmi2_state", "controller-hang"),
    ("fmi3_state", "nan-output"),
    ("fmi2_params", "nan-velocity-debug-assert"),
    ("fmi2_state", "controller-inf-filter-reserialized"),
    ("fmi3_state", "controller-nan-filter-reserialized"),
];

/// Parameters under which the plant's velocity turns NaN in a step: the FMU refuses the step
/// (a non-finite state), but in a build with debug assertions the check that the current has
/// no rotation compared the angular rates with `==`, which NaN fails, and the panic came out
/// as Fatal. Fixed (the check compares bits).
#[test]
fn fmi2_params_nan_velocity_debug_assert() {
    replay("fmi2_params", "nan-velocity-debug-assert");
}

// Found when forged states were taken as they came; the state validation refuses them now.

#[test]
fn fmi2_state_controller_nan_output_a() {
    replay("fmi2_state", "controller-nan-output-a");
}

#[test]
fn fmi2_state_controller_nan_output_b() {
    replay("fmi2_state", "controller-nan-output-b");
}

#[test]
fn fmi2_state_controller_hang() {
    replay("fmi2_state", "controller-hang");
}

#[test]
fn fmi3_state_nan_output() {
    replay("fmi3_state", "nan-output");
}

/// A forged, unseeded controller state whose values pass the checks but overflow when the
/// state is seeded from the first measurement: the outputs were refused, but the non-finite
/// seed was kept, so the FMU's own state, saved in the Error state, was refused on the way
/// back. Fixed: a seed that is not finite is not kept.
#[test]
fn fmi2_state_controller_inf_filter_reserialized() {
    replay("fmi2_state", "controller-inf-filter-reserialized");
}

/// The same through FMI 3.0 (a NaN seed at t = 5.19e3 s).
#[test]
fn fmi3_state_controller_nan_filter_reserialized() {
    replay("fmi3_state", "controller-nan-filter-reserialized");
}

#[test]
fn every_saved_finding_has_a_test() {
    let saved = inputs("regressions");
    let listed: Vec<(String, String)> = FINDINGS
        .iter()
        .map(|(t, n)| (t.to_string(), n.to_string()))
        .collect();
    for s in &saved {
        assert!(listed.contains(s), "{}/{} has no test", s.0, s.1);
    }
    for l in &listed {
        assert!(saved.contains(l), "{}/{} is not saved", l.0, l.1);
    }
}
