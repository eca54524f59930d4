//! The single point moored tanker of Wichers (1988) ch. 6 from a
//! hydrodynamic database, with the library crates alone: the Table 2.1 +
//! Table 6.1 data as a `HydroDb` (written to JSON and read back, as any
//! solver's `hydrodb.json` would be), its masses and drift QTF about G, the
//! wind + current + hawser model of the builder, the equilibrium, its
//! stability and a 30-minute simulation of environment 2.
//! `cargo run -p moorsim-sim --example spm_from_hydrodb`.

use moorsim_hydro::HydroDb;
use moorsim_sim::drift_loads::DriftAmplitudeModel;
use moorsim_sim::hydrodb_inputs::{HydroDbOptions, spm_hydro_inputs};
use moorsim_sim::spm_simulation::{SimulationMethod, simulate, statistics};
use moorsim_sim::stability::stability;
use moorsim_sim::wichers_tanker::{
    Loading, OperationalEnvironment, TF_N, operational_set_up_with, table_6_1_hydrodb, wind_current_model,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let json = table_6_1_hydrodb()?.to_json()?;
    let db = HydroDb::from_json(&json, "table-6-1.json")?;
    let inputs = spm_hydro_inputs(&db, &HydroDbOptions::default())?;
    let r = &inputs.report;
    println!(
        "G at {:?} ({}), {}; drift `{}`",
        r.centre_of_gravity_m,
        r.centre_of_gravity_source.name(),
        r.added_mass_description(),
        r.drift_method
    );
    let env = OperationalEnvironment::Two;
    let mut model = wind_current_model(
        Loading::Intermediate,
        90.0,
        1.03,
        180.0,
        30.9,
        env.directions_deg().1,
    )?;
    model.vessel = inputs.apply_to(&model.vessel);
    let duration_s = 1800.0;
    let set_up = operational_set_up_with(
        env,
        model,
        &inputs.drift.qtf,
        DriftAmplitudeModel::SmallAmplitude,
        300,
        duration_s,
        2371,
    )?;
    let eq = &set_up.equilibrium;
    let st = stability(&set_up.model, eq)?;
    println!(
        "equilibrium heading {:.2} deg, hawser {:.1} tf, {}",
        eq.heading_rad.to_degrees(),
        eq.lines[0].tension_n / TF_N,
        st.class.name()
    );
    let method = SimulationMethod::Adaptive {
        rtol: 1e-7,
        max_step_s: 5.0,
    };
    let rec = simulate(&set_up.model, eq.state(), duration_s, 2.0, method)?;
    let s = statistics(&rec, 600.0)?;
    println!(
        "hawser tension mean {:.1} tf, sigma {:.1} tf, max {:.1} tf; heading sigma {:.2} deg",
        s.tension.mean / TF_N,
        s.tension.sigma / TF_N,
        s.tension.max / TF_N,
        s.heading.sigma.to_degrees()
    );
    Ok(())
}
