//! The time-domain check of the drag linearisation (issue 6 §3, §5): the same
//! structure with the full quadratic drag, integrated with moorsim-sim's RK4.

use std::f64::consts::PI;

use approx::assert_relative_eq;
use moorsim_core::Water;
use moorsim_core::integrator::Method;
use moorsim_morison::structure::{Footing, MassProperties, Member, Structure, Tube};
use moorsim_morison::time_domain::{Stretching, TimeDomainRecord, simulate, simulate_from};
use moorsim_morison::{Current, Linearisation, MorisonModel};
use moorsim_waves::spectrum::{Jonswap, WavePeriod};
use moorsim_waves::synthesis::{SynthesisOptions, SynthesisedSea};
use moorsim_waves::{WaveComponent, WaveComponents};

/// A spar-like column with a sphere footing, moored in surge with a natural
/// frequency `omega_n` (rad/s): a drag-damped resonance in the wave band.
fn moored_column(omega_n: f64) -> MorisonModel {
    let water = Water::default();
    let column = Tube::new("column", [0.0, 0.0, -20.0], [0.0, 0.0, 5.0], 8.0, 1.0, 1.0, 10);
    let footing = Footing::Sphere {
        name: "footing".into(),
        centre_m: [0.0, 0.0, -26.0],
        volume_m3: 900.0,
        added_mass_coefficient: 0.5,
        drag_coefficient: 0.47,
    };
    let mass = MassProperties {
        mass_kg: None,
        cog_m: [0.0, 0.0, -20.0],
        radii_of_gyration_m: [9.0, 9.0, 3.0],
        products_of_inertia_kg_m2: [0.0; 3],
    };
    let s = Structure::new(vec![Member::Tube(column)], vec![footing], mass, water).unwrap();
    let mut model = MorisonModel::new(s);
    let m11 = model.mass_matrix()[0][0] + model.added_mass()[0][0];
    model.external_stiffness[0][0] = m11 * omega_n * omega_n;
    model
}

fn rk4() -> Method {
    Method::Rk4 { step_s: 0.1 }
}

#[test]
fn regular_wave_response_drift_and_dissipation_match_the_quadratic_time_domain() {
    let model = moored_column(0.6);
    let (omega, amp) = (0.6, 1.5);
    let fd = model.regular(omega, 0.0, amp).unwrap();
    assert!(fd.history.converged);
    let period = 2.0 * PI / omega;
    let sea = WaveComponents {
        components: vec![WaveComponent {
            amplitude_m: amp,
            omega_rad_s: omega,
            phase_rad: 0.0,
        }],
    };
    // 60 periods; statistics over the last 30 (a whole number of periods).
    let dt = period / 40.0;
    // 60 × 40 samples, the last 30 periods analysed (transient just under 30
    // periods so that exactly 1 200 samples, whole periods, enter the means).
    let samples = 60 * 40;
    // Start on the frequency-domain orbit: the lightly damped heave resonance
    // (0.46 rad/s) would otherwise ring through the record.
    let mut y0 = [0.0; 12];
    for q in 0..6 {
        let x = fd.rao[q] * amp;
        y0[q] = x.re;
        y0[6 + q] = -omega * x.im;
    }
    let td = simulate_from(
        &model,
        &sea,
        0.0,
        dt,
        samples,
        (30.0 - 0.5 / 40.0) * period,
        &rk4(),
        y0,
    )
    .unwrap();
    let h = td.harmonic(omega);
    let surge_fd = fd.rao[0].norm() * amp;
    let surge_td = h[0].norm();
    let drift_td = td.mean_drag()[0];
    println!(
        "regular ω = {omega}, ζa = {amp}: surge FD {surge_fd:.4} m TD {surge_td:.4} m; heave FD {:.4} TD {:.4}; \
         drift FD {:.1} N (Wahab {:.1} N) TD {drift_td:.1} N; drag power FD linear {:.1} W, FD quadratic {:.1} W, TD {:.1} W",
        fd.rao[2].norm() * amp,
        h[2].norm(),
        fd.mean_drift[0],
        fd.wahab_drift[0],
        fd.linear_drag_power_w(),
        fd.quadratic_drag_power_w(),
        td.mean_drag_power_w
    );
    // Energy equivalence (8/3π) element by element: identical power.
    assert_relative_eq!(
        fd.linear_drag_power_w(),
        fd.quadratic_drag_power_w(),
        max_relative = 1e-9
    );
    // Harmonic balance: along the flow the 8/(3π) damping is the first Fourier
    // coefficient of |v|v, so only higher harmonics feed back: surge to 2 %.
    assert_relative_eq!(surge_fd, surge_td, max_relative = 0.02);
    assert_relative_eq!(
        fd.linear_drag_power_w(),
        td.mean_drag_power_w,
        max_relative = 0.01
    );
    // Where the linearisation is NOT good: the footing's heave across the large
    // surge flow. |v| couples the directions (the first harmonic of |u| w depends
    // on the phase of w relative to u: 8/(3π) in phase, 4/(3π) in quadrature),
    // which a per-direction damping cannot represent: FD heave is 14 % high here.
    let heave_ratio = fd.rao[2].norm() * amp / h[2].norm();
    assert!(heave_ratio > 1.0 && heave_ratio < 1.2, "{heave_ratio}");
    // Mean of the drag (viscous drift): quadratic mean vs the time-domain mean
    // over exactly 30 periods: 0.23 %. (An earlier version averaged 1 201 samples,
    // one past the whole periods, and showed a spurious −5.5 %.)
    assert_relative_eq!(fd.mean_drift[0], drift_td, max_relative = 0.01);
}

#[test]
fn wahab_rms_rule_underdamps_the_resonance_relative_to_the_quadratic_drag() {
    // Wahab's q = k V_rms is (3π/8)/√2 = 0.833 of the energy-equivalent value
    // for a harmonic 1-D velocity: the resonant response is over-predicted.
    let mut model = moored_column(0.6);
    let (omega, amp) = (0.6, 1.5);
    let energy = model.regular(omega, 0.0, amp).unwrap();
    model.linearisation = Linearisation::WahabRms;
    let wahab = model.regular(omega, 0.0, amp).unwrap();
    println!(
        "resonant surge: energy rule {:.4} m/m, Wahab rule {:.4} m/m; drift {:.1} vs Wahab's q P V_i {:.1} N",
        energy.rao[0].norm(),
        wahab.rao[0].norm(),
        energy.mean_drift[0],
        wahab.wahab_drift[0]
    );
    assert!(wahab.rao[0].norm() > 1.05 * energy.rao[0].norm());
}

#[test]
fn regular_drift_with_current_matches_the_time_domain_mean() {
    let mut model = moored_column(0.6);
    model.current = Current {
        speed_m_s: 1.0,
        direction_deg: 0.0,
    };
    let (omega, amp) = (0.8, 1.5);
    let fd = model.regular(omega, 0.0, amp).unwrap();
    let period = 2.0 * PI / omega;
    let sea = WaveComponents {
        components: vec![WaveComponent {
            amplitude_m: amp,
            omega_rad_s: omega,
            phase_rad: 0.0,
        }],
    };
    let dt = period / 40.0;
    let td = simulate(
        &model,
        &sea,
        0.0,
        dt,
        80 * 40,
        (40.0 - 0.5 / 40.0) * period,
        &rk4(),
    )
    .unwrap();
    let current = model.current_drag()[0];
    let mean_td = td.mean_drag()[0];
    println!(
        "current 1 m/s + ζa = {amp} at ω = {omega}: total drift FD {:.1} N, TD {mean_td:.1} N, Wahab {:.1} N; current alone {current:.1} N; \
         wave part FD {:.1} TD {:.1} Wahab {:.1}",
        fd.mean_drift[0],
        fd.wahab_drift[0],
        fd.mean_drift[0] - current,
        mean_td - current,
        fd.wahab_drift[0] - current
    );
    // Total 0.01 %, the wave-induced part (total − current, a difference of two
    // large numbers) 0.05 %.
    assert_relative_eq!(fd.mean_drift[0], mean_td, max_relative = 0.005);
    assert_relative_eq!(fd.mean_drift[0] - current, mean_td - current, max_relative = 0.01);
}

/// The quadratic-drag time domain of `moored_column(0.6)` in the JONSWAP
/// Hs 4 m, Tp 10 s sea: one repeat period (3600 s) of a seeded 300-component
/// synthesis after a transient of 600 s, RK4 with 0.5 s steps. Computed once
/// and shared by the irregular-sea tests (the drag linearisation rule does
/// not enter the time domain).
fn irregular_time_domain() -> &'static TimeDomainRecord {
    static RECORD: std::sync::OnceLock<TimeDomainRecord> = std::sync::OnceLock::new();
    RECORD.get_or_init(|| {
        let model = moored_column(0.6);
        let spectrum = Jonswap::new(4.0, WavePeriod::Peak(10.0), 3.3).unwrap();
        let t_rep = 3600.0;
        let mut opts = SynthesisOptions::new(300, t_rep, 7);
        opts.repeat_period_s = Some(t_rep);
        let sea = SynthesisedSea::long_crested(&spectrum, &opts).unwrap();
        let (dt, transient) = (0.5, 600.0);
        let samples = ((transient + t_rep) / dt) as usize;
        simulate(
            &model,
            sea.components(),
            0.0,
            dt,
            samples,
            transient,
            &Method::Rk4 { step_s: 0.5 },
        )
        .unwrap()
    })
}

#[test]
fn stochastic_linearisation_matches_the_time_domain_rms_in_an_irregular_sea() {
    let model = moored_column(0.6);
    let spectrum = Jonswap::new(4.0, WavePeriod::Peak(10.0), 3.3).unwrap();
    let fd = model.irregular(&spectrum, 0.0, 400).unwrap();
    assert!(fd.history.converged, "{:?}", fd.history);
    let td = irregular_time_domain();
    let s_td = td.motion_sigma();
    println!(
        "irregular Hs 4 m Tp 10 s: σ surge FD {:.4} TD {:.4} m; σ heave FD {:.4} TD {:.4} m; σ pitch FD {:.5} TD {:.5} rad; \
         mean drag FD {:.1} (Wahab {:.1}) TD {:.1} N; iterations {}",
        fd.sigma[0],
        s_td[0],
        fd.sigma[2],
        s_td[2],
        fd.sigma[4],
        s_td[4],
        fd.mean_drift[0],
        fd.wahab_drift[0],
        td.mean_drag()[0],
        fd.history.iterations()
    );
    // The drag-damped surge resonance and pitch: within 5 % (issue 6 §5).
    assert_relative_eq!(fd.sigma[0], s_td[0], max_relative = 0.05);
    assert_relative_eq!(fd.sigma[4], s_td[4], max_relative = 0.05);
    // Heave (footing drag across the surge flow, see the regular test): 7.5 % low.
    assert_relative_eq!(fd.sigma[2], s_td[2], max_relative = 0.10);
    assert_relative_eq!(fd.mean_drift[0], td.mean_drag()[0], max_relative = 0.12);
}

/// Regular-wave time domain started on the frequency-domain orbit of `fd`;
/// returns (surge, heave) first-harmonic amplitudes and the mean drag.
fn regular_time_domain(model: &MorisonModel, fd: &moorsim_morison::RegularResponse) -> (f64, f64, f64) {
    let (omega, amp) = (fd.omega_rad_s, fd.amplitude_m);
    let period = 2.0 * PI / omega;
    let sea = WaveComponents {
        components: vec![WaveComponent {
            amplitude_m: amp,
            omega_rad_s: omega,
            phase_rad: 0.0,
        }],
    };
    let dt = period / 40.0;
    let mut y0 = [0.0; 12];
    for q in 0..6 {
        let x = fd.rao[q] * amp;
        y0[q] = x.re;
        y0[6 + q] = -omega * x.im;
    }
    let td = simulate_from(
        model,
        &sea,
        0.0,
        dt,
        60 * 40,
        (30.0 - 0.5 / 40.0) * period,
        &rk4(),
        y0,
    )
    .unwrap();
    let h = td.harmonic(omega);
    (h[0].norm(), h[2].norm(), td.mean_drag()[0])
}

#[test]
fn coupled_linearisation_removes_the_cross_flow_heave_error_in_regular_waves() {
    // The case where the per-direction rule is 14 % off in heave (above).
    let mut model = moored_column(0.6);
    let (omega, amp) = (0.6, 1.5);
    let diag = model.regular(omega, 0.0, amp).unwrap();
    model.linearisation = Linearisation::Coupled;
    let coupled = model.regular(omega, 0.0, amp).unwrap();
    assert!(coupled.history.converged, "{:?}", coupled.history);
    let (surge_td, heave_td, drift_td) = regular_time_domain(&model, &coupled);
    println!(
        "coupled heave: FD {:.6} m, TD {heave_td:.6} m",
        coupled.rao[2].norm() * amp
    );
    let heave = |r: &moorsim_morison::RegularResponse| r.rao[2].norm() * amp;
    println!(
        "coupled vs per-direction, regular ω = {omega}, ζa = {amp}: heave TD {heave_td:.4} m, coupled {:.4} m, \
         per-direction {:.4} m; surge TD {surge_td:.4}, coupled {:.4}; drift TD {drift_td:.1} N, coupled {:.1} N, \
         per-direction {:.1} N; power linear {:.1} quadratic {:.1} W; iterations {}",
        heave(&coupled),
        heave(&diag),
        coupled.rao[0].norm() * amp,
        coupled.mean_drift[0],
        diag.mean_drift[0],
        coupled.linear_drag_power_w(),
        coupled.quadratic_drag_power_w(),
        coupled.history.iterations()
    );
    // Harmonic balance: B U equals the first harmonic of |v|v exactly, so the
    // linear power is the quadratic power on the same orbit.
    assert_relative_eq!(
        coupled.linear_drag_power_w(),
        coupled.quadratic_drag_power_w(),
        max_relative = 1e-9
    );
    // The per-direction rule is 13.7 % high; the matrix reproduces the time-domain
    // first harmonic to 0.08 % (only the higher harmonics of the drag differ).
    let err_diag = heave(&diag) / heave_td - 1.0;
    assert!(err_diag > 0.10, "{err_diag}");
    assert_relative_eq!(heave(&coupled), heave_td, max_relative = 0.01);
    assert_relative_eq!(coupled.rao[0].norm() * amp, surge_td, max_relative = 0.02);
    assert_relative_eq!(coupled.mean_drift[0], drift_td, max_relative = 0.01);
}

#[test]
fn coupled_stochastic_linearisation_improves_the_cross_flow_heave_in_an_irregular_sea() {
    let mut model = moored_column(0.6);
    let spectrum = Jonswap::new(4.0, WavePeriod::Peak(10.0), 3.3).unwrap();
    let diag = model.irregular(&spectrum, 0.0, 400).unwrap();
    model.linearisation = Linearisation::Coupled;
    let fd = model.irregular(&spectrum, 0.0, 400).unwrap();
    assert!(fd.history.converged, "{:?}", fd.history);
    let td = irregular_time_domain();
    let s_td = td.motion_sigma();
    println!(
        "coupled irregular Hs 4 m Tp 10 s: σ heave TD {:.4} coupled {:.4} per-direction {:.4} m; σ surge TD {:.4} \
         coupled {:.4} per-direction {:.4} m; σ pitch TD {:.5} coupled {:.5} per-direction {:.5} rad; mean drag TD {:.1} \
         coupled {:.1} per-direction {:.1} N; iterations {}",
        s_td[2],
        fd.sigma[2],
        diag.sigma[2],
        s_td[0],
        fd.sigma[0],
        diag.sigma[0],
        s_td[4],
        fd.sigma[4],
        diag.sigma[4],
        td.mean_drag()[0],
        fd.mean_drift[0],
        diag.mean_drift[0],
        fd.history.iterations()
    );
    // Heave across the surge flow: per-direction 7.5 % low, matrix (Atalik–Utku
    // E[∂F/∂v]) 2.9 % low — within the 5 % like surge and pitch. The
    // remaining error is the non-Gaussian response (one 1-h record, seed 7).
    let err_coupled = (fd.sigma[2] / s_td[2] - 1.0).abs();
    let err_diag = (diag.sigma[2] / s_td[2] - 1.0).abs();
    assert!(err_coupled < 0.5 * err_diag, "{err_coupled} vs {err_diag}");
    assert_relative_eq!(fd.sigma[2], s_td[2], max_relative = 0.05);
    assert_relative_eq!(fd.sigma[0], s_td[0], max_relative = 0.05);
    assert_relative_eq!(fd.sigma[4], s_td[4], max_relative = 0.05);
}

/// Mean horizontal drag on a fixed vertical pile (deep water, to z = −d) over
/// a regular-wave cycle, by phase quadrature of the closed-form depth integral
/// for each rule (independent of the time-domain code).
fn pile_mean_drag_reference(rule: Stretching, k_per_m: f64, omega: f64, k: f64, amp: f64, d: f64) -> f64 {
    let n = 4000;
    (0..n)
        .map(|s| {
            let phi = std::f64::consts::TAU * s as f64 / n as f64;
            let zeta = amp * phi.cos();
            let u0 = omega * amp * phi.cos();
            let depth_integral = match rule {
                Stretching::MeanWaterline => (1.0 - (-2.0 * k * d).exp()) / (2.0 * k),
                // Wetted −d..ζ, profile shifted by ζ: ∫_{−d−ζ}^{0} e^{2kz′} dz′.
                Stretching::Wheeler => (1.0 - (-2.0 * k * (d + zeta)).exp()) / (2.0 * k),
                // Linear below 0 (to min(ζ, 0)), u0 (1 + kz) above.
                Stretching::LinearExtrapolation => {
                    let below = ((2.0 * k * zeta.min(0.0)).exp() - (-2.0 * k * d).exp()) / (2.0 * k);
                    let above = if zeta > 0.0 {
                        zeta + k * zeta * zeta + k * k * zeta.powi(3) / 3.0
                    } else {
                        0.0
                    };
                    below + above
                }
            };
            k_per_m * u0 * u0.abs() * depth_integral
        })
        .sum::<f64>()
        / n as f64
}

#[test]
fn wave_stretching_of_a_fixed_pile_gives_the_closed_form_splash_zone_drift() {
    // A vertical pile D = 2 m, C_D = 1 from z = −60 m through the surface,
    // 30 segments, held still by a huge mass; no mass transport, no current.
    let water = Water::default();
    let pile = Tube::new("pile", [0.0, 0.0, -60.0], [0.0, 0.0, 10.0], 2.0, 1.0, 1.0, 30);
    let mass = MassProperties {
        mass_kg: Some(1e15),
        cog_m: [0.0, 0.0, -30.0],
        radii_of_gyration_m: [20.0, 20.0, 1.0],
        products_of_inertia_kg_m2: [0.0; 3],
    };
    let s = Structure::new(vec![Member::Tube(pile)], vec![], mass, water).unwrap();
    let mut model = MorisonModel::new(s);
    model.include_mass_transport = false;
    let (omega, amp) = (1.0, 3.0);
    let k = omega * omega / water.g_m_s2;
    let k_per_m = 0.5 * water.rho_kg_m3 * 1.0 * 2.0;
    let period = 2.0 * PI / omega;
    let sea = WaveComponents {
        components: vec![WaveComponent {
            amplitude_m: amp,
            omega_rad_s: omega,
            phase_rad: 0.0,
        }],
    };
    let dt = period / 80.0;
    let mut means = Vec::new();
    for rule in [
        Stretching::MeanWaterline,
        Stretching::Wheeler,
        Stretching::LinearExtrapolation,
    ] {
        model.stretching = rule;
        // 10 whole periods from t = 0 (no transient: the pile does not move).
        let td = simulate(&model, &sea, 0.0, dt, 10 * 80, 0.0, &rk4()).unwrap();
        let mean = td.mean_drag()[0];
        let reference = pile_mean_drag_reference(rule, k_per_m, omega, k, amp, 60.0);
        println!("stretching {rule:?}: mean drag TD {mean:.1} N, closed form {reference:.1} N");
        means.push((mean, reference));
    }
    // Linear extrapolation: the splash-zone drift k ω² ζa³ [4/(3π) + ...] to 1 %
    // (midpoint rule on the 2 m segments and 4 splash sub-segments).
    let (mean, reference) = means[2];
    assert!(reference > 1e4, "{reference}");
    assert_relative_eq!(mean, reference, max_relative = 0.01);
    // Wheeler in deep water moves the whole profile with the surface: the
    // depth-integrated drag of a long pile has (almost) no mean — and the
    // mean-waterline model none at all; both below 1 % of the extrapolated drift.
    for (mean, reference) in &means[..2] {
        assert!(reference.abs() < 1e-3 * means[2].1, "{reference}");
        assert!(mean.abs() < 0.01 * means[2].1, "{mean}");
    }
}
