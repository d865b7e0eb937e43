//! FMI 2.0, target `state` (fuzz/src/lib.rs).
#![no_main]
use libfuzzer_sys::fuzz_target;
use odin_fmu_fuzz::{Standard, state};

fuzz_target!(|data: &[u8]| state(Standard::Fmi2, data));
