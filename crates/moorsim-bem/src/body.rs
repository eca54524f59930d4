//! The panelled body as the solver sees it: flat constant panels of the stored
//! part of the mesh, their mirror images (planes of symmetry), and the optional
//! interior free-surface lid for irregular-frequency removal.

use moorsim_core::{Error, Result};
use moorsim_mesh::{Mesh, Symmetry};

use crate::rankine::{FlatPanel, cross};

/// A constant panel: its flat geometry and its generalised normal
/// (n₁, n₂, n₃, (x × n)₁, (x × n)₂, (x × n)₃) about the body origin.
#[derive(Debug, Clone, Copy)]
pub struct BemPanel {
    pub flat: FlatPanel,
    /// Generalised normal, out of the body into the fluid, about the origin.
    pub generalised_normal: [f64; 6],
}

impl BemPanel {
    pub(crate) fn new(flat: FlatPanel) -> Self {
        let n = flat.normal;
        let r = cross(flat.centroid, n);
        BemPanel {
            flat,
            generalised_normal: [n[0], n[1], n[2], r[0], r[1], r[2]],
        }
    }

    /// The mirror image by the sign factors (sx, sy) on x and y; the vertex
    /// order is reversed when exactly one factor is −1 so the normal stays
    /// outward.
    fn mirrored(&self, s: [f64; 2]) -> Self {
        let f = |p: [f64; 3]| [s[0] * p[0], s[1] * p[1], p[2]];
        let p = &self.flat;
        let mut v = p.vertices.map(f);
        if s[0] * s[1] < 0.0 {
            if p.n_vertices == 4 {
                v = [v[0], v[3], v[2], v[1]];
            } else {
                v = [v[0], v[2], v[1], v[1]];
            }
        }
        let flat = FlatPanel {
            vertices: v,
            n_vertices: p.n_vertices,
            centroid: f(p.centroid),
            normal: f(p.normal),
            area: p.area,
            radius: p.radius,
        };
        BemPanel::new(flat)
    }
}

/// The body for the solver. Elements are the stored body panels followed by
/// the stored lid panels; the full surface is `images.len()` copies of them,
/// element `e` of image `m` having full index `m · n_elements + e`.
#[derive(Debug, Clone)]
pub struct BemBody {
    /// All elements of all images, image-major.
    pub elements: Vec<BemPanel>,
    /// Stored body panels per image.
    pub n_body: usize,
    /// Stored lid panels per image.
    pub n_lid: usize,
    /// The images as (sx, sy) sign factors, identity first (moorsim-mesh order).
    pub images: Vec<[f64; 2]>,
    pub symmetry: Symmetry,
}

impl BemBody {
    /// From the wetted-surface mesh (its stored part and symmetry flags) and an
    /// optional lid mesh (same symmetry, panels in the plane z = z_lid ≤ 0; its
    /// normals are set to +z whatever their vertex order).
    pub fn new(mesh: &Mesh, lid: Option<&Mesh>) -> Result<Self> {
        if mesh.panels.is_empty() {
            return Err(Error::invalid("mesh", "the mesh has no panels"));
        }
        let to_panel = |g: &moorsim_mesh::PanelGeometry| {
            BemPanel::new(FlatPanel::new(
                g.vertices_m,
                g.is_triangle,
                g.centroid_m,
                g.normal,
                g.area_m2,
            ))
        };
        let mut stored: Vec<BemPanel> = Vec::new();
        let above_tol_m = 1e-9 * mesh.bounding_size_m();
        for g in mesh.panel_geometry() {
            if !(g.area_m2 > 0.0) {
                continue;
            }
            if g.centroid_m[2] > above_tol_m {
                return Err(Error::invalid(
                    "mesh",
                    format!(
                        "panel centroid {:?} lies above the free surface z = 0; clip the mesh first",
                        g.centroid_m
                    ),
                ));
            }
            stored.push(to_panel(&g));
        }
        if stored.is_empty() {
            return Err(Error::invalid("mesh", "the mesh has no panel of positive area"));
        }
        let n_body = stored.len();
        let mut n_lid = 0;
        if let Some(lid) = lid {
            if lid.symmetry != mesh.symmetry {
                return Err(Error::invalid(
                    "lid",
                    "the lid mesh must have the symmetry of the body mesh",
                ));
            }
            // a lid on z = 0 coincides with its own free-surface image, whose
            // normal derivative there is then taken without its jump (a 15 %
            // error in surge damping of a cylinder against the lid just below)
            let lid_tol_m = 1e-6 * mesh.bounding_size_m();
            for g in lid.panel_geometry() {
                if !(g.area_m2 > 0.0) {
                    continue;
                }
                if g.centroid_m[2] > -lid_tol_m {
                    return Err(Error::invalid(
                        "lid",
                        format!(
                            "lid panel centroid {:?} lies on the free surface z = 0, where the lid coincides with its \
                             image; put the lid just below it (moorsim_bem::lid::default_lid, as irregular_frequency_removal does)",
                            g.centroid_m
                        ),
                    ));
                }
                let mut p = to_panel(&g);
                if p.flat.normal[2] < 0.0 {
                    let v = p.flat.vertices;
                    p.flat.vertices = if p.flat.n_vertices == 4 {
                        [v[0], v[3], v[2], v[1]]
                    } else {
                        [v[0], v[2], v[1], v[1]]
                    };
                }
                p.flat.normal = [0.0, 0.0, 1.0];
                stored.push(BemPanel::new(p.flat));
                n_lid += 1;
            }
        }
        Ok(BemBody::from_stored(stored, n_body, n_lid, mesh.symmetry))
    }

    /// The body of the stored panels `stored` (`n_body` body panels, then
    /// `n_lid` lid panels, outward normals) and their mirror images by
    /// `symmetry` (the stored part on the positive side of each plane).
    fn from_stored(stored: Vec<BemPanel>, n_body: usize, n_lid: usize, symmetry: Symmetry) -> BemBody {
        let images = symmetry.images();
        let mut elements = Vec::with_capacity(stored.len() * images.len());
        for s in &images {
            for p in &stored {
                elements.push(if *s == [1.0, 1.0] { *p } else { p.mirrored(*s) });
            }
        }
        BemBody {
            elements,
            n_body,
            n_lid,
            images,
            symmetry,
        }
    }

    /// The same body turned by −90° about z: a point (x, y, z) of the body
    /// goes to (y, −x, z), so the body's y axis becomes the new x axis. A
    /// plane of symmetry y = 0 becomes x = 0 and x = 0 becomes y = 0 (both
    /// planes the solver uses, so no symmetry is lost); where the stored
    /// part (x ≥ 0) lands on y < 0 it is replaced by its mirror image y → −y,
    /// the other half of the same symmetric body.
    pub(crate) fn quarter_turned(&self) -> BemBody {
        let symmetry = Symmetry {
            xz_plane: self.symmetry.yz_plane,
            yz_plane: self.symmetry.xz_plane,
        };
        let turn = |p: [f64; 3]| [p[1], -p[0], p[2]];
        let stored: Vec<BemPanel> = self.elements[..self.n_elements()]
            .iter()
            .map(|e| {
                let p = &e.flat;
                let flat = FlatPanel {
                    vertices: p.vertices.map(turn),
                    n_vertices: p.n_vertices,
                    centroid: turn(p.centroid),
                    normal: turn(p.normal),
                    area: p.area,
                    radius: p.radius,
                };
                let turned = BemPanel::new(flat);
                if self.symmetry.yz_plane {
                    turned.mirrored([1.0, -1.0])
                } else {
                    turned
                }
            })
            .collect();
        BemBody::from_stored(stored, self.n_body, self.n_lid, symmetry)
    }

    /// The same body without its lid (the stored body panels and their images).
    pub(crate) fn hull_only(&self) -> BemBody {
        BemBody::from_stored(
            self.elements[..self.n_body].to_vec(),
            self.n_body,
            0,
            self.symmetry,
        )
    }

    /// Elements per image (body + lid).
    pub fn n_elements(&self) -> usize {
        self.n_body + self.n_lid
    }

    /// Full index of element `e` of image `m`.
    pub fn full_index(&self, m: usize, e: usize) -> usize {
        m * self.n_elements() + e
    }

    /// Iterator over the full indices of the body (not lid) panels.
    pub fn body_indices(&self) -> impl Iterator<Item = usize> + '_ {
        let ne = self.n_elements();
        (0..self.images.len()).flat_map(move |m| (0..self.n_body).map(move |e| m * ne + e))
    }

    /// Number of parity sub-problems (= number of images).
    pub fn n_parities(&self) -> usize {
        self.images.len()
    }

    /// The character sign_p(m) of parity `p` for image `m`: parities are
    /// numbered like the images, parity p being odd about the planes in which
    /// image p mirrors.
    pub fn parity_sign(&self, p: usize, m: usize) -> f64 {
        let ip = self.images[p];
        let im = self.images[m];
        let mut s = 1.0;
        if ip[0] < 0.0 && im[0] < 0.0 {
            s = -s;
        }
        if ip[1] < 0.0 && im[1] < 0.0 {
            s = -s;
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A lid on z = 0 is refused (it coincides with its free-surface image);
    /// just below it is accepted.
    #[test]
    fn lid_on_the_free_surface_is_refused() {
        let hull =
            moorsim_mesh::generators::vertical_cylinder(1.0, 2.0, 16, 2, 4, false, false).expect("mesh");
        let on = hull.waterplane_lid_at(0.5, 0.0).expect("lid");
        let e = BemBody::new(&hull, Some(&on)).unwrap_err().to_string();
        assert!(e.contains("lid") && e.contains("below"), "{e}");
        let below = hull
            .waterplane_lid_at(0.5, -1e-3 * hull.bounding_size_m())
            .expect("lid");
        assert!(BemBody::new(&hull, Some(&below)).is_ok());
    }
}
