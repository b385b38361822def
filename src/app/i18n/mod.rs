//! The page's message catalogue, in English and French (the paper is written in both).
//!
//! Every user-visible string of the app is a variant of a message enum declared with
//! [`catalogue!`], one enum per area of the app (one file each below this module). The
//! macro takes each message's English *and* French text, so a message missing in one
//! language does not compile; the test it generates checks that both texts are non-empty
//! and carry the same `{placeholders}`. A compile-time enum rather than an i18n crate: it
//! adds no runtime parser or data files to the wasm (the Ship issue's size budget) and an
//! unused or misspelt message is a compile error, not a blank label.
//!
//! The language is per thread ([`set_lang`], called by the app at the start of each frame
//! from its own setting), so the UI tests, each on its own thread, do not see each other's.
//! Numbers follow the language: [`num`] writes a decimal comma in French. The CLI stays in
//! English and never calls this module.

pub mod access;
pub mod classroom;
pub mod common;
pub mod controls;
pub mod crash;
pub mod explore;
pub mod files;
pub mod flight;
pub mod learn;
pub mod log;
pub mod numbers;
pub mod params;
pub mod reproduce;
pub mod ship;
pub mod study;
pub mod towing;
pub mod validation;
pub mod verdict;

use std::cell::Cell;
use std::fmt::Display;

/// A language of the page.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Lang {
    #[default]
    En,
    Fr,
}

impl Lang {
    /// Every language, in the switch's order.
    pub const ALL: [Lang; 2] = [Lang::En, Lang::Fr];

    /// The code in `?lang=`, the stored preference and the status (`en`, `fr`).
    pub fn code(self) -> &'static str {
        match self {
            Lang::En => "en",
            Lang::Fr => "fr",
        }
    }

    /// The language of a code (`en`, `fr`, or a browser tag such as `fr-CH`).
    pub fn from_code(code: &str) -> Option<Lang> {
        let base = code.split(['-', '_']).next()?.to_ascii_lowercase();
        Lang::ALL.into_iter().find(|l| l.code() == base)
    }

    /// The language's own name, for the switch.
    pub fn name(self) -> &'static str {
        match self {
            Lang::En => "English",
            Lang::Fr => "Français",
        }
    }
}

thread_local! {
    static LANG: Cell<Lang> = const { Cell::new(Lang::En) };
}

/// The language messages are drawn in on this thread.
pub fn lang() -> Lang {
    LANG.with(Cell::get)
}

/// Draw messages in `lang` on this thread from now on.
pub fn set_lang(lang: Lang) {
    LANG.with(|l| l.set(lang));
}

/// A core unit ([`crate::sim::keys::ParamSpec::unit`]) as the current language writes it
/// in a label: the core's "deg" is "°" in French (units are symbols, kept otherwise).
pub fn unit_name(unit: &str) -> &str {
    unit_name_in(lang(), unit)
}

/// [`unit_name`] in `lang`.
pub fn unit_name_in(lang: Lang, unit: &str) -> &str {
    match (lang, unit) {
        (Lang::Fr, "deg") => "°",
        _ => unit,
    }
}

/// What follows a number of `unit` in the current language: " deg", " m/s"; in French "°"
/// against the number ("40°"), " m/s". Empty for a unitless value.
pub fn unit_suffix(unit: &str) -> String {
    match unit_name(unit) {
        "" => String::new(),
        "°" => "°".into(),
        u => format!(" {u}"),
    }
}

/// `x` with `decimals` digits after the separator of the current language.
pub fn num(x: f64, decimals: usize) -> String {
    num_in(lang(), x, decimals)
}

/// `x` with `decimals` digits after the separator of `lang` (a comma in French; the minus
/// sign stays ASCII so that copied numbers paste into spreadsheets).
pub fn num_in(lang: Lang, x: f64, decimals: usize) -> String {
    let mut s = format!("{x:.decimals$}");
    // A small negative number rounds to "-0.000": a zero has no sign.
    if s.starts_with('-') && s.bytes().all(|b| matches!(b, b'-' | b'0' | b'.')) {
        s.remove(0);
    }
    match lang {
        Lang::En => s,
        Lang::Fr => s.replace('.', ","),
    }
}

#[cfg(test)]
mod unit_tests {
    use super::*;

    #[test]
    fn degrees_are_a_symbol_in_french_and_other_units_stay() {
        assert_eq!(unit_name_in(Lang::En, "deg"), "deg");
        assert_eq!(unit_name_in(Lang::Fr, "deg"), "°");
        assert_eq!(unit_name_in(Lang::Fr, "m/s"), "m/s");
        set_lang(Lang::Fr);
        assert_eq!(format!("40{}", unit_suffix("deg")), "40°");
        assert_eq!(format!("7{}", unit_suffix("m/s")), "7 m/s");
        assert_eq!(unit_suffix(""), "");
        set_lang(Lang::En);
        assert_eq!(format!("40{}", unit_suffix("deg")), "40 deg");
    }
}

/// A count with its thousands grouped as the current language writes them ("1,000,000",
/// "1 000 000" with no-break spaces).
pub fn count(n: u64) -> String {
    count_in(lang(), n)
}

/// [`count`] in `lang`.
pub fn count_in(lang: Lang, n: u64) -> String {
    let sep = match lang {
        Lang::En => ",",
        Lang::Fr => "\u{a0}",
    };
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push_str(sep);
        }
        out.push(c);
    }
    out
}

/// A force in N written in kN with two decimals and the unit ("1.71 kN", "1,71 kN").
pub fn kn(newtons: f64) -> String {
    format!("{} kN", num(newtons / 1e3, 2))
}

/// `template` with each `{name}` replaced by the matching argument's text. Unknown names
/// stay as written (the catalogue's test checks both languages use the same names).
pub fn fill(template: &str, args: &[(&str, &dyn Display)]) -> String {
    let mut out = template.to_string();
    for (name, value) in args {
        out = out.replace(&format!("{{{name}}}"), &value.to_string());
    }
    out
}

/// The `{names}` a template uses, sorted (for the catalogue tests).
pub fn placeholders(template: &str) -> Vec<&str> {
    let mut names: Vec<&str> = template
        .split('{')
        .skip(1)
        .filter_map(|s| s.split_once('}').map(|(n, _)| n))
        .filter(|n| !n.is_empty() && n.chars().all(|c| c.is_alphanumeric() || c == '_'))
        .collect();
    names.sort_unstable();
    names.dedup();
    names
}

/// Declare a message enum: each variant with its English and French text.
///
/// ```ignore
/// catalogue! {
///     /// Messages of the time controls.
///     pub enum Time {
///         Pause => "Pause", "Pause";
///         Steps => "{n} steps", "{n} pas";
///     }
/// }
/// ```
/// gives `Time::Pause.t()` (in the current language), `.text_in(lang)`, `.fill(&[…])` and a
/// test that both texts are non-empty and share their `{placeholders}`.
#[macro_export]
macro_rules! catalogue {
    ($(#[$meta:meta])* pub enum $name:ident {
        $($(#[$vmeta:meta])* $var:ident => $en:expr, $fr:expr;)*
    }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum $name {
            $($(#[$vmeta])* $var,)*
        }

        impl $name {
            /// Every message of this enum.
            pub const ALL: &'static [$name] = &[$($name::$var,)*];

            /// The text in `lang`.
            pub fn text_in(self, lang: $crate::app::i18n::Lang) -> &'static str {
                use $crate::app::i18n::Lang;
                match (self, lang) {
                    $(($name::$var, Lang::En) => $en,
                      ($name::$var, Lang::Fr) => $fr,)*
                }
            }

            /// The text in the current language.
            pub fn t(self) -> &'static str {
                self.text_in($crate::app::i18n::lang())
            }

            /// The text in the current language with its `{placeholders}` filled.
            pub fn fill(self, args: &[(&str, &dyn std::fmt::Display)]) -> String {
                $crate::app::i18n::fill(self.t(), args)
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.t())
            }
        }

        #[cfg(test)]
        mod catalogue_tests {
            use super::$name;
            use $crate::app::i18n::{placeholders, Lang};

            #[test]
            fn every_message_is_complete_in_both_languages() {
                for m in $name::ALL {
                    let (en, fr) = (m.text_in(Lang::En), m.text_in(Lang::Fr));
                    assert!(!en.trim().is_empty(), "{m:?}: no English text");
                    assert!(!fr.trim().is_empty(), "{m:?}: no French text");
                    assert_eq!(
                        placeholders(en),
                        placeholders(fr),
                        "{m:?}: the two languages fill different placeholders"
                    );
                }
            }
        }
    };
}

pub use crate::catalogue;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_follow_the_language() {
        assert_eq!(num_in(Lang::En, 1.7111, 2), "1.71");
        assert_eq!(num_in(Lang::Fr, -1.7111, 2), "-1,71");
        assert_eq!(num_in(Lang::Fr, 12.0, 0), "12");
        // A negative number that rounds to zero reads as a zero, without a sign.
        assert_eq!(num_in(Lang::En, -0.0001, 3), "0.000");
        assert_eq!(num_in(Lang::Fr, -0.4, 0), "0");
        assert_eq!(num_in(Lang::En, -0.0, 1), "0.0");
        assert_eq!(num_in(Lang::En, -0.001, 3), "-0.001");
    }

    #[test]
    fn counts_group_their_thousands() {
        assert_eq!(count_in(Lang::En, 1_000_000), "1,000,000");
        assert_eq!(count_in(Lang::Fr, 1_000_000), "1\u{a0}000\u{a0}000");
        assert_eq!(count_in(Lang::En, 999), "999");
        assert_eq!(count_in(Lang::En, 1800), "1,800");
        assert_eq!(count_in(Lang::En, 0), "0");
    }

    #[test]
    fn the_language_is_per_thread() {
        set_lang(Lang::Fr);
        assert_eq!(kn(1711.0), "1,71 kN");
        let other = std::thread::spawn(lang).join().unwrap();
        assert_eq!(other, Lang::En);
        set_lang(Lang::En);
        assert_eq!(kn(1711.0), "1.71 kN");
    }

    #[test]
    fn codes_round_trip_and_browser_tags_resolve() {
        for l in Lang::ALL {
            assert_eq!(Lang::from_code(l.code()), Some(l));
        }
        assert_eq!(Lang::from_code("fr-CH"), Some(Lang::Fr));
        assert_eq!(Lang::from_code("EN_gb"), Some(Lang::En));
        assert_eq!(Lang::from_code("de"), None);
    }

    #[test]
    fn fill_and_placeholders() {
        let s = fill("{n} loops at {t} s", &[("n", &3), ("t", &"1,5")]);
        assert_eq!(s, "3 loops at 1,5 s");
        assert_eq!(placeholders("{t} and {n} and {t}"), vec!["n", "t"]);
        assert!(placeholders("no {} here {not valid!}").is_empty());
    }
}

/// The fewest decimals, from `min` up to 6, at which `a` and `b` print differently (two
/// means 0.3 % apart must not both read "1.71 kN").
pub fn distinct_decimals(a: f64, b: f64, min: usize) -> usize {
    (min..=6).find(|&k| num(a, k) != num(b, k)).unwrap_or(6)
}
