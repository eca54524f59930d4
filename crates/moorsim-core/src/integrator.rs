//! Time integration of small ODE systems y' = f(t, y), y ∈ ℝᴺ.
//!
//! Two methods, both producing records on a **uniform output grid** (the
//! analyses write uniform time series):
//!
//! * [`Method::DormandPrince54`] — the explicit embedded Runge–Kutta pair
//!   5(4) of Dormand & Prince (1980), "A family of embedded Runge–Kutta
//!   formulae", J. Comput. Appl. Math. 6, 19–26, with local extrapolation
//!   (the 5th-order solution is propagated), FSAL, a PI step-size controller
//!   (Gustafsson 1991; constants of Hairer, Nørsett & Wanner, *Solving
//!   Ordinary Differential Equations I*, 2nd ed., §II.4 and the code
//!   DOPRI5) and the free 4th-order continuous extension of Shampine (1986)
//!   ("dense output", HNW I §II.6) to evaluate the solution between steps.
//!   The step is never larger than `max_step_s`, so forcing that the error
//!   estimate cannot see (e.g. a drift force record) is still resolved.
//! * [`Method::Rk4`] — the classical fixed-step 4th-order Runge–Kutta
//!   method; the step is reduced so that a whole number of steps fits in
//!   one output interval, and the record is the step-end values.
//!
//! Wichers (1988) §6.5 compares a first-order Euler scheme with Gear's
//! method and high-order Runge–Kutta for the slow-drift equations and finds
//! Euler with Δt = 10 s wrong; both methods here are of order ≥ 4.
//!
//! The state is a const-generic `[f64; N]` (2 states per degree of
//! freedom), so nothing is allocated per step.

use crate::error::{Error, Result, require_positive};

/// A system of first-order ODEs y' = f(t, y) of dimension `N`.
///
/// Any closure `Fn(f64, &[f64; N]) -> [f64; N]` is an `OdeSystem`.
pub trait OdeSystem<const N: usize> {
    /// The derivative dy/dt at time `t` (s) and state `y`.
    fn rhs(&self, t: f64, y: &[f64; N]) -> [f64; N];
}

impl<F, const N: usize> OdeSystem<N> for F
where
    F: Fn(f64, &[f64; N]) -> [f64; N],
{
    fn rhs(&self, t: f64, y: &[f64; N]) -> [f64; N] {
        self(t, y)
    }
}

/// Error-control settings of the adaptive Dormand–Prince 5(4) method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveSettings {
    /// Relative tolerance of the local error estimate (per component).
    pub rtol: f64,
    /// Absolute tolerance of the local error estimate (per component, in the
    /// state's units).
    pub atol: f64,
    /// Largest step, s. Use it to resolve forcing the error estimate does
    /// not see (a recorded force between its samples).
    pub max_step_s: f64,
    /// First trial step, s; `None` chooses one from the derivatives
    /// (HNW I §II.4, "starting step size").
    pub initial_step_s: Option<f64>,
    /// Upper bound on the number of attempted steps (accepted + rejected).
    pub max_steps: usize,
}

impl Default for AdaptiveSettings {
    fn default() -> Self {
        AdaptiveSettings {
            rtol: 1e-8,
            atol: 1e-8,
            max_step_s: f64::INFINITY,
            initial_step_s: None,
            max_steps: 10_000_000,
        }
    }
}

/// The integration method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Adaptive Dormand–Prince 5(4) with dense output.
    DormandPrince54(AdaptiveSettings),
    /// Classical fixed-step RK4 with a step of at most `step_s` (s).
    Rk4 {
        /// Largest step, s; reduced to fit a whole number of steps into an
        /// output interval.
        step_s: f64,
    },
}

impl Default for Method {
    fn default() -> Self {
        Method::DormandPrince54(AdaptiveSettings::default())
    }
}

/// Work counters of one integration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct IntegrationStats {
    /// Accepted steps.
    pub accepted_steps: usize,
    /// Rejected steps (error too large or non-finite trial state).
    pub rejected_steps: usize,
    /// Evaluations of the right-hand side.
    pub rhs_evaluations: usize,
}

/// A solution sampled on the uniform grid tₖ = t₀ + k·Δt, k = 0 … len−1.
#[derive(Debug, Clone, PartialEq)]
pub struct UniformSolution<const N: usize> {
    /// Start time t₀, s.
    pub start_time_s: f64,
    /// Output step Δt, s.
    pub output_step_s: f64,
    /// The state at each output time.
    pub states: Vec<[f64; N]>,
    /// Work counters.
    pub stats: IntegrationStats,
}

impl<const N: usize> UniformSolution<N> {
    /// The output time of sample `k`, s.
    pub fn time_s(&self, k: usize) -> f64 {
        self.start_time_s + k as f64 * self.output_step_s
    }

    /// All output times, s.
    pub fn times_s(&self) -> Vec<f64> {
        (0..self.states.len()).map(|k| self.time_s(k)).collect()
    }

    /// Component `i` of the state at every output time.
    pub fn component(&self, i: usize) -> Vec<f64> {
        self.states.iter().map(|y| y[i]).collect()
    }
}

/// Integrate `system` from `y0` at `start_time_s` and sample the solution at
/// `samples` uniformly spaced times `start_time_s + k·output_step_s`
/// (k = 0 … samples−1; sample 0 is `y0`).
///
/// Errors: non-positive or non-finite step or tolerances, `samples == 0`,
/// non-finite initial state; for the adaptive method a step-size underflow,
/// a non-finite state or too many steps, each naming the time t reached.
pub fn integrate_uniform<S, const N: usize>(
    system: &S,
    start_time_s: f64,
    y0: [f64; N],
    output_step_s: f64,
    samples: usize,
    method: &Method,
) -> Result<UniformSolution<N>>
where
    S: OdeSystem<N> + ?Sized,
{
    if !start_time_s.is_finite() {
        return Err(Error::invalid(
            "start time",
            format!("must be finite, got {start_time_s}"),
        ));
    }
    require_positive("output step (s)", output_step_s)?;
    if samples == 0 {
        return Err(Error::invalid("number of output samples", "must be at least 1"));
    }
    if let Some(i) = y0.iter().position(|v| !v.is_finite()) {
        return Err(Error::invalid(
            "initial state",
            format!("component {i} is not finite ({})", y0[i]),
        ));
    }
    match method {
        Method::Rk4 { step_s } => rk4_uniform(system, start_time_s, y0, output_step_s, samples, *step_s),
        Method::DormandPrince54(settings) => {
            dopri_uniform(system, start_time_s, y0, output_step_s, samples, settings)
        }
    }
}

fn axpy<const N: usize>(y: &[f64; N], h: f64, terms: &[(f64, &[f64; N])]) -> [f64; N] {
    let mut out = *y;
    for (coef, k) in terms {
        let c = h * coef;
        for (o, ki) in out.iter_mut().zip(k.iter()) {
            *o += c * ki;
        }
    }
    out
}

fn all_finite<const N: usize>(y: &[f64; N]) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// One classical RK4 step (Kutta 1901).
pub fn rk4_step<S, const N: usize>(system: &S, t: f64, y: &[f64; N], h: f64) -> [f64; N]
where
    S: OdeSystem<N> + ?Sized,
{
    let k1 = system.rhs(t, y);
    let k2 = system.rhs(t + 0.5 * h, &axpy(y, h, &[(0.5, &k1)]));
    let k3 = system.rhs(t + 0.5 * h, &axpy(y, h, &[(0.5, &k2)]));
    let k4 = system.rhs(t + h, &axpy(y, h, &[(1.0, &k3)]));
    axpy(
        y,
        h,
        &[
            (1.0 / 6.0, &k1),
            (1.0 / 3.0, &k2),
            (1.0 / 3.0, &k3),
            (1.0 / 6.0, &k4),
        ],
    )
}

fn rk4_uniform<S, const N: usize>(
    system: &S,
    t0: f64,
    y0: [f64; N],
    output_step_s: f64,
    samples: usize,
    step_s: f64,
) -> Result<UniformSolution<N>>
where
    S: OdeSystem<N> + ?Sized,
{
    require_positive("RK4 step (s)", step_s)?;
    let ratio = output_step_s / step_s;
    // A whole number of steps per output interval; tolerate round-off so a
    // step that divides the interval is used as given.
    let substeps = ((ratio - 1e-9).ceil() as usize).max(1);
    let h = output_step_s / substeps as f64;
    let mut states = Vec::with_capacity(samples);
    states.push(y0);
    let mut y = y0;
    let mut stats = IntegrationStats::default();
    for k in 1..samples {
        let t_start = t0 + (k - 1) as f64 * output_step_s;
        for s in 0..substeps {
            let t = t_start + s as f64 * h;
            y = rk4_step(system, t, &y, h);
            stats.accepted_steps += 1;
            stats.rhs_evaluations += 4;
            if !all_finite(&y) {
                return Err(Error::NoConvergence {
                    what: "RK4 integration".into(),
                    reason: format!("the state became non-finite at t = {} s", t + h),
                });
            }
        }
        states.push(y);
    }
    Ok(UniformSolution {
        start_time_s: t0,
        output_step_s,
        states,
        stats,
    })
}

// Dormand–Prince 5(4) tableau (Dormand & Prince 1980, Table 2; HNW I Table 5.2).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error coefficients b − b̂ (5th minus 4th order weights).
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output coefficients (Shampine 1986; HNW I §II.6, code DOPRI5).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// The continuous extension of one accepted Dormand–Prince step on
/// [t, t + h]: a 4th-order polynomial in θ = (τ − t)/h.
#[derive(Debug, Clone, Copy)]
pub struct DenseStep<const N: usize> {
    /// Step start, s.
    pub t_start_s: f64,
    /// Step length, s.
    pub step_s: f64,
    r: [[f64; N]; 5],
}

impl<const N: usize> DenseStep<N> {
    /// The interpolated state at `t` (meant for t in the step; outside it
    /// the polynomial is extrapolated).
    pub fn eval(&self, t: f64) -> [f64; N] {
        let theta = (t - self.t_start_s) / self.step_s;
        let theta1 = 1.0 - theta;
        let [r1, r2, r3, r4, r5] = &self.r;
        std::array::from_fn(|i| r1[i] + theta * (r2[i] + theta1 * (r3[i] + theta * (r4[i] + theta1 * r5[i]))))
    }
}

/// Adaptive Dormand–Prince 5(4) integration from `t0` to `t_end`, calling
/// `on_step` with the dense output of every accepted step (in order).
/// Returns the state at `t_end` and the work counters.
pub fn dopri54<S, const N: usize>(
    system: &S,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    settings: &AdaptiveSettings,
    mut on_step: impl FnMut(&DenseStep<N>),
) -> Result<([f64; N], IntegrationStats)>
where
    S: OdeSystem<N> + ?Sized,
{
    require_positive("relative tolerance", settings.rtol)?;
    require_positive("absolute tolerance", settings.atol)?;
    if settings.max_step_s.is_nan() || settings.max_step_s <= 0.0 {
        return Err(Error::invalid(
            "maximum step (s)",
            format!("must be > 0, got {}", settings.max_step_s),
        ));
    }
    if !(t0.is_finite() && t_end.is_finite()) || t_end < t0 {
        return Err(Error::invalid(
            "integration interval",
            format!("needs finite t0 <= t_end, got [{t0}, {t_end}] s"),
        ));
    }
    let mut stats = IntegrationStats::default();
    if t_end == t0 {
        return Ok((y0, stats));
    }
    let what = || "Dormand–Prince 5(4) integration".to_string();
    let span = t_end - t0;
    let max_step = settings.max_step_s.min(span);
    let mut t = t0;
    let mut y = y0;
    let mut k1 = system.rhs(t, &y);
    stats.rhs_evaluations += 1;
    if !all_finite(&k1) {
        return Err(Error::NoConvergence {
            what: what(),
            reason: format!("the derivative is not finite at t = {t} s"),
        });
    }
    let scale = |a: f64, b: f64| settings.atol + settings.rtol * a.abs().max(b.abs());
    let mut h = match settings.initial_step_s {
        Some(h0) => require_positive("initial step (s)", h0)?.min(max_step),
        None => {
            // HNW I §II.4: h = 0.01·‖y‖/‖f‖, refined with a second derivative estimate.
            let norm = |v: &[f64; N], w: &[f64; N]| {
                (v.iter()
                    .zip(w)
                    .map(|(a, b)| (a / scale(*b, *b)).powi(2))
                    .sum::<f64>()
                    / N as f64)
                    .sqrt()
            };
            let d0 = norm(&y, &y);
            let d1 = norm(&k1, &y);
            let h0 = if d0 < 1e-5 || d1 < 1e-5 {
                1e-6 * span
            } else {
                0.01 * d0 / d1
            }
            .min(max_step);
            let y1 = axpy(&y, h0, &[(1.0, &k1)]);
            let f1 = system.rhs(t + h0, &y1);
            stats.rhs_evaluations += 1;
            let diff: [f64; N] = std::array::from_fn(|i| f1[i] - k1[i]);
            let d2 = norm(&diff, &y) / h0;
            let h1 = if d1.max(d2) <= 1e-15 {
                (1e-6f64).max(h0 * 1e-3)
            } else {
                (0.01 / d1.max(d2)).powf(0.2)
            };
            if h1.is_finite() {
                (100.0 * h0).min(h1).min(max_step)
            } else {
                h0
            }
        }
    };
    // PI controller constants (DOPRI5).
    const SAFETY: f64 = 0.9;
    const BETA: f64 = 0.04;
    const EXPO1: f64 = 0.2 - BETA * 0.75;
    const FAC_MIN: f64 = 0.2; // largest decrease: h_new ≥ 0.2 h
    const FAC_MAX: f64 = 10.0; // largest increase: h_new ≤ 10 h
    let mut err_old: f64 = 1e-4;
    let mut last_rejected = false;
    let mut last_non_finite = false;
    loop {
        let remaining = t_end - t;
        if remaining <= 1e-13 * span {
            break;
        }
        if stats.accepted_steps + stats.rejected_steps >= settings.max_steps {
            return Err(Error::NoConvergence {
                what: what(),
                reason: format!(
                    "more than {} steps before reaching t_end = {t_end} s (stopped at t = {t} s)",
                    settings.max_steps
                ),
            });
        }
        let mut last = false;
        if 1.01 * h >= remaining {
            // Land on t_end (and avoid a tiny final step).
            h = remaining;
            last = true;
        }
        if h < 1e-13 * t.abs().max(span) {
            return Err(Error::NoConvergence {
                what: what(),
                reason: format!(
                    "step size underflow (h = {h:e} s) at t = {t} s{}",
                    if last_non_finite {
                        "; the trial states were not finite"
                    } else {
                        ""
                    }
                ),
            });
        }
        let k2 = system.rhs(t + C2 * h, &axpy(&y, h, &[(A21, &k1)]));
        let k3 = system.rhs(t + C3 * h, &axpy(&y, h, &[(A31, &k1), (A32, &k2)]));
        let k4 = system.rhs(t + C4 * h, &axpy(&y, h, &[(A41, &k1), (A42, &k2), (A43, &k3)]));
        let k5 = system.rhs(
            t + C5 * h,
            &axpy(&y, h, &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]),
        );
        let k6 = system.rhs(
            t + h,
            &axpy(
                &y,
                h,
                &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
            ),
        );
        let y_new = axpy(
            &y,
            h,
            &[(A71, &k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)],
        );
        let t_new = if last { t_end } else { t + h };
        let k7 = system.rhs(t_new, &y_new);
        stats.rhs_evaluations += 6;
        if !all_finite(&y_new) || !all_finite(&k7) {
            stats.rejected_steps += 1;
            last_non_finite = true;
            last_rejected = true;
            h *= 0.25;
            continue;
        }
        last_non_finite = false;
        let mut err_sq = 0.0;
        for i in 0..N {
            let e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            err_sq += (e / scale(y[i], y_new[i])).powi(2);
        }
        let err = (err_sq / N as f64).sqrt();
        if !err.is_finite() {
            stats.rejected_steps += 1;
            last_rejected = true;
            h *= 0.25;
            continue;
        }
        let fac11 = err.powf(EXPO1);
        if err <= 1.0 {
            // Accepted: PI step-size control.
            let mut fac = fac11 / err_old.powf(BETA);
            fac = (fac / SAFETY).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
            let mut h_new = h / fac;
            err_old = err.max(1e-4);
            if last_rejected {
                h_new = h_new.min(h);
            }
            last_rejected = false;
            let ydiff: [f64; N] = std::array::from_fn(|i| y_new[i] - y[i]);
            let bspl: [f64; N] = std::array::from_fn(|i| h * k1[i] - ydiff[i]);
            let dense = DenseStep {
                t_start_s: t,
                step_s: t_new - t,
                r: [
                    y,
                    ydiff,
                    bspl,
                    std::array::from_fn(|i| ydiff[i] - h * k7[i] - bspl[i]),
                    std::array::from_fn(|i| {
                        h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i])
                    }),
                ],
            };
            stats.accepted_steps += 1;
            on_step(&dense);
            t = t_new;
            y = y_new;
            k1 = k7; // FSAL
            h = h_new.min(max_step);
            if last {
                break;
            }
        } else {
            stats.rejected_steps += 1;
            last_rejected = true;
            h /= (fac11 / SAFETY).min(1.0 / FAC_MIN);
        }
    }
    Ok((y, stats))
}

fn dopri_uniform<S, const N: usize>(
    system: &S,
    t0: f64,
    y0: [f64; N],
    output_step_s: f64,
    samples: usize,
    settings: &AdaptiveSettings,
) -> Result<UniformSolution<N>>
where
    S: OdeSystem<N> + ?Sized,
{
    let t_end = t0 + (samples - 1) as f64 * output_step_s;
    let mut states = Vec::with_capacity(samples);
    states.push(y0);
    let (y_end, stats) = dopri54(system, t0, y0, t_end, settings, |step| {
        let step_end = step.t_start_s + step.step_s;
        while states.len() < samples {
            let tk = t0 + states.len() as f64 * output_step_s;
            // Samples at the very end of a step are taken from the dense
            // polynomial too (exact at θ = 1 up to round-off).
            if tk <= step_end + 1e-9 * output_step_s {
                states.push(step.eval(tk));
            } else {
                break;
            }
        }
    })?;
    // Round-off can leave the last sample out; it is the end state.
    if states.len() < samples {
        states.push(y_end);
    }
    if let Some(last) = states.last_mut() {
        *last = y_end;
    }
    Ok(UniformSolution {
        start_time_s: t0,
        output_step_s,
        states,
        stats,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Damped oscillator ẍ + 2ζω ẋ + ω² x = 0, x(0) = 1, ẋ(0) = 0.
    struct Oscillator {
        omega: f64,
        zeta: f64,
    }

    impl OdeSystem<2> for Oscillator {
        fn rhs(&self, _t: f64, y: &[f64; 2]) -> [f64; 2] {
            [
                y[1],
                -2.0 * self.zeta * self.omega * y[1] - self.omega * self.omega * y[0],
            ]
        }
    }

    impl Oscillator {
        fn exact(&self, t: f64) -> [f64; 2] {
            let wd = self.omega * (1.0 - self.zeta * self.zeta).sqrt();
            let a = self.zeta * self.omega;
            let e = (-a * t).exp();
            let x = e * ((wd * t).cos() + a / wd * (wd * t).sin());
            let v = -e * (self.omega * self.omega / wd) * (wd * t).sin();
            [x, v]
        }
    }

    const OSC: Oscillator = Oscillator {
        omega: 2.0,
        zeta: 0.1,
    };

    fn max_error(sol: &UniformSolution<2>) -> f64 {
        sol.states
            .iter()
            .enumerate()
            .map(|(k, y)| {
                let e = OSC.exact(sol.time_s(k));
                (y[0] - e[0]).abs().max((y[1] - e[1]).abs())
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn rk4_is_fourth_order() {
        // 10 s, output every 0.5 s; steps 0.1, 0.05, 0.025 s.
        let errs: Vec<f64> = [0.1, 0.05, 0.025]
            .iter()
            .map(|&h| {
                let sol =
                    integrate_uniform(&OSC, 0.0, [1.0, 0.0], 0.5, 21, &Method::Rk4 { step_s: h }).unwrap();
                max_error(&sol)
            })
            .collect();
        // Global error C·h⁴(1 + O(h)): halving h divides it by 2⁴ = 16 up to
        // the next term; ω·h ≤ 0.2 here, so the observed ratio lies within
        // ±10 % of 16 (measured 16.0).
        eprintln!("RK4 errors {errs:?}");
        for w in errs.windows(2) {
            let ratio = w[0] / w[1];
            assert!((14.4..=17.6).contains(&ratio), "ratio {ratio}, errs {errs:?}");
        }
        assert!(errs[2] < 1e-6, "{errs:?}");
    }

    #[test]
    fn rk4_reduces_step_to_fit_output_interval() {
        // step 0.3 s does not divide 0.5 s: two steps of 0.25 s are used.
        let sol = integrate_uniform(&OSC, 0.0, [1.0, 0.0], 0.5, 3, &Method::Rk4 { step_s: 0.3 }).unwrap();
        assert_eq!(sol.stats.accepted_steps, 4);
    }

    #[test]
    fn dopri_matches_analytic_solution() {
        let settings = AdaptiveSettings {
            rtol: 1e-10,
            atol: 1e-12,
            ..Default::default()
        };
        // Output every 0.37 s (not a step boundary): dense output.
        let sol = integrate_uniform(
            &OSC,
            0.0,
            [1.0, 0.0],
            0.37,
            101,
            &Method::DormandPrince54(settings),
        )
        .unwrap();
        let err = max_error(&sol);
        eprintln!("DP5 rtol 1e-10: max error {err:e}, {:?}", sol.stats);
        assert!(err < 1e-8, "max error {err:e}");
        assert!(sol.stats.accepted_steps > 10);
    }

    #[test]
    fn dopri_error_follows_tolerance() {
        // Tolerance proportionality: the global error of an error-per-step
        // controller of order 5 scales like tol^(5/5)… in practice ~tol^0.8–1.
        let e: Vec<f64> = [1e-6, 1e-9]
            .iter()
            .map(|&tol| {
                let s = AdaptiveSettings {
                    rtol: tol,
                    atol: tol,
                    ..Default::default()
                };
                max_error(
                    &integrate_uniform(&OSC, 0.0, [1.0, 0.0], 0.1, 201, &Method::DormandPrince54(s)).unwrap(),
                )
            })
            .collect();
        eprintln!("DP5 errors at tol 1e-6, 1e-9: {e:?}");
        assert!(e[0] < 1e-5 && e[1] < 1e-8, "{e:?}");
        assert!(e[0] / e[1] > 100.0, "{e:?}");
    }

    #[test]
    fn dense_output_is_fourth_order_within_a_step() {
        // Dense error inside one fixed trial step of size h scales as h⁵
        // (local error of a 4th-order interpolant). Use one step per run by
        // setting tolerances loose and max_step = h.
        let mid_error = |h: f64| {
            let s = AdaptiveSettings {
                rtol: 1.0,
                atol: 1.0,
                max_step_s: h,
                initial_step_s: Some(h),
                ..Default::default()
            };
            let mut worst: f64 = 0.0;
            dopri54(&OSC, 0.0, [1.0, 0.0], h, &s, |step| {
                for j in 1..10 {
                    let t = step.t_start_s + step.step_s * j as f64 / 10.0;
                    let y = step.eval(t);
                    let e = OSC.exact(t);
                    worst = worst.max((y[0] - e[0]).abs().max((y[1] - e[1]).abs()));
                }
            })
            .unwrap();
            worst
        };
        let (e1, e2) = (mid_error(0.2), mid_error(0.1));
        // Local interpolation error O(h⁵): ratio 32; the next-order term
        // (ω·h ≤ 0.4) pushes it up (measured 35.7); accept 24–48, well
        // apart from a 3rd-order interpolant's 16.
        let ratio = e1 / e2;
        eprintln!("dense output error h = 0.2: {e1:e}, h = 0.1: {e2:e}, ratio {ratio}");
        assert!((24.0..=48.0).contains(&ratio), "ratio {ratio}");
    }

    #[test]
    fn dense_output_reproduces_step_ends() {
        let s = AdaptiveSettings::default();
        dopri54(&OSC, 0.0, [1.0, 0.0], 3.0, &s, |step| {
            let y0 = step.eval(step.t_start_s);
            let y1 = step.eval(step.t_start_s + step.step_s);
            let e0 = OSC.exact(step.t_start_s);
            let e1 = OSC.exact(step.t_start_s + step.step_s);
            assert!((y0[0] - e0[0]).abs() < 1e-6 && (y1[0] - e1[0]).abs() < 1e-6);
        })
        .unwrap();
    }

    #[test]
    fn blow_up_is_an_error_naming_time() {
        // y' = y², y(0) = 1 blows up at t = 1.
        let f = |_t: f64, y: &[f64; 1]| [y[0] * y[0]];
        let err = integrate_uniform(
            &f,
            0.0,
            [1.0],
            0.1,
            21,
            &Method::DormandPrince54(AdaptiveSettings::default()),
        )
        .unwrap_err();
        let msg = err.to_string();
        // The singularity is at t = 1: the error names a time next to it.
        let t: f64 = msg
            .split("at t = ")
            .nth(1)
            .and_then(|r| r.split(' ').next())
            .and_then(|v| v.parse().ok())
            .unwrap_or(f64::NAN);
        assert!((t - 1.0).abs() < 1e-3, "{msg}");
    }

    #[test]
    fn bad_settings_are_errors() {
        let m = Method::DormandPrince54(AdaptiveSettings {
            rtol: -1.0,
            ..Default::default()
        });
        assert!(integrate_uniform(&OSC, 0.0, [1.0, 0.0], 0.1, 5, &m).is_err());
        assert!(integrate_uniform(&OSC, 0.0, [1.0, 0.0], 0.0, 5, &Method::default()).is_err());
        assert!(integrate_uniform(&OSC, 0.0, [f64::NAN, 0.0], 0.1, 5, &Method::default()).is_err());
        assert!(integrate_uniform(&OSC, 0.0, [1.0, 0.0], 0.1, 5, &Method::Rk4 { step_s: 0.0 }).is_err());
    }

    #[test]
    fn single_sample_is_the_initial_state() {
        let sol = integrate_uniform(&OSC, 5.0, [1.0, 2.0], 0.1, 1, &Method::default()).unwrap();
        assert_eq!(sol.states, vec![[1.0, 2.0]]);
    }
}
