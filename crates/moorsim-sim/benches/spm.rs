//! Benchmarks of the single point moored tanker (issue 3 §9): a 2-hour
//! simulation of the ch. 6 environment 1 (large-amplitude drift model, 300
//! wave components) and a 60 × 60 stability map (rayon).

use moorsim_sim::drift_loads::DriftAmplitudeModel;
use moorsim_sim::spm_simulation::{SimulationMethod, simulate};
use moorsim_sim::stability::mean_model;
use moorsim_sim::stability_map::stability_map;
use moorsim_sim::wichers_tanker::{
    Loading, OperationalEnvironment, OperationalSetUp, operational_set_up, wind_current_model,
};

fn main() {
    divan::main();
}

const TWO_HOURS_S: f64 = 7200.0;

fn environment_1() -> OperationalSetUp {
    operational_set_up(
        OperationalEnvironment::One,
        DriftAmplitudeModel::LargeAmplitude,
        300,
        TWO_HOURS_S,
        2369,
    )
    .expect("the bundled set-up builds")
}

/// The thesis' start (Fig. 6.9): fairlead on x(2) = 0 at x6 = +7.5°, at rest.
const START: [f64; 6] = [-254.87, -19.64, 0.1308996938995747, 0.0, 0.0, 0.0];

/// Integration only (drift records precomputed), output every 2 s.
#[divan::bench(sample_count = 10)]
fn env1_two_hours_integration(bencher: divan::Bencher) {
    let set_up = environment_1();
    let method = SimulationMethod::Adaptive {
        rtol: 1e-7,
        max_step_s: 5.0,
    };
    bencher.bench(|| simulate(&set_up.model, START, TWO_HOURS_S, 2.0, method).expect("runs"));
}

/// Everything: sea synthesis, equilibrium, 25 drift-record sets on the
/// ± 60° fan, and the integration.
#[divan::bench(sample_count = 10)]
fn env1_two_hours_with_set_up(bencher: divan::Bencher) {
    let method = SimulationMethod::Adaptive {
        rtol: 1e-7,
        max_step_s: 5.0,
    };
    bencher.bench(|| {
        let set_up = environment_1();
        simulate(&set_up.model, START, TWO_HOURS_S, 2.0, method).expect("runs")
    });
}

/// Loaded tanker, 2 kn + 60 kn: hawser 30–200 m × wind–current angle
/// 0–180°, 60 × 60 points, 180-point heading scan per point.
#[divan::bench(sample_count = 10)]
fn stability_map_60_by_60(bencher: divan::Bencher) {
    let lengths: Vec<f64> = (0..60).map(|i| 30.0 + 170.0 * i as f64 / 59.0).collect();
    let angles: Vec<f64> = (0..60).map(|i| 180.0 * i as f64 / 59.0).collect();
    bencher.bench(|| {
        stability_map(&lengths, &angles, 180, |l, a| {
            wind_current_model(Loading::Loaded, l, 1.03, 180.0, 30.9, 180.0 + a).map(|m| mean_model(&m))
        })
    });
}

/// Issue 13: the SPM model from a `HydroDb` (Table 2.1 + 6.1, 17 × 9):
/// masses, A(0) and the drift QTF about G, then the wind + current + hawser
/// model with them (target ≤ 5 ms).
#[divan::bench(sample_count = 20)]
fn spm_model_from_hydrodb(bencher: divan::Bencher) {
    use moorsim_sim::hydrodb_inputs::{HydroDbOptions, spm_hydro_inputs};
    let db = moorsim_sim::wichers_tanker::table_6_1_hydrodb().expect("the bundled database");
    bencher.bench(|| {
        let inputs = spm_hydro_inputs(divan::black_box(&db), &HydroDbOptions::default()).expect("inputs");
        let mut m = wind_current_model(Loading::Intermediate, 90.0, 1.03, 180.0, 30.9, 225.0).expect("model");
        m.vessel = inputs.apply_to(&m.vessel);
        divan::black_box((m, inputs.drift.qtf))
    });
}
