//! The free-surface forcing of the double-body basis flow in the O(τ)
//! problem (Wichers 1988 Appendix A.9/A.25; Newman 1978 §3; Nossen, Grue &
//! Palm 1991): with the steady flow −Ux + φ̄ (φ̄ the rigid-wall flow of
//! [`super::double_body`]) and e^{iω_e t}, the O(U) free-surface condition is
//!
//! ```text
//! gφ_z − ω_e²φ = 2iω_eUφₓ − 2iω_e∇φ̄·∇φ + iω_eφ̄_zzφ   on z = 0
//! ```
//!
//! (our derivation: ζ = −(φ_t + W·∇φ)/g and ζ_t + ∇_h·(W_hζ) = φ_z with
//! ∇_h·W_h = −φ̄_zz, to O(U); docs/theory/bem.md §7). G₀ + τG₁ satisfies the
//! uniform-stream part; the two double-body terms are a known forcing f of
//! the zero-order potential φ₀ (the total one, incident included, for the
//! diffraction). Green's theorem with G₀ (G₀_ζ = KG₀ on ζ = 0, ∇²G₀ = −4πδ)
//! over the fluid gives the free-surface part (1/(4πg))∫∫_{z=0}G₀f dS; per unit
//! τ (U/g = τ/ω_e) and per unit speed of φ̄ it is
//!
//! ```text
//! φ_F = −(1/4π)∫∫_{z=0} s G₀ dS,   s = 2i∇_hφ̄·∇_hφ₀ − iφ̄_zzφ₀,
//! ```
//!
//! a source sheet of density s on the free surface, the same sign as the
//! hull's (φ = −(1/4π)∫σG). Check of the sign: a sheet of density s on z = 0
//! has φ_z − Kφ = −s there (the jump of its normal derivative, doubled by its
//! image), so gφ_z − ω_e²φ = −gs·τ = ω_eU(−2i∇φ̄·∇φ₀ + iφ̄_zzφ₀), the forcing.
//! The sheet is discretised with constant panels on a polar mesh from the
//! waterline to R_F ([`FreeSurfaceMesh`]): s at the panel centroids (the
//! fields of the hull sources and of φ̄ there), the sheet's field by the
//! solver's panel integrals of G₀ (the exact Rankine integrals near, as the
//! lid panels'); the three operators (hull → sheet for φ₀ and for φ̄, sheet →
//! points) applied to the known densities by compressed products at the
//! field tolerance when the settings compress (dd18s; docs/performance.md).
//! On a hull with planes of symmetry the sheet is stored on their positive
//! side and the rest are its mirror images S_m: G₀(x, S_mξ) = G₀(S_mx, ξ), so
//! the fields at S_mξ are those at ξ of the mirrored hull densities and the
//! whole sheet's field at x is Σ_m S_m F_m(S_mx) (dd19s; any density, no
//! parity of the problems used).
//! The free-surface panels are field points only: no new
//! unknowns, the influence matrix of the hull is reused; the sheet enters the
//! O(τ) right-hand side as −∂φ_F/∂n and the O(τ) potential as +φ_F. The
//! integrand decays like r⁻⁴ (∇φ̄ ~ r⁻³, φ₀ and G₀ ~ r^{−1/2}), so the tail
//! beyond R_F is O(R_F⁻²).

use num_complex::Complex64 as C;
use rayon::prelude::*;

use moorsim_core::{Error, Result};

use super::double_body::{DoubleBodyFlow, pair_field_on_free_surface};
use crate::body::{BemBody, BemPanel};
use crate::hmatrix::{ClusterTree, compressed_product};
use crate::rankine::FlatPanel;
use crate::solver::{
    FreeSurface, SolverSettings, field_at_points, field_at_points_compressed, incident_deep,
};

/// The free-surface mesh of the forcing: polar about the waterline's centre,
/// from the waterline to the circle R_F, rings graded from the waterline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeSurfaceMesh {
    /// R_F over the largest waterline radius (the tail beyond R_F is
    /// O((r_wl/R_F)²) of the integral).
    pub outer_radius_over_waterline: f64,
    /// The largest panel size (radial and along the outer circle) is the
    /// encounter wavelength 2πg/ω_e² over this.
    pub panels_per_wavelength: f64,
    /// The first ring's width over the mean waterline segment length.
    pub first_ring_over_segment: f64,
    /// Ratio of successive ring widths (≥ 1).
    pub growth: f64,
    /// The panels' arc on a ring at distance d = r − r_wl beyond the largest
    /// waterline radius r_wl also allowed up to h·d/r_wl (h =
    /// λ_e/`panels_per_wavelength`): far from the hull the zero-order waves,
    /// G₀ to a hull point and the steady dipole field vary round the circle
    /// by the phase K x_h·r̂ of a hull point x_h (|x_h| ≤ r_wl), which an
    /// angular step h/r_wl resolves as the rings' width h does radially, and
    /// by the geometry of a hull at distance ≥ d, which an arc ≤ (h/r_wl)·d
    /// resolves finely; so the count round stops growing with r
    /// (docs/theory/bem.md §7; dd18s). Off: every ring's arc at most
    /// max(ring width, mean waterline segment) (dd17l).
    pub angular_step_by_waterline: bool,
}

impl Default for FreeSurfaceMesh {
    fn default() -> Self {
        FreeSurfaceMesh {
            outer_radius_over_waterline: 8.0,
            panels_per_wavelength: 8.0,
            first_ring_over_segment: 0.5,
            growth: 1.25,
            angular_step_by_waterline: true,
        }
    }
}

impl FreeSurfaceMesh {
    fn check(&self) -> Result<()> {
        let ok = self.outer_radius_over_waterline > 1.0
            && self.panels_per_wavelength > 0.0
            && self.first_ring_over_segment > 0.0
            && self.growth >= 1.0
            && [
                self.outer_radius_over_waterline,
                self.panels_per_wavelength,
                self.first_ring_over_segment,
                self.growth,
            ]
            .iter()
            .all(|v| v.is_finite());
        if ok {
            Ok(())
        } else {
            Err(Error::invalid(
                "free-surface mesh",
                format!(
                    "need R_F/r_wl > 1, positive panels per wavelength and first ring, growth ≥ 1; got {self:?}"
                ),
            ))
        }
    }
}

/// The source sheet of the forcing: its stored panels (the part of the sheet
/// on the positive side of the hull's planes of symmetry, all of it for a
/// hull without), the images that make up the rest, and the densities per
/// problem (6 radiation per unit velocity, then the diffraction), per unit τ,
/// on every image of every stored panel (image-major, as [`BemBody`]'s full
/// index: `density[p][m · n + k]` is s at image m of stored panel k).
#[derive(Debug, Clone)]
pub(crate) struct FreeSurfaceForcing {
    sheet: BemBody,
    images: Vec<[f64; 2]>,
    density: Vec<Vec<C>>,
}

/// The wave of the diffraction problem: ω₀, k, g, β (rad).
#[derive(Debug, Clone, Copy)]
pub(crate) struct IncidentWave {
    pub omega_rad_s: f64,
    pub wave_number_rad_m: f64,
    pub g_m_s2: f64,
    pub beta_rad: f64,
}

impl FreeSurfaceForcing {
    /// φ_F and ∇φ_F at `points` (off the sheet), per problem, per unit τ.
    /// By the images (dd19s): with S_m the mirror of image m, the full sheet's
    /// field at x is Σ_m S_m F_m(S_m x), F_m the stored panels' field with the
    /// densities of image m (G₀(x, S_m ξ) = G₀(S_m x, ξ)); the stored panels
    /// are evaluated once at `points` and their mirrors (none new when the
    /// points are symmetric, as the hull's centroids and Gauss points are).
    pub(crate) fn field_at(
        &self,
        fs: FreeSurface,
        settings: &SolverSettings,
        points: &[[f64; 3]],
    ) -> Vec<Vec<(C, [C; 3])>> {
        let n = self.sheet.elements.len();
        let (all, at) = with_mirrors(points, &self.images);
        let per_image: Vec<Vec<C>> = self
            .density
            .iter()
            .flat_map(|d| d.chunks(n.max(1)).map(<[C]>::to_vec))
            .collect();
        let f = sheet_field(&self.sheet, fs, settings, &all, &per_image);
        let ni = self.images.len();
        (0..self.density.len())
            .map(|p| {
                (0..points.len())
                    .map(|i| {
                        let mut v = (C::new(0.0, 0.0), [C::new(0.0, 0.0); 3]);
                        for (m, s) in self.images.iter().enumerate() {
                            let (phi, grad) = f[p * ni + m][at[m][i]];
                            v.0 += phi;
                            for c in 0..3 {
                                v.1[c] += grad[c] * mirror_sign(*s, c);
                            }
                        }
                        v
                    })
                    .collect()
            })
            .collect()
    }
}

/// The sign of component `c` (x, y, z) under the mirror with signs `s` (sx, sy).
fn mirror_sign(s: [f64; 2], c: usize) -> f64 {
    if c < 2 { s[c] } else { 1.0 }
}

/// The point `x` under the mirror with signs `s`.
fn mirrored(s: [f64; 2], x: [f64; 3]) -> [f64; 3] {
    [s[0] * x[0], s[1] * x[1], x[2]]
}

/// `points` followed by those of their mirror images by `images` that are
/// not among them (matched to 1e-9 of the points' extent), and per image m
/// the index of S_m x in that list for every point x.
fn with_mirrors(points: &[[f64; 3]], images: &[[f64; 2]]) -> (Vec<[f64; 3]>, Vec<Vec<usize>>) {
    let extent = points
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1.0);
    let quantum = 1e-9 * extent;
    let key = |x: [f64; 3]| x.map(|v| (v / quantum).round() as i64);
    let mut all = points.to_vec();
    let mut index: std::collections::HashMap<[i64; 3], usize> =
        points.iter().enumerate().map(|(i, &x)| (key(x), i)).collect();
    let at = images
        .iter()
        .map(|&s| {
            (0..points.len())
                .map(|i| {
                    let y = mirrored(s, points[i]);
                    *index.entry(key(y)).or_insert_with(|| {
                        all.push(y);
                        all.len() - 1
                    })
                })
                .collect()
        })
        .collect();
    (all, at)
}

/// The full index of element j's image under the mirror `g` (an image of
/// `body`): element e of image m goes to element e of image m·g.
fn mirror_permutation(body: &BemBody, g: [f64; 2]) -> Vec<usize> {
    let ne = body.n_elements();
    (0..body.elements.len())
        .map(|j| {
            let im = body.images[j / ne];
            let to = [im[0] * g[0], im[1] * g[1]];
            let m = body.images.iter().position(|&v| v == to).unwrap_or(j / ne);
            m * ne + j % ne
        })
        .collect()
}

/// The field of the sources `sigma` on `body` at `points` ([`field_at_points`]),
/// by the compressed product at the solver's field tolerance when
/// `settings.compression` is set, whatever the sizes (the sheet's two
/// directions are (sheet panels) × (hull panels) kernel evaluations dense; on
/// the 768-panel cylinder, whose sheet has 960, compressed and dense took the
/// same time within the spread, docs/performance.md), otherwise dense.
fn sheet_field(
    body: &BemBody,
    fs: FreeSurface,
    settings: &SolverSettings,
    points: &[[f64; 3]],
    sigma: &[Vec<C>],
) -> Vec<Vec<(C, [C; 3])>> {
    match &settings.compression {
        Some(c) => field_at_points_compressed(body, fs, settings, points, sigma, c),
        None => field_at_points(body, fs, settings, points, sigma),
    }
}

/// The forcing sheet of `body` with the zero-order densities `sigma0` (6
/// radiation, then the diffraction of `wave`) at the encounter frequency of
/// `fs` (module docs).
#[allow(clippy::too_many_arguments)]
pub(crate) fn free_surface_forcing(
    body: &BemBody,
    mesh: &FreeSurfaceMesh,
    flow: &DoubleBodyFlow,
    fs: FreeSurface,
    settings: &SolverSettings,
    k_e: f64,
    sigma0: &[Vec<C>],
    wave: IncidentWave,
) -> Result<FreeSurfaceForcing> {
    let images = sheet_images(body);
    forcing_on_images(body, mesh, flow, fs, settings, k_e, sigma0, wave, images)
}

/// [`free_surface_forcing`] with the sheet stored on the positive side of the
/// planes of `images` (the hull's or a subgroup of them, identity first).
#[allow(clippy::too_many_arguments)]
fn forcing_on_images(
    body: &BemBody,
    mesh: &FreeSurfaceMesh,
    flow: &DoubleBodyFlow,
    fs: FreeSurface,
    settings: &SolverSettings,
    k_e: f64,
    sigma0: &[Vec<C>],
    wave: IncidentWave,
    images: Vec<[f64; 2]>,
) -> Result<FreeSurfaceForcing> {
    mesh.check()?;
    let sheet = sheet_panels(body, mesh, k_e, &images)?;
    let points: Vec<[f64; 3]> = sheet.elements.iter().map(|e| e.flat.centroid).collect();
    // φ₀ at S_m ξ is the field at ξ of the hull densities mirrored by S_m
    // (σ₀ at the mirrored elements), its gradient mirrored back
    let perms: Vec<Vec<usize>> = images.iter().map(|&g| mirror_permutation(body, g)).collect();
    let mirrored_sigma: Vec<Vec<C>> = sigma0
        .iter()
        .flat_map(|s| perms.iter().map(move |perm| perm.iter().map(|&j| s[j]).collect()))
        .collect();
    let phi0 = sheet_field(body, fs, settings, &points, &mirrored_sigma);
    let steady = steady_field_on_sheet(body, flow, settings, &points, &images, &perms);
    let ni = images.len();
    let density = (0..sigma0.len())
        .map(|p| {
            images
                .iter()
                .enumerate()
                .flat_map(|(m, &g)| {
                    let (phi0, steady) = (&phi0[p * ni + m], &steady[m]);
                    points.iter().enumerate().map(move |(k, &xk)| {
                        let x = mirrored(g, xk);
                        let (phi, grad) = phi0[k];
                        let grad: [C; 3] = std::array::from_fn(|c| grad[c] * mirror_sign(g, c));
                        let (phi, grad) = if p == 6 {
                            let (pi, gi) = incident_deep(
                                wave.omega_rad_s,
                                wave.wave_number_rad_m,
                                wave.g_m_s2,
                                wave.beta_rad,
                                x,
                            );
                            (phi + pi, std::array::from_fn(|c| grad[c] + gi[c]))
                        } else {
                            (phi, grad)
                        };
                        let [bx, by, bzz] = steady[k];
                        let dot_h = grad[0] * bx + grad[1] * by;
                        C::new(0.0, 2.0) * dot_h - C::new(0.0, bzz) * phi
                    })
                })
                .collect()
        })
        .collect();
    Ok(FreeSurfaceForcing {
        sheet,
        images,
        density,
    })
}

/// The free-surface sheet of the m-terms in their weak form (dd20t; a study:
/// `solve::MTerms::Weak`). The m-term potential of mode j is ψ_j = ψ̂_j
/// (the uniform stream's data m̂_j, a bounded datum, solved on the hull) plus
/// ψ̃_j = −u_j·∇φ̄ + χ_j, u_j the mode's displacement field (e_j, or
/// e_{j−3} × x about the origin): −u_j·∇φ̄ is harmonic with ∂/∂n = m_j − m̂_j
/// on the hull (Newman 1978 §3: the steady flow carried by the displaced
/// body), so the singular Hessian of φ̄ at a sharp edge (the stems in a cross
/// flow) never enters; χ_j has ∂χ_j/∂n = 0 on the hull and makes the sum
/// meet the free-surface condition, (∂_z − K)χ_j = f_j ≡ (∂_z − K)(u_j·∇φ̄) on
/// z = 0 (φ̄_z = 0 there):
///
/// ```text
/// f₁ = −Kφ̄ₓ, f₂ = −Kφ̄_y, f₃ = φ̄_zz, f₄ = −φ̄_y + yφ̄_zz, f₅ = φ̄ₓ − xφ̄_zz, f₆ = −K(xφ̄_y − yφ̄ₓ).
/// ```
///
/// A sheet of density s has (∂_z − K)φ = −s, so its density per unit τ (the
/// m-term potentials carry −i/K_e, [`super::solve`]) is (i/K_e) f_j; the hull
/// part of χ_j is the solve with −∂/∂n of the sheet's field. Six problems.
/// `extra(j, x)` is added to f_j at x on z = 0: (∂_z − K)E_j of the far
/// dipole E_j a caller takes out of u_j·∇φ̄ and puts back with the
/// free-surface Green function (the rotation modes' r⁻² tail, `solve`).
pub(crate) fn m_term_sheet(
    body: &BemBody,
    mesh: &FreeSurfaceMesh,
    flow: &DoubleBodyFlow,
    settings: &SolverSettings,
    k_e: f64,
    extra: &dyn Fn(usize, [f64; 3]) -> f64,
) -> Result<FreeSurfaceForcing> {
    mesh.check()?;
    let images = sheet_images(body);
    let sheet = sheet_panels(body, mesh, k_e, &images)?;
    let points: Vec<[f64; 3]> = sheet.elements.iter().map(|e| e.flat.centroid).collect();
    let perms: Vec<Vec<usize>> = images.iter().map(|&g| mirror_permutation(body, g)).collect();
    let steady = steady_field_on_sheet(body, flow, settings, &points, &images, &perms);
    let scale = C::new(0.0, 1.0 / k_e);
    let density = (0..6)
        .map(|j| {
            images
                .iter()
                .zip(&steady)
                .flat_map(|(&g, steady)| {
                    points.iter().zip(steady).map(move |(&xk, &[bx, by, bzz])| {
                        let x = mirrored(g, xk);
                        let f = match j {
                            0 => -k_e * bx,
                            1 => -k_e * by,
                            2 => bzz,
                            3 => -by + x[1] * bzz,
                            4 => bx - x[0] * bzz,
                            _ => -k_e * (x[0] * by - x[1] * bx),
                        };
                        scale * (f + extra(j, x))
                    })
                })
                .collect()
        })
        .collect();
    Ok(FreeSurfaceForcing {
        sheet,
        images,
        density,
    })
}

/// The images of the sheet: the hull's planes of symmetry (its images, identity
/// first), or the identity alone for a hull without.
fn sheet_images(body: &BemBody) -> Vec<[f64; 2]> {
    body.images.clone()
}

/// φ̄_x, φ̄_y and φ̄_zz of the double-body flow at the images S_m ξ of the
/// sheet's stored centroids ξ = `points` (on z = 0), per unit speed,
/// `[image][point]`: the field at ξ of σ̄ mirrored by S_m (`perms[m]`, as φ₀ in
/// [`free_surface_forcing`]), the gradient mirrored back. With
/// `settings.compression` the operator (points × hull elements,
/// [`pair_field_on_free_surface`] with the −1/4π) is applied by
/// [`crate::hmatrix::compressed_product`] at the field tolerance (a real
/// Rankine kernel: the far blocks have small ranks), otherwise dense
/// ([`DoubleBodyFlow::field_at`] at the image points).
fn steady_field_on_sheet(
    body: &BemBody,
    flow: &DoubleBodyFlow,
    settings: &SolverSettings,
    points: &[[f64; 3]],
    images: &[[f64; 2]],
    perms: &[Vec<usize>],
) -> Vec<Vec<[f64; 3]>> {
    let near = settings.near_field_ratio;
    let dense = || -> Vec<Vec<[f64; 3]>> {
        images
            .iter()
            .map(|&g| {
                points
                    .par_iter()
                    .map(|&x| {
                        let (g, h) = flow.field_at(body, mirrored(g, x), near);
                        [g[0], g[1], h[2][2]]
                    })
                    .collect()
            })
            .collect()
    };
    let Some(c) = &settings.compression else {
        return dense();
    };
    let centroids: Vec<[f64; 3]> = body.elements.iter().map(|e| e.flat.centroid).collect();
    let (Ok(rows), Ok(cols)) = (
        ClusterTree::new(points, c.leaf_size),
        ClusterTree::new(&centroids, c.leaf_size),
    ) else {
        return dense();
    };
    let f = -1.0 / (4.0 * std::f64::consts::PI);
    let entry = |i: usize, j: usize, out: &mut [C]| {
        let v = pair_field_on_free_surface(&body.elements[j].flat, points[i], near);
        for (o, v) in out.iter_mut().zip(v) {
            *o = C::new(f * v, 0.0);
        }
    };
    let x = faer::Mat::<C>::from_fn(flow.sigma.len(), perms.len(), |j, m| {
        C::new(flow.sigma[perms[m][j]], 0.0)
    });
    let v = compressed_product(&rows, &cols, c.eta, c.field_tolerance, 3, entry, None, &x);
    images
        .iter()
        .enumerate()
        .map(|(m, &g)| {
            (0..points.len())
                .map(|i| [g[0] * v[0][(i, m)].re, g[1] * v[1][(i, m)].re, v[2][(i, m)].re])
                .collect()
        })
        .collect()
}

/// The waterline radius along the ray from `centre` at angle `theta`: the
/// farthest crossing of the waterline edges (xy), None if the ray misses.
fn waterline_radius(edges: &[([f64; 2], [f64; 2])], centre: [f64; 2], theta: f64) -> Option<f64> {
    let d = [theta.cos(), theta.sin()];
    let mut best: Option<f64> = None;
    for (a, b) in edges {
        let (a, b) = (
            [a[0] - centre[0], a[1] - centre[1]],
            [b[0] - centre[0], b[1] - centre[1]],
        );
        let e = [b[0] - a[0], b[1] - a[1]];
        // a + s e = t d
        let det = e[0] * d[1] - e[1] * d[0];
        if det.abs() < 1e-300 {
            continue;
        }
        let s = (a[1] * d[0] - a[0] * d[1]) / det;
        let t = (a[0] * e[1] - a[1] * e[0]) / -det;
        if (-1e-9..=1.0 + 1e-9).contains(&s) && t > 0.0 {
            best = Some(best.map_or(t, |v: f64| v.max(t)));
        }
    }
    best
}

/// The waterline radius at `theta` interpolated linearly in angle between the
/// edge ends next to it on either side: for a ray that passes through a gap
/// of the found waterline edges (the pointed end of a Wigley hull, whose end
/// vertex can lie a rounding off the ray from the centre).
fn interpolated_radius(edges: &[([f64; 2], [f64; 2])], centre: [f64; 2], theta: f64) -> Option<f64> {
    let tau = 2.0 * std::f64::consts::PI;
    // (angle from theta, radius) of the nearest end on either side
    let mut below: Option<(f64, f64)> = None;
    let mut above: Option<(f64, f64)> = None;
    for p in edges.iter().flat_map(|(a, b)| [a, b]) {
        let (x, y) = (p[0] - centre[0], p[1] - centre[1]);
        let r = x.hypot(y);
        let d = (y.atan2(x) - theta).rem_euclid(tau);
        let d = if d > 0.5 * tau { d - tau } else { d };
        if d <= 0.0 && below.is_none_or(|(e, _)| d > e) {
            below = Some((d, r));
        }
        if d >= 0.0 && above.is_none_or(|(e, _)| d < e) {
            above = Some((d, r));
        }
    }
    let ((d0, r0), (d1, r1)) = (below?, above?);
    Some(if d1 - d0 > 0.0 {
        r0 + (r1 - r0) * (-d0) / (d1 - d0)
    } else {
        r0
    })
}

/// The fewest panels round a ring of the free-surface mesh.
const MIN_PANELS_ROUND: usize = 64;

/// The polar free-surface panels of `body` ([`FreeSurfaceMesh`]) as a body
/// of source panels on z = 0 (normals +z), no symmetry: those on the positive
/// side of the planes of symmetry of `images` (the hull's, [`sheet_images`]),
/// whose mirrors make up the rest; then the centre lies on the planes and
/// the rays start at θ = 0, and the rings' counts (multiples of 4) put rays
/// on the planes, so no panel straddles one. Each ring has its own
/// count round (docs/theory/bem.md §7): the arc at its largest radius at most
/// max(ring width, mean waterline segment), at least [`MIN_PANELS_ROUND`] and
/// the waterline's segment count, at most the outer circle's; the rings need
/// not conform (constant panels, field points only).
pub(crate) fn sheet_panels(
    body: &BemBody,
    mesh: &FreeSurfaceMesh,
    k_e: f64,
    images: &[[f64; 2]],
) -> Result<BemBody> {
    let edges: Vec<([f64; 2], [f64; 2])> = crate::drift::waterline_edges(body)
        .into_iter()
        .map(|(_, a, b)| ([a[0], a[1]], [b[0], b[1]]))
        .collect();
    if edges.is_empty() {
        return Err(Error::invalid(
            "mesh",
            "the double-body free-surface forcing needs a body that pierces the free surface (no waterline found)",
        ));
    }
    let lengths: Vec<f64> = edges
        .iter()
        .map(|(a, b)| ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt())
        .collect();
    let total: f64 = lengths.iter().sum();
    // the planes of symmetry the stored part keeps the positive side of
    let half = [0, 1].map(|c| images.iter().any(|s| s[c] < 0.0));
    let centre = edges.iter().zip(&lengths).fold([0.0; 2], |c, ((a, b), l)| {
        [
            c[0] + 0.5 * (a[0] + b[0]) * l / total,
            c[1] + 0.5 * (a[1] + b[1]) * l / total,
        ]
    });
    let centre = [0, 1].map(|c| if half[c] { 0.0 } else { centre[c] });
    // the rays start on the waterline's principal axis (0 for a waterline
    // symmetric about y = 0), so that the pointed ends of a turned hull lie on rays
    let (sxx, syy, sxy) = edges
        .iter()
        .zip(&lengths)
        .fold((0.0, 0.0, 0.0), |(a, b, c), ((p, q), l)| {
            let (dx, dy) = (0.5 * (p[0] + q[0]) - centre[0], 0.5 * (p[1] + q[1]) - centre[1]);
            (a + l * dx * dx, b + l * dy * dy, c + l * dx * dy)
        });
    let theta0 = if half.contains(&true) || sxy.abs() <= 1e-9 * (sxx + syy) {
        0.0
    } else {
        0.5 * (2.0 * sxy).atan2(sxx - syy)
    };
    let wavelength = 2.0 * std::f64::consts::PI / k_e;
    let h_max = wavelength / mesh.panels_per_wavelength;
    let r_wl_max = edges
        .iter()
        .flat_map(|(a, b)| [a, b])
        .map(|p| (p[0] - centre[0]).hypot(p[1] - centre[1]))
        .fold(0.0f64, f64::max);
    let r_f = mesh.outer_radius_over_waterline * r_wl_max;
    let segment = total / edges.len() as f64;
    // at least 64 round: the polygons' area deficit (2π/n)²/6 ≤ 1.6e-3
    let n_wl = edges.len().max(MIN_PANELS_ROUND).div_ceil(4) * 4;
    let n_outer = ((2.0 * std::f64::consts::PI * r_f / h_max).ceil() as usize).div_ceil(4) * 4;
    let radii_at = |n: usize| -> Result<Vec<f64>> {
        (0..n)
            .map(|i| {
                let theta = theta0 + 2.0 * std::f64::consts::PI * i as f64 / n as f64;
                waterline_radius(&edges, centre, theta)
                    .or_else(|| interpolated_radius(&edges, centre, theta))
                    .ok_or_else(|| {
                        Error::invalid(
                            "mesh",
                            format!(
                                "the ray at {:.2}° from the waterline's centre {centre:?} meets no waterline edge: the \
                                 double-body free-surface mesh needs a waterline star-shaped about its centre",
                                theta.to_degrees()
                            ),
                        )
                    })
            })
            .collect()
    };
    let finest = radii_at(n_outer.max(n_wl))?;
    let r_min = finest.iter().copied().fold(f64::INFINITY, f64::min);
    // ring distances from the waterline, graded, up to R_F − r_min
    let span = r_f - r_min;
    let mut d = vec![0.0];
    let mut w = (mesh.first_ring_over_segment * segment).min(h_max);
    while d[d.len() - 1] < span {
        let next = d[d.len() - 1] + w;
        d.push(next);
        w = (w * mesh.growth).min(h_max);
    }
    let scale = span / d[d.len() - 1];
    let radius = |r0: f64, dj: f64| r0 + dj * scale * (r_f - r0) / span;
    // per ring: the panels' arc (at the ring's largest outer radius) at most
    // max(ring width, waterline segment[, h·d/r_wl]), never finer than the
    // waterline's edges nor than the outer circle's count (the panels need
    // not conform)
    let mut by_count: std::collections::BTreeMap<usize, Vec<f64>> = std::collections::BTreeMap::new();
    let mut elements = Vec::new();
    let mut folded = false;
    for j in 0..d.len() - 1 {
        let width = (d[j + 1] - d[j]) * scale;
        let r_out = radius(r_wl_max, d[j + 1]);
        let arc = if mesh.angular_step_by_waterline {
            width.max(segment).max(h_max * (r_out - r_wl_max) / r_wl_max)
        } else {
            width.max(segment)
        };
        let n = ((2.0 * std::f64::consts::PI * r_out / arc).ceil() as usize)
            .div_ceil(4)
            .saturating_mul(4)
            .clamp(n_wl, n_outer.max(n_wl));
        if let std::collections::btree_map::Entry::Vacant(e) = by_count.entry(n) {
            e.insert(radii_at(n)?);
        }
        let radii = &by_count[&n];
        let node = |i: usize, dj: f64| -> [f64; 3] {
            let ii = i % n;
            let theta = theta0 + 2.0 * std::f64::consts::PI * ii as f64 / n as f64;
            let r = radius(radii[ii], dj);
            [centre[0] + r * theta.cos(), centre[1] + r * theta.sin(), 0.0]
        };
        for i in 0..n {
            let v = [
                node(i, d[j]),
                node(i, d[j + 1]),
                node(i + 1, d[j + 1]),
                node(i + 1, d[j]),
            ];
            let (area, c) = quad_area_centroid(&v);
            folded |= !(area > 0.0);
            if area > 0.0 && (0..2).all(|k| !half[k] || c[k] > 0.0) {
                elements.push(BemPanel::new(FlatPanel::new(v, false, c, [0.0, 0.0, 1.0], area)));
            }
        }
    }
    if folded {
        return Err(Error::invalid(
            "mesh",
            "the double-body free-surface mesh has folded panels (the waterline is not star-shaped about its centre)",
        ));
    }
    Ok(BemBody {
        n_body: elements.len(),
        elements,
        n_lid: 0,
        images: vec![[1.0, 1.0]],
        symmetry: moorsim_mesh::Symmetry::default(),
    })
}

/// Area and centroid of a planar quad in z = 0 (counter-clockwise seen from
/// above, +z: positive area), by the polygon formulas.
fn quad_area_centroid(v: &[[f64; 3]; 4]) -> (f64, [f64; 3]) {
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for k in 0..4 {
        let (p, q) = (v[k], v[(k + 1) % 4]);
        let cr = p[0] * q[1] - q[0] * p[1];
        a += cr;
        cx += (p[0] + q[0]) * cr;
        cy += (p[1] + q[1]) * cr;
    }
    let a = 0.5 * a;
    (a, [cx / (6.0 * a), cy / (6.0 * a), 0.0])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The polar mesh of a vertical cylinder covers the annulus r_wl < r < R_F:
    /// its area is π(R_F² − r_wl²) up to the polygons of the outer circle
    /// (64 sides here: (2π/64)²/6 = 1.6e-3 of πR_F²) and of the waterline.
    #[test]
    fn the_free_surface_mesh_covers_the_annulus() {
        let half =
            moorsim_mesh::generators::vertical_cylinder(1.0, 2.0, 32, 4, 8, false, true).expect("mesh");
        let body = BemBody::new(&half, None).expect("body");
        let mesh = FreeSurfaceMesh::default();
        let sheet = sheet_panels(&body, &mesh, 1.0, &[[1.0, 1.0]]).expect("sheet");
        let area: f64 = sheet.elements.iter().map(|e| e.flat.area).sum();
        let exact = std::f64::consts::PI * (64.0 - 1.0);
        assert!((area - exact).abs() < 2.5e-3 * exact, "{area} vs {exact}");
        let r_max = sheet
            .elements
            .iter()
            .flat_map(|e| e.flat.vertices)
            .map(|v| v[0].hypot(v[1]))
            .fold(0.0f64, f64::max);
        assert!((r_max - 8.0).abs() < 1e-9, "{r_max}");
    }

    /// The largest |a − b| over the largest |b| of two fields, per component.
    fn relative_difference(a: &[Vec<(C, [C; 3])>], b: &[Vec<(C, [C; 3])>]) -> [f64; 4] {
        let comp = |v: &(C, [C; 3]), c: usize| if c == 0 { v.0 } else { v.1[c - 1] };
        std::array::from_fn(|c| {
            let pairs = a.iter().flatten().zip(b.iter().flatten());
            let (d, m) = pairs.fold((0.0f64, 0.0f64), |(d, m), (x, y)| {
                (d.max((comp(x, c) - comp(y, c)).norm()), m.max(comp(y, c).norm()))
            });
            d / m
        })
    }

    /// The compressed sheet operators (hull → sheet for a wave-like density
    /// and for the double-body flow, sheet → hull) against the dense sums of
    /// the same entries, on the body of the test above at K = 1 with its
    /// sheet (960 panels): each far block is ACA's to 1e-4 (the field
    /// tolerance) in Frobenius norm, so the largest error is allowed 1e-3 of
    /// the largest value; observed ≤ 2.0e-5 (hull → sheet), ≤ 1.4e-4 (sheet →
    /// hull, ∂φ/∂y), ≤ 2.4e-5 (the steady field). A consistency check of the
    /// compression, not of the model.
    #[test]
    fn the_compressed_sheet_fields_match_the_dense_sums() {
        let half =
            moorsim_mesh::generators::vertical_cylinder(1.0, 2.0, 32, 4, 8, false, true).expect("mesh");
        let body = BemBody::new(&half, None).expect("body");
        let sheet = sheet_panels(&body, &FreeSurfaceMesh::default(), 1.0, &[[1.0, 1.0]]).expect("sheet");
        let on_sheet: Vec<[f64; 3]> = sheet.elements.iter().map(|e| e.flat.centroid).collect();
        let on_hull: Vec<[f64; 3]> = body.elements.iter().map(|e| e.flat.centroid).collect();
        let fs = FreeSurface::Deep {
            omega_rad_s: 9.81f64.sqrt(),
            wave_number_rad_m: 1.0,
        };
        let mut settings = SolverSettings::default();
        let c = crate::solver::Compression {
            min_unknowns: 0,
            ..Default::default()
        };
        settings.compression = Some(c);
        let density = |p: &[[f64; 3]]| -> Vec<Vec<C>> {
            vec![p.iter().map(|x| C::from_polar(1.0 + 0.3 * x[1], x[0])).collect()]
        };
        let (sigma_hull, sigma_sheet) = (density(&on_hull), density(&on_sheet));
        for (from, to, sigma) in [(&body, &on_sheet, &sigma_hull), (&sheet, &on_hull, &sigma_sheet)] {
            let dense = field_at_points(from, fs, &settings, to, sigma);
            let compressed = field_at_points_compressed(from, fs, &settings, to, sigma, &c);
            let rel = relative_difference(&compressed, &dense);
            println!("{} → {} points: φ, ∇φ {rel:?}", from.elements.len(), to.len());
            assert!(rel.iter().all(|&r| r < 1e-3), "{rel:?}");
        }
        let flow =
            super::super::double_body::double_body_flow(&body, settings.near_field_ratio).expect("flow");
        let one = [[1.0, 1.0]];
        let identity = [mirror_permutation(&body, one[0])];
        let compressed = steady_field_on_sheet(&body, &flow, &settings, &on_sheet, &one, &identity).remove(0);
        settings.compression = None;
        let dense = steady_field_on_sheet(&body, &flow, &settings, &on_sheet, &one, &identity).remove(0);
        for c in 0..3 {
            let m = dense.iter().fold(0.0f64, |m, v| m.max(v[c].abs()));
            let d = dense
                .iter()
                .zip(&compressed)
                .fold(0.0f64, |d, (a, b)| d.max((a[c] - b[c]).abs()));
            println!("steady field component {c}: {:.1e}", d / m);
            assert!(d < 1e-3 * m, "component {c}: {d} of {m}");
        }
    }

    /// The sheet stored on the quarter (the cylinder's two planes of
    /// symmetry), on the half (y = 0 alone) and whole give the same field at
    /// the hull's centroids and at points off the planes' symmetry (the
    /// images' fields are exact mirrors: G₀(x, Sξ) = G₀(Sx, ξ)), for
    /// densities of no parity (an oblique wave's): dense sums, so equal to
    /// rounding and the sheets' rays (the whole sheet's centre is the
    /// waterline's mean, ≈ 1e-17 m off the planes); allowed 1e-9 of the
    /// largest value. A consistency check of the images, not of the model.
    #[test]
    fn the_sheet_on_its_stored_part_gives_the_whole_sheets_field() {
        let half =
            moorsim_mesh::generators::vertical_cylinder(1.0, 2.0, 16, 2, 4, false, true).expect("mesh");
        let quarter = half
            .symmetric_part(moorsim_mesh::Symmetry {
                yz_plane: true,
                ..half.symmetry
            })
            .expect("quarter");
        let quarter = BemBody::new(&quarter, None).expect("body");
        assert_eq!(quarter.images.len(), 4, "{:?}", quarter.images);
        let settings = SolverSettings {
            compression: None,
            ..SolverSettings::default()
        };
        let fs = FreeSurface::Deep {
            omega_rad_s: 9.81f64.sqrt(),
            wave_number_rad_m: 1.0,
        };
        let on_hull: Vec<[f64; 3]> = quarter.elements.iter().map(|e| e.flat.centroid).collect();
        let sigma0: Vec<Vec<C>> = (0..7)
            .map(|p| {
                on_hull
                    .iter()
                    .map(|x| C::from_polar(1.0 + 0.3 * x[1] + 0.1 * p as f64 * x[0], x[0] + 0.4 * x[1]))
                    .collect()
            })
            .collect();
        let flow =
            super::super::double_body::double_body_flow(&quarter, settings.near_field_ratio).expect("flow");
        let wave = IncidentWave {
            omega_rad_s: 9.81f64.sqrt(),
            wave_number_rad_m: 1.0,
            g_m_s2: 9.81,
            beta_rad: 0.5,
        };
        let mut points = on_hull.clone();
        points.push([1.7, 0.4, -0.3]);
        let mesh = FreeSurfaceMesh {
            outer_radius_over_waterline: 4.0,
            ..FreeSurfaceMesh::default()
        };
        let field = |images: Vec<[f64; 2]>| {
            let f = forcing_on_images(&quarter, &mesh, &flow, fs, &settings, 1.0, &sigma0, wave, images)
                .expect("forcing");
            (f.sheet.elements.len(), f.field_at(fs, &settings, &points))
        };
        let (n_whole, whole) = field(vec![[1.0, 1.0]]);
        for images in [vec![[1.0, 1.0], [1.0, -1.0]], quarter.images.clone()] {
            let (n, part) = field(images.clone());
            assert_eq!(n * images.len(), n_whole);
            let rel = relative_difference(&part, &whole);
            println!("{} of {n_whole} sheet panels stored: {rel:?}", n);
            assert!(rel.iter().all(|&r| r < 1e-9), "{rel:?}");
        }
    }
}
