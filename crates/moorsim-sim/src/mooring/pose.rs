//! The pose of a rigid body: the position of its reference point G in earth
//! axes and its orientation as roll φ, pitch θ, yaw ψ (z-y-x Euler angles,
//! R = R_z(ψ) R_y(θ) R_x(φ), body → earth).

/// Position of G (earth axes, m) and orientation (roll, pitch, yaw; rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// G in earth axes, m.
    pub position_m: [f64; 3],
    /// Roll φ, pitch θ, yaw ψ, rad.
    pub rotation_rad: [f64; 3],
}

impl Pose {
    /// A horizontal-plane pose: G at (x, y, 0), heading ψ.
    pub fn planar(x_m: f64, y_m: f64, heading_rad: f64) -> Pose {
        Pose {
            position_m: [x_m, y_m, 0.0],
            rotation_rad: [0.0, 0.0, heading_rad],
        }
    }

    /// The heading ψ (yaw), rad.
    pub fn heading_rad(&self) -> f64 {
        self.rotation_rad[2]
    }

    /// R (body → earth).
    pub fn rotation_matrix(&self) -> [[f64; 3]; 3] {
        let (sf, cf) = self.rotation_rad[0].sin_cos();
        let (st, ct) = self.rotation_rad[1].sin_cos();
        let (sp, cp) = self.rotation_rad[2].sin_cos();
        [
            [cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf],
            [sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf],
            [-st, ct * sf, ct * cf],
        ]
    }

    /// A body point (from G, body axes) turned into earth axes, from G.
    pub fn arm(&self, body_m: [f64; 3]) -> [f64; 3] {
        moorsim_core::linalg::matvec(&self.rotation_matrix(), &body_m)
    }

    /// A body point (from G, body axes) in earth axes.
    pub fn point(&self, body_m: [f64; 3]) -> [f64; 3] {
        let r = self.arm(body_m);
        [
            self.position_m[0] + r[0],
            self.position_m[1] + r[1],
            self.position_m[2] + r[2],
        ]
    }

    /// The pose after the rigid-body perturbation u = [δx; δθ] (δθ a
    /// rotation vector in earth axes about G): R' = exp([δθ×]) R.
    pub fn perturbed(&self, u: [f64; 6]) -> Pose {
        let th = [u[3], u[4], u[5]];
        let a = (th[0] * th[0] + th[1] * th[1] + th[2] * th[2]).sqrt();
        let k = moorsim_core::linalg::skew(th);
        let kk = moorsim_core::linalg::matmul(&k, &k);
        // Rodrigues: exp(K) = I + sin a/a K + (1 − cos a)/a² K².
        let (s1, s2) = if a > 1e-8 {
            (a.sin() / a, (1.0 - a.cos()) / (a * a))
        } else {
            (1.0 - a * a / 6.0, 0.5 - a * a / 24.0)
        };
        let mut e = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                e[i][j] = f64::from(u8::from(i == j)) + s1 * k[i][j] + s2 * kk[i][j];
            }
        }
        let r = moorsim_core::linalg::matmul(&e, &self.rotation_matrix());
        let pitch = (-r[2][0]).clamp(-1.0, 1.0).asin();
        let roll = r[2][1].atan2(r[2][2]);
        let mut yaw = r[1][0].atan2(r[0][0]);
        // Keep the yaw continuous with the unperturbed one.
        let two_pi = 2.0 * std::f64::consts::PI;
        yaw += two_pi * ((self.rotation_rad[2] - yaw) / two_pi).round();
        Pose {
            position_m: [
                self.position_m[0] + u[0],
                self.position_m[1] + u[1],
                self.position_m[2] + u[2],
            ],
            rotation_rad: [roll, pitch, yaw],
        }
    }
}
