//! The Reproduce tab's Validation section: the core's two checks against outside evidence
//! ([`crate::sim::validation`]), run in the user's own browser — ACADO's power-kite orbit
//! replayed (drawn on the sphere, its worst deviations against their tolerances) and the
//! centred down-loop's pinned fingerprint — each with its verdict and numbers.
//!
//! They are one background [`Job`] of two items, so they run on the worker pool like the
//! study (the workers' build, opt-level 3), or on the page when there is no worker
//! (`?worker=0`: the page's build, opt-level z): the replay is a [`Task::AcadoReplay`]; the
//! fingerprint is a plain run of [`fingerprint_params`], its check read off the run's report
//! ([`fingerprint_check_of`]). Both builds must give the same bits. `#view=reproduce&validate`
//! starts them when the link is opened.

use super::orbit;
use crate::app::engine::job::Job;
use crate::app::i18n::validation::{sci, stopped_text, Va};
use crate::app::i18n::{count, num};
use crate::app::widgets::sphere::Camera;
use crate::app::widgets::theme;

use crate::sim::protocol::{BatchItem, Task};
use crate::sim::study::Fingerprint;
use crate::sim::validation::{
    fingerprint_check_of, fingerprint_params, AcadoReport, FingerprintCheck, OrbitState,
};
use crate::sim::Params;
use egui::{RichText, Ui};

use serde::Serialize;
use serde_json::Value;

/// The link entry that runs the checks on open (`#view=reproduce&validate`).
pub const LINK_KEY: &str = "validate";

/// The job's items, by index.
const REPLAY: usize = 0;
const FINGERPRINT: usize = 1;

/// The section's state and the camera of its orbit view.
pub struct Validation {
    pub state: Checks,
    camera: Camera,
    /// A link asked for the checks: they start when it is opened.
    linked: bool,
}

impl Default for Validation {
    fn default() -> Self {
        Self {
            state: Checks::Idle,
            camera: Camera {
                yaw_deg: -25.0,
                pitch_deg: 8.0,
                zoom: 1.0,
            },
            linked: false,
        }
    }
}

/// Where the checks are.
pub enum Checks {
    Idle,
    Running(Box<Running>),
    Done(Box<Done>),
    /// An item came back without a result (its worker failed): why.
    Failed(String),
}

/// The replay, once run, and its wall time.
pub struct Replay {
    pub report: AcadoReport,
    pub wall_ms: f64,
}

/// The checks under way: their job, and the replay once it came back (it is quick).
pub struct Running {
    job: Job,
    replay: Option<Replay>,
    /// The most workers seen on the job (a finished job has left the pool).
    workers: usize,
}

impl Running {
    /// The fingerprint's progress in [0, 1].
    fn fingerprint_progress(&self) -> f64 {
        self.job
            .fractions()
            .get(FINGERPRINT)
            .copied()
            .unwrap_or(0.0)
    }
}

/// Both checks' outcomes.
pub struct Done {
    pub replay: Replay,
    pub fingerprint: FingerprintCheck,
    /// The fingerprint's wall time from the job's start to its result, s.
    pub fingerprint_wall_s: f64,
    /// Of which its run's own time (in its worker, or on the page), s.
    pub fingerprint_compute_s: f64,
    /// Workers the job ran on (0: on the page).
    pub workers: usize,
}

impl Validation {
    /// Start (or restart) both checks.
    /// Its Run (or Run again) button while no check runs, as both layers offer it.
    pub fn control(&self) -> Option<crate::app::control::Control> {
        if matches!(self.state, Checks::Running(_)) {
            return None;
        }
        let label = if matches!(self.state, Checks::Done(_)) {
            Va::RunAgain
        } else {
            Va::Run
        };
        let tip = Va::RunTip.fill(&[("steps", &count(fingerprint_steps()))]);
        let a = crate::app::tab::Action::press(super::KEY, "checks");
        Some(crate::app::control::Control::button(
            "reproduce-checks",
            label.t().into(),
            tip,
            a,
        ))
    }

    pub fn start(&mut self) {
        let replay = BatchItem {
            task: Task::AcadoReplay,
            ..BatchItem::fly(Params::default(), None)
        };
        let fingerprint = BatchItem::fly(fingerprint_params(), None);
        self.state = Checks::Running(Box::new(Running {
            job: Job::start(vec![replay, fingerprint]),
            replay: None,
            workers: 0,
        }));
    }

    /// Take the `validate` entry out of a link's rest: (warnings, whether it asks for the
    /// checks).
    pub fn take_link(&mut self, rest: &mut String) -> (Vec<String>, bool) {
        let (left, asked) = split_validate(rest);
        *rest = left;
        let (warnings, named) = match asked {
            None => (Vec::new(), false),
            Some(Ok(())) => (Vec::new(), true),
            Some(Err(v)) => (vec![Va::BadLink.fill(&[("value", &v)])], false),
        };
        self.linked = named;
        (warnings, named)
    }

    /// A link was opened: start the checks if it asked for them.
    pub fn link_opened(&mut self) {
        if std::mem::take(&mut self.linked) {
            self.start();
        }
    }

    /// True while the checks run.
    pub fn running(&self) -> bool {
        matches!(self.state, Checks::Running(_))
    }

    /// True while they run on workers.
    pub fn in_workers(&self) -> bool {
        matches!(&self.state, Checks::Running(r) if r.job.workers() > 0)
    }

    /// Progress of the running checks in [0, 1] (None unless they run): the fingerprint's
    /// steps (the replay is a few milliseconds of them).
    pub fn progress(&self) -> Option<f64> {
        match &self.state {
            Checks::Running(r) => Some(r.fingerprint_progress()),
            _ => None,
        }
    }

    /// Collect what the workers finished, or step the checks on this thread for up to about
    /// `budget_ms`.
    pub fn advance(&mut self, budget_ms: f64) {
        let Checks::Running(r) = &mut self.state else {
            return;
        };
        let deadline =
            web_time::Instant::now() + std::time::Duration::from_secs_f64(budget_ms.max(0.0) / 1e3);
        r.workers = r.workers.max(r.job.workers());
        r.job.advance(deadline);
        for i in r.job.take_arrived() {
            let Some(Ok(res)) = r.job.outcome(i) else {
                let why = match r.job.outcome(i) {
                    Some(Err(e)) => e.clone(),
                    _ => String::new(),
                };
                self.state = Checks::Failed(why);
                return;
            };
            if i == REPLAY {
                let report = res.replay.as_deref().cloned();
                let Some(report) = report else {
                    self.state = Checks::Failed("no replay in the result".into());
                    return;
                };
                r.replay = Some(Replay {
                    report,
                    wall_ms: res.report.wall_time_s * 1e3,
                });
            }
        }
        if r.job.is_running() {
            return;
        }
        let Checks::Running(mut r) = std::mem::replace(&mut self.state, Checks::Idle) else {
            unreachable!("matched above");
        };
        let replay = r.replay.take();
        let (Some(Ok(res)), Some(replay)) = (r.job.outcome(FINGERPRINT), replay) else {
            self.state = Checks::Failed("the job ended without both results".into());
            return;
        };
        let report = res.report.clone();
        self.state = Checks::Done(Box::new(Done {
            replay,
            fingerprint: fingerprint_check_of(&report),
            fingerprint_wall_s: r.job.elapsed_s(),
            fingerprint_compute_s: report.wall_time_s,
            workers: r.workers,
        }));
    }

    /// The section's part of the status element (`validation`).
    pub fn status(&self) -> Value {
        serde_json::to_value(self.status_of()).expect("the validation status serialises")
    }

    fn status_of(&self) -> ValidationStatus<'_> {
        let (state, progress, replay, done) = match &self.state {
            Checks::Idle => ("idle", None, None, None),
            Checks::Failed(_) => ("failed", None, None, None),
            Checks::Running(r) => (
                "running",
                Some(r.fingerprint_progress()),
                r.replay.as_ref(),
                None,
            ),
            Checks::Done(d) => ("done", Some(1.0), Some(&d.replay), Some(d.as_ref())),
        };
        ValidationStatus {
            state,
            error: match &self.state {
                Checks::Failed(why) => Some(why),
                _ => None,
            },
            progress,
            passed: done.map(|d| d.replay.report.passed && d.fingerprint.passed),
            acado: replay.map(AcadoStatus::of),
            fingerprint: done.map(|d| FingerprintStatus {
                passed: d.fingerprint.passed,
                expected: d.fingerprint.expected,
                computed: d.fingerprint.computed,
                mean_n: d.fingerprint.mean_n,
                steps: d.fingerprint.steps,
                wall_s: d.fingerprint_wall_s,
                compute_s: d.fingerprint_compute_s,
                workers: d.workers,
            }),
        }
    }

    /// Draw the section: title, intro, the run button or the progress, then each check.
    pub fn ui(&mut self, ui: &mut Ui) {
        ui.strong(
            RichText::new(Va::Title.t())
                .size(ui.text_style_height(&egui::TextStyle::Heading) * 0.85),
        );
        ui.label(Va::Intro.t());
        if let Checks::Done(d) = &self.state {
            // The outcome in one plain sentence before the numbers.
            let (says, colour) = if d.replay.report.passed && d.fingerprint.passed {
                (Va::AllPassed, theme::ink(theme::GOOD))
            } else {
                (Va::SomeFailed, theme::ink(theme::BAD))
            };
            ui.label(RichText::new(says.t()).strong().color(colour));
        }
        ui.add_space(4.0);
        let total = fingerprint_steps();
        let mut start = false;
        if let Checks::Running(r) = &self.state {
            ui.add(
                egui::ProgressBar::new(r.fingerprint_progress() as f32)
                    .show_percentage()
                    .desired_width(ui.available_width().min(500.0)),
            );
            let done = (r.fingerprint_progress() * total as f64).round() as u64;
            ui.label(Va::Fingerprinting.fill(&[("done", &count(done)), ("n", &count(total))]));
        } else {
            if let Some(c) = self.control() {
                start = c.widget(ui).on_hover_text(&c.help).clicked();
            }
        }
        if start {
            self.start();
        }
        if let Checks::Failed(why) = &self.state {
            ui.colored_label(theme::BAD, Va::JobFailed.fill(&[("why", why)]));
        }
        let replay = match &self.state {
            Checks::Running(r) => r.replay.as_ref(),
            Checks::Done(d) => Some(&d.replay),
            Checks::Idle | Checks::Failed(_) => None,
        };
        if let Some(rep) = replay {
            ui.add_space(6.0);
            acado_ui(ui, &mut self.camera, rep);
        }
        if let Checks::Done(d) = &self.state {
            ui.add_space(6.0);
            fingerprint_ui(ui, d);
        }
    }
}

/// Steps of the whole fingerprint run (the paper's duration at its step).
fn fingerprint_steps() -> u64 {
    let p = fingerprint_params().sim;
    (p.duration_s / p.dt_s).round() as u64
}

/// Take `validate` (alone, or `validate=1`) out of a hash: the rest, and None if absent,
/// Some(Ok) if it asks for the checks, Some(Err(value as written)) if malformed.
pub fn split_validate(hash: &str) -> (String, Option<Result<(), String>>) {
    let text = hash.trim();
    let text = text.strip_prefix('#').unwrap_or(text);
    let mut asked = None;
    let rest: Vec<&str> = text
        .split('&')
        .filter(|pair| {
            let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
            if k.trim() != LINK_KEY {
                return true;
            }
            let ok = pair.trim() == LINK_KEY || matches!(v.trim(), "1" | "true");
            asked = Some(if ok {
                Ok(())
            } else {
                Err(v.trim().to_string())
            });
            false
        })
        .collect();
    (format!("#{}", rest.join("&")), asked)
}

/// A check's verdict line, in green or red.
fn verdict(ui: &mut Ui, what: &str, passed: bool) {
    let (word, colour) = if passed {
        (Va::Passed, theme::ink(theme::GOOD))
    } else {
        (Va::Failed, theme::ink(theme::BAD))
    };
    let text = Va::Verdict.fill(&[("what", &what), ("verdict", &word.t())]);
    ui.label(RichText::new(text).strong().color(colour));
}

fn acado_ui(ui: &mut Ui, cam: &mut Camera, rep: &Replay) {
    let r = &rep.report;
    verdict(ui, Va::AcadoName.t(), r.passed);
    ui.label(Va::AcadoWhat.fill(&[
        ("steps", &count(r.steps)),
        ("dt", &num(r.dt_s, 2)),
        ("ms", &num(rep.wall_ms, 1)),
    ]));
    if let Some(s) = &r.stopped {
        ui.colored_label(theme::ink(theme::BAD), stopped_text(s));
    }
    let wide = ui.available_width() >= 900.0;
    let table = |ui: &mut Ui| {
        deviations(ui, r);
        ui.add_space(4.0);
        ui.label(Va::Power.fill(&[
            ("mw", &num(r.mean_power_nodes_w / 1e6, 3)),
            ("kn", &num(r.peak_tension_n / 1e3, 1)),
        ]));
        ui.label(
            RichText::new(Va::Hash.fill(&[("hash", &r.state_hash)]))
                .small()
                .weak(),
        );
    };
    if wide {
        ui.horizontal_top(|ui| {
            ui.vertical(|ui| {
                ui.set_width(ui.available_width() * 0.45);
                table(ui);
            });
            ui.vertical(|ui| orbit::orbit_view(ui, cam, r));
        });
    } else {
        table(ui);
        ui.add_space(4.0);
        orbit::orbit_view(ui, cam, r);
    }
}

/// The worst deviation of each compared quantity, against its tolerance where it has one.
fn deviations(ui: &mut Ui, r: &AcadoReport) {
    let d = &r.max_abs_dev;
    let angle = Va::AtMost.fill(&[("tol", &format!("{} rad", sci(r.angle_tol_rad, 0)))]);
    let length = Va::AtMost.fill(&[("tol", &format!("{} m", sci(r.r_tol_m, 0)))]);
    let rows: [(Va, f64, &str, Option<&str>); 8] = [
        (Va::Line, d.r_m, "m", Some(length.as_str())),
        (Va::Azimuth, d.phi_rad, "rad", Some(angle.as_str())),
        (Va::Colatitude, d.theta_rad, "rad", Some(angle.as_str())),
        (Va::LineRate, d.r_dot_m_s, "m/s", None),
        (Va::AzimuthRate, d.phi_dot_rad_s, "rad/s", None),
        (Va::ColatitudeRate, d.theta_dot_rad_s, "rad/s", None),
        (Va::Roll, d.psi_rad, "rad", None),
        (Va::Lift, d.cl, "", None),
    ];
    egui::Grid::new("acado_deviations")
        .striped(true)
        .spacing([14.0, 3.0])
        .show(ui, |ui| {
            for h in [Va::ColQuantity, Va::ColWorst, Va::ColTolerance] {
                ui.strong(h.t());
            }
            ui.end_row();
            for (what, x, unit, tol) in rows {
                ui.label(what.t());
                ui.label(format!("{} {unit}", sci(x, 2)).trim_end().to_string());
                ui.label(tol.unwrap_or(Va::NoTolerance.t()));
                ui.end_row();
            }
        });
}

fn fingerprint_ui(ui: &mut Ui, d: &Done) {
    let f = &d.fingerprint;
    verdict(ui, Va::FingerprintName.t(), f.passed);
    let sim = crate::sim::Params::default().sim;
    ui.label(Va::FingerprintWhat.fill(&[
        ("s", &num(sim.duration_s, 0)),
        ("dt", &num(sim.dt_s * 1e3, 0)),
        ("steps", &count(f.steps)),
    ]));
    let hex = |x: u64| format!("{x:016x}");
    let mean = f.mean_n.map_or(Va::NoLoop.t().to_string(), |m| num(m, 12));
    ui.monospace(Va::Computed.fill(&[
        ("mean", &mean),
        ("bits", &hex(f.computed.mean_bits)),
        ("curve", &hex(f.computed.curve_hash)),
    ]));
    ui.monospace(Va::Expected.fill(&[
        ("bits", &hex(f.expected.mean_bits)),
        ("curve", &hex(f.expected.curve_hash)),
    ]));
    let (says, colour) = if f.passed {
        (Va::Same, theme::ink(theme::GOOD))
    } else {
        (Va::Different, theme::ink(theme::BAD))
    };
    ui.colored_label(colour, says.t());
    let place = if d.workers > 0 {
        Va::OnWorkers
    } else {
        Va::OnPage
    };
    ui.weak(Va::TookS.fill(&[
        ("s", &num(d.fingerprint_wall_s, 1)),
        ("compute", &num(d.fingerprint_compute_s, 1)),
        ("place", &place.t()),
    ]));
}

/// The section in the status element (`validation`).
#[derive(Serialize)]
struct ValidationStatus<'a> {
    /// "idle", "running", "done" or "failed".
    state: &'static str,
    /// Why the checks could not run ("failed").
    error: Option<&'a String>,
    /// The fingerprint's steps in [0, 1] (1 when done; null when idle).
    progress: Option<f64>,
    /// Both checks passed (null until both are done).
    passed: Option<bool>,
    /// The replay, once run (its first slice).
    acado: Option<AcadoStatus<'a>>,
    /// The fingerprint, once done.
    fingerprint: Option<FingerprintStatus>,
}

/// The replay in the status: [`AcadoReport`] without its per-node rows and path, and its
/// wall time in this browser.
#[derive(Serialize)]
struct AcadoStatus<'a> {
    passed: bool,
    max_abs_dev: &'a OrbitState,
    angle_tol_rad: f64,
    r_tol_m: f64,
    mean_power_nodes_w: f64,
    mean_power_w: f64,
    peak_tension_n: f64,
    dt_s: f64,
    steps: u64,
    nodes: usize,
    stopped: Option<crate::sim::schedule::Stopped>,
    state_hash: &'a str,
    /// Wall time of the replay here, ms.
    wall_ms: f64,
}

impl<'a> AcadoStatus<'a> {
    fn of(rep: &'a Replay) -> Self {
        let r = &rep.report;
        Self {
            passed: r.passed,
            max_abs_dev: &r.max_abs_dev,
            angle_tol_rad: r.angle_tol_rad,
            r_tol_m: r.r_tol_m,
            mean_power_nodes_w: r.mean_power_nodes_w,
            mean_power_w: r.mean_power_w,
            peak_tension_n: r.peak_tension_n,
            dt_s: r.dt_s,
            steps: r.steps,
            nodes: r.nodes.len(),
            stopped: r.stopped,
            state_hash: &r.state_hash,
            wall_ms: rep.wall_ms,
        }
    }
}

/// The fingerprint in the status.
#[derive(Serialize)]
struct FingerprintStatus {
    passed: bool,
    expected: Fingerprint,
    computed: Fingerprint,
    mean_n: Option<f64>,
    steps: u64,
    /// From the job's start to its result, s.
    wall_s: f64,
    /// Of which the run itself, s.
    compute_s: f64,
    /// Workers the checks ran on (0: on the page).
    workers: usize,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_validate_entry_is_taken_out_of_a_link() {
        assert_eq!(
            split_validate("#validate&path.direction=up"),
            ("#path.direction=up".into(), Some(Ok(())))
        );
        assert_eq!(split_validate("a=1&validate=1").1, Some(Ok(())));
        assert_eq!(split_validate("#a=1").1, None);
        assert_eq!(split_validate("#validated=1").1, None);
        let (rest, asked) = split_validate("#validate=no&a=1");
        assert_eq!((rest.as_str(), asked), ("#a=1", Some(Err("no".into()))));
    }

    #[test]
    fn a_link_with_validate_starts_the_checks_once_opened() {
        let mut v = Validation::default();
        let mut rest = "#validate&sim.dt_s=0.001".to_string();
        assert_eq!(v.take_link(&mut rest), (Vec::new(), true));
        assert_eq!(rest, "#sim.dt_s=0.001");
        assert!(!v.running());
        v.link_opened();
        assert!(v.running());
        let mut bad = "#validate=maybe".to_string();
        let (w, named) = Validation::default().take_link(&mut bad);
        assert!(!named && w.len() == 1 && w[0].contains("maybe"), "{w:?}");
    }

    #[test]
    fn the_replay_comes_back_first_and_the_status_says_so() {
        let mut v = Validation::default();
        assert_eq!(v.status()["state"], "idle");
        v.start();
        v.advance(1.0);
        v.advance(1.0);
        let s = v.status();
        assert_eq!(s["state"], "running");
        assert_eq!(s["acado"]["passed"], true, "{s}");
        assert_eq!(s["acado"]["nodes"], 19);
        assert!(s["acado"]["max_abs_dev"]["phi_rad"].as_f64().unwrap() < 1e-5);
        assert!(s["fingerprint"].is_null());
        let p = s["progress"].as_f64().unwrap();
        assert!(p > 0.0 && p < 1.0, "{p}");
    }
}
