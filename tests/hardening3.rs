//! Issue 23, hardening round 3: one test per class, on inputs of its own built from the
//! hand-made WITSML fixtures (tests/data/witsml) and the repository's scenarios.
//!
//! 1. a contradictory well is refused at its element (or stated in the header where benign);
//! 2. errors of imported data name the WITSML file, element, number, uid and MD;
//! 3. several objects in one file, UTF-16 files;
//! 4. no command writes over one of its inputs, by canonical path, `--force` or not;
//! 5. log inconsistencies refused or warned with a count, printed and in the JSON;
//! 6. messages name the right cause;
//! 7. a failing output path is found before any work: nothing is written.

mod common;

use common::{fails_with, hotadvisor, json_run, repo, write_file, WELL_XX1_TOML};
use hotadvisor::witsml::{parse_log, read_well_dir};
use std::path::Path;

/// A well folder of the four hand-made object files, each `(file, from, to)` edit applied
/// (the text `from` must be in the file).
fn well(edits: &[(&str, &str, &str)]) -> tempfile::TempDir {
    common::witsml_well(|f| {
        let mut text = std::fs::read_to_string(common::witsml_fixture(f)).unwrap();
        for (_, from, to) in edits.iter().filter(|(file, _, _)| *file == f) {
            assert!(text.contains(from), "{f} lacks `{from}`");
            text = text.replace(from, to);
        }
        text
    })
}

/// `import witsml DIR` with `extra`, expected to succeed: the scenario text.
fn import_ok(dir: &Path, extra: &[&str]) -> String {
    let work = tempfile::tempdir().unwrap();
    let out = work.path().join("s.toml");
    common::succeed(
        hotadvisor(work.path())
            .args(["import", "witsml"])
            .arg(dir)
            .args(extra)
            .arg("--out")
            .arg(&out),
    );
    std::fs::read_to_string(&out).unwrap()
}

fn assert_all(text: &str, needles: &[&str]) {
    for n in needles {
        assert!(text.contains(n), "`{n}` not in {text}");
    }
}

// ------------------------------------------------------------ class 1: contradictory wells

#[test]
fn a_contradictory_well_is_refused_at_its_element() {
    let geometry = "wbgeometry.xml";
    let tubular = "tubular.xml";
    let c1_bottom = r#"<mdBottom uom="m">1200</mdBottom><idSection uom="in">8.535</idSection>"#;
    let open = r#"<mdTop uom="m">1200</mdTop><mdBottom uom="m">1500</mdBottom>"#;
    let cases: Vec<(Vec<(&str, &str, &str)>, Vec<&str>)> = vec![
        // The casing shoe below TD (1500 m).
        (
            vec![(
                geometry,
                c1_bottom,
                r#"<mdBottom uom="m">1600</mdBottom><idSection uom="in">8.535</idSection>"#,
            )],
            vec![
                "wbgeometry.xml:4:",
                "wbGeometrySection 1 (uid c1)",
                "shoe (mdBottom 1600.00 m) lies below TD 1500.00 m",
                "trajectoryStation 3 (uid s2)",
            ],
        ),
        // Casing ID above its OD.
        (
            vec![(
                geometry,
                r#"<idSection uom="in">8.535</idSection>"#,
                r#"<idSection uom="in">10</idSection>"#,
            )],
            vec!["wbgeometry.xml:4:", "uid c1", "is not below odSection"],
        ),
        // A component's ID above its OD.
        (
            vec![(tubular, r#"<id uom="in">3</id>"#, r#"<id uom="in">6</id>"#)],
            vec![
                "tubular.xml:6:",
                "tubularComponent 2 (uid k1)",
                "is not from 0 up to od",
            ],
        ),
        // A liner overlapping the casing, wider than its ID.
        (
            vec![
                (
                    geometry,
                    open,
                    r#"<mdTop uom="m">1400</mdTop><mdBottom uom="m">1500</mdBottom>"#,
                ),
                (
                    geometry,
                    "</wbGeometry>",
                    r#"<wbGeometrySection uid="l1"><typeHoleCasing>liner</typeHoleCasing><mdTop uom="m">1000</mdTop><mdBottom uom="m">1400</mdBottom><idSection uom="in">8</idSection><odSection uom="in">9</odSection></wbGeometrySection></wbGeometry>"#,
                ),
            ],
            vec![
                "wbgeometry.xml:6:",
                "(uid l1)",
                "its OD 0.2286 m is not below the ID 0.2168 m of the casing above it",
                "overlaps from 1000.00 to 1200.00 m",
            ],
        ),
        // The open hole above the shoe: sections out of order.
        (
            vec![(
                geometry,
                open,
                r#"<mdTop uom="m">100</mdTop><mdBottom uom="m">1000</mdBottom>"#,
            )],
            vec![
                "wbgeometry.xml:5:",
                "(uid o1)",
                "not below the deepest shoe at 1200.00 m",
                "out of order",
            ],
        ),
        // The string deeper than the trajectory.
        (
            vec![(
                tubular,
                r#"<len uom="m">1100</len>"#,
                r#"<len uom="m">1300</len>"#,
            )],
            vec![
                "tubular.xml",
                "tubular uid tub1 is 1600.00 m long, deeper than TD 1500.00 m of trajectory uid t1",
            ],
        ),
        // A pipe wider than the casing it hangs in.
        (
            vec![(
                tubular,
                r#"<od uom="in">5</od><len uom="m">1100</len>"#,
                r#"<od uom="in">9</od><len uom="m">1100</len>"#,
            )],
            vec![
                "tubular.xml:5:",
                "tubularComponent 1 (uid k2)",
                "wider than the ID 0.2168 m of the casing there",
                "(uid c1)",
            ],
        ),
    ];
    for (edits, needles) in cases {
        let dir = well(&edits);
        assert_all(&common::import_refused(dir.path(), &[]), &needles);
    }
    // Benign: a string that only meets a narrower one above it is kept, and the header says so.
    let dir = well(&[
        (
            geometry,
            open,
            r#"<mdTop uom="m">1300</mdTop><mdBottom uom="m">1500</mdBottom>"#,
        ),
        (
            geometry,
            "</wbGeometry>",
            r#"<wbGeometrySection uid="l1"><typeHoleCasing>liner</typeHoleCasing><mdTop uom="m">1200</mdTop><mdBottom uom="m">1300</mdBottom><idSection uom="in">8</idSection><odSection uom="in">9</odSection></wbGeometrySection></wbGeometry>"#,
        ),
    ]);
    let toml = import_ok(dir.path(), &[]);
    assert_all(
        &toml,
        &[
            "# - casing: wbGeometrySection 3 (uid l1)",
            "the sections only meet at 1200.00 m, so they are kept as given",
        ],
    );
}

// ------------------------------------------------- class 2: errors name the WITSML source

#[test]
fn imported_data_errors_name_the_witsml_file_element_uid_and_md() {
    let incl = r#"<md uom="m">1500</md><incl uom="dega">30</incl>"#;
    for (to, needles) in [
        (
            r#"<md uom="m">1500</md><incl uom="dega">189</incl>"#,
            vec![
                "trajectory.xml:8:",
                "<trajectoryStation 3 (uid s2)>",
                "at MD 1500.00 m: incl 189° is outside 0 to 180°",
            ],
        ),
        (
            r#"<md uom="m">0</md><incl uom="dega">30</incl>"#,
            vec![
                "trajectory.xml:8:",
                "trajectoryStation 3 (uid s2)",
                "md 0 m is the MD of trajectoryStation 1 (uid s0) too",
            ],
        ),
        (
            r#"<md uom="m">-5</md><incl uom="dega">30</incl>"#,
            vec![
                "trajectory.xml:8:",
                "trajectoryStation 3 (uid s2)",
                "md -5 m is negative",
            ],
        ),
    ] {
        let dir = well(&[("trajectory.xml", incl, to)]);
        let stderr = common::import_refused(dir.path(), &[]);
        assert_all(&stderr, &needles);
        assert!(!stderr.contains("station 2:"), "0-based index: {stderr}");
    }
}

/// Values the scenario's own checks would refuse, or that the scenario written would round
/// into a breach (an ID within a micrometre of the OD, a component of a few micrometres), are
/// refused at their WITSML element, never at a line of the scenario that was not written: a
/// wall under 1 mm, a component under 1 cm, a diameter over 2 m, a wtPerLen that is not
/// positive or is more than twice a solid steel bar of the OD.
#[test]
fn values_the_scenario_would_refuse_are_refused_at_their_witsml_element() {
    let dp = r#"<id uom="in">4.276</id><od uom="in">5</od><len uom="m">1100</len><wtPerLen uom="kg/m">29.0</wtPerLen>"#;
    let open_hole = r#"<idSection uom="in">8.5</idSection>"#;
    for (file, from, to, needles) in [
        (
            "tubular.xml",
            dp,
            r#"<id uom="in">4.99999</id><od uom="in">5</od><len uom="m">1100</len>"#,
            vec!["tubularComponent 1 (uid k2)", "less 1 mm"],
        ),
        (
            "tubular.xml",
            dp,
            r#"<id uom="in">4.276</id><od uom="in">5</od><len uom="m">1e-300</len>"#,
            vec!["(uid k2)", "len 1e-300 m is shorter than 1 cm"],
        ),
        (
            "tubular.xml",
            dp,
            r#"<id uom="in">4.276</id><od uom="m">5</od><len uom="m">1100</len>"#,
            vec!["(uid k2)", "od 5 m is wider than 2 m"],
        ),
        (
            "tubular.xml",
            dp,
            r#"<id uom="in">4.276</id><od uom="in">5</od><len uom="m">1100</len><wtPerLen uom="kg/m">-29</wtPerLen>"#,
            vec!["(uid k2)", "wtPerLen -29 kg/m is not above 0"],
        ),
        (
            "tubular.xml",
            dp,
            r#"<id uom="in">4.276</id><od uom="in">5</od><len uom="m">1100</len><wtPerLen uom="kg/m">290</wtPerLen>"#,
            vec!["(uid k2)", "twice a solid steel bar"],
        ),
        (
            "wbgeometry.xml",
            open_hole,
            r#"<idSection uom="m">8.5</idSection>"#,
            vec![
                "wbGeometrySection 2 (uid o1)",
                "idSection 8.5 m is wider than 2 m",
            ],
        ),
        (
            "wbgeometry.xml",
            r#"<idSection uom="in">8.535</idSection><odSection uom="in">9.625</odSection>"#,
            r#"<idSection uom="in">8.535</idSection><odSection uom="in">8.5351</odSection>"#,
            vec!["(uid c1)", "is not below odSection"],
        ),
    ] {
        let dir = well(&[(file, from, to)]);
        let stderr = common::import_refused(dir.path(), &[]);
        assert_all(&stderr, &needles);
        assert!(stderr.contains(file), "{stderr}");
    }
}

// ------------------------------------------------------- class 3: legal WITSML is read

#[test]
fn several_objects_in_one_file_are_read_and_picked_by_uid() {
    let second = r#"<tubular uidWell="w1" uidWellbore="b1" uid="tub2"><name>second string</name><tubularComponent uid="m1"><typeTubularComp>drill pipe</typeTubularComp><sequence>1</sequence><id uom="in">4.276</id><od uom="in">5</od><len uom="m">900</len><wtPerLen uom="kg/m">31.5</wtPerLen></tubularComponent></tubular></tubulars>"#;
    let dir = well(&[("tubular.xml", "</tubulars>", second)]);
    let objects = read_well_dir(dir.path()).unwrap();
    let uids: Vec<&str> = objects
        .tubulars
        .iter()
        .map(|t| t.source.uid.as_str())
        .collect();
    assert_eq!(uids, ["tub1", "tub2"]);
    let toml = import_ok(dir.path(), &["--tubular", "tub2"]);
    assert_all(
        &toml,
        &[
            "tubular uid tub2, `second string`",
            "linear_mass = 31.500",
            "bit_md = \"900.000 m\"",
        ],
    );
    let toml = import_ok(dir.path(), &["--tubular", "test string"]);
    assert_all(&toml, &["tubular uid tub1"]);
    // Without a choice: both listed; the bhaRun still picks tub1 by its uidRef.
    assert_all(
        &common::import_refused(dir.path(), &[]),
        &["2 tubulars (tub1 `test string`, tub2 `second string`)"],
    );
    assert_all(
        &import_ok(dir.path(), &["--at", "2016-10-05T12:00:00Z"]),
        &["tubular uid tub1"],
    );
    // Two with one uid: refused, never the first in file order.
    let twin = second.replace("uid=\"tub2\"", "uid=\"tub1\"");
    let dir = well(&[("tubular.xml", "</tubulars>", &twin)]);
    assert_all(
        &common::import_refused(dir.path(), &["--tubular", "tub1"]),
        &[
            "2 tubulars have uid or name `tub1`",
            "give each tubular its own uid",
        ],
    );
    // Two trajectories in one file: counted as two, as in two files.
    let traj = std::fs::read_to_string(common::witsml_fixture("trajectory.xml")).unwrap();
    let body = &traj[traj.find("<trajectory ").unwrap()..traj.find("</trajectorys>").unwrap()];
    let dir = well(&[(
        "trajectory.xml",
        "</trajectorys>",
        &format!("{}</trajectorys>", body.replace("uid=\"t1\"", "uid=\"t2\"")),
    )]);
    assert_all(
        &common::import_refused(dir.path(), &[]),
        &["2 trajectory objects"],
    );
}

#[test]
fn the_parts_of_a_log_in_one_file_are_joined() {
    let text = std::fs::read_to_string(common::witsml_fixture("log-no-bitdepth.xml")).unwrap();
    let log = &text[text.find("<log ").unwrap()..text.find("</logs>").unwrap()];
    let later = log.replace("2016-10-05T01:00:", "2016-10-05T02:00:");
    let both = text.replace("</logs>", &format!("{later}</logs>"));
    let joined = parse_log("two.xml", &both).unwrap();
    assert_eq!(joined.index.len(), 4);
    assert_eq!(
        joined.curve("HKLD").unwrap().values,
        [700.0, 701.0, 700.0, 701.0]
    );
}

/// `text` as UTF-16, little- or big-endian, with or without a byte order mark.
fn utf16(text: &str, little: bool, mark: bool) -> Vec<u8> {
    let prefix = if mark { "\u{feff}" } else { "" };
    prefix
        .encode_utf16()
        .chain(text.encode_utf16())
        .flat_map(|u| {
            if little {
                u.to_le_bytes()
            } else {
                u.to_be_bytes()
            }
        })
        .collect()
}

#[test]
fn utf16_files_read_as_utf8_and_broken_ones_are_refused_by_name() {
    let reference = import_ok(well(&[]).path(), &[]);
    let strip = |t: &str| {
        t.lines()
            .filter(|l| !l.starts_with("# -"))
            .collect::<Vec<_>>()
            .join("\n")
    };
    for (little, mark) in [(true, true), (false, true), (true, false), (false, false)] {
        let dir = well(&[]);
        for f in ["trajectory.xml", "wbgeometry.xml", "tubular.xml"] {
            let text = std::fs::read_to_string(dir.path().join(f))
                .unwrap()
                .replace("UTF-8", "UTF-16");
            std::fs::write(dir.path().join(f), utf16(&text, little, mark)).unwrap();
        }
        assert_eq!(
            strip(&import_ok(dir.path(), &[])),
            strip(&reference),
            "little {little} mark {mark}"
        );
    }
    let dir = well(&[]);
    let text = std::fs::read_to_string(dir.path().join("trajectory.xml")).unwrap();
    let mut odd = utf16(&text, true, true);
    odd.pop();
    std::fs::write(dir.path().join("trajectory.xml"), odd).unwrap();
    assert_all(
        &common::import_refused(dir.path(), &[]),
        &["trajectory.xml:1:1", "UTF-16", "convert it to UTF-8"],
    );
}

// ------------------------------------------------- class 4: no command overwrites an input

#[test]
fn no_command_writes_over_its_input_whatever_the_flags() {
    let dir = well(&[]);
    let trajectory = dir.path().join("trajectory.xml");
    let before = std::fs::read(&trajectory).unwrap();
    let link = dir.path().join("link.xml");
    std::os::unix::fs::symlink(&trajectory, &link).unwrap();
    let dotdot = dir
        .path()
        .join("../")
        .join(dir.path().file_name().unwrap())
        .join("trajectory.xml");
    for out in [&trajectory, &link, &dotdot] {
        let stderr = common::refused(
            dir.path(),
            &[
                "import",
                "witsml",
                dir.path().to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
                "--force",
            ],
            2,
        );
        assert_all(&stderr, &["--out", "--force never overwrites an input"]);
    }
    assert_eq!(std::fs::read(&trajectory).unwrap(), before);

    // Every other command with an output flag, aimed at its own input.
    let work = tempfile::tempdir().unwrap();
    let scenario = work.path().join("s.toml");
    std::fs::copy(WELL_XX1_TOML, &scenario).unwrap();
    let s = scenario.to_str().unwrap();
    let bhas = work.path().join("b.toml");
    std::fs::copy(repo("scenarios/well-xx1-bhas.toml"), &bhas).unwrap();
    let b = bhas.to_str().unwrap();
    let lab = work.path().join("lab.csv");
    std::fs::copy(
        common::shared_data_dir().join("lab-sliding-friction.csv"),
        &lab,
    )
    .unwrap();
    let l = lab.to_str().unwrap();
    let shard = repo("tests/corpus/sweep/shard-1.jsonl");
    let shard_copy = work.path().join("shard-1.jsonl");
    std::fs::copy(&shard, &shard_copy).unwrap();
    let sh = shard_copy.to_str().unwrap();
    let cases: Vec<Vec<&str>> = vec![
        vec!["static", s, "--json", s],
        vec!["simulate", s, "--json", s],
        vec!["modes", s, "--json", s],
        vec!["optimize", s, "--json", s],
        vec!["plan", s, "--json", s],
        vec!["compare", b, "--json", b],
        vec!["bench", s, "--json", s],
        vec!["calibrate", "dr", l, "--json", l],
        vec!["hydraulics", s, "--json", s],
        vec!["monitor", s, "--log", l, "--json", l],
        vec!["sweep", s, "--output", s],
        vec!["sweep", s, "--csv", s],
        vec!["merge", sh, "--output", sh],
        vec!["merge", sh, "--output", "m.jsonl", "--csv", sh],
        vec!["merge", sh, "--output", "m.jsonl", "--history", sh],
        vec!["sweep-trend", sh, "--output", sh],
    ];
    let scenario_text = std::fs::read(&scenario).unwrap();
    for args in cases {
        let stderr = common::refused(work.path(), &args, 2);
        assert!(
            stderr.contains("--force never overwrites an input"),
            "{args:?}: {stderr}"
        );
    }
    assert_eq!(std::fs::read(&scenario).unwrap(), scenario_text);
    assert_eq!(
        std::fs::read(&shard_copy).unwrap(),
        std::fs::read(&shard).unwrap()
    );

    // A report folder holding the input under a name the report writes: refused before
    // anything is written, the input unchanged.
    let folder = work.path().join("r");
    std::fs::create_dir(&folder).unwrap();
    let inside = folder.join("static.csv");
    std::fs::copy(WELL_XX1_TOML, &inside).unwrap();
    let stderr = common::refused(
        work.path(),
        &[
            "static",
            inside.to_str().unwrap(),
            "--out",
            folder.to_str().unwrap(),
        ],
        2,
    );
    assert_all(
        &stderr,
        &["--out DIR", "static.csv", "an input of this command"],
    );
    assert_eq!(common::file_names(&folder), ["static.csv"]);
    assert_eq!(std::fs::read(&inside).unwrap(), scenario_text);
}

// ------------------------------------------- class 7: a failing output path writes nothing

#[test]
fn a_bad_output_path_is_refused_before_any_work_and_nothing_is_written() {
    let work = tempfile::tempdir().unwrap();
    let s = WELL_XX1_TOML;
    let bhas = repo("scenarios/well-xx1-bhas.toml").display().to_string();
    let folder = work.path().join("a-folder");
    std::fs::create_dir(&folder).unwrap();
    let file = write_file(work.path(), "a-file", "x");
    let under = file.join("x.json");
    let out = work.path().join("out");
    let o = out.to_str().unwrap();
    let lab = common::shared_data_dir().join("lab-sliding-friction.csv");
    let l = lab.to_str().unwrap();
    for json in [folder.to_str().unwrap(), under.to_str().unwrap()] {
        for args in [
            vec!["static", s, "--out", o, "--json", json],
            vec![
                "simulate",
                s,
                "--out",
                o,
                "--json",
                json,
                "--duration",
                "0.2",
            ],
            vec!["modes", s, "--out", o, "--json", json],
            vec!["optimize", s, "--out", o, "--json", json],
            vec!["plan", s, "--out", o, "--json", json],
            vec!["compare", &bhas, "--out", o, "--json", json],
            vec!["calibrate", "dr", l, "--out", o, "--json", json],
            vec!["bench", s, "--json", json],
        ] {
            let stderr = common::refused(work.path(), &args, 2);
            assert!(stderr.contains("--json"), "{args:?}: {stderr}");
            assert!(!out.exists(), "{args:?} wrote {o}");
        }
    }
    // A report folder that is a file, and one under a file.
    for dir in [file.clone(), file.join("r")] {
        let stderr = common::refused(
            work.path(),
            &["static", s, "--out", dir.to_str().unwrap()],
            2,
        );
        assert!(stderr.contains("--out DIR"), "{stderr}");
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");
}

// ---------------------------------------------------------- class 5: log inconsistencies

/// A time log file with curves `mnemonics` (after Time) and `rows` (time, values), and a
/// `<direction>` when given.
fn time_log(uid_well: &str, direction: Option<&str>, mnemonics: &str, rows: &[&str]) -> String {
    let units = mnemonics
        .split(',')
        .map(|m| if m == "HKLD" { "kN" } else { "m" })
        .collect::<Vec<_>>()
        .join(",");
    let data: String = rows
        .iter()
        .map(|r| format!("      <data>{r}</data>\n"))
        .collect();
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<logs xmlns=\"http://www.witsml.org/schemas/1series\" version=\"1.4.1.1\">\n  <log uidWell=\"{uid_well}\" uidWellbore=\"b1\" uid=\"L1\">\n    <name>TestTime</name><indexType>date time</indexType>{}<indexCurve>Time</indexCurve><nullValue>-999.25</nullValue>\n    <logData><mnemonicList>Time,{mnemonics}</mnemonicList><unitList>unitless,{units}</unitList>\n{data}    </logData>\n  </log>\n</logs>\n",
        direction.map_or(String::new(), |d| format!("<direction>{d}</direction>"))
    )
}

const T0: &str = "2016-10-05T01:00:00.000Z";
const T1: &str = "2016-10-05T01:00:15.000Z";
const T2: &str = "2016-10-05T01:00:30.000Z";

#[test]
fn log_inconsistencies_are_refused_naming_file_rows_and_mnemonic() {
    // Rows out of order in an increasing part (and with no direction, the WITSML default).
    for direction in [Some("increasing"), None] {
        let text = time_log(
            "w1",
            direction,
            "HKLD,BITDEP",
            &[
                &format!("{T0},700,100"),
                &format!("{T2},700,110"),
                &format!("{T1},700,105"),
            ],
        );
        let e = parse_log("a.xml", &text).unwrap_err().to_string();
        assert_all(
            &e,
            &[
                "a.xml:8:",
                "<logData/data>",
                "rows out of order in a log whose direction is increasing",
                "Time `2016-10-05T01:00:15.000Z` comes after line 7's 2016-10-05T01:00:30",
            ],
        );
    }
    // A decreasing part in decreasing order is read (and sorted); out of order it is refused.
    let down = time_log(
        "w1",
        Some("decreasing"),
        "HKLD,BITDEP",
        &[
            &format!("{T2},700,110"),
            &format!("{T1},700,105"),
            &format!("{T0},700,100"),
        ],
    );
    assert_eq!(
        parse_log("d.xml", &down)
            .unwrap()
            .curve("BITDEP")
            .unwrap()
            .values,
        [100.0, 105.0, 110.0]
    );
    let wrong = time_log(
        "w1",
        Some("decreasing"),
        "HKLD,BITDEP",
        &[&format!("{T0},700,100"), &format!("{T1},700,105")],
    );
    assert_all(
        &parse_log("d.xml", &wrong).unwrap_err().to_string(),
        &["d.xml:7:", "direction is decreasing"],
    );

    // A duplicated mnemonic.
    let dup = time_log(
        "w1",
        None,
        "HKLD,BITDEP,HKLD",
        &[&format!("{T0},700,100,650")],
    );
    assert_all(
        &parse_log("m.xml", &dup).unwrap_err().to_string(),
        &[
            "m.xml:5:",
            "<logData/mnemonicList>",
            "mnemonic HKLD is listed twice (columns 2 and 4)",
        ],
    );

    // Two parts sharing a stamp: the same values are merged (and counted); different ones are
    // refused naming both rows, in either order of the files.
    let dir = tempfile::tempdir().unwrap();
    let first = write_file(
        dir.path(),
        "p1.xml",
        &time_log(
            "w1",
            None,
            "HKLD,BITDEP",
            &[&format!("{T0},700,100"), &format!("{T1},701,105")],
        ),
    );
    let same = write_file(
        dir.path(),
        "p2.xml",
        &time_log(
            "w1",
            None,
            "HKLD,BITDEP",
            &[&format!("{T1},701,105"), &format!("{T2},702,110")],
        ),
    );
    let joined = hotadvisor::witsml::read_log_files(&[same.clone(), first.clone()]).unwrap();
    assert_eq!(joined.index.len(), 3);
    assert_eq!(joined.repeated_rows_dropped, 1);
    // A reading missing in one part is no conflict: the other part's reading is kept.
    let gap = write_file(
        dir.path(),
        "p3.xml",
        &time_log(
            "w1",
            None,
            "HKLD,BITDEP",
            &[&format!("{T1},-999.25,105"), &format!("{T2},702,110")],
        ),
    );
    let joined = hotadvisor::witsml::read_log_files(&[gap, first.clone()]).unwrap();
    assert_eq!(joined.curve("HKLD").unwrap().values, [700.0, 701.0, 702.0]);
    let other = write_file(
        dir.path(),
        "p4.xml",
        &time_log(
            "w1",
            None,
            "HKLD,BITDEP",
            &[&format!("{T1},720,105"), &format!("{T2},702,110")],
        ),
    );
    for files in [
        [first.clone(), other.clone()],
        [other.clone(), first.clone()],
    ] {
        let e = hotadvisor::witsml::read_log_files(&files)
            .unwrap_err()
            .to_string();
        assert_all(
            &e,
            &[
                "curve HKLD as 701 at",
                "p1.xml:7",
                "720 at",
                "p4.xml:6",
                "2016-10-05T01:00:15",
                "remove one of the rows",
            ],
        );
    }
}

#[test]
fn nan_and_inf_readings_are_counted_printed_and_recorded_in_the_json() {
    let depth_log = |rows: &str| {
        format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<logs xmlns=\"http://www.witsml.org/schemas/1series\" version=\"1.4.1.1\">\n  <log uidWell=\"w1\" uidWellbore=\"b1\" uid=\"D1\">\n    <name>Depth</name><indexType>measured depth</indexType><indexCurve>DEPT</indexCurve>\n    <logData><mnemonicList>DEPT,HKLD</mnemonicList><unitList>m,kN</unitList>\n{rows}    </logData>\n  </log>\n</logs>\n"
        )
    };
    let rows: String = (0..8)
        .map(|k| {
            let value = match k {
                2 => "NaN".to_string(),
                5 => "INF".to_string(),
                _ => format!("{}", 760 - 5 * k),
            };
            format!("      <data>{},{value}</data>\n", 3000 + 50 * k)
        })
        .collect();
    let text = depth_log(&rows);
    let log = parse_log("n.xml", &text).unwrap();
    assert_eq!(
        log.warnings,
        ["n.xml: 2 NaN/INF value(s) of curve HKLD (the first at line 8) read as missing"]
    );
    let dir = tempfile::tempdir().unwrap();
    let path = write_file(dir.path(), "n.xml", &text);
    let out = dir.path().join("v");
    let validate = |log: &Path| {
        [
            "validate",
            WELL_XX1_TOML,
            "--measured",
            log.to_str().unwrap(),
            "--schemes",
            "coulomb",
            "--out",
            out.to_str().unwrap(),
        ]
        .map(str::to_string)
    };
    let v = json_run(dir.path(), &validate(&path).each_ref().map(String::as_str));
    let warnings = v["log_warnings"]
        .as_array()
        .unwrap_or_else(|| panic!("no log_warnings: {v}"));
    assert_eq!(warnings.len(), 1);
    assert!(warnings[0]
        .as_str()
        .unwrap()
        .contains("2 NaN/INF value(s) of curve HKLD"));
    let printed = common::succeed(hotadvisor(dir.path()).args(validate(&path)));
    let stderr = String::from_utf8_lossy(&printed.stderr).into_owned();
    assert!(
        stderr.contains("n.xml: 2 NaN/INF value(s) of curve HKLD"),
        "not printed: {stderr}"
    );
    // A clean log has no such key (so clean runs' JSON is unchanged).
    let clean = write_file(
        dir.path(),
        "c.xml",
        &depth_log(&rows.replace("NaN", "750").replace("INF", "735")),
    );
    let v = json_run(dir.path(), &validate(&clean).each_ref().map(String::as_str));
    assert!(v.get("log_warnings").is_none(), "{v}");
}

// ------------------------------------------------------------ class 6: the right cause

#[test]
fn messages_name_the_right_cause() {
    let dir = tempfile::tempdir().unwrap();
    // A bit-depth curve with no reading: named, with the curves that have readings.
    let nulls = write_file(
        dir.path(),
        "nulls.xml",
        &time_log(
            "w1",
            None,
            "HKLD,BITDEP,FLOWIN",
            &[
                &format!("{T0},700,-999.25,0"),
                &format!("{T1},701,-999.25,0"),
            ],
        ),
    );
    fails_with(
        dir.path(),
        &[
            "calibrate",
            "friction-factor",
            WELL_XX1_TOML,
            "--measured",
            nulls.to_str().unwrap(),
        ],
        &[
            "nulls.xml",
            "its bit-depth curve BITDEP has no reading on any of its 2 rows",
            "curves with readings: HKLD, FLOWIN",
        ],
    );
    // Two parts of one log uid from different wells.
    let a = write_file(
        dir.path(),
        "a.xml",
        &time_log("well-A", None, "HKLD,BITDEP", &[&format!("{T0},700,100")]),
    );
    let b = write_file(
        dir.path(),
        "b.xml",
        &time_log("well-B", None, "HKLD,BITDEP", &[&format!("{T1},700,100")]),
    );
    fails_with(
        dir.path(),
        &[
            "calibrate",
            "friction-factor",
            WELL_XX1_TOML,
            "--measured",
            a.to_str().unwrap(),
            b.to_str().unwrap(),
        ],
        &["whose uidWell differs", "uidWell well-A", "uidWell well-B"],
    );
    // The plan's step, by flag and by key with its line, and the count it would give.
    fails_with(
        dir.path(),
        &["plan", WELL_XX1_TOML, "--from", "2900", "--step", "1e-9"],
        &[
            "--step: a step of ",
            "gives 878",
            "bit depths",
            "give a step of at least",
        ],
    );
    let text = std::fs::read_to_string(WELL_XX1_TOML).unwrap();
    assert!(
        text.contains("depths = 10"),
        "well-xx1 has no `depths = 10` line"
    );
    let stepped = write_file(
        dir.path(),
        "step.toml",
        &text.replace("depths = 10", "step = 0.5"),
    );
    let line = text
        .lines()
        .position(|l| l.trim_start().starts_with("depths = 10"))
        .unwrap()
        + 1;
    let stderr = fails_with(
        dir.path(),
        &["plan", stepped.to_str().unwrap()],
        &[
            &format!("step.toml:{line}: plan.step: a step of 0.5 m"),
            "bit depths",
        ],
    );
    assert!(!stderr.contains("plan.depths"), "{stderr}");
}
