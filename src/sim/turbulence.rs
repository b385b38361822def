//! Real wind: seeded turbulence (IEC 61400-1's Kaimal spectrum) and the IEC extreme
//! operating gust, as a time-dependent factor on the logarithmic profile of eq. 8.
//!
//! **The turbulence.** The wind along its mean direction fluctuates about its mean with the
//! standard deviation σ = I · w(h) (`wind.turbulence_intensity` I) and, at frequency f, the
//! one-sided power spectral density of the Kaimal spectrum (IEC 61400-1 ed. 3, Annex B):
//!
//! S(f) = 4 σ² (L/V) / (1 + 6 f L/V)^(5/3), L = 8.1 Λ₁, Λ₁ = 0.7 z below 60 m, else 42 m,
//!
//! V the mean speed at the height z. At high frequency S falls as f^(−5/3), Kolmogorov's
//! inertial range; below f ≈ V/(6L) (0.006 Hz at the paper's figure) it is flat. The series
//! is *frozen*: a sum of cosines with fixed amplitudes and random phases (Shinozuka 1972;
//! Veers 1988, the method of TurbSim),
//!
//! u′(t)/σ = Σₖ aₖ cos(2π (fₖ t + φₖ)), aₖ = sqrt(2 S(fₖ) Δfₖ) / σ,
//!
//! over [`COMPONENTS`] log-spaced frequencies fₖ from [`F_MIN_HZ`] to [`F_MAX_HZ`]
//! (bins of equal width in ln f; fₖ the geometric centre of its bin, Δfₖ its width), the
//! phases φₖ (in cycles) drawn uniform on [0, 1) from a PCG-64 generator seeded with
//! `wind.seed`. The band holds about 88 % of the Kaimal variance at the paper's figure (a
//! tenth lies below 0.001 Hz, periods longer than a 1000 s run); the amplitudes are scaled
//! so that Σ aₖ²/2 = 1 exactly, i.e. the series has variance σ² however the band is cut.
//!
//! **Height.** The kite's 100 m lines are much shorter than L (about 200 m) and the kite's
//! span than either, so one series of time serves every height (no spatial coherence is
//! modelled; the same gust reaches the kite and the ship at once). It is evaluated once per
//! time, as the relative fluctuation g(t) = u′(t)/σ, with the spectrum's shape (L/V) taken
//! at the figure centre's height z_c = h_A + r cos Θ_c, and the wind at height h is
//!
//! w(h, t) = max(0, w(h) · (1 + I g(t)) + e(t)),
//!
//! so the standard deviation at each height is I · w(h), as σ = I · V says, and the mean is
//! eq. 8's. e(t) is the gust below.
//!
//! **The extreme operating gust** (IEC 61400-1 ed. 3, eq. 17), fired at `wind.gust_time_s`
//! = t₀ (negative: none) with `wind.gust_speed_m_s` = V_gust, the same at every height:
//!
//! e(t) = −0.37 V_gust sin(3πτ) (1 − cos 2πτ), τ = (t − t₀)/T in [0, 1], T = 10.5 s,
//!
//! and 0 outside. With the standard's sign the wind first *drops* (by 0.24 V_gust at
//! τ ≈ 0.2), then *rises* to V + 0.74 V_gust at τ = ½ (5.25 s after t₀), then drops again
//! before it settles back: the "Mexican hat".
//!
//! **Determinism.** Everything is a pure function of the parameters and t: the phases come
//! from a seeded generator, the construction uses the `libm` crate's exp/pow (not the
//! platform's) and the evaluation [`super::fastmath::sin_cos`], so native and wasm32 runs
//! give the same bits. A step does not evaluate the sum itself: the series is sampled every
//! [`NODE_S`] (16 Hz, eight samples per period at 2 Hz) and interpolated between samples by
//! a Catmull–Rom cubic; the four samples around the current time are kept, so a step costs
//! a few multiply-adds and, once every 1/16 s, one new sample (no allocation). At intensity
//! 0 and without a gust nothing here runs: the steady wind's arithmetic is untouched.

use super::fastmath;
use super::params::Params;
use super::physics::WindProfile;
use rand_pcg::rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64;

mod sampled;
pub use sampled::{SampledSeries, ANCHOR_NODES};

/// Number of cosines in the series.
pub const COMPONENTS: usize = 256;
/// Lowest frequency of the series (lower edge of its band), Hz.
pub const F_MIN_HZ: f64 = 0.001;
/// Highest frequency of the series (upper edge of its band), Hz.
pub const F_MAX_HZ: f64 = 2.0;
/// Spacing of the samples a step interpolates between, s (1/16 s: exact in binary).
pub const NODE_S: f64 = 0.0625;
/// Duration T of the IEC extreme operating gust, s.
pub const GUST_DURATION_S: f64 = 10.5;

/// The turbulence scale parameter Λ₁ of IEC 61400-1 at height `z`, m: 0.7 z below 60 m,
/// else 42 m.
pub fn scale_parameter_m(z: f64) -> f64 {
    if z < 60.0 {
        0.7 * z
    } else {
        42.0
    }
}

/// The Kaimal integral length L = 8.1 Λ₁ of the longitudinal component at height `z`, m.
pub fn kaimal_length_m(z: f64) -> f64 {
    8.1 * scale_parameter_m(z)
}

/// The Kaimal one-sided spectral density S(f) = 4σ²(L/V)/(1 + 6fL/V)^(5/3) at `f` Hz, for
/// standard deviation `sigma` (m/s), length `l` (m) and mean speed `v` (m/s): m²/s.
pub fn kaimal_psd(f: f64, sigma: f64, l: f64, v: f64) -> f64 {
    let lv = l / v;
    4.0 * sigma * sigma * lv / libm::pow(1.0 + 6.0 * f * lv, 5.0 / 3.0)
}

/// A frozen, seeded, unit-variance series g(t) = Σₖ aₖ cos(2π (fₖ t + φₖ)) with the Kaimal
/// spectrum's shape for the length `l` and mean speed `v`.
#[derive(Clone, Debug)]
pub struct Series {
    freq_hz: Box<[f64]>,
    amp: Box<[f64]>,
    phase_cycles: Box<[f64]>,
}

impl Series {
    /// The series of `seed` for the Kaimal shape with length `l` (m) at mean speed `v` (m/s,
    /// > 0).
    pub fn new(seed: u32, l: f64, v: f64) -> Self {
        let mut rng = Pcg64::seed_from_u64(u64::from(seed));
        let ln_ratio = libm::log(F_MAX_HZ / F_MIN_HZ);
        let edge = |k: usize| F_MIN_HZ * libm::exp(ln_ratio * k as f64 / COMPONENTS as f64);
        let mut freq_hz = Vec::with_capacity(COMPONENTS);
        let mut amp = Vec::with_capacity(COMPONENTS);
        let mut phase_cycles = Vec::with_capacity(COMPONENTS);
        for k in 0..COMPONENTS {
            let (lo, hi) = (edge(k), edge(k + 1));
            let f = (lo * hi).sqrt();
            freq_hz.push(f);
            amp.push((2.0 * kaimal_psd(f, 1.0, l, v) * (hi - lo)).sqrt());
            // 53 random bits: a uniform phase in [0, 1) cycles.
            phase_cycles.push((rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64));
        }
        let variance: f64 = amp.iter().map(|a| 0.5 * a * a).sum();
        let norm = 1.0 / variance.sqrt();
        for a in &mut amp {
            *a *= norm;
        }
        Self {
            freq_hz: freq_hz.into(),
            amp: amp.into(),
            phase_cycles: phase_cycles.into(),
        }
    }

    /// g(t), the sum itself (unit variance, zero mean).
    pub fn at(&self, t: f64) -> f64 {
        let mut sum = 0.0;
        for ((&f, &a), &ph) in self.freq_hz.iter().zip(&*self.amp).zip(&*self.phase_cycles) {
            let x = f * t + ph;
            // The phase in cycles reduced to [0, 1) first: a small argument for sin_cos at
            // any t (exact: floor is).
            let cycles = x - x.floor();
            sum += a * fastmath::sin_cos(std::f64::consts::TAU * cycles).1;
        }
        sum
    }

    /// The frequencies fₖ, Hz.
    pub fn frequencies_hz(&self) -> &[f64] {
        &self.freq_hz
    }

    /// The amplitudes aₖ (Σ aₖ²/2 = 1).
    pub fn amplitudes(&self) -> &[f64] {
        &self.amp
    }
}

/// The IEC extreme operating gust's change of the wind speed at time `t`, m/s, for a gust
/// of `v_gust` m/s fired at `t0`: −0.37 V_gust sin(3πτ)(1 − cos 2πτ), τ = (t − t₀)/T on
/// [0, 1], else 0.
pub fn operating_gust(t: f64, t0: f64, v_gust: f64) -> f64 {
    let tau = (t - t0) / GUST_DURATION_S;
    if !(0.0..=1.0).contains(&tau) {
        return 0.0;
    }
    use std::f64::consts::PI;
    let s3 = fastmath::sin_cos(3.0 * PI * tau).0;
    let c2 = fastmath::sin_cos(2.0 * PI * tau).1;
    -0.37 * v_gust * s3 * (1.0 - c2)
}

/// The wind's time-dependent part at one instant: the speed at height h is
/// max(0, w(h) · `scale` + `add`), w the profile of eq. 8.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindNow {
    /// 1 + I g(t).
    pub scale: f64,
    /// The gust's change e(t), m/s.
    pub add: f64,
}

impl WindNow {
    /// The steady wind.
    pub const STEADY: WindNow = WindNow {
        scale: 1.0,
        add: 0.0,
    };

    /// The speed at a height where the mean profile gives `mean` m/s.
    #[inline]
    pub fn apply(self, mean: f64) -> f64 {
        fastmath::max(mean * self.scale + self.add, 0.0)
    }
}

/// How much the wind at the kite blows above or below eq. 8's steady profile now: the true
/// wind at the kite (`o.wind_at_kite_m_s`) over the profile's speed at its height (1 in the
/// steady wind, 1.1 in a 10 % gust; 1 where the profile is calm). The page scales its wind
/// arrows by it.
pub fn gust_ratio(p: &Params, o: &super::output::StepOutput) -> f64 {
    let w = &p.wind;
    let steady = WindProfile::new(w.speed_ref_m_s, w.ref_height_m, w.roughness_m).speed(o.height_m);
    if steady > 0.0 && o.wind_at_kite_m_s.is_finite() && o.wind_at_kite_m_s > 0.0 {
        o.wind_at_kite_m_s / steady
    } else {
        1.0
    }
}

/// The height at which the spectrum's shape is taken: the figure centre's,
/// h_A + r cos Θ_c, m.
pub fn reference_height_m(p: &Params) -> f64 {
    let (_, ct) = fastmath::sin_cos(p.path.centre_colatitude_deg.to_radians());
    p.ship.attach_height_m + p.cable.length_m * ct
}

/// The real wind of a run: turbulence and/or the operating gust, or `None` from
/// [`Gusts::new`] for the steady wind.
#[derive(Clone, Debug)]
pub struct Gusts {
    turbulence: Option<(SampledSeries, f64)>,
    /// (t₀, V_gust) of the operating gust.
    gust: Option<(f64, f64)>,
}

impl Gusts {
    /// The real wind of `p`, or `None` at intensity 0 without a gust (the steady wind).
    pub fn new(p: &Params) -> Option<Self> {
        let w = &p.wind;
        let z = reference_height_m(p);
        let v = WindProfile::new(w.speed_ref_m_s, w.ref_height_m, w.roughness_m).speed(z);
        let turbulence = (w.turbulence_intensity > 0.0 && v > 0.0).then(|| {
            let series = Series::new(w.seed, kaimal_length_m(z), v);
            (SampledSeries::new(series), w.turbulence_intensity)
        });
        let gust = (w.gust_time_s >= 0.0 && w.gust_speed_m_s != 0.0)
            .then_some((w.gust_time_s, w.gust_speed_m_s));
        (turbulence.is_some() || gust.is_some()).then_some(Self { turbulence, gust })
    }

    /// The wind's time-dependent part at `t`.
    #[inline]
    pub fn at(&mut self, t: f64) -> WindNow {
        let g = self.turbulence.as_mut().map(|(s, _)| s.at(t));
        self.combine(t, g)
    }

    /// [`Self::at`] without keeping the samples (the same bits; for a reader such as the
    /// page's readout, which must not disturb the run).
    pub fn peek(&self, t: f64) -> WindNow {
        let g = self.turbulence.as_ref().map(|(s, _)| s.peek(t));
        self.combine(t, g)
    }

    #[inline]
    fn combine(&self, t: f64, g: Option<f64>) -> WindNow {
        let scale = match (&self.turbulence, g) {
            (Some((_, i)), Some(g)) => 1.0 + *i * g,
            _ => 1.0,
        };
        let add = match self.gust {
            Some((t0, vg)) => operating_gust(t, t0, vg),
            None => 0.0,
        };
        WindNow { scale, add }
    }

    /// Fire the operating gust at `t0` with V_gust = `v_gust` (replacing any earlier one).
    pub fn set_gust(&mut self, t0: f64, v_gust: f64) {
        self.gust = (v_gust != 0.0).then_some((t0, v_gust));
    }

    /// The turbulence intensity I (0 without turbulence).
    pub fn intensity(&self) -> f64 {
        self.turbulence.as_ref().map_or(0.0, |(_, i)| *i)
    }

    /// The wind at RK4's three stage times of a step from `t`: t, t + dt/2, t + dt.
    #[inline]
    pub fn stages(&mut self, t: f64, dt: f64) -> [WindNow; 3] {
        [self.at(t), self.at(t + 0.5 * dt), self.at(t + dt)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn turbulent(intensity: f64, seed: u32) -> Params {
        let mut p = Params::default();
        p.wind.turbulence_intensity = intensity;
        p.wind.seed = seed;
        p
    }

    /// The wind speed at the figure centre's height, sampled every `dt` for `duration` s.
    fn speeds(p: &Params, dt: f64, duration: f64) -> (f64, Vec<f64>) {
        let w = &p.wind;
        let mean = WindProfile::new(w.speed_ref_m_s, w.ref_height_m, w.roughness_m)
            .speed(reference_height_m(p));
        let mut g = Gusts::new(p).expect("turbulent");
        let n = (duration / dt).round() as usize;
        (
            mean,
            (0..n).map(|i| g.at(i as f64 * dt).apply(mean)).collect(),
        )
    }

    fn mean_std(x: &[f64]) -> (f64, f64) {
        let m = x.iter().sum::<f64>() / x.len() as f64;
        let v = x.iter().map(|y| (y - m) * (y - m)).sum::<f64>() / x.len() as f64;
        (m, v.sqrt())
    }

    #[test]
    fn the_steady_wind_has_no_gusts() {
        assert!(Gusts::new(&Params::default()).is_none());
        let mut p = Params::default();
        p.wind.seed = 7;
        assert!(Gusts::new(&p).is_none(), "a seed alone changes nothing");
        assert_eq!(WindNow::STEADY.apply(6.85), 6.85);
    }

    #[test]
    fn the_series_has_unit_variance_and_the_kaimal_amplitudes() {
        let s = Series::new(1, 200.0, 7.0);
        let var: f64 = s.amplitudes().iter().map(|a| 0.5 * a * a).sum();
        assert!((var - 1.0).abs() < 1e-12, "{var}");
        let f = s.frequencies_hz();
        assert_eq!(f.len(), COMPONENTS);
        assert!(f[0] > F_MIN_HZ && f[0] < 1.1 * F_MIN_HZ, "{}", f[0]);
        assert!(f[COMPONENTS - 1] < F_MAX_HZ && f[COMPONENTS - 1] > 0.9 * F_MAX_HZ);
        // Equal ln-width bins: a_k² ∝ S(f_k) f_k, so the ratio of two follows the spectrum.
        let (i, j) = (100, 200);
        let ratio = (s.amplitudes()[j] / s.amplitudes()[i]).powi(2);
        let expect =
            kaimal_psd(f[j], 1.0, 200.0, 7.0) * f[j] / (kaimal_psd(f[i], 1.0, 200.0, 7.0) * f[i]);
        assert!((ratio / expect - 1.0).abs() < 1e-9, "{ratio} vs {expect}");
    }

    /// Over 1000 s at intensity 0.1 the wind at the figure centre's height has a standard
    /// deviation within 10 % of I × mean, and its mean is eq. 8's.
    #[test]
    fn the_standard_deviation_is_intensity_times_mean() {
        for seed in [1, 2, 3, 4, 5] {
            let (mean, w) = speeds(&turbulent(0.1, seed), 0.05, 1000.0);
            let (m, sd) = mean_std(&w);
            let ratio = sd / (0.1 * mean);
            eprintln!(
                "seed {seed}: σ/(I·w) = {ratio:.4}, mean/w = {:.4}",
                m / mean
            );
            assert!((ratio - 1.0).abs() < 0.1, "seed {seed}: σ/(I·w) = {ratio}");
            assert!(
                (m / mean - 1.0).abs() < 0.03,
                "seed {seed}: mean {m} vs {mean}"
            );
        }
    }

    /// Hann-windowed periodograms of 1000 s records, averaged over seeds and into bands of
    /// equal width in ln f, and the least-squares slope of ln S against ln f over [lo, hi] Hz.
    fn fitted_slope(lo: f64, hi: f64) -> (f64, f64) {
        let (dt, duration) = (0.25, 1000.0);
        let n = (duration / dt) as usize;
        let (k_lo, k_hi) = ((lo * duration) as usize, (hi * duration) as usize);
        let mut power = vec![0.0; k_hi + 1];
        let table: Vec<(f64, f64)> = (0..n)
            .map(|j| fastmath::sin_cos(std::f64::consts::TAU * j as f64 / n as f64))
            .collect();
        let seeds = 8;
        for seed in 0..seeds {
            let (_, w) = speeds(&turbulent(0.1, seed), dt, duration);
            let (m, _) = mean_std(&w);
            let x: Vec<f64> = w
                .iter()
                .enumerate()
                .map(|(j, y)| {
                    let hann = 0.5 - 0.5 * table[j].1;
                    (y - m) * hann
                })
                .collect();
            for (k, p) in power.iter_mut().enumerate().skip(k_lo) {
                let (mut re, mut im) = (0.0, 0.0);
                for (j, xj) in x.iter().enumerate() {
                    let (s, c) = table[(k * j) % n];
                    re += xj * c;
                    im -= xj * s;
                }
                *p += re * re + im * im;
            }
        }
        // Bands of equal ln-width, about 8 per decade.
        let bands = ((hi / lo).log10() * 8.0).round() as usize;
        let (mut xs, mut ys) = (Vec::new(), Vec::new());
        for b in 0..bands {
            let f0 = lo * (hi / lo).powf(b as f64 / bands as f64);
            let f1 = lo * (hi / lo).powf((b + 1) as f64 / bands as f64);
            let ks: Vec<usize> = (k_lo..=k_hi)
                .filter(|&k| {
                    let f = k as f64 / duration;
                    f >= f0 && f < f1
                })
                .collect();
            if ks.is_empty() {
                continue;
            }
            let mean_power = ks.iter().map(|&k| power[k]).sum::<f64>() / ks.len() as f64;
            xs.push((f0 * f1).sqrt().ln());
            ys.push(mean_power.ln());
        }
        let slope = |xs: &[f64], ys: &[f64]| {
            let (mx, my) = (mean_std(xs).0, mean_std(ys).0);
            let sxy: f64 = xs.iter().zip(ys).map(|(x, y)| (x - mx) * (y - my)).sum();
            let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
            sxy / sxx
        };
        let measured = slope(&xs, &ys);
        // The Kaimal spectrum itself at the same band centres.
        let p = turbulent(0.1, 0);
        let z = reference_height_m(&p);
        let v = WindProfile::new(7.0, 40.0, 0.1).speed(z);
        let theory: Vec<f64> = xs
            .iter()
            .map(|x| kaimal_psd(x.exp(), 1.0, kaimal_length_m(z), v).ln())
            .collect();
        (measured, slope(&xs, &theory))
    }

    /// The spectrum's log-log slope between 0.01 and 0.5 Hz is the Kaimal spectrum's there
    /// (within 0.1), and in its inertial range (0.1–0.5 Hz) within 0.1 of −5/3. Over the
    /// whole 0.01–0.5 Hz band the Kaimal spectrum itself is not yet at −5/3 at the paper's
    /// figure (L/V ≈ 29 s: its local slope is −(5/3)·x/(1 + x), x = 6fL/V, −1.07 at
    /// 0.01 Hz), so its fitted slope there is about −1.5.
    #[test]
    fn the_spectrum_falls_as_kaimal_says() {
        let (measured, theory) = fitted_slope(0.01, 0.5);
        eprintln!("0.01–0.5 Hz: slope {measured:.4}, Kaimal {theory:.4}");
        assert!((measured - theory).abs() < 0.1, "{measured} vs {theory}");
        assert!((theory + 1.5).abs() < 0.05, "{theory}");
        let (measured, theory) = fitted_slope(0.1, 0.5);
        eprintln!("0.1–0.5 Hz: slope {measured:.4}, Kaimal {theory:.4}");
        assert!((measured + 5.0 / 3.0).abs() < 0.1, "{measured} ({theory})");
    }

    #[test]
    fn a_seed_gives_the_same_bits_and_another_seed_another_series() {
        let (_, a) = speeds(&turbulent(0.1, 42), 0.01, 50.0);
        let (_, b) = speeds(&turbulent(0.1, 42), 0.01, 50.0);
        let (_, c) = speeds(&turbulent(0.1, 43), 0.01, 50.0);
        let bits = |x: &[f64]| x.iter().map(|y| y.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b));
        let differ = a.iter().zip(&c).filter(|(x, y)| x != y).count();
        assert!(differ > a.len() * 9 / 10, "{differ} of {}", a.len());
    }

    /// The first sample of seed 1's series, pinned: the same on native and wasm32.
    #[test]
    fn the_series_is_pinned() {
        let s = Series::new(1, kaimal_length_m(35.2), 6.85);
        let g = s.at(123.456);
        assert_eq!(
            g.to_bits(),
            PINNED_SERIES_BITS,
            "{g} = {:#018x}",
            g.to_bits()
        );
    }
    const PINNED_SERIES_BITS: u64 = 0xbfce_4166_09a6_37a0;

    #[test]
    fn the_operating_gust_dips_rises_and_dips() {
        let (t0, vg) = (100.0, 5.0);
        assert_eq!(operating_gust(99.9, t0, vg), 0.0);
        assert_eq!(operating_gust(t0 + GUST_DURATION_S + 0.1, t0, vg), 0.0);
        let peak = operating_gust(t0 + GUST_DURATION_S / 2.0, t0, vg);
        assert!((peak - 0.74 * vg).abs() < 1e-12, "{peak}");
        let dip = (0..100)
            .map(|i| operating_gust(t0 + i as f64 * 0.03, t0, vg))
            .fold(f64::INFINITY, f64::min);
        assert!(dip < -0.2 * vg && dip > -0.3 * vg, "{dip}");
        assert!(operating_gust(t0 + GUST_DURATION_S, t0, vg).abs() < 1e-12);
        let mut p = Params::default();
        p.wind.gust_time_s = t0;
        p.wind.gust_speed_m_s = vg;
        let mut g = Gusts::new(&p).unwrap();
        assert_eq!(g.at(50.0), WindNow::STEADY);
        assert_eq!(g.at(t0 + 5.25).scale, 1.0);
        assert_eq!(g.at(t0 + 5.25).add, peak);
    }
}
