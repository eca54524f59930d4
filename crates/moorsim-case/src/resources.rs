//! Resource estimates before a run: every analysis of every load case says
//! how much memory its largest arrays need, from the keys that drive them,
//! and a run that would need more than the machine has (or more than
//! `--max-memory`) is refused before anything is computed. Counts that no
//! machine could work through (a million strip stations, a billion output
//! steps) are refused with the key that sets them.
//!
//! The estimates are upper bounds of the big arrays (records, influence
//! matrices), not of every allocation; they are meant to catch a mistyped
//! exponent, not to budget a run to the megabyte.

use anyhow::{Result, bail};

use crate::analyses::AnalysisKind;
use crate::case::schema_bem::{MeshSpec, OmegaSpec};
use crate::case::{Case, LoadCase};

/// Memory a run may use.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    /// Bytes; from `--max-memory`, else the memory the OS says is available.
    pub max_bytes: f64,
    /// Where `max_bytes` came from, for messages.
    pub from_user: bool,
}

impl Limits {
    /// From the `--max-memory` option (e.g. "16G", "512M", "2e9"), else
    /// the available memory of the machine.
    pub fn new(max_memory: Option<&str>) -> Result<Limits> {
        match max_memory {
            Some(text) => Ok(Limits {
                max_bytes: parse_bytes(text)?,
                from_user: true,
            }),
            None => Ok(Limits {
                max_bytes: available_memory_bytes().unwrap_or(f64::INFINITY),
                from_user: false,
            }),
        }
    }
}

static LIMITS: std::sync::OnceLock<Limits> = std::sync::OnceLock::new();

/// Set the limits of this process's runs (once; later calls are ignored).
pub fn set_limits(limits: Limits) {
    LIMITS.set(limits).ok();
}

/// The limits set by [`set_limits`], else the machine's available memory.
pub fn limits() -> Limits {
    *LIMITS.get_or_init(|| {
        Limits::new(None).unwrap_or(Limits {
            max_bytes: f64::INFINITY,
            from_user: false,
        })
    })
}

/// Refuse a mesh read from a file whose panel method would not fit.
pub fn check_bem_panels(case: &Case, lc: &LoadCase, panels: usize) -> Result<()> {
    let limits = limits();
    let panels = panels as f64;
    let bytes = bem_bytes(panels);
    if panels > MAX_PANELS || bytes > limits.max_bytes {
        bail!(case.key_error(
            lc,
            "body.mesh",
            format!(
                "{panels:.0} panels need about {} for the panel method's matrices, more than {}",
                show_bytes(bytes),
                if limits.from_user {
                    "--max-memory allows"
                } else {
                    "this machine has available (see --max-memory)"
                }
            )
        ));
    }
    Ok(())
}

/// "16G", "512M", "64k", "2e9" (bytes; binary multiples).
pub fn parse_bytes(text: &str) -> Result<f64> {
    let t = text.trim();
    let (number, unit) = match t
        .char_indices()
        .find(|(_, c)| c.is_ascii_alphabetic() && *c != 'e' && *c != 'E')
    {
        Some((i, _)) => (&t[..i], t[i..].trim().to_ascii_uppercase()),
        None => (t, String::new()),
    };
    let factor = match unit.trim_end_matches("IB").trim_end_matches('B') {
        "" => 1.0,
        "K" => 1024.0,
        "M" => 1024.0 * 1024.0,
        "G" => 1024.0 * 1024.0 * 1024.0,
        "T" => 1024.0f64.powi(4),
        _ => bail!("--max-memory {text}: give bytes with an optional K, M, G or T (e.g. 16G)"),
    };
    match number.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v * factor),
        _ => bail!("--max-memory {text}: give a positive size, e.g. 16G or 512M"),
    }
}

/// `MemAvailable` of /proc/meminfo (Linux); None elsewhere.
fn available_memory_bytes() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// Human-readable bytes.
pub fn show_bytes(bytes: f64) -> String {
    const UNITS: [&str; 5] = ["B", "kB", "MB", "GB", "TB"];
    let mut v = bytes;
    let mut u = 0;
    while v >= 1000.0 && u + 1 < UNITS.len() {
        v /= 1000.0;
        u += 1;
    }
    if v >= 1000.0 {
        format!("{bytes:.1e} B")
    } else {
        format!("{v:.1} {}", UNITS[u])
    }
}

/// The largest count any one key may give: more than a machine works
/// through in a day.
pub const MAX_COUNT: f64 = 1e5;
/// The most output samples or time steps of one simulation.
pub const MAX_STEPS: f64 = 1e8;

/// An analysis' estimated peak memory and the keys that drive it.
struct Estimate {
    bytes: f64,
    drivers: String,
}

/// Check every analysis of every load case against `limits`.
pub fn preflight(case: &Case, limits: &Limits) -> Result<()> {
    for lc in &case.load_cases {
        for kind in crate::analyses::requested(&lc.spec.analysis) {
            let e = estimate(case, lc, kind)?;
            if e.bytes > limits.max_bytes {
                let limit = if limits.from_user {
                    format!("the --max-memory of {}", show_bytes(limits.max_bytes))
                } else {
                    format!(
                        "the {} this machine has available (raise or set it with --max-memory)",
                        show_bytes(limits.max_bytes)
                    )
                };
                bail!(case.key_error(
                    lc,
                    &format!("analysis.{}", kind.name()),
                    format!(
                        "needs about {} of memory, more than {limit}; it is set by {}",
                        show_bytes(e.bytes),
                        e.drivers
                    )
                ));
            }
        }
    }
    Ok(())
}

/// A count under `key`, refused above [`MAX_COUNT`].
fn count(case: &Case, lc: &LoadCase, key: &str, n: f64) -> Result<f64> {
    if n > MAX_COUNT {
        bail!(case.key_error(
            lc,
            key,
            format!("{n} is more than this key allows ({MAX_COUNT:.0}): no run could finish it")
        ));
    }
    Ok(n)
}

/// Samples of a record `duration_s` long at `step_s`, refused above [`MAX_STEPS`].
fn samples(
    case: &Case,
    lc: &LoadCase,
    key: &str,
    duration_s: f64,
    step_key: &str,
    step_s: f64,
) -> Result<f64> {
    if !(duration_s.is_finite() && duration_s > 0.0) {
        bail!(case.key_error(lc, key, format!("must be a finite number > 0, got {duration_s}")));
    }
    if !(step_s.is_finite() && step_s > 0.0) {
        bail!(case.key_error(lc, step_key, format!("must be a finite number > 0, got {step_s}")));
    }
    let n = duration_s / step_s;
    if n > MAX_STEPS {
        bail!(case.key_error(
            lc,
            key,
            format!(
                "{duration_s} s at {step_key} = {step_s} s is {n:.3e} steps, more than the {MAX_STEPS:.0e} one \
                 simulation may take: shorten the duration or lengthen the step"
            )
        ));
    }
    Ok(n)
}

/// Bytes per output sample of a simulation record (time, positions,
/// velocities, forces, tensions: a generous number of f64 columns, kept
/// in memory and formatted once).
const BYTES_PER_SAMPLE: f64 = 64.0 * 8.0;

fn estimate(case: &Case, lc: &LoadCase, kind: AnalysisKind) -> Result<Estimate> {
    let a = &lc.spec.analysis;
    let components = lc
        .spec
        .environment
        .waves
        .as_ref()
        .map_or(0.0, |w| w.synthesis.components as f64);
    let components = count(case, lc, "environment.waves.synthesis.components", components)?;
    let time_record =
        |key: &str, duration_s: f64, step_key: &str, step_s: f64, fine_step_s: f64| -> Result<Estimate> {
            let n = samples(case, lc, key, duration_s, step_key, step_s)?;
            // The integration steps are not stored, but must be bounded too.
            samples(case, lc, key, duration_s, step_key, fine_step_s.min(step_s))?;
            // A drift-force path over the record: pairs binned on an FFT grid.
            Ok(Estimate {
                bytes: n * BYTES_PER_SAMPLE + 4.0 * n * 16.0 + components * components.min(4096.0) * 8.0,
                drivers: format!("{key} / {step_key} ({n:.3e} samples) and the synthesis components"),
            })
        };
    let small = Estimate {
        bytes: 0.0,
        drivers: String::new(),
    };
    Ok(match kind {
        AnalysisKind::SurgeTime => {
            let s = a.surge_time.as_ref().expect("requested");
            time_record(
                "analysis.surge_time.duration_s",
                s.duration_s,
                "analysis.surge_time.output_step_s",
                s.output_step_s,
                s.time_step_s,
            )?
        }
        AnalysisKind::Decay => {
            let s = a.decay.as_ref().expect("requested");
            time_record(
                "analysis.decay.duration_s",
                s.duration_s,
                "analysis.decay.output_step_s",
                s.output_step_s,
                s.output_step_s,
            )?
        }
        AnalysisKind::Simulate => {
            let s = a.simulate.as_ref().expect("requested");
            let out = s.output_step_s.unwrap_or(1.0);
            time_record(
                "analysis.simulate.duration_s",
                s.duration_s,
                "analysis.simulate.output_step_s",
                out,
                s.time_step_s.unwrap_or(5.0),
            )?
        }
        AnalysisKind::SurgeSpectral => {
            let s = a.surge_spectral.as_ref().expect("requested");
            if !(s.record_duration_s.is_finite() && s.record_duration_s > 0.0) {
                bail!(case.key_error(
                    lc,
                    "analysis.surge_spectral.record_duration_s",
                    format!("must be a finite number > 0, got {}", s.record_duration_s)
                ));
            }
            small
        }
        AnalysisKind::Equilibrium | AnalysisKind::Stability => small,
        AnalysisKind::StabilityMap => {
            let s = a.stability_map.as_ref().expect("requested");
            let mut points = 1.0;
            for (name, axis) in [
                ("hawser_length_m", s.hawser_length_m),
                ("wind_current_angle_deg", s.wind_current_angle_deg),
                ("current_speed_m_s", s.current_speed_m_s),
                ("wind_speed_m_s", s.wind_speed_m_s),
            ] {
                if let Some([_, _, n]) = axis {
                    points *= count(case, lc, &format!("analysis.stability_map.{name}"), n)?;
                }
            }
            count(case, lc, "analysis.stability_map", points)?;
            let scan = s.scan_points.unwrap_or(0) as f64;
            count(case, lc, "analysis.stability_map.scan_points", scan)?;
            Estimate {
                bytes: points * 1024.0,
                drivers: "the axes' counts".into(),
            }
        }
        AnalysisKind::Bem => bem(case, lc)?,
        AnalysisKind::Strip => strip(case, lc)?,
        AnalysisKind::Morison => morison(case, lc)?,
        AnalysisKind::Cummins => {
            // Every integration step is kept (the point accelerations), then decimated.
            let s = a.cummins.as_ref().expect("requested");
            let dt = s
                .time_step_s
                .unwrap_or(moorsim_sim::cummins::post::DEFAULT_TIME_STEP_S);
            let (d, k) = ("analysis.cummins.duration_s", "analysis.cummins.time_step_s");
            time_record(d, s.duration_s, k, dt, dt)?
        }
        AnalysisKind::Mooring => {
            let s = a.mooring.as_ref().expect("requested");
            match s.duration_s {
                Some(d) if d > 0.0 => time_record(
                    "analysis.mooring.duration_s",
                    d,
                    "analysis.mooring.output_step_s",
                    s.output_step_s.unwrap_or(2.0),
                    5.0,
                )?,
                _ => small,
            }
        }
    })
}

/// The panel method: the influence matrices of the largest symmetry block.
fn bem(case: &Case, lc: &LoadCase) -> Result<Estimate> {
    let spec = lc.spec.analysis.bem.as_ref().expect("requested");
    let n_omega = match &spec.omega_rad_s {
        OmegaSpec::List(v) => v.len() as f64,
        OmegaSpec::Range { count: n, .. } => *n as f64,
    };
    count(case, lc, "analysis.bem.omega_rad_s", n_omega)?;
    let headings = spec.headings_deg.as_ref().map_or(1.0, |h| h.len() as f64);
    count(case, lc, "analysis.bem.headings_deg", headings)?;
    let panels = match lc.spec.body.as_ref().and_then(|b| b.mesh.as_ref()) {
        Some(MeshSpec::Generator(g)) => match g.panel_count() {
            Some(n) => n as f64,
            None => bail!(case.key_error(
                lc,
                "body.mesh",
                "the generator's panel counts overflow: give smaller counts"
            )),
        },
        // A mesh file is checked once read (crate::analyses::bem).
        _ => 0.0,
    };
    if panels > MAX_PANELS {
        bail!(case.key_error(
            lc,
            "body.mesh",
            format!("{panels:.3e} panels: more than the {MAX_PANELS:.0e} the panel method can solve on any machine")
        ));
    }
    Ok(Estimate {
        bytes: bem_bytes(panels),
        drivers: format!("the mesh's panel count ({panels:.0} panels, body.mesh)"),
    })
}

/// The most panels of one body: its influence matrices alone would need
/// 4 TB.
pub const MAX_PANELS: f64 = 1e6;

/// Bytes of the dense complex influence matrices for `panels` panels (the
/// source and dipole matrices, the factorisation and the gradient matrices
/// of the near-field drift: at most five N × N complex matrices).
pub fn bem_bytes(panels: f64) -> f64 {
    5.0 * 16.0 * panels * panels
}

/// Strip theory: sections × frequencies × speeds × headings of results.
fn strip(case: &Case, lc: &LoadCase) -> Result<Estimate> {
    let spec = lc.spec.analysis.strip.as_ref().expect("requested");
    let stations = lc
        .spec
        .hull
        .as_ref()
        .and_then(|h| h.wigley.as_ref())
        .map_or(0.0, |w| w.stations as f64);
    let stations = count(case, lc, "hull.wigley.stations", stations)?;
    let omegas = count(case, lc, "analysis.strip.omega_count", spec.omega_count as f64)?;
    let speeds = spec
        .speeds_m_s
        .as_ref()
        .or(spec.froude_numbers.as_ref())
        .map_or(1.0, |v| v.len() as f64);
    let headings = spec.headings_deg.len() as f64;
    let n = stations.max(1.0) * omegas * speeds.max(1.0) * headings.max(1.0);
    count(
        case,
        lc,
        "analysis.strip (stations × omega_count × speeds × headings)",
        n / 100.0,
    )?;
    Ok(Estimate {
        bytes: n * 36.0 * 16.0,
        drivers: "stations × omega_count × speeds × headings".into(),
    })
}

/// Morison members: segments × frequencies, and the time-domain check.
fn morison(case: &Case, lc: &LoadCase) -> Result<Estimate> {
    let mut segments = 0.0;
    if let Some(s) = &lc.spec.structure {
        for (i, m) in s.members.iter().enumerate() {
            let n = m.segments.unwrap_or(1) as f64;
            segments += count(case, lc, &format!("structure.members[{i}].segments"), n)?;
        }
        count(case, lc, "structure.members", s.members.len() as f64)?;
    }
    let spec = lc.spec.analysis.morison.as_ref().expect("requested");
    let omegas = spec
        .omega_rad_s
        .as_ref()
        .map(|v| v.len() as f64)
        .or(spec.omega_count.map(|n| n as f64))
        .unwrap_or(1.0);
    count(case, lc, "analysis.morison.omega_count", omegas)?;
    count(
        case,
        lc,
        "analysis.morison.quadrature_frequencies",
        spec.quadrature_frequencies.unwrap_or(0) as f64,
    )?;
    let mut bytes = count(case, lc, "structure.members (segments in all)", segments)? * omegas * 64.0;
    let mut drivers = "the members' segments × frequencies".to_string();
    if let Some(td) = &spec.time_domain {
        let duration = td.duration_s.unwrap_or(3600.0);
        let step = td.time_step_s.unwrap_or(0.5);
        let n = samples(
            case,
            lc,
            "analysis.morison.time_domain.duration_s",
            duration,
            "analysis.morison.time_domain.time_step_s",
            step,
        )?;
        let comps = count(
            case,
            lc,
            "analysis.morison.time_domain.components",
            td.components.unwrap_or(0) as f64,
        )?;
        bytes += n * BYTES_PER_SAMPLE + segments * comps * 32.0;
        drivers = format!("{drivers}, time_domain.duration_s / time_step_s ({n:.3e} steps)");
    }
    Ok(Estimate { bytes, drivers })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_with_binary_multiples() {
        assert_eq!(parse_bytes("512M").unwrap(), 512.0 * 1024.0 * 1024.0);
        assert_eq!(parse_bytes("16G").unwrap(), 16.0 * 1024f64.powi(3));
        assert_eq!(parse_bytes("2e9").unwrap(), 2e9);
        assert_eq!(parse_bytes("1.5 GiB").unwrap(), 1.5 * 1024f64.powi(3));
        assert!(parse_bytes("lots").is_err() && parse_bytes("-3G").is_err() && parse_bytes("3Q").is_err());
    }

    #[test]
    fn a_4096_panel_mesh_needs_about_a_gigabyte_and_a_half() {
        // Five 4096² complex matrices of 16 bytes: 1.34 GB.
        assert!((bem_bytes(4096.0) - 1.342e9).abs() < 1e7);
    }
}
