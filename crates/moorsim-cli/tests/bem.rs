//! End-to-end tests of `[analysis.bem]`: a small floating hemisphere against
//! Hulme (1982), the summary keys of issue 4 §3, the output files, and clear
//! errors for bad input.

use crate::common;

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

/// `drift_damping_basis_flow` and the free-surface mesh keys: a wrong value,
/// the key without `drift_damping_speed_m_s`, a mesh key beside the uniform
/// stream and a mesh value out of range each name the key and what to write.
#[test]
fn drift_damping_basis_flow_errors_name_the_key() {
    let speed = "[analysis.bem]\ndrift_damping_speed_m_s = 0.1";
    let cases = [
        (
            "basis-value",
            CASE.replace("[analysis.bem]", &format!("{speed}\ndrift_damping_basis_flow = \"double-body\"")),
            [
                "analysis.bem.drift_damping_basis_flow",
                "`double-body`: use \"double_body\" (the default) or \"uniform\"",
            ],
        ),
        (
            "basis-no-speed",
            CASE.replace("[analysis.bem]", "[analysis.bem]\ndrift_damping_basis_flow = \"double_body\""),
            [
                "analysis.bem.drift_damping_basis_flow",
                "needs analysis.bem.drift_damping_speed_m_s",
            ],
        ),
        (
            "mesh-no-speed",
            CASE.replace("[analysis.bem]", "[analysis.bem]\nfree_surface_ring_growth = 1.1"),
            [
                "analysis.bem.free_surface_ring_growth",
                "needs analysis.bem.drift_damping_speed_m_s",
            ],
        ),
        (
            "mesh-uniform",
            CASE.replace(
                "[analysis.bem]",
                &format!("{speed}\ndrift_damping_basis_flow = \"uniform\"\nfree_surface_ring_growth = 1.1"),
            ),
            [
                "analysis.bem.free_surface_ring_growth",
                "drift_damping_basis_flow = \"double_body\"",
            ],
        ),
        (
            "mesh-value",
            CASE.replace(
                "[analysis.bem]",
                &format!(
                    "{speed}\ndrift_damping_basis_flow = \"double_body\"\nfree_surface_outer_radius_over_waterline = 0.5"
                ),
            ),
            [
                "analysis.bem.free_surface_outer_radius_over_waterline",
                "must be a finite number > 1",
            ],
        ),
    ];
    for (name, text, expect) in cases {
        let (o, _) = run_case(name, &text);
        assert!(!o.status.success(), "{name} should fail");
        let err = String::from_utf8_lossy(&o.stderr);
        for e in expect {
            assert!(err.contains(e), "{name}: expected `{e}` in: {err}");
        }
    }
}

/// `drift_damping_basis_flow = "double_body"` reaches the library and is
/// recorded: the database's table is method "panel_low_speed_double_body",
/// the summary gives the basis flow and the free-surface mesh (the keys
/// given, the library's defaults for the rest). A mapping check, not a
/// physics one: the double-body B₁ is checked in moorsim-bem's
/// tests/forward_speed*.rs (the fixed cylinder against Aranha, far against near).
#[test]
fn drift_damping_basis_flow_is_recorded() {
    let text = CASE
        .replace("drift = [\"far_field\", \"near_field\"]", "drift = []")
        .replace(
            "panels_around = 32, panels_polar = 12",
            "panels_around = 16, panels_polar = 6",
        )
        .replace(
            "[analysis.bem]",
            "[analysis.bem]\ndrift_damping_speed_m_s = 0.1\ndrift_damping_basis_flow = \"double_body\"\n\
         free_surface_outer_radius_over_waterline = 2.0\nfree_surface_panels_per_wavelength = 4.0",
        );
    let (o, out) = run_case("basis-double-body", &text);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary"))
        .expect("json");
    let t = &s["load_cases"][0]["bem"]["wave_drift_damping"];
    assert_eq!(t["method"], "panel_low_speed_double_body", "{t}");
    assert_eq!(t["basis_flow"], "double_body", "{t}");
    let m = &t["free_surface_mesh"];
    assert_eq!(m["outer_radius_over_waterline"].as_f64(), Some(2.0), "{m}");
    assert_eq!(m["panels_per_wavelength"].as_f64(), Some(4.0), "{m}");
    assert_eq!(m["first_ring_over_segment"].as_f64(), Some(0.5), "{m}");
    assert_eq!(m["ring_growth"].as_f64(), Some(1.25), "{m}");
    let b1 = t["values"][0][0][0].as_f64().expect("B1 surge");
    assert!(b1.is_finite(), "{t}");
    let db = walk(&out)
        .into_iter()
        .find(|p| p.ends_with("hydrodb.json"))
        .expect("hydrodb.json");
    let db: Value = serde_json::from_str(&std::fs::read_to_string(db).expect("db")).expect("json");
    assert_eq!(
        db["wave_drift_damping"][0]["method"],
        "panel_low_speed_double_body"
    );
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

/// The example `bem-cylinder-finite-depth-drift` (fixed bottom-mounted
/// cylinder, a = 1 m, h = 3 m, drift and limits in finite depth).
const DRIFT_EXAMPLE: &str = include_str!("../../../examples/bem-cylinder-finite-depth-drift.toml");

/// Mean drift in finite depth through the CLI: the example
/// `bem-cylinder-finite-depth-drift`, reduced to ka = 1 on 32 × 10 panels to
/// keep the test short (the example itself, 64 × 10 panels and ka = 0.5, 1,
/// 2, is the library test's case, crates/moorsim-bem/tests/finite_depth_drift.rs:
/// +2.7/+2.7, +0.5/+0.4, −4.2/−3.8 %), against the exact MacCamy & Fuchs
/// drift 6884.87 N/m² at ka = 1 (computed in that test by integrating the
/// exact potential), far and near field within the issue's 5 % (the library
/// finds +2.34 / +1.10 % on this mesh); the finite-depth limits are written
/// (all entries defined: the body has no bottom, so no net flux).
#[test]
fn finite_depth_drift_example_matches_maccamy_fuchs() {
    assert!(
        DRIFT_EXAMPLE.contains("panels_around = 64") && DRIFT_EXAMPLE.contains("[2.10707, 3.12434, 4.42940]")
    );
    let text = DRIFT_EXAMPLE
        .replace("panels_around = 64", "panels_around = 32")
        .replace("[2.10707, 3.12434, 4.42940]", "[3.12434]");
    let (o, out) = run_case("finite-drift", &text);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary"))
        .expect("json");
    let b = &s["load_cases"][0]["bem"];
    let reference = 6884.87;
    for method in ["drift_far_field", "drift_near_field"] {
        let f = b[method][0][0][0].as_f64().expect("surge drift");
        println!(
            "CLI MacCamy–Fuchs drift ka = 1: {method} {f:.1} vs {reference:.1} ({:+.2} %)",
            100.0 * (f / reference - 1.0)
        );
        assert!((f - reference).abs() < 0.05 * reference, "{method}");
    }
    for key in ["added_mass_zero_frequency", "added_mass_infinite_frequency"] {
        let a = b[key].as_array().unwrap_or_else(|| panic!("{key} missing"));
        assert_eq!(a.len(), 6);
        let a11 = a[0][0].as_f64().expect("number");
        // the cylinder's surge added mass is of the order of ρπa²h = 9.66e3 kg
        assert!(a11 > 0.5 * 9.66e3 && a11 < 1.5 * 9.66e3, "{key} A11 = {a11}");
        println!("CLI bottom-mounted cylinder {key} A11 = {a11:.1}");
    }
    let path = walk(&out)
        .into_iter()
        .find(|p| p.ends_with("hydrodb.json"))
        .expect("hydrodb.json written");
    let db: Value = serde_json::from_str(&std::fs::read_to_string(path).expect("hydrodb")).expect("json");
    assert!(db["added_mass_zero_frequency"].is_array() && db["added_mass_infinite_frequency"].is_array());
}

/// Floating hemisphere in h = 5R through the CLI with drift and limits: the
/// heave entries of A(0) are null (not defined in finite depth: A33 grows like
/// ln(1/ω)); A11(0) and A33(∞) are within 1 % of the deep-water values of the
/// same mesh (the bed 5R away raises them by the image dipole, O((R/2h)³):
/// +0.36 %, +0.54 %; at h = 50R the library test finds < 1e-5), and the drift
/// equals the deep-water drift within 1 %.
#[test]
fn finite_depth_hemisphere_drift_and_limits() {
    let deep_case = CASE.replace("limits = false", "limits = true");
    let finite_case = deep_case.replace("water_depth_m = \"infinite\"", "water_depth_m = 5.0");
    let summary = |text: &str, name: &str| -> Value {
        let (o, out) = run_case(name, text);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let s: Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary"))
                .expect("json");
        s["load_cases"][0]["bem"].clone()
    };
    let (d, f) = (
        summary(&deep_case, "deep-limits"),
        summary(&finite_case, "finite-limits"),
    );
    let a0 = &f["added_mass_zero_frequency"];
    assert!(
        a0[2][2].is_null() && a0[2][0].is_null() == a0[0][2].is_null(),
        "A33(0) must be null: {a0}"
    );
    let (a11d, a11f) = (
        d["added_mass_zero_frequency"][0][0]
            .as_f64()
            .expect("deep A11(0)"),
        a0[0][0].as_f64().expect("finite A11(0)"),
    );
    let (a33d, a33f) = (
        d["added_mass_infinite_frequency"][2][2]
            .as_f64()
            .expect("deep A33(inf)"),
        f["added_mass_infinite_frequency"][2][2]
            .as_f64()
            .expect("finite A33(inf)"),
    );
    println!("CLI hemisphere h = 5R: A11(0) {a11f:.3} (deep {a11d:.3}), A33(∞) {a33f:.3} (deep {a33d:.3})");
    assert!((a11f - a11d).abs() < 1e-2 * a11d && (a33f - a33d).abs() < 1e-2 * a33d);
    for method in ["drift_far_field", "drift_near_field"] {
        let (x, y) = (
            d[method][0][0][0].as_f64().expect("deep drift"),
            f[method][0][0][0].as_f64().expect("finite drift"),
        );
        println!("CLI hemisphere {method}: deep {x:.2}, h = 5R {y:.2}");
        assert!((x - y).abs() < 0.01 * x.abs(), "{method}");
    }
}

/// The example `bem-box-barge-drift` (moored box barge 40 × 10 × 5 m, free
/// to move, 64 × 48 × 16 cosine-spaced panels).
const BOX_DRIFT_EXAMPLE: &str = include_str!("../../../examples/bem-box-barge-drift.toml");

/// Mean drift of the freely floating, softly moored box barge through the
/// CLI, far against near field, headings 180°, 135°, 90°, at ω = 1.5 rad/s,
/// the example's shortest waves (its other frequencies are left out for the
/// test's time, the costliest of the CLI's: the heave resonance ω = 1.0, where
/// the far field itself still moves by several per cent with the mesh,
/// docs/validation/bem.md, and ω = 1.2, where the two agreed within 1.2 %):
/// F_x, F_y and M_z within the issue's 5 % (a force component below a quarter
/// of |F| against |F|). Measured at ω = 1.5 (near − far against the scale):
/// −0.8 / +2.5, −0.1, −0.8 / −0.6 % (head / 135° F_x, F_y, M_z / beam).
#[test]
fn box_barge_drift_example_far_and_near_field_agree() {
    assert!(BOX_DRIFT_EXAMPLE.contains("omega_rad_s = [1.0, 1.2, 1.5]"));
    let text = BOX_DRIFT_EXAMPLE.replace("omega_rad_s = [1.0, 1.2, 1.5]", "omega_rad_s = [1.5]");
    let (o, out) = run_case("box-drift", &text);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = common::read_summary(&out);
    let b = &s["load_cases"][0]["bem"];
    let value =
        |method: &str, ib: usize, iw: usize, k: usize| b[method][ib][iw][k].as_f64().expect("drift value");
    for (ib, heading) in [180.0, 135.0, 90.0].into_iter().enumerate() {
        for (iw, omega) in [1.5].into_iter().enumerate() {
            let far = |k| value("drift_far_field", ib, iw, k);
            let near = |k| value("drift_near_field", ib, iw, k);
            let total = far(0).hypot(far(1));
            for k in [0, 1, 5] {
                // components zero by symmetry (head and beam seas) stay zero
                if far(k).abs() < 1e-3 * total {
                    assert!(near(k).abs() < 1e-3 * total, "ω {omega} {heading}° dof {}", k + 1);
                    continue;
                }
                let scale = if k == 5 {
                    far(5).abs()
                } else {
                    far(k).abs().max(0.25 * total)
                };
                let diff = near(k) - far(k);
                println!(
                    "box barge ω {omega} {heading}° dof {}: far {:.5e} near {:.5e} ({:+.2} % of the scale)",
                    k + 1,
                    far(k),
                    near(k),
                    100.0 * diff / scale
                );
                assert!(diff.abs() < 0.05 * scale, "ω {omega} {heading}° dof {}", k + 1);
            }
        }
    }
    // the summary's own near/far check agrees: below 5 % of each heading's peak,
    // no yaw measure in head and beam seas (zero by symmetry)
    let check = b["drift_consistency"].as_array().expect("drift_consistency");
    assert_eq!(check.len(), 3);
    for (c, heading) in check.iter().zip([180.0, 135.0, 90.0]) {
        assert_eq!(c["heading_deg"].as_f64(), Some(heading));
        let force = c["force_difference"].as_f64().expect("force difference");
        println!(
            "drift_consistency {heading}°: force {force:.4}, yaw {}",
            c["yaw_difference"]
        );
        assert!(force < 0.05);
        match c["yaw_difference"].as_f64() {
            Some(y) => assert!(heading == 135.0 && y < 0.05, "{heading}° yaw {y}"),
            None => assert_ne!(heading, 135.0),
        }
    }
    assert!(
        !String::from_utf8_lossy(&o.stderr).contains("near- and far-field drift differ"),
        "no note expected"
    );
}

/// The near/far drift check flags an irregular frequency: the bundled
/// hemisphere without its lid, at ω = 3 and 5 rad/s (KR = 2.55, near the first
/// irregular frequency), where the two methods differ by 45 % (16 % of the
/// sweep's peak force): `drift_consistency` above 5 % and a note on stderr;
/// with the lid (the example as bundled) below 5 % and no note.
#[test]
fn drift_consistency_flags_an_irregular_frequency() {
    let example = include_str!("../../../examples/bem-hemisphere.toml");
    assert!(example.contains("irregular_frequency_removal = true"));
    let with_lid = example.replace("{ start = 1.0, stop = 6.0, count = 6 }", "[3.0, 5.0]");
    assert_ne!(with_lid, example);
    let without = with_lid.replace(
        "irregular_frequency_removal = true",
        "irregular_frequency_removal = false",
    );
    for (name, text, flagged) in [("lid", &with_lid, false), ("no-lid", &without, true)] {
        let (o, out) = run_case(&format!("consistency-{name}"), text);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let s = common::read_summary(&out);
        let check = &s["load_cases"][0]["bem"]["drift_consistency"];
        let force = check[0]["force_difference"].as_f64().expect("force difference");
        let note = String::from_utf8_lossy(&o.stderr).contains("near- and far-field drift differ");
        println!("hemisphere {name}: force difference {force:.4}, note {note}");
        assert_eq!(force > 0.05, flagged, "{name}: {force}");
        assert_eq!(note, flagged, "{name}");
    }
}
