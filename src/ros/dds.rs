//! DDS plumbing shared by the node, the HIL plant and the recorder: the tokio runtime, the
//! participant on the configured domain (ros2-client always uses domain 0 otherwise),
//! topics under ROS 2 naming, and receiving without overflowing RustDDS's notifications.
//!
//! No ros2-client `Spinner` runs: it would subscribe `/clock` as `builtin_interfaces/Time`
//! (the wrong type, visible to every ROS tool) and read it through a stream that is never
//! drained (see [`next`]). The graph information `ros2 node info` reads is published by the
//! context whenever the node adds a reader or writer, without a spinner.

use anyhow::{anyhow, Context as _};
use ros2_client::{Context, MessageInfo, Name, Node, NodeName, NodeOptions};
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

/// How the participant finds peers, from ROS's discovery environment.
#[derive(Debug, Clone, PartialEq)]
pub struct Discovery {
    /// `ROS_AUTOMATIC_DISCOVERY_RANGE` as applied (`SUBNET`, `LOCALHOST`, `OFF`,
    /// `SYSTEM_DEFAULT`).
    pub range: &'static str,
    /// Interfaces used for multicast and advertised (RustDDS `with_only_networks`).
    pub only_networks: Option<Vec<std::net::IpAddr>>,
    /// RustDDS's same-host discovery over 127.0.0.1.
    pub same_host_loopback: bool,
    /// What cannot be honoured, said once at start-up.
    pub warnings: Vec<String>,
}

/// Reads `ROS_AUTOMATIC_DISCOVERY_RANGE`, `ROS_LOCALHOST_ONLY` (the older form of
/// `LOCALHOST`, used when the range is unset) and `ROS_STATIC_PEERS`, as far as RustDDS
/// allows: SUBNET and SYSTEM_DEFAULT are its normal discovery; LOCALHOST advertises and
/// multicasts on 127.0.0.1 only, keeping same-host discovery; OFF turns both off (with no
/// static peers, as in rcl, the process then finds no one). RustDDS has no initial-peers
/// list, so static peers are not contacted.
pub fn discovery_from(
    range: Option<&str>,
    localhost_only: Option<&str>,
    static_peers: Option<&str>,
) -> Discovery {
    let mut warnings = Vec::new();
    let range = range.map(str::trim).filter(|r| !r.is_empty());
    let localhost = localhost_only.map(str::trim) == Some("1");
    let range = match range.map(str::to_ascii_uppercase).as_deref() {
        Some("LOCALHOST") => "LOCALHOST",
        Some("OFF") => "OFF",
        Some("SYSTEM_DEFAULT") => "SYSTEM_DEFAULT",
        Some("SUBNET") => "SUBNET",
        Some(_) => {
            let other = range.unwrap_or_default();
            warnings.push(format!(
                "ROS_AUTOMATIC_DISCOVERY_RANGE={other} is not SUBNET, LOCALHOST, OFF or SYSTEM_DEFAULT; using SUBNET"
            ));
            "SUBNET"
        }
        None if localhost => "LOCALHOST",
        None => "SUBNET",
    };
    let loopback = std::net::IpAddr::from([127, 0, 0, 1]);
    let (only_networks, same_host_loopback) = match range {
        "LOCALHOST" => (Some(vec![loopback]), true),
        "OFF" => (Some(Vec::new()), false),
        _ => (None, true),
    };
    if let Some(p) = static_peers.map(str::trim).filter(|p| !p.is_empty()) {
        warnings.push(format!(
            "ROS_STATIC_PEERS={p} is ignored: RustDDS has no initial-peers list; peers are found by {} discovery only",
            if range == "OFF" {
                "no"
            } else if range == "LOCALHOST" {
                "same-host"
            } else {
                "multicast and same-host"
            }
        ));
    }
    Discovery {
        range,
        only_networks,
        same_host_loopback,
        warnings,
    }
}

/// A DDS participant on `domain_id`, set up from the discovery environment, and a ROS 2
/// node `namespace/name` on it (no rosout, no parameter services from ros2-client).
pub fn participant(domain_id: u16, namespace: &str, name: &str) -> anyhow::Result<(Context, Node)> {
    let env = |k: &str| std::env::var(k).ok();
    let d = discovery_from(
        env("ROS_AUTOMATIC_DISCOVERY_RANGE").as_deref(),
        env("ROS_LOCALHOST_ONLY").as_deref(),
        env("ROS_STATIC_PEERS").as_deref(),
    );
    for w in &d.warnings {
        tracing::warn!("{w}");
    }
    if d.range != "SUBNET" {
        tracing::info!("DDS discovery range {}", d.range);
    }
    let mut builder =
        rustdds::DomainParticipantBuilder::new(domain_id).same_host_loopback(d.same_host_loopback);
    if let Some(nets) = d.only_networks {
        builder = builder.with_only_networks(nets);
    }
    let dp = builder
        .build()
        .map_err(|e| anyhow!("DDS participant on domain {domain_id}: {e:?}"))?;
    let context = Context::from_domain_participant(dp)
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

#[cfg(test)]
mod tests {
    use super::discovery_from;

    #[test]
    fn discovery_environment_maps_to_rustdds_settings() {
        let d = discovery_from(None, None, None);
        assert_eq!((d.range, d.only_networks.clone()), ("SUBNET", None));
        assert!(d.same_host_loopback && d.warnings.is_empty());
        let lo = Some(vec![std::net::IpAddr::from([127, 0, 0, 1])]);
        let d = discovery_from(None, Some("1"), None);
        assert_eq!(
            (d.range, d.only_networks.clone()),
            ("LOCALHOST", lo.clone())
        );
        // The range wins over the older variable.
        let d = discovery_from(Some("subnet"), Some("1"), None);
        assert_eq!(d.range, "SUBNET");
        let d = discovery_from(Some("OFF"), None, Some("10.0.0.2;10.0.0.3"));
        assert_eq!(d.only_networks, Some(vec![]));
        assert!(!d.same_host_loopback);
        assert_eq!(d.warnings.len(), 1);
        assert!(d.warnings[0].contains("ROS_STATIC_PEERS=10.0.0.2;10.0.0.3"));
        let d = discovery_from(Some("galaxy"), None, None);
        assert_eq!(d.range, "SUBNET");
        assert!(d.warnings[0].contains("galaxy"), "{:?}", d.warnings);
    }
}
