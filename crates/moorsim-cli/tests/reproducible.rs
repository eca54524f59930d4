//! Issue 12 §5: `summary.json` is the same, byte for byte, on every run and
//! thread count, for every bundled example.

use crate::common;

use std::process::Command;

use common::{scratch, text};

/// Start `moorsim run --example NAME` with `threads` rayon threads into `out`.
fn start(name: &str, threads: &str, out: &std::path::Path) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_moorsim"))
        .args(["run", "--example", name, "--out", out.to_str().unwrap()])
        .env("RAYON_NUM_THREADS", threads)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap()
}

/// Wait for a run started by [`start`]; its `summary.json`.
fn summary_bytes(child: std::process::Child, name: &str, threads: &str, out: &std::path::Path) -> Vec<u8> {
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success(), "{name} with {threads} threads: {}", text(&o));
    std::fs::read(out.join("summary.json")).unwrap()
}

#[test]
fn every_example_gives_the_same_summary_on_one_and_two_threads() {
    let dir = scratch("reproducible");
    let list = Command::new(env!("CARGO_BIN_EXE_moorsim"))
        .arg("examples")
        .output()
        .unwrap();
    let names: Vec<String> = String::from_utf8_lossy(&list.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect();
    assert!(names.len() >= 19, "{names:?}");
    let mut differ = Vec::new();
    for name in &names {
        // The two runs side by side: most examples are serial simulations,
        // so on two cores this halves the test's time.
        let (out_one, out_two) = (dir.join(format!("{name}-1")), dir.join(format!("{name}-2")));
        let (run_one, run_two) = (start(name, "1", &out_one), start(name, "2", &out_two));
        let one = summary_bytes(run_one, name, "1", &out_one);
        let two = summary_bytes(run_two, name, "2", &out_two);
        if one != two {
            differ.push(name.clone());
        }
        std::fs::remove_dir_all(dir.join(format!("{name}-1"))).ok();
        std::fs::remove_dir_all(dir.join(format!("{name}-2"))).ok();
    }
    assert!(
        differ.is_empty(),
        "summary.json differs between 1 and 2 threads for {differ:?}"
    );
    std::fs::remove_dir_all(&dir).ok();
}
