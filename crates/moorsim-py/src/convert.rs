//! numpy ↔ Rust arrays (shapes checked, errors name the argument).

use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::prelude::*;

use crate::error::invalid;
use moorsim_hydro::Matrix6;
use num_complex::Complex64;

/// A 1-D float array as a Vec.
pub(crate) fn vec1(a: &PyReadonlyArray1<'_, f64>) -> Vec<f64> {
    a.as_array().iter().copied().collect()
}

/// A (6, 6) array as a row-major 6×6 matrix.
pub(crate) fn matrix6(what: &str, a: &PyReadonlyArray2<'_, f64>) -> PyResult<Matrix6> {
    let v = a.as_array();
    if v.shape() != [6, 6] {
        return Err(invalid(
            what,
            format!("must have shape (6, 6), got {:?}", v.shape()),
        ));
    }
    let mut m = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            m[i][j] = v[[i, j]];
        }
    }
    Ok(m)
}

/// A (n, 6, 6) array as n 6×6 matrices.
pub(crate) fn matrices6(what: &str, a: &PyReadonlyArray3<'_, f64>, n: usize) -> PyResult<Vec<Matrix6>> {
    let v = a.as_array();
    if v.shape() != [n, 6, 6] {
        return Err(invalid(
            what,
            format!("must have shape ({n}, 6, 6), got {:?}", v.shape()),
        ));
    }
    Ok((0..n)
        .map(|k| {
            let mut m = [[0.0; 6]; 6];
            for i in 0..6 {
                for j in 0..6 {
                    m[i][j] = v[[k, i, j]];
                }
            }
            m
        })
        .collect())
}

/// A (n_headings, n_omega, 6) complex array as `[heading][omega][dof]`.
pub(crate) fn complex_table(
    what: &str,
    a: &PyReadonlyArray3<'_, Complex64>,
    nh: usize,
    nw: usize,
) -> PyResult<Vec<Vec<[Complex64; 6]>>> {
    let v = a.as_array();
    if v.shape() != [nh, nw, 6] {
        return Err(invalid(
            what,
            format!("must have shape ({nh}, {nw}, 6), got {:?}", v.shape()),
        ));
    }
    Ok((0..nh)
        .map(|h| (0..nw).map(|w| std::array::from_fn(|d| v[[h, w, d]])).collect())
        .collect())
}

/// A 6×6 matrix as a (6, 6) array.
pub(crate) fn py_matrix6<'py>(py: Python<'py>, m: &Matrix6) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((6, 6), |(i, j)| m[i][j]).into_pyarray(py)
}

/// n 6×6 matrices as a (n, 6, 6) array.
pub(crate) fn py_matrices6<'py>(py: Python<'py>, m: &[Matrix6]) -> Bound<'py, PyArray3<f64>> {
    Array3::from_shape_fn((m.len(), 6, 6), |(k, i, j)| m[k][i][j]).into_pyarray(py)
}

/// `[heading][omega][dof]` complex values as a (n_headings, n_omega, 6) array.
pub(crate) fn py_complex_table<'py>(
    py: Python<'py>,
    t: &[Vec<[Complex64; 6]>],
) -> Bound<'py, PyArray3<Complex64>> {
    let nw = t.first().map_or(0, Vec::len);
    Array3::from_shape_fn((t.len(), nw, 6), |(h, w, d)| t[h][w][d]).into_pyarray(py)
}

/// `[heading][omega][dof]` real values as a (n_headings, n_omega, 6) array.
pub(crate) fn py_real_table<'py>(py: Python<'py>, t: &[Vec<[f64; 6]>]) -> Bound<'py, PyArray3<f64>> {
    let nw = t.first().map_or(0, Vec::len);
    Array3::from_shape_fn((t.len(), nw, 6), |(h, w, d)| t[h][w][d]).into_pyarray(py)
}
