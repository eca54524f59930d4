//! The near-field drift's waterline term (I), its p⁽¹⁾N⁽¹⁾ term (IV) and its
//! second-order hydrostatic terms (V) against the exact mean buoyancy force and
//! moment of a body moved harmonically in still water (no waves, φ = 0, so
//! terms II and III vanish and the mean second-order fluid force is purely
//! hydrostatic).
//!
//! Reference: the polyhedral body is moved rigidly, x → ξ(t) + exp(A(t)) x, at
//! 16 instants of a period with motion amplitudes ±ε·RAO, clipped at z = 0
//! (moorsim-mesh), and the hydrostatic pressure ρg∫∫ z N dS and its moment are
//! integrated exactly on the clipped panels (triangle fans, edge-midpoint
//! rule: exact for the quadratic integrands). The mean of the ±ε average less
//! the rest value, over ε², is the mean second-order force per unit amplitude²
//! to O(ε²) (odd orders cancel). The first-order force that term IV needs
//! comes from the same exact integration (central difference in ε). Nothing
//! of the drift formulas is used in the reference.
//!
//! Tolerance 0.1 % of the largest force (moment) component: the formulas are
//! exact on the polyhedron except for the one-point (midpoint/centroid) rules
//! of term I and of the quadratic V integrals, O(h²); measured ≤ 0.01 %
//! (printed; docs/validation/bem.md). Before term V and the ξ × F₁ part of IV
//! existed, the moments were off by up to 15 % and the yaw moment was not zero.

#![allow(clippy::needless_range_loop)]

use moorsim_bem::BemBody;
use moorsim_bem::drift::{
    FirstOrderBody, rotation_and_hydrostatic_terms, waterline_segments, waterline_term,
};
use moorsim_mesh::Mesh;
use moorsim_mesh::generators::{box_barge, sphere};
use num_complex::Complex64;

type C = Complex64;
const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// exp of the skew matrix of the rotation vector `a` (Rodrigues).
fn rotation(a: [f64; 3]) -> [[f64; 3]; 3] {
    let t = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let k = [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]];
    let (s, c) = if t > 1e-300 {
        (t.sin() / t, (1.0 - t.cos()) / (t * t))
    } else {
        (1.0, 0.5)
    };
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let k2: f64 = (0..3).map(|m| k[i][m] * k[m][j]).sum();
            r[i][j] = if i == j { 1.0 } else { 0.0 } + s * k[i][j] + c * k2;
        }
    }
    r
}

/// The hydrostatic fluid force and moment about the origin, ρg∫∫ z (n, x × n) dS,
/// on the part of `mesh` below z = 0, integrated exactly.
fn buoyancy(mesh: &Mesh) -> [f64; 6] {
    let wet = mesh.clip_at_free_surface().full();
    let mut f = [0.0; 6];
    for k in 0..wet.panels.len() {
        let v = wet.panel_vertices(k);
        let nv = if wet.panels[k].vertices[3] == wet.panels[k].vertices[2] {
            3
        } else {
            4
        };
        for t in 1..nv - 1 {
            let (a, b, c) = (v[0], v[t], v[t + 1]);
            let area_vec: [f64; 3] = {
                let ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                let ac = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                let x = cross(ab, ac);
                [0.5 * x[0], 0.5 * x[1], 0.5 * x[2]]
            };
            let mid =
                |p: [f64; 3], q: [f64; 3]| [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])];
            let mids = [mid(a, b), mid(b, c), mid(c, a)];
            let z_mean = (a[2] + b[2] + c[2]) / 3.0;
            let zx: [f64; 3] = std::array::from_fn(|i| mids.iter().map(|m| m[2] * m[i]).sum::<f64>() / 3.0);
            let m = cross(zx, area_vec);
            for i in 0..3 {
                f[i] += RHO * G * z_mean * area_vec[i];
                f[3 + i] += RHO * G * m[i];
            }
        }
    }
    f
}

/// `closed` moved by ξ = Re(ε ξ̂ e^{iωt}), α likewise, at phase ωt.
fn moved(closed: &Mesh, rao: &[C; 6], eps: f64, phase: f64) -> Mesh {
    let e = C::from_polar(eps, phase);
    let xi: [f64; 3] = std::array::from_fn(|i| (rao[i] * e).re);
    let r = rotation(std::array::from_fn(|i| (rao[3 + i] * e).re));
    let mut m = closed.clone();
    for p in m.vertices.iter_mut() {
        let x = *p;
        for i in 0..3 {
            p[i] = xi[i] + r[i][0] * x[0] + r[i][1] * x[1] + r[i][2] * x[2];
        }
    }
    m
}

/// Exact (mean second-order per amplitude², first-order complex amplitude).
fn exact(closed: &Mesh, rao: &[C; 6], eps: f64) -> ([f64; 6], [C; 6]) {
    let rest = buoyancy(closed);
    let n = 16;
    let mut mean = [0.0; 6];
    for s in 0..n {
        let phase = 2.0 * std::f64::consts::PI * s as f64 / n as f64;
        let (p, q) = (
            buoyancy(&moved(closed, rao, eps, phase)),
            buoyancy(&moved(closed, rao, -eps, phase)),
        );
        for k in 0..6 {
            mean[k] += (0.5 * (p[k] + q[k]) - rest[k]) / (n as f64 * eps * eps);
        }
    }
    let first = |phase: f64| -> [f64; 6] {
        let (p, q) = (
            buoyancy(&moved(closed, rao, eps, phase)),
            buoyancy(&moved(closed, rao, -eps, phase)),
        );
        std::array::from_fn(|k| (p[k] - q[k]) / (2.0 * eps))
    };
    let (f0, f90) = (first(0.0), first(0.5 * std::f64::consts::PI));
    (mean, std::array::from_fn(|k| C::new(f0[k], -f90[k])))
}

/// Terms I + IV + V for the body moving with `rao` in still water.
fn predicted(
    closed: &Mesh,
    rao: &[C; 6],
    fluid_first_order: [C; 6],
    mass_kg: f64,
    cog_m: [f64; 3],
) -> [f64; 6] {
    let wet = closed.clip_at_free_surface();
    let body = BemBody::new(&wet, None).expect("body");
    let segments = waterline_segments(&body);
    // still water: the relative elevation is minus the vertical motion
    let zr: Vec<C> = segments
        .iter()
        .map(|&(_, x, _)| -(rao[2] + rao[3] * x[1] - rao[4] * x[0]))
        .collect();
    let wl = waterline_term(&body, &segments, &zr, RHO, G);
    // term IV wants M ẍ = fluid + gravity: add the first-order gravity moment
    // (ξ + α × x_G) × (−m g e_z)
    let a_xg = [
        rao[4] * cog_m[2] - rao[5] * cog_m[1],
        rao[5] * cog_m[0] - rao[3] * cog_m[2],
        rao[3] * cog_m[1] - rao[4] * cog_m[0],
    ];
    let xg = [rao[0] + a_xg[0], rao[1] + a_xg[1], rao[2] + a_xg[2]];
    let w = mass_kg * G;
    let mut total = fluid_first_order;
    total[3] += -xg[1] * w;
    total[4] += xg[0] * w;
    let motion = FirstOrderBody {
        rao: *rao,
        fluid_force: total,
        mass_kg,
        cog_m,
    };
    let (iv, v) = rotation_and_hydrostatic_terms(&body, &motion, RHO, G);
    std::array::from_fn(|k| wl[k] + iv[k] + v[k])
}

fn check(name: &str, closed: &Mesh, cog_m: [f64; 3]) {
    let rao = [
        C::new(0.3, 0.0),
        C::new(0.0, -0.2),
        C::new(0.5, 0.1),
        C::new(0.04, 0.02),
        C::new(0.0, -0.03),
        C::new(0.05, 0.01),
    ];
    let volume = buoyancy(closed)[2] / (RHO * G);
    let (reference, first) = exact(closed, &rao, 1e-2);
    let ours = predicted(closed, &rao, first, RHO * volume, cog_m);
    let scale_f = reference[..3].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let scale_m = reference[3..].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for k in 0..6 {
        let scale = if k < 3 { scale_f } else { scale_m };
        println!(
            "{name} DOF {}: exact {:.6e}, near field I+IV+V {:.6e} ({:+.3} % of the largest)",
            k + 1,
            reference[k],
            ours[k],
            100.0 * (ours[k] - reference[k]) / scale
        );
    }
    for k in 0..6 {
        let scale = if k < 3 { scale_f } else { scale_m };
        assert!(
            (ours[k] - reference[k]).abs() < 1e-3 * scale,
            "{name} DOF {}: {} vs exact {}",
            k + 1,
            ours[k],
            reference[k]
        );
    }
}

/// A wall-sided box 4 × 2 m, draft 1 m, freeboard 1 m, with the body origin off
/// the waterplane centre (x_f = −0.7, y_f = 0.3 m) so that the x_f, y_f terms act.
#[test]
fn box_moved_in_still_water() {
    let mut m = box_barge(4.0, 2.0, 2.0, 16, 8, 8, false).expect("box");
    m.translate([-0.7, 0.3, 1.0]);
    check("box", &m, [-0.7, 0.3, -0.2]);
}

/// A sphere R = 1 m with its centre 0.3 m above the water: flared at the
/// waterline (n_z < 0 there), so the waterline term's flare factor acts.
#[test]
fn flared_sphere_moved_in_still_water() {
    let mut m = sphere(1.0, 2.0, 48, 24, false).expect("sphere");
    m.translate([0.4, -0.2, 2.3]);
    check("sphere", &m, [0.4, -0.2, -0.5]);
}
