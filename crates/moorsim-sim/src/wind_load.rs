//! Wind loads on the ship by the relative wind, Wichers (1988) eq. 5.4.3.2:
//!
//! X1w = ½ρ_A C1w(ψ_wr) A_T V_wr²,  A_T = A_TS + (H − T)B,
//! X2w = ½ρ_A C2w(ψ_wr) A_L V_wr²,  A_L = A_LS + (H − T)L,
//! X6w = ½ρ_A C6w(ψ_wr) A_L L V_wr² − X2w F_B,
//!
//! the moment coefficient being referred to station 10 (midship) and moved
//! to G, F_B forward of midship. The relative wind (V_wr, ψ_wr) is built like
//! the relative current ([`crate::current_load::relative_flow`]), with the
//! wind speed V_w(t) = V̄_w + u_g(t) (gust along the mean direction).
//!
//! Coefficients: a user table, or the parametric model of Blendermann
//! (1994), "Parameter identification of wind loads on ships", J. Wind Eng.
//! Ind. Aerodyn. 51, 339–351, in the form given by Fossen, *Handbook of
//! Marine Craft Hydrodynamics and Motion Control* (2011/2021, §8.1.2 /
//! §10.1.2), with its tanker parameters (loaded: C_Dt = 0.70,
//! C_DlAF(bow) = 0.90, C_DlAF(stern) = 0.55, δ = 0.40; ballast: 0.70, 0.75,
//! 0.55, 0.40). With ε the angle the wind comes *from*, relative to the
//! bow (0 … π):
//!
//! C_X = −C_DlAF cos ε / D, C_Y = C_Dt sin ε / D,
//! D = 1 − ½δ(1 − C_Dl/C_Dt) sin²2ε, C_Dl = C_DlAF A_T/A_L,
//! C_N = (s_L/L − 0.18 (ε − π/2)) C_Y (about midship, s_L the centroid of
//! A_L forward of midship).
//!
//! Gust spectra (one-sided, converted to per rad/s): NPD / ISO 19901-1
//! (Frøya), API RP 2A, Davenport (1961) and Harris (1971); see
//! [`GustSpectrum`]. A seeded gust record is synthesised with
//! `moorsim-waves`' harmonic synthesis.

#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)] // `!(a > b)` also rejects NaN; index loops mirror the matrix algebra.

use std::f64::consts::PI;

use moorsim_core::environment::SpectralDensity;
use moorsim_core::error::{Error, Result};

use crate::current_load::{AngularCoefficients, relative_flow};

/// Blendermann's four parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Blendermann {
    /// Transverse drag coefficient C_Dt.
    pub cdt: f64,
    /// Longitudinal coefficient on A_T, wind from ahead.
    pub cdl_af_bow: f64,
    /// Longitudinal coefficient on A_T, wind from astern.
    pub cdl_af_stern: f64,
    /// Cross-force parameter δ.
    pub delta: f64,
    /// Centroid of A_L forward of midship over L (s_L/L).
    pub centroid_over_length: f64,
}

impl Blendermann {
    /// Blendermann's loaded tanker (centroid to be set).
    pub const TANKER_LOADED: [f64; 4] = [0.70, 0.90, 0.55, 0.40];
    /// Blendermann's tanker in ballast.
    pub const TANKER_BALLAST: [f64; 4] = [0.70, 0.75, 0.55, 0.40];

    /// The tanker parameters interpolated linearly between ballast (q = 0)
    /// and loaded (q = 1), the thesis' rule for the loading condition.
    pub fn tanker(q: f64, centroid_over_length: f64) -> Blendermann {
        let p: Vec<f64> = (0..4)
            .map(|i| Self::TANKER_BALLAST[i] + q * (Self::TANKER_LOADED[i] - Self::TANKER_BALLAST[i]))
            .collect();
        Blendermann {
            cdt: p[0],
            cdl_af_bow: p[1],
            cdl_af_stern: p[2],
            delta: p[3],
            centroid_over_length,
        }
    }

    /// [C1w, C2w, C6w (about midship)] at ψ_wr (towards-angle, rad) for
    /// areas A_T, A_L.
    pub fn eval(&self, psi_rad: f64, frontal_area_m2: f64, lateral_area_m2: f64) -> [f64; 3] {
        // Angle the wind comes from, relative to the bow, in (−π, π].
        let from = wrap_pi(psi_rad + PI);
        let eps = from.abs();
        let side = if from >= 0.0 { 1.0 } else { -1.0 };
        let cdl_af = if eps <= PI / 2.0 {
            self.cdl_af_bow
        } else {
            self.cdl_af_stern
        };
        let cdl = cdl_af * frontal_area_m2 / lateral_area_m2;
        let den = 1.0 - 0.5 * self.delta * (1.0 - cdl / self.cdt) * (2.0 * eps).sin().powi(2);
        // Wind from ahead pushes aft; wind from port (from > 0) pushes to starboard.
        let cx = -cdl_af * eps.cos() / den;
        let cy = -side * self.cdt * eps.sin() / den;
        let cn = (self.centroid_over_length - 0.18 * (eps - PI / 2.0)) * cy;
        [cx, cy, cn]
    }
}

fn wrap_pi(a: f64) -> f64 {
    let mut x = (a + PI).rem_euclid(2.0 * PI) - PI;
    if x <= -PI {
        x += 2.0 * PI;
    }
    x
}

/// Where the wind coefficients come from.
#[derive(Debug, Clone, PartialEq)]
pub enum WindCoefficients {
    /// A user table of C1w, C2w, C6w (about midship) over ψ_wr.
    Table(AngularCoefficients),
    /// Blendermann (1994).
    Blendermann(Blendermann),
}

/// A gust spectrum of the longitudinal wind speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GustSpectrum {
    /// NPD / ISO 19901-1 (Frøya): S(f) = 320 (U₀/10)² (z/10)^0.45 /
    /// (1 + f̃ⁿ)^(5/(3n)), f̃ = 172 f (z/10)^(2/3) (U₀/10)^(−3/4), n = 0.468
    /// (U₀ the 1-hour mean at 10 m, f in Hz, S in m²/s² per Hz).
    Npd {
        /// Height above the sea, m.
        height_m: f64,
    },
    /// API RP 2A: S(f) = σ²/f_p / (1 + 1.5 f/f_p)^(5/3), σ = I·U.
    Api {
        /// Peak frequency f_p, Hz (0.01–0.1, typically 0.025).
        peak_frequency_hz: f64,
        /// Turbulence intensity I = σ/U.
        turbulence_intensity: f64,
    },
    /// Davenport (1961): f S/(κU₁₀²) = 4x²/(1 + x²)^(4/3), x = 1200 f/U₁₀.
    Davenport {
        /// Surface drag coefficient κ.
        surface_drag: f64,
    },
    /// Harris (1971): f S/(κU₁₀²) = 4x/(2 + x²)^(5/6), x = 1800 f/U₁₀.
    Harris {
        /// Surface drag coefficient κ.
        surface_drag: f64,
    },
}

/// A gust spectrum at a mean wind speed: S(ω) in (m/s)²·s/rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GustDensity {
    /// The spectrum family.
    pub spectrum: GustSpectrum,
    /// Mean wind speed, m/s.
    pub mean_speed_m_s: f64,
}

impl GustDensity {
    /// S(f) per Hz.
    pub fn per_hz(&self, f: f64) -> f64 {
        let u = self.mean_speed_m_s;
        if f <= 0.0 || u <= 0.0 {
            return 0.0;
        }
        match self.spectrum {
            GustSpectrum::Npd { height_m } => {
                let n = 0.468;
                let ft = 172.0 * f * (height_m / 10.0).powf(2.0 / 3.0) * (u / 10.0).powf(-0.75);
                320.0 * (u / 10.0).powi(2) * (height_m / 10.0).powf(0.45)
                    / (1.0 + ft.powf(n)).powf(5.0 / (3.0 * n))
            }
            GustSpectrum::Api {
                peak_frequency_hz,
                turbulence_intensity,
            } => {
                let s2 = (turbulence_intensity * u).powi(2);
                s2 / peak_frequency_hz / (1.0 + 1.5 * f / peak_frequency_hz).powf(5.0 / 3.0)
            }
            GustSpectrum::Davenport { surface_drag } => {
                let x = 1200.0 * f / u;
                surface_drag * u * u * 4.0 * x * x / (1.0 + x * x).powf(4.0 / 3.0) / f
            }
            GustSpectrum::Harris { surface_drag } => {
                let x = 1800.0 * f / u;
                surface_drag * u * u * 4.0 * x / (2.0 + x * x).powf(5.0 / 6.0) / f
            }
        }
    }
}

impl SpectralDensity for GustDensity {
    fn density(&self, omega_rad_s: f64) -> f64 {
        self.per_hz(omega_rad_s / (2.0 * PI)) / (2.0 * PI)
    }
    fn band_rad_s(&self) -> (f64, f64) {
        // 0.0005–0.5 Hz holds the slow-drift-relevant gust energy.
        (2.0 * PI * 0.0005, 2.0 * PI * 0.5)
    }
}

/// A uniform wind and the ship's wind-load model.
#[derive(Debug, Clone, PartialEq)]
pub struct WindLoad {
    /// Mean wind speed V̄_w, m/s.
    pub speed_m_s: f64,
    /// Direction the wind blows towards, rad from earth x.
    pub direction_rad: f64,
    /// Air density ρ_A, kg/m³ (thesis 0.00013 tf·s²/m⁴ = 1.2749 kg/m³).
    pub rho_air_kg_m3: f64,
    /// A_T = A_TS + (H − T)B, m².
    pub frontal_area_m2: f64,
    /// A_L = A_LS + (H − T)L, m².
    pub lateral_area_m2: f64,
    /// L_pp, m.
    pub length_m: f64,
    /// F_B: G forward of midship, m.
    pub g_forward_of_midship_m: f64,
    /// Coefficients.
    pub coefficients: WindCoefficients,
    /// Gust record u_g(t) (m/s): (dt, values), periodic; empty = steady.
    pub gust: Option<GustRecord>,
}

/// A gust speed record sampled uniformly and repeating.
#[derive(Debug, Clone, PartialEq)]
pub struct GustRecord {
    /// Sample interval, s.
    pub dt_s: f64,
    /// u_g at m·dt, m/s.
    pub values_m_s: Vec<f64>,
}

impl GustRecord {
    /// Seeded record from a gust density over `duration_s` with `n` components.
    pub fn synthesise(
        density: &GustDensity,
        duration_s: f64,
        n: usize,
        seed: u64,
        dt_s: f64,
    ) -> Result<GustRecord> {
        let opts = moorsim_waves::synthesis::SynthesisOptions::new(n, duration_s, seed);
        let sea = moorsim_waves::synthesis::SynthesisedSea::long_crested(density, &opts)?;
        let samples = (duration_s / dt_s).ceil() as usize + 1;
        let values_m_s = sea.elevation_series_m(0.0, dt_s, samples)?;
        Ok(GustRecord { dt_s, values_m_s })
    }

    /// Linear interpolation, periodic.
    pub fn eval(&self, t_s: f64) -> f64 {
        let n = self.values_m_s.len();
        if n == 0 {
            return 0.0;
        }
        let x = (t_s / self.dt_s).rem_euclid(n as f64);
        let i = (x.floor() as usize).min(n - 1);
        let f = x - i as f64;
        self.values_m_s[i] * (1.0 - f) + self.values_m_s[(i + 1) % n] * f
    }
}

impl WindLoad {
    /// [C1w, C2w, C6w about G] and derivatives per radian at ψ_wr.
    fn coefficients_about_g(&self, psi: f64) -> ([f64; 3], [f64; 3]) {
        let eval = |p: f64| self.coefficient_values(p);
        let c = eval(psi);
        let d = match &self.coefficients {
            WindCoefficients::Table(t) => t.eval(psi).1,
            WindCoefficients::Blendermann(_) => {
                let h = 1e-6;
                let (p, m) = (eval(psi + h), eval(psi - h));
                [
                    (p[0] - m[0]) / (2.0 * h),
                    (p[1] - m[1]) / (2.0 * h),
                    (p[2] - m[2]) / (2.0 * h),
                ]
            }
        };
        (c, d)
    }

    /// [C1w, C2w, C6w about the table's reference] at ψ_wr, without derivatives.
    fn coefficient_values(&self, psi: f64) -> [f64; 3] {
        match &self.coefficients {
            WindCoefficients::Table(t) => t.eval(psi).0,
            WindCoefficients::Blendermann(b) => b.eval(psi, self.frontal_area_m2, self.lateral_area_m2),
        }
    }

    fn prefactors(&self) -> [f64; 3] {
        let q = 0.5 * self.rho_air_kg_m3;
        [
            q * self.frontal_area_m2,
            q * self.lateral_area_m2,
            q * self.lateral_area_m2 * self.length_m,
        ]
    }

    /// Body loads [X1, X2, X6 about G] at time t for heading ψ and body
    /// velocities u, v.
    pub fn loads(&self, t_s: f64, heading_rad: f64, u: f64, v: f64) -> [f64; 3] {
        let speed = self.speed_m_s + self.gust.as_ref().map_or(0.0, |g| g.eval(t_s));
        self.loads_at_speed(speed, heading_rad, u, v)
    }

    /// Body loads in the mean wind (no gust) at rest, heading ψ.
    pub fn mean_loads(&self, heading_rad: f64) -> [f64; 3] {
        self.loads_at_speed(self.speed_m_s, heading_rad, 0.0, 0.0)
    }

    fn loads_at_speed(&self, speed: f64, heading_rad: f64, u: f64, v: f64) -> [f64; 3] {
        let flow = relative_flow(speed, self.direction_rad, heading_rad, u, v);
        let c = self.coefficient_values(flow.angle_rad);
        let k = self.prefactors();
        let v2 = flow.speed_m_s * flow.speed_m_s;
        let x2 = k[1] * c[1] * v2;
        [
            k[0] * c[0] * v2,
            x2,
            k[2] * c[2] * v2 - x2 * self.g_forward_of_midship_m,
        ]
    }

    /// Linearisation at rest (mean wind): (∂X/∂(u, v) as `D[k][0..2]`, ∂X/∂x6).
    pub fn linearise(&self, heading_rad: f64) -> ([[f64; 3]; 3], [f64; 3]) {
        let vw = self.speed_m_s;
        let beta = self.direction_rad - heading_rad;
        let (c, dc) = self.coefficients_about_g(beta);
        let k = self.prefactors();
        let (sb, cb) = beta.sin_cos();
        let mut d = [[0.0; 3]; 3];
        let mut s = [0.0; 3];
        for i in 0..3 {
            d[i][0] = k[i] * vw * (dc[i] * sb - 2.0 * c[i] * cb);
            d[i][1] = k[i] * vw * (-dc[i] * cb - 2.0 * c[i] * sb);
            s[i] = -k[i] * vw * vw * dc[i];
        }
        // Moment transfer −X2 F_B.
        let fb = self.g_forward_of_midship_m;
        for j in 0..2 {
            d[2][j] -= fb * d[1][j];
        }
        s[2] -= fb * s[1];
        (d, s)
    }
}

/// Validate a wind-area pair.
pub fn check_areas(frontal_area_m2: f64, lateral_area_m2: f64) -> Result<()> {
    if !(frontal_area_m2 > 0.0 && lateral_area_m2 > 0.0) {
        return Err(Error::invalid(
            "wind areas",
            "frontal and lateral wind areas must be > 0",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn load() -> WindLoad {
        WindLoad {
            speed_m_s: 30.9,
            direction_rad: PI,
            rho_air_kg_m3: 1.2749,
            frontal_area_m2: 1630.0,
            lateral_area_m2: 6028.0,
            length_m: 310.0,
            g_forward_of_midship_m: 9.04,
            coefficients: WindCoefficients::Blendermann(Blendermann::tanker(0.5, -0.08)),
            gust: None,
        }
    }

    #[test]
    fn head_wind_pushes_aft_and_beam_wind_pushes_downwind() {
        let w = load();
        let x = w.loads(0.0, 0.0, 0.0, 0.0);
        // Head wind: C_X = −C_DlAF(bow) = −0.825 (q = 0.5).
        let expect = -0.5 * 1.2749 * 0.825 * 1630.0 * 30.9 * 30.9;
        assert!((x[0] - expect).abs() < 1e-9 * expect.abs() && x[1].abs() < 1e-6);
        // At heading 90° the wind towards earth 180° blows towards port
        // (relative 90°): the force is to port; at heading −90° to starboard.
        let x = w.loads(0.0, PI / 2.0, 0.0, 0.0);
        assert!(x[1] > 0.0, "wind towards port pushes to port");
        let x = w.loads(0.0, -PI / 2.0, 0.0, 0.0);
        assert!(x[1] < 0.0);
    }

    #[test]
    fn linearisation_matches_finite_differences() {
        let w = load();
        let psi0 = 0.4;
        let (d, s) = w.linearise(psi0);
        let h = 1e-5;
        for j in 0..2 {
            let mut p = [0.0; 2];
            p[j] = h;
            let a = w.loads(0.0, psi0, p[0], p[1]);
            let b = w.loads(0.0, psi0, -p[0], -p[1]);
            for k in 0..3 {
                let fd = (a[k] - b[k]) / (2.0 * h);
                assert!(
                    (fd - d[k][j]).abs() < 1e-4 * fd.abs().max(1e3),
                    "{k}{j} {fd} {}",
                    d[k][j]
                );
            }
        }
        let a = w.loads(0.0, psi0 + h, 0.0, 0.0);
        let b = w.loads(0.0, psi0 - h, 0.0, 0.0);
        for k in 0..3 {
            let fd = (a[k] - b[k]) / (2.0 * h);
            assert!((fd - s[k]).abs() < 1e-4 * fd.abs().max(1e3));
        }
    }

    /// The spectra integrate to the variances their definitions imply:
    /// API: ∫₀^∞ σ²/f_p (1 + 1.5 f/f_p)^(−5/3) df = σ² exactly; NPD: the
    /// turbulence intensity of ISO 19901-1, I_u = 0.06 (1 + 0.043 U₀) at
    /// 10 m (the code's own consistency relation; 25 % because the
    /// intensity formula is a fit, not an identity).
    #[test]
    fn api_spectrum_variance_is_sigma_squared() {
        let g = GustDensity {
            spectrum: GustSpectrum::Api {
                peak_frequency_hz: 0.025,
                turbulence_intensity: 0.1,
            },
            mean_speed_m_s: 30.0,
        };
        let var = moorsim_core::quadrature::adaptive_simpson(
            |x: f64| {
                // f = e^x substitution over a wide band.
                let f = x.exp();
                g.per_hz(f) * f
            },
            (1e-7f64).ln(),
            (1e5f64).ln(),
            1e-10,
        )
        .unwrap();
        println!("API variance {var} (ref 9.0)");
        assert!((var - 9.0).abs() < 0.01 * 9.0);
        let npd = GustDensity {
            spectrum: GustSpectrum::Npd { height_m: 10.0 },
            mean_speed_m_s: 30.9,
        };
        // ∫ of the Frøya spectrum over f: 320 (U/10)²/172 (U/10)^(3/4) ∫(1+x^n)^(-5/3n) dx
        let v = moorsim_core::quadrature::adaptive_simpson(
            |x: f64| {
                let f = x.exp();
                npd.per_hz(f) * f
            },
            (1e-7f64).ln(),
            (1e3f64).ln(),
            1e-10,
        )
        .unwrap();
        // σ/U for the Frøya model at 10 m is about 0.06 (I_u = 0.06 [1 + 0.043 U₀] (z/10)^-0.22).
        let iu = v.sqrt() / 30.9;
        println!(
            "NPD turbulence intensity {iu} (ISO 19901-1 formula: {})",
            0.06 * (1.0 + 0.043 * 30.9)
        );
        assert!((iu - 0.06 * (1.0 + 0.043 * 30.9)).abs() < 0.25 * iu);
    }
}
