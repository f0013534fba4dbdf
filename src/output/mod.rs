//! The output layer: every file a command writes goes through here, below the widgets of
//! [`crate::report`] and the pages of [`crate::pages`], so a job, a page or the binary can
//! write without drawing anything.
//!
//! | file | what it is |
//! |---|---|
//! | `atomic` | one file ([`write_atomic`]), several all or none ([`write_all_atomic`]), a set in one folder ([`OutputSet`]) |
//! | `plan` | the outputs of a command checked before it works and committed together ([`OutputPlan`]) |
//! | `csv` | CSV text for numeric tables ([`csv_text`], [`csv_field`]) |
//! | `json` | `--json PATH` (a file written atomically, or `-` for stdout) |
//! | `jsonl` | append-only JSON-lines files that survive a kill ([`jsonl::JsonlFile`]) |
//! | `error` | [`OutputError`]: the path, what failed, what to do |

#![warn(missing_docs)]

mod atomic;
mod csv;
mod error;
mod json;
pub mod jsonl;
mod plan;

pub use atomic::{write_all_atomic, write_atomic, OutputSet};
pub use csv::{csv_field, csv_text};
pub use error::OutputError;
pub use json::{json_text, write_json_to};
pub use plan::{OutputFile, OutputPlan};
