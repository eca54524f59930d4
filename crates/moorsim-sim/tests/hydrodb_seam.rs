//! The seam test of issue 13: a `HydroDb` built from the Table 6.1 drift
//! QTFs and the Table 2.1 vessel (`wichers_tanker::table_6_1_hydrodb`), read
//! back through `hydrodb_inputs::spm_hydro_inputs`, gives the same vessel,
//! the same QTF and therefore the same equilibria, stability and simulation
//! statistics as the CSV-fed set-up of the `spm-tanker` example — to
//! round-off (the database is about G, so moving it is the identity; every
//! number is copied, none recomputed, and we assert exact equality where
//! that holds, 1e-12 relative elsewhere).

use moorsim_hydro::{DriftMode, Heading, HydroDb};
use moorsim_sim::drift_loads::DriftAmplitudeModel;
use moorsim_sim::hydrodb_inputs::{CentreOfGravitySource, HydroDbOptions, spm_hydro_inputs};
use moorsim_sim::spm_simulation::{SimulationMethod, simulate, statistics};
use moorsim_sim::stability::stability;
use moorsim_sim::wichers_tanker::{
    Loading, OperationalEnvironment, operational_set_up, operational_set_up_with, table_6_1_hydrodb,
    table_6_1_qtf, tanker, wind_current_model,
};

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1e-300),
        "{what}: {a:e} vs {b:e}"
    );
}

/// The database survives its JSON round trip (what the CLI reads).
fn db() -> HydroDb {
    let db = table_6_1_hydrodb().unwrap();
    HydroDb::from_json(&db.to_json().unwrap(), "table-6-1.json").unwrap()
}

#[test]
fn vessel_and_qtf_from_the_database_equal_the_csv_fed_ones() {
    let inputs = spm_hydro_inputs(&db(), &HydroDbOptions::default()).unwrap();
    assert_eq!(
        inputs.report.centre_of_gravity_source,
        CentreOfGravitySource::MassMatrix
    );
    assert_eq!(inputs.report.centre_of_gravity_m, [0.0; 3]);
    assert_eq!(inputs.report.drift_method, "wichers_table_6_1");
    let table = tanker(Loading::Intermediate).vessel;
    // The particulars the database does not hold stay the table's.
    let from_db = inputs.apply_to(&table);
    assert_eq!(from_db, table, "vessel from the database");
    let (a, b) = (table_6_1_qtf().unwrap(), &inputs.drift.qtf);
    assert_eq!(a.omega_rad_s(), b.omega_rad_s());
    assert_eq!(a.headings_deg(), b.headings_deg());
    for mode in DriftMode::ALL {
        assert_eq!(a.tabulated(mode), b.tabulated(mode), "{mode:?}");
        for h in [0.0, 13.0, 90.0, 200.0, 333.0] {
            for w in [0.31, 0.5, 0.77, 1.1] {
                let (x, y) = (
                    a.value(mode, w, Heading::from_degrees(h)),
                    b.value(mode, w, Heading::from_degrees(h)),
                );
                assert_eq!(x, y, "{mode:?} at {w} rad/s, {h} deg");
            }
        }
    }
}

/// Equilibria, stability and 1-hour simulation statistics of the three ch.
/// 6 environments, CSV-fed and database-fed.
#[test]
fn spm_tanker_results_are_unchanged_through_the_database() {
    let inputs = spm_hydro_inputs(&db(), &HydroDbOptions::default()).unwrap();
    for (env, model, seed) in [
        (
            OperationalEnvironment::One,
            DriftAmplitudeModel::LargeAmplitude,
            2369,
        ),
        (
            OperationalEnvironment::Two,
            DriftAmplitudeModel::SmallAmplitude,
            2371,
        ),
        (
            OperationalEnvironment::Three,
            DriftAmplitudeModel::SmallAmplitude,
            2371,
        ),
    ] {
        let (duration, components) = (3600.0, 300);
        let csv = operational_set_up(env, model, components, duration, seed).unwrap();
        let mut base = wind_current_model(
            Loading::Intermediate,
            90.0,
            1.03,
            180.0,
            30.9,
            env.directions_deg().1,
        )
        .unwrap();
        base.vessel = inputs.apply_to(&base.vessel);
        let via_db =
            operational_set_up_with(env, base, &inputs.drift.qtf, model, components, duration, seed).unwrap();
        let (e1, e2) = (&csv.equilibrium, &via_db.equilibrium);
        close(e1.heading_rad, e2.heading_rad, "equilibrium heading");
        close(e1.position_m[0], e2.position_m[0], "x");
        close(e1.position_m[1], e2.position_m[1], "y");
        close(e1.lines[0].tension_n, e2.lines[0].tension_n, "static tension");
        let (s1, s2) = (
            stability(&csv.model, e1).unwrap(),
            stability(&via_db.model, e2).unwrap(),
        );
        assert_eq!(s1.class, s2.class);
        close(s1.max_growth_rate_1_s, s2.max_growth_rate_1_s, "growth rate");
        let method = SimulationMethod::Adaptive {
            rtol: 1e-7,
            max_step_s: 5.0,
        };
        let run = |set_up: &moorsim_sim::wichers_tanker::OperationalSetUp| {
            let y0 = set_up.equilibrium.state();
            let rec = simulate(&set_up.model, y0, duration, 2.0, method).unwrap();
            statistics(&rec, 1200.0).unwrap()
        };
        let (a, b) = (run(&csv), run(&via_db));
        for (x, y, what) in [
            (a.tension.mean, b.tension.mean, "tension mean"),
            (a.tension.sigma, b.tension.sigma, "tension sigma"),
            (a.tension.max, b.tension.max, "tension max"),
            (a.heading.mean, b.heading.mean, "heading mean"),
            (a.heading.sigma, b.heading.sigma, "heading sigma"),
            (a.fairlead_x.sigma, b.fairlead_x.sigma, "fairlead x sigma"),
        ] {
            close(x, y, what);
        }
        println!(
            "{env:?}: heading {:.4} deg, {}; tension mean {:.1} kN sigma {:.1} kN (CSV and database identical)",
            e1.heading_rad.to_degrees(),
            s1.class.name(),
            a.tension.mean / 1e3,
            a.tension.sigma / 1e3
        );
    }
}
