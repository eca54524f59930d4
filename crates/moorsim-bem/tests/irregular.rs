//! Irregular frequencies of the source formulation (John 1950; Ohmatsu 1975):
//! a box barge 40 × 10 × 5 m in deep water. Without the interior lid the heave
//! damping turns negative and the coefficients jump near the first eigenfrequency
//! of the interior Dirichlet problem, ω² = g k coth(kT) with k = π√(1/L² + 1/B²)
//! (1.857 rad/s); with the lid (extended boundary integral equation) they are
//! smooth and B33 > 0. The same for the potential formulation with its
//! extended equation (lid unknowns μ, interior potential ψ = 0 on the lid).

use moorsim_bem::analysis::{AnalysisSpec, solve_frequency};
use moorsim_bem::{BemBody, SolverSettings};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::generators::box_barge;

use crate::common;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;
const L: f64 = 40.0;
const B: f64 = 10.0;
const T: f64 = 5.0;

fn spec(omega: &[f64]) -> AnalysisSpec {
    let mass = RHO * L * B * T;
    let mut m = [[0.0; 6]; 6];
    for (i, row) in m.iter_mut().enumerate().take(3) {
        row[i] = mass;
    }
    for (i, r) in [(3, 3.5), (4, 11.5), (5, 11.5)] {
        m[i][i] = mass * r * r;
    }
    let mut c = [[0.0; 6]; 6];
    c[2][2] = RHO * G * L * B;
    c[3][3] = 1e7;
    c[4][4] = 1e9;
    let mut k = [[0.0; 6]; 6];
    k[0][0] = 1e4;
    k[1][1] = 1e4;
    k[5][5] = 1e6;
    AnalysisSpec {
        water: Water {
            depth: WaterDepth::Infinite,
            rho_kg_m3: RHO,
            g_m_s2: G,
        },
        omega_rad_s: omega.to_vec(),
        headings_deg: vec![180.0],
        mass_matrix: m,
        hydrostatic_stiffness: c,
        external_damping: [[0.0; 6]; 6],
        external_stiffness: k,
        cog_m: [0.0; 3],
        far_field_drift: false,
        near_field_drift: false,
        limits: false,
        settings: SolverSettings::default(),
    }
}

/// Heave (A33, B33) at each ω, with or without the lid (source formulation).
fn heave(with_lid: bool, omega: &[f64]) -> Vec<(f64, f64)> {
    heave_with(with_lid, omega, moorsim_bem::solver::Formulation::Source)
}

fn heave_with(
    with_lid: bool,
    omega: &[f64],
    formulation: moorsim_bem::solver::Formulation,
) -> Vec<(f64, f64)> {
    let half = box_barge(L, B, T, 16, 4, 2, true).expect("mesh");
    let q = common::quarter(&half);
    let lid = with_lid.then(|| {
        let size = (q.area_m2() * 4.0 / q.n_panels_full() as f64).sqrt();
        q.waterplane_lid_at(size, -1e-3 * q.bounding_size_m())
            .expect("lid")
    });
    let body = BemBody::new(&q, lid.as_ref()).expect("body");
    let mut s = spec(omega);
    s.settings.formulation = formulation;
    omega
        .iter()
        .map(|&w| {
            let r = solve_frequency(&body, &s, w).expect("solve");
            (r.added_mass[2][2], r.damping[2][2])
        })
        .collect()
}

/// Largest |second difference| of `v` over the grid, relative to max |v|.
fn roughness(v: &[f64]) -> f64 {
    let scale = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    v.windows(3)
        .map(|w| (w[0] - 2.0 * w[1] + w[2]).abs() / scale)
        .fold(0.0, f64::max)
}

#[test]
fn lid_removes_the_irregular_frequency_of_a_box_barge() {
    let k = std::f64::consts::PI * (1.0 / (L * L) + 1.0 / (B * B)).sqrt();
    let omega_irr = (G * k / (k * T).tanh()).sqrt();
    let omega: Vec<f64> = (0..13).map(|i| 1.60 + 0.05 * i as f64).collect();
    let bare = heave(false, &omega);
    let lid = heave(true, &omega);
    for ((w, a), b) in omega.iter().zip(&bare).zip(&lid) {
        println!(
            "omega {w:.2}: no lid A33 {:.4e} B33 {:.4e} | lid A33 {:.4e} B33 {:.4e}",
            a.0, a.1, b.0, b.1
        );
    }
    let b_bare: Vec<f64> = bare.iter().map(|p| p.1).collect();
    let b_lid: Vec<f64> = lid.iter().map(|p| p.1).collect();
    let a_bare: Vec<f64> = bare.iter().map(|p| p.0).collect();
    let a_lid: Vec<f64> = lid.iter().map(|p| p.0).collect();
    let (rb0, rb1, ra0, ra1) = (
        roughness(&b_bare),
        roughness(&b_lid),
        roughness(&a_bare),
        roughness(&a_lid),
    );
    println!(
        "first irregular frequency (interior Dirichlet mode (1,1)) {omega_irr:.4} rad/s; \
         roughness B33 no lid {rb0:.3} lid {rb1:.4}; A33 no lid {ra0:.3} lid {ra1:.4}"
    );
    // With the lid: positive damping (energy radiates away) at every frequency.
    assert!(b_lid.iter().all(|&b| b > 0.0), "B33 with lid: {b_lid:?}");
    // Without the lid: the spurious dip makes B33 negative near ω_irr.
    let (i_min, b_min) =
        b_bare.iter().enumerate().fold(
            (0, f64::INFINITY),
            |acc, (i, &b)| if b < acc.1 { (i, b) } else { acc },
        );
    assert!(b_min < 0.0, "B33 without lid never negative: {b_bare:?}");
    // the dip sits at the predicted irregular frequency (grid step 0.05, and the
    // discretised interior mode is slightly detuned)
    assert!(
        (omega[i_min] - omega_irr).abs() < 0.1,
        "dip at {} vs irregular frequency {omega_irr}",
        omega[i_min]
    );
    // Smooth with the lid, spiky without: the second difference on Δω = 0.05 rad/s
    // of a smooth curve is O(Δω² B″) ≪ the jump of the unremoved resonance.
    assert!(rb0 > 5.0 * rb1, "B33 roughness: no lid {rb0}, lid {rb1}");
    assert!(ra0 > 5.0 * ra1, "A33 roughness: no lid {ra0}, lid {ra1}");
}

/// The potential formulation's lid (module docs of `solver`): without it the
/// same irregular frequency appears (B33 < 0 near 1.86 rad/s); with it B33 > 0
/// and smooth. (On this coarse 144-panel box the two formulations differ by up
/// to 7 % in A33 and 30 % in B33; they converge to the same values from opposite
/// sides with the mesh: table in docs/validation/bem.md.)
#[test]
fn potential_formulation_lid_removes_the_irregular_frequency() {
    use moorsim_bem::solver::Formulation;
    let omega: Vec<f64> = (0..13).map(|i| 1.60 + 0.05 * i as f64).collect();
    let bare = heave_with(false, &omega, Formulation::Potential);
    let lid = heave_with(true, &omega, Formulation::Potential);
    let source = heave(true, &omega);
    for (((w, a), b), c) in omega.iter().zip(&bare).zip(&lid).zip(&source) {
        println!(
            "potential formulation omega {w:.2}: no lid A33 {:.4e} B33 {:.4e} | lid A33 {:.4e} B33 {:.4e} | source + lid A33 {:.4e} B33 {:.4e}",
            a.0, a.1, b.0, b.1, c.0, c.1
        );
    }
    let b_bare: Vec<f64> = bare.iter().map(|p| p.1).collect();
    let b_lid: Vec<f64> = lid.iter().map(|p| p.1).collect();
    let a_lid: Vec<f64> = lid.iter().map(|p| p.0).collect();
    assert!(b_lid.iter().all(|&b| b > 0.0), "B33 with lid: {b_lid:?}");
    assert!(
        b_bare.iter().any(|&b| b < 0.0),
        "B33 without lid never negative: {b_bare:?}"
    );
    let (rb0, rb1) = (roughness(&b_bare), roughness(&b_lid));
    println!(
        "potential formulation roughness B33 no lid {rb0:.3} lid {rb1:.4}, A33 lid {:.4}",
        roughness(&a_lid)
    );
    assert!(rb0 > 5.0 * rb1, "B33 roughness: no lid {rb0}, lid {rb1}");
}
