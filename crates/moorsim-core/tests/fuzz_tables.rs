//! Mutation fuzzing of the numeric CSV table parser (`parse_numeric_table`)
//! over the bundled tables (examples/data, the strip crate's reference CSVs):
//! no panic, no input over the time limit, every refusal names the file and
//! the line. `MOORSIM_FUZZ_INPUTS=N` for a longer campaign
//! (docs/validation/robustness.md).

#[path = "common/mutate.rs"]
mod mutate;

use std::time::Duration;

use moorsim_core::table_io::parse_numeric_table;
use mutate::{assert_clean, campaign, input_count, names_line};

/// The CSV files under `dirs` (relative to the workspace root), as (name, bytes).
fn csv_corpus(dirs: &[&str]) -> Vec<(String, Vec<u8>)> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut out = Vec::new();
    for dir in dirs {
        let mut files: Vec<_> = std::fs::read_dir(root.join(dir))
            .unwrap_or_else(|e| panic!("{dir}: {e}"))
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "csv"))
            .collect();
        files.sort();
        for p in files {
            let name = p.file_name().unwrap().to_string_lossy().to_string();
            out.push((name, std::fs::read(&p).unwrap()));
        }
    }
    out
}

#[test]
fn numeric_tables_survive_mutation() {
    let corpus = csv_corpus(&["examples/data", "crates/moorsim-strip/tests/data"]);
    let parse = |data: &[u8], file: &str| {
        let text = String::from_utf8_lossy(data);
        parse_numeric_table(&text, file)
            .map(|_| ())
            .map_err(|e| e.to_string())
    };
    // Every refusal of this parser is about one line.
    let judge = |m: &str, file: &str| if names_line(m, file) { Ok(true) } else { Err(()) };
    let tally = campaign(
        "numeric table",
        &corpus,
        input_count(400),
        Duration::from_secs(5),
        &parse,
        &judge,
    );
    assert_clean("numeric table", &tally);
}
