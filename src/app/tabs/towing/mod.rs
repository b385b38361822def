//! The Towing tab: the question the people who sail with a ship kite ask. The view from above
//! shows the ship, the wind and the kite's track, with the line's pull at the ship split into
//! forward and sideways; the wind angle is set by dragging the wind arrow round the ship or
//! with a slider. Readouts give the pull's phase averages as `kiteloop run` reports them, and
//! the polar (`kiteloop polar`'s runs, computed here as a background job) shows at which wind
//! angles the kite helps the ship at all.
//!
//! The tab flies the Flight tab's runs (the user's parameters and the other model's
//! baseline), so switching between the two never restarts the flight.

pub mod matrix_job;
mod matrix_ui;
pub mod plan;
pub mod polar_job;
pub mod polar_plot;
mod readouts;
mod rows;
pub mod ship;
pub mod speed_job;
mod status;

use crate::app::control::Control;
use crate::app::engine::live::LiveRun;
use crate::app::i18n::common::Common;
use crate::app::i18n::controls::capitalised;
use crate::app::i18n::num;
use crate::app::i18n::ship::Sh;
use crate::app::i18n::towing::Tw;
use crate::app::tab::Reply;
use crate::app::tab::{Action, Shared, Tab, TabInfo, Work};
use crate::app::widgets::panels::{controls_side, panel_frames, warnings_banner};
use crate::app::widgets::sliders::{Held, Look};
use crate::app::widgets::spot::{outline, Facts, Spot};
use crate::app::widgets::theme;
use crate::sim::polar::{forward_angles, PolarRow};
use crate::sim::{Direction, Params};
use egui::{RichText, Ui};
use plan::{PlanScene, WindDrag};
use polar_job::{Phase, PolarJob};
use readouts::{readout_rows, readouts};
use serde_json::Value;
use web_time::Instant;

/// The tab's key: its name in the link (`view=`), the status and its [`Action::Press`]es.
pub const KEY: &str = "towing";
/// Its parts a lesson points at: the polar (at rest), the ship panel, and the polar of a
/// moving ship.
pub const POLAR: &str = "polar";
/// The polar again, beside the class's own points from the log (the class-polar lesson).
pub const CLASS_POLAR: &str = "class-polar";
pub const SHIP: &str = "ship";
pub const FAST: &str = "fast";

pub mod lesson;

/// The link entry that starts the polar when the link opens: `polar=on` or `polar=best`.
pub const POLAR_KEY: &str = "polar";
/// The link entry that starts the force matrix when the link opens: `matrix=on`.
pub const MATRIX_KEY: &str = "matrix";
/// Central width from which the view and the polar stand side by side, points.
const TWO_COLUMNS: f32 = 760.0;

/// The Towing tab's own state.
#[derive(Default)]
pub struct TowingView {
    /// The controls window is shown (phone layout).
    controls_open: bool,
    held: Held,
    /// The wind arrow while it is dragged.
    pub drag: WindDrag,
    /// The polar, once asked for.
    pub polar: Option<PolarJob>,
    /// The polar tries every placement at each angle.
    pub best: bool,
    /// The polar a link asked for (best placement or not), until its parameters are known.
    linked: Option<bool>,
    /// How the ship panel uses the kite.
    pub ship_mode: ship::ShipMode,
    /// Speed mode's search, once asked for.
    pub speed: Option<speed_job::SpeedJob>,
    /// The force matrix, once asked for.
    pub matrix: Option<matrix_job::MatrixJob>,
    /// Why the last matrix asked for was refused.
    matrix_refused: Option<String>,
    /// The wind probability matrix of f_eff·P_eff.
    pub wind: matrix_ui::WindChoice,
    /// A link asked for the matrix (`matrix=on`), until its parameters are known.
    linked_matrix: bool,
    /// In two columns, the height the left one drew besides the view from above down to
    /// the end of the pull's readouts and their footnotes in the last frame, points (0
    /// before): the view leaves them room.
    beside_plan: f32,
}

/// The kites and ships of published systems (the core's presets), the one flown pressed:
/// each replaces every parameter with its own.
fn preset_controls(p: &Params) -> Vec<Control> {
    use crate::sim::ship::Preset;
    Preset::ALL
        .into_iter()
        .map(|pre| {
            let name = match pre {
                Preset::Paper => Tw::PresetPaper,
                Preset::Dadd => Tw::PresetDadd,
                Preset::Beluga => Tw::PresetBeluga,
                Preset::MichaelA => Tw::PresetMichaelA,
                Preset::Skysails320 => Tw::PresetSkySails320,
            }
            .t();
            let params = pre.params();
            let on = *p == params;
            let why = Tw::PresetWhy.fill(&[("name", &name)]);
            let a = Action::Replace(Box::new(params), why);
            Control::toggle(
                format!("{KEY}-preset-{}", pre.as_str()),
                name.into(),
                Tw::PresetTip.t().into(),
                on,
                a,
            )
        })
        .collect()
}

impl TowingView {
    /// The runs the tab flies: the Flight tab's, `p` and its other-model baseline.
    pub fn runs(p: &Params) -> Vec<Params> {
        let mut b = p.clone();
        b.model = crate::sim::live::other_model(p.model);
        vec![p.clone(), b]
    }

    /// Start the polar of `p` (replacing one in progress).
    pub fn start_polar(&mut self, p: &Params) {
        self.polar = PolarJob::new(p, self.best).ok();
    }

    fn running(&self) -> bool {
        self.polar
            .as_ref()
            .is_some_and(|j| j.phase() == Phase::Running)
    }

    /// The wind angle and ship speed sliders and the direction.
    fn controls(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let p = shared.params;
        ui.heading(Tw::WindShip.t());
        ui.label(Tw::Presets.t());
        ui.horizontal_wrapped(|ui| {
            for c in preset_controls(p) {
                c.show(ui, actions);
            }
        });
        let angle = Look {
            id: "towing wind angle",
            label: crate::app::i18n::params::param_name("wind.angle_deg"),
            range: (-180.0, 180.0),
            unit: "°",
            idea: Tw::AngleIdea.t(),
            tech: Tw::AngleTech.t(),
        };
        let shown = self.drag.held_deg.unwrap_or(p.wind.angle_deg);
        if let Some(v) = self.held.slider(ui, &angle, shown) {
            actions.push(Action::Set("wind.angle_deg", Value::from(v.round())));
        }
        let speed = Look {
            id: "towing ship speed",
            label: Tw::Speed.t(),
            range: (-10.0, 15.0),
            unit: "m/s",
            idea: Tw::SpeedIdea.t(),
            tech: Tw::SpeedTech.t(),
        };
        if let Some(v) = self.held.slider(ui, &speed, p.ship.speed_m_s) {
            let v = (v * 10.0).round() / 10.0;
            actions.push(Action::Set("ship.speed_m_s", Value::from(v)));
        }
        ui.horizontal(|ui| {
            ui.label(Tw::DirectionLabel.t());
            for (d, name) in [
                (Direction::Down, Common::DirDown),
                (Direction::Up, Common::DirUp),
            ] {
                let r = ui.selectable_label(p.path.direction == d, capitalised(name.t()));
                if r.clicked() && p.path.direction != d {
                    actions.push(Action::Set("path.direction", Value::from(d.as_str())));
                }
            }
        });
    }

    /// The view from above in a rectangle `h` high.
    fn plan(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>, h: f32) {
        ui.strong(Tw::PlanTitle.t());
        let rect = egui::Rect::from_min_size(ui.cursor().min, egui::vec2(ui.available_width(), h));
        let run = shared.run;
        let scene = PlanScene {
            params: run.params(),
            out: run.output(),
            trail: &run.run(0).trail,
        };
        plan::plan_view(ui, rect, &mut self.drag, &scene, actions);
        ui.label(RichText::new(Tw::PlanHint.t()).small().weak());
    }

    /// The polar: its buttons, progress, diagram and table.
    fn polar_ui(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>, h: f32) {
        let top = ui.cursor().min;
        self.polar_parts(ui, shared, actions, h);
        let r = egui::Rect::from_min_max(top, ui.min_rect().max);
        self.outline_part(ui, r, shared, &[POLAR, FAST, CLASS_POLAR]);
    }

    /// The ship panel, outlined when a lesson points at it.
    fn ship_part(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let top = ui.cursor().min;
        self.ship_ui(ui, shared.run, shared.params, actions);
        let r = egui::Rect::from_min_max(top, ui.min_rect().max);
        self.outline_part(ui, r, shared, &[SHIP]);
    }

    /// Outline the part drawn in `r` when a lesson points at one of `parts`.
    fn outline_part(&self, ui: &Ui, r: egui::Rect, shared: &Shared, parts: &[&'static str]) {
        for &part in parts {
            outline(ui, r, shared.highlight, Spot::Part(KEY, part));
        }
    }

    fn polar_parts(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>, h: f32) {
        ui.strong(Tw::PolarTitle.t());
        let running = self.running();
        ui.horizontal_wrapped(|ui| {
            let go = ui
                .add_enabled(!running, egui::Button::new(Tw::Compute.t()))
                .on_hover_text(Tw::ComputeTip.t());
            if go.clicked() {
                self.start_polar(shared.params);
            }
            let before = self.best;
            ui.checkbox(&mut self.best, Tw::Best.t())
                .on_hover_text(Tw::BestTip.t());
            if self.best != before && self.polar.is_some() {
                self.start_polar(shared.params);
            }
            if running && ui.button(Tw::Cancel.t()).clicked() {
                if let Some(j) = &mut self.polar {
                    j.cancel();
                }
            }
        });
        let Some(job) = &self.polar else {
            ui.label(Tw::Intro.t());
            return;
        };
        let (done, all) = job.counts();
        ui.horizontal_wrapped(|ui| {
            let bar = egui::ProgressBar::new(job.progress() as f32)
                .show_percentage()
                .desired_width((ui.available_width() * 0.45).min(260.0));
            ui.add(bar);
            let s = num(job.elapsed_s(), 1);
            let text = match job.phase() {
                Phase::Running => {
                    let text = Tw::Running.fill(&[("done", &done), ("all", &all), ("s", &s)]);
                    match job.workers() {
                        0 => text,
                        1 => format!("{text} · {}", Common::OnWorker.fill(&[("n", &1)])),
                        n => format!("{text} · {}", Common::OnWorkers.fill(&[("n", &n)])),
                    }
                }
                Phase::Done => Tw::Done.fill(&[("all", &all), ("s", &s)]),
                Phase::Cancelled => Tw::Cancelled.fill(&[("done", &done), ("all", &all)]),
            };
            ui.label(text);
        });
        if !job.fits(shared.params) {
            ui.colored_label(theme::ink(theme::CAUTION), Tw::Stale.t());
        }
        let best_key = job.spec.best.as_ref().map(|_| polar_job::BEST.0);
        let rows = job.rows();
        let w = ui.available_width();
        let rect = egui::Rect::from_min_size(ui.cursor().min, egui::vec2(w, h));
        let class = polar_plot::class_points(shared.log, KEY);
        let extra = (best_key, &class[..]);
        polar_plot::polar_plot(ui, rect, rows, shared.params, extra, actions);
        ui.label(RichText::new(Tw::Axes.t()).small().weak());
        for d in [Direction::Down, Direction::Up] {
            let mine: Vec<&PolarRow> = rows.iter().filter(|r| r.direction == d).collect();
            if mine.len() < polar_job::ANGLES.2 {
                continue;
            }
            let dir = Common::direction(d);
            let fwd = forward_angles(mine.iter().copied());
            let text = match (fwd.first(), fwd.last()) {
                (Some(lo), Some(hi)) => {
                    Tw::Helps.fill(&[("dir", &dir), ("lo", &num(*lo, 0)), ("hi", &num(*hi, 0))])
                }
                _ => Tw::NeverHelps.fill(&[("dir", &dir)]),
            };
            ui.label(text);
        }
        rows::table(ui, rows, best_key, actions);
    }
}

/// The polar's height in a column `w` wide, at most `most`: as high as its half disc is
/// wide ([`polar_plot::height_for_width`]), so a large screen shows a large polar, and never so low that
/// its rings crowd.
fn polar_height(w: f32, most: f32) -> f32 {
    polar_plot::height_for_width(w).min(most).max(240.0)
}

impl Tab for TowingView {
    fn info(&self) -> TabInfo {
        TabInfo {
            key: KEY,
            link_names: &[],
            label: Tw::Tab.t(),
            short_label: Tw::Tab.t(),
            tooltip: Tw::TabTip.t(),
            shortcut: (egui::Key::T, Tw::Shortcut.t()),
            runs_jobs: true,
            chooses_direction: true,
        }
    }

    /// The main run (not its baseline).
    fn logged_runs(&self) -> usize {
        1
    }

    fn live_runs(&self, params: &Params) -> Option<Vec<Params>> {
        Some(Self::runs(params))
    }

    fn take_link(&mut self, rest: &mut String) -> (Vec<String>, bool) {
        let mut warnings = Vec::new();
        let mut kept = Vec::new();
        for part in rest.split('&').filter(|s| !s.trim().is_empty()) {
            let entry = part.trim().trim_start_matches('#');
            match entry.split_once('=') {
                Some((POLAR_KEY, v)) => match v {
                    "on" => self.linked = Some(false),
                    "best" => self.linked = Some(true),
                    _ => warnings.push(format!(
                        "permalink: {POLAR_KEY}={v}: allowed on, best; no polar started"
                    )),
                },
                Some((MATRIX_KEY, "on")) => self.linked_matrix = true,
                Some((MATRIX_KEY, v)) => warnings.push(format!(
                    "permalink: {MATRIX_KEY}={v}: allowed on; no matrix started"
                )),
                _ => kept.push(part),
            }
        }
        *rest = kept.join("&");
        (warnings, self.linked.is_some() || self.linked_matrix)
    }

    fn link_opened(&mut self, params: &Params) {
        if std::mem::take(&mut self.linked_matrix) {
            self.start_matrix(params);
        }
        if let Some(best) = self.linked.take() {
            self.best = best;
            self.start_polar(params);
        }
    }

    fn own_controls(&self, shared: &Shared) -> Vec<Control> {
        let running = self.running();
        let mut out = preset_controls(shared.params);
        out.extend(ship::ship_controls(self, shared.params));
        out.extend(matrix_ui::matrix_controls(self, shared.params));
        if let Some(job) = &self.polar {
            let best_key = job.spec.best.as_ref().map(|_| polar_job::BEST.0);
            out.extend(rows::controls(job.rows(), best_key));
        }
        out.extend([
            Control::button(
                format!("{KEY}-polar"),
                Tw::Compute.t().into(),
                Tw::ComputeTip.t().into(),
                Action::press(KEY, "polar"),
            )
            .disabled_if(running),
            Control::tab_toggle(KEY, "best", Tw::Best.t(), Tw::BestTip.t(), self.best),
            Control::button(
                format!("{KEY}-polar-cancel"),
                Tw::Cancel.t().into(),
                String::new(),
                Action::press(KEY, "polar-cancel"),
            )
            .disabled_if(!running),
        ]);
        out
    }

    fn on_action(&mut self, action: &Action, params: &Params) -> Option<Reply> {
        let Action::Press { id, arg, .. } = action else {
            return None;
        };
        if self.ship_press(id, arg, params).is_some() {
            return Some(Reply::default());
        }
        if let Some(r) = self.matrix_press(id, arg, params) {
            return Some(r);
        }
        match *id {
            "polar" => self.start_polar(params),
            "best" => {
                self.best = arg.as_bool()?;
                if self.polar.is_some() {
                    self.start_polar(params);
                }
            }
            "polar-cancel" => {
                if let Some(j) = &mut self.polar {
                    j.cancel();
                }
            }
            _ => return None,
        }
        Some(Reply::default())
    }

    fn readouts(&self, run: Option<&LiveRun>) -> Vec<(&'static str, String, String)> {
        let mut out: Vec<_> = run.map_or_else(Vec::new, |run| {
            readout_rows(run)
                .into_iter()
                .map(|r| (r.id, capitalised(&r.name), r.value))
                .collect()
        });
        if let Some(run) = run {
            out.extend(ship::ship_readouts(self, run));
        }
        let polar = self.polar.as_ref().and_then(|j| rows::readout(j.rows()));
        out.extend(polar.map(|text| ("polar", Tw::Rows.t().to_string(), text)));
        let cells = self.matrix.as_ref().and_then(matrix_ui::matrix_readout);
        out.extend(cells.map(|text| ("matrix", Sh::Cells.t().to_string(), text)));
        out
    }

    fn answer(&self, part: &'static str, _run: &LiveRun, facts: &Facts) -> Option<String> {
        if part == SHIP {
            return lesson::answer_fuel(facts);
        }
        let rows: Vec<_> = self.polar.iter().flat_map(|j| j.rows()).collect();
        let progress = self
            .polar
            .as_ref()
            .filter(|j| j.phase() == Phase::Running)
            .map(|j| j.progress());
        match part {
            POLAR => Some(lesson::answer(&rows, progress, facts)),
            CLASS_POLAR => Some(lesson::answer_class(&rows, progress, facts.log, KEY)),
            FAST => Some(lesson::answer_fast(&rows, progress, facts)),
            _ => None,
        }
    }

    /// A lesson about its polar computes it (without the best placement: quick); one about
    /// the ship panel shows its fuel side.
    fn lesson_setup(&mut self, spot: Spot, shows: bool, params: &Params) {
        if !shows {
            return;
        }
        if [POLAR, FAST, CLASS_POLAR]
            .map(|p| Spot::Part(KEY, p))
            .contains(&spot)
        {
            self.best = false;
            self.start_polar(params);
        }
        if spot == Spot::Part(KEY, SHIP) {
            self.ship_mode = ship::ShipMode::Fuel;
        }
    }

    fn advance(&mut self, budget_ms: f64, _front: bool) {
        let deadline = Instant::now() + std::time::Duration::from_secs_f64(budget_ms / 1e3);
        if let Some(j) = &mut self.polar {
            j.advance(deadline);
        }
        if let Some(j) = &mut self.speed {
            j.advance(deadline);
        }
        if let Some(j) = &mut self.matrix {
            j.advance(deadline);
        }
    }

    /// The polar while it computes, on the pool's workers where there are any.
    fn work(&self) -> Option<Work> {
        let polar =
            (self.polar.as_ref().filter(|_| self.running())).map(|j| (j.progress(), j.workers()));
        let speed = (self.speed.as_ref().filter(|j| j.phase() == Phase::Running))
            .map(|j| (j.progress(), j.workers()));
        let matrix = (self.matrix.as_ref().filter(|j| j.phase() == Phase::Running))
            .map(|j| (j.progress(), j.workers()));
        let (progress, workers) = polar.or(speed).or(matrix)?;
        Some(Work {
            progress,
            in_workers: workers > 0,
        })
    }

    fn status(&self, run: Option<&LiveRun>) -> Option<Value> {
        self.status_of(run?)
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn ui(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let (_, central) = panel_frames(ui);
        let mut open = self.controls_open;
        controls_side(ui, shared, &mut open, |ui| {
            self.controls(ui, shared, actions)
        });
        self.controls_open = open;
        egui::CentralPanel::default().frame(central).show(ui, |ui| {
            warnings_banner(ui, shared, actions);
            crate::app::widgets::crash_help::crash_card(ui, shared, actions);
            let w = ui.available_width();
            let h = ui.available_height();
            if w >= TWO_COLUMNS && !shared.narrow {
                ui.columns(2, |cols| {
                    // The view as large as the column allows, less the room of the
                    // readouts below it, so that their last footnote is not cut.
                    let beside = if self.beside_plan > 0.0 {
                        self.beside_plan + 12.0
                    } else {
                        320.0
                    };
                    let plan_h = (h * 0.55)
                        .min(cols[0].available_width())
                        .min(h - beside)
                        .max(240.0);
                    egui::ScrollArea::vertical()
                        .id_salt("towing_left")
                        .show(&mut cols[0], |ui| {
                            let top = ui.min_rect().top();
                            self.plan(ui, shared, actions, plan_h);
                            ui.separator();
                            readouts(ui, shared.run);
                            let beside = ui.min_rect().bottom() - top - plan_h;
                            if (beside - self.beside_plan).abs() > 0.5 {
                                self.beside_plan = beside;
                                ui.ctx().request_repaint();
                            }
                            ui.separator();
                            self.ship_part(ui, shared, actions);
                        });
                    let polar_h = polar_height(cols[1].available_width(), h * 0.7);
                    egui::ScrollArea::vertical()
                        .id_salt("towing_right")
                        .show(&mut cols[1], |ui| {
                            self.polar_ui(ui, shared, actions, polar_h);
                            ui.separator();
                            self.matrix_ui(ui, shared.params, actions, 260.0);
                        });
                });
            } else {
                egui::ScrollArea::vertical()
                    .id_salt("towing_scroll")
                    .show(ui, |ui| {
                        let plan_h = ui.available_width().min(420.0);
                        self.plan(ui, shared, actions, plan_h);
                        ui.separator();
                        readouts(ui, shared.run);
                        ui.separator();
                        self.ship_part(ui, shared, actions);
                        ui.separator();
                        let polar_h = polar_height(ui.available_width(), 420.0);
                        self.polar_ui(ui, shared, actions, polar_h);
                        ui.separator();
                        self.matrix_ui(ui, shared.params, actions, 240.0);
                    });
            }
        });
    }

    fn top_bar(&mut self, ui: &mut Ui, shared: &Shared, _actions: &mut Vec<Action>) {
        if shared.narrow
            && ui
                .selectable_label(
                    self.controls_open,
                    crate::app::i18n::controls::Ctl::Controls.t(),
                )
                .clicked()
        {
            self.controls_open = !self.controls_open;
        }
    }
}
