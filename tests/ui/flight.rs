//! The Flight tab's own controls, in both languages: its view's switches and the plots'
//! choices answer the same presses from either layer (egui's widget or the text layer's
//! button), and their names follow the page's language.

use crate::common::{paused_at, shown};
use egui_kittest::kittest::Queryable;
use kiteloop::app::i18n::flight::Fl;
use kiteloop::app::i18n::Lang;
use kiteloop::app::tabs::flight::{FlightView, KEY};
use kiteloop::app::{Action, KiteApp};

/// Press the text layer's control `id` as a screen reader would.
fn press(app: &mut KiteApp, id: &str) {
    let c = app.a11y_content();
    let control = c
        .control(id)
        .unwrap_or_else(|| panic!("no {id}: {:?}", c.control_ids()));
    let a = control.action(None, app.params()).expect("an action");
    app.push_action(a);
    app.apply_actions(&egui::Context::default());
}

#[test]
fn the_view_s_switches_and_the_plot_choices_answer_the_text_layer() {
    let mut app = KiteApp::default();
    assert!(!app.tab_of::<FlightView>().show_forces);
    press(&mut app, &format!("{KEY}-forces"));
    assert!(
        app.tab_of::<FlightView>().show_forces,
        "the force arrows from the text layer"
    );
    press(&mut app, &format!("{KEY}-forces"));
    assert!(!app.tab_of::<FlightView>().show_forces, "and off again");
    press(&mut app, &format!("{KEY}-theory"));
    assert!(app.tab_of::<FlightView>().plots.theory);
    press(&mut app, &format!("{KEY}-second-2"));
    let c = app.a11y_content();
    let roll = c.control(&format!("{KEY}-second-2")).unwrap();
    assert!(roll.pressed(), "the second plot's choice shows pressed");
    assert!(!c.control(&format!("{KEY}-second-0")).unwrap().pressed());
}

#[test]
fn the_force_arrows_switch_is_one_control_drawn_on_the_view_and_in_french() {
    for lang in Lang::ALL {
        let mut h = paused_at("", [1280.0, 720.0]);
        h.state_mut().push_action(Action::SetLang(lang));
        h.run();
        h.run();
        let name = Fl::Forces.text_in(lang);
        assert!(shown(&h, name), "{name:?} on the view ({lang:?})");
        h.get_by_label(name).click();
        h.run();
        assert!(
            h.state().tab_of::<FlightView>().show_forces,
            "the view's switch ({lang:?})"
        );
        let c = h.state().a11y_content();
        let twin = c.control(&format!("{KEY}-forces")).unwrap();
        assert_eq!(twin.label, name, "one name in both layers");
        assert!(twin.pressed());
    }
}
