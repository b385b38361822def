//! The rings of a force polar, as the page and `kiteloop polar --plot` both draw them.

use crate::sim::numbers::{nice_step, Round};

/// The rings' scale: the centre's force, the outer ring's and the step between rings, kN.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rings {
    pub f0: f64,
    pub f1: f64,
    pub step: f64,
}

impl Rings {
    /// Rings for these forward pulls, kN: about five of them, the centre the lowest ring at
    /// or below 0, so a backward pull plots inside the bold 0 kN ring; one 0.5 kN ring when
    /// every pull is 0 (or there is none).
    pub fn of(forward_kn: impl IntoIterator<Item = f64>) -> Self {
        let (lo, hi) = forward_kn
            .into_iter()
            .fold((0.0f64, 0.0f64), |(a, b), f| (a.min(f), b.max(f)));
        let step = if hi == 0.0 && lo == 0.0 {
            0.5
        } else {
            nice_step((hi - lo).max(1e-3) / 5.0, Round::Up)
        };
        let f0 = (lo / step).floor() * step;
        let f1 = ((hi / step).ceil() * step).max(f0 + step);
        Self { f0, f1, step }
    }

    /// The share of the outer radius at which `f_kn` plots, in [0, 1].
    pub fn share(&self, f_kn: f64) -> f64 {
        ((f_kn - self.f0) / (self.f1 - self.f0)).clamp(0.0, 1.0)
    }

    /// The forces of the rings drawn, kN, from the first outside the centre to the outer one.
    pub fn forces(&self) -> impl Iterator<Item = f64> {
        let (step, last) = (self.step, self.f1 + 1e-9);
        std::iter::successors(Some(self.f0 + step), move |f| Some(f + step))
            .take_while(move |&f| f <= last)
    }

    /// Whether the ring of `f_kn` is the 0 kN one (drawn bold).
    pub fn is_zero(&self, f_kn: f64) -> bool {
        f_kn.abs() < self.step * 1e-6
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn rings_start_at_or_below_zero_and_hold_every_point() {
        let r = Rings::of([1.57, 0.3, -0.33]);
        assert_eq!((r.f0, r.f1, r.step), (-0.5, 2.0, 0.5));
        assert!(r.share(0.0) > 0.0 && r.share(r.f1) == 1.0);
        let forces: Vec<f64> = r.forces().collect();
        assert_eq!(forces, [0.0, 0.5, 1.0, 1.5, 2.0]);
        assert!(r.is_zero(forces[0]) && !r.is_zero(forces[1]));
        let none = Rings::of([]);
        assert_eq!((none.f0, none.f1, none.step), (0.0, 0.5, 0.5));
    }
}
