//! `monitor --follow`: the log polled for new rows until Ctrl-C, the refits and plan updates
//! on the worker beside the reader ([`hotadvisor::monitor::with_worker`]), and each plan
//! update printed as it arrives.

use super::common::Console;
use super::monitor::{bad_input, write_checked, Io};
use anyhow::Result;
use hotadvisor::measured::rig_log::RigLogFollower;
use hotadvisor::monitor::{Monitor, PlanUpdate, Quantities, WorkerHandle};
use hotadvisor::pages::monitor::{factor_basis, Shown};
use hotadvisor::scenario::Scenario;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

/// Polls the log every `poll` s for new rows and parts until Ctrl-C; the refits and plan
/// updates go to `worker` and their results are taken between polls, so the reader never
/// waits on a search (a newer stand supersedes one still running).
pub(super) fn follow(
    m: &mut Monitor,
    mut follower: RigLogFollower,
    poll: f64,
    io: &mut Io,
    worker: &WorkerHandle,
) -> Result<()> {
    m.advance(false, io.stop);
    worker.post(m.take_jobs());
    write_checked(io.journals, m)?;
    io.console.line("following; Ctrl-C to stop");
    let mut printed = 0;
    while !io.stop.load(Ordering::Relaxed) {
        // Sleep in short steps so Ctrl-C is honoured within 0.1 s.
        let wake = Instant::now() + Duration::from_secs_f64(poll);
        while Instant::now() < wake && !io.stop.load(Ordering::Relaxed) {
            worker.apply(m);
            printed = print_updates(io.console, m, printed);
            if let Some(server) = io.live.as_mut() {
                server.tick(m, false);
            }
            std::thread::sleep(
                Duration::from_millis(100).min(wake.saturating_duration_since(Instant::now())),
            );
        }
        let Some(update) = follower.poll().map_err(bad_input)? else {
            continue;
        };
        if let Some(note) = update.note {
            io.console.warn(note);
        }
        m.push(&update.rows, 0..update.rows.len());
        m.advance(false, io.stop);
        worker.post(m.take_jobs());
        write_checked(io.journals, m)?;
    }
    worker.apply(m);
    Ok(())
}

/// Prints the plan updates from the `printed`-th on; returns how many are printed.
pub(super) fn print_updates(console: &Console, m: &Monitor, printed: usize) -> usize {
    let q = Shown(m.scenario().display_units);
    for p in m.plan_updates.iter().skip(printed) {
        console.line(update_line(m.scenario(), p, &q));
    }
    m.plan_updates.len()
}

/// One plan update on one line, in the display units `q`: where, the factor, the tool's
/// effect used, the advice and whether it moved.
fn update_line(scenario: &Scenario, p: &PlanUpdate, q: &Shown) -> String {
    let mut line = format!(
        "  plan update at {} ({}): factor {:.3} ({}), {}",
        q.depth(p.bit_md_m),
        hotadvisor::time::format_iso8601(p.time_s),
        p.friction_factor,
        factor_basis(p.basis),
        p.hot_effect.describe()
    );
    match (&p.advice, &p.advice_note) {
        (Some(a), _) => line.push_str(&format!(
            "; re-planned: {}, worst-case DR {:.1} % ({} runs, {:.2} s)",
            a.describe_in(q),
            100.0 * a.worst_drag_reduction,
            p.replan_runs,
            p.replan_wall_s
        )),
        (None, Some(_)) => line.push_str(&format!(
            "; no re-plan: {}",
            p.advice_note_in(scenario, q).unwrap_or_default()
        )),
        (None, None) => {}
    }
    // Only an update with advice has moves (`Monitor::record_update`).
    for (mv, now) in p
        .moves
        .iter()
        .zip(std::iter::repeat(p.advice.as_ref()).flatten())
    {
        line.push_str(&format!("; {}", mv.text_in(now, q)));
    }
    if let Some(held) = p.held_note_in(q) {
        line.push_str(&format!("; {held}"));
    }
    line
}
