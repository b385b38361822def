//! Phase averaging of the traction (Behrel et al. 2018, as used for the paper's Table 4).
//!
//! The record is cut into periods at each pass of the target path's phase origin; each
//! period is mapped to [0, 1), binned, and the bins are averaged over periods.

use serde::{Deserialize, Serialize};

/// Table-4 quantities of a phase-averaged curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PhaseStats {
    /// Mean of the phase-averaged curve, N.
    pub mean_n: f64,
    /// Maximum of the phase-averaged curve, N.
    pub max_n: f64,
    /// Minimum of the phase-averaged curve, N.
    pub min_n: f64,
    /// max − min, N.
    pub amplitude_n: f64,
    /// (max − min) / mean · 100, %.
    pub amplitude_pct: f64,
    /// Mean period, s.
    pub period_s: f64,
    /// Number of complete periods averaged.
    pub cycles: usize,
    /// Sample standard deviation of the per-loop means (each loop's binned curve averaged
    /// over its bins), N; 0 before the second loop.
    #[serde(default)]
    pub loop_mean_sd_n: f64,
    /// Standard error of `mean_n` from the per-loop means, `loop_mean_sd_n / sqrt(cycles)`,
    /// N (docs/MODEL.md, "Comparing two runs"); 0 before the second loop.
    #[serde(default)]
    pub standard_error_n: f64,
    /// Damage-equivalent load of the traction after the discarded start, N
    /// ([`crate::sim::fatigue`]); 0 where no run filled it in.
    #[serde(default)]
    pub del_n: f64,
    /// Rainflow cycles counted in that traction (half cycles as ½).
    #[serde(default)]
    pub rainflow_cycles: f64,
}

/// Streaming phase averager: memory is one period of samples plus the bins, independent of
/// the run's duration.
#[derive(Clone, Debug)]
pub struct PhaseAverager {
    bins: usize,
    sums: Vec<f64>,
    current: Vec<f64>,
    current_start: Option<f64>,
    cycles: usize,
    period_total: f64,
    /// Per bin: running mean and sum of squared deviations over loops (Welford), for the
    /// ±1σ band. Kept beside `sums`, which alone gives the curve (Table 4's numbers).
    bin_mean: Vec<f64>,
    bin_m2: Vec<f64>,
    /// The same over the per-loop means, for the standard error of the mean.
    loop_mean: f64,
    loop_m2: f64,
    /// Batch means of the per-loop means, for a standard error that allows for correlated
    /// loops ([`PhaseAverager::batch_standard_error_n`]).
    batches: BatchMeans,
}

// The bins' count comes from the parameters; the vectors must fit it.
crate::sim::checkpoint::saved!(PhaseAverager {
    sums, current, current_start, cycles, period_total, bin_mean, bin_m2, loop_mean, loop_m2,
    batches,
} check |a| [a.sums.len(), a.bin_mean.len(), a.bin_m2.len()] == [a.bins; 3], "phase bins");

/// Most complete batches kept; when full, neighbours merge and the batch length doubles, so
/// between `MAX_BATCHES / 2` and `MAX_BATCHES` batches hold all but the last few loops.
pub const MAX_BATCHES: usize = 16;

/// Batch means in constant memory: consecutive values are grouped into batches of
/// `len` (a power of two, doubled whenever [`MAX_BATCHES`] batches are complete), and each
/// complete batch's mean is kept. Values inside a batch may be correlated; if batches are
/// long compared with the correlation time, their means are nearly independent, and their
/// sample standard deviation / sqrt(batches) is the standard error of the overall mean.
#[derive(Clone, Debug)]
pub struct BatchMeans {
    means: [f64; MAX_BATCHES],
    full: usize,
    len: usize,
    partial_sum: f64,
    partial_n: usize,
}

crate::sim::checkpoint::saved!(BatchMeans { means, full, len, partial_sum, partial_n }
    check |b| b.full < MAX_BATCHES && b.partial_n < b.len, "batch means");

impl Default for BatchMeans {
    fn default() -> Self {
        Self {
            means: [0.0; MAX_BATCHES],
            full: 0,
            len: 1,
            partial_sum: 0.0,
            partial_n: 0,
        }
    }
}

impl BatchMeans {
    /// Add the next value.
    pub fn push(&mut self, x: f64) {
        self.partial_sum += x;
        self.partial_n += 1;
        if self.partial_n < self.len {
            return;
        }
        self.means[self.full] = self.partial_sum / self.len as f64;
        self.full += 1;
        self.partial_sum = 0.0;
        self.partial_n = 0;
        if self.full == MAX_BATCHES {
            for i in 0..MAX_BATCHES / 2 {
                self.means[i] = 0.5 * (self.means[2 * i] + self.means[2 * i + 1]);
            }
            self.full = MAX_BATCHES / 2;
            self.len *= 2;
        }
    }

    /// Complete batches, and the values in each.
    pub fn batches(&self) -> (usize, usize) {
        (self.full, self.len)
    }

    /// The standard error of the mean from the complete batches' means: their sample
    /// standard deviation / sqrt(batches); 0 before two batches.
    pub fn standard_error(&self) -> f64 {
        let b = &self.means[..self.full];
        if b.len() < 2 {
            return 0.0;
        }
        let n = b.len() as f64;
        let m = b.iter().sum::<f64>() / n;
        let var = b.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0);
        (var / n).sqrt()
    }
}

/// One Welford update of (`mean`, `m2`) with the `n`-th value `x` (n ≥ 1).
#[inline]
fn welford(mean: &mut f64, m2: &mut f64, n: usize, x: f64) {
    let d = x - *mean;
    *mean += d / n as f64;
    *m2 += d * (x - *mean);
}

/// Sample standard deviation from a Welford `m2` over `n` values (0 for n < 2).
fn sample_sd(m2: f64, n: usize) -> f64 {
    if n < 2 {
        0.0
    } else {
        (m2 / (n - 1) as f64).max(0.0).sqrt()
    }
}

impl PhaseAverager {
    /// An averager with `bins` phase bins (≥ 1).
    pub fn new(bins: usize) -> Self {
        let bins = bins.max(1);
        Self {
            bins,
            sums: vec![0.0; bins],
            current: Vec::with_capacity(1 << 16),
            current_start: None,
            cycles: 0,
            period_total: 0.0,
            bin_mean: vec![0.0; bins],
            bin_m2: vec![0.0; bins],
            loop_mean: 0.0,
            loop_m2: 0.0,
            batches: BatchMeans::default(),
        }
    }

    /// Forget all periods; averaging restarts at the next boundary.
    pub fn reset(&mut self) {
        self.sums.iter_mut().for_each(|s| *s = 0.0);
        self.current.clear();
        self.current_start = None;
        self.cycles = 0;
        self.period_total = 0.0;
        self.bin_mean.iter_mut().for_each(|s| *s = 0.0);
        self.bin_m2.iter_mut().for_each(|s| *s = 0.0);
        self.loop_mean = 0.0;
        self.loop_m2 = 0.0;
        self.batches = BatchMeans::default();
    }

    /// A period boundary (phase 0) at time `t`. Samples pushed since the previous boundary
    /// form one period; `record` false drops them (e.g. during the discarded start).
    /// Returns true when a period was added.
    pub fn boundary(&mut self, t: f64, record: bool) -> bool {
        let mut added = false;
        if let (Some(t0), true) = (self.current_start, record) {
            let n = self.current.len();
            if n >= self.bins {
                let k = self.cycles + 1;
                let mut loop_sum = 0.0;
                for b in 0..self.bins {
                    let (lo, hi) = (b * n / self.bins, (b + 1) * n / self.bins);
                    let m = self.current[lo..hi].iter().sum::<f64>() / (hi - lo) as f64;
                    self.sums[b] += m;
                    welford(&mut self.bin_mean[b], &mut self.bin_m2[b], k, m);
                    loop_sum += m;
                }
                let loop_mean = loop_sum / self.bins as f64;
                welford(&mut self.loop_mean, &mut self.loop_m2, k, loop_mean);
                self.batches.push(loop_mean);
                self.cycles = k;
                self.period_total += t - t0;
                added = true;
            }
        }
        self.current.clear();
        self.current_start = record.then_some(t);
        added
    }

    /// Add one sample of the current period (ignored before the first recorded boundary).
    #[inline]
    pub fn push(&mut self, value: f64) {
        if self.current_start.is_some() {
            self.current.push(value);
        }
    }

    /// Number of complete periods averaged.
    pub fn cycles(&self) -> usize {
        self.cycles
    }

    /// The phase-averaged curve (empty before the first complete period).
    pub fn curve(&self) -> Vec<f64> {
        if self.cycles == 0 {
            return Vec::new();
        }
        self.sums.iter().map(|s| s / self.cycles as f64).collect()
    }

    /// Spread of the loops about the phase-averaged curve: per bin, the sample standard
    /// deviation over the loops averaged so far, N (the ±1σ band; zeros with one loop, empty
    /// before the first).
    pub fn spread(&self) -> Vec<f64> {
        if self.cycles == 0 {
            return Vec::new();
        }
        self.bin_m2
            .iter()
            .map(|&m2| sample_sd(m2, self.cycles))
            .collect()
    }

    /// The standard error of the mean by batch means of the per-loop means
    /// ([`BatchMeans`]), N: unlike `standard_error_n` it allows for loops that are not
    /// independent, such as loops flown through the same slow gust (docs/MODEL.md,
    /// "Standard error under gusts"). 0 before two batches.
    pub fn batch_standard_error_n(&self) -> f64 {
        self.batches.standard_error()
    }

    /// The batch means behind [`Self::batch_standard_error_n`].
    pub fn batch_means(&self) -> &BatchMeans {
        &self.batches
    }

    /// Table-4 statistics, or None before the first complete period.
    pub fn stats(&self) -> Option<PhaseStats> {
        let curve = self.curve();
        let mut s = stats_of(
            &curve,
            self.period_total / self.cycles.max(1) as f64,
            self.cycles,
        )?;
        s.loop_mean_sd_n = sample_sd(self.loop_m2, self.cycles);
        s.standard_error_n = s.loop_mean_sd_n / (self.cycles as f64).sqrt();
        Some(s)
    }
}

/// Table-4 statistics of a phase-averaged `curve` (None if empty).
pub fn stats_of(curve: &[f64], period_s: f64, cycles: usize) -> Option<PhaseStats> {
    if curve.is_empty() {
        return None;
    }
    let mean = curve.iter().sum::<f64>() / curve.len() as f64;
    let max = curve.iter().cloned().fold(f64::MIN, f64::max);
    let min = curve.iter().cloned().fold(f64::MAX, f64::min);
    Some(PhaseStats {
        mean_n: mean,
        max_n: max,
        min_n: min,
        amplitude_n: max - min,
        amplitude_pct: (max - min) / mean * 100.0,
        period_s,
        cycles,
        loop_mean_sd_n: 0.0,
        standard_error_n: 0.0,
        del_n: 0.0,
        rainflow_cycles: 0.0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn recovers_a_synthetic_periodic_signal_with_jittered_periods() {
        // f(φ) = 1800 + 500 cos(2π·2φ) + 100 sin(2πφ), periods alternating 9.5 s and 10.5 s.
        let f = |ph: f64| 1800.0 + 500.0 * (4.0 * PI * ph).cos() + 100.0 * (2.0 * PI * ph).sin();
        let dt = 0.001;
        let mut avg = PhaseAverager::new(100);
        let mut t = 0.0;
        avg.boundary(t, false);
        for k in 0..20 {
            let period = if k % 2 == 0 { 9.5 } else { 10.5 };
            let n = (period / dt) as usize;
            avg.boundary(t, k >= 2);
            for j in 0..n {
                avg.push(f(j as f64 / n as f64));
                t += dt;
            }
        }
        avg.boundary(t, true);
        let s = avg.stats().unwrap();
        assert_eq!(s.cycles, 18);
        assert!((s.period_s - 10.0).abs() < 1e-6, "{}", s.period_s);
        assert!((s.mean_n - 1800.0).abs() < 0.01, "{}", s.mean_n);
        let c = avg.curve();
        for (b, v) in c.iter().enumerate() {
            // Bin average of f over [b, b+1)/100 vs f at the bin centre: within 1 N.
            assert!(
                (v - f((b as f64 + 0.5) / 100.0)).abs() < 1.0,
                "bin {b}: {v}"
            );
        }
        // Extremes of f: 2302.5 and 1200 (bin averaging shaves a little off the peaks).
        assert!((s.max_n - 2302.5).abs() < 15.0 && (s.min_n - 1200.0).abs() < 15.0);
    }

    #[test]
    fn spread_and_standard_error_of_a_signal_with_known_per_bin_variance() {
        // Loop k carries f(φ) + a_k·g(φ) with a_k = +1, −1, +1, −1, …: per bin the loops'
        // values are c ± d, so over n (even) loops the sample SD is |d|·sqrt(n/(n−1)).
        // The per-loop means are F ± G (G the mean of g over a loop), whose SD is likewise
        // |G|·sqrt(n/(n−1)) and whose standard error is that over sqrt(n).
        let f = |ph: f64| 1800.0 + 400.0 * (2.0 * PI * ph).cos();
        let g = |ph: f64| 30.0 + 50.0 * (4.0 * PI * ph).sin();
        let (bins, per_loop, loops) = (20, 2000, 10);
        let mut avg = PhaseAverager::new(bins);
        let mut t = 0.0;
        for k in 0..=loops {
            avg.boundary(t, true);
            if k == loops {
                break;
            }
            let a = if k % 2 == 0 { 1.0 } else { -1.0 };
            for j in 0..per_loop {
                let ph = j as f64 / per_loop as f64;
                avg.push(f(ph) + a * g(ph));
                t += 0.001;
            }
        }
        assert_eq!(avg.cycles(), loops);
        let n = loops as f64;
        let c = (n / (n - 1.0)).sqrt();
        let spread = avg.spread();
        assert_eq!(spread.len(), bins);
        for (b, sd) in spread.iter().enumerate() {
            // The bin average of g over its samples (what the averager bins).
            let lo = b * per_loop / bins;
            let hi = (b + 1) * per_loop / bins;
            let gb: f64 =
                (lo..hi).map(|j| g(j as f64 / per_loop as f64)).sum::<f64>() / (hi - lo) as f64;
            assert!(
                (sd - gb.abs() * c).abs() < 1e-9,
                "bin {b}: {sd} vs {}",
                gb.abs() * c
            );
        }
        let s = avg.stats().unwrap();
        // G = 30 exactly (the sine averages out over whole bins of a whole loop).
        assert!(
            (s.loop_mean_sd_n - 30.0 * c).abs() < 1e-6,
            "{}",
            s.loop_mean_sd_n
        );
        assert!((s.standard_error_n - 30.0 * c / n.sqrt()).abs() < 1e-6);
        assert!((s.mean_n - 1800.0).abs() < 1e-6);
    }

    #[test]
    fn batch_means_allow_for_correlated_loops() {
        // Independent values: the batch-means standard error is close to σ/√n.
        let mut state = 12345u64;
        let mut uniform = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let n = 4096;
        let mut iid = BatchMeans::default();
        let mut ar = BatchMeans::default();
        let (rho, mut x) = (0.9, 0.0);
        for _ in 0..n {
            let e = uniform();
            iid.push(e);
            x = rho * x + e;
            ar.push(x);
        }
        let (full, len) = iid.batches();
        assert!((8..16).contains(&full) && len * full <= n, "{full} × {len}");
        let sigma = (1.0f64 / 12.0).sqrt();
        let ratio = iid.standard_error() / (sigma / (n as f64).sqrt());
        assert!((0.5..1.5).contains(&ratio), "{ratio}");
        // AR(1) with ρ = 0.9: var of the mean ≈ σ_x² (1 + ρ)/(1 − ρ)/n, σ_x² = σ²/(1 − ρ²),
        // i.e. SE = 10 σ/√n, where the naive σ_x/√n says 2.3 σ/√n.
        let ratio = ar.standard_error() / (10.0 * sigma / (n as f64).sqrt());
        assert!((0.5..1.5).contains(&ratio), "{ratio}");
        assert_eq!(BatchMeans::default().standard_error(), 0.0);
    }

    #[test]
    fn one_loop_has_zero_spread() {
        let mut avg = PhaseAverager::new(4);
        avg.boundary(0.0, true);
        (0..8).for_each(|i| avg.push(i as f64));
        avg.boundary(1.0, true);
        assert_eq!(avg.spread(), vec![0.0; 4]);
        assert_eq!(avg.stats().unwrap().standard_error_n, 0.0);
        avg.reset();
        assert!(avg.spread().is_empty());
    }

    #[test]
    fn nothing_before_first_period() {
        let mut avg = PhaseAverager::new(10);
        avg.push(1.0);
        assert!(avg.stats().is_none());
        avg.boundary(0.0, true);
        for _ in 0..5 {
            avg.push(1.0);
        }
        // Fewer samples than bins: the period is not added.
        assert!(!avg.boundary(1.0, true));
        assert_eq!(avg.cycles(), 0);
    }
}
