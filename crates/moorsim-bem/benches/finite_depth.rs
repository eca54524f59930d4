//! Finite depth: the limit Green functions (image series, eigenfunction
//! expansion), the zero-/infinite-frequency added mass, and the cost of the
//! finite-depth mean drift on one frequency (fixed bottom-mounted cylinder
//! a = 1 m, h = 3 m, 32 × 10 panels, both symmetry planes, ka = 1).
//!
//! `cargo bench -p moorsim-bem --bench finite_depth`

use moorsim_bem::BemBody;
use moorsim_bem::analysis::{AnalysisSpec, limit_added_mass, solve_frequency};
use moorsim_bem::green::finite::{DepthLimit, limit_part};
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
