//! Node parameters from ROS 2 parameter YAML files and ROS's own command-line forms
//! (`--ros-args -p name:=value -r from:=to --params-file F -r __ns:=/rover -r __node:=name`),
//! plus `ROS_DOMAIN_ID`; ros2-client parses none of these (SPEC §9).
//!
//! Parameter files have the ROS layout `<node>: ros__parameters: {…}` (node key: the node
//! name, `/ns/node`, or `/**`); nested maps become dotted names (`pi.kp`). Unknown names and
//! bad values are errors that name the parameter and where it came from.

use std::path::{Path, PathBuf};

use serde_yaml::Value;

use crate::control::{ControllerParams, StaleAction};
use crate::error::{Error, Result};
use crate::physics::MotorLaw;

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
    /// Replace the `wheel_reconfig` writer before each publish so that a late joiner gets
    /// only the last sample (works around SPEC §9's transient-local history).
    pub latch_single_sample: bool,
    /// 0: new writer before each publish; > 0: publish, then swap writers after this, s.
    pub latch_swap_delay_s: f64,
    pub topics: Topics,
    /// Dwell, timeouts, the PWM tick and stamps follow `/clock` instead of the wall clock.
    pub use_sim_time: bool,
}

/// Every parameter: name, type and meaning (also the text of `config/node.yaml`).
pub const PARAMETERS: &[(&str, &str, &str)] = &[
    ("table_file", "string", "look-up table file"),
    (
        "table_fingerprint",
        "string",
        "expected table fingerprint; empty: not checked",
    ),
    (
        "wheel_names",
        "string[]",
        "wheel names, order of every per-wheel array",
    ),
    ("frame_id", "string", "frame_id of published headers"),
    (
        "confidence_threshold",
        "double",
        "terrain labels below this confidence are ignored",
    ),
    (
        "dwell_time_s",
        "double",
        "a new decision must hold this long before it is commanded",
    ),
    (
        "hysteresis",
        "double",
        "look-up hold, fraction of a grid spacing (0 to 0.5)",
    ),
    (
        "terrain_timeout_s",
        "double",
        "terrain_class older than this is stale",
    ),
    (
        "wheel_state_timeout_s",
        "double",
        "wheel_state older than this is stale",
    ),
    ("stale_action", "string", "stop or hold"),
    ("target_speed_m_s", "double", "commanded ground speed"),
    ("wheel_load_n", "double", "static vertical load per wheel"),
    (
        "radius_tolerance_m",
        "double",
        "a wheel this close to the target is there",
    ),
    (
        "retry_s",
        "double",
        "re-send to an idle actuator off target after this",
    ),
    ("on_demand", "bool", "simulate on a table miss"),
    (
        "simulation_budget_s",
        "double",
        "time budget of one on-demand decision",
    ),
    ("cache_size", "int", "on-demand result cache entries"),
    ("pwm_rate_hz", "double", "pwm_setpoint publishing rate"),
    ("diagnostics_period_s", "double", "/diagnostics period"),
    (
        "latch_single_sample",
        "bool",
        "late joiners of wheel_reconfig get only the last sample",
    ),
    ("qos.terrain_class", "string", "reliable or sensor_data"),
    ("qos.wheel_state", "string", "reliable or sensor_data"),
    ("qos.pwm_setpoint", "string", "reliable or sensor_data"),
    ("qos.depth", "int", "keep-last depth of reliable topics"),
    ("motor.voltage_v", "double", "supply voltage"),
    (
        "motor.stall_torque_nm",
        "double",
        "stall torque at 100 % duty",
    ),
    (
        "motor.no_load_speed_rpm",
        "double",
        "no-load speed at 100 % duty",
    ),
    ("motor.stall_current_a", "double", "stall current"),
    ("motor.no_load_current_a", "double", "no-load current"),
    ("motor.law", "string", "thesis or armature"),
    ("pi.enabled", "bool", "PI trim on measured wheel speed"),
    ("pi.kp", "double", "proportional gain, %/(rad/s)"),
    ("pi.ki", "double", "integral gain, %/(rad/s s)"),
    ("pi.trim_limit_pct", "double", "trim limit, percent duty"),
];

/// Parsed `--ros-args`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RosArgs {
    /// `-p name:=value`, in order.
    pub params: Vec<(String, String)>,
    /// `-r from:=to` (node-prefixed `node:from:=to` kept with its prefix).
    pub remaps: Vec<(String, String)>,
    pub params_files: Vec<PathBuf>,
    /// `--log-level LEVEL` (`None`) or `--log-level NAME:=LEVEL`, in order.
    pub log_levels: Vec<(Option<String>, String)>,
    /// `--disable-rosout-logs`.
    pub disable_rosout: bool,
    /// `--disable-stdout-logs`.
    pub disable_stdout: bool,
}

fn arg_error(msg: String) -> Error {
    Error::Config {
        file: PathBuf::from("--ros-args"),
        line: None,
        msg,
    }
}

/// Parses the tokens after `--ros-args` (a leading `--ros-args` is skipped; `--` ends them).
pub fn parse_ros_args(tokens: &[String]) -> Result<RosArgs> {
    let mut out = RosArgs::default();
    let mut it = tokens.iter().peekable();
    if it.peek().map(|s| s.as_str()) == Some("--ros-args") {
        it.next();
    }
    while let Some(tok) = it.next() {
        let mut value = |flag: &str| {
            it.next()
                .cloned()
                .ok_or_else(|| arg_error(format!("{flag} needs a value")))
        };
        match tok.as_str() {
            "--ros-args" => {}
            "--" => break,
            "-p" | "--param" => {
                let v = value(tok)?;
                out.params.push(split_assign(&v, tok)?);
            }
            "-r" | "--remap" => {
                let v = value(tok)?;
                out.remaps.push(split_assign(&v, tok)?);
            }
            "--params-file" => out.params_files.push(PathBuf::from(value(tok)?)),
            "--log-level" => {
                let v = value(tok)?;
                out.log_levels.push(match v.split_once(":=") {
                    Some((n, l)) => (Some(n.to_string()), l.to_string()),
                    None => (None, v),
                });
            }
            "--disable-rosout-logs" => out.disable_rosout = true,
            "--enable-rosout-logs" => out.disable_rosout = false,
            "--disable-stdout-logs" => out.disable_stdout = true,
            "--enable-stdout-logs" => out.disable_stdout = false,
            other => {
                return Err(arg_error(format!(
                    "unsupported ROS argument '{other}' (supported: -p/--param name:=value, \
                     -r/--remap from:=to, --params-file FILE)"
                )))
            }
        }
    }
    Ok(out)
}

fn split_assign(s: &str, flag: &str) -> Result<(String, String)> {
    match s.split_once(":=") {
        Some((a, b)) if !a.is_empty() => Ok((a.to_string(), b.to_string())),
        _ => Err(arg_error(format!("{flag} '{s}': expected name:=value"))),
    }
}

/// `ROS_DOMAIN_ID` (unset or empty: 0; 0–232).
pub fn domain_id_from(value: Option<&str>) -> Result<u16> {
    let Some(v) = value.map(str::trim).filter(|v| !v.is_empty()) else {
        return Ok(0);
    };
    match v.parse::<u16>() {
        Ok(d) if d <= 232 => Ok(d),
        _ => Err(Error::Config {
            file: PathBuf::from("ROS_DOMAIN_ID"),
            line: None,
            msg: format!("'{v}' is not a domain id (an integer from 0 to 232)"),
        }),
    }
}

/// Checks a ROS name: letters, digits, `_` and `/` separators, no `//`, no trailing `/`.
fn check_name(what: &str, name: &str) -> Result<()> {
    let ok = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '/' || c == '~')
        && !name.contains("//")
        && (name == "/" || !name.ends_with('/'))
        && !name
            .split('/')
            .any(|p| p.chars().next().is_some_and(|c| c.is_ascii_digit()));
    if ok {
        Ok(())
    } else {
        Err(arg_error(format!(
            "{what} '{name}' is not a valid ROS name"
        )))
    }
}

/// Resolves a topic name against the namespace: absolute names stay, `~/x` is under the
/// node, anything else goes under the namespace; never a double slash (SPEC §9).
pub fn resolve(namespace: &str, node: &str, name: &str) -> String {
    let join = |a: &str, b: &str| {
        if a == "/" {
            format!("/{b}")
        } else {
            format!("{}/{b}", a.trim_end_matches('/'))
        }
    };
    if name.starts_with('/') {
        name.to_string()
    } else if let Some(rest) = name.strip_prefix("~/") {
        join(&join(namespace, node), rest)
    } else {
        join(namespace, name)
    }
}

/// Builds the node configuration: parameter files (given order), then `-p` overrides,
/// remaps, and the domain id (`ROS_DOMAIN_ID` value).
pub fn load(extra_files: &[PathBuf], args: &RosArgs, domain: Option<&str>) -> Result<NodeConfig> {
    let mut node_name = "wheel_reconfig".to_string();
    let mut namespace = "/".to_string();
    let mut topic_remaps = Vec::new();
    for (from, to) in &args.remaps {
        // Node-prefixed rules `node:from:=to` apply to this node only (checked below).
        let (prefix, from) = match from.split_once(':') {
            Some((p, f)) => (Some(p), f),
            None => (None, from.as_str()),
        };
        match from {
            "__ns" => namespace = to.clone(),
            "__node" | "__name" => node_name = to.clone(),
            _ => topic_remaps.push((prefix.map(str::to_string), from.to_string(), to.clone())),
        }
    }
    if !namespace.starts_with('/') {
        namespace = format!("/{namespace}");
    }
    check_name("namespace (__ns)", &namespace)?;
    check_name("node name (__node)", &node_name)?;
    if node_name.contains('/') {
        return Err(arg_error(format!(
            "node name '{node_name}' must not contain '/'"
        )));
    }
    let mut cfg = NodeConfig {
        domain_id: domain_id_from(domain)?,
        controller: ControllerParams::default(),
        table_file: PathBuf::from("config/lookup_table.yaml"),
        table_fingerprint: None,
        pwm_rate_hz: 20.0,
        diagnostics_period_s: 1.0,
        simulation_budget_s: 0.5,
        terrain_qos: InputQos::Reliable,
        wheel_state_qos: InputQos::Reliable,
        pwm_qos: InputQos::Reliable,
        qos_depth: 10,
        latch_single_sample: true,
        latch_swap_delay_s: 0.2,
        use_sim_time: false,
        topics: Topics {
            terrain_class: String::new(),
            wheel_state: String::new(),
            wheel_reconfig: String::new(),
            pwm_setpoint: String::new(),
            diagnostics: String::new(),
        },
        node_name,
        namespace,
    };
    let files: Vec<&PathBuf> = extra_files.iter().chain(&args.params_files).collect();
    for f in files {
        apply_file(&mut cfg, f)?;
    }
    for (name, value) in &args.params {
        let v: Value = serde_yaml::from_str(value).unwrap_or(Value::String(value.clone()));
        set(
            &mut cfg,
            name,
            &v,
            &format!("--ros-args -p {name}:={value}"),
        )?;
    }
    let fqn = resolve(&cfg.namespace, &cfg.node_name, &cfg.node_name);
    let topic = |default: &str| -> Result<String> {
        let resolved = resolve(&cfg.namespace, &cfg.node_name, default);
        for (prefix, from, to) in &topic_remaps {
            if prefix
                .as_deref()
                .is_some_and(|p| p != cfg.node_name && p != fqn)
            {
                continue;
            }
            if resolve(&cfg.namespace, &cfg.node_name, from) == resolved {
                check_name(&format!("remap target for {from}"), to)?;
                return Ok(resolve(&cfg.namespace, &cfg.node_name, to));
            }
        }
        Ok(resolved)
    };
    cfg.topics = Topics {
        terrain_class: topic("terrain_class")?,
        wheel_state: topic("wheel_state")?,
        wheel_reconfig: topic("wheel_reconfig")?,
        pwm_setpoint: topic("pwm_setpoint")?,
        diagnostics: topic("/diagnostics")?,
    };
    cfg.controller.validate()?;
    Ok(cfg)
}

fn apply_file(cfg: &mut NodeConfig, path: &Path) -> Result<()> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let doc: Value = serde_yaml::from_str(&text).map_err(|e| Error::yaml(path, &e))?;
    let cfg_err = |line: Option<usize>, msg: String| Error::Config {
        file: path.to_path_buf(),
        line,
        msg,
    };
    let Value::Mapping(top) = doc else {
        return Err(cfg_err(
            None,
            "expected '<node name>: ros__parameters: …'".into(),
        ));
    };
    let fqn = resolve(&cfg.namespace, &cfg.node_name, &cfg.node_name);
    let names = [
        cfg.node_name.clone(),
        format!("/{}", cfg.node_name),
        fqn.clone(),
        fqn.trim_start_matches('/').to_string(),
        "/**".to_string(),
        format!("/**/{}", cfg.node_name),
    ];
    let mut found = false;
    for (k, v) in &top {
        let Some(key) = k.as_str() else { continue };
        if !names.iter().any(|n| n == key) {
            continue;
        }
        found = true;
        let params = v.get("ros__parameters").ok_or_else(|| {
            cfg_err(
                line_of(&text, key),
                format!("'{key}' has no 'ros__parameters' map"),
            )
        })?;
        let mut flat = Vec::new();
        flatten("", params, &mut flat);
        for (name, value) in flat {
            let at = format!(
                "{}{}",
                path.display(),
                line_of(&text, name.rsplit('.').next().unwrap_or(&name))
                    .map(|l| format!(":{l}"))
                    .unwrap_or_default()
            );
            set(cfg, &name, &value, &at)?;
        }
    }
    if !found {
        return Err(cfg_err(
            None,
            format!(
                "no parameters for node '{fqn}' (expected a top-level key '{}' or '/**')",
                cfg.node_name
            ),
        ));
    }
    Ok(())
}

/// 1-based line of the first `key:` in the text.
fn line_of(text: &str, key: &str) -> Option<usize> {
    let pat = format!("{key}:");
    text.lines()
        .position(|l| {
            let t = l.trim_start();
            t.starts_with(&pat) || t.starts_with(&format!("\"{key}\":"))
        })
        .map(|i| i + 1)
}

fn flatten(prefix: &str, v: &Value, out: &mut Vec<(String, Value)>) {
    match v {
        Value::Mapping(m) => {
            for (k, v) in m {
                let k = match k {
                    Value::String(s) => s.clone(),
                    other => serde_yaml::to_string(other)
                        .unwrap_or_default()
                        .trim()
                        .to_string(),
                };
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

fn bad(name: &str, at: &str, v: &Value, expected: &str) -> Error {
    let shown = serde_yaml::to_string(v).unwrap_or_default();
    Error::Config {
        file: PathBuf::from(at),
        line: None,
        msg: format!("parameter '{name}' = {}: expected {expected}", shown.trim()),
    }
}

fn f64_of(name: &str, at: &str, v: &Value) -> Result<f64> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        _ => Err(bad(name, at, v, "a finite number")),
    }
}

fn bool_of(name: &str, at: &str, v: &Value) -> Result<bool> {
    v.as_bool().ok_or_else(|| bad(name, at, v, "true or false"))
}

fn str_of(name: &str, at: &str, v: &Value) -> Result<String> {
    v.as_str()
        .map(str::to_string)
        .ok_or_else(|| bad(name, at, v, "a string"))
}

fn usize_of(name: &str, at: &str, v: &Value) -> Result<usize> {
    v.as_u64()
        .and_then(|x| usize::try_from(x).ok())
        .filter(|x| *x > 0 && *x <= 100_000)
        .ok_or_else(|| bad(name, at, v, "an integer from 1 to 100000"))
}

fn positive_of(name: &str, at: &str, v: &Value) -> Result<f64> {
    let x = f64_of(name, at, v)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(bad(name, at, v, "a number greater than zero"))
    }
}

/// A positive duration of at most an hour (tokio timers take it as `Duration`).
fn seconds_of(name: &str, at: &str, v: &Value) -> Result<f64> {
    let x = positive_of(name, at, v)?;
    if x <= 3600.0 {
        Ok(x)
    } else {
        Err(bad(name, at, v, "at most 3600 (seconds)"))
    }
}

fn qos_of(name: &str, at: &str, v: &Value) -> Result<InputQos> {
    match v.as_str() {
        Some("reliable") => Ok(InputQos::Reliable),
        Some("sensor_data") => Ok(InputQos::SensorData),
        _ => Err(bad(name, at, v, "'reliable' or 'sensor_data'")),
    }
}

/// Sets one parameter; `at` says where the value came from.
fn set(cfg: &mut NodeConfig, name: &str, v: &Value, at: &str) -> Result<()> {
    let c = &mut cfg.controller;
    match name {
        "table_file" => cfg.table_file = PathBuf::from(str_of(name, at, v)?),
        "table_fingerprint" => {
            let s = str_of(name, at, v)?;
            cfg.table_fingerprint = (!s.is_empty()).then_some(s);
        }
        "wheel_names" => {
            let list = v
                .as_sequence()
                .ok_or_else(|| bad(name, at, v, "a list of strings"))?;
            c.wheel_names = list
                .iter()
                .map(|x| str_of(name, at, x))
                .collect::<Result<_>>()?;
        }
        "frame_id" => c.frame_id = str_of(name, at, v)?,
        "confidence_threshold" => c.confidence_threshold = f64_of(name, at, v)?,
        "dwell_time_s" => c.dwell_time_s = f64_of(name, at, v)?,
        "hysteresis" => c.hysteresis = f64_of(name, at, v)?,
        "terrain_timeout_s" => c.terrain_timeout_s = positive_of(name, at, v)?,
        "wheel_state_timeout_s" => c.wheel_state_timeout_s = positive_of(name, at, v)?,
        "stale_action" => {
            c.stale_action = str_of(name, at, v)?
                .parse::<StaleAction>()
                .map_err(|_| bad(name, at, v, "'stop' or 'hold'"))?
        }
        "target_speed_m_s" => c.target_speed_m_s = f64_of(name, at, v)?,
        "wheel_load_n" => c.wheel_load_n = positive_of(name, at, v)?,
        "radius_tolerance_m" => c.radius_tolerance_m = positive_of(name, at, v)?,
        "retry_s" => c.retry_s = positive_of(name, at, v)?,
        "on_demand" => c.on_demand = bool_of(name, at, v)?,
        "simulation_budget_s" => cfg.simulation_budget_s = seconds_of(name, at, v)?,
        "cache_size" => c.cache_size = usize_of(name, at, v)?,
        "pwm_rate_hz" => {
            let x = positive_of(name, at, v)?;
            if x > 1000.0 {
                return Err(bad(name, at, v, "at most 1000 Hz"));
            }
            cfg.pwm_rate_hz = x;
        }
        "diagnostics_period_s" => cfg.diagnostics_period_s = seconds_of(name, at, v)?,
        "latch_single_sample" => cfg.latch_single_sample = bool_of(name, at, v)?,
        "use_sim_time" => cfg.use_sim_time = bool_of(name, at, v)?,
        "latch_swap_delay_s" => {
            let x = f64_of(name, at, v)?;
            if !(0.0..=60.0).contains(&x) {
                return Err(bad(name, at, v, "a number from 0 to 60 (seconds)"));
            }
            cfg.latch_swap_delay_s = x;
        }
        "qos.terrain_class" => cfg.terrain_qos = qos_of(name, at, v)?,
        "qos.wheel_state" => cfg.wheel_state_qos = qos_of(name, at, v)?,
        "qos.pwm_setpoint" => cfg.pwm_qos = qos_of(name, at, v)?,
        "qos.depth" => cfg.qos_depth = usize_of(name, at, v)?,
        "motor.voltage_v" => c.motor.voltage_v = positive_of(name, at, v)?,
        "motor.stall_torque_nm" => c.motor.stall_torque_nm = positive_of(name, at, v)?,
        "motor.no_load_speed_rpm" => c.motor.no_load_speed_rpm = positive_of(name, at, v)?,
        "motor.stall_current_a" => c.motor.stall_current_a = positive_of(name, at, v)?,
        "motor.no_load_current_a" => c.motor.no_load_current_a = f64_of(name, at, v)?,
        "motor.law" => {
            c.motor.law = match v.as_str() {
                Some("thesis") => MotorLaw::Thesis,
                Some("armature") => MotorLaw::Armature,
                _ => return Err(bad(name, at, v, "'thesis' or 'armature'")),
            }
        }
        "pi.enabled" => c.pi.enabled = bool_of(name, at, v)?,
        "pi.kp" => c.pi.kp = f64_of(name, at, v)?,
        "pi.ki" => c.pi.ki = f64_of(name, at, v)?,
        "pi.trim_limit_pct" => c.pi.trim_limit_pct = f64_of(name, at, v)?,
        _ => {
            let known: Vec<&str> = PARAMETERS.iter().map(|p| p.0).collect();
            return Err(Error::Config {
                file: PathBuf::from(at),
                line: None,
                msg: format!("unknown parameter '{name}' (known: {})", known.join(", ")),
            });
        }
    }
    // Range checks name the parameter too.
    cfg.controller.validate().map_err(|e| Error::Config {
        file: PathBuf::from(at),
        line: None,
        msg: format!("parameter '{name}': {e}"),
    })
}
