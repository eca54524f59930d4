//! Tabulated functions of one variable and their interpolation.
//!
//! * [`Table1d`]: y(x) on strictly increasing abscissae, linear or monotone
//!   cubic (Fritsch & Carlson 1980, "Monotone piecewise cubic
//!   interpolation", SIAM J. Numer. Anal. 17; the PCHIP slopes of
//!   Fritsch & Butland 1984), with a chosen behaviour outside the table.
//!   Monotone cubic is the choice for physical curves that must not
//!   overshoot, such as a hawser load–elongation curve.
//! * [`PeriodicSpline`]: a C² periodic cubic spline, for functions of a
//!   heading angle.

use crate::error::{Error, Result};

/// How a [`Table1d`] interpolates between its points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    /// Piecewise linear.
    Linear,
    /// Piecewise cubic Hermite with Fritsch–Carlson monotone slopes (PCHIP):
    /// C¹, no overshoot, monotone data stay monotone.
    MonotoneCubic,
}

/// What a [`Table1d`] returns outside its abscissa range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Extrapolation {
    /// The end value is held.
    Clamp,
    /// Zero outside the table.
    Zero,
    /// The end segment's straight line is continued (linear in the end slope).
    Linear,
}

/// A tabulated function y(x) with interpolation.
#[derive(Debug, Clone, PartialEq)]
pub struct Table1d {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Node slopes dy/dx (only for [`Interpolation::MonotoneCubic`]).
    slopes: Vec<f64>,
    interpolation: Interpolation,
    extrapolation: Extrapolation,
}

/// Check abscissae: at least `min_len` points, all finite, strictly increasing.
fn check_abscissae(x: &[f64], y: &[f64], min_len: usize, name: &str) -> Result<()> {
    if x.len() != y.len() {
        return Err(Error::invalid(
            name,
            format!("{} abscissae but {} ordinates", x.len(), y.len()),
        ));
    }
    if x.len() < min_len {
        return Err(Error::invalid(
            name,
            format!("needs at least {min_len} points, got {}", x.len()),
        ));
    }
    if let Some(i) = x.iter().chain(y).position(|v| !v.is_finite()) {
        let (which, k) = if i < x.len() {
            ("abscissa", i)
        } else {
            ("ordinate", i - x.len())
        };
        return Err(Error::invalid(
            name,
            format!("{which} number {} is not a finite number", k + 1),
        ));
    }
    if let Some(i) = x.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::invalid(
            name,
            format!(
                "abscissae must be strictly increasing, but point {} ({}) is not above point {} ({})",
                i + 2,
                x[i + 1],
                i + 1,
                x[i]
            ),
        ));
    }
    Ok(())
}

/// Fritsch–Butland / PCHIP node slopes for monotone cubic interpolation.
fn pchip_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let delta: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    if n == 2 {
        return vec![delta[0]; 2];
    }
    let mut d = vec![0.0; n];
    for i in 1..n - 1 {
        if delta[i - 1] * delta[i] > 0.0 {
            // Weighted harmonic mean (Fritsch & Butland 1984).
            let w1 = 2.0 * h[i] + h[i - 1];
            let w2 = h[i] + 2.0 * h[i - 1];
            d[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
        }
    }
    // One-sided three-point end slopes, limited to keep monotonicity.
    let end_slope = |h0: f64, h1: f64, d0: f64, d1: f64| {
        let s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if s * d0 <= 0.0 {
            0.0
        } else if d0 * d1 <= 0.0 && s.abs() > 3.0 * d0.abs() {
            3.0 * d0
        } else {
            s
        }
    };
    d[0] = end_slope(h[0], h[1], delta[0], delta[1]);
    d[n - 1] = end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
    d
}

/// Index i of the interval [x_i, x_{i+1}] containing `xq` (clamped to the table).
fn interval(x: &[f64], xq: f64) -> usize {
    let n = x.len();
    match x.partition_point(|&v| v <= xq) {
        0 => 0,
        k if k >= n => n - 2,
        k => k - 1,
    }
}

/// Cubic Hermite value and derivative on [x0, x1].
fn hermite(x0: f64, x1: f64, y0: f64, y1: f64, d0: f64, d1: f64, xq: f64) -> (f64, f64) {
    let h = x1 - x0;
    let t = (xq - x0) / h;
    let t2 = t * t;
    let t3 = t2 * t;
    let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
    let h10 = t3 - 2.0 * t2 + t;
    let h01 = -2.0 * t3 + 3.0 * t2;
    let h11 = t3 - t2;
    let value = h00 * y0 + h10 * h * d0 + h01 * y1 + h11 * h * d1;
    let dh00 = (6.0 * t2 - 6.0 * t) / h;
    let dh10 = 3.0 * t2 - 4.0 * t + 1.0;
    let dh01 = (-6.0 * t2 + 6.0 * t) / h;
    let dh11 = 3.0 * t2 - 2.0 * t;
    let slope = dh00 * y0 + dh10 * d0 + dh01 * y1 + dh11 * d1;
    (value, slope)
}

impl Table1d {
    /// A table y(x). `name` is used in error messages (e.g. the key or file
    /// the table came from). Needs at least two points, finite values and
    /// strictly increasing `x`.
    pub fn new(
        x: Vec<f64>,
        y: Vec<f64>,
        interpolation: Interpolation,
        extrapolation: Extrapolation,
        name: &str,
    ) -> Result<Self> {
        check_abscissae(&x, &y, 2, name)?;
        let slopes = match interpolation {
            Interpolation::Linear => Vec::new(),
            Interpolation::MonotoneCubic => pchip_slopes(&x, &y),
        };
        Ok(Table1d {
            x,
            y,
            slopes,
            interpolation,
            extrapolation,
        })
    }

    /// Abscissae.
    pub fn x(&self) -> &[f64] {
        &self.x
    }

    /// Ordinates.
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// (first, last) abscissa.
    pub fn x_range(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }

    /// The interpolation in use.
    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }

    /// A copy with every ordinate multiplied by `factor` (e.g. a unit change).
    pub fn scaled(&self, factor: f64) -> Table1d {
        let mut t = self.clone();
        t.y.iter_mut().for_each(|v| *v *= factor);
        t.slopes.iter_mut().for_each(|v| *v *= factor);
        t
    }

    /// Value and derivative inside the table range (or on the end segment).
    fn inside(&self, xq: f64) -> (f64, f64) {
        let i = interval(&self.x, xq);
        let (x0, x1, y0, y1) = (self.x[i], self.x[i + 1], self.y[i], self.y[i + 1]);
        match self.interpolation {
            Interpolation::Linear => {
                let slope = (y1 - y0) / (x1 - x0);
                (y0 + slope * (xq - x0), slope)
            }
            Interpolation::MonotoneCubic => hermite(x0, x1, y0, y1, self.slopes[i], self.slopes[i + 1], xq),
        }
    }

    /// Value and derivative at `xq`, honouring the extrapolation rule.
    pub fn eval_with_derivative(&self, xq: f64) -> (f64, f64) {
        let (lo, hi) = self.x_range();
        if (lo..=hi).contains(&xq) {
            return self.inside(xq);
        }
        let end = if xq < lo { lo } else { hi };
        match self.extrapolation {
            Extrapolation::Zero => (0.0, 0.0),
            Extrapolation::Clamp => (self.inside(end).0, 0.0),
            Extrapolation::Linear => {
                let (v, s) = self.inside(end);
                (v + s * (xq - end), s)
            }
        }
    }

    /// y(xq).
    pub fn eval(&self, xq: f64) -> f64 {
        self.eval_with_derivative(xq).0
    }

    /// dy/dx at `xq` (zero where the extrapolation is constant).
    pub fn derivative(&self, xq: f64) -> f64 {
        self.eval_with_derivative(xq).1
    }
}

/// A C² periodic cubic spline y(x) with period `period`: y(x + period) = y(x).
///
/// The knots must lie in one period, `x[last] < x[0] + period`; the spline
/// closes from the last knot to `x[0] + period`.
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicSpline {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives at the knots.
    m: Vec<f64>,
    period: f64,
}

impl PeriodicSpline {
    /// Fit the spline through (x, y). Needs at least 3 knots.
    pub fn new(x: Vec<f64>, y: Vec<f64>, period: f64, name: &str) -> Result<Self> {
        if !(period.is_finite() && period > 0.0) {
            return Err(Error::invalid(name, format!("period must be > 0, got {period}")));
        }
        check_abscissae(&x, &y, 3, name)?;
        let n = x.len();
        if x[n - 1] - x[0] >= period {
            return Err(Error::invalid(
                name,
                format!(
                    "knots span {} which is not less than the period {period}; give each angle once",
                    x[n - 1] - x[0]
                ),
            ));
        }
        // Interval widths h_i = x_{i+1} - x_i, with the closing interval.
        let h: Vec<f64> = (0..n)
            .map(|i| {
                if i + 1 < n {
                    x[i + 1] - x[i]
                } else {
                    x[0] + period - x[n - 1]
                }
            })
            .collect();
        let dy: Vec<f64> = (0..n).map(|i| (y[(i + 1) % n] - y[i]) / h[i]).collect();
        // Cyclic tridiagonal system for the second derivatives m_i:
        // h_{i-1} m_{i-1} + 2(h_{i-1}+h_i) m_i + h_i m_{i+1} = 6(dy_i - dy_{i-1}),
        // with i - 1 and i + 1 taken modulo n (the corners are h_{n-1}).
        let sub: Vec<f64> = (0..n).map(|i| h[(i + n - 1) % n]).collect();
        let diag: Vec<f64> = (0..n).map(|i| 2.0 * (h[(i + n - 1) % n] + h[i])).collect();
        let rhs: Vec<f64> = (0..n).map(|i| 6.0 * (dy[i] - dy[(i + n - 1) % n])).collect();
        let m = solve_cyclic_tridiagonal(&sub, &diag, &h, &rhs);
        Ok(PeriodicSpline { x, y, m, period })
    }

    /// The period.
    pub fn period(&self) -> f64 {
        self.period
    }

    fn locate(&self, xq: f64) -> (usize, f64, f64) {
        let n = self.x.len();
        let x0 = self.x[0];
        let mut t = (xq - x0).rem_euclid(self.period) + x0;
        if t >= x0 + self.period {
            t = x0;
        }
        let i = match self.x.partition_point(|&v| v <= t) {
            0 => n - 1,
            k => k - 1,
        };
        let xi = self.x[i];
        let h = if i + 1 < n {
            self.x[i + 1] - xi
        } else {
            x0 + self.period - xi
        };
        (i, t - xi, h)
    }

    /// Value and derivative at `xq` (any real `xq`).
    pub fn eval_with_derivative(&self, xq: f64) -> (f64, f64) {
        let n = self.x.len();
        let (i, s, h) = self.locate(xq);
        let j = (i + 1) % n;
        let (yi, yj, mi, mj) = (self.y[i], self.y[j], self.m[i], self.m[j]);
        let a = (yj - yi) / h - h * (2.0 * mi + mj) / 6.0;
        let value = yi + a * s + mi * s * s / 2.0 + (mj - mi) * s * s * s / (6.0 * h);
        let slope = a + mi * s + (mj - mi) * s * s / (2.0 * h);
        (value, slope)
    }

    /// y(xq).
    pub fn eval(&self, xq: f64) -> f64 {
        self.eval_with_derivative(xq).0
    }

    /// dy/dx at `xq`.
    pub fn derivative(&self, xq: f64) -> f64 {
        self.eval_with_derivative(xq).1
    }
}

/// Gaussian elimination with partial pivoting for the small, well-conditioned
/// (diagonally dominant) spline systems.
/// Solves the cyclic tridiagonal system
/// `sub[i]·x[i−1] + diag[i]·x[i] + sup[i]·x[i+1] = rhs[i]` (indices modulo n,
/// n ≥ 3) by the Sherman–Morrison correction of two Thomas sweeps (Press et
/// al., *Numerical Recipes*, 2nd ed., §2.7, "cyclic tridiagonal systems"):
/// O(n) instead of the O(n³) of a dense solve. The spline's system is strictly
/// diagonally dominant (2(h₋ + h) > h₋ + h), so no pivoting is needed.
fn solve_cyclic_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = rhs.len();
    let alpha = sub[0]; // row 0, column n − 1
    let beta = sup[n - 1]; // row n − 1, column 0
    let gamma = -diag[0];
    let mut d = diag.to_vec();
    d[0] -= gamma;
    d[n - 1] -= alpha * beta / gamma;
    let x = solve_tridiagonal(sub, &d, sup, rhs);
    let mut u = vec![0.0; n];
    u[0] = gamma;
    u[n - 1] = beta;
    let z = solve_tridiagonal(sub, &d, sup, &u);
    let fact = (x[0] + alpha * x[n - 1] / gamma) / (1.0 + z[0] + alpha * z[n - 1] / gamma);
    x.iter().zip(&z).map(|(xi, zi)| xi - fact * zi).collect()
}

/// Thomas algorithm for `sub[i]·x[i−1] + diag[i]·x[i] + sup[i]·x[i+1] = rhs[i]`
/// (sub[0] and sup[n−1] unused).
fn solve_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = rhs.len();
    let mut c = vec![0.0; n];
    let mut x = vec![0.0; n];
    c[0] = sup[0] / diag[0];
    x[0] = rhs[0] / diag[0];
    for i in 1..n {
        let denom = diag[i] - sub[i] * c[i - 1];
        c[i] = if i + 1 < n { sup[i] / denom } else { 0.0 };
        x[i] = (rhs[i] - sub[i] * x[i - 1]) / denom;
    }
    for i in (0..n - 1).rev() {
        x[i] -= c[i] * x[i + 1];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// The O(n) cyclic solve against Gaussian elimination with partial
    /// pivoting on the full n × n matrix (an independent algorithm), for
    /// uneven knots and n from the smallest allowed (3) to a 10° heading grid.
    #[test]
    fn cyclic_tridiagonal_matches_dense_elimination() {
        for n in [3usize, 4, 7, 36] {
            let h: Vec<f64> = (0..n).map(|i| 1.0 + 0.37 * ((i * 7 + 3) % 5) as f64).collect();
            let sub: Vec<f64> = (0..n).map(|i| h[(i + n - 1) % n]).collect();
            let diag: Vec<f64> = (0..n).map(|i| 2.0 * (h[(i + n - 1) % n] + h[i])).collect();
            let rhs: Vec<f64> = (0..n).map(|i| ((i as f64) * 1.3).sin() + 0.2).collect();
            let fast = solve_cyclic_tridiagonal(&sub, &diag, &h, &rhs);
            let mut a = vec![vec![0.0; n]; n];
            for i in 0..n {
                a[i][(i + n - 1) % n] += sub[i];
                a[i][i] += diag[i];
                a[i][(i + 1) % n] += h[i];
            }
            let mut b = rhs.clone();
            for col in 0..n {
                let p = (col..n)
                    .max_by(|&p, &q| a[p][col].abs().total_cmp(&a[q][col].abs()))
                    .unwrap();
                a.swap(col, p);
                b.swap(col, p);
                let pivot_row = a[col].clone();
                for row in col + 1..n {
                    let f = a[row][col] / pivot_row[col];
                    for (t, p) in a[row][col..].iter_mut().zip(&pivot_row[col..]) {
                        *t -= f * p;
                    }
                    b[row] -= f * b[col];
                }
            }
            let mut dense = vec![0.0; n];
            for row in (0..n).rev() {
                let s: f64 = (row + 1..n).map(|k| a[row][k] * dense[k]).sum();
                dense[row] = (b[row] - s) / a[row][row];
            }
            for (f, d) in fast.iter().zip(&dense) {
                // Both are backward stable on a diagonally dominant system
                // with condition number < 3: agreement to ~1e-15 relative.
                assert_relative_eq!(*f, *d, max_relative = 1e-12, epsilon = 1e-14);
            }
        }
    }

    fn table(interp: Interpolation, extrap: Extrapolation) -> Table1d {
        Table1d::new(
            vec![0.0, 1.0, 2.0, 4.0],
            vec![0.0, 1.0, 4.0, 16.0],
            interp,
            extrap,
            "t",
        )
        .unwrap()
    }

    #[test]
    fn linear_interpolates_and_extrapolates() {
        let t = table(Interpolation::Linear, Extrapolation::Linear);
        assert_relative_eq!(t.eval(1.5), 2.5);
        assert_relative_eq!(t.eval(3.0), 10.0);
        assert_relative_eq!(t.eval(5.0), 22.0); // slope 6 on the last segment
        assert_relative_eq!(t.eval(-1.0), -1.0);
        let c = table(Interpolation::Linear, Extrapolation::Clamp);
        assert_relative_eq!(c.eval(9.0), 16.0);
        assert_eq!(c.derivative(9.0), 0.0);
        let z = table(Interpolation::Linear, Extrapolation::Zero);
        assert_eq!(z.eval(-0.1), 0.0);
    }

    #[test]
    fn monotone_cubic_passes_through_nodes_and_does_not_overshoot() {
        // Step-like data: a natural cubic spline overshoots here, PCHIP must not.
        let x = vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
        let y = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
        let t = Table1d::new(
            x.clone(),
            y.clone(),
            Interpolation::MonotoneCubic,
            Extrapolation::Clamp,
            "s",
        )
        .unwrap();
        for (xi, yi) in x.iter().zip(&y) {
            assert_relative_eq!(t.eval(*xi), *yi, epsilon = 1e-14);
        }
        let mut prev = -1.0;
        for k in 0..=500 {
            let v = t.eval(5.0 * k as f64 / 500.0);
            assert!((-1e-14..=1.0 + 1e-14).contains(&v), "overshoot {v}");
            assert!(v >= prev - 1e-14, "not monotone");
            prev = v;
        }
    }

    #[test]
    fn monotone_cubic_reproduces_a_smooth_function_closely() {
        // PCHIP is O(h^3)-accurate on smooth monotone data; with h = 0.1 on
        // x^3 in [1, 2] the error is well below 1e-3.
        let x: Vec<f64> = (0..=10).map(|i| 1.0 + 0.1 * i as f64).collect();
        let y: Vec<f64> = x.iter().map(|v| v * v * v).collect();
        let t = Table1d::new(x, y, Interpolation::MonotoneCubic, Extrapolation::Clamp, "c").unwrap();
        for k in 0..=100 {
            let xq = 1.0 + 0.01 * k as f64;
            assert!((t.eval(xq) - xq.powi(3)).abs() < 1e-3);
            assert!((t.derivative(xq) - 3.0 * xq * xq).abs() < 5e-2);
        }
    }

    #[test]
    fn bad_tables_name_the_problem() {
        let e = Table1d::new(
            vec![0.0, 0.0],
            vec![1.0, 2.0],
            Interpolation::Linear,
            Extrapolation::Clamp,
            "hawser",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("hawser") && e.contains("strictly increasing"), "{e}");
        let e = Table1d::new(
            vec![0.0],
            vec![1.0],
            Interpolation::Linear,
            Extrapolation::Clamp,
            "q",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("at least 2"), "{e}");
        let e = Table1d::new(
            vec![0.0, f64::NAN],
            vec![1.0, 2.0],
            Interpolation::Linear,
            Extrapolation::Clamp,
            "q",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("not a finite"), "{e}");
    }

    #[test]
    fn periodic_spline_is_exact_for_a_trigonometric_function_in_the_limit() {
        // cos on 36 knots of 10 deg: the cubic spline error is O(h^4) ~ 1e-5.
        let period = std::f64::consts::TAU;
        let x: Vec<f64> = (0..36).map(|i| i as f64 * period / 36.0).collect();
        let y: Vec<f64> = x.iter().map(|v| v.cos()).collect();
        let s = PeriodicSpline::new(x, y, period, "cos").unwrap();
        for k in 0..720 {
            let xq = -7.0 + k as f64 * 0.03;
            assert!((s.eval(xq) - xq.cos()).abs() < 2e-5, "at {xq}");
            assert!((s.derivative(xq) + xq.sin()).abs() < 2e-4, "slope at {xq}");
        }
        // Periodicity.
        assert_relative_eq!(s.eval(0.3), s.eval(0.3 + period), epsilon = 1e-12);
    }

    #[test]
    fn periodic_spline_rejects_a_repeated_end_knot() {
        let e = PeriodicSpline::new(
            vec![0.0, 90.0, 180.0, 270.0, 360.0],
            vec![0.0; 5],
            360.0,
            "heading",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("period"), "{e}");
    }
}
