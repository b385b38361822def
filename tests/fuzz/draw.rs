//! What the fuzzer sends: configuration `i` drawn from a generator seeded by `i` alone —
//! values inside and outside each key's range, at open bounds, garbage text, NaN and
//! infinities, wrong JSON types, unknown keys, cross-field conflicts — as `--set` text or a
//! JSON file, possibly mangled.

use kiteloop::sim::keys::{self, specs, Kind, ParamSpec};
use kiteloop::sim::Params;
use serde_json::{Map, Value};

/// splitmix64 (Steele, Lea & Flood 2014): a tiny, seedable, well-mixed generator.
pub(crate) struct Rng(u64);

impl Rng {
    pub(crate) fn new(seed: u64) -> Self {
        let mut r = Rng(seed ^ 0x6b69_7465_6c6f_6f70); // "kiteloop"
        r.next();
        r
    }
    pub(crate) fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in 0..n (n > 0).
    pub(crate) fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    /// Uniform in [0, 1).
    pub(crate) fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub(crate) fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    pub(crate) fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
}

/// One drawn entry: a key (known or not), its value as JSON and as `--set` text, and whether
/// the key's own kind and range accept it (cross-field rules aside).
#[derive(Clone, Debug)]
pub(crate) struct Entry {
    pub(crate) key: String,
    pub(crate) json: Value,
    pub(crate) text: String,
    pub(crate) valid: bool,
}

/// How a configuration reaches the parameters.
#[derive(Debug)]
pub(crate) enum Input {
    /// `--set KEY=VALUE` for each entry, in order.
    Sets(Vec<Entry>),
    /// A JSON config (entries nested by group or dotted), as text.
    Json(Vec<Entry>, String),
    /// A JSON config whose text was mangled afterwards: only the weak properties apply.
    Mangled(String),
}

pub(crate) fn inside(kind: Kind, x: f64) -> bool {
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
pub(crate) fn good_real(r: &mut Rng, s: &ParamSpec, default: f64) -> f64 {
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

pub(crate) fn next_up(x: f64) -> f64 {
    if x == 0.0 {
        f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        f64::from_bits(x.to_bits() - 1)
    }
}

pub(crate) fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

pub(crate) const GARBAGE: &[&str] = &[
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
pub(crate) fn bad_entry(r: &mut Rng, s: &ParamSpec) -> (Value, String) {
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

pub(crate) fn good_entry(r: &mut Rng, s: &ParamSpec, defaults: &Params) -> (Value, String) {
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
pub(crate) fn unknown_key(r: &mut Rng) -> String {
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
pub(crate) fn conflict(r: &mut Rng) -> Vec<(&'static str, f64)> {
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
pub(crate) fn draw(index: u64) -> Input {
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
pub(crate) fn to_json_text(r: &mut Rng, entries: &[Entry]) -> String {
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
pub(crate) fn mangle(r: &mut Rng, text: String) -> String {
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

pub(crate) fn describe(input: &Input) -> String {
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
