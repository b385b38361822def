//! The status sentence: what the simulation is doing now in one sentence of the page's
//! language, for the status bar, the text layer's summary and the page's status element.

use crate::app::engine::live::LiveRun;
use crate::app::i18n::common::Common;
use crate::app::i18n::{kn, num};
use crate::sim::compare::Quantity;
use crate::sim::{Crash, CrashCause};

/// The status sentence in the page's language, e.g. "Flying down-loops (the paper's model)
/// at t = 35.5 s; traction 1.57 kN; mean 1.71 kN over 2 loops".
///
/// A run paused because another crashed (`stopped_by`: the clock stops at a crash, and a
/// tab shown after it starts its own runs paused at t = 0) says so, with the crash's time
/// and likely cause.
pub fn sentence(run: &LiveRun, running: bool, stopped_by: Option<&(Crash, CrashCause)>) -> String {
    let p = run.params();
    let o = run.output();
    if let Some(c) = run.crashed() {
        let reason = crate::app::i18n::crash::reason_text(c);
        return Common::StatusCrashed.fill(&[("t", &num(c.time_s, 1)), ("reason", &reason)]);
    }
    let dir = Common::direction(p.path.direction);
    let model = Common::model(p.model);
    let both = run.len() >= 2 && run.sim_of(1).params().path.direction != p.path.direction;
    if let (false, Some((c, cause))) = (running, stopped_by) {
        let msg = if both {
            Common::StatusBothStopped
        } else {
            Common::StatusStopped
        };
        return msg.fill(&[
            ("t", &num(o.time_s, 1)),
            ("tc", &num(c.time_s, 1)),
            ("cause", &crate::app::i18n::crash::cause_words(*cause, c)),
            ("dir", &dir.t()),
            ("model", &model.t()),
        ]);
    }
    if both {
        return both_sentence(run, running, model);
    }
    let avg = match &run.run(0).avg.stats {
        Some(s) => Common::StatusAveraged.fill(&[("mean", &kn(s.mean_n)), ("n", &s.cycles)]),
        None => Common::StatusNotYet.fill(&[("t", &num(run.discard_s(), 0))]),
    };
    let msg = if running {
        Common::StatusFlying
    } else {
        Common::StatusPaused
    };
    msg.fill(&[
        ("dir", &dir.t()),
        ("model", &model.t()),
        ("t", &num(o.time_s, 1)),
        ("traction", &kn(o.traction_n)),
        ("avg", &avg),
    ])
}

/// The status sentence of a run set that flies both directions (the Compare tab): it names
/// both runs and both means.
///
/// Off downwind it gives the means of the forward pull, the quantity Compare's verdict and
/// plot are of ([`Quantity::for_wind_angle`]), not the traction's.
fn both_sentence(run: &LiveRun, running: bool, model: Common) -> String {
    let (a, b) = (&run.run(0).avg.stats, &run.run(1).avg.stats);
    let forward = Quantity::for_wind_angle(run.params().wind.angle_deg) == Quantity::Forward;
    let fwd = |i: usize| run.run(i).avg.towing.as_ref().map(|t| t.forward.mean_n);
    let avg = match (a, b) {
        (Some(a), Some(b)) if forward => match (fwd(0), fwd(1)) {
            (Some(d), Some(u)) => Common::StatusBothForward.fill(&[
                ("down", &format!("{} kN", num(d / 1e3, 3))),
                ("up", &format!("{} kN", num(u / 1e3, 3))),
                ("n", &a.cycles.min(b.cycles)),
            ]),
            _ => Common::StatusNotYet.fill(&[("t", &num(run.discard_s(), 0))]),
        },
        (Some(a), Some(b)) => {
            let (d, u) = (a.mean_n / 1e3, b.mean_n / 1e3);
            Common::StatusBothAveraged.fill(&[
                ("down", &format!("{} kN", num(d, 3))),
                ("up", &format!("{} kN", num(u, 3))),
                ("n", &a.cycles.min(b.cycles)),
            ])
        }
        _ => Common::StatusNotYet.fill(&[("t", &num(run.discard_s(), 0))]),
    };
    let msg = if running {
        Common::StatusBoth
    } else {
        Common::StatusBothPaused
    };
    msg.fill(&[
        ("model", &model.t()),
        ("t", &num(run.output().time_s, 1)),
        ("avg", &avg),
    ])
}
