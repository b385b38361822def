//! A job on the page's thread (how it runs natively): progress, results, cancel, failures.

use super::*;
use crate::sim::batch::run_batch_item;
use crate::sim::protocol::PathKeep;
use crate::sim::Params;
use std::time::Duration;

fn run_of(duration_s: f64, width_deg: f64) -> Params {
    let mut p = Params::default();
    p.sim.duration_s = duration_s;
    p.sim.discard_s = duration_s / 3.0;
    p.path.width_deg = width_deg;
    p
}

fn item(params: Params, path: Option<PathKeep>) -> BatchItem {
    BatchItem::fly(params, path)
}

fn soon() -> Instant {
    Instant::now() + Duration::from_millis(2)
}

/// Advance until the job ends, returning the progress seen after each call.
fn run_out(job: &mut Job) -> Vec<f64> {
    let mut seen = vec![job.progress()];
    for _ in 0..100_000 {
        if !job.is_running() {
            return seen;
        }
        job.advance(soon());
        seen.push(job.progress());
    }
    panic!("the job did not end");
}

#[test]
fn progress_goes_from_0_to_1_and_results_are_the_core_s_runs() {
    let keep = PathKeep {
        keep_s: 2.0,
        every_s: 0.25,
    };
    let items = vec![
        item(run_of(12.0, 40.0), None),
        item(run_of(9.0, 30.0), Some(keep)),
        item(run_of(10.0, 55.0), None),
    ];
    let mut job = Job::start(items.clone());
    assert_eq!(
        (job.len(), job.workers(), job.state()),
        (3, 0, JobState::Running)
    );
    let seen = run_out(&mut job);
    assert_eq!(seen[0], 0.0);
    assert_eq!(*seen.last().unwrap(), 1.0);
    assert!(seen.len() > 3, "stepped over several calls: {seen:?}");
    assert!(
        seen.windows(2).all(|w| w[1] >= w[0]),
        "progress never goes back: {seen:?}"
    );
    assert_eq!(job.state(), JobState::Done);
    assert_eq!(job.finished(), 3);
    let mut arrived = job.take_arrived();
    arrived.sort_unstable();
    assert_eq!(arrived, vec![0, 1, 2]);
    for (i, it) in items.iter().enumerate() {
        let mut want = run_batch_item(
            &BatchItem {
                index: i,
                ..it.clone()
            },
            |_| {},
        )
        .unwrap();
        let mut got = job.outcome(i).unwrap().clone().unwrap();
        assert!(got.report.wall_time_s > 0.0, "the page times each run");
        (got.report.wall_time_s, want.report.wall_time_s) = (0.0, 0.0);
        assert_eq!(got, want, "item {i}");
        assert_eq!(got.path.len(), if it.path.is_some() { 8 } else { 0 });
    }
    let wall = job.elapsed_s();
    std::thread::sleep(Duration::from_millis(5));
    assert_eq!(job.elapsed_s(), wall, "the clock stops at the end");
}

#[test]
fn cancel_stops_it_and_keeps_what_arrived() {
    let items = vec![
        item(run_of(3.0, 40.0), None),
        item(run_of(400.0, 40.0), None),
    ];
    let mut job = Job::start(items);
    while job.finished() == 0 {
        job.advance(soon());
    }
    job.advance(soon());
    let p = job.progress();
    assert!(p > 0.5 && p < 1.0, "the long run has started: {p}");
    job.cancel();
    assert_eq!(job.state(), JobState::Cancelled);
    let wall = job.elapsed_s();
    for _ in 0..5 {
        job.advance(soon());
    }
    assert_eq!(job.finished(), 1);
    assert!(job.outcome(0).is_some_and(Result::is_ok));
    assert!(job.outcome(1).is_none());
    assert_eq!(job.elapsed_s(), wall);
    assert!(job.in_progress().is_empty(), "nothing runs after a cancel");
}

#[test]
fn a_failing_item_is_reported_with_its_reason_and_the_others_run() {
    let mut bad = run_of(5.0, 40.0);
    bad.sim.dt_s = 0.0;
    let items = vec![
        item(run_of(5.0, 40.0), None),
        item(bad, None),
        item(run_of(5.0, 50.0), None),
    ];
    let mut job = Job::on_page(items);
    run_out(&mut job);
    assert_eq!(job.state(), JobState::Done);
    let why = job.outcome(1).unwrap().as_ref().unwrap_err();
    assert!(why.contains("sim.dt_s"), "the reason names the key: {why}");
    assert!(job.outcome(0).unwrap().is_ok() && job.outcome(2).unwrap().is_ok());
    let indices: Vec<usize> = job
        .outcomes()
        .iter()
        .flatten()
        .flatten()
        .map(|r| r.index)
        .collect();
    assert_eq!(indices, vec![0, 2], "items are numbered by their place");
}

#[test]
fn an_empty_job_is_done_at_once() {
    let job = Job::start(Vec::new());
    assert_eq!((job.state(), job.progress()), (JobState::Done, 1.0));
}
