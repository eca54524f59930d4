//! Special functions for the free-surface Green function: the scaled complex
//! exponential integral e^z E₁(z), Struve functions H₀, H₁ and Gauss–Legendre
//! rules. Pure Rust, no C dependencies.
//!
//! * E₁(z): power series (Abramowitz & Stegun 5.1.11) for |z| ≤ 2 and in the
//!   left half-plane near the negative real axis (where the series terms have
//!   one sign and do not cancel), a continued fraction (A&S 5.1.22, evaluated
//!   by the modified Lentz method) elsewhere, and the asymptotic series
//!   (A&S 5.1.51) for |z| ≥ 40.
//! * H₀, H₁: power series (A&S 12.1.3), used for x ≤ 20 only (relative
//!   cancellation error below 1e-8 there).
//! * J₀, J₁ ([`bessel_j0_j1`]): a cubic Hermite table on [0, 64] (error
//!   bound below), libm beyond.

use num_complex::Complex64;
use std::sync::OnceLock;

/// Euler's constant γ.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// e^z E₁(z) on the principal branch (cut along the negative real axis;
/// for z on the cut the value from Im z = +0 is returned).
pub fn exp_e1(z: Complex64) -> Complex64 {
    let r = z.norm_sqr().sqrt();
    if r >= 40.0 {
        // A&S 5.1.51: e^z E1(z) ~ Σ (-1)^n n! / z^(n+1), optimal truncation.
        let inv = 1.0 / z;
        let mut term = inv;
        let mut sum = term;
        let mut n = 1.0;
        while n < r {
            let next = -term * inv * n;
            if next.norm_sqr() > term.norm_sqr() {
                break;
            }
            term = next;
            sum += term;
            if term.norm_sqr() < 1e-34 * sum.norm_sqr() {
                break;
            }
            n += 1.0;
        }
        return sum;
    }
    let use_series = r <= 2.0 || (z.re < 0.0 && z.im.abs() < (-z.re).max(3.0) && r < 40.0);
    if use_series {
        z.exp() * e1_series(z)
    } else {
        exp_e1_continued_fraction(z)
    }
}

/// E₁(z) by its power series, A&S 5.1.11: E₁(z) = −γ − ln z − Σ (−z)ⁿ/(n·n!).
fn e1_series(z: Complex64) -> Complex64 {
    let mut sum = Complex64::new(0.0, 0.0);
    let mut term = Complex64::new(1.0, 0.0); // (−z)^n / n!
    for n in 1..200 {
        term *= -z / n as f64;
        let add = term / n as f64;
        sum += add;
        if add.norm_sqr() < 1e-34 * sum.norm_sqr().max(1e-300) {
            break;
        }
    }
    // On the negative real axis take the value from above (ln z with arg = +π).
    let log_z = if z.im == 0.0 && z.re < 0.0 {
        Complex64::new((-z.re).ln(), std::f64::consts::PI)
    } else {
        z.ln()
    };
    -EULER_GAMMA - log_z - sum
}

/// e^z E₁(z) by the continued fraction A&S 5.1.22,
/// E₁(z) = e^{−z} (1/(z+ 1/(1+ 1/(z+ 2/(1+ 2/(z+ …)))))), written in the even
/// form e^z E₁(z) = 1/(z+1− 1²/(z+3− 2²/(z+5− …))) and evaluated by the
/// modified Lentz algorithm.
fn exp_e1_continued_fraction(z: Complex64) -> Complex64 {
    let tiny = 1e-300;
    let mut b = z + 1.0;
    let mut c = Complex64::new(1.0 / tiny, 0.0);
    let mut d = 1.0 / b;
    let mut h = d;
    for i in 1..2000 {
        let a = -((i * i) as f64);
        b += 2.0;
        d = 1.0 / (a * d + b);
        c = b + a / c;
        if c.re.abs() + c.im.abs() < tiny {
            c = Complex64::new(tiny, 0.0);
        }
        let del = c * d;
        h *= del;
        if (del - 1.0).norm_sqr() < 1e-32 {
            break;
        }
    }
    h
}

/// Struve function H₀(x) for 0 ≤ x ≤ 20 (A&S 12.1.3).
pub fn struve_h0(x: f64) -> f64 {
    struve_series(x, 0)
}

/// Struve function H₁(x) for 0 ≤ x ≤ 20 (A&S 12.1.3).
pub fn struve_h1(x: f64) -> f64 {
    struve_series(x, 1)
}

/// H_ν(x) = Σ_k (−1)^k (x/2)^{2k+ν+1} / (Γ(k+3/2) Γ(k+ν+3/2)).
fn struve_series(x: f64, nu: u32) -> f64 {
    let sqrt_pi = std::f64::consts::PI.sqrt();
    let h = 0.5 * x;
    let (mut term, g2) = if nu == 0 {
        (h / (0.25 * std::f64::consts::PI), 1.5)
    } else {
        (h * h / (0.5 * sqrt_pi * 0.75 * sqrt_pi), 2.5)
    };
    let mut sum = term;
    let h2 = h * h;
    for k in 0..200 {
        let kf = k as f64;
        term *= -h2 / ((kf + 1.5) * (kf + g2));
        sum += term;
        if term.abs() < 1e-17 * sum.abs().max(1e-300) {
            break;
        }
    }
    sum
}

/// Step of the J₀, J₁ table ([`bessel_j0_j1`]).
const BESSEL_STEP: f64 = 1.0 / 64.0;
/// Nodes of the J₀, J₁ table: 0 … [`BESSEL_TABLE_MAX`].
const BESSEL_N: usize = 4097;
/// Beyond this argument [`bessel_j0_j1`] calls libm.
pub const BESSEL_TABLE_MAX: f64 = 64.0;

/// Per node [J₀, J₁, J₁′] (J₀′ = −J₁ from the node's own J₁).
fn bessel_table() -> &'static [[f64; 3]] {
    static T: OnceLock<Vec<[f64; 3]>> = OnceLock::new();
    T.get_or_init(|| {
        (0..BESSEL_N)
            .map(|i| {
                let x = i as f64 * BESSEL_STEP;
                let (j0, j1) = (libm::j0(x), libm::j1(x));
                // J₁′ = J₀ − J₁/x (A&S 9.1.27), ½ at x = 0
                let dj1 = if i == 0 { 0.5 } else { j0 - j1 / x };
                [j0, j1, dj1]
            })
            .collect()
    })
}

/// (J₀(x), J₁(x)) for x ≥ 0 without libm's argument reduction: cubic Hermite
/// interpolation of the values and exact derivatives (J₀′ = −J₁,
/// J₁′ = J₀ − J₁/x) at nodes 1/64 apart on [0, 64], libm beyond (and for
/// x < 0 or NaN). Error bound (cubic Hermite, e.g. Stoer & Bulirsch §2.1.5):
/// |f − p| ≤ Δ⁴/384 · max|f⁗| with |J_n^{(k)}| ≤ 1 for every real argument
/// (A&S 9.1.5 and 9.1.30: J_n^{(k)} = 2^{−k} Σ_j (−1)^j C(k,j) J_{n−k+2j}, |J_m| ≤ 1),
/// so ≤ 1.6e-10 absolute (tested against libm and the integral form).
/// The Green function's imaginary part and the deep table's log-subtracted
/// form call it for every pair (issue 14 §3: libm's J₀, J₁ were 11.6 % of
/// the tanker's run).
#[inline]
pub fn bessel_j0_j1(x: f64) -> (f64, f64) {
    if !(0.0..BESSEL_TABLE_MAX).contains(&x) {
        return (libm::j0(x), libm::j1(x));
    }
    let u = x * (1.0 / BESSEL_STEP);
    let i = u as usize;
    let t = u - i as f64;
    let t2 = t * t;
    let t3 = t2 * t;
    let h01 = 3.0 * t2 - 2.0 * t3;
    let h00 = 1.0 - h01;
    let h10 = (t3 - 2.0 * t2 + t) * BESSEL_STEP;
    let h11 = (t3 - t2) * BESSEL_STEP;
    let tab = bessel_table();
    let (a, b) = (tab[i], tab[i + 1]);
    let j0 = h00 * a[0] + h01 * b[0] - h10 * a[1] - h11 * b[1];
    let j1 = h00 * a[1] + h01 * b[1] + h10 * a[2] + h11 * b[2];
    (j0, j1)
}

/// From this argument on [`bessel_j_y_01`] uses Hankel's expansions.
pub const HANKEL_MIN_X: f64 = 25.0;

/// c_k = (μ − (2k − 1)²)/(8k) of Hankel's expansions for ν = 0, 1 (μ = 4ν²),
/// k = 1 … 24: the term ratio a_k/a_{k−1} (A&S 9.2.9–9.2.10).
const HANKEL_RATIO: [[f64; 24]; 2] = {
    let mut c = [[0.0; 24]; 2];
    let mut k = 1;
    while k <= 24 {
        let o = (2 * k - 1) as f64;
        c[0][k - 1] = (0.0 - o * o) / (8.0 * k as f64);
        c[1][k - 1] = (4.0 - o * o) / (8.0 * k as f64);
        k += 1;
    }
    c
};

/// (J₀, J₁, Y₀, Y₁)(x) for x ≥ [`HANKEL_MIN_X`] by Hankel's asymptotic
/// expansions (A&S 9.2.5–9.2.10) with one sine and cosine:
/// J_ν = √(2/(πx))(P_ν cos χ_ν − Q_ν sin χ_ν), Y_ν = √(2/(πx))(P_ν sin χ_ν +
/// Q_ν cos χ_ν), χ_ν = x − (ν/2 + ¼)π, P_ν = Σ(−1)ᵏa₂ₖ/x²ᵏ, Q_ν =
/// Σ(−1)ᵏa₂ₖ₊₁/x²ᵏ⁺¹, a_k = Π_{j ≤ k}(4ν² − (2j − 1)²)/(k! 8ᵏ); summed until
/// a term is below 1e-17 (24 terms at most: at x = 25 the 17th is ≈ 1e-16,
/// and the smallest term, ≈ e^{−2x}, is far below), so ≈ 1e-16 absolute
/// (tested against libm). libm's four functions each reduce the argument and
/// take their own sine and cosine; the Green function's far field needs all
/// four at once (the asymptotic F₀ takes Y₀, Y₁; its imaginary part J₀, J₁).
/// Below [`HANKEL_MIN_X`]: J from [`bessel_j0_j1`], Y from libm.
#[inline]
pub fn bessel_j_y_01(x: f64) -> [f64; 4] {
    if !(x >= HANKEL_MIN_X && x.is_finite()) {
        let (j0, j1) = bessel_j0_j1(x);
        return [j0, j1, libm::y0(x), libm::y1(x)];
    }
    let inv = 1.0 / x;
    // P, Q for ν = 0, 1: term t_k = a_k / x^k, signs (+, +, −, −, +, +, …)
    let (mut p, mut q) = ([1.0f64; 2], [0.0f64; 2]);
    for (nu, ratio) in HANKEL_RATIO.iter().enumerate() {
        let mut t = 1.0;
        for (k, c) in ratio.iter().enumerate() {
            t *= c * inv;
            let signed = if (k + 1) % 4 < 2 { t } else { -t };
            // k + 1 odd: Q, even: P
            if k % 2 == 0 {
                q[nu] += signed;
            } else {
                p[nu] += signed;
            }
            if t.abs() < 1e-17 {
                break;
            }
        }
    }
    let (s, c) = x.sin_cos();
    // χ₀ = x − π/4: cos χ₀ = (c + s)/√2, sin χ₀ = (s − c)/√2; χ₁ = χ₀ − π/2
    let r = std::f64::consts::FRAC_1_SQRT_2;
    let (c0, s0) = ((c + s) * r, (s - c) * r);
    let (c1, s1) = (s0, -c0);
    let a = (2.0 / std::f64::consts::PI * inv).sqrt();
    [
        a * (p[0] * c0 - q[0] * s0),
        a * (p[1] * c1 - q[1] * s1),
        a * (p[0] * s0 + q[0] * c0),
        a * (p[1] * s1 + q[1] * c1),
    ]
}

/// A Gauss–Legendre rule on [−1, 1]: nodes and weights.
#[derive(Debug, Clone)]
pub struct GaussLegendre {
    pub nodes: Vec<f64>,
    pub weights: Vec<f64>,
}

impl GaussLegendre {
    /// The n-point rule, nodes by Newton iteration on Pₙ (Golub–Welsch
    /// accuracy, ~1e-15).
    pub fn new(n: usize) -> Self {
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for i in 0..n {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (p, d) = legendre_and_derivative(n, x);
                dp = d;
                let dx = p / d;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let (_, d) = legendre_and_derivative(n, x);
            dp = if d != 0.0 { d } else { dp };
            nodes[i] = x;
            weights[i] = 2.0 / ((1.0 - x * x) * dp * dp);
        }
        GaussLegendre { nodes, weights }
    }

    /// ∫ₐᵇ f.
    pub fn integrate(&self, a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
        let h = 0.5 * (b - a);
        let m = 0.5 * (a + b);
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(|(x, w)| w * f(m + h * x))
            .sum::<f64>()
            * h
    }
}

fn legendre_and_derivative(n: usize, x: f64) -> (f64, f64) {
    let mut p0 = 1.0;
    let mut p1 = x;
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    let d = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, d)
}

/// The shared 8-point rule.
pub fn gauss8() -> &'static GaussLegendre {
    static R: OnceLock<GaussLegendre> = OnceLock::new();
    R.get_or_init(|| GaussLegendre::new(8))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hankel's expansions against libm's J₀, J₁, Y₀, Y₁ (each ≈ 1 ulp) from
    /// x = 25, where the 17th term is ≈ 1e-16, to 10⁴ (the values are
    /// ≤ √(2/(πx)) ≤ 0.16, so 1e-15 absolute is a few ulp), and the libm /
    /// table branch below 25 unchanged.
    #[test]
    fn hankel_bessel_functions_match_libm() {
        for i in 0..4000 {
            let x = 25.0 * (400.0f64).powf(i as f64 / 3999.0);
            let b = bessel_j_y_01(x);
            let want = [libm::j0(x), libm::j1(x), libm::y0(x), libm::y1(x)];
            for (n, (a, w)) in b.iter().zip(want).enumerate() {
                assert!((a - w).abs() < 1e-15, "x = {x}, function {n}: {a} vs {w}");
            }
        }
        let (j0, j1) = bessel_j0_j1(24.9);
        assert_eq!(bessel_j_y_01(24.9), [j0, j1, libm::y0(24.9), libm::y1(24.9)]);
    }

    #[test]
    fn exp_e1_branches_agree_where_they_overlap() {
        // Series vs continued fraction on rings 2 < |z| < 5 in all quadrants
        // except near the negative real axis (where only the series converges fast).
        // The series loses ~e^{|z|}·ε to cancellation for Re z > 0, hence 1e-11.
        for &r in &[2.5, 4.0] {
            for k in 0..24 {
                let a = -3.0 + 6.0 * k as f64 / 23.0;
                let z = Complex64::from_polar(r, a);
                if a.abs() > 2.6 {
                    continue;
                }
                let s = z.exp() * e1_series(z);
                let c = exp_e1_continued_fraction(z);
                assert!((s - c).norm() < 1e-11 * c.norm(), "z = {z}: {s} vs {c}");
            }
        }
        // Asymptotic vs continued fraction at |z| = 40.
        for k in 0..12 {
            let z = Complex64::from_polar(40.0, -2.8 + 5.6 * k as f64 / 11.0);
            let a = exp_e1(z);
            let c = exp_e1_continued_fraction(z);
            assert!((a - c).norm() < 1e-13 * c.norm(), "z = {z}: {a} vs {c}");
        }
    }

    #[test]
    fn e1_real_values() {
        // A&S Table 5.1: E1(1) = 0.219383934395520, E1(0.5) = 0.559773594776161;
        // Ei(2) = 4.954234356001890 so E1(-2 + i0) = -Ei(2) - iπ.
        assert!(((exp_e1(Complex64::new(1.0, 0.0)) / 1f64.exp()).re - 0.219_383_934_395_520).abs() < 1e-14);
        assert!(((exp_e1(Complex64::new(0.5, 0.0)) / 0.5f64.exp()).re - 0.559_773_594_776_161).abs() < 1e-14);
        let v = exp_e1(Complex64::new(-2.0, 0.0)) / (-2f64).exp();
        assert!((v.re + 4.954_234_356_001_89).abs() < 1e-13, "{v}");
        assert!((v.im + std::f64::consts::PI).abs() < 1e-13, "{v}");
    }

    #[test]
    fn bessel_table_matches_libm_and_the_integral_form() {
        // Against libm on a dense off-node grid over [0, 64] (the interpolation
        // error bound is 1.6e-10, module docs; libm itself is ≈ 1e-16), and against
        // Bessel's integral J_n(x) = (1/π)∫₀^π cos(nτ − x sin τ) dτ (A&S 9.1.21) by
        // 64-point Gauss on 16 pieces (converged to ≈ 1e-14 at x ≤ 64).
        let mut worst: f64 = 0.0;
        for k in 0..200_000 {
            let x = k as f64 * 3.2e-4 + 1.3e-5;
            let (j0, j1) = bessel_j0_j1(x);
            worst = worst.max((j0 - libm::j0(x)).abs()).max((j1 - libm::j1(x)).abs());
        }
        assert!(worst < 1.6e-10, "worst {worst:.2e}");
        let g = GaussLegendre::new(64);
        let pi = std::f64::consts::PI;
        for &x in &[0.0, 0.013, 0.7, 2.404_825_557_7, 9.99, 17.3, 33.3, 63.9] {
            let jn = |n: f64| {
                (0..16)
                    .map(|p| {
                        let (a, b) = (pi * p as f64 / 16.0, pi * (p + 1) as f64 / 16.0);
                        g.integrate(a, b, |t| (n * t - x * t.sin()).cos())
                    })
                    .sum::<f64>()
                    / pi
            };
            let (j0, j1) = bessel_j0_j1(x);
            assert!((j0 - jn(0.0)).abs() < 2e-10, "J0({x}) {j0} vs {}", jn(0.0));
            assert!((j1 - jn(1.0)).abs() < 2e-10, "J1({x}) {j1} vs {}", jn(1.0));
        }
        // beyond the table: libm itself
        assert_eq!(bessel_j0_j1(80.0), (libm::j0(80.0), libm::j1(80.0)));
        println!("J0, J1 table vs libm: worst absolute error {worst:.2e}");
    }

    #[test]
    fn struve_values() {
        // A&S Table 12.1: H0(1) = 0.568656627, H1(1) = 0.198457336; H0(5) = -0.185217, H1(5) = 0.807812...
        // Independent check: (2/π)∫0^{π/2} sin(x cos θ) dθ by 64-point Gauss.
        let g = GaussLegendre::new(64);
        for &x in &[0.3, 1.0, 5.0, 12.0, 19.5] {
            let h0 = g.integrate(0.0, std::f64::consts::FRAC_PI_2, |t| (x * t.cos()).sin()) * 2.0
                / std::f64::consts::PI;
            // H1(x) = 2/π − H0'(x), H0' = (2/π)∫cos θ cos(x cos θ).
            let dh0 = g.integrate(0.0, std::f64::consts::FRAC_PI_2, |t| {
                t.cos() * (x * t.cos()).cos()
            }) * 2.0
                / std::f64::consts::PI;
            let h1 = 2.0 / std::f64::consts::PI - dh0;
            // absolute 3e-9: the alternating series loses ~1e8·ε to cancellation at x ≈ 20
            assert!(
                (struve_h0(x) - h0).abs() < 3e-9,
                "H0({x}) {} vs {h0}",
                struve_h0(x)
            );
            assert!(
                (struve_h1(x) - h1).abs() < 3e-9,
                "H1({x}) {} vs {h1}",
                struve_h1(x)
            );
        }
        assert!((struve_h0(1.0) - 0.568_656_627).abs() < 1e-9);
        assert!((struve_h1(1.0) - 0.198_457_336).abs() < 1e-9);
    }
}
