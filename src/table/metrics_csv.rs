//! Externally measured or simulated metrics as CSV, one row per (scenario, candidate):
//! `scenario,radius_m,width_m,slip,egp_pa,power_w[,stuck]`; `#` starts a comment line.

use serde::Deserialize;
use std::path::Path;

use super::score::Metrics;
use crate::error::{Error, Result};

/// One candidate's metrics within a scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct CandidateRow {
    pub radius_m: f64,
    pub width_m: f64,
    pub metrics: Metrics,
    /// 1-based line in the file.
    pub line: u64,
}

/// All rows of one scenario, in file order.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioRows {
    pub scenario: String,
    pub candidates: Vec<CandidateRow>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Row {
    scenario: String,
    radius_m: f64,
    width_m: f64,
    slip: f64,
    egp_pa: f64,
    power_w: f64,
    #[serde(default)]
    stuck: Option<bool>,
}

/// Reads a metrics CSV file.
pub fn read_file(path: &Path) -> Result<Vec<ScenarioRows>> {
    let text = crate::fsio::read_regular(path)?;
    parse(&text, path)
}

/// Parses metrics CSV text; `origin` names the file in errors.
pub fn parse(text: &str, origin: &Path) -> Result<Vec<ScenarioRows>> {
    let err = |line: Option<u64>, msg: String| Error::Config {
        file: origin.to_path_buf(),
        line: line.map(|l| l as usize),
        msg,
    };
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let mut out: Vec<ScenarioRows> = Vec::new();
    let headers = reader
        .headers()
        .map_err(|e| err(Some(1), format!("bad header: {e}")))?
        .clone();
    for record in reader.records() {
        let record =
            record.map_err(|e| err(e.position().map(|p| p.line()), format!("bad row: {e}")))?;
        let line = record.position().map(|p| p.line()).unwrap_or(0);
        let row: Row = record
            .deserialize(Some(&headers))
            .map_err(|e| err(Some(line), format!("bad row: {e}")))?;
        if row.scenario.is_empty() {
            return Err(err(Some(line), "the scenario name is empty".into()));
        }
        let what = format!("scenario '{}'", row.scenario);
        let metrics = Metrics {
            slip: row.slip,
            egp_pa: row.egp_pa,
            power_w: row.power_w,
            stuck: row.stuck.unwrap_or(false),
        };
        metrics
            .validate(&what)
            .and_then(|_| crate::error::positive(format!("{what}: radius_m"), row.radius_m))
            .and_then(|_| crate::error::positive(format!("{what}: width_m"), row.width_m))
            .map_err(|e| err(Some(line), e.to_string()))?;
        let candidate = CandidateRow {
            radius_m: row.radius_m,
            width_m: row.width_m,
            metrics,
            line,
        };
        match out.iter_mut().find(|s| s.scenario == row.scenario) {
            Some(s) => {
                if let Some(d) = s
                    .candidates
                    .iter()
                    .find(|c| c.radius_m == candidate.radius_m && c.width_m == candidate.width_m)
                {
                    return Err(err(
                        Some(line),
                        format!(
                            "{what}: candidate r = {} m, b = {} m is already on line {}; \
                             each candidate appears once per scenario",
                            candidate.radius_m, candidate.width_m, d.line
                        ),
                    ));
                }
                s.candidates.push(candidate)
            }
            None => out.push(ScenarioRows {
                scenario: row.scenario,
                candidates: vec![candidate],
            }),
        }
    }
    if out.is_empty() {
        return Err(err(None, "no metric rows (expected a header scenario,radius_m,width_m,slip,egp_pa,power_w and at least one row)".into()));
    }
    Ok(out)
}
