//! The keys drawn over the flight sphere: the trail's traction colour scale (fixed, in kN,
//! like every plot) and the force arrows' colours with their magnitudes.

use crate::app::i18n::flight::Fl;
use crate::app::i18n::{kn, num};
use crate::app::widgets::arrows::{self, FORCE_NAMES};
use crate::app::widgets::theme::trail_ramp;
use crate::app::widgets::theme::Palette;
use crate::sim::StepOutput;
use egui::{pos2, vec2, Align2, FontId, Painter, Rect, Stroke};

/// The trail's colour key in the bottom-left corner of `rect`: 0 to `hi_kn`, in kN.
pub fn traction_legend(painter: &Painter, rect: Rect, hi_kn: f32, pal: &Palette) {
    let w = 150.0_f32.min(rect.width() * 0.4);
    let h = 10.0;
    let x0 = rect.left() + 12.0;
    let y0 = rect.bottom() - 34.0;
    // A backing plate, so grid labels behind the key (small screens) do not collide with it.
    painter.rect_filled(
        Rect::from_min_max(pos2(x0 - 6.0, y0 - 18.0), pos2(x0 + w + 8.0, y0 + h + 17.0)),
        4.0,
        pal.plate,
    );
    let n = 24;
    for i in 0..n {
        let a = i as f32 / n as f32;
        let r = Rect::from_min_max(
            pos2(x0 + a * w, y0),
            pos2(x0 + (a + 1.0 / n as f32) * w + 0.5, y0 + h),
        );
        painter.rect_filled(r, 0.0, trail_ramp(a + 0.5 / n as f32));
    }
    let font = FontId::proportional(11.0);
    painter.text(
        pos2(x0, y0 - 2.0),
        Align2::LEFT_BOTTOM,
        Fl::TrailKey.t(),
        font.clone(),
        pal.text,
    );
    // Whole kN ticks where they do not run into the top label.
    let mut k = 0.0_f32;
    while k < hi_kn - 0.35 {
        let x = x0 + k / hi_kn * w;
        painter.line_segment(
            [pos2(x, y0 + h), pos2(x, y0 + h + 2.0)],
            Stroke::new(1.0, pal.text),
        );
        painter.text(
            pos2(x, y0 + h + 2.0),
            Align2::CENTER_TOP,
            num(k as f64, 0),
            font.clone(),
            pal.text,
        );
        k += 1.0;
    }
    painter.text(
        pos2(x0 + w, y0 + h + 2.0),
        Align2::RIGHT_TOP,
        num(hi_kn as f64, 2),
        font,
        pal.text,
    );
}

/// The force arrows' key, each with its magnitude, in the first corner of `rect` where it
/// covers none of `avoid` (the arrows themselves, the loop sketch): top left, top right
/// under the view's buttons, bottom right, bottom left over the trail's key. Where every
/// corner is taken, the one covering least. Returns where it went.
pub fn force_legend(
    painter: &Painter,
    rect: Rect,
    pal: &Palette,
    o: &StepOutput,
    avoid: &[Rect],
) -> Rect {
    let font = FontId::proportional(11.0);
    let forces = o.forces.to_array();
    let rows: Vec<_> = FORCE_NAMES
        .iter()
        .enumerate()
        .map(|(i, name)| {
            let value = if i < 5 {
                kn(forces[i].length())
            } else {
                format!("{} m/s", num(o.apparent_wind.length(), 1))
            };
            let text = Fl::ForceValue.fill(&[("name", name), ("value", &value)]);
            painter.layout_no_wrap(text, font.clone(), pal.text)
        })
        .collect();
    let title = painter.layout_no_wrap(Fl::ForcesKey.t().into(), font.clone(), pal.text);
    let rows_w = rows
        .iter()
        .map(|g| g.size().x + 24.0)
        .fold(title.size().x, f32::max);
    // The arrows' scale is left out of a phone-sized view, where the key would otherwise
    // cover most of the sphere.
    let scale_text = if rect.width() >= 500.0 {
        Fl::ArrowScale.t().into()
    } else {
        String::new()
    };
    let scale = painter.layout(scale_text, font, pal.text, rows_w.max(150.0));
    let size = vec2(
        rows_w.max(scale.size().x) + 12.0,
        15.0 + 14.0 * rows.len() as f32 + scale.size().y + 10.0,
    );
    let inner = rect.shrink(6.0);
    let corners = [
        inner.left_top(),
        inner.right_top() + vec2(-size.x, 56.0),
        inner.right_bottom() + vec2(-size.x, -size.y - 16.0),
        inner.left_bottom() + vec2(0.0, -size.y - 56.0),
    ];
    let covered = |r: Rect| -> f32 { avoid.iter().map(|a| r.intersect(*a).area().max(0.0)).sum() };
    let spot = corners
        .iter()
        .map(|&c| Rect::from_min_size(c, size))
        .filter(|r| r.top() >= rect.top())
        .min_by(|a, b| covered(*a).total_cmp(&covered(*b)))
        .unwrap_or(Rect::from_min_size(inner.left_top(), size));
    painter.rect_filled(spot, 4.0, pal.plate);
    let x0 = spot.left() + 6.0;
    let mut y = spot.top() + 4.0;
    painter.galley(pos2(x0, y), title, pal.text);
    y += 15.0;
    for (i, g) in rows.into_iter().enumerate() {
        arrows::sample(painter, pos2(x0, y + 6.0), i, pal);
        painter.galley(pos2(x0 + 24.0, y), g, pal.text);
        y += 14.0;
    }
    painter.galley(pos2(x0, y + 2.0), scale, pal.text);
    spot
}
