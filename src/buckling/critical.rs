//! Critical buckling loads of a pipe lying in a wellbore, and the helical wall contact force.
//!
//! All loads are compressive forces in N, positive in compression (the opposite of the
//! model's tension sign, MODEL.md Section 1). Inputs are SI: E·I in N·m², buoyed weight per
//! length w in N/m, inclination θ in rad (0 = vertical), build rate κ in rad/m (signed, see
//! [`PipeInHole::build_rate_rad_per_m`]), radial clearance r in m.
//!
//! Formulas and sources:
//! - sinusoidal, straight inclined hole, Dawson & Paslay (1984, "Drillpipe buckling in
//!   inclined holes", JPT 36(10)): `F_sin = 2·sqrt(E·I·w·sin θ / r)`;
//! - helical, straight inclined hole, Chen, Lin & Cheatham (1990, "Tubing and casing
//!   buckling in horizontal wells", JPT 42(2)): `F_hel = 2·sqrt(2)·sqrt(E·I·w·sin θ / r)`
//!   (Chen–Cheatham chosen rather than Mitchell's `(2·sqrt(2) − 1)`-type loading/unloading
//!   variants: it is the form torque-and-drag tools draw and it is √2 × Dawson–Paslay);
//! - curved hole, build, He & Kyllingstad (1995, "Helical buckling and lock-up conditions
//!   for coiled tubing in curved wells", SPE Drilling & Completion 10(1), SPE 25370):
//!   `F_sin = (4·E·I·κ/r)·(1 + sqrt(1 + r·w·sin θ/(4·E·I·κ²)))`, evaluated in the
//!   division-free form `a + sqrt(a² + 4·E·I·w·sin θ/r)`, `a = 4·E·I·κ/r`, which tends to
//!   Dawson–Paslay as κ → 0. This is Dawson–Paslay with the effective lateral load
//!   `w·sin θ + 2·κ·F`; **Decision**: the helical counterpart is Chen's criterion with the same
//!   effective load, `F² = (8·E·I/r)·(w·sin θ + 2·κ·F)`, i.e.
//!   `F_hel = a' + sqrt(a'² + 8·E·I·w·sin θ/r)`, `a' = 8·E·I·κ/r` (tends to Chen as κ → 0);
//! - curved hole, drop (**Decision**): compression pushes the pipe to the high side, against
//!   its weight, so the effective lateral load is `w·sin θ − 2·κ·F`; the limit is the smallest
//!   root, `F_sin = sqrt(a² + 4·E·I·w·sin θ/r) − a` (below Dawson–Paslay), and likewise for
//!   helical. The re-stabilised state with the pipe pressed on the high side at larger
//!   compression is ignored: conservative;
//! - vertical and near-vertical, Lubinski (1950, "A study of the buckling of rotary drilling
//!   strings", API Drilling and Production Practice): `F_sin = 1.94·(E·I·w²)^(1/3)`, and for
//!   helical Wu, Juvkam-Wold & Lu (1993, J. Energy Resources Technology 115):
//!   `F_hel = 5.55·(E·I·w²)^(1/3)`. **Decision**: each limit is the larger of the inclined (or
//!   curved) value and the vertical value, so it never goes to 0 in a vertical hole and the
//!   blend is continuous (for 4-in drill pipe the vertical value governs below about 0.1°);
//! - helical wall contact force per unit length, Mitchell (1986, "Simple frictional analysis
//!   of helical buckling of tubing", SPE Drilling Engineering 1(6)): `wc = r·F²/(4·E·I)`.

/// Lubinski's coefficient for the sinusoidal limit in a vertical hole, `1.94·(E·I·w²)^(1/3)`.
pub const LUBINSKI_VERTICAL_SINUSOIDAL: f64 = 1.94;

/// Wu–Juvkam-Wold coefficient for the helical limit in a vertical hole, `5.55·(E·I·w²)^(1/3)`.
pub const VERTICAL_HELICAL: f64 = 5.55;

/// A pipe lying in a wellbore at one point: what the critical loads depend on (SI).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PipeInHole {
    /// Bending stiffness E·I of the pipe body (N·m²).
    pub ei_n_m2: f64,
    /// Buoyed weight per unit length w (N/m); negative when the pipe floats.
    pub buoyed_weight_n_per_m: f64,
    /// Inclination θ from vertical (rad).
    pub inclination_rad: f64,
    /// Rate of change of inclination with MD, `dθ/ds` (rad/m): positive in a build (stabilising
    /// for a pipe heavier than mud), negative in a drop, 0 in a hold. Azimuth turns are ignored
    /// (**Decision**: conservative, a turn would press the pipe on the wall too).
    pub build_rate_rad_per_m: f64,
    /// Radial clearance `r = (hole diameter − pipe OD)/2` (m); pipe body OD, not tool joints.
    pub radial_clearance_m: f64,
}

/// Sinusoidal and helical critical compressive loads at one point (N, compression positive).
/// `f64::INFINITY` when the pipe has no radial clearance (it cannot move sideways to buckle).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CriticalLoads {
    /// Compression at which sinusoidal (lateral) buckling starts (N).
    pub sinusoidal_n: f64,
    /// Compression at which helical buckling starts (N); never below `sinusoidal_n`.
    pub helical_n: f64,
}

/// Radial clearance `(hole diameter − pipe OD)/2` (m); 0 or negative when the pipe fills the
/// hole, NaN inputs give NaN.
pub fn radial_clearance_m(hole_diameter_m: f64, pipe_outer_diameter_m: f64) -> f64 {
    0.5 * (hole_diameter_m - pipe_outer_diameter_m)
}

/// True when the inputs allow a finite, positive clearance.
fn has_clearance(r: f64) -> bool {
    r.is_finite() && r > 0.0
}

/// Lateral weight per unit length `|w|·sin θ` (N/m), never negative.
fn lateral_weight(w: f64, theta: f64) -> f64 {
    (w.abs() * theta.sin()).max(0.0)
}

/// Dawson–Paslay sinusoidal limit in a straight inclined hole, `2·sqrt(E·I·w·sin θ/r)` (N).
/// Infinite without clearance; 0 for a pipe without bending stiffness.
pub fn dawson_paslay_n(ei_n_m2: f64, w_n_per_m: f64, inclination_rad: f64, r_m: f64) -> f64 {
    straight(4.0, ei_n_m2, w_n_per_m, inclination_rad, r_m)
}

/// Chen–Lin–Cheatham helical limit in a straight inclined hole,
/// `2·sqrt(2)·sqrt(E·I·w·sin θ/r)` (N). Infinite without clearance.
pub fn chen_helical_n(ei_n_m2: f64, w_n_per_m: f64, inclination_rad: f64, r_m: f64) -> f64 {
    straight(8.0, ei_n_m2, w_n_per_m, inclination_rad, r_m)
}

/// `sqrt(c·E·I·w·sin θ/r)` with the guards shared by both straight-hole limits.
fn straight(c: f64, ei: f64, w: f64, theta: f64, r: f64) -> f64 {
    if !has_clearance(r) {
        return f64::INFINITY;
    }
    (c * ei.max(0.0) * lateral_weight(w, theta) / r).sqrt()
}

/// Curved-hole limit from `F² = (c·E·I/r)·(q ± 2·κ·F)`: `a + sqrt(a² + c·E·I·q/r)` when the
/// curvature stabilises, `sqrt(a² + c·E·I·q/r) − a` when it destabilises, `a = c·E·I·|κ|/r`.
fn curved(c: f64, ei: f64, w: f64, theta: f64, kappa: f64, r: f64) -> f64 {
    if !has_clearance(r) {
        return f64::INFINITY;
    }
    let ei = if ei.is_finite() { ei.max(0.0) } else { 0.0 };
    let kappa = if kappa.is_finite() { kappa } else { 0.0 };
    let a = c * ei * kappa.abs() / r;
    let b = c * ei * lateral_weight(w, theta) / r;
    let root = (a * a + b).sqrt();
    // Compression pushes the pipe to the outside of the bend: the low side in a build, the
    // high side in a drop. It stabilises when that is the side the pipe's weight holds it on.
    let stabilising = w == 0.0 || (kappa >= 0.0) == (w > 0.0);
    if stabilising {
        a + root
    } else if root + a > 0.0 {
        b / (root + a)
    } else {
        0.0
    }
}

/// Sinusoidal limit in a build or drop (N): He & Kyllingstad (1995) for a build,
/// `(4·E·I·κ/r)·(1 + sqrt(1 + r·w·sin θ/(4·E·I·κ²)))`; for a drop the destabilising root
/// `sqrt(a² + 4·E·I·w·sin θ/r) − a`, `a = 4·E·I·|κ|/r` (module **Decision**). `κ` is the
/// signed build rate (rad/m). Equals [`dawson_paslay_n`] for κ = 0.
pub fn curved_sinusoidal_n(
    ei_n_m2: f64,
    w_n_per_m: f64,
    inclination_rad: f64,
    build_rate_rad_per_m: f64,
    r_m: f64,
) -> f64 {
    curved(
        4.0,
        ei_n_m2,
        w_n_per_m,
        inclination_rad,
        build_rate_rad_per_m,
        r_m,
    )
}

/// Helical limit in a build or drop (N): Chen's criterion with He & Kyllingstad's effective
/// lateral load (module **Decision**), `a' + sqrt(a'² + 8·E·I·w·sin θ/r)`, `a' = 8·E·I·κ/r`
/// in a build, `sqrt(a'² + 8·E·I·w·sin θ/r) − a'` in a drop. Equals [`chen_helical_n`] for κ = 0.
pub fn curved_helical_n(
    ei_n_m2: f64,
    w_n_per_m: f64,
    inclination_rad: f64,
    build_rate_rad_per_m: f64,
    r_m: f64,
) -> f64 {
    curved(
        8.0,
        ei_n_m2,
        w_n_per_m,
        inclination_rad,
        build_rate_rad_per_m,
        r_m,
    )
}

/// `c·(E·I·w²)^(1/3)` with E·I and w guarded (0 for non-finite or negative E·I).
fn vertical(c: f64, ei: f64, w: f64) -> f64 {
    let ei = if ei.is_finite() { ei.max(0.0) } else { 0.0 };
    let w = if w.is_finite() { w } else { 0.0 };
    c * (ei * w * w).cbrt()
}

/// Lubinski's sinusoidal limit for a vertical hole, `1.94·(E·I·w²)^(1/3)` (N).
pub fn lubinski_vertical_sinusoidal_n(ei_n_m2: f64, w_n_per_m: f64) -> f64 {
    vertical(LUBINSKI_VERTICAL_SINUSOIDAL, ei_n_m2, w_n_per_m)
}

/// Helical limit for a vertical hole, `5.55·(E·I·w²)^(1/3)` (N), Wu, Juvkam-Wold & Lu (1993).
pub fn vertical_helical_n(ei_n_m2: f64, w_n_per_m: f64) -> f64 {
    vertical(VERTICAL_HELICAL, ei_n_m2, w_n_per_m)
}

/// Both critical loads at a point: the curved-hole limits (straight-hole ones when κ = 0)
/// floored by the vertical-hole limits (module **Decision**). Infinite without clearance.
/// A NaN inclination counts as vertical.
pub fn critical_loads(pipe: &PipeInHole) -> CriticalLoads {
    let r = pipe.radial_clearance_m;
    if !has_clearance(r) {
        return CriticalLoads {
            sinusoidal_n: f64::INFINITY,
            helical_n: f64::INFINITY,
        };
    }
    let (ei, w) = (pipe.ei_n_m2, pipe.buoyed_weight_n_per_m);
    let theta = if pipe.inclination_rad.is_finite() {
        pipe.inclination_rad
    } else {
        0.0
    };
    let kappa = pipe.build_rate_rad_per_m;
    let sinusoidal_n =
        curved_sinusoidal_n(ei, w, theta, kappa, r).max(lubinski_vertical_sinusoidal_n(ei, w));
    let helical_n = curved_helical_n(ei, w, theta, kappa, r)
        .max(vertical_helical_n(ei, w))
        .max(sinusoidal_n);
    CriticalLoads {
        sinusoidal_n,
        helical_n,
    }
}

/// Mitchell's (1986) helical-buckling wall contact force per unit length, `r·F²/(4·E·I)`
/// (N/m), for compression `F` (N, positive). 0 for tension or zero compression, for a pipe
/// without clearance, and for non-finite inputs; 0 too for a pipe without bending stiffness
/// (E·I ≤ 0), which has no helix to form (the caller reports such sections).
pub fn helical_contact_force_n_per_m(
    radial_clearance_m: f64,
    ei_n_m2: f64,
    compression_n: f64,
) -> f64 {
    if !(has_clearance(radial_clearance_m)
        && ei_n_m2.is_finite()
        && ei_n_m2 > 0.0
        && compression_n.is_finite()
        && compression_n > 0.0)
    {
        return 0.0;
    }
    radial_clearance_m * compression_n * compression_n / (4.0 * ei_n_m2)
}

#[cfg(test)]
mod tests {
    use super::*;

    const EI: f64 = 5.5e5;
    const W: f64 = 194.0;
    const R: f64 = 0.035;

    #[test]
    fn curved_tends_to_straight_and_orders() {
        let theta = 1.0;
        let ds = dawson_paslay_n(EI, W, theta, R);
        assert!((curved_sinusoidal_n(EI, W, theta, 0.0, R) - ds).abs() < 1e-9 * ds);
        assert!((curved_sinusoidal_n(EI, W, theta, 1e-9, R) - ds).abs() < 1e-3 * ds);
        assert!(curved_sinusoidal_n(EI, W, theta, 0.004, R) > ds);
        assert!(curved_sinusoidal_n(EI, W, theta, -0.004, R) < ds);
        let ch = chen_helical_n(EI, W, theta, R);
        assert!((ch / ds - 2f64.sqrt()).abs() < 1e-12);
        assert!((curved_helical_n(EI, W, theta, 0.0, R) - ch).abs() < 1e-9 * ch);
        for k in [-0.01, -0.001, 0.0, 0.001, 0.01] {
            let c = critical_loads(&PipeInHole {
                ei_n_m2: EI,
                buoyed_weight_n_per_m: W,
                inclination_rad: theta,
                build_rate_rad_per_m: k,
                radial_clearance_m: R,
            });
            assert!(c.helical_n >= c.sinusoidal_n);
        }
    }

    #[test]
    fn he_kyllingstad_closed_form() {
        let (theta, k): (f64, f64) = (0.8, 0.004);
        let a = 4.0 * EI * k / R;
        let expected = a * (1.0 + (1.0 + R * W * theta.sin() / (4.0 * EI * k * k)).sqrt());
        let got = curved_sinusoidal_n(EI, W, theta, k, R);
        assert!((got - expected).abs() < 1e-9 * expected);
    }

    #[test]
    fn degenerate_inputs_do_not_panic() {
        assert_eq!(dawson_paslay_n(EI, W, 1.0, 0.0), f64::INFINITY);
        assert_eq!(dawson_paslay_n(EI, W, 1.0, -0.01), f64::INFINITY);
        assert_eq!(dawson_paslay_n(0.0, W, 1.0, R), 0.0);
        assert_eq!(helical_contact_force_n_per_m(R, 0.0, 1e5), 0.0);
        assert_eq!(helical_contact_force_n_per_m(0.0, EI, 1e5), 0.0);
        assert_eq!(helical_contact_force_n_per_m(R, EI, -1e5), 0.0);
        assert_eq!(helical_contact_force_n_per_m(R, EI, f64::NAN), 0.0);
        let c = critical_loads(&PipeInHole {
            ei_n_m2: f64::NAN,
            buoyed_weight_n_per_m: f64::NAN,
            inclination_rad: f64::NAN,
            build_rate_rad_per_m: f64::NAN,
            radial_clearance_m: R,
        });
        assert!(!c.sinusoidal_n.is_sign_negative());
        let vertical = critical_loads(&PipeInHole {
            ei_n_m2: EI,
            buoyed_weight_n_per_m: W,
            inclination_rad: 0.0,
            build_rate_rad_per_m: 0.0,
            radial_clearance_m: R,
        });
        assert!((vertical.sinusoidal_n - 1.94 * (EI * W * W).cbrt()).abs() < 1e-6);
    }
}
