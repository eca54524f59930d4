//! Finite depth: the limit Green functions (image series, eigenfunction
//! expansion), the zero-/infinite-frequency added mass, and the cost of the
//! finite-depth mean drift on one frequency (fixed bottom-mounted cylinder
//! a = 1 m, h = 3 m, 32 × 10 panels, both symmetry planes, ka = 1).
//!
//! The finite-depth wave-part table (`green::finite_table`, issue 14): its
//! construction for one frequency, and 1000 evaluations (value + 3
//! derivatives) against the direct integral it replaces.
//!
//! `cargo bench -p moorsim-bem --bench finite_depth`

use moorsim_bem::BemBody;
use moorsim_bem::analysis::{AnalysisSpec, limit_added_mass, solve_frequency};
use moorsim_bem::green::finite::{DepthLimit, limit_part, wave_part};
use moorsim_bem::green::finite_table::FiniteDepthTable;
use moorsim_bem::solver::{FreeSurface, SolverSettings};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::generators::vertical_cylinder;

fn main() {
    divan::main();
}

const H: f64 = 3.0;

fn water() -> Water {
    Water {
        depth: WaterDepth::Finite(H),
        rho_kg_m3: 1025.0,
        g_m_s2: 9.81,
    }
}

fn cylinder() -> BemBody {
    let half = vertical_cylinder(1.0, H, 32, 1, 10, true, true).expect("mesh");
    let quarter = half
        .symmetric_part(moorsim_mesh::Symmetry {
            yz_plane: true,
            ..half.symmetry
        })
        .expect("symmetric");
    BemBody::new(&quarter, None).expect("body")
}

fn spec(drift: bool) -> AnalysisSpec {
    let mut m = [[0.0; 6]; 6];
    let mut k = [[0.0; 6]; 6];
    for i in 0..6 {
        m[i][i] = 1.0;
        k[i][i] = 1e14;
    }
    let omega = (9.81f64 * (1.0f64 * H).tanh()).sqrt();
    AnalysisSpec {
        water: water(),
        omega_rad_s: vec![omega],
        headings_deg: vec![0.0],
        mass_matrix: m,
        hydrostatic_stiffness: [[0.0; 6]; 6],
        external_damping: [[0.0; 6]; 6],
        external_stiffness: k,
        cog_m: [0.0; 3],
        far_field_drift: drift,
        near_field_drift: drift,
        limits: false,
        settings: SolverSettings {
            velocities: drift,
            ..SolverSettings::default()
        },
    }
}

/// One value + gradient of the ω → ∞ limit part at R = 0.2h (image series).
#[divan::bench]
fn limit_images_infinite_frequency() -> [f64; 4] {
    limit_part(
        DepthLimit::InfiniteFrequency,
        divan::black_box(H),
        0.6,
        -0.5,
        -1.2,
    )
}

/// The same for ω → 0 (image series with the integral tail).
#[divan::bench]
fn limit_images_zero_frequency() -> [f64; 4] {
    limit_part(DepthLimit::ZeroFrequency, divan::black_box(H), 0.6, -0.5, -1.2)
}

/// ω → ∞ at R = h (eigenfunction expansion).
#[divan::bench]
fn limit_modes_infinite_frequency() -> [f64; 4] {
    limit_part(
        DepthLimit::InfiniteFrequency,
        divan::black_box(H),
        3.0,
        -0.5,
        -1.2,
    )
}

/// Both limits of the cylinder (assembly + LU + 6 radiation solves each).
#[divan::bench(sample_count = 5, sample_size = 1)]
fn limits_cylinder_320_panels() -> f64 {
    let b = cylinder();
    let s = SolverSettings::default();
    let a0 = limit_added_mass(&b, &water(), FreeSurface::ZeroFrequency, &s).expect("A(0)");
    let ai = limit_added_mass(&b, &water(), FreeSurface::InfiniteFrequency, &s).expect("A(inf)");
    a0[0][0] + ai[0][0]
}

/// One finite-depth frequency without drift.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn frequency_cylinder_320_panels(bencher: divan::Bencher) {
    let (b, s) = (cylinder(), spec(false));
    let omega = s.omega_rad_s[0];
    bencher.bench(|| solve_frequency(&b, &s, omega).expect("solve"));
}

/// The same with far- and near-field drift (velocities, waterline potential).
#[divan::bench(sample_count = 5, sample_size = 1)]
fn frequency_cylinder_320_panels_with_drift(bencher: divan::Bencher) {
    let (b, s) = (cylinder(), spec(true));
    let omega = s.omega_rad_s[0];
    bencher.bench(|| solve_frequency(&b, &s, omega).expect("solve"));
}

/// The cylinder case of issue 14 (h = 50 m) at ω = 0.8 rad/s: K = ω²/g.
const TABLE_K: f64 = 0.64 / 9.81;
const TABLE_H: f64 = 50.0;

/// 1000 (R, z, ζ) points spread over R < 2h and the depth.
fn table_points() -> Vec<(f64, f64, f64)> {
    (0..1000)
        .map(|i| {
            let t = i as f64 / 1000.0;
            let r = 1.99 * TABLE_H * ((7.0 * t) % 1.0);
            let z = -TABLE_H * ((3.0 * t) % 1.0);
            let zeta = -TABLE_H * ((11.0 * t + 0.3) % 1.0);
            (r, z, zeta)
        })
        .collect()
}

/// Building the table of one frequency (done once per frequency).
#[divan::bench(sample_count = 10)]
fn finite_table_build() -> FiniteDepthTable {
    FiniteDepthTable::new(divan::black_box(TABLE_K), TABLE_H)
}

/// 1000 evaluations through the table (value + ∂R, ∂z, ∂ζ).
#[divan::bench(sample_count = 20)]
fn finite_table_evaluate_1000(bencher: divan::Bencher) {
    let table = FiniteDepthTable::new(TABLE_K, TABLE_H);
    let points = table_points();
    bencher.bench_local(|| {
        points
            .iter()
            .map(|&(r, z, zeta)| table.wave_part(r, z, zeta).g.re)
            .sum::<f64>()
    });
}

/// The same 1000 evaluations by the direct integral (what the table replaced).
#[divan::bench(sample_count = 5)]
fn finite_direct_evaluate_1000(bencher: divan::Bencher) {
    let points = table_points();
    bencher.bench_local(|| {
        points
            .iter()
            .map(|&(r, z, zeta)| wave_part(TABLE_K, TABLE_H, r, z, zeta).g.re)
            .sum::<f64>()
    });
}
