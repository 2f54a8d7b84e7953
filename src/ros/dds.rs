//! DDS plumbing shared by the node, the HIL plant and the recorder: the tokio runtime, the
//! participant on the configured domain (ros2-client always uses domain 0 otherwise) and
//! topics under ROS 2 naming.

use anyhow::{anyhow, Context as _};
use ros2_client::{Context, ContextOptions, Name, Node, NodeName, NodeOptions};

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
