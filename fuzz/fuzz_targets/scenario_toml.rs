//! Fuzz target: arbitrary bytes as a scenario file. `Scenario::from_text` must return a
//! scenario or an error, never panic, for any UTF-8 text (non-UTF-8 is rejected before it,
//! as `Scenario::from_path` does).
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = hotadvisor::scenario::Scenario::from_text(text, Path::new("fuzz.toml"));
    }
});
