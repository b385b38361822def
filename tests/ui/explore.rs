//! The Explore tab, in both languages: a sweep from its link, a malformed one, presets and
//! cancel, the form on a phone; the form, the decimal commas of a French sweep and a best
//! point on the edge of the range.

use crate::common;
use crate::common::{french, paused, shown, shown_exactly};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use kiteloop::app::i18n::common::Common;
use kiteloop::app::i18n::explore::Ex;
use kiteloop::app::i18n::files::Files;
use kiteloop::app::i18n::{num_in, Lang};
use kiteloop::app::tabs::explore::ExploreView;
use kiteloop::app::{i18n, KiteApp};

/// The Explore tab from a link: the sweep starts at once (stepped on the page: no workers
/// natively), its rows show in the table and the status as each run finishes, the progress
/// grows, and every row equals the core's `run_point` for the same point bit for bit.
#[test]
fn a_sweep_link_runs_and_its_rows_appear_as_they_finish() {
    use kiteloop::sim::sweep::{self, SweepRow};
    // Runs of 300 s (3·10⁵ steps each): the harness's first frames, which step for ~0.1 s,
    // cannot finish the sweep, so partly done states are seen on any machine up to several
    // times faster than this one (at 60 s they sometimes were not).
    let hash = "#view=explore&vary=path.width_deg:30:50:3&directions=down,up\
                &sim.duration_s=300&sim.discard_s=20";
    let app = KiteApp::new_with_hash(hash);
    assert!(app.warnings().is_empty(), "{:?}", app.warnings());
    assert_eq!(app.tab(), "explore");
    let st = app.status_json();
    assert_eq!(st["explore"]["state"], "running");
    assert_eq!(st["explore"]["rows"].as_array().unwrap().len(), 0);
    // Few frames at build (the harness settles for up to max_steps): the sweep must still run.
    let mut h = Harness::builder()
        .with_size([1280.0, 720.0])
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    let mut seen_partial = false;
    let mut last_progress = 0.0;
    for _ in 0..400 {
        h.step();
        let st = h.state().status_json();
        let ex = &st["explore"];
        let progress = ex["progress"].as_f64().unwrap();
        assert!(
            progress >= last_progress,
            "progress fell: {last_progress} -> {progress}"
        );
        last_progress = progress;
        let n = ex["rows"].as_array().unwrap().len();
        if ex["state"] == "running" && (1..6).contains(&n) {
            // This frame drew the rows known so far (the sweep advances before drawing).
            seen_partial = true;
            assert!(h.query_by_label(&format!("Rows ({n} of 6)")).is_some());
            let first = &ex["rows"][0];
            let mean = format!("{:.3}", first["mean_traction_n"].as_f64().unwrap() / 1e3);
            assert!(
                h.query_by_label(&mean).is_some(),
                "row 0's mean {mean} not shown"
            );
            assert!(h
                .query_by_label_contains(&format!("{n} of 6 runs done on the page"))
                .is_some());
        }
        if ex["state"] == "done" {
            break;
        }
    }
    assert!(seen_partial, "never saw a partly done sweep");
    h.step();
    let app = h.state();
    let st = app.status_json();
    assert_eq!(st["explore"]["state"], "done");
    assert_eq!(st["explore"]["progress"], 1.0);
    let rows: Vec<SweepRow> = serde_json::from_value(st["explore"]["rows"].clone()).unwrap();
    assert_eq!(rows.len(), 6);
    // The same rows as the core (and so `kiteloop sweep`) computes.
    let run = app.tab_of::<ExploreView>().run.as_ref().unwrap();
    let keys = run.spec.keys();
    let points = run.spec.points(&run.base).unwrap();
    for (row, point) in rows.iter().zip(&points) {
        assert_eq!(row, &sweep::run_point(point, &keys), "row {}", row.index);
        assert!(
            row.usable(),
            "row {} crashed: {:?}",
            row.index,
            row.crash_reason
        );
    }
    assert_eq!(
        (rows[0].direction.as_str(), rows[1].direction.as_str()),
        ("down", "up")
    );
    assert_eq!(rows[4].values["path.width_deg"], 50.0);
    // The best point is named, and "Fly this" flies it on the Flight tab.
    let best = sweep::best(&rows, sweep::Metric::Mean).unwrap().clone();
    assert!(h
        .query_by_label_contains("Best: figure width (side to side) = ")
        .is_some());
    // The text layer reads the same best point and the sweep's progress.
    let c = h.state().access().content().expect("the layer was built");
    let line = |id: &str| c.readouts.iter().find(|r| r.id == id).map(|r| r.line());
    let best_line = line("best").expect("a best-point readout");
    assert!(
        best_line.starts_with("Best point: figure width (side to side) = "),
        "{best_line}"
    );
    assert!(
        line("sweep").is_some_and(|l| l.contains("6 runs")),
        "{:?}",
        line("sweep")
    );
    h.get_by_label("Fly this").click();
    h.run_steps(2);
    let app = h.state();
    assert_eq!(app.tab(), "flight");
    assert_eq!(app.params().path.width_deg, best.values["path.width_deg"]);
    assert_eq!(app.params().path.direction.as_str(), best.direction);
    // The rest as the user had them (the link's run length), not the sweep's.
    assert_eq!(app.params().sim.duration_s, 300.0);
}

#[test]
fn a_malformed_vary_link_is_named_in_the_warnings_and_starts_no_sweep() {
    for (hash, names) in [
        (
            "#view=explore&vary=path.width_deg:30:50:1",
            "N = 1 points; allowed 2 to 200",
        ),
        (
            "#vary=path.widht_deg:30:50:3",
            "did you mean path.width_deg?",
        ),
        (
            "#view=explore&vary=path.width_deg:30:500:3",
            "path.width_deg = 500 (the sweep's last value): out of range; allowed (0, 120] deg",
        ),
        (
            "#view=explore&vary=path.width_deg:30:50:3&directions=sideways",
            "\"sideways\"",
        ),
    ] {
        let app = KiteApp::new_with_hash(hash);
        let w = app.warnings().join("\n");
        assert!(
            w.contains(names) && w.contains("no sweep started"),
            "{hash}: {w}"
        );
        assert_eq!(app.status_json()["explore"]["state"], "idle", "{hash}");
    }
}

#[test]
fn key_e_opens_explore_where_a_preset_runs_and_cancel_stops_it() {
    let mut h = paused("");
    h.key_press(egui::Key::E);
    h.run();
    assert_eq!(h.state().tab(), "explore");
    // No sweep yet: the link names the tab only.
    assert_eq!(h.state().permalink(), "view=explore");
    h.get_by_label("Figure size").click();
    h.run_steps(2);
    let st = h.state().status_json();
    assert_eq!(st["explore"]["state"], "running");
    let run = h.state().tab_of::<ExploreView>().run.as_ref().unwrap();
    assert_eq!(run.counts().1, 9 * 5 * 2);
    assert_eq!(
        run.base.sim.duration_s,
        kiteloop::sim::sweep::QUICK_DURATION_S
    );
    let link = h.state().permalink().to_string();
    assert!(
        link.starts_with("view=explore&vary=path.width_deg:20:60:9&vary=path.height_deg:5:25:5"),
        "{link}"
    );
    // The link runs the same sweep again.
    let again = KiteApp::new_with_hash(&link);
    assert_eq!(
        again.tab_of::<ExploreView>().run.as_ref().unwrap().spec,
        run.spec
    );
    h.get_all_by_label("Cancel").next().unwrap().click();
    h.run_steps(2);
    assert_eq!(h.state().status_json()["explore"]["state"], "cancelled");
    // A two-key sweep draws a heat map, with its choice of direction.
    assert!(h.query_by_label("heat map of").is_some());
    assert!(
        h.query_all_by_label("up-loops").count() >= 2,
        "form and heat map"
    );
}

#[test]
fn on_a_phone_the_explore_form_is_behind_the_controls_toggle() {
    let mut h = crate::common::paused_at("#view=explore", [390.0, 844.0]);
    assert_eq!(h.state().tab(), "explore");
    assert!(
        h.query_by_label("Controller gains").is_none(),
        "form hidden on a phone"
    );
    h.get_by_label("Controls").click();
    h.run();
    h.get_by_label("Controller gains").click();
    h.run_steps(2);
    let run = h.state().tab_of::<ExploreView>().run.as_ref().unwrap();
    assert_eq!(run.counts().1, 5 * 4 * 2);
    assert_eq!(run.spec.keys(), ["controller.kp", "controller.kd"]);
    assert_eq!(h.state().status_json()["explore"]["state"], "running");
}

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

/// Lesson 6's bold "Best:" line names the map on screen: with the heat map on either
/// direction, the best named above it is that direction's, in both languages (a best
/// over every row named the up-loops' map above the down-loops' shown).
#[test]
fn the_best_line_follows_the_heat_map_shown() {
    use kiteloop::app::Action;
    let hash = "#view=explore&vary=path.width_deg:40:60:2&vary=path.height_deg:10:15:2\
                &directions=down,up&sim.duration_s=30&sim.discard_s=10";
    for lang in Lang::ALL {
        let mut app = KiteApp::new_with_hash(hash);
        app.set_running(false);
        app.push_action(Action::SetLang(lang));
        let mut h = Harness::builder()
            .with_size([1280.0, 720.0])
            .with_max_steps(1)
            .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
        for _ in 0..4000 {
            if h.state().status_json()["explore"]["state"] == "done" {
                break;
            }
            h.step();
        }
        h.step();
        assert_eq!(h.state().status_json()["explore"]["state"], "done");
        for d in [Common::DirUp, Common::DirDown] {
            let words = d.text_in(lang);
            // The heat map's choice: on the row of its "heat map of".
            let row = h.get_by_label(Ex::HeatOf.text_in(lang)).rect().center().y;
            h.get_all_by_label(words)
                .find(|n| (n.rect().center().y - row).abs() < 4.0)
                .unwrap_or_else(|| panic!("{lang:?}: no {words} beside the heat map"))
                .click();
            h.step();
            h.step();
            let best = Ex::Best.text_in(lang).replace("{best}", "");
            let line = crate::common::texts(&h)
                .into_iter()
                .find(|l| l.starts_with(&best))
                .unwrap_or_else(|| panic!("{lang:?}: no «{best}» line"));
            assert!(line.contains(words), "{lang:?} map {words}: «{line}»");
            // The text layer reads the same best point.
            let content = h.state().a11y_content();
            let read = content.readouts.iter().find(|r| r.id == "best").unwrap();
            assert!(read.value.contains(words), "{lang:?}: «{}»", read.value);
        }
    }
    i18n::set_lang(Lang::En);
}
