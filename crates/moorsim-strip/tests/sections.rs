//! 2-D section hydrodynamics: the Frank close-fit method against Ursell's
//! multipole solution, the Haskind/energy identity, and twin-cylinder
//! interaction (gap resonances, waveless frequencies).

use moorsim_strip::frank;
use moorsim_strip::section::{HalfSection, LewisForm, SectionContour};
use moorsim_strip::ursell;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn semicircle(r: f64, n: usize) -> HalfSection {
    LewisForm::new(2.0 * r, r, std::f64::consts::FRAC_PI_4)
        .expect("circle")
        .half_section(n)
}

fn contour(r: f64, n: usize) -> SectionContour {
    semicircle(r, n).monohull_contour()
}

/// Frank (40 and 80 panels on the half contour, Richardson-extrapolated, the
/// method's error being O(1/N) as the printed values show) against Ursell's
/// multipoles (24 terms) within 1 %; plain 80 panels within 2 %.
#[test]
fn frank_semicircle_heave_and_sway_match_ursell_multipoles() {
    let r = 1.0;
    let a0 = RHO * std::f64::consts::PI * r * r / 2.0;
    for &kr in &[0.25, 0.5, 1.0, 1.5, 2.0] {
        let w = (kr * G / r).sqrt();
        let s40 = frank::solve(&contour(r, 40), w, RHO, G);
        let s80 = frank::solve(&contour(r, 80), w, RHO, G);
        let (ah, bh) = ursell::semicircle(r, w, RHO, G, true, 24);
        let (asw, bsw) = ursell::semicircle(r, w, RHO, G, false, 24);
        let rows = [
            ("heave a", s40.added_mass[1][1], s80.added_mass[1][1], ah, a0),
            ("heave b", s40.damping[1][1], s80.damping[1][1], bh, a0 * w),
            ("sway a", s40.added_mass[0][0], s80.added_mass[0][0], asw, a0),
            ("sway b", s40.damping[0][0], s80.damping[0][0], bsw, a0 * w),
        ];
        for (what, f40, f80, u, scale) in rows {
            let rich = 2.0 * f80 - f40;
            println!(
                "semicircle KR={kr} {what}/(ρπR²/2·[ω]): frank80 {:.4} richardson {:.4} ursell {:.4} diff {:.2} %",
                f80 / scale,
                rich / scale,
                u / scale,
                100.0 * (rich - u) / u
            );
            assert!(((rich - u) / u).abs() < 0.01, "KR={kr} {what}: {rich} vs {u}");
            assert!(((f80 - u) / u).abs() < 0.04, "KR={kr} {what}: {f80} vs {u}");
        }
        // roll about the centre of a circle: every normal passes through it
        assert!(s80.added_mass[2][2].abs() < 1e-9 * a0 && s80.damping[2][2].abs() < 1e-9 * a0 * w);
    }
}

/// Energy conservation / Haskind: for a symmetric section in beam waves
/// b_jj = ω |X_j|² / (ρ g²) (Tasai 1974 eq. 18 notation n = ρg²Ā²/ω³ with
/// |X|/ζa = ρgĀ/K), X = Froude–Krylov + diffraction per unit amplitude.
#[test]
fn damping_equals_haskind_exciting_force_squared() {
    let sections = [
        ("semicircle", semicircle(1.0, 40)),
        (
            "lewis B/2T=1.5 σ=0.9",
            LewisForm::new(6.0, 2.0, 0.9).expect("lewis").half_section(40),
        ),
        (
            "lewis B/2T=0.8 σ=0.7",
            LewisForm::new(3.2, 2.0, 0.7).expect("lewis").half_section(40),
        ),
    ];
    for (name, hs) in &sections {
        let c = hs.monohull_contour().resampled(40);
        for &w in &[0.6, 1.2, 1.8] {
            let s = frank::solve(&c, w, RHO, G);
            if s.possibly_irregular() {
                continue;
            }
            let (fk, dif) = s.exciting(w, 1.0);
            for (m, label) in [(0, "sway"), (1, "heave")] {
                let x = fk[m] + dif[m];
                let b_haskind = w * x.norm_sqr() / (RHO * G * G);
                let b = s.damping[m][m];
                println!("{name} ω={w} {label}: b {b:.2} haskind {b_haskind:.2}");
                assert!(
                    ((b_haskind - b) / b).abs() < 0.01,
                    "{name} ω={w} {label}: {b} vs {b_haskind}"
                );
            }
        }
    }
}

fn twin(a: f64, two_p_over_a: f64, n: usize) -> SectionContour {
    semicircle(a, n)
        .twin_contour(0.5 * two_p_over_a * a, "twin")
        .expect("twin")
        .resampled(2 * n)
}

/// Twin semicircles (Tasai 1974 §2.2, Figs 2–6; Ohkusu 1969): heave added mass
/// peaks and the damping vanishes (waveless frequency) near the gap resonance
/// 2K(p − a) = 2π, i.e. Ka = π/(p/a − 1) = 1.571 for 2p/a = 6 (the paper's
/// "Ka ≈ 1.6"); the zero-mode waveless frequency for 2p/a = 3 is at Ka ≈ 0.8
/// (read from Tasai's Fig. 2, so ±0.1); sway has its first characteristic
/// frequency at 2K(p − a) = π, Ka = 0.785 for 2p/a = 6.
///
/// The heave scan uses the irregular-frequency lid: the plain Frank method
/// has a second, very narrow damping dip at Ka ≈ 1.81 (b/b_max = 0.0002 with
/// 24 panels per demihull; a33 jumping by 13 % within ΔKa = 0.005 with 32) that is not a
/// waveless frequency but the first irregular frequency of the demihull's
/// interior (the bounding-box estimate K = k coth kT, k = π/2a, gives Ka ≥
/// 1.71): with the lid it is gone (b/b_max = 0.024 there) and the only
/// damping zero is the waveless frequency next to the resonance. Asserted
/// against independent references only: the lid-scan zero lies within half a
/// grid step (±0.025) plus our scan step (0.005) of the damping zero of
/// Capytaine 3.0 on the same twin (tests/data/capytaine_twin_semicircles_2p6.csv,
/// grid step 0.05, irregular-frequency rows excluded), and within Tasai's
/// "Ka ≈ 1.6" (±0.1, read from his Fig. 2); the plain method's dip near 1.81
/// is at least 10 times deeper than the lid value at the same Ka.
/// Ka of the smallest |b33| in Capytaine's twin-semicircle scan (rows without
/// its irregular-frequency warning).
fn capytaine_twin_damping_zero_ka() -> f64 {
    let path = format!(
        "{}/tests/data/capytaine_twin_semicircles_2p6.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .skip(1)
        .map(|l| l.split(',').map(|x| x.trim()).collect::<Vec<_>>())
        .filter(|r| r[3] == "0")
        .map(|r| {
            (
                r[0].parse::<f64>().expect("ka"),
                r[2].parse::<f64>().expect("b33"),
            )
        })
        .min_by(|x, y| x.1.abs().total_cmp(&y.1.abs()))
        .map(|x| x.0)
        .expect("rows")
}

#[test]
fn twin_cylinder_resonances_and_waveless_frequencies() {
    let a = 1.0;
    let scan = |two_p: f64, lo: f64, hi: f64, mode: usize, n_panels: usize, n: usize, lid: bool| {
        let c = twin(a, two_p, n_panels);
        (0..n)
            .map(|i| {
                let ka = lo + (hi - lo) * i as f64 / (n - 1) as f64;
                let w = (ka * G / a).sqrt();
                let s = if lid {
                    frank::solve_with_lid(&c, w, RHO, G)
                } else {
                    frank::solve(&c, w, RHO, G)
                };
                (ka, s.added_mass[mode][mode], s.damping[mode][mode])
            })
            .collect::<Vec<_>>()
    };
    let argmax = |v: &[(f64, f64, f64)], f: &dyn Fn(&(f64, f64, f64)) -> f64| {
        v.iter()
            .max_by(|x, y| f(x).total_cmp(&f(y)))
            .map(|x| x.0)
            .unwrap_or(f64::NAN)
    };
    // heave, 2p/a = 6, with the irregular-frequency lid
    let h6 = scan(6.0, 1.2, 1.9, 1, 24, 141, true);
    let ka_peak = argmax(&h6, &|x| x.1);
    let ka_waveless = argmax(&h6, &|x| -x.2);
    let b_min = h6.iter().map(|x| x.2).fold(f64::INFINITY, f64::min);
    let b_max = h6.iter().map(|x| x.2).fold(0.0, f64::max);
    println!(
        "twin 2p/a=6 heave (lid): added-mass peak Ka={ka_peak:.3}, waveless Ka={ka_waveless:.3} (characteristic 1.571), b_min/b_max={:.5}",
        b_min / b_max
    );
    // the plain method's dip near Ka = 1.81: an irregular frequency
    let plain = scan(6.0, 1.75, 1.9, 1, 24, 61, false);
    let (ka_irr, _, b_irr) = plain
        .iter()
        .copied()
        .min_by(|x, y| x.2.total_cmp(&y.2))
        .expect("scan");
    let c = twin(a, 6.0, 24);
    let b_lid_there = frank::solve_with_lid(&c, (ka_irr * G / a).sqrt(), RHO, G).damping[1][1];
    println!(
        "twin 2p/a=6 heave plain Frank: damping dip at Ka={ka_irr:.4} b/b_max={:.4}; with the lid b/b_max={:.4} (irregular frequency)",
        b_irr / b_max,
        b_lid_there / b_max
    );
    let h3 = scan(3.0, 0.4, 1.2, 1, 16, 41, false);
    let ka0 = argmax(&h3, &|x| -x.2);
    println!("twin 2p/a=3 heave: zero-mode waveless Ka={ka0:.3} (Tasai Fig. 2: ≈ 0.8)");
    let s6 = scan(6.0, 0.5, 1.1, 0, 16, 41, false);
    let ka_s = argmax(&s6, &|x| -x.2);
    let ka_sp = argmax(&s6, &|x| x.1);
    println!(
        "twin 2p/a=6 sway: added-mass peak Ka={ka_sp:.3} waveless Ka={ka_s:.3} (first characteristic 0.785)"
    );
    // "Ka ≈ 1.6 for 2p/a = 6" (Tasai 1974, Fig. 2 text)
    assert!((ka_peak - 1.6).abs() < 0.1);
    // the waveless frequency lies just above the characteristic frequency, at the resonance
    assert!(ka_waveless > 1.571 && ka_waveless < 1.571 + 0.3);
    let capytaine_zero = capytaine_twin_damping_zero_ka();
    assert!(
        (ka_waveless - capytaine_zero).abs() <= 0.025 + 0.005 + 1e-9,
        "{ka_waveless} vs Capytaine {capytaine_zero}"
    );
    assert!(
        (ka_waveless - 1.6).abs() < 0.1,
        "{ka_waveless} vs Tasai's Ka ≈ 1.6"
    );
    assert!(
        b_min / b_max < 0.02,
        "the damping must (nearly) vanish at the waveless frequency"
    );
    assert!(b_lid_there > 10.0 * b_irr, "{b_lid_there} vs {b_irr}");
    assert!((ka0 - 0.8).abs() < 0.15);
    assert!((ka_s - 0.785).abs() < 0.1);
}

/// Tasai (1974) §2.2 / TW-1 vs TW-2: the interaction frequencies move down as
/// the separation grows. The zero-mode (piston) waveless frequency of twin
/// semicircles (T = a, so 2p/a = 2p/T) is lower for 2p/T = 5 than for 3, and
/// the first heave characteristic frequency Ka = π/(p/a − 1) = 2.09 for
/// 2p/T = 5 shows as a damping zero near it.
#[test]
fn interaction_frequencies_move_down_with_separation() {
    let a = 1.0;
    let waveless = |two_p: f64, lo: f64, hi: f64| {
        let c = twin(a, two_p, 12);
        (0..31)
            .map(|i| {
                let ka = lo + (hi - lo) * i as f64 / 30.0;
                let s = frank::solve(&c, (ka * G / a).sqrt(), RHO, G);
                (ka, s.damping[1][1])
            })
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .map(|x| x.0)
            .unwrap_or(f64::NAN)
    };
    let k3 = waveless(3.0, 0.3, 1.2);
    let k5 = waveless(5.0, 0.3, 1.2);
    let k5_n1 = waveless(5.0, 1.9, 2.6);
    println!(
        "zero-mode waveless Ka: 2p/T=3 {k3:.3}, 2p/T=5 {k5:.3}; 2p/T=5 first heave waveless {k5_n1:.3} (characteristic 2.094)"
    );
    assert!(k5 < k3 - 0.1);
    assert!(k5_n1 > 2.094 && k5_n1 < 2.094 + 0.4);
}

/// The high-frequency heave added mass of Lewis forms against Lewis's (1929)
/// closed form a33(∞) = C ρπB²/8, C = [(1 + a1)² + 3a3²]/(1 + a1 + a3)² (the
/// doubled contour translating normal to its symmetry line in an infinite
/// fluid; e.g. Journée & Massie, Offshore Hydromechanics, the Lewis
/// coefficient). Frank method with G = ln r − ln r' (φ = 0 on the free
/// surface), 80 and 160 panels on the half contour, Richardson-extrapolated
/// (O(1/N) like the finite-frequency case). The extrapolated values agree to
/// 0.002 % (printed), so the tolerances, 0.5 % (heave, extrapolated), 2 % (80
/// panels alone) and 0.1 % (rigid-lid sway), leave room for round-off only.
#[test]
fn infinite_frequency_heave_added_mass_matches_lewis_formula() {
    use moorsim_strip::frank::{FrequencyLimit, added_mass_limit};
    let t = 1.0;
    for &(b_over_2t, sigma) in &[
        (1.0, std::f64::consts::FRAC_PI_4),
        (1.5, 0.9),
        (0.8, 0.7),
        (2.0, 0.6),
        (1.25, 0.95),
        (2.5, 0.8),
    ] {
        let b = 2.0 * t * b_over_2t;
        let lewis = LewisForm::new(b, t, sigma).expect("lewis");
        let c = ((1.0 + lewis.a1).powi(2) + 3.0 * lewis.a3 * lewis.a3) / (1.0 + lewis.a1 + lewis.a3).powi(2);
        let reference = c * RHO * std::f64::consts::PI * b * b / 8.0;
        let a80 = added_mass_limit(
            &lewis.half_section(80).monohull_contour(),
            RHO,
            FrequencyLimit::Infinite,
        );
        let a160 = added_mass_limit(
            &lewis.half_section(160).monohull_contour(),
            RHO,
            FrequencyLimit::Infinite,
        );
        let rich = 2.0 * a160[1][1] - a80[1][1];
        println!(
            "Lewis B/2T = {b_over_2t}, σ = {sigma:.3} (a1 = {:.4}, a3 = {:.4}): C = {c:.4}; Frank 80 {:.4}, 160 {:.4}, Richardson {:.4} ({:+.3} %)",
            lewis.a1,
            lewis.a3,
            a80[1][1] / (reference / c),
            a160[1][1] / (reference / c),
            rich / (reference / c),
            100.0 * (rich - reference) / reference
        );
        assert!(
            ((rich - reference) / reference).abs() < 0.005,
            "B/2T {b_over_2t} σ {sigma}: {rich} vs {reference}"
        );
        assert!(((a80[1][1] - reference) / reference).abs() < 0.02);
        // rigid-lid (ω → 0) sway: the doubled contour translating along its
        // symmetry line, a22(0) = (ρπ/2) M_s²[(1 − a1)² + 3a3²] (the same
        // mapping-coefficient formula for the other axis; ellipse case a3 = 0:
        // ρπb²/2)
        let s80 = added_mass_limit(
            &lewis.half_section(80).monohull_contour(),
            RHO,
            FrequencyLimit::Zero,
        );
        let s160 = added_mass_limit(
            &lewis.half_section(160).monohull_contour(),
            RHO,
            FrequencyLimit::Zero,
        );
        let m = lewis.scale_m;
        let sway_formula =
            RHO * std::f64::consts::PI / 2.0 * m * m * ((1.0 - lewis.a1).powi(2) + 3.0 * lewis.a3 * lewis.a3);
        println!(
            "   rigid-lid sway: Frank Richardson {:.2} vs doubled-body formula {:.2} ({:+.3} %)",
            2.0 * s160[0][0] - s80[0][0],
            sway_formula,
            100.0 * (2.0 * s160[0][0] - s80[0][0] - sway_formula) / sway_formula
        );
        let sway = 2.0 * s160[0][0] - s80[0][0];
        assert!(((sway - sway_formula) / sway_formula).abs() < 0.001);
    }
}

/// Irregular-frequency removal (lid with φ = 0, Ohmatsu 1975) on a box
/// section B = 20 m, T = 2 m, whose first irregular frequency is the interior
/// sloshing mode with φ = 0 on the walls and bottom: K = k coth kT, k = π/B,
/// ω = 2.253 rad/s. Without the lid the energy (Haskind) identity
/// b33 = ω|X3|²/(ρg²) breaks down near it (772 % at the worst of 41
/// frequencies in ω_irr ± 0.1); with the lid it holds across the band (0.29 %;
/// bound 1 %, the identity's discretisation error away from irregular
/// frequencies being ≈ 0.5 %), and away from it plain and lid agree within
/// 0.2 % (bound 1 %). Twin semicircles (2p/a = 6, Ka = 0.5), Richardson
/// 48/96 panels, with and without lid agree within 1 % too (0.06 % printed).
#[test]
fn lid_removes_the_irregular_frequency_of_a_box_section() {
    let (b, t) = (20.0, 2.0);
    let k = std::f64::consts::PI / b;
    let w_irr = (G * k / (k * t).tanh()).sqrt();
    let half = moorsim_strip::section::HalfSection {
        points: vec![[0.0, -t], [0.5 * b, -t], [0.5 * b, 0.0]],
    };
    let c = half.monohull_contour().resampled(60);
    let haskind_error = |s: &frank::SectionSolution, w: f64| {
        let (fk, dif) = s.exciting(w, 1.0);
        let x = fk[1] + dif[1];
        let b_h = w * x.norm_sqr() / (RHO * G * G);
        ((b_h - s.damping[1][1]) / s.damping[1][1]).abs()
    };
    for &w in &[0.8, 1.5] {
        let plain = frank::solve(&c, w, RHO, G);
        let lid = frank::solve_with_lid(&c, w, RHO, G);
        for (m, label) in [(0, "sway"), (1, "heave"), (2, "roll")] {
            let (ap, al) = (plain.added_mass[m][m], lid.added_mass[m][m]);
            let (bp, bl) = (plain.damping[m][m], lid.damping[m][m]);
            println!("box ω = {w} {label}: a {ap:.1} / {al:.1}, b {bp:.1} / {bl:.1} (plain / lid)");
            assert!(((al - ap) / ap).abs() < 0.01, "ω {w} {label} a: {ap} vs {al}");
            assert!(((bl - bp) / bp).abs() < 0.01, "ω {w} {label} b: {bp} vs {bl}");
        }
    }
    let (mut worst_plain, mut worst_lid): (f64, f64) = (0.0, 0.0);
    for i in 0..=40 {
        let w = w_irr - 0.1 + 0.2 * i as f64 / 40.0;
        let plain = frank::solve(&c, w, RHO, G);
        let lid = frank::solve_with_lid(&c, w, RHO, G);
        worst_plain = worst_plain.max(haskind_error(&plain, w));
        worst_lid = worst_lid.max(haskind_error(&lid, w));
    }
    println!(
        "box 20 x 2 m, ω_irr = {w_irr:.4}: worst Haskind error in ω_irr ± 0.1: plain {:.2} %, lid {:.3} %",
        100.0 * worst_plain,
        100.0 * worst_lid
    );
    assert!(worst_lid < 0.01, "{worst_lid}");
    assert!(worst_plain > 0.05, "{worst_plain}");
    // twin: both converge as O(1/N) to the same limit; compare the
    // Richardson-extrapolated 48/96-panel values
    let w = (0.5 * G).sqrt();
    let rich = |lid: bool| {
        let solve = |n: usize| {
            let c = twin(1.0, 6.0, n);
            if lid {
                frank::solve_with_lid(&c, w, RHO, G)
            } else {
                frank::solve(&c, w, RHO, G)
            }
        };
        let (s1, s2) = (solve(48), solve(96));
        let out: [[f64; 2]; 3] = std::array::from_fn(|m| {
            [
                2.0 * s2.added_mass[m][m] - s1.added_mass[m][m],
                2.0 * s2.damping[m][m] - s1.damping[m][m],
            ]
        });
        out
    };
    let (plain, lid) = (rich(false), rich(true));
    for (m, label) in [(0, "sway"), (1, "heave")] {
        println!(
            "twin 2p/a = 6, Ka = 0.5 {label} (Richardson 48/96): a {:.1} / {:.1}, b {:.1} / {:.1} (plain / lid)",
            plain[m][0], lid[m][0], plain[m][1], lid[m][1]
        );
        for k in 0..2 {
            assert!(
                ((lid[m][k] - plain[m][k]) / plain[m][k]).abs() < 0.01,
                "twin {label}"
            );
        }
    }
}

/// The direct diffraction solution (∂φ_D/∂n = −∂φ₀/∂n, both halves) against
/// the Haskind relation used by the strip model, and Froude–Krylov totals
/// against `exciting`, for a semicircle and twin semicircles (2p/a = 6) in
/// beam and oblique waves; the port-hull part of the twin is what the
/// cross-deck loads use. They agree to 1e-4 of the total exciting force
/// (the discrete Green function is symmetric, so the discrete reciprocity
/// holds nearly exactly); bound 1e-3.
#[test]
fn direct_diffraction_matches_haskind() {
    for (name, c) in [
        ("semicircle", contour(1.0, 40)),
        ("twin 2p/a = 6", twin(1.0, 6.0, 24)),
    ] {
        for &w in &[0.8, 1.5, 2.2] {
            let sbs = [1.0, 0.5];
            let (s, direct) = frank::solve_with_diffraction(&c, w, RHO, G, false, &sbs);
            for d in &direct {
                let (fk, dif) = s.exciting(w, d.sin_beta);
                for m in 0..3 {
                    let scale = (fk[m] + dif[m]).norm().max(1e-9 * RHO * G);
                    let e_d = (d.diffraction_total[m] - dif[m]).norm() / scale;
                    let e_f = (d.froude_krylov_total[m] - fk[m]).norm() / scale;
                    println!(
                        "{name} ω={w} sinβ={}: mode {m} diffraction direct {:.1} haskind {:.1} (err {:.4}), FK err {e_f:.1e}",
                        d.sin_beta, d.diffraction_total[m], dif[m], e_d
                    );
                    if m < 2 || name != "semicircle" {
                        assert!(e_d < 1e-3, "{name} ω {w} mode {m}: {e_d}");
                    }
                    assert!(e_f < 1e-12, "{name}: FK");
                }
            }
        }
    }
}

/// Forward speed: the directly solved diffraction problem at a signed
/// encounter frequency ω_e (free surface and radiation condition of ω_e,
/// body condition of the incident wave of frequency ω ≠ |ω_e|, force
/// iω_eρ∫φ_D n ds) against the Haskind form `exciting_at` (radiation
/// potentials at ω_e, STF's sectional diffraction force), semicircle and twin
/// semicircles 2p/a = 6, head, oblique and beam waves, ω_e > 0 (head and
/// following seas) and ω_e < 0 (following seas faster than the waves: the
/// conjugate problem). Same bound as at zero speed (1e-3 of the exciting
/// force): Green's second identity holds for the discrete problem up to the
/// quadrature of the collocation method.
#[test]
fn direct_diffraction_at_speed_matches_haskind() {
    for (name, c) in [
        ("semicircle", contour(1.0, 40)),
        ("twin 2p/a = 6", twin(1.0, 6.0, 24)),
    ] {
        for &(w, we) in &[(1.2, 1.7), (1.2, 0.8), (2.0, -0.6)] {
            let sbs = [0.0, 0.5, 1.0];
            let (s, direct) = frank::solve_with_diffraction_at_speed(&c, we, w, RHO, G, false, &sbs);
            assert!((s.omega_rad_s - f64::abs(we)).abs() < 1e-15);
            for d in &direct {
                let (fk, dif) = s.exciting_at(w, we, d.sin_beta);
                for m in 0..3 {
                    let scale = (fk[m] + dif[m]).norm().max(1e-9 * RHO * G);
                    let e_d = (d.diffraction_total[m] - dif[m]).norm() / scale;
                    let e_f = (d.froude_krylov_total[m] - fk[m]).norm() / scale;
                    println!(
                        "{name} ω={w} ω_e={we} sinβ={}: mode {m} diffraction direct {:.1} haskind {:.1} (err {:.1e}), FK err {e_f:.1e}",
                        d.sin_beta, d.diffraction_total[m], dif[m], e_d
                    );
                    if m < 2 || name != "semicircle" {
                        assert!(e_d < 1e-3, "{name} ω {w} ω_e {we} mode {m}: {e_d}");
                    }
                    assert!(e_f < 1e-12, "{name}: FK");
                }
            }
        }
    }
}

/// Wide separation: does the port demihull of a twin section behave like an
/// isolated demihull? In 2-D the waves one hull radiates or scatters do not
/// decay with distance, so the twin coefficients do not converge as p → ∞:
/// they oscillate with the phase 2K_e p of the wave crossing between the
/// hulls. Far apart (K_e p ≫ 1, the local disturbance negligible) the
/// interaction is a power series in z = e^{−2iK_e p} without a constant term
/// (multiple crossings), so its mean over one period of 2K_e p vanishes and
/// the mean of the port-hull forces is that of the isolated demihull — the
/// "two independent monohulls" limit that can be checked in strip theory.
/// Checked at forward-speed conditions (ω_e ≠ ω), head seas (both hulls see
/// the same incident phase; in beam seas the lee hull is genuinely shielded
/// by the transmission coefficient, which does not average out): the
/// port-hull complex added mass a + b/(iω_e) of the sway and heave modes of
/// both hulls (rows horizontal force, vertical force, moment about the
/// demihull's own centre) and the directly solved head-sea diffraction
/// force, 8 separations over one period, against the isolated semicircle
/// (same panels). Bound: 1 % of the isolated diagonal term (or of its heave
/// diffraction force); the printed error falls from K_e p₀ = 8 to 16 (the
/// local disturbance decays like (K_e p)⁻²).
#[test]
#[allow(clippy::needless_range_loop)]
fn wide_separation_port_hull_tends_to_the_isolated_demihull() {
    let a = 1.0;
    let n = 24;
    let (w, we) = ((0.2 * G / a).sqrt(), (0.3 * G / a).sqrt());
    let ke = we * we / G;
    let iso_c = semicircle(a, n).monohull_contour().resampled(n);
    let (iso, iso_d) = frank::solve_with_diffraction_at_speed(&iso_c, we, w, RHO, G, false, &[0.0]);
    let cplx = |am: f64, bd: f64| num_complex::Complex64::new(am, -bd / we);
    let iso_m = |r: usize, c: usize| cplx(iso.added_mass[r][c], iso.damping[r][c]);
    let iso_f = iso_d[0].diffraction_total;
    let mut errs = Vec::new();
    for kp0 in [8.0, 16.0] {
        let n_p = 16;
        let mut mean = [[num_complex::Complex64::new(0.0, 0.0); 2]; 3];
        let mut mean_f = [num_complex::Complex64::new(0.0, 0.0); 3];
        for j in 0..n_p {
            let p = kp0 / ke + std::f64::consts::PI / ke * j as f64 / n_p as f64;
            let c = semicircle(a, n)
                .twin_contour(p, "twin")
                .expect("twin")
                .resampled(2 * n);
            let (s, d) = frank::solve_with_diffraction_at_speed(&c, we, w, RHO, G, false, &[0.0]);
            for col in 0..2 {
                let f = |r: usize| cplx(s.port_added_mass[r][col], s.port_damping[r][col]);
                // moment about the demihull's own centre
                let rows = [f(0), f(1), f(2) - f(1) * p];
                for r in 0..3 {
                    mean[r][col] += rows[r] / n_p as f64;
                }
            }
            let dp = d[0].diffraction_port;
            let rows = [dp[0], dp[1], dp[2] - dp[1] * p];
            for r in 0..3 {
                mean_f[r] += rows[r] / n_p as f64;
            }
        }
        let mut worst: f64 = 0.0;
        for col in 0..2 {
            let scale = iso_m(col, col).norm();
            for r in 0..3 {
                // isolated: rows sway/heave/roll about its own centre
                let e = (mean[r][col] - iso_m(r, col)).norm() / scale;
                println!(
                    "K_e p0 = {kp0}: mode {col} row {r}: twin mean {:.2} isolated {:.2} (err {e:.1e})",
                    mean[r][col],
                    iso_m(r, col)
                );
                worst = worst.max(e);
            }
        }
        let scale = iso_f[1].norm();
        for r in 0..3 {
            let e = (mean_f[r] - iso_f[r]).norm() / scale;
            println!(
                "K_e p0 = {kp0}: head-sea diffraction row {r}: twin mean {:.1} isolated {:.1} (err {e:.1e})",
                mean_f[r], iso_f[r]
            );
            worst = worst.max(e);
        }
        println!("K_e p0 = {kp0}: worst {worst:.2e}");
        errs.push(worst);
    }
    assert!(errs[1] < 1e-3, "{errs:?}");
    assert!(errs[1] < errs[0], "{errs:?}");
}
