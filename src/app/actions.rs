//! Applying the queued [`Action`]s: parameter changes (validated, then the run restarts and
//! the URL follows), time controls, exports and imports, the study.

use super::state::LiveRun;
use super::study_view::Study;
use super::{export, i18n, permalink, platform, Action, ExportKind, KiteApp, Tab, STEP_S};
use crate::sim::{keys, Params};
use i18n::controls::Ctl;
use std::time::Duration;
use web_time::Instant;

impl KiteApp {
    pub(crate) fn apply(&mut self, ctx: &egui::Context, a: Action) {
        match a {
            Action::Set(key, v) => {
                let mut p = self.params.clone();
                if let Err(e) = keys::set(&mut p, key, v) {
                    self.flash(Ctl::NotApplied.fill(&[("error", &e)]));
                    return;
                }
                if let Err(e) = keys::validate(&p) {
                    self.flash(Ctl::NotApplied.fill(&[("error", &e)]));
                    return;
                }
                self.replace_params(p, Ctl::KeyChanged.fill(&[("key", &key)]), true);
            }
            Action::SetMany(changes, why) => {
                let mut p = self.params.clone();
                for (key, v) in changes {
                    if let Err(e) = keys::set(&mut p, key, v) {
                        self.flash(Ctl::NotApplied.fill(&[("error", &e)]));
                        return;
                    }
                }
                if let Err(e) = keys::validate(&p) {
                    self.flash(Ctl::NotApplied.fill(&[("error", &e)]));
                    return;
                }
                self.replace_params(p, why, true);
            }
            Action::Replace(p, why) => self.replace_params(*p, why, true),
            Action::Restart => self.restart(Ctl::WhyRestart.t().into()),
            Action::ResetAll => {
                self.warnings.clear();
                self.speed = super::DEFAULT_SPEED;
                self.flight.reset();
                self.running = true;
                self.replace_params(Params::default(), Ctl::ResetAll.t().into(), true);
            }
            Action::TogglePause => {
                if self.run.crashed().is_none() {
                    self.running = !self.running;
                    self.step_debt = 0.0;
                    if !self.running {
                        self.run.pause();
                    }
                }
            }
            Action::Step => {
                if !self.running && self.run.crashed().is_none() {
                    let n = (STEP_S / self.run.params().sim.dt_s).round() as u64;
                    self.run.advance(n, || false);
                }
            }
            Action::Speed(s) => {
                self.speed = s;
                self.step_debt = 0.0;
            }
            Action::CopyLink => {
                // The Explore form may have changed since the link was last written.
                self.hash = self.link_hash();
                let msg = platform::copy_text(ctx, &platform::link_for(&self.hash));
                self.flash(msg);
            }
            Action::Export(kind) => self.export(ctx, kind),
            Action::StartStudy => {
                if self.study.start() {
                    self.tab = Tab::Study;
                }
            }
            Action::CancelStudy => {
                self.study.state = Study::Idle;
                self.flash(Ctl::StudyCancelled.t().into());
            }
            Action::StartSweep => {
                self.set_tab(Tab::Explore);
                if self.explore.start(&self.params) {
                    // The address bar holds the sweep, so a reload or a copied link runs it.
                    self.write_url();
                    self.flash(Ctl::SweepStarted.t().into());
                }
            }
            Action::CancelSweep => {
                self.explore.cancel();
                self.flash(Ctl::SweepCancelled.t().into());
            }
            Action::FlyThis(p) => {
                self.replace_params(*p, Ctl::WhyFlyThis.t().into(), true);
                self.set_tab(Tab::Flight);
            }
            Action::DismissWarnings => self.warnings.clear(),
            Action::SetTab(t) => self.set_tab(t),
            Action::Lesson(step) => self.open_lesson(step),
            Action::ToggleLearn => {
                let step = (!self.learn.open).then(super::learn::remembered_step);
                self.open_lesson(step);
            }
            Action::LessonStep(d) => {
                let next = self.learn.step as i64 + i64::from(d);
                if self.learn.open && (0..super::learn::STEP_COUNT as i64).contains(&next) {
                    self.open_lesson(Some(next as usize));
                }
            }
            Action::SetLang(lang) => {
                self.lang = lang;
                i18n::set_lang(lang);
                platform::set_document_lang(lang.code());
                platform::save_pref("lang", lang.code());
            }
            Action::SetCompareBaselines(on) => {
                self.compare.show_baselines = on;
                self.restart(Ctl::WhyBaselines.t().into());
            }
            Action::SetDark(dark) => {
                self.dark = dark;
                platform::save_pref("theme", if dark { "dark" } else { "light" });
            }
            Action::ShowShortcuts(on) => self.shortcuts_open = on,
            Action::BackToLastGood => {
                let p = self.last_good.best(&self.params).clone();
                self.replace_params(p, Ctl::WhyBack.t().into(), true);
            }
            Action::SetProjector(on) => {
                self.projector = on;
                platform::save_pref("projector", if on { "on" } else { "off" });
            }
        }
    }

    pub(crate) fn replace_params(&mut self, p: Params, why: String, write_url: bool) {
        self.params = p;
        self.restart(why);
        self.hash = self.link_hash();
        if self.hash.len() > permalink::MAX_HASH_LEN {
            self.flash(
                Ctl::LinkLong.fill(&[("n", &self.hash.len()), ("max", &permalink::MAX_HASH_LEN)]),
            );
        }
        if write_url {
            self.write_url();
        }
    }

    /// Write the current permalink to the address bar.
    pub(crate) fn write_url(&mut self) {
        self.hash = self.link_hash();
        platform::write_hash(&self.hash);
        self.url_hash = if self.hash.is_empty() {
            String::new()
        } else {
            format!("#{}", self.hash)
        };
    }

    /// Show tab `t`; if it flies other runs than the current ones, they start now.
    pub(crate) fn set_tab(&mut self, t: Tab) {
        if self.tab == t {
            return;
        }
        self.tab = t;
        let runs = self.live_runs();
        if !self.run.flies(&runs) {
            self.restart(Ctl::WhyTab.fill(&[("tab", &t.label(false))]));
        }
        self.write_url();
    }

    pub(crate) fn restart(&mut self, why: String) {
        match LiveRun::of_runs(&self.live_runs()) {
            Ok(r) => {
                if self.run.crashed().is_some() {
                    self.running = true;
                }
                self.run = r;
            }
            Err(e) => {
                self.flash(Ctl::CouldNotRestart.fill(&[("error", &e)]));
                return;
            }
        }
        self.restarts += 1;
        self.step_debt = 0.0;
        self.notice = Some((
            Ctl::Restarted.fill(&[("why", &why), ("t", &i18n::num(self.run.discard_s(), 0))]),
            Instant::now() + Duration::from_secs(8),
        ));
    }

    pub(crate) fn flash(&mut self, msg: String) {
        self.message = Some((msg, Instant::now() + Duration::from_secs(6)));
    }

    pub(crate) fn save(&mut self, name: &str, mime: &str, bytes: &[u8]) {
        let msg = match platform::save_file(name, mime, bytes) {
            Ok(m) | Err(m) => m,
        };
        self.flash(msg);
    }

    pub(crate) fn export(&mut self, ctx: &egui::Context, kind: ExportKind) {
        match kind {
            ExportKind::ConfigJson => {
                let s = export::config_json(&self.params);
                self.save("kiteloop-config.json", "application/json", s.as_bytes());
            }
            ExportKind::WindowCsv => {
                let s = export::window_csv(&self.run.run(0).series);
                self.save("kiteloop-window.csv", "text/csv", s.as_bytes());
            }
            ExportKind::PhaseCsv => {
                let run = &self.run;
                let s = export::live_phase_csv(
                    (run.params().model.as_str(), &run.run(0).avg.curve),
                    (
                        run.baseline().params().model.as_str(),
                        &run.run(1).avg.curve,
                    ),
                );
                self.save("kiteloop-phase.csv", "text/csv", s.as_bytes());
            }
            ExportKind::Png => {
                let slot = self.screenshot.clone();
                let repaint = ctx.clone();
                ctx.request_screenshot(move |img| {
                    if let Ok(mut s) = slot.lock() {
                        *s = Some(img);
                    }
                    repaint.request_repaint();
                });
                self.screenshot_pending = true;
            }
            ExportKind::SweepCsv | ExportKind::SweepJson => {
                let Some(run) = &self.explore.run else {
                    self.flash(Ctl::SweepFirst.t().into());
                    return;
                };
                let (name, mime, s) = if kind == ExportKind::SweepCsv {
                    let rows: Vec<_> = run.rows().cloned().collect();
                    let csv = crate::sim::sweep::rows_csv(run.keys(), &rows);
                    ("kiteloop-sweep.csv", "text/csv", csv)
                } else {
                    let json = serde_json::to_string_pretty(&run.report()).expect("serialises");
                    ("kiteloop-sweep.json", "application/json", json)
                };
                self.save(name, mime, s.as_bytes());
            }
            ExportKind::StudyCsv | ExportKind::StudyJson => {
                let Study::Done(d) = &self.study.state else {
                    self.flash(Ctl::StudyFirst.t().into());
                    return;
                };
                let (name, mime, s) = if kind == ExportKind::StudyCsv {
                    (
                        "kiteloop-study-curves.csv",
                        "text/csv",
                        export::study_csv(&d.result),
                    )
                } else {
                    (
                        "kiteloop-study.json",
                        "application/json",
                        export::study_json(&d.result),
                    )
                };
                self.save(name, mime, s.as_bytes());
            }
        }
    }
}
