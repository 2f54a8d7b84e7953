//! ROS names and rcl's command-line forms, one home for the node, the HIL plant and the
//! recorder (ros2-client parses none of them).
//!
//! Arguments follow rcl: `--ros-args` opens a ROS section, `--` closes it, several sections
//! may appear and everything outside them belongs to the program. Inside a section:
//! `-p/--param [node:]name:=value`, `-r/--remap [node:]from:=to` (including `__ns`,
//! `__node`/`__name`), `--params-file FILE`, `-e/--enclave E` (accepted, security is not
//! supported), `--log-level [name:=]LEVEL`, `--enable-/--disable-rosout-logs`,
//! `--enable-/--disable-stdout-logs`, `--enable-/--disable-external-lib-logs` and
//! `--log-config-file FILE` (accepted, ignored). A rule with a `node:` prefix applies only to
//! the node of that name. Name resolution and remapping follow rcl: relative names go under
//! the namespace, `~/x` under the node, the first matching rule wins.

use std::path::PathBuf;

use crate::error::{Error, Result};

/// Parsed ROS arguments (all `--ros-args` sections of a command line).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RosArgs {
    /// `-p name:=value`, in order; a node prefix stays in the name (`node:name`).
    pub params: Vec<(String, String)>,
    /// `-r from:=to`, in order; a node prefix stays in `from` (`node:from`).
    pub remaps: Vec<(String, String)>,
    pub params_files: Vec<PathBuf>,
    /// `-e/--enclave` (security is not supported: accepted with a warning).
    pub enclave: Option<String>,
    /// `--log-level LEVEL` (`None`) and `--log-level NAME:=LEVEL`, in order; levels lower case.
    pub log_levels: Vec<(Option<String>, String)>,
    /// `--disable-rosout-logs`.
    pub disable_rosout: bool,
    /// `--disable-stdout-logs`.
    pub disable_stdout: bool,
    /// Things accepted but not acted on, to be said once at start-up.
    pub warnings: Vec<String>,
}

fn arg_error(msg: String) -> Error {
    Error::Config {
        file: PathBuf::from("--ros-args"),
        line: None,
        msg,
    }
}

const LOG_LEVELS: [&str; 6] = ["debug", "info", "warn", "error", "fatal", "unset"];

/// Splits a command line's tail into ROS arguments and the program's own arguments
/// (everything outside `--ros-args … [--]` sections, in order).
pub fn split_args(tokens: &[String]) -> Result<(RosArgs, Vec<String>)> {
    parse(tokens, false)
}

/// Parses tokens that are all ROS arguments (a leading `--ros-args` is optional); anything
/// after a closing `--` is an error, as nothing else would read it.
pub fn parse_ros_args(tokens: &[String]) -> Result<RosArgs> {
    let (ros, rest) = parse(tokens, true)?;
    if let Some(first) = rest.first() {
        return Err(arg_error(format!(
            "'{first}' after '--' (which closes --ros-args) is not a ROS argument and this \
             command takes none there; put its own flags before --ros-args"
        )));
    }
    Ok(ros)
}

fn parse(tokens: &[String], start_in_ros: bool) -> Result<(RosArgs, Vec<String>)> {
    let mut out = RosArgs::default();
    let mut rest = Vec::new();
    let mut in_ros = start_in_ros;
    let mut it = tokens.iter();
    while let Some(tok) = it.next() {
        if !in_ros {
            if tok == "--ros-args" {
                in_ros = true;
            } else {
                rest.push(tok.clone());
            }
            continue;
        }
        let mut value = |flag: &str| {
            it.next()
                .cloned()
                .ok_or_else(|| arg_error(format!("{flag} needs a value")))
        };
        match tok.as_str() {
            "--ros-args" => {}
            "--" => in_ros = false,
            "-p" | "--param" => {
                let v = value(tok)?;
                out.params.push(split_assign(&v, tok)?);
            }
            "-r" | "--remap" => {
                let v = value(tok)?;
                out.remaps.push(split_assign(&v, tok)?);
            }
            "--params-file" => out.params_files.push(PathBuf::from(value(tok)?)),
            "-e" | "--enclave" => {
                let e = value(tok)?;
                out.warnings.push(format!(
                    "{tok} {e}: ROS 2 security (SROS2 enclaves) is not supported; \
                     communication is unauthenticated and unencrypted"
                ));
                out.enclave = Some(e);
            }
            "--log-level" => {
                let v = value(tok)?;
                let (name, level) = match v.split_once(":=") {
                    Some((n, l)) if !n.is_empty() => (Some(n.to_string()), l),
                    Some(_) => return Err(arg_error(format!("--log-level '{v}': empty name"))),
                    None => (None, v.as_str()),
                };
                let level = level.to_ascii_lowercase();
                if !LOG_LEVELS.contains(&level.as_str()) {
                    return Err(arg_error(format!(
                        "--log-level '{v}': unknown level (one of {})",
                        LOG_LEVELS.join(", ")
                    )));
                }
                out.log_levels.push((name, level));
            }
            "--log-config-file" => {
                let f = value(tok)?;
                out.warnings.push(format!(
                    "--log-config-file {f}: not supported (use --log-level or RUST_LOG); ignored"
                ));
            }
            "--disable-rosout-logs" => out.disable_rosout = true,
            "--enable-rosout-logs" => out.disable_rosout = false,
            "--disable-stdout-logs" => out.disable_stdout = true,
            "--enable-stdout-logs" => out.disable_stdout = false,
            "--disable-external-lib-logs" | "--enable-external-lib-logs" => {}
            other => {
                return Err(arg_error(format!(
                    "unsupported ROS argument '{other}' (supported: -p/--param name:=value, \
                     -r/--remap from:=to, --params-file FILE, -e/--enclave E, \
                     --log-level [name:=]LEVEL, --enable-/--disable-rosout-logs, \
                     --enable-/--disable-stdout-logs, --log-config-file FILE; '--' ends them)"
                )))
            }
        }
    }
    Ok((out, rest))
}

fn split_assign(s: &str, flag: &str) -> Result<(String, String)> {
    match s.split_once(":=") {
        Some((a, b)) if !a.is_empty() && !a.ends_with(':') => Ok((a.to_string(), b.to_string())),
        _ => Err(arg_error(format!("{flag} '{s}': expected name:=value"))),
    }
}

/// `node:rest` → (`Some(node)`, `rest`); no prefix → (`None`, all).
pub fn split_node_prefix(s: &str) -> (Option<&str>, &str) {
    match s.split_once(':') {
        Some((node, rest)) => (Some(node), rest),
        None => (None, s),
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

/// A ROS name: tokens of letters, digits and `_` (not starting with a digit) separated by
/// single `/`; an optional leading `/` or `~/`; no trailing `/` (except the root `/`).
pub fn check_name(what: &str, name: &str) -> Result<()> {
    let body = name
        .strip_prefix("~/")
        .or_else(|| name.strip_prefix('/'))
        .unwrap_or(name);
    let ok = name == "/"
        || (!body.is_empty()
            && body.split('/').all(|t| {
                !t.is_empty()
                    && !t.starts_with(|c: char| c.is_ascii_digit())
                    && t.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            }));
    if ok {
        Ok(())
    } else {
        Err(arg_error(format!(
            "{what} '{name}' is not a valid ROS name"
        )))
    }
}

/// Resolves a name against the namespace: absolute names stay, `~/x` is under the node,
/// anything else goes under the namespace; never a double slash.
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

/// A node's name, namespace and the topic remaps that apply to it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NodeNames {
    pub node_name: String,
    /// Absolute namespace (`/` or `/rover`, no trailing `/`).
    pub namespace: String,
    /// `(from, to)` of the rules for this node, in order.
    remaps: Vec<(String, String)>,
}

impl NodeNames {
    /// Applies the `-r` rules to a node called `default_node`: `__node`/`__name` and `__ns`
    /// (first matching rule wins, as in rcl); rules prefixed with another node's name are
    /// left alone.
    pub fn new(ros: &RosArgs, default_node: &str) -> Result<NodeNames> {
        let mine = |prefix: Option<&str>| prefix.is_none_or(|p| p == default_node);
        let first = |key: &[&str]| {
            ros.remaps.iter().find_map(|(from, to)| {
                let (p, f) = split_node_prefix(from);
                (mine(p) && key.contains(&f)).then(|| to.clone())
            })
        };
        let node_name = first(&["__node", "__name"]).unwrap_or_else(|| default_node.to_string());
        let mut namespace = first(&["__ns"]).unwrap_or_else(|| "/".to_string());
        if !namespace.starts_with('/') {
            namespace = format!("/{namespace}");
        }
        if namespace.len() > 1 && namespace.ends_with('/') {
            namespace.pop();
        }
        check_name("namespace (__ns)", &namespace)?;
        if namespace.contains('~') {
            return Err(arg_error(format!(
                "namespace '{namespace}' must not contain '~'"
            )));
        }
        check_name("node name (__node)", &node_name)?;
        if node_name.contains('/') || node_name.starts_with('~') {
            return Err(arg_error(format!(
                "node name '{node_name}' must be a single token (no '/')"
            )));
        }
        let remaps = ros
            .remaps
            .iter()
            .filter_map(|(from, to)| {
                let (p, f) = split_node_prefix(from);
                let applies = p.is_none_or(|p| p == default_node || p == node_name);
                (applies && !f.starts_with("__")).then(|| (f.to_string(), to.clone()))
            })
            .collect();
        Ok(NodeNames {
            node_name,
            namespace,
            remaps,
        })
    }

    /// `/ns/node`.
    pub fn fqn(&self) -> String {
        resolve(&self.namespace, &self.node_name, &self.node_name)
    }

    /// The absolute name of a topic whose default name is `default`, after remapping.
    pub fn topic(&self, default: &str) -> Result<String> {
        let resolved = self.resolve(default);
        for (from, to) in &self.remaps {
            check_name("remap source", from)?;
            if self.resolve(from) == resolved {
                check_name(&format!("remap target for {from}"), to)?;
                return Ok(self.resolve(to));
            }
        }
        Ok(resolved)
    }

    /// Resolves a name in this node's namespace (no remapping).
    pub fn resolve(&self, name: &str) -> String {
        resolve(&self.namespace, &self.node_name, name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(s: &str) -> Vec<String> {
        s.split_whitespace().map(str::to_string).collect()
    }

    #[test]
    fn sections_and_double_dash() {
        let (ros, rest) = split_args(&toks(
            "--ros-args -p a:=1 -- --check --ros-args -r x:=y --log-level w:=DEBUG -- --json",
        ))
        .unwrap();
        assert_eq!(rest, toks("--check --json"));
        assert_eq!(ros.params, vec![("a".into(), "1".into())]);
        assert_eq!(ros.remaps, vec![("x".into(), "y".into())]);
        assert_eq!(ros.log_levels, vec![(Some("w".into()), "debug".into())]);
    }

    #[test]
    fn other_nodes_rules_are_left_alone() {
        let ros = parse_ros_args(&toks(
            "-r other:__ns:=/foo -r other:__node:=x -r me:__ns:=/bar -r __ns:=/baz \
             -r other:a:=/o -r me:b:=/m",
        ))
        .unwrap();
        let n = NodeNames::new(&ros, "me").unwrap();
        assert_eq!(n.namespace, "/bar");
        assert_eq!(n.node_name, "me");
        assert_eq!(n.topic("a").unwrap(), "/bar/a");
        assert_eq!(n.topic("b").unwrap(), "/m");
        assert_eq!(n.topic("~/c").unwrap(), "/bar/me/c");
    }

    #[test]
    fn names_are_checked() {
        for bad in ["/a//b", "a/", "/1a", "a-b", ""] {
            assert!(check_name("x", bad).is_err(), "{bad}");
        }
        for good in ["/", "/a/b_c", "a", "~/x", "/a1/_b"] {
            assert!(check_name("x", good).is_ok(), "{good}");
        }
    }

    #[test]
    fn bad_log_level_and_trailing_tokens_are_errors() {
        assert!(parse_ros_args(&toks("--log-level loud")).is_err());
        assert!(parse_ros_args(&toks("-p a:=1 -- --check")).is_err());
        assert!(parse_ros_args(&toks("-p :=1")).is_err());
    }
}
