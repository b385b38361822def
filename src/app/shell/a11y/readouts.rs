//! The readouts: what a screen reader reads on demand — the live run's numbers, the crash
//! card's words, the showing tab's own ([`crate::app::Tab::readouts`]: Compare's verdict,
//! Towing's pulls and polar, Explore's best point and rows) and the open lesson.

use super::content::Readout;
use super::View;
use crate::app::i18n::access::Ax;
use crate::app::i18n::common::Common;
use crate::app::i18n::controls::capitalised;
use crate::app::i18n::{kn, num};
use crate::app::shell::learn;

fn r(id: &'static str, label: Ax, value: String) -> Readout {
    Readout {
        id,
        label: label.t().into(),
        value,
    }
}

/// Every readout, in the page's order.
pub fn readouts(view: &View) -> Vec<Readout> {
    let mut out = warnings_readout(view).into_iter().collect::<Vec<_>>();
    out.extend(run_readouts(view));
    out.extend(crash_readout(view));
    let current = view.tabs.current();
    for (id, label, value) in current.readouts(view.own_run) {
        out.push(Readout { id, label, value });
    }
    let (id, label, value) = crate::app::shell::class_log::readout(&view.shared, view.tabs);
    out.push(Readout { id, label, value });
    if let Some((id, label, value)) = crate::app::shell::challenge::readout(&view.shared) {
        out.push(Readout { id, label, value });
    }
    if let Some(step) = view.lesson {
        out.extend(lesson_readouts(step, view.answer.as_deref()));
    }
    out
}

/// The live run: direction, model, time, traction now and averaged, swing, DEL.
fn run_readouts(view: &View) -> Vec<Readout> {
    let run = view.shared.run;
    let p = run.params();
    let stats = run.run(0).avg.stats.as_ref();
    let mean = match stats {
        Some(s) => Ax::MeanOver.fill(&[("mean", &kn(s.mean_n)), ("n", &s.cycles)]),
        None => Ax::NotYet.fill(&[("t", &num(run.discard_s(), 0))]),
    };
    let none = || Ax::NoValue.t().to_string();
    let never = || Ax::NotFlown.t().to_string();
    let time = Ax::Seconds.fill(&[("t", &num(run.output().time_s, 1))]);
    let swing = stats.map_or_else(none, |s| {
        Ax::SwingValue.fill(&[("pct", &num(s.amplitude_pct, 0))])
    });
    let dir = Common::direction(p.path.direction);
    let model = Common::model(p.model);
    vec![
        r("direction", Ax::Direction, capitalised(dir.t())),
        r("model", Ax::Model, capitalised(model.t())),
        r("time", Ax::SimTime, time),
        r(
            "traction",
            Ax::TractionNow,
            run.flown().map_or_else(never, |o| kn(o.traction_n)),
        ),
        r(
            "wind-at-kite",
            Ax::WindAtKite,
            run.flown().map_or_else(never, |o| {
                Ax::MetresPerSecond.fill(&[("v", &num(o.wind_at_kite_m_s, 1))])
            }),
        ),
        r("mean", Ax::MeanTraction, mean),
        r("swing", Ax::Swing, swing),
        r("del", Ax::Del, stats.map_or_else(none, |s| kn(s.del_n))),
    ]
}

/// The link's warnings, as the banner shows them with each dotted key after its plain
/// name (the banner keeps the key in its tooltip).
fn warnings_readout(view: &View) -> Option<Readout> {
    let w = view.shared.warnings;
    if w.is_empty() {
        return None;
    }
    let read: Vec<String> = w
        .iter()
        .map(|w| crate::app::i18n::params::warning_read(w))
        .collect();
    Some(r("warnings", Ax::Warnings, read.join(" · ")))
}

/// What the crash card says: what happened, the likely cause, what to try.
fn crash_readout(view: &View) -> Option<Readout> {
    let run = view.shared.run;
    let c = run.crashed()?;
    let reason = crate::app::i18n::crash::reason_text(c);
    let t = num(c.time_s, 1);
    let card = crate::app::i18n::crash::crash_explanation(run.crash_cause()?, c);
    let said = Ax::SayCrashed.fill(&[("t", &t), ("reason", &reason)]);
    Some(r(
        "crash",
        Ax::Crash,
        format!("{said} {} {}", card.why, card.try_this),
    ))
}

/// The open lesson: its step and title, text, question and (shown) answer.
fn lesson_readouts(step: usize, answer: Option<&str>) -> Vec<Readout> {
    let m = learn::STEP_COUNT;
    let title = learn::title(step);
    let mut out = vec![
        r(
            "lesson",
            Ax::Lesson,
            Ax::LessonStep.fill(&[("n", &(step + 1)), ("m", &m), ("title", &title)]),
        ),
        r("lesson-body", Ax::LessonText, learn::body(step)),
        r("question", Ax::Question, learn::question_text(step)),
    ];
    if let Some(answer) = answer {
        out.push(r("answer", Ax::Answer, answer.to_string()));
    }
    out
}
