//! A state-space model of the radiation memory, so that the convolution
//! ∫₀ᵗ K(t − τ) ẋ(τ) dτ costs O(order) per step instead of O(memory length).
//!
//! Frequency-domain identification (Perez & Fossen 2008, "Time- vs.
//! frequency-domain identification of parametric radiation force models",
//! Modeling, Identification and Control 29(1); 2009, Ocean Eng. 36): the
//! Fourier transform of K,
//!
//! K(iω) = ∫₀^∞ K(t) e^{−iωt} dt = B(ω) + iω [A(ω) − A∞],
//!
//! is fitted for each DOF pair at the database frequencies by a strictly
//! proper rational function in pole–residue form,
//! K(s) ≈ Σ_k r_k / (s − p_k), so K(t) = Σ_k r_k e^{p_k t} (complex poles in
//! conjugate pairs), by vector fitting (Gustavsen & Semlyen 1999, IEEE
//! Trans. Power Delivery 14(3)): starting poles spread over the band,
//! pole relocation by the zeros of the weight σ(s) (eigenvalues of
//! A − b c̃ᵀ), five iterations, then the residues by linear least squares.
//! **Stability is enforced**: every relocated pole with Re p > 0 is
//! reflected into the left half-plane (p → −p̄), as Perez & Fossen do.
//!
//! **Order.** The smallest number of poles, 2, 4, … up to
//! [`FitOptions::max_order`], whose fit reaches the coefficient of
//! determination R² = 1 − Σ|K̂ − K|² / Σ|K − mean K|² ≥
//! [`FitOptions::r_squared`] (Perez & Fossen's criterion; 0.99999 by default:
//! with 0.999 the box barge's roll RAO was 1.9 % off the database's, with
//! 0.9999 its sway 1.1 %).
//!
//! **The memory states.** For each pole, z' = p z + ẋ_j, and the force of
//! the pair is Σ_k r_k z_k (2 Re(r z) for a conjugate pair, one complex
//! state stored as two reals).

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra.

use faer::Mat;
use faer::linalg::solvers::SolveLstsq;
use moorsim_core::error::{Error, Result};
use moorsim_hydro::Matrix6;
use num_complex::Complex64;

use super::retardation::Retardation;

/// Options of the fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitOptions {
    /// Target coefficient of determination R² of K(iω).
    pub r_squared: f64,
    /// Largest number of poles per DOF pair (even).
    pub max_order: usize,
    /// Pairs whose peak |K(iω)| is below this fraction of the diagonal
    /// scale √(peak_ii peak_jj) are taken as zero (symmetry zeros).
    pub negligible: f64,
}

impl Default for FitOptions {
    /// R² ≥ 0.99999, at most 30 poles, pairs below 1e-3 of their scale dropped.
    fn default() -> Self {
        FitOptions {
            r_squared: 0.99999,
            max_order: 30,
            negligible: 1e-3,
        }
    }
}

/// One pole: a real pole, or one of a conjugate pair (the other implied).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pole {
    /// p (Im p ≥ 0), 1/s.
    pub pole: Complex64,
    /// r, N·s/m per s² (same units as K/s).
    pub residue: Complex64,
}

impl Pole {
    fn is_pair(&self) -> bool {
        self.pole.im > 0.0
    }
}

/// The fitted model of one DOF pair.
#[derive(Debug, Clone, PartialEq)]
pub struct PairFit {
    /// Force DOF i, velocity DOF j.
    pub dofs: (usize, usize),
    /// Poles and residues.
    pub poles: Vec<Pole>,
    /// Number of poles (a conjugate pair counts two).
    pub order: usize,
    /// R² of the fit at the database frequencies.
    pub r_squared: f64,
}

impl PairFit {
    /// K̂(iω) of the fit.
    pub fn response(&self, omega_rad_s: f64) -> Complex64 {
        let s = Complex64::new(0.0, omega_rad_s);
        self.poles
            .iter()
            .map(|p| {
                let a = p.residue / (s - p.pole);
                if p.is_pair() {
                    a + p.residue.conj() / (s - p.pole.conj())
                } else {
                    a
                }
            })
            .sum()
    }

    /// K̂(t) of the fit.
    pub fn kernel(&self, t_s: f64) -> f64 {
        self.poles
            .iter()
            .map(|p| {
                let v = p.residue * (p.pole * t_s).exp();
                if p.is_pair() { 2.0 * v.re } else { v.re }
            })
            .sum()
    }

    /// Number of real states (two per complex pole).
    pub fn n_states(&self) -> usize {
        self.poles.iter().map(|p| if p.is_pair() { 2 } else { 1 }).sum()
    }
}

/// The state-space memory of all DOF pairs.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpaceMemory {
    /// One fit per non-negligible pair.
    pub pairs: Vec<PairFit>,
    /// Total number of real states.
    pub n_states: usize,
    /// Largest |p|, 1/s (the integrator's step must resolve it).
    pub fastest_pole_rad_s: f64,
}

impl StateSpaceMemory {
    /// Fit every non-negligible pair of K(iω) = B + iω(A − A∞) at the
    /// database frequencies `omega_rad_s`.
    pub fn fit(
        omega_rad_s: &[f64],
        added_mass: &[Matrix6],
        damping: &[Matrix6],
        retardation: &Retardation,
        options: FitOptions,
    ) -> Result<StateSpaceMemory> {
        let a_inf = &retardation.infinite_added_mass;
        let data = |i: usize, j: usize| -> Vec<Complex64> {
            omega_rad_s
                .iter()
                .enumerate()
                .map(|(k, w)| Complex64::new(damping[k][i][j], w * (added_mass[k][i][j] - a_inf[i][j])))
                .collect()
        };
        let peak = |i: usize, j: usize| data(i, j).iter().fold(0.0f64, |m, v| m.max(v.norm()));
        let mut pairs = Vec::new();
        for i in 0..6 {
            for j in 0..6 {
                let scale = (peak(i, i) * peak(j, j)).sqrt();
                let h = data(i, j);
                if !(peak(i, j) > options.negligible * scale) {
                    continue;
                }
                pairs.push(fit_pair(omega_rad_s, &h, (i, j), options)?);
            }
        }
        let n_states = pairs.iter().map(PairFit::n_states).sum();
        let fastest_pole_rad_s = pairs
            .iter()
            .flat_map(|p| p.poles.iter().map(|q| q.pole.norm()))
            .fold(0.0, f64::max);
        Ok(StateSpaceMemory {
            pairs,
            n_states,
            fastest_pole_rad_s,
        })
    }
}

/// The smallest order reaching the R² target (or the best one tried).
pub fn fit_pair(
    omega_rad_s: &[f64],
    h: &[Complex64],
    dofs: (usize, usize),
    options: FitOptions,
) -> Result<PairFit> {
    let mut best: Option<PairFit> = None;
    let mut order = 2;
    while order <= options.max_order.max(2) {
        let fit = vector_fit(omega_rad_s, h, order, dofs)?;
        let done = fit.r_squared >= options.r_squared;
        if best.as_ref().is_none_or(|b| fit.r_squared > b.r_squared) {
            best = Some(fit);
        }
        if done {
            break;
        }
        order += 2;
    }
    best.ok_or_else(|| Error::invalid("radiation memory fit", "no order could be fitted"))
}

/// Basis functions of one pole at s (one for a real pole, two for a pair).
fn basis(p: Complex64, s: Complex64) -> [Complex64; 2] {
    if p.im > 0.0 {
        let a = 1.0 / (s - p);
        let b = 1.0 / (s - p.conj());
        [a + b, Complex64::i() * (a - b)]
    } else {
        [1.0 / (s - p), Complex64::new(0.0, 0.0)]
    }
}

fn n_basis(poles: &[Complex64]) -> usize {
    poles.iter().map(|p| if p.im > 0.0 { 2 } else { 1 }).sum()
}

/// Row block of the basis at one frequency.
fn basis_row(poles: &[Complex64], s: Complex64) -> Vec<Complex64> {
    let mut row = Vec::with_capacity(n_basis(poles));
    for &p in poles {
        let b = basis(p, s);
        row.push(b[0]);
        if p.im > 0.0 {
            row.push(b[1]);
        }
    }
    row
}

/// Real least squares of complex equations: rows split into Re and Im.
fn lstsq(rows: &[Vec<Complex64>], rhs: &[Complex64]) -> Result<Vec<f64>> {
    let n = rows[0].len();
    let m = rows.len();
    // Column scaling for conditioning.
    let norms: Vec<f64> = (0..n)
        .map(|c| {
            rows.iter()
                .map(|r| r[c].norm_sqr())
                .sum::<f64>()
                .sqrt()
                .max(1e-300)
        })
        .collect();
    let a = Mat::<f64>::from_fn(2 * m, n, |r, c| {
        let v = rows[r / 2][c] / norms[c];
        if r % 2 == 0 { v.re } else { v.im }
    });
    let b = Mat::<f64>::from_fn(
        2 * m,
        1,
        |r, _| if r % 2 == 0 { rhs[r / 2].re } else { rhs[r / 2].im },
    );
    let x = a.qr().solve_lstsq(&b);
    let out: Vec<f64> = (0..n).map(|c| x[(c, 0)] / norms[c]).collect();
    if out.iter().any(|v| !v.is_finite()) {
        return Err(Error::invalid(
            "radiation memory fit",
            "the least-squares problem is singular (too few frequencies for the order?)",
        ));
    }
    Ok(out)
}

/// Vector fitting of `h` at s = iω with `order` poles.
fn vector_fit(omega: &[f64], h: &[Complex64], order: usize, dofs: (usize, usize)) -> Result<PairFit> {
    if omega.len() < order + 2 {
        return Err(Error::invalid(
            "radiation memory fit",
            format!("{} frequencies cannot fit {order} poles", omega.len()),
        ));
    }
    let (w0, w1) = (omega[0], *omega.last().expect("non-empty"));
    let n_pairs = order / 2;
    let mut poles: Vec<Complex64> = (0..n_pairs)
        .map(|k| {
            let beta = w0 + (w1 - w0) * (k as f64 + 0.5) / n_pairs as f64;
            Complex64::new(-0.1 * beta, beta)
        })
        .collect();
    let s_of = |w: f64| Complex64::new(0.0, w);
    for _ in 0..5 {
        // Σ c φ − h Σ c̃ φ = h.
        let nb = n_basis(&poles);
        let rows: Vec<Vec<Complex64>> = omega
            .iter()
            .zip(h)
            .map(|(&w, &hk)| {
                let phi = basis_row(&poles, s_of(w));
                let mut row = phi.clone();
                row.extend(phi.iter().map(|p| -hk * p));
                row
            })
            .collect();
        let x = lstsq(&rows, h)?;
        let ct = &x[nb..];
        // Real state matrix A − b c̃ᵀ.
        let mut a = Mat::<f64>::zeros(nb, nb);
        let mut bvec = vec![0.0; nb];
        let mut k = 0;
        for &p in &poles {
            if p.im > 0.0 {
                a[(k, k)] = p.re;
                a[(k, k + 1)] = p.im;
                a[(k + 1, k)] = -p.im;
                a[(k + 1, k + 1)] = p.re;
                bvec[k] = 2.0;
                k += 2;
            } else {
                a[(k, k)] = p.re;
                bvec[k] = 1.0;
                k += 1;
            }
        }
        for r in 0..nb {
            for c in 0..nb {
                a[(r, c)] -= bvec[r] * ct[c];
            }
        }
        let eig = a
            .eigenvalues()
            .map_err(|e| Error::invalid("radiation memory fit", format!("pole relocation failed: {e:?}")))?;
        let mut next: Vec<Complex64> = Vec::new();
        for z in eig {
            let z = Complex64::new(z.re, z.im);
            // Stability: reflect into the left half-plane.
            let z = Complex64::new(-z.re.abs().max(1e-6 * z.norm().max(1e-9)), z.im);
            if z.im > 1e-9 * z.norm() {
                next.push(z);
            } else if z.im.abs() <= 1e-9 * z.norm() {
                next.push(Complex64::new(z.re, 0.0));
            }
        }
        poles = next;
    }
    // Residues with the final poles.
    let rows: Vec<Vec<Complex64>> = omega.iter().map(|&w| basis_row(&poles, s_of(w))).collect();
    let x = lstsq(&rows, h)?;
    let mut fitted = Vec::new();
    let mut k = 0;
    for &p in &poles {
        if p.im > 0.0 {
            fitted.push(Pole {
                pole: p,
                residue: Complex64::new(x[k], x[k + 1]),
            });
            k += 2;
        } else {
            fitted.push(Pole {
                pole: p,
                residue: Complex64::new(x[k], 0.0),
            });
            k += 1;
        }
    }
    let mut fit = PairFit {
        dofs,
        order: n_basis(&poles),
        poles: fitted,
        r_squared: 0.0,
    };
    let mean: Complex64 = h.iter().sum::<Complex64>() / h.len() as f64;
    let ss_tot: f64 = h.iter().map(|v| (v - mean).norm_sqr()).sum();
    let ss_res: f64 = omega
        .iter()
        .zip(h)
        .map(|(&w, v)| (fit.response(w) - v).norm_sqr())
        .sum();
    fit.r_squared = if ss_tot > 0.0 { 1.0 - ss_res / ss_tot } else { 1.0 };
    Ok(fit)
}
