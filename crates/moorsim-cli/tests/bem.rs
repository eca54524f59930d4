//! End-to-end tests of `[analysis.bem]`: a small floating hemisphere against
//! Hulme (1982), the summary keys of issue 4 §3, the output files, and clear
//! errors for bad input.

mod common;

use std::path::PathBuf;
use std::process::Output;

use common::{moorsim, scratch};
use serde_json::Value;

const CASE: &str = r#"title = "hemisphere"
description = """test"""
[environment]
water_depth_m = "infinite"
rho_kg_m3 = 1025.0
g_m_s2 = 9.81
[body]
mesh = { type = "hemisphere", radius_m = 1.0, panels_around = 32, panels_polar = 12, xz_symmetry = true }
yz_symmetry = true
mass_kg = 2146.755
cog_m = [0.0, 0.0, -0.375]
radii_of_gyration_m = [0.6, 0.6, 0.632]
[analysis.bem]
omega_rad_s = [3.1321]
headings_deg = [180.0]
drift = ["far_field", "near_field"]
limits = false
"#;

fn run_case(name: &str, text: &str) -> (Output, PathBuf) {
    let dir = scratch(name);
    let case = dir.join("case.toml");
    std::fs::write(&case, text).expect("write case");
    let out = dir.join("out");
    let o = moorsim(&[
        "run",
        case.to_str().expect("path"),
        "--out",
        out.to_str().expect("path"),
    ]);
    (o, out)
}

#[test]
fn hemisphere_summary_and_files() {
    let (o, out) = run_case("ok", CASE);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary"))
        .expect("json");
    let b = &s["load_cases"][0]["bem"];
    for k in [
        "omega_rad_s",
        "headings_deg",
        "added_mass",
        "damping",
        "excitation_re",
        "excitation_im",
        "rao_re",
        "rao_im",
        "drift_far_field",
        "drift_near_field",
        "hydrostatics",
        "panel_count",
        "lid_panel_count",
        "solve_seconds",
    ] {
        assert!(!b[k].is_null(), "missing summary key {k}");
    }
    // KR = ω²R/g = 1: Hulme A33/(ρ 2/3 π R³) = 0.4284; 384 panels give +2.3 % (docs/validation/bem.md)
    let v = 1025.0 * 2.0 / 3.0 * std::f64::consts::PI;
    let a33 = b["added_mass"][0][2][2].as_f64().expect("a33") / v;
    println!("CLI hemisphere A33 = {a33:.4} (Hulme 0.4284)");
    assert!((a33 - 0.4284).abs() < 0.03 * 0.4284, "A33 {a33}");
    assert_eq!(b["panel_count"].as_u64(), Some(384));
    // far-field drift has no heave value
    assert!(b["drift_far_field"][0][0][2].is_null());
    for f in [
        "hydrodb.json",
        "bem.1",
        "bem.3",
        "bem.4",
        "bem.hst",
        "bem.8",
        "bem.9",
        "added_mass.png",
    ] {
        let found = walk(&out).iter().any(|p| p.ends_with(f));
        assert!(found, "missing output {f}");
    }
}

fn walk(dir: &std::path::Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                out.extend(walk(&p));
            } else {
                out.push(p);
            }
        }
    }
    out
}

#[test]
fn bad_input_gives_located_errors() {
    let cases = [
        (
            "omega",
            CASE.replace("omega_rad_s = [3.1321]", "omega_rad_s = [0.0]"),
            "omega_rad_s",
        ),
        (
            "depth-drift",
            CASE.replace("water_depth_m = \"infinite\"", "water_depth_m = 50.0"),
            "analysis.bem.drift",
        ),
        ("drift", CASE.replace("\"near_field\"]", "\"sideways\"]"), "drift"),
        (
            "formulation",
            CASE.replace("[analysis.bem]", "[analysis.bem]\nformulation = \"dipoles\""),
            "analysis.bem.formulation",
        ),
        (
            "potential-near-field",
            CASE.replace("[analysis.bem]", "[analysis.bem]\nformulation = \"potential\""),
            "analysis.bem.formulation",
        ),
        (
            "above",
            CASE.replace(
                "type = \"hemisphere\", radius_m = 1.0,",
                "type = \"sphere\", radius_m = 1.0, centre_depth_m = -2.0,",
            ),
            "body.mesh",
        ),
        (
            "nofile",
            CASE.replace("mesh = { type", "mesh = \"missing.gdf\"\n#{ type"),
            "body.mesh",
        ),
    ];
    for (name, text, key) in cases {
        let (o, _) = run_case(name, &text);
        assert!(!o.status.success(), "{name} should fail");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(key), "{name}: {err}");
    }
}

/// Finite depth through the CLI: the hemisphere in water of depth 5R gives
/// the infinite-depth heave added mass and damping within 1 % (at KR = 1
/// and kh ≈ 5 the bed is felt at the e^{-2kh} ≈ 5e-5 level; the library test
/// on the same mesh finds 0.07–0.09 %).
#[test]
fn finite_depth_hemisphere_equals_deep_water_in_deep_enough_water() {
    let deep_case = CASE.replace("drift = [\"far_field\", \"near_field\"]", "drift = []");
    let finite_case = deep_case.replace("water_depth_m = \"infinite\"", "water_depth_m = 5.0");
    let (o, deep) = run_case("deep", &deep_case);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (o, finite) = run_case("finite", &finite_case);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let coefficient = |out: &PathBuf, what: &str| -> f64 {
        let s: Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary"))
                .expect("json");
        s["load_cases"][0]["bem"][what][0][2][2]
            .as_f64()
            .expect("a number")
    };
    for what in ["added_mass", "damping"] {
        let (d, f) = (coefficient(&deep, what), coefficient(&finite, what));
        println!(
            "CLI hemisphere {what} 33: deep {d:.3}, h = 5R {f:.3} ({:+.3} %)",
            100.0 * (f - d) / d
        );
        assert!((f - d).abs() < 0.01 * d.abs(), "{what}");
    }
}

/// The finite-depth example through the CLI: the horizontal wave force on
/// the bottom-mounted cylinder (a = 1 m, h = 3 m) against MacCamy & Fuchs
/// (1954), |F| = 4ρg tanh(kh)/(k²|H1′(ka)|) per unit amplitude, within 2 %
/// (issue 4 §4). Reference values from the closed form evaluated with
/// scipy.special.jvp / yvp: 57 347.40, 43 114.39, 17 716.24 N/m at
/// ka = 0.5, 1, 2 (the library test computes them with libm: the same).
#[test]
fn finite_depth_cylinder_example_matches_maccamy_fuchs() {
    let (s, _) = common::run_example("bem-cylinder-finite-depth", "bem");
    let b = &s["load_cases"][0]["bem"];
    // no lid, no near-field drift: "auto" takes the potential formulation
    assert_eq!(b["formulation"].as_str(), Some("potential"));
    for (w, reference) in [57_347.40, 43_114.39, 17_716.24].into_iter().enumerate() {
        let re = b["excitation_re"][0][w][0].as_f64().expect("re");
        let im = b["excitation_im"][0][w][0].as_f64().expect("im");
        let f = re.hypot(im);
        println!(
            "MacCamy-Fuchs ka = {}: {f:.1} vs {reference:.1} N/m ({:+.2} %)",
            [0.5, 1.0, 2.0][w],
            100.0 * (f / reference - 1.0)
        );
        assert!((f - reference).abs() < 0.02 * reference);
    }
}
