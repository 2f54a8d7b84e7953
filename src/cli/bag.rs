//! `wheel-reconfig bag …`: inspect rosbag2 bags (MCAP or sqlite3 storage).

use super::output::print_json;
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
    /// A `.mcap` or `.db3` file (plain or `.zstd`) or a rosbag2 bag directory.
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

/// `Apr  2 2020 22:23:55.112 (1585866235.112)`, as `ros2 bag info` prints a time (in UTC).
fn stamp(ns: Option<u64>) -> String {
    let Some(ns) = ns else {
        return "-".into();
    };
    let secs = i64::try_from(ns / 1_000_000_000).unwrap_or(i64::MAX);
    let millis = ns % 1_000_000_000 / 1_000_000;
    let nanos = u32::try_from(ns % 1_000_000_000).unwrap_or(0);
    let date = chrono::DateTime::from_timestamp(secs, nanos)
        .map(|d| d.format("%b %e %Y %H:%M:%S%.3f").to_string())
        .unwrap_or_default();
    format!("{date} ({secs}.{millis:03})")
}

/// `18.1 KiB`, as `ros2 bag info` prints a size.
fn size(bytes: u64) -> String {
    const UNITS: [&str; 5] = ["B", "KiB", "MiB", "GiB", "TiB"];
    let mut v = bytes as f64;
    let mut i = 0;
    while v >= 1024.0 && i < UNITS.len() - 1 {
        v /= 1024.0;
        i += 1;
    }
    if i == 0 {
        format!("{bytes} B")
    } else {
        format!("{v:.1} {}", UNITS[i])
    }
}

/// Label column width of `ros2 bag info`.
const INDENT: &str = "                   ";

/// Text laid out like `ros2 bag info` (Files … Topic information, in its order and
/// wording), then what it does not print (compression, QoS, warnings).
fn info(args: &InfoArgs) -> anyhow::Result<()> {
    let info = bag::info(&args.bag)?;
    for w in &info.warnings {
        eprintln!("warning: {w}");
    }
    if args.json {
        return print_json(&info);
    }
    // Like rosbag2: a folder's files by their names in it.
    let files: Vec<String> = info
        .files
        .iter()
        .map(|f| {
            let p = std::path::Path::new(&f.path);
            match (args.bag.is_dir(), p.file_name()) {
                (true, Some(n)) => n.to_string_lossy().into_owned(),
                _ => f.path.clone(),
            }
        })
        .collect();
    println!();
    println!("Files:             {}", files.join(&format!("\n{INDENT}")));
    println!("Bag size:          {}", size(info.size_bytes));
    println!("Storage id:        {}", info.storage_id);
    println!(
        "ROS Distro:        {}",
        info.ros_distro.as_deref().unwrap_or("unknown")
    );
    println!(
        "Duration:          {}.{:03}s",
        info.duration_ns / 1_000_000_000,
        info.duration_ns % 1_000_000_000 / 1_000_000
    );
    println!("Start:             {}", stamp(info.start_time_ns));
    println!("End:               {}", stamp(info.end_time_ns));
    println!("Messages:          {}", info.message_count);
    let topics: Vec<String> = info
        .topics
        .iter()
        .map(|t| {
            let qos: Vec<String> = t.qos.iter().map(|q| q.short()).collect();
            let qos = if qos.is_empty() {
                String::new()
            } else {
                format!(" | QoS: {}", qos.join("; "))
            };
            format!(
                "Topic: {} | Type: {} | Count: {} | Serialization Format: {}{qos}",
                t.name, t.ros_type, t.message_count, t.serialization_format
            )
        })
        .collect();
    println!("Topic information: {}", topics.join(&format!("\n{INDENT}")));
    let compression = if info.compression.is_empty() {
        "none".to_string()
    } else {
        info.compression.join(", ")
    };
    println!("Compression:       {compression}");
    println!(
        "Exact size:        {} bytes; duration {} ns",
        info.size_bytes, info.duration_ns
    );
    Ok(())
}
