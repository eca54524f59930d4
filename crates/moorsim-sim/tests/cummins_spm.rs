//! The slow horizontal motions of the 6-DOF Cummins model against the 3-DOF
//! single point mooring model (issue 16 §2): the panel-method box barge of
//! tests/data/cummins (80 × 16 × 6 m, the database made by `moorsim run` on
//! the case beside it) on the nine-line turret of tests/cummins_turret.rs
//! moved to 38 m forward of G,
//! in waves (PM Hs 3 m Tp 9 s towards 180°, Newman slow drift from the
//! database's far-field QTF), current (0.3 m/s towards 165°, the generic
//! tanker coefficients of the SPM builder) and wind (15 m/s towards 225°,
//! Blendermann's tanker). The same loads in both: one `DriftLoads` object
//! (the large-amplitude fan about heading 0, a function of time and the
//! instantaneous heading), one `CurrentLoad`, one `WindLoad`, one turret
//! element (fairleads 5 m below G, anchors 82.5 m below G). Both models use
//! the in-current equations (Wichers 1988 eq. 3.4.1.7: no Munk moment, the
//! low-frequency added masses in the Coriolis terms).
//!
//! What differs by design (stated, not removed): the 6-DOF model has
//! M + A∞ and the radiation memory (so A(ω), B(ω) of the slow frequencies,
//! where the 3-DOF model has A(0) and no radiation damping), heave, roll and
//! pitch (the turret's vertical pull sets the barge down and trims it, which
//! moves the fairleads), and, with the first-order waves, the wave-frequency
//! velocities in the current load's relative velocity and the
//! wave-frequency yaw in the drift and current headings. The 3-DOF model's
//! turret fairleads are put at the 6-DOF model's mean fairlead height (its
//! pose has no heave or trim).

use moorsim_core::environment::{Water, WaterDepth};
use moorsim_core::stats::{mean, std_dev};
use moorsim_hydro::{DriftQtfOptions, HydroDb, QtfComposition, drift_qtf, move_reference_point};
use moorsim_sim::cummins::post::{frequency_split, wave_frequency_spectra};
use moorsim_sim::cummins::{
    CumminsModel, CumminsOptions, DirectionalComponents, FirstOrderWaveLoads, InitialState, MooringUpdate,
    SimulationSettings, SlowLoadMotion, TimeDomainRecord, simulate,
};
use moorsim_sim::drift_loads::{DriftAmplitudeModel, DriftFan, DriftLoads, IrregularDrift};
use moorsim_sim::hydrodb_inputs::{HydroDbOptions, spm_hydro_inputs};
use moorsim_sim::mooring::catenary::{Catenary, LineSegment};
use moorsim_sim::mooring::{Element, MooringLine, Turret};
use moorsim_sim::spm_builder::{CurrentOptions, VesselParticulars, WindOptions};
use moorsim_sim::spm_model::{SpmModel, SpmVessel, StillWaterDamping};
use moorsim_sim::spm_simulation::{SimulationMethod, simulate as simulate_spm};
use moorsim_waves::spectrum::{PiersonMoskowitz, WavePeriod};
use moorsim_waves::{SynthesisOptions, SynthesisedSea};

const G: f64 = 9.80665;
/// Start-up left out, s.
const TRANSIENT_S: f64 = 600.0;
/// Analysed record (the sea's repeat period), s.
const RECORD_S: f64 = 3600.0;
/// Output step of both records, s.
const OUT_S: f64 = 1.0;
/// Batches of the record for the sampling errors.
const BATCHES: usize = 6;
/// Turret centre forward of G, m. At 30 m (tests/cummins_turret.rs) with a
/// 0.5 m/s current the barge fishtails (yaw σ 27°, a limit cycle whose
/// trajectory any small difference moves: rms sample differences 24–31 %
/// of σ); near the bow it weathervanes stably.
const TURRET_X_M: f64 = 38.0;
/// Current speed, m/s.
const CURRENT_M_S: f64 = 0.3;

fn database() -> HydroDb {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/cummins/box-barge-cummins.hydrodb.json"
    );
    HydroDb::from_json(&std::fs::read_to_string(path).expect("test database"), path).expect("valid database")
}

fn turret() -> Element {
    let seg = LineSegment::new(800.0, 0.87 * 19.9e3 * 0.01 * G, 85.4e9 * 0.01);
    let mut lines = Vec::new();
    for group in 0..3 {
        for k in 0..3 {
            let a = (120.0 * group as f64 + 5.0 * (k as f64 - 1.0)).to_radians();
            let (s, c) = a.sin_cos();
            lines.push(MooringLine {
                name: format!("mooring.line[{}]", lines.len()),
                anchor_m: [TURRET_X_M + 700.0 * c, 700.0 * s, -82.5],
                fairlead_body_m: [2.0 * c, 2.0 * s, -5.0],
                line: Catenary::single(seg),
            });
        }
    }
    Element::Turret(Turret {
        centre_body_m: [TURRET_X_M, 0.0, 0.0],
        lines,
        friction: None,
    })
}

/// The two models with the same slow loads; `first_order` adds the
/// first-order wave loads to the 6-DOF model.
fn models(first_order: bool, slow_loads: SlowLoadMotion) -> (CumminsModel, SpmModel) {
    let db = database();
    let spectrum = PiersonMoskowitz::new(3.0, WavePeriod::Peak(9.0)).expect("spectrum");
    let sea = SynthesisedSea::long_crested(&spectrum, &SynthesisOptions::new(100, RECORD_S, 7)).expect("sea");
    let direction = 180f64.to_radians();
    let mut six = CumminsModel::from_db(&db, CumminsOptions::default()).expect("model");
    let inputs = spm_hydro_inputs(&db, &HydroDbOptions::default()).expect("inputs");
    let vessel = inputs.apply_to(&SpmVessel {
        mass_kg: 0.0,
        yaw_inertia_kg_m2: 0.0,
        a11_kg: 0.0,
        a22_kg: 0.0,
        a26_kg_m: 0.0,
        a66_kg_m2: 0.0,
        length_m: 80.0,
        breadth_m: 16.0,
        draft_m: 6.0,
        g_forward_of_midship_m: 0.0,
    });
    let particulars = VesselParticulars::new(vessel, 10.0);
    let current = particulars
        .current_load(&CurrentOptions::new(CURRENT_M_S, 165f64.to_radians(), 1025.0))
        .expect("current");
    let wind = particulars
        .wind_load(WindOptions::new(15.0, 225f64.to_radians()))
        .expect("wind");
    let qtf = drift_qtf(&db, six.cog_m, &DriftQtfOptions::default()).expect("qtf");
    let water = Water {
        depth: WaterDepth::Infinite,
        ..Water::default()
    };
    let drift = DriftLoads::Irregular(Box::new(
        IrregularDrift::about_equilibrium(
            &qtf.qtf,
            QtfComposition::Newman,
            sea.components(),
            sea.repeat_period_s(),
            direction,
            &water,
            0.0,
            [0.0, 0.0],
            DriftAmplitudeModel::LargeAmplitude,
            DriftFan::default(),
        )
        .expect("drift"),
    ));
    if first_order {
        let g = move_reference_point(&db, six.cog_m).expect("move");
        let seas = vec![DirectionalComponents {
            components: sea.components().clone(),
            direction_rad: direction,
        }];
        let mut w = FirstOrderWaveLoads::new(&g, &seas).expect("waves");
        w.ramp_s = 60.0;
        six.waves = Some(w);
    }
    six.slow_loads = slow_loads;
    if let SlowLoadMotion::LowFrequencyPart {
        wave_frequency_mooring,
    } = slow_loads
    {
        six.decompose_wave_frequency(wave_frequency_mooring)
            .expect("decomposition");
    }
    six.drift = Some(drift.clone());
    six.current = Some(current.clone());
    six.wind = Some(wind.clone());
    six.mooring = vec![turret()];
    let three = SpmModel {
        vessel,
        current: Some(current),
        wind: Some(wind),
        drift,
        surge_drift_damping_n_s_m: 0.0,
        still_water: StillWaterDamping::default(),
        hawsers: Vec::new(),
        springs: Vec::new(),
        elements: vec![turret()],
    };
    (six, three)
}

/// The 6-DOF settings of both tests: h = 0.2 s, the mooring linearised per
/// step, a sample every OUT_S.
fn settings(duration_s: f64) -> SimulationSettings {
    SimulationSettings {
        mooring: MooringUpdate::LinearisedPerStep,
        record_energy: false,
        ..SimulationSettings::new(0.2, duration_s, (OUT_S / 0.2).round() as usize)
    }
}

/// Surge, sway (m) and yaw (deg) of G after the transient: the 6-DOF
/// record low-pass filtered at 0.2 rad/s (`frequency_split`, the case's
/// default split), and the 3-DOF record.
fn slow_records(
    first_order: bool,
    slow_loads: SlowLoadMotion,
) -> ([Vec<f64>; 3], [Vec<f64>; 3], TimeDomainRecord, CumminsModel) {
    let (six, three) = models(first_order, slow_loads);
    let duration = TRANSIENT_S + RECORD_S;
    let r6 = simulate(&six, InitialState::default(), settings(duration)).expect("6-DOF runs");
    // The 3-DOF model's pose has z = 0 and no trim: its turret's fairleads
    // at the 6-DOF model's mean fairlead height (set-down and trim moved
    // them), so that the lines pull the same way at the same offset.
    let mean_eta: [f64; 6] = std::array::from_fn(|k| mean(&r6.dof(k)[(TRANSIENT_S / OUT_S) as usize..]));
    let mut three = three;
    for e in &mut three.elements {
        if let Element::Turret(t) = e {
            let zero_trim = [0.0, 0.0, 0.0, 0.0, 0.0, mean_eta[5]];
            for line in &mut t.lines {
                let p6 = CumminsModel::pose(&mean_eta).point(line.fairlead_body_m)[2];
                let p3 = CumminsModel::pose(&zero_trim).point(line.fairlead_body_m)[2];
                line.fairlead_body_m[2] += p6 - p3;
            }
        }
    }
    let r3 = simulate_spm(
        &three,
        [0.0; 6],
        duration,
        OUT_S,
        SimulationMethod::Rk4 { step_s: 0.2 },
    )
    .expect("3-DOF runs");
    let start = (TRANSIENT_S / OUT_S).round() as usize;
    let n = (RECORD_S / OUT_S).round() as usize;
    let scale = [1.0, 1.0, 180.0 / std::f64::consts::PI];
    let six_dofs = [0usize, 1, 5];
    let lf: [Vec<f64>; 3] = std::array::from_fn(|k| {
        let x: Vec<f64> = r6.dof(six_dofs[k])[start..start + n]
            .iter()
            .map(|v| v * scale[k])
            .collect();
        // The window is the sea's repeat period: its wave-frequency part is
        // periodic in it, so the split leaks nothing of it into the LF part.
        frequency_split(&x, r6.dt_s, 0.2).expect("split").0
    });
    let spm: [Vec<f64>; 3] = std::array::from_fn(|k| {
        r3.states[start..start + n]
            .iter()
            .map(|s| s[k] * scale[k])
            .collect()
    });
    (lf, spm, r6, six)
}

/// Mean, σ, max of a record and their sampling errors from BATCHES batches
/// (batch means: the standard error of the mean and of σ is the batches'
/// spread / √BATCHES; of the maximum, the spread of the batch maxima, which
/// is the Gumbel spread of a maximum of either length).
fn statistics(x: &[f64]) -> ([f64; 3], [f64; 3]) {
    let len = x.len() / BATCHES;
    let batches: Vec<&[f64]> = (0..BATCHES).map(|b| &x[b * len..(b + 1) * len]).collect();
    let max = |y: &[f64]| y.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let means: Vec<f64> = batches.iter().map(|b| mean(b)).collect();
    let sigmas: Vec<f64> = batches.iter().map(|b| std_dev(b)).collect();
    let maxima: Vec<f64> = batches.iter().map(|b| max(b)).collect();
    let root = (BATCHES as f64).sqrt();
    (
        [mean(x), std_dev(x), max(x)],
        [std_dev(&means) / root, std_dev(&sigmas) / root, std_dev(&maxima)],
    )
}

/// Per DOF: the statistics of both records and the worst difference in
/// units of the sampling error (the 3-DOF record's).
fn compare(label: &str, six: &[Vec<f64>; 3], three: &[Vec<f64>; 3]) -> f64 {
    let names = ["surge m", "sway m", "yaw deg"];
    let mut worst = 0.0f64;
    for k in 0..3 {
        let (a, _) = statistics(&six[k]);
        let (b, se) = statistics(&three[k]);
        let rms = (six[k]
            .iter()
            .zip(&three[k])
            .map(|(p, q)| (p - q).powi(2))
            .sum::<f64>()
            / six[k].len() as f64)
            .sqrt();
        let z: Vec<f64> = (0..3).map(|j| (a[j] - b[j]).abs() / se[j]).collect();
        println!(
            "{label} {}: 6-DOF mean {:.4} σ {:.4} max {:.4}; 3-DOF mean {:.4} σ {:.4} max {:.4}; sampling error {:.4} / {:.4} / {:.4}; differences {:.2} / {:.2} / {:.2} se; rms sample difference {:.2} % of the 3-DOF σ",
            names[k],
            a[0],
            a[1],
            a[2],
            b[0],
            b[1],
            b[2],
            se[0],
            se[1],
            se[2],
            z[0],
            z[1],
            z[2],
            100.0 * rms / b[1]
        );
        worst = z.iter().copied().fold(worst, f64::max);
    }
    worst
}

/// The same slow loads, no first-order waves: the 6-DOF slow motions (mean,
/// σ, max of surge, sway, yaw over one hour after 600 s) equal the 3-DOF
/// model's within one sampling error of the 3-DOF record (batch means over
/// six 600-s batches). With the same seed and loads the differences come
/// only from the model differences stated at the top, not from sampling.
///
/// Measured (turret 38 m, 0.3 m/s): worst 0.98 se (surge mean −35.90
/// against −35.35 m; yaw σ 18.7° against 19.1°). Before the state-space
/// fit held K̂(0) = 0 the 6-DOF barge turned right round (yaw max 224°,
/// surge σ 41 against 8 m): the fit's static gain was a spurious
/// zero-frequency damping (yaw +4.0e6 N·m·s/rad, surge −3.4e3 N·s/m, surge
/// ↔ pitch 7.7e4 / 1.5e4); with the direct convolution it did not turn
/// (2.5 se), with A(0) and no memory 0.95 se. The static gain is checked
/// here too. Before the 3-DOF fairleads were put at the 6-DOF mean height
/// the surge mean was 1.43 se off. Cost ≈ 7 s CPU in the test profile
/// (one hour of both models).
#[test]
fn six_dof_slow_motions_equal_the_three_dof_model_in_the_same_slow_loads() {
    // The memory fit's static gain K̂(0) = B̂(0): zero to 1e-6 of each
    // diagonal pair's largest |K̂| (a spurious zero-frequency damping moves
    // the slow motion; measured ≤ 1.7e-10 of it, 1e-3 in yaw before the
    // fit held it).
    let (model, _) = models(false, SlowLoadMotion::Total);
    for p in &model.state_space.pairs {
        let scale = (0..=300)
            .map(|k| p.response(0.01 * k as f64).norm())
            .fold(0.0, f64::max);
        let (i, j) = p.dofs;
        let diag = |d: usize| {
            model
                .state_space
                .pairs
                .iter()
                .find(|q| q.dofs == (d, d))
                .map_or(scale, |q| {
                    (0..=300)
                        .map(|k| q.response(0.01 * k as f64).norm())
                        .fold(0.0, f64::max)
                })
        };
        let reference = (diag(i) * diag(j)).sqrt();
        println!(
            "pair {:?}: B̂(0) {:.3e} ({:.1e} of the pair scale)",
            p.dofs,
            p.response(0.0).re,
            p.response(0.0).re.abs() / reference
        );
        assert!(p.response(0.0).re.abs() < 1e-6 * reference, "pair {:?}", p.dofs);
    }
    // The decomposition of `SlowLoadMotion::LowFrequencyPart` with no
    // first-order waves is the slow-loads-only model bit for bit (its
    // wave-frequency sub-system has no load: x_WF stays 0, the mooring's
    // difference W(x_LF + 0) − W(x_LF) is 0), over 300 s (≈ 0.3 s CPU).
    let mut split = model.clone();
    split.decompose_wave_frequency(true).expect("decomposition");
    let total = simulate(&model, InitialState::default(), settings(300.0)).expect("runs");
    let parts = simulate(&split, InitialState::default(), settings(300.0)).expect("runs");
    assert_eq!(total.eta, parts.eta);
    assert_eq!(total.eta_dot, parts.eta_dot);
    assert_eq!(total.tensions_n, parts.tensions_n);
    assert!(parts.wave_frequency.iter().all(|x| x.iter().all(|&v| v == 0.0)));
    assert!(
        parts.eta[300][0].abs() > 1.0,
        "the barge moves: surge {}",
        parts.eta[300][0]
    );
    let (six, three, _, _) = slow_records(false, SlowLoadMotion::Total);
    let worst = compare("slow loads only", &six, &three);
    assert!(worst < 1.0, "worst difference {worst:.2} sampling errors");
}

/// With the first-order waves on the 6-DOF model (same seed: its slow
/// drift is the 3-DOF model's) and the thesis' decomposition x = x_LF +
/// x_WF (`SlowLoadMotion::LowFrequencyPart`, Wichers 1988 eqs. 6.2.1–6.2.2:
/// every load but the first-order waves on x_LF, the mooring on x_LF; x_WF
/// the linear response synthesised from the model's transfer function at
/// ψ_LF), the low-pass filtered (0.2 rad/s) total surge, sway and yaw
/// against the 3-DOF model in mean, σ and max, criterion two sampling
/// errors of the 3-DOF record (six 600-s batches). x_WF's own slow part
/// (below 0.2 rad/s) must be negligible: below 1 % of the 3-DOF σ (it has
/// none by construction but what the slow heading's modulation of H and
/// the split's leakage leave). The thesis' decomposition check: x_WF's σ
/// in all six DOFs within one sampling error of σ (the batches' spread)
/// of the frequency-domain response of the same sea components at the
/// record's relative headings, from the database's A(ω), B(ω)
/// (`post::wave_frequency_spectra`), not the memory fit the synthesis uses.
///
/// Measured (cummins16k): worst **0.99 se** (surge mean −35.91 against
/// −35.35 m), the slow-loads-only model's numbers to four digits (x_LF is
/// that model); x_WF's slow part σ 0.0005 m / 0.0008 m / 0.0023° (surge,
/// sway, yaw), its wave-frequency σ 0.235 m / 0.118 m / 0.339°. x_WF's σ
/// against the frequency domain: surge +0.025 %, sway −0.82 %, heave
/// +0.089 %, roll +3.1 %, pitch −0.063 %, yaw −0.94 % (0.01–0.25 se; roll:
/// its resonance, where the fit's B̂₄₄ and the database's interpolated B₄₄
/// differ most; sway and yaw: zero at the mean 180°, from the heading's
/// spread only). Before:
/// with the slow loads on the total motion 24.8 se; on a Butterworth
/// low-pass of it (`SlowLoadMotion::LowPass`, 0.2 rad/s) 2.91 se, the
/// filter's lag (cummins16i). Cost ≈ 4 s CPU in the test profile (one hour
/// of both models).
#[test]
fn six_dof_low_pass_motions_in_waves_equal_the_three_dof_model() {
    let split = SlowLoadMotion::LowFrequencyPart {
        wave_frequency_mooring: false,
    };
    let (six, three, r6, model) = slow_records(true, split);
    let worst = compare("with first-order waves", &six, &three);
    let slow_wf = wave_frequency_slow_part(&r6);
    // A decomposition made from other first-order loads is refused (here
    // the loads' ramp changed after `decompose_wave_frequency`).
    let mut stale = model.clone();
    stale.waves.as_mut().expect("waves").ramp_s = 0.0;
    let err = simulate(&stale, InitialState::default(), settings(10.0)).expect_err("refused");
    assert!(err.to_string().contains("decompose_wave_frequency"), "{err}");
    let z = wave_frequency_against_the_frequency_domain(&model, &r6);
    assert!(
        z.iter().all(|&z| z < 1.0),
        "x_WF σ against the frequency domain: {z:?} se"
    );
    for k in 0..3 {
        let sigma3 = std_dev(&three[k]);
        assert!(slow_wf[k][1] < 0.01 * sigma3, "x_WF slow σ {:?}", slow_wf[k]);
    }
    assert!(worst < 2.0, "worst difference {worst:.2} sampling errors");
}

/// The mooring on the total pose x_LF + x_WF (`wave_frequency_mooring`,
/// the lines' linear stiffness to x_WF through the per-step
/// linearisation): the physical share of the fairlead's wave-frequency
/// motion, printed (not a comparison: the 3-DOF model has none). Run:
/// `cargo test -p moorsim-sim --test integration -- cummins_spm:: --ignored --nocapture`.
#[test]
#[ignore = "a printed study (≈ 4 s CPU): the mooring's share of the wave-frequency motion"]
fn six_dof_with_the_mooring_on_the_total_pose() {
    let split = SlowLoadMotion::LowFrequencyPart {
        wave_frequency_mooring: true,
    };
    let (six, three, r6, _) = slow_records(true, split);
    compare("mooring on the total pose", &six, &three);
    wave_frequency_slow_part(&r6);
}

/// The thesis' decomposition check: σ of x_WF over the analysed hour
/// against the frequency-domain response of the same sea,
/// σ_k² = Σ_h w_h Σ_i ½ζ_i² |H_k(ω_i, β_h)|², H from the database's A(ω),
/// B(ω) (`post::wave_frequency_spectra` with a unit spectrum: not the
/// state-space fit the synthesis uses), w_h the record's distribution of
/// the relative heading β = 180° − ψ_LF in 1° bins.
fn wave_frequency_against_the_frequency_domain(model: &CumminsModel, r6: &TimeDomainRecord) -> [f64; 6] {
    struct Unit;
    impl moorsim_core::environment::SpectralDensity for Unit {
        fn density(&self, _omega_rad_s: f64) -> f64 {
            1.0
        }
        fn band_rad_s(&self) -> (f64, f64) {
            (0.0, f64::INFINITY)
        }
    }
    let start = (TRANSIENT_S / OUT_S).round() as usize;
    let n = (RECORD_S / OUT_S).round() as usize;
    let mut bins = std::collections::BTreeMap::<i64, f64>::new();
    for t in start..start + n {
        let psi_lf = r6.eta[t][5] - r6.wave_frequency[t][5];
        let beta_deg = 180.0 - psi_lf.to_degrees();
        *bins.entry(beta_deg.round() as i64).or_default() += 1.0 / n as f64;
    }
    let headings: Vec<(f64, f64)> = bins.iter().map(|(b, w)| ((*b as f64).to_radians(), *w)).collect();
    let spectrum = PiersonMoskowitz::new(3.0, WavePeriod::Peak(9.0)).expect("spectrum");
    let sea = SynthesisedSea::long_crested(&spectrum, &SynthesisOptions::new(100, RECORD_S, 7)).expect("sea");
    let comps = &sea.components().components;
    let omega: Vec<f64> = comps.iter().map(|c| c.omega_rad_s).collect();
    let at_g = move_reference_point(&database(), model.cog_m).expect("move");
    let h2 = wave_frequency_spectra(model, &at_g, &Unit, &headings, &omega).expect("reference");
    std::array::from_fn(|k| {
        let reference: f64 = comps
            .iter()
            .zip(&h2.density)
            .map(|(c, s)| 0.5 * c.amplitude_m * c.amplitude_m * s[k])
            .sum::<f64>()
            .sqrt();
        let x: Vec<f64> = r6.wave_frequency[start..start + n].iter().map(|e| e[k]).collect();
        let ([_, ours, _], [_, se, _]) = statistics(&x);
        let z = (ours - reference).abs() / se;
        println!(
            "x_WF dof {k}: σ {ours:.5e} against the frequency domain {reference:.5e} ({:+.3} %, sampling error {se:.3e}: {z:.2} se)",
            100.0 * (ours / reference - 1.0)
        );
        z
    })
}

/// The slow content of x_WF (below 0.2 rad/s) after the transient: mean
/// and σ of its surge, sway (m) and yaw (deg), printed with its
/// wave-frequency σ.
fn wave_frequency_slow_part(r6: &TimeDomainRecord) -> [[f64; 2]; 3] {
    let start = (TRANSIENT_S / OUT_S).round() as usize;
    let n = (RECORD_S / OUT_S).round() as usize;
    let scale = [1.0, 1.0, 180.0 / std::f64::consts::PI];
    std::array::from_fn(|k| {
        let d = [0usize, 1, 5][k];
        let x: Vec<f64> = r6.wave_frequency[start..start + n]
            .iter()
            .map(|e| e[d] * scale[k])
            .collect();
        let (lf, hf) = frequency_split(&x, r6.dt_s, 0.2).expect("split");
        println!(
            "x_WF dof {d}: slow part mean {:.4} σ {:.4}; wave-frequency part σ {:.4}",
            mean(&lf),
            std_dev(&lf),
            std_dev(&hf)
        );
        [mean(&lf), std_dev(&lf)]
    })
}
