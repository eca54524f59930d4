//! Issue 13 benchmarks: reading a WAMIT file set of 50 frequencies × 36
//! headings (`.1`, `.3`, `.3fk`, `.3sc`, `.4`, `.hst`, `.8`, `.9`; target
//! ≤ 20 ms), and building the drift and added-mass inputs of a simulation
//! from a HydroDb of that size (target ≤ 5 ms).
//!
//! Run: `cargo bench -p moorsim-hydro --bench readers`.

use num_complex::Complex64;

use moorsim_hydro::hydro_db::{HeadingFrequencyTable, MeanDriftTable};
use moorsim_hydro::wamit::{self, WamitFile, WamitOptions, WamitText, read_wamit_texts};
use moorsim_hydro::{
    AranhaVelocity, BodySymmetry, DriftMode, DriftQtfOptions, HydroDb, drift_qtf, low_frequency_added_mass,
    rigid_body,
};

fn main() {
    divan::main();
}

fn database(headings_deg: Vec<f64>) -> HydroDb {
    let omega: Vec<f64> = (0..50).map(|k| 0.2 + 0.03 * k as f64).collect();
    let (nw, nh) = (omega.len(), headings_deg.len());
    let mut db = HydroDb::new("bench", "bench", omega, headings_deg);
    let v = |a: usize, b: usize, c: usize| 1.0 + ((a * 31 + b * 7 + c * 3) as f64 * 0.37).sin();
    for iw in 0..nw {
        for i in 0..6 {
            for j in 0..6 {
                db.added_mass[iw][i][j] = 1e6 * v(iw, i, j);
                db.radiation_damping[iw][i][j] = 1e5 * v(j, iw, i);
            }
            db.mass_matrix[i][i] = 2e8;
            db.hydrostatic_stiffness[i][i] = 1e7;
        }
    }
    let table = |s: usize| HeadingFrequencyTable {
        values: (0..nh)
            .map(|ib| {
                (0..nw)
                    .map(|iw| {
                        std::array::from_fn(|k| {
                            Complex64::new(1e6 * v(ib + s, iw, k), -1e5 * v(iw, ib, k + s))
                        })
                    })
                    .collect()
            })
            .collect(),
    };
    db.excitation = table(0);
    db.froude_krylov = Some(table(1));
    db.diffraction = Some(table(2));
    db.rao = Some(table(3));
    for m in ["far_field", "near_field"] {
        db.mean_drift.push(MeanDriftTable {
            method: m.into(),
            values: (0..nh)
                .map(|ib| {
                    (0..nw)
                        .map(|iw| std::array::from_fn(|k| -1e4 * v(ib, iw, k)))
                        .collect()
                })
                .collect(),
        });
    }
    db
}

fn wamit_texts() -> Vec<(WamitFile, String)> {
    let db = database((0..36).map(|k| 10.0 * k as f64).collect());
    vec![
        (WamitFile::AddedMassDamping, wamit::added_mass_damping_1(&db)),
        (WamitFile::Excitation, wamit::excitation_3(&db)),
        (WamitFile::FroudeKrylov, wamit::froude_krylov_3fk(&db)),
        (WamitFile::Scattering, wamit::scattering_3sc(&db)),
        (WamitFile::Rao, wamit::rao_4(&db)),
        (WamitFile::Hydrostatics, wamit::hydrostatics_hst(&db)),
        (
            WamitFile::DriftMomentum,
            wamit::mean_drift(&db, "far_field", &[1, 2, 6]).unwrap_or_default(),
        ),
        (
            WamitFile::DriftPressure,
            wamit::mean_drift(&db, "near_field", &[1, 2, 3, 4, 5, 6]).unwrap_or_default(),
        ),
    ]
}

/// The whole 50 × 36 set, from text to a validated HydroDb.
#[divan::bench(sample_count = 20)]
fn read_wamit_50_frequencies_36_headings(bencher: divan::Bencher) {
    let texts = wamit_texts();
    let views: Vec<WamitText> = texts
        .iter()
        .map(|(kind, text)| WamitText {
            kind: *kind,
            name: kind.extension(),
            text,
        })
        .collect();
    let o = WamitOptions::default();
    bencher.bench_local(|| {
        read_wamit_texts(divan::black_box(&views), "bench", &o).map(|s| s.db.omega_rad_s.len())
    });
}

/// Mass matrix, a11/a22/a26/a66, the diagonal drift QTF (symmetry-completed,
/// moved to G) and Aranha's head-sea surge damping from a 50 × 36 database.
#[divan::bench(sample_count = 20)]
fn build_drift_and_added_mass_inputs(bencher: divan::Bencher) {
    let mut db = database((0..36).map(|k| 5.0 * k as f64).collect());
    db.symmetry = BodySymmetry::PortStarboard;
    let g = [2.0, 0.0, -3.0];
    bencher.bench_local(|| {
        let db = divan::black_box(&db);
        let body = rigid_body(db, g).ok()?;
        let lf = low_frequency_added_mass(db, g).ok()?;
        let d = drift_qtf(db, g, &DriftQtfOptions::default()).ok()?;
        let b = d
            .aranha_damping(DriftMode::Surge, AranhaVelocity::Surge, 180.0)
            .ok()?;
        Some(body.mass_kg + lf.a11_kg + b.damping_qtf_n_s_m3(0.6))
    });
}
