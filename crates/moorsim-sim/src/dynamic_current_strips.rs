//! The three earlier relative-current models of the viscous dynamic
//! current contribution, Wichers (1988) §3.4.1, eqs. 3.4.1.10–3.4.1.12
//! (via `../shared/reference/wichers-ch3-viscous-current.md` §1.10).
//!
//! All three add to the quasi-steady loads (eq. 3.4.1.8) the potential part
//! of eq. 3.4.1.9, X1 = −(a22 − a11)V_c sin β ẋ6, X2 = −(a22 − a11)V_c cos β ẋ6
//! (see [`crate::current_load`]), and a viscous part from strips along the
//! hull, AP ≤ ℓ ≤ FP (ℓ from G, forward), in the local transverse relative
//! current w(ℓ) = v_cr − ẋ6ℓ (u_cr = −u_r, v_cr = −v_r), minus the same
//! integral without yaw rate (so the steady loads stay those of 3.4.1.8):
//!
//! * **Wichers 1979** [3-12]: X2D = ½ρT C2c(90°) ∫[w|w| − v_cr|v_cr|] dℓ,
//!   X6D the same with ℓ (exact polynomial integrals, as the still-water
//!   cross flow of [`crate::cross_flow_drag`]);
//! * **Molin & Bureau 1980** [3-13]: w√(w² + u_cr²) in place of w|w| (and
//!   v_cr V_cr);
//! * **Obokata 1983** [3-14]: yaw only, X6D = ½ρT ∫[C2c(ψ(ℓ))(w² + u_cr²) −
//!   C2c(ψ_cr)V_cr²] ℓ dℓ with ψ(ℓ) = atan2(w, u_cr), X2D = 0.
//!
//! The thesis finds all three underestimate the yaw moment of the measured
//! dynamic contribution; Molin and Obokata are close to its own fit at low
//! yaw rate (ẋ6 = −0.002 rad/s) and depart at −0.007 rad/s (§3.4.7).

use crate::cross_flow_drag::strip_integrals;

/// Which strip model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StripCurrentModel {
    /// Wichers 1979, eq. 3.4.1.10.
    Wichers1979,
    /// Molin & Bureau 1980, eq. 3.4.1.11.
    MolinBureau1980,
    /// Obokata 1983, eq. 3.4.1.12.
    Obokata1983,
}

/// The relative flow and hull of one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripFlow {
    /// u_cr = −u_r, m/s (current relative to the ship, forward).
    pub u_cr_m_s: f64,
    /// v_cr = −v_r, m/s (to port).
    pub v_cr_m_s: f64,
    /// Yaw rate ẋ6, rad/s.
    pub yaw_rate_rad_s: f64,
    /// AP and FP ordinates from G, m.
    pub hull_ends_from_g_m: [f64; 2],
    /// ½ρT, kg/m².
    pub half_rho_draft: f64,
}

/// Five-point Gauss–Legendre nodes and weights on [−1, 1].
const GAUSS5: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// ∫_AP^FP f(ℓ)[1, ℓ] dℓ by composite 5-point Gauss–Legendre on 16 panels
/// (the integrands are smooth when u_cr ≠ 0; within 1e-6 relative of an
/// adaptive Simpson rule for the models here, tested).
fn integrate(f: &dyn Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let panels = 16;
    let h = (b - a) / panels as f64;
    let (mut i0, mut i1) = (0.0, 0.0);
    for p in 0..panels {
        let mid = a + (p as f64 + 0.5) * h;
        for (x, w) in GAUSS5 {
            let l = mid + 0.5 * h * x;
            let v = f(l) * w * 0.5 * h;
            i0 += v;
            i1 += v * l;
        }
    }
    (i0, i1)
}

/// [X2D, X6D] of `model` for `flow`; `c2_beam` = C2c(90°) and `c2` the
/// transverse coefficient C2c(ψ) (Obokata).
pub fn viscous_dynamic(
    model: StripCurrentModel,
    flow: &StripFlow,
    c2_beam: f64,
    c2: &dyn Fn(f64) -> f64,
) -> [f64; 2] {
    let StripFlow {
        u_cr_m_s: u,
        v_cr_m_s: v,
        yaw_rate_rad_s: r,
        hull_ends_from_g_m: [ap, fp],
        half_rho_draft: k,
    } = *flow;
    if r == 0.0 {
        return [0.0, 0.0];
    }
    match model {
        StripCurrentModel::Wichers1979 => {
            let (a0, a1) = strip_integrals(v, -r, ap, fp);
            let (b0, b1) = strip_integrals(v, 0.0, ap, fp);
            [k * c2_beam * (a0 - b0), k * c2_beam * (a1 - b1)]
        }
        StripCurrentModel::MolinBureau1980 => {
            let speed = u.hypot(v);
            let local = |l: f64| {
                let w = v - r * l;
                w * w.hypot(u) - v * speed
            };
            let (i0, i1) = integrate(&local, ap, fp);
            [k * c2_beam * i0, k * c2_beam * i1]
        }
        StripCurrentModel::Obokata1983 => {
            let steady = c2(v.atan2(u)) * (u * u + v * v);
            let local = |l: f64| {
                let w = v - r * l;
                c2(w.atan2(u)) * (w * w + u * u) - steady
            };
            let (_, i1) = integrate(&local, ap, fp);
            [0.0, k * i1]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flow(u: f64, v: f64, r: f64) -> StripFlow {
        StripFlow {
            u_cr_m_s: u,
            v_cr_m_s: v,
            yaw_rate_rad_s: r,
            hull_ends_from_g_m: [-161.6, 148.4],
            half_rho_draft: 0.5 * 1025.0 * 18.9,
        }
    }

    /// In a beam current (u_cr = 0) Molin's √(w² + u²) is |w|: it equals
    /// Wichers 1979 to the quadrature error; and every model vanishes
    /// without yaw rate.
    #[test]
    fn molin_equals_wichers_1979_in_beam_current_and_all_vanish_without_yaw() {
        let c2 = |_: f64| 0.8;
        let f = flow(1e-9, 1.03, -0.004);
        let a = viscous_dynamic(StripCurrentModel::Wichers1979, &f, 0.8, &c2);
        let b = viscous_dynamic(StripCurrentModel::MolinBureau1980, &f, 0.8, &c2);
        for k in 0..2 {
            assert!(
                (a[k] - b[k]).abs() < 1e-5 * a[k].abs(),
                "{k}: {} vs {}",
                a[k],
                b[k]
            );
        }
        for m in [
            StripCurrentModel::Wichers1979,
            StripCurrentModel::MolinBureau1980,
            StripCurrentModel::Obokata1983,
        ] {
            assert_eq!(viscous_dynamic(m, &flow(-1.0, 0.3, 0.0), 0.8, &c2), [0.0, 0.0]);
        }
    }

    /// The composite Gauss rule against an adaptive Simpson integral of the
    /// Molin and Obokata integrands (head current, yaw rate −0.007 rad/s).
    #[test]
    fn gauss_rule_matches_adaptive_quadrature() {
        let c2 = |psi: f64| 0.8 * psi.sin() * psi.sin().abs();
        let (u, v, r) = (-1.0, 0.2, -0.007);
        let f = flow(u, v, r);
        let [ap, fp] = f.hull_ends_from_g_m;
        let k = f.half_rho_draft;
        let molin = viscous_dynamic(StripCurrentModel::MolinBureau1980, &f, 0.8, &c2);
        let m_ref = moorsim_core::quadrature::adaptive_simpson(
            |l| {
                let w = v - r * l;
                (w * w.hypot(u) - v * u.hypot(v)) * l
            },
            ap,
            fp,
            1e-9,
        )
        .unwrap();
        assert!((molin[1] - k * 0.8 * m_ref).abs() < 1e-6 * molin[1].abs());
        let obo = viscous_dynamic(StripCurrentModel::Obokata1983, &f, 0.8, &c2);
        let o_ref = moorsim_core::quadrature::adaptive_simpson(
            |l| {
                let w = v - r * l;
                (c2(w.atan2(u)) * (w * w + u * u) - c2(v.atan2(u)) * (u * u + v * v)) * l
            },
            ap,
            fp,
            1e-9,
        )
        .unwrap();
        assert!(
            (obo[1] - k * o_ref).abs() < 1e-6 * obo[1].abs(),
            "{} vs {}",
            obo[1],
            k * o_ref
        );
    }
}
