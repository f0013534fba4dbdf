//! The drilling-free solvers, shared by the jobs: a seeded Latin-hypercube design
//! ([`latin_hypercube`]), the parallel search over the unit cube behind the optimizer and the
//! section plan ([`search`]: a Latin-hypercube start, then Nelder–Mead refinements), and the
//! least-squares tools of the lab and field fits ([`minimize`], [`linear_least_squares`]).
//!
//! A foundation: it knows nothing of drilling and uses only the other foundations (the one
//! PRNG, [`crate::rng`]). A long search polls a plain stop flag and reports evaluations done;
//! the jobs above pass their `JobContext`'s flag and turn the report into their progress.

mod design;
mod error;
mod least_squares;
mod search;

pub use design::latin_hypercube;
pub use error::SolveError;
pub use least_squares::{linear_least_squares, minimize, MinimizeOptions, Minimum};
pub use search::{search, Objective, SearchLog, SearchSettings, Trial};
