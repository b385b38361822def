//! The kite-and-ship presets: one parameter file each in the key namespace
//! (`presets/*.json`, embedded), for `--preset NAME` on the command line and `preset=NAME`
//! in a link. `paper` is the defaults; the others are the paper's kite scaled by
//! [`super::similarity`] to a published kite area, with a published wind and ship
//! (docs/MODEL.md, "Presets", gives every number's source).

use crate::sim::keys::{self, ParamError};
use crate::sim::params::Params;
use serde::{Deserialize, Serialize};

/// A preset.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
pub enum Preset {
    /// The paper's defaults (Tables 1–3), bit for bit.
    #[default]
    #[serde(rename = "paper")]
    Paper,
    /// Dadd, Hudson & Shenoi (2011): a 300 m² kite in a 6.18 m/s wind.
    #[serde(rename = "dadd")]
    Dadd,
    /// The SkySails 160 m² kite on *Beluga SkySails* (2008), Beaufort 5.
    #[serde(rename = "beluga")]
    Beluga,
    /// The SkySails 160 m² kite on the coaster *Michael A* (2008), a stiff breeze.
    #[serde(rename = "michael-a")]
    MichaelA,
    /// The SkySails 320 m² kite (Erhard & Strauch 2013) on *Beluga SkySails*' hull.
    #[serde(rename = "skysails-320")]
    Skysails320,
}

impl Preset {
    /// Every preset, in display order.
    pub const ALL: [Preset; 5] = [
        Preset::Paper,
        Preset::Dadd,
        Preset::Beluga,
        Preset::MichaelA,
        Preset::Skysails320,
    ];

    /// The name used by `--preset` and `preset=` in a link.
    pub fn as_str(self) -> &'static str {
        match self {
            Preset::Paper => "paper",
            Preset::Dadd => "dadd",
            Preset::Beluga => "beluga",
            Preset::MichaelA => "michael-a",
            Preset::Skysails320 => "skysails-320",
        }
    }

    /// The preset named `name`; the error names the field `preset`, the value and the
    /// allowed names.
    pub fn parse(name: &str) -> Result<Self, ParamError> {
        let t = name.trim();
        Self::ALL
            .into_iter()
            .find(|p| p.as_str() == t)
            .ok_or_else(|| ParamError {
                key: "preset".into(),
                value: name.into(),
                message: format!(
                    "no such preset; allowed one of {}",
                    Self::ALL.map(Preset::as_str).join(", ")
                ),
            })
    }

    /// The preset's parameter file (JSON, dotted keys).
    pub fn json(self) -> &'static str {
        match self {
            Preset::Paper => include_str!("../../../presets/paper.json"),
            Preset::Dadd => include_str!("../../../presets/dadd.json"),
            Preset::Beluga => include_str!("../../../presets/beluga.json"),
            Preset::MichaelA => include_str!("../../../presets/michael-a.json"),
            Preset::Skysails320 => include_str!("../../../presets/skysails-320.json"),
        }
    }

    /// The preset's parameters: its file applied to the defaults (read once; the page asks
    /// every frame which preset is flown).
    pub fn params(self) -> Params {
        static READ: std::sync::OnceLock<Vec<Params>> = std::sync::OnceLock::new();
        let all = READ.get_or_init(|| {
            Preset::ALL
                .iter()
                .map(|p| {
                    keys::params_from_json_str(p.json())
                        .expect("every preset file validates (tested)")
                })
                .collect()
        });
        let i = Preset::ALL.iter().position(|p| *p == self).expect("in ALL");
        all[i].clone()
    }
}

impl Preset {
    /// The preset `p` differs from in fewest keys (the paper's on a tie): the kite and ship
    /// a set of parameters is a variation of.
    pub fn nearest(p: &Params) -> Preset {
        Preset::ALL
            .into_iter()
            .min_by_key(|pre| keys::differing(p, &pre.params()).len())
            .unwrap_or_default()
    }
}

/// The parameters of a link's `preset=NAME` (the page applies the link's other keys on
/// top, as `--set` on top of `--preset`).
pub fn parse_link_preset(value: &str) -> Result<Params, ParamError> {
    Preset::parse(value).map(Preset::params)
}

/// The keys the similarity law scales (every other kite, path and controller key is the
/// paper's in every preset).
pub const SCALED_KEYS: [&str; 16] = [
    "kite.area_m2",
    "kite.span_m",
    "kite.volume_m3",
    "kite.mass_kg",
    "kite.yaw_inertia_kg_m2",
    "cable.length_m",
    "cable.diameter_m",
    "cable.mass_kg",
    "controller.kp",
    "controller.ki",
    "controller.tr_s",
    "controller.roll_rate_limit_rad_s",
    "sim.dt_s",
    "sim.duration_s",
    "sim.discard_s",
    "ship.attach_height_m",
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::ship::similarity::{factor_of_area, scaled};
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn paper_is_the_defaults_and_names_round_trip() {
        assert_eq!(Preset::Paper.params(), Params::default());
        for p in Preset::ALL {
            assert_eq!(Preset::parse(p.as_str()).unwrap(), p);
        }
        let e = Preset::parse("beluga2").unwrap_err();
        assert_eq!((e.key.as_str(), e.value.as_str()), ("preset", "beluga2"));
        assert!(e
            .message
            .contains("allowed one of paper, dadd, beluga, michael-a, skysails-320"));
        assert!(parse_link_preset("nope").is_err());
    }

    /// Every kite, line, controller and run number of a preset is the similarity law's at
    /// λ = √(A/A₀), to the bit: no number fitted by hand.
    #[test]
    fn every_preset_kite_is_the_law_applied_to_the_paper() {
        for preset in Preset::ALL {
            let p = preset.params();
            let law = scaled(&Params::default(), factor_of_area(p.kite.area_m2));
            let (got, want) = (
                serde_json::to_value(&p).unwrap(),
                serde_json::to_value(&law).unwrap(),
            );
            for key in SCALED_KEYS {
                let (a, b) = (
                    keys::lookup(&got, key).unwrap().as_f64().unwrap(),
                    keys::lookup(&want, key).unwrap().as_f64().unwrap(),
                );
                assert!(
                    (a - b).abs() <= 1e-12 * b.abs(),
                    "{preset:?} {key}: {a} vs {b}"
                );
            }
            for group in ["kite", "path", "controller"] {
                let unscaled = |t: &serde_json::Value| {
                    let mut g = t[group].clone();
                    for key in SCALED_KEYS {
                        if let Some(k) = key.strip_prefix(&format!("{group}.")) {
                            g[k] = serde_json::Value::Null;
                        }
                    }
                    g
                };
                assert_eq!(unscaled(&got), unscaled(&want), "{preset:?} {group}");
            }
        }
    }
}
