//! Mesh generators for the standard bodies: box barge, vertical cylinder
//! (truncated or bottom-mounted), sphere and hemisphere, Wigley hull, and a ship
//! hull from a table of sectional offsets.
//!
//! Every generator returns the **wetted surface only** (nothing above z = 0),
//! closed at the waterline z = 0 (the waterline vertices lie exactly on z = 0),
//! with outward normals (vertex order counter-clockwise seen from the fluid). The
//! body is symmetric about y = 0; with `half = true` only the port half (y ≥ 0)
//! is returned with `symmetry.xz_plane = true` (WAMIT ISY = 1), otherwise the
//! full body. Shared vertices are merged, so the edge checks of
//! [`crate::checks`] see a closed surface.

use crate::mesh::{Mesh, Panel, Symmetry, quad_geometry};
use moorsim_core::{Error, Result, error::require_positive};
use std::f64::consts::PI;

/// Accumulates structured patches and turns them into a clean [`Mesh`].
struct Builder {
    vertices: Vec<[f64; 3]>,
    panels: Vec<Panel>,
}

impl Builder {
    fn new() -> Self {
        Builder {
            vertices: Vec::new(),
            panels: Vec::new(),
        }
    }

    /// Add a structured patch of `nu × nv` quads with corners `f(i, j)`,
    /// i = 0..=nu, j = 0..=nv. Panel (i, j) has vertices (i,j), (i+1,j), (i+1,j+1),
    /// (i,j+1), so its normal is along ∂f/∂u × ∂f/∂v.
    fn patch(&mut self, nu: usize, nv: usize, f: impl Fn(usize, usize) -> [f64; 3]) {
        let base = self.vertices.len();
        for j in 0..=nv {
            for i in 0..=nu {
                self.vertices.push(f(i, j));
            }
        }
        let id = |i: usize, j: usize| base + j * (nu + 1) + i;
        for j in 0..nv {
            for i in 0..nu {
                self.panels.push(Panel::quad(
                    id(i, j),
                    id(i + 1, j),
                    id(i + 1, j + 1),
                    id(i, j + 1),
                ));
            }
        }
    }

    /// Merge coincident vertices, collapse repeated indices into the triangle
    /// convention, drop zero-area panels and panels lying in the symmetry plane
    /// y = 0, and apply the symmetry choice.
    fn finish(self, half: bool) -> Mesh {
        let mut mesh = Mesh {
            vertices: self.vertices,
            panels: self.panels,
            symmetry: Symmetry {
                xz_plane: true,
                yz_plane: false,
            },
        };
        let size = mesh.bounding_size_m().max(1e-300);
        for v in &mut mesh.vertices {
            for c in v.iter_mut() {
                if c.abs() < 1e-12 * size {
                    *c = 0.0;
                }
            }
        }
        mesh.merge_vertices(1e-9 * size);
        normalise_panels(&mut mesh, 1e-14 * size * size);
        let tol = 1e-9 * size;
        mesh.panels
            .retain(|p| p.vertices.iter().any(|&i| mesh.vertices[i][1].abs() > tol));
        // A quad with three vertices on y = 0 (a hull's keel meeting its stem) folds a
        // triangle into the centreplane, which would coincide with its mirror image:
        // keep only the triangle around the off-plane vertex (the dropped part and its
        // mirror cancel in every surface integral).
        for p in &mut mesh.panels {
            if p.is_triangle() {
                continue;
            }
            let off: Vec<usize> = (0..4)
                .filter(|&k| mesh.vertices[p.vertices[k]][1].abs() > tol)
                .collect();
            if let [k] = off[..] {
                let v = p.vertices;
                *p = Panel::triangle(v[(k + 3) % 4], v[k], v[(k + 1) % 4]);
            }
        }
        compact_vertices(&mut mesh);
        if half { mesh } else { mesh.full() }
    }
}

/// Collapse cyclically repeated vertex indices (a quad with one repeated index
/// becomes a triangle `[a, b, c, c]`) and drop panels with fewer than three
/// distinct vertices or an area below `min_area_m2`.
pub(crate) fn normalise_panels(mesh: &mut Mesh, min_area_m2: f64) {
    let vertices = &mesh.vertices;
    mesh.panels = mesh
        .panels
        .iter()
        .filter_map(|p| {
            let mut ids: Vec<usize> = Vec::with_capacity(4);
            for &i in &p.vertices {
                if ids.last() != Some(&i) {
                    ids.push(i);
                }
            }
            while ids.len() > 1 && ids.first() == ids.last() {
                ids.pop();
            }
            let panel = match ids.len() {
                4 => Panel::quad(ids[0], ids[1], ids[2], ids[3]),
                3 => Panel::triangle(ids[0], ids[1], ids[2]),
                _ => return None,
            };
            let v = panel.vertices.map(|i| vertices[i]);
            (quad_geometry(v, panel.is_triangle()).area_m2 > min_area_m2).then_some(panel)
        })
        .collect();
}

/// Drop vertices no panel uses and renumber.
pub(crate) fn compact_vertices(mesh: &mut Mesh) {
    let mut map = vec![usize::MAX; mesh.vertices.len()];
    let mut vertices = Vec::new();
    for p in &mut mesh.panels {
        for i in p.vertices.iter_mut() {
            if map[*i] == usize::MAX {
                map[*i] = vertices.len();
                vertices.push(mesh.vertices[*i]);
            }
            *i = map[*i];
        }
    }
    mesh.vertices = vertices;
}

fn require_count(what: &str, n: usize, min: usize) -> Result<usize> {
    if n >= min {
        Ok(n)
    } else {
        Err(Error::invalid(what, format!("must be at least {min}, got {n}")))
    }
}

fn require_even(what: &str, n: usize) -> Result<usize> {
    require_count(what, n, 2)?;
    if n % 2 == 0 {
        Ok(n)
    } else {
        Err(Error::invalid(
            what,
            format!("must be even (the mesh is built symmetric about y = 0), got {n}"),
        ))
    }
}

/// A rectangular box barge: length `length_m` along x, beam `beam_m` along y,
/// draft `draft_m`; x ∈ [−L/2, L/2], y ∈ [−B/2, B/2], z ∈ [−T, 0]. `nx`, `ny`
/// (even), `nz` panels along, across and down; the bottom has nx × ny panels,
/// each side nx × nz, each end ny × nz. Uniform panels ([`box_barge_spaced`]
/// for panels refined towards the edges).
pub fn box_barge(
    length_m: f64,
    beam_m: f64,
    draft_m: f64,
    nx: usize,
    ny: usize,
    nz: usize,
    half: bool,
) -> Result<Mesh> {
    box_barge_spaced(length_m, beam_m, draft_m, nx, ny, nz, half, Spacing::Uniform)
}

/// The distribution of panel edges along a side of a generated body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Spacing {
    /// Equal panels.
    #[default]
    Uniform,
    /// Cosine (Chebyshev) spacing, fine at both ends of every side: at the
    /// sharp edges of a box, where the flow is singular (|∇φ| ~ r^(−1/3)) and the
    /// near-field drift's velocity-squared term converges slowly on uniform
    /// panels (docs/validation/bem.md).
    Cosine,
}

impl Spacing {
    /// Point `i` of `n` between `a` and `b` (both ends refined for Cosine).
    fn point(self, a: f64, b: f64, i: usize, n: usize) -> f64 {
        let t = i as f64 / n as f64;
        let s = match self {
            Spacing::Uniform => t,
            Spacing::Cosine => 0.5 * (1.0 - (PI * t).cos()),
        };
        a + (b - a) * s
    }

    /// Point `i` of `n` between a symmetry plane at `a` and an edge at `b`
    /// (refined towards `b` only for Cosine: the mirror image completes the side).
    fn point_to_edge(self, a: f64, b: f64, i: usize, n: usize) -> f64 {
        let t = i as f64 / n as f64;
        let s = match self {
            Spacing::Uniform => t,
            Spacing::Cosine => (0.5 * PI * t).sin(),
        };
        a + (b - a) * s
    }
}

/// [`box_barge`] with the panel `spacing` along every side.
#[allow(clippy::too_many_arguments)]
pub fn box_barge_spaced(
    length_m: f64,
    beam_m: f64,
    draft_m: f64,
    nx: usize,
    ny: usize,
    nz: usize,
    half: bool,
    spacing: Spacing,
) -> Result<Mesh> {
    let l = require_positive("length_m", length_m)?;
    let b = require_positive("beam_m", beam_m)?;
    let t = require_positive("draft_m", draft_m)?;
    let nx = require_count("panels_along", nx, 1)?;
    let nyh = require_even("panels_across", ny)? / 2;
    let nz = require_count("panels_depth", nz, 1)?;
    let x = |i: usize| spacing.point(-0.5 * l, 0.5 * l, i, nx);
    let y = |j: usize| spacing.point_to_edge(0.0, 0.5 * b, j, nyh);
    let z = |k: usize| spacing.point(-t, 0.0, k, nz);
    let mut m = Builder::new();
    // Bottom (normal −z): u = y, v = x.
    m.patch(nyh, nx, |j, i| [x(i), y(j), -t]);
    // Side y = B/2 (normal +y): u = z, v = x.
    m.patch(nz, nx, |k, i| [x(i), 0.5 * b, z(k)]);
    // Bow end x = L/2 (normal +x): u = y, v = z.
    m.patch(nyh, nz, |j, k| [0.5 * l, y(j), z(k)]);
    // Stern end x = −L/2 (normal −x): u = z, v = y.
    m.patch(nz, nyh, |k, j| [-0.5 * l, y(j), z(k)]);
    Ok(m.finish(half))
}

/// A vertical circular cylinder of radius `radius_m` on the z axis from
/// z = −`draft_m` to the waterline. `n_theta` (even) panels around, `n_z` down
/// the side, `n_r` rings on the flat bottom (the centre ring is triangles). A
/// `bottom_mounted` cylinder stands on the sea floor z = −draft and has no
/// bottom panels (its mesh is open at the sea floor).
pub fn vertical_cylinder(
    radius_m: f64,
    draft_m: f64,
    n_theta: usize,
    n_r: usize,
    n_z: usize,
    bottom_mounted: bool,
    half: bool,
) -> Result<Mesh> {
    let r = require_positive("radius_m", radius_m)?;
    let t = require_positive("draft_m", draft_m)?;
    let nth = require_even("panels_around", n_theta)? / 2;
    let nz = require_count("panels_depth", n_z, 1)?;
    let theta = |i: usize| PI * i as f64 / nth as f64;
    let z = |k: usize| -t + t * k as f64 / nz as f64;
    let mut m = Builder::new();
    // Side (normal radial): u = θ, v = z.
    m.patch(nth, nz, |i, k| [r * theta(i).cos(), r * theta(i).sin(), z(k)]);
    if !bottom_mounted {
        let nr = require_count("panels_radial", n_r, 1)?;
        // Bottom (normal −z): u = θ, v = ρ.
        m.patch(nth, nr, |i, j| {
            let rho = r * j as f64 / nr as f64;
            [rho * theta(i).cos(), rho * theta(i).sin(), -t]
        });
    }
    Ok(m.finish(half))
}

/// The wetted part of a sphere of radius `radius_m` with its centre at
/// z = −`centre_depth_m`: the whole sphere when submerged (depth ≥ R), the cap
/// below z = 0 when floating (−R < depth < R; depth 0 is the hemisphere).
/// `n_theta` (even) panels around, `n_phi` panels in polar angle from the
/// waterline (or the top pole) to the bottom pole, uniform in angle; the panels
/// at the poles are triangles.
pub fn sphere(radius_m: f64, centre_depth_m: f64, n_theta: usize, n_phi: usize, half: bool) -> Result<Mesh> {
    let r = require_positive("radius_m", radius_m)?;
    if !centre_depth_m.is_finite() || centre_depth_m <= -r {
        return Err(Error::invalid(
            "centre_depth_m",
            format!(
                "the sphere must be at least partly below z = 0: need centre_depth_m > -radius_m, got {centre_depth_m}"
            ),
        ));
    }
    let nth = require_even("panels_around", n_theta)? / 2;
    let nph = require_count("panels_polar", n_phi, 1)?;
    let zc = -centre_depth_m;
    let phi_top = if centre_depth_m >= r {
        0.0
    } else {
        (centre_depth_m / r).acos()
    };
    let theta = |i: usize| PI * i as f64 / nth as f64;
    let mut m = Builder::new();
    // u = φ (polar angle from +z), v = θ: ∂φ × ∂θ is the outward radial direction.
    m.patch(nph, nth, |j, i| {
        let phi = phi_top + (PI - phi_top) * j as f64 / nph as f64;
        let z = if j == 0 && centre_depth_m < r {
            0.0
        } else {
            zc + r * phi.cos()
        };
        [r * phi.sin() * theta(i).cos(), r * phi.sin() * theta(i).sin(), z]
    });
    Ok(m.finish(half))
}

/// The floating hemisphere of radius `radius_m` (centre on the free surface) —
/// the classic BEM benchmark (Hulme 1982). Same as [`sphere`] with depth 0.
pub fn hemisphere(radius_m: f64, n_theta: usize, n_phi: usize, half: bool) -> Result<Mesh> {
    sphere(radius_m, 0.0, n_theta, n_phi, half)
}

/// The Wigley hull y = ±(B/2)(1 − (2x/L)²)(1 − (z/T)²), x ∈ [−L/2, L/2],
/// z ∈ [−T, 0] (Wigley 1934; the parabolic form of the ITTC seakeeping
/// comparisons), `nx` panels along and `nz` down each side. Its displaced
/// volume is exactly (4/9)·L·B·T.
pub fn wigley(length_m: f64, beam_m: f64, draft_m: f64, nx: usize, nz: usize, half: bool) -> Result<Mesh> {
    let l = require_positive("length_m", length_m)?;
    let b = require_positive("beam_m", beam_m)?;
    let t = require_positive("draft_m", draft_m)?;
    let nx = require_count("panels_along", nx, 2)?;
    let nz = require_count("panels_depth", nz, 1)?;
    let mut m = Builder::new();
    // Port side, u = z, v = x: ∂z × ∂x has a +y component (outward).
    m.patch(nz, nx, |k, i| {
        let x = -0.5 * l + l * i as f64 / nx as f64;
        let z = -t + t * k as f64 / nz as f64;
        let y = 0.5 * b * (1.0 - (2.0 * x / l).powi(2)) * (1.0 - (z / t).powi(2));
        [x, y.max(0.0), z]
    });
    Ok(m.finish(half))
}

/// One station (transverse section) of an [`OffsetTable`].
#[derive(Debug, Clone, PartialEq)]
pub struct OffsetStation {
    /// Longitudinal position, m (body x, forward positive).
    pub x_m: f64,
    /// (z_m, half_breadth_m) pairs, sorted by z ascending; the lowest z is the
    /// keel of this section, the highest is at or above the waterline z = 0.
    pub offsets: Vec<[f64; 2]>,
}

/// A table of sectional offsets (body plan): half-breadths at waterlines z for
/// each station x.
#[derive(Debug, Clone, PartialEq)]
pub struct OffsetTable {
    /// Stations sorted by x ascending.
    pub stations: Vec<OffsetStation>,
}

impl OffsetTable {
    /// Parse a CSV with the header `x_m, z_m, half_breadth_m` (any order of
    /// rows; rows with equal x form one station). Every station needs at least
    /// two waterlines, its highest at z ≥ 0 (offsets above z = 0 are cut at the
    /// waterline); half-breadths must be ≥ 0. Errors name the source and line.
    pub fn from_csv(text: &str, source_name: &str) -> Result<Self> {
        let table = moorsim_core::table_io::parse_numeric_table(text, source_name)?;
        table.require_columns(3, "x_m, z_m, half_breadth_m")?;
        let col = |name: &str| -> Result<usize> {
            match &table.header {
                None => Ok(["x_m", "z_m", "half_breadth_m"]
                    .iter()
                    .position(|n| *n == name)
                    .unwrap_or(0)),
                Some(_) => table.column_index(name).ok_or_else(|| {
                    Error::table(
                        source_name,
                        Some(1),
                        format!("missing column `{name}` (need x_m, z_m, half_breadth_m)"),
                    )
                }),
            }
        };
        let (cx, cz, cy) = (col("x_m")?, col("z_m")?, col("half_breadth_m")?);
        let mut stations: Vec<OffsetStation> = Vec::new();
        for (row, &line) in table.rows.iter().zip(&table.lines) {
            let (x, z, hb) = (row[cx], row[cz], row[cy]);
            if hb.is_nan() || hb < 0.0 {
                return Err(Error::table(
                    source_name,
                    Some(line),
                    format!("half_breadth_m must be >= 0, got {hb}"),
                ));
            }
            match stations.iter_mut().find(|s| s.x_m == x) {
                Some(s) => s.offsets.push([z, hb]),
                None => stations.push(OffsetStation {
                    x_m: x,
                    offsets: vec![[z, hb]],
                }),
            }
        }
        stations.sort_by(|a, b| a.x_m.total_cmp(&b.x_m));
        for s in &mut stations {
            s.offsets.sort_by(|a, b| a[0].total_cmp(&b[0]));
        }
        let t = OffsetTable { stations };
        t.validate(source_name)?;
        Ok(t)
    }

    /// The same hull floating at another draft: every z shifted by `dz_m` (a
    /// lighter draft T' of a table made at draft T is `dz_m = T − T'`; offsets
    /// that end up above z = 0 are cut at the waterline by [`offsets_hull`]).
    pub fn translated_z(&self, dz_m: f64) -> Result<Self> {
        let t = OffsetTable {
            stations: self
                .stations
                .iter()
                .map(|s| OffsetStation {
                    x_m: s.x_m,
                    offsets: s.offsets.iter().map(|[z, y]| [z + dz_m, *y]).collect(),
                })
                .collect(),
        };
        t.validate("offset table (translated)")?;
        Ok(t)
    }

    fn validate(&self, source: &str) -> Result<()> {
        if self.stations.len() < 2 {
            return Err(Error::table(
                source,
                None,
                "need at least two stations (distinct x_m)",
            ));
        }
        for s in &self.stations {
            if s.offsets.len() < 2 {
                return Err(Error::table(
                    source,
                    None,
                    format!("station x_m = {} has fewer than two waterlines", s.x_m),
                ));
            }
            if s.offsets.windows(2).any(|w| w[0][0] == w[1][0]) {
                return Err(Error::table(
                    source,
                    None,
                    format!("station x_m = {} repeats a waterline z_m", s.x_m),
                ));
            }
            let top = s.offsets[s.offsets.len() - 1][0];
            let bottom = s.offsets[0][0];
            if top < 0.0 || bottom >= 0.0 {
                return Err(Error::table(
                    source,
                    None,
                    format!(
                        "station x_m = {}: waterlines must span from below z = 0 up to z >= 0 (got {bottom} .. {top})",
                        s.x_m
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The section of station `s` as a polyline (y, z) from the keel on the
    /// centreline, along the bottom and up the side to the waterline z = 0.
    fn section_polyline(s: &OffsetStation) -> Vec<[f64; 2]> {
        let mut pts = vec![[0.0, s.offsets[0][0]]];
        for w in s.offsets.windows(2) {
            let ([z0, y0], [z1, y1]) = (w[0], w[1]);
            if z0 >= 0.0 {
                break;
            }
            pts.push([y0, z0]);
            if z1 >= 0.0 {
                let y = if z1 > z0 {
                    y0 + (y1 - y0) * (0.0 - z0) / (z1 - z0)
                } else {
                    y1
                };
                pts.push([y, 0.0]);
                break;
            }
        }
        let last = s.offsets[s.offsets.len() - 1];
        if last[0] == 0.0 && pts.last().is_some_and(|p| p[1] != 0.0) {
            pts.push([last[1], 0.0]);
        }
        pts
    }

    /// The section sampled at `n + 1` points uniformly spaced in girth
    /// (normalised arc length), from the keel centreline to the waterline.
    fn sample_section(s: &OffsetStation, n: usize) -> Vec<[f64; 2]> {
        let pts = Self::section_polyline(s);
        let mut cum = vec![0.0];
        for w in pts.windows(2) {
            let d = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
            cum.push(cum.last().copied().unwrap_or(0.0) + d);
        }
        let total = cum.last().copied().unwrap_or(0.0);
        (0..=n)
            .map(|k| {
                if k == n {
                    return pts[pts.len() - 1];
                }
                let s_k = total * k as f64 / n as f64;
                let seg = cum.partition_point(|&c| c <= s_k).clamp(1, pts.len() - 1) - 1;
                let len = cum[seg + 1] - cum[seg];
                let f = if len > 0.0 { (s_k - cum[seg]) / len } else { 0.0 };
                [
                    pts[seg][0] + f * (pts[seg + 1][0] - pts[seg][0]),
                    pts[seg][1] + f * (pts[seg + 1][1] - pts[seg][1]),
                ]
            })
            .collect()
    }
}

/// A ship hull lofted from an offset table: `nx` panels along the length
/// (uniform in x between the first and last station; sections between table
/// stations are linear interpolations of the girth-sampled sections), `n_girth`
/// panels around each half section from the keel to the waterline. A transom
/// (a first or last station with non-zero half-breadths) is closed by a flat
/// end cap. Panels that fall in the centreplane (zero half-breadth) are
/// dropped.
pub fn offsets_hull(table: &OffsetTable, nx: usize, n_girth: usize, half: bool) -> Result<Mesh> {
    table.validate("offset table")?;
    let nx = require_count("panels_along", nx, 1)?;
    let ng = require_count("panels_girth", n_girth, 1)?;
    let sampled: Vec<Vec<[f64; 2]>> = table
        .stations
        .iter()
        .map(|s| OffsetTable::sample_section(s, ng))
        .collect();
    let xs: Vec<f64> = table.stations.iter().map(|s| s.x_m).collect();
    let (x0, x1) = (xs[0], xs[xs.len() - 1]);
    let section_at = |x: f64| -> Vec<[f64; 2]> {
        let i = xs.partition_point(|&xi| xi <= x).clamp(1, xs.len() - 1) - 1;
        let f = ((x - xs[i]) / (xs[i + 1] - xs[i])).clamp(0.0, 1.0);
        sampled[i]
            .iter()
            .zip(&sampled[i + 1])
            .map(|(a, b)| [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])])
            .collect()
    };
    let x_of = |i: usize| {
        if i == nx {
            x1
        } else {
            x0 + (x1 - x0) * i as f64 / nx as f64
        }
    };
    let sections: Vec<Vec<[f64; 2]>> = (0..=nx).map(|i| section_at(x_of(i))).collect();
    let mut m = Builder::new();
    // Hull side: u = girth (keel → waterline), v = x: outward on the port side.
    m.patch(ng, nx, |k, i| [x_of(i), sections[i][k][0], sections[i][k][1]]);
    // End caps (transom) at the first and last station, outward −x / +x.
    for (i, outward) in [(0usize, -1.0), (nx, 1.0)] {
        let sec = &sections[i];
        if sec.iter().all(|p| p[0] <= 0.0) {
            continue;
        }
        let z_keel = sec[0][1];
        let base = m.vertices.len();
        let x = x_of(i);
        for p in sec {
            m.vertices.push([x, p[0], p[1]]);
        }
        for k in 0..=ng {
            m.vertices.push([x, 0.0, z_keel * (1.0 - k as f64 / ng as f64)]);
        }
        let q = |k: usize| base + ng + 1 + k;
        let mut cap: Vec<Panel> = (0..ng)
            .map(|k| Panel::quad(base + k, base + k + 1, q(k + 1), q(k)))
            .collect();
        let sx: f64 = cap
            .iter()
            .map(|p| {
                let v = p.vertices.map(|j| m.vertices[j]);
                let g = quad_geometry(v, false);
                g.normal[0] * g.area_m2
            })
            .sum();
        if sx * outward < 0.0 {
            cap.iter_mut().for_each(|p| *p = p.reversed());
        }
        m.panels.extend(cap);
    }
    Ok(m.finish(half))
}

/// A mesh generator as a case-file table, e.g.
/// `mesh = { type = "box", length_m = 100.0, beam_m = 20.0, draft_m = 10.0,
/// panels_along = 20, panels_across = 6, panels_depth = 4 }`.
/// `xz_symmetry = true` returns the port half with the y = 0 symmetry plane;
/// `yz_symmetry = true` (not for `offsets`, ships are not fore–aft symmetric)
/// keeps only x ≥ 0 with the x = 0 plane ([`Mesh::symmetric_part`]; needs an even
/// panel count along x, or a multiple of 4 around a cylinder or sphere).
#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
#[serde(tag = "type", rename_all = "kebab-case", deny_unknown_fields)]
pub enum MeshGenerator {
    /// [`box_barge`].
    Box {
        length_m: f64,
        beam_m: f64,
        draft_m: f64,
        panels_along: usize,
        panels_across: usize,
        panels_depth: usize,
        /// "uniform" (default) or "cosine" (refined towards the edges).
        #[serde(default)]
        spacing: Spacing,
        #[serde(default)]
        xz_symmetry: bool,
        #[serde(default)]
        yz_symmetry: bool,
    },
    /// [`vertical_cylinder`].
    Cylinder {
        radius_m: f64,
        draft_m: f64,
        panels_around: usize,
        #[serde(default = "default_radial")]
        panels_radial: usize,
        panels_depth: usize,
        #[serde(default)]
        bottom_mounted: bool,
        #[serde(default)]
        xz_symmetry: bool,
        #[serde(default)]
        yz_symmetry: bool,
    },
    /// [`sphere`].
    Sphere {
        radius_m: f64,
        centre_depth_m: f64,
        panels_around: usize,
        panels_polar: usize,
        #[serde(default)]
        xz_symmetry: bool,
        #[serde(default)]
        yz_symmetry: bool,
    },
    /// [`hemisphere`].
    Hemisphere {
        radius_m: f64,
        panels_around: usize,
        panels_polar: usize,
        #[serde(default)]
        xz_symmetry: bool,
        #[serde(default)]
        yz_symmetry: bool,
    },
    /// [`wigley`].
    Wigley {
        length_m: f64,
        beam_m: f64,
        draft_m: f64,
        panels_along: usize,
        panels_depth: usize,
        #[serde(default)]
        xz_symmetry: bool,
        #[serde(default)]
        yz_symmetry: bool,
    },
    /// [`offsets_hull`] from a CSV file `offsets` (header `x_m, z_m,
    /// half_breadth_m`), path relative to the case file.
    Offsets {
        offsets: String,
        panels_along: usize,
        panels_girth: usize,
        #[serde(default)]
        xz_symmetry: bool,
    },
}

fn default_radial() -> usize {
    4
}

impl MeshGenerator {
    /// An upper bound of the number of panels the generator makes on the
    /// full body (before a symmetry plane halves it), from its counts alone,
    /// so that a size that no machine could solve is refused before the mesh
    /// is built; None when the product overflows.
    pub fn panel_count(&self) -> Option<u64> {
        let n = |v: usize| u64::try_from(v).ok();
        match self {
            MeshGenerator::Box {
                panels_along,
                panels_across,
                panels_depth,
                ..
            } => {
                let (a, b, d) = (n(*panels_along)?, n(*panels_across)?, n(*panels_depth)?);
                // bottom + two sides + two ends
                a.checked_mul(b)?
                    .checked_add(a.checked_mul(d)?.checked_mul(2)?)?
                    .checked_add(b.checked_mul(d)?.checked_mul(2)?)
            }
            MeshGenerator::Cylinder {
                panels_around,
                panels_radial,
                panels_depth,
                ..
            } => n(*panels_around)?.checked_mul(n(*panels_depth)?.checked_add(n(*panels_radial)?)?),
            MeshGenerator::Sphere {
                panels_around,
                panels_polar,
                ..
            }
            | MeshGenerator::Hemisphere {
                panels_around,
                panels_polar,
                ..
            } => n(*panels_around)?.checked_mul(n(*panels_polar)?),
            MeshGenerator::Wigley {
                panels_along,
                panels_depth,
                ..
            } => n(*panels_along)?.checked_mul(n(*panels_depth)?)?.checked_mul(2),
            MeshGenerator::Offsets {
                panels_along,
                panels_girth,
                ..
            } => n(*panels_along)?
                .checked_add(2)?
                .checked_mul(n(*panels_girth)?)?
                .checked_mul(2),
        }
    }

    /// Build the mesh. The `offsets` generator needs its table: use
    /// [`MeshGenerator::build_with`] for it (this returns an error).
    pub fn build(&self) -> Result<Mesh> {
        self.build_with(|path| {
            Err(Error::invalid(
                "mesh.offsets",
                format!("`{path}`: an offsets hull needs its table; call MeshGenerator::build_with"),
            ))
        })
    }

    /// Build the mesh; `read_file(path)` returns the text of a file the
    /// generator names (the offsets CSV), so the caller resolves paths.
    pub fn build_with(&self, read_file: impl Fn(&str) -> Result<String>) -> Result<Mesh> {
        let mesh = self.build_part(read_file)?;
        if self.yz_symmetry() {
            let s = Symmetry {
                xz_plane: mesh.symmetry.xz_plane,
                yz_plane: true,
            };
            mesh.symmetric_part(s)
        } else {
            Ok(mesh)
        }
    }

    fn yz_symmetry(&self) -> bool {
        match self {
            MeshGenerator::Box { yz_symmetry, .. }
            | MeshGenerator::Cylinder { yz_symmetry, .. }
            | MeshGenerator::Sphere { yz_symmetry, .. }
            | MeshGenerator::Hemisphere { yz_symmetry, .. }
            | MeshGenerator::Wigley { yz_symmetry, .. } => *yz_symmetry,
            MeshGenerator::Offsets { .. } => false,
        }
    }

    fn build_part(&self, read_file: impl Fn(&str) -> Result<String>) -> Result<Mesh> {
        match self {
            MeshGenerator::Box {
                length_m,
                beam_m,
                draft_m,
                panels_along,
                panels_across,
                panels_depth,
                spacing,
                xz_symmetry,
                ..
            } => box_barge_spaced(
                *length_m,
                *beam_m,
                *draft_m,
                *panels_along,
                *panels_across,
                *panels_depth,
                *xz_symmetry,
                *spacing,
            ),
            MeshGenerator::Cylinder {
                radius_m,
                draft_m,
                panels_around,
                panels_radial,
                panels_depth,
                bottom_mounted,
                xz_symmetry,
                ..
            } => vertical_cylinder(
                *radius_m,
                *draft_m,
                *panels_around,
                *panels_radial,
                *panels_depth,
                *bottom_mounted,
                *xz_symmetry,
            ),
            MeshGenerator::Sphere {
                radius_m,
                centre_depth_m,
                panels_around,
                panels_polar,
                xz_symmetry,
                ..
            } => sphere(
                *radius_m,
                *centre_depth_m,
                *panels_around,
                *panels_polar,
                *xz_symmetry,
            ),
            MeshGenerator::Hemisphere {
                radius_m,
                panels_around,
                panels_polar,
                xz_symmetry,
                ..
            } => hemisphere(*radius_m, *panels_around, *panels_polar, *xz_symmetry),
            MeshGenerator::Wigley {
                length_m,
                beam_m,
                draft_m,
                panels_along,
                panels_depth,
                xz_symmetry,
                ..
            } => wigley(
                *length_m,
                *beam_m,
                *draft_m,
                *panels_along,
                *panels_depth,
                *xz_symmetry,
            ),
            MeshGenerator::Offsets {
                offsets,
                panels_along,
                panels_girth,
                xz_symmetry,
            } => {
                let text = read_file(offsets)?;
                let table = OffsetTable::from_csv(&text, offsets)?;
                offsets_hull(&table, *panels_along, *panels_girth, *xz_symmetry)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Cosine spacing: the same exact box (volume, waterplane, closed, outward,
    /// fore–aft symmetric) with the edge panels (1 − cos(π/n))/2 of a side long,
    /// 0.6 % of the side for n = 20 against 5 % uniform.
    #[test]
    fn cosine_spaced_box_is_the_same_box_with_fine_edge_panels() {
        let spec: MeshGenerator = toml::from_str(
            "type = \"box\"\nlength_m = 40.0\nbeam_m = 10.0\ndraft_m = 5.0\npanels_along = 20\npanels_across = 10\npanels_depth = 6\nspacing = \"cosine\"\nxz_symmetry = true\nyz_symmetry = true\n",
        )
        .unwrap();
        let q = spec.build().unwrap();
        q.check().unwrap();
        let h = crate::Hydrostatics::compute(&q, 1025.0, 9.81, [0.0; 3], None).unwrap();
        assert!((h.volume_m3 - 2000.0).abs() < 1e-9 * 2000.0, "{}", h.volume_m3);
        assert!((h.waterplane_area_m2 - 400.0).abs() < 1e-9 * 400.0);
        let xs: Vec<f64> = (0..=20)
            .map(|i| Spacing::Cosine.point(-20.0, 20.0, i, 20))
            .collect();
        let edge = xs[1] - xs[0];
        assert!((edge - 40.0 * 0.5 * (1.0 - (PI / 20.0).cos())).abs() < 1e-12);
        assert!((xs[10]).abs() < 1e-12 && (xs[20] - 20.0).abs() < 1e-12);
        assert!(edge < 0.007 * 40.0);
        let e = toml::from_str::<MeshGenerator>(
            "type = \"box\"\nlength_m = 4.0\nbeam_m = 2.0\ndraft_m = 1.0\npanels_along = 2\npanels_across = 2\npanels_depth = 1\nspacing = \"log\"\n",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("log") && e.contains("cosine"), "{e}");
    }

    #[test]
    fn generators_from_toml_tables() {
        let spec: MeshGenerator = toml::from_str(
            "type = \"box\"\nlength_m = 100.0\nbeam_m = 20.0\ndraft_m = 10.0\npanels_along = 20\npanels_across = 6\npanels_depth = 4\n",
        )
        .unwrap();
        let m = spec.build().unwrap();
        // 20·6 bottom + 2·20·4 sides + 2·6·4 ends.
        assert_eq!(m.n_panels(), 120 + 160 + 48);
        assert_eq!(m.symmetry, Symmetry::NONE);
        let spec: MeshGenerator = toml::from_str(
            "type = \"hemisphere\"\nradius_m = 5.0\npanels_around = 32\npanels_polar = 8\nxz_symmetry = true\n",
        )
        .unwrap();
        let m = spec.build().unwrap();
        assert!(m.symmetry.xz_plane);
        assert_eq!(m.n_panels(), 16 * 8);
        assert_eq!(m.panels.iter().filter(|p| p.is_triangle()).count(), 16);
        let spec: MeshGenerator = toml::from_str(
            "type = \"cylinder\"\nradius_m = 5.0\ndraft_m = 20.0\npanels_around = 16\npanels_depth = 5\nbottom_mounted = true\n",
        )
        .unwrap();
        assert_eq!(spec.build().unwrap().n_panels(), 80);
        let spec: MeshGenerator = toml::from_str(
            "type = \"hemisphere\"\nradius_m = 5.0\npanels_around = 32\npanels_polar = 8\nxz_symmetry = true\nyz_symmetry = true\n",
        )
        .unwrap();
        let q = spec.build().unwrap();
        assert!(q.symmetry.xz_plane && q.symmetry.yz_plane);
        assert_eq!(q.n_panels(), 8 * 8);
        q.check().unwrap();
        let hq = crate::Hydrostatics::compute(&q, 1025.0, 9.81, [0.0; 3], None).unwrap();
        let hf = crate::Hydrostatics::compute(
            &hemisphere(5.0, 32, 8, false).unwrap(),
            1025.0,
            9.81,
            [0.0; 3],
            None,
        )
        .unwrap();
        assert!((hq.volume_m3 - hf.volume_m3).abs() < 1e-10 * hf.volume_m3);
        let e = toml::from_str::<MeshGenerator>("type = \"box\"\nlength = 1.0\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown field `length`"), "{e}");
        let e = toml::from_str::<MeshGenerator>("type = \"barge\"\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown variant `barge`"), "{e}");
        let e = box_barge(10.0, 4.0, 2.0, 4, 3, 2, false).unwrap_err().to_string();
        assert_eq!(
            e,
            "panels_across: must be even (the mesh is built symmetric about y = 0), got 3"
        );
        let e = sphere(1.0, -1.5, 8, 4, false).unwrap_err().to_string();
        assert!(e.contains("at least partly below z = 0"), "{e}");
    }

    #[test]
    fn nothing_above_the_waterline_and_waterline_on_z0() {
        for m in [
            box_barge(10.0, 4.0, 2.0, 4, 2, 2, false).unwrap(),
            vertical_cylinder(3.0, 5.0, 12, 2, 3, false, false).unwrap(),
            sphere(2.0, 0.7, 12, 6, false).unwrap(),
            wigley(20.0, 2.0, 1.5, 10, 4, false).unwrap(),
        ] {
            assert!(m.vertices.iter().all(|v| v[2] <= 0.0));
            let r = m.check().unwrap();
            assert!(r.waterline_edges > 0);
        }
    }
}
