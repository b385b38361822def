//! Numbers as the user types and reads them, in the page's language: a sweep's values in
//! full, a plot's tick labels and a number field's text and parsing (a decimal comma in
//! French, either separator accepted).

use super::{lang, num, Lang};

/// `x` written in full as Rust does (`50`, `0.5`), with the language's decimal separator:
/// the values of a sweep's keys, which have as many digits as the user gave.
pub fn value(x: f64) -> String {
    value_in(lang(), x)
}

/// [`value`] in `lang`.
pub fn value_in(lang: Lang, x: f64) -> String {
    let s = x.to_string();
    match lang {
        Lang::En => s,
        Lang::Fr => s.replace('.', ","),
    }
}

/// A plot's tick label as egui_plot writes it (the decimals its grid step needs), with the
/// language's decimal separator.
pub fn tick(mark: egui_plot::GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    let decimals = (-mark.step_size.log10().round() as usize).min(16);
    num(mark.value, decimals)
}

/// A number field's text as egui writes it, with the language's decimal separator (for
/// `DragValue::custom_formatter`).
pub fn field_text(x: f64, decimals: std::ops::RangeInclusive<usize>) -> String {
    let s = egui::emath::format_with_decimals_in_range(x, decimals);
    match lang() {
        Lang::En => s,
        Lang::Fr => s.replace('.', ","),
    }
}

/// A number typed into a field, with a decimal point or comma (for
/// `DragValue::custom_parser`); spaces are ignored and `−` is a minus, as egui's own parser does.
pub fn parse_field(text: &str) -> Option<f64> {
    let t: String = text
        .chars()
        .filter(|c| !c.is_whitespace())
        .map(|c| match c {
            '−' => '-',
            ',' => '.',
            c => c,
        })
        .collect();
    t.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_and_fields_follow_the_language() {
        assert_eq!(value_in(Lang::En, 0.5), "0.5");
        assert_eq!(value_in(Lang::Fr, 0.5), "0,5");
        assert_eq!(value_in(Lang::Fr, 50.0), "50");
        assert_eq!(parse_field("1,25"), Some(1.25));
        assert_eq!(parse_field(" −2.5 "), Some(-2.5));
        assert_eq!(parse_field("1 000"), Some(1000.0));
        assert_eq!(parse_field("x"), None);
    }

    #[test]
    fn field_text_in_english_is_egui_s() {
        super::super::set_lang(Lang::En);
        assert_eq!(field_text(1.25, 1..=3), "1.25");
        super::super::set_lang(Lang::Fr);
        assert_eq!(field_text(1.25, 1..=3), "1,25");
        super::super::set_lang(Lang::En);
    }
}
