//! The Explore tab: parameter sweeps. The form (one or two keys with their ranges, the
//! directions and models, the run length, two presets) lives in the controls panel; the
//! central panel shows the sweep's progress, its best point with "Fly this", the plots
//! (`explore_plots`: lines for one key, a heat map for two), the rows and the exports.
//! The sweep itself is a batch job, in `runner`.

pub mod plots;
pub mod runner;

pub use crate::app::tabs::explore::runner::{Phase, SweepRun};

use crate::app::engine::live::LiveRun;
use crate::app::formats::permalink::{self, to_permalink};
use crate::app::i18n::controls::Ctl;
use crate::app::i18n::explore::{direction_name, field_text, parse_field, value, Ex};
use crate::app::i18n::files::Files;
use crate::app::i18n::{common::Common, num};
use crate::app::tab::{Action, ExportKind, LessonSetup, Reply, Shared, Tab};
use crate::app::tabs::explore::plots::{heat_map, line_plots, rows_table, HeatChoice};
use crate::app::widgets::controls::{tooltip, ControlsPanel};
use crate::app::widgets::panels::{controls_side, panel_frames, warnings_banner};
use crate::app::widgets::spot::{outline, Facts, Spot};
use crate::app::widgets::theme;
use crate::sim::keys::{self, Kind};
use crate::sim::sweep::{
    self, Axis, Metric, SweepRow, SweepSpec, QUICK_DISCARD_S, QUICK_DURATION_S,
};
use crate::sim::{Direction, Model, Params};
use egui::{RichText, Ui};
use serde::Serialize;
use serde_json::Value;
use web_time::Instant;

/// The keys offered first: (key, plain name, default range lo, hi, points).
pub const COMMON_KEYS: [(&str, Ex, f64, f64, usize); 8] = [
    ("path.width_deg", Ex::KeyWidth, 20.0, 60.0, 9),
    ("path.height_deg", Ex::KeyHeight, 5.0, 25.0, 5),
    (
        "path.centre_colatitude_deg",
        Ex::KeyColatitude,
        50.0,
        75.0,
        6,
    ),
    ("path.offset_azimuth_deg", Ex::KeyOffset, 0.0, 30.0, 7),
    ("controller.kp", Ex::KeyKp, 1.0, 5.0, 5),
    ("controller.kd", Ex::KeyKd, 0.5, 1.7, 4),
    ("controller.tr_s", Ex::KeyTr, 0.2, 1.0, 5),
    ("wind.speed_ref_m_s", Ex::KeyWind, 5.0, 12.0, 8),
];

/// The presets: name, what it does, and its axes (`KEY:LO:HI:N`); both directions, seed.
pub const PRESETS: [(Ex, Ex, [&str; 2]); 2] = [
    (
        Ex::PresetSize,
        Ex::PresetSizeTip,
        ["path.width_deg:20:60:9", "path.height_deg:5:25:5"],
    ),
    (
        Ex::PresetGains,
        Ex::PresetGainsTip,
        ["controller.kp:1:5:5", "controller.kd:0.5:1.7:4"],
    ),
];

/// A key's plain name in the page's language ("figure width"; the dotted key itself for
/// the others).
pub fn plain_name(key: &str) -> &str {
    COMMON_KEYS
        .iter()
        .find(|c| c.0 == key)
        .map_or(key, |c| c.1.t())
}

/// A number field in the page's language (a decimal comma in French, typed or shown).
fn field(x: &mut f64) -> egui::DragValue<'_> {
    egui::DragValue::new(x)
        .custom_formatter(field_text)
        .custom_parser(parse_field)
}

/// A key's plain name with its unit, for axis labels: "figure width (deg)".
pub fn axis_label(key: &str) -> String {
    match keys::spec(key).map_or("", |s| s.unit) {
        "" => plain_name(key).to_string(),
        u => format!("{} ({u})", plain_name(key)),
    }
}

/// The default range of a key: the listed one, else its default value ±50 % within range.
fn default_axis(key: &str) -> Axis {
    if let Some(c) = COMMON_KEYS.iter().find(|c| c.0 == key) {
        return Axis {
            key: key.into(),
            lo: c.2,
            hi: c.3,
            n: c.4,
        };
    }
    let d = keys::get(&Params::default(), key)
        .and_then(|v| v.as_f64())
        .unwrap_or(1.0);
    let (a, b) = (0.5 * d, 1.5 * d);
    let (mut lo, mut hi) = if d == 0.0 {
        (0.0, 1.0)
    } else {
        (a.min(b), a.max(b))
    };
    if let Some(Kind::Real { lo: a, hi: b, .. }) = keys::spec(key).map(|s| s.kind) {
        (lo, hi) = (lo.clamp(a, b), hi.clamp(a, b));
    }
    Axis {
        key: key.into(),
        lo,
        hi,
        n: 5,
    }
}

/// The sweep as edited in the form.
#[derive(Clone, Debug, PartialEq)]
pub struct Form {
    pub axes: [Axis; 2],
    /// Vary the second key too (a grid).
    pub two: bool,
    /// Down, up.
    pub directions: [bool; 2],
    /// Seed, Houska–Diehl.
    pub models: [bool; 2],
    pub duration_s: f64,
    pub discard_s: f64,
}

impl Form {
    /// The form for `params`: the run length from them if the link set it, else the quick one.
    fn new(params: &Params) -> Self {
        let mut f = Self {
            axes: [
                default_axis("path.width_deg"),
                default_axis("path.height_deg"),
            ],
            two: false,
            directions: [true, true],
            models: [true, false],
            duration_s: QUICK_DURATION_S,
            discard_s: QUICK_DISCARD_S,
        };
        f.durations_from(params);
        f
    }

    fn durations_from(&mut self, p: &Params) {
        let d = Params::default().sim;
        if p.sim.duration_s != d.duration_s || p.sim.discard_s != d.discard_s {
            (self.duration_s, self.discard_s) = (p.sim.duration_s, p.sim.discard_s);
        }
    }

    /// Fill the form from a spec (a link, a preset).
    pub fn load(&mut self, spec: &SweepSpec) {
        self.two = spec.axes.len() > 1;
        for (slot, a) in self.axes.iter_mut().zip(&spec.axes) {
            *slot = a.clone();
        }
        self.directions = [Direction::Down, Direction::Up].map(|d| spec.directions.contains(&d));
        self.models = [Model::Seed, Model::HouskaDiehl].map(|m| spec.models.contains(&m));
    }

    /// The spec the form describes (check it with [`SweepSpec::check`]).
    pub fn spec(&self) -> SweepSpec {
        SweepSpec {
            axes: self.axes[..if self.two { 2 } else { 1 }].to_vec(),
            directions: [Direction::Down, Direction::Up]
                .into_iter()
                .zip(self.directions)
                .filter(|x| x.1)
                .map(|x| x.0)
                .collect(),
            models: [Model::Seed, Model::HouskaDiehl]
                .into_iter()
                .zip(self.models)
                .filter(|x| x.1)
                .map(|x| x.0)
                .collect(),
        }
    }

    /// `params` with the form's run length; the error names the key, value and range.
    pub fn base(&self, params: &Params) -> Result<Params, String> {
        let mut p = params.clone();
        keys::set(&mut p, "sim.duration_s", self.duration_s.into()).map_err(|e| e.to_string())?;
        keys::set(&mut p, "sim.discard_s", self.discard_s.into()).map_err(|e| e.to_string())?;
        keys::validate(&p).map_err(|e| e.to_string())?;
        Ok(p)
    }

    /// Why the form cannot run, if it cannot.
    pub fn problem(&self, params: &Params) -> Option<String> {
        // The core's messages name the CLI's flags (`--vary KEY: …`); here they are fields.
        let spec = self.spec().check().err().map(|e| e.0.replace("--", ""));
        let problem = spec.or_else(|| self.base(params).err())?;
        Some(Ex::CannotRun.fill(&[("error", &problem)]))
    }
}

/// The Explore tab's own state: the form, the sweep, and what the plots show.
pub struct ExploreView {
    pub form: Form,
    pub run: Option<SweepRun>,
    /// The metric of the heat map and the best point.
    pub metric: Metric,
    heat: HeatChoice,
    /// Why the last start failed.
    error: Option<String>,
    controls: ControlsPanel,
    /// The sweep a link named, until the link's parameters are known.
    linked: Option<SweepSpec>,
}

impl ExploreView {
    pub fn new(params: &Params) -> Self {
        Self {
            form: Form::new(params),
            run: None,
            metric: Metric::Mean,
            heat: HeatChoice::default(),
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
        let started = self.form.base(params).and_then(|base| {
            SweepRun::new(self.form.spec(), base).map_err(|e| e.0.replace("--", ""))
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
    fn export(&self, kind: ExportKind) -> Reply {
        let Some(run) = &self.run else {
            return Reply {
                flash: Some(Ctl::SweepFirst.t().into()),
                ..Reply::default()
            };
        };
        let save = if kind == ExportKind::SweepCsv {
            let rows: Vec<_> = run.rows().cloned().collect();
            let csv = crate::sim::sweep::rows_csv(run.keys(), &rows);
            ("kiteloop-sweep.csv", "text/csv", csv)
        } else {
            let json = serde_json::to_string_pretty(&run.report()).expect("serialises");
            ("kiteloop-sweep.json", "application/json", json)
        };
        Reply {
            save: Some((save.0, save.1, save.2.into_bytes())),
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

    /// The best usable row by the chosen metric.
    pub fn best(&self) -> Option<SweepRow> {
        sweep::best(self.run.as_ref()?.rows(), self.metric).cloned()
    }

    /// For the status element.
    pub fn status(&self) -> ExploreStatus<'_> {
        match &self.run {
            None => ExploreStatus {
                state: "idle",
                progress: 0.0,
                workers: 0,
                elapsed_s: 0.0,
                rows: Vec::new(),
            },
            Some(r) => ExploreStatus {
                state: r.phase().key(),
                progress: r.progress(),
                workers: r.workers(),
                elapsed_s: r.elapsed_s(),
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
    /// The rows known so far, in row order (as `kiteloop sweep --format json` has them).
    pub rows: Vec<&'a SweepRow>,
}

/// One key's choice (the common keys, then every other real key under "Advanced"), range
/// and points.
fn axis_editor(ui: &mut Ui, id: &str, axis: &mut Axis) {
    let before = axis.key.clone();
    egui::ComboBox::from_id_salt(id)
        .selected_text(plain_name(&axis.key))
        .width(220.0)
        .show_ui(ui, |ui| {
            for (k, name, ..) in COMMON_KEYS {
                let unit = keys::spec(k).map_or("", |s| s.unit);
                let text = format!("{} ({unit})", name.t());
                ui.selectable_value(&mut axis.key, k.to_string(), text);
            }
            ui.separator();
            ui.label(RichText::new(Ex::Advanced.t()).strong());
            for s in keys::specs()
                .iter()
                .filter(|s| matches!(s.kind, Kind::Real { .. }))
            {
                // The run length is the form's own.
                let own = s.key == "sim.duration_s" || s.key == "sim.discard_s";
                if COMMON_KEYS.iter().all(|c| c.0 != s.key) && !own {
                    ui.selectable_value(&mut axis.key, s.key.to_string(), s.key)
                        .on_hover_text(tooltip(s));
                }
            }
        })
        .response
        .on_hover_text(Ex::KeyTip.t());
    if axis.key != before {
        *axis = default_axis(&axis.key);
    }
    let unit = axis.unit();
    let speed = ((axis.hi - axis.lo).abs() / 100.0).max(1e-3);
    ui.horizontal(|ui| {
        ui.label(Ex::From.t());
        ui.add(field(&mut axis.lo).speed(speed).suffix(format!(" {unit}")))
            .on_hover_text(Ex::FromTip.t());
        ui.label(Ex::To.t());
        ui.add(field(&mut axis.hi).speed(speed).suffix(format!(" {unit}")))
            .on_hover_text(Ex::ToTip.t());
    });
    ui.horizontal(|ui| {
        ui.label(Ex::Points.t());
        ui.add(
            egui::DragValue::new(&mut axis.n)
                .range(sweep::MIN_AXIS_POINTS..=sweep::MAX_AXIS_POINTS),
        )
        .on_hover_text(Ex::PointsTip.fill(&[
            ("min", &sweep::MIN_AXIS_POINTS),
            ("max", &sweep::MAX_AXIS_POINTS),
        ]));
    });
}

impl ExploreView {
    /// The form: presets, keys, directions, models, run length, Run/Cancel.
    fn form_ui(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        ui.heading(Ex::Sweep.t());
        ui.horizontal_wrapped(|ui| {
            ui.label(Ex::Presets.t());
            for (i, (name, tip, _)) in PRESETS.iter().enumerate() {
                if ui.button(name.t()).on_hover_text(tip.t()).clicked() {
                    self.load_preset(i);
                    actions.push(Action::StartSweep);
                }
            }
        });
        ui.separator();
        let f = &mut self.form;
        ui.strong(Ex::FirstKey.t());
        axis_editor(ui, "explore_key_1", &mut f.axes[0]);
        ui.checkbox(&mut f.two, Ex::SecondKey.t())
            .on_hover_text(Ex::SecondKeyTip.t());
        if f.two {
            axis_editor(ui, "explore_key_2", &mut f.axes[1]);
        }
        ui.separator();
        choices_ui(ui, f);
        run_length_ui(ui, f);
        let problem = f.problem(shared.params);
        ui.label(Ex::RunsOf.fill(&[("rows", &f.spec().rows()), ("s", &num(f.duration_s, 0))]));
        if let Some(p) = &problem {
            ui.colored_label(theme::ink(theme::BAD), p);
        }
        ui.horizontal(|ui| {
            let running = self.is_running();
            if ui
                .add_enabled(
                    problem.is_none() && !running,
                    egui::Button::new(Ex::Run.t()),
                )
                .on_hover_text(Ex::RunTip.t())
                .on_disabled_hover_text(Ex::RunDisabledTip.t())
                .clicked()
            {
                actions.push(Action::StartSweep);
            }
            if ui
                .add_enabled(running, egui::Button::new(Ex::Cancel.t()))
                .on_hover_text(Ex::CancelTip.t())
                .clicked()
            {
                actions.push(Action::CancelSweep);
            }
        });
        if let Some(e) = &self.error {
            ui.colored_label(theme::ink(theme::BAD), e);
        }
    }

    /// Progress, best point, plots, rows and exports.
    fn results(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let Some(run) = &self.run else {
            ui.label(Ex::Intro.t());
            return;
        };
        let (known, all) = run.counts();
        progress_ui(ui, run, actions);
        if run.phase() == Phase::Running {
            ui.weak(Ex::LiveWaits.t());
        }
        ui.horizontal_wrapped(|ui| {
            ui.label(Ex::BestBy.t());
            for m in Metric::ALL {
                let tip = if m.higher_is_better() {
                    Ex::Higher
                } else {
                    Ex::Lower
                };
                ui.selectable_value(&mut self.metric, m, Ex::metric(m).t())
                    .on_hover_text(tip.t());
            }
        });
        let best = self.best();
        let run = self.run.as_ref().expect("checked");
        best_ui(ui, run, best.as_ref(), self.metric, shared, actions);
        ui.separator();
        let rows: Vec<&SweepRow> = run.rows().collect();
        if run.spec.axes.len() == 1 {
            line_plots(ui, &run.spec, &rows, best.as_ref());
        } else {
            heat_map(ui, &run.spec, &rows, self.metric, &mut self.heat);
        }
        ui.separator();
        ui.horizontal_wrapped(|ui| {
            ui.strong(Ex::Rows.fill(&[("known", &known), ("all", &all)]));
            exports_ui(ui, actions);
        });
        rows_table(ui, run.keys(), &rows);
    }
}

/// The directions and models to fly.
fn choices_ui(ui: &mut Ui, f: &mut Form) {
    ui.horizontal_wrapped(|ui| {
        ui.label(Ex::Directions.t());
        ui.checkbox(&mut f.directions[0], Common::DirDown.t())
            .on_hover_text(Ex::DownTip.t());
        ui.checkbox(&mut f.directions[1], Common::DirUp.t())
            .on_hover_text(Ex::UpTip.t());
    });
    ui.horizontal_wrapped(|ui| {
        ui.label(Ex::Models.t());
        ui.checkbox(&mut f.models[0], Ex::model(Model::Seed).t())
            .on_hover_text(Ex::SeedTip.t());
        ui.checkbox(&mut f.models[1], Ex::model(Model::HouskaDiehl).t())
            .on_hover_text(Ex::HdTip.t());
    });
}

/// Each run's length and its discarded start.
fn run_length_ui(ui: &mut Ui, f: &mut Form) {
    ui.horizontal(|ui| {
        ui.label(Ex::EachRun.t());
        ui.add(field(&mut f.duration_s).range(1.0..=1e6).suffix(" s"))
            .on_hover_text(tooltip(keys::spec("sim.duration_s").expect("key")));
        ui.label(Ex::Discarding.t());
        ui.add(field(&mut f.discard_s).range(0.0..=1e6).suffix(" s"))
            .on_hover_text(tooltip(keys::spec("sim.discard_s").expect("key")));
    });
}

/// The progress bar, where the runs fly and what is done, with Cancel while it runs.
fn progress_ui(ui: &mut Ui, run: &SweepRun, actions: &mut Vec<Action>) {
    let (known, all) = run.counts();
    ui.horizontal_wrapped(|ui| {
        let bar = egui::ProgressBar::new(run.progress() as f32)
            .show_percentage()
            .desired_width((ui.available_width() * 0.5).min(320.0));
        ui.add(bar).on_hover_text(Ex::ProgressTip.t());
        ui.label(progress_text(run, known, all));
        if run.phase() == Phase::Running
            && ui
                .button(Ex::Cancel.t())
                .on_hover_text(Ex::CancelTip.t())
                .clicked()
        {
            actions.push(Action::CancelSweep);
        }
    });
}

/// "3 of 6 runs done on the page, about 12 s left", "6 runs done in 4.2 s", …
fn progress_text(run: &SweepRun, known: usize, all: usize) -> String {
    match run.phase() {
        Phase::Running => {
            let eta = run
                .eta_s()
                .map_or(String::new(), |s| Ex::Eta.fill(&[("s", &num(s, 0))]));
            let where_ = match run.workers() {
                0 => Ex::OnPage.t().to_string(),
                1 => Ex::OnWorker.fill(&[("n", &1)]),
                n => Ex::OnWorkers.fill(&[("n", &n)]),
            };
            Ex::Running.fill(&[
                ("known", &known),
                ("all", &all),
                ("where", &where_),
                ("eta", &eta),
            ])
        }
        Phase::Done => Ex::Done.fill(&[("all", &all), ("s", &num(run.elapsed_s(), 1))]),
        Phase::Cancelled => Ex::Cancelled.fill(&[("known", &known), ("all", &all)]),
    }
}

/// The best point by `metric`, and "Fly this" for it.
fn best_ui(
    ui: &mut Ui,
    run: &SweepRun,
    best: Option<&SweepRow>,
    metric: Metric,
    shared: &Shared,
    actions: &mut Vec<Action>,
) {
    ui.horizontal_wrapped(|ui| {
        let Some(b) = best else {
            ui.label(Ex::NoBest.t());
            return;
        };
        ui.label(RichText::new(best_text(run, b, metric)).strong());
        if ui
            .button(Ex::FlyThis.t())
            .on_hover_text(Ex::FlyThisTip.t())
            .clicked()
        {
            if let Some(p) = run.params_of(b.index) {
                let mut p = p.clone();
                p.sim.duration_s = shared.params.sim.duration_s;
                p.sim.discard_s = shared.params.sim.discard_s;
                actions.push(Action::FlyThis(Box::new(p)));
            }
        }
    });
}

/// "Best: figure width = 50 deg, down-loops, seed model: 1.234 kN".
fn best_text(run: &SweepRun, b: &SweepRow, metric: Metric) -> String {
    let at: Vec<String> = run
        .keys()
        .iter()
        .map(|k| {
            let u = keys::spec(k).map_or("", |s| s.unit);
            format!("{} = {} {u}", plain_name(k), value(b.values[k]))
        })
        .collect();
    let model = if b.model == Model::HouskaDiehl.as_str() {
        Ex::BestHd
    } else {
        Ex::BestSeed
    };
    let unit = if metric == Metric::Amplitude {
        "%"
    } else {
        "kN"
    };
    Ex::Best.fill(&[
        ("at", &at.join(", ")),
        ("dir", &direction_name(&b.direction)),
        ("model", &model),
        ("value", &num(metric.plotted(b), 3)),
        ("unit", &unit),
    ])
}

/// The exports of the rows and the sweep, and the sweep's link.
fn exports_ui(ui: &mut Ui, actions: &mut Vec<Action>) {
    let buttons = [
        (
            Ex::ExportCsv,
            Ex::ExportCsvTip,
            Action::Export(ExportKind::SweepCsv),
        ),
        (
            Ex::ExportJson,
            Ex::ExportJsonTip,
            Action::Export(ExportKind::SweepJson),
        ),
    ];
    for (label, tip, action) in buttons {
        if ui.button(label.t()).on_hover_text(tip.t()).clicked() {
            actions.push(action);
        }
    }
    if ui
        .button(Files::CopyLink.t())
        .on_hover_text(Ex::CopyLinkTip.t())
        .clicked()
    {
        actions.push(Action::CopyLink);
    }
}

impl Tab for ExploreView {
    fn key(&self) -> &'static str {
        "explore"
    }

    fn label(&self, _narrow: bool) -> &'static str {
        Ctl::TabExplore.t()
    }

    fn tooltip(&self) -> &'static str {
        Ctl::TabExploreTip.t()
    }

    fn shortcut(&self) -> (egui::Key, &'static str) {
        (egui::Key::E, Ctl::ScExplore.t())
    }

    fn link(&self, params: &Params) -> String {
        ExploreView::link(self, params)
    }

    fn take_link(&mut self, rest: &mut String) -> (Vec<String>, bool) {
        let (left, spec, warnings) = permalink::split_sweep(rest);
        *rest = left;
        let named = spec.is_some();
        self.linked = spec;
        (warnings, named)
    }

    fn link_opened(&mut self, params: &Params) {
        if let Some(spec) = self.linked.take() {
            self.load_link(params, &spec);
            self.start(params);
        }
    }

    fn on_action(&mut self, action: &Action, params: &Params) -> Option<Reply> {
        match action {
            Action::StartSweep => {
                let started = self.start(params);
                Some(Reply {
                    show: true,
                    // The address bar holds the sweep, so a reload or a copied link runs it.
                    write_url: started,
                    flash: started.then(|| Ctl::SweepStarted.t().into()),
                    ..Reply::default()
                })
            }
            Action::CancelSweep => {
                self.cancel();
                Some(Reply {
                    flash: Some(Ctl::SweepCancelled.t().into()),
                    ..Reply::default()
                })
            }
            Action::Export(k @ (ExportKind::SweepCsv | ExportKind::SweepJson)) => {
                Some(self.export(*k))
            }
            _ => None,
        }
    }

    fn advance(&mut self, budget_ms: f64, _front: bool) {
        ExploreView::advance(self, budget_ms);
    }

    fn progress(&self) -> Option<f64> {
        self.is_running().then(|| ExploreView::progress(self))
    }

    fn job_in_workers(&self) -> bool {
        self.in_workers()
    }

    fn status(&self, _run: Option<&LiveRun>) -> Option<Value> {
        serde_json::to_value(ExploreView::status(self)).ok()
    }

    fn lesson_facts<'a>(&'a self, _run: &'a LiveRun, facts: &mut Facts<'a>) {
        facts.explore = self.rows();
        facts.explore_progress = Tab::progress(self);
    }

    fn lesson_setup(&mut self, setup: &LessonSetup, shows: bool, params: &Params) {
        if let (true, Some(i)) = (shows, setup.preset) {
            self.load_preset(i);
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
            outline(ui, out.inner_rect, shared.highlight, Spot::ExploreResults);
        });
    }

    fn top_bar(&mut self, ui: &mut Ui, shared: &Shared, _actions: &mut Vec<Action>) {
        self.controls.toggle(ui, shared);
    }
}
