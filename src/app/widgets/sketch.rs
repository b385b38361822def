//! The inset sketch over the sphere: what "down-loop" and "up-loop" mean, one small
//! figure-eight each with arrows, the one being flown highlighted. The paper's question is
//! which of the two pulls harder; a class has to see the difference first.
//!
//! Both sketches are the flown target figure (eq. 15) as seen from behind the ship (port,
//! +Φ, on the left, up is up), differing only in the way round: a down-loop climbs through
//! the centre crossing and so turns downwards at each end; an up-loop descends through the
//! centre and turns upwards (see `path.rs`, `down_loop_climbs_at_phase_origin`).

use crate::app::i18n::common::Common;
use crate::app::i18n::flight::Fl;
use crate::app::widgets::theme::{self, Palette};
use crate::sim::Direction;
use egui::{pos2, vec2, Align2, Color32, FontId, Painter, Pos2, Rect, Shape, Stroke};

/// One sketch's size (the figure and its two lines of caption), points.
pub const PANEL: egui::Vec2 = vec2(100.0, 92.0);
/// Space between the two sketches, points.
pub const GAP: f32 = 6.0;

/// The sketch's caption for a direction: its name and what the kite does, in the current
/// language (the sketch's hover text is `Fl::SketchHover`).
pub fn caption(d: Direction) -> (&'static str, &'static str) {
    match d {
        Direction::Down => (Common::DirDown.t(), Fl::SketchDown.t()),
        Direction::Up => (Common::DirUp.t(), Fl::SketchUp.t()),
    }
}

/// Screen points of the figure `angles` (colatitude Θ, azimuth Φ per target point, rad)
/// fitted into `r`: x = −Φ (port on the left, as seen from behind the ship), y = −Θ (up).
pub fn fit(angles: &[(f64, f64)], r: Rect) -> Vec<Pos2> {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(th, ph) in angles {
        x0 = x0.min(-ph);
        x1 = x1.max(-ph);
        y0 = y0.min(-th);
        y1 = y1.max(-th);
    }
    let k = (r.width() as f64 / (x1 - x0).max(1e-9)).min(r.height() as f64 / (y1 - y0).max(1e-9));
    let c = r.center();
    let (mx, my) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    angles
        .iter()
        .map(|&(th, ph)| pos2(c.x + (k * (-ph - mx)) as f32, c.y - (k * (-th - my)) as f32))
        .collect()
}

/// Paint both sketches side by side with their top-right corner at `top_right`; the
/// directions in `flown` are framed and drawn in their colour (their name too), the others
/// dimmed. Returns
/// the area covered (for the hover test).
pub fn inset(
    painter: &Painter,
    top_right: Pos2,
    angles: &[(f64, f64)],
    flown: &[Direction],
    pal: &Palette,
) -> Rect {
    let all = Rect::from_min_size(
        top_right - vec2(2.0 * PANEL.x + GAP, 0.0),
        vec2(2.0 * PANEL.x + GAP, PANEL.y),
    );
    for (k, d) in [Direction::Down, Direction::Up].into_iter().enumerate() {
        let r = Rect::from_min_size(all.min + vec2(k as f32 * (PANEL.x + GAP), 0.0), PANEL);
        panel(painter, r, angles, d, flown.contains(&d), pal);
    }
    all
}

/// Both sketches as a row of the layout (for a sphere too short to hold them in its
/// corner), named for assistive technology and with the same hover text as on the sphere.
pub fn row(ui: &mut egui::Ui, angles: &[(f64, f64)], flown: &[Direction]) -> egui::Response {
    let size = vec2(2.0 * PANEL.x + GAP, PANEL.y);
    let (rect, resp) = ui.allocate_exact_size(size, egui::Sense::hover());
    let pal = Palette::of(ui);
    inset(ui.painter(), rect.right_top(), angles, flown, &pal);
    resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, Fl::SketchName.t()));
    resp.on_hover_text(Fl::SketchHover.t())
}

fn panel(painter: &Painter, r: Rect, angles: &[(f64, f64)], d: Direction, on: bool, pal: &Palette) {
    let col = theme::direction_colour(d);
    let ink = if on { col } else { theme::dimmed(col, 0.4) };
    painter.rect_filled(r, 4.0, pal.plate);
    if on {
        painter.rect_stroke(r, 4.0, Stroke::new(2.0, col), egui::StrokeKind::Inside);
    }
    let fig = Rect::from_min_max(r.min + vec2(8.0, 8.0), pos2(r.max.x - 8.0, r.min.y + 44.0));
    let pts = fit(angles, fig);
    let nb = pts.len();
    if nb < 8 {
        return;
    }
    let every = (nb / 80).max(1);
    let mut line: Vec<Pos2> = pts.iter().step_by(every).copied().collect();
    line.push(pts[0]);
    painter.add(Shape::line(line, Stroke::new(1.5, ink)));
    // Arrowheads at both lobe ends (t = 0, π) and just past both centre crossings.
    let step = d.index_step();
    for i in [0, nb / 2, nb / 4 + nb / 20, 3 * nb / 4 + nb / 20] {
        let j = (i as i64 + step * (nb as i64 / 40).max(1)).rem_euclid(nb as i64) as usize;
        arrowhead(painter, pts[i], pts[j] - pts[i], ink);
    }
    let (name, what) = caption(d);
    let font = |s| FontId::proportional(s);
    // A name longer than the panel (French: "boucles descendantes") is set smaller.
    let name_col = if on { col } else { pal.text };
    let mut galley = painter.layout_no_wrap(name.to_string(), font(12.0), name_col);
    let room = r.width() - 6.0;
    if galley.size().x > room {
        let size = (12.0 * room / galley.size().x).max(8.0);
        galley = painter.layout_no_wrap(name.to_string(), font(size), name_col);
    }
    painter.galley(
        pos2(r.center().x - galley.size().x / 2.0, r.min.y + 52.0),
        galley,
        name_col,
    );
    painter.text(
        pos2(r.center().x, r.min.y + 67.0),
        Align2::CENTER_TOP,
        what,
        font(9.5),
        pal.text,
    );
}

/// A filled arrowhead at `tip` pointing along `dir` (screen vector).
fn arrowhead(painter: &Painter, tip: Pos2, dir: egui::Vec2, col: Color32) {
    if dir.length() < 1e-6 {
        return;
    }
    let d = dir.normalized();
    let n = vec2(-d.y, d.x);
    let back = tip - d * 7.0;
    painter.add(Shape::convex_polygon(
        vec![tip + d * 2.0, back + n * 4.0, back - n * 4.0],
        col,
        Stroke::NONE,
    ));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::params::PathParams;
    use crate::sim::path::TargetPath;

    #[test]
    fn sketch_keeps_up_up_and_port_left() {
        let p = TargetPath::new(&PathParams::default(), 100.0, 1.0);
        let r = Rect::from_min_size(Pos2::ZERO, vec2(100.0, 40.0));
        let pts = fit(&p.angles, r);
        let nb = pts.len();
        // t = 0: the lobe end at +Φ (port) is on the left.
        assert!(pts[0].x < pts[nb / 2].x);
        // The down-loop climbs at its phase origin: screen y decreases along the index.
        let i = p.phase_origin;
        assert!(pts[i + 1].y < pts[i].y);
        assert!(pts.iter().all(|q| r.expand(0.01).contains(*q)));
    }
}
