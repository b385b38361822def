//! What more than one tab draws: the flight sphere and its marks and legends, the plots and
//! the Table-4 summary, the controls panel and its sliders, the crash help, the colours.
//! Widgets never import a tab.

pub mod arrows;
pub mod control_sets;
pub mod controls;
pub mod crash_help;
pub mod cvd;
pub mod legends;
pub mod marks;
pub mod panels;
pub mod plots;
pub mod projection;
pub mod sketch;
pub mod sliders;
pub mod sphere;
pub mod sphere_frame;
pub mod spot;
pub mod summary;
pub mod theme;
