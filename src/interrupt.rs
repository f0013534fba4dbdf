//! Clean interruption of long runs (sweeps, the optimizer): Ctrl-C (SIGINT) and SIGTERM set
//! a process-wide flag that workers poll between units of work, so they stop taking new work,
//! finish and write what is in flight, and the command exits with code 130.
//!
//! A second signal while the first is being honoured exits at once with code 130; files
//! written append-only with whole lines (sweep rows) then lose at most the line being written,
//! which readers detect and drop.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

/// The process-wide stop flag set by the signal handler.
static STOP: AtomicBool = AtomicBool::new(false);

/// Outcome of installing the handler (installed at most once per process).
static INSTALLED: OnceLock<Result<(), String>> = OnceLock::new();

/// Install the SIGINT/SIGTERM handler (idempotent). Fails only if another handler was already
/// installed by other code; the message says so.
pub fn install() -> Result<(), String> {
    INSTALLED
        .get_or_init(|| {
            ctrlc::set_handler(|| {
                if STOP.swap(true, Ordering::SeqCst) {
                    std::process::exit(130);
                }
            })
            .map_err(|e| format!("cannot install the Ctrl-C/SIGTERM handler: {e}"))
        })
        .clone()
}

/// The process-wide stop flag, for code that takes a `&AtomicBool` to poll.
pub fn flag() -> &'static AtomicBool {
    &STOP
}
