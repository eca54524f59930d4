//! Low forward speed to O(τ) (issue 17): the zero-speed limit and the
//! fore–aft symmetry of the O(U) radiation coefficients (Timman–Newman
//! printed), on the floating hemisphere R = 1 m in deep water (the mesh of
//! tests/hemisphere.rs).

#![allow(clippy::needless_range_loop)]

use moorsim_bem::analysis::{AnalysisSpec, solve_frequency};
use moorsim_bem::forward_speed::solve_low_speed;
use moorsim_bem::{BemBody, SolverSettings};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::generators::hemisphere;
use std::f64::consts::PI;

use crate::common;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

/// The floating hemisphere R = 1 m with soft horizontal springs (shared
/// with tests/forward_speed_far.rs).
/// A fixed truncated vertical cylinder R = 1 m, T = 2 m (`n_theta` panels
/// around, `n_r` on the bottom, `n_z` down), quarter mesh, deep water, held by
/// stiff springs in every DOF (motions ~1e-8 of the wave), with the
/// near-field drift.
pub(crate) fn fixed_cylinder(n_theta: usize, n_r: usize, n_z: usize) -> (BemBody, AnalysisSpec) {
    let half =
        moorsim_mesh::generators::vertical_cylinder(1.0, 2.0, n_theta, n_r, n_z, false, true).expect("mesh");
    let b = BemBody::new(&common::quarter(&half), None).expect("body");
    let mut s = spec();
    s.near_field_drift = true;
    s.external_stiffness = [[0.0; 6]; 6];
    for i in 0..6 {
        s.external_stiffness[i][i] = 1.0e12;
    }
    (b, s)
}

pub(crate) fn spec() -> AnalysisSpec {
    let mass = RHO * 2.0 / 3.0 * PI;
    let mut m = [[0.0; 6]; 6];
    for i in 0..3 {
        m[i][i] = mass;
    }
    for i in 3..6 {
        m[i][i] = 0.4 * mass;
    }
    let mut c = [[0.0; 6]; 6];
    c[2][2] = RHO * G * PI;
    c[3][3] = RHO * G * PI / 4.0;
    c[4][4] = c[3][3];
    let mut k = [[0.0; 6]; 6];
    k[0][0] = 1.0e3;
    k[1][1] = 1.0e3;
    k[5][5] = 1.0e3;
    AnalysisSpec {
        water: Water {
            depth: WaterDepth::Infinite,
            rho_kg_m3: RHO,
            g_m_s2: G,
        },
        omega_rad_s: vec![],
        headings_deg: vec![180.0],
        mass_matrix: m,
        hydrostatic_stiffness: c,
        external_damping: [[0.0; 6]; 6],
        external_stiffness: k,
        cog_m: [0.0; 3],
        far_field_drift: false,
        near_field_drift: false,
        limits: false,
        // The uniform stream, not the library's default double-body flow: the
        // tests built on this spec check the uniform-stream model's own
        // properties (its waterline Timman–Newman defect, exact mirror
        // symmetries to 1e-6, which the double body's compressed sheet meets
        // only to its field tolerance, 1.4e-5 observed); the double-body
        // tests set their basis flow explicitly.
        settings: SolverSettings {
            low_speed_basis_flow: moorsim_bem::forward_speed::BasisFlow::Uniform,
            ..SolverSettings::default()
        },
    }
}

pub(crate) fn body() -> BemBody {
    let half = hemisphere(1.0, 32, 10, true).expect("mesh");
    BemBody::new(&common::quarter(&half), None).expect("body")
}

/// U = 0 is today's zero-speed solution: the same matrices and solve, so the
/// only differences are rounding (1e-9 relative).
#[test]
fn zero_speed_is_the_zero_speed_solution() {
    let b = body();
    let s = spec();
    let omega = 3.0;
    let low = solve_low_speed(&b, &s, omega, 180.0, 0.0).expect("low speed");
    let zero = solve_frequency(&b, &s, omega).expect("zero speed");
    assert_eq!(low.tau, 0.0);
    for i in 0..6 {
        for j in 0..6 {
            let scale = zero.added_mass[i][i].abs().max(1.0);
            assert!((low.added_mass[i][j] - zero.added_mass[i][j]).abs() < 1e-9 * scale);
            assert!((low.damping[i][j] - zero.damping[i][j]).abs() < 1e-9 * scale * omega);
        }
        let x = zero.excitation[0][i];
        assert!((low.excitation[i] - x).norm() < 1e-9 * x.norm().max(1.0), "X{i}");
    }
}

/// Fore–aft symmetry: for a body symmetric about x = 0, reversing U is the
/// mirror image x → −x, so a_kj(U) = ±a_kj(−U) with the sign of the product of
/// the x-parities of modes k and j (surge, pitch and yaw odd in x; sway, heave
/// and roll even). Hence ∂a_kj/∂U, ∂b_kj/∂U vanish between modes
/// of the same x-parity and may be non-zero only between opposite ones. Asserted
/// at 1e-6 of the largest O(U) coupling (the mesh is exactly symmetric, so only
/// rounding is left).
///
/// Timman & Newman (1962), a_kj(U) = a_jk(−U), is printed, not asserted: with
/// the uniform stream (φ̄ = 0) the m-terms and the convective pressure are not
/// consistent on a bluff body (the stream crosses the hull, Tuck's theorem does
/// not hold: on the hemisphere n₅ = 0 so a₅₃ = 0 while the m-term gives a₃₅ ≠ 0),
/// and the hull-only source representation has no waterline integral (A.25).
/// See docs/validation/bem.md.
#[test]
fn fore_aft_symmetry_and_timman_newman() {
    let b = body();
    let s = spec();
    let low = solve_low_speed(&b, &s, 3.0, 180.0, 0.2).expect("low speed");
    // x-parity of the mode's generalised normal under x → −x: n₁ odd, n₂, n₃
    // even, (x × n)₁ even, (x × n)₂, (x × n)₃ odd
    let odd = [true, false, false, false, true, true];
    for (name, m, wl) in [
        ("dA/dU", low.added_mass_d_speed, low.added_mass_d_speed_waterline),
        ("dB/dU", low.damping_d_speed, low.damping_d_speed_waterline),
    ] {
        let big = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        println!("{name} (max {big:.4e}), relative:");
        for i in 0..6 {
            println!("  {:?}", m[i].map(|v| (v / big * 1e4).round() / 1e4));
        }
        let tn = timman_newman_residual(&m);
        let defect = (0..6)
            .flat_map(|i| (0..6).map(move |j| (i, j)))
            .fold(0.0f64, |a, (i, j)| a.max((m[i][j] + m[j][i] - wl[i][j]).abs()));
        let wl_big = wl.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        println!(
            "{name}: Timman–Newman residual max |m_kj + m_jk| = {:.4} of the largest entry; \
             waterline prediction max {:.4}; residual − prediction {:.2e}",
            tn / big,
            wl_big / big,
            defect / big
        );
        assert!(big > 0.0);
        // Timman–Newman with the uniform stream: m_kj + m_jk is the waterline
        // integral of the free-surface condition (docs/theory/bem.md §7),
        // computed independently from the zero-speed potentials on the
        // waterline. Observed 1.2e-2 (A) and 3.5e-2 (B) of the largest entry;
        // 5e-2 allows the midpoint rule on 64 waterline segments and the
        // one-point G₁ rule (h/R ≈ 0.1, errors O(h)).
        assert!(
            defect < 5e-2 * big,
            "{name}: Timman–Newman defect − waterline = {defect}"
        );
        for i in 0..6 {
            for j in 0..6 {
                if odd[i] == odd[j] {
                    assert!(m[i][j].abs() < 1e-6 * big, "{name}[{i}][{j}] = {}", m[i][j]);
                }
            }
        }
    }
}

/// The O(τ) solve with the default irregular-frequency lid (dd18lid, dd19lid;
/// the lid rows of the σ₁ solve those of the zero-speed solve, the G₁ part as
/// panel means near z = 0, docs/theory/bem.md §7; the study option
/// `SolverSettings::low_speed_lid`, refused without it) on the hemisphere of
/// [`fore_aft_symmetry_and_timman_newman`] at the same regular frequency
/// (KR = 0.92): at U = 0 it is the zero-speed solve with the lid (rounding,
/// 1e-9); at U = 0.2 m/s the fore–aft symmetry holds with the lid (1e-6 of the
/// largest O(U) coupling, rounding: the lid is fore–aft symmetric too); the
/// Timman–Newman defect less the waterline integral is 1.1e-2 (A) / 9.6e-3 (B)
/// of the largest entry with the lid against 3.2e-3 / 1.6e-2 without (asserted
/// < 2e-2; session 15's lid rows gave 0.14 / 0.063), and the lid moves ∂A/∂U,
/// ∂B/∂U by 1.3e-2 / 3.9e-2 of their largest entry (asserted < 5e-2; was 0.10;
/// the zero-speed A, B move by 8.6e-3).
#[test]
fn the_lid_in_the_o_tau_solve_on_the_hemisphere() {
    let half = hemisphere(1.0, 32, 10, true).expect("mesh");
    let quarter = common::quarter(&half);
    let lid = moorsim_bem::lid::default_lid(&quarter, moorsim_bem::lid::default_panel_size_m(&quarter))
        .expect("lid");
    let lidded = BemBody::new(&quarter, Some(&lid)).expect("body with lid");
    let mut s = spec();
    let omega = 3.0;
    assert!(
        solve_low_speed(&lidded, &s, omega, 180.0, 0.2).is_err(),
        "a lid is refused by default"
    );
    s.settings.low_speed_lid = true;
    let at_rest = solve_low_speed(&lidded, &s, omega, 180.0, 0.0).expect("low speed, U = 0");
    let zero = solve_frequency(&lidded, &s, omega).expect("zero speed");
    let zero_plain = solve_frequency(&body(), &s, omega).expect("zero speed, no lid");
    let big0 = zero
        .added_mass
        .iter()
        .flatten()
        .fold(0.0f64, |a, v| a.max(v.abs()));
    let mut cost0 = 0.0f64;
    for i in 0..6 {
        for j in 0..6 {
            assert!((at_rest.added_mass[i][j] - zero.added_mass[i][j]).abs() < 1e-9 * big0);
            assert!((at_rest.damping[i][j] - zero.damping[i][j]).abs() < 1e-9 * big0 * omega);
            cost0 = cost0
                .max((zero.added_mass[i][j] - zero_plain.added_mass[i][j]).abs() / big0)
                .max((zero.damping[i][j] - zero_plain.damping[i][j]).abs() / (big0 * omega));
        }
    }
    let with = solve_low_speed(&lidded, &s, omega, 180.0, 0.2).expect("low speed, lid");
    let without = solve_low_speed(&body(), &s, omega, 180.0, 0.2).expect("low speed");
    let odd = [true, false, false, false, true, true];
    for (name, m1, m0) in [
        ("dA/dU", with.added_mass_d_speed, without.added_mass_d_speed),
        ("dB/dU", with.damping_d_speed, without.damping_d_speed),
    ] {
        let big = m0.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        let mut diff = 0.0f64;
        for i in 0..6 {
            for j in 0..6 {
                diff = diff.max((m1[i][j] - m0[i][j]).abs());
                if odd[i] == odd[j] {
                    assert!(
                        m1[i][j].abs() < 1e-6 * big,
                        "{name}[{i}][{j}] = {} with the lid",
                        m1[i][j]
                    );
                }
            }
        }
        println!(
            "hemisphere {name}: max |lid − no lid| {:.3e} of the largest entry (zero speed: {cost0:.3e})",
            diff / big
        );
        let wl = if name == "dA/dU" {
            with.added_mass_d_speed_waterline
        } else {
            with.damping_d_speed_waterline
        };
        let defect = (0..36).fold(0.0f64, |a, n| {
            let (i, j) = (n / 6, n % 6);
            a.max((m1[i][j] + m1[j][i] - wl[i][j]).abs())
        });
        println!(
            "hemisphere {name} with the lid: Timman–Newman defect − waterline {:.3e} of the largest entry; [2][0] {:.4} / {:.4}",
            defect / big,
            m0[2][0] / big,
            m1[2][0] / big
        );
        // dd19lid: the identity holds with the lid at the lid-less level
        // (observed 1.1e-2 (A) / 9.6e-3 (B) against 3.2e-3 / 1.6e-2 without;
        // session 15's lid rows and centroid G₁: 0.14 / 0.063), and the lid
        // moves ∂A/∂U, ∂B/∂U by 1.3e-2 / 3.9e-2 of the largest entry (was 0.10)
        assert!(
            defect < 2e-2 * big,
            "{name}: Timman–Newman defect − waterline {} with the lid",
            defect / big
        );
        assert!(
            diff < 5e-2 * big,
            "{name}: the lid moves the O(τ) coefficients by {}",
            diff / big
        );
    }
}

/// The same on a slender Wigley hull (L = 10 m, B = 1 m, T = 0.625 m), where
/// the uniform stream nearly follows the hull: the Timman–Newman residual
/// against its waterline prediction as on the hemisphere (docs/validation/bem.md); the fore–aft
/// symmetry is asserted at 1e-4 of the largest entry (the entries that vanish by
/// symmetry come out at up to 1.05e-5 of it here (∂B₅₆/∂U), not at rounding
/// level: a small port–starboard asymmetry that is not explained yet, three
/// orders below the couplings in question).
///
/// The same with the double-body flow's hull terms (`BasisFlow::DoubleBodyHullTerms`,
/// dd17i): the m-terms change, but they enter the hull condition and Tuck's
/// force alike, so by zero-speed reciprocity their part stays antisymmetric
/// and the residual is still the G₁ part's waterline integral (a consistency
/// check of the two places, not a physical one: the free-surface terms that
/// should cancel the waterline integral are not in the model).
#[test]
fn wigley_hull_timman_newman_residual() {
    use moorsim_bem::forward_speed::BasisFlow;
    for basis in [BasisFlow::Uniform, BasisFlow::DoubleBodyHullTerms] {
        wigley_timman_newman(basis);
    }
}

/// Study (dd17j): Timman–Newman with the double-body flow in the hull terms
/// and the free-surface condition (`BasisFlow::DoubleBody`), on the Wigley
/// hull of [`wigley_hull_timman_newman_residual`]: with W·ν = 0 at the
/// waterline the waterline integral of the G₁ part should be cancelled by the
/// free-surface forcing's (docs/theory/bem.md §7). Prints the residual
/// max |m_kj + m_jk| per R_F. Run with `--ignored --nocapture`.
#[test]
#[ignore = "study: Timman–Newman with the double-body free-surface forcing"]
fn wigley_hull_timman_newman_double_body_study() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    let half = moorsim_mesh::generators::wigley(10.0, 1.0, 0.625, 24, 6, true).expect("mesh");
    let b = BemBody::new(&common::quarter(&half), None).expect("body");
    let omega = (0.4 * G).sqrt();
    for rf in [2.0, 4.0, 8.0] {
        let mut s = spec();
        for i in 0..3 {
            s.mass_matrix[i][i] = RHO * 10.0 * 0.625 * 4.0 / 9.0;
        }
        s.settings.low_speed_basis_flow = BasisFlow::DoubleBody(FreeSurfaceMesh {
            outer_radius_over_waterline: rf,
            ..FreeSurfaceMesh::default()
        });
        let low = solve_low_speed(&b, &s, omega, 180.0, 0.3).expect("low speed");
        for (name, m) in [("dA/dU", low.added_mass_d_speed), ("dB/dU", low.damping_d_speed)] {
            let big = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
            let tn = timman_newman_residual(&m);
            println!(
                "Wigley double-body R_F {rf} {name}: Timman–Newman residual {:.4} of the largest entry",
                tn / big
            );
            for i in 0..6 {
                println!(
                    "  {:?}",
                    (0..6)
                        .map(|j| ((m[i][j] + m[j][i]) / big * 1e4).round() / 1e4)
                        .collect::<Vec<_>>()
                );
            }
        }
    }
}

/// Timman–Newman with the double-body flow in the hull terms and the
/// free-surface condition (`BasisFlow::DoubleBody`, default free-surface mesh
/// R_F = 8 r_wl): W·ν = 0 at the waterline, so the G₁ part's waterline integral
/// (the residual of the uniform stream, 0.157 (A) and 0.265 (B) of the largest
/// entry on this hull, of the hull terms alone 0.177 / 0.271) is cancelled by
/// the free-surface forcing's. Observed residual max |m_kj + m_jk| 6.2e-3 (A),
/// 6.2e-3 (B) of the largest entry (6.6e-3 / 7.3e-3 before the far rings'
/// angular step and the compressed sheet, dd18s; 3.0e-3 / 4.5e-3 before the
/// sheet's panels were set per ring, dd17l); over R_F = 2 / 4 / 8 r_wl (the study above)
/// ≤ 1.6e-2 (A), 3.3e-2 (B): asserted < 5e-2, a factor 3–5 below the
/// waterline integral it removes.
#[test]
fn wigley_hull_timman_newman_holds_with_the_double_body_free_surface() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    let half = moorsim_mesh::generators::wigley(10.0, 1.0, 0.625, 24, 6, true).expect("mesh");
    let b = BemBody::new(&common::quarter(&half), None).expect("body");
    let mut s = spec();
    for i in 0..3 {
        s.mass_matrix[i][i] = RHO * 10.0 * 0.625 * 4.0 / 9.0;
    }
    s.settings.low_speed_basis_flow = BasisFlow::DoubleBody(FreeSurfaceMesh::default());
    let low = solve_low_speed(&b, &s, (0.4 * G).sqrt(), 180.0, 0.3).expect("low speed");
    for (name, m) in [("dA/dU", low.added_mass_d_speed), ("dB/dU", low.damping_d_speed)] {
        let big = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        let tn = timman_newman_residual(&m);
        assert!(
            tn < 5e-2 * big,
            "{name}: Timman–Newman residual {} of the largest entry",
            tn / big
        );
    }
}

/// The O(τ) solve with the default irregular-frequency lid (dd18lid,
/// `SolverSettings::low_speed_lid`) on the Wigley hull of
/// [`wigley_hull_timman_newman_holds_with_the_double_body_free_surface`] at the
/// same regular frequency (K L = 4, below the hull's first irregular
/// frequency): Timman–Newman holds with the lid as without (asserted < 5e-2
/// of the largest entry, as there; observed 7.3e-3 (A) / 8.3e-3 (B) against
/// 6.2e-3 / 6.2e-3 without the lid), and ∂A/∂U, ∂B/∂U move by 1.8e-2 / 2.7e-3
/// of their largest entry with the lid (printed).
#[test]
fn wigley_hull_timman_newman_holds_with_the_lid_in_the_o_tau_solve() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    let half = moorsim_mesh::generators::wigley(10.0, 1.0, 0.625, 24, 6, true).expect("mesh");
    let quarter = common::quarter(&half);
    let lid = moorsim_bem::lid::default_lid(&quarter, moorsim_bem::lid::default_panel_size_m(&quarter))
        .expect("lid");
    let mut s = spec();
    for i in 0..3 {
        s.mass_matrix[i][i] = RHO * 10.0 * 0.625 * 4.0 / 9.0;
    }
    s.settings.low_speed_basis_flow = BasisFlow::DoubleBody(FreeSurfaceMesh::default());
    s.settings.low_speed_lid = true;
    let mut out = Vec::new();
    for lid in [None, Some(&lid)] {
        let b = BemBody::new(&quarter, lid).expect("body");
        out.push(solve_low_speed(&b, &s, (0.4 * G).sqrt(), 180.0, 0.3).expect("low speed"));
    }
    for (name, m0, m1) in [
        ("dA/dU", out[0].added_mass_d_speed, out[1].added_mass_d_speed),
        ("dB/dU", out[0].damping_d_speed, out[1].damping_d_speed),
    ] {
        let big = m0.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        let diff = (0..36).fold(0.0f64, |a, i| a.max((m0[i / 6][i % 6] - m1[i / 6][i % 6]).abs()));
        let tn = timman_newman_residual(&m1);
        println!(
            "Wigley lid {name}: max |lid − no lid| {:.4} of the largest entry, Timman–Newman residual with the lid {:.4}",
            diff / big,
            tn / big
        );
        assert!(
            tn < 5e-2 * big,
            "{name}: Timman–Newman residual with the lid {}",
            tn / big
        );
    }
}

/// Study (dd17j): Timman–Newman on a body without symmetry planes: the
/// Wigley hull of the tests above, full mesh, turned by 30° about z and moved
/// off the origin by (1.0, 0.5) m, so that the stream −U x̂ is oblique to it
/// and every coupling is non-zero; the uniform stream against the double-body
/// flow with its free-surface forcing (default mesh). Prints the residual
/// max |m_kj + m_jk| of the largest entry. Run with `--ignored --nocapture`.
#[test]
#[ignore = "study: Timman–Newman on a body without symmetry, seconds"]
fn oblique_wigley_timman_newman_study() {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    let half = moorsim_mesh::generators::wigley(10.0, 1.0, 0.625, 24, 6, true).expect("mesh");
    let mut full = half.full();
    let (sa, ca) = 30f64.to_radians().sin_cos();
    for v in &mut full.vertices {
        *v = [ca * v[0] - sa * v[1] + 1.0, sa * v[0] + ca * v[1] + 0.5, v[2]];
    }
    let b = BemBody::new(&full, None).expect("body");
    for basis in [
        BasisFlow::Uniform,
        BasisFlow::DoubleBody(FreeSurfaceMesh::default()),
    ] {
        let mut s = spec();
        for i in 0..3 {
            s.mass_matrix[i][i] = RHO * 10.0 * 0.625 * 4.0 / 9.0;
        }
        s.settings.low_speed_basis_flow = basis;
        let low = solve_low_speed(&b, &s, (0.4 * G).sqrt(), 180.0, 0.3).expect("low speed");
        for (name, m) in [("dA/dU", low.added_mass_d_speed), ("dB/dU", low.damping_d_speed)] {
            let big = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
            let tn = timman_newman_residual(&m);
            let kind = if basis == BasisFlow::Uniform {
                "uniform"
            } else {
                "double-body"
            };
            println!(
                "oblique Wigley {kind} {name}: Timman–Newman residual {:.4} of the largest entry {big:.4e}",
                tn / big
            );
        }
    }
}

/// The full Wigley mesh of the tests above (`along` × `girth` per half, no
/// symmetry used) turned by `angle_deg` about z and moved by `offset_m`, free,
/// with the double-body flow and its free-surface forcing (R_F, panels per
/// wavelength): the O(τ) solve at kL ≈ 4, U = 0.3 m/s, head seas. `graded`:
/// the stations graded towards the stems (dd20t's study), else uniform in x.
fn turned_wigley_double_body(
    (along, girth, graded): (usize, usize, bool),
    angle_deg: f64,
    offset_m: [f64; 2],
    (rf, ppw): (f64, f64),
) -> moorsim_bem::forward_speed::LowSpeedFrequency {
    use moorsim_bem::forward_speed::{BasisFlow, FreeSurfaceMesh};
    let mut half = moorsim_mesh::generators::wigley(10.0, 1.0, 0.625, along, girth, true).expect("mesh");
    if graded {
        // x = (L/2) sin(πs/2) for the generator's uniform s = 2x/L: panels
        // graded towards the stems, the offsets y(x, z) recomputed
        for v in &mut half.vertices {
            let x = 5.0 * (0.5 * PI * v[0] / 5.0).sin();
            v[1] = 0.5 * (1.0 - (x / 5.0).powi(2)) * (1.0 - (v[2] / 0.625).powi(2));
            v[0] = x;
        }
    }
    let mut full = half.full();
    let (sa, ca) = angle_deg.to_radians().sin_cos();
    for v in &mut full.vertices {
        *v = [
            ca * v[0] - sa * v[1] + offset_m[0],
            sa * v[0] + ca * v[1] + offset_m[1],
            v[2],
        ];
    }
    let b = BemBody::new(&full, None).expect("body");
    let mut s = spec();
    for i in 0..3 {
        s.mass_matrix[i][i] = RHO * 10.0 * 0.625 * 4.0 / 9.0;
    }
    s.settings.low_speed_basis_flow = BasisFlow::DoubleBody(FreeSurfaceMesh {
        outer_radius_over_waterline: rf,
        panels_per_wavelength: ppw,
        ..FreeSurfaceMesh::default()
    });
    solve_low_speed(&b, &s, (0.4 * G).sqrt(), 180.0, 0.3).expect("low speed")
}

/// Study (issue 17, dd18t): where the turned Wigley hull's Timman–Newman
/// residual comes from ([`turned_wigley_double_body`]): `DD18T_ANGLE` degrees
/// (default 30), `DD18T_OFFSET=x,y` (1.0,0.5 m), `DD18T_WMESH=along,girth`
/// per half (24,6), `DD18T_RF` (8), `DD18T_PPW` (8), `DD20T_GRADED` (set:
/// stations graded towards the stems); prints the residual, the uniform
/// stream's waterline prediction and
/// m_kj + m_jk beside m_kj per entry (of the largest entry of m). Run with
/// `--ignored --exact … --nocapture`.
#[test]
#[ignore = "study: Timman–Newman trace on the turned Wigley hull, seconds"]
fn oblique_wigley_timman_newman_trace_study() {
    let env = crate::forward_speed_far::dd17j_env;
    let (m, off) = (env("DD18T_WMESH", "24,6"), env("DD18T_OFFSET", "1.0,0.5"));
    let low = turned_wigley_double_body(
        (
            m[0] as usize,
            m[1] as usize,
            std::env::var("DD20T_GRADED").is_ok(),
        ),
        env("DD18T_ANGLE", "30")[0],
        [off[0], off[1]],
        (env("DD18T_RF", "8")[0], env("DD18T_PPW", "8")[0]),
    );
    for (name, m, wl) in [
        ("dA/dU", low.added_mass_d_speed, low.added_mass_d_speed_waterline),
        ("dB/dU", low.damping_d_speed, low.damping_d_speed_waterline),
    ] {
        let big = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        println!(
            "oblique Wigley {name}: residual {:.4} of the largest entry {big:.4e}",
            timman_newman_residual(&m) / big
        );
        for i in 0..6 {
            println!("  wl {:?}", wl[i].map(|v| (v / big * 1e4).round() / 1e4));
        }
        for i in 0..6 {
            let row: Vec<f64> = (0..6)
                .map(|j| ((m[i][j] + m[j][i]) / big * 1e4).round() / 1e4)
                .collect();
            let own: Vec<f64> = (0..6).map(|j| (m[i][j] / big * 1e4).round() / 1e4).collect();
            println!("  sum {row:?}   m {own:?}");
        }
    }
}

/// Timman–Newman on a body with no symmetry: the Wigley hull of
/// [`turned_wigley_double_body`], 36 × 9 per half, turned by 30° and moved
/// to (1.0, 0.5) m, default free-surface mesh, whose rays start on the
/// waterline's principal axis (session 15): with the rays from the
/// x axis a pointed end of a turned hull falls between two rays, the first
/// ring chords it off and the residual jumps with the angle (24 × 6 at the
/// origin: 0.0066 / 0.045 / 0.49 (A) at 0 / 1 / 2°, 0.86 at 10°); with the
/// patch it is smooth in the angle and falls with the mesh, observed 0.038 (A)
/// / 0.023 (B) here in session 15, 0.026 / 0.021 after session 16 (0.070 /
/// 0.070 at 24 × 6, 0.0039 / 0.021 at 48 × 12; B stays at 0.02–0.03 up to
/// 72 × 18, independent of R_F 4–16 and of 8–12 panels per wavelength). B's
/// part is the m-terms at the stems, which the cross flow turns round
/// (H̄ ~ r^{−1.47}, not integrable; dd20t's `turned_wigley_stem_m_terms_study`,
/// docs/theory/bem.md §7): not fixed. Asserted < 5e-2: a factor 2 above the
/// observed, 10–20 below the unpatched sheet's at 2–10°.
#[test]
fn turned_wigley_timman_newman_holds_with_the_double_body_free_surface() {
    let low = turned_wigley_double_body((36, 9, false), 30.0, [1.0, 0.5], (8.0, 8.0));
    for (name, m) in [("dA/dU", low.added_mass_d_speed), ("dB/dU", low.damping_d_speed)] {
        let big = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        let tn = timman_newman_residual(&m);
        assert!(
            tn < 5e-2 * big,
            "{name}: Timman–Newman residual {} of the largest entry",
            tn / big
        );
    }
}

fn wigley_timman_newman(basis: moorsim_bem::forward_speed::BasisFlow) {
    let half = moorsim_mesh::generators::wigley(10.0, 1.0, 0.625, 24, 6, true).expect("mesh");
    let b = BemBody::new(&common::quarter(&half), None).expect("body");
    let mut s = spec();
    s.settings.low_speed_basis_flow = basis;
    let vol = 10.0 * 1.0 * 0.625 * 4.0 / 9.0;
    for i in 0..3 {
        s.mass_matrix[i][i] = RHO * vol;
    }
    // kL = 2π/λ·L ≈ 4 (λ ≈ 1.6 L), U = 0.3 m/s (Fn = 0.03)
    let omega = (0.4 * G).sqrt();
    let low = solve_low_speed(&b, &s, omega, 180.0, 0.3).expect("low speed");
    let odd = [true, false, false, false, true, true];
    for (name, m, wl) in [
        ("dA/dU", low.added_mass_d_speed, low.added_mass_d_speed_waterline),
        ("dB/dU", low.damping_d_speed, low.damping_d_speed_waterline),
    ] {
        let big = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        println!("Wigley {basis:?} {name} (max {big:.4e}), relative:");
        for i in 0..6 {
            println!("  wl {:?}", wl[i].map(|v| (v / big * 1e4).round() / 1e4));
        }
        for i in 0..6 {
            println!("  {:?}", m[i].map(|v| (v / big * 1e4).round() / 1e4));
        }
        let tn = timman_newman_residual(&m);
        let defect = (0..6)
            .flat_map(|i| (0..6).map(move |j| (i, j)))
            .fold(0.0f64, |a, (i, j)| a.max((m[i][j] + m[j][i] - wl[i][j]).abs()));
        let wl_big = wl.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        println!(
            "Wigley {basis:?} {name}: Timman–Newman residual max |m_kj + m_jk| = {:.4} of the largest entry; \
             waterline prediction max {:.4}; residual − prediction {:.2e}",
            tn / big,
            wl_big / big,
            defect / big
        );
        // the residual is the uniform-stream waterline integral, as on the
        // hemisphere: observed 7.3e-3 (A) and 1.9e-2 (B) of the largest entry
        // since the waterline of this warped-quad mesh is found (session 10;
        // before, no waterline segment was found and the residual of 0.16 / 0.27
        // was unexplained); 5e-2 as on the hemisphere
        assert!(
            defect < 5e-2 * big,
            "Wigley {name}: Timman–Newman defect − waterline = {defect}"
        );
        for i in 0..6 {
            for j in 0..6 {
                if odd[i] == odd[j] {
                    assert!(m[i][j].abs() < 1e-4 * big, "{name}[{i}][{j}] = {}", m[i][j]);
                }
            }
        }
    }
}

// ---- mean drift at ±U and the wave drift damping B₁ (issue 17 §1) ----

/// A free-floating Wigley hull (L = 10 m, B = 1 m, T = 0.625 m) with soft
/// horizontal springs (ω_n ≈ 0.2 rad/s, far below the waves): the exact
/// waterplane stiffness (A_wp = 2BL/3, I_yy = BL³/30, I_xx = 4B³L/105) and the
/// centre of gravity at the centre of buoyancy (z_B = −3T/8).
pub(crate) fn wigley_case() -> (BemBody, AnalysisSpec) {
    wigley_case_on_mesh(32, 8)
}

/// [`wigley_case`] on `along` × `girth` panels per half (a mesh study).
pub(crate) fn wigley_case_on_mesh(along: usize, girth: usize) -> (BemBody, AnalysisSpec) {
    let (l, bm, t) = (10.0, 1.0, 0.625);
    let half = moorsim_mesh::generators::wigley(l, bm, t, along, girth, true).expect("mesh");
    let b = BemBody::new(&common::quarter(&half), None).expect("body");
    let mass = RHO * 4.0 / 9.0 * l * bm * t;
    let mut s = spec();
    s.mass_matrix = [[0.0; 6]; 6];
    for i in 0..3 {
        s.mass_matrix[i][i] = mass;
    }
    s.mass_matrix[3][3] = mass * (0.35 * bm) * (0.35 * bm);
    s.mass_matrix[4][4] = mass * (0.25 * l) * (0.25 * l);
    s.mass_matrix[5][5] = s.mass_matrix[4][4];
    s.hydrostatic_stiffness = [[0.0; 6]; 6];
    s.hydrostatic_stiffness[2][2] = RHO * G * 2.0 / 3.0 * bm * l;
    s.hydrostatic_stiffness[3][3] = RHO * G * 4.0 / 105.0 * bm.powi(3) * l;
    s.hydrostatic_stiffness[4][4] = RHO * G * bm * l.powi(3) / 30.0;
    s.external_stiffness = [[0.0; 6]; 6];
    s.external_stiffness[0][0] = 0.05 * mass;
    s.external_stiffness[1][1] = 0.05 * mass;
    s.external_stiffness[5][5] = 0.05 * s.mass_matrix[5][5];
    s.cog_m = [0.0, 0.0, -3.0 * t / 8.0];
    s.near_field_drift = true;
    (b, s)
}

/// U = 0 gives today's zero-speed near-field drift: the same solve, the same
/// terms (the convective parts vanish with U), so only rounding differs;
/// with the double-body flow's hull terms too (its m-terms and its steady
/// velocity W in ζ_r and III carry U: dd18w).
#[test]
fn drift_at_zero_speed_is_the_zero_speed_near_field() {
    use moorsim_bem::forward_speed::BasisFlow;
    let b = body();
    let mut s = spec();
    s.near_field_drift = true;
    let omega = 3.0;
    for (heading, basis) in [
        (180.0, BasisFlow::Uniform),
        (150.0, BasisFlow::Uniform),
        (150.0, BasisFlow::DoubleBodyHullTerms),
    ] {
        s.headings_deg = vec![heading];
        s.settings.low_speed_basis_flow = basis;
        let low =
            moorsim_bem::forward_speed::mean_drift_low_speed(&b, &s, omega, heading, 0.0).expect("drift");
        let zero = solve_frequency(&b, &s, omega).expect("zero speed");
        let near = zero.drift_near_field.expect("near field")[0];
        let scale = near.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        println!(
            "β = {heading}: U = 0 {:?}\n          zero speed {near:?}",
            low.near_field
        );
        for k in 0..6 {
            assert!(
                (low.near_field[k] - near[k]).abs() < 1e-9 * scale,
                "β {heading} dof {k}: {} vs {}",
                low.near_field[k],
                near[k]
            );
        }
    }
}

/// Fore–aft symmetry: for a hull symmetric about x = 0 the mirror x → −x maps
/// (U, head seas) onto (−U, following seas) with F̄ₓ → −F̄ₓ, so
/// F̄ₓ(U, 180°) = −F̄ₓ(−U, 0°) and B₁(head) = B₁(following), with the same
/// (positive) sign: moving into the waves raises the drift against the
/// motion, moving with them lowers it. On the exactly symmetric quarter mesh
/// only rounding and the LU are left: 1e-6 of B₁ (4 low-speed solves on 512
/// panels). The sign too: B₁ > 0 (observed 1985 N·s/m³; kL = 5 and 11 in the
/// test below).
#[test]
fn wave_drift_damping_head_equals_following_on_a_symmetric_hull() {
    let (b, s) = wigley_case();
    let omega = (0.8 * G).sqrt(); // kL = 8
    let head = moorsim_bem::forward_speed::wave_drift_damping(&b, &s, omega, 180.0, 0.1).expect("head");
    let follow = moorsim_bem::forward_speed::wave_drift_damping(&b, &s, omega, 0.0, 0.1).expect("following");
    println!(
        "head: F(−U) {:?} F(+U) {:?} B1 {:?}",
        head.drift_minus, head.drift_plus, head.b1
    );
    println!(
        "following: F(−U) {:?} F(+U) {:?} B1 {:?}",
        follow.drift_minus, follow.drift_plus, follow.b1
    );
    assert!(
        (head.b1[0] - follow.b1[0]).abs() < 1e-6 * head.b1[0].abs(),
        "B1 head {} following {}",
        head.b1[0],
        follow.b1[0]
    );
    assert!(head.b1[0] > 0.0, "B1 head {}", head.b1[0]);
    // the mirror image at the drift level too
    assert!((head.drift_plus[0] + follow.drift_minus[0]).abs() < 1e-6 * head.drift_plus[0].abs());
}

/// The zero-speed near field of the Wigley case against its far field, head
/// and following seas, and its waterline: the flat panels' vertices are the
/// warped quads' projected onto the panel planes, which lifted the waterline
/// vertices off z = 0 (≈ 1e-3 of the panel radius) so that no waterline edge
/// was found and term I was missing — the near field came out with the wrong
/// sign (+515 against a far field of −816 N/m² at kL = 8, fixed hull). The
/// waterline polygon's length against the exact perimeter 2∫√(1 + y′²)dx of
/// the Wigley waterline y = (B/2)(1 − (2x/L)²): the 32-segment chords of each
/// side are shorter by O(h²) (7e-6 here; 1e-4 asserted). Near against far
/// (independent integrals of the same solution): the near field smaller in
/// magnitude by 4.8 / 3.1 / 4.0 % at kL = 5 / 8 / 11 (the ellipsoid's 5 %
/// criterion of tests/drift.rs, with 6 % for this coarser 512-panel mesh; the
/// fixed hull at kL = 8: 3.2 % on 32 × 8, 1.7 % on 32 × 16).
/// Three zero-speed solves.
#[test]
fn wigley_zero_speed_near_field_matches_the_far_field() {
    let (b, mut s) = wigley_case();
    let (l, bm) = (10.0, 1.0);
    let perimeter: f64 = 2.0
        * (0..4000)
            .map(|i| {
                let x = -0.5 * l + l * (i as f64 + 0.5) / 4000.0;
                let dy = -4.0 * bm * x / (l * l);
                (1.0 + dy * dy).sqrt() * l / 4000.0
            })
            .sum::<f64>();
    let length: f64 = moorsim_bem::drift::waterline_segments(&b)
        .iter()
        .map(|s| s.2)
        .sum();
    println!("Wigley waterline: {length:.6} m, exact perimeter {perimeter:.6} m");
    assert!(
        (length - perimeter).abs() < 1e-4 * perimeter,
        "{length} vs {perimeter}"
    );
    s.far_field_drift = true;
    s.headings_deg = vec![180.0, 0.0];
    for kl in [5.0, 8.0, 11.0] {
        let omega = (kl / 10.0 * G).sqrt();
        let r = solve_frequency(&b, &s, omega).expect("solve");
        let (ff, nf) = (r.drift_far_field.expect("far"), r.drift_near_field.expect("near"));
        assert!(ff[0][0] < 0.0 && nf[0][0] < 0.0, "kL {kl}: head seas push astern");
        for ib in 0..2 {
            common::assert_near_matches_far(
                &format!("Wigley kL {kl} heading {ib}"),
                ff[ib][0],
                nf[ib][0],
                0.06,
            );
        }
    }
}

/// The zero-speed near-field surge drift P(ω) (head seas) of today's solver.
fn zero_speed_drift(b: &BemBody, s: &AnalysisSpec, omega: f64) -> f64 {
    moorsim_bem::forward_speed::mean_drift_low_speed(b, s, omega, 180.0, 0.0)
        .expect("zero speed")
        .near_field[0]
}

/// Aranha (1994), head seas, surge, from the zero-speed drift P(ω) < 0:
/// B₁ = (ω/g)(4|P| + ω d|P|/dω), with dP/dω by central differences at ±2 %
/// of ω (the same formula as moorsim_hydro::drift_damping::aranha_drift_damping).
/// Returns (P, dP/dω, B₁ Aranha).
fn aranha_head_seas(b: &BemBody, s: &AnalysisSpec, omega: f64) -> (f64, f64, f64) {
    let p = |w: f64| zero_speed_drift(b, s, w);
    let d = 0.02 * omega;
    let (p0, dp) = (p(omega), (p(omega + d) - p(omega - d)) / (2.0 * d));
    (p0, dp, -(omega / G) * (4.0 * p0 + omega * dp))
}

/// B₁ > 0 in head seas on a ship-like hull over the band of the thesis'
/// Fig. 2.26 (the 206 m tanker at ω = 0.4–0.8 rad/s is kL = 3.4–13), and
/// Aranha's estimate from our own zero-speed drift printed beside it
/// (docs/validation/bem.md). Observed (session 10, after the waterline fix of
/// the test above): B₁ = 354 / 1985 / 446 N·s/m³ at kL = 5 / 8 / 11, Aranha
/// 311 / 2035 / 1180 (ratio 1.14 / 0.98 / 0.38); kL = 8 is asserted in the
/// symmetry test above, so this one runs kL = 5 and 11 (10 solves on 512
/// panels): the sign check of issue 17 over the band.
///
/// With it the frequency-shift check (issue 17 §2(a)): the part of ∂X̄/∂U
/// that comes from the encounter-frequency shift alone is the zero-speed
/// drift's slope times dω_e/dU = −k cos β (ARCHITECTURE's β, 180° head seas:
/// ω_e = ω₀ + kU). The low-speed solves' own ω_e(±U) are asserted against
/// ω₀ ∓ kU cos β (exact), and the zero-speed drift at those two frequencies
/// gives B₁,shift = −(P(ω_e(+U)) − P(ω_e(−U)))/(2U), which must equal
/// k cos β P′(ω₀) with P′ from the ±2 % difference of Aranha's estimate. The
/// two central differences (steps h₁ = kU = 2.3 / 3.4 % and h₂ = 2 % of ω)
/// differ by (h₁² − h₂²)P‴/6; with P varying on a frequency scale of 0.1 ω
/// (the Wigley drift changes sign or peaks within Δ(kL) ≈ 2, Δω/ω ≈ 0.1–0.2),
/// |P‴| ≤ max(|P|, ω|P′|)/(0.1 ω)³, which times k|h₁² − h₂²|/6 is the
/// tolerance (7× and 1.8× the observed differences 0.64 and 19.8 N·s/m³ at
/// kL = 5 and 11; at kL = 11 P′ is near zero: the drift's extremum). The
/// rest, B₁ − B₁,shift (the O(τ) potentials, the convective terms of the
/// pressure and of the waterline), is printed beside Aranha's 4ω|P|/g (the
/// energy-flux part of his formula); observed: shift 257.0 / −3.0, rest
/// 96.6 / 448.7 N·s/m³ at kL = 5 / 11 (Aranha's 4ω|P|/g 54.2 / 1203).
/// 4 zero-speed solves more than the sign check alone (≈ 2 s in the test
/// profile).
#[test]
fn wave_drift_damping_is_positive_in_head_seas_on_a_wigley_hull() {
    let (b, s) = wigley_case();
    let u = 0.1;
    for kl in [5.0, 11.0] {
        let omega = (kl / 10.0 * G).sqrt();
        let k = omega * omega / G;
        let d = moorsim_bem::forward_speed::wave_drift_damping(&b, &s, omega, 180.0, u).expect("B1");
        let (p0, dp, aranha) = aranha_head_seas(&b, &s, omega);
        println!(
            "Wigley kL = {kl}: P = {p0:.4e} N/m², B1 = {:.4e} N·s/m³ (sway {:.2e}, yaw {:.2e}), Aranha {aranha:.4e}, ratio {:.3}",
            d.b1[0],
            d.b1[1],
            d.b1[5],
            d.b1[0] / aranha
        );
        assert!(d.b1[0] > 0.0, "kL {kl}: B1 = {}", d.b1[0]);
        // the encounter frequencies of the −U and +U solves: ω₀ − kU cos β
        let cos_beta = 180.0f64.to_radians().cos();
        for (we, sign) in d.encounter_omega_rad_s.iter().zip([-1.0, 1.0]) {
            let expect = omega - k * sign * u * cos_beta;
            assert!((we - expect).abs() < 1e-12 * omega, "ω_e {we} vs {expect}");
        }
        let [wm, wp] = d.encounter_omega_rad_s;
        let shift = -(zero_speed_drift(&b, &s, wp) - zero_speed_drift(&b, &s, wm)) / (2.0 * u);
        let slope = k * cos_beta * dp;
        println!(
            "Wigley kL = {kl}: B1 frequency shift {shift:.4e} (k cos β P' = {slope:.4e}, {:.2} % apart), \
             rest B1 − shift {:.4e}, Aranha's 4ω|P|/g {:.4e}",
            100.0 * (shift - slope) / slope,
            d.b1[0] - shift,
            4.0 * omega * p0.abs() / G
        );
        let (h1, h2) = (k * u, 0.02 * omega);
        let p3 = p0.abs().max(omega * dp.abs()) / (0.1 * omega).powi(3);
        let tol = k * (h1 * h1 - h2 * h2).abs() / 6.0 * p3;
        assert!(
            (shift - slope).abs() < tol,
            "kL {kl}: shift part {shift} vs k cos β P' {slope} (tolerance {tol})"
        );
    }
}

/// A fixed truncated vertical cylinder (R = 1 m, T = 2 m) in head seas:
/// B₁ against Aranha's formula from our own zero-speed drift, the body for
/// which Aranha's estimate is known to be close (docs/validation/bem.md).
/// 15 solves on 384 panels (3 frequencies × (±U + Aranha's three zero-speed
/// drifts); the whole file took 65 s in the dev profile on 2 threads at load
/// 10–12): the check of issue 17 §1 that cannot
/// be made cheaper without dropping a frequency.
#[test]
fn fixed_vertical_cylinder_wave_drift_damping_against_aranha() {
    let (b, s) = fixed_cylinder(32, 4, 8);
    for kr in [0.6, 1.0, 1.5] {
        let omega = (kr * G).sqrt();
        let d = moorsim_bem::forward_speed::wave_drift_damping(&b, &s, omega, 180.0, 0.05).expect("B1");
        let (p0, _, aranha) = aranha_head_seas(&b, &s, omega);
        println!(
            "cylinder KR = {kr}: P = {p0:.4e} N/m², B1 = {:.4e}, Aranha {aranha:.4e}, ratio {:.3}",
            d.b1[0],
            d.b1[0] / aranha
        );
        assert!(d.b1[0] > 0.0, "KR {kr}: B1 = {}", d.b1[0]);
    }
}

#[test]
fn wave_drift_damping_needs_a_positive_speed_step() {
    let (b, s) = (body(), spec());
    let e = moorsim_bem::forward_speed::wave_drift_damping(&b, &s, 3.0, 180.0, 0.0).unwrap_err();
    assert!(e.to_string().contains("speed step"), "{e}");
}

/// The thesis tanker (loaded body plan examples/data/wichers-tanker-offsets.csv,
/// `along` × `girth` panels per half, y = 0 symmetry plane), deep water, free
/// with the Table 4.1 surge spring (13.6 tf/m) and soft sway/yaw springs, near-
/// and far-field drift, head seas; with the mesh's hydrostatics (shared with
/// tests/forward_speed_far.rs).
pub(crate) fn tanker_case(along: usize, girth: usize) -> (BemBody, AnalysisSpec, moorsim_mesh::Hydrostatics) {
    let csv = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/data/wichers-tanker-offsets.csv"
    ))
    .expect("body plan");
    let table = moorsim_mesh::OffsetTable::from_csv(&csv, "tanker").expect("offsets");
    let half = moorsim_mesh::generators::offsets_hull(&table, along, girth, true).expect("mesh");
    let b = BemBody::new(&half, None).expect("body");
    let hs = moorsim_mesh::Hydrostatics::compute(&half, RHO, G, [0.0; 3], None).expect("hydrostatics");
    let mass = hs.displaced_mass_kg;
    let cog = [hs.centre_of_buoyancy_m[0], 0.0, 13.32 - 18.9];
    let props =
        moorsim_mesh::MassProperties::from_radii_of_gyration(mass, cog, [14.77, 77.47, 79.3]).expect("mass");
    let with_mass =
        moorsim_mesh::Hydrostatics::compute(&half, RHO, G, [0.0; 3], Some(&props)).expect("hydrostatics");
    let mut s = spec();
    s.mass_matrix = props.mass_matrix([0.0; 3]);
    s.hydrostatic_stiffness = with_mass.stiffness;
    s.external_stiffness = [[0.0; 6]; 6];
    s.external_stiffness[0][0] = 13.6 * 9806.65;
    s.external_stiffness[1][1] = 13.6 * 9806.65;
    s.external_stiffness[5][5] = 13.6 * 9806.65 * 50.0f64.powi(2);
    s.cog_m = cog;
    s.near_field_drift = true;
    s.far_field_drift = true;
    s.headings_deg = vec![180.0];
    (b, s, hs)
}

/// The thesis tanker (issue 17 §4; report, not tuned): the loaded body plan
/// (examples/data/wichers-tanker-offsets.csv, 310 m, T = 18.9 m) on a coarse
/// mesh (36 × 8 panels per half, y = 0 symmetry plane), deep water as the
/// thesis' Appendix, free with the Table 4.1 surge spring (13.6 tf/m) and
/// soft sway/yaw springs, head seas, U = ±0.5 m/s (1 kn): B₁(ω) against
/// Table 5.1 (1.8–2.1 tf·s/m³ at ω = 0.69–0.97 rad/s), and B̄₁ = 2∫S B₁ dω of
/// the Table 4.1 Pierson–Moskowitz spectra (Hs, T1) against the thesis' B̄₁
/// (48.75 / 27.6 / 14.14 / 53.7 / 34.4 / 10.6 tf·s/m). Observed (session 10,
/// 293 panels per half): B₁ = 0.26 / 0.81 / 4.31 / −0.18 / 0.30 / 0.64 / 1.10 /
/// 1.39 / −0.17 tf·s/m³ at ω = 0.3 / 0.4 / 0.5 / 0.6 / 0.69 / 0.785 / 0.88 /
/// 0.974 / 1.1 rad/s (Table 5.1 at 0.69–0.974: 2.00 / 1.82 / 1.80 / 2.06); B̄₁
/// 21.9 / 13.1 / 8.5 / 28.1 / 17.3 / 7.0 tf·s/m, 0.45–0.66 of the thesis'.
/// Session 11 also prints B₁'s split into the encounter-frequency shift
/// (−(P(ω_e(+U)) − P(ω_e(−U)))/2U) and the rest: over 0.69–0.974 rad/s the
/// rest is 0.32–0.83 of Aranha's 4ω|P|/g and the shift small or negative
/// (docs/validation/bem.md). `MOORSIM_TANKER_PANELS=along,girth` for another
/// mesh. 2–3.5 min in the test profile: run with `--ignored --nocapture`.
#[test]
#[ignore = "the tanker's B1 sweep (report): minutes; run with --ignored --nocapture"]
fn thesis_tanker_wave_drift_damping_report() {
    // MOORSIM_TANKER_PANELS = "along,girth" for another mesh (default 36,8)
    let (along, girth) = std::env::var("MOORSIM_TANKER_PANELS")
        .ok()
        .and_then(|v| {
            let (a, g) = v.split_once(',')?;
            Some((a.trim().parse().ok()?, g.trim().parse().ok()?))
        })
        .unwrap_or((36, 8));
    let (b, s, hs) = tanker_case(along, girth);
    println!(
        "tanker: {} panels per half, volume {:.0} m³, x_B {:.2} m",
        b.n_body, hs.volume_m3, hs.centre_of_buoyancy_m[0]
    );
    let tf = 9806.65;
    let omegas = [0.3, 0.4, 0.5, 0.6, 0.69, 0.785, 0.88, 0.974, 1.1];
    let mut b1 = Vec::new();
    for &w in &omegas {
        let d = moorsim_bem::forward_speed::wave_drift_damping(&b, &s, w, 180.0, 0.5).expect("B1");
        let r = solve_frequency(&b, &s, w).expect("zero speed");
        // the encounter-frequency shift's part of B₁ (the Wigley test's check)
        let [wm, wp] = d.encounter_omega_rad_s;
        let shift = -(zero_speed_drift(&b, &s, wp) - zero_speed_drift(&b, &s, wm)) / (2.0 * 0.5);
        println!(
            "tanker ω {w}: far {:.4e} near {:.4e} N/m² | F(−U) {:.4e} F(+U) {:.4e} | B1 {:.4e} N·s/m³ = {:.3} tf·s/m³ (shift part {:.3}, rest {:.3}, Aranha's 4ω|P|/g {:.3})",
            r.drift_far_field.as_ref().expect("far")[0][0],
            r.drift_near_field.as_ref().expect("near")[0][0],
            d.drift_minus[0],
            d.drift_plus[0],
            d.b1[0],
            d.b1[0] / tf,
            shift / tf,
            (d.b1[0] - shift) / tf,
            4.0 * w * r.drift_near_field.as_ref().expect("near")[0][0].abs() / G / tf
        );
        b1.push(d.b1[0]);
    }
    // B̄₁ = 2∫S(ω)B₁(ω)dω, PM in (Hs, T1): S = (173 Hs²/T1⁴) ω⁻⁵ exp(−691/(T1⁴ω⁴)),
    // B₁ linear between the computed points, zero outside them
    let spectra: [(f64, f64, f64); 6] = [
        (12.5, 14.1, 48.75),
        (9.4, 13.7, 27.6),
        (7.5, 13.6, 14.14),
        (12.5, 12.0, 53.7),
        (9.8, 12.0, 34.4),
        (6.1, 11.4, 10.6),
    ];
    for (hs_m, t1, thesis) in spectra {
        let n = 2000;
        let (w0, w1) = (omegas[0], omegas[omegas.len() - 1]);
        let dw = (w1 - w0) / n as f64;
        let mut sum = 0.0;
        for i in 0..n {
            let w = w0 + (i as f64 + 0.5) * dw;
            let sw = 173.0 * hs_m * hs_m / t1.powi(4) / w.powi(5) * (-691.0 / (t1.powi(4) * w.powi(4))).exp();
            let j = omegas
                .iter()
                .rposition(|&o| o <= w)
                .unwrap_or(0)
                .min(omegas.len() - 2);
            let t = (w - omegas[j]) / (omegas[j + 1] - omegas[j]);
            sum += 2.0 * sw * (b1[j] + t * (b1[j + 1] - b1[j])) * dw;
        }
        println!(
            "Table 4.1 Hs {hs_m} T1 {t1}: B1bar {:.2} tf·s/m (thesis {thesis}), ratio {:.2}",
            sum / tf,
            sum / tf / thesis
        );
    }
}

/// max |m_ij + m_ji| of a speed derivative of the radiation coefficients:
/// zero by Timman & Newman (1962) where the stream is tangent to the body.
fn timman_newman_residual(m: &[[f64; 6]; 6]) -> f64 {
    (0..6)
        .flat_map(|i| (0..6).map(move |j| (i, j)))
        .fold(0.0f64, |a, (i, j)| a.max((m[i][j] + m[j][i]).abs()))
}

/// Study (issue 17, dd19lid): the lid's geometry in the O(τ) solve on the
/// hemisphere of [`the_lid_in_the_o_tau_solve_on_the_hemisphere`] (uniform
/// stream, ω = `DD19_W` = 3 rad/s, U = 0.2 m/s). Environment: `DD19_MESH=32,10`
/// (per half), `DD19_GAP=0.5` (the lid's edge inside the waterline, lid panels),
/// `DD19_DEPTH` (the lid's depth in lid panels; default the library's,
/// `lid::default_depth_m`), `DD19_SIZE=1` (the lid panel over the default).
/// Prints the zero-speed cost of the lid (largest |A_lid − A| of the largest
/// entry), the Timman–Newman defect − waterline of ∂A/∂U and ∂B/∂U with and
/// without the lid, their largest change, and ∂A₃₁/∂U, ∂A₁₃/∂U (of the
/// largest entry) with / without the lid. Numbers: docs/validation/bem.md.
#[test]
#[ignore = "study: the lid's geometry in the O(τ) solve, dd19lid"]
fn the_lid_in_the_o_tau_solve_geometry_study() {
    let env = crate::forward_speed_far::dd17j_env;
    let m = env("DD19_MESH", "32,10");
    let depth_panels = env("DD19_DEPTH", "-1")[0];
    let gap_panels = env("DD19_GAP", "0.5")[0];
    let omega = env("DD19_W", "3")[0];
    let half = hemisphere(1.0, m[0] as usize, m[1] as usize, true).expect("mesh");
    let quarter = common::quarter(&half);
    let size = moorsim_bem::lid::default_panel_size_m(&quarter) * env("DD19_SIZE", "1")[0];
    let depth = if depth_panels < 0.0 {
        moorsim_bem::lid::default_depth_m(&quarter).expect("depth")
    } else {
        depth_panels * size
    };
    let lid = quarter
        .waterplane_lid_with_gap(size, -depth, gap_panels * size)
        .expect("lid");
    let lidded = BemBody::new(&quarter, Some(&lid)).expect("body with lid");
    let plain = BemBody::new(&quarter, None).expect("body");
    let mut s = spec();
    s.settings.low_speed_lid = true;
    let zero = solve_frequency(&lidded, &s, omega).expect("zero speed");
    let zero_plain = solve_frequency(&plain, &s, omega).expect("zero speed, no lid");
    let with = solve_low_speed(&lidded, &s, omega, 180.0, 0.2).expect("low speed, lid");
    let without = solve_low_speed(&plain, &s, omega, 180.0, 0.2).expect("low speed");
    let largest = |x: &[[f64; 6]; 6]| x.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    let most = |f: &dyn Fn(usize, usize) -> f64| (0..36).fold(0.0f64, |a, n| a.max(f(n / 6, n % 6).abs()));
    let cost0 =
        most(&|i, j| zero.added_mass[i][j] - zero_plain.added_mass[i][j]) / largest(&zero_plain.added_mass);
    let mut line = format!(
        "mesh {m:?}, lid panel {size:.4} m, depth {depth:.2e} m, gap {gap_panels} panels, {} lid panels: zero-speed lid cost {cost0:.3e};",
        lidded.n_lid
    );
    let pairs = [
        (
            "A",
            &with.added_mass_d_speed,
            &without.added_mass_d_speed,
            &with.added_mass_d_speed_waterline,
            &without.added_mass_d_speed_waterline,
        ),
        (
            "B",
            &with.damping_d_speed,
            &without.damping_d_speed,
            &with.damping_d_speed_waterline,
            &without.damping_d_speed_waterline,
        ),
    ];
    for (name, m1, m0, wl1, wl0) in pairs {
        let big = largest(m0);
        let tn = |x: &[[f64; 6]; 6], wl: &[[f64; 6]; 6]| most(&|i, j| x[i][j] + x[j][i] - wl[i][j]) / big;
        line += &format!(
            " {name}: Timman–Newman {:.3e} (no lid {:.3e}), lid − no lid {:.3e}, [2][0] {:.4} / {:.4}, [0][2] {:.4} / {:.4};",
            tn(m1, wl1),
            tn(m0, wl0),
            most(&|i, j| m1[i][j] - m0[i][j]) / big,
            m1[2][0] / big,
            m0[2][0] / big,
            m1[0][2] / big,
            m0[0][2] / big
        );
    }
    println!("{line}");
}
