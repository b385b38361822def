//! The Compare tab's names: its key and parts (what the link, the status and the lessons
//! call them), and what each run of its set is, for its labels and colours.

use crate::app::i18n::common::Common;
use crate::app::i18n::flight::Fl;
use crate::app::widgets::theme;
use crate::sim::{Direction, Model, Params};
use egui::Color32;

/// The tab's key: its name in the link (`view=`), the status and its [`Action::Press`]es.
pub const KEY: &str = "compare";
/// Its verdict and table (what a lesson points at).
pub const RESULTS: &str = "results";
/// The same results in a gusty wind (the gusts lesson's part).
pub const GUSTS: &str = "gusts";

/// What a run of the compare set is, for its labels and colours.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunRole {
    pub direction: Direction,
    pub model: Model,
}

impl RunRole {
    pub(super) fn of(p: &Params) -> Self {
        Self {
            direction: p.path.direction,
            model: p.model,
        }
    }
    /// "down-loops" / "up-loops, Houska–Diehl" (the main model is not named), in the
    /// current language.
    pub fn label(&self, main_model: Model) -> String {
        let d = Common::direction(self.direction).t();
        if self.model == main_model {
            d.to_string()
        } else {
            Fl::RunWithModel.fill(&[("dir", &d), ("model", &Common::model(self.model).t())])
        }
    }
    /// The run's colour: its direction's, dimmed for the Houska–Diehl model — whichever
    /// model is the main one, so switching the model does not swap the runs' colours.
    pub fn colour(&self) -> Color32 {
        theme::run_colour(self.direction, self.model)
    }
}
