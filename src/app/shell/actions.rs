//! Applying the queued [`Action`]s: parameter changes (validated, then the run restarts and
//! the URL follows), time controls, exports and imports. An action the shell does not know
//! is offered to the tabs ([`crate::app::Tab::on_action`]): starting a tab's job, its own
//! toggles and files.

use super::import_export::export_file;
use super::learn::{remembered_step, setup, LearnPanel, STEP_COUNT};
use super::KiteApp;
use super::{link, platform};
use crate::app::engine::heartbeat::Replaced;
use crate::app::engine::live::WorkerLost;
use crate::app::formats::permalink;
use crate::app::i18n;
use crate::app::i18n::classroom::Cr;
use crate::app::i18n::controls::Ctl;
use crate::app::i18n::files::Files;
use crate::app::tab::{Action, ExportKind, File, Reply, STEP_S};
use crate::sim::Params;
use serde_json::Value;

impl KiteApp {
    pub(crate) fn apply(&mut self, ctx: &egui::Context, a: Action) {
        match a {
            Action::Set(key, v) => self.set_many(vec![(key, v)], None),
            Action::SetMany(changes, why) => self.set_many(changes, Some(why)),
            Action::Replace(p, why) => self.replace_params(*p, why, true),
            Action::Restart => self.restart(Ctl::WhyRestart.t().into()),
            Action::GustNow => {
                let said = super::run_loop::gust_now(self.runs.live_mut());
                self.state.flash(said);
            }
            Action::Steer(s) => self.runs.live_mut().set_steering(s),
            Action::ResetAll => {
                self.state.warnings.clear();
                self.runs.set_speed(crate::app::tab::DEFAULT_SPEED);
                for t in self.tabs.iter_mut() {
                    t.reset();
                }
                self.runs.running = true;
                self.replace_params(Params::default(), Ctl::ResetAll.t().into(), true);
            }
            Action::TogglePause => self.runs.set_running(!self.runs.running),
            Action::Step => self.runs.step_paused(STEP_S),
            Action::Speed(s) => self.runs.set_speed(s),
            Action::CopyLink => {
                // A tab's form may have changed since the link was last written.
                self.page.hash = self.link_hash();
                let msg = platform::copy_text(ctx, &platform::link_for(&self.page.hash));
                self.state.flash(msg);
            }
            Action::Export(kind) => self.export(ctx, kind),
            Action::FlyThis(p) => {
                // Show the first tab first, so the new parameters start its run once.
                let home = self.tabs.home();
                self.tabs.show(home);
                let why = super::state::what_changed(&self.state.params, &p);
                self.replace_params(*p, why, true);
            }
            Action::DismissWarnings => self.state.warnings.clear(),
            Action::SetTab(t) => self.set_tab(t),
            Action::WriteUrl => self.write_url(),
            Action::Flash(m) => self.state.flash(m),
            Action::Lesson(step) => self.open_lesson(step),
            Action::ToggleLearn => self.toggle_learn(),
            Action::LessonStep(d) => {
                let next = self.learn.step as i64 + i64::from(d);
                if self.learn.open && (0..super::learn::STEP_COUNT as i64).contains(&next) {
                    self.open_lesson(Some(next as usize));
                }
            }
            Action::ShowAnswer(on) => self.learn.show_answer(on),
            Action::ToggleSound if self.state.class.muted => self.state.flash(Cr::Muted.t().into()),
            Action::ToggleSound => {
                let said = self.page.access.sound.toggle();
                self.state.flash(said.into());
            }
            Action::ChallengeAnswer(on) => self.state.challenge_answer = on,
            Action::SetLang(lang) => self.state.set_lang(lang),
            Action::SetDark(dark) => self.state.set_dark(dark),
            Action::ShowShortcuts(on) => self.dialogs.shortcuts_open = on,
            Action::BackToLastGood => {
                let p = self.state.last_good.best(&self.state.params).clone();
                self.replace_params(p, Ctl::WhyBack.t().into(), true);
            }
            Action::Import(step) => {
                let dialog = &mut self.dialogs.import_export;
                if let Some(p) = dialog.step(ctx, step, &self.state.params) {
                    self.replace_params(p, Files::Imported.t().into(), true);
                }
            }
            Action::SetProjector(on) => self.state.set_projector(on),
            Action::Save(file) => self.save(&file),
            Action::Log(a) => {
                let (with, lesson) = ((&self.tabs, &self.runs, &self.state.params), self.lesson());
                let next = super::class_log::apply(&mut self.state.log, a, with, lesson);
                next.into_iter().for_each(|n| self.apply(ctx, n));
            }
            Action::OpenLink(hash) => self.follow_link(&hash),
            other => self.offer(ctx, other),
        }
    }

    /// Offer an action to the tabs (a press to the tab it names), and carry out what the
    /// one that takes it replies.
    fn offer(&mut self, ctx: &egui::Context, a: Action) {
        let params = &self.state.params;
        let named = match &a {
            Action::Press { tab, .. } => Some(*tab),
            _ => None,
        };
        let reply = self
            .tabs
            .iter_mut()
            .filter(|t| named.is_none_or(|k| k == t.key()))
            .find_map(|t| t.on_action(&a, params).map(|r| (t.key(), r)));
        let Some((key, reply)) = reply else {
            return;
        };
        let Reply {
            show,
            restart,
            write_url,
            flash,
            save,
            pick_file,
        } = reply;
        if let Some((id, accept)) = pick_file {
            if let Err(e) = self.dialogs.pick_file(ctx, (key, id), accept) {
                self.state.flash(e);
            }
        }
        if show {
            self.set_tab(key);
        }
        if let Some(why) = restart {
            if self.tabs.current_key() == key {
                self.restart(why);
            }
        }
        if write_url {
            self.write_url();
        }
        if let Some(m) = flash {
            self.state.flash(m);
        }
        if let Some(file) = save {
            self.save(&file);
        }
    }

    /// Set these parameters together (one restart), validated together; the reason shown is
    /// `why`, or the changed parameter's name in plain words.
    fn set_many(&mut self, changes: Vec<(&'static str, Value)>, why: Option<String>) {
        match super::state::with_changes(&self.state.params, &changes) {
            Ok(p) => {
                let why = why.unwrap_or_else(|| super::state::why_set(&changes));
                self.replace_params(p, why, true);
            }
            Err(e) => self.state.flash(Ctl::NotApplied.fill(&[("error", &e)])),
        }
    }

    /// New parameters: the showing tab's runs restart (once) if they change, the URL follows.
    pub(crate) fn replace_params(&mut self, p: Params, why: String, write_url: bool) {
        let p = self.state.guard(p, write_url);
        let changed = p != self.state.params;
        self.state.params = p;
        if changed
            || self
                .runs
                .find(&self.tabs.live_runs(&self.state.params))
                .is_none()
        {
            self.restart(why);
        }
        self.page.hash = self.link_hash();
        if self.page.hash.len() > permalink::MAX_HASH_LEN {
            self.state.flash(Ctl::LinkLong.fill(&[
                ("n", &self.page.hash.len()),
                ("max", &permalink::MAX_HASH_LEN),
            ]));
        }
        if write_url {
            self.write_url();
        }
    }

    pub(crate) fn write_url(&mut self) {
        self.page.write_url(self.link_hash());
    }

    /// Show the tab `key`: its runs carry on where they were; only a tab whose runs never
    /// flew these parameters starts them.
    pub(crate) fn set_tab(&mut self, key: &'static str) {
        if !self.tabs.show(key) {
            return;
        }
        let runs = self.tabs.live_runs(&self.state.params);
        if let Err(e) = self.runs.show(&runs) {
            self.state
                .flash(Ctl::CouldNotRestart.fill(&[("error", &e)]));
        }
        self.write_url();
    }

    /// Fly the showing tab's runs from t = 0, saying why.
    pub(crate) fn restart(&mut self, why: String) {
        if let Err(e) = self.runs.restart(&self.tabs.live_runs(&self.state.params)) {
            self.state
                .flash(Ctl::CouldNotRestart.fill(&[("error", &e)]));
            return;
        }
        let t = i18n::num(self.runs.live().discard_s(), 0);
        self.state
            .notify(Ctl::Restarted.fill(&[("why", &why), ("t", &t)]), 8);
        self.state.restart_why = Some(why);
    }

    pub(crate) fn save(&mut self, file: &File) {
        let msg = match platform::save_file(file.name, file.mime, &file.bytes) {
            Ok(m) | Err(m) => m,
        };
        self.state.flash(msg);
    }

    /// Save one of the shell's own files (the screenshot is saved when egui has taken it).
    fn export(&mut self, ctx: &egui::Context, kind: ExportKind) {
        match export_file(kind, &self.state.params, self.runs.live()) {
            Some(file) => self.save(&file),
            None => self.dialogs.request_screenshot(ctx),
        }
    }

    /// The address bar now holds `hash` (the user edited it): follow it, as a new page
    /// would open it, but keep the runs whose parameters it does not change.
    pub(crate) fn follow_link(&mut self, hash: &str) {
        let opened = link::read(&mut self.tabs, hash);
        if opened.lesson.is_some() {
            // A lesson link sets the app up itself (from the defaults).
            self.open_lesson(opened.lesson);
            return;
        }
        self.state.warnings = opened.warnings;
        if opened.class.any() {
            self.state.set_class(opened.class, &opened.params);
        }
        self.tabs.show(opened.tab);
        if let Some(t) = opened.named.and_then(|k| self.tabs.get_mut(k)) {
            t.link_opened(&opened.params);
        }
        self.replace_params(opened.params, Files::LinkChanged.t().into(), false);
    }

    /// The live run lost its worker (`engine/heartbeat.rs` says when) and went on from its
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
        .fill(&[("t", &i18n::num(lost.resumed_from_s, 0))]);
        self.state.notify(said.clone(), 8);
        self.state.flash(said);
    }

    /// Apply [`Action::Lesson`]: open step `step` set up as it needs, or close the panel.
    /// The runs restart only if the step's parameters differ from the current ones.
    pub(crate) fn open_lesson(&mut self, step: Option<usize>) {
        let Some(step) = step else {
            self.learn.open = false;
            self.write_url();
            return;
        };
        let step = step.min(STEP_COUNT - 1);
        let s = setup(step);
        self.open_panel(step);
        self.runs.set_speed(s.speed);
        self.runs.running = true;
        let current = self.tabs.current_key();
        for t in self.tabs.iter_mut() {
            t.lesson_setup(s.spot, t.key() == s.tab, &s.params);
        }
        if s.tab != current {
            self.set_tab(s.tab);
        }
        let why = super::state::what_changed(&self.state.params, &s.params);
        self.replace_params(s.params, why, true);
        self.write_url();
    }

    /// Show the panel at `step` (its answer hidden) without setting anything up.
    fn open_panel(&mut self, step: usize) {
        self.learn = LearnPanel::open_at(step);
        platform::save_pref("lesson", &(step + 1).to_string());
    }

    /// Apply [`Action::ToggleLearn`]: open the panel at the remembered step, or close it.
    /// Neither touches the runs: a class keeps what it was watching.
    pub(crate) fn toggle_learn(&mut self) {
        if self.learn.open {
            self.learn.open = false;
        } else {
            self.open_panel(remembered_step());
        }
        self.write_url();
    }
}
