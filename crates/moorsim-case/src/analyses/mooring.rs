//! The catenary moorings of a case (issue 15): `[[mooring.line]]` and
//! `[mooring.turret]` as mooring elements of the single point mooring
//! model ([`elements`], the hook in `spm.rs`), and `[analysis.mooring]`:
//! the spread mooring (pretension, offset under a steady load, the 6×6
//! stiffness and its principal directions, offset curves, line profiles)
//! or, with `[mooring.calm_buoy]`, the CALM buoy + tanker system
//! (equilibrium of both bodies, joint stability, time domain with leg and
//! hawser tension statistics). Models and defaults: `moorsim_sim::mooring`.

use std::path::Path;

use anyhow::{Result, bail};
use serde_json::{Value, json};

use moorsim_sim::equilibrium::Equilibrium;
use moorsim_sim::mooring::calm_buoy::{self, CalmBuoy, CalmSystem};
use moorsim_sim::mooring::catenary::{Catenary, LineSegment};
use moorsim_sim::mooring::{
    Element, MooringElement, MooringLine, Pose, SpreadMooring, Turret, TurretFriction, principal_stiffness,
};
use moorsim_sim::mooring::{TensionStatistics, element_tension_statistics};
use moorsim_sim::spm_model::SpmModel;
use moorsim_sim::spm_simulation::{SignalStats, SimulationMethod, SimulationRecord};

use super::build::{at, non_negative, positive};
use crate::case::schema_mooring::{LineAttachment, MaterialSpec, SegmentSpec, TurretSpec};
use crate::case::{Case, LoadCase};
use crate::output::{write_columns, write_json};
use crate::plot::{LinePlot, Series, histogram};

const G: f64 = 9.80665;

/// The case's lines by what they are fastened to.
#[derive(Default)]
struct CaseLines {
    hull: Vec<MooringLine>,
    turret: Vec<MooringLine>,
    buoy: Vec<MooringLine>,
}

/// True when the case has `[[mooring.line]]`s on the hull or a turret
/// (then a hawser is not needed by the SPM analyses).
pub fn has_ship_lines(lc: &LoadCase) -> bool {
    lc.spec
        .mooring
        .as_ref()
        .and_then(|m| m.line.as_ref())
        .is_some_and(|l| l.iter().any(|s| s.attach != LineAttachment::CalmBuoy))
}

fn segment(case: &Case, lc: &LoadCase, key: &str, s: &SegmentSpec) -> Result<LineSegment> {
    let length_m = positive(case, lc, &format!("{key}.length_m"), s.length_m)?;
    let from_material = match (s.material, s.diameter_m) {
        (Some(MaterialSpec::ChainStudless), Some(d)) => {
            let d = positive(case, lc, &format!("{key}.diameter_m"), d)?;
            Some((0.87 * 19.9e3 * d * d * G, 85.4e9 * d * d))
        }
        (Some(_), None) => bail!(case.key_error(
            lc,
            &format!("{key}.diameter_m"),
            "`material` needs the nominal diameter `diameter_m`"
        )),
        (None, Some(_)) => bail!(case.key_error(
            lc,
            &format!("{key}.material"),
            "`diameter_m` needs a `material` (\"chain-studless\")"
        )),
        (None, None) => None,
    };
    let weight_n_m = match (s.weight_n_m, from_material) {
        (Some(w), _) => w,
        (None, Some((w, _))) => w,
        (None, None) => bail!(case.key_error(
            lc,
            &format!("{key}.weight_n_m"),
            "give the submerged weight `weight_n_m` or `material` + `diameter_m`"
        )),
    };
    let ea_n = match (s.ea_n, from_material) {
        (Some(e), _) => positive(case, lc, &format!("{key}.ea_n"), e)?,
        (None, Some((_, e))) => e,
        (None, None) => bail!(case.key_error(
            lc,
            &format!("{key}.ea_n"),
            "give the axial stiffness `ea_n` or `material` + `diameter_m`"
        )),
    };
    let seabed_friction = non_negative(
        case,
        lc,
        &format!("{key}.seabed_friction"),
        s.seabed_friction.unwrap_or(0.0),
    )?;
    let mbl_n = s
        .mbl_n
        .map(|m| positive(case, lc, &format!("{key}.mbl_n"), m))
        .transpose()?;
    Ok(LineSegment {
        length_m,
        weight_n_m,
        ea_n,
        seabed_friction,
        mbl_n,
    })
}

/// The lines with `attach = "calm-buoy"` (fairleads from the buoy centre
/// at the waterline), for the 6-DOF CALM buoy of `[analysis.cummins]`.
pub(crate) fn buoy_lines(case: &Case, lc: &LoadCase) -> Result<Vec<MooringLine>> {
    Ok(case_lines(case, lc)?.buoy)
}

fn case_lines(case: &Case, lc: &LoadCase) -> Result<CaseLines> {
    let mut out = CaseLines::default();
    let Some(list) = lc.spec.mooring.as_ref().and_then(|m| m.line.as_ref()) else {
        return Ok(out);
    };
    for (i, l) in list.iter().enumerate() {
        let key = format!("mooring.line[{i}]");
        if l.segment.is_empty() {
            bail!(case.key_error(lc, &key, "a line needs at least one [[mooring.line.segment]]"));
        }
        let segments = l
            .segment
            .iter()
            .enumerate()
            .map(|(k, s)| segment(case, lc, &format!("{key}.segment[{k}]"), s))
            .collect::<Result<Vec<_>>>()?;
        let joints = l
            .joint_weights_n
            .clone()
            .unwrap_or_else(|| vec![0.0; segments.len() - 1]);
        if joints.len() + 1 != segments.len() {
            bail!(case.key_error(
                lc,
                &format!("{key}.joint_weights_n"),
                format!(
                    "has {} values for {} joints (one per joint between segments)",
                    joints.len(),
                    segments.len() - 1
                )
            ));
        }
        if !(l.anchor_m[2] < 0.0) {
            bail!(case.key_error(
                lc,
                &format!("{key}.anchor_m"),
                "the anchor's z (the seabed depth there) must be negative"
            ));
        }
        let line = MooringLine {
            name: l.name.clone().unwrap_or(key.clone()),
            anchor_m: l.anchor_m,
            fairlead_body_m: l.fairlead_m,
            line: Catenary {
                segments,
                joint_weights_n: joints,
                on_seabed: true,
            },
        };
        at(case, lc, &key, line.line.validate(&key))?;
        match l.attach {
            LineAttachment::Hull => out.hull.push(line),
            LineAttachment::Turret => out.turret.push(line),
            LineAttachment::CalmBuoy => out.buoy.push(line),
        }
    }
    Ok(out)
}

/// The SPM hook: the hull lines as one spread-mooring element and the
/// turret lines on `[mooring.turret]` (the CALM buoy's legs are not on the
/// ship).
pub fn elements(case: &Case, lc: &LoadCase) -> Result<Vec<Element>> {
    let lines = case_lines(case, lc)?;
    let has_buoy = lc.spec.mooring.as_ref().is_some_and(|m| m.calm_buoy.is_some());
    if !lines.buoy.is_empty() && !has_buoy {
        bail!(case.key_error(
            lc,
            "mooring",
            "lines with attach = \"calm-buoy\" need a [mooring.calm_buoy] table"
        ));
    }
    let mut out = Vec::new();
    if !lines.hull.is_empty() {
        out.push(Element::Spread(SpreadMooring { lines: lines.hull }));
    }
    let turret = lc.spec.mooring.as_ref().and_then(|m| m.turret.as_ref());
    match (turret, lines.turret.is_empty()) {
        (Some(t), false) => out.push(Element::Turret(Turret {
            centre_body_m: t.centre_m,
            lines: lines.turret,
            friction: turret_friction(case, lc, t)?,
        })),
        (None, false) => bail!(case.key_error(
            lc,
            "mooring",
            "lines with attach = \"turret\" need a [mooring.turret] table (centre_m)"
        )),
        (Some(_), true) => bail!(case.key_error(
            lc,
            "mooring.turret",
            "no [[mooring.line]] has attach = \"turret\""
        )),
        (None, true) => {}
    }
    Ok(out)
}

/// The bearing friction of `[mooring.turret]`: all three keys or none.
fn turret_friction(case: &Case, lc: &LoadCase, t: &TurretSpec) -> Result<Option<TurretFriction>> {
    let key = |k: &str| format!("mooring.turret.{k}");
    match (t.friction_coefficient, t.bearing_radius_m, t.friction_velocity_rad_s) {
        (None, None, None) => Ok(None),
        (Some(mu), Some(r), Some(w0)) => Ok(Some(TurretFriction {
            friction_coefficient: non_negative(case, lc, &key("friction_coefficient"), mu)?,
            bearing_radius_m: non_negative(case, lc, &key("bearing_radius_m"), r)?,
            friction_velocity_rad_s: positive(case, lc, &key("friction_velocity_rad_s"), w0)?,
        })),
        _ => bail!(case.key_error(
            lc,
            "mooring.turret",
            "turret friction needs all of friction_coefficient, bearing_radius_m and friction_velocity_rad_s (or none of them)"
        )),
    }
}

/// `[analysis.mooring]`.
pub fn run(case: &Case, lc: &LoadCase, dir: &Path) -> Result<Value> {
    let has_buoy = lc.spec.mooring.as_ref().is_some_and(|m| m.calm_buoy.is_some());
    if has_buoy {
        calm(case, lc, dir)
    } else {
        spread(case, lc, dir)
    }
}

fn spec(lc: &LoadCase) -> crate::case::schema_mooring::MooringAnalysisSpec {
    lc.spec
        .analysis
        .mooring
        .clone()
        .expect("run only when [analysis.mooring] is present")
}

/// Write each line's profile (x, y, z) and plot them in their vertical
/// planes (horizontal distance from the anchor, z).
fn profiles(lines: &[MooringLine], pose: &Pose, dir: &Path, title: &str) -> Result<Vec<Value>> {
    let at: Vec<(&MooringLine, Pose)> = lines.iter().map(|l| (l, *pose)).collect();
    profiles_at(&at, dir, title)
}

/// [`profiles`] with each line solved at its own pose.
fn profiles_at(lines: &[(&MooringLine, Pose)], dir: &Path, title: &str) -> Result<Vec<Value>> {
    let mut out = Vec::new();
    let mut curves = Vec::new();
    for (l, pose) in lines {
        let st = l.state(pose).map_err(anyhow::Error::from)?;
        let p = l.profile_earth(&st, 40);
        let s: Vec<f64> = p
            .iter()
            .map(|q| (q[0] - l.anchor_m[0]).hypot(q[1] - l.anchor_m[1]))
            .collect();
        let z: Vec<f64> = p.iter().map(|q| q[2]).collect();
        curves.push((l.name.clone(), s, z));
        // Per segment with an MBL: (segment index, tension / MBL).
        let util: Vec<Value> = l
            .line
            .utilisation(&st.solution)
            .iter()
            .enumerate()
            .filter_map(|(i, u)| u.map(|u| json!({"segment": i, "utilisation": u})))
            .collect();
        out.push(json!({
            "name": l.name,
            "fairlead_tension_n": st.solution.fairlead_tension_n(),
            "anchor_tension_n": st.solution.anchor_tension_n(),
            "horizontal_tension_n": st.solution.h_n,
            "grounded_length_m": st.solution.grounded_length_m,
            "utilisation": util,
        }));
    }
    let mut cols: Vec<Vec<f64>> = Vec::new();
    let mut header = Vec::new();
    for (name, s, z) in &curves {
        header.push(format!("{name}_s_m"));
        header.push(format!("{name}_z_m"));
        cols.push(s.clone());
        cols.push(z.clone());
    }
    let h: Vec<&str> = header.iter().map(String::as_str).collect();
    let c: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    write_columns(&dir.join("line_profiles.csv"), &h, &c)?;
    LinePlot {
        title: title.into(),
        x_label: "horizontal distance from the anchor (m)".into(),
        y_label: "z (m)".into(),
        series: curves
            .iter()
            .map(|(n, s, z)| Series {
                label: n.clone(),
                x: s,
                y: z,
            })
            .collect(),
    }
    .write(dir, "line_profiles")?;
    Ok(out)
}

/// The name of each mooring element of an SPM model (order of
/// `SpmModel::mooring_elements`): the case keys of the hawsers and springs,
/// a line's name, `mooring.turret`, `hull lines` (the spread mooring).
pub fn element_names(model: &SpmModel) -> Vec<String> {
    let mut names: Vec<String> = (0..model.hawsers.len())
        .map(|i| format!("mooring.hawser[{i}]"))
        .collect();
    names.extend((0..model.springs.len()).map(|i| format!("mooring.spring[{i}]")));
    names.extend(model.elements.iter().map(element_name));
    names
}

/// The name of one mooring element in outputs (a catenary line by its own
/// name).
pub(crate) fn element_name(e: &Element) -> String {
    match e {
        Element::Hawser(_) => "hawser".to_string(),
        Element::Spring(_) => "spring".to_string(),
        Element::Line(l) => l.name.clone(),
        Element::Turret(_) => "mooring.turret".to_string(),
        Element::Spread(_) => "hull lines".to_string(),
    }
}

/// The SPM equilibrium's `element_tensions_n`: each element's tension (a
/// turret's or spread mooring's most loaded line) and each of its lines'
/// fairlead tension, N; and, with catenary lines, their profiles at the
/// equilibrium (`line_profiles.csv` and plot in `dir`).
pub fn spm_equilibrium_tensions(model: &SpmModel, eq: &Equilibrium, dir: Option<&Path>) -> Result<Value> {
    let pose = Pose::planar(eq.position_m[0], eq.position_m[1], eq.heading_rad);
    let names = element_names(model);
    let first = names.len() - model.elements.len();
    let mut out = Vec::new();
    let mut at = Vec::new();
    for (j, name) in names.iter().enumerate() {
        let mut v = json!({ "name": name, "tension_n": eq.element_tensions_n.get(j) });
        if let Some(e) = j.checked_sub(first).and_then(|i| model.elements.get(i)) {
            let t = e.line_tensions_n(&pose).map_err(anyhow::Error::from)?;
            let lines: Vec<Value> = e
                .lines()
                .iter()
                .zip(&t)
                .map(|(l, t)| json!({ "name": l.name, "tension_n": t }))
                .collect();
            v["lines"] = json!(lines);
            let lp = e.line_pose(&pose);
            at.extend(e.lines().iter().map(|l| (l, lp)));
        }
        out.push(v);
    }
    if let Some(dir) = dir
        && !at.is_empty()
    {
        profiles_at(&at, dir, "mooring lines at the equilibrium")?;
    }
    Ok(Value::Array(out))
}

fn tension_json(s: &TensionStatistics) -> Value {
    json!({
        "mean": s.stats.mean, "sigma": s.stats.sigma, "max": s.stats.max, "min": s.stats.min,
        "most_probable_max": s.most_probable_max_n,
    })
}

/// The SPM simulation's `element_tensions_n`: the statistics (after the
/// transient) of each element's tension and of each of its lines', and
/// `element_tensions.csv` (time, then one column per element and line).
pub fn spm_simulation_tensions(
    model: &SpmModel,
    rec: &SimulationRecord,
    transient_s: f64,
    dir: &Path,
) -> Result<Value> {
    let names = element_names(model);
    let st = element_tension_statistics(rec, &model.elements, transient_s).map_err(anyhow::Error::from)?;
    let first = names.len() - model.elements.len();
    let mut header = vec!["time_s".to_string()];
    let mut cols = vec![rec.times_s()];
    let mut out = Vec::new();
    for (j, (name, s)) in names.iter().zip(&st).enumerate() {
        header.push(format!("{name}_n"));
        cols.push(rec.element_tensions_n.iter().map(|t| t[j]).collect());
        let mut v = json!({ "name": name });
        v["tension_n"] = tension_json(&s.element);
        if let Some(e) = j.checked_sub(first).and_then(|i| model.elements.get(i)) {
            let per_state = rec
                .states
                .iter()
                .map(|y| e.line_tensions_n(&Pose::planar(y[0], y[1], y[2])))
                .collect::<std::result::Result<Vec<_>, _>>()
                .map_err(anyhow::Error::from)?;
            let lines: Vec<Value> = e
                .lines()
                .iter()
                .zip(&s.lines)
                .enumerate()
                .map(|(l, (line, ls))| {
                    header.push(format!("{}_n", line.name));
                    cols.push(per_state.iter().map(|t| t[l]).collect());
                    json!({ "name": line.name, "tension_n": tension_json(ls) })
                })
                .collect();
            v["lines"] = json!(lines);
        }
        out.push(v);
    }
    let h: Vec<&str> = header.iter().map(String::as_str).collect();
    let c: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    write_columns(&dir.join("element_tensions.csv"), &h, &c)?;
    Ok(Value::Array(out))
}

fn spread(case: &Case, lc: &LoadCase, dir: &Path) -> Result<Value> {
    let a = spec(lc);
    let lines = case_lines(case, lc)?;
    if lines.hull.is_empty() {
        bail!(case.key_error(
            lc,
            "analysis.mooring",
            "needs [[mooring.line]]s on the hull (attach = \"hull\") or a [mooring.calm_buoy]"
        ));
    }
    let sys = SpreadMooring { lines: lines.hull };
    let start = Pose::planar(0.0, 0.0, 0.0);
    let load = a.steady_load_n.unwrap_or([0.0; 3]);
    let kb = [[0.0; 6]; 6];
    let free = [true, true, false, false, false, true];
    let off = at(
        case,
        lc,
        "analysis.mooring.steady_load_n",
        sys.equilibrium(&start, &[load[0], load[1], 0.0, 0.0, 0.0, load[2]], &kb, free),
    )?;
    let k = at(case, lc, "mooring.line", sys.stiffness(&off.pose))?;
    let (values, vectors) = at(case, lc, "mooring.line", principal_stiffness(&k))?;
    let depth = sys.lines.iter().map(|l| -l.anchor_m[2]).fold(0.0, f64::max);
    let max_off = positive(
        case,
        lc,
        "analysis.mooring.max_offset_m",
        a.max_offset_m.unwrap_or(0.1 * depth),
    )?;
    let n = a.offset_points.unwrap_or(21);
    if !(2..=10_000).contains(&n) {
        bail!(case.key_error(
            lc,
            "analysis.mooring.offset_points",
            format!("must be 2 to 10000, got {n}")
        ));
    }
    if dirs_count(&a) > 360 {
        bail!(case.key_error(
            lc,
            "analysis.mooring.offset_directions_deg",
            "give at most 360 directions"
        ));
    }
    let offsets: Vec<f64> = (0..n).map(|i| max_off * i as f64 / (n - 1) as f64).collect();
    let dirs = a.offset_directions_deg.clone().unwrap_or_else(|| vec![0.0, 90.0]);
    let mut curves = Vec::new();
    for d in &dirs {
        let c = at(
            case,
            lc,
            "analysis.mooring.max_offset_m",
            sys.offset_curve(&start, d.to_radians(), &offsets),
        )?;
        curves.push((
            format!("{d} deg"),
            c.iter().map(|p| p[1] / 1e3).collect::<Vec<f64>>(),
        ));
    }
    let mut cols: Vec<&[f64]> = vec![&offsets];
    let mut header = vec!["offset_m".to_string()];
    for (name, f) in &curves {
        header.push(format!("restoring_{}_kn", name.replace(' ', "_")));
        cols.push(f);
    }
    let h: Vec<&str> = header.iter().map(String::as_str).collect();
    write_columns(&dir.join("offset_curves.csv"), &h, &cols)?;
    LinePlot {
        title: format!("{}: offset–restoring curves", lc.name),
        x_label: "offset (m)".into(),
        y_label: "restoring force (kN)".into(),
        series: curves
            .iter()
            .map(|(n, f)| Series {
                label: n.clone(),
                x: &offsets,
                y: f,
            })
            .collect(),
    }
    .write(dir, "offset_curves")?;
    let lines_json = profiles(
        &sys.lines,
        &off.pose,
        dir,
        &format!("{}: line profiles at the offset", lc.name),
    )?;
    let summary = json!({
        "offset_m": [off.pose.position_m[0], off.pose.position_m[1]],
        "offset_heading_deg": off.pose.rotation_rad[2].to_degrees(),
        "residual": off.residual,
        "stiffness_6x6": k,
        "principal_stiffness": values,
        "principal_directions": vectors,
        "k11_n_m": k[0][0],
        "k22_n_m": k[1][1],
        "k66_n_m_rad": k[5][5],
        "lines": lines_json,
    });
    write_json(&dir.join("mooring.json"), &summary)?;
    Ok(summary)
}

fn dirs_count(a: &crate::case::schema_mooring::MooringAnalysisSpec) -> usize {
    a.offset_directions_deg.as_ref().map_or(2, Vec::len)
}

fn stats(s: &SignalStats) -> Value {
    json!({"mean": s.mean, "sigma": s.sigma, "max": s.max, "min": s.min, "significant": s.significant})
}

fn calm(case: &Case, lc: &LoadCase, dir: &Path) -> Result<Value> {
    let a = spec(lc);
    let b = lc
        .spec
        .mooring
        .as_ref()
        .and_then(|m| m.calm_buoy.as_ref())
        .expect("checked by run");
    let lines = case_lines(case, lc)?;
    let mut tanker = super::spm::tanker_model(case, lc)?;
    if tanker.hawsers.is_empty() {
        bail!(case.key_error(
            lc,
            "mooring.hawser",
            "the CALM buoy needs a [[mooring.hawser]] from the tanker to the buoy"
        ));
    }
    let hawser = tanker.hawsers.remove(0);
    let mut buoy = CalmBuoy::cylinder(b.diameter_m, b.draft_m, SpreadMooring { lines: lines.buoy });
    if let Some(c) = b.added_mass_coefficient {
        buoy.added_mass_coefficient = c;
    }
    if let Some(c) = b.drag_coefficient {
        buoy.drag_coefficient = c;
    }
    if let Some(c) = b.linear_damping_n_s_m {
        buoy.linear_damping_n_s_m = c;
    }
    buoy.rho_kg_m3 = super::build::water(case, lc)?.rho_kg_m3;
    let sys = CalmSystem { tanker, hawser, buoy };
    at(case, lc, "mooring.calm_buoy", sys.validate())?;
    let eqs = at(
        case,
        lc,
        "environment",
        sys.equilibria(a.heading_scan_points.unwrap_or(12)),
    )?;
    let mut eq_json = Vec::new();
    let mut best: Option<(usize, f64)> = None;
    for (i, e) in eqs.iter().enumerate() {
        let st = at(case, lc, "mooring.calm_buoy", sys.stability(e))?;
        if st.stable && best.is_none_or(|(_, t)| e.hawser_tension_n < t) {
            best = Some((i, e.hawser_tension_n));
        }
        eq_json.push(json!({
            "tanker_position_m": [e.q[0], e.q[1]],
            "heading_deg": e.q[2].to_degrees(),
            "buoy_position_m": [e.q[3], e.q[4]],
            "hawser_tension_n": e.hawser_tension_n,
            "leg_tensions_n": e.leg_tensions_n,
            "residual": e.residual,
            "stable": st.stable,
            "max_growth_rate_1_s": st.max_growth_rate_1_s,
            "eigenvalues": st.eigenvalues.iter().map(|z| [z.re, z.im]).collect::<Vec<_>>(),
        }));
    }
    let principal = best.map_or(0, |(i, _)| i);
    let eq = &eqs[principal];
    let legs_json = profiles(
        &sys.buoy.legs.lines,
        &Pose::planar(eq.q[3], eq.q[4], 0.0),
        dir,
        &format!("{}: CALM buoy legs at equilibrium", lc.name),
    )?;
    let mut summary = json!({
        "equilibria": eq_json,
        "principal_equilibrium": principal,
        "legs": legs_json,
    });
    let duration = non_negative(
        case,
        lc,
        "analysis.mooring.duration_s",
        a.duration_s.unwrap_or(0.0),
    )?;
    if duration > 0.0 {
        let dt = positive(
            case,
            lc,
            "analysis.mooring.output_step_s",
            a.output_step_s.unwrap_or(2.0),
        )?;
        let transient = non_negative(
            case,
            lc,
            "analysis.mooring.transient_s",
            a.transient_s.unwrap_or(0.1 * duration),
        )?;
        let mut y0 = eq.state();
        y0[2] += a.initial_heading_offset_deg.unwrap_or(0.0).to_radians();
        let method = SimulationMethod::Adaptive {
            rtol: 1e-7,
            max_step_s: 5.0,
        };
        let rec = at(
            case,
            lc,
            "analysis.mooring",
            sys.simulate(y0, duration, dt, method),
        )?;
        let st = at(
            case,
            lc,
            "analysis.mooring.transient_s",
            calm_buoy::statistics(&rec, transient),
        )?;
        simulation_outputs(lc, dir, &rec, transient)?;
        summary["simulation"] = json!({
            "duration_s": duration,
            "transient_s": transient,
            "steps": rec.steps,
            "hawser_tension_n": stats(&st.hawser_tension),
            "leg_tensions_n": st.leg_tensions.iter().map(stats).collect::<Vec<_>>(),
            "heading_deg": stats(&SignalStats {
                mean: st.heading.mean.to_degrees(),
                sigma: st.heading.sigma.to_degrees(),
                max: st.heading.max.to_degrees(),
                min: st.heading.min.to_degrees(),
                significant: st.heading.significant.to_degrees(),
            }),
            "buoy_x_m": stats(&st.buoy_offset[0]),
            "buoy_y_m": stats(&st.buoy_offset[1]),
            "wave_drift": "mean drift only in the CLI two-body simulation (the library takes irregular drift records)",
        });
    }
    write_json(&dir.join("mooring.json"), &summary)?;
    Ok(summary)
}

/// Time series CSV, tension plots and per-line histograms.
fn simulation_outputs(
    lc: &LoadCase,
    dir: &Path,
    rec: &calm_buoy::CalmRecord,
    transient_s: f64,
) -> Result<()> {
    let t: Vec<f64> = (0..rec.states.len()).map(|k| k as f64 * rec.dt_s).collect();
    let col = |i: usize| rec.states.iter().map(|y| y[i]).collect::<Vec<f64>>();
    let (xt, yt, psi, xb, yb) = (
        col(0),
        col(1),
        col(2).iter().map(|v| v.to_degrees()).collect::<Vec<_>>(),
        col(6),
        col(7),
    );
    let hawser_kn: Vec<f64> = rec.hawser_tension_n.iter().map(|v| v / 1e3).collect();
    let n_legs = rec.leg_tensions_n.first().map_or(0, Vec::len);
    let legs_kn: Vec<Vec<f64>> = (0..n_legs)
        .map(|l| rec.leg_tensions_n.iter().map(|v| v[l] / 1e3).collect())
        .collect();
    let mut header = vec![
        "t_s",
        "tanker_x_m",
        "tanker_y_m",
        "heading_deg",
        "buoy_x_m",
        "buoy_y_m",
        "hawser_tension_kn",
    ];
    let names: Vec<String> = (0..n_legs).map(|l| format!("leg{l}_tension_kn")).collect();
    header.extend(names.iter().map(String::as_str));
    let mut cols: Vec<&[f64]> = vec![&t, &xt, &yt, &psi, &xb, &yb, &hawser_kn];
    cols.extend(legs_kn.iter().map(Vec::as_slice));
    write_columns(&dir.join("calm_time_series.csv"), &header, &cols)?;
    let mut series = vec![Series {
        label: "hawser".into(),
        x: &t,
        y: &hawser_kn,
    }];
    for (l, v) in legs_kn.iter().enumerate() {
        series.push(Series {
            label: format!("leg {l}"),
            x: &t,
            y: v,
        });
    }
    LinePlot {
        title: format!("{}: hawser and leg tensions", lc.name),
        x_label: "t (s)".into(),
        y_label: "tension (kN)".into(),
        series,
    }
    .write(dir, "tensions")?;
    let start = ((transient_s / rec.dt_s).round() as usize).min(t.len().saturating_sub(1));
    let mut hist = vec![("hawser".to_string(), histogram(&hawser_kn[start..], 40))];
    for (l, v) in legs_kn.iter().enumerate() {
        hist.push((format!("leg {l}"), histogram(&v[start..], 40)));
    }
    LinePlot {
        title: format!("{}: tension histograms", lc.name),
        x_label: "tension (kN)".into(),
        y_label: "samples".into(),
        series: hist
            .iter()
            .map(|(n, (x, y))| Series {
                label: n.clone(),
                x,
                y,
            })
            .collect(),
    }
    .write(dir, "tension_histograms")?;
    Ok(())
}
