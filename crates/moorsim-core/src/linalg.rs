//! Small dense linear algebra on fixed-size arrays (3×3 and 6×6), real or
//! complex: the one copy the model crates share.
//!
//! * [`solve`] — Gaussian elimination with partial pivoting for A x = b,
//!   `None` when A is singular (a zero pivot) or the result is not finite;
//! * [`det3`], [`inv3`] — determinant and inverse (adjugate / det) of 3×3;
//! * [`skew`] — the cross-product matrix [r×] (so [r×] v = r × v);
//! * [`matmul`], [`transpose`] — products and transposes of fixed arrays.
//!
//! Larger or structured problems (eigenvalues, big systems) use `faer`.

#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)] // index loops mirror the matrix algebra; `!(a > b)` also rejects NaN.

use num_complex::Complex64;
use std::ops::{Add, Div, Mul, Sub};

/// A field element the elimination works on: `f64` or `Complex64`.
pub trait Scalar:
    Copy + PartialEq + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// The additive identity.
    const ZERO: Self;
    /// |x|, the pivot size.
    fn modulus(self) -> f64;
    /// True when finite.
    fn finite(self) -> bool;
}

impl Scalar for f64 {
    const ZERO: f64 = 0.0;
    fn modulus(self) -> f64 {
        self.abs()
    }
    fn finite(self) -> bool {
        self.is_finite()
    }
}

impl Scalar for Complex64 {
    const ZERO: Complex64 = Complex64::new(0.0, 0.0);
    fn modulus(self) -> f64 {
        self.norm()
    }
    fn finite(self) -> bool {
        self.is_finite()
    }
}

/// Solve A x = b (N×N) by Gaussian elimination with partial pivoting;
/// `None` when a pivot vanishes or the solution is not finite.
pub fn solve<T: Scalar, const N: usize>(a: &[[T; N]; N], b: &[T; N]) -> Option<[T; N]> {
    let mut m = *a;
    let mut x = *b;
    for c in 0..N {
        let p = (c..N).max_by(|&i, &j| m[i][c].modulus().total_cmp(&m[j][c].modulus()))?;
        if !(m[p][c].modulus() > 0.0) {
            return None;
        }
        m.swap(c, p);
        x.swap(c, p);
        for r in c + 1..N {
            let f = m[r][c] / m[c][c];
            if f == T::ZERO {
                continue;
            }
            for k in c..N {
                let v = m[c][k];
                m[r][k] = m[r][k] - f * v;
            }
            let v = x[c];
            x[r] = x[r] - f * v;
        }
    }
    for c in (0..N).rev() {
        let mut s = x[c];
        for k in c + 1..N {
            s = s - m[c][k] * x[k];
        }
        x[c] = s / m[c][c];
    }
    x.iter().all(|v| v.finite()).then_some(x)
}

/// Determinant of a 3×3 matrix.
pub fn det3(a: &[[f64; 3]; 3]) -> f64 {
    a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
}

/// Inverse of a 3×3 matrix (adjugate over the determinant); `None` when
/// singular.
pub fn inv3(a: &[[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let d = det3(a);
    if !(d.abs() > 0.0) || !d.is_finite() {
        return None;
    }
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let (i1, i2) = ((j + 1) % 3, (j + 2) % 3);
            let (j1, j2) = ((i + 1) % 3, (i + 2) % 3);
            r[i][j] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) / d;
        }
    }
    Some(r)
}

/// The cross-product matrix [r×]: [r×] v = r × v.
pub fn skew(r: [f64; 3]) -> [[f64; 3]; 3] {
    [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]]
}

/// The product A B of an N×K and a K×M matrix.
pub fn matmul<const N: usize, const K: usize, const M: usize>(
    a: &[[f64; K]; N],
    b: &[[f64; M]; K],
) -> [[f64; M]; N] {
    let mut c = [[0.0; M]; N];
    for i in 0..N {
        for k in 0..K {
            let aik = a[i][k];
            for j in 0..M {
                c[i][j] += aik * b[k][j];
            }
        }
    }
    c
}

/// The product A v.
pub fn matvec<const N: usize, const M: usize>(a: &[[f64; M]; N], v: &[f64; M]) -> [f64; N] {
    let mut r = [0.0; N];
    for i in 0..N {
        r[i] = (0..M).map(|j| a[i][j] * v[j]).sum();
    }
    r
}

/// The transpose Aᵀ.
pub fn transpose<const N: usize, const M: usize>(a: &[[f64; M]; N]) -> [[f64; N]; M] {
    let mut t = [[0.0; N]; M];
    for i in 0..N {
        for j in 0..M {
            t[j][i] = a[i][j];
        }
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_real_and_complex_systems_and_rejects_singular_ones() {
        let a = [[4.0, 1.0, 2.0], [1.0, 3.0, 0.5], [2.0, 0.5, 5.0]];
        let x = [1.0, -2.0, 0.5];
        let b = matvec(&a, &x);
        let s = solve(&a, &b).unwrap();
        for k in 0..3 {
            assert!((s[k] - x[k]).abs() < 1e-14);
        }
        assert!(solve(&[[1.0, 2.0], [2.0, 4.0]], &[1.0, 1.0]).is_none());
        let i = Complex64::new(0.0, 1.0);
        let z = [[Complex64::new(1.0, 0.0), i], [i, Complex64::new(2.0, 0.0)]];
        let w = solve(&z, &[Complex64::new(1.0, 0.0), Complex64::new(0.0, 0.0)]).unwrap();
        // Z w = (1, 0): w = (2, −i)/3 (det = 3).
        assert!((w[0] - Complex64::new(2.0 / 3.0, 0.0)).norm() < 1e-15);
        assert!((w[1] - Complex64::new(0.0, -1.0 / 3.0)).norm() < 1e-15);
    }

    #[test]
    fn inverse_determinant_and_cross_product_matrix() {
        let a = [[4.0, 1.0, 2.0], [1.0, 3.0, 0.5], [2.0, 0.5, 5.0]];
        let p = matmul(&a, &inv3(&a).unwrap());
        for i in 0..3 {
            for j in 0..3 {
                assert!((p[i][j] - f64::from(u8::from(i == j))).abs() < 1e-14);
            }
        }
        assert!((det3(&a) - 44.0).abs() < 1e-12);
        let (r, v) = ([1.0, 2.0, 3.0], [-0.5, 4.0, 1.0]);
        let c = matvec(&skew(r), &v);
        assert_eq!(c, [2.0 - 12.0, -1.5 - 1.0, 4.0 + 1.0]);
        assert_eq!(transpose(&skew(r))[0][1], -skew(r)[0][1]);
    }
}
