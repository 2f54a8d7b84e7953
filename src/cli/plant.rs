//! `wheel-reconfig plant`: the HIL plant node standing in for the rover hardware.

use std::path::PathBuf;

use crate::ros::params;
use crate::ros::plant_node::{self, PlantNodeConfig};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Course file (segments with profile and soil).
    #[arg(long, default_value = "config/courses/sand_to_loam_hill.yaml")]
    pub course: PathBuf,
    /// Rover configuration file (default: the built-in config/rover.yaml).
    #[arg(long)]
    pub rover: Option<PathBuf>,
    /// Simulated seconds per wall second (1 = real time).
    #[arg(long, default_value_t = 1.0)]
    pub rate: f64,
    /// Plant step, s.
    #[arg(long, default_value_t = 0.002)]
    pub dt: f64,
    /// Rolling contact: exact (the quadrature; plenty of real-time margin at --rate 1) or
    /// tabulated (its interpolated table, ≈ 3× faster, for high --rate); docs/contact_model.md.
    #[arg(long, default_value = "exact")]
    pub contact: crate::physics::ContactModel,
    /// Initial wheel radius, m.
    #[arg(long, default_value_t = 0.15)]
    pub radius: f64,
    /// Probability of a wrong soil label per terrain_class message (0-1).
    #[arg(long = "label-noise", default_value_t = 0.0)]
    pub label_noise: f64,
    /// Seed of the label-noise generator.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Confidence sent with each label (0-1).
    #[arg(long, default_value_t = 0.9)]
    pub confidence: f32,
    /// Publish rosgraph_msgs/Clock on /clock (simulated time).
    #[arg(long)]
    pub clock: bool,
    /// /clock rate, Hz of simulated time.
    #[arg(long = "clock-rate", default_value_t = 100.0)]
    pub clock_rate: f64,
    /// wheel_state rate, Hz of simulated time.
    #[arg(long = "state-rate", default_value_t = 50.0)]
    pub state_rate: f64,
    /// terrain_class rate, Hz of simulated time.
    #[arg(long = "terrain-rate", default_value_t = 10.0)]
    pub terrain_rate: f64,
    /// Obstacles this far ahead of the front wheel are reported, m.
    #[arg(long, default_value_t = 0.5)]
    pub lookahead: f64,
    /// Stop after this much simulated time, s.
    #[arg(long)]
    pub duration: Option<f64>,
    /// Inject a wheel-actuator fault from this plant time, s.
    #[arg(long = "fault-at")]
    pub fault_at: Option<f64>,
    /// Clear the injected fault after this long, s (default: never).
    #[arg(long = "fault-for", requires = "fault_at")]
    pub fault_for: Option<f64>,
    /// Status line period, wall seconds.
    #[arg(long = "status-period", default_value_t = 5.0)]
    pub status_period: f64,
    /// Wheel names, comma-separated; each says its position (contains one of front, middle,
    /// rear; default front_left, middle_left, rear_left, front_right, middle_right, rear_right).
    #[arg(long = "wheel-names", value_delimiter = ',')]
    pub wheel_names: Option<Vec<String>>,
    /// pwm_setpoint subscription QoS: reliable or sensor_data (match the node's
    /// qos.pwm_setpoint).
    #[arg(long = "pwm-qos", default_value = "reliable", value_parser = ["reliable", "sensor_data"])]
    pub pwm_qos: String,
    /// Print the final report as one JSON object on stdout.
    #[arg(long)]
    pub json: bool,
    /// ROS arguments: `--ros-args -r __ns:=/rover -r __node:=name -r from:=to`.
    #[arg(
        trailing_var_arg = true,
        allow_hyphen_values = true,
        value_name = "ROS_ARGS"
    )]
    pub ros_args: Vec<String>,
}

pub fn run(args: &Args) -> anyhow::Result<()> {
    let ros = params::parse_ros_args(&args.ros_args)?;
    let domain = std::env::var("ROS_DOMAIN_ID").ok();
    let mut cfg = PlantNodeConfig::new(args.course.clone(), &ros, domain.as_deref())?;
    cfg.rover = args.rover.clone();
    cfg.rate = args.rate;
    cfg.dt_s = args.dt;
    cfg.contact = args.contact;
    cfg.radius_m = args.radius;
    cfg.label_noise = args.label_noise;
    cfg.seed = args.seed;
    cfg.confidence = args.confidence;
    cfg.clock = args.clock;
    cfg.clock_rate_hz = args.clock_rate;
    cfg.wheel_state_rate_hz = args.state_rate;
    cfg.terrain_rate_hz = args.terrain_rate;
    cfg.lookahead_m = args.lookahead;
    cfg.duration_s = args.duration;
    cfg.status_period_s = args.status_period;
    cfg.fault_at_s = args.fault_at;
    cfg.fault_for_s = args.fault_for;
    if args.pwm_qos == "sensor_data" {
        cfg.pwm_qos = params::InputQos::SensorData;
    }
    if let Some(n) = &args.wheel_names {
        cfg.wheel_names = n.clone();
    }
    cfg.validate()?;
    super::output::init_ros_logging(&ros, &cfg.node_name)?;
    let report = plant_node::run(cfg)?;
    if args.json {
        crate::cli::output::print_json(&report)?;
    } else {
        eprintln!(
            "plant stopped ({}): {:.1} s simulated in {:.1} s, distance {:.2} m",
            report.stopped_by, report.sim_time_s, report.wall_time_s, report.distance_m
        );
    }
    Ok(())
}
