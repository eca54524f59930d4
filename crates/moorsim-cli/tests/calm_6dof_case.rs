//! `[analysis.cummins] buoy_hydrodb` (the two-body CALM buoy, issue 16): a
//! missing, absent, unreadable or wrong-depth buoy database is refused
//! before anything costly is built, with a message that names the key, the
//! case file's line and the database file.

use crate::common;

use common::{examples_dir, moorsim, scratch, text};

/// Run the `calm-buoy-6dof` example with `edit` applied to its text (from,
/// to) in `dir` (with the example's data files); its output.
fn run_edited(dir: &std::path::Path, from: &str, to: &str) -> String {
    let case = std::fs::read_to_string(examples_dir().join("calm-buoy-6dof.toml")).unwrap();
    assert!(
        case.contains(from),
        "`{from}` is not in calm-buoy-6dof.toml any more"
    );
    let path = dir.join("calm.toml");
    std::fs::write(&path, case.replace(from, to)).unwrap();
    let o = moorsim(&[
        "run",
        path.to_str().unwrap(),
        "--out",
        dir.join("out").to_str().unwrap(),
    ]);
    assert!(!o.status.success(), "accepted: {}", text(&o));
    text(&o)
}

#[test]
fn a_missing_or_wrong_buoy_database_names_the_key_and_the_file() {
    let dir = scratch("calm-6dof-case");
    common::copy_example_data(&dir);
    let line = "buoy_hydrodb = \"data/calm-buoy-16m.hydrodb.json\"";
    let absent = run_edited(&dir, line, "");
    assert!(
        absent.contains("calm.toml") && absent.contains("analysis.cummins.buoy_hydrodb"),
        "{absent}"
    );
    let missing = run_edited(&dir, line, "buoy_hydrodb = \"data/nope.hydrodb.json\"");
    assert!(
        missing.contains("analysis.cummins.buoy_hydrodb") && missing.contains("data/nope.hydrodb.json"),
        "{missing}"
    );
    let not_a_db = run_edited(&dir, line, "buoy_hydrodb = \"data/calm-buoy-16m-bem.toml\"");
    assert!(
        not_a_db.contains("analysis.cummins.buoy_hydrodb")
            && not_a_db.contains("data/calm-buoy-16m-bem.toml")
            && not_a_db.contains("not a moorsim HydroDb"),
        "{not_a_db}"
    );
    // The buoy solved in another depth than the case's (and the tanker's).
    let db = std::fs::read_to_string(dir.join("data/calm-buoy-16m.hydrodb.json")).unwrap();
    let deeper = db.replacen("\"water_depth_m\":82.5", "\"water_depth_m\":100.0", 1);
    assert_ne!(db, deeper);
    std::fs::write(dir.join("data/deeper.hydrodb.json"), deeper).unwrap();
    let depth = run_edited(&dir, line, "buoy_hydrodb = \"data/deeper.hydrodb.json\"");
    assert!(
        depth.contains("analysis.cummins.buoy_hydrodb")
            && depth.contains("deeper.hydrodb.json")
            && depth.contains("water depth 100 m but the case's is 82.5 m"),
        "{depth}"
    );
    std::fs::remove_dir_all(&dir).ok();
}
