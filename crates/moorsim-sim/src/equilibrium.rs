//! Static equilibrium of a moored ship in wind, current and mean wave
//! drift (Wichers (1988) §5.4.2): the environmental load at rest E(ψ)
//! (current, eq. 3.4.1.8; wind, eq. 5.4.3.2; mean drift) balanced by the
//! lines.
//!
//! For one line the heading follows from the moment balance alone: the
//! line force is −E, so the yaw moment about G vanishes when
//! g(ψ) = E6(ψ) − a_x E2(ψ) + a_y E1(ψ) = 0 (a = the fairlead in body
//! axes; for a centre-line fairlead E6 = A_G E2, the thesis' condition).
//! The heading circle is scanned for sign changes of g and each root is
//! refined by bisection; the tension is |E|, the elongation f⁻¹(|E|) and
//! the fairlead lies at the fixed point + (ℓ₀ + e) E/|E|. With several
//! lines every such solution starts a damped Newton iteration on the
//! complete static balance (numerical Jacobian). Linear springs
//! ([`crate::linear_spring`]) add Newton starts at their reference
//! positions on a circle of headings. Every root is reported: the
//! weathervaning one and, e.g., the one with the stern to the weather.

#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)] // `!(a > b)` also rejects NaN; index loops mirror the matrix algebra.

use moorsim_core::error::{Error, Result};

use crate::hawser::HawserState;
use crate::mooring::MooringElement;
use crate::spm_model::SpmModel;

use std::f64::consts::PI;

/// One static equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    /// Heading x6, rad.
    pub heading_rad: f64,
    /// Position of G in earth axes, m.
    pub position_m: [f64; 2],
    /// Every hawser's state.
    pub lines: Vec<HawserState>,
    /// Every mooring element's tension (order of `SpmModel::mooring_elements`), N.
    pub element_tensions_n: Vec<f64>,
    /// Largest residual load component after the solve (N or N·m).
    pub residual: f64,
}

impl Equilibrium {
    /// The earth-axes state at rest.
    pub fn state(&self) -> [f64; 6] {
        [
            self.position_m[0],
            self.position_m[1],
            self.heading_rad,
            0.0,
            0.0,
            0.0,
        ]
    }
}

/// The angle in (−π, π].
fn wrap_2pi(a: f64) -> f64 {
    let x = (a + PI).rem_euclid(2.0 * PI) - PI;
    if x <= -PI + 1e-12 {
        x + 2.0 * PI
    } else if x.abs() < 1e-12 {
        0.0
    } else {
        x
    }
}

/// All equilibria of `model` (mean environment, no motion), scanning the
/// heading circle at `scan_points` headings. The mooring is seen only
/// through [`MooringElement`]: the first element with a connection point
/// (a hawser's fairlead, a turret, a line's fairlead) gives the
/// weathervaning roots, each element without one (springs) a circle of
/// headings; each start is placed by [`MooringElement::holding_position`]
/// and refined by Newton on the complete balance with the elements'
/// analytic stiffness.
pub fn find_equilibria(model: &SpmModel, scan_points: usize) -> Result<Vec<Equilibrium>> {
    let n = scan_points.max(36);
    let mut starts = Vec::new();
    let mut max_force: f64 = 0.0;
    if let Some((first, point)) = model
        .mooring_elements()
        .find_map(|e| e.connection_point_body_m().map(|p| (e, p)))
    {
        let (roots, f) = connection_point_roots(model, first, [point[0], point[1]], n);
        starts.extend(roots);
        max_force = f;
    }
    // Elements without one connection point (springs): starts on a coarse
    // circle of headings (a spring without yaw stiffness leaves the heading
    // to the environment's moment about G, which may have several roots).
    for e in model
        .mooring_elements()
        .filter(|e| e.connection_point_body_m().is_none())
    {
        let reference = e.holding_position(0.0, [0.0, 0.0]).unwrap_or([0.0, 0.0]);
        let psi0 = spring_reference_heading(model, reference);
        for i in 0..12 {
            let psi = psi0 + 2.0 * PI * i as f64 / 12.0;
            starts.push([reference[0], reference[1], psi]);
        }
    }
    let periodic = model.springs.is_empty()
        && !model
            .elements
            .iter()
            .any(|e| matches!(e, crate::mooring::Element::Spring(_)));
    if starts.is_empty() {
        if periodic && !(max_force > 0.0) {
            return Err(Error::invalid(
                "environment",
                "no equilibrium: the environment exerts no mean force (no current, wind or waves), so the hawser is slack and the ship has no defined position",
            ));
        }
        return Err(Error::invalid(
            "environment",
            "no equilibrium found: the environmental yaw moment about the fairlead never changes sign over the heading circle",
        ));
    }
    let mut out: Vec<Equilibrium> = Vec::new();
    for start in starts {
        let sol = match newton(model, start) {
            Some(s) => s,
            None if residual_norm(model, start) < 1e-3 => start,
            None => continue,
        };
        let state = [sol[0], sol[1], sol[2], 0.0, 0.0, 0.0];
        let loads = model.loads(0.0, &state);
        let env = model.mean_environment(sol[2]);
        let mut residual: f64 = 0.0;
        for k in 0..3 {
            residual = residual.max((env[k] + loads.mooring[k]).abs());
        }
        // A heading on a linear yaw spring is not periodic: keep it as solved.
        let heading = if periodic { wrap_2pi(sol[2]) } else { sol[2] };
        if out.iter().any(|q| {
            let d = (q.heading_rad - heading).abs().rem_euclid(2.0 * PI);
            let same_place = (q.position_m[0] - sol[0]).hypot(q.position_m[1] - sol[1]) < 1e-3;
            d.min(2.0 * PI - d) < 1e-6 && same_place
        }) {
            continue;
        }
        out.push(Equilibrium {
            heading_rad: heading,
            position_m: [sol[0], sol[1]],
            lines: loads.lines,
            element_tensions_n: loads.element_tensions_n,
            residual,
        });
    }
    if out.is_empty() {
        return Err(Error::invalid(
            "environment",
            "no equilibrium found: the static balance of the environment and the mooring did not converge from any start",
        ));
    }
    Ok(out)
}

/// The spring reference heading of the first spring at `reference` (0 otherwise).
fn spring_reference_heading(model: &SpmModel, reference: [f64; 2]) -> f64 {
    let springs = model
        .springs
        .iter()
        .chain(model.elements.iter().filter_map(|e| match e {
            crate::mooring::Element::Spring(s) => Some(s),
            _ => None,
        }));
    springs
        .filter(|k| k.reference_position_m == reference)
        .map(|k| k.reference_heading_rad)
        .next()
        .unwrap_or(0.0)
}

/// The weathervaning equilibria (x, y, ψ) about the body point `a` of
/// `element`, and the largest environmental force over the circle. The
/// yaw moment about the point, g(ψ) = E6 − a_x E2 + a_y E1, is scanned for
/// sign changes and each root refined by bisection; the element then
/// carries −E ([`MooringElement::holding_position`]).
fn connection_point_roots(
    model: &SpmModel,
    element: &dyn MooringElement,
    a: [f64; 2],
    n: usize,
) -> (Vec<[f64; 3]>, f64) {
    let [ax, ay] = a;
    let moment_about_point = |e: [f64; 3]| e[2] - ax * e[1] + ay * e[0];
    let g = |psi: f64| moment_about_point(model.mean_environment(psi));
    let mut max_force: f64 = 0.0;
    let mut roots = Vec::new();
    // The scan starts off the symmetric headings (0, π, ±π/2 of a co-linear
    // environment are roots where g vanishes to round-off only).
    let offset = 0.3 * 2.0 * PI / n as f64;
    let mut prev_psi = offset;
    let mut prev = g(offset);
    for i in 1..=n {
        let psi = offset + 2.0 * PI * i as f64 / n as f64;
        let e = model.mean_environment(psi);
        max_force = max_force.max(e[0].hypot(e[1]));
        let cur = moment_about_point(e);
        if prev == 0.0 {
            roots.push(prev_psi);
        } else if prev * cur < 0.0 {
            roots.push(bisect(&g, prev_psi, psi, prev));
        }
        prev_psi = psi;
        prev = cur;
    }
    let mut out = Vec::new();
    for psi in roots {
        let e = model.mean_environment(psi);
        let (s, c) = psi.sin_cos();
        // Earth-axes environmental force.
        let ex = c * e[0] - s * e[1];
        let ey = s * e[0] + c * e[1];
        let f = ex.hypot(ey);
        if !(f >= 1e-9 * max_force) || f == 0.0 {
            continue;
        }
        if let Some(p) = element.holding_position(psi, [ex, ey]) {
            out.push([p[0], p[1], psi]);
        }
    }
    (out, max_force)
}

/// A root of g in [lo, hi] (g(lo) = g_lo, sign change) by bisection to 1e-13 rad.
fn bisect(g: &dyn Fn(f64) -> f64, lo: f64, hi: f64, g_lo: f64) -> f64 {
    let (mut lo, mut hi, mut glo) = (lo, hi, g_lo);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        let gm = g(mid);
        if gm * glo <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
            glo = gm;
        }
        if hi - lo < 1e-13 {
            break;
        }
    }
    0.5 * (lo + hi)
}

fn static_residual(model: &SpmModel, p: [f64; 3]) -> Option<[f64; 3]> {
    let env = model.mean_environment(p[2]);
    let mooring = model.try_mooring_load(p[0], p[1], p[2]).ok()?;
    Some([env[0] + mooring[0], env[1] + mooring[1], env[2] + mooring[2]])
}

fn residual_norm(model: &SpmModel, p: [f64; 3]) -> f64 {
    static_residual(model, p).map_or(f64::INFINITY, |r| {
        (r[0].abs())
            .max(r[1].abs())
            .max(r[2].abs() / model.vessel.length_m)
    })
}

/// ∂(static residual)/∂(x, y, ψ): the elements' analytic stiffness,
/// −C Tᵀ (C body-axis, δη = Tᵀ δx), and the environment's heading
/// derivative by central differences.
fn jacobian(model: &SpmModel, p: [f64; 3]) -> Option<[[f64; 3]; 3]> {
    let c = model.mooring_stiffness(p[0], p[1], p[2]).ok()?;
    let (s, co) = p[2].sin_cos();
    let tt = [[co, s, 0.0], [-s, co, 0.0], [0.0, 0.0, 1.0]];
    let mut j = moorsim_core::linalg::matmul(&c, &tt);
    for row in j.iter_mut() {
        for v in row.iter_mut() {
            *v = -*v;
        }
    }
    let h = 1e-6;
    let (a, b) = (model.mean_environment(p[2] + h), model.mean_environment(p[2] - h));
    for k in 0..3 {
        j[k][2] += (a[k] - b[k]) / (2.0 * h);
    }
    Some(j)
}

/// Damped Newton on the static balance (x, y, ψ); None if it fails.
fn newton(model: &SpmModel, mut p: [f64; 3]) -> Option<[f64; 3]> {
    for _ in 0..60 {
        let r = static_residual(model, p)?;
        let norm = residual_norm(model, p);
        if norm < 1e-3 {
            return Some(p);
        }
        let j = jacobian(model, p)?;
        let dx = moorsim_core::linalg::solve(&j, &[-r[0], -r[1], -r[2]])?;
        let mut step = 1.0;
        let mut accepted = false;
        for _ in 0..20 {
            let q = [p[0] + step * dx[0], p[1] + step * dx[1], p[2] + step * dx[2]];
            if residual_norm(model, q) < norm {
                p = q;
                accepted = true;
                break;
            }
            step *= 0.5;
        }
        if !accepted {
            return None;
        }
    }
    None
}
