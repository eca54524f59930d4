//! libFuzzer target: the WAMIT `.1` reader must never panic, and every
//! refusal names the line.
#![no_main]

use libfuzzer_sys::fuzz_target;
use moorsim_hydro::wamit::parse_1;

fuzz_target!(|data: &[u8]| {
    if let Err(e) = parse_1(&String::from_utf8_lossy(data)) {
        assert!(e.starts_with("line "), "{e}");
    }
});
