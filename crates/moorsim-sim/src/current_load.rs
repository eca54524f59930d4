//! Current loads on a slowly moving ship by the relative-current concept,
//! Wichers (1988) §3.4.
//!
//! Relative current (eq. 3.4.1.2–3.4.1.4, body axes, β = ψ_c − x6):
//! u_r = ẋ1 − V_c cos β, v_r = ẋ2 − V_c sin β, V_cr = √(u_r² + v_r²),
//! ψ_cr = atan2(−v_r, −u_r) (the direction the relative flow travels
//! towards, counter-clockwise from the bow; 180° = head current).
//!
//! Quasi-steady loads (eq. 3.4.1.8):
//! X1 = f₁·½ρLT C1c(ψ_cr) V_cr², X2 = ½ρLT C2c(ψ_cr) V_cr²,
//! X6 = ½ρL²T C6c(ψ_cr) V_cr² (about G), with the factor f₁ on the
//! longitudinal force (the thesis uses f₁ = 2 in every 3-DOF run, §5.3.4;
//! the default here is 1).
//!
//! Dynamic current contribution (eq. 3.4.6.5), model `wichers1988`:
//! X1dyn = −0.4 (a22 − a11) sin β V_c ẋ6,
//! X2dyn = −(a22 − a11) cos β V_c ẋ6 + X2D,  X6dyn = X6D, with the viscous
//! fits X2D, X6D of the thesis (coefficients X′ in ψ_cr and the draft
//! factor Q = (T − T40)/(T100 − T40), eq. 3.4.6.6). The fits carry 1/V_cr;
//! V_cr is bounded below by 1e-3 m/s there (the fit is valid for
//! V_c ≥ 1.03 m/s only).
//!
//! The coefficient curves of the thesis (Figure 3.18) are not legible; the
//! built-in [`GenericTankerCurrent`] is a short-wing/cross-flow model after
//! Leite, Aranha, Umeda & de Conti (1998), "Current forces in tankers and
//! bifurcation of equilibrium of turret systems", Appl. Ocean Res. 20,
//! 145–156, with its friction term matched to the thesis' legible values
//! C1c(0°) = +0.038 and C1c(180°) = −0.032 (loaded, low-speed towing).
//! See docs/theory/current-loads.md.

#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)] // `!(a > b)` also rejects NaN; index loops mirror the matrix algebra.

use moorsim_core::error::{Error, Result};
use moorsim_core::interp::PeriodicSpline;
use moorsim_core::table_io::parse_numeric_table;

use crate::dynamic_current_strips::{StripCurrentModel, StripFlow, viscous_dynamic};

use std::f64::consts::PI;

/// Three load coefficients C1(ψ), C2(ψ), C6(ψ) of a relative flow angle,
/// as periodic cubic splines over the circle (angles in radians inside).
#[derive(Debug, Clone, PartialEq)]
pub struct AngularCoefficients {
    splines: [PeriodicSpline; 3],
}

impl AngularCoefficients {
    /// From a table over 0° ≤ ψ ≤ 180° (mirrored with port/starboard
    /// symmetry: C1(−ψ) = C1(ψ), C2(−ψ) = −C2(ψ), C6(−ψ) = −C6(ψ)) or over
    /// [0°, 360°).
    pub fn new(heading_deg: &[f64], c: [&[f64]; 3], name: &str) -> Result<AngularCoefficients> {
        let n = heading_deg.len();
        if n < 3 || c.iter().any(|v| v.len() != n) {
            return Err(Error::invalid(
                name,
                "needs at least 3 angles and one value of each coefficient per angle",
            ));
        }
        for w in heading_deg.windows(2) {
            if !(w[1] > w[0]) {
                return Err(Error::invalid(name, "angles must increase strictly"));
            }
        }
        let (first, last) = (heading_deg[0], heading_deg[n - 1]);
        let half = first.abs() < 1e-9 && (last - 180.0).abs() < 1e-9;
        if !(half || (first >= 0.0 && last < 360.0)) {
            return Err(Error::invalid(
                name,
                "give the angles over 0..180 deg (mirrored by symmetry) or over [0, 360) deg",
            ));
        }
        let mut splines = Vec::with_capacity(3);
        for (k, values) in c.iter().enumerate() {
            let (mut x, mut y): (Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new());
            let sign = if k == 0 { 1.0 } else { -1.0 };
            for i in 0..n {
                x.push(heading_deg[i].to_radians());
                let mut v = values[i];
                if half && k > 0 && (i == 0 || i == n - 1) {
                    v = 0.0;
                }
                y.push(v);
            }
            if half {
                for i in (1..n - 1).rev() {
                    x.push((360.0 - heading_deg[i]).to_radians());
                    y.push(sign * values[i]);
                }
            }
            splines.push(PeriodicSpline::new(x, y, 2.0 * PI, name)?);
        }
        let [a, b, c]: [PeriodicSpline; 3] = splines.try_into().expect("three splines");
        Ok(AngularCoefficients { splines: [a, b, c] })
    }

    /// Read a CSV with columns `heading_deg, c1, c2, c6` (`#` comments and
    /// an optional header line).
    pub fn from_csv_str(text: &str, source_name: &str) -> Result<AngularCoefficients> {
        let table = parse_numeric_table(text, source_name)?;
        table.require_columns(4, "heading_deg, c1, c2, c6")?;
        let h = table.column(0);
        let (c1, c2, c6) = (table.column(1), table.column(2), table.column(3));
        AngularCoefficients::new(&h, [&c1, &c2, &c6], source_name)
            .map_err(|e| Error::table(source_name, None, e.to_string()))
    }

    /// ([C1, C2, C6], [dC1/dψ, dC2/dψ, dC6/dψ] per radian) at `psi_rad`.
    pub fn eval(&self, psi_rad: f64) -> ([f64; 3], [f64; 3]) {
        let mut c = [0.0; 3];
        let mut d = [0.0; 3];
        for k in 0..3 {
            let (v, s) = self.splines[k].eval_with_derivative(psi_rad);
            c[k] = v;
            d[k] = s;
        }
        (c, d)
    }
}

/// The built-in generic tanker current coefficients (Leite et al. 1998
/// form; docs/theory/current-loads.md), ψ = ψ_cr (0 = current from astern):
///
/// C1c = c_f(ψ) cos ψ + (πT/8L)(cos 3ψ − cos ψ), c_f = `c1_following`
/// for cos ψ ≥ 0 and `c1_head` for cos ψ < 0;
/// C2c = (C_Y − πT/2L) sin ψ|sin ψ| + (πT/2L) sin³ψ + (πT/L)(1 + 0.4 C_B B/T) sin ψ|cos ψ|;
/// C6c = −(πT/L) sin ψ cos ψ − ((1 + |cos ψ|)/2)² (πT/L)(½ − 2.4T/L) sin ψ|cos ψ|
///       + (x_Y/L) C_Y sin ψ|sin ψ|,
/// where x_Y is the ordinate (from G) of the cross-flow force (midship:
/// x_Y = −F_B).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GenericTankerCurrent {
    /// T/L.
    pub draft_over_length: f64,
    /// B/T.
    pub breadth_over_draft: f64,
    /// Block coefficient C_B.
    pub block_coefficient: f64,
    /// Cross-flow drag coefficient of the midship section C_Y (= C2c(90°)).
    pub cross_flow_coefficient: f64,
    /// x_Y/L, the cross-flow force's ordinate from G over L.
    pub cross_flow_centre_over_length: f64,
    /// Magnitude of C1c(0°) (current from astern), +0.038 in the thesis.
    pub c1_following: f64,
    /// Magnitude of C1c(180°) (head current), 0.032 in the thesis.
    pub c1_head: f64,
}

impl GenericTankerCurrent {
    /// ([C1, C2, C6], derivatives per radian) at ψ_cr.
    pub fn eval(&self, psi: f64) -> ([f64; 3], [f64; 3]) {
        let t_l = self.draft_over_length;
        let (s, c) = psi.sin_cos();
        let (s3, c3) = (3.0 * psi).sin_cos();
        let sa = s.abs();
        let ca = c.abs();
        let sgc = if c >= 0.0 { 1.0 } else { -1.0 };
        let cf = if c >= 0.0 { self.c1_following } else { self.c1_head };
        let k8 = PI * t_l / 8.0;
        let c1 = cf * c + k8 * (c3 - c);
        let d1 = -cf * s + k8 * (-3.0 * s3 + s);
        let cy = self.cross_flow_coefficient;
        let k2 = PI * t_l / 2.0;
        let k3 = PI * t_l * (1.0 + 0.4 * self.block_coefficient * self.breadth_over_draft);
        // s|s|, s³, s|c| and their derivatives.
        let ss = s * sa;
        let dss = 2.0 * sa * c;
        let s3v = s * s * s;
        let ds3 = 3.0 * s * s * c;
        let sc = s * ca;
        let dsc = c * ca - s * s * sgc;
        let c2 = (cy - k2) * ss + k2 * s3v + k3 * sc;
        let d2 = (cy - k2) * dss + k2 * ds3 + k3 * dsc;
        let km = PI * t_l;
        let kc = PI * t_l * (0.5 - 2.4 * t_l);
        let g = ((1.0 + ca) / 2.0).powi(2);
        let dg = (1.0 + ca) / 2.0 * (-s * sgc);
        let xy = self.cross_flow_centre_over_length;
        let c6 = -km * s * c - g * kc * sc + xy * cy * ss;
        let d6 = -km * (c * c - s * s) - (dg * sc + g * dsc) * kc + xy * cy * dss;
        ([c1, c2, c6], [d1, d2, d6])
    }
}

/// Hoerner's two-dimensional cross-flow drag coefficient of a ship
/// section against B/(2T), as digitised for Leite et al. (1998): linear
/// interpolation of the tabulated curve.
pub fn hoerner_cross_flow_coefficient(breadth_over_twice_draft: f64) -> f64 {
    const T: [(f64, f64); 20] = [
        (0.0108623, 1.96608),
        (0.176606, 1.96573),
        (0.353025, 1.89756),
        (0.451863, 1.78718),
        (0.472838, 1.58374),
        (0.492877, 1.27862),
        (0.493252, 1.21082),
        (0.558473, 1.08356),
        (0.646401, 0.998631),
        (0.833589, 0.87959),
        (0.988002, 0.828415),
        (1.30807, 0.759941),
        (1.63918, 0.691442),
        (1.85998, 0.657076),
        (2.31288, 0.630693),
        (2.59998, 0.596186),
        (3.00877, 0.586846),
        (3.45075, 0.585909),
        (3.7379, 0.559877),
        (4.00309, 0.559315),
    ];
    let x = breadth_over_twice_draft;
    if x <= T[0].0 {
        return T[0].1;
    }
    for w in T.windows(2) {
        if x <= w[1].0 {
            let f = (x - w[0].0) / (w[1].0 - w[0].0);
            return w[0].1 + f * (w[1].1 - w[0].1);
        }
    }
    T[T.len() - 1].1
}

/// Where current (or wind) coefficients come from.
#[derive(Debug, Clone, PartialEq)]
pub enum CurrentCoefficients {
    /// A user table.
    Table(AngularCoefficients),
    /// The built-in generic tanker model.
    Generic(GenericTankerCurrent),
}

impl CurrentCoefficients {
    /// ([C1, C2, C6], derivatives per radian) at ψ_cr.
    pub fn eval(&self, psi_rad: f64) -> ([f64; 3], [f64; 3]) {
        match self {
            CurrentCoefficients::Table(t) => t.eval(psi_rad),
            CurrentCoefficients::Generic(g) => g.eval(psi_rad),
        }
    }
}

/// Which parts of the current model are used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurrentModel {
    /// Quasi-steady relative-current loads only (eq. 3.4.1.8).
    RelativeCurrent,
    /// Quasi-steady loads plus the dynamic current contribution of
    /// eq. 3.4.6.5 (potential part and fitted viscous yaw-rate terms).
    Wichers1988,
    /// Quasi-steady + potential part (eq. 3.4.1.9) + an earlier viscous
    /// strip model (eqs. 3.4.1.10–12, [`crate::dynamic_current_strips`]).
    Strips(StripCurrentModel),
}

/// Relative flow seen by the ship (eq. 3.4.1.2–3.4.1.4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeFlow {
    /// Relative speed V_r, m/s.
    pub speed_m_s: f64,
    /// Direction of the relative flow, ψ_r (rad, towards, from the bow).
    pub angle_rad: f64,
}

/// The relative flow for a flow of speed `speed` towards earth direction
/// `direction_rad`, a ship at heading `heading_rad` with body velocities u, v.
pub fn relative_flow(speed: f64, direction_rad: f64, heading_rad: f64, u: f64, v: f64) -> RelativeFlow {
    let beta = direction_rad - heading_rad;
    let ur = u - speed * beta.cos();
    let vr = v - speed * beta.sin();
    RelativeFlow {
        speed_m_s: ur.hypot(vr),
        angle_rad: (-vr).atan2(-ur),
    }
}

/// A uniform current and the ship's current-load model.
#[derive(Debug, Clone, PartialEq)]
pub struct CurrentLoad {
    /// Current speed V_c, m/s.
    pub speed_m_s: f64,
    /// Direction the current flows towards, rad from earth x.
    pub direction_rad: f64,
    /// C1c, C2c, C6c.
    pub coefficients: CurrentCoefficients,
    /// Factor f₁ on the longitudinal quasi-steady force (thesis: 2).
    pub surge_factor: f64,
    /// Which terms.
    pub model: CurrentModel,
    /// ρ, kg/m³.
    pub rho_kg_m3: f64,
    /// L_pp, m.
    pub length_m: f64,
    /// T, m.
    pub draft_m: f64,
    /// a22 − a11, kg (the Munk coefficient of the potential dynamic part).
    pub munk_mass_kg: f64,
    /// Draft factor Q of the viscous fits (1 = loaded, 0 = 40 % draft).
    pub draft_factor_q: f64,
    /// AP and FP ordinates from G, m (the strip models' integration range).
    pub hull_ends_from_g_m: [f64; 2],
}

/// The viscous yaw-rate coefficients of eq. 3.4.6.5 at ψ_cr and Q:
/// sway [X′2Vr, X′2V|r|, X′2r², X′2r|r|, X′2r³/V, X′2|r³|/V] and yaw
/// [X′6Vr, …] (Wichers ch. 3 §1.9, signs checked against Figs. 3.24/3.25).
pub fn wichers_viscous_coefficients(psi: f64, q: f64) -> ([f64; 6], [f64; 6]) {
    let (s, c) = psi.sin_cos();
    let c2 = (2.0 * psi).cos();
    let c3 = (3.0 * psi).cos();
    let x2 = [
        0.06435 - 0.03996 * c2 + 0.02654 * c3 + (0.00683 * c2 + 0.06634 * c3) * q,
        (-0.2207 + 0.1309 * q) * s,
        (0.3285 - 0.1527 * q) * s,
        0.02157 + 0.01484 * c2 - 0.03886 * c3 + (-0.00838 * c2 - 0.10804 * c3) * q,
        (0.01168 + 0.03286 * q) * c3,
        (-0.0664 + 0.05801 * q) * s,
    ];
    let x6 = [
        -0.05659 - 0.00656 * c + 0.0225 * c2 + (-0.02981 + 0.03072 * c + 0.01994 * c2) * q,
        (0.00722 + 0.01847 * q) * s,
        (-0.03753 - 0.01069 * q) * s,
        -0.01706 - 0.00512 * q + (0.019122 - 0.035002 * q) * c,
        (-0.007587 + 0.009023 * q) * c,
        (0.00982 + 0.00391 * q) * s,
    ];
    (x2, x6)
}

impl CurrentLoad {
    /// ½ρLT, ½ρLT, ½ρL²T: the prefactors of X1, X2, X6 per V².
    fn prefactors(&self) -> [f64; 3] {
        let k = 0.5 * self.rho_kg_m3 * self.length_m * self.draft_m;
        [k * self.surge_factor, k, k * self.length_m]
    }

    /// Body-axis loads [X1 (N), X2 (N), X6 (N·m)] on a ship at heading
    /// `heading_rad` with body velocities u, v (m/s) and yaw rate r (rad/s).
    pub fn loads(&self, heading_rad: f64, u: f64, v: f64, r: f64) -> [f64; 3] {
        let flow = relative_flow(self.speed_m_s, self.direction_rad, heading_rad, u, v);
        let (c, _) = self.coefficients.eval(flow.angle_rad);
        let k = self.prefactors();
        let v2 = flow.speed_m_s * flow.speed_m_s;
        let mut x = [k[0] * c[0] * v2, k[1] * c[1] * v2, k[2] * c[2] * v2];
        if self.model != CurrentModel::RelativeCurrent && r != 0.0 {
            let d = self.dynamic(heading_rad, flow, r);
            for i in 0..3 {
                x[i] += d[i];
            }
        }
        x
    }

    /// The dynamic contribution of a strip model: the potential part of
    /// eq. 3.4.1.9 plus the viscous strips.
    fn dynamic_strips(
        &self,
        model: StripCurrentModel,
        heading_rad: f64,
        flow: RelativeFlow,
        r: f64,
    ) -> [f64; 3] {
        let beta = self.direction_rad - heading_rad;
        let mu = self.munk_mass_kg;
        let vc = self.speed_m_s;
        // u_cr, v_cr: the relative flow's components towards ψ_cr.
        let (s, c) = flow.angle_rad.sin_cos();
        let strip_flow = StripFlow {
            u_cr_m_s: flow.speed_m_s * c,
            v_cr_m_s: flow.speed_m_s * s,
            yaw_rate_rad_s: r,
            hull_ends_from_g_m: self.hull_ends_from_g_m,
            half_rho_draft: 0.5 * self.rho_kg_m3 * self.draft_m,
        };
        let c2_beam = self.coefficients.eval(PI / 2.0).0[1];
        let c2 = |psi: f64| self.coefficients.eval(psi).0[1];
        let [x2d, x6d] = viscous_dynamic(model, &strip_flow, c2_beam, &c2);
        [-mu * beta.sin() * vc * r, -mu * beta.cos() * vc * r + x2d, x6d]
    }

    /// The dynamic current contribution [X1dyn, X2dyn, X6dyn]: eq. 3.4.6.5
    /// (`wichers1988`), or eq. 3.4.1.9 + a strip model; zero for the
    /// quasi-steady model.
    pub fn dynamic(&self, heading_rad: f64, flow: RelativeFlow, r: f64) -> [f64; 3] {
        match self.model {
            CurrentModel::RelativeCurrent => return [0.0; 3],
            CurrentModel::Strips(m) => return self.dynamic_strips(m, heading_rad, flow, r),
            CurrentModel::Wichers1988 => {}
        }
        let beta = self.direction_rad - heading_rad;
        let vc = self.speed_m_s;
        let mu = self.munk_mass_kg;
        let l = self.length_m;
        let vcr = flow.speed_m_s.max(1e-3);
        let (x2c, x6c) = wichers_viscous_coefficients(flow.angle_rad, self.draft_factor_q);
        let terms = [
            vcr * r,
            vcr * r.abs(),
            l * r * r,
            l * r * r.abs(),
            l * l * r * r * r / vcr,
            l * l * (r * r * r).abs() / vcr,
        ];
        let k = 0.5 * self.rho_kg_m3 * l * l * self.draft_m;
        let x2d: f64 = k * x2c.iter().zip(&terms).map(|(a, b)| a * b).sum::<f64>();
        let x6d: f64 = k * l * x6c.iter().zip(&terms).map(|(a, b)| a * b).sum::<f64>();
        [
            -0.4 * mu * beta.sin() * vc * r,
            -mu * beta.cos() * vc * r + x2d,
            x6d,
        ]
    }

    /// Linearisation at rest at heading ψ₀ (eq. 5.4.1.10 structure):
    /// returns (D, S) with `D[k][j]` = ∂X_k/∂ν_j (ν = u, v, r) and
    /// `S[k]` = ∂X_k/∂x6. The |r| terms of the viscous fit have no derivative
    /// at r = 0 and contribute nothing (their odd part is zero).
    pub fn linearise(&self, heading_rad: f64) -> ([[f64; 3]; 3], [f64; 3]) {
        let vc = self.speed_m_s;
        let beta = self.direction_rad - heading_rad;
        let (c, dc) = self.coefficients.eval(beta);
        let k = self.prefactors();
        let (sb, cb) = beta.sin_cos();
        let mut d = [[0.0; 3]; 3];
        let mut s = [0.0; 3];
        for i in 0..3 {
            d[i][0] = k[i] * vc * (dc[i] * sb - 2.0 * c[i] * cb);
            d[i][1] = k[i] * vc * (-dc[i] * cb - 2.0 * c[i] * sb);
            s[i] = -k[i] * vc * vc * dc[i];
        }
        if self.model == CurrentModel::Wichers1988 {
            let mu = self.munk_mass_kg;
            let (x2c, x6c) = wichers_viscous_coefficients(beta, self.draft_factor_q);
            let kk = 0.5 * self.rho_kg_m3 * self.length_m * self.length_m * self.draft_m;
            d[0][2] = -0.4 * mu * sb * vc;
            d[1][2] = -mu * cb * vc + kk * x2c[0] * vc.max(1e-3);
            d[2][2] = kk * self.length_m * x6c[0] * vc.max(1e-3);
        }
        if let CurrentModel::Strips(_) = self.model {
            // The strip integrals vanish at r = 0 for every (u, v): only the
            // ∂/∂r column is non-zero; central differences in r.
            let flow = relative_flow(vc, self.direction_rad, heading_rad, 0.0, 0.0);
            let h = 1e-6;
            let (p, m) = (
                self.dynamic(heading_rad, flow, h),
                self.dynamic(heading_rad, flow, -h),
            );
            for k in 0..3 {
                d[k][2] = (p[k] - m[k]) / (2.0 * h);
            }
        }
        (d, s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TF: f64 = 9806.65;

    fn loaded_tanker_dynamic(q: f64, draft: f64, munk_tf: f64) -> CurrentLoad {
        CurrentLoad {
            speed_m_s: 1.03,
            direction_rad: 0.0,
            coefficients: CurrentCoefficients::Generic(GenericTankerCurrent {
                draft_over_length: draft / 310.0,
                breadth_over_draft: 47.17 / draft,
                block_coefficient: 0.83,
                cross_flow_coefficient: 0.8,
                cross_flow_centre_over_length: -0.02,
                c1_following: 0.038,
                c1_head: 0.032,
            }),
            surge_factor: 1.0,
            model: CurrentModel::Wichers1988,
            rho_kg_m3: 0.1045 * TF,
            length_m: 310.0,
            draft_m: draft,
            munk_mass_kg: munk_tf * TF,
            draft_factor_q: q,
            hull_ends_from_g_m: [-161.6, 148.4],
        }
    }

    /// Reference: the values of eq. 3.4.6.5 tabulated in the ch. 3
    /// extraction §2.7 (derived there from the thesis' formula; the ship at
    /// rest so V_cr = V_c, ψ_cr = ψ_c − x6; loaded, V_c = 1.03 m/s,
    /// ẋ6 = −0.007 rad/s). They check the transcription of the 24 fitted
    /// coefficients, the prefactors and the signs.
    #[test]
    fn dynamic_contribution_reproduces_the_section_2_7_table() {
        let load = loaded_tanker_dynamic(1.0, 18.9, 23498.0);
        // (ψ_cr deg, X1dyn tf, X2dyn tf, X6dyn tf·m)
        let table = [
            (0.0f64, 0.0, 120.6, 19856.0),
            (45.0, 47.9, 153.3, 26433.0),
            (90.0, 67.8, 78.0, 34068.0),
            (135.0, 47.9, -68.0, 25557.0),
            (180.0, 0.0, -244.1, 18616.0),
            (225.0, -47.9, -303.5, 30044.0),
            (270.0, -67.8, -255.0, 40413.0),
            (315.0, -47.9, -82.2, 30920.0),
        ];
        for (deg, x1, x2, x6) in table {
            // Ship at heading −ψ_cr so that ψ_c − x6 = ψ_cr with ψ_c = 0.
            let heading = -deg.to_radians();
            let flow = relative_flow(1.03, 0.0, heading, 0.0, 0.0);
            let d = load.dynamic(heading, flow, -0.007);
            println!(
                "psi_cr {deg}: X1dyn {:.1} ({x1}) X2dyn {:.1} ({x2}) X6dyn {:.0} ({x6})",
                d[0] / TF,
                d[1] / TF,
                d[2] / TF
            );
            assert!((d[0] / TF - x1).abs() < 0.1, "X1dyn at {deg}");
            assert!((d[1] / TF - x2).abs() < 0.15, "X2dyn at {deg}");
            assert!((d[2] / TF - x6).abs() < 1.0e-3 * x6 + 1.0, "X6dyn at {deg}");
        }
    }

    #[test]
    fn generic_model_matches_the_legible_surge_values_and_symmetry() {
        let load = loaded_tanker_dynamic(1.0, 18.9, 23498.0);
        let (c0, _) = load.coefficients.eval(0.0);
        let (c180, _) = load.coefficients.eval(PI);
        assert!((c0[0] - 0.038).abs() < 1e-12 && (c180[0] + 0.032).abs() < 1e-12);
        assert!(c0[1].abs() < 1e-12 && c180[2].abs() < 1e-12);
        let (a, _) = load.coefficients.eval(0.7);
        let (b, _) = load.coefficients.eval(-0.7);
        assert!((a[0] - b[0]).abs() < 1e-12 && (a[1] + b[1]).abs() < 1e-12 && (a[2] + b[2]).abs() < 1e-12);
        // Beam current towards port pushes to port.
        let (c90, _) = load.coefficients.eval(PI / 2.0);
        assert!((c90[1] - 0.8).abs() < 1e-12);
        // Derivatives agree with central differences.
        for psi in [0.3, 1.2, 2.0, 2.9, 4.0, 5.5] {
            let (_, d) = load.coefficients.eval(psi);
            let h = 1e-6;
            let (p, _) = load.coefficients.eval(psi + h);
            let (m, _) = load.coefficients.eval(psi - h);
            for k in 0..3 {
                assert!((d[k] - (p[k] - m[k]) / (2.0 * h)).abs() < 1e-6, "{psi} {k}");
            }
        }
    }

    #[test]
    fn linearisation_matches_finite_differences_of_the_loads() {
        let load = loaded_tanker_dynamic(0.5, 13.23, 10185.0);
        let psi0 = 3.0;
        let (d, s) = load.linearise(psi0);
        let h = 1e-5;
        for j in 0..3 {
            let mut p = [0.0; 3];
            // The r|r| term's central difference is O(h L): a small yaw step.
            let h = if j == 2 { 1e-9 } else { h };
            p[j] = h;
            let fp = load.loads(psi0, p[0], p[1], p[2]);
            let fm = load.loads(psi0, -p[0], -p[1], -p[2]);
            for k in 0..3 {
                let fd = (fp[k] - fm[k]) / (2.0 * h);
                assert!(
                    (fd - d[k][j]).abs() <= 1e-5 * fd.abs().max(1e3),
                    "{k}{j}: {fd} vs {}",
                    d[k][j]
                );
            }
        }
        let fp = load.loads(psi0 + h, 0.0, 0.0, 0.0);
        let fm = load.loads(psi0 - h, 0.0, 0.0, 0.0);
        for k in 0..3 {
            let fd = (fp[k] - fm[k]) / (2.0 * h);
            assert!((fd - s[k]).abs() <= 1e-5 * fd.abs().max(1e3));
        }
    }

    #[test]
    fn table_coefficients_mirror_and_reject_bad_angles() {
        let h = [0.0, 45.0, 90.0, 135.0, 180.0];
        let c1 = [0.038, 0.02, 0.0, -0.02, -0.032];
        let c2 = [0.0, 0.4, 0.8, 0.4, 0.0];
        let c6 = [0.0, -0.05, -0.01, 0.05, 0.0];
        let t = AngularCoefficients::new(&h, [&c1, &c2, &c6], "t").unwrap();
        let (a, _) = t.eval((-45.0f64).to_radians());
        assert!((a[1] + 0.4).abs() < 1e-12 && (a[0] - 0.02).abs() < 1e-12);
        assert!(AngularCoefficients::new(&[0.0, 90.0, 400.0], [&c1[..3], &c2[..3], &c6[..3]], "t").is_err());
    }
    /// The earlier strip models of §3.4.1 against the thesis' own fit
    /// (loaded, V_c = 1.03 m/s, generic coefficients), on the relative
    /// current angles an SPM tanker sees (150°–210°, head current ± 30°).
    /// Thesis (§3.4.7, Figs. 3.26–3.30): all three underestimate the yaw
    /// moment of the dynamic contribution — asserted at ẋ6 = −0.007 rad/s
    /// (all angles, all three); at −0.002 rad/s Molin and Obokata are
    /// "close" to the fit — asserted for Molin's dynamic X6 as within 15 %
    /// (ours ≤ 11 %; the totals are not compared, they nearly cancel at
    /// 210°). Obokata's local C2c(ψ(ℓ)) inherits the generic
    /// coefficients' small C2c near head current and falls 40 % below the
    /// fit at 180° (within 15 % at 150° and 165°): reported, not asserted —
    /// it depends on the C2c curve the thesis' Figure 3.18 would have given.
    #[test]
    fn strip_models_underestimate_the_fitted_yaw_moment() {
        let fit = loaded_tanker_dynamic(1.0, 18.9, 23498.0);
        let strips = [
            StripCurrentModel::Wichers1979,
            StripCurrentModel::MolinBureau1980,
            StripCurrentModel::Obokata1983,
        ];
        for psi_deg in [150.0, 165.0, 180.0, 195.0, 210.0] {
            let heading = -f64::to_radians(psi_deg);
            for r in [-0.002, -0.007] {
                let flow = relative_flow(fit.speed_m_s, fit.direction_rad, heading, 0.0, 0.0);
                let reference = fit.dynamic(heading, flow, r)[2];
                for m in strips {
                    let model = CurrentLoad {
                        model: CurrentModel::Strips(m),
                        ..fit.clone()
                    };
                    let x6 = model.dynamic(heading, flow, r)[2];
                    let (total, total_fit) = (
                        model.loads(heading, 0.0, 0.0, r)[2],
                        fit.loads(heading, 0.0, 0.0, r)[2],
                    );
                    println!(
                        "psi_cr {psi_deg} deg, r {r}: X6dyn {m:?} {:.0} tf m vs fit {:.0} tf m; total X6 {:.0} vs {:.0} tf m",
                        x6 / TF,
                        reference / TF,
                        total / TF,
                        total_fit / TF
                    );
                    if r == -0.007 {
                        assert!(x6.abs() < reference.abs(), "{m:?} at {psi_deg} deg, r = {r}");
                    } else if m == StripCurrentModel::MolinBureau1980 {
                        assert!(
                            (x6 - reference).abs() < 0.15 * reference.abs(),
                            "{m:?} at {psi_deg} deg"
                        );
                    }
                }
            }
        }
    }
}
