//! A replay's report as one self-contained HTML page: the summary, the reconfiguration
//! table, the diff against the baseline (when there is one) and the plots as inline SVG. No
//! scripts, style sheets, fonts or images are fetched, so the file opens anywhere (a CI
//! artifact, an e-mail). A folder of bags gives one page: an index table linking to one
//! section per bag.

use std::fmt::Write as _;

use crate::replay::gate::{GateReport, Verdict};
use crate::replay::report::ReplayReport;

/// One plot: its title and its SVG document text.
#[derive(Debug, Clone)]
pub struct InlinePlot {
    pub title: String,
    pub svg: String,
}

/// One replayed bag on a page.
#[derive(Debug, Clone, Copy)]
pub struct Run<'a> {
    pub report: &'a ReplayReport,
    /// Its result against the baseline, if one was given.
    pub verdict: Option<&'a Verdict>,
    pub plots: &'a [InlinePlot],
}

const STYLE: &str = "body{font-family:sans-serif;margin:2em;max-width:1000px}\
table{border-collapse:collapse;margin:0.5em 0 1.5em}\
td,th{border:1px solid #bbb;padding:0.2em 0.6em;text-align:left}\
th{background:#eee}td.num{text-align:right;font-variant-numeric:tabular-nums}\
tr.fail td{background:#fdd}.pass{color:#060}.fail{color:#a00}\
figure{margin:1em 0}figcaption{font-weight:bold}svg{max-width:100%;height:auto}";

/// `&`, `<`, `>`, `"`, `'` escaped.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c => o.push(c),
        }
    }
    o
}

fn num(v: f64, digits: usize) -> String {
    if v.is_finite() {
        format!("{v:.digits$}")
    } else {
        "-".into()
    }
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |v| num(v, digits))
}

/// An SVG document as an element to inline: no XML declaration or DOCTYPE, and no
/// `xmlns` attributes (HTML puts `<svg>` in the SVG namespace itself), so the page names
/// no outside address at all.
pub fn inline_svg(svg: &str) -> String {
    let start = svg.find("<svg").unwrap_or(0);
    let body = &svg[start..];
    let mut out = String::with_capacity(body.len());
    let mut rest = body;
    while let Some(i) = rest.find(" xmlns") {
        out.push_str(&rest[..i]);
        let after = &rest[i + 1..];
        // Skip ` xmlns[:x]="…"`.
        match after
            .find('"')
            .and_then(|q| after[q + 1..].find('"').map(|e| q + 1 + e + 1))
        {
            Some(end) => rest = &after[end..],
            None => {
                rest = after;
                break;
            }
        }
    }
    out.push_str(rest);
    out
}

/// A table cell: text, a number (right-aligned) or HTML made here (a link).
enum Cell {
    Text(String),
    Num(String),
    Html(String),
}

fn table(out: &mut String, head: &[&str], rows: &[Vec<Cell>], fails: &[bool]) {
    out.push_str("<table><tr>");
    for h in head {
        let _ = write!(out, "<th>{}</th>", escape(h));
    }
    out.push_str("</tr>\n");
    for (i, r) in rows.iter().enumerate() {
        if fails.get(i).copied().unwrap_or(false) {
            out.push_str("<tr class=\"fail\">");
        } else {
            out.push_str("<tr>");
        }
        for cell in r {
            let _ = match cell {
                Cell::Text(c) => write!(out, "<td>{}</td>", escape(c)),
                Cell::Num(c) => write!(out, "<td class=\"num\">{}</td>", escape(c)),
                Cell::Html(c) => write!(out, "<td>{c}</td>"),
            };
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</table>\n");
}

fn t(s: impl Into<String>) -> Cell {
    Cell::Text(s.into())
}
fn n(s: impl Into<String>) -> Cell {
    Cell::Num(s.into())
}

/// The section of one run (`id` is its anchor).
fn section(out: &mut String, run: &Run<'_>, id: &str, level: u8) {
    let r = run.report;
    let _ = writeln!(out, "<section id=\"{}\">", escape(id));
    let _ = writeln!(out, "<h{level}>{}</h{level}>", escape(&r.bag));
    if let Some(v) = run.verdict {
        let (class, word) = if v.passed {
            ("pass", "within the baseline's tolerances")
        } else {
            ("fail", "outside the baseline's tolerances")
        };
        let _ = writeln!(out, "<p class=\"{class}\"><b>{}</b></p>", escape(word));
    }
    let sub = level + 1;
    let _ = writeln!(out, "<h{sub}>Summary</h{sub}>");
    let summary = vec![
        vec![
            t("output bag"),
            t(r.output_bag.clone().unwrap_or_else(|| "-".into())),
        ],
        vec![
            t("terrain topic"),
            t(format!(
                "{} ({} messages)",
                r.terrain_topic, r.terrain_messages
            )),
        ],
        vec![
            t("wheel state fed to the controller"),
            t(r.wheel_state_source.clone()),
        ],
        vec![
            t("bag time (s)"),
            n(format!("{} – {}", num(r.start_s, 3), num(r.end_s, 3))),
        ],
        vec![t("simulated (s)"), n(num(r.simulated_s, 3))],
        vec![t("distance (m)"), n(num(r.distance_m, 3))],
        vec![t("energy (J)"), n(num(r.energy_j, 1))],
        vec![t("mean power (W)"), n(num(r.mean_power_w, 2))],
        vec![t("mean slip"), n(num(r.mean_slip, 4))],
        vec![t("max slip"), n(num(r.max_slip, 4))],
        vec![t("mean ground pressure (Pa)"), n(num(r.mean_egp_pa, 0))],
        vec![
            t("reconfigurations"),
            n(r.reconfiguration_count.to_string()),
        ],
        vec![t("actuator moving (s)"), n(num(r.actuator_moving_s, 2))],
        vec![t("stuck events"), n(r.stuck_events.len().to_string())],
        vec![
            t("messages read / written"),
            n(format!("{} / {}", r.messages_read, r.messages_written)),
        ],
    ];
    table(out, &["", "value"], &summary, &[]);
    if !r.warnings.is_empty() {
        out.push_str("<ul>\n");
        for w in &r.warnings {
            let _ = writeln!(out, "<li class=\"fail\">{}</li>", escape(w));
        }
        out.push_str("</ul>\n");
    }
    let _ = writeln!(out, "<h{sub}>Reconfigurations</h{sub}>");
    if r.reconfigurations.is_empty() {
        out.push_str("<p>none</p>\n");
    } else {
        let rows: Vec<Vec<Cell>> = r
            .reconfigurations
            .iter()
            .map(|c| {
                vec![
                    n(num(c.time_s, 3)),
                    n(opt(c.from_radius_m, 4)),
                    n(num(c.to_radius_m, 4)),
                    n(opt(c.from_width_m, 4)),
                    n(num(c.to_width_m, 4)),
                    t(c.source.clone()),
                    t(c.terrain_key.clone()),
                    t(c.reason.clone()),
                ]
            })
            .collect();
        table(
            out,
            &[
                "time (s)",
                "from radius (m)",
                "to radius (m)",
                "from width (m)",
                "to width (m)",
                "source",
                "terrain",
                "reason",
            ],
            &rows,
            &[],
        );
    }
    if let Some(v) = run.verdict {
        let _ = writeln!(out, "<h{sub}>Against the baseline</h{sub}>");
        if let Some(e) = &v.error {
            let _ = writeln!(out, "<p class=\"fail\">{}</p>", escape(e));
        }
        let rows: Vec<Vec<Cell>> = v
            .metrics
            .iter()
            .map(|m| {
                vec![
                    t(m.metric.clone()),
                    n(opt(m.baseline, 6)),
                    n(opt(m.now, 6)),
                    n(format!("±{} ({})", num(m.limit, 6), m.tolerance)),
                    t(if m.passed { "ok" } else { "FAIL" }),
                ]
            })
            .collect();
        let fails: Vec<bool> = v.metrics.iter().map(|m| !m.passed).collect();
        table(
            out,
            &["metric", "baseline", "now", "limit", "result"],
            &rows,
            &fails,
        );
    }
    if !run.plots.is_empty() {
        let _ = writeln!(out, "<h{sub}>Plots</h{sub}>");
        for p in run.plots {
            let _ = writeln!(
                out,
                "<figure><figcaption>{}</figcaption>\n{}\n</figure>",
                escape(&p.title),
                inline_svg(&p.svg)
            );
        }
    }
    out.push_str("</section>\n");
}

fn page(title: &str, body: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n{body}</body>\n</html>\n",
        escape(title)
    )
}

/// The page of one replayed bag.
pub fn run_page(run: &Run<'_>) -> String {
    let mut body = String::new();
    section(&mut body, run, "run", 1);
    page(&format!("wheel-reconfig replay: {}", run.report.bag), &body)
}

/// The page of a folder of bags: one index row per bag (linking to its section below), the
/// bags whose replay failed (name, error), the gate's overall result when there is one, then
/// each bag's section.
pub fn index_page(
    title: &str,
    runs: &[Run<'_>],
    failed: &[(String, String)],
    gate: Option<&GateReport>,
) -> String {
    let mut body = String::new();
    let _ = writeln!(body, "<h1>{}</h1>", escape(title));
    if let Some(g) = gate {
        let (class, word) = if g.passed {
            ("pass", "passed")
        } else {
            ("fail", "failed")
        };
        let _ = writeln!(
            body,
            "<p class=\"{class}\"><b>gate {word}</b>: {} of {} bags outside the baseline's tolerances</p>",
            g.failed, g.bags
        );
    }
    let rows: Vec<Vec<Cell>> = runs
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let p = r.report;
            vec![
                Cell::Html(format!("<a href=\"#run-{i}\">{}</a>", escape(&p.bag))),
                n(num(p.distance_m, 3)),
                n(num(p.energy_j, 1)),
                n(num(p.mean_slip, 4)),
                n(p.reconfiguration_count.to_string()),
                t(match r.verdict {
                    Some(v) if v.passed => "ok",
                    Some(_) => "FAIL",
                    None => "-",
                }),
            ]
        })
        .collect();
    let fails: Vec<bool> = runs
        .iter()
        .map(|r| r.verdict.is_some_and(|v| !v.passed))
        .collect();
    table(
        &mut body,
        &[
            "bag",
            "distance (m)",
            "energy (J)",
            "mean slip",
            "reconfigurations",
            "baseline",
        ],
        &rows,
        &fails,
    );
    if !failed.is_empty() {
        body.push_str("<h2>Failed replays</h2>\n<ul>\n");
        for (bag, e) in failed {
            let _ = writeln!(
                body,
                "<li class=\"fail\"><b>{}</b>: {}</li>",
                escape(bag),
                escape(e)
            );
        }
        body.push_str("</ul>\n");
    }
    for (i, r) in runs.iter().enumerate() {
        section(&mut body, r, &format!("run-{i}"), 2);
    }
    page(title, &body)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn svg_loses_its_declaration_and_namespaces() {
        let svg = "<?xml version=\"1.0\"?>\n<svg width=\"10\" xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\"><text>a</text></svg>";
        assert_eq!(inline_svg(svg), "<svg width=\"10\"><text>a</text></svg>");
        assert_eq!(escape("<a & 'b'>"), "&lt;a &amp; &#39;b&#39;&gt;");
    }
}
