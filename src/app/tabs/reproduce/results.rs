//! The finished study drawn: Table 4 beside the simulation, the findings, the phase curves
//! and the flown paths on the sphere.

use super::*;
use crate::app::i18n::common::Common;

pub(super) fn results_table(ui: &mut Ui, r: &StudyResult) {
    ui.label(Rp::TableIntro.t());
    ui.label(Rp::TableCells.fill(&[("pct", &crate::app::i18n::numbers::value(WITHIN_PCT))]));
    egui::ScrollArea::horizontal()
        .id_salt("table4_scroll")
        .show(ui, |ui| {
            // The headers and the cases wrap, so that the table keeps its last column, the
            // DEL, in a laptop's width in French too (its headers are the longer).
            egui::Grid::new("table4")
                .striped(true)
                .spacing([10.0, 4.0])
                .show(ui, |ui| {
                    for h in [
                        Rp::ColCase.t(),
                        Fl::RowMean.t(),
                        Fl::RowMax.t(),
                        Fl::RowMin.t(),
                        Fl::RowAmplitude.t(),
                        Fl::RowAmplitudePct.t(),
                        Rp::ColHdMean.t(),
                        Fl::RowPeriod.t(),
                        Rp::ColLoops.t(),
                        Rp::ColDel.t(),
                    ] {
                        wrapped(ui, RichText::new(h).strong(), 96.0);
                    }
                    ui.end_row();
                    for c in &r.comparison {
                        let Some(run) = r.run(&c.case, &c.direction, "seed") else {
                            continue;
                        };
                        let hd = r.run(&c.case, &c.direction, "houska-diehl");
                        let p = &c.published;
                        wrapped(ui, RichText::new(case_row(&c.case, &c.direction)), 170.0);
                        let cell = |ui: &mut Ui, published: f64, sim: f64, dev: f64| {
                            ui.label(Rp::Cell.fill(&[
                                ("published", &num(published, 3)),
                                ("sim", &num(sim, 3)),
                                ("dev", &signed(dev, 1)),
                            ]));
                        };
                        cell(ui, p.mean_kn, run.mean_traction_n / 1e3, c.mean_dev_pct);
                        cell(ui, p.max_kn, run.max_traction_n / 1e3, c.max_dev_pct);
                        cell(ui, p.min_kn, run.min_traction_n / 1e3, c.min_dev_pct);
                        cell(
                            ui,
                            p.amplitude_kn,
                            run.amplitude_n / 1e3,
                            c.amplitude_dev_pct,
                        );
                        ui.label(format!(
                            "{} / {}",
                            num(p.amplitude_pct, 1),
                            num(run.amplitude_pct, 1)
                        ));
                        ui.label(
                            hd.map_or(Fl::NoValue.t().into(), |h| num(h.mean_traction_n / 1e3, 3)),
                        );
                        ui.label(num(run.period_s, 2));
                        ui.label(format!("{}", run.cycles));
                        ui.label(num(run.del_n / 1e3, 3))
                            .on_hover_text(Fl::DelTip.t());
                        ui.end_row();
                        if let Some(cr) = &run.crashed {
                            let what = crate::app::i18n::crash::crash_line(cr);
                            ui.weak(Rp::Crashed.fill(&[("what", &what)]));
                            ui.end_row();
                        }
                    }
                });
        });
    let within = r
        .comparison
        .iter()
        .filter(|c| c.mean_dev_pct.abs() <= WITHIN_PCT)
        .count();
    ui.label(Rp::Within.fill(&[
        ("pct", &crate::app::i18n::numbers::value(WITHIN_PCT)),
        ("within", &within),
        ("n", &r.comparison.len()),
    ]));
}

/// A grid cell's text, wrapped at `width` points.
fn wrapped(ui: &mut Ui, text: RichText, width: f32) {
    ui.scope(|ui| {
        ui.set_max_width(width);
        ui.add(egui::Label::new(text).wrap());
    });
}

pub(super) fn findings(ui: &mut Ui, r: &StudyResult) {
    for f in &r.findings {
        ui.horizontal_wrapped(|ui| {
            let m = Rp::Mark.fill(&[("mark", &mark(f.reproduced))]);
            ui.label(RichText::new(m).strong());
            ui.label(finding_text(f));
        })
        .response
        .on_hover_text(evidence_text(f));
        ui.label(RichText::new(evidence_text(f)).small().weak());
    }
}

pub(super) fn curves_grid(ui: &mut Ui, r: &StudyResult) {
    let w = ui.available_width();
    let cols = if w > 700.0 { 2 } else { 1 };
    let pw = (w / cols as f32 - 12.0).max(200.0);
    egui::Grid::new("study_curves")
        .num_columns(cols)
        .show(ui, |ui| {
            let mut k = 0;
            for (case, _) in study::FIGURE_POSITIONS {
                for dir in study::DIRECTIONS.map(Direction::as_str) {
                    ui.vertical(|ui| {
                        ui.set_width(pw);
                        ui.label(case_row(case, dir));
                        let (s, h) = r.curves(case, dir);
                        phase_plot(
                            ui,
                            &format!("study_{case}_{dir}"),
                            170.0,
                            &[
                                PhaseCurve {
                                    name: Common::model(Model::Seed).t(),
                                    colour: theme::ink(theme::MODEL_SEED),
                                    curve: s,
                                    spread: &[],
                                },
                                PhaseCurve {
                                    name: Common::model(Model::HouskaDiehl).t(),
                                    colour: theme::ink(theme::MODEL_HD),
                                    curve: h,
                                    spread: &[],
                                },
                            ],
                        );
                    });
                    k += 1;
                    if k % cols == 0 {
                        ui.end_row();
                    }
                }
            }
        });
}

pub(super) fn paths_view(ui: &mut Ui, cam: &mut Camera, d: &StudyDone) {
    let w = ui.available_width().min(700.0);
    let (rect, resp) = ui.allocate_exact_size(egui::vec2(w, w * 0.6), Sense::drag());
    if resp.dragged() {
        cam.orbit(resp.drag_delta(), 1.0);
    }
    let painter = ui.painter_at(rect);
    let pal = Palette::of(ui);
    let r = d.base.cable.length_m;
    let h_a = d.base.ship.attach_height_m;
    let geom = SphereGeometry::new(r, h_a);
    let pr = Projector::new(cam, rect, r, h_a);
    paint_frame(&painter, &pr, &geom, &pal, None);
    let mut legend = Vec::new();
    for (k, p) in d.paths.iter().filter(|p| p.model == "seed").enumerate() {
        let col = theme::CASE_COLOURS[k % theme::CASE_COLOURS.len()];
        paint_polyline(
            &painter,
            &pr,
            p.points.iter().copied(),
            false,
            Stroke::new(2.0, col),
        );
        legend.push((case_row(&p.case, &p.direction), col));
    }
    let mut y = rect.top() + 8.0;
    for (name, col) in legend {
        painter.line_segment(
            [
                egui::pos2(rect.left() + 10.0, y + 6.0),
                egui::pos2(rect.left() + 28.0, y + 6.0),
            ],
            Stroke::new(3.0, col),
        );
        painter.text(
            egui::pos2(rect.left() + 34.0, y),
            egui::Align2::LEFT_TOP,
            name,
            egui::TextStyle::Small.resolve(ui.style()),
            pal.text,
        );
        y += 16.0;
    }
}
