//! Replay throughput and peak memory: generates a bag of terrain_class at 10 Hz and
//! wheel_state at 50 Hz (10 and 60 minutes), replays each in a fresh process and reports
//! simulated seconds per wall second and the peak RSS (VmHWM from /proc/self/status), which
//! must not grow with the bag's length. Also the plant-step halving check on the replay: the
//! run metrics at `dt` and `dt/2` must agree within 1 %.
//!
//! Beside each replay, the same run's baseline for its I/O: reading every message of the bag,
//! decoding and validating it as the replay does, without controller or plant (its real-time
//! factor and its share of the replay's wall time).
//!
//! The 1-hour bag is also replayed by the release binary without an output bag and with one
//! (the README's rows), three times each, each run between two timings of one rigid-wheel
//! force evaluation (`rigid_forces_scalar`, the unit of the other benches, `benches/common`):
//! its wall time in evaluations, and what that is on a machine where one evaluation takes
//! 2.6 µs (the slower class the performance targets were set on).
//!
//! A folder of 8 bags (2 minutes each) is replayed by the release binary with `--jobs 1` and
//! `--jobs 2` (whole processes, best of three): the speed-up of the folder's parallel replay.
//!
//! `cargo bench --bench replay` (`-- --quick`: the 10-minute bag only; `-- --minutes N`: also
//! an N-minute bag; `-- --folder-only`: only the folder speed-up).

mod common;

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use wheel_reconfig::bag::{BagWriter, QosProfile, WriterOptions};
use wheel_reconfig::control::ControllerParams;
use wheel_reconfig::msgs::{Header, TerrainClass, WheelState, DEFAULT_WHEEL_NAMES};
use wheel_reconfig::plant::RoverConfig;
use wheel_reconfig::replay::run::{replay, ReplayOptions, Topics};
use wheel_reconfig::replay::ReplayConfig;
use wheel_reconfig::table::{SteadyStateSimulator, Table};

const T0: u64 = 1_700_000_000_000_000_000;

/// Terrain every 60 s: dry sand flat, mars simulant 10° up, sandy loam with a 5 cm bump,
/// mars simulant 5° down (so the rover does not climb for an hour).
fn terrain_at(t_s: f64) -> (&'static str, f64, f64) {
    match ((t_s / 60.0) as u64) % 4 {
        0 => ("dry_sand", 0.0, 0.0),
        1 => ("mars_simulant", 10.0, 0.0),
        2 => ("sandy_loam", 0.0, 0.05),
        _ => ("mars_simulant", -5.0, 0.0),
    }
}

fn generate(path: &Path, minutes: u64) {
    let mut w = BagWriter::create(path, WriterOptions::default()).expect("bag");
    let tc = w
        .add_topic_for::<TerrainClass>("/terrain_class", &[QosProfile::reliable(10)])
        .expect("topic");
    let ws = w
        .add_topic_for::<WheelState>("/wheel_state", &[QosProfile::reliable(10)])
        .expect("topic");
    let names: Vec<String> = DEFAULT_WHEEL_NAMES.iter().map(|s| s.to_string()).collect();
    let steps = minutes * 60 * 50;
    for i in 0..=steps {
        let ns = T0 + i * 20_000_000;
        let t = i as f64 / 50.0;
        if i % 5 == 0 {
            let (soil, slope, bump) = terrain_at(t);
            let m = TerrainClass {
                header: Header::at(ns, "base_link"),
                soil: soil.into(),
                confidence: 0.9,
                slope_deg: slope,
                obstacle_height_m: bump,
                ..Default::default()
            };
            w.write(tc, ns, &m).expect("write");
        }
        let m = WheelState {
            header: Header::at(ns, "base_link"),
            name: names.clone(),
            radius_m: vec![0.15; 6],
            width_m: vec![0.2; 6],
            angular_velocity_rad_s: vec![0.7; 6],
            motor_current_a: vec![1.0; 6],
            duty_cycle: vec![50.0; 6],
            actuator_status: vec![WheelState::IDLE; 6],
        };
        w.write(ws, ns, &m).expect("write");
    }
    w.finish().expect("finish");
}

/// Wall seconds to read, decode and validate every message of `bag` (the replay's input I/O).
fn io_only(bag: &Path) -> (f64, u64) {
    use wheel_reconfig::bag::BagReader;
    use wheel_reconfig::msgs::Validate;
    let start = Instant::now();
    let mut r = BagReader::open(bag).expect("bag");
    let mut n = 0u64;
    while let Some(m) = r.next_message().expect("message") {
        let ok = if &*m.topic == "/terrain_class" {
            m.decode::<TerrainClass>().map(|t| t.validate().is_ok())
        } else {
            m.decode::<WheelState>().map(|w| w.validate().is_ok())
        };
        assert!(ok.unwrap_or(false), "bad message in {}", bag.display());
        n += 1;
    }
    (start.elapsed().as_secs_f64(), n)
}

fn vm_hwm_kb() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1).and_then(|v| v.parse().ok()))
        })
        .unwrap_or(0)
}

/// Child mode: replay one bag, print one JSON line.
fn child(bag: &Path, out: &Path, dt: f64) {
    let root = env!("CARGO_MANIFEST_DIR");
    let table = Arc::new(
        Table::load(&Path::new(root).join("config/lookup_table.yaml"), None).expect("table"),
    );
    let opts = ReplayOptions {
        config: ReplayConfig {
            rover: RoverConfig::builtin().expect("rover"),
            params: ControllerParams::default(),
            dt_s: dt,
            tick_hz: 20.0,
            wheel_state_hz: 50.0,
            plant_state_hz: 10.0,
            use_recorded_wheel_state: false,
            initial_radius_m: 0.15,
            contact: wheel_reconfig::physics::ContactModel::Tabulated,
        },
        topics: Topics::default(),
        start_s: None,
        end_s: None,
        out: Some(out.to_path_buf()),
        prefix: "/replay".into(),
        progress: false,
        max_gap_s: None,
    };
    let start = Instant::now();
    let f = replay(bag, table, Box::new(SteadyStateSimulator::default()), &opts).expect("replay");
    let wall = start.elapsed().as_secs_f64();
    let r = &f.report;
    println!(
        "{}",
        serde_json::json!({
            "simulated_s": r.simulated_s, "wall_s": wall, "real_time_factor": r.simulated_s / wall,
            "vm_hwm_mb": vm_hwm_kb() as f64 / 1024.0, "energy_j": r.energy_j,
            "mean_slip": r.mean_slip, "distance_m": r.distance_m, "reconfigurations": r.reconfiguration_count,
            "messages_read": r.messages_read, "messages_written": r.messages_written,
        })
    );
}

fn spawn(bag: &Path, out: &Path, dt: f64) -> serde_json::Value {
    let exe = std::env::current_exe().expect("exe");
    let o = std::process::Command::new(exe)
        .args([
            "--child",
            bag.to_str().unwrap_or(""),
            out.to_str().unwrap_or(""),
        ])
        .arg(dt.to_string())
        .output()
        .expect("child");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("json")
}

/// Best-of-three wall seconds of `replay FOLDER --jobs N` by the release binary.
fn folder_wall(folder: &Path, jobs: usize) -> f64 {
    let exe = env!("CARGO_BIN_EXE_wheel-reconfig");
    (0..3)
        .map(|_| {
            let start = Instant::now();
            let o = std::process::Command::new(exe)
                .arg("replay")
                .arg(folder)
                .args(["--jobs", &jobs.to_string()])
                .output()
                .expect("replay");
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// `replay BAG` by the release binary without an output bag, then with one (`out`, written
/// on the replay's second thread), three runs each, each between two baselines.
fn binary_replay(bag: &Path, out: &Path, simulated_s: f64) {
    let exe = env!("CARGO_BIN_EXE_wheel-reconfig");
    for with_out in [false, true] {
        for _ in 0..3 {
            let _ = std::fs::remove_file(out);
            let mut cmd = std::process::Command::new(exe);
            cmd.arg("replay").arg(bag);
            if with_out {
                cmd.arg("--out").arg(out);
            }
            let before = common::unit_s(7, 20_000);
            let start = Instant::now();
            let o = cmd.output().expect("replay");
            let wall = start.elapsed().as_secs_f64();
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            let base = 0.5 * (before + common::unit_s(7, 20_000));
            let evaluations = wall / base;
            println!(
                "replay {} {}: {wall:.2} s ({:.0}x real time) = {evaluations:.0} evaluations \
                 (baseline {:.3} µs); at 2.6 µs per evaluation: {:.0}x",
                bag.display(),
                if with_out {
                    "with an output bag"
                } else {
                    "without an output bag"
                },
                simulated_s / wall,
                base * 1e6,
                simulated_s / (evaluations * 2.6e-6)
            );
        }
    }
    let _ = std::fs::remove_file(out);
}

/// 8 bags of 2 minutes in one folder, replayed on 1 and on 2 cores.
fn folder_speedup(dir: &Path) {
    let folder = dir.join("folder8");
    std::fs::create_dir_all(&folder).expect("dir");
    for i in 0..8 {
        let bag = folder.join(format!("bag_{i}.mcap"));
        if !bag.exists() {
            generate(&bag, 2);
        }
    }
    let one = folder_wall(&folder, 1);
    let two = folder_wall(&folder, 2);
    println!(
        "folder of 8 bags x 2 min: --jobs 1 {one:.2} s, --jobs 2 {two:.2} s: {:.2}x faster on 2 cores \
         ({} cores available)",
        one / two,
        std::thread::available_parallelism().map_or(0, |n| n.get())
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) == Some("--child") {
        let dt = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(0.005);
        child(Path::new(&args[2]), Path::new(&args[3]), dt);
        return;
    }
    let quick = args.iter().any(|a| a == "--quick");
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/bench-replay");
    std::fs::create_dir_all(&dir).expect("dir");
    if args.iter().any(|a| a == "--folder-only") {
        folder_speedup(&dir);
        return;
    }
    // `-- --minutes N` adds a bag of N minutes (memory growth check).
    let extra: Option<u64> = args
        .iter()
        .position(|a| a == "--minutes")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok());
    let mut lengths: Vec<u64> = if quick { vec![10] } else { vec![10, 60] };
    lengths.extend(extra);
    let mut results = Vec::new();
    for &min in &lengths {
        let bag = dir.join(format!("bench_{min}min.mcap"));
        if !bag.exists() {
            generate(&bag, min);
        }
        let r = spawn(&bag, &dir.join(format!("out_{min}min.mcap")), 0.005);
        println!("replay {min:>2} min bag, dt 5 ms: {r}");
        let (io_s, n) = io_only(&bag);
        let replay_s = r["wall_s"].as_f64().unwrap_or(f64::NAN);
        println!(
            "  same-run baseline, read + decode + validate only: {n} messages in {io_s:.3} s \
             ({:.0}x real time, {:.0} messages/s; {:.1} % of the replay's wall time)",
            min as f64 * 60.0 / io_s,
            n as f64 / io_s,
            100.0 * io_s / replay_s
        );
        results.push((min, r));
    }
    if !quick {
        binary_replay(
            &dir.join("bench_60min.mcap"),
            &dir.join("out_binary.mcap"),
            3600.0,
        );
    }
    let base = &results[0].1;
    let half = spawn(
        &dir.join("bench_10min.mcap"),
        &dir.join("out_half.mcap"),
        0.0025,
    );
    println!("replay 10 min bag, dt 2.5 ms: {half}");
    for k in ["energy_j", "mean_slip", "distance_m"] {
        let (a, b) = (
            base[k].as_f64().unwrap_or(0.0),
            half[k].as_f64().unwrap_or(0.0),
        );
        println!(
            "halving check {k}: {a:.4} vs {b:.4} ({:+.3} %)",
            100.0 * (a - b) / b
        );
    }
    folder_speedup(&dir);
}
