//! What the live region says: the app's state compared frame to frame ([`Seen`]), and the
//! sentence each change gets ([`says`]). The announcer then decides when each is said.

use super::announce::Kind as Say;
use super::View;
use crate::app::i18n::access::Ax;
use crate::app::i18n::controls::Ctl;
use crate::app::i18n::{kn, num};
use web_time::Instant;

/// What changes of the app make an announcement.
#[derive(Clone, Debug, PartialEq)]
pub struct Seen {
    running: bool,
    restarts: u64,
    crashed: bool,
    averaged: bool,
    /// Each tab's job: running or not.
    jobs: Vec<bool>,
    lesson: Option<usize>,
    /// The lesson's answer is shown.
    answer: bool,
    tab: &'static str,
    /// What the showing tab has decided, if anything (Compare's winning direction).
    decided: Option<&'static str>,
    /// The status bar's message (link copied, a value not applied, …) and until when.
    message: Option<(String, Instant)>,
}

impl Seen {
    pub fn of(view: &View) -> Self {
        let run = view.shared.run;
        Seen {
            running: view.shared.running,
            restarts: view.restarts,
            crashed: run.crashed().is_some(),
            averaged: run.run(0).avg.stats.is_some(),
            jobs: view.tabs.iter().map(|t| t.progress().is_some()).collect(),
            lesson: view.lesson,
            answer: view.answer.is_some(),
            tab: view.shared.tab,
            decided: view.tabs.current().decided(view.own_run).map(|(k, _)| k),
            message: view.message.cloned(),
        }
    }
}

/// The sentences for the changes from `old` to `seen`, each with its kind.
pub fn says(old: &Seen, seen: &Seen, view: &View) -> Vec<(Say, String)> {
    let mut says = Vec::new();
    time_says(old, seen, view, &mut says);
    for (t, (was, is)) in view.tabs.iter().zip(old.jobs.iter().zip(&seen.jobs)) {
        if *was && !*is {
            let what = t.label(false);
            says.push((Say::JobDone, Ax::SayJobDone.fill(&[("what", &what)])));
        }
    }
    if seen.lesson != old.lesson {
        if let Some(step) = seen.lesson {
            let m = crate::app::shell::learn::STEP_COUNT;
            let title = crate::app::shell::learn::title(step);
            let text = Ax::SayLesson.fill(&[("n", &(step + 1)), ("m", &m), ("title", &title)]);
            says.push((Say::Lesson, text));
        }
    } else if seen.tab != old.tab {
        let tab = view.tabs.current().label(false);
        says.push((Say::Tab, Ax::SayTab.fill(&[("tab", &tab)])));
    }
    if let (Some((text, _)), true) = (&seen.message, seen.message != old.message) {
        says.push((Say::Message, text.clone()));
    }
    if let (Some(answer), false) = (&view.answer, old.answer) {
        says.push((Say::Answer, Ax::SayAnswer.fill(&[("answer", answer)])));
    }
    if seen.decided.is_some() && seen.decided != old.decided && seen.tab == old.tab {
        if let Some((_, text)) = view.tabs.current().decided(view.own_run) {
            says.push((Say::Verdict, text));
        }
    }
    says
}

/// The run's own events: a restart (its reason, short), play and pause, a crash, the first
/// whole loop.
fn time_says(old: &Seen, seen: &Seen, view: &View, says: &mut Vec<(Say, String)>) {
    let run = view.shared.run;
    // A restart whose reason is the status bar's message (a replaced worker's sentence) is
    // said once, by the message.
    let said = view
        .message
        .is_some_and(|(m, _)| Some(m.as_str()) == view.restart_why);
    if seen.restarts != old.restarts {
        let text = match view.restart_why {
            Some(why) if why != Ctl::WhyRestart.t() => Ax::SayRestarted.fill(&[("why", &why)]),
            _ => Ax::SayRestart.t().into(),
        };
        if !said {
            says.push((Say::Restart, text));
        }
    } else if seen.running != old.running && (old.crashed || !seen.crashed) {
        // A crash stops the clock too; the crash says so itself (not "Paused at …").
        let text = if seen.running {
            Ax::SayPlaying.t().into()
        } else {
            Ax::SayPaused.fill(&[("t", &num(run.output().time_s, 1))])
        };
        says.push((Say::Time, text));
    }
    if seen.crashed && !old.crashed {
        if let Some(c) = run.crashed() {
            let reason = crate::app::i18n::crash::reason_text(c);
            let t = num(c.time_s, 1);
            says.push((
                Say::Crash,
                Ax::SayCrashed.fill(&[("t", &t), ("reason", &reason)]),
            ));
        }
    }
    if seen.averaged && !old.averaged && seen.restarts == old.restarts {
        if let Some(s) = &run.run(0).avg.stats {
            says.push((
                Say::FirstLoop,
                Ax::SayFirstLoop.fill(&[("mean", &kn(s.mean_n))]),
            ));
        }
    }
}
