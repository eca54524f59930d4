//! Finite water depth (issue 4 §2, §4): the panel method with the
//! finite-depth Green function ([`moorsim_bem::green::finite`]).
//!
//! * A bottom-mounted vertical cylinder (radius a = 1 m, depth h = 3 m, mesh
//!   from the bed to the free surface, no bottom panels): horizontal wave
//!   force against MacCamy & Fuchs (1954),
//!   |F| = 4ρgA tanh(kh) / (k² |H₁⁽¹⁾′(ka)|).
//! * A floating hemisphere (R = 1 m) in h = 5 m at KR = 1 (k₀h = 5): heave
//!   added mass and damping equal the infinite-depth solution within 1 %.

#![allow(clippy::needless_range_loop)]

use moorsim_bem::analysis::{AnalysisSpec, solve_frequency};
use moorsim_bem::{BemBody, SolverSettings};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::generators::{hemisphere, vertical_cylinder};
use std::f64::consts::PI;

use crate::common;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn spec(depth: WaterDepth, omega: f64, mass: f64, c33: f64) -> AnalysisSpec {
    let mut m = [[0.0; 6]; 6];
    let mut c = [[0.0; 6]; 6];
    for i in 0..6 {
        m[i][i] = mass.max(1.0);
        c[i][i] = 1.0;
    }
    c[2][2] = c33.max(1.0);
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

/// |H₁⁽¹⁾′(x)| = √(J₁′² + Y₁′²), J₁′ = J₀ − J₁/x, Y₁′ = Y₀ − Y₁/x.
fn abs_h1_prime(x: f64) -> f64 {
    let jp = libm::j0(x) - libm::j1(x) / x;
    let yp = libm::y0(x) - libm::y1(x) / x;
    jp.hypot(yp)
}

/// MacCamy & Fuchs (1954): the analytic linear diffraction force on a
/// bottom-mounted cylinder; the panel result must be within 2 % (issue 4 §4)
/// on a 32 × 10 mesh (the side from the bed to the free surface).
#[test]
fn maccamy_fuchs_bottom_mounted_cylinder() {
    let (a, h) = (1.0, 3.0);
    let half = vertical_cylinder(a, h, 32, 1, 10, true, true).expect("mesh");
    let body = BemBody::new(&common::quarter(&half), None).expect("body");
    for ka in [0.5, 1.0, 2.0] {
        let k0 = ka / a;
        let omega = (G * k0 * (k0 * h).tanh()).sqrt();
        let r = solve_frequency(&body, &spec(WaterDepth::Finite(h), omega, 0.0, 0.0), omega).expect("solve");
        let ours = r.excitation[0][0].norm();
        let reference = 4.0 * RHO * G * (k0 * h).tanh() / (k0 * k0 * abs_h1_prime(ka));
        let rel = (ours - reference) / reference;
        println!(
            "MacCamy–Fuchs ka={ka} h/a={}: |F_x| {ours:.6e} N/m vs {reference:.6e} ({:+.2} %), wave number {:.6}",
            h / a,
            rel * 100.0,
            r.wave_number_rad_m
        );
        assert!((r.wave_number_rad_m - k0).abs() < 1e-10 * k0);
        assert!(rel.abs() < 0.02, "ka = {ka}: {ours} vs {reference}");
        // Haskind (finite-depth incident potential) vs direct pressure integration
        let hk = r.haskind[0][0].norm();
        println!(
            "  Haskind |F_x| {hk:.6e} ({:+.2} % vs direct)",
            (hk - ours) / ours * 100.0
        );
    }
}

/// Deep-ish finite water (k₀h = 5) gives the infinite-depth heave
/// coefficients within 1 % (the bed effect is O(e^{−2kh}) for the wave part
/// and O((R/2h)³) for the static image).
#[test]
fn hemisphere_heave_deep_limit() {
    let half = hemisphere(1.0, 32, 12, true).expect("mesh");
    let body = BemBody::new(&common::quarter(&half), None).expect("body");
    let omega = (1.0 * G).sqrt();
    let vol = 2.0 / 3.0 * PI;
    let deep = solve_frequency(
        &body,
        &spec(WaterDepth::Infinite, omega, RHO * vol, RHO * G * PI),
        omega,
    )
    .expect("deep");
    let fin = solve_frequency(
        &body,
        &spec(WaterDepth::Finite(5.0), omega, RHO * vol, RHO * G * PI),
        omega,
    )
    .expect("finite");
    let (ad, af) = (deep.added_mass[2][2], fin.added_mass[2][2]);
    let (bd, bf) = (deep.damping[2][2], fin.damping[2][2]);
    println!(
        "hemisphere KR=1, h = 5R: A33 {af:.6e} (deep {ad:.6e}, {:+.3} %), B33 {bf:.6e} (deep {bd:.6e}, {:+.3} %)",
        (af - ad) / ad * 100.0,
        (bf - bd) / bd * 100.0
    );
    println!(
        "  B33 far field finite {:.6e} deep {:.6e}",
        fin.damping_far_field[2][2], deep.damping_far_field[2][2]
    );
    assert!((af - ad).abs() < 0.01 * ad);
    assert!((bf - bd).abs() < 0.01 * bd);
    assert!((fin.damping_far_field[2][2] - bf).abs() < 0.04 * bf);
}

/// Bad input in finite depth: a mesh below the bed (frequency and limits) —
/// clear errors naming the key, no panic.
#[test]
fn finite_depth_errors() {
    let half = vertical_cylinder(1.0, 3.0, 8, 1, 2, true, true).expect("mesh");
    let body = BemBody::new(&common::quarter(&half), None).expect("body");
    let omega = 2.0;
    let too_shallow = solve_frequency(&body, &spec(WaterDepth::Finite(2.0), omega, 0.0, 0.0), omega);
    let msg = too_shallow.expect_err("mesh below the bed").to_string();
    assert!(msg.contains("water_depth_m") && msg.contains("sea bed"), "{msg}");
    // the limits check the depth too
    let water = spec(WaterDepth::Finite(2.0), omega, 0.0, 0.0).water;
    for fs in [
        moorsim_bem::FreeSurface::ZeroFrequency,
        moorsim_bem::FreeSurface::InfiniteFrequency,
    ] {
        let lim = moorsim_bem::analysis::limit_added_mass(&body, &water, fs, &SolverSettings::default());
        let msg = lim.expect_err("mesh below the bed").to_string();
        assert!(msg.contains("water_depth_m") && msg.contains("sea bed"), "{msg}");
    }
}
