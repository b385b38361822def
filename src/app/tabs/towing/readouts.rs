//! The pull at the ship, now and phase-averaged, in plain words with the symbols in the
//! tooltips: one table of rows ([`readout_rows`]) that the panel draws and the text layer
//! reads.

use crate::app::engine::live::LiveRun;
use crate::app::i18n::towing::Tw;
use crate::app::i18n::{kn, num};
use egui::{RichText, Ui};

/// One readout of the pull at the ship: its text layer id, name, tooltip and value.
pub(super) struct Readout {
    pub(super) id: &'static str,
    pub(super) name: String,
    pub(super) tip: String,
    pub(super) value: String,
}

/// The pull at the ship, now and averaged: the panel draws these rows and the text layer
/// reads the same ones ([`Tab::readouts`]), so the two never disagree.
pub(super) fn readout_rows(run: &LiveRun) -> Vec<Readout> {
    let p = run.params();
    let avg = &run.run(0).avg;
    let tow = avg.towing.as_ref();
    let mean = |f: Option<f64>| f.map_or("–".to_string(), kn);
    // The latest that flew ([`LiveRun::flown`]): after a crash the last sample before it,
    // none for a run that could not start.
    let now = |f: fn(&crate::sim::StepOutput) -> f64| mean(run.flown().map(f));
    let h = p.ship.attach_height_m;
    let discard = num(run.discard_s(), 0);
    let row = |id, name: &str, tip: String, value| Readout {
        id,
        name: name.into(),
        tip,
        value,
    };
    let heel = tow.map_or("–".into(), |t| {
        format!("{} kN·m", num(t.side.mean_n * h / 1e3, 2))
    });
    let thrust = match tow {
        _ if p.ship.speed_m_s == 0.0 => "0 W".to_string(),
        Some(t) => format!("{} kW", num(t.forward.mean_n * p.ship.speed_m_s / 1e3, 2)),
        None => "–".into(),
    };
    let tension = avg.stats.as_ref().map(|s| s.mean_n);
    let theory_tip = || Tw::TheoryTip.t().to_string();
    vec![
        row(
            "forward-now",
            Tw::ForwardNow.t(),
            Tw::ForwardNowTip.t().into(),
            now(|o| o.forward_n),
        ),
        row(
            "forward-mean",
            Tw::ForwardMean.t(),
            Tw::ForwardMeanTip.fill(&[("n", &avg.cycles()), ("s", &discard)]),
            mean(tow.map(|t| t.forward.mean_n)),
        ),
        row(
            "side-now",
            Tw::SideNow.t(),
            Tw::SideNowTip.t().into(),
            now(|o| o.side_n),
        ),
        row(
            "side-mean",
            Tw::SideMean.t(),
            Tw::SideMeanTip.t().into(),
            mean(tow.map(|t| t.side.mean_n)),
        ),
        row(
            "heel",
            Tw::Heel.t(),
            Tw::HeelTip.fill(&[("h", &num(h, 1))]),
            heel,
        ),
        row("thrust", Tw::Thrust.t(), Tw::ThrustTip.t().into(), thrust),
        row("tension-mean", Tw::Tension.t(), theory_tip(), mean(tension)),
        row(
            "theory-mean",
            Tw::Theory.t(),
            theory_tip(),
            mean(tow.map(|t| t.theory.mean_n)),
        ),
        row(
            "theory-now",
            Tw::TheoryNow.t(),
            theory_tip(),
            now(|o| o.theory_n),
        ),
    ]
}

pub(super) fn readouts(ui: &mut Ui, run: &LiveRun) {
    let (p, o) = (run.params(), run.output());
    let avg = &run.run(0).avg;
    let (tow, n) = (avg.towing.as_ref(), avg.cycles());
    ui.strong(Tw::Pull.t());
    egui::Grid::new("towing_readouts")
        .num_columns(2)
        .spacing([12.0, 3.0])
        .show(ui, |ui| {
            for r in readout_rows(run) {
                ui.label(&r.name).on_hover_text(&r.tip);
                ui.label(RichText::new(r.value).strong())
                    .on_hover_text(&r.tip);
                ui.end_row();
            }
        });
    if p.ship.speed_m_s == 0.0 {
        ui.label(RichText::new(Tw::ThrustZero.t()).small());
    }
    // A crash is the card's to explain (above the view from above).
    if run.crashed().is_none() && tow.is_none() {
        ui.label(
            RichText::new(
                Tw::Waiting.fill(&[("s", &num(run.discard_s(), 0)), ("t", &num(o.time_s, 1))]),
            )
            .small(),
        );
    } else if run.crashed().is_none() {
        ui.label(RichText::new(Tw::Loops.fill(&[("n", &n)])).small().weak());
    }
}
