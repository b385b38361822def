//! The Compare tab: the paper's question side by side. Down-loops and up-loops fly in
//! lockstep with otherwise identical parameters (optionally each with its Houska–Diehl
//! baseline), on one flight sphere; their phase-averaged curves are overlaid with ±1σ bands,
//! a verdict with its uncertainty says which pulls more ([`crate::sim::compare`]), and a
//! table gives each run's Table-4 numbers.

use crate::app::control::Control;
use crate::app::engine::live::LiveRun;
use crate::app::i18n::access::Ax;
use crate::app::i18n::controls::Ctl;
use crate::app::i18n::flight::Fl;
use crate::app::tab::{Action, Reply, Shared, Tab, TabInfo};
use crate::app::widgets::controls::{Choices, ControlsPanel};
use crate::app::widgets::panels::{controls_side, panel_frames, warnings_banner};
use crate::app::widgets::sketch;
use crate::app::widgets::sphere::{self, Camera, RunScene, SphereGeometry};
use crate::app::widgets::spot::{outline, Facts, Spot};
use crate::sim::compare::{self, Quantity};
use crate::sim::live::other_model;
use crate::sim::Params;
use egui::{Color32, RichText, Ui};
use serde::Serialize;
use serde_json::Value;

pub mod lesson;
pub mod pair;
mod results;
mod role;

pub use role::{RunRole, GUSTS, KEY, RESULTS};

pub use results::live_verdict;
use results::{results, run_colour, run_labels, same_gusts, words};

use pair::Pair;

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
    /// Two settings compared instead of the two directions (the link's `a=` and `b=`).
    pub pair: Option<Pair>,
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

impl CompareView {
    pub fn new(params: &Params) -> Self {
        Self {
            camera: Camera::default(),
            geom: SphereGeometry::new(params.cable.length_m, params.ship.attach_height_m),
            show_baselines: false,
            zoom: false,
            controls: ControlsPanel::default(),
            plotted: None,
            pair: None,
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
        if let Some(pair) = &self.pair {
            return pair.runs(p).to_vec();
        }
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
        let choices = if self.pair.is_some() {
            Choices::PAIR
        } else {
            Choices::COMPARE
        };
        self.controls.ui_for(ui, shared, actions, choices, |ui| {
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
                let pair = self.pair.as_ref();
                let (q, plot, row) =
                    results(ui, shared, actions, (&mut self.zoom, pair, plot_h), sketch);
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
        let labels = run_labels(run, self.pair.as_ref());
        let scenes: Vec<RunScene> = (0..run.len())
            .map(|i| {
                let sim = run.sim_of(i);
                RunScene {
                    path: sim.path(),
                    out: run.run(i).output(),
                    trail: &run.run(i).trail,
                    colour: run_colour(run, i, self.pair.is_some()),
                    label: &labels[i],
                }
            })
            .collect();
        sphere::compare_view(ui, rect, &mut self.camera, &self.geom, p, &scenes, anim_s);
    }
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
    /// Steps of the down and the up run (or of A and B).
    pub steps: [u64; 2],
    /// The two settings compared (each `key:value` pairs), null when the runs are the two
    /// directions; `down` holds A's numbers and `up` B's then.
    pub a: Option<String>,
    pub b: Option<String>,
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
        let back = self.pair.is_some().then(pair::back_control);
        let mut out: Vec<Control> = back.into_iter().collect();
        out.extend([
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
            )
            .disabled_if(self.pair.is_some()),
        ]);
        out
    }

    fn decided(&self, run: Option<&LiveRun>) -> Option<(&'static str, String)> {
        let v = live_verdict(run?);
        let crate::sim::compare::Outcome::Pulls { winner, .. } = v.outcome else {
            return None;
        };
        Some((winner.as_str(), words(&v, self.pair.is_some()).1))
    }

    fn on_action(&mut self, action: &Action, _params: &Params) -> Option<Reply> {
        let Action::Press { id, arg, .. } = action else {
            return None;
        };
        if *id == "zoom" {
            self.zoom = arg.as_bool()?;
            return Some(Reply::default());
        }
        if *id == "pair-off" {
            self.pair = None;
            return Some(Reply {
                restart: Some(pair::Ab::Back.t().into()),
                write_url: true,
                ..Reply::default()
            });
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
        let verdict = match self.pair {
            Some(_) => words(&v, true).1,
            None => v.english(),
        };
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
            a: self.pair.as_ref().map(|p| pair::side_text(&p.a)),
            b: self.pair.as_ref().map(|p| pair::side_text(&p.b)),
        };
        serde_json::to_value(s).ok()
    }

    fn readouts(&self, run: Option<&LiveRun>) -> Vec<(&'static str, String, String)> {
        let Some(run) = run else {
            return Vec::new();
        };
        let verdict = words(&live_verdict(run), self.pair.is_some()).1;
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

    fn link(&self, params: &Params) -> String {
        let link = crate::app::formats::permalink::with_view(
            &crate::app::formats::permalink::to_permalink(params),
            KEY,
        );
        match &self.pair {
            Some(p) => format!("{link}&{}", p.link()),
            None => link,
        }
    }

    fn take_link(&mut self, rest: &mut String) -> (Vec<String>, bool) {
        let (mut a, mut b, mut named) = (String::new(), String::new(), false);
        let text = rest.strip_prefix('#').unwrap_or(rest);
        let kept: Vec<&str> = text
            .split('&')
            .filter(|part| match part.trim().split_once('=') {
                Some((pair::A_KEY, v)) => {
                    a = crate::app::formats::permalink::percent_decode(v);
                    named = true;
                    false
                }
                Some((pair::B_KEY, v)) => {
                    b = crate::app::formats::permalink::percent_decode(v);
                    named = true;
                    false
                }
                _ => true,
            })
            .collect();
        let kept = format!("#{}", kept.join("&"));
        // A link describes the whole tab: one without `a=`/`b=` compares the directions
        // (and keeps its text as written, for the parameters' warnings).
        self.pair = None;
        if !named {
            return (Vec::new(), false);
        }
        *rest = kept;
        match Pair::parse(&a, &b) {
            Ok(p) => {
                self.pair = Some(p);
                (Vec::new(), true)
            }
            Err(e) => (
                vec![format!("permalink: {e}; down against up compared instead")],
                true,
            ),
        }
    }

    /// Reset All: the two directions again.
    fn reset(&mut self) {
        self.pair = None;
    }

    /// A lesson compares the directions.
    fn lesson_setup(&mut self, _spot: Spot, _shows: bool, _params: &Params) {
        self.pair = None;
    }

    /// Both directions (not the baselines), or A and B.
    fn logged_runs(&self) -> usize {
        2
    }

    fn live_runs(&self, params: &Params) -> Option<Vec<Params>> {
        Some(self.runs(params))
    }
}
