//! The node's resident memory at start with its shipped defaults (the built-in table, model
//! `plant`, on-demand decisions on): the contact-table memory it makes ready for on-demand
//! decisions keeps it within the 50 MB the node is held to (README, "Performance"). Loopback
//! DDS on a domain no concurrent run holds; the node is stopped when the test ends.

mod common;

use common::peer::Proc;

use std::process::{Command, Stdio};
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
    let dir = tempfile::tempdir().unwrap();
    let dom = common::domain::domain();
    let log = dir.path().join("node.log");
    let child = Command::new(env!("CARGO_BIN_EXE_wheel-reconfig"))
        .arg("node")
        .env("ROS_DOMAIN_ID", dom.id.to_string())
        .env("RUST_LOG", "info")
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&log).unwrap())
        .spawn()
        .unwrap();
    let mut node = Proc(child, log.clone());
    let pid = node.0.id();
    // Up: the node names its topics once its table, controller and on-demand memory are made.
    let deadline = Instant::now() + Duration::from_secs(60);
    let text = loop {
        let text = std::fs::read_to_string(&log).unwrap_or_default();
        if text.contains(" on domain ") {
            break text;
        }
        assert!(
            node.0.try_wait().unwrap().is_none(),
            "the node exited: {text}"
        );
        assert!(
            Instant::now() < deadline,
            "the node did not come up: {text}"
        );
        std::thread::sleep(Duration::from_millis(50));
    };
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
