//! The bodies of the forward-speed unit tests (the integration tests' own
//! live in tests/forward_speed.rs, which unit tests cannot reach): the
//! floating hemisphere R = 1 m as a quarter with both symmetry planes, its
//! mass, hydrostatics and soft horizontal springs.

use moorsim_core::{Water, WaterDepth};

use crate::BemBody;
use crate::analysis::AnalysisSpec;
use crate::solver::SolverSettings;

/// The hemisphere R = 1 m, `n_theta` × `n_phi` per half, as a quarter, with
/// the default lid when `lid`.
pub(crate) fn quarter_hemisphere(n_theta: usize, n_phi: usize, lid: bool) -> BemBody {
    let half = moorsim_mesh::generators::hemisphere(1.0, n_theta, n_phi, true).expect("mesh");
    let quarter = half
        .symmetric_part(moorsim_mesh::Symmetry {
            yz_plane: true,
            ..half.symmetry
        })
        .expect("quarter");
    let lid = lid
        .then(|| crate::lid::default_lid(&quarter, crate::lid::default_panel_size_m(&quarter)).expect("lid"));
    BemBody::new(&quarter, lid.as_ref()).expect("body")
}

/// The floating hemisphere's spec (tests/forward_speed.rs): mass ρ·2π/3,
/// radii of gyration² 0.4, heave and roll/pitch hydrostatics of the
/// waterplane, soft horizontal springs (1e3), deep water, head seas, no
/// frequencies, with `settings` and the drift methods asked.
pub(crate) fn floating_hemisphere_spec(settings: SolverSettings, far: bool, near: bool) -> AnalysisSpec {
    let (rho, g, pi) = (1025.0, 9.81, std::f64::consts::PI);
    let mass = rho * 2.0 / 3.0 * pi;
    let (mut m, mut c, mut k) = ([[0.0; 6]; 6], [[0.0; 6]; 6], [[0.0; 6]; 6]);
    for i in 0..6 {
        m[i][i] = if i < 3 { mass } else { 0.4 * mass };
    }
    c[2][2] = rho * g * pi;
    c[3][3] = rho * g * pi / 4.0;
    c[4][4] = c[3][3];
    for i in [0, 1, 5] {
        k[i][i] = 1.0e3;
    }
    AnalysisSpec {
        water: Water {
            depth: WaterDepth::Infinite,
            rho_kg_m3: rho,
            g_m_s2: g,
        },
        omega_rad_s: vec![],
        headings_deg: vec![180.0],
        mass_matrix: m,
        hydrostatic_stiffness: c,
        external_damping: [[0.0; 6]; 6],
        external_stiffness: k,
        cog_m: [0.0; 3],
        far_field_drift: far,
        near_field_drift: near,
        limits: false,
        settings,
    }
}

/// The thesis tanker of tests/forward_speed.rs (`tanker_case`): the loaded
/// body plan (examples/data/wichers-tanker-offsets.csv, 310 m, T = 18.9 m),
/// `along` × `girth` panels per half, free with the Table 4.1 surge spring
/// (13.6 tf/m) and soft sway/yaw springs, deep water, head seas, both drift
/// methods, the settings given; with a lid `[panel size m, gap m]` at the
/// default depth when given (and `settings.low_speed_lid` set; the default
/// lid is [310 m / `along`, half of that]).
pub(crate) fn thesis_tanker(
    along: usize,
    girth: usize,
    lid: Option<[f64; 2]>,
    mut settings: SolverSettings,
) -> (BemBody, AnalysisSpec) {
    let csv = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/data/wichers-tanker-offsets.csv"
    ))
    .expect("body plan");
    let table = moorsim_mesh::OffsetTable::from_csv(&csv, "tanker").expect("offsets");
    let half = moorsim_mesh::generators::offsets_hull(&table, along, girth, true).expect("mesh");
    let lid_mesh = lid.map(|[size, gap]| {
        let z = -crate::lid::default_depth_m(&half).expect("depth");
        half.waterplane_lid_with_gap(size, z, gap).expect("lid")
    });
    settings.low_speed_lid = lid.is_some();
    let body = BemBody::new(&half, lid_mesh.as_ref()).expect("body");
    let (rho, g) = (1025.0, 9.81);
    let hs = moorsim_mesh::Hydrostatics::compute(&half, rho, g, [0.0; 3], None).expect("hydrostatics");
    let cog = [hs.centre_of_buoyancy_m[0], 0.0, 13.32 - 18.9];
    let props =
        moorsim_mesh::MassProperties::from_radii_of_gyration(hs.displaced_mass_kg, cog, [14.77, 77.47, 79.3])
            .expect("mass");
    let with_mass =
        moorsim_mesh::Hydrostatics::compute(&half, rho, g, [0.0; 3], Some(&props)).expect("hydrostatics");
    let mut spec = floating_hemisphere_spec(settings, true, true);
    spec.mass_matrix = props.mass_matrix([0.0; 3]);
    spec.hydrostatic_stiffness = with_mass.stiffness;
    spec.external_stiffness = [[0.0; 6]; 6];
    let spring = 13.6 * 9806.65;
    spec.external_stiffness[0][0] = spring;
    spec.external_stiffness[1][1] = spring;
    spec.external_stiffness[5][5] = spring * 50.0f64.powi(2);
    spec.cog_m = cog;
    (body, spec)
}

/// A study's comma list of numbers from the environment variable `name`, or
/// `default` (e.g. "36,8").
pub(crate) fn env_list(name: &str, default: &str) -> Vec<f64> {
    std::env::var(name)
        .unwrap_or_else(|_| default.to_string())
        .split(',')
        .map(|v| v.trim().parse().expect("number"))
        .collect()
}
