//! Mean drift force and yaw moment by momentum conservation through a closed
//! control surface around the body at a finite distance (the "control surface"
//! or middle-field idea: Ferreira & Lee 1995, Chen 2007; the far-field formula
//! of [`crate::drift`] is its limit at infinity).
//!
//! The fluid between the body and a vertical circular cylinder S_C (radius R,
//! centred on the z axis, from the free surface down to z = −D) closed by the
//! disk z = −D has no mean momentum change, the body surface carries no flux
//! and the free surface no force, so the mean horizontal force and the mean
//! yaw moment on the body (freely floating or fixed) are
//!
//! ```text
//! F_h = −∫∫_{S_C} ⟨p n_h + ρ V_h V_n⟩ dS − (ρg/4) ∮_{z=0} |ζ̂|² n_h dl,
//! M_z = −ρ ∫∫_{S_C} ⟨(x × V)_z V_n⟩ dS,
//! ```
//!
//! with n out of the control volume, ⟨p⟩ = −(ρ/4)|∇φ̂|² (the mean of −ρφ_t
//! vanishes at a fixed point and −ρgz has no horizontal resultant on S_C),
//! ⟨V_h V_n⟩ = ½ Re(V̂_h V̂_n*), ζ̂ = −(iω/g) φ̂ at z = 0, and the waterline strip
//! ∫₀^ζ ρg(ζ − z) dz = ½ρgζ² of the wetted part of S_C above z = 0. On the
//! cylinder (x × n)_z = 0 and on the disk n_h = 0, so the pressure has no yaw
//! arm (as in the far field). φ is the total first-order potential (incident +
//! diffraction + Σ iωξ_j radiation), evaluated at the surface's quadrature
//! points from the source distribution ([`crate::solver::field_at_points`]).
//! It needs no velocity on the body, so the sharp-edge singularities that slow
//! down the near field do not enter.

use std::f64::consts::PI;

use num_complex::Complex64;

use crate::special::GaussLegendre;

type C = Complex64;

/// A closed control surface: cylinder of radius `radius_m` from z = 0 to
/// z = −`depth_m`, closed by the disk at z = −`depth_m`.
#[derive(Debug, Clone, Copy)]
pub struct ControlSurface {
    pub radius_m: f64,
    pub depth_m: f64,
    /// Points around (uniform in θ, spectral for periodic integrands).
    pub n_theta: usize,
    /// Gauss–Legendre points down the cylinder and across the disk radius.
    pub n_depth: usize,
}

/// A quadrature point of the control surface.
#[derive(Debug, Clone, Copy)]
pub struct SurfacePoint {
    pub x_m: [f64; 3],
    /// Unit normal out of the control volume.
    pub normal: [f64; 3],
    /// Area (or, on the waterline, length) weight.
    pub weight: f64,
}

impl ControlSurface {
    /// Quadrature points: (surface points, waterline points).
    pub fn points(&self) -> (Vec<SurfacePoint>, Vec<SurfacePoint>) {
        let (r, d) = (self.radius_m, self.depth_m);
        let dth = 2.0 * PI / self.n_theta as f64;
        let gl = GaussLegendre::new(self.n_depth);
        let mut surface = Vec::new();
        let mut waterline = Vec::new();
        for i in 0..self.n_theta {
            let (st, ct) = (i as f64 * dth).sin_cos();
            waterline.push(SurfacePoint {
                x_m: [r * ct, r * st, 0.0],
                normal: [ct, st, 0.0],
                weight: r * dth,
            });
            for (u, w) in gl.nodes.iter().zip(&gl.weights) {
                // cylinder, z = −D/2 (1 − u)
                surface.push(SurfacePoint {
                    x_m: [r * ct, r * st, -0.5 * d * (1.0 - u)],
                    normal: [ct, st, 0.0],
                    weight: r * dth * 0.5 * d * w,
                });
                // disk, ρ = R/2 (1 + u)
                let rho = 0.5 * r * (1.0 + u);
                surface.push(SurfacePoint {
                    x_m: [rho * ct, rho * st, -d],
                    normal: [0.0, 0.0, -1.0],
                    weight: rho * dth * 0.5 * r * w,
                });
            }
        }
        (surface, waterline)
    }
}

/// [F_x, F_y, M_z] per unit amplitude² from the total potential and velocity
/// at `surface` points and the total potential at `waterline` points.
pub fn mean_drift(
    surface: &[SurfacePoint],
    fields: &[(C, [C; 3])],
    waterline: &[SurfacePoint],
    waterline_phi: &[C],
    rho: f64,
    g: f64,
    omega: f64,
) -> [f64; 3] {
    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    for (p, (_, v)) in surface.iter().zip(fields) {
        let n = p.normal;
        let vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
        let v2 = v[0].norm_sqr() + v[1].norm_sqr() + v[2].norm_sqr();
        let mean_p = -0.25 * rho * v2;
        let fxx = mean_p * n[0] + 0.5 * rho * (v[0] * vn.conj()).re;
        let fyy = mean_p * n[1] + 0.5 * rho * (v[1] * vn.conj()).re;
        let x = p.x_m;
        let lz = x[0] * v[1] - x[1] * v[0];
        fx -= fxx * p.weight;
        fy -= fyy * p.weight;
        mz -= 0.5 * rho * (lz * vn.conj()).re * p.weight;
    }
    for (p, phi) in waterline.iter().zip(waterline_phi) {
        let zeta = C::new(0.0, -omega / g) * phi;
        let s = 0.25 * rho * g * zeta.norm_sqr() * p.weight;
        fx -= s * p.normal[0];
        fy -= s * p.normal[1];
    }
    [fx, fy, mz]
}
