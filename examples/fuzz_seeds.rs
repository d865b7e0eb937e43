//! Writes the seed corpus of the fuzz targets that decode FMU states: real serialized states
//! of each model in each phase (fuzz/src/lib.rs, `state_seeds`), into
//! `fuzz/seeds/fmi2_state/` and `fuzz/seeds/fmi3_state/`, one file per state, named after
//! the model and the phase. Run it again when the state format changes:
//! `cargo run --example fuzz_seeds`.
#[path = "../fuzz/src/lib.rs"]
mod harness;

use harness::Standard;
use std::path::Path;

fn main() -> std::io::Result<()> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/seeds");
    for (std, target) in [
        (Standard::Fmi2, "fmi2_state"),
        (Standard::Fmi3, "fmi3_state"),
    ] {
        let dir = root.join(target);
        std::fs::create_dir_all(&dir)?;
        for (name, bytes) in harness::state_seeds(std) {
            std::fs::write(dir.join(format!("seed-{name}")), &bytes)?;
            println!("{target}/seed-{name}: {} bytes", bytes.len());
        }
    }
    Ok(())
}
