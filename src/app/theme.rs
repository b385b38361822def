//! Every colour that means something, named once: the two models, the two loop directions,
//! the study's cases, deviations from the paper, warnings and errors, the flight view's
//! forces, trail scale and wire frame. A model keeps its colour whichever run is the main
//! one, so seed is always orange and Houska–Diehl always blue.

use crate::sim::{palette, Direction, Model};
use egui::{Color32, Ui};

const fn rgb(c: [u8; 3]) -> Color32 {
    Color32::from_rgb(c[0], c[1], c[2])
}

/// The seed (paper) model's curves and labels.
pub const MODEL_SEED: Color32 = rgb(palette::MODEL_SEED);
/// The Houska–Diehl model's curves and labels.
pub const MODEL_HD: Color32 = rgb(palette::MODEL_HD);

/// The colour of a model's curves and labels.
pub fn model_colour(model: Model) -> Color32 {
    match model {
        Model::Seed => MODEL_SEED,
        Model::HouskaDiehl => MODEL_HD,
    }
}

/// A model's display name.
pub fn model_name(m: Model) -> &'static str {
    match m {
        Model::Seed => "seed",
        Model::HouskaDiehl => "Houska–Diehl",
    }
}

/// Down-loops (when both directions are shown together).
pub const DIRECTION_DOWN: Color32 = rgb(palette::DIRECTION_DOWN);
/// Up-loops (when both directions are shown together).
pub const DIRECTION_UP: Color32 = rgb(palette::DIRECTION_UP);

/// The colour of a loop direction.
pub fn direction_colour(direction: Direction) -> Color32 {
    match direction {
        Direction::Down => DIRECTION_DOWN,
        Direction::Up => DIRECTION_UP,
    }
}

/// Running means (dashed).
pub const RUNNING_MEAN: Color32 = Color32::from_rgb(200, 80, 200);
/// The optional second live signal (apparent wind or roll).
pub const SECOND_SIGNAL: Color32 = Color32::from_rgb(60, 190, 160);
/// The study's flown paths, one per seed-model case in the study's order.
pub const CASE_COLOURS: [Color32; 4] = [MODEL_SEED, MODEL_HD, DIRECTION_DOWN, DIRECTION_UP];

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

/// The force arrows on the kite.
pub const FORCE_LIFT: Color32 = Color32::from_rgb(80, 200, 120);
pub const FORCE_KITE_DRAG: Color32 = Color32::from_rgb(235, 80, 70);
pub const FORCE_LINE_DRAG: Color32 = Color32::from_rgb(240, 150, 40);
pub const FORCE_WEIGHT: Color32 = Color32::from_rgb(170, 110, 240);
pub const FORCE_TETHER: Color32 = Color32::from_rgb(240, 220, 60);
pub const FORCE_APPARENT_WIND: Color32 = Color32::from_rgb(60, 200, 230);
/// The true wind's arrow on the ground.
pub const WIND_ARROW: Color32 = Color32::from_rgb(90, 170, 255);
/// The controller's validation circle (kite speed × TR) around the target point.
pub const VALIDATION_CIRCLE: Color32 = Color32::from_rgb(255, 120, 200);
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
};

impl Palette {
    pub fn of(ui: &Ui) -> Self {
        if ui.visuals().dark_mode {
            PALETTE_DARK
        } else {
            PALETTE_LIGHT
        }
    }
}
