//! UI tests of the Explore tab in French, headless with egui_kittest: its labels come from
//! the catalogue, none of its always-drawn English labels is left, and its numbers carry a
//! decimal comma.

use crate::common;
use crate::common::french;
use crate::common::{shown, shown_exactly};

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use kiteloop::app::i18n::{self, common::Common, explore::Ex, files::Files, num_in, Lang};
use kiteloop::app::KiteApp;

/// The French page of `hash` once its sweep is done (within `steps` frames), one frame
/// later.
fn finished(hash: &str, steps: usize) -> Harness<'static, KiteApp> {
    let mut h = french(hash);
    for _ in 0..steps {
        if h.state().status_json()["explore"]["state"] == "done" {
            break;
        }
        h.step();
    }
    h.step();
    assert_eq!(h.state().status_json()["explore"]["state"], "done");
    h
}

/// The messages always drawn on the Explore tab before a sweep ran (on a wide screen).
const ALWAYS: [Ex; 15] = [
    Ex::Heading,
    Ex::Sweep,
    Ex::Presets,
    Ex::PresetSize,
    Ex::PresetGains,
    Ex::FirstKey,
    Ex::From,
    Ex::SecondKey,
    Ex::Directions,
    Ex::Models,
    Ex::EachRun,
    Ex::Discarding,
    Ex::Run,
    Ex::Cancel,
    Ex::Intro,
];

#[test]
fn the_explore_form_is_in_french() {
    let h = french("#view=explore");
    assert_eq!(h.state().status_json()["lang"], "fr");
    h.get_by_label("Lancer le balayage");
    for m in ALWAYS {
        let (en, fr) = (m.text_in(Lang::En), m.text_in(Lang::Fr));
        assert!(shown_exactly(&h, fr), "{m:?}: {fr:?} not shown");
        if en != fr {
            assert!(!shown_exactly(&h, en), "{m:?}: English {en:?} still shown");
        }
    }
    for d in [Common::DirDown, Common::DirUp] {
        assert!(shown_exactly(&h, d.text_in(Lang::Fr)), "{d:?}");
        assert!(!shown_exactly(&h, d.text_in(Lang::En)), "{d:?}");
    }
    // The run length's sentence: "{rows} vols de 30 s chacun (…)".
    assert!(shown(&h, "18 vols de 30 s chacun"));
    i18n::set_lang(Lang::En);
}

/// A finished sweep in French: its progress, rows and best point use decimal commas, and
/// its buttons are French.
#[test]
fn a_french_sweep_shows_decimal_commas() {
    let hash = "#view=explore&vary=path.width_deg:30:50:2&directions=down\
                &sim.duration_s=30&sim.discard_s=10";
    let h = finished(hash, 2000);
    let st = h.state().status_json();
    let rows = Ex::Rows.text_in(Lang::Fr);
    let rows = i18n::fill(rows, &[("known", &2), ("all", &2)]);
    h.get_by_label(&rows);
    let mean_n = st["explore"]["rows"][0]["mean_traction_n"]
        .as_f64()
        .unwrap();
    let mean = num_in(Lang::Fr, mean_n / 1e3, 3);
    assert!(mean.contains(','), "{mean}");
    h.get_by_label(&mean);
    assert!(shown(
        &h,
        "Meilleur : largeur de la figure (d'un bord à l'autre) = "
    ));
    assert!(shown(&h, " vols terminés en ") && shown(&h, ","));
    for m in [Ex::ExportCsv, Ex::ExportJson, Ex::FlyThis] {
        h.get_by_label(m.text_in(Lang::Fr));
        assert!(h.query_by_label(m.text_in(Lang::En)).is_none(), "{m:?}");
    }
    // The tab's "Copy link" and the top bar's.
    assert_eq!(
        h.query_all_by_label(Files::CopyLink.text_in(Lang::Fr))
            .count(),
        2
    );
    assert_eq!(h.query_all_by_label("Copy link").count(), 0);
    i18n::set_lang(Lang::En);
}

#[test]
fn every_explore_and_files_character_has_a_glyph() {
    let mut text = String::new();
    for lang in Lang::ALL {
        for m in Ex::ALL {
            text += m.text_in(lang);
        }
        for m in Files::ALL {
            text += m.text_in(lang);
        }
    }
    let missing = common::missing_glyphs(&text);
    assert!(missing.is_empty(), "no glyph for {missing:?}");
}

/// A best point at the last value of its key says it is on the edge of the range swept;
/// the line plots have the Flight plots' zoom toggle.
#[test]
fn a_best_point_on_the_edge_says_so() {
    let hash = "#view=explore&vary=path.width_deg:30:50:3&directions=down\
                &sim.duration_s=30&sim.discard_s=10";
    let h = finished(hash, 3000);
    let st = h.state().status_json();
    let rows = st["explore"]["rows"].as_array().unwrap();
    let best = rows
        .iter()
        .max_by(|a, b| {
            let m = |r: &serde_json::Value| r["mean_traction_n"].as_f64().unwrap();
            m(a).total_cmp(&m(b))
        })
        .unwrap();
    let width = best["values"]["path.width_deg"].as_f64().unwrap();
    let edge =
        "Au bord de la plage balayée (largeur de la figure (d'un bord à l'autre)\u{a0}: la plus";
    assert_eq!(shown(&h, edge), width != 40.0, "best at {width}");
    if width == 50.0 {
        assert!(shown(&h, "la plus grande valeur essayée)"));
    }
    h.get_by_label(kiteloop::app::i18n::flight::Fl::Zoom.text_in(Lang::Fr));
    i18n::set_lang(Lang::En);
}
