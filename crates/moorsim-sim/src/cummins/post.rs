//! The defaults of a 6-DOF analysis (what a case file may leave out) and
//! the post-processing of its record:
//!
//! * [`frequency_split`]: the low- and wave-frequency parts of a record
//!   (Wichers 1988 eq. 6.2.2 and after: the motion is the sum of the slow
//!   motion and the first-order response; here split by frequency at ω_c:
//!   the record's discrete Fourier components below ω_c are the LF part,
//!   the rest the WF part, so LF + WF = the record exactly).
//! * [`harmonic_fit`]: the complex amplitude X of a steady regular-wave
//!   response x(t) = a + b t + Re(X e^{iωt}) by least squares (the trend
//!   a + b t takes the free drift of an unmoored body).
//! * [`point_kinematics`]: the position, velocity and acceleration of a
//!   body point: r_P = x_G + R r, v_P = ẋ_G + ω × R r with
//!   ω = R_z(ψ)[φ̇, θ̇, 0] + [0, 0, ψ̇] (small roll and pitch, the model's
//!   heading frame), a_P by central differences of v_P.

use moorsim_core::error::{Error, Result};
use num_complex::Complex64;

use super::model::CumminsModel;
use super::simulation::{MooringUpdate, TimeDomainRecord};

/// Integration step, s: 0.2 s resolves a 5 s wave with 25 RK4 steps (the
/// turret tests and bench run at it).
pub const DEFAULT_TIME_STEP_S: f64 = 0.2;
/// Output interval, s.
pub const DEFAULT_OUTPUT_STEP_S: f64 = 1.0;
/// Start-up excluded from the statistics, s.
pub const DEFAULT_TRANSIENT_S: f64 = 300.0;
/// Ramp of the first-order wave loads, s.
pub const DEFAULT_RAMP_S: f64 = 60.0;
/// The LF/WF split frequency, rad/s: below the wave band of seas with
/// T_p ≤ 20 s (their spectra hold < 0.1 % of the variance below 0.2 rad/s)
/// and above the slow motions of moored tankers (periods of minutes).
pub const DEFAULT_SPLIT_RAD_S: f64 = 0.2;
/// The mooring solved once per step and linear within it (0.02 % of the
/// tension's σ against every stage, tests/cummins_turret.rs).
pub const DEFAULT_MOORING_UPDATE: MooringUpdate = MooringUpdate::LinearisedPerStep;
/// Turret lines evaluated from their tables (0.2 % of σ against solved
/// lines, tests/cummins_turret.rs).
pub const DEFAULT_TABULATE_LINES: bool = true;

/// (LF, WF) parts of `x` sampled at `dt_s`, split at `cutoff_rad_s`
/// (a component exactly at the cutoff goes to the WF part): the K
/// harmonics below the cutoff by direct sums, O(N K), K = ω_c N dt/2π
/// (a 3-hour record at 1 s with ω_c = 0.2 rad/s: K = 344).
pub fn frequency_split(x: &[f64], dt_s: f64, cutoff_rad_s: f64) -> Result<(Vec<f64>, Vec<f64>)> {
    let n = x.len();
    if n < 2 || !(dt_s > 0.0) || !(cutoff_rad_s > 0.0) {
        return Err(Error::invalid(
            "LF/WF split",
            "needs at least two samples, dt_s > 0 and a cutoff > 0",
        ));
    }
    let d_omega = 2.0 * std::f64::consts::PI / (n as f64 * dt_s);
    // Harmonics k with k Δω < ω_c (k = 0 is the mean).
    let k_max = ((cutoff_rad_s / d_omega).ceil() as usize).min(n / 2 + 1);
    let mut lf = vec![0.0; n];
    for k in 0..k_max {
        let step = Complex64::from_polar(1.0, -2.0 * std::f64::consts::PI * k as f64 / n as f64);
        let mut w = Complex64::new(1.0, 0.0);
        let mut c = Complex64::new(0.0, 0.0);
        for v in x {
            c += w * v;
            w *= step;
        }
        let weight = if k == 0 || 2 * k == n { 1.0 } else { 2.0 } / n as f64;
        let back = step.conj();
        let mut w = Complex64::new(1.0, 0.0);
        for l in lf.iter_mut() {
            *l += weight * (c * w).re;
            w *= back;
        }
    }
    let wf = x.iter().zip(&lf).map(|(a, b)| a - b).collect();
    Ok((lf, wf))
}

/// X of x(t_k) = a + b t_k + Re(X e^{iω t_k}), t_k = t0 + k dt, by least
/// squares; use a whole number of periods.
pub fn harmonic_fit(x: &[f64], dt_s: f64, t0_s: f64, omega_rad_s: f64) -> Result<Complex64> {
    if x.len() < 8 {
        return Err(Error::invalid("harmonic fit", "needs at least 8 samples"));
    }
    // Basis 1, t, cos ωt, −sin ωt: Re(X e^{iωt}) = X_r cos − X_i sin.
    let mut ata = [[0.0; 4]; 4];
    let mut atb = [0.0; 4];
    let tm = t0_s + 0.5 * dt_s * (x.len() - 1) as f64;
    for (k, v) in x.iter().enumerate() {
        let t = t0_s + k as f64 * dt_s;
        let (s, c) = (omega_rad_s * t).sin_cos();
        let row = [1.0, t - tm, c, -s];
        for i in 0..4 {
            atb[i] += row[i] * v;
            for j in 0..4 {
                ata[i][j] += row[i] * row[j];
            }
        }
    }
    let p = moorsim_core::linalg::solve(&ata, &atb)
        .ok_or_else(|| Error::invalid("harmonic fit", "singular: give more than one period"))?;
    Ok(Complex64::new(p[2], p[3]))
}

/// Position, velocity and acceleration (earth axes) of the body point
/// `point_body_m` (from G, body axes) at each sample of `record`.
#[allow(clippy::type_complexity)]
pub fn point_kinematics(
    record: &TimeDomainRecord,
    point_body_m: [f64; 3],
) -> (Vec<[f64; 3]>, Vec<[f64; 3]>, Vec<[f64; 3]>) {
    let n = record.eta.len();
    let mut pos = Vec::with_capacity(n);
    let mut vel = Vec::with_capacity(n);
    for (eta, eta_dot) in record.eta.iter().zip(&record.eta_dot) {
        let pose = CumminsModel::pose(eta);
        let r = pose.arm(point_body_m);
        let (s, c) = eta[5].sin_cos();
        let w = [
            c * eta_dot[3] - s * eta_dot[4],
            s * eta_dot[3] + c * eta_dot[4],
            eta_dot[5],
        ];
        let cross = [
            w[1] * r[2] - w[2] * r[1],
            w[2] * r[0] - w[0] * r[2],
            w[0] * r[1] - w[1] * r[0],
        ];
        pos.push(pose.point(point_body_m));
        vel.push(std::array::from_fn(|k| eta_dot[k] + cross[k]));
    }
    let dt = record.dt_s;
    let acc = (0..n)
        .map(|k| {
            let (a, b) = (k.saturating_sub(1), (k + 1).min(n - 1));
            let span = (b - a) as f64 * dt;
            if span > 0.0 {
                std::array::from_fn(|j| (vel[b][j] - vel[a][j]) / span)
            } else {
                [0.0; 3]
            }
        })
        .collect();
    (pos, vel, acc)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A slow and a fast cosine, each a whole number of cycles of the
    /// record, come apart exactly (to rounding).
    #[test]
    fn frequency_split_separates_whole_harmonics() {
        let (n, dt) = (400usize, 0.5);
        let d_omega = 2.0 * std::f64::consts::PI / (n as f64 * dt);
        let (w_lf, w_wf) = (3.0 * d_omega, 40.0 * d_omega);
        let t = |k: usize| k as f64 * dt;
        let lf: Vec<f64> = (0..n).map(|k| 2.0 + (w_lf * t(k)).cos()).collect();
        let wf: Vec<f64> = (0..n).map(|k| 0.5 * (w_wf * t(k) + 0.3).sin()).collect();
        let x: Vec<f64> = lf.iter().zip(&wf).map(|(a, b)| a + b).collect();
        let (a, b) = frequency_split(&x, dt, 10.0 * d_omega).unwrap();
        for k in 0..n {
            assert!((a[k] - lf[k]).abs() < 1e-9 && (b[k] - wf[k]).abs() < 1e-9);
        }
    }

    /// The fit returns the amplitude and phase of a cosine on a trend.
    #[test]
    fn harmonic_fit_recovers_amplitude_and_phase() {
        let (w, dt) = (0.7, 0.1);
        let x: Vec<f64> = (0..900)
            .map(|k| {
                let t = 10.0 + k as f64 * dt;
                1.0 + 0.01 * t + 2.0 * (w * t + 0.4).cos()
            })
            .collect();
        let z = harmonic_fit(&x, dt, 10.0, w).unwrap();
        assert!((z.norm() - 2.0).abs() < 1e-9 && (z.arg() - 0.4).abs() < 1e-9);
    }
}
