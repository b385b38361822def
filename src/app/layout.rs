//! The pieces of the window around the views: the top bar (tabs, the view's buttons, time
//! controls, file and style buttons), the status bar, the warnings banner, and the panel
//! frames every view uses.

use super::controls::time_controls;
use super::i18n::{controls::Ctl, num};
use super::import_export::ImportExport;
use super::status::sentence;
use super::{theme, Action, Shared, Tab, View, PROJECTOR_ZOOM};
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

/// The top bar: the tabs (the study's with its progress), the current view's buttons, the
/// time controls, and the file and style buttons (in a "More" menu on a phone).
pub fn top_bar(
    ui: &mut Ui,
    shared: &Shared,
    view: &mut dyn View,
    import_export: &mut ImportExport,
    actions: &mut Vec<Action>,
) {
    ui.add_space(2.0);
    ui.horizontal_wrapped(|ui| {
        ui.heading(RichText::new("kiteloop").strong());
        for t in Tab::ALL {
            let label = t.label(shared.narrow);
            let text = match (t, shared.study_progress, shared.sweep_progress) {
                (Tab::Study, Some(p), _) | (Tab::Explore, _, Some(p)) => {
                    Ctl::Progress.fill(&[("label", &label), ("pct", &num(p * 100.0, 0))])
                }
                _ => label.to_string(),
            };
            let tip = match t {
                Tab::Flight => Ctl::TabFlightTip,
                Tab::Compare => Ctl::TabCompareTip,
                Tab::Explore => Ctl::TabExploreTip,
                Tab::Study => Ctl::TabStudyTip,
            };
            if ui
                .selectable_label(shared.tab == t, text)
                .on_hover_text(tip.t())
                .clicked()
            {
                actions.push(Action::SetTab(t));
            }
        }
        learn_button(ui, shared, actions);
        view.top_bar(ui, shared, actions);
        if shared.narrow {
            ui.menu_button(Ctl::More.t(), |ui| {
                import_export.buttons(ui, shared, actions);
                style_buttons(ui, shared, actions);
            });
        } else {
            ui.separator();
        }
        time_controls(ui, shared, actions);
        if !shared.narrow {
            ui.separator();
            import_export.buttons(ui, shared, actions);
            style_buttons(ui, shared, actions);
        }
    });
    ui.add_space(2.0);
}

/// Theme, text size and language (remembered by the browser).
fn style_buttons(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    lang_switch(ui, shared, actions);
    if ui
        .button(if shared.dark {
            Ctl::LightTheme.t()
        } else {
            Ctl::DarkTheme.t()
        })
        .on_hover_text(Ctl::ThemeTip.t())
        .clicked()
    {
        actions.push(Action::SetDark(!shared.dark));
    }
    if ui
        .selectable_label(shared.projector, Ctl::LargeText.t())
        .on_hover_text(Ctl::LargeTextTip.fill(&[("zoom", &num(f64::from(PROJECTOR_ZOOM), 1))]))
        .clicked()
    {
        actions.push(Action::SetProjector(!shared.projector));
    }
    if ui
        .button(Ctl::KeysButton.t())
        .on_hover_text(Ctl::KeysTip.t())
        .clicked()
    {
        actions.push(Action::ShowShortcuts(true));
    }
}

/// The status sentence, the speed and rates, and the last message.
pub fn status_bar(ui: &mut Ui, shared: &Shared) {
    ui.horizontal_wrapped(|ui| {
        let col = if shared.run.crashed().is_some() {
            theme::CRASH
        } else {
            ui.visuals().text_color()
        };
        ui.label(RichText::new(sentence(shared.run, shared.running)).color(col));
        ui.separator();
        ui.label(
            RichText::new(Ctl::StatusSpeed.fill(&[
                ("speed", &shared.speed.label()),
                ("rate", &num(shared.meter.sim_rate_x, 0)),
                ("fps", &num(shared.meter.fps, 0)),
            ]))
            .weak(),
        );
        if let Some(m) = shared.message {
            ui.separator();
            ui.label(RichText::new(m).color(theme::MESSAGE));
        }
    });
}

/// The warnings about the link's parameters, with a "Dismiss" button.
pub fn warnings_banner(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    if shared.warnings.is_empty() {
        return;
    }
    egui::Frame::new()
        .fill(theme::WARNING_FILL)
        .stroke(egui::Stroke::new(1.0, theme::WARNING_STROKE))
        .inner_margin(6.0)
        .corner_radius(4.0)
        .show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new(Ctl::Warning.t()).strong());
                if ui.small_button(Ctl::Dismiss.t()).clicked() {
                    actions.push(Action::DismissWarnings);
                }
            });
            for w in shared.warnings {
                ui.label(RichText::new(format!("• {w}")).small());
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
            let mut still = true;
            egui::Window::new(Ctl::Controls.t())
                .id(egui::Id::unique("controls_window"))
                .open(&mut still)
                .collapsible(false)
                .default_width((ctx.content_rect().width() - 16.0).max(200.0))
                .max_height(ctx.content_rect().height() * 0.45)
                .anchor(egui::Align2::CENTER_BOTTOM, [0.0, -36.0])
                .vscroll(true)
                .show(&ctx, contents);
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

/// The Learn button: opens the guided lessons at the remembered step (key L), or closes them.
fn learn_button(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    use super::i18n::common::Common;
    let open = shared.highlight.is_some();
    if ui
        .selectable_label(open, Common::Learn.t())
        .on_hover_text(Common::LearnTip.t())
        .clicked()
    {
        actions.push(Action::ToggleLearn);
    }
}

/// The language switch: one button per language, the current one selected.
fn lang_switch(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    use super::i18n::{common::Common, Lang};
    for lang in Lang::ALL {
        if ui
            .selectable_label(shared.lang == lang, lang.code().to_uppercase())
            .on_hover_text(format!("{} — {}", lang.name(), Common::LanguageTip.t()))
            .clicked()
        {
            actions.push(Action::SetLang(lang));
        }
    }
}
