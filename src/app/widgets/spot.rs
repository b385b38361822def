//! What an open lesson points at ([`Spot`]; the view that draws it outlines it) and the
//! numbers its answer quotes ([`Facts`], gathered from the showing tab).

pub use crate::app::tab::{Facts, Spot};
use egui::Ui;

/// Outline `rect` when the open lesson points at `here` (a pulsing amber frame), and the
/// first frame it does, scroll it into sight: on a phone the Learn panel takes the lower
/// half of the screen, and the part a step talks about may lie below it.
pub fn outline(ui: &Ui, rect: egui::Rect, highlight: Option<Spot>, here: Spot) {
    let shown = egui::Id::unique("lesson spot in sight");
    if highlight.is_none() {
        ui.data_mut(|d| d.remove::<Spot>(shown));
    }
    if highlight != Some(here) {
        return;
    }
    if ui.data(|d| d.get_temp::<Spot>(shown)) != Some(here) {
        ui.scroll_to_rect(rect, Some(egui::Align::TOP));
        ui.data_mut(|d| d.insert_temp(shown, here));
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
