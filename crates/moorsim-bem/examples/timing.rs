//! Development timing aid: `timing N [out.gdf]` (hemisphere, N panels around).
//! MODE=assemble|frequency (default frequency), REPEAT=k, NPHI (polar panels,
//! default N/4), ITER_MIN (SolverSettings::iterative_min_unknowns), DRIFT=1,
//! FORMULATION=potential, FS=infinite (MODE=assemble without the wave part).
//! With `out.gdf` the mesh is written for the Capytaine comparison
//! (tests/data/README.md).
use moorsim_bem::BemBody;
use moorsim_bem::analysis::{AnalysisSpec, solve_frequency};
use moorsim_bem::solver::{FreeSurface, SolverSettings, assemble};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::generators::hemisphere;
use std::time::Instant;

fn env_f64(name: &str, default: f64) -> f64 {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// FORMULATION=potential selects the potential formulation.
fn formulation() -> moorsim_bem::solver::Formulation {
    match std::env::var("FORMULATION").as_deref() {
        Ok("potential") => moorsim_bem::solver::Formulation::Potential,
        _ => moorsim_bem::solver::Formulation::Source,
    }
}

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(64);
    let nphi: usize = std::env::var("NPHI")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(n / 4);
    let mesh = hemisphere(1.0, n, nphi, false).expect("mesh");
    if let Some(path) = std::env::args().nth(2) {
        std::fs::write(&path, moorsim_mesh::io::write_gdf(&mesh, "hemisphere", 9.81)).expect("write");
    }
    let b = BemBody::new(&mesh, None).expect("body");
    let mode = std::env::var("MODE").unwrap_or_else(|_| "frequency".into());
    let repeat: usize = std::env::var("REPEAT")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let kr: f64 = std::env::var("KR")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0);
    let omega = (9.81f64 * kr).sqrt();
    // FS=infinite assembles the ω → ∞ problem (no wave part), to time the rest
    let fs = if std::env::var("FS").as_deref() == Ok("infinite") {
        FreeSurface::InfiniteFrequency
    } else {
        FreeSurface::Deep {
            omega_rad_s: omega,
            wave_number_rad_m: kr,
        }
    };
    let mut m = [[0.0; 6]; 6];
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = 1.0e3;
    }
    let mut c = [[0.0; 6]; 6];
    c[2][2] = 3.0e4;
    let spec = AnalysisSpec {
        water: Water {
            depth: WaterDepth::Infinite,
            rho_kg_m3: 1025.0,
            g_m_s2: 9.81,
        },
        omega_rad_s: vec![omega],
        headings_deg: vec![180.0, 135.0, 90.0],
        mass_matrix: m,
        hydrostatic_stiffness: c,
        external_damping: [[0.0; 6]; 6],
        external_stiffness: [[0.0; 6]; 6],
        cog_m: [0.0; 3],
        far_field_drift: std::env::var("DRIFT").is_ok(),
        near_field_drift: std::env::var("DRIFT").is_ok(),
        limits: false,
        settings: SolverSettings {
            iterative_min_unknowns: std::env::var("ITER_MIN")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(512),
            exact_ratio: env_f64("EXACT", 4.0),
            near_field_ratio: env_f64("NEAR", 8.0),
            formulation: formulation(),
            ..SolverSettings::default()
        },
    };
    if std::env::var("FAER_SEQ").is_ok() {
        faer::set_global_parallelism(faer::Par::Seq);
    }
    let _ = moorsim_bem::green::deep::f0_f1(2.0, 0.5);
    let _ = moorsim_bem::green::deep::f0_f1(0.2, 0.5);
    for _ in 0..repeat {
        let t = Instant::now();
        if mode == "assemble" {
            let s = SolverSettings {
                velocities: false,
                formulation: formulation(),
                ..SolverSettings::default()
            };
            let _ = assemble(&b, fs, &s).expect("assemble");
        } else {
            let r = solve_frequency(&b, &spec, omega).expect("solve");
            let v = 2.0 / 3.0 * std::f64::consts::PI * 1025.0;
            println!(
                "A33 {:.4} B33 {:.4} A11 {:.4} B11 {:.4} B33far {:.4} B11far {:.4}",
                r.added_mass[2][2] / v,
                r.damping[2][2] / v / omega,
                r.added_mass[0][0] / v,
                r.damping[0][0] / v / omega,
                r.damping_far_field[2][2] / v / omega,
                r.damping_far_field[0][0] / v / omega
            );
        }
        println!("{} panels: {mode} {:?}", b.elements.len(), t.elapsed());
        if std::env::var("DRIFT").is_ok() && mode != "assemble" {
            let r = solve_frequency(&b, &spec, omega).expect("solve");
            let (f, n) = (r.drift_far_field.expect("far"), r.drift_near_field.expect("near"));
            println!("drift 180°: far {:.5e} near {:.5e}", f[0][0], n[0][0]);
        }
    }
}
