//! FMI 3.0, target `state` (fuzz/src/lib.rs).
#![no_main]
use libfuzzer_sys::fuzz_target;
use odin_fmu_fuzz::{Standard, state};

fuzz_target!(|data: &[u8]| state(Standard::Fmi3, data));
