//! The browser app (egui/eframe): a flight-sphere view of the kite, live plots, the
//! phase-averaged summary beside the Houska–Diehl baseline, controls for every parameter,
//! permalinks, exports and the paper's study. Built on [`crate::sim`] only — no physics here.
//!
//! Layout: [`KiteApp`] holds what the views share (parameters, the live run, time controls,
//! messages, style, the URL) and one struct per view, each drawing itself from a read-only
//! [`Shared`] and changing the app only by queuing [`Action`]s. [`KiteApp::show`] draws one
//! frame: the top and status bars (`layout`), then the current [`Tab`]'s [`View`] —
//! [`FlightView`] (`flight_view`: the sphere, plots and summary, with the [`controls`] panel)
//! or [`StudyView`] (`study_view`, reproduce the paper; the runs in `study_runner`) — and the
//! [`ImportExport`] dialog. Then `actions` applies the queue and `run_loop` advances the
//! simulation. The keyboard shortcuts are one table in `shortcuts` (read by [`KiteApp`]'s
//! key handling and by the `?` list); the control panel's sliders live in `sliders`, the
//! crash explanation and "back to the last settings that flew" in `crash_help`, and the
//! Reproduce tab's plain-language answer in `study_summary`.
//! Elsewhere: `state` (the live run and its capped buffers), `sphere` (3D
//! projection and painting), `plots`/`summary` (egui_plot plots and the Table-4 panel),
//! `theme` (every colour), `permalink` (URL hash), `status` (the accessible status element),
//! `export` (files), and `web`/`native` (platform).

mod actions;
pub mod compare_view;
pub mod controls;
pub mod crash_help;
pub mod explore_plots;
pub mod explore_runner;
pub mod explore_view;
pub mod export;
pub mod flight_view;
pub mod i18n;
pub mod import_export;
mod layout;
pub mod learn;
pub mod legends;
pub mod marks;
pub mod permalink;
pub mod plots;
mod png;
mod run_loop;
pub mod shortcuts;
pub mod sketch;
pub mod sliders;
pub mod sphere;
pub mod state;
pub mod status;
pub mod study_runner;
pub mod study_summary;
pub mod study_view;
pub mod summary;
pub mod theme;

#[cfg(not(target_arch = "wasm32"))]
mod native;
#[cfg(not(target_arch = "wasm32"))]
use native as platform;
#[cfg(target_arch = "wasm32")]
pub mod web;
#[cfg(target_arch = "wasm32")]
pub mod wire;
#[cfg(target_arch = "wasm32")]
pub mod worker;
#[cfg(target_arch = "wasm32")]
use web as platform;

pub use permalink::{parse_permalink, to_permalink};

use crate::sim::Params;
use compare_view::CompareView;
use egui::{Modifiers, Ui};
use explore_view::ExploreView;
use flight_view::FlightView;
use import_export::ImportExport;
use serde_json::Value;
use sphere::Camera;
use state::{LiveRun, Speed};
use status::Meter;
use std::sync::{Arc, Mutex};
use study_view::{Study, StudyView};
use web_time::Instant;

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

/// Install the panic hook that shows panics on the page (web; a no-op natively). Call after
/// `eframe::WebRunner::new()` so it chains eframe's console logging.
pub fn install_panic_hook() {
    platform::install_panic_hook();
}

/// Show a message in the page's panic box (web only), e.g. when the app fails to start.
#[cfg(target_arch = "wasm32")]
pub fn show_fatal(message: &str) {
    web::show_panic(message);
}

/// The central view (the tabs of the top bar). Adding a tab: a variant here, its
/// [`Tab::key`]/[`Tab::label`], its view struct (a field of [`KiteApp`]) and one arm of
/// [`KiteApp::split`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tab {
    Flight,
    Compare,
    Explore,
    Study,
}

impl Tab {
    /// Every tab, in the top bar's order.
    pub const ALL: [Tab; 4] = [Tab::Flight, Tab::Compare, Tab::Explore, Tab::Study];

    /// The tab's name in the permalink (`view=`) and the status element (`tab`).
    pub fn key(self) -> &'static str {
        match self {
            Tab::Flight => "flight",
            Tab::Compare => "compare",
            Tab::Explore => "explore",
            Tab::Study => "study",
        }
    }

    /// The tab named `key` (see [`Tab::key`]).
    pub fn from_key(key: &str) -> Option<Tab> {
        Tab::ALL.into_iter().find(|t| t.key() == key)
    }

    /// The top bar's label (shorter on a phone).
    pub fn label(self, narrow: bool) -> &'static str {
        use i18n::controls::Ctl;
        match self {
            Tab::Flight => Ctl::TabFlight,
            Tab::Compare if narrow => Ctl::TabCompare,
            Tab::Compare => Ctl::TabCompareWide,
            Tab::Explore => Ctl::TabExplore,
            Tab::Study if narrow => Ctl::TabStudy,
            Tab::Study => Ctl::TabStudyWide,
        }
        .t()
    }
}

/// Files the app can export.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportKind {
    ConfigJson,
    WindowCsv,
    PhaseCsv,
    Png,
    StudyCsv,
    StudyJson,
    SweepCsv,
    SweepJson,
}

/// A user action, queued while drawing and applied at the end of the frame (see
/// `actions.rs`): how a view changes what is shared, since views only read [`Shared`].
#[derive(Clone, Debug)]
pub enum Action {
    /// Set one parameter (restarts the run if valid).
    Set(&'static str, Value),
    /// Set several parameters at once (one restart), validated together; the reason is
    /// shown on screen.
    SetMany(Vec<(&'static str, Value)>, String),
    /// Replace all parameters (preset, import), with the reason shown on screen.
    Replace(Box<Params>, String),
    Restart,
    ResetAll,
    TogglePause,
    Step,
    Speed(Speed),
    CopyLink,
    Export(ExportKind),
    StartStudy,
    CancelStudy,
    /// Start the Explore tab's sweep as its form describes it (and show the tab).
    StartSweep,
    CancelSweep,
    /// Fly these parameters (a sweep's best point) on the Flight tab.
    FlyThis(Box<Params>),
    DismissWarnings,
    SetTab(Tab),
    /// Dark (true) or light theme; remembered by the browser.
    SetDark(bool),
    /// Large-text projector mode on or off; remembered by the browser.
    SetProjector(bool),
    /// The Compare tab flies each direction's baseline too (restarts its runs).
    SetCompareBaselines(bool),
    /// Open lesson step N (0-based), set up as it needs; None closes the Learn panel.
    Lesson(Option<usize>),
    /// Open the Learn panel at the remembered step, or close it.
    ToggleLearn,
    /// Go this many steps forward (or back) in the open lesson.
    LessonStep(i8),
    /// Show the page in this language; remembered by the browser.
    SetLang(i18n::Lang),
    /// Open (true) or close the list of keyboard shortcuts.
    ShowShortcuts(bool),
    /// Fly the last parameters that flew at least one loop without crashing (after a
    /// crash; see `crash_help`).
    BackToLastGood,
}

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
    /// The current tab.
    pub tab: Tab,
    /// Progress of a running study in [0, 1] (None unless one runs).
    pub study_progress: Option<f64>,
    /// Progress of a running sweep in [0, 1] (None unless one runs).
    pub sweep_progress: Option<f64>,
    /// Warnings about the permalink or an import (each names the bad key).
    pub warnings: &'a [String],
    /// The restart or crash notice shown over the view.
    pub notice: Option<&'a str>,
    /// The short-lived message of the status bar (link copied, file saved, …).
    pub message: Option<&'a str>,
    pub meter: &'a Meter,
    /// What the open lesson points at (views outline it, see [`learn::outline`]).
    pub highlight: Option<learn::Spot>,
    /// The page's language.
    pub lang: i18n::Lang,
    /// The newest parameters other than `params` that flew a loop without crashing (what
    /// [`Action::BackToLastGood`] restores; the defaults if none).
    pub last_good: &'a Params,
}

/// A tab's view: its own state, drawn from [`Shared`], changing the app through [`Action`]s.
pub trait View {
    /// Draw the tab into the window below the top bar: its panels and a central panel.
    fn ui(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>);
    /// Buttons the tab adds to the top bar, right after the tabs.
    fn top_bar(&mut self, _ui: &mut Ui, _shared: &Shared, _actions: &mut Vec<Action>) {}
    /// The runs the tab flies live for `params` (the main run first), or None to fly the
    /// Flight tab's.
    fn live_runs(&self, _params: &Params) -> Option<Vec<Params>> {
        None
    }
}

type StatusKey = (bool, bool, crate::sim::Direction, usize, u64, Tab);
type ScreenshotSlot = Arc<Mutex<Option<Arc<egui::ColorImage>>>>;

/// The app: the shared state (parameters, the live run, time controls, messages, style,
/// the URL) and one struct per view.
pub struct KiteApp {
    params: Params,
    run: LiveRun,
    running: bool,
    speed: Speed,
    warnings: Vec<String>,
    notice: Option<(String, Instant)>,
    message: Option<(String, Instant)>,
    dark: bool,
    projector: bool,
    applied_style: Option<(bool, bool)>,
    tab: Tab,
    flight: FlightView,
    compare: CompareView,
    explore: ExploreView,
    study: StudyView,
    import_export: ImportExport,
    actions: Vec<Action>,
    meter: Meter,
    frames: u64,
    restarts: u64,
    /// The permalink of the current parameters (without `#`).
    hash: String,
    /// The raw `location.hash` last read or written.
    url_hash: String,
    last_frame: Option<Instant>,
    step_debt: f64,
    last_status: Option<(Instant, StatusKey)>,
    last_hash_poll: Instant,
    screenshot: ScreenshotSlot,
    screenshot_pending: bool,
    /// eframe's CPU time of the previous frame, ms.
    eframe_cpu_ms: f64,
    /// Smoothed wall time between frames, ms.
    frame_interval_ms: f64,
    /// Current simulation budget per frame at "max", ms.
    max_budget_ms: f64,
    /// Times the live run lost its worker and restarted.
    worker_restarts: u64,
    /// The Learn panel (guided lessons).
    learn: learn::LearnPanel,
    /// The page's language.
    lang: i18n::Lang,
    /// The list of keyboard shortcuts is open.
    shortcuts_open: bool,
    /// The last parameters that flew at least one loop without crashing.
    last_good: crash_help::LastGood,
    /// Smallest text style as drawn, px (text style size × pixels per point).
    text_px_min: f32,
}

impl Default for KiteApp {
    fn default() -> Self {
        Self::new_with_hash("")
    }
}

impl KiteApp {
    /// The app as eframe creates it: parameters from the page's URL hash.
    pub fn new(_cc: &eframe::CreationContext<'_>) -> Self {
        Self::new_with_hash(&platform::read_hash())
    }

    /// The app for a permalink hash (`#path.direction=up&…`, `#` optional). Bad entries keep
    /// their defaults and are listed in [`Self::warnings`].
    pub fn new_with_hash(hash: &str) -> Self {
        let (lesson, without_lesson, lesson_warning) =
            permalink::split_lesson(hash, learn::STEP_COUNT);
        let lang = Self::initial_lang();
        i18n::set_lang(lang);
        platform::set_document_lang(lang.code());
        let (tab, rest, view_warning) = permalink::split_view(&without_lesson);
        let (rest, sweep, sweep_warnings) = permalink::split_sweep(&rest);
        let (mut params, mut warnings) = parse_permalink(&rest);
        warnings.extend(view_warning);
        warnings.extend(lesson_warning.map(|v| {
            i18n::learn::L::BadLesson.fill(&[("value", &v), ("max", &learn::STEP_COUNT)])
        }));
        warnings.extend(sweep_warnings);
        let tab = tab.unwrap_or(if sweep.is_some() {
            Tab::Explore
        } else {
            Tab::Flight
        });
        let (flight, compare) = (FlightView::new(&params), CompareView::new(&params));
        let runs_for = |p: &Params| match tab {
            Tab::Compare => compare.runs(p),
            _ => flight.runs(p),
        };
        let run = match LiveRun::of_runs(&runs_for(&params)) {
            Ok(r) => r,
            Err(e) => {
                warnings.push(i18n::controls::Ctl::UsingDefaults.fill(&[("error", &e)]));
                params = Params::default();
                LiveRun::of_runs(&runs_for(&params)).expect("defaults are valid")
            }
        };
        let now = Instant::now();
        let mut explore = ExploreView::new(&params);
        if let Some(spec) = &sweep {
            // A link that names a sweep runs it (a teacher can send one).
            explore.load_link(&params, spec);
            explore.start(&params);
        }
        let mut app = Self {
            hash: String::new(),
            url_hash: hash.to_string(),
            explore,
            flight,
            compare,
            params,
            run,
            running: true,
            speed: DEFAULT_SPEED,
            warnings,
            notice: None,
            message: None,
            dark: platform::load_pref("theme").as_deref() != Some("light"),
            projector: platform::load_pref("projector").as_deref() == Some("on"),
            applied_style: None,
            tab,
            study: StudyView::default(),
            import_export: ImportExport::default(),
            actions: Vec::new(),
            meter: Meter::new(now),
            frames: 0,
            restarts: 0,
            last_frame: None,
            step_debt: 0.0,
            last_status: None,
            last_hash_poll: now,
            screenshot: Arc::new(Mutex::new(None)),
            screenshot_pending: false,
            eframe_cpu_ms: 0.0,
            frame_interval_ms: 16.7,
            max_budget_ms: MAX_BUDGET_MS,
            worker_restarts: 0,
            learn: learn::LearnPanel::default(),
            lang,
            shortcuts_open: false,
            last_good: crash_help::LastGood::default(),
            text_px_min: 0.0,
        };
        app.hash = app.link_hash();
        if lesson.is_some() {
            app.open_lesson(lesson);
        }
        app
    }

    /// The language to start in: `?lang=` in the address, else the one this browser chose
    /// last, else the browser's own language, else English.
    fn initial_lang() -> i18n::Lang {
        platform::read_query("lang")
            .or_else(|| platform::load_pref("lang"))
            .or_else(platform::browser_language)
            .and_then(|c| i18n::Lang::from_code(&c))
            .unwrap_or_default()
    }

    /// The permalink of the current parameters and tab (without `#`); on the Explore tab it
    /// holds the sweep too.
    pub(crate) fn link_hash(&self) -> String {
        let hash = match self.tab {
            Tab::Explore => self.explore.link(&self.params),
            t => permalink::with_view(&to_permalink(&self.params), t),
        };
        match self.lesson() {
            Some(step) => {
                let lesson = format!("{}={}", permalink::LESSON_KEY, step + 1);
                [lesson, hash].join("&").trim_end_matches('&').to_string()
            }
            None => hash,
        }
    }

    // --- getters (tests, status) ---

    /// The user's parameters (what the permalink holds).
    pub fn params(&self) -> &Params {
        &self.params
    }
    /// The live run.
    pub fn live(&self) -> &LiveRun {
        &self.run
    }
    /// True while the simulation plays.
    pub fn running(&self) -> bool {
        self.running
    }
    /// Pause or play.
    pub fn set_running(&mut self, on: bool) {
        self.running = on && self.run.crashed().is_none();
    }
    /// Current speed.
    pub fn speed(&self) -> Speed {
        self.speed
    }
    /// Warnings about the permalink or an import (each names the bad key).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }
    /// The permalink hash of the current parameters (without `#`).
    pub fn permalink(&self) -> &str {
        &self.hash
    }
    /// Simulated time of the live run, s.
    pub fn sim_time(&self) -> f64 {
        self.run.output().time_s
    }
    /// Times the run was restarted (parameter changes, presets, restarts).
    pub fn restarts(&self) -> u64 {
        self.restarts
    }
    /// The camera of the flight view.
    pub fn camera(&self) -> Camera {
        self.flight.camera
    }
    /// Frames drawn.
    pub fn frames(&self) -> u64 {
        self.frames
    }
    /// The study's state.
    pub fn study(&self) -> &Study {
        &self.study.state
    }
    /// The current tab.
    pub fn tab(&self) -> Tab {
        self.tab
    }
    /// Take `steps` steps of the live run now, as the time controls would over some frames
    /// (tests; in worker mode the steps are queued).
    pub fn advance_live(&mut self, steps: u64) {
        self.run.advance(steps, || false);
    }
    /// Queue an action as if a control had been used (tests).
    pub fn push_action(&mut self, a: Action) {
        self.actions.push(a);
    }
    /// Apply the queued actions now.
    pub fn apply_actions(&mut self, ctx: &egui::Context) {
        let actions = std::mem::take(&mut self.actions);
        for a in actions {
            self.apply(ctx, a);
        }
    }

    // --- one frame ---

    /// The shared state for the views, the current tab's view, the import/export dialog
    /// and the action queue, borrowed apart. The one place that maps a [`Tab`] to its view.
    fn split(
        &mut self,
        narrow: bool,
    ) -> (
        Shared<'_>,
        &mut dyn View,
        &mut ImportExport,
        &mut Vec<Action>,
        &mut learn::LearnPanel,
    ) {
        let shared = Shared {
            params: &self.params,
            run: &self.run,
            running: self.running,
            speed: self.speed,
            dark: self.dark,
            projector: self.projector,
            narrow,
            tab: self.tab,
            study_progress: self.study.progress(),
            sweep_progress: self
                .explore
                .is_running()
                .then(|| self.explore.run.as_ref().map_or(0.0, |r| r.progress())),
            warnings: &self.warnings,
            notice: self.notice.as_ref().map(|(m, _)| m.as_str()),
            message: self.message.as_ref().map(|(m, _)| m.as_str()),
            meter: &self.meter,
            highlight: self.learn.highlight(),
            lang: self.lang,
            last_good: self.last_good.best(&self.params),
        };
        let view: &mut dyn View = match self.tab {
            Tab::Flight => &mut self.flight,
            Tab::Compare => &mut self.compare,
            Tab::Explore => &mut self.explore,
            Tab::Study => &mut self.study,
        };
        (
            shared,
            view,
            &mut self.import_export,
            &mut self.actions,
            &mut self.learn,
        )
    }

    /// The runs the current tab flies live (the Flight tab's unless the tab has its own).
    fn live_runs(&self) -> Vec<Params> {
        let own = match self.tab {
            Tab::Compare => self.compare.live_runs(&self.params),
            _ => None,
        };
        own.unwrap_or_else(|| self.flight.runs(&self.params))
    }

    /// The Explore view (tests).
    pub fn explore_view(&self) -> &ExploreView {
        &self.explore
    }
    /// The Explore view, to change its form (tests).
    pub fn explore_view_mut(&mut self) -> &mut ExploreView {
        &mut self.explore
    }

    /// The Compare view (tests).
    pub fn compare_view(&self) -> &CompareView {
        &self.compare
    }

    /// Draw one frame into `ui` (the whole window) and advance the simulation.
    pub fn show(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        let now = Instant::now();
        self.frames += 1;
        i18n::set_lang(self.lang);
        self.apply_style(&ctx);
        self.text_px_min = ctx
            .global_style()
            .text_styles
            .values()
            .map(|f| f.size)
            .fold(f32::MAX, f32::min)
            * ctx.pixels_per_point();
        self.keys(ui);

        self.simulate(now);
        self.track_last_good();
        let sim_ms = now.elapsed().as_secs_f64() * 1e3;
        self.poll_screenshot();
        self.poll_url(now);

        let narrow = ctx.content_rect().width() < NARROW_WIDTH;
        let (side, _) = layout::panel_frames(ui);
        // The answer is worded now, before the views are borrowed for the frame.
        let lesson_answer = (self.learn.open && self.learn.answer_shown).then(|| {
            let facts = learn::facts(&self.params, &self.run, self.tab, &self.explore);
            learn::answer(self.learn.step, &facts)
        });
        let shortcuts_open = self.shortcuts_open;
        let (shared, view, import_export, actions, learn) = self.split(narrow);
        egui::Panel::top("top_bar").frame(side).show(ui, |ui| {
            layout::top_bar(ui, &shared, view, import_export, actions)
        });
        egui::Panel::bottom("status_bar")
            .frame(side)
            .show(ui, |ui| layout::status_bar(ui, &shared));
        if learn.open {
            egui::Panel::bottom("learn")
                .frame(side)
                .resizable(true)
                .default_size(ctx.content_rect().height() * 0.3)
                .show(ui, |ui| learn.ui(ui, lesson_answer.as_deref(), actions));
        }
        view.ui(ui, &shared, actions);
        import_export.window(&ctx, &shared, actions);
        shortcuts::overlay(&ctx, shortcuts_open, actions);

        self.apply_actions(&ctx);
        let total_ms = now.elapsed().as_secs_f64() * 1e3;
        self.meter
            .work(sim_ms, total_ms - sim_ms, self.eframe_cpu_ms);
        self.publish_status(now);
        self.request_repaint(&ctx);
    }

    /// Keyboard shortcuts, from the one table [`shortcuts::SHORTCUTS`] (also shown by `?`).
    /// None while typing. Space goes to a focused button, checkbox or tab (egui clicks it)
    /// rather than pausing: a keyboard user who tabbed to "Up-loops" expects Space to pick
    /// it. A focused widget that drags (the flight view) leaves Space to pause. Escape is
    /// only taken while the shortcuts list is open, so it still closes menus elsewhere.
    fn keys(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        if ctx.text_edit_focused() {
            return;
        }
        let focused_button = ctx
            .memory(|m| m.focused())
            .and_then(|id| ctx.read_response(id))
            .is_some_and(|r| r.sense.senses_click() && !r.sense.senses_drag());
        for s in shortcuts::SHORTCUTS {
            let Some(key) = s.key else { continue };
            let skip = match s.command {
                shortcuts::Command::PlayPause => focused_button,
                shortcuts::Command::CloseShortcuts => !self.shortcuts_open,
                _ => false,
            };
            if skip {
                continue;
            }
            if ui.input_mut(|i| i.consume_key(Modifiers::NONE, key)) {
                self.actions.extend(shortcuts::action(s.command));
            }
        }
    }

    /// The smallest text style as drawn, px: what the status reports as `text_px_min`
    /// (projector mode promises at least 18 px).
    pub fn text_px_min(&self) -> f32 {
        self.text_px_min
    }

    fn apply_style(&mut self, ctx: &egui::Context) {
        if self.applied_style == Some((self.dark, self.projector)) {
            return;
        }
        ctx.set_theme(if self.dark {
            egui::Theme::Dark
        } else {
            egui::Theme::Light
        });
        ctx.all_styles_mut(|s| theme::focus_visuals(&mut s.visuals));
        ctx.set_zoom_factor(if self.projector { PROJECTOR_ZOOM } else { 1.0 });
        ctx.all_styles_mut(|style| {
            for (ts, size) in TEXT_SIZES.iter().cloned() {
                if let Some(f) = style.text_styles.get_mut(&ts) {
                    f.size = size;
                }
            }
        });
        self.applied_style = Some((self.dark, self.projector));
    }
}

impl eframe::App for KiteApp {
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn ui(&mut self, ui: &mut Ui, frame: &mut eframe::Frame) {
        self.eframe_cpu_ms = frame.info().cpu_usage.unwrap_or(0.0) as f64 * 1e3;
        self.show(ui);
    }
}

#[cfg(test)]
mod tests {
    use super::Tab;

    #[test]
    fn tab_keys_round_trip() {
        for t in Tab::ALL {
            assert_eq!(Tab::from_key(t.key()), Some(t));
        }
        assert_eq!(Tab::Flight.key(), "flight");
        assert_eq!(Tab::Study.key(), "study");
        assert_eq!(Tab::from_key("bogus"), None);
    }
}
