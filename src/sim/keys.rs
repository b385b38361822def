//! One namespace of dotted keys (`path.direction`, `wind.speed_ref_m_s`, …) for JSON files,
//! the CLI's `--set` and the app's permalink, with validation that names the key, the value
//! and the allowed range.

use super::params::Params;
use serde_json::Value;
use std::fmt;

mod specs;
pub use specs::{
    spec, specs, Kind, ParamSpec, MAX_DT_S, MAX_RUN_STEPS, MAX_TURBULENCE_INTENSITY, MIN_DT_S,
    SLIDER_TURBULENCE_INTENSITY, WINCH_PREFIX,
};

/// A rejected parameter: key, offending value, and what is allowed.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub key: String,
    pub value: String,
    pub message: String,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {}: {}", self.key, self.value, self.message)
    }
}

/// One or more rejected parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamErrors(pub Vec<ParamError>);

impl fmt::Display for ParamErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}
impl std::error::Error for ParamErrors {}
impl From<ParamError> for ParamErrors {
    fn from(e: ParamError) -> Self {
        ParamErrors(vec![e])
    }
}

/// The JSON pointer of a dotted key in a serialised [`Params`] (`path.width_deg` →
/// `/path/width_deg`): the one mapping between the two namespaces.
pub fn pointer(key: &str) -> String {
    format!("/{}", key.replace('.', "/"))
}

/// The value of `key` in `tree`, a serialised [`Params`] (see [`Snapshot`]).
pub fn lookup<'a>(tree: &'a Value, key: &str) -> Option<&'a Value> {
    tree.pointer(&pointer(key))
}

/// A [`Params`] as its dotted keys read it, serialised once: a view that reads many keys
/// every frame (the controls panel) keeps one and renews it only when the parameters change,
/// instead of serialising them again for every key.
#[derive(Clone, Debug)]
pub struct Snapshot {
    params: Params,
    tree: Value,
}

impl Snapshot {
    /// The snapshot of `p`.
    pub fn of(p: &Params) -> Self {
        Self {
            params: p.clone(),
            tree: serde_json::to_value(p).expect("parameters serialise"),
        }
    }

    /// Follow `p`: serialise it again only if it differs from the snapshot's.
    pub fn follow(&mut self, p: &Params) {
        if &self.params != p {
            *self = Self::of(p);
        }
    }

    /// The value of `key` (None for an unknown key).
    pub fn get(&self, key: &str) -> Option<&Value> {
        lookup(&self.tree, key)
    }

    /// The value of a real-valued `key`.
    pub fn real(&self, key: &str) -> Option<f64> {
        self.get(key).and_then(Value::as_f64)
    }
}

/// The nearest valid key to an unknown one: among the keys it begins (`wind.speed` →
/// `wind.speed_ref_m_s`, not the closer-spelled `wind.seed`) if there are any, else among all.
pub fn suggest(key: &str) -> &'static str {
    let prefixed = specs().iter().any(|s| s.key.starts_with(key));
    specs()
        .iter()
        .filter(|s| !prefixed || s.key.starts_with(key))
        .max_by(|a, b| {
            strsim::jaro_winkler(key, a.key).total_cmp(&strsim::jaro_winkler(key, b.key))
        })
        .map(|s| s.key)
        .unwrap_or("model")
}

fn unknown(key: &str, value: &str) -> ParamError {
    ParamError {
        key: key.into(),
        value: value.into(),
        message: format!("unknown key; did you mean `{}`?", suggest(key)),
    }
}

/// Read a key's current value as JSON.
pub fn get(p: &Params, key: &str) -> Option<Value> {
    spec(key)?;
    serde_json::to_value(p)
        .ok()?
        .pointer(&pointer(key))
        .cloned()
}

/// Read a key's value as the text used by `--set` and the permalink.
pub fn get_text(p: &Params, key: &str) -> Option<String> {
    get(p, key).map(|v| match v {
        Value::String(s) => s,
        other => other.to_string(),
    })
}

/// Parse the text of a value for `key` (as given to `--set` or in a permalink).
pub fn parse_text(key: &str, text: &str) -> Result<Value, ParamError> {
    let s = spec(key).ok_or_else(|| unknown(key, text))?;
    let bad = |msg: String| ParamError {
        key: key.into(),
        value: text.into(),
        message: msg,
    };
    let t = text.trim();
    match s.kind {
        Kind::Real { .. } => {
            let x: f64 = t.parse().map_err(|_| {
                bad(format!(
                    "not a number; allowed {} {}",
                    s.kind.describe(),
                    s.unit
                ))
            })?;
            if !x.is_finite() {
                return Err(bad(format!(
                    "must be finite; allowed {} {}",
                    s.kind.describe(),
                    s.unit
                )));
            }
            Ok(Value::from(x))
        }
        Kind::Int { .. } => t.parse::<u32>().map(Value::from).map_err(|_| {
            bad(format!(
                "not an unsigned integer; allowed {}",
                s.kind.describe()
            ))
        }),
        Kind::Bool => match t {
            "true" | "1" => Ok(Value::Bool(true)),
            "false" | "0" => Ok(Value::Bool(false)),
            _ => Err(bad(format!("allowed {}", s.kind.describe()))),
        },
        Kind::Choice(c) => c
            .iter()
            .find(|&&w| w == t)
            .map(|w| Value::from(*w))
            .ok_or_else(|| bad(format!("allowed {}", s.kind.describe()))),
    }
}

/// Check a JSON value against the key's kind and range (not cross-field rules).
pub fn check_value(key: &str, v: &Value) -> Result<(), ParamError> {
    let s = spec(key).ok_or_else(|| unknown(key, &v.to_string()))?;
    let bad = |msg: String| ParamError {
        key: key.into(),
        value: v.to_string(),
        message: msg,
    };
    let range = || {
        format!("allowed {} {}", s.kind.describe(), s.unit)
            .trim_end()
            .to_string()
    };
    match s.kind {
        Kind::Real {
            lo,
            hi,
            lo_open,
            hi_open,
        } => {
            let x = v
                .as_f64()
                .ok_or_else(|| bad(format!("not a number; {}", range())))?;
            let ok = x.is_finite()
                && (if lo_open { x > lo } else { x >= lo })
                && (if hi_open { x < hi } else { x <= hi });
            if !ok {
                return Err(bad(format!("out of range; {}", range())));
            }
        }
        Kind::Int { lo, hi } => {
            let x = v
                .as_u64()
                .ok_or_else(|| bad(format!("not an unsigned integer; {}", range())))?;
            if x < lo as u64 || x > hi as u64 {
                return Err(bad(format!("out of range; {}", range())));
            }
        }
        Kind::Bool => {
            if !v.is_boolean() {
                return Err(bad(range()));
            }
        }
        Kind::Choice(c) => {
            if !v.as_str().is_some_and(|x| c.contains(&x)) {
                return Err(bad(range()));
            }
        }
    }
    Ok(())
}

/// Set one key from a JSON value (kind and range checked; cross-field rules are checked by
/// [`validate`]). On error `p` is unchanged.
pub fn set(p: &mut Params, key: &str, v: Value) -> Result<(), ParamError> {
    check_value(key, &v)?;
    let mut tree = serde_json::to_value(&*p).expect("params serialise");
    *tree
        .pointer_mut(&pointer(key))
        .expect("every spec key exists") = v.clone();
    *p = serde_json::from_value(tree).map_err(|e| ParamError {
        key: key.into(),
        value: v.to_string(),
        message: e.to_string(),
    })?;
    Ok(())
}

/// Set one key from its text form (`--set KEY=VALUE`, permalink).
pub fn set_text(p: &mut Params, key: &str, text: &str) -> Result<(), ParamError> {
    let v = parse_text(key, text)?;
    set(p, key, v)
}

/// Apply a JSON config (nested objects and/or dotted keys) onto `p`. Every bad entry is
/// reported; good entries are applied.
pub fn apply_json(p: &mut Params, json: &Value) -> Result<(), ParamErrors> {
    let mut flat = Vec::new();
    flatten("", json, &mut flat);
    let mut errs = Vec::new();
    for (k, v) in flat {
        if let Err(e) = set(p, &k, v) {
            errs.push(e);
        }
    }
    if errs.is_empty() {
        Ok(())
    } else {
        Err(ParamErrors(errs))
    }
}

fn flatten(prefix: &str, v: &Value, out: &mut Vec<(String, Value)>) {
    match v {
        Value::Object(m) if spec(prefix).is_none() => {
            for (k, x) in m {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, x, out);
            }
        }
        _ => out.push((prefix.to_string(), v.clone())),
    }
}

/// Parse a config file's text.
pub fn params_from_json_str(text: &str) -> Result<Params, ParamErrors> {
    let file_error = |value: String, message: String| ParamError {
        key: "(file)".into(),
        value,
        message,
    };
    // serde_json stops at 128 levels of nesting with an error (no stack overflow).
    let v: Value = serde_json::from_str(text)
        .map_err(|e| file_error(String::new(), format!("invalid JSON: {e}")))?;
    if !v.is_object() {
        let kind = match v {
            Value::Null => "null",
            Value::Bool(_) => "a boolean",
            Value::Number(_) => "a number",
            Value::String(_) => "a string",
            Value::Array(_) => "an array",
            Value::Object(_) => unreachable!(),
        };
        return Err(file_error(
            kind.into(),
            "a config is a JSON object of keys (e.g. {\"path\": {\"direction\": \"up\"}})".into(),
        )
        .into());
    }
    let mut p = Params::default();
    apply_json(&mut p, &v)?;
    validate(&p)?;
    Ok(p)
}

/// Every key whose value differs from the default, as (key, text) pairs in spec order.
pub fn non_default(p: &Params) -> Vec<(&'static str, String)> {
    differing(p, &Params::default())
}

/// The keys whose value in `p` differs from `base`'s, with `p`'s value as text (what a link
/// that starts from `base` writes).
pub fn differing(p: &Params, d: &Params) -> Vec<(&'static str, String)> {
    let (tp, td) = (
        serde_json::to_value(p).expect("serialise"),
        serde_json::to_value(d).expect("serialise"),
    );
    specs()
        .iter()
        .filter_map(|s| {
            let (a, b) = (tp.pointer(&pointer(s.key))?, td.pointer(&pointer(s.key))?);
            (a != b).then(|| {
                (
                    s.key,
                    match a {
                        Value::String(x) => x.clone(),
                        o => o.to_string(),
                    },
                )
            })
        })
        .collect()
}

/// `x` with at most 6 decimals and no trailing zeros (1000, not 1000.0000000000001).
fn short(x: f64) -> String {
    let s = format!("{x:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Validate every key's range and the cross-field rules.
pub fn validate(p: &Params) -> Result<(), ParamErrors> {
    let tree = serde_json::to_value(p).expect("params serialise");
    let mut errs: Vec<ParamError> = specs()
        .iter()
        .filter_map(|s| {
            let v = tree
                .pointer(&pointer(s.key))
                .cloned()
                .unwrap_or(Value::Null);
            check_value(s.key, &v).err()
        })
        .collect();
    let e = |key: &str, value: f64, message: String| ParamError {
        key: key.into(),
        value: value.to_string(),
        message,
    };
    if p.sim.discard_s >= p.sim.duration_s {
        errs.push(e(
            "sim.discard_s",
            p.sim.discard_s,
            format!("must be less than sim.duration_s = {}", p.sim.duration_s),
        ));
    }
    // The step budget, once both fields are in range on their own (else they are named above).
    let steps = p.sim.duration_s / p.sim.dt_s;
    let timing_ok = !errs
        .iter()
        .any(|x| x.key == "sim.dt_s" || x.key == "sim.duration_s");
    if timing_ok && steps > MAX_RUN_STEPS {
        errs.push(e(
            "sim.duration_s",
            p.sim.duration_s,
            format!(
                "with sim.dt_s = {} the run takes {steps:.3e} steps; allowed at most {MAX_RUN_STEPS:e} steps (sim.duration_s / sim.dt_s), i.e. sim.duration_s ≤ {} s at this sim.dt_s",
                p.sim.dt_s,
                short(MAX_RUN_STEPS * p.sim.dt_s)
            ),
        ));
    }
    // The gust must start within the run (a negative time is no gust).
    let gust_ok = !errs
        .iter()
        .any(|x| x.key == "wind.gust_time_s" || x.key == "sim.duration_s");
    if gust_ok && p.wind.gust_time_s >= p.sim.duration_s {
        errs.push(e(
            "wind.gust_time_s",
            p.wind.gust_time_s,
            format!(
                "the gust starts after the run; allowed [0, {}) s (before sim.duration_s = {}), or negative for no gust",
                short(p.sim.duration_s),
                short(p.sim.duration_s)
            ),
        ));
    }
    let top = p.path.centre_colatitude_deg - p.path.height_deg / 2.0 * 0.353_553 / 0.3534;
    let bottom = p.path.centre_colatitude_deg + p.path.height_deg / 2.0 * 0.353_553 / 0.3534;
    if bottom >= 90.0 || top <= 0.0 {
        errs.push(e(
            "path.height_deg",
            p.path.height_deg,
            format!(
                "the figure spans colatitude {top:.1}°–{bottom:.1}°; it must stay inside (0°, 90°) around path.centre_colatitude_deg = {}",
                p.path.centre_colatitude_deg
            ),
        ));
    }
    if errs.is_empty() {
        Ok(())
    } else {
        Err(ParamErrors(errs))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn a_snapshot_reads_every_key_as_get_does_and_follows_a_change() {
        let mut p = Params::default();
        let mut s = Snapshot::of(&p);
        for spec in specs() {
            assert_eq!(s.get(spec.key), get(&p, spec.key).as_ref(), "{}", spec.key);
        }
        assert_eq!(s.real("path.width_deg"), Some(p.path.width_deg));
        p.path.width_deg += 7.0;
        s.follow(&p);
        assert_eq!(s.real("path.width_deg"), Some(p.path.width_deg));
        assert_eq!(s.get("no.such_key"), None);
    }

    #[test]
    fn every_spec_key_exists_and_defaults_validate() {
        let p = Params::default();
        for s in specs() {
            assert!(get(&p, s.key).is_some(), "{}", s.key);
        }
        validate(&p).unwrap();
        assert!(non_default(&p).is_empty());
    }

    #[test]
    fn winch_parameters_are_checked_with_key_value_and_range() {
        let mut p = Params::default();
        set_text(&mut p, "winch.kite_mass_kg", "500").unwrap();
        assert_eq!(p.winch.kite_mass_kg, 500.0);
        p.winch.kite_mass_kg = 0.0;
        p.winch.roughness_m = f64::NAN;
        let text = validate(&p).unwrap_err().to_string();
        assert_eq!(
            text,
            "winch.kite_mass_kg = 0.0: out of range; allowed (0, 100000] kg\n\
             winch.roughness_m = null: not a number; allowed (0, 10] m"
        );
    }

    #[test]
    fn set_text_round_trip() {
        let mut p = Params::default();
        set_text(&mut p, "path.direction", "up").unwrap();
        set_text(&mut p, "wind.speed_ref_m_s", "9").unwrap();
        set_text(&mut p, "path.points", "250").unwrap();
        set_text(&mut p, "cable.radial_drag", "false").unwrap();
        assert_eq!(p.path.direction, super::super::params::Direction::Up);
        assert_eq!(p.wind.speed_ref_m_s, 9.0);
        assert_eq!(p.path.points, 250);
        assert!(!p.cable.radial_drag);
        let nd = non_default(&p);
        assert_eq!(nd.len(), 4);
        assert!(nd.contains(&("path.direction", "up".into())));
    }
}
