//! A killed `record` loses at most the last ~1 s: the writer closes a chunk once it spans
//! 1 s of log time, and `bag recover` rebuilds a valid bag from the `.part` a SIGKILL left.
//! Real DDS: the HIL `plant` publishes wheel_state at 50 Hz in real time; the recovered bag
//! is counted with the Python `mcap` reader (not ours).

mod common;

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const BIN: &str = env!("CARGO_BIN_EXE_wheel-reconfig");
const STATE_HZ: f64 = 50.0;

struct Proc(Child);

impl Drop for Proc {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn spawn(args: &[&str], domain: u16, log: &Path) -> Proc {
    Proc(
        Command::new(BIN)
            .args(args)
            .current_dir(ROOT)
            .env("ROS_DOMAIN_ID", domain.to_string())
            .env("RUST_LOG", "info,rustdds=off")
            .stdout(Stdio::null())
            .stderr(std::fs::File::create(log).unwrap())
            .spawn()
            .unwrap(),
    )
}

fn part_file(dir: &Path) -> Option<PathBuf> {
    std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .find(|p| p.to_string_lossy().ends_with(".mcap.part"))
}

fn recover(input: &Path, output: &Path) -> serde_json::Value {
    try_recover(input, output).unwrap_or_else(|e| panic!("bag recover: {e}"))
}

/// `bag recover --json`, or its error text.
fn try_recover(input: &Path, output: &Path) -> Result<serde_json::Value, String> {
    let out = Command::new(BIN)
        .args(["bag", "recover", "--json"])
        .arg(input)
        .arg(output)
        .output()
        .unwrap();
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    Ok(serde_json::from_slice(&out.stdout).unwrap())
}

fn now_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .unwrap()
        .as_nanos() as u64
}

#[test]
fn sigkilled_record_is_recovered_but_for_the_last_second() {
    let dir = tempfile::tempdir().unwrap();
    let dom = common::domain::domain();
    let d = dom.id;
    let bag = dir.path().join("rec.mcap");
    let mut rec = spawn(
        &[
            "record",
            "--out",
            bag.to_str().unwrap(),
            "--topics",
            "wheel_state",
        ],
        d,
        &dir.path().join("record.log"),
    );
    let rate = format!("{STATE_HZ}");
    let mut plant = Command::new(BIN)
        .args([
            "plant",
            "--course",
            "config/courses/sandy_loam_bump.yaml",
            "--state-rate",
            &rate,
            "--status-period",
            "0.5",
        ])
        .current_dir(ROOT)
        .env("ROS_DOMAIN_ID", d.to_string())
        .env("RUST_LOG", "info,rustdds=off")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let plant_log = common::peer::StderrLog::tee(&mut plant, &dir.path().join("plant.log"));
    let _plant = Proc(plant);
    // Wait until closed chunks hold 5 s of messages (discovery done, data flowing for a
    // while): after each status line of the plant (every 0.5 s of its real-time run),
    // recover a copy of the growing .part.
    let probe = dir.path().join("probe.mcap");
    let copy = dir.path().join("copy.bin");
    let deadline = Instant::now() + Duration::from_secs(60);
    for status in 1.. {
        plant_log.wait_for_count(
            "plant t=",
            status,
            deadline.saturating_duration_since(Instant::now()),
        );
        assert!(rec.0.try_wait().unwrap().is_none(), "record exited");
        if let Some(p) = part_file(dir.path()) {
            std::fs::copy(&p, &copy).unwrap();
            // A .part just opened may not hold the magic bytes yet: probe again.
            let n = try_recover(&copy, &probe).map_or(0, |r| r["messages"].as_u64().unwrap());
            if n >= 5 * STATE_HZ as u64 {
                break;
            }
        }
    }
    let killed_at = now_ns();
    rec.0.kill().unwrap();
    rec.0.wait().unwrap();
    assert!(!bag.exists(), "a killed record has no finished bag");
    let part = part_file(dir.path()).expect("the killed record's .part");

    // Our own reader and `bag info` say it is truncated and name the remedy.
    let info = Command::new(BIN)
        .arg("bag")
        .arg("info")
        .arg(&part)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&info.stderr);
    assert!(
        !info.status.success() && err.contains("truncated") && err.contains("bag recover"),
        "{err}"
    );

    let fixed = dir.path().join("fixed.mcap");
    let r = recover(&part, &fixed);
    assert_eq!(r["input_complete"], false, "{r}");
    let out = Command::new("python3")
        .arg(Path::new(ROOT).join("tests/py/mcap_topic_times.py"))
        .arg(&fixed)
        .output()
        .expect("python3 with the mcap package (tests/requirements.txt)");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let py: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(py["summary"], true, "the recovered bag has a summary");
    let times: Vec<u64> = py["topics"]["/wheel_state"]
        .as_array()
        .expect("wheel_state recovered")
        .iter()
        .map(|t| t.as_u64().unwrap())
        .collect();
    let first = times[0];
    let horizon = killed_at - 1_000_000_000;
    // Published at STATE_HZ from the first recorded message up to 1 s before the kill.
    let published = ((horizon - first) as f64 * 1e-9 * STATE_HZ).floor() as usize + 1;
    let kept = times.iter().filter(|t| **t <= horizon).count();
    assert!(
        kept as f64 >= 0.9 * published as f64,
        "{kept} of {published} messages published up to 1 s before the kill were recovered"
    );
    eprintln!(
        "recovered {kept} of {published} messages up to 1 s before the kill ({} in all)",
        times.len()
    );
}

#[test]
fn recover_keeps_every_message_of_a_complete_bag_and_the_closed_chunks_of_a_cut_one() {
    let dir = tempfile::tempdir().unwrap();
    let src = Path::new(ROOT).join("bags/mixed_traverse.mcap");
    let whole = dir.path().join("whole.mcap");
    let r = recover(&src, &whole);
    assert_eq!(r["input_complete"], true, "{r}");
    let count = |p: &Path| -> usize {
        let out = Command::new("python3")
            .arg(Path::new(ROOT).join("tests/py/mcap_topic_times.py"))
            .arg(p)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["topics"]
            .as_object()
            .unwrap()
            .values()
            .map(|t| t.as_array().unwrap().len())
            .sum()
    };
    let n = count(&src);
    assert_eq!(count(&whole), n);
    assert_eq!(r["messages"].as_u64().unwrap() as usize, n);
    // Cut in the middle: a valid bag with some but not all messages, no error.
    let bytes = std::fs::read(&src).unwrap();
    let cut = dir.path().join("cut.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    let fixed = dir.path().join("fixed.mcap");
    let r = recover(&cut, &fixed);
    assert_eq!(r["input_complete"], false);
    let m = count(&fixed);
    assert!(m > 0 && m < n, "{m} of {n}");
    assert_eq!(r["messages"].as_u64().unwrap() as usize, m);
    // Not MCAP at all: an error naming the file, no output.
    let junk = dir.path().join("junk.mcap");
    std::fs::write(&junk, b"not a bag").unwrap();
    let out = Command::new(BIN)
        .args(["bag", "recover"])
        .arg(&junk)
        .arg(dir.path().join("none.mcap"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("junk.mcap"));
    assert!(!dir.path().join("none.mcap").exists());
}
