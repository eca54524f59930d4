//! The wave drift damping tables of a body for its `HydroDb`: one table per
//! slow velocity — surge (`velocity_dof` 0, B₁ = −∂X̄/∂U,
//! [`super::wave_drift_damping_table`]) and sway (`velocity_dof` 1,
//! −∂X̄/∂V, [`super::sway_wave_drift_damping_table`]) — at every frequency
//! and heading of the spec, by the O(τ) low-speed solve about the spec's
//! basis flow (docs/theory/bem.md §7). What the case files'
//! `drift_damping_speed_m_s` and Python's `moorsim.bem.solve` add to a
//! panel-method database.

use moorsim_core::{Error, Result};
use moorsim_hydro::hydro_db::{HydroDb, WaveDriftDampingTable};

use super::low_speed_drift::wave_drift_damping_table;
use super::sway_velocity::sway_wave_drift_damping_table;
use crate::analysis::AnalysisSpec;
use crate::body::BemBody;

/// The tables for the slow velocities `velocity_dofs` (0 surge, 1 sway; each
/// once, in the order given) with the speed step `speed_m_s` > 0 of the
/// central difference (small against the drift curve's bends: the encounter
/// frequency moves by ∓kU; docs/theory/bem.md §6); `progress(done, total)`
/// over all frequencies of all tables.
pub fn wave_drift_damping_tables(
    body: &BemBody,
    spec: &AnalysisSpec,
    speed_m_s: f64,
    velocity_dofs: &[usize],
    mut progress: impl FnMut(usize, usize),
) -> Result<Vec<WaveDriftDampingTable>> {
    if velocity_dofs.is_empty() {
        return Err(Error::invalid(
            "velocity_dofs",
            "is empty: give 0 (surge) and/or 1 (sway)",
        ));
    }
    for (i, &d) in velocity_dofs.iter().enumerate() {
        if d > 1 {
            return Err(Error::invalid(
                "velocity_dofs",
                format!("{d} is not a slow velocity the low-speed solve gives: 0 (surge) or 1 (sway)"),
            ));
        }
        if velocity_dofs[..i].contains(&d) {
            return Err(Error::invalid("velocity_dofs", format!("{d} is given twice")));
        }
    }
    let nw = spec.omega_rad_s.len();
    let total = nw * velocity_dofs.len();
    let mut tables = Vec::with_capacity(velocity_dofs.len());
    for (t, &dof) in velocity_dofs.iter().enumerate() {
        let step = |i: usize, _: usize| progress(t * nw + i, total);
        tables.push(if dof == 0 {
            wave_drift_damping_table(body, spec, speed_m_s, step)?
        } else {
            sway_wave_drift_damping_table(body, spec, speed_m_s, step)?
        });
    }
    Ok(tables)
}

/// [`wave_drift_damping_tables`] appended to `db` (the database of the same
/// body, frequencies and headings, e.g. from [`crate::analysis::run`]).
pub fn add_wave_drift_damping(
    db: &mut HydroDb,
    body: &BemBody,
    spec: &AnalysisSpec,
    speed_m_s: f64,
    velocity_dofs: &[usize],
    progress: impl FnMut(usize, usize),
) -> Result<()> {
    if db.omega_rad_s != spec.omega_rad_s || db.headings_deg != spec.headings_deg {
        return Err(Error::invalid(
            "HydroDb",
            "its frequencies and headings are not the spec's: add the wave drift damping to the database of the same analysis",
        ));
    }
    let tables = wave_drift_damping_tables(body, spec, speed_m_s, velocity_dofs, progress)?;
    db.wave_drift_damping.extend(tables);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forward_speed::test_bodies::{floating_hemisphere_spec, quarter_hemisphere};

    #[test]
    fn bad_velocity_dofs_and_a_foreign_database_are_refused_before_any_solve() {
        let body = quarter_hemisphere(8, 3, false);
        let mut spec = floating_hemisphere_spec(crate::SolverSettings::default(), false, true);
        spec.omega_rad_s = vec![3.0];
        for (dofs, says) in [
            (&[][..], "is empty"),
            (&[2][..], "0 (surge) or 1 (sway)"),
            (&[0, 0][..], "given twice"),
        ] {
            let e = wave_drift_damping_tables(&body, &spec, 0.05, dofs, |_, _| ()).unwrap_err();
            assert!(e.to_string().contains(says), "{dofs:?}: {e}");
        }
        let mut db = HydroDb::new("other", "test", vec![2.0], vec![180.0]);
        let e = add_wave_drift_damping(&mut db, &body, &spec, 0.05, &[0], |_, _| ()).unwrap_err();
        assert!(e.to_string().contains("frequencies and headings"), "{e}");
    }
}
