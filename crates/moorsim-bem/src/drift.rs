//! Mean wave drift forces in regular waves, per unit wave amplitude squared.
//!
//! **Far field** (momentum conservation; Maruo 1960, Newman 1967), deep
//! water, from the Kochin function H(θ) of the total disturbance (diffraction
//! plus radiation by the body motion, [`crate::solver::kochin_deep`]):
//!
//! ```text
//! F_x = −(ρK²/8π) ∫₀^{2π} |H(θ)|² cos θ dθ − (ρω/2) Re H(β) cos β,
//! F_y = −(ρK²/8π) ∫₀^{2π} |H(θ)|² sin θ dθ − (ρω/2) Re H(β) sin β.
//! ```
//!
//! The first term is the momentum flux of the scattered waves, the second the
//! incident–scattered interference (stationary phase at θ = β). The same
//! interference gives the energy balance (ρωK/8π)∫|H|²dθ = −(ρg/2) Re H(β)
//! for a body that absorbs no energy (optical theorem), checked in the tests.
//!
//! The yaw moment follows from the mean angular-momentum flux through a
//! large vertical cylinder, M_z = −ρ ∫∫ ⟨φ_θ φ_R⟩ dS (the pressure has no moment
//! arm there; Newman 1967), with the far field above and the incident wave,
//! evaluated by stationary phase as for the force:
//!
//! ```text
//! M_z = (ρK/8π) Im ∫₀^{2π} H′(θ) H*(θ) dθ + (ρg/2ω) Im H′(β),     H′ = dH/dθ.
//! ```
//!
//! (derivation in docs/theory/bem.md; checked by the moment transfer law
//! under a translation of the body, tests/drift.rs).
//!
//! **Finite depth** (docs/theory/bem.md §5b): [`far_field`] and
//! [`far_field_yaw`] with [`FarFieldConstants::finite`] — the same formulas
//! with K → k₀ and the constants of the finite-depth Kochin function
//! (c_s = κ/8π, c_i = ½); tests/finite_depth_drift.rs.
//!
//! **Near field** (direct pressure integration; Pinkster 1980 eq. 4.30,
//! Pinkster & van Oortmerssen 1977), with n out of the body and X = ξ + α × x:
//!
//! ```text
//! F = −(ρg/4) ∮_WL |ζ_r|² N/√(1−n_z²) dl                (I  relative elevation)
//!     + (ρ/4) ∫∫ |∇φ̂|² N dS                            (II velocity squared)
//!     + (ρ/2) Re ∫∫ X̂ · (iω ∇φ̂)* N dS                   (III motion × pressure gradient)
//!     + ½ Re[α̂ × F̂₁*]                                  (IV rotation × first-order inertia force)
//! ```
//!
//! with ζ_r = −(iω/g) φ̂ − X̂₃ at the waterline (φ̂ evaluated at the waterline
//! segment midpoints from the source distribution, not at the top-row
//! centroids), φ̂ the total first-order potential, N the generalised normal and
//! F̂₁ = −ω² M ξ̂ (force and moment parts rotated separately; external springs or
//! dampers are not in F̂₁, so term IV is incomplete for moored bodies). The second-order hydrostatic terms of heave, roll
//! and pitch are not included; surge, sway and yaw are complete.

use std::f64::consts::PI;

use moorsim_core::{Result, Water};
use num_complex::Complex64;

use crate::body::BemBody;
use crate::rankine::{cross, norm, sub};
use crate::solver::FieldSolution;

type C = Complex64;

/// Far-field drift [F_x, F_y, NaN, NaN, NaN, NaN] (the yaw moment from
/// [`far_field_yaw_deep`] is filled in by the caller) from the Kochin function of
/// the total disturbance sampled uniformly on [0, 2π) and its value at β.
pub fn far_field_deep(h: &[C], h_beta: C, beta_rad: f64, rho: f64, omega: f64, k: f64) -> [f64; 6] {
    let n = h.len();
    let dth = 2.0 * PI / n as f64;
    let (mut sx, mut sy) = (0.0, 0.0);
    for (i, v) in h.iter().enumerate() {
        let t = i as f64 * dth;
        let m = v.norm_sqr();
        sx += m * t.cos();
        sy += m * t.sin();
    }
    let c = rho * k * k / (8.0 * PI) * dth;
    let (sb, cb) = beta_rad.sin_cos();
    let fx = -c * sx - 0.5 * rho * omega * h_beta.re * cb;
    let fy = -c * sy - 0.5 * rho * omega * h_beta.re * sb;
    [fx, fy, f64::NAN, f64::NAN, f64::NAN, f64::NAN]
}

/// Far-field (angular momentum flux) mean yaw moment per unit amplitude²,
/// from H, H′ = dH/dθ sampled uniformly on [0, 2π) and H′(β):
/// M_z = (ρK/8π) Im ∫₀^{2π} H′ H* dθ + (ρg/2ω) Im H′(β) (module docs).
pub fn far_field_yaw_deep(
    h: &[C],
    h_prime: &[C],
    h_prime_beta: C,
    rho: f64,
    omega: f64,
    k: f64,
    g: f64,
) -> f64 {
    let n = h.len();
    let s: f64 = h.iter().zip(h_prime).map(|(a, d)| (d * a.conj()).im).sum::<f64>() * 2.0 * PI / n as f64;
    rho * k / (8.0 * PI) * s + 0.5 * rho * g / omega * h_prime_beta.im
}

/// The optical-theorem residual (ρωK/8π)∫|H|² + (ρg/2)Re H(β) (power, W per
/// unit amplitude²): zero for a body that absorbs no energy.
pub fn energy_residual(h: &[C], h_beta: C, rho: f64, omega: f64, k: f64, g: f64) -> (f64, f64) {
    let n = h.len();
    let s: f64 = h.iter().map(|v| v.norm_sqr()).sum::<f64>() * 2.0 * PI / n as f64;
    let scattered = rho * omega * k / (8.0 * PI) * s;
    let interference = 0.5 * rho * g * h_beta.re;
    (scattered, interference)
}

/// Far-field constants of the Kochin function in any depth (docs/theory/bem.md
/// §5b). With the far field of a source distribution
/// φ ~ (iκ/2) √(2/(πk₀R)) e^{iπ/4} f(z) e^{−ik₀R} H(θ), f(z) = cosh k₀(z+h)/cosh k₀h
/// (deep water: κ = K, f = e^{Kz}), the radiated power is ρω c_s ∫|H|² dθ and
/// the incident–scattered interference power ρg c_i Re H(β), with
/// c_s = κ² I_z/(4π), c_i = κ I_z, I_z = ∫_{−h}^0 f² dz; the scattered and
/// interference momentum fluxes are these powers divided by the phase
/// velocity ω/k₀, and the angular-momentum fluxes these powers divided by ω.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FarFieldConstants {
    /// Wave number of the radiated waves (K deep, k₀ in depth h), rad/m.
    pub k_rad_m: f64,
    /// c_s = κ² I_z/(4π), 1/m (deep water: K/8π).
    pub scattered: f64,
    /// c_i = κ I_z, dimensionless (deep water: ½).
    pub interference: f64,
}

impl FarFieldConstants {
    /// Deep water at K = ω²/g.
    pub fn deep(k_inf_rad_m: f64) -> Self {
        FarFieldConstants {
            k_rad_m: k_inf_rad_m,
            scattered: k_inf_rad_m / (8.0 * PI),
            interference: 0.5,
        }
    }

    /// Depth h: κ = k₀²/((k₀² − K²)h + K) (the coefficient C₀ cosh² k₀h of John's
    /// series), I_z = (2k₀h + sinh 2k₀h)/(4k₀ cosh² k₀h), both written with
    /// e^{−2k₀h} so that they do not overflow; they tend to K and 1/(2K) as
    /// k₀h → ∞ (the deep-water constants).
    pub fn finite(k0_rad_m: f64, k_inf_rad_m: f64, depth_m: f64) -> Self {
        let (k, kk, h) = (k0_rad_m, k_inf_rad_m, depth_m);
        let kappa = k * k / ((k * k - kk * kk) * h + kk);
        let eh = (-2.0 * k * h).exp();
        let iz = (8.0 * k * h * eh / ((1.0 + eh) * (1.0 + eh)) + 2.0 * (1.0 - eh) / (1.0 + eh)) / (4.0 * k);
        FarFieldConstants {
            k_rad_m: k,
            scattered: kappa * kappa * iz / (4.0 * PI),
            interference: kappa * iz,
        }
    }
}

/// Far-field drift in any depth, [F_x, F_y, NaN, NaN, NaN, NaN] per unit
/// amplitude² (the yaw moment from [`far_field_yaw`]):
/// F = −ρk c_s ∫|H|² (cos θ, sin θ) dθ − (ρgk c_i/ω) Re H(β) (cos β, sin β)
/// (docs/theory/bem.md §5b; equals [`far_field_deep`] with the deep constants).
pub fn far_field(
    h: &[C],
    h_beta: C,
    beta_rad: f64,
    rho: f64,
    omega: f64,
    g: f64,
    c: &FarFieldConstants,
) -> [f64; 6] {
    let n = h.len();
    let dth = 2.0 * PI / n as f64;
    let (mut sx, mut sy) = (0.0, 0.0);
    for (i, v) in h.iter().enumerate() {
        let t = i as f64 * dth;
        let m = v.norm_sqr();
        sx += m * t.cos();
        sy += m * t.sin();
    }
    let k = c.k_rad_m;
    let scat = rho * k * c.scattered * dth;
    let int = rho * g * k * c.interference / omega * h_beta.re;
    let (sb, cb) = beta_rad.sin_cos();
    [
        -scat * sx - int * cb,
        -scat * sy - int * sb,
        f64::NAN,
        f64::NAN,
        f64::NAN,
        f64::NAN,
    ]
}

/// Far-field mean yaw moment in any depth:
/// M_z = ρ c_s Im ∫ H′H* dθ + (ρg c_i/ω) Im H′(β) (equals [`far_field_yaw_deep`]
/// with the deep constants).
pub fn far_field_yaw(
    h: &[C],
    h_prime: &[C],
    h_prime_beta: C,
    rho: f64,
    omega: f64,
    g: f64,
    c: &FarFieldConstants,
) -> f64 {
    let n = h.len();
    let s: f64 = h.iter().zip(h_prime).map(|(a, d)| (d * a.conj()).im).sum::<f64>() * 2.0 * PI / n as f64;
    rho * c.scattered * s + rho * g * c.interference / omega * h_prime_beta.im
}

/// The optical-theorem terms in any depth: (radiated power ρω c_s ∫|H|²,
/// interference power ρg c_i Re H(β)); their sum is zero for a body that
/// absorbs no energy.
pub fn energy_balance(h: &[C], h_beta: C, rho: f64, omega: f64, g: f64, c: &FarFieldConstants) -> (f64, f64) {
    let n = h.len();
    let s: f64 = h.iter().map(|v| v.norm_sqr()).sum::<f64>() * 2.0 * PI / n as f64;
    (
        rho * omega * c.scattered * s,
        rho * g * c.interference * h_beta.re,
    )
}

/// Waterline segments of the full body: (element index, midpoint, length).
pub fn waterline_segments(body: &BemBody) -> Vec<(usize, [f64; 3], f64)> {
    let mut size: f64 = 0.0;
    for el in &body.elements {
        size = size.max(el.flat.radius);
    }
    let tol = 1e-6 * size.max(1e-300);
    let mut out = Vec::new();
    for j in body.body_indices() {
        let p = &body.elements[j].flat;
        let nv = p.n_vertices;
        for e in 0..nv {
            let a = p.vertices[e];
            let b = p.vertices[(e + 1) % nv];
            if a[2].abs() < tol && b[2].abs() < tol {
                let l = norm(sub(b, a));
                if l > tol {
                    out.push((j, [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.0], l));
                }
            }
        }
    }
    out
}

/// Near-field drift, all 6 DOF (module docs); `waterline` from
/// [`waterline_segments`] and `waterline_phi` the total first-order potential at
/// their midpoints.
#[allow(clippy::too_many_arguments)]
pub fn near_field(
    body: &BemBody,
    sol: &FieldSolution,
    incident: &[(C, [C; 3])],
    diffraction_index: usize,
    rao: &[C; 6],
    omega: f64,
    water: &Water,
    mass_matrix: &[[f64; 6]; 6],
    waterline: &[(usize, [f64; 3], f64)],
    waterline_phi: &[C],
) -> Result<[f64; 6]> {
    let rho = water.rho_kg_m3;
    let g = water.g_m_s2;
    let vel = sol
        .velocity
        .as_ref()
        .ok_or_else(|| moorsim_core::Error::invalid("drift", "near-field drift needs the body velocities"))?;
    let iw = C::new(0.0, omega);
    let xt = [rao[0], rao[1], rao[2]];
    let al = [rao[3], rao[4], rao[5]];
    let motion = |x: [f64; 3]| -> [C; 3] {
        // ξ + α × x
        [
            xt[0] + al[1] * x[2] - al[2] * x[1],
            xt[1] + al[2] * x[0] - al[0] * x[2],
            xt[2] + al[0] * x[1] - al[1] * x[0],
        ]
    };
    let mut f = [0.0; 6];
    // II and III
    for j in body.body_indices() {
        let el = &body.elements[j];
        let a = el.flat.area;
        let mut u = incident[j].1;
        for c in 0..3 {
            u[c] += vel[diffraction_index][j][c];
            for (m, r) in rao.iter().enumerate() {
                u[c] += iw * r * vel[m][j][c];
            }
        }
        let u2 = u[0].norm_sqr() + u[1].norm_sqr() + u[2].norm_sqr();
        let x = motion(el.flat.centroid);
        let xdot = (0..3).map(|c| x[c] * (iw * u[c]).conj()).sum::<C>().re;
        for (k, fk) in f.iter_mut().enumerate() {
            let nk = el.generalised_normal[k] * a;
            *fk += 0.25 * rho * u2 * nk + 0.5 * rho * xdot * nk;
        }
    }
    // I waterline
    for (&(j, xm, l), &phi) in waterline.iter().zip(waterline_phi) {
        let el = &body.elements[j];
        let n = el.flat.normal;
        let eta = C::new(0.0, -omega / g) * phi;
        let zr = eta - motion(xm)[2];
        let flare = (1.0 - n[2] * n[2]).sqrt().max(0.1);
        let nn = [n[0], n[1], n[2]];
        let rn = cross(xm, nn);
        let gnorm = [nn[0], nn[1], nn[2], rn[0], rn[1], rn[2]];
        for k in 0..6 {
            f[k] -= 0.25 * rho * g * zr.norm_sqr() * gnorm[k] / flare * l;
        }
    }
    // IV rotation × first-order inertia force (−ω² M ξ)
    let mut f1 = [C::new(0.0, 0.0); 6];
    for (i, fi) in f1.iter_mut().enumerate() {
        for (j, r) in rao.iter().enumerate() {
            *fi += -omega * omega * mass_matrix[i][j] * r;
        }
    }
    let rot = |v: [C; 3]| -> [f64; 3] {
        let vc = [v[0].conj(), v[1].conj(), v[2].conj()];
        [
            0.5 * (al[1] * vc[2] - al[2] * vc[1]).re,
            0.5 * (al[2] * vc[0] - al[0] * vc[2]).re,
            0.5 * (al[0] * vc[1] - al[1] * vc[0]).re,
        ]
    };
    let r_f = rot([f1[0], f1[1], f1[2]]);
    let r_m = rot([f1[3], f1[4], f1[5]]);
    for c in 0..3 {
        f[c] += r_f[c];
        f[3 + c] += r_m[c];
    }
    Ok(f)
}

#[cfg(test)]
mod finite_depth_tests {
    use super::*;

    /// The finite-depth far-field constants tend to the deep-water ones as
    /// k₀h → ∞ (relative difference ~ 4k₀h e^{−2k₀h}); in any depth, with
    /// K = k₀ tanh k₀h, κ = 2k₀ cosh² k₀h/(2k₀h + sinh 2k₀h) = 1/(2 I_z), so
    /// c_i = κ I_z = ½ and c_s = κ/(8π) (docs/theory/bem.md §5b).
    #[test]
    fn finite_depth_constants() {
        let kk = 0.7;
        for h in [20.0, 60.0] {
            let k0 = crate::green::finite::k0_rad_m(kk, h);
            let f = FarFieldConstants::finite(k0, kk, h);
            let d = FarFieldConstants::deep(kk);
            let tol = 8.0 * k0 * h * (-2.0 * k0 * h).exp() + 1e-14;
            assert!((f.scattered - d.scattered).abs() <= tol * d.scattered, "h {h}");
            assert!((f.interference - d.interference).abs() <= tol * d.interference, "h {h}");
            assert!((f.k_rad_m - d.k_rad_m).abs() <= tol * kk);
        }
        for (kk, h) in [(0.1, 3.0), (1.0, 0.5), (2.0, 2.0)] {
            let k0 = crate::green::finite::k0_rad_m(kk, h);
            let f = FarFieldConstants::finite(k0, kk, h);
            let kappa = 2.0 * k0 * (k0 * h).cosh().powi(2) / (2.0 * k0 * h + (2.0 * k0 * h).sinh());
            assert!((f.interference - 0.5).abs() < 1e-12, "{}", f.interference);
            assert!((f.scattered - kappa / (8.0 * PI)).abs() < 1e-12 * kappa, "{}", f.scattered);
        }
    }
}
