//! Closed loop over loopback DDS: `wheel-reconfig node` + `wheel-reconfig plant` (10× real
//! time, label flicker on) + `wheel-reconfig record`, each its own process on a ROS_DOMAIN_ID
//! no concurrent run uses (tests/common/domain.rs). The course changes soil, then slope; the expected radii are read straight
//! from the shipped table file's cells (serde_yaml), not through the table code.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

use serde_json::Value;
use wheel_reconfig::bag::BagReader;
use wheel_reconfig::msgs::{TerrainClass, WheelReconfig, WheelState};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const BIN: &str = env!("CARGO_BIN_EXE_wheel-reconfig");

mod common;

use common::domain::domain;

/// A child killed on drop, its stderr copied into its log file by a thread that signals
/// each line.
struct Proc(Child, common::peer::StderrLog);

impl Drop for Proc {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn spawn(args: &[String], domain: u16, log: &Path, stdout: Option<&Path>) -> Proc {
    spawn_logging(args, domain, log, stdout, Some("info,rustdds=off"))
}

/// `rust_log`: the `RUST_LOG` value, or `None` to run with the default logging.
fn spawn_logging(
    args: &[String],
    domain: u16,
    log: &Path,
    stdout: Option<&Path>,
    rust_log: Option<&str>,
) -> Proc {
    let out = match stdout {
        Some(p) => Stdio::from(std::fs::File::create(p).unwrap()),
        None => Stdio::null(),
    };
    let mut cmd = Command::new(BIN);
    cmd.args(args)
        .current_dir(ROOT)
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env_remove("RUST_LOG")
        .stdout(out)
        .stderr(Stdio::piped());
    if let Some(v) = rust_log {
        cmd.env("RUST_LOG", v);
    }
    let mut child = cmd.spawn().unwrap();
    let log = common::peer::StderrLog::tee(&mut child, log);
    Proc(child, log)
}

fn signal(p: &Proc, sig: &str) {
    assert!(Command::new("kill")
        .args([sig, &p.0.id().to_string()])
        .status()
        .unwrap()
        .success());
}

/// Waits for the process to exit and its log file to be complete.
fn wait_exit(p: &mut Proc, timeout: Duration) -> std::process::ExitStatus {
    let st = common::peer::wait_exit(&mut p.0, timeout)
        .unwrap_or_else(|| panic!("process {} did not exit within {timeout:?}", p.0.id()));
    assert!(
        p.1.wait_closed(Duration::from_secs(10)),
        "process {} exited but its stderr stayed open",
        p.0.id()
    );
    st
}

/// Waits until the process has logged a line containing `needle` (a process's start-up
/// summary is logged once its DDS endpoints exist): woken by each line, no polling.
fn wait_for_line(p: &Proc, needle: &str, timeout: Duration) {
    p.1.wait_for(needle, timeout)
}

/// A `wheel_state` reader of the test's own on the domain (real DDS, as the node's and the
/// recorder's): the header stamps it has seen.
struct Observer {
    /// Stamps seen, and the condition the reader thread signals with each.
    seen: Arc<(Mutex<Vec<u64>>, Condvar)>,
    stop: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Observer {
    fn start(domain: u16) -> Observer {
        use wheel_reconfig::ros::{dds, interface};
        let seen = Arc::new((Mutex::new(Vec::new()), Condvar::new()));
        let stop = Arc::new(AtomicBool::new(false));
        let (s, st) = (seen.clone(), stop.clone());
        let (ready_tx, ready_rx) = std::sync::mpsc::channel();
        let thread = std::thread::spawn(move || {
            let rt = dds::runtime().unwrap();
            rt.block_on(async move {
                let (_ctx, mut node) = dds::participant(domain, "/", "closed_loop_observer").unwrap();
                let q = interface::WHEEL_STATE.qos.to_dds();
                let topic = dds::topic::<WheelState>(&node, "/wheel_state", &q).unwrap();
                let sub = node
                    .create_subscription::<WheelState>(&topic, Some(q))
                    .unwrap();
                ready_tx.send(()).unwrap();
                let mut poll = tokio::time::interval(Duration::from_millis(50));
                while !st.load(Ordering::Relaxed) {
                    tokio::select! {
                        r = dds::next(&sub) => if let Ok((m, _)) = r {
                            let t = m.header.stamp;
                            s.0.lock().unwrap().push(t.sec as u64 * 1_000_000_000 + u64::from(t.nanosec));
                            s.1.notify_all();
                        },
                        _ = poll.tick() => {}
                    }
                }
            });
        });
        ready_rx.recv().unwrap();
        Observer {
            seen,
            stop,
            thread: Some(thread),
        }
    }

    /// Waits until a sample stamped `stamp_ns` has been seen.
    fn wait_for_stamp(&self, stamp_ns: u64, timeout: Duration) {
        let (seen, arrived) = &*self.seen;
        let (seen, wait) = arrived
            .wait_timeout_while(seen.lock().unwrap(), timeout, |s| !s.contains(&stamp_ns))
            .unwrap();
        if !wait.timed_out() {
            return;
        }
        panic!(
            "the last wheel_state (stamp {stamp_ns} ns) not seen within {timeout:?}; {} seen, last {:?}",
            seen.len(),
            seen.last()
        );
    }
}

impl Drop for Observer {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// Winner radius of a cell in the table file (soil, "flat" or slope in degrees).
fn table_winner(table: &Path, soil: &str, slope_deg: Option<f64>) -> f64 {
    let doc: serde_yaml::Value =
        serde_yaml::from_str(&std::fs::read_to_string(table).unwrap()).unwrap();
    let cells = doc["cells"].as_sequence().unwrap();
    let cell = cells
        .iter()
        .find(|c| {
            c["soil"].as_str() == Some(soil)
                && match slope_deg {
                    None => c["terrain"]["kind"].as_str() == Some("flat"),
                    Some(d) => {
                        c["terrain"]["kind"].as_str() == Some("slope")
                            && (c["terrain"]["slope_deg"].as_f64().unwrap() - d).abs() < 1e-9
                    }
                }
        })
        .unwrap_or_else(|| panic!("no cell {soil} {slope_deg:?}"));
    cell["winner_radius_m"].as_f64().unwrap()
}

fn s(v: &[&str]) -> Vec<String> {
    v.iter().map(|x| x.to_string()).collect()
}

#[test]
fn node_and_plant_reconfigure_on_terrain_changes_not_on_flicker() {
    let dir = tempfile::tempdir().unwrap();
    let dom = domain();
    let d = dom.id;
    let table = Path::new(ROOT).join("config/lookup_table.yaml");
    let course = Path::new(ROOT).join("config/courses/soil_and_slope_change.yaml");
    let bag: PathBuf = dir.path().join("closed_loop.mcap");

    let mut rec = spawn(
        &s(&["record", "--out", bag.to_str().unwrap(), "--json"]),
        d,
        &dir.path().join("record.log"),
        Some(&dir.path().join("record.json")),
    );
    let mut node = spawn(
        &[
            s(&["node", "--ros-args", "-p"]),
            vec![format!("table_file:={}", table.display())],
            s(&[
                "-p",
                "dwell_time_s:=0.5",
                "-p",
                "wheel_state_timeout_s:=2.0",
            ]),
        ]
        .concat(),
        d,
        &dir.path().join("node.log"),
        None,
    );
    // Node and recorder have their readers before the plant publishes; the rest is DDS
    // discovery, which every input (repeated at ≥ 1 Hz) and the latched command tolerate.
    wait_for_line(&node, "on domain", Duration::from_secs(20));
    wait_for_line(&rec, "recording", Duration::from_secs(20));
    let observer = Observer::start(d);
    // 130 s of plant time at 10× real time; terrain at 1 Hz plant time = 10 Hz wall.
    let plant_json = dir.path().join("plant.json");
    let mut plant = spawn(
        &s(&[
            "plant",
            "--course",
            course.to_str().unwrap(),
            "--rate",
            "10",
            "--terrain-rate",
            "1",
            "--state-rate",
            "5",
            "--label-noise",
            "0.15",
            "--seed",
            "7",
            "--clock",
            "--duration",
            "130",
            "--status-period",
            "1",
            "--json",
        ]),
        d,
        &dir.path().join("plant.log"),
        Some(&plant_json),
    );
    let st = wait_exit(&mut plant, Duration::from_secs(90));
    let plant_log = std::fs::read_to_string(dir.path().join("plant.log")).unwrap();
    let node_log = std::fs::read_to_string(dir.path().join("node.log")).unwrap();
    assert!(
        st.success(),
        "plant failed:\n{plant_log}\nnode:\n{node_log}"
    );
    // The plant's last wheel_state has gone out over DDS: a third reader on the domain (as
    // the recorder and the node) has seen its stamp.
    let report: Value = serde_json::from_str(&std::fs::read_to_string(&plant_json).unwrap())
        .unwrap_or_else(|e| panic!("plant JSON: {e}\n{plant_log}"));
    let last = report["counters"]["last_wheel_state_stamp_ns"]
        .as_u64()
        .unwrap();
    assert!(last > 0, "{report}");
    observer.wait_for_stamp(last, Duration::from_secs(20));
    signal(&node, "-INT");
    signal(&rec, "-INT");
    assert!(wait_exit(&mut node, Duration::from_secs(20)).success());
    assert!(
        wait_exit(&mut rec, Duration::from_secs(20)).success(),
        "record failed: {}",
        std::fs::read_to_string(dir.path().join("record.log")).unwrap()
    );

    let c = &report["counters"];
    // Flicker happened: wrong labels were published.
    assert!(c["wrong_labels"].as_u64().unwrap() >= 3, "{report}");
    assert_eq!(c["wheel_reconfig_rejected"], 0, "{report}");
    assert!(c["pwm_applied"].as_u64().unwrap() > 50, "{report}");
    // The rover kept moving: well over half the distance 0.1 m/s would give, not stuck.
    let dist = report["distance_m"].as_f64().unwrap();
    assert!(dist > 0.5 * 0.1 * 130.0, "distance {dist} m\n{plant_log}");
    assert_eq!(report["stuck"], false);

    // The bag: every topic recorded, read back with our reader.
    let mut reader = BagReader::open(&bag).unwrap();
    let mut counts = std::collections::BTreeMap::<String, usize>::new();
    let mut reconfigs = Vec::new();
    let mut wrong = 0;
    let mut soils_seen = Vec::new();
    let mut last_state = None;
    for m in reader.messages() {
        let m = m.unwrap();
        *counts.entry(m.topic.to_string()).or_default() += 1;
        match &*m.topic {
            // One writer: each command arrives once (a repeat would be the same sample).
            "/wheel_reconfig" => {
                let r = m.decode::<WheelReconfig>().unwrap();
                assert_ne!(reconfigs.last(), Some(&r), "a command recorded twice");
                reconfigs.push(r);
            }
            "/terrain_class" => {
                let t = m.decode::<TerrainClass>().unwrap();
                if soils_seen.last() != Some(&t.soil) {
                    soils_seen.push(t.soil.clone());
                }
                if !["mars_simulant", "dry_sand"].contains(&t.soil.as_str()) {
                    wrong += 1;
                }
            }
            "/wheel_state" => last_state = Some(m.decode::<WheelState>().unwrap()),
            _ => {}
        }
    }
    for t in [
        "/terrain_class",
        "/wheel_state",
        "/wheel_reconfig",
        "/pwm_setpoint",
        "/diagnostics",
        "/clock",
    ] {
        assert!(
            counts.get(t).copied().unwrap_or(0) > 0,
            "{t} missing: {counts:?}"
        );
    }
    assert!(wrong > 0, "no flicker in the bag");
    // Real changes: start on mars simulant (flat), dry sand (flat), dry sand 15°.
    let expected = [
        table_winner(&table, "mars_simulant", None),
        table_winner(&table, "dry_sand", None),
        table_winner(&table, "dry_sand", Some(15.0)),
    ];
    let radii: Vec<f64> = reconfigs
        .iter()
        .filter(|r| r.source == WheelReconfig::TABLE)
        .map(|r| r.radius_m[0])
        .collect();
    assert!(
        reconfigs.len() <= expected.len(),
        "{} reconfigurations for {} terrain changes: {radii:?}\n{node_log}",
        reconfigs.len(),
        expected.len()
    );
    assert_eq!(radii.len(), expected.len(), "{radii:?} vs {expected:?}");
    for (got, want) in radii.iter().zip(expected) {
        assert!((got - want).abs() < 1e-9, "{radii:?} vs {expected:?}");
    }
    // The plant's wheels reached the last command.
    let ws = last_state.unwrap();
    assert_eq!(ws.name.len(), 6);
    assert!(
        ws.radius_m.iter().all(|r| (r - expected[2]).abs() < 1e-6),
        "{ws:?}"
    );
    let rec_json: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("record.json")).unwrap())
            .unwrap();
    assert_eq!(rec_json["stopped_by"], "SIGINT");
    assert_eq!(
        rec_json["messages"]["/wheel_state"].as_u64().unwrap() as usize,
        counts["/wheel_state"]
    );
}

#[test]
fn plant_rejects_out_of_range_flags_naming_them() {
    let out = Command::new(BIN)
        .args(["plant", "--label-noise", "1.5"])
        .current_dir(ROOT)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--label-noise"), "{err}");
    let out = Command::new(BIN)
        .args(["record", "--out", "/tmp/x.mcap", "--topics", "/odd_topic"])
        .env("ROS_DOMAIN_ID", "232")
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("/odd_topic") && err.contains("NAME:TYPE"),
        "{err}"
    );
}

#[test]
fn plant_and_record_stop_cleanly_on_sigterm_in_a_namespace() {
    let dir = tempfile::tempdir().unwrap();
    let dom = domain();
    let d = dom.id;
    let bag = dir.path().join("ns.mcap");
    let mut rec = spawn(
        &s(&[
            "record",
            "--out",
            bag.to_str().unwrap(),
            "--json",
            "--ros-args",
            "-r",
            "__ns:=/rover",
        ]),
        d,
        &dir.path().join("record.log"),
        Some(&dir.path().join("record.json")),
    );
    wait_for_line(&rec, "recording", Duration::from_secs(20));
    let plant_json = dir.path().join("plant.json");
    let mut plant = spawn(
        &s(&[
            "plant",
            "--course",
            "config/courses/sandy_loam_bump.yaml",
            "--json",
            "--status-period",
            "0.5",
            "--ros-args",
            "-r",
            "__ns:=/rover",
        ]),
        d,
        &dir.path().join("plant.log"),
        Some(&plant_json),
    );
    // Three seconds of plant time (status every 0.5 s), then SIGTERM.
    wait_for_line(&plant, "plant t=3.", Duration::from_secs(30));
    signal(&plant, "-TERM");
    let st = wait_exit(&mut plant, Duration::from_secs(20));
    let log = std::fs::read_to_string(dir.path().join("plant.log")).unwrap();
    assert!(st.success(), "{log}");
    assert!(
        log.contains("distance=") && log.contains("slip=["),
        "no status line: {log}"
    );
    let report: Value =
        serde_json::from_str(&std::fs::read_to_string(&plant_json).unwrap()).unwrap();
    assert_eq!(report["stopped_by"], "SIGTERM");
    // No PWM was sent: the rover stood still (no drive, so ~zero distance).
    assert!(
        report["distance_m"].as_f64().unwrap().abs() < 0.01,
        "{report}"
    );
    signal(&rec, "-TERM");
    assert!(wait_exit(&mut rec, Duration::from_secs(20)).success());
    let rj: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("record.json")).unwrap())
            .unwrap();
    assert_eq!(rj["stopped_by"], "SIGTERM");
    let mut reader = BagReader::open(&bag).unwrap();
    let topics: Vec<String> = reader.channels().iter().map(|c| c.topic.clone()).collect();
    assert!(
        topics.contains(&"/rover/wheel_state".to_string()),
        "{topics:?}"
    );
    assert!(topics.contains(&"/diagnostics".to_string()), "{topics:?}");
    let mut n = 0;
    for m in reader.messages() {
        let m = m.unwrap();
        if &*m.topic == "/rover/wheel_state" {
            let ws = m.decode::<WheelState>().unwrap();
            assert!(ws.radius_m.iter().all(|r| (r - 0.15).abs() < 1e-12));
            n += 1;
        }
    }
    assert!(n > 0);
    assert_eq!(rj["messages"]["/rover/wheel_state"].as_u64(), Some(n));
}

/// Runs node (with `node_args`) + plant (with `plant_args`) for a few seconds and returns
/// the plant's report and the node's log.
fn node_plant_report(d: u16, node_args: &[&str], plant_args: &[&str]) -> (Value, String) {
    let dir = tempfile::tempdir().unwrap();
    let table = Path::new(ROOT).join("config/lookup_table.yaml");
    let mut args = vec![
        "node".to_string(),
        "--ros-args".into(),
        "-p".into(),
        format!("table_file:={}", table.display()),
    ];
    args.extend(s(node_args));
    let mut node = spawn(&args, d, &dir.path().join("node.log"), None);
    let json = dir.path().join("plant.json");
    let mut pargs = s(&[
        "plant",
        "--course",
        "config/courses/sandy_loam_bump.yaml",
        "--json",
        "--duration",
        "6",
    ]);
    pargs.extend(s(plant_args));
    let mut plant = spawn(&pargs, d, &dir.path().join("plant.log"), Some(&json));
    assert!(wait_exit(&mut plant, Duration::from_secs(30)).success());
    signal(&node, "-INT");
    wait_exit(&mut node, Duration::from_secs(20));
    let log = std::fs::read_to_string(dir.path().join("node.log")).unwrap();
    (
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap(),
        log,
    )
}

#[test]
fn best_effort_pwm_reaches_the_plant_only_with_a_matching_reader() {
    let be = ["-p", "qos.pwm_setpoint:=sensor_data"];
    // docs/dds_platform_notes.md: a reliable reader ignores a best-effort writer.
    let dom = domain();
    let (mismatched, _) = node_plant_report(dom.id, &be, &[]);
    assert_eq!(mismatched["counters"]["pwm_applied"], 0, "{mismatched}");
    let (matched, _) = node_plant_report(dom.id, &be, &["--pwm-qos", "sensor_data"]);
    assert!(
        matched["counters"]["pwm_applied"].as_u64().unwrap() > 20,
        "{matched}"
    );
    assert!(matched["distance_m"].as_f64().unwrap() > 0.1, "{matched}");
}

#[test]
fn injected_actuator_fault_makes_the_node_hold_and_say_so() {
    // Fault from 1 s of plant time: the node sees FAULT in wheel_state and publishes HOLD.
    let dom = domain();
    let (report, log) = node_plant_report(dom.id, &[], &["--fault-at", "1.0"]);
    assert_eq!(report["stopped_by"], "duration");
    assert!(
        log.contains("source 3 (actuator FAULT"),
        "no HOLD on the fault:\n{log}"
    );
}

/// Default logging (no RUST_LOG): node + plant for 10 s of a course with terrain changes
/// write a few dozen lines each, and the node's decisions are among them.
#[test]
fn a_normal_run_logs_a_few_dozen_lines_with_the_decisions() {
    let dir = tempfile::tempdir().unwrap();
    let dom = domain();
    let d = dom.id;
    let table = Path::new(ROOT).join("config/lookup_table.yaml");
    let node_log = dir.path().join("node.log");
    let mut node = spawn_logging(
        &[
            s(&["node", "--ros-args", "-p"]),
            vec![format!("table_file:={}", table.display())],
            s(&["-p", "dwell_time_s:=0.5"]),
        ]
        .concat(),
        d,
        &node_log,
        None,
        None,
    );
    let plant_log = dir.path().join("plant.log");
    let mut plant = spawn_logging(
        &s(&[
            "plant",
            "--course",
            "config/courses/soil_and_slope_change.yaml",
            "--rate",
            "10",
            "--duration",
            "100",
            "--clock",
            "--status-period",
            "5",
        ]),
        d,
        &plant_log,
        None,
        None,
    );
    let st = wait_exit(&mut plant, Duration::from_secs(60));
    signal(&node, "-INT");
    assert!(wait_exit(&mut node, Duration::from_secs(20)).success());
    let node_text = std::fs::read_to_string(&node_log).unwrap();
    let plant_text = std::fs::read_to_string(&plant_log).unwrap();
    assert!(st.success(), "{plant_text}");
    let (n, p) = (node_text.lines().count(), plant_text.lines().count());
    println!("lines: node {n}, plant {p}");
    assert!(n <= 40, "node wrote {n} lines:\n{node_text}");
    assert!(p <= 40, "plant wrote {p} lines:\n{plant_text}");
    let decisions = node_text
        .lines()
        .filter(|l| l.contains("wheel_reconfig r = "))
        .count();
    assert!(
        decisions >= 2,
        "no decisions in the node's log:\n{node_text}"
    );
    for text in [&node_text, &plant_text] {
        assert!(
            !text.contains("rustdds"),
            "RustDDS lines by default:\n{text}"
        );
    }
}

/// The node's decisions in its log: `r = … m source … (reason)` up to the label confidence.
fn decisions(log: &str) -> Vec<String> {
    log.lines()
        .filter_map(|l| l.split_once("wheel_reconfig r = ").map(|(_, d)| d))
        .map(|d| d.split(" (confidence").next().unwrap_or(d).to_string())
        .collect()
}

/// Runs node + plant on a course with a 0.4 m dry-sand strip (≈ 4 s at 0.1 m/s) between
/// Mars simulant, dwell 1 s; returns the node's decisions.
fn strip_run(node_extra: &[&str], plant_extra: &[&str]) -> Vec<String> {
    let dir = tempfile::tempdir().unwrap();
    let dom = domain();
    let course = dir.path().join("strip.yaml");
    std::fs::write(
        &course,
        "name: strip\nsegments:\n  - {start_m: -5.0, end_m: 1.4, profile: flat, soil: mars_simulant}\n  \
         - {start_m: 1.4, end_m: 1.8, profile: flat, soil: dry_sand}\n  \
         - {start_m: 1.8, end_m: 40.0, profile: flat, soil: mars_simulant}\n",
    )
    .unwrap();
    let table = Path::new(ROOT).join("config/lookup_table.yaml");
    let node_log = dir.path().join("node.log");
    let mut args = s(&["node", "--ros-args", "-p"]);
    args.push(format!("table_file:={}", table.display()));
    args.extend(s(&["-p", "dwell_time_s:=1.0"]));
    args.extend(s(node_extra));
    let mut node = spawn(&args, dom.id, &node_log, None);
    // Ready: the start-up summary, or on simulated time the wait for /clock.
    let ready = if node_extra.is_empty() {
        "on domain"
    } else {
        "waiting for /clock"
    };
    wait_for_line(&node, ready, Duration::from_secs(20));
    let mut pargs = s(&[
        "plant",
        "--course",
        course.to_str().unwrap(),
        "--duration",
        "10",
    ]);
    pargs.extend(s(plant_extra));
    let plant_log = dir.path().join("plant.log");
    let mut plant = spawn(&pargs, dom.id, &plant_log, None);
    let st = wait_exit(&mut plant, Duration::from_secs(60));
    assert!(
        st.success(),
        "{}",
        std::fs::read_to_string(&plant_log).unwrap()
    );
    signal(&node, "-INT");
    assert!(wait_exit(&mut node, Duration::from_secs(20)).success());
    decisions(&std::fs::read_to_string(&node_log).unwrap())
}

/// use_sim_time: with the plant at 5× real time publishing /clock, dwell and timeouts run
/// on /clock and the decisions are those of a real-time run (on wall time at 5× the 1 s
/// dwell would outlast the 4 s strip, which would never be commanded).
#[test]
fn simulated_time_at_five_times_real_time_decides_as_real_time() {
    let real = strip_run(&[], &["--rate", "1"]);
    let fast = strip_run(&["-p", "use_sim_time:=true"], &["--rate", "5", "--clock"]);
    assert_eq!(real.len(), 3, "mars, dry sand, mars: {real:?}");
    assert!(real[1].contains("dry_sand/flat"), "{real:?}");
    assert_eq!(fast, real);
}
