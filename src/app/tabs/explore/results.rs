//! The Explore tab's results: the sweep's progress, its best point (and whether it lies on
//! the edge of the range swept) with "Fly this", the plots, the rows and the exports.

use super::plain_name;
use super::plots::{heat_map, line_plots, rows_table};
use super::runner::{Phase, SweepRun};
use super::ExploreView;
use crate::app::control::Control;
use crate::app::i18n::common::Common;
use crate::app::i18n::explore::Ex;
use crate::app::i18n::files::Files;
use crate::app::i18n::num;
use crate::app::i18n::numbers::value;
use crate::app::tab::{Action, Shared};
use crate::sim::keys;
use crate::sim::sweep::{self, Metric, SweepRow};
use egui::{RichText, Ui};

impl ExploreView {
    /// Progress, best point, plots, rows and exports.
    pub(super) fn results(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let Some(run) = &self.run else {
            ui.label(Ex::Intro.t());
            return;
        };
        let (known, all) = run.counts();
        progress_ui(ui, run, actions);
        if run.phase() == Phase::Running {
            ui.weak(Ex::LiveWaits.t());
        }
        ui.horizontal_wrapped(|ui| {
            ui.label(Ex::BestBy.t());
            for m in Metric::ALL {
                let tip = if m.higher_is_better() {
                    Ex::Higher
                } else {
                    Ex::Lower
                };
                ui.selectable_value(&mut self.metric, m, Ex::metric(m).t())
                    .on_hover_text(tip.t());
            }
        });
        let best = self.best();
        let run = self.run.as_ref().expect("checked");
        best_ui(ui, run, best.as_ref(), self.metric, shared, actions);
        ui.separator();
        let rows: Vec<&SweepRow> = run.rows().collect();
        if run.spec.axes.len() == 1 {
            line_plots(ui, &run.spec, &rows, best.as_ref(), &mut self.zoom);
        } else {
            heat_map(ui, &run.spec, &rows, self.metric, &mut self.heat);
        }
        ui.separator();
        ui.horizontal_wrapped(|ui| {
            ui.strong(Ex::Rows.fill(&[("known", &known), ("all", &all)]));
            exports_ui(ui, actions);
        });
        rows_table(ui, run.keys(), &rows);
    }
}

/// The progress bar, where the runs fly and what is done, with Cancel while it runs.
fn progress_ui(ui: &mut Ui, run: &SweepRun, actions: &mut Vec<Action>) {
    let (known, all) = run.counts();
    ui.horizontal_wrapped(|ui| {
        let bar = egui::ProgressBar::new(run.progress() as f32)
            .show_percentage()
            .desired_width((ui.available_width() * 0.5).min(320.0));
        ui.add(bar).on_hover_text(Ex::ProgressTip.t());
        ui.label(progress_text(run, known, all));
        if run.phase() == Phase::Running
            && ui
                .button(Ex::Cancel.t())
                .on_hover_text(Ex::CancelTip.t())
                .clicked()
        {
            actions.push(Action::press(super::KEY, "cancel"));
        }
    });
}

/// "3 of 6 runs done on the page, about 12 s left", "6 runs done in 4.2 s", …
fn progress_text(run: &SweepRun, known: usize, all: usize) -> String {
    match run.phase() {
        Phase::Running => {
            let eta = run
                .eta_s()
                .map_or(String::new(), |s| Ex::Eta.fill(&[("s", &num(s, 0))]));
            let where_ = match run.workers() {
                0 => Ex::OnPage.t().to_string(),
                1 => Common::OnWorker.fill(&[("n", &1)]),
                n => Common::OnWorkers.fill(&[("n", &n)]),
            };
            Ex::Running.fill(&[
                ("known", &known),
                ("all", &all),
                ("where", &where_),
                ("eta", &eta),
            ])
        }
        Phase::Done => Ex::Done.fill(&[("all", &all), ("s", &num(run.elapsed_s(), 1))]),
        Phase::Cancelled => Ex::Cancelled.fill(&[("known", &known), ("all", &all)]),
    }
}

/// The best point by `metric`, and "Fly this" for it.
fn best_ui(
    ui: &mut Ui,
    run: &SweepRun,
    best: Option<&SweepRow>,
    metric: Metric,
    shared: &Shared,
    actions: &mut Vec<Action>,
) {
    ui.horizontal_wrapped(|ui| {
        let Some(b) = best else {
            ui.label(Ex::Best.fill(&[("best", &Ex::NoBestYet.t())]));
            return;
        };
        let text = Ex::Best.fill(&[("best", &best_text(run, b, metric))]);
        ui.label(RichText::new(text).strong());
        if let Some(c) = fly_this_control(run, b, shared) {
            c.show(ui, actions);
        }
    });
    if let Some(edge) = best.and_then(|b| edge_text(run, b, metric)) {
        ui.label(edge);
    }
}

/// "Fly this": the row `b`'s parameters on the Flight tab, with the user's run length.
pub(super) fn fly_this_control(run: &SweepRun, b: &SweepRow, shared: &Shared) -> Option<Control> {
    let mut p = run.params_of(b.index)?.clone();
    p.sim.duration_s = shared.params.sim.duration_s;
    p.sim.discard_s = shared.params.sim.discard_s;
    Some(Control::button(
        "sweep-fly-this",
        Ex::FlyThis.t().into(),
        Ex::FlyThisTip.t().into(),
        Action::FlyThis(Box::new(p)),
    ))
}

/// The sweep's progress and its best point (with the edge warning), as the text layer reads
/// them: the same words as the panel's.
pub(super) fn readouts(
    run: Option<&SweepRun>,
    best: Option<&SweepRow>,
    metric: Metric,
) -> Vec<(&'static str, String, String)> {
    let Some(run) = run else {
        return Vec::new();
    };
    let (known, all) = run.counts();
    let mut out = vec![(
        "sweep",
        Ex::ReadoutSweep.t().to_string(),
        progress_text(run, known, all),
    )];
    let mut text = best.map_or_else(
        || Ex::NoBestYet.t().to_string(),
        |b| best_text(run, b, metric),
    );
    if let Some(edge) = best.and_then(|b| edge_text(run, b, metric)) {
        text = format!("{text}. {edge}");
    }
    out.push(("best", Ex::ReadoutBest.t().to_string(), text));
    // Every row, as the table and the map show them (a row that did not fly says why).
    let rows: Vec<String> = run
        .rows()
        .map(|r| {
            let text = best_text(run, r, metric);
            if r.usable() {
                return text;
            }
            // Not the value of a run that did not fly its figure: why instead.
            let why = if r.crashed {
                Ex::ColCrashed
            } else {
                Ex::NoWholeLoop
            };
            let head = text.rsplit_once(':').map_or(text.as_str(), |(h, _)| h);
            format!("{head}: {}", why.t())
        })
        .collect();
    if !rows.is_empty() {
        out.push(("rows", Ex::ReadoutRows.t().to_string(), rows.join("; ")));
    }
    out
}

/// "figure width = 50 deg, down-loops, seed model: 1.234 kN" (after "Best: ").
fn best_text(run: &SweepRun, b: &SweepRow, metric: Metric) -> String {
    let at: Vec<String> = run
        .keys()
        .iter()
        .map(|k| {
            let u = keys::spec(k).map_or("", |s| s.unit);
            let u = crate::app::i18n::unit_suffix(u);
            format!("{} = {}{u}", plain_name(k), value(b.values[k]))
        })
        .collect();
    let model = Common::model_key(&b.model);
    let unit = if metric == Metric::Amplitude {
        "%"
    } else {
        "kN"
    };
    Ex::BestAt.fill(&[
        ("at", &at.join(", ")),
        ("dir", &Common::direction_key(&b.direction)),
        ("model", &model),
        ("value", &num(metric.plotted(b), 3)),
        ("unit", &unit),
    ])
}

/// "On the edge of the range swept (figure width: the highest value tried): widen the range
/// …", when the best point is at the first or last value of a key (the core tells which).
fn edge_text(run: &SweepRun, b: &SweepRow, metric: Metric) -> Option<String> {
    let edges = sweep::edges(&run.spec.axes, b);
    if edges.is_empty() {
        return None;
    }
    let at: Vec<String> = edges
        .iter()
        .map(|e| {
            let end = match e.end {
                sweep::End::Highest => Ex::EdgeHighest,
                sweep::End::Lowest => Ex::EdgeLowest,
            };
            end.fill(&[("key", &plain_name(&e.key))])
        })
        .collect();
    let trend = if metric.higher_is_better() {
        Ex::Growing
    } else {
        Ex::Falling
    };
    Some(Ex::OnEdge.fill(&[("at", &at.join("; ")), ("trend", &trend)]))
}

/// The exports of the rows and the sweep, and the sweep's link.
fn exports_ui(ui: &mut Ui, actions: &mut Vec<Action>) {
    let buttons = [
        (
            Ex::ExportCsv,
            Ex::ExportCsvTip,
            Action::press(super::KEY, "export-csv"),
        ),
        (
            Ex::ExportJson,
            Ex::ExportJsonTip,
            Action::press(super::KEY, "export-json"),
        ),
    ];
    for (label, tip, action) in buttons {
        if ui.button(label.t()).on_hover_text(tip.t()).clicked() {
            actions.push(action);
        }
    }
    if ui
        .button(Files::CopyLink.t())
        .on_hover_text(Ex::CopyLinkTip.t())
        .clicked()
    {
        actions.push(Action::CopyLink);
    }
}
