//! Helpers shared by the end-to-end tests of the `moorsim` binary.

#![allow(dead_code)] // each test file uses a subset

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

/// 1 tf in N.
pub const TF: f64 = 9806.65;

/// Run the binary with `args`.
pub fn moorsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_moorsim"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// stdout + stderr of a run, for messages.
pub fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// A fresh, empty directory for one test (unique per name), under Cargo's
/// per-target scratch folder (`target/tmp`): the next run of the same test
/// replaces it and `cargo clean` removes it, so runs leave nothing in the
/// system's temporary folder.
pub fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("moorsim-test-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    dir
}

/// The repository's `examples/` directory (data files for hand-written cases).
pub fn examples_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// Copy the examples' data files into `dir/data`, so that a case written
/// into `dir` finds the files its example names (`data/...`).
pub fn copy_example_data(dir: &Path) {
    let data = dir.join("data");
    std::fs::create_dir_all(&data).unwrap();
    for entry in std::fs::read_dir(examples_dir().join("data")).unwrap().flatten() {
        if entry.path().is_file() {
            std::fs::copy(entry.path(), data.join(entry.file_name())).unwrap();
        }
    }
}

/// `summary.json` of an output directory.
pub fn read_summary(out: &Path) -> Value {
    let text = std::fs::read_to_string(out.join("summary.json")).expect("summary.json exists");
    serde_json::from_str(&text).expect("summary.json is JSON")
}

/// Run a bundled example into `scratch(tag-name)/out`; asserts success and
/// returns the summary and the output directory.
pub fn run_example(name: &str, tag: &str) -> (Value, PathBuf) {
    let out = scratch(&format!("{tag}-{name}")).join("out");
    let o = moorsim(&[
        "run",
        "--example",
        name,
        "--out",
        out.to_str().expect("UTF-8 path"),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    (read_summary(&out), out)
}

/// The load case `name` of a summary.
pub fn load_case<'a>(summary: &'a Value, name: &str) -> &'a Value {
    summary["load_cases"]
        .as_array()
        .expect("load_cases")
        .iter()
        .find(|lc| lc["name"] == name)
        .unwrap_or_else(|| panic!("no load case {name}"))
}

/// A JSON number.
pub fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}
