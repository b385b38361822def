//! The browser app (egui/eframe): a flight-sphere view of the kite, live plots, the
//! phase-averaged summary beside the Houska–Diehl baseline, controls for every parameter,
//! permalinks, exports and the paper's study. Built on [`crate::sim`] only — no physics here.
//!
//! Layout: [`KiteApp::show`] draws one frame; the submodules hold the pieces —
//! `state` (the live run and its capped buffers), `sphere` (3D projection and painting),
//! `plots`/`summary` (egui_plot plots and the Table-4 panel), `controls` (sliders, presets,
//! time controls), `permalink` (URL hash), `status` (the accessible status element),
//! `study_view` (reproduce the paper), `export` (files), and `web`/`native` (platform).

pub mod controls;
pub mod export;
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
use web as platform;

pub use permalink::{parse_permalink, to_permalink};

use crate::sim::{keys, Params};
use egui::{Color32, Key, Modifiers, RichText, Ui};
use plots::SecondPlot;
use serde_json::Value;
use sphere::{Camera, FlightScene, SphereGeometry};
use state::{LiveRun, Speed};
use status::Meter;
use std::sync::{Arc, Mutex};
use std::time::Duration;
use study_view::{Study, StudyRunner};
use web_time::Instant;

/// Below this width (points) the side panels collapse into a "Controls" window.
pub const NARROW_WIDTH: f32 = 700.0;
/// From this width (points) the plots get their own column right of the view.
pub const WIDE_WIDTH: f32 = 1100.0;
/// Least wall-time budget for simulating at "max", per frame, ms.
pub const MAX_BUDGET_MS: f64 = 10.0;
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
            dark: true,
            projector: false,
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

        if self.running || self.study.is_running() || self.screenshot_pending {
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
        let mut steps = 0;
        if self.running && self.run.crashed().is_none() {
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
            steps = self.run.advance(max_steps, || Instant::now() >= deadline);
            if steps < max_steps && self.speed.factor().is_some() {
                // Could not keep up: drop the backlog instead of spiralling.
                self.step_debt = 0.0;
            }
            if let Some(c) = self.run.crashed() {
                self.running = false;
                self.notice = Some((
                    format!("The kite crashed at {:.1} s: {}", c.time_s, c.reason),
                    now + Duration::from_secs(3600),
                ));
            }
        }
        if self.study.is_running() {
            let budget = if self.running && self.speed == Speed::Max {
                6.0
            } else {
                MAX_BUDGET_MS
            };
            self.advance_study(budget);
        }
        self.meter.tick(now, steps as f64 * dt);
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

    // --- actions ---

    fn apply(&mut self, ctx: &egui::Context, a: Action) {
        match a {
            Action::Set(key, v) => {
                let mut p = self.params.clone();
                if let Err(e) = keys::set(&mut p, key, v) {
                    self.flash(format!("Not applied: {e}"));
                    return;
                }
                if let Err(e) = keys::validate(&p) {
                    self.flash(format!("Not applied: {e}"));
                    return;
                }
                self.replace_params(p, format!("{key} changed"), true);
            }
            Action::Replace(p, why) => self.replace_params(*p, why, true),
            Action::Restart => self.restart("restart".into()),
            Action::ResetAll => {
                self.warnings.clear();
                self.speed = Speed::X10;
                self.camera = Camera::default();
                self.show_forces = false;
                self.show_trail = true;
                self.second_plot = SecondPlot::Off;
                self.running = true;
                self.replace_params(Params::default(), "Reset All".into(), true);
            }
            Action::TogglePause => {
                if self.run.crashed().is_none() {
                    self.running = !self.running;
                    self.step_debt = 0.0;
                }
            }
            Action::Step => {
                if !self.running && self.run.crashed().is_none() {
                    let n = (STEP_S / self.run.params().sim.dt_s).round() as u64;
                    let done = self.run.advance(n, || false);
                    self.meter
                        .tick(Instant::now(), done as f64 * self.run.params().sim.dt_s);
                }
            }
            Action::Speed(s) => {
                self.speed = s;
                self.step_debt = 0.0;
            }
            Action::ResetView => self.camera = Camera::default(),
            Action::CopyLink => {
                let msg = platform::copy_text(ctx, &platform::link_for(&self.hash));
                self.flash(msg);
            }
            Action::Export(kind) => self.export(ctx, kind),
            Action::OpenImport => {
                self.import_text = export::config_json(&self.params);
                self.import_errors.clear();
                self.import_open = true;
            }
            Action::ApplyImport => match export::import_config(&self.import_text) {
                Ok(p) => {
                    self.import_open = false;
                    self.replace_params(p, "imported config".into(), true);
                }
                Err(e) => self.import_errors = e,
            },
            Action::StartStudy => match StudyRunner::new(&Params::default()) {
                Ok(r) => {
                    self.study = Study::Running(Box::new(r));
                    self.tab = Tab::Study;
                }
                Err(e) => self.study = Study::Failed(e.to_string()),
            },
            Action::CancelStudy => {
                self.study = Study::Idle;
                self.flash("Study cancelled.".into());
            }
            Action::DismissWarnings => self.warnings.clear(),
            Action::SetTab(t) => self.tab = t,
        }
    }

    fn replace_params(&mut self, p: Params, why: String, write_url: bool) {
        self.params = p;
        self.restart(why);
        self.hash = to_permalink(&self.params);
        if self.hash.len() > permalink::MAX_HASH_LEN {
            self.flash(format!(
                "The link is {} characters long; links over {} characters are cut when opened.",
                self.hash.len(),
                permalink::MAX_HASH_LEN
            ));
        }
        if write_url {
            platform::write_hash(&self.hash);
            self.url_hash = if self.hash.is_empty() {
                String::new()
            } else {
                format!("#{}", self.hash)
            };
        }
    }

    fn restart(&mut self, why: String) {
        match LiveRun::new(&self.params) {
            Ok(r) => {
                if self.run.crashed().is_some() {
                    self.running = true;
                }
                self.run = r;
            }
            Err(e) => {
                self.flash(format!("Could not restart: {e}"));
                return;
            }
        }
        let (r, h) = (self.params.cable.length_m, self.params.ship.attach_height_m);
        if self.geom.r != r || self.geom.h_a != h {
            self.geom = SphereGeometry::new(r, h);
        }
        self.restarts += 1;
        self.step_debt = 0.0;
        self.notice = Some((
            format!(
                "Restarted ({why}): simulation and averaging start again; averaging starts after {:.0} s of flight.",
                self.run.discard_s()
            ),
            Instant::now() + Duration::from_secs(8),
        ));
    }

    fn flash(&mut self, msg: String) {
        self.message = Some((msg, Instant::now() + Duration::from_secs(6)));
    }

    fn save(&mut self, name: &str, mime: &str, bytes: &[u8]) {
        let msg = match platform::save_file(name, mime, bytes) {
            Ok(m) | Err(m) => m,
        };
        self.flash(msg);
    }

    fn export(&mut self, ctx: &egui::Context, kind: ExportKind) {
        match kind {
            ExportKind::ConfigJson => {
                let s = export::config_json(&self.params);
                self.save("kiteloop-config.json", "application/json", s.as_bytes());
            }
            ExportKind::WindowCsv => {
                let s = export::window_csv(&self.run.series);
                self.save("kiteloop-window.csv", "text/csv", s.as_bytes());
            }
            ExportKind::PhaseCsv => {
                let run = &self.run;
                let s = export::live_phase_csv(
                    (run.params().model.as_str(), &run.main_avg.curve),
                    (run.baseline().params().model.as_str(), &run.base_avg.curve),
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
            ExportKind::StudyCsv | ExportKind::StudyJson => {
                let Study::Done(d) = &self.study else {
                    self.flash("Run the study first.".into());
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

    // --- pieces of the layout ---

    fn top_bar(&mut self, ui: &mut Ui, narrow: bool) {
        ui.add_space(2.0);
        ui.horizontal_wrapped(|ui| {
            ui.heading(RichText::new("kiteloop").strong());
            let study_label = if narrow {
                "Paper study"
            } else {
                "Reproduce the paper"
            };
            for (t, label) in [(Tab::Flight, "Flight"), (Tab::Study, study_label)] {
                let mut text = label.to_string();
                if t == Tab::Study {
                    if let Study::Running(r) = &self.study {
                        text = format!("{label} ({:.0} %)", r.progress() * 100.0);
                    }
                }
                if ui.selectable_label(self.tab == t, text).clicked() {
                    self.actions.push(Action::SetTab(t));
                }
            }
            if narrow {
                if self.tab == Tab::Flight
                    && ui
                        .selectable_label(self.controls_open, "Controls")
                        .on_hover_text("Show or hide the parameter controls")
                        .clicked()
                {
                    self.controls_open = !self.controls_open;
                }
                ui.menu_button("More", |ui| self.file_and_view_buttons(ui));
            } else {
                ui.separator();
            }
            self.time_controls(ui);
            if !narrow {
                ui.separator();
                self.file_and_view_buttons(ui);
            }
        });
        ui.add_space(2.0);
    }

    /// Copy link, export, import, theme and text size.
    fn file_and_view_buttons(&mut self, ui: &mut Ui) {
        if ui
            .button("Copy link")
            .on_hover_text(
                "Copy a link that reproduces this run (every non-default parameter is in the URL)",
            )
            .clicked()
        {
            self.actions.push(Action::CopyLink);
        }
        ui.menu_button("Export", |ui| {
            for (k, label) in [
                (
                    ExportKind::ConfigJson,
                    "Config (JSON, for kiteloop run --config)",
                ),
                (ExportKind::WindowCsv, "Time series, last 30 s (CSV)"),
                (ExportKind::PhaseCsv, "Phase-averaged curves (CSV)"),
                (ExportKind::Png, "View (PNG)"),
            ] {
                if ui.button(label).clicked() {
                    self.actions.push(Action::Export(k));
                    ui.close();
                }
            }
        });
        if ui
            .button("Import...")
            .on_hover_text("Paste a JSON config (the CLI's format)")
            .clicked()
        {
            self.actions.push(Action::OpenImport);
        }
        if ui
            .button(if self.dark {
                "Light theme"
            } else {
                "Dark theme"
            })
            .on_hover_text("Switch between the dark and light theme")
            .clicked()
        {
            self.dark = !self.dark;
        }
        if ui
            .selectable_label(self.projector, "Large text")
            .on_hover_text("Projector mode: everything 1.5x larger")
            .clicked()
        {
            self.projector = !self.projector;
        }
    }

    fn status_bar(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            let text = self.status_text();
            let col = if self.run.crashed().is_some() {
                Color32::from_rgb(230, 80, 70)
            } else {
                ui.visuals().text_color()
            };
            ui.label(RichText::new(text).color(col));
            ui.separator();
            ui.label(
                RichText::new(format!(
                    "speed {} · {:.0}× real time · {:.0} fps",
                    self.speed.label(),
                    self.meter.sim_rate_x,
                    self.meter.fps
                ))
                .weak(),
            );
            if let Some((m, _)) = &self.message {
                ui.separator();
                ui.label(RichText::new(m).color(Color32::from_rgb(90, 170, 255)));
            }
        });
    }

    /// The flight view on top (`share` of the height) and the plots scrolling below it.
    fn view_above_plots(&mut self, ui: &mut Ui, share: f32) {
        self.warnings_banner(ui);
        let h = (ui.available_height() * share).clamp(220.0, 560.0);
        let rect = egui::Rect::from_min_size(ui.cursor().min, egui::vec2(ui.available_width(), h));
        // Draw the view in a child so its overlay buttons do not move the cursor; then
        // reserve its rectangle and put the plots below.
        let mut child = ui.new_child(egui::UiBuilder::new().max_rect(rect));
        self.flight(&mut child, rect);
        ui.advance_cursor_after_rect(rect);
        egui::ScrollArea::vertical()
            .id_salt("plots_scroll")
            .show(ui, |ui| self.plots_and_summary(ui));
    }

    fn warnings_banner(&mut self, ui: &mut Ui) {
        if self.warnings.is_empty() {
            return;
        }
        egui::Frame::new()
            .fill(Color32::from_rgba_unmultiplied(200, 140, 20, 40))
            .stroke(egui::Stroke::new(1.0, Color32::from_rgb(220, 160, 30)))
            .inner_margin(6.0)
            .corner_radius(4.0)
            .show(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    ui.label(
                        RichText::new(
                            "Warning: some link parameters were not used (defaults kept):",
                        )
                        .strong(),
                    );
                    if ui.small_button("Dismiss").clicked() {
                        self.actions.push(Action::DismissWarnings);
                    }
                });
                for w in &self.warnings {
                    ui.label(RichText::new(format!("• {w}")).small());
                }
            });
    }

    fn flight(&mut self, ui: &mut Ui, rect: egui::Rect) {
        let sim = self.run.sim();
        let scene = FlightScene {
            params: sim.params(),
            path_points: &sim.path().points,
            path_angles: &sim.path().angles,
            phase_origin: sim.path().phase_origin,
            out: sim.output(),
            trail: &self.run.trail,
            show_forces: self.show_forces,
            show_trail: self.show_trail,
        };
        sphere::flight_view(ui, rect, &mut self.camera, &self.geom, &scene);

        // Overlays: view buttons, restart notice, crash banner.
        let pad = 8.0;
        let btn = egui::Rect::from_min_size(
            rect.right_top() + egui::vec2(-104.0 - pad, pad),
            egui::vec2(104.0, 22.0),
        );
        if ui
            .put(btn, egui::Button::new("Reset view"))
            .on_hover_text("Back to the default camera")
            .clicked()
        {
            self.actions.push(Action::ResetView);
        }
        let fbtn = btn.translate(egui::vec2(0.0, 26.0));
        let mut forces = self.show_forces;
        if ui
            .put(fbtn, egui::Checkbox::new(&mut forces, "forces"))
            .on_hover_text("Show the force arrows on the kite")
            .changed()
        {
            self.show_forces = forces;
        }
        if let Some((msg, _)) = &self.notice {
            if self.run.crashed().is_none() {
                let r = egui::Rect::from_min_size(
                    rect.center_top() + egui::vec2(-rect.width().min(460.0) / 2.0, 40.0),
                    egui::vec2(rect.width().min(460.0), 40.0),
                );
                let painter = ui.painter_at(rect);
                painter.rect_filled(r, 6.0, Color32::from_rgba_unmultiplied(20, 20, 20, 200));
                let galley = painter.layout(
                    msg.clone(),
                    egui::FontId::proportional(13.0),
                    Color32::from_rgb(240, 200, 90),
                    r.width() - 16.0,
                );
                painter.galley(r.left_top() + egui::vec2(8.0, 4.0), galley, Color32::WHITE);
            }
        }
        if let Some(c) = self.run.crashed().cloned() {
            let w = rect.width().min(420.0);
            let r = egui::Rect::from_center_size(rect.center(), egui::vec2(w, 120.0));
            ui.scope_builder(egui::UiBuilder::new().max_rect(r), |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    ui.set_width(w - 20.0);
                    ui.label(
                        RichText::new(format!("Crashed at {:.1} s", c.time_s))
                            .strong()
                            .color(Color32::from_rgb(230, 80, 70)),
                    );
                    ui.label(format!("Why: {}.", c.reason));
                    ui.horizontal(|ui| {
                        if ui.button("Restart run").clicked() {
                            self.actions.push(Action::Restart);
                        }
                        if ui.button("Reset All").clicked() {
                            self.actions.push(Action::ResetAll);
                        }
                    });
                });
            });
        }
    }

    fn import_window(&mut self, ctx: &egui::Context) {
        let mut open = true;
        egui::Window::new("Import a JSON config")
            .open(&mut open)
            .default_width(480.0)
            .show(ctx, |ui| {
                ui.label("Paste a config in the CLI's format (nested groups or dotted keys); missing keys keep their defaults.");
                egui::ScrollArea::vertical().max_height(300.0).show(ui, |ui| {
                    ui.add(
                        egui::TextEdit::multiline(&mut self.import_text)
                            .code_editor()
                            .desired_rows(14)
                            .desired_width(f32::INFINITY),
                    );
                });
                for e in &self.import_errors {
                    ui.colored_label(Color32::from_rgb(230, 80, 70), e);
                }
                ui.horizontal(|ui| {
                    if ui.button("Apply").clicked() {
                        self.actions.push(Action::ApplyImport);
                    }
                    if ui.button("Cancel").clicked() {
                        self.import_open = false;
                    }
                });
            });
        if !open {
            self.import_open = false;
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
