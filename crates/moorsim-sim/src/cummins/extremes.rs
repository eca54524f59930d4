//! Statistics and extreme values of a simulated record: the most probable
//! maximum (MPM) in the simulated duration from the peaks.
//!
//! * Peaks: the largest value between successive up-crossings of the mean.
//! * Rayleigh (narrow-band Gaussian): MPM = x̄ + σ √(2 ln N), N the number
//!   of peaks (Ochi 1990, eq. 8.17 for the mode of the largest of N
//!   Rayleigh peaks).
//! * Weibull: P(a > x) = exp(−(x/α)^β) for the peak excess a = peak − x̄,
//!   fitted by least squares of ln(−ln(1 − F_i)) on ln a_i with plotting
//!   positions F_i = i/(N + 1); MPM = x̄ + α (ln N)^{1/β} (N P(a > MPM) = 1).
//! * Gumbel over seeds: the maxima of several records, method of moments
//!   (scale b = √6 s/π, location μ = m − γ b, γ = 0.5772); the MPM is the
//!   mode μ.

use moorsim_core::error::{Error, Result};
use moorsim_core::stats::{mean, std_dev};

/// Extreme-value estimates of one record.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremes {
    /// Mean of the record.
    pub mean: f64,
    /// Standard deviation.
    pub sigma: f64,
    /// Largest sample.
    pub max: f64,
    /// Number of peaks (mean up-crossing cycles).
    pub n_peaks: usize,
    /// Rayleigh MPM.
    pub mpm_rayleigh: f64,
    /// Weibull MPM.
    pub mpm_weibull: f64,
    /// Weibull shape β (2 = Rayleigh).
    pub weibull_shape: f64,
}

/// The peaks of `x` above its mean, one per mean up-crossing cycle.
pub fn peaks(x: &[f64]) -> Vec<f64> {
    let m = mean(x);
    let mut out = Vec::new();
    let mut current: Option<f64> = None;
    for w in x.windows(2) {
        if w[0] < m && w[1] >= m {
            if let Some(p) = current.take() {
                out.push(p);
            }
            current = Some(w[1]);
        } else if let Some(p) = current.as_mut() {
            *p = p.max(w[1]);
        }
    }
    out
}

impl Extremes {
    /// Of the record `x` (at least 10 peaks).
    pub fn of(what: &str, x: &[f64]) -> Result<Extremes> {
        let p = peaks(x);
        if p.len() < 10 {
            return Err(Error::invalid(
                what,
                format!(
                    "has {} peaks; the extreme-value fits need at least 10 (simulate longer)",
                    p.len()
                ),
            ));
        }
        let (m, s) = (mean(x), std_dev(x));
        let n = p.len() as f64;
        let mut a: Vec<f64> = p.iter().map(|v| (v - m).max(1e-12 * s.max(1e-300))).collect();
        a.sort_by(f64::total_cmp);
        let pts: Vec<(f64, f64)> = a
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let f = (i as f64 + 1.0) / (n + 1.0);
                (v.ln(), (-(1.0 - f).ln()).ln())
            })
            .collect();
        let (mx, my) = (
            pts.iter().map(|p| p.0).sum::<f64>() / n,
            pts.iter().map(|p| p.1).sum::<f64>() / n,
        );
        let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        let sxx: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
        let beta = sxy / sxx;
        // y = β ln a − β ln α.
        let alpha = (mx - my / beta).exp();
        Ok(Extremes {
            mean: m,
            sigma: s,
            max: x.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            n_peaks: p.len(),
            mpm_rayleigh: m + s * (2.0 * n.ln()).sqrt(),
            mpm_weibull: m + alpha * n.ln().powf(1.0 / beta),
            weibull_shape: beta,
        })
    }
}

/// Gumbel fit of the maxima of several seeds: (location μ = MPM, scale b).
pub fn gumbel_mpm(maxima: &[f64]) -> Result<(f64, f64)> {
    if maxima.len() < 3 {
        return Err(Error::invalid(
            "maxima over seeds",
            format!("has {} values; a Gumbel fit needs at least 3 seeds", maxima.len()),
        ));
    }
    let b = 6f64.sqrt() * std_dev(maxima) / std::f64::consts::PI;
    Ok((mean(maxima) - 0.577_215_664_9 * b, b))
}
