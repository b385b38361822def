//! The page's parallel text layer (after PhET's Interactive Description): eframe does not
//! connect AccessKit on the web, so a screen reader finds only a canvas. Beside it the app
//! keeps a hidden HTML layer in a fixed order — the screen summary, the readouts (read on
//! demand, never announced), the controls as real HTML elements — and one polite live
//! region for events, at most one announcement every two seconds.
//!
//! The layer reads the app through a [`View`] the shell builds once per frame and answers
//! with [`Action`]s, like every other control: [`Layer::frame`]. Its controls are the
//! same [`Control`] values egui draws — the time, model and case controls
//! (`widgets::control_sets`), the sliders' tables, the top bar's settings and files
//! (`shell::layout`, `shell::import_export`), each tab's own ([`crate::app::Tab::own_controls`]) —
//! so a control written once appears in both layers. What the layer says is plain data
//! ([`content`]); the announcements go through [`announce::Announcer`] ([`events`]); only
//! `dom.rs` (web) touches the page, and it writes only what changed since its last write.

pub mod announce;
pub mod content;
#[cfg(target_arch = "wasm32")]
mod dom;
mod events;
mod groups;
mod readouts;
pub mod sound;

use super::registry::Registry;
use crate::app::control::{Control, Does};
use crate::app::engine::live::LiveRun;
use crate::app::i18n::access::Ax;
use crate::app::tab::{Action, Shared};
use announce::Announcer;
use content::Content;
use std::time::Duration;
use web_time::Instant;

/// How often the layer's content is rebuilt while nothing else changes (the time and the
/// traction move every frame; the page is written only where the text changed).
const REFRESH: Duration = Duration::from_millis(500);

/// What the text layer reads of the app for one frame (built by the shell, read only).
pub struct View<'a> {
    /// What every tab reads (the parameters, the live run, the time controls, the style).
    pub shared: Shared<'a>,
    pub tabs: &'a Registry,
    /// The showing tab's own live run, if it flies any.
    pub own_run: Option<&'a LiveRun>,
    /// Times the runs restarted, and why the last time.
    pub restarts: u64,
    pub restart_why: Option<&'a str>,
    /// The status bar's message and until when (a repeated message is a new one).
    pub message: Option<&'a (String, Instant)>,
    /// The open lesson step, and its answer while it shows.
    pub lesson: Option<usize>,
    pub answer: Option<String>,
    /// The top bar's files (copy link, exports, import) and the import dialog's buttons.
    pub files: (Control, Vec<Control>, Control),
    pub import_dialog: Vec<Control>,
}

/// The layer's state: the last content written, the announcement queue, what was seen, and
/// which of its own parts are open.
pub struct Layer {
    t0: Instant,
    last_build: Option<Instant>,
    content: Option<Content>,
    announcer: Announcer,
    seen: Option<events::Seen>,
    /// Its own parts opened ([`Does::Expand`]): the list of every parameter.
    expanded: Vec<&'static str>,
    /// Times the live region's text changed (the e2e test counts them in the page).
    pub announcements: u64,
    /// The traction as sound (key S).
    pub sound: sound::Sonifier,
}

impl Layer {
    pub fn new(now: Instant) -> Self {
        Self {
            t0: now,
            last_build: None,
            content: None,
            announcer: Announcer::default(),
            seen: None,
            expanded: Vec::new(),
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

    /// One frame: the controls used since the last one (as actions, for the shell to
    /// apply), the events to announce, the sound, and the page rewritten where it changed
    /// when its refresh is due.
    pub fn frame(&mut self, ctx: &egui::Context, view: &View, now: Instant) -> Vec<Action> {
        let actions = self.input(view);
        let t = now.duration_since(self.t0).as_secs_f64();
        let changed = self.events(view, t);
        let out = view.shared.run.output();
        let playing = view.shared.running && view.shared.run.crashed().is_none();
        if let Some(tone) = self.sound.frame(out.traction_n, out.phase, playing) {
            #[cfg(target_arch = "wasm32")]
            dom::sound(&tone);
            #[cfg(not(target_arch = "wasm32"))]
            let _ = tone;
        }
        if let Some(text) = self.announcer.poll(t) {
            self.announcements += 1;
            #[cfg(target_arch = "wasm32")]
            dom::announce(text);
            #[cfg(not(target_arch = "wasm32"))]
            let _ = text;
        }
        let due = self
            .last_build
            .is_none_or(|b| now.duration_since(b) >= REFRESH);
        if due || changed {
            let content = self.content_of(view);
            #[cfg(target_arch = "wasm32")]
            dom::render(ctx, &content, self.content.as_ref());
            #[cfg(not(target_arch = "wasm32"))]
            let _ = ctx;
            self.content = Some(content);
            self.last_build = Some(now);
        }
        actions
    }

    /// The controls used in the page since the last frame, as actions; the layer's own
    /// (opening a part of it) are carried out here.
    fn input(&mut self, view: &View) -> Vec<Action> {
        #[cfg(target_arch = "wasm32")]
        let events = dom::take_events();
        #[cfg(not(target_arch = "wasm32"))]
        let events: Vec<(String, Option<f64>)> = Vec::new();
        let mut out = Vec::new();
        for (id, value) in events {
            let Some(c) = self.content.as_ref().and_then(|c| c.control(&id)) else {
                continue;
            };
            if let Does::Expand(part) = c.does {
                self.toggle(part);
            } else {
                out.extend(c.action(value, view.shared.params));
            }
            // The content is rebuilt this frame so the control shows its new state.
            self.last_build = None;
        }
        out
    }

    /// Open or close one of the layer's own parts.
    pub fn toggle(&mut self, part: &'static str) {
        match self.expanded.iter().position(|p| *p == part) {
            Some(i) => {
                self.expanded.remove(i);
            }
            None => self.expanded.push(part),
        }
        self.last_build = None;
    }

    /// Compare the app with last frame's and queue the announcements; true if anything
    /// changed.
    fn events(&mut self, view: &View, now_s: f64) -> bool {
        let seen = events::Seen::of(view);
        let Some(old) = self.seen.replace(seen.clone()) else {
            return true;
        };
        if old == seen {
            return false;
        }
        for (kind, text) in events::says(&old, &seen, view) {
            self.announcer.push(kind, text, now_s);
        }
        true
    }

    /// The text layer's content now, in the page's language.
    pub fn content_of(&self, view: &View) -> Content {
        let current = view.tabs.current();
        let summary = vec![
            Ax::What.t().to_string(),
            Ax::Showing.fill(&[("tab", &current.label(false))]),
            crate::app::shell::sentence::sentence(
                view.shared.run,
                view.shared.running,
                view.shared.stopped_by,
            ),
            Ax::Hint.t().to_string(),
        ];
        Content {
            lang: view.shared.lang.code(),
            skip: Ax::Skip.t().into(),
            title: Ax::PageTitle.t().into(),
            canvas_label: Ax::CanvasLabel.t().into(),
            agent_label: Ax::AgentLabel.t().into(),
            summary_heading: Ax::SummaryHeading.t().into(),
            summary,
            readouts_heading: Ax::ReadoutsHeading.t().into(),
            readouts: readouts::readouts(view),
            controls_heading: Ax::ControlsHeading.t().into(),
            groups: groups::groups(view, &self.expanded, self.sound.on),
        }
    }
}

#[cfg(test)]
mod tests;
