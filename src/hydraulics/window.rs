//! The operating window of flow rates (MODEL.md Section 14): the interval of Q where every
//! constraint holds, and the constraint that binds at each end.
//!
//! Every upper-bound value (SPP, SPP·Q, ECD) rises with Q (each drop is a power mean of terms
//! rising in V), so each closes the window at one root, found by bisection; the flow ranges and
//! the hole-cleaning minimum bound Q directly.

use super::constraints::{checks, Check, HydraulicLimits, Side};
use super::system::CirculatingSystem;
use super::tool::ToolError;
use serde::Serialize;

/// The highest flow searched when no flow range closes the window above (m³/s, 3170 gpm): the
/// top of every flow rate a user may give ([`crate::limits::hydraulics::FLOW_RATE_M3_S`]).
pub const FLOW_SEARCH_CAP_M3_S: f64 = crate::limits::hydraulics::FLOW_RATE_M3_S.max;

/// The name of the lower end when no constraint bounds Q from below.
pub const NO_LOWER_LIMIT: &str = "no lower limit (zero flow)";

/// The name of the upper end when nothing binds below [`FLOW_SEARCH_CAP_M3_S`].
pub const SEARCH_CAP: &str = "search cap 0.2 m3/s (no upper limit)";

/// The constraints binding at the ends of the window.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WindowBinding {
    /// The constraint that sets q_min.
    pub q_min: String,
    /// The constraint that sets q_max.
    pub q_max: String,
}

/// The flow rates at which every constraint holds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OperatingWindow {
    /// Lowest admissible flow (m³/s).
    pub q_min_m3_s: f64,
    /// Highest admissible flow (m³/s).
    pub q_max_m3_s: f64,
    /// What binds at each end.
    pub binding: WindowBinding,
}

/// No flow rate satisfies every constraint: the two that conflict.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the operating window is empty: `{lower}` needs a flow of at least {lower_q_m3_s:.5} m³/s, but `{upper}` {upper_needs}")]
pub struct EmptyWindow {
    /// The lower-bound constraint.
    pub lower: String,
    /// The flow it needs (m³/s).
    pub lower_q_m3_s: f64,
    /// The upper-bound constraint it conflicts with.
    pub upper: String,
    /// What the upper one allows, as a sentence end.
    pub upper_needs: String,
}

/// Why the window could not be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WindowError {
    /// The constraints conflict.
    #[error(transparent)]
    Empty(#[from] EmptyWindow),
    /// A tool curve does not reach a flow inside the ranges.
    #[error(transparent)]
    Tool(#[from] ToolError),
}

/// The operating window of `system` under `limits`.
pub fn operating_window(
    system: &CirculatingSystem,
    limits: &HydraulicLimits,
) -> Result<OperatingWindow, WindowError> {
    let all = checks(system, limits);
    let fixed = |side: Side| {
        all.iter()
            .filter(move |c| c.side == side)
            .filter_map(|c| c.flow_bound_m3_s().map(|q| (c.name.clone(), q)))
    };
    let (mut lower_name, mut q_lo) = (NO_LOWER_LIMIT.to_string(), 0.0);
    for (name, q) in fixed(Side::Lower) {
        if q > q_lo {
            (lower_name, q_lo) = (name, q);
        }
    }
    let (mut upper_name, mut q_hi) = (SEARCH_CAP.to_string(), FLOW_SEARCH_CAP_M3_S);
    for (name, q) in fixed(Side::Upper) {
        if q < q_hi {
            (upper_name, q_hi) = (name, q);
        }
    }
    let empty = |upper: &str, upper_needs: String| EmptyWindow {
        lower: lower_name.clone(),
        lower_q_m3_s: q_lo,
        upper: upper.to_string(),
        upper_needs,
    };
    if q_lo > q_hi {
        return Err(empty(&upper_name, format!("allows at most {q_hi:.5} m³/s")).into());
    }
    let rising: Vec<&Check> = all
        .iter()
        .filter(|c| c.side == Side::Upper && c.flow_bound_m3_s().is_none())
        .collect();
    let mut q_max = q_hi;
    for c in rising {
        let excess =
            |q: f64| -> Result<f64, ToolError> { Ok(c.value(&system.budget(q)?) - c.limit) };
        if excess(q_lo)? > 0.0 {
            let at = c.at(&system.budget(q_lo)?);
            return Err(empty(
                &c.name,
                format!(
                    "is already {:.4e} {} against its limit {:.4e} {} there",
                    at.value, at.unit, at.limit, at.unit
                ),
            )
            .into());
        }
        if excess(q_max)? <= 0.0 {
            continue;
        }
        let (mut ok, mut bad) = (q_lo, q_max);
        for _ in 0..64 {
            let mid = 0.5 * (ok + bad);
            if excess(mid)? <= 0.0 {
                ok = mid;
            } else {
                bad = mid;
            }
        }
        (upper_name, q_max) = (c.name.clone(), ok);
    }
    Ok(OperatingWindow {
        q_min_m3_s: q_lo,
        q_max_m3_s: q_max,
        binding: WindowBinding {
            q_min: lower_name,
            q_max: upper_name,
        },
    })
}
