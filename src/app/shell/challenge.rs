//! The link's challenge on the page: the card over the status bar (its task, the goal with
//! the run's numbers now, a tick once the run's loop averages meet it, and the answer,
//! hidden until the class has tried when the link says so), the text layer's readout and
//! button, and the status. The goal and its check are the core's
//! ([`crate::sim::challenge`]); this module only words them.

use crate::app::control::Control;
use crate::app::engine::live::LiveRun;
use crate::app::i18n::classroom::Cr;
use crate::app::i18n::{kn, num};
use crate::app::tab::{Action, Shared};
use crate::app::widgets::theme;
use crate::sim::challenge::{Attempt, ChallengeId, Goal, RunFacts};
use egui::{RichText, Ui};
use serde::Serialize;

/// What a challenge's goal reads of the showing run: its loop averages, its wind, its crash.
pub fn facts(live: &LiveRun) -> RunFacts {
    let avg = &live.run(0).avg;
    let stats = avg.stats.as_ref();
    RunFacts {
        loops: avg.cycles(),
        crashed: live.crashed().is_some(),
        mean_traction_n: stats.map_or(0.0, |s| s.mean_n),
        forward_mean_n: avg.towing.as_ref().map_or(0.0, |t| t.forward.mean_n),
        wind_m_s: live.params().wind.speed_ref_m_s,
    }
}

/// The challenge's task in words.
fn task(id: ChallengeId) -> &'static str {
    match id {
        ChallengeId::ThreeLoops => Cr::ThreeLoops.t(),
        ChallengeId::BeatAutopilot => Cr::BeatAutopilot.t(),
        ChallengeId::Forward80 => Cr::Forward80.t(),
        ChallengeId::LowestWind => Cr::LowestWind.t(),
    }
}

/// The goal with the run's numbers now (the lowest wind's number only once the answer
/// shows, so the goal does not give it away).
fn goal_line(a: &Attempt, answer: bool) -> String {
    let f = &a.facts;
    let n = f.loops;
    match a.goal {
        None => Cr::Working.fill(&[("pct", &num(a.progress() * 100.0, 0))]),
        Some(Goal::Loops { loops }) => Cr::GoalLoops.fill(&[("loops", &loops), ("now", &n)]),
        Some(Goal::MeanAbove { mean_n, loops }) => Cr::GoalMean.fill(&[
            ("mean", &kn(mean_n)),
            ("loops", &loops),
            ("now", &kn(f.mean_traction_n)),
            ("n", &n),
        ]),
        Some(Goal::ForwardAbove { forward_n, loops }) => Cr::GoalForward.fill(&[
            ("forward", &kn(forward_n)),
            ("loops", &loops),
            ("now", &kn(f.forward_mean_n)),
            ("n", &n),
        ]),
        Some(Goal::WindBelow {
            wind_m_s, loops, ..
        }) => {
            let now = num(f.wind_m_s, 1);
            if answer {
                let w = num(wind_m_s, 1);
                Cr::GoalWind.fill(&[("loops", &loops), ("wind", &w), ("now", &now), ("n", &n)])
            } else {
                Cr::GoalHidden.fill(&[("loops", &loops), ("now", &now), ("n", &n)])
            }
        }
    }
}

/// The answer: the model's number behind the goal.
fn answer(a: &Attempt) -> String {
    match (a.id, a.goal) {
        (_, Some(Goal::WindBelow { lowest_m_s, .. })) => {
            Cr::AnswerWind.fill(&[("wind", &num(lowest_m_s, 1))])
        }
        (ChallengeId::ThreeLoops, _) => {
            let s = a.autopilot.as_ref().map_or(0.0, |s| 3.0 * s.period_s);
            Cr::AnswerLoops.fill(&[("s", &num(s, 0))])
        }
        (ChallengeId::Forward80, _) => Cr::AnswerForward.t().into(),
        _ => {
            let mean = a.autopilot.as_ref().map_or(0.0, |s| s.mean_n);
            Cr::AnswerMean.fill(&[("mean", &kn(mean))])
        }
    }
}

/// The answer's button: off while the link hides it and the class has not tried.
pub fn controls(shared: &Shared) -> Vec<Control> {
    let Some((a, shown)) = shared.challenge else {
        return Vec::new();
    };
    let hidden = shared.class.answer_hidden && !a.tried;
    vec![Control::toggle(
        "challenge-answer",
        Cr::ShowAnswer.t().into(),
        Cr::ShowAnswerTip.t().into(),
        shown,
        Action::ChallengeAnswer(!shown),
    )
    .disabled_because(hidden || a.goal.is_none(), Cr::AnswerWait.t())]
}

/// The card's lines: the task (with the group), the goal, done or not, the answer.
fn lines(shared: &Shared) -> Option<Vec<String>> {
    let (a, shown) = shared.challenge?;
    let mut head = format!("{}: {}", Cr::Heading.t(), task(a.id));
    if let Some(g) = shared.class.group {
        head = format!("{head} ({})", Cr::Group.fill(&[("n", &g)]));
    }
    let done = if a.met { Cr::Met } else { Cr::NotMet };
    let mut out = vec![head, goal_line(a, shown), done.t().into()];
    if shown {
        out.push(answer(a));
    }
    Some(out)
}

/// What the text layer reads of the challenge.
pub fn readout(shared: &Shared) -> Option<(&'static str, String, String)> {
    Some((
        "challenge",
        Cr::Readout.t().into(),
        lines(shared)?.join(" "),
    ))
}

/// The card, over the status bar.
pub fn card(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    let Some(lines) = lines(shared) else {
        return;
    };
    let met = shared.challenge.is_some_and(|(a, _)| a.met);
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(&lines[0]).strong());
        ui.label(&lines[1]);
        let col = if met {
            theme::ink(theme::MESSAGE)
        } else {
            ui.visuals().weak_text_color()
        };
        ui.label(RichText::new(&lines[2]).color(col).strong());
        for c in controls(shared) {
            c.show(ui, actions);
        }
    });
    if let Some(a) = lines.get(3) {
        ui.label(a);
    }
    ui.separator();
}

/// The challenge in the status: its key, whether it is met, its goal (the core's numbers),
/// whether the class has tried and the answer shows.
#[derive(Serialize)]
pub struct ChallengeStatus {
    pub id: &'static str,
    pub met: bool,
    pub goal: Option<Goal>,
    pub tried: bool,
    pub answer_shown: bool,
}

impl ChallengeStatus {
    pub fn of(a: &Attempt, answer_shown: bool) -> Self {
        Self {
            id: a.id.key(),
            met: a.met,
            goal: a.goal,
            tried: a.tried,
            answer_shown,
        }
    }
}
