//! The Compare tab: the paper's question side by side. Down-loops and up-loops fly in
//! lockstep with otherwise identical parameters (optionally each with its Houska–Diehl
//! baseline), on one flight sphere; their phase-averaged curves are overlaid with ±1σ bands,
//! a verdict with its uncertainty says which pulls more ([`crate::sim::compare`]), and a
//! table gives each run's Table-4 numbers.

use crate::app::control::Control;
use crate::app::engine::live::{LiveRun, RunBuffers};
use crate::app::i18n::access::Ax;
use crate::app::i18n::common::Common;
use crate::app::i18n::controls::Ctl;
use crate::app::i18n::crash::reason_text;
use crate::app::i18n::flight::Fl;
use crate::app::i18n::num;
use crate::app::i18n::verdict::{key_message, verdict_text};
use crate::app::tab::{Action, Reply, Shared, Tab, TabInfo};
use crate::app::widgets::controls::{Choices, ControlsPanel};
use crate::app::widgets::panels::{controls_side, panel_frames, warnings_banner};
use crate::app::widgets::plots::{phase_plot_with, zoom_toggle, PhaseCurve, PhaseOpts};
use crate::app::widgets::sketch;
use crate::app::widgets::sphere::{self, Camera, RunScene, SphereGeometry};
use crate::app::widgets::spot::{outline, Facts, Spot};
use crate::app::widgets::summary::{live_phase, live_turns};
use crate::app::widgets::theme;
use crate::sim::compare::{self, Quantity, Verdict};
use crate::sim::live::other_model;
use crate::sim::towing::TowingReport;
use crate::sim::{Direction, Model, Params};
use egui::{Color32, RichText, Ui};
use serde::Serialize;
use serde_json::Value;

/// The tab's key: its name in the link (`view=`), the status and its [`Action::Press`]es.
pub const KEY: &str = "compare";
/// Its verdict and table (what a lesson points at).
pub const RESULTS: &str = "results";
/// The same results in a gusty wind (the gusts lesson's part).
pub const GUSTS: &str = "gusts";

pub mod lesson;

/// The Compare tab's own state.
pub struct CompareView {
    pub camera: Camera,
    geom: SphereGeometry,
    /// Fly each direction's Houska–Diehl baseline too (four runs).
    pub show_baselines: bool,
    /// Fit the phase plot's traction axis to the curves (else it starts at 0).
    pub zoom: bool,
    controls: ControlsPanel,
    /// What the phase plot drew in the last frame.
    plotted: Option<Quantity>,
    /// Where the results were drawn in the last frame (the sphere leaves them room).
    pub drawn: Drawn,
}

/// Where the results lay in the last frame, on screen: what the sphere above them leaves
/// room for, so that the verdict and the phase plot down to its x axis are in sight.
#[derive(Clone, Copy, Debug, Default)]
pub struct Drawn {
    /// From the top of the results to the bottom of the phase plot's x axis, points (0
    /// before the first frame).
    pub to_plot_end: f32,
    /// The height of the down/up sketch's row in the results above the plot (0 where the
    /// sketch was in the sphere's corner or below the plot).
    pub sketch_row: f32,
    /// The phase plot with its axes and their titles.
    pub plot: Option<egui::Rect>,
    /// The visible part of the results (the scroll area's viewport).
    pub view: Option<egui::Rect>,
    /// The sphere's view.
    pub sphere: Option<egui::Rect>,
}

/// What a run of the compare set is, for its labels and colours.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunRole {
    pub direction: Direction,
    pub model: Model,
}

impl RunRole {
    fn of(p: &Params) -> Self {
        Self {
            direction: p.path.direction,
            model: p.model,
        }
    }
    /// "down-loops" / "up-loops, Houska–Diehl" (the main model is not named), in the
    /// current language.
    pub fn label(&self, main_model: Model) -> String {
        let d = Common::direction(self.direction).t();
        if self.model == main_model {
            d.to_string()
        } else {
            Fl::RunWithModel.fill(&[("dir", &d), ("model", &Common::model(self.model).t())])
        }
    }
    /// The run's colour: its direction's, dimmed for the Houska–Diehl model — whichever
    /// model is the main one, so switching the model does not swap the runs' colours.
    pub fn colour(&self) -> Color32 {
        theme::run_colour(self.direction, self.model)
    }
}

impl CompareView {
    pub fn new(params: &Params) -> Self {
        Self {
            camera: Camera::default(),
            geom: SphereGeometry::new(params.cable.length_m, params.ship.attach_height_m),
            show_baselines: false,
            zoom: false,
            controls: ControlsPanel::default(),
            plotted: None,
            drawn: Drawn::default(),
        }
    }

    /// Each run's role and colour, in the live run's order (tests: a run keeps its colour
    /// when the main model changes).
    pub fn run_colours(run: &LiveRun) -> Vec<(RunRole, Color32)> {
        (0..run.len())
            .map(|i| {
                let role = RunRole::of(run.sim_of(i).params());
                (role, role.colour())
            })
            .collect()
    }

    /// The runs this tab flies: `p` as down-loops and as up-loops, and with
    /// [`CompareView::show_baselines`] each again with the other model.
    pub fn runs(&self, p: &Params) -> Vec<Params> {
        let mut runs = compare::directions(p).to_vec();
        if self.show_baselines {
            for i in 0..2 {
                let mut b = runs[i].clone();
                b.model = other_model(p.model);
                runs.push(b);
            }
        }
        runs
    }

    fn controls(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let mut on = self.show_baselines;
        self.controls
            .ui_for(ui, shared, actions, Choices::COMPARE, |ui| {
                ui.checkbox(&mut on, Fl::Baselines.t())
                    .on_hover_text(Fl::BaselinesTip.t());
                ui.label(RichText::new(Fl::BothDirections.t()).small());
            });
        if on != self.show_baselines {
            actions.push(Action::Press {
                tab: KEY,
                id: "baselines",
                arg: on.into(),
            });
        }
    }

    /// The sphere on top (`share` of the height), the verdict, curves and table below.
    fn body(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>, share: f32) {
        warnings_banner(ui, shared, actions);
        // Leave room below for the verdict and the phase plot down to its x axis, as high
        // as they were drawn in the last frame (about 380 points before the first), where
        // the window is low (a laptop, a projector's 1920×1080 with large text, which is
        // 1280×720 points); the sphere keeps at least 30 % of the height (18 % on a phone),
        // at most 180 points, so that in a short window (a course page's 360×480 frame) the
        // verdict stays in sight.
        let avail = ui.available_height();
        let least = (avail * if shared.narrow { 0.18 } else { 0.3 }).min(180.0);
        // Without the sketch's row: whether the sketch fits in the sphere's corner depends on
        // the sphere's height, which must not depend on where the sketch was drawn.
        let need = match self.drawn.to_plot_end - self.drawn.sketch_row {
            // The scroll area starts an item's spacing below the sphere and ends above the
            // panel's margin: some 15 points besides the content.
            x if x > 0.0 => x + 20.0,
            _ => 380.0,
        };
        let width = ui.available_width();
        let fit = |need: f32| (avail * share).min(avail - need).clamp(least, 520.0);
        let mut h = fit(need);
        let in_corner = sphere::sketch_fits(egui::Rect::from_min_size(
            ui.cursor().min,
            egui::vec2(width, h),
        ));
        if !in_corner && !shared.narrow {
            h = fit(need + sketch::PANEL.y + ui.spacing().item_spacing.y);
        }
        let rect = egui::Rect::from_min_size(ui.cursor().min, egui::vec2(width, h));
        let mut child = ui.new_child(egui::UiBuilder::new().max_rect(rect));
        let anim_s = crate::app::widgets::marks::chevron_clock(ui, shared);
        self.sphere(&mut child, rect, shared.run, anim_s);
        ui.advance_cursor_after_rect(rect);
        // A sphere too short for the down/up sketch in its corner (a phone, the lessons
        // open): the sketch follows the verdict, since lesson 5 points at it.
        let sketch = !in_corner;
        let out = egui::ScrollArea::vertical()
            .id_salt("compare_scroll")
            .show(ui, |ui| {
                let top = ui.min_rect().top();
                let plot_h = if shared.narrow {
                    150.0
                } else {
                    (avail * 0.28).clamp(160.0, 190.0)
                };
                let (q, plot, row) = results(ui, shared, actions, (&mut self.zoom, plot_h), sketch);
                (q, plot, plot.bottom() - top, row)
            });
        let (quantity, plot, to_end, sketch_row) = out.inner;
        self.plotted = Some(quantity);
        if (to_end - self.drawn.to_plot_end).abs() > 0.5 {
            ui.ctx().request_repaint();
        }
        self.drawn = Drawn {
            to_plot_end: to_end,
            sketch_row,
            plot: Some(plot),
            view: Some(out.inner_rect),
            sphere: Some(rect),
        };
        for part in [RESULTS, GUSTS] {
            outline(ui, out.inner_rect, shared.highlight, Spot::Part(KEY, part));
        }
    }

    fn sphere(&mut self, ui: &mut Ui, rect: egui::Rect, run: &LiveRun, anim_s: f64) {
        let p = run.params();
        let (r, h) = (p.cable.length_m, p.ship.attach_height_m);
        if self.geom.r != r || self.geom.h_a != h {
            self.geom = SphereGeometry::new(r, h);
        }
        let main_model = p.model;
        let labels: Vec<String> = (0..run.len())
            .map(|i| RunRole::of(run.sim_of(i).params()).label(main_model))
            .collect();
        let scenes: Vec<RunScene> = (0..run.len())
            .map(|i| {
                let sim = run.sim_of(i);
                RunScene {
                    path: sim.path(),
                    out: run.run(i).output(),
                    trail: &run.run(i).trail,
                    colour: RunRole::of(sim.params()).colour(),
                    label: &labels[i],
                }
            })
            .collect();
        sphere::compare_view(ui, rect, &mut self.camera, &self.geom, p, &scenes, anim_s);
    }
}

/// The verdict of the live compare run (runs 0 and 1 are down and up): on the traction full
/// downwind, else on the forward pull at the ship, each run's statistics built as
/// `kiteloop compare` builds them from its report (so the two verdicts agree).
pub fn live_verdict(run: &LiveRun) -> Verdict {
    let quantity = Quantity::for_wind_angle(run.params().wind.angle_deg);
    let stats = |i: usize| {
        let avg = &run.run(i).avg;
        let s = avg.stats.as_ref()?;
        Some(match quantity {
            Quantity::Traction => s.clone(),
            Quantity::Forward => {
                let p = run.sim_of(i).params();
                TowingReport::new(p, Some(avg.towing.as_ref()?), s.mean_n).forward_stats(s)
            }
        })
    };
    compare::verdict_of(stats(0).as_ref(), stats(1).as_ref(), quantity)
}

/// What the verdict compares, in words, when it is not the paper's traction: the forward
/// pull at the ship at the wind's angle (None full downwind, where the tab reads as it
/// always did).
fn compared(v: &Verdict, wind_angle_deg: f64) -> Option<String> {
    (v.quantity == Quantity::Forward)
        .then(|| Fl::ComparedForward.fill(&[("deg", &num(wind_angle_deg, 0))]))
}

/// In a gusty wind, that both directions meet the same gusts (one seed, one gustiness, one
/// fired gust: the runs share every parameter but the direction), so the difference is the
/// direction's; None in the steady wind.
fn same_gusts(run: &LiveRun) -> Option<String> {
    let w = &run.params().wind;
    let gusty = w.turbulence_intensity > 0.0 || run.run(0).gust_time_s().is_some();
    gusty.then(|| Fl::SameGusts.fill(&[("i", &num(w.turbulence_intensity, 2)), ("seed", &w.seed)]))
}

/// Verdict, overlaid curves (the axis from 0 unless `zoom`, `plot_h` high) and the
/// side-by-side table.
/// Returns the quantity the curves are of, where the phase plot was drawn (its axes and
/// their titles included) and the height of the sketch's row above it (0 if none).
fn results(
    ui: &mut Ui,
    shared: &Shared,
    actions: &mut Vec<Action>,
    (zoom, plot_h): (&mut bool, f32),
    sketch: bool,
) -> (Quantity, egui::Rect, f32) {
    let run = shared.run;
    let main_model = run.params().model;
    let v = live_verdict(run);
    let big = if shared.narrow { 15.0 } else { 17.0 };
    ui.add_space(4.0);
    if let Some(what) = compared(&v, run.params().wind.angle_deg) {
        ui.label(RichText::new(what).small())
            .on_hover_text(Fl::ComparedTip.t());
    }
    if let Some(same) = same_gusts(run) {
        ui.label(RichText::new(same).small());
    }
    // The key message first, in words a class reads at a glance; the precise sentence,
    // with the standard error's two significant digits, below it.
    match key_message(&v) {
        Some(key) => {
            ui.label(RichText::new(key).size(big).strong())
                .on_hover_text(Fl::VerdictTip.t());
            ui.label(verdict_text(&v)).on_hover_text(Fl::VerdictTip.t());
        }
        None => {
            ui.label(RichText::new(verdict_text(&v)).size(big).strong())
                .on_hover_text(Fl::VerdictTip.t());
        }
    }
    let t = run.output().time_s;
    let left = (run.discard_s() - t).max(0.0);
    if v.loops == 0 && left > 0.0 {
        ui.label(Fl::ToGo.fill(&[("s", &num(run.discard_s(), 0)), ("left", &num(left, 1))]));
    }
    for i in 0..run.len() {
        if let Some(c) = run.run(i).crashed() {
            let role = RunRole::of(run.sim_of(i).params());
            ui.colored_label(
                theme::ink(theme::BAD),
                Fl::RunCrashed.fill(&[
                    ("run", &role.label(main_model)),
                    ("t", &num(c.time_s, 1)),
                    ("reason", &reason_text(c)),
                ]),
            );
        }
    }
    // On a phone the sketch and the restart button follow the plot, so that the plot, the
    // lesson's, is in sight below the sphere with the verdict.
    let sketch_and_restart = |ui: &mut Ui, actions: &mut Vec<Action>| {
        let top = ui.cursor().top();
        if sketch {
            let flown = [Direction::Down, Direction::Up];
            sketch::row(ui, &run.sim_of(0).path().angles, &flown);
        }
        let row = if sketch { ui.cursor().top() - top } else { 0.0 };
        Control::button(
            format!("{KEY}-restart-both"),
            Fl::RestartBoth.t().into(),
            Ctl::RestartTip.t().into(),
            Action::Restart,
        )
        .show(ui, actions);
        ui.separator();
        row
    };
    let row = if shared.narrow {
        0.0
    } else {
        sketch_and_restart(ui, actions)
    };
    // The plot shows what the verdict compares: off downwind the forward pull (its loops'
    // spread is not kept, so no band), under the verdict's own words for it.
    let forward = v.quantity == Quantity::Forward;
    let (title, y_label) = if forward {
        (Fl::CompareTitleFwd, Some(Fl::ForwardAxis.t()))
    } else {
        (Fl::CompareTitle, None)
    };
    ui.horizontal_wrapped(|ui| {
        ui.strong(title.t());
        zoom_toggle(ui, zoom);
    });
    let labels: Vec<String> = (0..run.len())
        .map(|i| RunRole::of(run.sim_of(i).params()).label(main_model))
        .collect();
    let curves: Vec<PhaseCurve> = (0..run.len())
        .map(|i| {
            let b: &RunBuffers = run.run(i);
            PhaseCurve {
                name: &labels[i],
                colour: RunRole::of(run.sim_of(i).params()).colour(),
                curve: if forward {
                    &b.avg.forward_curve
                } else {
                    &b.avg.curve
                },
                spread: if forward { &[] } else { &b.avg.spread },
            }
        })
        .collect();
    let opts = PhaseOpts {
        zoom: *zoom,
        here: (0..run.len())
            .map(|i| live_phase(run.run(i).output(), &run.run(i).avg))
            .collect(),
        // Both directions fly the same figure; the down-loops' turns are drawn.
        turns: live_turns(&run.run(0).avg),
        here_colour: theme::Palette::of(ui).here,
        y_label,
    };
    let top = ui.cursor().top();
    phase_plot_with(ui, "compare_phase", plot_h, &curves, &opts);
    let plot = egui::Rect::from_x_y_ranges(ui.min_rect().x_range(), top..=ui.min_rect().bottom());
    ui.separator();
    if shared.narrow {
        sketch_and_restart(ui, actions);
    }
    table(ui, run, &labels);
    let quantity = if forward {
        Quantity::Forward
    } else {
        Quantity::Traction
    };
    (quantity, plot, row)
}

/// Each run's Table-4 numbers side by side.
fn table(ui: &mut Ui, run: &LiveRun, labels: &[String]) {
    type Cell = fn(&crate::sim::PhaseStats) -> String;
    let rows: [(Fl, Cell); 8] = [
        (Fl::RowMean, |s| num(s.mean_n / 1e3, 3)),
        (Fl::RowMax, |s| num(s.max_n / 1e3, 3)),
        (Fl::RowMin, |s| num(s.min_n / 1e3, 3)),
        (Fl::RowAmplitude, |s| num(s.amplitude_n / 1e3, 3)),
        (Fl::RowAmplitudeOfMean, |s| num(s.amplitude_pct, 1)),
        (Fl::RowPeriod, |s| num(s.period_s, 2)),
        (Fl::RowLoops, |s| format!("{}", s.cycles)),
        (Fl::RowDel, |s| num(s.del_n / 1e3, 3)),
    ];
    egui::Grid::new("compare_table")
        .striped(true)
        .num_columns(run.len() + 1)
        .spacing([14.0, 3.0])
        .show(ui, |ui| {
            ui.strong(Fl::Table4.t());
            for (i, l) in labels.iter().enumerate() {
                let c = RunRole::of(run.sim_of(i).params()).colour();
                ui.strong(RichText::new(l).color(c));
            }
            ui.end_row();
            for (name, cell) in rows {
                let r = ui.label(name.t());
                if name == Fl::RowDel {
                    r.on_hover_text(Fl::DelTip.t());
                }
                for i in 0..run.len() {
                    let stats = run.run(i).avg.stats.as_ref();
                    ui.label(stats.map_or(Fl::NoValue.t().into(), cell));
                }
                ui.end_row();
            }
        });
}

/// The Compare tab in the status: each direction's numbers and the verdict.
#[derive(Serialize)]
pub struct CompareStatus {
    /// What the verdict compares: "traction" full downwind, else "forward".
    pub quantity: Quantity,
    /// What the phase plot drew in the last frame (the verdict's quantity; null before
    /// the tab was drawn).
    pub plotted: Option<Quantity>,
    pub down: compare::Side,
    pub up: compare::Side,
    /// Down's mean over up's, minus one, %.
    pub difference_pct: f64,
    /// Its standard error, % (None until both have loops).
    pub standard_error_pct: Option<f64>,
    /// The verdict as the CLI words it.
    pub verdict: String,
    /// Simulated time of the compare runs, s.
    pub sim_time_s: f64,
    /// Steps of the down and the up run.
    pub steps: [u64; 2],
}

impl Tab for CompareView {
    fn info(&self) -> TabInfo {
        TabInfo {
            key: KEY,
            link_names: &[],
            label: Ctl::TabCompareWide.t(),
            short_label: Ctl::TabCompare.t(),
            tooltip: Ctl::TabCompareTip.t(),
            shortcut: (egui::Key::C, Ctl::ScCompare.t()),
            runs_jobs: false,
            chooses_direction: false,
        }
    }

    fn own_controls(&self, _shared: &Shared) -> Vec<Control> {
        let on = self.show_baselines;
        let zoom = Control::tab_toggle(KEY, "zoom", Fl::Zoom.t(), Fl::ZoomTip.t(), self.zoom);
        vec![
            zoom,
            Control::button(
                format!("{KEY}-restart-both"),
                Fl::RestartBoth.t().into(),
                Ctl::RestartTip.t().into(),
                Action::Restart,
            ),
            Control::tab_toggle(
                KEY,
                "baselines",
                Fl::Baselines.t(),
                Fl::BaselinesTip.t(),
                on,
            ),
        ]
    }

    fn decided(&self, run: Option<&LiveRun>) -> Option<(&'static str, String)> {
        let v = live_verdict(run?);
        let crate::sim::compare::Outcome::Pulls { winner, .. } = v.outcome else {
            return None;
        };
        Some((winner.as_str(), verdict_text(&v)))
    }

    fn on_action(&mut self, action: &Action, _params: &Params) -> Option<Reply> {
        let Action::Press { id, arg, .. } = action else {
            return None;
        };
        if *id == "zoom" {
            self.zoom = arg.as_bool()?;
            return Some(Reply::default());
        }
        if *id != "baselines" {
            return None;
        }
        self.show_baselines = arg.as_bool()?;
        Some(Reply {
            restart: Some(Ctl::WhyBaselines.t().into()),
            ..Reply::default()
        })
    }

    fn status(&self, run: Option<&LiveRun>) -> Option<Value> {
        let run = run?;
        let v = live_verdict(run);
        let verdict = v.english();
        let s = CompareStatus {
            quantity: v.quantity,
            plotted: self.plotted,
            down: v.down,
            up: v.up,
            difference_pct: v.difference_pct,
            standard_error_pct: v.standard_error_pct,
            verdict,
            sim_time_s: run.output().time_s,
            steps: [run.run(0).steps(), run.run(1).steps()],
        };
        serde_json::to_value(s).ok()
    }

    fn readouts(&self, run: Option<&LiveRun>) -> Vec<(&'static str, String, String)> {
        let Some(run) = run else {
            return Vec::new();
        };
        let verdict = verdict_text(&live_verdict(run));
        let mut out = vec![("verdict", Ax::Verdict.t().into(), verdict)];
        if let Some(same) = same_gusts(run) {
            out.push(("same-gusts", Ax::Wind.t().into(), same));
        }
        out
    }

    fn answer(&self, part: &'static str, run: &LiveRun, _facts: &Facts) -> Option<String> {
        match part {
            RESULTS => lesson::answer(&live_verdict(run)),
            GUSTS => lesson::gust_answer(&live_verdict(run), run.params()),
            _ => None,
        }
    }

    fn ui(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let (_, central) = panel_frames(ui);
        let mut open = self.controls.open;
        controls_side(ui, shared, &mut open, |ui| {
            self.controls(ui, shared, actions)
        });
        self.controls.open = open;
        egui::CentralPanel::default()
            .frame(central)
            .show(ui, |ui| self.body(ui, shared, actions, 0.5));
    }

    fn top_bar(&mut self, ui: &mut Ui, shared: &Shared, _actions: &mut Vec<Action>) {
        self.controls.toggle(ui, shared);
    }

    fn live_runs(&self, params: &Params) -> Option<Vec<Params>> {
        Some(self.runs(params))
    }
}
