//! Speed mode as a background job: the core's root-find ([`SpeedSearch`]) names the ship
//! speed of its next run, the run goes out as a one-item [`Job`] (a worker where there is
//! one, else stepped on the page), and its pull comes back to the search. The runs are the
//! ones `kiteloop ship --mode speed` flies for the same parameters, so the answer is the
//! CLI's.

use crate::app::engine::job::{Job, JobState};
use crate::sim::protocol::BatchItem;
use crate::sim::ship::{standing_of, SpeedReport, SpeedSearch};
use crate::sim::Params;
use web_time::Instant;

/// Runs a search usually needs (the bracket's two and about four secant steps): the
/// progress bar's scale until the search says more.
const USUAL_RUNS: usize = 6;

/// Speed mode's search in progress.
pub struct SpeedJob {
    /// The parameters it searches for.
    pub params: Params,
    search: Option<SpeedSearch>,
    /// The run in flight: its ship speed and its job.
    current: Option<(f64, Job)>,
    started: Instant,
    wall_s: Option<f64>,
    state: JobState,
    /// Why the search has no answer (a run that did not fly, a bracket without a root).
    pub error: Option<String>,
}

impl SpeedJob {
    /// Start the search for `p` (its default bracket).
    pub fn new(p: &Params) -> Self {
        let mut job = Self {
            params: p.clone(),
            search: None,
            current: None,
            started: Instant::now(),
            wall_s: None,
            state: JobState::Running,
            error: None,
        };
        match SpeedSearch::new(p, None) {
            Ok(s) => {
                job.search = Some(s);
                job.launch();
            }
            Err(e) => job.fail(e.to_string()),
        }
        job
    }

    /// Send the search's next run, or end the job when it has its answer.
    fn launch(&mut self) {
        let Some(v) = self.search.as_mut().and_then(SpeedSearch::next_speed) else {
            self.end(JobState::Done);
            return;
        };
        let mut q = self.params.clone();
        q.ship.speed_m_s = v;
        self.current = Some((v, Job::start(vec![BatchItem::fly(q, None)])));
    }

    fn end(&mut self, state: JobState) {
        self.state = state;
        self.current = None;
        self.wall_s
            .get_or_insert(self.started.elapsed().as_secs_f64());
    }

    fn fail(&mut self, why: String) {
        self.error = Some(why);
        self.end(JobState::Done);
    }

    /// Collect the run in flight (stepping it until `deadline` on the page) and send the next.
    pub fn advance(&mut self, deadline: Instant) {
        while self.state == JobState::Running {
            let Some((v, job)) = &mut self.current else {
                return;
            };
            job.advance(deadline);
            let v = *v;
            let got = match job.outcome(0) {
                None => return,
                Some(Ok(r)) => {
                    let rep = &r.report;
                    Ok((rep.towing.forward_mean_n, standing_of(rep), rep.cycles))
                }
                Some(Err(why)) => Err(why.clone()),
            };
            let fed = got.and_then(|run| {
                let s = self.search.as_mut().expect("a running search");
                s.feed(v, run).map_err(|e| e.to_string())
            });
            match fed {
                Ok(()) => self.launch(),
                Err(why) => self.fail(why),
            }
            if Instant::now() >= deadline {
                return;
            }
        }
    }

    pub fn cancel(&mut self) {
        if self.state == JobState::Running {
            self.end(JobState::Cancelled);
        }
    }

    pub fn phase(&self) -> JobState {
        self.state
    }

    /// Runs ended so far.
    pub fn runs(&self) -> usize {
        self.search.as_ref().map_or(0, |s| s.iterates().len())
    }

    /// The ship speed of the run in flight, m/s.
    pub fn current_speed(&self) -> Option<f64> {
        self.current.as_ref().map(|(v, _)| *v)
    }

    /// In [0, 1]: the runs ended and the one in flight over the runs a search usually
    /// needs (or more, once it needs more).
    pub fn progress(&self) -> f64 {
        if self.state != JobState::Running {
            return 1.0;
        }
        let n = self.runs();
        let frac = self.current.as_ref().map_or(0.0, |(_, j)| j.progress());
        ((n as f64 + frac) / USUAL_RUNS.max(n + 1) as f64).min(0.99)
    }

    pub fn elapsed_s(&self) -> f64 {
        self.wall_s
            .unwrap_or_else(|| self.started.elapsed().as_secs_f64())
    }

    /// Workers its run goes to (0: on the page).
    pub fn workers(&self) -> usize {
        self.current.as_ref().map_or(0, |(_, j)| j.workers())
    }

    /// The answer, once found.
    pub fn report(&self) -> Option<SpeedReport> {
        self.search.as_ref()?.report()
    }

    /// The speed without the kite, m/s.
    pub fn speed_without_kite_m_s(&self) -> Option<f64> {
        self.search.as_ref().map(|s| s.speed_without_kite_m_s())
    }

    /// True when it searched for `p` (the ship's speed does not count: the search varies it).
    pub fn fits(&self, p: &Params) -> bool {
        let mut a = p.clone();
        a.ship.speed_m_s = self.params.ship.speed_m_s;
        a == self.params
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::ship::speed_mode;

    #[test]
    fn the_page_search_finds_the_clis_speed() {
        let mut p = Params::default();
        // The paper's kite loses its wind above 7 m/s of ship speed in its own 8 m/s.
        p.wind.speed_ref_m_s = 14.0;
        p.sim.duration_s = 120.0;
        p.sim.discard_s = 40.0;
        let mut job = SpeedJob::new(&p);
        for _ in 0..100_000 {
            if job.phase() != JobState::Running {
                break;
            }
            job.advance(Instant::now() + std::time::Duration::from_millis(20));
        }
        assert_eq!(job.phase(), JobState::Done, "{:?}", job.error);
        let want = speed_mode(&p, None).expect("the CLI's search");
        let got = job.report().expect("an answer");
        assert_eq!(got, want);
        assert!(got.speed_with_kite_m_s > got.speed_without_kite_m_s);
        assert_eq!(job.progress(), 1.0);
    }
}
