//! WAMIT reader: round trip through moorsim's writer, and files written by
//! another program (Capytaine 3.0's WAMIT exporter, tests/data/capytaine,
//! made by `make_capytaine_box.py` there) against the SI values of the
//! Capytaine dataset itself (`reference.json`).

// Index loops mirror the (heading, frequency, DOF) tables.
#![allow(clippy::needless_range_loop)]

use std::f64::consts::PI;
use std::path::PathBuf;

use num_complex::Complex64;

use moorsim_hydro::hydro_db::{DifferenceQtfTable, HeadingFrequencyTable, HydroDb, MeanDriftTable};
use moorsim_hydro::wamit::{self, WamitFile, WamitOptions, WamitText, read_wamit, read_wamit_texts};

fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/capytaine")
}

fn read(name: &str) -> String {
    std::fs::read_to_string(data_dir().join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// A database with every kind of entry, values spread over decades and signs.
fn synthetic_db() -> HydroDb {
    let omega = vec![0.3, 0.45, 0.7, 1.1, 1.9];
    let heads = vec![0.0, 45.0, 90.0, 180.0];
    let mut db = HydroDb::new("synthetic", "test", omega.clone(), heads.clone());
    db.rho_kg_m3 = 1025.0;
    db.g_m_s2 = 9.80665;
    let v = |a: usize, b: usize, c: usize| {
        ((a * 37 + b * 11 + c * 5) as f64 * 0.731).sin() * 10f64.powi((a + b + c) as i32 % 7)
    };
    for (iw, _) in omega.iter().enumerate() {
        for i in 0..6 {
            for j in 0..6 {
                db.added_mass[iw][i][j] = 1e5 * v(iw, i, j);
                db.radiation_damping[iw][i][j] = 3e4 * v(iw + 1, j, i);
            }
        }
    }
    let mut a0 = [[0.0; 6]; 6];
    let mut ai = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            a0[i][j] = 2e5 * v(9, i, j);
            ai[i][j] = 1e5 * v(8, i, j);
            db.hydrostatic_stiffness[i][j] = 4e6 * v(7, i, j);
        }
    }
    db.added_mass_zero_frequency = Some(a0);
    db.added_mass_infinite_frequency = Some(ai);
    let table = |seed: usize, scale: f64| {
        let mut t = HeadingFrequencyTable::zeros(heads.len(), omega.len());
        for ib in 0..heads.len() {
            for iw in 0..omega.len() {
                for k in 0..6 {
                    t.values[ib][iw][k] =
                        Complex64::new(scale * v(seed + ib, iw, k), scale * v(seed + 2 * ib, k, iw));
                }
            }
        }
        t
    };
    db.excitation = table(1, 1e6);
    db.froude_krylov = Some(table(3, 1e6));
    db.diffraction = Some(table(5, 1e5));
    db.rao = Some(table(7, 1.0));
    for (method, seed) in [("far_field", 11), ("near_field", 13)] {
        db.mean_drift.push(MeanDriftTable {
            method: method.into(),
            values: (0..heads.len())
                .map(|ib| {
                    (0..omega.len())
                        .map(|iw| std::array::from_fn(|k| 1e4 * v(seed + ib, iw, k)))
                        .collect()
                })
                .collect(),
        });
    }
    let n = 3;
    let w = vec![0.4, 0.6, 0.8];
    let mut p = vec![0.0; n * n];
    let mut q = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            p[i * n + j] = -1e4 * (1.0 + v(i.min(j), i.max(j), 3).abs());
            q[i * n + j] = if i == j {
                0.0
            } else {
                (i as f64 - j as f64) * 1e3 * v(i.min(j), i.max(j), 4)
            };
        }
    }
    db.difference_qtf.push(DifferenceQtfTable {
        method: "wamit_12d".into(),
        heading_deg: 180.0,
        dof: 0,
        omega_rad_s: w,
        p,
        q,
    });
    db.validate().unwrap();
    db
}

fn written(db: &HydroDb) -> Vec<(WamitFile, String)> {
    vec![
        (WamitFile::AddedMassDamping, wamit::added_mass_damping_1(db)),
        (WamitFile::Excitation, wamit::excitation_3(db)),
        (WamitFile::FroudeKrylov, wamit::froude_krylov_3fk(db)),
        (WamitFile::Scattering, wamit::scattering_3sc(db)),
        (WamitFile::Rao, wamit::rao_4(db)),
        (WamitFile::Hydrostatics, wamit::hydrostatics_hst(db)),
        (
            WamitFile::DriftMomentum,
            wamit::mean_drift(db, "far_field", &[1, 2, 6]).unwrap(),
        ),
        (
            WamitFile::DriftPressure,
            wamit::mean_drift(db, "near_field", &[1, 2, 3, 4, 5, 6]).unwrap(),
        ),
        (WamitFile::DifferenceQtf, wamit::difference_qtf_12d(db).unwrap()),
    ]
}

fn read_back(files: &[(WamitFile, String)], o: &WamitOptions) -> HydroDb {
    let texts: Vec<WamitText> = files
        .iter()
        .map(|(kind, text)| WamitText {
            kind: *kind,
            name: kind.extension(),
            text,
        })
        .collect();
    read_wamit_texts(&texts, "synthetic", o).unwrap().db
}

/// |a − b| within the 7 significant digits the writer prints (5e-7 of the
/// value), doubled for B (B̄ = B/(ρω) with ω recovered from the printed period).
fn close(a: f64, b: f64, what: &str) {
    assert!((a - b).abs() <= 1.2e-6 * b.abs() + 1e-300, "{what}: {a} vs {b}");
}

/// The columns the reader reads are identical; the modulus and phase
/// columns (recomputed by the writer from the rounded Re, Im) within the
/// rounding of Re and Im.
fn same_to_last_digit(kind: WamitFile, a: &str, b: &str) {
    // (modulus column, phase column) recomputed by the writer.
    let (modulus, phase) = match kind {
        WamitFile::Excitation | WamitFile::FroudeKrylov | WamitFile::Scattering | WamitFile::Rao => (3, 4),
        WamitFile::DriftMomentum | WamitFile::DriftPressure => (4, 5),
        WamitFile::DifferenceQtf => (5, 6),
        _ => (usize::MAX, usize::MAX),
    };
    assert_eq!(a.lines().count(), b.lines().count(), "{kind:?}");
    let mut recomputed = 0;
    for (la, lb) in a.lines().zip(b.lines()) {
        for (c, (x, y)) in la.split_whitespace().zip(lb.split_whitespace()).enumerate() {
            if x == y {
                continue;
            }
            let (u, v): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
            // |z| from Re, Im rounded to 5e-7 relative: within 1e-6 relative of the first |z|;
            // arg z moves by at most |δz|/|z| ≤ √2·5e-7 rad, plus half a printed unit.
            let ok = (c == modulus && (u - v).abs() <= 1.0e-6 * u.abs())
                || (c == phase && (u - v).abs() <= (1.0e-6f64).to_degrees());
            assert!(ok, "{kind:?}: column {c} `{x}` became `{y}` in\n{la}\n{lb}");
            recomputed += 1;
        }
    }
    eprintln!("{kind:?}: {recomputed} recomputed modulus/phase entries differ (within the Re/Im rounding)");
}

/// Writer → reader → writer gives the same text, and the values read equal
/// the database to the last digit written.
#[test]
fn round_trip_identical_to_the_last_digit_written() {
    let db = synthetic_db();
    let o = WamitOptions {
        rho_kg_m3: db.rho_kg_m3,
        g_m_s2: db.g_m_s2,
        ..Default::default()
    };
    let files = written(&db);
    let back = read_back(&files, &o);
    let again = written(&back);
    for ((kind, a), (_, b)) in files.iter().zip(&again) {
        same_to_last_digit(*kind, a, b);
    }
    for (w, x) in back.omega_rad_s.iter().zip(&db.omega_rad_s) {
        close(*w, *x, "omega");
    }
    for iw in 0..db.omega_rad_s.len() {
        for i in 0..6 {
            for j in 0..6 {
                close(back.added_mass[iw][i][j], db.added_mass[iw][i][j], "A");
                close(
                    back.radiation_damping[iw][i][j],
                    db.radiation_damping[iw][i][j],
                    "B",
                );
            }
        }
    }
    for i in 0..6 {
        for j in 0..6 {
            close(
                back.added_mass_zero_frequency.unwrap()[i][j],
                db.added_mass_zero_frequency.unwrap()[i][j],
                "A0",
            );
            close(
                back.hydrostatic_stiffness[i][j],
                db.hydrostatic_stiffness[i][j],
                "C",
            );
        }
    }
    let tables = [
        (&back.excitation, &db.excitation),
        (
            back.froude_krylov.as_ref().unwrap(),
            db.froude_krylov.as_ref().unwrap(),
        ),
        (
            back.diffraction.as_ref().unwrap(),
            db.diffraction.as_ref().unwrap(),
        ),
        (back.rao.as_ref().unwrap(), db.rao.as_ref().unwrap()),
    ];
    for (a, b) in tables {
        for (ra, rb) in a.values.iter().flatten().zip(b.values.iter().flatten()) {
            for k in 0..6 {
                close(ra[k].re, rb[k].re, "table re");
                close(ra[k].im, rb[k].im, "table im");
            }
        }
    }
    let far = &back
        .mean_drift
        .iter()
        .find(|d| d.method == "far_field")
        .unwrap()
        .values;
    let near = &back
        .mean_drift
        .iter()
        .find(|d| d.method == "near_field")
        .unwrap()
        .values;
    for ib in 0..db.headings_deg.len() {
        for iw in 0..db.omega_rad_s.len() {
            for k in 0..6 {
                close(near[ib][iw][k], db.mean_drift[1].values[ib][iw][k], "near");
                let want = if [0, 1, 5].contains(&k) {
                    db.mean_drift[0].values[ib][iw][k]
                } else {
                    0.0
                };
                close(far[ib][iw][k], want, "far");
            }
        }
    }
    let (a, b) = (&back.difference_qtf[0], &db.difference_qtf[0]);
    for k in 0..9 {
        close(a.p[k], b.p[k], "P");
        assert!(
            (a.q[k] - b.q[k]).abs() <= 1.2e-6 * b.p[k].abs().max(b.q[k].abs()),
            "Q"
        );
    }
}

struct Reference {
    v: serde_json::Value,
}

impl Reference {
    fn load() -> Reference {
        Reference {
            v: serde_json::from_str(&read("reference.json")).unwrap(),
        }
    }
    fn f(&self, path: &[&str], idx: &[usize]) -> f64 {
        let mut x = &self.v;
        for p in path {
            x = &x[*p];
        }
        for i in idx {
            x = &x[*i];
        }
        x.as_f64().unwrap_or_else(|| panic!("{path:?}{idx:?}"))
    }
    fn c(&self, name: &str, ib: usize, iw: usize, k: usize) -> Complex64 {
        Complex64::new(self.f(&[name], &[ib, iw, k, 0]), self.f(&[name], &[ib, iw, k, 1]))
    }
}

/// Capytaine prints 7 significant digits (`%12.6e`); our ω = 2π/PER carries
/// the period's rounding, so B̄ρω and the values agree within ~1e-6 relative.
fn close_capy(ours: f64, reference: f64, what: &str) {
    assert!(
        (ours - reference).abs() <= 1.2e-6 * reference.abs() + 1e-12,
        "{what}: ours {ours}, Capytaine {reference}"
    );
}

fn capytaine_set(suffix: &str, ulen_m: f64) -> HydroDb {
    let one = format!("{}{}", read("box_limits.1"), read(&format!("box{suffix}.1")));
    let three = read(&format!("box{suffix}.3"));
    let mut files = vec![
        WamitText {
            kind: WamitFile::AddedMassDamping,
            name: "box.1",
            text: &one,
        },
        WamitText {
            kind: WamitFile::Excitation,
            name: "box.3",
            text: &three,
        },
    ];
    let extra: Vec<(WamitFile, String)> = if suffix.is_empty() {
        vec![
            (WamitFile::FroudeKrylov, read("box.3fk")),
            (WamitFile::Scattering, read("box.3sc")),
            (WamitFile::DriftMomentum, read("box.8")),
            (WamitFile::Hydrostatics, read("box.hst")),
        ]
    } else {
        vec![(WamitFile::Hydrostatics, read(&format!("box{suffix}.hst")))]
    };
    for (kind, text) in &extra {
        files.push(WamitText {
            kind: *kind,
            name: kind.extension(),
            text,
        });
    }
    let o = WamitOptions {
        ulen_m,
        rho_kg_m3: 1025.0,
        g_m_s2: 9.81,
        ..Default::default()
    };
    read_wamit_texts(&files, "box", &o).unwrap().db
}

/// Capytaine's WAMIT files of a box barge, read back: A, B (Capytaine writes
/// I = radiating, J = influenced, i.e. the transpose of WAMIT's A_ij — the
/// box's A is symmetric only to 0.4 %, so we compare with the transpose),
/// A(0), A(∞), X, X_FK, X_D (conjugated by Capytaine's exporter to e^{iωt},
/// as the reference), C and the far-field mean drift, at ULEN = 1 and 2.
#[test]
fn capytaine_wamit_files_match_the_capytaine_dataset() {
    let r = Reference::load();
    let db = capytaine_set("", 1.0);
    let n = db.omega_rad_s.len();
    assert_eq!((n, db.headings_deg.len()), (4, 5));
    for iw in 0..n {
        close_capy(db.omega_rad_s[iw], r.f(&["omega_rad_s"], &[iw]), "omega");
    }
    let mut worst = 0.0_f64;
    for check_db in [&db, &capytaine_set("_ulen2", 2.0)] {
        for iw in 0..n {
            for i in 0..6 {
                for j in 0..6 {
                    let a = r.f(&["added_mass"], &[iw, j, i]);
                    close_capy(check_db.added_mass[iw][i][j], a, "A");
                    close_capy(
                        check_db.radiation_damping[iw][i][j],
                        r.f(&["radiation_damping"], &[iw, j, i]),
                        "B",
                    );
                    worst = worst.max((check_db.added_mass[iw][i][j] - a).abs() / a.abs().max(1e-300));
                }
            }
        }
        for ib in 0..5 {
            for iw in 0..n {
                for k in 0..6 {
                    let x = check_db.excitation.values[ib][iw][k];
                    let c = r.c("excitation_force", ib, iw, k);
                    close_capy(x.re, c.re, "X re");
                    close_capy(x.im, c.im, "X im");
                }
            }
        }
    }
    eprintln!("Capytaine .1 read back: largest relative difference in A {worst:.2e}");
    for i in 0..6 {
        for j in 0..6 {
            close_capy(
                db.added_mass_zero_frequency.unwrap()[i][j],
                r.f(&["added_mass_zero"], &[j, i]),
                "A0",
            );
            close_capy(
                db.added_mass_infinite_frequency.unwrap()[i][j],
                r.f(&["added_mass_infinite"], &[j, i]),
                "Ainf",
            );
            close_capy(
                db.hydrostatic_stiffness[i][j],
                r.f(&["hydrostatic_stiffness"], &[i, j]),
                "C",
            );
        }
    }
    // Heave restoring of the 4 m × 2 m waterplane, analytic ρgA_wp.
    assert!((db.hydrostatic_stiffness[2][2] - 1025.0 * 9.81 * 8.0).abs() < 1e-6 * 80442.0);
    for (name, table) in [
        ("Froude_Krylov_force", db.froude_krylov.as_ref().unwrap()),
        ("diffraction_force", db.diffraction.as_ref().unwrap()),
    ] {
        for ib in 0..5 {
            for iw in 0..n {
                for k in 0..6 {
                    let (x, c) = (table.values[ib][iw][k], r.c(name, ib, iw, k));
                    close_capy(x.re, c.re, name);
                    close_capy(x.im, c.im, name);
                }
            }
        }
    }
    let far = db.mean_drift.iter().find(|d| d.method == "far_field").unwrap();
    for (k, name) in [
        (0, "drift_force_surge"),
        (1, "drift_force_sway"),
        (5, "drift_force_yaw"),
    ] {
        for ib in 0..5 {
            for iw in 0..n {
                close_capy(
                    far.values[ib][iw][k],
                    r.f(&["mean_drift_far_field", name], &[ib, iw]),
                    name,
                );
            }
        }
    }
    // Head seas push the box aft, following seas forward (Capytaine's sign = ours).
    assert!(far.values[4][3][0] < 0.0 && far.values[0][3][0] > 0.0);
}

/// Capytaine 3.0 scales `.hst` with L^(3 + rotations) (its K_LOOKUP of the
/// added mass) where WAMIT's C̄ = C/(ρgL^(2 + rotations)) (C33 = ρgA_wp is an
/// area times ρg): read at ULEN = 2 its file gives C/2 exactly. Recorded, not
/// hidden: the defect is the exporter's.
#[test]
fn capytaine_ulen2_hst_is_off_by_one_power_of_ulen() {
    let r = Reference::load();
    let db = capytaine_set("_ulen2", 2.0);
    for (i, j) in [(2, 2), (3, 3), (4, 4)] {
        let c = r.f(&["hydrostatic_stiffness"], &[i, j]);
        close_capy(2.0 * db.hydrostatic_stiffness[i][j], c, "C(ULEN=2)");
    }
}

#[test]
fn reading_from_a_prefix_on_disk() {
    let set = read_wamit(&data_dir().join("box"), &WamitOptions::default()).unwrap();
    let kinds: Vec<&str> = set.files.iter().map(|f| f.rsplit('.').next().unwrap()).collect();
    assert_eq!(kinds, ["1", "3", "3fk", "3sc", "hst", "8"]);
    assert!(set.db.froude_krylov.is_some() && set.db.added_mass_zero_frequency.is_none());
    let e = read_wamit(&data_dir().join("nothing"), &WamitOptions::default()).unwrap_err();
    assert!(
        e.to_string().contains("nothing") && e.to_string().contains("`.1`"),
        "{e}"
    );
    assert!((set.db.omega_rad_s[0] - 2.0 * PI / 7.853982).abs() < 1e-5);
}
