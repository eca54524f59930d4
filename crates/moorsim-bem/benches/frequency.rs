//! One frequency of the panel method (6 radiation + 3 diffraction problems)
//! on a floating hemisphere R = 1 m at KR = 1, deep water, no symmetry used
//! (the full mesh, as in the Capytaine comparison of docs/performance.md).
//!
//! `cargo bench -p moorsim-bem --bench frequency`

use moorsim_bem::BemBody;
use moorsim_bem::analysis::{AnalysisSpec, solve_frequency};
use moorsim_bem::solver::{Formulation, FreeSurface, SolverSettings, assemble};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::generators::hemisphere;

fn main() {
    divan::main();
}

fn body(n_theta: usize, n_phi: usize) -> BemBody {
    let mesh = hemisphere(1.0, n_theta, n_phi, false).expect("mesh");
    BemBody::new(&mesh, None).expect("body")
}

fn spec() -> AnalysisSpec {
    let mut m = [[0.0; 6]; 6];
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = 1.0e3;
    }
    let mut c = [[0.0; 6]; 6];
    c[2][2] = 3.0e4;
    AnalysisSpec {
        water: Water {
            depth: WaterDepth::Infinite,
            rho_kg_m3: 1025.0,
            g_m_s2: 9.81,
        },
        omega_rad_s: vec![9.81f64.sqrt()],
        headings_deg: vec![180.0, 135.0, 90.0],
        mass_matrix: m,
        hydrostatic_stiffness: c,
        external_damping: [[0.0; 6]; 6],
        external_stiffness: [[0.0; 6]; 6],
        cog_m: [0.0, 0.0, 0.0],
        far_field_drift: false,
        near_field_drift: false,
        limits: false,
        settings: SolverSettings::default(),
    }
}

/// One frequency of `spec` on an n_theta × n_phi hemisphere mesh in `formulation`.
fn one_frequency(n_theta: usize, n_phi: usize, formulation: Formulation, bencher: divan::Bencher) {
    let b = body(n_theta, n_phi);
    let mut s = spec();
    s.settings.formulation = formulation;
    let omega = s.omega_rad_s[0];
    bencher.bench(|| solve_frequency(&b, &s, omega).expect("solve"));
}

/// 64 × 16 = 1024 panels: assembly, LU and all 9 solves, forces, Kochin functions.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn frequency_1024_panels(bencher: divan::Bencher) {
    one_frequency(64, 16, Formulation::Source, bencher);
}

/// 128 × 32 = 4096 panels.
#[divan::bench(sample_count = 2, sample_size = 1)]
fn frequency_4096_panels(bencher: divan::Bencher) {
    one_frequency(128, 32, Formulation::Source, bencher);
}

/// The potential formulation, 1024 panels (the accuracy of ≈ 4× the panels of
/// the source formulation, docs/validation/bem.md).
#[divan::bench(sample_count = 5, sample_size = 1)]
fn frequency_1024_panels_potential(bencher: divan::Bencher) {
    one_frequency(64, 16, Formulation::Potential, bencher);
}

/// The potential formulation, 4096 panels.
#[divan::bench(sample_count = 2, sample_size = 1)]
fn frequency_4096_panels_potential(bencher: divan::Bencher) {
    one_frequency(128, 32, Formulation::Potential, bencher);
}

/// Assembly alone (normal-derivative and potential matrices), 1024 panels.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn assembly_1024_panels(bencher: divan::Bencher) {
    let b = body(64, 16);
    let settings = SolverSettings {
        velocities: false,
        ..SolverSettings::default()
    };
    let fs = FreeSurface::Deep {
        omega_rad_s: 9.81f64.sqrt(),
        wave_number_rad_m: 1.0,
    };
    bencher.bench(|| assemble(&b, fs, &settings).expect("assemble"));
}

/// Dense complex LU (faer, partial pivoting) of an n × n matrix: the
/// assembled 1024-panel matrix, and a 4096 diagonally dominant random-phase
/// matrix (8n³/3 real flops).
#[divan::bench(args = [1024, 4096], sample_count = 3, sample_size = 1)]
fn lu(bencher: divan::Bencher, n: usize) {
    use faer::Mat;
    use num_complex::Complex64 as C;
    let a = Mat::<C>::from_fn(n, n, |i, j| {
        let t = ((i * 7919 + j * 104_729) % 1000) as f64 * 0.006_283;
        C::from_polar(if i == j { n as f64 } else { 1.0 }, t)
    });
    bencher.bench(|| a.partial_piv_lu());
}

/// One finite-depth wave-part evaluation (value + gradient), Kh = 2, both
/// branches: the integral form (R < 2h) and John's series (R ≥ 2h).
#[divan::bench(args = [0.5, 3.0], sample_count = 20, sample_size = 100)]
fn finite_depth_green(r_over_h: f64) -> moorsim_bem::green::finite::FiniteWavePart {
    moorsim_bem::green::finite::wave_part(divan::black_box(2.0), 1.0, divan::black_box(r_over_h), -0.3, -0.6)
}
