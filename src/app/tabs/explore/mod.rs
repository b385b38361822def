//! The Explore tab: parameter sweeps. The form (`form`: one or two keys with their ranges,
//! the directions and models, the run length, two presets) lives in the controls panel; the
//! central panel (`results`) shows the sweep's progress, its best point with "Fly this", the
//! plots (`plots`: lines for one key, a heat map for two), the rows and the exports.
//! The sweep itself is a batch job, in `runner`.

pub mod form;
mod form_controls;
mod lesson;
pub mod plots;
mod results;
pub mod runner;
pub mod seeds;

pub use form::{axis_label, plain_name, Form, COMMON_KEYS, PRESETS};
pub use runner::{Phase, SweepRun};

use crate::app::control::Control;
use crate::app::engine::job::JobTiming;
use crate::app::engine::live::LiveRun;
use crate::app::formats::permalink::{self, to_permalink};
use crate::app::i18n::controls::Ctl;
use crate::app::i18n::explore::Ex;
use crate::app::tab::{Action, File, Reply, Shared, Tab, TabInfo, Work};
use crate::app::tabs::explore::plots::HeatChoice;
use crate::app::widgets::controls::ControlsPanel;
use crate::app::widgets::panels::{controls_side, panel_frames, warnings_banner};
use crate::app::widgets::spot::{outline, Facts, Spot};
use crate::sim::sweep::{self, Axis, Metric, SweepRow, SweepSpec};
use crate::sim::Params;
use egui::Ui;
use serde::Serialize;
use serde_json::Value;
use web_time::Instant;

/// The tab's key: its name in the link (`view=`), the status and its [`Action::Press`]es.
pub const KEY: &str = "explore";
/// Its results (what a lesson points at).
pub const RESULTS: &str = "results";
/// The preset a lesson about its results runs (index into `PRESETS`: "Figure size").
pub const FIGURE_SIZE_PRESET: usize = 0;

/// The Explore tab's own state: the form, the sweep, and what the plots show.
pub struct ExploreView {
    pub form: Form,
    pub run: Option<SweepRun>,
    /// The metric of the heat map and the best point.
    pub metric: Metric,
    heat: HeatChoice,
    /// Fit the line plots' y axes to the data (else they start at 0).
    pub zoom: bool,
    /// Why the last start failed.
    error: Option<String>,
    controls: ControlsPanel,
    /// The sweep a link named (and its gust patterns), until the link's parameters are
    /// known.
    linked: Option<(SweepSpec, Option<crate::sim::sweep_seeds::Seeds>)>,
}

impl ExploreView {
    pub fn new(params: &Params) -> Self {
        Self {
            form: Form::new(params),
            run: None,
            metric: Metric::Mean,
            heat: HeatChoice::default(),
            zoom: false,
            error: None,
            controls: ControlsPanel::default(),
            linked: None,
        }
    }

    /// Fill the form with preset `i` of [`PRESETS`] (ignored if there is no such preset).
    pub fn load_preset(&mut self, i: usize) {
        let Some((_, _, axes)) = PRESETS.get(i) else {
            return;
        };
        let spec = SweepSpec {
            axes: axes.iter().filter_map(|a| Axis::parse(a).ok()).collect(),
            ..SweepSpec::default()
        };
        self.form.load(&spec);
    }

    /// Take a link's sweep (and its run length) into the form.
    pub fn load_link(&mut self, params: &Params, spec: &SweepSpec) {
        self.form.durations_from(params);
        self.form.load(spec);
    }

    /// Start the form's sweep on `params`; false (the error shown) if it cannot start.
    pub fn start(&mut self, params: &Params) -> bool {
        self.form.follow_quick_run(params);
        let started = self.form.base(params).and_then(|base| {
            let seeds = seeds::seeds_of(self.form.seeds);
            SweepRun::new(self.form.spec(), base, seeds).map_err(|e| e.0.replace("--", ""))
        });
        match started {
            Ok(r) => {
                self.heat = HeatChoice::for_spec(&r.spec);
                self.run = Some(r);
                self.error = None;
                true
            }
            Err(e) => {
                self.error = Some(Ex::CannotRun.fill(&[("error", &e)]));
                false
            }
        }
    }

    /// The sweep's rows as a file, as `kiteloop sweep` writes them.
    fn export(&self, csv: bool) -> Reply {
        let Some(run) = &self.run else {
            return Reply {
                flash: Some(Ctl::SweepFirst.t().into()),
                ..Reply::default()
            };
        };
        let file = if csv {
            let rows: Vec<_> = run.rows().cloned().collect();
            let csv = crate::sim::sweep::rows_csv(run.keys(), &rows);
            File::new("kiteloop-sweep.csv", "text/csv", csv)
        } else {
            let json = serde_json::to_string_pretty(&run.report()).expect("serialises");
            File::new("kiteloop-sweep.json", "application/json", json)
        };
        Reply {
            save: Some(file),
            ..Reply::default()
        }
    }

    pub fn cancel(&mut self) {
        if let Some(r) = &mut self.run {
            r.cancel();
        }
    }

    pub fn is_running(&self) -> bool {
        self.run
            .as_ref()
            .is_some_and(|r| r.phase() == Phase::Running)
    }

    /// True while the sweep runs on worker threads.
    pub fn in_workers(&self) -> bool {
        self.is_running() && self.run.as_ref().is_some_and(|r| r.workers() > 0)
    }

    /// Advance a running sweep by up to `budget_ms` of wall time.
    pub fn advance(&mut self, budget_ms: f64) {
        if let Some(r) = &mut self.run {
            r.advance(Instant::now() + std::time::Duration::from_secs_f64(budget_ms / 1e3));
        }
    }

    /// The permalink of this tab: the view and, once a sweep ran, that sweep (its spec and its
    /// base parameters, the run length included), so the link runs it again; before that
    /// only `params` (a link must not start a sweep nobody asked for).
    pub fn link(&self, params: &Params) -> String {
        let mut parts = vec![format!("{}=explore", permalink::VIEW_KEY)];
        let base = match &self.run {
            Some(r) => {
                for (k, v) in r.spec.to_link_pairs() {
                    parts.push(format!("{k}={}", link_value(&v)));
                }
                if let Some(s) = r.seeds {
                    parts.push(format!("{}={}:{}", seeds::LINK_KEY, s.lo, s.hi));
                }
                &r.base
            }
            None => params,
        };
        let p = to_permalink(base);
        if !p.is_empty() {
            parts.push(p);
        }
        parts.join("&")
    }

    /// The rows known so far (none before a sweep ran).
    pub fn rows(&self) -> Vec<&SweepRow> {
        self.run
            .as_ref()
            .map(|r| r.rows().collect())
            .unwrap_or_default()
    }

    /// Progress of the sweep in [0, 1] (0 before one ran).
    pub fn progress(&self) -> f64 {
        self.run.as_ref().map_or(0.0, |r| r.progress())
    }

    /// The best usable row by the chosen metric, among the rows on screen: with two keys
    /// the heat map shows one direction and model, and the best named above it is that
    /// map's (a best from the map not shown would name a cell the class cannot find).
    pub fn best(&self) -> Option<SweepRow> {
        let run = self.run.as_ref()?;
        sweep::best(run.rows().filter(|r| self.on_map(run, r)), self.metric).cloned()
    }

    /// `r` is on screen: every row beside one key's lines, the map's direction and model's
    /// beside two keys' heat map.
    fn on_map(&self, run: &SweepRun, r: &SweepRow) -> bool {
        run.spec.axes.len() < 2
            || (r.direction == self.heat.direction.as_str() && r.model == self.heat.model.as_str())
    }

    /// For the status element.
    pub fn status(&self) -> ExploreStatus<'_> {
        match &self.run {
            None => ExploreStatus {
                state: "idle",
                progress: 0.0,
                workers: 0,
                elapsed_s: 0.0,
                timing: JobTiming::default(),
                rows: Vec::new(),
            },
            Some(r) => ExploreStatus {
                state: r.phase().key(),
                progress: r.progress(),
                workers: r.workers(),
                elapsed_s: r.elapsed_s(),
                timing: r.timing(),
                rows: r.rows().collect(),
            },
        }
    }
}

/// A sweep entry's value for the link: percent-encoded, but with its `:` and `,` kept
/// (they are safe in a fragment and keep the link readable).
fn link_value(v: &str) -> String {
    permalink::percent_encode(v)
        .replace("%3A", ":")
        .replace("%2C", ",")
}

/// The Explore tab's part of the status element (`explore`).
#[derive(Serialize)]
pub struct ExploreStatus<'a> {
    /// "idle", "running", "done" or "cancelled".
    pub state: &'static str,
    /// Share of the sweep done, in [0, 1].
    pub progress: f64,
    /// Workers the sweep runs on (0: on the page).
    pub workers: usize,
    /// Wall time since the sweep started (until it ended), s.
    pub elapsed_s: f64,
    /// Where the wall time went (`first_result_s`, `compute_s`).
    pub timing: JobTiming,
    /// The rows known so far, in row order (as `kiteloop sweep --format json` has them).
    pub rows: Vec<&'a SweepRow>,
}

impl Tab for ExploreView {
    fn info(&self) -> TabInfo {
        TabInfo {
            key: KEY,
            link_names: &[],
            label: Ctl::TabExplore.t(),
            short_label: Ctl::TabExplore.t(),
            tooltip: Ctl::TabExploreTip.t(),
            shortcut: (egui::Key::E, Ctl::ScExplore.t()),
            runs_jobs: true,
            chooses_direction: true,
        }
    }

    fn own_controls(&self, shared: &Shared) -> Vec<Control> {
        let mut out = self.form_controls(shared);
        if let Some(run) = &self.run {
            out.push(Control::tab_toggle(
                KEY,
                "zoom",
                crate::app::i18n::flight::Fl::Zoom.t(),
                crate::app::i18n::flight::Fl::ZoomTip.t(),
                self.zoom,
            ));
            let best = crate::sim::sweep::best(run.rows(), self.metric);
            out.extend(best.and_then(|b| results::fly_this_control(run, b, shared)));
            out.extend([
                Control::button(
                    "sweep-export-csv",
                    Ex::ExportCsv.t().into(),
                    Ex::ExportCsvTip.t().into(),
                    Action::press(KEY, "export-csv"),
                ),
                Control::button(
                    "sweep-export-json",
                    Ex::ExportJson.t().into(),
                    Ex::ExportJsonTip.t().into(),
                    Action::press(KEY, "export-json"),
                ),
            ]);
        }
        out
    }

    fn link(&self, params: &Params) -> String {
        ExploreView::link(self, params)
    }

    fn take_link(&mut self, rest: &mut String) -> (Vec<String>, bool) {
        let (left, seeds, bad_seeds) = seeds::split_seeds(rest);
        let (left, spec, mut warnings) = permalink::split_sweep(&left);
        *rest = left;
        warnings.extend(bad_seeds.map(|w| format!("{w}; no sweep started")));
        let spec = spec.filter(|_| warnings.is_empty());
        let named = spec.is_some();
        self.linked = spec.map(|s| (s, seeds));
        (warnings, named)
    }

    fn link_opened(&mut self, params: &Params) {
        if let Some((spec, seeds)) = self.linked.take() {
            self.load_link(params, &spec);
            self.form.seeds = seeds.map_or(1, |s| s.count() as u32);
            self.start(params);
        }
    }

    fn on_action(&mut self, action: &Action, params: &Params) -> Option<Reply> {
        let Action::Press { id, arg, .. } = action else {
            return None;
        };
        match *id {
            "run" | "preset" => {
                if let Some(i) = arg.as_u64().filter(|_| *id == "preset") {
                    self.load_preset(i as usize);
                }
                let started = self.start(params);
                Some(Reply {
                    show: true,
                    // The address bar holds the sweep, so a reload or a copied link runs it.
                    write_url: started,
                    flash: started.then(|| Ctl::SweepStarted.t().into()),
                    ..Reply::default()
                })
            }
            "cancel" => {
                self.cancel();
                Some(Reply {
                    flash: Some(Ctl::SweepCancelled.t().into()),
                    ..Reply::default()
                })
            }
            "export-csv" | "export-json" => Some(self.export(*id == "export-csv")),
            "zoom" => {
                self.zoom = arg.as_bool()?;
                Some(Reply::default())
            }
            field => self.form.set(field, arg, params).then(Reply::default),
        }
    }

    fn advance(&mut self, budget_ms: f64, _front: bool) {
        ExploreView::advance(self, budget_ms);
    }

    fn work(&self) -> Option<Work> {
        self.is_running().then(|| Work {
            progress: ExploreView::progress(self),
            in_workers: self.in_workers(),
        })
    }

    fn status(&self, _run: Option<&LiveRun>) -> Option<Value> {
        serde_json::to_value(ExploreView::status(self)).ok()
    }

    fn readouts(&self, _run: Option<&LiveRun>) -> Vec<(&'static str, String, String)> {
        results::readouts(self.run.as_ref(), self.best().as_ref(), self.metric)
    }

    fn answer(&self, part: &'static str, _run: &LiveRun, _facts: &Facts) -> Option<String> {
        if part != RESULTS {
            return None;
        }
        let run = self.run.as_ref();
        let sweep = lesson::Sweep {
            rows: self.rows(),
            progress: self.is_running().then(|| ExploreView::progress(self)),
            axes: run.map_or_else(Vec::new, |r| r.spec.axes.clone()),
            map: run
                .filter(|r| r.spec.axes.len() > 1)
                .map(|_| (self.heat.direction, self.heat.model)),
        };
        Some(lesson::answer(&sweep))
    }

    /// A lesson about its results runs the figure-size preset.
    fn lesson_setup(&mut self, spot: Spot, shows: bool, params: &Params) {
        if shows && spot == Spot::Part(KEY, RESULTS) {
            self.load_preset(FIGURE_SIZE_PRESET);
            self.start(params);
        }
    }

    fn ui(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let (_, central) = panel_frames(ui);
        let mut open = self.controls.open;
        controls_side(ui, shared, &mut open, |ui| {
            self.form_ui(ui, shared, actions)
        });
        self.controls.open = open;
        egui::CentralPanel::default().frame(central).show(ui, |ui| {
            let out = egui::ScrollArea::vertical()
                .id_salt("explore_scroll")
                .show(ui, |ui| {
                    warnings_banner(ui, shared, actions);
                    ui.heading(Ex::Heading.t());
                    self.results(ui, shared, actions);
                });
            outline(
                ui,
                out.inner_rect,
                shared.highlight,
                Spot::Part(KEY, RESULTS),
            );
        });
    }

    fn top_bar(&mut self, ui: &mut Ui, shared: &Shared, _actions: &mut Vec<Action>) {
        self.controls.toggle(ui, shared);
    }
}
