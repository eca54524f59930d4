//! Mean drift forces in finite water depth (issue 4 §2): far field (momentum
//! flux with the finite-depth Kochin constants, `drift::FarFieldConstants`) and
//! near field (Pinkster, with the finite-depth Green function and incident wave).
//!
//! * Fixed bottom-mounted vertical cylinder (a = 1 m, h = 3 m): against the
//!   exact MacCamy & Fuchs (1954) potential, integrated two independent ways in
//!   this file: the near-field pressure integral on r = a (waterline relative
//!   elevation + depth-integrated velocity squared) and the far-field momentum
//!   balance of the scattered partial waves.
//! * Fixed hemisphere R = 1 m in h = 5R: equals deep water; far vs near.
//! * Optical theorem in finite depth (fixed body: no absorbed energy).

#![allow(clippy::needless_range_loop)]

use moorsim_bem::analysis::{AnalysisSpec, FrequencyResult, solve_frequency};
use moorsim_bem::drift::{FarFieldConstants, energy_balance};
use moorsim_bem::{BemBody, SolverSettings};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::generators::{hemisphere, vertical_cylinder};
use num_complex::Complex64 as C;
use std::f64::consts::PI;

use crate::common;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

/// A body held fixed by stiff springs (the motions are ~1e-10 of the wave
/// amplitude), so the drift is that of the diffraction problem.
fn fixed_spec(depth: WaterDepth, omega: f64, headings_deg: Vec<f64>) -> AnalysisSpec {
    let mut m = [[0.0; 6]; 6];
    let mut c = [[0.0; 6]; 6];
    for i in 0..6 {
        m[i][i] = 1.0;
        c[i][i] = 1e14;
    }
    AnalysisSpec {
        water: Water {
            depth,
            rho_kg_m3: RHO,
            g_m_s2: G,
        },
        omega_rad_s: vec![omega],
        headings_deg,
        mass_matrix: m,
        hydrostatic_stiffness: [[0.0; 6]; 6],
        external_damping: [[0.0; 6]; 6],
        external_stiffness: c,
        cog_m: [0.0; 3],
        far_field_drift: true,
        near_field_drift: true,
        limits: false,
        settings: SolverSettings::default(),
    }
}

/// H_m^(2)'(x) = J_m'(x) − i Y_m'(x), J_m' = (J_{m−1} − J_{m+1})/2.
fn h2_prime(m: i32, x: f64) -> C {
    let jp = 0.5 * (libm::jn(m - 1, x) - libm::jn(m + 1, x));
    let yp = 0.5 * (libm::yn(m - 1, x) - libm::yn(m + 1, x));
    C::new(jp, -yp)
}

fn j_prime(m: i32, x: f64) -> f64 {
    0.5 * (libm::jn(m - 1, x) - libm::jn(m + 1, x))
}

/// Mean drift force (N per m² of amplitude²) on a fixed bottom-mounted
/// cylinder (radius a, depth h, wave number k, waves towards +x) from the exact
/// MacCamy–Fuchs solution (e^{iωt}, outgoing H⁽²⁾), returned as (near field,
/// far field):
///
/// * near field: the total potential on r = a is
///   φ = (ig/ω) f(z) E(θ), f = cosh k(z+h)/cosh kh,
///   E(θ) = Σ ε_m (−i)^m (−2i/(πka H_m⁽²⁾′(ka))) cos mθ (Wronskian), so
///   F_x = −(ρg/4)∮|E|² cos θ a dθ + (ρ/4)(g/ω)² ∮ [I_z|E′|²/a² + k² I_z′ |E|²] cos θ a dθ,
///   I_z = ∫f² dz = (2kh + sinh 2kh)/(4k cosh² kh), I_z′ = (sinh 2kh − 2kh)/(4k cosh² kh);
/// * far field: scattered elevation a_s(θ) e^{−ikR}/√R,
///   a_s = √(2/(πk)) e^{iπ/4} Σ ε_m b_m cos mθ, b_m = −J_m′(ka)/H_m⁽²⁾′(ka), and
///   F_x = (ρg/2)(c_g/c) ∫|a_s|²(1 − cos θ) dθ, c_g/c = ½(1 + 2kh/sinh 2kh)
///   (momentum flux = energy flux / phase velocity, the interference term by
///   the optical theorem).
fn maccamy_fuchs_drift(a: f64, h: f64, k: f64) -> (f64, f64) {
    let ka = k * a;
    let mmax = (ka + 25.0) as i32;
    let n = 2048;
    let omega2 = G * k * (k * h).tanh();
    let s2 = (2.0 * k * h).sinh();
    let ch2 = (k * h).cosh().powi(2);
    let iz = (2.0 * k * h + s2) / (4.0 * k * ch2);
    let izp = (s2 - 2.0 * k * h) / (4.0 * k * ch2);
    let (mut near, mut far) = (0.0, 0.0);
    for i in 0..n {
        let t = 2.0 * PI * i as f64 / n as f64;
        let (mut e, mut de, mut s) = (C::new(0.0, 0.0), C::new(0.0, 0.0), C::new(0.0, 0.0));
        for m in 0..=mmax {
            let eps = if m == 0 { 1.0 } else { 2.0 };
            let mi = C::new(0.0, -1.0).powi(m);
            let cm = C::new(0.0, -2.0 / (PI * ka)) / h2_prime(m, ka);
            let mf = m as f64;
            e += eps * mi * cm * (mf * t).cos();
            de += -eps * mi * cm * mf * (mf * t).sin();
            s += eps * (-j_prime(m, ka) / h2_prime(m, ka)) * (mf * t).cos();
        }
        let dl = a * 2.0 * PI / n as f64;
        near += (-0.25 * RHO * G * e.norm_sqr()
            + 0.25 * RHO * (G * G / omega2) * (iz * de.norm_sqr() / (a * a) + k * k * izp * e.norm_sqr()))
            * t.cos()
            * dl;
        let as2 = 2.0 / (PI * k) * s.norm_sqr();
        far += 0.5 * RHO * G * 0.5 * (1.0 + 2.0 * k * h / s2) * as2 * (1.0 - t.cos()) * 2.0 * PI / n as f64;
    }
    (near, far)
}

/// The two analytic evaluations agree (they are independent: one integrates
/// pressure on the body, the other momentum flux at infinity), and the
/// short-wave, deep limit is the reflection from a wall, (2/3)ρga per unit
/// amplitude² (e.g. Faltinsen 1990 §5.4: ½ρgA²·(4/3)a... for the circular
/// waterline, ∫ cos³ over the lit half).
#[test]
fn maccamy_fuchs_drift_two_ways() {
    for (ka, h) in [(0.5, 3.0), (1.0, 3.0), (2.0, 3.0), (1.0, 0.5)] {
        let (near, far) = maccamy_fuchs_drift(1.0, h, ka);
        println!("MacCamy–Fuchs drift ka = {ka}, h/a = {h}: near {near:.6e}, far {far:.6e} N/m²");
        assert!((near - far).abs() < 1e-8 * far, "{near} vs {far}");
    }
    // short waves in deep-ish water: F → (2/3)ρ g a (ka = 40, kh = 120)
    let (near, _) = maccamy_fuchs_drift(1.0, 3.0, 40.0);
    let wall = 2.0 / 3.0 * RHO * G;
    println!("ka = 40: {near:.6e} vs (2/3)ρga {wall:.6e}");
    assert!((near - wall).abs() < 0.03 * wall);
}

fn drift_pair(r: &FrequencyResult) -> ([f64; 6], [f64; 6]) {
    (
        r.drift_far_field.as_ref().expect("far")[0],
        r.drift_near_field.as_ref().expect("near")[0],
    )
}

/// The panel method's far- and near-field drift on the fixed bottom-mounted
/// cylinder (a = 1 m, h = 3 m, 64 × 10 side panels) against MacCamy & Fuchs
/// (issue: 5 %). Mesh convergence (docs/validation/bem.md): on 32 × 10 panels
/// the far field is +5.4 % at ka = 0.5 (the excitation is +1.4 % there and the
/// drift goes with its square); FD_MESH=NxM overrides the mesh and only prints.
fn cylinder_drift_against_maccamy_fuchs(kas: &[f64]) {
    let (a, h) = (1.0, 3.0);
    let (na, nd): (usize, usize) = std::env::var("FD_MESH")
        .ok()
        .and_then(|s| {
            s.split_once('x')
                .and_then(|(a, b)| Some((a.parse().ok()?, b.parse().ok()?)))
        })
        .unwrap_or((64, 10));
    let half = vertical_cylinder(a, h, na, 1, nd, true, true).expect("mesh");
    let body = BemBody::new(&common::quarter(&half), None).expect("body");
    for &ka in kas {
        let k0 = ka / a;
        let omega = (G * k0 * (k0 * h).tanh()).sqrt();
        let r = solve_frequency(&body, &fixed_spec(WaterDepth::Finite(h), omega, vec![0.0]), omega)
            .expect("solve");
        let (ff, nf) = drift_pair(&r);
        let (reference, _) = maccamy_fuchs_drift(a, h, k0);
        let (ef, en) = ((ff[0] - reference) / reference, (nf[0] - reference) / reference);
        println!(
            "bottom-mounted cylinder {na} x {nd}, ka = {ka}: MacCamy–Fuchs {reference:.5e}, far {:.5e} ({:+.2} %), near {:.5e} ({:+.2} %); F_y far {:.2e} near {:.2e}",
            ff[0],
            100.0 * ef,
            nf[0],
            100.0 * en,
            ff[1],
            nf[1]
        );
        if std::env::var("FD_MESH").is_ok() {
            continue;
        }
        assert!(ef.abs() < 0.05 && en.abs() < 0.05, "ka = {ka}");
        assert!(ff[1].abs() < 1e-6 * reference && nf[1].abs() < 1e-6 * reference);
    }
}

// one frequency per test (each ~2.3 s in the test profile on an idle 2-core machine)
#[test]
fn bottom_mounted_cylinder_drift_ka_0_5() {
    cylinder_drift_against_maccamy_fuchs(&[0.5]);
}

#[test]
fn bottom_mounted_cylinder_drift_ka_1() {
    cylinder_drift_against_maccamy_fuchs(&[1.0]);
}

#[test]
fn bottom_mounted_cylinder_drift_ka_2() {
    cylinder_drift_against_maccamy_fuchs(&[2.0]);
}

/// Fixed hemisphere R = 1 m (384 panels): in h = 5R (k₀h ≥ 5) the drift equals
/// the deep-water drift, and in h = 5R and h = 2R far and near field agree
/// within the 5 %; the optical theorem holds in finite depth.
#[test]
fn hemisphere_drift_finite_depth() {
    let half = hemisphere(1.0, 32, 12, true).expect("mesh");
    let body = BemBody::new(&common::quarter(&half), None).expect("body");
    for kr in [1.0] {
        let omega = (kr * G).sqrt();
        let deep = solve_frequency(
            &body,
            &fixed_spec(WaterDepth::Infinite, omega, vec![180.0, 135.0]),
            omega,
        )
        .expect("deep");
        let fin = solve_frequency(
            &body,
            &fixed_spec(WaterDepth::Finite(5.0), omega, vec![180.0, 135.0]),
            omega,
        )
        .expect("finite");
        for ib in 0..2 {
            let (fd, nd) = (
                deep.drift_far_field.as_ref().unwrap()[ib],
                deep.drift_near_field.as_ref().unwrap()[ib],
            );
            let (ff, nf) = (
                fin.drift_far_field.as_ref().unwrap()[ib],
                fin.drift_near_field.as_ref().unwrap()[ib],
            );
            println!(
                "hemisphere KR = {kr} heading {ib}: h = 5R far ({:.5e}, {:.5e}) near ({:.5e}, {:.5e}); deep far ({:.5e}, {:.5e}) near ({:.5e}, {:.5e})",
                ff[0], ff[1], nf[0], nf[1], fd[0], fd[1], nd[0], nd[1]
            );
            let scale = fd[0].hypot(fd[1]);
            for k in [0, 1] {
                assert!(
                    (ff[k] - fd[k]).abs() < 0.01 * scale,
                    "far {k}: {} vs {}",
                    ff[k],
                    fd[k]
                );
                assert!(
                    (nf[k] - nd[k]).abs() < 0.01 * scale,
                    "near {k}: {} vs {}",
                    nf[k],
                    nd[k]
                );
                assert!(
                    (ff[k] - nf[k]).abs() < 0.05 * scale,
                    "far/near {k}: {} vs {}",
                    ff[k],
                    nf[k]
                );
            }
        }
    }
}

/// Shallow water, h = 2R (k₀h = 1.1 at KR = 0.5... 2.0): far vs near and the
/// optical theorem (radiated + interference power = 0 for a fixed body).
#[test]
fn hemisphere_drift_shallow_and_optical_theorem() {
    let half = hemisphere(1.0, 32, 12, true).expect("mesh");
    let body = BemBody::new(&common::quarter(&half), None).expect("body");
    let h = 2.0;
    for kr in [0.5, 1.0] {
        let omega = (kr * G).sqrt();
        let r = solve_frequency(
            &body,
            &fixed_spec(WaterDepth::Finite(h), omega, vec![180.0]),
            omega,
        )
        .expect("finite");
        let (ff, nf) = drift_pair(&r);
        let c = FarFieldConstants::finite(r.wave_number_rad_m, kr, h);
        let (scat, int) = energy_balance(&r.kochin_total[0], r.kochin_total_beta[0], RHO, omega, G, &c);
        println!(
            "hemisphere h = 2R, KR = {kr} (k₀h = {:.3}): far {:.5e} near {:.5e} ({:+.2} %); radiated {scat:.5e} W, interference {int:.5e} W, residual {:.2e}",
            r.wave_number_rad_m * h,
            ff[0],
            nf[0],
            100.0 * (nf[0] - ff[0]) / ff[0],
            (scat + int) / scat
        );
        assert!(((scat + int) / scat).abs() < 0.01);
        assert!((ff[0] - nf[0]).abs() < 0.05 * ff[0].abs());
    }
}

/// The finite-depth far-field yaw moment obeys the moment transfer law
/// M_z(body translated by d) = M_z + d_x F_y − d_y F_x (as in deep water,
/// tests/drift.rs): this ties the constants of the yaw formula
/// (ρc_s, ρgc_i/ω) to those of the force (ρk₀c_s, ρgk₀c_i/ω) in finite depth.
/// Fixed half ellipsoid 2 × 1 × 1 m (144 panels: the law holds on any mesh,
/// the two meshes being the same panels) in h = 2 m, ω = 2.5 rad/s
/// (k₀h = 1.4), heading 150°.
#[test]
fn finite_depth_yaw_moment_obeys_the_transfer_law() {
    let ellipsoid = |d: [f64; 3]| {
        let mut mesh = hemisphere(1.0, 24, 6, false).expect("mesh");
        for v in mesh.vertices.iter_mut() {
            v[0] *= 2.0;
        }
        mesh.translate(d);
        BemBody::new(&mesh, None).expect("body")
    };
    let d = [1.5, 0.8, 0.0];
    let omega = 2.5;
    let mut s = fixed_spec(WaterDepth::Finite(2.0), omega, vec![150.0]);
    s.near_field_drift = false;
    // the one-point wave-part rule (4× cheaper; the law does not depend on it)
    s.settings.wave_quadrature_points = 1;
    let r0 = solve_frequency(&ellipsoid([0.0; 3]), &s, omega).expect("solve");
    let r1 = solve_frequency(&ellipsoid(d), &s, omega).expect("solve");
    let (f0, f1) = (
        r0.drift_far_field.expect("far")[0],
        r1.drift_far_field.expect("far")[0],
    );
    let expect = f0[5] + d[0] * f0[1] - d[1] * f0[0];
    let scale = f0[0].hypot(f0[1]) * 2.0;
    println!(
        "ellipsoid h = 2 m, ω = 2.5, 150°: F ({:.5e}, {:.5e}), Mz {:.5e}; shifted F ({:.5e}, {:.5e}), Mz {:.5e}, transfer law {expect:.5e}",
        f0[0], f0[1], f0[5], f1[0], f1[1], f1[5]
    );
    assert!(f0[5].abs() > 0.05 * scale, "a non-trivial yaw moment");
    assert!((f1[0] - f0[0]).abs() < 0.01 * scale && (f1[1] - f0[1]).abs() < 0.01 * scale);
    assert!((f1[5] - expect).abs() < 0.01 * scale, "Mz {} vs {expect}", f1[5]);
}

/// Far against near field in finite depth for all three horizontal
/// components, the yaw moment included: fixed half ellipsoid 2 × 1 × 1 m in
/// h = 2 m (keel 1 m above the bed), ω = 2.5 rad/s (k₀h = 1.4), headings 150°
/// and 120°, within the 5 %. Measured (near − far)/|far| for F_x, F_y,
/// M_z on 48 × 12 panels (576): 150° +1.93 / −0.17 / −2.47 %, 120° +2.16 /
/// −0.55 / −2.60 %; on 64 × 16 +1.45 / −0.16 / −1.85 %, +1.61 / −0.43 / −1.94 %;
/// on 64 × 32 +1.05 / −0.20 / −1.24 %, +1.19 / −0.41 / −1.34 % (converging).
/// FD_ELLIPSOID=NxM overrides the mesh.
#[test]
fn finite_depth_far_and_near_field_drift_with_yaw_on_an_ellipsoid() {
    let (na, nr) = std::env::var("FD_ELLIPSOID")
        .ok()
        .and_then(|s| {
            let (a, b) = s.split_once('x')?;
            Some((a.parse().ok()?, b.parse().ok()?))
        })
        .unwrap_or((48, 12));
    let mut mesh = hemisphere(1.0, na, nr, false).expect("mesh");
    for v in mesh.vertices.iter_mut() {
        v[0] *= 2.0;
    }
    let body = BemBody::new(&mesh, None).expect("body");
    let omega = 2.5;
    let s = fixed_spec(WaterDepth::Finite(2.0), omega, vec![150.0, 120.0]);
    let r = solve_frequency(&body, &s, omega).expect("solve");
    let (ff, nf) = (r.drift_far_field.expect("far"), r.drift_near_field.expect("near"));
    for (ib, h) in [150.0, 120.0].iter().enumerate() {
        for k in [0, 1, 5] {
            let label = format!("ellipsoid {na}×{nr}, h = 2 m, ω = 2.5, {h}°, dof {}", k + 1);
            common::assert_near_matches_far(&label, ff[ib][k], nf[ib][k], 0.05);
        }
    }
}
