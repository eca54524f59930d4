//! First-order (wave-frequency) wave loads of the 6-DOF model from the
//! database's excitation and a seeded sea, long- or short-crested
//! (Wichers 1988 eq. 6.2.2–6.2.5).
//!
//! F_k(t) = Re Σ_d Σ_i ζ_i X_k(ω_i, β_d − ψ̄) e^{i(ω_i t + ε_i − k_i s̄_d)},
//! s̄_d = x̄(1) cos β_d + x̄(2) sin β_d,
//!
//! with X the excitation per unit amplitude against the crest at G, β_d the
//! direction the waves of direction d travel towards (earth), ψ̄ and
//! x̄(1), x̄(2) the *slow* heading and position (a low-pass of the motion,
//! eq. 6.2.5: the phase is referred to the slow position, so the
//! wave-frequency motion does not modulate its own excitation).
//! **Frame**: the horizontal heading frame of the ship (earth axes turned
//! by ψ about z): X is given in body axes, which coincide with that frame
//! for small roll and pitch.
//!
//! * Frequency: X is interpolated linearly in Re and Im between the
//!   database frequencies; components outside the database's range get
//!   X = 0, and [`FirstOrderWaveLoads::variance_outside`] says how much of
//!   the wave variance that is.
//! * Heading: linearly in Re and Im between the database headings,
//!   completed to the full circle by the body's declared port/starboard
//!   symmetry (X_k(−β) = ±X_k(β), minus for sway, roll and yaw); an error
//!   when a gap of more than [`MAX_HEADING_GAP_DEG`] remains.
//! * Short-crested seas: a sum of long-crested seas on directions β_d with
//!   the cos-2s spreading weights of [`directional_weights`], each with its
//!   own seed (moorsim-waves synthesises one direction at a time).

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra.

use moorsim_core::environment::WaterDepth;
use moorsim_core::error::{Error, Result};
use moorsim_hydro::HydroDb;
use moorsim_waves::WaveComponents;
use moorsim_waves::dispersion::wave_number;
use num_complex::Complex64;

use std::f64::consts::PI;

/// Largest gap between the (symmetry-completed) headings of the database
/// across which the excitation is interpolated, degrees.
pub const MAX_HEADING_GAP_DEG: f64 = 60.0;

/// One long-crested sea: its components and the direction it travels towards.
#[derive(Debug, Clone, PartialEq)]
pub struct DirectionalComponents {
    /// The components (amplitude, frequency, phase at the earth origin).
    pub components: WaveComponents,
    /// Direction the waves travel towards, earth, rad.
    pub direction_rad: f64,
}

/// Weights of a cos-2s spreading D(θ) = C cos^{2s}((θ − θ̄)/2) on
/// `n_directions` equal bins across ±`half_width_rad` around the mean
/// direction, normalised to sum to one (the fraction of the spectrum on
/// each direction), with the bin centres; rad.
pub fn directional_weights(
    mean_direction_rad: f64,
    spreading_s: f64,
    half_width_rad: f64,
    n_directions: usize,
) -> Result<Vec<(f64, f64)>> {
    if n_directions == 0 || !(spreading_s > 0.0) || !(half_width_rad > 0.0 && half_width_rad <= PI) {
        return Err(Error::invalid(
            "directional spreading",
            "needs n_directions >= 1, s > 0 and a half width in (0, π]",
        ));
    }
    let d = 2.0 * half_width_rad / n_directions as f64;
    let raw: Vec<(f64, f64)> = (0..n_directions)
        .map(|k| {
            let off = -half_width_rad + (k as f64 + 0.5) * d;
            (
                mean_direction_rad + off,
                (0.5 * off).cos().powf(2.0 * spreading_s),
            )
        })
        .collect();
    let total: f64 = raw.iter().map(|r| r.1).sum();
    Ok(raw.into_iter().map(|(t, w)| (t, w / total)).collect())
}

/// Below this |k Δs̄| (rad) the carried phasors turn by a Taylor polynomial.
const SMALL_PHASE_RAD: f64 = 0.01;
/// Steps between exact evaluations of the carried phasors.
const PHASOR_RESYNC_STEPS: usize = 256;

/// e^{ix}: a Taylor polynomial to x⁷ for |x| < [`SMALL_PHASE_RAD`]
/// (remainder < x⁸/8! < 3e-21), the exponential above.
fn small_rotation(x: f64) -> Complex64 {
    if x.abs() >= SMALL_PHASE_RAD {
        return Complex64::from_polar(1.0, x);
    }
    let x2 = x * x;
    let cos = 1.0 - 0.5 * x2 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0));
    let sin = x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0)));
    Complex64::new(cos, sin)
}

/// The phasors of [`FirstOrderWaveLoads::step_forces_carried`] between steps.
#[derive(Debug, Clone, Default)]
pub(crate) struct CarriedPhasors {
    /// e^{i(ωt + ε − k s̄)} per component at the last step's t.
    unit: Vec<Complex64>,
    /// s̄ of each component at which `unit` holds.
    s_m: Vec<f64>,
    /// t of the last step, s.
    t_s: f64,
    /// Steps since the last exact evaluation.
    since_exact: usize,
}

/// One wave component with its excitation on the heading grid.
#[derive(Debug, Clone, PartialEq)]
struct Component {
    amplitude_m: f64,
    omega_rad_s: f64,
    phase_rad: f64,
    k_rad_m: f64,
    cos_b: f64,
    sin_b: f64,
    direction_rad: f64,
    /// X(ω_i, β_h) per grid heading, per DOF (per unit amplitude).
    excitation: Vec<[Complex64; 6]>,
}

/// The first-order wave loads.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstOrderWaveLoads {
    /// Relative headings of the grid (full circle, increasing, rad, in [0, 2π)).
    headings_rad: Vec<f64>,
    components: Vec<Component>,
    /// Fraction of the wave variance at frequencies outside the database.
    pub variance_outside: f64,
    /// Ramp time: the loads are multiplied by ½(1 − cos(πt/T_r)) for
    /// t < T_r (0: no ramp), s.
    pub ramp_s: f64,
}

/// The excitation table on the full circle: (heading rad, table `[ω][dof]`).
fn full_circle(db: &HydroDb) -> Result<Vec<(f64, Vec<[Complex64; 6]>)>> {
    let mut grid: Vec<(f64, Vec<[Complex64; 6]>)> = Vec::new();
    let norm = |h: f64| h.rem_euclid(2.0 * PI);
    let close = |a: f64, b: f64| {
        let d = (a - b).rem_euclid(2.0 * PI);
        d < 1e-6 || 2.0 * PI - d < 1e-6
    };
    for (h, table) in db.headings_deg.iter().zip(&db.excitation.values) {
        let hr = norm(h.to_radians());
        if !grid.iter().any(|g| close(g.0, hr)) {
            grid.push((hr, table.clone()));
        }
    }
    if db.symmetry.port_starboard() {
        let sign = [1.0, -1.0, 1.0, -1.0, 1.0, -1.0];
        let mirrored: Vec<(f64, Vec<[Complex64; 6]>)> = grid
            .iter()
            .map(|(h, t)| {
                (
                    norm(-h),
                    t.iter()
                        .map(|x| std::array::from_fn(|k| x[k] * sign[k]))
                        .collect(),
                )
            })
            .collect();
        for m in mirrored {
            if !grid.iter().any(|g| close(g.0, m.0)) {
                grid.push(m);
            }
        }
    }
    grid.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(grid)
}

impl FirstOrderWaveLoads {
    /// The loads of the seas `seas` on the body of `db` (its reference
    /// point taken as G).
    pub fn new(db: &HydroDb, seas: &[DirectionalComponents]) -> Result<FirstOrderWaveLoads> {
        let grid = full_circle(db)?;
        let n = grid.len();
        if n > 1 {
            for k in 0..n {
                let next = if k + 1 < n {
                    grid[k + 1].0
                } else {
                    grid[0].0 + 2.0 * PI
                };
                let gap = (next - grid[k].0).to_degrees();
                if gap > MAX_HEADING_GAP_DEG + 1e-9 {
                    return Err(Error::invalid(
                        format!("hydrodb `{}`", db.name),
                        format!(
                            "headings leave a gap of {gap:.0}° after {:.0}° (more than {MAX_HEADING_GAP_DEG:.0}°) in the relative headings a weathervaning body may meet; add headings or declare the port/starboard symmetry",
                            grid[k].0.to_degrees()
                        ),
                    ));
                }
            }
        }
        let depth = match db.water_depth_m {
            Some(h) => WaterDepth::Finite(h),
            None => WaterDepth::Infinite,
        };
        let omega = &db.omega_rad_s;
        let (w_lo, w_hi) = (omega[0], *omega.last().expect("validated"));
        let mut total = 0.0;
        let mut outside = 0.0;
        let mut components = Vec::new();
        for sea in seas {
            let (sin_b, cos_b) = sea.direction_rad.sin_cos();
            for c in &sea.components.components {
                let var = 0.5 * c.amplitude_m * c.amplitude_m;
                total += var;
                let w = c.omega_rad_s;
                let excitation: Vec<[Complex64; 6]> = if w < w_lo || w > w_hi {
                    outside += var;
                    vec![[Complex64::new(0.0, 0.0); 6]; n]
                } else {
                    let j = omega.partition_point(|&x| x <= w).clamp(1, omega.len() - 1);
                    let f = if omega.len() > 1 {
                        (w - omega[j - 1]) / (omega[j] - omega[j - 1])
                    } else {
                        0.0
                    };
                    grid.iter()
                        .map(|(_, t)| {
                            if omega.len() == 1 {
                                t[0]
                            } else {
                                std::array::from_fn(|k| t[j - 1][k] * (1.0 - f) + t[j][k] * f)
                            }
                        })
                        .collect()
                };
                components.push(Component {
                    amplitude_m: c.amplitude_m,
                    omega_rad_s: w,
                    phase_rad: c.phase_rad,
                    k_rad_m: wave_number(w, depth, db.g_m_s2),
                    cos_b,
                    sin_b,
                    direction_rad: sea.direction_rad,
                    excitation,
                });
            }
        }
        Ok(FirstOrderWaveLoads {
            headings_rad: grid.iter().map(|g| g.0).collect(),
            components,
            variance_outside: if total > 0.0 { outside / total } else { 0.0 },
            ramp_s: 0.0,
        })
    }

    /// The same sum with each component's table X(ω_i, β_h) replaced by
    /// `transfer(ω_i, X)` (e.g. the motion response H = Z⁻¹X of
    /// [`super::model::CumminsModel::decompose_wave_frequency`]): the same
    /// phases, slow-position reference, heading interpolation and ramp.
    /// None when `transfer` fails for a component.
    pub(crate) fn map_excitation(
        &self,
        mut transfer: impl FnMut(f64, &[Complex64; 6]) -> Option<[Complex64; 6]>,
    ) -> Option<FirstOrderWaveLoads> {
        let mut out = self.clone();
        for c in &mut out.components {
            let w = c.omega_rad_s;
            for x in &mut c.excitation {
                *x = transfer(w, x)?;
            }
        }
        Some(out)
    }

    /// Grid index and weight of the relative heading β (rad).
    fn bracket(&self, beta: f64) -> (usize, usize, f64) {
        let h = &self.headings_rad;
        let n = h.len();
        if n == 1 {
            return (0, 0, 0.0);
        }
        let b = beta.rem_euclid(2.0 * PI);
        let j = h.partition_point(|&x| x <= b);
        let (lo, hi) = if j == 0 || j == n { (n - 1, 0) } else { (j - 1, j) };
        let span = (h[hi] - h[lo]).rem_euclid(2.0 * PI);
        let f = (b - h[lo]).rem_euclid(2.0 * PI) / span;
        (lo, hi, f)
    }

    /// e^{iω_i h/2} of every component: the phasor rotation of half a step
    /// `h_s` for [`FirstOrderWaveLoads::step_forces`].
    pub fn half_step_rotations(&self, h_s: f64) -> Vec<Complex64> {
        self.components
            .iter()
            .map(|c| Complex64::from_polar(1.0, 0.5 * c.omega_rad_s * h_s))
            .collect()
    }

    /// The loads at the three RK4 stage times t, t + h/2 and t + h of one
    /// step, with the slow position and heading held at their values at t
    /// (a low-pass with time constant T_s: within a step they move by
    /// h/T_s of the motion, ≈ 0.2 % at h = 0.2 s, T_s = 100 s). Rotating
    /// phasors: per component one complex exponential e^{i(ωt + ε − k s̄)}
    /// and one heading interpolation of X per step, the later stages by
    /// the precomputed e^{iωh/2} (`rotations`, from
    /// [`FirstOrderWaveLoads::half_step_rotations`] with the same h), instead
    /// of an exponential and an interpolation per component per stage.
    pub fn step_forces(
        &self,
        t_s: f64,
        h_s: f64,
        rotations: &[Complex64],
        slow_x_m: f64,
        slow_y_m: f64,
        slow_heading_rad: f64,
    ) -> [[f64; 6]; 3] {
        let slow = [slow_x_m, slow_y_m, slow_heading_rad];
        self.accumulate(t_s, h_s, rotations, slow, |_, c, s| {
            let arg = c.omega_rad_s * t_s + c.phase_rad - c.k_rad_m * s;
            Complex64::from_polar(c.amplitude_m, arg)
        })
    }

    /// [`FirstOrderWaveLoads::step_forces`] with the phasors carried from
    /// the previous step: e^{i(ωt + ε − k s̄)} advanced by e^{iωh} (the
    /// square of `rotations`) and by e^{−ik Δs̄} of the slow position's
    /// change Δs̄ (a Taylor polynomial to x⁷, remainder < x⁸/8! < 3e-21 at
    /// |x| < [`SMALL_PHASE_RAD`], the exponential above), instead of one
    /// exponential per component per step. Every
    /// [`PHASOR_RESYNC_STEPS`]-th step, at the first, and whenever t is not
    /// the previous step's t + h, the phasors are evaluated exactly: the
    /// round-off of the products (≈ 3 roundings per step) stays below 1e-13
    /// of the load. `phasors` holds the state ([`CarriedPhasors::default`]
    /// at the start of a simulation).
    pub(crate) fn step_forces_carried(
        &self,
        t_s: f64,
        h_s: f64,
        rotations: &[Complex64],
        phasors: &mut CarriedPhasors,
        slow: [f64; 3],
    ) -> [[f64; 6]; 3] {
        let n = self.components.len();
        let exact = phasors.unit.len() != n
            || phasors.since_exact >= PHASOR_RESYNC_STEPS
            || (t_s - (phasors.t_s + h_s)).abs() > 1e-9 * h_s.max(t_s.abs());
        if exact {
            phasors.unit.clear();
            phasors.s_m.clear();
            phasors.since_exact = 0;
        } else {
            phasors.since_exact += 1;
        }
        phasors.t_s = t_s;
        self.accumulate(t_s, h_s, rotations, slow, |i, c, s| {
            if exact {
                let u = Complex64::from_polar(1.0, c.omega_rad_s * t_s + c.phase_rad - c.k_rad_m * s);
                phasors.unit.push(u);
                phasors.s_m.push(s);
                return u * c.amplitude_m;
            }
            let r = rotations[i];
            let mut u = phasors.unit[i] * (r * r);
            let ds = s - phasors.s_m[i];
            if ds != 0.0 {
                u *= small_rotation(-c.k_rad_m * ds);
                phasors.s_m[i] = s;
            }
            phasors.unit[i] = u;
            u * c.amplitude_m
        })
    }

    /// Σ over the components of X(β) times the stage phasors e0, e0 r,
    /// e0 r² (e0 from `phasor(i, component, s̄)`), with the ramp.
    fn accumulate(
        &self,
        t_s: f64,
        h_s: f64,
        rotations: &[Complex64],
        slow: [f64; 3],
        mut phasor: impl FnMut(usize, &Component, f64) -> Complex64,
    ) -> [[f64; 6]; 3] {
        let [slow_x_m, slow_y_m, slow_heading_rad] = slow;
        let mut f = [[0.0; 6]; 3];
        let mut last_dir = f64::NAN;
        let mut br = (0, 0, 0.0);
        for (i, (c, r)) in self.components.iter().zip(rotations).enumerate() {
            if c.direction_rad != last_dir {
                br = self.bracket(c.direction_rad - slow_heading_rad);
                last_dir = c.direction_rad;
            }
            let (lo, hi, w) = br;
            let s = slow_x_m * c.cos_b + slow_y_m * c.sin_b;
            let e0 = phasor(i, c, s);
            let e1 = e0 * r;
            let e2 = e1 * r;
            let (a, b) = (&c.excitation[lo], &c.excitation[hi]);
            for k in 0..6 {
                let x = a[k] * (1.0 - w) + b[k] * w;
                f[0][k] += x.re * e0.re - x.im * e0.im;
                f[1][k] += x.re * e1.re - x.im * e1.im;
                f[2][k] += x.re * e2.re - x.im * e2.im;
            }
        }
        for (stage, fs) in f.iter_mut().enumerate() {
            let t = t_s + 0.5 * stage as f64 * h_s;
            if t < self.ramp_s {
                let r = 0.5 * (1.0 - (PI * t / self.ramp_s).cos());
                for v in fs.iter_mut() {
                    *v *= r;
                }
            }
        }
        f
    }

    /// The loads (heading frame, about G) at time t for the slow position
    /// x̄(1), x̄(2) and slow heading ψ̄.
    pub fn force(&self, t_s: f64, slow_x_m: f64, slow_y_m: f64, slow_heading_rad: f64) -> [f64; 6] {
        let mut f = [0.0; 6];
        let mut last_dir = f64::NAN;
        let mut br = (0, 0, 0.0);
        for c in &self.components {
            if c.direction_rad != last_dir {
                br = self.bracket(c.direction_rad - slow_heading_rad);
                last_dir = c.direction_rad;
            }
            let (lo, hi, w) = br;
            let s = slow_x_m * c.cos_b + slow_y_m * c.sin_b;
            let arg = c.omega_rad_s * t_s + c.phase_rad - c.k_rad_m * s;
            let e = Complex64::from_polar(c.amplitude_m, arg);
            let (a, b) = (&c.excitation[lo], &c.excitation[hi]);
            for k in 0..6 {
                let x = a[k] * (1.0 - w) + b[k] * w;
                f[k] += (x * e).re;
            }
        }
        if t_s < self.ramp_s {
            let r = 0.5 * (1.0 - (PI * t_s / self.ramp_s).cos());
            for v in f.iter_mut() {
                *v *= r;
            }
        }
        f
    }
}
