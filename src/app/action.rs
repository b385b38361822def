//! How the page changes the app: every control of either layer (egui's widgets, the text
//! layer's HTML) and every shortcut queues an [`Action`], applied at the end of the frame
//! (`shell/actions.rs`). It imports no view, so every part of the app can speak it.

use crate::app::engine::live::Speed;
use crate::app::i18n;
use crate::sim::Params;
use serde_json::Value;

/// The shell's own files (a tab's files are its own controls: see [`Action::Press`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportKind {
    ConfigJson,
    WindowCsv,
    PhaseCsv,
    Png,
}

/// A user action, queued while drawing and applied at the end of the frame (see
/// `actions.rs`): how a view changes what is shared, since views only read [`Shared`].
#[derive(Clone, Debug)]
pub enum Action {
    /// Set one parameter (restarts the run if valid).
    Set(&'static str, Value),
    /// Set several parameters at once (one restart), validated together; the reason is
    /// shown on screen.
    SetMany(Vec<(&'static str, Value)>, String),
    /// Replace all parameters (preset, import), with the reason shown on screen.
    Replace(Box<Params>, String),
    Restart,
    /// Fire the IEC extreme operating gust now in the live run (it goes on: no restart).
    GustNow,
    /// Who steers the showing run's main run: the autopilot or the student's hand (it goes
    /// on: no restart; the Flight tab sends it, `tabs/flight/hand.rs`).
    Steer(crate::sim::Steering),
    ResetAll,
    TogglePause,
    Step,
    Speed(Speed),
    CopyLink,
    Export(ExportKind),
    /// A control of a tab's own (its job's Run and Cancel, its presets, files, toggles and
    /// form fields), answered by the tab whose key is `tab` ([`Tab::on_action`]), which alone
    /// knows what `id` means; `arg` is the control's value (a toggle's new state, a preset's
    /// index, a field's number) or null.
    Press {
        tab: &'static str,
        id: &'static str,
        arg: Value,
    },
    /// Fly these parameters (a sweep's best point) on the first tab (Flight).
    FlyThis(Box<Params>),
    DismissWarnings,
    /// Show the tab with this key ([`Tab::key`]).
    SetTab(&'static str),
    /// Write the current link into the address bar (a tab's link part changed).
    WriteUrl,
    /// Show a short message in the status bar.
    Flash(String),
    /// Dark (true) or light theme; remembered by the browser.
    SetDark(bool),
    /// Large-text projector mode on or off; remembered by the browser.
    SetProjector(bool),
    /// Open lesson step N (0-based), set up as it needs; None closes the Learn panel.
    Lesson(Option<usize>),
    /// Open the Learn panel at the remembered step, or close it.
    ToggleLearn,
    /// Go this many steps forward (or back) in the open lesson.
    LessonStep(i8),
    /// Show (true) or hide the open lesson's answer.
    ShowAnswer(bool),
    /// The traction as sound on or off.
    ToggleSound,
    /// Show the page in this language; remembered by the browser.
    SetLang(i18n::Lang),
    /// Open (true) or close the list of keyboard shortcuts.
    ShowShortcuts(bool),
    /// A step of importing a configuration (the import dialog's buttons).
    Import(Import),
    /// Save this file (the browser's download; natively, into the working directory).
    Save(File),
    /// Fly the last parameters that flew at least one loop without crashing (after a
    /// crash; see `crash_help`).
    BackToLastGood,
    /// Show (true) or hide the answer of the link's challenge.
    ChallengeAnswer(bool),
    /// A step of the class log (`shell/class_log.rs`).
    Log(LogAction),
    /// Open this permalink (without `#`) as if it had been typed in the address bar (a
    /// class-log row flown again).
    OpenLink(String),
}

/// What the class log is asked to do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogAction {
    /// Record the showing tab's runs (their loop averages) as new rows.
    Add,
    /// Show (true) or hide its window.
    Show(bool),
    /// Fly row N (0-based) again from its link.
    Fly(usize),
    /// Compare row N (0-based) with the settings now, on the Compare tab (A: the row, B: now).
    Compare(usize),
    /// Remove row N (0-based).
    Remove(usize),
    /// Clear every row: false asks first, true clears; [`LogAction::KeepRows`] answers no.
    Clear(bool),
    KeepRows,
    /// Save the log as this file.
    Save(LogFile),
}

/// The class log's window.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LogWindow {
    #[default]
    Closed,
    Open,
    /// Open, asking whether to clear every row.
    AskingToClear,
}

/// The class log's files.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogFile {
    Csv,
    Json,
    /// A one-page HTML sheet to print.
    Sheet,
}

/// A file for the user to keep: what every export of every tab makes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct File {
    /// Its name, as the browser offers it.
    pub name: &'static str,
    /// Its MIME type.
    pub mime: &'static str,
    pub bytes: Vec<u8>,
}

impl File {
    /// The file `name` of type `mime` holding `bytes` (text or binary).
    pub fn new(name: &'static str, mime: &'static str, bytes: impl Into<Vec<u8>>) -> Self {
        Self {
            name,
            mime,
            bytes: bytes.into(),
        }
    }
}

/// The steps of importing a configuration file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Import {
    /// Open the dialog with the current parameters as its text.
    Open,
    /// Choose a file (the page's file picker; its text replaces the dialog's).
    Choose,
    /// Check the text and fly its parameters, or say what is wrong with it.
    Apply,
    Cancel,
}

impl Action {
    /// A press of the tab `tab`'s control `id`, without a value.
    pub fn press(tab: &'static str, id: &'static str) -> Self {
        Action::Press {
            tab,
            id,
            arg: Value::Null,
        }
    }
}
