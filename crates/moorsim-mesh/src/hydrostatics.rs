//! Hydrostatics of a panel mesh and rigid-body mass properties.
//!
//! All surface integrals are evaluated **exactly** on the flat triangles of the
//! panels (a quadrilateral is split into triangles 1-2-3 and 1-3-4), so a mesh
//! whose panels are the true surface (a box) gives exact values, and a faceted
//! curved body gives the exact values of the polyhedron.
//!
//! With the outward normal n (out of the body) and the wetted surface S_b closed
//! by the waterplane A_wp at z = 0, Gauss' theorem gives (theory doc eqs. M-10…M-14)
//!
//! * volume, three ways: ∇ = ∫ x n₁ dS = ∫ y n₂ dS = ∫ z n₃ dS (the waterplane adds
//!   nothing to any of them); their spread measures how well the mesh is closed;
//! * centre of buoyancy: ∇ x_B = ∫ ½x² n₁ dS, ∇ y_B = ∫ ½y² n₂ dS, ∇ z_B = ∫ ½z² n₃ dS;
//! * waterplane moments: ∫_{A_wp} f(x, y) dA = −∫_{S_b} f n₃ dS for any f(x, y).
//!
//! The 6×6 stiffness follows the WAMIT User Manual (v7, §3.1), about a reference
//! point (x₀, y₀, z₀), X = x − x₀, Y = y − y₀:
//!
//! ```text
//! C33 = ρg A_wp            C34 = ρg ∫Y dA           C35 = −ρg ∫X dA
//! C44 = ρg ∫Y² dA + ρg∇(z_B − z₀) − mg(z_G − z₀)     C45 = −ρg ∫XY dA
//! C55 = ρg ∫X² dA + ρg∇(z_B − z₀) − mg(z_G − z₀)
//! C46 = −ρg∇(x_B − x₀) + mg(x_G − x₀)               C56 = −ρg∇(y_B − y₀) + mg(y_G − y₀)
//! ```
//! with C43 = C34, C53 = C35, C54 = C45 and C64 = C65 = 0 (the matrix is not
//! symmetric unless B and G are on one vertical).

use crate::mesh::{Mesh, cross, dot, sub};
use moorsim_core::{Error, Result, error::require_positive};

/// Mass properties of a rigid body: mass, centre of gravity and the inertia
/// tensor about the centre of gravity (body axes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    pub mass_kg: f64,
    /// Centre of gravity, m, body axes.
    pub cog_m: [f64; 3],
    /// Inertia tensor about the COG, kg·m²: diagonal = moments of inertia,
    /// off-diagonal = −(products of inertia), i.e. I_ij = ∫(r²δ_ij − r_i r_j) dm.
    pub inertia_cog_kg_m2: [[f64; 3]; 3],
}

impl MassProperties {
    /// From mass, COG and the radii of gyration (k_xx, k_yy, k_zz) about the COG:
    /// I = m·diag(k_xx², k_yy², k_zz²).
    pub fn from_radii_of_gyration(mass_kg: f64, cog_m: [f64; 3], radii_m: [f64; 3]) -> Result<Self> {
        require_positive("mass_kg", mass_kg)?;
        check_finite("cog_m", &cog_m)?;
        for (i, r) in radii_m.iter().enumerate() {
            if !(r.is_finite() && *r >= 0.0) {
                return Err(Error::invalid(
                    format!("radii_of_gyration_m[{i}]"),
                    format!("must be a finite number >= 0, got {r}"),
                ));
            }
        }
        let mut inertia = [[0.0; 3]; 3];
        for i in 0..3 {
            inertia[i][i] = mass_kg * radii_m[i] * radii_m[i];
        }
        Ok(MassProperties {
            mass_kg,
            cog_m,
            inertia_cog_kg_m2: inertia,
        })
    }

    /// From mass, COG and a 3×3 inertia tensor about the COG (checked symmetric
    /// within 1e-9 relative, with non-negative diagonal).
    pub fn from_inertia_tensor(
        mass_kg: f64,
        cog_m: [f64; 3],
        inertia_cog_kg_m2: [[f64; 3]; 3],
    ) -> Result<Self> {
        require_positive("mass_kg", mass_kg)?;
        check_finite("cog_m", &cog_m)?;
        let scale = (0..3).map(|i| inertia_cog_kg_m2[i][i].abs()).fold(0.0, f64::max);
        for i in 0..3 {
            check_finite("inertia_kg_m2", &inertia_cog_kg_m2[i])?;
            if inertia_cog_kg_m2[i][i] < 0.0 {
                return Err(Error::invalid(
                    "inertia_kg_m2",
                    format!("diagonal element [{i}][{i}] must be >= 0"),
                ));
            }
            for j in 0..3 {
                if (inertia_cog_kg_m2[i][j] - inertia_cog_kg_m2[j][i]).abs() > 1e-9 * scale.max(1e-300) {
                    return Err(Error::invalid(
                        "inertia_kg_m2",
                        format!("must be symmetric: [{i}][{j}] != [{j}][{i}]"),
                    ));
                }
            }
        }
        Ok(MassProperties {
            mass_kg,
            cog_m,
            inertia_cog_kg_m2,
        })
    }

    /// The 6×6 rigid-body mass matrix about `reference_m` (DOF order surge, sway,
    /// heave, roll, pitch, yaw), WAMIT User Manual §3.2 / Newman (1977) §7.2:
    /// `M = [[m·E, −m[r]×], [m[r]×, I_G + m(|r|²E − r rᵀ)]]` with r = COG − reference
    /// and `[r]×` the cross-product matrix (so M15 = m z_G, M16 = −m y_G, M24 = −m z_G, …).
    pub fn mass_matrix(&self, reference_m: [f64; 3]) -> [[f64; 6]; 6] {
        let m = self.mass_kg;
        let r = sub(self.cog_m, reference_m);
        let rx = [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]];
        let r2 = dot(r, r);
        let mut out = [[0.0; 6]; 6];
        for i in 0..3 {
            out[i][i] = m;
            for j in 0..3 {
                out[i][3 + j] = -m * rx[i][j];
                out[3 + i][j] = m * rx[i][j];
                let delta = if i == j { 1.0 } else { 0.0 };
                out[3 + i][3 + j] = self.inertia_cog_kg_m2[i][j] + m * (r2 * delta - r[i] * r[j]);
            }
        }
        out
    }
}

fn check_finite(what: &str, v: &[f64]) -> Result<()> {
    if v.iter().all(|c| c.is_finite()) {
        Ok(())
    } else {
        Err(Error::invalid(what, format!("must be finite, got {v:?}")))
    }
}

/// Raw surface integrals over the wetted surface (full body), exact on flat triangles.
#[derive(Debug, Clone, Copy, Default)]
struct SurfaceIntegrals {
    /// ∫ x n1, ∫ y n2, ∫ z n3.
    vol: [f64; 3],
    /// ∫ ½x² n1, ∫ ½y² n2, ∫ ½z² n3.
    first: [f64; 3],
    /// −∫ n3, −∫ x n3, −∫ y n3, −∫ x² n3, −∫ y² n3, −∫ xy n3 (waterplane moments).
    wp: [f64; 6],
    /// Wetted area.
    area: f64,
}

fn surface_integrals(mesh: &Mesh) -> SurfaceIntegrals {
    let mut s = SurfaceIntegrals::default();
    let mut add_tri = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        // Area vector S = n dA (outward when a, b, c run counter-clockwise seen from the fluid).
        let sv = cross(sub(b, a), sub(c, a)).map(|x| 0.5 * x);
        let area = dot(sv, sv).sqrt();
        if area == 0.0 {
            return;
        }
        s.area += area;
        let mean = |k: usize| (a[k] + b[k] + c[k]) / 3.0;
        // ∫ u v dA / A over a triangle = (Σ u_i v_i + Σu_i Σv_i) / 12.
        let quad = |k: usize, l: usize| {
            (a[k] * a[l] + b[k] * b[l] + c[k] * c[l] + (a[k] + b[k] + c[k]) * (a[l] + b[l] + c[l])) / 12.0
        };
        for k in 0..3 {
            s.vol[k] += sv[k] * mean(k);
            s.first[k] += sv[k] * 0.5 * quad(k, k);
        }
        s.wp[0] -= sv[2];
        s.wp[1] -= sv[2] * mean(0);
        s.wp[2] -= sv[2] * mean(1);
        s.wp[3] -= sv[2] * quad(0, 0);
        s.wp[4] -= sv[2] * quad(1, 1);
        s.wp[5] -= sv[2] * quad(0, 1);
    };
    for p in &mesh.panels {
        let [i0, i1, i2, i3] = p.vertices;
        let v = |i: usize| mesh.vertices[i];
        add_tri(v(i0), v(i1), v(i2));
        if !p.is_triangle() {
            add_tri(v(i0), v(i2), v(i3));
        }
    }
    s
}

/// Hydrostatic properties of a floating body (SI, body axes; the waterplane is z = 0).
#[derive(Debug, Clone, PartialEq)]
pub struct Hydrostatics {
    /// Displaced volume ∇, m³: the mean of the three divergence-theorem forms.
    /// Meaningful for a wetted surface closed by the plane z = 0 (check
    /// `volume_spread`); for a body standing on the sea floor without bottom
    /// panels only the x and y forms (`volume_forms_m3[0]`, `[1]`) are the volume,
    /// and the waterplane terms (from n₃) vanish.
    pub volume_m3: f64,
    /// The three forms ∫x n₁ dS, ∫y n₂ dS, ∫z n₃ dS, m³.
    pub volume_forms_m3: [f64; 3],
    /// (max − min) / |mean| of the three volume forms: 0 (to rounding) for a mesh
    /// closed by the plane z = 0; larger values flag holes or a waterline off z = 0.
    pub volume_spread: f64,
    /// Centre of buoyancy (x_B, y_B, z_B), m.
    pub centre_of_buoyancy_m: [f64; 3],
    /// Wetted surface area, m².
    pub wetted_area_m2: f64,
    /// Waterplane area A_wp, m².
    pub waterplane_area_m2: f64,
    /// Centre of flotation (waterplane centroid) (x_F, y_F), m.
    pub waterplane_centroid_m: [f64; 2],
    /// Waterplane second moments about the body origin: [∫x² dA, ∫y² dA, ∫xy dA], m⁴.
    pub waterplane_moments_origin_m4: [f64; 3],
    /// Transverse second moment of the waterplane about its centroid, I_T = ∫(y − y_F)² dA, m⁴.
    pub waterplane_i_transverse_m4: f64,
    /// Longitudinal second moment about its centroid, I_L = ∫(x − x_F)² dA, m⁴.
    pub waterplane_i_longitudinal_m4: f64,
    /// BM_T = I_T / ∇, m.
    pub bm_transverse_m: f64,
    /// BM_L = I_L / ∇, m.
    pub bm_longitudinal_m: f64,
    /// GM_T = z_B + BM_T − z_G, m (only with mass properties).
    pub gm_transverse_m: Option<f64>,
    /// GM_L = z_B + BM_L − z_G, m (only with mass properties).
    pub gm_longitudinal_m: Option<f64>,
    /// Reference point of the stiffness (and mass) matrix, m.
    pub reference_point_m: [f64; 3],
    /// Hydrostatic + gravitational stiffness (WAMIT §3.1) about the reference
    /// point. Without mass properties the gravity terms (−mg z_G in C44/C55,
    /// +mg x_G in C46, +mg y_G in C56) are left out.
    pub stiffness: [[f64; 6]; 6],
    /// Mass of the displaced water ρ∇, kg.
    pub displaced_mass_kg: f64,
}

impl Hydrostatics {
    /// Hydrostatics of `mesh` (symmetry images included) in water of density
    /// `rho_kg_m3` and gravity `g_m_s2`, stiffness about `reference_point_m`,
    /// with the gravity terms from `mass` when given.
    ///
    /// Errors: an empty mesh, a non-positive volume ("normals point into the
    /// body"), non-positive ρ or g.
    pub fn compute(
        mesh: &Mesh,
        rho_kg_m3: f64,
        g_m_s2: f64,
        reference_point_m: [f64; 3],
        mass: Option<&MassProperties>,
    ) -> Result<Self> {
        require_positive("rho_kg_m3", rho_kg_m3)?;
        require_positive("g_m_s2", g_m_s2)?;
        check_finite("reference point", &reference_point_m)?;
        if mesh.panels.is_empty() {
            return Err(Error::invalid("mesh", "has no panels"));
        }
        let full = mesh.full();
        let s = surface_integrals(&full);
        let volume_m3 = (s.vol[0] + s.vol[1] + s.vol[2]) / 3.0;
        let scale = full.bounding_size_m().powi(3).max(1e-300);
        if volume_m3 <= 1e-12 * scale {
            return Err(if volume_m3 < 0.0 {
                Error::invalid(
                    "mesh",
                    format!(
                        "normals point into the body; reverse the vertex order (Mesh::flip_normals) \
                         (signed volume {volume_m3:.6e} m³ < 0)"
                    ),
                )
            } else {
                Error::invalid(
                    "mesh",
                    "encloses no volume below z = 0 (is the body above the water?)",
                )
            });
        }
        let vmax = s.vol.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let vmin = s.vol.iter().copied().fold(f64::INFINITY, f64::min);
        let cb = [
            s.first[0] / volume_m3,
            s.first[1] / volume_m3,
            s.first[2] / volume_m3,
        ];
        let awp = s.wp[0];
        let (xf, yf) = if awp.abs() > 0.0 {
            (s.wp[1] / awp, s.wp[2] / awp)
        } else {
            (0.0, 0.0)
        };
        let i_t = s.wp[4] - awp * yf * yf;
        let i_l = s.wp[3] - awp * xf * xf;
        let bm_t = i_t / volume_m3;
        let bm_l = i_l / volume_m3;
        let (x0, y0, z0) = (reference_point_m[0], reference_point_m[1], reference_point_m[2]);
        // Waterplane moments about the reference point.
        let int_x = s.wp[1] - x0 * awp;
        let int_y = s.wp[2] - y0 * awp;
        let int_xx = s.wp[3] - 2.0 * x0 * s.wp[1] + x0 * x0 * awp;
        let int_yy = s.wp[4] - 2.0 * y0 * s.wp[2] + y0 * y0 * awp;
        let int_xy = s.wp[5] - x0 * s.wp[2] - y0 * s.wp[1] + x0 * y0 * awp;
        let rg = rho_kg_m3 * g_m_s2;
        let mut c = [[0.0; 6]; 6];
        c[2][2] = rg * awp;
        c[2][3] = rg * int_y;
        c[2][4] = -rg * int_x;
        c[3][3] = rg * (int_yy + volume_m3 * (cb[2] - z0));
        c[3][4] = -rg * int_xy;
        c[3][5] = -rg * volume_m3 * (cb[0] - x0);
        c[4][4] = rg * (int_xx + volume_m3 * (cb[2] - z0));
        c[4][5] = -rg * volume_m3 * (cb[1] - y0);
        if let Some(m) = mass {
            let mg = m.mass_kg * g_m_s2;
            c[3][3] -= mg * (m.cog_m[2] - z0);
            c[4][4] -= mg * (m.cog_m[2] - z0);
            c[3][5] += mg * (m.cog_m[0] - x0);
            c[4][5] += mg * (m.cog_m[1] - y0);
        }
        c[3][2] = c[2][3];
        c[4][2] = c[2][4];
        c[4][3] = c[3][4];
        Ok(Hydrostatics {
            volume_m3,
            volume_forms_m3: s.vol,
            volume_spread: (vmax - vmin) / volume_m3.abs(),
            centre_of_buoyancy_m: cb,
            wetted_area_m2: s.area,
            waterplane_area_m2: awp,
            waterplane_centroid_m: [xf, yf],
            waterplane_moments_origin_m4: [s.wp[3], s.wp[4], s.wp[5]],
            waterplane_i_transverse_m4: i_t,
            waterplane_i_longitudinal_m4: i_l,
            bm_transverse_m: bm_t,
            bm_longitudinal_m: bm_l,
            gm_transverse_m: mass.map(|m| cb[2] + bm_t - m.cog_m[2]),
            gm_longitudinal_m: mass.map(|m| cb[2] + bm_l - m.cog_m[2]),
            reference_point_m,
            stiffness: c,
            displaced_mass_kg: rho_kg_m3 * volume_m3,
        })
    }
}

/// Signed volume of the (full) mesh closed by z = 0, m³ (∫ z n₃ dS): positive
/// for outward normals. Cheap orientation test used by the mesh checks.
pub fn signed_volume_m3(mesh: &Mesh) -> f64 {
    let s = surface_integrals(&mesh.full());
    (s.vol[0] + s.vol[1] + s.vol[2]) / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generators::{box_barge, hemisphere, sphere, vertical_cylinder, wigley};
    use approx::assert_relative_eq;

    const RHO: f64 = 1025.0;
    const G: f64 = 9.81;

    /// Box barge L × B × T: every quantity is exact on the mesh (flat faces).
    #[test]
    fn box_barge_exact_hydrostatics_and_stiffness() {
        let (l, b, t) = (80.0, 20.0, 6.0);
        for half in [false, true] {
            let mesh = box_barge(l, b, t, 16, 6, 4, half).unwrap();
            let zg = -1.0;
            let mass =
                MassProperties::from_radii_of_gyration(RHO * l * b * t, [0.0, 0.0, zg], [7.0, 20.0, 20.0])
                    .unwrap();
            let h = Hydrostatics::compute(&mesh, RHO, G, [0.0; 3], Some(&mass)).unwrap();
            let v = l * b * t;
            println!(
                "box half={half}: V = {:.9} (exact {v}), spread {:.2e}, z_B = {:.9}, BM_T = {:.9} (exact {:.9}), BM_L = {:.9} (exact {:.9}), GM_T = {:.9}",
                h.volume_m3,
                h.volume_spread,
                h.centre_of_buoyancy_m[2],
                h.bm_transverse_m,
                b * b / (12.0 * t),
                h.bm_longitudinal_m,
                l * l / (12.0 * t),
                h.gm_transverse_m.unwrap()
            );
            assert_relative_eq!(h.volume_m3, v, max_relative = 1e-12);
            assert!(h.volume_spread < 1e-12);
            assert_relative_eq!(h.centre_of_buoyancy_m[2], -t / 2.0, max_relative = 1e-12);
            assert!(h.centre_of_buoyancy_m[0].abs() < 1e-9 && h.centre_of_buoyancy_m[1].abs() < 1e-9);
            assert_relative_eq!(h.waterplane_area_m2, l * b, max_relative = 1e-12);
            assert_relative_eq!(h.wetted_area_m2, l * b + 2.0 * (l + b) * t, max_relative = 1e-12);
            // BM_T = B²/(12T), BM_L = L²/(12T) for a box.
            assert_relative_eq!(h.bm_transverse_m, b * b / (12.0 * t), max_relative = 1e-12);
            assert_relative_eq!(h.bm_longitudinal_m, l * l / (12.0 * t), max_relative = 1e-12);
            let gm_t = -t / 2.0 + b * b / (12.0 * t) - zg;
            assert_relative_eq!(h.gm_transverse_m.unwrap(), gm_t, max_relative = 1e-12);
            // Hand formulae with m = ρ∇: C33 = ρgLB, C44 = ρg∇ GM_T, C55 = ρg∇ GM_L.
            let c = h.stiffness;
            assert_relative_eq!(c[2][2], RHO * G * l * b, max_relative = 1e-12);
            assert_relative_eq!(c[3][3], RHO * G * v * gm_t, max_relative = 1e-12);
            let gm_l = -t / 2.0 + l * l / (12.0 * t) - zg;
            assert_relative_eq!(c[4][4], RHO * G * v * gm_l, max_relative = 1e-12);
            for (i, j) in [(2, 3), (2, 4), (3, 4), (3, 5), (4, 5), (0, 0), (1, 1), (5, 5)] {
                assert!(
                    c[i][j].abs() < 1e-6 * c[2][2],
                    "C{}{} = {}",
                    i + 1,
                    j + 1,
                    c[i][j]
                );
            }
        }
    }

    /// About a reference point offset from the origin the coupling terms appear:
    /// C34 = ρg A (y_F − y0), C35 = −ρg A (x_F − x0), C46 = −ρg∇(x_B − x0) + mg(x_G − x0), …
    #[test]
    fn box_stiffness_about_offset_reference_point() {
        let (l, b, t) = (40.0, 10.0, 4.0);
        let mesh = box_barge(l, b, t, 8, 4, 2, false).unwrap();
        let mut shifted = mesh.clone();
        shifted.translate([5.0, 2.0, 0.0]); // body centre at (5, 2, −T/2)
        let v = l * b * t;
        let mass = MassProperties::from_radii_of_gyration(0.9 * RHO * v, [4.0, 2.5, -0.5], [3.0, 10.0, 10.0])
            .unwrap();
        let r0 = [1.0, -1.0, -2.0];
        let h = Hydrostatics::compute(&shifted, RHO, G, r0, Some(&mass)).unwrap();
        let rg = RHO * G;
        let a = l * b;
        let (xf, yf) = (5.0 - r0[0], 2.0 - r0[1]);
        let c = h.stiffness;
        assert_relative_eq!(c[2][3], rg * a * yf, max_relative = 1e-12);
        assert_relative_eq!(c[2][4], -rg * a * xf, max_relative = 1e-12);
        assert_relative_eq!(c[3][2], c[2][3]);
        let iyy = a * b * b / 12.0 + a * yf * yf;
        let ixx = a * l * l / 12.0 + a * xf * xf;
        let mg = mass.mass_kg * G;
        let zb = -t / 2.0 - r0[2];
        let zg = mass.cog_m[2] - r0[2];
        assert_relative_eq!(c[3][3], rg * iyy + rg * v * zb - mg * zg, max_relative = 1e-12);
        assert_relative_eq!(c[4][4], rg * ixx + rg * v * zb - mg * zg, max_relative = 1e-12);
        assert_relative_eq!(c[3][4], -rg * a * xf * yf, max_relative = 1e-12);
        assert_relative_eq!(
            c[3][5],
            -rg * v * xf + mg * (mass.cog_m[0] - r0[0]),
            max_relative = 1e-12
        );
        assert_relative_eq!(
            c[4][5],
            -rg * v * yf + mg * (mass.cog_m[1] - r0[1]),
            max_relative = 1e-12
        );
        assert_eq!(c[5][3], 0.0);
        assert_eq!(c[5][4], 0.0);
    }

    /// Faceted sphere/hemisphere: the polyhedron volume converges to the sphere's
    /// at second order in the panel size (chord error ∝ h²).
    #[test]
    fn hemisphere_and_sphere_converge_at_second_order() {
        let r: f64 = 5.0;
        let exact_v = 2.0 / 3.0 * PI * r.powi(3);
        let exact_a = PI * r * r;
        let mut prev: Option<(f64, f64)> = None;
        for n in [8usize, 16, 32, 64] {
            let m = hemisphere(r, 2 * n, n / 2, true).unwrap();
            let h = Hydrostatics::compute(&m, RHO, G, [0.0; 3], None).unwrap();
            let ev = (h.volume_m3 - exact_v).abs() / exact_v;
            let ea = (h.waterplane_area_m2 - exact_a).abs() / exact_a;
            println!(
                "hemisphere n_theta = {}: V = {:.6} (exact {exact_v:.6}) err {ev:.3e}; Awp = {:.6} (exact {exact_a:.6}) err {ea:.3e}; z_B = {:.6} (exact {:.6})",
                2 * n,
                h.volume_m3,
                h.waterplane_area_m2,
                h.centre_of_buoyancy_m[2],
                -3.0 * r / 8.0
            );
            if let Some((pv, pa)) = prev {
                let (ov, oa) = ((pv / ev).log2(), (pa / ea).log2());
                println!("  observed order: volume {ov:.3}, waterplane {oa:.3}");
                assert!((ov - 2.0).abs() < 0.1 && (oa - 2.0).abs() < 0.1);
            }
            prev = Some((ev, ea));
        }
        // Exact waterplane polygon: regular 128-gon area (n/2) R² sin(2π/n).
        let m = hemisphere(r, 128, 32, false).unwrap();
        let h = Hydrostatics::compute(&m, RHO, G, [0.0; 3], None).unwrap();
        assert_relative_eq!(
            h.waterplane_area_m2,
            64.0 * r * r * (2.0 * PI / 128.0).sin(),
            max_relative = 1e-12
        );
        assert_relative_eq!(h.centre_of_buoyancy_m[2], -3.0 * r / 8.0, max_relative = 2e-3);
        // Submerged sphere: V → 4/3 π R³, no waterplane.
        let s = sphere(r, 10.0, 64, 32, false).unwrap();
        let hs = Hydrostatics::compute(&s, RHO, G, [0.0; 3], None).unwrap();
        let vs = 4.0 / 3.0 * PI * r.powi(3);
        println!(
            "submerged sphere 64x32: V = {:.6} (exact {vs:.6}) err {:.3e}, z_B = {:.9}",
            hs.volume_m3,
            (hs.volume_m3 - vs).abs() / vs,
            hs.centre_of_buoyancy_m[2]
        );
        // Same angular spacing (π/32) as the 64 × 16 hemisphere: the closed sphere's facets
        // are that hemisphere and its mirror image, so the relative errors are equal.
        let hh =
            Hydrostatics::compute(&hemisphere(r, 64, 16, true).unwrap(), RHO, G, [0.0; 3], None).unwrap();
        let eh = (hh.volume_m3 - exact_v) / exact_v;
        assert!(((hs.volume_m3 - vs) / vs - eh).abs() < 1e-6);
        assert!(hs.waterplane_area_m2.abs() < 1e-9);
        assert_relative_eq!(hs.centre_of_buoyancy_m[2], -10.0, max_relative = 1e-9);
    }

    /// Floating sphere, centre 0.7 m below the surface: the spherical cap
    /// V = πh²(3R − h)/3 with h = R + d, A_wp = π(R² − d²); second-order convergence.
    #[test]
    fn floating_sphere_cap() {
        let (r, d): (f64, f64) = (2.0, 0.7);
        let hcap = r + d;
        let v = PI * hcap * hcap * (3.0 * r - hcap) / 3.0;
        let a = PI * (r * r - d * d);
        let mut errs = Vec::new();
        for n in [16usize, 32, 64] {
            let h = Hydrostatics::compute(&sphere(r, d, 2 * n, n / 2, true).unwrap(), RHO, G, [0.0; 3], None)
                .unwrap();
            let (ev, ea) = ((h.volume_m3 - v).abs() / v, (h.waterplane_area_m2 - a).abs() / a);
            println!(
                "sphere cap n_theta = {}: V = {:.6} (exact {v:.6}) err {ev:.3e}; Awp err {ea:.3e}",
                2 * n,
                h.volume_m3
            );
            errs.push(ev);
        }
        assert!(errs[2] < 3e-3);
        assert!(((errs[1] / errs[2]).log2() - 2.0).abs() < 0.15);
    }

    /// Vertical cylinder: GM_T = z_B + R²/(4T) − z_G (I_T = πR⁴/4, ∇ = πR²T);
    /// the n-gon mesh converges at second order.
    #[test]
    fn vertical_cylinder_gm_t() {
        let (r, t, zg) = (10.0, 20.0, -12.0);
        let exact = -t / 2.0 + r * r / (4.0 * t) - zg;
        let mass = MassProperties::from_radii_of_gyration(1.0e6, [0.0, 0.0, zg], [1.0; 3]).unwrap();
        let mut errs = Vec::new();
        for n in [16usize, 32, 64] {
            let m = vertical_cylinder(r, t, n, 4, 4, false, true).unwrap();
            let h = Hydrostatics::compute(&m, RHO, G, [0.0; 3], Some(&mass)).unwrap();
            // Exact for the inscribed n-gon prism: A = (n/2) R² sin(2π/n), I = (n R⁴/24)(2 sin(2π/n) + sin(4π/n))/2.
            let e = (h.gm_transverse_m.unwrap() - exact).abs() / exact;
            println!(
                "cylinder n_theta = {n}: GM_T = {:.6} (exact {exact:.6}) rel err {e:.3e}",
                h.gm_transverse_m.unwrap()
            );
            errs.push(e);
        }
        assert!(errs[2] < 2e-3);
        assert!(((errs[1] / errs[2]).log2() - 2.0).abs() < 0.15);
    }

    #[test]
    fn wigley_volume_analytic() {
        let (l, b, t) = (100.0, 10.0, 6.25);
        let exact = 4.0 / 9.0 * l * b * t;
        let mut errs = Vec::new();
        for n in [10usize, 20, 40] {
            let m = wigley(l, b, t, 2 * n, n / 2, false).unwrap();
            let h = Hydrostatics::compute(&m, RHO, G, [0.0; 3], None).unwrap();
            let e = (h.volume_m3 - exact) / exact;
            println!(
                "Wigley {}x{}: V = {:.4} (exact {exact:.4}) rel err {e:.3e}, spread {:.2e}, Awp = {:.4} (exact {:.4})",
                2 * n,
                n / 2,
                h.volume_m3,
                h.volume_spread,
                h.waterplane_area_m2,
                2.0 / 3.0 * l * b
            );
            errs.push(e.abs());
        }
        assert!(errs[2] < 2e-3);
        assert!(((errs[1] / errs[2]).log2() - 2.0).abs() < 0.2);
    }

    #[test]
    fn mass_matrix_transfer() {
        let m = MassProperties::from_radii_of_gyration(2.0, [1.0, 2.0, 3.0], [1.0, 2.0, 3.0]).unwrap();
        let mm = m.mass_matrix([0.0; 3]);
        // WAMIT: M15 = m z_G, M16 = −m y_G, M24 = −m z_G, M26 = m x_G, M34 = m y_G, M35 = −m x_G.
        assert_eq!(mm[0][4], 6.0);
        assert_eq!(mm[0][5], -4.0);
        assert_eq!(mm[1][3], -6.0);
        assert_eq!(mm[1][5], 2.0);
        assert_eq!(mm[2][3], 4.0);
        assert_eq!(mm[2][4], -2.0);
        // Parallel axis: I44 = m k² + m (y² + z²) = 2 + 2·13.
        assert_eq!(mm[3][3], 2.0 + 26.0);
        assert_eq!(mm[3][4], -2.0 * 2.0);
        for i in 0..6 {
            for j in 0..6 {
                assert_eq!(mm[i][j], mm[j][i]);
            }
        }
        assert!(MassProperties::from_radii_of_gyration(-1.0, [0.0; 3], [1.0; 3]).is_err());
        let bad = [[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let e = MassProperties::from_inertia_tensor(1.0, [0.0; 3], bad).unwrap_err();
        assert!(e.to_string().contains("symmetric"), "{e}");
    }

    #[test]
    fn inverted_mesh_is_an_error() {
        let mut m = box_barge(10.0, 4.0, 2.0, 2, 2, 1, false).unwrap();
        m.flip_normals();
        let e = Hydrostatics::compute(&m, RHO, G, [0.0; 3], None).unwrap_err();
        assert!(
            e.to_string()
                .contains("normals point into the body; reverse the vertex order"),
            "{e}"
        );
    }

    use std::f64::consts::PI;
}
