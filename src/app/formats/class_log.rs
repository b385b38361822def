//! The class log as data: one [`LogRow`] per run a student recorded, its settings as a link
//! and the run's phase-averaged numbers over the whole loops it had flown (never a value of
//! one instant: a row of a run that has not completed a loop is not made), and the files it
//! writes — CSV and JSON with the same fields, and a one-page sheet to print.
//!
//! The fields are facts (keys, numbers); the sheet's words come from the caller, in the
//! page's language.

use crate::sim::live::Averages;
use crate::sim::Params;
use serde::{Deserialize, Serialize};

/// One recorded run: which tab and run it was, the link that flies it again, the settings a
/// class compares at a glance, and its phase-averaged numbers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LogRow {
    /// The tab it was recorded on (its key: `flight`, `compare`, `towing`).
    pub tab: String,
    /// The permalink that flies it again (without `#`).
    pub link: String,
    /// Loop direction of the run (`down`, `up`).
    pub direction: String,
    /// Aerodynamic model of the run (`seed`, `houska-diehl`).
    pub model: String,
    /// True wind at the reference height, `wind.speed_ref_m_s`, m/s.
    pub wind_m_s: f64,
    /// True wind's angle to the course, `wind.angle_deg`, deg.
    pub wind_angle_deg: f64,
    /// The ship's speed, `ship.speed_m_s`, m/s.
    pub ship_speed_m_s: f64,
    /// Whole loops the numbers below average.
    pub loops: usize,
    /// Mean of the phase-averaged traction, N.
    pub traction_mean_n: f64,
    /// Its standard error from the per-loop means, N (0 before the second loop).
    pub traction_standard_error_n: f64,
    /// Mean of the phase-averaged forward pull on the ship, N.
    pub forward_mean_n: f64,
    /// Mean of the phase-averaged sideways pull (to port), N.
    pub side_mean_n: f64,
    /// Swing of the phase-averaged traction over a loop, max − min, N.
    pub swing_n: f64,
    /// The swing as a share of the mean, %.
    pub swing_pct: f64,
    /// Damage-equivalent load of the traction over the same loops, N.
    pub del_n: f64,
}

/// The CSV's columns: the fields of [`LogRow`], in order.
pub const COLUMNS: [&str; 15] = [
    "tab",
    "link",
    "direction",
    "model",
    "wind_m_s",
    "wind_angle_deg",
    "ship_speed_m_s",
    "loops",
    "traction_mean_n",
    "traction_standard_error_n",
    "forward_mean_n",
    "side_mean_n",
    "swing_n",
    "swing_pct",
    "del_n",
];

impl LogRow {
    /// The row of a run of `params` recorded on `tab` with link `link`, from its averages:
    /// None before its first whole loop.
    pub fn of(tab: &str, link: &str, params: &Params, avg: &Averages) -> Option<Self> {
        let s = avg.stats.as_ref().filter(|s| s.cycles > 0)?;
        let (forward, side) = avg
            .towing
            .as_ref()
            .map_or((0.0, 0.0), |t| (t.forward.mean_n, t.side.mean_n));
        Some(Self {
            tab: tab.to_string(),
            link: link.to_string(),
            direction: params.path.direction.as_str().to_string(),
            model: params.model.as_str().to_string(),
            wind_m_s: params.wind.speed_ref_m_s,
            wind_angle_deg: params.wind.angle_deg,
            ship_speed_m_s: params.ship.speed_m_s,
            loops: s.cycles,
            traction_mean_n: s.mean_n,
            traction_standard_error_n: s.standard_error_n,
            forward_mean_n: forward,
            side_mean_n: side,
            swing_n: s.amplitude_n,
            swing_pct: s.amplitude_pct,
            del_n: s.del_n,
        })
    }

    /// The row's values as the CSV writes them, in [`COLUMNS`]' order.
    fn cells(&self) -> [String; 15] {
        let n = |v: f64| format!("{v}");
        [
            csv_text(&self.tab),
            csv_text(&self.link),
            csv_text(&self.direction),
            csv_text(&self.model),
            n(self.wind_m_s),
            n(self.wind_angle_deg),
            n(self.ship_speed_m_s),
            self.loops.to_string(),
            n(self.traction_mean_n),
            n(self.traction_standard_error_n),
            n(self.forward_mean_n),
            n(self.side_mean_n),
            n(self.swing_n),
            n(self.swing_pct),
            n(self.del_n),
        ]
    }
}

/// A CSV field: quoted when it holds a comma, a quote or a line break.
fn csv_text(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The log as CSV: a header of [`COLUMNS`], one line per row (full precision, SI units as
/// the column names say).
pub fn to_csv(rows: &[LogRow]) -> String {
    let mut out = COLUMNS.join(",");
    out.push('\n');
    for r in rows {
        out.push_str(&r.cells().join(","));
        out.push('\n');
    }
    out
}

/// The log as JSON: an array of rows with the same fields as the CSV.
pub fn to_json(rows: &[LogRow]) -> String {
    serde_json::to_string_pretty(rows).expect("rows serialise")
}

/// The rows of a JSON log ([`to_json`]'s format), or why not.
pub fn from_json(text: &str) -> Result<Vec<LogRow>, String> {
    serde_json::from_str(text).map_err(|e| e.to_string())
}

/// Text for HTML: `&`, `<`, `>` and `"` escaped.
fn html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// What the printed sheet says, in the page's language.
pub struct SheetWords<'a> {
    /// The page's language code (`en`, `fr`), for `<html lang>`.
    pub lang: &'a str,
    pub title: String,
    /// The open lesson's question, if one is open (it heads the sheet).
    pub question: Option<String>,
    /// The column headings, then each row's cells, as the page shows them.
    pub headings: Vec<String>,
    pub cells: Vec<Vec<String>>,
    /// The line under the table (what the numbers are and where they came from).
    pub footer: String,
}

/// The log as a page that prints on one sheet (A4 or Letter, landscape): the lesson's
/// question on top, the table, and a line saying what the numbers are.
pub fn sheet_html(w: &SheetWords) -> String {
    let head: String = w
        .headings
        .iter()
        .map(|h| format!("<th>{}</th>", html(h)))
        .collect();
    let body: String = w
        .cells
        .iter()
        .map(|row| {
            let tds: String = row
                .iter()
                .map(|c| format!("<td>{}</td>", html(c)))
                .collect();
            format!("<tr>{tds}</tr>\n")
        })
        .collect();
    let question = w.question.as_ref().map_or(String::new(), |q| {
        format!("<p class=\"q\">{}</p>\n", html(q))
    });
    format!(
        "<!doctype html>\n<html lang=\"{lang}\"><head><meta charset=\"utf-8\">\
         <title>{title}</title>\n<style>\n{SHEET_CSS}</style></head>\n<body>\n\
         <h1>{title}</h1>\n{question}<table>\n<thead><tr>{head}</tr></thead>\n<tbody>\n{body}\
         </tbody></table>\n<p class=\"f\">{footer}</p>\n</body></html>\n",
        lang = html(w.lang),
        title = html(&w.title),
        footer = html(&w.footer),
    )
}

/// The sheet's style: one landscape page, a table that fits its width, dark text on white.
const SHEET_CSS: &str = "@page { size: landscape; margin: 12mm; }
body { font-family: sans-serif; color: #000; background: #fff; margin: 0 auto; max-width: 270mm; }
h1 { font-size: 16pt; margin: 0 0 4pt; }
p.q { font-size: 12pt; margin: 0 0 8pt; }
table { border-collapse: collapse; width: 100%; font-size: 9pt; }
th, td { border: 1px solid #444; padding: 2pt 4pt; text-align: right; }
th:first-child, td:first-child, th:nth-child(2), td:nth-child(2) { text-align: left; }
tr { break-inside: avoid; }
p.f { font-size: 8pt; margin-top: 6pt; }
";

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::phase::PhaseStats;

    fn averages(cycles: usize) -> Averages {
        Averages {
            stats: Some(PhaseStats {
                mean_n: 1234.5,
                max_n: 1500.0,
                min_n: 1000.0,
                amplitude_n: 500.0,
                amplitude_pct: 40.5,
                period_s: 7.0,
                cycles,
                loop_mean_sd_n: 3.0,
                standard_error_n: 1.5,
                del_n: 321.0,
                rainflow_cycles: 4.0,
            }),
            curve: Vec::new(),
            spread: Vec::new(),
            turns: None,
            towing: None,
            forward_curve: Vec::new(),
            theory_curve: Vec::new(),
        }
    }

    #[test]
    fn a_run_without_a_whole_loop_makes_no_row() {
        let p = Params::default();
        assert!(LogRow::of("flight", "", &p, &averages(0)).is_none());
        assert!(LogRow::of("flight", "", &p, &Averages::default()).is_none());
    }

    #[test]
    fn a_row_holds_the_loop_averages_and_round_trips_through_json() {
        let p = Params::default();
        let row = LogRow::of(
            "compare",
            "view=compare&wind.angle_deg=60",
            &p,
            &averages(3),
        )
        .expect("a row after 3 loops");
        assert_eq!(row.loops, 3);
        assert_eq!(row.traction_mean_n, 1234.5);
        assert_eq!(row.swing_pct, 40.5);
        assert_eq!(row.del_n, 321.0);
        assert_eq!(row.direction, "down");
        let rows = vec![row.clone(), row];
        assert_eq!(from_json(&to_json(&rows)).unwrap(), rows);
        assert!(from_json("[{\"tab\": 3}]").is_err());
    }

    #[test]
    fn the_csv_has_a_column_per_field_and_quotes_what_needs_it() {
        let p = Params::default();
        let mut row = LogRow::of("flight", "a=1&b=2", &p, &averages(2)).unwrap();
        row.link = "x,\"y\"".into();
        let csv = to_csv(&[row.clone()]);
        let mut lines = csv.lines();
        assert_eq!(lines.next().unwrap(), COLUMNS.join(","));
        let line = lines.next().unwrap();
        assert!(
            line.starts_with("flight,\"x,\"\"y\"\"\",down,seed,"),
            "{line}"
        );
        // Every field of the row is a column (serde's field names, in order).
        let json: serde_json::Value = serde_json::to_value(&row).unwrap();
        let keys: Vec<&str> = json
            .as_object()
            .unwrap()
            .keys()
            .map(|k| k.as_str())
            .collect();
        let mut cols = COLUMNS.to_vec();
        cols.sort_unstable();
        let mut keys_sorted = keys.clone();
        keys_sorted.sort_unstable();
        assert_eq!(keys_sorted, cols);
    }

    #[test]
    fn the_sheet_escapes_its_text_and_puts_the_question_on_top() {
        let w = SheetWords {
            lang: "fr",
            title: "Journal <classe>".into(),
            question: Some("Pourquoi & comment ?".into()),
            headings: vec!["n°".into()],
            cells: vec![vec!["1".into()]],
            footer: "fin".into(),
        };
        let page = sheet_html(&w);
        assert!(page.contains("<html lang=\"fr\">"));
        assert!(page.contains("Journal &lt;classe&gt;"));
        let q = page.find("Pourquoi &amp; comment").unwrap();
        assert!(q < page.find("<table>").unwrap());
        assert!(page.contains("size: landscape"));
    }
}
