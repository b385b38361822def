//! The web build's fonts: egui's own Ubuntu-Light and Hack, cut to the characters the app
//! writes, plus emoji-icon-font's symbols (⏵ ⏷ ⏸ ✔ ⚠ …), instead of eframe's `default_fonts`
//! (the whole of Ubuntu-Light and Hack, a third of the wasm). The native app keeps egui's
//! default fonts.
//!
//! `scripts/subset-fonts.py` writes `fonts/`: the base blocks (ASCII, Latin-1, French's œ and
//! Ÿ, basic Greek, punctuation, super- and subscripts) and every other character found in a
//! string literal under `src/`. A character added to the app's text that no font has fails
//! [`tests::every_character_of_the_apps_strings_has_a_glyph`]; rerun the script then.

use egui::{FontData, FontDefinitions, FontFamily, FontTweak};
use std::sync::Arc;

/// Ubuntu-Light: the text.
pub const TEXT: &[u8] = include_bytes!("../../../fonts/Ubuntu-Light-subset.ttf");
/// Hack: monospace text (dotted keys, the JSON editor) and the maths, arrows and shapes
/// Ubuntu-Light lacks.
pub const MONO: &[u8] = include_bytes!("../../../fonts/Hack-Regular-subset.ttf");
/// emoji-icon-font: media and dingbat symbols.
pub const SYMBOLS: &[u8] = include_bytes!("../../../fonts/emoji-icon-font-subset.ttf");

/// The font definitions the page installs.
pub fn web_fonts() -> FontDefinitions {
    let mut fonts = FontDefinitions::empty();
    let mut add = |name: &str, bytes: &'static [u8], scale: f32| {
        let tweak = FontTweak {
            scale,
            ..Default::default()
        };
        let data = FontData::from_static(bytes).tweak(tweak);
        fonts.font_data.insert(name.to_owned(), Arc::new(data));
    };
    add("Ubuntu-Light", TEXT, 1.0);
    add("Hack", MONO, 1.0);
    // egui's default tweak for this font: its symbols are drawn large.
    add("emoji-icon-font", SYMBOLS, 0.90);
    let family = |names: &[&str]| names.iter().map(|n| (*n).to_owned()).collect::<Vec<_>>();
    fonts.families.insert(
        FontFamily::Proportional,
        // Hack after Ubuntu-Light for the arrows and shapes Ubuntu lacks (→ ▲ ●).
        family(&["Ubuntu-Light", "Hack", "emoji-icon-font"]),
    );
    fonts.families.insert(
        FontFamily::Monospace,
        family(&["Hack", "Ubuntu-Light", "emoji-icon-font"]),
    );
    fonts
}

/// The characters of every string literal in `source` (Rust: line comments and char
/// literals skipped; escapes kept as written, which are ASCII).
pub fn string_chars(source: &str) -> impl Iterator<Item = char> + '_ {
    let mut out = Vec::new();
    let mut it = source.chars().peekable();
    let (mut in_str, mut prev) = (false, ' ');
    while let Some(c) = it.next() {
        if in_str {
            match c {
                '\\' => {
                    it.next();
                }
                '"' => in_str = false,
                _ => out.push(c),
            }
        } else if c == '/' && it.peek() == Some(&'/') {
            for c in it.by_ref() {
                if c == '\n' {
                    break;
                }
            }
        } else if c == '\'' && !prev.is_alphanumeric() {
            // A char literal ('"', '\'', 'x') or a lifetime ('a): skip to its closing quote
            // only when one follows within a few characters.
            let ahead: String = it.clone().take(4).collect();
            if let Some(end) = ahead.find('\'') {
                for _ in 0..=ahead[..end].chars().count() {
                    it.next();
                }
            }
        } else if c == '"' {
            in_str = true;
        }
        prev = c;
    }
    out.into_iter()
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::FontId;
    use std::path::Path;

    #[test]
    fn string_chars_reads_literals_only() {
        let src = "let a = \"é→\"; // \"≠\" in a comment\nlet b = '\"'; let c = \"\\\"ü\";";
        assert_eq!(string_chars(src).collect::<String>(), "é→ü");
    }

    fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
        for e in std::fs::read_dir(dir).expect("src/ is readable") {
            let p = e.expect("a directory entry").path();
            if p.is_dir() {
                // The CLI's text never reaches the page.
                if !p.ends_with("bin/kiteloop") {
                    rust_files(&p, out);
                }
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }

    #[test]
    fn every_character_of_the_apps_strings_has_a_glyph() {
        let ctx = egui::Context::default();
        ctx.set_fonts(web_fonts());
        let mut out = ctx.run_ui(egui::RawInput::default(), |_| {});
        out.textures_delta.clear();
        let mut files = Vec::new();
        rust_files(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
            &mut files,
        );
        assert!(files.len() > 50, "the sources were found");
        // egui's own widgets write these (a submenu's ⏵, the arrow keys' names).
        let mut missing = std::collections::BTreeMap::<char, String>::new();
        for c in "⏴⏵⏶⏷".chars() {
            missing.insert(c, "egui".into());
        }
        for f in &files {
            let text = std::fs::read_to_string(f).expect("a source file");
            for c in string_chars(&text).filter(|c| !c.is_control()) {
                let where_ = f.strip_prefix(env!("CARGO_MANIFEST_DIR")).unwrap_or(f);
                missing
                    .entry(c)
                    .or_insert_with(|| where_.display().to_string());
            }
        }
        let font = FontId::proportional(14.0);
        missing.retain(|c, _| !ctx.fonts_mut(|f| f.has_glyph(&font, *c)));
        assert!(
            missing.is_empty(),
            "no web font has these characters (run scripts/subset-fonts.py): {missing:?}"
        );
    }
}
