//! Finite depth at large Kh (issue 14 bugs 1a): the finite-depth solve must
//! work at any frequency and approach the deep-water solution.

#![allow(clippy::needless_range_loop)]

use moorsim_bem::analysis::{AnalysisSpec, solve_frequency};
use moorsim_bem::{BemBody, SolverSettings};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::generators::hemisphere;
use std::f64::consts::PI;

use crate::common;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn spec(depth: WaterDepth, omega: f64) -> AnalysisSpec {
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
        omega_rad_s: vec![omega],
        headings_deg: vec![0.0],
        mass_matrix: m,
        hydrostatic_stiffness: c,
        external_damping: [[0.0; 6]; 6],
        external_stiffness: [[0.0; 6]; 6],
        cog_m: [0.0; 3],
        far_field_drift: false,
        near_field_drift: false,
        limits: false,
        settings: SolverSettings {
            velocities: false,
            ..SolverSettings::default()
        },
    }
}

/// Relative differences (A11, B11, |X1|, A33, B33, |X3| at 0°) of a
/// finite-depth solve to the deep-water one on the same mesh.
fn against_deep(body: &BemBody, depth_m: f64, omega: f64) -> [f64; 6] {
    let deep = solve_frequency(body, &spec(WaterDepth::Infinite, omega), omega).expect("deep");
    let fin = solve_frequency(body, &spec(WaterDepth::Finite(depth_m), omega), omega)
        .unwrap_or_else(|e| panic!("h = {depth_m} m, ω = {omega}: {e}"));
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    let d: [f64; 6] = std::array::from_fn(|i| {
        let j = if i < 3 { 0 } else { 2 };
        match i % 3 {
            0 => rel(fin.added_mass[j][j], deep.added_mass[j][j]),
            1 => rel(fin.damping[j][j], deep.damping[j][j]),
            _ => rel(fin.excitation[0][j].norm(), deep.excitation[0][j].norm()),
        }
    });
    println!(
        "h = {depth_m} m, ω = {omega:.4} rad/s (Kh = {:.2}): relative to deep A11 B11 |X1| {:.1e} {:.1e} {:.1e}, A33 B33 |X3| {:.1e} {:.1e} {:.1e}",
        omega * omega / G * depth_m,
        d[0],
        d[1],
        d[2],
        d[3],
        d[4],
        d[5]
    );
    d
}

fn body() -> BemBody {
    let half = hemisphere(1.0, 16, 6, true).expect("mesh");
    BemBody::new(&common::quarter(&half), None).expect("body")
}

/// The reported failure (hemisphere R = 1 m in 20 m at ω = 2.9 rad/s,
/// Kh = 17.15, "singular") and frequencies around and beyond it now solve.
/// Against deep water the difference is the bed's (physical) effect: bounded
/// here by 1e-3 (measured ≤ 2e-4: the images at ≥ 2h = 40R seen through the
/// k ≪ K part of the integral, which decays like 1/(Kh) and (R/h)³).
#[test]
fn hemisphere_in_20m_solves_at_every_frequency() {
    let body = body();
    for omega in [2.0, 2.9, 3.5, 8.0] {
        for d in against_deep(&body, 20.0, omega) {
            assert!(d < 1e-3, "ω = {omega}: {d:e}");
        }
    }
}

/// Deep limit at large Kh: with the bed 1000 R away the finite-depth solve
/// equals the deep-water one through the band Kh ≈ 15–18.5 where tanh(Kh) = 1
/// to a few ulps (the failure), and beyond (k₀ = K in floating point at
/// Kh = 25, 40): surge (no net flux: the bed's effect is (R/2h)³ ≈ 1e-10) to 1e-6
/// relative; heave (net flux Q₃ = πR²) to 1e-5, its potential feels the
/// O(1/h) change of G near the surface, O(R/h) = 1e-3 relative at most
/// (measured ≤ 2.1e-6).
#[test]
fn deep_limit_at_large_kh() {
    let body = body();
    let h = 1000.0;
    for kh in [15.0, 17.15, 17.68, 25.0, 40.0] {
        let omega = (kh / h * G).sqrt();
        let d = against_deep(&body, h, omega);
        for (i, &e) in d.iter().enumerate() {
            let tolerance = if i < 3 { 1e-6 } else { 1e-5 };
            assert!(e < tolerance, "Kh = {kh}, entry {i}: {e:e}");
        }
    }
}
