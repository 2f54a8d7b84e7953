//! The node's parameters: one declarative table ([`PARAMETERS`]: name, type, default, range,
//! description, read-only) that the parameter files, `-p`, `node --check` and the live
//! parameter services ([`super::param_services`]) all go through, so a value is checked by
//! the same rules wherever it comes from.
//!
//! Parameter files are ROS 2's launch-style YAML: `<node pattern>: ros__parameters: {…}`
//! where the pattern is `/**`, `/**/node`, `/ns/node`, `node` (= `/node`) or nested
//! namespace keys (`ns: node: ros__parameters:`); `*` matches one name token, `**` any
//! number. Nested maps under `ros__parameters` become dotted names (`pi.kp`). As in rclcpp,
//! sections for other nodes and undeclared names are ignored (with a warning here); a
//! declared name with a bad value is an error naming the parameter and where it came from.

use std::path::{Path, PathBuf};

use serde_yaml::Value;

use super::interface;
pub use super::names::{domain_id_from, parse_ros_args, resolve, split_args, RosArgs};
use super::names::{split_node_prefix, NodeNames};
use crate::control::{ControllerParams, StaleAction};
use crate::error::{Error, Result};
use crate::physics::MotorLaw;
use crate::table::Table;

/// The shipped look-up table, used when `table_file` is empty.
pub const BUILTIN_TABLE: &str = include_str!("../../config/lookup_table.yaml");
/// The shipped parameter file (every parameter at its default; checked against the table).
pub const NODE_YAML: &str = include_str!("../../config/node.yaml");
/// The node's name when no `__node` rule renames it.
pub const DEFAULT_NODE_NAME: &str = "wheel_reconfig";

/// Reliability/history preset of an input topic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputQos {
    /// ROS default: reliable, volatile, keep-last `qos.depth`.
    Reliable,
    /// ROS sensor-data profile: best effort, volatile, keep-last 5.
    SensorData,
}

/// Absolute topic names, after namespace and remapping.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Topics {
    pub terrain_class: String,
    pub wheel_state: String,
    pub wheel_reconfig: String,
    pub pwm_setpoint: String,
    pub diagnostics: String,
}

/// Everything the node needs.
#[derive(Debug, Clone, PartialEq)]
pub struct NodeConfig {
    pub node_name: String,
    /// Absolute namespace (`/` or `/rover`).
    pub namespace: String,
    pub domain_id: u16,
    pub controller: ControllerParams,
    /// Look-up table file; empty: the built-in table ([`BUILTIN_TABLE`]).
    pub table_file: PathBuf,
    /// When set, a table with another fingerprint is refused.
    pub table_fingerprint: Option<String>,
    pub pwm_rate_hz: f64,
    pub diagnostics_period_s: f64,
    pub simulation_budget_s: f64,
    pub terrain_qos: InputQos,
    pub wheel_state_qos: InputQos,
    pub pwm_qos: InputQos,
    pub qos_depth: usize,
    /// ROS `use_sim_time`: follow `/clock` instead of the wall clock.
    pub use_sim_time: bool,
    pub topics: Topics,
    /// The ROS arguments' logging and security options.
    pub ros: RosArgs,
    /// Ignored parameters, sections and options, to be said at start-up.
    pub warnings: Vec<String>,
    /// Parameters a file or `-p` set (the others are at their defaults).
    pub explicit: std::collections::BTreeSet<String>,
}

/// A parameter's ROS type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Bool,
    Integer,
    Double,
    String,
    StringArray,
}

impl Kind {
    /// The name ROS tools print.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Bool => "bool",
            Kind::Integer => "integer",
            Kind::Double => "double",
            Kind::String => "string",
            Kind::StringArray => "string_array",
        }
    }
}

/// A parameter value (the subset of ROS parameter types the node uses).
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    Bool(bool),
    Integer(i64),
    Double(f64),
    String(String),
    StringArray(Vec<String>),
}

impl ParamValue {
    pub fn kind(&self) -> Kind {
        match self {
            ParamValue::Bool(_) => Kind::Bool,
            ParamValue::Integer(_) => Kind::Integer,
            ParamValue::Double(_) => Kind::Double,
            ParamValue::String(_) => Kind::String,
            ParamValue::StringArray(_) => Kind::StringArray,
        }
    }

    fn f64(&self) -> f64 {
        match self {
            ParamValue::Double(x) => *x,
            ParamValue::Integer(i) => *i as f64,
            _ => f64::NAN,
        }
    }

    fn int(&self) -> usize {
        match self {
            ParamValue::Integer(i) => usize::try_from(*i).unwrap_or(1),
            _ => 1,
        }
    }

    fn bool(&self) -> bool {
        matches!(self, ParamValue::Bool(true))
    }

    fn str(&self) -> &str {
        match self {
            ParamValue::String(s) => s,
            _ => "",
        }
    }

    /// As YAML (for `--check` and messages).
    pub fn to_yaml(&self) -> Value {
        match self {
            ParamValue::Bool(b) => Value::Bool(*b),
            ParamValue::Integer(i) => Value::from(*i),
            ParamValue::Double(x) => Value::from(*x),
            ParamValue::String(s) => Value::String(s.clone()),
            ParamValue::StringArray(v) => {
                Value::Sequence(v.iter().cloned().map(Value::String).collect())
            }
        }
    }

    /// From YAML (a file or a `-p` value); `None` for a type ROS parameters do not have.
    pub fn from_yaml(v: &Value) -> Option<ParamValue> {
        match v {
            Value::Bool(b) => Some(ParamValue::Bool(*b)),
            Value::Number(n) => n
                .as_i64()
                .map(ParamValue::Integer)
                .or_else(|| n.as_f64().map(ParamValue::Double)),
            Value::String(s) => Some(ParamValue::String(s.clone())),
            Value::Sequence(items) => items
                .iter()
                .map(|x| x.as_str().map(str::to_string))
                .collect::<Option<Vec<_>>>()
                .map(ParamValue::StringArray),
            _ => None,
        }
    }
}

impl std::fmt::Display for ParamValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParamValue::String(s) => write!(f, "'{s}'"),
            ParamValue::StringArray(v) => write!(f, "{v:?}"),
            ParamValue::Bool(b) => write!(f, "{b}"),
            ParamValue::Integer(i) => write!(f, "{i}"),
            ParamValue::Double(x) => write!(f, "{x}"),
        }
    }
}

/// The allowed interval of a numeric parameter (`min` excluded when `min_exclusive`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    pub min_exclusive: bool,
}

impl Range {
    const fn closed(min: f64, max: f64) -> Option<Range> {
        Some(Range {
            min,
            max,
            min_exclusive: false,
        })
    }
    const fn above(min: f64, max: f64) -> Option<Range> {
        Some(Range {
            min,
            max,
            min_exclusive: true,
        })
    }
    fn contains(&self, x: f64) -> bool {
        x.is_finite() && x <= self.max && (x > self.min || (!self.min_exclusive && x == self.min))
    }
    /// `from 0 to 1` / `greater than 0, at most 60`.
    pub fn describe(&self) -> String {
        if self.min_exclusive {
            format!("greater than {}, at most {}", self.min, self.max)
        } else {
            format!("from {} to {}", self.min, self.max)
        }
    }
}

/// One declared parameter.
pub struct Param {
    pub name: &'static str,
    pub kind: Kind,
    /// Default as YAML text.
    pub default: &'static str,
    pub range: Option<Range>,
    /// The allowed strings of an enumerated string parameter.
    pub choices: &'static [&'static str],
    /// Not settable while the node runs (a restart applies it).
    pub read_only: bool,
    pub description: &'static str,
    pub get: fn(&NodeConfig) -> ParamValue,
    set: fn(&mut NodeConfig, &ParamValue),
}

impl std::fmt::Debug for Param {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Param").field("name", &self.name).finish()
    }
}

impl Param {
    /// Checks type, range and choices; an integer is taken for a double.
    pub fn check(&self, v: &ParamValue) -> std::result::Result<ParamValue, String> {
        let v = match (self.kind, v) {
            (Kind::Double, ParamValue::Integer(i)) => ParamValue::Double(*i as f64),
            (k, v) if k == v.kind() => v.clone(),
            (k, v) => {
                return Err(format!(
                    "expected {}{}, got {} {v}",
                    k.name(),
                    self.constraint_text(),
                    v.kind().name()
                ))
            }
        };
        if let Some(r) = self.range {
            let x = v.f64();
            if !r.contains(x) {
                return Err(format!(
                    "{v} is out of range: expected {} {}",
                    self.kind.name(),
                    r.describe()
                ));
            }
        }
        if !self.choices.is_empty() && !self.choices.contains(&v.str()) {
            return Err(format!("{v}: expected one of {}", self.choices.join(", ")));
        }
        Ok(v)
    }

    /// The range or choices in words (empty when there are none).
    pub fn constraint_text(&self) -> String {
        match (self.range, self.choices.is_empty()) {
            (Some(r), _) => format!(" {}", r.describe()),
            (None, false) => format!(" (one of {})", self.choices.join(", ")),
            _ => String::new(),
        }
    }
}

fn qos_name(q: InputQos) -> &'static str {
    match q {
        InputQos::Reliable => "reliable",
        InputQos::SensorData => "sensor_data",
    }
}

fn qos_of(v: &ParamValue) -> InputQos {
    if v.str() == "sensor_data" {
        InputQos::SensorData
    } else {
        InputQos::Reliable
    }
}

const QOS_CHOICES: &[&str] = &["reliable", "sensor_data"];
const SECONDS: Option<Range> = Range::above(0.0, 3600.0);
const BIG: f64 = 1e6;

macro_rules! p {
    ($name:literal, $kind:ident, $default:literal, $range:expr, $choices:expr, $ro:literal,
     $desc:literal, |$c:ident| $get:expr, |$s:ident, $v:ident| $set:expr) => {
        Param {
            name: $name,
            kind: Kind::$kind,
            default: $default,
            range: $range,
            choices: $choices,
            read_only: $ro,
            description: $desc,
            get: |$c: &NodeConfig| $get,
            set: |$s: &mut NodeConfig, $v: &ParamValue| $set,
        }
    };
}

use ParamValue as V;

/// Every node parameter, in the order of `config/node.yaml`.
#[rustfmt::skip]
pub const PARAMETERS: &[Param] = &[
    p!("table_file", String, "\"\"", None, &[], true,
       "look-up table file (made by `wheel-reconfig table build`); empty: the built-in table",
       |c| V::String(c.table_file.display().to_string()),
       |c, v| c.table_file = PathBuf::from(v.str())),
    p!("table_fingerprint", String, "\"\"", None, &[], true,
       "expected table fingerprint; empty: not checked",
       |c| V::String(c.table_fingerprint.clone().unwrap_or_default()),
       |c, v| c.table_fingerprint = Some(v.str().to_string()).filter(|s| !s.is_empty())),
    p!("wheel_names", StringArray,
       "[front_left, middle_left, rear_left, front_right, middle_right, rear_right]",
       None, &[], true, "wheel names, the order of every per-wheel array",
       |c| V::StringArray(c.controller.wheel_names.clone()),
       |c, v| if let V::StringArray(n) = v { c.controller.wheel_names = n.clone() }),
    p!("frame_id", String, "base_link", None, &[], true, "frame_id of published headers",
       |c| V::String(c.controller.frame_id.clone()),
       |c, v| c.controller.frame_id = v.str().to_string()),
    p!("confidence_threshold", Double, "0.6", Range::closed(0.0, 1.0), &[], false,
       "terrain labels below this confidence are ignored",
       |c| V::Double(c.controller.confidence_threshold),
       |c, v| c.controller.confidence_threshold = v.f64()),
    p!("dwell_time_s", Double, "1.0", Range::closed(0.0, 3600.0), &[], false,
       "a changed decision must hold this long before it is commanded (debounce), s",
       |c| V::Double(c.controller.dwell_time_s),
       |c, v| c.controller.dwell_time_s = v.f64()),
    p!("hysteresis", Double, "0.1", Range::closed(0.0, 0.5), &[], false,
       "look-up hold, fraction of a grid spacing",
       |c| V::Double(c.controller.hysteresis),
       |c, v| c.controller.hysteresis = v.f64()),
    p!("on_demand", Bool, "true", None, &[], false,
       "on a table miss, simulate every candidate with the table's model",
       |c| V::Bool(c.controller.on_demand),
       |c, v| c.controller.on_demand = v.bool()),
    p!("simulation_budget_s", Double, "0.5", SECONDS, &[], true,
       "time budget of one on-demand decision, s; overrun: FALLBACK",
       |c| V::Double(c.simulation_budget_s),
       |c, v| c.simulation_budget_s = v.f64()),
    p!("cache_size", Integer, "64", Range::closed(1.0, 100_000.0), &[], true,
       "on-demand results kept (oldest evicted)",
       |c| V::Integer(c.controller.cache_size as i64),
       |c, v| c.controller.cache_size = v.int()),
    p!("terrain_timeout_s", Double, "2.0", SECONDS, &[], false,
       "terrain_class older than this is stale, s",
       |c| V::Double(c.controller.terrain_timeout_s),
       |c, v| c.controller.terrain_timeout_s = v.f64()),
    p!("wheel_state_timeout_s", Double, "0.5", SECONDS, &[], false,
       "wheel_state older than this is stale, s",
       |c| V::Double(c.controller.wheel_state_timeout_s),
       |c, v| c.controller.wheel_state_timeout_s = v.f64()),
    p!("stale_action", String, "stop", None, &["stop", "hold"], false,
       "on stale input: stop (zero PWM) or hold (keep geometry and feed-forward)",
       |c| V::String(match c.controller.stale_action { StaleAction::Stop => "stop", StaleAction::Hold => "hold" }.into()),
       |c, v| c.controller.stale_action = if v.str() == "hold" { StaleAction::Hold } else { StaleAction::Stop }),
    p!("radius_tolerance_m", Double, "0.002", Range::above(0.0, 1.0), &[], false,
       "a wheel within this of the target radius is there, m",
       |c| V::Double(c.controller.radius_tolerance_m),
       |c, v| c.controller.radius_tolerance_m = v.f64()),
    p!("retry_s", Double, "5.0", SECONDS, &[], false,
       "re-send the command to an idle actuator still off target after this, s",
       |c| V::Double(c.controller.retry_s),
       |c, v| c.controller.retry_s = v.f64()),
    p!("pwm_rate_hz", Double, "20.0", Range::above(0.0, 1000.0), &[], true,
       "pwm_setpoint rate, Hz",
       |c| V::Double(c.pwm_rate_hz),
       |c, v| c.pwm_rate_hz = v.f64()),
    p!("target_speed_m_s", Double, "0.1", Range::closed(0.0, 10.0), &[], false,
       "commanded ground speed, m/s",
       |c| V::Double(c.controller.target_speed_m_s),
       |c, v| c.controller.target_speed_m_s = v.f64()),
    p!("wheel_load_n", Double, "71.0", Range::above(0.0, BIG), &[], false,
       "static vertical load per wheel, N (for the expected torque, thesis 4.12-4.14)",
       |c| V::Double(c.controller.wheel_load_n),
       |c, v| c.controller.wheel_load_n = v.f64()),
    p!("motor.voltage_v", Double, "24.0", Range::above(0.0, BIG), &[], false,
       "drive motor supply voltage, V (thesis 4.29)",
       |c| V::Double(c.controller.motor.voltage_v),
       |c, v| c.controller.motor.voltage_v = v.f64()),
    p!("motor.stall_torque_nm", Double, "30.0", Range::above(0.0, BIG), &[], false,
       "stall torque at 100 % duty, N m (thesis Table 4.1)",
       |c| V::Double(c.controller.motor.stall_torque_nm),
       |c, v| c.controller.motor.stall_torque_nm = v.f64()),
    p!("motor.no_load_speed_rpm", Double, "50.0", Range::above(0.0, BIG), &[], false,
       "no-load speed at 100 % duty, rpm",
       |c| V::Double(c.controller.motor.no_load_speed_rpm),
       |c, v| c.controller.motor.no_load_speed_rpm = v.f64()),
    p!("motor.stall_current_a", Double, "10.0", Range::above(0.0, BIG), &[], false,
       "stall current, A (thesis 4.30)",
       |c| V::Double(c.controller.motor.stall_current_a),
       |c, v| c.controller.motor.stall_current_a = v.f64()),
    p!("motor.no_load_current_a", Double, "0.0", Range::closed(0.0, BIG), &[], false,
       "no-load current, A",
       |c| V::Double(c.controller.motor.no_load_current_a),
       |c, v| c.controller.motor.no_load_current_a = v.f64()),
    p!("motor.law", String, "thesis", None, &["thesis", "armature"], false,
       "torque law: thesis (4.25-4.27) or armature",
       |c| V::String(match c.controller.motor.law { MotorLaw::Thesis => "thesis", MotorLaw::Armature => "armature" }.into()),
       |c, v| c.controller.motor.law = if v.str() == "armature" { MotorLaw::Armature } else { MotorLaw::Thesis }),
    p!("pi.enabled", Bool, "true", None, &[], false,
       "PI trim on measured wheel speed, added to the feed-forward duty",
       |c| V::Bool(c.controller.pi.enabled),
       |c, v| c.controller.pi.enabled = v.bool()),
    p!("pi.kp", Double, "5.0", Range::closed(0.0, BIG), &[], false,
       "proportional gain, % duty per rad/s",
       |c| V::Double(c.controller.pi.kp),
       |c, v| c.controller.pi.kp = v.f64()),
    p!("pi.ki", Double, "10.0", Range::closed(0.0, BIG), &[], false,
       "integral gain, % duty per rad/s per s",
       |c| V::Double(c.controller.pi.ki),
       |c, v| c.controller.pi.ki = v.f64()),
    p!("pi.trim_limit_pct", Double, "20.0", Range::closed(0.0, 100.0), &[], false,
       "|trim| limit, % duty (anti-windup clamps the integral here)",
       |c| V::Double(c.controller.pi.trim_limit_pct),
       |c, v| c.controller.pi.trim_limit_pct = v.f64()),
    p!("diagnostics_period_s", Double, "1.0", SECONDS, &[], true,
       "/diagnostics period, s",
       |c| V::Double(c.diagnostics_period_s),
       |c, v| c.diagnostics_period_s = v.f64()),
    p!("qos.terrain_class", String, "reliable", None, QOS_CHOICES, true,
       "terrain_class subscription: reliable (keep-last qos.depth) or sensor_data (best effort, 5)",
       |c| V::String(qos_name(c.terrain_qos).into()),
       |c, v| c.terrain_qos = qos_of(v)),
    p!("qos.wheel_state", String, "reliable", None, QOS_CHOICES, true,
       "wheel_state subscription: reliable or sensor_data",
       |c| V::String(qos_name(c.wheel_state_qos).into()),
       |c, v| c.wheel_state_qos = qos_of(v)),
    p!("qos.pwm_setpoint", String, "reliable", None, QOS_CHOICES, true,
       "pwm_setpoint publisher: reliable or sensor_data",
       |c| V::String(qos_name(c.pwm_qos).into()),
       |c, v| c.pwm_qos = qos_of(v)),
    p!("qos.depth", Integer, "10", Range::closed(1.0, 100_000.0), &[], true,
       "keep-last depth of reliable topics",
       |c| V::Integer(c.qos_depth as i64),
       |c, v| c.qos_depth = v.int()),
    p!("use_sim_time", Bool, "false", None, &[], true,
       "follow /clock (rosgraph_msgs/msg/Clock) instead of the wall clock",
       |c| V::Bool(c.use_sim_time),
       |c, v| c.use_sim_time = v.bool()),
];

/// The declared parameter called `name`.
pub fn find(name: &str) -> Option<&'static Param> {
    PARAMETERS.iter().find(|p| p.name == name)
}

/// Why a value was not applied.
#[derive(Debug, Clone, PartialEq)]
pub enum Refusal {
    /// Not a declared parameter.
    Undeclared,
    /// Declared, but the value breaks its rules.
    Invalid(String),
}

/// Where a parameter at its default comes from (as errors name it).
const BUILT_IN_DEFAULT: &str = "built-in default";

impl NodeConfig {
    /// Every parameter at its table default, root namespace, domain 0.
    pub fn defaults() -> Result<NodeConfig> {
        let mut cfg = NodeConfig {
            node_name: DEFAULT_NODE_NAME.to_string(),
            namespace: "/".to_string(),
            domain_id: 0,
            controller: ControllerParams::default(),
            table_file: PathBuf::new(),
            table_fingerprint: None,
            pwm_rate_hz: 20.0,
            diagnostics_period_s: 1.0,
            simulation_budget_s: 0.5,
            terrain_qos: InputQos::Reliable,
            wheel_state_qos: InputQos::Reliable,
            pwm_qos: InputQos::Reliable,
            qos_depth: 10,
            use_sim_time: false,
            topics: Topics {
                terrain_class: "/terrain_class".into(),
                wheel_state: "/wheel_state".into(),
                wheel_reconfig: "/wheel_reconfig".into(),
                pwm_setpoint: "/pwm_setpoint".into(),
                diagnostics: "/diagnostics".into(),
            },
            ros: RosArgs::default(),
            warnings: Vec::new(),
            explicit: Default::default(),
        };
        for p in PARAMETERS {
            let v: Value =
                serde_yaml::from_str(p.default).map_err(|e| Error::yaml("defaults", &e))?;
            cfg.set_checked(p.name, &v, BUILT_IN_DEFAULT)?;
        }
        Ok(cfg)
    }

    /// The value of a declared parameter.
    pub fn get(&self, name: &str) -> Option<ParamValue> {
        find(name).map(|p| (p.get)(self))
    }

    /// Applies one value by the table's rules and the controller's own checks; on a
    /// refusal nothing is changed.
    pub fn try_set(&mut self, name: &str, v: &ParamValue) -> std::result::Result<(), Refusal> {
        let p = find(name).ok_or(Refusal::Undeclared)?;
        let v = p.check(v).map_err(Refusal::Invalid)?;
        let mut next = self.clone();
        (p.set)(&mut next, &v);
        next.controller
            .validate()
            .map_err(|e| Refusal::Invalid(e.to_string()))?;
        *self = next;
        Ok(())
    }

    /// As [`NodeConfig::try_set`] for a YAML value from `at` (a file or `-p`).
    fn set_checked(&mut self, name: &str, v: &Value, at: &str) -> Result<()> {
        let err = |msg: String| Error::Config {
            file: PathBuf::from(at),
            line: None,
            msg: format!("parameter '{name}': {msg}"),
        };
        let shown = || {
            serde_yaml::to_string(v)
                .unwrap_or_default()
                .trim()
                .to_string()
        };
        let pv = ParamValue::from_yaml(v)
            .ok_or_else(|| err(format!("{} is not a ROS parameter value", shown())))?;
        match self.try_set(name, &pv) {
            Ok(()) => {
                if at != BUILT_IN_DEFAULT {
                    self.explicit.insert(name.to_string());
                }
                Ok(())
            }
            Err(Refusal::Undeclared) => Err(err("not declared".into())),
            Err(Refusal::Invalid(why)) => Err(err(why)),
        }
    }

    /// `/ns/node`.
    pub fn fqn(&self) -> String {
        resolve(&self.namespace, &self.node_name, &self.node_name)
    }

    /// Where the table comes from, as errors and `--check` name it.
    pub fn table_origin(&self) -> String {
        if self.table_file.as_os_str().is_empty() {
            "built-in config/lookup_table.yaml".to_string()
        } else {
            self.table_file.display().to_string()
        }
    }

    /// Loads the table the node runs on ([`NodeConfig::load_table`]) and gives the `motor.*`
    /// parameters no file or `-p` set the motor of the table's rover (the table embeds its
    /// rover, so a table built for another rover brings its motor).
    pub fn load_table_and_motor(&mut self) -> Result<Table> {
        let table = self.load_table()?;
        let t = &table.rover.motor;
        let set = |n: &str| self.explicit.contains(n);
        let mut m = self.controller.motor.clone();
        if !set("motor.voltage_v") {
            m.voltage_v = t.voltage_v;
        }
        if !set("motor.stall_torque_nm") {
            m.stall_torque_nm = t.stall_torque_nm;
        }
        if !set("motor.no_load_speed_rpm") {
            m.no_load_speed_rpm = t.no_load_speed_rpm;
        }
        if !set("motor.stall_current_a") {
            m.stall_current_a = t.stall_current_a;
        }
        if !set("motor.no_load_current_a") {
            m.no_load_current_a = t.no_load_current_a;
        }
        if !set("motor.law") {
            m.law = t.law;
        }
        self.controller.motor = m;
        self.controller.validate()?;
        Ok(table)
    }

    /// Loads the table the node runs on (file or built-in), checking the fingerprint.
    pub fn load_table(&self) -> Result<Table> {
        let fp = self.table_fingerprint.as_deref();
        if self.table_file.as_os_str().is_empty() {
            Table::from_yaml(BUILTIN_TABLE, &self.table_origin(), fp)
        } else {
            Table::load(&self.table_file, fp)
        }
    }
}

/// Builds the node configuration: defaults, parameter files (given order, `extra_files`
/// first), then `-p` overrides, remaps, and the domain id (`ROS_DOMAIN_ID` value).
pub fn load(extra_files: &[PathBuf], args: &RosArgs, domain: Option<&str>) -> Result<NodeConfig> {
    let names = NodeNames::new(args, DEFAULT_NODE_NAME)?;
    let mut cfg = NodeConfig::defaults()?;
    cfg.domain_id = domain_id_from(domain)?;
    cfg.node_name = names.node_name.clone();
    cfg.namespace = names.namespace.clone();
    cfg.ros = args.clone();
    cfg.warnings = args.warnings.clone();
    let files: Vec<&PathBuf> = extra_files.iter().chain(&args.params_files).collect();
    for f in files {
        let text = std::fs::read_to_string(f).map_err(|e| Error::io(f, e))?;
        apply_file(&mut cfg, f, &text)?;
    }
    for (rule, value) in &args.params {
        let (prefix, name) = split_node_prefix(rule);
        if prefix.is_some_and(|p| p != DEFAULT_NODE_NAME && p != cfg.node_name) {
            continue;
        }
        let at = format!("--ros-args -p {rule}:={value}");
        if find(name).is_none() {
            cfg.warnings.push(format!(
                "{at}: '{name}' is not a parameter of this node; ignored"
            ));
            continue;
        }
        let v: Value = serde_yaml::from_str(value).unwrap_or(Value::String(value.clone()));
        cfg.set_checked(name, &v, &at)?;
    }
    cfg.topics = Topics {
        terrain_class: names.topic(interface::TERRAIN_CLASS.name)?,
        wheel_state: names.topic(interface::WHEEL_STATE.name)?,
        wheel_reconfig: names.topic(interface::WHEEL_RECONFIG.name)?,
        pwm_setpoint: names.topic(interface::PWM_SETPOINT.name)?,
        diagnostics: names.topic(interface::DIAGNOSTICS.name)?,
    };
    cfg.controller.validate()?;
    Ok(cfg)
}

/// Whether a params-file node pattern (`/**`, `/**/node`, `/ns/*`, …) names `fqn`.
pub fn pattern_matches(pattern: &str, fqn: &str) -> bool {
    fn go(p: &[&str], n: &[&str]) -> bool {
        match (p.first(), n.first()) {
            (None, None) => true,
            (Some(&"**"), _) => go(&p[1..], n) || (!n.is_empty() && go(p, &n[1..])),
            (Some(&"*"), Some(_)) => go(&p[1..], &n[1..]),
            (Some(a), Some(b)) if a == b => go(&p[1..], &n[1..]),
            _ => false,
        }
    }
    let split = |s: &str| -> Vec<String> {
        s.split('/')
            .filter(|t| !t.is_empty())
            .map(str::to_string)
            .collect()
    };
    let p = split(pattern);
    let n = split(fqn);
    let p: Vec<&str> = p.iter().map(String::as_str).collect();
    let n: Vec<&str> = n.iter().map(String::as_str).collect();
    go(&p, &n)
}

/// Node sections of a params file: (pattern, its `ros__parameters` value).
fn sections<'a>(
    prefix: &str,
    map: &'a serde_yaml::Mapping,
    out: &mut Vec<(String, &'a Value)>,
    warnings: &mut Vec<String>,
) {
    for (k, v) in map {
        let key = key_text(k);
        if key == "ros__parameters" {
            out.push((format!("/{}", prefix.trim_matches('/')), v));
            continue;
        }
        let path = format!("{}/{}", prefix.trim_end_matches('/'), key.trim_matches('/'));
        match v {
            Value::Mapping(m) => sections(&path, m, out, warnings),
            _ => warnings.push(format!(
                "'{path}' is neither a namespace nor a node section (no ros__parameters); ignored"
            )),
        }
    }
}

fn key_text(k: &Value) -> String {
    match k {
        Value::String(s) => s.clone(),
        other => serde_yaml::to_string(other)
            .unwrap_or_default()
            .trim()
            .to_string(),
    }
}

fn apply_file(cfg: &mut NodeConfig, path: &Path, text: &str) -> Result<()> {
    let doc: Value = serde_yaml::from_str(text).map_err(|e| Error::yaml_in(path, text, &e))?;
    let cfg_err = |line: Option<usize>, msg: String| Error::Config {
        file: path.to_path_buf(),
        line,
        msg,
    };
    let Value::Mapping(top) = doc else {
        return Err(cfg_err(
            None,
            "expected '<node>: ros__parameters: …' (e.g. '/**:' or '/ns/node:')".into(),
        ));
    };
    let fqn = cfg.fqn();
    let mut found = Vec::new();
    let mut warnings = Vec::new();
    sections("", &top, &mut found, &mut warnings);
    let here = path.display();
    let mut used = false;
    for (pattern, params) in found {
        if !pattern_matches(&pattern, &fqn) {
            let hint = if pattern.rsplit('/').next() == Some(cfg.node_name.as_str()) {
                format!(
                    " (this node is {fqn}: write {fqn} or /**/{})",
                    cfg.node_name
                )
            } else {
                String::new()
            };
            warnings.push(format!(
                "{here}: section '{pattern}' is for another node{hint}; ignored"
            ));
            continue;
        }
        used = true;
        let Value::Mapping(_) = params else {
            return Err(cfg_err(
                line_of(text, "ros__parameters"),
                format!("'{pattern}': ros__parameters is not a map"),
            ));
        };
        let mut flat = Vec::new();
        flatten("", params, &mut flat);
        for (name, value) in flat {
            let line = line_of(text, name.rsplit('.').next().unwrap_or(&name));
            let at = format!(
                "{here}{}",
                line.map(|l| format!(":{l}")).unwrap_or_default()
            );
            if find(&name).is_none() {
                warnings.push(format!(
                    "{at}: '{name}' is not a parameter of this node; ignored"
                ));
                continue;
            }
            cfg.set_checked(&name, &value, &at)?;
        }
    }
    if !used {
        warnings.push(format!(
            "{here}: no section for this node ({fqn}); nothing applied from it"
        ));
    }
    cfg.warnings.extend(warnings);
    Ok(())
}

/// 1-based line of the first `key:` in the text.
fn line_of(text: &str, key: &str) -> Option<usize> {
    let pat = format!("{key}:");
    let quoted = format!("\"{key}\":");
    text.lines()
        .position(|l| {
            let t = l.trim_start();
            t.starts_with(&pat) || t.starts_with(&quoted)
        })
        .map(|i| i + 1)
}

fn flatten(prefix: &str, v: &Value, out: &mut Vec<(String, Value)>) {
    match v {
        Value::Mapping(m) => {
            for (k, v) in m {
                let k = key_text(k);
                let name = if prefix.is_empty() {
                    k
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&name, v, out);
            }
        }
        other => out.push((prefix.to_string(), other.clone())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patterns_match_as_rcl_wildcards() {
        assert!(pattern_matches("/**", "/a/b/node"));
        assert!(pattern_matches("/**/node", "/node"));
        assert!(pattern_matches("/**/node", "/a/b/node"));
        assert!(pattern_matches("/*/node", "/a/node"));
        assert!(!pattern_matches("/*/node", "/node"));
        assert!(pattern_matches("/a/node", "/a/node"));
        assert!(!pattern_matches("/node", "/a/node"));
        assert!(!pattern_matches("/**/other", "/a/node"));
    }

    #[test]
    fn shipped_file_is_every_parameter_at_its_default() {
        let doc: Value = serde_yaml::from_str(NODE_YAML).unwrap();
        let params = &doc["/**/wheel_reconfig"]["ros__parameters"];
        let mut flat = Vec::new();
        flatten("", params, &mut flat);
        let names: Vec<&str> = flat.iter().map(|(n, _)| n.as_str()).collect();
        let declared: Vec<&str> = PARAMETERS.iter().map(|p| p.name).collect();
        assert_eq!(names, declared, "config/node.yaml and PARAMETERS differ");
        let d = NodeConfig::defaults().unwrap();
        for (name, v) in flat {
            let from_file = find(&name)
                .unwrap()
                .check(&ParamValue::from_yaml(&v).unwrap());
            assert_eq!(from_file.unwrap(), d.get(&name).unwrap(), "{name}");
        }
    }

    #[test]
    fn refused_set_changes_nothing() {
        let mut c = NodeConfig::defaults().unwrap();
        let before = c.clone();
        let r = c.try_set("dwell_time_s", &ParamValue::Double(-1.0));
        assert!(matches!(r, Err(Refusal::Invalid(ref m)) if m.contains("from 0 to 3600")));
        let r = c.try_set("dwell_time_s", &ParamValue::String("x".into()));
        assert!(matches!(r, Err(Refusal::Invalid(ref m)) if m.contains("expected double")));
        assert_eq!(
            c.try_set("nope", &ParamValue::Bool(true)),
            Err(Refusal::Undeclared)
        );
        assert_eq!(c, before);
        c.try_set("dwell_time_s", &ParamValue::Integer(2)).unwrap();
        assert_eq!(c.controller.dwell_time_s, 2.0);
    }
}
