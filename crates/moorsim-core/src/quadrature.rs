//! Numerical quadrature of tabulated and analytic integrands.
//!
//! The adaptive rule never runs without bound: it stops after a budget of
//! integrand evaluations, and a non-finite integrand value (NaN, ±∞) or an
//! integral that overflows is an error naming the abscissa and the value, so
//! the caller can name the input that produced it.

use std::collections::BinaryHeap;

use crate::error::{Error, Result};

/// Trapezoidal rule over (possibly non-uniform) abscissae.
/// Returns 0 for fewer than two points.
pub fn trapezoid(x: &[f64], y: &[f64]) -> f64 {
    x.windows(2)
        .zip(y.windows(2))
        .map(|(xw, yw)| 0.5 * (xw[1] - xw[0]) * (yw[0] + yw[1]))
        .sum()
}

/// Composite Simpson rule on a uniform grid of spacing `dx`.
///
/// With an even number of intervals this is the classical 1/3 rule; with an
/// odd number the last three intervals use Simpson's 3/8 rule, so the result
/// is O(dx⁴) for any count ≥ 3 points. Two points fall back to a trapezoid.
pub fn simpson_uniform(dx: f64, y: &[f64]) -> f64 {
    let n = y.len();
    match n {
        0 | 1 => 0.0,
        2 => 0.5 * dx * (y[0] + y[1]),
        3 => dx / 3.0 * (y[0] + 4.0 * y[1] + y[2]),
        _ => {
            let intervals = n - 1;
            let (simpson_end, tail) = if intervals % 2 == 0 {
                (n - 1, 0.0)
            } else {
                let k = n - 4;
                (
                    k,
                    3.0 * dx / 8.0 * (y[k] + 3.0 * y[k + 1] + 3.0 * y[k + 2] + y[k + 3]),
                )
            };
            let mut s = y[0] + y[simpson_end];
            for (i, v) in y.iter().enumerate().take(simpson_end).skip(1) {
                s += if i % 2 == 1 { 4.0 * v } else { 2.0 * v };
            }
            s * dx / 3.0 + tail
        }
    }
}

/// Default budget of integrand evaluations of [`adaptive_simpson`]: enough for
/// a relative tolerance of 1e-12 on any piecewise-smooth integrand split at its
/// kinks, small enough to return within a second for a cheap integrand (and
/// to hold at most 50,000 panels, 4 MB, in memory).
pub const DEFAULT_MAX_EVALUATIONS: usize = 200_000;

/// Stopping rules of [`adaptive_simpson_with`]: the integral is accepted when
/// the summed error estimate is below `max(absolute, relative·max(|I|,
/// 10⁻³∫|f|))`; it is an error when that takes more than `max_evaluations`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveTolerance {
    /// Relative tolerance on the integral I (of ∫|f| / 1000 when I cancels to ~0).
    pub relative: f64,
    /// Absolute tolerance on the integral (0 for none).
    pub absolute: f64,
    /// Most integrand evaluations before the quadrature gives up with an error.
    pub max_evaluations: usize,
}

impl AdaptiveTolerance {
    /// A relative tolerance with the default evaluation budget
    /// ([`DEFAULT_MAX_EVALUATIONS`]).
    pub fn relative(rel_tol: f64) -> Self {
        AdaptiveTolerance {
            relative: rel_tol,
            absolute: 0.0,
            max_evaluations: DEFAULT_MAX_EVALUATIONS,
        }
    }
}

/// Adaptive Simpson quadrature of `f` over [a, b] to a relative tolerance
/// (Lyness 1969, with Richardson correction), with the default evaluation
/// budget. See [`adaptive_simpson_with`] for the algorithm and the errors.
pub fn adaptive_simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, rel_tol: f64) -> Result<f64> {
    adaptive_simpson_with(f, a, b, &AdaptiveTolerance::relative(rel_tol))
}

/// Globally adaptive Simpson quadrature of `f` over [a, b] (Lyness 1969: the
/// error of a panel is |S₂ − S₁|/15, and S₂ + (S₂ − S₁)/15 its Richardson
/// value; the panel with the largest error is halved next, as in QUADPACK).
/// A first pass over 64 panels sets the scale of the tolerance.
///
/// Errors (never a hang): non-finite limits or tolerances; an integrand value
/// that is NaN or infinite (the error gives the abscissa and the value); an
/// integral that overflows; and an error estimate still above the tolerance
/// after `tol.max_evaluations` evaluations, or once the panels are as narrow
/// as floating point allows (a non-integrable singularity, or noise).
pub fn adaptive_simpson_with(f: impl Fn(f64) -> f64, a: f64, b: f64, tol: &AdaptiveTolerance) -> Result<f64> {
    check_arguments(a, b, tol)?;
    if a == b {
        return Ok(0.0);
    }
    let mut ev = Evaluator::new(&f, a, b);
    let (mut active, scale) = first_pass(&mut ev)?;
    let mut frozen: Vec<SimpsonPanel> = Vec::new();
    let (mut total, mut error) = sums(active.iter().map(|k| &k.1), &frozen);
    let mut since_resum = 0usize;
    loop {
        let target = tol.absolute.max(tol.relative * total.abs().max(1e-3 * scale));
        if error <= target || since_resum >= 4096 {
            (total, error) = sums(active.iter().map(|k| &k.1), &frozen);
            since_resum = 0;
            let target = tol.absolute.max(tol.relative * total.abs().max(1e-3 * scale));
            if error <= target {
                break;
            }
        }
        let worst = match active.peek() {
            Some(k) if ev.evaluations + 4 <= tol.max_evaluations => k.1,
            _ => return Err(ev.no_convergence(error, target)),
        };
        active.pop();
        since_resum += 1;
        total -= worst.estimate();
        error -= worst.error();
        match worst.split(&mut ev)? {
            Some(halves) => {
                for h in halves {
                    total += h.estimate();
                    error += h.error();
                    active.push(ByError(h.error(), h));
                }
            }
            None => {
                total += worst.estimate();
                error += worst.error();
                frozen.push(worst);
            }
        }
    }
    if total.is_finite() {
        Ok(total)
    } else {
        Err(ev.overflow())
    }
}

fn check_arguments(a: f64, b: f64, tol: &AdaptiveTolerance) -> Result<()> {
    if !(a.is_finite() && b.is_finite()) {
        return Err(Error::invalid(
            "quadrature limits",
            format!("must be finite numbers, got [{a}, {b}]"),
        ));
    }
    if !(tol.relative.is_finite() && tol.relative >= 0.0 && tol.absolute.is_finite() && tol.absolute >= 0.0) {
        return Err(Error::invalid(
            "quadrature tolerance",
            format!(
                "relative and absolute tolerances must be finite numbers >= 0, got {} and {}",
                tol.relative, tol.absolute
            ),
        ));
    }
    Ok(())
}

/// 64 panels of width (b − a)/64, each with its quarter points evaluated
/// (257 evaluations), and ∫|f| from the panel ends and midpoints.
fn first_pass(ev: &mut Evaluator<'_>) -> Result<(BinaryHeap<ByError>, f64)> {
    const N: usize = 64;
    let (a, b) = (ev.a, ev.b);
    let h = (b - a) / N as f64;
    let x = |i: usize| if i == 2 * N { b } else { a + 0.5 * h * i as f64 };
    let ys = (0..=2 * N).map(|i| ev.at(x(i))).collect::<Result<Vec<f64>>>()?;
    let scale = 0.5 * h.abs() * ys.iter().map(|v| v.abs()).sum::<f64>();
    if !scale.is_finite() {
        return Err(ev.overflow());
    }
    let mut heap = BinaryHeap::with_capacity(4 * N);
    for i in 0..N {
        let p = SimpsonPanel::new(
            ev,
            [x(2 * i), x(2 * i + 2)],
            [ys[2 * i], ys[2 * i + 1], ys[2 * i + 2]],
        )?;
        heap.push(ByError(p.error(), p));
    }
    Ok((heap, scale))
}

/// Σ estimate and Σ error over the active and frozen panels.
fn sums<'a>(active: impl Iterator<Item = &'a SimpsonPanel>, frozen: &'a [SimpsonPanel]) -> (f64, f64) {
    active
        .chain(frozen)
        .fold((0.0, 0.0), |(t, e), p| (t + p.estimate(), e + p.error()))
}

/// The integrand with an evaluation count, a finiteness check and the largest
/// |f| seen (for the overflow message).
struct Evaluator<'f> {
    f: &'f dyn Fn(f64) -> f64,
    a: f64,
    b: f64,
    evaluations: usize,
    largest: (f64, f64),
}

impl<'f> Evaluator<'f> {
    fn new(f: &'f dyn Fn(f64) -> f64, a: f64, b: f64) -> Self {
        Evaluator {
            f,
            a,
            b,
            evaluations: 0,
            largest: (a, 0.0),
        }
    }

    fn at(&mut self, x: f64) -> Result<f64> {
        self.evaluations += 1;
        let v = (self.f)(x);
        if !v.is_finite() {
            return Err(Error::invalid(
                "quadrature",
                format!(
                    "the integrand is {v} at x = {x:e} (integrating over [{:e}, {:e}])",
                    self.a, self.b
                ),
            ));
        }
        if v.abs() > self.largest.1.abs() {
            self.largest = (x, v);
        }
        Ok(v)
    }

    fn overflow(&self) -> Error {
        Error::invalid(
            "quadrature",
            format!(
                "the integral over [{:e}, {:e}] overflows: the integrand reaches {:e} at x = {:e}",
                self.a, self.b, self.largest.1, self.largest.0
            ),
        )
    }

    fn no_convergence(&self, error: f64, target: f64) -> Error {
        Error::NoConvergence {
            what: format!("adaptive quadrature over [{:e}, {:e}]", self.a, self.b),
            reason: format!(
                "the error estimate {error:e} is still above the tolerance {target:e} after {} integrand \
                 evaluations (a non-integrable singularity or noise in the integrand; its largest value \
                 is {:e} at x = {:e})",
                self.evaluations, self.largest.1, self.largest.0
            ),
        }
    }
}

/// A Simpson panel [x₀, x₄] with f at x₀ … x₄ (ends, quarter points, midpoint).
#[derive(Debug, Clone, Copy)]
struct SimpsonPanel {
    x: [f64; 2],
    f: [f64; 5],
}

impl SimpsonPanel {
    /// The panel on `x` from f at its ends and midpoint, evaluating the quarter points.
    fn new(ev: &mut Evaluator<'_>, x: [f64; 2], f3: [f64; 3]) -> Result<Self> {
        let m = 0.5 * (x[0] + x[1]);
        let fl = ev.at(0.5 * (x[0] + m))?;
        let fr = ev.at(0.5 * (m + x[1]))?;
        Ok(SimpsonPanel {
            x,
            f: [f3[0], fl, f3[1], fr, f3[2]],
        })
    }

    /// (S₁ on the whole panel, S₂ = left + right half).
    fn rules(&self) -> (f64, f64) {
        let [f0, f1, f2, f3, f4] = self.f;
        let h = self.x[1] - self.x[0];
        let whole = h / 6.0 * (f0 + 4.0 * f2 + f4);
        let halves = h / 12.0 * (f0 + 4.0 * f1 + 2.0 * f2 + 4.0 * f3 + f4);
        (whole, halves)
    }

    fn estimate(&self) -> f64 {
        let (s1, s2) = self.rules();
        s2 + (s2 - s1) / 15.0
    }

    fn error(&self) -> f64 {
        let (s1, s2) = self.rules();
        (s2 - s1).abs() / 15.0
    }

    /// The two halves, or `None` when the panel is as narrow as floating point allows.
    fn split(&self, ev: &mut Evaluator<'_>) -> Result<Option<[SimpsonPanel; 2]>> {
        let [x0, x4] = self.x;
        let m = 0.5 * (x0 + x4);
        let (q1, q3) = (0.5 * (x0 + m), 0.5 * (m + x4));
        let inside = |lo: f64, v: f64, hi: f64| (lo < v && v < hi) || (hi < v && v < lo);
        if !(inside(x0, q1, m) && inside(m, q3, x4)) {
            return Ok(None);
        }
        let [f0, f1, f2, f3, f4] = self.f;
        Ok(Some([
            SimpsonPanel::new(ev, [x0, m], [f0, f1, f2])?,
            SimpsonPanel::new(ev, [m, x4], [f2, f3, f4])?,
        ]))
    }
}

/// A panel ordered by its error estimate (the heap's largest first).
struct ByError(f64, SimpsonPanel);

impl PartialEq for ByError {
    fn eq(&self, other: &Self) -> bool {
        self.0.total_cmp(&other.0).is_eq()
    }
}
impl Eq for ByError {}
impl PartialOrd for ByError {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for ByError {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::cell::Cell;

    #[test]
    fn trapezoid_is_exact_for_linear_functions() {
        let x = [0.0, 0.5, 2.0, 3.0];
        let y: Vec<f64> = x.iter().map(|v| 2.0 * v + 1.0).collect();
        assert_relative_eq!(trapezoid(&x, &y), 12.0, epsilon = 1e-14);
    }

    #[test]
    fn simpson_is_exact_for_cubics_with_even_and_odd_interval_counts() {
        for n in [3usize, 4, 5, 6, 11, 12] {
            let dx = 2.0 / (n - 1) as f64;
            let y: Vec<f64> = (0..n).map(|i| (i as f64 * dx).powi(3)).collect();
            assert_relative_eq!(simpson_uniform(dx, &y), 4.0, epsilon = 1e-12);
        }
    }

    #[test]
    fn adaptive_simpson_handles_a_sharp_resonance_peak() {
        // ∫_0^∞ dμ / ((c - mμ²)² + b²μ²) = π / (2 b c): a lightly damped
        // oscillator's |H|² (the integral behind the narrow-band formula).
        let (m, b, c) = (1.0, 0.02, 1.0);
        let exact = std::f64::consts::PI / (2.0 * b * c);
        let v = adaptive_simpson(
            |mu| 1.0 / ((c - m * mu * mu).powi(2) + (b * mu).powi(2)),
            0.0,
            200.0,
            1e-10,
        )
        .unwrap();
        // The tail beyond 200 is ∫ 1/μ⁴ = 1/(3·200³) ≈ 4e-8: tolerance 1e-6.
        assert_relative_eq!(v, exact, max_relative = 1e-6);
    }

    /// ∫₀¹ √x dx = 2/3 (the derivative is singular at 0) and ∫₀^π sin = 2,
    /// reversed limits give the negative.
    #[test]
    fn adaptive_simpson_meets_its_tolerance_on_analytic_integrals() {
        let v = adaptive_simpson(f64::sqrt, 0.0, 1.0, 1e-12).unwrap();
        // Tolerance 1e-11: ten times the requested relative tolerance (the
        // error estimate of the endpoint panel is asymptotic only).
        assert_relative_eq!(v, 2.0 / 3.0, max_relative = 1e-11);
        let v = adaptive_simpson(f64::sin, std::f64::consts::PI, 0.0, 1e-12).unwrap();
        assert_relative_eq!(v, -2.0, max_relative = 1e-11);
        assert_eq!(adaptive_simpson(f64::sin, 1.0, 1.0, 1e-12).unwrap(), 0.0);
    }

    /// A NaN integrand is an error giving the abscissa, after a handful of
    /// evaluations (the old recursion never terminated: a NaN error estimate
    /// never passes the test).
    #[test]
    fn non_finite_integrand_is_an_error_with_the_abscissa() {
        let calls = Cell::new(0usize);
        let e = adaptive_simpson(
            |x| {
                calls.set(calls.get() + 1);
                (0.3 - x).sqrt()
            },
            0.0,
            1.0,
            1e-10,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("the integrand is NaN at x = ") && e.contains("[0e0, 1e0]"),
            "{e}"
        );
        assert!(calls.get() <= 129, "{}", calls.get());
        let e = adaptive_simpson(|x| 1.0 / (x - 0.5), 0.0, 1.0, 1e-10)
            .unwrap_err()
            .to_string();
        assert!(e.contains("the integrand is inf at x = 5e-1"), "{e}");
    }

    /// 1e308 over a width of 10 overflows: an error naming the value, not ∞.
    #[test]
    fn overflowing_integral_is_an_error() {
        let e = adaptive_simpson(|_| 1e308, 0.0, 10.0, 1e-10)
            .unwrap_err()
            .to_string();
        assert!(e.contains("overflows") && e.contains("1e308"), "{e}");
    }

    /// Non-integrable (1/|x − x₀|) and noisy integrands stop at the budget
    /// with an error; the count of evaluations never exceeds it.
    #[test]
    fn evaluations_are_bounded() {
        for (name, f) in [
            (
                "pole",
                &(|x: f64| 1.0 / (x - 0.25 * std::f64::consts::PI).abs()) as &dyn Fn(f64) -> f64,
            ),
            // Deterministic noise of relative size 1e-6: a tolerance of 1e-12 is unreachable.
            ("noise", &|x: f64| 1.0 + 1e-6 * (1.234_567_8e9 * x).sin()),
        ] {
            let calls = Cell::new(0usize);
            let tol = AdaptiveTolerance {
                max_evaluations: 20_000,
                ..AdaptiveTolerance::relative(1e-12)
            };
            let r = adaptive_simpson_with(
                |x| {
                    calls.set(calls.get() + 1);
                    f(x)
                },
                0.0,
                1.0,
                &tol,
            );
            // The pole is either met exactly (bisection reaches its floating-point
            // value) or the panels beside it become too narrow to halve: an error both ways.
            let e = r.unwrap_err().to_string();
            let stopped = e.contains("did not converge") && e.contains("evaluations");
            assert!(
                stopped || (name == "pole" && e.contains("the integrand is inf")),
                "{name}: {e}"
            );
            assert!(calls.get() <= 20_000, "{name}: {}", calls.get());
        }
    }

    #[test]
    fn bad_limits_and_tolerances_are_errors() {
        assert!(adaptive_simpson(f64::sin, 0.0, f64::INFINITY, 1e-8).is_err());
        assert!(adaptive_simpson(f64::sin, f64::NAN, 1.0, 1e-8).is_err());
        assert!(adaptive_simpson(f64::sin, 0.0, 1.0, f64::NAN).is_err());
        assert!(adaptive_simpson(f64::sin, 0.0, 1.0, -1.0).is_err());
    }
}
