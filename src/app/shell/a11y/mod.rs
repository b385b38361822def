//! The page's parallel text layer (after PhET's Interactive Description): eframe 0.37 does
//! not connect AccessKit on the web, so a screen reader finds only a canvas. Beside it the
//! app keeps a hidden HTML layer in a fixed order — the screen summary, the readouts (read
//! on demand, never announced), the controls as real HTML elements — and one polite live
//! region for events, at most one announcement every two seconds.
//!
//! The controls dispatch the same [`Action`]s as the egui widgets, so the two can never
//! disagree. What the layer says is plain data built here ([`content`]); the announcements
//! go through [`announce::Announcer`]; only `dom.rs` (web) touches the page, and it writes
//! only what changed since its last write.

pub mod announce;
pub mod content;
#[cfg(target_arch = "wasm32")]
mod dom;
pub mod sound;

use crate::app::i18n::access::Ax;
use crate::app::i18n::common::Common;
use crate::app::i18n::controls::{capitalised, Ctl};
use crate::app::i18n::files::Files;
use crate::app::i18n::params::param_text;
use crate::app::i18n::{kn, num};
use crate::app::widgets::controls::speed_label;
use crate::app::widgets::sliders::{POSITION_SLIDERS, SHAPE_SLIDERS, WIND_SLIDERS};
use crate::app::{Action, KiteApp};
use crate::sim::{Direction, Model};
use announce::{Announcer, Kind as Say};
use content::{Content, Control, Group, Readout};
use serde_json::Value;
use std::time::Duration;
use web_time::Instant;

/// How often the layer's content is rebuilt while nothing else changes (the time and the
/// traction move every frame; the page is written only where the text changed).
const REFRESH: Duration = Duration::from_millis(500);

/// What changes of the app make an announcement (compared frame to frame).
#[derive(Clone, Debug, PartialEq)]
struct Seen {
    running: bool,
    restarts: u64,
    crashed: bool,
    averaged: bool,
    /// Each tab's job: running or not.
    jobs: Vec<bool>,
    lesson: Option<usize>,
    /// The lesson's answer is shown.
    answer: bool,
    tab: &'static str,
    /// The status bar's message (link copied, a value not applied, …) and until when.
    message: Option<(String, Instant)>,
}

/// The layer's state: the last content written, the announcement queue, what was seen.
pub struct Access {
    t0: Instant,
    last_build: Option<Instant>,
    content: Option<Content>,
    announcer: Announcer,
    seen: Option<Seen>,
    /// Times the live region's text changed (the e2e test counts them in the page).
    pub announcements: u64,
    /// The traction as sound (key S).
    pub sound: sound::Sonifier,
}

impl Access {
    pub fn new(now: Instant) -> Self {
        Self {
            t0: now,
            last_build: None,
            content: None,
            announcer: Announcer::default(),
            seen: None,
            announcements: 0,
            sound: sound::Sonifier::default(),
        }
    }

    /// The content last built (tests).
    pub fn content(&self) -> Option<&Content> {
        self.content.as_ref()
    }

    /// What the live region says now.
    pub fn live_text(&self) -> &str {
        self.announcer.current()
    }
}

impl KiteApp {
    /// The text layer's controls used since the last frame, as actions (queued with the
    /// egui widgets' ones, applied at the end of the frame).
    pub(crate) fn a11y_input(&mut self) {
        #[cfg(target_arch = "wasm32")]
        for (id, value) in dom::take_events() {
            let action = self
                .page
                .access
                .content
                .as_ref()
                .and_then(|c| c.control(&id))
                .and_then(|c| c.action(value, &self.ctx.params));
            self.actions.extend(action);
            // The content is rebuilt this frame so the control shows its new state.
            self.page.access.last_build = None;
        }
    }

    /// Queue the events of this frame, say what is due, and rebuild and write the layer when
    /// its refresh is due or something changed.
    pub(crate) fn a11y_frame(&mut self, ctx: &egui::Context, now: Instant) {
        let t = now.duration_since(self.page.access.t0).as_secs_f64();
        let changed = self.a11y_events(t);
        let out = self.runs.live().output();
        let (traction, phase) = (out.traction_n, out.phase);
        let playing = self.runs.running && self.runs.live().crashed().is_none();
        let a = &mut self.page.access;
        if let Some(tone) = a.sound.frame(traction, phase, playing) {
            #[cfg(target_arch = "wasm32")]
            dom::sound(&tone);
            #[cfg(not(target_arch = "wasm32"))]
            let _ = tone;
        }
        if let Some(text) = a.announcer.poll(t) {
            a.announcements += 1;
            #[cfg(target_arch = "wasm32")]
            dom::announce(text);
            #[cfg(not(target_arch = "wasm32"))]
            let _ = text;
        }
        let due = a
            .last_build
            .is_none_or(|b| now.duration_since(b) >= REFRESH);
        if !(due || changed) {
            return;
        }
        let content = self.a11y_content();
        let a = &mut self.page.access;
        #[cfg(target_arch = "wasm32")]
        dom::render(ctx, &content, a.content.as_ref());
        #[cfg(not(target_arch = "wasm32"))]
        let _ = ctx;
        a.content = Some(content);
        a.last_build = Some(now);
    }

    /// Compare the app with last frame's and queue the announcements; true if anything
    /// changed.
    fn a11y_events(&mut self, now_s: f64) -> bool {
        let run = self.runs.live();
        let seen = Seen {
            running: self.runs.running,
            restarts: self.runs.restarts,
            crashed: run.crashed().is_some(),
            averaged: run.run(0).avg.stats.is_some(),
            jobs: self.tabs.iter().map(|t| t.progress().is_some()).collect(),
            lesson: self.lesson(),
            answer: self.lesson().is_some() && self.learn.answer_shown,
            tab: self.tabs.current_key(),
            message: self.ctx.message.clone(),
        };
        let Some(old) = self.page.access.seen.replace(seen.clone()) else {
            return true;
        };
        if old == seen {
            return false;
        }
        let mut says = Vec::new();
        if seen.restarts != old.restarts {
            let text = match self.ctx.restart_why.as_deref() {
                Some(why) if why != Ctl::WhyRestart.t() => Ax::SayRestarted.fill(&[("why", &why)]),
                _ => Ax::SayRestart.t().into(),
            };
            says.push((Say::Restart, text));
        } else if seen.running != old.running && (old.crashed || !seen.crashed) {
            // A crash stops the clock too; the crash says so itself (not "Paused at …").
            let text = if seen.running {
                Ax::SayPlaying.t().into()
            } else {
                Ax::SayPaused.fill(&[("t", &num(run.output().time_s, 1))])
            };
            says.push((Say::Time, text));
        }
        if seen.crashed && !old.crashed {
            if let Some(c) = run.crashed() {
                let reason = crate::app::i18n::crash::reason_text(c);
                let t = num(c.time_s, 1);
                says.push((
                    Say::Crash,
                    Ax::SayCrashed.fill(&[("t", &t), ("reason", &reason)]),
                ));
            }
        }
        if seen.averaged && !old.averaged && seen.restarts == old.restarts {
            if let Some(s) = &run.run(0).avg.stats {
                says.push((
                    Say::FirstLoop,
                    Ax::SayFirstLoop.fill(&[("mean", &kn(s.mean_n))]),
                ));
            }
        }
        for (t, (was, is)) in self.tabs.iter().zip(old.jobs.iter().zip(&seen.jobs)) {
            if *was && !*is {
                let what = t.label(false);
                says.push((Say::JobDone, Ax::SayJobDone.fill(&[("what", &what)])));
            }
        }
        if seen.lesson != old.lesson {
            if let Some(step) = seen.lesson {
                let m = super::learn::STEP_COUNT;
                let title = super::learn::title(step);
                let text = Ax::SayLesson.fill(&[("n", &(step + 1)), ("m", &m), ("title", &title)]);
                says.push((Say::Lesson, text));
            }
        } else if seen.tab != old.tab {
            let tab = self.tabs.current().label(false);
            says.push((Say::Tab, Ax::SayTab.fill(&[("tab", &tab)])));
        }
        if let (Some((text, _)), true) = (&seen.message, seen.message != old.message) {
            says.push((Say::Message, text.clone()));
        }
        if seen.answer && !old.answer {
            if let Some(answer) = self.lesson_answer() {
                says.push((Say::Answer, Ax::SayAnswer.fill(&[("answer", &answer)])));
            }
        }
        for (kind, text) in says {
            self.page.access.announcer.push(kind, text, now_s);
        }
        true
    }

    /// The text layer's content now, in the page's language.
    pub fn a11y_content(&self) -> Content {
        let run = self.runs.live();
        let current = self.tabs.current();
        let summary = vec![
            Ax::What.t().to_string(),
            Ax::Showing.fill(&[("tab", &current.label(false))]),
            super::status::sentence(run, self.runs.running),
            Ax::Hint.t().to_string(),
        ];
        Content {
            lang: self.ctx.lang.code(),
            skip: Ax::Skip.t().into(),
            title: Ax::PageTitle.t().into(),
            canvas_label: Ax::CanvasLabel.t().into(),
            agent_label: Ax::AgentLabel.t().into(),
            summary_heading: Ax::SummaryHeading.t().into(),
            summary,
            readouts_heading: Ax::ReadoutsHeading.t().into(),
            readouts: self.a11y_readouts(),
            controls_heading: Ax::ControlsHeading.t().into(),
            groups: self.a11y_groups(),
        }
    }

    /// The readouts: the live run's numbers, the showing tab's own (the Compare verdict),
    /// the open lesson.
    fn a11y_readouts(&self) -> Vec<Readout> {
        let run = self.runs.live();
        let p = run.params();
        let r = |id, label: Ax, value: String| Readout {
            id,
            label: label.t().into(),
            value,
        };
        let dir = Common::direction(p.path.direction);
        let model = Common::model(p.model);
        let stats = run.run(0).avg.stats.as_ref();
        let mean = match stats {
            Some(s) => Ax::MeanOver.fill(&[("mean", &kn(s.mean_n)), ("n", &s.cycles)]),
            None => Ax::NotYet.fill(&[("t", &num(run.discard_s(), 0))]),
        };
        let none = || Ax::NoValue.t().to_string();
        let mut out = vec![
            r("direction", Ax::Direction, capitalised(dir.t())),
            r("model", Ax::Model, capitalised(model.t())),
            r(
                "time",
                Ax::SimTime,
                Ax::Seconds.fill(&[("t", &num(run.output().time_s, 1))]),
            ),
            r("traction", Ax::TractionNow, kn(run.output().traction_n)),
            r("mean", Ax::MeanTraction, mean),
            r(
                "swing",
                Ax::Swing,
                stats.map_or_else(none, |s| {
                    Ax::SwingValue.fill(&[("pct", &num(s.amplitude_pct, 0))])
                }),
            ),
            r("del", Ax::Del, stats.map_or_else(none, |s| kn(s.del_n))),
        ];
        if let Some(c) = run.crashed() {
            let reason = crate::app::i18n::crash::reason_text(c);
            let t = num(c.time_s, 1);
            // What the crash card says: what happened, the likely cause, what to try.
            let card = crate::app::i18n::crash::crash_explanation(
                crate::sim::crash_cause(run.params(), c),
                c,
            );
            let said = Ax::SayCrashed.fill(&[("t", &t), ("reason", &reason)]);
            out.push(r(
                "crash",
                Ax::Crash,
                format!("{said} {} {}", card.why, card.try_this),
            ));
        }
        let current = self.tabs.current();
        let own = current.live_runs(&self.ctx.params);
        let own_run = own.and_then(|r| self.runs.find(&r));
        for (id, label, value) in current.readouts(own_run) {
            out.push(Readout { id, label, value });
        }
        if let Some(step) = self.lesson() {
            let m = super::learn::STEP_COUNT;
            let title = super::learn::title(step);
            out.push(r(
                "lesson",
                Ax::Lesson,
                Ax::LessonStep.fill(&[("n", &(step + 1)), ("m", &m), ("title", &title)]),
            ));
            out.push(r("lesson-body", Ax::LessonText, super::learn::body(step)));
            out.push(r(
                "question",
                Ax::Question,
                super::learn::question_text(step),
            ));
            if let Some(answer) = self.lesson_answer() {
                out.push(r("answer", Ax::Answer, answer));
            }
        }
        out
    }

    /// The controls, in groups: time, direction, model, the paper's cases, the main
    /// sliders, the tabs, then study, link and lessons. Play, the two directions and the
    /// first slider come first, so a keyboard reaches the first slider in a few Tab stops.
    fn a11y_groups(&self) -> Vec<Group> {
        let p = &self.ctx.params;
        let crashed = self.runs.live().crashed().is_some();
        let group = |id, label: Ax, controls| Group {
            id,
            label: label.t().into(),
            controls,
        };
        let play = if self.runs.running {
            Ctl::Pause
        } else {
            Ctl::Play
        };
        let play = vec![Control::button(
            "play",
            play.t().into(),
            Ax::PlayHelp.t().into(),
            Action::TogglePause,
        )
        .disabled_if(crashed)];
        let mut time = Vec::new();
        let dirs = [
            (Direction::Down, Common::DirDown),
            (Direction::Up, Common::DirUp),
        ]
        .map(|(d, name)| {
            Control::toggle(
                format!("dir-{}", d.as_str()),
                capitalised(name.t()),
                param_text("path.direction").map_or("", |w| w.idea).into(),
                p.path.direction == d,
                Action::Set("path.direction", Value::from(d.as_str())),
            )
        });
        let mut sliders = vec![Control::size_slider(p.path.width_deg)];
        sliders.extend(
            POSITION_SLIDERS
                .iter()
                .chain(SHAPE_SLIDERS)
                .chain(WIND_SLIDERS)
                .filter_map(|m| Control::main_slider(p, m)),
        );
        // The first slider right after the directions: the fifth Tab stop from the page's
        // start (skip link, play, down, up, slider).
        let first = sliders.remove(0);
        time.push(
            Control::button(
                "step",
                Ctl::Step.t().into(),
                Ax::StepHelp.t().into(),
                Action::Step,
            )
            .disabled_if(self.runs.running || crashed),
        );
        time.push(Control::button(
            "restart",
            Ctl::Restart.t().into(),
            Ax::RestartHelp.t().into(),
            Action::Restart,
        ));
        if crashed {
            // The crash card's own way out, as the card offers it.
            time.push(Control::button(
                "back-to-good",
                Ctl::BackToGood.t().into(),
                Ctl::BackToGoodTip.t().into(),
                Action::BackToLastGood,
            ));
        }
        time.extend(crate::app::engine::live::Speed::ALL.into_iter().map(|s| {
            Control::toggle(
                format!("speed-{}", s.key()),
                Ax::SpeedButton.fill(&[("s", &speed_label(s))]),
                String::new(),
                self.runs.speed == s,
                Action::Speed(s),
            )
        }));
        let models = [
            (
                Model::Seed,
                Ctl::WithPenalty.fill(&[("model", &Common::ModelSeed)]),
            ),
            (
                Model::HouskaDiehl,
                Ctl::WithoutPenalty.fill(&[("model", &Common::ModelHd)]),
            ),
        ]
        .into_iter()
        .map(|(m, label)| {
            Control::toggle(
                format!("model-{}", m.as_str()),
                capitalised(&label),
                param_text("model").map_or("", |w| w.idea).into(),
                p.model == m,
                Action::Set("model", Value::from(m.as_str())),
            )
        })
        .collect();
        let cases = crate::app::widgets::controls::preset_choices(p)
            .into_iter()
            .enumerate()
            .map(|(i, (name, a))| {
                Control::button(format!("case-{i}"), name, Ctl::PresetTip.t().into(), a)
            })
            .collect();
        let tabs = self
            .tabs
            .iter()
            .map(|t| {
                Control::toggle(
                    format!("tab-{}", t.key()),
                    t.label(false).into(),
                    t.tooltip().into(),
                    t.key() == self.tabs.current_key(),
                    Action::SetTab(t.key()),
                )
            })
            .collect();
        let mut more = vec![
            Control::button(
                "study",
                Ctl::TabStudyWide.t().into(),
                Ctl::ScStudy.t().into(),
                Action::StartStudy,
            ),
            Control::button(
                "copy-link",
                Files::CopyLink.t().into(),
                Files::CopyLinkTip.t().into(),
                Action::CopyLink,
            ),
            Control::toggle(
                "sound",
                Ax::Sound.t().into(),
                Ax::SoundHelp.t().into(),
                self.page.access.sound.on,
                Action::ToggleSound,
            ),
            Control::toggle(
                "learn",
                Common::Learn.t().into(),
                Ax::LearnHelp.t().into(),
                self.learn.open,
                Action::ToggleLearn,
            ),
        ];
        if let Some(step) = self.lesson() {
            let last = super::learn::STEP_COUNT - 1;
            more.push(
                Control::button(
                    "lesson-back",
                    Ax::LessonBack.t().into(),
                    String::new(),
                    Action::LessonStep(-1),
                )
                .disabled_if(step == 0),
            );
            more.push(
                Control::button(
                    "lesson-next",
                    Ax::LessonNext.t().into(),
                    String::new(),
                    Action::LessonStep(1),
                )
                .disabled_if(step == last),
            );
            let shown = self.learn.answer_shown;
            let label = if shown {
                Ax::HideAnswer
            } else {
                Ax::ShowAnswer
            };
            more.push(Control::button(
                "lesson-answer",
                label.t().into(),
                String::new(),
                Action::ShowAnswer(!shown),
            ));
        }
        let current = self.tabs.current();
        let dirs = if current.chooses_direction() {
            dirs.into()
        } else {
            Vec::new()
        };
        let own = current
            .text_buttons(p)
            .into_iter()
            .map(|b| Control::button(b.id, b.label, b.help, b.action).disabled_if(!b.enabled));
        more.splice(0..0, own);
        let groups = vec![
            group("play", Ax::Time, play),
            group("direction", Ax::DirectionGroup, dirs),
            group("sliders", Ax::SlidersGroup, {
                let mut all = vec![first];
                all.extend(sliders);
                all
            }),
            group("time", Ax::RunGroup, time),
            group("model", Ax::ModelGroup, models),
            group("cases", Ax::CasesGroup, cases),
            group("tabs", Ax::TabsGroup, tabs),
            group("more", Ax::MoreGroup, more),
        ];
        groups
            .into_iter()
            .filter(|g| !g.controls.is_empty())
            .collect()
    }
}

#[cfg(test)]
mod tests;
