//! Benchmarks of the mooring lines (issue 15): one catenary solve with its
//! analytic Jacobian on the MoorPy cross-check cases, and the equilibrium
//! and stiffness of an 18-line turret.

use moorsim_sim::mooring::catenary::{Catenary, LineSegment};
use moorsim_sim::mooring::{MooringElement, MooringLine, Pose, SpreadMooring};

fn main() {
    divan::main();
}

const G: f64 = 9.80665;

fn chain(l: f64, cb: f64) -> LineSegment {
    LineSegment {
        length_m: l,
        weight_n_m: 0.87 * 19.9e3 * 0.01 * G,
        ea_n: 85.4e9 * 0.01,
        seabed_friction: cb,
        mbl_n: None,
    }
}

/// (name, XF, ZF, line): the single-segment MoorPy cases of tests/data.
fn cases() -> Vec<(&'static str, f64, f64, Catenary)> {
    vec![
        (
            "suspended_uplift",
            400.0,
            150.0,
            Catenary::single(chain(420.0, 0.0)),
        ),
        ("touchdown", 400.0, 150.0, Catenary::single(chain(500.0, 0.0))),
        (
            "touchdown_friction",
            600.0,
            150.0,
            Catenary::single(chain(700.0, 0.05)),
        ),
        ("nearly_slack", 660.0, 150.0, Catenary::single(chain(800.0, 0.0))),
    ]
}

#[divan::bench(args = ["suspended_uplift", "touchdown", "touchdown_friction", "nearly_slack"])]
fn line_solve_with_jacobian(bencher: divan::Bencher, name: &str) {
    let (_, xf, zf, line) = cases().into_iter().find(|c| c.0 == name).unwrap();
    bencher.bench(|| {
        line.solve(divan::black_box(xf), divan::black_box(zf), "line")
            .unwrap()
            .stiffness
    });
}

/// 18 chain lines (6 groups of 3) in 200 m on one body.
fn eighteen_lines() -> SpreadMooring {
    let lines = (0..18)
        .map(|i| {
            let a = (60.0 * (i / 3) as f64 + 5.0 * (i % 3) as f64 - 5.0).to_radians();
            let (s, c) = a.sin_cos();
            MooringLine {
                name: format!("line[{i}]"),
                anchor_m: [900.0 * c, 900.0 * s, -200.0],
                fairlead_body_m: [10.0 * c, 10.0 * s, -15.0],
                line: Catenary::single(chain(1000.0, 1.0)),
            }
        })
        .collect();
    SpreadMooring { lines }
}

#[divan::bench]
fn turret_18_lines_equilibrium_and_stiffness(bencher: divan::Bencher) {
    let system = eighteen_lines();
    let free = [true, true, false, false, false, true];
    let mut kb = [[0.0; 6]; 6];
    kb[5][5] = 1e9;
    bencher.bench(|| {
        let off = system
            .equilibrium(
                &Pose::planar(0.0, 0.0, 0.0),
                &[1.5e6, 0.5e6, 0.0, 0.0, 0.0, 0.0],
                &kb,
                free,
            )
            .unwrap();
        system.stiffness(&off.pose).unwrap()
    });
}
