//! The Compare tab's results: the verdict (of the two directions, or of A and B) with the
//! quantity it compares, the overlaid phase-averaged curves of that quantity, and each
//! run's Table-4 numbers.

use super::pair::{self, Pair};
use super::role::{RunRole, KEY};
use crate::app::control::Control;
use crate::app::engine::live::{LiveRun, RunBuffers};
use crate::app::i18n::controls::Ctl;
use crate::app::i18n::crash::reason_text;
use crate::app::i18n::flight::Fl;
use crate::app::i18n::num;
use crate::app::i18n::verdict::{key_message, verdict_text};
use crate::app::tab::{Action, Shared};
use crate::app::widgets::plots::{phase_plot_with, zoom_toggle, PhaseCurve, PhaseOpts};
use crate::app::widgets::sketch;
use crate::app::widgets::summary::{live_phase, live_turns};
use crate::app::widgets::theme;
use crate::sim::compare::{self, Quantity, Verdict};
use crate::sim::towing::TowingReport;
use crate::sim::Direction;
use egui::{Color32, RichText, Ui};

/// Each run's label: its direction (and model), or A and B and what each changes.
pub(super) fn run_labels(run: &LiveRun, pair: Option<&Pair>) -> Vec<String> {
    let main_model = run.params().model;
    (0..run.len())
        .map(|i| match pair {
            Some(pair) => pair.label(i),
            None => RunRole::of(run.sim_of(i).params()).label(main_model),
        })
        .collect()
}

/// Run `i`'s colour: its role's, or A's and B's (the two directions' colours).
pub(super) fn run_colour(run: &LiveRun, i: usize, pair: bool) -> Color32 {
    if pair {
        let d = if i == 0 {
            Direction::Down
        } else {
            Direction::Up
        };
        theme::run_colour(d, run.params().model)
    } else {
        RunRole::of(run.sim_of(i).params()).colour()
    }
}

/// The verdict of the live compare run (runs 0 and 1: down and up, or A and B): on the
/// traction when both fly full downwind, else on the forward pull at the ship, each run's
/// statistics built as `kiteloop compare` builds them from its report (so the two
/// verdicts agree).
pub fn live_verdict(run: &LiveRun) -> Verdict {
    let both = [
        run.sim_of(0).params().clone(),
        run.sim_of(1).params().clone(),
    ];
    let quantity = Pair::quantity(&both);
    let stats = |i: usize| {
        let avg = &run.run(i).avg;
        let s = avg.stats.as_ref()?;
        Some(match quantity {
            Quantity::Traction => s.clone(),
            Quantity::Forward => {
                let p = run.sim_of(i).params();
                TowingReport::new(p, Some(avg.towing.as_ref()?), s.mean_n).forward_stats(s)
            }
        })
    };
    compare::verdict_of(stats(0).as_ref(), stats(1).as_ref(), quantity)
}

/// What the verdict compares, in words, when it is not the paper's traction: the forward
/// pull at the ship at the wind's angle (None full downwind, where the tab reads as it
/// always did).
fn compared(v: &Verdict, wind_angle_deg: f64) -> Option<String> {
    (v.quantity == Quantity::Forward)
        .then(|| Fl::ComparedForward.fill(&[("deg", &num(wind_angle_deg, 0))]))
}

/// In a gusty wind, that both directions meet the same gusts (one seed, one gustiness, one
/// fired gust: the runs share every parameter but the direction), so the difference is the
/// direction's; None in the steady wind.
pub(super) fn same_gusts(run: &LiveRun) -> Option<String> {
    let w = &run.params().wind;
    let gusty = w.turbulence_intensity > 0.0 || run.run(0).gust_time_s().is_some();
    gusty.then(|| Fl::SameGusts.fill(&[("i", &num(w.turbulence_intensity, 2)), ("seed", &w.seed)]))
}

/// Verdict, overlaid curves (the axis from 0 unless `zoom`, `plot_h` high) and the
/// side-by-side table, of the two directions or of A and B (`pair`).
/// Returns the quantity the curves are of, where the phase plot was drawn (its axes and
/// their titles included) and the height of the sketch's row above it (0 if none).
pub(super) fn results(
    ui: &mut Ui,
    shared: &Shared,
    actions: &mut Vec<Action>,
    (zoom, pair, plot_h): (&mut bool, Option<&Pair>, f32),
    sketch: bool,
) -> (Quantity, egui::Rect, f32) {
    let run = shared.run;
    let v = live_verdict(run);
    let big = if shared.narrow { 15.0 } else { 17.0 };
    ui.add_space(4.0);
    if let Some(what) = compared(&v, run.params().wind.angle_deg) {
        ui.label(RichText::new(what).small())
            .on_hover_text(Fl::ComparedTip.t());
    }
    if let Some(same) = same_gusts(run) {
        ui.label(RichText::new(same).small());
    }
    if pair.is_some() {
        ui.strong(pair::Ab::Heading.t());
    }
    // The key message first, in words a class reads at a glance; the precise sentence,
    // with the standard error's two significant digits, below it.
    let (key, said) = words(&v, pair.is_some());
    match key {
        Some(key) => {
            ui.label(RichText::new(key).size(big).strong())
                .on_hover_text(Fl::VerdictTip.t());
            ui.label(said).on_hover_text(Fl::VerdictTip.t());
        }
        None => {
            ui.label(RichText::new(said).size(big).strong())
                .on_hover_text(Fl::VerdictTip.t());
        }
    }
    let t = run.output().time_s;
    let left = (run.discard_s() - t).max(0.0);
    if v.loops == 0 && left > 0.0 {
        ui.label(Fl::ToGo.fill(&[("s", &num(run.discard_s(), 0)), ("left", &num(left, 1))]));
    }
    let labels = run_labels(run, pair);
    for (i, label) in labels.iter().enumerate() {
        if let Some(c) = run.run(i).crashed() {
            ui.colored_label(
                theme::ink(theme::BAD),
                Fl::RunCrashed.fill(&[
                    ("run", label),
                    ("t", &num(c.time_s, 1)),
                    ("reason", &reason_text(c)),
                ]),
            );
        }
    }
    // On a phone the sketch and the restart button follow the plot, so that the plot, the
    // lesson's, is in sight below the sphere with the verdict. A and B fly one direction:
    // no down/up sketch.
    let sketch = sketch && pair.is_none();
    let sketch_and_restart = |ui: &mut Ui, actions: &mut Vec<Action>| {
        let top = ui.cursor().top();
        if sketch {
            let flown = [Direction::Down, Direction::Up];
            sketch::row(ui, &run.sim_of(0).path().angles, &flown);
        }
        let row = if sketch { ui.cursor().top() - top } else { 0.0 };
        Control::button(
            format!("{KEY}-restart-both"),
            Fl::RestartBoth.t().into(),
            Ctl::RestartTip.t().into(),
            Action::Restart,
        )
        .show(ui, actions);
        if pair.is_some() {
            pair::back_control().show(ui, actions);
        }
        ui.separator();
        row
    };
    let row = if shared.narrow {
        0.0
    } else {
        sketch_and_restart(ui, actions)
    };
    // The plot shows what the verdict compares: off downwind the forward pull (its loops'
    // spread is not kept, so no band), under the verdict's own words for it.
    let forward = v.quantity == Quantity::Forward;
    let (title, y_label) = if forward {
        (Fl::CompareTitleFwd, Some(Fl::ForwardAxis.t()))
    } else {
        (Fl::CompareTitle, None)
    };
    ui.horizontal_wrapped(|ui| {
        ui.strong(title.t());
        zoom_toggle(ui, zoom);
    });
    let curves: Vec<PhaseCurve> = (0..run.len())
        .map(|i| {
            let b: &RunBuffers = run.run(i);
            PhaseCurve {
                name: &labels[i],
                colour: run_colour(run, i, pair.is_some()),
                curve: if forward {
                    &b.avg.forward_curve
                } else {
                    &b.avg.curve
                },
                spread: if forward { &[] } else { &b.avg.spread },
            }
        })
        .collect();
    let opts = PhaseOpts {
        zoom: *zoom,
        here: (0..run.len())
            .map(|i| live_phase(run.run(i).output(), &run.run(i).avg))
            .collect(),
        // Both directions fly the same figure; the down-loops' turns are drawn.
        turns: live_turns(&run.run(0).avg),
        here_colour: theme::Palette::of(ui).here,
        y_label,
    };
    let top = ui.cursor().top();
    phase_plot_with(ui, "compare_phase", plot_h, &curves, &opts);
    let plot = egui::Rect::from_x_y_ranges(ui.min_rect().x_range(), top..=ui.min_rect().bottom());
    if shared.narrow {
        sketch_and_restart(ui, actions);
    }
    ui.separator();
    table(ui, run, &labels, pair.is_some());
    let quantity = if forward {
        Quantity::Forward
    } else {
        Quantity::Traction
    };
    (quantity, plot, row)
}

/// The verdict's key message (if any) and its sentence: of the two directions, or of A
/// and B.
pub(super) fn words(v: &Verdict, pair: bool) -> (Option<String>, String) {
    if pair {
        (pair::key_message(v), pair::verdict_text(v))
    } else {
        (key_message(v), verdict_text(v))
    }
}

/// Each run's Table-4 numbers side by side.
fn table(ui: &mut Ui, run: &LiveRun, labels: &[String], pair: bool) {
    type Cell = fn(&crate::sim::PhaseStats) -> String;
    let rows: [(Fl, Cell); 8] = [
        (Fl::RowMean, |s| num(s.mean_n / 1e3, 3)),
        (Fl::RowMax, |s| num(s.max_n / 1e3, 3)),
        (Fl::RowMin, |s| num(s.min_n / 1e3, 3)),
        (Fl::RowAmplitude, |s| num(s.amplitude_n / 1e3, 3)),
        (Fl::RowAmplitudeOfMean, |s| num(s.amplitude_pct, 1)),
        (Fl::RowPeriod, |s| num(s.period_s, 2)),
        (Fl::RowLoops, |s| format!("{}", s.cycles)),
        (Fl::RowDel, |s| num(s.del_n / 1e3, 3)),
    ];
    egui::Grid::new("compare_table")
        .striped(true)
        .num_columns(run.len() + 1)
        .spacing([14.0, 3.0])
        .show(ui, |ui| {
            ui.strong(Fl::Table4.t());
            for (i, l) in labels.iter().enumerate() {
                let c = run_colour(run, i, pair);
                ui.strong(RichText::new(l).color(c));
            }
            ui.end_row();
            for (name, cell) in rows {
                let r = ui.label(name.t());
                if name == Fl::RowDel {
                    r.on_hover_text(Fl::DelTip.t());
                }
                for i in 0..run.len() {
                    let stats = run.run(i).avg.stats.as_ref();
                    ui.label(stats.map_or(Fl::NoValue.t().into(), cell));
                }
                ui.end_row();
            }
        });
}
