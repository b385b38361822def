//! The pieces of the window around the views: the top bar (tabs, the view's buttons, time
//! controls, file and style buttons), the status bar, the warnings banner, and the panel
//! frames every view uses.

use super::registry::Registry;
use crate::app::i18n::{controls::Ctl, num};
use crate::app::shell::import_export::ImportExport;
use crate::app::shell::status::sentence;
use crate::app::widgets::controls::time_controls;
use crate::app::widgets::theme;
use crate::app::{Action, Shared, PROJECTOR_ZOOM};
use egui::{RichText, Ui};

/// The top bar: the tabs (the study's with its progress), the current view's buttons, the
/// time controls, and the file and style buttons (in a "More" menu on a phone).
pub fn top_bar(
    ui: &mut Ui,
    shared: &Shared,
    tabs: &mut Registry,
    import_export: &mut ImportExport,
    embed: bool,
    actions: &mut Vec<Action>,
) {
    ui.add_space(2.0);
    // Embedded in a small frame of a course page, every line of bar is taken from the view:
    // the tabs and Learn share one menu there, and the host page names the app.
    let compact = embed && shared.narrow;
    ui.horizontal_wrapped(|ui| {
        if compact {
            ui.menu_button(format!("{} …", tabs.current().label(true)), |ui| {
                tab_buttons(ui, shared, tabs, actions);
                learn_button(ui, shared, actions);
            });
        } else {
            ui.heading(RichText::new("kiteloop").strong());
            tab_buttons(ui, shared, tabs, actions);
            learn_button(ui, shared, actions);
        }
        tabs.current_mut().top_bar(ui, shared, actions);
        if shared.narrow {
            ui.menu_button(Ctl::More.t(), |ui| {
                if compact {
                    crate::app::widgets::controls::step_restart(ui, shared, actions);
                }
                crate::app::widgets::controls::reset_all_button(ui, actions);
                import_export.buttons(ui, shared, actions);
                if !embed {
                    style_buttons(ui, shared, actions);
                }
            });
        } else {
            ui.separator();
        }
        time_controls(ui, shared, actions, compact);
        if !shared.narrow {
            ui.separator();
            import_export.buttons(ui, shared, actions);
            if !embed {
                style_buttons(ui, shared, actions);
            }
        }
    });
    ui.add_space(2.0);
}

/// A button per tab (the study's with its progress).
fn tab_buttons(ui: &mut Ui, shared: &Shared, tabs: &Registry, actions: &mut Vec<Action>) {
    for t in tabs.iter() {
        let label = t.label(shared.narrow);
        let text = match t.progress() {
            Some(p) => Ctl::Progress.fill(&[("label", &label), ("pct", &num(p * 100.0, 0))]),
            None => label.to_string(),
        };
        if ui
            .selectable_label(shared.tab == t.key(), text)
            .on_hover_text(t.tooltip())
            .clicked()
        {
            actions.push(Action::SetTab(t.key()));
        }
    }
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

/// The status sentence, the speed and rates, and the last message; embedded in a small
/// frame, the sentence alone on one line (cut, whole on hover) and the message.
pub fn status_bar(ui: &mut Ui, shared: &Shared, embed: bool) {
    let col = if shared.run.crashed().is_some() {
        theme::ink(theme::CRASH)
    } else {
        ui.visuals().text_color()
    };
    let said = sentence(shared.run, shared.running);
    let speed = Ctl::StatusSpeed.fill(&[
        (
            "speed",
            &crate::app::widgets::controls::speed_label(shared.speed),
        ),
        ("rate", &num(shared.meter.sim_rate_x, 0)),
        ("fps", &num(shared.meter.fps, 0)),
    ]);
    if embed && shared.narrow {
        let text = match shared.message {
            Some(m) => RichText::new(m).color(theme::ink(theme::MESSAGE)),
            None => RichText::new(&said).color(col),
        };
        ui.add(egui::Label::new(text).truncate())
            .on_hover_text(format!("{said}\n{speed}"));
        return;
    }
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(said).color(col));
        ui.separator();
        ui.label(RichText::new(speed).weak());
        if let Some(m) = shared.message {
            ui.separator();
            ui.label(RichText::new(m).color(theme::ink(theme::MESSAGE)));
        }
    });
}

/// The Learn button: opens the guided lessons at the remembered step (key L), or closes them.
fn learn_button(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    use crate::app::i18n::common::Common;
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
    use crate::app::i18n::{common::Common, Lang};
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
