//! The Frank close-fit source method (Frank 1967, "Oscillation of cylinders in
//! or below the free surface of deep fluids", NSRDC Report 2375) for one
//! symmetric section or a twin (catamaran) section solved as one 2-D problem.
//!
//! Constant-strength pulsating sources on straight panels of the wetted
//! contour, with the deep-water free-surface Green function of
//! [`crate::green`]; the contour is mirrored about the centre plane h = 0, so
//! heave (symmetric) and sway/roll (antisymmetric) are solved separately on
//! the port half. For a twin section the port half is one whole demihull, so
//! the hull–hull interaction (gap resonances at 2K(p − a) = 2nπ in heave and
//! (2n − 1)π in sway/roll, the waveless frequencies, negative added mass;
//! Tasai 1974 eqs. 10–16) comes out of the solution.
//!
//! Boundary condition for the velocity potential φ_k of a unit-velocity motion
//! in mode k: ∂φ_k/∂n = n_k (n into the fluid; n_2 = n_h, n_3 = n_v,
//! n_4 = h n_v − v n_h about the waterline centre). The integral equation is
//! π σ_i + Σ_j σ_j ∂/∂n_i ∫_j G ds = n_k(i) at the panel midpoints.
//! Forces F_k = iωρ ∫ φ_j n_k ds ·V_j = (−iω a_kj − b_kj) V_j give
//! a_kj = −ρ Re ∫ φ_j n_k ds and b_kj = ωρ Im ∫ φ_j n_k ds.
//!
//! Exciting forces (per unit wave amplitude, wave travelling at angle β from
//! the ship x axis, incident potential φ₀ = (igA/ω) e^{Kz} e^{−iK(x cosβ + y sinβ)}):
//! Froude–Krylov f_k = −ρg ∫ e^{Kv} e^{−iKh sinβ} n_k ds, and diffraction by
//! the Haskind relation (Salvesen, Tuck & Faltinsen 1970 eq. 36 form)
//! h_k = −ρ ∫ φ_k^{disp} ∂φ₀/∂n ds = ρ ω_e ω ∫ φ_k e^{Kv} e^{−iKh sinβ}(n_v − i sinβ n_h) ds,
//! with φ_k the radiation potential at the encounter frequency ω_e.
//!
//! Irregular frequencies: the source method fails near the eigenfrequencies of
//! the interior problem. [`first_irregular_wavenumber`] gives a conservative
//! (low) estimate from the section's bounding box; results above it are
//! flagged by [`SectionSolution::possibly_irregular`].

use num_complex::Complex64;

use crate::green::regular_part;
use crate::section::SectionContour;

/// Modes of a 2-D section, in the order used by all 3×3 arrays here.
pub const MODES: [&str; 3] = ["sway", "heave", "roll"];

/// One straight source panel.
#[derive(Debug, Clone, Copy)]
pub struct Panel {
    pub a: [f64; 2],
    pub b: [f64; 2],
    pub mid: [f64; 2],
    pub length: f64,
    /// Unit normal into the fluid.
    pub normal: [f64; 2],
}

impl Panel {
    fn new(a: [f64; 2], b: [f64; 2]) -> Panel {
        let (dh, dv) = (b[0] - a[0], b[1] - a[1]);
        let length = (dh * dh + dv * dv).sqrt();
        Panel {
            a,
            b,
            mid: [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])],
            length,
            normal: [dv / length, -dh / length],
        }
    }

    /// Generalised normals (n_h, n_v, h n_v − v n_h) at the midpoint.
    pub fn mode_normals(&self) -> [f64; 3] {
        let [nh, nv] = self.normal;
        [nh, nv, self.mid[0] * nv - self.mid[1] * nh]
    }
}

/// The result of one section at one frequency.
#[derive(Debug, Clone)]
pub struct SectionSolution {
    pub omega_rad_s: f64,
    pub rho_kg_m3: f64,
    pub g_m_s2: f64,
    pub panels: Vec<Panel>,
    /// Velocity potentials per unit velocity at the port-half panel midpoints,
    /// `phi[mode][panel]` (modes sway, heave, roll).
    pub phi: [Vec<Complex64>; 3],
    /// Sectional added mass a_kj (kg/m, kg·m/m, kg·m²/m), modes sway, heave, roll.
    pub added_mass: [[f64; 3]; 3],
    /// Sectional damping b_kj (kg/(m s), …).
    pub damping: [[f64; 3]; 3],
    /// Forces on the port hull (demihull) alone: rows horizontal force,
    /// vertical force, moment about the waterline centre; columns modes
    /// sway, heave, roll: `(added mass, damping)` like the totals. Meaningful
    /// for twin sections (cross-deck loads).
    pub port_added_mass: [[f64; 3]; 3],
    pub port_damping: [[f64; 3]; 3],
    pub twin: bool,
    /// The conservative first irregular wavenumber of the section.
    pub irregular_wavenumber: f64,
}

/// Conservative estimate of the first irregular wavenumber K (1/m) of a
/// surface-piercing contour: the interior Dirichlet problem of the bounding
/// rectangle of a demihull (or the whole monohull section), K = k coth(kT)
/// with k = π/B. Shrinking the domain raises the eigenvalues, so the true
/// value is higher.
pub fn first_irregular_wavenumber(contour: &SectionContour) -> f64 {
    let hmin = contour.points.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
    let hmax = contour.points.iter().map(|p| p[0]).fold(0.0, f64::max);
    let t = -contour.points.iter().map(|p| p[1]).fold(0.0, f64::min);
    let b = if contour.twin { hmax - hmin } else { 2.0 * hmax };
    let k = std::f64::consts::PI / b;
    k / (k * t).tanh()
}

impl SectionSolution {
    /// True when the wavenumber is at or above the conservative estimate of
    /// the first irregular frequency.
    pub fn possibly_irregular(&self) -> bool {
        self.omega_rad_s * self.omega_rad_s / self.g_m_s2 >= self.irregular_wavenumber
    }

    /// Froude–Krylov and diffraction forces (sway, heave, roll), per unit
    /// wave amplitude, at the section's x = 0, for a wave of frequency
    /// `omega_wave_rad_s` (wavenumber K = ω²/g) travelling at angle β with
    /// sin β = `sin_beta` to the ship; the section potentials are those of the
    /// encounter frequency `self.omega_rad_s`.
    pub fn exciting(&self, omega_wave_rad_s: f64, sin_beta: f64) -> ([Complex64; 3], [Complex64; 3]) {
        self.exciting_at(omega_wave_rad_s, self.omega_rad_s, sin_beta)
    }

    /// As [`SectionSolution::exciting`] for a signed encounter frequency
    /// `omega_e_rad_s` with |ω_e| = `self.omega_rad_s`: for ω_e < 0 (following
    /// seas faster than the waves) the radiation potentials are the complex
    /// conjugates of those at |ω_e|.
    pub fn exciting_at(
        &self,
        omega_wave_rad_s: f64,
        omega_e_rad_s: f64,
        sin_beta: f64,
    ) -> ([Complex64; 3], [Complex64; 3]) {
        let conj = omega_e_rad_s < 0.0;
        let k = omega_wave_rad_s * omega_wave_rad_s / self.g_m_s2;
        let mut fk = [Complex64::new(0.0, 0.0); 3];
        let mut dif = [Complex64::new(0.0, 0.0); 3];
        let i = Complex64::new(0.0, 1.0);
        for (j, p) in self.panels.iter().enumerate() {
            let n = p.mode_normals();
            let ekv = (k * p.mid[1]).exp() * p.length;
            let th = k * p.mid[0] * sin_beta;
            let (s, c) = th.sin_cos();
            // even (heave) parts of e^{-iθ} n and of e^{-iθ}(n_v − i sinβ n_h),
            // doubled over both halves; odd parts for sway/roll.
            let [nh, nv] = p.normal;
            // Froude–Krylov
            fk[1] += Complex64::new(2.0 * c * n[1] * ekv, 0.0);
            fk[0] += -i * (2.0 * s * n[0] * ekv);
            fk[2] += -i * (2.0 * s * n[2] * ekv);
            // diffraction
            let even = c * nv - sin_beta * s * nh;
            let odd = -i * (s * nv + sin_beta * c * nh);
            let ph = |m: usize| {
                if conj {
                    self.phi[m][j].conj()
                } else {
                    self.phi[m][j]
                }
            };
            dif[1] += ph(1) * (2.0 * even * ekv);
            dif[0] += ph(0) * odd * (2.0 * ekv);
            dif[2] += ph(2) * odd * (2.0 * ekv);
        }
        let rg = self.rho_kg_m3 * self.g_m_s2;
        let rw = self.rho_kg_m3 * omega_e_rad_s * omega_wave_rad_s;
        for m in 0..3 {
            fk[m] *= -rg;
            dif[m] *= rw;
        }
        (fk, dif)
    }
}

/// ∫ ln|P − Q| ds over the panel A→B and its gradient at P; `self_panel`
/// gives the principal value of the normal derivative on the panel itself.
#[inline]
fn log_panel(p: [f64; 2], a: [f64; 2], b: [f64; 2], self_panel: bool) -> (f64, [f64; 2]) {
    let (dh, dv) = (b[0] - a[0], b[1] - a[1]);
    let l = (dh * dh + dv * dv).sqrt();
    let t = [dh / l, dv / l];
    let nrm = [-t[1], t[0]];
    let rel = [p[0] - a[0], p[1] - a[1]];
    let xi = rel[0] * t[0] + rel[1] * t[1];
    let eta = if self_panel {
        0.0
    } else {
        rel[0] * nrm[0] + rel[1] * nrm[1]
    };
    let (s0, s1) = (-xi, l - xi);
    let f = |s: f64| {
        let r2 = s * s + eta * eta;
        let lg = if r2 > 0.0 { 0.5 * r2.ln() } else { 0.0 };
        let at = if eta != 0.0 { eta * (s / eta).atan() } else { 0.0 };
        s * lg - s + at
    };
    let value = f(s1) - f(s0);
    let r0 = s0 * s0 + eta * eta;
    let r1 = s1 * s1 + eta * eta;
    let d_xi = -0.5 * (r1 / r0).ln();
    let d_eta = if eta != 0.0 {
        (eta * (s1 - s0)).atan2(eta * eta + s0 * s1)
    } else {
        0.0
    };
    (
        value,
        [d_xi * t[0] + d_eta * nrm[0], d_xi * t[1] + d_eta * nrm[1]],
    )
}

const GAUSS4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];
const GAUSS8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_2, 0.101_228_536_290_376_3),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_2, 0.101_228_536_290_376_3),
];

/// The kernel of the integral equation: the free-surface Green function of
/// wavenumber K, or one of its two frequency limits.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kernel {
    FreeSurface(f64),
    /// K → ∞: φ = 0 on v = 0, G = ln r − ln r'.
    ZeroPotential,
    /// K → 0: ∂φ/∂v = 0 on v = 0, G = ln r + ln r'.
    RigidLid,
}

/// The infinite- and zero-frequency limits of the free-surface condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrequencyLimit {
    /// ω → ∞ (φ = 0 on the free surface): the high-frequency added mass A(∞).
    Infinite,
    /// ω → 0 with a rigid free surface (∂φ/∂v = 0); the heave added mass of a
    /// surface-piercing 2-D section has no finite ω → 0 limit, so only the
    /// sway/roll entries are the physical limit.
    Zero,
}

/// Sectional added mass (3×3, modes sway, heave, roll; kg/m, kg·m/m,
/// kg·m²/m) in one of the frequency limits, by the same panel method with
/// the Green function replaced by its limit (G = ln r ∓ ln r').
pub fn added_mass_limit(contour: &SectionContour, rho_kg_m3: f64, limit: FrequencyLimit) -> [[f64; 3]; 3] {
    let kernel = match limit {
        FrequencyLimit::Infinite => Kernel::ZeroPotential,
        FrequencyLimit::Zero => Kernel::RigidLid,
    };
    solve_kernel(contour, 0.0, rho_kg_m3, 9.81, kernel).added_mass
}

/// Influence of one source panel (unit strength density) at P: G integral
/// and the gradient of the G integral.
#[inline]
fn influence(
    kernel: Kernel,
    p: [f64; 2],
    a: [f64; 2],
    b: [f64; 2],
    self_panel: bool,
) -> (Complex64, [Complex64; 2]) {
    let (v1, g1) = log_panel(p, a, b, self_panel);
    let pi = [p[0], -p[1]];
    let (v2, g2) = log_panel(pi, a, b, false);
    let k = match kernel {
        Kernel::FreeSurface(k) => k,
        Kernel::ZeroPotential => {
            return (
                Complex64::new(v1 - v2, 0.0),
                [
                    Complex64::new(g1[0] - g2[0], 0.0),
                    Complex64::new(g1[1] + g2[1], 0.0),
                ],
            );
        }
        Kernel::RigidLid => {
            return (
                Complex64::new(v1 + v2, 0.0),
                [
                    Complex64::new(g1[0] + g2[0], 0.0),
                    Complex64::new(g1[1] - g2[1], 0.0),
                ],
            );
        }
    };
    let mut value = Complex64::new(v1 + v2, 0.0);
    let mut grad = [
        Complex64::new(g1[0] + g2[0], 0.0),
        Complex64::new(g1[1] - g2[1], 0.0),
    ];
    let l = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
    let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
    let d2 = (p[0] - mid[0]).powi(2) + (p[1] + mid[1]).powi(2);
    let rule: &[(f64, f64)] = if d2 < 2.25 * l * l { &GAUSS8 } else { &GAUSS4 };
    for &(x, w) in rule {
        let t = 0.5 * (1.0 + x);
        let q = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
        let r = regular_part(k, p[0] - q[0], p[1] + q[1]);
        let ww = 0.5 * w * l;
        value += r.value * ww;
        grad[0] += r.d_dh * ww;
        grad[1] += r.d_dv * ww;
    }
    (value, grad)
}

/// Solve the radiation problem of a section contour at frequency ω.
pub fn solve(contour: &SectionContour, omega_rad_s: f64, rho_kg_m3: f64, g_m_s2: f64) -> SectionSolution {
    let k = omega_rad_s * omega_rad_s / g_m_s2;
    solve_kernel(contour, omega_rad_s, rho_kg_m3, g_m_s2, Kernel::FreeSurface(k))
}

fn solve_kernel(
    contour: &SectionContour,
    omega_rad_s: f64,
    rho_kg_m3: f64,
    g_m_s2: f64,
    kernel: Kernel,
) -> SectionSolution {
    solve_kernel_lid(contour, omega_rad_s, rho_kg_m3, g_m_s2, kernel, false)
}

/// Solve the radiation problem with irregular-frequency removal: extra
/// sources on the interior water line (the "lid" between the hull's water
/// line points, mirrored with the contour) and the condition φ = 0 there
/// (Ohmatsu 1975, "On the irregular frequencies in the theory of oscillating
/// bodies in a free surface", Papers Ship Res. Inst. Tokyo 48). The interior
/// problem then has the lid as a Dirichlet boundary, so the sloshing
/// eigenfunctions that make the plain source method fail cannot exist; the
/// exterior solution is unchanged where the plain method is regular. The lid
/// leaves a narrow slit at the hull (see [`LID_GAP_FRACTION`]).
pub fn solve_with_lid(
    contour: &SectionContour,
    omega_rad_s: f64,
    rho_kg_m3: f64,
    g_m_s2: f64,
) -> SectionSolution {
    let k = omega_rad_s * omega_rad_s / g_m_s2;
    solve_kernel_lid(
        contour,
        omega_rad_s,
        rho_kg_m3,
        g_m_s2,
        Kernel::FreeSurface(k),
        true,
    )
}

/// The lid ends this fraction of the (demi)hull's water line half-breadth
/// short of the hull on each side.
pub const LID_GAP_FRACTION: f64 = 0.1;

/// Lid panels on v = 0 between the hull's water line points, about as long as
/// the mean body panel, ending [`LID_GAP_FRACTION`] of the half-breadth short
/// of the hull. Convergence study (semicircle KR = 0.5 against Ursell, 40–320
/// panels): a lid reaching the body/free-surface corner, or ending only half a
/// panel from it, converges to a different, wrong limit (heave a +1 %, sway b
/// −1.5 % at 320 panels and growing: the waterline-singular solution the
/// corner admits); with a fixed slit of 5–20 % of the half-breadth the
/// results converge to Ursell's like the plain method (10 %: heave a −0.09 %,
/// b +0.1 %, sway b +0.4 % at 320 panels), and the remaining narrow free
/// surface strip only supports sloshing modes far above the frequencies of
/// interest.
fn lid_panels(contour: &SectionContour, body: &[Panel]) -> Vec<Panel> {
    let (Some(first), Some(last)) = (contour.points.first(), contour.points.last()) else {
        return vec![];
    };
    if body.is_empty() || last[1] != 0.0 || (contour.twin && first[1] != 0.0) {
        return vec![];
    }
    let mean = body.iter().map(|p| p.length).sum::<f64>() / body.len() as f64;
    let half_width = if contour.twin {
        0.5 * (last[0] - first[0])
    } else {
        last[0]
    };
    let gap = LID_GAP_FRACTION * half_width;
    // monohull: from the centre line to the water line point; twin: between
    // the demihull's two water line points
    let (a, b) = if contour.twin {
        (first[0] + gap, last[0] - gap)
    } else {
        (0.0, last[0] - gap)
    };
    let width = b - a;
    if !(width > gap) {
        return vec![];
    }
    let n = ((width / mean).round() as usize).max(2);
    (0..n)
        .map(|i| {
            let t0 = i as f64 / n as f64;
            let t1 = (i + 1) as f64 / n as f64;
            Panel::new([a + t0 * width, 0.0], [a + t1 * width, 0.0])
        })
        .collect()
}

fn solve_kernel_lid(
    contour: &SectionContour,
    omega_rad_s: f64,
    rho_kg_m3: f64,
    g_m_s2: f64,
    kernel: Kernel,
    lid: bool,
) -> SectionSolution {
    solve_full(
        contour,
        omega_rad_s,
        rho_kg_m3,
        g_m_s2,
        kernel,
        lid,
        &[],
        omega_rad_s,
        false,
    )
    .0
}

/// Froude–Krylov and diffraction forces of a wave of the section's own
/// frequency (zero speed) per unit amplitude, rows sway, heave, roll (about
/// the water line centre), on the whole section and on the port (demi)hull
/// alone; the diffraction potential solved directly (∂φ_D/∂n = −∂φ₀/∂n),
/// not by the Haskind relation.
#[derive(Debug, Clone, Copy)]
pub struct DirectExciting {
    pub sin_beta: f64,
    pub froude_krylov_total: [Complex64; 3],
    pub froude_krylov_port: [Complex64; 3],
    pub diffraction_total: [Complex64; 3],
    pub diffraction_port: [Complex64; 3],
}

/// [`solve`] (or [`solve_with_lid`]) plus the direct diffraction problem of
/// incident waves at angles with sin β = `sin_betas` (zero speed: the wave
/// frequency is `omega_rad_s`), for per-hull exciting forces.
pub fn solve_with_diffraction(
    contour: &SectionContour,
    omega_rad_s: f64,
    rho_kg_m3: f64,
    g_m_s2: f64,
    lid: bool,
    sin_betas: &[f64],
) -> (SectionSolution, Vec<DirectExciting>) {
    let k = omega_rad_s * omega_rad_s / g_m_s2;
    solve_full(
        contour,
        omega_rad_s,
        rho_kg_m3,
        g_m_s2,
        Kernel::FreeSurface(k),
        lid,
        sin_betas,
        omega_rad_s,
        false,
    )
}

/// The forward-speed form of [`solve_with_diffraction`] (Salvesen, Tuck &
/// Faltinsen 1970, §4: the 2-D diffraction problem of a strip at the
/// encounter frequency). The free-surface and radiation conditions are those
/// of the signed encounter frequency `omega_e_rad_s` (the radiation problem
/// is solved at |ω_e|; for ω_e < 0 the outgoing-wave Green function is the
/// complex conjugate, so φ_D is the conjugate of the |ω_e| solution for the
/// conjugate body condition), the body condition ∂φ_D/∂n = −∂φ₀/∂n is that of
/// the incident wave of frequency `omega_wave_rad_s` (wavenumber K = ω²/g),
/// and the sectional diffraction force is the iω_e part of the pressure,
/// F_D = iω_e ρ ∫ φ_D n ds: the U ∂/∂x part of STF's operator only enters
/// the pitch and yaw moments (as the U/(iω_e) h terms) and integrates to zero
/// in the forces along the hull. By Green's second identity it equals the
/// Haskind form [`SectionSolution::exciting_at`] (tested). Froude–Krylov
/// forces use the wave frequency alone (the pressure −ρ(iω_e − U∂/∂x)φ₀ =
/// −iωρφ₀ of the incident wave). The returned [`SectionSolution`] holds the
/// radiation solution at |ω_e|.
pub fn solve_with_diffraction_at_speed(
    contour: &SectionContour,
    omega_e_rad_s: f64,
    omega_wave_rad_s: f64,
    rho_kg_m3: f64,
    g_m_s2: f64,
    lid: bool,
    sin_betas: &[f64],
) -> (SectionSolution, Vec<DirectExciting>) {
    let w = omega_e_rad_s.abs();
    solve_full(
        contour,
        w,
        rho_kg_m3,
        g_m_s2,
        Kernel::FreeSurface(w * w / g_m_s2),
        lid,
        sin_betas,
        omega_wave_rad_s,
        omega_e_rad_s < 0.0,
    )
}

#[allow(clippy::too_many_arguments)]
fn solve_full(
    contour: &SectionContour,
    omega_rad_s: f64,
    rho_kg_m3: f64,
    g_m_s2: f64,
    kernel: Kernel,
    lid: bool,
    sin_betas: &[f64],
    omega_wave_rad_s: f64,
    negative_encounter: bool,
) -> (SectionSolution, Vec<DirectExciting>) {
    let panels: Vec<Panel> = contour
        .points
        .windows(2)
        .map(|w| Panel::new(w[0], w[1]))
        .filter(|p| p.length > 0.0)
        .collect();
    let nb = panels.len();
    let mut all = panels.clone();
    if lid && matches!(kernel, Kernel::FreeSurface(_)) {
        all.extend(lid_panels(contour, &panels));
    }
    let n = all.len();
    // influence of panel j and of its mirror image j* at midpoint i: normal
    // derivative rows on the body, potential rows on the lid
    let mut row_direct = vec![Complex64::new(0.0, 0.0); n * n];
    let mut row_image = vec![Complex64::new(0.0, 0.0); n * n];
    let mut pot_direct = vec![Complex64::new(0.0, 0.0); nb * n];
    let mut pot_image = vec![Complex64::new(0.0, 0.0); nb * n];
    for (i, pi) in all.iter().enumerate() {
        for (j, pj) in all.iter().enumerate() {
            let (v, g) = influence(kernel, pi.mid, pj.a, pj.b, i == j);
            let (vi, gi) = influence(kernel, pi.mid, [-pj.b[0], pj.b[1]], [-pj.a[0], pj.a[1]], false);
            if i < nb {
                pot_direct[i * n + j] = v;
                pot_image[i * n + j] = vi;
                row_direct[i * n + j] = g[0] * pi.normal[0] + g[1] * pi.normal[1];
                row_image[i * n + j] = gi[0] * pi.normal[0] + gi[1] * pi.normal[1];
            } else {
                row_direct[i * n + j] = v;
                row_image[i * n + j] = vi;
            }
        }
    }
    let normals: Vec<[f64; 3]> = panels.iter().map(Panel::mode_normals).collect();
    let mut phi: [Vec<Complex64>; 3] = [vec![], vec![], vec![]];
    // incident-wave normal velocity per unit amplitude at the port midpoints
    // and at their mirror images (mirrored normals (−n_h, n_v)):
    // ∂φ₀/∂n = (ig/ω) K e^{Kv} e^{−iKh sinβ}(n_v − i sinβ n_h)
    let kw = match kernel {
        Kernel::FreeSurface(_) => omega_wave_rad_s * omega_wave_rad_s / g_m_s2,
        _ => 0.0,
    };
    let i_unit = Complex64::new(0.0, 1.0);
    let incident: Vec<(Vec<Complex64>, Vec<Complex64>)> = sin_betas
        .iter()
        .map(|&sb| {
            let c = i_unit * (g_m_s2 / omega_wave_rad_s.max(1e-12) * kw);
            let port: Vec<Complex64> = panels
                .iter()
                .map(|p| {
                    c * (kw * p.mid[1]).exp()
                        * (-i_unit * (kw * p.mid[0] * sb)).exp()
                        * Complex64::new(p.normal[1], -sb * p.normal[0])
                })
                .collect();
            let mirror: Vec<Complex64> = panels
                .iter()
                .map(|p| {
                    c * (kw * p.mid[1]).exp()
                        * (i_unit * (kw * p.mid[0] * sb)).exp()
                        * Complex64::new(p.normal[1], sb * p.normal[0])
                })
                .collect();
            (port, mirror)
        })
        .collect();
    // diffraction potentials on the port panels: [even, odd][heading]
    let mut phi_d: [Vec<Vec<Complex64>>; 2] = [vec![], vec![]];
    for (sym, modes) in [(1.0, &[1usize][..]), (-1.0, &[0usize, 2][..])] {
        let mut m = vec![Complex64::new(0.0, 0.0); n * n];
        for i in 0..n {
            for j in 0..n {
                m[i * n + j] = row_direct[i * n + j] + row_image[i * n + j] * sym;
            }
            if i < nb {
                m[i * n + i] += std::f64::consts::PI;
            }
        }
        let mut rhs: Vec<Vec<Complex64>> = modes
            .iter()
            .map(|&md| {
                (0..n)
                    .map(|i| Complex64::new(if i < nb { normals[i][md] } else { 0.0 }, 0.0))
                    .collect()
            })
            .collect();
        // ω_e < 0: solve for the conjugate body condition and conjugate φ_D
        let cj = |c: Complex64| if negative_encounter { c.conj() } else { c };
        for (port, mirror) in &incident {
            rhs.push(
                (0..n)
                    .map(|i| {
                        if i < nb {
                            cj(-(port[i] + mirror[i] * sym) * 0.5)
                        } else {
                            Complex64::new(0.0, 0.0)
                        }
                    })
                    .collect(),
            );
        }
        let sig = solve_complex(m, rhs);
        let potential = |s: &[Complex64]| -> Vec<Complex64> {
            (0..nb)
                .map(|i| {
                    (0..n)
                        .map(|j| (pot_direct[i * n + j] + pot_image[i * n + j] * sym) * s[j])
                        .sum()
                })
                .collect()
        };
        for (c, s) in sig.iter().enumerate() {
            if c < modes.len() {
                phi[modes[c]] = potential(s);
            } else {
                let mut pd = potential(s);
                if negative_encounter {
                    pd.iter_mut().for_each(|c| *c = c.conj());
                }
                phi_d[if sym > 0.0 { 0 } else { 1 }].push(pd);
            }
        }
    }
    // integrals ∫ φ_j n_k ds: over both halves (even products doubled, odd
    // products vanish) and over the port half alone.
    let mut added_mass = [[0.0; 3]; 3];
    let mut damping = [[0.0; 3]; 3];
    let mut port_added_mass = [[0.0; 3]; 3];
    let mut port_damping = [[0.0; 3]; 3];
    let parity = [-1.0, 1.0, -1.0];
    for kk in 0..3 {
        for j in 0..3 {
            let mut port = Complex64::new(0.0, 0.0);
            for (i, p) in panels.iter().enumerate() {
                port += phi[j][i] * (normals[i][kk] * p.length);
            }
            let total = if parity[kk] * parity[j] > 0.0 {
                port * 2.0
            } else {
                Complex64::new(0.0, 0.0)
            };
            added_mass[kk][j] = -rho_kg_m3 * total.re;
            damping[kk][j] = omega_rad_s * rho_kg_m3 * total.im;
            port_added_mass[kk][j] = -rho_kg_m3 * port.re;
            port_damping[kk][j] = omega_rad_s * rho_kg_m3 * port.im;
        }
    }
    // direct exciting forces: F_D = iωρ ∫ φ_D n ds, F_FK = −ρg ∫ e^{Kv}e^{−iKh sinβ} n ds,
    // port panels as they are, starboard ones mirrored (φ_D = even − odd,
    // n → (−n_h, n_v, −n_4))
    let mirror_sign = [-1.0, 1.0, -1.0];
    let direct: Vec<DirectExciting> = sin_betas
        .iter()
        .enumerate()
        .map(|(b, &sb)| {
            let z = Complex64::new(0.0, 0.0);
            let (mut fkp, mut fks, mut dp, mut ds) = ([z; 3], [z; 3], [z; 3], [z; 3]);
            for (i, p) in panels.iter().enumerate() {
                let nn = normals[i];
                let ekv = (kw * p.mid[1]).exp() * p.length;
                let wave_p = (-i_unit * (kw * p.mid[0] * sb)).exp() * ekv;
                let wave_s = (i_unit * (kw * p.mid[0] * sb)).exp() * ekv;
                let (e, o) = (phi_d[0][b][i], phi_d[1][b][i]);
                for k in 0..3 {
                    fkp[k] += wave_p * nn[k];
                    fks[k] += wave_s * (nn[k] * mirror_sign[k]);
                    dp[k] += (e + o) * (nn[k] * p.length);
                    ds[k] += (e - o) * (nn[k] * mirror_sign[k] * p.length);
                }
            }
            let rg = -rho_kg_m3 * g_m_s2;
            let omega_e = if negative_encounter {
                -omega_rad_s
            } else {
                omega_rad_s
            };
            let rw = i_unit * (omega_e * rho_kg_m3);
            DirectExciting {
                sin_beta: sb,
                froude_krylov_total: std::array::from_fn(|k| (fkp[k] + fks[k]) * rg),
                froude_krylov_port: std::array::from_fn(|k| fkp[k] * rg),
                diffraction_total: std::array::from_fn(|k| (dp[k] + ds[k]) * rw),
                diffraction_port: std::array::from_fn(|k| dp[k] * rw),
            }
        })
        .collect();
    (
        SectionSolution {
            omega_rad_s,
            rho_kg_m3,
            g_m_s2,
            panels,
            phi,
            added_mass,
            damping,
            port_added_mass,
            port_damping,
            twin: contour.twin,
            irregular_wavenumber: first_irregular_wavenumber(contour),
        },
        direct,
    )
}

/// Dense complex Gaussian elimination with partial pivoting, several
/// right-hand sides (row-major n×n matrix).
pub fn solve_complex(mut a: Vec<Complex64>, mut rhs: Vec<Vec<Complex64>>) -> Vec<Vec<Complex64>> {
    let n = rhs.first().map(|r| r.len()).unwrap_or(0);
    for c in 0..n {
        let mut p = c;
        for r in c + 1..n {
            if a[r * n + c].norm_sqr() > a[p * n + c].norm_sqr() {
                p = r;
            }
        }
        if p != c {
            for k in 0..n {
                a.swap(c * n + k, p * n + k);
            }
            for b in rhs.iter_mut() {
                b.swap(c, p);
            }
        }
        let inv = a[c * n + c].inv();
        for r in c + 1..n {
            let f = a[r * n + c] * inv;
            if f.norm_sqr() == 0.0 {
                continue;
            }
            for k in c..n {
                let v = a[c * n + k];
                a[r * n + k] -= f * v;
            }
            for b in rhs.iter_mut() {
                let v = b[c];
                b[r] -= f * v;
            }
        }
    }
    for b in rhs.iter_mut() {
        for r in (0..n).rev() {
            let mut s = b[r];
            for k in r + 1..n {
                s -= a[r * n + k] * b[k];
            }
            b[r] = s / a[r * n + r];
        }
    }
    rhs
}
