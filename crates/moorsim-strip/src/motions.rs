//! Ship motions by strip theory (Salvesen, Tuck & Faltinsen 1970, "Ship
//! motions and sea loads", Trans. SNAME 78, without transom terms; Tasai 1974
//! eqs. 4–8 and the reconstructed Table 1 of the seed extraction §B.2).
//!
//! - Encounter frequency ω_e = ω − K U cos β (β = wave direction towards, from
//!   body x; = Tasai eq. 4 with χ = 180° − β).
//! - Sectional coefficients of each station come from the Frank method on a
//!   grid of encounter frequencies (linear interpolation between grid points;
//!   |ω_e| below the grid is clamped to its first point and noted).
//! - Heave–pitch and sway–roll–yaw by the STF integrals (with the forward-speed
//!   terms U A⁰, U B⁰/ω_e², U² …/ω_e²); surge by Froude–Krylov only (Tasai
//!   eq. 6); the six equations are solved together with the rigid-body mass
//!   matrix about the origin (x = 0, waterline, centreline).
//! - Exciting forces: Froude–Krylov + diffraction (Haskind form, STF eq. 36),
//!   F5 = −∫[x(f3 + h3) + (U/iω_e) h3] dx, F6 = ∫[x(f2 + h2) + (U/iω_e) h2] dx.
//! - Roll: potential damping plus a viscous equivalent linear damping (user
//!   fraction of critical or a value in N·m·s/rad).
//! - Vertical shear and bending moment along the hull from the sectional
//!   forces of the relative-motion form (D/Dt = iω_e − U ∂/∂x) with the mass
//!   distribution m(x) = ρS(x) (weight follows buoyancy), plus the distributed
//!   pitch moment of the terms vertical sectional forces do not carry (the
//!   horizontal inertia of the mass at the height of G and the ρg∇z_B − mgz_G
//!   part of C55), so that shear and moment vanish at both ends at zero speed.
//! - Added resistance by Gerritsma & Beukelman (1972):
//!   R_aw = −(K cos β / 2|ω_e|) ∫ (b33 − U da33/dx) |V_z|² dx, V_z the vertical
//!   velocity of the section relative to the (Smith-reduced, e^{−K T_m}) wave.

use num_complex::Complex64;

use moorsim_core::error::{Error, Result};
use moorsim_core::quadrature::trapezoid;
use moorsim_hydro::hydro_db::{HeadingFrequencyTable, HydroDb, Matrix6, MeanDriftTable, ZERO6};

use crate::frank::{self, SectionSolution, solve_complex};
use crate::hull::{Hull, Hydrostatics, Layout};
use crate::ikeda::{self, IkedaComponents, IkedaRoll};

/// Sectional (added mass, damping), modes sway, heave, roll.
type SectionCoefficients = ([[f64; 3]; 3], [[f64; 3]; 3]);

/// Numerical settings of the strip calculation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripSettings {
    pub rho_kg_m3: f64,
    pub g_m_s2: f64,
    /// Panels on the half contour of a monohull section (a demihull gets twice as many).
    pub panels_per_half: usize,
    /// Points of the encounter-frequency grid of the sectional coefficients.
    pub n_encounter: usize,
    pub omega_e_min_rad_s: f64,
    pub omega_e_max_rad_s: f64,
    /// Worker threads for the section solutions.
    pub threads: usize,
    /// Remove the irregular frequencies of the Frank method by the interior
    /// water line lid ([`frank::solve_with_lid`]).
    pub irregular_frequency_removal: bool,
}

/// Mass properties: G at (LCB, 0, `vcg_m`) (z up from the waterline); radii
/// of gyration about G (m). `None` pitch/yaw radii are computed from the mass
/// distribution m(x) = ρS(x).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    pub vcg_m: f64,
    pub roll_gyradius_m: f64,
    pub pitch_gyradius_m: Option<f64>,
    pub yaw_gyradius_m: Option<f64>,
}

/// Viscous roll damping added to the potential damping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RollDamping {
    /// Fraction ζ of the critical roll damping 2√(C44 (I44 + A44)).
    FractionOfCritical(f64),
    /// Linear roll damping in N·m·s/rad.
    Linear(f64),
    /// Ikeda's friction + eddy + lift components ([`crate::ikeda`]) at the
    /// roll natural frequency, the speed and the given roll amplitude.
    Ikeda(IkedaRoll),
}

/// Sectional solutions of every station on the encounter-frequency grid.
#[derive(Debug, Clone)]
pub struct SectionTables {
    pub omega_e_rad_s: Vec<f64>,
    /// `per_station[i][k]`: station i at grid frequency k; `None` for degenerate stations.
    pub per_station: Vec<Option<Vec<SectionSolution>>>,
}

impl SectionTables {
    /// Solve all stations on the grid (Frank method), in parallel.
    pub fn compute(hull: &Hull, s: &StripSettings) -> SectionTables {
        let n = s.n_encounter.max(2);
        let omega: Vec<f64> = (0..n)
            .map(|k| {
                s.omega_e_min_rad_s + (s.omega_e_max_rad_s - s.omega_e_min_rad_s) * k as f64 / (n - 1) as f64
            })
            .collect();
        let panels = match hull.layout {
            Layout::Monohull => s.panels_per_half,
            Layout::Catamaran { .. } => 2 * s.panels_per_half,
        };
        let all: Vec<_> = (0..hull.stations.len())
            .map(|i| hull.contour(i).map(|c| c.resampled(panels)))
            .collect();
        // Stations with identical contours (fore–aft symmetric hulls,
        // parallel midbodies) are solved once: `unique[i]` is the index of the
        // first station with the same contour.
        let unique: Vec<usize> = (0..all.len())
            .map(|i| {
                (0..i)
                    .find(|&j| all[j].is_some() && all[j] == all[i])
                    .unwrap_or(i)
            })
            .collect();
        let contours: Vec<_> = all
            .iter()
            .enumerate()
            .map(|(i, c)| if unique[i] == i { c.clone() } else { None })
            .collect();
        let jobs: Vec<(usize, usize)> = (0..contours.len())
            .filter(|&i| contours[i].is_some())
            .flat_map(|i| (0..n).map(move |k| (i, k)))
            .collect();
        let threads = s.threads.max(1);
        let chunk = jobs.len().div_ceil(threads).max(1);
        let results: Vec<Vec<((usize, usize), SectionSolution)>> = std::thread::scope(|sc| {
            let handles: Vec<_> = jobs
                .chunks(chunk)
                .map(|part| {
                    let contours = &contours;
                    let omega = &omega;
                    sc.spawn(move || {
                        part.iter()
                            .filter_map(|&(i, k)| {
                                contours[i].as_ref().map(|c| {
                                    let sol = if s.irregular_frequency_removal {
                                        frank::solve_with_lid(c, omega[k], s.rho_kg_m3, s.g_m_s2)
                                    } else {
                                        frank::solve(c, omega[k], s.rho_kg_m3, s.g_m_s2)
                                    };
                                    ((i, k), sol)
                                })
                            })
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().unwrap_or_default())
                .collect()
        });
        let mut per_station: Vec<Option<Vec<Option<SectionSolution>>>> = contours
            .iter()
            .map(|c| c.as_ref().map(|_| vec![None; n]))
            .collect();
        for ((i, k), sol) in results.into_iter().flatten() {
            if let Some(v) = per_station[i].as_mut() {
                v[k] = Some(sol);
            }
        }
        let solved: Vec<Option<Vec<SectionSolution>>> = per_station
            .into_iter()
            .map(|o| o.and_then(|v| v.into_iter().collect::<Option<Vec<_>>>()))
            .collect();
        let per_station = (0..all.len())
            .map(|i| {
                if all[i].is_some() {
                    solved[unique[i]].clone()
                } else {
                    None
                }
            })
            .collect();
        SectionTables {
            omega_e_rad_s: omega,
            per_station,
        }
    }

    fn bracket(&self, w: f64) -> (usize, f64) {
        let g = &self.omega_e_rad_s;
        if w <= g[0] {
            return (0, 0.0);
        }
        if w >= g[g.len() - 1] {
            return (g.len() - 2, 1.0);
        }
        let k = g.partition_point(|x| *x <= w).saturating_sub(1).min(g.len() - 2);
        (k, (w - g[k]) / (g[k + 1] - g[k]))
    }

    /// Interpolated sectional added mass and damping of station `i` at |ω_e|.
    pub fn coefficients(&self, i: usize, omega_e: f64) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
        let Some(sols) = &self.per_station[i] else {
            return ([[0.0; 3]; 3], [[0.0; 3]; 3]);
        };
        let (k, t) = self.bracket(omega_e.abs());
        let mut a = [[0.0; 3]; 3];
        let mut b = [[0.0; 3]; 3];
        for r in 0..3 {
            for c in 0..3 {
                a[r][c] = (1.0 - t) * sols[k].added_mass[r][c] + t * sols[k + 1].added_mass[r][c];
                b[r][c] = (1.0 - t) * sols[k].damping[r][c] + t * sols[k + 1].damping[r][c];
            }
        }
        (a, b)
    }

    /// Interpolated sectional Froude–Krylov and diffraction forces.
    pub fn exciting(
        &self,
        i: usize,
        omega: f64,
        omega_e: f64,
        sin_beta: f64,
    ) -> ([Complex64; 3], [Complex64; 3]) {
        let z = [Complex64::new(0.0, 0.0); 3];
        let Some(sols) = &self.per_station[i] else {
            return (z, z);
        };
        let (k, t) = self.bracket(omega_e.abs());
        let sign = if omega_e < 0.0 { -1.0 } else { 1.0 };
        let (f0, d0) = sols[k].exciting_at(omega, sign * sols[k].omega_rad_s, sin_beta);
        let (f1, d1) = sols[k + 1].exciting_at(omega, sign * sols[k + 1].omega_rad_s, sin_beta);
        let mut fk = z;
        let mut dif = z;
        for m in 0..3 {
            fk[m] = f0[m] * (1.0 - t) + f1[m] * t;
            dif[m] = d0[m] * (1.0 - t) + d1[m] * t;
        }
        (fk, dif)
    }
}

/// Results of one forward speed.
#[derive(Debug, Clone)]
pub struct SpeedResult {
    pub speed_m_s: f64,
    pub db: HydroDb,
    /// Encounter frequencies `[heading][omega]`, rad/s (signed).
    pub omega_e_rad_s: Vec<Vec<f64>>,
    pub station_x_m: Vec<f64>,
    /// Vertical shear force and bending moment per unit wave amplitude,
    /// `[heading][omega][station]` (N/m, N·m/m); shear = ∫_x^bow f dx, moment
    /// = ∫_x^bow (ξ − x) f dξ with f the net upward sectional force (moment > 0
    /// sagging).
    pub vertical_shear: Vec<Vec<Vec<Complex64>>>,
    pub vertical_bending_moment: Vec<Vec<Vec<Complex64>>>,
    /// Viscous roll damping used, N·m·s/rad, and the roll natural frequency.
    pub roll_viscous_damping: f64,
    pub roll_natural_frequency_rad_s: f64,
    /// Ikeda's components when that roll damping model is used.
    pub roll_ikeda: Option<IkedaComponents>,
    /// True when some encounter frequency fell below the coefficient grid.
    pub clamped_low_encounter: bool,
    /// True when some section was used at or above its (conservative) first
    /// irregular frequency.
    pub possibly_irregular: bool,
}

/// The strip model of a hull.
#[derive(Debug, Clone)]
pub struct StripModel {
    pub hull: Hull,
    pub hydrostatics: Hydrostatics,
    pub settings: StripSettings,
    pub tables: SectionTables,
    pub mass_matrix: Matrix6,
    pub stiffness: Matrix6,
    pub mass_kg: f64,
    pub cg_m: [f64; 3],
    pub roll_damping: RollDamping,
}

fn cross(r: [f64; 3]) -> [[f64; 3]; 3] {
    [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]]
}

impl StripModel {
    /// Build the model: hydrostatics, mass matrix (G above the centre of
    /// buoyancy, free floating), stiffness, and the section tables.
    pub fn new(
        hull: Hull,
        settings: StripSettings,
        mass: MassProperties,
        roll_damping: RollDamping,
    ) -> Result<StripModel> {
        let hs = hull.hydrostatics();
        if !(hs.volume_m3 > 0.0) {
            return Err(Error::invalid("hull", "has no displaced volume"));
        }
        let (rho, g) = (settings.rho_kg_m3, settings.g_m_s2);
        let m = rho * hs.volume_m3;
        let cg = [hs.lcb_m, 0.0, mass.vcg_m];
        let x = hull.x();
        let s = hull.areas();
        let kxx2: Vec<f64> = x
            .iter()
            .zip(&s)
            .map(|(xi, si)| (xi - hs.lcb_m).powi(2) * si)
            .collect();
        let k_dist = (trapezoid(&x, &kxx2) / hs.volume_m3).sqrt();
        let k55 = mass.pitch_gyradius_m.unwrap_or(k_dist);
        let k66 = mass.yaw_gyradius_m.unwrap_or(k_dist);
        let ig = [m * mass.roll_gyradius_m.powi(2), m * k55 * k55, m * k66 * k66];
        let rx = cross(cg);
        let mut mm = ZERO6;
        let r2 = cg.iter().map(|c| c * c).sum::<f64>();
        for i in 0..3 {
            mm[i][i] = m;
            for j in 0..3 {
                mm[i][3 + j] = -m * rx[i][j];
                mm[3 + i][j] = m * rx[i][j];
                mm[3 + i][3 + j] = m * ((if i == j { r2 } else { 0.0 }) - cg[i] * cg[j]);
            }
            mm[3 + i][3 + i] += ig[i];
        }
        let mut c = ZERO6;
        c[2][2] = rho * g * hs.waterplane_area_m2;
        c[2][4] = -rho * g * hs.waterplane_first_moment_m3;
        c[4][2] = c[2][4];
        c[3][3] = rho * g * (hs.waterplane_trans_inertia_m4 + hs.volume_m3 * hs.vcb_m) - m * g * cg[2];
        c[4][4] = rho * g * (hs.waterplane_long_inertia_m4 + hs.volume_m3 * hs.vcb_m) - m * g * cg[2];
        if !(c[3][3] > 0.0) {
            return Err(Error::invalid(
                "hull",
                format!(
                    "the roll restoring C44 = {:.4e} N·m/rad is not positive (GM_T = {:.3} m): the hull is unstable with this centre of gravity",
                    c[3][3],
                    c[3][3] / (m * g)
                ),
            ));
        }
        let tables = SectionTables::compute(&hull, &settings);
        Ok(StripModel {
            hull,
            hydrostatics: hs,
            settings,
            tables,
            mass_matrix: mm,
            stiffness: c,
            mass_kg: m,
            cg_m: cg,
            roll_damping,
        })
    }

    /// Global A and B (6×6, about the origin) at encounter frequency ω_e and speed U (STF).
    pub fn radiation_matrices(&self, omega_e: f64, u: f64) -> (Matrix6, Matrix6) {
        let sec: Vec<_> = (0..self.hull.stations.len())
            .map(|i| self.tables.coefficients(i, omega_e))
            .collect();
        self.radiation_matrices_of(&sec, omega_e, u)
    }

    /// STF's global A and B from the sectional (added mass, damping) of every
    /// station at encounter frequency ω_e (sway, heave, roll; STF eqs. 21–24
    /// without transom terms).
    fn radiation_matrices_of(&self, sec: &[SectionCoefficients], omega_e: f64, u: f64) -> (Matrix6, Matrix6) {
        let x = self.hull.x();
        let n = x.len();
        let col = |f: &dyn Fn(usize) -> f64| -> (f64, f64, f64) {
            let v: Vec<f64> = (0..n).map(f).collect();
            let vx: Vec<f64> = (0..n).map(|i| v[i] * x[i]).collect();
            let vxx: Vec<f64> = (0..n).map(|i| v[i] * x[i] * x[i]).collect();
            (trapezoid(&x, &v), trapezoid(&x, &vx), trapezoid(&x, &vxx))
        };
        let (a33, a33x, a33xx) = col(&|i| sec[i].0[1][1]);
        let (b33, b33x, b33xx) = col(&|i| sec[i].1[1][1]);
        let (a22, a22x, a22xx) = col(&|i| sec[i].0[0][0]);
        let (b22, b22x, b22xx) = col(&|i| sec[i].1[0][0]);
        let (a24, a24x, _) = col(&|i| sec[i].0[0][2]);
        let (b24, b24x, _) = col(&|i| sec[i].1[0][2]);
        let (a42, a42x, _) = col(&|i| sec[i].0[2][0]);
        let (b42, b42x, _) = col(&|i| sec[i].1[2][0]);
        let (a44, _, _) = col(&|i| sec[i].0[2][2]);
        let (b44, _, _) = col(&|i| sec[i].1[2][2]);
        let w2 = omega_e * omega_e;
        let mut a = ZERO6;
        let mut b = ZERO6;
        a[2][2] = a33;
        b[2][2] = b33;
        a[2][4] = -a33x - u / w2 * b33;
        b[2][4] = -b33x + u * a33;
        a[4][2] = -a33x + u / w2 * b33;
        b[4][2] = -b33x - u * a33;
        a[4][4] = a33xx + u * u / w2 * a33;
        b[4][4] = b33xx + u * u / w2 * b33;
        a[1][1] = a22;
        b[1][1] = b22;
        a[1][3] = a24;
        b[1][3] = b24;
        a[3][1] = a42;
        b[3][1] = b42;
        a[1][5] = a22x + u / w2 * b22;
        b[1][5] = b22x - u * a22;
        a[5][1] = a22x - u / w2 * b22;
        b[5][1] = b22x + u * a22;
        a[3][3] = a44;
        b[3][3] = b44;
        a[3][5] = a42x + u / w2 * b42;
        b[3][5] = b42x - u * a42;
        a[5][3] = a24x - u / w2 * b24;
        b[5][3] = b24x + u * a24;
        a[5][5] = a22xx + u * u / w2 * a22;
        b[5][5] = b22xx + u * u / w2 * b22;
        (a, b)
    }

    /// Roll natural frequency (undamped, zero speed added inertia) and the
    /// viscous roll damping it implies (at zero speed).
    pub fn roll_viscous(&self) -> Result<(f64, f64)> {
        self.roll_viscous_at(0.0).map(|(w, b, _)| (w, b))
    }

    /// As [`StripModel::roll_viscous`] at speed `speed_m_s`, with Ikeda's
    /// components when that model is chosen.
    pub fn roll_viscous_at(&self, speed_m_s: f64) -> Result<(f64, f64, Option<IkedaComponents>)> {
        let (w, b) = self.roll_natural_and_fraction();
        if let RollDamping::Ikeda(input) = self.roll_damping {
            let c = ikeda::components(
                &self.hull,
                &input,
                self.settings.rho_kg_m3,
                self.cg_m[2],
                w,
                speed_m_s,
            )?;
            return Ok((w, c.total(), Some(c)));
        }
        Ok((w, b, None))
    }

    fn roll_natural_and_fraction(&self) -> (f64, f64) {
        let c44 = self.stiffness[3][3];
        let i44 = self.mass_matrix[3][3];
        let mut w = (c44 / i44).sqrt();
        for _ in 0..20 {
            let (a, _) = self.radiation_matrices(w.max(self.tables.omega_e_rad_s[0]), 0.0);
            w = (c44 / (i44 + a[3][3])).sqrt();
        }
        let (a, _) = self.radiation_matrices(w.max(self.tables.omega_e_rad_s[0]), 0.0);
        let b = match self.roll_damping {
            RollDamping::FractionOfCritical(z) => 2.0 * z * (c44 * (i44 + a[3][3])).sqrt(),
            RollDamping::Linear(b) => b,
            RollDamping::Ikeda(_) => 0.0,
        };
        (w, b)
    }

    fn surge_fk_area(&self, i: usize, k: f64, sb: f64) -> f64 {
        // ∫∫_S e^{Kz} cos(K y sinβ) dA over the whole station
        let st = &self.hull.stations[i].section;
        let p = match self.hull.layout {
            Layout::Monohull => 0.0,
            Layout::Catamaran { half_separation_m } => half_separation_m,
        };
        let ks = k * sb;
        let width = |h: f64| -> f64 {
            let one = |c: f64, hw: f64| {
                if ks.abs() < 1e-12 {
                    2.0 * hw
                } else {
                    ((k * 0.0 + (c + hw) * ks).sin() - ((c - hw) * ks).sin()) / ks
                }
            };
            match self.hull.layout {
                Layout::Monohull => one(0.0, h),
                Layout::Catamaran { .. } => 2.0 * one(p, h),
            }
        };
        let mut sum = 0.0;
        for w in st.points.windows(2) {
            let (h0, v0, h1, v1) = (w[0][0], w[0][1], w[1][0], w[1][1]);
            let dv = v1 - v0;
            sum += 0.5 * dv * ((k * v0).exp() * width(h0) + (k * v1).exp() * width(h1));
        }
        sum
    }

    /// The 6 Froude–Krylov and diffraction forces from the sectional ones
    /// (`f`, `d`: sway, heave, roll per station, already multiplied by
    /// e^{−iKx cos β}), STF eq. 36: F₅ = −∫[x(f₃ + h₃) + (U/iω_e) h₃] dx,
    /// F₆ = ∫[x(f₂ + h₂) + (U/iω_e) h₂] dx; surge by Froude–Krylov (Tasai eq. 6).
    #[allow(clippy::too_many_arguments)]
    fn exciting_6(
        &self,
        f: &[[Complex64; 3]],
        d: &[[Complex64; 3]],
        kk: f64,
        sb: f64,
        cb: f64,
        we: f64,
        u: f64,
    ) -> ([Complex64; 6], [Complex64; 6]) {
        let (rho, g) = (self.settings.rho_kg_m3, self.settings.g_m_s2);
        let x = self.hull.x();
        let i = Complex64::new(0.0, 1.0);
        let ctrap = |v: &[Complex64]| -> Complex64 {
            let re: Vec<f64> = v.iter().map(|c| c.re).collect();
            let im: Vec<f64> = v.iter().map(|c| c.im).collect();
            Complex64::new(trapezoid(&x, &re), trapezoid(&x, &im))
        };
        let col = |v: &[[Complex64; 3]], m: usize| -> Vec<Complex64> { v.iter().map(|r| r[m]).collect() };
        let xw = |v: Vec<Complex64>| -> Vec<Complex64> { v.iter().zip(&x).map(|(c, xi)| c * xi).collect() };
        let mut fk6 = [Complex64::new(0.0, 0.0); 6];
        let mut df6 = [Complex64::new(0.0, 0.0); 6];
        fk6[1] = ctrap(&col(f, 0));
        fk6[2] = ctrap(&col(f, 1));
        fk6[3] = ctrap(&col(f, 2));
        fk6[4] = -ctrap(&xw(col(f, 1)));
        fk6[5] = ctrap(&xw(col(f, 0)));
        let sp = u / (i * we);
        df6[1] = ctrap(&col(d, 0));
        df6[2] = ctrap(&col(d, 1));
        df6[3] = ctrap(&col(d, 2));
        df6[4] = -(ctrap(&xw(col(d, 1))) + ctrap(&col(d, 1)) * sp);
        df6[5] = ctrap(&xw(col(d, 0))) + ctrap(&col(d, 0)) * sp;
        let surge: Vec<Complex64> = (0..x.len())
            .map(|st| (-i * kk * x[st] * cb).exp() * self.surge_fk_area(st, kk, sb))
            .collect();
        fk6[0] = i * kk * cb * rho * g * ctrap(&surge);
        (fk6, df6)
    }

    /// Solve [−ω_e²(M + A) + iω_e(B + B_v) + C] ξ = F (B_v the viscous roll damping).
    #[allow(clippy::too_many_arguments)]
    fn motions_of(
        &self,
        a6: &Matrix6,
        b6: &Matrix6,
        fe: &[Complex64; 6],
        we: f64,
        b44v: f64,
        w: f64,
        hd: f64,
    ) -> Result<[Complex64; 6]> {
        let mut z = vec![Complex64::new(0.0, 0.0); 36];
        for r in 0..6 {
            for c in 0..6 {
                let bb = b6[r][c] + if r == 3 && c == 3 { b44v } else { 0.0 };
                z[r * 6 + c] = Complex64::new(
                    -we * we * (self.mass_matrix[r][c] + a6[r][c]) + self.stiffness[r][c],
                    we * bb,
                );
            }
        }
        let xi_v = solve_complex(z, vec![fe.to_vec()]).remove(0);
        if xi_v.iter().any(|c| !c.re.is_finite() || !c.im.is_finite()) {
            return Err(Error::invalid(
                "strip",
                format!("singular equations of motion at ω = {w} rad/s, heading {hd}°"),
            ));
        }
        let mut xi = [Complex64::new(0.0, 0.0); 6];
        xi.copy_from_slice(&xi_v);
        Ok(xi)
    }

    /// Solve one forward speed for the wave frequencies and headings.
    pub fn solve(&self, speed_m_s: f64, omega_rad_s: &[f64], headings_deg: &[f64]) -> Result<SpeedResult> {
        let (rho, g) = (self.settings.rho_kg_m3, self.settings.g_m_s2);
        let u = speed_m_s;
        let x = self.hull.x();
        let n = x.len();
        let i = Complex64::new(0.0, 1.0);
        let (w_roll, b44v, ikeda_components) = self.roll_viscous_at(u)?;
        let mut db = HydroDb::new(
            &self.hull.name,
            "moorsim-strip 0.1.0 (Frank close-fit sections, Salvesen-Tuck-Faltinsen strip theory); for U > 0 added_mass and radiation_damping are tabulated at encounter frequency = omega_rad_s, excitation and RAO per wave frequency",
            omega_rad_s.to_vec(),
            headings_deg.to_vec(),
        );
        db.rho_kg_m3 = rho;
        db.g_m_s2 = g;
        db.forward_speed_m_s = u;
        db.mass_matrix = self.mass_matrix;
        db.hydrostatic_stiffness = self.stiffness;
        db.external_damping[3][3] = b44v;
        let mut clamped = false;
        let mut irregular = false;
        for (k, &w) in omega_rad_s.iter().enumerate() {
            let (a, b) = self.radiation_matrices(w.max(self.tables.omega_e_rad_s[0]), u);
            db.added_mass[k] = a;
            db.radiation_damping[k] = b;
        }
        let nh = headings_deg.len();
        let nw = omega_rad_s.len();
        let mut fk_t = HeadingFrequencyTable::zeros(nh, nw);
        let mut dif_t = HeadingFrequencyTable::zeros(nh, nw);
        let mut exc_t = HeadingFrequencyTable::zeros(nh, nw);
        let mut rao_t = HeadingFrequencyTable::zeros(nh, nw);
        let mut drift = vec![vec![[0.0; 6]; nw]; nh];
        let mut we_tab = vec![vec![0.0; nw]; nh];
        let mut vshear = vec![vec![vec![Complex64::new(0.0, 0.0); n]; nw]; nh];
        let mut vbm = vec![vec![vec![Complex64::new(0.0, 0.0); n]; nw]; nh];
        let areas = self.hull.areas();
        let bw = self.hull.waterline_breadths();
        for (h, &hd) in headings_deg.iter().enumerate() {
            let (sb, cb) = hd.to_radians().sin_cos();
            for (kw, &w) in omega_rad_s.iter().enumerate() {
                let kk = w * w / g;
                let mut we = w - kk * u * cb;
                if we.abs() < self.tables.omega_e_rad_s[0] {
                    clamped = true;
                    we = if we < 0.0 {
                        -self.tables.omega_e_rad_s[0]
                    } else {
                        self.tables.omega_e_rad_s[0]
                    };
                }
                we_tab[h][kw] = we;
                let (a6, b6) = self.radiation_matrices(we.abs(), u);
                // sectional exciting forces
                let mut f = vec![[Complex64::new(0.0, 0.0); 3]; n];
                let mut d = vec![[Complex64::new(0.0, 0.0); 3]; n];
                for st in 0..n {
                    if let Some(sols) = &self.tables.per_station[st] {
                        if !self.settings.irregular_frequency_removal
                            && sols.iter().any(|s| s.possibly_irregular())
                            && we.abs() * we.abs() / g >= sols[0].irregular_wavenumber
                        {
                            irregular = true;
                        }
                    }
                    let ex = (-i * kk * x[st] * cb).exp();
                    let (fk, dif) = self.tables.exciting(st, w, we, sb);
                    for m in 0..3 {
                        f[st][m] = fk[m] * ex;
                        d[st][m] = dif[m] * ex;
                    }
                }
                let (fk6, df6) = self.exciting_6(&f, &d, kk, sb, cb, we, u);
                let mut fe = [Complex64::new(0.0, 0.0); 6];
                for m in 0..6 {
                    fe[m] = fk6[m] + df6[m];
                }
                let xi = self.motions_of(&a6, &b6, &fe, we, b44v, w, hd)?;
                fk_t.values[h][kw] = fk6;
                dif_t.values[h][kw] = df6;
                exc_t.values[h][kw] = fe;
                rao_t.values[h][kw] = xi;
                // sectional vertical forces, loads, added resistance
                let a33: Vec<f64> = (0..n)
                    .map(|st| self.tables.coefficients(st, we.abs()).0[1][1])
                    .collect();
                let b33: Vec<f64> = (0..n)
                    .map(|st| self.tables.coefficients(st, we.abs()).1[1][1])
                    .collect();
                let da = derivative(&x, &a33);
                let mut fsec = vec![Complex64::new(0.0, 0.0); n];
                let mut raw = vec![0.0; n];
                for st in 0..n {
                    let wv = xi[2] - xi[4] * x[st];
                    let uu = i * we * wv + xi[4] * u;
                    let frad = -i * we * a33[st] * uu + u * da[st] * uu
                        - i * we * u * a33[st] * xi[4]
                        - b33[st] * uu;
                    let fex = f[st][1] + d[st][1];
                    let mass = rho * areas[st];
                    fsec[st] = fex + frad - rho * g * bw[st] * wv + we * we * mass * wv;
                    let tm = if bw[st] > 0.0 { areas[st] / bw[st] } else { 0.0 };
                    let zeta_star = (-kk * tm).exp() * (-i * kk * x[st] * cb).exp();
                    let vz = uu - i * w * zeta_star;
                    raw[st] = (b33[st] - u * da[st]) * vz.norm_sqr();
                }
                // distributed pitch moment of the terms the vertical sectional
                // forces do not carry: horizontal inertia at the height of G
                // (surge–pitch coupling) and the ρg∇z_B − m g z_G part of C55
                let zg = self.cg_m[2];
                let tau: Vec<Complex64> = (0..n)
                    .map(|st| {
                        let zb = self.hull.stations[st].section.centroid_v();
                        (-(we * we) * zg * (xi[0] + xi[4] * zg) + g * (zb - zg) * xi[4]) * (rho * areas[st])
                    })
                    .collect();
                for st in 0..n {
                    let xs = &x[st..];
                    let fs = &fsec[st..];
                    let re: Vec<f64> = fs.iter().map(|c| c.re).collect();
                    let im: Vec<f64> = fs.iter().map(|c| c.im).collect();
                    vshear[h][kw][st] = Complex64::new(trapezoid(xs, &re), trapezoid(xs, &im));
                    let rm: Vec<f64> = fs
                        .iter()
                        .zip(xs)
                        .zip(&tau[st..])
                        .map(|((c, xx), t)| c.re * (xx - x[st]) + t.re)
                        .collect();
                    let imm: Vec<f64> = fs
                        .iter()
                        .zip(xs)
                        .zip(&tau[st..])
                        .map(|((c, xx), t)| c.im * (xx - x[st]) + t.im)
                        .collect();
                    vbm[h][kw][st] = Complex64::new(trapezoid(xs, &rm), trapezoid(xs, &imm));
                }
                let r_aw = -(kk * cb) / (2.0 * we.abs()) * trapezoid(&x, &raw);
                drift[h][kw][0] = -r_aw;
            }
        }
        db.froude_krylov = Some(fk_t);
        db.diffraction = Some(dif_t);
        db.excitation = exc_t;
        db.rao = Some(rao_t);
        db.mean_drift.push(MeanDriftTable {
            method: "strip_gerritsma_beukelman".to_string(),
            values: drift,
        });
        db.validate()?;
        Ok(SpeedResult {
            speed_m_s: u,
            db,
            omega_e_rad_s: we_tab,
            station_x_m: x,
            vertical_shear: vshear,
            vertical_bending_moment: vbm,
            roll_viscous_damping: b44v,
            roll_natural_frequency_rad_s: w_roll,
            roll_ikeda: ikeda_components,
            clamped_low_encounter: clamped,
            possibly_irregular: irregular,
        })
    }
}

/// Finite-difference derivative along x (central inside, one-sided at the ends).
fn derivative(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|i| {
            let (a, b) = if i == 0 {
                (0, 1)
            } else if i == n - 1 {
                (n - 2, n - 1)
            } else {
                (i - 1, i + 1)
            };
            (y[b] - y[a]) / (x[b] - x[a])
        })
        .collect()
}

/// Wave loads between the hulls of a catamaran (Tasai 1974 §4, "wave loads
/// between hulls"), at zero or forward speed, per unit wave amplitude,
/// `[heading][omega]`: the resultant, integrated over the length, of the
/// forces the port demihull passes to the cross structure at the centre plane
/// — its external forces (Froude–Krylov + directly solved diffraction on that
/// hull alone, radiation by the per-hull coefficients, hydrostatic restoring,
/// its share of the viscous roll damping) minus its inertia (mass ρS/2 per
/// metre at (p, z_G), its own roll inertia from k_xx) — and the same for the
/// starboard hull, whose sum with the port loads vanishes by the equations of
/// motion.
///
/// At forward speed U everything is taken in the strip forms of the
/// whole-vessel equations ([`StripModel::solve`], Salvesen, Tuck & Faltinsen
/// 1970): time dependence e^{iω_e t} at the (signed) encounter frequency;
/// sectional radiation force of each hull (ω_e² a − iω_e b)·ξ_eff with the
/// per-hull coefficients at |ω_e| and the effective displacements
/// ξ_eff = (η₂ + xη₆ − Uη₆/(iω_e), η₃ − xη₅ + Uη₅/(iω_e), η₄), i.e. the
/// relative velocity (iω_e − U∂/∂x) of the section divided by iω_e (STF eqs.
/// 21–24; the outer −U∂/∂x of the sectional force integrates to zero along
/// the hull when transom terms are neglected, which is how STF's heave, sway
/// and roll coefficients A₃₅ = −∫xa₃₃ − (U/ω_e²)∫b₃₃, A₂₆ = ∫xa₂₂ + (U/ω_e²)∫b₂₂,
/// A₄₆ = ∫xa₄₂ + (U/ω_e²)∫b₄₂ … arise); Froude–Krylov at the wave frequency;
/// diffraction per strip solved directly at ω_e with the incident wave's
/// body condition ([`frank::solve_with_diffraction_at_speed`]); inertia
/// −ω_e² m ξ; viscous roll damping iω_e b₄₄ with the speed's b₄₄. The
/// motions ξ are the whole-vessel STF equations re-solved with these exact
/// sections ([`CrossDeckLoads::rao`]), so the split is consistent with the
/// equations of motion: port + starboard loads = 0 to round-off.
#[derive(Debug, Clone)]
pub struct CrossDeckLoads {
    pub speed_m_s: f64,
    pub omega_rad_s: Vec<f64>,
    pub headings_deg: Vec<f64>,
    /// Signed encounter frequencies used, `[heading][omega]`, rad/s.
    pub omega_e_rad_s: Vec<Vec<f64>>,
    /// Vertical shear at the centre plane (N per m of wave amplitude), > 0 = the port hull pushes the deck up.
    pub vertical_shear: Vec<Vec<Complex64>>,
    /// Transverse (horizontal, +y) force, N/m.
    pub transverse_force: Vec<Vec<Complex64>>,
    /// Splitting moment about the x axis through the centre plane at the
    /// water line, N·m/m (> 0 = the port hull's moment about +x on the deck).
    pub splitting_moment: Vec<Vec<Complex64>>,
    /// The starboard hull's [vertical, transverse, moment] for the balance check.
    pub starboard: [Vec<Vec<Complex64>>; 3],
    /// The port-hull loads per metre at each station (before the length
    /// integration), `[vertical, transverse, moment][heading][omega][station]`,
    /// N/m per m of wave amplitude and N·m/m per m.
    pub per_station: [Vec<Vec<Vec<Complex64>>>; 3],
    /// The RAOs the loads are computed with, `[heading][omega]`: the
    /// whole-vessel STF equations re-solved with the sections solved at the
    /// exact encounter frequency and the directly solved diffraction forces
    /// (the [`SpeedResult`] RAOs use coefficients interpolated on the
    /// encounter-frequency grid and Haskind diffraction forces; the two agree
    /// on grid frequencies up to the direct/Haskind discretisation
    /// difference). With these RAOs port + starboard loads vanish to
    /// round-off.
    pub rao: Vec<Vec<[Complex64; 6]>>,
    /// ∫(direct − tabulated) total exciting force (Froude–Krylov +
    /// diffraction) e^{−iKx cos β} dx, [vertical, transverse, moment]: a
    /// diagnostic of the difference between the directly solved diffraction
    /// at the exact ω_e and the interpolated Haskind forces the
    /// [`SpeedResult`] RAOs were solved with.
    pub diffraction_difference: [Vec<Vec<Complex64>>; 3],
}

impl CrossDeckLoads {
    /// Amplitudes `[vertical shear, transverse force, splitting moment][heading][omega]`.
    pub fn amplitudes(&self) -> [Vec<Vec<f64>>; 3] {
        let amp = |t: &Vec<Vec<Complex64>>| t.iter().map(|r| r.iter().map(|c| c.norm()).collect()).collect();
        [
            amp(&self.vertical_shear),
            amp(&self.transverse_force),
            amp(&self.splitting_moment),
        ]
    }

    /// Phases in degrees, same layout as [`CrossDeckLoads::amplitudes`].
    pub fn phases_deg(&self) -> [Vec<Vec<f64>>; 3] {
        let ph = |t: &Vec<Vec<Complex64>>| {
            t.iter()
                .map(|r| r.iter().map(|c| c.arg().to_degrees()).collect())
                .collect()
        };
        [
            ph(&self.vertical_shear),
            ph(&self.transverse_force),
            ph(&self.splitting_moment),
        ]
    }
}

impl StripModel {
    /// [`CrossDeckLoads`] of a catamaran at the speed, wave frequencies,
    /// headings and (signed, clamped) encounter frequencies of `result` (a
    /// [`StripModel::solve`] result of this model, any speed). Sections are
    /// solved directly at each encounter frequency (with the diffraction
    /// problem of every heading sharing it; at zero speed all headings of a
    /// wave frequency share one solution), and the motions re-solved with
    /// them.
    pub fn cross_deck_loads(&self, result: &SpeedResult) -> Result<CrossDeckLoads> {
        let Layout::Catamaran { half_separation_m: p } = self.hull.layout else {
            return Err(Error::invalid(
                "strip",
                "cross-deck loads need a catamaran (demihull separation)",
            ));
        };
        let db = &result.db;
        let nh = db.headings_deg.len();
        let nw = db.omega_rad_s.len();
        if result.omega_e_rad_s.len() != nh || result.omega_e_rad_s.iter().any(|r| r.len() != nw) {
            return Err(Error::invalid(
                "strip",
                "the encounter-frequency table does not match the headings and frequencies of the result",
            ));
        }
        let u = result.speed_m_s;
        let (rho, g) = (self.settings.rho_kg_m3, self.settings.g_m_s2);
        let lid = self.settings.irregular_frequency_removal;
        let x = self.hull.x();
        let n = x.len();
        let i = Complex64::new(0.0, 1.0);
        let zg = self.cg_m[2];
        let m_total = self.mass_kg;
        let volume = self.hydrostatics.volume_m3;
        // own roll inertia of both hulls about their own centroids
        let i_own = self.mass_matrix[3][3] - m_total * zg * zg - m_total * p * p;
        let contours: Vec<_> = (0..n)
            .map(|st| {
                self.hull
                    .contour(st)
                    .map(|c| c.resampled(2 * self.settings.panels_per_half))
            })
            .collect();
        // stations with identical contours share one solution: `distinct` lists
        // the first station of each contour, `slot[st]` its index there
        let mut distinct: Vec<usize> = Vec::new();
        let slot: Vec<Option<usize>> = (0..n)
            .map(|st| {
                contours[st].as_ref()?;
                match distinct.iter().position(|&d| contours[d] == contours[st]) {
                    Some(k) => Some(k),
                    None => {
                        distinct.push(st);
                        Some(distinct.len() - 1)
                    }
                }
            })
            .collect();
        let threads = self.settings.threads.max(1);
        let sin_betas: Vec<f64> = db.headings_deg.iter().map(|h| h.to_radians().sin()).collect();
        let z = Complex64::new(0.0, 0.0);
        let table = || {
            [
                vec![vec![z; nw]; nh],
                vec![vec![z; nw]; nh],
                vec![vec![z; nw]; nh],
            ]
        };
        let mut out = table();
        let mut stbd = table();
        let mut diff = table();
        let mut rao_used = vec![vec![[z; 6]; nw]; nh];
        let mut sectional = [
            vec![vec![vec![]; nw]; nh],
            vec![vec![vec![]; nw]; nh],
            vec![vec![vec![]; nw]; nh],
        ];
        let ctrap = |f: &[Complex64]| -> Complex64 {
            let re: Vec<f64> = f.iter().map(|c| c.re).collect();
            let im: Vec<f64> = f.iter().map(|c| c.im).collect();
            Complex64::new(trapezoid(&x, &re), trapezoid(&x, &im))
        };
        let parity = [-1.0, 1.0, -1.0];
        // rows of the outputs: [vertical, transverse, moment] = section modes [1, 0, 2]
        let rows = [1usize, 0, 2];
        for (kw, &w) in db.omega_rad_s.iter().enumerate() {
            let kk = w * w / g;
            // the distinct encounter frequencies of this wave frequency
            let mut groups: Vec<(f64, Vec<usize>)> = Vec::new();
            for h in 0..nh {
                let we = result.omega_e_rad_s[h][kw];
                match groups.iter_mut().find(|gr| gr.0 == we) {
                    Some(gr) => gr.1.push(h),
                    None => groups.push((we, vec![h])),
                }
            }
            for (we, heads) in &groups {
                let we = *we;
                if !(we.abs() > 0.0 && we.is_finite()) {
                    return Err(Error::invalid(
                        "strip",
                        format!("cross-deck loads need a non-zero encounter frequency (ω = {w} rad/s)"),
                    ));
                }
                let sbs: Vec<f64> = heads.iter().map(|&h| sin_betas[h]).collect();
                // distinct contours solved once, in parallel
                let solved: Vec<(SectionSolution, Vec<frank::DirectExciting>)> = std::thread::scope(|sc| {
                    let chunk = distinct.len().div_ceil(threads).max(1);
                    let handles: Vec<_> = distinct
                        .chunks(chunk)
                        .map(|part| {
                            let sbs = &sbs;
                            let contours = &contours;
                            sc.spawn(move || {
                                part.iter()
                                    .filter_map(|&st| {
                                        contours[st].as_ref().map(|c| {
                                            frank::solve_with_diffraction_at_speed(c, we, w, rho, g, lid, sbs)
                                        })
                                    })
                                    .collect::<Vec<_>>()
                            })
                        })
                        .collect();
                    handles
                        .into_iter()
                        .flat_map(|h| h.join().unwrap_or_default())
                        .collect()
                });
                if solved.len() != distinct.len() {
                    return Err(Error::invalid(
                        "strip",
                        "a section solution of the cross-deck loads failed",
                    ));
                }
                let sols: Vec<Option<&(SectionSolution, Vec<frank::DirectExciting>)>> =
                    slot.iter().map(|o| o.map(|k| &solved[k])).collect();
                let iwe = i * we;
                let sec: Vec<SectionCoefficients> = sols
                    .iter()
                    .map(|o| match o {
                        Some((sol, _)) => (sol.added_mass, sol.damping),
                        None => ([[0.0; 3]; 3], [[0.0; 3]; 3]),
                    })
                    .collect();
                let (a6, b6) = self.radiation_matrices_of(&sec, we.abs(), u);
                for (q, &h) in heads.iter().enumerate() {
                    let (sb, cb) = db.headings_deg[h].to_radians().sin_cos();
                    // the whole-vessel motions with these sections
                    let mut f = vec![[z; 3]; n];
                    let mut dd = vec![[z; 3]; n];
                    for st in 0..n {
                        if let Some((_, direct)) = &sols[st] {
                            let ex = (-i * kk * x[st] * cb).exp();
                            for m in 0..3 {
                                f[st][m] = direct[q].froude_krylov_total[m] * ex;
                                dd[st][m] = direct[q].diffraction_total[m] * ex;
                            }
                        }
                    }
                    let (fk6, df6) = self.exciting_6(&f, &dd, kk, sb, cb, we, u);
                    let fe: [Complex64; 6] = std::array::from_fn(|m| fk6[m] + df6[m]);
                    let xi = self.motions_of(
                        &a6,
                        &b6,
                        &fe,
                        we,
                        result.roll_viscous_damping,
                        w,
                        db.headings_deg[h],
                    )?;
                    rao_used[h][kw] = xi;
                    let mut per = [vec![z; n], vec![z; n], vec![z; n]];
                    let mut per_s = [vec![z; n], vec![z; n], vec![z; n]];
                    let mut per_d = [vec![z; n], vec![z; n], vec![z; n]];
                    for st in 0..n {
                        let Some((sol, direct)) = &sols[st] else {
                            continue;
                        };
                        let sec = &self.hull.stations[st].section;
                        let (s_p, b_p, z_b) =
                            (sec.area(), 2.0 * sec.half_breadth_waterline(), sec.centroid_v());
                        let m_p = rho * s_p;
                        let share = s_p / volume; // per hull, per metre
                        let i_p = i_own * share;
                        let b44 = result.roll_viscous_damping * share;
                        // displacements of the section and the effective
                        // displacements of the relative-velocity form
                        let disp = [xi[1] + xi[5] * x[st], xi[2] - xi[4] * x[st], xi[3]];
                        let eff = [disp[0] - xi[5] * u / iwe, disp[1] + xi[4] * u / iwe, disp[2]];
                        let ex = (-i * kk * x[st] * cb).exp();
                        let d = &direct[q];
                        let (fk_tab, dif_tab) = self.tables.exciting(st, w, we, sin_betas[h]);
                        for (o, &r) in rows.iter().enumerate() {
                            per_d[o][st] =
                                (d.froude_krylov_total[r] + d.diffraction_total[r] - fk_tab[r] - dif_tab[r])
                                    * ex;
                        }
                        for side in 0..2 {
                            let sgn = if side == 0 { 1.0 } else { -1.0 };
                            // external hydrodynamic forces on this hull
                            let mut f = [z; 3];
                            for r in 0..3 {
                                for c in 0..3 {
                                    let (a, b) = if side == 0 {
                                        (sol.port_added_mass[r][c], sol.port_damping[r][c])
                                    } else {
                                        let s = parity[r] * parity[c];
                                        (s * sol.port_added_mass[r][c], s * sol.port_damping[r][c])
                                    };
                                    f[r] += Complex64::new(we * we * a, -we * b) * eff[c];
                                }
                                let exc = if side == 0 {
                                    d.froude_krylov_port[r] + d.diffraction_port[r]
                                } else {
                                    d.froude_krylov_total[r] - d.froude_krylov_port[r]
                                        + d.diffraction_total[r]
                                        - d.diffraction_port[r]
                                };
                                f[r] += exc * ex;
                            }
                            let yh = sgn * p;
                            let w_hull = disp[1] + yh * disp[2];
                            // restoring (inertial frame: no horizontal part)
                            f[1] += -rho * g * b_p * w_hull;
                            f[2] += -rho * g * yh * b_p * disp[1]
                                - rho * g * (p * p * b_p + b_p.powi(3) / 12.0) * disp[2]
                                - rho * g * s_p * (z_b - zg) * disp[2]
                                - iwe * b44 * disp[2];
                            // minus inertia
                            let a_y = -(we * we) * (disp[0] - zg * disp[2]);
                            let a_z = -(we * we) * w_hull;
                            f[0] -= a_y * m_p;
                            f[1] -= a_z * m_p;
                            f[2] -= (a_z * yh - a_y * zg) * m_p - disp[2] * (we * we * i_p);
                            let target = if side == 0 { &mut per } else { &mut per_s };
                            for (o, &r) in rows.iter().enumerate() {
                                target[o][st] = f[r];
                            }
                        }
                    }
                    for o in 0..3 {
                        out[o][h][kw] = ctrap(&per[o]);
                        stbd[o][h][kw] = ctrap(&per_s[o]);
                        diff[o][h][kw] = ctrap(&per_d[o]);
                        sectional[o][h][kw] = per[o].clone();
                    }
                }
            }
        }
        let [vertical_shear, transverse_force, splitting_moment] = out;
        Ok(CrossDeckLoads {
            speed_m_s: u,
            omega_rad_s: db.omega_rad_s.clone(),
            headings_deg: db.headings_deg.clone(),
            omega_e_rad_s: result.omega_e_rad_s.clone(),
            vertical_shear,
            transverse_force,
            splitting_moment,
            starboard: stbd,
            per_station: sectional,
            rao: rao_used,
            diffraction_difference: diff,
        })
    }
}
