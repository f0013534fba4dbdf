//! Why a solver found no answer.

/// A failure of [`super::minimize`]: the problem was malformed or no finite cost was found.
/// The jobs map it into their own error (the fits into `CalibrationError::Optimizer`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// No starting point, or no parameter to vary.
    #[error("no starting point or no parameter")]
    NoStart,
    /// A starting point's length differs from the simplex step's.
    #[error("starting point and simplex step lengths differ")]
    LengthMismatch,
    /// Every cost the minimiser saw was non-finite.
    #[error("no finite cost found")]
    NoFiniteCost,
    /// The Nelder–Mead solver itself failed (argmin's message).
    #[error("{0}")]
    NelderMead(String),
}

impl SolveError {
    /// The method that failed, for messages ("the Nelder-Mead fit failed: ...").
    pub const METHOD: &'static str = "Nelder-Mead";
}
