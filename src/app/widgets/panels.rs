//! The frames every tab lays its panels out with: the panel frames, the warnings banner and
//! the controls side panel (a window on a phone).

use crate::app::i18n::controls::Ctl;
use crate::app::tab::{Action, Shared};
use crate::app::widgets::theme;
use egui::{Color32, Frame, RichText, Ui};

/// Frames of the side/top panels and of the central panel. They paint no background: the
/// canvas is cleared to the panel colour instead (see `clear_color`), which saves a
/// full-window layer of fill per frame.
pub fn panel_frames(ui: &Ui) -> (Frame, Frame) {
    (
        Frame::side_top_panel(ui.style()).fill(Color32::TRANSPARENT),
        Frame::central_panel(ui.style()).fill(Color32::TRANSPARENT),
    )
}

/// The warnings about the link's parameters, with a "Dismiss" button.
pub fn warnings_banner(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    if shared.warnings.is_empty() {
        return;
    }
    egui::Frame::new()
        .fill(theme::WARNING_FILL)
        .stroke(egui::Stroke::new(1.0, theme::ink(theme::WARNING_STROKE)))
        .inner_margin(6.0)
        .corner_radius(4.0)
        .show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new(Ctl::Warning.t()).strong());
                if ui.small_button(Ctl::Dismiss.t()).clicked() {
                    actions.push(Action::DismissWarnings);
                }
            });
            // The plain names first; the warning with its dotted keys in the tooltip.
            for w in shared.warnings {
                let shown = crate::app::i18n::params::warning_shown(w);
                ui.label(RichText::new(format!("• {shown}")).small())
                    .on_hover_text(w);
            }
        });
}

/// A view's controls: on a phone a window (shown while `*open`, closed by its close button,
/// closed at the start), else a resizable panel on the left. Every tab with controls puts
/// them in the same place. The phone's window hangs from the bottom over the lower half of
/// the screen, where the plots are, so the kite above stays in sight while a slider moves.
pub fn controls_side(
    ui: &mut Ui,
    shared: &Shared,
    open: &mut bool,
    contents: impl FnOnce(&mut Ui),
) {
    let ctx = ui.ctx().clone();
    if shared.narrow {
        if *open {
            // Inside the screen's width, frame and margins included (its contents wrap to
            // it), and above the status line and the lesson panel, which stay readable.
            let screen = ctx.content_rect();
            let free = ui.available_rect_before_wrap();
            let margin = ctx.global_style().spacing.window_margin.sum().x + 2.0;
            let w = (screen.width() - 12.0 - margin).max(160.0);
            let below = (screen.bottom() - free.bottom()).max(0.0) + 4.0;
            let mut still = true;
            egui::Window::new(Ctl::Controls.t())
                .id(egui::Id::unique("controls_window"))
                .open(&mut still)
                .collapsible(false)
                .resizable(false)
                .fixed_size([w, free.height() * 0.55])
                .anchor(egui::Align2::CENTER_BOTTOM, [0.0, -below])
                .constrain(true)
                .hscroll(true)
                .vscroll(true)
                .show(&ctx, |ui| {
                    // Shorter sliders, so that most rows fit the phone's width; a longer
                    // one scrolls sideways inside the window instead of widening it.
                    ui.spacing_mut().slider_width = 64.0;
                    contents(ui)
                });
            *open &= still;
        }
        return;
    }
    let (side, _) = panel_frames(ui);
    egui::Panel::left("controls_panel")
        .frame(side)
        .resizable(true)
        .default_size(310.0)
        .show(ui, |ui| {
            egui::ScrollArea::vertical()
                .id_salt("controls_scroll")
                .show(ui, contents);
        });
}
