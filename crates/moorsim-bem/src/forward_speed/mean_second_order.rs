//! The steady (time-mean) second-order potential's hull pressure at low
//! forward speed: the O(U) mean force −∫∫p̄⁽²⁾n dS with p̄⁽²⁾ = −ρW·∇φ̄⁽²⁾ that
//! the near field of [`super::low_speed_drift`] leaves out (as the thesis,
//! Wichers 1988 2.6.2.9), docs/theory/bem.md §7 (our derivation).
//!
//! φ̄⁽²⁾ is the time mean of the second-order potential; at zero speed it has
//! no pressure (−ρ∂_tφ̄⁽²⁾ = 0), about the double-body flow
//! W = U(−x̂ + ∇φ̄) it has −ρW·∇φ̄⁽²⁾, O(U), so φ̄⁽²⁾ is needed at U = 0 only:
//! harmonic in z < 0 outside the hull, with the Neumann data
//!
//! ```text
//! ∂φ̄⁽²⁾/∂z = ∇_h·M,  M = ⟨ζ∇_hφ⟩   on z = 0 (the mean kinematic condition),
//! ∂φ̄⁽²⁾/∂n = B̄ = ⟨−(X·∇)∇φ·n + (Ẋ − ∇φ)·(α × n)⟩   on the mean hull,
//! ```
//!
//! M the waves' Stokes transport (∇_h·M = ⟨ζ∇_h²φ⟩ at U = 0, the same as
//! ⟨φ_t∂_z(φ_tt + gφ_z)⟩/g², zero for a deep-water plane wave), B̄ the mean of
//! the second-order body condition (Ogilvie 1983; zero on a fixed body), X =
//! ξ + α × x the first-order displacement. φ̄⁽²⁾ itself is not needed: the
//! tensor T = ρ(Wv + vW) − ρ(W·v)I, v = ∇φ̄⁽²⁾, is divergence free (both
//! fields irrotational and solenoidal), W·n = 0 on the hull and on z = 0,
//! W → −Ux̂ far away, so Gauss over the fluid gives the hull force
//!
//! ```text
//! F_h = −ρ∫∫_H W_h v_N dS − ρ∫∫_{z=0} W_h v_z dA + ρU δ_hx Q∞
//!     = −ρU [∫∫_{z=0} φ̄_h ∇_h·M dA − ∫∫_H φ̄_h B̄ dS]   (h = x, y),
//! ```
//!
//! v_N the flux into the body (−B̄ with n out of the body), Q∞ the flux out
//! at infinity, which cancels with the −U part of W_h by the mass balance
//! ∫_H v_N + ∫_{z=0} v_z + Q∞ = 0 (the far field's mass-flux argument,
//! [`super::far_field`]). So the term is a Lagally force: the mean sources
//! of φ̄⁽²⁾ (on the free surface and the hull) times the double body's
//! disturbance velocity there, and for the uniform stream (φ̄ = 0) it would
//! vanish (with W·n = −Unₓ ≠ 0 on the hull that model has the hull-flux
//! defect instead, docs/theory/bem.md §7). B₁'s part is −F_x/U.
//!
//! Discretisation: the free-surface integral by parts,
//! ∫∫φ̄_h∇_h·M dA = −∮_WL φ̄_h M·n̂ dl − ∫∫∇_hφ̄_h·M dA (n̂ the waterline's
//! horizontal normal out of the body; the circle R_F's term, φ̄_h ~ r⁻³,
//! left out), so that only first derivatives of φ enter: M at the centroids
//! of the free-surface mesh of [`super::free_surface_forcing`] (waterline to
//! R_F) with ∇_hφ̄_h from `DoubleBodyFlow::field_at`; on the waterline ζ̂ at
//! the 2-point Gauss points, ∇φ·n̂ from the panel's stored centroid velocity
//! (which meets the body condition: M·n̂ = 0 on a fixed wall-sided body) and
//! φ̄_h there (fluid side). (A first version took ∇_h·M = ½Re(ζ̂(∇_h²φ̂)*)
//! at the centroids by differences of the field velocity: on the fixed
//! cylinder it moved by 30 % from the 32 × (4 + 8) to the 48 × (6 + 12) hull
//! mesh and was 5–20× the form by parts, the second derivatives of the panel
//! field next to the hull being poor; on the hemisphere the two forms agree
//! within 10 %.) B̄ at the hull centroids, ∂_n∇φ (= Hn, H the Hessian) by
//! differences of the field velocity at 0.5ε, 1.5ε, 2.5ε off the centroid
//! along n (ε half the panel radius) extrapolated to the surface, as the
//! near field's convective term. The zero-order fields are those at the
//! encounter frequency of the solve (an O(U) change of an O(U) term).
//!
//! Status (dd19m, docs/validation/bem.md): the term is ≤ 1 % of B₁ on the
//! floating hemisphere, the fixed cylinder and the Wigley hull, far below
//! their near − far gaps (4–6 %, 1–2 %, 10 %), so it is not what separates
//! the near field from the far field; it is not added to the near field
//! (a study function, [`steady_second_order_b1`]).

use num_complex::Complex64 as C;

use moorsim_core::{Error, Result};

use super::double_body::{BasisFlow, DoubleBodyFlow};
use super::free_surface_forcing::sheet_panels;
use super::solve::{LowSpeedField, basis_flow, solve_low_speed_with_flow};
use crate::analysis::AnalysisSpec;
use crate::body::BemBody;
use crate::drift::waterline_gauss_points;
use crate::solver::{field_at_points, field_at_points_compressed, incident_deep};

/// The steady second-order potential's part of B₁ (−F_h/U, h = x, y) per
/// unit amplitude², N·s/m³, and its two sources.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadySecondOrderB1 {
    /// ρ∫∫_{z=0} φ̄_h ∇_h·M dA (the free surface's mean flux).
    pub free_surface: [f64; 2],
    /// −ρ∫∫_H φ̄_h B̄ dS (the hull's mean second-order condition).
    pub hull: [f64; 2],
    /// The sum: add it to the near field's B₁.
    pub total: [f64; 2],
    /// The mean volume fluxes per unit amplitude², m³/s per m²:
    /// [∫∫_H B̄ dS, φ̄⁽²⁾'s flux out of the hull; −∮_WL M·n̂ dl, the waves'
    /// Stokes transport at the waterline out into the fluid]. Mass
    /// conservation makes them equal at zero speed for a body that absorbs
    /// no energy (the waves' mean mass flux far away is then zero), a check
    /// of the hull's B̄ against first-order values only (module docs).
    pub flux: [f64; 2],
}

/// The wave and the zero-order solution the term is built from.
pub(crate) struct ZeroOrder<'a> {
    pub field: &'a LowSpeedField,
    /// ω₀, k, g, β (rad) of the incident wave.
    pub wave: (f64, f64, f64, f64),
    /// ω_e of the solve.
    pub encounter_omega_rad_s: f64,
    pub rao: [C; 6],
}

impl ZeroOrder<'_> {
    /// The weight of problem `p` in the total disturbance: 1 for the
    /// diffraction (p = 6), iω_e ξ_p for the radiation.
    fn problem_weight(&self, p: usize) -> C {
        if p == 6 {
            C::new(1.0, 0.0)
        } else {
            C::new(0.0, self.encounter_omega_rad_s) * self.rao[p]
        }
    }

    /// The total zero-order velocity at full element `j`'s centroid (the
    /// stored fluid-side disturbance value plus the incident wave).
    fn velocity_at_centroid(&self, body: &BemBody, j: usize) -> [C; 3] {
        let (omega, k, g, beta) = self.wave;
        let mut v = incident_deep(omega, k, g, beta, body.elements[j].flat.centroid).1;
        for (p, per_problem) in self.field.velocity0.iter().enumerate() {
            let w = self.problem_weight(p);
            for c in 0..3 {
                v[c] += w * per_problem[j][c];
            }
        }
        v
    }

    /// The total (incident + diffraction + Σ iω_e ξ_j radiation) zero-order
    /// potential and velocity at `points`.
    fn total_at(&self, body: &BemBody, points: &[[f64; 3]]) -> Vec<(C, [C; 3])> {
        let f = &self.field;
        let per_problem = match &f.settings.compression {
            Some(c) => field_at_points_compressed(body, f.fs, &f.settings, points, &f.sigma0, c),
            None => field_at_points(body, f.fs, &f.settings, points, &f.sigma0),
        };
        let (omega, k, g, beta) = self.wave;
        let weight: Vec<C> = (0..per_problem.len()).map(|p| self.problem_weight(p)).collect();
        points
            .iter()
            .enumerate()
            .map(|(q, &x)| {
                let (mut phi, mut v) = incident_deep(omega, k, g, beta, x);
                for (p, w) in weight.iter().enumerate() {
                    phi += w * per_problem[p][q].0;
                    for c in 0..3 {
                        v[c] += w * per_problem[p][q].1[c];
                    }
                }
                (phi, v)
            })
            .collect()
    }
}

/// The part of B₁ of the steady second-order potential at `omega_rad_s` and
/// `heading_deg` (module docs), from the zero-speed solution; needs the
/// double-body basis flow with its free-surface mesh
/// (`SolverSettings::low_speed_basis_flow = BasisFlow::DoubleBody(..)`).
pub fn steady_second_order_b1(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
) -> Result<SteadySecondOrderB1> {
    let settings = &spec.settings;
    let BasisFlow::DoubleBody(_) = settings.low_speed_basis_flow else {
        return Err(Error::invalid(
            "low_speed_basis_flow",
            "the steady second-order potential's pressure needs the double-body flow with its free-surface mesh (BasisFlow::DoubleBody)",
        ));
    };
    let flow = basis_flow(body, settings.low_speed_basis_flow, settings.near_field_ratio)?
        .ok_or_else(|| Error::invalid("low_speed_basis_flow", "no double-body flow was computed"))?;
    let (low, field) = solve_low_speed_with_flow(body, spec, omega_rad_s, heading_deg, 0.0, Some(&flow))?;
    let g = spec.water.g_m_s2;
    let zero = ZeroOrder {
        field: &field,
        wave: (
            omega_rad_s,
            omega_rad_s * omega_rad_s / g,
            g,
            heading_deg.to_radians(),
        ),
        encounter_omega_rad_s: low.encounter_omega_rad_s,
        rao: low.rao,
    };
    b1_parts(body, &zero, &flow, spec.water.rho_kg_m3)
}

/// [`SteadySecondOrderB1`] of the zero-order solution `zero` about `flow`.
pub(crate) fn b1_parts(
    body: &BemBody,
    zero: &ZeroOrder,
    flow: &DoubleBodyFlow,
    rho: f64,
) -> Result<SteadySecondOrderB1> {
    let BasisFlow::DoubleBody(mesh) = zero.field.settings.low_speed_basis_flow else {
        return Err(Error::invalid(
            "low_speed_basis_flow",
            "the steady second-order potential's pressure needs BasisFlow::DoubleBody",
        ));
    };
    let (fs, fs_flux) = free_surface_integral(body, zero, flow, &mesh)?;
    let (hull, hull_flux) = hull_integral(body, zero, flow);
    let free_surface = [rho * fs[0], rho * fs[1]];
    let hull = [-rho * hull[0], -rho * hull[1]];
    Ok(SteadySecondOrderB1 {
        free_surface,
        hull,
        total: [free_surface[0] + hull[0], free_surface[1] + hull[1]],
        flux: [hull_flux, fs_flux],
    })
}

/// ∫∫_{z=0} φ̄_h ∇_h·M dA over the free-surface mesh, h = x, y, by parts (module docs):
/// −∮_WL φ̄_h M·n̂ dl − ∫∫ ∇_hφ̄_h·M dA, n̂ the waterline's horizontal normal
/// out of the body, M = ½Re(ζ̂ ∇_hφ̂*), ζ̂ = −(iω/g)φ̂; and the Stokes
/// transport into the fluid at the waterline, −∮_WL M·n̂ dl.
fn free_surface_integral(
    body: &BemBody,
    zero: &ZeroOrder,
    flow: &DoubleBodyFlow,
    mesh: &super::free_surface_forcing::FreeSurfaceMesh,
) -> Result<([f64; 2], f64)> {
    let field = zero.field;
    let sheet = sheet_panels(body, mesh, field.k_e, &[[1.0, 1.0]])?;
    let (omega, _, g, _) = zero.wave;
    let transport = |(phi, v): (C, [C; 3])| -> [f64; 2] {
        let zeta = -C::new(0.0, omega) * phi / g;
        let m = |c: usize| 0.5 * (zeta * v[c].conj()).re;
        [m(0), m(1)]
    };
    let points: Vec<[f64; 3]> = sheet.elements.iter().map(|e| e.flat.centroid).collect();
    let total = zero.total_at(body, &points);
    let near = field.settings.near_field_ratio;
    let mut out = [0.0; 2];
    for (e, &t) in sheet.elements.iter().zip(&total) {
        let m = transport(t);
        let hessian = flow.field_at(body, e.flat.centroid, near).1;
        for (h, o) in out.iter_mut().enumerate() {
            *o -= (hessian[h][0] * m[0] + hessian[h][1] * m[1]) * e.flat.area;
        }
    }
    // the waterline: ζ̂ at the point, ∇φ̂·n̂ from the panel's centroid (its body condition)
    let segments = waterline_gauss_points(body);
    let points: Vec<[f64; 3]> = segments.iter().map(|s| s.1).collect();
    let at_waterline = zero.total_at(body, &points);
    let mut into_fluid = 0.0;
    for (&(j, _, dl), &(phi, _)) in segments.iter().zip(&at_waterline) {
        let n = body.elements[j].flat.normal;
        let nh = n[0].hypot(n[1]);
        if nh == 0.0 {
            continue;
        }
        let n = [n[0] / nh, n[1] / nh];
        let m = transport((phi, zero.velocity_at_centroid(body, j)));
        let m_n = m[0] * n[0] + m[1] * n[1];
        let steady = flow.disturbance_velocity[j];
        for (h, o) in out.iter_mut().enumerate() {
            *o -= steady[h] * m_n * dl;
        }
        into_fluid -= m_n * dl;
    }
    if out.iter().any(|v| !v.is_finite()) {
        return Err(Error::invalid(
            "free-surface mesh",
            "the steady second-order potential's free-surface flux is not finite: check the mesh and the body",
        ));
    }
    Ok((out, into_fluid))
}

/// ∫∫_H φ̄_h B̄ dS over the hull panels (n out of the body), h = x, y, and
/// ∫∫_H B̄ dS.
fn hull_integral(body: &BemBody, zero: &ZeroOrder, flow: &DoubleBodyFlow) -> ([f64; 2], f64) {
    let (mut out, mut flux) = ([0.0; 2], 0.0);
    for (j, b) in hull_condition(body, zero) {
        let area = body.elements[j].flat.area;
        for (o, s) in out.iter_mut().zip(flow.disturbance_velocity[j]) {
            *o += s * b * area;
        }
        flux += b * area;
    }
    (out, flux)
}

/// B̄ (n out of the body) at the centroid of every full body element, as
/// (element, B̄); empty for a body at rest.
fn hull_condition(body: &BemBody, zero: &ZeroOrder) -> Vec<(usize, f64)> {
    let xi = zero.rao;
    if xi.iter().all(|x| x.norm() == 0.0) {
        return Vec::new();
    }
    let elements: Vec<usize> = body.body_indices().collect();
    let distances = [0.5, 1.5, 2.5];
    let points: Vec<[f64; 3]> = elements
        .iter()
        .flat_map(|&j| {
            let p = &body.elements[j].flat;
            let eps = 0.5 * p.radius;
            distances.map(|d| std::array::from_fn(|c| p.centroid[c] + d * eps * p.normal[c]))
        })
        .collect();
    let total = zero.total_at(body, &points);
    let we = zero.encounter_omega_rad_s;
    let alpha = [xi[3], xi[4], xi[5]];
    elements
        .iter()
        .enumerate()
        .map(|(q, &j)| {
            let p = &body.elements[j].flat;
            let eps = 0.5 * p.radius;
            let v = |d: usize| total[3 * q + d].1;
            // ∂_n∇φ at ε and 2ε (central), extrapolated linearly to the surface
            let dn: [C; 3] = std::array::from_fn(|c| {
                let (d1, d2) = ((v(1)[c] - v(0)[c]) / eps, (v(2)[c] - v(1)[c]) / eps);
                2.0 * d1 - d2
            });
            let rot = cross_c(alpha, p.centroid);
            let disp: [C; 3] = std::array::from_fn(|c| xi[c] + rot[c]);
            let alpha_n = cross_c(alpha, p.normal);
            let grad = zero.velocity_at_centroid(body, j);
            let b: f64 = (0..3)
                .map(|c| {
                    let hessian = -0.5 * (disp[c] * dn[c].conj()).re;
                    let turn = 0.5 * ((C::new(0.0, we) * disp[c] - grad[c]) * alpha_n[c].conj()).re;
                    hessian + turn
                })
                .sum();
            (j, b)
        })
        .collect()
}

/// a × x for a complex a and a real x.
fn cross_c(a: [C; 3], x: [f64; 3]) -> [C; 3] {
    [
        a[1] * x[2] - a[2] * x[1],
        a[2] * x[0] - a[0] * x[2],
        a[0] * x[1] - a[1] * x[0],
    ]
}

#[cfg(test)]
mod tests {
    use super::super::far_field::far_drift_with_flow;
    use super::super::free_surface_forcing::FreeSurfaceMesh;
    use super::super::low_speed_drift::wave_drift_damping_with_flow;
    use super::*;
    use crate::SolverSettings;
    use crate::control_surface::ControlSurface;

    /// The floating hemisphere R = 1 m of tests/forward_speed.rs (soft
    /// horizontal springs), 32 × 10 per half, with the double-body flow.
    fn hemisphere() -> (BemBody, AnalysisSpec) {
        let settings = SolverSettings {
            low_speed_basis_flow: BasisFlow::DoubleBody(FreeSurfaceMesh::default()),
            ..SolverSettings::default()
        };
        let spec = super::super::test_bodies::floating_hemisphere_spec(settings, true, true);
        (hemisphere_body(32, 10), spec)
    }

    /// The hemisphere R = 1 m, `n_theta` × `n_phi` per half, as a quarter.
    fn hemisphere_body(n_theta: usize, n_phi: usize) -> BemBody {
        super::super::test_bodies::quarter_hemisphere(n_theta, n_phi, false)
    }

    /// The sphere's double-body flow at the panels: ∇φ̄ and the Hessian of
    /// φ̄ = −x/(2r³) (unit radius and speed) at the centroid's direction n̂,
    /// H_ij = 1.5(δ_jx n_i + δ_ix n_j + n_x δ_ij) − 7.5 n_x n_i n_j.
    fn exact_sphere_flow(body: &BemBody, discrete: &DoubleBodyFlow) -> DoubleBodyFlow {
        let mut flow = discrete.clone();
        for (i, el) in body.elements.iter().enumerate() {
            let c = el.flat.centroid;
            let r = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            let n = c.map(|v| v / r);
            let d = |a: usize, b: usize| if a == b { 1.0 } else { 0.0 };
            flow.disturbance_velocity[i] = std::array::from_fn(|a| d(a, 0) - 1.5 * (d(a, 0) - n[0] * n[a]));
            flow.hessian[i] = std::array::from_fn(|a| {
                std::array::from_fn(|b| {
                    1.5 * (d(b, 0) * n[a] + d(a, 0) * n[b] + n[0] * d(a, b)) - 7.5 * n[0] * n[a] * n[b]
                })
            });
        }
        flow
    }

    /// Study (dd19m): is the hemisphere's near/far 1.040 at KR = 1 the
    /// discrete double-body flow at the panels (∇φ̄ and H̄, 5–7 % off the
    /// sphere's)? Near and far B₁ with the discrete flow and with the exact
    /// sphere's values at the centroids (m-terms, ζ_r's ∇φ̄, III's W·∇∇φ and
    /// (∇W)∇φ; the sheet's forcing and the field at S keep the discrete σ̄),
    /// U = ±0.05 and ±0.025 m/s, S at R = 2.5 m (D = 3 m) and 4 m (D = 4.5 m).
    /// Run with `--ignored --nocapture`.
    #[test]
    #[ignore = "study: the hemisphere with the exact sphere flow, a minute"]
    fn hemisphere_b1_with_the_exact_sphere_flow_study() {
        let (body, spec) = hemisphere();
        let omega = 9.81_f64.sqrt();
        let discrete =
            crate::forward_speed::double_body_flow(&body, spec.settings.near_field_ratio).expect("flow");
        let exact = exact_sphere_flow(&body, &discrete);
        let cs = |radius_m: f64| ControlSurface {
            radius_m,
            depth_m: radius_m + 0.5,
            n_theta: 64,
            n_depth: 16,
        };
        for (name, flow) in [("discrete", &discrete), ("exact sphere", &exact)] {
            for step in [0.05, 0.025] {
                let near =
                    wave_drift_damping_with_flow(&body, &spec, omega, 180.0, step, Some(flow)).expect("near");
                for radius in [2.5, 4.0] {
                    let far = |u: f64| {
                        far_drift_with_flow(&body, &spec, (omega, 180.0, u), &cs(radius), Some(flow))
                            .expect("far")
                            .force[0]
                    };
                    let far_b1 = -(far(step) - far(-step)) / (2.0 * step);
                    println!(
                        "hemisphere KR = 1, {name} flow at the panels, U = ±{step}, S at R = {radius}: B1 near {:.5e} far {far_b1:.5e} near/far {:.4}",
                        near.b1[0],
                        near.b1[0] / far_b1
                    );
                }
            }
        }
    }

    /// The free Wigley hull L = 10 m, B = 1 m, T = 0.625 m of
    /// tests/forward_speed.rs (`wigley_case`, 32 × 8 per half) with the
    /// settings of `spec`.
    fn wigley(spec: AnalysisSpec) -> (BemBody, AnalysisSpec) {
        wigley_on_mesh(spec, 32, 8)
    }

    /// [`wigley`] on `along` × `girth` panels per half.
    fn wigley_on_mesh(mut spec: AnalysisSpec, along: usize, girth: usize) -> (BemBody, AnalysisSpec) {
        let (rho, g) = (spec.water.rho_kg_m3, spec.water.g_m_s2);
        let (l, bm, t) = (10.0, 1.0, 0.625);
        let half = moorsim_mesh::generators::wigley(l, bm, t, along, girth, true).expect("mesh");
        let quarter = half
            .symmetric_part(moorsim_mesh::Symmetry {
                yz_plane: true,
                ..half.symmetry
            })
            .expect("quarter");
        let mass = rho * 4.0 / 9.0 * l * bm * t;
        let (mut m, mut c, mut k) = ([[0.0; 6]; 6], [[0.0; 6]; 6], [[0.0; 6]; 6]);
        for i in 0..3 {
            m[i][i] = mass;
        }
        m[3][3] = mass * (0.35 * bm) * (0.35 * bm);
        m[4][4] = mass * (0.25 * l) * (0.25 * l);
        m[5][5] = m[4][4];
        c[2][2] = rho * g * 2.0 / 3.0 * bm * l;
        c[3][3] = rho * g * 4.0 / 105.0 * bm.powi(3) * l;
        c[4][4] = rho * g * bm * l.powi(3) / 30.0;
        k[0][0] = 0.05 * mass;
        k[1][1] = 0.05 * mass;
        k[5][5] = 0.05 * m[5][5];
        (
            spec.mass_matrix,
            spec.hydrostatic_stiffness,
            spec.external_stiffness,
        ) = (m, c, k);
        spec.cog_m = [0.0, 0.0, -3.0 * t / 8.0];
        (BemBody::new(&quarter, None).expect("body"), spec)
    }

    /// Study (dd19n): which of the near field's O(U) pieces carries the
    /// floating hemisphere's near − far gap at KR = 1 (near/far 1.040), and
    /// does it fall with III's difference stencil or the mesh? Near B₁ with
    /// each piece off in turn (ζ_r's U∇φ̄·∇φ; III's incident, disturbance
    /// and (∇W)∇φ parts; −U∂ₓ∇φ in place of W·∇∇φ), and with the stencil
    /// varied (ε/r 0.25 … 1, d/r 0.125 … 0.5, 1 to 3 distances), against the
    /// far field (S at R = 2.5 m), U = ±0.05 m/s, 32 × 10 per half
    /// (`DD19N_FINE=1`: 48 × 15; `DD19N_KR=1.5`: another KR;
    /// `DD19N_BODY=wigley`: the free Wigley hull, `DD19N_KR` its kL, U = ±0.1
    /// m/s, S at R = 6.5 m; `DD19N_R=8`: S at that radius, the default
    /// pieces only). Run with `--ignored --nocapture`.
    #[test]
    #[ignore = "study: the near field's O(U) pieces on the hemisphere, a minute"]
    fn hemisphere_near_field_pieces_study() {
        use super::super::low_speed_drift::{ConvectiveKnobs, wave_drift_damping_with_knobs};
        let (mut body, mut spec) = hemisphere();
        if std::env::var("DD19N_FINE").is_ok_and(|v| v == "1") {
            body = hemisphere_body(48, 15);
        }
        let kr: f64 = std::env::var("DD19N_KR")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(1.0);
        let (mut omega, mut step, mut cs) = (
            (kr * 9.81_f64).sqrt(),
            0.05,
            ControlSurface {
                radius_m: 2.5,
                depth_m: 3.0,
                n_theta: 64,
                n_depth: 16,
            },
        );
        if std::env::var("DD19N_BODY").is_ok_and(|v| v == "wigley") {
            // the free Wigley hull of tests/forward_speed.rs, `DD19N_KR` read as kL
            (body, spec) = wigley(spec);
            (omega, step) = ((kr / 10.0 * 9.81_f64).sqrt(), 0.1);
            (cs.radius_m, cs.depth_m) = (6.5, 4.0);
        }
        if let Some(r) = std::env::var("DD19N_R").ok().and_then(|v| v.parse::<f64>().ok()) {
            // another control cylinder: R, D = R − 2.5 m (Wigley), R + 0.5 m (hemisphere)
            cs.depth_m = if cs.radius_m > 5.0 { r - 2.5 } else { r + 0.5 };
            cs.radius_m = r;
        }
        let flow =
            crate::forward_speed::double_body_flow(&body, spec.settings.near_field_ratio).expect("flow");
        let far = |u: f64| {
            far_drift_with_flow(&body, &spec, (omega, 180.0, u), &cs, Some(&flow))
                .expect("far")
                .force[0]
        };
        let far_b1 = -(far(step) - far(-step)) / (2.0 * step);
        let d = ConvectiveKnobs::default();
        let cases = [
            ("default", d),
            (
                "zeta_r velocity 0.02 r off the hull",
                ConvectiveKnobs {
                    waterline_velocity_off_hull: Some(0.02),
                    ..d
                },
            ),
            (
                "zeta_r velocity 0.1 r off the hull",
                ConvectiveKnobs {
                    waterline_velocity_off_hull: Some(0.1),
                    ..d
                },
            ),
            (
                "III -U d_x grad phi",
                ConvectiveKnobs {
                    uniform_direction: true,
                    ..d
                },
            ),
            ("1 level", ConvectiveKnobs { levels: 1, ..d }),
            ("3 levels", ConvectiveKnobs { levels: 3, ..d }),
            (
                "3 levels eps 0.25",
                ConvectiveKnobs {
                    levels: 3,
                    eps_over_radius: 0.25,
                    ..d
                },
            ),
        ];
        let cases: Vec<_> = cases
            .into_iter()
            .chain(d.pieces_off())
            .chain(d.stencil_variants())
            .collect();
        let n_cases = if std::env::var("DD19N_R").is_ok() {
            1
        } else {
            cases.len()
        };
        for &(name, knobs) in &cases[..n_cases] {
            let near = wave_drift_damping_with_knobs(&body, &spec, (omega, 180.0, step), Some(&flow), knobs)
                .expect("near");
            println!(
                "KR (kL) = {kr}, {} panels, S at R = {} m, {name}: B1 near {:.5e} far {far_b1:.5e} near/far {:.4}",
                body.n_body,
                cs.radius_m,
                near.b1[0],
                near.b1[0] / far_b1
            );
        }
    }

    /// Study (dd19m): the Lagally reduction of the module docs against the
    /// pressure integral ρ∫∫(W·∇φ̄⁽²⁾)n dS of φ̄⁽²⁾ solved: a rigid-wall
    /// Neumann problem (the double body's operator on all full panels, no
    /// symmetry used) with the free surface's ∂φ̄⁽²⁾/∂z = ∇_h·M as a known
    /// source sheet (density −∇_h·M on the free-surface mesh, doubled by its
    /// wall image) and ∂φ̄⁽²⁾/∂n = B̄ on the hull. Both sides take the same
    /// discrete data (∇_h·M at the sheet's centroids by differences of the
    /// field velocity, B̄ at the hull's), so they agree up to the hull solve's
    /// discretisation if the identity (its signs and the cancellation of the
    /// −U part by the mass balance) is right. The floating hemisphere at
    /// KR = 1, 32 × 10 per half (`DD19M_FINE=1`: 48 × 15). Run with
    /// `--ignored --nocapture`.
    #[test]
    #[ignore = "study: the Lagally reduction against the solved potential, seconds"]
    fn lagally_form_equals_the_pressure_of_the_solved_potential_study() {
        use super::super::double_body::pair_field;
        use faer::prelude::Solve;
        let (mut body, spec) = hemisphere();
        if std::env::var("DD19M_FINE").is_ok_and(|v| v == "1") {
            body = hemisphere_body(48, 15);
        }
        let (g, rho) = (spec.water.g_m_s2, spec.water.rho_kg_m3);
        let omega = g.sqrt();
        let near = spec.settings.near_field_ratio;
        let flow = crate::forward_speed::double_body_flow(&body, near).expect("flow");
        let (low, field) =
            solve_low_speed_with_flow(&body, &spec, omega, 180.0, 0.0, Some(&flow)).expect("solve");
        let zero = ZeroOrder {
            field: &field,
            wave: (omega, omega * omega / g, g, std::f64::consts::PI),
            encounter_omega_rad_s: low.encounter_omega_rad_s,
            rao: low.rao,
        };
        let BasisFlow::DoubleBody(mesh) = spec.settings.low_speed_basis_flow else {
            panic!("double body")
        };
        let sheet = sheet_panels(&body, &mesh, field.k_e, &[[1.0, 1.0]]).expect("sheet");
        // ∇_h·M = ½Re(ζ̂(∇_h²φ̂)*) at the sheet's centroids by differences
        let steps: Vec<f64> = sheet.elements.iter().map(|e| 0.25 * e.flat.area.sqrt()).collect();
        let points: Vec<[f64; 3]> = sheet
            .elements
            .iter()
            .zip(&steps)
            .flat_map(|(e, &h)| {
                let x = e.flat.centroid;
                [
                    x,
                    [x[0] + h, x[1], 0.0],
                    [x[0] - h, x[1], 0.0],
                    [x[0], x[1] + h, 0.0],
                    [x[0], x[1] - h, 0.0],
                ]
            })
            .collect();
        let total = zero.total_at(&body, &points);
        let div_m: Vec<f64> = (0..sheet.elements.len())
            .map(|i| {
                let t = &total[5 * i..5 * i + 5];
                let lap = (t[1].1[0] - t[2].1[0] + t[3].1[1] - t[4].1[1]) / (2.0 * steps[i]);
                let zeta = -C::new(0.0, omega) * t[0].0 / g;
                0.5 * (zeta * lap.conj()).re
            })
            .collect();
        let b_bar = hull_condition(&body, &zero);
        // the Lagally form
        let lagally_fs: f64 = sheet
            .elements
            .iter()
            .zip(&div_m)
            .map(|(e, d)| flow.field_at(&body, e.flat.centroid, near).0[0] * d * e.flat.area)
            .sum();
        let lagally_hull: f64 = b_bar
            .iter()
            .map(|&(j, b)| flow.disturbance_velocity[j][0] * b * body.elements[j].flat.area)
            .sum();
        let lagally = rho * (lagally_fs - lagally_hull);
        // the solve: sheet density −∇_h·M, hull sources for B̄ − n·∇φ_sheet
        let c = -1.0 / (4.0 * std::f64::consts::PI);
        let hull: Vec<usize> = b_bar.iter().map(|&(j, _)| j).collect();
        let sheet_velocity: Vec<[f64; 3]> = hull
            .iter()
            .map(|&j| {
                let x = body.elements[j].flat.centroid;
                let mut v = [0.0; 3];
                for (e, d) in sheet.elements.iter().zip(&div_m) {
                    let gj = pair_field(&e.flat, x, near, false, false).0;
                    for a in 0..3 {
                        v[a] += c * (-d) * gj[a];
                    }
                }
                v
            })
            .collect();
        let n = hull.len();
        let kernel = |i: usize, k: usize| -> [f64; 3] {
            let (pi, pk) = (&body.elements[hull[i]].flat, &body.elements[hull[k]].flat);
            pair_field(pk, pi.centroid, near, i == k, false).0
        };
        let kernels: Vec<Vec<[f64; 3]>> = (0..n).map(|i| (0..n).map(|k| kernel(i, k)).collect()).collect();
        let a = faer::Mat::from_fn(n, n, |i, k| {
            let ni = body.elements[hull[i]].flat.normal;
            let own = if i == k { 0.5 } else { 0.0 };
            own + c * (0..3).map(|q| ni[q] * kernels[i][k][q]).sum::<f64>()
        });
        let rhs = faer::Mat::from_fn(n, 1, |i, _| {
            let ni = body.elements[hull[i]].flat.normal;
            b_bar[i].1 - (0..3).map(|q| ni[q] * sheet_velocity[i][q]).sum::<f64>()
        });
        let sigma = a.partial_piv_lu().solve(&rhs);
        let (mut pressure, mut uniform) = ([0.0; 3], 0.0);
        for i in 0..n {
            let p = &body.elements[hull[i]].flat;
            let mut v = sheet_velocity[i];
            for k in 0..n {
                for q in 0..3 {
                    v[q] += c * sigma[(k, 0)] * kernels[i][k][q];
                }
            }
            for q in 0..3 {
                v[q] += 0.5 * sigma[(i, 0)] * p.normal[q];
            }
            let w = flow.steady_velocity(hull[i]);
            let wv: f64 = (0..3).map(|q| w[q] * v[q]).sum();
            for q in 0..3 {
                // F/U = ρ∫∫(W·∇φ̄⁽²⁾)n dS per unit speed (n out of the body)
                pressure[q] += rho * wv * p.normal[q] * p.area;
            }
            // the −x̂ part alone, zero in the continuous problem (the mass balance)
            uniform += rho * (-v[0]) * p.normal[0] * p.area;
        }
        let check: f64 = (0..n)
            .map(|i| {
                let p = &body.elements[hull[i]].flat;
                let mut v = sheet_velocity[i];
                for k in 0..n {
                    for q in 0..3 {
                        v[q] += c * sigma[(k, 0)] * kernels[i][k][q];
                    }
                }
                let vn: f64 = (0..3)
                    .map(|q| (v[q] + 0.5 * sigma[(i, 0)] * p.normal[q]) * p.normal[q])
                    .sum();
                (vn - b_bar[i].1).abs()
            })
            .fold(0.0, f64::max);
        println!(
            "hemisphere KR = 1: ΔB1 Lagally {lagally:.5e} (free surface {:.4e}, hull {:.4e}); from the solved φ̄⁽²⁾ −F_x/U = {:.5e} (its −x̂ part {:.4e}; F_y/U {:.3e}); max |∂φ̄⁽²⁾/∂n − B̄| {check:.2e}",
            rho * lagally_fs,
            -rho * lagally_hull,
            -pressure[0],
            -uniform,
            pressure[1]
        );
    }

    /// Study (dd21z): ζ_r's zero-order velocity at the waterline, the segment
    /// panel's centroid value (the default) or the field `f` panel radii off
    /// the hull at the waterline points (`waterline_velocity_off_hull`), over
    /// the mesh, against the far field at a step with τK_eR ≲ 0.02 at S.
    /// `DD21Z_BODY`: `tanker` (36 × 8 per half, 0.69 / 0.785 rad/s, ±0.025
    /// m/s, S at R = 200 m, D = 150 m, 96 × 24, no lid), `cylinder` (the fixed
    /// R = 1 m, T = 2 m, 32 × (4 + 8), KR = 1 / 1.5, ±0.0125 m/s, S at
    /// R = 2.5 m, D = 3 m), `hemisphere` (32 × 10, KR = 1, ±0.025 m/s, S at
    /// R = 2.5 m, D = 3 m), `wigley` (the free hull, 32 × 8, kL = 5 / 8,
    /// ±0.0125 m/s, S at R = 6.5 m, D = 4 m); `DD21Z_MESH` (comma list),
    /// `DD21Z_W` (rad/s), `DD21Z_U` (m/s), `DD21Z_OFF` (f, 0 the centroid
    /// form; default 0, 0.01, 0.02, 0.05), `DD21Z_FAR=0` skips the far field.
    /// The double-body flow, R_F = 8 r_wl. Run with `--ignored --nocapture`.
    #[test]
    #[ignore = "study: ζ_r's waterline velocity over the mesh, minutes on the tanker"]
    fn waterline_velocity_off_hull_mesh_study() {
        use super::super::far_field::far_field_of_solution;
        use super::super::low_speed_drift::{ConvectiveKnobs, near_field_of_solution};
        use super::super::solve::LowSpeedFrequency;
        let env = super::super::test_bodies::env_list;
        let which = std::env::var("DD21Z_BODY").unwrap_or_else(|_| "hemisphere".to_string());
        let settings = SolverSettings {
            low_speed_basis_flow: BasisFlow::DoubleBody(FreeSurfaceMesh::default()),
            ..SolverSettings::default()
        };
        let g = 9.81_f64;
        let cs = |radius_m: f64, depth_m: f64, n_theta: usize, n_depth: usize| ControlSurface {
            radius_m,
            depth_m,
            n_theta,
            n_depth,
        };
        let ((body, spec), w_default, u_default, surface, unit) = match which.as_str() {
            "tanker" => {
                let m = env("DD21Z_MESH", "36,8");
                let bs =
                    super::super::test_bodies::thesis_tanker(m[0] as usize, m[1] as usize, None, settings);
                (
                    bs,
                    "0.69,0.785".to_string(),
                    "0.025",
                    cs(200.0, 150.0, 96, 24),
                    9806.65,
                )
            }
            "cylinder" => {
                let m = env("DD21Z_MESH", "32,4,8");
                let half = moorsim_mesh::generators::vertical_cylinder(
                    1.0,
                    2.0,
                    m[0] as usize,
                    m[1] as usize,
                    m[2] as usize,
                    false,
                    true,
                )
                .expect("mesh");
                let quarter = half
                    .symmetric_part(moorsim_mesh::Symmetry {
                        yz_plane: true,
                        ..half.symmetry
                    })
                    .expect("quarter");
                let mut spec = super::super::test_bodies::floating_hemisphere_spec(settings, true, true);
                spec.external_stiffness =
                    std::array::from_fn(|i| std::array::from_fn(|j| if i == j { 1.0e12 } else { 0.0 }));
                let w = format!("{},{}", g.sqrt(), (1.5 * g).sqrt());
                (
                    (BemBody::new(&quarter, None).expect("body"), spec),
                    w,
                    "0.0125",
                    cs(2.5, 3.0, 64, 16),
                    1.0,
                )
            }
            "wigley" => {
                let m = env("DD21Z_MESH", "32,8");
                let spec = super::super::test_bodies::floating_hemisphere_spec(settings, true, true);
                let w = format!("{},{}", (0.5 * g).sqrt(), (0.8 * g).sqrt());
                (
                    wigley_on_mesh(spec, m[0] as usize, m[1] as usize),
                    w,
                    "0.0125",
                    cs(6.5, 4.0, 64, 16),
                    1.0,
                )
            }
            _ => {
                let m = env("DD21Z_MESH", "32,10");
                let spec = super::super::test_bodies::floating_hemisphere_spec(settings, true, true);
                let w = format!("{}", g.sqrt());
                (
                    (hemisphere_body(m[0] as usize, m[1] as usize), spec),
                    w,
                    "0.025",
                    cs(2.5, 3.0, 64, 16),
                    1.0,
                )
            }
        };
        let u = env("DD21Z_U", u_default)[0];
        let offsets = env("DD21Z_OFF", "0,0.01,0.02,0.05");
        let with_far = env("DD21Z_FAR", "1")[0] > 0.0;
        let flow = basis_flow(
            &body,
            spec.settings.low_speed_basis_flow,
            spec.settings.near_field_ratio,
        )
        .expect("flow");
        let flow = flow.as_ref();
        for w in env("DD21Z_W", &w_default) {
            let [plus, minus] =
                [u, -u].map(|s| solve_low_speed_with_flow(&body, &spec, w, 180.0, s, flow).expect("solve"));
            let far_b1 = with_far.then(|| {
                let f = |s: f64, sol: &(LowSpeedFrequency, LowSpeedField)| {
                    far_field_of_solution(
                        &body,
                        &spec,
                        (w, 180.0, s),
                        (&sol.0, &sol.1),
                        &surface,
                        flow,
                        (true, true),
                    )[0]
                };
                -(f(u, &plus) - f(-u, &minus)) / (2.0 * u)
            });
            let tau_k_r = u * w / g * (w * w / g) * surface.radius_m;
            for &off in &offsets {
                let knobs = ConvectiveKnobs {
                    waterline_velocity_off_hull: (off > 0.0).then_some(off),
                    ..ConvectiveKnobs::default()
                };
                let near = |s: f64, sol: &(LowSpeedFrequency, LowSpeedField)| {
                    near_field_of_solution(&body, &spec, (w, 180.0, s), (&sol.0, &sol.1), flow, knobs)
                        .expect("near")[0]
                };
                let near_b1 = -(near(u, &plus) - near(-u, &minus)) / (2.0 * u);
                let far_text = far_b1.map_or(String::new(), |f| {
                    format!(" far {:.4} near/far {:.4}", f / unit, near_b1 / f)
                });
                println!(
                    "{which} {} panels ω {w:.4} ±{u} (τkR {tau_k_r:.3}) off-hull {off}: B1 near {:.4}{far_text}",
                    body.n_body,
                    near_b1 / unit
                );
            }
        }
    }
}
