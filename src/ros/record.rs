//! Records topics over DDS into a rosbag2 MCAP file or bag folder (like `ros2 bag record`):
//! payloads stored as received (the serialized bytes, never decoded and re-encoded), each
//! topic's `offered_qos_profiles` taken from its discovered publishers, `--all` topics whose
//! type this build or a `--msg-dir` defines, folders split by size or duration; log time =
//! receive time; finished cleanly on SIGINT/SIGTERM or after a duration.

use std::path::PathBuf;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use anyhow::{anyhow, Context as _};
use serde::Serialize;
use tokio::sync::mpsc;

use super::dds;
use super::interface::{self, Qos, TopicSpec};
use super::names::NodeNames;
use super::params::RosArgs;
use super::raw_reader::{self, RawReader};
use crate::bag::{
    BagWriter, QosProfile, SplitLimits, SplitTopic, SplitWriter, TopicId, WriterOptions,
};
use crate::error::{Error, Result};
use crate::msgs::msg_dir::MsgLibrary;
use crate::msgs::{
    Clock, DiagnosticArray, PwmSetpoint, RosMessage, TerrainClass, WheelReconfig, WheelState,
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

    /// The message definition.
    pub fn definition(self) -> crate::msgs::Definition {
        match self {
            Kind::TerrainClass => TerrainClass::definition(),
            Kind::WheelState => WheelState::definition(),
            Kind::WheelReconfig => WheelReconfig::definition(),
            Kind::PwmSetpoint => PwmSetpoint::definition(),
            Kind::Diagnostics => DiagnosticArray::definition(),
            Kind::Clock => Clock::definition(),
        }
    }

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
    /// Also every discovered topic whose type is known (built in or from `msg_dirs`).
    pub all: bool,
    /// Folders of `.msg` packages whose types `all` records.
    pub msg_dirs: Vec<std::path::PathBuf>,
    /// Write a rosbag2 folder (split by `split`) rather than one `.mcap` file.
    pub folder: bool,
    pub split: SplitLimits,
    /// Best-effort readers for every topic but `wheel_reconfig` (they also match reliable
    /// writers; a reliable reader ignores best-effort ones, docs/dds_platform_notes.md).
    pub best_effort: bool,
}

impl RecordConfig {
    /// `specs` are `NAME[:TYPE]` (TYPE `pkg/msg/Type` or `Type`; without it the type comes
    /// from the name's last component); empty and not `all`: [`DEFAULT_TOPICS`].
    pub fn new(
        out: PathBuf,
        specs: &[String],
        ros: &RosArgs,
        domain: Option<&str>,
        duration_s: Option<f64>,
        all: bool,
    ) -> Result<RecordConfig> {
        let names = NodeNames::new(ros, "wheel_record")?;
        let specs: Vec<String> = if specs.is_empty() && !all {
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
            all,
            msg_dirs: Vec::new(),
            folder: false,
            split: SplitLimits::default(),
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
    /// Samples that could not be read.
    pub read_errors: u64,
    /// Files written (1 for a single `.mcap`).
    pub files: usize,
}

fn now_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| u64::try_from(d.as_nanos()).unwrap_or(u64::MAX))
        .unwrap_or(0)
}

/// One received sample: topic index, receive time, the bytes and their writer (or why
/// reading failed).
type Received = (
    usize,
    u64,
    std::result::Result<raw_reader::Received, String>,
);

/// Where messages go: one file or a split folder.
enum Output {
    File(Box<BagWriter>),
    Folder(Box<SplitWriter>),
}

#[derive(Clone, Copy)]
enum OutTopic {
    File(TopicId),
    Folder(SplitTopic),
}

impl Output {
    fn add(
        &mut self,
        name: &str,
        ros_type: &str,
        schema: &str,
        qos: &[QosProfile],
    ) -> Result<OutTopic> {
        Ok(match self {
            Output::File(w) => OutTopic::File(w.add_topic(name, ros_type, schema, qos)?),
            Output::Folder(w) => OutTopic::Folder(w.add_topic(name, ros_type, schema, qos)?),
        })
    }

    fn write(&mut self, t: OutTopic, at: u64, bytes: &[u8]) -> Result<()> {
        match (self, t) {
            (Output::File(w), OutTopic::File(id)) => w.write_raw(id, at, bytes),
            (Output::Folder(w), OutTopic::Folder(id)) => w.write_raw(id, at, bytes),
            _ => Ok(()),
        }
    }

    fn finish(self) -> Result<(PathBuf, usize)> {
        match self {
            Output::File(w) => Ok((w.finish()?, 1)),
            Output::Folder(w) => {
                let n = w.file_count();
                Ok((w.finish()?, n))
            }
        }
    }
}

/// A topic being recorded.
struct Recorded {
    name: String,
    ros_type: String,
    schema: String,
    /// Added to the bag with the first message (or at the end), so its QoS lists the
    /// publishers discovered by then.
    out: Option<OutTopic>,
    count: u64,
}

/// The profiles the discovered writers of ROS topic `name` offer, in GUID order.
fn offered(dp: &rustdds::DomainParticipant, name: &str) -> Vec<QosProfile> {
    let mut writers: Vec<_> = dp
        .discovered_writers()
        .into_iter()
        .filter(|w| {
            raw_reader::ros_topic_name(&w.publication_topic_data.topic_name).as_deref()
                == Some(name)
        })
        .collect();
    writers.sort_by_key(|w| w.publication_topic_data.key);
    writers.dedup_by_key(|w| w.publication_topic_data.key);
    writers.iter().map(raw_reader::offered_profile).collect()
}

/// A reader QoS that matches what a discovered writer offers (as rosbag2 adapts its
/// subscriptions): reliable if it is, transient-local if it is.
fn adapted_qos(w: &rustdds::discovery::DiscoveredWriterData) -> Qos {
    let p = raw_reader::offered_profile(w);
    Qos {
        reliable: p.reliability == 1,
        transient_local: p.durability == 1,
        depth: 100,
        lifespan: None,
    }
}

fn spawn_reader(reader: RawReader, index: usize, name: String, tx: mpsc::Sender<Received>) {
    // ros2-client's and RustDDS's readers are not Send: each runs on the recorder's LocalSet.
    tokio::task::spawn_local(async move {
        loop {
            let r = reader.next().await;
            let at = now_ns();
            let r = r.map_err(|e| format!("{name}: cannot read a sample: {e}"));
            if tx.send((index, at, r)).await.is_err() {
                break;
            }
        }
    });
}

/// Writes one sample of topic `i`, adding the topic to the bag first if needed.
fn store(
    topics: &mut [Recorded],
    output: &mut Output,
    dp: &rustdds::DomainParticipant,
    out: &std::path::Path,
    i: usize,
    at: u64,
    bytes: &[u8],
) -> anyhow::Result<()> {
    let Some(t) = topics.get_mut(i) else {
        return Ok(());
    };
    let id = match t.out {
        Some(o) => o,
        None => {
            let o = output
                .add(&t.name, &t.ros_type, &t.schema, &offered(dp, &t.name))
                .with_context(|| format!("adding {} to {}", t.name, out.display()))?;
            t.out = Some(o);
            o
        }
    };
    output
        .write(id, at, bytes)
        .with_context(|| format!("writing {}", out.display()))?;
    t.count += 1;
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
    // Everything this build defines: msg/ (ours), the standard types the node uses and the
    // picture types the replay writes.
    let mut builtin: Vec<crate::msgs::Definition> =
        Kind::ALL.iter().map(|k| k.definition()).collect();
    builtin.extend([
        crate::msgs::PlantState::definition(),
        crate::msgs::SoilParameters::definition(),
        crate::msgs::visualization::MarkerArray::definition(),
        crate::msgs::visualization::TFMessage::definition(),
    ]);
    let mut library = MsgLibrary::with_builtin(&builtin);
    for d in &cfg.msg_dirs {
        library.add_dir(d)?;
    }
    if cfg.all {
        // Every definition must have a full schema before recording starts.
        for t in library.types().map(str::to_string).collect::<Vec<_>>() {
            library.full_text(&t)?;
        }
    }
    let mut output = if cfg.folder {
        Output::Folder(Box::new(
            SplitWriter::create(&cfg.out, WriterOptions::default(), cfg.split)
                .with_context(|| format!("creating bag folder {}", cfg.out.display()))?,
        ))
    } else {
        Output::File(Box::new(
            BagWriter::create(&cfg.out, WriterOptions::default())
                .with_context(|| format!("creating bag {}", cfg.out.display()))?,
        ))
    };
    // The participant lives as long as this scope.
    let (context, mut node) = dds::participant(cfg.domain_id, &cfg.namespace, &cfg.node_name)?;
    super::rosout::start(
        &mut node,
        &crate::ros::params::resolve(&cfg.namespace, &cfg.node_name, &cfg.node_name),
    )?;
    let dp = context.domain_participant();
    let subscriber = dp
        .create_subscriber(&rustdds::QosPolicies::from(
            ros2_client::DEFAULT_SUBSCRIPTION_QOS,
        ))
        .map_err(|e| anyhow!("DDS subscriber: {e:?}"))?;
    let (tx, mut rx) = mpsc::channel::<Received>(4096);
    let mut topics: Vec<Recorded> = Vec::new();
    for (name, kind) in &cfg.topics {
        // Readers that miss nothing a publisher offers (a reliable reader would ignore a
        // best-effort writer).
        let q = if *kind == Kind::WheelReconfig {
            kind.spec().qos
        } else if cfg.best_effort {
            Qos::sensor_data()
        } else {
            Qos::reliable(10)
        };
        let reader = RawReader::new(&node, &subscriber, name, kind.ros_type(), &q.to_dds())?;
        spawn_reader(reader, topics.len(), name.clone(), tx.clone());
        topics.push(Recorded {
            name: name.clone(),
            ros_type: kind.ros_type().into(),
            schema: kind.definition().full_text(),
            out: None,
            count: 0,
        });
    }
    let names: Vec<&str> = topics.iter().map(|t| t.name.as_str()).collect();
    tracing::info!(
        "recording {}{} on domain {} into {}",
        names.join(", "),
        if cfg.all {
            if names.is_empty() {
                "every known type"
            } else {
                " and every known type"
            }
        } else {
            ""
        },
        cfg.domain_id,
        cfg.out.display()
    );
    let started = std::time::Instant::now();
    let deadline = tokio::time::sleep(Duration::from_secs_f64(cfg.duration_s.unwrap_or(1e9)));
    let mut deadline = std::pin::pin!(deadline);
    let mut discovery = tokio::time::interval(Duration::from_millis(100));
    let mut read_errors = 0u64;
    let stopped_by = loop {
        tokio::select! {
            r = rx.recv() => match r {
                Some((i, at, Ok(sample))) => {
                    store(&mut topics, &mut output, &dp, &cfg.out, i, at, &sample.bytes)?;
                }
                Some((_, _, Err(e))) => {
                    read_errors += 1;
                    tracing::warn!("{e}");
                }
                None => break "subscriptions closed",
            },
            _ = discovery.tick(), if cfg.all => {
                for w in dp.discovered_writers() {
                    let p = &w.publication_topic_data;
                    let (Some(name), Some(ty)) = (
                        raw_reader::ros_topic_name(&p.topic_name),
                        raw_reader::ros_type_name(&p.type_name),
                    ) else { continue };
                    if !library.contains(&ty) || topics.iter().any(|t| t.name == name) {
                        continue;
                    }
                    let schema = library.full_text(&ty)?;
                    let reader = RawReader::new(&node, &subscriber, &name, &ty, &adapted_qos(&w).to_dds())?;
                    tracing::info!("recording {name} ({ty})");
                    spawn_reader(reader, topics.len(), name.clone(), tx.clone());
                    topics.push(Recorded { name, ros_type: ty, schema, out: None, count: 0 });
                }
            }
            _ = &mut deadline => break "duration",
            _ = sigint.recv() => break "SIGINT",
            _ = sigterm.recv() => break "SIGTERM",
        }
    };
    // What the readers have already taken still goes in.
    while let Ok(Some(r)) = tokio::time::timeout(Duration::from_millis(50), rx.recv()).await {
        match r {
            (i, at, Ok(sample)) => store(
                &mut topics,
                &mut output,
                &dp,
                &cfg.out,
                i,
                at,
                &sample.bytes,
            )?,
            (_, _, Err(e)) => {
                read_errors += 1;
                tracing::warn!("{e}");
            }
        }
    }
    // Topics without messages are in the bag too, with the publishers seen.
    for t in topics.iter_mut().filter(|t| t.out.is_none()) {
        t.out = Some(
            output
                .add(&t.name, &t.ros_type, &t.schema, &offered(&dp, &t.name))
                .with_context(|| format!("adding {} to {}", t.name, cfg.out.display()))?,
        );
    }
    super::rosout::stop();
    drop(node);
    let (out, files) = output
        .finish()
        .with_context(|| format!("finishing {}", cfg.out.display()))?;
    Ok(RecordReport {
        out,
        messages: topics.iter().map(|t| (t.name.clone(), t.count)).collect(),
        duration_s: started.elapsed().as_secs_f64(),
        stopped_by: stopped_by.into(),
        read_errors,
        files,
    })
}
