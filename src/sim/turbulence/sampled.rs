//! How a step reads the [`Series`] without summing 256 cosines: samples every [`NODE_S`]
//! and a Catmull–Rom cubic between them, each sample found by rotating the components'
//! phasors from an exact evaluation of the sum (an anchor) every [`ANCHOR_NODES`] samples.
//! A sample is a pure function of its index, so a run resumed or jumped gives the same bits
//! as one stepped through.

use super::{Series, NODE_S};
use crate::sim::fastmath;

/// Samples between two exact evaluations of the sum (every 4 s): the samples between follow
/// by rotating each cosine's phasor by 2π fₖ [`NODE_S`], one complex product per
/// component instead of a sine and a cosine.
pub const ANCHOR_NODES: i64 = 64;

/// The phasors e^{iθₖ} of every component at sample `node`.
#[derive(Clone, Debug)]
struct Phasors {
    re: Box<[f64]>,
    im: Box<[f64]>,
    node: i64,
}

/// [`Series`] sampled every [`NODE_S`] and interpolated by a Catmull–Rom cubic: what a step
/// reads. Keeps the four samples around the last time asked. Sample n is a pure function
/// of n: the sum evaluated exactly at the anchor n − (n mod [`ANCHOR_NODES`]), then each
/// phasor rotated n mod [`ANCHOR_NODES`] times (however the samples were reached).
#[derive(Clone, Debug)]
pub struct SampledSeries {
    series: Series,
    /// (cos, sin) of 2π fₖ NODE_S.
    rotation: Box<[(f64, f64)]>,
    phasors: Phasors,
    /// Samples at nodes `first`, …, `first + 3`.
    nodes: [f64; 4],
    first: i64,
}

impl Series {
    /// The phasors at sample `n` (time n · NODE_S), exactly.
    fn phasors_at(&self, n: i64, ph: &mut Phasors) {
        let t = n as f64 * NODE_S;
        for (k, (&f, &p)) in self.freq_hz.iter().zip(&*self.phase_cycles).enumerate() {
            let x = f * t + p;
            let (s, c) = fastmath::sin_cos(std::f64::consts::TAU * (x - x.floor()));
            ph.re[k] = c;
            ph.im[k] = s;
        }
        ph.node = n;
    }
}

/// Sample `n` of `series`, moving `ph` there (from its anchor, or on from where it is).
fn sample(series: &Series, rotation: &[(f64, f64)], ph: &mut Phasors, n: i64) -> f64 {
    let anchor = n - n.rem_euclid(ANCHOR_NODES);
    if !(anchor..=n).contains(&ph.node) {
        series.phasors_at(anchor, ph);
    }
    while ph.node < n {
        for (k, &(c, s)) in rotation.iter().enumerate() {
            let (re, im) = (ph.re[k], ph.im[k]);
            ph.re[k] = re * c - im * s;
            ph.im[k] = re * s + im * c;
        }
        ph.node += 1;
    }
    series
        .amp
        .iter()
        .zip(&*ph.re)
        .map(|(a, re)| a * re)
        .fold(0.0, |sum, x| sum + x)
}

impl SampledSeries {
    pub fn new(series: Series) -> Self {
        let rotation = series
            .freq_hz
            .iter()
            .map(|&f| {
                let x = f * NODE_S;
                fastmath::sin_cos(std::f64::consts::TAU * (x - x.floor()))
            })
            .map(|(s, c)| (c, s))
            .collect();
        let n = series.freq_hz.len();
        let mut s = Self {
            series,
            rotation,
            phasors: Phasors {
                re: vec![0.0; n].into(),
                im: vec![0.0; n].into(),
                node: i64::MIN,
            },
            nodes: [0.0; 4],
            first: i64::MIN,
        };
        s.fill(-1);
        s
    }

    fn node(&mut self, n: i64) -> f64 {
        sample(&self.series, &self.rotation, &mut self.phasors, n)
    }

    fn fill(&mut self, first: i64) {
        for i in 0..4 {
            self.nodes[i] = self.node(first + i as i64);
        }
        self.first = first;
    }

    /// The node interval of `t`: (index of its first sample, fraction of the interval).
    #[inline]
    fn locate(t: f64) -> (i64, f64) {
        let u = t * (1.0 / NODE_S);
        let n = u.floor();
        (n as i64 - 1, u - n)
    }

    /// The interpolated g(t), keeping the samples around `t` for the next call.
    #[inline]
    pub fn at(&mut self, t: f64) -> f64 {
        let (first, s) = Self::locate(t);
        if first != self.first {
            if first == self.first + 1 {
                self.nodes = [self.nodes[1], self.nodes[2], self.nodes[3], 0.0];
                self.nodes[3] = self.node(first + 3);
                self.first = first;
            } else {
                self.fill(first);
            }
        }
        catmull_rom(self.nodes, s)
    }

    /// The interpolated g(t) without keeping anything (the same bits as [`Self::at`]).
    pub fn peek(&self, t: f64) -> f64 {
        let (first, s) = Self::locate(t);
        let nodes = if first == self.first {
            self.nodes
        } else {
            let mut ph = self.phasors.clone();
            std::array::from_fn(|i| sample(&self.series, &self.rotation, &mut ph, first + i as i64))
        };
        catmull_rom(nodes, s)
    }

    /// The series sampled.
    pub fn series(&self) -> &Series {
        &self.series
    }
}

/// Catmull–Rom: the cubic through p1 and p2 with slopes (p2 − p0)/2 and (p3 − p1)/2, at
/// the fraction `s` of the way from p1 to p2.
#[inline]
fn catmull_rom([p0, p1, p2, p3]: [f64; 4], s: f64) -> f64 {
    let a = p1;
    let b = 0.5 * (p2 - p0);
    let c = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3;
    let d = 0.5 * (p3 - p0) + 1.5 * (p1 - p2);
    a + s * (b + s * (c + s * d))
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn the_sampled_series_follows_the_sum() {
        let s = Series::new(3, 200.0, 7.0);
        let mut sampled = SampledSeries::new(s.clone());
        let mut worst: f64 = 0.0;
        for i in 0..20_000 {
            let t = i as f64 * 0.013;
            worst = worst.max((sampled.at(t) - s.at(t)).abs());
        }
        // Nodes are exact; between them the cubic's error is below 1 % of σ.
        assert!(worst < 0.01, "{worst}");
        // At an anchor the sample is the sum itself; between, the rotated phasors agree
        // with it to rounding.
        assert_eq!(sampled.at(4.0), s.at(4.0));
        assert!((sampled.at(2.0) - s.at(2.0)).abs() < 1e-12);
        assert!((sampled.at(1000.0) - s.at(1000.0)).abs() < 1e-12);
        // The same sample however it is reached: by stepping, or by a jump.
        let mut stepped = SampledSeries::new(s.clone());
        let mut t = 0.0;
        while t < 7.0 {
            stepped.at(t);
            t += 0.001;
        }
        let jumped = SampledSeries::new(s.clone());
        assert_eq!(stepped.at(7.01).to_bits(), jumped.peek(7.01).to_bits());
        assert_eq!(
            stepped.peek(7.02).to_bits(),
            stepped.clone().at(7.02).to_bits()
        );
        // A jump back in time gives the same value as stepping there.
        let fwd = sampled.at(1.2345);
        let mut other = SampledSeries::new(s);
        assert_eq!(other.at(1.2345).to_bits(), fwd.to_bits());
    }
}
