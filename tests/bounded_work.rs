//! Bounded work: absurd rates, durations, windows and thread counts are clear errors; a
//! log-time gap is reported instead of simulated for hours; special files are refused
//! instead of blocking; the ground lasts as long as a run. Every command here runs under a
//! time limit so that a regression fails instead of hanging.

mod common;

use std::io::Read;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::Duration;
use wheel_reconfig::bag::{BagWriter, QosProfile, WriterOptions};
use wheel_reconfig::msgs::{Header, TerrainClass};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const BIN: &str = env!("CARGO_BIN_EXE_wheel-reconfig");

/// Reads `pipe` to its end on a thread of its own.
fn drain<R: Read + Send + 'static>(pipe: Option<R>) -> std::thread::JoinHandle<Vec<u8>> {
    std::thread::spawn(move || {
        let mut bytes = Vec::new();
        if let Some(mut p) = pipe {
            let _ = p.read_to_end(&mut bytes);
        }
        bytes
    })
}

/// Runs a command; kills it and fails after `limit_s`.
fn run(args: &[&str], limit_s: u64) -> Output {
    let mut child = Command::new(BIN)
        .args(args)
        .current_dir(ROOT)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Both pipes drained while it runs, so a chatty command cannot block on a full pipe.
    let stdout = drain(child.stdout.take());
    let stderr = drain(child.stderr.take());
    let Some(status) = common::peer::wait_exit(&mut child, Duration::from_secs(limit_s)) else {
        let _ = child.kill();
        let _ = child.wait();
        panic!("{args:?} did not finish within {limit_s} s");
    };
    Output {
        status,
        stdout: stdout.join().unwrap(),
        stderr: stderr.join().unwrap(),
    }
}

fn refused(args: &[&str], names: &[&str]) {
    let o = run(args, 30);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{args:?} must fail: {err}");
    for n in names {
        assert!(err.contains(n), "{args:?}: the error names {n}: {err}");
    }
}

#[test]
fn absurd_rates_durations_windows_and_jobs_are_refused() {
    let bag = "bags/sandy_loam_bump.mcap";
    refused(&["replay", bag, "--tick-hz", "1e9"], &["--tick-hz"]);
    refused(
        &["replay", bag, "--wheel-state-hz", "1e12"],
        &["--wheel-state-hz"],
    );
    refused(&["replay", bag, "--dt", "1e-12"], &["--dt"]);
    refused(&["replay", bag, "--start", "1e308"], &["--start", "1e308"]);
    refused(&["simulate", "--duration", "1e9"], &["--duration"]);
    refused(
        &["simulate", "--duration", "80000", "--dt", "0.0001"],
        &["steps"],
    );
    refused(
        &[
            "table",
            "build",
            "--jobs",
            "1000000",
            "--out",
            "/tmp/never-written.yaml",
        ],
        &["--jobs"],
    );
}

fn terrain_bag(path: &Path, times_s: &[f64]) {
    let mut w = BagWriter::create(path, WriterOptions::default()).unwrap();
    let t = w
        .add_topic_for::<TerrainClass>("/terrain_class", &[QosProfile::reliable(10)])
        .unwrap();
    for s in times_s {
        let ns = (s * 1e9) as u64;
        let m = TerrainClass {
            header: Header::at(ns, "base_link"),
            soil: "dry_sand".into(),
            confidence: 0.9,
            ..Default::default()
        };
        w.write(t, ns, &m).unwrap();
    }
    w.finish().unwrap();
}

#[test]
fn a_log_time_gap_is_reported_not_simulated() {
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("gap.mcap");
    // 2 s of terrain, then a jump of 1e7 s (a flipped bit or a clock step).
    let mut times: Vec<f64> = (0..20).map(|i| 1.0 + 0.1 * i as f64).collect();
    times.push(1.0e7);
    terrain_bag(&bag, &times);
    let b = bag.to_str().unwrap();
    let o = run(&["replay", b, "--json"], 30);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("jumps") && err.contains("--max-gap") && err.contains("gap.mcap"),
        "{err}"
    );
    // The part before the gap replays when the window is given.
    let o = run(&["replay", b, "--json", "--end", "5"], 30);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn special_files_are_refused_not_read_forever() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("bag");
    std::fs::create_dir(&folder).unwrap();
    std::fs::copy(
        Path::new(ROOT).join("bags/sandy_loam_bump.mcap"),
        folder.join("a.mcap"),
    )
    .unwrap();
    assert!(Command::new("mkfifo")
        .arg(folder.join("b.mcap"))
        .status()
        .unwrap()
        .success());
    refused(
        &["replay", folder.to_str().unwrap()],
        // A folder of loose bags: the FIFO is one bag of it, refused by name.
        &["b.mcap", "FIFO"],
    );
    refused(&["wheel", "--soil", "/dev/zero"], &["--soil", "/dev/zero"]);
    refused(&["simulate", "--soil", "/dev/zero"], &["/dev/zero"]);
    refused(&["replay", "/dev/null"], &["/dev/null", "not a bag"]);
}

#[test]
fn the_ground_lasts_as_long_as_a_long_run() {
    // Beyond 1 km past the last terrain point (the old run-out) at full duty.
    let o = run(
        &[
            "simulate",
            "--pwm",
            "100",
            "--duration",
            "1400",
            "--dt",
            "0.005",
            "--json",
        ],
        60,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(m["distance_m"].as_f64().unwrap() > 1000.0, "{m}");
}
