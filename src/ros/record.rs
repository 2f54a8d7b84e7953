//! Records the node's and plant's topics over DDS into a rosbag2 MCAP (like `ros2 bag
//! record`): one subscription per topic, log time = receive time, the file finished
//! cleanly on SIGINT/SIGTERM or after a duration.

use std::path::PathBuf;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use anyhow::{anyhow, Context as _};
use ros2_client::{Name, Node};
use serde::Serialize;
use tokio::sync::mpsc;

use super::dds;
use super::interface::{self, Qos, TopicSpec};
use super::names::NodeNames;
use super::params::RosArgs;
use crate::bag::{BagWriter, WriterOptions};
use crate::error::{Error, Result};
use crate::msgs::{
    encode_payload, Clock, DiagnosticArray, PwmSetpoint, RosMessage, TerrainClass, WheelReconfig,
    WheelState,
};

/// Message types the recorder knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Kind {
    TerrainClass,
    WheelState,
    WheelReconfig,
    PwmSetpoint,
    Diagnostics,
    Clock,
}

impl Kind {
    const ALL: [Kind; 6] = [
        Kind::TerrainClass,
        Kind::WheelState,
        Kind::WheelReconfig,
        Kind::PwmSetpoint,
        Kind::Diagnostics,
        Kind::Clock,
    ];

    pub fn ros_type(self) -> &'static str {
        match self {
            Kind::TerrainClass => TerrainClass::ros_type(),
            Kind::WheelState => WheelState::ros_type(),
            Kind::WheelReconfig => WheelReconfig::ros_type(),
            Kind::PwmSetpoint => PwmSetpoint::ros_type(),
            Kind::Diagnostics => DiagnosticArray::ros_type(),
            Kind::Clock => Clock::ros_type(),
        }
    }

    /// The topic's declaration.
    pub fn spec(self) -> TopicSpec {
        match self {
            Kind::TerrainClass => interface::TERRAIN_CLASS,
            Kind::WheelState => interface::WHEEL_STATE,
            Kind::WheelReconfig => interface::WHEEL_RECONFIG,
            Kind::PwmSetpoint => interface::PWM_SETPOINT,
            Kind::Diagnostics => interface::DIAGNOSTICS,
            Kind::Clock => interface::CLOCK,
        }
    }

    /// The type a topic name implies (its last component), if any.
    fn from_topic(name: &str) -> Option<Kind> {
        let last = |n: &str| n.rsplit('/').next().unwrap_or(n).to_string();
        Kind::ALL
            .into_iter()
            .find(|k| last(k.spec().name) == last(name))
    }

    /// `pkg/msg/Type` or just `Type`.
    fn from_type(t: &str) -> Option<Kind> {
        Kind::ALL
            .into_iter()
            .find(|k| k.ros_type() == t || k.ros_type().rsplit('/').next() == Some(t))
    }
}

/// The topics recorded when none are given (relative ones resolve in the namespace).
pub const DEFAULT_TOPICS: [&str; 6] = [
    interface::TOPICS[0].name,
    interface::TOPICS[1].name,
    interface::TOPICS[2].name,
    interface::TOPICS[3].name,
    interface::TOPICS[4].name,
    interface::TOPICS[5].name,
];

/// What to record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RecordConfig {
    pub out: PathBuf,
    pub domain_id: u16,
    pub namespace: String,
    pub node_name: String,
    /// Absolute topic names and their types.
    pub topics: Vec<(String, Kind)>,
    pub duration_s: Option<f64>,
    /// Best-effort readers for every topic but `wheel_reconfig` (they also match reliable
    /// writers; a reliable reader ignores best-effort ones, docs/dds_platform_notes.md).
    pub best_effort: bool,
}

impl RecordConfig {
    /// `specs` are `NAME[:TYPE]` (TYPE `pkg/msg/Type` or `Type`; without it the type comes
    /// from the name's last component); empty: [`DEFAULT_TOPICS`].
    pub fn new(
        out: PathBuf,
        specs: &[String],
        ros: &RosArgs,
        domain: Option<&str>,
        duration_s: Option<f64>,
    ) -> Result<RecordConfig> {
        let names = NodeNames::new(ros, "wheel_record")?;
        let specs: Vec<String> = if specs.is_empty() {
            DEFAULT_TOPICS.iter().map(|s| s.to_string()).collect()
        } else {
            specs.to_vec()
        };
        let bad = |msg: String| Error::Config {
            file: PathBuf::from("--topics"),
            line: None,
            msg,
        };
        let mut topics: Vec<(String, Kind)> = Vec::new();
        for spec in &specs {
            let (name, kind) = match spec.split_once(':') {
                Some((n, t)) => (
                    n,
                    Kind::from_type(t).ok_or_else(|| {
                        bad(format!(
                            "'{spec}': unknown type '{t}' (known: {})",
                            Kind::ALL.map(|k| k.ros_type()).join(", ")
                        ))
                    })?,
                ),
                None => (
                    spec.as_str(),
                    Kind::from_topic(spec).ok_or_else(|| {
                        bad(format!(
                            "'{spec}': cannot tell the type from the name; write NAME:TYPE"
                        ))
                    })?,
                ),
            };
            let full = names.topic(name)?;
            if topics.iter().any(|(n, _)| *n == full) {
                return Err(bad(format!("'{full}' given twice")));
            }
            topics.push((full, kind));
        }
        if let Some(d) = duration_s {
            if !(d.is_finite() && d > 0.0) {
                return Err(Error::Config {
                    file: PathBuf::from("--duration"),
                    line: None,
                    msg: format!("{d} is not a positive number of seconds"),
                });
            }
        }
        Ok(RecordConfig {
            out,
            domain_id: crate::ros::params::domain_id_from(domain)?,
            namespace: names.namespace,
            node_name: names.node_name,
            topics,
            duration_s,
            best_effort: false,
        })
    }
}

/// Messages written per topic.
#[derive(Debug, Clone, Serialize)]
pub struct RecordReport {
    pub out: PathBuf,
    pub messages: Vec<(String, u64)>,
    pub duration_s: f64,
    pub stopped_by: String,
    pub encode_errors: u64,
}

fn now_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| u64::try_from(d.as_nanos()).unwrap_or(u64::MAX))
        .unwrap_or(0)
}

/// One received message: topic index, receive time, CDR payload (or why it failed).
type Received = (usize, u64, std::result::Result<Vec<u8>, String>);

fn subscribe<M: RosMessage + 'static>(
    node: &mut Node,
    index: usize,
    name: &str,
    profile: ros2_client::QosProfile,
    tx: mpsc::Sender<Received>,
) -> anyhow::Result<()> {
    let n = Name::parse(name).map_err(|e| anyhow!("topic name '{name}': {e:?}"))?;
    let topic = node
        .create_topic(&n, M::message_type_name(), &profile)
        .map_err(|e| anyhow!("cannot create topic {name}: {e:?}"))?;
    let sub = node
        .create_subscription::<M>(&topic, Some(profile))
        .map_err(|e| anyhow!("subscribing {name}: {e:?}"))?;
    let name = name.to_string();
    // ros2-client's streams are not Send: each runs on the recorder's LocalSet.
    tokio::task::spawn_local(async move {
        loop {
            let r = dds::next(&sub).await;
            let at = now_ns();
            let payload = match r {
                Ok((m, _)) => encode_payload(&m).map_err(|e| format!("{name}: {e}")),
                Err(e) => Err(format!("{name}: undecodable message: {e}")),
            };
            if tx.send((index, at, payload)).await.is_err() {
                break;
            }
        }
    });
    Ok(())
}

/// Records until SIGINT/SIGTERM or the duration; the bag is complete when this returns.
pub fn run(cfg: RecordConfig) -> anyhow::Result<RecordReport> {
    let rt = dds::runtime()?;
    let local = tokio::task::LocalSet::new();
    rt.block_on(local.run_until(serve(cfg)))
}

async fn serve(cfg: RecordConfig) -> anyhow::Result<RecordReport> {
    use tokio::signal::unix::{signal, SignalKind};
    let mut sigint = signal(SignalKind::interrupt()).context("SIGINT handler")?;
    let mut sigterm = signal(SignalKind::terminate()).context("SIGTERM handler")?;
    let mut writer = BagWriter::create(&cfg.out, WriterOptions::default())
        .with_context(|| format!("creating bag {}", cfg.out.display()))?;
    // The participant lives as long as this scope.
    let (_context, mut node) = dds::participant(cfg.domain_id, &cfg.namespace, &cfg.node_name)?;
    super::rosout::start(
        &mut node,
        &crate::ros::params::resolve(&cfg.namespace, &cfg.node_name, &cfg.node_name),
    )?;
    let (tx, mut rx) = mpsc::channel::<Received>(4096);
    let mut ids = Vec::new();
    for (i, (name, kind)) in cfg.topics.iter().enumerate() {
        let latched = *kind == Kind::WheelReconfig;
        // Readers that miss nothing a publisher offers (a reliable reader would ignore a
        // best-effort writer), recorded with the profile they subscribed with.
        let q = if latched {
            kind.spec().qos
        } else if cfg.best_effort {
            Qos::sensor_data()
        } else {
            Qos::reliable(10)
        };
        let (dds_qos, bag_qos) = (q.to_dds(), q.to_bag());
        let tx = tx.clone();
        let id = match kind {
            Kind::TerrainClass => {
                subscribe::<TerrainClass>(&mut node, i, name, dds_qos, tx)?;
                writer.add_topic_for::<TerrainClass>(name, &[bag_qos])
            }
            Kind::WheelState => {
                subscribe::<WheelState>(&mut node, i, name, dds_qos, tx)?;
                writer.add_topic_for::<WheelState>(name, &[bag_qos])
            }
            Kind::WheelReconfig => {
                subscribe::<WheelReconfig>(&mut node, i, name, dds_qos, tx)?;
                writer.add_topic_for::<WheelReconfig>(name, &[bag_qos])
            }
            Kind::PwmSetpoint => {
                subscribe::<PwmSetpoint>(&mut node, i, name, dds_qos, tx)?;
                writer.add_topic_for::<PwmSetpoint>(name, &[bag_qos])
            }
            Kind::Diagnostics => {
                subscribe::<DiagnosticArray>(&mut node, i, name, dds_qos, tx)?;
                writer.add_topic_for::<DiagnosticArray>(name, &[bag_qos])
            }
            Kind::Clock => {
                subscribe::<Clock>(&mut node, i, name, dds_qos, tx)?;
                writer.add_topic_for::<Clock>(name, &[bag_qos])
            }
        }
        .with_context(|| format!("adding {name} to {}", cfg.out.display()))?;
        ids.push(id);
    }
    drop(tx);
    let topics: Vec<&str> = cfg.topics.iter().map(|t| t.0.as_str()).collect();
    tracing::info!(
        "recording {} on domain {} into {}",
        topics.join(", "),
        cfg.domain_id,
        cfg.out.display()
    );
    let started = std::time::Instant::now();
    let deadline = tokio::time::sleep(Duration::from_secs_f64(cfg.duration_s.unwrap_or(1e9)));
    let mut deadline = std::pin::pin!(deadline);
    let mut counts = vec![0u64; cfg.topics.len()];
    let mut encode_errors = 0u64;
    let stopped_by = loop {
        tokio::select! {
            r = rx.recv() => match r {
                Some((i, at, Ok(bytes))) => {
                    if let (Some(id), Some(c)) = (ids.get(i), counts.get_mut(i)) {
                        writer
                            .write_raw(*id, at, &bytes)
                            .with_context(|| format!("writing {}", cfg.out.display()))?;
                        *c += 1;
                    }
                }
                Some((_, _, Err(e))) => {
                    encode_errors += 1;
                    tracing::warn!("{e}");
                }
                None => break "subscriptions closed",
            },
            _ = &mut deadline => break "duration",
            _ = sigint.recv() => break "SIGINT",
            _ = sigterm.recv() => break "SIGTERM",
        }
    };
    super::rosout::stop();
    drop(node);
    let out = writer
        .finish()
        .with_context(|| format!("finishing {}", cfg.out.display()))?;
    Ok(RecordReport {
        out,
        messages: cfg.topics.iter().map(|t| t.0.clone()).zip(counts).collect(),
        duration_s: started.elapsed().as_secs_f64(),
        stopped_by: stopped_by.into(),
        encode_errors,
    })
}
