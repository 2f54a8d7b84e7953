//! HIL plant node: the rocker-bogie plant (thesis 4.4–4.5) stands in for the rover.
//! It runs in real time (or `rate` times it) on a course, applies `wheel_reconfig` through
//! the wheel actuator and `pwm_setpoint` as motor duties, and publishes `wheel_state`,
//! ground-truth `terrain_class` (optional label noise) and optionally `/clock`.
//!
//! Time: the plant's simulated time `t` maps to stamps `start_wall + t` (so `/clock` and all
//! header stamps advance `rate` times faster than the wall clock); publishing rates are in
//! simulated time.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use anyhow::{anyhow, Context as _};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use ros2_client::Publisher;
use serde::Serialize;

use super::names::NodeNames;
use super::params::{self, InputQos, RosArgs};
use super::{dds, interface, qos};
use crate::error::{Error, Result};
use crate::msgs::{
    Clock, Header, PwmSetpoint, RosMessage, TerrainClass, Time, Validate, WheelReconfig,
    WheelState, DEFAULT_WHEEL_NAMES,
};
use crate::physics::{ContactModel, Soil};
use crate::plant::io::WheelMap;
use crate::plant::terrain::CourseSpec;
use crate::plant::{ActuatorStatus, Drive, Plant, RoverConfig, Setup, Start, Terrain};

/// Absolute topic names of the plant.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct PlantTopics {
    pub wheel_state: String,
    pub terrain_class: String,
    pub wheel_reconfig: String,
    pub pwm_setpoint: String,
    pub clock: String,
}

/// Everything the plant node needs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlantNodeConfig {
    pub node_name: String,
    pub namespace: String,
    pub domain_id: u16,
    pub course: PathBuf,
    pub rover: Option<PathBuf>,
    /// Simulated seconds per wall second.
    pub rate: f64,
    pub dt_s: f64,
    /// Rolling contact (docs/contact_model.md).
    pub contact: ContactModel,
    /// Initial wheel radius, m.
    pub radius_m: f64,
    /// Probability of a wrong soil label per `terrain_class` message.
    pub label_noise: f64,
    pub seed: u64,
    /// Confidence sent with every label.
    pub confidence: f32,
    pub clock: bool,
    /// `/clock` rate, Hz of simulated time (at most one per 10 ms wall tick).
    pub clock_rate_hz: f64,
    pub wheel_state_rate_hz: f64,
    pub terrain_rate_hz: f64,
    /// An obstacle this far ahead of the front wheel is reported, m.
    pub lookahead_m: f64,
    /// Stop after this much simulated time, s.
    pub duration_s: Option<f64>,
    /// Status line period, wall seconds.
    pub status_period_s: f64,
    /// Actuator fault injection: faulted from this plant time (s) …
    pub fault_at_s: Option<f64>,
    /// … for this long (s; `None`: until the end).
    pub fault_for_s: Option<f64>,
    pub frame_id: String,
    pub wheel_names: Vec<String>,
    /// `pwm_setpoint` subscription: match the node's `qos.pwm_setpoint` (a reliable reader
    /// ignores a best-effort writer, docs/dds_platform_notes.md).
    #[serde(skip)]
    pub pwm_qos: InputQos,
    pub topics: PlantTopics,
}

fn cfg_err(what: &str, msg: String) -> Error {
    Error::Config {
        file: PathBuf::from(what),
        line: None,
        msg,
    }
}

impl PlantNodeConfig {
    /// Defaults for a course; names from `--ros-args` (`-r __ns:=… -r __node:=… -r from:=to`),
    /// the domain from the `ROS_DOMAIN_ID` value.
    pub fn new(course: PathBuf, ros: &RosArgs, domain: Option<&str>) -> Result<PlantNodeConfig> {
        if let Some((name, _)) = ros.params.first() {
            return Err(cfg_err(
                "--ros-args",
                format!("-p {name}: the plant takes its settings as command-line flags"),
            ));
        }
        if !ros.params_files.is_empty() {
            return Err(cfg_err(
                "--ros-args",
                "--params-file: the plant takes its settings as command-line flags".into(),
            ));
        }
        let names = NodeNames::new(ros, "wheel_plant")?;
        Ok(PlantNodeConfig {
            topics: PlantTopics {
                wheel_state: names.topic(interface::WHEEL_STATE.name)?,
                terrain_class: names.topic(interface::TERRAIN_CLASS.name)?,
                wheel_reconfig: names.topic(interface::WHEEL_RECONFIG.name)?,
                pwm_setpoint: names.topic(interface::PWM_SETPOINT.name)?,
                clock: names.topic(interface::CLOCK.name)?,
            },
            node_name: names.node_name,
            namespace: names.namespace,
            domain_id: params::domain_id_from(domain)?,
            course,
            rover: None,
            rate: 1.0,
            dt_s: 0.002,
            contact: ContactModel::Exact,
            radius_m: 0.15,
            label_noise: 0.0,
            seed: 1,
            confidence: 0.9,
            clock: false,
            clock_rate_hz: 100.0,
            wheel_state_rate_hz: 50.0,
            terrain_rate_hz: 10.0,
            lookahead_m: 0.5,
            duration_s: None,
            status_period_s: 5.0,
            fault_at_s: None,
            fault_for_s: None,
            frame_id: "base_link".into(),
            wheel_names: DEFAULT_WHEEL_NAMES.iter().map(|s| s.to_string()).collect(),
            pwm_qos: InputQos::Reliable,
        })
    }

    /// Range checks, each naming its flag.
    pub fn validate(&self) -> Result<()> {
        let check = |flag: &str, v: f64, lo: f64, hi: f64| -> Result<()> {
            if v.is_finite() && v >= lo && v <= hi {
                Ok(())
            } else {
                Err(cfg_err(flag, format!("{v} is outside {lo}..={hi}")))
            }
        };
        check("--rate", self.rate, 0.01, 1000.0)?;
        check("--label-noise", self.label_noise, 0.0, 1.0)?;
        check("--confidence", f64::from(self.confidence), 0.0, 1.0)?;
        check("--state-rate", self.wheel_state_rate_hz, 0.1, 1000.0)?;
        check("--terrain-rate", self.terrain_rate_hz, 0.1, 1000.0)?;
        check("--clock-rate", self.clock_rate_hz, 0.1, 1000.0)?;
        check("--lookahead", self.lookahead_m, 0.0, 10.0)?;
        check("--status-period", self.status_period_s, 0.1, 3600.0)?;
        if let Some(d) = self.duration_s {
            check("--duration", d, 1e-3, 1e7)?;
        }
        if let Some(t) = self.fault_at_s {
            check("--fault-at", t, 0.0, 1e7)?;
        }
        if let Some(t) = self.fault_for_s {
            check("--fault-for", t, 1e-3, 1e7)?;
        }
        // The wheel-name rule of the rover adapter (crate::plant::io).
        WheelMap::new("--wheel-names", &self.wheel_names)?;
        Ok(())
    }
}

/// Ground truth of a course: soil, declared slope and obstacles by x.
#[derive(Debug, Clone)]
pub struct GroundTruth {
    /// (start, end, slope_deg or None for a geometric slope, bump height or 0).
    segments: Vec<(f64, f64, Option<f64>, f64)>,
}

impl GroundTruth {
    /// Reads the declared profiles of a course file (`slope:DEG`, `bump:H[:L]`, `flat`;
    /// `points:` profiles use the ground's own slope).
    pub fn from_course_file(path: &Path) -> Result<GroundTruth> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let spec: CourseSpec =
            serde_yaml::from_str(&text).map_err(|e| Error::yaml_in(path, &text, &e))?;
        let mut segments = Vec::new();
        for s in &spec.segments {
            let p = s.profile.trim();
            let num = |t: Option<&str>| t.and_then(|v| v.trim().parse::<f64>().ok());
            let mut parts = p.split(':').skip(1);
            let (slope, bump) = if p == "flat" {
                (Some(0.0), 0.0)
            } else if p.starts_with("slope:") {
                (num(parts.next()), 0.0)
            } else if p.starts_with("bump:") {
                (Some(0.0), num(parts.next()).unwrap_or(0.0))
            } else {
                (None, 0.0)
            };
            segments.push((s.start_m, s.end_m, slope, bump));
        }
        Ok(GroundTruth { segments })
    }

    /// Slope at x (deg, uphill positive) and the highest obstacle within [x, x + ahead].
    pub fn at(&self, terrain: &Terrain, x: f64, ahead: f64) -> (f64, f64) {
        let seg = self.segments.iter().find(|s| x >= s.0 && x < s.1);
        let slope = match seg.and_then(|s| s.2) {
            Some(d) => d,
            None if seg.is_some() => terrain.slope_rad(x).to_degrees(),
            None => 0.0,
        };
        let obstacle = self
            .segments
            .iter()
            .filter(|s| s.3 > 0.0 && s.0 <= x + ahead && s.1 > x)
            .map(|s| s.3)
            .fold(0.0, f64::max);
        (slope, obstacle)
    }
}

/// Counters reported on the status line and in the final JSON.
#[derive(Debug, Default, Clone, Serialize)]
pub struct PlantCounters {
    pub wheel_reconfig_applied: u64,
    pub wheel_reconfig_rejected: u64,
    pub pwm_applied: u64,
    pub pwm_rejected: u64,
    pub malformed: u64,
    pub wheel_state_published: u64,
    /// Header stamp of the last `wheel_state` published, ns (0: none yet).
    pub last_wheel_state_stamp_ns: u64,
    pub terrain_class_published: u64,
    pub wrong_labels: u64,
    pub publish_errors: u64,
    pub last_rejection: String,
}

/// Final report of a plant run.
#[derive(Debug, Clone, Serialize)]
pub struct PlantReport {
    pub sim_time_s: f64,
    pub wall_time_s: f64,
    pub distance_m: f64,
    pub mean_speed_mps: f64,
    pub mean_slip: [f64; 3],
    pub energy_j: f64,
    pub stuck: bool,
    pub final_radius_m: f64,
    pub final_x_m: f64,
    pub stopped_by: String,
    pub counters: PlantCounters,
}

/// The plant side of the loop without DDS: applies commands and makes messages.
pub struct HilPlant {
    plant: Plant,
    truth: GroundTruth,
    cfg: PlantNodeConfig,
    rng: ChaCha8Rng,
    labels: Vec<String>,
    wheels: WheelMap,
    start_ns: u64,
    pub counters: PlantCounters,
}

impl HilPlant {
    pub fn new(cfg: PlantNodeConfig, start_ns: u64) -> Result<HilPlant> {
        cfg.validate()?;
        let wheels = WheelMap::new("--wheel-names", &cfg.wheel_names)?;
        let rover = match &cfg.rover {
            Some(p) => RoverConfig::from_file(p)?,
            None => RoverConfig::builtin()?,
        };
        let terrain = Terrain::from_course_file(&cfg.course)?;
        let truth = GroundTruth::from_course_file(&cfg.course)?;
        let setup = Setup {
            radius_m: cfg.radius_m,
            width_m: None,
            dt_s: cfg.dt_s,
            start: Start::Rest,
            drive: Drive::Duty(0.0),
        };
        let plant = Plant::with_contact(rover, terrain, setup, cfg.contact)?;
        let labels = Soil::builtin_names()
            .into_iter()
            .map(str::to_string)
            .collect();
        Ok(HilPlant {
            plant,
            truth,
            rng: ChaCha8Rng::seed_from_u64(cfg.seed),
            cfg,
            labels,
            wheels,
            start_ns,
            counters: PlantCounters::default(),
        })
    }

    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// Header stamp of the current simulated time.
    pub fn stamp_ns(&self) -> u64 {
        self.start_ns
            .saturating_add((self.plant.time_s() * 1e9).round().max(0.0) as u64)
    }

    /// Counts are kept by the caller; the first 20 rejections are logged, then every 100th
    /// (a flood of bad commands must not flood the log).
    fn reject(&mut self, why: String) {
        let n = self.counters.wheel_reconfig_rejected
            + self.counters.pwm_rejected
            + self.counters.malformed;
        if n <= 20 || n.is_multiple_of(100) {
            tracing::warn!("{why} ({n} rejected so far)");
        }
        self.counters.last_rejection = why;
    }

    /// Applies a `wheel_reconfig`: one radius for every wheel (the planar model), within the
    /// actuator's range; otherwise rejected, counted and logged.
    pub fn on_reconfig(&mut self, msg: &WheelReconfig) {
        let topic = &self.cfg.topics.wheel_reconfig;
        let checked = msg.validate().map_err(|e| e.to_string()).and_then(|_| {
            let first = msg
                .radius_m
                .first()
                .copied()
                .ok_or_else(|| "radius_m is empty".to_string())?;
            if msg.radius_m.iter().any(|r| (r - first).abs() > 1e-9) {
                return Err(format!(
                    "radius_m differs between wheels ({:?}); the plant applies one radius",
                    msg.radius_m
                ));
            }
            self.plant.command_wheel(first).map_err(|e| e.to_string())?;
            Ok(first)
        });
        match checked {
            Ok(r) => {
                self.counters.wheel_reconfig_applied += 1;
                tracing::info!("{topic}: actuator target r = {r:.4} m ({})", msg.reason);
            }
            Err(e) => {
                self.counters.wheel_reconfig_rejected += 1;
                self.reject(format!("{topic}: rejected: {e}"));
            }
        }
    }

    /// Applies a `pwm_setpoint` by the adapter's duty rule ([`WheelMap::duties`]): each
    /// modelled wheel gets the mean duty of its pair; a bad setpoint is rejected whole.
    pub fn on_pwm(&mut self, msg: &PwmSetpoint) {
        let topic = self.cfg.topics.pwm_setpoint.clone();
        let applied = self
            .wheels
            .duties(msg, self.plant.duty())
            .and_then(|d| self.plant.set_duty(d).map_err(|e| e.to_string()));
        match applied {
            Ok(()) => self.counters.pwm_applied += 1,
            Err(e) => {
                self.counters.pwm_rejected += 1;
                self.reject(format!("{topic}: rejected: {e}"));
            }
        }
    }

    /// Advances one plant step, applying the fault schedule (`fault_at_s`, `fault_for_s`).
    pub fn step(&mut self) -> Result<()> {
        self.plant.step()?;
        if let Some(at) = self.cfg.fault_at_s {
            let t = self.plant.time_s();
            let end = self.cfg.fault_for_s.map_or(f64::INFINITY, |d| at + d);
            let faulted = t >= at && t < end;
            if faulted != (self.plant.actuator().status() == ActuatorStatus::Fault) {
                self.plant.set_actuator_fault(faulted);
                tracing::warn!(
                    "plant t = {t:.2} s: wheel actuator {}",
                    if faulted {
                        "FAULT injected"
                    } else {
                        "fault cleared"
                    }
                );
            }
        }
        Ok(())
    }

    /// The `wheel_state` of the configured wheels (modelled side mirrored; the adapter's
    /// builder, [`WheelMap::wheel_state`]).
    pub fn wheel_state(&self) -> WheelState {
        self.wheels
            .wheel_state(self.plant.state(), self.stamp_ns(), &self.cfg.frame_id)
    }

    /// Ground-truth `terrain_class` at the front wheel; with probability `label_noise` the
    /// label is another built-in soil.
    pub fn terrain_class(&mut self) -> TerrainClass {
        let s = self.plant.state();
        let x = s.wheels.get(2).map_or(0.0, |w| w.centre_m[0]);
        let terrain = self.plant.terrain();
        let mut soil = terrain.soil_at(x).name.clone();
        let (slope_deg, obstacle_height_m) = self.truth.at(terrain, x, self.cfg.lookahead_m);
        if self.cfg.label_noise > 0.0 && self.rng.gen::<f64>() < self.cfg.label_noise {
            let others: Vec<&String> = self.labels.iter().filter(|l| **l != soil).collect();
            if !others.is_empty() {
                let i = self.rng.gen_range(0..others.len());
                if let Some(o) = others.get(i) {
                    soil = (*o).clone();
                    self.counters.wrong_labels += 1;
                }
            }
        }
        TerrainClass {
            header: Header::at(self.stamp_ns(), self.cfg.frame_id.clone()),
            soil,
            confidence: self.cfg.confidence,
            slope_deg,
            obstacle_height_m,
            has_soil_parameters: false,
            soil_parameters: Default::default(),
        }
    }

    /// Distance, speed, slip and radius on one line.
    pub fn status_line(&self) -> String {
        let s = self.plant.state();
        let m = self.plant.metrics();
        let speed = s.wheels.get(1).map_or(0.0, |w| w.velocity_mps[0]);
        let slip: Vec<String> = s.wheels.iter().map(|w| format!("{:.2}", w.slip)).collect();
        format!(
            "plant t={:.1}s x={:.2}m distance={:.2}m speed={:.3}m/s slip=[{}] r={:.4}m ({:?}) \
             duty={:.1}% reconfig ok/rej={}/{} pwm ok/rej={}/{}",
            s.time_s,
            s.pivot_b_m[0],
            m.distance_m,
            speed,
            slip.join(","),
            s.radius_m,
            s.actuator,
            self.plant.duty().get(1).copied().unwrap_or(0.0),
            self.counters.wheel_reconfig_applied,
            self.counters.wheel_reconfig_rejected,
            self.counters.pwm_applied,
            self.counters.pwm_rejected,
        )
    }

    pub fn report(&self, wall_s: f64, stopped_by: &str) -> PlantReport {
        let m = self.plant.metrics();
        let s = self.plant.state();
        PlantReport {
            sim_time_s: self.plant.time_s(),
            wall_time_s: wall_s,
            distance_m: m.distance_m,
            mean_speed_mps: m.mean_speed_mps,
            mean_slip: m.mean_slip,
            energy_j: m.energy_j,
            stuck: m.stuck,
            final_radius_m: s.radius_m,
            final_x_m: s.pivot_b_m[0],
            stopped_by: stopped_by.into(),
            counters: self.counters.clone(),
        }
    }
}

fn wall_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| u64::try_from(d.as_nanos()).unwrap_or(u64::MAX))
        .unwrap_or(0)
}

fn publish<M: RosMessage>(p: &Publisher<M>, m: M, errors: &mut u64, name: &str) {
    if let Err(e) = p.publish(m) {
        *errors += 1;
        tracing::warn!("publishing {name}: {e:?}");
    }
}

/// Runs the plant node until SIGINT/SIGTERM, `duration_s` or a plant failure.
pub fn run(cfg: PlantNodeConfig) -> anyhow::Result<PlantReport> {
    let hil = HilPlant::new(cfg.clone(), wall_ns())
        .with_context(|| format!("starting the plant on course {}", cfg.course.display()))?;
    let rt = dds::runtime()?;
    rt.block_on(serve(cfg, hil))
}

async fn serve(cfg: PlantNodeConfig, mut hil: HilPlant) -> anyhow::Result<PlantReport> {
    use tokio::signal::unix::{signal, SignalKind};
    let mut sigint = signal(SignalKind::interrupt()).context("SIGINT handler")?;
    let mut sigterm = signal(SignalKind::terminate()).context("SIGTERM handler")?;
    // The participant lives as long as this scope.
    let (_context, mut node) = dds::participant(cfg.domain_id, &cfg.namespace, &cfg.node_name)?;
    super::rosout::start(
        &mut node,
        &params::resolve(&cfg.namespace, &cfg.node_name, &cfg.node_name),
    )?;
    let t = &cfg.topics;
    let reliable = interface::WHEEL_STATE.qos.to_dds();
    let state_topic = dds::topic::<WheelState>(&node, &t.wheel_state, &reliable)?;
    let terrain_topic = dds::topic::<TerrainClass>(&node, &t.terrain_class, &reliable)?;
    let reconfig_topic = dds::topic::<WheelReconfig>(&node, &t.wheel_reconfig, &qos::latched())?;
    let pwm_qos = qos::input(cfg.pwm_qos, 10);
    let pwm_topic = dds::topic::<PwmSetpoint>(&node, &t.pwm_setpoint, &pwm_qos)?;
    let state_pub = node
        .create_publisher::<WheelState>(&state_topic, Some(reliable.clone()))
        .map_err(|e| anyhow!("publishing {}: {e:?}", t.wheel_state))?;
    let terrain_pub = node
        .create_publisher::<TerrainClass>(&terrain_topic, Some(reliable.clone()))
        .map_err(|e| anyhow!("publishing {}: {e:?}", t.terrain_class))?;
    let clock_pub = if cfg.clock {
        let ct = dds::topic::<Clock>(&node, &t.clock, &reliable)?;
        Some(
            node.create_publisher::<Clock>(&ct, Some(reliable.clone()))
                .map_err(|e| anyhow!("publishing {}: {e:?}", t.clock))?,
        )
    } else {
        None
    };
    let reconfig_sub = node
        .create_subscription::<WheelReconfig>(&reconfig_topic, Some(qos::latched()))
        .map_err(|e| anyhow!("subscribing {}: {e:?}", t.wheel_reconfig))?;
    let pwm_sub = node
        .create_subscription::<PwmSetpoint>(&pwm_topic, Some(pwm_qos))
        .map_err(|e| anyhow!("subscribing {}: {e:?}", t.pwm_setpoint))?;
    tracing::info!(
        "plant on domain {}: course {} at {}x real time; {} → {}, {}",
        cfg.domain_id,
        cfg.course.display(),
        cfg.rate,
        t.pwm_setpoint,
        t.wheel_state,
        t.terrain_class
    );
    let mut tick = tokio::time::interval(Duration::from_millis(10));
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let state_every = 1.0 / cfg.wheel_state_rate_hz;
    let terrain_every = 1.0 / cfg.terrain_rate_hz;
    let clock_every = 1.0 / cfg.clock_rate_hz;
    let (mut next_state, mut next_terrain, mut next_clock) = (0.0_f64, 0.0_f64, 0.0_f64);
    let started = Instant::now();
    let mut last_status = Instant::now();
    let mut sim_offset = 0.0_f64;
    let stopped_by: String;
    loop {
        tokio::select! {
            r = dds::next(&reconfig_sub) => match r {
                Ok((m, _)) => hil.on_reconfig(&m),
                Err(e) => {
                    hil.counters.malformed += 1;
                    hil.reject(format!("{}: undecodable message: {e}", t.wheel_reconfig));
                }
            },
            r = dds::next(&pwm_sub) => match r {
                Ok((m, _)) => hil.on_pwm(&m),
                Err(e) => {
                    hil.counters.malformed += 1;
                    hil.reject(format!("{}: undecodable message: {e}", t.pwm_setpoint));
                }
            },
            _ = tick.tick() => {
                // Simulated time due now; at most 1 s of simulation per tick (then it lags).
                let due = started.elapsed().as_secs_f64() * cfg.rate - sim_offset;
                let now = hil.plant().time_s();
                let mut target = due;
                if target - now > 1.0 {
                    sim_offset += target - now - 1.0;
                    target = now + 1.0;
                }
                if let Some(d) = cfg.duration_s {
                    target = target.min(d);
                }
                let mut failed = None;
                while hil.plant().time_s() + 0.5 * cfg.dt_s < target {
                    if let Err(e) = hil.step() {
                        failed = Some(e);
                        break;
                    }
                    let ts = hil.plant().time_s();
                    if ts + 1e-9 >= next_state {
                        next_state += state_every;
                        hil.counters.wheel_state_published += 1;
                        match crate::control::safe_wheel_state(&hil.wheel_state(), hil.plant().actuator().config()) {
                            Ok(ws) => {
                                hil.counters.last_wheel_state_stamp_ns = hil.stamp_ns();
                                publish(&state_pub, ws, &mut hil.counters.publish_errors, &t.wheel_state)
                            }
                            Err(why) => tracing::warn!("{}: not published: {why}", t.wheel_state),
                        }
                    }
                    if ts + 1e-9 >= next_terrain {
                        next_terrain += terrain_every;
                        hil.counters.terrain_class_published += 1;
                        let m = hil.terrain_class();
                        publish(&terrain_pub, m, &mut hil.counters.publish_errors, &t.terrain_class);
                    }
                }
                if let Some(c) = clock_pub.as_ref().filter(|_| hil.plant().time_s() + 1e-9 >= next_clock) {
                    // On schedule; after a lag, restart from now rather than burst.
                    next_clock = (next_clock + clock_every).max(hil.plant().time_s());
                    let clock = Clock { clock: Time::from_nanos(hil.stamp_ns()) };
                    publish(c, clock, &mut hil.counters.publish_errors, &t.clock);
                }
                if let Some(e) = failed {
                    eprintln!("{}", hil.status_line());
                    return Err(anyhow!("plant stopped: {e}"));
                }
                if last_status.elapsed().as_secs_f64() >= cfg.status_period_s {
                    last_status = Instant::now();
                    eprintln!("{}", hil.status_line());
                }
                if cfg.duration_s.is_some_and(|d| hil.plant().time_s() + 0.5 * cfg.dt_s >= d) {
                    stopped_by = "duration".into();
                    break;
                }
            }
            _ = sigint.recv() => { stopped_by = "SIGINT".into(); break; }
            _ = sigterm.recv() => { stopped_by = "SIGTERM".into(); break; }
        }
    }
    eprintln!("{}", hil.status_line());
    // Let reliable delivery of the last samples finish.
    tokio::time::sleep(Duration::from_millis(200)).await;
    super::rosout::stop();
    Ok(hil.report(started.elapsed().as_secs_f64(), &stopped_by))
}
