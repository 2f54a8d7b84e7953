//! The shipped sample bags (`bags/*.mcap`): each is opened with our `BagReader` and with the
//! Python `rosbags` AnyReader (an independent reader), and both must agree with the counts,
//! types and durations documented in `bags/README.md` (its table between the
//! `<!-- sample-bags -->` markers) and with each other.

mod cli_support;

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use serde_json::Value;
use wheel_reconfig::bag::BagReader;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// One README row: bag file, duration (s) and per-topic counts.
struct Row {
    bag: String,
    duration_s: f64,
    counts: BTreeMap<String, u64>,
}

fn readme_rows() -> Vec<Row> {
    let text = std::fs::read_to_string(Path::new(ROOT).join("bags/README.md")).unwrap();
    let table = text
        .split("<!-- sample-bags -->")
        .nth(1)
        .expect("bags/README.md has no <!-- sample-bags --> table");
    let mut lines = table.lines().filter(|l| l.trim_start().starts_with('|'));
    let cells = |l: &str| -> Vec<String> {
        l.trim()
            .trim_matches('|')
            .split('|')
            .map(|c| c.trim().trim_matches('`').to_string())
            .collect()
    };
    let header = cells(lines.next().unwrap());
    assert_eq!(header[0], "bag");
    assert_eq!(header[1], "duration_s");
    lines
        .filter(|l| !l.contains("---"))
        .map(|l| {
            let c = cells(l);
            Row {
                bag: c[0].clone(),
                duration_s: c[1].parse().unwrap(),
                counts: header[2..]
                    .iter()
                    .zip(&c[2..])
                    .map(|(h, v)| (h.clone(), v.parse().unwrap()))
                    .collect(),
            }
        })
        .collect()
}

#[test]
fn sample_bags_match_their_readme_in_both_readers() {
    let rows = readme_rows();
    assert!(rows.len() >= 3, "at least three sample bags");
    let paths: Vec<String> = rows
        .iter()
        .map(|r| {
            Path::new(ROOT)
                .join("bags")
                .join(&r.bag)
                .display()
                .to_string()
        })
        .collect();
    let out = Command::new("python3")
        .arg(Path::new(ROOT).join("tests/py/sample_bag_summary.py"))
        .args(&paths)
        .output()
        .expect("python3 must be installed");
    let py: Value = cli_support::json_stdout(
        &out,
        "rosbags summary (pip install -r tests/requirements.txt)",
    );
    for (row, path) in rows.iter().zip(&paths) {
        let size = std::fs::metadata(path).unwrap().len();
        assert!(size < 2 * 1024 * 1024, "{path}: {size} bytes");
        // Our reader.
        let mut reader = BagReader::open(path).unwrap();
        let types: BTreeMap<String, String> = reader
            .channels()
            .iter()
            .map(|c| (c.topic.clone(), c.ros_type.clone()))
            .collect();
        let mut ours: BTreeMap<String, u64> = types.keys().map(|t| (t.clone(), 0)).collect();
        let (mut first, mut last) = (u64::MAX, 0u64);
        for m in reader.messages() {
            let m = m.unwrap();
            *ours.entry(m.topic.to_string()).or_default() += 1;
            first = first.min(m.log_time_ns);
            last = last.max(m.log_time_ns);
        }
        assert_eq!(ours, row.counts, "{path}: our reader vs README");
        let dur = (last - first) as f64 * 1e-9;
        assert!(
            (dur - row.duration_s).abs() <= 0.05,
            "{path}: duration {dur:.3} s vs README {}",
            row.duration_s
        );
        // rosbags.
        let p = &py[path.as_str()];
        for (topic, n) in &row.counts {
            assert_eq!(
                p["topics"][topic]["count"].as_u64(),
                Some(*n),
                "{path} {topic}"
            );
            assert_eq!(
                p["topics"][topic]["type"].as_str(),
                types.get(topic).map(String::as_str),
                "{path} {topic} type"
            );
        }
        assert_eq!(
            p["decoded"].as_u64().unwrap(),
            row.counts.values().sum::<u64>()
        );
        assert_eq!(p["first_ns"].as_u64(), Some(first), "{path}");
        assert_eq!(p["last_ns"].as_u64(), Some(last), "{path}");
    }
}
