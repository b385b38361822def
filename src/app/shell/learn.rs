//! The Learn panel: eight guided steps for a class. Each step sets the app up (parameters,
//! tab, view options), points at one part of the page ([`Spot`], which the views outline),
//! explains it in a paragraph and asks one question. The answer shows on request and quotes
//! the app's own numbers at that moment ([`Facts`]), never numbers written into the text, so
//! it stays true whatever the model or its defaults become.
//!
//! Opened with key L, the top bar's Learn button or `#lesson=N` in the permalink (a teacher
//! sends a link to one step); Page Down / Page Up (what a presenter's clicker sends) and the
//! panel's buttons go forward and back; the browser remembers the last step.

use super::platform;
use crate::app::engine::live::{LiveRun, Speed};
use crate::app::i18n::common::Common;
use crate::app::i18n::learn::L;
use crate::app::i18n::{kn, num};
use crate::app::widgets::spot::{Facts, Spot};
use crate::app::{Action, KiteApp, LessonSetup};
use crate::sim::live::Averages;
use crate::sim::polar::forward_angles;
use crate::sim::quasi_steady::QuasiSteady;
use crate::sim::sweep::SweepRow;
use crate::sim::{Direction, Model, Params};
use egui::{RichText, Ui};

/// One step: its texts, what it points at and the key of the tab it opens.
struct Step {
    title: L,
    body: L,
    question: L,
    spot: Spot,
    tab: &'static str,
}

const STEPS: [Step; 8] = [
    Step {
        title: L::T1,
        body: L::B1,
        question: L::Q1,
        spot: Spot::Sphere,
        tab: "flight",
    },
    Step {
        title: L::T2,
        body: L::B2,
        question: L::Q2,
        spot: Spot::Tracking,
        tab: "flight",
    },
    Step {
        title: L::T3,
        body: L::B3,
        question: L::Q3,
        spot: Spot::Forces,
        tab: "flight",
    },
    Step {
        title: L::T4,
        body: L::B4,
        question: L::Q4,
        spot: Spot::PhasePlot,
        tab: "flight",
    },
    Step {
        title: L::T5,
        body: L::B5,
        question: L::Q5,
        spot: Spot::CompareResults,
        tab: "compare",
    },
    Step {
        title: L::T6,
        body: L::B6,
        question: L::Q6,
        spot: Spot::ExploreResults,
        tab: "explore",
    },
    Step {
        title: L::T7,
        body: L::B7,
        question: L::Q7,
        spot: Spot::TowingPolar,
        tab: "towing",
    },
    Step {
        title: L::T8,
        body: L::B8,
        question: L::Q8,
        spot: Spot::TractionPlot,
        tab: "flight",
    },
];

/// Number of steps (`#lesson=` takes 1 to this).
pub const STEP_COUNT: usize = STEPS.len();

/// The Explore preset step 6 runs (index into the Explore tab's `PRESETS`: "Figure size").
pub const FIGURE_SIZE_PRESET: usize = 0;

/// How a step sets the app up. Every step starts from the paper's defaults, so a link to
/// step N shows the same thing in every classroom.
#[derive(Clone, Debug, PartialEq)]
pub struct Setup {
    /// The key of the tab it shows.
    pub tab: &'static str,
    pub params: Params,
    pub speed: Speed,
    /// What it asks of the tabs (force arrows, a preset of the tab it shows).
    pub tabs: LessonSetup,
}

/// The setup of step `step` (0-based; clamped to the last).
pub fn setup(step: usize) -> Setup {
    let s = &STEPS[step.min(STEP_COUNT - 1)];
    Setup {
        tab: s.tab,
        params: Params::default(),
        speed: Speed::X1,
        tabs: LessonSetup {
            show_forces: s.spot == Spot::Forces,
            show_theory: s.spot == Spot::TractionPlot,
            polar: s.spot == Spot::TowingPolar,
            preset: (s.spot == Spot::ExploreResults).then_some(FIGURE_SIZE_PRESET),
        },
    }
}

/// The part of the page step `step` points at.
pub fn spot(step: usize) -> Spot {
    STEPS[step.min(STEP_COUNT - 1)].spot
}

/// The open lesson: which step, and whether its answer shows.
#[derive(Clone, Debug, Default)]
pub struct LearnPanel {
    pub open: bool,
    pub step: usize,
    pub answer_shown: bool,
    /// Scroll the answer into view on the next frame (it was just asked for).
    reveal: bool,
}

impl LearnPanel {
    /// Show or hide the answer ([`Action::ShowAnswer`]); a shown one scrolls into view.
    pub fn show_answer(&mut self, on: bool) {
        self.answer_shown = on;
        self.reveal = on;
    }

    /// The step the panel points at, while it is open.
    pub fn highlight(&self) -> Option<Spot> {
        self.open.then(|| spot(self.step))
    }

    /// Draw the panel (the caller gives it its place: a bottom panel above the status bar)
    /// with the answer worded by [`answer`] when it shows.
    pub fn ui(&mut self, ui: &mut Ui, answer: Option<&str>, actions: &mut Vec<Action>) {
        let step = &STEPS[self.step.min(STEP_COUNT - 1)];
        ui.horizontal_wrapped(|ui| {
            ui.strong(L::Panel.t());
            ui.label(L::StepOf.fill(&[("n", &(self.step + 1)), ("m", &STEP_COUNT)]));
            ui.heading(step.title.t());
            let back = ui.add_enabled(self.step > 0, egui::Button::new(L::Back.t()));
            if back.on_hover_text(L::BackTip.t()).clicked() {
                actions.push(Action::Lesson(Some(self.step - 1)));
            }
            let next = ui.add_enabled(self.step + 1 < STEP_COUNT, egui::Button::new(L::Next.t()));
            if next.on_hover_text(L::NextTip.t()).clicked() {
                actions.push(Action::Lesson(Some(self.step + 1)));
            }
            // In the header, so it never scrolls out of reach.
            let toggle = if self.answer_shown {
                L::HideAnswer
            } else {
                L::ShowAnswer
            };
            if ui.button(toggle.t()).clicked() {
                actions.push(Action::ShowAnswer(!self.answer_shown));
            }
            if ui
                .button(L::Again.t())
                .on_hover_text(L::AgainTip.t())
                .clicked()
            {
                actions.push(Action::Lesson(Some(self.step)));
            }
            if ui
                .button(L::Close.t())
                .on_hover_text(L::CloseTip.t())
                .clicked()
            {
                actions.push(Action::Lesson(None));
            }
        });
        // The question stays in sight above the explanation, which scrolls: on a phone the
        // panel is a few lines high, and a question cut off by the status bar is lost.
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(L::Question.t()).strong());
            ui.label(question_text(self.step));
        });
        egui::ScrollArea::vertical()
            .max_height(ui.available_height())
            .show(ui, |ui| {
                ui.label(step.body.t());
                if let (true, Some(text)) = (self.answer_shown, answer) {
                    ui.label(RichText::new(L::Answer.t()).strong());
                    let shown = ui.label(text);
                    if std::mem::take(&mut self.reveal) {
                        shown.scroll_to_me(Some(egui::Align::BOTTOM));
                    }
                }
            });
    }
}

/// The title of step `step`.
pub fn title(step: usize) -> &'static str {
    STEPS[step.min(STEP_COUNT - 1)].title.t()
}

/// The text of step `step`.
pub fn body(step: usize) -> String {
    STEPS[step.min(STEP_COUNT - 1)].body.t().to_string()
}

/// The question of step `step` (step 6 names the paper's figure from the defaults).
pub fn question_text(step: usize) -> String {
    let p = Params::default();
    STEPS[step.min(STEP_COUNT - 1)].question.fill(&[
        ("paper_w", &num(p.path.width_deg, 0)),
        ("paper_h", &num(p.path.height_deg, 0)),
    ])
}

/// The answer of step `step` from the app's numbers now, or why there is none yet.
pub fn answer(step: usize, f: &Facts) -> String {
    let found = match step.min(STEP_COUNT - 1) {
        0 => Some(answer_sphere(f)),
        1 => answer_tracking(f),
        2 => answer_forces(f),
        3 => answer_phase(f),
        4 => answer_compare(f),
        5 => return answer_explore(f),
        6 => return answer_sailing(f),
        _ => answer_crosswind(f),
    };
    found.unwrap_or_else(|| L::NotYet.t().to_string())
}

fn answer_sphere(f: &Facts) -> String {
    let p = &f.params.path;
    L::A1.fill(&[
        ("azimuth", &num(p.offset_azimuth_deg.abs(), 0)),
        ("elevation", &num(90.0 - p.centre_colatitude_deg, 0)),
        ("height", &num(f.out.height_m, 0)),
        ("length", &num(f.params.cable.length_m, 0)),
    ])
}

fn answer_tracking(f: &Facts) -> Option<String> {
    if f.out.time_s < f.discard_s + 1.0 {
        return None;
    }
    let rms = f.out.tracking_rms_m;
    let width_m = f.params.path.width_deg.to_radians() * f.params.cable.length_m;
    Some(L::A2.fill(&[
        ("rms", &num(rms, 2)),
        ("width", &num(width_m, 0)),
        ("pct", &num(100.0 * rms / width_m, 1)),
    ]))
}

/// The phase-averaged traction (the same for every student, unlike the instant value that
/// changes around the loop) against the weight; the ratio is that of the two numbers as
/// printed, so that a student who divides them gets it.
fn answer_forces(f: &Facts) -> Option<String> {
    let mean_n = f.main?.stats.as_ref()?.mean_n;
    let weight_n = f.out.forces.gravity.length();
    let (mean_kn, weight) = (printed(mean_n / 1e3, 2), printed(weight_n, 1));
    Some(L::A3.fill(&[
        ("traction", &format!("{} kN", num(mean_kn, 2))),
        ("ratio", &num(1e3 * mean_kn / weight.max(1e-9), 0)),
        ("weight", &format!("{} N", num(weight, 1))),
    ]))
}

/// `x` rounded to `decimals` digits, as [`num`] prints it.
fn printed(x: f64, decimals: usize) -> f64 {
    let k = 10f64.powi(decimals as i32);
    (x * k).round() / k
}

/// The fewest decimals, from `min` up to 6, at which `a` and `b` print differently (two
/// means 0.3 % apart must not both read "1.71 kN").
fn distinct_decimals(a: f64, b: f64, min: usize) -> usize {
    (min..=6).find(|&k| num(a, k) != num(b, k)).unwrap_or(6)
}

/// Where on the loop the phase bin `i` of `n` lies: on a straight or in a turn.
fn where_in_loop(avg: &Averages, i: usize, n: usize) -> &'static str {
    let phase = (i as f64 + 0.5) / n as f64;
    match &avg.turns {
        Some(t) if t.contains(phase) => L::InTurn.t(),
        _ => L::OnStraight.t(),
    }
}

fn answer_phase(f: &Facts) -> Option<String> {
    let (main, base) = (f.main?, f.baseline?);
    let (s, b) = (main.stats.as_ref()?, base.stats.as_ref()?);
    let n = main.curve.len();
    let arg = |better: fn(f64, f64) -> bool| {
        (0..n).fold(0, |k, i| {
            if better(main.curve[i], main.curve[k]) {
                i
            } else {
                k
            }
        })
    };
    let (imax, imin) = (arg(|a, b| a > b), arg(|a, b| a < b));
    Some(L::A4.fill(&[
        ("max", &kn(s.max_n)),
        ("max_where", &where_in_loop(main, imax, n)),
        ("min", &kn(s.min_n)),
        ("min_where", &where_in_loop(main, imin, n)),
        ("amp", &num(s.amplitude_pct, 0)),
        ("hd_amp", &num(b.amplitude_pct, 0)),
    ]))
}

fn answer_compare(f: &Facts) -> Option<String> {
    let v = f.compare.as_ref()?;
    if v.loops == 0 {
        return None;
    }
    let msg = if v.difference_pct >= 0.0 {
        L::A5Down
    } else {
        L::A5Up
    };
    let diff = if v.difference_pct >= 0.0 {
        v.difference_pct
    } else {
        // The same difference measured against the down-loops.
        100.0 * (v.up.mean_traction_n / v.down.mean_traction_n - 1.0)
    };
    let (down, up) = (v.down.mean_traction_n / 1e3, v.up.mean_traction_n / 1e3);
    let k = distinct_decimals(down, up, 3);
    Some(msg.fill(&[
        ("diff", &num(diff, 2)),
        ("down", &format!("{} kN", num(down, k))),
        ("up", &format!("{} kN", num(up, k))),
        ("amp_down", &num(v.down.amplitude_pct, 0)),
        ("amp_up", &num(v.up.amplitude_pct, 0)),
    ]))
}

/// The best figure of one direction (of the map's model) and the paper's figure flown the
/// same way.
struct BestFigure<'a> {
    best: &'a SweepRow,
    paper: &'a SweepRow,
}

impl<'a> BestFigure<'a> {
    fn of(f: &Facts<'a>, d: Direction, m: Model) -> Option<Self> {
        let flown = || {
            f.explore
                .iter()
                .copied()
                .filter(move |r| r.direction == d.as_str() && r.model == m.as_str())
        };
        let best = crate::sim::sweep::best(flown(), crate::sim::sweep::Metric::Mean)?;
        let p = Params::default().path;
        let paper = flown().find(|r| {
            value(r, "path.width_deg") == p.width_deg
                && value(r, "path.height_deg") == p.height_deg
                && r.usable()
        })?;
        Some(Self { best, paper })
    }

    fn gain_pct(&self) -> f64 {
        100.0 * (self.best.mean_traction_n / self.paper.mean_traction_n - 1.0)
    }
}

fn value(r: &SweepRow, k: &str) -> f64 {
    r.values.get(k).copied().unwrap_or(f64::NAN)
}

fn direction_words(d: Direction) -> &'static str {
    Common::direction(d).t()
}

/// Step 6 answers about the map on screen (the direction it shows), says so when its best
/// figure is the largest or smallest tried, and then names the other direction's best, which
/// the student sees by switching the map.
fn answer_explore(f: &Facts) -> String {
    use crate::sim::sweep::{edges, End};
    if let Some(p) = f.explore_progress {
        return L::Running.fill(&[("pct", &num(100.0 * p, 0))]);
    }
    let (shown, model) = f.explore_map.unwrap_or((Direction::Down, Model::Seed));
    let Some(here) = BestFigure::of(f, shown, model) else {
        return L::NotYet.t().to_string();
    };
    let mut text = L::A6.fill(&[
        ("dir", &direction_words(shown)),
        ("width", &num(value(here.best, "path.width_deg"), 0)),
        ("height", &num(value(here.best, "path.height_deg"), 0)),
        ("mean", &kn(here.best.mean_traction_n)),
        ("gain", &num(here.gain_pct(), 1)),
        ("paper", &kn(here.paper.mean_traction_n)),
    ]);
    let at: Vec<&str> = edges(&f.explore_axes, here.best)
        .iter()
        .filter_map(|e| match (e.key.as_str(), e.end) {
            ("path.width_deg", End::Highest) => Some(L::Widest.t()),
            ("path.width_deg", End::Lowest) => Some(L::Narrowest.t()),
            ("path.height_deg", End::Highest) => Some(L::Tallest.t()),
            ("path.height_deg", End::Lowest) => Some(L::Flattest.t()),
            _ => None,
        })
        .collect();
    if !at.is_empty() {
        text += " ";
        text += &L::A6Edge.fill(&[("what", &at.join(L::And.t()))]);
    }
    let other = match shown {
        Direction::Down => Direction::Up,
        Direction::Up => Direction::Down,
    };
    if let Some(there) = BestFigure::of(f, other, model) {
        text += " ";
        text += &L::A6Other.fill(&[
            ("dir", &direction_words(other)),
            ("width", &num(value(there.best, "path.width_deg"), 0)),
            ("height", &num(value(there.best, "path.height_deg"), 0)),
            ("mean", &kn(there.best.mean_traction_n)),
            ("gain", &num(there.gain_pct(), 1)),
        ]);
    }
    text
}

/// "to port" or "to starboard" for a sideways pull `side_n` (positive to port).
fn side_word(side_n: f64) -> &'static str {
    if side_n >= 0.0 {
        L::ToPort.t()
    } else {
        L::ToStarboard.t()
    }
}

/// Step 7: the angles at which the polar pulls the ship forward, its best row, and the live
/// pull split along and across the course.
fn answer_sailing(f: &Facts) -> String {
    if let Some(p) = f.polar_progress {
        return L::PolarRunning.fill(&[("pct", &num(100.0 * p, 0))]);
    }
    if f.polar.is_empty() {
        return L::NoPolar.t().to_string();
    }
    let Some(tow) = f.main.and_then(|m| m.towing.as_ref()) else {
        return L::NotYet.t().to_string();
    };
    let range = |d: Direction| {
        let dir = crate::app::i18n::explore::direction_name(d.as_str());
        let fwd = forward_angles(f.polar.iter().copied().filter(|r| r.direction == d));
        match (fwd.first(), fwd.last()) {
            (Some(lo), Some(hi)) => L::HelpsRange.fill(&[
                ("dir", &dir.t()),
                ("lo", &num(*lo, 0)),
                ("hi", &num(*hi, 0)),
            ]),
            _ => L::HelpsNever.fill(&[("dir", &dir.t())]),
        }
    };
    // The rows that flew, with their forward and sideways pull.
    let flown = || (f.polar.iter()).filter_map(|r| Some((r, r.forward_mean_n?, r.side_mean_n?)));
    let best = flown().max_by(|a, b| a.1.total_cmp(&b.1));
    let most_side = flown().max_by(|a, b| a.2.abs().total_cmp(&b.2.abs()));
    let (Some((best, best_fwd, _)), Some((most, most_fwd, most_side))) = (best, most_side) else {
        return L::NotYet.t().to_string();
    };
    let mut angles: Vec<f64> = f.polar.iter().map(|r| r.wind_angle_deg).collect();
    angles.dedup();
    let (first, last) = (angles[0], angles[angles.len() - 1]);
    let side = tow.side.mean_n;
    let heel = side * f.params.ship.attach_height_m;
    L::A7.fill(&[
        ("n", &angles.len()),
        ("first", &num(first, 0)),
        ("last", &num(last, 0)),
        ("down", &range(Direction::Down)),
        ("up", &range(Direction::Up)),
        ("best", &kn(best_fwd)),
        (
            "best_dir",
            &crate::app::i18n::explore::direction_name(best.direction.as_str()).t(),
        ),
        ("best_deg", &num(best.wind_angle_deg, 0)),
        ("most_side", &kn(most_side.abs())),
        ("most_side_dir", &side_word(most_side)),
        ("most_side_deg", &num(most.wind_angle_deg, 0)),
        ("most_side_fwd", &kn(most_fwd)),
        ("deg", &num(f.params.wind.angle_deg, 0)),
        ("fwd", &kn(tow.forward.mean_n)),
        ("side", &kn(side.abs())),
        ("side_dir", &side_word(side)),
        ("heel", &format!("{} kN·m", num(heel.abs() / 1e3, 2))),
    ])
}

/// Step 8: the crosswind law's factor 1 + (C_L/C_D)² at this instant (with the line's drag
/// folded into C_D, as [`QuasiSteady`] does), and the law's mean against the simulation's.
fn answer_crosswind(f: &Facts) -> Option<String> {
    let main = f.main?;
    let (sim, tow) = (main.stats.as_ref()?, main.towing.as_ref()?);
    let law = QuasiSteady::new(f.params);
    let ld = f.out.cl / (f.out.cd + law.line_cd);
    let factor = 1.0 + ld * ld;
    let gap = 100.0 * (sim.mean_n / tow.theory.mean_n - 1.0);
    let template = if gap >= 0.0 { L::A8Above } else { L::A8Below };
    Some(template.fill(&[
        ("ld", &num(ld, 1)),
        ("still", &kn(f.out.theory_n / factor)),
        ("factor", &num(factor, 0)),
        ("law_now", &kn(f.out.theory_n)),
        ("n", &sim.cycles),
        ("law", &kn(tow.theory.mean_n)),
        ("sim", &kn(sim.mean_n)),
        ("gap", &num(gap.abs(), 1)),
    ]))
}

// --- The app's side: applying a step, gathering the facts, the keys. ---

/// The facts every tab's lesson answer may quote, from the showing run; the showing tab
/// adds its own ([`crate::app::Tab::lesson_facts`]).
pub fn facts<'a>(params: &'a Params, run: &'a LiveRun) -> Facts<'a> {
    Facts {
        params,
        out: run.output(),
        discard_s: run.discard_s(),
        main: Some(&run.run(0).avg),
        baseline: None,
        compare: None,
        explore: Vec::new(),
        explore_progress: None,
        explore_axes: Vec::new(),
        explore_map: None,
        polar: Vec::new(),
        polar_progress: None,
    }
}

/// The step this browser showed last (0-based; the first when none is remembered).
pub fn remembered_step() -> usize {
    platform::load_pref("lesson")
        .and_then(|s| s.parse::<usize>().ok())
        .map_or(0, |n| n.saturating_sub(1))
        .min(STEP_COUNT - 1)
}

impl KiteApp {
    /// Apply [`Action::Lesson`]: open step `step` set up as it needs, or close the panel.
    /// The runs restart only if the step's parameters differ from the current ones.
    pub(crate) fn open_lesson(&mut self, step: Option<usize>) {
        let Some(step) = step else {
            self.learn.open = false;
            self.write_url();
            return;
        };
        let step = step.min(STEP_COUNT - 1);
        let s = setup(step);
        self.open_panel(step);
        self.runs.set_speed(s.speed);
        self.runs.running = true;
        let current = self.tabs.current_key();
        for t in self.tabs.iter_mut() {
            t.lesson_setup(&s.tabs, t.key() == s.tab, &s.params);
        }
        if s.tab != current {
            self.set_tab(s.tab);
        }
        let why = super::context::what_changed(&self.ctx.params, &s.params);
        self.replace_params(s.params, why, true);
        self.write_url();
    }

    /// Show the panel at `step` (its answer hidden) without setting anything up.
    fn open_panel(&mut self, step: usize) {
        self.learn = LearnPanel {
            open: true,
            step,
            ..LearnPanel::default()
        };
        platform::save_pref("lesson", &(step + 1).to_string());
    }

    /// Apply [`Action::ToggleLearn`]: open the panel at the remembered step, or close it.
    /// Neither touches the runs: a class keeps what it was watching.
    pub(crate) fn toggle_learn(&mut self) {
        if self.learn.open {
            self.learn.open = false;
        } else {
            self.open_panel(remembered_step());
        }
        self.write_url();
    }

    /// The open lesson step (0-based), if the panel is open.
    pub fn lesson(&self) -> Option<usize> {
        self.learn.open.then_some(self.learn.step)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_step_starts_from_the_defaults_at_x1_and_forces_only_in_step_3() {
        for i in 0..STEP_COUNT {
            let s = setup(i);
            assert_eq!(s.params, Params::default());
            assert_eq!(s.speed, Speed::X1);
            assert_eq!(s.tabs.show_forces, i == 2, "step {}", i + 1);
        }
        assert_eq!(setup(4).tab, "compare");
        assert_eq!(setup(5).tab, "explore");
        assert_eq!(setup(5).tabs.preset, Some(FIGURE_SIZE_PRESET));
        assert_eq!(setup(99).tab, "flight", "clamped to the last step");
    }

    #[test]
    fn the_towing_steps_open_the_polar_and_the_simple_theory() {
        let (seven, eight) = (setup(6), setup(7));
        assert_eq!((seven.tab, eight.tab), ("towing", "flight"));
        assert!(seven.tabs.polar && !seven.tabs.show_theory);
        assert!(eight.tabs.show_theory && !eight.tabs.polar);
        for i in 0..6 {
            assert!(
                !setup(i).tabs.polar && !setup(i).tabs.show_theory,
                "step {}",
                i + 1
            );
        }
        assert_eq!((spot(6), spot(7)), (Spot::TowingPolar, Spot::TractionPlot));
    }

    /// A made-up figure-size sweep: (width, height, direction, mean N).
    fn rows(cells: &[(f64, f64, &str, f64)]) -> Vec<SweepRow> {
        cells
            .iter()
            .enumerate()
            .map(|(i, &(w, h, d, mean))| {
                let mut r: SweepRow = serde_json::from_value(serde_json::json!({
                    "index": i, "values": {"path.width_deg": w, "path.height_deg": h},
                    "direction": d, "model": "seed", "mean_traction_n": mean,
                    "max_traction_n": mean, "min_traction_n": mean, "amplitude_pct": 50.0,
                    "del_n": 1.0, "period_s": 8.0, "loops": 3, "crashed": false,
                    "crash_reason": null
                }))
                .expect("a row");
                r.index = i;
                r
            })
            .collect()
    }

    #[test]
    fn step_6_answers_about_the_map_shown_and_says_when_the_best_is_on_the_edge() {
        crate::app::i18n::set_lang(crate::app::i18n::Lang::En);
        let made = rows(&[
            (40.0, 15.0, "down", 1700.0),
            (60.0, 15.0, "down", 1886.0),
            (60.0, 10.0, "down", 0.0),
            (40.0, 15.0, "up", 1710.0),
            (60.0, 15.0, "up", 1800.0),
            (60.0, 10.0, "up", 1940.0),
        ]);
        let (params, out) = (Params::default(), crate::sim::StepOutput::default());
        let mut f = Facts {
            params: &params,
            out: &out,
            discard_s: 20.0,
            main: None,
            baseline: None,
            compare: None,
            explore: made.iter().collect(),
            explore_progress: None,
            polar: Vec::new(),
            polar_progress: None,
            explore_axes: vec![
                crate::sim::sweep::Axis::parse("path.width_deg=20:60:9").unwrap(),
                crate::sim::sweep::Axis::parse("path.height_deg=5:25:5").unwrap(),
            ],
            explore_map: Some((Direction::Down, Model::Seed)),
        };
        let a = answer(5, &f);
        assert!(
            a.starts_with(
                "On the map shown (down-loops), the best is 60° × 15° with 1.89 kN: 10.9 % more"
            ),
            "{a}"
        );
        assert!(
            a.contains("It is the widest figure tried: widen the range"),
            "{a}"
        );
        assert!(
            a.contains(
                "Switch the map to up-loops: there the best is 60° × 10° with 1.94 kN, 13.5 % more"
            ),
            "{a}"
        );
        f.explore_map = Some((Direction::Up, Model::Seed));
        let a = answer(5, &f);
        assert!(
            a.starts_with("On the map shown (up-loops), the best is 60° × 10°"),
            "{a}"
        );
        assert!(a.contains("the widest figure tried"), "{a}");
    }

    #[test]
    fn two_close_numbers_print_differently() {
        assert_eq!(distinct_decimals(1.7108, 1.7062, 3), 3);
        assert_eq!(distinct_decimals(1.71049, 1.71041, 3), 4);
        assert_eq!(distinct_decimals(1.0, 1.0, 3), 6);
        assert_eq!(printed(1.7149, 2), 1.71);
    }

    #[test]
    fn the_question_names_the_papers_figure() {
        let q = question_text(5);
        assert!(q.contains("40° × 15°"), "{q}");
    }
}
