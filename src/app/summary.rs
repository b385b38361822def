//! The plots column: the live traction window, the optional second plot, and the
//! phase-averaged summary — curves of the current model and of the baseline run side by side
//! with identical settings, and their Table-4 numbers.

use super::plots::{
    phase_plot_with, second_plot, traction_plot, zoom_toggle, PhaseCurve, PhaseOpts, SecondPlot,
};
use super::state::{Averages, WINDOW_S};
use super::theme::{self, model_colour, model_name};
use super::Shared;
use crate::sim::fatigue::DEL_TIP;
use crate::sim::PhaseStats;
use egui::{Color32, RichText, Ui};

/// The viewer's choices for the plots column: the second plot and whether the traction
/// axes fit the data ("zoom") or start at 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PlotChoices {
    pub second: SecondPlot,
    pub zoom: bool,
}

impl Default for PlotChoices {
    fn default() -> Self {
        Self {
            second: SecondPlot::Off,
            zoom: false,
        }
    }
}

/// Live plots and the phase-averaged summary, as the viewer chose (`choices`).
pub fn plots_and_summary(ui: &mut Ui, shared: &Shared, choices: &mut PlotChoices) {
    let run = shared.run;
    let now = run.output().time_s;
    let narrow = ui.available_width() < 340.0;
    let h = if narrow { 150.0 } else { 170.0 };
    ui.horizontal(|ui| {
        ui.strong(format!("Cable traction, last {WINDOW_S:.0} s"));
        zoom_toggle(ui, &mut choices.zoom);
    });
    traction_plot(
        ui,
        &run.run(0).series,
        model_colour(run.params().model),
        now,
        h,
        choices.zoom,
    );
    let second = &mut choices.second;
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("second plot:").small());
        for sp in [SecondPlot::Off, SecondPlot::ApparentWind, SecondPlot::Roll] {
            ui.selectable_value(second, sp, RichText::new(sp.label()).small());
        }
    });
    if *second != SecondPlot::Off {
        ui.strong(match *second {
            SecondPlot::ApparentWind => format!("Apparent wind speed, last {WINDOW_S:.0} s"),
            _ => format!("Roll angle, last {WINDOW_S:.0} s"),
        });
        second_plot(ui, *second, &run.run(0).series, now, h * 0.75);
    }
    ui.separator();
    summary(ui, shared, h, choices.zoom);
}

/// The phase-averaged curves of the run and its baseline (the axis from 0 unless `zoom`),
/// and their Table-4 numbers.
pub fn summary(ui: &mut Ui, shared: &Shared, h: f32, zoom: bool) {
    let run = shared.run;
    let (main_model, base_model) = (run.params().model, run.baseline().params().model);
    let (main, base) = (model_name(main_model), model_name(base_model));
    ui.strong("Phase-averaged traction over the period");
    ui.label(
        RichText::new(format!(
            "Averaging starts after {:.0} s of flight and is updated after every completed loop; \
             the {base} baseline flies alongside with identical settings.",
            run.discard_s()
        ))
        .small(),
    );
    if let Some(msg) = shared.notice {
        ui.label(RichText::new(msg).small().color(theme::CAUTION));
    }
    let t = run.output().time_s;
    if run.run(0).avg.stats.is_none() && run.crashed().is_some() {
        ui.label("No loop was completed before the crash.");
    } else if run.run(0).avg.stats.is_none() {
        let left = (run.discard_s() - t).max(0.0);
        ui.label(if left > 0.0 {
            format!("Waiting for the first loop: averaging starts in {left:.1} s (t = {t:.1} s).")
        } else {
            format!("Averaging: the first complete loop is on its way (t = {t:.1} s).")
        });
    }
    let (main_col, base_col) = (model_colour(main_model), model_colour(base_model));
    let opts = PhaseOpts {
        zoom,
        // The main run's kite only: it is the one on the sphere.
        here: vec![live_phase(run.output(), &run.run(0).avg), None],
        turns: live_turns(&run.run(0).avg),
        here_colour: theme::Palette::of(ui).here,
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
    stats_table(
        ui,
        (main, main_col, &run.run(0).avg),
        (base, base_col, &run.run(1).avg),
    );
    if let Some(c) = run.run(1).crashed() {
        ui.colored_label(
            theme::BAD,
            format!(
                "The {base} baseline crashed at {:.1} s: {}",
                c.time_s, c.reason
            ),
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

/// Table 4 of the run (name, colour, averages) and of its baseline side by side.
fn stats_table(ui: &mut Ui, main: (&str, Color32, &Averages), base: (&str, Color32, &Averages)) {
    let row = |ui: &mut Ui, name: &str, f: &dyn Fn(&PhaseStats) -> String| {
        ui.label(name);
        for a in [main.2, base.2] {
            ui.label(a.stats.as_ref().map_or("–".into(), f));
        }
        ui.end_row();
    };
    egui::Grid::new("live_table4")
        .striped(true)
        .num_columns(3)
        .spacing([16.0, 3.0])
        .show(ui, |ui| {
            ui.strong("Table 4");
            ui.strong(RichText::new(main.0).color(main.1));
            ui.strong(RichText::new(base.0).color(base.1));
            ui.end_row();
            row(ui, "mean (kN)", &|s| format!("{:.3}", s.mean_n / 1e3));
            row(ui, "max (kN)", &|s| format!("{:.3}", s.max_n / 1e3));
            row(ui, "min (kN)", &|s| format!("{:.3}", s.min_n / 1e3));
            row(ui, "amplitude (kN)", &|s| {
                format!("{:.3}", s.amplitude_n / 1e3)
            });
            row(ui, "amplitude (%)", &|s| format!("{:.1}", s.amplitude_pct));
            row(ui, "period (s)", &|s| format!("{:.2}", s.period_s));
            row(ui, "loops averaged", &|s| format!("{}", s.cycles));
            ui.label("line fatigue, DEL (kN)").on_hover_text(DEL_TIP);
            for a in [main.2, base.2] {
                ui.label(
                    a.stats
                        .as_ref()
                        .map_or("–".into(), |s| format!("{:.3}", s.del_n / 1e3)),
                );
            }
            ui.end_row();
        });
    if let (Some(a), Some(b)) = (&main.2.stats, &base.2.stats) {
        ui.label(format!(
            "{} mean is {:+.2} % relative to {}.",
            main.0,
            (a.mean_n - b.mean_n) / b.mean_n * 100.0,
            base.0
        ));
    }
}
