//! The browser app (egui/eframe): a flight-sphere view of the kite, live plots, the
//! phase-averaged summary beside the Houska–Diehl baseline, controls for every parameter,
//! permalinks, exports and the paper's study. Built on [`crate::sim`] only — no physics here.
//!
//! Layout: [`KiteApp::show`] draws one frame; the submodules hold the pieces —
//! `layout` (top bar, status bar, the view and its overlays), `actions` (applying what the
//! controls queued), `state` (the live run and its capped buffers), `sphere` (3D projection and painting),
//! `plots`/`summary` (egui_plot plots and the Table-4 panel), `controls` (sliders, presets,
//! time controls), `permalink` (URL hash), `status` (the accessible status element),
//! `study_view` (reproduce the paper), `export` (files), and `web`/`native` (platform).

mod actions;
pub mod controls;
pub mod export;
mod layout;
pub mod permalink;
pub mod plots;
mod png;
pub mod sphere;
pub mod state;
pub mod status;
pub mod study_view;
pub mod summary;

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
use egui::{Color32, Key, Modifiers, Ui};
use plots::SecondPlot;
use serde_json::Value;
use sphere::{Camera, SphereGeometry};
use state::{LiveRun, Speed};
use status::Meter;
use std::sync::{Arc, Mutex};
use std::time::Duration;
use study_view::Study;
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
/// Zoom factor of the large-text projector mode.
pub const PROJECTOR_ZOOM: f32 = 1.5;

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

/// The central view.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tab {
    Flight,
    Study,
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
}

/// A user action, queued while drawing and applied at the end of the frame.
#[derive(Clone, Debug)]
pub enum Action {
    /// Set one parameter (restarts the run if valid).
    Set(&'static str, Value),
    /// Replace all parameters (preset, import), with the reason shown on screen.
    Replace(Box<Params>, String),
    Restart,
    ResetAll,
    TogglePause,
    Step,
    Speed(Speed),
    ResetView,
    CopyLink,
    Export(ExportKind),
    OpenImport,
    ApplyImport,
    StartStudy,
    CancelStudy,
    DismissWarnings,
    SetTab(Tab),
}

type StatusKey = (bool, bool, crate::sim::Direction, usize, u64, Tab);
type ScreenshotSlot = Arc<Mutex<Option<Arc<egui::ColorImage>>>>;

/// The app.
pub struct KiteApp {
    params: Params,
    run: LiveRun,
    running: bool,
    speed: Speed,
    warnings: Vec<String>,
    notice: Option<(String, Instant)>,
    message: Option<(String, Instant)>,
    camera: Camera,
    geom: SphereGeometry,
    show_forces: bool,
    show_trail: bool,
    second_plot: SecondPlot,
    dark: bool,
    projector: bool,
    applied_style: Option<(bool, bool)>,
    tab: Tab,
    study: Study,
    study_camera: Camera,
    import_open: bool,
    import_text: String,
    import_errors: Vec<String>,
    controls_open: bool,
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
        let (mut params, mut warnings) = parse_permalink(hash);
        let run = match LiveRun::new(&params) {
            Ok(r) => r,
            Err(e) => {
                warnings.push(format!("{e}; using the defaults"));
                params = Params::default();
                LiveRun::new(&params).expect("defaults are valid")
            }
        };
        let geom = SphereGeometry::new(params.cable.length_m, params.ship.attach_height_m);
        let now = Instant::now();
        Self {
            hash: to_permalink(&params),
            url_hash: hash.to_string(),
            params,
            run,
            running: true,
            speed: Speed::X10,
            warnings,
            notice: None,
            message: None,
            camera: Camera::default(),
            geom,
            show_forces: false,
            show_trail: true,
            second_plot: SecondPlot::Off,
            dark: platform::load_pref("theme").as_deref() != Some("light"),
            projector: platform::load_pref("projector").as_deref() == Some("on"),
            applied_style: None,
            tab: Tab::Flight,
            study: Study::Idle,
            study_camera: Camera {
                yaw_deg: -20.0,
                pitch_deg: 12.0,
                zoom: 1.3,
            },
            import_open: false,
            import_text: String::new(),
            import_errors: Vec::new(),
            controls_open: false,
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
        self.camera
    }
    /// Frames drawn.
    pub fn frames(&self) -> u64 {
        self.frames
    }
    /// The study's state.
    pub fn study(&self) -> &Study {
        &self.study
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

    /// Draw one frame into `ui` (the whole window) and advance the simulation.
    pub fn show(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        let now = Instant::now();
        self.frames += 1;
        self.apply_style(&ctx);

        // Space toggles pause anywhere except while typing (consumed first, so a focused
        // button is not also clicked).
        if !ctx.text_edit_focused() && ui.input_mut(|i| i.consume_key(Modifiers::NONE, Key::Space))
        {
            self.actions.push(Action::TogglePause);
        }
        // Keys 1–4 pick the speed (×1, ×10, ×100, max); P reproduces the paper.
        if !ctx.text_edit_focused() {
            if ui.input_mut(|i| i.consume_key(Modifiers::NONE, Key::P))
                && !matches!(self.study, Study::Running(_))
            {
                self.actions.push(Action::StartStudy);
            }
            for (key, speed) in [Key::Num1, Key::Num2, Key::Num3, Key::Num4]
                .into_iter()
                .zip(Speed::ALL)
            {
                if ui.input_mut(|i| i.consume_key(Modifiers::NONE, key)) {
                    self.actions.push(Action::Speed(speed));
                }
            }
        }

        self.simulate(now);
        let sim_ms = now.elapsed().as_secs_f64() * 1e3;
        self.poll_screenshot();
        self.poll_url(now);

        let narrow = ctx.content_rect().width() < NARROW_WIDTH;
        // Panels paint no background: the canvas is cleared to the panel colour instead
        // (see `clear_color`), which saves a full-window layer of fill per frame.
        let side = egui::Frame::side_top_panel(ui.style()).fill(Color32::TRANSPARENT);
        let central = egui::Frame::central_panel(ui.style()).fill(Color32::TRANSPARENT);
        egui::Panel::top("top_bar")
            .frame(side)
            .show(ui, |ui| self.top_bar(ui, narrow));
        egui::Panel::bottom("status_bar")
            .frame(side)
            .show(ui, |ui| self.status_bar(ui));

        let width = ctx.content_rect().width();
        if self.tab == Tab::Study {
            egui::CentralPanel::default()
                .frame(central)
                .show(ui, |ui| self.study_tab(ui));
        } else if narrow {
            // Phone: controls in a window, the view above the plots.
            if self.controls_open {
                let mut open = true;
                let w = (width - 16.0).max(200.0);
                egui::Window::new("Controls")
                    .open(&mut open)
                    .collapsible(false)
                    .default_width(w)
                    .max_height(ctx.content_rect().height() * 0.75)
                    .anchor(egui::Align2::CENTER_TOP, [0.0, 70.0])
                    .vscroll(true)
                    .show(&ctx, |ui| self.controls(ui));
                if !open {
                    self.controls_open = false;
                }
            }
            egui::CentralPanel::default()
                .frame(central)
                .show(ui, |ui| self.view_above_plots(ui, 0.5));
        } else {
            egui::Panel::left("controls_panel")
                .frame(side)
                .resizable(true)
                .default_size(310.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical()
                        .id_salt("controls_scroll")
                        .show(ui, |ui| self.controls(ui));
                });
            if width >= WIDE_WIDTH {
                // Desktop: controls | view | plots.
                egui::Panel::right("plots_panel")
                    .frame(side)
                    .resizable(true)
                    .default_size(400.0)
                    .show(ui, |ui| {
                        egui::ScrollArea::vertical()
                            .id_salt("plots_scroll")
                            .show(ui, |ui| self.plots_and_summary(ui));
                    });
                egui::CentralPanel::default().frame(central).show(ui, |ui| {
                    self.warnings_banner(ui);
                    let rect = ui.available_rect_before_wrap();
                    self.flight(ui, rect);
                });
            } else {
                // Tablet or projector: controls | view above plots.
                egui::CentralPanel::default()
                    .frame(central)
                    .show(ui, |ui| self.view_above_plots(ui, 0.55));
            }
        }
        if self.import_open {
            self.import_window(&ctx);
        }

        self.apply_actions(&ctx);
        let total_ms = now.elapsed().as_secs_f64() * 1e3;
        self.meter
            .work(sim_ms, total_ms - sim_ms, self.eframe_cpu_ms);
        self.publish_status(now);

        let study_in_workers_in_front = self.study.in_workers() && self.tab == Tab::Study;
        if study_in_workers_in_front && !self.screenshot_pending {
            // The workers compute; the page only shows progress. Ten frames a second leave
            // the drawing's CPU (software WebGL) to them; input still repaints at once.
            ctx.request_repaint_after(Duration::from_millis(100));
        } else if self.running || self.study.is_running() || self.screenshot_pending {
            ctx.request_repaint();
        } else {
            ctx.request_repaint_after(Duration::from_millis(500));
        }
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
        ctx.set_zoom_factor(if self.projector { PROJECTOR_ZOOM } else { 1.0 });
        self.applied_style = Some((self.dark, self.projector));
    }

    /// Advance the live run by the speed's share of the elapsed wall time (or for the frame
    /// budget at "max"), and the study if one runs.
    fn simulate(&mut self, now: Instant) {
        let dt_wall = self
            .last_frame
            .map_or(0.0, |t| now.duration_since(t).as_secs_f64())
            .min(0.1);
        self.last_frame = Some(now);
        let dt = self.run.params().sim.dt_s;
        // While the study runs on its own tab it gets most of the frame; the live flight
        // waits (it stays paused where it was and resumes on the Flight tab).
        let study_in_front = self.study.is_running() && self.tab == Tab::Study;
        let play = self.running && self.run.crashed().is_none() && !study_in_front;
        if let Some(why) = self.run.poll() {
            self.flash(format!("{why}; simulating on the page instead (slower)."));
            self.restart("the simulation worker stopped".into());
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
            let budget_ms = if self.study.is_running() {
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
                    format!("The kite crashed at {:.1} s: {}", c.time_s, c.reason),
                    now + Duration::from_secs(3600),
                ));
            }
        }
        if self.study.is_running() {
            let budget = if study_in_front {
                STUDY_FRONT_BUDGET_MS
            } else if self.running && self.speed == Speed::Max {
                6.0
            } else {
                MAX_BUDGET_MS
            };
            self.advance_study(budget);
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
    fn poll_url(&mut self, now: Instant) {
        if now.duration_since(self.last_hash_poll) < Duration::from_millis(500) {
            return;
        }
        self.last_hash_poll = now;
        let h = platform::read_hash();
        if cfg!(target_arch = "wasm32") && h != self.url_hash {
            self.url_hash = h.clone();
            let (p, w) = parse_permalink(&h);
            self.warnings = w;
            self.replace_params(p, "the link in the address bar changed".into(), false);
        }
    }

    fn poll_screenshot(&mut self) {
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
    fn publish_status(&mut self, now: Instant) {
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
            platform::publish_status(&self.status_text(), &self.status_json().to_string());
            self.last_status = Some((now, key));
        }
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
