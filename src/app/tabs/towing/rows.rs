//! The polar's points as a table under the diagram: the keyboard's way to every point (each
//! number is a button that flies it), and "no flight" in words where nothing flew.

use super::polar_plot;
use crate::app::control::Control;
use crate::app::i18n::common::Common;
use crate::app::i18n::kn;
use crate::app::i18n::num;
use crate::app::i18n::towing::Tw;
use crate::app::tab::Action;
use crate::sim::polar::PolarRow;
use crate::sim::Direction;
use egui::Ui;

/// The polar's points as a table; each number is a button that flies it (the keyboard's
/// way to a point of the diagram).
pub(super) fn table(
    ui: &mut Ui,
    rows: &[PolarRow],
    best_key: Option<&'static str>,
    actions: &mut Vec<Action>,
) {
    if rows.is_empty() {
        return;
    }
    egui::CollapsingHeader::new(Tw::Rows.t())
        .id_salt("towing_rows")
        .default_open(false)
        .show(ui, |ui| {
            egui::Grid::new("towing_rows_grid")
                .striped(true)
                .num_columns(if best_key.is_some() { 6 } else { 5 })
                .show(ui, |ui| {
                    ui.strong(format!("{} (°)", Tw::ColAngle.t()));
                    for d in [Common::DirDown, Common::DirUp] {
                        ui.strong(Tw::ColForward.fill(&[("dir", &d)]));
                    }
                    if best_key.is_some() {
                        ui.strong(Tw::ColPlace.t());
                    }
                    ui.strong(Tw::ColLoops.t());
                    let limit = rows
                        .first()
                        .map_or(String::new(), |r| num(r.tracking_limit_m, 1));
                    ui.strong(Tw::ColTracking.t())
                        .on_hover_text(Tw::ColTrackingTip.fill(&[("limit", &limit)]));
                    ui.end_row();
                    let mut angles: Vec<f64> = rows.iter().map(|r| r.wind_angle_deg).collect();
                    angles.dedup();
                    for a in angles {
                        ui.label(num(a, 0));
                        let of = |d: Direction| {
                            rows.iter()
                                .find(|r| r.wind_angle_deg == a && r.direction == d)
                        };
                        for d in [Direction::Down, Direction::Up] {
                            match of(d) {
                                Some(r) if r.flew => {
                                    let f = num(r.forward_mean_n.unwrap_or_default() / 1e3, 3);
                                    if ui.button(f).on_hover_text(Tw::FlyTip.t()).clicked() {
                                        actions.push(polar_plot::fly(r, best_key));
                                    }
                                }
                                Some(_) => {
                                    ui.label(Tw::NoFlight.t());
                                }
                                None => {
                                    ui.label("–");
                                }
                            }
                        }
                        if best_key.is_some() {
                            let o = |d| {
                                of(d)
                                    .and_then(|r| r.placement)
                                    .map_or("–".into(), |x| num(x, 0))
                            };
                            ui.label(format!("{} / {}", o(Direction::Down), o(Direction::Up)));
                        }
                        // Of the run each number came from (a row that did not fly: "–").
                        let flown = |d, f: &dyn Fn(&PolarRow) -> String| {
                            of(d).filter(|r| r.flew).map_or("–".into(), f)
                        };
                        let loops = |r: &PolarRow| r.loops.to_string();
                        let track =
                            |r: &PolarRow| r.tracking_rms_m.map_or("–".into(), |x| num(x, 2));
                        for f in [&loops as &dyn Fn(&PolarRow) -> String, &track] {
                            ui.label(format!(
                                "{} / {}",
                                flown(Direction::Down, f),
                                flown(Direction::Up, f)
                            ));
                        }
                        ui.end_row();
                    }
                });
        });
}

/// One row's words: "30°, down-loops: 0.786 kN forward" (or "no flight").
fn row_text(r: &PolarRow) -> String {
    let dir = Common::direction(r.direction).t();
    let pull = match (r.flew, r.forward_mean_n) {
        (true, Some(f)) => Tw::RowForward.fill(&[("kn", &kn(f))]),
        _ => Tw::NoFlight.t().to_string(),
    };
    Tw::RowText.fill(&[
        ("deg", &num(r.wind_angle_deg, 0)),
        ("dir", &dir),
        ("pull", &pull),
    ])
}

/// The polar's points as one readout of the text layer (what the table shows).
pub(super) fn readout(rows: &[PolarRow]) -> Option<String> {
    (!rows.is_empty()).then(|| rows.iter().map(row_text).collect::<Vec<_>>().join("; "))
}

/// A button per point that flew, flying it (the table's numbers, in the text layer).
pub(super) fn controls(rows: &[PolarRow], best_key: Option<&'static str>) -> Vec<Control> {
    rows.iter()
        .filter(|r| r.flew)
        .map(|r| {
            let id = format!("towing-fly-{}", r.index);
            Control::button(
                id,
                row_text(r),
                Tw::FlyTip.t().into(),
                polar_plot::fly(r, best_key),
            )
        })
        .collect()
}
