//! The surge analyses through a `HydroDb` (issue 13, surge side): the
//! Table 4.1 and §4.3 cases with the vessel's M and a11 (Table 2.1) and the
//! Table 2.3 drift QTF given as a database (`[vessel] hydrodb`, no
//! `[drift] qtf`) give the CSV-fed summaries exactly (the same numbers
//! through the same interpolants); a database computed in the case by
//! `[analysis.bem]` feeds `[analysis.surge_spectral]`; key errors are named.

use crate::common;

use std::path::Path;

use moorsim_hydro::{HydroDb, MeanDriftTable};
use serde_json::Value;

/// Wichers (1988) Table 2.1, loaded: M = 24553 tf·s²/m, a11 = 1594 tf·s²/m
/// (the numbers of examples/data/wichers-tanker.toml).
const MASS_KG: f64 = 2.407827e8;
const A11_KG: f64 = 1.563180e7;

/// A database of M, a11 and the head-sea surge QTF of `qtf_csv`.
fn table_db(qtf_csv: &str, depth_m: f64) -> HydroDb {
    let text = std::fs::read_to_string(common::examples_dir().join("data").join(qtf_csv)).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("omega") && !l.trim().is_empty())
        .map(|l| l.split(',').map(|x| x.trim().parse().unwrap()).collect())
        .collect();
    let omega: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert!(rows.iter().all(|r| r[1] == 180.0));
    let mut db = HydroDb::new("wichers-tables", "Table 2.1 + 2.3", omega.clone(), vec![180.0]);
    db.water_depth_m = Some(depth_m);
    db.g_m_s2 = 9.81;
    for i in 0..3 {
        db.mass_matrix[i][i] = MASS_KG;
    }
    let mut a = [[0.0; 6]; 6];
    a[0][0] = A11_KG;
    db.added_mass = vec![a; omega.len()];
    db.added_mass_zero_frequency = Some(a);
    db.mean_drift = vec![MeanDriftTable {
        method: "wichers_table_2_3".into(),
        values: vec![rows.iter().map(|r| [r[2], 0.0, 0.0, 0.0, 0.0, 0.0]).collect()],
    }];
    db
}

fn case_text(example: &str, qtf_csv: &str, with_db: bool) -> String {
    let data = common::examples_dir().join("data");
    let d = data.to_str().expect("UTF-8 path");
    let text = std::fs::read_to_string(common::examples_dir().join(format!("{example}.toml"))).unwrap();
    let mut text = text
        .replace("\"data/", &format!("\"{d}/"))
        .replace("duration_s = 9000.0", "duration_s = 2400.0")
        .replace("transient_s = 3600.0", "transient_s = 600.0");
    if with_db {
        let qtf = format!("qtf = \"{d}/{qtf_csv}\"\n");
        assert!(text.contains(&qtf));
        text = text.replace(&qtf, "").replace(
            "loading_condition = \"loaded\"\n",
            "loading_condition = \"loaded\"\nhydrodb = \"tables.json\"\n",
        );
    }
    text
}

fn run(dir: &Path, text: &str) -> std::process::Output {
    std::fs::write(dir.join("case.toml"), text).unwrap();
    let out = dir.join("out");
    let _ = std::fs::remove_dir_all(&out);
    common::moorsim(&[
        "run",
        dir.join("case.toml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ])
}

fn summary(dir: &Path, text: &str) -> Value {
    let o = run(dir, text);
    assert!(o.status.success(), "{}", common::text(&o));
    common::read_summary(&dir.join("out"))
}

#[test]
fn surge_analyses_through_a_hydrodb_reproduce_the_csv_fed_results() {
    for (example, qtf, depth, cases, analyses) in [
        (
            "wichers-table-4-1",
            "wichers-qtf-206m.csv",
            206.0,
            &["spectrum-1", "spectrum-4"][..],
            &["surge_spectral"][..],
        ),
        (
            "wichers-surge-current",
            "wichers-qtf-82m.csv",
            82.5,
            &[
                "no-current",
                "current-1.03",
                "no-current-aranha",
                "current-1.03-aranha",
            ][..],
            &["surge_spectral", "surge_time"][..],
        ),
    ] {
        let csv_dir = common::scratch(&format!("surge-seam-csv-{example}"));
        let db_dir = common::scratch(&format!("surge-seam-db-{example}"));
        std::fs::write(
            db_dir.join("tables.json"),
            table_db(qtf, depth).to_json().unwrap(),
        )
        .unwrap();
        let a = summary(&csv_dir, &case_text(example, qtf, false));
        let b = summary(&db_dir, &case_text(example, qtf, true));
        for lc in cases {
            for analysis in analyses {
                let (mut p, mut q) = (
                    common::load_case(&a, lc)[*analysis].clone(),
                    common::load_case(&b, lc)[*analysis].clone(),
                );
                let (vp, vq) = (p["vessel_inputs"].clone(), q["vessel_inputs"].clone());
                assert!(vp["drift"].as_str().unwrap().starts_with("drift.qtf "), "{vp}");
                assert_eq!(vq["drift"], "database mean drift `wichers_table_2_3`", "{vq}");
                assert_eq!(vq["masses"], "database mass matrix");
                for k in ["mass_kg", "a11_kg", "drift_damping", "composition"] {
                    assert_eq!(vp[k], vq[k], "{example} {lc} {analysis} {k}");
                }
                for v in [&mut p, &mut q] {
                    v.as_object_mut().unwrap().remove("vessel_inputs");
                }
                assert!(p.as_object().unwrap().len() > 5, "{example} {lc} {analysis}");
                assert_eq!(p, q, "{example} {lc} {analysis}");
            }
        }
    }
}

/// The database's depth against the case's, `[drift] qtf` beside a
/// database, `hydrodb` damping without a stored table, a heading the
/// database lacks, and a database key in a vessel file: errors name them.
#[test]
fn surge_database_errors_name_the_keys() {
    let dir = common::scratch("surge-db-errors");
    let (example, qtf) = ("wichers-table-4-1", "wichers-qtf-206m.csv");
    std::fs::write(dir.join("tables.json"), table_db(qtf, 206.0).to_json().unwrap()).unwrap();
    let base = case_text(example, qtf, true);
    let vessel_file = std::fs::read_to_string(common::examples_dir().join("data/wichers-tanker.toml"))
        .unwrap()
        .replace(
            "[loading_condition.loaded]\n",
            "[loading_condition.loaded]\ndrift_method = \"far_field\"\n",
        );
    std::fs::write(dir.join("vessel.toml"), vessel_file).unwrap();
    let data = common::examples_dir().join("data");
    for (edit, expect) in [
        (
            base.replace("water_depth_m = 206.0", "water_depth_m = 82.5"),
            "water depth 206 m but the case's environment.water_depth_m is 82.5 m",
        ),
        (
            base.replace(
                "[drift]\n",
                &format!("[drift]\nqtf = \"{}/{qtf}\"\n", data.display()),
            ),
            "drift.qtf",
        ),
        (
            base.replace("[drift]\n", "[drift]\ndamping_model = \"hydrodb\"\n")
                .replace("damping_table = ", "# damping_table = "),
            "stores no surge wave drift damping",
        ),
        (
            base.replace("direction_deg = 180.0", "direction_deg = 0.0"),
            "relative heading 0°",
        ),
        (
            case_text(example, qtf, false).replace(
                &format!("file = \"{}/wichers-tanker.toml\"", data.display()),
                "file = \"vessel.toml\"",
            ),
            "sets `drift_method`, which is read only from the case's [vessel] table",
        ),
    ] {
        let o = run(&dir, &edit);
        let msg = common::text(&o);
        assert!(!o.status.success(), "{expect}: should fail");
        assert!(msg.contains(expect), "expected `{expect}` in: {msg}");
    }
}

/// A database computed in the case (`[analysis.bem]`, a coarse box barge in
/// head seas) feeds `[analysis.surge_spectral]`: M from the mesh's
/// displacement (ρ L B T = 1025 · 40 · 10 · 5 kg, exact for a box; the
/// panel method's volume of a box is exact to round-off), a11 from A at the
/// lowest frequency, the far-field drift and Aranha's damping from it.
#[test]
fn a_computed_database_feeds_the_surge_analysis() {
    let dir = common::scratch("surge-chain");
    let text = r#"
title = "box barge: panel method then slow surge"
[environment]
water_depth_m = "infinite"
rho_kg_m3 = 1025.0
g_m_s2 = 9.81
[environment.waves]
spectrum = "pierson-moskowitz"
hs_m = 2.0
tp_s = 7.85
direction_deg = 180.0
[body]
mesh = { type = "box", length_m = 40.0, beam_m = 10.0, draft_m = 5.0, panels_along = 12, panels_across = 4, panels_depth = 3 }
cog_m = [0.0, 0.0, -1.0]
radii_of_gyration_m = [3.5, 11.5, 11.5]
[analysis.bem]
omega_rad_s = [0.3, 0.5, 0.7, 0.9, 1.2, 1.6, 2.0]
headings_deg = [180.0]
drift = ["far_field"]
[mooring]
surge_stiffness_n_m = 2.0e4
[damping]
surge_linear_n_s_m = 2.0e4
[analysis.surge_spectral]
record_duration_s = 3600.0
"#;
    let s = summary(&dir, text);
    let lc = &s["load_cases"][0];
    let v = &lc["surge_spectral"]["vessel_inputs"];
    assert_eq!(v["database_file"], "computed in this case", "{v}");
    assert_eq!(v["drift"], "database mean drift `far_field`");
    assert_eq!(v["drift_damping"], "aranha");
    let mass = common::num(&v["mass_kg"]);
    assert!((mass - 1025.0 * 2000.0).abs() < 1e-6 * mass, "{mass}");
    let sigma = common::num(&lc["surge_spectral"]["sigma_m"]);
    assert!(sigma.is_finite() && sigma > 0.0, "{sigma}");
}

/// `[analysis.bem] drift_damping_speed_m_s` computes the wave drift damping
/// by the low-speed panel method (issue 17) into the database
/// (`wave_drift_damping`, method "panel_low_speed_double_body": the default
/// basis flow), and the surge analysis
/// of the same case uses it (the database's damping, not Aranha's). Session
/// 10 tried a box barge, whose spectral mean B̄₁ is negative by physics
/// (past its heave/pitch drift peak, docs/validation/bem.md), which the
/// surge analysis refuses; this is the tanker of `wichers-drift-damping`
/// (reduced as in tests/reproducible.rs: 12 × 4 panels per half, 13 ω, head
/// seas) in Table 4.1's spectrum 1 (Hs 12.5 m, T1 14.1 s), whose B̄₁ > 0.
/// Independent reference: the hand integral 2∫S(ω)D(ω)dω of the computed
/// database's own table (PM spectrum written out here; D linear in ω and
/// held outside the table, as the analysis reads it; trapezoid on 20000
/// steps over 0.1–4 rad/s). The analysis integrates adaptively over the
/// spectrum's band (1e-8 of the variance left out): tolerance 0.1 %.
#[test]
fn a_computed_wave_drift_damping_feeds_the_surge_analysis() {
    let dir = common::scratch("surge-chain-b1");
    common::copy_example_data(&dir);
    let full = std::fs::read_to_string(common::examples_dir().join("wichers-drift-damping.toml")).unwrap();
    let mut root: toml::Table = full
        .replace(
            "panels_along = 24, panels_girth = 6",
            "panels_along = 12, panels_girth = 4",
        )
        .parse()
        .unwrap();
    let cases = root.get_mut("load_case").and_then(|c| c.as_array_mut()).unwrap();
    cases.truncate(1);
    let path = dir.join("b1.toml");
    std::fs::write(&path, toml::to_string(&root).unwrap()).unwrap();
    let out = dir.join("b1-out");
    let o = common::moorsim(&["run", path.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", common::text(&o));
    let s = common::read_summary(&out);
    let lc = &s["load_cases"][0];
    let v = &lc["surge_spectral"]["vessel_inputs"];
    assert_eq!(v["drift_damping"], "hydrodb", "{v}");
    let db: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("spectrum-1/hydrodb.json")).unwrap()).unwrap();
    let b1 = &db["wave_drift_damping"][0];
    assert_eq!(b1["method"], "panel_low_speed_double_body", "{b1}");
    // the default basis flow, recorded in the summary (dd18c)
    let t = &lc["bem"]["wave_drift_damping"];
    assert_eq!(t["basis_flow"], "double_body", "{t}");
    // the lid-less O(τ) solve's first irregular frequency: the interior mode
    // (1,1) of the waterplane's box, 310 × 47.2 × 18.9 m (Table 2.1's hull)
    // → ω² = gk coth kT, k = π√(1/L² + 1/B²): 0.879 rad/s; the coarse mesh's
    // waterline vertices lie on the same offsets (1 %); 0.9, 1.0 and 1.1 rad/s
    // lie above it and are named on stderr
    let w_irr = common::num(&t["irregular_frequency_estimate_rad_s"]);
    assert!((w_irr / 0.879 - 1.0).abs() < 0.01, "{w_irr}");
    let err = common::text(&o);
    assert!(
        err.contains("first irregular frequency") && err.contains("ω = 0.9, 1, 1.1 rad/s"),
        "{err}"
    );
    assert!(t.get("free_surface_mesh").is_some(), "{t}");
    let w: Vec<f64> = db["omega_rad_s"]
        .as_array()
        .unwrap()
        .iter()
        .map(common::num)
        .collect();
    let d: Vec<f64> = b1["values"][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| common::num(&r[0]))
        .collect();
    let (hs, t1) = (12.5_f64, 14.1_f64);
    let bb = (2.0 * std::f64::consts::PI / 1.225_416_702_465_177_6_f64).powi(4) / t1.powi(4);
    let aa = bb * hs * hs / 4.0;
    let dl = |x: f64| {
        if x <= w[0] {
            return d[0];
        }
        match w.windows(2).position(|p| x < p[1]) {
            Some(i) => d[i] + (x - w[i]) / (w[i + 1] - w[i]) * (d[i + 1] - d[i]),
            None => d[d.len() - 1],
        }
    };
    let (lo, hi, n) = (0.1, 4.0, 20_000);
    let dx = (hi - lo) / n as f64;
    let hand: f64 = (0..=n)
        .map(|k| {
            let x = lo + k as f64 * dx;
            let wt = if k == 0 || k == n { 0.5 } else { 1.0 };
            wt * dx * 2.0 * aa / x.powi(5) * (-bb / x.powi(4)).exp() * dl(x)
        })
        .sum();
    let mean = common::num(&lc["surge_spectral"]["mean_drift_damping_n_s_m"]);
    println!("tanker (12 x 4): mean drift damping {mean:.1} N s/m, hand {hand:.1}");
    assert!(hand > 0.0, "{hand}");
    assert!((mean - hand).abs() <= 1e-3 * hand, "{mean} vs {hand}");
    std::fs::remove_dir_all(&dir).ok();
}
