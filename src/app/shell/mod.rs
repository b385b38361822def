//! The app's shell: [`KiteApp`] holds what the tabs share (parameters, the live run, time
//! controls, messages, style, the URL), draws the top and status bars, the Learn panel and
//! the dialogs, and hands the rest of the window to the current tab.

pub mod a11y;
pub mod actions;
pub mod challenge;
pub mod class_log;
pub mod dialogs;
pub mod fonts;
pub mod import_export;
pub mod layout;
pub mod learn;
pub mod link;
#[cfg(not(target_arch = "wasm32"))]
pub(crate) mod native;
pub mod page;
pub mod pipeline;
pub(crate) mod platform;
pub mod registry;
pub mod run_loop;
pub mod sentence;
pub mod shortcuts;
pub mod state;
pub mod status;
#[cfg(target_arch = "wasm32")]
pub mod web;

use crate::app::i18n;
use crate::app::tab::{Action, Tab, NARROW_WIDTH};
use crate::app::widgets::panels;
use crate::sim::Params;
use dialogs::Dialogs;
use egui::Ui;
use learn::LearnPanel;
use page::Page;
use pipeline::Pipeline;
use registry::Registry;
use state::AppState;
use web_time::Instant;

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

/// The app: the registry of tabs, what they share, the live runs, the Learn panel, the
/// dialogs and the page's side (URL, status element), and the queue of actions.
pub struct KiteApp {
    tabs: Registry,
    state: AppState,
    runs: Pipeline,
    learn: LearnPanel,
    dialogs: Dialogs,
    page: Page,
    actions: Vec<Action>,
}

impl Default for KiteApp {
    fn default() -> Self {
        Self::new_with_hash("")
    }
}

impl KiteApp {
    /// The app as eframe creates it: parameters from the page's URL hash.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        crate::app::engine::job::set_waker(&cc.egui_ctx);
        Self::new_with_hash(&platform::read_hash())
    }

    /// The app for a permalink hash (`#path.direction=up&…`, `#` optional). Bad entries keep
    /// their defaults and are listed in [`Self::warnings`].
    pub fn new_with_hash(hash: &str) -> Self {
        Self::with_tabs(crate::app::tabs::all(), hash)
    }

    /// The app with these tabs (the first is home) for a permalink hash: what
    /// [`Self::new_with_hash`] does with [`crate::app::tabs::all`]; a test adds a tab so.
    pub fn with_tabs(tabs: Vec<Box<dyn Tab>>, hash: &str) -> Self {
        let lang = state::initial_lang();
        i18n::set_lang(lang);
        platform::set_document_lang(lang.code());
        let mut tabs = Registry::new(tabs);
        let opened = link::read(&mut tabs, hash);
        let mut warnings = opened.warnings;
        tabs.show(opened.tab);
        let (runs, params) = first_runs(&tabs, opened.params, &mut warnings);
        if let Some(t) = opened.named.and_then(|k| tabs.get_mut(k)) {
            // A link that names a tab's job runs it (a teacher can send one).
            t.link_opened(&params);
        }
        let mut app = Self {
            tabs,
            state: AppState::new(params, warnings, lang, opened.class),
            runs,
            learn: LearnPanel::default(),
            dialogs: Dialogs::default(),
            page: Page::new(hash, Instant::now()),
            actions: Vec::new(),
        };
        app.page.hash = app.link_hash();
        if opened.lesson.is_some() {
            app.open_lesson(opened.lesson);
        }
        app
    }

    /// The permalink of the current parameters and tab (without `#`), with the open lesson
    /// and the teacher's settings.
    pub(crate) fn link_hash(&self) -> String {
        let tab = self.tabs.current().link(&self.state.params);
        link::join(&[
            link::lesson_entry(self.lesson()),
            tab,
            self.state.class.link(),
        ])
    }

    // --- getters (tests, status) ---

    /// The user's parameters (what the permalink holds).
    pub fn params(&self) -> &Params {
        &self.state.params
    }
    /// The live run of the tab showing.
    pub fn live(&self) -> &crate::app::engine::live::LiveRun {
        self.runs.live()
    }
    /// True while the simulation plays.
    pub fn running(&self) -> bool {
        self.runs.running
    }
    /// Embedded in another page, as `?embed=1` says on the web (tests).
    pub fn set_embed(&mut self, on: bool) {
        self.state.embed = on;
    }
    /// Pause or play.
    pub fn set_running(&mut self, on: bool) {
        self.runs.set_running(on);
    }
    /// Current speed.
    pub fn speed(&self) -> crate::app::engine::live::Speed {
        self.runs.speed
    }
    /// Warnings about the permalink or an import (each names the bad key).
    pub fn warnings(&self) -> &[String] {
        &self.state.warnings
    }
    /// The permalink hash of the current parameters (without `#`).
    pub fn permalink(&self) -> &str {
        &self.page.hash
    }
    /// Times the run was restarted (parameter changes, presets, restarts).
    pub fn restarts(&self) -> u64 {
        self.runs.restarts
    }
    /// The status sentence (see [`sentence::sentence`]).
    pub fn status_text(&self) -> String {
        self.runs.sentence()
    }
    /// The machine-readable state (the `data-state` attribute), as JSON.
    pub fn status_json(&self) -> serde_json::Value {
        let lesson = self.lesson();
        let s = status::Status::of(&self.runs, &self.state, &self.page, &self.tabs, lesson);
        serde_json::to_value(s).expect("the status serialises")
    }
    /// Every tab's key, in the registry's order (tests iterate it).
    pub fn tab_keys(&self) -> Vec<&'static str> {
        self.tabs.keys()
    }
    /// The key of the tab showing.
    pub fn tab(&self) -> &'static str {
        self.tabs.current_key()
    }
    /// The tab of type `T` (tests look inside tabs this way).
    pub fn tab_of<T: Tab>(&self) -> &T {
        self.tabs.get::<T>().expect("the tab is registered")
    }
    /// Take `steps` steps of the live run now, as the time controls would over some frames
    /// (tests; in worker mode the steps are queued).
    pub fn advance_live(&mut self, steps: u64) {
        self.runs.live_mut().advance(steps, || false);
    }
    /// Queue an action as if a control had been used (tests).
    pub fn push_action(&mut self, a: Action) {
        self.actions.push(a);
    }
    /// Apply the queued actions now, and draw what they changed in another frame.
    pub fn apply_actions(&mut self, ctx: &egui::Context) {
        let mut actions = std::mem::take(&mut self.actions);
        actions.extend(self.dialogs.take_picked_file());
        if !actions.is_empty() {
            ctx.request_repaint();
        }
        actions.into_iter().for_each(|a| self.apply(ctx, a));
    }

    // --- one frame ---

    /// Draw one frame into `ui` (the whole window) and advance the simulation.
    pub fn show(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        let now = Instant::now();
        self.page.frames += 1;
        i18n::set_lang(self.state.lang);
        self.state.apply_style(&ctx);
        let keys = shortcuts::pressed(ui, self.dialogs.shortcuts_open, &self.tabs);
        self.actions.extend(keys);

        let (runs, tabs, state) = (&mut self.runs, &mut self.tabs, &mut self.state);
        if let Some(why) = run_loop::simulate(runs, tabs, state, &mut self.page.meter, now) {
            self.worker_replaced(why);
        }
        run_loop::track_last_good(&mut self.state, &self.tabs, &self.runs);
        let sim_ms = now.elapsed().as_secs_f64() * 1e3;
        self.actions.extend(self.dialogs.take_screenshot());
        if let Some(hash) = self.page.poll_url(now) {
            self.follow_link(&hash);
        }

        let narrow = ctx.content_rect().width() < NARROW_WIDTH;
        let (side, _) = panels::panel_frames(ui);
        // The answer is worded now, before the tabs are borrowed for the frame.
        let lesson_answer = self.lesson_answer();
        let shared = self.state.shared(
            &self.runs,
            &self.page.meter,
            self.tabs.current_key(),
            self.learn.highlight(),
            narrow,
        );
        let (tabs, actions, dialogs, learn) = (
            &mut self.tabs,
            &mut self.actions,
            &mut self.dialogs,
            &mut self.learn,
        );
        let embed = self.state.embed;
        egui::Panel::top("top_bar").frame(side).show(ui, |ui| {
            layout::top_bar(
                ui,
                &shared,
                tabs,
                &mut dialogs.import_export,
                embed,
                actions,
            )
        });
        egui::Panel::bottom("status_bar")
            .frame(side)
            .show(ui, |ui| layout::status_bar(ui, &shared, embed, actions));
        if learn.open {
            egui::Panel::bottom("learn")
                .frame(side)
                .resizable(true)
                .default_size(ctx.content_rect().height() * 0.3)
                .show(ui, |ui| learn.ui(ui, lesson_answer.as_deref(), actions));
        }
        tabs.current_mut().ui(ui, &shared, actions);
        dialogs.import_export.window(&ctx, &shared, actions);
        class_log::window(&ctx, &shared, tabs, actions);
        shortcuts::overlay(&ctx, dialogs.shortcuts_open, tabs, actions);

        self.apply_actions(&ctx);
        let total_ms = now.elapsed().as_secs_f64() * 1e3;
        let cpu = self.page.eframe_cpu_ms;
        self.page.meter.work(sim_ms, total_ms - sim_ms, cpu);
        let key = status::key(&self.runs, &self.state, &self.tabs);
        if self.page.status_due(now, key) {
            platform::publish_status(&self.status_text(), &self.status_json().to_string());
        }
        // The live region's 2 s are counted when it is written (the end of the frame), not
        // from the frame's start: a long frame would otherwise shorten the gap the page sees.
        self.a11y_frame(&ctx, Instant::now());
        let pending = self.dialogs.screenshot_pending;
        run_loop::request_repaint(&ctx, &self.tabs, self.runs.running, pending);
    }

    /// The open lesson's answer from the app's numbers now, while it shows.
    pub(crate) fn lesson_answer(&self) -> Option<String> {
        learn::answer_now(
            &self.learn,
            (&self.state.params, &self.state.log.rows),
            self.runs.live(),
            &self.tabs,
        )
    }

    /// The open lesson step (0-based), if the panel is open.
    pub fn lesson(&self) -> Option<usize> {
        self.learn.open.then_some(self.learn.step)
    }

    /// The parallel text layer's state (tests).
    pub fn access(&self) -> &a11y::Layer {
        &self.page.access
    }

    /// The text layer's frame: it reads the app as it is at the frame's end, and the
    /// controls used in the page since the last frame queue their actions (applied at the
    /// next frame's end, which they ask for).
    pub fn a11y_frame(&mut self, ctx: &egui::Context, now: Instant) {
        let narrow = ctx.content_rect().width() < NARROW_WIDTH;
        let answer = self.lesson_answer();
        let mut layer = std::mem::replace(&mut self.page.access, a11y::Layer::new(now));
        let view = a11y_view(self, answer, narrow);
        let actions = layer.frame(ctx, &view, now);
        drop(view);
        self.page.access = layer;
        if !actions.is_empty() {
            self.actions.extend(actions);
            ctx.request_repaint();
        }
    }

    /// The text layer's content now (tests).
    pub fn a11y_content(&self) -> a11y::content::Content {
        let view = a11y_view(self, self.lesson_answer(), false);
        self.page.access.content_of(&view)
    }
}

/// The runs of the tab showing for the link's parameters, or, if those cannot fly (a
/// combination each key's range allows but the model rejects), for the defaults, saying so.
fn first_runs(tabs: &Registry, params: Params, warnings: &mut Vec<String>) -> (Pipeline, Params) {
    match Pipeline::new(&tabs.live_runs(&params)) {
        Ok(r) => (r, params),
        Err(e) => {
            warnings.push(i18n::controls::Ctl::UsingDefaults.fill(&[("error", &e)]));
            let params = Params::default();
            let runs = Pipeline::new(&tabs.live_runs(&params)).expect("defaults are valid");
            (runs, params)
        }
    }
}

/// What the text layer reads of `app` this frame.
fn a11y_view(app: &KiteApp, answer: Option<String>, narrow: bool) -> a11y::View<'_> {
    let shared = app.state.shared(
        &app.runs,
        &app.page.meter,
        app.tabs.current_key(),
        app.learn.highlight(),
        narrow,
    );
    let own = app.tabs.current().live_runs(&app.state.params);
    let dialog = &app.dialogs.import_export;
    a11y::View {
        shared,
        tabs: &app.tabs,
        own_run: own.and_then(|r| app.runs.find(&r)),
        restarts: app.runs.restarts,
        restart_why: app.state.restart_why.as_deref(),
        message: app.state.message.as_ref(),
        lesson: app.lesson(),
        answer,
        files: dialog.controls(),
        import_dialog: dialog.dialog_controls(),
    }
}

impl eframe::App for KiteApp {
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn ui(&mut self, ui: &mut Ui, frame: &mut eframe::Frame) {
        self.page.eframe_cpu_ms = frame.info().cpu_usage.unwrap_or(0.0) as f64 * 1e3;
        self.show(ui);
    }
}
