//! Finite-depth free-surface Green function (e^{iωt} convention) and its
//! gradient, for water of depth h (bed z = −h, free surface z = 0).
//!
//! The source potential (John 1950; Wehausen & Laitone 1960 eq. 13.19) is
//!
//! ```text
//! G(x; ξ) = 1/r + 1/r₂ + 2 ⨍₀^∞ (k+K) e^{−kh} cosh k(ζ+h) cosh k(z+h) / (k sinh kh − K cosh kh) J₀(kR) dk
//!           − iπ c₀ J₀(k₀R),
//! ```
//!
//! with K = ω²/g, k₀ the real root of k tanh kh = K, r₂ the distance to the
//! image of ξ in the bed (vertical offset z + ζ + 2h) and c₀ the residue of
//! the integrand at k₀ (without J₀). In a numerically stable form (a = k(z+h),
//! b = k(ζ+h), v = z + ζ) the integrand is
//!
//! ```text
//! P(k) J₀(kR),  P(k) = (k+K) e^{kv} (1+e^{−2a})(1+e^{−2b}) / ((k−K) − (k+K) e^{−2kh}).
//! ```
//!
//! Far from the source John's eigenfunction series (John 1950 eq. 2.14;
//! Newman 1985 eq. 32) converges fast:
//!
//! ```text
//! G = −2π C₀ cosh k₀(z+h) cosh k₀(ζ+h) [Y₀(k₀R) + i J₀(k₀R)]
//!     + 4 Σ_{n≥1} Cₙ cos kₙ(z+h) cos kₙ(ζ+h) K₀(kₙR),
//! C₀ = (k₀²−K²)/((k₀²−K²)h + K),  Cₙ = (kₙ²+K²)/((kₙ²+K²)h − K),  kₙ tan kₙh = −K.
//! ```
//!
//! # Evaluation (what [`wave_part`] returns)
//!
//! The solver integrates the Rankine terms 1/r + 1/r′ + 1/r₂ over the panels
//! exactly (r′ the free-surface image, offset z + ζ); the returned *wave part*
//! is G_w = G − 1/r − 1/r′ − 1/r₂, smooth in the fluid except for the
//! logarithmic free-surface singularity it shares with deep water:
//!
//! * R ≥ 2h: John's series (terms until kₙR > 45, i.e. K₀ below 1e-20),
//!   minus the three Rankine terms;
//! * R < 2h: G_w = G_w^∞(K; R, v) ([`super::deep::wave_part`], tabulated,
//!   < 1e-6) + ⨍₀^∞ (P − Q) J₀(kR) dk − iπ(c₀J₀(k₀R) − c_K J₀(KR)), where
//!   Q = (k+K)e^{kv}/(k−K) is the deep-water integrand (whose integral is
//!   1/r′ + Re G_w^∞) and c_K = 2K e^{Kv}. The difference P − Q decays like
//!   e^{−kh} (it has no free-surface singularity), so it is integrated by
//!   8-point Gauss–Legendre on intervals of width ≤ 1/h up to k = 36/h (or
//!   1.5 k₀), with the poles at K and k₀ as interval ends and subtracted
//!   analytically: ⨍₀^L c/(k−p) dk = c ln((L−p)/p); for k₀h < 1 the
//!   intervals from k₀ to 1/h are graded geometrically (ends 2k₀, 4k₀, …)
//!   because the denominator's second root −k₀ is then close to them. For
//!   k₀h > 60 the poles' contribution is below e^{−100} and they are ignored.
//!
//! Accuracy: < 1e-6 relative against a brute-force adaptive quadrature of
//! the defining integral (see the tests).

use num_complex::Complex64;
use std::f64::consts::PI;

use super::deep;
use crate::special::gauss8;

type C = Complex64;

/// The finite-depth wave part G_w = G − 1/r − 1/r′ − 1/r₂ and its derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FiniteWavePart {
    /// G_w, 1/m.
    pub g: C,
    /// ∂G_w/∂R (R the horizontal distance), 1/m².
    pub dg_dr: C,
    /// ∂G_w/∂z (field point), 1/m².
    pub dg_dz: C,
    /// ∂G_w/∂ζ (source point), 1/m².
    pub dg_dzeta: C,
}

/// Horizontal distance (in depths) from which John's series is used.
pub const JOHN_MIN_R_OVER_H: f64 = 2.0;

/// The real root k₀ of k tanh(kh) = K (Newton on y tanh y = Kh, y = kh).
pub fn k0_rad_m(k_inf_rad_m: f64, depth_m: f64) -> f64 {
    let kh = k_inf_rad_m * depth_m;
    // start above the root (y tanh y < y, so y ≥ Kh; y ≥ √Kh)
    let mut y = kh.max(kh.sqrt()) * 1.05 + 1e-12;
    for _ in 0..100 {
        let t = y.tanh();
        let f = y * t - kh;
        let d = t + y * (1.0 - t * t);
        let dy = f / d;
        y -= dy;
        if dy.abs() <= 1e-15 * y {
            break;
        }
    }
    y / depth_m
}

/// The first `n` roots kₙ of kₙ tan(kₙh) = −K, kₙh ∈ ((n−½)π, nπ).
pub fn john_roots_rad_m(k_inf_rad_m: f64, depth_m: f64, n: usize) -> Vec<f64> {
    let kh = k_inf_rad_m * depth_m;
    (1..=n)
        .map(|m| {
            // y = mπ − atan(Kh / y), solved by Newton from the fixed point's start
            let mp = m as f64 * PI;
            let mut y = mp - (kh / mp).atan();
            for _ in 0..50 {
                let g = y - mp + (kh / y).atan();
                let dg = 1.0 - kh / (y * y + kh * kh);
                let dy = g / dg;
                y -= dy;
                if dy.abs() <= 1e-15 * y {
                    break;
                }
            }
            y / depth_m
        })
        .collect()
}

/// Modified Bessel functions (K₀(x), K₁(x)) for x > 0 from
/// K_ν(x) = ∫₀^∞ e^{−x cosh t} cosh(νt) dt by the trapezoidal rule, which
/// converges exponentially for this analytic, doubly decaying integrand
/// (step 0.1: error < 1e-15 relative for x ≥ 0.5).
pub fn bessel_k0_k1(x: f64) -> (f64, f64) {
    let step: f64 = 0.1;
    let nodes = cosh_nodes();
    let mut k0 = 0.5 * (-x).exp();
    let mut k1 = 0.0;
    let mut t = step;
    let mut j = 0;
    loop {
        // cosh t of the node, tabulated (the same t, the same bits)
        let c = nodes.get(j).copied().unwrap_or_else(|| t.cosh());
        let e = (-x * c).exp();
        k0 += e;
        k1 += e * c;
        if e < 1e-18 * k0 {
            break;
        }
        t += step;
        j += 1;
    }
    k1 += 0.5 * (-x).exp();
    (k0 * step, k1 * step)
}

/// cosh t at the trapezoidal nodes t = 0.1, 0.2, … of [`bessel_k0_k1`] (t
/// accumulated as there), up to t = 25 (x cosh t > 41 for every x > 1e-9).
fn cosh_nodes() -> &'static [f64] {
    static NODES: std::sync::OnceLock<Vec<f64>> = std::sync::OnceLock::new();
    NODES.get_or_init(|| {
        let mut t: f64 = 0.1;
        (0..250)
            .map(|_| {
                let c = t.cosh();
                t += 0.1;
                c
            })
            .collect()
    })
}

/// The full G (all terms) by John's series, with ∂/∂R, ∂/∂z, ∂/∂ζ, for R > 0.
pub fn john_series(k_inf: f64, h: f64, r: f64, z: f64, zeta: f64) -> [C; 4] {
    let k0 = k0_rad_m(k_inf, h);
    let roots = john_roots_rad_m(k_inf, h, john_modes(h, r));
    john_series_with(k_inf, h, k0, &roots, r, z, zeta)
}

/// Evanescent modes John's series takes at horizontal distance `r` (those
/// with kₙR ≤ 45 and one more; [`john_series`]).
pub(crate) fn john_modes(h: f64, r: f64) -> usize {
    (((45.0 / r) * h / PI).ceil() as usize + 1).min(100_000)
}

/// [`john_series`] with k₀ and the roots kₙ given (at least
/// [`john_modes`]`(h, r)` of them; a frequency's table computes them once).
pub(crate) fn john_series_with(
    k_inf: f64,
    h: f64,
    k0: f64,
    roots: &[f64],
    r: f64,
    z: f64,
    zeta: f64,
) -> [C; 4] {
    let kk = k_inf;
    let ea = (-2.0 * k0 * (z + h)).exp();
    let eb = (-2.0 * k0 * (zeta + h)).exp();
    let eh = (-2.0 * k0 * h).exp();
    let v = z + zeta;
    // C₀ cosh k₀(z+h) cosh k₀(ζ+h) in a form without overflow
    let d0 = (k0 * k0 - kk * kk) * h + kk;
    let base = k0 * k0 / d0 * (k0 * v).exp() / ((1.0 + eh) * (1.0 + eh));
    let c = base * (1.0 + ea) * (1.0 + eb);
    let cz = base * k0 * (1.0 - ea) * (1.0 + eb);
    let czeta = base * k0 * (1.0 + ea) * (1.0 - eb);
    let x0 = k0 * r;
    let (j0, j1, y0, y1) = (libm::j0(x0), libm::j1(x0), libm::y0(x0), libm::y1(x0));
    let w = C::new(y0, j0) * (-2.0 * PI);
    let wr = C::new(-k0 * y1, -k0 * j1) * (-2.0 * PI);
    let mut g = w * c;
    let mut gr = wr * c;
    let mut gz = w * cz;
    let mut gzeta = w * czeta;
    // evanescent modes
    for (i, &kn) in roots.iter().take(john_modes(h, r)).enumerate() {
        let x = kn * r;
        if x > 45.0 && i > 0 {
            break;
        }
        let cn = 4.0 * (kn * kn + kk * kk) / ((kn * kn + kk * kk) * h - kk);
        let (sa, ca) = (kn * (z + h)).sin_cos();
        let (sb, cb) = (kn * (zeta + h)).sin_cos();
        let (bk0, bk1) = bessel_k0_k1(x);
        g += cn * ca * cb * bk0;
        gr += -cn * ca * cb * kn * bk1;
        gz += -cn * kn * sa * cb * bk0;
        gzeta += -cn * kn * ca * sb * bk0;
    }
    [g, gr, gz, gzeta]
}

/// The wave part from John's series `john` of G (all terms) at (r, z, ζ):
/// the three Rankine terms subtracted.
pub(crate) fn john_wave_part(john: [C; 4], h: f64, r: f64, z: f64, zeta: f64) -> FiniteWavePart {
    let [g, gr, gz, gzeta] = john;
    let rk = rankine_terms(h, r, z, zeta);
    FiniteWavePart {
        g: g - rk[0],
        dg_dr: gr - rk[1],
        dg_dz: gz - rk[2],
        dg_dzeta: gzeta - rk[3],
    }
}

/// 1/r + 1/r′ + 1/r₂ and its derivatives (∂R, ∂z, ∂ζ).
fn rankine_terms(h: f64, r: f64, z: f64, zeta: f64) -> [f64; 4] {
    let mut out = [0.0; 4];
    // (vertical offset, d offset/dz, d offset/dζ)
    for (dz, sz, szeta) in [
        (z - zeta, 1.0, -1.0),
        (z + zeta, 1.0, 1.0),
        (z + zeta + 2.0 * h, 1.0, 1.0),
    ] {
        let d = (r * r + dz * dz).sqrt();
        let d3 = d * d * d;
        out[0] += 1.0 / d;
        out[1] -= r / d3;
        out[2] -= sz * dz / d3;
        out[3] -= szeta * dz / d3;
    }
    out
}

/// The wave part G_w = G − 1/r − 1/r′ − 1/r₂ and its derivatives for
/// K = `k_inf_rad_m` = ω²/g, depth `depth_m`, horizontal distance `r_m` ≥ 0,
/// field depth `z_m` and source depth `zeta_m` (both in [−h, 0]).
pub fn wave_part(k_inf_rad_m: f64, depth_m: f64, r_m: f64, z_m: f64, zeta_m: f64) -> FiniteWavePart {
    let h = depth_m;
    let (z, zeta) = (z_m.clamp(-h, 0.0), zeta_m.clamp(-h, 0.0));
    if r_m >= JOHN_MIN_R_OVER_H * h {
        return john_wave_part(john_series(k_inf_rad_m, h, r_m, z, zeta), h, r_m, z, zeta);
    }
    let d = deep::wave_part(k_inf_rad_m, r_m, z + zeta);
    let rem = remainder(k_inf_rad_m, h, r_m, z, zeta);
    FiniteWavePart {
        g: d.g + rem[0],
        dg_dr: d.dg_dr + rem[1],
        dg_dz: d.dg_dv + rem[2],
        dg_dzeta: d.dg_dv + rem[3],
    }
}

/// G − 1/r − 1/r′ − 1/r₂ − G_w^∞ and derivatives (∂R, ∂z, ∂ζ), module docs.
pub fn remainder(kk: f64, h: f64, r: f64, z: f64, zeta: f64) -> [C; 4] {
    let k0 = k0_rad_m(kk, h);
    let v = z + zeta;
    // integrands of (value, ∂z, ∂ζ) without the Bessel factor: P − Q
    let pq = |k: f64| -> [f64; 3] {
        let ea = (-2.0 * k * (z + h)).exp();
        let eb = (-2.0 * k * (zeta + h)).exp();
        let eh = (-2.0 * k * h).exp();
        let ev = (k * v).exp();
        let num = (k + kk) * ev;
        let df = (k - kk) - (k + kk) * eh;
        let p = [
            (1.0 + ea) * (1.0 + eb),
            k * (1.0 - ea) * (1.0 + eb),
            k * (1.0 + ea) * (1.0 - eb),
        ];
        let q = [1.0, k, k];
        std::array::from_fn(|i| num * p[i] / df - num * q[i] / (k - kk))
    };
    // residues (without J) at k₀ of P and at K of Q
    let poles = k0 * h < 60.0;
    let (c0, ck) = if poles {
        let ea = (-2.0 * k0 * (z + h)).exp();
        let eb = (-2.0 * k0 * (zeta + h)).exp();
        let eh = (-2.0 * k0 * h).exp();
        let dprime = 1.0 - eh + 2.0 * h * (k0 + kk) * eh;
        let n0 = (k0 + kk) * (k0 * v).exp() / dprime;
        let nk = 2.0 * kk * (kk * v).exp();
        (
            [
                n0 * (1.0 + ea) * (1.0 + eb),
                n0 * k0 * (1.0 - ea) * (1.0 + eb),
                n0 * k0 * (1.0 + ea) * (1.0 - eb),
            ],
            [nk, nk * kk, nk * kk],
        )
    } else {
        ([0.0; 3], [0.0; 3])
    };
    let (j0k0, j1k0) = (libm::j0(k0 * r), libm::j1(k0 * r));
    let (j0k, j1k) = (libm::j0(kk * r), libm::j1(kk * r));
    // pole coefficients for the 4 outputs (value, ∂R, ∂z, ∂ζ)
    let a0 = [c0[0] * j0k0, -c0[0] * k0 * j1k0, c0[1] * j0k0, c0[2] * j0k0];
    let ak = [ck[0] * j0k, -ck[0] * kk * j1k, ck[1] * j0k, ck[2] * j0k];
    let rule = KRule::new(kk, h);
    let mut acc = [0.0f64; 4];
    for (&k, &wt) in rule.nodes.iter().zip(&rule.weights) {
        let f = pq(k);
        let (j0, j1) = (libm::j0(k * r), libm::j1(k * r));
        let mut vals = [f[0] * j0, -f[0] * k * j1, f[1] * j0, f[2] * j0];
        if poles {
            for i in 0..4 {
                vals[i] -= a0[i] / (k - k0) - ak[i] / (k - kk);
            }
        }
        for i in 0..4 {
            acc[i] += wt * vals[i];
        }
    }
    if poles {
        for i in 0..4 {
            acc[i] += a0[i] * rule.log_k0 - ak[i] * rule.log_k;
        }
    }
    std::array::from_fn(|i| C::new(acc[i], -PI * (a0[i] - ak[i])))
}

/// The k-quadrature of the remainder integral (module docs): 8-point
/// Gauss–Legendre on intervals of width ≤ 1/h from 0 to `upper`, with K and
/// k₀ (and in shallow water 2k₀, 4k₀, … below 1/h) as interval ends (an end
/// within 1e-6/h of the previous one dropped: K and k₀ at large Kh), and the
/// logarithms ln((L−p)/p) of the subtracted poles p = k₀, K.
pub(crate) struct KRule {
    /// Quadrature nodes, rad/m.
    pub nodes: Vec<f64>,
    /// Quadrature weights, rad/m.
    pub weights: Vec<f64>,
    /// Whether the poles at K and k₀ are inside the range (k₀h < 60).
    pub poles: bool,
    /// The real root k₀ of k tanh kh = K, rad/m.
    pub k0: f64,
    /// K = ω²/g, rad/m.
    pub kk: f64,
    /// ln((L − k₀)/k₀), L the upper end.
    pub log_k0: f64,
    /// ln((L − K)/K).
    pub log_k: f64,
}

impl KRule {
    pub(crate) fn new(kk: f64, h: f64) -> KRule {
        let k0 = k0_rad_m(kk, h);
        let poles = k0 * h < 60.0;
        let upper = if poles { (36.0 / h).max(1.5 * k0) } else { 36.0 / h };
        let mut breaks = vec![0.0, upper];
        if poles {
            breaks.push(kk);
            breaks.push(k0);
            // in shallow water (k₀h ≪ 1) the denominator's other root −k₀ is a
            // pole of the integrand at distance ~k₀ from the interval ends: grade
            // the intervals geometrically from k₀ up to 1/h
            let mut b = 2.0 * k0;
            while b < 1.0 / h {
                breaks.push(b);
                b *= 2.0;
            }
        }
        breaks.sort_by(f64::total_cmp);
        // In deep-ish water (Kh ≳ 7) k₀ − K ≈ 2K e^{−2Kh} is tiny: an interval
        // [K, k₀] a few ulps wide would put nodes where the two subtracted
        // poles' 1/(k − p) are ~1e16 and not exactly those of the computed
        // integrand (the solve failed as singular at Kh ≈ 15–18.5). The
        // subtracted integrand is smooth across both poles, so a break this
        // close to the previous one is dropped: the poles are then handled
        // together (both still subtracted and their logarithms added back),
        // continuous in k₀ − K down to k₀ = K in floating point.
        let merge = 1e-6 / h;
        breaks.dedup_by(|b, a| *b - *a < merge && *a > 0.0);
        let rule = gauss8();
        let (mut nodes, mut weights) = (Vec::new(), Vec::new());
        for w in breaks.windows(2) {
            let (lo, hi) = (w[0], w[1]);
            if hi <= lo {
                continue;
            }
            let pieces = ((hi - lo) * h).ceil().max(1.0) as usize;
            let step = (hi - lo) / pieces as f64;
            for p in 0..pieces {
                let half = 0.5 * step;
                let mid = lo + step * p as f64 + half;
                for (x, wt) in rule.nodes.iter().zip(&rule.weights) {
                    nodes.push(mid + half * x);
                    weights.push(wt * half);
                }
            }
        }
        let (log_k0, log_k) = if poles {
            (((upper - k0) / k0).ln(), ((upper - kk) / kk).ln())
        } else {
            (0.0, 0.0)
        };
        KRule {
            nodes,
            weights,
            poles,
            k0,
            kk,
            log_k0,
            log_k,
        }
    }
}

// ---------------------------------------------------------------------------
// ω → ∞ and ω → 0 in depth h (docs/theory/bem.md §1c)
// ---------------------------------------------------------------------------

/// Euler's constant γ.
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Horizontal distance (in depths) from which the limit Green functions use
/// the eigenfunction (mode) expansions instead of the image series.
pub const LIMIT_MODES_MIN_R_OVER_H: f64 = 0.5;

/// Which limit of the free-surface condition: φ = 0 on z = 0 (ω → ∞) or
/// ∂φ/∂z = 0 on z = 0 (ω → 0), with ∂φ/∂z = 0 on the bed z = −h in both.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DepthLimit {
    /// ω → ∞: G∞ = Σ_m (−1)^m [1/D(z−ζ−2mh) − 1/D(z+ζ−2mh)], D(u) = √(R²+u²).
    InfiniteFrequency,
    /// ω → 0: G₀ = Σ_m [1/D(z−ζ−2mh) + 1/D(z+ζ−2mh)] − Σ_{m≠0} 1/(|m|h) (the
    /// divergent constant removed; see [`limit_modes`] for the constant).
    ZeroFrequency,
}

/// (1/D, ∂R, ∂u) of 1/D(u) = 1/√(R² + u²).
#[inline]
fn inv_d(r: f64, u: f64) -> [f64; 3] {
    let d = (r * r + u * u).sqrt();
    let d3 = d * d * d;
    [1.0 / d, -r / d3, -u / d3]
}

/// The limit Green function by its image series (value, ∂R, ∂z, ∂ζ), without
/// the terms the solver integrates over the panels: 1/r ∓ 1/r′ + 1/r₂ (upper
/// sign ω → ∞). ω → ∞: symmetric partial sums |m| ≤ M alternate in sign; the
/// last 7 (M = 24…30) are averaged 6 times (repeated averaging, error
/// O(M^{−8})). ω → 0: the pairs ±m decay like m^{−3}; the tail |m| > M = 48
/// is the integral of the pair sum from M + ½ (midpoint rule, error O(M^{−4}):
/// < 1e-8 relative for R ≤ h/2, |z ± ζ| ≤ 2h, in the tests):
/// (1/h)[ln 4h + ln(M+½) − ½ ln(u₁+s₁) − ½ ln(u₂+s₂)] per lattice offset c,
/// u₁,₂ = 2(M+½)h ∓ c, s = √(u² + R²).
pub fn limit_images(which: DepthLimit, h: f64, r: f64, z: f64, zeta: f64) -> [f64; 4] {
    let cm = z - zeta;
    let cp = z + zeta;
    // term of offset u with ∂u/∂z = 1, ∂u/∂ζ = s_zeta, weight w
    let add = |acc: &mut [f64; 4], u: f64, s_zeta: f64, w: f64| {
        let t = inv_d(r, u);
        acc[0] += w * t[0];
        acc[1] += w * t[1];
        acc[2] += w * t[2];
        acc[3] += w * t[2] * s_zeta;
    };
    match which {
        DepthLimit::InfiniteFrequency => {
            const M0: i32 = 24;
            const LEVELS: usize = 6;
            let mut acc = [0.0; 4];
            // m = 0 and m = −1 (second lattice) are the Rankine terms of the solver
            add(&mut acc, cm - 2.0 * h, -1.0, -1.0); // m = 1, first lattice
            add(&mut acc, cm + 2.0 * h, -1.0, -1.0); // m = −1, first lattice
            add(&mut acc, cp - 2.0 * h, 1.0, 1.0); // m = 1, second lattice (−(−1)^m)
            // the four terms ±m of both lattices, m ≥ 2: m = −M0 … −2 of the second
            // lattice are at cp + 2mh; its m = −1 term is the bed image (not included)
            let level = |acc: &mut [f64; 4], m: i32| {
                let sgn = if m % 2 == 0 { 1.0 } else { -1.0 };
                let mh = 2.0 * h * m as f64;
                add(acc, cm - mh, -1.0, sgn);
                add(acc, cm + mh, -1.0, sgn);
                add(acc, cp - mh, 1.0, -sgn);
                add(acc, cp + mh, 1.0, -sgn);
            };
            for m in 2..=M0 {
                level(&mut acc, m);
            }
            let mut partial = vec![acc];
            for m in M0 + 1..=M0 + LEVELS as i32 {
                level(&mut acc, m);
                partial.push(acc);
            }
            while partial.len() > 1 {
                partial = partial
                    .windows(2)
                    .map(|w| std::array::from_fn(|i| 0.5 * (w[0][i] + w[1][i])))
                    .collect();
            }
            partial[0]
        }
        DepthLimit::ZeroFrequency => {
            const M: i32 = 48;
            let mut acc = [0.0; 4];
            for m in 1..=M {
                let mh = 2.0 * h * m as f64;
                add(&mut acc, cm - mh, -1.0, 1.0);
                add(&mut acc, cm + mh, -1.0, 1.0);
                add(&mut acc, cp - mh, 1.0, 1.0);
                if m >= 2 {
                    add(&mut acc, cp + mh, 1.0, 1.0);
                }
                acc[0] -= 2.0 / (m as f64 * h);
            }
            // tail |m| > M of both lattices
            let t = M as f64 + 0.5;
            for (c, s_zeta) in [(cm, -1.0), (cp, 1.0)] {
                let u1 = 2.0 * t * h - c;
                let u2 = 2.0 * t * h + c;
                let s1 = (u1 * u1 + r * r).sqrt();
                let s2 = (u2 * u2 + r * r).sqrt();
                acc[0] += ((4.0 * h).ln() + t.ln() - 0.5 * (u1 + s1).ln() - 0.5 * (u2 + s2).ln()) / h;
                acc[1] += -0.5 / h * (r / s1 / (u1 + s1) + r / s2 / (u2 + s2));
                let dc = 0.5 / h * (1.0 / s1 - 1.0 / s2);
                acc[2] += dc;
                acc[3] += dc * s_zeta;
            }
            acc
        }
    }
}

/// The full limit Green function by its eigenfunction expansion, R > 0
/// (value, ∂R, ∂z, ∂ζ):
///
/// ```text
/// ω → ∞: G∞ = (4/h) Σ_{n≥0} cos μₙ(z+h) cos μₙ(ζ+h) K₀(μₙR),   μₙ = (n+½)π/h,
/// ω → 0: G₀ = −(2/h)[ln(R/4h) + γ] + (4/h) Σ_{n≥1} cos νₙ(z+h) cos νₙ(ζ+h) K₀(νₙR),  νₙ = nπ/h
/// ```
///
/// (the layer's modes with φ = 0 resp. ∂φ/∂z = 0 on z = 0 and ∂φ/∂z = 0 on
/// z = −h, normalised so that the singularity is 1/r; the constant of G₀ is
/// the one of the regularised image sum of [`limit_images`], by Poisson
/// summation of Σ_m 1/√(R² + (c − 2mh)²)). Terms until the argument exceeds 45.
pub fn limit_modes(which: DepthLimit, h: f64, r: f64, z: f64, zeta: f64) -> [f64; 4] {
    let mut out = [0.0; 4];
    let (first, offset) = match which {
        DepthLimit::InfiniteFrequency => (0usize, 0.5),
        DepthLimit::ZeroFrequency => {
            out[0] = -2.0 / h * ((r / (4.0 * h)).ln() + EULER_GAMMA);
            out[1] = -2.0 / (h * r);
            (1usize, 0.0)
        }
    };
    for n in first.. {
        let mu = (n as f64 + offset) * PI / h;
        let x = mu * r;
        if x > 45.0 {
            break;
        }
        let (k0, k1) = bessel_k0_k1(x);
        let (sa, ca) = (mu * (z + h)).sin_cos();
        let (sb, cb) = (mu * (zeta + h)).sin_cos();
        let f = 4.0 / h;
        out[0] += f * ca * cb * k0;
        out[1] -= f * ca * cb * mu * k1;
        out[2] -= f * mu * sa * cb * k0;
        out[3] -= f * mu * ca * sb * k0;
    }
    out
}

/// The limit Green function minus the Rankine terms the solver integrates
/// exactly, 1/r ∓ 1/r′ + 1/r₂ (upper sign ω → ∞; r′ the free-surface image,
/// r₂ the bed image, offset z + ζ + 2h): [value, ∂R, ∂z, ∂ζ] for depth h,
/// horizontal distance `r_m`, field depth `z_m`, source depth `zeta_m` (both
/// clamped to [−h, 0]). Image series for R < h/2, modes beyond.
pub fn limit_part(which: DepthLimit, depth_m: f64, r_m: f64, z_m: f64, zeta_m: f64) -> [f64; 4] {
    let h = depth_m;
    let (z, zeta) = (z_m.clamp(-h, 0.0), zeta_m.clamp(-h, 0.0));
    if r_m < LIMIT_MODES_MIN_R_OVER_H * h {
        return limit_images(which, h, r_m, z, zeta);
    }
    let mut g = limit_modes(which, h, r_m, z, zeta);
    let s = match which {
        DepthLimit::InfiniteFrequency => -1.0,
        DepthLimit::ZeroFrequency => 1.0,
    };
    for (u, s_zeta, w) in [
        (z - zeta, -1.0, 1.0),
        (z + zeta, 1.0, s),
        (z + zeta + 2.0 * h, 1.0, 1.0),
    ] {
        let t = inv_d(r_m, u);
        g[0] -= w * t[0];
        g[1] -= w * t[1];
        g[2] -= w * t[2];
        g[3] -= w * t[2] * s_zeta;
    }
    g
}

#[cfg(test)]
mod tests {
    use super::*;

    /// G − 1/r by brute force: 1/r₂ + the PV integral of the defining
    /// integrand (folded about k₀, adaptive Simpson) − iπ c₀ J₀(k₀R), and the
    /// same for the three derivatives (numerators differentiated).
    fn brute(kk: f64, h: f64, r: f64, z: f64, zeta: f64) -> [C; 4] {
        let k0 = k0_rad_m(kk, h);
        let v = z + zeta;
        let f = |k: f64, which: usize| -> f64 {
            let ea = (-2.0 * k * (z + h)).exp();
            let eb = (-2.0 * k * (zeta + h)).exp();
            let eh = (-2.0 * k * h).exp();
            let num = (k + kk) * (k * v).exp() / ((k - kk) - (k + kk) * eh);
            match which {
                0 => num * (1.0 + ea) * (1.0 + eb) * libm::j0(k * r),
                1 => -num * (1.0 + ea) * (1.0 + eb) * k * libm::j1(k * r),
                2 => num * k * (1.0 - ea) * (1.0 + eb) * libm::j0(k * r),
                _ => num * k * (1.0 + ea) * (1.0 - eb) * libm::j0(k * r),
            }
        };
        let ea = (-2.0 * k0 * (z + h)).exp();
        let eb = (-2.0 * k0 * (zeta + h)).exp();
        let eh = (-2.0 * k0 * h).exp();
        let n0 = (k0 + kk) * (k0 * v).exp() / (1.0 - eh + 2.0 * h * (k0 + kk) * eh);
        let res = [
            n0 * (1.0 + ea) * (1.0 + eb) * libm::j0(k0 * r),
            -n0 * (1.0 + ea) * (1.0 + eb) * k0 * libm::j1(k0 * r),
            n0 * k0 * (1.0 - ea) * (1.0 + eb) * libm::j0(k0 * r),
            n0 * k0 * (1.0 + ea) * (1.0 - eb) * libm::j0(k0 * r),
        ];
        // decay rate of the slowest term: e^{kv} (v ≤ −0.2h in the tests)
        let top = 2.0 * k0 + 60.0 / (-v).min(h);
        // the bed image 1/r₂
        let rk = {
            let dz = z + zeta + 2.0 * h;
            let d = (r * r + dz * dz).sqrt();
            let d3 = d * d * d;
            [1.0 / d, -r / d3, -dz / d3, -dz / d3]
        };
        // composite 16-point Gauss–Legendre on short intervals (brute force)
        let rule = crate::special::GaussLegendre::new(16);
        let mut acc = [0.0; 4];
        let mut integrate = |lo: f64, hi: f64, width: f64, folded: bool| {
            let n = ((hi - lo) / width).ceil().max(1.0) as usize;
            let step = (hi - lo) / n as f64;
            for i in 0..n {
                let a = lo + step * i as f64;
                for w in 0..4 {
                    acc[w] += rule.integrate(a, a + step, |t| {
                        if folded {
                            f(k0 + t, w) + f(k0 - t, w)
                        } else {
                            f(t, w)
                        }
                    });
                }
            }
        };
        integrate(0.0, k0, 0.02 / h, true);
        integrate(2.0 * k0, top, 0.1 / h, false);
        std::array::from_fn(|w| C::new(rk[w] + acc[w], -PI * res[w]))
    }

    fn ours_full(kk: f64, h: f64, r: f64, z: f64, zeta: f64) -> [C; 4] {
        let w = wave_part(kk, h, r, z, zeta);
        // without the direct 1/r (singular at R = 0, z = ζ): the two images
        let mut o = [w.g, w.dg_dr, w.dg_dz, w.dg_dzeta];
        for dz in [z + zeta, z + zeta + 2.0 * h] {
            let d = (r * r + dz * dz).sqrt();
            let d3 = d * d * d;
            o[0] += 1.0 / d;
            o[1] -= r / d3;
            o[2] -= dz / d3;
            o[3] -= dz / d3;
        }
        o
    }

    fn rel(a: C, b: C, scale: f64) -> f64 {
        (a - b).norm() / b.norm().max(scale)
    }

    #[test]
    fn roots() {
        let (kk, h) = (0.3, 7.0);
        let k0 = k0_rad_m(kk, h);
        assert!((k0 * (k0 * h).tanh() - kk).abs() < 1e-14);
        for (n, kn) in john_roots_rad_m(kk, h, 20).into_iter().enumerate() {
            assert!((kn * (kn * h).tan() + kk).abs() < 1e-9 * (1.0 + kn), "n={n}");
            assert!(kn * h > (n as f64 + 0.5) * PI && kn * h < (n as f64 + 1.0) * PI);
        }
    }

    #[test]
    fn bessel_k() {
        // A&S Table 9.8: K₀(1) = 0.4210244382, K₁(1) = 0.6019072302, K₀(2) = 0.1138938727
        let (a, b) = bessel_k0_k1(1.0);
        assert!((a - 0.421_024_438_2).abs() < 1e-9 && (b - 0.601_907_230_2).abs() < 1e-9);
        assert!((bessel_k0_k1(2.0).0 - 0.113_893_872_7).abs() < 1e-9);
    }

    /// Against brute force over a spread of (R/h, z/h, ζ/h, Kh): both
    /// branches (integral form below R = 2h, John's series above).
    #[test]
    fn against_brute_force() {
        let h = 1.0;
        let mut worst: f64 = 0.0;
        for &kh in &[1e-4, 1e-2, 0.1, 0.5, 1.0, 2.0, 4.0] {
            for &rh in &[0.0, 0.05, 0.3, 1.0, 1.9, 2.1, 3.5] {
                for &(z, zeta) in &[(-0.1, -0.1), (-0.5, -0.3), (-0.95, -0.9), (-0.2, -1.0)] {
                    let b = brute(kh / h, h, rh * h, z * h, zeta * h);
                    let o = ours_full(kh / h, h, rh * h, z * h, zeta * h);
                    // scale: the size of G itself (1/h) for the derivative components near zero
                    let scale = b[0].norm();
                    for i in 0..4 {
                        if rh == 0.0 && i == 1 {
                            continue;
                        }
                        let e = rel(o[i], b[i], scale);
                        worst = worst.max(e);
                        assert!(
                            e < 1e-6,
                            "Kh={kh} R/h={rh} z={z} ζ={zeta} comp {i}: {} vs {} ({e:e})",
                            o[i],
                            b[i]
                        );
                    }
                }
            }
        }
        eprintln!("finite-depth G: worst relative difference to brute force {worst:.2e}");
    }

    /// The tabulated wave part ([`crate::green::finite_table`], what the
    /// solver uses) against the same brute force, at the points of
    /// `against_brute_force` and the same tolerance.
    #[test]
    fn table_against_brute_force() {
        let h = 1.0;
        let mut worst: f64 = 0.0;
        for &kh in &[1e-4, 1e-2, 0.1, 0.5, 1.0, 2.0, 4.0] {
            let t = crate::green::finite_table::FiniteDepthTable::new(kh / h, h);
            for &rh in &[0.0, 0.05, 0.3, 1.0, 1.9, 2.1, 3.5] {
                for &(z, zeta) in &[(-0.1, -0.1), (-0.5, -0.3), (-0.95, -0.9), (-0.2, -1.0)] {
                    let (r, z, zeta) = (rh * h, z * h, zeta * h);
                    let b = brute(kh / h, h, r, z, zeta);
                    let w = t.wave_part(r, z, zeta);
                    let mut o = [w.g, w.dg_dr, w.dg_dz, w.dg_dzeta];
                    for dz in [z + zeta, z + zeta + 2.0 * h] {
                        let d = (r * r + dz * dz).sqrt();
                        let d3 = d * d * d;
                        o[0] += 1.0 / d;
                        o[1] -= r / d3;
                        o[2] -= dz / d3;
                        o[3] -= dz / d3;
                    }
                    for i in 0..4 {
                        if rh == 0.0 && i == 1 {
                            continue;
                        }
                        let e = rel(o[i], b[i], b[0].norm());
                        worst = worst.max(e);
                        assert!(
                            e < 1e-6,
                            "Kh={kh} R/h={rh} z={z} ζ={zeta} comp {i}: {} vs {}",
                            o[i],
                            b[i]
                        );
                    }
                }
            }
        }
        eprintln!("tabulated finite-depth G: worst relative difference to brute force {worst:.2e}");
    }

    /// Issue 14 bug 1a: where tanh(Kh) = 1 to a few ulps (Kh ≈ 15–18.5, k₀ − K
    /// ≈ 2K e^{−2Kh}) the direct and the tabulated wave parts against the
    /// same brute force and tolerance as `against_brute_force`, through the
    /// band into the deep-water range (k₀ = K in floating point). Everywhere
    /// < 1e-6 (before issue 14 §4b 2.4e-6 where K·r′ ∈ [20, 21.4], just past the
    /// deep-water function's switch to its asymptotic series, then at ρ = 20,
    /// now at 24: `deep::ASYMPTOTIC_RHO`).
    #[test]
    fn large_kh_against_brute_force() {
        let h = 1.0;
        let mut worst: f64 = 0.0;
        for &kh in &[8.0, 12.0, 15.0, 16.5, 17.15, 17.68, 18.5, 20.0, 25.0, 40.0] {
            let t = crate::green::finite_table::FiniteDepthTable::new(kh / h, h);
            for &rh in &[0.0, 0.05, 0.3, 1.0, 1.9, 2.1, 3.5] {
                for &(z, zeta) in &[(-0.1, -0.1), (-0.5, -0.3), (-0.95, -0.9), (-0.2, -1.0)] {
                    let (r, z, zeta) = (rh * h, z * h, zeta * h);
                    let b = brute(kh / h, h, r, z, zeta);
                    let direct = ours_full(kh / h, h, r, z, zeta);
                    let w = t.wave_part(r, z, zeta);
                    let mut tab = [w.g, w.dg_dr, w.dg_dz, w.dg_dzeta];
                    for dz in [z + zeta, z + zeta + 2.0 * h] {
                        let d = (r * r + dz * dz).sqrt();
                        let d3 = d * d * d;
                        tab[0] += 1.0 / d;
                        tab[1] -= r / d3;
                        tab[2] -= dz / d3;
                        tab[3] -= dz / d3;
                    }
                    for i in 0..4 {
                        if rh == 0.0 && i == 1 {
                            continue;
                        }
                        for (what, o) in [("direct", direct[i]), ("table", tab[i])] {
                            let e = rel(o, b[i], b[0].norm());
                            worst = worst.max(e);
                            assert!(
                                e < 1e-6,
                                "{what} Kh={kh} R/h={rh} z={z} ζ={zeta} comp {i}: {o} vs {} ({e:e})",
                                b[i]
                            );
                        }
                    }
                }
            }
        }
        eprintln!("finite-depth G at large Kh: worst relative difference to brute force {worst:.2e}");
    }

    /// Both branches agree where they meet and around it.
    #[test]
    fn branches_agree() {
        let h = 2.0;
        for &kh in &[1e-4, 1e-3, 0.01, 0.2, 1.5, 6.0] {
            for &rh in &[1.2, 2.0, 3.0] {
                let (z, zeta) = (-0.4 * h, -0.7 * h);
                let kk = kh / h;
                let john = john_series(kk, h, rh * h, z, zeta);
                let rk = rankine_terms(h, rh * h, z, zeta);
                let d = deep::wave_part(kk, rh * h, z + zeta);
                let rem = remainder(kk, h, rh * h, z, zeta);
                let integral = [
                    d.g + rem[0] + rk[0],
                    d.dg_dr + rem[1] + rk[1],
                    d.dg_dv + rem[2] + rk[2],
                ];
                for i in 0..3 {
                    let e = rel(john[i], integral[i], john[0].norm());
                    assert!(
                        e < 1e-6,
                        "Kh={kh} R/h={rh} comp {i}: {} vs {} ({e:e})",
                        john[i],
                        integral[i]
                    );
                }
            }
        }
    }

    /// h → large: G_w tends to the infinite-depth function; the difference
    /// is the sum of the far images (distances ≈ 2h, 4h), so O(1/h).
    #[test]
    fn deep_limit() {
        let kk = 1.0;
        for &h in &[100.0, 1000.0] {
            for &(r, z, zeta) in &[
                (0.3, -0.2, -0.5),
                (2.0, -1.0, -0.1),
                (5.0, -0.5, -0.5),
                (0.0, -0.3, -0.3),
            ] {
                let f = wave_part(kk, h, r, z, zeta);
                let d = deep::wave_part(kk, r, z + zeta);
                assert!(
                    (f.g - d.g).norm() < 2.0 / h,
                    "h={h} {r} {z} {zeta}: {} vs {}",
                    f.g,
                    d.g
                );
                assert!(
                    (f.dg_dz - d.dg_dv).norm() < 2.0 / h,
                    "h={h}: {} vs {}",
                    f.dg_dz,
                    d.dg_dv
                );
                assert!((f.dg_dr - d.dg_dr).norm() < 2.0 / h);
            }
        }
    }

    /// The two representations of each limit Green function (image series
    /// with the Rankine terms added back, eigenfunction expansion) agree, and
    /// the boundary conditions hold: G∞ = 0 on z = 0, ∂G/∂z = 0 on z = −h.
    #[test]
    fn limit_green_functions() {
        let h = 2.0;
        let mut worst: f64 = 0.0;
        for which in [DepthLimit::InfiniteFrequency, DepthLimit::ZeroFrequency] {
            let s = if which == DepthLimit::InfiniteFrequency {
                -1.0
            } else {
                1.0
            };
            // the image series is used below R = h/2; 0.8h checks the overlap
            for &rh in &[0.05, 0.3, 0.5, 0.8] {
                for &(z, zeta) in &[(-0.1, -0.3), (-1.0, -1.9), (-1.9, -0.05), (-0.6, -0.6)] {
                    let r = rh * h;
                    let mut im = limit_images(which, h, r, z, zeta);
                    for (u, sz, w) in [
                        (z - zeta, -1.0, 1.0),
                        (z + zeta, 1.0, s),
                        (z + zeta + 2.0 * h, 1.0, 1.0),
                    ] {
                        let t = inv_d(r, u);
                        im[0] += w * t[0];
                        im[1] += w * t[1];
                        im[2] += w * t[2];
                        im[3] += w * t[2] * sz;
                    }
                    let mo = limit_modes(which, h, r, z, zeta);
                    for i in 0..4 {
                        let e = (im[i] - mo[i]).abs() / mo[0].abs().max(1.0 / h);
                        worst = worst.max(e);
                        assert!(
                            e < 1e-8,
                            "{which:?} R/h={rh} z={z} ζ={zeta} comp {i}: {} vs {}",
                            im[i],
                            mo[i]
                        );
                    }
                }
            }
        }
        eprintln!("limit Green functions: images vs modes worst {worst:.2e}");
        for &r in &[0.1, 1.0, 3.0] {
            let top = limit_part(DepthLimit::InfiniteFrequency, h, r, 0.0, -0.7);
            let t = inv_d(r, -0.7); // 1/r − 1/r′ = 0 on z = 0; bed image 1/r₂ at offset 2h − 0.7
            let b = inv_d(r, 2.0 * h - 0.7);
            assert!(
                (top[0] + b[0] + t[0] - t[0]).abs() < 1e-9,
                "G∞(z=0) = {}",
                top[0] + b[0]
            );
            for which in [DepthLimit::InfiniteFrequency, DepthLimit::ZeroFrequency] {
                let s = if which == DepthLimit::InfiniteFrequency {
                    -1.0
                } else {
                    1.0
                };
                let (z, zeta) = (-h, -0.4);
                let mut g = limit_part(which, h, r, z, zeta);
                for (u, w) in [(z - zeta, 1.0), (z + zeta, s), (z + zeta + 2.0 * h, 1.0)] {
                    g[2] += w * inv_d(r, u)[2];
                }
                assert!(g[2].abs() < 1e-8, "{which:?} ∂G/∂z on the bed = {}", g[2]);
            }
        }
    }

    /// Near the body (R ≪ 1/k₀) the finite-frequency G tends to the
    /// zero-frequency one plus the constant −(2/h) ln(2k₀h) (the propagating
    /// mode −(π/h)Y₀(k₀R) against the n = 0 mode −(2/h)[ln(R/4h) + γ]); the
    /// remainder is O(Kh).
    #[test]
    fn zero_frequency_limit_of_g() {
        let h = 2.0;
        for &kh in &[1e-3, 1e-5] {
            let kk = kh / h;
            let k0 = k0_rad_m(kk, h);
            for &(rh, z, zeta) in &[
                (0.01, -0.1, -0.2),
                (0.1, -0.5, -0.9),
                (0.3, -1.0, -0.1),
                (0.8, -0.2, -0.2),
            ] {
                let w = wave_part(kk, h, rh * h, z, zeta);
                let l = limit_part(DepthLimit::ZeroFrequency, h, rh * h, z, zeta);
                let expected = -2.0 / h * (2.0 * k0 * h).ln();
                // the O(Kh) remainder: 3e-3 at Kh = 1e-3, 4e-5 at Kh = 1e-5
                assert!((w.g.re - l[0] - expected).abs() < 10.0 * kh, "Kh {kh} R/h {rh}");
            }
        }
    }
}
