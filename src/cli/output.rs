//! Shared output helpers: one JSON object on stdout, or a readable table.

use serde::Serialize;

/// Prints `value` as one pretty JSON object on stdout. A closed pipe (`| head`) is not an
/// error.
pub fn print_json<T: Serialize>(value: &T) -> anyhow::Result<()> {
    use std::io::Write;
    let text = serde_json::to_string_pretty(value)?;
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{text}").and_then(|_| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}

/// Prints rows as an aligned text table with a header.
pub fn print_table(header: &[&str], rows: &[Vec<String>]) {
    let mut widths: Vec<usize> = header.iter().map(|h| h.len()).collect();
    for row in rows {
        for (i, cell) in row.iter().enumerate() {
            if i < widths.len() {
                widths[i] = widths[i].max(cell.len());
            }
        }
    }
    let line = |cells: Vec<String>| {
        cells
            .iter()
            .enumerate()
            .map(|(i, c)| format!("{:<w$}", c, w = widths.get(i).copied().unwrap_or(0)))
            .collect::<Vec<_>>()
            .join("  ")
    };
    println!("{}", line(header.iter().map(|s| s.to_string()).collect()));
    println!("{}", line(widths.iter().map(|w| "-".repeat(*w)).collect()));
    for row in rows {
        println!("{}", line(row.clone()));
    }
}

/// What a normal run logs: this crate's start-up summary, decisions and warnings; other
/// crates' warnings (RustDDS's own lines are not actionable for a user and are off: its
/// failures reach us as errors; `RUST_LOG=rustdds=info` shows them).
pub const DEFAULT_FILTER: &str = "warn,wheel_reconfig=info,rustdds=off";

/// Log level names of `--log-level` (rcl's, any case) as tracing directives.
fn level_directive(level: &str) -> anyhow::Result<&'static str> {
    Ok(match level.to_ascii_lowercase().as_str() {
        "debug" => "debug",
        "info" => "info",
        "warn" | "warning" => "warn",
        "error" | "fatal" => "error",
        "unset" | "trace" => "trace",
        other => anyhow::bail!(
            "--log-level '{other}': expected debug, info, warn, error or fatal (or NAME:=LEVEL)"
        ),
    })
}

/// The filter: `RUST_LOG` if set, else [`DEFAULT_FILTER`]; then the `--log-level` rules
/// (`LEVEL`: every logger, as `RUST_LOG=LEVEL`; `NAME:=LEVEL`: one logger, where the node's
/// own name stands for this crate and `a.b` for the target `a::b`).
pub fn log_filter(
    env: Option<&str>,
    levels: &[(Option<String>, String)],
    node_logger: &str,
) -> anyhow::Result<String> {
    let mut base = env
        .map(str::trim)
        .filter(|e| !e.is_empty())
        .unwrap_or(DEFAULT_FILTER)
        .to_string();
    let mut rules = Vec::new();
    for (name, level) in levels {
        let l = level_directive(level)?;
        match name {
            None => base = l.to_string(),
            Some(n) => {
                let target = if n == node_logger || n.ends_with(&format!(".{node_logger}")) {
                    "wheel_reconfig".to_string()
                } else {
                    n.replace('.', "::")
                };
                rules.push(format!("{target}={l}"));
            }
        }
    }
    // A rule replaces the base's directive for the same target (e.g. `rustdds=off`).
    let targets: Vec<String> = rules
        .iter()
        .filter_map(|r| r.split_once('=').map(|(t, _)| format!("{t}=")))
        .collect();
    Ok(base
        .split(',')
        .filter(|d| !d.is_empty() && !targets.iter().any(|t| d.starts_with(t.as_str())))
        .map(str::to_string)
        .chain(rules)
        .collect::<Vec<_>>()
        .join(","))
}

/// Logging for a DDS shell as its `--ros-args` ask (`--log-level`, `--disable-*-logs`).
pub fn init_ros_logging(
    ros: &crate::ros::params::RosArgs,
    node_logger: &str,
) -> anyhow::Result<()> {
    init_logging(
        &ros.log_levels,
        node_logger,
        !ros.disable_stdout,
        !ros.disable_rosout,
    )
}

/// Logging of the long-running DDS commands (node, plant, record): the filter of
/// [`log_filter`], to stderr unless `--disable-stdout-logs`, to `/rosout` unless
/// `--disable-rosout-logs` (the `/rosout` writer starts with the DDS node).
pub fn init_logging(
    levels: &[(Option<String>, String)],
    node_logger: &str,
    stdout: bool,
    rosout: bool,
) -> anyhow::Result<()> {
    use tracing_subscriber::layer::SubscriberExt;
    use tracing_subscriber::util::SubscriberInitExt;
    let env = std::env::var("RUST_LOG").ok();
    let text = log_filter(env.as_deref(), levels, node_logger)?;
    let filter = tracing_subscriber::EnvFilter::try_new(&text)
        .map_err(|e| anyhow::anyhow!("log filter '{text}' (RUST_LOG / --log-level): {e}"))?;
    let fmt = stdout.then(|| {
        use std::io::IsTerminal;
        tracing_subscriber::fmt::layer()
            .with_ansi(std::io::stderr().is_terminal())
            .with_writer(std::io::stderr)
    });
    let rosout = rosout.then(crate::ros::rosout::layer);
    // A second initialisation (e.g. in tests) keeps the first subscriber.
    let _ = tracing_subscriber::registry()
        .with(filter)
        .with(fmt)
        .with(rosout)
        .try_init();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::log_filter;

    #[test]
    fn log_level_rules_become_filter_directives() {
        let none: Vec<(Option<String>, String)> = vec![];
        assert_eq!(
            log_filter(None, &none, "wheel_reconfig").unwrap(),
            super::DEFAULT_FILTER
        );
        assert_eq!(log_filter(Some("debug"), &none, "x").unwrap(), "debug");
        let rules = vec![
            (
                Some("rover.wheel_reconfig".to_string()),
                "DEBUG".to_string(),
            ),
            (Some("rustdds.rtps".to_string()), "warn".to_string()),
        ];
        assert_eq!(
            log_filter(None, &rules, "wheel_reconfig").unwrap(),
            "warn,rustdds=off,wheel_reconfig=debug,rustdds::rtps=warn"
        );
        let dds = vec![(Some("rustdds".to_string()), "info".to_string())];
        assert_eq!(
            log_filter(None, &dds, "wheel_reconfig").unwrap(),
            "warn,wheel_reconfig=info,rustdds=info"
        );
        let all = vec![(None, "error".to_string())];
        assert_eq!(log_filter(Some("info"), &all, "n").unwrap(), "error");
        let bad = vec![(None, "loud".to_string())];
        let e = log_filter(None, &bad, "n").unwrap_err().to_string();
        assert!(e.contains("'loud'"), "{e}");
    }
}
