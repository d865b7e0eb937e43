//! FMI 2.0, target `calls` (fuzz/src/lib.rs).
#![no_main]
use libfuzzer_sys::fuzz_target;
use odin_fmu_fuzz::{Standard, calls};

fuzz_target!(|data: &[u8]| calls(Standard::Fmi2, data));
