//! A spread mooring: N catenary lines between fairleads on the body and
//! anchors on the seabed ([`MooringLine`]), with the analyses a designer
//! asks of it (as MoorPy's `System`): the static offset under steady loads,
//! the 6×6 system stiffness K = Σ K_i (each from [`super::point_stiffness`])
//! and its principal directions, and offset curves.
//!
//! **Equilibrium.** With a steady external wrench W_e (earth axes, about G)
//! and a linear body restoring K_b (hydrostatics, about G) acting on the
//! displacement u from the start pose, the offset solves
//! R(u) = Σ W_i(pose) + W_e − K_b u = 0 by Newton, δu = (K + K_b)⁻¹ R, over
//! the degrees of freedom the caller frees (e.g. surge, sway, yaw only).
//!
//! **Principal directions.** The eigenvectors of the symmetric part
//! ½(K + Kᵀ) (the antisymmetric part of the θθ block is the load turning
//! with the body, which does no work in a closed cycle at first order),
//! eigenvalues ascending (faer `self_adjoint_eigen`).

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra.

use moorsim_core::error::{Error, Result};

use super::{ElementLoad, MooringElement, MooringLine, Pose, Stiffness6, Wrench};

/// N lines on one body.
#[derive(Debug, Clone, PartialEq)]
pub struct SpreadMooring {
    /// The lines.
    pub lines: Vec<MooringLine>,
}

/// A static offset.
#[derive(Debug, Clone, PartialEq)]
pub struct Offset {
    /// The equilibrium pose.
    pub pose: Pose,
    /// Largest residual force (N) or moment / 100 m (N·m).
    pub residual: f64,
    /// Fairlead tension of each line, N.
    pub line_tensions_n: Vec<f64>,
    /// Newton iterations.
    pub iterations: usize,
}

impl MooringElement for SpreadMooring {
    /// The tension is the largest fairlead tension.
    fn load(&self, pose: &Pose) -> Result<ElementLoad> {
        let mut w = [0.0; 6];
        let mut t: f64 = 0.0;
        for l in &self.lines {
            let e = l.load(pose)?;
            for k in 0..6 {
                w[k] += e.wrench[k];
            }
            t = t.max(e.tension_n);
        }
        Ok(ElementLoad {
            wrench: w,
            tension_n: t,
        })
    }

    fn stiffness(&self, pose: &Pose) -> Result<Stiffness6> {
        let mut k = [[0.0; 6]; 6];
        for l in &self.lines {
            let s = l.stiffness(pose)?;
            for i in 0..6 {
                for j in 0..6 {
                    k[i][j] += s[i][j];
                }
            }
        }
        Ok(k)
    }

    fn energy(&self, pose: &Pose) -> Result<f64> {
        self.lines.iter().map(|l| l.energy(pose)).sum()
    }
}

impl SpreadMooring {
    /// The static offset from `start` under the steady wrench `external`
    /// with the body restoring `body_stiffness`, moving only the `free`
    /// degrees of freedom.
    pub fn equilibrium(
        &self,
        start: &Pose,
        external: &Wrench,
        body_stiffness: &Stiffness6,
        free: [bool; 6],
    ) -> Result<Offset> {
        let mut pose = *start;
        let mut u = [0.0; 6];
        let scale = external.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for it in 0..100 {
            let w = self.load(&pose)?.wrench;
            let mut r = [0.0; 6];
            for i in 0..6 {
                let kb: f64 = (0..6).map(|j| body_stiffness[i][j] * u[j]).sum();
                r[i] = if free[i] { w[i] + external[i] - kb } else { 0.0 };
            }
            let res = (0..6)
                .map(|i| if i < 3 { r[i].abs() } else { r[i].abs() / 100.0 })
                .fold(0.0, f64::max);
            if res < 1e-9 * scale {
                return Ok(Offset {
                    pose,
                    residual: res,
                    line_tensions_n: self.tensions(&pose)?,
                    iterations: it,
                });
            }
            let k = self.stiffness(&pose)?;
            let mut a = [[0.0; 6]; 6];
            for i in 0..6 {
                for j in 0..6 {
                    a[i][j] = if free[i] && free[j] {
                        k[i][j] + body_stiffness[i][j]
                    } else {
                        f64::from(u8::from(i == j))
                    };
                }
            }
            let d = moorsim_core::linalg::solve(&a, &r).ok_or_else(|| {
                Error::invalid(
                    "mooring",
                    "the spread mooring has no stiffness in a free degree of freedom (add lines or body restoring, or fix that degree of freedom)",
                )
            })?;
            for k in 0..6 {
                u[k] += d[k];
            }
            pose = pose.perturbed(d);
        }
        Err(Error::NoConvergence {
            what: "spread mooring equilibrium".into(),
            reason: "Newton did not converge in 100 iterations (is the load beyond the mooring's capacity?)"
                .into(),
        })
    }

    /// Fairlead tension of each line, N.
    pub fn tensions(&self, pose: &Pose) -> Result<Vec<f64>> {
        self.lines.iter().map(|l| Ok(l.load(pose)?.tension_n)).collect()
    }

    /// Offset curve: for each horizontal offset d of G from `pose` along
    /// the earth direction `direction_rad`, the restoring force −F·e, N.
    pub fn offset_curve(&self, pose: &Pose, direction_rad: f64, offsets_m: &[f64]) -> Result<Vec<[f64; 2]>> {
        let (s, c) = direction_rad.sin_cos();
        offsets_m
            .iter()
            .map(|&d| {
                let p = pose.perturbed([d * c, d * s, 0.0, 0.0, 0.0, 0.0]);
                let w = self.load(&p)?.wrench;
                Ok([d, -(w[0] * c + w[1] * s)])
            })
            .collect()
    }
}

/// Eigenvalues (ascending) and unit eigenvectors of ½(K + Kᵀ).
pub fn principal_stiffness(k: &Stiffness6) -> Result<(Vec<f64>, Vec<[f64; 6]>)> {
    let m = faer::Mat::<f64>::from_fn(6, 6, |i, j| 0.5 * (k[i][j] + k[j][i]));
    let evd = m
        .self_adjoint_eigen(faer::Side::Lower)
        .map_err(|e| Error::invalid("mooring stiffness", format!("eigen-decomposition failed: {e:?}")))?;
    let s = evd.S();
    let u = evd.U();
    let values = (0..6).map(|i| s.column_vector()[i]).collect();
    let vectors = (0..6).map(|j| std::array::from_fn(|i| u[(i, j)])).collect();
    Ok((values, vectors))
}
