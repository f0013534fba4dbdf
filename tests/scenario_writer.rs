//! The one scenario writer (src/scenario/writer.rs), read back: every file the three writers
//! write (the WITSML import of both Volve wells, `init`'s starter file, `expand_defaults` of
//! every scenario in scenarios/) is parsed again and compared key by key with what the writer
//! says it wrote, and loaded by the scenario loader. The imports must load to the same
//! scenario as the importer's files before the writer (scenarios/volve-f4-tubing-on-dp.toml,
//! tests/data/import/volve-f7-41VFNI35-before.toml, both written by the `format!` importer).

mod common;

use common::{hotadvisor, repo, shared_data_dir};
use hotadvisor::import::{import_scenario, ImportOptions, OptionNames, StringChoice};
use hotadvisor::scenario::defaults::{
    default_of, key_default_text, COULOMB_MU, IMPORTED_FRICTION_FACTOR,
    PLACEHOLDER_HOT_FREQUENCY_HZ,
};
use hotadvisor::scenario::starter::{starter_scenario, STARTER_TEMPLATE};
use hotadvisor::scenario::writer::expand_defaults;
use hotadvisor::scenario::writer::ScenarioWriter;
use hotadvisor::scenario::Scenario;
use hotadvisor::time::parse_iso8601_s;
use hotadvisor::witsml::read_well_dir;
use std::collections::BTreeMap;
use std::path::Path;

/// Every leaf of a TOML document by its dotted path, an array of tables' entries numbered
/// from 0 (the writer's paths); other arrays are leaves.
fn leaves(value: &toml::Value, path: &str, out: &mut BTreeMap<String, toml::Value>) {
    let join = |key: &str| {
        if path.is_empty() {
            key.to_string()
        } else {
            format!("{path}.{key}")
        }
    };
    match value {
        toml::Value::Table(t) => {
            for (k, v) in t {
                leaves(v, &join(k), out);
            }
        }
        toml::Value::Array(a) if !a.is_empty() && a.iter().all(toml::Value::is_table) => {
            for (i, v) in a.iter().enumerate() {
                leaves(v, &join(&i.to_string()), out);
            }
        }
        leaf => {
            out.insert(path.to_string(), leaf.clone());
        }
    }
}

/// The file's leaves, parsed back.
fn read_back(text: &str) -> BTreeMap<String, toml::Value> {
    let doc: toml::Value = toml::from_str(text).unwrap_or_else(|e| panic!("not TOML: {e}\n{text}"));
    let mut out = BTreeMap::new();
    leaves(&doc, "", &mut out);
    out
}

/// What reading a scenario gives, without what depends on the text's bytes (its hash and
/// file): the serialized scenario and its survey.
fn loaded(text: &str, file: &Path) -> String {
    let s = Scenario::from_text(text, file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    let mut json = serde_json::to_value(&s).unwrap();
    let object = json.as_object_mut().unwrap();
    object.remove("sha256");
    object.remove("file");
    format!("{json}\n{:?}", s.survey)
}

/// The file without its header comment (the notes name the source files by the path given).
fn body(text: &str) -> &str {
    text.split_once("\n\n").map_or(text, |(_, b)| b)
}

#[test]
fn imported_volve_wells_read_back_key_by_key_and_load_as_before() {
    let names = OptionNames {
        tubular: "--tubular ID",
        at: "--at TIME",
        mud_density: "--mud-density",
        block_weight: "--block-weight",
    };
    let cases = [
        (
            "f4",
            "volve-f4-tubing-on-dp",
            StringChoice::At(parse_iso8601_s("2016-10-05T07:00:00Z").unwrap()),
            "scenarios/volve-f4-tubing-on-dp.toml",
        ),
        (
            "f7",
            "f7",
            StringChoice::Tubular("41VFNI35".into()),
            "tests/data/import/volve-f7-41VFNI35-before.toml",
        ),
    ];
    for (well, name, string, before) in cases {
        let objects = read_well_dir(&shared_data_dir().join("volve-witsml").join(well)).unwrap();
        let imported = import_scenario(
            &objects,
            &ImportOptions {
                name: name.into(),
                string,
                mud_density_kg_per_m3: None,
                block_weight_n: None,
                names,
            },
        )
        .unwrap();
        // Key by key: what the writer wrote is exactly what the file holds.
        let written: BTreeMap<String, toml::Value> = imported.written.iter().cloned().collect();
        assert_eq!(
            written.len(),
            imported.written.len(),
            "{well}: a key written twice"
        );
        assert_eq!(read_back(&imported.toml), written, "{well}");
        for n in &imported.notes {
            assert!(
                imported.toml.contains(&format!("# - {n}\n")),
                "{well}: note {n}"
            );
        }
        // The assumed values are the defaults table's.
        let number = |key: &str| {
            written[key]
                .as_float()
                .or(written[key].as_integer().map(|i| i as f64))
        };
        for key in [
            "wellbore.friction_factor_cased",
            "wellbore.friction_factor_open_hole",
        ] {
            assert_eq!(
                number(key),
                Some(default_of(IMPORTED_FRICTION_FACTOR)),
                "{well} {key}"
            );
        }
        assert_eq!(number("friction.coulomb_mu"), Some(default_of(COULOMB_MU)));
        assert_eq!(
            number("hot.frequency"),
            Some(default_of(PLACEHOLDER_HOT_FREQUENCY_HZ))
        );
        assert_eq!(number("hot.amplitude"), Some(0.0));
        // The same text after the header as the importer before the writer, so the same
        // loaded scenario.
        let before_text = std::fs::read_to_string(repo(before)).unwrap();
        assert_eq!(body(&imported.toml), body(&before_text), "{well}");
        let file = Path::new("imported.toml");
        assert_eq!(
            loaded(&imported.toml, file),
            loaded(&before_text, file),
            "{well}"
        );
        let s = Scenario::from_text(&imported.toml, file).unwrap();
        assert_eq!(s.hot.setting.amplitude_n, 0.0);
        assert_eq!(s.wellbore.friction_factor_open_hole, 0.25);
        match well {
            "f4" => {
                assert!((s.operation.bit_md_m - 2616.0).abs() < 1e-6);
                assert!((s.fluid.mud_density_kg_per_m3 - 1025.0).abs() < 1e-9);
                assert_eq!(s.wellbore.casings.len(), 3);
            }
            _ => assert!((s.fluid.mud_density_kg_per_m3 - 1030.0).abs() < 1e-9),
        }
    }
}

#[test]
fn init_writes_its_template_with_the_defaults_table_values() {
    let writer = ScenarioWriter::from_template(STARTER_TEMPLATE).unwrap();
    let text = starter_scenario().unwrap();
    assert_eq!(writer.finish(), text);
    // `hotadvisor init` writes exactly that file.
    let dir = tempfile::tempdir().unwrap();
    hotadvisor(dir.path())
        .args(["init", "s.toml"])
        .assert()
        .success();
    assert_eq!(
        std::fs::read_to_string(dir.path().join("s.toml")).unwrap(),
        text
    );
    // Key by key: every key of the template as written, but the marked ones, which hold the
    // defaults table's values.
    let template = read_back(STARTER_TEMPLATE);
    let file = read_back(&text);
    assert_eq!(
        template.keys().collect::<Vec<_>>(),
        file.keys().collect::<Vec<_>>()
    );
    let filled: BTreeMap<String, toml::Value> = writer.written_values().into_iter().collect();
    assert_eq!(filled.len(), 22, "{:?}", filled.keys());
    for (key, value) in &file {
        match filled.get(key) {
            Some(default) => {
                assert_eq!(template[key].as_str(), Some("{default}"), "{key}");
                assert_eq!(value, default, "{key}");
                let table_text = key_default_text(key).unwrap();
                let expected = read_back(&format!("v = {table_text}"));
                assert_eq!(value, &expected["v"], "{key}");
            }
            None => assert_eq!(value, &template[key], "{key}"),
        }
    }
    for token in [
        "{default",
        "{value ",
        "{range ",
        "{amplitude}",
        "{seed}",
        "{top}",
    ] {
        assert!(!text.contains(token), "unfilled {token}");
    }
    let s = Scenario::from_text(&text, Path::new("starter.toml")).unwrap();
    assert_eq!(s.optimize.seed, 1);
}

#[test]
fn expand_defaults_gives_every_scenario_back_unchanged() {
    let mut seen = 0;
    for entry in std::fs::read_dir(repo("scenarios")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let out = expand_defaults(&text).unwrap();
        assert_eq!(out, text, "{}", path.display());
        assert_eq!(read_back(&out), read_back(&text));
        assert_eq!(
            loaded(&out, &path),
            loaded(&text, &path),
            "{}",
            path.display()
        );
        seen += 1;
    }
    assert!(seen >= 4, "{seen} scenarios");
    // A marked key of well-xx1 gets the table's default and nothing else changes.
    let text = std::fs::read_to_string(repo("scenarios/well-xx1.toml")).unwrap();
    let marked = text.replace("\ncourant = 0.9", "\ncourant = \"{default}\"");
    assert_ne!(marked, text);
    let writer = ScenarioWriter::from_template(&marked).unwrap();
    assert_eq!(writer.finish(), text);
    assert_eq!(
        writer.written_values(),
        [("dynamics.courant".to_string(), toml::Value::Float(0.9))]
    );
}
