//! The Flight tab's lesson on flying by hand ("why does the autopilot pull more than
//! you?"): the answer sets the class's own loop average by hand against the autopilot's at
//! the same settings, worked out by the model when the step opens
//! ([`crate::sim::challenge::autopilot_mean_n`]).

use crate::app::engine::live::LiveRun;
use crate::app::i18n::learn::L;
use crate::app::i18n::{kn, num};
use crate::sim::Params;

/// The part the lesson points at: the view the hand steers.
pub const HAND: &str = "hand";

/// The autopilot's phase-averaged mean traction at the settings it was worked out for.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Reference {
    pub params: Params,
    /// None: the autopilot does not fly those settings.
    pub mean_n: Option<f64>,
}

impl Reference {
    /// The autopilot's mean at `params`.
    pub fn of(params: &Params) -> Self {
        Self {
            params: params.clone(),
            mean_n: crate::sim::challenge::autopilot_mean_n(params),
        }
    }
}

/// The answer from the hand's run `run` (its main run flown by hand), None before a whole
/// loop by hand; `hand` says whether "Fly it yourself" is on.
pub fn answer(run: &LiveRun, hand: bool, reference: Option<&Reference>) -> Option<String> {
    if !hand {
        return Some(L::A12Off.t().into());
    }
    let stats = run.run(0).avg.stats.as_ref()?;
    let reference =
        reference.filter(|r| crate::sim::live::live_params(&r.params) == *run.params())?;
    let auto = reference.mean_n?;
    let pct = (auto / stats.mean_n - 1.0) * 100.0;
    let more = if pct >= 0.0 { L::A12More } else { L::A12Less };
    Some(L::A12.fill(&[
        ("n", &stats.cycles),
        ("you", &kn(stats.mean_n)),
        ("auto", &kn(auto)),
        ("pct", &num(pct.abs(), 0)),
        ("more", &more.t()),
        ("swing", &num(stats.amplitude_pct, 0)),
    ]))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The answer sets the run's own loop average beside the autopilot's at the same
    /// settings (here the run is flown by the autopilot too, so the two agree: a scripted
    /// hand does not trace the figure closely enough for the averager to count its loops).
    #[test]
    fn the_answer_quotes_the_run_s_loops_and_the_autopilot_s_mean() {
        let p = Params::default();
        let mut run = LiveRun::new(&p).unwrap();
        run.advance(50_000, || false);
        let reference = Reference::of(&p);
        let auto = reference.mean_n.expect("the autopilot flies the defaults");
        assert_eq!(
            answer(&run, false, Some(&reference)),
            Some(L::A12Off.t().into())
        );
        let text = answer(&run, true, Some(&reference)).expect("loops flown");
        let stats = run.run(0).avg.stats.clone().unwrap();
        assert!(
            text.contains(&kn(stats.mean_n)) && text.contains(&kn(auto)),
            "{text}"
        );
        // Other settings than the reference's: no comparison.
        let mut q = p.clone();
        q.wind.speed_ref_m_s = 9.0;
        assert_eq!(answer(&run, true, Some(&Reference::of(&q))), None);
        assert_eq!(
            answer(&LiveRun::new(&p).unwrap(), true, Some(&reference)),
            None
        );
    }
}
