//! DDS plumbing shared by the node, the HIL plant and the recorder: the tokio runtime, the
//! participant on the configured domain (ros2-client always uses domain 0 otherwise),
//! topics under ROS 2 naming, and receiving without overflowing RustDDS's notifications.
//!
//! No ros2-client `Spinner` runs: it would subscribe `/clock` as `builtin_interfaces/Time`
//! (the wrong type, visible to every ROS tool) and read it through a stream that is never
//! drained (see [`next`]). The graph information `ros2 node info` reads is published by the
//! context whenever the node adds a reader or writer, without a spinner.

use anyhow::{anyhow, Context as _};
use ros2_client::{Context, ContextOptions, MessageInfo, Name, Node, NodeName, NodeOptions};
use ros2_client::{ReadResult, Subscription};
use serde::de::DeserializeOwned;

use crate::msgs::RosMessage;

/// The two-worker tokio runtime every shell runs on.
pub fn runtime() -> anyhow::Result<tokio::runtime::Runtime> {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .context("starting the tokio runtime")
}

/// A DDS participant on `domain_id` and a ROS 2 node `namespace/name` on it (no rosout).
pub fn participant(domain_id: u16, namespace: &str, name: &str) -> anyhow::Result<(Context, Node)> {
    let context = Context::with_options(ContextOptions::new().domain_id(domain_id))
        .map_err(|e| anyhow!("DDS participant on domain {domain_id}: {e:?}"))?;
    let node_name = NodeName::new(namespace, name)
        .map_err(|e| anyhow!("node name {namespace}/{name}: {e:?}"))?;
    let node = context
        .new_node(
            node_name,
            NodeOptions::new()
                .enable_rosout(false)
                .start_parameter_services(false),
        )
        .map_err(|e| anyhow!("creating the node: {e:?}"))?;
    Ok((context, node))
}

/// A topic of message type `M` with an absolute ROS name (e.g. `/rover/terrain_class`).
pub fn topic<M: RosMessage>(
    node: &Node,
    name: &str,
    qos: &ros2_client::QosProfile,
) -> anyhow::Result<rustdds::Topic> {
    let n = Name::parse(name).map_err(|e| anyhow!("topic name '{name}': {e:?}"))?;
    node.create_topic(&n, M::message_type_name(), qos)
        .map_err(|e| anyhow!("cannot create topic {name}: {e:?}"))
}

/// The next message of `sub`, waiting for it.
///
/// RustDDS wakes a reader in two ways per sample: the async waker, and one byte written to
/// the reader's notification socket pair, which only `take` drains (`async_stream` never
/// does). Reading through `async_stream` alone fills that socket after a few hundred
/// samples; from then on every sample costs a failed `write` and an INFO line
/// (`PollEventSender.send: Resource temporarily unavailable`). Taking first drains it, so
/// it never holds more than one byte. Cancel-safe: a sample is taken only when returned.
pub async fn next<M>(sub: &Subscription<M>) -> ReadResult<(M, MessageInfo)>
where
    M: DeserializeOwned + 'static,
{
    if let Some(m) = sub.take()? {
        return Ok(m);
    }
    sub.async_take().await
}
