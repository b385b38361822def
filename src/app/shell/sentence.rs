//! The status sentence: what the simulation is doing now in one sentence of the page's
//! language, for the status bar, the text layer's summary and the page's status element.

use crate::app::engine::live::LiveRun;
use crate::app::i18n::common::Common;
use crate::app::i18n::{kn, num};

/// The status sentence in the page's language, e.g. "Flying down-loops (the paper's model)
/// at t = 35.5 s; traction 1.57 kN; mean 1.71 kN over 2 loops".
pub fn sentence(run: &LiveRun, running: bool) -> String {
    let p = run.params();
    let o = run.output();
    if let Some(c) = run.crashed() {
        let reason = crate::app::i18n::crash::reason_text(c);
        return Common::StatusCrashed.fill(&[("t", &num(c.time_s, 1)), ("reason", &reason)]);
    }
    let dir = Common::direction(p.path.direction);
    let model = Common::model(p.model);
    if run.len() >= 2 && run.sim_of(1).params().path.direction != p.path.direction {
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
fn both_sentence(run: &LiveRun, running: bool, model: Common) -> String {
    let (a, b) = (&run.run(0).avg.stats, &run.run(1).avg.stats);
    let avg = match (a, b) {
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
