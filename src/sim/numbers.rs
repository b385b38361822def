//! How the core writes a number in its own English text (the CLI's tables and sentences, a
//! crash's reason, a report's lines; the app writes numbers in each language itself,
//! `app::i18n::num`), and the round steps of every axis and slider, the page's and the CLI's.

/// `x` with `decimals` digits, a value that rounds to zero written without a sign (never
/// "-0.000").
pub fn fixed(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_string(),
        _ => s,
    }
}

/// How [`nice_step`] rounds to a step of 1, 2 or 5 × 10ᵏ.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Round {
    /// The step at or above `x`: an axis's labelled lines never crowd closer than asked.
    Up,
    /// The nearest step, split at the midpoints 1.5, 3.5 and 7.5: a slider's key press moves
    /// about `x`, a little more or a little less.
    Nearest,
}

/// The step of 1, 2 or 5 × 10ᵏ that `round` picks for `x`, the one step every axis and
/// slider of the page and the CLI uses; 1 for an `x` that is not a positive finite number.
pub fn nice_step(x: f64, round: Round) -> f64 {
    if !(x > 0.0 && x.is_finite()) {
        return 1.0;
    }
    let p = 10f64.powf(x.log10().floor());
    let m = x / p;
    let k = match round {
        Round::Up => [1.0, 2.0, 5.0].into_iter().find(|&k| m <= k),
        Round::Nearest => [(1.5, 1.0), (3.5, 2.0), (7.5, 5.0)]
            .into_iter()
            .find(|&(edge, _)| m < edge)
            .map(|(_, k)| k),
    };
    k.unwrap_or(10.0) * p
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

    #[test]
    fn steps_are_one_two_or_five_times_a_power_of_ten() {
        let up = [0.4, 0.15, 3.0, 7.0, 1.0, 2e-4, 1250.0];
        let up: Vec<f64> = up.iter().map(|&x| nice_step(x, Round::Up)).collect();
        assert_eq!(up, [0.5, 0.2, 5.0, 10.0, 1.0, 2e-4, 2000.0]);
        let near = [0.9, 1.2, 3.6, 0.25, 0.02, 1.5, 8.0];
        let near: Vec<f64> = near.iter().map(|&x| nice_step(x, Round::Nearest)).collect();
        assert_eq!(near, [1.0, 1.0, 5.0, 0.2, 0.02, 2.0, 10.0]);
        for bad in [0.0, -3.0, f64::NAN, f64::INFINITY] {
            assert_eq!(nice_step(bad, Round::Up), 1.0, "{bad}");
        }
    }
}
