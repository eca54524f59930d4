//! The mean drift at low forward speed by the momentum flux through a control
//! surface in the moving frame (`forward_speed::far_field`, issue 17): its
//! zero-speed limit, its independence of the control surface at O(U), and
//! B₁ = −∂F̄/∂U by it against the near field and Aranha's estimate.

#![allow(clippy::needless_range_loop)]

use moorsim_bem::BemBody;
use moorsim_bem::analysis::{AnalysisSpec, control_surface_drift};
use moorsim_bem::control_surface::ControlSurface;
use moorsim_bem::forward_speed::{
    mean_drift_low_speed, mean_drift_low_speed_far, wave_drift_damping, wave_drift_damping_far,
};

use crate::common;

const G: f64 = 9.81;

/// The floating hemisphere R = 1 m of tests/forward_speed.rs (soft
/// horizontal springs), free to move: the far field sees the radiated waves.
fn hemisphere_case() -> (BemBody, AnalysisSpec) {
    let spec = AnalysisSpec {
        far_field_drift: true,
        near_field_drift: true,
        ..crate::forward_speed::spec()
    };
    (crate::forward_speed::body(), spec)
}

/// The fixed truncated vertical cylinder R = 1 m, T = 2 m of
/// tests/forward_speed.rs (stiff springs in every DOF).
fn cylinder_case(n_theta: usize, n_z: usize, n_r: usize) -> (BemBody, AnalysisSpec) {
    let (_, mut s) = hemisphere_case();
    s.external_stiffness = [[0.0; 6]; 6];
    for i in 0..6 {
        s.external_stiffness[i][i] = 1.0e12;
    }
    let half =
        moorsim_mesh::generators::vertical_cylinder(1.0, 2.0, n_theta, n_z, n_r, false, true).expect("mesh");
    (BemBody::new(&common::quarter(&half), None).expect("body"), s)
}

fn surface(radius_m: f64, depth_m: f64) -> ControlSurface {
    ControlSurface {
        radius_m,
        depth_m,
        n_theta: 64,
        n_depth: 16,
    }
}

/// Aranha (1994), head seas, from the zero-speed drift P(ω) < 0:
/// B₁ = −(ω/g)(4P + ω dP/dω), dP/dω by central differences at ±2 %.
fn aranha_head_seas(b: &BemBody, s: &AnalysisSpec, omega: f64) -> (f64, f64) {
    let p = |w: f64| {
        mean_drift_low_speed(b, s, w, 180.0, 0.0)
            .expect("zero speed")
            .near_field[0]
    };
    let d = 0.02 * omega;
    let (p0, dp) = (p(omega), (p(omega + d) - p(omega - d)) / (2.0 * d));
    (p0, -(omega / G) * (4.0 * p0 + omega * dp))
}

fn coarse_hemisphere() -> (BemBody, AnalysisSpec) {
    let (_, s) = hemisphere_case();
    let half = moorsim_mesh::generators::hemisphere(1.0, 16, 5, true).expect("mesh");
    (BemBody::new(&common::quarter(&half), None).expect("body"), s)
}

/// U = 0 is today's zero-speed control surface: the same fields and the same
/// flux, so rounding only (1e-9 of |F|; observed 4e-16 on the 32 × 10 mesh,
/// 4e-16 here). The control surface equals the Kochin far field to quadrature
/// accuracy (tests/control_surface.rs asserts it; on this 80-panel mesh the
/// two differ by 1.0e-3 of |F|, on the 32 × 10 mesh by 3e-8). A coarse
/// free-floating hemisphere (the identity holds for any mesh), ω = 3 rad/s,
/// head seas.
#[test]
fn zero_speed_is_the_zero_speed_control_surface() {
    let (b, s) = coarse_hemisphere();
    let (omega, cs) = (3.0, surface(2.5, 3.0));
    let ours = mean_drift_low_speed_far(&b, &s, omega, 180.0, 0.0, &cs)
        .expect("far")
        .force;
    let control = control_surface_drift(&b, &s, omega, &cs).expect("control")[0];
    println!("U = 0: ours {ours:?}, control surface {control:?}");
    let scale = ours[0].abs();
    assert!(scale > 100.0, "drift {scale}");
    for h in 0..2 {
        assert!(
            (ours[h] - control[h]).abs() < 1e-9 * scale,
            "{h}: {} vs {}",
            ours[h],
            control[h]
        );
    }
}

/// The O(U) part of the momentum flux is the same through every control
/// surface (the O(τ) fields satisfy the O(U) free-surface condition exactly,
/// module docs of forward_speed::far_field), and B₁(180°) = B₁(0°) on a
/// fore–aft symmetric body (x → −x maps (U, 180°) to (−U, 0°) with
/// F̄ₓ → −F̄ₓ). The central difference at U = ±0.1 m/s (τ = 0.03) keeps an
/// O(U²) relative remainder that grows with the radius (G₁/G₀ ~ τK_eR):
/// observed 0.8 % between R = 2.5 and 4 m on the 32 × 10 mesh, asserted
/// 3 %; the symmetry is exact (1e-6). Coarse free hemisphere, ω = 3 rad/s:
/// an identity check only — ω = 3 is at the hemisphere's heave and pitch
/// resonances (pitch √(ρgπ/4 / 0.4m) = 3.03 rad/s, undamped for a sphere),
/// so F̄(U) is far from linear over ±0.1 m/s and B₁ by the difference depends
/// on the step, near and far field alike (far / near 15743 / 16334 at
/// ±0.1, 11947 / 12938 at ±0.05, 20709 / 20558 at ±0.02 m/s).
/// 6 low-speed solves on 80 panels.
#[test]
fn far_field_b1_does_not_depend_on_the_control_surface_and_is_fore_aft_symmetric() {
    let (b, s) = coarse_hemisphere();
    let omega = 3.0;
    let head = wave_drift_damping_far(&b, &s, omega, 180.0, 0.1, &surface(2.5, 3.0)).expect("B1");
    let wide = wave_drift_damping_far(&b, &s, omega, 180.0, 0.1, &surface(4.0, 4.0)).expect("B1");
    let follow = wave_drift_damping_far(&b, &s, omega, 0.0, 0.1, &surface(2.5, 3.0)).expect("B1");
    println!(
        "B1 far: R 2.5 m {:.6e}, R 4 m {:.6e}, following {:.6e}; F(−U) {:.5e}, F(+U) {:.5e}",
        head.b1[0], wide.b1[0], follow.b1[0], head.drift_minus[0], head.drift_plus[0]
    );
    assert!(head.b1[0] > 0.0, "B1 {}", head.b1[0]);
    assert!(
        (head.b1[0] - wide.b1[0]).abs() < 0.03 * head.b1[0],
        "{} vs {}",
        head.b1[0],
        wide.b1[0]
    );
    assert!(
        (head.b1[0] - follow.b1[0]).abs() < 1e-6 * head.b1[0],
        "{} vs {}",
        head.b1[0],
        follow.b1[0]
    );
}

#[test]
fn a_control_surface_that_cuts_the_body_is_an_error() {
    let (b, s) = coarse_hemisphere();
    let e = mean_drift_low_speed_far(&b, &s, 3.0, 180.0, 0.1, &surface(0.9, 3.0)).unwrap_err();
    assert!(e.to_string().contains("does not enclose"), "{e}");
    let e = wave_drift_damping_far(&b, &s, 3.0, 180.0, 0.0, &surface(2.5, 3.0)).unwrap_err();
    assert!(e.to_string().contains("speed step"), "{e}");
    // the steady second-order potential's term needs the double-body flow's free-surface mesh
    assert_eq!(
        s.settings.low_speed_basis_flow,
        moorsim_bem::forward_speed::BasisFlow::Uniform
    );
    let e = moorsim_bem::forward_speed::steady_second_order_b1(&b, &s, 3.0, 180.0).unwrap_err();
    assert!(e.to_string().contains("BasisFlow::DoubleBody"), "{e}");
}

/// Far vs near B₁ and Aranha on the fixed cylinder (two meshes) and the free
/// Wigley hull of tests/forward_speed.rs (docs/validation/bem.md). Minutes:
/// run with `--ignored --nocapture`.
#[test]
#[ignore = "report: minutes; run with --ignored --nocapture"]
fn far_and_near_b1_report() {
    for (nt, nz, nr) in [(32, 4, 8), (48, 6, 12)] {
        let (b, s) = cylinder_case(nt, nz, nr);
        for kr in [0.6, 1.0, 1.5] {
            let omega = (kr * G).sqrt();
            let far = wave_drift_damping_far(&b, &s, omega, 180.0, 0.05, &surface(2.5, 3.0)).expect("far");
            let near = wave_drift_damping(&b, &s, omega, 180.0, 0.05).expect("near");
            let (p0, aranha) = aranha_head_seas(&b, &s, omega);
            println!(
                "cylinder {nt}x{nz}x{nr} KR = {kr}: P {p0:.4e}, B1 far {:.4e} near {:.4e}, Aranha {aranha:.4e}, far/A {:.3} near/A {:.3}",
                far.b1[0],
                near.b1[0],
                far.b1[0] / aranha,
                near.b1[0] / aranha
            );
        }
    }
    let (b, s) = wigley_case();
    for kl in [5.0, 8.0, 11.0] {
        let omega = (kl / 10.0 * G).sqrt();
        let far = wave_drift_damping_far(&b, &s, omega, 180.0, 0.1, &surface(6.5, 4.0)).expect("far");
        let near = wave_drift_damping(&b, &s, omega, 180.0, 0.1).expect("near");
        println!(
            "Wigley kL = {kl}: B1 far {:.4e} near {:.4e} (near/far {:.3}); F(±U) far {:.4e} / {:.4e}, near {:.4e} / {:.4e}",
            far.b1[0],
            near.b1[0],
            near.b1[0] / far.b1[0],
            far.drift_minus[0],
            far.drift_plus[0],
            near.drift_minus[0],
            near.drift_plus[0]
        );
    }
}

/// The Wigley hull at kL = 11, where the far field at R = 6.5 m, 64 × 16
/// points and U = ±0.1 m/s disagrees with the near field: the step and the
/// control surface refined. Run with `--ignored --nocapture`.
#[test]
#[ignore = "report: minutes; run with --ignored --nocapture"]
fn wigley_kl11_far_field_convergence_report() {
    let (b, s) = wigley_case();
    let omega = (1.1 * G).sqrt();
    for (u, r, d, nt) in [(0.02, 6.5, 4.0, 64), (0.02, 6.5, 4.0, 128), (0.02, 8.0, 5.0, 128)] {
        let cs = ControlSurface {
            radius_m: r,
            depth_m: d,
            n_theta: nt,
            n_depth: nt / 4,
        };
        let far = wave_drift_damping_far(&b, &s, omega, 180.0, u, &cs).expect("far");
        println!(
            "Wigley kL = 11, U = ±{u}, R {r} D {d} {nt}: B1 far {:.4e}; F(±U) {:.4e} / {:.4e}",
            far.b1[0], far.drift_minus[0], far.drift_plus[0]
        );
    }
    let near = wave_drift_damping(&b, &s, omega, 180.0, 0.02).expect("near");
    println!("Wigley kL = 11, U = ±0.02: B1 near {:.4e}", near.b1[0]);
    let (hb, hs) = coarse_hemisphere();
    for u in [0.1, 0.05, 0.02] {
        let far = wave_drift_damping_far(&hb, &hs, 3.0, 180.0, u, &surface(2.5, 4.0)).expect("far");
        let near = wave_drift_damping(&hb, &hs, 3.0, 180.0, u).expect("near");
        println!(
            "coarse hemisphere ω = 3, U = ±{u}: B1 far {:.5e} near {:.5e}; F(−U), F(+U) far {:.5e} {:.5e} near {:.5e} {:.5e}",
            far.b1[0],
            near.b1[0],
            far.drift_minus[0],
            far.drift_plus[0],
            near.drift_minus[0],
            near.drift_plus[0]
        );
    }
}

/// The free Wigley hull L = 10 m of tests/forward_speed.rs, with both drifts.
fn wigley_case() -> (BemBody, AnalysisSpec) {
    let (b, mut s) = crate::forward_speed::wigley_case();
    s.far_field_drift = true;
    (b, s)
}

/// The thesis tanker of tests/forward_speed.rs (`thesis_tanker_wave_drift_damping_report`:
/// the loaded body plan, 36 × 8 panels per half, free on the Table 4.1 surge
/// spring, head seas) at frequencies of the erratic near-field sweep: the far
/// field's B₁ at U = ±0.5 m/s (the near field's step) and ±0.2 m/s, control
/// cylinder R = 200 m, D = 150 m. Run with `--ignored --nocapture`.
#[test]
#[ignore = "report: minutes; run with --ignored --nocapture"]
fn thesis_tanker_far_field_b1_report() {
    let (b, s) = tanker_case();
    let tf = 9806.65;
    let cs = ControlSurface {
        radius_m: 200.0,
        depth_m: 150.0,
        n_theta: 96,
        n_depth: 24,
    };
    for w in [0.5, 0.6, 0.69, 0.88] {
        for u in [0.5, 0.2] {
            let far = wave_drift_damping_far(&b, &s, w, 180.0, u, &cs).expect("far");
            println!(
                "tanker ω {w} U ±{u}: far F(−U) {:.4e} F(+U) {:.4e} N/m², B1 {:.4e} N·s/m³ = {:.3} tf·s/m³",
                far.drift_minus[0],
                far.drift_plus[0],
                far.b1[0],
                far.b1[0] / tf
            );
        }
    }
}

/// The near field at the far field's smaller step, same tanker (report).
#[test]
#[ignore = "report: minutes; run with --ignored --nocapture"]
fn thesis_tanker_near_field_b1_at_the_smaller_step_report() {
    let (b, s) = tanker_case();
    for w in [0.6, 0.69, 0.88] {
        let near = wave_drift_damping(&b, &s, w, 180.0, 0.2).expect("near");
        println!(
            "tanker ω {w} U ±0.2: near F(−U) {:.4e} F(+U) {:.4e} N/m², B1 {:.4e} N·s/m³ = {:.3} tf·s/m³",
            near.drift_minus[0],
            near.drift_plus[0],
            near.b1[0],
            near.b1[0] / 9806.65
        );
    }
}

/// The thesis tanker of tests/forward_speed.rs (loaded body plan, 36 × 8
/// panels per half, free on the Table 4.1 surge spring).
fn tanker_case() -> (BemBody, AnalysisSpec) {
    let (b, s, _) = cost_case();
    (b, s)
}

/// The tanker's control surface at U = 0, ω = 0.88 rad/s: its resolution
/// against the Kochin far field (report).
#[test]
#[ignore = "report: minutes; run with --ignored --nocapture"]
fn thesis_tanker_control_surface_resolution_report() {
    let (b, mut s) = tanker_case();
    s.far_field_drift = true;
    let kochin = moorsim_bem::solve_frequency(&b, &s, 0.88).expect("solve");
    println!(
        "tanker ω 0.88 U = 0: Kochin {:.4e} near {:.4e}",
        kochin.drift_far_field.expect("far")[0][0],
        kochin.drift_near_field.expect("near")[0][0]
    );
    for (r, d, nt, nd) in [
        (200.0, 150.0, 96, 24),
        (200.0, 150.0, 192, 48),
        (250.0, 100.0, 192, 48),
    ] {
        let cs = ControlSurface {
            radius_m: r,
            depth_m: d,
            n_theta: nt,
            n_depth: nd,
        };
        let f = mean_drift_low_speed_far(&b, &s, 0.88, 180.0, 0.0, &cs).expect("far");
        println!(
            "tanker ω 0.88 U = 0, R {r} D {d} {nt} × {nd}: control surface {:.4e}",
            f.force[0]
        );
    }
}

/// Study (issue 17, dd17i): B₁ far and near on the fixed cylinder (32 × (4 +
/// 8) per half) and the free Wigley hull with the double-body flow's hull
/// terms (m-terms and Tuck's convective force with W, `BasisFlow::DoubleBodyHullTerms`)
/// against the uniform stream. On the fixed cylinder they cannot change the
/// drift (no radiation; the diffraction condition has no m-term; only the
/// excitation force changes) except through the steady velocity W in ζ_r and
/// at the control surface (dd18w). Not a validation: half the model. The
/// free bodies (the Wigley hull, the floating hemisphere of
/// [`hemisphere_case`] at KR = 1) also with the whole double-body model
/// (`BasisFlow::DoubleBody`, default free-surface mesh): there the motions
/// bring in the near field's III with W·∇∇φ and (∇W)∇φ (dd18w).
/// Run with `--ignored --nocapture`.
#[test]
#[ignore = "study: double-body hull terms only, minutes"]
fn double_body_hull_terms_b1_study() {
    use moorsim_bem::forward_speed::BasisFlow;
    let (b, s) = cylinder_case(32, 4, 8);
    for kr in [0.6, 1.0, 1.5] {
        let omega = (kr * G).sqrt();
        let (p0, aranha) = aranha_head_seas(&b, &s, omega);
        for basis in [BasisFlow::Uniform, BasisFlow::DoubleBodyHullTerms] {
            let mut sb = s.clone();
            sb.settings.low_speed_basis_flow = basis;
            let far = wave_drift_damping_far(&b, &sb, omega, 180.0, 0.05, &surface(2.5, 3.0)).expect("far");
            let near = wave_drift_damping(&b, &sb, omega, 180.0, 0.05).expect("near");
            println!(
                "cylinder KR = {kr} {basis:?}: P {p0:.4e}, B1 far {:.4e} near {:.4e}, Aranha {aranha:.4e}, far/A {:.3} near/A {:.3}",
                far.b1[0],
                near.b1[0],
                far.b1[0] / aranha,
                near.b1[0] / aranha
            );
        }
    }
    let full = BasisFlow::DoubleBody(moorsim_bem::forward_speed::FreeSurfaceMesh::default());
    let (b, s) = wigley_case();
    for kl in [5.0, 8.0] {
        let omega = (kl / 10.0 * G).sqrt();
        for basis in [BasisFlow::Uniform, BasisFlow::DoubleBodyHullTerms, full] {
            let mut sb = s.clone();
            sb.settings.low_speed_basis_flow = basis;
            let far = wave_drift_damping_far(&b, &sb, omega, 180.0, 0.1, &surface(6.5, 4.0)).expect("far");
            let near = wave_drift_damping(&b, &sb, omega, 180.0, 0.1).expect("near");
            println!(
                "Wigley kL = {kl} {basis:?}: B1 far {:.4e} near {:.4e} (near/far {:.3})",
                far.b1[0],
                near.b1[0],
                near.b1[0] / far.b1[0]
            );
        }
    }
    let (b, s) = hemisphere_case();
    for basis in [BasisFlow::Uniform, full] {
        let mut sb = s.clone();
        sb.settings.low_speed_basis_flow = basis;
        let far = wave_drift_damping_far(&b, &sb, G.sqrt(), 180.0, 0.05, &surface(2.5, 3.0)).expect("far");
        let near = wave_drift_damping(&b, &sb, G.sqrt(), 180.0, 0.05).expect("near");
        println!(
            "hemisphere KR = 1 {basis:?}: B1 far {:.4e} near {:.4e} (near/far {:.3})",
            far.b1[0],
            near.b1[0],
            near.b1[0] / far.b1[0]
        );
    }
}

/// The tanker of the cost studies: 36 × 8 per half, or `DD17I_MESH=72x16`.
fn cost_case() -> (BemBody, AnalysisSpec, moorsim_mesh::Hydrostatics) {
    let (along, girth) = match std::env::var("DD17I_MESH").as_deref() {
        Ok("72x16") => (72, 16),
        _ => (36, 8),
    };
    crate::forward_speed::tanker_case(along, girth)
}

/// The body of the two cost studies below: the tanker of [`cost_case`], or
/// with `DD17J_CASE=cylinder` the fixed cylinder 32 × (4 + 8) per half (dd17j).
fn dd17j_cost_case() -> (BemBody, AnalysisSpec) {
    if std::env::var("DD17J_CASE").as_deref() == Ok("cylinder") {
        return cylinder_case(32, 4, 8);
    }
    let (b, s, _) = cost_case();
    (b, s)
}

/// Cost study (dd17i, docs/performance.md): the double-body flow of the thesis
/// tanker (36 × 8 per half, 586 panels) alone; compare its CPU time with
/// `zero_speed_frequency_cost_study` under /usr/bin/time.
#[test]
#[ignore = "study: cost, run under /usr/bin/time"]
fn double_body_flow_cost_study() {
    let (b, s, _) = cost_case();
    let flow = moorsim_bem::forward_speed::double_body_flow(&b, s.settings.near_field_ratio).expect("flow");
    println!("panels {}", flow.sigma.len());
}

/// The default free-surface mesh, or with `DD18S_ANGULAR=off` dd17l's
/// (every ring's arc at most max(ring width, waterline segment)), and with
/// `DD19S_RF=4` (say) R_F = 4 r_wl; for A/B runs of the studies (dd18s, dd19s).
fn dd18s_mesh() -> moorsim_bem::forward_speed::FreeSurfaceMesh {
    let default = near_rings(moorsim_bem::forward_speed::FreeSurfaceMesh::default());
    let rf = dd17j_env("DD19S_RF", &default.outer_radius_over_waterline.to_string())[0];
    moorsim_bem::forward_speed::FreeSurfaceMesh {
        angular_step_by_waterline: std::env::var("DD18S_ANGULAR").as_deref() != Ok("off"),
        outer_radius_over_waterline: rf,
        ..default
    }
}

/// `mesh` with the near rings of the environment (dd20c's study of the
/// near rings' sizes): `DD20C_FIRST` the first ring's width over the mean
/// waterline segment, `DD20C_GROWTH` the ratio of successive widths
/// (defaults: `mesh`'s own).
fn near_rings(
    mesh: moorsim_bem::forward_speed::FreeSurfaceMesh,
) -> moorsim_bem::forward_speed::FreeSurfaceMesh {
    moorsim_bem::forward_speed::FreeSurfaceMesh {
        first_ring_over_segment: dd17j_env("DD20C_FIRST", &mesh.first_ring_over_segment.to_string())[0],
        growth: dd17j_env("DD20C_GROWTH", &mesh.growth.to_string())[0],
        ..mesh
    }
}

/// Cost study: one uniform-stream O(τ) solve of the same tanker at ω = 0.69
/// rad/s, head seas, U = 0.5 m/s, with the default or the double-body basis
/// (`DD17I_BASIS=double-body`).
#[test]
#[ignore = "study: cost, run under /usr/bin/time"]
fn low_speed_solve_cost_study() {
    let (b, mut s) = dd17j_cost_case();
    match std::env::var("DD17I_BASIS").as_deref() {
        Ok("double-body") => {
            s.settings.low_speed_basis_flow = moorsim_bem::forward_speed::BasisFlow::DoubleBodyHullTerms;
        }
        Ok("double-body-free-surface") => {
            s.settings.low_speed_basis_flow = moorsim_bem::forward_speed::BasisFlow::DoubleBody(dd18s_mesh());
        }
        _ => {}
    }
    let cylinder = std::env::var("DD17J_CASE").as_deref() == Ok("cylinder");
    let (omega, speed) = if cylinder { (G.sqrt(), 0.05) } else { (0.69, 0.5) };
    let low = moorsim_bem::forward_speed::solve_low_speed(&b, &s, omega, 180.0, speed).expect("solve");
    println!("a11 {} b11 {}", low.added_mass[0][0], low.damping[0][0]);
}

/// Cost study: the zero-speed frequency of the same tanker (0.69 rad/s, head
/// seas, no drift).
#[test]
#[ignore = "study: cost, run under /usr/bin/time"]
fn zero_speed_frequency_cost_study() {
    let (b, mut s) = dd17j_cost_case();
    s.near_field_drift = false;
    s.far_field_drift = false;
    let omega = if std::env::var("DD17J_CASE").as_deref() == Ok("cylinder") {
        G.sqrt()
    } else {
        0.69
    };
    let r = moorsim_bem::analysis::solve_frequency(&b, &s, omega).expect("solve");
    println!("a11 {}", r.added_mass[0][0]);
}

/// Study (dd17i): the thesis tanker's near-field B₁ (36 × 8 per half, free on
/// the Table 4.1 spring, head seas, U = ±0.5 m/s as the report test of
/// tests/forward_speed.rs) at Table 5.1's frequencies with the uniform stream
/// and with the double-body hull terms. Report, not tuned; half the
/// double-body model (docs/validation/bem.md). Run with `--ignored --nocapture`.
#[test]
#[ignore = "study: double-body hull terms on the tanker, a minute"]
fn thesis_tanker_double_body_hull_terms_study() {
    use moorsim_bem::forward_speed::BasisFlow;
    let (b, s, _) = crate::forward_speed::tanker_case(36, 8);
    let tf = 9806.65;
    for w in dd17j_env("DD18S_OMEGA", "0.69,0.785,0.88,0.974") {
        let mut line = format!("tanker ω {w}:");
        let rf = dd17j_env("DD17J_RF", "4")[0];
        let full = BasisFlow::DoubleBody(moorsim_bem::forward_speed::FreeSurfaceMesh {
            outer_radius_over_waterline: rf,
            ..dd18s_mesh()
        });
        for basis in [BasisFlow::Uniform, BasisFlow::DoubleBodyHullTerms, full] {
            let mut sb = s.clone();
            sb.settings.low_speed_basis_flow = basis;
            let d = wave_drift_damping(&b, &sb, w, 180.0, 0.5).expect("B1");
            line += &format!(" {basis:?} B1 {:.5} tf·s/m³;", d.b1[0] / tf);
        }
        println!("{line}");
    }
}

/// The double-body basis flow with its free-surface forcing (dd17j):
/// `DD17J_MESH=nt,nz,nr`, `DD17J_RF=8`, `DD17J_PPW=8`, `DD17J_KR=0.6,1.0,1.5`,
/// `DD17J_R=2.5` (control surface radius); the near rings by [`near_rings`].
pub(crate) fn dd17j_env(name: &str, default: &str) -> Vec<f64> {
    std::env::var(name)
        .unwrap_or_else(|_| default.to_string())
        .split(',')
        .map(|v| v.trim().parse().expect("number"))
        .collect()
}

/// Study (issue 17, dd17j): B₁ far and near on the fixed cylinder R = 1 m,
/// T = 2 m with the double-body flow in the hull terms and the free-surface
/// forcing of A.25 (`BasisFlow::DoubleBody`), against the uniform stream and
/// Aranha, over R_F and the free-surface panel size (environment as
/// [`dd17j_env`]); since dd18w with the steady velocity W in the near field's
/// ζ_r and III and in the control surface's ζ̂ and strip flux. Run with
/// `--ignored --nocapture`.
#[test]
#[ignore = "study: double-body free-surface forcing, minutes"]
fn double_body_free_surface_b1_study() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    let m = dd17j_env("DD17J_MESH", "32,4,8");
    let (b, s) = cylinder_case(m[0] as usize, m[1] as usize, m[2] as usize);
    let r_cs = dd17j_env("DD17J_R", "2.5")[0];
    for kr in dd17j_env("DD17J_KR", "0.6,1.0,1.5") {
        let omega = (kr * G).sqrt();
        let (p0, aranha) = aranha_head_seas(&b, &s, omega);
        let mut bases = vec![("uniform".to_string(), BasisFlow::Uniform)];
        for rf in dd17j_env("DD17J_RF", "8") {
            for ppw in dd17j_env("DD17J_PPW", "8") {
                let mesh = near_rings(FreeSurfaceMesh {
                    outer_radius_over_waterline: rf,
                    panels_per_wavelength: ppw,
                    ..FreeSurfaceMesh::default()
                });
                bases.push((
                    format!("double-body R_F {rf} ppw {ppw}"),
                    BasisFlow::DoubleBody(mesh),
                ));
            }
        }
        for (name, basis) in bases {
            let mut sb = s.clone();
            sb.settings.low_speed_basis_flow = basis;
            let far = wave_drift_damping_far(&b, &sb, omega, 180.0, 0.05, &surface(r_cs, 3.0)).expect("far");
            let near = wave_drift_damping(&b, &sb, omega, 180.0, 0.05).expect("near");
            println!(
                "cylinder {m:?} KR = {kr} {name}: P {p0:.4e}, B1 far {:.4e} near {:.4e}, Aranha {aranha:.4e}, far/A {:.3} near/A {:.3} near/far {:.3}",
                far.b1[0],
                near.b1[0],
                far.b1[0] / aranha,
                near.b1[0] / aranha,
                near.b1[0] / far.b1[0]
            );
        }
    }
}

/// Issue 17's far vs near B₁ with the double-body flow in the hull terms, the
/// free-surface condition and (dd18w) the steady velocity W = U(−x̂ + ∇φ̄) in
/// the near field's ζ_r and III and in the control surface's ζ̂ and strip
/// flux (`BasisFlow::DoubleBody`, default free-surface mesh R_F = 8 r_wl, 8
/// panels per wavelength): the fixed cylinder R = 1 m, T = 2 m (32 × (4 + 8)
/// per half), KR = 1 and 1.5, head seas, U = ±0.05 m/s. The far field (the
/// momentum flux through S at R = 2.5 m) and the near field (the pressure on
/// the hull) are two integrations of the same O(τ) potentials: observed
/// near/far 0.983 / 0.986 (before W was in both: 1.002 / 1.069; the uniform
/// stream 0.74 / 0.48). Tolerance 5 %: on the 48 × (6 + 12) mesh near/far is
/// 0.987 / 0.979, with the control surface at R = 4 m 0.972 / 0.961 (the
/// O(U²) remainder grows with R; docs/validation/bem.md). Aranha (1994) from our zero-speed drift:
/// observed far/Aranha 0.996 / 1.032 (uniform stream 0.553 / 0.590); asserted
/// within 10 %, a band that only separates the two models: Aranha's formula
/// is an estimate that the literature finds close to full steady-flow results
/// for a vertical cylinder (Zhao & Faltinsen 1989, Grue & Palm 1993), no
/// number of theirs available.
#[test]
fn double_body_far_and_near_b1_agree_on_the_fixed_cylinder() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    let (b, uniform) = cylinder_case(32, 4, 8);
    let mut s = uniform.clone();
    s.settings.low_speed_basis_flow = BasisFlow::DoubleBody(FreeSurfaceMesh::default());
    for kr in [1.0, 1.5] {
        let omega = (kr * G).sqrt();
        let far = wave_drift_damping_far(&b, &s, omega, 180.0, 0.05, &surface(2.5, 3.0)).expect("far");
        let near = wave_drift_damping(&b, &s, omega, 180.0, 0.05).expect("near");
        // the zero-speed drift does not depend on the basis flow (U = 0)
        let (_, aranha) = aranha_head_seas(&b, &uniform, omega);
        let (rel, to_aranha) = (near.b1[0] / far.b1[0], far.b1[0] / aranha);
        println!(
            "KR {kr}: B1 far {:.4e} near {:.4e} Aranha {aranha:.4e}: near/far {rel:.4}, far/Aranha {to_aranha:.4}",
            far.b1[0], near.b1[0]
        );
        assert!((rel - 1.0).abs() < 0.05, "KR {kr}: near/far {rel}");
        assert!((to_aranha - 1.0).abs() < 0.10, "KR {kr}: far/Aranha {to_aranha}");
    }
}

/// The free Wigley hull (L = 10 m, 32 × 8 per half, soft horizontal springs,
/// head seas) with the double-body basis flow: B₁ by the near field and by the
/// far field agree at kL = 5 and 8. The far field's O(τ) potentials at the
/// control surface are those of an expansion in τ that holds for
/// τK_eR ≪ 1 (the ring waves' wave number to first order), so its B₁ from
/// ±U falls as ≈ c(τK_eR)²: at ±0.1 m/s (τK_eR = 0.07 / 0.15 at R = 6.5 m)
/// near/far was 1.105 / 0.998, at ±0.0125 m/s (τK_eR = 0.009 / 0.019) it is
/// 0.992 / 0.986 on this mesh and 1.003 / 0.994 on 48 × 12 (the near field
/// moves < 2 % over the steps; `wigley_double_body_far_and_near_b1_mesh_study`,
/// docs/validation/bem.md). Tolerance 3 %: twice the coarse mesh's difference
/// of the two integrations, which falls with the mesh. An independent check
/// of the O(U) motion terms of both (the fixed cylinder above has none).
#[test]
fn double_body_far_and_near_b1_agree_on_the_free_wigley_hull() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    let (b, mut s) = wigley_case();
    s.settings.low_speed_basis_flow = BasisFlow::DoubleBody(FreeSurfaceMesh::default());
    for kl in [5.0, 8.0] {
        let omega = (kl / 10.0 * G).sqrt();
        let far = wave_drift_damping_far(&b, &s, omega, 180.0, 0.0125, &surface(6.5, 4.0)).expect("far");
        let near = wave_drift_damping(&b, &s, omega, 180.0, 0.0125).expect("near");
        let rel = near.b1[0] / far.b1[0];
        println!(
            "kL {kl}: B1 far {:.4e} near {:.4e}: near/far {rel:.4}",
            far.b1[0], near.b1[0]
        );
        assert!(far.b1[0] > 0.0, "kL {kl}: far B1 {}", far.b1[0]);
        assert!((rel - 1.0).abs() < 0.03, "kL {kl}: near/far {rel}");
    }
}

/// The fixed cylinder's double-body B₁ of
/// [`double_body_far_and_near_b1_agree_on_the_fixed_cylinder`] with the
/// default irregular-frequency lid in the O(τ) solve (dd18lid), at the same
/// regular frequency (KR = 1; the first irregular frequency is at KR ≈ 2.4):
/// far and near with and without the lid (study numbers in
/// docs/validation/bem.md).
#[test]
#[ignore = "study: the lid in the O(τ) solve on the fixed cylinder, seconds"]
fn double_body_b1_with_the_lid_on_the_fixed_cylinder_study() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    // DD18LID_CYL=n_θ,n_z,n_r (full circle, sides, bottom rings): the mesh
    let m: Vec<usize> = dd17j_env("DD18LID_CYL", "32,4,8")
        .into_iter()
        .map(|v| v as usize)
        .collect();
    let (plain, mut s) = cylinder_case(m[0], m[1], m[2]);
    let half =
        moorsim_mesh::generators::vertical_cylinder(1.0, 2.0, m[0], m[1], m[2], false, true).expect("mesh");
    let quarter = common::quarter(&half);
    let lid = moorsim_bem::lid::default_lid(&quarter, moorsim_bem::lid::default_panel_size_m(&quarter))
        .expect("lid");
    let lidded = BemBody::new(&quarter, Some(&lid)).expect("body with lid");
    s.settings.low_speed_basis_flow = BasisFlow::DoubleBody(FreeSurfaceMesh::default());
    s.settings.low_speed_lid = true;
    let omega = G.sqrt();
    for (name, b) in [("no lid", &plain), ("lid", &lidded)] {
        let far = wave_drift_damping_far(b, &s, omega, 180.0, 0.05, &surface(2.5, 3.0)).expect("far");
        let near = wave_drift_damping(b, &s, omega, 180.0, 0.05).expect("near");
        println!(
            "cylinder {m:?} {name}: B1 far {:.5e} near {:.5e} near/far {:.4}; mean drift (±U) far {:.5e} near {:.5e}",
            far.b1[0],
            near.b1[0],
            near.b1[0] / far.b1[0],
            0.5 * (far.drift_minus[0] + far.drift_plus[0]),
            0.5 * (near.drift_minus[0] + near.drift_plus[0])
        );
    }
}

/// Study (issue 17, dd18t): the thesis tanker's B₁ with the double-body flow
/// (`BasisFlow::DoubleBody`) by the far field (momentum flux through the
/// control cylinder of [`thesis_tanker_far_field_b1_report`]) and the near
/// field, over the speed step, R_F, the free-surface panel size and the hull
/// mesh. Environment (comma lists): `DD18T_W=0.69,0.88` (rad/s),
/// `DD18T_U=0.2` (m/s), `DD18T_RF=4` (waterline radii), `DD18T_PPW=8`,
/// `DD18T_MESH=36,8` (along, girth per half), `DD18T_CS=200,150,96,24`
/// (R, D, n_θ, n_depth), `DD18T_FAR=1`, `DD18T_NEAR=1` (0 skips). Report, not
/// tuned: Table 5.1 is 2.00 / 1.82 / 1.80 / 2.06 tf·s/m³ at 0.69 / 0.785 /
/// 0.88 / 0.974 rad/s. Run with `--ignored --exact … --nocapture`.
#[test]
#[ignore = "study: double-body B₁ far and near on the tanker, minutes per line"]
fn thesis_tanker_double_body_far_and_near_b1_study() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    let mesh = dd17j_env("DD18T_MESH", "36,8");
    let (b, mut s, _) = crate::forward_speed::tanker_case(mesh[0] as usize, mesh[1] as usize);
    // DD18T_LID=1: the default lid in the O(τ) solve (dd18lid, a study option)
    let b = if dd17j_env("DD18T_LID", "0")[0] > 0.0 {
        s.settings.low_speed_lid = true;
        tanker_with_lid(mesh[0] as usize, mesh[1] as usize)
    } else {
        b
    };
    let c = dd17j_env("DD18T_CS", "200,150,96,24");
    let cs = ControlSurface {
        radius_m: c[0],
        depth_m: c[1],
        n_theta: c[2] as usize,
        n_depth: c[3] as usize,
    };
    let (far_on, near_on) = (
        dd17j_env("DD18T_FAR", "1")[0] > 0.0,
        dd17j_env("DD18T_NEAR", "1")[0] > 0.0,
    );
    let tf = 9806.65;
    for w in dd17j_env("DD18T_W", "0.69,0.88") {
        for rf in dd17j_env("DD18T_RF", "4") {
            for ppw in dd17j_env("DD18T_PPW", "8") {
                let mut sb = s.clone();
                sb.settings.low_speed_basis_flow = BasisFlow::DoubleBody(FreeSurfaceMesh {
                    outer_radius_over_waterline: rf,
                    panels_per_wavelength: ppw,
                    ..FreeSurfaceMesh::default()
                });
                for u in dd17j_env("DD18T_U", "0.2") {
                    let mut line = format!("tanker {mesh:?} ω {w} R_F {rf} ppw {ppw} U ±{u}:");
                    if far_on {
                        let f = wave_drift_damping_far(&b, &sb, w, 180.0, u, &cs).expect("far");
                        line += &format!(
                            " far F(−U) {:.4e} F(+U) {:.4e} B1 {:.3} tf·s/m³;",
                            f.drift_minus[0],
                            f.drift_plus[0],
                            f.b1[0] / tf
                        );
                    }
                    if near_on {
                        let n = wave_drift_damping(&b, &sb, w, 180.0, u).expect("near");
                        line += &format!(
                            " near F(−U) {:.4e} F(+U) {:.4e} B1 {:.3} tf·s/m³;",
                            n.drift_minus[0],
                            n.drift_plus[0],
                            n.b1[0] / tf
                        );
                    }
                    println!("{line}");
                }
            }
        }
    }
}

/// The hull of [`crate::forward_speed::tanker_case`] with the default lid of
/// panels 310 m / `along` ([`thesis_tanker_irregular_frequency_study`]).
fn tanker_with_lid(along: usize, girth: usize) -> BemBody {
    let csv = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/data/wichers-tanker-offsets.csv"
    ))
    .expect("body plan");
    let table = moorsim_mesh::OffsetTable::from_csv(&csv, "tanker").expect("offsets");
    let half = moorsim_mesh::generators::offsets_hull(&table, along, girth, true).expect("mesh");
    let lid = moorsim_bem::lid::default_lid(&half, 310.0 / along as f64).expect("lid");
    BemBody::new(&half, Some(&lid)).expect("body with lid")
}

/// Study (issue 17, dd18t): the thesis tanker's irregular frequencies. The
/// O(τ) solve has no lid, and the interior Dirichlet problem of a box
/// L × B × T = 310 × 47.17 × 18.9 m has its (m, 1) eigenfrequencies at
/// ω² = gk coth kT, k = π√((m/L)² + (1/B)²): 0.879 / 0.888 / 0.902 / …
/// rad/s for m = 1, 2, 3, …, 0.972 at m = 6 — Table 5.1's 0.88 and 0.974. At
/// zero speed the same hull (36 × 8 per half, `DD18T_MESH`) without and with
/// the default lid at `DD18T_W` (rad/s): the near- and far-field (Kochin)
/// surge drift and B₁₁, B₃₃, B₅₅. Run with `--ignored --exact … --nocapture`.
#[test]
#[ignore = "study: the tanker's irregular frequencies at zero speed, a minute"]
fn thesis_tanker_irregular_frequency_study() {
    let mesh = dd17j_env("DD18T_MESH", "36,8");
    let (along, girth) = (mesh[0] as usize, mesh[1] as usize);
    let (plain, s, _) = crate::forward_speed::tanker_case(along, girth);
    let lidded = tanker_with_lid(along, girth);
    for w in dd17j_env("DD18T_W", "0.80,0.85,0.87,0.88,0.89,0.92,0.974") {
        for (name, b) in [("no lid", &plain), ("lid", &lidded)] {
            let r = moorsim_bem::solve_frequency(b, &s, w).expect("solve");
            println!(
                "tanker {mesh:?} ω {w} {name}: drift near {:.4e} far {:.4e} N/m², B11 {:.4e} B33 {:.4e} B55 {:.4e}",
                r.drift_near_field.expect("near")[0][0],
                r.drift_far_field.expect("far")[0][0],
                r.damping[0][0],
                r.damping[2][2],
                r.damping[4][4]
            );
        }
    }
}

/// Study (dd19m): the steady second-order potential's part of B₁
/// (`forward_speed::steady_second_order_b1`, docs/theory/bem.md §7) on the
/// bodies of [`double_body_hull_terms_b1_study`], against the near − far gaps
/// of that study (docs/validation/bem.md). `DD19M_CASES=hemisphere,cylinder,wigley`,
/// `DD19M_PPW` the free-surface mesh's panels per wavelength (default 8),
/// `DD19M_FIRST` its first ring over the waterline segment (default 0.5),
/// `DD19M_FINE=1` the hemisphere on 48 × 15 and the cylinder on 48 × (6 + 12)
/// per half. Run with `--ignored --nocapture`.
#[test]
#[ignore = "study: the steady second-order potential's B₁, a minute"]
fn steady_second_order_b1_study() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh, steady_second_order_b1};
    let cases = std::env::var("DD19M_CASES").unwrap_or_else(|_| "hemisphere,cylinder,wigley".into());
    let ppw = std::env::var("DD19M_PPW").map_or(8.0, |v| v.parse().expect("DD19M_PPW"));
    let fine = std::env::var("DD19M_FINE").is_ok_and(|v| v == "1");
    let first = std::env::var("DD19M_FIRST").map_or(0.5, |v| v.parse().expect("DD19M_FIRST"));
    let full = BasisFlow::DoubleBody(FreeSurfaceMesh {
        panels_per_wavelength: ppw,
        first_ring_over_segment: first,
        ..FreeSurfaceMesh::default()
    });
    let run = |name: &str, b: &BemBody, s: &AnalysisSpec, omega: f64| {
        let mut sb = s.clone();
        sb.settings.low_speed_basis_flow = full;
        let t = steady_second_order_b1(b, &sb, omega, 180.0).expect("term");
        println!(
            "{name} ω = {omega:.4}: ΔB1 x {:.4e} (free surface {:.4e}, hull {:.4e}); y {:.3e}; flux out of the hull {:.4e}, Stokes transport at the waterline {:.4e}",
            t.total[0], t.free_surface[0], t.hull[0], t.total[1], t.flux[0], t.flux[1]
        );
    };
    if cases.contains("hemisphere") {
        let (mut b, s) = hemisphere_case();
        if fine {
            let half = moorsim_mesh::generators::hemisphere(1.0, 48, 15, true).expect("mesh");
            b = BemBody::new(&common::quarter(&half), None).expect("body");
        }
        for kr in [1.0, 1.5] {
            run("hemisphere", &b, &s, (kr * G).sqrt());
        }
    }
    if cases.contains("cylinder") {
        let (b, s) = if fine {
            cylinder_case(48, 6, 12)
        } else {
            cylinder_case(32, 4, 8)
        };
        for kr in [0.6, 1.0, 1.5] {
            run("cylinder", &b, &s, (kr * G).sqrt());
        }
    }
    if cases.contains("wigley") {
        let (b, s) = wigley_case();
        for kl in [5.0, 8.0] {
            run("Wigley", &b, &s, (kl / 10.0 * G).sqrt());
        }
    }
}

/// Study (issue 17, session 17): the free Wigley hull's double-body B₁ far and
/// near over hull meshes and speed steps — the near field's excess over the
/// far field in surge at kL = 5 (1.105 on 32 × 8 at ±0.1 m/s) is the far
/// field's step, not the mesh ([`double_body_far_and_near_b1_agree_on_the_free_wigley_hull`];
/// docs/validation/bem.md). `DD20W_MESH=32,8,48,12` (pairs along, girth per half; `0` none),
/// `DD20W_KL=5,8`, `DD20W_U=0.1` (m/s), S at R = 6.5 m, D = 4 m. Run with
/// `--ignored --nocapture`.
#[test]
#[ignore = "study: the Wigley hull's far and near B₁ over meshes, minutes"]
fn wigley_double_body_far_and_near_b1_mesh_study() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    let meshes = dd17j_env("DD20W_MESH", "32,8,48,12");
    let u = dd17j_env("DD20W_U", "0.1")[0];
    for m in meshes.chunks_exact(2) {
        let (b, mut s) = crate::forward_speed::wigley_case_on_mesh(m[0] as usize, m[1] as usize);
        s.far_field_drift = true;
        s.settings.low_speed_basis_flow = BasisFlow::DoubleBody(FreeSurfaceMesh::default());
        for kl in dd17j_env("DD20W_KL", "5,8") {
            let omega = (kl / 10.0 * G).sqrt();
            let far = wave_drift_damping_far(&b, &s, omega, 180.0, u, &surface(6.5, 4.0)).expect("far");
            let near = wave_drift_damping(&b, &s, omega, 180.0, u).expect("near");
            println!(
                "Wigley {} × {} kL = {kl} U ±{u}: B1 far {:.4e} near {:.4e} (near/far {:.3}, near − far {:.1})",
                m[0],
                m[1],
                far.b1[0],
                near.b1[0],
                near.b1[0] / far.b1[0],
                near.b1[0] - far.b1[0]
            );
        }
    }
    // DD20W_HEMISPHERE=1: the floating hemisphere of [`hemisphere_case`] at
    // KR = 1 at the same step, S at R = 2.5 m
    if dd17j_env("DD20W_HEMISPHERE", "0")[0] > 0.0 {
        let (b, mut s) = hemisphere_case();
        s.settings.low_speed_basis_flow = BasisFlow::DoubleBody(FreeSurfaceMesh::default());
        let far = wave_drift_damping_far(&b, &s, G.sqrt(), 180.0, u, &surface(2.5, 3.0)).expect("far");
        let near = wave_drift_damping(&b, &s, G.sqrt(), 180.0, u).expect("near");
        println!(
            "hemisphere KR = 1 U ±{u}: B1 far {:.4e} near {:.4e} (near/far {:.3})",
            far.b1[0],
            near.b1[0],
            near.b1[0] / far.b1[0]
        );
    }
}
