//! The O(τ) low-speed solve (issue 17) against one zero-speed frequency with
//! the same problems (6 radiation + 1 diffraction, source formulation, body
//! velocities; the zero-speed frequency with its near-field drift): the
//! floating hemisphere R = 1 m at KR = 1, deep water, quarter mesh with both
//! symmetry planes (32 × 10 panels on the half), and the thesis tanker
//! (examples/data/wichers-tanker-offsets.csv, 36 × 8 panels per half, y = 0
//! symmetry plane) at 0.69 rad/s, head seas, U = 0.5 m/s, with either basis
//! flow of the O(τ) problem (the double-body flow, the default, and the
//! thesis' uniform stream), the double-body one also with the steady flow
//! given (solved once per body, as a database does).
//!
//! `cargo bench -p moorsim-bem --bench forward_speed`

use moorsim_bem::BemBody;
use moorsim_bem::analysis::{AnalysisSpec, solve_frequency};
use moorsim_bem::forward_speed::{BasisFlow, basis_flow, solve_low_speed, solve_low_speed_given_flow};
use moorsim_bem::solver::{Formulation, SolverSettings};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::generators::hemisphere;

fn main() {
    divan::main();
}

fn body() -> BemBody {
    let half = hemisphere(1.0, 48, 12, true).expect("mesh");
    let quarter = half
        .symmetric_part(moorsim_mesh::Symmetry {
            yz_plane: true,
            ..half.symmetry
        })
        .expect("quarter");
    BemBody::new(&quarter, None).expect("body")
}

fn spec() -> AnalysisSpec {
    let mut m = [[0.0; 6]; 6];
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = 1.0e3;
    }
    let mut c = [[0.0; 6]; 6];
    c[2][2] = 3.0e4;
    let settings = SolverSettings {
        formulation: Formulation::Source,
        ..SolverSettings::default()
    };
    AnalysisSpec {
        water: Water {
            depth: WaterDepth::Infinite,
            rho_kg_m3: 1025.0,
            g_m_s2: 9.81,
        },
        omega_rad_s: vec![9.81f64.sqrt()],
        headings_deg: vec![180.0],
        mass_matrix: m,
        hydrostatic_stiffness: c,
        external_damping: [[0.0; 6]; 6],
        external_stiffness: [[0.0; 6]; 6],
        cog_m: [0.0, 0.0, 0.0],
        far_field_drift: false,
        // the source formulation with body velocities, as the O(τ) solve needs
        near_field_drift: true,
        limits: false,
        settings,
    }
}

/// Zero speed: one frequency, 6 + 1 problems, velocities and near-field drift.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn zero_speed_frequency(bencher: divan::Bencher) {
    let (b, s) = (body(), spec());
    let omega = s.omega_rad_s[0];
    bencher.bench(|| solve_frequency(&b, &s, omega).expect("solve"));
}

/// The O(τ) solve at U = 0.3 m/s, head seas: assembly at ω_e, the zero-order
/// solve, the ∫σ₀∂G₁/∂n product and the second solve.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn low_speed_frequency(bencher: divan::Bencher) {
    let (b, s) = (body(), spec());
    let omega = s.omega_rad_s[0];
    bencher.bench(|| solve_low_speed(&b, &s, omega, 180.0, 0.3).expect("solve"));
}

/// The thesis tanker, 36 × 8 panels per half (the validation mesh), free
/// with the Table 4.1 surge spring, velocities and near-field drift.
fn tanker() -> (BemBody, AnalysisSpec) {
    let csv = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/data/wichers-tanker-offsets.csv"
    ))
    .expect("body plan");
    let table = moorsim_mesh::OffsetTable::from_csv(&csv, "tanker").expect("offsets");
    let half = moorsim_mesh::generators::offsets_hull(&table, 36, 8, true).expect("mesh");
    let b = BemBody::new(&half, None).expect("body");
    let (rho, g) = (1025.0, 9.81);
    let hs = moorsim_mesh::Hydrostatics::compute(&half, rho, g, [0.0; 3], None).expect("hydrostatics");
    let cog = [hs.centre_of_buoyancy_m[0], 0.0, 13.32 - 18.9];
    let props =
        moorsim_mesh::MassProperties::from_radii_of_gyration(hs.displaced_mass_kg, cog, [14.77, 77.47, 79.3])
            .expect("mass");
    let with_mass =
        moorsim_mesh::Hydrostatics::compute(&half, rho, g, [0.0; 3], Some(&props)).expect("hydrostatics");
    let mut s = spec();
    s.omega_rad_s = vec![0.69];
    s.mass_matrix = props.mass_matrix([0.0; 3]);
    s.hydrostatic_stiffness = with_mass.stiffness;
    s.external_stiffness[0][0] = 13.6 * 9806.65;
    s.external_stiffness[1][1] = 13.6 * 9806.65;
    s.external_stiffness[5][5] = 13.6 * 9806.65 * 50.0f64.powi(2);
    s.cog_m = cog;
    (b, s)
}

/// The tanker at zero speed: one frequency, 6 + 1 problems, velocities and
/// near-field drift.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn tanker_zero_speed_frequency(bencher: divan::Bencher) {
    let (b, s) = tanker();
    bencher.bench(|| solve_frequency(&b, &s, 0.69).expect("solve"));
}

/// The tanker's O(τ) solve at U = 0.5 m/s about the double-body flow (the
/// default: its hull terms and the free-surface sheet).
#[divan::bench(sample_count = 5, sample_size = 1)]
fn tanker_low_speed_double_body(bencher: divan::Bencher) {
    let (b, s) = tanker();
    bencher.bench(|| solve_low_speed(&b, &s, 0.69, 180.0, 0.5).expect("solve"));
}

/// The same O(τ) solve with the double-body flow given
/// ([`solve_low_speed_given_flow`]): a database solves the steady flow once
/// per body ([`basis_flow`]), not per frequency, so this is the cost per
/// database frequency that issue 17's ≤ 1.3× compares.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn tanker_low_speed_double_body_given_flow(bencher: divan::Bencher) {
    let (b, s) = tanker();
    let flow = basis_flow(&b, s.settings.low_speed_basis_flow, s.settings.near_field_ratio).expect("flow");
    bencher.bench(|| solve_low_speed_given_flow(&b, &s, 0.69, 180.0, 0.5, flow.as_ref()).expect("solve"));
}

/// The tanker's O(τ) solve at U = 0.5 m/s about the thesis' uniform stream.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn tanker_low_speed_uniform(bencher: divan::Bencher) {
    let (b, mut s) = tanker();
    s.settings.low_speed_basis_flow = BasisFlow::Uniform;
    bencher.bench(|| solve_low_speed(&b, &s, 0.69, 180.0, 0.5).expect("solve"));
}
