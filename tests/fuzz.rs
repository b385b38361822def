//! A seeded fuzzer of whole configurations. Each draws values for keys of the key table
//! (`src/sim/keys.rs`) — inside and outside their ranges, at open bounds, garbage text, NaN
//! and infinities, wrong JSON types, unknown keys, cross-field conflicts — and sends them
//! through the CLI's two ways in (`--set KEY=VALUE` text and a JSON config file, possibly
//! mangled), then, if accepted, flies a short run on a step budget. What must hold:
//!
//! - nothing panics, nothing hangs (every run is at most [`STEP_BUDGET`] steps);
//! - a value inside its key's range is accepted, one outside is rejected naming the key, and
//!   a rejected `--set` leaves the parameters unchanged;
//! - every validation error names one of the keys the configuration changed;
//! - every accepted run gives finite outputs at every step, or stops with a crash that has a
//!   reason.
//!
//! `cargo test --test fuzz` runs 5 000 configurations; `cargo test --release --test fuzz --
//! --ignored` runs 100 000. Configuration `i` depends only on `i`: a failure prints its index
//! and its whole input, and `FUZZ_ONLY=i` replays it alone.
#![cfg(not(target_arch = "wasm32"))]

use kiteloop::sim::keys::{self, specs, Kind, ParamSpec};
use kiteloop::sim::{Params, Simulation, StepOutput};
use serde_json::{Map, Value};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Most steps one accepted configuration is flown.
const STEP_BUDGET: u64 = 2000;

/// splitmix64 (Steele, Lea & Flood 2014): a tiny, seedable, well-mixed generator.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        let mut r = Rng(seed ^ 0x6b69_7465_6c6f_6f70); // "kiteloop"
        r.next();
        r
    }
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in 0..n (n > 0).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
}

/// One drawn entry: a key (known or not), its value as JSON and as `--set` text, and whether
/// the key's own kind and range accept it (cross-field rules aside).
#[derive(Clone, Debug)]
struct Entry {
    key: String,
    json: Value,
    text: String,
    valid: bool,
}

/// How a configuration reaches the parameters.
#[derive(Debug)]
enum Input {
    /// `--set KEY=VALUE` for each entry, in order.
    Sets(Vec<Entry>),
    /// A JSON config (entries nested by group or dotted), as text.
    Json(Vec<Entry>, String),
    /// A JSON config whose text was mangled afterwards: only the weak properties apply.
    Mangled(String),
}

fn inside(kind: Kind, x: f64) -> bool {
    match kind {
        Kind::Real {
            lo,
            hi,
            lo_open,
            hi_open,
        } => {
            x.is_finite()
                && (if lo_open { x > lo } else { x >= lo })
                && (if hi_open { x < hi } else { x <= hi })
        }
        _ => unreachable!(),
    }
}

/// A real inside `kind`'s range: near the default, uniform, or at a (closed) bound.
fn good_real(r: &mut Rng, s: &ParamSpec, default: f64) -> f64 {
    let Kind::Real {
        lo,
        hi,
        lo_open,
        hi_open,
    } = s.kind
    else {
        unreachable!()
    };
    let x = match r.below(10) {
        0..=4 => {
            if default == 0.0 {
                (r.unit() - 0.5) * 0.1 * (hi - lo)
            } else {
                default * (1.0 + (r.unit() - 0.5) * 0.6)
            }
        }
        5..=7 => lo + (hi - lo) * r.unit(),
        8 => {
            if lo_open {
                next_up(lo)
            } else {
                lo
            }
        }
        _ => {
            if hi_open {
                next_down(hi)
            } else {
                hi
            }
        }
    };
    if inside(s.kind, x) {
        x
    } else {
        default
    }
}

fn next_up(x: f64) -> f64 {
    if x == 0.0 {
        f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        f64::from_bits(x.to_bits() - 1)
    }
}

fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

const GARBAGE: &[&str] = &[
    "",
    " ",
    "banana",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "+infinity",
    "1e999",
    "-1e999",
    "0x10",
    "1,5",
    "1.2.3",
    "--1",
    "½",
    "١٢",
    "\u{0}",
    "true",
    "null",
    "[1]",
    "{}",
    "Down",
    "SEED",
    "%41",
    "9999999999999999999999",
];

/// A value that `s` rejects, as JSON and as text. `None` when this kind has no such draw
/// (then a garbage string is used).
fn bad_entry(r: &mut Rng, s: &ParamSpec) -> (Value, String) {
    match r.below(4) {
        // Garbage text (and the same string as a JSON string: every kind rejects it, as a
        // string is never a number or a bool, and no choice is spelled like these).
        0 => {
            let g = *r.pick(GARBAGE);
            let ok_as_text = keys::parse_text(s.key, g).is_ok();
            if ok_as_text {
                // e.g. "true" for a Bool, " " never: fall through to a wrong JSON type.
                return (Value::Null, "???".into());
            }
            (Value::String(g.into()), g.into())
        }
        // A wrong JSON type.
        1 => {
            let v = match (r.below(5), s.kind) {
                (0, _) => Value::Null,
                (1, _) => serde_json::json!([1, 2]),
                (2, _) => serde_json::json!({"value": 1}),
                (3, Kind::Bool | Kind::Choice(_)) => Value::from(1.5),
                (3, _) => Value::Bool(true),
                (_, Kind::Int { .. }) => Value::from(7.5),
                (_, _) => Value::String("7".into()),
            };
            let t = match &v {
                Value::String(_) => "seven".into(),
                o => o.to_string(),
            };
            // Text forms of some wrong types parse ("true" for a Bool key is fine): keep
            // the text unmistakably bad.
            let t = if keys::parse_text(s.key, &t).is_ok() {
                "???".into()
            } else {
                t
            };
            (v, t)
        }
        // Outside the range (or an excluded bound).
        _ => match s.kind {
            Kind::Real {
                lo,
                hi,
                lo_open,
                hi_open,
            } => {
                let x = match r.below(5) {
                    0 if lo_open => lo,
                    1 if hi_open => hi,
                    0 | 2 => next_down(lo) - (hi - lo) * r.unit() * r.unit() * 10.0,
                    1 | 3 => next_up(hi) + (hi - lo) * r.unit() * r.unit() * 10.0,
                    _ => *r.pick(&[f64::MAX, -f64::MAX, 1e300, -1e300]),
                };
                // The text form must parse back to the same number.
                (Value::from(x), format!("{x:e}"))
            }
            Kind::Int { lo, hi } => {
                let x: i64 = match r.below(4) {
                    0 if lo > 0 => lo as i64 - 1 - r.below(lo as usize) as i64,
                    0 | 1 => -1 - r.below(1000) as i64,
                    2 => hi as i64 + 1 + r.below(1_000_000) as i64,
                    _ => u32::MAX as i64 + 1,
                };
                (Value::from(x), x.to_string())
            }
            Kind::Bool => (Value::from("yes"), "yes".into()),
            Kind::Choice(c) => {
                let w = format!("{}x", r.pick(c));
                (Value::from(w.clone()), w)
            }
        },
    }
}

fn good_entry(r: &mut Rng, s: &ParamSpec, defaults: &Params) -> (Value, String) {
    let d = keys::get(defaults, s.key).expect("spec key");
    match s.kind {
        Kind::Real { .. } => {
            let x = good_real(r, s, d.as_f64().expect("real default"));
            // Text as `--set` users write it; both forms parse back to the same f64.
            let t = if r.chance(0.5) {
                x.to_string()
            } else {
                format!(" {x:e} ")
            };
            (Value::from(x), t)
        }
        Kind::Int { lo, hi } => {
            let dv = d.as_u64().expect("int default") as f64;
            let x = match r.below(4) {
                0 => lo as u64,
                1 => (dv * (0.5 + r.unit())).round().clamp(lo as f64, hi as f64) as u64,
                // Uniform but mostly small: a 100 000-point path is valid but slow to build.
                2 => lo as u64 + (r.unit().powi(4) * (hi - lo) as f64) as u64,
                _ => d.as_u64().unwrap(),
            };
            (Value::from(x), x.to_string())
        }
        Kind::Bool => {
            let b = r.chance(0.5);
            let t = match (b, r.chance(0.5)) {
                (true, true) => "true",
                (true, false) => "1",
                (false, true) => "false",
                (false, false) => "0",
            };
            (Value::Bool(b), t.into())
        }
        Kind::Choice(c) => {
            let w = *r.pick(c);
            (Value::from(w), w.into())
        }
    }
}

/// An unknown key: a typo of a real one (never a group name or another key).
fn unknown_key(r: &mut Rng) -> String {
    let base = r.pick(specs()).key;
    let k = match r.below(4) {
        0 => format!("{base}x"),
        1 => base.replace('_', ""),
        2 => format!("{}.colour", base.split('.').next().unwrap()),
        _ => base.to_uppercase(),
    };
    let groups = ["kite", "cable", "wind", "ship", "path", "controller", "sim"];
    // Not a known key, a group, or under a leaf key ("model.colour" is `model` = an object).
    let under_leaf = k
        .split_once('.')
        .is_some_and(|(g, _)| keys::spec(g).is_some());
    if keys::spec(&k).is_some() || groups.contains(&k.as_str()) || k == base || under_leaf {
        "bogus.key".into()
    } else {
        k
    }
}

/// A cross-field conflict that passes each key's own check.
fn conflict(r: &mut Rng) -> Vec<(&'static str, f64)> {
    match r.below(3) {
        0 => {
            let d = 1.0 + r.unit() * 1e3;
            vec![
                ("sim.duration_s", d),
                ("sim.discard_s", d + r.unit() * 10.0),
            ]
        }
        1 => vec![
            ("path.centre_colatitude_deg", 60.0 + r.unit() * 29.0),
            ("path.height_deg", 30.0 + r.unit() * 30.0),
        ],
        _ => vec![
            ("sim.dt_s", 1e-5 + r.unit() * 1e-4),
            ("sim.duration_s", 1e4 + r.unit() * 9e5),
        ],
    }
}

/// Draw configuration `index`.
fn draw(index: u64) -> Input {
    let mut r = Rng::new(index);
    let defaults = Params::default();
    let all = specs();
    // How many keys: mostly a few (these are flown), sometimes every key.
    let n = match r.below(10) {
        0..=5 => 1 + r.below(4),
        6..=8 => 5 + r.below(12),
        _ => all.len(),
    };
    let bad_p = if r.chance(0.45) { 0.0 } else { 0.3 };
    let mut order: Vec<usize> = (0..all.len()).collect();
    for i in (1..order.len()).rev() {
        order.swap(i, r.below(i + 1));
    }
    let mut entries: Vec<Entry> = order[..n]
        .iter()
        .map(|&i| {
            let s = &all[i];
            let valid = !r.chance(bad_p);
            let (json, text) = if valid {
                good_entry(&mut r, s, &defaults)
            } else {
                bad_entry(&mut r, s)
            };
            Entry {
                key: s.key.into(),
                json,
                text,
                valid,
            }
        })
        .collect();
    if bad_p > 0.0 && r.chance(0.3) {
        let (json, text) = (Value::from(1.0), "1".to_string());
        entries.push(Entry {
            key: unknown_key(&mut r),
            json,
            text,
            valid: false,
        });
    }
    if r.chance(0.15) {
        for (k, x) in conflict(&mut r) {
            entries.retain(|e| e.key != k);
            entries.push(Entry {
                key: k.into(),
                json: Value::from(x),
                text: x.to_string(),
                valid: true,
            });
        }
    }
    match r.below(10) {
        0..=4 => Input::Sets(entries),
        5..=8 => {
            let text = to_json_text(&mut r, &entries);
            Input::Json(entries, text)
        }
        _ => {
            let text = to_json_text(&mut r, &entries);
            Input::Mangled(mangle(&mut r, text))
        }
    }
}

/// The entries as a config file: each dotted at the top or nested in its group.
fn to_json_text(r: &mut Rng, entries: &[Entry]) -> String {
    let mut root = Map::new();
    for e in entries {
        match e.key.split_once('.') {
            Some((g, rest)) if r.chance(0.6) && !rest.contains('.') => {
                let group = root
                    .entry(g.to_string())
                    .or_insert_with(|| Value::Object(Map::new()));
                match group {
                    Value::Object(m) => {
                        m.insert(rest.to_string(), e.json.clone());
                    }
                    _ => {
                        root.insert(e.key.clone(), e.json.clone());
                    }
                }
            }
            _ => {
                root.insert(e.key.clone(), e.json.clone());
            }
        }
    }
    if r.chance(0.5) {
        serde_json::to_string_pretty(&Value::Object(root)).expect("serialises")
    } else {
        serde_json::to_string(&Value::Object(root)).expect("serialises")
    }
}

/// Mangle a JSON text: truncate it, splice in structural characters or huge numbers, wrap
/// it in deep nesting, or replace it by another JSON type.
fn mangle(r: &mut Rng, text: String) -> String {
    let cut = |r: &mut Rng, t: &str| {
        let mut i = r.below(t.len() + 1);
        while !t.is_char_boundary(i) {
            i -= 1;
        }
        i
    };
    match r.below(6) {
        0 => {
            let i = cut(r, &text);
            text[..i].to_string()
        }
        1 => {
            let i = cut(r, &text);
            let junk = *r.pick(&[
                "{", "}", "[", "]", ",", ":", "\"", "\\", "1e999", "-", "\u{fffd}",
            ]);
            format!("{}{junk}{}", &text[..i], &text[i..])
        }
        2 => {
            let d = 1 + r.below(20_000);
            format!("{}{}{}", "[".repeat(d), text, "]".repeat(d))
        }
        3 => r
            .pick(&[
                "[]", "42", "\"kite\"", "null", "true", "", "  ", "{}", "[{}]",
            ])
            .to_string(),
        4 => text.replacen(':', ": 1e999, \"x\":", 1),
        _ => text.replace('{', "{\"kite\": {\"mass_kg\": 2.5},"),
    }
}

fn describe(input: &Input) -> String {
    match input {
        Input::Sets(es) => es
            .iter()
            .map(|e| format!("--set {}={:?}", e.key, e.text))
            .collect::<Vec<_>>()
            .join(" "),
        Input::Json(_, t) | Input::Mangled(t) => {
            let mut s: String = t.chars().take(2000).collect();
            if s.len() < t.len() {
                s.push('…');
            }
            s
        }
    }
}

/// What one configuration did.
#[derive(Default)]
struct Tally {
    rejected: usize,
    flown: usize,
    crashed: usize,
    steps: u64,
}

/// Check configuration `input` (see the module doc); returns whether it was accepted,
/// flown and crashed.
fn check(input: &Input, tally: &mut Tally) {
    let changed: Vec<String> = match input {
        Input::Sets(es) | Input::Json(es, _) => es.iter().map(|e| e.key.clone()).collect(),
        Input::Mangled(_) => Vec::new(),
    };
    let result: Result<Params, keys::ParamErrors> = match input {
        Input::Sets(es) => {
            let mut p = Params::default();
            for e in es {
                let before = p.clone();
                match keys::set_text(&mut p, &e.key, &e.text) {
                    Ok(()) => assert!(e.valid, "accepted {}={:?}", e.key, e.text),
                    Err(err) => {
                        assert!(!e.valid, "rejected {}={:?}: {err}", e.key, e.text);
                        assert!(err.to_string().contains(&e.key), "{err}");
                        assert_eq!(p, before, "a rejected --set changed the parameters");
                    }
                }
            }
            if es.iter().any(|e| !e.valid) {
                return tally.rejected += 1;
            }
            keys::validate(&p).map(|()| p)
        }
        Input::Json(es, text) => {
            let r = keys::params_from_json_str(text);
            let bad: Vec<&str> = es
                .iter()
                .filter(|e| !e.valid)
                .map(|e| e.key.as_str())
                .collect();
            if !bad.is_empty() {
                let errs = r.expect_err("a config with bad entries is rejected");
                let mut named: Vec<&str> = errs.0.iter().map(|e| e.key.as_str()).collect();
                named.sort();
                let mut want = bad.clone();
                want.sort();
                assert_eq!(named, want, "each bad entry named once: {errs}");
                return tally.rejected += 1;
            }
            r
        }
        Input::Mangled(text) => {
            let r = keys::params_from_json_str(text);
            if let Err(errs) = &r {
                assert!(!errs.0.is_empty());
                for e in &errs.0 {
                    // The key's last part, as the file spells it (escaped).
                    let last = e.key.rsplit('.').next().unwrap_or(&e.key);
                    let spelled = serde_json::to_string(last).expect("a string serialises");
                    let named = e.key == "(file)"
                        || keys::spec(&e.key).is_some()
                        || text.contains(spelled.trim_matches('"'));
                    assert!(named, "error names no key of the file: {e}");
                    assert!(e.to_string().contains(&e.key), "{e}");
                }
            }
            r
        }
    };
    let p = match result {
        Ok(p) => p,
        Err(errs) => {
            assert!(!errs.0.is_empty());
            for e in &errs.0 {
                let text = e.to_string();
                assert!(
                    text.contains(&e.key) && keys::spec(&e.key).is_some()
                        || e.key == "(file)"
                        || matches!(input, Input::Mangled(_)),
                    "{text}"
                );
                if !changed.is_empty() {
                    assert!(
                        changed.iter().any(|k| text.contains(k.as_str())),
                        "a cross-field error names none of the changed keys {changed:?}: {text}"
                    );
                }
            }
            return tally.rejected += 1;
        }
    };
    fly(p, tally);
}

fn finite_output(o: &StepOutput) -> bool {
    let scalars = [
        o.time_s,
        o.theta_rad,
        o.phi_rad,
        o.height_m,
        o.traction_n,
        o.apparent_wind_m_s,
        o.wind_at_kite_m_s,
        o.kite_speed_m_s,
        o.cl,
        o.cd,
        o.roll_rad,
        o.yaw_rate_rad_s,
        o.drift_angle_rad,
        o.tracking_error_m,
        o.heading_error_rad,
        o.roll_rate_rad_s,
    ];
    let vectors = [o.position, o.velocity, o.apparent_wind];
    scalars.iter().all(|x| x.is_finite())
        && vectors
            .iter()
            .chain(&o.forces.to_array())
            .all(|v| v.is_finite())
}

/// Fly accepted parameters for at most [`STEP_BUDGET`] steps.
fn fly(p: Params, tally: &mut Tally) {
    let mut sim = Simulation::new(p.clone()).expect("validated parameters build a simulation");
    tally.flown += 1;
    if let Some(c) = sim.crashed() {
        // An unusable start is reported as a crash at t = 0.
        assert!(c.time_s == 0.0 && c.at_start, "{c:?}");
        tally.crashed += 1;
        return;
    }
    assert!(
        finite_output(sim.output()),
        "initial output {:?}",
        sim.output()
    );
    for _ in 0..STEP_BUDGET {
        match sim.step() {
            Ok(o) => assert!(finite_output(o), "{o:?}"),
            Err(c) => {
                assert!(c.time_s.is_finite() && c.time_s > 0.0, "{c:?}");
                assert!(!c.at_start, "{c:?}");
                tally.crashed += 1;
                break;
            }
        }
    }
    tally.steps += sim.steps();
    let s = sim.summary();
    assert!(s.curve.iter().all(|x| x.is_finite()), "{:?}", s.curve);
    if let Some(st) = s.stats {
        let xs = [st.mean_n, st.max_n, st.min_n, st.amplitude_n, st.period_s];
        assert!(xs.iter().all(|x| x.is_finite()), "{st:?}");
    }
}

fn fuzz(range: std::ops::Range<u64>) {
    let only: Option<u64> = std::env::var("FUZZ_ONLY").ok().and_then(|s| s.parse().ok());
    let start = std::time::Instant::now();
    let mut tally = Tally::default();
    let mut touched = vec![false; specs().len()];
    for i in range.clone() {
        if only.is_some_and(|o| o != i) {
            continue;
        }
        let input = draw(i);
        if let Input::Sets(es) | Input::Json(es, _) = &input {
            for e in es {
                if let Some(j) = specs().iter().position(|s| s.key == e.key) {
                    touched[j] = true;
                }
            }
        }
        let outcome = catch_unwind(AssertUnwindSafe(|| check(&input, &mut tally)));
        if let Err(panic) = outcome {
            let msg = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            panic!(
                "configuration {i} (replay: FUZZ_ONLY={i}) failed: {msg}\ninput: {}",
                describe(&input)
            );
        }
    }
    eprintln!(
        "fuzz {range:?}: {} rejected, {} flown ({} crashed), {} steps, {:.1} s",
        tally.rejected,
        tally.flown,
        tally.crashed,
        tally.steps,
        start.elapsed().as_secs_f64()
    );
    if only.is_none() {
        let missed: Vec<_> = specs()
            .iter()
            .zip(&touched)
            .filter(|(_, t)| !**t)
            .map(|(s, _)| s.key)
            .collect();
        assert!(missed.is_empty(), "keys never drawn: {missed:?}");
        assert!(
            tally.flown * 5 > range.count(),
            "too few configurations flown"
        );
    }
}

#[test]
fn fuzz_5000_configurations() {
    fuzz(0..5000);
}

#[test]
#[ignore = "100 000 configurations: run in release (cargo test --release --test fuzz -- --ignored)"]
fn fuzz_100000_configurations() {
    fuzz(0..100_000);
}
