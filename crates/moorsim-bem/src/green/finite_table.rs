//! Tabulated finite-depth Green function: the finite-minus-deep correction of
//! one frequency on a grid in two variables, so that a finite-depth
//! evaluation costs one deep-water evaluation and two table look-ups.
//!
//! # The two functions
//!
//! For R < 2h the wave part is G_w = G_w^∞(K; R, v) + ρ(R, z, ζ)
//! ([`super::finite`] module docs), with the remainder
//! ρ = ⨍ (P − Q) J₀(kR) dk − iπ(c₀J₀(k₀R) − c_K J₀(KR)). Expanding
//! e^{kv}(1+e^{−2k(z+h)})(1+e^{−2k(ζ+h)}) in P gives four exponentials
//! e^{kw} at the offsets w = v, ζ−z−2h, z−ζ−2h, −v−4h, so (v = z+ζ, d = ζ−z)
//!
//! ```text
//! ρ(R, z, ζ) = T(R, v) + S(R, d),
//! T(R, v) = A(R, v) + B(R, −v−4h),      v ∈ [−2h, 0],
//! S(R, d) = B(R, −2h+d) + B(R, −2h−d),  d ∈ [−h, h],
//! A(R, w) = ⨍ (k+K) e^{kw} [1/D(k) − 1/(k−K)] J₀(kR) dk − iπ[ρ₀e^{k₀w}J₀(k₀R) − 2Ke^{Kw}J₀(KR)],
//! B(R, w) = ⨍ (k+K) e^{kw} / D(k) J₀(kR) dk − iπ ρ₀ e^{k₀w} J₀(k₀R),
//! ```
//!
//! D(k) = (k−K) − (k+K)e^{−2kh}, ρ₀ = (k₀+K)/D′(k₀). ∂ρ/∂z = ∂T/∂v − ∂S/∂d and
//! ∂ρ/∂ζ = ∂T/∂v + ∂S/∂d. Both are analytic (every exponential decays at
//! least like e^{−kh}, no free-surface singularity), so local polynomial
//! interpolation converges fast.
//!
//! # Construction
//!
//! The integrands are products of a function of (k, R) and one of (k, w):
//! with the k-rule of [`super::finite::remainder`] (nodes kₘ, weights ωₘ),
//! the table of T on nodes (Rᵢ, vⱼ) is the matrix product
//! Tᵢⱼ = Σₘ J₀(kₘRᵢ) ωₘ Eₘⱼ plus the rank-one pole terms (the subtracted
//! c/(k − p) and their logarithms), and likewise for ∂/∂R (−kJ₁) and ∂/∂w.
//! One frequency costs (N_R + N_w)·N_k Bessel and exponential evaluations
//! and three small matrix products per function, instead of N_k Bessel
//! evaluations per pair of points.
//!
//! # Interpolation
//!
//! Uniform grids of step Δ = h/n, n = clamp(5 k₀h, 24, 96) (resolving the
//! propagating mode's J₀(k₀R) and e^{k₀w} where they matter), extended by three
//! steps beyond each end so that every look-up uses a centred 6 × 6 Lagrange
//! stencil; the value and both derivatives are tabulated separately (so the
//! gradient is as accurate as the value). Accuracy: < 1e-7 relative to |G|
//! against [`super::finite::wave_part`] over the (Kh, R/h, z/h, ζ/h) grid of
//! the tests, and so < 1e-6 against the brute-force quadrature.
//! From R = 2h on, John's series ([`super::finite::john_series`]) as before.

use faer::Mat;
use num_complex::Complex64;
use std::f64::consts::PI;

use super::deep;
use super::finite::{FiniteWavePart, JOHN_MIN_R_OVER_H, KRule};

type C = Complex64;

/// Points of the Lagrange stencil in each direction.
const STENCIL: usize = 6;
/// Nodes added beyond each end of a table's range.
const PAD: usize = 3;

/// One tabulated complex function of (R, w) with its two derivatives: per
/// node [Re f, Im f, Re ∂f/∂R, Im ∂f/∂R, Re ∂f/∂w, Im ∂f/∂w].
struct Grid {
    r0: f64,
    w0: f64,
    inv_step: f64,
    nw: usize,
    nodes: Vec<[f64; 6]>,
}

/// The finite-depth wave part of one frequency (K = ω²/g) in depth h, with
/// the remainder tabulated (module docs).
pub struct FiniteDepthTable {
    k_inf_rad_m: f64,
    depth_m: f64,
    /// k₀ and the evanescent roots kₙ John's series needs from R = 2h on
    /// (once per frequency instead of per pair).
    k0_rad_m: f64,
    john_roots_rad_m: Vec<f64>,
    t: Grid,
    s: Grid,
}

/// Lagrange weights of the STENCIL uniform nodes 0, 1, …, STENCIL−1 at u.
#[inline(always)]
fn lagrange(u: f64) -> [f64; STENCIL] {
    // 1 / Π_{n≠m}(m − n)
    const DEN: [f64; STENCIL] = [
        -1.0 / 120.0,
        1.0 / 24.0,
        -1.0 / 12.0,
        1.0 / 12.0,
        -1.0 / 24.0,
        1.0 / 120.0,
    ];
    let d: [f64; STENCIL] = std::array::from_fn(|n| u - n as f64);
    let mut left = [1.0; STENCIL];
    for m in 1..STENCIL {
        left[m] = left[m - 1] * d[m - 1];
    }
    let mut right = 1.0;
    let mut out = [0.0; STENCIL];
    for m in (0..STENCIL).rev() {
        out[m] = left[m] * right * DEN[m];
        right *= d[m];
    }
    out
}

impl Grid {
    /// [f, ∂f/∂R, ∂f/∂w] at (r, w) inside the tabulated range.
    #[inline(always)]
    fn eval(&self, r: f64, w: f64) -> [C; 3] {
        let tr = (r - self.r0) * self.inv_step;
        let tw = (w - self.w0) * self.inv_step;
        let ir = (tr.floor() as isize - 2).max(0) as usize;
        let iw = (tw.floor() as isize - 2).max(0) as usize;
        let lr = lagrange(tr - ir as f64);
        let lw = lagrange(tw - iw as f64);
        let mut acc = [0.0; 6];
        for (a, &wr) in lr.iter().enumerate() {
            let row = &self.nodes[(ir + a) * self.nw + iw..][..STENCIL];
            let mut racc = [0.0; 6];
            for (node, &ww) in row.iter().zip(&lw) {
                for c in 0..6 {
                    racc[c] += ww * node[c];
                }
            }
            for c in 0..6 {
                acc[c] += wr * racc[c];
            }
        }
        [
            C::new(acc[0], acc[1]),
            C::new(acc[2], acc[3]),
            C::new(acc[4], acc[5]),
        ]
    }
}

/// The (k, w) factors of one table: per k node, the integrand's w-part
/// (value, ∂/∂w) without J₀(kR); and the residues' w-parts at k₀ and K.
struct WFactors {
    e: Mat<f64>,
    ew: Mat<f64>,
    /// [c₀(w), ∂c₀/∂w, c_K(w), ∂c_K/∂w] per w node.
    residues: Vec<[f64; 4]>,
}

impl FiniteDepthTable {
    /// The table for K = `k_inf_rad_m` (ω²/g) in depth `depth_m`.
    pub fn new(k_inf_rad_m: f64, depth_m: f64) -> FiniteDepthTable {
        let (kk, h) = (k_inf_rad_m, depth_m);
        let rule = KRule::new(kk, h);
        let n = (5.0 * rule.k0 * h).clamp(24.0, 96.0).ceil();
        let step = h / n;
        let axis = |lo: f64, hi: f64| -> Vec<f64> {
            let m = ((hi - lo) / step).ceil() as usize;
            (0..m + 1 + 2 * PAD)
                .map(|i| lo + (i as f64 - PAD as f64) * step)
                .collect()
        };
        let r_axis = axis(0.0, JOHN_MIN_R_OVER_H * h);
        let v_axis = axis(-2.0 * h, 0.0);
        let d_axis = axis(-h, h);
        let radial = RadialFactors::new(&rule, kk, &r_axis);
        // T(R, v) = A(R, v) + B(R, −v−4h); S(R, d) = B(R, −2h+d) + B(R, −2h−d)
        let t_w = w_factors(&rule, kk, h, &v_axis, |v| {
            [(v, 1.0, true), (-v - 4.0 * h, -1.0, false)]
        });
        let s_w = w_factors(&rule, kk, h, &d_axis, |d| {
            [(-2.0 * h + d, 1.0, false), (-2.0 * h - d, -1.0, false)]
        });
        let inv_step = 1.0 / step;
        let john_min_r = JOHN_MIN_R_OVER_H * h;
        FiniteDepthTable {
            k_inf_rad_m: kk,
            depth_m: h,
            k0_rad_m: super::finite::k0_rad_m(kk, h),
            john_roots_rad_m: super::finite::john_roots_rad_m(
                kk,
                h,
                super::finite::john_modes(h, john_min_r),
            ),
            t: radial.grid(&rule, &t_w, r_axis[0], v_axis[0], inv_step),
            s: radial.grid(&rule, &s_w, r_axis[0], d_axis[0], inv_step),
        }
    }

    /// The wave part G_w = G − 1/r − 1/r′ − 1/r₂ and its derivatives, as
    /// [`super::finite::wave_part`] (horizontal distance `r_m`, field depth
    /// `z_m`, source depth `zeta_m`, both clamped to [−h, 0]).
    #[inline]
    pub fn wave_part(&self, r_m: f64, z_m: f64, zeta_m: f64) -> FiniteWavePart {
        let h = self.depth_m;
        let (z, zeta) = (z_m.clamp(-h, 0.0), zeta_m.clamp(-h, 0.0));
        if r_m >= JOHN_MIN_R_OVER_H * h {
            // as super::finite::wave_part, with this frequency's k₀ and roots
            let john = super::finite::john_series_with(
                self.k_inf_rad_m,
                h,
                self.k0_rad_m,
                &self.john_roots_rad_m,
                r_m,
                z,
                zeta,
            );
            return super::finite::john_wave_part(john, h, r_m, z, zeta);
        }
        let v = z + zeta;
        let d = deep::wave_part(self.k_inf_rad_m, r_m, v);
        let t = self.t.eval(r_m, v);
        let s = self.s.eval(r_m, zeta - z);
        FiniteWavePart {
            g: d.g + t[0] + s[0],
            dg_dr: d.dg_dr + t[1] + s[1],
            dg_dz: d.dg_dv + t[2] - s[2],
            dg_dzeta: d.dg_dv + t[2] + s[2],
        }
    }
}

/// The (k, R) factors: weights × J₀(kR) and weights × (−k J₁(kR)) per
/// (R node, k node), and the pole terms' Bessel factors at k₀ and K.
struct RadialFactors {
    j0: Mat<f64>,
    dj0: Mat<f64>,
    /// [J₀(k₀R), −k₀J₁(k₀R), J₀(KR), −KJ₁(KR)] per R node.
    poles: Vec<[f64; 4]>,
}

impl RadialFactors {
    fn new(rule: &KRule, kk: f64, r_axis: &[f64]) -> RadialFactors {
        let (nr, nk) = (r_axis.len(), rule.nodes.len());
        let mut j0 = Mat::<f64>::zeros(nr, nk);
        let mut dj0 = Mat::<f64>::zeros(nr, nk);
        for (i, &r) in r_axis.iter().enumerate() {
            for (m, (&k, &wt)) in rule.nodes.iter().zip(&rule.weights).enumerate() {
                j0[(i, m)] = wt * libm::j0(k * r);
                dj0[(i, m)] = -wt * k * libm::j1(k * r);
            }
        }
        let k0 = rule.k0;
        let poles = r_axis
            .iter()
            .map(|&r| {
                [
                    libm::j0(k0 * r),
                    -k0 * libm::j1(k0 * r),
                    libm::j0(kk * r),
                    -kk * libm::j1(kk * r),
                ]
            })
            .collect();
        RadialFactors { j0, dj0, poles }
    }

    /// The table of one function from its w-factors (module docs).
    fn grid(&self, rule: &KRule, wf: &WFactors, r0: f64, w0: f64, inv_step: f64) -> Grid {
        let val = &self.j0 * &wf.e;
        let dr = &self.dj0 * &wf.e;
        let dw = &self.j0 * &wf.ew;
        let (nr, nw) = (val.nrows(), val.ncols());
        // Σₘ ωₘ/(kₘ − p) of the subtracted poles, then ln((L − p)/p) added back
        let (mut s0, mut sk) = (0.0, 0.0);
        for (&k, &wt) in rule.nodes.iter().zip(&rule.weights) {
            s0 += wt / (k - rule.k0);
            sk += wt / (k - rule.kk);
        }
        let (f0, fk) = if rule.poles {
            (rule.log_k0 - s0, rule.log_k - sk)
        } else {
            (0.0, 0.0)
        };
        let mut nodes = vec![[0.0; 6]; nr * nw];
        for i in 0..nr {
            let [j0k0, dj0k0, j0kk, dj0kk] = self.poles[i];
            for j in 0..nw {
                let [c0, c0w, ck, ckw] = wf.residues[j];
                // real: Σ − c₀J(k₀R)(Σω/(k−k₀) − ln) + c_K J(KR)(Σω/(k−K) − ln)
                let re = |sum: f64, jk0: f64, c0: f64, jkk: f64, ck: f64| sum + c0 * jk0 * f0 - ck * jkk * fk;
                let im = |jk0: f64, c0: f64, jkk: f64, ck: f64| -PI * (c0 * jk0 - ck * jkk);
                nodes[i * nw + j] = [
                    re(val[(i, j)], j0k0, c0, j0kk, ck),
                    im(j0k0, c0, j0kk, ck),
                    re(dr[(i, j)], dj0k0, c0, dj0kk, ck),
                    im(dj0k0, c0, dj0kk, ck),
                    re(dw[(i, j)], j0k0, c0w, j0kk, ckw),
                    im(j0k0, c0w, j0kk, ckw),
                ];
            }
        }
        Grid {
            r0,
            w0,
            inv_step,
            nw,
            nodes,
        }
    }
}

/// The w-factors of a sum of two exponential terms at offsets `terms(w)` =
/// [(offset, d offset/dw, whether the deep integrand Q is subtracted)]: the
/// A-type term (Q subtracted) has poles at k₀ and K, the B-type at k₀ only.
fn w_factors(
    rule: &KRule,
    kk: f64,
    h: f64,
    axis: &[f64],
    terms: impl Fn(f64) -> [(f64, f64, bool); 2],
) -> WFactors {
    let (nk, nw) = (rule.nodes.len(), axis.len());
    let mut e = Mat::<f64>::zeros(nk, nw);
    let mut ew = Mat::<f64>::zeros(nk, nw);
    for (j, &w) in axis.iter().enumerate() {
        for (m, &k) in rule.nodes.iter().enumerate() {
            let df = (k - kk) - (k + kk) * (-2.0 * k * h).exp();
            let (mut f, mut fw) = (0.0, 0.0);
            for (off, s, deep_subtracted) in terms(w) {
                let ev = (k + kk) * (k * off).exp();
                let p = if deep_subtracted {
                    ev / df - ev / (k - kk)
                } else {
                    ev / df
                };
                f += p;
                fw += s * k * p;
            }
            e[(m, j)] = f;
            ew[(m, j)] = fw;
        }
    }
    let k0 = rule.k0;
    let residues = axis
        .iter()
        .map(|&w| {
            if !rule.poles {
                return [0.0; 4];
            }
            let eh = (-2.0 * k0 * h).exp();
            let rho0 = (k0 + kk) / (1.0 - eh + 2.0 * h * (k0 + kk) * eh);
            let mut out = [0.0; 4];
            for (off, s, deep_subtracted) in terms(w) {
                let c0 = rho0 * (k0 * off).exp();
                out[0] += c0;
                out[1] += s * k0 * c0;
                if deep_subtracted {
                    let ck = 2.0 * kk * (kk * off).exp();
                    out[2] += ck;
                    out[3] += s * kk * ck;
                }
            }
            out
        })
        .collect();
    WFactors { e, ew, residues }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::green::finite::wave_part;

    /// The table against the direct evaluation ([`super::super::finite::wave_part`],
    /// itself < 1e-6 from brute force) over a spread of Kh, R/h and depths,
    /// relative to |G_w| + 1/h (the size of G: its Rankine terms are ≥ 1/(4h)).
    #[test]
    fn against_direct_evaluation() {
        let h = 3.0;
        let mut worst: f64 = 0.0;
        for &kh in &[1e-4, 1e-2, 0.1, 0.5, 1.0, 2.0, 4.0, 10.0, 30.0, 80.0] {
            let kk = kh / h;
            let t = FiniteDepthTable::new(kk, h);
            for &rh in &[0.0, 0.013, 0.05, 0.3, 0.77, 1.0, 1.52, 1.9, 1.999] {
                for &(z, zeta) in &[
                    (-0.001, -0.002),
                    (-0.1, -0.1),
                    (-0.5, -0.3),
                    (-0.95, -0.9),
                    (-0.2, -1.0),
                    (0.0, -1.0),
                    (-1.0, -1.0),
                    (-0.37, -0.61),
                ] {
                    let (r, z, zeta) = (rh * h, z * h, zeta * h);
                    let a = t.wave_part(r, z, zeta);
                    let b = wave_part(kk, h, r, z, zeta);
                    let scale = b.g.norm() + 1.0 / h;
                    for (x, y) in [
                        (a.g, b.g),
                        (a.dg_dr, b.dg_dr),
                        (a.dg_dz, b.dg_dz),
                        (a.dg_dzeta, b.dg_dzeta),
                    ] {
                        let e = (x - y).norm() / scale;
                        worst = worst.max(e);
                        assert!(e < 1e-7, "Kh={kh} R/h={rh} z={z} ζ={zeta}: {x} vs {y} ({e:e})");
                    }
                }
            }
        }
        eprintln!("finite-depth table: worst relative difference to the direct evaluation {worst:.2e}");
    }
}
