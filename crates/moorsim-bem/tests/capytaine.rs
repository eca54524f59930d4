//! Peer comparison: moorsim-bem against Capytaine 3.0.0 on the same mesh (the
//! moorsim-mesh hemisphere R = 1 m, 64 × 16 = 1024 panels, written as .gdf),
//! deep water, KR = 1, rotation centre = origin, headings 180°, 135°, 90°.
//! Reference numbers: `tests/data/capytaine_hemisphere_1024.json`, produced by
//! `tests/data/capytaine_hemisphere.py` (see tests/data/README.md); Capytaine's
//! e^{−iωt} excitation is stored conjugated (moorsim's e^{+iωt}).
//!
//! Both codes are constant-panel source methods with exact Rankine integrals
//! near the collocation point, so on the same mesh they should agree far more
//! closely than either agrees with Hulme's exact values (about 2 % at this
//! resolution): the tolerances are 0.5 % of the largest diagonal term. They
//! differ in the quadrature of the wave part (Capytaine: one point per panel
//! and its own tabulation) and in moorsim's panel-averaged potential.
//! The potential formulation is compared with Capytaine's direct method the
//! same way (second test).
//! Our run uses both planes of symmetry (256 stored panels): the geometry is
//! the same 1024-panel mesh.

#![allow(clippy::needless_range_loop)]

use moorsim_bem::analysis::{AnalysisSpec, solve_frequency};
use moorsim_bem::{BemBody, SolverSettings};
use moorsim_core::{Water, WaterDepth};
use moorsim_mesh::generators::hemisphere;

use moorsim_bem::solver::Formulation;

use crate::common;

fn reference(text: &str) -> serde_json::Value {
    serde_json::from_str(text).expect("reference json")
}

fn matrix(v: &serde_json::Value) -> Vec<Vec<f64>> {
    v.as_array()
        .expect("rows")
        .iter()
        .map(|r| {
            r.as_array()
                .expect("row")
                .iter()
                .map(|x| x.as_f64().expect("number"))
                .collect()
        })
        .collect()
}

#[test]
fn hemisphere_matches_capytaine_on_the_same_mesh() {
    compare(
        &reference(include_str!("data/capytaine_hemisphere_1024.json")),
        Formulation::Source,
    );
}

/// The potential formulation against Capytaine's direct method
/// (`BEMSolver(method="direct")`, `data/capytaine_hemisphere_1024_direct.json`):
/// the same equation on the same mesh, same 0.5 % tolerance.
#[test]
fn potential_formulation_matches_capytaine_direct_on_the_same_mesh() {
    compare(
        &reference(include_str!("data/capytaine_hemisphere_1024_direct.json")),
        Formulation::Potential,
    );
}

fn compare(refv: &serde_json::Value, formulation: Formulation) {
    let omega = refv["omega_rad_s"].as_f64().expect("omega");
    let half = hemisphere(1.0, 64, 16, true).expect("mesh");
    let q = common::quarter(&half);
    assert_eq!(
        q.n_panels_full(),
        refv["panels"].as_u64().expect("panels") as usize
    );
    let body = BemBody::new(&q, None).expect("body");
    let mut m = [[0.0; 6]; 6];
    for i in 0..6 {
        m[i][i] = 1.0e3;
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
        far_field_drift: false,
        near_field_drift: false,
        limits: false,
        settings: SolverSettings {
            formulation,
            ..SolverSettings::default()
        },
    };
    let r = solve_frequency(&body, &spec, omega).expect("solve");
    let a_ref = matrix(&refv["added_mass"]);
    let b_ref = matrix(&refv["damping"]);
    let scale_a = a_ref[0][0].abs().max(a_ref[2][2].abs());
    let scale_b = b_ref[0][0].abs().max(b_ref[2][2].abs());
    for (i, j) in [(0, 0), (1, 1), (2, 2), (4, 4), (0, 4), (4, 0), (1, 3)] {
        let (a, b) = (r.added_mass[i][j], r.damping[i][j]);
        println!(
            "A{}{}: ours {a:.6e} Capytaine {:.6e} ({:+.3} %)  B{}{}: ours {b:.6e} Capytaine {:.6e} ({:+.3} %)",
            i + 1,
            j + 1,
            a_ref[i][j],
            100.0 * (a - a_ref[i][j]) / a_ref[i][j].abs().max(1e-300),
            i + 1,
            j + 1,
            b_ref[i][j],
            100.0 * (b - b_ref[i][j]) / b_ref[i][j].abs().max(1e-300)
        );
        assert!(
            (a - a_ref[i][j]).abs() < 5e-3 * scale_a,
            "A{i}{j}: {a} vs {}",
            a_ref[i][j]
        );
        assert!(
            (b - b_ref[i][j]).abs() < 5e-3 * scale_b,
            "B{i}{j}: {b} vs {}",
            b_ref[i][j]
        );
    }
    let xr = matrix(&refv["excitation_re"]);
    let xi = matrix(&refv["excitation_im"]);
    for ib in 0..3 {
        let scale = (0..3).map(|k| xr[ib][k].hypot(xi[ib][k])).fold(0.0, f64::max);
        for k in 0..6 {
            let ours = r.excitation[ib][k];
            let (re, im) = (xr[ib][k], xi[ib][k]);
            let d = (ours.re - re).hypot(ours.im - im);
            if re.hypot(im) > 1e-3 * scale {
                println!(
                    "X{} heading {}: ours {:.5e}{:+.5e}i Capytaine {re:.5e}{im:+.5e}i (|Δ| {:.3} %)",
                    k + 1,
                    refv["headings_deg"][ib],
                    ours.re,
                    ours.im,
                    100.0 * d / re.hypot(im)
                );
            }
            assert!(d < 5e-3 * scale, "X{k} heading {ib}: {ours} vs {re}{im:+}i");
        }
    }
}
