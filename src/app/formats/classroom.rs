//! A teacher's settings in a link, beside the parameters: which tabs show
//! (`tabs=flight,towing`), the sound kept off (`audio=muted`), settings a class may not
//! change (`lock=wind,model`), a group's own reproducible start (`group=3`), a challenge
//! (`challenge=lowest-wind`) and its answer kept hidden until the class has tried
//! (`answer=hidden`). docs/TEACHING.md lists them with a ready link for each challenge.
//!
//! They stay in every link the app writes, so a reload or a copied link keeps them.

use super::permalink::percent_decode;
use crate::sim::challenge::ChallengeId;
use crate::sim::{keys, Params};
use serde_json::Value;

/// The link's keys read here (not parameters).
pub const CLASS_KEYS: [&str; 6] = ["tabs", "audio", "lock", "group", "challenge", "answer"];

/// The teacher's settings of a link (all off by default).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Classroom {
    /// The only tabs shown (their keys, as written), None: every tab.
    pub tabs: Option<Vec<String>>,
    /// The sound stays off.
    pub muted: bool,
    /// Locked settings: a group of keys (`wind`, `ship`, `model`, …: a key's first part) or
    /// one dotted key.
    pub locks: Vec<String>,
    /// The group's number: its own start (see [`ChallengeId::start`]).
    pub group: Option<u32>,
    pub challenge: Option<ChallengeId>,
    /// The challenge's answer stays hidden until the class has tried.
    pub answer_hidden: bool,
}

/// A bad entry of the link: its key, its value as written, and what is allowed (the app
/// words the warning).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BadEntry {
    pub key: &'static str,
    pub value: String,
    pub allowed: String,
}

/// Every lock name a link may give: each key's group, then each key.
pub fn lock_names() -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for s in keys::specs() {
        let group = s.key.split('.').next().unwrap_or(s.key).to_string();
        if !out.contains(&group) {
            out.push(group);
        }
    }
    out.extend(keys::specs().iter().map(|s| s.key.to_string()));
    out
}

impl Classroom {
    /// Take the teacher's entries out of `hash` (`#` optional): the rest, the settings, and
    /// one [`BadEntry`] per entry not understood (its setting then stays off). `tab_keys`
    /// are the tabs a `tabs=` may name.
    pub fn split(hash: &str, tab_keys: &[&str]) -> (String, Classroom, Vec<BadEntry>) {
        let text = hash.trim();
        let text = text.strip_prefix('#').unwrap_or(text);
        let (mut c, mut bad, mut rest) = (Classroom::default(), Vec::new(), Vec::new());
        for pair in text.split('&').filter(|p| !p.trim().is_empty()) {
            let Some((k, v)) = pair.trim().split_once('=') else {
                rest.push(pair);
                continue;
            };
            let Some(key) = CLASS_KEYS.iter().copied().find(|c| *c == k.trim()) else {
                rest.push(pair);
                continue;
            };
            let v = percent_decode(v.trim());
            if let Err(allowed) = c.read(key, &v, tab_keys) {
                bad.push(BadEntry {
                    key,
                    value: v,
                    allowed,
                });
            }
        }
        (format!("#{}", rest.join("&")), c, bad)
    }

    /// Read one entry, or say what is allowed.
    fn read(&mut self, key: &str, v: &str, tab_keys: &[&str]) -> Result<(), String> {
        let list = || v.split(',').map(str::trim).filter(|s| !s.is_empty());
        match key {
            "tabs" => {
                let names: Vec<String> = list().map(String::from).collect();
                if names.is_empty() || names.iter().any(|n| !tab_keys.contains(&n.as_str())) {
                    return Err(tab_keys.join(", "));
                }
                self.tabs = Some(names);
            }
            "audio" if v == "muted" => self.muted = true,
            "audio" => return Err("muted".into()),
            "lock" => {
                let names = lock_names();
                let locks: Vec<String> = list().map(String::from).collect();
                if locks.is_empty() || locks.iter().any(|l| !names.contains(l)) {
                    return Err(names[..names.len() - keys::specs().len()].join(", ")
                        + ", or a parameter's key");
                }
                self.locks = locks;
            }
            "group" => match v.parse::<u32>() {
                Ok(g) if (1..=99).contains(&g) => self.group = Some(g),
                _ => return Err("a whole number from 1 to 99".into()),
            },
            "challenge" => match ChallengeId::from_key(v) {
                Some(c) => self.challenge = Some(c),
                None => {
                    let all: Vec<&str> = ChallengeId::ALL.iter().map(|c| c.key()).collect();
                    return Err(all.join(", "));
                }
            },
            "answer" if v == "hidden" => self.answer_hidden = true,
            _ => return Err("hidden".into()),
        }
        Ok(())
    }

    /// True if a link names any of its settings.
    pub fn any(&self) -> bool {
        self != &Classroom::default()
    }

    /// Its entries as a link writes them (without `&` around), in [`CLASS_KEYS`]' order.
    pub fn link(&self) -> String {
        let mut out = Vec::new();
        if let Some(t) = &self.tabs {
            out.push(format!("tabs={}", t.join(",")));
        }
        if self.muted {
            out.push("audio=muted".into());
        }
        if !self.locks.is_empty() {
            out.push(format!("lock={}", self.locks.join(",")));
        }
        if let Some(g) = self.group {
            out.push(format!("group={g}"));
        }
        if let Some(c) = self.challenge {
            out.push(format!("challenge={}", c.key()));
        }
        if self.answer_hidden {
            out.push("answer=hidden".into());
        }
        out.join("&")
    }

    /// True if parameter `key` is locked (by its group, its own name, or the challenge).
    pub fn locked(&self, key: &str) -> bool {
        let group = key.split('.').next().unwrap_or(key);
        self.locks.iter().any(|l| l == key || l == group)
            || self.challenge.is_some_and(|c| c.locked().contains(&key))
    }

    /// `new` with every locked parameter kept as in `old`, and the keys so kept.
    pub fn keep_locked(&self, old: &Params, mut new: Params) -> (Params, Vec<&'static str>) {
        let mut kept = Vec::new();
        for s in keys::specs() {
            if !self.locked(s.key) {
                continue;
            }
            let (was, is) = (keys::get(old, s.key), keys::get(&new, s.key));
            if was != is {
                if let Some(v) = was {
                    if keys::set(&mut new, s.key, v).is_ok() {
                        kept.push(s.key);
                    }
                }
            }
        }
        (new, kept)
    }

    /// The parameter changes of its start: the challenge's and the group's.
    pub fn start(&self) -> Vec<(&'static str, Value)> {
        match self.challenge {
            Some(c) => c.start(self.group),
            None => crate::sim::challenge::group_start(self.group),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABS: [&str; 3] = ["flight", "compare", "towing"];

    #[test]
    fn a_teachers_link_is_read_and_written_back_the_same() {
        let hash = "#tabs=flight,towing&wind.speed_ref_m_s=9&audio=muted&lock=wind,model\
                    &group=3&challenge=forward-80&answer=hidden";
        let (rest, c, bad) = Classroom::split(hash, &TABS);
        assert!(bad.is_empty(), "{bad:?}");
        assert_eq!(rest, "#wind.speed_ref_m_s=9");
        assert_eq!(c.tabs, Some(vec!["flight".into(), "towing".into()]));
        assert!(c.muted && c.answer_hidden);
        assert_eq!(c.group, Some(3));
        assert_eq!(c.challenge, Some(ChallengeId::Forward80));
        assert_eq!(
            c.link(),
            "tabs=flight,towing&audio=muted&lock=wind,model&group=3&challenge=forward-80&answer=hidden"
        );
        let (_, again, _) = Classroom::split(&c.link(), &TABS);
        assert_eq!(again, c);
    }

    #[test]
    fn each_bad_entry_is_named_with_what_is_allowed_and_the_rest_stays() {
        let (rest, c, bad) = Classroom::split(
            "tabs=flight,nowhere&audio=loud&lock=wind,colour&group=0&challenge=fly&answer=no&path.width_deg=50",
            &TABS,
        );
        assert_eq!(rest, "#path.width_deg=50");
        assert!(!c.any(), "{c:?}");
        let keys: Vec<&str> = bad.iter().map(|b| b.key).collect();
        assert_eq!(keys, CLASS_KEYS.to_vec());
        assert!(bad[0].allowed.contains("towing"), "{:?}", bad[0]);
        assert!(bad[2].allowed.starts_with("model") || bad[2].allowed.contains("wind"));
        assert!(bad[4].allowed.contains("lowest-wind"));
    }

    #[test]
    fn locked_settings_keep_their_values_and_the_rest_changes() {
        let (_, c, _) = Classroom::split("lock=wind,path.width_deg", &TABS);
        assert!(c.locked("wind.speed_ref_m_s") && c.locked("wind.angle_deg"));
        assert!(c.locked("path.width_deg") && !c.locked("path.height_deg"));
        let old = Params::default();
        let mut new = old.clone();
        new.wind.speed_ref_m_s = 12.0;
        new.path.width_deg = 60.0;
        new.path.height_deg = 12.0;
        let (kept, names) = c.keep_locked(&old, new);
        assert_eq!(kept.wind.speed_ref_m_s, old.wind.speed_ref_m_s);
        assert_eq!(kept.path.width_deg, old.path.width_deg);
        assert_eq!(kept.path.height_deg, 12.0);
        assert_eq!(names.len(), 2, "{names:?}");
        assert!(names.contains(&"path.width_deg") && names.contains(&"wind.speed_ref_m_s"));
        // A challenge locks what it is about.
        let (_, c, _) = Classroom::split("challenge=forward-80", &TABS);
        assert!(c.locked("wind.angle_deg") && !c.locked("wind.speed_ref_m_s"));
    }
}
