//! The replay shell: reads a bag in log-time order, passes every ROS 2 channel through to the
//! output bag as raw bytes (schema and QoS kept), feeds the terrain stream (and recorded
//! wheel state) to [`super::Engine`] and writes what it simulates under a topic
//! prefix (default `/replay`: `/replay/wheel_state`, `/replay/wheel_reconfig`,
//! `/replay/pwm_setpoint`, `/replay/plant_state`), so recorded and simulated topics stay
//! apart. Memory: one message at a time; the output bag is written as the replay goes and
//! appears only when complete ([`BagWriter::finish`]); any error leaves no output.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::report::{ChannelReport, ReplayReport};
use super::sink::Sink;
use super::{Engine, Finished, ReplayConfig};
use crate::bag::{BagMessage, BagReader, ChannelInfo};
use crate::error::{Error, Result};
use crate::msgs::{PwmSetpoint, RosMessage, TerrainClass, WheelReconfig, WheelState};
use crate::table::{CandidateSimulator, Table};

/// Bag topics the replay reads (after `--remap`).
#[derive(Debug, Clone, PartialEq)]
pub struct Topics {
    pub terrain_class: String,
    pub wheel_state: String,
    pub wheel_reconfig: String,
    pub pwm_setpoint: String,
}

impl Default for Topics {
    fn default() -> Self {
        Topics {
            terrain_class: "/terrain_class".into(),
            wheel_state: "/wheel_state".into(),
            wheel_reconfig: "/wheel_reconfig".into(),
            pwm_setpoint: "/pwm_setpoint".into(),
        }
    }
}

impl Topics {
    /// Applies one `FROM:=TO` remap (FROM is a default topic name, with or without `/`).
    pub fn remap(&mut self, rule: &str) -> Result<()> {
        let bad = |why: &str| Error::InvalidParameter {
            what: format!("--remap '{rule}'"),
            value: f64::NAN,
            reason: why.into(),
        };
        let (from, to) = rule
            .split_once(":=")
            .ok_or_else(|| bad("expected FROM:=TO"))?;
        if to.trim().is_empty() {
            return Err(bad("the target topic is empty"));
        }
        let from = from.trim().trim_start_matches('/');
        let to = to.trim().to_string();
        check_topic_name(&format!("--remap '{rule}': target"), &to)?;
        match from {
            "terrain_class" => self.terrain_class = to,
            "wheel_state" => self.wheel_state = to,
            "wheel_reconfig" => self.wheel_reconfig = to,
            "pwm_setpoint" => self.pwm_setpoint = to,
            _ => {
                return Err(bad(
                    "FROM must be terrain_class, wheel_state, wheel_reconfig or pwm_setpoint",
                ))
            }
        }
        Ok(())
    }
}

/// Everything a replay needs besides the bag.
#[derive(Debug, Clone)]
pub struct ReplayOptions {
    pub config: ReplayConfig,
    pub topics: Topics,
    /// Window, seconds from the bag's first message.
    pub start_s: Option<f64>,
    pub end_s: Option<f64>,
    /// Output bag (`.mcap`), if wanted.
    pub out: Option<PathBuf>,
    /// Prefix of the simulated topics.
    pub prefix: String,
    /// Show a progress bar (drawn only on a terminal).
    pub progress: bool,
    /// Longest log-time gap replayed, s (default [`DEFAULT_MAX_GAP_S`]).
    pub max_gap_s: Option<f64>,
}

/// What one channel is used as.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Role {
    Terrain,
    WheelState,
    Reconfig,
    Pwm,
    None,
}

/// The channel for `topic`, or else the only channel of type `T` not under `prefix`.
fn find_channel<'a, T: RosMessage>(
    channels: &'a [ChannelInfo],
    topic: &str,
    prefix: &str,
) -> Option<&'a ChannelInfo> {
    if let Some(c) = channels.iter().find(|c| c.topic == topic) {
        return Some(c);
    }
    let mut of_type = channels
        .iter()
        .filter(|c| c.ros_type == T::ros_type() && !c.topic.starts_with(prefix));
    match (of_type.next(), of_type.next()) {
        (Some(c), None) => Some(c),
        _ => None,
    }
}

/// Longest `--start`/`--end`, s from the bag start (a year).
pub const MAX_WINDOW_S: f64 = 365.0 * 86_400.0;
/// Default longest log-time gap replayed, s: a longer jump (a clock step, a flipped bit, two
/// recordings in one bag) would be simulated second by second as a standstill.
pub const DEFAULT_MAX_GAP_S: f64 = 600.0;

fn window_ns(s: Option<f64>, what: &str) -> Result<Option<u64>> {
    match s {
        None => Ok(None),
        Some(v) if v.is_finite() && (0.0..=MAX_WINDOW_S).contains(&v) => {
            Ok(Some((v * 1e9).round() as u64))
        }
        Some(v) => Err(Error::InvalidParameter {
            what: what.into(),
            value: v,
            reason: format!(
                "must be a number of seconds from the bag start, 0 to {MAX_WINDOW_S:.0} (a year)"
            ),
        }),
    }
}

/// Checks a ROS 2 topic name (absolute or relative): tokens of letters, digits and `_`,
/// not starting with a digit, separated by single `/`, no trailing `/`.
pub fn check_topic_name(what: &str, name: &str) -> Result<()> {
    let bad = |why: &str| Error::InvalidParameter {
        what: format!("{what} '{name}'"),
        value: f64::NAN,
        reason: format!("not a valid ROS 2 topic name: {why}"),
    };
    let body = name.strip_prefix('/').unwrap_or(name);
    if body.is_empty() {
        return Err(bad("it is empty"));
    }
    for token in body.split('/') {
        if token.is_empty() {
            return Err(bad("empty token ('//' or a trailing '/')"));
        }
        if token.starts_with(|c: char| c.is_ascii_digit()) {
            return Err(bad("a token starts with a digit"));
        }
        if let Some(c) = token
            .chars()
            .find(|c| !(c.is_ascii_alphanumeric() || *c == '_'))
        {
            return Err(bad(&format!(
                "character '{c}' (allowed: letters, digits, '_', '/')"
            )));
        }
    }
    Ok(())
}

/// Replays `bag` (see the module doc) and returns the report and plot series.
pub fn replay(
    bag: &Path,
    table: Arc<Table>,
    sim: Box<dyn CandidateSimulator>,
    opts: &ReplayOptions,
) -> Result<Finished> {
    let start_off = window_ns(opts.start_s, "--start")?.unwrap_or(0);
    let end_off = window_ns(opts.end_s, "--end")?;
    if end_off.is_some_and(|e| e < start_off) {
        return Err(Error::InvalidParameter {
            what: "--end".into(),
            value: opts.end_s.unwrap_or(f64::NAN),
            reason: "must not be before --start".into(),
        });
    }
    let mut reader = BagReader::open(bag)?;
    let channels = reader.channels().to_vec();
    let mut warnings: Vec<String> = reader.warnings().to_vec();
    let prefix = opts.prefix.trim_end_matches('/').to_string();
    if !prefix.starts_with('/') {
        return Err(Error::InvalidParameter {
            what: format!("--prefix '{}'", opts.prefix),
            value: f64::NAN,
            reason: "must be an absolute topic prefix such as /replay".into(),
        });
    }
    check_topic_name("--prefix", &prefix)?;
    let max_gap_ns = (opts.max_gap_s.unwrap_or(DEFAULT_MAX_GAP_S) * 1e9) as u64;
    let topics = &opts.topics;
    let terrain_any = find_channel::<TerrainClass>(&channels, &topics.terrain_class, &prefix);
    let terrain = terrain_any.filter(|c| c.ros_type == TerrainClass::ros_type());
    let mut roles: BTreeMap<String, Role> = BTreeMap::new();
    let mut role_for =
        |c: Option<&ChannelInfo>, ty: &str, role: Role, warnings: &mut Vec<String>| {
            if let Some(c) = c {
                if c.ros_type == ty && c.problem.is_none() {
                    roles.insert(c.topic.clone(), role);
                } else {
                    warnings.push(format!(
                        "topic {}: type '{}' is not {ty}; not used",
                        c.topic, c.ros_type
                    ));
                }
            }
        };
    role_for(
        terrain_any,
        TerrainClass::ros_type(),
        Role::Terrain,
        &mut warnings,
    );
    let ws = find_channel::<WheelState>(&channels, &topics.wheel_state, &prefix);
    role_for(ws, WheelState::ros_type(), Role::WheelState, &mut warnings);
    let rc = find_channel::<WheelReconfig>(&channels, &topics.wheel_reconfig, &prefix);
    role_for(rc, WheelReconfig::ros_type(), Role::Reconfig, &mut warnings);
    let pwm = find_channel::<PwmSetpoint>(&channels, &topics.pwm_setpoint, &prefix);
    role_for(pwm, PwmSetpoint::ros_type(), Role::Pwm, &mut warnings);
    let terrain_found = roles.values().any(|r| *r == Role::Terrain);
    if !terrain_found {
        warnings.push(format!(
            "no terrain topic found: the bag has no {} channel of type {} (remap with \
             --remap terrain_class:=TOPIC); channels were passed through, nothing was simulated",
            topics.terrain_class,
            TerrainClass::ros_type()
        ));
    }
    let ws_recorded = roles.values().any(|r| *r == Role::WheelState);
    let mut config = opts.config.clone();
    config.use_recorded_wheel_state &= ws_recorded;

    // Output bag: pass-through channels first (sorted by topic), then the simulated ones.
    let mut sink = Sink::create(
        opts.out.as_deref(),
        &channels,
        &prefix,
        terrain_found,
        Some(opts.config.rover.geometry.links()),
    )?;
    let mut reports: BTreeMap<String, ChannelReport> = channels
        .iter()
        .map(|c| {
            let role = roles.get(&c.topic).copied().unwrap_or(Role::None);
            (
                c.topic.clone(),
                ChannelReport {
                    topic: c.topic.clone(),
                    ros_type: c.ros_type.clone(),
                    messages: 0,
                    passed_through: opts.out.is_some() && c.problem.is_none(),
                    used_as: match role {
                        Role::Terrain => "terrain_class",
                        Role::WheelState if config.use_recorded_wheel_state => "wheel_state",
                        Role::WheelState => "recorded wheel_state (compared)",
                        Role::Reconfig => "recorded wheel_reconfig (compared)",
                        Role::Pwm => "recorded pwm_setpoint (compared)",
                        Role::None => "none",
                    }
                    .into(),
                    undecodable: 0,
                    warning: c.problem.clone().map(|p| format!("{p}: skipped")),
                },
            )
        })
        .collect();

    let bar = if opts.progress {
        let b = indicatif::ProgressBar::new_spinner();
        b.set_style(
            indicatif::ProgressStyle::with_template("{spinner} replay {pos} messages, {msg}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
        );
        b
    } else {
        indicatif::ProgressBar::hidden()
    };

    let mut engine: Option<Engine> = None;
    let mut bag_start: Option<u64> = None;
    let mut last_t: Option<u64> = None;
    let mut read = 0u64;
    let mut table_sim = Some((table.clone(), sim));
    // The hot message types decode into these (their buffers reused).
    let mut terrain_buf = TerrainClass::default();
    let mut wheel_state_buf = WheelState::default();
    // The message of the previous round, its buffer handed back before the next read.
    let mut held: Option<BagMessage> = None;
    loop {
        if let Some(old) = held.take() {
            reader.recycle(old);
        }
        let Some(msg) = reader.next_message()? else {
            break;
        };
        let m = &*held.insert(msg);
        read += 1;
        if read.is_multiple_of(4096) {
            bar.set_position(read);
            if let Some(s) = bag_start {
                bar.set_message(format!(
                    "{:.0} s of bag",
                    (m.log_time_ns.saturating_sub(s)) as f64 * 1e-9
                ));
            }
        }
        let t0 = *bag_start.get_or_insert(m.log_time_ns);
        let rel = m.log_time_ns.saturating_sub(t0);
        if rel < start_off {
            continue;
        }
        if end_off.is_some_and(|e| rel > e) {
            break;
        }
        if let Some(prev) = last_t.filter(|_| engine.is_some()) {
            let gap = m.log_time_ns.saturating_sub(prev);
            if gap > max_gap_ns {
                let at = prev.saturating_sub(t0) as f64 * 1e-9;
                return Err(Error::NoSolution(format!(
                    "{}: log time jumps by {} s after {at:.3} s (message {read}); the replay \
                     would simulate the gap as a standstill. Replay the parts on either side \
                     with --start/--end, or allow it with --max-gap {:.0}",
                    bag.display(),
                    crate::error::short_number(gap as f64 * 1e-9),
                    (gap as f64 * 1e-9).ceil()
                )));
            }
        }
        if engine.is_none() && terrain_found {
            if let Some((t, s)) = table_sim.take() {
                engine = Some(Engine::new(config.clone(), t, s, t0, t0 + start_off)?);
            }
        }
        if let Some(e) = engine.as_mut() {
            e.advance_to(m.log_time_ns, &mut sink)?;
        }
        last_t = Some(m.log_time_ns);
        sink.raw(&m.topic, m.log_time_ns, m.publish_time_ns, &m.data)?;
        let topic: &str = &m.topic;
        let role = roles.get(topic).copied().unwrap_or(Role::None);
        let rep = reports.get_mut(topic);
        let bad = |err: Error, rep: Option<&mut ChannelReport>| {
            if let Some(r) = rep {
                r.undecodable += 1;
                if r.warning.is_none() {
                    r.warning = Some(format!("undecodable message skipped: {err}"));
                }
            }
        };
        if let Some(r) = rep {
            r.messages += 1;
        }
        let rep = reports.get_mut(topic);
        let Some(e) = engine.as_mut() else {
            continue;
        };
        match role {
            Role::Terrain => match m.decode_into(&mut terrain_buf) {
                Ok(()) => e.on_terrain(m.log_time_ns, &terrain_buf, &mut sink)?,
                Err(err) => bad(err, rep),
            },
            Role::WheelState => match m.decode_into(&mut wheel_state_buf) {
                Ok(()) => {
                    e.on_recorded_wheel_state(m.log_time_ns, &wheel_state_buf, topic, &mut sink)?
                }
                Err(err) => bad(err, rep),
            },
            Role::Reconfig => match m.decode::<WheelReconfig>() {
                Ok(msg) => e.on_recorded_reconfig(m.log_time_ns, &msg, topic),
                Err(err) => bad(err, rep),
            },
            Role::Pwm => match m.decode::<PwmSetpoint>() {
                Ok(msg) => e.on_recorded_pwm(m.log_time_ns, &msg, topic),
                Err(err) => bad(err, rep),
            },
            Role::None => {}
        }
    }
    bar.finish_and_clear();
    let t0 = bag_start.unwrap_or(0);
    if bag_start.is_none() {
        warnings.push("the bag has no messages".into());
    }
    let end = last_t.unwrap_or(t0 + start_off);
    let mut finished = match engine {
        Some(e) => e.finish(end, &mut sink)?,
        None => Finished {
            report: empty_report(),
            plots: super::Plots::empty(),
        },
    };
    let r = &mut finished.report;
    r.bag = bag.display().to_string();
    r.terrain_topic = terrain.map_or(topics.terrain_class.clone(), |c| c.topic.clone());
    r.terrain_topic_found = terrain_found;
    if !ws_recorded && !terrain_found {
        r.wheel_state_source = "none".into();
    }
    r.start_s = start_off as f64 * 1e-9;
    r.end_s = end.saturating_sub(t0) as f64 * 1e-9;
    for rep in reports.values() {
        if let Some(w) = &rep.warning {
            warnings.push(format!("topic {}: {w}", rep.topic));
        }
    }
    warnings.append(&mut r.warnings);
    r.warnings = warnings;
    r.channels = reports.into_values().collect();
    r.messages_read = read;
    if let Some((path, written)) = sink.finish()? {
        r.messages_written = written;
        r.output_bag = Some(path.display().to_string());
    }
    Ok(finished)
}

fn empty_report() -> ReplayReport {
    ReplayReport {
        bag: String::new(),
        output_bag: None,
        terrain_topic: String::new(),
        terrain_topic_found: false,
        terrain_messages: 0,
        wheel_state_source: "none".into(),
        start_s: 0.0,
        end_s: 0.0,
        simulated_s: 0.0,
        plant_dt_s: 0.0,
        energy_j: 0.0,
        mean_power_w: 0.0,
        mean_slip: 0.0,
        max_slip: 0.0,
        mean_egp_pa: 0.0,
        distance_m: 0.0,
        cg_height_gain_m: 0.0,
        rover_mass_kg: 0.0,
        gravity_work_j: 0.0,
        reconfiguration_count: 0,
        reconfigurations: Vec::new(),
        time_per_configuration: Vec::new(),
        actuator_moving_s: 0.0,
        plant_stopped_at_s: None,
        plant_stopped_reason: None,
        stuck_events: Vec::new(),
        controller: Default::default(),
        recorded: Default::default(),
        channels: Vec::new(),
        messages_read: 0,
        messages_written: 0,
        warnings: Vec::new(),
    }
}
