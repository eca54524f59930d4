//! WAMIT numeric output files written from a [`HydroDb`] (WAMIT User Manual
//! v7, §4.1–4.4 and §4.9), with ULEN = 1 so the non-dimensional values are
//! the SI values divided by ρ, ρω, ρg (and the wave amplitude):
//!
//! | file | columns | normalisation (L = 1) |
//! |---|---|---|
//! | `.1` | PER I J Ā B̄ | Ā = A/ρ, B̄ = B/(ρω); PER = −1 for ω = 0, PER = 0 for ω = ∞ |
//! | `.3` | PER β I \|X̄\| phase Re Im | X̄ = X/(ρg) per unit amplitude |
//! | `.4` | PER β I \|ξ̄\| phase Re Im | ξ̄ = ξ per unit amplitude (rotations rad/m) |
//! | `.hst` | I J C̄ | C̄ = C/(ρg) |
//! | `.8`, `.9` | PER β β I \|F̄\| phase Re Im | F̄ = F/(ρg) per unit amplitude² |
//!
//! PER = 2π/ω in seconds, β in degrees, phase in degrees (lead, e^{iωt}, the
//! WAMIT and moorsim convention). `.8` is the momentum (far-field) drift
//! (DOF 1, 2, 6), `.9` the pressure-integration (near-field) drift.

// 6×6 index loops mirror the WAMIT (I, J) rows.
#![allow(clippy::needless_range_loop)]

use std::f64::consts::PI;
use std::fmt::Write;

use crate::hydro_db::{HeadingFrequencyTable, HydroDb};

pub mod read;
pub use read::{
    SumQtfTable, WamitFile, WamitFrequencyColumn, WamitOptions, WamitSet, WamitText, read_wamit,
    read_wamit_texts,
};

fn e(v: f64) -> String {
    format!("{v:14.6E}")
}

/// The `.1` file: added mass and damping (with the ω = 0 and ω = ∞ rows when present).
pub fn added_mass_damping_1(db: &HydroDb) -> String {
    let rho = db.rho_kg_m3;
    let mut out = String::new();
    let mut write_limit = |per: f64, a: &[[f64; 6]; 6]| {
        for i in 0..6 {
            for j in 0..6 {
                if a[i][j] != 0.0 {
                    let _ = writeln!(out, "{} {:5} {:5} {}", e(per), i + 1, j + 1, e(a[i][j] / rho));
                }
            }
        }
    };
    if let Some(a0) = &db.added_mass_zero_frequency {
        write_limit(-1.0, a0);
    }
    if let Some(ai) = &db.added_mass_infinite_frequency {
        write_limit(0.0, ai);
    }
    for (iw, w) in db.omega_rad_s.iter().enumerate() {
        let per = 2.0 * PI / w;
        for i in 0..6 {
            for j in 0..6 {
                let a = db.added_mass[iw][i][j];
                let b = db.radiation_damping[iw][i][j];
                if a != 0.0 || b != 0.0 {
                    let _ = writeln!(
                        out,
                        "{} {:5} {:5} {} {}",
                        e(per),
                        i + 1,
                        j + 1,
                        e(a / rho),
                        e(b / (rho * w))
                    );
                }
            }
        }
    }
    out
}

fn heading_table(db: &HydroDb, t: &HeadingFrequencyTable, scale: f64) -> String {
    let mut out = String::new();
    for (iw, w) in db.omega_rad_s.iter().enumerate() {
        let per = 2.0 * PI / w;
        for (ib, b) in db.headings_deg.iter().enumerate() {
            for k in 0..6 {
                let x = t.values[ib][iw][k] / scale;
                let _ = writeln!(
                    out,
                    "{} {} {:5} {} {} {} {}",
                    e(per),
                    e(*b),
                    k + 1,
                    e(x.norm()),
                    e(x.arg().to_degrees()),
                    e(x.re),
                    e(x.im)
                );
            }
        }
    }
    out
}

/// The `.3` file: excitation per unit amplitude, X/(ρg).
pub fn excitation_3(db: &HydroDb) -> String {
    heading_table(db, &db.excitation, db.rho_kg_m3 * db.g_m_s2)
}

/// The `.3fk` file: the Froude–Krylov part of the excitation (empty when absent).
pub fn froude_krylov_3fk(db: &HydroDb) -> String {
    db.froude_krylov
        .as_ref()
        .map(|t| heading_table(db, t, db.rho_kg_m3 * db.g_m_s2))
        .unwrap_or_default()
}

/// The `.3sc` file: the scattering (diffraction) part (empty when absent).
pub fn scattering_3sc(db: &HydroDb) -> String {
    db.diffraction
        .as_ref()
        .map(|t| heading_table(db, t, db.rho_kg_m3 * db.g_m_s2))
        .unwrap_or_default()
}

/// The `.12d` file: the difference-frequency QTFs of the database, every
/// pair (i, j), F̄⁻ = (P − iQ)/(ρg) (see [`read`] for the convention);
/// `None` when the database has none.
pub fn difference_qtf_12d(db: &HydroDb) -> Option<String> {
    if db.difference_qtf.is_empty() {
        return None;
    }
    let s = db.rho_kg_m3 * db.g_m_s2;
    let mut out = String::new();
    for t in &db.difference_qtf {
        let n = t.omega_rad_s.len();
        for i in 0..n {
            for j in 0..n {
                let f = num_complex::Complex64::new(t.p[i * n + j], -t.q[i * n + j]) / s;
                let _ = writeln!(
                    out,
                    "{} {} {} {} {:5} {} {} {} {}",
                    e(2.0 * PI / t.omega_rad_s[i]),
                    e(2.0 * PI / t.omega_rad_s[j]),
                    e(t.heading_deg),
                    e(t.heading_deg),
                    t.dof + 1,
                    e(f.norm()),
                    e(f.arg().to_degrees()),
                    e(f.re),
                    e(f.im)
                );
            }
        }
    }
    Some(out)
}

/// The `.4` file: motion RAOs (empty when the database has none).
pub fn rao_4(db: &HydroDb) -> String {
    db.rao
        .as_ref()
        .map(|t| heading_table(db, t, 1.0))
        .unwrap_or_default()
}

/// The `.hst` file: hydrostatic stiffness C/(ρg).
pub fn hydrostatics_hst(db: &HydroDb) -> String {
    let s = db.rho_kg_m3 * db.g_m_s2;
    let mut out = String::new();
    for i in 0..6 {
        for j in 0..6 {
            let _ = writeln!(
                out,
                "{:5} {:5} {}",
                i + 1,
                j + 1,
                e(db.hydrostatic_stiffness[i][j] / s)
            );
        }
    }
    out
}

/// A mean-drift file (`.8` for method "far_field", `.9` for "near_field"):
/// F/(ρg) per unit amplitude², only the DOFs listed in `dofs` (1-based).
pub fn mean_drift(db: &HydroDb, method: &str, dofs: &[usize]) -> Option<String> {
    let t = db.mean_drift.iter().find(|d| d.method == method)?;
    let s = db.rho_kg_m3 * db.g_m_s2;
    let mut out = String::new();
    for (iw, w) in db.omega_rad_s.iter().enumerate() {
        let per = 2.0 * PI / w;
        for (ib, b) in db.headings_deg.iter().enumerate() {
            for &k in dofs {
                let f = t.values[ib][iw][k - 1] / s;
                let phase = if f < 0.0 { 180.0 } else { 0.0 };
                let _ = writeln!(
                    out,
                    "{} {} {} {:5} {} {} {} {}",
                    e(per),
                    e(*b),
                    e(*b),
                    k,
                    e(f.abs()),
                    e(phase),
                    e(f),
                    e(0.0)
                );
            }
        }
    }
    Some(out)
}

/// One `.1` row: (PER, I, J, Ā, B̄ when present).
pub type Row1 = (f64, usize, usize, f64, Option<f64>);

/// Parse a WAMIT `.1` file back into (PER, I, J, Ā, B̄) rows (Fortran `D`
/// exponents accepted); for round-trip checks and imports.
pub fn parse_1(text: &str) -> Result<Vec<Row1>, String> {
    let mut rows = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.is_empty() {
            continue;
        }
        let num = |s: &str| {
            s.replace(['D', 'd'], "E")
                .parse::<f64>()
                .map_err(|e| format!("line {}: {e}", n + 1))
        };
        if f.len() < 4 {
            return Err(format!("line {}: expected 4 or 5 columns", n + 1));
        }
        let i = num(f[1])? as usize;
        let j = num(f[2])? as usize;
        rows.push((
            num(f[0])?,
            i,
            j,
            num(f[3])?,
            if f.len() > 4 { Some(num(f[4])?) } else { None },
        ));
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_complex::Complex64;

    #[test]
    fn normalisation_and_round_trip() {
        let mut db = HydroDb::new("t", "test", vec![0.5, 1.0], vec![180.0]);
        db.rho_kg_m3 = 1000.0;
        db.g_m_s2 = 10.0;
        db.added_mass[1][2][2] = 2000.0;
        db.radiation_damping[1][2][2] = 3000.0;
        db.added_mass_zero_frequency = Some({
            let mut a = [[0.0; 6]; 6];
            a[0][0] = 500.0;
            a
        });
        db.excitation.values[0][1][2] = Complex64::new(0.0, 1.0e4);
        let t = added_mass_damping_1(&db);
        let rows = parse_1(&t).expect("parse");
        assert_eq!(rows[0], (-1.0, 1, 1, 0.5, None));
        let r = rows
            .iter()
            .find(|r| (r.0 - 2.0 * PI).abs() < 1e-5 && r.1 == 3 && r.2 == 3)
            .expect("row");
        assert!((r.3 - 2.0).abs() < 1e-6 && (r.4.expect("b") - 3.0).abs() < 1e-6);
        // X̄ = X/(ρg) = 1e4/(1000·10) = 1 at 90° phase
        let x = excitation_3(&db);
        let line = x
            .lines()
            .find(|l| l.split_whitespace().nth(2) == Some("3") && l.contains("6.283185E0"))
            .expect("x");
        let f: Vec<f64> = line.split_whitespace().map(|s| s.parse().expect("num")).collect();
        assert!((f[3] - 1.0).abs() < 1e-6 && (f[4] - 90.0).abs() < 1e-6, "{line}");
    }
}
