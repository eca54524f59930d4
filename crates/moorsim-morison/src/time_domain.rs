//! Time-domain check of the linearisation: the same structure, the same
//! linear wave kinematics at the elements' mean positions, the same added
//! mass, Froude–Krylov, hydrostatics and moorings — but the full quadratic
//! drag on the relative velocity, F_j = k_j |v| v_j with
//! v = current + mass transport + u_w(t) − body velocity (Wahab §2.3 before
//! linearisation). The only difference from [`crate::frequency`] is the drag
//! law, so comparing the two shows where the linearisation holds.
//!
//! The 12-state system y = (X, Ẋ) is
//! (M + A) Ẍ = F_lin(t) + F_drag(t, Ẋ) − (C + C_ext) X − B_ext Ẋ,
//! integrated with `moorsim-sim`'s RK4 or Dormand–Prince 5(4)
//! ([`moorsim_core::integrator`]). The wave is a sum of components
//! ζ(t) = Σ ζ_i cos(ω_i t + ε_i) at G's vertical (regular: one component;
//! irregular: a seeded `moorsim-waves` synthesis), all travelling towards
//! one heading.

use num_complex::Complex64;

use moorsim_core::error::{Error, Result};
use moorsim_core::integrator::{Method, integrate_uniform};
use moorsim_waves::WaveComponents;

use moorsim_core::WaterDepth;

use crate::frequency::MorisonModel;
use crate::kinematics::{LinearKinematics, depth_functions, stokes_depth_factor};
use crate::structure::{ElementKind, Member, Vec3, add, cross, dot, norm, scale, sub};

/// How the drag of a surface-piercing tube follows the instantaneous free
/// surface ζ(t) (at the point where its axis meets z = 0) in the time domain.
/// Only the drag is stretched: Froude–Krylov, added mass and restoring stay
/// linear, to the mean waterline, as in the frequency domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Stretching {
    /// Loads to the mean waterline z = 0, kinematics at the elements' mean
    /// positions: the frequency-domain model (default; Wahab's choice).
    #[default]
    MeanWaterline,
    /// Wetted to z = ζ, the linear profile stretched so that its surface value
    /// applies at ζ (Wheeler 1970, J. Petroleum Technology 22(3); DNV-RP-C205
    /// (2021) §3.2.3): u(z) = u_lin(z′), z′ = (z − ζ) h/(h + ζ) (deep: z − ζ).
    Wheeler,
    /// Wetted to z = ζ; linear kinematics below z = 0 and their linear
    /// extrapolation above it, u(z) = u_lin(0) + z ∂u_lin/∂z(0) (DNV-RP-C205
    /// (2021) §3.2.3).
    LinearExtrapolation,
}

/// Midpoint sub-segments of the wetted part above z = 0.
const SPLASH_SUBSEGMENTS: usize = 4;

/// A tube through the mean waterline, for the stretched drag.
struct PiercingTube {
    /// Its segment elements and their (bottom, top) heights, m.
    elements: Vec<(usize, f64, f64)>,
    /// Where the axis meets z = 0 (body axes, m) and the unit axis pointing up.
    waterline_point: Vec3,
    axis_up: Vec3,
    /// The two normal load directions.
    dirs: [Vec3; 2],
    /// ½ ρ C_D D per unit axial length, kg/m².
    k_per_m: f64,
    /// Height of the tube's upper end, m.
    z_top: f64,
}

fn piercing_tubes(model: &MorisonModel) -> Vec<PiercingTube> {
    let st = &model.structure;
    let cog = st.mass.cog_m;
    let rho = st.water.rho_kg_m3;
    st.waterplane
        .iter()
        .filter_map(|w| {
            let Member::Tube(t) = &st.members[w.member] else {
                return None;
            };
            let mut e = sub(t.end_b_m, t.end_a_m);
            let len = norm(e);
            e = scale(e, 1.0 / len);
            if e[2] < 0.0 {
                e = scale(e, -1.0);
            }
            let area = std::f64::consts::PI * t.diameter_m * t.diameter_m / 4.0;
            let mut elements = Vec::new();
            let mut dirs = [[0.0; 3]; 2];
            for (i, el) in st.elements.iter().enumerate() {
                if el.kind == ElementKind::TubeSegment && el.source == w.member {
                    let dl = el.volume_m3 / area;
                    let half = 0.5 * dl * e[2];
                    elements.push((i, el.centre_m[2] - half, el.centre_m[2] + half));
                    dirs = [el.dirs[0], el.dirs[1]];
                }
            }
            Some(PiercingTube {
                elements,
                waterline_point: [w.centre_rel_m[0] + cog[0], w.centre_rel_m[1] + cog[1], 0.0],
                axis_up: e,
                dirs,
                k_per_m: 0.5 * rho * t.drag_coefficient * t.diameter_m,
                z_top: t.end_a_m[2].max(t.end_b_m[2]),
            })
        })
        .collect()
}

/// Output of a time-domain run.
#[derive(Debug, Clone)]
pub struct TimeDomainRecord {
    pub output_step_s: f64,
    /// Motions X (m, rad) at each output time (t = k·Δt).
    pub motions: Vec<[f64; 6]>,
    /// Generalised drag force at each output time, N, N·m about G.
    pub drag: Vec<[f64; 6]>,
    /// Mean power dissipated by the drag on the oscillatory relative
    /// velocity over the analysed part, W.
    pub mean_drag_power_w: f64,
    /// Index of the first sample after the transient.
    pub first_sample: usize,
}

impl TimeDomainRecord {
    /// Mean of the drag after the transient.
    pub fn mean_drag(&self) -> [f64; 6] {
        let mut m = [0.0; 6];
        let n = (self.drag.len() - self.first_sample) as f64;
        for d in &self.drag[self.first_sample..] {
            for q in 0..6 {
                m[q] += d[q] / n;
            }
        }
        m
    }

    /// Standard deviation of each motion after the transient.
    pub fn motion_sigma(&self) -> [f64; 6] {
        let xs = &self.motions[self.first_sample..];
        let n = xs.len() as f64;
        let mut out = [0.0; 6];
        for q in 0..6 {
            let mean = xs.iter().map(|x| x[q]).sum::<f64>() / n;
            out[q] = (xs.iter().map(|x| (x[q] - mean).powi(2)).sum::<f64>() / n).sqrt();
        }
        out
    }

    /// Complex amplitude of each motion at frequency ω after the transient
    /// (least-squares Fourier coefficient; use a whole number of periods).
    pub fn harmonic(&self, omega_rad_s: f64) -> [Complex64; 6] {
        let xs = &self.motions[self.first_sample..];
        let n = xs.len() as f64;
        let mut out = [Complex64::new(0.0, 0.0); 6];
        for (k, x) in xs.iter().enumerate() {
            let t = (self.first_sample + k) as f64 * self.output_step_s;
            let e = Complex64::from_polar(2.0 / n, -omega_rad_s * t);
            for q in 0..6 {
                out[q] += e * x[q];
            }
        }
        out
    }
}

/// Integrate the structure in the waves `sea` travelling towards
/// `heading_deg` for `samples` output steps of `output_step_s`, starting
/// from rest; statistics skip `transient_s`.
pub fn simulate(
    model: &MorisonModel,
    sea: &WaveComponents,
    heading_deg: f64,
    output_step_s: f64,
    samples: usize,
    transient_s: f64,
    method: &Method,
) -> Result<TimeDomainRecord> {
    simulate_from(
        model,
        sea,
        heading_deg,
        output_step_s,
        samples,
        transient_s,
        method,
        [0.0; 12],
    )
}

/// [`simulate`] from a given initial state (X, Ẋ), e.g. the frequency-domain
/// solution at t = 0 to shorten the start-up transient.
#[allow(clippy::too_many_arguments)]
pub fn simulate_from(
    model: &MorisonModel,
    sea: &WaveComponents,
    heading_deg: f64,
    output_step_s: f64,
    samples: usize,
    transient_s: f64,
    method: &Method,
    initial_state: [f64; 12],
) -> Result<TimeDomainRecord> {
    if sea.is_empty() {
        return Err(Error::invalid("waves", "no wave components"));
    }
    let ne = model.element_count();
    let nc = sea.len();
    let water = model.structure.water;
    // Per component: excitation (linear part) and element velocities, times ζ_i e^{iε_i}.
    let mut f_lin = Vec::with_capacity(nc);
    let mut vel = vec![Complex64::new(0.0, 0.0); ne * 3 * nc];
    let mut omegas = Vec::with_capacity(nc);
    let mut stokes = vec![0.0; ne];
    let mut dir = [0.0; 3];
    let zeros = vec![[0.0; 3]; ne];
    let maps = model.element_geometry();
    for (i, c) in sea.components.iter().enumerate() {
        let kin = LinearKinematics::new(c.omega_rad_s, heading_deg, &water)?;
        dir = kin.direction();
        let a = Complex64::from_polar(c.amplitude_m, c.phase_rad);
        let (f, u) = model.linear_excitation_and_velocities(&kin, &zeros);
        f_lin.push(f.map(|x| x * a));
        for e in 0..ne {
            for j in 0..3 {
                vel[(e * 3 + j) * nc + i] = u[e][j] * a;
            }
            if model.include_mass_transport {
                stokes[e] += c.omega_rad_s
                    * kin.wave_number_rad_m
                    * c.amplitude_m
                    * c.amplitude_m
                    * stokes_depth_factor(kin.wave_number_rad_m, maps[e].z, kin.depth);
            }
        }
        omegas.push(c.omega_rad_s);
    }
    let vc = model.current.velocity_m_s();
    let steady: Vec<[f64; 3]> = (0..ne)
        .map(|e| {
            let v = [vc[0] + stokes[e] * dir[0], vc[1] + stokes[e] * dir[1], 0.0];
            let mut out = [0.0; 3];
            for j in 0..maps[e].n {
                out[j] = dot(v, maps[e].dirs[j]);
            }
            out
        })
        .collect();
    // (M + A)⁻¹ and the stiffness.
    let m = model.mass_matrix();
    let a = model.added_mass();
    let mut inv = [[0.0; 6]; 6];
    for col in 0..6 {
        let mut z = [[0.0; 6]; 6];
        for r in 0..6 {
            for c in 0..6 {
                z[r][c] = m[r][c] + a[r][c];
            }
        }
        let mut rhs = [0.0; 6];
        rhs[col] = 1.0;
        let x = moorsim_core::linalg::solve(&z, &rhs)
            .ok_or_else(|| Error::invalid("structure", "M + A is singular"))?;
        inv.iter_mut().zip(x).for_each(|(row, v)| row[col] = v);
    }
    let mut stiff = model.hydrostatic_stiffness();
    for r in 0..6 {
        for c in 0..6 {
            stiff[r][c] += model.external_stiffness[r][c];
        }
    }
    let ext_b = model.external_damping;
    // Stretched drag of the surface-piercing tubes (their elements leave the
    // mean-waterline loop below).
    let piercing = match model.stretching {
        Stretching::MeanWaterline => Vec::new(),
        _ => piercing_tubes(model),
    };
    let mut stretched = vec![false; ne];
    for p in &piercing {
        for &(e, _, _) in &p.elements {
            stretched[e] = true;
        }
    }
    let cog = model.structure.mass.cog_m;
    let (sb, cb) = heading_deg.to_radians().sin_cos();
    let wave_numbers: Vec<f64> = omegas
        .iter()
        .map(|&w| LinearKinematics::new(w, heading_deg, &water).map(|k| k.wave_number_rad_m))
        .collect::<Result<_>>()?;
    let amplitudes: Vec<Complex64> = sea
        .components
        .iter()
        .map(|c| Complex64::from_polar(c.amplitude_m, c.phase_rad))
        .collect();
    let stretching = model.stretching;
    // Water velocity at body point p (relative to G's vertical for the phase)
    // with the free surface at ζ, for the stretching rule.
    let water_velocity = |p: Vec3, zeta: f64, phases: &[Complex64]| -> Vec3 {
        let mut u = [0.0; 3];
        let (x, y) = (p[0] - cog[0], p[1] - cog[1]);
        for i in 0..nc {
            let k = wave_numbers[i];
            let (fh, fv) = match stretching {
                Stretching::Wheeler => {
                    let zs = match water.depth {
                        WaterDepth::Infinite => p[2] - zeta,
                        WaterDepth::Finite(h) => (p[2] - zeta) * h / (h + zeta),
                    };
                    let (fh, fv, _) = depth_functions(k, zs.min(0.0), water.depth);
                    (fh, fv)
                }
                _ => {
                    let (fh, fv, _) = depth_functions(k, p[2].min(0.0), water.depth);
                    if p[2] > 0.0 {
                        (fh + p[2] * k * fv, fv + p[2] * k * fh)
                    } else {
                        (fh, fv)
                    }
                }
            };
            let c =
                amplitudes[i] * omegas[i] * Complex64::from_polar(1.0, -k * (x * cb + y * sb)) * phases[i];
            u[0] += c.re * fh * cb;
            u[1] += c.re * fh * sb;
            u[2] -= c.im * fv;
        }
        u
    };
    let surface = |p: Vec3, phases: &[Complex64]| -> f64 {
        let (x, y) = (p[0] - cog[0], p[1] - cog[1]);
        (0..nc)
            .map(|i| {
                (amplitudes[i] * Complex64::from_polar(1.0, -wave_numbers[i] * (x * cb + y * sb)) * phases[i])
                    .re
            })
            .sum()
    };
    let current_vec = model.current.velocity_m_s();
    // Drag (generalised force) and the power on the oscillatory velocity.
    let drag_at = |t: f64, xd: &[f64]| -> ([f64; 6], f64, Vec<Complex64>) {
        let phases: Vec<Complex64> = omegas.iter().map(|w| Complex64::from_polar(1.0, w * t)).collect();
        let mut f = [0.0; 6];
        let mut power = 0.0;
        for tube in &piercing {
            let zeta = surface(tube.waterline_point, &phases);
            // Wetted pieces: (centre height, axial length, steady flow from element e).
            let mut pieces: Vec<(f64, f64, usize)> =
                Vec::with_capacity(tube.elements.len() + SPLASH_SUBSEGMENTS);
            for &(e, z_lo, z_hi) in &tube.elements {
                let top = zeta.min(z_hi);
                if top > z_lo {
                    pieces.push((0.5 * (z_lo + top), (top - z_lo) / tube.axis_up[2], e));
                }
            }
            let splash_top = zeta.min(tube.z_top);
            if splash_top > 0.0
                && let Some(&(e_top, _, _)) = tube.elements.last()
            {
                let dz = splash_top / SPLASH_SUBSEGMENTS as f64;
                for j in 0..SPLASH_SUBSEGMENTS {
                    pieces.push(((j as f64 + 0.5) * dz, dz / tube.axis_up[2], e_top));
                }
            }
            for (zc, length, e) in pieces {
                let p = add(tube.waterline_point, scale(tube.axis_up, zc / tube.axis_up[2]));
                let lever = sub(p, cog);
                let uw = water_velocity(p, zeta, &phases);
                let body = add([xd[0], xd[1], xd[2]], cross([xd[3], xd[4], xd[5]], lever));
                let st = [
                    current_vec[0] + stokes[e] * dir[0],
                    current_vec[1] + stokes[e] * dir[1],
                    0.0,
                ];
                let mut v = [0.0; 2];
                let mut vp = [0.0; 2];
                for j in 0..2 {
                    let d = tube.dirs[j];
                    vp[j] = dot(d, sub(uw, body));
                    v[j] = dot(d, st) + vp[j];
                }
                let mag = (v[0] * v[0] + v[1] * v[1]).sqrt();
                let k = tube.k_per_m * length;
                for j in 0..2 {
                    let fj = k * mag * v[j];
                    power += fj * vp[j];
                    let fv = scale(tube.dirs[j], fj);
                    let mo = cross(lever, fv);
                    for q in 0..3 {
                        f[q] += fv[q];
                        f[3 + q] += mo[q];
                    }
                }
            }
        }
        for e in 0..ne {
            if stretched[e] {
                continue;
            }
            let g = &maps[e];
            let mut v = [0.0; 3];
            let mut vp = [0.0; 3];
            let mut mag2 = 0.0;
            for j in 0..g.n {
                let row = &vel[(e * 3 + j) * nc..(e * 3 + j + 1) * nc];
                let mut uw = 0.0;
                for (c, p) in row.iter().zip(&phases) {
                    uw += c.re * p.re - c.im * p.im;
                }
                let mut vb = 0.0;
                for q in 0..6 {
                    vb += g.t[j][q] * xd[q];
                }
                vp[j] = uw - vb;
                v[j] = steady[e][j] + vp[j];
                mag2 += v[j] * v[j];
            }
            let mag = mag2.sqrt();
            for j in 0..g.n {
                let fj = g.drag_factor[j] * mag * v[j];
                power += fj * vp[j];
                for q in 0..6 {
                    f[q] += fj * g.t[j][q];
                }
            }
        }
        (f, power, phases)
    };
    let rhs = |t: f64, y: &[f64; 12]| -> [f64; 12] {
        let (drag, _, phases) = drag_at(t, &y[6..]);
        let mut force = drag;
        for (fl, p) in f_lin.iter().zip(&phases) {
            for q in 0..6 {
                force[q] += fl[q].re * p.re - fl[q].im * p.im;
            }
        }
        for r in 0..6 {
            for c in 0..6 {
                force[r] -= stiff[r][c] * y[c] + ext_b[r][c] * y[6 + c];
            }
        }
        let mut out = [0.0; 12];
        for q in 0..6 {
            out[q] = y[6 + q];
            out[6 + q] = (0..6).map(|c| inv[q][c] * force[c]).sum();
        }
        out
    };
    let sol = integrate_uniform(&rhs, 0.0, initial_state, output_step_s, samples, method)?;
    let mut motions = Vec::with_capacity(samples);
    let mut drag = Vec::with_capacity(samples);
    let first_sample = ((transient_s / output_step_s).ceil() as usize).min(samples.saturating_sub(1));
    let mut power = 0.0;
    for (k, y) in sol.states.iter().enumerate() {
        let (f, p, _) = drag_at(sol.time_s(k), &y[6..]);
        motions.push([y[0], y[1], y[2], y[3], y[4], y[5]]);
        drag.push(f);
        if k >= first_sample {
            power += p;
        }
    }
    let n = (samples - first_sample) as f64;
    Ok(TimeDomainRecord {
        output_step_s,
        motions,
        drag,
        mean_drag_power_w: power / n,
        first_sample,
    })
}
