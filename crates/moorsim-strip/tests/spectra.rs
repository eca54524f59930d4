//! Response spectra in long- and short-crested seas (`moorsim_strip::spectra`,
//! Tasai 1974 eqs. 36–41) against closed-form integrals.
//!
//! With |H(ω, β)|² = a(ω) + b(ω) cos 2β the cos²-spread integral (eq. 39) has
//! a closed form: ∫_{−π/2}^{π/2} (2/π) cos²θ [a + b cos 2(β₀ + θ)] dθ
//! = a + (b/2) cos 2β₀, since ∫ cos²θ cos 2θ dθ = π/4 and the sin 2θ part is
//! odd. The encounter spectrum (eq. 40, all branches) must keep the variance:
//! ∫ S_e(ω_e) dω_e = ∫ S_R(ω) dω, and at zero speed S_e = S_R.

use moorsim_core::environment::SpectralDensity;
use moorsim_strip::spectra::{encounter_spectrum, interpolate_heading, response_spectrum};

/// A smooth test spectrum (a Pierson–Moskowitz form, ω_p ≈ 0.6 rad/s).
struct Pm;
impl SpectralDensity for Pm {
    fn density(&self, w: f64) -> f64 {
        if w <= 0.0 {
            return 0.0;
        }
        0.78 / w.powi(5) * (-0.2 / w.powi(4)).exp()
    }
    fn band_rad_s(&self) -> (f64, f64) {
        (0.2, 3.0)
    }
}

fn rao_sq(a: f64, b: f64, headings_deg: &[f64], n_omega: usize) -> Vec<Vec<f64>> {
    headings_deg
        .iter()
        .map(|h| vec![a + b * (2.0 * h.to_radians()).cos(); n_omega])
        .collect()
}

#[test]
fn short_crested_response_matches_the_closed_form_spread_integral() {
    let omega: Vec<f64> = (0..30).map(|k| 0.3 + 0.05 * k as f64).collect();
    let headings: Vec<f64> = (0..72).map(|k| 5.0 * k as f64).collect();
    let (a, b) = (2.0, 1.5);
    let h = rao_sq(a, b, &headings, omega.len());
    for beta0 in [0.0, 30.0, 45.0, 90.0, 135.0, 180.0, 250.0] {
        let long = response_spectrum(&Pm, &omega, &headings, &h, beta0, false);
        let short = response_spectrum(&Pm, &omega, &headings, &h, beta0, true);
        let c = (2.0 * f64::to_radians(beta0)).cos();
        for (k, w) in omega.iter().enumerate() {
            let s = Pm.density(*w);
            // Long-crested at a computed heading: S·|H|² exactly.
            assert!((long[k] - s * (a + b * c)).abs() <= 1e-12 * s * (a + b));
            // Short-crested: the closed form within the error of linear
            // interpolation of cos 2β over 5° (≤ (2·5°)²/8·b = 0.0038 b) and of
            // the 36-point midpoint rule (smaller): 0.5 % of b.
            let exact = s * (a + 0.5 * b * c);
            assert!(
                (short[k] - exact).abs() <= 0.005 * b * s,
                "β₀ = {beta0}, ω = {w}: {} vs {exact}",
                short[k]
            );
        }
    }
}

#[test]
fn heading_interpolation_is_periodic_and_linear_in_rao_squared() {
    let headings = [0.0, 90.0, 180.0, 270.0];
    let h = vec![vec![1.0], vec![3.0], vec![5.0], vec![7.0]];
    assert_eq!(interpolate_heading(&headings, &h, 45.0, 0), 2.0);
    assert_eq!(interpolate_heading(&headings, &h, 315.0, 0), 4.0); // 270° → 360° = 0°
    assert_eq!(interpolate_heading(&headings, &h, -45.0, 0), 4.0);
    assert_eq!(interpolate_heading(&headings, &h, 720.0 + 90.0, 0), 3.0);
}

#[test]
fn encounter_spectrum_keeps_the_variance_and_is_the_response_at_zero_speed() {
    let omega: Vec<f64> = (0..400).map(|k| 0.2 + 0.007 * k as f64).collect();
    let s_r: Vec<f64> = omega.iter().map(|w| Pm.density(*w)).collect();
    // Trapezoid variance of the piecewise-linear S_R (what the mapping bins).
    let m0: f64 = omega
        .windows(2)
        .zip(s_r.windows(2))
        .map(|(w, s)| 0.5 * (s[0] + s[1]) * (w[1] - w[0]))
        .sum();
    for (speed, dir) in [(0.0, 180.0), (7.7, 180.0), (7.7, 0.0), (7.7, 60.0)] {
        let (we, se) = encounter_spectrum(&omega, &s_r, speed, dir, 9.81, 12.0, 3000);
        let dwe = we[1] - we[0];
        let m0e: f64 = se.iter().sum::<f64>() * dwe;
        // Every wave-frequency sub-interval lands in one bin and ω_e < 12 rad/s (ω ≤ 3 rad/s, U = 7.7 m/s: ω_e ≤ 10.1)
        // for all these cases, so the variance is kept to round-off.
        assert!(
            (m0e - m0).abs() <= 1e-9 * m0,
            "U = {speed}, β = {dir}: {m0e} vs {m0}"
        );
        if dir == 180.0 {
            // Head seas (and zero speed): ω_e = ω + ω²U/g is increasing, so
            // the cumulative variance below ω_e(ω) is the one below ω. Each
            // tenth of a wave-grid interval goes whole into the bin of its
            // midpoint, so the two cumulative curves differ by at most two
            // such pieces: 2 · max S_R · 0.0007 rad/s.
            let s_max = s_r.iter().cloned().fold(0.0, f64::max);
            let mut c_r = 0.0;
            for k in 1..omega.len() {
                c_r += 0.5 * (s_r[k - 1] + s_r[k]) * (omega[k] - omega[k - 1]);
                let w = omega[k];
                let edge = w + w * w * speed / 9.81;
                let bins_below = (edge / dwe).floor() as usize;
                let c_e: f64 = se[..bins_below.min(se.len())].iter().sum::<f64>() * dwe;
                // The bin that holds the edge is split: allow its content.
                let split = se.get(bins_below).copied().unwrap_or(0.0) * dwe;
                assert!(
                    c_e - c_r <= 2.0 * s_max * 0.0007 + 1e-12
                        && c_r - (c_e + split) <= 2.0 * s_max * 0.0007 + 1e-12,
                    "U = {speed}: cumulative at ω = {w}: {c_e}..{} vs {c_r}",
                    c_e + split
                );
            }
        }
    }
}
