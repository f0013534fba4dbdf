//! Minimum-curvature geometry (MODEL.md Section 2: "Between stations: minimum curvature").
//!
//! Directions are unit tangent vectors `t = (sin I cos A, sin I sin A, cos I)` in
//! (north, east, down) coordinates. Between two stations the hole is the circular arc of
//! dogleg angle β that starts along `t1` and ends along `t2`.

use super::station::Station;
use std::f64::consts::{PI, TAU};

/// A 3-vector in (north, east, down), m or dimensionless.
pub(crate) type Vec3 = [f64; 3];

/// The unit tangent vector (north, east, down) of a direction (MODEL.md Section 2).
pub(crate) fn tangent(inclination_rad: f64, azimuth_rad: f64) -> Vec3 {
    let (si, ci) = inclination_rad.sin_cos();
    let (sa, ca) = azimuth_rad.sin_cos();
    [si * ca, si * sa, ci]
}

fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross_norm(a: Vec3, b: Vec3) -> f64 {
    let c = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    dot(c, c).sqrt()
}

/// Angle between two unit vectors, rad, `atan2(|a×b|, a·b)`: accurate for tiny and for large
/// angles alike.
pub(crate) fn angle_between(a: Vec3, b: Vec3) -> f64 {
    cross_norm(a, b).atan2(dot(a, b))
}

/// The dogleg angle between two stations, rad, in 0..=π (MODEL.md Section 2). Computed from
/// the unit tangents as `atan2(|t1×t2|, t1·t2)`, so tiny angles keep full precision and an
/// azimuth crossing north (359° → 1°) is a 2° turn, not 358°. MDs are ignored.
pub fn dogleg_angle_rad(a: &Station, b: &Station) -> f64 {
    angle_between(
        tangent(a.inclination_rad, a.azimuth_rad),
        tangent(b.inclination_rad, b.azimuth_rad),
    )
}

/// The minimum-curvature ratio factor `RF = (2/β)·tan(β/2)` for a dogleg β in rad
/// (dimensionless, MODEL.md Section 2). For β < 1e-3 the series `1 + β²/12 + β⁴/120` is used,
/// so RF → 1 as β → 0 without a 0/0. Grows without bound as β → π.
pub fn ratio_factor(beta_rad: f64) -> f64 {
    if beta_rad.abs() < 1e-3 {
        let b2 = beta_rad * beta_rad;
        1.0 + b2 / 12.0 + b2 * b2 / 120.0
    } else {
        2.0 / beta_rad * (0.5 * beta_rad).tan()
    }
}

/// Direction a fraction `x` (0..=1) along the arc from `t1` to `t2` of angle `beta`:
/// spherical interpolation `[sin((1−x)β)·t1 + sin(xβ)·t2]/sin β`, or the normalised chord
/// interpolation when β is so small that both agree to rounding.
pub(crate) fn slerp(t1: Vec3, t2: Vec3, beta: f64, x: f64) -> Vec3 {
    let (w1, w2) = if beta < 1e-7 {
        (1.0 - x, x)
    } else {
        let s = beta.sin();
        (((1.0 - x) * beta).sin() / s, (x * beta).sin() / s)
    };
    let v = [
        w1 * t1[0] + w2 * t2[0],
        w1 * t1[1] + w2 * t2[1],
        w1 * t1[2] + w2 * t2[2],
    ];
    let n = dot(v, v).sqrt();
    if n > 0.0 && n.is_finite() {
        [v[0] / n, v[1] / n, v[2] / n]
    } else {
        t1
    }
}

/// Displacement (north, east, down), m, along an arc of length `length_m` and angle `beta`
/// from direction `t1` to `t2`: `ΔMD/2 · RF(β) · (t1 + t2)` (MODEL.md Section 2).
pub(crate) fn arc_displacement(length_m: f64, beta: f64, t1: Vec3, t2: Vec3) -> Vec3 {
    let k = 0.5 * length_m * ratio_factor(beta);
    [
        k * (t1[0] + t2[0]),
        k * (t1[1] + t2[1]),
        k * (t1[2] + t2[2]),
    ]
}

/// Inclination and azimuth (rad) of a unit tangent; the azimuth is normalised to [0, 2π).
/// `None` for the azimuth when the direction is vertical (its azimuth is undefined).
pub(crate) fn direction_angles(t: Vec3) -> (f64, Option<f64>) {
    let horizontal = t[0].hypot(t[1]);
    let inclination = horizontal.atan2(t[2]).clamp(0.0, PI);
    if horizontal < 1e-14 {
        (inclination, None)
    } else {
        (inclination, Some(normalise_azimuth(t[1].atan2(t[0]))))
    }
}

/// An azimuth wrapped into [0, 2π), rad (a finite input is required for a finite output).
pub(crate) fn normalise_azimuth(azimuth_rad: f64) -> f64 {
    let a = azimuth_rad.rem_euclid(TAU);
    // rem_euclid may round a tiny negative value up to exactly 2π.
    if a >= TAU {
        0.0
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratio_factor_series_matches_closed_form_at_switch() {
        let b = 1e-3f64;
        let exact = 2.0 / b * (0.5 * b).tan();
        assert!((ratio_factor(b * (1.0 - 1e-12)) - exact).abs() < 1e-15);
        assert_eq!(ratio_factor(0.0), 1.0);
    }

    #[test]
    fn tiny_dogleg_is_exact() {
        // atan2 of the cross and dot products keeps ~1e-16 rad absolute accuracy, where
        // acos(t1·t2) would lose everything below ~1e-8 rad.
        let a = Station {
            md_m: 0.0,
            inclination_rad: 0.5,
            azimuth_rad: 0.2,
        };
        let b = Station {
            inclination_rad: 0.5 + 1e-11,
            ..a
        };
        let d = dogleg_angle_rad(&a, &b);
        assert!(
            (d - (b.inclination_rad - a.inclination_rad)).abs() < 1e-16,
            "{d}"
        );
    }

    #[test]
    fn slerp_stays_on_the_arc() {
        let t1 = tangent(0.2, 0.3);
        let t2 = tangent(0.9, 1.4);
        let beta = angle_between(t1, t2);
        let t = slerp(t1, t2, beta, 0.25);
        assert!((angle_between(t1, t) - 0.25 * beta).abs() < 1e-14);
        assert!((angle_between(t, t2) - 0.75 * beta).abs() < 1e-14);
    }

    #[test]
    fn azimuth_normalisation() {
        assert_eq!(normalise_azimuth(-1e-300), 0.0);
        assert!((normalise_azimuth(-PI / 2.0) - 1.5 * PI).abs() < 1e-15);
        assert_eq!(normalise_azimuth(TAU), 0.0);
    }
}
