//! Mean wave drift at low forward speed by near-field pressure integration
//! and the wave drift damping B₁ = −∂F̄/∂U (Wichers 1988 §2.6.2.2, eq.
//! 2.6.2.7–2.6.2.12; docs/theory/bem.md §7).
//!
//! Pinkster's near field (the zero-speed form of [`crate::drift`]) with the
//! O(τ) potentials of [`super::solve`] at the encounter frequency ω_e and the
//! time derivative replaced by D/Dt = ∂_t − U∂ₓ (frame moving with the body
//! at +U, relative stream −U x̂, steady disturbance φ̄ neglected as in the
//! thesis):
//!
//! ```text
//! I    −(ρg/4)∮|ζ_r|² N/√(1−n_z²) dl,  ζ_r = −(1/g)(iω_e φ − U φₓ) − X₃,
//! II   (ρ/4)∫∫|∇φ|² N dS,
//! III  (ρ/2) Re∫∫ X·((iω_e − U∂ₓ)∇φ)* N dS,
//! IV, V  as at zero speed with the motions and inertia force at ω_e,
//! ```
//!
//! φ the total first-order potential: the incident wave of fluid-frame
//! frequency ω₀ (for which (iω_e − U∂ₓ)φ_I = iω₀φ_I exactly) plus the
//! disturbance φ₀ + τφ₁ of the diffraction and the motions. The wave length
//! is held fixed (ω₀ fixed) when U varies, as in the thesis (§2.6.2.2: "for
//! the same wave length"), and B₁ is the central difference
//! B₁ = −(F̄(+U) − F̄(−U))/(2U), per unit amplitude squared.
//!
//! About the double-body flow (`BasisFlow::DoubleBody*`, W = U(−x̂ + ∇φ̄),
//! tangent to the hull and to z = 0) the convective derivative is W·∇ in
//! both places, and the first-order pressure at the displaced point adds
//! the gradient of the steady velocity:
//!
//! ```text
//! ζ_r = −(1/g)(iω_e φ + W·∇φ) − X₃,   W·∇φ = −Uφₓ + U∇φ̄·∇φ,
//! III  (ρ/2) Re∫∫ X·((iω_e + W·∇)∇φ + (∇W)∇φ)* N dS,   ∇W = U H̄,
//! ```
//!
//! H̄ the Hessian of φ̄ per unit speed. ∇φ̄ and H̄ are the stored centroid
//! values of [`DoubleBodyFlow`] (fluid side: the waterline segment's panel
//! for ζ_r, each panel for III), W·∇∇φ the difference of the field velocity
//! along W at the centroid. The steady pressure −ρU²(½|∇φ̄|² − φ̄ₓ), the
//! steady wave and the steady second-order potential are O(U²) or left out
//! as in the thesis (docs/theory/bem.md §7). For φ̄ = 0 these are the
//! uniform stream's formulas above, which the uniform path keeps bit for bit.
//!
//! The O(U) convective parts need only the zero-order disturbance (their
//! O(τ) corrections are O(U²)): φₓ on the waterline from the centroid
//! velocity of the panel the waterline segment belongs to, and ∂ₓ∇φ on the
//! hull by central differences of the field velocity ([`crate::solver::field_at_points`])
//! at two distances off each centroid along its normal (ε and 2ε, ε half the
//! panel radius), extrapolated linearly to the surface. The second-order
//! potential's steady part, which at speed gives a mean pressure ρU∂ₓφ̄⁽²⁾,
//! is left out as in the thesis (2.6.2.9).

use num_complex::Complex64 as C;

use moorsim_core::{Error, Result};
use moorsim_hydro::hydro_db::WaveDriftDampingTable;

use super::double_body::{BasisFlow, DoubleBodyFlow};
use super::solve::{
    LowSpeedField, LowSpeedFrequency, basis_flow, g1_at_image_points, solve_low_speed_with_flow,
};
use crate::analysis::AnalysisSpec;
use crate::body::BemBody;
use crate::drift::{BodyVelocity, FirstOrderBody, near_field, waterline_gauss_points, waterline_term};
use crate::solver::{
    FieldSolution, GaussVelocities, field_at_points, incident_deep, potential_at_points,
    velocity_at_gauss_points,
};

/// The mean drift of one heading at one forward speed, per unit amplitude².
#[derive(Debug, Clone, PartialEq)]
pub struct LowSpeedDrift {
    /// Fluid-frame wave frequency ω₀, rad/s.
    pub omega_rad_s: f64,
    /// Encounter frequency ω_e, rad/s.
    pub encounter_omega_rad_s: f64,
    pub speed_m_s: f64,
    pub heading_deg: f64,
    /// Near-field mean force and moment about the origin, N/m² and N·m/m²
    /// (body axes moving with the body).
    pub near_field: [f64; 6],
    /// The motions at ω_e per unit amplitude.
    pub rao: [C; 6],
}

/// The wave drift damping of one heading and frequency from the mean drift at
/// ±U ([`mean_drift_low_speed`]).
#[derive(Debug, Clone, PartialEq)]
pub struct WaveDriftDamping {
    pub omega_rad_s: f64,
    pub heading_deg: f64,
    /// The speed step U of the central difference, m/s.
    pub speed_m_s: f64,
    /// The encounter frequencies ω_e at −U and +U, rad/s.
    pub encounter_omega_rad_s: [f64; 2],
    /// Near-field drift at −U and +U.
    pub drift_minus: [f64; 6],
    pub drift_plus: [f64; 6],
    /// B₁ = −∂F̄/∂U per unit amplitude², N·s/m³ (force) and N·s/m² (moments);
    /// positive = damping of a surge velocity.
    pub b1: [f64; 6],
}

/// The near-field mean drift at forward speed `speed_m_s` (U > 0 along +x, may
/// be negative or zero) in waves of fluid-frame frequency `omega_rad_s`
/// travelling towards `heading_deg` (module docs). At U = 0 this is the
/// zero-speed near field of [`crate::analysis::solve_frequency`].
pub fn mean_drift_low_speed(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
) -> Result<LowSpeedDrift> {
    let settings = &spec.settings;
    let flow = basis_flow(body, settings.low_speed_basis_flow, settings.near_field_ratio)?;
    mean_drift_with_flow(
        body,
        spec,
        omega_rad_s,
        heading_deg,
        speed_m_s,
        flow.as_ref(),
        ConvectiveKnobs::default(),
    )
}

/// The near field's O(U) pieces and the difference stencil of III's
/// convective part, for studies that switch them one at a time (dd19n); the
/// default is the model of the module docs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ConvectiveKnobs {
    /// ε/r: the first distance off the centroid along the normal (0.5).
    pub eps_over_radius: f64,
    /// d/r: the half step of the central difference along the stream (0.25).
    pub step_over_radius: f64,
    /// The distances ε … nε (1, 2 or 3), extrapolated to the surface by the
    /// polynomial of degree n − 1 (2: linear).
    pub levels: usize,
    /// ζ_r's U∇φ̄·∇φ.
    pub zeta_steady: bool,
    /// III's convective derivative of the incident wave (exact).
    pub incident: bool,
    /// III's convective derivative of the disturbance (by differences).
    pub disturbance: bool,
    /// III's (∇W)∇φ.
    pub hessian: bool,
    /// III's convective derivative along x̂ at unit speed (−U∂ₓ∇φ, the
    /// uniform stream's) in place of W·∇∇φ.
    pub uniform_direction: bool,
    /// ζ_r's −Uφₓ (the uniform stream's part of W·∇φ on the waterline).
    pub zeta_uniform: bool,
    /// τσ₁'s part of τφ₁ in II and I (without it and [`Self::o_tau_green`]
    /// the zero-order disturbance at ω_e).
    pub o_tau_sigma1: bool,
    /// The G₁ part and the sheet's φ_F of τφ₁ in II and I.
    pub o_tau_green: bool,
    /// These motions in the near field in place of the O(τ) solve's at ω_e
    /// (the solve itself unchanged).
    pub motions: Option<[C; 6]>,
    /// Term I, the waterline integral.
    pub waterline: bool,
    /// ζ_r's ∇φ₀ (in −Uφₓ and U∇φ̄·∇φ) from the field at each waterline
    /// point moved this many panel radii off the hull along its normal, in
    /// place of the segment panel's centroid velocity. Not the default: the
    /// two converge to each other at O(h), but the off-hull form is further
    /// from the far field on the fixed cylinder and on the tanker's finer
    /// meshes at 0.785 rad/s (`mean_second_order`'s
    /// `waterline_velocity_off_hull_mesh_study`, docs/validation/bem.md).
    pub waterline_velocity_off_hull: Option<f64>,
}

impl Default for ConvectiveKnobs {
    fn default() -> Self {
        Self {
            eps_over_radius: 0.5,
            step_over_radius: 0.25,
            levels: 2,
            zeta_steady: true,
            incident: true,
            disturbance: true,
            hessian: true,
            uniform_direction: false,
            zeta_uniform: true,
            o_tau_sigma1: true,
            o_tau_green: true,
            motions: None,
            waterline: true,
            waterline_velocity_off_hull: None,
        }
    }
}

#[cfg(test)]
impl ConvectiveKnobs {
    /// The near field's O(U) pieces switched off one at a time about `self`
    /// (ζ_r's ∇φ̄·∇φ, III's incident and disturbance convection, (∇W)∇φ).
    pub(crate) fn pieces_off(self) -> [(&'static str, ConvectiveKnobs); 4] {
        [
            (
                "no zeta_r steady",
                ConvectiveKnobs {
                    zeta_steady: false,
                    ..self
                },
            ),
            (
                "no III incident conv",
                ConvectiveKnobs {
                    incident: false,
                    ..self
                },
            ),
            (
                "no III disturbance conv",
                ConvectiveKnobs {
                    disturbance: false,
                    ..self
                },
            ),
            (
                "no III (grad W) grad phi",
                ConvectiveKnobs {
                    hessian: false,
                    ..self
                },
            ),
        ]
    }

    /// III's difference stencil varied about `self` (ε/r 0.25 and 1, d/r
    /// 0.125 and 0.5): the pieces studies' stencil cases.
    pub(crate) fn stencil_variants(self) -> [(&'static str, ConvectiveKnobs); 4] {
        [
            (
                "eps 0.25",
                ConvectiveKnobs {
                    eps_over_radius: 0.25,
                    ..self
                },
            ),
            (
                "eps 1.0",
                ConvectiveKnobs {
                    eps_over_radius: 1.0,
                    ..self
                },
            ),
            (
                "d 0.125",
                ConvectiveKnobs {
                    step_over_radius: 0.125,
                    ..self
                },
            ),
            (
                "d 0.5",
                ConvectiveKnobs {
                    step_over_radius: 0.5,
                    ..self
                },
            ),
        ]
    }
}

impl ConvectiveKnobs {
    /// The weights that extrapolate the values at ε … nε to the surface.
    fn extrapolation(&self) -> &'static [f64] {
        match self.levels {
            1 => &[1.0],
            3 => &[3.0, -3.0, 1.0],
            _ => &[2.0, -1.0],
        }
    }
}

/// [`mean_drift_low_speed`] with the basis flow of `body` given
/// ([`solve_low_speed_with_flow`]) and the near field's pieces `knobs`.
fn mean_drift_with_flow(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
    flow: Option<&DoubleBodyFlow>,
    knobs: ConvectiveKnobs,
) -> Result<LowSpeedDrift> {
    let (low, field) = solve_low_speed_with_flow(body, spec, omega_rad_s, heading_deg, speed_m_s, flow)?;
    let f = near_field_of_solution(
        body,
        spec,
        (omega_rad_s, heading_deg, speed_m_s),
        (&low, &field),
        flow,
        knobs,
    )?;
    Ok(LowSpeedDrift {
        omega_rad_s,
        encounter_omega_rad_s: low.encounter_omega_rad_s,
        speed_m_s,
        heading_deg,
        near_field: f,
        rao: low.rao,
    })
}

/// The near-field mean drift of one O(τ) solution `(low, field)` at
/// (ω₀ rad/s, heading deg, U m/s) with the pieces `knobs` (module docs).
pub(crate) fn near_field_of_solution(
    body: &BemBody,
    spec: &AnalysisSpec,
    (omega_rad_s, heading_deg, speed_m_s): (f64, f64, f64),
    (low, field): (&LowSpeedFrequency, &LowSpeedField),
    flow: Option<&DoubleBodyFlow>,
    knobs: ConvectiveKnobs,
) -> Result<[f64; 6]> {
    let (g, rho) = (spec.water.g_m_s2, spec.water.rho_kg_m3);
    let (we, u) = (low.encounter_omega_rad_s, speed_m_s);
    let tau = if knobs.o_tau_green { low.tau } else { 0.0 };
    let sigma = if knobs.o_tau_sigma1 {
        &field.sigma
    } else {
        &field.sigma0
    };
    let k = omega_rad_s * omega_rad_s / g;
    let beta = heading_deg.to_radians();
    let xi = knobs.motions.unwrap_or(low.rao);
    // the total disturbance of a per-problem quantity: diffraction + Σ iω_e ξ_j radiation
    let dist =
        |v: &dyn Fn(usize) -> C| -> C { v(6) + (0..6).map(|j| C::new(0.0, we) * xi[j] * v(j)).sum::<C>() };
    let fluid_force: [C; 6] = std::array::from_fn(|i| {
        (0..6)
            .map(|j| {
                (-we * we * spec.mass_matrix[i][j]
                    + spec.external_stiffness[i][j]
                    + C::new(0.0, we * spec.external_damping[i][j]))
                    * xi[j]
            })
            .sum()
    });
    let first_order = FirstOrderBody {
        rao: xi,
        fluid_force,
        mass_kg: spec.mass_matrix[0][0],
        cog_m: spec.cog_m,
    };
    // II, III (the iω_e part), IV and V: the zero-speed terms at ω_e
    let total_at = |x: [f64; 3], v: &dyn Fn(usize, usize) -> C| -> [C; 3] {
        let inc = incident_deep(omega_rad_s, k, g, beta, x).1;
        std::array::from_fn(|c| inc[c] + dist(&|p| v(p, c)))
    };
    let mut f = if field.settings.near_field_gauss_points {
        let sol = FieldSolution {
            sigma: sigma.clone(),
            dipole: None,
            potential: low.potential.clone(),
            velocity: Some(low.velocity.clone()),
        };
        let gv = gauss_velocities(body, field, &sol, tau)?;
        let total: Vec<[[C; 3]; 4]> = (0..body.elements.len())
            .map(|j| std::array::from_fn(|q| total_at(gv.points[j][q].0, &|p, c| gv.velocity[p][j][q][c])))
            .collect();
        let bv = BodyVelocity::GaussPoints {
            points: &gv.points,
            total: &total,
        };
        near_field(body, &bv, &first_order, we, &spec.water, &[], &[])?
    } else {
        let total: Vec<[C; 3]> = (0..body.elements.len())
            .map(|j| total_at(body.elements[j].flat.centroid, &|p, c| low.velocity[p][j][c]))
            .collect();
        near_field(
            body,
            &BodyVelocity::Centroids(&total),
            &first_order,
            we,
            &spec.water,
            &[],
            &[],
        )?
    };
    // I, with D/Dt on the waterline (the zero-speed near field's 2-point rule)
    let segments = waterline_gauss_points(body);
    let points: Vec<[f64; 3]> = segments.iter().map(|s| s.1).collect();
    let phi = potential_at_points(body, field.fs, &field.settings, &points, sigma);
    let phi1 = field.g1_part_at(body, &points, tau);
    // ζ_r's zero-order disturbance velocity: the segment panel's centroid value, or the field off the hull
    let off_hull = knobs.waterline_velocity_off_hull.map(|f| {
        let shifted: Vec<[f64; 3]> = segments
            .iter()
            .map(|&(e, x, _)| {
                let p = &body.elements[e].flat;
                let y: [f64; 3] = std::array::from_fn(|c| x[c] + f * p.radius * p.normal[c]);
                [y[0], y[1], y[2].min(0.0)]
            })
            .collect();
        field_at_points(body, field.fs, &field.settings, &shifted, &field.sigma0)
    });
    let v0 = |p: usize, q: usize, e: usize, c: usize| -> C {
        match &off_hull {
            Some(v) => v[p][q].1[c],
            None => field.velocity0[p][e][c],
        }
    };
    let zr: Vec<C> = segments
        .iter()
        .enumerate()
        .map(|(q, &(e, x, _))| {
            let (phi_i, _) = incident_deep(omega_rad_s, k, g, beta, x);
            let phi_d = dist(&|p| phi[p][q] + phi1[p][q].0 * tau);
            let phi_dx = dist(&|p| v0(p, q, e, 0));
            let x3 = xi[2] + xi[3] * x[1] - xi[4] * x[0];
            let uniform = if knobs.zeta_uniform {
                phi_dx * u
            } else {
                C::new(0.0, 0.0)
            };
            let zeta = C::new(0.0, omega_rad_s) * phi_i + C::new(0.0, we) * phi_d - uniform;
            let zeta = match flow {
                Some(fl) if knobs.zeta_steady => {
                    let wave = (omega_rad_s, k, g, beta);
                    zeta + steady_convection(fl, e, wave, x, &|c| dist(&|p| v0(p, q, e, c))) * u
                }
                _ => zeta,
            };
            -zeta / g - x3
        })
        .collect();
    let wl = waterline_term(body, &segments, &zr, rho, g);
    // the convective part of III, −(ρU/2) Re∫∫ X·(∂ₓ∇φ)* N dS
    let conv = if u != 0.0 {
        convective_motion_term(body, field, flow, (omega_rad_s, k, g, beta), &xi, we, knobs)
    } else {
        [0.0; 6]
    };
    let wl = if knobs.waterline { wl } else { [0.0; 6] };
    for ((fc, w), cv) in f.iter_mut().zip(wl).zip(conv) {
        *fc += w - 0.5 * rho * u * cv;
    }
    Ok(f)
}

/// The disturbance velocities at the panels' Gauss points as the zero-speed
/// near field takes them (`analysis::gauss_velocities_from_all_panels`, or the
/// wave-profile correction when the settings ask for it), of the O(τ)
/// density σ₀ + τσ₁ with G₀, plus τ times the G₁ part of σ₀
/// ([`g1_at_image_points`]): at U = 0 the zero-speed near field's velocities.
fn gauss_velocities(
    body: &BemBody,
    field: &LowSpeedField,
    sol: &FieldSolution,
    tau: f64,
) -> Result<GaussVelocities> {
    if field.settings.near_field_wave_profile {
        return velocity_at_gauss_points(body, &field.settings, sol, Some((field.k_e, None)));
    }
    let mut gv =
        crate::analysis::gauss_velocities_from_all_panels(body, field.fs, &field.settings, &sol.sigma);
    if tau != 0.0 {
        // the stored panels' Gauss points; their images by the symmetry
        let ne = body.n_elements();
        let stored: Vec<(usize, usize)> = (0..body.n_body)
            .flat_map(|e| (0..4).map(move |q| (e, q)))
            .collect();
        let points: Vec<[f64; 3]> = stored.iter().map(|&(e, q)| gv.points[e][q].0).collect();
        let g1 = g1_at_image_points(
            body,
            field.k_e,
            field.settings.near_field_ratio,
            &points,
            &field.sigma0,
            field.settings.compression.as_ref(),
        );
        for (m, s) in body.images.iter().enumerate() {
            for e in 0..body.n_body {
                let j = m * ne + e;
                for q in 0..4 {
                    // the image panel's Gauss point that is the image of point q
                    let x = gv.points[e][q].0;
                    let sx = [s[0] * x[0], s[1] * x[1], x[2]];
                    let qi = (0..4)
                        .min_by(|&a, &b| {
                            let d = |r: usize| {
                                let y = gv.points[j][r].0;
                                (0..3).map(|c| (y[c] - sx[c]).powi(2)).sum::<f64>()
                            };
                            d(a).total_cmp(&d(b))
                        })
                        .unwrap_or(q);
                    for (p, v) in gv.velocity.iter_mut().enumerate() {
                        for c in 0..3 {
                            v[j][qi][c] += g1[m][p][4 * e + q].1[c] * tau;
                        }
                    }
                }
            }
        }
        add_forcing_velocity(body, field, &mut gv, tau);
    }
    Ok(gv)
}

/// Adds τ∇φ_F of the double-body flow's free-surface sheet (if any) at every
/// Gauss point of the body panels (all images: the sheet has no symmetry).
fn add_forcing_velocity(body: &BemBody, field: &LowSpeedField, gv: &mut GaussVelocities, tau: f64) {
    if field.forcing.is_none() {
        return;
    }
    let idx: Vec<(usize, usize)> = body
        .body_indices()
        .flat_map(|j| (0..4).map(move |q| (j, q)))
        .collect();
    let points: Vec<[f64; 3]> = idx.iter().map(|&(j, q)| gv.points[j][q].0).collect();
    let zero = (C::new(0.0, 0.0), [C::new(0.0, 0.0); 3]);
    let mut add = vec![vec![zero; points.len()]; field.sigma0.len()];
    field.add_forcing_at(&points, &mut add);
    for (v, a) in gv.velocity.iter_mut().zip(&add) {
        for (&(j, q), f) in idx.iter().zip(a) {
            for c in 0..3 {
                v[j][q][c] += f.1[c] * tau;
            }
        }
    }
}

/// ∇φ̄·∇φ at the waterline point `x` of element `e` (per unit speed): the
/// part of W·∇φ/U beyond the uniform stream's −φₓ in ζ_r (module docs). ∇φ̄
/// the stored value at the element's centroid (fluid side); the incident
/// part at `x` exactly, the disturbance `dist_velocity(c)` at the centroid.
fn steady_convection(
    flow: &DoubleBodyFlow,
    e: usize,
    (omega0, k, g, beta): (f64, f64, f64, f64),
    x: [f64; 3],
    dist_velocity: &dyn Fn(usize) -> C,
) -> C {
    let (_, vi) = incident_deep(omega0, k, g, beta, x);
    let grad = flow.disturbance_velocity[e];
    (0..3).map(|c| (vi[c] + dist_velocity(c)) * grad[c]).sum()
}

/// Where the convective derivative of III is taken at full element `i`: the
/// unit direction e and the speed |w| with the stream per unit speed
/// w = −|w| e (e = x̂, |w| = 1 for the uniform stream; the double-body
/// flow's W/U at the centroid, tangent to the hull, otherwise).
fn stream_direction(flow: Option<&DoubleBodyFlow>, i: usize, knobs: ConvectiveKnobs) -> ([f64; 3], f64) {
    match flow {
        None => ([1.0, 0.0, 0.0], 1.0),
        Some(_) if knobs.uniform_direction => ([1.0, 0.0, 0.0], 1.0),
        Some(fl) => {
            let w = fl.steady_velocity(i);
            let s = crate::rankine::norm(w);
            if s > 0.0 {
                ([-w[0] / s, -w[1] / s, -w[2] / s], s)
            } else {
                ([1.0, 0.0, 0.0], 0.0)
            }
        }
    }
}

/// ∂_e∇φ_I = f ∇φ_I for the deep-water incident wave
/// φ_I ∝ e^{kz − ik(x cos β + y sin β)} ([`incident_deep`]): f = e·(−ik cos β,
/// −ik sin β, k). The vertical part k e_z matters where the stream leaves
/// the horizontal (the double-body flow round a hull); e_z = 0 for the
/// uniform stream.
fn incident_directional_factor(k: f64, beta_rad: f64, e: [f64; 3]) -> C {
    let (sb, cb) = beta_rad.sin_cos();
    C::new(k * e[2], -k * (e[0] * cb + e[1] * sb))
}

/// Re∫∫ X·(D∇φ)* N dS over the hull with the total zero-order potential,
/// where −U D∇φ is the convective part of the first-order pressure gradient
/// at the displaced point, ∇(W·∇φ) = (W·∇)∇φ + (∇W)∇φ: D∇φ = ∂ₓ∇φ for the
/// uniform stream, D∇φ = −(w·∇)∇φ − H̄∇φ for the double-body flow
/// (w = W/U, H̄ the Hessian of φ̄ per unit speed at the centroid). The
/// directional derivative by differences of the field velocity along the
/// stream ([`stream_direction`]) off the centroids, extrapolated to the
/// surface; the incident part exact ([`incident_directional_factor`]).
fn convective_motion_term(
    body: &BemBody,
    field: &LowSpeedField,
    flow: Option<&DoubleBodyFlow>,
    (omega0, k, g, beta): (f64, f64, f64, f64),
    xi: &[C; 6],
    we: f64,
    knobs: ConvectiveKnobs,
) -> [f64; 6] {
    let idx: Vec<usize> = body.body_indices().collect();
    let weights = knobs.extrapolation();
    let nl = weights.len();
    let mut points = Vec::with_capacity(2 * nl * idx.len());
    for &i in &idx {
        let p = &body.elements[i].flat;
        let (eps, d) = (
            knobs.eps_over_radius * p.radius,
            knobs.step_over_radius * p.radius,
        );
        let (e, _) = stream_direction(flow, i, knobs);
        for s in (1..=nl).map(|s| s as f64) {
            for sx in [1.0, -1.0] {
                let x: [f64; 3] = std::array::from_fn(|c| p.centroid[c] + s * eps * p.normal[c]);
                let x = match flow {
                    None => [x[0] + sx * d, x[1], x[2]],
                    Some(_) => std::array::from_fn(|c| x[c] + sx * d * e[c]),
                };
                // below the free surface even where the hull flares outward
                points.push([x[0], x[1], x[2].min(-0.05 * p.radius)]);
            }
        }
    }
    let v = field_at_points(body, field.fs, &field.settings, &points, &field.sigma0);
    let mut out = [0.0; 6];
    for (n, &i) in idx.iter().enumerate() {
        let el = &body.elements[i];
        let p = &el.flat;
        let d = knobs.step_over_radius * p.radius;
        let (e, speed) = stream_direction(flow, i, knobs);
        // ∂_e∇φ_p at ε and 2ε, extrapolated linearly to the surface
        let dgrad = |pb: usize, c: usize| -> C {
            if !knobs.disturbance {
                return C::new(0.0, 0.0);
            }
            let at =
                |s: usize| (v[pb][2 * nl * n + 2 * s].1[c] - v[pb][2 * nl * n + 2 * s + 1].1[c]) / (2.0 * d);
            weights.iter().enumerate().map(|(s, &w)| at(s) * w).sum()
        };
        let gi_conv = if knobs.incident { 1.0 } else { 0.0 };
        let (_, gi) = incident_deep(omega0, k, g, beta, p.centroid);
        let ikc = incident_directional_factor(k, beta, e);
        let x = p.centroid;
        let motion = [
            xi[0] + xi[4] * x[2] - xi[5] * x[1],
            xi[1] + xi[5] * x[0] - xi[3] * x[2],
            xi[2] + xi[3] * x[1] - xi[4] * x[0],
        ];
        // the total zero-order velocity at the centroid, for (∇W)∇φ (once per element)
        let total_velocity: Option<[C; 3]> = flow.map(|_| {
            std::array::from_fn(|c| {
                gi[c]
                    + field.velocity0[6][i][c]
                    + (0..6)
                        .map(|j| C::new(0.0, we) * xi[j] * field.velocity0[j][i][c])
                        .sum::<C>()
            })
        });
        let s: f64 = (0..3)
            .map(|c| {
                let mut dd = gi[c] * ikc * gi_conv
                    + dgrad(6, c)
                    + (0..6).map(|j| C::new(0.0, we) * xi[j] * dgrad(j, c)).sum::<C>();
                if let (Some(fl), Some(v)) = (flow, total_velocity) {
                    let h = fl.hessian[i][c];
                    let hv = if knobs.hessian {
                        (0..3).map(|d| v[d] * h[d]).sum::<C>()
                    } else {
                        C::new(0.0, 0.0)
                    };
                    dd = dd * speed - hv;
                }
                (motion[c] * dd.conj()).re
            })
            .sum();
        for (kk, o) in out.iter_mut().enumerate() {
            *o += s * el.generalised_normal[kk] * p.area;
        }
    }
    out
}

/// B₁ = −(F̄(+U) − F̄(−U))/(2U) of one heading and fluid-frame frequency
/// (module docs), `speed_m_s` > 0 the step (small: τ = Uω/g ≪ 1; the thesis
/// used 1 and 2 kn on a 206 m tanker).
pub fn wave_drift_damping(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
) -> Result<WaveDriftDamping> {
    let settings = &spec.settings;
    let flow = basis_flow(body, settings.low_speed_basis_flow, settings.near_field_ratio)?;
    wave_drift_damping_with_flow(body, spec, omega_rad_s, heading_deg, speed_m_s, flow.as_ref())
}

/// [`wave_drift_damping`] with the basis flow of `body` given (computed once
/// for ±U and, by the tables, for every frequency and heading).
pub(crate) fn wave_drift_damping_with_flow(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
    flow: Option<&DoubleBodyFlow>,
) -> Result<WaveDriftDamping> {
    wave_drift_damping_with_knobs(
        body,
        spec,
        (omega_rad_s, heading_deg, speed_m_s),
        flow,
        ConvectiveKnobs::default(),
    )
}

/// [`wave_drift_damping_with_flow`] with the near field's O(U) pieces and
/// stencil of `knobs` (studies).
pub(crate) fn wave_drift_damping_with_knobs(
    body: &BemBody,
    spec: &AnalysisSpec,
    (omega_rad_s, heading_deg, speed_m_s): (f64, f64, f64),
    flow: Option<&DoubleBodyFlow>,
    knobs: ConvectiveKnobs,
) -> Result<WaveDriftDamping> {
    if !(speed_m_s > 0.0 && speed_m_s.is_finite()) {
        return Err(Error::invalid(
            "speed_m_s",
            format!("the speed step of the wave drift damping must be > 0, got {speed_m_s}"),
        ));
    }
    let plus = mean_drift_with_flow(body, spec, omega_rad_s, heading_deg, speed_m_s, flow, knobs)?;
    let minus = mean_drift_with_flow(body, spec, omega_rad_s, heading_deg, -speed_m_s, flow, knobs)?;
    let encounter_omega_rad_s = [minus.encounter_omega_rad_s, plus.encounter_omega_rad_s];
    let (plus, minus) = (plus.near_field, minus.near_field);
    Ok(WaveDriftDamping {
        omega_rad_s,
        heading_deg,
        speed_m_s,
        encounter_omega_rad_s,
        drift_minus: minus,
        drift_plus: plus,
        b1: std::array::from_fn(|c| -(plus[c] - minus[c]) / (2.0 * speed_m_s)),
    })
}

/// The `HydroDb` table of B₁ for a surge velocity (`velocity_dof` 0, method
/// [`low_speed_method`] of the spec's basis flow) at every frequency and heading of `spec`, from
/// [`wave_drift_damping`] with the speed step `speed_m_s`; `progress(i, n)`
/// after each frequency.
pub fn wave_drift_damping_table(
    body: &BemBody,
    spec: &AnalysisSpec,
    speed_m_s: f64,
    mut progress: impl FnMut(usize, usize),
) -> Result<WaveDriftDampingTable> {
    let (nw, nb) = (spec.omega_rad_s.len(), spec.headings_deg.len());
    let mut values = vec![vec![[0.0; 6]; nw]; nb];
    let settings = &spec.settings;
    let flow = basis_flow(body, settings.low_speed_basis_flow, settings.near_field_ratio)?;
    for (iw, &w) in spec.omega_rad_s.iter().enumerate() {
        for (ib, &b) in spec.headings_deg.iter().enumerate() {
            values[ib][iw] = wave_drift_damping_with_flow(body, spec, w, b, speed_m_s, flow.as_ref())?.b1;
        }
        progress(iw + 1, nw);
    }
    Ok(WaveDriftDampingTable {
        method: low_speed_method(settings.low_speed_basis_flow).to_string(),
        velocity_dof: 0,
        values,
    })
}

/// The `method` of the tables of [`wave_drift_damping_table`] with the
/// thesis' uniform stream (`BasisFlow::Uniform`).
pub const PANEL_LOW_SPEED: &str = "panel_low_speed";

/// The `method` of a wave drift damping table made about `basis`:
/// [`PANEL_LOW_SPEED`] for the uniform stream, "panel_low_speed_double_body"
/// (the default) and "panel_low_speed_double_body_hull_terms".
pub fn low_speed_method(basis: BasisFlow) -> &'static str {
    match basis {
        BasisFlow::Uniform => PANEL_LOW_SPEED,
        BasisFlow::DoubleBody(_) => "panel_low_speed_double_body",
        BasisFlow::DoubleBodyHullTerms => "panel_low_speed_double_body_hull_terms",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The incident wave's convective derivative ∂_e∇φ_I against central
    /// differences of [`incident_deep`]'s velocity along a direction with a
    /// vertical part (the closed form is exact; the difference's O(h²)
    /// remainder at h = 1e-4 m is ~1e-8 relative).
    #[test]
    fn incident_directional_derivative_matches_differences_of_the_wave() {
        let (omega, g, beta) = (2.5, 9.81, 150_f64.to_radians());
        let k = omega * omega / g;
        let n = (0.3f64 * 0.3 + 0.5 * 0.5 + 0.8 * 0.8).sqrt();
        let e = [0.3 / n, -0.5 / n, -0.8 / n];
        let x = [0.4, 0.2, -0.7];
        let h = 1.0e-4;
        let at = |s: f64| incident_deep(omega, k, g, beta, std::array::from_fn(|c| x[c] + s * e[c])).1;
        let (plus, minus, centre) = (at(h), at(-h), at(0.0));
        let f = incident_directional_factor(k, beta, e);
        for c in 0..3 {
            let fd = (plus[c] - minus[c]) / (2.0 * h);
            let exact = f * centre[c];
            assert!(
                (fd - exact).norm() < 1e-6 * exact.norm(),
                "component {c}: {fd} vs {exact}"
            );
        }
    }

    /// Study (dd20lid): the thesis tanker's near field with and without the
    /// lid, piece by piece. At each ω (`DD20L_W`, rad/s, default 0.69, 0.88,
    /// 0.974) and lid choice (`DD20L_LID`, default "0,1"): the zero-speed
    /// near field of the O(τ) path and the far field (Kochin of
    /// [`crate::analysis::solve_frequency`]), the far-field B₁ (S at R = 200 m,
    /// D = 150 m, 96 × 24; also without τφ₁ or its parts) and the near-field
    /// B₁ with term I or one O(U) piece off in turn (ζ_r's −Uφₓ and U∇φ̄·∇φ;
    /// III's incident, disturbance and (∇W)∇φ parts; τφ₁, τσ₁ or the G₁ +
    /// sheet part in I and II; the zero-speed motions in place of those at
    /// ω_e; ζ_r's velocity off the hull; III's stencil), U = ±`DD20L_U` (0.025 m/s), 36 × 8 per half
    /// (`DD20L_MESH`), the double-body flow with the library's free-surface
    /// mesh; `DD20L_CASES=n` the first n cases only (1: the default, no far
    /// split), `DD20L_LID_SIZE` (m) and `DD20L_LID_GAP` (lid panels, 0.5) the
    /// lid's geometry. Run with `--ignored --nocapture`.
    #[test]
    #[ignore = "study: the tanker's near-field pieces with and without the lid, minutes"]
    fn thesis_tanker_near_field_pieces_study() {
        use super::super::double_body::BasisFlow;
        use super::super::far_field::far_drift_with_flow;
        use super::super::free_surface_forcing::FreeSurfaceMesh;
        use crate::control_surface::ControlSurface;
        let env = super::super::test_bodies::env_list;
        let mesh = env("DD20L_MESH", "36,8");
        let u = env("DD20L_U", "0.025")[0];
        let cs = ControlSurface {
            radius_m: 200.0,
            depth_m: 150.0,
            n_theta: 96,
            n_depth: 24,
        };
        let tf = 9806.65;
        for lid in env("DD20L_LID", "0,1").into_iter().map(|v| v > 0.0) {
            let settings = crate::SolverSettings {
                low_speed_basis_flow: BasisFlow::DoubleBody(FreeSurfaceMesh::default()),
                ..crate::SolverSettings::default()
            };
            let size = env("DD20L_LID_SIZE", &format!("{}", 310.0 / mesh[0]))[0];
            let gap = env("DD20L_LID_GAP", "0.5")[0] * size;
            let lid_geometry = lid.then_some([size, gap]);
            let (body, spec) = super::super::test_bodies::thesis_tanker(
                mesh[0] as usize,
                mesh[1] as usize,
                lid_geometry,
                settings,
            );
            let flow = basis_flow(
                &body,
                spec.settings.low_speed_basis_flow,
                spec.settings.near_field_ratio,
            )
            .expect("flow");
            let flow = flow.as_ref();
            for w in env("DD20L_W", "0.69,0.88,0.974") {
                let at = |speed: f64| {
                    solve_low_speed_with_flow(&body, &spec, w, 180.0, speed, flow).expect("solve")
                };
                let zero = at(0.0);
                let d = ConvectiveKnobs::default();
                let near0 =
                    near_field_of_solution(&body, &spec, (w, 180.0, 0.0), (&zero.0, &zero.1), flow, d)
                        .expect("near")[0];
                let r = crate::analysis::solve_frequency(&body, &spec, w).expect("zero speed");
                let far0 = r.drift_far_field.expect("far")[0][0];
                let far = |speed: f64| {
                    far_drift_with_flow(&body, &spec, (w, 180.0, speed), &cs, flow)
                        .expect("far")
                        .force[0]
                };
                let far_b1 = -(far(u) - far(-u)) / (2.0 * u);
                let (plus, minus) = (at(u), at(-u));
                let n_cases = env("DD20L_CASES", "99")[0] as usize;
                let splits = [
                    ("no tau phi1", (false, false)),
                    ("no tau sigma1", (false, true)),
                    ("no G1+sheet", (true, false)),
                ];
                for (name, parts) in splits.into_iter().take(if n_cases > 1 { 3 } else { 0 }) {
                    let f = |s: f64, sol: &(LowSpeedFrequency, LowSpeedField)| {
                        super::super::far_field::far_field_of_solution(
                            &body,
                            &spec,
                            (w, 180.0, s),
                            (&sol.0, &sol.1),
                            &cs,
                            flow,
                            parts,
                        )[0]
                    };
                    println!(
                        "tanker lid {lid} ω {w}: far B1 {name} {:.4} tf·s/m³",
                        -(f(u, &plus) - f(-u, &minus)) / (2.0 * u) / tf
                    );
                }
                println!(
                    "tanker {mesh:?} lid {lid} ω {w}: zero speed near {near0:.4e} (solve_frequency {:.4e}) far {far0:.4e} near/far {:.4}; far B1 {:.4} tf·s/m³",
                    r.drift_near_field.expect("near")[0][0],
                    near0 / far0,
                    far_b1 / tf
                );
                let cases = [
                    ("default", d),
                    (
                        "no I (waterline)",
                        ConvectiveKnobs {
                            waterline: false,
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
                        "zeta_r velocity 0.02 r off the hull",
                        ConvectiveKnobs {
                            waterline_velocity_off_hull: Some(0.02),
                            ..d
                        },
                    ),
                    (
                        "no zeta_r -U phi_x",
                        ConvectiveKnobs {
                            zeta_uniform: false,
                            ..d
                        },
                    ),
                    (
                        "no tau phi1 in I, II",
                        ConvectiveKnobs {
                            o_tau_sigma1: false,
                            o_tau_green: false,
                            ..d
                        },
                    ),
                    (
                        "no tau sigma1 in I, II",
                        ConvectiveKnobs {
                            o_tau_sigma1: false,
                            ..d
                        },
                    ),
                    (
                        "no tau G1+sheet in I, II",
                        ConvectiveKnobs {
                            o_tau_green: false,
                            ..d
                        },
                    ),
                    (
                        "zero-speed motions",
                        ConvectiveKnobs {
                            motions: Some(zero.0.rao),
                            ..d
                        },
                    ),
                ];
                let cases = cases
                    .into_iter()
                    .chain(d.pieces_off())
                    .chain(d.stencil_variants());
                for (name, knobs) in cases.take(n_cases) {
                    let near = |s: f64, sol: &(LowSpeedFrequency, LowSpeedField)| {
                        near_field_of_solution(&body, &spec, (w, 180.0, s), (&sol.0, &sol.1), flow, knobs)
                            .expect("near")[0]
                    };
                    let b1 = -(near(u, &plus) - near(-u, &minus)) / (2.0 * u);
                    println!(
                        "tanker lid {lid} ω {w} U ±{u}, {name}: near B1 {:.4} far {:.4} tf·s/m³ near/far {:.4}",
                        b1 / tf,
                        far_b1 / tf,
                        b1 / far_b1
                    );
                }
            }
        }
    }

    /// Study (dd20lid): does the O(τ) diffraction potential meet the hull
    /// condition ∂φ₁/∂n = 0 at the near field's Gauss points, with and
    /// without the lid? RMS of n·∇φ₁ over RMS |∇φ₁| (area-weighted), on the
    /// top rows (centroid within 2 panel radii of z = 0) and the whole hull,
    /// split into the σ₁ part and the G₁ + sheet part; the zero-order total
    /// (incident + φ₀) for comparison. The thesis tanker 36 × 8, U = +0.025
    /// m/s, `DD20L_W`. Run with `--ignored --nocapture`.
    #[test]
    #[ignore = "study: the O(τ) hull condition at the Gauss points, a minute"]
    fn thesis_tanker_o_tau_hull_condition_study() {
        use super::super::double_body::BasisFlow;
        use super::super::free_surface_forcing::FreeSurfaceMesh;
        let ws: Vec<f64> = std::env::var("DD20L_W")
            .unwrap_or_else(|_| "0.69,0.785,0.88".into())
            .split(',')
            .map(|v| v.trim().parse().expect("number"))
            .collect();
        for lid in [false, true] {
            let settings = crate::SolverSettings {
                low_speed_basis_flow: BasisFlow::DoubleBody(FreeSurfaceMesh::default()),
                ..crate::SolverSettings::default()
            };
            let lid_geometry = lid.then_some([310.0 / 36.0, 155.0 / 36.0]);
            let (body, spec) = super::super::test_bodies::thesis_tanker(36, 8, lid_geometry, settings);
            let flow = basis_flow(
                &body,
                spec.settings.low_speed_basis_flow,
                spec.settings.near_field_ratio,
            )
            .expect("flow");
            for &w in &ws {
                let (low, field) =
                    solve_low_speed_with_flow(&body, &spec, w, 180.0, 0.025, flow.as_ref()).expect("solve");
                let tau = low.tau;
                let sol = |sigma: &Vec<Vec<C>>| FieldSolution {
                    sigma: sigma.clone(),
                    dipole: None,
                    potential: low.potential.clone(),
                    velocity: Some(low.velocity.clone()),
                };
                let g0 = gauss_velocities(&body, &field, &sol(&field.sigma0), 0.0).expect("g0");
                let gs = gauss_velocities(&body, &field, &sol(&field.sigma), 0.0).expect("gs");
                let gt = gauss_velocities(&body, &field, &sol(&field.sigma), tau).expect("gt");
                let k = w * w / 9.81;
                for (name, top) in [("top rows", true), ("whole hull", false)] {
                    let mut acc = [0.0f64; 8];
                    for j in body.body_indices() {
                        let p = &body.elements[j].flat;
                        if top && -p.centroid[2] > 2.0 * p.radius {
                            continue;
                        }
                        let n = p.normal;
                        for q in 0..4 {
                            let (x, wq) = gt.points[j][q];
                            let vi = incident_deep(w, k, 9.81, std::f64::consts::PI, x).1;
                            let part = |a: &GaussVelocities, b: &GaussVelocities, s: f64| -> [C; 3] {
                                std::array::from_fn(|c| (a.velocity[6][j][q][c] - b.velocity[6][j][q][c]) / s)
                            };
                            let v1 = part(&gt, &g0, tau);
                            let vs = part(&gs, &g0, tau);
                            let vg = part(&gt, &gs, tau);
                            let v0: [C; 3] = std::array::from_fn(|c| g0.velocity[6][j][q][c] + vi[c]);
                            let nd = |v: &[C; 3]| (0..3).map(|c| v[c] * n[c]).sum::<C>().norm_sqr();
                            let mg = |v: &[C; 3]| v.iter().map(|z| z.norm_sqr()).sum::<f64>();
                            for (a, v) in [v1, vs, vg, v0].iter().enumerate() {
                                acc[2 * a] += wq * nd(v);
                                acc[2 * a + 1] += wq * mg(v);
                            }
                        }
                    }
                    let r = |a: usize| (acc[2 * a] / acc[2 * a + 1]).sqrt();
                    let m1 = acc[1];
                    println!(
                        "tanker lid {lid} ω {w} {name}: |n·∇φ₁|/|∇φ₁| {:.4} (σ₁ part |n·∇|/|∇φ₁| {:.4}, G₁+sheet part {:.4}); zero order |n·∇φ|/|∇φ| {:.4}",
                        r(0),
                        (acc[2] / m1).sqrt(),
                        (acc[4] / m1).sqrt(),
                        r(3)
                    );
                }
            }
        }
    }
}
