//! The wave drift damping of a slow **sway** velocity, D_k2 = −∂X̄_k/∂V
//! (`velocity_dof` 1), by the surge-velocity solve of
//! [`super::low_speed_drift`] on the body turned by −90° about z
//! (docs/theory/bem.md §7, "The sway stream").
//!
//! A stream along y is a stream along x on the turned body. With the turn
//! R: (x, y, z) → (y, −x, z) (so R ŷ = x̂):
//!
//! ```text
//! body        x′ = R x              (BemBody::quarter_turned; y = 0 ↔ x = 0)
//! velocity    V ŷ  →  U′ = V along x′
//! heading     (cos β′, sin β′) = R (cos β, sin β)  ⇒  β′ = β − 90°
//! 6×6 M, C    M′ = T M Tᵀ,  T = diag(R, R)  (forces and moments turn alike:
//!             I′_xx = I_yy, I′_yy = I_xx, C′₄₄ = C₅₅, C′₅₅ = C₄₄, …)
//! G           x_G′ = R x_G
//! back        D_·2 = Tᵀ D′_·1:  D₁₂ = −D′₂₁, D₂₂ = D′₁₁, D₃₂ = D′₃₁,
//!             D₄₂ = −D′₅₁, D₅₂ = D′₄₁, D₆₂ = D′₆₁
//! ```
//!
//! The encounter frequency follows: ω_e = ω₀ − kU′cos β′ = ω₀ − kV sin β.
//! The free surface, the Green function and the O(τ) construction are
//! invariant under a turn about the vertical, so nothing else changes. A
//! yaw rate is not a uniform stream (the relative velocity −r × x varies
//! over the hull), so no derivative in r is formed here.

use moorsim_core::Result;
use moorsim_hydro::hydro_db::WaveDriftDampingTable;

use super::double_body::DoubleBodyFlow;
use super::far_field::wave_drift_damping_far;
use super::low_speed_drift::{WaveDriftDamping, low_speed_method, wave_drift_damping_with_flow};
use super::solve::basis_flow;
use crate::analysis::AnalysisSpec;
use crate::body::BemBody;
use crate::control_surface::ControlSurface;

type Matrix6 = [[f64; 6]; 6];

/// R: (x, y, z) → (y, −x, z).
fn turn(v: [f64; 3]) -> [f64; 3] {
    [v[1], -v[0], v[2]]
}

/// Rᵀ: (x′, y′, z′) → (−y′, x′, z′).
fn turn_back(v: [f64; 3]) -> [f64; 3] {
    [-v[1], v[0], v[2]]
}

/// Tᵀ v′ of a 6-vector (force and moment turned back alike).
fn turn_back6(v: [f64; 6]) -> [f64; 6] {
    let (f, m) = (turn_back([v[0], v[1], v[2]]), turn_back([v[3], v[4], v[5]]));
    [f[0], f[1], f[2], m[0], m[1], m[2]]
}

/// T M Tᵀ of a 6×6 matrix about the origin (T = diag(R, R)).
fn turn_matrix(m: &Matrix6) -> Matrix6 {
    // R as the index map of its rows: (R v)_i = sign_i v_{from_i}
    let (from, sign) = ([1, 0, 2, 4, 3, 5], [1.0, -1.0, 1.0, 1.0, -1.0, 1.0]);
    std::array::from_fn(|i| std::array::from_fn(|j| sign[i] * sign[j] * m[from[i]][from[j]]))
}

/// The body and the analysis turned by −90° about z (module docs).
pub(crate) fn turned_problem(body: &BemBody, spec: &AnalysisSpec) -> (BemBody, AnalysisSpec) {
    let mut s = spec.clone();
    s.mass_matrix = turn_matrix(&spec.mass_matrix);
    s.hydrostatic_stiffness = turn_matrix(&spec.hydrostatic_stiffness);
    s.external_damping = turn_matrix(&spec.external_damping);
    s.external_stiffness = turn_matrix(&spec.external_stiffness);
    s.cog_m = turn(spec.cog_m);
    s.headings_deg = spec.headings_deg.iter().map(|b| b - 90.0).collect();
    (body.quarter_turned(), s)
}

/// D_k2 = −∂X̄_k/∂V of one heading and fluid-frame frequency, V the body's
/// slow velocity along its y axis, by the central difference ±V (the step
/// `speed_m_s`, positive) on the turned body (module docs); `b1` of the
/// result holds D_k2 in the body's own axes, `heading_deg` the body's
/// heading, the drifts at ±V in the body's axes too.
pub fn sway_wave_drift_damping(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
) -> Result<WaveDriftDamping> {
    let (b, s) = turned_problem(body, spec);
    let flow = basis_flow(&b, s.settings.low_speed_basis_flow, s.settings.near_field_ratio)?;
    sway_on_turned(&b, &s, omega_rad_s, heading_deg, speed_m_s, flow.as_ref())
}

/// [`sway_wave_drift_damping`] on the turned body with its basis flow given.
fn sway_on_turned(
    turned: &BemBody,
    turned_spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
    flow: Option<&DoubleBodyFlow>,
) -> Result<WaveDriftDamping> {
    let d = wave_drift_damping_with_flow(
        turned,
        turned_spec,
        omega_rad_s,
        heading_deg - 90.0,
        speed_m_s,
        flow,
    )?;
    Ok(turned_back(d, heading_deg))
}

/// The derivatives `d` of the turned problem in the body's axes, at the
/// body's heading `heading_deg` (the turned problem's + 90°).
fn turned_back(d: WaveDriftDamping, heading_deg: f64) -> WaveDriftDamping {
    WaveDriftDamping {
        heading_deg,
        drift_minus: turn_back6(d.drift_minus),
        drift_plus: turn_back6(d.drift_plus),
        b1: turn_back6(d.b1),
        ..d
    }
}

/// D_k2 (k = 1, 2: the x, y forces; the others NaN) of one heading and
/// fluid-frame frequency by the far field, [`super::wave_drift_damping_far`]
/// on the turned body (module docs) with the control surface `cs` (a
/// vertical cylinder about the z axis: the turn leaves it unchanged), the
/// check of [`sway_wave_drift_damping`]. The step `speed_m_s` must keep
/// τK_eR ≲ 0.02 at the control surface, as for the surge derivatives.
pub fn sway_wave_drift_damping_far(
    body: &BemBody,
    spec: &AnalysisSpec,
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
    cs: &ControlSurface,
) -> Result<WaveDriftDamping> {
    let (b, s) = turned_problem(body, spec);
    let d = wave_drift_damping_far(&b, &s, omega_rad_s, heading_deg - 90.0, speed_m_s, cs)?;
    Ok(turned_back(d, heading_deg))
}

/// The `HydroDb` table of D_k2 for a sway velocity (`velocity_dof` 1,
/// method [`super::low_speed_method`] of the spec's basis flow) at every frequency and heading of `spec`, the
/// counterpart of [`super::wave_drift_damping_table`] (the same cost: two
/// O(τ) solves per frequency and heading); `progress(i, n)` after each
/// frequency.
pub fn sway_wave_drift_damping_table(
    body: &BemBody,
    spec: &AnalysisSpec,
    speed_m_s: f64,
    mut progress: impl FnMut(usize, usize),
) -> Result<WaveDriftDampingTable> {
    let (b, s) = turned_problem(body, spec);
    let (nw, nb) = (spec.omega_rad_s.len(), spec.headings_deg.len());
    let mut values = vec![vec![[0.0; 6]; nw]; nb];
    let flow = basis_flow(&b, s.settings.low_speed_basis_flow, s.settings.near_field_ratio)?;
    for (iw, &w) in spec.omega_rad_s.iter().enumerate() {
        for (ib, &h) in spec.headings_deg.iter().enumerate() {
            values[ib][iw] = sway_on_turned(&b, &s, w, h, speed_m_s, flow.as_ref())?.b1;
        }
        progress(iw + 1, nw);
    }
    Ok(WaveDriftDampingTable {
        method: low_speed_method(spec.settings.low_speed_basis_flow).to_string(),
        velocity_dof: 1,
        values,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// T M Tᵀ swaps I_xx and I_yy, keeps I_zz, and turns the products of
    /// inertia and the static moments as R does.
    #[test]
    fn turned_mass_matrix_swaps_roll_and_pitch() {
        let mut m = [[0.0; 6]; 6];
        for (i, v) in [1.0, 2.0, 3.0, 4.0, 5.0, 6.0].into_iter().enumerate() {
            m[i][i] = v;
        }
        // a G at (1, 2, -3) of unit mass: M[0][4] = m z_G, M[1][5] = m x_G, M[0][5] = -m y_G
        let (xg, yg, zg) = (1.0, 2.0, -3.0);
        m[0][4] = zg;
        m[4][0] = zg;
        m[1][3] = -zg;
        m[3][1] = -zg;
        m[0][5] = -yg;
        m[5][0] = -yg;
        m[1][5] = xg;
        m[5][1] = xg;
        let t = turn_matrix(&m);
        assert_eq!([t[0][0], t[1][1], t[2][2]], [2.0, 1.0, 3.0]);
        assert_eq!([t[3][3], t[4][4], t[5][5]], [5.0, 4.0, 6.0]);
        // the turned G is (y, −x, z) = (2, −1, −3)
        let [xt, yt, zt] = turn([xg, yg, zg]);
        assert_eq!([t[0][4], t[1][3], t[0][5], t[1][5]], [zt, -zt, -yt, xt]);
        assert_eq!(turn_back(turn([xg, yg, zg])), [xg, yg, zg]);
    }
}
