//! The text layer's controls, in groups: each group is the same table of [`Control`]s that
//! egui draws (nothing here names a control anew), in the page's order. Play, the two
//! directions and the first slider come first, so a keyboard reaches the first slider in a
//! few Tab stops.

use super::content::Group;
use super::View;
use crate::app::control::Control;
use crate::app::i18n::access::Ax;
use crate::app::i18n::controls::Ctl;
use crate::app::i18n::files::Files;
use crate::app::i18n::log::Lg;
use crate::app::shell::class_log;
use crate::app::shell::layout;
use crate::app::shell::learn;
use crate::app::tab::Action;
use crate::app::widgets::control_sets::{
    case_controls, direction_controls, gust_now_control, key_controls, model_controls,
    play_control, reset_all_control, restart_control, seed_control, speed_controls, step_control,
};
use crate::app::widgets::crash_help::back_to_good_control;
use crate::app::widgets::sliders::{
    main_control, size_control, CONTROLLER_SLIDERS, POSITION_SLIDERS, SHAPE_SLIDERS, WIND_SLIDERS,
};

/// The layer's own part that lists every parameter.
pub const ADVANCED: &str = "advanced";

fn group(id: &'static str, label: impl Into<String>, controls: Vec<Control>) -> Group {
    Group {
        id,
        label: label.into(),
        controls,
    }
}

/// Every group with controls now; `expanded` names the layer's own parts open, `sound`
/// whether the traction sounds.
pub fn groups(view: &View, expanded: &[&str], sound: bool) -> Vec<Group> {
    let s = &view.shared;
    let p = s.params;
    let current = view.tabs.current();
    let directions = if current.chooses_direction() {
        direction_controls(p)
    } else {
        Vec::new()
    };
    let mut all = vec![
        group("play", Ax::Time.t(), vec![play_control(s)]),
        group("direction", Ax::DirectionGroup.t(), directions),
        group("sliders", Ax::SlidersGroup.t(), sliders(view)),
        group(
            "autopilot",
            Ctl::Autopilot.t(),
            slider_table(view, CONTROLLER_SLIDERS),
        ),
        group("time", Ax::RunGroup.t(), time(view)),
        group("model", Ax::ModelGroup.t(), model_controls(p)),
        group("cases", Ax::CasesGroup.t(), case_controls(p)),
        group("tabs", Ax::TabsGroup.t(), tabs(view)),
        group("tab", current.label(false), current.own_controls(s)),
        group("log", Lg::Title.t(), log(view)),
        group(
            "challenge",
            crate::app::i18n::classroom::Cr::Heading.t(),
            crate::app::shell::challenge::controls(s),
        ),
        group("lesson", Ax::Lesson.t(), lesson(view)),
        group("more", Ax::MoreGroup.t(), more(view, expanded, sound)),
        group("import", Files::ImportTitle.t(), view.import_dialog.clone()),
    ];
    if expanded.contains(&ADVANCED) {
        all.push(group(ADVANCED, Ctl::Advanced.t(), key_controls(p)));
    }
    all.retain(|g| !g.controls.is_empty());
    all
}

/// The figure's size and position, its shape, the wind and the ship: the panel's sliders.
fn sliders(view: &View) -> Vec<Control> {
    let mut out = vec![size_control(view.shared.params.path.width_deg)];
    for table in [POSITION_SLIDERS, SHAPE_SLIDERS, WIND_SLIDERS] {
        out.extend(slider_table(view, table));
    }
    out.push(seed_control(view.shared.params));
    let crashed = view.shared.run.crashed().is_some();
    out.push(gust_now_control(view.shared.params, crashed));
    out
}

fn slider_table(view: &View, table: &[crate::app::widgets::sliders::MainSlider]) -> Vec<Control> {
    table
        .iter()
        .filter_map(|m| main_control(view.shared.params, m))
        .collect()
}

/// Step, Restart, the crash card's way out while crashed, and the speeds.
fn time(view: &View) -> Vec<Control> {
    let s = &view.shared;
    let mut out = vec![step_control(s), restart_control()];
    if s.run.crashed().is_some() {
        out.push(back_to_good_control());
    }
    out.extend(speed_controls(s));
    out
}

/// The class log's: "Add this run", its window's toggle and, while open, its buttons.
fn log(view: &View) -> Vec<Control> {
    let mut out = class_log::bar_controls(&view.shared, view.tabs);
    out.extend(class_log::window_controls(&view.shared));
    out
}

/// The tabs and Learn.
fn tabs(view: &View) -> Vec<Control> {
    let mut out = layout::tab_controls(&view.shared, view.tabs);
    out.push(layout::learn_control(&view.shared));
    out
}

/// The open lesson's buttons, as its panel draws them.
fn lesson(view: &View) -> Vec<Control> {
    view.lesson.map_or_else(Vec::new, |step| {
        learn::controls(step, view.answer.is_some())
    })
}

/// The top bar's files and settings, the sound, Reset All and the list of every parameter.
fn more(view: &View, expanded: &[&str], sound: bool) -> Vec<Control> {
    let (copy, exports, import) = view.files.clone();
    let mut out = vec![copy];
    out.extend(exports);
    out.push(import);
    out.extend(layout::style_controls(&view.shared));
    out.push(Control::toggle(
        "sound",
        Ax::Sound.t().into(),
        Ax::SoundHelp.t().into(),
        sound,
        Action::ToggleSound,
    ));
    out.push(reset_all_control());
    out.push(Control::expander(
        ADVANCED,
        Ctl::Advanced.t().into(),
        Ctl::AdvancedNote.t().into(),
        expanded.contains(&ADVANCED),
    ));
    out
}
