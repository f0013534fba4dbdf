//! hotadvisor: hydraulic oscillator tool (HOT, "agitator") placement and tuning for slide
//! drilling, from a hybrid-friction axial drillstring model.
//!
//! The data flow (see README): scenario file → [`scenario::Scenario`] (validated, SI) →
//! [`analysis`] (the scenario turned into the physics modules' plain inputs) →
//! [`survey::Survey`] and [`string::Section`]s → [`string::Mesh`] → [`statics`] (tension and
//! normal force) → [`dynamics`] (explicit time stepping with a friction scheme) → metrics →
//! [`modal`] and constraints → [`optimize`] → [`pages`] (one per command, built from the
//! widgets of [`report`]).
//!
//! The command line (flags, progress bars, Ctrl-C, exit codes) is the `hotadvisor` binary's,
//! not the library's: see `docs/architecture.md` for the layers.
//!
//! Equation and section numbers in doc comments refer to `MODEL.md`.

// Error values carry what a message needs (file, line, column, the value as written, what was
// expected); they are built only on the failure path of reading an input, never in the time
// stepping, so their size costs nothing where speed matters.
#![allow(clippy::result_large_err)]

pub mod analysis;
pub mod bench;
pub mod buckling;
pub mod calibrate;
pub mod compare;
pub mod dynamics;
pub mod friction;
pub mod hydraulics;
pub mod import;
pub mod input_file;
pub mod job;
pub mod limits;
pub mod measured;
pub mod modal;
pub mod monitor;
pub mod optimize;
pub mod output;
pub mod pages;
pub mod plan;
pub mod report;
pub mod rng;
pub mod scenario;
pub mod solve;
pub mod statics;
pub mod string;
pub mod survey;
pub mod sweep;
pub mod table;
pub mod time;
pub mod units;
pub mod validate;
pub mod wellbore;
pub mod witsml;
