//! Infinite-depth free-surface Green function (e^{iωt} convention) and its
//! gradient.
//!
//! The Green function of a pulsating source at ξ (Wehausen & Laitone 1960
//! eq. 13.17'; Newman 1985 "Algorithms for the free-surface Green function",
//! J. Eng. Math. 19, eq. 1–3) is
//!
//! ```text
//! G(x; ξ) = 1/r + 1/r' + G_w,
//! G_w = 2K ⨍₀^∞ e^{k v} J₀(kR)/(k − K) dk − 2πi K e^{Kv} J₀(KR),
//! ```
//!
//! with K = ω²/g, R the horizontal distance, v = z + ζ ≤ 0 and r' the distance
//! to the image point. For large KR, G_w ~ −2πiK e^{Kv} H₀⁽²⁾(KR): outgoing
//! waves for time factor e^{iωt} (WAMIT's convention).
//!
//! # Evaluation
//!
//! In dimensionless variables X = KR, Y = −Kv ≥ 0, ρ = √(X²+Y²) the two real
//! functions needed are
//!
//! ```text
//! F₀(X, Y) = ⨍₀^∞ e^{−kY} J₀(kX)/(k − 1) dk,  F₁(X, Y) = ⨍₀^∞ e^{−kY} J₁(kX)/(k − 1) dk.
//! ```
//!
//! Writing J₀(kX) = (2/π)∫₀^{π/2} cos(kX cos θ) dθ and integrating in k first
//! gives (Delhommeau 1987; Newman 1985 §3), with ζ = −Y + iX cos θ,
//!
//! ```text
//! F₀ = (2/π)∫₀^{π/2} Re[e^ζ E₁(ζ)] dθ − π e^{−Y} H₀(X),
//! F₁ = (2/π)∫₀^{π/2} cos θ Im[e^ζ E₁(ζ)] dθ + π e^{−Y} (2/π − H₁(X)),
//! ```
//!
//! where the Struve terms are the exact θ-integrals of the oscillatory residue
//! part i π e^ζ, so the remaining integrands are not oscillatory. They are
//! integrated by 8-point Gauss rules on intervals graded geometrically
//! towards θ = π/2, where the integrand has its (near-)logarithmic singularity
//! at scale Y/X. For ρ ≥ 24 the asymptotic expansion (Newman 1985 eq. 15)
//!
//! ```text
//! F₀ ~ −π e^{−Y} Y₀(X) − Σₘ m! Pₘ(Y/ρ)/ρ^{m+1}
//! ```
//!
//! (optimally truncated; Y₀ replaced by H₀ when X < 10, where the Struve form is
//! the uniformly valid one) and its X-derivative are used. The derivatives of
//! G follow from the identities ∂F₀/∂Y = −1/ρ − F₀ and
//! ∂F₀/∂X = −X/(ρ(ρ+Y)) − F₁.
//!
//! Fast path (what [`wave_part`] uses): for 2 ≤ ρ < 24 a bicubic Hermite
//! table whose nodes are built by marching the two identities above in Y from
//! the closed forms at Y = 0; for ρ < 2 the logarithmic part is subtracted,
//!
//! ```text
//! F₀ = R₀ − e^{−Y}J₀(X) ln(ρ+Y),
//! F₁ = R₁ − e^{−Y}J₁(X) ln(ρ+Y) + (e^{−Y}J₀(X) − 1) X/(ρ(ρ+Y)),
//! ```
//!
//! and the remainders R₀, R₁ (analytic in ρ, smooth in the polar angle) are
//! interpolated from a polar table (docs/theory/bem.md §1). For ρ ≥ 24 the
//! asymptotic sum's recurrences multiply by reciprocals, and from X = 25 on
//! J₀, J₁ (the imaginary part) and Y₀, Y₁ (the asymptotic F₀, F₁) come from
//! Hankel's expansions with one sine and cosine
//! ([`crate::special::bessel_j_y_01`], ≈ 1e-16 absolute) instead of libm's four
//! functions (dd20c: the double-body free-surface sheet's far pairs, X up to
//! ≈ 130 on the thesis tanker; docs/performance.md).
//!
//! Accuracy: < 1e-6 relative (worst 5e-7) against the θ-quadrature and a
//! brute-force k-quadrature over the tested (X, Y) plane (see the tests).

use num_complex::Complex64;
use std::f64::consts::{FRAC_PI_2, PI};

use crate::special::{HANKEL_MIN_X, bessel_j_y_01, bessel_j0_j1, exp_e1, gauss8, struve_h0, struve_h1};

/// The wave part G_w of the Green function and its derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WavePart {
    /// G_w, 1/m.
    pub g: Complex64,
    /// ∂G_w/∂R (R the horizontal distance), 1/m².
    pub dg_dr: Complex64,
    /// ∂G_w/∂v = ∂G_w/∂z = ∂G_w/∂ζ, 1/m².
    pub dg_dv: Complex64,
}

/// The radius ρ = K r' beyond which the asymptotic expansion is used. Its
/// optimally truncated error is ≈ √(2π/ρ) e^{−ρ} (the smallest term m!/ρ^{m+1},
/// m ≈ ρ): 1.2e-9 at ρ = 20, which the gradient's factor 2K² made 2.4e-6 of
/// |G| in finite depth at Kh = 20–40 (issue 14 §4b); 2e-11 at ρ = 24.
pub const ASYMPTOTIC_RHO: f64 = 24.0;

/// G_w and its derivatives for wave number `k_rad_m` = ω²/g, horizontal
/// distance `r_m` ≥ 0 and `v_m` = z + ζ ≤ 0.
#[inline]
pub fn wave_part(k_rad_m: f64, r_m: f64, v_m: f64) -> WavePart {
    let k = k_rad_m;
    let x = k * r_m;
    let y = (-k * v_m).max(0.0);
    let rho = (x * x + y * y).sqrt().max(1e-300);
    let e = (-y).exp();
    // far out (X ≥ 25, so ρ ≥ 24) J₀, J₁ and the asymptotic form's Y₀, Y₁ at once
    let (j0, j1, y01) = if x >= HANKEL_MIN_X {
        let [j0, j1, y0, y1] = bessel_j_y_01(x);
        (j0, j1, Some((y0, y1)))
    } else {
        let (j0, j1) = bessel_j0_j1(x);
        (j0, j1, None)
    };
    let (f0, f1) = if rho < TABLE_MIN_RHO {
        polar_table().eval(x, y, rho, e, j0, j1)
    } else if rho >= ASYMPTOTIC_RHO {
        asymptotic_given(x, y, rho, e, y01)
    } else {
        table().eval(x, y)
    };
    let k2 = k * k;
    let g = Complex64::new(2.0 * k * f0, -2.0 * PI * k * e * j0);
    let df0_dx = -x / (rho * (rho + y)) - f1;
    let dg_dr = Complex64::new(2.0 * k2 * df0_dx, 2.0 * PI * k2 * e * j1);
    let dg_dv = Complex64::new(2.0 * k2 * (1.0 / rho + f0), -2.0 * PI * k2 * e * j0);
    WavePart { g, dg_dr, dg_dv }
}

/// The second derivatives of G_w (`wave`, from [`wave_part`] at the same
/// R = `r_m`, v = `v_m`) with respect to the field point, [∂²/∂R², ∂²/∂R∂v,
/// ∂²/∂v²], 1/m³, from the identities ∂G_w/∂v = K G_w + 2K/r′ (r′ = √(R² + v²),
/// which [`wave_part`] satisfies exactly) and Laplace's equation
/// ∂²/∂R² + (1/R) ∂/∂R + ∂²/∂v² = 0 (R > 0):
/// G_vv = K G_v − 2Kv/r′³, G_Rv = K G_R − 2KR/r′³, G_RR = −G_R/R − G_vv.
#[inline]
pub fn wave_part_second_derivatives(k_rad_m: f64, r_m: f64, v_m: f64, wave: &WavePart) -> [Complex64; 3] {
    let k = k_rad_m;
    let r2 = r_m * r_m + v_m * v_m;
    let r3 = (r2 * r2.sqrt()).max(1e-300);
    let g_vv = wave.dg_dv * k - 2.0 * k * v_m / r3;
    let g_rv = wave.dg_dr * k - 2.0 * k * r_m / r3;
    let g_rr = -wave.dg_dr / r_m.max(1e-300) - g_vv;
    [g_rr, g_rv, g_vv]
}

/// (F₀, F₁) at X ≥ 0, Y ≥ 0 (module docs): the asymptotic expansion for
/// ρ ≥ 24, the bicubic Hermite table for 2 ≤ ρ < 24, the polar table of the
/// log-subtracted remainders below (ρ > 0).
pub fn f0_f1(x: f64, y: f64) -> (f64, f64) {
    let rho = (x * x + y * y).sqrt();
    if rho >= ASYMPTOTIC_RHO {
        asymptotic(x, y, rho)
    } else if rho >= TABLE_MIN_RHO {
        table().eval(x, y)
    } else {
        let (j0, j1) = bessel_j0_j1(x);
        polar_table().eval(x, y, rho, (-y).exp(), j0, j1)
    }
}

/// (F₀, F₁) by the θ-quadrature (no table), for ρ < [`ASYMPTOTIC_RHO`].
pub fn f0_f1_direct(x: f64, y: f64) -> (f64, f64) {
    let rho = (x * x + y * y).sqrt();
    if rho >= ASYMPTOTIC_RHO {
        asymptotic(x, y, rho)
    } else {
        near(x, y)
    }
}

/// Below this ρ the table is not used (the log singularity at ρ = 0 spoils
/// the interpolation).
pub const TABLE_MIN_RHO: f64 = 2.0;
/// Table spacing in X and Y.
const TABLE_STEP: f64 = 0.05;
const TABLE_N: usize = 481; // 0 … 24 = ASYMPTOTIC_RHO

/// Bicubic Hermite table of F₀ and F₁ on [0, 24]² with the exact first and
/// mixed derivatives at the nodes (from the identities in the module docs:
/// ∂F₀/∂X = −X/q − F₁, ∂F₀/∂Y = −1/ρ − F₀, ∂F₁/∂X = 1/ρ + F₀ − F₁/X,
/// ∂F₁/∂Y = −X/q − F₁ with q = ρ(ρ + Y)). Interpolation error ~ h⁴ f⁗/384,
/// below 1e-7 for ρ ≥ 1 (tested against the direct evaluation).
struct Table {
    /// per node: [F0, F0x, F0y, F0xy, F1, F1x, F1y, F1xy]
    nodes: Vec<[f64; 8]>,
}

fn table() -> &'static Table {
    static T: std::sync::OnceLock<Table> = std::sync::OnceLock::new();
    built_once(&T, Table::build)
}

/// The value of `cell`, built by `build` at the first call — without holding
/// the cell's lock while building. The tables here are built by rayon jobs,
/// and `OnceLock::get_or_init` with such a build deadlocks: when the first
/// caller is not a pool thread and every pool thread, running solver work of
/// another caller, blocks on the lock, the build's own jobs find no thread
/// (seen in the parallel unit tests); a pool thread that holds the lock can
/// also steal a job that asks for the same table again. Concurrent first
/// callers each build the same (deterministic) table; the first stored is
/// kept.
pub(crate) fn built_once<T>(cell: &'static std::sync::OnceLock<T>, build: impl FnOnce() -> T) -> &'static T {
    if let Some(t) = cell.get() {
        return t;
    }
    let _ = cell.set(build());
    cell.get()
        .expect("the cell was set above, by this call or another")
}

impl Table {
    /// The nodes column by column (fixed X): F₀, F₁ at Y = 0 from the closed
    /// forms F₀(X, 0) = −(π/2)(H₀ + Y₀), F₁(X, 0) = 1 − (π/2)(H₁ + Y₁) − 1/X
    /// (Newman 1985 eq. 9 and its X-derivative), or by the θ-quadrature at the
    /// first node with ρ ≥ ½ for X < ½; then marched up in Y with the exact
    /// step formula of ∂F₀/∂Y = −F₀ − 1/ρ, ∂F₁/∂Y = −F₁ − X/(ρ(ρ+Y)),
    /// F(Y + h) = e^{−h} F(Y) − ∫₀^h e^{−(h−τ)} s(Y + τ) dτ (8-point Gauss; the
    /// sources s are smooth for ρ ≥ ½ and the propagator damps errors).
    fn build() -> Table {
        use rayon::prelude::*;
        let h = TABLE_STEP;
        let rule = gauss8();
        let columns: Vec<Vec<[f64; 8]>> = (0..TABLE_N)
            .into_par_iter()
            .map(|i| {
                let x = i as f64 * h;
                let mut col = vec![[0.0; 8]; TABLE_N];
                let first = (0..TABLE_N)
                    .find(|&j| (x * x + (j as f64 * h).powi(2)).sqrt() >= 0.5)
                    .unwrap_or(TABLE_N);
                if first >= TABLE_N {
                    return col;
                }
                let (mut f0, mut f1) = if first == 0 {
                    let (h0, h1) = struve_h0_h1(x);
                    (
                        -FRAC_PI_2 * (h0 + libm::y0(x)),
                        1.0 - FRAC_PI_2 * (h1 + libm::y1(x)) - 1.0 / x,
                    )
                } else {
                    near(x, first as f64 * h)
                };
                let decay = (-h).exp();
                for j in first..TABLE_N {
                    let y = j as f64 * h;
                    if j > first {
                        let y0 = y - h;
                        let (mut s0, mut s1) = (0.0, 0.0);
                        for (t, w) in rule.nodes.iter().zip(&rule.weights) {
                            let tau = 0.5 * h * (1.0 + t);
                            let yt = y0 + tau;
                            let rho = (x * x + yt * yt).sqrt();
                            let e = (tau - h).exp() * w * 0.5 * h;
                            s0 += e / rho;
                            s1 += e * x / (rho * (rho + yt));
                        }
                        f0 = decay * f0 - s0;
                        f1 = decay * f1 - s1;
                    }
                    col[j] = Self::node_values(x, y, f0, f1);
                }
                col
            })
            .collect();
        Table {
            nodes: columns.into_iter().flatten().collect(),
        }
    }

    /// [F0, F0x, F0y, F0xy, F1, F1x, F1y, F1xy] from F₀, F₁ by the identities.
    fn node_values(x: f64, y: f64, f0: f64, f1: f64) -> [f64; 8] {
        let rho = (x * x + y * y).sqrt();
        let q = rho * (rho + y);
        let f0x = -x / q - f1;
        let f0y = -1.0 / rho - f0;
        let f1y = -x / q - f1;
        let qy = (y / rho) * (2.0 * rho + y) + rho;
        let f0xy = x * qy / (q * q) + x / q + f1;
        let (f1x, f1xy) = if x > 0.0 {
            (1.0 / rho + f0 - f1 / x, -y / (rho * rho * rho) + f0y - f1y / x)
        } else {
            (0.5 * (1.0 / rho + f0), 0.5 * (-1.0 / (y * y) + f0y))
        };
        [f0, f0x, f0y, f0xy, f1, f1x, f1y, f1xy]
    }

    fn eval(&self, x: f64, y: f64) -> (f64, f64) {
        let h = TABLE_STEP;
        let fi = (x / h).min((TABLE_N - 2) as f64);
        let fj = (y / h).min((TABLE_N - 2) as f64);
        let i = fi as usize;
        let j = fj as usize;
        let t = x / h - i as f64;
        let u = y / h - j as f64;
        let b0 = |t: f64| [(1.0 + 2.0 * t) * (1.0 - t) * (1.0 - t), t * t * (3.0 - 2.0 * t)];
        let b1 = |t: f64| [t * (1.0 - t) * (1.0 - t), t * t * (t - 1.0)];
        let (p0, p1, q0, q1) = (b0(t), b1(t), b0(u), b1(u));
        let mut f0 = 0.0;
        let mut f1 = 0.0;
        for a in 0..2 {
            for b in 0..2 {
                let n = &self.nodes[(i + a) * TABLE_N + j + b];
                let w = [
                    p0[a] * q0[b],
                    h * p1[a] * q0[b],
                    h * p0[a] * q1[b],
                    h * h * p1[a] * q1[b],
                ];
                f0 += w[0] * n[0] + w[1] * n[1] + w[2] * n[2] + w[3] * n[3];
                f1 += w[0] * n[4] + w[1] * n[5] + w[2] * n[6] + w[3] * n[7];
            }
        }
        (f0, f1)
    }
}

/// Spacing of the polar table in ρ (nodes at (i + ½)·h, so none at ρ = 0).
const POLAR_STEP_RHO: f64 = 1.0 / 96.0;
/// Nodes in ρ: the last full stencil interval reaches past ρ = 2.
const POLAR_N_RHO: usize = 196;
/// Intervals in the angle coordinate t = tan(α/2) = Y/(X + ρ) ∈ [0, 1]
/// (α = atan2(Y, X); t is an analytic function of α and needs no atan2).
const POLAR_N_ALPHA: usize = 90;

/// The log-subtracted remainders R₀ = F₀ + e^{−Y}J₀(X) ln(ρ+Y) and
/// R₁ = F₁ + e^{−Y}J₁(X) ln(ρ+Y) − (e^{−Y}J₀(X) − 1) X/(ρ(ρ+Y)) (module docs),
/// from the exact (F₀, F₁).
fn remainders(x: f64, y: f64, f0: f64, f1: f64) -> (f64, f64) {
    let rho = (x * x + y * y).sqrt();
    // the same J₀, J₁ as the evaluation ([`PolarTable::eval`]) subtracts
    let (j0, j1) = bessel_j0_j1(x);
    let e = (-y).exp();
    let l = (rho + y).ln();
    let c = (e * j0 - 1.0) * x / (rho * (rho + y));
    (f0 + e * j0 * l, f1 + e * j1 * l - c)
}

/// Table of the remainders R₀, R₁ for ρ < 2 in polar coordinates (ρ, α),
/// where they are analytic in ρ and smooth in α (module docs), interpolated
/// by tensor-product cubic Lagrange polynomials (4 × 4 nodes).
struct PolarTable {
    /// per node (i_ρ · (N_α + 1) + j_α): [R₀, R₁]
    nodes: Vec<[f64; 2]>,
}

fn polar_table() -> &'static PolarTable {
    static T: std::sync::OnceLock<PolarTable> = std::sync::OnceLock::new();
    built_once(&T, PolarTable::build)
}

/// Cubic Lagrange weights of the nodes 0, 1, 2, 3 at position t.
#[inline]
fn lagrange4(t: f64) -> [f64; 4] {
    let (a, b, c, d) = (t, t - 1.0, t - 2.0, t - 3.0);
    [
        -b * c * d / 6.0,
        a * c * d / 2.0,
        -a * b * d / 2.0,
        a * b * c / 6.0,
    ]
}

impl PolarTable {
    /// (X, Y) of node (i, j).
    fn node(i: usize, j: usize) -> (f64, f64) {
        let rho = (i as f64 + 0.5) * POLAR_STEP_RHO;
        let alpha = 2.0 * (j as f64 / POLAR_N_ALPHA as f64).atan();
        if j == POLAR_N_ALPHA {
            (0.0, rho)
        } else if j == 0 {
            (rho, 0.0)
        } else {
            (rho * alpha.cos(), rho * alpha.sin())
        }
    }

    fn build() -> PolarTable {
        use rayon::prelude::*;
        let na = POLAR_N_ALPHA + 1;
        let nodes = (0..POLAR_N_RHO * na)
            .into_par_iter()
            .map(|k| {
                let (x, y) = Self::node(k / na, k % na);
                let (f0, f1) = near(x, y);
                let (r0, r1) = remainders(x, y, f0, f1);
                [r0, r1]
            })
            .collect();
        PolarTable { nodes }
    }

    /// (F₀, F₁) at 0 < ρ < 2 given e = e^{−Y}, J₀(X), J₁(X).
    #[inline]
    fn eval(&self, x: f64, y: f64, rho: f64, e: f64, j0: f64, j1: f64) -> (f64, f64) {
        let na = POLAR_N_ALPHA + 1;
        // u ≥ −½ and w ≥ 0, so truncation towards zero (+ the clamp) is the floor
        let u = rho / POLAR_STEP_RHO - 0.5;
        let i0 = ((u + 1.0) as isize - 2).clamp(0, POLAR_N_RHO as isize - 4) as usize;
        let w = y / (x + rho) * POLAR_N_ALPHA as f64;
        let k0 = ((w as isize) - 1).clamp(0, POLAR_N_ALPHA as isize - 3) as usize;
        let wr = lagrange4(u - i0 as f64);
        let wa = lagrange4(w - k0 as f64);
        let (mut r0, mut r1) = (0.0, 0.0);
        for a in 0..4 {
            let start = (i0 + a) * na + k0;
            let row = &self.nodes[start..start + 4];
            let (mut s0, mut s1) = (0.0, 0.0);
            for b in 0..4 {
                s0 += wa[b] * row[b][0];
                s1 += wa[b] * row[b][1];
            }
            r0 += wr[a] * s0;
            r1 += wr[a] * s1;
        }
        let l = (rho + y).ln();
        let c = (e * j0 - 1.0) * x / (rho * (rho + y));
        (r0 - e * j0 * l, r1 - e * j1 * l + c)
    }
}

fn near(x: f64, y: f64) -> (f64, f64) {
    let (i0, i1) = theta_integrals(x, y);
    let e = (-y).exp();
    let (h0, h1) = struve_h0_h1(x);
    let f0 = i0 - PI * e * h0;
    let f1 = i1 + PI * e * (2.0 / PI - h1);
    (f0, f1)
}

/// The Struve functions (H₀(X), H₁(X)): the power series of `special` up to
/// X = 20 (its terms reach ≈ 10⁷ there, so ≈ 1e-9 lost to cancellation, and
/// more beyond), above it H_ν = Y_ν + (1/π)Σₖ Γ(k+½)(X/2)^{ν−2k−1}/Γ(ν+½−k)
/// (A&S 12.1.31), optimally truncated (error ~ e^{−2X}): for the table's
/// nodes at Y = 0 and the θ-quadrature up to ρ = 24.
fn struve_h0_h1(x: f64) -> (f64, f64) {
    if x <= 20.0 {
        return (struve_h0(x), struve_h1(x));
    }
    // term ratios −(2k+1)²/X² (ν = 0) and (1+2k)(1−2k)/X² (ν = 1)
    let (mut t0, mut t1) = (2.0 / (PI * x), 2.0 / PI);
    let (mut s0, mut s1) = (t0, t1);
    let x2 = x * x;
    for k in 0..60 {
        let kf = k as f64;
        let n0 = -t0 * (2.0 * kf + 1.0).powi(2) / x2;
        let n1 = t1 * (1.0 + 2.0 * kf) * (1.0 - 2.0 * kf) / x2;
        if n0.abs() > t0.abs() || n0.abs() < 1e-18 * s0.abs() {
            break;
        }
        s0 += n0;
        s1 += n1;
        t0 = n0;
        t1 = n1;
    }
    (libm::y0(x) + s0, libm::y1(x) + s1)
}

/// (2/π)∫₀^{π/2} (Re[e^ζE₁(ζ)], cos θ Im[e^ζE₁(ζ)]) dθ in s = π/2 − θ,
/// ζ = −Y + iX sin s, on intervals graded towards s = 0.
fn theta_integrals(x: f64, y: f64) -> (f64, f64) {
    let rule = gauss8();
    let first = if x > 0.0 {
        (0.25 * y / x).clamp(1e-14, FRAC_PI_2 / 8.0)
    } else {
        FRAC_PI_2 / 8.0
    };
    let mut s0 = 0.0;
    let mut s1 = first;
    let mut i0 = 0.0;
    let mut i1 = 0.0;
    loop {
        let h = 0.5 * (s1 - s0);
        let m = 0.5 * (s0 + s1);
        for (t, w) in rule.nodes.iter().zip(&rule.weights) {
            let s = m + h * t;
            let sin_s = s.sin();
            let z = Complex64::new(-y, x * sin_s);
            let f = exp_e1(z);
            i0 += w * h * f.re;
            i1 += w * h * sin_s * f.im;
        }
        if s1 >= FRAC_PI_2 {
            break;
        }
        s0 = s1;
        s1 = (3.0 * s1).min(FRAC_PI_2);
        if FRAC_PI_2 - s1 < 0.3 * (s1 - s0) {
            s1 = FRAC_PI_2;
        }
    }
    (i0 * 2.0 / PI, i1 * 2.0 / PI)
}

/// Asymptotic expansion for ρ ≥ [`ASYMPTOTIC_RHO`] (module docs).
fn asymptotic(x: f64, y: f64, rho: f64) -> (f64, f64) {
    let y01 = (x >= HANKEL_MIN_X).then(|| {
        let [_, _, y0, y1] = bessel_j_y_01(x);
        (y0, y1)
    });
    asymptotic_given(x, y, rho, (-y).exp(), y01)
}

/// 1/n for n = 0 … 202 (0 at n = 0): the asymptotic sum's recurrences
/// multiply by these instead of dividing.
const RECIPROCALS: [f64; 203] = {
    let mut r = [0.0; 203];
    let mut n = 1;
    while n < 203 {
        r[n] = 1.0 / n as f64;
        n += 1;
    }
    r
};

/// [`asymptotic`] with e = e^{−Y} and, if known, (Y₀, Y₁)(X) given (for
/// X ≥ 10; libm's otherwise); the sums' recurrences by multiplications with
/// 1/ρ and [`RECIPROCALS`] (the same terms to rounding).
fn asymptotic_given(x: f64, y: f64, rho: f64, e: f64, y01: Option<(f64, f64)>) -> (f64, f64) {
    let inv_rho = 1.0 / rho;
    let mu = y * inv_rho;
    let s = x * inv_rho;
    // Σ m! P_m(μ)/ρ^{m+1} and Σ m! P¹_{m+1}(μ)/ρ^{m+2}, optimally truncated.
    let mut p_prev = 1.0; // P_0
    let mut p = mu; // P_1
    let mut q_prev = 0.0; // P¹_0
    let mut q = s; // P¹_1
    let mut t = inv_rho; // m!/ρ^{m+1}, m = 0
    let mut sum0 = t * p_prev;
    let mut sum1 = t * inv_rho * q;
    let mut m = 0usize;
    loop {
        // advance to m+1
        let mf = (m + 1) as f64;
        let t_next = t * mf * inv_rho;
        if t_next > t || t_next < 1e-18 * sum0.abs().max(1e-300) {
            break;
        }
        // P_{m+1} is p; P¹_{m+2} from recurrence n P¹_{n+1} = (2n+1) μ P¹_n − (n+1) P¹_{n−1}, n = m+1
        let n = mf;
        let q_next = ((2.0 * n + 1.0) * mu * q - (n + 1.0) * q_prev) * RECIPROCALS[m + 1];
        sum0 += t_next * p;
        sum1 += t_next * inv_rho * q_next;
        // P_{m+2}
        let p_next = ((2.0 * n + 1.0) * mu * p - n * p_prev) * RECIPROCALS[m + 2];
        p_prev = p;
        p = p_next;
        q_prev = q;
        q = q_next;
        t = t_next;
        m += 1;
        if m > 200 {
            break;
        }
    }
    let (f0, df0_dx) = if x >= 10.0 {
        let (y0, y1) = y01.unwrap_or_else(|| (libm::y0(x), libm::y1(x)));
        (-PI * e * y0 - sum0, PI * e * y1 + sum1)
    } else {
        (
            -PI * e * struve_h0(x) - sum0,
            -PI * e * (2.0 / PI - struve_h1(x)) + sum1,
        )
    };
    let f1 = -df0_dx - x / (rho * (rho + y));
    (f0, f1)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::special::GaussLegendre;

    /// The second derivatives from the identities against central differences
    /// of [`wave_part`]'s first derivatives (step 1e-4 m: difference error
    /// ~1e-8 of the scale, the table's 1e-7 rounding amplified by 1/(2·step)
    /// to ≈ 1e-3 of |G| per m — hence 2e-3 of the scale K²·(1 + 1/ρ)), K = 0.5,
    /// from near the free-surface singularity (r′ = 0.5 m) to ρ = 20.
    #[test]
    fn second_derivatives_match_differences_of_the_gradient() {
        let k = 0.5;
        let e = 1e-4;
        for (r, v) in [
            (0.3, -0.4),
            (2.0, -0.1),
            (5.0, -3.0),
            (12.0, -8.0),
            (40.0, -1.0),
            (1.0, -20.0),
        ] {
            let w = wave_part(k, r, v);
            let [rr, rv, vv] = wave_part_second_derivatives(k, r, v, &w);
            let (rp, rm) = (wave_part(k, r + e, v), wave_part(k, r - e, v));
            let (vp, vm) = (wave_part(k, r, v + e), wave_part(k, r, v - e));
            let fd_rr = (rp.dg_dr - rm.dg_dr) / (2.0 * e);
            let fd_rv = (vp.dg_dr - vm.dg_dr) / (2.0 * e);
            let fd_vv = (vp.dg_dv - vm.dg_dv) / (2.0 * e);
            let rho = k * (r * r + v * v).sqrt();
            let scale = k * k * k * (1.0 + 1.0 / (rho * rho));
            for (a, b, what) in [(rr, fd_rr, "RR"), (rv, fd_rv, "Rv"), (vv, fd_vv, "vv")] {
                assert!((a - b).norm() < 2e-3 * scale, "({r}, {v}) {what}: {a} vs {b}");
            }
        }
    }

    /// Brute-force oracle: ⨍₀^∞ e^{−kY} J_n(kX)/(k−1) dk with the pole removed
    /// analytically (∫₀² (f(k) − f(1))/(k − 1) dk, since ⨍₀² dk/(k−1) = 0) and the
    /// tail ∫₂^∞ by 16-point Gauss on intervals of length ≤ min(π/X, 0.5, 1/Y)
    /// until e^{−kY} < 1e-17. Needs Y > 0.
    pub(crate) fn oracle(n: u32, x: f64, y: f64) -> f64 {
        let jn = |t: f64| if n == 0 { libm::j0(t) } else { libm::j1(t) };
        let f = |k: f64| (-k * y).exp() * jn(k * x);
        let g = GaussLegendre::new(16);
        let f1 = f(1.0);
        let mut sum = 0.0;
        let m = 64;
        for i in 0..m {
            let a = 2.0 * i as f64 / m as f64;
            let b = 2.0 * (i + 1) as f64 / m as f64;
            sum += g.integrate(a, b, |k| (f(k) - f1) / (k - 1.0));
        }
        let k_end = 2.0 + 40.0 / y;
        let step = (PI / x.max(1e-9)).min(0.5).min(1.0 / y);
        let mut a = 2.0;
        while a < k_end {
            let b = (a + step).min(k_end);
            sum += g.integrate(a, b, |k| f(k) / (k - 1.0));
            a = b;
        }
        sum
    }

    #[test]
    fn f0_f1_match_brute_force_k_integral() {
        let xs = [0.0, 0.01, 0.3, 1.0, 2.5, 6.0, 12.0, 19.0, 25.0, 40.0];
        let ys = [0.02, 0.1, 0.5, 1.0, 3.0, 8.0, 19.0, 30.0];
        let mut worst: f64 = 0.0;
        for &x in &xs {
            for &y in &ys {
                let (f0, f1) = f0_f1(x, y);
                let o0 = oracle(0, x, y);
                let o1 = oracle(1, x, y);
                // scale: the size of the function or of its 1/ρ part
                let rho = (x * x + y * y).sqrt();
                let s0 = o0.abs().max(1.0 / rho.max(1.0) * 0.1);
                let s1 = o1.abs().max(1.0 / rho.max(1.0) * 0.1);
                let e0 = (f0 - o0).abs() / s0;
                let e1 = (f1 - o1).abs() / s1;
                worst = worst.max(e0).max(e1);
                assert!(e0 < 1e-6, "F0({x},{y}) = {f0} vs {o0}, rel {e0:.2e}");
                assert!(e1 < 1e-6, "F1({x},{y}) = {f1} vs {o1}, rel {e1:.2e}");
            }
        }
        println!("deep Green function F0, F1 vs brute-force k-integral: worst relative error {worst:.2e}");
    }

    #[test]
    fn table_matches_direct_evaluation() {
        // every 7th table cell centre and off-node points over 2 ≤ ρ < 24
        let mut worst: f64 = 0.0;
        let mut at = (0.0, 0.0);
        for i in 0..170 {
            for j in 0..170 {
                let x = 0.0071 + i as f64 * 0.1429;
                let y = 0.0033 + j as f64 * 0.1431;
                let rho = (x * x + y * y).sqrt();
                if !(TABLE_MIN_RHO..ASYMPTOTIC_RHO).contains(&rho) {
                    continue;
                }
                let (t0, t1) = f0_f1(x, y);
                let (d0, d1) = near(x, y);
                let s = 0.1 / rho.max(1.0);
                let e = ((t0 - d0).abs() / d0.abs().max(s)).max((t1 - d1).abs() / d1.abs().max(s));
                if e > worst {
                    worst = e;
                    at = (x, y);
                }
                assert!(e < 1e-6, "({x}, {y}): table ({t0}, {t1}) direct ({d0}, {d1})");
            }
        }
        println!("deep Green function table vs direct: worst relative error {worst:.2e} at {at:?}");
    }

    #[test]
    fn polar_table_matches_direct_evaluation() {
        // off-node points over 1e-4 ≤ ρ < 2, including the free surface (α = 0)
        // and the vertical axis (α = π/2)
        let mut worst: f64 = 0.0;
        let mut n = 0;
        for i in 0..=60 {
            let rho = 1e-4 * 10f64.powf(4.3 * i as f64 / 60.0) * 0.9999;
            for j in 0..=37 {
                let alpha = FRAC_PI_2 * j as f64 / 37.0;
                let (x, y) = if j == 37 {
                    (0.0, rho)
                } else {
                    (rho * alpha.cos(), rho * alpha.sin())
                };
                let (t0, t1) = f0_f1(x, y);
                let (d0, d1) = near(x, y);
                let s = 0.1;
                let e = ((t0 - d0).abs() / d0.abs().max(s)).max((t1 - d1).abs() / d1.abs().max(s));
                worst = worst.max(e);
                n += 1;
                assert!(
                    e < 1e-6,
                    "({x}, {y}): table ({t0}, {t1}) direct ({d0}, {d1}), {e:.2e}"
                );
            }
        }
        println!(
            "deep Green function polar table (ρ < 2) vs direct: worst relative error {worst:.2e} ({n} points)"
        );
    }

    #[test]
    fn free_surface_closed_form() {
        // Newman (1985) eq. 9: F0(X, 0) = −(π/2)(H0(X) + Y0(X)); checked at X ≤ 19 with
        // the Struve series of special.rs and libm's Y0.
        for &x in &[0.05, 0.5, 2.0, 7.0, 15.0, 19.0] {
            let (f0, _) = f0_f1(x, 0.0);
            let exact = -FRAC_PI_2 * (struve_h0(x) + libm::y0(x));
            assert!(
                (f0 - exact).abs() < 1e-7 * exact.abs().max(0.1),
                "X = {x}: {f0} vs {exact}"
            );
        }
    }

    #[test]
    fn near_and_asymptotic_agree_at_the_switch() {
        for k in 0..=20 {
            let a = FRAC_PI_2 * k as f64 / 20.0;
            let r = ASYMPTOTIC_RHO - 1e-3;
            let (x, y) = (r * a.cos(), r * a.sin());
            let (n0, n1) = near(x, y);
            let (x2, y2) = (x, y);
            let rho = (x2 * x2 + y2 * y2).sqrt();
            let (a0, a1) = asymptotic(x2, y2, rho);
            // the optimally truncated asymptotic series has error ~ 20!/20^21 ≈ 1e-9 at ρ = 20
            assert!(
                (n0 - a0).abs() < 1e-6 * n0.abs().max(0.01),
                "({x},{y}) F0 {n0} vs {a0}"
            );
            assert!(
                (n1 - a1).abs() < 1e-6 * n1.abs().max(0.01),
                "({x},{y}) F1 {n1} vs {a1}"
            );
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let k = 0.7;
        for &(r, v) in &[(0.3, -0.2), (2.0, -1.0), (10.0, -0.5), (35.0, -3.0)] {
            let w = wave_part(k, r, v);
            let h = 1e-5;
            let dr = (wave_part(k, r + h, v).g - wave_part(k, r - h, v).g) / (2.0 * h);
            let dv = (wave_part(k, r, v + h).g - wave_part(k, r, v - h).g) / (2.0 * h);
            assert!(
                (dr - w.dg_dr).norm() < 1e-6 * w.dg_dr.norm().max(1e-3),
                "{r},{v}: {dr} {}",
                w.dg_dr
            );
            assert!(
                (dv - w.dg_dv).norm() < 1e-6 * w.dg_dv.norm().max(1e-3),
                "{r},{v}: {dv} {}",
                w.dg_dv
            );
        }
    }

    #[test]
    fn far_field_is_an_outgoing_wave() {
        // G_w → −2πiK e^{Kv} H0^(2)(KR) for KR → ∞ (e^{iωt} radiation condition).
        let (k, v) = (1.0, -0.3);
        for &r in &[200.0, 400.0] {
            let w = wave_part(k, r, v);
            let x = k * r;
            let h2 = Complex64::new(libm::j0(x), -libm::y0(x));
            let expect = Complex64::new(0.0, -2.0 * PI * k) * (k * v).exp() * h2;
            assert!((w.g - expect).norm() < 2.0 / r, "{} vs {expect}", w.g);
        }
    }
}
