//! The pieces of the window around the views: the top bar (tabs, the view's buttons, time
//! controls, file and style buttons), the status bar, the warnings banner, and the panel
//! frames every view uses.

use super::registry::Registry;
use super::sentence::sentence;
use crate::app::control::Control;
use crate::app::i18n::{controls::Ctl, num};
use crate::app::shell::import_export::ImportExport;
use crate::app::tab::{Action, Shared, PROJECTOR_ZOOM};
use crate::app::widgets::control_sets::reset_all_control;
use crate::app::widgets::controls::time_controls;
use crate::app::widgets::theme;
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
                reset_all_control().show(ui, actions);
                import_export.buttons(ui, actions);
                if !embed {
                    style_buttons(ui, shared, actions);
                }
            });
        } else {
            ui.separator();
        }
        time_controls(ui, shared, actions, compact);
        if !compact {
            for c in super::class_log::bar_controls(shared, tabs) {
                c.show(ui, actions);
            }
        }
        if !shared.narrow {
            ui.separator();
            import_export.buttons(ui, actions);
            if !embed {
                style_buttons(ui, shared, actions);
            }
        }
    });
    ui.add_space(2.0);
}

/// The tabs as controls, the showing one pressed (the top bar adds a running job's
/// progress to its label).
pub fn tab_controls(shared: &Shared, tabs: &Registry) -> Vec<Control> {
    tabs.shown()
        .map(|t| {
            let label = t.label(shared.narrow);
            let label = match t.progress() {
                Some(p) => Ctl::Progress.fill(&[("label", &label), ("pct", &num(p * 100.0, 0))]),
                None => label.to_string(),
            };
            Control::toggle(
                format!("tab-{}", t.key()),
                label,
                t.tooltip().into(),
                shared.tab == t.key(),
                Action::SetTab(t.key()),
            )
        })
        .collect()
}

/// A button per tab (a running job's with its progress).
fn tab_buttons(ui: &mut Ui, shared: &Shared, tabs: &Registry, actions: &mut Vec<Action>) {
    for c in tab_controls(shared, tabs) {
        c.show(ui, actions);
    }
}

/// The page's own settings, remembered by the browser: the languages, the theme, large
/// text, and the list of shortcuts.
pub fn style_controls(shared: &Shared) -> Vec<Control> {
    use crate::app::i18n::{common::Common, Lang};
    let mut out: Vec<Control> = Lang::ALL
        .into_iter()
        .map(|lang| {
            Control::toggle(
                format!("lang-{}", lang.code()),
                lang.code().to_uppercase(),
                format!("{} — {}", lang.name(), Common::LanguageTip.t()),
                shared.lang == lang,
                Action::SetLang(lang),
            )
        })
        .collect();
    let theme = if shared.dark {
        Ctl::LightTheme
    } else {
        Ctl::DarkTheme
    };
    let zoom = num(f64::from(PROJECTOR_ZOOM), 1);
    out.extend([
        Control::button(
            "theme",
            theme.t().into(),
            Ctl::ThemeTip.t().into(),
            Action::SetDark(!shared.dark),
        ),
        Control::toggle(
            "large-text",
            Ctl::LargeText.t().into(),
            Ctl::LargeTextTip.fill(&[("zoom", &zoom)]),
            shared.projector,
            Action::SetProjector(!shared.projector),
        ),
        Control::button(
            "shortcuts",
            Ctl::KeysButton.t().into(),
            Ctl::KeysTip.t().into(),
            Action::ShowShortcuts(true),
        ),
    ]);
    out
}

/// Theme, text size and language (remembered by the browser).
fn style_buttons(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    for c in style_controls(shared) {
        c.show(ui, actions);
    }
}

/// The status sentence, the speed and rates, and the last message; embedded in a small
/// frame, the sentence alone on one line (cut, whole on hover) and the message.
pub fn status_bar(ui: &mut Ui, shared: &Shared, embed: bool, actions: &mut Vec<Action>) {
    super::challenge::card(ui, shared, actions);
    if !shared.class.locks.is_empty() {
        let names: Vec<String> = shared.class.locks.iter().map(|l| lock_name(l)).collect();
        let line = crate::app::i18n::classroom::Cr::LocksLine.fill(&[("names", &names.join(", "))]);
        ui.label(RichText::new(line).weak());
    }
    let col = if shared.run.crashed().is_some() {
        theme::ink(theme::CRASH)
    } else {
        ui.visuals().text_color()
    };
    let said = sentence(shared.run, shared.running, shared.stopped_by);
    let speed = Ctl::StatusSpeed.fill(&[
        (
            "speed",
            &crate::app::widgets::control_sets::speed_label(shared.speed),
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

/// A lock's name in words: a parameter's plain name, or its group's heading.
fn lock_name(lock: &str) -> String {
    match crate::app::i18n::params::param_text(lock) {
        Some(t) => t.name.to_string(),
        None => lock.to_string(),
    }
}

/// The Learn toggle: opens the guided lessons at the remembered step (key L), or closes
/// them.
pub fn learn_control(shared: &Shared) -> Control {
    use crate::app::i18n::common::Common;
    Control::toggle(
        "learn",
        Common::Learn.t().into(),
        Common::LearnTip.t().into(),
        shared.highlight.is_some(),
        Action::ToggleLearn,
    )
}

fn learn_button(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    learn_control(shared).show(ui, actions);
}
