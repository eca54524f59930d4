//! The thesis' 200 kDWT tanker on a bow hawser (Wichers 1988 Table 2.1,
//! §5.1, §5.4, ch. 6) as ready-made [`SpmModel`]s — the set-ups of the
//! validation tests and benchmarks, built by [`crate::spm_builder`] with its
//! documented default load models (docs/theory/spm.md):
//!
//! * current: [`GenericTankerCurrent`] (Leite et al. 1998 form, C1c(0°) =
//!   0.038, C1c(180°) = −0.032, C_Y from Hoerner's curve at B/2T, the
//!   cross-flow force at midship), model `wichers1988`, factor 2 on X1
//!   (§5.3.4);
//! * wind: Blendermann (1994) tanker parameters interpolated with the draft
//!   factor Q, the superstructure (A_LS) centroid assumed at 0.425 L aft of
//!   midship (stations 1–2), the hull's above-water area at midship;
//! * hawser: FF = 0.46 e² tf (the Figure 5.1 assumption), fairlead 4.5 m
//!   ahead of the FP, fixed point at the earth origin.

#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)] // `!(a > b)` also rejects NaN; index loops mirror the matrix algebra.

use moorsim_core::error::Result;

use crate::current_load::GenericTankerCurrent;
use moorsim_core::environment::{Water, WaterDepth};
use moorsim_hydro::{
    BodySymmetry, DiagonalQtf, DriftMode, HydroDb, MeanDriftTable, QtfComposition, QtfCsvOptions,
};
use moorsim_waves::spectrum::{PiersonMoskowitz, WavePeriod};
use moorsim_waves::synthesis::{SynthesisOptions, SynthesisedSea};

use crate::drift_loads::{DriftAmplitudeModel, DriftFan, DriftLoads, IrregularDrift, MeanDrift};
use crate::equilibrium::Equilibrium;
use crate::hawser::Hawser;
use crate::spm_builder::{
    BowHawser, CurrentOptions, DEFAULT_SUPERSTRUCTURE_CENTROID_FORWARD_OF_MIDSHIP_FRACTION,
    GenericCurrentOptions, SpmModelBuilder, VesselParticulars, WindOptions,
};
use crate::spm_model::{SpmModel, SpmVessel};
use crate::stability_map::principal_stability;

/// 1 tf in N.
pub const TF_N: f64 = 9806.65;
/// Sea water density used throughout (thesis 0.1045 tf·s²/m⁴), kg/m³.
pub const RHO_WATER: f64 = 1025.0;
/// Air density (thesis 0.00013 tf·s²/m⁴), kg/m³.
pub const RHO_AIR: f64 = 1.2749;

/// Loading conditions of Table 2.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Loading {
    /// 100 %T.
    Loaded,
    /// 70 %T ("60 % loaded").
    Intermediate,
    /// 40 %T ("25 % loaded", ballast).
    Ballast,
}

/// Table 2.1 particulars plus what the models need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TankerData {
    /// The vessel.
    pub vessel: SpmVessel,
    /// Depth H, m.
    pub depth_m: f64,
    /// Displacement, m³.
    pub displacement_m3: f64,
    /// Draft factor Q.
    pub q: f64,
}

impl TankerData {
    /// The particulars the builder takes (superstructure areas of Table 2.1:
    /// A_LS = 922 m², A_TS = 853 m²).
    pub fn particulars(&self) -> VesselParticulars {
        VesselParticulars {
            displacement_m3: Some(self.displacement_m3),
            superstructure_lateral_wind_area_m2: 922.0,
            superstructure_transverse_wind_area_m2: 853.0,
            draft_factor_q: Some(self.q),
            ..VesselParticulars::new(self.vessel, self.depth_m)
        }
    }
}

/// Table 2.1 in SI (the bundled vessel file's numbers).
pub fn tanker(loading: Loading) -> TankerData {
    let (m, k66, a11, a22, a26, a66, t, fb, disp, q) = match loading {
        Loading::Loaded => (
            2.407827e8,
            79.3,
            1.563180e7,
            2.460685e8,
            -8.200125e8,
            1.211219e12,
            18.9,
            6.6,
            234994.0,
            1.0,
        ),
        Loading::Intermediate => (
            1.636338e8,
            83.81,
            7.404021e6,
            1.072848e8,
            -2.981222e8,
            5.845519e11,
            13.23,
            9.04,
            159698.0,
            0.5,
        ),
        Loading::Ballast => (
            9.115281e7,
            83.9,
            2.451662e6,
            5.271074e7,
            -1.582009e8,
            2.275143e11,
            7.56,
            10.46,
            88956.0,
            0.0,
        ),
    };
    TankerData {
        vessel: SpmVessel {
            mass_kg: m,
            yaw_inertia_kg_m2: m * k66 * k66,
            a11_kg: a11,
            a22_kg: a22,
            a26_kg_m: a26,
            a66_kg_m2: a66,
            length_m: 310.0,
            breadth_m: 47.17,
            draft_m: t,
            g_forward_of_midship_m: fb,
        },
        depth_m: 29.7,
        displacement_m3: disp,
        q,
    }
}

/// The generic current coefficients of a tanker (the builder's defaults).
pub fn generic_current(d: &TankerData) -> GenericTankerCurrent {
    d.particulars().generic_current(&GenericCurrentOptions::default())
}

/// Wind areas (A_T, A_L) of eq. 5.4.3.2 and the A_L centroid forward of
/// midship (the builder's defaults).
pub fn wind_areas(d: &TankerData) -> (f64, f64, f64) {
    let p = d.particulars();
    let (at, al) = p.wind_areas_m2().expect("Table 2.1 areas are > 0");
    let centroid = p.superstructure_lateral_wind_area_m2
        * (DEFAULT_SUPERSTRUCTURE_CENTROID_FORWARD_OF_MIDSHIP_FRACTION * d.vessel.length_m)
        / al;
    (at, al, centroid)
}

/// The bow hawser of length ℓ₀ with the FF = 0.46 e² tf curve at the
/// default fairlead.
pub fn bow_hawser(d: &TankerData, length_m: f64) -> Result<Hawser> {
    d.particulars()
        .bow_hawser(BowHawser::new(length_m, BowHawser::quadratic_curve(0.46 * TF_N)?))
}

/// Wind + current set-up of §5.4: current `vc` towards `psi_c`, wind `vw`
/// towards `psi_w` (degrees), hawser ℓ₀, no waves; the thesis' factor 2 on
/// the current's X1 and its air density [`RHO_AIR`].
pub fn wind_current_model(
    loading: Loading,
    hawser_m: f64,
    vc: f64,
    psi_c_deg: f64,
    vw: f64,
    psi_w_deg: f64,
) -> Result<SpmModel> {
    let d = tanker(loading);
    let mut b = SpmModelBuilder::new(d.particulars());
    b.current = Some(CurrentOptions {
        surge_factor: 2.0,
        ..CurrentOptions::new(vc, psi_c_deg.to_radians(), RHO_WATER)
    });
    b.wind = Some(WindOptions {
        rho_air_kg_m3: RHO_AIR,
        ..WindOptions::new(vw, psi_w_deg.to_radians())
    });
    b.hawsers
        .push(BowHawser::new(hawser_m, BowHawser::quadratic_curve(0.46 * TF_N)?));
    b.build()
}

/// The diagonal drift QTFs of Table 6.1 (60 % loaded, 82.5 m), bundled as
/// `examples/data/wichers-qtf-table-6-1.csv` (SI).
pub fn table_6_1_qtf() -> Result<DiagonalQtf> {
    DiagonalQtf::from_csv_str(
        include_str!("../../../examples/data/wichers-qtf-table-6-1.csv"),
        "wichers-qtf-table-6-1.csv",
        QtfCsvOptions::default(),
    )
}

/// The Table 2.1 (60 % loaded) tanker and the Table 6.1 drift QTFs as a
/// [`HydroDb`] about G (reference point = G = the database's origin): the
/// mass matrix diag(M, M, M, M k₄₄², M k₅₅², M k₆₆²), A(0) with a11, a22,
/// a26 = a62, a66 (the thesis gives only these ω → 0 values, so A(ω) holds
/// the same matrix at every frequency and B(ω), the excitation and the
/// hydrostatics are zero), the drift table `wichers_table_6_1`
/// (surge, sway, yaw per ζ_a²) at 0…180°, declared port/starboard symmetric,
/// 82.5 m water. The seam test: fed this database the simulation reproduces
/// the CSV-fed set-up to round-off.
pub fn table_6_1_hydrodb() -> Result<HydroDb> {
    let qtf = table_6_1_qtf()?;
    let d = tanker(Loading::Intermediate);
    let v = d.vessel;
    let mut db = HydroDb::new(
        "Wichers (1988) 200 kDWT tanker, 60 % loaded (Tables 2.1, 6.1)",
        "Wichers (1988) Tables 2.1 and 6.1 (DIFFRAC), 82.5 m water",
        qtf.omega_rad_s().to_vec(),
        qtf.headings_deg().to_vec(),
    );
    db.rho_kg_m3 = RHO_WATER;
    db.g_m_s2 = 9.80665;
    db.water_depth_m = Some(82.5);
    let mut m = [[0.0; 6]; 6];
    m[0][0] = v.mass_kg;
    m[1][1] = v.mass_kg;
    m[2][2] = v.mass_kg;
    m[3][3] = v.mass_kg * 15.02 * 15.02;
    m[4][4] = v.mass_kg * 77.52 * 77.52;
    m[5][5] = v.yaw_inertia_kg_m2;
    db.mass_matrix = m;
    let mut a0 = [[0.0; 6]; 6];
    a0[0][0] = v.a11_kg;
    a0[1][1] = v.a22_kg;
    a0[1][5] = v.a26_kg_m;
    a0[5][1] = v.a26_kg_m;
    a0[5][5] = v.a66_kg_m2;
    db.added_mass_zero_frequency = Some(a0);
    db.added_mass = vec![a0; db.omega_rad_s.len()];
    let [surge, sway, yaw] = DriftMode::ALL.map(|mode| qtf.tabulated(mode));
    db.mean_drift = vec![MeanDriftTable {
        method: "wichers_table_6_1".into(),
        values: (0..db.headings_deg.len())
            .map(|h| {
                (0..db.omega_rad_s.len())
                    .map(|w| [surge[h][w], sway[h][w], 0.0, 0.0, 0.0, yaw[h][w]])
                    .collect()
            })
            .collect(),
    }];
    db.symmetry = BodySymmetry::PortStarboard;
    db.validate()?;
    Ok(db)
}

/// The three environments of ch. 6: 60 % loaded tanker, 90 m hawser,
/// current 1.03 m/s and waves Hs 3.9 m, T1 10.2 s (Pierson–Moskowitz
/// assumed), wind 30.9 m/s.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OperationalEnvironment {
    /// Waves, wind and current all towards 180° (dynamically unstable).
    One,
    /// Waves towards 270°, wind towards 225°.
    Two,
    /// Waves and wind towards 270°.
    Three,
}

impl OperationalEnvironment {
    /// (wave direction, wind direction), degrees towards.
    pub fn directions_deg(self) -> (f64, f64) {
        match self {
            OperationalEnvironment::One => (180.0, 180.0),
            OperationalEnvironment::Two => (270.0, 225.0),
            OperationalEnvironment::Three => (270.0, 270.0),
        }
    }
}

/// A ready-to-simulate ch. 6 set-up (the `spm-tanker` example's model).
#[derive(Debug, Clone)]
pub struct OperationalSetUp {
    /// The model with the drift records of the chosen amplitude model.
    pub model: SpmModel,
    /// The principal static equilibrium (wind, current, mean drift).
    pub equilibrium: Equilibrium,
}

/// The ch. 6 model of `environment` with a seeded sea of `components`
/// harmonics over `duration_s` and the drift records of `amplitude_model`
/// (default fan ± 60° in 5° steps).
pub fn operational_set_up(
    environment: OperationalEnvironment,
    amplitude_model: DriftAmplitudeModel,
    components: usize,
    duration_s: f64,
    seed: u64,
) -> Result<OperationalSetUp> {
    let (_, wind_deg) = environment.directions_deg();
    let model = wind_current_model(Loading::Intermediate, 90.0, 1.03, 180.0, 30.9, wind_deg)?;
    operational_set_up_with(
        environment,
        model,
        &table_6_1_qtf()?,
        amplitude_model,
        components,
        duration_s,
        seed,
    )
}

/// The ch. 6 set-up of `environment` on `model` (wind and current of
/// [`wind_current_model`], any vessel) with the drift of `qtf` — e.g. the
/// vessel and QTF of a [`HydroDb`] through
/// [`crate::hydrodb_inputs::spm_hydro_inputs`].
pub fn operational_set_up_with(
    environment: OperationalEnvironment,
    mut model: SpmModel,
    qtf: &DiagonalQtf,
    amplitude_model: DriftAmplitudeModel,
    components: usize,
    duration_s: f64,
    seed: u64,
) -> Result<OperationalSetUp> {
    let (wave_deg, _) = environment.directions_deg();
    let spectrum = PiersonMoskowitz::new(3.9, WavePeriod::Mean(10.2))?;
    let sea = SynthesisedSea::long_crested(&spectrum, &SynthesisOptions::new(components, duration_s, seed))?;
    let water = Water {
        depth: WaterDepth::Finite(82.5),
        rho_kg_m3: RHO_WATER,
        g_m_s2: 9.80665,
    };
    let direction = wave_deg.to_radians();
    let mean_only = MeanDrift::new(qtf, sea.components(), direction)?;
    model.drift = DriftLoads::MeanOf(Box::new(mean_only));
    let (equilibrium, _) = principal_stability(&model, 360)?;
    let drift = IrregularDrift::about_equilibrium(
        qtf,
        QtfComposition::MeanFrequency,
        sea.components(),
        sea.repeat_period_s(),
        direction,
        &water,
        equilibrium.heading_rad,
        equilibrium.position_m,
        amplitude_model,
        DriftFan::default(),
    )?;
    model.drift = DriftLoads::Irregular(Box::new(drift));
    Ok(OperationalSetUp { model, equilibrium })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::equilibrium::find_equilibria;
    use crate::hawser::HawserCurve;
    use crate::spm_model::StillWaterDamping;
    use crate::spm_simulation::{SimulationMethod, simulate};
    use crate::stability::{eigenvalues6, numerical_state_matrix, stability};

    fn verdict(
        loading: Loading,
        hawser: f64,
        alpha_deg: f64,
    ) -> (f64, crate::stability::StabilityResult, f64) {
        let m = wind_current_model(loading, hawser, 1.03, 180.0, 30.9, 180.0 + alpha_deg).unwrap();
        let (eq, st) = principal_stability(&m, 360).unwrap();
        (eq.heading_rad.to_degrees(), st, eq.lines[0].tension_n / TF_N)
    }

    /// Thesis §5.4.2 / Figs. 5.12–5.14: 90 m hawser, 2 kn current, 60 kn
    /// wind. Co-linear (α = 0): 70 %T and 40 %T unstable; 70 %T at α = 45°
    /// and 90° stable. Printed for docs/validation/spm.md.
    #[test]
    fn thesis_stability_outcomes_90_m_hawser() {
        for (loading, alpha) in [
            (Loading::Intermediate, 0.0),
            (Loading::Ballast, 0.0),
            (Loading::Intermediate, 45.0),
            (Loading::Intermediate, 90.0),
            (Loading::Loaded, 0.0),
        ] {
            let (h, st, t) = verdict(loading, 90.0, alpha);
            println!(
                "{loading:?} alpha {alpha}: heading {h:.2} deg, tension {t:.1} tf, {} (max Re {:.5} 1/s, period {:?} s, routh {})",
                st.class.name(),
                st.max_growth_rate_1_s,
                st.period_s,
                st.routh_stable
            );
            assert_eq!(st.routh_stable, st.stable(), "Routh and eigenvalues disagree");
        }
        assert!(
            !verdict(Loading::Intermediate, 90.0, 0.0).1.stable(),
            "70 %T co-linear: thesis unstable"
        );
        assert!(
            !verdict(Loading::Ballast, 90.0, 0.0).1.stable(),
            "40 %T co-linear: thesis unstable"
        );
        assert!(
            verdict(Loading::Intermediate, 90.0, 45.0).1.stable(),
            "70 %T alpha 45: thesis stable"
        );
        assert!(
            verdict(Loading::Intermediate, 90.0, 90.0).1.stable(),
            "70 %T alpha 90: thesis stable"
        );
    }

    /// Loaded tanker, co-linear 2 kn + 60 kn: the thesis finds it unstable
    /// for hawsers longer than 120 m. Report where ours switches.
    #[test]
    fn loaded_tanker_boundary_in_hawser_length() {
        let mut boundary = None;
        let mut prev = None;
        for l in (20..=300).step_by(5) {
            let st = verdict(Loading::Loaded, l as f64, 0.0).1.stable();
            if let Some(p) = prev
                && p
                && !st
                && boundary.is_none()
            {
                boundary = Some(l);
            }
            prev = Some(st);
        }
        println!(
            "loaded tanker, co-linear: first unstable hawser length {boundary:?} m (thesis: beyond 120 m)"
        );
        assert!(
            verdict(Loading::Loaded, 30.0, 0.0).1.stable(),
            "short hawser: stable"
        );
    }

    /// The two drift models of §6.3 in a stable environment (env. 2, yaw σ
    /// ≈ 3.4°): both start from the same mean drift at the mean heading, so
    /// the mean hawser tension and mean heading agree (2 %, 0.5°: the mean
    /// drift changes with the yaw variance only at second order,
    /// ½σ²∂²X̄/∂ψ²; measured 0.6 %). The fluctuations differ: the large-amplitude
    /// model's drift follows the heading (a drift-load "yaw stiffness" the
    /// small-amplitude model leaves out), giving ≈ 7 % more tension σ —
    /// reported in docs/validation/spm.md, not asserted.
    #[test]
    fn small_and_large_amplitude_drift_models_share_the_mean_in_a_stable_environment() {
        use crate::spm_simulation::statistics;
        let run = |model: DriftAmplitudeModel| {
            let set_up = operational_set_up(OperationalEnvironment::Two, model, 300, 7200.0, 2371).unwrap();
            let rec = simulate(
                &set_up.model,
                set_up.equilibrium.state(),
                7200.0,
                2.0,
                SimulationMethod::Adaptive {
                    rtol: 1e-7,
                    max_step_s: 5.0,
                },
            )
            .unwrap();
            statistics(&rec, 3600.0).unwrap()
        };
        let small = run(DriftAmplitudeModel::SmallAmplitude);
        let large = run(DriftAmplitudeModel::LargeAmplitude);
        println!(
            "env 2: tension mean {:.1} / {:.1} tf, sigma {:.1} / {:.1} tf, max {:.1} / {:.1} tf; heading sigma {:.2} / {:.2} deg (small / large)",
            small.tension.mean / TF_N,
            large.tension.mean / TF_N,
            small.tension.sigma / TF_N,
            large.tension.sigma / TF_N,
            small.tension.max / TF_N,
            large.tension.max / TF_N,
            small.heading.sigma.to_degrees(),
            large.heading.sigma.to_degrees()
        );
        assert!((small.tension.mean - large.tension.mean).abs() < 0.02 * small.tension.mean);
        assert!((small.heading.mean - large.heading.mean).abs().to_degrees() < 0.5);
    }

    /// Analytical m, B, C (eq. 5.4.1.10) and the numerical Jacobian of the
    /// full nonlinear model give the same eigenvalues.
    #[test]
    fn analytical_and_numerical_linearisations_agree() {
        use crate::current_load::CurrentModel;
        use crate::dynamic_current_strips::StripCurrentModel;
        for (loading, alpha, current_model) in [
            (Loading::Intermediate, 0.0, CurrentModel::Wichers1988),
            (Loading::Intermediate, 45.0, CurrentModel::Wichers1988),
            (Loading::Ballast, 90.0, CurrentModel::Wichers1988),
            (
                Loading::Intermediate,
                45.0,
                CurrentModel::Strips(StripCurrentModel::Wichers1979),
            ),
            (
                Loading::Intermediate,
                0.0,
                CurrentModel::Strips(StripCurrentModel::MolinBureau1980),
            ),
            (
                Loading::Ballast,
                45.0,
                CurrentModel::Strips(StripCurrentModel::Obokata1983),
            ),
        ] {
            let mut m = wind_current_model(loading, 90.0, 1.03, 180.0, 30.9, 180.0 + alpha).unwrap();
            if let Some(c) = m.current.as_mut() {
                c.model = current_model;
            }
            for eq in find_equilibria(&m, 360).unwrap() {
                let an = stability(&m, &eq).unwrap();
                let nu = eigenvalues6(&numerical_state_matrix(&m, &eq)).unwrap();
                let mut a: Vec<_> = an.eigenvalues.clone();
                let mut b = nu.clone();
                let key = |z: &num_complex::Complex64| {
                    (z.re * 1e9).round() as i64 * 1_000_000 + (z.im * 1e6).round() as i64
                };
                a.sort_by_key(key);
                b.sort_by_key(key);
                let scale = a.iter().fold(0.0f64, |s, z| s.max(z.norm()));
                for (x, y) in a.iter().zip(&b) {
                    assert!((x - y).norm() < 1e-5 * scale, "{loading:?} {alpha}: {x} vs {y}");
                }
            }
        }
    }

    /// Chapter 4 set-up: the loaded tanker on a linear surge spring
    /// c11 = 19.3 tf/m with still-water damping B11 = 24.4 tf·s/m. The
    /// surge eigenvalues are −B/2m ± i√(c/m − (B/2m)²) with m = M + a11 =
    /// 26,147 tf·s²/m, and the undamped period 2π√(m/c) is the thesis'
    /// 231 s (measured 233 s, §4.2.3). The sway and yaw springs do not
    /// couple with surge at rest (their modes are undamped at rest: the
    /// cross-flow drag is quadratic).
    #[test]
    fn surge_natural_period_on_a_linear_spring_chapter_4() {
        let d = tanker(Loading::Loaded);
        let (c11, b11) = (19.3 * TF_N, 24.4 * TF_N);
        let model = SpmModel {
            vessel: d.vessel,
            current: None,
            wind: None,
            drift: DriftLoads::None,
            surge_drift_damping_n_s_m: 0.0,
            still_water: StillWaterDamping {
                surge_linear_n_s_m: b11,
                surge_quadratic_n_s2_m2: 0.0,
                cross_flow: Some(
                    crate::cross_flow_drag::CrossFlowDrag::wichers_loaded(
                        d.vessel.ap_m(),
                        d.vessel.fp_m(),
                        d.vessel.draft_m,
                        RHO_WATER,
                    )
                    .unwrap(),
                ),
            },
            hawsers: Vec::new(),
            springs: vec![crate::linear_spring::LinearSpring::diagonal(
                [0.0, 0.0],
                0.0,
                [c11, 0.5 * c11, 1.0e3 * c11],
            )],
            elements: Vec::new(),
        };
        model.validate().unwrap();
        let eqs = find_equilibria(&model, 36).unwrap();
        assert_eq!(eqs.len(), 1, "one equilibrium, at the spring's reference");
        assert!(eqs[0].position_m[0].abs() < 1e-9 && eqs[0].heading_rad.abs() < 1e-12);
        let st = stability(&model, &eqs[0]).unwrap();
        let m = d.vessel.mass_kg + d.vessel.a11_kg;
        assert!(
            (m / TF_N - 26_147.0).abs() < 1.0,
            "M + a11 = {} tf s2/m",
            m / TF_N
        );
        let (re, im) = (-b11 / (2.0 * m), (c11 / m - (b11 / (2.0 * m)).powi(2)).sqrt());
        let surge = st
            .eigenvalues
            .iter()
            .min_by(|a, b| {
                (*a - num_complex::Complex64::new(re, im))
                    .norm()
                    .total_cmp(&(*b - num_complex::Complex64::new(re, im)).norm())
            })
            .unwrap();
        println!(
            "linear spring: surge eigenvalue {surge:.6e} vs analytic {re:.6e} + {im:.6e}i; undamped period {:.1} s (thesis 231 s)",
            2.0 * std::f64::consts::PI / surge.norm()
        );
        assert!((surge.re - re).abs() < 1e-9 * im && (surge.im.abs() - im).abs() < 1e-9 * im);
        // Thesis §4.2.3: 231 s; the rounding of the thesis' numbers allows 0.5 s.
        assert!((2.0 * std::f64::consts::PI / surge.norm() - 231.0).abs() < 0.5);
    }

    /// Several lines: two identical hawsers of half the stiffness
    /// (FF = 0.23 e² tf each) from the same pile to the same fairlead are
    /// one hawser of FF = 0.46 e² tf. The multi-line path (Newton on the full
    /// static balance) must find the same equilibrium, each line carrying
    /// half the load, and the same stability verdict.
    #[test]
    fn two_half_hawsers_are_one_hawser() {
        let single = wind_current_model(Loading::Intermediate, 90.0, 1.03, 180.0, 30.9, 225.0).unwrap();
        let mut double = single.clone();
        let half = Hawser {
            curve: HawserCurve::quadratic(0.23 * TF_N, 40.0, 80).unwrap(),
            ..single.hawsers[0].clone()
        };
        double.hawsers = vec![half.clone(), half];
        let (a, sa) = principal_stability(&single, 360).unwrap();
        let (b, sb) = principal_stability(&double, 360).unwrap();
        println!(
            "one hawser: heading {:.6} deg, tension {:.3} tf; two: {:.6} deg, {:.3} + {:.3} tf",
            a.heading_rad.to_degrees(),
            a.lines[0].tension_n / TF_N,
            b.heading_rad.to_degrees(),
            b.lines[0].tension_n / TF_N,
            b.lines[1].tension_n / TF_N
        );
        assert!((a.heading_rad - b.heading_rad).abs() < 1e-6);
        assert!(
            (a.position_m[0] - b.position_m[0]).abs() < 1e-4
                && (a.position_m[1] - b.position_m[1]).abs() < 1e-4
        );
        for l in &b.lines {
            assert!((2.0 * l.tension_n - a.lines[0].tension_n).abs() < 1e-6 * a.lines[0].tension_n);
        }
        assert_eq!(sa.class, sb.class);
        assert!(
            (sa.max_growth_rate_1_s - sb.max_growth_rate_1_s).abs()
                < 1e-6 * sa.max_growth_rate_1_s.abs().max(1e-6)
        );
    }

    /// Without environment and damping the model conserves
    /// ½νᵀ(M+A)ν + hawser strain energy (Kirchhoff's equations): 1e-6
    /// relative over 1000 s from a stretched, yawed, moving start.
    #[test]
    fn energy_is_conserved_without_environment_and_damping() {
        let d = tanker(Loading::Loaded);
        let model = SpmModel {
            vessel: d.vessel,
            current: None,
            wind: None,
            drift: DriftLoads::None,
            surge_drift_damping_n_s_m: 0.0,
            still_water: StillWaterDamping::default(),
            hawsers: vec![bow_hawser(&d, 75.0).unwrap()],
            springs: Vec::new(),
            elements: Vec::new(),
        };
        let ag = d.vessel.fp_m() + 4.5;
        let psi: f64 = 0.13;
        let y0 = [-(75.0 + 8.0) - ag * psi.cos(), -12.0, psi, 0.3, -0.2, 0.002];
        let e0 = model.kinetic_energy(&y0) + model.potential_energy(&y0);
        let rec = simulate(
            &model,
            y0,
            1000.0,
            10.0,
            SimulationMethod::Adaptive {
                rtol: 1e-11,
                max_step_s: 5.0,
            },
        )
        .unwrap();
        let mut worst: f64 = 0.0;
        for y in &rec.states {
            let e = model.kinetic_energy(y) + model.potential_energy(y);
            worst = worst.max(((e - e0) / e0).abs());
        }
        println!("energy drift over 1000 s: {worst:.2e} relative (E0 = {e0:.4e} J)");
        assert!(worst < 1e-6);
    }
}
