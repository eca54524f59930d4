//! Linear mooring springs of the horizontal plane, for the soft-mooring
//! set-ups of Wichers (1988) ch. 2 and 4 (model tests on linear springs,
//! c11 = 13.6 or 19.3 tf/m, §2.4 / §4.2) and for any linearised mooring.
//!
//! A spring holds G to a reference position and heading in earth axes:
//! the restoring load in earth axes is F = −K Δ with
//! Δ = [x(1) − x₀(1), x(2) − x₀(2), x6 − x6₀] and K a symmetric 3×3
//! matrix (N/m, N/rad, N·m/m, N·m/rad) — diagonal for uncoupled springs.
//! The body-axis load is X_{1,2} = Tᵀ(x6) F_{1,2}, X6 = F6 (T the rotation
//! of eq. 3.2.3); the strain energy ½ Δᵀ K Δ is conserved with the motion.
//!
//! On a 6-DOF pose x6 is the yaw Euler angle ψ; the spring holds no heave,
//! roll or pitch. Its moment is then M = −(∂E/∂ψ) g with
//! g = ∂ψ/∂θ = [tan θ cos ψ, tan θ sin ψ, 1] (the earth-axes rotation rate
//! that turns ψ: ψ̇ = gᵀω for z-y-x Euler angles), which is (0, 0, F6) on
//! an even keel.

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra.

use moorsim_core::error::{Error, Result};

use super::{ElementLoad, MooringElement, Pose, Stiffness6};

/// A linear spring on G (earth-axes stiffness about a reference state).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearSpring {
    /// Reference position of G in earth axes, m.
    pub reference_position_m: [f64; 2],
    /// Reference heading x6₀, rad.
    pub reference_heading_rad: f64,
    /// K, symmetric, rows/columns (x(1), x(2), x6).
    pub stiffness: [[f64; 3]; 3],
}

impl LinearSpring {
    /// A diagonal spring: k11 (N/m), k22 (N/m), k66 (N·m/rad).
    pub fn diagonal(reference_position_m: [f64; 2], reference_heading_rad: f64, k: [f64; 3]) -> LinearSpring {
        LinearSpring {
            reference_position_m,
            reference_heading_rad,
            stiffness: [[k[0], 0.0, 0.0], [0.0, k[1], 0.0], [0.0, 0.0, k[2]]],
        }
    }

    /// Checks: finite, symmetric (to 1e-9 of the largest entry), and
    /// positive semi-definite (a spring that pushes the ship away from its
    /// reference is not a mooring).
    pub fn validate(&self, name: &str) -> Result<()> {
        let k = &self.stiffness;
        let scale = k.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        if k.iter().flatten().any(|v| !v.is_finite()) || !scale.is_finite() {
            return Err(Error::invalid(
                name,
                "the stiffness matrix has a non-finite entry",
            ));
        }
        for i in 0..3 {
            for j in 0..i {
                if (k[i][j] - k[j][i]).abs() > 1e-9 * scale {
                    return Err(Error::invalid(
                        name,
                        format!(
                            "the stiffness matrix must be symmetric: K[{i}][{j}] = {} but K[{j}][{i}] = {}",
                            k[i][j], k[j][i]
                        ),
                    ));
                }
            }
        }
        if k[0][0] < 0.0 || k[1][1] < 0.0 || k[2][2] < 0.0 {
            return Err(Error::invalid(
                name,
                "diagonal stiffnesses must be >= 0 (a negative spring pushes the ship away)",
            ));
        }
        // Positive semi-definite: every principal minor ≥ 0 (the leading
        // minors alone do not decide it when one vanishes), to round-off.
        let tol = 1e-12;
        let minor2 = |i: usize, j: usize| k[i][i] * k[j][j] - k[i][j] * k[j][i];
        let minors_ok = [(0, 1), (0, 2), (1, 2)]
            .iter()
            .all(|&(i, j)| minor2(i, j) >= -tol * scale * scale)
            && moorsim_core::linalg::det3(k) >= -tol * scale * scale * scale;
        if !minors_ok {
            return Err(Error::invalid(
                name,
                "the stiffness matrix is not positive semi-definite",
            ));
        }
        Ok(())
    }

    fn displacement(&self, x: f64, y: f64, psi: f64) -> [f64; 3] {
        [
            x - self.reference_position_m[0],
            y - self.reference_position_m[1],
            psi - self.reference_heading_rad,
        ]
    }

    /// Restoring load in earth axes [F(1), F(2), F6].
    pub fn earth_load(&self, x: f64, y: f64, psi: f64) -> [f64; 3] {
        let d = self.displacement(x, y, psi);
        let k = &self.stiffness;
        let mut f = [0.0; 3];
        for i in 0..3 {
            f[i] = -(k[i][0] * d[0] + k[i][1] * d[1] + k[i][2] * d[2]);
        }
        f
    }

    /// Restoring load in body axes [X1, X2, X6 about G].
    pub fn body_load(&self, x: f64, y: f64, psi: f64) -> [f64; 3] {
        let f = self.earth_load(x, y, psi);
        let (s, c) = psi.sin_cos();
        [c * f[0] + s * f[1], -s * f[0] + c * f[1], f[2]]
    }

    /// Strain energy ½ Δᵀ K Δ, J.
    pub fn energy(&self, x: f64, y: f64, psi: f64) -> f64 {
        let d = self.displacement(x, y, psi);
        let f = self.earth_load(x, y, psi);
        -0.5 * (d[0] * f[0] + d[1] * f[1] + d[2] * f[2])
    }

    /// Linearised stiffness in body-axis perturbations (δx1, δx2, δx6),
    /// `C[k][j]` = −∂X_k/∂η_j, the same convention as
    /// [`super::hawser::Hawser::stiffness`]: with δx(earth) = T δη and
    /// X = Tᵀ F, C = Tᵀ K T (blocks) plus the rotation of the body axes,
    /// −∂(TᵀF)/∂x6 = (−X2, X1) in column 6.
    pub fn stiffness_body(&self, x: f64, y: f64, psi: f64) -> [[f64; 3]; 3] {
        let (s, c) = psi.sin_cos();
        // Rotation blocks: earth from body T, and Tᵀ.
        let t = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
        let k = &self.stiffness;
        let mut kt = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                kt[i][j] = (0..3).map(|m| k[i][m] * t[m][j]).sum();
            }
        }
        let mut out = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                out[i][j] = (0..3).map(|m| t[m][i] * kt[m][j]).sum();
            }
        }
        let load = self.body_load(x, y, psi);
        out[0][2] -= load[1];
        out[1][2] += load[0];
        out
    }
}

/// The spring as a mooring element on a 6-DOF pose (module documentation).
impl MooringElement for LinearSpring {
    fn load(&self, pose: &Pose) -> Result<ElementLoad> {
        let [x, y, _] = pose.position_m;
        let f = self.earth_load(x, y, pose.heading_rad());
        let g = yaw_gradient(pose);
        Ok(ElementLoad {
            wrench: [f[0], f[1], 0.0, f[2] * g[0], f[2] * g[1], f[2] * g[2]],
            tension_n: f[0].hypot(f[1]),
        })
    }

    fn stiffness(&self, pose: &Pose) -> Result<Stiffness6> {
        let [x, y, _] = pose.position_m;
        let s = -self.earth_load(x, y, pose.heading_rad())[2];
        let k = &self.stiffness;
        let g = yaw_gradient(pose);
        let [_, pitch, yaw] = pose.rotation_rad;
        let (sp, cp) = yaw.sin_cos();
        let (tt, c2) = (pitch.tan(), pitch.cos().powi(2));
        // ∂g/∂θ_m = ∂g/∂pitch · (pitch rate)_m + ∂g/∂ψ · g_m.
        let dg_pitch = [cp / c2, sp / c2, 0.0];
        let dg_yaw = [-tt * sp, tt * cp, 0.0];
        let rate_pitch = [-sp, cp, 0.0];
        let mut out = [[0.0; 6]; 6];
        for i in 0..2 {
            for j in 0..2 {
                out[i][j] = k[i][j];
            }
            for m in 0..3 {
                out[i][3 + m] = k[i][2] * g[m];
                out[3 + m][i] = k[2][i] * g[m];
            }
        }
        for l in 0..3 {
            for m in 0..3 {
                out[3 + l][3 + m] =
                    k[2][2] * g[l] * g[m] + s * (dg_pitch[l] * rate_pitch[m] + dg_yaw[l] * g[m]);
            }
        }
        Ok(out)
    }

    fn energy(&self, pose: &Pose) -> Result<f64> {
        let [x, y, _] = pose.position_m;
        Ok(LinearSpring::energy(self, x, y, pose.heading_rad()))
    }

    /// G at the reference position displaced by K⁻¹ F (translation block).
    fn holding_position(&self, _heading_rad: f64, force_n: [f64; 2]) -> Option<[f64; 2]> {
        let k = &self.stiffness;
        let d = moorsim_core::linalg::solve(&[[k[0][0], k[0][1]], [k[1][0], k[1][1]]], &force_n)
            .unwrap_or([0.0, 0.0]);
        Some([
            self.reference_position_m[0] + d[0],
            self.reference_position_m[1] + d[1],
        ])
    }
}

/// g = ∂ψ/∂θ = [tan θ cos ψ, tan θ sin ψ, 1].
fn yaw_gradient(pose: &Pose) -> [f64; 3] {
    let [_, pitch, yaw] = pose.rotation_rad;
    let t = pitch.tan();
    [t * yaw.cos(), t * yaw.sin(), 1.0]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn coupled() -> LinearSpring {
        LinearSpring {
            reference_position_m: [10.0, -5.0],
            reference_heading_rad: 0.2,
            stiffness: [
                [2.0e5, 3.0e4, 1.0e6],
                [3.0e4, 1.5e5, -2.0e6],
                [1.0e6, -2.0e6, 8.0e9],
            ],
        }
    }

    /// The body stiffness is −∂X/∂η by central differences in body-axis
    /// perturbations (the same check as the hawser's).
    #[test]
    fn body_stiffness_matches_finite_differences() {
        let k = coupled();
        k.validate("spring").unwrap();
        let (x, y, psi) = (14.0, -3.0, 0.5);
        let c = k.stiffness_body(x, y, psi);
        let d = 1e-5;
        for j in 0..3 {
            let mut eta = [0.0; 3];
            eta[j] = d;
            let shift = |sgn: f64| {
                let (s, co) = psi.sin_cos();
                let (dx, dy) = (co * eta[0] - s * eta[1], s * eta[0] + co * eta[1]);
                k.body_load(x + sgn * dx, y + sgn * dy, psi + sgn * eta[2])
            };
            let (p, m) = (shift(1.0), shift(-1.0));
            for i in 0..3 {
                let fd = -(p[i] - m[i]) / (2.0 * d);
                assert!(
                    (fd - c[i][j]).abs() < 1e-6 * fd.abs().max(1e5),
                    "{i}{j}: {fd} vs {}",
                    c[i][j]
                );
            }
        }
    }

    /// A diagonal spring at the reference heading acts along the body axes
    /// with the given stiffnesses; the energy is ½ k Δ².
    #[test]
    fn diagonal_spring_restores_and_stores_energy() {
        let k = LinearSpring::diagonal([0.0, 0.0], 0.0, [13.6 * 9806.65, 5.0e4, 0.0]);
        k.validate("spring").unwrap();
        let f = k.body_load(-2.0, 0.0, 0.0);
        assert!((f[0] - 2.0 * 13.6 * 9806.65).abs() < 1e-9);
        assert!((k.energy(-2.0, 1.0, 0.0) - 0.5 * (13.6 * 9806.65 * 4.0 + 5.0e4)).abs() < 1e-6);
    }

    #[test]
    fn asymmetric_or_negative_stiffness_is_rejected() {
        let mut k = coupled();
        k.stiffness[0][1] = 1.0;
        assert!(
            k.validate("mooring.spring[0]")
                .unwrap_err()
                .to_string()
                .contains("symmetric")
        );
        let n = LinearSpring::diagonal([0.0, 0.0], 0.0, [-1.0, 1.0, 1.0]);
        assert!(
            n.validate("mooring.spring[0]")
                .unwrap_err()
                .to_string()
                .contains(">= 0")
        );
        // Indefinite with vanishing leading minors (eigenvalues 0, 3, −1):
        // only the (x(2), x6) principal minor shows it.
        let mut hidden = LinearSpring::diagonal([0.0, 0.0], 0.0, [0.0, 1.0, 1.0]);
        hidden.stiffness[1][2] = 2.0;
        hidden.stiffness[2][1] = 2.0;
        assert!(
            hidden
                .validate("s")
                .unwrap_err()
                .to_string()
                .contains("semi-definite")
        );
        let mut indefinite = LinearSpring::diagonal([0.0, 0.0], 0.0, [1.0, 1.0, 1.0]);
        indefinite.stiffness[0][1] = 2.0;
        indefinite.stiffness[1][0] = 2.0;
        assert!(
            indefinite
                .validate("s")
                .unwrap_err()
                .to_string()
                .contains("semi-definite")
        );
    }
}
