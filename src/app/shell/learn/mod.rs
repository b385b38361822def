//! The Learn panel: thirteen guided steps for a class. Each step sets the app up (parameters,
//! tab, view options), points at one part of the page ([`Spot`], which the views outline),
//! explains it in a paragraph and asks one question. The answer shows on request and quotes
//! the app's own numbers at that moment ([`Facts`]), never numbers written into the text, so
//! it stays true whatever the model or its defaults become.
//!
//! Opened with key L, the top bar's Learn button or `#lesson=N` in the permalink (a teacher
//! sends a link to one step); Page Down / Page Up (what a presenter's clicker sends) and the
//! panel's buttons go forward and back; the browser remembers the last step.

use super::platform;
use super::registry::Registry;
use crate::app::control::Control;
use crate::app::engine::live::{LiveRun, Speed};
use crate::app::formats::class_log::LogRow;
use crate::app::i18n::learn::L;
use crate::app::i18n::{kn, num};
use crate::app::tab::{Action, Tab};
use crate::app::tabs::{compare, explore, flight, towing};
use crate::app::widgets::spot::{Facts, Spot};
use crate::sim::live::Averages;
use crate::sim::Params;
use egui::{RichText, Ui};

/// One step: its texts, what it points at and the key of the tab it opens.
struct Step {
    title: L,
    body: L,
    question: L,
    spot: Spot,
    tab: &'static str,
}

const STEPS: [Step; 13] = [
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
        spot: Spot::Part(compare::KEY, compare::RESULTS),
        tab: "compare",
    },
    Step {
        title: L::T6,
        body: L::B6,
        question: L::Q6,
        spot: Spot::Part(explore::KEY, explore::RESULTS),
        tab: "explore",
    },
    Step {
        title: L::T7,
        body: L::B7,
        question: L::Q7,
        spot: Spot::Part(towing::KEY, towing::POLAR),
        tab: "towing",
    },
    Step {
        title: L::T8,
        body: L::B8,
        question: L::Q8,
        spot: Spot::TractionPlot,
        tab: "flight",
    },
    Step {
        title: L::T9,
        body: L::B9,
        question: L::Q9,
        spot: Spot::Part(compare::KEY, compare::GUSTS),
        tab: "compare",
    },
    Step {
        title: L::T10,
        body: L::B10,
        question: L::Q10,
        spot: Spot::Part(towing::KEY, towing::SHIP),
        tab: "towing",
    },
    Step {
        title: L::T11,
        body: L::B11,
        question: L::Q11,
        spot: Spot::Part(towing::KEY, towing::FAST),
        tab: "towing",
    },
    Step {
        title: L::T12,
        body: L::B12,
        question: L::Q12,
        spot: Spot::Part(flight::KEY, flight::HAND),
        tab: "flight",
    },
    Step {
        title: L::T13,
        body: L::B13,
        question: L::Q13,
        spot: Spot::Part(towing::KEY, towing::CLASS_POLAR),
        tab: "towing",
    },
];

/// Number of steps (`#lesson=` takes 1 to this).
pub const STEP_COUNT: usize = STEPS.len();

/// How a step sets the app up. Every step starts from the same parameters in every
/// classroom, so a link to step N shows the same thing everywhere: the paper's defaults at
/// ×1, except the gusts step (them in one seeded gusty wind), the fuel step (the Beluga
/// preset, at ×10: its loops are √32 times slower) and the fast-ship step (the paper's kite
/// on a ship at 5 m/s).
#[derive(Clone, Debug, PartialEq)]
pub struct Setup {
    /// The key of the tab it shows.
    pub tab: &'static str,
    pub params: Params,
    pub speed: Speed,
    /// What it points at: each tab sets itself up for it (the force arrows, a job).
    pub spot: Spot,
}

/// The setup of step `step` (0-based; clamped to the last).
pub fn setup(step: usize) -> Setup {
    let s = &STEPS[step.min(STEP_COUNT - 1)];
    let (params, speed) = match s.spot {
        Spot::Part(compare::KEY, compare::GUSTS) => (compare::lesson::gusty_params(), Speed::X1),
        Spot::Part(towing::KEY, towing::SHIP) => {
            (towing::lesson::fuel_params(), towing::lesson::FUEL_SPEED)
        }
        Spot::Part(towing::KEY, towing::FAST) => (towing::lesson::fast_params(), Speed::X1),
        _ => (Params::default(), Speed::X1),
    };
    Setup {
        tab: s.tab,
        params,
        speed,
        spot: s.spot,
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

    /// The panel open at `step`, its answer hidden.
    pub fn open_at(step: usize) -> Self {
        Self {
            open: true,
            step,
            ..Self::default()
        }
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
        // A finger dragging the text scrolls it (selectable labels would take the drag to
        // select), and a shown answer scrolls to its heading at the top: aligning its end
        // at the bottom cut the explanation's first visible line in half and, on a phone,
        // showed only the last lines of a long answer.
        egui::ScrollArea::vertical()
            .max_height(ui.available_height())
            .show(ui, |ui| {
                ui.style_mut().interaction.selectable_labels = false;
                ui.label(step.body.t());
                if let (true, Some(text)) = (self.answer_shown, answer) {
                    let heading = ui.label(RichText::new(L::Answer.t()).strong());
                    ui.label(text);
                    // When the text overflows, room below a short answer lets its heading
                    // reach the top (else the scroll stops short and cuts a line above it).
                    let view = ui.clip_rect().height();
                    if ui.min_rect().height() > view {
                        let below = ui.min_rect().bottom() - heading.rect.top();
                        ui.add_space((view - below).max(0.0));
                    }
                    if std::mem::take(&mut self.reveal) {
                        heading.scroll_to_me(Some(egui::Align::TOP));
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

/// The answer of step `step` from the app's numbers now, or why there is none yet: a step
/// about a tab's own part is answered by that tab (`tab`, the one showing).
pub fn answer(step: usize, f: &Facts, tab: &dyn Tab, run: &LiveRun) -> String {
    let found = match spot(step) {
        Spot::Sphere => Some(answer_sphere(f)),
        Spot::Tracking => answer_tracking(f),
        Spot::Forces => answer_forces(f),
        Spot::PhasePlot => answer_phase(f),
        Spot::TractionPlot => answer_crosswind(f),
        Spot::Part(key, part) if key == tab.key() => tab.answer(part, run, f),
        Spot::Part(..) => None,
    };
    found.unwrap_or_else(|| L::NotYet.t().to_string())
}

mod answers;
use answers::*;

/// The open step's answer from the app's numbers now, while the panel shows it.
pub fn answer_now(
    panel: &LearnPanel,
    (params, log): (&Params, &[LogRow]),
    run: &LiveRun,
    tabs: &Registry,
) -> Option<String> {
    (panel.open && panel.answer_shown).then(|| {
        let mut facts = facts(params, run);
        facts.log = log;
        tabs.current().lesson_facts(run, &mut facts);
        answer(panel.step, &facts, tabs.current(), run)
    })
}

/// The facts every tab's lesson answer may quote, from the showing run; the showing tab
/// adds its own ([`crate::app::Tab::lesson_facts`]).
pub fn facts<'a>(params: &'a Params, run: &'a LiveRun) -> Facts<'a> {
    Facts {
        log: &[],
        params,
        out: run.output(),
        discard_s: run.discard_s(),
        main: Some(&run.run(0).avg),
        baseline: None,
    }
}

/// The step this browser showed last (0-based; the first when none is remembered).
pub fn remembered_step() -> usize {
    platform::load_pref("lesson")
        .and_then(|s| s.parse::<usize>().ok())
        .map_or(0, |n| n.saturating_sub(1))
        .min(STEP_COUNT - 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_step_but_the_wind_and_ship_steps_starts_from_the_defaults_at_x1() {
        for i in 0..STEP_COUNT {
            let s = setup(i);
            let mut p = s.params.clone();
            match i {
                8 => {
                    assert!(p.wind.turbulence_intensity > 0.0);
                    p.wind = Params::default().wind;
                }
                9 => {
                    assert_eq!(crate::sim::ship::Preset::nearest(&p).as_str(), "beluga");
                    assert_eq!(s.speed, Speed::X10);
                    continue;
                }
                10 => {
                    assert_eq!((p.ship.speed_m_s, p.wind.angle_deg), (5.0, 90.0));
                    p.ship.speed_m_s = 0.0;
                    p.wind.angle_deg = Params::default().wind.angle_deg;
                }
                _ => {}
            }
            assert_eq!(p, Params::default(), "step {}", i + 1);
            assert_eq!(s.speed, Speed::X1);
            assert_eq!(s.spot == Spot::Forces, i == 2, "step {}", i + 1);
        }
        assert_eq!(setup(4).tab, "compare");
        assert_eq!(setup(5).tab, "explore");
        assert_eq!(setup(5).spot, Spot::Part(explore::KEY, explore::RESULTS));
        assert_eq!(setup(8).spot, Spot::Part(compare::KEY, compare::GUSTS));
        assert_eq!((setup(9).tab, setup(10).tab), ("towing", "towing"));
        assert_eq!(setup(11).spot, Spot::Part(flight::KEY, flight::HAND));
        assert_eq!(
            setup(99).spot,
            Spot::Part(towing::KEY, towing::CLASS_POLAR),
            "clamped to the last step"
        );
    }

    #[test]
    fn the_towing_steps_open_the_polar_and_the_simple_theory() {
        let (seven, eight) = (setup(6), setup(7));
        assert_eq!((seven.tab, eight.tab), ("towing", "flight"));
        let polar = Spot::Part(towing::KEY, towing::POLAR);
        assert_eq!((seven.spot, eight.spot), (polar, Spot::TractionPlot));
        for i in 0..6 {
            assert!(
                ![polar, Spot::TractionPlot].contains(&spot(i)),
                "step {}",
                i + 1
            );
        }
    }

    #[test]
    fn two_close_numbers_print_differently() {
        use crate::app::i18n::distinct_decimals;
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
