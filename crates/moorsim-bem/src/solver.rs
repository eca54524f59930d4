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
//! **Potential formulation** ([`Formulation::Potential`], Green's second
//! identity): (½I + D)φ = S V_n on the body. With the lid (extended equation,
//! after Lee, Newman & Zhu 1996's idea for the potential formulation): a single
//! layer μ on the lid is added to the representation, φ = ∫V_nΓ − ∫φ∂Γ/∂n_ξ + ∫_L μΓ,
//! and the interior field of that representation is required to vanish on the
//! lid, ψ = −Dφ + S_L μ + S V_n = 0 there. The exact solution has μ = 0; the
//! interior problem now has a Dirichlet condition on the whole of its boundary,
//! so no eigen-solutions (irregular frequencies) are left.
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
use crate::green::finite_table::FiniteDepthTable;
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
    /// block GMRES ([`crate::iterative`], relative residual 1e-7, far below the discretisation error), smaller
    /// ones (and any that GMRES does not converge) by the dense LU.
    pub iterative_min_unknowns: usize,
    /// GMRES right-preconditioned by the inverted diagonal blocks of the
    /// system over spatial clusters of at most this many collocation points
    /// ([`crate::preconditioner`]); 0: no preconditioner.
    pub gmres_block_jacobi: usize,
    /// Compute the fluid velocity on the body (needed for near-field drift).
    pub velocities: bool,
    /// Quadrature points of the wave part on panels whose image is within
    /// `near_field_ratio` radii of the collocation point: 1 (centroid) or 4 (2×2 Gauss).
    pub wave_quadrature_points: usize,
    /// Use the potential averaged over each panel (2×2 Gauss on the exact
    /// Rankine integrals of near panels) in the force integrals instead of the
    /// centroid value.
    pub panel_averaged_potential: bool,
    /// The boundary integral equation solved ([`Formulation`]).
    pub formulation: Formulation,
    /// Evaluate the pairs that use the one-point rule both ways once
    /// (G(x_i; c_j) = G(x_j; c_i); with symmetry planes per image,
    /// G(x_i; R c_j) = G(x_j; R c_i)); off only to check it.
    pub reciprocity: bool,
    /// Near-field drift: the velocity-squared and motion × pressure-gradient
    /// terms at the 2×2 Gauss points of each panel ([`velocity_at_gauss_points`];
    /// default) instead of the centroids.
    pub near_field_gauss_points: bool,
    /// Kochin functions (far-field damping and drift) from the 2×2 Gauss
    /// points of each panel ([`KochinOperator`]) instead of its centroid
    /// (default). The Gauss rule is the exact panel integral of the constant
    /// density to O((kΔ)⁴), but the error of the short-wave far field is that of
    /// the density itself, not of this quadrature: on the box barge of issue 14
    /// §2 at 6.2 panels per wavelength (ω = 2, panel-mean incident wave on the
    /// right-hand side, the default) it moves the far field from −5.0 / −12.3 /
    /// −6.2 % to −8.7 / −16.9 / −5.8 % of the converged value
    /// (docs/validation/bem.md "Panel means of the wave"). An option, not the
    /// default.
    pub kochin_gauss_points: bool,
    /// Near-field Gauss-point velocities by [`velocity_at_gauss_points`]: the
    /// centroid velocity corrected by the near panels' Rankine part, its smooth
    /// remainder carried from the centroid to the points with the vertical
    /// profile of the waves. The default (off) evaluates the disturbance
    /// velocity at the Gauss points from all panels
    /// (`analysis::gauss_velocities_from_all_panels`), which fixed the
    /// short-wave near field of the box barge of issue 14 §2 (within 4 % of the
    /// converged far field at 6.2 panels per wavelength; docs/validation/bem.md
    /// "Panel means of the wave"). Kept to reproduce the earlier study: the
    /// remainder it scales is not a pure wave field (the near panels' wave part
    /// is in it), so it moved the fixed hemisphere (−0.6 → −1.6 %) and the
    /// bottom-mounted cylinder at ka = 2 (−2.6 → −10 %) away from their
    /// references.
    pub near_field_wave_profile: bool,
    /// The near-field drift's Gauss-point velocities from all panels
    /// (`analysis::gauss_velocities_from_all_panels`): the wave part of a
    /// source panel is evaluated once, at the centroid of the field panel, and
    /// used at its four Gauss points (the Rankine part at every point) wherever
    /// the source's free-surface image is at least this many field-panel radii
    /// from that centroid (`panel_point_gradients`, docs/theory/bem.md §5);
    /// None (default): at every point. An option: its speed-up was not shown
    /// beyond the machine's noise (docs/performance.md, "issue 14 §3, session
    /// 13") and it moves the near drift by up to 0.7 % (box barge, yaw).
    pub gauss_velocity_wave_centroid_ratio: Option<f64>,
    /// Kochin functions from Green's identity, ∫∫ (V_n ψ − φ ∂ψ/∂n) dS over the
    /// hull (module `kochin`), instead of ∫∫ σ ψ dS (default) in the source
    /// formulation. An option, not the default: on the box barge of issue 14 §2
    /// it is worse in short waves (docs/validation/bem.md).
    pub kochin_green_identity: bool,
    /// The nearly singular 2K/r′ part of the wave part's vertical derivative
    /// ∂G_w/∂v (docs/theory/bem.md §3, "Lid") integrated exactly over near
    /// panels, with the image Rankine integral, instead of by the wave part's
    /// 2×2 Gauss points (default). Off only to reproduce the earlier lid:
    /// its panels sit just below z = 0, where the 4-point rule of the
    /// own panel's ∫∫2K/r′ dS is off by ≈ 0.17 Kh of the lid row's diagonal.
    pub exact_free_surface_singularity: bool,
    /// Compression of the far interactions by an H-matrix
    /// ([`crate::hmatrix`], [`Compression`]) in the source formulation; None:
    /// dense matrices. Default: [`Compression::default`] from
    /// [`DEFAULT_COMPRESSION_MIN_UNKNOWNS`] elements per parity up (below it dense).
    pub compression: Option<Compression>,
    /// The basis flow of the low-speed O(τ) problem
    /// ([`crate::forward_speed::BasisFlow`]): the double-body flow with the
    /// default free-surface mesh (default), the uniform stream (Wichers
    /// §2.6), or the double-body flow's hull terms alone (a study option):
    /// docs/theory/bem.md §7.
    pub low_speed_basis_flow: crate::forward_speed::BasisFlow,
    /// Let the low-speed O(τ) solve take a body with the irregular-frequency
    /// lid (the σ₁ solve's lid rows those of the zero-speed solve,
    /// docs/theory/bem.md §7). A study option, off by default (a body with a
    /// lid is then refused): Timman–Newman holds with it on the hemisphere and
    /// the Wigley hull at the lid-less level, and on the thesis tanker at a
    /// regular frequency it moves B₁ (far +1 %, near +4 %) about as much as the
    /// zero-speed drift (+2 / +4 %) (since dd19lid; docs/validation/bem.md).
    /// Not yet the default: in the tanker's band of irregular frequencies the
    /// near-field B₁ with the lid lies 17–33 % above the far field on 48 × 12
    /// and 36 × 8 per half, falling with the hull mesh and the lid's gap
    /// (dd20lid), and the case files refuse the lid with the drift damping.
    pub low_speed_lid: bool,
}

/// The suggested [`SolverSettings::gauss_velocity_wave_centroid_ratio`]: the
/// wave part carried from the panel centroid by its Taylor step from 4 panel
/// radii of the source's free-surface image (docs/performance.md, "issue 14
/// §3, session 13": on the §3 tanker the near drift moves by 1.7e-4, the
/// Gauss-point velocities cost ≈ 25 % less).
pub const GAUSS_VELOCITY_WAVE_CENTROID_RATIO: f64 = 4.0;

/// The elements per parity from which [`SolverSettings::default`] compresses:
/// on the §3 tanker the compressed frequency (far + near drift) took 10.7 s CPU
/// against the dense 21.0 s at 1787 per parity and 39–47 s against 152 s at 4738
/// (docs/performance.md, "profile of the compressed frequency"); below ≈ 1500 the
/// far blocks are a small share and their ranks barely pay (the 602-element
/// cylinder of tests/compression.rs stores 92 % of the entries).
pub const DEFAULT_COMPRESSION_MIN_UNKNOWNS: usize = 1500;

/// The default [`Compression::field_tolerance`]: the ACA tolerance of the
/// Gauss-point velocity operator, applied once to the known densities. Its
/// block error ε enters the near drift once and linearly (docs/theory/bem.md
/// §3); on the §3 tanker the near drift moved by 0.17–0.54 ε (1.7e-5 at 1e-4,
/// 5.4e-4 at 1e-3) and the frequency took 0.6–0.8× the CPU of 1e-7
/// (docs/performance.md, "the Gauss-point operator's far blocks").
pub const DEFAULT_FIELD_TOLERANCE: f64 = 1e-4;

/// Settings of the compressed (H-matrix) assembly and products
/// ([`crate::hmatrix`], docs/theory/bem.md §3): the far blocks of the system,
/// potential and gradient matrices of every parity by one ACA per block, the
/// near blocks dense; GMRES on the compressed system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compression {
    /// Relative Frobenius accuracy of each far block's ACA (each matrix).
    pub tolerance: f64,
    /// The same for the operators applied once to known densities, never
    /// stored: the near-field drift's Gauss-point velocities
    /// (`velocity_at_points`). Its error enters the drift once, not through
    /// the solve, so it can be looser than `tolerance`
    /// ([`DEFAULT_FIELD_TOLERANCE`]; docs/theory/bem.md §3).
    pub field_tolerance: f64,
    /// Admissibility: clusters τ, σ are far when min(diam) ≤ η · dist.
    pub eta: f64,
    /// Largest number of collocation points of a leaf cluster.
    pub leaf_size: usize,
    /// Systems with fewer unknowns per parity are assembled densely.
    pub min_unknowns: usize,
    /// With symmetry planes: the far blocks of the direct and of each image
    /// kernel compressed apart and each parity formed as their signed sum
    /// (recompressed), so that no kernel value is computed and not used; off
    /// (default): one ACA per parity on the parity's sums (each evaluation
    /// computes every image, one parity kept). The near blocks of every parity
    /// come from one evaluation either way. Off by default: on the §3 tanker it
    /// was slower (the recompression's QR and SVD per block cost more than
    /// the evaluations saved) and 2× less accurate (docs/performance.md).
    pub split_images: bool,
}

impl Default for Compression {
    fn default() -> Self {
        Compression {
            tolerance: 1e-7,
            field_tolerance: DEFAULT_FIELD_TOLERANCE,
            eta: 2.0,
            leaf_size: 48,
            min_unknowns: 0,
            split_images: false,
        }
    }
}

/// The boundary integral equation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Formulation {
    /// Source distribution ("indirect" method): σ/2 + ∫σ ∂Γ/∂n_x = V_n, then φ = ∫σΓ.
    /// Gives the velocity on the body (near-field drift).
    #[default]
    Source,
    /// Green's second identity ("direct" method, as WAMIT's low-order method):
    /// φ/2 + ⨍φ ∂Γ/∂n_ξ = ∫ V_n Γ, solved for the potential itself. Forces
    /// converge faster with the mesh on smooth bodies (module docs); no body
    /// velocities; the lid by the extended equation of the module docs.
    Potential,
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            near_field_ratio: 8.0,
            exact_ratio: 4.0,
            iterative_min_unknowns: 512,
            gmres_block_jacobi: 256,
            velocities: true,
            wave_quadrature_points: 4,
            panel_averaged_potential: true,
            formulation: Formulation::Source,
            reciprocity: true,
            near_field_gauss_points: true,
            kochin_gauss_points: false,
            near_field_wave_profile: false,
            gauss_velocity_wave_centroid_ratio: None,
            kochin_green_identity: false,
            exact_free_surface_singularity: true,
            compression: Some(Compression {
                min_unknowns: DEFAULT_COMPRESSION_MIN_UNKNOWNS,
                ..Compression::default()
            }),
            low_speed_basis_flow: crate::forward_speed::BasisFlow::default(),
            low_speed_lid: false,
        }
    }
}

/// Assembled influence matrices of one frequency, per parity.
pub struct Influence {
    /// The system matrix per parity: ½I (−½ on lid rows) + the normal-derivative
    /// matrix ∫∂Γ/∂n_x (source formulation) or ½I + the normal-dipole matrix
    /// ⨍∂Γ/∂n_ξ (potential formulation).
    pub system: Vec<Mat<C>>,
    /// The formulation `system` belongs to.
    pub formulation: Formulation,
    /// Potential matrix, per parity (0 × 0 when `potential_rhs` replaces it).
    pub potential: Vec<Mat<C>>,
    /// The products S·V_n per parity (ne × problems), formed during the
    /// assembly instead of S ([`assemble_with_rhs`]).
    pub potential_rhs: Option<Vec<Mat<C>>>,
    /// Gradient matrices (x, y, z), per parity, if requested.
    pub gradient: Option<Vec<[Mat<C>; 3]>>,
    /// From [`SolverSettings::iterative_min_unknowns`].
    pub iterative_min_unknowns: usize,
    /// From [`SolverSettings::gmres_block_jacobi`].
    pub gmres_block_jacobi: usize,
    /// The compressed matrices ([`SolverSettings::compression`]); then
    /// `system`, `potential` and `gradient` are 0 × 0.
    pub compressed: Option<CompressedInfluence>,
}

/// The influence matrices, one [`crate::hmatrix::HMatrix`] per parity: its
/// matrix k is the system (k = 0), potential (1) and, with velocities,
/// ∂/∂x, ∂/∂y, ∂/∂z (2, 3, 4). (The two parities are compressed apart: their
/// far fields differ by the image's sign, and one ACA for all ten matrices
/// stopped early, 1e-2 errors on the tanker; docs/performance.md.)
pub struct CompressedInfluence {
    /// The matrices per parity.
    pub h: Vec<crate::hmatrix::HMatrix>,
    /// Matrices per parity (2, or 5 with the gradients).
    pub per_parity: usize,
}

/// The deep-water wave part at field point `x` of a source point `q` with
/// weight `s`: [s G_w, s ∂G_w/∂x, s ∂G_w/∂y, s ∂G_w/∂z].
#[inline(always)]
fn deep_wave_point(k: f64, x: [f64; 3], q: [f64; 3], s: f64) -> [C; 4] {
    let dq = sub(x, q);
    let rh = (dq[0] * dq[0] + dq[1] * dq[1]).sqrt();
    let w = deep::wave_part(k, rh, x[2] + q[2]);
    let (gx, gy) = if rh > 0.0 {
        (w.dg_dr * (s * dq[0] / rh), w.dg_dr * (s * dq[1] / rh))
    } else {
        (ZERO, ZERO)
    };
    [w.g * s, gx, gy, w.dg_dv * s]
}

/// The exact part of ∫∫∂G_w/∂v dS that the Gauss points miss: ∂G_w/∂v =
/// 2K/r′ + K G_w (docs/theory/bem.md §1, ∂F₀/∂Y = −1/ρ − F₀), whose 2K/r′ is
/// the image Rankine kernel, nearly singular for a source and field point both
/// just below z = 0 (a lid panel and its neighbours: r′ = 2d at the foot, d the
/// lid's depth). Returns 2K (∫∫dS/r′ − Σ_q w_q/r′_q), with ∫∫dS/r′ = `phi_image`
/// as integrated for the image term at the reflected point `x_image`: zero
/// where that is the same Gauss sum.
fn free_surface_singularity_correction(
    k: f64,
    phi_image: f64,
    x_image: [f64; 3],
    gauss: &[([f64; 3], f64); 4],
) -> f64 {
    let sum: f64 = gauss.iter().map(|&(q, w)| w / norm(sub(x_image, q))).sum();
    2.0 * k * (phi_image - sum)
}

/// Kernel of one source panel at one field point x: the potential
/// (−1/4π)∫∫G dS split into its Rankine (real) and wave parts, its gradient
/// with respect to the field point x, and its gradient with respect to the
/// source point ξ (integrated over the panel), from which the normal-dipole
/// influence n_ξ·∇_ξ of the potential formulation follows.
struct KernelValue {
    rankine: f64,
    wave: C,
    grad_field: [C; 3],
    grad_source: [C; 3],
}

#[inline(always)]
fn kernel(
    x: [f64; 3],
    self_panel: bool,
    p: &crate::rankine::FlatPanel,
    gauss: &[([f64; 3], f64); 4],
    fs: FreeSurface,
    table: Option<&FiniteDepthTable>,
    settings: &SolverSettings,
) -> KernelValue {
    let r = kernel_rankine(x, self_panel, p, gauss, fs, settings);
    let w = kernel_wave(x, p, gauss, fs, table, settings, r.image_integral);
    KernelValue {
        rankine: r.phi,
        wave: w.phi,
        grad_field: std::array::from_fn(|c| C::new(r.grad_field[c], 0.0) + w.grad_field[c]),
        grad_source: std::array::from_fn(|c| C::new(r.grad_source[c], 0.0) + w.grad_source[c]),
    }
}

/// The Rankine part of [`kernel`]: −(1/4π)∫∫(1/r ± 1/r′ + 1/r₂) dS (the bed
/// image 1/r₂ in finite depth) with its gradients (real).
struct RankineValue {
    phi: f64,
    /// ∫∫ dS/r′ at the field point reflected in z = 0 (unscaled): the image
    /// integral [`free_surface_singularity_correction`] needs.
    image_integral: f64,
    grad_field: [f64; 3],
    grad_source: [f64; 3],
}

/// The Rankine part of [`kernel`] (tiered quadrature of [`rankine_tiered`]).
#[inline(always)]
fn kernel_rankine(
    x: [f64; 3],
    self_panel: bool,
    p: &crate::rankine::FlatPanel,
    gauss: &[([f64; 3], f64); 4],
    fs: FreeSurface,
    settings: &SolverSettings,
) -> RankineValue {
    let c = p.centroid;
    let near = settings.near_field_ratio * p.radius;
    let exact = settings.exact_ratio * p.radius;
    // direct 1/r: ∇_ξ = −∇_x
    let r = norm(sub(x, c));
    let (phi_r, g_r) = rankine_tiered(p, gauss, x, r, self_panel, exact, near);
    // image 1/r' (field point reflected in z = 0): computed at the reflected
    // point x′, so ∇_ξ = −∇_x′ and ∇_x = ∇_x′ with z reversed
    let xi = [x[0], x[1], -x[2]];
    let ri = norm(sub(xi, c));
    let (phi_i, g_i) = rankine_tiered(p, gauss, xi, ri, false, exact, near);
    let sign = fs.image_sign();
    let f = -1.0 / (4.0 * PI);
    // bed image 1/r₂ (field point reflected in z = −h), same rule as the image
    let (phi_b, g_b) = match fs.depth_m() {
        Some(h) => {
            let xb = [x[0], x[1], -2.0 * h - x[2]];
            let rb = norm(sub(xb, c));
            rankine_tiered(p, gauss, xb, rb, false, exact, near)
        }
        None => (0.0, [0.0; 3]),
    };
    RankineValue {
        phi: f * (phi_r + sign * phi_i + phi_b),
        image_integral: phi_i,
        grad_field: [
            f * (g_r[0] + sign * g_i[0] + g_b[0]),
            f * (g_r[1] + sign * g_i[1] + g_b[1]),
            f * (g_r[2] - sign * g_i[2] - g_b[2]),
        ],
        grad_source: [
            -f * (g_r[0] + sign * g_i[0] + g_b[0]),
            -f * (g_r[1] + sign * g_i[1] + g_b[1]),
            -f * (g_r[2] + sign * g_i[2] + g_b[2]),
        ],
    }
}

/// The wave part of [`kernel`]: −(1/4π)∫∫ G_w dS (deep or finite depth, or
/// the rest of the image series of the finite-depth limits; zero for
/// [`FreeSurface::ZeroFrequency`] and [`FreeSurface::InfiniteFrequency`]),
/// by the 2×2 Gauss rule where the free-surface (or bed) image of `x` is
/// within the near-field radius of the panel, by its centroid beyond.
/// `phi_i`: [`RankineValue::image_integral`] of the same pair (for the exact
/// 2K/r′ part, [`SolverSettings::exact_free_surface_singularity`]).
#[inline(always)]
fn kernel_wave(
    x: [f64; 3],
    p: &crate::rankine::FlatPanel,
    gauss: &[([f64; 3], f64); 4],
    fs: FreeSurface,
    table: Option<&FiniteDepthTable>,
    settings: &SolverSettings,
    phi_i: f64,
) -> WaveValue {
    let c = p.centroid;
    let near = settings.near_field_ratio * p.radius;
    let xi = [x[0], x[1], -x[2]];
    let ri = norm(sub(xi, c));
    let wave_points = settings.wave_quadrature_points;
    let f = -1.0 / (4.0 * PI);
    let mut phi = ZERO;
    let mut grad = [ZERO; 3];
    let mut grad_src = [ZERO; 3];
    if let FreeSurface::Deep {
        wave_number_rad_m, ..
    } = fs
    {
        // G_w(R, z + ζ): ∇_ξ has the horizontal part of −∇_x and ∂/∂ζ = ∂/∂z
        let mut acc = [ZERO; 4];
        if wave_points > 1 && ri < near {
            for &(q, w) in gauss {
                let d = deep_wave_point(wave_number_rad_m, x, q, f * w);
                for (a, v) in acc.iter_mut().zip(d) {
                    *a += v;
                }
            }
            if settings.exact_free_surface_singularity {
                acc[3] += f * free_surface_singularity_correction(wave_number_rad_m, phi_i, xi, gauss);
            }
        } else {
            acc = deep_wave_point(wave_number_rad_m, x, c, f * p.area);
        }
        phi = acc[0];
        grad = [acc[1], acc[2], acc[3]];
        grad_src = [-acc[1], -acc[2], acc[3]];
    }
    let bed_near = |depth_m: f64| norm(sub([x[0], x[1], -2.0 * depth_m - x[2]], c)) < near;
    if let FreeSurface::Finite {
        wave_number_rad_m,
        depth_m,
        ..
    } = fs
    {
        let mut add = |q: [f64; 3], weight: f64| {
            let dq = sub(x, q);
            let rh = (dq[0] * dq[0] + dq[1] * dq[1]).sqrt();
            let w = match table {
                Some(t) => t.wave_part(rh, x[2], q[2]),
                None => crate::green::finite::wave_part(wave_number_rad_m, depth_m, rh, x[2], q[2]),
            };
            let s = f * weight;
            phi += w.g * s;
            if rh > 0.0 {
                let gx = w.dg_dr * (s * dq[0] / rh);
                let gy = w.dg_dr * (s * dq[1] / rh);
                grad[0] += gx;
                grad[1] += gy;
                grad_src[0] -= gx;
                grad_src[1] -= gy;
            }
            grad[2] += w.dg_dz * s;
            grad_src[2] += w.dg_dzeta * s;
        };
        if wave_points > 1 && (ri < near || bed_near(depth_m)) {
            for &(q, w) in gauss {
                add(q, w);
            }
            if settings.exact_free_surface_singularity && ri < near {
                // below R = 2h the wave part is the deep-water one plus a smooth remainder
                // (docs/theory/bem.md §1b), so it has the same 2K/r′
                let corr = f * free_surface_singularity_correction(wave_number_rad_m, phi_i, xi, gauss);
                grad[2] += corr;
                grad_src[2] += corr;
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
                let (gx, gy) = (w[1] * s * dq[0] / rh, w[1] * s * dq[1] / rh);
                grad[0] += C::new(gx, 0.0);
                grad[1] += C::new(gy, 0.0);
                grad_src[0] -= C::new(gx, 0.0);
                grad_src[1] -= C::new(gy, 0.0);
            }
            grad[2] += C::new(w[2] * s, 0.0);
            {
                // ∂/∂ζ by the symmetry G(R, z, ζ) = G(R, ζ, z)
                let ws = crate::green::finite::limit_part(which, depth_m, rh, q[2], x[2]);
                grad_src[2] += C::new(ws[2] * s, 0.0);
            }
        };
        if wave_points > 1 && (ri < near || bed_near(depth_m)) {
            for &(q, w) in gauss {
                add(q, w);
            }
        } else {
            add(c, p.area);
        }
    }
    WaveValue {
        phi,
        grad_field: grad,
        grad_source: grad_src,
    }
}

/// The wave part of [`kernel`] (complex).
struct WaveValue {
    phi: C,
    grad_field: [C; 3],
    grad_source: [C; 3],
}

/// The tabulated finite-depth wave part of one frequency, if `fs` is one,
/// with John's series tabulated up to the largest horizontal distance between
/// any two of `points_m` (e.g. every vertex of the body and its images).
fn finite_depth_table<'a>(
    fs: FreeSurface,
    points_m: impl Iterator<Item = &'a [f64; 3]>,
) -> Option<FiniteDepthTable> {
    match fs {
        FreeSurface::Finite {
            wave_number_rad_m,
            depth_m,
            ..
        } => Some(FiniteDepthTable::with_horizontal_extent(
            wave_number_rad_m,
            depth_m,
            horizontal_diameter_m(points_m),
        )),
        _ => None,
    }
}

/// The diagonal of the horizontal bounding box of `points_m`: no two of them
/// are farther apart horizontally (0 for none).
fn horizontal_diameter_m<'a>(points_m: impl Iterator<Item = &'a [f64; 3]>) -> f64 {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in points_m {
        for c in 0..2 {
            lo[c] = lo[c].min(p[c]);
            hi[c] = hi[c].max(p[c]);
        }
    }
    if lo[0] > hi[0] {
        return 0.0;
    }
    // a relative margin for the rounding of the distances computed from them
    ((hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2)).sqrt() * (1.0 + 1e-9)
}

/// Every vertex of the full elements of `body`.
fn vertices(body: &BemBody) -> impl Iterator<Item = &[f64; 3]> {
    body.elements.iter().flat_map(|e| e.flat.vertices.iter())
}

/// ∫∫ 1/|x − ξ| dS over panel `p` and its gradient with respect to x, at
/// distance `r` from the centroid: exact (Hess–Smith/Newman) below `exact`,
/// the 2×2 Gauss rule `gauss` below `near`, the centroid rule beyond.
#[inline(always)]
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
/// is the degenerate quadrilateral with its first vertex as the collapsed
/// edge), weights scaled to sum to the panel area.
///
/// The rule is mirror-symmetric: a mirror image of the panel (the vertex order
/// reversed with the first vertex kept, as [`BemBody`] and `Mesh::full` do)
/// gets the mirror images of the points. For a quadrilateral (a, d, c, b) is
/// the map with s and t swapped; for a triangle the collapsed vertex must be
/// the kept one: with the third vertex collapsed (the degenerate (a, b, c, c)),
/// the mirror (a, c, b, b) would collapse the image of b instead, a different
/// rule, and a full mesh would not be exactly symmetric (issue 14 §4: its solve
/// differed from the symmetric one by 1e-5).
pub fn gauss_points_2x2(p: &crate::rankine::FlatPanel) -> [([f64; 3], f64); 4] {
    let v = if p.n_vertices == 3 {
        let w = p.vertices;
        [w[1], w[2], w[0], w[0]]
    } else {
        p.vertices
    };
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

/// Column-major write access to a faer matrix shared by the assembly tasks,
/// which write disjoint elements (see the SAFETY note in [`assemble`]).
#[derive(Clone, Copy)]
struct SharedColumns {
    ptr: *mut C,
    col_stride: isize,
    nrows: usize,
    ncols: usize,
}

// SAFETY: the pointer is only used by `set`, whose callers guarantee that no two
// threads touch the same element; the matrix outlives every use (dropped after).
unsafe impl Send for SharedColumns {}
unsafe impl Sync for SharedColumns {}

impl SharedColumns {
    fn new(m: &mut Mat<C>) -> Self {
        SharedColumns {
            col_stride: m.col_stride(),
            nrows: m.nrows(),
            ncols: m.ncols(),
            ptr: m.as_ptr_mut(),
        }
    }

    /// Write element (i, j).
    /// SAFETY: no other thread reads or writes element (i, j) concurrently.
    #[inline]
    unsafe fn set(&self, i: usize, j: usize, v: C) {
        assert!(i < self.nrows && j < self.ncols, "element out of range");
        // SAFETY: in range (checked), row stride 1 for an owned faer Mat
        unsafe { *self.ptr.offset(i as isize + j as isize * self.col_stride) = v };
    }
}

/// An nrows × ncols zero matrix, zeroed by all threads (faer's `Mat::zeros`
/// fills it on one thread: a 4096² complex matrix is 268 MB, and its first
/// touch, page faults included, took ≈ 10 % of the assembly).
///
/// Allocated fallibly: a size that does not fit, or that the allocator
/// refuses, is an error saying how many bytes the `what` needed.
fn zeros_in_parallel(nrows: usize, ncols: usize, what: &str) -> Result<Mat<C>> {
    let bytes = crate::cost::complex_matrix_bytes(nrows, ncols, what)?;
    let mut m = Mat::<C>::new();
    m.try_reserve(nrows, ncols).map_err(|_| {
        Error::invalid(
            "mesh",
            format!(
                "could not allocate the {what}: {bytes} bytes ({nrows} × {ncols} complex entries) needed; \
                 use fewer panels or the mesh's symmetry planes"
            ),
        )
    })?;
    let cols = SharedColumns {
        col_stride: m.col_stride(),
        ptr: m.as_ptr_mut(),
        nrows,
        ncols,
    };
    (0..ncols).into_par_iter().for_each(|j| {
        let c = cols;
        // SAFETY: column j of the reserved capacity (row capacity ≥ nrows), each
        // column written by one task; all elements are initialised before set_dims
        unsafe { std::ptr::write_bytes(c.ptr.offset(j as isize * c.col_stride), 0, c.nrows) };
    });
    // SAFETY: within the capacity, every element initialised (zero) above
    unsafe { m.set_dims(nrows, ncols) };
    Ok(m)
}

/// Whether panels `i` and `j` interact by the one-point (centroid) rule in both
/// directions: the direct, free-surface image and bed image distances all at
/// least `near_field_ratio` times the larger panel radius (then
/// G(x_i; c_j) = G(x_j; c_i) and one evaluation gives both entries).
fn one_point_both_ways(
    pi: &crate::rankine::FlatPanel,
    pj: &crate::rankine::FlatPanel,
    fs: FreeSurface,
    settings: &SolverSettings,
) -> bool {
    let near = settings.near_field_ratio * pi.radius.max(pj.radius);
    let d = sub(pi.centroid, pj.centroid);
    let h2 = d[0] * d[0] + d[1] * d[1];
    let v = pi.centroid[2] + pj.centroid[2];
    let near2 = near * near;
    if h2 + d[2] * d[2] < near2 || h2 + v * v < near2 {
        return false;
    }
    match fs.depth_m() {
        Some(h) => {
            let vb = v + 2.0 * h;
            h2 + vb * vb >= near2
        }
        None => true,
    }
}

/// The matrix entries of one (collocation i, source j) pair: system, potential,
/// and the field gradient. The system entry is the normal derivative n_i·∇_x
/// (source formulation) or, in the potential formulation, the normal dipole
/// n_j·∇_ξ between body panels and, with the lid (extended equation, module
/// docs), −S for a lid source seen from the body, −D for a body panel seen
/// from the lid, +S between lid panels.
#[inline]
fn entries(
    kv: &KernelValue,
    rankine: f64,
    n_field: [f64; 3],
    n_source: [f64; 3],
    potential_formulation: bool,
    lid_row: bool,
    lid_source: bool,
) -> (C, C, [C; 3]) {
    let g = kv.grad_field;
    let pot = kv.wave + rankine;
    let sys = if potential_formulation {
        if lid_source {
            if lid_row { pot } else { -pot }
        } else {
            let gs = kv.grad_source;
            let d = gs[0] * n_source[0] + gs[1] * n_source[1] + gs[2] * n_source[2];
            if lid_row { -d } else { d }
        }
    } else {
        g[0] * n_field[0] + g[1] * n_field[1] + g[2] * n_field[2]
    };
    (sys, pot, g)
}

/// What the entries of one (collocation, source) pair depend on: the body,
/// its panels' Gauss points, the free surface and its table, the settings.
struct PairContext<'a> {
    body: &'a BemBody,
    gauss: &'a [[([f64; 3], f64); 4]],
    fs: FreeSurface,
    table: Option<&'a FiniteDepthTable>,
    settings: &'a SolverSettings,
    want_grad: bool,
}

impl PairContext<'_> {
    /// The entries of (collocation i, source column e) of image m alone (the
    /// source panel R_m c_e), without parity signs or jump: [system, potential,
    /// ∂/∂x, ∂/∂y, ∂/∂z] (the gradient zero unless wanted).
    fn image_entries(&self, i: usize, e: usize, m: usize) -> [C; 5] {
        let PairContext {
            body,
            gauss,
            fs,
            table,
            settings,
            want_grad,
        } = *self;
        let potential_formulation = settings.formulation == Formulation::Potential;
        let pi = &body.elements[i].flat;
        let x = pi.centroid;
        let j = body.full_index(m, e);
        let src = &body.elements[j].flat;
        let is_self = m == 0 && e == i;
        let kv = kernel(x, is_self, src, &gauss[j], fs, table, settings);
        let mut rankine = kv.rankine;
        if settings.panel_averaged_potential && !potential_formulation {
            // Rankine potential averaged over the collocation panel (2×2 Gauss)
            // instead of its centroid value, for near source panels.
            let r = norm(sub(x, src.centroid));
            if r < settings.near_field_ratio * src.radius.max(pi.radius) {
                rankine = rankine_average(&gauss[i], src, &gauss[j], fs, settings);
            }
        }
        let (sys, phi, g) = entries(
            &kv,
            rankine,
            pi.normal,
            src.normal,
            potential_formulation,
            i >= body.n_body,
            e >= body.n_body,
        );
        if want_grad {
            [sys, phi, g[0], g[1], g[2]]
        } else {
            [sys, phi, ZERO, ZERO, ZERO]
        }
    }

    /// The entries of (collocation i, source column e) summed over all images
    /// per parity, with the jump: [parity][system, potential, ∂/∂x, ∂/∂y, ∂/∂z].
    fn general(&self, i: usize, e: usize) -> [[C; 5]; 4] {
        let body = self.body;
        let potential_formulation = self.settings.formulation == Formulation::Potential;
        let (nimg, np) = (body.images.len(), body.n_parities());
        let mut acc = [[ZERO; 5]; 4];
        for m in 0..nimg {
            let t = self.image_entries(i, e, m);
            for (p, a) in acc.iter_mut().enumerate().take(np) {
                let s = body.parity_sign(p, m);
                for (x, y) in a.iter_mut().zip(t) {
                    *x += y * s;
                }
            }
        }
        if i == e && !(potential_formulation && i >= body.n_body) {
            // jump term: +1/2 on body rows (fluid side), −1/2 on lid rows (interior
            // side; the potential formulation's lid rows have none: their diagonal is S)
            let half = if i < body.n_body { 0.5 } else { -0.5 };
            for a in acc.iter_mut().take(np) {
                a[0] += half;
            }
        }
        acc
    }
}

/// Assemble the influence matrices of `body` for the free-surface condition `fs`.
///
/// The matrices are filled in place by parallel tasks that write disjoint
/// elements: one task per pair of 64 × 64 tiles (I, J), I ≤ J, in which pairs
/// that use the one-point rule both ways (`one_point_both_ways`) are
/// evaluated once (reciprocity): G(x_i; c_e) gives the entry (i, e) and, from
/// the source-point gradient, the transposed entry (e, i), G(x_e; c_i) =
/// G(x_i; c_e), ∇_x G(x_e; c_i) = ∇_ξ G(x_i; ξ)|c_e, scaled by the area ratio
/// A_i/A_e; with symmetry planes the same per image R (a reflection in a
/// vertical plane): G(x_e; R c_i) = G(x_i; R c_e), ∇_x G(x_e; R c_i) =
/// R ∇_ξ G(x_i; ξ)|R c_e, when every image of the pair uses the one-point rule.
/// The potential formulation with the S·V_n products fused into the assembly
/// and symmetry planes (or `reciprocity` off) uses one task per block of
/// source columns instead.
pub fn assemble(body: &BemBody, fs: FreeSurface, settings: &SolverSettings) -> Result<Influence> {
    assemble_with_rhs(body, fs, settings, None)
}

/// [`assemble`]; in the potential formulation with the right-hand sides `rhs`
/// (normal velocities per problem and full element, as later given to
/// [`solve`]) the products S·V_n are formed during the assembly and S itself is
/// not stored (one dense matrix and one matrix product less per parity).
pub fn assemble_with_rhs(
    body: &BemBody,
    fs: FreeSurface,
    settings: &SolverSettings,
    rhs: Option<&[Vec<C>]>,
) -> Result<Influence> {
    let ne = body.n_elements();
    let np = body.n_parities();
    let nimg = body.images.len();
    let potential_formulation = settings.formulation == Formulation::Potential;
    if let Some(c) = compression_for(body, settings) {
        return assemble_compressed(body, fs, settings, c);
    }
    let want_grad = settings.velocities && !potential_formulation;
    let table = finite_depth_table(fs, vertices(body));
    let table = table.as_ref();
    // reciprocity: without symmetry planes always; with them in the source
    // formulation and wherever S is stored (the fused S·V_n products of the tiled
    // path are formed for one parity only)
    let reciprocity = settings.reciprocity && (nimg == 1 || rhs.filter(|_| potential_formulation).is_none());
    let gauss: Vec<[([f64; 3], f64); 4]> = body.elements.iter().map(|e| gauss_points_2x2(&e.flat)).collect();
    let mut fused_products: Vec<Mat<C>> = Vec::new();
    let nmat = if want_grad { 5 } else { 2 };
    // potential formulation with known right-hand sides: S·V_n instead of S
    let fused_rhs = rhs.filter(|_| potential_formulation);
    let nr = fused_rhs.map_or(0, |r| r.len());
    let bp: Vec<Mat<C>> = match fused_rhs {
        Some(r) => (0..np).map(|p| parity_rhs(body, r, p, false)).collect(),
        None => Vec::new(),
    };
    // matrices [parity][system, potential (, ∂/∂x, ∂/∂y, ∂/∂z)], written in place
    let store = |k: usize| k != 1 || fused_rhs.is_none();
    let mut mats: Vec<Mat<C>> = (0..np * nmat)
        .map(|q| {
            if store(q % nmat) {
                zeros_in_parallel(ne, ne, "influence matrix")
            } else {
                Ok(Mat::<C>::zeros(0, 0))
            }
        })
        .collect::<Result<_>>()?;
    let out: Vec<Option<SharedColumns>> = mats
        .iter_mut()
        .enumerate()
        .map(|(q, m)| store(q % nmat).then(|| SharedColumns::new(m)))
        .collect();
    let pairs = PairContext {
        body,
        gauss: &gauss,
        fs,
        table,
        settings,
        want_grad,
    };
    // the entries of (collocation i, source column e) over all images, with the jump
    let general = |i: usize, e: usize| pairs.general(i, e);
    // With symmetry planes, the pair (collocation i, source e) and its transpose
    // (e, i) for every image m at once when all its images use the one-point
    // rule both ways: a reflection R_m is an isometry that keeps z, so
    // G(x_e; R_m c_i) = G(R_m x_e; c_i) = G(x_i; R_m c_e) (G symmetric), and
    // ∇_x G(x_e; R_m c_i) = R_m ∇_ξ G(x_i; ξ)|_{R_m c_e}, ∇_ξ likewise with ∇_x:
    // one kernel evaluation per image gives both entries of every parity.
    type PairEntries = ([[C; 5]; 4], [[C; 5]; 4]);
    let images_both_ways = |i: usize, e: usize| -> Option<PairEntries> {
        let pi = &body.elements[i].flat;
        let pe = &body.elements[e].flat;
        if (0..nimg)
            .any(|m| !one_point_both_ways(pi, &body.elements[body.full_index(m, e)].flat, fs, settings))
        {
            return None;
        }
        let (lid_i, lid_e) = (i >= body.n_body, e >= body.n_body);
        let ratio = pi.area / pe.area;
        let mut acc = [[ZERO; 5]; 4];
        let mut acc_t = [[ZERO; 5]; 4];
        for m in 0..nimg {
            let j = body.full_index(m, e);
            let src = &body.elements[j].flat;
            let kv = kernel(pi.centroid, false, src, &gauss[j], fs, table, settings);
            let img = body.images[m];
            let reflect = |v: [C; 3]| [v[0] * (img[0] * ratio), v[1] * (img[1] * ratio), v[2] * ratio];
            let transposed = KernelValue {
                rankine: kv.rankine * ratio,
                wave: kv.wave * ratio,
                grad_field: reflect(kv.grad_source),
                grad_source: reflect(kv.grad_field),
            };
            let n_src_t = body.elements[body.full_index(m, i)].flat.normal;
            let (sys, pot, g) = entries(
                &kv,
                kv.rankine,
                pi.normal,
                src.normal,
                potential_formulation,
                lid_i,
                lid_e,
            );
            let (sys_t, pot_t, gt) = entries(
                &transposed,
                transposed.rankine,
                pe.normal,
                n_src_t,
                potential_formulation,
                lid_e,
                lid_i,
            );
            for p in 0..np {
                let s = body.parity_sign(p, m);
                acc[p][0] += sys * s;
                acc[p][1] += pot * s;
                acc_t[p][0] += sys_t * s;
                acc_t[p][1] += pot_t * s;
                if want_grad {
                    for k in 0..3 {
                        acc[p][2 + k] += g[k] * s;
                        acc_t[p][2 + k] += gt[k] * s;
                    }
                }
            }
        }
        Some((acc, acc_t))
    };
    // SAFETY of `write`: callers write each element once, from one task.
    let write = |i: usize, e: usize, acc: &[[C; 5]; 4]| {
        for (p, a) in acc.iter().enumerate().take(np) {
            for k in 0..nmat {
                if let Some(o) = &out[p * nmat + k] {
                    unsafe { o.set(i, e, a[k]) };
                }
            }
        }
    };
    // one element of the single parity (no symmetry planes): system, potential,
    // gradient (SAFETY as for `write`)
    let write_one = |i: usize, e: usize, sys: C, pot: C, g: &[C; 3]| {
        let values = [sys, pot, g[0], g[1], g[2]];
        for (o, v) in out.iter().zip(values) {
            if let Some(o) = o {
                unsafe { o.set(i, e, v) };
            }
        }
    };
    // the right-hand sides row by row ([parity][e × nr + k]): contiguous per source
    let bp_rows: Vec<Vec<C>> = bp
        .iter()
        .map(|m| (0..ne).flat_map(|e| (0..nr).map(move |k| m[(e, k)])).collect())
        .collect();
    // S_ie · V_n,e of parity p added to row `r` of a partial sum `buf` (nr per
    // row; the symmetry-plane path — the tiled path forms its products per tile)
    let add_rhs = |buf: &mut [C], r: usize, p: usize, e: usize, s_ie: C| {
        let v = &bp_rows[p][e * nr..(e + 1) * nr];
        for (d, b) in buf[r * nr..(r + 1) * nr].iter_mut().zip(v) {
            *d += s_ie * *b;
        }
    };
    if reciprocity {
        // tiles of TILE × TILE; task (I, J), I ≤ J, owns tiles (I, J) and (J, I), so
        // every element is written by exactly one task, and the transposed entries of
        // the reciprocal pairs land in a cache-sized tile instead of across the matrix
        const TILE: usize = 64;
        let nt = ne.div_ceil(TILE);
        let tiles: Vec<(usize, usize)> = (0..nt).flat_map(|a| (a..nt).map(move |b| (a, b))).collect();
        let partial: Vec<(usize, Mat<C>, usize, Mat<C>)> = tiles
            .into_par_iter()
            .map(|(ti, tj)| {
                crate::iterative::clear_upper_simd_state();
                let rows = ti * TILE..((ti + 1) * TILE).min(ne);
                let cols = tj * TILE..((tj + 1) * TILE).min(ne);
                let (r0, c0) = (rows.start, cols.start);
                // the potential matrix's entries of tile (I, J) and, off the
                // diagonal, of tile (J, I), kept for the tile's share of S·V_n
                let (nr_i, nr_j) = if nr == 0 { (0, 0) } else { (rows.len(), cols.len()) };
                let mut s_ij = Mat::<C>::zeros(nr_i, nr_j);
                let mut s_ji =
                    Mat::<C>::zeros(if ti == tj { 0 } else { nr_j }, if ti == tj { 0 } else { nr_i });
                let mut rhs_entry = |row: usize, col: usize, s_rc: C| {
                    if nr == 0 {
                        return;
                    }
                    if rows.contains(&row) {
                        s_ij[(row - r0, col - c0)] = s_rc;
                    } else {
                        s_ji[(row - c0, col - r0)] = s_rc;
                    }
                };
                for e in tj * TILE..((tj + 1) * TILE).min(ne) {
                    let src = &body.elements[e].flat;
                    for i in rows.clone() {
                        if ti == tj && i > e {
                            break; // the diagonal tile: pairs i ≤ e give both entries
                        }
                        if i == e {
                            let g = general(i, e);
                            write(i, e, &g);
                            rhs_entry(i, e, g[0][1]);
                            continue;
                        }
                        let pi = &body.elements[i].flat;
                        if nimg > 1 {
                            let (g, h) = match images_both_ways(i, e) {
                                Some(both) => both,
                                None => (general(i, e), general(e, i)),
                            };
                            write(i, e, &g);
                            write(e, i, &h);
                            continue;
                        }
                        if !one_point_both_ways(pi, src, fs, settings) {
                            let (g, h) = (general(i, e), general(e, i));
                            write(i, e, &g);
                            write(e, i, &h);
                            rhs_entry(i, e, g[0][1]);
                            rhs_entry(e, i, h[0][1]);
                            continue;
                        }
                        let (x, n) = (pi.centroid, pi.normal);
                        let kv = kernel(x, false, src, &gauss[e], fs, table, settings);
                        let (lid_i, lid_e) = (i >= body.n_body, e >= body.n_body);
                        let (sys, pot, g) = entries(
                            &kv,
                            kv.rankine,
                            n,
                            src.normal,
                            potential_formulation,
                            lid_i,
                            lid_e,
                        );
                        // the transposed pair (collocation e, source i): G(x_e; c_i) = G(x_i; c_e),
                        // ∇_x G(x_e; c_i) = ∇_ξ G(x_i; ξ)|c_e, ∇_ξ G(x_e; ξ)|c_i = ∇_x G(x_i; c_e)
                        let ratio = pi.area / src.area;
                        let transposed = KernelValue {
                            rankine: kv.rankine * ratio,
                            wave: kv.wave * ratio,
                            grad_field: kv.grad_source.map(|v| v * ratio),
                            grad_source: kv.grad_field.map(|v| v * ratio),
                        };
                        let (sys_t, pot_t, gt) = entries(
                            &transposed,
                            transposed.rankine,
                            src.normal,
                            n,
                            potential_formulation,
                            lid_e,
                            lid_i,
                        );
                        write_one(i, e, sys, pot, &g);
                        write_one(e, i, sys_t, pot_t, &gt);
                        rhs_entry(i, e, pot);
                        rhs_entry(e, i, pot_t);
                    }
                }
                // the tile's share of S·V_n as two small dense products
                let product = |s_tile: &Mat<C>, first_source: usize| {
                    let mut acc = Mat::<C>::zeros(s_tile.nrows(), nr);
                    if s_tile.nrows() > 0 {
                        faer::linalg::matmul::matmul(
                            acc.as_mut(),
                            faer::Accum::Replace,
                            s_tile.as_ref(),
                            bp[0].subrows(first_source, s_tile.ncols()),
                            C::new(1.0, 0.0),
                            faer::Par::Seq,
                        );
                    }
                    acc
                };
                let (acc_i, acc_j) = (product(&s_ij, c0), product(&s_ji, r0));
                crate::iterative::clear_upper_simd_state();
                (r0, acc_i, c0, acc_j)
            })
            .collect();
        if nr > 0 {
            let mut sb = Mat::<C>::zeros(ne, nr);
            for (r0, acc_i, c0, acc_j) in &partial {
                for (start, acc) in [(*r0, acc_i), (*c0, acc_j)] {
                    for k in 0..acc.ncols() {
                        for q in 0..acc.nrows() {
                            sb[(start + q, k)] += acc[(q, k)];
                        }
                    }
                }
            }
            fused_products.push(sb);
        }
    } else {
        // A fixed split of the elements (not rayon's, which depends on the
        // thread count) and an ordered sum of the parts: the same bits on
        // any number of threads (issue 12: reproducible outputs).
        const PARTS: usize = 16;
        let part_len = ne.div_ceil(PARTS).max(1);
        let parts: Vec<Vec<C>> = (0..ne.div_ceil(part_len))
            .into_par_iter()
            .map(|part| {
                crate::iterative::clear_upper_simd_state();
                let mut acc = vec![ZERO; np * ne * nr];
                for e in part * part_len..((part + 1) * part_len).min(ne) {
                    for i in 0..ne {
                        let g = general(i, e);
                        write(i, e, &g);
                        for (p, gp) in g.iter().enumerate().take(if nr > 0 { np } else { 0 }) {
                            add_rhs(&mut acc[p * ne * nr..], i, p, e, gp[1]);
                        }
                    }
                }
                acc
            })
            .collect();
        let mut acc = vec![ZERO; np * ne * nr];
        for part in &parts {
            for (x, y) in acc.iter_mut().zip(part) {
                *x += *y;
            }
        }
        if nr > 0 {
            for p in 0..np {
                fused_products.push(Mat::from_fn(ne, nr, |i, k| acc[(p * ne + i) * nr + k]));
            }
        }
    }
    drop(out);
    let mut mats = mats.into_iter();
    let mut system = Vec::with_capacity(np);
    let mut potential = Vec::with_capacity(np);
    let mut gradient = Vec::with_capacity(np);
    for _ in 0..np {
        system.push(mats.next().expect("system matrix"));
        potential.push(mats.next().expect("potential matrix"));
        if want_grad {
            gradient.push(std::array::from_fn(|_| mats.next().expect("gradient matrix")));
        }
    }
    let gradient = want_grad.then_some(gradient);
    Ok(Influence {
        system,
        formulation: settings.formulation,
        potential,
        potential_rhs: fused_rhs.map(|_| fused_products),
        gradient,
        iterative_min_unknowns: settings.iterative_min_unknowns,
        gmres_block_jacobi: settings.gmres_block_jacobi,
        compressed: None,
    })
}

/// [`assemble`] with the far interactions compressed ([`Compression`]): the
/// same entries ([`PairContext::general`]), near blocks dense, far blocks by
/// ACA, every matrix of every parity sharing the factors of a block.
fn assemble_compressed(
    body: &BemBody,
    fs: FreeSurface,
    settings: &SolverSettings,
    c: Compression,
) -> Result<Influence> {
    if !(c.tolerance > 0.0
        && c.tolerance < 1.0
        && c.field_tolerance > 0.0
        && c.field_tolerance < 1.0
        && c.eta > 0.0)
    {
        return Err(Error::invalid(
            "compression",
            format!(
                "tolerance {} and field_tolerance {} must be in (0, 1) and eta {} positive",
                c.tolerance, c.field_tolerance, c.eta
            ),
        ));
    }
    let ne = body.n_elements();
    let np = body.n_parities();
    let want_grad = settings.velocities;
    let per_parity = if want_grad { 5 } else { 2 };
    let table = finite_depth_table(fs, vertices(body));
    let gauss: Vec<[([f64; 3], f64); 4]> = body.elements.iter().map(|e| gauss_points_2x2(&e.flat)).collect();
    let pairs = PairContext {
        body,
        gauss: &gauss,
        fs,
        table: table.as_ref(),
        settings,
        want_grad,
    };
    let points: Vec<[f64; 3]> = body.elements[..ne].iter().map(|e| e.flat.centroid).collect();
    let tree = crate::hmatrix::ClusterTree::new(&points, c.leaf_size)?;
    // near blocks: every parity from one evaluation of the pair's images;
    // far blocks: one ACA per parity on its sums, or (split_images) the direct
    // and each image kernel compressed apart and the parities their signed sums
    let split = c.split_images && np > 1;
    let terms = if split { body.images.len() } else { np };
    let h = crate::hmatrix::HMatrix::new_groups(
        tree,
        c.eta,
        c.tolerance,
        per_parity,
        np,
        terms,
        |p, t| match (split, p == t) {
            (true, _) => body.parity_sign(p, t),
            (false, true) => 1.0,
            (false, false) => 0.0,
        },
        |i, e, out| {
            let g = pairs.general(i, e);
            for p in 0..np {
                out[p * per_parity..(p + 1) * per_parity].copy_from_slice(&g[p][..per_parity]);
            }
        },
        |i, e, t, out| match split {
            true => out.copy_from_slice(&pairs.image_entries(i, e, t)[..per_parity]),
            false => out.copy_from_slice(&pairs.general(i, e)[t][..per_parity]),
        },
    );
    let empty = || (0..np).map(|_| Mat::<C>::zeros(0, 0)).collect::<Vec<_>>();
    Ok(Influence {
        system: empty(),
        formulation: settings.formulation,
        potential: empty(),
        potential_rhs: None,
        gradient: None,
        iterative_min_unknowns: settings.iterative_min_unknowns,
        gmres_block_jacobi: settings.gmres_block_jacobi,
        compressed: Some(CompressedInfluence { h, per_parity }),
    })
}

/// The potential at arbitrary field points `points_m` (e.g. on the
/// waterline) of the source solutions `sigma` (per problem, per full element):
/// φ(x) = Σ_J σ_J · (−1/4π)∫∫_J G(x; ξ) dS with the same tiered quadrature as
/// the assembly ([`field_at_points`] without the gradient). Returns `[problem][point]`.
pub fn potential_at_points(
    body: &BemBody,
    fs: FreeSurface,
    settings: &SolverSettings,
    points_m: &[[f64; 3]],
    sigma: &[Vec<C>],
) -> Vec<Vec<C>> {
    field_at_points(body, fs, settings, points_m, sigma)
        .into_iter()
        .map(|problem| problem.into_iter().map(|(phi, _)| phi).collect())
        .collect()
}

/// The 2×2 Gauss points (moved 1e-6 panel radii into the fluid) and weights of
/// every full element, and the disturbance velocity of every problem of the
/// source solution `sol` there: `[problem][element][point]`. The centroid
/// velocity of `sol` is corrected by the panels within the near-field radius
/// directly or through their free-surface image — the own panel, whose tangential velocity
/// varies strongly (logarithmically at its edges), and its neighbours — through
/// their Rankine part 1/r + 1/r′. The rest (the wave part and the distant
/// panels) is smooth across the panel: with `wave` = (k, depth) and
/// [`SolverSettings::near_field_wave_profile`] it is carried from the centroid
/// to the points with the vertical profile of the outgoing waves,
/// Z(z_q)/Z(z_c) for the horizontal and Z′(z_q)/Z′(z_c) for the vertical
/// component ([`kochin_profile`]: e^{k(z_q − z_c)} in deep water), otherwise
/// taken as constant. (Constant, the velocity-squared term of a panel of height
/// Δz misses the e^{2kz} growth of the cross term between the incident wave —
/// exact at the points — and the reflected one: on a wall-sided hull in short
/// waves a 6 % deficit at kΔz = 0.8 that the 4× cancellation with the waterline
/// term turned into +20 % in the oblique-sea sway drift of a box; issue 14 §2.)
/// Used by the near-field drift, whose velocity-squared and motion ×
/// pressure-gradient terms converge much faster with this panel quadrature than
/// with the centroid values (docs/validation/bem.md).
pub fn velocity_at_gauss_points(
    body: &BemBody,
    settings: &SolverSettings,
    sol: &FieldSolution,
    wave: Option<(f64, Option<f64>)>,
) -> Result<GaussVelocities> {
    let vel = sol
        .velocity
        .as_ref()
        .ok_or_else(|| Error::invalid("drift", "the Gauss-point velocities need the centroid velocities"))?;
    let gauss: Vec<[([f64; 3], f64); 4]> = body.elements.iter().map(|e| gauss_points_2x2(&e.flat)).collect();
    let np = sol.sigma.len();
    // per element: its Gauss points and, per problem, the velocity there
    type PanelPoints = ([([f64; 3], f64); 4], Vec<[[C; 3]; 4]>);
    let per_element: Vec<PanelPoints> = (0..body.elements.len())
        .into_par_iter()
        .map(|j| {
            crate::iterative::clear_upper_simd_state();
            let pj = &body.elements[j].flat;
            let lid = j % body.n_elements() >= body.n_body;
            let shift = 1e-6 * pj.radius;
            let off = |x: [f64; 3]| {
                [
                    x[0] + shift * pj.normal[0],
                    x[1] + shift * pj.normal[1],
                    x[2] + shift * pj.normal[2],
                ]
            };
            let pts: [([f64; 3], f64); 4] = std::array::from_fn(|q| (off(gauss[j][q].0), gauss[j][q].1));
            let centre = off(pj.centroid);
            // the smooth part's change from the centroid to each point
            let factor: [[f64; 3]; 4] = match wave {
                Some((k, depth)) if settings.near_field_wave_profile && !lid => {
                    let zc = pj.centroid[2];
                    let (h0, v0) = (kochin_profile(k, depth, zc), kochin_profile_dz(k, depth, zc));
                    std::array::from_fn(|q| {
                        let zq = pts[q].0[2];
                        let fh = kochin_profile(k, depth, zq) / h0;
                        let fv = if v0.abs() > 1e-300 {
                            kochin_profile_dz(k, depth, zq) / v0
                        } else {
                            fh
                        };
                        [fh, fh, fv]
                    })
                }
                _ => [[1.0; 3]; 4],
            };
            let mut u: Vec<[[C; 3]; 4]> = (0..np)
                .map(|p| std::array::from_fn(|q| std::array::from_fn(|c| vel[p][j][c] * factor[q][c])))
                .collect();
            for (i, el) in body.elements.iter().enumerate() {
                // the panels whose own singular part varies across panel j: the
                // direct and free-surface image distance within the near-field radius
                // (the bed image is smooth here unless the body stands on the bed)
                if lid
                    || i != j && one_point_both_ways(pj, &el.flat, FreeSurface::InfiniteFrequency, settings)
                {
                    continue;
                }
                // the Rankine part 1/r + 1/r′ only (ZeroFrequency: the image sign of
                // any finite frequency); the wave part is smooth across the panel
                let rankine = FreeSurface::ZeroFrequency;
                let g0 = kernel(centre, false, &el.flat, &gauss[i], rankine, None, settings).grad_field;
                for (q, (x, _)) in pts.iter().enumerate() {
                    let gq = kernel(*x, false, &el.flat, &gauss[i], rankine, None, settings).grad_field;
                    for (p, up) in u.iter_mut().enumerate() {
                        let s = sol.sigma[p][i];
                        for c in 0..3 {
                            up[q][c] += s * (gq[c] - factor[q][c] * g0[c]);
                        }
                    }
                }
            }
            (pts, u)
        })
        .collect();
    let points = per_element.iter().map(|(p, _)| *p).collect();
    let velocity = (0..np)
        .map(|p| per_element.iter().map(|(_, u)| u[p]).collect())
        .collect();
    Ok(GaussVelocities { points, velocity })
}

/// Panel Gauss points and the disturbance velocity there ([`velocity_at_gauss_points`]).
#[derive(Debug, Clone)]
pub struct GaussVelocities {
    /// Per full element: 4 × (point, weight); the weights sum to the panel area.
    pub points: Vec<[([f64; 3], f64); 4]>,
    /// `[problem][element][point]`.
    pub velocity: Vec<Vec<[[C; 3]; 4]>>,
}

/// The disturbance potential and its gradient at field points `points_m` (in
/// the fluid, off the body) of the source solutions `sigma`: `[problem][point]`.
pub fn field_at_points(
    body: &BemBody,
    fs: FreeSurface,
    settings: &SolverSettings,
    points_m: &[[f64; 3]],
    sigma: &[Vec<C>],
) -> Vec<Vec<(C, [C; 3])>> {
    let gauss: Vec<[([f64; 3], f64); 4]> = body.elements.iter().map(|e| gauss_points_2x2(&e.flat)).collect();
    let table = finite_depth_table(fs, vertices(body).chain(points_m));
    let table = table.as_ref();
    let per_point: Vec<Vec<(C, [C; 3])>> = points_m
        .par_iter()
        .map(|&x| {
            crate::iterative::clear_upper_simd_state();
            let mut acc = vec![(ZERO, [ZERO; 3]); sigma.len()];
            for (j, (el, g)) in body.elements.iter().zip(&gauss).enumerate() {
                let kv = kernel(x, false, &el.flat, g, fs, table, settings);
                let pot = kv.wave + kv.rankine;
                for (a, s) in acc.iter_mut().zip(sigma) {
                    let q = s[j];
                    a.0 += pot * q;
                    for c in 0..3 {
                        a.1[c] += kv.grad_field[c] * q;
                    }
                }
            }
            acc
        })
        .collect();
    (0..sigma.len())
        .map(|p| per_point.iter().map(|v| v[p]).collect())
        .collect()
}

/// [`field_at_points`] with the operator (points × full elements, the same
/// entries: potential and gradient) applied block by block, the far blocks by
/// ACA at `c.field_tolerance` ([`crate::hmatrix::compressed_product`]; a
/// cluster tree on the points and one on the element centroids, admissibility
/// `c.eta`), the near blocks dense, without being stored: for the field of
/// known densities at many points (the double-body flow's free-surface sheet,
/// [`crate::forward_speed::free_surface_forcing`]). The dense sum if a tree
/// cannot be built (a point not finite, leaf size 0). `[problem][point]`.
pub(crate) fn field_at_points_compressed(
    body: &BemBody,
    fs: FreeSurface,
    settings: &SolverSettings,
    points_m: &[[f64; 3]],
    sigma: &[Vec<C>],
    c: &Compression,
) -> Vec<Vec<(C, [C; 3])>> {
    let centroids: Vec<[f64; 3]> = body.elements.iter().map(|e| e.flat.centroid).collect();
    let (Ok(rows), Ok(cols)) = (
        crate::hmatrix::ClusterTree::new(points_m, c.leaf_size),
        crate::hmatrix::ClusterTree::new(&centroids, c.leaf_size),
    ) else {
        return field_at_points(body, fs, settings, points_m, sigma);
    };
    let gauss: Vec<[([f64; 3], f64); 4]> = body.elements.iter().map(|e| gauss_points_2x2(&e.flat)).collect();
    let table = finite_depth_table(fs, vertices(body).chain(points_m));
    let table = table.as_ref();
    let entry = |i: usize, j: usize, out: &mut [C]| {
        let kv = kernel(
            points_m[i],
            false,
            &body.elements[j].flat,
            &gauss[j],
            fs,
            table,
            settings,
        );
        out[0] = kv.wave + kv.rankine;
        out[1..].copy_from_slice(&kv.grad_field);
    };
    let x = Mat::<C>::from_fn(body.elements.len(), sigma.len(), |j, k| sigma[k][j]);
    let v = crate::hmatrix::compressed_product(&rows, &cols, c.eta, c.field_tolerance, 4, entry, None, &x);
    (0..sigma.len())
        .map(|k| {
            (0..points_m.len())
                .map(|i| (v[0][(i, k)], [v[1][(i, k)], v[2][(i, k)], v[3][(i, k)]]))
                .collect()
        })
        .collect()
}

/// The compression settings the assembly of `body` uses ([`SolverSettings::compression`]:
/// source formulation, at least `min_unknowns` and the GMRES threshold of
/// elements per parity), None for the dense path.
pub(crate) fn compression_for(body: &BemBody, settings: &SolverSettings) -> Option<Compression> {
    let ne = body.n_elements();
    settings.compression.filter(|c| {
        settings.formulation == Formulation::Source
            && ne >= c.min_unknowns.max(settings.iterative_min_unknowns)
    })
}

/// Field points on panels: four per panel (its 2×2 Gauss points, moved off
/// it into the fluid), with the panel's centre (moved the same way) and radius.
pub(crate) struct PanelPoints {
    /// Point 4g + q is point q of panel g.
    pub points_m: Vec<[f64; 3]>,
    pub centres_m: Vec<[f64; 3]>,
    pub radii_m: Vec<f64>,
}

/// ∇_x of [`kernel`] of source panel `p` at `points` (some of the four points
/// of one field panel with centre `centre` and radius `radius_m`) into `out`.
/// With [`SolverSettings::gauss_velocity_wave_centroid_ratio`] M, and the
/// source's free-surface image r′ ≥ M·radius from the centre, the wave part is
/// evaluated at the centre alone, with its second derivatives, and carried to
/// each point x_q by the first-order Taylor step ∇G_w(x_q) ≈ ∇G_w(c) +
/// ∇∇G_w(c)·(x_q − c) ([`kernel_wave_taylor`]); the Rankine part is evaluated
/// at every point. The step's error is ≤ ½a²·max|∇³G_w| (a the radius):
/// relative to the wave part's gradient ≈ ½(a/r′)² from its logarithmic
/// free-surface part 2K ln(r′ + |z + ζ|) and ≈ ½(Ka)² (k₀a, a/h in finite
/// depth) from the smooth rest — against the constant-over-the-panel wave
/// part's a/r′ and Ka, whose second-order effect on the velocity-squared term
/// was the 6 % deficit of docs/theory/bem.md §5 on a box in short waves.
/// The smooth part's ½(ka)² would grow to several per cent in short waves
/// (a box barge at 7.7 panels per wavelength, ka = 0.58: near drift +0.7 to
/// +1.3 %, the yaw moment −14 %; docs/performance.md), so the step is taken
/// only on panels with ka ≤ [`TAYLOR_MAX_KA`]. Where it is not taken (short
/// waves, other free surfaces, finite depth from R = 2h on, a source point
/// right below the centre) every point gets the full kernel.
#[allow(clippy::too_many_arguments)]
#[inline]
fn panel_point_gradients(
    points: &[[f64; 3]],
    centre: [f64; 3],
    radius_m: f64,
    p: &crate::rankine::FlatPanel,
    gauss: &[([f64; 3], f64); 4],
    fs: FreeSurface,
    table: Option<&FiniteDepthTable>,
    settings: &SolverSettings,
    out: &mut [[C; 3]],
) {
    let k_rad_m = match fs {
        FreeSurface::Deep {
            wave_number_rad_m, ..
        } => wave_number_rad_m,
        FreeSurface::Finite { .. } => table.map_or(f64::INFINITY, |t| t.k0_rad_m()),
        _ => f64::INFINITY,
    };
    let taylor = settings
        .gauss_velocity_wave_centroid_ratio
        .filter(|m| {
            k_rad_m * radius_m <= TAYLOR_MAX_KA
                && norm(sub([centre[0], centre[1], -centre[2]], p.centroid)) >= m * radius_m
        })
        .and_then(|_| kernel_wave_taylor(centre, p, gauss, fs, table, settings));
    let Some((w, h)) = taylor else {
        for (o, &x) in out.iter_mut().zip(points) {
            *o = kernel(x, false, p, gauss, fs, table, settings).grad_field;
        }
        return;
    };
    for (o, &x) in out.iter_mut().zip(points) {
        let r = kernel_rankine(x, false, p, gauss, fs, settings).grad_field;
        let d = sub(x, centre);
        let hd = [
            h[0] * d[0] + h[1] * d[1] + h[2] * d[2],
            h[1] * d[0] + h[3] * d[1] + h[4] * d[2],
            h[2] * d[0] + h[4] * d[1] + h[5] * d[2],
        ];
        *o = std::array::from_fn(|c| C::new(r[c], 0.0) + w[c] + hd[c]);
    }
}

/// The largest k·a (k the wave number, K deep or k₀, a the field panel's
/// radius) at which `panel_point_gradients` takes the wave part's Taylor
/// step: its smooth error ½(k d)² at the Gauss points' offsets d ≈ 0.6a is
/// ≤ 1.2 % of the wave part there.
pub const TAYLOR_MAX_KA: f64 = 0.25;

/// The wave part of [`kernel`]'s ∇_x at `x` and its Hessian with respect to
/// x, [xx, xy, xz, yy, yz, zz], with the same source quadrature as
/// [`kernel_wave`]: in deep water ([`deep::wave_part_second_derivatives`]) and
/// in finite depth where the table holds the second derivatives
/// ([`FiniteDepthTable::wave_part_with_second_derivatives`], R < 2h); None
/// otherwise, and for a source point within 10⁻⁹ radii horizontally of x.
/// In cylindrical variables (n the horizontal unit vector from the source
/// point): ∂²/∂xᵢ∂xⱼ = G_RR nᵢnⱼ + (G_R/R)(δᵢⱼ − nᵢnⱼ), ∂²/∂xᵢ∂z = G_Rz nᵢ.
fn kernel_wave_taylor(
    x: [f64; 3],
    p: &crate::rankine::FlatPanel,
    gauss: &[([f64; 3], f64); 4],
    fs: FreeSurface,
    table: Option<&FiniteDepthTable>,
    settings: &SolverSettings,
) -> Option<([C; 3], [C; 6])> {
    let c = p.centroid;
    let near = settings.near_field_ratio * p.radius;
    let ri = norm(sub([x[0], x[1], -x[2]], c));
    let centroid_rule = [(c, p.area)];
    let use_gauss = settings.wave_quadrature_points > 1
        && (ri < near
            || fs
                .depth_m()
                .is_some_and(|h| norm(sub([x[0], x[1], -2.0 * h - x[2]], c)) < near));
    let points: &[([f64; 3], f64)] = if use_gauss { gauss } else { &centroid_rule };
    let f = -1.0 / (4.0 * PI);
    let (mut grad, mut hess) = ([ZERO; 3], [ZERO; 6]);
    for &(q, w) in points {
        let dq = sub(x, q);
        let rh = (dq[0] * dq[0] + dq[1] * dq[1]).sqrt();
        if rh < 1e-9 * p.radius {
            return None;
        }
        let (g_r, g_z, [g_rr, g_rz, g_zz]) = match fs {
            FreeSurface::Deep {
                wave_number_rad_m: k, ..
            } => {
                let v = x[2] + q[2];
                let wp = deep::wave_part(k, rh, v);
                (
                    wp.dg_dr,
                    wp.dg_dv,
                    deep::wave_part_second_derivatives(k, rh, v, &wp),
                )
            }
            FreeSurface::Finite { .. } => {
                let (wp, second) = table?.wave_part_with_second_derivatives(rh, x[2], q[2])?;
                (wp.dg_dr, wp.dg_dz, second)
            }
            _ => return None,
        };
        let s = f * w;
        let (nx, ny) = (dq[0] / rh, dq[1] / rh);
        let g_r_over_r = g_r / rh;
        grad[0] += g_r * (s * nx);
        grad[1] += g_r * (s * ny);
        grad[2] += g_z * s;
        hess[0] += (g_rr * (nx * nx) + g_r_over_r * (1.0 - nx * nx)) * s;
        hess[1] += (g_rr - g_r_over_r) * (nx * ny * s);
        hess[2] += g_rz * (nx * s);
        hess[3] += (g_rr * (ny * ny) + g_r_over_r * (1.0 - ny * ny)) * s;
        hess[4] += g_rz * (ny * s);
        hess[5] += g_zz * s;
    }
    Some((grad, hess))
}

/// The disturbance velocity at the panel points `panels` of the source
/// solutions `sigma` (per problem, per full element): the gradient of
/// [`field_at_points`] ([`panel_point_gradients`]), `[problem][point]`. With
/// compression ([`compression_for`]) the operator (points × full elements, the
/// same entries) is applied block by block, the far blocks by ACA
/// ([`crate::hmatrix::compressed_product`]; a cluster tree on the points and
/// one on the element centroids; their entries point by point), without being
/// stored.
pub(crate) fn velocity_at_points(
    body: &BemBody,
    fs: FreeSurface,
    settings: &SolverSettings,
    panels: &PanelPoints,
    sigma: &[Vec<C>],
) -> Vec<Vec<[C; 3]>> {
    let points_m = &panels.points_m;
    let gauss: Vec<[([f64; 3], f64); 4]> = body.elements.iter().map(|e| gauss_points_2x2(&e.flat)).collect();
    let table = finite_depth_table(fs, vertices(body).chain(points_m));
    let table = table.as_ref();
    // the gradients of element j at the points `ii` of one panel g
    let at_panel = |g: usize, ii: &[usize], j: usize, out: &mut [[C; 3]]| {
        let mut x = [[0.0; 3]; 4];
        for (xq, &i) in x.iter_mut().zip(ii) {
            *xq = points_m[i];
        }
        let el = &body.elements[j].flat;
        let (c, r) = (panels.centres_m[g], panels.radii_m[g]);
        panel_point_gradients(&x[..ii.len()], c, r, el, &gauss[j], fs, table, settings, out);
    };
    let Some(c) = compression_for(body, settings) else {
        return velocity_at_points_dense(body, points_m.len(), sigma, &at_panel);
    };
    let centroids: Vec<[f64; 3]> = body.elements.iter().map(|e| e.flat.centroid).collect();
    // the trees fail only for settings the compressed assembly already refused
    // (leaf size 0) or for points that are not finite: then the dense sum
    let (Ok(rows), Ok(cols)) = (
        crate::hmatrix::ClusterTree::new(points_m, c.leaf_size),
        crate::hmatrix::ClusterTree::new(&centroids, c.leaf_size),
    ) else {
        return velocity_at_points_dense(body, points_m.len(), sigma, &at_panel);
    };
    let x = Mat::<C>::from_fn(body.elements.len(), sigma.len(), |j, k| sigma[k][j]);
    let entry = |i: usize, j: usize, out: &mut [C]| {
        let el = &body.elements[j].flat;
        out.copy_from_slice(&kernel(points_m[i], false, el, &gauss[j], fs, table, settings).grad_field);
    };
    // a near block by panels: the rows of one panel share its wave part
    let near_block = |ri: &[usize], ci: &[usize], a: &mut Mat<C>| {
        let m = ri.len();
        let mut order: Vec<usize> = (0..m).collect();
        order.sort_by_key(|&ii| ri[ii]);
        let runs: Vec<&[usize]> = order.chunk_by(|&a, &b| ri[a] / 4 == ri[b] / 4).collect();
        let points: Vec<[usize; 4]> = runs
            .iter()
            .map(|run| std::array::from_fn(|q| run.get(q).map_or(0, |&ii| ri[ii])))
            .collect();
        let mut out = [[ZERO; 3]; 4];
        for (jj, &j) in ci.iter().enumerate() {
            for (run, pts) in runs.iter().zip(&points) {
                at_panel(pts[0] / 4, &pts[..run.len()], j, &mut out[..run.len()]);
                for (&ii, o) in run.iter().zip(&out) {
                    for (p, v) in o.iter().enumerate() {
                        a[(p * m + ii, jj)] = *v;
                    }
                }
            }
        }
    };
    let v = crate::hmatrix::compressed_product(
        &rows,
        &cols,
        c.eta,
        c.field_tolerance,
        3,
        entry,
        Some(&near_block),
        &x,
    );
    (0..sigma.len())
        .map(|k| {
            (0..points_m.len())
                .map(|i| [v[0][(i, k)], v[1][(i, k)], v[2][(i, k)]])
                .collect()
        })
        .collect()
}

/// The gradients of element j at some points of panel g:
/// `at_panel(g, points, j, out)` ([`panel_point_gradients`]).
type PanelGradients<'a> = dyn Fn(usize, &[usize], usize, &mut [[C; 3]]) + Sync + 'a;

/// [`velocity_at_points`] without compression: every panel's points from
/// every element (`at_panel(g, points, j, out)`), panels in parallel.
fn velocity_at_points_dense(
    body: &BemBody,
    n_points: usize,
    sigma: &[Vec<C>],
    at_panel: &PanelGradients<'_>,
) -> Vec<Vec<[C; 3]>> {
    let per_panel: Vec<Vec<[[C; 3]; 4]>> = (0..n_points.div_ceil(4))
        .into_par_iter()
        .map(|g| {
            crate::iterative::clear_upper_simd_state();
            let pts: Vec<usize> = (4 * g..(4 * g + 4).min(n_points)).collect();
            let mut acc = vec![[[ZERO; 3]; 4]; sigma.len()];
            let mut out = [[ZERO; 3]; 4];
            for j in 0..body.elements.len() {
                at_panel(g, &pts, j, &mut out[..pts.len()]);
                for (a, s) in acc.iter_mut().zip(sigma) {
                    let q = s[j];
                    for (aq, o) in a.iter_mut().zip(&out) {
                        for c in 0..3 {
                            aq[c] += o[c] * q;
                        }
                    }
                }
            }
            acc
        })
        .collect();
    (0..sigma.len())
        .map(|p| (0..n_points).map(|i| per_panel[i / 4][p][i % 4]).collect())
        .collect()
}

/// The solution of several boundary-value problems on the full surface.
#[derive(Debug, Clone)]
pub struct FieldSolution {
    /// Single-layer density per full element (body and lid), per problem: the
    /// source strength σ (source formulation) or the normal velocity ∂φ/∂n
    /// (potential formulation, where φ = ∫ ∂φ/∂n Γ − ∫ φ ∂Γ/∂n_ξ).
    pub sigma: Vec<Vec<C>>,
    /// Double-layer density per full element, per problem: φ itself in the
    /// potential formulation (the representation above), None for sources.
    pub dipole: Option<Vec<Vec<C>>>,
    /// Potential at the full elements' collocation points, per problem.
    pub potential: Vec<Vec<C>>,
    /// Fluid velocity (disturbance part) at the collocation points, per problem.
    pub velocity: Option<Vec<Vec<[C; 3]>>>,
}

/// The parity-`p` component of the right-hand sides `rhs[k][J]` on the stored
/// elements (ne × problems; lid rows 0 unless `lid_rows`).
fn parity_rhs(body: &BemBody, rhs: &[Vec<C>], p: usize, lid_rows: bool) -> Mat<C> {
    let ne = body.n_elements();
    let nimg = body.images.len();
    Mat::from_fn(ne, rhs.len(), |e, k| {
        if e >= body.n_body && !lid_rows {
            return ZERO;
        }
        let mut s = ZERO;
        for m in 0..nimg {
            s += rhs[k][body.full_index(m, e)] * body.parity_sign(p, m);
        }
        s / nimg as f64
    })
}

/// How one parity's system was solved ([`solve_logged`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParitySolve {
    /// The parity (0 without symmetry planes).
    pub parity: usize,
    /// Unknowns of the parity's system (stored elements).
    pub unknowns: usize,
    /// Right-hand sides solved together (one block).
    pub right_hand_sides: usize,
    /// Block GMRES: its matrix × block products (`None`: the dense LU, below
    /// [`SolverSettings::iterative_min_unknowns`] or after GMRES did not converge).
    pub gmres_iterations: Option<usize>,
    /// The largest relative residual ‖b − Ax‖/‖b‖ GMRES reached (`None` for the LU).
    pub gmres_relative_residual: Option<f64>,
    /// Blocks of GMRES's block-Jacobi preconditioner (0: none;
    /// [`SolverSettings::gmres_block_jacobi`]).
    pub preconditioner_blocks: usize,
}

impl std::fmt::Display for ParitySolve {
    /// One line: the parity, its size, and how it was solved.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "parity {}: {} unknowns, {} right-hand sides, GMRES iterations {:?} (residual {:?}), preconditioner blocks {}",
            self.parity,
            self.unknowns,
            self.right_hand_sides,
            self.gmres_iterations,
            self.gmres_relative_residual,
            self.preconditioner_blocks
        )
    }
}

/// Relative residual to which block GMRES solves ([`solve`]): far below the
/// discretisation error.
pub const GMRES_RELATIVE_TOLERANCE: f64 = 1e-7;

/// Solve for the right-hand sides `rhs[k][J]` (normal velocity at full body
/// element J; lid rows are set to 0 internally). One LU or one block GMRES
/// per parity ([`solve_logged`], which also says which and how many iterations).
pub fn solve(body: &BemBody, inf: &Influence, rhs: &[Vec<C>]) -> Result<FieldSolution> {
    solve_logged(body, inf, rhs).map(|(sol, _)| sol)
}

/// [`solve`], with how each parity was solved (issue 14 §3: the GMRES
/// iteration counts).
pub fn solve_logged(
    body: &BemBody,
    inf: &Influence,
    rhs: &[Vec<C>],
) -> Result<(FieldSolution, Vec<ParitySolve>)> {
    solve_rows(body, inf, rhs, false)
}

/// [`solve`] with the lid rows' right-hand sides taken as given (the source
/// formulation's interior condition ∂φ/∂n = rhs below the lid, instead of 0):
/// the O(τ) solve's lid-row studies (zero, what [`solve`] imposes, by default;
/// [`crate::forward_speed`], docs/theory/bem.md §7).
pub(crate) fn solve_with_lid_rows(body: &BemBody, inf: &Influence, rhs: &[Vec<C>]) -> Result<FieldSolution> {
    if inf.formulation != Formulation::Source {
        return Err(Error::invalid(
            "formulation",
            "lid-row right-hand sides are defined for the source formulation only",
        ));
    }
    solve_rows(body, inf, rhs, true).map(|(sol, _)| sol)
}

fn solve_rows(
    body: &BemBody,
    inf: &Influence,
    rhs: &[Vec<C>],
    lid_rows: bool,
) -> Result<(FieldSolution, Vec<ParitySolve>)> {
    let potential_formulation = inf.formulation == Formulation::Potential;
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
    let has_grad = inf.gradient.is_some() || inf.compressed.as_ref().is_some_and(|c| c.per_parity == 5);
    if let Some(c) = &inf.compressed {
        if c.h.len() != body.n_parities() || c.h.iter().any(|h| h.n() != ne || h.q() != c.per_parity) {
            return Err(Error::invalid(
                "compression",
                "the compressed matrices were assembled for another body",
            ));
        }
    }
    let mut velocity = has_grad.then(|| vec![vec![[ZERO; 3]; nf]; nr]);
    let mut log = Vec::with_capacity(body.n_parities());
    for p in 0..body.n_parities() {
        let b = parity_rhs(body, rhs, p, lid_rows);
        // potential formulation: (½I + D) φ − S_L μ = S V_n on the body and
        // −D φ + S_L μ = −S V_n on the lid (module docs)
        let b = if potential_formulation {
            let mut sb = match &inf.potential_rhs {
                Some(products) => {
                    let q = &products[p];
                    if q.nrows() != ne || q.ncols() != nr {
                        return Err(Error::invalid(
                            "rhs",
                            "the right-hand sides differ from those given to assemble_with_rhs",
                        ));
                    }
                    q.clone()
                }
                None => crate::iterative::par_matmul(&inf.potential[p], &b),
            };
            for e in body.n_body..ne {
                for k in 0..nr {
                    sb[(e, k)] = -sb[(e, k)];
                }
            }
            sb
        } else {
            b
        };
        let compressed = inf.compressed.as_ref();
        // the system's products: compressed or dense
        let system_apply = |v: &Mat<C>| match compressed {
            Some(c) => c.h[p].apply_to(0, v),
            None => crate::iterative::par_matmul(&inf.system[p], v),
        };
        let x = {
            let mut blocks = 0;
            let it = (ne >= inf.iterative_min_unknowns)
                .then(|| {
                    // lid rows (jump −½) sign-flipped: one eigenvalue cluster at ½
                    let sign: Vec<f64> = (0..ne)
                        .map(|e| {
                            if e >= body.n_body && !potential_formulation {
                                -1.0
                            } else {
                                1.0
                            }
                        })
                        .collect();
                    let points: Vec<[f64; 3]> = body.elements[..ne].iter().map(|e| e.flat.centroid).collect();
                    let m = (inf.gmres_block_jacobi > 0)
                        .then(|| match compressed {
                            Some(c) => crate::preconditioner::BlockJacobi::from_blocks(
                                &sign,
                                &points,
                                inf.gmres_block_jacobi,
                                |rows| c.h[p].submatrix(0, rows).ok(),
                            ),
                            None => crate::preconditioner::BlockJacobi::new(
                                &inf.system[p],
                                &sign,
                                &points,
                                inf.gmres_block_jacobi,
                            ),
                        })
                        .flatten();
                    blocks = m.as_ref().map_or(0, |m| m.n_blocks());
                    crate::iterative::gmres_operator(
                        system_apply,
                        &b,
                        &sign,
                        m.as_ref(),
                        GMRES_RELATIVE_TOLERANCE,
                        60,
                        300,
                    )
                })
                .filter(|r| r.converged);
            log.push(ParitySolve {
                parity: p,
                unknowns: ne,
                right_hand_sides: nr,
                gmres_iterations: it.as_ref().map(|r| r.iterations),
                gmres_relative_residual: it.as_ref().map(|r| r.relative_residual),
                preconditioner_blocks: if it.is_some() { blocks } else { 0 },
            });
            match (it, compressed) {
                (Some(r), _) => r.x,
                (None, Some(c)) => {
                    // GMRES did not converge: the dense LU of the same
                    // (decompressed) matrix, as the dense path falls back
                    // (its N² storage is what the cost check allowed for).
                    let all: Vec<usize> = (0..ne).collect();
                    let dense = c.h[p].submatrix(0, &all)?;
                    crate::iterative::faer_sequential(|| dense.partial_piv_lu().solve(&b))
                }
                (None, None) => {
                    crate::iterative::faer_sequential(|| inf.system[p].partial_piv_lu().solve(&b))
                }
            }
        };
        if !x
            .col_iter()
            .all(|c| c.iter().all(|v| v.re.is_finite() && v.im.is_finite()))
        {
            return Err(Error::invalid("bem", "the boundary-integral system is singular"));
        }
        let phi = match compressed {
            _ if potential_formulation => x.clone(),
            Some(c) => c.h[p].apply_to(1, &x),
            None => crate::iterative::par_matmul(&inf.potential[p], &x),
        };
        let product = |k: usize| match (compressed, inf.gradient.as_ref()) {
            (Some(c), _) => c.h[p].apply_to(2 + k, &x),
            (None, Some(g)) => crate::iterative::par_matmul(&g[p][k], &x),
            (None, None) => Mat::<C>::zeros(0, 0),
        };
        let grad = has_grad.then(|| {
            let mut out: [Mat<C>; 3] = std::array::from_fn(product);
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
                    if !potential_formulation {
                        sigma[k][j] += x[(e, k)] * s;
                    }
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
    let dipole = if potential_formulation {
        // single layer: V_n on the body, the lid's μ; double layer: φ on the body
        let mut mu = rhs.to_vec();
        for m in 0..nimg {
            for e in body.n_body..ne {
                let j = body.full_index(m, e);
                for k in 0..nr {
                    mu[k][j] = potential[k][j];
                    potential[k][j] = ZERO;
                }
            }
        }
        sigma = mu;
        Some(potential.clone())
    } else {
        None
    };
    Ok((
        FieldSolution {
            sigma,
            dipole,
            potential,
            velocity,
        },
        log,
    ))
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

/// d/dζ of [`kochin_profile`].
fn kochin_profile_dz(k: f64, depth_m: Option<f64>, zeta: f64) -> f64 {
    match depth_m {
        None => k * (k * zeta).exp(),
        Some(h) => {
            let z = zeta.clamp(-h, 0.0);
            k * (k * z).exp() * (1.0 - (-2.0 * k * (z + h)).exp()) / (1.0 + (-2.0 * k * h).exp())
        }
    }
}

/// Kochin functions H(θ) of solutions as matrix products,
/// H(θ_t) = Σ_J E_tJ σ_J + Σ_J E^d_tJ μ_J with σ, μ the single- and
/// double-layer densities of a [`FieldSolution`]:
///
/// ```text
/// E_tJ   = ∫∫_J ψ_t dS,     E^d_tJ = −∫∫_J ∂ψ_t/∂n dS,
/// ψ_t(ξ) = Z(ζ) e^{ik(ξ cos θ_t + η sin θ_t)},
/// ```
///
/// the panel integrals by the centroid rule A_J ψ_t(ξ_J) (error O((kΔ)²) on a
/// panel of size Δ), or with `gauss_points` by the 2×2 Gauss rule of
/// [`gauss_points_2x2`] (error O((kΔ)⁴); [`SolverSettings::kochin_gauss_points`]).
///
/// Z the vertical profile ([`kochin_profile`]: e^{Kζ} deep, cosh k₀(ζ+h)/cosh k₀h
/// in depth h), so that in deep water the far field is
/// φ ~ (iK/2) √(2/(πKρ)) e^{iπ/4} e^{Kz} e^{−iKρ} H(θ) for φ = ∫σΓ − ∫μ ∂Γ/∂n_ξ.
/// With `derivative` the matrices of dH/dθ instead.
pub struct KochinOperator {
    single: Mat<C>,
    dipole: Option<Mat<C>>,
}

impl KochinOperator {
    /// The operator at `angles_rad`; the double-layer matrix only if `with_dipole`.
    pub fn new(
        body: &BemBody,
        k: f64,
        depth_m: Option<f64>,
        angles_rad: &[f64],
        with_dipole: bool,
        derivative: bool,
        gauss_points: bool,
    ) -> Self {
        let nf = body.elements.len();
        let trig: Vec<(f64, f64)> = angles_rad.iter().map(|t| t.sin_cos()).collect();
        // per element: [single; dipole] entries at every angle
        let columns: Vec<Vec<(C, C)>> = body
            .elements
            .par_iter()
            .map(|el| {
                let n = el.flat.normal;
                let points: Vec<([f64; 3], f64)> = if gauss_points {
                    gauss_points_2x2(&el.flat).to_vec()
                } else {
                    vec![(el.flat.centroid, el.flat.area)]
                };
                let profile: Vec<(f64, f64)> = points
                    .iter()
                    .map(|(q, _)| {
                        (
                            kochin_profile(k, depth_m, q[2]),
                            kochin_profile_dz(k, depth_m, q[2]),
                        )
                    })
                    .collect();
                trig.iter()
                    .map(|&(st, ct)| {
                        let (mut single, mut dipole) = (C::new(0.0, 0.0), C::new(0.0, 0.0));
                        for (&(c, a), &(z, dz)) in points.iter().zip(&profile) {
                            let e = C::from_polar(1.0, k * (c[0] * ct + c[1] * st));
                            let s = e * (a * z);
                            // ∂ψ/∂n = (Z′ n_z + ik Z (n_x cos θ + n_y sin θ)) e^{...}
                            let dpsi = e * C::new(dz * n[2], k * z * (n[0] * ct + n[1] * st));
                            let d = -dpsi * a;
                            if derivative {
                                let dphase = C::new(0.0, k * (-c[0] * st + c[1] * ct));
                                let ddpsi = e * C::new(0.0, k * z * (-n[0] * st + n[1] * ct));
                                single += s * dphase;
                                dipole += d * dphase - ddpsi * a;
                            } else {
                                single += s;
                                dipole += d;
                            }
                        }
                        (single, dipole)
                    })
                    .collect()
            })
            .collect();
        let nt = angles_rad.len();
        let single = Mat::from_fn(nt, nf, |t, j| columns[j][t].0);
        let dipole = with_dipole.then(|| Mat::from_fn(nt, nf, |t, j| columns[j][t].1));
        KochinOperator { single, dipole }
    }

    /// H (angles × problems) of every problem of `sol`.
    pub fn apply(&self, sol: &FieldSolution) -> Mat<C> {
        let nf = self.single.ncols();
        let s = Mat::<C>::from_fn(nf, sol.sigma.len(), |j, p| sol.sigma[p][j]);
        let mut h = crate::iterative::par_matmul(&self.single, &s);
        if let (Some(d), Some(mu)) = (self.dipole.as_ref(), sol.dipole.as_ref()) {
            let m = Mat::<C>::from_fn(nf, mu.len(), |j, p| mu[p][j]);
            h += crate::iterative::par_matmul(d, &m);
        }
        h
    }
}

/// The matrix E (angles × full elements) with H(θ_t) = Σ_J E_tJ σ_J the
/// Kochin function of a source solution ([`KochinOperator`] without dipoles).
pub fn kochin_matrix(body: &BemBody, k: f64, depth_m: Option<f64>, angles_rad: &[f64]) -> Mat<C> {
    KochinOperator::new(body, k, depth_m, angles_rad, false, false, true).single
}

/// Dot product helper for callers.
pub fn dot3(a: [f64; 3], b: [f64; 3]) -> f64 {
    dot(a, b)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A matrix whose size does not fit in the address space is an error
    /// naming the bytes, not a panic (issue 12 §2).
    #[test]
    fn impossible_matrix_is_an_error() {
        let e = zeros_in_parallel(1 << 31, 1 << 31, "influence matrix")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("influence matrix") && e.contains("fewer panels"),
            "{e}"
        );
    }

    /// The single-layer Kochin function of a unit source density on a closed
    /// box 4 × 2 × 2 m (draft 2 m), 4 × 2 × 2 panels, kΔ = 1, against its closed
    /// form Σ_faces ∫∫ e^{kz} e^{ik(x cos θ + y sin θ)} dS (products of
    /// 1-D integrals): the 2×2 Gauss rule within 1e-3, the centroid rule (the
    /// default) a few per cent off (its error (kΔ)²/24 per direction; issue 14 §2
    /// asked whether this makes the short-wave far-field drift fall low: it moves
    /// it by 1–3 % only, docs/validation/bem.md).
    #[test]
    fn kochin_panel_integrals_converge_at_one_radian_per_panel() {
        let (l, b, t, k) = (4.0, 2.0, 2.0, 1.0);
        let mesh = moorsim_mesh::generators::box_barge(l, b, t, 4, 2, 2, false).expect("box");
        let body = BemBody::new(&mesh, None).expect("body");
        let line = |q: f64, a: f64| -> C {
            // ∫_{−a/2}^{a/2} e^{iqs} ds
            if q.abs() < 1e-12 {
                C::new(a, 0.0)
            } else {
                C::new(2.0 * (0.5 * q * a).sin() / q, 0.0)
            }
        };
        let iz = (1.0 - (-k * t).exp()) / k;
        let angles: Vec<f64> = (0..12).map(|i| 0.3 + i as f64 * PI / 6.0).collect();
        let (mut worst_gauss, mut worst_centroid) = (0.0f64, 0.0f64);
        for (gauss, worst) in [(true, &mut worst_gauss), (false, &mut worst_centroid)] {
            let e = KochinOperator::new(&body, k, None, &angles, false, false, gauss).single;
            for (it, th) in angles.iter().enumerate() {
                let (qx, qy) = (k * th.cos(), k * th.sin());
                let ends = 2.0 * (0.5 * qx * l).cos() * line(qy, b) * iz;
                let sides = 2.0 * (0.5 * qy * b).cos() * line(qx, l) * iz;
                let bottom = (-k * t).exp() * line(qx, l) * line(qy, b);
                let exact = ends + sides + bottom;
                let ours: C = (0..e.ncols()).map(|j| e[(it, j)]).sum();
                *worst = worst.max((ours - exact).norm() / exact.norm());
            }
        }
        assert!(worst_gauss < 1e-3, "2×2 Gauss Kochin: {worst_gauss:e}");
        assert!(worst_centroid > 1e-2, "centroid Kochin: {worst_centroid:e}");
    }

    /// The near-field Gauss-point velocities of a smooth disturbance (σ = 0, so
    /// no near-panel Rankine correction): a wave e^{kz} e^{iky} given at the
    /// centroids of the end wall x = L/2 of a box (panels 1 m high, k = 0.8,
    /// kΔz = 0.8, the 1100-panel barge at ω = 2 of issue 14 §2). ∫∫|v|² dS over
    /// the wall with the wave profile (default) against the exact
    /// ∫ e^{2kz} dz × ∫ dy × 2k²: within 3e-3 (the 2-point Gauss rule's own error
    /// for e^{2kz} over 2kΔz = 1.6 is 1.5e-3); taken constant over each panel
    /// (the default) it is S(kΔz) − 1 ≈ 11 % short, S(x) = sinh x/x.
    #[test]
    fn gauss_velocities_follow_the_wave_profile() {
        let (l, b, t, k) = (4.0, 2.0, 2.0, 0.8);
        let mesh = moorsim_mesh::generators::box_barge(l, b, t, 4, 2, 2, false).expect("box");
        let body = BemBody::new(&mesh, None).expect("body");
        let n = body.elements.len();
        let wave = |x: [f64; 3]| -> [C; 3] {
            let e = C::from_polar((k * x[2]).exp(), k * x[1]);
            [C::new(0.0, 0.0), e * C::new(0.0, k), e * k]
        };
        let sol = FieldSolution {
            sigma: vec![vec![C::new(0.0, 0.0); n]],
            dipole: None,
            potential: vec![vec![C::new(0.0, 0.0); n]],
            velocity: Some(vec![
                body.elements.iter().map(|e| wave(e.flat.centroid)).collect(),
            ]),
        };
        let on_wall: Vec<usize> = (0..n)
            .filter(|&j| (body.elements[j].flat.centroid[0] - 0.5 * l).abs() < 1e-9)
            .collect();
        let exact = 2.0 * k * k * b * (1.0 - (-2.0 * k * t).exp()) / (2.0 * k);
        let integral = |profile: bool| -> f64 {
            let settings = SolverSettings {
                near_field_wave_profile: profile,
                ..SolverSettings::default()
            };
            let gv = velocity_at_gauss_points(&body, &settings, &sol, Some((k, None))).expect("gauss");
            on_wall
                .iter()
                .map(|&j| {
                    (0..4)
                        .map(|q| {
                            let v = gv.velocity[0][j][q];
                            gv.points[j][q].1 * (v[0].norm_sqr() + v[1].norm_sqr() + v[2].norm_sqr())
                        })
                        .sum::<f64>()
                })
                .sum()
        };
        let (with, without) = (integral(true), integral(false));
        assert!(
            ((with - exact) / exact).abs() < 3e-3,
            "wave profile: {with} vs {exact}"
        );
        assert!(
            (without - exact) / exact < -0.05,
            "constant: {without} vs {exact}"
        );
    }
}
