//! Any two settings compared: a link's `a=` and `b=` (each `key:value` pairs, comma-
//! separated, on top of the link's parameters) make the Compare tab fly run A against run B
//! in lockstep instead of down-loops against up-loops. The verdict is the core's
//! ([`crate::sim::compare::verdict_of`], A in the place of down-loops), worded here with A
//! and B and what each changes, and naming the quantity it compares: the traction full
//! downwind, the forward pull on the ship when either run's wind is off it.
//!
//! `#view=compare&wind.angle_deg=60&a=path.offset_reference:apparent&b=path.offset_reference:apparent,path.offset_azimuth_deg:20`
//! compares the figure at the apparent wind with one 20° towards the bow.

use crate::app::i18n::params::param_name;
use crate::app::i18n::{fill, lang, num_in};
use crate::sim::compare::{Outcome, Quantity, Verdict};
use crate::sim::{keys, Direction, Params};

/// The link's keys of the two settings.
pub const A_KEY: &str = "a";
pub const B_KEY: &str = "b";

/// One side's changes: each a parameter's key and its value as the link writes it.
pub type Changes = Vec<(&'static str, String)>;

/// The two settings compared.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Pair {
    pub a: Changes,
    pub b: Changes,
}

/// A side's text (`key:value,key:value`) as changes, or why not (naming the entry).
fn parse_side(side: &str, text: &str) -> Result<Changes, String> {
    let mut out = Vec::new();
    let mut probe = Params::default();
    for item in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let Some((k, v)) = item.split_once(':') else {
            return Err(format!("{side}={text}: {item} is not key:value"));
        };
        let Some(spec) = keys::specs().iter().find(|s| s.key == k.trim()) else {
            return Err(format!("{side}={text}: {} is not a parameter", k.trim()));
        };
        keys::set_text(&mut probe, spec.key, v.trim())
            .map_err(|e| format!("{side}={text}: {e}"))?;
        out.push((spec.key, v.trim().to_string()));
    }
    Ok(out)
}

/// A side's value in words: the model's and the direction's names, else the value as the
/// link writes it with the parameter's unit.
fn value_words(key: &str, v: &str) -> String {
    use crate::app::i18n::common::Common;
    match key {
        "model" => Common::model_key(v).t().to_string(),
        "path.direction" => Common::direction_key(v).t().to_string(),
        _ => match keys::spec(key).map_or("", |s| s.unit) {
            "" | "-" => v.to_string(),
            unit => format!("{v} {unit}"),
        },
    }
}

/// A side's changes as the link writes them (`key:value,…`).
pub fn side_text(c: &Changes) -> String {
    c.iter()
        .map(|(k, v)| format!("{k}:{v}"))
        .collect::<Vec<_>>()
        .join(",")
}

impl Pair {
    /// The pair of a link's `a=` and `b=` texts (either may be empty: that run flies the
    /// link's parameters as they are), or a warning naming the bad entry.
    pub fn parse(a: &str, b: &str) -> Result<Self, String> {
        Ok(Self {
            a: parse_side(A_KEY, a)?,
            b: parse_side(B_KEY, b)?,
        })
    }

    /// Run A's and run B's parameters: `p` with each side's changes (a change the model
    /// rejects leaves that key as in `p`).
    pub fn runs(&self, p: &Params) -> [Params; 2] {
        let with = |changes: &Changes| {
            let mut q = p.clone();
            for (k, v) in changes {
                let mut r = q.clone();
                if keys::set_text(&mut r, k, v).is_ok() && keys::validate(&r).is_ok() {
                    q = r;
                }
            }
            q
        };
        [with(&self.a), with(&self.b)]
    }

    /// Its entries as a link writes them.
    pub fn link(&self) -> String {
        format!(
            "{A_KEY}={}&{B_KEY}={}",
            side_text(&self.a),
            side_text(&self.b)
        )
    }

    /// A side's words: "A" and what it changes, in plain names ("A: ship speed = 3").
    pub fn label(&self, i: usize) -> String {
        let (name, changes) = if i == 0 {
            ("A", &self.a)
        } else {
            ("B", &self.b)
        };
        if changes.is_empty() {
            return name.to_string();
        }
        let what: Vec<String> = changes
            .iter()
            .map(|(k, v)| format!("{} = {}", param_name(k), value_words(k, v)))
            .collect();
        format!("{name}: {}", what.join(", "))
    }

    /// What the verdict compares: the traction only if both runs fly full downwind.
    pub fn quantity(runs: &[Params; 2]) -> Quantity {
        if runs.iter().all(|p| p.wind.angle_deg == 0.0) {
            Quantity::Traction
        } else {
            Quantity::Forward
        }
    }
}

/// "Back to down against up": the two directions compared again.
pub fn back_control() -> crate::app::control::Control {
    crate::app::control::Control::button(
        format!("{}-pair-off", super::role::KEY),
        Ab::Back.t().into(),
        Ab::BackTip.t().into(),
        crate::app::tab::Action::press(super::role::KEY, "pair-off"),
    )
}

crate::catalogue! {
    /// Messages of the verdict of two settings.
    pub enum Ab {
        Traction => "traction", "traction";
        Forward => "forward pull", "traction vers l'avant";
        NoLoops => "Not a single loop averaged by both runs yet: keep flying.",
            "Pas encore une seule boucle moyennée par les deux vols\u{a0}: continuez à voler.";
        TooFew => "After {a} and {b} loops: too few to judge (two each are needed); {what}: A {ma} kN, B {mb} kN.",
            "Après {a} et {b} boucles\u{a0}: trop peu pour juger (il en faut deux chacun)\u{a0}; {what}\u{a0}: A {ma}\u{a0}kN, B {mb}\u{a0}kN.";
        Undecided => "After {n} loops each: A and B cannot be told apart yet in {what} ({ma} vs {mb} kN, a difference of {diff} % ± {se} %, within twice its uncertainty).",
            "Après {n} boucles chacun\u{a0}: impossible pour l'instant de départager A et B en {what} ({ma} contre {mb}\u{a0}kN, un écart de {diff}\u{a0}% ± {se}\u{a0}%, dans la limite de deux fois son incertitude).";
        Pulls => "After {n} loops each: {win} gives {pct} % ± {se} % more {what} than {lose} ({mw} vs {ml} kN).",
            "Après {n} boucles chacun\u{a0}: {win} donne {pct}\u{a0}% ± {se}\u{a0}% de {what} de plus que {lose} ({mw} contre {ml}\u{a0}kN).";
        Key => "{win} gives {pct} % more {what} than {lose}", "{win} donne {pct}\u{a0}% de {what} de plus que {lose}";
        KeyUndecided => "A and B cannot be told apart yet: keep flying", "A et B ne se départagent pas encore\u{a0}: continuez à voler";
        Back => "Back to down against up", "Revenir à descendantes contre montantes";
        BackTip => "Compare down-loops with up-loops again (the link's a= and b= go)", "Comparer à nouveau les boucles descendantes et montantes (les a= et b= du lien s'en vont)";
        Heading => "A against B", "A contre B";
    }
}

/// The verdict of A (in the down-loops' place) against B, in the page's language.
pub fn verdict_text(v: &Verdict) -> String {
    let l = lang();
    let n = |x: f64, k: usize| num_in(l, x, k);
    let kn = |newtons: f64| n(newtons / 1e3, 3);
    let what = if v.quantity == Quantity::Forward {
        Ab::Forward
    } else {
        Ab::Traction
    }
    .text_in(l);
    let (a, b) = (&v.down, &v.up);
    let k = v.decimals();
    match v.outcome {
        Outcome::NoLoops => Ab::NoLoops.text_in(l).into(),
        Outcome::TooFewLoops => fill(
            Ab::TooFew.text_in(l),
            &[
                ("a", &a.cycles),
                ("b", &b.cycles),
                ("what", &what),
                ("ma", &kn(a.mean_traction_n)),
                ("mb", &kn(b.mean_traction_n)),
            ],
        ),
        Outcome::Undecided => fill(
            Ab::Undecided.text_in(l),
            &[
                ("n", &v.loops),
                ("what", &what),
                ("ma", &kn(a.mean_traction_n)),
                ("mb", &kn(b.mean_traction_n)),
                ("diff", &n(v.difference_pct, k)),
                ("se", &n(v.standard_error_pct.unwrap_or(0.0), k)),
            ],
        ),
        Outcome::Pulls {
            winner,
            margin_pct,
            margin_se_pct,
            ..
        } => {
            let (win, lose, w, lo) = sides(winner, v);
            fill(
                Ab::Pulls.text_in(l),
                &[
                    ("n", &v.loops),
                    ("win", &win),
                    ("lose", &lose),
                    ("pct", &n(margin_pct, k)),
                    ("se", &n(margin_se_pct, k)),
                    ("what", &what),
                    ("mw", &kn(w)),
                    ("ml", &kn(lo)),
                ],
            )
        }
    }
}

/// The winner's and loser's names and means (A holds the down-loops' place).
fn sides(winner: Direction, v: &Verdict) -> (&'static str, &'static str, f64, f64) {
    let (a, b) = (v.down.mean_traction_n, v.up.mean_traction_n);
    match winner {
        Direction::Down => ("A", "B", a, b),
        Direction::Up => ("B", "A", b, a),
    }
}

/// The verdict's key message in a few words (None before it decides or doubts).
pub fn key_message(v: &Verdict) -> Option<String> {
    let l = lang();
    let what = if v.quantity == Quantity::Forward {
        Ab::Forward
    } else {
        Ab::Traction
    }
    .text_in(l);
    match v.outcome {
        Outcome::Pulls {
            winner, margin_pct, ..
        } => {
            let (win, lose, _, _) = sides(winner, v);
            Some(fill(
                Ab::Key.text_in(l),
                &[
                    ("win", &win),
                    ("lose", &lose),
                    ("pct", &num_in(l, margin_pct, v.decimals())),
                    ("what", &what),
                ],
            ))
        }
        Outcome::Undecided => Some(Ab::KeyUndecided.text_in(l).into()),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pair_is_read_from_its_link_and_written_back() {
        let p = Pair::parse("ship.speed_m_s:0", "ship.speed_m_s:3,model:houska-diehl").unwrap();
        assert_eq!(p.a, vec![("ship.speed_m_s", "0".to_string())]);
        assert_eq!(p.b.len(), 2);
        assert_eq!(
            p.link(),
            "a=ship.speed_m_s:0&b=ship.speed_m_s:3,model:houska-diehl"
        );
        let [a, b] = p.runs(&Params::default());
        assert_eq!((a.ship.speed_m_s, b.ship.speed_m_s), (0.0, 3.0));
        assert_eq!(b.model.as_str(), "houska-diehl");
        assert_eq!(Pair::quantity(&[a, b]), Quantity::Traction);
        assert!(p.label(0).ends_with(" = 0 m/s"), "{}", p.label(0));
        assert!(p.label(1).contains("Houska"), "{}", p.label(1));
    }

    #[test]
    fn a_bad_side_is_named() {
        let e = Pair::parse("wind.speed:3", "").unwrap_err();
        assert!(e.contains("a=") && e.contains("wind.speed"), "{e}");
        let e = Pair::parse("", "ship.speed_m_s:fast").unwrap_err();
        assert!(e.starts_with("b=") && e.contains("ship.speed_m_s"), "{e}");
        assert!(Pair::parse("ship.speed_m_s", "").is_err());
    }

    #[test]
    fn off_downwind_the_pair_compares_the_forward_pull() {
        let p = Pair::parse("", "wind.angle_deg:60").unwrap();
        assert_eq!(
            Pair::quantity(&p.runs(&Params::default())),
            Quantity::Forward
        );
    }
}
