//! Read a WAMIT output set (the Capytaine-made box of the tests) and build
//! what the slow-drift simulations need from it, with the library alone:
//! `cargo run -p moorsim-hydro --example wamit_inputs`.

use std::path::Path;

use moorsim_hydro::wamit::{WamitOptions, read_wamit};
use moorsim_hydro::{
    AranhaVelocity, BodySymmetry, DriftMode, DriftQtfOptions, Heading, drift_qtf, low_frequency_added_mass,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let prefix = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/capytaine/box");
    let options = WamitOptions {
        symmetry: BodySymmetry::Doubly, // a box: the files do not say it
        ..WamitOptions::default()
    };
    let set = read_wamit(&prefix, &options)?;
    let db = &set.db;
    println!(
        "read {:?}: {} frequencies x {} headings",
        set.files,
        db.omega_rad_s.len(),
        db.headings_deg.len()
    );
    // The simulation's point: here the body origin.
    let point = [0.0; 3];
    let a = low_frequency_added_mass(db, point)?;
    println!(
        "a11 = {:.1} kg, a22 = {:.1} kg, a66 = {:.1} kg m2 ({:?})",
        a.a11_kg, a.a22_kg, a.a66_kg_m2, a.source
    );
    let drift = drift_qtf(db, point, &DriftQtfOptions::default())?;
    println!(
        "drift method `{}` (mirrored by symmetry: {})",
        drift.method, drift.mirrored_by_symmetry
    );
    let w = *db.omega_rad_s.last().expect("frequencies");
    for heading in [180.0, 135.0, 90.0] {
        let p = drift
            .qtf
            .value(DriftMode::Surge, w, Heading::from_degrees(heading));
        let d = drift.aranha_damping(DriftMode::Surge, AranhaVelocity::Surge, heading)?;
        println!(
            "heading {heading:5.1} deg, omega {w:.2} rad/s: surge drift {p:10.2} N/m2, Aranha damping {:10.2} N s/m3",
            d.damping_qtf_n_s_m3(w)
        );
    }
    Ok(())
}
