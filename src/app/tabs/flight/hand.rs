//! "Fly it yourself": the student's hand on the steering of the Flight tab's run.
//!
//! The hand sets the roll rate in the paper's model (eq. 13's φ̇_b, within its 0.4 rad/s
//! limit: [`crate::sim::steering`], docs/MODEL.md "Flying by hand"). Three ways in, one
//! input u ∈ [−1, 1] sent to the live run as [`Action::Steer`] when it changes:
//! - ← / → held, while the Flight tab shows and no slider or text field has the keyboard
//!   (a focused slider keeps its arrows: the hand never steals them);
//! - the pointer (a finger, the mouse) held on the left or right half of the view;
//! - the text layer's "Steer left" / "Steer right" buttons, for a screen reader: each press
//!   steers for [`crate::sim::steering::PRESS_S`] of simulated time (0.1 rad of roll), whatever the speed the run
//!   plays at, so repeated presses steer by repeated nudges.

use crate::app::control::Control;
use crate::app::engine::live::LiveRun;
use crate::app::i18n::flight::Fl;
use crate::app::tab::Action;
use crate::sim::Steering;
use egui::{Key, Rect, Response, Ui};

/// The link's entry for the mode (`steering=manual`); the autopilot writes none.
pub const LINK_KEY: &str = "steering";

/// Take `steering=manual` (or `=autopilot`) out of a link's `rest`: what is left, the
/// mode it names (None: none), and a warning naming a value it cannot read.
pub fn split_link(rest: &str) -> (String, Option<bool>, Option<String>) {
    let (mut on, mut warning) = (None, None);
    // The rest keeps the '#' it has (`permalink::split_view`'s does).
    let (hash, text) = rest.strip_prefix('#').map_or(("", rest), |t| ("#", t));
    let left: Vec<&str> = text
        .split('&')
        .filter(|pair| match pair.trim().split_once('=') {
            Some((k, v)) if k.trim() == LINK_KEY => {
                match v.trim() {
                    "manual" => on = Some(true),
                    "autopilot" => on = Some(false),
                    other => {
                        warning = Some(format!(
                        "{} ({LINK_KEY}={other}): \"manual\" or \"autopilot\"; the autopilot flies",
                        Fl::FlyYourself.t()
                    ))
                    }
                }
                false
            }
            _ => true,
        })
        .collect();
    (format!("{hash}{}", left.join("&")), on, warning)
}

/// The hand: whether it steers, and what it held last frame.
#[derive(Clone, Debug, Default)]
pub struct Hand {
    /// "Fly it yourself" is on.
    pub on: bool,
    /// The input the keys or the pointer held last frame (sent when it changes).
    held: f64,
    /// A text-layer press (−1 left, +1 right) to send with the next frame.
    press: Option<f64>,
}

impl Hand {
    /// The "Fly it yourself" switch (`flight-steer`), drawn on the view and in the text
    /// layer.
    pub fn switch(&self, tab: &'static str) -> Control {
        Control::tab_toggle(
            tab,
            "steer",
            Fl::FlyYourself.t(),
            Fl::FlyYourselfTip.t(),
            self.on,
        )
    }

    /// The text layer's steering buttons (`flight-steer-left`, `flight-steer-right`), while
    /// the hand steers.
    pub fn buttons(&self, tab: &'static str) -> Vec<Control> {
        if !self.on {
            return Vec::new();
        }
        [
            ("steer-left", Fl::SteerLeft),
            ("steer-right", Fl::SteerRight),
        ]
        .into_iter()
        .map(|(id, label)| {
            Control::button(
                format!("{tab}-{id}"),
                label.t().into(),
                Fl::SteerTip.t().into(),
                Action::press(tab, id),
            )
        })
        .collect()
    }

    /// A press of one of its controls (`steer` with the switch's new state, `steer-left`,
    /// `steer-right`); None if `id` is not the hand's.
    pub fn on_press(&mut self, id: &str, arg: &serde_json::Value) -> Option<()> {
        match id {
            "steer" => {
                self.on = arg.as_bool()?;
                self.held = 0.0;
                self.press = None;
            }
            "steer-left" if self.on => self.press = Some(-1.0),
            "steer-right" if self.on => self.press = Some(1.0),
            "steer-left" | "steer-right" => {}
            _ => return None,
        }
        Some(())
    }

    /// Read the keys and the pointer on the view (`view`, drawn in `rect`) and queue what the
    /// run must be told: the mode when the run's differs (also a run just restarted, which
    /// starts under the autopilot), a text-layer press, or a changed held input.
    pub fn frame(
        &mut self,
        ui: &Ui,
        view: &Response,
        rect: Rect,
        run: &LiveRun,
        actions: &mut Vec<Action>,
    ) {
        if run.crashed().is_some() {
            return;
        }
        let held = if self.on { held(ui, view, rect) } else { 0.0 };
        let flying = run.steering();
        let dt = run.params().sim.dt_s;
        let steer = if flying.is_manual() != self.on {
            Some(if self.on {
                Steering::manual(held)
            } else {
                Steering::Autopilot
            })
        } else if let Some(u) = self.press.take() {
            Some(Steering::press(u, dt))
        } else {
            (self.on && held != self.held).then(|| Steering::manual(held))
        };
        self.held = held;
        actions.extend(steer.map(Action::Steer));
        if self.on && held != 0.0 {
            // Keep drawing while a key or the pointer is held (the run steps each frame).
            ui.ctx().request_repaint();
        }
    }

    /// The text layer's readout while the hand steers: which way the kite is rolled, and so
    /// turns (a positive roll turns it clockwise as seen from the ship: right), in whole
    /// degrees; a screen reader user steering by presses hears where the bar is.
    pub fn readout(&self, roll_rad: f64) -> Option<(&'static str, String, String)> {
        if !self.on {
            return None;
        }
        let deg = roll_rad.to_degrees();
        let roll = crate::app::i18n::num(deg.abs(), 0);
        let value = match deg.round() {
            d if d > 0.0 => Fl::HandRollRight.fill(&[("roll", &roll)]),
            d if d < 0.0 => Fl::HandRollLeft.fill(&[("roll", &roll)]),
            _ => Fl::HandRollLevel.t().into(),
        };
        Some(("steering", Fl::HandReadout.t().into(), value))
    }

    /// The hint over the view while the hand steers: how to steer, and the roll now, °.
    pub fn hint(&self, roll_rad: f64) -> Option<String> {
        self.on.then(|| {
            let roll = crate::app::i18n::num(roll_rad.to_degrees(), 0);
            Fl::HandHint.fill(&[("roll", &roll)])
        })
    }
}

/// What the keys or the pointer hold now: ← −1, → +1 (both: 0), else the pointer held on the
/// left (−1) or right (+1) half of the view. The arrows are the hand's unless a text field or
/// a widget that drags other than the view (a slider, a number field) has the keyboard.
fn held(ui: &Ui, view: &Response, rect: Rect) -> f64 {
    let ctx = ui.ctx();
    let arrows_elsewhere = ctx.text_edit_focused()
        || ctx
            .memory(|m| m.focused())
            .filter(|id| *id != view.id)
            .and_then(|id| ctx.read_response(id))
            .is_some_and(|r| r.sense.senses_drag());
    if !arrows_elsewhere {
        // A focused button keeps ← / → for the hand: egui would move the focus with them.
        if let Some(id) = ctx.memory(|m| m.focused()) {
            let filter = egui::EventFilter {
                horizontal_arrows: true,
                ..Default::default()
            };
            ctx.memory_mut(|m| m.set_focus_lock_filter(id, filter));
        }
        let (l, r) = ui.input(|i| (i.key_down(Key::ArrowLeft), i.key_down(Key::ArrowRight)));
        let keys = f64::from(u8::from(r)) - f64::from(u8::from(l));
        if l || r {
            return keys;
        }
    }
    if view.is_pointer_button_down_on() {
        if let Some(p) = ui.input(|i| i.pointer.interact_pos()) {
            return if p.x < rect.center().x { -1.0 } else { 1.0 };
        }
    }
    0.0
}
