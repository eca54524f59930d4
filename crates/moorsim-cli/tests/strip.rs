//! End-to-end tests of `[analysis.strip]`.

use crate::common;

use std::path::PathBuf;

use common::{moorsim, read_summary as summary, scratch};

/// An output directory that does not exist yet.
fn out_dir(name: &str) -> PathBuf {
    scratch(&format!("strip-{name}")).join("out")
}

/// (success, stderr) of a run.
fn run(args: &[&str]) -> (bool, String) {
    let o = moorsim(args);
    (o.status.success(), String::from_utf8_lossy(&o.stderr).to_string())
}

/// Write `text` with the box offsets (monotone or not) and run it:
/// (success, stderr, output directory).
fn run_box_case(name: &str, text: &str, offsets_monotone: bool) -> (bool, String, PathBuf) {
    let d = write_case(name, text, &[("box.csv", &box_offsets(offsets_monotone))]);
    let out = out_dir(name);
    let (ok, err) = run(&[
        "run",
        d.join("case.toml").to_str().expect("utf8"),
        "--out",
        out.to_str().expect("utf8"),
    ]);
    (ok, err, out)
}

/// A case directory with `case.toml` and the data `files`.
fn write_case(name: &str, text: &str, files: &[(&str, &str)]) -> PathBuf {
    let d = scratch(&format!("strip-case-{name}"));
    for (f, t) in files {
        std::fs::write(d.join(f), t).expect("write");
    }
    std::fs::write(d.join("case.toml"), text).expect("write");
    d
}

const BOX_CASE: &str = r#"title = "box barge"
[hull]
offsets = "box.csv"
draft_m = 2.0
kg_m = 2.0
[environment]
water_depth_m = "infinite"
[analysis.strip]
speeds_m_s = [0.0]
headings_deg = [180.0, 90.0]
omega_min_rad_s = 0.2
omega_max_rad_s = 1.2
omega_count = 6
roll_damping_ratio = 0.05
"#;

fn box_offsets(order_ok: bool) -> String {
    let mut s = String::from("x_m, z_m, half_breadth_m\n");
    for x in [-20.0, -10.0, 0.0, 10.0, 20.0] {
        if order_ok {
            s += &format!("{x}, 0.0, 5.0\n{x}, 1.0, 5.0\n{x}, 3.0, 5.0\n");
        } else {
            s += &format!("{x}, 0.0, 5.0\n{x}, 3.0, 5.0\n{x}, 1.0, 5.0\n");
        }
    }
    s
}

/// A box barge from an offsets file: long-wave heave and pitch RAOs → 1 and
/// K in head seas; the HydroDb and WAMIT files are written.
#[test]
fn box_barge_from_offsets() {
    let (ok, err, out) = run_box_case("box", BOX_CASE, true);
    assert!(ok, "{err}");
    let s = summary(&out);
    let strip = &s["load_cases"][0]["strip"];
    let heave = strip["rao"]["speeds"][0]["amplitude"]["heave"][0][0]
        .as_f64()
        .expect("heave");
    let pitch = strip["rao"]["speeds"][0]["amplitude"]["pitch"][0][0]
        .as_f64()
        .expect("pitch");
    let k = 0.2f64 * 0.2 / 9.81;
    println!("box ω=0.2 head seas: heave {heave:.4} pitch/K {:.4}", pitch / k);
    assert!((heave - 1.0).abs() < 0.03);
    assert!((pitch / k - 1.0).abs() < 0.06);
    // volume of the box: 40 m × 10 m × 2 m
    assert!((strip["volume_m3"].as_f64().expect("v") / 800.0 - 1.0).abs() < 1e-9);
    let lc = out.join(s["load_cases"][0]["name"].as_str().unwrap_or(""));
    let base = if lc.join("hydrodb_speed_0.json").exists() {
        lc
    } else {
        out.clone()
    };
    for f in [
        "hydrodb_speed_0.json",
        "strip_speed_0.1",
        "strip_speed_0.3",
        "strip_speed_0.4",
    ] {
        assert!(base.join(f).exists(), "{f} missing in {}", base.display());
    }
}

/// Bad input: non-monotone offsets and demihulls closer than their beam.
#[test]
fn bad_hulls_are_clear_errors() {
    let (ok, err, _) = run_box_case("bad", BOX_CASE, false);
    assert!(!ok);
    assert!(
        err.contains("box.csv") && err.contains("station x = -20") && err.contains("monotone"),
        "{err}"
    );
    let cat = BOX_CASE.replace("kg_m = 2.0", "kg_m = 2.0\ndemihull_separation_m = 8.0");
    let (ok, err, _) = run_box_case("cat", &cat, true);
    assert!(!ok);
    assert!(err.contains("overlap"), "{err}");
    let undamped = BOX_CASE.replace("roll_damping_ratio = 0.05\n", "");
    let (ok, err, _) = run_box_case("undamped", &undamped, true);
    assert!(!ok);
    assert!(err.contains("analysis.strip") && err.contains("roll"), "{err}");
}

/// A box catamaran with the irregular-frequency lid, at U = 0 and 2 m/s: the
/// cross-deck loads of both speeds are in the summary (`cross_deck` = zero
/// speed, `cross_deck_per_speed`), CSV files and plots; in head seas
/// (symmetric loading) each hull carries itself, so the vertical shear at
/// the centre plane vanishes to round-off at both speeds (bound 1e-9 of
/// ρgA_w; the loads re-solve the motions with the same sections), and beam
/// seas give a splitting moment.
#[test]
fn catamaran_cross_deck_loads_and_lid() {
    let cat = BOX_CASE
        .replace(
            "kg_m = 2.0",
            "kg_m = 2.0\ndemihull_separation_m = 30.0\nroll_radius_of_gyration_m = 16.0",
        )
        .replace(
            "roll_damping_ratio = 0.05",
            "roll_damping_ratio = 0.05\nirregular_frequency_removal = true",
        )
        .replace("speeds_m_s = [0.0]", "speeds_m_s = [0.0, 2.0]");
    let (ok, err, out) = run_box_case("catdeck", &cat, true);
    assert!(ok, "{err}");
    let s = summary(&out);
    let strip = &s["load_cases"][0]["strip"];
    let per_speed = strip["cross_deck_per_speed"].as_array().expect("per speed");
    assert_eq!(per_speed.len(), 2);
    assert_eq!(strip["cross_deck"], per_speed[0]);
    // scale: the hydrostatic heave force ρgA_w of the two 40 m × 10 m hulls per unit amplitude
    let rho_g_aw = 1025.0 * 9.81 * 800.0;
    for cd in per_speed {
        let shear = |h: usize, k: usize| cd["vertical_shear_n_per_m"][h][k].as_f64().expect("shear");
        let moment = |h: usize, k: usize| cd["splitting_moment_n_m_per_m"][h][k].as_f64().expect("moment");
        for k in 0..6 {
            println!(
                "box catamaran U = {} ω index {k}: vertical shear head {:.3e} beam {:.3e}; splitting moment head {:.3e} beam {:.3e}",
                cd["speed_m_s"],
                shear(0, k),
                shear(1, k),
                moment(0, k),
                moment(1, k)
            );
            assert!(shear(0, k) < 1e-9 * rho_g_aw, "{}", shear(0, k));
            assert!(moment(1, k) > 0.0);
        }
    }
    assert_eq!(strip["possibly_irregular_frequencies"], serde_json::json!(false));
    let lc = out.join(s["load_cases"][0]["name"].as_str().unwrap_or(""));
    let base = if lc.join("cross_deck_heading_90.csv").exists() {
        lc
    } else {
        out.clone()
    };
    assert!(base.join("cross_deck_heading_90.csv").exists());
    assert!(base.join("cross_deck_speed_1_heading_90.csv").exists());
    assert!(base.join("cross_deck_splitting_moment_speed_1.png").exists());
}

/// Ikeda roll damping from the case file, and the one-of rule for the roll
/// damping keys.
#[test]
fn ikeda_roll_damping_from_the_case() {
    let ik = BOX_CASE.replace("roll_damping_ratio = 0.05", "ikeda_roll_amplitude_deg = 10.0");
    let (ok, err, out) = run_box_case("ikeda", &ik, true);
    assert!(ok, "{err}");
    let s = summary(&out);
    let c = &s["load_cases"][0]["strip"]["roll_ikeda_per_speed"][0];
    let total = c["total_n_m_s_rad"].as_f64().expect("total");
    let eddy = c["eddy_n_m_s_rad"].as_f64().expect("eddy");
    println!("box barge Ikeda: {c}");
    assert!(total > 0.0 && eddy > 0.0 && c["lift_n_m_s_rad"].as_f64() == Some(0.0));
    let both = BOX_CASE.replace(
        "roll_damping_ratio = 0.05",
        "roll_damping_ratio = 0.05\nikeda_roll_amplitude_deg = 10.0",
    );
    let (ok, err, _) = run_box_case("ikeda2", &both, true);
    assert!(!ok);
    assert!(
        err.contains("exactly one") && err.contains("ikeda_roll_amplitude_deg"),
        "{err}"
    );
    // bilge keels: both keys or neither
    let keels = ik.replace(
        "ikeda_roll_amplitude_deg = 10.0",
        "ikeda_roll_amplitude_deg = 10.0\nbilge_keel_breadth_m = 0.4\nbilge_keel_length_m = 20.0",
    );
    let (ok, err, out) = run_box_case("keels", &keels, true);
    assert!(ok, "{err}");
    let s = summary(&out);
    let bk = s["load_cases"][0]["strip"]["roll_ikeda_per_speed"][0]["bilge_keel_normal_n_m_s_rad"]
        .as_f64()
        .expect("bilge keel");
    assert!(bk > 0.0);
    let bkh = s["load_cases"][0]["strip"]["roll_ikeda_per_speed"][0]["bilge_keel_hull_pressure_n_m_s_rad"]
        .as_f64()
        .expect("bilge keel hull pressure");
    assert!(bkh > 0.0);
    // catamaran: the demihull heave drag coefficient is required, and used
    let cat = ik.replace(
        "kg_m = 2.0",
        "kg_m = 2.0\ndemihull_separation_m = 30.0\nroll_radius_of_gyration_m = 16.0",
    );
    let (ok, err, _) = run_box_case("ikeda-cat-missing", &cat, true);
    assert!(!ok);
    assert!(err.contains("demihull_heave_drag_coefficient"), "{err}");
    let cat = cat.replace(
        "ikeda_roll_amplitude_deg = 10.0",
        "ikeda_roll_amplitude_deg = 10.0\ndemihull_heave_drag_coefficient = 2.5",
    );
    let (ok, err, out) = run_box_case("ikeda-cat", &cat, true);
    assert!(ok, "{err}");
    let s = summary(&out);
    let c = &s["load_cases"][0]["strip"]["roll_ikeda_per_speed"][0];
    println!("box catamaran Ikeda: {c}");
    let heave = c["demihull_heave_drag_n_m_s_rad"].as_f64().expect("heave drag");
    assert!(heave > c["eddy_n_m_s_rad"].as_f64().expect("eddy"));
    let half = ik.replace(
        "ikeda_roll_amplitude_deg = 10.0",
        "ikeda_roll_amplitude_deg = 10.0\nbilge_keel_breadth_m = 0.4",
    );
    let (ok, err, _) = run_box_case("keels2", &half, true);
    assert!(!ok);
    assert!(err.contains("bilge_keel_length_m"), "{err}");
}

/// The box barge of [`BOX_CASE`] with a slow-drift surge analysis in the
/// same load case: `[analysis.strip]`'s zero-speed database feeds
/// `[analysis.surge_spectral]` (issue 13 §3).
/// `with_strip` false: the same case without the `[analysis.strip]` table.
fn strip_surge_case(with_strip: bool, vessel: &str) -> String {
    // The frequencies cover the sea (≤ 10 % of its energy outside is allowed).
    let case = BOX_CASE.replace(
        "omega_max_rad_s = 1.2\nomega_count = 6",
        "omega_max_rad_s = 2.4\nomega_count = 12",
    );
    let case = if with_strip {
        case.as_str()
    } else {
        case.split("[analysis.strip]").next().unwrap_or_default()
    };
    assert!(case.contains("omega_max_rad_s = 2.4") || !with_strip);
    case.to_string()
        + r#"[environment.waves]
spectrum = "pierson-moskowitz"
hs_m = 2.0
tp_s = 10.0
direction_deg = 180.0
[mooring]
surge_stiffness_n_m = 2.0e4
[damping]
surge_linear_n_s_m = 2.0e4
[analysis.surge_spectral]
record_duration_s = 3600.0
"# + vessel
}

/// The strip database feeds the surge analysis. Independent: M = ρ∇ of the
/// box (1025 · 40 · 10 · 2 kg; the strip hull's volume of a box is exact to
/// round-off). Seam check (not independent): the mean drift force and σ are
/// those of the same analysis reading the database file the strip solver
/// wrote alone (`[vessel] hydrodb`), to 1e-12 (the JSON file holds the
/// shortest round-trip decimals, so the tables are bit-identical).
/// Strip theory gives no surge added mass, so `[vessel]
/// surge_added_mass_kg` completes it (required: the error names it).
#[test]
fn the_strip_database_feeds_the_surge_analysis() {
    let a11 = 2.0e4;
    let vessel = format!("[vessel]\nsurge_added_mass_kg = {a11}\n");
    let (ok, err, out) = run_box_case("surge-chain", &strip_surge_case(true, &vessel), true);
    assert!(ok, "{err}");
    let s = summary(&out);
    let lc = &s["load_cases"][0];
    let v = &lc["surge_spectral"]["vessel_inputs"];
    assert_eq!(v["database_file"], "computed in this case", "{v}");
    assert_eq!(
        v["drift"], "database mean drift `strip_gerritsma_beukelman`",
        "{v}"
    );
    let mass = common::num(&v["mass_kg"]);
    assert!((mass / (1025.0 * 800.0) - 1.0).abs() < 1e-9, "{mass}");
    assert_eq!(common::num(&v["a11_kg"]), a11);
    let drift = common::num(&lc["surge_spectral"]["mean_drift_force_n"]);
    let sigma = common::num(&lc["surge_spectral"]["sigma_m"]);
    // Head seas travel towards −x (direction 180°): the added resistance pushes the hull aft.
    assert!(drift < 0.0 && sigma > 0.0, "{drift} {sigma}");
    // The same analysis from the file the strip solver wrote.
    let base = if out.join("hydrodb_speed_0.json").exists() {
        out.clone()
    } else {
        out.join(lc["name"].as_str().unwrap_or(""))
    };
    let file = base.join("hydrodb_speed_0.json");
    let text = strip_surge_case(false, &format!("{vessel}hydrodb = \"{}\"\n", file.display()));
    let (ok, err, out2) = run_box_case("surge-from-file", &text, true);
    assert!(ok, "{err}");
    let lc2 = &summary(&out2)["load_cases"][0]["surge_spectral"];
    let drift2 = common::num(&lc2["mean_drift_force_n"]);
    let sigma2 = common::num(&lc2["sigma_m"]);
    assert!(
        (drift2 - drift).abs() <= 1e-12 * drift.abs(),
        "{drift2} vs {drift}"
    );
    assert!((sigma2 - sigma).abs() <= 1e-12 * sigma, "{sigma2} vs {sigma}");
}

/// What the strip database lacks for the simulations is named: surge added
/// mass, a zero-speed database, one solver per load case.
#[test]
fn strip_database_gaps_are_named() {
    let vessel = "[vessel]\nsurge_added_mass_kg = 2.0e4\n";
    for (name, text, expect) in [
        ("no-a11", strip_surge_case(true, ""), "vessel.surge_added_mass_kg"),
        (
            "no-zero-speed",
            strip_surge_case(true, vessel).replace("speeds_m_s = [0.0]", "speeds_m_s = [2.0]"),
            "add 0 to `speeds_m_s`",
        ),
        (
            "two-solvers",
            strip_surge_case(true, vessel) + "[analysis.morison]\nwave_amplitudes_m = [1.0]\n",
            "[analysis.strip] and [analysis.morison] both compute the hydrodynamic database",
        ),
    ] {
        let (ok, err, _) = run_box_case(&format!("gap-{name}"), &text, true);
        assert!(!ok, "{name}: should fail");
        assert!(err.contains(expect), "{name}: expected `{expect}` in: {err}");
    }
}
