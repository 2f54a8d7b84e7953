//! `wheel-reconfig node`: the onboard ROS 2 node. Parameters come from ROS 2 parameter files
//! and `--ros-args` (rcl's forms, see [`crate::ros::names`]); `--check` loads exactly what
//! the node would (parameters, names, the table and its fingerprint), prints it and exits.

use std::path::PathBuf;

use anyhow::Context as _;
use serde_json::json;

use crate::ros::params::{self, InputQos, NodeConfig, PARAMETERS};
use crate::table::Table;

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
    /// -r __ns:=/rover -r __node:=name [--]` (several sections; flags after `--` are ours).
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

fn describe(cfg: &NodeConfig, table: &Table) -> serde_json::Value {
    let c = &cfg.controller;
    let parameters: serde_json::Map<String, serde_json::Value> = PARAMETERS
        .iter()
        .map(|p| {
            let v = serde_json::to_value((p.get)(cfg).to_yaml()).unwrap_or_default();
            (p.name.to_string(), v)
        })
        .collect();
    json!({
        "parameters": parameters,
        "warnings": cfg.warnings,
        "use_sim_time": cfg.use_sim_time,
        "enclave": cfg.ros.enclave,
        "log_levels": cfg.ros.log_levels,
        "disable_rosout": cfg.ros.disable_rosout,
        "disable_stdout": cfg.ros.disable_stdout,
        "table": {
            "origin": cfg.table_origin(),
            "fingerprint": table.fingerprint,
            "model": table.model,
            "cells": table.cells.len(),
        },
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
        "table_file": cfg.table_origin(),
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

/// Our own flags that came after a `--` closing `--ros-args` (clap saw them as ROS tokens).
fn own_flags(args: &Args, rest: &[String]) -> anyhow::Result<Args> {
    use clap::{Args as _, FromArgMatches as _};
    let cmd = Args::augment_args(clap::Command::new("wheel-reconfig node"));
    let m = cmd
        .try_get_matches_from(std::iter::once("node".to_string()).chain(rest.iter().cloned()))
        .context("arguments after the '--' that closes --ros-args")?;
    let more = Args::from_arg_matches(&m)?;
    if !more.ros_args.is_empty() {
        anyhow::bail!("unexpected argument(s) {:?} after '--'", more.ros_args);
    }
    let mut params_file = args.params_file.clone();
    params_file.extend(more.params_file);
    Ok(Args {
        params_file,
        check: args.check || more.check,
        json: args.json || more.json,
        ros_args: Vec::new(),
    })
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let (ros, rest) = params::split_args(&args.ros_args)?;
    let args = &own_flags(args, &rest)?;
    let domain = std::env::var("ROS_DOMAIN_ID").ok();
    let mut cfg = params::load(&args.params_file, &ros, domain.as_deref())?;
    if args.check {
        // The table exactly as the node loads it: a missing file or a wrong fingerprint
        // fails here as it would there.
        let table = cfg.load_table_and_motor().with_context(|| {
            format!(
                "loading the table (parameter table_file = {})",
                cfg.table_origin()
            )
        })?;
        for w in &cfg.warnings {
            eprintln!("warning: {w}");
        }
        let d = describe(&cfg, &table);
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
    super::output::init_ros_logging(&ros, &cfg.node_name)?;
    for w in &cfg.warnings {
        tracing::warn!("{w}");
    }
    crate::ros::node::run(cfg)
}
