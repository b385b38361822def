//! The class log: the runs a class recorded ("Add this run", key A, on the tabs whose
//! [`crate::app::Tab::logged_runs`] say so), kept by the browser across tabs and reloads,
//! flown again from a row's link, saved as CSV, JSON or a sheet to print. Its rows are
//! [`LogRow`]s: loop averages, never a value of one instant.
//!
//! Both layers draw the same [`Control`]s ([`bar_controls`], [`window_controls`]); the
//! text layer reads the rows as one readout ([`readout`]).

use super::learn;
use super::pipeline::Pipeline;
use super::platform;
use super::registry::Registry;
use crate::app::control::Control;
use crate::app::formats::class_log::{self, LogRow, SheetWords};
use crate::app::i18n::common::Common;
use crate::app::i18n::log::Lg;
use crate::app::i18n::num;
use crate::app::tab::{Action, File, LogAction, LogFile, LogWindow, Shared};
use egui::{RichText, Ui};

/// The widest a column's heading is drawn before it wraps, points.
const HEADING_WIDTH: f32 = 78.0;

/// Each row's buttons: Fly, Compare with now, Remove.
const ROW_BUTTONS: usize = 3;

/// Where the browser keeps the log (`kiteloop.` and this, in local storage).
const STORE_KEY: &str = "log";

/// The log's rows and its window.
#[derive(Default)]
pub struct ClassLog {
    pub rows: Vec<LogRow>,
    pub window: LogWindow,
}

impl ClassLog {
    /// The log this browser kept (empty if none), and a warning if it could not be read.
    pub fn load() -> (Self, Option<String>) {
        let Some(text) = platform::load_pref(STORE_KEY) else {
            return (Self::default(), None);
        };
        match class_log::from_json(&text) {
            Ok(rows) => (
                Self {
                    rows,
                    ..Self::default()
                },
                None,
            ),
            Err(why) => (Self::default(), Some(Lg::Unreadable.fill(&[("why", &why)]))),
        }
    }

    /// Keep the rows in the browser (after every change, so a reload loses nothing).
    fn store(&self) {
        platform::save_pref(STORE_KEY, &class_log::to_json(&self.rows));
    }

    /// Record the showing tab's logged runs as rows: what to say (and how many were added).
    fn add(&mut self, tabs: &Registry, runs: &Pipeline, params: &crate::sim::Params) -> String {
        let tab = tabs.current();
        let n = tab.logged_runs();
        if n == 0 {
            return Lg::NotHere.t().into();
        }
        let live = runs.live();
        let link = tab.link(params);
        let new: Option<Vec<LogRow>> = (0..n.min(live.len()))
            .map(|i| LogRow::of(tab.key(), &link, live.sim_of(i).params(), &live.run(i).avg))
            .collect();
        let Some(new) = new else {
            return Lg::NotYet.t().into();
        };
        let first = self.rows.len() + 1;
        let loops = new.first().map_or(0, |r| r.loops);
        self.rows.extend(new);
        self.store();
        if n == 2 {
            Lg::AddedTwo.fill(&[("a", &first), ("b", &(first + 1))])
        } else {
            Lg::Added.fill(&[("n", &first), ("loops", &loops)])
        }
    }
}

/// Carry out `a` on the log kept in `log`: the action it leads to (a message, a file to
/// save, a link to open), if any.
pub fn apply(
    log: &mut ClassLog,
    a: LogAction,
    (tabs, runs, params): (&Registry, &Pipeline, &crate::sim::Params),
    lesson: Option<usize>,
) -> Option<Action> {
    match a {
        LogAction::Add => return Some(Action::Flash(log.add(tabs, runs, params))),
        LogAction::Show(on) => {
            log.window = if on {
                LogWindow::Open
            } else {
                LogWindow::Closed
            }
        }
        LogAction::Fly(i) => return log.rows.get(i).map(|r| Action::OpenLink(r.link.clone())),
        LogAction::Compare(i) => return log.rows.get(i).map(|r| compare_link(i, r, params)),
        LogAction::Remove(i) if i < log.rows.len() => {
            log.rows.remove(i);
            log.store();
            return Some(Action::Flash(Lg::Removed.fill(&[("n", &(i + 1))])));
        }
        LogAction::Remove(_) => {}
        LogAction::Clear(false) => log.window = LogWindow::AskingToClear,
        LogAction::Clear(true) => {
            log.rows.clear();
            log.store();
            log.window = LogWindow::Open;
            return Some(Action::Flash(Lg::Cleared.t().into()));
        }
        LogAction::KeepRows => log.window = LogWindow::Open,
        LogAction::Save(kind) => return Some(Action::Save(file(tabs, &log.rows, kind, lesson))),
    }
    None
}

/// The Compare tab's link that flies row `i` (A) against the settings `now` (B), or a
/// message when they are the same.
fn compare_link(i: usize, row: &LogRow, now: &crate::sim::Params) -> Action {
    let params_only: Vec<&str> = row
        .link
        .split('&')
        .filter(|e| {
            let k = e.split('=').next().unwrap_or("");
            k == crate::app::formats::permalink::PRESET_KEY || crate::sim::keys::spec(k).is_some()
        })
        .collect();
    let (row_params, _) = crate::app::formats::permalink::parse_permalink(&params_only.join("&"));
    let a: Vec<String> = crate::sim::keys::differing(&row_params, now)
        .into_iter()
        .map(|(k, v)| format!("{k}:{v}"))
        .collect();
    if a.is_empty() {
        return Action::Flash(Lg::SameAsNow.fill(&[("n", &(i + 1))]));
    }
    let base = crate::app::formats::permalink::to_permalink(now);
    let base = if base.is_empty() {
        String::new()
    } else {
        format!("{base}&")
    };
    Action::OpenLink(format!("view=compare&{base}a={}&b=", a.join(",")))
}

/// The log as the file `kind`.
fn file(tabs: &Registry, rows: &[LogRow], kind: LogFile, lesson: Option<usize>) -> File {
    match kind {
        LogFile::Csv => File::new("kiteloop-log.csv", "text/csv", class_log::to_csv(rows)),
        LogFile::Json => File::new(
            "kiteloop-log.json",
            "application/json",
            class_log::to_json(rows),
        ),
        LogFile::Sheet => File::new("kiteloop-log.html", "text/html", sheet(tabs, rows, lesson)),
    }
}

/// The column headings of the window and the sheet.
fn headings() -> Vec<String> {
    [
        Lg::ColRow,
        Lg::ColTab,
        Lg::ColDirection,
        Lg::ColModel,
        Lg::ColWind,
        Lg::ColAngle,
        Lg::ColShip,
        Lg::ColLoops,
        Lg::ColTraction,
        Lg::ColForward,
        Lg::ColSide,
        Lg::ColSwing,
        Lg::ColSwingPct,
        Lg::ColDel,
    ]
    .iter()
    .map(|h| h.t().to_string())
    .collect()
}

/// The label of the tab with key `key` (the key itself if no tab has it).
fn tab_label(tabs: &Registry, key: &str) -> String {
    tabs.iter()
        .find(|t| t.key() == key)
        .map_or_else(|| key.to_string(), |t| t.label(false).to_string())
}

/// Row `i`'s cells as the page writes them, in [`headings`]' order.
fn cells(tabs: &Registry, i: usize, r: &LogRow) -> Vec<String> {
    let kn = |n: f64| num(n / 1e3, 2);
    vec![
        (i + 1).to_string(),
        tab_label(tabs, &r.tab),
        Common::direction_key(&r.direction).t().into(),
        Common::model_key(&r.model).t().into(),
        num(r.wind_m_s, 1),
        num(r.wind_angle_deg, 0),
        num(r.ship_speed_m_s, 1),
        r.loops.to_string(),
        format!(
            "{} ± {}",
            kn(r.traction_mean_n),
            kn(r.traction_standard_error_n)
        ),
        kn(r.forward_mean_n),
        kn(r.side_mean_n),
        kn(r.swing_n),
        num(r.swing_pct, 0),
        kn(r.del_n),
    ]
}

/// The sheet to print: the open lesson's question on top, the table, what its numbers are.
fn sheet(tabs: &Registry, rows: &[LogRow], lesson: Option<usize>) -> String {
    let question = lesson.map(|step| {
        Lg::SheetQuestion.fill(&[
            ("n", &(step + 1)),
            ("title", &learn::title(step)),
            ("question", &learn::question_text(step)),
        ])
    });
    class_log::sheet_html(&SheetWords {
        lang: crate::app::i18n::lang().code(),
        title: Lg::SheetTitle.t().into(),
        question,
        headings: headings(),
        cells: rows
            .iter()
            .enumerate()
            .map(|(i, r)| cells(tabs, i, r))
            .collect(),
        footer: Lg::SheetFooter.fill(&[("site", &platform::link_for(""))]),
    })
}

/// "Add this run" (on a tab that logs, off until its run has a whole loop) and the log's
/// window toggle.
pub fn bar_controls(shared: &Shared, tabs: &Registry) -> Vec<Control> {
    let mut out = Vec::new();
    if tabs.current().logged_runs() > 0 {
        let looped = shared.run.run(0).avg.cycles() > 0;
        out.push(
            Control::button(
                "log-add",
                Lg::Add.t().into(),
                Lg::AddTip.t().into(),
                Action::Log(LogAction::Add),
            )
            .disabled_because(!looped, Lg::AddWait.t()),
        );
    }
    let open = shared.log_window != LogWindow::Closed;
    out.push(Control::toggle(
        "log",
        Lg::Log.fill(&[("n", &shared.log.len())]),
        Lg::LogTip.t().into(),
        open,
        Action::Log(LogAction::Show(!open)),
    ));
    out
}

/// The open window's buttons: per row Fly, Compare and Remove, then the files, Clear (or its
/// question) and Close.
pub fn window_controls(shared: &Shared) -> Vec<Control> {
    if shared.log_window == LogWindow::Closed {
        return Vec::new();
    }
    let mut out = Vec::new();
    for i in 0..shared.log.len() {
        let n = [("n", &(i + 1) as &dyn std::fmt::Display)];
        out.push(Control::button(
            format!("log-fly-{}", i + 1),
            Lg::Fly.fill(&n),
            Lg::FlyTip.fill(&n),
            Action::Log(LogAction::Fly(i)),
        ));
        out.push(Control::button(
            format!("log-compare-{}", i + 1),
            Lg::Compare.fill(&n),
            Lg::CompareTip.fill(&n),
            Action::Log(LogAction::Compare(i)),
        ));
        out.push(Control::button(
            format!("log-remove-{}", i + 1),
            Lg::Remove.fill(&n),
            Lg::RemoveTip.fill(&n),
            Action::Log(LogAction::Remove(i)),
        ));
    }
    out.extend(file_controls(shared));
    out.push(Control::button(
        "log-close",
        Lg::Close.t().into(),
        Lg::CloseTip.t().into(),
        Action::Log(LogAction::Show(false)),
    ));
    out
}

/// The files, and Clear or its question.
fn file_controls(shared: &Shared) -> Vec<Control> {
    let empty = shared.log.is_empty();
    let save = |id: &str, label: Lg, tip: Lg, kind| {
        Control::button(
            format!("log-{id}"),
            label.t().into(),
            tip.t().into(),
            Action::Log(LogAction::Save(kind)),
        )
        .disabled_if(empty)
    };
    let mut out = vec![
        save("csv", Lg::Csv, Lg::CsvTip, LogFile::Csv),
        save("json", Lg::Json, Lg::JsonTip, LogFile::Json),
        save("sheet", Lg::Sheet, Lg::SheetTip, LogFile::Sheet),
    ];
    if shared.log_window == LogWindow::AskingToClear {
        out.push(Control::button(
            "log-clear-sure",
            Lg::ClearSure.fill(&[("n", &shared.log.len())]),
            Lg::ClearSureTip.t().into(),
            Action::Log(LogAction::Clear(true)),
        ));
        out.push(Control::button(
            "log-keep",
            Lg::Keep.t().into(),
            Lg::KeepTip.t().into(),
            Action::Log(LogAction::KeepRows),
        ));
    } else {
        out.push(
            Control::button(
                "log-clear",
                Lg::Clear.t().into(),
                Lg::ClearTip.t().into(),
                Action::Log(LogAction::Clear(false)),
            )
            .disabled_if(empty),
        );
    }
    out
}

/// Row `i` in one sentence (the text layer's, and a phone's log).
fn row_sentence(tabs: &Registry, i: usize, r: &LogRow) -> String {
    let kn = |n: f64| num(n / 1e3, 2);
    Lg::ReadoutRow.fill(&[
        ("n", &(i + 1)),
        ("tab", &tab_label(tabs, &r.tab)),
        ("direction", &Common::direction_key(&r.direction).t()),
        ("model", &Common::model_key(&r.model).t()),
        ("wind", &num(r.wind_m_s, 1)),
        ("angle", &num(r.wind_angle_deg, 0)),
        ("ship", &num(r.ship_speed_m_s, 1)),
        ("traction", &kn(r.traction_mean_n)),
        ("se", &kn(r.traction_standard_error_n)),
        ("forward", &kn(r.forward_mean_n)),
        ("side", &kn(r.side_mean_n)),
        ("swing", &kn(r.swing_n)),
        ("del", &kn(r.del_n)),
        ("loops", &r.loops),
    ])
}

/// What the text layer reads of the log: every row in a sentence.
pub fn readout(shared: &Shared, tabs: &Registry) -> (&'static str, String, String) {
    let value = if shared.log.is_empty() {
        Lg::ReadoutNone.t().to_string()
    } else {
        let rows: Vec<String> = (shared.log.iter().enumerate())
            .map(|(i, r)| row_sentence(tabs, i, r))
            .collect();
        rows.join("; ")
    };
    ("class-log", Lg::Readout.t().into(), value)
}

/// The log's window while open: the table (scrolls both ways on a small screen), each row
/// with its Fly and Remove buttons, then the files, Clear and Close.
pub fn window(ctx: &egui::Context, shared: &Shared, tabs: &Registry, actions: &mut Vec<Action>) {
    if shared.log_window == LogWindow::Closed {
        return;
    }
    let mut open = true;
    let screen = ctx.content_rect();
    let max = screen.size() * egui::vec2(0.96, 0.7);
    // Below the top bar (its buttons stay in sight), over the middle of the view.
    egui::Window::new(Lg::Title.t())
        .id(egui::Id::unique("class_log_window"))
        .open(&mut open)
        .max_size(max)
        .default_width(max.x.min(1240.0))
        .pivot(egui::Align2::CENTER_TOP)
        .default_pos(screen.center_top() + egui::vec2(0.0, 0.12 * screen.height()))
        .show(ctx, |ui| {
            let controls = window_controls(shared);
            let (rows, rest) = controls.split_at(ROW_BUTTONS * shared.log.len());
            if shared.log.is_empty() {
                ui.label(Lg::Empty.t());
            } else {
                table(ui, shared, tabs, rows, actions);
            }
            ui.horizontal_wrapped(|ui| {
                for c in rest {
                    c.show(ui, actions);
                }
            });
        });
    if !open {
        actions.push(Action::Log(LogAction::Show(false)));
    }
}

/// The rows as a striped grid, each after its buttons (`buttons`, [`ROW_BUTTONS`] a row).
fn table(
    ui: &mut Ui,
    shared: &Shared,
    tabs: &Registry,
    buttons: &[Control],
    actions: &mut Vec<Action>,
) {
    if shared.narrow {
        // A phone: each row in a sentence above its buttons (a table would scroll sideways).
        egui::ScrollArea::vertical()
            .max_height(ui.ctx().content_rect().height() * 0.5)
            .show(ui, |ui| {
                for (i, r) in shared.log.iter().enumerate() {
                    ui.label(row_sentence(tabs, i, r));
                    ui.horizontal_wrapped(|ui| {
                        for c in &buttons[ROW_BUTTONS * i..ROW_BUTTONS * (i + 1)] {
                            c.show(ui, actions);
                        }
                    });
                    ui.separator();
                }
            });
        return;
    }
    egui::ScrollArea::both()
        .max_height(ui.ctx().content_rect().height() * 0.55)
        .auto_shrink([false, true])
        .show(ui, |ui| {
            egui::Grid::new("class log rows")
                .striped(true)
                .show(ui, |ui| {
                    // The buttons first: a wide table scrolls, and they stay in sight.
                    for _ in 0..ROW_BUTTONS {
                        ui.label("");
                    }
                    // Headings wrap to a few words a line, so more columns fit a laptop.
                    for h in headings() {
                        ui.scope(|ui| {
                            ui.set_max_width(HEADING_WIDTH);
                            ui.add(egui::Label::new(RichText::new(h).strong()).wrap());
                        });
                    }
                    ui.end_row();
                    for (i, r) in shared.log.iter().enumerate() {
                        for c in &buttons[ROW_BUTTONS * i..ROW_BUTTONS * (i + 1)] {
                            c.show(ui, actions);
                        }
                        for c in cells(tabs, i, r) {
                            ui.label(c);
                        }
                        ui.end_row();
                    }
                });
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_and_the_sheet_have_a_cell_per_heading() {
        let row = LogRow {
            tab: "flight".into(),
            link: String::new(),
            direction: "up".into(),
            model: "seed".into(),
            wind_m_s: 7.0,
            wind_angle_deg: 0.0,
            ship_speed_m_s: 0.0,
            loops: 4,
            traction_mean_n: 1500.0,
            traction_standard_error_n: 12.0,
            forward_mean_n: 1200.0,
            side_mean_n: -3.0,
            swing_n: 800.0,
            swing_pct: 53.3,
            del_n: 400.0,
        };
        let tabs = Registry::new(crate::app::tabs::all());
        assert_eq!(cells(&tabs, 0, &row).len(), headings().len());
        assert_eq!(cells(&tabs, 0, &row)[1], "Flight");
        assert_eq!(cells(&tabs, 0, &row)[8], "1.50 ± 0.01");
        let page = sheet(&tabs, &[row], Some(2));
        assert!(
            page.contains(&learn::title(2).replace('&', "&amp;")),
            "{page}"
        );
    }
}
