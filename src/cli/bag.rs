//! `wheel-reconfig bag …`: inspect rosbag2 MCAP bags.

use super::output::{print_json, print_table};
use crate::bag;
use std::path::PathBuf;

/// Subcommands of `bag`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Like `ros2 bag info`: files, size, duration, start/end, message count, compression
    /// and per topic name, type, serialization format, count and QoS.
    Info(InfoArgs),
    /// Rebuild a valid bag from a truncated or damaged `.mcap` (e.g. a killed recording's
    /// `.part` file), like `mcap recover`: every message up to the damage is kept.
    Recover(RecoverArgs),
}

/// Arguments of `bag recover`.
#[derive(Debug, clap::Args)]
pub struct RecoverArgs {
    /// The damaged `.mcap` file.
    pub input: PathBuf,
    /// The new bag (`.mcap`), written atomically.
    pub output: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `bag info`.
#[derive(Debug, clap::Args)]
pub struct InfoArgs {
    /// A `.mcap` file or a rosbag2 bag directory (with `metadata.yaml`).
    pub bag: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Runs a `bag` subcommand.
pub fn run(command: &Command) -> anyhow::Result<()> {
    match command {
        Command::Info(a) => info(a),
        Command::Recover(a) => recover(a),
    }
}

fn recover(a: &RecoverArgs) -> anyhow::Result<()> {
    crate::fsio::check_outputs(&[("IN", &a.input)], &[("OUT", &a.output)])?;
    super::safe_out::install_cleanup();
    let r = bag::recover::recover(&a.input, &a.output)?;
    if a.json {
        return print_json(&r);
    }
    println!(
        "wrote {}: {} messages on {} topics from {} chunks ({})",
        r.output, r.messages, r.topics, r.chunks, r.stopped
    );
    if r.orphan_messages > 0 {
        println!(
            "{} messages dropped: their channel or schema record was lost",
            r.orphan_messages
        );
    }
    Ok(())
}

fn stamp(ns: Option<u64>) -> String {
    let Some(ns) = ns else {
        return "-".into();
    };
    let secs = i64::try_from(ns / 1_000_000_000).unwrap_or(i64::MAX);
    let nanos = u32::try_from(ns % 1_000_000_000).unwrap_or(0);
    let date = chrono::DateTime::from_timestamp(secs, nanos)
        .map(|d| d.format("%Y-%m-%d %H:%M:%S%.9f UTC").to_string())
        .unwrap_or_default();
    format!("{date} ({secs}.{nanos:09})")
}

fn size(bytes: u64) -> String {
    const UNITS: [&str; 4] = ["B", "KiB", "MiB", "GiB"];
    let mut v = bytes as f64;
    let mut unit = UNITS[0];
    for u in &UNITS[1..] {
        if v < 1024.0 {
            break;
        }
        v /= 1024.0;
        unit = u;
    }
    format!("{v:.1} {unit} ({bytes} bytes)")
}

fn info(args: &InfoArgs) -> anyhow::Result<()> {
    let info = bag::info(&args.bag)?;
    for w in &info.warnings {
        eprintln!("warning: {w}");
    }
    if args.json {
        return print_json(&info);
    }
    let files: Vec<&str> = info.files.iter().map(|f| f.path.as_str()).collect();
    println!("Files:             {}", files.join("\n                   "));
    println!("Bag size:          {}", size(info.size_bytes));
    println!("Storage id:        mcap");
    println!("Duration:          {:.9} s", info.duration_s);
    println!("Start:             {}", stamp(info.start_time_ns));
    println!("End:               {}", stamp(info.end_time_ns));
    println!("Messages:          {}", info.message_count);
    println!("Compression:       {}", info.compression.join(", "));
    println!("Topic information:");
    let rows: Vec<Vec<String>> = info
        .topics
        .iter()
        .map(|t| {
            vec![
                t.name.clone(),
                t.ros_type.clone(),
                t.message_count.to_string(),
                t.serialization_format.clone(),
                t.qos
                    .iter()
                    .map(|q| q.short())
                    .collect::<Vec<_>>()
                    .join("; "),
            ]
        })
        .collect();
    print_table(&["topic", "type", "count", "format", "qos"], &rows);
    Ok(())
}
