//! Viscous roll damping by Ikeda's component method for a monohull or a
//! catamaran (Himeno 1981, "Prediction of ship roll damping — state of the
//! art", Univ. Michigan NA&ME report 239, §3; the same formulas as ITTC
//! Recommended Procedure 7.5-02-07-04.5, 2011, §2.2.2–2.2.5): skin friction,
//! eddy making, hull lift and bilge keels (normal force and hull pressure),
//! plus for catamarans the heave cross-flow drag of the demihulls, each as an
//! equivalent linear damping coefficient B (N·m·s/rad) at roll frequency ω
//! and amplitude φ_a. The wave (potential) part comes from the strip
//! sections themselves.
//!
//! Notation: L length, B beam, d draft, C_b block coefficient, OG the height
//! of the water line above the roll axis G (OG = −z_G, positive when G is
//! below the water line, Himeno's sign), U speed, ν kinematic viscosity.
//!
//! - Friction (Kato 1958; speed correction Tamiya & Komura 1972):
//!   S_f = L(1.7d + C_b B), r_f = [(0.887 + 0.145 C_b) S_f/L − 2 OG]/π,
//!   C_f = 1.328 R_n^{−1/2} with R_n = 3.22 r_f² φ_a² /(T ν) (T = 2π/ω, laminar
//!   flow: model scale; at full scale friction is negligible anyway),
//!   B_F = (4/3π) ρ S_f r_f³ φ_a ω C_f (1 + 4.1 U/(ωL)).
//! - Eddy making (Ikeda, Himeno & Tanaka 1978), per unit length
//!   B_E0' = (4/3π) ρ d⁴ ω φ_a C_R with
//!   C_R = (r_max/d)² C_P [(1 − f₁R/d)(1 − OG/d − f₁R/d) + f₂(H₀ − f₁R/d)²],
//!   f₁ = ½[1 + tanh(20σ − 14)], f₂ = ½(1 − cos πσ) − 1.5(1 − e^{−5(1−σ)}) sin²πσ,
//!   C_P = ½(0.87 e^{−γ} − 4 e^{−0.187γ} + 3), the velocity-ratio parameter
//!   γ = √π f₃ [r_max + (2M/H)√(A² + B²)] / [2d(1 − OG/d)√(H₀'σ')],
//!   f₃ = 1 + 4 e^{−1.65·10⁵(1−σ)²}, H₀' = H₀/(1 − OG/d), σ' = (σ − OG/d)/(1 − OG/d),
//!   and the Lewis-form quantities M, a₁, a₃, r_max(ψ), A, B, H of the section
//!   (ψ = 0 or ½ arccos[a₁(1 + a₃)/(4a₃)], whichever gives the larger r_max);
//!   H₀ = B/2d, σ = S/(Bd), the bilge radius R = 2d√[H₀(σ − 1)/(π − 4)]
//!   (capped at d and B/2). Speed: B_E = B_E0 (0.04ωL/U)²/(1 + (0.04ωL/U)²).
//! - Hull lift (Ikeda, Himeno & Tanaka 1978):
//!   B_L = (ρ/2) L d U k_N l₀ l_R [1 − 1.4 OG/l_R + 0.7 OG²/(l₀ l_R)],
//!   k_N = 2πd/L + κ(4.1 B/L − 0.045), κ = 0, 0.1, 0.3 for C_m ≤ 0.92, ≤ 0.97,
//!   ≤ 0.99 (0.3 above), l₀ = 0.3d, l_R = 0.5d.
//! - Bilge keels, normal-force component only (Ikeda, Komatsu, Himeno &
//!   Tanaka 1976; Himeno 1981 §3.5): a pair of keels of breadth b_BK over
//!   the stations within l_BK/2 of midship, per unit length
//!   B_N' = (8/3π) ρ r_b³ b_BK ω φ_a f² C_D with the bilge velocity factor
//!   f = 1 + 0.3 e^{−160(1−σ)}, C_D = 22.5 b_BK/(π r_b φ_a f) + 2.4 and the
//!   distance of the keel from the roll axis
//!   r_b = d√[(H₀ − 0.293R/d)² + (1 − OG/d − 0.293R/d)²]
//!   (from M = ½ρC_D b_BK (f r_b φ̇)|f r_b φ̇| r_b per keel, linearised with
//!   8/(3π)ωφ_a, two keels).
//! - Bilge keels, hull-pressure component (Ikeda, Komatsu, Himeno & Tanaka
//!   1976; Himeno 1981 §3.5; ITTC 2011 §2.2.5.1): the pressure the keels
//!   create on the hull, C_p⁺ = 1.2 in front of a keel (decreasing linearly
//!   along the girth to zero at the keel centre line and at the water line)
//!   and C_p⁻ = −22.5 b_BK/(π r_b φ_a f) − 1.2 behind it over the girth
//!   length S₀ = 0.3π f r_b φ_a + 1.95 b_BK, per unit length
//!   B_H' = (4/3π) ρ r_b² d² ω φ_a f² (−A C_p⁻ + B C_p⁺) with
//!   m₁ = R/d, m₂ = OG/d, m₃ = 1 − m₁ − m₂, m₄ = H₀ − m₁,
//!   m₅ = [0.414H₀ + 0.0651m₁² − (0.382H₀ + 0.0106)m₁]/[(H₀ − 0.215m₁)(1 − 0.215m₁)],
//!   m₆ = [0.414H₀ + 0.0651m₁² − (0.382 + 0.0106H₀)m₁]/[(H₀ − 0.215m₁)(1 − 0.215m₁)],
//!   m₇ = S₀/d − π m₁/4 and m₈ = m₇ + 0.414 m₁ when S₀ > πR/4, else m₇ = 0,
//!   m₈ = 1.414 m₁ (1 − cos(S₀/R)),
//!   A = (m₃ + m₄)m₈ − m₇², B = m₄³/[3(H₀ − 0.215m₁)] + (1 − m₁)²(2m₃ − m₂)/[6(1 −
//!   0.215m₁)] + m₁(m₃m₅ + m₄m₆): A and B are the girth integrals of that pressure
//!   model times the lever about the roll axis over a section with a flat
//!   bottom and side and a bilge arc of radius R (checked by quadrature in
//!   the tests; m₅, m₆ are Ikeda's fit of the arc part). The keels' wave
//!   component B_BKW is **not** included: Ikeda's method treats it as small
//!   against B_N + B_H (the keels sit deep at the bilge, where the
//!   wave-making of the roll motion is weak); no formula for it was
//!   available to us.
//! - Catamarans (multi-hull): each demihull's own friction, eddy, lift and
//!   bilge-keel terms about its own centre line (the monohull formulas on
//!   the demihull, roll axis at the same height), doubled, plus the
//!   cross-flow drag of each demihull's vertical velocity ±p φ̇ at the arm
//!   p, the dominant viscous term of a catamaran in roll (the eddy-making
//!   damping of a heaving section, Ikeda's own model being a drag law
//!   ½ρC_D B|w|w per unit length): per hull and length
//!   M = p · ½ρ C_D B(x) (pφ̇)|pφ̇|, linearised with Lorentz' 8/(3π) at the
//!   roll amplitude, B_HD = 2 · (8/3π) (ρ/2) C_D p³ ω φ_a ∫B(x) dx. C_D is
//!   the user's heave cross-flow drag coefficient of the demihull section
//!   (no default: it depends on the section shape and the
//!   Keulegan–Carpenter number 2πpφ_a/B; ITTC 2011 §2.4 gives
//!   multi-hull components, which were not available to us to compare).

use moorsim_core::error::{Error, Result};
use moorsim_core::quadrature::trapezoid;

use crate::hull::{Hull, Layout};
use crate::section::LewisForm;

/// Inputs of the Ikeda estimate that the hull geometry does not give.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkedaRoll {
    /// Roll amplitude φ_a of the equivalent linearisation, rad.
    pub roll_amplitude_rad: f64,
    /// Kinematic viscosity ν, m²/s.
    pub kinematic_viscosity_m2_s: f64,
    /// A pair of bilge keels (per demihull for a catamaran), or none.
    pub bilge_keels: Option<BilgeKeels>,
    /// Catamarans: the cross-flow drag coefficient C_D of a demihull section
    /// heaving with the roll velocity ±pφ̇ (required for catamarans, unused
    /// for monohulls).
    pub demihull_heave_drag_coefficient: Option<f64>,
}

/// A pair of bilge keels centred at midship.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BilgeKeels {
    /// Breadth (height) b_BK of each keel, m.
    pub breadth_m: f64,
    /// Length l_BK, m.
    pub length_m: f64,
}

/// The components (N·m·s/rad) at one roll frequency and speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkedaComponents {
    pub friction: f64,
    pub eddy: f64,
    pub lift: f64,
    /// Normal-force component of the bilge keels (0 without keels).
    pub bilge_keel_normal: f64,
    /// Hull-pressure component of the bilge keels (0 without keels).
    pub bilge_keel_hull_pressure: f64,
    /// Catamarans: the cross-flow drag of the demihulls' vertical motion ±pφ̇ (0 for monohulls).
    pub demihull_heave_drag: f64,
    /// Stations whose (B, d, σ) has no Lewis form: they add no eddy damping.
    pub stations_without_lewis_form: usize,
}

impl IkedaComponents {
    pub fn total(&self) -> f64 {
        self.friction
            + self.eddy
            + self.lift
            + self.bilge_keel_normal
            + self.bilge_keel_hull_pressure
            + self.demihull_heave_drag
    }
}

/// The eddy-making coefficient C_R of one section (module docs): waterline
/// breadth `beam_m`, draft `draft_m`, area coefficient `sigma`, height `og_m`
/// of the water line above the roll axis. `None` when the section has no
/// Lewis form.
pub fn eddy_coefficient(beam_m: f64, draft_m: f64, sigma: f64, og_m: f64) -> Option<f64> {
    let lewis = LewisForm::new(beam_m, draft_m, sigma).ok()?;
    let (a1, a3, m) = (lewis.a1, lewis.a3, lewis.scale_m);
    let d = draft_m;
    let h0 = beam_m / (2.0 * d);
    let pi = std::f64::consts::PI;
    let r_of = |psi: f64| {
        m * (((1.0 + a1) * psi.sin() - a3 * (3.0 * psi).sin()).powi(2)
            + ((1.0 - a1) * psi.cos() + a3 * (3.0 * psi).cos()).powi(2))
        .sqrt()
    };
    let mut psi = 0.0;
    if a3 != 0.0 {
        let c = a1 * (1.0 + a3) / (4.0 * a3);
        if c.abs() <= 1.0 {
            let psi2 = 0.5 * c.acos();
            if r_of(psi2) > r_of(0.0) {
                psi = psi2;
            }
        }
    }
    let r_max = r_of(psi);
    let big_a = -2.0 * a3 * (5.0 * psi).cos()
        + a1 * (1.0 - a3) * (3.0 * psi).cos()
        + ((6.0 - 3.0 * a1) * a3 * a3 + (a1 * a1 - 3.0 * a1) * a3 + a1 * a1) * psi.cos();
    let big_b = -2.0 * a3 * (5.0 * psi).sin()
        + a1 * (1.0 - a3) * (3.0 * psi).sin()
        + ((6.0 + 3.0 * a1) * a3 * a3 + (3.0 * a1 + a1 * a1) * a3 + a1 * a1) * psi.sin();
    let h = 1.0 + a1 * a1 + 9.0 * a3 * a3 + 2.0 * a1 * (1.0 - 3.0 * a3) * (2.0 * psi).cos()
        - 6.0 * a3 * (4.0 * psi).cos();
    let ogd = og_m / d;
    if !(ogd < 1.0) {
        return None;
    }
    let h0p = h0 / (1.0 - ogd);
    let sigma_p = (sigma - ogd) / (1.0 - ogd);
    if !(sigma_p > 0.0) {
        return None;
    }
    let f3 = 1.0 + 4.0 * (-1.65e5 * (1.0 - sigma).powi(2)).exp();
    let gamma = pi.sqrt() * f3 * (r_max + 2.0 * m / h * (big_a * big_a + big_b * big_b).sqrt())
        / (2.0 * d * (1.0 - ogd) * (h0p * sigma_p).sqrt());
    let c_p = 0.5 * (0.87 * (-gamma).exp() - 4.0 * (-0.187 * gamma).exp() + 3.0);
    let f1 = 0.5 * (1.0 + (20.0 * sigma - 14.0).tanh());
    let f2 = 0.5 * (1.0 - (pi * sigma).cos())
        - 1.5 * (1.0 - (-5.0 * (1.0 - sigma)).exp()) * (pi * sigma).sin().powi(2);
    let rb = if sigma < 1.0 {
        (2.0 * d * (h0 * (sigma - 1.0) / (pi - 4.0)).sqrt())
            .min(d)
            .min(0.5 * beam_m)
    } else {
        0.0
    };
    let rd = f1 * rb / d;
    let c_r = (r_max / d).powi(2) * c_p * ((1.0 - rd) * (1.0 - ogd - rd) + f2 * (h0 - rd).powi(2));
    Some(c_r.max(0.0))
}

/// The girth integrals (A, B) of Ikeda's bilge-keel hull-pressure model
/// (module docs): `h0` = B/2d, `m1` = R/d, `m2` = OG/d, `s0_over_d` = S₀/d.
pub fn bilge_keel_pressure_integrals(h0: f64, m1: f64, m2: f64, s0_over_d: f64) -> (f64, f64) {
    let pi = std::f64::consts::PI;
    let m3 = 1.0 - m1 - m2;
    let m4 = h0 - m1;
    let den = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1);
    let m5 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 * h0 + 0.0106) * m1) / den;
    let m6 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 + 0.0106 * h0) * m1) / den;
    let (m7, m8) = if s0_over_d > 0.25 * pi * m1 {
        let m7 = s0_over_d - 0.25 * pi * m1;
        (m7, m7 + 0.414 * m1)
    } else {
        let c = if m1 > 0.0 { (s0_over_d / m1).cos() } else { 1.0 };
        (0.0, 1.414 * m1 * (1.0 - c))
    };
    let a = (m3 + m4) * m8 - m7 * m7;
    let b = m4.powi(3) / (3.0 * (h0 - 0.215 * m1))
        + (1.0 - m1).powi(2) * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1))
        + m1 * (m3 * m5 + m4 * m6);
    (a, b)
}

/// Ikeda's friction, eddy and lift roll damping of a monohull at roll
/// frequency `omega_rad_s`, speed `speed_m_s`, roll axis at height `zg_m`
/// (z up from the water line).
pub fn components(
    hull: &Hull,
    input: &IkedaRoll,
    rho_kg_m3: f64,
    zg_m: f64,
    omega_rad_s: f64,
    speed_m_s: f64,
) -> Result<IkedaComponents> {
    if let Layout::Catamaran { half_separation_m: p } = hull.layout {
        let Some(c_d) = input.demihull_heave_drag_coefficient else {
            return Err(Error::invalid(
                "roll damping",
                "Ikeda's roll damping of a catamaran needs the demihull heave cross-flow drag coefficient",
            ));
        };
        if !(c_d > 0.0 && c_d.is_finite()) {
            return Err(Error::invalid(
                "roll damping",
                format!("the demihull heave drag coefficient {c_d} must be positive"),
            ));
        }
        let demihull = Hull {
            layout: Layout::Monohull,
            ..hull.clone()
        };
        let own = components(&demihull, input, rho_kg_m3, zg_m, omega_rad_s, speed_m_s)?;
        let x = hull.x();
        let breadths: Vec<f64> = hull
            .stations
            .iter()
            .map(|s| 2.0 * s.section.half_breadth_waterline())
            .collect();
        let heave = 2.0 * 8.0 / (3.0 * std::f64::consts::PI)
            * 0.5
            * rho_kg_m3
            * c_d
            * p.powi(3)
            * omega_rad_s
            * input.roll_amplitude_rad
            * trapezoid(&x, &breadths);
        return Ok(IkedaComponents {
            friction: 2.0 * own.friction,
            eddy: 2.0 * own.eddy,
            lift: 2.0 * own.lift,
            bilge_keel_normal: 2.0 * own.bilge_keel_normal,
            bilge_keel_hull_pressure: 2.0 * own.bilge_keel_hull_pressure,
            demihull_heave_drag: heave,
            stations_without_lewis_form: own.stations_without_lewis_form,
        });
    }
    let phi = input.roll_amplitude_rad;
    let nu = input.kinematic_viscosity_m2_s;
    if !(phi > 0.0 && phi < 1.0) {
        return Err(Error::invalid(
            "roll damping",
            format!("roll amplitude {phi} rad must be in (0, 1)"),
        ));
    }
    if !(nu > 0.0) {
        return Err(Error::invalid(
            "roll damping",
            "kinematic viscosity must be positive",
        ));
    }
    let w = omega_rad_s;
    let u = speed_m_s.max(0.0);
    let x = hull.x();
    let areas = hull.areas();
    let breadths = hull.waterline_breadths();
    let drafts: Vec<f64> = hull.stations.iter().map(|s| s.section.draft()).collect();
    let l = x.last().copied().unwrap_or(0.0) - x.first().copied().unwrap_or(0.0);
    let b = breadths.iter().copied().fold(0.0, f64::max);
    let d = drafts.iter().copied().fold(0.0, f64::max);
    let volume = trapezoid(&x, &areas);
    if !(l > 0.0 && b > 0.0 && d > 0.0 && volume > 0.0) {
        return Err(Error::invalid(
            "roll damping",
            "the hull has no length, beam, draft or volume",
        ));
    }
    let cb = volume / (l * b * d);
    let cm = areas
        .iter()
        .zip(breadths.iter().zip(&drafts))
        .map(|(s, (bb, dd))| {
            if *bb > 0.0 && *dd > 0.0 {
                s / (bb * dd)
            } else {
                0.0
            }
        })
        .fold(0.0, f64::max);
    let og = -zg_m;
    let pi = std::f64::consts::PI;
    // friction
    let s_f = l * (1.7 * d + cb * b);
    let r_f = ((0.887 + 0.145 * cb) * s_f / l - 2.0 * og) / pi;
    let friction = if r_f > 0.0 {
        let period = 2.0 * pi / w;
        let rn = 3.22 * r_f * r_f * phi * phi / (period * nu);
        let cf = 1.328 / rn.sqrt();
        4.0 / (3.0 * pi) * rho_kg_m3 * s_f * r_f.powi(3) * phi * w * cf * (1.0 + 4.1 * u / (w * l))
    } else {
        0.0
    };
    // eddy making
    let mut missing = 0;
    let per_length: Vec<f64> = (0..x.len())
        .map(|i| {
            let (bb, dd, s) = (breadths[i], drafts[i], areas[i]);
            if !(bb > 0.0 && dd > 0.0 && s > 0.0) {
                return 0.0;
            }
            match eddy_coefficient(bb, dd, (s / (bb * dd)).min(0.999), og) {
                Some(c_r) => 4.0 / (3.0 * pi) * rho_kg_m3 * dd.powi(4) * w * phi * c_r,
                None => {
                    missing += 1;
                    0.0
                }
            }
        })
        .collect();
    let eddy0 = trapezoid(&x, &per_length);
    let eddy = if u > 0.0 {
        let k = 0.04 * w * l / u;
        eddy0 * k * k / (1.0 + k * k)
    } else {
        eddy0
    };
    // lift
    let kappa = if cm <= 0.92 {
        0.0
    } else if cm <= 0.97 {
        0.1
    } else {
        0.3
    };
    let k_n = 2.0 * pi * d / l + kappa * (4.1 * b / l - 0.045);
    let (l0, lr) = (0.3 * d, 0.5 * d);
    let lift =
        0.5 * rho_kg_m3 * l * d * u * k_n * l0 * lr * (1.0 - 1.4 * og / lr + 0.7 * og * og / (l0 * lr));
    // bilge keels: normal-force component over the stations within l_BK/2 of midship
    let mut bilge_keel_normal = 0.0;
    let mut bilge_keel_hull_pressure = 0.0;
    if let Some(bk) = input.bilge_keels {
        if !(bk.breadth_m > 0.0 && bk.length_m > 0.0) {
            return Err(Error::invalid(
                "roll damping",
                "bilge keel breadth and length must be positive",
            ));
        }
        let xm = 0.5 * (x[0] + x[x.len() - 1]);
        let per: Vec<(f64, f64)> = (0..x.len())
            .map(|i| {
                let (bb, dd, s) = (breadths[i], drafts[i], areas[i]);
                if (x[i] - xm).abs() > 0.5 * bk.length_m || !(bb > 0.0 && dd > 0.0 && s > 0.0) {
                    return (0.0, 0.0);
                }
                let sigma = (s / (bb * dd)).min(0.999);
                let h0 = bb / (2.0 * dd);
                let rb = (2.0 * dd * (h0 * (sigma - 1.0) / (pi - 4.0)).sqrt())
                    .min(dd)
                    .min(0.5 * bb);
                let c = 1.0 - std::f64::consts::FRAC_1_SQRT_2;
                let r = dd * ((h0 - c * rb / dd).powi(2) + (1.0 - og / dd - c * rb / dd).powi(2)).sqrt();
                let f = 1.0 + 0.3 * (-160.0 * (1.0 - sigma)).exp();
                let c_d = 22.5 * bk.breadth_m / (pi * r * phi * f) + 2.4;
                let normal = 8.0 / (3.0 * pi) * rho_kg_m3 * r.powi(3) * bk.breadth_m * w * phi * f * f * c_d;
                // hull pressure
                let s0 = 0.3 * pi * f * r * phi + 1.95 * bk.breadth_m;
                let (a, b) = bilge_keel_pressure_integrals(h0, rb / dd, og / dd, s0 / dd);
                let cp_minus = -22.5 * bk.breadth_m / (pi * r * phi * f) - 1.2;
                let cp_plus = 1.2;
                let pressure = 4.0 / (3.0 * pi)
                    * rho_kg_m3
                    * r
                    * r
                    * dd
                    * dd
                    * w
                    * phi
                    * f
                    * f
                    * (-a * cp_minus + b * cp_plus);
                (normal, pressure)
            })
            .collect();
        let normal: Vec<f64> = per.iter().map(|v| v.0).collect();
        let pressure: Vec<f64> = per.iter().map(|v| v.1).collect();
        bilge_keel_normal = trapezoid(&x, &normal);
        bilge_keel_hull_pressure = trapezoid(&x, &pressure);
    }
    Ok(IkedaComponents {
        friction,
        eddy,
        lift: lift.max(0.0),
        bilge_keel_normal,
        bilge_keel_hull_pressure,
        demihull_heave_drag: 0.0,
        stations_without_lewis_form: missing,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A semicircle rolling about its centre (OG = 0) moves no fluid
    /// tangentially at separation points: Ikeda's C_P(γ) is constructed to
    /// vanish there (γ = √π/(2√σ) ≈ 1, C_P = 0.0016), while a box-like section
    /// (σ = 0.98) sheds strongly.
    #[test]
    fn eddy_coefficient_of_a_semicircle_about_its_centre_is_small() {
        let circle = eddy_coefficient(2.0, 1.0, std::f64::consts::FRAC_PI_4, 0.0).expect("circle");
        let boxy = eddy_coefficient(2.0, 1.0, 0.98, 0.0).expect("box");
        println!("C_R circle {circle:.5}, box-like {boxy:.5}");
        assert!(circle < 0.005, "{circle}");
        assert!(boxy > 0.1, "{boxy}");
        assert!(circle < 0.02 * boxy);
    }

    /// Ikeda's closed forms A, B of the bilge-keel hull-pressure model
    /// against direct quadrature of that model (module docs) over a section
    /// with a flat bottom, a bilge arc of radius R and a flat side (girth
    /// from the keel centre line / the water line; lever about the roll axis
    /// at OG below the water line): B (front, C_p⁺ linear in girth up to the
    /// keel at the middle of the arc) within 0.5 % (Ikeda's m₅, m₆ are a fit
    /// of the arc part; measured ≤ 0.1 %), A (back, constant over S₀ on both
    /// sides of the keel) within 0.1 % (the rounded √2 − 1 = 0.414 and √2 =
    /// 1.414), for S₀ beyond and within the half arc πR/4, and R = 0.
    #[test]
    fn bilge_keel_pressure_integrals_match_quadrature() {
        let pi = std::f64::consts::PI;
        let simpson = |f: &dyn Fn(f64) -> f64, a: f64, b: f64| {
            let n = 2000;
            let h = (b - a) / n as f64;
            (0..=n)
                .map(|i| {
                    let w = if i == 0 || i == n {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    w * f(a + h * i as f64)
                })
                .sum::<f64>()
                * h
                / 3.0
        };
        for &(h0, m1, m2, s0) in &[
            (1.3, 0.2, 0.0, 0.5),
            (1.3, 0.2, 0.2, 0.05),
            (2.0, 0.4, -0.2, 0.8),
            (1.0, 0.5, 0.1, 0.3),
            (1.5, 0.0, 0.1, 0.4),
        ] {
            let (m3, m4) = (1.0 - m1 - m2, h0 - m1);
            // levers (per d) of the inward normal pressure: bottom flat y, side flat
            // depth − OG, arc angle α from the bottom tangent point
            let arc_bottom = |a: f64| m4 * a.cos() - m3 * a.sin();
            let arc_side = |a: f64| m3 * a.sin() - m4 * a.cos();
            let (sb, ss) = (h0 - 0.215 * m1, 1.0 - 0.215 * m1); // girth to the keel
            let b_exact = simpson(&|y| y / sb * y, 0.0, m4)
                + simpson(&|a| (m4 + m1 * a) / sb * arc_bottom(a) * m1, 0.0, 0.25 * pi)
                + simpson(
                    &|a| ((1.0 - m1) + m1 * (0.5 * pi - a)) / ss * arc_side(a) * m1,
                    0.25 * pi,
                    0.5 * pi,
                )
                + simpson(&|z| z / ss * (z - m2), 0.0, 1.0 - m1);
            let arc_half = 0.25 * pi * m1;
            let a_exact = if s0 > arc_half {
                let rest = s0 - arc_half;
                simpson(&|a| arc_bottom(a) * m1, 0.0, 0.25 * pi)
                    + simpson(&|a| arc_side(a) * m1, 0.25 * pi, 0.5 * pi)
                    + simpson(&|s| m4 - s, 0.0, rest)
                    + simpson(&|s| m3 - s, 0.0, rest)
            } else {
                let da = s0 / m1;
                simpson(&|a| arc_bottom(a) * m1, 0.25 * pi - da, 0.25 * pi)
                    + simpson(&|a| arc_side(a) * m1, 0.25 * pi, 0.25 * pi + da)
            };
            let (a, b) = bilge_keel_pressure_integrals(h0, m1, m2, s0);
            println!(
                "H0 {h0} R/d {m1} OG/d {m2} S0/d {s0}: A {a:.5} (quadrature {a_exact:.5}), B {b:.5} ({b_exact:.5})"
            );
            assert!((a / a_exact - 1.0).abs() < 1e-3, "A {a} vs {a_exact}");
            assert!((b / b_exact - 1.0).abs() < 5e-3, "B {b} vs {b_exact}");
        }
    }
}
