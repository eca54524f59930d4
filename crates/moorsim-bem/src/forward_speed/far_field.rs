//! Mean wave drift at low forward speed by the momentum flux through a
//! control surface in the frame moving with the body (the far-field check of
//! the near field of [`super::low_speed_drift`]; docs/theory/bem.md §7.4),
//! and B₁ = −∂F̄/∂U from it.
//!
//! Frame moving with the body at +U, total velocity V = −U x̂ + ∇φ (uniform
//! stream, φ̄ = 0 as in [`super::solve`]; the double-body flow below), Bernoulli with the pressure zero
//! on the undisturbed surface far upstream: p = −ρ(φ_t − Uφₓ + ½|∇φ|² + gz)
//! (Wichers 1988 eq. 2.6.2.3, 2.6.2.7 with Φ = −Ux + φ). The fluid between
//! the body and the closed control surface S (the vertical cylinder and disk
//! of [`ControlSurface`]) has a periodic momentum and its free surface is a
//! material surface at p = 0, so the mean force on the body is minus the mean
//! momentum flux out through S, ⟨∫∫(p n + ρV(V·n)) dS⟩ up to the free
//! surface. To second order in the wave amplitude:
//!
//! * the first-order parts have zero mean, the zero-order parts
//!   (ρU²nₓ, −ρgz n) have no horizontal resultant on the fixed S;
//! * below z = 0 the wave part is the zero-speed one,
//!   ρ⟨φ_hφ_n⟩ − (ρ/2)⟨|∇φ|²⟩n_h;
//! * the steady second-order potential φ̄⁽²⁾ enters through p̄ = ρUφ̄⁽²⁾ₓ and
//!   ρV_hV_n: for h = x this is −ρU φ̄⁽²⁾_n, for h = y ρU(φ̄⁽²⁾ₓn_y − φ̄⁽²⁾_y nₓ),
//!   whose integral round the cylinder is that of −(ρU/R)∂φ̄⁽²⁾/∂θ = 0;
//! * the strip 0 < z < ζ above the mean surface (ζ = −(1/g)(φ_t − Uφₓ), the
//!   linear dynamic condition in the moving frame) adds ½ρg⟨ζ²⟩n_h, for
//!   h = x also ρU²nₓζ̄ − ρU⟨ζφ_n⟩ − ρU⟨ζφₓ⟩nₓ, for h = y −ρU⟨ζφ_y⟩nₓ.
//!
//! The U-terms of the x-flux that contain V_n, −ρU φ̄⁽²⁾_n + ρU²nₓζ̄ − ρU⟨ζφ_n⟩,
//! are −U times the mean mass flux out through S (ρ∫V_n dz up to ζ at second
//! order), which is zero: the mean mass in the volume is constant and the body
//! and the free surface carry no flux. What remains is
//!
//! ```text
//! F_h = −∫∫_S ⟨p n_h + ρ φ_h φ_n⟩ dS − (ρg/4)∮|ζ̂|² n_h dl + (ρU/2)∮ nₓ Re(ζ̂ φ̂_h*) dl,
//! ⟨p⟩ = −(ρ/4)|∇φ̂|²,   ζ̂ = −(1/g)(iω_e φ̂ − U φ̂ₓ)   at z = 0,
//! ```
//!
//! the zero-speed control surface of [`crate::control_surface`] at ω_e plus
//! the two forward-speed changes of the waterline strip (the convective part
//! of ζ and the last term, −U times the wave momentum ⟨ζφ_h⟩ carried by the
//! stream through S). For a plane wave this is the momentum flux
//! S_hj n_j − U nₓ M_h of waves on a current (Longuet-Higgins & Stewart: the
//! deep-water radiation stress S = (E/2) k̂k̂ and the wave momentum
//! M = (E/σ)k, σ = ω_e + Uk cos θ the intrinsic frequency), checked in the
//! unit tests. φ is the total first-order potential of the O(τ) solution
//! (incident wave of frequency ω₀, for which ζ̂_I = −(iω₀/g)φ̂_I exactly, plus
//! the disturbance (σ₀ + τσ₁) ∗ G₀ + τ σ₀ ∗ G₁ of the diffraction and the
//! motions at ω_e).
//!
//! About the double-body flow (`BasisFlow::DoubleBody*`) the steady velocity
//! at S is W = U(−x̂ + ∇φ̄), ∇φ̄ = O((a/R)³) (a dipole far from the body),
//! `DoubleBodyFlow::field_at` at the waterline points of S. It enters
//! ζ̂ = −(1/g)(iω_e φ̂ + W·∇φ̂) and the strip's ρ⟨ζ(W_h φ_n + φ_h W_n)⟩, whose
//! ∇φ̄ part adds −(ρU/2)∮Re(ζ̂(φ̄_h φ̂_n + φ̂_h φ̄_n)*) dl to F_h. The V_n-terms of
//! the x-flux are now W_x times the second-order mean mass-flux density, with
//! W_x = −U + Uφ̄ₓ: the −U part is −U times the zero mass flux as before; the
//! Uφ̄ₓ part of the waves, ρUφ̄ₓ⟨ζφ_n⟩, is the first term above; its φ̄⁽²⁾ part
//! (and the pressure −ρ∇φ̄·∇φ̄⁽²⁾U, the flux ρUφ̄⁽²⁾_hφ̄_n) needs the steady
//! second-order potential, not computed: left out, O(U(a/R)³) relative to the
//! φ̄⁽²⁾ terms the mass flux removes (docs/theory/bem.md §7). The surface part
//! below z = 0 is unchanged (the mean of W·∇φ's products is first order in φ).
//!
//! Why a control surface at a finite distance and not the Kochin function at
//! infinity: the O(τ) Green function is not uniform in the distance R — its
//! ring waves have the wave number K_e(1 + 2τ cos θ) expanded to first order,
//! so G₁/G₀ grows like τK_eR — and the far-field limit needs that shift summed
//! first. The momentum identity holds at every R to O(U) (the O(τ) fields
//! satisfy the O(U) free-surface condition exactly, green_o_tau), so the O(U)
//! part of F̄ is independent of the radius (test), and it is the far field's.
//! At U = 0 this is [`crate::analysis::control_surface_drift`] (round-off) and
//! the Kochin far field (quadrature accuracy, tests/control_surface.rs).
//!
//! Not included: the yaw moment (its steady second-order flow terms, ρU y φ̄⁽²⁾_n,
//! do not reduce to the mass flux), finite depth (as the O(τ) solution).

use num_complex::Complex64 as C;

use moorsim_core::{Error, Result};

use super::double_body::DoubleBodyFlow;
use super::low_speed_drift::WaveDriftDamping;
use super::solve::{LowSpeedField, LowSpeedFrequency, basis_flow, solve_low_speed_with_flow};
use crate::analysis::AnalysisSpec;
use crate::body::BemBody;
use crate::control_surface::{ControlSurface, SurfacePoint, mean_drift};
use crate::solver::{field_at_points, incident_deep};

/// The far-field mean drift of one heading at one forward speed, per unit
/// amplitude².
#[derive(Debug, Clone, PartialEq)]
pub struct LowSpeedFarDrift {
    /// Fluid-frame wave frequency ω₀, rad/s.
    pub omega_rad_s: f64,
    /// Encounter frequency ω_e, rad/s.
    pub encounter_omega_rad_s: f64,
    pub speed_m_s: f64,
    pub heading_deg: f64,
    /// Mean force [F_x, F_y] by the momentum flux in the moving frame, N/m²
    /// (body axes moving with the body).
    pub force: [f64; 2],
}

fn check_surface(body: &BemBody, cs: &ControlSurface) -> Result<()> {
    if !(cs.radius_m > 0.0 && cs.depth_m > 0.0 && cs.n_theta >= 8 && cs.n_depth >= 2) {
        return Err(Error::invalid(
            "control surface",
            format!(
                "need a positive radius and depth, n_theta ≥ 8 and n_depth ≥ 2, got R = {} m, D = {} m, {} × {}",
                cs.radius_m, cs.depth_m, cs.n_theta, cs.n_depth
            ),
        ));
    }
    let outside = body.body_indices().any(|j| {
        body.elements[j].flat.vertices[..body.elements[j].flat.n_vertices]
            .iter()
            .any(|v| v[0].hypot(v[1]) >= cs.radius_m || v[2] <= -cs.depth_m)
    });
    if outside {
        return Err(Error::invalid(
            "control surface",
            format!(
                "the cylinder R = {} m, D = {} m does not enclose the body: make it larger than the body",
                cs.radius_m, cs.depth_m
            ),
        ));
    }
    Ok(())
}

/// The mean drift [F_x, F_y] at forward speed `speed_m_s` (U > 0 along +x,
/// may be negative or zero) in waves of fluid-frame frequency `omega_rad_s`
/// towards `heading_deg`, by the momentum flux through the control surface
/// `cs` in the moving frame (module docs). Deep water, source formulation,
/// no lid unless `SolverSettings::low_speed_lid` (a study option, as for
/// [`super::solve_low_speed`]: docs/theory/bem.md §7).
pub fn mean_drift_low_speed_far(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
    cs: &ControlSurface,
) -> Result<LowSpeedFarDrift> {
    check_surface(body, cs)?;
    let settings = &spec.settings;
    let flow = basis_flow(body, settings.low_speed_basis_flow, settings.near_field_ratio)?;
    far_drift_with_flow(
        body,
        spec,
        (omega_rad_s, heading_deg, speed_m_s),
        cs,
        flow.as_ref(),
    )
}

/// [`mean_drift_low_speed_far`] with the basis flow of `body` given
/// ([`super::solve::solve_low_speed_with_flow`]); `wave` is (ω, β in degrees, U).
pub(crate) fn far_drift_with_flow(
    body: &BemBody,
    spec: &AnalysisSpec,
    (omega_rad_s, heading_deg, speed_m_s): (f64, f64, f64),
    cs: &ControlSurface,
    flow: Option<&DoubleBodyFlow>,
) -> Result<LowSpeedFarDrift> {
    let (low, field) = solve_low_speed_with_flow(body, spec, omega_rad_s, heading_deg, speed_m_s, flow)?;
    let w = (omega_rad_s, heading_deg, speed_m_s);
    let force = far_field_of_solution(body, spec, w, (&low, &field), cs, flow, (true, true));
    Ok(LowSpeedFarDrift {
        omega_rad_s,
        encounter_omega_rad_s: low.encounter_omega_rad_s,
        speed_m_s,
        heading_deg,
        force,
    })
}

/// The far-field [F_x, F_y] of one O(τ) solution `(low, field)` at (ω₀ rad/s,
/// heading deg, U m/s); `(sigma1, green)`: τσ₁'s part and the G₁ and sheet
/// part of τφ₁ in the fields at S (both true: the model; studies switch
/// them off).
pub(crate) fn far_field_of_solution(
    body: &BemBody,
    spec: &AnalysisSpec,
    (omega_rad_s, heading_deg, speed_m_s): (f64, f64, f64),
    (low, field): (&LowSpeedFrequency, &LowSpeedField),
    cs: &ControlSurface,
    flow: Option<&DoubleBodyFlow>,
    (sigma1, green): (bool, bool),
) -> [f64; 2] {
    let (g, rho) = (spec.water.g_m_s2, spec.water.rho_kg_m3);
    let we = low.encounter_omega_rad_s;
    let tau = if green { low.tau } else { 0.0 };
    let k = omega_rad_s * omega_rad_s / g;
    let beta = heading_deg.to_radians();
    let (surface, waterline) = cs.points();
    let points: Vec<[f64; 3]> = surface.iter().chain(&waterline).map(|p| p.x_m).collect();
    let sigma = if sigma1 { &field.sigma } else { &field.sigma0 };
    let f0 = field_at_points(body, field.fs, &field.settings, &points, sigma);
    let f1 = field.g1_part_at(body, &points, tau);
    let xi = low.rao;
    // the total disturbance of a per-problem quantity: diffraction + Σ iω_e ξ_j radiation
    let dist =
        |v: &dyn Fn(usize) -> C| -> C { v(6) + (0..6).map(|j| C::new(0.0, we) * xi[j] * v(j)).sum::<C>() };
    let total: Vec<(C, [C; 3])> = points
        .iter()
        .enumerate()
        .map(|(q, &x)| {
            let (phi_i, v_i) = incident_deep(omega_rad_s, k, g, beta, x);
            (
                phi_i + dist(&|p| f0[p][q].0 + f1[p][q].0 * tau),
                std::array::from_fn(|c| v_i[c] + dist(&|p| f0[p][q].1[c] + f1[p][q].1[c] * tau)),
            )
        })
        .collect();
    let (on_surface, on_waterline) = total.split_at(surface.len());
    // ∇φ̄ per unit speed at the waterline of S (the double-body flow only)
    let steady: Option<Vec<[f64; 3]>> = flow.map(|fl| {
        waterline
            .iter()
            .map(|p| fl.field_at(body, p.x_m, spec.settings.near_field_ratio).0)
            .collect()
    });
    momentum_flux(
        &surface,
        on_surface,
        &waterline,
        on_waterline,
        steady.as_deref(),
        [rho, g, we, speed_m_s],
    )
}

/// [F_x, F_y] of the module docs from the total potential and velocity at the
/// `surface` and `waterline` points; `water` = [ρ, g, ω_e, U]. `steady`: the
/// double-body disturbance ∇φ̄ per unit speed at the waterline points (None
/// for the uniform stream), which enters ζ̂ through W·∇φ and the strip's flux
/// through the steady velocity's ∇φ̄ part (module docs).
pub(crate) fn momentum_flux(
    surface: &[SurfacePoint],
    fields: &[(C, [C; 3])],
    waterline: &[SurfacePoint],
    waterline_fields: &[(C, [C; 3])],
    steady: Option<&[[f64; 3]]>,
    water: [f64; 4],
) -> [f64; 2] {
    let [rho, g, we, u] = water;
    // the surface part is the zero-speed one (no waterline points passed)
    let s = mean_drift(surface, fields, &[], &[], rho, g, we);
    let mut f = [s[0], s[1]];
    for (q, (p, (phi, v))) in waterline.iter().zip(waterline_fields).enumerate() {
        let zeta = C::new(0.0, we) * phi - v[0] * u;
        let grad = steady.map(|s| s[q]);
        let zeta = match grad {
            None => -zeta / g,
            Some(d) => -(zeta + (0..3).map(|c| v[c] * d[c]).sum::<C>() * u) / g,
        };
        let strip = 0.25 * rho * g * zeta.norm_sqr() * p.weight;
        for (h, fh) in f.iter_mut().enumerate() {
            *fh += -strip * p.normal[h] + 0.5 * rho * u * p.normal[0] * (zeta * v[h].conj()).re * p.weight;
        }
        if let Some(d) = grad {
            // −ρU⟨ζ(φ̄_h φ_n + φ_h φ̄_n)⟩ of the strip, n the horizontal normal of S
            let vn: C = (0..2).map(|c| v[c] * p.normal[c]).sum();
            let dn: f64 = (0..2).map(|c| d[c] * p.normal[c]).sum();
            for (h, fh) in f.iter_mut().enumerate() {
                *fh -= 0.5 * rho * u * (zeta * (vn * d[h] + v[h] * dn).conj()).re * p.weight;
            }
        }
    }
    f
}

/// B₁ = −(F̄(+U) − F̄(−U))/(2U) of one heading and fluid-frame frequency from
/// the far field [`mean_drift_low_speed_far`] (components 0 and 1; the
/// others NaN), `speed_m_s` > 0 the step, as [`super::wave_drift_damping`].
///
/// The step must keep τK_eR ≪ 1 at the control surface (τ = Uω_e/g, R its
/// radius): the O(τ) potentials there are an expansion in τK_eR, and this B₁
/// falls as ≈ c(τK_eR)² — take τK_eR ≲ 0.02 (on the Wigley hull ±0.1 m/s at
/// τK_eR = 0.07 put it 10 % below the near field, ±0.0125 m/s within 1 %;
/// docs/theory/bem.md §7). The near field's B₁ barely depends on the step.
pub fn wave_drift_damping_far(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
    cs: &ControlSurface,
) -> Result<WaveDriftDamping> {
    if !(speed_m_s > 0.0 && speed_m_s.is_finite()) {
        return Err(Error::invalid(
            "speed_m_s",
            format!("the speed step of the wave drift damping must be > 0, got {speed_m_s}"),
        ));
    }
    check_surface(body, cs)?;
    let settings = &spec.settings;
    let flow = basis_flow(body, settings.low_speed_basis_flow, settings.near_field_ratio)?;
    let at = |u: f64| -> Result<([f64; 6], f64)> {
        let d = far_drift_with_flow(body, spec, (omega_rad_s, heading_deg, u), cs, flow.as_ref())?;
        let f = d.force;
        Ok((
            [f[0], f[1], f64::NAN, f64::NAN, f64::NAN, f64::NAN],
            d.encounter_omega_rad_s,
        ))
    };
    let ((plus, we_plus), (minus, we_minus)) = (at(speed_m_s)?, at(-speed_m_s)?);
    Ok(WaveDriftDamping {
        omega_rad_s,
        heading_deg,
        speed_m_s,
        encounter_omega_rad_s: [we_minus, we_plus],
        drift_minus: minus,
        drift_plus: plus,
        b1: std::array::from_fn(|c| -(plus[c] - minus[c]) / (2.0 * speed_m_s)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A plane wave of elevation amplitude a and wave vector k(cos θ, sin θ) on
    /// the stream −U x̂ (body frame, frequency ω_e): the flux through a unit
    /// length of a vertical wall (normal n) must be that of waves on a current,
    /// S_hj n_j − U nₓ M_h with S = (E/2)k̂k̂ (deep water), M = (E/σ)k,
    /// E = ρga²/2, σ = ω_e + Uk cos θ = √(gk) (Longuet-Higgins & Stewart 1961;
    /// e.g. Mei, Stiassnie & Yue §11). Depth integral by Gauss–Legendre on
    /// [−40/k, 0] (e^{−80} neglected), so agreement to 1e-9.
    #[test]
    fn a_plane_wave_carries_the_momentum_flux_of_waves_on_a_current() {
        let (rho, g, a) = (1025.0, 9.81, 1.0);
        for &(k, theta, u, n_angle) in &[
            (0.5_f64, 0.3_f64, 0.4_f64, 0.0_f64),
            (1.2, 2.5, -0.3, 1.1),
            (0.8, -1.0, 0.6, 2.0),
        ] {
            let sigma = (g * k).sqrt();
            let we = sigma - u * k * f64::cos(theta);
            let (st, ct) = f64::sin_cos(theta);
            let (sn, cn) = f64::sin_cos(n_angle);
            // φ = (ig/σ) a e^{kz} e^{−ik(x cos θ + y sin θ)}: ζ = −(1/g)(iω_e − U∂ₓ)φ = a
            let field = |z: f64| {
                let phi = C::new(0.0, g / sigma * a) * (k * z).exp();
                (
                    phi,
                    [phi * C::new(0.0, -k * ct), phi * C::new(0.0, -k * st), phi * k],
                )
            };
            let gl = crate::special::GaussLegendre::new(64);
            let depth = 40.0 / k;
            let mut surface = Vec::new();
            let mut fields = Vec::new();
            for (x, w) in gl.nodes.iter().zip(&gl.weights) {
                let z = -0.5 * depth * (1.0 - x);
                surface.push(SurfacePoint {
                    x_m: [0.0, 0.0, z],
                    normal: [cn, sn, 0.0],
                    weight: 0.5 * depth * w,
                });
                fields.push(field(z));
            }
            let wl = [SurfacePoint {
                x_m: [0.0; 3],
                normal: [cn, sn, 0.0],
                weight: 1.0,
            }];
            let f = momentum_flux(&surface, &fields, &wl, &[field(0.0)], None, [rho, g, we, u]);
            let e = 0.5 * rho * g * a * a;
            let kn = ct * cn + st * sn;
            let expect = [
                -(0.5 * e * ct * kn - u * cn * e / sigma * k * ct),
                -(0.5 * e * st * kn - u * cn * e / sigma * k * st),
            ];
            for h in 0..2 {
                assert!(
                    (f[h] - expect[h]).abs() < 1e-9 * e,
                    "{h}: {} vs {}",
                    f[h],
                    expect[h]
                );
            }
            // the wave-on-current flux is k × the action flux through the wall
            let action = e / sigma * (sigma / (2.0 * k) * kn - u * cn);
            assert!((expect[0] + k * ct * action).abs() < 1e-9 * e);
        }
    }
}
