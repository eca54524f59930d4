//! Issue 12 §5: `summary.json` is the same, byte for byte, on every run and
//! thread count, for every bundled example.

mod common;

use std::process::Command;

use common::{scratch, text};

fn summary_bytes(name: &str, threads: &str, out: &std::path::Path) -> Vec<u8> {
    let o = Command::new(env!("CARGO_BIN_EXE_moorsim"))
        .args(["run", "--example", name, "--out", out.to_str().unwrap()])
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .unwrap();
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
        let one = summary_bytes(name, "1", &dir.join(format!("{name}-1")));
        let two = summary_bytes(name, "2", &dir.join(format!("{name}-2")));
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
