//! The parameters' words: for every dotted key of [`crate::sim::keys::specs`] a plain name
//! for the main label, a one-sentence idea for the first line of the tooltip (a first-year
//! student's words, no symbols), and the technical line: in English the core's own doc
//! (the CLI's single source), in French its faithful translation with the same symbols and
//! equation numbers.
//!
//! French punctuation carries a no-break space (U+00A0, which egui does not break at and
//! the page's font subset draws) before « : ; ? » ; the tests check it.

use super::{lang, Lang};
use crate::sim::keys;

/// The words of one parameter in one language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParamText {
    /// The plain name for the main label (lower case, no unit).
    pub name: &'static str,
    /// The idea in one sentence, for the tooltip's first line.
    pub idea: &'static str,
    /// The technical line: the core's doc (English) or its translation (French), with the
    /// paper's symbols and equation numbers.
    pub technical: &'static str,
}

mod entries;
mod ship;
mod winch;
mod wind;
use entries::ENTRIES;
use ship::SHIP_ENTRIES;
use winch::WINCH_ENTRIES;
use wind::WIND_ENTRIES;

/// Every key's words: the kite's, the wind's, the ship's hull and engine's, the winch model's.
fn all_entries() -> impl Iterator<Item = &'static entries::Entry> {
    ENTRIES
        .iter()
        .chain(WIND_ENTRIES)
        .chain(SHIP_ENTRIES)
        .chain(WINCH_ENTRIES)
}

/// The words of `key` in the current language (None for a key not in `specs()`).
pub fn param_text(key: &str) -> Option<ParamText> {
    param_text_in(lang(), key)
}

/// The words of `key` in `lang` (None for a key not in `specs()`).
pub fn param_text_in(lang: Lang, key: &str) -> Option<ParamText> {
    let doc = keys::spec(key)?.doc;
    let e = all_entries().find(|e| e.key == key)?;
    Some(match lang {
        Lang::En => ParamText {
            name: e.en[0],
            idea: e.en[1],
            technical: doc,
        },
        Lang::Fr => ParamText {
            name: e.fr[0],
            idea: e.fr[1],
            technical: e.fr[2],
        },
    })
}

/// The plain name of `key` in the current language, or the key itself if it has none.
pub fn param_name(key: &str) -> &str {
    param_text(key).map_or(key, |t| t.name)
}

/// `text` (a warning, worded by the core or the link's reader with dotted keys) with each
/// dotted key of [`keys::specs`] in it replaced by `word(key, name)`, `name` its plain name in
/// the current language: a class reads "figure width", as the controls panel words it,
/// where the link wrote `path.width_deg`. A key is a whole run of `a-z 0-9 _ .` (a
/// sentence's full stop after it is not part of it), so a key inside a longer one is left.
pub fn with_plain_names(text: &str, word: impl Fn(&str, &str) -> String) -> String {
    let is_key_char =
        |c: char| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_' || c == '.';
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(start) = rest.find(is_key_char) {
        out.push_str(&rest[..start]);
        let run = &rest[start..];
        let end = run.find(|c| !is_key_char(c)).unwrap_or(run.len());
        let token = &run[..end];
        let key = token.trim_end_matches('.');
        match param_text(key) {
            Some(t) => {
                out.push_str(&word(key, t.name));
                out.push_str(&token[key.len()..]);
            }
            None => out.push_str(token),
        }
        rest = &run[end..];
    }
    out.push_str(rest);
    out
}

/// A warning as the page shows it: each dotted key replaced by its plain name (the key
/// stays in the tooltip, the original warning).
pub fn warning_shown(text: &str) -> String {
    with_plain_names(text, |_, name| name.to_string())
}

/// A warning as the text layer reads it: each dotted key after its plain name, in
/// parentheses ("figure width (path.width_deg) = 150 …"), so nothing of the core's message
/// is lost.
pub fn warning_read(text: &str) -> String {
    with_plain_names(text, |key, name| format!("{name} ({key})"))
}

/// French typography faults in `s`: an ordinary space (or none) before « : ; ? ! » or
/// inside « », written as (fault, excerpt). For the catalogue tests of this directory.
#[cfg(test)]
pub(crate) fn french_typography_faults(s: &str) -> Vec<String> {
    let chars: Vec<char> = s.chars().collect();
    let mut faults = Vec::new();
    for (i, &c) in chars.iter().enumerate() {
        let before = i.checked_sub(1).map(|j| chars[j]);
        let after = chars.get(i + 1).copied();
        let excerpt = || {
            chars[i.saturating_sub(12)..(i + 12).min(chars.len())]
                .iter()
                .collect::<String>()
        };
        let fault = match c {
            // A colon inside a word or a number (`10:30`, a URL) is not punctuation.
            ':' | ';' | '?' | '!' if before.is_some_and(|b| b != '\u{a0}') => {
                let b = before.unwrap();
                let glued = !b.is_whitespace() && after.is_some_and(|a| !a.is_whitespace());
                (!glued).then_some("no no-break space before")
            }
            '«' if after != Some('\u{a0}') => Some("no no-break space after"),
            '»' if before != Some('\u{a0}') => Some("no no-break space before"),
            _ => None,
        };
        if let Some(f) = fault {
            faults.push(format!("{f} {c:?}: …{}…", excerpt()));
        }
    }
    faults
}

/// Checks shared by the tests of this directory.
#[cfg(test)]
pub(crate) mod check {
    /// The numbers of `s` in order, as written ("1.711", "-0,12", "42"; a sign other
    /// than an ASCII minus is left out).
    pub fn numbers(s: &str) -> Vec<String> {
        let chars: Vec<char> = s.chars().collect();
        let mut out = Vec::new();
        let mut cur = String::new();
        for (i, &c) in chars.iter().enumerate() {
            let next_digit = chars.get(i + 1).is_some_and(char::is_ascii_digit);
            let sep = (c == '.' || c == ',') && !cur.is_empty() && next_digit;
            let minus = c == '-' && cur.is_empty() && next_digit;
            if c.is_ascii_digit() || sep || minus {
                cur.push(c);
            } else if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
        }
        if !cur.is_empty() {
            out.push(cur);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    #[test]
    fn every_key_of_specs_has_its_words_in_both_languages() {
        for s in keys::specs() {
            for l in Lang::ALL {
                let t = param_text_in(l, s.key)
                    .unwrap_or_else(|| panic!("{}: no entry ({l:?})", s.key));
                for (what, text) in [
                    ("name", t.name),
                    ("idea", t.idea),
                    ("technical", t.technical),
                ] {
                    assert!(!text.trim().is_empty(), "{} ({l:?}): empty {what}", s.key);
                }
                assert!(
                    t.idea.ends_with(['.', '?']),
                    "{} ({l:?}): the idea is one sentence",
                    s.key
                );
            }
        }
    }

    #[test]
    fn every_entry_is_a_key_of_specs_once_and_in_spec_order() {
        let mut seen = BTreeSet::new();
        for e in all_entries() {
            assert!(
                keys::spec(e.key).is_some(),
                "{}: not a key of specs()",
                e.key
            );
            assert!(seen.insert(e.key), "{}: two entries", e.key);
        }
        let specs: Vec<&str> = keys::specs().iter().map(|s| s.key).collect();
        assert_eq!(seen.len(), specs.len(), "every key has its words");
        for table in [ENTRIES, WIND_ENTRIES, SHIP_ENTRIES, WINCH_ENTRIES] {
            let at: Vec<usize> = table
                .iter()
                .map(|e| specs.iter().position(|k| *k == e.key).unwrap())
                .collect();
            assert!(
                at.windows(2).all(|w| w[0] < w[1]),
                "entries follow specs() order"
            );
        }
    }

    #[test]
    fn english_technical_line_is_the_core_doc() {
        for s in keys::specs() {
            assert_eq!(param_text_in(Lang::En, s.key).unwrap().technical, s.doc);
        }
    }

    /// The runs of digits of `s` (a decimal comma or point splits a number alike).
    fn digit_runs(s: &str) -> Vec<String> {
        s.split(|c: char| !c.is_ascii_digit())
            .filter(|r| !r.is_empty())
            .map(str::to_string)
            .collect()
    }

    /// The symbols of `s`: words with an underscore, a Greek letter or a bar (`|w_a|`).
    fn symbols(s: &str) -> BTreeSet<String> {
        s.split(|c: char| c.is_whitespace() || "(),;:".contains(c))
            .filter(|w| {
                w.contains('_')
                    || w.chars()
                        .any(|c| ('\u{391}'..='\u{3c9}').contains(&c) || c == '|')
            })
            .map(str::to_string)
            .collect()
    }

    #[test]
    fn the_french_technical_line_keeps_the_core_s_numbers_and_symbols() {
        for s in keys::specs() {
            let fr = param_text_in(Lang::Fr, s.key).unwrap().technical;
            let (want, got) = (digit_runs(s.doc), digit_runs(fr));
            let sorted = |mut v: Vec<String>| {
                v.sort();
                v
            };
            assert_eq!(sorted(want), sorted(got), "{}: numbers of «{fr}»", s.key);
            for sym in symbols(s.doc) {
                assert!(fr.contains(&sym), "{}: {sym} missing from «{fr}»", s.key);
            }
            assert!(
                !fr.contains("eq.") && !fr.contains("Table"),
                "{}: «éq.», «tableau» in French",
                s.key
            );
        }
    }

    #[test]
    fn french_typography() {
        for e in all_entries() {
            for text in e.fr {
                let faults = french_typography_faults(text);
                assert!(faults.is_empty(), "{}: {faults:?}", e.key);
            }
            for text in e.en {
                assert!(
                    !text.contains('\u{a0}'),
                    "{}: no-break space in English",
                    e.key
                );
            }
        }
    }

    #[test]
    fn the_current_language_picks_the_words() {
        super::super::set_lang(Lang::Fr);
        assert_eq!(
            param_name("path.centre_colatitude_deg"),
            "hauteur de la figure au-dessus de l'horizon"
        );
        super::super::set_lang(Lang::En);
        assert_eq!(
            param_text("path.centre_colatitude_deg").unwrap().name,
            "height of the figure above the horizon"
        );
        assert_eq!(param_name("no.such_key"), "no.such_key");
        assert!(param_text("no.such_key").is_none());
    }
}
