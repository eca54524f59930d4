//! Frequency-domain motions of a Morison structure with iteratively
//! linearised drag, and the viscous drift force (Wahab 1974 §2.2–§2.5, §5;
//! seed A.3, A.6, A.7).
//!
//! Per element (a member segment, an end face or a footing) with load
//! directions d_j, lever arm c from G and t_j = Tᵀ d_j = (d_j, c × d_j):
//!
//! * added mass on the relative acceleration, A = Σ m_a,j t_j t_jᵀ (Wahab's
//!   p = ρ (π/4) D² Δl C_M per segment, normal to the axis),
//! * Froude–Krylov on the **full** vector (not projected, seed A.3):
//!   Tᵀ ρ Vol a_w, plus the wave pressure on the waterplane patches of the
//!   surface-piercing tubes, ρ g ∫ ζ dA with its moments (Wahab §2.4); the
//!   sum is the exact Froude–Krylov force on the mean wetted surface of each
//!   closed volume (the volume integral of −∇p closed by the waterplane),
//! * inertia excitation Σ m_a,j t_j (d_j·a_w) (so a fixed tube sees
//!   (1 + C_a) ρ Vol a_n: inertia coefficient 2 with C_a = 1),
//! * linearised drag B (a matrix in the element's load directions; diagonal
//!   except for [`Linearisation::Coupled`]) on the normal relative velocity:
//!   damping Σ_ij B_ij t_i t_jᵀ and excitation Σ_ij B_ij t_i (d_j·u_w).
//!
//! The axial direction of a tube carries Froude–Krylov only (Wahab §2.2:
//! axial drag and added mass neglected); an end face (heave plate) adds
//! axial added mass and drag where the user gives them.
//!
//! The motion equation [−ω²(M + A) + iω(B(b) + B_ext) + C + C_ext] X = F(b)
//! is solved by complex Gaussian elimination with partial pivoting. The
//! damping b depends on the response (Wahab: "the problem is solved
//! iteratively"): start from the fixed body, re-linearise on the computed
//! relative velocity (motion, orbital velocity, mass transport, current), and
//! repeat until the largest change of any element damping, relative to the
//! largest element damping, is below [`IterationSettings::tolerance`]. The
//! update is relaxed (b ← b + r (b_new − b)), with r halved whenever the
//! residual grows, and accelerated by Anderson mixing of depth
//! [`IterationSettings::anderson_depth`]. Each residual is kept in the
//! iteration history.
//!
//! Regular waves: v′ harmonic; the RAO depends on ζ_a. Irregular seas:
//! stochastic linearisation — one damping per element for the whole sea
//! state, from the Gaussian relative velocity whose covariance is the
//! spectral integral Σ_e = ∫ Re{H_e H_eᴴ} S dω over a frequency grid.
//!
//! The viscous drift force (Wahab §5) is the mean of the drag forces,
//! Σ_e Σ_j t_j ⟨F_j⟩: "quadratic mean" (the exact mean of the quadratic drag
//! for the linearised relative velocity) and Wahab's q·P·V_i (printed with
//! the opposite sign, see seed A.7). Both are moments about G; surge, sway
//! and yaw are Wahab's components.

use num_complex::Complex64;
use rayon::prelude::*;

use moorsim_core::SpectralDensity;
use moorsim_core::error::{Error, Result};

use crate::kinematics::{Current, LinearKinematics, stokes_depth_factor};
use crate::linearise::{Linearisation, LinearisedDrag, Oscillation, linearise};
use crate::structure::{Structure, Vec3, cross, dot};

pub type Matrix6 = [[f64; 6]; 6];
pub type CVector6 = [Complex64; 6];
/// Frequencies per warm-started chunk of [`MorisonModel::regular_sweep`].
pub const SWEEP_CHUNK: usize = 5;

/// The linear damping matrix of one element in its load directions, N·s/m.
pub type ElementDamping = [[f64; 3]; 3];

const ZERO: Complex64 = Complex64::new(0.0, 0.0);
const I: Complex64 = Complex64::new(0.0, 1.0);

/// Convergence control of the drag linearisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IterationSettings {
    /// Stop when max |Δb| / max b < tolerance.
    pub tolerance: f64,
    pub max_iterations: usize,
    /// Initial relaxation factor r ∈ (0, 1].
    pub relaxation: f64,
    /// Anderson acceleration depth (0: plain relaxed iteration).
    pub anderson_depth: usize,
}

impl Default for IterationSettings {
    fn default() -> Self {
        IterationSettings {
            tolerance: 1e-4,
            max_iterations: 200,
            relaxation: 1.0,
            anderson_depth: 4,
        }
    }
}

/// The iteration history of one linearisation.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct IterationHistory {
    /// Residual max |Δb|/max b after each iteration.
    pub residuals: Vec<f64>,
    pub converged: bool,
}

impl IterationHistory {
    pub fn iterations(&self) -> usize {
        self.residuals.len()
    }
    pub fn final_residual(&self) -> f64 {
        self.residuals.last().copied().unwrap_or(0.0)
    }
}

/// Per-element precomputed geometry: t_j = (d_j, c × d_j).
#[derive(Debug, Clone)]
pub(crate) struct ElementMap {
    pub(crate) n: usize,
    pub(crate) dirs: [Vec3; 3],
    pub(crate) t: [[f64; 6]; 3],
    pub(crate) lever: Vec3,
    pub(crate) z: f64,
    pub(crate) volume_m3: f64,
    pub(crate) added_mass_kg: [f64; 3],
    pub(crate) drag_factor: [f64; 3],
    pub(crate) isotropic: bool,
}

/// A structure ready for frequency-domain and time-domain solves.
#[derive(Debug, Clone)]
pub struct MorisonModel {
    pub structure: Structure,
    pub current: Current,
    /// Mooring (or other) linear stiffness and damping about G.
    pub external_stiffness: Matrix6,
    pub external_damping: Matrix6,
    pub linearisation: Linearisation,
    pub iteration: IterationSettings,
    /// Include the mass-transport velocity in the steady relative flow (Wahab: yes).
    pub include_mass_transport: bool,
    /// Drag of surface-piercing tubes in the time domain (the frequency
    /// domain always integrates to the mean waterline).
    pub stretching: crate::time_domain::Stretching,
    maps: Vec<ElementMap>,
    mass: Matrix6,
    added_mass: Matrix6,
    hydrostatic: Matrix6,
}

/// The response to one regular wave.
#[derive(Debug, Clone)]
pub struct RegularResponse {
    pub omega_rad_s: f64,
    pub heading_deg: f64,
    pub amplitude_m: f64,
    /// Motions per unit amplitude (m/m, rad/m), about G.
    pub rao: CVector6,
    /// Total excitation per unit amplitude (FK + inertia + linearised drag).
    pub excitation: CVector6,
    /// Froude–Krylov part (with the waterplane wave pressure) per unit amplitude.
    pub froude_krylov: CVector6,
    /// Linearised viscous damping about G.
    pub damping: Matrix6,
    /// Mean drag, quadratic mean (waves + current), N and N·m about G.
    pub mean_drift: [f64; 6],
    /// Wahab's linearised mean drag q P V_i (waves + current).
    pub wahab_drift: [f64; 6],
    pub history: IterationHistory,
    /// Element linearisations at convergence.
    pub elements: Vec<LinearisedDrag>,
}

impl RegularResponse {
    /// Mean power of the linearised drag on the oscillatory relative velocity, W.
    pub fn linear_drag_power_w(&self) -> f64 {
        self.elements.iter().map(|e| e.linear_power_w).sum()
    }
    /// Mean power of the quadratic drag on the same velocity, W.
    pub fn quadratic_drag_power_w(&self) -> f64 {
        self.elements.iter().map(|e| e.quadratic_power_w).sum()
    }
}

/// The response to an irregular sea (stochastic linearisation).
#[derive(Debug, Clone)]
pub struct IrregularResponse {
    /// Quadrature grid of the spectral integrals, rad/s.
    pub omega_rad_s: Vec<f64>,
    /// Transfer functions on that grid (per unit amplitude).
    pub transfer: Vec<CVector6>,
    /// Standard deviation of each motion, m or rad.
    pub sigma: [f64; 6],
    /// Mean drag (quadratic, Gaussian expectation), N, N·m about G.
    pub mean_drift: [f64; 6],
    pub wahab_drift: [f64; 6],
    pub damping: Matrix6,
    pub history: IterationHistory,
    pub elements: Vec<LinearisedDrag>,
    /// The element dampings b_j (for transfer functions at other frequencies).
    pub element_damping: Vec<ElementDamping>,
}

/// Frequency-independent kinematics of the elements for one wave.
struct WaveAtElements {
    omega: f64,
    /// Per element, per direction: d_j·u_w, d_j·a_w per unit amplitude.
    u: Vec<[Complex64; 3]>,
    /// Linear excitation (FK + waterplane + inertia) per unit amplitude.
    f_linear: CVector6,
    f_fk: CVector6,
}

impl MorisonModel {
    /// A model with no mooring, no current and the default linearisation.
    pub fn new(structure: Structure) -> MorisonModel {
        let cog = structure.mass.cog_m;
        let maps = structure
            .elements
            .iter()
            .map(|e| {
                let mut t = [[0.0; 6]; 3];
                for j in 0..e.n_dirs {
                    let d = e.dirs[j];
                    let m = cross(e.lever_m, d);
                    t[j] = [d[0], d[1], d[2], m[0], m[1], m[2]];
                }
                ElementMap {
                    n: e.n_dirs,
                    dirs: e.dirs,
                    t,
                    lever: e.lever_m,
                    z: e.centre_m[2],
                    volume_m3: e.volume_m3,
                    added_mass_kg: e.added_mass_kg,
                    drag_factor: e.drag_factor_kg_m,
                    isotropic: e.isotropic,
                }
            })
            .collect();
        let _ = cog;
        let mass = structure.mass_matrix();
        let added_mass = structure.added_mass();
        let hydrostatic = structure.hydrostatics().stiffness;
        MorisonModel {
            structure,
            current: Current::default(),
            external_stiffness: [[0.0; 6]; 6],
            external_damping: [[0.0; 6]; 6],
            linearisation: Linearisation::default(),
            iteration: IterationSettings::default(),
            include_mass_transport: true,
            stretching: Default::default(),
            maps,
            mass,
            added_mass,
            hydrostatic,
        }
    }

    pub fn mass_matrix(&self) -> Matrix6 {
        self.mass
    }
    pub fn added_mass(&self) -> Matrix6 {
        self.added_mass
    }
    pub fn hydrostatic_stiffness(&self) -> Matrix6 {
        self.hydrostatic
    }
    pub fn element_count(&self) -> usize {
        self.maps.len()
    }

    pub(crate) fn element_geometry(&self) -> &[ElementMap] {
        &self.maps
    }

    /// The linear (drag-free) excitation per unit amplitude and the water
    /// velocity per element and load direction, for one wave.
    pub(crate) fn linear_excitation_and_velocities(
        &self,
        kin: &LinearKinematics,
        _unused: &[[f64; 3]],
    ) -> (CVector6, Vec<[Complex64; 3]>) {
        let w = self.wave_at_elements(kin);
        (w.f_linear, w.u)
    }

    fn check_settings(&self) -> Result<()> {
        let s = &self.iteration;
        if !(s.tolerance > 0.0 && s.tolerance.is_finite()) {
            return Err(Error::invalid(
                "tolerance",
                format!("must be > 0, got {}", s.tolerance),
            ));
        }
        if !(s.relaxation > 0.0 && s.relaxation <= 1.0) {
            return Err(Error::invalid(
                "relaxation",
                format!("must be in (0, 1], got {}", s.relaxation),
            ));
        }
        if s.max_iterations == 0 {
            return Err(Error::invalid("max_iterations", "must be at least 1"));
        }
        if !(self.current.speed_m_s.is_finite() && self.current.speed_m_s >= 0.0) {
            return Err(Error::invalid("current speed_m_s", "must be finite and >= 0"));
        }
        Ok(())
    }

    /// Element kinematics and the linear (drag-free) excitation of one wave.
    fn wave_at_elements(&self, kin: &LinearKinematics) -> WaveAtElements {
        let rho = self.structure.water.rho_kg_m3;
        let g = self.structure.water.g_m_s2;
        let mut f_fk = [ZERO; 6];
        let mut f_in = [ZERO; 6];
        let mut u = Vec::with_capacity(self.maps.len());
        for m in &self.maps {
            let p = kin.at(m.lever[0], m.lever[1], m.z);
            // Full-vector FK: Tᵀ ρ Vol a.
            if m.volume_m3 > 0.0 {
                let a = p.acceleration;
                let s = rho * m.volume_m3;
                let r = m.lever;
                let fk = [a[0] * s, a[1] * s, a[2] * s];
                let mo = [
                    fk[2] * r[1] - fk[1] * r[2],
                    fk[0] * r[2] - fk[2] * r[0],
                    fk[1] * r[0] - fk[0] * r[1],
                ];
                for q in 0..3 {
                    f_fk[q] += fk[q];
                    f_fk[3 + q] += mo[q];
                }
            }
            let mut uj = [ZERO; 3];
            for j in 0..m.n {
                let d = m.dirs[j];
                let un = p.velocity[0] * d[0] + p.velocity[1] * d[1] + p.velocity[2] * d[2];
                let an = p.acceleration[0] * d[0] + p.acceleration[1] * d[1] + p.acceleration[2] * d[2];
                uj[j] = un;
                let s = an * m.added_mass_kg[j];
                for q in 0..6 {
                    f_in[q] += s * m.t[j][q];
                }
            }
            u.push(uj);
        }
        // Waterplane wave pressure ρ g ζ (linear expansion over each patch).
        let k = kin.wave_number_rad_m;
        let (sb, cb) = kin.heading_rad.sin_cos();
        for w in &self.structure.waterplane {
            let [x1, y1] = w.centre_rel_m;
            let e1 = Complex64::from_polar(1.0, -k * (x1 * cb + y1 * sb));
            let zx = -I * k * cb; // ∂ζ/∂x / ζ
            let zy = -I * k * sb;
            let rg = rho * g;
            let fz = e1 * (rg * w.area_m2);
            let int_y = e1 * rg * (w.area_m2 * y1 + zx * w.i_xy_m4 + zy * w.i_yy_m4);
            let int_x = e1 * rg * (w.area_m2 * x1 + zx * w.i_xx_m4 + zy * w.i_xy_m4);
            f_fk[2] += fz;
            f_fk[3] += int_y;
            f_fk[4] -= int_x;
        }
        let mut f_linear = [ZERO; 6];
        for q in 0..6 {
            f_linear[q] = f_fk[q] + f_in[q];
        }
        WaveAtElements {
            omega: kin.omega_rad_s,
            u,
            f_linear,
            f_fk,
        }
    }

    /// Steady relative water velocity at each element (current + mass
    /// transport), in its load directions.
    fn steady_velocity(&self, stokes: &[Vec3]) -> Vec<[f64; 3]> {
        let vc = self.current.velocity_m_s();
        self.maps
            .iter()
            .zip(stokes)
            .map(|(m, s)| {
                let v = [vc[0] + s[0], vc[1] + s[1], vc[2] + s[2]];
                let mut out = [0.0; 3];
                for j in 0..m.n {
                    out[j] = dot(v, m.dirs[j]);
                }
                out
            })
            .collect()
    }

    /// Damping matrix and drag excitation for the element dampings `b`:
    /// Σ_ij B_ij t_i t_jᵀ and Σ_ij B_ij t_i u_j.
    fn assemble(&self, b: &[ElementDamping], wave: &WaveAtElements) -> (Matrix6, CVector6) {
        let mut bm = [[0.0; 6]; 6];
        let mut f = [ZERO; 6];
        for ((m, bj), u) in self.maps.iter().zip(b).zip(&wave.u) {
            for i in 0..m.n {
                // s = Σ_j B_ij t_j (a row of B mapped to 6 DOF), fu = Σ_j B_ij u_j.
                let mut s = [0.0; 6];
                let mut fu = ZERO;
                let mut any = false;
                for j in 0..m.n {
                    let bb = bj[i][j];
                    if bb == 0.0 {
                        continue;
                    }
                    any = true;
                    for c in 0..6 {
                        s[c] += bb * m.t[j][c];
                    }
                    fu += u[j] * bb;
                }
                if !any {
                    continue;
                }
                let t = &m.t[i];
                for r in 0..6 {
                    if t[r] == 0.0 {
                        continue;
                    }
                    for c in 0..6 {
                        bm[r][c] += t[r] * s[c];
                    }
                    f[r] += fu * t[r];
                }
            }
        }
        (bm, f)
    }

    fn solve_motion(&self, omega: f64, damping: &Matrix6, force: &CVector6) -> Result<CVector6> {
        let mut z = [[ZERO; 6]; 6];
        for r in 0..6 {
            for c in 0..6 {
                z[r][c] = Complex64::new(
                    -omega * omega * (self.mass[r][c] + self.added_mass[r][c])
                        + self.hydrostatic[r][c]
                        + self.external_stiffness[r][c],
                    omega * (damping[r][c] + self.external_damping[r][c]),
                );
            }
        }
        moorsim_core::linalg::solve(&z, force).ok_or_else(|| {
            Error::invalid(
                "structure",
                format!("the motion equations are singular at ω = {omega} rad/s (no mass, restoring or damping in some DOF?)"),
            )
        })
    }

    /// Relative velocity amplitude (per unit wave amplitude) at element `e` in its directions.
    fn relative_velocity(
        &self,
        e: usize,
        wave_u: &[Complex64; 3],
        omega: f64,
        x: &CVector6,
    ) -> [Complex64; 3] {
        let m = &self.maps[e];
        let mut out = [ZERO; 3];
        for j in 0..m.n {
            let t = &m.t[j];
            let mut vb = ZERO;
            for q in 0..6 {
                vb += x[q] * t[q];
            }
            out[j] = wave_u[j] - I * omega * vb;
        }
        out
    }

    fn generalised(&self, per_element: &[LinearisedDrag], wahab: bool) -> [f64; 6] {
        let mut f = [0.0; 6];
        for (m, l) in self.maps.iter().zip(per_element) {
            for j in 0..m.n {
                let v = if wahab {
                    l.wahab_mean_drag_n[j]
                } else {
                    l.mean_drag_n[j]
                };
                for q in 0..6 {
                    f[q] += v * m.t[j][q];
                }
            }
        }
        f
    }

    /// Mean drag of the current alone (no waves), N and N·m about G.
    pub fn current_drag(&self) -> [f64; 6] {
        let stokes = vec![[0.0; 3]; self.maps.len()];
        let mean = self.steady_velocity(&stokes);
        let mut f = [0.0; 6];
        for (m, v) in self.maps.iter().zip(&mean) {
            let mag = v[..m.n].iter().map(|x| x * x).sum::<f64>().sqrt();
            for j in 0..m.n {
                let fj = m.drag_factor[j] * mag * v[j];
                for q in 0..6 {
                    f[q] += fj * m.t[j][q];
                }
            }
        }
        f
    }

    /// Solve one regular wave of amplitude `amplitude_m`.
    pub fn regular(&self, omega_rad_s: f64, heading_deg: f64, amplitude_m: f64) -> Result<RegularResponse> {
        self.regular_from(omega_rad_s, heading_deg, amplitude_m, None)
    }

    /// [`MorisonModel::regular`] with the iteration started from the element
    /// dampings `start` (e.g. the converged ones of a neighbouring frequency)
    /// instead of the fixed body's. The converged answer is the same to the
    /// iteration tolerance.
    pub fn regular_from(
        &self,
        omega_rad_s: f64,
        heading_deg: f64,
        amplitude_m: f64,
        start: Option<&[ElementDamping]>,
    ) -> Result<RegularResponse> {
        self.check_settings()?;
        moorsim_core::error::require_positive("amplitude_m", amplitude_m)?;
        let kin = LinearKinematics::new(omega_rad_s, heading_deg, &self.structure.water)?;
        let wave = self.wave_at_elements(&kin);
        let dir = kin.direction();
        let stokes: Vec<Vec3> = self
            .maps
            .iter()
            .map(|m| {
                let us = if self.include_mass_transport {
                    kin.stokes_drift_m_s(amplitude_m, m.z)
                } else {
                    0.0
                };
                [us * dir[0], us * dir[1], 0.0]
            })
            .collect();
        let mean = self.steady_velocity(&stokes);
        let zero_x = [ZERO; 6];
        // Elements in parallel (independent; the order of the collected
        // results, and so every number, does not depend on the threads).
        let lin_at = |x: &CVector6| -> Vec<LinearisedDrag> {
            (0..self.maps.len())
                .into_par_iter()
                .with_min_len(64)
                .map(|e| {
                    let m = &self.maps[e];
                    let mut u = self.relative_velocity(e, &wave.u[e], wave.omega, x);
                    for v in u.iter_mut() {
                        *v *= amplitude_m;
                    }
                    linearise(
                        self.linearisation,
                        m.n,
                        &m.drag_factor,
                        m.isotropic,
                        &mean[e],
                        Oscillation::Harmonic(&u),
                    )
                })
                .collect()
        };
        let (mut lins, mut b): (Vec<LinearisedDrag>, Vec<ElementDamping>) = match start {
            Some(b0) if b0.len() == self.maps.len() => (Vec::new(), b0.to_vec()),
            _ => {
                let l = lin_at(&zero_x);
                let b = l.iter().map(|l| l.damping_n_s_m).collect();
                (l, b)
            }
        };
        let mut history = IterationHistory::default();
        let mut update = DampingUpdate::new(
            &self.iteration,
            &self.maps,
            self.linearisation == Linearisation::Coupled,
        );
        let (mut damping, mut f_drag) = self.assemble(&b, &wave);
        let mut x = zero_x;
        for _ in 0..self.iteration.max_iterations {
            let mut force = wave.f_linear;
            for q in 0..6 {
                force[q] += f_drag[q];
            }
            x = self.solve_motion(omega_rad_s, &damping, &force)?;
            lins = lin_at(&x);
            let residual = update.step(&mut b, &lins, &mut history);
            if residual < self.iteration.tolerance {
                history.converged = true;
                break;
            }
            (damping, f_drag) = self.assemble(&b, &wave);
        }
        let mut excitation = wave.f_linear;
        for q in 0..6 {
            excitation[q] += f_drag[q];
        }
        Ok(RegularResponse {
            omega_rad_s,
            heading_deg,
            amplitude_m,
            rao: x,
            excitation,
            froude_krylov: wave.f_fk,
            damping,
            mean_drift: self.generalised(&lins, false),
            wahab_drift: self.generalised(&lins, true),
            history,
            elements: lins,
        })
    }

    /// Regular waves at many frequencies (in parallel).
    pub fn regular_sweep(
        &self,
        omegas: &[f64],
        heading_deg: f64,
        amplitude_m: f64,
    ) -> Result<Vec<RegularResponse>> {
        // Chunks of SWEEP_CHUNK neighbouring frequencies in parallel; within a
        // chunk each solve starts from the previous frequency's converged
        // dampings (fewer iterations). Fixed chunks: the same results on any
        // number of threads.
        let chunks: Vec<Vec<RegularResponse>> = omegas
            .par_chunks(SWEEP_CHUNK)
            .map(|ws| {
                let mut out: Vec<RegularResponse> = Vec::with_capacity(ws.len());
                for &w in ws {
                    let start: Option<Vec<ElementDamping>> = out
                        .last()
                        .map(|r| r.elements.iter().map(|l| l.damping_n_s_m).collect());
                    out.push(self.regular_from(w, heading_deg, amplitude_m, start.as_deref())?);
                }
                Ok(out)
            })
            .collect::<Result<_>>()?;
        Ok(chunks.into_iter().flatten().collect())
    }

    /// Transfer function per unit amplitude for given element dampings
    /// (the linear system once linearised).
    pub fn transfer_with_damping(
        &self,
        omega_rad_s: f64,
        heading_deg: f64,
        b: &[ElementDamping],
    ) -> Result<CVector6> {
        let kin = LinearKinematics::new(omega_rad_s, heading_deg, &self.structure.water)?;
        let wave = self.wave_at_elements(&kin);
        let (damping, f_drag) = self.assemble(b, &wave);
        let mut force = wave.f_linear;
        for q in 0..6 {
            force[q] += f_drag[q];
        }
        self.solve_motion(omega_rad_s, &damping, &force)
    }

    /// Stochastic linearisation in a long-crested irregular sea travelling
    /// towards `heading_deg`, with `n_omega` quadrature frequencies over the
    /// spectrum's band.
    pub fn irregular(
        &self,
        spectrum: &dyn SpectralDensity,
        heading_deg: f64,
        n_omega: usize,
    ) -> Result<IrregularResponse> {
        self.check_settings()?;
        if n_omega < 8 {
            return Err(Error::invalid(
                "quadrature_frequencies",
                format!("need at least 8, got {n_omega}"),
            ));
        }
        let (lo, hi) = moorsim_waves::spectrum::energy_band_rad_s(spectrum, 1e-4)?;
        let lo = lo.max(1e-3);
        let dw = (hi - lo) / (n_omega - 1) as f64;
        let omegas: Vec<f64> = (0..n_omega).map(|i| lo + dw * i as f64).collect();
        let weights: Vec<f64> = omegas
            .iter()
            .enumerate()
            .map(|(i, &w)| {
                let end = if i == 0 || i == n_omega - 1 { 0.5 } else { 1.0 };
                spectrum.density(w) * dw * end
            })
            .collect();
        let waves: Vec<(LinearKinematics, WaveAtElements)> = omegas
            .par_iter()
            .map(|&w| {
                let kin = LinearKinematics::new(w, heading_deg, &self.structure.water)?;
                let wave = self.wave_at_elements(&kin);
                Ok((kin, wave))
            })
            .collect::<Result<_>>()?;
        // Mass transport of the sea: Σ 2 ω k f(z) S Δω.
        let dir = waves[0].0.direction();
        let stokes: Vec<Vec3> = self
            .maps
            .iter()
            .map(|m| {
                let us: f64 = if self.include_mass_transport {
                    waves
                        .iter()
                        .zip(&weights)
                        .map(|((k, _), s)| {
                            2.0 * k.omega_rad_s
                                * k.wave_number_rad_m
                                * stokes_depth_factor(k.wave_number_rad_m, m.z, k.depth)
                                * s
                        })
                        .sum()
                } else {
                    0.0
                };
                [us * dir[0], us * dir[1], 0.0]
            })
            .collect();
        let mean = self.steady_velocity(&stokes);
        let ne = self.maps.len();
        // Covariances for the element dampings b (and the transfer functions).
        let covariances = |b: &[ElementDamping]| -> Result<SpectralPass> {
            let per: Vec<(CVector6, Vec<[[f64; 3]; 3]>)> = waves
                .par_iter()
                .zip(&weights)
                .map(|((_, wave), &s)| {
                    let (damping, f_drag) = self.assemble(b, wave);
                    let mut force = wave.f_linear;
                    for q in 0..6 {
                        force[q] += f_drag[q];
                    }
                    let x = self.solve_motion(wave.omega, &damping, &force)?;
                    let mut cov = vec![[[0.0; 3]; 3]; ne];
                    for e in 0..ne {
                        let u = self.relative_velocity(e, &wave.u[e], wave.omega, &x);
                        let n = self.maps[e].n;
                        for r in 0..n {
                            for c in 0..n {
                                cov[e][r][c] = s * (u[r] * u[c].conj()).re;
                            }
                        }
                    }
                    Ok((x, cov))
                })
                .collect::<Result<_>>()?;
            let mut total = vec![[[0.0; 3]; 3]; ne];
            let mut transfer = Vec::with_capacity(per.len());
            for (x, cov) in per {
                for e in 0..ne {
                    for r in 0..3 {
                        for c in 0..3 {
                            total[e][r][c] += cov[e][r][c];
                        }
                    }
                }
                transfer.push(x);
            }
            let (damping, _) = self.assemble(b, &waves[0].1);
            Ok((total, transfer, damping))
        };
        let lin_of = |cov: &[[[f64; 3]; 3]]| -> Vec<LinearisedDrag> {
            cov.par_iter()
                .enumerate()
                .map(|(e, c)| {
                    let m = &self.maps[e];
                    linearise(
                        self.linearisation,
                        m.n,
                        &m.drag_factor,
                        m.isotropic,
                        &mean[e],
                        Oscillation::Gaussian(c),
                    )
                })
                .collect()
        };
        // Start from the fixed body.
        let fixed: Vec<[[f64; 3]; 3]> = (0..ne)
            .map(|e| {
                let mut c = [[0.0; 3]; 3];
                for ((_, wave), &s) in waves.iter().zip(&weights) {
                    let u = wave.u[e];
                    for r in 0..3 {
                        for q in 0..3 {
                            c[r][q] += s * (u[r] * u[q].conj()).re;
                        }
                    }
                }
                c
            })
            .collect();
        let mut lins = lin_of(&fixed);
        let mut b: Vec<ElementDamping> = lins.iter().map(|l| l.damping_n_s_m).collect();
        let mut history = IterationHistory::default();
        let mut update = DampingUpdate::new(
            &self.iteration,
            &self.maps,
            self.linearisation == Linearisation::Coupled,
        );
        let mut transfer = Vec::new();
        let mut damping = [[0.0; 6]; 6];
        for _ in 0..self.iteration.max_iterations {
            let (cov, tr, dm) = covariances(&b)?;
            transfer = tr;
            damping = dm;
            lins = lin_of(&cov);
            let residual = update.step(&mut b, &lins, &mut history);
            if residual < self.iteration.tolerance {
                history.converged = true;
                break;
            }
        }
        let mut sigma = [0.0; 6];
        for (x, &s) in transfer.iter().zip(&weights) {
            for q in 0..6 {
                sigma[q] += x[q].norm_sqr() * s;
            }
        }
        for s in &mut sigma {
            *s = s.sqrt();
        }
        Ok(IrregularResponse {
            omega_rad_s: omegas,
            transfer,
            sigma,
            mean_drift: self.generalised(&lins, false),
            wahab_drift: self.generalised(&lins, true),
            damping,
            history,
            elements: lins,
            element_damping: b,
        })
    }
}

/// Element covariances, transfer functions and damping of one spectral pass.
type SpectralPass = (Vec<[[f64; 3]; 3]>, Vec<CVector6>, Matrix6);

/// The update of the element dampings between iterations: relaxed fixed
/// point b ← b + r (Φ(b) − b), with r halved whenever the residual grows,
/// accelerated by Anderson mixing (Walker & Ni 2011, "Anderson acceleration
/// for fixed-point iterations", SIAM J. Numer. Anal. 49(4), type II):
/// with the last m differences ΔF of the residuals f = Φ(b) − b and ΔG of
/// Φ(b), γ = argmin ‖f − ΔF γ‖₂ and b ← Φ(b) − ΔG γ − (1 − r)(f − ΔF γ).
/// An accelerated step that makes a diagonal damping negative, or a growing
/// residual, restarts the history with a plain relaxed step.
struct DampingUpdate {
    /// The (element, i, j) entries that can be non-zero.
    entries: Vec<(usize, usize, usize)>,
    relax: f64,
    depth: usize,
    last: Option<(Vec<f64>, Vec<f64>)>,
    df: std::collections::VecDeque<Vec<f64>>,
    dg: std::collections::VecDeque<Vec<f64>>,
}

impl DampingUpdate {
    fn new(settings: &IterationSettings, maps: &[ElementMap], coupled: bool) -> DampingUpdate {
        let mut entries = Vec::new();
        for (e, m) in maps.iter().enumerate() {
            for i in 0..m.n {
                for j in 0..m.n {
                    if coupled || i == j {
                        entries.push((e, i, j));
                    }
                }
            }
        }
        DampingUpdate {
            entries,
            relax: settings.relaxation,
            depth: settings.anderson_depth,
            last: None,
            df: Default::default(),
            dg: Default::default(),
        }
    }

    /// Residual max|Φ(b) − b|/max|Φ(b)| over all matrix entries; record it and update b.
    fn step(
        &mut self,
        b: &mut [ElementDamping],
        lins: &[LinearisedDrag],
        history: &mut IterationHistory,
    ) -> f64 {
        let mut x: Vec<f64> = self.entries.iter().map(|&(e, i, j)| b[e][i][j]).collect();
        let g: Vec<f64> = self
            .entries
            .iter()
            .map(|&(e, i, j)| lins[e].damping_n_s_m[i][j])
            .collect();
        let f: Vec<f64> = g.iter().zip(x.iter()).map(|(g, x)| g - x).collect();
        let b_ref = g.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let diff = f.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let residual = if b_ref > 0.0 { diff / b_ref } else { 0.0 };
        let grew = history.residuals.last().is_some_and(|&r| residual > r);
        history.residuals.push(residual);
        if grew {
            self.relax = (self.relax * 0.5).max(0.05);
            self.df.clear();
            self.dg.clear();
        }
        if let Some((f_old, g_old)) = self.last.take()
            && self.depth > 0
            && !grew
        {
            self.df
                .push_back(f.iter().zip(&f_old).map(|(a, b)| a - b).collect());
            self.dg
                .push_back(g.iter().zip(&g_old).map(|(a, b)| a - b).collect());
            if self.df.len() > self.depth {
                self.df.pop_front();
                self.dg.pop_front();
            }
        }
        let r = self.relax;
        let mut plain = true;
        if !self.df.is_empty()
            && let Some(gamma) = least_squares(&self.df, &f)
        {
            let mut next = vec![0.0; x.len()];
            for i in 0..x.len() {
                let mut gi = g[i];
                let mut fi = f[i];
                for (c, gm) in gamma.iter().enumerate() {
                    gi -= gm * self.dg[c][i];
                    fi -= gm * self.df[c][i];
                }
                next[i] = gi - (1.0 - r) * fi;
            }
            // Keep the diagonal dampings non-negative.
            let ok = self
                .entries
                .iter()
                .zip(&next)
                .all(|(&(_, i, j), v)| v.is_finite() && (i != j || *v >= 0.0));
            if ok {
                x.copy_from_slice(&next);
                plain = false;
            } else {
                self.df.clear();
                self.dg.clear();
            }
        }
        if plain {
            for i in 0..x.len() {
                x[i] += r * f[i];
            }
        }
        for (&(e, i, j), v) in self.entries.iter().zip(&x) {
            b[e][i][j] = *v;
        }
        self.last = Some((f, g));
        residual
    }
}

/// γ minimising ‖f − Σ_c γ_c ΔF_c‖₂ (normal equations with a small ridge;
/// the history is at most a few columns).
fn least_squares(df: &std::collections::VecDeque<Vec<f64>>, f: &[f64]) -> Option<Vec<f64>> {
    let m = df.len();
    let mut a = vec![vec![0.0; m]; m];
    let mut rhs = vec![0.0; m];
    for p in 0..m {
        for q in p..m {
            let v: f64 = df[p].iter().zip(&df[q]).map(|(x, y)| x * y).sum();
            a[p][q] = v;
            a[q][p] = v;
        }
        rhs[p] = df[p].iter().zip(f).map(|(x, y)| x * y).sum();
    }
    let scale = (0..m).map(|p| a[p][p]).fold(0.0f64, f64::max);
    if !(scale > 0.0) {
        return None;
    }
    for p in 0..m {
        a[p][p] += 1e-10 * scale;
    }
    gauss_solve(a, rhs)
}

/// Dense Gaussian elimination with partial pivoting for a small real system.
fn gauss_solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if !(a[piv][col].abs() > 0.0) {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        for r in col + 1..n {
            let factor = a[r][col] / a[col][col];
            for c in col..n {
                a[r][c] -= factor * a[col][c];
            }
            b[r] -= factor * b[col];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|c| a[r][c] * x[c]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}
