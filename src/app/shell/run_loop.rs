//! The frame's clock: advancing the live runs and the tabs' jobs by the frame's share of
//! wall time, following the address bar, saving a requested screenshot, publishing the
//! status and asking for the next frame.

use super::page::StatusKey;
use super::KiteApp;
use super::{link, platform};
use crate::app::engine::heartbeat::Replaced;
use crate::app::engine::live::WorkerLost;
use crate::app::formats::export;
use crate::app::i18n::{files::Files, num};
use crate::app::tab::{MAX_BUDGET_MS, STUDY_FRONT_BUDGET_MS};
use std::time::Duration;
use web_time::Instant;

impl KiteApp {
    /// The status sentence (see [`sentence::sentence`]).
    pub fn status_text(&self) -> String {
        super::sentence::sentence(self.runs.live(), self.runs.running)
    }
    /// The machine-readable state (the `data-state` attribute).
    pub fn status(&self) -> super::status::Status<'_> {
        super::status::Status::of(self)
    }
    /// The status as a JSON value (tests).
    pub fn status_json(&self) -> serde_json::Value {
        serde_json::to_value(self.status()).expect("the status serialises")
    }

    /// Advance the live runs by the speed's share of the elapsed wall time (or for the frame
    /// budget at "max"), and the tabs' jobs.
    pub(crate) fn simulate(&mut self, now: Instant) {
        // A job on the showing tab gets most of the frame; the live runs wait (they stay
        // where they were and resume when it is done or another tab shows).
        let front = self.tabs.current().progress().is_some();
        let busy = self.tabs.iter().any(|t| t.progress().is_some());
        let stepped = self.runs.simulate(now, front, busy);
        if let Some(lost) = stepped.worker_lost {
            self.worker_replaced(lost);
        }
        if stepped.crashed {
            if let Some(c) = self.runs.live().crashed() {
                let reason = crate::app::i18n::crash::reason_text(c);
                let msg = Files::Crashed.fill(&[("t", &num(c.time_s, 1)), ("reason", &reason)]);
                self.state.notify(msg, 3600);
            }
        }
        let background = if self.runs.running && self.runs.speed.factor().is_none() {
            6.0
        } else {
            MAX_BUDGET_MS
        };
        let current = self.tabs.current_key();
        for t in self.tabs.iter_mut() {
            if t.progress().is_some() {
                let shows = t.key() == current;
                t.advance(
                    if shows {
                        STUDY_FRONT_BUDGET_MS
                    } else {
                        background
                    },
                    shows,
                );
            }
        }
        // A tab that runs batch jobs shows: start its workers before its first job.
        if self.tabs.current().runs_jobs() {
            crate::app::engine::job::warm_pool();
        }
        let progress = self.runs.live_mut().take_progress_s();
        self.page.meter.tick(now, progress);
        self.state.expire(now);
    }

    /// The live run lost its worker (`engine/worker.rs` says when) and went on from its
    /// checkpoint, on a new worker or on the page (`LiveRun::replace_worker`): say so in one
    /// short sentence, in the status bar, over the view and in the text layer.
    /// Public so that the UI tests replay a replacement natively.
    pub fn worker_replaced(&mut self, lost: WorkerLost) {
        self.runs.worker_restarts += 1;
        self.runs.worker_replaced = Some(lost.why);
        self.runs.resumed_from_s = Some(lost.resumed_from_s);
        let said = match lost.why {
            Replaced::Stalled => Files::WorkerStopped,
            Replaced::Crashed => Files::WorkerCrashed,
        }
        .fill(&[("t", &num(lost.resumed_from_s, 0))]);
        self.state.notify(said.clone(), 8);
        self.state.flash(said);
    }

    /// Follow edits of the address bar's hash (checked twice a second).
    pub(crate) fn poll_url(&mut self, now: Instant) {
        if now.duration_since(self.page.last_hash_poll) < Duration::from_millis(500) {
            return;
        }
        self.page.last_hash_poll = now;
        let h = platform::read_hash();
        if cfg!(target_arch = "wasm32") && h != self.page.url_hash {
            self.page.url_hash = h.clone();
            let opened = link::read(&mut self.tabs, &h);
            if opened.lesson.is_some() {
                // A lesson link sets the app up itself (from the defaults).
                self.open_lesson(opened.lesson);
                return;
            }
            self.state.warnings = opened.warnings;
            self.tabs.show(opened.tab);
            if let Some(t) = opened.named.and_then(|k| self.tabs.get_mut(k)) {
                t.link_opened(&opened.params);
            }
            self.replace_params(opened.params, Files::LinkChanged.t().into(), false);
        }
    }

    pub(crate) fn poll_screenshot(&mut self) {
        if !self.dialogs.screenshot_pending {
            return;
        }
        let img = self
            .dialogs
            .screenshot
            .lock()
            .ok()
            .and_then(|mut s| s.take());
        if let Some(img) = img {
            self.dialogs.screenshot_pending = false;
            match export::screenshot_png(&img) {
                Ok(png) => self.save("kiteloop-view.png", "image/png", &png),
                Err(why) => {
                    let msg = crate::app::i18n::files::Files::PngFailed.fill(&[("why", &why)]);
                    self.state.flash(msg);
                }
            }
        }
    }

    /// Write the status element about four times a second, and at once when the run's
    /// state (playing, crashed, direction, warnings, restarts, tab) changes.
    pub(crate) fn publish_status(&mut self, now: Instant) {
        let key: StatusKey = (
            self.runs.running,
            self.runs.live().crashed().is_some(),
            self.state.params.path.direction,
            self.state.warnings.len(),
            self.runs.restarts,
            self.tabs.current_key(),
        );
        let due = match &self.page.last_status {
            None => true,
            Some((t, k)) => now.duration_since(*t) >= Duration::from_millis(250) || *k != key,
        };
        if due {
            let json = serde_json::to_string(&self.status()).expect("the status serialises");
            platform::publish_status(&self.status_text(), &json);
            self.page.last_status = Some((now, key));
        }
    }

    /// Ask for the next frame: at once while something moves, twice a second while a tab's
    /// job computes in workers in front (and at once when its last result arrives), else
    /// twice a second (input repaints at once).
    pub(crate) fn request_repaint(&self, ctx: &egui::Context) {
        let t = self.tabs.current();
        let pending = self.dialogs.screenshot_pending;
        if t.work().is_some_and(|w| w.in_workers) && !pending {
            // The workers compute; the page only shows progress and the rows as they come.
            // Two frames a second leave the drawing's CPU (software WebGL: ~50 ms a frame
            // of the Explore tab) to them; input still repaints at once, and the pool wakes
            // the page when a job's last result arrives.
            ctx.request_repaint_after(Duration::from_millis(500));
        } else if self.runs.running || self.tabs.iter().any(|t| t.progress().is_some()) || pending {
            ctx.request_repaint();
        } else {
            ctx.request_repaint_after(Duration::from_millis(500));
        }
    }

    /// Note the first tab's run: settings that completed an averaged loop are good until
    /// they crash. Other tabs fly other runs (Compare flies both directions), so only the
    /// first tab's run speaks for the user's parameters.
    pub(crate) fn track_last_good(&mut self) {
        let home = self.tabs.home_runs(&self.state.params);
        let Some(run) = self.runs.find(&home) else {
            return;
        };
        if run.crashed().is_some() {
            self.state.last_good.crashed(&self.state.params);
        } else if run.run(0).avg.cycles() >= 1 {
            self.state.last_good.flew(&self.state.params);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::i18n::Lang;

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
