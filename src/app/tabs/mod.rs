//! The tabs of the top bar, one folder each. A tab owns its view and its state; what two tabs
//! share lives in `widgets/` or in the core, never in another tab.

pub mod compare;
pub mod explore;
pub mod flight;
pub mod reproduce;
pub mod towing;

use crate::app::tab::Tab;
use crate::sim::Params;

/// Every tab, in the top bar's order; the first is the one a link without `view=` shows,
/// and its runs are the user's parameters as they are.
pub fn all() -> Vec<Box<dyn Tab>> {
    let p = Params::default();
    vec![
        Box::new(flight::FlightView::new(&p)),
        Box::new(compare::CompareView::new(&p)),
        Box::new(explore::ExploreView::new(&p)),
        Box::new(towing::TowingView::default()),
        Box::new(reproduce::ReproduceView::default()),
    ]
}
