//! The keyboard shortcuts: one table ([`SHORTCUTS`]) that both the key handling
//! ([`crate::app::KiteApp`]'s `keys`) and the on-screen list ([`overlay`], opened with `?`) read,
//! so what the list says and what the keys do cannot drift apart.

use super::registry::Registry;
use crate::app::engine::live::Speed;
use crate::app::i18n::controls::Ctl;
use crate::app::tab::Action;
use egui::{Key, RichText, Ui};

/// What a shortcut does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    /// Pause or play the flight (not while a focused button would take the key).
    PlayPause,
    Speed(Speed),
    Restart,
    /// Fire the operating gust now.
    GustNow,
    /// Show a tab (never starts anything there: the tab's own buttons do).
    /// Open the lessons at the remembered step, or close them.
    Learn,
    /// The next (+1) or previous (−1) lesson step, while the lessons are open.
    LessonStep(i8),
    /// Open the list of shortcuts.
    ShowShortcuts,
    /// Close the list of shortcuts (only taken while it is open).
    CloseShortcuts,
    /// Handled by the flight view itself once it has the keyboard focus; listed here so
    /// the overlay names it, never dispatched by the app.
    InView,
    Sound,
    /// Record the showing tab's runs in the class log.
    AddToLog,
}

/// One shortcut: the key that triggers it, how the list writes the key, and what it does.
/// `keys` and `what` are the English texts (the UI tests look them up); the list draws
/// `named` and `says`, their catalogue messages in the page's language.
pub struct Shortcut {
    /// The logical key (None for in-view keys, which the view handles itself).
    pub key: Option<Key>,
    /// The key as the overlay shows it in English.
    pub keys: &'static str,
    /// What it does, in plain English words.
    pub what: &'static str,
    /// The key's name in the page's language (None: a symbol, the same in every language).
    pub named: Option<Ctl>,
    /// What it does, in the page's language.
    pub says: Ctl,
    pub command: Command,
}

impl Shortcut {
    /// The key as the overlay shows it, in the page's language.
    pub fn keys_text(&self) -> &'static str {
        self.named.map_or(self.keys, Ctl::t)
    }
}

const fn sc(
    key: Option<Key>,
    keys: &'static str,
    what: &'static str,
    (named, says): (Option<Ctl>, Ctl),
    command: Command,
) -> Shortcut {
    Shortcut {
        key,
        keys,
        what,
        named,
        says,
        command,
    }
}

/// Every shortcut of the app, in the order the overlay lists them.
pub const SHORTCUTS: &[Shortcut] = &[
    sc(
        Some(Key::Space),
        "Space",
        "pause or play the flight (a focused button takes Space instead)",
        (Some(Ctl::KeySpace), Ctl::ScPlayPause),
        Command::PlayPause,
    ),
    sc(
        Some(Key::Num1),
        "1",
        "speed ×1: real time",
        (None, Ctl::ScX1),
        Command::Speed(Speed::X1),
    ),
    sc(
        Some(Key::Num2),
        "2",
        "speed ×10: ten times real time",
        (None, Ctl::ScX10),
        Command::Speed(Speed::X10),
    ),
    sc(
        Some(Key::Num3),
        "3",
        "speed ×100: a hundred times real time",
        (None, Ctl::ScX100),
        Command::Speed(Speed::X100),
    ),
    sc(
        Some(Key::Num4),
        "4",
        "speed max: as fast as this computer can",
        (None, Ctl::ScMax),
        Command::Speed(Speed::Max),
    ),
    sc(
        Some(Key::Num5),
        "5",
        "slow motion ×0.5: half of real time",
        (None, Ctl::ScHalf),
        Command::Speed(Speed::X0_5),
    ),
    sc(
        Some(Key::Num6),
        "6",
        "slow motion ×0.25: a quarter of real time",
        (None, Ctl::ScQuarter),
        Command::Speed(Speed::X0_25),
    ),
    sc(
        Some(Key::R),
        "R",
        "restart the flight (also after a crash)",
        (None, Ctl::ScRestart),
        Command::Restart,
    ),
    sc(
        Some(Key::G),
        "G",
        "gust now: fire the IEC extreme operating gust (10.5 s)",
        (None, Ctl::ScGust),
        Command::GustNow,
    ),
    sc(
        Some(Key::A),
        "A",
        "add this run to the class log (Flight, Compare, Towing; after its first whole loop)",
        (None, Ctl::ScAddToLog),
        Command::AddToLog,
    ),
    sc(
        Some(Key::L),
        "L",
        "open or close the guided lessons (Learn)",
        (None, Ctl::ScLearn),
        Command::Learn,
    ),
    sc(
        Some(Key::S),
        "S",
        "sound on or off: the pitch follows the traction, a tick per loop",
        (None, Ctl::ScSound),
        Command::Sound,
    ),
    sc(
        Some(Key::PageDown),
        "Page Down",
        "the next lesson step (what a presenter's clicker sends)",
        (Some(Ctl::KeyPageDown), Ctl::ScNext),
        Command::LessonStep(1),
    ),
    sc(
        Some(Key::PageUp),
        "Page Up",
        "the previous lesson step",
        (Some(Ctl::KeyPageUp), Ctl::ScPrevious),
        Command::LessonStep(-1),
    ),
    sc(
        Some(Key::Questionmark),
        "?",
        "show this list of shortcuts",
        (None, Ctl::ScShow),
        Command::ShowShortcuts,
    ),
    sc(
        Some(Key::Escape),
        "Esc",
        "close this list",
        (Some(Ctl::KeyEsc), Ctl::ScClose),
        Command::CloseShortcuts,
    ),
    sc(
        None,
        "arrow keys",
        "turn the view around the kite (click the view first)",
        (Some(Ctl::KeyArrows), Ctl::ScTurn),
        Command::InView,
    ),
    sc(
        None,
        "+ / -",
        "zoom the view in or out (click the view first)",
        (None, Ctl::ScZoom),
        Command::InView,
    ),
    sc(
        None,
        "left, right",
        "turn the wind 5° on Towing (click its view first)",
        (Some(Ctl::KeyLeftRight), Ctl::ScWind),
        Command::InView,
    ),
    sc(
        None,
        "hold left, right",
        "steer the kite on Flight while \"Fly it yourself\" is on (hold to keep rolling)",
        (Some(Ctl::KeyHoldLeftRight), Ctl::ScSteer),
        Command::InView,
    ),
];

/// The action a command queues (None for the in-view keys and the overlay's own ones,
/// which the caller handles).
pub fn action(c: Command) -> Option<Action> {
    match c {
        Command::PlayPause => Some(Action::TogglePause),
        Command::Speed(s) => Some(Action::Speed(s)),
        Command::Restart => Some(Action::Restart),
        Command::GustNow => Some(Action::GustNow),
        Command::Learn => Some(Action::ToggleLearn),
        Command::LessonStep(d) => Some(Action::LessonStep(d)),
        Command::ShowShortcuts => Some(Action::ShowShortcuts(true)),
        Command::CloseShortcuts => Some(Action::ShowShortcuts(false)),
        Command::InView => None,
        Command::Sound => Some(Action::ToggleSound),
        Command::AddToLog => Some(Action::Log(crate::app::tab::LogAction::Add)),
    }
}

/// The actions of the keys pressed this frame, from the one table [`SHORTCUTS`] and the
/// tabs' own keys (both shown by `?`). None while typing. Space goes to a focused button,
/// checkbox or tab (egui clicks it) rather than pausing: a keyboard user who tabbed to
/// "Up-loops" expects Space to pick it. A focused widget that drags (the flight view)
/// leaves Space to pause. Escape is only taken while the list is open (`open`), so it
/// still closes menus elsewhere.
pub fn pressed(ui: &mut Ui, open: bool, tabs: &Registry) -> Vec<Action> {
    let ctx = ui.ctx().clone();
    let mut actions = Vec::new();
    if ctx.text_edit_focused() {
        return actions;
    }
    let focused_button = ctx
        .memory(|m| m.focused())
        .and_then(|id| ctx.read_response(id))
        .is_some_and(|r| r.sense.senses_click() && !r.sense.senses_drag());
    for s in SHORTCUTS {
        let Some(key) = s.key else { continue };
        let skip = match s.command {
            Command::PlayPause => focused_button,
            Command::CloseShortcuts => !open,
            _ => false,
        };
        if !skip && ui.input_mut(|i| i.consume_key(egui::Modifiers::NONE, key)) {
            actions.extend(action(s.command));
        }
    }
    for t in tabs.shown() {
        let (key, _) = t.shortcut();
        if ui.input_mut(|i| i.consume_key(egui::Modifiers::NONE, key)) {
            actions.push(Action::SetTab(t.key()));
        }
    }
    actions
}

/// The list of shortcuts over the window, while `open`; its Close button and Escape queue
/// [`Action::ShowShortcuts`]`(false)`.
pub fn overlay(ctx: &egui::Context, open: bool, tabs: &Registry, actions: &mut Vec<Action>) {
    if !open {
        return;
    }
    let mut still = true;
    // Fits a phone: at most the screen's width less a margin; the rows scroll, with their
    // scroll bar always shown and a line saying more follows, where the screen is too low.
    let screen = ctx.content_rect();
    let width = (screen.width() - 24.0).clamp(200.0, 560.0);
    // Room for the title, the line above the rows, the line below them and Close.
    let rows_height = (screen.height() - 280.0).max(120.0);
    egui::Window::new(Ctl::Shortcuts.t())
        .id(egui::Id::unique("shortcuts_window"))
        .open(&mut still)
        .collapsible(false)
        .resizable(false)
        .default_width(width)
        .max_width(width)
        .max_height(screen.height() - 40.0)
        .anchor(egui::Align2::CENTER_CENTER, [0.0, 0.0])
        .show(ctx, |ui| list(ui, tabs, rows_height, actions));
    if !still {
        actions.push(Action::ShowShortcuts(false));
    }
}

/// The temporary memory that says whether the list's rows had more below them in sight.
const MORE_ID: &str = "shortcuts_more_below";

/// True when the shortcuts list drawn in the last frame had rows below the ones in sight
/// (tests).
pub fn more_below(ctx: &egui::Context) -> bool {
    ctx.data(|d| d.get_temp(egui::Id::unique(MORE_ID)))
        .unwrap_or(false)
}

fn list(ui: &mut Ui, tabs: &Registry, rows_height: f32, actions: &mut Vec<Action>) {
    ui.add(egui::Label::new(Ctl::ClickFirst.t()).wrap());
    ui.add_space(4.0);
    let what_width = (ui.available_width() - 110.0).max(120.0);
    let out = egui::ScrollArea::vertical()
        .id_salt("shortcuts_rows")
        .max_height(rows_height)
        .scroll_bar_visibility(egui::scroll_area::ScrollBarVisibility::AlwaysVisible)
        .show(ui, |ui| {
            egui::Grid::new("shortcuts_grid")
                .num_columns(2)
                .striped(true)
                .spacing([16.0, 4.0])
                .show(ui, |ui| {
                    let rows = SHORTCUTS.iter().map(|s| (s.keys_text(), s.says.t()));
                    let tab_rows = tabs.shown().map(|t| {
                        let (key, says) = t.shortcut();
                        (key.name(), says)
                    });
                    for (keys, says) in rows.chain(tab_rows) {
                        ui.label(RichText::new(keys).strong().monospace());
                        ui.scope(|ui| {
                            ui.set_max_width(what_width);
                            ui.add(egui::Label::new(says).wrap());
                        });
                        ui.end_row();
                    }
                });
        });
    let hidden = out.content_size.y - out.state.clamped_offset().y - out.inner_rect.height();
    // (a few points of the last row's spacing do not count)
    let more = hidden > 10.0;
    ui.ctx()
        .data_mut(|d| d.insert_temp(egui::Id::unique(MORE_ID), more));
    if more {
        let colour = ui.visuals().hyperlink_color;
        ui.label(RichText::new(Ctl::ScrollMore.t()).strong().color(colour));
    }
    ui.add_space(4.0);
    if ui.button(Ctl::Close.t()).clicked() {
        actions.push(Action::ShowShortcuts(false));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_key_is_bound_twice_and_every_bound_key_does_something() {
        for (i, a) in SHORTCUTS.iter().enumerate() {
            if let Some(k) = a.key {
                assert!(action(a.command).is_some(), "{} does nothing", a.keys);
                for b in &SHORTCUTS[i + 1..] {
                    assert_ne!(b.key, Some(k), "{} bound twice", a.keys);
                }
            } else {
                assert_eq!(a.command, Command::InView, "{} has no key", a.keys);
            }
        }
    }

    #[test]
    fn every_speed_has_its_digit_key_listed() {
        for sp in Speed::ALL {
            let listed = SHORTCUTS
                .iter()
                .find(|s| s.command == Command::Speed(sp))
                .unwrap_or_else(|| panic!("{sp:?} has no key"));
            assert_eq!(listed.keys, sp.digit().to_string(), "{sp:?}");
        }
        let slow: Vec<_> = Speed::ALL.iter().filter_map(|s| s.factor()).collect();
        assert_eq!(&slow[..3], &[0.25, 0.5, 1.0], "slow motion beside ×1");
    }

    #[test]
    fn the_english_texts_are_the_catalogue_s() {
        use crate::app::i18n::Lang;
        for s in SHORTCUTS {
            assert_eq!(s.says.text_in(Lang::En), s.what);
            let named = s.named.map(|n| n.text_in(Lang::En));
            assert_eq!(named.unwrap_or(s.keys), s.keys);
        }
    }

    #[test]
    fn every_tab_has_its_own_key() {
        let tabs = Registry::new(crate::app::tabs::all());
        let keys: Vec<Key> = tabs.iter().map(|t| t.shortcut().0).collect();
        for (i, k) in keys.iter().enumerate() {
            assert!(!keys[i + 1..].contains(k), "{k:?} shows two tabs");
            assert!(
                SHORTCUTS.iter().all(|s| s.key != Some(*k)),
                "{k:?} is a tab's and a shortcut's"
            );
        }
    }
}
