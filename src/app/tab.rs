//! The vocabulary every tab and widget speaks: what a view may read of the app ([`Shared`]),
//! how it changes the app ([`Action`]), and the tab trait. It imports no view, so views,
//! widgets and the shell can all import it.

pub use crate::app::action::{Action, ExportKind, File, Import, LogAction, LogFile, LogWindow};
use crate::app::control::Control;
use crate::app::engine::live::{LiveRun, Speed};
use crate::app::engine::meter::Meter;
use crate::app::formats::class_log::LogRow;
use crate::app::formats::permalink;
use crate::app::i18n;
use crate::sim::live::Averages;
use crate::sim::{Params, StepOutput};
use egui::Ui;
use serde_json::Value;
use std::any::Any;

/// Below this width (points) the side panels collapse into a "Controls" window.
pub const NARROW_WIDTH: f32 = 700.0;
/// From this width (points) the plots get their own column right of the view.
pub const WIDE_WIDTH: f32 = 1100.0;
/// Least wall-time budget for simulating at "max", per frame, ms.
pub const MAX_BUDGET_MS: f64 = 10.0;
/// Study budget per frame while the study runs on its own tab (about 25 frames/s stay), ms.
pub const STUDY_FRONT_BUDGET_MS: f64 = 30.0;
/// Most wall-time budget for simulating at "max", per frame, ms (see `max_budget_ms`).
pub const MAX_BUDGET_CAP_MS: f64 = 26.0;
/// Simulated time of one press of "Step", s.
pub const STEP_S: f64 = 0.1;
/// The speed the app starts at and Reset All returns to: real time, so one loop of the
/// figure takes its real ~7 s and a class can follow the kite (at ×10 a loop flashed past
/// in 0.7 s).
pub const DEFAULT_SPEED: Speed = Speed::X1;
/// Zoom factor of the large-text projector mode.
pub const PROJECTOR_ZOOM: f32 = 1.5;
/// The text styles' sizes, points. Larger than egui's defaults (Small 9, Body 13) so a
/// class reads them: with [`PROJECTOR_ZOOM`] the smallest (Small, 12) is 18 px at one
/// pixel per point, the least a projected 1920×1080 page needs from the back of a room.
pub const TEXT_SIZES: [(egui::TextStyle, f32); 5] = [
    (egui::TextStyle::Small, 12.0),
    (egui::TextStyle::Body, 14.0),
    (egui::TextStyle::Button, 14.0),
    (egui::TextStyle::Monospace, 13.0),
    (egui::TextStyle::Heading, 20.0),
];

/// What every view may read of the app, for one frame. Views change it only by pushing an
/// [`Action`], so a view's state is its own struct and the shared state lives in one place.
pub struct Shared<'a> {
    /// The user's parameters (what the permalink holds).
    pub params: &'a Params,
    /// The live run (it flies `params` with the live discard time, see `live_params`).
    pub run: &'a LiveRun,
    /// True while the simulation plays.
    pub running: bool,
    pub speed: Speed,
    /// Dark theme (else light).
    pub dark: bool,
    /// Large-text projector mode.
    pub projector: bool,
    /// The window is narrower than [`NARROW_WIDTH`] (phone layout).
    pub narrow: bool,
    /// The key of the tab showing ([`Tab::key`]).
    pub tab: &'static str,
    /// Warnings about the permalink or an import (each names the bad key).
    pub warnings: &'a [String],
    /// The restart or crash notice shown over the view.
    pub notice: Option<&'a str>,
    /// The short-lived message of the status bar (link copied, file saved, …).
    pub message: Option<&'a str>,
    pub meter: &'a Meter,
    /// What the open lesson points at (views outline it, see [`crate::app::widgets::spot::outline`]).
    pub highlight: Option<Spot>,
    /// The page's language.
    pub lang: i18n::Lang,
    /// The newest parameters other than `params` that flew a loop without crashing (what
    /// [`Action::BackToLastGood`] restores; the defaults if none).
    pub last_good: &'a Params,
    /// The crash that paused the clock (with its likely cause), until it plays again.
    pub stopped_by: Option<&'a (crate::sim::Crash, crate::sim::CrashCause)>,
    /// The class log's rows, and whether its window shows (or asks before clearing).
    pub log: &'a [LogRow],
    pub log_window: LogWindow,
    /// The teacher's settings of the link.
    pub class: &'a crate::app::formats::classroom::Classroom,
    /// The class's attempt at the link's challenge, and whether its answer shows.
    pub challenge: Option<(&'a crate::sim::challenge::Attempt, bool)>,
}

/// What a tab answers when the shell offers it an [`Action`] it does not handle itself
/// (starting the tab's job, its own toggles, its exports): see [`Tab::on_action`].
#[derive(Default, Debug)]
pub struct Reply {
    /// Show this tab.
    pub show: bool,
    /// Its live runs changed: restart them, for this reason.
    pub restart: Option<String>,
    /// Its part of the link changed: write the address bar.
    pub write_url: bool,
    /// A message for the status bar.
    pub flash: Option<String>,
    /// A file to save.
    pub save: Option<File>,
    /// Choose a text file (the browser's file chooser, these file types): its name and
    /// text come back to this tab as a press of this id with `{name, text}` as its value.
    pub pick_file: Option<(&'static str, &'static str)>,
}

/// What a tab is called and what it does, in the page's language now ([`Tab::info`]).
pub struct TabInfo {
    /// Its name in the link (`view=`) and in the status (`tab`, and the key of its part).
    pub key: &'static str,
    /// Other names a link's `view=` may give it (the top bar's name of a tab whose key is
    /// older than its label); the status and the links it writes keep `key`.
    pub link_names: &'static [&'static str],
    /// The top bar's label, and the shorter one of a phone.
    pub label: &'static str,
    pub short_label: &'static str,
    /// The top bar's tooltip.
    pub tooltip: &'static str,
    /// The key that shows it, and what the shortcuts list says of it.
    pub shortcut: (egui::Key, &'static str),
    /// It runs batch jobs (sweeps, the study, the polar): while it shows, the pool's
    /// workers start ahead of its first job.
    pub runs_jobs: bool,
    /// Its view offers the loop direction (down/up); false where both directions fly
    /// (Compare), and the text layer then offers none either.
    pub chooses_direction: bool,
}

/// A tab's background job as the shell sees it ([`Tab::work`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Work {
    /// Progress in [0, 1].
    pub progress: f64,
    /// It runs in Web Workers (the page then only draws progress).
    pub in_workers: bool,
}

/// The shell's way of asking a tab its [`TabInfo`] piece by piece.
impl dyn Tab {
    pub fn key(&self) -> &'static str {
        self.info().key
    }
    pub fn link_names(&self) -> &'static [&'static str] {
        self.info().link_names
    }
    /// The top bar's label (shorter on a phone).
    pub fn label(&self, narrow: bool) -> &'static str {
        let i = self.info();
        if narrow {
            i.short_label
        } else {
            i.label
        }
    }
    pub fn tooltip(&self) -> &'static str {
        self.info().tooltip
    }
    pub fn shortcut(&self) -> (egui::Key, &'static str) {
        self.info().shortcut
    }
    pub fn runs_jobs(&self) -> bool {
        self.info().runs_jobs
    }
    pub fn chooses_direction(&self) -> bool {
        self.info().chooses_direction
    }
    /// Progress of its background job in [0, 1], None unless one runs.
    pub fn progress(&self) -> Option<f64> {
        self.work().map(|w| w.progress)
    }
}

/// One tab of the top bar (after egui_demo_lib's registry of demos): it owns its name, its
/// shortcut, the runs it flies, its part of the link and of the status, its background job
/// and its lesson hooks. The shell keeps the tabs in a registry and asks the showing one;
/// nothing outside the registry asks which tab is showing.
pub trait Tab: Any {
    /// What the shell shows and asks of it by name: its key, label, shortcut, what it runs.
    fn info(&self) -> TabInfo;
    /// Draw the tab into the window below the top bar: its panels and a central panel.
    fn ui(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>);
    /// Buttons the tab adds to the top bar, right after the tabs.
    fn top_bar(&mut self, _ui: &mut Ui, _shared: &Shared, _actions: &mut Vec<Action>) {}
    /// The runs the tab flies live for `params` (the main run first), or None to show the
    /// first tab's.
    fn live_runs(&self, _params: &Params) -> Option<Vec<Params>> {
        None
    }
    /// The link of the app while this tab shows, for these parameters (without `#`): by
    /// default `view=key` and the parameters.
    fn link(&self, params: &Params) -> String {
        permalink::with_view(&permalink::to_permalink(params), self.info().key)
    }
    /// Take its entries (e.g. `vary=`) out of a link's `rest` before the parameters are
    /// parsed from it; returns warnings, each naming the bad entry, and whether the link
    /// named something for this tab (it then shows, and [`Tab::link_opened`] starts it).
    fn take_link(&mut self, _rest: &mut String) -> (Vec<String>, bool) {
        (Vec::new(), false)
    }
    /// A link that named something for this tab was opened with these parameters: start it.
    fn link_opened(&mut self, _params: &Params) {}
    /// An action the shell does not handle itself: None when it is not this tab's.
    fn on_action(&mut self, _action: &Action, _params: &Params) -> Option<Reply> {
        None
    }
    /// Its background job while one runs: how far it is and where it runs (the run loop
    /// and the repaint policy read it; a job on workers leaves the page idle).
    fn work(&self) -> Option<Work> {
        None
    }
    /// Advance its background job by about `budget_ms` of this thread's time (`front`: the
    /// tab is showing).
    fn advance(&mut self, _budget_ms: f64, _front: bool) {}
    /// Its part of the status element, under its key (None: nothing to say now); `run` is
    /// the kept live run of its own runs, if it flies any.
    fn status(&self, _run: Option<&LiveRun>) -> Option<Value> {
        None
    }
    /// Parts of the status element under names of their own, at its top level beside the
    /// tab's part: a section whose contract names it apart from the tab's job (the
    /// Reproduce tab's `validation`). None by default; a name must not be a tab's key or a
    /// key of the status itself.
    fn status_parts(&self) -> Vec<(&'static str, Value)> {
        Vec::new()
    }
    /// Readouts of its own for the page's text layer while it shows (id, name, value):
    /// what a screen reader reads on demand, e.g. the Compare verdict; `run` is the kept
    /// live run of its own runs, if it flies any.
    fn readouts(&self, _run: Option<&LiveRun>) -> Vec<(&'static str, String, String)> {
        Vec::new()
    }
    /// How many of its live runs (the first ones) "Add this run" records in the class log,
    /// 0: it records none (a tab without live runs of its own, or one whose runs are not a
    /// class's results).
    fn logged_runs(&self) -> usize {
        0
    }
    /// Its own controls while it shows (its job's Run and Cancel, presets, files, toggles,
    /// form fields), as both layers offer them: the text layer lists them all, and its egui
    /// view draws them from this list where it can.
    fn own_controls(&self, _shared: &Shared) -> Vec<Control> {
        Vec::new()
    }
    /// What it has decided, if anything, to be announced once when it is (Compare: the
    /// winning direction): a key that changes only when the decision does, and its sentence.
    fn decided(&self, _run: Option<&LiveRun>) -> Option<(&'static str, String)> {
        None
    }
    /// What the open lesson's answer needs from this tab's live runs, while it shows.
    fn lesson_facts<'a>(&'a self, _run: &'a LiveRun, _facts: &mut Facts<'a>) {}
    /// The answer of a lesson step that points at its part `part` ([`Spot::Part`]), in its
    /// words, while it shows (None: it has no such part).
    fn answer(&self, _part: &'static str, _run: &LiveRun, _facts: &Facts) -> Option<String> {
        None
    }
    /// A lesson step that points at `spot` opens (`shows`: it shows this tab) with these
    /// parameters: the tab sets itself up for it (the force arrows, its job).
    fn lesson_setup(&mut self, _spot: Spot, _shows: bool, _params: &Params) {}
    /// Reset All: back to its initial state.
    fn reset(&mut self) {}
}

/// What a step points at: the view that draws it outlines it (see [`outline`]). The
/// widgets every tab may draw have their names; a tab's own part is named by the tab's key
/// and a word of the tab's ([`Spot::Part`]), so a lesson about a tab names no tab here.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spot {
    /// The flight sphere with the wind arrow.
    Sphere,
    /// The tracking-quality readout.
    Tracking,
    /// The force arrows on the kite.
    Forces,
    /// The phase-averaged traction plot.
    PhasePlot,
    /// The live traction plot (with the simple theory beside the simulation).
    TractionPlot,
    /// A part of a tab's own: the tab's key and the part's name, both the tab's.
    Part(&'static str, &'static str),
}

/// The numbers the answers quote, gathered by the app while an answer shows.
pub struct Facts<'a> {
    pub params: &'a Params,
    /// The live run's latest outputs.
    pub out: &'a StepOutput,
    /// Seconds of flight before averaging (and the tracking error) start.
    pub discard_s: f64,
    /// The main run's and its baseline's averages (Flight tab).
    pub main: Option<&'a Averages>,
    pub baseline: Option<&'a Averages>,
    /// The class log's rows (a lesson built on the class's runs quotes them).
    pub log: &'a [LogRow],
}
