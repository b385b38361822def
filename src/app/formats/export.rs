//! File contents for the exports (config JSON in the CLI's format, CSV of the time-series
//! window and of phase-averaged curves, study results, PNG of the view) and the import.

use crate::app::engine::live::Series;
use crate::app::i18n::{files::Files, num};
use crate::sim::report::{phase_csv, write_step_csv, STEP_CSV_HEADER};
use crate::sim::study::StudyResult;
use crate::sim::{keys, Params};

/// The configuration as the CLI reads it (`kiteloop run --config FILE.json`): every parameter,
/// grouped.
pub fn config_json(p: &Params) -> String {
    serde_json::to_string_pretty(p).expect("params serialise")
}

/// Largest config accepted by the import, bytes (a full config is about 1.5 kB; the file
/// chooser checks the file's size before reading it, this checks pasted text).
pub const MAX_IMPORT_BYTES: usize = 1_000_000;

/// Parse an imported configuration (nested groups and/or dotted keys, like the CLI).
/// Errors name each bad key; text over [`MAX_IMPORT_BYTES`], text that is not JSON (or
/// nested deeper than serde_json's 128 levels) and JSON that is not an object each give one
/// error. Pure: the caller applies the result only when it is `Ok`.
pub fn import_config(text: &str) -> Result<Params, Vec<String>> {
    if text.len() > MAX_IMPORT_BYTES {
        return Err(vec![Files::TooBig.fill(&[
            ("size", &num(text.len() as f64 / 1e6, 1)),
            ("max", &num(MAX_IMPORT_BYTES as f64 / 1e6, 0)),
        ])]);
    }
    keys::params_from_json_str(text).map_err(|e| e.0.iter().map(|x| x.to_string()).collect())
}

/// The time-series window in the CLI's per-step CSV format (`kiteloop run --csv`), at the
/// window's sampling interval.
pub fn window_csv(series: &Series) -> String {
    let mut w: Vec<u8> = Vec::with_capacity(series.outputs.len() * 120 + 200);
    w.extend_from_slice(STEP_CSV_HEADER.as_bytes());
    w.push(b'\n');
    for o in series.outputs.iter() {
        write_step_csv(&mut w, o).expect("writing to memory");
    }
    String::from_utf8(w).expect("CSV is UTF-8")
}

/// The live phase-averaged curves side by side (`phase_pct` plus one column per model, N).
pub fn live_phase_csv(main: (&str, &[f64]), base: (&str, &[f64])) -> String {
    let a = format!("{}_n", main.0.replace('-', "_"));
    let b = format!("{}_n", base.0.replace('-', "_"));
    phase_csv(&[(&a, main.1), (&b, base.1)])
}

/// All eight phase-averaged curves of the study in one CSV, N.
pub fn study_csv(r: &StudyResult) -> String {
    let names: Vec<String> = r
        .cases
        .iter()
        .map(|c| format!("{}_{}_{}_n", c.case, c.run.direction, c.run.model).replace('-', "_"))
        .collect();
    let cols: Vec<(&str, &[f64])> = r
        .cases
        .iter()
        .zip(&names)
        .map(|(c, n)| (n.as_str(), &c.run.phase_curve_n[..]))
        .collect();
    phase_csv(&cols)
}

/// The study as JSON (same shape as `kiteloop study paper --format json`).
pub fn study_json(r: &StudyResult) -> String {
    serde_json::to_string_pretty(r).expect("study serialises")
}

/// Encode a screenshot as PNG (the error says why it could not be).
pub fn screenshot_png(img: &egui::ColorImage) -> Result<Vec<u8>, String> {
    let [w, h] = img.resolution();
    let mut rgba = Vec::with_capacity(w * h * 4);
    for c in img.pixels() {
        let [r, g, b, _] = c.to_srgba_unmultiplied();
        rgba.extend_from_slice(&[r, g, b, 255]);
    }
    crate::app::formats::png::encode_rgba(w as u32, h as u32, &rgba)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn config_round_trips_through_the_cli_parser() {
        let mut p = Params::default();
        keys::set_text(&mut p, "path.direction", "up").unwrap();
        let q = import_config(&config_json(&p)).unwrap();
        assert_eq!(p, q);
        let e = import_config(r#"{"path": {"width_deg": "wide"}, "nope": 1}"#).unwrap_err();
        assert_eq!(e.len(), 2, "{e:?}");
        assert!(import_config("not json").is_err());
    }

    #[test]
    fn phase_csv_header() {
        let s = live_phase_csv(("seed", &[1.0, 2.0]), ("houska-diehl", &[3.0]));
        assert!(s.starts_with("phase_pct,seed_n,houska_diehl_n\n"), "{s}");
    }
}
