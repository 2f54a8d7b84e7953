//! Interop with a real ROS 2 middleware: Eclipse Cyclone DDS (Python `cyclonedds`, loopback
//! only) publishes terrain and wheel state to the `wheel-reconfig node` binary with ROS 2
//! topic/type naming and checks what comes back against the table and the motor law.
//! Each test holds a ROS_DOMAIN_ID no concurrent run uses (tests/common/domain.rs) and stops by itself; a missing `cyclonedds` fails.

mod common;

use common::peer::{require_cyclonedds, Proc};

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

use serde_json::Value;
use wheel_reconfig::physics::contact::rigid_equilibrium;
use wheel_reconfig::physics::{Soil, Wheel};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

impl Proc {
    fn log(&self) -> String {
        std::fs::read_to_string(&self.1).unwrap_or_default()
    }
}

fn start_node(dir: &Path, domain: u16, extra: &[&str]) -> Proc {
    start_node_env(dir, domain, extra, &[])
}

fn start_node_env(dir: &Path, domain: u16, extra: &[&str], env: &[(&str, &str)]) -> Proc {
    let table = dir.join("table.yaml");
    common::table().save(&table).unwrap();
    let log = dir.join("node.log");
    let mut args: Vec<String> = vec![
        "node".into(),
        "--ros-args".into(),
        "-p".into(),
        format!("table_file:={}", table.display()),
        "-p".into(),
        "dwell_time_s:=0.3".into(),
        "-p".into(),
        "pi.enabled:=false".into(),
        "-p".into(),
        "terrain_timeout_s:=60.0".into(),
        "-p".into(),
        "wheel_state_timeout_s:=60.0".into(),
        "-p".into(),
        "wheel_load_n:=100.0".into(),
    ];
    args.extend(extra.iter().map(|s| s.to_string()));
    let child = Command::new(env!("CARGO_BIN_EXE_wheel-reconfig"))
        .args(&args)
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env("RUST_LOG", "info")
        .envs(env.iter().copied())
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&log).unwrap())
        .spawn()
        .unwrap();
    Proc(child, log)
}

/// Runs the peer; `on_line` sees each stdout line (e.g. `TERM`); returns the final JSON.
fn run_peer(
    mode: &str,
    domain: u16,
    ns: &str,
    env: &[(&str, &str)],
    timeout: Duration,
    on_line: impl FnMut(&str),
) -> Value {
    let domain = domain.to_string();
    common::peer::run_python_peer(
        "cyclone_peer.py",
        &[mode, &domain, ns],
        env,
        timeout,
        on_line,
    )
}

fn sigterm(p: &Proc) {
    let ok = Command::new("kill")
        .args(["-TERM", &p.0.id().to_string()])
        .status()
        .unwrap();
    assert!(ok.success());
}

/// Thesis motor law (4.27) solved for duty, independently of `Motor::duty_for`.
fn thesis_duty(tau: f64, omega: f64) -> f64 {
    let (ts, wn) = (30.0, 50.0 * std::f64::consts::PI / 30.0);
    100.0 * ts * omega / (wn * (ts - tau))
}

#[test]
fn cyclone_peer_drives_the_node_and_gets_table_values() {
    require_cyclonedds();
    let dir = tempfile::tempdir().unwrap();
    let dom = common::domain::domain();
    let d = dom.id;
    let mut node = start_node(dir.path(), d, &["-r", "__ns:=/rover"]);
    let mut termed = false;
    let out = run_peer("interop", d, "/rover", &[], Duration::from_secs(60), |l| {
        if l == "TERM" {
            sigterm(&node);
            termed = true;
        }
    });
    let log = node.log();
    assert!(
        out["ok_flat"].as_bool().unwrap(),
        "no flat decision: {out}\n{log}"
    );
    assert!(
        out["ok_slope"].as_bool().unwrap(),
        "no slope decision: {out}\n{log}"
    );
    let recs = out["reconfigs"].as_array().unwrap();
    let flat = recs
        .iter()
        .find(|r| r["terrain_key"] == "dry_sand/flat")
        .unwrap();
    let slope = recs
        .iter()
        .find(|r| r["terrain_key"] == "dry_sand/slope:20")
        .unwrap();
    let all = |r: &Value, f: &str, want: f64| {
        let v = r[f].as_array().unwrap();
        assert_eq!(v.len(), 6);
        assert!(
            v.iter().all(|x| (x.as_f64().unwrap() - want).abs() < 1e-12),
            "{f}: {v:?}"
        );
    };
    // Table: flat → candidate 0 (0.13 m), 20° → candidate 2 (0.17 m), b = 0.35 − r.
    all(flat, "radius_m", 0.13);
    all(slope, "radius_m", 0.17);
    all(slope, "width_m", 0.18);
    assert_eq!(slope["source"], 0, "TABLE");
    assert!((slope["expected_slip"].as_f64().unwrap() - 0.30).abs() < 1e-12);
    assert!((slope["expected_power_w"].as_f64().unwrap() - 20.0).abs() < 1e-12);
    assert!((slope["expected_egp_pa"].as_f64().unwrap() - 2000.0).abs() < 1e-12);
    let names: Vec<&str> = slope["name"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    assert_eq!(names, wheel_reconfig::msgs::DEFAULT_WHEEL_NAMES);
    // PWM: feed-forward for v = 0.1 m/s at r = 0.17, s = 0.30, load 100 N·cos 20°.
    let soil = Soil::builtin("dry_sand").unwrap();
    let tau = rigid_equilibrium(
        &soil,
        &Wheel::new(0.17, 0.18).unwrap(),
        100.0 * 20f64.to_radians().cos(),
        0.30,
    )
    .unwrap()
    .forces
    .torque_nm;
    let want = thesis_duty(tau, 0.1 / (0.17 * 0.7));
    let pwm = out["pwm_after"].as_array().unwrap();
    assert_eq!(pwm.len(), 6, "{out}");
    for x in pwm {
        assert!(
            (x.as_f64().unwrap() - want).abs() < 1e-9,
            "duty {x} vs {want}"
        );
    }
    assert!(termed);
    assert!(
        out["zero_pwm_on_term"].as_bool().unwrap(),
        "no zero PWM after SIGTERM:\n{log}"
    );
    let status = common::peer::wait_exit(&mut node.0, Duration::from_secs(10))
        .expect("node exits after SIGTERM");
    assert!(status.success(), "{status:?}\n{}", node.log());
}

/// One writer from the node's start: a live reader matches it before the first command and
/// gets each command once; a late joiner gets exactly the last.
#[test]
fn live_reader_gets_each_command_once_and_a_late_joiner_only_the_last() {
    let out = late_joiner(true);
    assert_eq!(
        out["matched_before_first"], 1,
        "the wheel_reconfig writer must exist before the first command: {out}"
    );
    let live = out["live"].as_array().unwrap();
    let keys: Vec<&str> = live
        .iter()
        .map(|r| r["terrain_key"].as_str().unwrap())
        .collect();
    // Three commands, each received once (a repeat would carry the same header stamp).
    assert_eq!(
        keys,
        ["dry_sand/flat", "dry_sand/slope:10", "dry_sand/slope:20"],
        "{out}"
    );
    let stamps: std::collections::BTreeSet<String> =
        live.iter().map(|r| r["stamp"].to_string()).collect();
    assert_eq!(stamps.len(), live.len(), "a command arrived twice: {out}");
}

/// With nobody listening while the commands go out, a late joiner still gets only the last
/// (RustDDS trims nothing without a matched reader; the node's anchor reader is one).
#[test]
fn late_joining_reader_gets_only_the_last_command_when_nobody_listened() {
    late_joiner(false);
}

/// Three commands, then (7 s later, past RustDDS's 6 s cache clean) a new Cyclone
/// participant with a depth-10 transient-local reader: it must get exactly the last.
fn late_joiner(live: bool) -> Value {
    require_cyclonedds();
    let dir = tempfile::tempdir().unwrap();
    let dom = common::domain::domain();
    let d = dom.id;
    let node = start_node(
        dir.path(),
        d,
        &[
            "-p",
            "diagnostics_period_s:=0.2",
            // No re-sends to the peer's (never moving) wheels during the wait.
            "-p",
            "retry_s:=1000.0",
        ],
    );
    let live_env = if live { "1" } else { "0" };
    let out = run_peer(
        "latejoin",
        d,
        "",
        &[("LIVE_READER", live_env)],
        Duration::from_secs(90),
        |_| {},
    );
    let ok: Vec<bool> = out["ok"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b.as_bool().unwrap())
        .collect();
    assert_eq!(ok, [true, true, true], "{out}\n{}", node.log());
    let late: Vec<&str> = out["late"]
        .as_array()
        .unwrap()
        .iter()
        .map(|k| k.as_str().unwrap())
        .collect();
    assert_eq!(late, ["dry_sand/slope:20"], "late joiner: {out}");
    out
}

/// The node's log lines on /rosout as rcl_interfaces/msg/Log (read by a Cyclone reader with
/// rcl's QoS, joining after the start-up line); `--disable-stdout-logs` leaves stderr empty,
/// `--disable-rosout-logs` leaves no /rosout writer.
#[test]
fn log_lines_go_to_rosout_and_the_switches_turn_each_output_off() {
    require_cyclonedds();
    let dir = tempfile::tempdir().unwrap();
    let dom = common::domain::domain();
    let d = dom.id;
    let node = start_node(dir.path(), d, &["--disable-stdout-logs"]);
    let out = run_peer("rosout", d, "", &[], Duration::from_secs(60), |_| {});
    assert!(out["ok"].as_bool().unwrap(), "{out}");
    assert_eq!(out["writers"], 1, "{out}");
    let logs = out["logs"].as_array().unwrap();
    let line = |needle: &str| {
        logs.iter()
            .find(|l| l["msg"].as_str().unwrap().contains(needle))
            .unwrap_or_else(|| panic!("no /rosout line with '{needle}': {out}"))
    };
    let start = line("on domain");
    assert_eq!(start["name"], "wheel_reconfig");
    assert_eq!(start["level"], 20, "INFO");
    let decision = line("wheel_reconfig r = 0.130 m source 0");
    assert_eq!(decision["function"], "wheel_reconfig::ros::node");
    drop(node);
    let log = std::fs::read_to_string(dir.path().join("node.log")).unwrap();
    assert!(log.is_empty(), "--disable-stdout-logs: {log}");

    let dir = tempfile::tempdir().unwrap();
    let _node = start_node(dir.path(), d, &["--disable-rosout-logs"]);
    let out = run_peer("rosout", d, "", &[], Duration::from_secs(60), |_| {});
    assert!(out["ok"].as_bool().unwrap(), "{out}");
    assert_eq!(out["writers"], 0, "{out}");
    assert_eq!(out["logs"], serde_json::json!([]), "{out}");
}

/// ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST: the node still talks to a same-host peer (on
/// loopback); ROS_STATIC_PEERS, which RustDDS cannot honour, is said once at start-up.
#[test]
fn localhost_discovery_range_works_and_static_peers_are_warned_about_once() {
    require_cyclonedds();
    let dir = tempfile::tempdir().unwrap();
    let dom = common::domain::domain();
    let node = start_node_env(
        dir.path(),
        dom.id,
        &[],
        &[
            ("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST"),
            ("ROS_STATIC_PEERS", "192.0.2.77"),
        ],
    );
    let out = run_peer("rosout", dom.id, "", &[], Duration::from_secs(60), |_| {});
    let log = node.log();
    assert!(out["ok"].as_bool().unwrap(), "{out}\n{log}");
    assert_eq!(
        log.matches("ROS_STATIC_PEERS=192.0.2.77 is ignored")
            .count(),
        1,
        "{log}"
    );
    assert!(log.contains("DDS discovery range LOCALHOST"), "{log}");
}

#[test]
fn bad_input_is_rejected_counted_and_good_input_still_works() {
    require_cyclonedds();
    let dir = tempfile::tempdir().unwrap();
    let dom = common::domain::domain();
    let d = dom.id;
    let node = start_node(dir.path(), d, &["-p", "diagnostics_period_s:=0.5"]);
    let out = run_peer("badinput", d, "", &[], Duration::from_secs(60), |_| {});
    let log = node.log();
    assert!(out["ok_first"].as_bool().unwrap(), "{out}\n{log}");
    assert!(
        out["ok_after"].as_bool().unwrap(),
        "good input after bad: {out}\n{log}"
    );
    let diag = &out["diagnostics"];
    let n = |k: &str| diag[k].as_str().unwrap_or("missing").to_string();
    // 5 invalid terrain messages (NaN, negative obstacle, unknown label, confidence 1.5,
    // negative cohesion) + 3 malformed CDR; 3 invalid wheel states.
    assert_eq!(n("terrain_class.malformed"), "3", "{diag}");
    assert_eq!(n("terrain_class.rejected"), "8", "{diag}");
    assert_eq!(n("wheel_state.rejected"), "3", "{diag}");
    assert_eq!(
        n("last_decision.terrain_key"),
        "dry_sand/slope:10",
        "{diag}"
    );
    assert!(n("table.file").ends_with("table.yaml"));
    // After a flood of 2000 invalid messages: still deciding, every delivered one counted.
    assert!(out["ok_flood"].as_bool().unwrap(), "{out}\n{log}");
    let after = &out["after_flood"];
    let rejected: u64 = after["terrain_class.rejected"]
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    println!("terrain_class.rejected after the flood: {rejected}");
    assert!((9..=2008).contains(&rejected), "{after}");
    assert_eq!(after["last_decision.terrain_key"], "dry_sand/slope:20");
}

/// End-to-end latency terrain_class → wheel_reconfig over loopback DDS (run with
/// `--ignored --nocapture`; prints p50/p99, asserts nothing about time).
#[test]
#[ignore]
fn latency_terrain_to_reconfig() {
    require_cyclonedds();
    let dir = tempfile::tempdir().unwrap();
    let dom = common::domain::domain();
    let d = dom.id;
    let _node = start_node(dir.path(), d, &["-p", "dwell_time_s:=0.0"]);
    let out = run_peer(
        "latency",
        d,
        "",
        &[("LATENCY_SAMPLES", "300")],
        Duration::from_secs(120),
        |_| {},
    );
    println!("terrain_class -> wheel_reconfig: {out}");
}

fn rss_kb(pid: u32) -> u64 {
    let s = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    s.lines()
        .find(|l| l.starts_with("VmRSS:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(0)
}

/// Node resident memory under 100 Hz input (LOAD_SECONDS, default 180; `--ignored`).
#[test]
#[ignore]
fn memory_under_100_hz_input() {
    require_cyclonedds();
    let dir = tempfile::tempdir().unwrap();
    let dom = common::domain::domain();
    let d = dom.id;
    let node = start_node(dir.path(), d, &[]);
    let secs = std::env::var("LOAD_SECONDS").unwrap_or_else(|_| "180".into());
    let pid = node.0.id();
    let start = std::sync::Arc::new(std::sync::Mutex::new(0u64));
    let s2 = start.clone();
    let out = run_peer(
        "load",
        d,
        "",
        &[("LOAD_SECONDS", &secs)],
        Duration::from_secs(secs.parse::<u64>().unwrap() + 60),
        move |l| {
            if l == "LOADING" {
                *s2.lock().unwrap() = rss_kb(pid);
            }
        },
    );
    let end = rss_kb(pid);
    println!(
        "RSS start {} kB, end {} kB; {out}",
        start.lock().unwrap(),
        end
    );
}

/// A table miss over DDS: HOLD while simulating off the executor, then SIMULATED with the
/// winner the library's on-demand decision gives; with a budget too small, FALLBACK.
#[test]
fn unknown_soil_is_simulated_on_demand_or_falls_back() {
    use wheel_reconfig::table::{OnDemand, Table, TerrainKind};
    require_cyclonedds();
    let shipped = Path::new(ROOT).join("config/lookup_table.yaml");
    let table = Table::load(&shipped, None).unwrap();
    // The node simulates with the model the table names (the shipped table: the full plant).
    let sim = wheel_reconfig::cli::table::simulator_by_name(&table.model).unwrap();
    let est = Soil {
        name: "estimated:unknown".into(),
        n: 0.9,
        kc: 5000.0,
        kphi: 3.0e6,
        cohesion_pa: 2500.0,
        friction_angle_deg: 35.0,
        shear_modulus_m: 0.015,
        unit_weight_n_m3: 15000.0,
        a0: 0.4,
        a1: 0.1,
        lambda: 1.0,
        kpc: None,
        kpgamma: None,
        source: String::new(),
    };
    assert!(
        table.match_soil(&est).is_none(),
        "the estimate must be a miss"
    );
    let terrain = TerrainKind::Slope { slope_deg: 7.0 };
    let cell = OnDemand::decide(
        sim.as_ref(),
        &table.grid,
        &table.candidates,
        &est,
        terrain,
        &|| false,
    )
    .unwrap();
    let want_r = table.candidates[cell.winner.unwrap()].radius_m;
    for (budget, want_source) in [("30.0", 1u64), ("0.000001", 2)] {
        let dir = tempfile::tempdir().unwrap();
        let dom = common::domain::domain();
        let d = dom.id;
        let sh = shipped.to_str().unwrap().to_string();
        let node = start_node(
            dir.path(),
            d,
            &[
                "-p",
                &format!("simulation_budget_s:={budget}"),
                "-p",
                &format!("table_file:={sh}"),
            ],
        );
        let out = run_peer("ondemand", d, "", &[], Duration::from_secs(90), |_| {});
        let recs = out["reconfigs"].as_array().unwrap();
        let hold = recs.iter().find(|r| r["source"] == 3).expect("HOLD first");
        assert!(
            hold["reason"].as_str().unwrap().contains("simulating"),
            "{hold}"
        );
        // The decision as /diagnostics reports it (a decision that keeps the wheel size is
        // recorded there but not re-sent on wheel_reconfig).
        let diag = &out["diagnostics"];
        let source = diag["last_decision.source"].as_str().unwrap_or("missing");
        let reason = diag["last_decision.reason"].as_str().unwrap_or("");
        let radius: f64 = diag["last_decision.radius_m"]
            .as_str()
            .unwrap_or("nan")
            .parse()
            .unwrap();
        assert_eq!(
            source,
            ["", "SIMULATED", "FALLBACK"][want_source as usize],
            "{out}\n{}",
            node.log()
        );
        if let Some(r) = recs.iter().find(|r| {
            r["source"] == want_source && !r["reason"].as_str().unwrap().starts_with("re-sent")
        }) {
            assert_eq!(r["reason"].as_str().unwrap(), reason);
        }
        if want_source == 1 {
            assert_eq!(
                diag["last_decision.terrain_key"],
                "estimated:unknown/slope:7"
            );
            assert!((radius - want_r).abs() < 1e-4, "{radius} vs {want_r}");
        } else {
            assert!(
                reason.contains("fallback") && reason.contains("time budget"),
                "{reason}"
            );
        }
    }
}
