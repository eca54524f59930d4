//! Frequency-domain slow-drift surge (Wichers 1988 §4.2.1, §4.2.4).
//!
//! Response per unit drift force (§4.2.1):
//! |x/X|(μ) = 1/√((c₁₁ − mμ²)² + B²μ²), m = M + a₁₁, B = B₁₁ + B̄₁.
//! Variance σ² = ∫₀^∞ S_X(μ)|x/X|² dμ (eq. 4.2.1.2). The peak at μ₁ is only
//! γ = B/(2m) wide (ζμ₁ ≈ 0.06 μ₁ in the thesis, and as narrow as a user's
//! damping makes it), so it is split off and integrated in closed form: with
//! the exact factorisation |x/X|² = R(μ)/((μ − ω_d)² + γ²), ω_d = √(μ₁² − γ²),
//! the smooth factor S_X R is taken at ω_d times the Lorentzian's closed-form
//! integral, and only the bounded remainder and the smooth flanks are
//! integrated numerically (see `resonance_integral`); the cost does not grow
//! as the damping falls, and σ stays finite down to B ≈ 1e-300 N·s/m.
//! Narrow-band approximation (eqs. 4.2.1.3–4.2.1.4, after Pinkster):
//! σ² ≈ π S_X(μ₁)/(2 B c₁₁), exact for white S_X (∫₀^∞|x/X|²dμ = π/(2Bc₁₁)).
//! Tucker's statistical uncertainty of the variance of a record of length
//! T_D (eqs. 4.2.4.3–4.2.4.7): σ²_{σ²} = (2π/T_D)∫S_x² dμ, and for low
//! damping σ_{σ²}/σ² = 1/√(T_D μ₁ δ′), δ′ = B/B_cr, B_cr = 2√(c₁₁ m).

use moorsim_core::error::{Error, Result, require_non_negative, require_positive};
use moorsim_core::interp::Table1d;
use moorsim_core::quadrature::{AdaptiveTolerance, adaptive_simpson_with};

/// Inputs of the spectral surge analysis (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurgeSpectralInput {
    /// Virtual mass M + a₁₁(μ₁), kg.
    pub virtual_mass_kg: f64,
    /// Linear mooring stiffness c₁₁, N/m.
    pub stiffness_n_m: f64,
    /// Linear (still-water or current) damping B₁₁, N·s/m.
    pub linear_damping_n_s_m: f64,
    /// Mean wave-drift damping B̄₁, N·s/m (eq. 4.2.1.5).
    pub drift_damping_n_s_m: f64,
    /// Record length T_D for Tucker's uncertainty, s (the thesis: 2.5 h).
    pub record_duration_s: f64,
}

/// The drift-force spectrum S_X(μ), N²·s (one-sided, per rad/s).
#[derive(Clone, Copy)]
pub enum DriftForceSpectrum<'a> {
    /// White: S_X(μ) = value for all μ ≥ 0 (the narrow-band assumption; the
    /// thesis' Table 4.1 uses S_X(μ ≈ 0) this way).
    Constant(f64),
    /// Tabulated S_X(μ); zero outside the table's abscissa range. Quadrature
    /// is split at the table's nodes.
    Table(&'a Table1d),
    /// S_X from a closure, taken as zero outside [lower, upper];
    /// `upper_rad_s` may be infinite.
    Band {
        /// S_X(μ), N²·s.
        density: &'a dyn Fn(f64) -> f64,
        /// Lower end of the support, rad/s.
        lower_rad_s: f64,
        /// Upper end of the support, rad/s.
        upper_rad_s: f64,
    },
}

impl std::fmt::Debug for DriftForceSpectrum<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DriftForceSpectrum::Constant(v) => write!(f, "Constant({v})"),
            DriftForceSpectrum::Table(t) => write!(f, "Table({:?})", t.x_range()),
            DriftForceSpectrum::Band {
                lower_rad_s,
                upper_rad_s,
                ..
            } => write!(f, "Band([{lower_rad_s}, {upper_rad_s}])"),
        }
    }
}

impl DriftForceSpectrum<'_> {
    /// S_X(μ), N²·s.
    pub fn density_n2_s(&self, mu_rad_s: f64) -> f64 {
        match self {
            DriftForceSpectrum::Constant(v) => {
                if mu_rad_s >= 0.0 {
                    *v
                } else {
                    0.0
                }
            }
            DriftForceSpectrum::Table(t) => {
                let (lo, hi) = t.x_range();
                if (lo..=hi).contains(&mu_rad_s) {
                    t.eval(mu_rad_s)
                } else {
                    0.0
                }
            }
            DriftForceSpectrum::Band {
                density,
                lower_rad_s,
                upper_rad_s,
            } => {
                if (*lower_rad_s..=*upper_rad_s).contains(&mu_rad_s) {
                    density(mu_rad_s)
                } else {
                    0.0
                }
            }
        }
    }

    /// Integration intervals covering the support, split at breakpoints.
    fn intervals(&self) -> Result<Vec<(f64, f64)>> {
        match self {
            DriftForceSpectrum::Constant(v) => {
                require_non_negative("drift-force spectrum value (N²·s)", *v)?;
                Ok(vec![(0.0, f64::INFINITY)])
            }
            DriftForceSpectrum::Table(t) => {
                if let Some(i) = t.y().iter().position(|v| *v < 0.0) {
                    return Err(Error::invalid(
                        "drift-force spectrum table",
                        format!("negative density {} at μ = {} rad/s", t.y()[i], t.x()[i]),
                    ));
                }
                if t.x()[0] < 0.0 {
                    return Err(Error::invalid(
                        "drift-force spectrum table",
                        format!("frequencies must be >= 0, got {} rad/s", t.x()[0]),
                    ));
                }
                Ok(t.x().windows(2).map(|w| (w[0], w[1])).collect())
            }
            DriftForceSpectrum::Band {
                lower_rad_s,
                upper_rad_s,
                ..
            } => {
                require_non_negative("drift-force spectrum lower frequency (rad/s)", *lower_rad_s)?;
                if upper_rad_s.is_nan() || *upper_rad_s <= *lower_rad_s {
                    return Err(Error::invalid(
                        "drift-force spectrum upper frequency (rad/s)",
                        format!("must exceed the lower one ({lower_rad_s}), got {upper_rad_s}"),
                    ));
                }
                Ok(vec![(*lower_rad_s, *upper_rad_s)])
            }
        }
    }
}

/// Results of the spectral surge analysis (SI); the field names are the
/// `surge_spectral` summary keys (issue §5a) plus a few companions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurgeSpectralResult {
    /// σ of surge from the exact integral (eq. 4.2.1.2), with drift damping, m.
    pub sigma_m: f64,
    /// σ from the narrow-band formula (eq. 4.2.1.4), with drift damping, m.
    pub sigma_narrowband_m: f64,
    /// σ from the exact integral with B = B₁₁ only, m.
    pub sigma_without_drift_damping_m: f64,
    /// σ from the narrow-band formula with B = B₁₁ only, m.
    pub sigma_narrowband_without_drift_damping_m: f64,
    /// Natural period 2π/μ₁, s.
    pub natural_period_s: f64,
    /// Natural frequency μ₁ = √(c₁₁/(M + a₁₁)), rad/s.
    pub natural_frequency_rad_s: f64,
    /// S_X(μ₁), N²·s.
    pub drift_force_spectrum_at_natural_n2_s: f64,
    /// B̄₁, N·s/m (echo of the input).
    pub mean_drift_damping_n_s_m: f64,
    /// Critical damping B_cr = 2√(c₁₁(M + a₁₁)), N·s/m (eq. 4.2.4.6).
    pub critical_damping_n_s_m: f64,
    /// δ′ = (B₁₁ + B̄₁)/B_cr (eq. 4.2.4.5).
    pub damping_ratio: f64,
    /// Tucker's σ_{σ²}/σ² from the general form √((2π/T_D)∫S_x²dμ)/σ²
    /// (eq. 4.2.4.3), with drift damping.
    pub variance_relative_uncertainty: f64,
    /// Tucker's low-damping form 1/√(T_D μ₁ δ′) (eq. 4.2.4.7).
    pub variance_relative_uncertainty_narrowband: f64,
}

/// |x/X|(μ): surge amplitude per unit drift-force amplitude, m/N (§4.2.1).
pub fn rao_per_unit_force(
    virtual_mass_kg: f64,
    stiffness_n_m: f64,
    damping_n_s_m: f64,
    mu_rad_s: f64,
) -> f64 {
    let re = stiffness_n_m - virtual_mass_kg * mu_rad_s * mu_rad_s;
    let im = damping_n_s_m * mu_rad_s;
    1.0 / (re * re + im * im).sqrt()
}

/// The surge response spectrum S_x(μ) = S_X(μ)|x/X|², m²·s, at `mu_rad_s`
/// (with drift damping).
pub fn response_spectrum(
    input: &SurgeSpectralInput,
    spectrum: &DriftForceSpectrum<'_>,
    mu_rad_s: &[f64],
) -> Vec<f64> {
    let b = input.linear_damping_n_s_m + input.drift_damping_n_s_m;
    mu_rad_s
        .iter()
        .map(|&mu| {
            spectrum.density_n2_s(mu)
                * rao_per_unit_force(input.virtual_mass_kg, input.stiffness_n_m, b, mu).powi(2)
        })
        .collect()
}

/// A damped 1-DOF oscillator m ẍ + b ẋ + c x = X: |H(μ)|² = 1/((c − mμ²)² + b²μ²).
#[derive(Debug, Clone, Copy)]
struct Oscillator {
    m: f64,
    c: f64,
    b: f64,
}

impl Oscillator {
    /// |x/X|²(μ), m²/N².
    fn h2(&self, mu: f64) -> f64 {
        let re = self.c - self.m * mu * mu;
        let im = self.b * mu;
        1.0 / (re * re + im * im)
    }

    /// μ₁ = √(c/m), rad/s.
    fn natural(&self) -> f64 {
        (self.c / self.m).sqrt()
    }

    /// γ = b/(2m), the half width of the resonance peak, rad/s.
    fn half_width(&self) -> f64 {
        self.b / (2.0 * self.m)
    }
}

/// ∫ (S_X|H|²)^p dμ = `direct` + `peak_scaled`/γ^(2p−1): the resonance
/// window is held in units that stay finite as γ → 0.
#[derive(Debug, Clone, Copy)]
struct SplitIntegral {
    direct: f64,
    peak_scaled: f64,
    gamma: f64,
    power: i32,
}

impl SplitIntegral {
    fn value(&self) -> f64 {
        self.direct + self.peak_scaled / self.gamma.powi(2 * self.power - 1)
    }

    /// √value, finite where the value itself overflows (σ from σ²).
    fn sqrt_value(&self) -> f64 {
        let v = self.value();
        if v.is_finite() {
            v.sqrt()
        } else {
            self.peak_scaled.sqrt() / self.gamma.powi(2 * self.power - 1).sqrt()
        }
    }
}

/// Relative tolerance of the numerical parts of the resonance integral.
const RESONANCE_REL_TOL: f64 = 1e-10;

/// ∫ S_X(μ)^p |H(μ)|^(2p) dμ over the spectrum's support, p = 1 or 2.
///
/// For a light damping (γ = b/(2m) < μ₁/2) the factorisation
/// |H|² = R(μ) L(μ), L = 1/((μ − ω_d)² + γ²), R = 1/(m²((μ + ω_d)² + γ²)),
/// ω_d = √(μ₁² − γ²) (exact: the poles of H are ±ω_d + iγ) isolates the peak.
/// With F = (S_X R)^p, on the window |μ − ω_d| ≤ w = ω_d/2
/// ∫ F L^p dμ = F(ω_d) ∫₋w^w L^p dt + ∫₀^w [F(ω_d+t) + F(ω_d−t) − 2F(ω_d)] L^p dt,
/// the first term in closed form (∫L dt = (2/γ) atan(w/γ); ∫L² dt =
/// (w/(w²+γ²) + atan(w/γ)/γ)/γ²) and the second smooth and bounded (it is O(F″ t²) L^p),
/// integrated numerically on pieces split at t = w 2⁻ᵏ down to γ; outside the
/// window the integrand is smooth and integrated directly. As γ → 0 the first
/// term tends to π S_X(μ₁)/(2bc) for p = 1 (the narrow-band formula, Wichers
/// eq. 4.2.1.4), and the cost is bounded by ~64 pieces whatever the damping.
/// A broad peak (γ ≥ μ₁/2) is integrated directly, split at c/b, μ₁ and 2γ.
fn resonance_integral(
    osc: &Oscillator,
    spectrum: &DriftForceSpectrum<'_>,
    intervals: &[(f64, f64)],
    power: i32,
) -> Result<SplitIntegral> {
    let (mu1, gamma) = (osc.natural(), osc.half_width());
    let g = |mu: f64| (spectrum.density_n2_s(mu) * osc.h2(mu)).powi(power);
    if gamma >= 0.5 * mu1 {
        let scales = [osc.c / osc.b, mu1, 2.0 * gamma];
        let direct = integrate_outside(&g, &split_at(intervals, &scales), None, mu1)?;
        return Ok(SplitIntegral {
            direct,
            peak_scaled: 0.0,
            gamma: 1.0,
            power,
        });
    }
    if gamma == 0.0 {
        return Err(Error::invalid(
            "surge_spectral damping",
            format!(
                "B/(2m) = {} N·s/m / (2·{} kg) underflows to 0: the damping is too small to resolve the resonance",
                osc.b, osc.m
            ),
        ));
    }
    let wd = ((mu1 - gamma) * (mu1 + gamma)).sqrt();
    let w = 0.5 * wd;
    let direct = integrate_outside(&g, intervals, Some((wd - w, wd + w)), mu1)?;
    let r = |mu: f64| 1.0 / ((osc.m * (mu + wd)).powi(2) + (0.5 * osc.b).powi(2));
    let f = |mu: f64| (spectrum.density_n2_s(mu) * r(mu)).powi(power);
    let f0 = f(wd);
    let t_ratio = w / gamma;
    let closed = f0
        * match power {
            1 => 2.0 * t_ratio.atan(),
            _ => 1.0 / (t_ratio + 1.0 / t_ratio) + t_ratio.atan(),
        };
    let fold = |t: f64| (f(wd + t) + f(wd - t) - 2.0 * f0) / ((t / gamma).powi(2) + 1.0).powi(power);
    let scale = closed.abs() + direct.abs() * gamma.powi(2 * power - 1);
    let tol = AdaptiveTolerance {
        absolute: 1e-13 * gamma * scale,
        ..AdaptiveTolerance::relative(RESONANCE_REL_TOL)
    };
    let mut cuts: Vec<f64> = intervals
        .iter()
        .flat_map(|&(lo, hi)| [lo, hi])
        .map(|e| (e - wd).abs())
        .filter(|d| *d > 0.0 && *d < w)
        .collect();
    let levels = (t_ratio.log2().ceil() as i32 + 2).clamp(1, 64);
    cuts.extend((0..=levels).map(|k| w * 0.5f64.powi(k)));
    cuts.push(0.0);
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let mut folded = 0.0;
    for piece in cuts.windows(2) {
        folded += adaptive_simpson_with(fold, piece[0], piece[1], &tol)?;
    }
    Ok(SplitIntegral {
        direct,
        peak_scaled: closed + folded / gamma,
        gamma,
        power,
    })
}

/// `intervals` split at the positive `points` inside them.
fn split_at(intervals: &[(f64, f64)], points: &[f64]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(intervals.len() + points.len());
    for &(lo, hi) in intervals {
        let mut cuts: Vec<f64> = points
            .iter()
            .copied()
            .filter(|p| p.is_finite() && *p > lo && *p < hi)
            .collect();
        cuts.sort_by(f64::total_cmp);
        let mut start = lo;
        for c in cuts {
            out.push((start, c));
            start = c;
        }
        out.push((start, hi));
    }
    out
}

/// ∫ g over `intervals` minus the open `window`; an infinite upper end is
/// mapped to a finite one by μ = A/u beyond A = max(lower end, μ₁).
fn integrate_outside(
    g: &dyn Fn(f64) -> f64,
    intervals: &[(f64, f64)],
    window: Option<(f64, f64)>,
    mu1: f64,
) -> Result<f64> {
    let mut pieces = Vec::new();
    for &(lo, hi) in intervals {
        match window {
            Some((wl, wh)) => {
                if lo < wl {
                    pieces.push((lo, hi.min(wl)));
                }
                if hi > wh {
                    pieces.push((lo.max(wh), hi));
                }
            }
            None => pieces.push((lo, hi)),
        }
    }
    let tol = AdaptiveTolerance::relative(RESONANCE_REL_TOL);
    let mut total = 0.0;
    for (lo, hi) in pieces {
        if hi.is_finite() {
            total += adaptive_simpson_with(g, lo, hi, &tol)?;
        } else {
            let a = lo.max(mu1);
            if lo < a {
                total += adaptive_simpson_with(g, lo, a, &tol)?;
            }
            // dμ = (μ²/a) du; g(μ) → 0 as μ → ∞, and 0 stays 0 where μ² overflows.
            let tail = |u: f64| {
                let mu = a / u;
                let v = if u > 0.0 && mu.is_finite() { g(mu) } else { 0.0 };
                if v == 0.0 { 0.0 } else { v * (mu / a) * mu }
            };
            total += adaptive_simpson_with(tail, 0.0, 1.0, &tol)?;
        }
    }
    Ok(total)
}

/// The spectral surge analysis (§4.2.1, §4.2.4).
///
/// Errors for non-positive mass, stiffness, linear damping or record length,
/// negative drift damping, and invalid spectra.
pub fn surge_spectral(
    input: &SurgeSpectralInput,
    spectrum: &DriftForceSpectrum<'_>,
) -> Result<SurgeSpectralResult> {
    let m = require_positive("surge_spectral virtual mass (kg)", input.virtual_mass_kg)?;
    let c = require_positive("surge_spectral stiffness_n_m", input.stiffness_n_m)?;
    let b11 = require_positive("surge_spectral linear_damping_n_s_m", input.linear_damping_n_s_m)?;
    let b1 = require_non_negative("surge_spectral drift_damping_n_s_m", input.drift_damping_n_s_m)?;
    let t_d = require_positive("surge_spectral record_duration_s", input.record_duration_s)?;
    let intervals = spectrum.intervals()?;
    let b = b11 + b1;
    let mu1 = (c / m).sqrt();
    let s_at = spectrum.density_n2_s(mu1);
    if !(s_at.is_finite() && s_at >= 0.0) {
        return Err(Error::invalid(
            "drift-force spectrum",
            format!("S_X(μ₁ = {mu1} rad/s) = {s_at} is not a finite value >= 0"),
        ));
    }
    let integral = |bb: f64, power: i32| {
        resonance_integral(&Oscillator { m, c, b: bb }, spectrum, &intervals, power).map_err(|e| {
            Error::invalid(
                "surge_spectral response integral",
                format!("{e}; check the drift-force spectrum and the damping (B = {bb} N·s/m)"),
            )
        })
    };
    let var = integral(b, 1)?;
    let var_without = integral(b11, 1)?;
    let sx2 = integral(b, 2)?;
    let narrow = |bb: f64| (std::f64::consts::PI * s_at / (2.0 * c)).sqrt() / bb.sqrt();
    let b_cr = 2.0 * (c * m).sqrt();
    let delta_p = b / b_cr;
    let result = SurgeSpectralResult {
        sigma_m: var.sqrt_value(),
        sigma_narrowband_m: narrow(b),
        sigma_without_drift_damping_m: var_without.sqrt_value(),
        sigma_narrowband_without_drift_damping_m: narrow(b11),
        natural_period_s: 2.0 * std::f64::consts::PI / mu1,
        natural_frequency_rad_s: mu1,
        drift_force_spectrum_at_natural_n2_s: s_at,
        mean_drift_damping_n_s_m: b1,
        critical_damping_n_s_m: b_cr,
        damping_ratio: delta_p,
        variance_relative_uncertainty: tucker_general(&var, &sx2, t_d),
        variance_relative_uncertainty_narrowband: 1.0 / (t_d * mu1 * delta_p).sqrt(),
    };
    require_finite_result(&result, b, c)?;
    Ok(result)
}

/// Tucker's σ_{σ²}/σ² = √((2π/T_D)∫S_x²dμ)/σ² (eq. 4.2.4.3); where the
/// integrals overflow (γ → 0) from their peak parts, ∫S_x²/σ⁴ = J₂/(γJ₁²).
fn tucker_general(var: &SplitIntegral, sx2: &SplitIntegral, t_d: f64) -> f64 {
    let k = 2.0 * std::f64::consts::PI / t_d;
    let (i1, i2) = (var.value(), sx2.value());
    if i1.is_finite() && i2.is_finite() {
        if i1 > 0.0 { (k * i2).sqrt() / i1 } else { 0.0 }
    } else {
        (k * sx2.peak_scaled).sqrt() / var.gamma.sqrt() / var.peak_scaled
    }
}

/// Every number of the result finite, or an error naming the inputs that drive it.
fn require_finite_result(r: &SurgeSpectralResult, b: f64, c: f64) -> Result<()> {
    let values = [
        ("sigma_m", r.sigma_m),
        ("sigma_narrowband_m", r.sigma_narrowband_m),
        ("sigma_without_drift_damping_m", r.sigma_without_drift_damping_m),
        (
            "sigma_narrowband_without_drift_damping_m",
            r.sigma_narrowband_without_drift_damping_m,
        ),
        ("natural_period_s", r.natural_period_s),
        ("variance_relative_uncertainty", r.variance_relative_uncertainty),
        (
            "variance_relative_uncertainty_narrowband",
            r.variance_relative_uncertainty_narrowband,
        ),
    ];
    match values.iter().find(|(_, v)| !v.is_finite()) {
        None => Ok(()),
        Some((name, v)) => Err(Error::invalid(
            "surge_spectral",
            format!(
                "{name} = {v}: with the stiffness c = {c} N/m, the damping B = {b} N·s/m and S_X(μ₁) = {} N²·s \
                 the response is not a finite number; the damping or the stiffness is too small, or the \
                 drift-force spectrum too large",
                r.drift_force_spectrum_at_natural_n2_s
            ),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use moorsim_core::interp::{Extrapolation, Interpolation};
    use moorsim_core::units::{TF_S2_PER_M_KG, tf_to_n};

    /// Table 4.1: S_X(0) (tf²·s), B̄₁ (tf·s/m), σ with / without drift
    /// damping (m) as re-derived in the reference extraction §7.1.
    const TABLE_4_1: [(f64, f64, f64, f64); 6] = [
        (132_625.0, 48.75, 14.47, 25.06),
        (49_835.0, 27.60, 10.52, 15.36),
        (17_161.0, 14.14, 7.17, 9.01),
        (227_741.0, 53.7, 18.35, 32.83),
        (92_087.0, 34.4, 13.45, 20.88),
        (9_321.0, 10.6, 5.55, 6.64),
    ];

    fn input(b1_tf_s_m: f64) -> SurgeSpectralInput {
        SurgeSpectralInput {
            // Loaded tanker, M + a₁₁ = 24,553 + 1,594 tf·s²/m (Table 2.1);
            // δ′ = 73.15/1192.6 in the extraction's Tucker example confirms it.
            virtual_mass_kg: 26_147.0 * TF_S2_PER_M_KG,
            stiffness_n_m: tf_to_n(13.6),
            linear_damping_n_s_m: tf_to_n(24.4),
            drift_damping_n_s_m: tf_to_n(b1_tf_s_m),
            record_duration_s: 9000.0,
        }
    }

    #[test]
    fn table_4_1_narrowband_and_exact_sigma() {
        for (k, (sx_tf2_s, b1, with, without)) in TABLE_4_1.iter().enumerate() {
            let sx = sx_tf2_s * tf_to_n(1.0).powi(2);
            let r = surge_spectral(&input(*b1), &DriftForceSpectrum::Constant(sx)).unwrap();
            eprintln!(
                "spectrum {}: narrow-band {:.3} / {:.3} m, exact {:.6} / {:.6} m",
                k + 1,
                r.sigma_narrowband_m,
                r.sigma_narrowband_without_drift_damping_m,
                r.sigma_m,
                r.sigma_without_drift_damping_m
            );
            assert!((r.sigma_narrowband_m - with).abs() < 0.01, "{k}: {r:?}");
            assert!(
                (r.sigma_narrowband_without_drift_damping_m - without).abs() < 0.01,
                "{k}"
            );
            // The narrow-band formula is exact for white S_X: ∫|H|²dμ = π/(2Bc).
            assert!(
                (r.sigma_m / r.sigma_narrowband_m - 1.0).abs() < 1e-9,
                "{k}: {r:?}"
            );
            assert!(
                (r.sigma_without_drift_damping_m / r.sigma_narrowband_without_drift_damping_m - 1.0).abs()
                    < 1e-9
            );
        }
    }

    #[test]
    fn natural_period_and_tucker_for_spectrum_1() {
        let r = surge_spectral(
            &input(48.75),
            &DriftForceSpectrum::Constant(132_625.0 * tf_to_n(1.0).powi(2)),
        )
        .unwrap();
        // μ₁ = √(13.6/26,147) = 0.022806 rad/s, T = 275.5 s.
        assert!(
            (r.natural_period_s - 275.50).abs() < 0.05,
            "{}",
            r.natural_period_s
        );
        // δ′ = 73.15/1192.6 = 0.0613; 1/√(9000·0.022806·0.0613) = 0.2815.
        assert!((r.damping_ratio - 0.06134).abs() < 1e-4, "{}", r.damping_ratio);
        assert!((r.variance_relative_uncertainty_narrowband - 0.2815).abs() < 1e-3);
        // The general form ∫S_x² agrees with the low-damping form to O(δ′).
        let rel = r.variance_relative_uncertainty / r.variance_relative_uncertainty_narrowband;
        eprintln!(
            "Tucker general {:.4}, narrow-band {:.4}",
            r.variance_relative_uncertainty, r.variance_relative_uncertainty_narrowband
        );
        assert!((rel - 1.0).abs() < 0.02, "{rel}");
    }

    #[test]
    fn tabulated_spectrum_integral_matches_fine_trapezoid() {
        // S_X falling linearly from S₀ at 0 to 0.3 S₀ at 0.1 rad/s, tabulated.
        let s0 = 132_625.0 * tf_to_n(1.0).powi(2);
        let x: Vec<f64> = (0..=10).map(|i| i as f64 * 0.01).collect();
        let y: Vec<f64> = x.iter().map(|m| s0 * (1.0 - 7.0 * m)).collect();
        let t = Table1d::new(x, y, Interpolation::Linear, Extrapolation::Zero, "S_X").unwrap();
        let inp = input(48.75);
        let r = surge_spectral(&inp, &DriftForceSpectrum::Table(&t)).unwrap();
        // Brute force: trapezoid on 2,000,001 points over [0, 0.1].
        let n = 2_000_000;
        let mu: Vec<f64> = (0..=n).map(|i| 0.1 * i as f64 / n as f64).collect();
        let sx = response_spectrum(&inp, &DriftForceSpectrum::Table(&t), &mu);
        let var = moorsim_core::quadrature::trapezoid(&mu, &sx);
        assert!(
            (r.sigma_m / var.sqrt() - 1.0).abs() < 1e-7,
            "{} vs {}",
            r.sigma_m,
            var.sqrt()
        );
        // S_X(μ₁) interpolated at μ₁ = 0.022806.
        assert!((r.drift_force_spectrum_at_natural_n2_s / (s0 * (1.0 - 7.0 * 0.0228059)) - 1.0).abs() < 1e-4);
    }

    #[test]
    fn bad_inputs_are_errors() {
        let mut i = input(48.75);
        i.linear_damping_n_s_m = 0.0;
        let e = surge_spectral(&i, &DriftForceSpectrum::Constant(1.0)).unwrap_err();
        assert!(e.to_string().contains("linear_damping_n_s_m"), "{e}");
        let i = input(48.75);
        assert!(surge_spectral(&i, &DriftForceSpectrum::Constant(-1.0)).is_err());
        let f = |_m: f64| 1.0;
        let band = DriftForceSpectrum::Band {
            density: &f,
            lower_rad_s: 0.1,
            upper_rad_s: 0.05,
        };
        assert!(surge_spectral(&i, &band).is_err());
    }

    /// σ and Tucker's general σ_{σ²}/σ² against mpmath's 40-digit tanh-sinh
    /// quadrature (tests/data/surge_resonance_mpmath.py, an independent
    /// algorithm), from the thesis' damping down to 0.01 N·s/m (ζ = 3e-9; the
    /// old tan-substitution ran for minutes there). Linear S_X table of
    /// `tabulated_spectrum_integral_matches_fine_trapezoid` and white S_X.
    /// Tolerance 1e-8: the numerical parts are integrated to 1e-10.
    #[test]
    fn low_damping_matches_the_mpmath_reference() {
        const REFERENCE: [(bool, f64, f64, f64); 8] = [
            (true, 717_356.447_5, 13.312_578_437_7, 0.282_486_911_110_363),
            (true, 1000.0, 355.301_504_850_195, 7.548_497_620_966_02),
            (true, 1.0, 11_235.561_966_039_1, 238.706_920_365_249),
            (true, 0.01, 112_355.619_084_108, 2_387.069_228_139_45),
            (false, 717_356.447_5, 14.470_915_833_188_9, 0.283_949_246_440_332),
            (false, 1000.0, 387.581_929_619_725, 7.548_575_804_568_31),
            (false, 1.0, 12_256.416_775_214_1, 238.706_922_838_683),
            (false, 0.01, 122_564.167_752_141, 2_387.069_228_386_79),
        ];
        let s0 = 132_625.0 * tf_to_n(1.0).powi(2);
        let x: Vec<f64> = (0..=10).map(|i| i as f64 * 0.01).collect();
        let y: Vec<f64> = x.iter().map(|m| s0 * (1.0 - 7.0 * m)).collect();
        let t = Table1d::new(x, y, Interpolation::Linear, Extrapolation::Zero, "S_X").unwrap();
        for (tabulated, b, sigma, tucker) in REFERENCE {
            let inp = SurgeSpectralInput {
                linear_damping_n_s_m: b,
                drift_damping_n_s_m: 0.0,
                ..input(0.0)
            };
            let spectrum = if tabulated {
                DriftForceSpectrum::Table(&t)
            } else {
                DriftForceSpectrum::Constant(s0)
            };
            let r = surge_spectral(&inp, &spectrum).unwrap();
            eprintln!(
                "table {tabulated} B = {b}: σ = {} m (mpmath {sigma}), Tucker {} (mpmath {tucker})",
                r.sigma_m, r.variance_relative_uncertainty
            );
            assert!((r.sigma_m / sigma - 1.0).abs() < 1e-8, "{tabulated} {b}: {r:?}");
            assert!(
                (r.variance_relative_uncertainty / tucker - 1.0).abs() < 1e-8,
                "{tabulated} {b}: {r:?}"
            );
        }
    }

    /// Down to B = 1e-300 N·s/m σ is finite and tends to the narrow-band
    /// σ = √(πS_X(μ₁)/(2Bc)) (exact for white S_X; for the linear table the
    /// relative difference is O(B), below 1e-9 here); below what γ = B/(2m)
    /// can hold it is an error, never σ = 0.
    #[test]
    fn vanishing_damping_gives_the_narrow_band_limit_or_an_error() {
        let s0 = 132_625.0 * tf_to_n(1.0).powi(2);
        let x: Vec<f64> = (0..=10).map(|i| i as f64 * 0.01).collect();
        let y: Vec<f64> = x.iter().map(|m| s0 * (1.0 - 7.0 * m)).collect();
        let t = Table1d::new(x, y, Interpolation::Linear, Extrapolation::Zero, "S_X").unwrap();
        for b in [1e-6, 1e-100, 1e-300] {
            let inp = SurgeSpectralInput {
                linear_damping_n_s_m: b,
                drift_damping_n_s_m: 0.0,
                ..input(0.0)
            };
            for spectrum in [DriftForceSpectrum::Constant(s0), DriftForceSpectrum::Table(&t)] {
                let r = surge_spectral(&inp, &spectrum).unwrap();
                eprintln!(
                    "B = {b:e}: σ = {:e} m, narrow-band {:e} m",
                    r.sigma_m, r.sigma_narrowband_m
                );
                assert!(r.sigma_m.is_finite() && r.variance_relative_uncertainty.is_finite());
                assert!(
                    (r.sigma_m / r.sigma_narrowband_m - 1.0).abs() < 1e-9,
                    "{b}: {r:?}"
                );
                assert!(
                    (r.variance_relative_uncertainty / r.variance_relative_uncertainty_narrowband - 1.0)
                        .abs()
                        < 1e-6,
                    "{b}: {r:?}"
                );
            }
        }
        let inp = SurgeSpectralInput {
            linear_damping_n_s_m: 5e-324,
            drift_damping_n_s_m: 0.0,
            ..input(0.0)
        };
        let e = surge_spectral(&inp, &DriftForceSpectrum::Constant(s0))
            .unwrap_err()
            .to_string();
        assert!(e.contains("the damping is too small"), "{e}");
    }

    /// An absurd spectrum value (1e308 N²·s) is an error naming the integral,
    /// not an endless quadrature or a NaN σ.
    #[test]
    fn absurd_spectrum_is_an_error() {
        let x: Vec<f64> = (0..=10).map(|i| i as f64 * 0.01).collect();
        let y: Vec<f64> = x.iter().map(|_| 1e308).collect();
        let t = Table1d::new(x, y, Interpolation::Linear, Extrapolation::Zero, "S_X").unwrap();
        let e = surge_spectral(&input(48.75), &DriftForceSpectrum::Table(&t))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("surge_spectral") && e.contains("drift-force spectrum"),
            "{e}"
        );
    }
}
