//! Constant-panel source formulation of the radiation and diffraction
//! problems (Hess & Smith 1964; the "indirect" method of Nemoh/Capytaine,
//! Babarit & Delhommeau 2015 eq. 9–12), with planes of symmetry and the
//! interior lid for irregular-frequency removal.
//!
//! The disturbance potential is a source distribution on the body surface S_B
//! (and the lid S_L),
//!
//! ```text
//! φ(x) = −(1/4π) ∫∫ σ(ξ) G(x; ξ) dS,       G = 1/r ± 1/r' + G_w,
//! ∂φ/∂n (x on S_B, fluid side) = σ/2 − (1/4π) ⨍∫ σ ∂G/∂n_x dS = V_n,
//! ```
//!
//! with V_n = n_j (radiation, unit velocity in mode j) or −∂φ_I/∂n
//! (diffraction). On each constant panel, the Rankine parts are integrated
//! exactly ([`crate::rankine`]) when the collocation point is closer than
//! `near_field_ratio` panel radii, by the one-point (centroid) rule otherwise;
//! the wave part G_w by the one-point rule (its relative error on a panel of
//! size h is O((Kh)²) away from the free-surface singularity).
//!
//! Limits: ω → 0 uses G = 1/r + 1/r' (rigid free surface, K = 0) and ω → ∞
//! G = 1/r − 1/r' (φ = 0 on z = 0).
//!
//! **Symmetry.** With 1 or 2 planes of symmetry the full surface is the
//! stored part plus its mirror images; every right-hand side is split into its
//! parity components (even/odd about each plane), each solved with its own
//! N/2 or N/4 system, and recombined (group-character decomposition).
//!
//! **Lid** (irregular frequencies; Ohmatsu 1975, Babarit & Delhommeau 2015
//! §2.4): sources on the interior waterplane lid S_L, slightly below z = 0,
//! with ∂φ/∂n = 0 imposed on its lower (interior) side, so that the interior
//! problem no longer has the free-surface eigen-solutions that cause the
//! irregular frequencies. The lid carries no pressure force.
//!
//! One dense complex LU (faer, partial pivoting, rayon-parallel) per parity
//! and frequency serves all right-hand sides (6 radiation + all headings).

use std::f64::consts::PI;

use faer::Mat;
use faer::linalg::solvers::Solve;
use moorsim_core::{Error, Result};
use num_complex::Complex64;
use rayon::prelude::*;

use crate::body::BemBody;
use crate::green::deep;
use crate::rankine::{dot, norm, sub};

type C = Complex64;
const ZERO: C = C::new(0.0, 0.0);

/// The free-surface condition solved for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FreeSurface {
    /// ω → 0: G = 1/r + 1/r'.
    ZeroFrequency,
    /// ω → ∞: G = 1/r − 1/r'.
    InfiniteFrequency,
    /// Deep water at wave number K = ω²/g.
    Deep {
        omega_rad_s: f64,
        wave_number_rad_m: f64,
    },
    /// Water of depth h (bed z = −h) at K = ω²/g ([`crate::green::finite`]):
    /// G = 1/r + 1/r′ + 1/r₂ + G_w, the bed image 1/r₂ integrated like the
    /// other Rankine terms.
    Finite {
        omega_rad_s: f64,
        /// K = ω²/g (not the wave number k₀ of the incident wave), rad/m.
        wave_number_rad_m: f64,
        depth_m: f64,
    },
    /// ω → 0 in water of depth h: ∂φ/∂z = 0 on z = 0 and on the bed,
    /// G = 1/r + 1/r′ + 1/r₂ + the rest of the image series
    /// ([`crate::green::finite::limit_part`], regularised: the n = 0 mode is
    /// −(2/h) ln(R/4h) − 2γ/h, see `analysis::limit_added_mass`).
    FiniteDepthZeroFrequency { depth_m: f64 },
    /// ω → ∞ in water of depth h: φ = 0 on z = 0, ∂φ/∂z = 0 on the bed,
    /// G = 1/r − 1/r′ + 1/r₂ + the rest of the image series.
    FiniteDepthInfiniteFrequency { depth_m: f64 },
}

impl FreeSurface {
    /// The depth of the bed in finite depth.
    pub fn depth_m(self) -> Option<f64> {
        match self {
            FreeSurface::Finite { depth_m, .. }
            | FreeSurface::FiniteDepthZeroFrequency { depth_m }
            | FreeSurface::FiniteDepthInfiniteFrequency { depth_m } => Some(depth_m),
            _ => None,
        }
    }

    /// Sign of the free-surface image 1/r′: −1 where φ = 0 on z = 0 (ω → ∞).
    fn image_sign(self) -> f64 {
        match self {
            FreeSurface::InfiniteFrequency | FreeSurface::FiniteDepthInfiniteFrequency { .. } => -1.0,
            _ => 1.0,
        }
    }
}

/// Numerical settings.
#[derive(Debug, Clone, Copy)]
pub struct SolverSettings {
    /// Rankine parts: exact integration when the distance is below
    /// `exact_ratio` × panel radius, 2×2 Gauss below `near_field_ratio` ×
    /// radius, the centroid (one-point) rule beyond.
    pub near_field_ratio: f64,
    /// See `near_field_ratio` (≤ it).
    pub exact_ratio: f64,
    /// Systems with at least this many unknowns (per parity) are solved by
    /// block GMRES ([`crate::iterative`], relative residual 1e-9), smaller
    /// ones (and any that GMRES does not converge) by the dense LU.
    pub iterative_min_unknowns: usize,
    /// Compute the fluid velocity on the body (needed for near-field drift).
    pub velocities: bool,
    /// Quadrature points of the wave part on panels whose image is within
    /// `near_field_ratio` radii of the collocation point: 1 (centroid) or 4 (2×2 Gauss).
    pub wave_quadrature_points: usize,
    /// Use the potential averaged over each panel (2×2 Gauss on the exact
    /// Rankine integrals of near panels) in the force integrals instead of the
    /// centroid value.
    pub panel_averaged_potential: bool,
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            near_field_ratio: 8.0,
            exact_ratio: 4.0,
            iterative_min_unknowns: 512,
            velocities: true,
            wave_quadrature_points: 4,
            panel_averaged_potential: true,
        }
    }
}

/// Assembled influence matrices of one frequency, per parity.
pub struct Influence {
    /// (1/2 or −1/2 on the diagonal) + normal-derivative matrix, per parity.
    pub normal: Vec<Mat<C>>,
    /// Potential matrix, per parity.
    pub potential: Vec<Mat<C>>,
    /// Gradient matrices (x, y, z), per parity, if requested.
    pub gradient: Option<Vec<[Mat<C>; 3]>>,
    /// From [`SolverSettings::iterative_min_unknowns`].
    pub iterative_min_unknowns: usize,
}

/// Kernel of one source panel at one field point: (−1/4π)∫∫G dS split into
/// its Rankine (real) and wave parts, and its gradient.
#[inline]
fn kernel(
    x: [f64; 3],
    self_panel: bool,
    p: &crate::rankine::FlatPanel,
    gauss: &[([f64; 3], f64); 4],
    fs: FreeSurface,
    settings: &SolverSettings,
    precomputed_wave: Option<&deep::WavePart>,
) -> (f64, C, [C; 3]) {
    let c = p.centroid;
    let near = settings.near_field_ratio * p.radius;
    let exact = settings.exact_ratio * p.radius;
    // direct 1/r
    let r = norm(sub(x, c));
    let (phi_r, g_r) = rankine_tiered(p, gauss, x, r, self_panel, exact, near);
    // image 1/r' (field point reflected in z = 0)
    let xi = [x[0], x[1], -x[2]];
    let ri = norm(sub(xi, c));
    let (phi_i, mut g_i) = rankine_tiered(p, gauss, xi, ri, false, exact, near);
    let wave_points = settings.wave_quadrature_points;
    g_i[2] = -g_i[2];
    let sign = fs.image_sign();
    let f = -1.0 / (4.0 * PI);
    // bed image 1/r₂ (field point reflected in z = −h)
    let (phi_b, g_b) = match fs.depth_m() {
        Some(h) => {
            let xb = [x[0], x[1], -2.0 * h - x[2]];
            let rb = norm(sub(xb, c));
            let (pb, mut gb) = rankine_tiered(p, gauss, xb, rb, false, exact, near);
            gb[2] = -gb[2];
            (pb, gb)
        }
        None => (0.0, [0.0; 3]),
    };
    let phi_rankine = f * (phi_r + sign * phi_i + phi_b);
    let mut phi = ZERO;
    let mut grad = [
        C::new(f * (g_r[0] + sign * g_i[0] + g_b[0]), 0.0),
        C::new(f * (g_r[1] + sign * g_i[1] + g_b[1]), 0.0),
        C::new(f * (g_r[2] + sign * g_i[2] + g_b[2]), 0.0),
    ];
    if let FreeSurface::Deep {
        wave_number_rad_m, ..
    } = fs
    {
        let mut add = |q: [f64; 3], weight: f64| {
            let dq = sub(x, q);
            let rh = (dq[0] * dq[0] + dq[1] * dq[1]).sqrt();
            let v = x[2] + q[2];
            let w = match precomputed_wave {
                Some(w) => *w,
                None => deep::wave_part(wave_number_rad_m, rh, v),
            };
            let s = f * weight;
            phi += w.g * s;
            if rh > 0.0 {
                grad[0] += w.dg_dr * (s * dq[0] / rh);
                grad[1] += w.dg_dr * (s * dq[1] / rh);
            }
            grad[2] += w.dg_dv * s;
        };
        if wave_points > 1 && ri < near {
            for &(q, w) in gauss {
                add(q, w);
            }
        } else {
            add(c, p.area);
        }
    }
    if let FreeSurface::Finite {
        wave_number_rad_m,
        depth_m,
        ..
    } = fs
    {
        let mut add = |q: [f64; 3], weight: f64| {
            let dq = sub(x, q);
            let rh = (dq[0] * dq[0] + dq[1] * dq[1]).sqrt();
            let w = crate::green::finite::wave_part(wave_number_rad_m, depth_m, rh, x[2], q[2]);
            let s = f * weight;
            phi += w.g * s;
            if rh > 0.0 {
                grad[0] += w.dg_dr * (s * dq[0] / rh);
                grad[1] += w.dg_dr * (s * dq[1] / rh);
            }
            grad[2] += w.dg_dz * s;
        };
        if wave_points > 1
            && (ri < near || phi_b != 0.0 && norm(sub([x[0], x[1], -2.0 * depth_m - x[2]], c)) < near)
        {
            for &(q, w) in gauss {
                add(q, w);
            }
        } else {
            add(c, p.area);
        }
    }
    let limit = match fs {
        FreeSurface::FiniteDepthZeroFrequency { depth_m } => {
            Some((crate::green::finite::DepthLimit::ZeroFrequency, depth_m))
        }
        FreeSurface::FiniteDepthInfiniteFrequency { depth_m } => {
            Some((crate::green::finite::DepthLimit::InfiniteFrequency, depth_m))
        }
        _ => None,
    };
    if let Some((which, depth_m)) = limit {
        // the rest of the image series between bed and surface (real)
        let mut add = |q: [f64; 3], weight: f64| {
            let dq = sub(x, q);
            let rh = (dq[0] * dq[0] + dq[1] * dq[1]).sqrt();
            let w = crate::green::finite::limit_part(which, depth_m, rh, x[2], q[2]);
            let s = f * weight;
            phi += C::new(w[0] * s, 0.0);
            if rh > 0.0 {
                grad[0] += C::new(w[1] * s * dq[0] / rh, 0.0);
                grad[1] += C::new(w[1] * s * dq[1] / rh, 0.0);
            }
            grad[2] += C::new(w[2] * s, 0.0);
        };
        if wave_points > 1 && (ri < near || norm(sub([x[0], x[1], -2.0 * depth_m - x[2]], c)) < near) {
            for &(q, w) in gauss {
                add(q, w);
            }
        } else {
            add(c, p.area);
        }
    }
    (phi_rankine, phi, grad)
}

/// ∫∫ 1/|x − ξ| dS over panel `p` and its gradient with respect to x, at
/// distance `r` from the centroid: exact (Hess–Smith/Newman) below `exact`,
/// the 2×2 Gauss rule `gauss` below `near`, the centroid rule beyond.
#[inline]
fn rankine_tiered(
    p: &crate::rankine::FlatPanel,
    gauss: &[([f64; 3], f64); 4],
    x: [f64; 3],
    r: f64,
    on_panel: bool,
    exact: f64,
    near: f64,
) -> (f64, [f64; 3]) {
    if on_panel || r < exact {
        p.source_integral(x, on_panel)
    } else if r < near {
        let mut phi = 0.0;
        let mut g = [0.0; 3];
        for &(q, w) in gauss {
            let d = sub(x, q);
            let inv = 1.0 / norm(d);
            let s = w * inv;
            phi += s;
            let s3 = s * inv * inv;
            g[0] -= s3 * d[0];
            g[1] -= s3 * d[1];
            g[2] -= s3 * d[2];
        }
        (phi, g)
    } else {
        let d = sub(x, p.centroid);
        let a = p.area;
        let inv = 1.0 / r;
        let s3 = a * inv * inv * inv;
        (a * inv, [-s3 * d[0], -s3 * d[1], -s3 * d[2]])
    }
}

/// The Rankine part −(1/4π)∫∫(1/r ± 1/r') dS of source panel `src` (Gauss
/// points `src_gauss`) averaged over the collocation panel with Gauss points
/// `gauss` (tiered as in [`rankine_tiered`]).
fn rankine_average(
    gauss: &[([f64; 3], f64); 4],
    src: &crate::rankine::FlatPanel,
    src_gauss: &[([f64; 3], f64); 4],
    fs: FreeSurface,
    settings: &SolverSettings,
) -> f64 {
    let sign = fs.image_sign();
    let near = settings.near_field_ratio * src.radius;
    let exact = settings.exact_ratio * src.radius;
    let mut mean = 0.0;
    let mut area = 0.0;
    for &(q, w) in gauss {
        let r = norm(sub(q, src.centroid));
        let d = rankine_tiered(src, src_gauss, q, r, false, exact, near).0;
        let qi = [q[0], q[1], -q[2]];
        let ri = norm(sub(qi, src.centroid));
        let i = rankine_tiered(src, src_gauss, qi, ri, false, exact, near).0;
        let b = match fs.depth_m() {
            Some(h) => {
                let qb = [q[0], q[1], -2.0 * h - q[2]];
                let rb = norm(sub(qb, src.centroid));
                rankine_tiered(src, src_gauss, qb, rb, false, exact, near).0
            }
            None => 0.0,
        };
        mean += w * (d + sign * i + b);
        area += w;
    }
    -mean / area.max(1e-300) / (4.0 * PI)
}

/// 2×2 Gauss points of a flat panel (bilinear map of its vertices; a triangle
/// is the degenerate quadrilateral), weights scaled to sum to the panel area.
fn gauss_points_2x2(p: &crate::rankine::FlatPanel) -> [([f64; 3], f64); 4] {
    let v = p.vertices;
    let g = 0.5 / 3f64.sqrt();
    let mut out = [([0.0; 3], 0.0); 4];
    let mut sum = 0.0;
    for (k, (s, t)) in [
        (0.5 - g, 0.5 - g),
        (0.5 + g, 0.5 - g),
        (0.5 + g, 0.5 + g),
        (0.5 - g, 0.5 + g),
    ]
    .into_iter()
    .enumerate()
    {
        let pt: [f64; 3] = std::array::from_fn(|i| {
            (1.0 - s) * (1.0 - t) * v[0][i]
                + s * (1.0 - t) * v[1][i]
                + s * t * v[2][i]
                + (1.0 - s) * t * v[3][i]
        });
        let ds: [f64; 3] = std::array::from_fn(|i| (1.0 - t) * (v[1][i] - v[0][i]) + t * (v[2][i] - v[3][i]));
        let dt: [f64; 3] = std::array::from_fn(|i| (1.0 - s) * (v[3][i] - v[0][i]) + s * (v[2][i] - v[1][i]));
        let j = norm(crate::rankine::cross(ds, dt));
        out[k] = (pt, j);
        sum += j;
    }
    for o in out.iter_mut() {
        o.1 *= p.area / sum.max(1e-300);
    }
    out
}

/// Assemble the influence matrices of `body` for the free-surface condition `fs`.
pub fn assemble(body: &BemBody, fs: FreeSurface, settings: &SolverSettings) -> Influence {
    let ne = body.n_elements();
    let np = body.n_parities();
    let nimg = body.images.len();
    let want_grad = settings.velocities;
    let gauss: Vec<[([f64; 3], f64); 4]> = body.elements.iter().map(|e| gauss_points_2x2(&e.flat)).collect();
    // One parallel task per stored source element e: column e of every matrix,
    // laid out in `data` as [e][parity p][matrix k][collocation row i] with the
    // matrices k = normal, potential (, ∂/∂x, ∂/∂y, ∂/∂z).
    // Reciprocity (no symmetry planes): with the one-point rule in both
    // directions, G_w(x_i; c_j) = G_w(x_j; c_i) depends only on the horizontal
    // distance and z_i + z_j, so it is evaluated once per unordered pair
    // (row i holds the pairs j > i; NaN marks pairs that need the 2×2 rule).
    let far_wave: Option<Vec<Vec<deep::WavePart>>> = match fs {
        FreeSurface::Deep {
            wave_number_rad_m, ..
        } if nimg == 1 => Some(
            (0..ne)
                .into_par_iter()
                .map(|i| {
                    crate::iterative::clear_upper_simd_state();
                    let a = &body.elements[i].flat;
                    (i + 1..ne)
                        .map(|j| {
                            let b = &body.elements[j].flat;
                            let d = sub(a.centroid, b.centroid);
                            let rh = (d[0] * d[0] + d[1] * d[1]).sqrt();
                            let v = a.centroid[2] + b.centroid[2];
                            let ri = (rh * rh + v * v).sqrt();
                            let one_point = settings.wave_quadrature_points <= 1
                                || ri >= settings.near_field_ratio * a.radius.max(b.radius);
                            if one_point {
                                deep::wave_part(wave_number_rad_m, rh, v)
                            } else {
                                let nan = C::new(f64::NAN, 0.0);
                                deep::WavePart {
                                    g: nan,
                                    dg_dr: nan,
                                    dg_dv: nan,
                                }
                            }
                        })
                        .collect()
                })
                .collect(),
        ),
        _ => None,
    };
    let nmat = if want_grad { 5 } else { 2 };
    let stride = np * nmat * ne;
    let mut data = vec![ZERO; ne * stride];
    data.par_chunks_mut(stride).enumerate().for_each(|(e, col)| {
        crate::iterative::clear_upper_simd_state();
        for i in 0..ne {
            let pi = &body.elements[i].flat;
            let x = pi.centroid;
            let n = pi.normal;
            for m in 0..nimg {
                let j = body.full_index(m, e);
                let src = &body.elements[j].flat;
                let is_self = m == 0 && e == i;
                let pre = far_wave.as_ref().and_then(|w| {
                    let (a, b) = match i.cmp(&e) {
                        std::cmp::Ordering::Less => (i, e),
                        std::cmp::Ordering::Greater => (e, i),
                        std::cmp::Ordering::Equal => return None,
                    };
                    let v = &w[a][b - a - 1];
                    v.g.re.is_finite().then_some(v)
                });
                let (mut rankine, wave, g) = kernel(x, is_self, src, &gauss[j], fs, settings, pre);
                if settings.panel_averaged_potential {
                    // Rankine potential averaged over the collocation panel (2×2 Gauss)
                    // instead of its centroid value, for near source panels.
                    let r = norm(sub(x, src.centroid));
                    if r < settings.near_field_ratio * src.radius.max(pi.radius) {
                        rankine = rankine_average(&gauss[i], src, &gauss[j], fs, settings);
                    }
                }
                let phi = wave + rankine;
                let dn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
                for p in 0..np {
                    let s = body.parity_sign(p, m);
                    let base = p * nmat * ne + i;
                    col[base] += dn * s;
                    col[base + ne] += phi * s;
                    if want_grad {
                        for k in 0..3 {
                            col[base + (2 + k) * ne] += g[k] * s;
                        }
                    }
                }
            }
            if i == e {
                // jump term: +1/2 on body rows (fluid side), −1/2 on lid rows (interior side)
                let half = if i < body.n_body { 0.5 } else { -0.5 };
                for p in 0..np {
                    col[p * nmat * ne + i] += half;
                }
            }
        }
    });
    drop(far_wave);
    // gather each matrix, columns in parallel
    let take = |p: usize, k: usize| {
        let off = (p * nmat + k) * ne;
        let mut m = Mat::<C>::zeros(ne, ne);
        m.par_col_chunks_mut(1).enumerate().for_each(|(e, mut col)| {
            let src = &data[e * stride + off..e * stride + off + ne];
            for (i, v) in src.iter().enumerate() {
                col[(i, 0)] = *v;
            }
        });
        m
    };
    let normal = (0..np).map(|p| take(p, 0)).collect();
    let potential = (0..np).map(|p| take(p, 1)).collect();
    let gradient = want_grad.then(|| (0..np).map(|p| std::array::from_fn(|k| take(p, 2 + k))).collect());
    Influence {
        normal,
        potential,
        gradient,
        iterative_min_unknowns: settings.iterative_min_unknowns,
    }
}

/// The potential at arbitrary field points `points_m` (e.g. on the
/// waterline) of the source solutions `sigma` (per problem, per full element):
/// φ(x) = Σ_J σ_J · (−1/4π)∫∫_J G(x; ξ) dS with the same tiered quadrature as
/// the assembly. Returns [problem][point].
pub fn potential_at_points(
    body: &BemBody,
    fs: FreeSurface,
    settings: &SolverSettings,
    points_m: &[[f64; 3]],
    sigma: &[Vec<C>],
) -> Vec<Vec<C>> {
    let gauss: Vec<[([f64; 3], f64); 4]> = body.elements.iter().map(|e| gauss_points_2x2(&e.flat)).collect();
    let rows: Vec<Vec<C>> = points_m
        .par_iter()
        .map(|&x| {
            body.elements
                .iter()
                .zip(&gauss)
                .map(|(el, g)| {
                    let (rankine, wave, _) = kernel(x, false, &el.flat, g, fs, settings, None);
                    wave + rankine
                })
                .collect()
        })
        .collect();
    sigma
        .iter()
        .map(|s| {
            rows.iter()
                .map(|row| row.iter().zip(s).map(|(k, v)| k * v).sum())
                .collect()
        })
        .collect()
}

/// The solution of several boundary-value problems on the full surface.
#[derive(Debug, Clone)]
pub struct FieldSolution {
    /// Source strength per full element (body and lid), per problem.
    pub sigma: Vec<Vec<C>>,
    /// Potential at the full elements' collocation points, per problem.
    pub potential: Vec<Vec<C>>,
    /// Fluid velocity (disturbance part) at the collocation points, per problem.
    pub velocity: Option<Vec<Vec<[C; 3]>>>,
}

/// Solve for the right-hand sides `rhs[k][J]` (normal velocity at full body
/// element J; lid rows are set to 0 internally). One LU per parity.
pub fn solve(body: &BemBody, inf: &Influence, rhs: &[Vec<C>]) -> Result<FieldSolution> {
    let ne = body.n_elements();
    let nimg = body.images.len();
    let nf = ne * nimg;
    let nr = rhs.len();
    for r in rhs {
        if r.len() != nf {
            return Err(Error::invalid(
                "rhs",
                format!("expected {nf} values, got {}", r.len()),
            ));
        }
    }
    let mut sigma = vec![vec![ZERO; nf]; nr];
    let mut potential = vec![vec![ZERO; nf]; nr];
    let mut velocity = inf.gradient.as_ref().map(|_| vec![vec![[ZERO; 3]; nf]; nr]);
    for p in 0..body.n_parities() {
        // parity component of the right-hand sides
        let b = Mat::from_fn(ne, nr, |e, k| {
            if e >= body.n_body {
                return ZERO;
            }
            let mut s = ZERO;
            for m in 0..nimg {
                s += rhs[k][body.full_index(m, e)] * body.parity_sign(p, m);
            }
            s / nimg as f64
        });
        let x = {
            let it = (ne >= inf.iterative_min_unknowns)
                .then(|| crate::iterative::gmres_block(&inf.normal[p], &b, 1e-9, 60, 300))
                .filter(|r| r.converged);
            match it {
                Some(r) => r.x,
                None => crate::iterative::faer_sequential(|| inf.normal[p].partial_piv_lu().solve(&b)),
            }
        };
        if !x
            .col_iter()
            .all(|c| c.iter().all(|v| v.re.is_finite() && v.im.is_finite()))
        {
            return Err(Error::invalid("bem", "the boundary-integral system is singular"));
        }
        let phi = crate::iterative::par_matmul(&inf.potential[p], &x);
        let grad = inf.gradient.as_ref().map(|g| {
            let mut out: [Mat<C>; 3] = std::array::from_fn(|k| crate::iterative::par_matmul(&g[p][k], &x));
            for (e, el) in body.elements.iter().enumerate().take(body.n_body) {
                let n = el.flat.normal;
                for k in 0..nr {
                    let half = x[(e, k)] * 0.5;
                    for c in 0..3 {
                        out[c][(e, k)] += half * n[c];
                    }
                }
            }
            out
        });
        for m in 0..nimg {
            let s = body.parity_sign(p, m);
            let img = body.images[m];
            for e in 0..ne {
                let j = body.full_index(m, e);
                for k in 0..nr {
                    sigma[k][j] += x[(e, k)] * s;
                    potential[k][j] += phi[(e, k)] * s;
                    if let (Some(v), Some(g)) = (velocity.as_mut(), grad.as_ref()) {
                        let q = &mut v[k][j];
                        q[0] += g[0][(e, k)] * (s * img[0]);
                        q[1] += g[1][(e, k)] * (s * img[1]);
                        q[2] += g[2][(e, k)] * s;
                    }
                }
            }
        }
    }
    Ok(FieldSolution {
        sigma,
        potential,
        velocity,
    })
}

/// The incident-wave potential φ_I per unit amplitude and its gradient in deep
/// water for waves travelling towards `beta_rad` (ARCHITECTURE.md):
/// φ_I = (i g/ω) e^{Kz} e^{−iK(x cos β + y sin β)}, so that the elevation at
/// the origin is Re{e^{iωt}}.
pub fn incident_deep(omega: f64, k: f64, g: f64, beta_rad: f64, x: [f64; 3]) -> (C, [C; 3]) {
    let (sb, cb) = beta_rad.sin_cos();
    let phase = -k * (x[0] * cb + x[1] * sb);
    let phi = C::new(0.0, g / omega) * (k * x[2]).exp() * C::from_polar(1.0, phase);
    let grad = [phi * C::new(0.0, -k * cb), phi * C::new(0.0, -k * sb), phi * k];
    (phi, grad)
}

/// The incident-wave potential per unit amplitude and its gradient in water
/// of depth h (wave number k₀, k₀ tanh k₀h = ω²/g; Airy wave, e.g. Newman
/// 1977 §6.2): φ_I = (i g/ω) cosh k₀(z+h)/cosh k₀h · e^{−ik₀(x cos β + y sin β)}.
pub fn incident_finite(omega: f64, k0: f64, depth_m: f64, g: f64, beta_rad: f64, x: [f64; 3]) -> (C, [C; 3]) {
    let (sb, cb) = beta_rad.sin_cos();
    let h = depth_m;
    let z = x[2].clamp(-h, 0.0);
    let phase = -k0 * (x[0] * cb + x[1] * sb);
    // cosh k₀(z+h)/cosh k₀h and sinh/cosh without overflow
    let e2 = (-2.0 * k0 * (z + h)).exp();
    let eh = (-2.0 * k0 * h).exp();
    let ratio = (k0 * z).exp() * (1.0 + e2) / (1.0 + eh);
    let tanh_zh = (1.0 - e2) / (1.0 + e2);
    let phi = C::new(0.0, g / omega) * ratio * C::from_polar(1.0, phase);
    let grad = [
        phi * C::new(0.0, -k0 * cb),
        phi * C::new(0.0, -k0 * sb),
        phi * (k0 * tanh_zh),
    ];
    (phi, grad)
}

/// The vertical profile of the Kochin functions: e^{kζ} in deep water,
/// cosh k₀(ζ+h)/cosh k₀h in depth h.
pub fn kochin_profile(k: f64, depth_m: Option<f64>, zeta: f64) -> f64 {
    match depth_m {
        None => (k * zeta).exp(),
        Some(h) => {
            let z = zeta.clamp(-h, 0.0);
            (k * z).exp() * (1.0 + (-2.0 * k * (z + h)).exp()) / (1.0 + (-2.0 * k * h).exp())
        }
    }
}

/// The Kochin function of a source solution in deep water (`depth_m` None,
/// [`kochin_deep`]) or depth h (profile [`kochin_profile`], `k` = k₀).
pub fn kochin(body: &BemBody, sigma: &[C], k: f64, depth_m: Option<f64>, theta_rad: f64) -> C {
    let (st, ct) = theta_rad.sin_cos();
    let mut h = ZERO;
    for (el, s) in body.elements.iter().zip(sigma) {
        let c = el.flat.centroid;
        h += s
            * el.flat.area
            * kochin_profile(k, depth_m, c[2])
            * C::from_polar(1.0, k * (c[0] * ct + c[1] * st));
    }
    h
}

/// Kochin function H(θ) = Σ_J σ_J A_J e^{Kζ_J} e^{iK(ξ_J cos θ + η_J sin θ)} of a
/// source solution (deep water): the far field is
/// φ ~ (iK/2) √(2/(πKρ)) e^{iπ/4} e^{Kz} e^{−iKρ} H(θ).
pub fn kochin_deep(body: &BemBody, sigma: &[C], k: f64, theta_rad: f64) -> C {
    let (st, ct) = theta_rad.sin_cos();
    let mut h = ZERO;
    for (el, s) in body.elements.iter().zip(sigma) {
        let c = el.flat.centroid;
        h += s * el.flat.area * (k * c[2]).exp() * C::from_polar(1.0, k * (c[0] * ct + c[1] * st));
    }
    h
}

/// The matrix E (angles × full elements) with H(θ_t) = Σ_J E_tJ σ_J the
/// Kochin function of [`kochin_deep`], so that the Kochin functions of all
/// solutions are one matrix product.
pub fn kochin_matrix_deep(body: &BemBody, k: f64, angles_rad: &[f64]) -> Mat<C> {
    kochin_matrix(body, k, None, angles_rad)
}

/// [`kochin_matrix_deep`] with the profile of [`kochin_profile`].
pub fn kochin_matrix(body: &BemBody, k: f64, depth_m: Option<f64>, angles_rad: &[f64]) -> Mat<C> {
    let nf = body.elements.len();
    let amp: Vec<f64> = body
        .elements
        .iter()
        .map(|el| el.flat.area * kochin_profile(k, depth_m, el.flat.centroid[2]))
        .collect();
    let trig: Vec<(f64, f64)> = angles_rad.iter().map(|t| t.sin_cos()).collect();
    let columns: Vec<Vec<C>> = body
        .elements
        .par_iter()
        .zip(amp.par_iter())
        .map(|(el, &a)| {
            let c = el.flat.centroid;
            trig.iter()
                .map(|&(st, ct)| C::from_polar(a, k * (c[0] * ct + c[1] * st)))
                .collect()
        })
        .collect();
    Mat::from_fn(angles_rad.len(), nf, |t, j| columns[j][t])
}

/// dH/dθ of [`kochin_deep`]: the matrix E′ with H′(θ_t) = Σ_J E′_tJ σ_J,
/// E′_tJ = E_tJ · iK(−ξ_J sin θ_t + η_J cos θ_t).
pub fn kochin_derivative_matrix_deep(body: &BemBody, k: f64, angles_rad: &[f64], e: &Mat<C>) -> Mat<C> {
    let trig: Vec<(f64, f64)> = angles_rad.iter().map(|t| t.sin_cos()).collect();
    Mat::from_fn(angles_rad.len(), body.elements.len(), |t, j| {
        let c = body.elements[j].flat.centroid;
        let (st, ct) = trig[t];
        e[(t, j)] * C::new(0.0, k * (-c[0] * st + c[1] * ct))
    })
}

/// dH/dθ of [`kochin_deep`] at one angle.
pub fn kochin_derivative_deep(body: &BemBody, sigma: &[C], k: f64, theta_rad: f64) -> C {
    let (st, ct) = theta_rad.sin_cos();
    let mut h = ZERO;
    for (el, s) in body.elements.iter().zip(sigma) {
        let c = el.flat.centroid;
        h += s
            * el.flat.area
            * (k * c[2]).exp()
            * C::from_polar(1.0, k * (c[0] * ct + c[1] * st))
            * C::new(0.0, k * (-c[0] * st + c[1] * ct));
    }
    h
}

/// dH/dθ of [`kochin`] (profile [`kochin_profile`]; deep water for `depth_m`
/// None) at one angle.
pub fn kochin_derivative(body: &BemBody, sigma: &[C], k: f64, depth_m: Option<f64>, theta_rad: f64) -> C {
    let (st, ct) = theta_rad.sin_cos();
    let mut h = ZERO;
    for (el, s) in body.elements.iter().zip(sigma) {
        let c = el.flat.centroid;
        h += s
            * el.flat.area
            * kochin_profile(k, depth_m, c[2])
            * C::from_polar(1.0, k * (c[0] * ct + c[1] * st))
            * C::new(0.0, k * (-c[0] * st + c[1] * ct));
    }
    h
}

/// Dot product helper for callers.
pub fn dot3(a: [f64; 3], b: [f64; 3]) -> f64 {
    dot(a, b)
}
