//! End-to-end tests of the `moorsim` binary on the issue-2 analyses: the
//! bundled examples reproduce the thesis' numbers, and bad input gives a
//! clear error naming the file, line and key, with no output left behind.

use crate::common;

use std::path::{Path, PathBuf};

use common::{TF, load_case, moorsim, num, scratch};
use serde_json::Value;

fn run_example(name: &str) -> Value {
    common::run_example(name, "cli").0
}

#[test]
fn examples_are_listed_and_printable() {
    let o = moorsim(&["examples"]);
    let list = String::from_utf8(o.stdout).unwrap();
    for name in ["wichers-table-4-1", "wichers-surge-current", "wichers-extinction"] {
        assert!(list.contains(name), "{list}");
    }
    let o = moorsim(&["example", "wichers-table-4-1"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    let on_disk = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/wichers-table-4-1.toml"),
    )
    .unwrap();
    assert_eq!(text, on_disk);
    let o = moorsim(&["example", "no-such-example"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("wichers-table-4-1"));
}

/// Wichers (1988) Table 4.1 through the whole CLI: σ of slow surge from the
/// tabulated S_X(0) and B̄1 with B11 = 24.4 tf·s/m, c11 = 13.6 tf/m. The
/// references are the narrow-band values recomputed from the table
/// (reference extraction §7.1; the thesis prints them to 0.1 m).
#[test]
fn table_4_1_sigmas_with_and_without_drift_damping() {
    let summary = run_example("wichers-table-4-1");
    let with = [14.47, 10.52, 7.17, 18.35, 13.45, 5.55];
    let without = [25.06, 15.36, 9.01, 32.83, 20.88, 6.64];
    // The reference extraction's own check of S_X(0) from the Table 2.3
    // (206 m) QTF and an ISSC spectrum: 0.32–0.39 × the tabulated value for
    // spectra 1–5 and 0.62 × for spectrum 6 (§5.1 of the ch. 4–7 extraction).
    let ratio_range = [(0.30, 0.41); 5];
    for i in 0..6 {
        let s = &load_case(&summary, &format!("spectrum-{}", i + 1))["surge_spectral"];
        assert!(
            (num(&s["sigma_m"]) - with[i]).abs() < 0.1,
            "spectrum {}: {}",
            i + 1,
            s["sigma_m"]
        );
        assert!(
            (num(&s["sigma_without_drift_damping_m"]) - without[i]).abs() < 0.1,
            "spectrum {}",
            i + 1
        );
        let ratio = num(&s["drift_force_spectrum_ratio_computed_to_imposed"]);
        let (lo, hi) = if i < 5 { ratio_range[i] } else { (0.58, 0.66) };
        assert!(
            (lo..=hi).contains(&ratio),
            "spectrum {}: S_X ratio {ratio}",
            i + 1
        );
        // M + a11 = 26,147 tf·s²/m with c11 = 13.6 tf/m: T = 2π√(m/c) = 275.5 s.
        assert!((num(&s["natural_period_s"]) - 275.5).abs() < 0.2);
    }
}

/// Wichers (1988) §4.3, time domain, PM Hs 11.5 m T1 10.8 s, 82.5 m water.
#[test]
fn surge_current_example_against_the_thesis() {
    let summary = run_example("wichers-surge-current");
    let thesis_computed_tf = [("no-current", -135.4), ("current-1.03", -166.6)];
    let mut means = Vec::new();
    for (name, thesis) in thesis_computed_tf {
        let lc = load_case(&summary, name);
        let t = &lc["surge_time"];
        let s = &lc["surge_spectral"];
        let mean_tf = num(&t["mean_drift_force_n"]) / TF;
        // The thesis' value came from its full 12-point QTF (two values are
        // lost in the OCR and bridged by interpolation here) and from the
        // measured basin spectrum (T1 = 10.3 s measured against 10.8 s
        // theoretical), so agreement within 10 % is what the inputs allow.
        assert!(
            (mean_tf / thesis - 1.0).abs() < 0.10,
            "{name}: {mean_tf} tf vs thesis {thesis} tf"
        );
        // The realisation's mean over 1.5 h and the spectral mean 2∫S P dω
        // differ only by the sampling of the sea (< 3 %).
        let spectral_tf = num(&s["mean_drift_force_n"]) / TF;
        assert!(
            (mean_tf / spectral_tf - 1.0).abs() < 0.03,
            "{name}: {mean_tf} vs {spectral_tf}"
        );
        // σ of surge: time domain against the frequency domain, within two
        // of Tucker's relative standard deviations of the variance.
        let sigma_t = num(&t["surge_sigma_m"]);
        let sigma_f = num(&s["sigma_m"]);
        let tucker = num(&s["variance_relative_uncertainty"]);
        assert!(
            ((sigma_t / sigma_f).powi(2) - 1.0).abs() < 2.0 * tucker,
            "{name}: {sigma_t} vs {sigma_f}"
        );
        // The synthesised sea has the requested Hs within sampling scatter.
        let hs = num(&t["waves"]["hs_from_sigma_m"]);
        assert!((hs / 11.5 - 1.0).abs() < 0.05, "{name}: Hs {hs}");
        means.push(mean_tf);
    }
    // The current increases the mean drift force (thesis: ×1.23).
    assert!(means[1] / means[0] > 1.1, "{means:?}");
    // With Aranha's drift damping the current lowers B̄1, as in the thesis
    // (48.2 → 42.8 tf·s/m: the D hump moves to lower in-situ frequencies).
    let b1 = |name: &str| num(&load_case(&summary, name)["surge_time"]["mean_drift_damping_n_s_m"]) / TF;
    let (still, current) = (b1("no-current-aranha"), b1("current-1.03-aranha"));
    assert!(current < still, "{still} {current}");
    // Within 20 % of the thesis' values, which came from its measured D (Fig. 2.11).
    assert!(
        (still / 48.2 - 1.0).abs() < 0.2 && (current / 42.8 - 1.0).abs() < 0.2,
        "{still} {current}"
    );
}

#[test]
fn the_same_seed_gives_the_same_numbers() {
    // Own scratch folders: `surge_current_example_against_the_thesis` runs
    // the same example in parallel, and a scratch folder is emptied first.
    let a = common::run_example("wichers-surge-current", "cli-seed-a").0;
    let b = common::run_example("wichers-surge-current", "cli-seed-b").0;
    assert_eq!(a["load_cases"], b["load_cases"]);
}

/// The simulated extinction test returns the damping it was given.
#[test]
fn extinction_example_recovers_the_damping() {
    let summary = run_example("wichers-extinction");
    let d = &load_case(&summary, "wichers-extinction")["decay"];
    let b11 = 18.2 * TF;
    assert!((num(&d["linear_damping_n_s_m"]) / b11 - 1.0).abs() < 0.01, "{d}");
    // δ = π B / (m μ_d) with m = 26,147 tf·s²/m, c = 16 tf/m: 0.0884.
    assert!((num(&d["log_decrement"]) - 0.0884).abs() < 0.001, "{d}");
}

// ---------------------------------------------------------------- bad input

fn write_case(dir: &Path, text: &str) -> PathBuf {
    let path = dir.join("case.toml");
    std::fs::write(&path, text).unwrap();
    path
}

const GOOD: &str = r#"
[vessel]
mass_kg = 2.4e8
surge_added_mass_kg = 1.6e7
[environment]
water_depth_m = 82.5
[environment.waves]
spectrum = "pierson-moskowitz"
hs_m = 11.5
t1_s = 10.8
[mooring]
surge_stiffness_n_m = 1.9e5
[damping]
surge_linear_n_s_m = 2.5e5
[drift]
qtf = "qtf.csv"
[analysis.surge_spectral]
"#;

const QTF: &str = "omega_rad_s,heading_deg,surge_n_m2,sway_n_m2,yaw_nm_m2\n0.3,180,-1e4,0,0\n0.6,180,-1e5,0,0\n1.0,180,-9e4,0,0\n";

/// Run a case that must fail; returns stderr, and checks nothing was written.
fn failing(name: &str, case: &str) -> String {
    let dir = scratch(name);
    std::fs::write(dir.join("qtf.csv"), QTF).unwrap();
    let path = write_case(&dir, case);
    let o = moorsim(&["run", path.to_str().unwrap()]);
    assert!(!o.status.success(), "{name} should fail");
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert_eq!(left.len(), 2, "{name}: output left behind: {left:?}");
    std::fs::remove_dir_all(&dir).ok();
    stderr
}

#[test]
fn a_good_case_runs_and_writes_beside_the_case() {
    let dir = scratch("good");
    std::fs::write(dir.join("qtf.csv"), QTF).unwrap();
    let path = write_case(&dir, GOOD);
    let o = moorsim(&["run", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("case-out/summary.json")).unwrap()).unwrap();
    assert!(num(&load_case(&summary, "case")["surge_spectral"]["sigma_m"]) > 0.0);
    assert!(dir.join("case-out/case/surge_spectral_spectra.csv").exists());
    assert!(
        dir.join("case-out/case/surge_spectral_response_spectrum.png")
            .exists()
    );
    assert!(
        dir.join("case-out/case/surge_spectral_response_spectrum.svg")
            .exists()
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn unknown_key_names_file_line_and_key() {
    let e = failing(
        "unknown",
        &GOOD.replace("hs_m = 11.5", "hs_m = 11.5\nsignificant_height = 3"),
    );
    assert!(
        e.contains("case.toml:10: environment.waves.significant_height: unknown field"),
        "{e}"
    );
}

#[test]
fn wrong_type_names_the_key() {
    let e = failing("type", &GOOD.replace("t1_s = 10.8", "t1_s = \"long\""));
    assert!(
        e.contains("case.toml:10: environment.waves.t1_s: invalid type"),
        "{e}"
    );
}

#[test]
fn missing_file_names_the_key_and_path() {
    let e = failing("missing", &GOOD.replace("qtf.csv", "nowhere.csv"));
    assert!(
        e.contains("drift.qtf") && e.contains("nowhere.csv") && e.contains("case.toml:16"),
        "{e}"
    );
}

#[test]
fn negative_mass_is_an_error() {
    let e = failing("mass", &GOOD.replace("mass_kg = 2.4e8", "mass_kg = -2.4e8"));
    assert!(
        e.contains("case.toml:3: vessel.mass_kg: must be a finite number > 0"),
        "{e}"
    );
}

#[test]
fn non_positive_hs_is_an_error() {
    let e = failing("hs", &GOOD.replace("hs_m = 11.5", "hs_m = 0.0"));
    assert!(
        e.contains("case.toml:9: environment.waves.hs_m: must be a finite number > 0"),
        "{e}"
    );
}

#[test]
fn an_empty_spectrum_table_is_an_error() {
    let case = GOOD.replace(
        "spectrum = \"pierson-moskowitz\"\nhs_m = 11.5\nt1_s = 10.8",
        "spectrum = \"table\"\ntable = \"empty.csv\"",
    );
    let dir = scratch("empty");
    std::fs::write(dir.join("qtf.csv"), QTF).unwrap();
    std::fs::write(dir.join("empty.csv"), "omega_rad_s, s_m2_s\n").unwrap();
    let path = write_case(&dir, &case);
    let o = moorsim(&["run", path.to_str().unwrap()]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("environment.waves.table") && e.contains("empty.csv"),
        "{e}"
    );
    assert!(!dir.join("case-out").exists());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn zero_wave_components_is_an_error() {
    let case = format!(
        "{GOOD}[analysis.surge_time]\nduration_s = 1000.0\n[environment.waves.synthesis]\ncomponents = 0\n"
    );
    let e = failing("components", &case);
    assert!(
        e.contains("environment.waves.synthesis.components: must be at least 1"),
        "{e}"
    );
}

#[test]
fn a_failing_load_case_leaves_no_output() {
    let case = format!(
        "{GOOD}\n[[load_case]]\nname = \"fine\"\n\n[[load_case]]\nname = \"bad\"\nenvironment.waves.hs_m = -1.0\n"
    );
    let e = failing("partial", &case);
    assert!(
        e.contains("load case `bad`") && e.contains("environment.waves.hs_m"),
        "{e}"
    );
}

/// A measured decay record (here an exact damped cosine) analysed from CSV:
/// δ = 2πζ/√(1−ζ²) and, with the spring given, B = δ c/(π μ_d)·… (eq. 2.4.2.6).
#[test]
fn decay_record_from_csv() {
    let dir = scratch("decay-record");
    let (zeta, omega_n, c11) = (0.02_f64, 0.025_f64, 1.9e5_f64);
    let omega_d = omega_n * (1.0 - zeta * zeta).sqrt();
    let mut csv = String::from("time_s,surge_m\n");
    for k in 0..=4000 {
        let t = k as f64;
        let x = 25.0 * (-zeta * omega_n * t).exp() * (omega_d * t).cos();
        csv.push_str(&format!("{t},{x}\n"));
    }
    std::fs::write(dir.join("decay.csv"), csv).unwrap();
    let case = format!("[mooring]\nsurge_stiffness_n_m = {c11}\n[analysis.decay]\nrecord = \"decay.csv\"\n");
    let path = write_case(&dir, &case);
    let o = moorsim(&["run", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("case-out/summary.json")).unwrap()).unwrap();
    let d = &load_case(&summary, "case")["decay"];
    let delta = 2.0 * std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt();
    assert!((num(&d["log_decrement"]) / delta - 1.0).abs() < 0.01, "{d}");
    assert!(
        (num(&d["natural_period_s"]) / (2.0 * std::f64::consts::PI / omega_d) - 1.0).abs() < 0.005,
        "{d}"
    );
    // B = 2ζ√(c m) with m = c/ω_n².
    let b = 2.0 * zeta * (c11 * c11 / (omega_n * omega_n)).sqrt();
    assert!((num(&d["linear_damping_n_s_m"]) / b - 1.0).abs() < 0.01, "{d}");
    std::fs::remove_dir_all(&dir).ok();
}
