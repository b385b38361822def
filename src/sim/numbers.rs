//! How the core writes a number in its own English text (the CLI's tables and sentences, a
//! crash's reason, a report's lines); the app writes numbers in each language itself
//! (`app::i18n::num`).

/// `x` with `decimals` digits, a value that rounds to zero written without a sign (never
/// "-0.000").
pub fn fixed(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_string(),
        _ => s,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn a_number_that_rounds_to_zero_has_no_sign() {
        assert_eq!(fixed(-0.0004, 3), "0.000");
        assert_eq!(fixed(-0.0, 2), "0.00");
        assert_eq!(fixed(-0.0006, 3), "-0.001");
        assert_eq!(fixed(12.345, 1), "12.3");
        assert_eq!(fixed(-12.0, 0), "-12");
    }
}
