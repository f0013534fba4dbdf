//! Every bad scenario input of the foundation issue gives an error naming the file, the line
//! or key, and what was expected; never a panic.

mod common;

use common::repo;
use hotadvisor::scenario::Scenario;
use std::path::Path;

fn reference_text() -> String {
    std::fs::read_to_string(repo("scenarios/well-xx1.toml")).unwrap()
}

/// Load `text` as `bad.toml` and return the error message.
fn error_of(text: &str) -> String {
    match Scenario::from_text(text, Path::new("bad.toml")) {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.to_string(),
    }
}

fn assert_mentions(message: &str, parts: &[&str]) {
    for part in parts {
        assert!(
            message.contains(part),
            "`{message}` should mention `{part}`"
        );
    }
}

/// The reference well's second survey station, as written.
const SECOND_STATION: &str = "    [60.0, 0.000000, 0.0],";

/// The error of the reference well with the first `from` replaced by `to`.
fn error_replacing(from: &str, to: &str) -> String {
    error_of(&reference_text().replacen(from, to, 1))
}

#[test]
fn missing_file() {
    let e = Scenario::from_path(Path::new("no/such/scenario.toml"))
        .unwrap_err()
        .to_string();
    assert_mentions(&e, &["no/such/scenario.toml", "check the path"]);
}

#[test]
fn malformed_toml_names_the_line() {
    let e = error_replacing("[fluid]\nmud_density = 1200", "[fluid\nmud_density = 1200");
    assert!(e.starts_with("bad.toml:"), "{e}");
}

#[test]
fn unknown_key_is_rejected_with_its_line() {
    let text = reference_text().replacen(
        "mud_density = 1200",
        "mud_density = 1200\nmud_weight = 10",
        1,
    );
    let line = text
        .lines()
        .position(|l| l.starts_with("mud_weight"))
        .unwrap()
        + 1;
    let e = error_of(&text);
    assert_mentions(
        &e,
        &[&format!("bad.toml:{line}"), "unknown field `mud_weight`"],
    );
}

#[test]
fn zero_and_negative_lengths() {
    for bad in ["length = 0.0", "length = -8.0"] {
        let e = error_replacing("length = 8.0", bad);
        assert_mentions(&e, &["bad.toml:", "string[1].length", "greater than zero"]);
    }
}

#[test]
fn od_not_above_id() {
    let e = error_replacing(
        "id = \"50 mm\"\nlinear_mass = 100\n\n[[string]]\nname = \"NMHWDP\"",
        "id = \"150 mm\"\nlinear_mass = 100\n\n[[string]]\nname = \"NMHWDP\"",
    );
    assert_mentions(&e, &["string[1].id", "smaller than the outer diameter"]);
}

#[test]
fn md_not_strictly_increasing() {
    let e = error_replacing(SECOND_STATION, "    [20.0, 0.000000, 0.0],");
    assert_mentions(&e, &["survey.stations", "bad.toml:"]);
}

#[test]
fn inclination_out_of_range() {
    let e = error_replacing(SECOND_STATION, "    [60.0, 190.0, 0.0],");
    assert_mentions(&e, &["survey.stations", "0–180°", "190"]);
}

#[test]
fn string_longer_than_the_survey() {
    let e = error_replacing("bit_md = 3778.1", "bit_md = 4800");
    assert_mentions(&e, &["operation.bit_md", "survey ends at 4550.0 m"]);
}

#[test]
fn hot_outside_the_string() {
    let e = error_replacing("placement = 206.3", "placement = 5000");
    assert_mentions(&e, &["hot.placement", "outside the string"]);
    // A negative distance from the bit is out of the placement's limit before any string.
    let e = error_replacing("placement = 206.3", "placement = -5");
    assert_mentions(&e, &["hot.placement", "within 0 to 20000 m", "found -5"]);
}

#[test]
fn wrong_type_and_bad_unit() {
    let e = error_replacing("wob = \"80 kN\"", "wob = \"80 kg\"");
    assert_mentions(&e, &["operation.wob", "kN", "klbf"]);
    let e = error_replacing("frequency = 16", "frequency = true");
    assert!(e.starts_with("bad.toml:"), "{e}");
}

#[test]
fn zero_frequency_and_mud_heavier_than_steel() {
    let e = error_replacing("frequency = 16", "frequency = 0");
    assert_mentions(&e, &["hot.frequency", "greater than zero"]);
    let e = error_replacing("mud_density = 1200", "mud_density = 9000");
    assert_mentions(&e, &["fluid.mud_density", "float"]);
}

/// MODEL.md Section 6 (v5): the empirical zone's mean force opposes the commanded sliding
/// direction, so `dr+empirical` without a slide is refused with that reason.
#[test]
fn empirical_scheme_without_a_slide_is_refused_with_the_reason() {
    let text = reference_text()
        .replacen("rop = \"12 m/h\"", "rop = \"0 m/h\"", 1)
        .replacen("scheme = \"dr+dahl\"", "scheme = \"dr+empirical\"", 1);
    assert_mentions(
        &error_of(&text),
        &[
            "bad.toml",
            "operation.rop",
            "greater than zero",
            "dr+empirical",
            "commanded sliding direction",
        ],
    );
}
