//! Statistics of the slowly varying drift force in an irregular sea.
//!
//! * Mean drift force X̄ = Σ ζ_i² P(ω_i, ω_i) = 2∫S(ω) P(ω, ω) dω (the mean
//!   of Wichers (1988) eq. 2.7.2.9 with S(ω)Δω = ½ζ²).
//! * Pinkster's (1980) drift-force spectrum (Wichers eq. 4.2.1.6)
//!   S_X(μ) = 8∫S(ω) S(ω+μ) T²(ω, ω+μ) dω, T² = P² + Q², one-sided in μ; at
//!   μ = 0 it is 8∫S² T²(ω, ω) dω (eq. 4.2.1.7). The factor 8: a pair of
//!   components μ apart gives a force line of amplitude 2ζ_iζ_jT_ij, whose
//!   variance 2ζ_i²ζ_j²T² = 8 S_i S_j T² Δω².
//!
//! Quadrature: adaptive Simpson (relative tolerance 1e-8) over the spectrum
//! band [`SpectralDensity::band_rad_s`], split at the QTF's tabulated
//! frequencies (where the interpolant has kinks) so each piece is smooth.

use moorsim_core::environment::SpectralDensity;
use moorsim_core::error::{Error, Result};
use moorsim_core::quadrature::adaptive_simpson;
use moorsim_waves::WaveComponents;

use crate::qtf::{PairTransfer, QtfCurve};

/// ∫ f over [a, b], split at `breaks` inside the interval. `what` names the
/// integral and the inputs it comes from in an error (a non-finite integrand,
/// e.g. from an absurd wave height or table value).
pub(crate) fn integrate_split(
    f: &dyn Fn(f64) -> f64,
    a: f64,
    b: f64,
    breaks: &[f64],
    what: &str,
) -> Result<f64> {
    if !(b > a) {
        return Ok(0.0);
    }
    let mut pts = vec![a];
    pts.extend(breaks.iter().copied().filter(|&x| x > a && x < b));
    pts.push(b);
    pts.sort_by(f64::total_cmp);
    pts.windows(2)
        .map(|w| {
            if w[1] > w[0] {
                adaptive_simpson(f, w[0], w[1], 1e-8)
            } else {
                Ok(0.0)
            }
        })
        .sum::<Result<f64>>()
        .map_err(|e| Error::invalid(what, e.to_string()))
}

/// Mean drift force in irregular waves, X̄ = 2∫S(ω) P(ω, ω) dω (N, or N·m
/// for yaw).
pub fn mean_drift_force(diagonal: &QtfCurve, spectrum: &dyn SpectralDensity) -> Result<f64> {
    let (lo, hi) = spectrum.band_rad_s();
    let f = |w: f64| 2.0 * spectrum.density(w) * diagonal.eval(w);
    let what = "mean drift force 2∫S(ω)P(ω,ω)dω (check the wave spectrum and the drift QTF table)";
    integrate_split(&f, lo, hi, diagonal.omega_rad_s(), what)
}

/// Mean drift force of a component set, X̄ = Σ ζ_i² P(ω_i, ω_i).
pub fn mean_drift_force_series(diagonal: &QtfCurve, components: &WaveComponents) -> f64 {
    components
        .components
        .iter()
        .map(|c| c.amplitude_m * c.amplitude_m * diagonal.eval(c.omega_rad_s))
        .sum()
}

/// Pinkster's drift-force spectrum S_X(μ) = 8∫S(ω)S(ω+μ)T²(ω, ω+μ) dω at
/// difference frequency μ ≥ 0 (Wichers (1988) eq. 4.2.1.6; N²·s for force).
/// `breaks` are frequencies where the QTF interpolant has kinks (pass the
/// tabulated frequencies, e.g. [`QtfCurve::omega_rad_s`], or `&[]`).
pub fn drift_force_spectrum(
    qtf: &dyn PairTransfer,
    spectrum: &dyn SpectralDensity,
    mu_rad_s: f64,
    breaks: &[f64],
) -> Result<f64> {
    let (lo, hi) = spectrum.band_rad_s();
    let mu = mu_rad_s.abs();
    let f = |w: f64| {
        let (p, q) = qtf.pq(w, w + mu);
        8.0 * spectrum.density(w) * spectrum.density(w + mu) * (p * p + q * q)
    };
    // Kinks in ω at the breaks and at breaks − μ (from the ω+μ argument) and,
    // for the mean-frequency form, at 2·break − μ … split at the first two.
    let mut b: Vec<f64> = breaks.to_vec();
    b.extend(breaks.iter().map(|x| x - mu));
    b.extend(breaks.iter().map(|x| x - 0.5 * mu));
    let what = format!(
        "drift-force spectrum S_X(μ = {mu} rad/s) = 8∫S(ω)S(ω+μ)T²dω (check the wave spectrum and the drift QTF table)"
    );
    integrate_split(&f, lo, hi - mu, &b, &what)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::drift_force::{QtfMatrix, drift_force_record_fft};
    use crate::qtf::{ComposedQtf, QtfComposition};
    use moorsim_core::quadrature::simpson_uniform;
    use moorsim_waves::WaveComponent;
    use std::f64::consts::PI;

    /// Two-parameter Pierson–Moskowitz (ISSC) spectrum from Hs and T1 for the
    /// tests: S = 173 Hs² T1⁻⁴ ω⁻⁵ exp(−691 T1⁻⁴ ω⁻⁴).
    pub(crate) struct TestPm {
        pub hs_m: f64,
        pub t1_s: f64,
        pub band: (f64, f64),
    }
    impl SpectralDensity for TestPm {
        fn density(&self, w: f64) -> f64 {
            if w <= 0.0 {
                return 0.0;
            }
            let t4 = self.t1_s.powi(4);
            173.0 * self.hs_m * self.hs_m / t4 / w.powi(5) * (-691.0 / t4 / w.powi(4)).exp()
        }
        fn band_rad_s(&self) -> (f64, f64) {
            self.band
        }
    }

    #[test]
    fn pm_test_spectrum_has_hs() {
        let s = TestPm {
            hs_m: 8.0,
            t1_s: 11.0,
            band: (0.2, 2.5),
        };
        let m0 = adaptive_simpson(|w| s.density(w), 0.2, 2.5, 1e-10).unwrap();
        assert!((4.0 * m0.sqrt() - 8.0).abs() < 0.02, "{}", 4.0 * m0.sqrt());
    }

    #[test]
    fn mean_drift_integral_matches_series() {
        let curve = crate::drift_force::tests::tanker_curve();
        let s = TestPm {
            hs_m: 11.5,
            t1_s: 10.8,
            band: (0.2, 2.5),
        };
        let x = mean_drift_force(&curve, &s).unwrap();
        let dw = 0.0005;
        let comps = WaveComponents {
            components: (0..4600)
                .map(|k| {
                    let w = 0.2 + (k as f64 + 0.5) * dw;
                    WaveComponent {
                        amplitude_m: (2.0 * s.density(w) * dw).sqrt(),
                        omega_rad_s: w,
                        phase_rad: 0.0,
                    }
                })
                .collect(),
        };
        let xs = mean_drift_force_series(&curve, &comps);
        eprintln!(
            "mean drift Hs 11.5 T1 10.8 Table 2.3a: integral {:.1} tf, series {:.1} tf",
            x / 9806.65,
            xs / 9806.65
        );
        assert!(x < 0.0 && ((x - xs) / x).abs() < 1e-4);
    }

    /// Pinkster's factor 8 against Monte-Carlo records: the variance of the
    /// synthesised slow-drift force over its repeat period against ∫S_X dμ.
    #[test]
    fn pinkster_factor_8_monte_carlo() {
        let curve = crate::drift_force::tests::tanker_curve();
        let s = TestPm {
            hs_m: 9.8,
            t1_s: 12.0,
            band: (0.25, 1.6),
        };
        let composed = ComposedQtf::new(curve.clone(), QtfComposition::MeanFrequency);
        let (lo, hi) = s.band_rad_s();
        // ∫_0^{hi-lo} S_X(μ) dμ on a uniform grid (S_X smooth in μ).
        let nmu = 240;
        let dmu = (hi - lo) / nmu as f64;
        let sx: Vec<f64> = (0..=nmu)
            .map(|k| drift_force_spectrum(&composed, &s, k as f64 * dmu, curve.omega_rad_s()).unwrap())
            .collect();
        let var_theory = simpson_uniform(dmu, &sx);
        // Components: ω_i = n_i δω, ζ_i = √(2SΔω) with Δω = 2δω; the QTF matrix
        // is the same for every realisation, only the random phases change.
        let t_rep = 3.0 * 3600.0;
        let dw = 2.0 * PI / t_rep;
        let step = 2usize;
        let n0 = (lo / dw).ceil() as usize;
        let nc = ((hi - lo) / (step as f64 * dw)) as usize;
        let mut comps = WaveComponents {
            components: (0..nc)
                .map(|i| {
                    let w = (n0 + step * i) as f64 * dw;
                    WaveComponent {
                        amplitude_m: (2.0 * s.density(w) * step as f64 * dw).sqrt(),
                        omega_rad_s: w,
                        phase_rad: 0.0,
                    }
                })
                .collect(),
        };
        let m = QtfMatrix::from_pair_transfer(&composed, &comps);
        // Expected spread of one record's variance: it is Σ_k |c_k|²/2 over the difference
        // lines k; with random phases each |c_k|² is ≈ exponential with mean m_k (a sum of
        // many random phasors), so sd/mean = √Σm_k² / Σm_k.
        let mut mk = vec![0.0; nc];
        for i in 0..nc {
            for j in 0..i {
                let (zi, zj) = (comps.components[i].amplitude_m, comps.components[j].amplitude_m);
                mk[i - j] += 2.0 * (zi * zj * m.p(i, j)).powi(2);
            }
        }
        let var_discrete: f64 = mk.iter().sum();
        let expected_rel_sd = mk.iter().map(|v| v * v).sum::<f64>().sqrt() / var_discrete;
        let mut rng = crate::drift_force::tests::SplitMix(2024);
        let mut ratios = Vec::new();
        for _realisation in 0..16 {
            for c in comps.components.iter_mut() {
                c.phase_rad = 2.0 * PI * rng.next_f64();
            }
            let rec = drift_force_record_fft(&comps, &m, t_rep, 1.0).unwrap();
            let mean = rec.mean();
            let var = rec.values().iter().map(|v| (v - mean).powi(2)).sum::<f64>() / rec.len() as f64;
            ratios.push(var / var_theory);
        }
        eprintln!(
            "discrete expectation / integral = {:.5}",
            var_discrete / var_theory
        );
        let mean_ratio = ratios.iter().sum::<f64>() / ratios.len() as f64;
        let tol = 4.0 * expected_rel_sd / (ratios.len() as f64).sqrt() + 0.01;
        eprintln!(
            "Pinkster factor 8: var(record)/∫S_X dμ = {ratios:?}, mean {mean_ratio:.4}, 1-record sd {expected_rel_sd:.4}, tol {tol:.4}; S_X(0) = {:.4e} N²s",
            sx[0]
        );
        assert!((mean_ratio - 1.0).abs() < tol, "ratio {mean_ratio} tol {tol}");
    }

    #[test]
    fn drift_spectrum_at_zero_is_8_int_s2_p2() {
        let curve = crate::drift_force::tests::tanker_curve();
        let s = TestPm {
            hs_m: 12.5,
            t1_s: 12.0,
            band: (0.2, 2.5),
        };
        let composed = ComposedQtf::new(curve.clone(), QtfComposition::Newman);
        let a = drift_force_spectrum(&composed, &s, 0.0, curve.omega_rad_s()).unwrap();
        let b = adaptive_simpson(
            |w| 8.0 * s.density(w).powi(2) * curve.eval(w).powi(2),
            0.2,
            2.5,
            1e-10,
        )
        .unwrap();
        assert!(((a - b) / b).abs() < 1e-6);
    }
}
