//! `wheel-reconfig record`: record the node's and plant's topics (or `--all` known types)
//! over DDS into a rosbag2 MCAP file or a bag folder split by size/duration, finished cleanly
//! on SIGINT/SIGTERM or after `--duration`.

use std::path::PathBuf;

use crate::ros::params;
use crate::ros::record::{self, RecordConfig};

/// Longest `--duration`, s (30 days).
pub const MAX_DURATION_S: f64 = 30.0 * 86_400.0;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output: a `.mcap` file, or a rosbag2 bag folder (any other name, or with
    /// `--max-bag-size`/`--max-bag-duration`): `<out>/<out>_0.mcap`, … and `metadata.yaml`.
    #[arg(long)]
    pub out: PathBuf,
    /// Also record every discovered topic whose type is defined by this build (msg/ and
    /// the standard types it knows) or by a `--msg-dir`.
    #[arg(long)]
    pub all: bool,
    /// A `.msg` package folder (`DIR/msg/*.msg`) or a folder of them, for `--all`;
    /// repeatable.
    #[arg(long = "msg-dir")]
    pub msg_dir: Vec<PathBuf>,
    /// Start the next file of the bag folder before its message data passes this many bytes.
    #[arg(long = "max-bag-size")]
    pub max_bag_size: Option<u64>,
    /// Start the next file of the bag folder when a file spans this many seconds.
    #[arg(long = "max-bag-duration")]
    pub max_bag_duration: Option<f64>,
    /// Topics as NAME[:TYPE] (default: terrain_class wheel_state wheel_reconfig pwm_setpoint
    /// /diagnostics /clock, relative names in the namespace).
    #[arg(long, num_args = 1.., value_delimiter = ',')]
    pub topics: Vec<String>,
    /// Stop after this many seconds.
    #[arg(long)]
    pub duration: Option<f64>,
    /// Best-effort readers (ROS sensor-data QoS) for all topics but wheel_reconfig: needed
    /// when a publisher is best effort (e.g. the node's qos.pwm_setpoint: sensor_data).
    #[arg(long = "best-effort")]
    pub best_effort: bool,
    /// Print a summary as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// ROS arguments: `--ros-args -r __ns:=/rover -r from:=to`.
    #[arg(long = "ros-args", num_args = 0.., allow_hyphen_values = true, value_name = "ROS_ARGS")]
    pub ros_args: Option<Vec<String>>,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    if let Some(d) = args.duration {
        anyhow::ensure!(
            d.is_finite() && d > 0.0 && d <= MAX_DURATION_S,
            "--duration {d:.6e}: must be a number of seconds greater than 0 and at most \
             {MAX_DURATION_S:.0} (30 days); for an open-ended recording leave it out and stop \
             with Ctrl-C"
        );
    }
    if let Some(d) = args.max_bag_duration {
        anyhow::ensure!(
            d.is_finite() && d > 0.0 && d <= MAX_DURATION_S,
            "--max-bag-duration {d:.6e}: must be a number of seconds greater than 0 and at \
             most {MAX_DURATION_S:.0}"
        );
    }
    anyhow::ensure!(
        args.max_bag_size != Some(0),
        "--max-bag-size 0: must be a number of bytes greater than 0"
    );
    anyhow::ensure!(
        args.msg_dir.is_empty() || args.all,
        "--msg-dir only says which types --all records; add --all"
    );
    let split = args.max_bag_size.is_some() || args.max_bag_duration.is_some();
    let is_mcap = args.out.extension().is_some_and(|e| e == "mcap");
    anyhow::ensure!(
        !(split && is_mcap),
        "--out {}: a split recording is a bag folder; give a folder name without .mcap",
        args.out.display()
    );
    let tokens = args.ros_args.clone().unwrap_or_default();
    let ros = params::parse_ros_args(&tokens)?;
    let domain = std::env::var("ROS_DOMAIN_ID").ok();
    let mut cfg = RecordConfig::new(
        args.out.clone(),
        &args.topics,
        &ros,
        domain.as_deref(),
        args.duration,
        args.all,
    )?;
    cfg.best_effort = args.best_effort;
    cfg.msg_dirs = args.msg_dir.clone();
    cfg.folder = split || !is_mcap;
    cfg.split = crate::bag::SplitLimits {
        max_bytes: args.max_bag_size,
        max_duration_ns: args.max_bag_duration.map(|d| (d * 1e9).round() as u64),
    };
    super::output::init_ros_logging(&ros, &cfg.node_name)?;
    let report = record::run(cfg)?;
    if args.json {
        let messages: serde_json::Map<String, serde_json::Value> = report
            .messages
            .iter()
            .map(|(t, n)| (t.clone(), serde_json::json!(n)))
            .collect();
        crate::cli::output::print_json(&serde_json::json!({
            "out": report.out,
            "messages": messages,
            "duration_s": report.duration_s,
            "stopped_by": report.stopped_by,
            "read_errors": report.read_errors,
            "files": report.files,
        }))?;
    } else {
        for (t, n) in &report.messages {
            eprintln!("{t}: {n} messages");
        }
        eprintln!("wrote {} ({})", report.out.display(), report.stopped_by);
    }
    Ok(())
}
