//! The wave drift damping of a slow sway velocity, D_k2 = −∂X̄_k/∂V
//! (`velocity_dof` 1, issue 17), by the surge-velocity solve on the body
//! turned by −90° about z (`forward_speed::sway_velocity`): the turn's
//! conventions on an axisymmetric cylinder, Aranha's (1994) vector form
//! against ours, and the mirror relations of a Wigley hull with and without
//! its symmetry planes used.

#![allow(clippy::needless_range_loop)]

use moorsim_bem::BemBody;
use moorsim_bem::analysis::AnalysisSpec;
use moorsim_bem::control_surface::ControlSurface;
use moorsim_bem::forward_speed::{
    WaveDriftDamping, mean_drift_low_speed, sway_wave_drift_damping, sway_wave_drift_damping_far,
    wave_drift_damping, wave_drift_damping_far,
};

use crate::common;

const G: f64 = 9.81;

/// The fixed cylinder of the surge tests with 16 panels around: invariant
/// under a quarter turn.
fn fixed_cylinder() -> (BemBody, AnalysisSpec) {
    crate::forward_speed::fixed_cylinder(16, 2, 4)
}

fn rel(a: f64, b: f64, scale: f64) -> f64 {
    (a - b).abs() / scale
}

/// The zero-speed drift magnitude P(ω) > 0 along the wave direction of the
/// axisymmetric cylinder (head seas: X̄₁ = −P).
fn cylinder_drift(b: &BemBody, s: &AnalysisSpec, omega: f64) -> f64 {
    -mean_drift_low_speed(b, s, omega, 180.0, 0.0)
        .expect("zero speed")
        .near_field[0]
}

/// Aranha's vector form (moorsim_hydro::drift_damping::aranha_drift_damping)
/// for a sway velocity (α = 90°, β′ = β − α) on an axisymmetric body, whose
/// drift is P(ω)(cos β, sin β): [B₁₂, B₂₂] = (ω/g)[4 cos β′ P_i + ω cos β′
/// ∂P_i/∂ω − 2 sin β′ ∂P_i/∂β] with P₁ = P cos β, P₂ = P sin β.
fn aranha_sway(omega: f64, beta_deg: f64, p: f64, dp: f64) -> [f64; 2] {
    let beta = beta_deg.to_radians();
    let (sb, cb) = (beta - 90f64.to_radians()).sin_cos();
    let comps = [(beta.cos(), -beta.sin()), (beta.sin(), beta.cos())];
    comps.map(|(c, dc)| (omega / G) * (4.0 * cb * p * c + omega * cb * dp * c - 2.0 * sb * p * dc))
}

/// On the axisymmetric cylinder a quarter turn of the whole problem is the
/// same problem: the sway-velocity derivatives at heading β are the surge
/// ones at β − 90° turned back, D₂₂(β) = D₁₁(β − 90°), D₁₂(β) = −D₂₁(β − 90°),
/// D₆₂(β) = D₆₁(β − 90°) (asserted to 1e-6 of the largest: the turned
/// quarter mesh is the same 96 panels in another order and another stored
/// quarter, so only rounding and the LU are left). The conventions are
/// checked on their own too: the mean drift at ±V points along the waves
/// (β = 90°: +y), the encounter frequency of +V is ω₀ − kV sin β (the body
/// moving along +y), and D₁₂(180°) = 0 by the port/starboard mirror.
///
/// Aranha's vector form against ours (printed, and the signs asserted): with
/// the velocity along the waves (β = 90°) our D₂₂ is the surge one of head
/// seas (ratio 0.55–0.71 of Aranha on the cylinder, docs/validation/bem.md:
/// our uniform stream φ̄ = 0 leaves out the double-body flow's share);
/// across them (β = 180°) Aranha has no frequency term, B₂₂ = 2ωP/g (the
/// turning of the energy flux alone), and obliquely (β = 135°) both.
/// 10 low-speed solves and 3 zero-speed ones on 24 stored panels.
#[test]
fn cylinder_sway_velocity_is_the_turned_surge_velocity_and_against_aranha() {
    let (b, s) = fixed_cylinder();
    let (omega, u) = (G.sqrt(), 0.05); // KR = 1
    let k = omega * omega / G;
    let sway = |beta: f64| sway_wave_drift_damping(&b, &s, omega, beta, u).expect("sway");
    let surge = |beta: f64| wave_drift_damping(&b, &s, omega, beta, u).expect("surge");
    let pairs: [(WaveDriftDamping, WaveDriftDamping); 2] =
        [(sway(90.0), surge(0.0)), (sway(180.0), surge(90.0))];
    for (w, d) in &pairs {
        let big = d.b1.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        println!(
            "sway β {}: D·2 {:?}; surge β {}: D·1 {:?}",
            w.heading_deg, w.b1, d.heading_deg, d.b1
        );
        for (ours, turned) in [(w.b1[1], d.b1[0]), (w.b1[0], -d.b1[1]), (w.b1[5], d.b1[5])] {
            assert!(
                rel(ours, turned, big) < 1e-6,
                "β {}: {ours} vs {turned}",
                w.heading_deg
            );
        }
        let beta = w.heading_deg.to_radians();
        let mean: Vec<f64> = (0..2)
            .map(|c| 0.5 * (w.drift_plus[c] + w.drift_minus[c]))
            .collect();
        let along = mean[0] * beta.cos() + mean[1] * beta.sin();
        let across = -mean[0] * beta.sin() + mean[1] * beta.cos();
        assert!(
            along > 0.0 && across.abs() < 1e-6 * along,
            "β {}: drift {mean:?}",
            w.heading_deg
        );
        let expect = omega - k * u * beta.sin();
        assert!((w.encounter_omega_rad_s[1] - expect).abs() < 1e-12 * omega);
    }
    let w180 = &pairs[1].0;
    assert!(
        w180.b1[0].abs() < 1e-6 * w180.b1[1].abs(),
        "D12(180°) = {}",
        w180.b1[0]
    );
    // Aranha from our own zero-speed drift, dP/dω by ±2 % of ω
    let p = cylinder_drift(&b, &s, omega);
    let h = 0.02 * omega;
    let dp = (cylinder_drift(&b, &s, omega + h) - cylinder_drift(&b, &s, omega - h)) / (2.0 * h);
    let w135 = sway(135.0);
    for w in [&pairs[0].0, w180, &w135] {
        let a = aranha_sway(omega, w.heading_deg, p, dp);
        println!(
            "cylinder KR 1, sway velocity, β {}: ours D12 {:.4e} D22 {:.4e}; Aranha {:.4e} {:.4e}; ratio D22 {:.3}",
            w.heading_deg,
            w.b1[0],
            w.b1[1],
            a[0],
            a[1],
            w.b1[1] / a[1]
        );
        assert!(
            w.b1[1] > 0.0 && a[1] > 0.0,
            "β {}: D22 {} Aranha {}",
            w.heading_deg,
            w.b1[1],
            a[1]
        );
    }
    let a135 = aranha_sway(omega, 135.0, p, dp);
    assert!(
        w135.b1[0] * a135[0] > 0.0,
        "D12(135°) {} Aranha {}",
        w135.b1[0],
        a135[0]
    );
}

/// A Wigley hull (L = 10 m, B = 1 m, T = 0.625 m, free on soft springs,
/// 12 × 3 panels per half, kL = 8): the port/starboard mirror gives D₁₂(β)
/// = −D₁₂(−β), D₂₂(β) = D₂₂(−β), D₆₂(β) = D₆₂(−β), the fore–aft mirror
/// D₁₂(β) = −D₁₂(180° − β), D₂₂(β) = D₂₂(180° − β), D₆₂(β) = −D₆₂(180° − β).
/// Asserted, each to 1e-6 of the largest derivative (rounding and the LU):
/// the half mesh (y = 0 used, which the turn makes x = 0) against the full
/// mesh (no symmetry used) at 135°; the port/starboard relation on the full
/// mesh (135° against 225°: after the turn a reversal of the stream, which
/// no symmetry of the representation gives); the fore–aft one on the quarter
/// mesh (45° against 135°: both planes used, the turned stored quarter
/// mirrored back onto y′ ≥ 0, `BemBody::quarter_turned`). The fore–aft
/// relation is not asserted on the half mesh: its panels are fore–aft
/// symmetric only up to the discretisation (the zero-speed near field on the
/// fixed 16 × 4 hull 0.8 % off at oblique headings since the warped quads'
/// centroids are order-independent, 15 % before), and the free hull is near
/// roll resonance at kL = 8 (roll RAO ≈ 7 rad/m), which amplifies it
/// (docs/validation/bem.md). 12 low-speed solves on 18–72 panels.
#[test]
fn wigley_sway_velocity_mirror_relations_with_and_without_symmetry() {
    let (_, s) = crate::forward_speed::wigley_case();
    let half = moorsim_mesh::generators::wigley(10.0, 1.0, 0.625, 12, 3, true).expect("mesh");
    let bh = BemBody::new(&half, None).expect("half");
    let bf = BemBody::new(&half.full(), None).expect("full");
    let bq = BemBody::new(&common::quarter(&half), None).expect("quarter");
    let omega = (0.8 * G).sqrt(); // kL = 8
    let d = |b: &BemBody, beta: f64| sway_wave_drift_damping(b, &s, omega, beta, 0.1).expect("sway").b1;
    let (h135, f135, f225) = (d(&bh, 135.0), d(&bf, 135.0), d(&bf, 225.0));
    let (q45, q135) = (d(&bq, 45.0), d(&bq, 135.0));
    let big = h135.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    println!("Wigley kL 8, D·2: half 135° {h135:?}\n full 135° {f135:?}\n full 225° {f225:?}");
    println!(" quarter 45° {q45:?}\n quarter 135° {q135:?}");
    let port_starboard = [-1.0, 1.0, 1.0, 1.0, 1.0, 1.0];
    let fore_aft = [-1.0, 1.0, 1.0, 1.0, 1.0, -1.0];
    for c in [0, 1, 5] {
        assert!(rel(h135[c], f135[c], big) < 1e-6, "half vs full, 135°, k {c}");
        assert!(
            rel(f135[c], port_starboard[c] * f225[c], big) < 1e-6,
            "port/starboard k {c}"
        );
        let big_q = q135.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        assert!(rel(q45[c], fore_aft[c] * q135[c], big_q) < 1e-6, "fore-aft k {c}");
    }
}

/// The far field of the sway stream (`sway_wave_drift_damping_far`) on the
/// fixed cylinder of [`cylinder_sway_velocity_is_the_turned_surge_velocity_and_against_aranha`]
/// is the surge one turned back: D₂₂(90°) = D₁₁(0°), D₁₂(90°) = −D₂₁(0°),
/// to 1e-6 of the largest (the same 96 panels in another order, the control
/// surface invariant under the turn). 4 low-speed solves on 24 stored panels.
#[test]
fn cylinder_sway_far_field_is_the_turned_surge_far_field() {
    let (b, mut s) = fixed_cylinder();
    s.far_field_drift = true;
    let cs = ControlSurface {
        radius_m: 2.5,
        depth_m: 3.0,
        n_theta: 64,
        n_depth: 16,
    };
    let (omega, u) = (G.sqrt(), 0.05);
    let w = sway_wave_drift_damping_far(&b, &s, omega, 90.0, u, &cs).expect("sway far");
    let d = wave_drift_damping_far(&b, &s, omega, 0.0, u, &cs).expect("surge far");
    println!(
        "far: sway β 90 D·2 {:?}; surge β 0 D·1 {:?}",
        &w.b1[..2],
        &d.b1[..2]
    );
    let big = d.b1[0].abs().max(d.b1[1].abs());
    assert!(rel(w.b1[1], d.b1[0], big) < 1e-6, "{} vs {}", w.b1[1], d.b1[0]);
    assert!(rel(w.b1[0], -d.b1[1], big) < 1e-6, "{} vs {}", w.b1[0], -d.b1[1]);
}

/// Aranha's (1994) vector form of a slow velocity along `alpha_deg` (0
/// surge, 90° sway) from our zero-speed near-field drift P_k(ω, β), k = 1,
/// 2, 6: (ω/g)[4 cos β′ P_k + ω cos β′ ∂P_k/∂ω − 2 sin β′ ∂P_k/∂β], β′ =
/// β − α (`moorsim_hydro::aranha_drift_damping`), the derivatives by
/// central differences at ±2 % of ω and ±2°.
fn aranha_vector(b: &BemBody, s: &AnalysisSpec, omega: f64, beta_deg: f64, alpha_deg: f64) -> [f64; 3] {
    let p = |w: f64, beta: f64| {
        let f = mean_drift_low_speed(b, s, w, beta, 0.0)
            .expect("zero speed")
            .near_field;
        [f[0], f[1], f[5]]
    };
    let (h, db) = (0.02 * omega, 2.0);
    let (p0, pw, mw, pb, mb) = (
        p(omega, beta_deg),
        p(omega + h, beta_deg),
        p(omega - h, beta_deg),
        p(omega, beta_deg + db),
        p(omega, beta_deg - db),
    );
    let (sb, cb) = (beta_deg - alpha_deg).to_radians().sin_cos();
    std::array::from_fn(|k| {
        let dp_dw = (pw[k] - mw[k]) / (2.0 * h);
        let dp_db = (pb[k] - mb[k]) / (2.0 * db.to_radians());
        (omega / G) * (4.0 * cb * p0[k] + omega * cb * dp_dw - 2.0 * sb * dp_db)
    })
}

/// Study (issue 17, dd21v): are the sway derivatives the database stores,
/// D₁₂, D₂₂, D₆₂ = −∂X̄_k/∂V, mesh-converged on hulls with sharp ends (the
/// cross stream turns round the stems and the keel, where the double-body
/// m-terms are not integrable: docs/theory/bem.md §7)? Beside them the surge
/// ones D₁₁, D₂₁, D₆₁ (the stream meets the stems head-on), the near field
/// at the step `DD21V_U`, and the far field (x, y forces) at a step that
/// keeps τK_eR ≤ 0.02 at the control surface (τ = Uω/g; the smaller of
/// `DD21V_U` and that). Environment: `DD21V_CASE=wigley` (the free Wigley
/// hull of `wigley_case_on_mesh`, S at R = 6.5 m, D = 4 m) or `tanker`
/// (`tanker_case`, S at R = 200 m, D = 150 m, 96 × 24); `DD21V_MESH` (pairs
/// along, girth per half; default 32,8,48,12 / 24,6,36,8); `DD21V_W`
/// (rad/s; default kL = 5, 8 / 0.69, 0.88 rad/s); `DD21V_BETA=180,135`;
/// `DD21V_U` (m/s; 0.0125 / 0.025); `DD21V_BASIS=1` (double body with its
/// free-surface forcing, the default) or `0` (the uniform stream);
/// `DD21V_FAR=1` (0 skips the far field), `DD21V_SURGE=1`, `DD21V_SWAY=1`
/// (0 skips the surge / the sway near field), `DD21V_ARANHA=0` (1: Aranha's
/// vector form from the zero-speed drift, [`aranha_vector`]). Numbers: docs/validation/bem.md (dd21v). Run with
/// `--ignored --exact … --nocapture`.
#[test]
#[ignore = "study: the sway derivatives over meshes, minutes per mesh"]
fn sway_derivatives_mesh_convergence_study() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    let env = crate::forward_speed_far::dd17j_env;
    let tanker = std::env::var("DD21V_CASE").is_ok_and(|c| c == "tanker");
    let (mesh_default, w_default, u_default) = if tanker {
        ("24,6,36,8", "0.69,0.88".to_string(), "0.025")
    } else {
        let w = |kl: f64| (kl / 10.0 * G).sqrt();
        ("32,8,48,12", format!("{},{}", w(5.0), w(8.0)), "0.0125")
    };
    let cs = if tanker {
        ControlSurface {
            radius_m: 200.0,
            depth_m: 150.0,
            n_theta: 96,
            n_depth: 24,
        }
    } else {
        ControlSurface {
            radius_m: 6.5,
            depth_m: 4.0,
            n_theta: 64,
            n_depth: 16,
        }
    };
    let u = env("DD21V_U", u_default)[0];
    let on = |name: &str| env(name, "1")[0] > 0.0;
    let (far_on, surge_on) = (on("DD21V_FAR"), on("DD21V_SURGE"));
    let basis = if on("DD21V_BASIS") {
        BasisFlow::DoubleBody(FreeSurfaceMesh::default())
    } else {
        BasisFlow::Uniform
    };
    for m in env("DD21V_MESH", mesh_default).chunks_exact(2) {
        let (along, girth) = (m[0] as usize, m[1] as usize);
        let (b, mut s) = if tanker {
            let (b, s, _) = crate::forward_speed::tanker_case(along, girth);
            (b, s)
        } else {
            crate::forward_speed::wigley_case_on_mesh(along, girth)
        };
        s.far_field_drift = true;
        s.settings.low_speed_basis_flow = basis;
        for omega in env("DD21V_W", &w_default) {
            let k = omega * omega / G;
            let u_far = u.min(0.02 * G / (omega * k * cs.radius_m));
            for beta in env("DD21V_BETA", "180,135") {
                let label = format!(
                    "{} {along} × {girth} ω {omega:.4} β {beta}",
                    if tanker { "tanker" } else { "Wigley" }
                );
                if on("DD21V_SWAY") {
                    let sway = sway_wave_drift_damping(&b, &s, omega, beta, u).expect("sway").b1;
                    println!(
                        "{label} U ±{u}: sway near D12 {:.4e} D22 {:.4e} D62 {:.4e}",
                        sway[0], sway[1], sway[5]
                    );
                }
                if env("DD21V_ARANHA", "0")[0] > 0.0 {
                    let (sway, surge) = (
                        aranha_vector(&b, &s, omega, beta, 90.0),
                        aranha_vector(&b, &s, omega, beta, 0.0),
                    );
                    println!(
                        "{label}: Aranha sway D12 {:.4e} D22 {:.4e} D62 {:.4e}; surge D11 {:.4e} D21 {:.4e} D61 {:.4e}",
                        sway[0], sway[1], sway[2], surge[0], surge[1], surge[2]
                    );
                }
                if surge_on {
                    let d = wave_drift_damping(&b, &s, omega, beta, u).expect("surge").b1;
                    println!(
                        "{label} U ±{u}: surge near D11 {:.4e} D21 {:.4e} D61 {:.4e}",
                        d[0], d[1], d[5]
                    );
                }
                if far_on {
                    let f = sway_wave_drift_damping_far(&b, &s, omega, beta, u_far, &cs)
                        .expect("far")
                        .b1;
                    print!(
                        "{label} U ±{u_far:.4}: sway far D12 {:.4e} D22 {:.4e}",
                        f[0], f[1]
                    );
                    if surge_on {
                        let d = wave_drift_damping_far(&b, &s, omega, beta, u_far, &cs)
                            .expect("far")
                            .b1;
                        print!("; surge far D11 {:.4e} D21 {:.4e}", d[0], d[1]);
                    }
                    println!();
                }
            }
        }
    }
}
