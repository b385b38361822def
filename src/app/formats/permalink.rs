//! The permalink: every non-default parameter under the core's dotted keys in the URL hash,
//! `#path.direction=up&wind.speed_ref_m_s=9`.
//!
//! Parsing never fails: unknown keys, unparsable or out-of-range values and cross-field
//! violations keep the default for that key and produce a warning naming the key. Pure
//! functions, usable natively and unit-tested.

use crate::sim::keys;
use crate::sim::sweep::{self, Axis, SweepSpec};
use crate::sim::Params;

/// Longest hash we read or write, characters. Longer input is cut at the last complete
/// `key=value` pair within the limit (with a warning).
pub const MAX_HASH_LEN: usize = 2000;
/// The link's key naming a preset (`preset=beluga`): the parameters start from it.
pub const PRESET_KEY: &str = "preset";

/// The permalink key that names the tab (`#view=compare&…`); not a parameter.
pub const VIEW_KEY: &str = "view";

/// Take the `view=` entry out of a hash: the tab it names (None if absent or unknown), the
/// rest of the hash for [`parse_permalink`], and a warning for an unknown view.
pub fn split_view(
    hash: &str,
    keys: &[&'static str],
) -> (Option<&'static str>, String, Option<String>) {
    let text = hash.trim();
    let text = text.strip_prefix('#').unwrap_or(text);
    let (mut tab, mut warning) = (None, None);
    let rest: Vec<&str> = text
        .split('&')
        .filter(|pair| match pair.trim().split_once('=') {
            Some((k, v)) if k.trim() == VIEW_KEY => {
                let v = percent_decode(v.trim());
                tab = keys.iter().copied().find(|k| *k == v);
                if tab.is_none() {
                    let names = keys;
                    warning = Some(format!(
                        "permalink: {VIEW_KEY} = {v:?}: no such view; allowed: one of {}; showing the flight view",
                        names.join(", ")
                    ));
                }
                false
            }
            _ => true,
        })
        .collect();
    // The rest keeps its '#': parse_permalink strips exactly one, as it would have here.
    (tab, format!("#{}", rest.join("&")), warning)
}

/// `hash` (from [`to_permalink`]) with the tab named `key` (`view=key`) in front.
pub fn with_view(hash: &str, key: &str) -> String {
    let view = format!("{VIEW_KEY}={key}");
    if hash.is_empty() {
        view
    } else {
        format!("{view}&{hash}")
    }
}

/// The permalink keys of a sweep (the Explore tab), not parameters: `vary=KEY:LO:HI:N` (once
/// or twice), `directions=down,up`, `models=seed,houska-diehl`.
pub const SWEEP_KEYS: [&str; 3] = ["vary", "directions", "models"];

/// The permalink key that opens a lesson step (`#lesson=4`, 1-based); not a parameter.
pub const LESSON_KEY: &str = "lesson";

/// Take the `lesson=` entry out of a hash: the 0-based step it names if it is a whole number
/// from 1 to `steps`, the rest of the hash, and the value as written when it is not (for the
/// warning, which the app words in the page's language).
pub fn split_lesson(hash: &str, steps: usize) -> (Option<usize>, String, Option<String>) {
    let text = hash.trim();
    let text = text.strip_prefix('#').unwrap_or(text);
    let (mut step, mut bad) = (None, None);
    let rest: Vec<&str> = text
        .split('&')
        .filter(|pair| match pair.trim().split_once('=') {
            Some((k, v)) if k.trim() == LESSON_KEY => {
                let v = percent_decode(v.trim());
                match v.parse::<usize>() {
                    Ok(n) if (1..=steps).contains(&n) => step = Some(n - 1),
                    _ => bad = Some(v),
                }
                false
            }
            _ => true,
        })
        .collect();
    (step, format!("#{}", rest.join("&")), bad)
}

/// Take the sweep entries out of a hash (as [`split_view`] leaves it): the rest for
/// [`parse_permalink`], the sweep if the link names one, and a warning per bad entry (each
/// names the entry and what is allowed). A link with a bad entry starts no sweep.
pub fn split_sweep(hash: &str) -> (String, Option<SweepSpec>, Vec<String>) {
    let text = hash.trim();
    let text = text.strip_prefix('#').unwrap_or(text);
    let mut spec = SweepSpec::default();
    let (mut named, mut bad, mut warnings) = (false, false, Vec::new());
    let mut rest = Vec::new();
    for pair in text.split('&') {
        let Some((k, v)) = pair.trim().split_once('=') else {
            rest.push(pair);
            continue;
        };
        let (k, v) = (percent_decode(k.trim()), percent_decode(v.trim()));
        let parsed = match k.as_str() {
            "vary" => Axis::parse(&v).map(|a| spec.axes.push(a)),
            "directions" => sweep::parse_directions(&v).map(|d| spec.directions = d),
            "models" => sweep::parse_models(&v).map(|m| spec.models = m),
            _ => {
                rest.push(pair);
                continue;
            }
        };
        named |= k == "vary";
        if let Err(e) = parsed {
            bad = true;
            let why = (k == "vary")
                .then(|| range_warning(&v))
                .flatten()
                .unwrap_or_else(|| e.0.trim_start_matches("--").to_string());
            warnings.push(format!("{why}; no sweep started"));
        }
    }
    if named && !bad {
        if let Err(e) = spec.check() {
            bad = true;
            warnings.push(format!(
                "{}; no sweep started",
                e.0.trim_start_matches("--")
            ));
        }
    }
    let spec = (named && !bad).then_some(spec);
    (format!("#{}", rest.join("&")), spec, warnings)
}

/// A sweep's `vary=KEY:LO:HI:N` whose first or last value is outside the key's range, worded
/// as the parameters' own warnings are ("path.width_deg = 150 (the sweep's last value): out
/// of range; allowed (0, 120] deg"); None for any other problem.
fn range_warning(v: &str) -> Option<String> {
    let mut parts = v.split(':');
    let key = parts.next()?.trim();
    // An unknown key keeps the sweep's own message (with its "did you mean").
    keys::spec(key)?;
    let mut value = || parts.next()?.trim().parse::<f64>().ok();
    let (lo, hi) = (value()?, value()?);
    [("first", lo), ("last", hi)]
        .iter()
        .find_map(|&(which, x)| {
            keys::check_value(key, &serde_json::Value::from(x))
                .err()
                .map(|e| format!("{key} = {x} (the sweep's {which} value): {}", e.message))
        })
}

/// Parse a URL hash (with or without the leading `#`) into parameters and warnings.
pub fn parse_permalink(hash: &str) -> (Params, Vec<String>) {
    let mut warnings = Vec::new();
    let mut text = hash.trim();
    text = text.strip_prefix('#').unwrap_or(text);
    if text.chars().count() > MAX_HASH_LEN {
        let cut: String = text.chars().take(MAX_HASH_LEN).collect();
        // Keep only complete pairs: drop the part after the last '&' inside the limit.
        let kept = match cut.rfind('&') {
            Some(i) => cut[..i].to_string(),
            None => String::new(),
        };
        warnings.push(format!(
            "permalink: longer than {MAX_HASH_LEN} characters ({} given); the rest was ignored",
            text.chars().count()
        ));
        return finish(&kept, warnings);
    }
    finish(text, warnings)
}

fn finish(text: &str, mut warnings: Vec<String>) -> (Params, Vec<String>) {
    // The last value of each key is the one used: collect first, then apply (applying in
    // order would keep an earlier good value when a later one is bad).
    let mut pairs: Vec<(String, String)> = Vec::new();
    for pair in text.split('&').map(str::trim).filter(|s| !s.is_empty()) {
        let (k, v) = match pair.split_once('=') {
            Some((k, v)) => (percent_decode(k), percent_decode(v)),
            None => {
                let k = percent_decode(pair);
                warnings.push(format!("{k}: no value given (expected {k}=VALUE); ignored"));
                continue;
            }
        };
        let k = k.trim().to_string();
        if let Some(i) = pairs.iter().position(|(x, _)| *x == k) {
            warnings.push(format!("{k}: given more than once; the last value is used"));
            pairs.remove(i);
        }
        pairs.push((k, v));
    }
    // A preset (a ship's kite) is where the other keys start from.
    let defaults = match pairs.iter().position(|(k, _)| k == PRESET_KEY) {
        Some(i) => {
            let (_, name) = pairs.remove(i);
            crate::sim::ship::parse_link_preset(&name).unwrap_or_else(|e| {
                warnings.push(format!("{e}; the paper's kite is used"));
                Params::default()
            })
        }
        None => Params::default(),
    };
    let mut p = defaults.clone();
    for (k, v) in &pairs {
        if let Err(e) = keys::set_text(&mut p, k, v) {
            warnings.push(format!("{e}; the default is used"));
        }
    }
    // Cross-field rules: reset the offending key to its default, or, when it already has
    // it, a key the rule's message names (centre_colatitude_deg = 85 makes the default
    // height_deg fail), until the set is valid. Each round resets at least one key.
    while let Err(errs) = keys::validate(&p) {
        let mut fixed_any = false;
        for e in errs.0 {
            let named = keys::specs()
                .iter()
                .map(|s| s.key)
                .filter(|k| *k != e.key && e.message.contains(k));
            let reset = std::iter::once(e.key.as_str())
                .chain(named)
                .find(|k| keys::get(&p, k) != keys::get(&defaults, k));
            match reset {
                Some(k) => {
                    let d = keys::get(&defaults, k).expect("a spec key");
                    fixed_any |= keys::set(&mut p, k, d).is_ok();
                    if k == e.key {
                        warnings.push(format!("{e}; the default is used"));
                    } else {
                        warnings.push(format!("{e}; {k} keeps its default"));
                    }
                }
                None => warnings.push(format!("{e}; the default is used")),
            }
        }
        if !fixed_any {
            // Not reachable while the defaults are valid; never hand out an invalid set.
            warnings.push(
                "permalink: the parameters could not be made valid; all defaults are used".into(),
            );
            p = Params::default();
            break;
        }
    }
    (p, warnings)
}

/// The hash (without `#`) holding every non-default parameter, in spec order.
pub fn to_permalink(p: &Params) -> String {
    // From the preset the parameters are nearest to, when that is not the paper's kite: a
    // ship's kite changes twenty keys, its link names it and what differs from it.
    let nearest = crate::sim::ship::Preset::ALL
        .into_iter()
        .map(|pre| (pre, keys::differing(p, &pre.params())))
        .min_by_key(|(_, d)| d.len())
        .filter(|(pre, _)| *pre != crate::sim::ship::Preset::default());
    let (mut s, diffs) = match nearest {
        Some((pre, d)) if d.len() < keys::non_default(p).len() => {
            (format!("{PRESET_KEY}={}", pre.as_str()), d)
        }
        _ => (String::new(), keys::non_default(p)),
    };
    for (k, v) in diffs {
        if !s.is_empty() {
            s.push('&');
        }
        s.push_str(k);
        s.push('=');
        s.push_str(&percent_encode(&v));
    }
    s
}

/// Percent-encode everything but unreserved characters (RFC 3986) — values are numbers,
/// words and booleans, so this rarely does anything.
pub fn percent_encode(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~') {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Decode `%XX` escapes and `+` (as a space); invalid escapes are kept as written.
pub fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'%' if i + 2 < b.len() => {
                let hex = std::str::from_utf8(&b[i + 1..i + 3]).ok();
                match hex.and_then(|h| u8::from_str_radix(h, 16).ok()) {
                    Some(v) => {
                        out.push(v);
                        i += 3;
                    }
                    None => {
                        out.push(b'%');
                        i += 1;
                    }
                }
            }
            b'+' => {
                out.push(b' ');
                i += 1;
            }
            c => {
                out.push(c);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod lesson_tests {
    use super::split_lesson;

    #[test]
    fn lesson_steps_are_one_based_and_bounded() {
        let (step, rest, bad) = split_lesson("#lesson=4&path.direction=up", 6);
        assert_eq!(
            (step, rest.as_str(), bad),
            (Some(3), "#path.direction=up", None)
        );
        for v in ["0", "7", "two", "-1"] {
            let (step, rest, bad) = split_lesson(&format!("lesson={v}"), 6);
            assert_eq!((step, rest.as_str()), (None, "#"), "{v}");
            assert_eq!(bad.as_deref(), Some(v));
        }
        assert_eq!(split_lesson("#view=compare", 6).0, None);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_preset_in_the_link_is_where_the_other_keys_start() {
        use crate::sim::ship::Preset;
        let beluga = Preset::Beluga.params();
        assert_eq!(to_permalink(&beluga), "preset=beluga");
        let (p, w) = parse_permalink("preset=beluga");
        assert!(w.is_empty(), "{w:?}");
        assert_eq!(p, beluga);
        let mut windier = beluga.clone();
        windier.wind.speed_ref_m_s = 8.0;
        let link = to_permalink(&windier);
        assert_eq!(link, "preset=beluga&wind.speed_ref_m_s=8.0");
        assert_eq!(parse_permalink(&link).0, windier);
        let (p, w) = parse_permalink("preset=titanic&path.width_deg=30");
        assert_eq!(p.path.width_deg, 30.0, "the other keys still apply");
        assert!(
            w.len() == 1 && w[0].contains("preset") && w[0].contains("titanic"),
            "{w:?}"
        );
        assert_eq!(
            to_permalink(&Params::default()),
            "",
            "the paper's kite names no preset"
        );
    }
    use crate::sim::Direction;

    #[test]
    fn the_view_entry_is_split_off() {
        const KEYS: [&str; 2] = ["flight", "compare"];
        let (tab, rest, w) = split_view("#view=compare&path.direction=up", &KEYS);
        assert_eq!(
            (tab, rest.as_str(), w),
            (Some("compare"), "#path.direction=up", None)
        );
        let (tab, rest, w) = split_view("wind.speed_ref_m_s=9&view=nope", &KEYS);
        assert_eq!((tab, rest.as_str()), (None, "#wind.speed_ref_m_s=9"));
        // One '#' is the hash's own; a second belongs to the first key.
        let (_, rest, _) = split_view("##a=1", &KEYS);
        assert_eq!(parse_permalink(&rest).1, parse_permalink("##a=1").1);
        assert!(w.unwrap().contains("view = \"nope\""));
        assert_eq!(with_view("", "compare"), "view=compare");
        assert_eq!(with_view("a=1", "compare"), "view=compare&a=1");
    }

    #[test]
    fn the_sweep_entries_are_split_off() {
        let (rest, spec, w) = split_sweep(
            "#vary=path.width_deg:20:60:9&sim.duration_s=60&vary=path.height_deg%3A5%3A25%3A5&models=seed,houska-diehl",
        );
        assert!(w.is_empty(), "{w:?}");
        assert_eq!(rest, "#sim.duration_s=60");
        let spec = spec.unwrap();
        assert_eq!(spec.keys(), ["path.width_deg", "path.height_deg"]);
        assert_eq!(spec.models.len(), 2);
        assert_eq!(spec.directions.len(), 2, "both directions by default");
        // No vary: no sweep, and directions alone are taken out quietly.
        let (rest, spec, w) = split_sweep("#directions=up&a=1");
        assert_eq!((rest.as_str(), spec, w.len()), ("#a=1", None, 0));
        // A bad entry or grid: named, and no sweep.
        for (h, want) in [
            ("vary=path.width_deg:1:2", "three numbers"),
            (
                "vary=path.width_deg:1:2:3&vary=path.width_deg:1:2:3",
                "the same key twice",
            ),
            (
                "vary=path.width_deg:1:2:3&models=hd",
                "\"hd\" is not one of",
            ),
        ] {
            let (_, spec, w) = split_sweep(h);
            assert!(spec.is_none(), "{h}");
            assert!(
                w.len() == 1 && w[0].contains(want) && !w[0].contains("--"),
                "{h}: {w:?}"
            );
        }
    }

    #[test]
    fn round_trip() {
        let mut p = Params::default();
        keys::set_text(&mut p, "path.direction", "up").unwrap();
        keys::set_text(&mut p, "wind.speed_ref_m_s", "9").unwrap();
        let h = to_permalink(&p);
        assert_eq!(h, "path.direction=up&wind.speed_ref_m_s=9.0");
        let (q, w) = parse_permalink(&format!("#{h}"));
        assert!(w.is_empty(), "{w:?}");
        assert_eq!(q, p);
        assert_eq!(to_permalink(&Params::default()), "");
    }

    #[test]
    fn example_from_the_issue() {
        let (p, w) = parse_permalink("#path.direction=up&wind.speed_ref_m_s=9");
        assert!(w.is_empty(), "{w:?}");
        assert_eq!(p.path.direction, Direction::Up);
        assert_eq!(p.wind.speed_ref_m_s, 9.0);
    }

    #[test]
    fn empty_and_hash_only() {
        for h in ["", "#", "#&&", "  "] {
            let (p, w) = parse_permalink(h);
            assert_eq!(p, Params::default());
            assert!(w.is_empty(), "{h:?}: {w:?}");
        }
    }

    #[test]
    fn unknown_key_warns_with_suggestion() {
        let (p, w) = parse_permalink("bogus.key=1&path.directon=up");
        assert_eq!(p, Params::default());
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(w[0].contains("bogus.key"), "{w:?}");
        assert!(
            w[1].contains("path.directon") && w[1].contains("path.direction"),
            "{w:?}"
        );
    }

    #[test]
    fn garbage_value_keeps_default() {
        let (p, w) = parse_permalink("path.width_deg=banana&path.direction=up");
        assert_eq!(p.path.width_deg, Params::default().path.width_deg);
        assert_eq!(p.path.direction, Direction::Up, "good keys still apply");
        assert_eq!(w.len(), 1);
        assert!(
            w[0].contains("path.width_deg") && w[0].contains("banana"),
            "{w:?}"
        );
    }

    #[test]
    fn out_of_range_value_keeps_default() {
        let (p, w) = parse_permalink("wind.speed_ref_m_s=9999");
        assert_eq!(p.wind.speed_ref_m_s, 7.0);
        assert_eq!(w.len(), 1);
        assert!(
            w[0].contains("wind.speed_ref_m_s") && w[0].contains("out of range"),
            "{w:?}"
        );
        let (_, w) = parse_permalink("wind.speed_ref_m_s=NaN&kite.mass_kg=inf&path.points=-3");
        assert_eq!(w.len(), 3, "{w:?}");
    }

    #[test]
    fn cross_field_violation_resets_the_key() {
        // In range on its own, but the figure would reach below the horizon.
        let (p, w) = parse_permalink("path.height_deg=59");
        assert_eq!(p.path.height_deg, Params::default().path.height_deg);
        assert!(w.iter().any(|x| x.contains("path.height_deg")), "{w:?}");
        keys::validate(&p).unwrap();
    }

    #[test]
    fn missing_value_and_duplicates() {
        let (p, w) = parse_permalink("path.direction&wind.speed_ref_m_s=8&wind.speed_ref_m_s=9");
        assert_eq!(p.wind.speed_ref_m_s, 9.0);
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(w[0].contains("path.direction"));
        assert!(w[1].contains("more than once"));
    }

    #[test]
    fn too_long_is_cut_at_a_pair_boundary() {
        let mut h = String::from("path.direction=up");
        while h.len() < 3 * MAX_HASH_LEN {
            h.push_str("&wind.speed_ref_m_s=9");
        }
        let (p, w) = parse_permalink(&h);
        assert_eq!(p.path.direction, Direction::Up);
        assert_eq!(p.wind.speed_ref_m_s, 9.0);
        assert!(w[0].contains("longer than 2000"), "{w:?}");
        // A single giant value: nothing kept, one warning, defaults.
        let (p, w) = parse_permalink(&format!("model={}", "x".repeat(5000)));
        assert_eq!(p, Params::default());
        assert_eq!(w.len(), 1, "{w:?}");
    }

    #[test]
    fn percent_coding() {
        assert_eq!(percent_decode("a%20b+c%2"), "a b c%2");
        assert_eq!(percent_decode("%zz%41"), "%zzA");
        assert_eq!(percent_encode("houska-diehl"), "houska-diehl");
        assert_eq!(percent_encode("a b&"), "a%20b%26");
        let (p, w) = parse_permalink("model=houska%2Ddiehl");
        assert!(w.is_empty(), "{w:?}");
        assert_eq!(p.model, crate::sim::Model::HouskaDiehl);
    }

    #[test]
    fn never_panics_on_odd_input() {
        for h in [
            "=",
            "==",
            "&=&",
            "%",
            "%%%",
            "é=ü",
            "model=%FF%FE",
            "\u{0}=\u{0}",
            "a=b=c",
        ] {
            let (p, _) = parse_permalink(h);
            keys::validate(&p).unwrap();
        }
    }
}
