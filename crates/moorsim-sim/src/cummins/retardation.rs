//! The retardation (memory) function K(t) of the radiation forces, the
//! infinite-frequency added mass A∞, and the check that both rebuild the
//! database's A(ω), B(ω) (Cummins 1962; Ogilvie 1964; Wichers 1988 §2.2).
//!
//! * K(t) = (2/π) ∫₀^∞ B(ω) cos ωt dω (Ogilvie 1964 eq. 17). B(ω) is taken
//!   piecewise linear between the database frequencies, with B(0) = 0
//!   (radiation damping vanishes as ω → 0 in any depth), and the transform
//!   of each linear piece is exact (no quadrature error). Beyond the
//!   database's last frequency ω_N the high-frequency tail is
//!   [`HighFrequencyTail::Truncate`] (B = 0) or
//!   [`HighFrequencyTail::PowerLaw`] B(ω) = B(ω_N)(ω_N/ω)^n (default n = 2), integrated on
//!   linear pieces of ω_N/20 up to 20 ω_N (the rest is below
//!   B(ω_N) ω_N 20^{1−n}/(n−1)).
//! * A∞: the database's value when the solver gives it, else Ogilvie's
//!   relation A(ω) = A∞ − (1/ω) ∫₀^∞ K(t) sin ωt dt (eq. 18) solved for A∞
//!   at every database frequency and averaged; either is symmetrised
//!   (½(A∞ + A∞ᵀ), zero forward speed).
//! * The check: B̃(ω) = ∫₀^T K cos ωt dt and Ã(ω) = A∞ − (1/ω)∫₀^T K sin ωt dt
//!   (trapezoid on K, memory length T) against the database; the error of
//!   each DOF pair is max_ω |Ã − A| (resp. B) over √(max|X_ii| max|X_jj|),
//!   the pair's diagonal scale, and a warning is raised above
//!   [`RECONSTRUCTION_WARNING`].

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra.

use moorsim_core::error::{Error, Result};
use moorsim_hydro::{HydroDb, Matrix6};
use num_complex::Complex64;

use std::f64::consts::PI;

/// Reconstruction error (fraction of the pair's diagonal scale) above which
/// [`ReconstructionCheck::warnings`] reports a DOF pair: 5 %, the order of
/// a panel method's own error in A and B on a coarse mesh.
pub const RECONSTRUCTION_WARNING: f64 = 0.05;

/// How B(ω) continues beyond the database's last frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HighFrequencyTail {
    /// B = 0 above ω_N.
    Truncate,
    /// B(ω) = B(ω_N) (ω_N/ω)^n above ω_N (n > 1).
    PowerLaw(f64),
}

/// Where A∞ came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InfiniteAddedMassSource {
    /// `added_mass_infinite_frequency` of the database.
    Database,
    /// Ogilvie's relation, averaged over the database frequencies.
    Ogilvie,
}

/// Options of the retardation function.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RetardationOptions {
    /// The tail of B(ω) beyond the database.
    pub tail: HighFrequencyTail,
    /// Memory length T: K is taken as zero after it, s.
    pub memory_s: f64,
    /// Time step of the K samples used by the checks, s.
    pub dt_s: f64,
    /// Use Ogilvie's relation even when the database has A∞.
    pub force_ogilvie: bool,
}

impl Default for RetardationOptions {
    /// ω⁻² tail, 60 s memory, 0.05 s samples, A∞ from the database.
    fn default() -> Self {
        RetardationOptions {
            tail: HighFrequencyTail::PowerLaw(2.0),
            memory_s: 60.0,
            dt_s: 0.05,
            force_ogilvie: false,
        }
    }
}

/// K(t) and A∞ of one body.
#[derive(Debug, Clone, PartialEq)]
pub struct Retardation {
    /// Frequencies of the piecewise-linear B, starting with 0, rad/s.
    omega_rad_s: Vec<f64>,
    /// B at those frequencies (B(0) = 0), tail pieces included.
    damping: Vec<Matrix6>,
    /// The database's last frequency ω_N, rad/s.
    database_last_omega_rad_s: f64,
    /// A∞, kg, kg·m, kg·m².
    pub infinite_added_mass: Matrix6,
    /// Where A∞ came from.
    pub infinite_added_mass_source: InfiniteAddedMassSource,
    /// The options used.
    pub options: RetardationOptions,
}

/// Exact ∫ₐᵇ (α + βω) cos ωt dω for the line through (a, fa), (b, fb).
fn linear_cosine(a: f64, fa: f64, b: f64, fb: f64, t: f64) -> f64 {
    let beta = (fb - fa) / (b - a);
    if (b - a) * t < 1e-3 {
        // Simpson on the piece (the cosine is near-constant over it).
        let m = 0.5 * (a + b);
        let fm = 0.5 * (fa + fb);
        return (b - a) / 6.0 * (fa * (a * t).cos() + 4.0 * fm * (m * t).cos() + fb * (b * t).cos());
    }
    let (sb, cb) = (b * t).sin_cos();
    let (sa, ca) = (a * t).sin_cos();
    (fb * sb - fa * sa) / t + beta * (cb - ca) / (t * t)
}

/// Weights (w_a, w_b) with ∫ₐᵇ f(t) e^{−iωt} dt = w_a f(a) + w_b f(b) for
/// f linear on [a, b] (exact; Simpson when (b − a)ω is small).
fn linear_fourier_weights(a: f64, b: f64, w: f64) -> [Complex64; 2] {
    let l = b - a;
    if l * w < 1e-3 {
        let e = |t: f64| Complex64::new((w * t).cos(), -(w * t).sin());
        let em = e(0.5 * (a + b));
        return [l / 6.0 * (e(a) + 2.0 * em), l / 6.0 * (2.0 * em + e(b))];
    }
    let (sa, ca) = (a * w).sin_cos();
    let (sb, cb) = (b * w).sin_cos();
    let d = l * w * w;
    let cos_a = -sa / w - (cb - ca) / d;
    let cos_b = sb / w + (cb - ca) / d;
    let sin_a = ca / w - (sb - sa) / d;
    let sin_b = -cb / w + (sb - sa) / d;
    [Complex64::new(cos_a, -sin_a), Complex64::new(cos_b, -sin_b)]
}

impl Retardation {
    /// K(t) and A∞ from the database `db` (its reference point).
    pub fn from_db(db: &HydroDb, options: RetardationOptions) -> Result<Retardation> {
        db.validate()?;
        if !(options.memory_s > 0.0 && options.dt_s > 0.0 && options.dt_s < options.memory_s) {
            return Err(Error::invalid(
                "retardation",
                format!(
                    "memory_s ({}) and dt_s ({}) must be > 0 with dt_s < memory_s",
                    options.memory_s, options.dt_s
                ),
            ));
        }
        if db.omega_rad_s.len() < 4 {
            return Err(Error::invalid(
                format!("hydrodb `{}`", db.name),
                format!(
                    "has {} frequencies; the retardation function needs B(ω) over the band where it is not small (give at least 4, better 30 or more)",
                    db.omega_rad_s.len()
                ),
            ));
        }
        let mut omega = vec![0.0];
        omega.extend_from_slice(&db.omega_rad_s);
        let mut damping = vec![[[0.0; 6]; 6]];
        damping.extend_from_slice(&db.radiation_damping);
        if let HighFrequencyTail::PowerLaw(n) = options.tail {
            if !(n > 1.0) {
                return Err(Error::invalid(
                    "retardation tail",
                    format!("the power-law exponent must be > 1, got {n}"),
                ));
            }
            let wn = *db.omega_rad_s.last().expect("checked non-empty");
            let bn = *db.radiation_damping.last().expect("same length");
            for k in 1..=380 {
                let w = wn * (1.0 + k as f64 / 20.0);
                let f = (wn / w).powf(n);
                damping.push(std::array::from_fn(|i| std::array::from_fn(|j| bn[i][j] * f)));
                omega.push(w);
            }
        }
        let mut r = Retardation {
            database_last_omega_rad_s: *db.omega_rad_s.last().expect("checked non-empty"),
            omega_rad_s: omega,
            damping,
            infinite_added_mass: [[0.0; 6]; 6],
            infinite_added_mass_source: InfiniteAddedMassSource::Database,
            options,
        };
        match (db.added_mass_infinite_frequency, options.force_ogilvie) {
            (Some(a), false) if a.iter().flatten().all(|v| v.is_finite()) => r.infinite_added_mass = a,
            _ => {
                r.infinite_added_mass = r.ogilvie_infinite_added_mass(db);
                r.infinite_added_mass_source = InfiniteAddedMassSource::Ogilvie;
            }
        }
        // A∞ is symmetric at zero speed; a panel method's is to its
        // discretisation error, and the asymmetric part would make the
        // inertia non-conservative.
        let a = r.infinite_added_mass;
        r.infinite_added_mass = std::array::from_fn(|i| std::array::from_fn(|j| 0.5 * (a[i][j] + a[j][i])));
        Ok(r)
    }

    /// The database's last frequency ω_N, rad/s.
    pub fn database_last_omega_rad_s(&self) -> f64 {
        self.database_last_omega_rad_s
    }

    /// K(t), 6×6, N·s/m per s (N/m·… per DOF pair).
    pub fn kernel(&self, t_s: f64) -> Matrix6 {
        let mut k = [[0.0; 6]; 6];
        if t_s > self.options.memory_s {
            return k;
        }
        let w = &self.omega_rad_s;
        for s in 0..w.len() - 1 {
            let (b0, b1) = (&self.damping[s], &self.damping[s + 1]);
            for i in 0..6 {
                for j in 0..6 {
                    if b0[i][j] != 0.0 || b1[i][j] != 0.0 {
                        k[i][j] += linear_cosine(w[s], b0[i][j], w[s + 1], b1[i][j], t_s);
                    }
                }
            }
        }
        for row in k.iter_mut() {
            for v in row.iter_mut() {
                *v *= 2.0 / PI;
            }
        }
        k
    }

    /// K at t = 0, dt, 2dt, … up to the memory length.
    pub fn samples(&self, dt_s: f64) -> Vec<Matrix6> {
        let n = (self.options.memory_s / dt_s).floor() as usize + 1;
        (0..n).map(|m| self.kernel(m as f64 * dt_s)).collect()
    }

    /// The transfer function of the memory, K(iω) = ∫₀^T K(t) e^{−iωt} dt
    /// = B̃(ω) + iω[Ã(ω) − A∞], at each of `omega_rad_s`: K linear between
    /// its samples at `options.dt_s` and each piece transformed exactly
    /// (Filon's idea: the error is O(dt² K''), independent of ω).
    pub fn transfer_function(&self, omega_rad_s: &[f64]) -> Vec<[[Complex64; 6]; 6]> {
        let dt = self.options.dt_s;
        let samples = self.samples(dt);
        omega_rad_s
            .iter()
            .map(|&w| {
                let mut h = [[Complex64::new(0.0, 0.0); 6]; 6];
                for m in 0..samples.len() - 1 {
                    let (a, b) = (m as f64 * dt, (m + 1) as f64 * dt);
                    let [wa, wb] = linear_fourier_weights(a, b, w);
                    let (ka, kb) = (&samples[m], &samples[m + 1]);
                    for i in 0..6 {
                        for j in 0..6 {
                            h[i][j] += wa * ka[i][j] + wb * kb[i][j];
                        }
                    }
                }
                h
            })
            .collect()
    }

    /// ∫₀^T K(t) cos ωt dt and ∫₀^T K(t) sin ωt dt (trapezoid on samples).
    fn transforms(samples: &[Matrix6], dt_s: f64, omega: f64) -> (Matrix6, Matrix6) {
        let mut c = [[0.0; 6]; 6];
        let mut s = [[0.0; 6]; 6];
        let last = samples.len() - 1;
        for (m, k) in samples.iter().enumerate() {
            let wgt = if m == 0 || m == last { 0.5 } else { 1.0 } * dt_s;
            let (sn, cs) = (omega * m as f64 * dt_s).sin_cos();
            for i in 0..6 {
                for j in 0..6 {
                    c[i][j] += wgt * k[i][j] * cs;
                    s[i][j] += wgt * k[i][j] * sn;
                }
            }
        }
        (c, s)
    }

    /// A∞ by Ogilvie's relation, A∞ = A(ω) + (1/ω)∫K sin ωt dt, averaged
    /// over the database frequencies.
    fn ogilvie_infinite_added_mass(&self, db: &HydroDb) -> Matrix6 {
        let dt = self.options.dt_s;
        let samples = self.samples(dt);
        let mut a = [[0.0; 6]; 6];
        let n = db.omega_rad_s.len() as f64;
        for (w, am) in db.omega_rad_s.iter().zip(&db.added_mass) {
            let (_, s) = Self::transforms(&samples, dt, *w);
            for i in 0..6 {
                for j in 0..6 {
                    a[i][j] += (am[i][j] + s[i][j] / w) / n;
                }
            }
        }
        a
    }

    /// Ã(ω), B̃(ω) rebuilt from K and A∞ at the database frequencies, and
    /// the error per DOF pair.
    pub fn check(&self, db: &HydroDb) -> ReconstructionCheck {
        let dt = self.options.dt_s;
        let samples = self.samples(dt);
        let mut added_mass = Vec::new();
        let mut damping = Vec::new();
        for w in &db.omega_rad_s {
            let (c, s) = Self::transforms(&samples, dt, *w);
            damping.push(c);
            added_mass.push(std::array::from_fn(|i| {
                std::array::from_fn(|j| self.infinite_added_mass[i][j] - s[i][j] / w)
            }));
        }
        let error = |rebuilt: &[Matrix6], data: &[Matrix6]| -> Matrix6 {
            let peak = |i: usize, j: usize| data.iter().fold(0.0f64, |m, x| m.max(x[i][j].abs()));
            std::array::from_fn(|i| {
                std::array::from_fn(|j| {
                    let scale = (peak(i, i) * peak(j, j)).sqrt();
                    let e = rebuilt
                        .iter()
                        .zip(data)
                        .fold(0.0f64, |m, (r, d)| m.max((r[i][j] - d[i][j]).abs()));
                    if scale > 0.0 { e / scale } else { 0.0 }
                })
            })
        };
        ReconstructionCheck {
            added_mass_error: error(&added_mass, &db.added_mass),
            damping_error: error(&damping, &db.radiation_damping),
            added_mass,
            damping,
        }
    }
}

/// A(ω), B(ω) rebuilt from K and A∞, and their errors against the database.
#[derive(Debug, Clone, PartialEq)]
pub struct ReconstructionCheck {
    /// Ã(ω) at the database frequencies.
    pub added_mass: Vec<Matrix6>,
    /// B̃(ω) at the database frequencies.
    pub damping: Vec<Matrix6>,
    /// max_ω |Ã − A| per pair over the pair's diagonal scale.
    pub added_mass_error: Matrix6,
    /// max_ω |B̃ − B| per pair over the pair's diagonal scale.
    pub damping_error: Matrix6,
}

impl ReconstructionCheck {
    /// One sentence per DOF pair whose error exceeds [`RECONSTRUCTION_WARNING`].
    pub fn warnings(&self) -> Vec<String> {
        let names = moorsim_hydro::hydro_db::DOF_NAMES;
        let mut out = Vec::new();
        for (what, e) in [("A", &self.added_mass_error), ("B", &self.damping_error)] {
            for i in 0..6 {
                for j in i..6 {
                    if e[i][j] > RECONSTRUCTION_WARNING {
                        out.push(format!(
                            "{what}({}, {}) rebuilt from K(t) and A∞ differs from the database by {:.1} % of its scale (above {:.0} %): check the frequency range, the A∞ and the memory length",
                            names[i],
                            names[j],
                            100.0 * e[i][j],
                            100.0 * RECONSTRUCTION_WARNING
                        ));
                    }
                }
            }
        }
        out
    }
}
