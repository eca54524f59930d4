//! Time integration of the 6-DOF model ([`super::model`]): classical RK4
//! at a fixed step h on the state
//!
//! y = [η (6), η̇ (6), η̄ slow x(1), x(2), ψ (3), W_rad (1), W_f (1),
//!      η_L (6), η̇_L (6), z (memory states)],
//!
//! W_rad = ∫ μ·ν dt the energy the radiation memory force μ takes from the
//! body (radiated), for the energy balance; W_f the turret friction's;
//! (η_L, η̇_L) the low-pass of [`super::model::SlowLoadMotion::LowPass`]
//! (integrated always; used by the loads only with that option). With
//! [`SlowLoadMotion::LowFrequencyPart`] (η, η̇) is the low-frequency motion
//! x_LF (the first-order wave loads left out of its equation) and the record
//! holds x_LF + x_WF, x_WF the synthesised linear response
//! ([`CumminsModel::decompose_wave_frequency`]): the layout is unchanged.
//!
//! **Memory force.** State space: μ_i = Σ_pairs Σ_poles r z (2 Re(r z) for a
//! conjugate pair) with z' = p z + ν_j, integrated with the rest (RK4 is
//! stable for |p| h < 2.78: the step is refused above 2.5).
//! Direct convolution (reference): at an RK4 stage at t_n + c h (c = 0, ½, 1),
//! μ(t_n + ch) = h Σ_m w_m K(t_n − t_m + ch) ν_m + (ch/2)[K(ch) ν_n + K(0) ν_stage],
//! the trapezoid rule over the stored step velocities ν_m within the
//! memory length (w = ½ at the ends) plus the part of the current step,
//! with K tabulated every h/2.

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra.

use moorsim_core::error::{Error, Result};
use moorsim_hydro::Matrix6;

use num_complex::Complex64;

use super::model::{CumminsModel, MemoryMethod, MooringStep, SlowLoadMotion};
use super::wave_loads::CarriedPhasors;

/// Settings of one simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSettings {
    /// Time step h, s.
    pub dt_s: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// Keep every n-th step in the record.
    pub output_every: usize,
    /// How the mooring is evaluated within a step.
    pub mooring: MooringUpdate,
    /// Record the body energy (costs the mooring's energy, one more line
    /// solve per line, per sample).
    pub record_energy: bool,
}

impl SimulationSettings {
    /// Step `dt_s`, `duration_s`, every `output_every`-th step kept, the
    /// mooring solved at every stage, the energy recorded.
    pub fn new(dt_s: f64, duration_s: f64, output_every: usize) -> SimulationSettings {
        SimulationSettings {
            dt_s,
            duration_s,
            output_every,
            mooring: MooringUpdate::EveryStage,
            record_energy: true,
        }
    }
}

/// How the (quasi-static) mooring enters the RK4 stages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MooringUpdate {
    /// Every element solved at every stage (four times per step).
    EveryStage,
    /// Solved once per step, at its start, with the stiffness; the stages
    /// use W₀ − K(u − u₀) ([`CumminsModel::mooring_linearised`]). A quarter
    /// of the line solves; the error is second order in the motion within
    /// one step.
    LinearisedPerStep,
}

/// Initial state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InitialState {
    /// η(0): G in earth axes, roll, pitch, yaw.
    pub eta: [f64; 6],
    /// η̇(0).
    pub eta_dot: [f64; 6],
}

/// The simulated record.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeDomainRecord {
    /// Sample interval, s.
    pub dt_s: f64,
    /// η at each sample (x(1), x(2), x(3) of G, φ, θ, ψ).
    pub eta: Vec<[f64; 6]>,
    /// η̇ at each sample.
    pub eta_dot: Vec<[f64; 6]>,
    /// Tension of each mooring element at each sample, N.
    pub tensions_n: Vec<Vec<f64>>,
    /// Body energy (kinetic + hydrostatic + mooring), J (empty unless
    /// [`SimulationSettings::record_energy`]).
    pub energy_j: Vec<f64>,
    /// Energy taken by the radiation memory since t = 0, J.
    pub radiated_j: Vec<f64>,
    /// Energy dissipated by the turrets' bearing friction since t = 0, J.
    pub friction_j: Vec<f64>,
    /// The wave-frequency part x_WF of [`SlowLoadMotion::LowFrequencyPart`]
    /// at each sample (surge and sway in the heading frame of ψ_LF; `eta`
    /// holds x_LF + x_WF); empty with the other options.
    pub wave_frequency: Vec<[f64; 6]>,
}

impl TimeDomainRecord {
    /// Time of sample k, s.
    pub fn time_s(&self, k: usize) -> f64 {
        k as f64 * self.dt_s
    }

    /// One DOF's record.
    pub fn dof(&self, k: usize) -> Vec<f64> {
        self.eta.iter().map(|e| e[k]).collect()
    }

    /// The earth position of the body point `point_body_m` (from G, body
    /// axes) at each sample (a fairlead, the turret, a deck point).
    pub fn point_motion(&self, point_body_m: [f64; 3]) -> Vec<[f64; 3]> {
        self.eta
            .iter()
            .map(|e| CumminsModel::pose(e).point(point_body_m))
            .collect()
    }

    /// Tension record of element `k`.
    pub fn tension(&self, k: usize) -> Vec<f64> {
        self.tensions_n.iter().map(|t| t[k]).collect()
    }
}

/// Layout of the state vector.
pub(crate) const ETA: usize = 0;
pub(crate) const ETA_DOT: usize = 6;
pub(crate) const SLOW: usize = 12;
pub(crate) const RADIATED: usize = 15;
pub(crate) const FRICTION: usize = 16;
pub(crate) const LOW_PASS: usize = 17;
pub(crate) const MEMORY: usize = 29;

/// Whether the model is the decomposition of [`SlowLoadMotion::LowFrequencyPart`],
/// and whether its mooring sees the total pose.
fn decomposition(model: &CumminsModel) -> Option<bool> {
    match model.slow_loads {
        SlowLoadMotion::LowFrequencyPart {
            wave_frequency_mooring,
        } => Some(wave_frequency_mooring),
        _ => None,
    }
}

/// The total pose x_LF + x_WF(t) of the decomposition at the state y.
fn total_pose(model: &CumminsModel, t: f64, y: &[f64]) -> [f64; 6] {
    let eta = &y[ETA..ETA + 6];
    CumminsModel::compose_pose(eta, &model.wave_frequency_displacement_at(t, eta))
}

/// Velocity history and K table for the direct convolution.
pub(crate) struct Direct {
    kernel_half: Vec<Matrix6>,
    history: Vec<[f64; 6]>,
    n_memory: usize,
    dt: f64,
}

impl Direct {
    /// μ at stage offset `half_steps` (0, 1, 2 = c·2) for the stage velocity.
    fn force(&self, half_steps: usize, nu_stage: &[f64; 6]) -> [f64; 6] {
        let n = self.history.len();
        let mut mu = [0.0; 6];
        let first = n.saturating_sub(self.n_memory + 1);
        for m in first..n {
            let lag = 2 * (n - 1 - m) + half_steps;
            if lag >= self.kernel_half.len() {
                continue;
            }
            let w = if m == first || m == n - 1 { 0.5 } else { 1.0 } * self.dt;
            let k = &self.kernel_half[lag];
            let v = &self.history[m];
            for i in 0..6 {
                let mut s = 0.0;
                for j in 0..6 {
                    s += k[i][j] * v[j];
                }
                mu[i] += w * s;
            }
        }
        if half_steps > 0 {
            let c = 0.5 * half_steps as f64 * self.dt;
            let (k_c, k_0) = (&self.kernel_half[half_steps], &self.kernel_half[0]);
            let v_n = &self.history[n - 1];
            for i in 0..6 {
                for j in 0..6 {
                    mu[i] += 0.5 * c * (k_c[i][j] * v_n[j] + k_0[i][j] * nu_stage[j]);
                }
            }
        }
        mu
    }
}

/// Memory force from the state-space states.
fn state_space_force(model: &CumminsModel, z: &[f64], dz: &mut [f64], nu: &[f64; 6]) -> [f64; 6] {
    let mut mu = [0.0; 6];
    let mut k = 0;
    for pair in &model.state_space.pairs {
        let (i, j) = pair.dofs;
        for p in &pair.poles {
            if p.pole.im > 0.0 {
                let (zr, zi) = (z[k], z[k + 1]);
                mu[i] += 2.0 * (p.residue.re * zr - p.residue.im * zi);
                dz[k] = p.pole.re * zr - p.pole.im * zi + nu[j];
                dz[k + 1] = p.pole.im * zr + p.pole.re * zi;
                k += 2;
            } else {
                mu[i] += p.residue.re * z[k];
                dz[k] = p.pole.re * z[k] + nu[j];
                k += 1;
            }
        }
    }
    mu
}

/// What a step computes once for its stages: the first-order wave loads at
/// t, t + h/2, t + h (slow position and heading held at the step's start)
/// and, when linearised, the mooring at the step's start; `coupling`, a
/// load from another body at the stage (heading frame, the moment a
/// vector: the two-body hawser, [`super::two_body`]; zero for one body).
pub(crate) struct StepLoads<'a> {
    pub(crate) waves: [[f64; 6]; 3],
    pub(crate) mooring: Option<&'a MooringStep>,
    pub(crate) coupling: [f64; 6],
}

/// dy/dt at time t (stage `half_steps` of the current step).
pub(crate) fn derivative(
    model: &CumminsModel,
    direct: Option<&Direct>,
    step: &StepLoads,
    half_steps: usize,
    t: f64,
    y: &[f64],
    dy: &mut [f64],
) -> Result<()> {
    let eta = &y[ETA..ETA + 6];
    let eta_dot = &y[ETA_DOT..ETA_DOT + 6];
    let nu = CumminsModel::heading_frame_velocity(eta, eta_dot);
    let mu = match (model.memory, direct) {
        (MemoryMethod::StateSpace, _) => {
            let (z, dz) = (&y[MEMORY..], &mut dy[MEMORY..]);
            state_space_force(model, z, dz, &nu)
        }
        (MemoryMethod::Direct, Some(d)) => d.force(half_steps, &nu),
        _ => [0.0; 6],
    };
    let owned_loads;
    let decomposed = decomposition(model);
    // The pose the mooring sees: with the decomposition's wave-frequency
    // mooring x_LF + x_WF (its wrench turned into the heading frame of
    // ψ_LF), else η.
    let total;
    let pose: &[f64] = if decomposed == Some(true) && !model.mooring.is_empty() {
        total = total_pose(model, t, y);
        &total
    } else {
        eta
    };
    let (mut mooring, turret_loads): ([f64; 6], &[f64]) = match step.mooring {
        Some(m) => (model.mooring_linearised(m, pose), m.turret_loads_n.as_slice()),
        None if model.mooring.is_empty() => ([0.0; 6], &[][..]),
        None => {
            let (w, _, loads) = model.mooring_load_and_turret_loads(pose)?;
            owned_loads = loads;
            (w, owned_loads.as_slice())
        }
    };
    if pose[5] != eta[5] {
        mooring = CumminsModel::turn_heading_frame(&mooring, pose[5], eta[5]);
    }
    let (friction, friction_power) = model.turret_friction(eta, eta_dot, turret_loads);
    for k in 3..6 {
        mooring[k] += friction[k];
    }
    for k in 0..6 {
        mooring[k] += step.coupling[k];
    }
    let (lp_eta, lp_dot) = (&y[LOW_PASS..LOW_PASS + 6], &y[LOW_PASS + 6..LOW_PASS + 12]);
    let (low_pass, cut_off) = match model.slow_loads {
        SlowLoadMotion::LowPass { cut_off_rad_s } => (Some((lp_eta, lp_dot)), cut_off_rad_s),
        SlowLoadMotion::Total | SlowLoadMotion::LowFrequencyPart { .. } => (None, 0.0),
    };
    let waves = if decomposed.is_some() {
        &[0.0; 6]
    } else {
        &step.waves[half_steps]
    };
    let mut load = model.load_with(t, (eta, eta_dot), low_pass, waves, &mooring);
    for k in 0..6 {
        load[k] -= mu[k];
    }
    let acc = model.earth_acceleration(eta, eta_dot, &load);
    dy[ETA..ETA + 6].copy_from_slice(eta_dot);
    dy[ETA_DOT..ETA_DOT + 6].copy_from_slice(&acc);
    let ts = model.slow_time_constant_s;
    for (k, e) in [0usize, 1, 5].into_iter().enumerate() {
        dy[SLOW + k] = (eta[e] - y[SLOW + k]) / ts;
    }
    for k in 0..6 {
        dy[LOW_PASS + k] = y[LOW_PASS + 6 + k];
        dy[LOW_PASS + 6 + k] = cut_off * cut_off * (eta[k] - y[LOW_PASS + k])
            - std::f64::consts::SQRT_2 * cut_off * y[LOW_PASS + 6 + k];
    }
    dy[RADIATED] = (0..6).map(|k| mu[k] * nu[k]).sum();
    dy[FRICTION] = -friction_power;
    Ok(())
}

/// Refuse settings the integration cannot run: the step, the duration,
/// the output interval, the slow filter, and RK4's limit on the fastest
/// memory pole.
pub(crate) fn check_settings(model: &CumminsModel, settings: &SimulationSettings) -> Result<()> {
    let h = settings.dt_s;
    if !(h > 0.0 && settings.duration_s > h && settings.output_every >= 1) {
        return Err(Error::invalid(
            "time-domain settings",
            format!(
                "need dt_s > 0, duration_s > dt_s and output_every >= 1 (got {h}, {}, {})",
                settings.duration_s, settings.output_every
            ),
        ));
    }
    if !(model.slow_time_constant_s > 0.0) {
        return Err(Error::invalid("slow_time_constant_s", "must be > 0"));
    }
    if let SlowLoadMotion::LowPass { cut_off_rad_s } = model.slow_loads
        && !(cut_off_rad_s > 0.0 && cut_off_rad_s * h < 1.0)
    {
        return Err(Error::invalid(
            "slow_loads cut_off_rad_s",
            format!(
                "{cut_off_rad_s} rad/s: the low-pass cut-off must be > 0 and below 1/dt_s ({:.3} rad/s); 0.2 rad/s separates a slow drift from the waves",
                1.0 / h
            ),
        ));
    }
    if decomposition(model).is_some()
        && model.wave_frequency_motion().map(|w| &w.built_from) != model.waves.as_ref()
    {
        return Err(Error::invalid(
            "slow_loads",
            "SlowLoadMotion::LowFrequencyPart needs its wave-frequency motion made from the model's first-order loads: call CumminsModel::decompose_wave_frequency after setting `waves`",
        ));
    }
    if model.memory == MemoryMethod::StateSpace && model.state_space.fastest_pole_rad_s * h > 2.5 {
        return Err(Error::invalid(
            "dt_s",
            format!(
                "{h} s is too long for the fastest memory pole ({:.2} rad/s): RK4 needs |p| dt < 2.5; use dt_s <= {:.3}",
                model.state_space.fastest_pole_rad_s,
                2.5 / model.state_space.fastest_pole_rad_s
            ),
        ));
    }
    Ok(())
}

/// The state vector y(0) of `initial` (memory states at rest, the slow
/// position and heading at the start).
pub(crate) fn initial_state_vector(model: &CumminsModel, initial: &InitialState) -> Vec<f64> {
    let n_mem = if model.memory == MemoryMethod::StateSpace {
        model.state_space.n_states
    } else {
        0
    };
    let mut y = vec![0.0; MEMORY + n_mem];
    y[ETA..ETA + 6].copy_from_slice(&initial.eta);
    y[ETA_DOT..ETA_DOT + 6].copy_from_slice(&initial.eta_dot);
    y[SLOW] = initial.eta[0];
    y[SLOW + 1] = initial.eta[1];
    y[SLOW + 2] = initial.eta[5];
    y[LOW_PASS..LOW_PASS + 6].copy_from_slice(&initial.eta);
    y[LOW_PASS + 6..LOW_PASS + 12].copy_from_slice(&initial.eta_dot);
    y
}

/// Simulate the model from `initial`.
pub fn simulate(
    model: &CumminsModel,
    initial: InitialState,
    settings: SimulationSettings,
) -> Result<TimeDomainRecord> {
    check_settings(model, &settings)?;
    let h = settings.dt_s;
    let n_steps = (settings.duration_s / h).round() as usize;
    let mut y = initial_state_vector(model, &initial);
    let n = y.len();
    let mut direct = (model.memory == MemoryMethod::Direct).then(|| {
        let memory = model.retardation.options.memory_s;
        let n_half = (2.0 * memory / h).floor() as usize + 3;
        Direct {
            kernel_half: (0..n_half)
                .map(|m| model.retardation.kernel(0.5 * m as f64 * h))
                .collect(),
            history: Vec::with_capacity(n_steps + 1),
            n_memory: (memory / h).floor() as usize,
            dt: h,
        }
    });
    let n_samples = n_steps / settings.output_every + 1;
    let mut record = TimeDomainRecord {
        dt_s: h * settings.output_every as f64,
        eta: Vec::with_capacity(n_samples),
        eta_dot: Vec::with_capacity(n_samples),
        tensions_n: Vec::with_capacity(n_samples),
        energy_j: Vec::with_capacity(if settings.record_energy { n_samples } else { 0 }),
        radiated_j: Vec::with_capacity(n_samples),
        friction_j: Vec::with_capacity(n_samples),
        wave_frequency: Vec::new(),
    };
    let mut k1 = vec![0.0; n];
    let mut k2 = vec![0.0; n];
    let mut k3 = vec![0.0; n];
    let mut k4 = vec![0.0; n];
    let mut tmp = vec![0.0; n];
    let rotations: Vec<Complex64> = model
        .waves
        .as_ref()
        .map(|w| w.half_step_rotations(h))
        .unwrap_or_default();
    let mut phasors = CarriedPhasors::default();
    let linearised = settings.mooring == MooringUpdate::LinearisedPerStep && !model.mooring.is_empty();
    for step in 0..=n_steps {
        let t = step as f64 * h;
        if let Some(d) = direct.as_mut() {
            d.history.push(CumminsModel::heading_frame_velocity(
                &y[ETA..ETA + 6],
                &y[ETA_DOT..ETA_DOT + 6],
            ));
        }
        let mooring = if linearised {
            Some(model.mooring_step(&y[ETA..ETA + 6])?)
        } else {
            None
        };
        if step % settings.output_every == 0 {
            push_sample(model, &y, mooring.as_ref(), settings.record_energy, &mut record)?;
        }
        if step == n_steps {
            break;
        }
        let loads = StepLoads {
            waves: match &model.waves {
                // The decomposition's x_LF has no first-order loads.
                Some(_) if decomposition(model).is_some() => [[0.0; 6]; 3],
                Some(w) => w.step_forces_carried(
                    t,
                    h,
                    &rotations,
                    &mut phasors,
                    [y[SLOW], y[SLOW + 1], y[SLOW + 2]],
                ),
                None => [[0.0; 6]; 3],
            },
            mooring: mooring.as_ref(),
            coupling: [0.0; 6],
        };
        let d = direct.as_ref();
        derivative(model, d, &loads, 0, t, &y, &mut k1)?;
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k1[i];
        }
        derivative(model, d, &loads, 1, t + 0.5 * h, &tmp, &mut k2)?;
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k2[i];
        }
        derivative(model, d, &loads, 1, t + 0.5 * h, &tmp, &mut k3)?;
        for i in 0..n {
            tmp[i] = y[i] + h * k3[i];
        }
        derivative(model, d, &loads, 2, t + h, &tmp, &mut k4)?;
        for i in 0..n {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if y.iter().any(|v| !v.is_finite()) {
            return Err(Error::NoConvergence {
                what: format!("6-DOF simulation of `{}`", model.name),
                reason: format!(
                    "the state became non-finite at t = {:.2} s (reduce dt_s, or check the mooring and the loads)",
                    t + h
                ),
            });
        }
    }
    Ok(record)
}

pub(crate) fn push_sample(
    model: &CumminsModel,
    y: &[f64],
    mooring: Option<&MooringStep>,
    record_energy: bool,
    record: &mut TimeDomainRecord,
) -> Result<()> {
    let mut eta: [f64; 6] = std::array::from_fn(|k| y[ETA + k]);
    let mut eta_dot: [f64; 6] = std::array::from_fn(|k| y[ETA_DOT + k]);
    let decomposed = decomposition(model);
    if decomposed.is_some() {
        // The sample's time: push_sample runs at every output step.
        let t = record.eta.len() as f64 * record.dt_s;
        let (xi, xi_dot) = model.wave_frequency_at(t, &eta);
        (eta, eta_dot) = CumminsModel::compose_motion((&eta, &eta_dot), (&xi, &xi_dot));
        record.wave_frequency.push(xi);
    }
    // The tensions at the pose the mooring sees.
    let tensions = match mooring {
        _ if model.mooring.is_empty() => Vec::new(),
        _ if decomposed == Some(true) => model.mooring_load(&eta)?.1,
        Some(m) => m.tensions_n.clone(),
        None => model.mooring_load(&y[ETA..ETA + 6])?.1,
    };
    if record_energy {
        record.energy_j.push(model.energy(&eta, &eta_dot)?);
    }
    record.radiated_j.push(y[RADIATED]);
    record.friction_j.push(y[FRICTION]);
    record.eta.push(eta);
    record.eta_dot.push(eta_dot);
    record.tensions_n.push(tensions);
    Ok(())
}
