//! Property tests of the parsers (issue 7): the scenario reader and the quantity parser never
//! panic, whatever the input: arbitrary text, and mutations of the reference scenario (byte
//! edits, line edits, truncation, numbers replaced by extreme values). A mutated scenario that
//! still loads must also mesh and solve its static state without panicking.
//!
//! The survey CSV parser has its own properties in `tests/survey.rs` (arbitrary strings,
//! arbitrary bytes, CSV-like text, arbitrary station values).

use hotadvisor::scenario::Scenario;
use hotadvisor::units::{parse_quantity, Dimension, UnitSystem};
use proptest::prelude::*;
use proptest::sample::{select, Index};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The reference scenario's text.
fn reference() -> &'static str {
    static TEXT: OnceLock<String> = OnceLock::new();
    TEXT.get_or_init(|| {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/well-xx1.toml");
        std::fs::read_to_string(path).expect("read well-xx1.toml")
    })
}

/// Where the mutated text claims to live (relative survey paths resolve next to it).
fn scenario_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/mutated.toml")
}

/// Load `text`; when it loads, also build the mesh and the static state (they must not panic
/// on whatever validation let through).
fn load_and_use(text: &str) {
    if let Ok(scenario) = Scenario::from_text(text, &scenario_path()) {
        if let Ok(mesh) = scenario.mesh() {
            let state = scenario.sliding_state(&mesh);
            assert_eq!(state.node_tension_n.len(), mesh.node_md_m.len());
        }
    }
}

/// Values a hostile or careless file might hold.
const EXTREMES: &[&str] = &[
    "0",
    "-0",
    "-1",
    "1e308",
    "-1e308",
    "1e400",
    "1e-308",
    "5e-324",
    "nan",
    "inf",
    "-inf",
    "+inf",
    "99999999999999999999999",
    "-9223372036854775809",
    "0x10",
    "1_000",
    "\"1e308 m\"",
    "\"NaN\"",
    "\"-inf kN\"",
    "\"\"",
    "true",
    "[]",
    "{}",
];

/// Byte ranges of the numbers in `text` (a digit run, with sign, point and exponent).
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut spans = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit()
            || (bytes[i] == b'-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit));
        if starts && (i == 0 || !bytes[i - 1].is_ascii_alphanumeric()) {
            let start = i;
            i += 1;
            while i < bytes.len() && (bytes[i].is_ascii_digit() || b".eE+-_".contains(&bytes[i])) {
                i += 1;
            }
            spans.push((start, i));
        } else {
            i += 1;
        }
    }
    spans
}

fn dimensions() -> impl Strategy<Value = Dimension> {
    select(Dimension::ALL.to_vec())
}

fn systems() -> impl Strategy<Value = UnitSystem> {
    select(vec![UnitSystem::Si, UnitSystem::Oilfield])
}

/// Text shaped like a quantity: a number-ish part, optional space, a unit-ish part.
fn quantity_like() -> impl Strategy<Value = String> {
    let number = prop_oneof![
        any::<f64>().prop_map(|x| x.to_string()),
        any::<i64>().prop_map(|x| x.to_string()),
        "[-+]?[0-9_.]{0,12}([eE][-+]?[0-9]{0,4})?",
        select(EXTREMES.to_vec()).prop_map(str::to_string),
    ];
    let unit = prop_oneof![
        Just(String::new()),
        select(vec![
            "kN", "klbf", "m/h", "ft", "in", "ppg", "kg/m³", "GPa", "Hz", "rpm", "L/s", "gpm",
            "ms", "lbf/in"
        ])
        .prop_map(str::to_string),
        "[a-zA-Z/³µ°.0-9 ]{0,8}",
    ];
    (number, " {0,2}", unit).prop_map(|(n, s, u)| format!("{n}{s}{u}"))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn scenario_from_text_never_panics_on_arbitrary_text(text in any::<String>()) {
        load_and_use(&text);
    }

    #[test]
    fn scenario_from_text_never_panics_on_toml_like_text(
        text in "(\\[{1,2}[a-z._]{0,12}\\]{1,2}\n|[a-z_]{1,12} = (\"[^\"\n]{0,12}\"|[-+0-9.eE_]{1,10}|\\[[0-9., \\[\\]]{0,20}\\]|nan|inf|true)\n|#[^\n]{0,10}\n){0,30}"
    ) {
        load_and_use(&text);
    }

    #[test]
    fn byte_edits_of_the_reference_never_panic(edits in proptest::collection::vec((any::<Index>(), any::<u8>()), 1..8)) {
        let mut bytes = reference().as_bytes().to_vec();
        for (at, byte) in edits {
            let i = at.index(bytes.len());
            bytes[i] = byte;
        }
        load_and_use(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn line_edits_of_the_reference_never_panic(edits in proptest::collection::vec((any::<Index>(), 0u8..4), 1..6)) {
        let mut lines: Vec<String> = reference().lines().map(str::to_string).collect();
        for (at, op) in edits {
            if lines.is_empty() {
                break;
            }
            let i = at.index(lines.len());
            match op {
                0 => {
                    lines.remove(i);
                }
                1 => {
                    let copy = lines[i].clone();
                    lines.insert(i, copy);
                }
                2 => {
                    let keep = lines[i].chars().count() / 2;
                    lines[i] = lines[i].chars().take(keep).collect();
                }
                _ => {
                    let j = (i + 1) % lines.len();
                    lines.swap(i, j);
                }
            }
        }
        load_and_use(&lines.join("\n"));
    }

    #[test]
    fn truncations_of_the_reference_never_panic(at in any::<Index>()) {
        let text = reference();
        let mut cut = at.index(text.len() + 1);
        while !text.is_char_boundary(cut) {
            cut -= 1;
        }
        load_and_use(&text[..cut]);
    }

    #[test]
    fn extreme_numbers_in_the_reference_never_panic(
        replacements in proptest::collection::vec((any::<Index>(), select(EXTREMES.to_vec())), 1..4)
    ) {
        let mut text = reference().to_string();
        for (at, value) in replacements {
            let spans = numbers(&text);
            let (start, end) = spans[at.index(spans.len())];
            text.replace_range(start..end, value);
        }
        load_and_use(&text);
    }

    #[test]
    fn parse_quantity_never_panics_and_gives_finite_values(
        text in prop_oneof![any::<String>(), quantity_like()],
        dimension in dimensions(),
        system in systems(),
    ) {
        if let Ok(value) = parse_quantity(&text, dimension, system) {
            prop_assert!(value.is_finite(), "{text:?} gave {value}");
        }
    }
}

#[test]
fn the_reference_and_every_number_in_it_are_found() {
    assert!(Scenario::from_text(reference(), &scenario_path()).is_ok());
    assert!(
        numbers(reference()).len() > 400,
        "the number scanner finds the survey stations"
    );
}
