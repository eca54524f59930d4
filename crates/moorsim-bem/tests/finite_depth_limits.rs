//! Zero- and infinite-frequency added mass in finite depth (issue 4 §2):
//! `analysis::limit_added_mass` with the bed images
//! (`green::finite::limit_part`), against the deep-water limits (large h),
//! the analytic hemisphere values, and the finite-frequency solution at very
//! small / very large ω in finite depth.

#![allow(clippy::needless_range_loop)]

use moorsim_bem::analysis::{AnalysisSpec, limit_added_mass, solve_frequency, zero_frequency_finite_part};
use moorsim_bem::{BemBody, FreeSurface, SolverSettings};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::generators::{hemisphere, sphere};
use std::f64::consts::PI;

use crate::common;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn water(depth: WaterDepth) -> Water {
    Water {
        depth,
        rho_kg_m3: RHO,
        g_m_s2: G,
    }
}

fn settings() -> SolverSettings {
    SolverSettings {
        velocities: false,
        ..SolverSettings::default()
    }
}

fn spec(depth: WaterDepth, omega: f64) -> AnalysisSpec {
    let mut m = [[0.0; 6]; 6];
    for i in 0..6 {
        m[i][i] = 1.0;
    }
    AnalysisSpec {
        water: water(depth),
        omega_rad_s: vec![omega],
        headings_deg: vec![0.0],
        mass_matrix: m,
        hydrostatic_stiffness: m,
        external_damping: [[0.0; 6]; 6],
        external_stiffness: [[0.0; 6]; 6],
        cog_m: [0.0; 3],
        far_field_drift: false,
        near_field_drift: false,
        limits: false,
        settings: settings(),
    }
}

/// ω for a given k₀h in depth h.
fn omega_for(k0h: f64, h: f64) -> f64 {
    let k0 = k0h / h;
    (G * k0 * (k0 * h).tanh()).sqrt()
}

fn hemisphere_body() -> BemBody {
    BemBody::new(
        &common::quarter(&hemisphere(1.0, 32, 12, true).expect("mesh")),
        None,
    )
    .expect("body")
}

/// h = 50R: the finite-depth limits equal the deep-water ones on the same
/// mesh (the bed images are O((R/2h)³) ≈ 1e-6), and the analytic values of
/// the hemisphere: A33(∞) = A11(0) = ½ · ρ(2/3)πR³ (the sphere's dipole
/// potentials satisfy φ = 0 resp. ∂φ/∂z = 0 on z = 0) within 5 % on this
/// 384-panel mesh: the deep-water solver gives A33(∞)/m = 0.5125, 0.5098,
/// 0.5079 and A11(0)/m = 0.5201, 0.5143, 0.5109 on 384, 864 and 1536 panels
/// (converging like ~1/N_around to 0.5). A33(0) is not defined in finite
/// depth (NaN), A11(0) is.
#[test]
fn hemisphere_limits_large_depth() {
    let body = hemisphere_body();
    let m = RHO * 2.0 / 3.0 * PI;
    let s = settings();
    let deep_inf = limit_added_mass(
        &body,
        &water(WaterDepth::Infinite),
        FreeSurface::InfiniteFrequency,
        &s,
    )
    .unwrap();
    let deep_zero = limit_added_mass(
        &body,
        &water(WaterDepth::Infinite),
        FreeSurface::ZeroFrequency,
        &s,
    )
    .unwrap();
    let w = water(WaterDepth::Finite(50.0));
    let fin_inf = limit_added_mass(&body, &w, FreeSurface::InfiniteFrequency, &s).unwrap();
    let fin_zero = limit_added_mass(&body, &w, FreeSurface::ZeroFrequency, &s).unwrap();
    println!(
        "hemisphere h = 50R: A33(∞)/m {:.6} (deep {:.6}), A11(∞)/m {:.6} (deep {:.6}), A11(0)/m {:.6} (deep {:.6}), A55(0) {:.4e} (deep {:.4e}), A33(0) {}",
        fin_inf[2][2] / m,
        deep_inf[2][2] / m,
        fin_inf[0][0] / m,
        deep_inf[0][0] / m,
        fin_zero[0][0] / m,
        deep_zero[0][0] / m,
        fin_zero[4][4],
        deep_zero[4][4],
        fin_zero[2][2]
    );
    for (f, d) in [
        (fin_inf[2][2], deep_inf[2][2]),
        (fin_inf[0][0], deep_inf[0][0]),
        (fin_zero[0][0], deep_zero[0][0]),
    ] {
        assert!((f - d).abs() < 1e-4 * d, "{f} vs {d}");
    }
    // A55(0) ≈ 0 for the hemisphere (a sphere pitching about its centre)
    assert!((fin_zero[4][4] - deep_zero[4][4]).abs() < 1e-6 * m && fin_zero[4][4].abs() < 1e-3 * m);
    assert!((fin_inf[2][2] / m - 0.5).abs() < 0.05 * 0.5);
    assert!((fin_zero[0][0] / m - 0.5).abs() < 0.05 * 0.5);
    assert!(fin_zero[2][2].is_nan() && fin_zero[2][4].is_nan() == fin_zero[4][2].is_nan());
    assert!(fin_zero[0][0].is_finite() && fin_zero[4][4].is_finite() && fin_zero[1][1].is_finite());
}

/// Submerged sphere R = 1 m, centre 2 m deep, in h = 3.5 m (0.5 m between the
/// sphere and the bed; 288 panels): the finite-frequency added mass (the
/// finite-depth Green function, validated against brute force) tends to the
/// limits. ω → ∞: A(K) − A(∞) = O(1/K) (the free-surface condition
/// φ = φ_z/K; measured differences 31.3, 13.2, 6.1 kg in A11 at K = 4, 8,
/// 16 rad/m), so the Richardson value 2A(16) − A(8) must equal A(∞) (0.2 %).
/// ω → 0 (k₀h = 0.02; a closed body has no net flux, so every entry is
/// defined): within 0.1 %.
#[test]
fn submerged_sphere_limits_against_finite_frequency() {
    let h = 3.5;
    let body = BemBody::new(
        &common::quarter(&sphere(1.0, 2.0, 24, 12, true).expect("mesh")),
        None,
    )
    .expect("body");
    let w = water(WaterDepth::Finite(h));
    let s = settings();
    let a_inf = limit_added_mass(&body, &w, FreeSurface::InfiniteFrequency, &s).unwrap();
    let a_zero = limit_added_mass(&body, &w, FreeSurface::ZeroFrequency, &s).unwrap();
    let at_k = |kk: f64| {
        let om = (kk * G).sqrt();
        solve_frequency(&body, &spec(WaterDepth::Finite(h), om), om)
            .unwrap()
            .added_mass
    };
    let (a8, a16) = (at_k(8.0), at_k(16.0));
    let wl = omega_for(0.02, h);
    let low = solve_frequency(&body, &spec(WaterDepth::Finite(h), wl), wl)
        .unwrap()
        .added_mass;
    for (i, name) in [(0, "A11"), (2, "A33"), (4, "A55")] {
        let rich = 2.0 * a16[i][i] - a8[i][i];
        println!(
            "submerged sphere h = 3.5 m: {name}(∞) {:.6e} vs K = 8: {:.6e}, K = 16: {:.6e}, Richardson {rich:.6e} ({:+.3} %); {name}(0) {:.6e} vs k₀h = 0.02: {:.6e} ({:+.4} %)",
            a_inf[i][i],
            a8[i][i],
            a16[i][i],
            100.0 * (rich - a_inf[i][i]) / a_inf[i][i],
            a_zero[i][i],
            low[i][i],
            100.0 * (low[i][i] - a_zero[i][i]) / a_zero[i][i]
        );
        assert!((rich - a_inf[i][i]).abs() < 2e-3 * a_inf[i][i], "{name}(∞)");
        assert!(
            (a16[i][i] - a_inf[i][i]).abs() < 0.5 * (a8[i][i] - a_inf[i][i]).abs() * 1.2,
            "{name} 1/K"
        );
    }
    for i in 0..6 {
        for j in 0..6 {
            let sc0 = a_zero[i][i].abs().max(a_zero[j][j].abs());
            assert!(
                (low[i][j] - a_zero[i][j]).abs() < 1e-3 * sc0,
                "A(0) {i}{j}: {} vs {}",
                low[i][j],
                a_zero[i][j]
            );
        }
    }
}

/// Floating hemisphere in h = 2R (384 panels): A33(0) is not defined — the
/// heave added mass grows like ln(1/k₀h). At k₀h = 0.02 and 0.01 it equals
/// the log law A33(ω) ≈ A33^(0) + C33 ln(1/(2k₀h)) of
/// `zero_frequency_finite_part` within 0.05 %, the difference shrinking like
/// (k₀h)² (−0.073, −0.022, −0.006 % at k₀h = 0.04, 0.02, 0.01); C33 is
/// ρA_w²/(2πh) with A_w the waterplane area, within the mesh's 2.6 % error
/// of ∫σ dS; surge tends to A11(0).
#[test]
fn hemisphere_zero_frequency_log_law() {
    let h = 2.0;
    let body = hemisphere_body();
    let w = water(WaterDepth::Finite(h));
    let (a0, c) = zero_frequency_finite_part(&body, &w, &settings()).unwrap();
    let aw = PI;
    let analytic = RHO * aw * aw / (2.0 * PI * h);
    println!(
        "hemisphere h = 2R: A33^(0) {:.6e}, C33 {:.6e} (ρA_w²/(2πh) = {analytic:.6e}), A11(0) {:.6e}",
        a0[2][2], c[2][2], a0[0][0]
    );
    assert!((c[2][2] - analytic).abs() < 0.03 * analytic);
    assert!(c[0][0] == 0.0 && c[1][1] == 0.0 && c[5][5] == 0.0 && c[3][3] == 0.0 && c[4][4] == 0.0);
    let mut errors = Vec::new();
    for k0h in [0.02, 0.01] {
        let om = omega_for(k0h, h);
        let r = solve_frequency(&body, &spec(WaterDepth::Finite(h), om), om).unwrap();
        let predicted = a0[2][2] + c[2][2] * (1.0 / (2.0 * k0h)).ln();
        let e = (r.added_mass[2][2] - predicted) / predicted;
        let e11 = (r.added_mass[0][0] - a0[0][0]) / a0[0][0];
        println!(
            "  k₀h = {k0h}: A33 {:.6e}, log law {predicted:.6e} ({:+.3} %); A11 {:.6e} vs A11(0) {:.6e} ({:+.3} %)",
            r.added_mass[2][2],
            100.0 * e,
            r.added_mass[0][0],
            a0[0][0],
            100.0 * e11
        );
        assert!(e.abs() < 5e-4 && e11.abs() < 5e-4, "k₀h = {k0h}");
        errors.push(e.abs());
    }
    assert!(
        errors[1] < 0.5 * errors[0],
        "the log law is approached: {errors:?}"
    );
}

/// Bottom-mounted vertical cylinder (a = 1 m, h = 3 m, no bottom panels): at
/// ω → 0 the free surface and the bed are rigid, so the surge flow is the
/// 2-D flow past a circle and A11(0) = ρπa²h exactly (the image series
/// between bed and surface makes the cylinder infinitely long). Mesh
/// convergence: +3.6 % on 32 panels around, the value below on 64.
#[test]
fn bottom_mounted_cylinder_zero_frequency_surge_is_two_dimensional() {
    let (a, h) = (1.0, 3.0);
    let reference = RHO * PI * a * a * h;
    for (n, tol) in [(32, 0.05), (64, 0.025)] {
        let half = moorsim_mesh::generators::vertical_cylinder(a, h, n, 1, 10, true, true).expect("mesh");
        let body = BemBody::new(&common::quarter(&half), None).expect("body");
        let a0 = limit_added_mass(
            &body,
            &water(WaterDepth::Finite(h)),
            FreeSurface::ZeroFrequency,
            &settings(),
        )
        .expect("limit");
        let e = (a0[0][0] - reference) / reference;
        println!(
            "bottom-mounted cylinder {n} × 10: A11(0) {:.2} vs ρπa²h {reference:.2} ({:+.2} %); A22(0) {:.2}",
            a0[0][0],
            100.0 * e,
            a0[1][1]
        );
        assert!(e.abs() < tol && (a0[1][1] - a0[0][0]).abs() < 1e-6 * reference);
    }
}
