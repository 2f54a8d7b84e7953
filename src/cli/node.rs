//! `wheel-reconfig node`: the onboard ROS 2 node (SPEC §3). Parameters come from ROS 2
//! parameter files and `--ros-args`; `--check` prints the resolved configuration and exits.

use std::path::PathBuf;

use anyhow::Context as _;
use serde_json::json;

use crate::ros::params::{self, InputQos, NodeConfig};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// ROS 2 parameter file(s) (`wheel_reconfig: ros__parameters: …`), applied in order
    /// before `--ros-args`.
    #[arg(long = "params-file", value_name = "FILE")]
    pub params_file: Vec<PathBuf>,
    /// Resolve parameters, names and QoS, print them and exit (no DDS).
    #[arg(long)]
    pub check: bool,
    /// With --check: print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// ROS arguments: `--ros-args -p name:=value -r from:=to --params-file F
    /// -r __ns:=/rover -r __node:=name`.
    #[arg(
        trailing_var_arg = true,
        allow_hyphen_values = true,
        value_name = "ROS_ARGS"
    )]
    pub ros_args: Vec<String>,
}

fn qos_name(q: InputQos) -> &'static str {
    match q {
        InputQos::Reliable => "reliable",
        InputQos::SensorData => "sensor_data",
    }
}

fn describe(cfg: &NodeConfig) -> serde_json::Value {
    let c = &cfg.controller;
    json!({
        "node": cfg.node_name,
        "namespace": cfg.namespace,
        "domain_id": cfg.domain_id,
        "ros_distro": ros2_client::COMPILED_ROS_DISTRO.as_str(),
        "topics": {
            "terrain_class": cfg.topics.terrain_class,
            "wheel_state": cfg.topics.wheel_state,
            "wheel_reconfig": cfg.topics.wheel_reconfig,
            "pwm_setpoint": cfg.topics.pwm_setpoint,
            "diagnostics": cfg.topics.diagnostics,
        },
        "dds_topics": {
            "terrain_class": format!("rt{}", cfg.topics.terrain_class),
            "wheel_reconfig": format!("rt{}", cfg.topics.wheel_reconfig),
        },
        "table_file": cfg.table_file,
        "wheel_names": c.wheel_names,
        "confidence_threshold": c.confidence_threshold,
        "dwell_time_s": c.dwell_time_s,
        "hysteresis": c.hysteresis,
        "terrain_timeout_s": c.terrain_timeout_s,
        "wheel_state_timeout_s": c.wheel_state_timeout_s,
        "target_speed_m_s": c.target_speed_m_s,
        "wheel_load_n": c.wheel_load_n,
        "pwm_rate_hz": cfg.pwm_rate_hz,
        "simulation_budget_s": cfg.simulation_budget_s,
        "pi_kp": c.pi.kp,
        "pi_ki": c.pi.ki,
        "motor_stall_torque_nm": c.motor.stall_torque_nm,
        "qos": {
            "terrain_class": qos_name(cfg.terrain_qos),
            "wheel_state": qos_name(cfg.wheel_state_qos),
            "pwm_setpoint": qos_name(cfg.pwm_qos),
            "depth": cfg.qos_depth,
            "wheel_reconfig": crate::ros::interface::WHEEL_RECONFIG.qos.to_string(),
        },
    })
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let ros = params::parse_ros_args(&args.ros_args)?;
    let domain = std::env::var("ROS_DOMAIN_ID").ok();
    let cfg = params::load(&args.params_file, &ros, domain.as_deref())?;
    if args.check {
        let d = describe(&cfg);
        if args.json {
            crate::cli::output::print_json(&d)?;
        } else {
            println!(
                "{}",
                serde_json::to_string_pretty(&d).context("formatting")?
            );
        }
        return Ok(());
    }
    super::output::init_logging(
        &ros.log_levels,
        &cfg.node_name,
        !ros.disable_stdout,
        !ros.disable_rosout,
    )?;
    crate::ros::node::run(cfg)
}
