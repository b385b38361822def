//! The real wind on the page, in both languages: the wind at the kite in the status, the
//! Flight tab's wind plot (its two lines and their key) and the text layer's readout.

use crate::common::{paused_at, shown};
use kiteloop::app::i18n::access::Ax;
use kiteloop::app::i18n::flight::Fl;
use kiteloop::app::i18n::Lang;
use kiteloop::app::tabs::flight::KEY;
use kiteloop::app::{Action, KiteApp};

const GUSTY: &str = "wind.turbulence_intensity=0.15&wind.seed=4";

fn speed_at_kite(app: &KiteApp) -> f64 {
    app.status_json()["wind"]["speed_at_kite_m_s"]
        .as_f64()
        .expect("wind.speed_at_kite_m_s")
}

/// The status gives the true wind at the kite, and in gusts it moves by more than the
/// kite's climb and fall through the profile would move it.
#[test]
fn the_status_follows_the_gusty_wind_at_the_kite() {
    let mut app = KiteApp::new_with_hash(GUSTY);
    app.set_running(false);
    let mut seen = Vec::new();
    for _ in 0..60 {
        app.advance_live(1000);
        seen.push(speed_at_kite(&app));
    }
    let lo = seen.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = seen.iter().copied().fold(0.0, f64::max);
    assert!(lo > 3.0 && hi < 12.0 && hi - lo > 1.5, "{lo}–{hi} m/s");
    let mut steady = KiteApp::default();
    steady.set_running(false);
    steady.advance_live(5000);
    let w = speed_at_kite(&steady);
    assert!((5.0..8.0).contains(&w), "steady {w} m/s");
}

/// The wind plot draws the true wind at the kite beside the apparent wind with a key naming
/// both, and the text layer reads the wind at the kite, in the page's language.
#[test]
fn the_wind_plot_and_its_readout_speak_both_languages() {
    for lang in Lang::ALL {
        let mut h = paused_at(GUSTY, [1280.0, 720.0]);
        h.state_mut().advance_live(3000);
        h.state_mut().push_action(Action::SetLang(lang));
        h.state_mut().push_action(Action::Press {
            tab: KEY,
            id: "second",
            arg: 1.into(),
        });
        h.run();
        h.run();
        let title = Fl::WindTitle.text_in(lang).split(',').next().unwrap();
        for text in [
            title,
            Fl::WindAtKiteName.text_in(lang),
            Fl::ApparentWindName.text_in(lang),
        ] {
            assert!(shown(&h, text), "{text:?} ({lang:?})");
        }
        let c = h.state().a11y_content();
        let r = c
            .readouts
            .iter()
            .find(|r| r.id == "wind-at-kite")
            .expect("the wind readout");
        assert_eq!(r.label, Ax::WindAtKite.text_in(lang));
        let v = speed_at_kite(h.state());
        let written = kiteloop::app::i18n::num(v, 1);
        assert!(
            r.value.contains(&written) && r.value.ends_with("m/s"),
            "{}",
            r.value
        );
    }
}
