//! The issue-5 speed target: a full RAO set (40 frequencies × 13 headings × 2
//! speeds × 21 stations, Frank method) including the section solutions.

use moorsim_strip::hull::{Hull, Layout};
use moorsim_strip::motions::{MassProperties, RollDamping, StripModel, StripSettings};

fn main() {
    divan::main();
}

fn settings(threads: usize) -> StripSettings {
    StripSettings {
        rho_kg_m3: 1025.0,
        g_m_s2: 9.81,
        panels_per_half: 12,
        n_encounter: 40,
        omega_e_min_rad_s: 0.05,
        omega_e_max_rad_s: 3.2,
        threads,
        irregular_frequency_removal: false,
    }
}

fn model(threads: usize, layout: Layout) -> StripModel {
    model_with(settings(threads), layout)
}

fn model_with(settings: StripSettings, layout: Layout) -> StripModel {
    let hull = Hull::wigley(100.0, 10.0, 6.25, 0.2, 1.0, 21, layout).expect("wigley");
    let mass = MassProperties {
        vcg_m: -3.0,
        roll_gyradius_m: 4.0,
        pitch_gyradius_m: None,
        yaw_gyradius_m: None,
    };
    StripModel::new(hull, settings, mass, RollDamping::FractionOfCritical(0.05)).expect("model")
}

fn solve_two_speeds(m: &StripModel) -> usize {
    let omega: Vec<f64> = (0..40).map(|i| 0.2 + 1.4 * i as f64 / 39.0).collect();
    let headings: Vec<f64> = (0..13).map(|i| 15.0 * i as f64).collect();
    let mut n = 0;
    for u in [0.0, 6.26] {
        n += m.solve(u, &omega, &headings).expect("solve").db.omega_rad_s.len();
    }
    n
}

fn full_set(threads: usize, layout: Layout) -> usize {
    solve_two_speeds(&model(threads, layout))
}

/// The section solutions alone (21 stations × 40 encounter frequencies; the
/// Wigley hull's fore–aft symmetric stations are solved once).
#[divan::bench(sample_count = 5)]
fn monohull_sections_only_2_threads() -> usize {
    model(2, Layout::Monohull).tables.per_station.len()
}

/// The strip integration, RAOs and loads alone (two speeds, 40 ω × 13 headings).
#[divan::bench(sample_count = 5)]
fn monohull_strip_part_two_speeds(bencher: divan::Bencher) {
    let m = model(2, Layout::Monohull);
    bencher.bench(|| solve_two_speeds(&m));
}

#[divan::bench(sample_count = 5)]
fn monohull_full_rao_set_2_threads() -> usize {
    full_set(2, Layout::Monohull)
}

#[divan::bench(sample_count = 5)]
fn monohull_full_rao_set_1_thread() -> usize {
    full_set(1, Layout::Monohull)
}

#[divan::bench(sample_count = 3)]
fn catamaran_full_rao_set_2_threads() -> usize {
    full_set(
        2,
        Layout::Catamaran {
            half_separation_m: 15.0,
        },
    )
}

/// The full monohull set with irregular-frequency removal (interior lid).
#[divan::bench(sample_count = 3)]
fn monohull_full_rao_set_2_threads_with_lid() -> usize {
    let s = StripSettings {
        irregular_frequency_removal: true,
        ..settings(2)
    };
    solve_two_speeds(&model_with(s, Layout::Monohull))
}

/// Catamaran cross-deck loads alone (20 ω × 5 headings, 21 stations with 11
/// distinct contours, 24 panels per demihull, 2 threads; the model and the
/// RAOs are built outside the timed part), at zero speed (all headings of a
/// wave frequency share one section solution) and at Fn = 0.1 (one solution
/// per encounter frequency, i.e. per heading).
fn cross_deck(bencher: divan::Bencher, u: f64) {
    let m = model(
        2,
        Layout::Catamaran {
            half_separation_m: 15.0,
        },
    );
    let omega: Vec<f64> = (0..20).map(|i| 0.3 + 1.2 * i as f64 / 19.0).collect();
    let headings = [0.0, 45.0, 90.0, 135.0, 180.0];
    let r = m.solve(u, &omega, &headings).expect("solve");
    bencher.bench(|| m.cross_deck_loads(&r).expect("loads").omega_rad_s.len());
}

#[divan::bench(sample_count = 3)]
fn catamaran_cross_deck_zero_speed(bencher: divan::Bencher) {
    cross_deck(bencher, 0.0)
}

#[divan::bench(sample_count = 3)]
fn catamaran_cross_deck_fn_0_1(bencher: divan::Bencher) {
    cross_deck(bencher, 0.1 * (9.81f64 * 100.0).sqrt())
}
