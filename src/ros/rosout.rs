//! `/rosout`: the process's own log lines as `rcl_interfaces/msg/Log`, what
//! `ros2 topic echo /rosout` and rqt_console read. A tracing layer queues each event of this
//! crate (bounded; dropped when full rather than blocking the caller); once the node's DDS
//! writer exists, a thread publishes the queue. Other crates' lines are not forwarded: a
//! DDS line made while publishing would feed itself.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{mpsc, Mutex};
use std::time::{SystemTime, UNIX_EPOCH};

use anyhow::anyhow;
use ros2_client::log::Log;
use ros2_client::qos::QosProfile;
use ros2_client::{MessageTypeName, Name, Node};
use tracing::field::{Field, Visit};
use tracing_subscriber::layer::Context;

/// rcl's `/rosout` profile: reliable, transient-local, keep-last 1000, lifespan 10 s.
pub fn qos() -> QosProfile {
    super::interface::ROSOUT.qos.to_dds()
}

/// Queued lines before the writer exists or while it is slow.
const QUEUE: usize = 1000;

static INSTALLED: AtomicBool = AtomicBool::new(false);
static SINK: Mutex<Option<mpsc::SyncSender<Log>>> = Mutex::new(None);
static LOGGER: Mutex<String> = Mutex::new(String::new());
static PENDING: Mutex<Vec<Log>> = Mutex::new(Vec::new());

/// The layer that forwards this crate's events to `/rosout`.
pub struct RosoutLayer;

/// Installs-side marker: [`start`] publishes only when the layer is part of the subscriber.
pub fn layer() -> RosoutLayer {
    INSTALLED.store(true, Ordering::Relaxed);
    RosoutLayer
}

struct Message(String);

impl Visit for Message {
    fn record_debug(&mut self, field: &Field, value: &dyn std::fmt::Debug) {
        use std::fmt::Write;
        if field.name() == "message" {
            let _ = write!(self.0, "{value:?}");
        } else {
            let sep = if self.0.is_empty() { "" } else { " " };
            let _ = write!(self.0, "{sep}{}={value:?}", field.name());
        }
    }
}

fn level_of(l: &tracing::Level) -> u8 {
    match *l {
        tracing::Level::ERROR => Log::ERROR,
        tracing::Level::WARN => Log::WARN,
        tracing::Level::INFO => Log::INFO,
        _ => Log::DEBUG,
    }
}

impl<S: tracing::Subscriber> tracing_subscriber::Layer<S> for RosoutLayer {
    fn on_event(&self, event: &tracing::Event<'_>, _ctx: Context<'_, S>) {
        let meta = event.metadata();
        if !meta.target().starts_with("wheel_reconfig") {
            return;
        }
        let mut msg = Message(String::new());
        event.record(&mut msg);
        let nanos = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map(|d| i64::try_from(d.as_nanos()).unwrap_or(i64::MAX))
            .unwrap_or(0);
        let log = Log {
            stamp: ros2_client::builtin_interfaces::Time::from_nanos(nanos),
            level: level_of(meta.level()),
            name: LOGGER.lock().map(|n| n.clone()).unwrap_or_default(),
            msg: msg.0,
            file: meta.file().unwrap_or_default().to_string(),
            function: meta.module_path().unwrap_or_default().to_string(),
            line: meta.line().unwrap_or(0),
        };
        match SINK.lock().ok().as_deref().and_then(Option::as_ref) {
            Some(tx) => {
                let _ = tx.try_send(log);
            }
            // Before the writer exists (start-up lines): keep them for it.
            None => {
                if let Ok(mut p) = PENDING.lock() {
                    if p.len() < QUEUE {
                        p.push(log);
                    }
                }
            }
        }
    }
}

/// rcl's logger name of a node: its fully qualified name, `.`-separated, no leading `/`.
pub fn logger_name(fqn: &str) -> String {
    fqn.trim_start_matches('/').replace('/', ".")
}

/// Starts publishing `/rosout` on `node` (nothing when the layer is not installed, i.e.
/// `--disable-rosout-logs`). Lines logged before this are published first.
pub fn start(node: &mut Node, fqn: &str) -> anyhow::Result<()> {
    if !INSTALLED.load(Ordering::Relaxed) {
        return Ok(());
    }
    let name = logger_name(fqn);
    let qos = qos();
    let n = Name::parse(super::interface::ROSOUT.name)
        .map_err(|e| anyhow!("topic name /rosout: {e:?}"))?;
    let topic = node
        .create_topic(&n, MessageTypeName::new("rcl_interfaces", "Log"), &qos)
        .map_err(|e| anyhow!("cannot create topic /rosout: {e:?}"))?;
    let publisher = node
        .create_publisher::<Log>(&topic, Some(qos))
        .map_err(|e| anyhow!("publishing /rosout: {e:?}"))?;
    let (tx, rx) = mpsc::sync_channel::<Log>(QUEUE);
    if let Ok(mut l) = LOGGER.lock() {
        l.clone_from(&name);
    }
    if let Ok(mut p) = PENDING.lock() {
        for mut log in p.drain(..) {
            log.name.clone_from(&name);
            let _ = tx.try_send(log);
        }
    }
    if let Ok(mut s) = SINK.lock() {
        *s = Some(tx);
    }
    std::thread::Builder::new()
        .name("rosout".into())
        .spawn(move || {
            // Ends when `stop` drops the sender.
            for log in rx {
                let _ = publisher.publish(log);
            }
        })
        .map_err(|e| anyhow!("starting the /rosout thread: {e}"))?;
    Ok(())
}

/// Stops forwarding (before the node's participant goes away).
pub fn stop() {
    if let Ok(mut s) = SINK.lock() {
        *s = None;
    }
}
