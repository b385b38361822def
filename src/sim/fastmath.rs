//! Inline elementary functions for the per-step path.
//!
//! These are the FreeBSD msun / musl algorithms (the same code as Rust's `libm`, which is
//! what `std` calls on wasm32-unknown-unknown), inlined and restricted to finite arguments
//! of moderate size, with `std` as the fallback elsewhere. Each is within 1 ulp of the exact
//! result on its fast path (the msun bound); against glibc's `std` natively they agree to
//! ≤ 1 ulp (see the tests). What they save:
//! - [`sin_cos`]: one argument reduction shared by sin and cos (on wasm, `f64::sin_cos` is
//!   two calls, each reducing Θ ≈ 1.2 rad > π/4 by π/2 on its own);
//! - [`tan`]: glibc's `tan` is slow; the glide angle is small (< 0.6744 rad: the kernel
//!   needs no reduction);
//! - [`ln`], [`atan2`]: a call and the special-case checks per use.
//!
//! [`sin_cos`] and [`atan2`] are always inlined: with `#[inline]` alone LLVM kept them as
//! calls from the step (about 15 % of its time in the profile, BENCHMARKS.md).
//!
//! The coefficients are msun's, written with all the digits it prints.
#![allow(clippy::excessive_precision)]

/// High 32 bits of `x`'s representation.
#[inline(always)]
fn hi(x: f64) -> u32 {
    (x.to_bits() >> 32) as u32
}

/// sin on [−π/4, π/4] of `x + y` (`y` the tail of a reduced argument, |y| ≤ ulp(x)/2).
#[inline(always)]
fn k_sin(x: f64, y: f64) -> f64 {
    const S1: f64 = -1.666_666_666_666_663_243_48e-1;
    const S2: f64 = 8.333_333_333_322_489_461_24e-3;
    const S3: f64 = -1.984_126_982_985_794_931_34e-4;
    const S4: f64 = 2.755_731_370_707_006_767_89e-6;
    const S5: f64 = -2.505_076_025_340_686_341_95e-8;
    const S6: f64 = 1.589_690_995_211_550_102_21e-10;
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    if y == 0.0 {
        x + v * (S1 + z * r)
    } else {
        x - ((z * (0.5 * y - v * r) - y) - v * S1)
    }
}

/// cos on [−π/4, π/4] of `x + y`.
#[inline(always)]
fn k_cos(x: f64, y: f64) -> f64 {
    const C1: f64 = 4.166_666_666_666_660_190_37e-2;
    const C2: f64 = -1.388_888_888_887_410_957_49e-3;
    const C3: f64 = 2.480_158_728_947_672_941_78e-5;
    const C4: f64 = -2.755_731_435_139_066_330_35e-7;
    const C5: f64 = 2.087_572_321_298_174_827_90e-9;
    const C6: f64 = -1.135_964_755_778_819_482_65e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

/// `x = n π/2 + (y0 + y1)` for |x| < 2²⁰ π/2 (Cody–Waite with π/2 in three 33-bit parts,
/// the later parts only when the first cancels), returns `(n, y0, y1)`.
#[inline(always)]
fn rem_pio2(x: f64, ix: u32) -> (i32, f64, f64) {
    const TO_INT: f64 = 1.5 / f64::EPSILON;
    const INV_PIO2: f64 = std::f64::consts::FRAC_2_PI;
    const PIO2_1: f64 = 1.570_796_326_734_125_614_17;
    const PIO2_1T: f64 = 6.077_100_506_506_192_249_32e-11;
    const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
    const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21;
    const PIO2_3: f64 = 2.022_266_248_711_166_455_80e-21;
    const PIO2_3T: f64 = 8.478_427_660_368_899_569_97e-32;
    let f_n = (x * INV_PIO2 + TO_INT) - TO_INT;
    let n = f_n as i32;
    let mut r = x - f_n * PIO2_1;
    let mut w = f_n * PIO2_1T;
    let mut y0 = r - w;
    let ex = (ix >> 20) as i32;
    let exp_of = |v: f64| (v.to_bits() >> 52) as i32 & 0x7ff;
    if ex - exp_of(y0) > 16 {
        let t = r;
        w = f_n * PIO2_2;
        r = t - w;
        w = f_n * PIO2_2T - ((t - r) - w);
        y0 = r - w;
        if ex - exp_of(y0) > 49 {
            let t = r;
            w = f_n * PIO2_3;
            r = t - w;
            w = f_n * PIO2_3T - ((t - r) - w);
            y0 = r - w;
        }
    }
    (n, y0, (r - y0) - w)
}

/// `(sin x, cos x)` with one argument reduction for both (≤ 1 ulp each). Arguments beyond
/// 2²⁰ π/2 and non-finite ones go to `f64::sin_cos`.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let ix = hi(x) & 0x7fff_ffff;
    if ix <= 0x3fe9_21fb {
        // |x| ≲ π/4: no reduction (tiny x gives (x, 1) from the kernels).
        return (k_sin(x, 0.0), k_cos(x, 0.0));
    }
    if ix >= 0x4139_21fb {
        return x.sin_cos();
    }
    let (n, y0, y1) = rem_pio2(x, ix);
    let (s, c) = (k_sin(y0, y1), k_cos(y0, y1));
    match n & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// `(sin d, cos d)` of a small angle: for |d| ≤ 2⁻⁷ the Taylor series to d⁷ and d⁶ (the
/// first terms left out are below 10⁻²⁰ of the result), else [`sin_cos`].
#[inline(always)]
pub fn sin_cos_small(d: f64) -> (f64, f64) {
    if d.abs() > 0.0078125 {
        return sin_cos(d);
    }
    let z = d * d;
    let s = d + d * z * (-1.0 / 6.0 + z * (1.0 / 120.0 - z * (1.0 / 5040.0)));
    let c = 1.0 - 0.5 * z + z * z * (1.0 / 24.0 - z * (1.0 / 720.0));
    (s, c)
}

/// tan x (≤ 1 ulp): the msun kernel's direct branch for |x| < 0.6744 rad, `f64::tan`
/// elsewhere.
#[inline]
pub fn tan(x: f64) -> f64 {
    const T: [f64; 13] = [
        3.333_333_333_333_340_919_86e-1,
        1.333_333_333_332_012_426_99e-1,
        5.396_825_397_622_605_213_77e-2,
        2.186_948_829_485_954_245_99e-2,
        8.863_239_823_599_300_057_37e-3,
        3.592_079_107_591_312_353_56e-3,
        1.456_209_454_325_290_255_16e-3,
        5.880_412_408_202_640_968_74e-4,
        2.464_631_348_184_699_068_12e-4,
        7.817_944_429_395_570_923_00e-5,
        7.140_724_913_826_081_903_05e-5,
        -1.855_863_748_552_754_566_54e-5,
        2.590_730_518_636_337_128_84e-5,
    ];
    if hi(x) & 0x7fff_ffff >= 0x3fe5_9428 {
        return x.tan();
    }
    let z = x * x;
    let w = z * z;
    let r = T[1] + w * (T[3] + w * (T[5] + w * (T[7] + w * (T[9] + w * T[11]))));
    let v = z * (T[2] + w * (T[4] + w * (T[6] + w * (T[8] + w * (T[10] + w * T[12])))));
    let s = z * x;
    x + (z * (s * (r + v)) + s * T[0])
}

/// Natural logarithm (< 1 ulp) of a positive normal finite `x`; `f64::ln` for all else.
#[inline]
pub fn ln(x: f64) -> f64 {
    const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
    const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
    const LG1: f64 = 6.666_666_666_666_735_130e-1;
    const LG2: f64 = 3.999_999_999_940_941_908e-1;
    const LG3: f64 = 2.857_142_874_366_239_149e-1;
    const LG4: f64 = 2.222_219_843_214_978_396e-1;
    const LG5: f64 = 1.818_357_216_161_805_012e-1;
    const LG6: f64 = 1.531_383_769_920_937_332e-1;
    const LG7: f64 = 1.479_819_860_511_658_591e-1;
    let ui = x.to_bits();
    let hx = (ui >> 32) as u32;
    if !(0x0010_0000..0x7ff0_0000).contains(&hx) {
        return x.ln();
    }
    // x = 2^k (1 + f) with √2/2 < 1 + f < √2.
    let hx = hx + (0x3ff0_0000 - 0x3fe6_a09e);
    let k = (hx >> 20) as i32 - 0x3ff;
    let hx = (hx & 0x000f_ffff) + 0x3fe6_a09e;
    let f = f64::from_bits(((hx as u64) << 32) | (ui & 0xffff_ffff)) - 1.0;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * (LG4 + w * LG6));
    let t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
    let dk = k as f64;
    s * (hfsq + (t2 + t1)) + dk * LN2_LO - hfsq + f + dk * LN2_HI
}

/// `max(x, floor)` for a non-NaN `floor`: `f64::max`'s result (NaN `x` gives `floor`), as
/// two compares. On wasm32, `f64::max` is a call to `fmax` (the `f64.max` instruction
/// propagates NaN, `f64::max` must not).
#[inline(always)]
pub fn max(x: f64, floor: f64) -> f64 {
    if x > floor {
        x
    } else {
        floor
    }
}

/// atan of a finite `x` (≤ 1 ulp).
#[inline(always)]
fn atan(x: f64) -> f64 {
    const ATANHI: [f64; 4] = [
        4.636_476_090_008_060_935_15e-1,
        std::f64::consts::FRAC_PI_4,
        9.827_937_232_473_290_540_82e-1,
        std::f64::consts::FRAC_PI_2,
    ];
    const ATANLO: [f64; 4] = [
        2.269_877_745_296_168_709_24e-17,
        3.061_616_997_868_383_017_93e-17,
        1.390_331_103_123_099_845_16e-17,
        6.123_233_995_736_766_035_87e-17,
    ];
    const AT: [f64; 11] = [
        3.333_333_333_333_293_180_27e-1,
        -1.999_999_999_987_648_324_76e-1,
        1.428_571_427_250_346_637_11e-1,
        -1.111_111_040_546_235_578_80e-1,
        9.090_887_133_436_506_561_96e-2,
        -7.691_876_205_044_829_994_95e-2,
        6.661_073_137_387_531_206_69e-2,
        -5.833_570_133_790_573_486_45e-2,
        4.976_877_994_615_932_360_17e-2,
        -3.653_157_274_421_691_552_70e-2,
        1.628_582_011_536_578_236_23e-2,
    ];
    let hx = hi(x);
    let ix = hx & 0x7fff_ffff;
    if ix >= 0x4410_0000 {
        // |x| ≥ 2⁶⁶: ±π/2.
        return if hx >> 31 != 0 { -ATANHI[3] } else { ATANHI[3] };
    }
    let poly = |x: f64| {
        let z = x * x;
        let w = z * z;
        let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
        let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
        x * (s1 + s2)
    };
    if ix < 0x3fdc_0000 {
        // |x| < 7/16 (tiny x comes out as x).
        return x - poly(x);
    }
    let a = x.abs();
    let (x, hi, lo) = if ix < 0x3fe6_0000 {
        ((2.0 * a - 1.0) / (2.0 + a), ATANHI[0], ATANLO[0])
    } else if ix < 0x3ff3_0000 {
        ((a - 1.0) / (a + 1.0), ATANHI[1], ATANLO[1])
    } else if ix < 0x4003_8000 {
        ((a - 1.5) / (1.0 + 1.5 * a), ATANHI[2], ATANLO[2])
    } else {
        (-1.0 / a, ATANHI[3], ATANLO[3])
    };
    let z = hi - (poly(x) - lo - x);
    if hx >> 31 != 0 {
        -z
    } else {
        z
    }
}

/// atan2(y, x) in [−π, π] (≤ 2 ulp, msun's method: atan(|y/x|) placed by quadrant) for
/// finite non-zero `x`, `y`; `f64::atan2` for all else.
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    const PI: f64 = std::f64::consts::PI;
    const PI_LO: f64 = 1.224_646_799_147_353_177_2e-16;
    if !(x.is_finite() && y.is_finite()) || x == 0.0 || y == 0.0 {
        return y.atan2(x);
    }
    let z = atan((y / x).abs());
    match (x < 0.0, y < 0.0) {
        (false, false) => z,
        (false, true) => -z,
        (true, false) => PI - (z - PI_LO),
        (true, true) => (z - PI_LO) - PI,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// Distance in ulps between `a` and `b` (same sign, finite).
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} vs {b}");
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    /// Max ulp error of `f` against `g` over n points of [lo, hi].
    fn sweep(lo: f64, hi: f64, n: usize, f: impl Fn(f64) -> f64, g: impl Fn(f64) -> f64) -> u64 {
        (0..=n)
            .map(|i| lo + (hi - lo) * i as f64 / n as f64)
            .map(|x| ulps(f(x), g(x)))
            .max()
            .unwrap()
    }

    #[test]
    fn sin_cos_small_within_one_ulp_of_std() {
        // The RK4 stages' increments of Θ and Φ (dt·rate: below 10⁻³ rad), and the series'
        // whole range, then the fallback beyond it.
        for &(lo, hi) in &[(-1e-3, 1e-3), (-0.0078125, 0.0078125), (-0.5, 0.5)] {
            let n = 200_000;
            assert!(
                sweep(lo, hi, n, |x| sin_cos_small(x).0, f64::sin) <= 1,
                "sin {hi}"
            );
            assert!(
                sweep(lo, hi, n, |x| sin_cos_small(x).1, f64::cos) <= 1,
                "cos {hi}"
            );
        }
        assert_eq!(sin_cos_small(0.0), (0.0, 1.0));
    }

    #[test]
    fn sin_cos_within_one_ulp_of_std() {
        // Colatitudes and azimuths (the kite's range and beyond), roll, and huge arguments.
        for &(lo, hi) in &[(-0.8, 0.8), (0.7, 1.7), (-7.0, 7.0), (-1e4, 1e4)] {
            let n = 200_000;
            assert!(
                sweep(lo, hi, n, |x| sin_cos(x).0, f64::sin) <= 1,
                "sin on [{lo}, {hi}]"
            );
            assert!(
                sweep(lo, hi, n, |x| sin_cos(x).1, f64::cos) <= 1,
                "cos on [{lo}, {hi}]"
            );
        }
        // Near multiples of π/2 (cancellation) and tiny arguments.
        for k in 1..8 {
            let x = k as f64 * std::f64::consts::FRAC_PI_2;
            for x in [x, x.next_up(), x.next_down()] {
                let ((s, c), (s0, c0)) = (sin_cos(x), x.sin_cos());
                assert!(ulps(s, s0) <= 1 && ulps(c, c0) <= 1, "{x}");
            }
        }
        assert_eq!(sin_cos(1e-300), (1e-300, 1.0));
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
        assert_eq!(sin_cos(1e10), 1e10f64.sin_cos());
        // Pinned: Θ = 70°.
        let (s, c) = sin_cos(70f64.to_radians());
        assert!(
            (s - 0.939_692_620_785_908_3).abs() < 2e-16
                && (c - 0.342_020_143_325_668_8).abs() < 1e-16
        );
    }

    #[test]
    fn tan_within_one_ulp_of_std() {
        assert!(sweep(-0.674, 0.674, 200_000, tan, f64::tan) <= 1);
        assert!(sweep(0.6, 1.5, 10_000, tan, f64::tan) <= 1, "fallback");
        assert!(
            (tan(0.2041) - 0.206_982_084_563_831_7).abs() < 1e-16,
            "{}",
            tan(0.2041)
        );
        assert_eq!(tan(0.0), 0.0);
    }

    #[test]
    fn ln_within_one_ulp_of_std() {
        assert!(sweep(0.05, 200.0, 200_000, ln, f64::ln) <= 1);
        assert!(sweep(1e-300, 1e300, 200_000, ln, f64::ln) <= 1);
        assert_eq!(ln(1.0), 0.0);
        assert_eq!(ln(0.0), f64::NEG_INFINITY);
        assert!(ln(-1.0).is_nan());
        assert!((ln(40.0) - 3.688_879_454_113_936).abs() < 1e-15);
    }

    #[test]
    fn max_is_f64_max() {
        for x in [f64::NAN, -1.0, 0.0, 1e-13, 1e-12, 3.0, f64::INFINITY] {
            assert_eq!(max(x, 1e-12).to_bits(), x.max(1e-12).to_bits(), "{x}");
        }
    }

    #[test]
    fn atan2_within_two_ulp_of_std() {
        let n = 1000;
        let mut worst = 0;
        for i in 0..n {
            let a = -3.2 + 6.4 * i as f64 / n as f64;
            for r in [1e-3, 0.7, 1.0, 30.0] {
                let (y, x) = (r * a.sin(), r * a.cos());
                worst = worst.max(ulps(atan2(y, x), y.atan2(x)));
            }
        }
        assert!(worst <= 2, "{worst}");
        for (y, x) in [
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 0.0),
            (1e300, 1e-300),
            (f64::NAN, 1.0),
        ] {
            let (a, b) = (atan2(y, x), y.atan2(x));
            assert!(a == b || (a.is_nan() && b.is_nan()), "atan2({y}, {x})");
        }
        assert!((atan2(-1.0, -1.0) + 0.75 * std::f64::consts::PI).abs() < 1e-15);
    }
}
