//! Friction calibration: fitting the friction laws of MODEL.md Section 6 to the lab tables of
//! Section 12.
//!
//! - [`read_sliding_lab`] / [`read_vibration_lab`] (and `parse_*`): the two lab tables.
//! - [`fit_dieterich_ruina`]: the D-R steady-state law on the steady-sliding table.
//! - [`fit_empirical`]: the empirical power law `k·ξ^c` on the vibration table.
//! - [`fit_dahl`]: the Dahl pre-sliding distance δ0 (and optionally μ0) on the vibration
//!   table, by simulating each lab test.
//! - [`fit_friction_factor`]: the Coulomb friction factor (one, or cased and open hole) from
//!   measured hook loads against bit depth (MODEL.md Section 4).
//! - [`fit_hot`]: the tool's effect (δ0, or a factor on its force) learned from slide
//!   readings with a WOB (MODEL.md 16.1), a job taking a `JobContext`.
//! - [`Soundness`]: whether a fit is a result (not at a bound, R² ≥ 0), MODEL.md 10.1.
//!
//! Every fit result is `Serialize`, gives a TOML fragment for a scenario
//! (`scenario_fragment`) and chart data (`curve`, `data_points`).

mod dahl;
mod dahl_cycle;
mod dr;
mod empirical;
mod error;
mod factor_interval;
mod fit_quality;
mod friction_factor;
pub mod hook_load_fit;
mod hook_load_operation;
mod hot_error;
mod hot_fit;
mod hot_slides;
mod lab_data;
mod serde_laws;
mod soundness;
mod toml_fragment;
pub mod trip_calibration;

pub use dahl::{fit_dahl, DahlFit, DahlFitOptions, DahlTestResult};
pub use dahl_cycle::dahl_cycle_mean_coefficient;
pub use dr::{dieterich_ruina_rmse, fit_dieterich_ruina, DrFit, DrFitOptions};
pub use empirical::{fit_empirical, EmpiricalFit};
pub use error::CalibrationError;
pub use factor_interval::{factor_intervals, unknowns_fragment, FactorInterval};
pub use fit_quality::{mean_relative_error, r_squared, rmse, sum_squared_error};
pub use friction_factor::{
    fit_friction_factor, predict_hook_load_n, FrictionFactorError, FrictionFactorFit,
    FrictionFactorPoint,
};
pub use hook_load_operation::HookLoadOperation;
pub use hot_error::HotFitError;
pub use hot_fit::{fit_hot, HotFit, HotFitOptions, SlideFit};
pub use hot_slides::{slide_drags, tool_drag, HotUnknown, SlideDrags, SlideReading, ToolDrag};
pub use lab_data::{
    parse_sliding_lab, parse_vibration_lab, read_sliding_lab, read_vibration_lab, SlidingPoint,
    VibrationPoint,
};
pub use soundness::Soundness;
