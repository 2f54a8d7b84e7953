//! The replay regression gate (pure): each bag's report against its baseline, the verdicts
//! as a table, as JSON and as JUnit XML. The shell (`crate::cli::replay`) reads the files
//! and maps a failed gate to exit code [`EXIT_GATE_FAILED`].

use std::collections::BTreeMap;
use std::fmt::Write as _;

use serde::Serialize;
use serde_json::Value;

use super::compare::{compare, MetricDiff, Tolerances};

/// Exit code of `replay --baseline` when a metric left its tolerance or a bag has no
/// baseline (1 stays "bad input or a bag that could not be replayed").
pub const EXIT_GATE_FAILED: u8 = 3;

/// The gate failed (carried through `anyhow` to the exit code).
#[derive(Debug)]
pub struct GateFailed {
    pub failed: usize,
    pub bags: usize,
}

impl std::fmt::Display for GateFailed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "regression gate failed: {} of {} bags outside the baseline's tolerances",
            self.failed, self.bags
        )
    }
}

impl std::error::Error for GateFailed {}

/// Baseline reports by bag name (the bag's file stem).
#[derive(Debug, Clone, Default)]
pub struct Baseline(pub BTreeMap<String, Value>);

/// The name a bag goes by in a folder run and in the baseline: its file stem.
pub fn bag_name(path: &str) -> String {
    std::path::Path::new(path.trim_end_matches('/'))
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "bag".into())
}

impl Baseline {
    /// Adds a parsed baseline file: a report, or a folder summary (`"reports": [...]`);
    /// reports are keyed by `name` when given (a file `NAME.json` in a folder), else by
    /// their `bag` field. Entries with an `error` are skipped.
    pub fn add(&mut self, name: Option<&str>, v: Value) {
        if let Some(reports) = v.get("reports").and_then(Value::as_array) {
            for r in reports {
                self.add(None, r.clone());
            }
            return;
        }
        if v.get("error").is_some() {
            return;
        }
        let key = match name {
            Some(n) => n.to_string(),
            None => bag_name(v.get("bag").and_then(Value::as_str).unwrap_or("bag")),
        };
        self.0.insert(key, v);
    }

    /// The baseline of bag `name`; a single-report baseline stands for a single-bag run
    /// whatever its name.
    pub fn get(&self, name: &str, single_run: bool) -> Option<&Value> {
        self.0.get(name).or_else(|| {
            if single_run && self.0.len() == 1 {
                self.0.values().next()
            } else {
                None
            }
        })
    }
}

/// One bag's verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verdict {
    pub bag: String,
    pub passed: bool,
    /// Why no comparison was possible (no baseline, replay failed).
    pub error: Option<String>,
    pub metrics: Vec<MetricDiff>,
}

impl Verdict {
    /// `now`: the bag's report, or the error that stopped its replay.
    pub fn of(
        bag: &str,
        now: std::result::Result<&Value, &str>,
        base: Option<&Value>,
        tol: &Tolerances,
    ) -> Verdict {
        let (error, metrics) = match (now, base) {
            (Err(e), _) => (Some(format!("replay failed: {e}")), Vec::new()),
            (Ok(_), None) => (
                Some("no baseline report for this bag (regenerate the baseline)".into()),
                Vec::new(),
            ),
            (Ok(n), Some(b)) => (None, compare(b, n, tol)),
        };
        Verdict {
            bag: bag.to_string(),
            passed: error.is_none() && metrics.iter().all(|m| m.passed),
            error,
            metrics,
        }
    }

    /// The failure text: the error, or one line per metric outside its tolerance.
    pub fn failure_text(&self) -> String {
        let mut s = String::new();
        if let Some(e) = &self.error {
            s.push_str(e);
            s.push('\n');
        }
        for m in self.metrics.iter().filter(|m| !m.passed) {
            let _ = writeln!(
                s,
                "{}: baseline {} now {} (|diff| {} > limit {}, tolerance {})",
                m.metric,
                fmt_num(m.baseline),
                fmt_num(m.now),
                match (m.baseline, m.now) {
                    (Some(b), Some(n)) => fmt_num(Some((n - b).abs())),
                    _ => "-".into(),
                },
                fmt_num(Some(m.limit)),
                m.tolerance
            );
        }
        s
    }
}

fn fmt_num(v: Option<f64>) -> String {
    match v {
        Some(v) => format!("{v:.6}")
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string(),
        None => "missing".into(),
    }
}

/// The gate's result over all bags.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GateReport {
    pub passed: bool,
    pub bags: usize,
    pub failed: usize,
    pub tolerances: Tolerances,
    pub verdicts: Vec<Verdict>,
}

impl GateReport {
    pub fn new(verdicts: Vec<Verdict>, tolerances: Tolerances) -> GateReport {
        let failed = verdicts.iter().filter(|v| !v.passed).count();
        GateReport {
            passed: failed == 0,
            bags: verdicts.len(),
            failed,
            tolerances,
            verdicts,
        }
    }

    /// Table rows (bag, metric, baseline, now, limit, result): every failing metric and
    /// error; with `all`, passing metrics too.
    pub fn rows(&self, all: bool) -> Vec<Vec<String>> {
        let mut rows = Vec::new();
        for v in &self.verdicts {
            if let Some(e) = &v.error {
                rows.push(vec![
                    v.bag.clone(),
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    format!("FAIL: {e}"),
                ]);
            }
            for m in v.metrics.iter().filter(|m| all || !m.passed) {
                rows.push(vec![
                    v.bag.clone(),
                    m.metric.clone(),
                    fmt_num(m.baseline),
                    fmt_num(m.now),
                    format!("±{} ({})", fmt_num(Some(m.limit)), m.tolerance),
                    if m.passed { "ok" } else { "FAIL" }.into(),
                ]);
            }
        }
        rows
    }

    /// JUnit XML: one `<testcase>` per bag, a `<failure>` (text: the diff) per failed bag.
    pub fn junit(&self, suite: &str) -> String {
        let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        let _ = writeln!(
            x,
            "<testsuites name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\">",
            esc(suite),
            self.bags,
            self.failed
        );
        let _ = writeln!(
            x,
            "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"0\">",
            esc(suite),
            self.bags,
            self.failed
        );
        for v in &self.verdicts {
            let _ = write!(
                x,
                "    <testcase classname=\"{}\" name=\"{}\"",
                esc(suite),
                esc(&v.bag)
            );
            if v.passed {
                x.push_str("/>\n");
                continue;
            }
            let text = v.failure_text();
            let first = text.lines().next().unwrap_or("failed");
            let _ = writeln!(
                x,
                ">\n      <failure message=\"{}\" type=\"regression\">{}</failure>\n    </testcase>",
                esc(first),
                esc(&text)
            );
        }
        x.push_str("  </testsuite>\n</testsuites>\n");
        x
    }
}

/// XML text/attribute escaping; characters XML 1.0 cannot carry become U+FFFD.
fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            '\t' | '\n' | '\r' => o.push(c),
            c if (c as u32) < 0x20 || c == '\u{FFFE}' || c == '\u{FFFF}' => o.push('\u{FFFD}'),
            c => o.push(c),
        }
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn rep(bag: &str, energy: f64) -> Value {
        json!({"bag": bag, "energy_j": energy, "mean_power_w": 1.0, "mean_slip": 0.1,
               "max_slip": 0.2, "mean_egp_pa": 1.0, "distance_m": 1.0,
               "reconfiguration_count": 1, "stuck_events": [], "actuator_moving_s": 1.0,
               "simulated_s": 1.0, "plant_stopped_at_s": null})
    }

    #[test]
    fn baseline_keys_reports_by_bag_stem_and_reads_summaries() {
        let mut b = Baseline::default();
        b.add(
            None,
            json!({"reports": [rep("bags/a.mcap", 1.0), rep("bags/b_dir/", 2.0),
                               {"bag": "bags/c", "error": "x"}]}),
        );
        b.add(Some("d"), rep("elsewhere/x.mcap", 4.0));
        let keys: Vec<&str> = b.0.keys().map(String::as_str).collect();
        assert_eq!(keys, ["a", "b_dir", "d"]);
        assert!(b.get("zzz", true).is_none());
        let mut one = Baseline::default();
        one.add(None, rep("old/name.mcap", 1.0));
        assert!(one.get("new_name", true).is_some());
        assert!(one.get("new_name", false).is_none());
    }

    #[test]
    fn verdicts_table_and_junit_name_the_failing_metric() {
        let t = Tolerances::default();
        let base = rep("a", 100.0);
        let now_ok = rep("a", 101.0);
        let now_bad = rep("b<&>", 200.0);
        let g = GateReport::new(
            vec![
                Verdict::of("a", Ok(&now_ok), Some(&base), &t),
                Verdict::of("b<&>", Ok(&now_bad), Some(&base), &t),
                Verdict::of("c", Ok(&now_ok), None, &t),
                Verdict::of("d", Err("bad \u{1} bag"), Some(&base), &t),
            ],
            t,
        );
        assert_eq!((g.bags, g.failed, g.passed), (4, 3, false));
        let rows = g.rows(false);
        assert_eq!(rows.len(), 3, "{rows:?}");
        assert_eq!(rows[0][..4], ["b<&>", "energy", "100", "200"]);
        assert!(rows[0][4].starts_with("±5 (5%)"), "{:?}", rows[0]);
        assert!(g.verdicts[1]
            .failure_text()
            .starts_with("energy: baseline 100 now 200"));
        let x = g.junit("replay");
        assert_eq!(x.matches("<testcase ").count(), 4);
        assert_eq!(x.matches("<failure ").count(), 3);
        assert!(x.contains("name=\"b&lt;&amp;&gt;\""));
        assert!(x.contains("tests=\"4\" failures=\"3\""));
        assert!(!x.contains('\u{1}'));
    }
}
