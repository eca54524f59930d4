//! What `analysis::run` writes into the HydroDb besides the coefficients
//! (issue 14 bugs 1b, 1c): the symmetry and reference point the solve used,
//! and A(0) in finite depth with its defined entries.

#![allow(clippy::needless_range_loop)]

use moorsim_bem::analysis::{AnalysisSpec, limit_added_mass, run};
use moorsim_bem::{BemBody, FreeSurface, SolverSettings};
use moorsim_core::{Water, WaterDepth};
use moorsim_hydro::BodySymmetry;
use moorsim_mesh::generators::hemisphere;
use std::f64::consts::PI;

use crate::common;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn spec(depth: WaterDepth, omegas: Vec<f64>) -> AnalysisSpec {
    let vol = 2.0 / 3.0 * PI;
    let mut m = [[0.0; 6]; 6];
    let mut c = [[0.0; 6]; 6];
    for i in 0..6 {
        m[i][i] = RHO * vol;
        c[i][i] = 1.0;
    }
    c[2][2] = RHO * G * PI;
    AnalysisSpec {
        water: Water {
            depth,
            rho_kg_m3: RHO,
            g_m_s2: G,
        },
        omega_rad_s: omegas,
        headings_deg: vec![0.0],
        mass_matrix: m,
        hydrostatic_stiffness: c,
        external_damping: [[0.0; 6]; 6],
        external_stiffness: [[0.0; 6]; 6],
        cog_m: [0.0; 3],
        far_field_drift: false,
        near_field_drift: false,
        limits: true,
        settings: SolverSettings {
            velocities: false,
            ..SolverSettings::default()
        },
    }
}

/// The solver declares the symmetry planes it used (the CLI did it before):
/// both planes → doubly symmetric, y = 0 only → port/starboard, none →
/// undeclared; the reference point is the mesh origin.
#[test]
fn declares_symmetry_and_reference_point() {
    let half = hemisphere(1.0, 8, 3, true).expect("mesh");
    let full = hemisphere(1.0, 8, 3, false).expect("mesh");
    for (mesh, expected) in [
        (common::quarter(&half), BodySymmetry::Doubly),
        (half.clone(), BodySymmetry::PortStarboard),
        (full, BodySymmetry::Undeclared),
    ] {
        let body = BemBody::new(&mesh, None).expect("body");
        let mut s = spec(WaterDepth::Infinite, vec![1.0]);
        s.limits = false;
        let a = run(&body, &s, "hemisphere", |_, _| {}).expect("run");
        assert_eq!(a.db.symmetry, expected, "{:?}", mesh.symmetry);
        assert_eq!(a.db.reference_point_m, [0.0; 3]);
    }
}

/// Finite depth: A(0) is kept in the database. Its entries without net flux
/// (surge, sway, yaw and their couplings, what the slow-drift models use) are
/// the zero-frequency limit itself: A11(0) against A11 at k₀h = 0.01, which
/// differs from the limit by O((k₀h)²) = 1e-4 relative (measured 1e-5;
/// independent: the image-series G₀ against the finite-frequency G). The heave-row and -column entries grow like ln(1/ω) (NaN from
/// `limit_added_mass`) and hold A at the lowest frequency solved.
#[test]
fn finite_depth_zero_frequency_added_mass_is_stored() {
    let half = hemisphere(1.0, 16, 6, true).expect("mesh");
    let body = BemBody::new(&common::quarter(&half), None).expect("body");
    let h = 5.0;
    // k₀h = 0.01: ω² = g k₀ tanh k₀h
    let k0 = 0.01 / h;
    let w_low = (G * k0 * (k0 * h).tanh()).sqrt();
    let s = spec(WaterDepth::Finite(h), vec![w_low, 2.0]);
    let a = run(&body, &s, "hemisphere", |_, _| {}).expect("run");
    let a0 =
        a.db.added_mass_zero_frequency
            .expect("A(0) is stored in finite depth");
    let nan = limit_added_mass(&body, &s.water, FreeSurface::ZeroFrequency, &s.settings).expect("A(0)");
    assert!(nan[2][2].is_nan() && nan[0][0].is_finite());
    let low = a.db.added_mass[0];
    for k in 0..6 {
        for j in 0..6 {
            if nan[k][j].is_nan() {
                assert_eq!(a0[k][j], low[k][j], "({k}, {j})");
            } else {
                assert_eq!(a0[k][j], nan[k][j], "({k}, {j})");
            }
        }
    }
    let rel = (a0[0][0] - low[0][0]) / low[0][0];
    println!(
        "A11(0) {:.6e}, A11 at k0h = 0.01 {:.6e} ({rel:+.2e})",
        a0[0][0], low[0][0]
    );
    assert!(rel.abs() < 1e-4, "{rel:e}");
    assert!(a.db.to_json().is_ok());
}
