//! Split bag folders ([`SplitWriter`], what `record --max-bag-size/--max-bag-duration`
//! writes): a shipped sample bag copied through a size- and a duration-split folder reads
//! back message for message with our reader and with Python `rosbags`/`mcap`, `bag info`
//! counts it, and `replay` gives the same result as on the original.

use std::path::Path;
use std::process::Command;

use serde_json::Value;
use wheel_reconfig::bag::{BagReader, SplitLimits, SplitWriter, WriterOptions};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const BIN: &str = env!("CARGO_BIN_EXE_wheel-reconfig");
const SAMPLE: &str = "bags/sandy_loam_bump.mcap";
/// MCAP Message record bytes besides the payload.
const OVERHEAD: u64 = 31;

type Msg = (String, u64, Vec<u8>);

fn messages(path: &Path) -> Vec<Msg> {
    let mut r = BagReader::open(path).unwrap();
    r.messages()
        .map(|m| {
            let m = m.unwrap();
            (m.topic.to_string(), m.log_time_ns, m.data)
        })
        .collect()
}

fn copy_split(src: &Path, dir: &Path, limits: SplitLimits) -> Vec<Msg> {
    let mut r = BagReader::open(src).unwrap();
    let mut w = SplitWriter::create(dir, WriterOptions::default(), limits).unwrap();
    let mut ids = std::collections::HashMap::new();
    for c in r.channels().to_vec() {
        let id = w
            .add_topic_raw(
                &c.topic,
                &c.ros_type,
                &c.schema_text,
                &c.offered_qos_profiles,
            )
            .unwrap();
        ids.insert(c.topic.clone(), id);
    }
    let mut all = Vec::new();
    for m in r.messages() {
        let m = m.unwrap();
        w.write_raw(ids[&*m.topic], m.log_time_ns, &m.data).unwrap();
        all.push((m.topic.to_string(), m.log_time_ns, m.data));
    }
    assert_eq!(w.finish().unwrap(), dir);
    all
}

fn python_check(path: &Path, decode: bool) -> Value {
    let out = Command::new("python3")
        .arg(Path::new(ROOT).join("tests/py/record_check.py"))
        .arg(path)
        .args(if decode { &[][..] } else { &["--counts"][..] })
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn size_split_folder_reads_back_everywhere_and_replays_the_same() {
    let dir = tempfile::tempdir().unwrap();
    let src = Path::new(ROOT).join(SAMPLE);
    let folder = dir.path().join("by_size");
    let limit = 100_000u64;
    let written = copy_split(
        &src,
        &folder,
        SplitLimits {
            max_bytes: Some(limit),
            max_duration_ns: None,
        },
    );
    let total: u64 = written.iter().map(|m| m.2.len() as u64 + OVERHEAD).sum();
    let want_files = total.div_ceil(limit) as usize;
    // Files named like rosbag2's, each under the limit, in order.
    let files: Vec<String> = (0..)
        .map(|i| format!("by_size_{i}.mcap"))
        .take_while(|f| folder.join(f).exists())
        .collect();
    assert!(
        files.len() >= want_files && files.len() <= want_files + 1,
        "{} files for {total} bytes at {limit}",
        files.len()
    );
    let mut back = Vec::new();
    for f in &files {
        let m = messages(&folder.join(f));
        let bytes: u64 = m.iter().map(|m| m.2.len() as u64 + OVERHEAD).sum();
        assert!(bytes <= limit && !m.is_empty(), "{f}: {bytes} bytes");
        back.extend(m);
    }
    assert_eq!(back, written, "files in order hold every message once");
    // The folder as one bag (metadata.yaml), with our reader.
    assert_eq!(messages(&folder), written);
    let meta = std::fs::read_to_string(folder.join("metadata.yaml")).unwrap();
    let doc: serde_yaml::Value = serde_yaml::from_str(&meta).unwrap();
    let info = &doc["rosbag2_bagfile_information"];
    assert_eq!(info["version"], 9);
    assert_eq!(info["message_count"].as_u64(), Some(written.len() as u64));
    assert_eq!(
        info["relative_file_paths"].as_sequence().unwrap().len(),
        files.len()
    );
    assert_eq!(
        info["starting_time"]["nanoseconds_since_epoch"].as_u64(),
        written.iter().map(|m| m.1).min()
    );

    // Independent readers: rosbags (via metadata.yaml) and mcap, every message decoded.
    let check = python_check(&folder, true);
    let mut by_topic = std::collections::BTreeMap::<String, u64>::new();
    for m in &written {
        *by_topic.entry(m.0.clone()).or_default() += 1;
    }
    for (t, n) in &by_topic {
        assert_eq!(check["rosbags"][t]["count"].as_u64(), Some(*n), "{t}");
        assert_eq!(
            check["mcap"][t]["payloads"].as_array().unwrap().len() as u64,
            *n,
            "{t}"
        );
        assert_eq!(
            check["mcap"][t]["decoded"].as_array().unwrap().len() as u64,
            *n
        );
    }

    // bag info counts the folder.
    let out = Command::new(BIN)
        .args(["bag", "info", "--json"])
        .arg(&folder)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let info: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(info["message_count"].as_u64(), Some(written.len() as u64));
    assert_eq!(info["files"].as_array().unwrap().len(), files.len());

    // replay: same decisions and metrics as on the original file.
    let run = |bag: &Path| -> Value {
        let out = Command::new(BIN)
            .current_dir(ROOT)
            .args(["replay", "--json"])
            .arg(bag)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let (a, b) = (run(&src), run(&folder));
    for k in [
        "reconfigurations",
        "energy_j",
        "mean_slip",
        "distance_m",
        "messages_read",
        "terrain_messages",
    ] {
        assert!(!a[k].is_null(), "{k}: {a}");
        assert_eq!(a[k], b[k], "{k}");
    }
}

#[test]
fn duration_split_files_span_at_most_the_limit() {
    let dir = tempfile::tempdir().unwrap();
    let src = Path::new(ROOT).join(SAMPLE);
    let folder = dir.path().join("by_time");
    let span = 2_000_000_000u64;
    let written = copy_split(
        &src,
        &folder,
        SplitLimits {
            max_bytes: None,
            max_duration_ns: Some(span),
        },
    );
    let first = written.iter().map(|m| m.1).min().unwrap();
    let last = written.iter().map(|m| m.1).max().unwrap();
    let mut starts = Vec::new();
    for i in 0.. {
        let f = folder.join(format!("by_time_{i}.mcap"));
        if !f.exists() {
            break;
        }
        let m = messages(&f);
        let (a, b) = (m.first().unwrap().1, m.last().unwrap().1);
        assert!(b - a < span, "file {i} spans {} ns", b - a);
        starts.push(a);
    }
    // A new file starts exactly when a message is `span` after the open file's first.
    for w in starts.windows(2) {
        assert!(w[1] - w[0] >= span);
    }
    let most = (last - first) / span + 1;
    assert!(
        starts.len() >= 2 && starts.len() as u64 <= most,
        "{starts:?}"
    );
    assert_eq!(messages(&folder), written);
    let check = python_check(&folder, false);
    let n: u64 = check["rosbags"]
        .as_object()
        .unwrap()
        .values()
        .map(|t| t["count"].as_u64().unwrap())
        .sum();
    assert_eq!(n, written.len() as u64);
}

#[test]
fn record_refuses_split_into_a_single_file() {
    let out = Command::new(BIN)
        .args(["record", "--out", "/tmp/x.mcap", "--max-bag-size", "1000"])
        .env("ROS_DOMAIN_ID", "232")
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("folder") && err.contains("/tmp/x.mcap"),
        "{err}"
    );
}
