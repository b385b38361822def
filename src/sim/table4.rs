//! The paper's Table 4 and its findings as published (`reference/table4.json`): the one
//! place that holds the paper's numbers. The study compares with them, the findings read
//! their figures from them, and the app words them.

use serde::{Deserialize, Serialize};

/// The published Table 4 and findings (copied from the paper's reference data).
pub const TABLE4_JSON: &str = include_str!("reference/table4.json");

/// One published row of Table 4.
#[derive(Clone, Debug, Deserialize, Serialize)]
pub struct PublishedRow {
    pub case: String,
    pub direction: String,
    pub mean_kn: f64,
    pub loss_pct: Option<f64>,
    pub max_kn: f64,
    pub min_kn: f64,
    pub amplitude_kn: f64,
    pub amplitude_pct: f64,
}

#[derive(Deserialize)]
struct Reference {
    cases: Vec<PublishedRow>,
    findings: Vec<String>,
}

fn reference() -> Reference {
    serde_json::from_str(TABLE4_JSON).expect("embedded table4.json parses")
}

/// The published rows.
pub fn published() -> Vec<PublishedRow> {
    reference().cases
}

/// The paper's findings as `table4.json` states them, in its order.
pub(crate) fn reference_findings() -> Vec<String> {
    reference().findings
}
