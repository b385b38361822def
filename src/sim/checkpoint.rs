//! A run's memory as numbers, so that a stepped run can be written down and taken up again
//! bit for bit (the live run's checkpoint, [`super::live::Checkpoint`]).
//!
//! Why numbers and not JSON: the memory holds NaN (a loop mark not reached yet) and a whole
//! loop of samples per averager (tens of thousands of numbers), so it travels as one `f64`
//! array beside the JSON header ([`super::protocol::Wire`]), which keeps every bit and
//! crosses the worker boundary without copying. Integers are written as `f64`, exact up to
//! 2⁵³ (a step count of 1 ms steps overflows that after 285 000 years).
//!
//! Only what stepping changes is written: whatever a run derives from its [`super::Params`]
//! (the constants, the target path, the wind's frozen series, whose every sample is a pure
//! function of its index) is rebuilt from them, and a reader checks that what it read fits
//! the run it is read into ([`Saved::load`] fails instead of leaving an index out of range).

use glam::DVec3;
use std::collections::VecDeque;

/// Why a checkpoint could not be read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Bad(pub String);

impl std::fmt::Display for Bad {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "a checkpoint that does not fit its run: {}", self.0)
    }
}

/// The numbers of a checkpoint, read in the order they were written.
pub struct Reader<'a> {
    data: &'a [f64],
}

impl<'a> Reader<'a> {
    pub fn new(data: &'a [f64]) -> Self {
        Self { data }
    }
    /// The next number.
    pub fn number(&mut self) -> Result<f64, Bad> {
        let (&x, rest) = self
            .data
            .split_first()
            .ok_or_else(|| Bad("it ends early".into()))?;
        self.data = rest;
        Ok(x)
    }
    /// The next number as a count of at most `max`.
    pub fn count(&mut self, max: f64) -> Result<u64, Bad> {
        let x = self.number()?;
        if (0.0..=max).contains(&x) && x.fract() == 0.0 {
            Ok(x as u64)
        } else {
            Err(Bad(format!("{x} is not a count")))
        }
    }
    /// Numbers not read yet.
    pub fn left(&self) -> usize {
        self.data.len()
    }
}

/// Largest integer an `f64` holds exactly.
const EXACT: f64 = 9_007_199_254_740_992.0;

/// Part of a run's memory: written as numbers, and read back into a value of the same run.
pub trait Saved {
    fn save(&self, out: &mut Vec<f64>);
    /// Read what [`Saved::save`] wrote into `self` (a value built for the same run).
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad>;
}

impl Saved for f64 {
    fn save(&self, out: &mut Vec<f64>) {
        out.push(*self);
    }
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad> {
        *self = r.number()?;
        Ok(())
    }
}

impl Saved for u64 {
    fn save(&self, out: &mut Vec<f64>) {
        out.push(*self as f64);
    }
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad> {
        *self = r.count(EXACT)?;
        Ok(())
    }
}

impl Saved for usize {
    fn save(&self, out: &mut Vec<f64>) {
        out.push(*self as f64);
    }
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad> {
        *self = usize::try_from(r.count(EXACT)?).map_err(|_| Bad("a count too large".into()))?;
        Ok(())
    }
}

impl Saved for i64 {
    fn save(&self, out: &mut Vec<f64>) {
        out.push(*self as f64);
    }
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad> {
        let x = r.number()?;
        if x.abs() <= EXACT && x.fract() == 0.0 {
            *self = x as i64;
            Ok(())
        } else {
            Err(Bad(format!("{x} is not an integer")))
        }
    }
}

impl Saved for bool {
    fn save(&self, out: &mut Vec<f64>) {
        out.push(f64::from(u8::from(*self)));
    }
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad> {
        *self = r.count(1.0)? == 1;
        Ok(())
    }
}

impl Saved for DVec3 {
    fn save(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&self.to_array());
    }
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad> {
        *self = DVec3::new(r.number()?, r.number()?, r.number()?);
        Ok(())
    }
}

impl<T: Saved + Default> Saved for Option<T> {
    fn save(&self, out: &mut Vec<f64>) {
        self.is_some().save(out);
        if let Some(x) = self {
            x.save(out);
        }
    }
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad> {
        let mut some = false;
        some.load(r)?;
        *self = if some {
            let mut x = T::default();
            x.load(r)?;
            Some(x)
        } else {
            None
        };
        Ok(())
    }
}

impl<T: Saved, const N: usize> Saved for [T; N] {
    fn save(&self, out: &mut Vec<f64>) {
        self.iter().for_each(|x| x.save(out));
    }
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad> {
        self.iter_mut().try_for_each(|x| x.load(r))
    }
}

impl<A: Saved, B: Saved> Saved for (A, B) {
    fn save(&self, out: &mut Vec<f64>) {
        self.0.save(out);
        self.1.save(out);
    }
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad> {
        self.0.load(r)?;
        self.1.load(r)
    }
}

/// A sequence: its length, then its items (each at least one number, so a length longer
/// than what is left is refused before anything is allocated).
fn load_seq<T: Saved + Default>(r: &mut Reader, mut push: impl FnMut(T)) -> Result<(), Bad> {
    let n = r.count(r.left() as f64)?;
    for _ in 0..n {
        let mut x = T::default();
        x.load(r)?;
        push(x);
    }
    Ok(())
}

impl<T: Saved + Default> Saved for Vec<T> {
    fn save(&self, out: &mut Vec<f64>) {
        self.len().save(out);
        self.iter().for_each(|x| x.save(out));
    }
    /// Keeps `self`'s allocation (an averager's room for a loop).
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad> {
        self.clear();
        load_seq(r, |x| self.push(x))
    }
}

impl<T: Saved + Default> Saved for VecDeque<T> {
    fn save(&self, out: &mut Vec<f64>) {
        self.len().save(out);
        self.iter().for_each(|x| x.save(out));
    }
    fn load(&mut self, r: &mut Reader) -> Result<(), Bad> {
        self.clear();
        load_seq(r, |x| self.push_back(x))
    }
}

/// `saved!(Type { field, … })` writes and reads those fields in that order;
/// `saved!(Type { … } check |v| cond, "what")` refuses a value for which `cond` is false
/// (a length or an index that must fit the run). Invoked beside the type, so that private
/// fields are reachable.
macro_rules! saved {
    ($t:ty { $($f:ident),* $(,)? } $(check |$v:ident| $ok:expr, $what:expr)?) => {
        impl $crate::sim::checkpoint::Saved for $t {
            fn save(&self, out: &mut Vec<f64>) {
                $( $crate::sim::checkpoint::Saved::save(&self.$f, out); )*
            }
            fn load(
                &mut self,
                r: &mut $crate::sim::checkpoint::Reader,
            ) -> Result<(), $crate::sim::checkpoint::Bad> {
                $( $crate::sim::checkpoint::Saved::load(&mut self.$f, r)?; )*
                $(
                    let $v = &*self;
                    if !$ok {
                        return Err($crate::sim::checkpoint::Bad($what.into()));
                    }
                )?
                Ok(())
            }
        }
    };
}
pub(crate) use saved;

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[derive(Debug, Default, PartialEq)]
    struct Probe {
        a: f64,
        n: u64,
        k: i64,
        on: bool,
        at: Option<f64>,
        xs: Vec<f64>,
        q: VecDeque<(u64, f64)>,
        v: DVec3,
        marks: [f64; 2],
    }
    saved!(Probe { a, n, k, on, at, xs, q, v, marks } check |p| p.xs.len() < 5, "xs too long");

    #[test]
    fn every_kind_of_number_comes_back_bit_for_bit() {
        let p = Probe {
            a: -0.0,
            n: (1 << 53) - 1,
            k: -42,
            on: true,
            at: Some(f64::INFINITY),
            xs: vec![0.1, f64::MIN_POSITIVE, -1e300],
            q: [(3, 2.5), (7, -1.0)].into(),
            v: DVec3::new(1.0, 2.0, 3.0),
            marks: [f64::NAN, 1.0 / 3.0],
        };
        let mut out = Vec::new();
        p.save(&mut out);
        let mut back = Probe::default();
        back.load(&mut Reader::new(&out)).unwrap();
        let mut again = Vec::new();
        back.save(&mut again);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&out), bits(&again));
        assert_eq!(back.a.to_bits(), (-0.0f64).to_bits());
        assert!(back.marks[0].is_nan());
    }

    #[test]
    fn a_checkpoint_that_does_not_fit_is_refused_with_a_reason() {
        let mut out = Vec::new();
        Probe::default().save(&mut out);
        let mut p = Probe::default();
        let short = p.load(&mut Reader::new(&out[..out.len() - 1]));
        assert!(short.unwrap_err().0.contains("ends early"));
        // A length larger than the numbers left, a fraction for a count, a failed check.
        let mut long = out.clone();
        long[5] = 1e9;
        assert!(p.load(&mut Reader::new(&long)).is_err());
        let mut frac = out.clone();
        frac[1] = 0.5;
        assert!(p
            .load(&mut Reader::new(&frac))
            .unwrap_err()
            .0
            .contains("count"));
        let big = Probe {
            xs: vec![0.0; 5],
            ..Probe::default()
        };
        let mut b = Vec::new();
        big.save(&mut b);
        assert_eq!(
            p.load(&mut Reader::new(&b)).unwrap_err(),
            Bad("xs too long".into())
        );
    }
}
