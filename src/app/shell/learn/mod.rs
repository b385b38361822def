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
use crate::app::control::Control;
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
            for c in controls(self.step, self.answer_shown) {
                c.show(ui, actions);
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

/// The lesson's buttons at step `step`: Back, Next, the answer's toggle, "Set up again" and
/// Close (the panel's header and the text layer's lesson group).
pub fn controls(step: usize, answer_shown: bool) -> Vec<Control> {
    let toggle = if answer_shown {
        L::HideAnswer
    } else {
        L::ShowAnswer
    };
    let b =
        |id: &str, label: L, tip: L, a| Control::button(id, label.t().into(), tip.t().into(), a);
    vec![
        b(
            "lesson-back",
            L::Back,
            L::BackTip,
            Action::Lesson(step.checked_sub(1)),
        )
        .disabled_if(step == 0),
        b(
            "lesson-next",
            L::Next,
            L::NextTip,
            Action::Lesson(Some(step + 1)),
        )
        .disabled_if(step + 1 >= STEP_COUNT),
        Control::button(
            "lesson-answer",
            toggle.t().into(),
            String::new(),
            Action::ShowAnswer(!answer_shown),
        ),
        b(
            "lesson-again",
            L::Again,
            L::AgainTip,
            Action::Lesson(Some(step)),
        ),
        b("lesson-close", L::Close, L::CloseTip, Action::Lesson(None)),
    ]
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

mod answers;
use answers::*;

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
                    "del_n": 1.0, "period_s": 8.0, "loops": 3, "tracking_rms_m": 0.5,
                    "crashed": false, "crash_reason": null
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
