//! The registry of tabs (after egui_demo_lib's list of demos): the tabs in the top bar's
//! order and which one shows. The one place that knows which tab is showing; everything else
//! asks it for "the showing tab" or "the tab with this key".

use crate::app::tab::Tab;
use crate::sim::Params;

/// The tabs, in the top bar's order, and the index of the one showing.
pub struct Registry {
    tabs: Vec<Box<dyn Tab>>,
    current: usize,
    /// The tabs a teacher's link lets show (`tabs=`; None: all).
    allowed: Option<Vec<&'static str>>,
}

impl Registry {
    /// The registry of these tabs (at least one), showing the first.
    pub fn new(tabs: Vec<Box<dyn Tab>>) -> Self {
        assert!(!tabs.is_empty(), "a registry needs a tab");
        Self {
            tabs,
            current: 0,
            allowed: None,
        }
    }

    /// Let only the tabs with these keys show (None: all); shows the first of them if the
    /// one showing is not.
    pub fn allow(&mut self, keys: Option<&[String]>) {
        self.allowed = keys.map(|k| {
            self.tabs
                .iter()
                .map(|t| t.key())
                .filter(|key| k.iter().any(|n| n == key))
                .collect()
        });
        if !self.allows(self.current_key()) {
            self.current = self.position(self.home()).unwrap_or(0);
        }
    }

    /// True if the tab with this key may show.
    pub fn allows(&self, key: &str) -> bool {
        self.allowed.as_ref().is_none_or(|a| a.contains(&key))
    }

    /// The tabs that may show, in the top bar's order (the top bar's buttons and keys).
    pub fn shown(&self) -> impl Iterator<Item = &dyn Tab> {
        self.iter().filter(|t| self.allows(t.key()))
    }

    fn position(&self, key: &str) -> Option<usize> {
        self.tabs.iter().position(|t| t.key() == key)
    }

    /// Every tab, in the top bar's order.
    pub fn iter(&self) -> impl Iterator<Item = &dyn Tab> {
        self.tabs.iter().map(|t| t.as_ref())
    }

    /// Every tab, to change.
    pub fn iter_mut(&mut self) -> impl Iterator<Item = &mut Box<dyn Tab>> {
        self.tabs.iter_mut()
    }

    /// The tab showing.
    pub fn current(&self) -> &dyn Tab {
        self.tabs[self.current].as_ref()
    }

    /// The tab showing, to change.
    pub fn current_mut(&mut self) -> &mut dyn Tab {
        self.tabs[self.current].as_mut()
    }

    /// The key of the tab showing.
    pub fn current_key(&self) -> &'static str {
        self.current().key()
    }

    /// The key of the first tab that may show: the one a link without `view=` shows.
    pub fn home(&self) -> &'static str {
        self.shown().next().unwrap_or(self.tabs[0].as_ref()).key()
    }

    /// The key of the tab named `name` by its key or one of its [`Tab::link_names`], if
    /// there is one (a `'static` key for a link's text).
    pub fn find(&self, name: &str) -> Option<&'static str> {
        self.iter()
            .find(|t| t.key() == name || t.link_names().contains(&name))
            .map(|t| t.key())
    }

    /// Every name a link's `view=` may give: the keys in order, then the other names.
    pub fn view_names(&self) -> Vec<&'static str> {
        let mut names = self.keys();
        names.extend(self.iter().flat_map(|t| t.link_names().iter().copied()));
        names
    }

    /// Every tab's key, in order (for the warning about an unknown `view=`).
    pub fn keys(&self) -> Vec<&'static str> {
        self.iter().map(|t| t.key()).collect()
    }

    /// The tab with this key, to change.
    pub fn get_mut(&mut self, key: &str) -> Option<&mut dyn Tab> {
        self.tabs
            .iter_mut()
            .find(|t| t.key() == key)
            .map(|t| t.as_mut())
    }

    /// Show the tab with this key; false if there is none, it may not show, or it already
    /// shows.
    pub fn show(&mut self, key: &str) -> bool {
        match self.position(key).filter(|_| self.allows(key)) {
            Some(i) if i != self.current => {
                self.current = i;
                true
            }
            _ => false,
        }
    }

    /// The runs the showing tab flies for `params`: its own, or the first tab's.
    pub fn live_runs(&self, params: &Params) -> Vec<Params> {
        self.current()
            .live_runs(params)
            .or_else(|| self.tabs[0].live_runs(params))
            .expect("the first tab flies runs")
    }

    /// The first tab's runs for `params` (the user's parameters as they are).
    pub fn home_runs(&self, params: &Params) -> Vec<Params> {
        self.tabs[0]
            .live_runs(params)
            .expect("the first tab flies runs")
    }

    /// The tab of type `T`, if registered (tests look inside tabs this way).
    pub fn get<T: Tab>(&self) -> Option<&T> {
        self.iter()
            .find_map(|t| (t as &dyn std::any::Any).downcast_ref::<T>())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tab_is_found_by_its_key_or_its_other_link_names() {
        let tabs = Registry::new(crate::app::tabs::all());
        assert_eq!(tabs.find("study"), Some("reproduce"));
        assert_eq!(tabs.find("reproduce"), Some("reproduce"));
        assert_eq!(tabs.find("compare"), Some("compare"));
        assert_eq!(tabs.find("nope"), None);
        let names = tabs.view_names();
        let keys = tabs.keys();
        assert_eq!(
            &names[..keys.len()],
            &keys[..],
            "the keys first, in the bar's order"
        );
        assert!(names.contains(&"study"), "{names:?}");
    }
}
