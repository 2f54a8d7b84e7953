//! The node's resident memory at start with its shipped defaults (the built-in table, model
//! `plant`, on-demand decisions on): the contact-table memory it makes ready for on-demand
//! decisions keeps it within the 50 MB the node is held to (README, "Performance"). Loopback
//! DDS on a domain no concurrent run holds; the node is stopped when the test ends.

mod common;

use common::peer::Proc;

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::sync::mpsc::RecvTimeoutError;
use std::time::{Duration, Instant};

/// A `kB` field of /proc/PID/status (`VmRSS`, `VmHWM`).
fn status_kb(pid: u32, field: &str) -> Option<u64> {
    let s = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    s.lines()
        .find(|l| l.starts_with(field))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

#[test]
fn the_node_with_its_shipped_defaults_starts_within_50_mb() {
    let dom = common::domain::domain();
    let child = Command::new(env!("CARGO_BIN_EXE_wheel-reconfig"))
        .arg("node")
        .env("ROS_DOMAIN_ID", dom.id.to_string())
        .env("RUST_LOG", "info")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut node = Proc(child, Default::default());
    let pid = node.0.id();
    // Up: the node names its topics once its table, controller and on-demand memory are
    // made. Its log lines arrive on a channel; the wait ends with that line, the log's end
    // (the node exited) or the deadline.
    let (tx, rx) = std::sync::mpsc::channel();
    let stderr = node.0.stderr.take().unwrap();
    std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    let deadline = Instant::now() + Duration::from_secs(60);
    let mut text = String::new();
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match rx.recv_timeout(left) {
            Ok(line) => {
                text.push_str(&line);
                text.push('\n');
                if line.contains(" on domain ") {
                    break;
                }
            }
            Err(RecvTimeoutError::Disconnected) => panic!("the node exited: {text}"),
            Err(RecvTimeoutError::Timeout) => panic!("the node did not come up: {text}"),
        }
    }
    // It made memory ready for a cold decision's tables (a 35° slope's take 17.5 MB).
    let ready: f64 = text
        .lines()
        .find_map(|l| {
            let (mb, _) = l.split_once(" MB of contact-table memory made ready")?;
            mb.rsplit(' ').next()?.parse().ok()
        })
        .unwrap_or_else(|| panic!("no on-demand memory made ready: {text}"));
    assert!(ready >= 18.0, "{ready} MB made ready");
    let peak = status_kb(pid, "VmHWM:").expect("VmHWM of the node");
    let now = status_kb(pid, "VmRSS:").expect("VmRSS of the node");
    assert!(
        peak <= 50 * 1024,
        "the node's peak resident memory at start is {peak} kB (now {now} kB), over 50 MB"
    );
}
