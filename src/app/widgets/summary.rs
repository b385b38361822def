//! The plots column: the live traction window, the optional second plot, and the
//! phase-averaged summary — curves of the current model and of the baseline run side by side
//! with identical settings, and their Table-4 numbers.

use crate::app::engine::live::{Averages, WINDOW_S};
use crate::app::i18n::common::Common;
use crate::app::i18n::crash::reason_text;
use crate::app::i18n::flight::{signed, Fl};
use crate::app::i18n::num;
use crate::app::tab::Shared;
use crate::app::widgets::plots::{
    phase_plot_with, second_plot, traction_plot, zoom_toggle, PhaseCurve, PhaseOpts, SecondPlot,
};
use crate::app::widgets::theme::{self, model_colour};
use crate::sim::{Model, PhaseStats};
use egui::{Color32, RichText, Ui};

/// The viewer's choices for the plots column: the second plot, whether the traction axes
/// fit the data ("zoom") or start at 0, and whether the live traction plot draws the simple
/// theory beside the simulation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PlotChoices {
    pub second: SecondPlot,
    pub zoom: bool,
    pub theory: bool,
}

impl Default for PlotChoices {
    fn default() -> Self {
        Self {
            second: SecondPlot::Off,
            zoom: false,
            theory: false,
        }
    }
}

/// What the plots column drew this frame (for the status).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Drawn {
    /// Points of the simple theory's dashed line on the live traction plot (0: not drawn).
    pub theory_points: usize,
}

/// Live plots and the phase-averaged summary, as the viewer chose (`choices`).
pub fn plots_and_summary(ui: &mut Ui, shared: &Shared, choices: &mut PlotChoices) -> Drawn {
    let run = shared.run;
    let now = run.output().time_s;
    let narrow = ui.available_width() < 340.0;
    let h = if narrow { 150.0 } else { 170.0 };
    let top = ui.cursor().min;
    ui.horizontal_wrapped(|ui| {
        ui.strong(Fl::CableTraction.fill(&[("s", &num(WINDOW_S, 0))]));
        zoom_toggle(ui, &mut choices.zoom);
        ui.checkbox(
            &mut choices.theory,
            RichText::new(Fl::TheoryToggle.t()).small(),
        )
        .on_hover_text(Fl::TheoryToggleTip.t());
    });
    let theory_points = traction_plot(
        ui,
        &run.run(0).series,
        model_colour(run.params().model),
        now,
        h,
        choices.zoom,
        choices.theory,
    );
    crate::app::widgets::spot::outline(
        ui,
        egui::Rect::from_min_max(top, ui.min_rect().max),
        shared.highlight,
        crate::app::widgets::spot::Spot::TractionPlot,
    );
    let second = &mut choices.second;
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(Fl::SecondPlot.t()).small());
        for sp in [SecondPlot::Off, SecondPlot::ApparentWind, SecondPlot::Roll] {
            ui.selectable_value(second, sp, RichText::new(sp.label()).small());
        }
    });
    if *second != SecondPlot::Off {
        let title = match *second {
            SecondPlot::ApparentWind => Fl::WindTitle,
            _ => Fl::RollTitle,
        };
        ui.strong(title.fill(&[("s", &num(WINDOW_S, 0))]));
        second_plot(ui, *second, &run.run(0).series, now, h * 0.75);
    }
    ui.separator();
    summary(ui, shared, h, choices.zoom);
    Drawn { theory_points }
}

/// The phase-averaged curves of the run and its baseline (the axis from 0 unless `zoom`),
/// and their Table-4 numbers.
pub fn summary(ui: &mut Ui, shared: &Shared, h: f32, zoom: bool) {
    let run = shared.run;
    let (main_model, base_model) = (run.params().model, run.baseline().params().model);
    let (main, base) = (model_name(main_model), model_name(base_model));
    let phase_plot_top = ui.cursor().min;
    ui.strong(Fl::PhaseTitle.t());
    ui.label(
        RichText::new(Fl::Averaging.fill(&[("s", &num(run.discard_s(), 0)), ("base", &base)]))
            .small(),
    );
    if let Some(msg) = shared.notice {
        ui.label(RichText::new(msg).small().color(theme::ink(theme::CAUTION)));
    }
    // The difference between the models first: it is the plot's message, and below the
    // table it fell under the fold of a 1280×720 screen.
    relative(ui, main, (&run.run(0).avg, &run.run(1).avg), base);
    let t = run.output().time_s;
    if run.run(0).avg.stats.is_none() && run.crashed().is_some() {
        ui.label(Fl::NoLoopBeforeCrash.t());
    } else if run.run(0).avg.stats.is_none() {
        let left = (run.discard_s() - t).max(0.0);
        ui.label(if left > 0.0 {
            Fl::WaitingFirst.fill(&[("left", &num(left, 1)), ("t", &num(t, 1))])
        } else {
            Fl::FirstOnItsWay.fill(&[("t", &num(t, 1))])
        });
    }
    let (main_col, base_col) = (model_colour(main_model), model_colour(base_model));
    let opts = PhaseOpts {
        zoom,
        // The main run's kite only: it is the one on the sphere.
        here: vec![live_phase(run.output(), &run.run(0).avg), None],
        turns: live_turns(&run.run(0).avg),
        here_colour: theme::Palette::of(ui).here,
        y_label: None,
    };
    phase_plot_with(
        ui,
        "live_phase",
        h,
        &[
            PhaseCurve {
                name: main,
                colour: main_col,
                curve: &run.run(0).avg.curve,
                spread: &run.run(0).avg.spread,
            },
            PhaseCurve {
                name: base,
                colour: base_col,
                curve: &run.run(1).avg.curve,
                spread: &run.run(1).avg.spread,
            },
        ],
        &opts,
    );
    let plot_rect = egui::Rect::from_min_max(phase_plot_top, ui.min_rect().max);
    crate::app::widgets::spot::outline(
        ui,
        plot_rect,
        shared.highlight,
        crate::app::widgets::spot::Spot::PhasePlot,
    );
    stats_table(
        ui,
        (main, main_col, &run.run(0).avg),
        (base, base_col, &run.run(1).avg),
    );
    if let Some(c) = run.run(1).crashed() {
        ui.colored_label(
            theme::ink(theme::BAD),
            Fl::BaselineCrashed.fill(&[
                ("base", &base),
                ("t", &num(c.time_s, 1)),
                ("reason", &reason_text(c)),
            ]),
        );
    }
}

/// The phase of the kite's current loop (fraction), for the "you are here" marker: None
/// before the first loop was timed (the core says 0 then, which would be a false place).
pub fn live_phase(out: &crate::sim::StepOutput, avg: &Averages) -> Option<f64> {
    (avg.turns.is_some() && out.phase.is_finite()).then_some(out.phase)
}

/// The turns of the averaged loops as phase fractions (start, end), for the plot's shading.
pub fn live_turns(avg: &Averages) -> Vec<(f64, f64)> {
    avg.turns
        .iter()
        .flat_map(|t| [t.first, t.second])
        .map(|s| (s.start, s.end))
        .collect()
}

/// A model's name in the plots column (the Explore tab's: "the paper's model", "Houska–Diehl").
fn model_name(m: Model) -> &'static str {
    Common::model(m).t()
}

/// Table 4 of the run (name, colour, averages) and of its baseline side by side.
fn stats_table(ui: &mut Ui, main: (&str, Color32, &Averages), base: (&str, Color32, &Averages)) {
    let row = |ui: &mut Ui, name: &str, f: &dyn Fn(&PhaseStats) -> String| {
        ui.label(name);
        for a in [main.2, base.2] {
            ui.label(a.stats.as_ref().map_or(Fl::NoValue.t().into(), f));
        }
        ui.end_row();
    };
    // Scrolls sideways rather than being cut off where the column is narrower than the
    // table (long model names, French labels).
    egui::ScrollArea::horizontal()
        .id_salt("live_table4_scroll")
        .show(ui, |ui| stats_grid(ui, main, base, row));
    if let (Some(a), Some(b)) = (&main.2.stats, &base.2.stats) {
        ui.label(Fl::Relative.fill(&[
            ("main", &main.0),
            ("d", &signed((a.mean_n - b.mean_n) / b.mean_n * 100.0, 2)),
            ("base", &base.0),
        ]));
    }
}

/// The grid of [`stats_table`].
fn stats_grid(
    ui: &mut Ui,
    main: (&str, Color32, &Averages),
    base: (&str, Color32, &Averages),
    row: impl Fn(&mut Ui, &str, &dyn Fn(&PhaseStats) -> String),
) {
    egui::Grid::new("live_table4")
        .striped(true)
        .num_columns(3)
        .spacing([16.0, 3.0])
        .show(ui, |ui| {
            ui.strong(Fl::Table4.t());
            ui.strong(RichText::new(main.0).color(main.1));
            ui.strong(RichText::new(base.0).color(base.1));
            ui.end_row();
            row(ui, Fl::RowMean.t(), &|s| num(s.mean_n / 1e3, 3));
            row(ui, Fl::RowMax.t(), &|s| num(s.max_n / 1e3, 3));
            row(ui, Fl::RowMin.t(), &|s| num(s.min_n / 1e3, 3));
            row(ui, Fl::RowAmplitude.t(), &|s| num(s.amplitude_n / 1e3, 3));
            row(ui, Fl::RowAmplitudePct.t(), &|s| num(s.amplitude_pct, 1));
            row(ui, Fl::RowPeriod.t(), &|s| num(s.period_s, 2));
            row(ui, Fl::RowLoops.t(), &|s| format!("{}", s.cycles));
            ui.label(Fl::RowDel.t()).on_hover_text(Fl::DelTip.t());
            for a in [main.2, base.2] {
                ui.label(
                    a.stats
                        .as_ref()
                        .map_or(Fl::NoValue.t().into(), |s| num(s.del_n / 1e3, 3)),
                );
            }
            ui.end_row();
        });
}

/// "Mean traction of the paper's model: −37.12 % relative to Houska–Diehl." (once both have
/// averaged a loop).
fn relative(ui: &mut Ui, main: &str, avgs: (&Averages, &Averages), base: &str) {
    if let (Some(a), Some(b)) = (&avgs.0.stats, &avgs.1.stats) {
        let text = Fl::Relative.fill(&[
            ("main", &main),
            ("d", &signed((a.mean_n - b.mean_n) / b.mean_n * 100.0, 2)),
            ("base", &base),
        ]);
        ui.label(RichText::new(text).strong());
    }
}
