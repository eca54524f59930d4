//! Fuzzing of the WAMIT files the hydro crate writes and reads at present
//! (`wamit::parse_1` of the `.1` added-mass and damping file; the other files
//! are written only): seeded byte mutations of written `.1` files must never
//! panic, and every refusal names the line; a property test writes random
//! databases and reads them back. `MOORSIM_FUZZ_INPUTS=N` for a longer
//! campaign (docs/validation/robustness.md).

#[path = "../../moorsim-core/tests/common/mutate.rs"]
mod mutate;

use std::time::Duration;

use moorsim_hydro::HydroDb;
use moorsim_hydro::wamit::{added_mass_damping_1, parse_1};
use mutate::{Rng, assert_clean, campaign, input_count};

/// A database with every matrix entry set from `rng` (signed, 13 decades),
/// the ω = 0 and ω = ∞ limits included.
fn random_db(rng: &mut Rng, frequencies: usize) -> HydroDb {
    let omega: Vec<f64> = (1..=frequencies).map(|i| 0.1 * i as f64).collect();
    let mut db = HydroDb::new("fuzz", "fuzz_wamit", omega, vec![180.0]);
    let value = |rng: &mut Rng| {
        let mantissa = (rng.next_u64() % 2_000_001) as f64 / 1e6 - 1.0;
        mantissa * 10f64.powi(rng.below(13) as i32 - 2)
    };
    for k in 0..frequencies {
        for i in 0..6 {
            for j in 0..6 {
                db.added_mass[k][i][j] = value(rng);
                db.radiation_damping[k][i][j] = value(rng);
            }
        }
    }
    let mut limit = [[0.0; 6]; 6];
    for row in &mut limit {
        for v in row.iter_mut() {
            *v = value(rng);
        }
    }
    db.added_mass_zero_frequency = Some(limit);
    db.added_mass_infinite_frequency = Some(limit);
    db
}

/// True when the message has `line N:` in it (parse_1 takes no file name; the
/// caller prefixes it).
fn names_wamit_line(m: &str) -> bool {
    m.match_indices("line ").any(|(i, p)| {
        let rest = &m[i + p.len()..];
        let digits = rest.bytes().take_while(u8::is_ascii_digit).count();
        digits > 0 && rest[digits..].starts_with(':')
    })
}

#[test]
fn wamit_1_reader_survives_mutation() {
    let mut rng = Rng::new(7);
    let corpus: Vec<(String, Vec<u8>)> = (0..4)
        .map(|k| {
            (
                format!("db{k}.1"),
                added_mass_damping_1(&random_db(&mut rng, 2 + k)).into_bytes(),
            )
        })
        .collect();
    let parse = |data: &[u8], file: &str| {
        parse_1(&String::from_utf8_lossy(data))
            .map(|_| ())
            .map_err(|e| format!("{file}: {e}"))
    };
    let judge = |m: &str, _file: &str| if names_wamit_line(m) { Ok(true) } else { Err(()) };
    let t = campaign(
        "wamit .1",
        &corpus,
        input_count(400),
        Duration::from_secs(5),
        &parse,
        &judge,
    );
    assert_clean("wamit .1", &t);
}

/// Written `.1` files read back: every Ā = A/ρ and B̄ = B/(ρω) to the 7
/// significant digits of the format (`{:14.6E}`: relative 5e-7 after rounding, 6e-7 with the division
/// and parsing,
/// plus the PER = 2π/ω rounding of the row key).
#[test]
fn wamit_1_round_trips_random_databases() {
    let mut rng = Rng::new(99);
    for _ in 0..input_count(200) / 4 {
        let n = 1 + rng.below(4);
        let db = random_db(&mut rng, n);
        let rows = parse_1(&added_mass_damping_1(&db)).expect("a written .1 reads back");
        for (k, w) in db.omega_rad_s.iter().enumerate() {
            let per = 2.0 * std::f64::consts::PI / w;
            for i in 0..6 {
                for j in 0..6 {
                    let a = db.added_mass[k][i][j] / db.rho_kg_m3;
                    let b = db.radiation_damping[k][i][j] / (db.rho_kg_m3 * w);
                    let Some(r) = rows
                        .iter()
                        .find(|r| (r.0 - per).abs() <= 1e-6 * per && r.1 == i + 1 && r.2 == j + 1)
                    else {
                        // The writer leaves out an all-zero entry.
                        assert!(a == 0.0 && b == 0.0, "missing row {per} {i} {j}");
                        continue;
                    };
                    assert!((r.3 - a).abs() <= 6e-7 * a.abs(), "{r:?} vs {a}");
                    assert!((r.4.expect("B̄") - b).abs() <= 6e-7 * b.abs(), "{r:?} vs {b}");
                }
            }
        }
    }
}

/// The whole WAMIT set of another program (Capytaine 3.0's box, the six
/// files it writes), one file at a time mutated and read with the others by
/// `read_wamit_texts`: never a panic, and every refusal names the file (and,
/// for a malformed line, the line).
#[test]
fn wamit_set_reader_survives_mutation_of_each_file() {
    use moorsim_hydro::wamit::{WamitFile, WamitOptions, WamitText, read_wamit_texts};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/capytaine");
    let kinds: Vec<(WamitFile, String, String)> = WamitFile::ALL
        .iter()
        .filter_map(|&kind| {
            let name = format!("box.{}", kind.extension());
            let text = std::fs::read_to_string(dir.join(&name)).ok()?;
            Some((kind, name, text))
        })
        .collect();
    assert_eq!(kinds.len(), 6, "the six Capytaine files");
    let corpus: Vec<(String, Vec<u8>)> = kinds
        .iter()
        .map(|(_, n, t)| (n.clone(), t.clone().into_bytes()))
        .collect();
    let parse = move |data: &[u8], file: &str| {
        let mutated = String::from_utf8_lossy(data).into_owned();
        let texts: Vec<WamitText> = kinds
            .iter()
            .map(|(kind, name, text)| WamitText {
                kind: *kind,
                name,
                text: if name == file { &mutated } else { text },
            })
            .collect();
        read_wamit_texts(&texts, "box", &WamitOptions::default())
            .map(|_| ())
            .map_err(|e| e.to_string())
    };
    let judge = |m: &str, file: &str| {
        if mutate::names_line(m, file) {
            Ok(true)
        } else if m.contains("box.") {
            Ok(false)
        } else {
            Err(())
        }
    };
    let t = campaign(
        "wamit set",
        &corpus,
        input_count(300),
        Duration::from_secs(5),
        &parse,
        &judge,
    );
    assert_clean("wamit set", &t);
}
