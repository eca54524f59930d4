//! The assembly's reciprocity shortcut (pairs on the one-point rule both ways
//! evaluated once, no symmetry planes) gives the same matrices as evaluating
//! every ordered pair: all three matrices of the source formulation (with the
//! velocity gradients) and both of the potential formulation, deep and finite
//! depth, with and without the lid. Agreement to 1e-12 of the largest entry
//! (rounding: the transposed entries are scaled by an area ratio).

use faer::Mat;
use moorsim_bem::BemBody;
use moorsim_bem::solver::{Formulation, FreeSurface, SolverSettings, assemble};
use moorsim_mesh::generators::hemisphere;
use num_complex::Complex64 as C;

use crate::common;

fn max_abs(m: &Mat<C>) -> f64 {
    let mut s: f64 = 0.0;
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            s = s.max(m[(i, j)].norm());
        }
    }
    s
}

fn max_diff(a: &Mat<C>, b: &Mat<C>) -> f64 {
    let mut s: f64 = 0.0;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            s = s.max((a[(i, j)] - b[(i, j)]).norm());
        }
    }
    s
}

#[test]
fn reciprocity_shortcut_equals_the_full_assembly() {
    // 256 panels; 64 in finite depth at finite frequency (its Green function
    // costs ≈ 20× the deep one near the body)
    let fine = hemisphere(1.0, 32, 8, false).expect("mesh");
    let coarse = hemisphere(1.0, 16, 4, false).expect("mesh");
    let deep = FreeSurface::Deep {
        omega_rad_s: 9.81f64.sqrt(),
        wave_number_rad_m: 1.0,
    };
    let finite = FreeSurface::Finite {
        omega_rad_s: 9.81f64.sqrt(),
        wave_number_rad_m: 1.0,
        depth_m: 3.0,
    };
    let cases = [
        (deep, Formulation::Source, true, true),
        (deep, Formulation::Potential, false, false),
        (deep, Formulation::Potential, true, false),
        (finite, Formulation::Source, false, true),
        (finite, Formulation::Potential, false, false),
        (
            FreeSurface::InfiniteFrequency,
            Formulation::Potential,
            false,
            false,
        ),
        (
            FreeSurface::FiniteDepthInfiniteFrequency { depth_m: 3.0 },
            Formulation::Source,
            false,
            true,
        ),
        (
            FreeSurface::FiniteDepthZeroFrequency { depth_m: 3.0 },
            Formulation::Potential,
            false,
            false,
        ),
    ];
    for (fs, formulation, with_lid, velocities) in cases {
        let mesh = if matches!(fs, FreeSurface::Finite { .. }) {
            &coarse
        } else {
            &fine
        };
        let lid = mesh.waterplane_lid_at(0.15, -1e-3).expect("lid");
        let body = BemBody::new(mesh, with_lid.then_some(&lid)).expect("body");
        let on = SolverSettings {
            formulation,
            velocities,
            ..SolverSettings::default()
        };
        let off = SolverSettings {
            reciprocity: false,
            ..on
        };
        let (a, b) = (
            assemble(&body, fs, &on).expect("assemble"),
            assemble(&body, fs, &off).expect("assemble"),
        );
        let mut pairs = vec![(&a.system[0], &b.system[0]), (&a.potential[0], &b.potential[0])];
        if let (Some(ga), Some(gb)) = (a.gradient.as_ref(), b.gradient.as_ref()) {
            for k in 0..3 {
                pairs.push((&ga[0][k], &gb[0][k]));
            }
        }
        for (k, (x, y)) in pairs.into_iter().enumerate() {
            let d = max_diff(x, y) / max_abs(y);
            println!("{fs:?} {formulation:?} lid {with_lid} matrix {k}: relative difference {d:.2e}");
            assert!(d < 1e-12, "{fs:?} {formulation:?} matrix {k}: {d}");
        }
    }
}

/// The potential formulation's S·V_n formed during the assembly
/// (`assemble_with_rhs`, S not stored) gives the same solution as the product
/// with the stored S: full mesh (tile path) and quarter mesh with both symmetry
/// planes (column path, 4 parities), with the lid; to 1e-12 of the largest
/// potential.
#[test]
fn fused_right_hand_sides_equal_the_matrix_product() {
    use moorsim_bem::solver::{assemble_with_rhs, solve};
    let fs = FreeSurface::Deep {
        omega_rad_s: 9.81f64.sqrt(),
        wave_number_rad_m: 1.0,
    };
    let settings = SolverSettings {
        formulation: Formulation::Potential,
        velocities: false,
        ..SolverSettings::default()
    };
    let half = hemisphere(1.0, 32, 8, true).expect("mesh");
    let quarter = common::quarter(&half);
    let full = hemisphere(1.0, 32, 8, false).expect("mesh");
    for (name, mesh) in [("full", &full), ("quarter", &quarter)] {
        let lid = mesh.waterplane_lid_at(0.15, -1e-3).expect("lid");
        let body = BemBody::new(mesh, Some(&lid)).expect("body");
        // radiation right-hand sides and one incident-like complex one
        let mut rhs: Vec<Vec<C>> = (0..6)
            .map(|j| {
                body.elements
                    .iter()
                    .map(|el| C::new(el.generalised_normal[j], 0.0))
                    .collect()
            })
            .collect();
        rhs.push(
            body.elements
                .iter()
                .map(|el| C::from_polar(el.flat.normal[2], el.flat.centroid[0]))
                .collect(),
        );
        let plain = solve(&body, &assemble(&body, fs, &settings).expect("assemble"), &rhs).expect("solve");
        let fused = solve(
            &body,
            &assemble_with_rhs(&body, fs, &settings, Some(&rhs)).expect("assemble"),
            &rhs,
        )
        .expect("solve");
        let scale = plain
            .potential
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(v.norm()));
        let diff = plain
            .potential
            .iter()
            .flatten()
            .zip(fused.potential.iter().flatten())
            .fold(0.0f64, |m, (a, b)| m.max((a - b).norm()));
        println!(
            "{name}: fused vs stored S relative difference {:.2e}",
            diff / scale
        );
        assert!(diff < 1e-12 * scale, "{name}: {diff} vs {scale}");
    }
}
