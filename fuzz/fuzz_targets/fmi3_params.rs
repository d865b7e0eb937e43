//! FMI 3.0, target `params` (fuzz/src/lib.rs).
#![no_main]
use libfuzzer_sys::fuzz_target;
use odin_fmu_fuzz::{Standard, params};

fuzz_target!(|data: &[u8]| params(Standard::Fmi3, data));
