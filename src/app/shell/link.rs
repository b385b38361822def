//! Opening a link: the one reading of a permalink, when the app starts and when the address
//! bar changes. The lesson and the tab come out first, then each tab takes its own entries
//! (a sweep), and the parameters are read from the rest.

use super::learn;
use super::registry::Registry;
use crate::app::formats::classroom::Classroom;
use crate::app::formats::permalink::{self, parse_permalink};
use crate::app::i18n::classroom::Cr;
use crate::app::i18n::learn::L;
use crate::sim::Params;

/// What a link asks for.
pub struct Opened {
    /// Its parameters (defaults for bad entries).
    pub params: Params,
    /// One warning per bad entry, naming it.
    pub warnings: Vec<String>,
    /// The lesson step it opens (0-based).
    pub lesson: Option<usize>,
    /// The tab to show.
    pub tab: &'static str,
    /// The tab whose entries the link holds (its job starts: [`crate::app::Tab::link_opened`]).
    pub named: Option<&'static str>,
    /// The teacher's settings it holds (its parameters already hold their start).
    pub class: Classroom,
}

/// Read `hash` (`#` optional); the tabs take their entries out of it.
pub fn read(tabs: &mut Registry, hash: &str) -> Opened {
    let (hash, class, bad) = Classroom::split(hash, &tabs.keys());
    let (lesson, mut rest, lesson_warning) = permalink::split_lesson(&hash, learn::STEP_COUNT);
    if class.challenge.is_some_and(|c| c.by_hand()) && !rest.contains("steering=") {
        // A challenge flown by hand starts with the hand on the kite.
        rest.push_str("&steering=manual");
    }
    let (view, mut rest, view_warning) = permalink::split_view(&rest, &tabs.view_names());
    let view = view.and_then(|name| tabs.find(name));
    let mut named = None;
    let mut tab_warnings = Vec::new();
    for t in tabs.iter_mut() {
        let (w, mine) = t.take_link(&mut rest);
        tab_warnings.extend(w);
        if mine && named.is_none() {
            named = Some(t.key());
        }
    }
    let (mut params, mut warnings) = parse_permalink(&rest);
    for (key, v) in class.start() {
        // The start of a challenge or a group: values the core's ranges allow.
        let _ = crate::sim::keys::set(&mut params, key, v);
    }
    warnings.extend(bad.iter().map(|b| {
        Cr::BadEntry.fill(&[
            ("key", &b.key),
            ("value", &b.value),
            ("allowed", &b.allowed),
        ])
    }));
    tabs.allow(class.tabs.as_deref());
    warnings.extend(view_warning);
    warnings.extend(
        lesson_warning.map(|v| L::BadLesson.fill(&[("value", &v), ("max", &learn::STEP_COUNT)])),
    );
    warnings.extend(tab_warnings);
    Opened {
        params,
        warnings,
        lesson,
        tab: view
            .or(named)
            .filter(|k| tabs.allows(k))
            .unwrap_or(tabs.home()),
        named,
        class,
    }
}

/// The link's entry of an open lesson step (0-based), empty if none.
pub fn lesson_entry(step: Option<usize>) -> String {
    step.map_or(String::new(), |s| {
        format!("{}={}", permalink::LESSON_KEY, s + 1)
    })
}

/// Parts of a link (each some `key=value` entries) joined with `&`, the empty ones left out.
pub fn join(parts: &[String]) -> String {
    let parts: Vec<&str> = parts
        .iter()
        .map(|p| p.trim_matches('&'))
        .filter(|p| !p.is_empty())
        .collect();
    parts.join("&")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn view_reproduce_and_its_older_name_study_open_the_reproduce_tab() {
        let mut tabs = Registry::new(crate::app::tabs::all());
        for hash in ["#view=reproduce", "view=study"] {
            let o = read(&mut tabs, hash);
            assert_eq!(o.tab, "reproduce", "{hash}");
            assert!(o.warnings.is_empty(), "{hash}: {:?}", o.warnings);
        }
        let o = read(&mut tabs, "#view=reproduced");
        assert_eq!(o.tab, "flight");
        assert_eq!(o.warnings.len(), 1, "{:?}", o.warnings);
    }
}
