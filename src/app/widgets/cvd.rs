//! How two colours look to a red-green colour-blind student, and how far apart they are:
//! the simulation of deuteranopia of Machado, Oliveira & Fernandes (2009, severity 1, the
//! matrix applied to linear sRGB) and the CIEDE2000 colour difference (ΔE₀₀, CIE Lab with a
//! D65 white). A ΔE₀₀ near 1 is a just-noticeable difference; two thin arrows read as
//! different colours at a glance from about 10 on.

use egui::Color32;

/// Machado et al. (2009), deuteranopia at severity 1.0, on linear RGB.
const DEUTERANOPIA: [[f64; 3]; 3] = [
    [0.367_322, 0.860_646, -0.227_968],
    [0.280_085, 0.672_501, 0.047_413],
    [-0.011_820, 0.042_940, 0.968_881],
];

fn to_linear(v: u8) -> f64 {
    let v = f64::from(v) / 255.0;
    if v <= 0.040_45 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

fn to_srgb(v: f64) -> u8 {
    let v = v.clamp(0.0, 1.0);
    let s = if v <= 0.003_130_8 {
        12.92 * v
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    };
    (s * 255.0).round() as u8
}

/// `c` as a deuteranope sees it.
pub fn deuteranopia(c: Color32) -> Color32 {
    let l = [to_linear(c.r()), to_linear(c.g()), to_linear(c.b())];
    let m = |row: [f64; 3]| to_srgb(row[0] * l[0] + row[1] * l[1] + row[2] * l[2]);
    Color32::from_rgb(m(DEUTERANOPIA[0]), m(DEUTERANOPIA[1]), m(DEUTERANOPIA[2]))
}

/// CIE L*a*b* of an sRGB colour (D65 white).
pub fn lab(c: Color32) -> [f64; 3] {
    let (r, g, b) = (to_linear(c.r()), to_linear(c.g()), to_linear(c.b()));
    let x = (0.412_456_4 * r + 0.357_576_1 * g + 0.180_437_5 * b) / 0.950_47;
    let y = 0.212_672_9 * r + 0.715_152_2 * g + 0.072_175_0 * b;
    let z = (0.019_333_9 * r + 0.119_192_0 * g + 0.950_304_1 * b) / 1.088_83;
    let f = |t: f64| {
        if t > 216.0 / 24_389.0 {
            t.cbrt()
        } else {
            (24_389.0 / 27.0 * t + 16.0) / 116.0
        }
    };
    let (fx, fy, fz) = (f(x), f(y), f(z));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// The CIEDE2000 difference of two colours (Sharma, Wu & Dalal 2005).
pub fn delta_e_2000(c1: Color32, c2: Color32) -> f64 {
    delta_e_2000_lab(lab(c1), lab(c2))
}

/// The CIEDE2000 difference of two CIE Lab colours.
pub fn delta_e_2000_lab([l1, a1, b1]: [f64; 3], [l2, a2, b2]: [f64; 3]) -> f64 {
    let c_bar = (a1.hypot(b1) + a2.hypot(b2)) / 2.0;
    let p7 = |c: f64| (c.powi(7) / (c.powi(7) + 25f64.powi(7))).sqrt();
    let g = 0.5 * (1.0 - p7(c_bar));
    let (a1p, a2p) = ((1.0 + g) * a1, (1.0 + g) * a2);
    let (c1p, c2p) = (a1p.hypot(b1), a2p.hypot(b2));
    let hue = |b: f64, a: f64| b.atan2(a).to_degrees().rem_euclid(360.0);
    let (h1, h2) = (hue(b1, a1p), hue(b2, a2p));
    let dl = l2 - l1;
    let dc = c2p - c1p;
    let dh = if c1p * c2p == 0.0 {
        0.0
    } else {
        let d = h2 - h1;
        if d > 180.0 {
            d - 360.0
        } else if d < -180.0 {
            d + 360.0
        } else {
            d
        }
    };
    let dh_big = 2.0 * (c1p * c2p).sqrt() * (dh / 2.0).to_radians().sin();
    let l_bar = (l1 + l2) / 2.0;
    let cp_bar = (c1p + c2p) / 2.0;
    let h_bar = if c1p * c2p == 0.0 {
        h1 + h2
    } else if (h1 - h2).abs() <= 180.0 {
        (h1 + h2) / 2.0
    } else if h1 + h2 < 360.0 {
        (h1 + h2 + 360.0) / 2.0
    } else {
        (h1 + h2 - 360.0) / 2.0
    };
    let cos = |deg: f64| deg.to_radians().cos();
    let t =
        1.0 - 0.17 * cos(h_bar - 30.0) + 0.24 * cos(2.0 * h_bar) + 0.32 * cos(3.0 * h_bar + 6.0)
            - 0.20 * cos(4.0 * h_bar - 63.0);
    let d_theta = 30.0 * (-((h_bar - 275.0) / 25.0).powi(2)).exp();
    let r_c = 2.0 * p7(cp_bar);
    let s_l = 1.0 + 0.015 * (l_bar - 50.0).powi(2) / (20.0 + (l_bar - 50.0).powi(2)).sqrt();
    let s_c = 1.0 + 0.045 * cp_bar;
    let s_h = 1.0 + 0.015 * cp_bar * t;
    let r_t = -(2.0 * d_theta).to_radians().sin() * r_c;
    let (x, y, z) = (dl / s_l, dc / s_c, dh_big / s_h);
    (x * x + y * y + z * z + r_t * y * z).sqrt()
}

/// The smallest ΔE₀₀ between any two of `colours` as a deuteranope sees them, with the pair.
pub fn closest_pair_deuteranopia(colours: &[Color32]) -> (f64, usize, usize) {
    let mut best = (f64::INFINITY, 0, 0);
    for i in 0..colours.len() {
        for j in i + 1..colours.len() {
            let d = delta_e_2000(deuteranopia(colours[i]), deuteranopia(colours[j]));
            if d < best.0 {
                best = (d, i, j);
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ciede2000_matches_sharmas_reference_pair() {
        // Sharma, Wu & Dalal (2005), table 1: pairs 1, 7 and 25.
        for (a, b, want) in [
            ([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], 2.0425),
            ([50.0, 0.0, 0.0], [50.0, -1.0, 2.0], 2.3669),
            (
                [60.2574, -34.0099, 36.2677],
                [60.4626, -34.1751, 39.4387],
                1.2644,
            ),
        ] {
            let got = delta_e_2000_lab(a, b);
            assert!(
                (got - want).abs() < 1e-4,
                "{a:?} {b:?}: {got} (want {want})"
            );
        }
        let grey = |v| Color32::from_gray(v);
        assert!(delta_e_2000(grey(128), grey(128)) < 1e-9);
        assert!(delta_e_2000(grey(0), grey(255)) > 99.0);
        // Red and green: far apart for everyone else, close for a deuteranope.
        let (red, green) = (
            Color32::from_rgb(220, 40, 40),
            Color32::from_rgb(40, 160, 40),
        );
        assert!(delta_e_2000(red, green) > 50.0);
        let seen = delta_e_2000(deuteranopia(red), deuteranopia(green));
        assert!(seen < 15.0, "{seen}");
    }

    #[test]
    fn deuteranopia_keeps_greys_and_blue_yellow() {
        for v in [0, 90, 200, 255] {
            let g = Color32::from_gray(v);
            let d = deuteranopia(g);
            assert!((i16::from(d.r()) - i16::from(v)).abs() <= 2, "{d:?}");
        }
        let (blue, yellow) = (
            Color32::from_rgb(30, 90, 230),
            Color32::from_rgb(240, 220, 40),
        );
        assert!(delta_e_2000(deuteranopia(blue), deuteranopia(yellow)) > 40.0);
    }
}
