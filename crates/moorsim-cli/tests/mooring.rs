//! End-to-end tests of the catenary moorings (issue 15): the examples'
//! results against the library checks they rest on, and errors that name
//! the line and the key.

use crate::common;

use common::{examples_dir, load_case, moorsim, num, run_example, scratch, text};

/// spread-semi: the OC4 lines under 800 kN in surge. The offset must close
/// on the written offset curve (the restoring force at that offset is the
/// load, within the curve's linear interpolation over 2 m: 1 %), and the
/// 6×6 stiffness is symmetric in its translation block (k12 = k21 to 1e-9).
#[test]
fn spread_semi_offset_and_stiffness() {
    let (summary, out) = run_example("spread-semi", "mooring-spread");
    let m = &load_case(&summary, "spread-semi")["mooring"];
    let x = num(&m["offset_m"][0]);
    assert!(x > 5.0 && x < 15.0, "offset {x} m under 800 kN");
    let csv = std::fs::read_to_string(out.join("spread-semi/offset_curves.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.trim().parse().unwrap()).collect())
        .collect();
    let i = rows.iter().position(|r| r[0] >= x).unwrap();
    let (a, b) = (&rows[i - 1], &rows[i]);
    let f = a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0]);
    assert!((f - 800.0).abs() < 8.0, "restoring at {x} m: {f} kN");
    let k = &m["stiffness_6x6"];
    assert!((num(&k[0][1]) - num(&k[1][0])).abs() < 1e-9 * num(&k[0][0]));
}

/// calm-buoy-tanker: the co-linear environment 1 is unstable (as the SPM
/// tanker on a fixed hawser point is, thesis §6), environments 2 and 3 have
/// a stable equilibrium, and every simulated tension is positive.
#[test]
fn calm_buoy_environments() {
    let (summary, _) = run_example("calm-buoy-tanker", "mooring-calm");
    for (name, stable) in [("env1", false), ("env2", true), ("env3", true)] {
        let m = &load_case(&summary, name)["mooring"];
        let p = m["principal_equilibrium"].as_u64().unwrap() as usize;
        assert_eq!(m["equilibria"][p]["stable"].as_bool(), Some(stable), "{name}");
        let s = &m["simulation"];
        assert!(num(&s["hawser_tension_n"]["min"]) > 0.0, "{name}");
        for l in s["leg_tensions_n"].as_array().unwrap() {
            assert!(num(&l["min"]) > 0.0, "{name}");
        }
    }
}

/// A segment without its axial stiffness, and a turret line without a
/// turret: the errors name the line, the segment and the key.
#[test]
fn errors_name_the_line_and_the_key() {
    let dir = scratch("mooring-errors");
    for (text_in, expected) in [
        (
            "[[mooring.line]]\nanchor_m = [500.0, 0.0, -100.0]\nfairlead_m = [10.0, 0.0, -5.0]\n[[mooring.line.segment]]\nlength_m = 520.0\nweight_n_m = 1000.0\n[analysis.mooring]\n",
            "mooring.line[0].segment[0].ea_n",
        ),
        (
            "[[mooring.line]]\nattach = \"turret\"\nanchor_m = [500.0, 0.0, -100.0]\nfairlead_m = [10.0, 0.0, -5.0]\n[[mooring.line.segment]]\nlength_m = 520.0\nmaterial = \"chain-studless\"\n[analysis.mooring]\n",
            "mooring.line[0].segment[0].diameter_m",
        ),
    ] {
        let case = dir.join("case.toml");
        std::fs::write(
            &case,
            format!("title = \"t\"\n[environment]\nwater_depth_m = 100.0\n{text_in}"),
        )
        .unwrap();
        let o = moorsim(&[
            "run",
            case.to_str().unwrap(),
            "--out",
            dir.join("out").to_str().unwrap(),
        ]);
        assert!(!o.status.success());
        assert!(text(&o).contains(expected), "{expected}: {}", text(&o));
    }
}

/// turret-fpso: the SPM summaries report the turret's and every line's
/// tension. At the equilibrium the turret's tension is its most loaded
/// line's (the element's tension is defined so, to 1e-9); in the
/// simulation the turret's maximum is the largest of its lines' maxima (the
/// same samples, exactly) and each line's mean lies between its min and max
/// (to rounding) with an MPM at or above the mean; the lines' profiles at the equilibrium
/// are written (line_profiles.csv, 9 lines × (s, z) columns).
#[test]
fn turret_fpso_reports_every_line_tension() {
    let (summary, out) = run_example("turret-fpso", "mooring-turret");
    for name in ["env1", "env2", "env3"] {
        let lc = load_case(&summary, name);
        let eq = &lc["equilibrium"]["solutions"][0]["element_tensions_n"][0];
        assert_eq!(eq["name"].as_str(), Some("mooring.turret"), "{name}");
        let lines = eq["lines"].as_array().unwrap();
        assert_eq!(lines.len(), 9);
        let most = lines.iter().map(|l| num(&l["tension_n"])).fold(0.0f64, f64::max);
        assert!(
            (num(&eq["tension_n"]) - most).abs() <= 1e-9 * most,
            "{name}: {eq}"
        );
        let sim = &lc["simulate"]["element_tensions_n"][0];
        let lines = sim["lines"].as_array().unwrap();
        let most = lines
            .iter()
            .map(|l| num(&l["tension_n"]["max"]))
            .fold(0.0f64, f64::max);
        assert!(
            (num(&sim["tension_n"]["max"]) - most).abs() <= 1e-9 * most,
            "{name}: {sim}"
        );
        // A slack line hangs straight down at a constant tension (w × height): its
        // mean may differ from min = max by the rounding of the sum, 1e-12.
        for l in lines {
            let t = &l["tension_n"];
            let (lo, mean, hi) = (num(&t["min"]), num(&t["mean"]), num(&t["max"]));
            let r = 1e-12 * hi;
            assert!(lo > 0.0 && lo <= mean + r && mean <= hi + r, "{name}: {l}");
            assert!(num(&t["most_probable_max"]) >= mean - r, "{name}: {l}");
        }
        let csv = std::fs::read_to_string(out.join(format!("{name}/line_profiles.csv"))).unwrap();
        assert_eq!(csv.lines().next().unwrap().split(',').count(), 18, "{name}");
        let et = std::fs::read_to_string(out.join(format!("{name}/element_tensions.csv"))).unwrap();
        assert_eq!(
            et.lines().next().unwrap().split(',').count(),
            11,
            "{name}: time, turret, 9 lines"
        );
    }
}

/// Turret friction keys: all three or none; the error names the table and
/// the missing keys.
#[test]
fn turret_friction_needs_all_three_keys() {
    let dir = scratch("mooring-friction");
    let ex = examples_dir();
    let text_in = std::fs::read_to_string(ex.join("turret-fpso.toml"))
        .unwrap()
        .replace("\"data/", &format!("\"{}/data/", ex.display()))
        .replace(
            "centre_m = [100.0, 0.0, 0.0]",
            "centre_m = [100.0, 0.0, 0.0]\nfriction_coefficient = 0.1",
        );
    let case = dir.join("case.toml");
    std::fs::write(&case, text_in).unwrap();
    let o = moorsim(&[
        "run",
        case.to_str().unwrap(),
        "--out",
        dir.join("out").to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    let t = text(&o);
    assert!(
        t.contains("mooring.turret") && t.contains("bearing_radius_m"),
        "{t}"
    );
}
