//! The context every long job runs in (optimize, plan, sweep, compare, calibrate, validate):
//! one stop flag polled between units of work and one [`Observer`] told how far the job has
//! come, so a job has one signature for both whoever calls it (the CLI's progress bar and
//! Ctrl-C, a test, a library user), and one [`Termination`] saying whether it ran to the end.

use serde::{Serialize, Serializer};
use std::sync::atomic::{AtomicBool, Ordering};

/// How far a job has come: `done` units of `total` in its current `stage` (a few words:
/// "optimizing", "verifying", "sweep"). A unit is the job's own (an evaluation, a run, a
/// row, a fit).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Progress<'s> {
    /// The stage the job is in.
    pub stage: &'s str,
    /// Units done in this stage.
    pub done: usize,
    /// Units this stage has in all.
    pub total: usize,
}

/// Who watches a job's progress. Called from the job's worker threads (hence `Sync`) once per
/// unit of work, so it must be cheap. A closure taking a [`Progress`] is an observer.
pub trait Observer: Sync {
    /// The job reached `progress`.
    fn progress(&self, progress: Progress<'_>);
}

impl<F: Fn(Progress<'_>) + Sync> Observer for F {
    fn progress(&self, progress: Progress<'_>) {
        self(progress)
    }
}

/// The observer that ignores every report (tests, library users, quiet runs).
#[derive(Debug, Clone, Copy, Default)]
pub struct Quiet;

impl Observer for Quiet {
    fn progress(&self, _: Progress<'_>) {}
}

/// A job's stop flag and observer, borrowed for the job's length. `Copy` and `Sync`: rayon
/// workers poll and report through the same context.
#[derive(Clone, Copy)]
pub struct JobContext<'a> {
    stop: &'a AtomicBool,
    observer: &'a dyn Observer,
}

impl<'a> JobContext<'a> {
    /// A context polling `stop` and reporting to `observer`.
    pub fn new(stop: &'a AtomicBool, observer: &'a dyn Observer) -> Self {
        JobContext { stop, observer }
    }

    /// A context polling `stop` that reports to nobody.
    pub fn quiet(stop: &'a AtomicBool) -> Self {
        JobContext::new(stop, &Quiet)
    }

    /// Whether the job was asked to stop (once set, it stays set).
    pub fn stopped(&self) -> bool {
        self.stop.load(Ordering::SeqCst)
    }

    /// The stop flag itself, for a drilling-free solver below the jobs that polls a plain
    /// flag ([`crate::solve::search`]).
    pub fn stop_flag(&self) -> &'a AtomicBool {
        self.stop
    }

    /// Tell the observer: `done` of `total` units in `stage`.
    pub fn report(&self, stage: &str, done: usize, total: usize) {
        self.observer.progress(Progress { stage, done, total });
    }

    /// The same stop flag with another observer (a sub-job whose progress the caller maps
    /// into its own, or silences).
    pub fn observed_by<'b>(&self, observer: &'b dyn Observer) -> JobContext<'b>
    where
        'a: 'b,
    {
        JobContext::new(self.stop, observer)
    }

    /// The same stop flag, reporting to nobody.
    pub fn silenced(&self) -> JobContext<'a> {
        JobContext::quiet(self.stop)
    }

    /// How a job that ends now ended: interrupted once the flag is set.
    pub fn termination(&self) -> Termination {
        Termination::from_stopped(self.stopped())
    }
}

impl std::fmt::Debug for JobContext<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("JobContext")
            .field("stopped", &self.stopped())
            .finish_non_exhaustive()
    }
}

/// How a job ended. In JSON it is the boolean `"interrupted"` the reports have always had.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Termination {
    /// It ran to the end.
    #[default]
    Completed,
    /// The stop flag ended it early; the result holds what was done by then.
    Interrupted,
}

impl Termination {
    /// `Interrupted` when `stopped`.
    pub fn from_stopped(stopped: bool) -> Self {
        if stopped {
            Termination::Interrupted
        } else {
            Termination::Completed
        }
    }

    /// Whether the job was interrupted.
    pub fn is_interrupted(self) -> bool {
        self == Termination::Interrupted
    }
}

impl Serialize for Termination {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_bool(self.is_interrupted())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    #[test]
    fn a_context_reports_to_its_observer_and_tells_its_termination() {
        let stop = AtomicBool::new(false);
        let seen = Mutex::new(Vec::new());
        let record = |p: Progress<'_>| seen.lock().unwrap().push((p.stage.to_string(), p.done));
        let ctx = JobContext::new(&stop, &record);
        ctx.report("fitting", 1, 3);
        ctx.silenced().report("fitting", 2, 3);
        assert_eq!(ctx.termination(), Termination::Completed);
        stop.store(true, Ordering::SeqCst);
        assert!(ctx.stopped() && ctx.termination().is_interrupted());
        assert_eq!(*seen.lock().unwrap(), [("fitting".to_string(), 1)]);
    }

    #[test]
    fn termination_is_the_interrupted_boolean_in_json() {
        let json = |t: Termination| serde_json::to_string(&t).unwrap();
        assert_eq!(json(Termination::Interrupted), "true");
        assert_eq!(json(Termination::Completed), "false");
    }
}
