//! The seam through the CLI (issue 13 §1, §3): the `spm-tanker` case with
//! its vessel's masses and Table 6.1 drift given as a `HydroDb`
//! (`[vessel] hydrodb = "…json"`, no `[drift] qtf`) gives the same
//! equilibria, stability and simulation records as the CSV-fed case — byte
//! for byte (the database holds the same numbers about G, so nothing is
//! recomputed). 40 min simulated instead of 2 h to keep the test short.

use crate::common;

use std::path::Path;

use serde_json::Value;

fn case_text(with_db: bool) -> String {
    let data = common::examples_dir().join("data");
    let d = data.to_str().expect("UTF-8 path");
    let text = std::fs::read_to_string(common::examples_dir().join("spm-tanker.toml")).unwrap();
    let mut text = text
        .replace("\"data/", &format!("\"{d}/"))
        .replace("duration_s = 7200.0", "duration_s = 2400.0")
        .replace("transient_s = 3600.0", "transient_s = 1200.0");
    if with_db {
        let qtf = format!("qtf = \"{d}/wichers-qtf-table-6-1.csv\"\n");
        assert!(text.contains(&qtf));
        text = text.replace(&qtf, "").replace(
            "loading_condition = \"intermediate\"\n",
            "loading_condition = \"intermediate\"\nhydrodb = \"table-6-1.json\"\n",
        );
    }
    text
}

fn run(dir: &Path, with_db: bool) -> Value {
    std::fs::write(dir.join("case.toml"), case_text(with_db)).unwrap();
    let out = dir.join("out");
    let o = common::moorsim(&[
        "run",
        dir.join("case.toml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", common::text(&o));
    common::read_summary(&out)
}

#[test]
fn spm_tanker_through_a_hydrodb_reproduces_the_csv_fed_results() {
    let csv_dir = common::scratch("seam-csv");
    let db_dir = common::scratch("seam-db");
    let db = moorsim_sim::wichers_tanker::table_6_1_hydrodb().unwrap();
    std::fs::write(db_dir.join("table-6-1.json"), db.to_json().unwrap()).unwrap();
    let a = run(&csv_dir, false);
    let b = run(&db_dir, true);
    for env in ["env1", "env2", "env3"] {
        let (x, y) = (common::load_case(&a, env), common::load_case(&b, env));
        for analysis in ["equilibrium", "stability", "simulate"] {
            let (mut p, mut q) = (x[analysis].clone(), y[analysis].clone());
            // Where the inputs came from differs, by design.
            let from = p["vessel_inputs"]["drift"].as_str().unwrap_or("");
            assert!(from.starts_with("drift.qtf "), "{from}");
            assert_eq!(q["vessel_inputs"]["drift_method"], "wichers_table_6_1");
            assert_eq!(q["vessel_inputs"]["added_masses"], "A(0) of the database");
            for v in [&mut p, &mut q] {
                if let Some(o) = v.as_object_mut() {
                    o.remove("vessel_inputs");
                }
            }
            assert!(
                p.is_object() && !p.as_object().unwrap().is_empty(),
                "{env} {analysis}"
            );
            assert_eq!(p, q, "{env} {analysis}");
        }
        let rec = |dir: &Path| std::fs::read(dir.join("out").join(env).join("simulation.csv")).unwrap();
        assert!(rec(&csv_dir) == rec(&db_dir), "{env}: simulation.csv differs");
    }
}

/// A database and `[drift] qtf` together, two databases, and a drift
/// method the database does not have: errors naming the keys.
#[test]
fn database_key_errors() {
    let dir = common::scratch("seam-errors");
    let db = moorsim_sim::wichers_tanker::table_6_1_hydrodb().unwrap();
    std::fs::write(dir.join("table-6-1.json"), db.to_json().unwrap()).unwrap();
    let base = case_text(true);
    for (edit, expect) in [
        (
            base.replace(
                "[drift]\n",
                &format!(
                    "[drift]\nqtf = \"{}/wichers-qtf-table-6-1.csv\"\n",
                    common::examples_dir().join("data").display()
                ),
            ),
            "drift.qtf",
        ),
        (
            base.replace(
                "hydrodb = \"table-6-1.json\"\n",
                "hydrodb = \"table-6-1.json\"\nwamit = \"x\"\n",
            ),
            "give one database",
        ),
        (
            base.replace(
                "hydrodb = \"table-6-1.json\"\n",
                "hydrodb = \"table-6-1.json\"\ndrift_method = \"near_field\"\n",
            ),
            "no `near_field` mean drift table (present: wichers_table_6_1)",
        ),
        (
            case_text(false).replace(
                "loading_condition = \"intermediate\"\n",
                "loading_condition = \"intermediate\"\ndrift_method = \"far_field\"\n",
            ),
            "vessel.drift_method",
        ),
    ] {
        std::fs::write(dir.join("case.toml"), edit).unwrap();
        let out = dir.join("out");
        let _ = std::fs::remove_dir_all(&out);
        let o = common::moorsim(&[
            "run",
            dir.join("case.toml").to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        let msg = common::text(&o);
        assert!(!o.status.success(), "{expect}: should fail");
        assert!(msg.contains(expect), "expected `{expect}` in: {msg}");
    }
}
