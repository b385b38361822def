//! The Validation section's view of ACADO's replayed orbit: on a ~1.8 km line whose length
//! moves, so the path's own (r, Φ, Θ) points are projected (not a sphere of one radius),
//! framed on the orbit, over a local grid every 5°.

use crate::app::i18n::num;
use crate::app::i18n::validation::Va;
use crate::app::widgets::sphere::{self, paint_polyline, Camera, Palette, Projector};
use crate::app::widgets::theme;
use crate::sim::physics::kite_position;
use crate::sim::validation::AcadoReport;
use egui::{pos2, vec2, Align2, Color32, FontId, RichText, Stroke, Ui};
use glam::DVec3;

/// Where a point of the orbit is (the winch at the origin, h = r cosΘ as ACADO has it).
fn at(r_m: f64, phi: f64, theta: f64) -> DVec3 {
    kite_position(r_m, 0.0, theta, phi)
}

/// The replayed orbit on its sphere: a local grid every 5°, the path coloured by whether
/// the line reels out (the kite generates) or in, and the stored states as dots.
pub fn orbit_view(ui: &mut Ui, cam: &mut Camera, r: &AcadoReport) {
    ui.label(RichText::new(Va::OrbitTitle.t()).small());
    let w = ui.available_width().clamp(200.0, 620.0);
    let rect = egui::Rect::from_min_size(ui.cursor().min, vec2(w, (w * 0.7).max(220.0)));
    let _ = sphere::interact(ui, rect, cam, Va::OrbitHelp.t());
    let pts: Vec<DVec3> = r
        .path
        .iter()
        .map(|p| at(p.r_m, p.phi_rad, p.theta_rad))
        .collect();
    let Some(r0) = r.nodes.first().map(|n| n.stored.r_m) else {
        return;
    };
    let (lo, hi) = pts.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    if pts.is_empty() {
        return;
    }
    let centre = (lo + hi) / 2.0;
    let span = ((hi - lo).y.max((hi - lo).z) * 1.5).max(1.0);
    let painter = ui.painter_at(rect);
    let pal = Palette::of(ui);
    painter.rect_filled(rect, 2.0, pal.plate.gamma_multiply(0.3));
    let pr = Projector::centred(cam, rect, centre, span);
    grid(&painter, &pr, &pal, r0);

    let (out, inn) = (theme::ink(theme::GOOD), theme::ink(theme::DIRECTION_UP));
    for (w, p) in r.path.windows(2).zip(pts.windows(2)) {
        let colour = if w[1].r_m >= w[0].r_m { out } else { inn };
        painter.line_segment(
            [pr.project(p[0]), pr.project(p[1])],
            Stroke::new(2.5, colour),
        );
    }
    let font = FontId::proportional(11.0);
    // Each node's time, beside it on the right or else on the left, where it overlaps no
    // label already placed (the nodes crowd where the kite turns); not the last node, which
    // repeats the first.
    let mut placed: Vec<egui::Rect> = Vec::new();
    for (k, n) in r.nodes.iter().enumerate() {
        let s = &n.stored;
        let q = pr.project(at(s.r_m, s.phi_rad, s.theta_rad));
        painter.circle(q, 3.5, pal.text, Stroke::new(1.0, pal.plate));
        if k + 1 == r.nodes.len() {
            continue;
        }
        let galley = painter.layout_no_wrap(format!("{} s", num(n.t, 0)), font.clone(), pal.text);
        let size = galley.size();
        let spots = [
            egui::Rect::from_min_size(q + vec2(6.0, -4.0 - size.y), size),
            egui::Rect::from_min_size(q + vec2(-6.0 - size.x, -4.0 - size.y), size),
        ];
        let free = |r: &egui::Rect| !placed.iter().any(|p| p.expand(1.5).intersects(*r));
        if let Some(spot) = spots.into_iter().find(free) {
            painter.galley(spot.min, galley, pal.text);
            placed.push(spot);
        }
    }
    legend(
        &painter,
        rect,
        &pal,
        [(Va::ReelOut, out), (Va::ReelIn, inn)],
    );
}

/// Meridians Φ = −15°…15° and parallels Θ = 60°…85° every 5°, on the sphere of the first
/// stored line length, with their labels where they fit.
fn grid(painter: &egui::Painter, pr: &Projector, pal: &Palette, r0: f64) {
    let deg = f64::to_radians;
    let thin = Stroke::new(1.0, pal.grid);
    let font = FontId::proportional(11.0);
    let inside = painter.clip_rect().shrink(4.0);
    for k in -3..=3 {
        let ph = 5.0 * k as f64;
        let line = (0..=25).map(|j| at(r0, deg(ph), deg(60.0 + j as f64)));
        let s = if k == 0 {
            Stroke::new(1.2, pal.grid_strong)
        } else {
            thin
        };
        paint_polyline(painter, pr, line, false, s);
        let q = pr.project(at(r0, deg(ph), deg(60.0)));
        let q = (0..=25)
            .map(|j| pr.project(at(r0, deg(ph), deg(60.0 + j as f64))))
            .find(|q| inside.contains(*q))
            .unwrap_or(q);
        if inside.contains(q) {
            painter.text(
                q,
                Align2::CENTER_TOP,
                format!("Φ {ph:+.0}°"),
                font.clone(),
                pal.text,
            );
        }
    }
    for k in 0..=5 {
        let th = 60.0 + 5.0 * k as f64;
        let line = (0..=30).map(|j| at(r0, deg(-15.0 + j as f64), deg(th)));
        paint_polyline(painter, pr, line, false, thin);
        let q = (0..=30)
            .rev()
            .map(|j| pr.project(at(r0, deg(-15.0 + j as f64), deg(th))))
            .find(|q| inside.contains(*q) && q.x > inside.left() + 44.0);
        if let Some(q) = q {
            painter.text(
                q,
                Align2::RIGHT_BOTTOM,
                format!("Θ {th:.0}°"),
                font.clone(),
                pal.text,
            );
        }
    }
}

/// The key in the view's top-left corner: the path's two colours and the stored states' dot.
fn legend(painter: &egui::Painter, rect: egui::Rect, pal: &Palette, lines: [(Va, Color32); 2]) {
    let font = FontId::proportional(11.0);
    let mut y = rect.top() + 8.0;
    for (what, col) in lines {
        painter.line_segment(
            [
                pos2(rect.left() + 10.0, y + 6.0),
                pos2(rect.left() + 28.0, y + 6.0),
            ],
            Stroke::new(3.0, col),
        );
        painter.text(
            pos2(rect.left() + 34.0, y),
            Align2::LEFT_TOP,
            what.t(),
            font.clone(),
            pal.text,
        );
        y += 16.0;
    }
    painter.circle(
        pos2(rect.left() + 19.0, y + 6.0),
        3.5,
        pal.text,
        Stroke::new(1.0, pal.plate),
    );
    painter.text(
        pos2(rect.left() + 34.0, y),
        Align2::LEFT_TOP,
        Va::StoredStates.t(),
        font,
        pal.text,
    );
}
