//! The radiation and diffraction problem at low forward speed U to first
//! order in τ = Uω_e/g (Wichers 1988 §2.6.2.1 and Appendix eq. A.15–A.26),
//! deep water, solved with the zero-speed operator at the encounter frequency.
//!
//! Frame moving with the body at +U (x forward), e^{iω_e t}, no steady
//! disturbance potential (φ̄ = 0: Wichers §2.6 neglects it for Fn ≪ 0.1; we do
//! the same, so the double-body and free-surface-integral terms of A.25 are
//! absent). With G = G₀ + τG₁ (`green_o_tau`) and σ = σ₀ + τσ₁,
//!
//! ```text
//! σ₀/2 − (1/4π)⨍σ₀ ∂G₀/∂n = V₀,
//! σ₁/2 − (1/4π)⨍σ₁ ∂G₀/∂n = V₁ + (1/4π)∫σ₀ ∂G₁/∂n,        (same operator, A.25)
//! φ₁ = −(1/4π)∫(σ₁G₀ + σ₀G₁).
//! ```
//!
//! Hull condition per unit displacement (A.7; uniform stream, φ̄ = 0):
//! ∂φ_j/∂n = iω_e n_j + U m_j with m = (0, 0, 0, 0, n₃, −n₂): the normal of
//! the rotated hull n + α × n meets the stream −U x̂, and −U x̂·(α × n) must
//! be cancelled, U x̂·(α × n) = U α·(0, n₃, −n₂). Per unit velocity (the
//! solver's potentials) V₀ = n_j, V₁ = (U/iω_e)m_j/τ = −i m_j/K_e. The
//! diffraction condition −∂φ_I/∂n is exact (the incident wave of fluid-frame
//! frequency ω₀ = ω_e + kU cos β, wave number k = ω₀²/g): V₁ = 0.
//!
//! Pressure p = −ρ(iω_e − U∂ₓ)φ (A.2.6.2.3), force F_k = −∫∫p n_k dS, with the
//! convective part by Tuck's theorem (Ogilvie & Tuck 1969, waterline term
//! dropped): −ρU∫∂ₓφ n_k → −ρU∫m̂_k φ, m̂ = (0, 0, 0, 0, n₃, −n₂):
//!
//! ```text
//! F_kj = iω_eρ∫(φ₀ + τφ₁)_j n_k − ρU∫m̂_k φ₀_j = −iω_e a_kj − b_kj  (per unit velocity),
//! X_k = iω₀ρ∫φ_I n_k + iω_eρ∫(φ_D0 + τφ_D1) n_k − ρU∫m̂_k φ_D0,
//! ```
//!
//! and the motions at ω_e: [−ω_e²(M + A) + iω_e(B + B_ext) + C + C_ext]ξ = X.
//! The m-term and convective parts are antisymmetric (Timman & Newman 1962)
//! by zero-speed reciprocity; the G₁ part is not: ∂a_kj/∂U + ∂a_jk/∂U =
//! (2ω_eρ/g) Im L_kj, ∂b_kj/∂U + ∂b_jk/∂U = (2ω_e²ρ/g) Re L_kj with the
//! waterline integral L_kj = ∮φ₀_kφ₀_j ν₁ dl of the uniform-stream free-surface
//! condition (the stream crosses the waterline; the double-body flow, not
//! done, removes it). With the irregular-frequency lid (the study option
//! `SolverSettings::low_speed_lid`) σ₁'s lid rows are the zero-speed solve's
//! (∂/∂n of the σ₁ field = 0 below the lid: in the continuum any lid condition
//! leaves the exterior unchanged, and this one gives the discrete lid only the
//! data it has at zero speed, [`LidRows`]); the G₁ part and the sheet's φ_F
//! enter the hull rows and the hull potential as panel means near z = 0
//! ([`g1_panel_means`]; docs/theory/bem.md §7).
//! Checks: U = 0 is the zero-speed solution exactly;
//! fore–aft symmetry; the Timman–Newman defect equals the waterline integral
//! (docs/theory/bem.md §7, docs/validation/bem.md).

use num_complex::Complex64 as C;
use rayon::prelude::*;

use moorsim_core::{Error, Result, WaterDepth};
use moorsim_hydro::hydro_db::Matrix6;

use super::double_body::{BasisFlow, DoubleBodyFlow, double_body_flow};
use super::free_surface_forcing::{FreeSurfaceForcing, IncidentWave, free_surface_forcing};
use super::green_o_tau::o_tau_part;
use crate::analysis::AnalysisSpec;
use crate::body::BemBody;
use crate::hmatrix::ClusterTree;
use crate::solver::{
    Compression, FieldSolution, Formulation, FreeSurface, assemble, gauss_points_2x2, potential_at_points,
    solve, solve_with_lid_rows,
};
use faer::Mat;

const ZERO: C = C::new(0.0, 0.0);

/// The incident potential and its gradient at each element.
type Incident = Vec<(C, [C; 3])>;

/// A G₁ field value and its gradient.
type Field = (C, [C; 3]);

/// G₁ fields `[image or point][problem][point or image]`.
type Fields3 = Vec<Vec<Vec<Field>>>;

/// One heading at low forward speed, to first order in τ.
#[derive(Debug, Clone)]
pub struct LowSpeedFrequency {
    /// Fluid-frame (earth-fixed in still water) wave frequency ω₀, rad/s.
    pub omega_rad_s: f64,
    /// Encounter frequency ω_e = ω₀ − kU cos β, rad/s.
    pub encounter_omega_rad_s: f64,
    pub speed_m_s: f64,
    pub heading_deg: f64,
    /// τ = Uω_e/g.
    pub tau: f64,
    /// A(U) and B(U) at ω_e to O(τ), about the origin.
    pub added_mass: Matrix6,
    pub damping: Matrix6,
    /// ∂A/∂U and ∂B/∂U at U = 0 and fixed ω_e (kg·s/m, kg/m …).
    pub added_mass_d_speed: Matrix6,
    pub damping_d_speed: Matrix6,
    /// The Timman–Newman defect of the uniform stream predicted by the
    /// free-surface waterline integral: ∂a_kj/∂U + ∂a_jk/∂U = (2ω_eρ/g) Im L_kj,
    /// ∂b_kj/∂U + ∂b_jk/∂U = (2ω_e²ρ/g) Re L_kj, L_kj = ∮φ₀_k φ₀_j ν₁ dl
    /// (module docs). Zero for a stream that follows the hull at the waterline.
    pub added_mass_d_speed_waterline: Matrix6,
    pub damping_d_speed_waterline: Matrix6,
    /// Excitation and motions per unit wave amplitude at ω_e.
    pub excitation: [C; 6],
    pub rao: [C; 6],
    /// Disturbance potential φ₀ + τφ₁ at the body centroids (full index), per
    /// problem: 6 radiation (per unit velocity), then the diffraction problem.
    pub potential: Vec<Vec<C>>,
    /// The disturbance velocity ∇(φ₀ + τφ₁) there, per problem.
    pub velocity: Vec<Vec<[C; 3]>>,
}

fn check_inputs(body: &BemBody, spec: &AnalysisSpec, omega0: f64, speed: f64) -> Result<()> {
    if spec.water.depth != WaterDepth::Infinite {
        return Err(Error::invalid(
            "water depth",
            "the low-speed (O(τ)) solution is implemented for deep water only (Wichers' case); set the depth to infinite",
        ));
    }
    if body.n_lid > 0 && !spec.settings.low_speed_lid {
        return Err(Error::invalid(
            "lid",
            "the low-speed (O(τ)) solution with the irregular-frequency lid is a study option (settings.low_speed_lid, not validated: docs/theory/bem.md §7); solve without the lid",
        ));
    }
    if spec.settings.formulation != Formulation::Source {
        return Err(Error::invalid(
            "formulation",
            "the low-speed (O(τ)) solution needs the source formulation (formulation = \"source\")",
        ));
    }
    if !(omega0 > 0.0 && omega0.is_finite() && speed.is_finite()) {
        return Err(Error::invalid(
            "omega_rad_s",
            format!("need a positive frequency and a finite speed, got ω = {omega0}, U = {speed}"),
        ));
    }
    Ok(())
}

/// The encounter frequency ω_e = ω₀ − (ω₀²/g) U cos β (β the wave direction of
/// travel, 180° head seas for a body moving along +x).
pub fn encounter_frequency(omega0: f64, speed_m_s: f64, heading_deg: f64, g: f64) -> f64 {
    omega0 - omega0 * omega0 / g * speed_m_s * heading_deg.to_radians().cos()
}

/// The G₁ contributions −(1/4π)∫σ₀G₁ and its gradient at every centroid, hull
/// and lid (the lid rows' O(τ) right-hand side), per problem (indexed by full
/// element). The centroids of the images are the images of the stored ones
/// ([`g1_at_image_points`]).
#[cfg(test)]
fn g1_fields(
    body: &BemBody,
    k_e: f64,
    near: f64,
    sigma0: &[Vec<C>],
    compression: Option<&Compression>,
) -> Vec<Vec<(C, [C; 3])>> {
    let points: Vec<[f64; 3]> = (0..body.n_elements())
        .map(|e| body.elements[e].flat.centroid)
        .collect();
    let at = g1_at_image_points(body, k_e, near, &points, sigma0, compression);
    let (nf, ne) = (body.elements.len(), body.n_elements());
    (0..sigma0.len())
        .map(|p| {
            let mut v = vec![(ZERO, [ZERO; 3]); nf];
            for (m, per_image) in at.iter().enumerate() {
                for (e, val) in per_image[p].iter().enumerate() {
                    v[m * ne + e] = *val;
                }
            }
            v
        })
        .collect()
}

/// −(1/4π)∫σ₀G₁ and its gradient as panel means over every element, hull and
/// lid (the mean of the 2×2 Gauss points, as the incident wave's
/// [`crate::analysis::incident_panel_means`]), per problem (indexed by full
/// element): the hull rows' O(τ) right-hand side and the G₁ part of the hull
/// potential. The centroid values alone (before dd19lid) miss the field's
/// variation over the top row, where the G₁ field of sources near z = 0 is
/// steep (G₁ ~ −4iK cos α/X on z = 0): on the hemisphere they left a
/// Timman–Newman residual of 1.2e-2 / 5.8e-3 (32 × 10 / 48 × 15) where the
/// panel means leave 2.0e-3 / 2.0e-4, and with the lid 0.14 (docs/theory/bem.md §7).
fn g1_panel_means(
    body: &BemBody,
    k_e: f64,
    near: f64,
    sigma0: &[Vec<C>],
    compression: Option<&Compression>,
) -> Vec<Vec<(C, [C; 3])>> {
    let ne = body.n_elements();
    let rules: Vec<Vec<([f64; 3], f64)>> = (0..ne).map(|e| panel_mean_rule(body, e)).collect();
    let points: Vec<[f64; 3]> = rules.iter().flat_map(|r| r.iter().map(|q| q.0)).collect();
    let at = g1_at_image_points(body, k_e, near, &points, sigma0, compression);
    let nf = body.elements.len();
    (0..sigma0.len())
        .map(|p| {
            let mut v = vec![(ZERO, [ZERO; 3]); nf];
            for (m, per_image) in at.iter().enumerate() {
                let mut k = 0;
                for (e, rule) in rules.iter().enumerate() {
                    let (mut f, mut g) = (ZERO, [ZERO; 3]);
                    for (_, w) in rule {
                        let (fv, gv) = per_image[p][k];
                        k += 1;
                        f += fv * *w;
                        for c in 0..3 {
                            g[c] += gv[c] * *w;
                        }
                    }
                    v[m * ne + e] = (f, g);
                }
            }
            v
        })
        .collect()
}

/// Within this many panel radii of z = 0 (the centroid's depth) a hull
/// panel's G₁ and sheet fields are taken as panel means ([`g1_panel_means`]);
/// deeper, where the fields are smooth over a panel, at the centroid.
const PANEL_MEAN_DEPTH_RADII: f64 = 2.0;

/// The points and weights (summing to 1) of the panel mean of element `i`
/// (full index): its 2×2 Gauss points (z ≤ 0) for a hull panel within
/// [`PANEL_MEAN_DEPTH_RADII`] of z = 0, else its centroid (deeper hull panels;
/// lid panels, whose O(τ) rows carry no field, [`LidRows::Zero`]).
fn panel_mean_rule(body: &BemBody, i: usize) -> Vec<([f64; 3], f64)> {
    let p = &body.elements[i].flat;
    if i % body.n_elements() >= body.n_body || -p.centroid[2] > PANEL_MEAN_DEPTH_RADII * p.radius {
        return vec![(p.centroid, 1.0)];
    }
    let a = 1.0 / p.area.max(1e-300);
    gauss_points_2x2(p)
        .iter()
        .map(|(x, w)| ([x[0], x[1], x[2].min(0.0)], w * a))
        .collect()
}

/// −(1/4π)∫σ₀G₁ and its gradient at field points `points` (z ≤ 0), per
/// problem: `[problem][point]` (2×2 Gauss on source panels within `near`
/// radii, centroid beyond). Each point is the image S_m c of a representative
/// c ([`representatives`]; the point itself without symmetry), and the field
/// at the representatives' images is [`g1_at_image_points`]: a set of points
/// closed under the body's symmetry (a waterline, a control surface) takes a
/// factor (number of images) fewer kernel rows, and the field at mirrored
/// points is mirrored exactly, compressed or not.
pub(crate) fn g1_at_points(
    body: &BemBody,
    k_e: f64,
    near: f64,
    points: &[[f64; 3]],
    sigma0: &[Vec<C>],
    compression: Option<&Compression>,
) -> Vec<Vec<(C, [C; 3])>> {
    let (reps, of_point) = representatives(body, points);
    let at = g1_at_image_points(body, k_e, near, &reps, sigma0, compression);
    (0..sigma0.len())
        .map(|p| of_point.iter().map(|&(r, m)| at[m][p][r]).collect())
        .collect()
}

/// The representatives c of `points` under the body's images and, per point
/// x, (index of c, image m) with x = S_m c: c = S_m x the image of largest
/// (x, y) (so x ≥ 0 and y ≥ 0 for each symmetry plane the body has), equal
/// representatives (to 1e-12 m) taken once. A point not finite is its own.
fn representatives(body: &BemBody, points: &[[f64; 3]]) -> (Vec<[f64; 3]>, Vec<(usize, usize)>) {
    let mut reps: Vec<[f64; 3]> = Vec::new();
    let mut index = std::collections::HashMap::new();
    let of_point = points
        .iter()
        .map(|x| {
            let (m, c) = body
                .images
                .iter()
                .map(|s| [s[0] * x[0], s[1] * x[1], x[2]])
                .enumerate()
                .max_by(|a, b| {
                    (a.1[0], a.1[1])
                        .partial_cmp(&(b.1[0], b.1[1]))
                        .unwrap_or(std::cmp::Ordering::Equal)
                })
                .unwrap_or((0, *x));
            let mut add = || {
                reps.push(c);
                reps.len() - 1
            };
            if !c.iter().all(|v| v.is_finite()) {
                return (add(), m);
            }
            let key = c.map(|v| (v * 1e12).round() as i64);
            (*index.entry(key).or_insert_with(add), m)
        })
        .collect();
    (reps, of_point)
}

/// The G₁ kernel −(1/4π)G₁ and its gradient from the field point `x` to
/// every source element, hull and lid (full index) ([`g1_kernel`]).
fn g1_kernel_row(body: &BemBody, k_e: f64, near: f64, x: [f64; 3]) -> Vec<(C, [C; 3])> {
    (0..body.elements.len())
        .map(|j| g1_kernel(body, k_e, near, x, j))
        .collect()
}

/// The G₁ kernel −(1/4π)G₁ and its gradient from the field point `x` to the
/// source element `j` (full index): 4×4 Gauss on the source panel within
/// one panel radius of `x` (dd19lid: G₁ ~ 1/X near z = 0), 2×2 Gauss within
/// `near` radii, its centroid beyond.
fn g1_kernel(body: &BemBody, k_e: f64, near: f64, x: [f64; 3], j: usize) -> (C, [C; 3]) {
    let c = -1.0 / (4.0 * std::f64::consts::PI);
    let p = &body.elements[j].flat;
    let r = [x[0] - p.centroid[0], x[1] - p.centroid[1], x[2] + p.centroid[2]];
    let d = crate::solver::dot3(r, r).sqrt();
    let (mut gv, mut gg) = (ZERO, [ZERO; 3]);
    let mut add = |q: [f64; 3], w: f64| {
        let t = o_tau_part(k_e, x[0] - q[0], x[1] - q[1], x[2] + q[2]);
        gv += t.g * (c * w);
        for a in 0..3 {
            gg[a] += t.grad[a] * (c * w);
        }
    };
    if d < p.radius {
        for (q, w) in gauss_points_4x4(p).into_iter().filter(|q| q.1 > 0.0) {
            add(q, w);
        }
    } else if d < near * p.radius {
        for (q, w) in gauss_points_2x2(p).into_iter().filter(|q| q.1 > 0.0) {
            add(q, w);
        }
    } else {
        add(p.centroid, p.area);
    }
    (gv, gg)
}

/// The 4 × 4 Gauss–Legendre points and weights (area) of a flat panel on its
/// bilinear map (a triangle as a degenerate quadrilateral, as
/// [`gauss_points_2x2`]): the near rule of the G₁ kernel, whose field points
/// are the 2×2 Gauss points of the panels ([`g1_panel_means`]) and must not
/// coincide with its source points.
fn gauss_points_4x4(p: &crate::rankine::FlatPanel) -> Vec<([f64; 3], f64)> {
    let v = if p.n_vertices == 3 {
        let w = p.vertices;
        [w[1], w[2], w[0], w[0]]
    } else {
        p.vertices
    };
    let nodes = [
        (0.5 - 0.5 * 0.861_136_311_594_052_6, 0.5 * 0.347_854_845_137_453_9),
        (0.5 - 0.5 * 0.339_981_043_584_856_3, 0.5 * 0.652_145_154_862_546_1),
        (0.5 + 0.5 * 0.339_981_043_584_856_3, 0.5 * 0.652_145_154_862_546_1),
        (0.5 + 0.5 * 0.861_136_311_594_052_6, 0.5 * 0.347_854_845_137_453_9),
    ];
    let mut out = Vec::with_capacity(16);
    let mut sum = 0.0;
    for &(s, ws) in &nodes {
        for &(t, wt) in &nodes {
            let pt: [f64; 3] = std::array::from_fn(|i| {
                (1.0 - s) * (1.0 - t) * v[0][i]
                    + s * (1.0 - t) * v[1][i]
                    + s * t * v[2][i]
                    + (1.0 - s) * t * v[3][i]
            });
            let ds: [f64; 3] =
                std::array::from_fn(|i| (1.0 - t) * (v[1][i] - v[0][i]) + t * (v[2][i] - v[3][i]));
            let dt: [f64; 3] =
                std::array::from_fn(|i| (1.0 - s) * (v[3][i] - v[0][i]) + s * (v[2][i] - v[1][i]));
            let j = crate::rankine::norm(crate::rankine::cross(ds, dt)) * ws * wt;
            sum += j;
            out.push((pt, j));
        }
    }
    // the weights sum to the panel's area
    let f = if sum > 0.0 { p.area / sum } else { 0.0 };
    out.into_iter().map(|(x, w)| (x, w * f)).collect()
}

/// Σ_j σ₀_p(S_m j) K(x, j) for every image `m` (`map[m][j]` the full index of
/// the image of element j, `signs[m]` its (s_x, s_y)) and problem p, turned
/// into the field at the image point S_m x: G₁ is odd under x → −x of field
/// and source together (cos α = (x − ξ)/R) and even under y → −y, so
/// G₁(S_m x, ξ) = s_x G₁(x, S_m ξ) and ∇G₁(S_m x, ξ) = s_x S_m ∇G₁(x, S_m ξ).
/// `[image][problem]`.
fn g1_sums(
    body: &BemBody,
    k_e: f64,
    near: f64,
    x: [f64; 3],
    sigma0: &[Vec<C>],
    map: &[Vec<usize>],
    signs: &[[f64; 2]],
) -> Vec<Vec<(C, [C; 3])>> {
    let row = g1_kernel_row(body, k_e, near, x);
    map.iter()
        .zip(signs)
        .map(|(to, s)| {
            sigma0
                .iter()
                .map(|sig| {
                    let (mut v, mut g) = (ZERO, [ZERO; 3]);
                    for (j, (kv, kg)) in row.iter().enumerate() {
                        let sj = sig[to[j]];
                        v += kv * sj;
                        for a in 0..3 {
                            g[a] += kg[a] * sj;
                        }
                    }
                    let f = [s[0] * s[0], s[0] * s[1], s[0]];
                    (v * s[0], std::array::from_fn(|a| g[a] * f[a]))
                })
                .collect()
        })
        .collect()
}

/// −(1/4π)∫σ₀G₁ and its gradient at the images S_m x of the field points
/// `points` (z ≤ 0) for every image m of the body: `[image][problem][point]`.
/// One kernel row per stored point serves all its images ([`g1_sums`]), a
/// factor (number of images) fewer G₁ evaluations than evaluating at every
/// image point; with `compression` the (points × full elements) kernel's far
/// blocks by ACA ([`g1_sums_compressed`]), dense otherwise.
pub(crate) fn g1_at_image_points(
    body: &BemBody,
    k_e: f64,
    near: f64,
    points: &[[f64; 3]],
    sigma0: &[Vec<C>],
    compression: Option<&Compression>,
) -> Fields3 {
    let map = image_maps(body);
    let compressed = compression
        .and_then(|c| g1_sums_compressed(body, (k_e, near), points, sigma0, (&map, &body.images), c));
    if let Some(v) = compressed {
        return v;
    }
    let per_point: Fields3 = points
        .par_iter()
        .map(|&x| g1_sums(body, k_e, near, x, sigma0, &map, &body.images))
        .collect();
    (0..body.images.len())
        .map(|m| {
            (0..sigma0.len())
                .map(|p| per_point.iter().map(|v| v[m][p]).collect())
                .collect()
        })
        .collect()
}

/// `map[m][j]`: the full index of the image under S_m of the full element j,
/// for every image m of the body ([`g1_sums`]).
fn image_maps(body: &BemBody) -> Vec<Vec<usize>> {
    let ne = body.n_elements();
    let image_of = |s: [f64; 2]| body.images.iter().position(|t| *t == s).unwrap_or(0);
    body.images
        .iter()
        .map(|sm| {
            (0..body.elements.len())
                .map(|j| {
                    let sn = body.images[j / ne];
                    image_of([sm[0] * sn[0], sm[1] * sn[1]]) * ne + j % ne
                })
                .collect()
        })
        .collect()
}

/// The ACA tolerance of the G₁ sums' far blocks over the settings'
/// `Compression::field_tolerance`. B₁ is a central difference of F̄(±U), which
/// cancels up to ×150 (the thesis tanker at 0.88 rad/s): at the field tolerance
/// (1e-4) the uniform B₁ there moved 0.14 %, at a tenth of it 0.03 %, at no
/// measurable cost (docs/performance.md, dd19g).
const G1_TOLERANCE_OVER_FIELD_TOLERANCE: f64 = 0.1;

/// The sums of [`g1_sums`] at every point of `points` for every image (the
/// pairs `(map, signs)`), `[image][problem][point]`, with the (points × full
/// elements) kernel [`g1_kernel`] (value and gradient) applied block by block
/// by [`crate::hmatrix::compressed_product`]: cluster trees on the points and
/// the element centroids, admissibility `c.eta`, the far blocks by ACA at
/// `c.field_tolerance` × [`G1_TOLERANCE_OVER_FIELD_TOLERANCE`], the near
/// blocks dense; the densities of all images and problems as the columns of
/// one product. G₁ ~ −4iK cos α/X is singular
/// only as the field point meets the source on z = 0, smooth between
/// separated clusters. None if a tree cannot be built (then the dense sum).
fn g1_sums_compressed(
    body: &BemBody,
    (k_e, near): (f64, f64),
    points: &[[f64; 3]],
    sigma0: &[Vec<C>],
    (map, signs): (&[Vec<usize>], &[[f64; 2]]),
    c: &Compression,
) -> Option<Fields3> {
    let centroids: Vec<[f64; 3]> = body.elements.iter().map(|e| e.flat.centroid).collect();
    let rows = ClusterTree::new(points, c.leaf_size).ok()?;
    let cols = ClusterTree::new(&centroids, c.leaf_size).ok()?;
    let np = sigma0.len();
    let x = Mat::<C>::from_fn(centroids.len(), map.len() * np, |j, col| {
        sigma0[col % np][map[col / np][j]]
    });
    let entry = |i: usize, j: usize, out: &mut [C]| {
        let (v, g) = g1_kernel(body, k_e, near, points[i], j);
        out[0] = v;
        out[1..].copy_from_slice(&g);
    };
    let tolerance = c.field_tolerance * G1_TOLERANCE_OVER_FIELD_TOLERANCE;
    let v = crate::hmatrix::compressed_product(&rows, &cols, c.eta, tolerance, 4, entry, None, &x);
    let field = |i: usize, col: usize, s: [f64; 2]| -> Field {
        let f = [s[0] * s[0], s[0] * s[1], s[0]];
        (
            v[0][(i, col)] * s[0],
            std::array::from_fn(|a| v[a + 1][(i, col)] * f[a]),
        )
    };
    let out = signs
        .iter()
        .enumerate()
        .map(|(m, &s)| {
            (0..np)
                .map(|p| (0..points.len()).map(|i| field(i, m * np + p, s)).collect())
                .collect()
        })
        .collect();
    Some(out)
}

/// The right-hand sides: 6 radiation (n_j per unit velocity) and the
/// diffraction problem of one heading, with the incident wave per element.
fn zero_order_rhs(body: &BemBody, omega0: f64, k: f64, g: f64, beta: f64) -> (Vec<Vec<C>>, Incident) {
    let mut rhs: Vec<Vec<C>> = (0..6)
        .map(|j| {
            body.elements
                .iter()
                .map(|el| C::new(el.generalised_normal[j], 0.0))
                .collect()
        })
        .collect();
    // the panel means of the incident wave, as the zero-speed solve (issue 14 §2)
    let inc: Incident = crate::analysis::incident_panel_means(body, omega0, k, None, g, beta);
    rhs.push(
        body.elements
            .iter()
            .zip(&inc)
            .map(|(el, (_, gr))| {
                let n = el.flat.normal;
                -(gr[0] * n[0] + gr[1] * n[1] + gr[2] * n[2])
            })
            .collect(),
    );
    (rhs, inc)
}

/// The O(τ) right-hand sides (per unit τ): first the 6 radiation m-terms
/// −i m_j/K_e (`m` per element and unit speed, [`m_terms_per_element`]), then, per problem, the G₁ part
/// −n·∇(−(1/4π)∫σ₀G₁). Split so that the force can take the m-term part and
/// the Green-function part apart (Timman–Newman, module docs).
fn first_order_rhs(body: &BemBody, k_e: f64, m: &[[f64; 6]], g1: &[Vec<(C, [C; 3])>]) -> Vec<Vec<C>> {
    let m_terms = (0..6).map(|p| m.iter().map(|mi| C::new(0.0, -mi[p] / k_e)).collect::<Vec<C>>());
    let green = g1.iter().map(|gp| {
        body.elements
            .iter()
            .zip(gp)
            .map(|(el, (_, gr))| {
                let n = el.flat.normal;
                -(gr[0] * n[0] + gr[1] * n[1] + gr[2] * n[2])
            })
            .collect::<Vec<C>>()
    });
    m_terms.chain(green).collect()
}

/// The uniform-stream m-terms per unit speed, m̂ = (0, 0, 0, 0, n₃, −n₂).
fn m_hat(n: [f64; 3]) -> [f64; 6] {
    [0.0, 0.0, 0.0, 0.0, n[2], -n[1]]
}

/// The double-body flow of `body` when the basis flow `basis` asks for it
/// (None for [`BasisFlow::Uniform`]; `near_field_ratio` as
/// [`crate::solver::SolverSettings::near_field_ratio`]): it does not depend on
/// the frequency, heading or speed (per unit speed), so a table computes it
/// once and passes it to every frequency ([`solve_low_speed_given_flow`]).
/// A lid is not a boundary of the steady flow (it lies inside the hull, and
/// the steady Neumann problem has no irregular frequencies): the flow is
/// solved on the hull alone and its lid entries are zero ([`with_lid_zeros`]).
pub fn basis_flow(body: &BemBody, basis: BasisFlow, near_field_ratio: f64) -> Result<Option<DoubleBodyFlow>> {
    match basis {
        BasisFlow::Uniform => Ok(None),
        BasisFlow::DoubleBodyHullTerms | BasisFlow::DoubleBody(_) if body.n_lid > 0 => {
            let flow = double_body_flow(&body.hull_only(), near_field_ratio)?;
            Ok(Some(with_lid_zeros(body, flow)))
        }
        BasisFlow::DoubleBodyHullTerms | BasisFlow::DoubleBody(_) => {
            double_body_flow(body, near_field_ratio).map(Some)
        }
    }
}

/// The hull's double-body flow `flow` (indexed by the hull's full elements)
/// indexed by the full elements of `body`, zero on its lid panels (σ̄ = 0
/// there; their velocity and Hessian, unused, zero).
fn with_lid_zeros(body: &BemBody, flow: DoubleBodyFlow) -> DoubleBodyFlow {
    let (ne, nb) = (body.n_elements(), body.n_body);
    let hull = |e: usize| (e % ne < nb).then(|| (e / ne) * nb + e % ne);
    let n = body.elements.len();
    DoubleBodyFlow {
        sigma: (0..n).map(|e| hull(e).map_or(0.0, |h| flow.sigma[h])).collect(),
        disturbance_velocity: (0..n)
            .map(|e| hull(e).map_or([0.0; 3], |h| flow.disturbance_velocity[h]))
            .collect(),
        hessian: (0..n)
            .map(|e| hull(e).map_or([[0.0; 3]; 3], |h| flow.hessian[h]))
            .collect(),
    }
}

/// The m-terms per unit speed at every element (full index) of the basis
/// flow: the uniform stream's [`m_hat`] (no flow), or the double-body flow's
/// ([`super::double_body::DoubleBodyFlow::m_terms`]); zero on the lid, which
/// is no wall of the steady flow.
fn m_terms_per_element(body: &BemBody, flow: Option<&DoubleBodyFlow>) -> Vec<[f64; 6]> {
    let ne = body.n_elements();
    (0..body.elements.len())
        .map(|i| match flow {
            _ if i % ne >= body.n_body => [0.0; 6],
            None => m_hat(body.elements[i].flat.normal),
            Some(flow) => flow.m_terms(body, i),
        })
        .collect()
}

/// Adds the free-surface sheet's φ_F and ∇φ_F as panel means over every
/// element, hull and lid (full index; the 2×2 Gauss points, as
/// [`g1_panel_means`]), to the G₁ fields `g1[problem][element]`: both are the
/// O(τ) parts of σ₀ not carried by σ₁, and enter the right-hand side, the
/// potential and the velocity the same way.
fn add_forcing(
    body: &BemBody,
    fs: FreeSurface,
    settings: &crate::solver::SolverSettings,
    forcing: &FreeSurfaceForcing,
    g1: &mut [Vec<(C, [C; 3])>],
) {
    let rules: Vec<Vec<([f64; 3], f64)>> = (0..body.elements.len())
        .map(|i| panel_mean_rule(body, i))
        .collect();
    let points: Vec<[f64; 3]> = rules.iter().flat_map(|r| r.iter().map(|q| q.0)).collect();
    let sheet = forcing.field_at(fs, settings, &points);
    for (gp, sp) in g1.iter_mut().zip(sheet) {
        let mut k = 0;
        for (a, rule) in gp.iter_mut().zip(&rules) {
            for (_, w) in rule {
                let b = sp[k];
                k += 1;
                a.0 += b.0 * *w;
                for c in 0..3 {
                    a.1[c] += b.1[c] * *w;
                }
            }
        }
    }
}

/// The free-surface waterline integral L_jk = ∮ φ₀_j φ₀_k ν₁ dl of the
/// zero-speed radiation potentials (per unit velocity; ν the horizontal
/// normal of the waterline out of the body), on the waterline itself.
fn waterline_products(
    body: &BemBody,
    fs: FreeSurface,
    settings: &crate::solver::SolverSettings,
    sigma0: &[Vec<C>],
) -> [[C; 6]; 6] {
    let segments = crate::drift::waterline_segments(body);
    let points: Vec<[f64; 3]> = segments.iter().map(|s| s.1).collect();
    let phi = potential_at_points(body, fs, settings, &points, &sigma0[..6]);
    let mut l = [[ZERO; 6]; 6];
    for (s, &(e, _, len)) in segments.iter().enumerate() {
        let n = body.elements[e].flat.normal;
        let nh = (n[0] * n[0] + n[1] * n[1]).sqrt();
        if nh <= 0.0 {
            continue;
        }
        let w = n[0] / nh * len;
        for (row, pj) in l.iter_mut().zip(&phi) {
            for (v, pk) in row.iter_mut().zip(&phi) {
                *v += pj[s] * pk[s] * w;
            }
        }
    }
    l
}

/// ∫∫ f m_k dS over the body, all six k (`m` per element, [`m_terms_per_element`]).
fn tuck_integral(body: &BemBody, m: &[[f64; 6]], f: impl Fn(usize) -> C) -> [C; 6] {
    let mut out = [ZERO; 6];
    for j in body.body_indices() {
        let el = &body.elements[j];
        let (v, m) = (f(j), m[j]);
        for (k, o) in out.iter_mut().enumerate() {
            *o += v * (m[k] * el.flat.area);
        }
    }
    out
}

fn velocity_of(sol: &FieldSolution) -> Result<&Vec<Vec<[C; 3]>>> {
    sol.velocity
        .as_ref()
        .ok_or_else(|| Error::invalid("bem", "the solver returned no body velocities"))
}

/// ∫∫ f n_k dS over the body, all six k.
fn surface_integral(body: &BemBody, f: impl Fn(usize) -> C) -> [C; 6] {
    let mut out = [ZERO; 6];
    for j in body.body_indices() {
        let el = &body.elements[j];
        let v = f(j);
        for (k, o) in out.iter_mut().enumerate() {
            *o += v * (el.generalised_normal[k] * el.flat.area);
        }
    }
    out
}

/// Solve one heading at forward speed `speed_m_s` (U > 0 along +x) for waves
/// of fluid-frame frequency `omega_rad_s` (module docs). The mass, stiffness
/// and external matrices come from `spec`; its frequency and heading lists are
/// not used.
pub fn solve_low_speed(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
) -> Result<LowSpeedFrequency> {
    solve_low_speed_with_field(body, spec, omega_rad_s, heading_deg, speed_m_s).map(|(low, _)| low)
}

/// [`solve_low_speed`] with the basis flow given: `flow` is [`basis_flow`] of
/// `body` with `spec.settings`' basis flow and near-field ratio (None for the
/// uniform stream), computed once per body, as a database of frequencies,
/// headings and ±U does ([`super::wave_drift_damping_table`]); an error if it
/// does not match the settings' basis flow.
pub fn solve_low_speed_given_flow(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
    flow: Option<&DoubleBodyFlow>,
) -> Result<LowSpeedFrequency> {
    solve_low_speed_with_flow(body, spec, omega_rad_s, heading_deg, speed_m_s, flow).map(|(low, _)| low)
}

/// What the mean drift at speed needs besides [`LowSpeedFrequency`]: the
/// source densities and the free surface they live on.
pub(crate) struct LowSpeedField {
    /// The free surface at the encounter frequency.
    pub fs: FreeSurface,
    pub settings: crate::solver::SolverSettings,
    /// K_e = ω_e²/g.
    pub k_e: f64,
    /// σ₀ per problem (6 radiation per unit velocity, then the diffraction).
    pub sigma0: Vec<Vec<C>>,
    /// σ₀ + τσ₁ per problem: the G₀ density of the O(τ) potential, whose G₁
    /// part is −(τ/4π)∫σ₀G₁ ([`g1_at_points`]).
    pub sigma: Vec<Vec<C>>,
    /// The zero-order disturbance velocity ∇φ₀ at the centroids, per problem.
    pub velocity0: Vec<Vec<[C; 3]>>,
    /// The double-body flow's free-surface sheet (per unit τ), if any.
    pub forcing: Option<FreeSurfaceForcing>,
}

impl LowSpeedField {
    /// −(1/4π)∫σ₀G₁ and its gradient at `points` per problem ([`g1_at_points`]),
    /// zero at zero speed (τ = 0: the G₁ part does not enter).
    pub(crate) fn g1_part_at(&self, body: &BemBody, points: &[[f64; 3]], tau: f64) -> Vec<Vec<(C, [C; 3])>> {
        if tau == 0.0 {
            let zero = (C::new(0.0, 0.0), [C::new(0.0, 0.0); 3]);
            return vec![vec![zero; points.len()]; self.sigma0.len()];
        }
        let mut out = g1_at_points(
            body,
            self.k_e,
            self.settings.near_field_ratio,
            points,
            &self.sigma0,
            self.settings.compression.as_ref(),
        );
        self.add_forcing_at(points, &mut out);
        out
    }

    /// Adds the free-surface sheet's φ_F and ∇φ_F at `points` (per unit τ),
    /// if there is one, to `out[problem][point]`.
    pub(crate) fn add_forcing_at(&self, points: &[[f64; 3]], out: &mut [Vec<(C, [C; 3])>]) {
        if let Some(f) = &self.forcing {
            let sheet = f.field_at(self.fs, &self.settings, points);
            for (o, s) in out.iter_mut().zip(sheet) {
                for (a, b) in o.iter_mut().zip(s) {
                    a.0 += b.0;
                    for c in 0..3 {
                        a.1[c] += b.1[c];
                    }
                }
            }
        }
    }
}

/// [`solve_low_speed`] with its source densities.
pub(crate) fn solve_low_speed_with_field(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
) -> Result<(LowSpeedFrequency, LowSpeedField)> {
    check_inputs(body, spec, omega_rad_s, speed_m_s)?;
    let settings = &spec.settings;
    let flow = basis_flow(body, settings.low_speed_basis_flow, settings.near_field_ratio)?;
    solve_low_speed_with_flow(body, spec, omega_rad_s, heading_deg, speed_m_s, flow.as_ref())
}

/// [`solve_low_speed_with_field`] with the basis flow given: `flow` is
/// [`basis_flow`] of `body` and `spec.settings` (None for the uniform stream),
/// computed once per body by the callers that loop over frequencies,
/// headings or ±U.
pub(crate) fn solve_low_speed_with_flow(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
    flow: Option<&DoubleBodyFlow>,
) -> Result<(LowSpeedFrequency, LowSpeedField)> {
    let w = (omega_rad_s, heading_deg, speed_m_s);
    solve_low_speed_with_lid_rows(body, spec, w, flow, LidRows::Zero)
}

/// What the lid rows of the σ₁ solve impose below the lid (docs/theory/bem.md
/// §7, "The lid in the O(τ) solve"). In the continuum any choice leaves the
/// exterior potential unchanged — the lid rows only select the interior field —
/// so the choices differ only by the discretisation's leak of the lid's
/// interior data into the exterior (`lid_rows_of_the_o_tau_solve_study`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum LidRows {
    /// ∂/∂n of the σ₁ field = 0, the zero-speed solve's lid rows (the
    /// right-hand side zero): σ₁ is the zero-speed solution for the O(τ) hull
    /// right-hand side, the G₁ and sheet parts are quadratures that need no
    /// lid condition. The one used.
    Zero,
    /// ∂φ₁/∂n = 0 for the whole O(τ) potential (its G₁ and sheet parts
    /// included): session 15's choice.
    #[cfg_attr(not(test), allow(dead_code))]
    InteriorNeumann,
    /// ∂φ₁/∂z = 2i∂ₓφ₀ below the lid, the O(τ) free-surface condition's
    /// forcing: the lid's O(τ) jump is then ≈ Kφ₁, as its zero-order jump ≈ Kφ₀.
    #[cfg_attr(not(test), allow(dead_code))]
    ConvectiveForcing,
    /// [`LidRows::Zero`] plus a constant, this factor × the largest hull entry
    /// of the same right-hand side: the leak of a lid datum.
    #[cfg_attr(not(test), allow(dead_code))]
    PlusConstant(f64),
}

/// Sets the lid rows of the O(τ) Green-function right-hand sides `rhs[problem]`
/// (full index; their lid entries are [`LidRows::InteriorNeumann`]'s on entry:
/// −∂/∂n of the G₁ and sheet parts) to `rows`; `u0[problem]` the zero-order
/// disturbance velocity at the centroids.
fn set_lid_rows(body: &BemBody, rows: LidRows, u0: &[Vec<[C; 3]>], rhs: &mut [Vec<C>]) {
    let ne = body.n_elements();
    let lid = |i: &usize| i % ne >= body.n_body;
    for (r, u) in rhs.iter_mut().zip(u0) {
        let big = (0..r.len())
            .filter(|i| !lid(i))
            .fold(0.0f64, |a, i| a.max(r[i].norm()));
        for i in (0..r.len()).filter(lid) {
            let nz = body.elements[i].flat.normal[2];
            match rows {
                LidRows::InteriorNeumann => {}
                LidRows::Zero => r[i] = ZERO,
                LidRows::ConvectiveForcing => r[i] += C::new(0.0, 2.0) * u[i][0] * nz,
                LidRows::PlusConstant(f) => r[i] = C::new(f * big, 0.0),
            }
        }
    }
}

/// [`solve_low_speed_with_flow`] with the lid rows `lid_rows`; `w` = (ω₀ rad/s,
/// heading deg, U m/s).
pub(crate) fn solve_low_speed_with_lid_rows(
    body: &BemBody,
    spec: &AnalysisSpec,
    w: (f64, f64, f64),
    flow: Option<&DoubleBodyFlow>,
    lid_rows: LidRows,
) -> Result<(LowSpeedFrequency, LowSpeedField)> {
    solve_low_speed_with_options(body, spec, w, flow, lid_rows, MTerms::Collocated)
}

/// How the double-body m-terms enter the O(τ) radiation problems
/// (docs/theory/bem.md §7, "The m-terms at sharp edges"; dd20t).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum MTerms {
    /// m_j = −(n·∇)(u_j·W) at the centroids as Neumann data, the convective
    /// force by Tuck's theorem −ρU∫m_kφ: the model used. Non-integrable at a
    /// sharp edge that the steady flow turns round (H̄ ~ r^{ν−2}).
    Collocated,
    /// The weak form ([`super::free_surface_forcing::m_term_sheet`]): the
    /// uniform stream's m̂_j solved on the hull, −u_j·∇φ̄ added directly and
    /// its free-surface defect as a sheet; the convective force in the direct
    /// form ρU∫n_k W·∇φ; the rotation modes' far dipole of −u_j·∇φ̄ taken
    /// out and put back with G₀ ([`rotation_dipoles`]). A study, not accurate
    /// yet (docs/theory/bem.md §7): the forces only (the velocity of
    /// −u_j·∇φ̄, which the drift needs, is left out).
    #[cfg_attr(not(test), allow(dead_code))]
    Weak,
}

/// The weak m-terms' parts per radiation problem and element (full index,
/// per unit τ): the sheet's χ field (panel means, as [`add_forcing`]) and
/// (−i/K_e)(−u_j·∇φ̄) at the centroid.
struct WeakMTerms {
    sheet: Vec<Vec<(C, [C; 3])>>,
    direct: Vec<Vec<C>>,
}

fn weak_m_terms(
    body: &BemBody,
    fs: FreeSurface,
    settings: &crate::solver::SolverSettings,
    flow: &DoubleBodyFlow,
    k_e: f64,
) -> Result<WeakMTerms> {
    let mesh = match settings.low_speed_basis_flow {
        BasisFlow::DoubleBody(mesh) => mesh,
        _ => super::free_surface_forcing::FreeSurfaceMesh::default(),
    };
    let pairs = rotation_dipoles(body, flow);
    // (∂_z − K)E at z = 0 of the pair: ∂_z(1/|x − s|) = s_z/|x − s|³ there
    let extra = |j: usize, x: [f64; 3]| -> f64 {
        let Some(pair) = j.checked_sub(3).and_then(|a| pairs[a].as_ref()) else {
            return 0.0;
        };
        let term = |s: [f64; 3]| {
            let r = crate::rankine::norm(crate::rankine::sub(x, s));
            s[2] / (r * r * r) - k_e / r
        };
        pair.q * (term(pair.plus) - term(pair.minus))
    };
    let sheet = super::free_surface_forcing::m_term_sheet(body, &mesh, flow, settings, k_e, &extra)?;
    let n = body.elements.len();
    let mut fields = vec![vec![(ZERO, [ZERO; 3]); n]; 6];
    add_forcing(body, fs, settings, &sheet, &mut fields);
    let ne = body.n_elements();
    // E^{FS} − E of the pairs, per unit τ (−i/K_e), at the centroids
    for (a, pair) in pairs.iter().enumerate() {
        let Some(pair) = pair else { continue };
        for (i, f) in fields[3 + a]
            .iter_mut()
            .enumerate()
            .filter(|(i, _)| i % ne < body.n_body)
        {
            let x = body.elements[i].flat.centroid;
            let (vp, gp) = regular_source_field(k_e, x, pair.plus);
            let (vm, gm) = regular_source_field(k_e, x, pair.minus);
            let c = C::new(0.0, -pair.q / k_e);
            f.0 += c * (vp - vm);
            for d in 0..3 {
                f.1[d] += c * (gp[d] - gm[d]);
            }
        }
    }
    let direct = (0..6)
        .map(|j| {
            (0..n)
                .map(|i| {
                    if i % ne >= body.n_body {
                        return ZERO;
                    }
                    let v = flow.disturbance_velocity[i];
                    let uv = if j < 3 {
                        v[j]
                    } else {
                        crate::rankine::cross(body.elements[i].flat.centroid, v)[j - 3]
                    };
                    C::new(0.0, uv / k_e)
                })
                .collect()
        })
        .collect();
    Ok(WeakMTerms {
        sheet: fields,
        direct,
    })
}

/// A pair of Rankine sources q/|x − x₊| − q/|x − x₋| inside the hull: the far
/// dipole of a rotation mode's −(e_a × x)·∇φ̄ ([`rotation_dipoles`]).
struct SourcePair {
    plus: [f64; 3],
    minus: [f64; 3],
    q: f64,
}

/// Far away φ̄ ≈ D·x/r³ with D_h = −(1/2π)∫σ̄ξ_h dS (the wall images double the
/// horizontal moment, cancel the vertical one), so −(e_a × x)·∇φ̄ ≈ −P_a·x/r³,
/// P_a = D × e_a: per rotation mode a pair of sources at x₀ ± εP̂ (x₀ the hull
/// panels' area-weighted centroid, ε a tenth of its depth) with that moment,
/// 2qε = −|P_a|; None where P_a vanishes.
fn rotation_dipoles(body: &BemBody, flow: &DoubleBodyFlow) -> [Option<SourcePair>; 3] {
    let ne = body.n_elements();
    let (mut d, mut x0, mut area) = ([0.0; 3], [0.0; 3], 0.0);
    for (i, el) in body
        .elements
        .iter()
        .enumerate()
        .filter(|(i, _)| i % ne < body.n_body)
    {
        let (c, a) = (el.flat.centroid, el.flat.area);
        for h in 0..2 {
            d[h] -= flow.sigma[i] * a * c[h] / (2.0 * std::f64::consts::PI);
        }
        for q in 0..3 {
            x0[q] += a * c[q];
        }
        area += a;
    }
    let x0 = x0.map(|v| v / area);
    let eps = 0.1 * x0[2].abs();
    std::array::from_fn(|a| {
        let mut e = [0.0; 3];
        e[a] = 1.0;
        let p = crate::rankine::cross(d, e);
        let size = crate::rankine::norm(p);
        (size > 1e-12 && eps > 0.0).then(|| SourcePair {
            plus: std::array::from_fn(|q| x0[q] + eps * p[q] / size),
            minus: std::array::from_fn(|q| x0[q] - eps * p[q] / size),
            q: -size / (2.0 * eps),
        })
    })
}

/// G₀ − 1/|x − s| of a unit point source at `s` (deep water, K = `k_e`) and
/// its gradient at `x`: 1/|x − s′| + G_w, regular in the fluid.
fn regular_source_field(k_e: f64, x: [f64; 3], s: [f64; 3]) -> (C, [C; 3]) {
    let img = [s[0], s[1], -s[2]];
    let d = crate::rankine::sub(x, img);
    let r = crate::rankine::norm(d);
    let (dx, dy) = (x[0] - s[0], x[1] - s[1]);
    let rh = dx.hypot(dy);
    let w = crate::green::deep::wave_part(k_e, rh, x[2] + s[2]);
    let (cx, cy) = if rh > 1e-300 {
        (dx / rh, dy / rh)
    } else {
        (0.0, 0.0)
    };
    let r3 = r * r * r;
    (
        C::new(1.0 / r, 0.0) + w.g,
        [
            C::new(-d[0] / r3, 0.0) + w.dg_dr * cx,
            C::new(-d[1] / r3, 0.0) + w.dg_dr * cy,
            C::new(-d[2] / r3, 0.0) + w.dg_dv,
        ],
    )
}

/// [`solve_low_speed_with_lid_rows`] with the m-terms `m_terms`.
fn solve_low_speed_with_options(
    body: &BemBody,
    spec: &AnalysisSpec,
    w: (f64, f64, f64),
    flow: Option<&DoubleBodyFlow>,
    lid_rows: LidRows,
    m_terms: MTerms,
) -> Result<(LowSpeedFrequency, LowSpeedField)> {
    let (omega_rad_s, heading_deg, speed_m_s) = w;
    check_inputs(body, spec, omega_rad_s, speed_m_s)?;
    if flow.is_some() != (spec.settings.low_speed_basis_flow != BasisFlow::Uniform) {
        return Err(Error::invalid(
            "low_speed_basis_flow",
            "the double-body flow passed does not match the basis flow of the settings (compute it with the same settings)",
        ));
    }
    let (g, rho) = (spec.water.g_m_s2, spec.water.rho_kg_m3);
    let k = omega_rad_s * omega_rad_s / g;
    let we = encounter_frequency(omega_rad_s, speed_m_s, heading_deg, g);
    if !(we > 0.0) {
        return Err(Error::invalid(
            "speed_m_s",
            format!(
                "the encounter frequency {we:.4} rad/s is not positive: the speed is not small (τ ≪ 1 assumed)"
            ),
        ));
    }
    let k_e = we * we / g;
    let tau = speed_m_s * we / g;
    let mut settings = spec.settings;
    settings.velocities = true;
    let fs = FreeSurface::Deep {
        omega_rad_s: we,
        wave_number_rad_m: k_e,
    };
    let inf = assemble(body, fs, &settings)?;
    let (rhs0, inc) = zero_order_rhs(body, omega_rad_s, k, g, heading_deg.to_radians());
    let sol0 = solve(body, &inf, &rhs0)?;
    let mut g1 = g1_panel_means(
        body,
        k_e,
        settings.near_field_ratio,
        &sol0.sigma,
        settings.compression.as_ref(),
    );
    let m = m_terms_per_element(body, flow);
    let forcing = match (settings.low_speed_basis_flow, flow) {
        (BasisFlow::DoubleBody(mesh), Some(flow)) => {
            let wave = IncidentWave {
                omega_rad_s,
                wave_number_rad_m: k,
                g_m_s2: g,
                beta_rad: heading_deg.to_radians(),
            };
            let forcing = free_surface_forcing(body, &mesh, flow, fs, &settings, k_e, &sol0.sigma, wave)?;
            add_forcing(body, fs, &settings, &forcing, &mut g1);
            Some(forcing)
        }
        _ => None,
    };
    let weak = match (m_terms, flow) {
        (MTerms::Weak, Some(flow)) => Some(weak_m_terms(body, fs, &settings, flow, k_e)?),
        _ => None,
    };
    let mut rhs1 = match &weak {
        None => first_order_rhs(body, k_e, &m, &g1),
        Some(wk) => {
            let mut r = first_order_rhs(body, k_e, &m_terms_per_element(body, None), &g1);
            for (rp, sp) in r.iter_mut().zip(&wk.sheet) {
                for ((v, (_, gr)), el) in rp.iter_mut().zip(sp).zip(&body.elements) {
                    let n = el.flat.normal;
                    *v -= gr[0] * n[0] + gr[1] * n[1] + gr[2] * n[2];
                }
            }
            r
        }
    };
    set_lid_rows(body, lid_rows, velocity_of(&sol0)?, &mut rhs1[6..]);
    let sol1 = solve_with_lid_rows(body, &inf, &rhs1)?;
    let (u0, u1) = (velocity_of(&sol0)?, velocity_of(&sol1)?);
    let np = rhs0.len();
    // the O(τ) part of problem p: the m-term solution (radiation) + the G₁ part
    let parts = |p: usize| -> Vec<usize> { if p < 6 { vec![p, 6 + p] } else { vec![6 + p] } };
    let weak_phi = |p: usize, i: usize| -> C {
        match &weak {
            Some(wk) if p < 6 => wk.sheet[p][i].0 + wk.direct[p][i],
            _ => ZERO,
        }
    };
    let first_phi = |p: usize, i: usize| -> C {
        parts(p).iter().map(|&q| sol1.potential[q][i]).sum::<C>() + g1[p][i].0 + weak_phi(p, i)
    };
    let potential: Vec<Vec<C>> = (0..np)
        .map(|p| {
            (0..body.elements.len())
                .map(|i| sol0.potential[p][i] + first_phi(p, i) * tau)
                .collect()
        })
        .collect();
    let velocity: Vec<Vec<[C; 3]>> = (0..np)
        .map(|p| {
            (0..body.elements.len())
                .map(|i| {
                    std::array::from_fn(|c| {
                        let v1: C = parts(p).iter().map(|&q| u1[q][i][c]).sum();
                        let vw = match &weak {
                            Some(wk) if p < 6 => wk.sheet[p][i].1[c],
                            _ => ZERO,
                        };
                        u0[p][i][c] + (v1 + g1[p][i].1[c] + vw) * tau
                    })
                })
                .collect()
        })
        .collect();
    let iwr = C::new(0.0, we * rho);
    // per unit τ: iω_eρ∫φ₁ n_k − ρ(g/ω_e)∫m̂_k φ₀ (the convective pressure by
    // Tuck's theorem, module docs)
    let force = |p: usize| -> ([C; 6], [C; 6]) {
        let f0 = surface_integral(body, |i| sol0.potential[p][i]);
        let f1 = surface_integral(body, |i| first_phi(p, i));
        let conv = match (&weak, flow) {
            // ∫m_kφ = −∫n_k W·∇φ (Tuck's theorem read backwards: the direct form)
            (Some(_), Some(flow)) => surface_integral(body, |i| {
                let w = flow.steady_velocity(i);
                -(0..3).map(|c| u0[p][i][c] * w[c]).sum::<C>()
            }),
            _ => tuck_integral(body, &m, |i| sol0.potential[p][i]),
        };
        let zeroth = f0.map(|v| iwr * v);
        let first: [C; 6] = std::array::from_fn(|kk| iwr * f1[kk] - conv[kk] * (rho * g / we));
        (zeroth, first)
    };
    let mut a = [[0.0; 6]; 6];
    let mut b = [[0.0; 6]; 6];
    let mut a_u = [[0.0; 6]; 6];
    let mut b_u = [[0.0; 6]; 6];
    let per_speed = we / g;
    for j in 0..6 {
        let (f0, f1) = force(j);
        for kk in 0..6 {
            let f = f0[kk] + f1[kk] * tau;
            a[kk][j] = -f.im / we;
            b[kk][j] = -f.re;
            a_u[kk][j] = -f1[kk].im / we * per_speed;
            b_u[kk][j] = -f1[kk].re * per_speed;
        }
    }
    let l = waterline_products(body, fs, &settings, &sol0.sigma);
    let waterline_a = l.map(|r| r.map(|v| 2.0 * we * rho / g * v.im));
    let waterline_b = l.map(|r| r.map(|v| 2.0 * we * we * rho / g * v.re));
    let fk = surface_integral(body, |i| inc[i].0).map(|v| C::new(0.0, omega_rad_s * rho) * v);
    let (d0, d1) = force(6);
    let excitation: [C; 6] = std::array::from_fn(|kk| fk[kk] + d0[kk] + d1[kk] * tau);
    let rao = motions(spec, we, &a, &b, &excitation)?;
    let sigma: Vec<Vec<C>> = (0..np)
        .map(|p| {
            (0..body.elements.len())
                .map(|i| sol0.sigma[p][i] + parts(p).iter().map(|&q| sol1.sigma[q][i]).sum::<C>() * tau)
                .collect()
        })
        .collect();
    let field = LowSpeedField {
        fs,
        settings,
        k_e,
        sigma0: sol0.sigma.clone(),
        sigma,
        velocity0: u0.clone(),
        forcing,
    };
    let low = LowSpeedFrequency {
        omega_rad_s,
        encounter_omega_rad_s: we,
        speed_m_s,
        heading_deg,
        tau,
        added_mass: a,
        damping: b,
        added_mass_d_speed: a_u,
        damping_d_speed: b_u,
        added_mass_d_speed_waterline: waterline_a,
        damping_d_speed_waterline: waterline_b,
        excitation,
        rao,
        potential,
        velocity,
    };
    Ok((low, field))
}

fn motions(spec: &AnalysisSpec, we: f64, a: &Matrix6, b: &Matrix6, x: &[C; 6]) -> Result<[C; 6]> {
    let lhs: [[C; 6]; 6] = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            C::new(
                -we * we * (spec.mass_matrix[i][j] + a[i][j])
                    + spec.hydrostatic_stiffness[i][j]
                    + spec.external_stiffness[i][j],
                we * (b[i][j] + spec.external_damping[i][j]),
            )
        })
    });
    moorsim_core::linalg::solve(&lhs, x).ok_or_else(|| {
        Error::invalid(
            "equations of motion",
            "the 6×6 motion equation is singular (no mass, stiffness or damping in some DOF)",
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The image evaluation of the G₁ field (one kernel row per stored point),
    /// and that at points through their representatives, against the direct
    /// sum at every image point, on a quarter hemisphere
    /// (both planes of symmetry) with a source density of no symmetry: the
    /// same terms summed in another order, so rounding only (1e-12).
    /// Σ_j σ_p(j) K(x, j) over every full element at every point: the plain sum.
    fn direct_sums(body: &BemBody, k: f64, points: &[[f64; 3]], sigma: &[Vec<C>]) -> Vec<Vec<Field>> {
        let rows: Vec<Vec<Field>> = points.iter().map(|&x| g1_kernel_row(body, k, 3.0, x)).collect();
        sigma
            .iter()
            .map(|sig| {
                rows.iter()
                    .map(|row| {
                        row.iter()
                            .zip(sig)
                            .fold((ZERO, [ZERO; 3]), |(v, g), ((kv, kg), s)| {
                                (v + kv * s, std::array::from_fn(|a| g[a] + kg[a] * s))
                            })
                    })
                    .collect()
            })
            .collect()
    }

    /// The public entry with the double-body flow given (once per body, as a
    /// database solves it) gives [`solve_low_speed`]'s numbers bit for bit —
    /// the same code after the flow — and a flow that does not match the
    /// settings' basis flow is an error (quarter hemisphere 8 × 4, ω = 3 rad/s,
    /// U = 0.2 m/s, the default double-body basis flow with its sheet).
    #[test]
    fn the_flow_given_gives_the_same_solve() {
        use super::super::test_bodies::{floating_hemisphere_spec, quarter_hemisphere};
        let body = quarter_hemisphere(8, 4, false);
        let settings = crate::solver::SolverSettings {
            formulation: Formulation::Source,
            ..Default::default()
        };
        let spec = floating_hemisphere_spec(settings, false, false);
        let flow = basis_flow(&body, settings.low_speed_basis_flow, settings.near_field_ratio).expect("flow");
        assert!(flow.is_some(), "the default basis flow is the double body");
        let a = solve_low_speed(&body, &spec, 3.0, 180.0, 0.2).expect("solve");
        let b = solve_low_speed_given_flow(&body, &spec, 3.0, 180.0, 0.2, flow.as_ref()).expect("solve");
        assert_eq!(a.added_mass_d_speed, b.added_mass_d_speed);
        assert_eq!(a.damping_d_speed, b.damping_d_speed);
        assert_eq!(a.excitation, b.excitation);
        assert!(solve_low_speed_given_flow(&body, &spec, 3.0, 180.0, 0.2, None).is_err());
    }

    #[test]
    fn g1_at_image_points_equals_the_direct_sum() {
        let body = super::super::test_bodies::quarter_hemisphere(8, 4, false);
        assert_eq!(body.images.len(), 4);
        let nf = body.elements.len();
        let sigma: Vec<Vec<C>> = (0..2)
            .map(|p| {
                (0..nf)
                    .map(|j| {
                        C::new(
                            (0.37 * (j + 3 * p) as f64).sin(),
                            (1.1 * j as f64 + p as f64).cos(),
                        )
                    })
                    .collect()
            })
            .collect();
        let k = 0.9;
        let fields = g1_fields(&body, k, 3.0, &sigma, None);
        let points: Vec<[f64; 3]> = body.elements.iter().map(|e| e.flat.centroid).collect();
        let direct = direct_sums(&body, k, &points, &sigma);
        let scale = direct
            .iter()
            .flatten()
            .fold(0.0f64, |a, v| a.max(v.0.norm()).max(v.1[0].norm()));
        let via_representatives = g1_at_points(&body, k, 3.0, &points, &sigma, None);
        for p in 0..2 {
            for j in 0..nf {
                let r = via_representatives[p][j];
                assert!(
                    (r.0 - direct[p][j].0).norm() < 1e-12 * scale,
                    "representatives φ p {p} j {j}"
                );
                let (a, b) = (fields[p][j], direct[p][j]);
                assert!(
                    (a.0 - b.0).norm() < 1e-12 * scale,
                    "φ p {p} j {j}: {} vs {}",
                    a.0,
                    b.0
                );
                for c in 0..3 {
                    assert!((a.1[c] - b.1[c]).norm() < 1e-12 * scale, "∇φ {c} p {p} j {j}");
                }
            }
        }
    }

    /// The compressed G₁ sums (far blocks by ACA, [`g1_sums_compressed`])
    /// against the dense ones, at the image points and at plain points, on a
    /// quarter hemisphere of 16 × 8 per half with leaves of 8 so that far
    /// blocks exist: ACA at relative tolerance 1e-5 per block, so 1e-3 of the
    /// largest value bounds the difference (an approximation check, not physics).
    #[test]
    fn compressed_g1_sums_equal_the_dense_ones_to_the_tolerance() {
        let body = super::super::test_bodies::quarter_hemisphere(16, 8, false);
        let nf = body.elements.len();
        let sigma: Vec<Vec<C>> = (0..2)
            .map(|p| {
                (0..nf)
                    .map(|j| C::new((0.37 * (j + 3 * p) as f64).sin(), (0.11 * j as f64).cos()))
                    .collect()
            })
            .collect();
        let c = Compression {
            leaf_size: 8,
            ..Compression::default()
        };
        let k = 1.3;
        let points: Vec<[f64; 3]> = body.elements.iter().map(|e| e.flat.centroid).collect();
        let stored = &points[..body.n_elements()];
        let pairs = [
            (
                g1_at_image_points(&body, k, 3.0, stored, &sigma, None),
                g1_at_image_points(&body, k, 3.0, stored, &sigma, Some(&c)),
            ),
            (
                vec![g1_at_points(&body, k, 3.0, &points, &sigma, None)],
                vec![g1_at_points(&body, k, 3.0, &points, &sigma, Some(&c))],
            ),
        ];
        for (dense, compressed) in &pairs {
            let all = || dense.iter().flatten().flatten();
            let scale = all().fold(0.0f64, |a, v| {
                a.max(v.0.norm())
                    .max(v.1.iter().fold(0.0, |b, g| b.max(g.norm())))
            });
            let worst = dense
                .iter()
                .flatten()
                .flatten()
                .zip(compressed.iter().flatten().flatten())
                .fold(0.0f64, |a, (d, h)| {
                    (0..3).fold(a.max((d.0 - h.0).norm()), |b, c| b.max((d.1[c] - h.1[c]).norm()))
                });
            assert!(worst < 1e-3 * scale, "worst {worst} of {scale}");
            assert!(worst > 0.0, "no far block was compressed");
        }
    }

    /// The floating hemisphere R = 1 m (quarter of `n_theta` × `n_phi` per
    /// half) with and without the default lid, and the uniform-stream spec of
    /// tests/forward_speed.rs.
    fn hemisphere_case(n_theta: usize, n_phi: usize) -> (BemBody, BemBody, AnalysisSpec) {
        use super::super::test_bodies::{floating_hemisphere_spec, quarter_hemisphere};
        let settings = crate::solver::SolverSettings {
            low_speed_basis_flow: BasisFlow::Uniform,
            low_speed_lid: true,
            formulation: Formulation::Source,
            ..Default::default()
        };
        (
            quarter_hemisphere(n_theta, n_phi, true),
            quarter_hemisphere(n_theta, n_phi, false),
            floating_hemisphere_spec(settings, false, false),
        )
    }

    /// Study (issue 17, dd19lid): what the lid rows of the O(τ) solve impose
    /// ([`LidRows`]) moves the exterior result, which in the continuum it
    /// cannot. The hemisphere of `the_lid_in_the_o_tau_solve_on_the_hemisphere`
    /// (uniform stream, ω = 3 rad/s, U = 0.2 m/s) on 32 × 10 and 48 × 15 per
    /// half: per choice the Timman–Newman defect − waterline of ∂A/∂U and
    /// ∂B/∂U (of the largest entry without the lid), the largest change from
    /// the lid-less solve, ∂A₃₁/∂U and ∂A₁₃/∂U (of that entry), and for
    /// `PlusConstant(1)` the heave–heave ∂A₃₃/∂U, ∂B₃₃/∂U it creates (zero by
    /// symmetry and in the continuum: the leak of a constant lid Neumann
    /// datum). Run with `--ignored --nocapture` (≈ 2 s CPU).
    #[test]
    #[ignore = "study: the O(τ) lid rows' right-hand side, dd19lid"]
    fn lid_rows_of_the_o_tau_solve_study() {
        type Pair = (Matrix6, Matrix6, Matrix6, Matrix6);
        let pick = |l: &LowSpeedFrequency| -> Pair {
            (
                l.added_mass_d_speed,
                l.added_mass_d_speed_waterline,
                l.damping_d_speed,
                l.damping_d_speed_waterline,
            )
        };
        for (nt, np) in [(32, 10), (48, 15)] {
            let (lidded, plain, spec) = hemisphere_case(nt, np);
            let run = |b: &BemBody, rows: LidRows| {
                solve_low_speed_with_lid_rows(b, &spec, (3.0, 180.0, 0.2), None, rows)
                    .map(|(l, _)| pick(&l))
                    .expect("low speed")
            };
            let (a0, wa0, b0, wb0) = run(&plain, LidRows::InteriorNeumann);
            let big = |m: &Matrix6| m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
            let (ba, bb) = (big(&a0), big(&b0));
            let tn = |m: &Matrix6, wl: &Matrix6, s: f64| {
                (0..36).fold(0.0f64, |a, n| {
                    a.max((m[n / 6][n % 6] + m[n % 6][n / 6] - wl[n / 6][n % 6]).abs())
                }) / s
            };
            let diff = |m: &Matrix6, r: &Matrix6, s: f64| {
                (0..36).fold(0.0f64, |a, n| a.max((m[n / 6][n % 6] - r[n / 6][n % 6]).abs())) / s
            };
            println!(
                "hemisphere {nt} × {np}, no lid: Timman–Newman A {:.3e} B {:.3e}",
                tn(&a0, &wa0, ba),
                tn(&b0, &wb0, bb)
            );
            for rows in [
                LidRows::Zero,
                LidRows::InteriorNeumann,
                LidRows::ConvectiveForcing,
                LidRows::PlusConstant(1.0),
            ] {
                let (a, wa, b, wb) = run(&lidded, rows);
                println!(
                    "hemisphere {nt} × {np}, lid rows {rows:?}: Timman–Newman A {:.3e} B {:.3e}; lid − no lid A {:.3e} B {:.3e}; ∂A₃₁/∂U {:.4} ∂A₁₃/∂U {:.4} of the lid-less; ∂A₃₃/∂U {:.3e} ∂B₃₃/∂U {:.3e} of the largest",
                    tn(&a, &wa, ba),
                    tn(&b, &wb, bb),
                    diff(&a, &a0, ba),
                    diff(&b, &b0, bb),
                    a[2][0] / a0[2][0],
                    a[0][2] / a0[0][2],
                    a[2][2] / ba,
                    b[2][2] / bb
                );
            }
        }
    }

    /// The Wigley hull L = 10 m, B = 1 m, T = 0.625 m (`along` × `girth` per
    /// half), full mesh, turned by `angle_deg` about z and moved by `offset_m`
    /// (tests/forward_speed.rs' `turned_wigley_double_body`), and its two stems
    /// (the ends of the waterline, x = ±L/2 turned and moved).
    fn turned_wigley(
        (along, girth): (usize, usize),
        angle_deg: f64,
        offset_m: [f64; 2],
    ) -> (BemBody, [[f64; 2]; 2]) {
        let half = moorsim_mesh::generators::wigley(10.0, 1.0, 0.625, along, girth, true).expect("mesh");
        let mut full = half.full();
        let (sa, ca) = angle_deg.to_radians().sin_cos();
        let turn = |x: f64, y: f64| [ca * x - sa * y + offset_m[0], sa * x + ca * y + offset_m[1]];
        for v in &mut full.vertices {
            let [x, y] = turn(v[0], v[1]);
            *v = [x, y, v[2]];
        }
        (
            BemBody::new(&full, None).expect("body"),
            [turn(5.0, 0.0), turn(-5.0, 0.0)],
        )
    }

    /// `flow` with its m-terms zeroed on the panels whose centroid lies within
    /// `cut_m` (horizontally) of a stem: there W = −x̂ + ∇φ̄ is set to 0 and the
    /// Hessian to 0, so m = (−Hn, x × m − n × W) = 0; σ̄ (the sheet's φ̄) is kept.
    fn without_stem_m_terms(
        body: &BemBody,
        flow: &DoubleBodyFlow,
        stems: [[f64; 2]; 2],
        cut_m: f64,
    ) -> DoubleBodyFlow {
        let mut out = flow.clone();
        for (i, el) in body.elements.iter().enumerate() {
            let c = el.flat.centroid;
            if stems.iter().any(|s| (c[0] - s[0]).hypot(c[1] - s[1]) < cut_m) {
                out.disturbance_velocity[i] = [1.0, 0.0, 0.0];
                out.hessian[i] = [[0.0; 3]; 3];
            }
        }
        out
    }

    /// Study (issue 17, dd20t): where the turned Wigley hull's Timman–Newman
    /// residual of ∂B/∂U lives. The hull of `turned_wigley` (`DD20T_WMESH`
    /// along,girth per half, default 36,9; `DD20T_ANGLE` degrees, default 30;
    /// moved to (1.0, 0.5) m, or to the origin with `DD20T_ORIGIN`), kL ≈ 4,
    /// U = 0.3 m/s, head seas, per basis flow — the double body's hull terms
    /// alone (`DoubleBodyHullTerms`: m-terms and Tuck's convective force, whose
    /// symmetric part is the source method's discrete reciprocity error for the
    /// datum m, plus the G₁ part, whose symmetric part is the waterline
    /// prediction, subtracted) and with the sheet (`DoubleBody`) — with the
    /// m-terms as computed and zeroed within `DD20T_CUT` m (default 0.3) of the
    /// two stems ([`without_stem_m_terms`]). Prints per case the largest entry
    /// of ∂A/∂U, ∂B/∂U, the residual max |m_kj + m_jk − wl_kj| (wl = 0 with the
    /// sheet, which cancels it) and its surge–yaw and sway–yaw entries, of the
    /// largest entry. Run with `--ignored --nocapture` (1–4 s CPU per mesh).
    #[test]
    #[ignore = "study: the turned Wigley hull's stems in the hull terms, dd20t"]
    fn turned_wigley_stem_m_terms_study() {
        use super::super::free_surface_forcing::FreeSurfaceMesh;
        use super::super::test_bodies::floating_hemisphere_spec;
        let var = |k: &str, d: &str| std::env::var(k).unwrap_or_else(|_| d.to_string());
        let mesh: Vec<usize> = var("DD20T_WMESH", "36,9")
            .split(',')
            .map(|v| v.parse().expect("mesh"))
            .collect();
        let angle: f64 = var("DD20T_ANGLE", "30").parse().expect("angle");
        let cut: f64 = var("DD20T_CUT", "0.3").parse().expect("cut");
        let offset = if std::env::var("DD20T_ORIGIN").is_ok() {
            [0.0; 2]
        } else {
            [1.0, 0.5]
        };
        let (body, stems) = if std::env::var("DD20T_HEMI").is_ok() {
            (
                super::super::test_bodies::quarter_hemisphere(mesh[0], mesh[1], false),
                [[9.0, 9.0]; 2],
            )
        } else {
            turned_wigley((mesh[0], mesh[1]), angle, offset)
        };
        let rf: f64 = var("DD20T_RF", "8").parse().expect("R_F");
        for basis in [
            BasisFlow::DoubleBodyHullTerms,
            BasisFlow::DoubleBody(FreeSurfaceMesh {
                outer_radius_over_waterline: rf,
                ..FreeSurfaceMesh::default()
            }),
        ] {
            let settings = crate::solver::SolverSettings {
                low_speed_basis_flow: basis,
                ..Default::default()
            };
            let spec = floating_hemisphere_spec(settings, false, false);
            let flow = basis_flow(&body, basis, settings.near_field_ratio)
                .expect("flow")
                .expect("double body");
            let cut_flow = without_stem_m_terms(&body, &flow, stems, cut);
            for (label, f, mt) in [
                ("as computed", &flow, MTerms::Collocated),
                ("zero at the stems", &cut_flow, MTerms::Collocated),
                ("in the weak form", &flow, MTerms::Weak),
            ] {
                let w = ((0.4f64 * 9.81).sqrt(), 180.0, 0.3);
                let (low, _) =
                    solve_low_speed_with_options(&body, &spec, w, Some(f), LidRows::Zero, mt).expect("solve");
                for (name, m, wl) in [
                    ("dA/dU", low.added_mass_d_speed, low.added_mass_d_speed_waterline),
                    ("dB/dU", low.damping_d_speed, low.damping_d_speed_waterline),
                ] {
                    let big = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
                    let hull_only = matches!(basis, BasisFlow::DoubleBodyHullTerms);
                    let defect =
                        |i: usize, j: usize| m[i][j] + m[j][i] - if hull_only { wl[i][j] } else { 0.0 };
                    let worst = (0..36).fold(0.0f64, |a, q| a.max(defect(q / 6, q % 6).abs()));
                    println!(
                        "{mesh:?} {angle}° {basis:?} m-terms {label} (cut {cut} m): {name} largest {big:.4e}, \
                         residual {:.4}, surge–yaw {:.4}, sway–yaw {:.4}",
                        worst / big,
                        defect(0, 5) / big,
                        defect(1, 5) / big
                    );
                    if std::env::var("DD20T_PRINT").is_ok() {
                        for row in m {
                            println!("  {:?}", row.map(|v| (v / big * 1e4).round() / 1e4));
                        }
                    }
                }
            }
        }
    }
}
