//! What the page's parallel text layer says, as plain data: the summary, the readouts and
//! the controls with the [`Action`] each one dispatches. Built natively and in the page
//! alike (so it is tested without a browser); `dom.rs` only writes it into HTML and hands
//! the controls' clicks and values back.

pub use crate::app::control::{Control, Does, Kind};

/// The text layer at one moment.
#[derive(Clone, Debug, Default)]
pub struct Content {
    /// `<html lang>` of the text (`en`, `fr`).
    pub lang: &'static str,
    /// The skip link's text.
    pub skip: String,
    /// The page's title (the browser tab, the window list, a screen reader's first words).
    pub title: String,
    /// The canvas's accessible name, and the one of egui's hidden text box.
    pub canvas_label: String,
    pub agent_label: String,
    pub summary_heading: String,
    /// The screen summary: what the simulation shows, its state in one sentence, a hint.
    pub summary: Vec<String>,
    pub readouts_heading: String,
    pub readouts: Vec<Readout>,
    pub controls_heading: String,
    pub groups: Vec<Group>,
}

/// A readout: read on demand, never announced.
#[derive(Clone, Debug, PartialEq)]
pub struct Readout {
    /// Its id in the page (`a11y-r-` and this).
    pub id: &'static str,
    pub label: String,
    pub value: String,
}

impl Readout {
    /// Its line as the page writes it ("Verdict: …", "Verdict : …" in French).
    pub fn line(&self) -> String {
        crate::app::i18n::access::Ax::ReadoutLine
            .fill(&[("label", &self.label), ("value", &self.value)])
    }
}

/// A group of controls under a name (a `<fieldset>`).
#[derive(Clone, Debug)]
pub struct Group {
    pub id: &'static str,
    pub label: String,
    pub controls: Vec<Control>,
}

impl Content {
    /// The control with this id, if any.
    pub fn control(&self, id: &str) -> Option<&Control> {
        self.groups
            .iter()
            .flat_map(|g| &g.controls)
            .find(|c| c.id == id)
    }

    /// Every control id in order (what the page's structure is built of).
    pub fn control_ids(&self) -> Vec<&str> {
        self.groups
            .iter()
            .flat_map(|g| g.controls.iter().map(|c| c.id.as_str()))
            .collect()
    }
}
