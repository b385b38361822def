//! The page's two untrusted inputs, natively: the permalink (`app::parse_permalink`) and the
//! imported JSON config (`app::export::import_config`).
//!
//! - 1 000 malformed permalinks (truncated percent-escapes, invalid UTF-8 in escapes, repeated
//!   keys, 100 kB hashes, every key with garbage): no panic, each bad key keeps its default
//!   and is named in the warnings, the result always validates. 25 of them, with what the
//!   page must show, are exported to `e2e/fuzz-hashes.json` for the Chromium test
//!   (`KITELOOP_UPDATE_E2E=1 cargo test --test ui app_inputs` rewrites it; the test fails when
//!   it is stale).
//! - Malformed, deeply nested, oversized and wrongly typed configs: one clear error each.

use kiteloop::app::formats::export::{config_json, import_config, MAX_IMPORT_BYTES};
use kiteloop::app::formats::permalink::{percent_decode, to_permalink, MAX_HASH_LEN};
use kiteloop::app::parse_permalink;
use kiteloop::sim::keys::{self, specs, Kind};
use kiteloop::sim::Params;

#[test]
fn permalink_with_an_unusable_time_step_warns_and_keeps_defaults() {
    let (p, w) = parse_permalink("#sim.dt_s=1e-320");
    assert_eq!(p, Params::default());
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].contains("sim.dt_s") && w[0].contains("1e-320") && w[0].contains("allowed"),
        "{w:?}"
    );
    // In range each, over the step budget together: the run length keeps its default.
    let (p, w) = parse_permalink("#sim.dt_s=0.00001&sim.duration_s=86400");
    keys::validate(&p).unwrap();
    assert_eq!(p.sim.dt_s, 1e-5);
    assert_eq!(p.sim.duration_s, Params::default().sim.duration_s);
    assert!(
        w.iter()
            .any(|x| x.contains("sim.duration_s") && x.contains("at most 1e8 steps")),
        "{w:?}"
    );
}

/// splitmix64, as in tests/fuzz.rs.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
}

const BAD_VALUES: &[&str] = &[
    "banana",
    "NaN",
    "inf",
    "-inf",
    "1e999",
    "",
    "%",
    "%4",
    "%zz",
    "%FF%FE",
    "%C3%28",
    "%E2%82",
    "%ED%A0%80",
    "%00",
    "%25",
    "1%2",
    "tr%75e",
    "%2B",
    "+",
    "-1",
    "1e-320",
    "99999999",
    "0x1",
    "%F0%9F%98",
];
const GOOD_PAIRS: &[&str] = &[
    "path.direction=up",
    "model=houska-diehl",
    "wind.speed_ref_m_s=9",
    "kite.mass_kg=3",
    "path.points=250",
    "cable.radial_drag=false",
    "sim.duration_s=300",
    "path.offset_azimuth_deg=20",
];

/// A value for `key` in a permalink: mostly bad, sometimes in range.
fn value(r: &mut Rng, key: &str) -> String {
    if r.below(4) == 0 {
        if let Some(s) = keys::spec(key) {
            return match s.kind {
                Kind::Real { lo, hi, .. } => format!("{}", lo + (hi - lo) * 0.5),
                Kind::Int { lo, .. } => (lo + 1).to_string(),
                Kind::Bool => "true".into(),
                Kind::Choice(c) => c[c.len() - 1].into(),
            };
        }
    }
    r.pick(BAD_VALUES).to_string()
}

/// Malformed permalink `i` of 1 000.
fn hash(i: u64) -> String {
    let mut r = Rng(i.wrapping_mul(0x2545_f491_4f6c_dd1d) ^ 0x7065_726d);
    r.next();
    let key = |r: &mut Rng| specs()[r.below(specs().len())].key;
    let mut pairs: Vec<String> = Vec::new();
    match i % 6 {
        // Every key with garbage (or now and then a good value).
        0 => {
            for s in specs() {
                pairs.push(format!("{}={}", s.key, value(&mut r, s.key)));
            }
        }
        // Truncated and invalid escapes in keys and values.
        1 => {
            for _ in 0..1 + r.below(6) {
                let k = key(&mut r);
                let esc = *r.pick(&["%", "%7", "%E2%82", "%FF", "%C3%28", "%ED%A0%80", "%2"]);
                pairs.push(match r.below(3) {
                    0 => format!("{k}{esc}={}", value(&mut r, k)),
                    1 => format!("{k}={esc}"),
                    _ => format!("{}={esc}", k.replace('.', "%2E")),
                });
            }
        }
        // Repeated keys, good and bad values in any order.
        2 => {
            let k = key(&mut r);
            for _ in 0..2 + r.below(6) {
                pairs.push(format!("{k}={}", value(&mut r, k)));
            }
            pairs.push(r.pick(GOOD_PAIRS).to_string());
        }
        // 100 kB: many pairs, or one giant value.
        3 => {
            if r.below(2) == 0 {
                let mut n = 0;
                while n < 100_000 {
                    let k = key(&mut r);
                    let p = format!("{k}={}", value(&mut r, k));
                    n += p.len() + 1;
                    pairs.push(p);
                }
            } else {
                let k = key(&mut r);
                pairs.push(format!("{k}={}", "9".repeat(100_000)));
            }
        }
        // Structure: missing values, empty pairs, stray '=' and '#', unknown keys.
        4 => {
            for _ in 0..1 + r.below(8) {
                let k = key(&mut r);
                pairs.push(match r.below(7) {
                    0 => k.to_string(),
                    1 => String::new(),
                    2 => format!("{k}=={}", value(&mut r, k)),
                    3 => format!("={}", value(&mut r, k)),
                    4 => format!("{k}x=1"),
                    5 => format!("#{k}=1"),
                    _ => r.pick(GOOD_PAIRS).to_string(),
                });
            }
        }
        // Cross-field conflicts, each value in range on its own.
        _ => {
            pairs.push(
                (*r.pick(&[
                    "path.centre_colatitude_deg=85",
                    "path.centre_colatitude_deg=5&path.height_deg=40",
                    "sim.discard_s=5000",
                    "sim.duration_s=50&sim.discard_s=60",
                    "sim.dt_s=0.00001&sim.duration_s=999999",
                    "path.height_deg=59&path.centre_colatitude_deg=89",
                ]))
                .to_string(),
            );
            pairs.push(r.pick(GOOD_PAIRS).to_string());
        }
    }
    let mut h = pairs.join("&");
    if r.below(2) == 0 {
        h.insert(0, '#');
    }
    h
}

/// The pairs `parse_permalink` reads from `hash`: the last value of each key, as (decoded
/// key, decoded value), and the keys given without a value (ignored, with a warning).
fn pairs_of(hash: &str) -> (Vec<(String, String)>, Vec<String>) {
    let t = hash.trim();
    let t = t.strip_prefix('#').unwrap_or(t);
    let kept: String = if t.chars().count() > MAX_HASH_LEN {
        let cut: String = t.chars().take(MAX_HASH_LEN).collect();
        cut.rfind('&')
            .map_or(String::new(), |i| cut[..i].to_string())
    } else {
        t.to_string()
    };
    let (mut out, mut bare) = (Vec::<(String, String)>::new(), Vec::new());
    for pair in kept.split('&').map(str::trim).filter(|s| !s.is_empty()) {
        match pair.split_once('=') {
            Some((k, v)) => {
                let k = percent_decode(k).trim().to_string();
                out.retain(|(x, _)| *x != k);
                out.push((k, percent_decode(v)));
            }
            None => bare.push(percent_decode(pair)),
        }
    }
    (out, bare)
}

/// Check one hash; returns the keys that must be named in the warnings.
fn check_hash(h: &str) -> (Params, Vec<String>, Vec<String>) {
    let (p, warnings) = parse_permalink(h);
    keys::validate(&p).unwrap_or_else(|e| panic!("{h:?} gives invalid parameters: {e}"));
    let d = Params::default();
    let mut named = Vec::new();
    let (pairs, bare) = pairs_of(h);
    for k in bare {
        assert!(
            warnings.iter().any(|w| w.contains(&k)),
            "{h:?}: {k:?} without a value is not named in {warnings:?}"
        );
    }
    for (k, v) in pairs {
        let mut q = Params::default();
        if keys::set_text(&mut q, &k, &v).is_ok() {
            // In range on its own: applied, or reset by a cross-field rule with a warning.
            if keys::get(&p, &k) != keys::get(&q, &k) {
                assert!(
                    keys::get(&p, &k) == keys::get(&d, &k)
                        && warnings.iter().any(|w| w.contains(&k)),
                    "{h:?}: {k} is neither its value nor its default, or is not named: {warnings:?}"
                );
                named.push(k);
            }
        } else {
            if keys::spec(&k).is_some() {
                assert_eq!(
                    keys::get(&p, &k),
                    keys::get(&d, &k),
                    "{h:?}: bad {k} does not keep its default"
                );
            }
            assert!(
                warnings.iter().any(|w| w.contains(&k)),
                "{h:?}: bad key {k:?} not named in {warnings:?}"
            );
            named.push(k);
        }
    }
    (p, warnings, named)
}

#[test]
fn a_thousand_malformed_permalinks() {
    let mut long = 0;
    for i in 0..1000 {
        let h = hash(i);
        long += usize::from(h.len() >= 100_000);
        let r = std::panic::catch_unwind(|| check_hash(&h));
        let head: String = h.chars().take(300).collect();
        assert!(r.is_ok(), "permalink {i} failed: {head:?}");
    }
    assert!(long > 50, "{long} hashes of 100 kB");
}

/// 25 of the hashes (printable ASCII, as a URL carries them), with the permalink the page
/// must settle on and the keys its warnings must name.
fn e2e_cases() -> serde_json::Value {
    let printable: Vec<String> = (0..1000)
        .map(hash)
        .filter(|h| h.bytes().all(|b| (0x21..0x7f).contains(&b)))
        .collect();
    // 24 short ones and one of 100 kB (the page cuts it at MAX_HASH_LEN).
    let short = printable.iter().filter(|h| h.len() <= 10_000).step_by(7);
    let long = printable.iter().filter(|h| h.len() > 10_000);
    let cases: Vec<serde_json::Value> = short
        .take(24)
        .chain(long.take(1))
        .map(|h| {
            let (p, _, named) = check_hash(h);
            serde_json::json!({
                "hash": h,
                "permalink": to_permalink(&p),
                "warned_keys": named,
            })
        })
        .collect();
    assert_eq!(cases.len(), 25);
    serde_json::json!({
        "about": "Malformed permalinks from tests/app_inputs.rs: opening the page at #hash must give warnings naming each of warned_keys, settle on #permalink, and raise no console error.",
        "cases": cases,
    })
}

#[test]
fn e2e_fuzz_hashes_are_up_to_date() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/e2e/fuzz-hashes.json");
    let want = serde_json::to_string_pretty(&e2e_cases()).unwrap() + "\n";
    if std::env::var_os("KITELOOP_UPDATE_E2E").is_some() {
        std::fs::write(path, &want).unwrap();
    }
    let have = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        have == want,
        "e2e/fuzz-hashes.json is stale: KITELOOP_UPDATE_E2E=1 cargo test --test ui app_inputs"
    );
}

#[test]
fn imports_give_one_clear_error_each() {
    let deep_arrays = format!("{}{}", "[".repeat(10_000), "]".repeat(10_000));
    let deep_objects = format!("{}1{}", "{\"kite\":".repeat(10_000), "}".repeat(10_000));
    let mut big = serde_json::to_value(Params::default()).unwrap();
    big["padding"] = serde_json::Value::from("a".repeat(MAX_IMPORT_BYTES));
    let big = big.to_string();
    for (what, text, expect) in [
        ("malformed", "{\"kite\": {\"mass_kg\": 2", "invalid JSON"),
        ("not JSON", "kite.mass_kg=3", "invalid JSON"),
        ("empty", "", "invalid JSON"),
        (
            "10 000 nested arrays",
            deep_arrays.as_str(),
            "recursion limit",
        ),
        (
            "10 000 nested objects",
            deep_objects.as_str(),
            "recursion limit",
        ),
        ("oversized", big.as_str(), "at most 1 MB"),
        ("an array", "[{\"model\": \"seed\"}]", "JSON object"),
        ("a number", "42", "JSON object"),
        ("a string", "\"seed\"", "JSON object"),
        ("null", "null", "JSON object"),
        (
            "a wrongly typed value",
            "{\"kite\": {\"mass_kg\": \"heavy\"}}",
            "kite.mass_kg",
        ),
        ("a wrongly typed group", "{\"kite\": [1, 2]}", "kite"),
        (
            "a huge number",
            "{\"kite\": {\"mass_kg\": 1e999}}",
            "invalid JSON",
        ),
    ] {
        let e = import_config(text).expect_err(what);
        assert_eq!(e.len(), 1, "{what}: {e:?}");
        assert!(e[0].contains(expect), "{what}: {e:?}");
        assert!(e[0].len() < 400, "{what}: a short message: {}", e[0]);
    }
    // Just under the cap and valid: accepted.
    let mut fits = config_json(&Params::default());
    let pad = " ".repeat(MAX_IMPORT_BYTES - fits.len());
    fits.push_str(&pad);
    assert_eq!(import_config(&fits).unwrap(), Params::default());
}
