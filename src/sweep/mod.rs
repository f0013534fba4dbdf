//! Parameter sweeps (issue 5): a full-factorial or listed grid of HOT settings and friction
//! schemes, evaluated in parallel with the reduced run, one JSON-lines row per point.
//!
//! - [`Grid`]: the points in a canonical order, each with a stable index and `point_id`.
//! - [`Shard`]: `K/N` takes the points with `index mod N = K − 1`; N must divide the grid.
//! - [`SweepPlan`] + [`run_sweep`]: evaluate a shard, appending complete lines in point order
//!   (the longest finished prefix), so the file content does not depend on the thread count
//!   and a killed sweep keeps every row already written; `resume` skips them.
//! - [`SweepFile`]: read a sweep file back (a partial last line from a hard kill is dropped).
//! - [`merge`]: join shard files, checking scenario and grid, reporting missing and duplicate
//!   points.
//! - [`trend`]: a history of merged-sweep summaries (the DR trend chart drawn from it is
//!   [`crate::pages::trend`]).
//!
//! File format: line 1 is a [`SweepHeader`] object (`"hotadvisor_sweep": 1`), then one
//! [`SweepRow`] object per line. No timestamps or timings are stored, so equal inputs give
//! byte-identical files.

mod error;
mod file;
mod grid;
mod header;
mod merge;
mod points_file;
mod row;
mod run;
mod shard;
pub mod trend;

pub use error::{SweepError, SweepInput};
pub use file::{SweepFile, SweepLine};
pub use grid::{Grid, SweepPoint};
pub use header::{RunLength, SweepHeader};
pub use merge::{index_ranges, merge, Merged};
pub use row::{csv_text, SweepRow};
pub use run::{run_sweep, SweepOutcome, SweepPlan};
pub use shard::Shard;
