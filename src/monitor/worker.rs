//! The worker beside the reader (`monitor --follow`, issue 33 item 4): the refit of the tool's
//! effect and the plan update with its re-plan run on one thread while the reader goes on
//! reading the log.
//!
//! **Decisions**: one worker thread, holding at most one waiting job of each kind; a fit
//! runs before a waiting plan update (the update uses the learned value). A newer job
//! supersedes an older one of its kind: a waiting one is replaced, a running one is cancelled
//! through its stop flag (the search's and the fit's [`JobContext`] stop, polled between
//! rounds of runs) and its result discarded; [`WorkerHandle::superseded`] counts both. The
//! reader takes the finished results between its polls ([`WorkerHandle::drain`]).

use super::engine::{Monitor, MonitorJob};
use super::hot_learning::{fit_state, HotLearningState};
use super::plan_update::{plan_update, PlanUpdate};
use crate::job::JobContext;
use crate::scenario::Scenario;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::{Condvar, Mutex};

/// A finished job.
#[derive(Debug)]
pub enum Done {
    /// The fit of the first `n` slides.
    Fit(usize, HotLearningState),
    /// A plan update.
    Plan(Box<PlanUpdate>),
}

#[derive(Default)]
struct Slots {
    fit: Option<MonitorJob>,
    plan: Option<MonitorJob>,
    running_fit: bool,
    running_plan: bool,
    closing: bool,
}

/// What the reader and the worker share.
pub struct WorkerHandle {
    slots: Mutex<Slots>,
    wake: Condvar,
    cancel_fit: AtomicBool,
    cancel_plan: AtomicBool,
    superseded: AtomicUsize,
    finished: Mutex<Receiver<Done>>,
}

impl WorkerHandle {
    /// Hands `jobs` to the worker, each superseding the waiting or running one of its kind.
    pub fn post(&self, jobs: Vec<MonitorJob>) {
        if jobs.is_empty() {
            return;
        }
        let mut guard = self.slots.lock().expect("worker slots");
        let slots = &mut *guard;
        for job in jobs {
            let fit = matches!(job, MonitorJob::Fit(..));
            let (slot, running, cancel) = if fit {
                (&mut slots.fit, slots.running_fit, &self.cancel_fit)
            } else {
                (&mut slots.plan, slots.running_plan, &self.cancel_plan)
            };
            if slot.replace(job).is_some() {
                self.superseded.fetch_add(1, Ordering::SeqCst);
            }
            if running {
                cancel.store(true, Ordering::SeqCst);
            }
        }
        self.wake.notify_all();
    }

    /// The results finished since the last call, in the order they finished.
    pub fn drain(&self) -> Vec<Done> {
        self.finished
            .lock()
            .expect("worker results")
            .try_iter()
            .collect()
    }

    /// Records the finished results into `m`.
    pub fn apply(&self, m: &mut Monitor) {
        for done in self.drain() {
            match done {
                Done::Fit(n, state) => m.record_fit(n, state),
                Done::Plan(update) => m.record_update(*update),
            }
        }
    }

    /// Whether a job is waiting or running.
    pub fn busy(&self) -> bool {
        let s = self.slots.lock().expect("worker slots");
        s.fit.is_some() || s.plan.is_some() || s.running_fit || s.running_plan
    }

    /// Jobs superseded by a newer one of their kind (replaced waiting, or cancelled running).
    pub fn superseded(&self) -> usize {
        self.superseded.load(Ordering::SeqCst)
    }

    fn next(&self) -> Option<MonitorJob> {
        let mut s = self.slots.lock().expect("worker slots");
        loop {
            if s.closing {
                return None;
            }
            if let Some(job) = s.fit.take() {
                s.running_fit = true;
                self.cancel_fit.store(false, Ordering::SeqCst);
                return Some(job);
            }
            if let Some(job) = s.plan.take() {
                s.running_plan = true;
                self.cancel_plan.store(false, Ordering::SeqCst);
                return Some(job);
            }
            s = self.wake.wait(s).expect("worker slots");
        }
    }

    /// Runs the worker's loop until closed: each job with its kind's cancel flag as the stop.
    fn work(&self, scenario: &Scenario, results: Sender<Done>) {
        while let Some(job) = self.next() {
            let (done, cancel) = match &job {
                MonitorJob::Fit(unknown, slides) => {
                    let ctx = JobContext::quiet(&self.cancel_fit);
                    let state = fit_state(scenario, *unknown, slides, &ctx);
                    (Done::Fit(slides.len(), state), &self.cancel_fit)
                }
                MonitorJob::Plan(request) => {
                    let ctx = JobContext::quiet(&self.cancel_plan);
                    let update = plan_update(scenario, request, &ctx);
                    (Done::Plan(Box::new(update)), &self.cancel_plan)
                }
            };
            let mut s = self.slots.lock().expect("worker slots");
            s.running_fit = false;
            s.running_plan = false;
            if cancel.load(Ordering::SeqCst) {
                if !s.closing {
                    self.superseded.fetch_add(1, Ordering::SeqCst);
                }
            } else {
                // The reader may have gone: nothing to do with the result then.
                let _ = results.send(done);
            }
        }
    }

    fn close(&self) {
        let mut s = self.slots.lock().unwrap_or_else(|e| e.into_inner());
        s.closing = true;
        self.cancel_fit.store(true, Ordering::SeqCst);
        self.cancel_plan.store(true, Ordering::SeqCst);
        self.wake.notify_all();
    }
}

/// Runs `reader` with a worker thread for `scenario`'s slow steps beside it; when `reader`
/// returns, the worker's running job is cancelled and the thread joined.
pub fn with_worker<R>(scenario: &Scenario, reader: impl FnOnce(&WorkerHandle) -> R) -> R {
    let (send, receive) = channel();
    let handle = WorkerHandle {
        slots: Mutex::new(Slots::default()),
        wake: Condvar::new(),
        cancel_fit: AtomicBool::new(false),
        cancel_plan: AtomicBool::new(false),
        superseded: AtomicUsize::new(0),
        finished: Mutex::new(receive),
    };
    std::thread::scope(|scope| {
        let worker = &handle;
        scope.spawn(move || worker.work(scenario, send));
        // Closed however the reader ends (a panic too), so the scope's join never waits on
        // a worker asleep for work.
        let _close = CloseOnDrop(&handle);
        reader(&handle)
    })
}

struct CloseOnDrop<'a>(&'a WorkerHandle);

impl Drop for CloseOnDrop<'_> {
    fn drop(&mut self) {
        self.0.close();
    }
}
