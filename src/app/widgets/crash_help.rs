//! After a crash: what happened and why in plain words, and one click back to the last
//! settings that flew. "Try a bigger figure" is what a class does first, and a figure the
//! controller cannot follow ends in a crash whose core reason ("colatitude 90.0° ≥ 90°")
//! says what the kite did, not what the student changed; this module says the latter.

use crate::app::control::Control;
use crate::app::i18n::controls::Ctl;
use crate::app::i18n::crash::crash_explanation;
use crate::app::i18n::num;
use crate::app::tab::{Action, Shared};
use crate::app::widgets::spot::{outline, Spot};
use crate::sim::Params;
use egui::{RichText, Ui};

/// Distinct parameters that flew at least one whole averaged loop without crashing, oldest
/// first, at most this many. The paper's defaults are always the first (they fly).
const HISTORY: usize = 8;

/// The settings that flew, newest last; the defaults first, never removed.
#[derive(Clone, Debug)]
pub struct LastGood {
    history: Vec<Params>,
}

impl Default for LastGood {
    fn default() -> Self {
        Self {
            history: vec![Params::default()],
        }
    }
}

impl LastGood {
    /// `p` flew a loop: it becomes the newest good settings.
    pub fn flew(&mut self, p: &Params) {
        if self.history.last() == Some(p) {
            return;
        }
        if let Some(i) = self.history.iter().skip(1).position(|q| q == p) {
            self.history.remove(i + 1);
        }
        self.history.push(p.clone());
        if self.history.len() > HISTORY {
            self.history.remove(1);
        }
    }

    /// `p` crashed later on (e.g. a 30° × 10° figure flies loops and crashes after 101 s):
    /// it no longer counts as good.
    pub fn crashed(&mut self, p: &Params) {
        if let Some(i) = self.history.iter().skip(1).position(|q| q == p) {
            self.history.remove(i + 1);
        }
    }

    /// The newest good settings other than `current` (the defaults if none).
    pub fn best(&self, current: &Params) -> &Params {
        self.history
            .iter()
            .rev()
            .find(|q| *q != current)
            .unwrap_or(&self.history[0])
    }
}

/// The crash explanation and its button, for the flight view's crash box: what happened,
/// the likely cause and what to try ([`crash_explanation`]), the core's reason, and "Back to
/// the last settings that flew".
pub fn crash_box(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    let (Some(c), Some(cause)) = (shared.run.crashed(), shared.run.crash_cause()) else {
        return;
    };
    let text = crash_explanation(cause, c);
    ui.label(RichText::new(&text.what).strong());
    ui.label(RichText::new(&text.why).strong());
    ui.label(&text.try_this);
    ui.label(
        RichText::new(Ctl::KiteDid.fill(&[("reason", &text.reason)]))
            .small()
            .weak(),
    );
    back_to_good_control().show(ui, actions);
}

/// The crash card where a tab has room for it in its column (the Towing tab): the
/// [`crash_box`] in a group frame, nothing while the run flies. The Flight tab lays the
/// same box over its sphere.
pub fn crash_card(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    if shared.run.crashed().is_none() {
        return;
    }
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.set_width(ui.available_width());
        crash_box(ui, shared, actions);
    });
}

/// "Back to the last settings that flew": the crash card's way out.
pub fn back_to_good_control() -> Control {
    Control::button(
        "back-to-good",
        Ctl::BackToGood.t().into(),
        Ctl::BackToGoodTip.t().into(),
        Action::BackToLastGood,
    )
}

/// The autopilot's tracking quality: the RMS distance of the kite from its target point
/// since averaging started (the core's `tracking_rms_m`, 0 before). Outlined while the
/// lesson points at it ([`Spot::Tracking`]).
pub fn tracking(ui: &mut Ui, shared: &Shared) {
    let o = shared.run.output();
    let text = if o.tracking_rms_m > 0.0 {
        Ctl::Tracking.fill(&[("d", &num(o.tracking_rms_m, 1))])
    } else {
        Ctl::TrackingLater.fill(&[("t", &num(shared.run.discard_s(), 0))])
    };
    let r = crate::app::widgets::sliders::hover(
        ui.label(text),
        Ctl::TrackingIdea.t(),
        Ctl::TrackingTech.t(),
    );
    outline(ui, r.rect.expand(4.0), shared.highlight, Spot::Tracking);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wide(w: f64) -> Params {
        let mut p = Params::default();
        p.path.width_deg = w;
        p
    }

    #[test]
    fn the_newest_good_settings_other_than_the_current_are_restored() {
        let mut g = LastGood::default();
        assert_eq!(g.best(&wide(110.0)), &Params::default());
        g.flew(&wide(50.0));
        g.flew(&wide(60.0));
        assert_eq!(g.best(&wide(110.0)), &wide(60.0));
        // The current settings are never "back".
        assert_eq!(g.best(&wide(60.0)), &wide(50.0));
        // Settings that flew loops and then crashed drop out.
        g.crashed(&wide(60.0));
        assert_eq!(g.best(&wide(110.0)), &wide(50.0));
        // The defaults stay, whatever crashes.
        g.crashed(&Params::default());
        g.crashed(&wide(50.0));
        assert_eq!(g.best(&wide(110.0)), &Params::default());
    }

    #[test]
    fn every_cause_is_named_in_its_explanation() {
        use crate::app::i18n::crash::crash_explanation_in;
        use crate::app::i18n::Lang;
        use crate::sim::{Crash, CrashCause, CrashReason};
        let c = Crash {
            time_s: 3.0,
            at_start: false,
            reason: CrashReason::OverZenith,
        };
        for (cause, word) in [
            (CrashCause::TooLittleWind, "too little wind"),
            (
                CrashCause::TooLittleApparentWind {
                    apparent_m_s: 2.0,
                    true_m_s: 7.0,
                    ship_m_s: 5.0,
                    least_m_s: 3.0,
                },
                "too little apparent wind",
            ),
            (CrashCause::TooTight, "too tight"),
            (CrashCause::TooLarge, "too large"),
            (CrashCause::TooLow, "too low"),
            (CrashCause::SpunTooFast, "negative drag"),
            (CrashCause::FlownByHand, "you were steering"),
            (CrashCause::Other, "lost the figure"),
        ] {
            let why = crash_explanation_in(Lang::En, cause, &c).why;
            assert!(why.starts_with("Likely cause: "), "{why}");
            assert!(why.contains(word), "{cause:?}");
        }
    }

    #[test]
    fn the_history_is_bounded_and_keeps_the_defaults() {
        let mut g = LastGood::default();
        for k in 0..20 {
            g.flew(&wide(30.0 + k as f64));
        }
        assert_eq!(g.history.len(), HISTORY);
        assert_eq!(g.history[0], Params::default());
        assert_eq!(g.best(&Params::default()), &wide(49.0));
    }
}
