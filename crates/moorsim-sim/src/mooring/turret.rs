//! A turret mooring: catenary lines whose fairleads sit on a turret that
//! turns freely in the hull, so the ship weathervanes about the turret
//! centre C (internal or external turret, no bearing friction).
//!
//! The turret keeps its heading in earth axes: each fairlead is at
//! C + f_i with f_i fixed in earth axes, C = G + R c the turret centre. The
//! bearing passes the lines' resultant to the hull at C and carries their
//! moments about C itself (the turret radius is small against the lever
//! arms of the hull), so the turret is a point load at C:
//! F = Σ F_i(C + f_i), M = (R c) × F, K_p = Σ K_p,i, and the 6×6 stiffness
//! follows from [`super::point_stiffness`]; the energy Σ E_i(C + f_i) has
//! exactly these forces as its gradient.

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra.

use moorsim_core::error::Result;

use super::{ElementLoad, MooringElement, MooringLine, Pose, Stiffness6, point_stiffness, point_wrench};

/// Lines on a freely weathervaning turret.
#[derive(Debug, Clone, PartialEq)]
pub struct Turret {
    /// Turret centre C from G, body axes, m.
    pub centre_body_m: [f64; 3],
    /// The lines; each `fairlead_body_m` is its fairlead from C in earth
    /// axes (the turret does not turn with the ship).
    pub lines: Vec<MooringLine>,
}

impl Turret {
    /// The lines' force at C, earth axes, and K_p = −∂F/∂C.
    pub fn force_and_stiffness(&self, pose: &Pose) -> Result<([f64; 3], [[f64; 3]; 3], f64)> {
        let c = pose.point(self.centre_body_m);
        let mut f = [0.0; 3];
        let mut k = [[0.0; 3]; 3];
        let mut tmax: f64 = 0.0;
        for l in &self.lines {
            let st = l.state(&Pose {
                position_m: c,
                rotation_rad: [0.0; 3],
            })?;
            let kp = MooringLine::point_stiffness(&st);
            for i in 0..3 {
                f[i] += st.force_n[i];
                for j in 0..3 {
                    k[i][j] += kp[i][j];
                }
            }
            tmax = tmax.max(st.solution.fairlead_tension_n());
        }
        Ok((f, k, tmax))
    }
}

impl MooringElement for Turret {
    /// The tension is that of the most loaded line.
    fn load(&self, pose: &Pose) -> Result<ElementLoad> {
        let (f, _, tmax) = self.force_and_stiffness(pose)?;
        Ok(ElementLoad {
            wrench: point_wrench(f, pose.arm(self.centre_body_m)),
            tension_n: tmax,
        })
    }

    fn stiffness(&self, pose: &Pose) -> Result<Stiffness6> {
        let (f, k, _) = self.force_and_stiffness(pose)?;
        Ok(point_stiffness(&k, f, pose.arm(self.centre_body_m)))
    }

    fn energy(&self, pose: &Pose) -> Result<f64> {
        let c = Pose {
            position_m: pose.point(self.centre_body_m),
            rotation_rad: [0.0; 3],
        };
        self.lines.iter().map(|l| l.energy(&c)).sum()
    }

    fn connection_point_body_m(&self) -> Option<[f64; 3]> {
        Some(self.centre_body_m)
    }

    fn holding_position(&self, heading_rad: f64, force_n: [f64; 2]) -> Option<[f64; 2]> {
        let n = self.lines.len().max(1) as f64;
        let start = self.lines.iter().fold([0.0, 0.0], |a, l| {
            [a[0] + l.anchor_m[0] / n, a[1] + l.anchor_m[1] / n]
        });
        super::hold_by_newton(self, heading_rad, force_n, start, self.centre_body_m)
    }
}
