//! The default irregular-frequency lid: what the case files
//! (`irregular_frequency_removal`) and the Python bindings (`lid=True` or a
//! panel size) build on a hull, so that both get the same lid from one place.
//!
//! The lid (extended boundary integral equation, Ohmatsu 1975; docs/theory/bem.md
//! §3) is a sheet of source panels on the interior waterplane:
//! - at the depth z = −[`drift::near_field_lid_depth_m`] (half of
//!   [`drift::NEAR_FIELD_LID_DEPTH_RATIO`] × the hull's top-row panel height;
//!   −10⁻³ × the hull's size if that is undefined), just below its own
//!   free-surface image, where the near-field drift does not see it;
//! - of panels of about the hull's mean panel size √(S/N) unless given;
//! - with its edge [`LID_GAP_PANELS`] × the lid's panel size inside the
//!   waterline (`Mesh::waterplane_lid_with_gap`): a lid that reaches the hull
//!   ends its source sheet on the hull's top-row panels, whose constant
//!   densities do not resolve it, and costs up to 6 % of the first-order
//!   coefficients below the irregular frequency; half a panel inside costs
//!   < 0.6 % and still removes the irregular frequency (docs/validation/bem.md,
//!   "The lid's first-order cost"; Capytaine's `generate_lid` keeps its panels
//!   inside the waterline the same way).

use moorsim_core::Result;
use moorsim_mesh::{LID_GAP_PANELS, Mesh};

use crate::drift;

/// The default lid panel size on `hull`: √(wetted area / panel count) over the
/// full hull (its symmetry images included), m.
pub fn default_panel_size_m(hull: &Mesh) -> f64 {
    let n_full = hull.n_panels_full().max(1) as f64;
    (hull.area_m2() * hull.symmetry.image_count() as f64 / n_full).sqrt()
}

/// The default lid's depth below the waterline, m (positive): the
/// near-field drift's [`drift::near_field_lid_depth_m`], or 10⁻³ × the hull's
/// size on a hull without a waterline (which then gets no lid: building one
/// is an error).
pub fn default_depth_m(hull: &Mesh) -> Result<f64> {
    Ok(drift::near_field_lid_depth_m(hull)?.unwrap_or(1e-3 * hull.bounding_size_m()))
}

/// The default irregular-frequency lid on `hull` with panels of about
/// `panel_size_m` (> 0; [`default_panel_size_m`] is the usual choice): at
/// z = −[`default_depth_m`], its edge [`LID_GAP_PANELS`] × `panel_size_m` inside
/// the waterline. Errors: a hull without a waterline (a submerged body needs no
/// lid), a panel size not > 0, a waterplane narrower than the gap on both sides
/// (use a smaller panel size).
pub fn default_lid(hull: &Mesh, panel_size_m: f64) -> Result<Mesh> {
    let z_m = -default_depth_m(hull)?;
    let gap_m = LID_GAP_PANELS * panel_size_m;
    hull.waterplane_lid_with_gap(panel_size_m, z_m, if gap_m.is_finite() { gap_m } else { 0.0 })
}

/// An estimate of the hull's first irregular frequency, rad/s: the first
/// interior Dirichlet eigenfrequency of the box round its waterplane and
/// draft (L × B the full body's extent at the waterline, T its deepest point):
/// φ = sin(πx/L) sin(πy/B) sinh k(z + T) with φ_z = Kφ on the waterplane,
///
/// ```text
/// k = π √(1/L² + 1/B²),   ω² = g k coth(kT)
/// ```
///
/// (John 1950; Ohmatsu 1975: the source method's integral equation is
/// singular there and above at the interior modes). Exact for a box; for a
/// body inside the box (a ship's tapered ends, a cylinder) the interior
/// domain is smaller, its eigenvalues larger, so this is about a lower bound
/// (a vertical cylinder: 0.96 of its J₀ mode's ω). It does not depend on the
/// water depth (the interior problem does not see the bottom). `None` for a
/// hull without a waterline.
pub fn first_irregular_frequency_estimate_rad_s(hull: &Mesh, g_m_s2: f64) -> Option<f64> {
    let full = hull.full();
    let scale = full.bounding_size_m().max(1e-9);
    let on_waterline = |v: &[f64; 3]| v[2].abs() <= 1e-6 * scale;
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for v in full.vertices.iter().filter(|v| on_waterline(v)) {
        for c in 0..2 {
            lo[c] = lo[c].min(v[c]);
            hi[c] = hi[c].max(v[c]);
        }
    }
    let (l, b) = (hi[0] - lo[0], hi[1] - lo[1]);
    let t = -full.vertices.iter().map(|v| v[2]).fold(f64::INFINITY, f64::min);
    if !(l > 0.0 && b > 0.0 && t > 0.0 && g_m_s2 > 0.0) {
        return None;
    }
    let k = std::f64::consts::PI * (1.0 / (l * l) + 1.0 / (b * b)).sqrt();
    Some((g_m_s2 * k / (k * t).tanh()).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use moorsim_mesh::generators::box_barge;

    #[test]
    fn default_lid_stops_half_a_panel_inside_the_waterline_below_z0() {
        // a 40 × 10 × 5 m box of 2.5 m panels: the lid's edge 1.25 m inside
        let hull = box_barge(40.0, 10.0, 5.0, 16, 4, 2, false).expect("box");
        let size = default_panel_size_m(&hull);
        assert!((size - 2.5).abs() < 1e-9, "size {size}");
        let lid = default_lid(&hull, size).expect("lid");
        let depth = default_depth_m(&hull).expect("depth");
        let (mut x_max, mut y_max) = (0.0f64, 0.0f64);
        for v in &lid.vertices {
            assert!((v[2] + depth).abs() < 1e-12, "lid at z = {}", v[2]);
            x_max = x_max.max(v[0].abs());
            y_max = y_max.max(v[1].abs());
        }
        assert!((x_max - (20.0 - 1.25)).abs() < 1e-9, "x edge {x_max}");
        assert!((y_max - (5.0 - 1.25)).abs() < 1e-9, "y edge {y_max}");
        // the lid's area is the waterplane less the gap's strip
        assert!(
            (lid.area_m2() - 37.5 * 7.5).abs() < 1e-6,
            "area {}",
            lid.area_m2()
        );
        assert!(default_lid(&hull, 0.0).is_err());
    }

    #[test]
    fn the_first_irregular_frequency_estimate_is_the_box_mode_and_below_the_cylinders() {
        // the box: its own interior mode (1,1), ω² = gk coth kT
        let b = box_barge(40.0, 10.0, 5.0, 8, 4, 2, true).expect("mesh");
        let k = std::f64::consts::PI * (1.0_f64 / 1600.0 + 1.0 / 100.0).sqrt();
        let exact = (9.81 * k / (k * 5.0).tanh()).sqrt();
        let est = first_irregular_frequency_estimate_rad_s(&b, 9.81).expect("waterline");
        assert!((est / exact - 1.0).abs() < 1e-12, "{est} vs {exact}");
        // the vertical cylinder R = 1 m, T = 2 m: its first interior Dirichlet
        // mode is J₀(kr) sinh k(z + T), k = j₀,₁/R = 2.404826 (Abramowitz &
        // Stegun Table 9.5); the box 2R × 2R gives k = π/√2 R⁻¹: below it
        let c = moorsim_mesh::generators::vertical_cylinder(1.0, 2.0, 32, 4, 8, false, true).expect("mesh");
        let k = 2.404_825_557_695_773_f64;
        let exact = (9.81 * k / (k * 2.0).tanh()).sqrt();
        let est = first_irregular_frequency_estimate_rad_s(&c, 9.81).expect("waterline");
        assert!(est < exact && est > 0.9 * exact, "{est} vs {exact}");
        // a submerged body has none
        let sphere = moorsim_mesh::generators::sphere(1.0, 3.0, 8, 4, true).expect("mesh");
        assert_eq!(first_irregular_frequency_estimate_rad_s(&sphere, 9.81), None);
    }
}
