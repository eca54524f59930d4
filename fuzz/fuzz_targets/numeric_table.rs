//! libFuzzer target: the numeric CSV table parser must never panic, and every
//! refusal names the file and the line.
#![no_main]

use libfuzzer_sys::fuzz_target;
use moorsim_core::table_io::parse_numeric_table;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Err(e) = parse_numeric_table(&text, "fuzz.csv") {
        assert!(e.to_string().starts_with("fuzz.csv:"), "{e}");
    }
});
