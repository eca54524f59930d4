//! Time-domain simulation of the 3-DOF moored-ship model
//! ([`crate::spm_model`]), Wichers (1988) §6.5, and its statistics.
//!
//! The thesis integrates with Gear's variable-step method because a
//! first-order Runge–Kutta (Euler) scheme with Δt ≈ 10 s gives wrong results
//! (Figure 6.9). Here: the adaptive Dormand–Prince 5(4) of
//! [`crate::integrator`] (error control with step rejection: a hawser that
//! goes slack or snaps taut only shortens the steps), classical RK4 with a
//! fixed step, and forward Euler (only to show the Figure 6.9 effect).
//!
//! Statistics after the transient: mean, σ, max, min, significant double
//! amplitude 4σ; the mean period of the yaw oscillation from the zero
//! up-crossings of x6 − mean; and the most probable maximum of the hawser
//! tension for a narrow-band Gaussian process,
//! T_mpm = T̄ + σ √(2 ln(D/T_z)) (Rayleigh peaks, D the record length,
//! T_z the mean zero up-crossing period of T − T̄) — a reference value: a
//! slack–taut record is not Gaussian, so compare with the observed max.

#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)] // `!(a > b)` also rejects NaN; index loops mirror the matrix algebra.

use moorsim_core::error::{Error, Result};
use moorsim_core::stats::{RecordStatistics, ZeroCrossingAnalysis};

use crate::integrator::{AdaptiveSettings, Method, integrate_uniform};
use crate::spm_model::SpmModel;

/// The integration scheme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SimulationMethod {
    /// Adaptive Dormand–Prince 5(4).
    Adaptive {
        /// Relative tolerance.
        rtol: f64,
        /// Largest step, s.
        max_step_s: f64,
    },
    /// Classical RK4 with a fixed step (at most `step_s`).
    Rk4 {
        /// Step, s.
        step_s: f64,
    },
    /// Forward Euler (first-order Runge–Kutta) with a fixed step.
    Euler {
        /// Step, s.
        step_s: f64,
    },
}

/// Uniformly sampled results.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationRecord {
    /// Output step, s.
    pub dt_s: f64,
    /// Earth-axes state at each sample.
    pub states: Vec<[f64; 6]>,
    /// Fairlead of the first line in earth axes [x_A(1), x_A(2)], m.
    pub fairlead_m: Vec<[f64; 2]>,
    /// Total hawser tension (sum over the hawsers), N.
    pub tension_n: Vec<f64>,
    /// Each mooring element's tension (order of `SpmModel::mooring_elements`;
    /// a turret's is its most loaded line), N.
    pub element_tensions_n: Vec<Vec<f64>>,
    /// Length of the first line, m (NaN without lines).
    pub line_length_m: Vec<f64>,
    /// Direction of the first line from the fairlead relative to the bow,
    /// rad (NaN without lines).
    pub line_angle_rad: Vec<f64>,
    /// Wave drift loads [X1, X2, X6] in body axes.
    pub drift: Vec<[f64; 3]>,
    /// Accepted + rejected steps (adaptive) or steps (fixed).
    pub steps: usize,
}

impl SimulationRecord {
    /// Sample times, s.
    pub fn times_s(&self) -> Vec<f64> {
        (0..self.states.len()).map(|k| k as f64 * self.dt_s).collect()
    }
}

/// Integrate `model` from `y0` for `duration_s`, sampled every `dt_s`.
pub fn simulate(
    model: &SpmModel,
    y0: [f64; 6],
    duration_s: f64,
    dt_s: f64,
    method: SimulationMethod,
) -> Result<SimulationRecord> {
    moorsim_core::error::require_positive("duration_s", duration_s)?;
    moorsim_core::error::require_positive("output_step_s", dt_s)?;
    let samples = (duration_s / dt_s).round() as usize + 1;
    let (states, steps) = match method {
        SimulationMethod::Adaptive { rtol, max_step_s } => {
            let settings = AdaptiveSettings {
                rtol,
                atol: rtol,
                max_step_s,
                initial_step_s: None,
                max_steps: 50_000_000,
            };
            let sol = integrate_uniform(model, 0.0, y0, dt_s, samples, &Method::DormandPrince54(settings))?;
            let steps = sol.stats.accepted_steps + sol.stats.rejected_steps;
            (sol.states, steps)
        }
        SimulationMethod::Rk4 { step_s } => {
            let sol = integrate_uniform(model, 0.0, y0, dt_s, samples, &Method::Rk4 { step_s })?;
            (sol.states, sol.stats.accepted_steps)
        }
        SimulationMethod::Euler { step_s } => {
            moorsim_core::error::require_positive("time_step_s", step_s)?;
            let sub = (dt_s / step_s).ceil().max(1.0) as usize;
            let h = dt_s / sub as f64;
            let mut y = y0;
            let mut out = Vec::with_capacity(samples);
            out.push(y);
            for k in 1..samples {
                for s in 0..sub {
                    let t = (k - 1) as f64 * dt_s + s as f64 * h;
                    let f = model.derivative(t, &y);
                    for i in 0..6 {
                        y[i] += h * f[i];
                    }
                }
                if y.iter().any(|v| !v.is_finite()) {
                    return Err(Error::invalid(
                        "simulation",
                        format!("Euler state not finite at t = {} s", k as f64 * dt_s),
                    ));
                }
                out.push(y);
            }
            (out, (samples - 1) * sub)
        }
    };
    let mut fairlead_m = Vec::with_capacity(states.len());
    let mut tension_n = Vec::with_capacity(states.len());
    let mut drift = Vec::with_capacity(states.len());
    let mut line_length_m = Vec::with_capacity(states.len());
    let mut line_angle_rad = Vec::with_capacity(states.len());
    let mut element_tensions_n = Vec::with_capacity(states.len());
    for (k, y) in states.iter().enumerate() {
        let l = model.loads(k as f64 * dt_s, y);
        let first = l.lines.first();
        fairlead_m.push(first.map_or([y[0], y[1]], |s| s.fairlead_earth_m));
        line_length_m.push(first.map_or(f64::NAN, |s| s.length_m));
        line_angle_rad.push(first.map_or(f64::NAN, |s| s.angle_to_ship_rad));
        tension_n.push(l.lines.iter().fold(0.0, |sum, s| sum + s.tension_n));
        drift.push(l.drift);
        element_tensions_n.push(l.element_tensions_n);
    }
    Ok(SimulationRecord {
        dt_s,
        states,
        fairlead_m,
        tension_n,
        element_tensions_n,
        line_length_m,
        line_angle_rad,
        drift,
        steps,
    })
}

/// Statistics of one signal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignalStats {
    /// Mean.
    pub mean: f64,
    /// Standard deviation.
    pub sigma: f64,
    /// Largest value.
    pub max: f64,
    /// Smallest value.
    pub min: f64,
    /// Significant double amplitude 4σ.
    pub significant: f64,
}

impl SignalStats {
    /// Of `x`.
    pub fn of(what: &str, x: &[f64]) -> Result<SignalStats> {
        let s = RecordStatistics::from_samples(what, x)?;
        Ok(SignalStats {
            mean: s.mean,
            sigma: s.std_dev,
            max: s.max,
            min: s.min,
            significant: s.significant_double_amplitude(),
        })
    }
}

/// Statistics of a simulation after its transient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationStatistics {
    /// Total hawser tension, N.
    pub tension: SignalStats,
    /// Most probable maximum of the tension (Rayleigh), N.
    pub tension_most_probable_max_n: f64,
    /// Heading x6, rad.
    pub heading: SignalStats,
    /// Fairlead x_A(1), m.
    pub fairlead_x: SignalStats,
    /// Fairlead x_A(2), m.
    pub fairlead_y: SignalStats,
    /// Mean period of the yaw oscillation, s (None without oscillation).
    pub yaw_period_s: Option<f64>,
}

/// Mean period of an oscillation about `level` from all its crossings (up
/// and down), twice the mean interval between successive crossings: needs
/// two crossings (half a cycle), where the up-crossing count needs two
/// up-crossings — the slow yaw of a fishtailing tanker (10–20 min) may show
/// only one or two cycles in an hour. None with fewer than two crossings.
pub fn mean_period_from_crossings(x: &[f64], dt_s: f64, level: f64) -> Option<f64> {
    let mut times = Vec::new();
    for i in 1..x.len() {
        let (a, b) = (x[i - 1] - level, x[i] - level);
        if (a <= 0.0 && b > 0.0) || (a >= 0.0 && b < 0.0) {
            times.push((i as f64 - 1.0 + a / (a - b)) * dt_s);
        }
    }
    if times.len() < 2 {
        return None;
    }
    Some(2.0 * (times[times.len() - 1] - times[0]) / (times.len() - 1) as f64)
}

/// Statistics of `record` from `transient_s` on.
pub fn statistics(record: &SimulationRecord, transient_s: f64) -> Result<SimulationStatistics> {
    let start = ((transient_s / record.dt_s).round() as usize).min(record.states.len());
    if record.states.len() - start < 4 {
        return Err(Error::invalid(
            "transient_s",
            "leaves fewer than 4 samples for the statistics; make the simulation longer",
        ));
    }
    let tension: Vec<f64> = record.tension_n[start..].to_vec();
    let heading: Vec<f64> = record.states[start..].iter().map(|y| y[2]).collect();
    let fx: Vec<f64> = record.fairlead_m[start..].iter().map(|p| p[0]).collect();
    let fy: Vec<f64> = record.fairlead_m[start..].iter().map(|p| p[1]).collect();
    let t = SignalStats::of("hawser tension", &tension)?;
    let h = SignalStats::of("heading", &heading)?;
    let duration = (tension.len() - 1) as f64 * record.dt_s;
    let mpm = match ZeroCrossingAnalysis::new(&tension, record.dt_s, Some(t.mean))
        .ok()
        .and_then(|z| z.mean_period_s())
    {
        Some(tz) if duration > tz && t.sigma > 0.0 => t.mean + t.sigma * (2.0 * (duration / tz).ln()).sqrt(),
        _ => t.max,
    };
    let yaw_period_s = if h.sigma > 1e-9 {
        mean_period_from_crossings(&heading, record.dt_s, h.mean)
    } else {
        None
    };
    Ok(SimulationStatistics {
        tension: t,
        tension_most_probable_max_n: mpm,
        heading: h,
        fairlead_x: SignalStats::of("fairlead x", &fx)?,
        fairlead_y: SignalStats::of("fairlead y", &fy)?,
        yaw_period_s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stability::stability;
    use crate::stability_map::principal_stability;
    use crate::wichers_tanker::{Loading, wind_current_model};

    /// Wichers Figure 6.9: 70 %T, co-linear 2 kn current + 60 kn wind, start
    /// x(1) = −254.87 m, x(2) = −19.64 m, x6 = +7.5°, at rest. Forward Euler
    /// with Δt = 10 s departs from the adaptive reference; RK4 with 1 s steps
    /// agrees with it.
    #[test]
    fn euler_with_10_s_steps_departs_while_rk4_agrees_figure_6_9() {
        let m = wind_current_model(Loading::Intermediate, 90.0, 1.03, 180.0, 30.9, 180.0).unwrap();
        let y0 = [-254.87, -19.64, 7.5f64.to_radians(), 0.0, 0.0, 0.0];
        let (t, dt) = (3000.0, 10.0);
        let reference = simulate(
            &m,
            y0,
            t,
            dt,
            SimulationMethod::Adaptive {
                rtol: 1e-10,
                max_step_s: 2.0,
            },
        )
        .unwrap();
        let rk4 = simulate(&m, y0, t, dt, SimulationMethod::Rk4 { step_s: 1.0 }).unwrap();
        let euler = simulate(&m, y0, t, dt, SimulationMethod::Euler { step_s: 10.0 }).unwrap();
        let dev = |r: &SimulationRecord| {
            r.states
                .iter()
                .zip(&reference.states)
                .map(|(a, b)| (a[2] - b[2]).abs().to_degrees())
                .fold(0.0, f64::max)
        };
        let range = reference
            .states
            .iter()
            .map(|y| y[2].to_degrees())
            .fold(f64::NEG_INFINITY, f64::max)
            - reference
                .states
                .iter()
                .map(|y| y[2].to_degrees())
                .fold(f64::INFINITY, f64::min);
        let (d_rk4, d_euler) = (dev(&rk4), dev(&euler));
        println!(
            "Fig 6.9: heading range {range:.2} deg; max |RK4 1 s - ref| {d_rk4:.2e} deg; max |Euler 10 s - ref| {d_euler:.2} deg"
        );
        assert!(
            d_rk4 < 1e-3,
            "RK4 with 1 s steps agrees with the adaptive solution"
        );
        assert!(d_euler > 0.1 * range, "Euler with 10 s steps departs");
    }

    /// A small perturbation of the nonlinear model grows at the rate and
    /// period of the least stable eigenvalue of the linearisation (2 %).
    /// Ballast, co-linear wind and current, 90 m hawser (fishtailing).
    #[test]
    fn perturbation_grows_at_the_linearised_rate_and_period() {
        let m = wind_current_model(Loading::Ballast, 90.0, 1.03, 180.0, 30.9, 180.0).unwrap();
        let (eq, st) = principal_stability(&m, 360).unwrap();
        let _ = stability(&m, &eq).unwrap();
        let mut y0 = eq.state();
        y0[2] += 1e-7;
        let dt = 1.0;
        let rec = simulate(
            &m,
            y0,
            3500.0,
            dt,
            SimulationMethod::Adaptive {
                rtol: 1e-11,
                max_step_s: 2.0,
            },
        )
        .unwrap();
        let d: Vec<f64> = rec.states.iter().map(|y| y[2] - eq.heading_rad).collect();
        // Extrema between zero crossings after the other modes have decayed.
        let start = 1500;
        let mut crossings = Vec::new();
        for k in start + 1..d.len() {
            if d[k - 1] <= 0.0 && d[k] > 0.0 {
                crossings.push((k - 1) as f64 * dt + dt * (-d[k - 1]) / (d[k] - d[k - 1]));
            }
        }
        let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
        // Growth from the log of |δψ| maxima over each half cycle.
        let mut peaks: Vec<(f64, f64)> = Vec::new();
        let mut k = start;
        while k + 1 < d.len() {
            let s = d[k].signum();
            let mut best = (k, d[k].abs());
            while k + 1 < d.len() && d[k].signum() == s {
                if d[k].abs() > best.1 {
                    best = (k, d[k].abs());
                }
                k += 1;
            }
            if k + 1 < d.len() && best.0 > start {
                // Parabolic refinement of the extremum.
                let i = best.0;
                let (a, b, c) = (d[i - 1].abs(), d[i].abs(), d[i + 1].abs());
                let den = a - 2.0 * b + c;
                let off = if den != 0.0 { 0.5 * (a - c) / den } else { 0.0 };
                peaks.push(((i as f64 + off) * dt, b - 0.25 * (a - c) * off));
            }
        }
        let n = peaks.len() as f64;
        let (sx, sy) = peaks.iter().fold((0.0, 0.0), |s, p| (s.0 + p.0, s.1 + p.1.ln()));
        let (mx, my) = (sx / n, sy / n);
        let slope = peaks.iter().map(|p| (p.0 - mx) * (p.1.ln() - my)).sum::<f64>()
            / peaks.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
        let (rate, per) = (st.max_growth_rate_1_s, st.period_s.unwrap());
        println!(
            "perturbation: growth {slope:.6} 1/s vs eigenvalue {rate:.6} 1/s; period {period:.2} s vs {per:.2} s; final |dpsi| {:.2e} rad",
            d.last().unwrap().abs()
        );
        assert!((slope - rate).abs() < 0.02 * rate.abs());
        assert!((period - per).abs() < 0.02 * per);
    }

    /// The crossing-based period of a sampled sine, 1.3 cycles in the window.
    #[test]
    fn period_from_crossings_of_a_short_record() {
        let t_true = 900.0;
        let x: Vec<f64> = (0..=1200)
            .map(|k| (2.0 * std::f64::consts::PI * k as f64 / t_true + 0.4).sin())
            .collect();
        let p = mean_period_from_crossings(&x, 1.0, 0.0).unwrap();
        assert!((p - t_true).abs() < 1e-3 * t_true, "{p}");
        assert!(mean_period_from_crossings(&x[..300], 1.0, 0.0).is_none());
    }
    /// Slack and snap: the loaded tanker on a 75 m hawser with a *linear*
    /// load curve (FF = 20 tf/m · e: the force is continuous at e = 0 but
    /// the stiffness jumps — the harshest case for an error-controlled
    /// integrator), no environment and no damping, released from 3 m of
    /// stretch with a forward speed that carries it well into slack. The
    /// ship must go slack, drift, snap the line taut again and repeat;
    /// Dormand–Prince with step rejection must conserve the energy
    /// (½νᵀ(M+A)ν + strain energy) through every transition to 1e-6 and
    /// take no more steps than a smooth run needs several times over (no
    /// chatter at the kinks): ≤ 2 steps per second of simulated time on
    /// average with a 5 s step ceiling.
    #[test]
    fn slack_and_snap_conserve_energy_without_chatter() {
        use crate::drift_loads::DriftLoads;
        use crate::hawser::HawserCurve;
        use crate::spm_model::{SpmModel, StillWaterDamping};
        use crate::wichers_tanker::{Loading, TF_N, bow_hawser, tanker};
        let d = tanker(Loading::Loaded);
        let mut line = bow_hawser(&d, 75.0).unwrap();
        line.curve = HawserCurve::new(vec![0.0, 40.0], vec![0.0, 20.0 * TF_N * 40.0], "linear").unwrap();
        let model = SpmModel {
            vessel: d.vessel,
            current: None,
            wind: None,
            drift: DriftLoads::None,
            surge_drift_damping_n_s_m: 0.0,
            still_water: StillWaterDamping::default(),
            hawsers: vec![line],
            springs: Vec::new(),
            elements: Vec::new(),
        };
        let ag = d.vessel.fp_m() + 4.5;
        let y0 = [-(75.0 + 3.0) - ag, 0.0, 0.0, 0.5, 0.05, 0.0];
        let e0 = model.kinetic_energy(&y0) + model.potential_energy(&y0);
        let duration = 3000.0;
        let rec = simulate(
            &model,
            y0,
            duration,
            1.0,
            SimulationMethod::Adaptive {
                rtol: 1e-10,
                max_step_s: 5.0,
            },
        )
        .unwrap();
        let slack = rec.tension_n.iter().filter(|t| **t == 0.0).count();
        let mut snaps = 0;
        for w in rec.tension_n.windows(2) {
            if w[0] == 0.0 && w[1] > 0.0 {
                snaps += 1;
            }
        }
        let mut worst: f64 = 0.0;
        for y in &rec.states {
            let e = model.kinetic_energy(y) + model.potential_energy(y);
            worst = worst.max(((e - e0) / e0).abs());
        }
        println!(
            "slack/snap: {slack} of {} samples slack, {snaps} snaps, energy drift {worst:.2e}, {} steps over {duration} s",
            rec.tension_n.len(),
            rec.steps
        );
        assert!(
            slack > 100 && snaps >= 2,
            "the line must go slack and snap taut repeatedly"
        );
        assert!(worst < 1e-6);
        assert!((rec.steps as f64) < 2.0 * duration);
    }
}
