//! Fuzz target: arbitrary bytes as a survey CSV file. The reader must return stations or an
//! error, never panic; accepted stations must also build a survey without panicking.
#![no_main]

use hotadvisor::survey::{parse_csv_bytes, LengthUnit, Survey};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(stations) = parse_csv_bytes(data, "fuzz.csv", LengthUnit::Metre) {
        if let Ok(survey) = Survey::new(stations) {
            let _ = survey.at(survey.final_md_m() * 0.5);
        }
    }
});
