//! Serialisation of the friction law types (MODEL.md Section 6) inside the fit results; the law
//! types themselves carry no serde derive, so the results serialise their parameters through
//! these mirrors (same field names and units).

use crate::friction::{Dahl, DieterichRuina, Empirical};
use serde::{Serialize, Serializer};

#[derive(Serialize)]
struct DrParams {
    mu_star: f64,
    v_star_mm_s: f64,
    a: f64,
    b: f64,
    c: f64,
    eps_mm_s: f64,
}

#[derive(Serialize)]
struct EmpiricalParams {
    k: f64,
    c: f64,
}

#[derive(Serialize)]
struct DahlParams {
    presliding_distance_m: f64,
    mu0: Option<f64>,
}

/// Serialises a [`DieterichRuina`] as its six parameters (velocities in mm/s).
pub(crate) fn dieterich_ruina<S: Serializer>(
    law: &DieterichRuina,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    DrParams {
        mu_star: law.mu_star,
        v_star_mm_s: law.v_star_mm_s,
        a: law.a,
        b: law.b,
        c: law.c,
        eps_mm_s: law.eps_mm_s,
    }
    .serialize(serializer)
}

/// Serialises an [`Empirical`] law as `k` and `c`.
pub(crate) fn empirical<S: Serializer>(law: &Empirical, serializer: S) -> Result<S::Ok, S::Error> {
    EmpiricalParams { k: law.k, c: law.c }.serialize(serializer)
}

/// Serialises a [`Dahl`] law as its pre-sliding distance (m) and optional μ0.
pub(crate) fn dahl<S: Serializer>(law: &Dahl, serializer: S) -> Result<S::Ok, S::Error> {
    DahlParams {
        presliding_distance_m: law.presliding_distance_m,
        mu0: law.mu0,
    }
    .serialize(serializer)
}
