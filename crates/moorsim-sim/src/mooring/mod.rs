//! Mooring elements behind one interface, [`MooringElement`], and the
//! systems built from them.
//!
//! Every element answers the same questions for a body pose (the
//! verbs of MoorPy's `Point`/`Body` and MoorDyn's connections):
//!
//! * [`MooringElement::load`] — the force and the moment about the body's
//!   reference point G, in earth axes (the wrench W = [F; M]), and the
//!   tension at the connection;
//! * [`MooringElement::stiffness`] — K = −∂W/∂u, 6×6, for the rigid-body
//!   perturbation u = [δx; δθ] (δx the translation of G, δθ a small
//!   rotation vector in earth axes about G), analytic;
//! * [`MooringElement::energy`] — the stored energy E, with W = −∂E/∂u for
//!   conservative elements;
//! * [`MooringElement::load_moving`] — the same with the body's velocity,
//!   for the elements with a velocity-dependent load (the turret's bearing
//!   friction); by default the load at rest;
//! * where the ship weathervanes about one point (a fairlead, a turret),
//!   [`MooringElement::connection_point_body_m`].
//!
//! **A point load.** A force F(p) at a point p = G + r of the body (r in
//! earth axes) whose translational stiffness is K_p = −∂F/∂p gives
//! (`δp = δx − [r×] δθ`, M = r × F, δr = δθ × r):
//!
//! `K = [[K_p, −K_p [r×]], [[r×] K_p, −[F×][r×] − [r×] K_p [r×]]]`
//!
//! ([`point_stiffness`]; MoorPy `Body.getStiffnessA` uses the same form).
//! The θθ block is not symmetric: the load itself turns with the body.
//!
//! **Another reference point.** About Q = G + d (d in earth axes, a body
//! point): W_Q = Tᵀ W_G with `T = [[I, [d×]], [0, I]]` (u_G = T u_Q), and
//! because d turns with the body,
//!
//! `K_Q = Tᵀ K_G T + [[0, 0], [0, [F×][d×]]]`
//!
//! ([`stiffness_about`], tested against the direct computation).
//!
//! **The horizontal plane** of the 3-DOF models (surge, sway and yaw in
//! body axes, Wichers 1988 eq. 5.4.1.10): X_{1,2} = Tψᵀ F_{1,2}, X6 = M_z
//! and C = T₃ᵀ K₃ T₃ + [[0, 0, −X2], [0, 0, X1], [0, 0, 0]] with K₃ the
//! (x, y, yaw) rows and columns of K ([`planar_load`], [`planar_stiffness`]).
//!
//! Elements: [`hawser::Hawser`] (a tabulated tension–elongation line to a
//! fixed point), [`linear_spring::LinearSpring`], [`line::MooringLine`]
//! (the multi-segment elastic catenary of [`catenary`]), and the systems
//! [`turret::Turret`] (lines on a freely weathervaning turret) and
//! [`spread`] (N lines on the hull: equilibrium offsets, the system
//! stiffness and its eigen-directions, offset curves), and the two-body
//! [`calm_buoy`] (a tanker on a hawser to a CALM buoy on catenary legs).

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra.

pub mod calm_buoy;
pub mod catenary;
pub mod hawser;
pub mod line;
pub mod linear_spring;
pub mod pose;
pub mod spread;
pub mod tension_statistics;
pub mod turret;

pub use calm_buoy::{CalmBuoy, CalmSystem};
pub use hawser::{Hawser, HawserCurve, HawserState};
pub use line::{LineSegment, LineState, MooringLine};
pub use linear_spring::LinearSpring;
pub use pose::Pose;
pub use spread::{SpreadMooring, principal_stiffness};
pub use tension_statistics::{ElementTensionStatistics, TensionStatistics, element_tension_statistics};
pub use turret::{Turret, TurretFriction};

use moorsim_core::error::Result;
use moorsim_core::linalg::{matmul, skew};

/// Force and moment [Fx, Fy, Fz, Mx, My, Mz] on the body, earth axes, the
/// moment about the body's reference point G; N and N·m.
pub type Wrench = [f64; 6];

/// The body's velocity [ẋ, ẏ, ż, ω_x, ω_y, ω_z]: the velocity of G and the
/// angular velocity, earth axes; m/s and rad/s.
pub type Velocity6 = [f64; 6];

/// A 6×6 stiffness −∂W/∂u (N/m, N/rad, N·m/m, N·m/rad).
pub type Stiffness6 = [[f64; 6]; 6];

/// What an element does to the body at one pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementLoad {
    /// Force and moment about G, earth axes.
    pub wrench: Wrench,
    /// Tension at the connection (fairlead, hawser, turret resultant), N.
    pub tension_n: f64,
}

/// The one interface of every mooring element on one body.
pub trait MooringElement {
    /// Force and moment on the body at `pose`, and the tension.
    fn load(&self, pose: &Pose) -> Result<ElementLoad>;

    /// Force and moment on the body at `pose` moving with `velocity`: the
    /// load at rest plus any velocity-dependent part (a turret's bearing
    /// friction); for every other element the load at rest.
    fn load_moving(&self, pose: &Pose, velocity: &Velocity6) -> Result<ElementLoad> {
        let _ = velocity;
        self.load(pose)
    }

    /// K = −∂W/∂u about G in earth axes (module documentation).
    fn stiffness(&self, pose: &Pose) -> Result<Stiffness6>;

    /// Stored energy, J (strain + the lines' gravitational potential; for
    /// elements with seabed friction the frictionless part only).
    fn energy(&self, pose: &Pose) -> Result<f64>;

    /// The body point (from G, body axes) through which the whole load
    /// acts, if there is one: the ship weathervanes about it.
    fn connection_point_body_m(&self) -> Option<[f64; 3]> {
        None
    }

    /// A start for the static equilibrium: the position of G (earth x, y)
    /// at which this element alone holds the horizontal earth force
    /// `force_n` at heading `heading_rad`, if the element can say.
    fn holding_position(&self, heading_rad: f64, force_n: [f64; 2]) -> Option<[f64; 2]> {
        let _ = (heading_rad, force_n);
        None
    }
}

/// The 6×6 stiffness of a point load (module documentation): K_p the
/// translational stiffness −∂F/∂p at the point, `force_n` the force and
/// `r_m` the point from G, both in earth axes.
pub fn point_stiffness(k_p: &[[f64; 3]; 3], force_n: [f64; 3], r_m: [f64; 3]) -> Stiffness6 {
    let rx = skew(r_m);
    let fx = skew(force_n);
    let kr = matmul(k_p, &rx);
    let rk = matmul(&rx, k_p);
    let rkr = matmul(&rx, &kr);
    let frx = matmul(&fx, &rx);
    let mut k = [[0.0; 6]; 6];
    for i in 0..3 {
        for j in 0..3 {
            k[i][j] = k_p[i][j];
            k[i][j + 3] = -kr[i][j];
            k[i + 3][j] = rk[i][j];
            k[i + 3][j + 3] = -frx[i][j] - rkr[i][j];
        }
    }
    k
}

/// The wrench about G of a force at the point G + r (earth axes).
pub fn point_wrench(force_n: [f64; 3], r_m: [f64; 3]) -> Wrench {
    let m = [
        r_m[1] * force_n[2] - r_m[2] * force_n[1],
        r_m[2] * force_n[0] - r_m[0] * force_n[2],
        r_m[0] * force_n[1] - r_m[1] * force_n[0],
    ];
    [force_n[0], force_n[1], force_n[2], m[0], m[1], m[2]]
}

/// The stiffness about the body point Q = G + d (d in earth axes) from the
/// stiffness `k_g` about G and the wrench: `K_Q = Tᵀ K_G T + [[0,0],[0,[F×][d×]]]`.
pub fn stiffness_about(k_g: &Stiffness6, wrench: &Wrench, d_m: [f64; 3]) -> Stiffness6 {
    let dx = skew(d_m);
    let mut t = [[0.0; 6]; 6];
    for i in 0..6 {
        t[i][i] = 1.0;
    }
    for i in 0..3 {
        for j in 0..3 {
            t[i][j + 3] = dx[i][j];
        }
    }
    let tt = moorsim_core::linalg::transpose(&t);
    let mut k = matmul(&tt, &matmul(k_g, &t));
    let fd = matmul(&skew([wrench[0], wrench[1], wrench[2]]), &dx);
    for i in 0..3 {
        for j in 0..3 {
            k[i + 3][j + 3] += fd[i][j];
        }
    }
    k
}

/// The wrench about Q = G + d: F, M − d × F.
pub fn wrench_about(wrench: &Wrench, d_m: [f64; 3]) -> Wrench {
    let m = point_wrench([wrench[0], wrench[1], wrench[2]], d_m);
    [
        wrench[0],
        wrench[1],
        wrench[2],
        wrench[3] - m[3],
        wrench[4] - m[4],
        wrench[5] - m[5],
    ]
}

/// Body-axis horizontal-plane load [X1, X2, X6] of an earth wrench at heading ψ.
pub fn planar_load(wrench: &Wrench, heading_rad: f64) -> [f64; 3] {
    let (s, c) = heading_rad.sin_cos();
    [
        c * wrench[0] + s * wrench[1],
        -s * wrench[0] + c * wrench[1],
        wrench[5],
    ]
}

/// The 3×3 body-axis stiffness C_kj = −∂X_k/∂η_j (η = δx1, δx2, δx6 in
/// body axes) from the 6×6 earth stiffness and wrench at heading ψ
/// (module documentation).
pub fn planar_stiffness(k: &Stiffness6, wrench: &Wrench, heading_rad: f64) -> [[f64; 3]; 3] {
    let (s, c) = heading_rad.sin_cos();
    let idx = [0, 1, 5];
    let mut k3 = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            k3[i][j] = k[idx[i]][idx[j]];
        }
    }
    let t = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
    let mut out = matmul(&moorsim_core::linalg::transpose(&t), &matmul(&k3, &t));
    let x = planar_load(wrench, heading_rad);
    out[0][2] -= x[1];
    out[1][2] += x[0];
    out
}

/// Newton on the position of G at a fixed heading so that the element
/// alone holds the horizontal earth force `force_n`, starting with the
/// point `point_body_m` of the body at `start_point_m` (earth x, y).
pub(crate) fn hold_by_newton(
    element: &dyn MooringElement,
    heading_rad: f64,
    force_n: [f64; 2],
    start_point_m: [f64; 2],
    point_body_m: [f64; 3],
) -> Option<[f64; 2]> {
    let p0 = Pose::planar(0.0, 0.0, heading_rad).point(point_body_m);
    let mut pose = Pose::planar(start_point_m[0] - p0[0], start_point_m[1] - p0[1], heading_rad);
    let scale = force_n[0].hypot(force_n[1]).max(1.0);
    for _ in 0..100 {
        let w = element.load(&pose).ok()?.wrench;
        let r = [w[0] + force_n[0], w[1] + force_n[1]];
        if r[0].hypot(r[1]) < 1e-9 * scale {
            return Some([pose.position_m[0], pose.position_m[1]]);
        }
        let k = element.stiffness(&pose).ok()?;
        let d = moorsim_core::linalg::solve(&[[k[0][0], k[0][1]], [k[1][0], k[1][1]]], &r)?;
        // Limit the step to a tenth of the distance to the start point's scale.
        let len = d[0].hypot(d[1]);
        let cap = 0.1 * (pose.position_m[0].hypot(pose.position_m[1]) + 100.0);
        let f = if len > cap { cap / len } else { 1.0 };
        pose.position_m[0] += f * d[0];
        pose.position_m[1] += f * d[1];
    }
    None
}

/// Every element type behind one enum (so models stay `Clone` and
/// `PartialEq`); it implements [`MooringElement`] by dispatch.
#[derive(Debug, Clone, PartialEq)]
pub enum Element {
    /// A bow hawser / line with a tabulated curve to a fixed point.
    Hawser(Hawser),
    /// A linear spring on G.
    Spring(LinearSpring),
    /// A catenary line from an anchor to a fairlead.
    Line(MooringLine),
    /// Catenary lines on a weathervaning turret.
    Turret(Turret),
    /// Catenary lines on the hull.
    Spread(SpreadMooring),
}

impl Element {
    fn inner(&self) -> &dyn MooringElement {
        match self {
            Element::Hawser(e) => e,
            Element::Spring(e) => e,
            Element::Line(e) => e,
            Element::Turret(e) => e,
            Element::Spread(e) => e,
        }
    }
}

impl Element {
    /// The catenary lines of the element (none for a hawser or a spring).
    pub fn lines(&self) -> &[MooringLine] {
        match self {
            Element::Line(l) => std::slice::from_ref(l),
            Element::Turret(t) => &t.lines,
            Element::Spread(s) => &s.lines,
            Element::Hawser(_) | Element::Spring(_) => &[],
        }
    }

    /// The pose at which the element's [`Element::lines`] are solved when
    /// the body is at `pose`: the turret centre at zero rotation for a
    /// turret (its fairleads are from the centre in earth axes), else `pose`.
    pub fn line_pose(&self, pose: &Pose) -> Pose {
        match self {
            Element::Turret(t) => t.centre_pose(pose),
            _ => *pose,
        }
    }

    /// Each line's fairlead tension at `pose` (order of [`Element::lines`]), N.
    pub fn line_tensions_n(&self, pose: &Pose) -> Result<Vec<f64>> {
        match self {
            Element::Line(l) => Ok(vec![l.state(pose)?.solution.fairlead_tension_n()]),
            Element::Turret(t) => t.tensions(pose),
            Element::Spread(s) => s.tensions(pose),
            Element::Hawser(_) | Element::Spring(_) => Ok(Vec::new()),
        }
    }
}

impl MooringElement for Element {
    fn load(&self, pose: &Pose) -> Result<ElementLoad> {
        self.inner().load(pose)
    }
    fn load_moving(&self, pose: &Pose, velocity: &Velocity6) -> Result<ElementLoad> {
        self.inner().load_moving(pose, velocity)
    }
    fn stiffness(&self, pose: &Pose) -> Result<Stiffness6> {
        self.inner().stiffness(pose)
    }
    fn energy(&self, pose: &Pose) -> Result<f64> {
        self.inner().energy(pose)
    }
    fn connection_point_body_m(&self) -> Option<[f64; 3]> {
        self.inner().connection_point_body_m()
    }
    fn holding_position(&self, heading_rad: f64, force_n: [f64; 2]) -> Option<[f64; 2]> {
        self.inner().holding_position(heading_rad, force_n)
    }
}

#[cfg(test)]
mod tests;
