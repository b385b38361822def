//! The frame's clock: advancing the live runs and the tabs' jobs by the frame's share of
//! wall time, noting the settings that flew, and asking for the next frame. Each function
//! takes only the parts of the app it reads or moves, so the frame (`shell/mod.rs`) shows
//! the order of a frame in a dozen lines.

use super::pipeline::Pipeline;
use super::registry::Registry;
use super::state::AppState;
use crate::app::engine::live::LiveRun;
use crate::app::engine::live::WorkerLost;
use crate::app::engine::meter::Meter;
use crate::app::i18n::{controls::Ctl, files::Files, num};
use crate::app::tab::{MAX_BUDGET_MS, STUDY_FRONT_BUDGET_MS};
use std::time::Duration;
use web_time::Instant;

/// Advance the live runs by the speed's share of the elapsed wall time (or for the frame
/// budget at "max"), and the tabs' jobs. Returns why the showing run lost its worker, if it
/// did this frame (the shell then restarts it and says so).
pub(crate) fn simulate(
    runs: &mut Pipeline,
    tabs: &mut Registry,
    state: &mut AppState,
    meter: &mut Meter,
    now: Instant,
) -> Option<WorkerLost> {
    // A job on the showing tab gets most of the frame; the live runs wait (they stay
    // where they were and resume when it is done or another tab shows).
    let front = tabs.current().progress().is_some();
    let busy = tabs.iter().any(|t| t.progress().is_some());
    let stepped = runs.simulate(now, front, busy);
    if stepped.crashed {
        if let Some(c) = runs.live().crashed() {
            let reason = crate::app::i18n::crash::reason_text(c);
            let msg = Files::Crashed.fill(&[("t", &num(c.time_s, 1)), ("reason", &reason)]);
            state.notify(msg, 3600);
        }
    }
    let background = if runs.running && runs.speed.factor().is_none() {
        6.0
    } else {
        MAX_BUDGET_MS
    };
    let current = tabs.current_key();
    for t in tabs.iter_mut() {
        if t.progress().is_some() {
            let shows = t.key() == current;
            let budget = if shows {
                STUDY_FRONT_BUDGET_MS
            } else {
                background
            };
            t.advance(budget, shows);
        }
    }
    // A tab that runs batch jobs shows: start its workers before its first job.
    if tabs.current().runs_jobs() {
        crate::app::engine::job::warm_pool();
    }
    let progress = runs.live_mut().take_progress_s();
    meter.tick(now, progress);
    state.expire(now);
    stepped.worker_lost
}

/// Ask for the next frame: at once while something moves, twice a second while a tab's
/// job computes in workers in front (and at once when its last result arrives), else
/// twice a second (input repaints at once).
pub(crate) fn request_repaint(
    ctx: &egui::Context,
    tabs: &Registry,
    running: bool,
    screenshot_pending: bool,
) {
    let in_workers = tabs.current().work().is_some_and(|w| w.in_workers);
    if in_workers && !screenshot_pending {
        // The workers compute; the page only shows progress and the rows as they come.
        // Two frames a second leave the drawing's CPU (software WebGL: ~50 ms a frame
        // of the Explore tab) to them; input still repaints at once, and the pool wakes
        // the page when a job's last result arrives.
        ctx.request_repaint_after(Duration::from_millis(500));
    } else if running || tabs.iter().any(|t| t.progress().is_some()) || screenshot_pending {
        ctx.request_repaint();
    } else {
        ctx.request_repaint_after(Duration::from_millis(500));
    }
}

/// Fire the IEC operating gust in the live run now; what to say about it: it peaks
/// 0.74 V_gust above the mean wind halfway through its 10.5 s (or why it cannot fire).
pub(crate) fn gust_now(run: &mut LiveRun) -> String {
    let v = run.params().wind.gust_speed_m_s;
    if v == 0.0 || run.crashed().is_some() {
        return Ctl::GustNowOff.t().into();
    }
    let rise = num(0.74 * v, 1);
    match run.fire_gust() {
        Some(t) => Ctl::GustFired.fill(&[("t", &num(t, 1)), ("rise", &rise)]),
        None => Ctl::GustFiredNow.fill(&[("rise", &rise)]),
    }
}

/// Check the showing run against the link's challenge (see [`crate::sim::challenge`]), and
/// note the first tab's run: settings that completed an averaged loop are good until
/// they crash. Other tabs fly other runs (Compare flies both directions), so only the
/// first tab's run speaks for the user's parameters.
pub(crate) fn track_last_good(state: &mut AppState, tabs: &Registry, runs: &Pipeline) {
    if let Some(a) = &mut state.challenge {
        a.track(super::challenge::facts(runs.live()));
    }
    let home = tabs.home_runs(&state.params);
    let Some(run) = runs.find(&home) else {
        return;
    };
    if run.crashed().is_some() {
        state.last_good.crashed(&state.params);
    } else if run.run(0).avg.cycles() >= 1 {
        state.last_good.flew(&state.params);
    }
}

#[cfg(test)]
mod tests {
    use crate::app::engine::heartbeat::Replaced;
    use crate::app::i18n::{files::Files, Lang};
    use crate::app::shell::KiteApp;

    #[test]
    fn a_replaced_worker_keeps_the_run_and_the_status_says_why() {
        let mut app = KiteApp::default();
        let s = app.status_json();
        assert!(s["worker_replaced_reason"].is_null());
        assert!(s["resumed_from_s"].is_null());
        assert_eq!(s["worker_restarts"], 0);
        assert_eq!(s["hidden_s"], 0.0);
        let restarts = app.runs.restarts;
        app.runs.live_mut().advance(40_000, || false);
        let (t, loops) = (
            app.runs.live().output().time_s,
            app.runs.live().run(0).avg.cycles(),
        );
        assert!(loops >= 1, "loops averaged before the loss");
        let lost = app.runs.live_mut().replace_worker(Replaced::Stalled);
        app.worker_replaced(lost);
        let s = app.status_json();
        assert_eq!(s["worker_replaced_reason"], "stalled");
        assert_eq!(s["worker_restarts"], 1);
        assert_eq!(s["resumed_from_s"], app.runs.live().sim().time());
        assert_eq!(app.runs.restarts, restarts, "not restarted");
        let live = app.runs.live();
        assert_eq!((live.output().time_s, live.run(0).avg.cycles()), (t, loops));
        let said = Files::WorkerStopped.fill(&[("t", &"40")]);
        assert_eq!(app.state.message.as_ref().unwrap().0, said);
        assert_eq!(app.state.notice.as_ref().unwrap().0, said);
        let lost = app.runs.live_mut().replace_worker(Replaced::Crashed);
        app.worker_replaced(lost);
        let s = app.status_json();
        assert_eq!(s["worker_replaced_reason"], "crashed");
        assert_eq!(s["worker_restarts"], 2);
    }

    #[test]
    fn a_replaced_worker_is_said_in_one_short_sentence_in_both_languages() {
        for lang in Lang::ALL {
            for f in [Files::WorkerStopped, Files::WorkerCrashed] {
                // An hour and a half in: the longest time a class will see.
                let t = f.text_in(lang).replace("{t}", "5400");
                assert!(t.chars().count() <= 80, "{} chars: {t}", t.chars().count());
                assert_eq!(t.matches(['.', '!', '?']).count(), 1, "one sentence: {t}");
                assert!(t.ends_with('.'), "{t}");
            }
        }
    }
}
