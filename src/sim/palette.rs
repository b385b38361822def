//! The colours that carry meaning in every figure, as plain sRGB triples: the app's theme
//! (`app/theme.rs`) and the command line's SVG plots both take them from here, so a
//! direction or a model has one colour everywhere.

/// The seed (paper) model.
pub const MODEL_SEED: [u8; 3] = [240, 140, 40];
/// The Houska–Diehl model.
pub const MODEL_HD: [u8; 3] = [70, 150, 240];
/// Down-loops (when both directions are shown together).
pub const DIRECTION_DOWN: [u8; 3] = [90, 200, 110];
/// Up-loops (when both directions are shown together).
pub const DIRECTION_UP: [u8; 3] = [220, 90, 200];
