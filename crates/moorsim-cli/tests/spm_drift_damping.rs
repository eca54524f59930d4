//! Issue 17: the wave drift damping computed by the panel method at low
//! speed (`[analysis.bem] drift_damping_speed_m_s`) feeds the single point
//! mooring analyses of the same case (`[drift] damping_model`, default
//! `hydrodb` when the database stores it), with the current by the gradient
//! method (Wichers (1988) eq. 2.5.1.5, 2.7.6.1–3, 4.2.1.5, 4.3.1.2).
//!
//! The reference is independent of the analysis code: the hand integral of
//! the computed database's own tables (`hydrodb.json`) over the
//! Pierson–Moskowitz spectrum, in the test.

use crate::common;

use common::{copy_example_data, examples_dir, moorsim, num, read_summary, scratch, text};
use serde_json::Value;

/// The tanker of spm-tanker-from-hull, coarse (12 × 4 panels per half), in
/// deep water (the low-speed solve is deep water only), five headings
/// (symmetry gives the circle), the seven frequencies of tests/chain.rs,
/// far-field drift, the surge- and sway-velocity derivatives by ±0.5 m/s
/// (`drift_damping_velocity_dofs = ["surge", "sway"]`); the current of environment 1 (1.03 m/s
/// from ahead), no wind, the waves of environment 1 (Hs 3.9 m, T1 10.2 s)
/// synthesised on [`BAND`]; the stability analysis alone. `drift_extra`
/// goes into `[drift]`; without `with_bem` the database is read from
/// `data/spm-b1-hydrodb.json` (the seam is exact: tests/chain.rs).
fn case(drift_extra: &str, with_bem: bool) -> String {
    let full = std::fs::read_to_string(examples_dir().join("spm-tanker-from-hull.toml")).unwrap();
    let mut root: toml::Table = full.parse().unwrap();
    root.remove("load_case");
    root.remove("description");
    let env = root
        .get_mut("environment")
        .and_then(|b| b.as_table_mut())
        .unwrap();
    env.insert("water_depth_m".into(), "infinite".into());
    env.insert("g_m_s2".into(), 9.81.into());
    env.remove("wind");
    let body = root.get_mut("body").and_then(|b| b.as_table_mut()).unwrap();
    let mesh = body.get_mut("mesh").and_then(|m| m.as_table_mut()).unwrap();
    mesh.insert("panels_along".into(), 12.into());
    mesh.insert("panels_girth".into(), 4.into());
    let analysis = root.get_mut("analysis").and_then(|a| a.as_table_mut()).unwrap();
    analysis.remove("simulate");
    analysis.remove("equilibrium");
    let bem = analysis.get_mut("bem").and_then(|b| b.as_table_mut()).unwrap();
    let list =
        |v: &[f64]| -> toml::Value { v.iter().map(|&x| toml::Value::from(x)).collect::<Vec<_>>().into() };
    bem.insert("omega_rad_s".into(), list(&[0.05, 0.3, 0.45, 0.6, 0.8, 1.0, 1.4]));
    bem.insert("headings_deg".into(), list(&[0.0, 45.0, 90.0, 135.0, 180.0]));
    bem.insert("drift".into(), vec![toml::Value::from("far_field")].into());
    bem.insert("limits".into(), false.into());
    bem.insert("irregular_frequency_removal".into(), false.into());
    bem.remove("lid_panel_size_m");
    bem.insert("drift_damping_speed_m_s".into(), 0.5.into());
    // the uniform stream: 140 O(τ) solves here (5 headings, 7 ω, surge and sway),
    // a mapping test whose reference (the hand integral of the database's own
    // tables) does not depend on the basis flow; the double body's sheet would
    // cost ≈ 5× more
    bem.insert("drift_damping_basis_flow".into(), "uniform".into());
    let dofs = vec![toml::Value::from("surge"), toml::Value::from("sway")];
    bem.insert("drift_damping_velocity_dofs".into(), dofs.into());
    if !with_bem {
        analysis.remove("bem");
        root.remove("body");
    }
    let text = toml::to_string(&root).unwrap();
    let text = text.replacen("[drift]\n", &format!("[drift]\n{drift_extra}"), 1);
    let band = format!("omega_min_rad_s = {}\nomega_max_rad_s = {}\n", BAND.0, BAND.1);
    let syn = "[environment.waves.synthesis]\n";
    assert!(text.contains(syn));
    let text = text.replacen(syn, &format!("{syn}{band}"), 1);
    if with_bem {
        text
    } else {
        text.replacen(
            "[vessel]\n",
            "[vessel]\nhydrodb = \"data/spm-b1-hydrodb.json\"\n",
            1,
        )
    }
}

/// The synthesis band (rad/s), and the hand integrals' range.
const BAND: (f64, f64) = (0.2, 2.0);

fn run(dir: &std::path::Path, name: &str, case_text: &str) -> Value {
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, case_text).unwrap();
    let out = dir.join(format!("{name}-out"));
    let o = moorsim(&["run", path.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{name}: {}", text(&o));
    read_summary(&out)
}

/// A table f(ω) of the database at one heading and DOF, evaluated by
/// linear (`cubic` false) or Catmull–Rom interpolation; 0 below the table,
/// the last value above (the analyses' tables: `BelowTable::Zero`, clamped).
fn interp(w: &[f64], f: &[f64], x: f64, cubic: bool) -> f64 {
    if x < w[0] {
        return 0.0;
    }
    let n = w.len();
    if x >= w[n - 1] {
        return f[n - 1];
    }
    let i = w.windows(2).position(|p| x < p[1]).unwrap();
    let t = (x - w[i]) / (w[i + 1] - w[i]);
    if !cubic {
        return f[i] + t * (f[i + 1] - f[i]);
    }
    let h = w[i + 1] - w[i];
    let slope = |j: usize| {
        let (a, b) = (j.saturating_sub(1), (j + 1).min(n - 1));
        (f[b] - f[a]) / (w[b] - w[a]) * h
    };
    let (m0, m1) = (slope(i), slope(i + 1));
    let (t2, t3) = (t * t, t * t * t);
    (2.0 * t3 - 3.0 * t2 + 1.0) * f[i]
        + (t3 - 2.0 * t2 + t) * m0
        + (-2.0 * t3 + 3.0 * t2) * f[i + 1]
        + (t3 - t2) * m1
}

/// The hand integrals over the in-situ (earth-fixed) frequency ω* of the
/// PM spectrum (Hs, T1; S = A ω⁻⁵ e^{−Bω⁻⁴}, B = (2π/Γ(3/4))⁴ T1⁻⁴, A = B Hs²/4):
/// [B̄₁ = 2∫S D(ω₀) dω*, the drift change 2∫S (P(ω₀) − P(ω*) − D(ω₀)V) dω*]
/// with ω₀ the fluid-relative frequency, ω* = ω₀ + ω₀²V/g (deep water); D
/// linear in ω (as the analyses read it), P linear or (`cubic`) Catmull–Rom.
fn hand(w: &[f64], p: &[f64], d: &[f64], v: f64, g: f64, cubic: bool) -> [f64; 2] {
    let (hs, t1) = (3.9_f64, 10.2_f64);
    let b = (2.0 * std::f64::consts::PI / 1.225_416_702_465_177_6_f64).powi(4) / t1.powi(4);
    let a = b * hs * hs / 4.0;
    let s = |x: f64| a / x.powi(5) * (-b / x.powi(4)).exp();
    let (lo, hi, n) = (BAND.0, BAND.1, 20_000);
    let dx = (hi - lo) / n as f64;
    let mut out = [0.0; 2];
    for k in 0..=n {
        let x = lo + k as f64 * dx;
        let weight = if k == 0 || k == n { 0.5 } else { 1.0 } * dx * 2.0 * s(x);
        let w0 = (-1.0 + (1.0 + 4.0 * v * x / g).sqrt()) * g / (2.0 * v);
        let dd = interp(w, d, w0, false);
        out[0] += weight * dd;
        out[1] += weight * (interp(w, p, w0, cubic) - interp(w, p, x, cubic) - dd * v);
    }
    out
}

/// Panel-method B₁ → HydroDb → the SPM equilibrium and stability in waves
/// and a 1.03 m/s current from ahead. Against the hand integrals of the
/// database's tables at head seas (the equilibrium's relative heading):
/// (a) the equilibrium's surge drift damping (what the stability analysis
/// adds to B₁₁) is B̄₁ = 2∫S D dω*; (b) the mean surge drift changes by
/// 2∫S (P* − P) dω*, P*(ω*) = P(ω₀) − D(ω₀)V_c, seen as the hawser
/// tension (the hawser is along x at this equilibrium, so the tension
/// balances −X): T(hydrodb) − T(none) = −ΔX̄; (c) without B₁
/// (`damping_model = "none"`) the stability's surge drift damping is 0 and
/// its eigenvalues differ; (d) the sway-velocity column: D̄₂₂ = 2∫S D₂₂ dω*
/// and D̄₆₂ = 2∫S (D₆₂ − x_G D₂₂) dω* (the yaw row moved to G) of the
/// database's `velocity_dof` 1 table, the surge-velocity derivatives of the
/// sway force and yaw moment and D̄₁₂ zero at head seas by the
/// port/starboard mirror (1e-9 of the diagonal: the spline's rounding at
/// ψ_r = 180°). Tolerances: 1 % for the 300-component synthesis
/// (one random frequency per bin, ζ² = 2∫_bin S, on the band the hand
/// integral spans); for the drift change, the analyses interpolate P
/// monotone-cubically, the hand integral linearly: plus twice the linear vs
/// Catmull–Rom spread of the hand integral (D is linear in both).
#[test]
fn computed_drift_damping_and_the_gradient_method_feed_the_spm_analyses() {
    let dir = scratch("spm-drift-damping");
    copy_example_data(&dir);
    let with = run(&dir, "with", &case("", true));
    let db_path = dir.join("with-out/with/hydrodb.json");
    std::fs::copy(&db_path, dir.join("data/spm-b1-hydrodb.json")).unwrap();
    let without = run(&dir, "without", &case("damping_model = \"none\"\n", false));
    let db: Value = serde_json::from_str(&std::fs::read_to_string(db_path).unwrap()).unwrap();
    let w: Vec<f64> = db["omega_rad_s"].as_array().unwrap().iter().map(num).collect();
    let heads: Vec<f64> = db["headings_deg"].as_array().unwrap().iter().map(num).collect();
    let ih = heads.iter().position(|h| (h - 180.0).abs() < 1e-9).unwrap();
    let row_of = |t: &Value, dof: usize| -> Vec<f64> {
        t["values"][ih]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| num(&v[dof]))
            .collect()
    };
    let row = |t: &Value| row_of(t, 0);
    let drift = db["mean_drift"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["method"] == "far_field")
        .unwrap();
    let damping = &db["wave_drift_damping"][0];
    assert_eq!(damping["method"], "panel_low_speed");
    assert_eq!(damping["velocity_dof"], 0);
    let (p, d) = (row(drift), row(damping));
    let g = num(&db["g_m_s2"]);
    let v = 1.03;
    let lin = hand(&w, &p, &d, v, g, false);
    let cr = hand(&w, &p, &d, v, g, true);
    let eq = |s: &Value, a: &str| s["load_cases"][0][a]["equilibrium"].clone();
    let (st_with, st_without) = (eq(&with, "stability"), eq(&without, "stability"));
    for e in [&st_with, &st_without] {
        let h = num(&e["heading_deg"]).rem_euclid(360.0);
        assert!(h.min(360.0 - h) < 1e-6, "head-on equilibrium expected: {e}");
    }
    // (a)
    let b1 = num(&st_with["surge_drift_damping_n_s_m"]);
    let tol_b1 = 0.01 * lin[0].abs();
    println!(
        "B1bar: ours {b1:.1}, hand {:.1} (Catmull-Rom {:.1}) N s/m, tolerance {tol_b1:.1}",
        lin[0], cr[0]
    );
    assert!(lin[0] > 0.0, "this body and sea damp: {lin:?}");
    assert!((b1 - lin[0]).abs() <= tol_b1, "B1bar {b1} vs {lin:?}");
    // (b)
    let dt = num(&st_with["hawser_tension_n"]) - num(&st_without["hawser_tension_n"]);
    let tol_x = 2.0 * (lin[1] - cr[1]).abs() + 0.01 * lin[1].abs();
    println!(
        "drift change: ours {:.1}, hand {:.1} (Catmull-Rom {:.1}) N, tolerance {tol_x:.1}",
        -dt, lin[1], cr[1]
    );
    assert!((-dt - lin[1]).abs() <= tol_x, "{dt} vs {lin:?}");
    // (c)
    assert_eq!(num(&st_without["surge_drift_damping_n_s_m"]), 0.0);
    let ev = |s: &Value| s["load_cases"][0]["stability"]["eigenvalues"].clone();
    assert_ne!(ev(&with), ev(&without));
    // (d) the matrix D̄_kj at head-on (module docs of the test below)
    let sway = &db["wave_drift_damping"][1];
    assert_eq!(sway["velocity_dof"], 1);
    let mat = &st_with["drift_damping_matrix"];
    let m = |k: usize, j: usize| num(&mat[k][j]);
    assert_eq!(m(0, 0), b1);
    // G from the database's mass matrix about its reference point: x_G = M₂₆/M₁₁
    let mass = &db["mass_matrix"];
    let xg = num(&mass[1][5]) / num(&mass[0][0]);
    let (d22, d62) = (row_of(sway, 1), row_of(sway, 5));
    let d62_g: Vec<f64> = d62.iter().zip(&d22).map(|(y, s)| y - xg * s).collect();
    let hand_d = |d: &[f64]| hand(&w, &p, d, v, g, false)[0];
    let (h22, h62) = (hand_d(&d22), hand_d(&d62_g));
    println!(
        "D22bar: ours {:.1}, hand {h22:.1} N s/m; D62bar: ours {:.1}, hand {h62:.1} N s (x_G {xg:.2} m); D21 {:.2e} D61 {:.2e} D12 {:.2e}",
        m(1, 1),
        m(2, 1),
        m(1, 0),
        m(2, 0),
        m(0, 1)
    );
    assert!(h22 > 0.0, "a sway velocity is damped: {h22}");
    assert!(
        (m(1, 1) - h22).abs() <= 0.01 * h22.abs(),
        "D22bar {} vs {h22}",
        m(1, 1)
    );
    assert!(
        (m(2, 1) - h62).abs() <= 0.01 * h62.abs(),
        "D62bar {} vs {h62}",
        m(2, 1)
    );
    for (k, j) in [(1, 0), (2, 0), (0, 1)] {
        assert!(
            m(k, j).abs() <= 1e-9 * (b1 + h22),
            "D{k}{j} at head seas {}",
            m(k, j)
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}
