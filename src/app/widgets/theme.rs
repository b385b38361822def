//! Every colour that means something, named once: the two models, the two loop directions,
//! the study's cases, deviations from the paper, warnings and errors, the flight view's
//! forces, trail scale and wire frame. A model keeps its colour whichever run is the main
//! one, so seed is always orange and Houska–Diehl always blue.

use crate::sim::{palette, Direction, Model};
use egui::{Color32, Ui};
use std::cell::Cell;

thread_local! {
    /// The theme of the frame being drawn on this thread (the shell sets it each frame), so
    /// that a named colour can be given as ink for the page it lands on.
    static DARK: Cell<bool> = const { Cell::new(true) };
}

/// Note the theme of the frame about to be drawn (dark or light).
pub fn set_dark(dark: bool) {
    DARK.with(|d| d.set(dark));
}

/// The light theme's page (egui's panel fill), the lightest ground text lands on besides
/// the plots' white.
const LIGHT_PAGE: Color32 = Color32::from_gray(248);

/// `c` as ink reaching `min` contrast on the theme's page: unchanged if it already does,
/// else, on the light page, darkened with its hue and saturation kept (every channel scaled
/// alike in linear light) and, on the dark page, lightened towards white (every channel
/// moved alike towards 1 in linear light).
pub fn ink_on(c: Color32, dark: bool, min: f32) -> Color32 {
    let ground = if dark { DARK_PAGE } else { LIGHT_PAGE };
    if contrast(c, ground) >= min {
        return c;
    }
    let (page, l) = (luminance(ground), luminance(c).max(1e-6));
    // A little over the ratio asked, so rounding cannot fall short.
    let min = min * 1.02;
    let lin: Box<dyn Fn(f32) -> f32> = if dark {
        // (L' + 0.05) / (page + 0.05) = min with L' = L + t (1 − L).
        let target = (min * (page + 0.05) - 0.05).min(1.0);
        let t = ((target - l) / (1.0 - l).max(1e-6)).clamp(0.0, 1.0);
        Box::new(move |v| v + t * (1.0 - v))
    } else {
        // (page + 0.05) / (k·L + 0.05) = min.
        let target = (page + 0.05) / min - 0.05;
        let k = (target / l).clamp(0.0, 1.0);
        Box::new(move |v| v * k)
    };
    let ch = |v: u8| {
        let lin = lin(to_linear(v));
        let s = if lin <= 0.003_130_8 {
            12.92 * lin
        } else {
            1.055 * lin.powf(1.0 / 2.4) - 0.055
        };
        (s * 255.0).round().clamp(0.0, 255.0) as u8
    };
    Color32::from_rgba_unmultiplied(ch(c.r()), ch(c.g()), ch(c.b()), c.a())
}

/// The contrast small text gets as ink: WCAG AA asks 4.5:1, but thin strokes at 11–12 px
/// render lighter than their colour (measured 3.5–3.7:1 for legends tuned to 4.6:1), so the
/// colours aim at 5.5:1 to keep AA as rendered.
pub const SMALL_TEXT_CONTRAST: f32 = 5.5;

/// A colour that carries text (legends, headlines, the restart notice): about 5.5:1 on either
/// theme ([`SMALL_TEXT_CONTRAST`]).
pub fn ink(c: Color32) -> Color32 {
    ink_on(c, DARK.with(Cell::get), SMALL_TEXT_CONTRAST)
}

/// A colour that carries a mark (a ring, a line): 3:1 on the light theme.
pub fn mark(c: Color32) -> Color32 {
    ink_on(c, DARK.with(Cell::get), 3.0)
}

/// The dark theme's page (egui's panel fill).
const DARK_PAGE: Color32 = Color32::from_gray(27);

/// `c` dimmed for a secondary line (the Houska–Diehl runs, the older part of a trail, the
/// figure's faint outline): mixed towards the page by `1 − k` (opaque, `k` in [0, 1]), but
/// never below the 3:1 a mark needs against the page (WCAG 1.4.11): where `k` would go
/// lower, the least dimming that keeps 3:1.
pub fn dimmed(c: Color32, k: f32) -> Color32 {
    let c = ink_on(c.to_opaque(), DARK.with(Cell::get), 3.0);
    faded(c, k)
}

/// A scale's colour (the trail's traction) faded with age like [`dimmed`], but never
/// recoloured, so that it still matches its scale bar: it keeps 3:1 against the page where
/// the colour itself has it (the ramp's light end on the light page, its dark end on the dark
/// one, do not).
pub fn faded(c: Color32, k: f32) -> Color32 {
    let dark = DARK.with(Cell::get);
    let page = if dark { DARK_PAGE } else { LIGHT_PAGE };
    let c = c.to_opaque();
    let mix = |w: f32| {
        let ch = |a: u8, p: u8| (f32::from(p) + (f32::from(a) - f32::from(p)) * w).round() as u8;
        Color32::from_rgb(
            ch(c.r(), page.r()),
            ch(c.g(), page.g()),
            ch(c.b(), page.b()),
        )
    };
    // The dimmings tried: k, k + 0.02, … up to 1. The contrast grows with w, so the least
    // one that keeps 3:1 is found by bisection (a trail asks for every segment each frame).
    let k = k.clamp(0.0, 1.0);
    let w = |i: u32| (k + 0.02 * i as f32).min(1.0);
    let reaches = |i: u32| contrast(mix(w(i)), page) >= 3.0;
    let last = ((1.0 - k) / 0.02).ceil() as u32;
    let (mut lo, mut hi) = (0, last);
    if reaches(lo) {
        return mix(w(lo));
    }
    if !reaches(hi) {
        return mix(1.0);
    }
    // reaches(lo) is false and reaches(hi) true.
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if reaches(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    mix(w(hi))
}

const fn rgb(c: [u8; 3]) -> Color32 {
    Color32::from_rgb(c[0], c[1], c[2])
}

/// The seed (paper) model's curves and labels.
pub const MODEL_SEED: Color32 = rgb(palette::MODEL_SEED);
/// The Houska–Diehl model's curves and labels.
pub const MODEL_HD: Color32 = rgb(palette::MODEL_HD);

/// The colour of a model's curves and labels.
pub fn model_colour(model: Model) -> Color32 {
    ink(match model {
        Model::Seed => MODEL_SEED,
        Model::HouskaDiehl => MODEL_HD,
    })
}

/// A model's display name, in the page's language ("the paper's model", "Houska–Diehl").
pub fn model_name(m: Model) -> &'static str {
    crate::app::i18n::common::Common::model(m).t()
}

/// Down-loops (when both directions are shown together).
pub const DIRECTION_DOWN: Color32 = rgb(palette::DIRECTION_DOWN);
/// Up-loops (when both directions are shown together).
pub const DIRECTION_UP: Color32 = rgb(palette::DIRECTION_UP);

/// The colour of a loop direction.
pub fn direction_colour(direction: Direction) -> Color32 {
    ink(match direction {
        Direction::Down => DIRECTION_DOWN,
        Direction::Up => DIRECTION_UP,
    })
}

/// The colour of a run on the Compare tab: its direction's, dimmed for the Houska–Diehl
/// model. It depends on the run alone, never on which model is the main one.
pub fn run_colour(direction: Direction, model: Model) -> Color32 {
    let c = direction_colour(direction);
    match model {
        Model::Seed => c,
        Model::HouskaDiehl => dimmed(c, 0.55),
    }
}

/// Running means (dashed).
pub const RUNNING_MEAN: Color32 = Color32::from_rgb(200, 80, 200);
/// The quasi-steady crosswind law, the "simple theory" (dashed), wherever it is drawn beside
/// the simulation: a hue of its own, so it is never taken for a model or a direction.
pub const THEORY: Color32 = Color32::from_rgb(120, 120, 20);
/// The optional second live signal (apparent wind or roll).
pub const SECOND_SIGNAL: Color32 = Color32::from_rgb(60, 190, 160);
/// The study's flown paths, one per seed-model case in the study's order (centred down,
/// centred up, off-centre down, off-centre up): each in its direction's colour, off-centre
/// darker. Not the model colours: every case here is the seed model.
pub const CASE_COLOURS: [Color32; 4] = [
    DIRECTION_DOWN,
    DIRECTION_UP,
    Color32::from_rgb(45, 120, 60),
    Color32::from_rgb(140, 45, 125),
];

/// The Explore tab's best point (a ring in its plots).
pub const SWEEP_BEST: Color32 = Color32::from_rgb(255, 215, 0);
/// A heat-map cell whose run crashed or did not run.
pub const SWEEP_NO_DATA: Color32 = Color32::from_gray(110);
/// The best cell's ring on the heat map (light in a dark halo, visible on every colour).
pub const SWEEP_BEST_ON_MAP: Color32 = Color32::WHITE;
pub const SWEEP_BEST_HALO: Color32 = Color32::BLACK;

/// Within tolerance (a reproduced finding, a deviation within 3 %).
pub const GOOD: Color32 = Color32::from_rgb(60, 180, 90);
/// Caution (a deviation within 10 %, the restart notice in the summary).
pub const CAUTION: Color32 = Color32::from_rgb(230, 160, 30);
/// Failure (a deviation beyond 10 %, a finding not reproduced, a crashed run, an error).
pub const BAD: Color32 = Color32::from_rgb(230, 70, 60);
/// The live run's crash (status bar and banner) and import errors.
pub const CRASH: Color32 = Color32::from_rgb(230, 80, 70);
/// The status bar's short messages (link copied, file saved).
pub const MESSAGE: Color32 = Color32::from_rgb(90, 170, 255);
/// The banner of link warnings: fill and border.
pub const WARNING_FILL: Color32 = Color32::from_rgba_unmultiplied_const(200, 140, 20, 40);
pub const WARNING_STROKE: Color32 = Color32::from_rgb(220, 160, 30);
/// The restart notice over the flight view: backing and text.
pub const NOTICE_PLATE: Color32 = Color32::from_rgba_unmultiplied_const(20, 20, 20, 200);
pub const NOTICE_TEXT: Color32 = Color32::from_rgb(240, 200, 90);

/// The force arrows on the kite: the hues the lessons name (green lift, red and orange drags,
/// purple weight, yellow tether), spread in lightness and along the blue-yellow axis so that
/// a deuteranope still tells them apart (`cvd`'s test measures it); the apparent wind, not
/// a force, is a light (dark on the light theme) grey. Each arrow also has its own line style and its name at its tip.
pub const FORCE_LIFT: Color32 = Color32::from_rgb(0, 180, 150);
pub const FORCE_KITE_DRAG: Color32 = Color32::from_rgb(220, 60, 50);
pub const FORCE_LINE_DRAG: Color32 = Color32::from_rgb(255, 160, 40);
pub const FORCE_WEIGHT: Color32 = Color32::from_rgb(190, 130, 255);
pub const FORCE_TETHER: Color32 = Color32::from_rgb(255, 240, 110);
pub const FORCE_APPARENT_WIND: Color32 = Color32::from_gray(230);
/// The true wind's arrow on the ground.
pub const WIND_ARROW: Color32 = Color32::from_rgb(90, 170, 255);
/// The controller's validation circle (kite speed × TR) around the target point.
pub const VALIDATION_CIRCLE: Color32 = Color32::from_rgb(255, 120, 200);
/// The top of the trail's colour scale, kN: the largest phase-averaged traction of the
/// paper's cases ([`crate::sim::study::PAPER_MAX_TRACTION_N`]), the same in every run so
/// that a colour always means the same pull. Tractions above it take the top colour.
pub const TRAIL_MAX_KN: f32 = (crate::sim::study::PAPER_MAX_TRACTION_N / 1e3) as f32;
/// The trail's traction scale, low to high (viridis stops, readable in both themes).
pub const TRAIL_RAMP: [[u8; 3]; 6] = [
    [68, 1, 84],
    [65, 68, 135],
    [42, 120, 142],
    [34, 168, 132],
    [122, 209, 81],
    [253, 231, 37],
];

/// Palette for the wire frame in the current theme.
#[derive(Clone, Copy)]
pub struct Palette {
    pub grid: Color32,
    pub grid_strong: Color32,
    pub text: Color32,
    pub path: Color32,
    pub ground: Color32,
    pub tether: Color32,
    /// Backing of keys drawn over the view.
    pub plate: Color32,
    /// The force arrows, in [`crate::app::widgets::sphere::FORCE_LEGEND`]'s order (darker on light).
    pub forces: [Color32; 6],
    /// The true wind's arrow.
    pub wind: Color32,
    /// The controller's validation circle and target point.
    pub validation: Color32,
    /// "You are here": the kite's ring on the sphere and the marker on the phase plot.
    pub here: Color32,
    /// The keyboard focus ring.
    pub focus: Color32,
}

/// The wire frame on the dark theme.
pub const PALETTE_DARK: Palette = Palette {
    grid: Color32::from_gray(62),
    grid_strong: Color32::from_gray(120),
    text: Color32::from_gray(170),
    path: Color32::from_rgb(230, 230, 230),
    ground: Color32::from_rgba_unmultiplied_const(40, 80, 120, 60),
    tether: Color32::from_gray(200),
    plate: Color32::from_rgba_unmultiplied_const(27, 27, 27, 215),
    forces: [
        FORCE_LIFT,
        FORCE_KITE_DRAG,
        FORCE_LINE_DRAG,
        FORCE_WEIGHT,
        FORCE_TETHER,
        FORCE_APPARENT_WIND,
    ],
    wind: WIND_ARROW,
    validation: VALIDATION_CIRCLE,
    here: Color32::WHITE,
    focus: Color32::from_rgb(255, 210, 60),
};

/// The wire frame on the light theme.
pub const PALETTE_LIGHT: Palette = Palette {
    grid: Color32::from_gray(200),
    grid_strong: Color32::from_gray(120),
    text: Color32::from_gray(70),
    path: Color32::from_rgb(30, 30, 30),
    ground: Color32::from_rgba_unmultiplied_const(90, 150, 210, 50),
    tether: Color32::from_gray(60),
    plate: Color32::from_rgba_unmultiplied_const(248, 248, 248, 215),
    // The same hues, dark enough for 3:1 or more against a white page.
    forces: [
        Color32::from_rgb(0, 120, 100),
        Color32::from_rgb(170, 20, 20),
        Color32::from_rgb(215, 110, 0),
        Color32::from_rgb(130, 50, 200),
        Color32::from_rgb(150, 110, 0),
        Color32::from_gray(40),
    ],
    wind: Color32::from_rgb(20, 100, 200),
    validation: Color32::from_rgb(200, 30, 130),
    here: Color32::BLACK,
    focus: Color32::from_rgb(0, 90, 210),
};

impl Palette {
    pub fn of(ui: &Ui) -> Self {
        Self::of_dark(ui.visuals().dark_mode)
    }
    /// The dark (true) or light palette.
    pub fn of_dark(dark: bool) -> Self {
        if dark {
            PALETTE_DARK
        } else {
            PALETTE_LIGHT
        }
    }
}

/// A keyboard focus ring that can be seen from the back of a classroom: egui draws a
/// focused widget with its "active" visuals, whose thin grey outline is hard to tell from
/// a hovered one, so the outline becomes 2.5 points of the palette's focus colour.
pub fn focus_visuals(visuals: &mut egui::Visuals) {
    let focus = Palette::of_dark(visuals.dark_mode).focus;
    visuals.widgets.active.bg_stroke = egui::Stroke::new(2.5, focus);
    visuals.selection.stroke.width = visuals.selection.stroke.width.max(2.0);
}

fn to_linear(v: u8) -> f32 {
    let v = v as f32 / 255.0;
    if v <= 0.039_28 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

/// WCAG 2 relative luminance of an opaque colour.
fn luminance(c: Color32) -> f32 {
    0.2126 * to_linear(c.r()) + 0.7152 * to_linear(c.g()) + 0.0722 * to_linear(c.b())
}

/// The contrast ratio of two opaque colours (WCAG 2: 1 to 21).
pub fn contrast(a: Color32, b: Color32) -> f32 {
    let (x, y) = (luminance(a), luminance(b));
    (x.max(y) + 0.05) / (x.min(y) + 0.05)
}

/// Map a traction to a colour (a viridis-like ramp), `t` in [0, 1].
pub fn ramp(t: f32) -> Color32 {
    const STOPS: [[u8; 3]; 6] = TRAIL_RAMP;
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (STOPS.len() - 1) as f32;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f32;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let l = |k: usize| (a[k] as f32 + (b[k] as f32 - a[k] as f32) * f).round() as u8;
    Color32::from_rgb(l(0), l(1), l(2))
}

/// The trail's colour scale, N: from 0 to the largest traction of the paper's cases
/// ([`TRAIL_MAX_KN`]), the same in every run so that a colour means one pull.
pub const TRAIL_SCALE_N: (f32, f32) = (0.0, TRAIL_MAX_KN * 1e3);

/// The part of [`ramp`] a line keeps 3:1 against the page with (a mark, WCAG 1.4.11): from
/// past its middle to its light end on the dark theme, from its dark end to its middle on the
/// light one (the ramp's own ends are 1.1:1 on the dark page and 1.2:1 on the light one).
const TRAIL_ON_DARK: (f32, f32) = (0.37, 1.0);
const TRAIL_ON_LIGHT: (f32, f32) = (0.0, 0.56);

/// The trail's colour for `t` in [0, 1] (its scale bar is drawn with it too).
pub fn trail_ramp(t: f32) -> Color32 {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (lo, hi) = if DARK.with(Cell::get) {
        TRAIL_ON_DARK
    } else {
        TRAIL_ON_LIGHT
    };
    ramp(lo + (hi - lo) * t)
}

/// The colour of a traction (N) on the trail's fixed scale.
pub fn trail_colour(traction_n: f32) -> Color32 {
    let (lo, hi) = TRAIL_SCALE_N;
    trail_ramp((traction_n - lo) / (hi - lo))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn light_theme_marks_stand_out_on_a_light_page() {
        let page = egui::Visuals::light().panel_fill;
        let p = PALETTE_LIGHT;
        for c in p
            .forces
            .iter()
            .chain([&p.wind, &p.validation, &p.focus, &p.tether])
        {
            assert!(contrast(*c, page) >= 3.0, "{c:?}: {}", contrast(*c, page));
        }
        assert!(contrast(THEORY, page) >= 3.0);
        assert!(contrast(THEORY, egui::Visuals::dark().panel_fill) >= 3.0);
        // The dark theme's yellow tether pull would not.
        assert!(contrast(FORCE_TETHER, page) < 2.0);
    }

    /// The force arrows as a red-green colour-blind student sees them (Machado et al. 2009
    /// deuteranopia): the closest two stay at least 9 ΔE₀₀ apart in either theme (the earlier
    /// palette's line drag and tether pull were 2.2 apart on the light theme), and the two
    /// closest also differ in line style.
    #[test]
    fn force_arrows_stay_apart_for_a_deuteranope() {
        use crate::app::widgets::arrows::FORCE_STYLE;
        use crate::app::widgets::cvd::{closest_pair_deuteranopia, delta_e_2000};
        for (name, p) in [("dark", PALETTE_DARK), ("light", PALETTE_LIGHT)] {
            let (de, i, j) = closest_pair_deuteranopia(&p.forces);
            let normal = delta_e_2000(p.forces[i], p.forces[j]);
            println!("{name}: closest for a deuteranope {i}-{j}: ΔE00 {de:.1} (normal vision {normal:.1})");
            assert!(
                de >= 9.0,
                "{name}: arrows {i} and {j} are {de:.1} ΔE00 apart"
            );
            assert_ne!(FORCE_STYLE[i], FORCE_STYLE[j], "{name}: arrows {i} and {j}");
        }
    }

    /// On the light theme every named colour that carries text reaches 4.5:1 and the best
    /// point's ring 3:1 once given as ink; on the dark theme they are left as they are.
    #[test]
    fn faded_finds_the_dimming_a_step_by_step_search_finds() {
        for dark in [false, true] {
            set_dark(dark);
            let page = if dark { DARK_PAGE } else { LIGHT_PAGE };
            let mix = |c: Color32, w: f32| {
                let ch =
                    |a: u8, p: u8| (f32::from(p) + (f32::from(a) - f32::from(p)) * w).round() as u8;
                Color32::from_rgb(
                    ch(c.r(), page.r()),
                    ch(c.g(), page.g()),
                    ch(c.b(), page.b()),
                )
            };
            let colours = (0..=20)
                .map(|i| ramp(i as f32 / 20.0))
                .chain([DIRECTION_DOWN, THEORY]);
            for c in colours {
                for k in [0.0, 0.13, 0.35, 0.6, 0.97, 1.0] {
                    let mut i = 0;
                    while (k + 0.02 * i as f32) < 1.0
                        && contrast(mix(c, k + 0.02 * i as f32), page) < 3.0
                    {
                        i += 1;
                    }
                    let want = mix(c, (k + 0.02 * i as f32).min(1.0));
                    assert_eq!(faded(c, k), want, "{c:?} × {k} on dark={dark}");
                }
            }
        }
        set_dark(true);
    }

    #[test]
    fn dimmed_lines_keep_3_to_1_on_both_pages() {
        for dark in [false, true] {
            set_dark(dark);
            let page = if dark { DARK_PAGE } else { LIGHT_PAGE };
            for c in [DIRECTION_DOWN, DIRECTION_UP, RUNNING_MEAN, THEORY] {
                for k in [0.0, 0.3, 0.55, 1.0] {
                    let d = dimmed(c, k);
                    assert!(
                        contrast(d, page) >= 3.0,
                        "{c:?} × {k} on dark={dark}: {d:?}"
                    );
                }
                // Dimming still dims where there is room.
                let full = contrast(dimmed(c, 1.0), page);
                assert!(contrast(dimmed(c, 0.55), page) <= full);
            }
            // The trail's part of the ramp reaches 3:1 on this page everywhere.
            for i in 0..=100 {
                let c = trail_ramp(i as f32 / 100.0);
                assert!(
                    contrast(c, page) >= 3.0,
                    "trail at {i} % on dark={dark}: {c:?}"
                );
            }
            // A scale's colour keeps its hue: faded fully it is itself.
            for t in [0.0, 0.5, 1.0] {
                assert_eq!(faded(ramp(t), 1.0), ramp(t));
                let f = faded(ramp(t), 0.35);
                let floor = contrast(ramp(t), page).min(3.0);
                assert!(contrast(f, page) >= floor - 0.05, "{t} on dark={dark}");
            }
        }
        set_dark(true);
    }

    #[test]
    fn ink_reaches_wcag_aa_on_the_light_page() {
        let named = [
            DIRECTION_DOWN,
            DIRECTION_UP,
            MODEL_SEED,
            MODEL_HD,
            GOOD,
            CAUTION,
            BAD,
            CRASH,
            MESSAGE,
            RUNNING_MEAN,
            SECOND_SIGNAL,
        ];
        let page = egui::Visuals::light().panel_fill;
        let dark_page = egui::Visuals::dark().panel_fill;
        for c in named {
            let min = SMALL_TEXT_CONTRAST;
            let (on, on_dark) = (ink_on(c, false, min), ink_on(c, true, min));
            assert!(
                contrast(on, page) >= min,
                "{c:?} → {on:?}: {}",
                contrast(on, page)
            );
            assert!(
                contrast(on_dark, dark_page) >= min,
                "{c:?} → {on_dark:?} on dark: {}",
                contrast(on_dark, dark_page)
            );
            if contrast(c, dark_page) >= min {
                assert_eq!(on_dark, c, "a bright enough colour stays as it is");
            }
        }
        // The dark theme's running-mean legend (4.46:1 as it was) is lightened.
        assert!(contrast(RUNNING_MEAN, dark_page) < 5.0);
        // The ones the light theme used to show too faint do change.
        assert!(contrast(DIRECTION_DOWN, page) < 3.0 && contrast(CAUTION, page) < 3.0);
        let ring = ink_on(SWEEP_BEST, false, 3.0);
        assert!(contrast(ring, page) >= 3.0 && contrast(SWEEP_BEST, page) < 2.0);
        // Still yellow: the red channel over the blue, as "the yellow ring" says.
        assert!(
            ring.r() > ring.b() + 80 && ring.g() > ring.b() + 60,
            "{ring:?}"
        );
    }

    #[test]
    fn focus_ring_is_thick_and_in_the_focus_colour_in_both_themes() {
        for mut v in [egui::Visuals::dark(), egui::Visuals::light()] {
            focus_visuals(&mut v);
            let s = v.widgets.active.bg_stroke;
            assert!(s.width >= 2.5);
            assert!(contrast(s.color, v.panel_fill) >= 3.0);
        }
    }
}
