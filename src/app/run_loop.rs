//! The frame's clock: advancing the live run and the study by the frame's share of wall
//! time, following the address bar, saving a requested screenshot, publishing the status
//! and asking for the next frame.

use super::i18n::{files::Files, learn::L, num};
use super::learn;
use super::state::Speed;
use super::{
    export, parse_permalink, permalink, platform, KiteApp, StatusKey, Tab, MAX_BUDGET_CAP_MS,
    MAX_BUDGET_MS, STUDY_FRONT_BUDGET_MS,
};
use std::time::Duration;
use web_time::Instant;

impl KiteApp {
    /// Advance the live run by the speed's share of the elapsed wall time (or for the frame
    /// budget at "max"), and the study if one runs.
    pub(crate) fn simulate(&mut self, now: Instant) {
        let dt_wall = self
            .last_frame
            .map_or(0.0, |t| now.duration_since(t).as_secs_f64())
            .min(0.1);
        self.last_frame = Some(now);
        let dt = self.run.params().sim.dt_s;
        // While the study runs on its own tab it gets most of the frame; the live flight
        // waits (it stays paused where it was and resumes on the Flight tab).
        let study_in_front = self.study.state.is_running() && self.tab == Tab::Study;
        // So does a sweep on the Explore tab.
        let sweep_in_front = self.explore.is_running() && self.tab == Tab::Explore;
        let play =
            self.running && self.run.crashed().is_none() && !study_in_front && !sweep_in_front;
        if let Some(why) = self.run.poll() {
            self.flash(format!("{why}."));
            self.worker_restarts += 1;
            self.restart(Files::WorkerStopped.t().into());
        }
        if self.run.in_worker() {
            // The worker steps; this thread only tells it how much.
            if !play {
                self.run.set_free(false);
            } else if self.speed == Speed::Max {
                self.run.set_free(true);
            } else {
                self.run.set_free(false);
                let f = self.speed.factor().unwrap_or(1.0);
                self.step_debt += f * dt_wall / dt;
                let n = self.step_debt.floor();
                self.step_debt -= n;
                // Could not keep up: drop the backlog instead of spiralling.
                if (self.run.backlog() as f64) < 0.25 * f / dt {
                    self.run.advance(n as u64, || true);
                }
            }
        } else if play {
            let budget_ms = if self.study.state.is_running() || self.explore.is_running() {
                4.0
            } else if self.speed == Speed::Max {
                self.max_budget_ms(dt_wall)
            } else {
                // Multiples of real time: a cap so a slow machine stays responsive.
                MAX_BUDGET_MS + 2.0
            };
            let deadline = now + Duration::from_secs_f64(budget_ms / 1e3);
            let max_steps = match self.speed.factor() {
                Some(f) => {
                    self.step_debt += f * dt_wall / dt;
                    let n = self.step_debt.floor();
                    self.step_debt -= n;
                    n as u64
                }
                None => u64::MAX,
            };
            let steps = self.run.advance(max_steps, || Instant::now() >= deadline);
            if steps < max_steps && self.speed.factor().is_some() {
                // Could not keep up: drop the backlog instead of spiralling.
                self.step_debt = 0.0;
            }
        }
        if let Some(c) = self.run.crashed() {
            if self.running {
                self.running = false;
                self.notice = Some((
                    Files::Crashed.fill(&[
                        ("t", &num(c.time_s, 1)),
                        ("reason", &super::i18n::crash::reason_text(c)),
                    ]),
                    now + Duration::from_secs(3600),
                ));
            }
        }
        if self.study.state.is_running() {
            let budget = if study_in_front {
                STUDY_FRONT_BUDGET_MS
            } else if self.running && self.speed == Speed::Max {
                6.0
            } else {
                MAX_BUDGET_MS
            };
            self.study.advance(budget);
        }
        if self.explore.is_running() {
            let budget = if sweep_in_front {
                STUDY_FRONT_BUDGET_MS
            } else {
                MAX_BUDGET_MS
            };
            self.explore.advance(budget);
        }
        let progress = self.run.take_progress_s();
        self.meter.tick(now, progress);
        if let Some((_, until)) = &self.notice {
            if now >= *until {
                self.notice = None;
            }
        }
        if let Some((_, until)) = &self.message {
            if now >= *until {
                self.message = None;
            }
        }
    }

    /// The simulation budget of a frame at "max": at least [`MAX_BUDGET_MS`]; grown (up to
    /// [`MAX_BUDGET_CAP_MS`]) while frames come faster than 30 per second and shrunk when they
    /// come slower, so "max" uses the time a 30 fps frame leaves.
    fn max_budget_ms(&mut self, dt_wall: f64) -> f64 {
        if dt_wall > 0.0 {
            self.frame_interval_ms += 0.2 * (dt_wall * 1e3 - self.frame_interval_ms);
        }
        if self.frame_interval_ms < 31.0 {
            self.max_budget_ms += 0.5;
        } else if self.frame_interval_ms > 35.0 {
            self.max_budget_ms -= 1.0;
        }
        self.max_budget_ms = self.max_budget_ms.clamp(MAX_BUDGET_MS, MAX_BUDGET_CAP_MS);
        self.max_budget_ms
    }

    /// Follow edits of the address bar's hash (checked twice a second).
    pub(crate) fn poll_url(&mut self, now: Instant) {
        if now.duration_since(self.last_hash_poll) < Duration::from_millis(500) {
            return;
        }
        self.last_hash_poll = now;
        let h = platform::read_hash();
        if cfg!(target_arch = "wasm32") && h != self.url_hash {
            self.url_hash = h.clone();
            let (lesson, h, lesson_warning) = permalink::split_lesson(&h, learn::STEP_COUNT);
            if lesson.is_some() {
                // A lesson link sets the app up itself (from the defaults).
                self.open_lesson(lesson);
                return;
            }
            let (tab, rest, view_warning) = permalink::split_view(&h);
            let (rest, sweep, sweep_warnings) = permalink::split_sweep(&rest);
            let (p, mut w) = parse_permalink(&rest);
            w.extend(view_warning);
            w.extend(sweep_warnings);
            w.extend(
                lesson_warning
                    .map(|v| L::BadLesson.fill(&[("value", &v), ("max", &learn::STEP_COUNT)])),
            );
            self.warnings = w;
            self.tab = tab.unwrap_or(if sweep.is_some() {
                Tab::Explore
            } else {
                Tab::Flight
            });
            if let Some(spec) = &sweep {
                self.explore.load_link(&p, spec);
                self.explore.start(&p);
            }
            self.replace_params(p, Files::LinkChanged.t().into(), false);
        }
    }

    pub(crate) fn poll_screenshot(&mut self) {
        if !self.screenshot_pending {
            return;
        }
        let img = self.screenshot.lock().ok().and_then(|mut s| s.take());
        if let Some(img) = img {
            self.screenshot_pending = false;
            let png = export::screenshot_png(&img);
            self.save("kiteloop-view.png", "image/png", &png);
        }
    }

    /// Write the status element about four times a second, and at once when the run's
    /// state (playing, crashed, direction, warnings, restarts, tab) changes.
    pub(crate) fn publish_status(&mut self, now: Instant) {
        let key: StatusKey = (
            self.running,
            self.run.crashed().is_some(),
            self.params.path.direction,
            self.warnings.len(),
            self.restarts,
            self.tab,
        );
        let due = match &self.last_status {
            None => true,
            Some((t, k)) => now.duration_since(*t) >= Duration::from_millis(250) || *k != key,
        };
        if due {
            let json = serde_json::to_string(&self.status()).expect("the status serialises");
            platform::publish_status(&self.status_text(), &json);
            self.last_status = Some((now, key));
        }
    }

    /// Ask for the next frame: at once while something moves, four times a second while a
    /// batch's workers compute in front, else twice a second (input repaints at once).
    pub(crate) fn request_repaint(&self, ctx: &egui::Context) {
        let study = &self.study.state;
        let study_in_workers_in_front = (study.in_workers() && self.tab == Tab::Study)
            || (self.explore.in_workers() && self.tab == Tab::Explore);
        if study_in_workers_in_front && !self.screenshot_pending {
            // The workers compute; the page only shows progress and the rows as they come.
            // Four frames a second leave the drawing's CPU (software WebGL: ~50 ms a frame
            // of the Explore tab) to them; input still repaints at once.
            ctx.request_repaint_after(Duration::from_millis(250));
        } else if self.running
            || study.is_running()
            || self.explore.is_running()
            || self.screenshot_pending
        {
            ctx.request_repaint();
        } else {
            ctx.request_repaint_after(Duration::from_millis(500));
        }
    }
}
