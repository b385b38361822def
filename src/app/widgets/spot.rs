//! What an open lesson points at ([`Spot`]; the view that draws it outlines it) and the
//! numbers its answer quotes ([`Facts`], gathered from the showing tab).

use crate::sim::compare::Verdict;
use crate::sim::live::Averages;
use crate::sim::polar::PolarRow;
use crate::sim::sweep::{Axis, SweepRow};
use crate::sim::{Direction, Model, Params, StepOutput};
use egui::Ui;

/// What a step points at: the view that draws it outlines it (see [`outline`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spot {
    /// The flight sphere with the wind arrow.
    Sphere,
    /// The tracking-quality readout.
    Tracking,
    /// The force arrows on the kite.
    Forces,
    /// The phase-averaged traction plot.
    PhasePlot,
    /// The Compare tab's verdict and table.
    CompareResults,
    /// The Explore tab's results.
    ExploreResults,
    /// The live traction plot (with the simple theory beside the simulation).
    TractionPlot,
    /// The Towing tab's polar.
    TowingPolar,
}

/// Outline `rect` when the open lesson points at `here` (a pulsing amber frame).
pub fn outline(ui: &Ui, rect: egui::Rect, highlight: Option<Spot>, here: Spot) {
    if highlight != Some(here) {
        return;
    }
    let t = ui.input(|i| i.time);
    let alpha = (160.0 + 95.0 * (t * 3.0).sin()) as u8;
    let colour = egui::Color32::from_rgba_unmultiplied(255, 190, 40, alpha);
    ui.painter().rect_stroke(
        rect.shrink(1.5),
        6.0,
        egui::Stroke::new(3.0, colour),
        egui::StrokeKind::Inside,
    );
    ui.ctx()
        .request_repaint_after(std::time::Duration::from_millis(50));
}

/// The numbers the answers quote, gathered by the app while an answer shows.
pub struct Facts<'a> {
    pub params: &'a Params,
    /// The live run's latest outputs.
    pub out: &'a StepOutput,
    /// Seconds of flight before averaging (and the tracking error) start.
    pub discard_s: f64,
    /// The main run's and its baseline's averages (Flight tab).
    pub main: Option<&'a Averages>,
    pub baseline: Option<&'a Averages>,
    /// The down/up verdict (Compare tab).
    pub compare: Option<Verdict>,
    /// The Explore tab's rows so far and its progress in [0, 1] (None when idle).
    pub explore: Vec<&'a SweepRow>,
    pub explore_progress: Option<f64>,
    /// The keys the Explore tab swept (their ranges tell a best point on the edge).
    pub explore_axes: Vec<Axis>,
    /// The direction and model whose runs the Explore tab's heat map shows.
    pub explore_map: Option<(Direction, Model)>,
    /// The Towing tab's polar rows so far and its progress while it runs (None: not
    /// running).
    pub polar: Vec<&'a PolarRow>,
    pub polar_progress: Option<f64>,
}
