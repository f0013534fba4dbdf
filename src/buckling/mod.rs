//! Buckling of the string in the wellbore (issue 6): critical loads, buckled intervals,
//! lock-up risk and the helical wall contact force.
//!
//! The paper ignores buckling; on the reference well the soft-string sliding state puts about
//! 157 kN of compression into the 4-in pipe at the foot of the 30° hold, well above its
//! critical loads, so the model must say so.
//!
//! - [`critical`]: the formulas (Dawson–Paslay, He–Kyllingstad curved hole, Lubinski
//!   vertical, Chen–Cheatham helical, Mitchell's contact force), with sources and decisions;
//! - [`BucklingLimits`]: the limits at every node and element of a mesh, and the limit
//!   curves for the tension chart;
//! - [`assess`] / [`Assessment`]: status per node, merged MD intervals, lock-up risk, warnings;
//! - [`solve_with_buckling`] / [`HelicalContact`]: the helical contact in the soft-string
//!   balance (`buckling = "contact"`), iterated to a fixed point;
//! - [`onsets`] / [`drag_chart_onsets`]: the WOB and hook load at which buckling starts, the
//!   buckling-limit curve of the drag chart;
//! - [`hot_placement_buckling`] / [`PlacementBuckling`]: whether the HOT sits in a buckled
//!   interval.
//!
//! Plain typed inputs only (mesh, wellbore, mud density, friction per element); the same for a
//! whole scenario is in `crate::analysis`.
//!
//! Units SI; loads are compressions in N (positive), except the chart curves, which are
//! tensions (negative) as the tension chart draws them. Clearance uses the pipe body OD
//! (tool joints are not in the string model).

mod assessment;
mod contact;
pub mod critical;
mod limits;
mod onset;
mod placement;

pub use assessment::{
    assess, mode_label, Assessment, BucklingInterval, BucklingKind, LockUp, LockUpRisk,
    NoClearance, NodeBuckling, HIGH_LOCK_UP_RATIO,
};
#[cfg(test)]
pub(crate) use contact::CONTACT_SOLVES;
pub use contact::{
    solve_with_buckling, ContactOptions, ContactSolution, ContactTension, HelicalContact,
};
pub use critical::{critical_loads, CriticalLoads, PipeInHole};
pub use limits::{BucklingLimits, LimitCurves};
pub use onset::{drag_chart_onsets, onset, onsets, BucklingOnset, OnsetCurves, Onsets};
pub use placement::{hot_placement_buckling, PlacementBuckling};
