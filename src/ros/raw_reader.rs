//! Reading DDS samples as the serialized bytes that arrived (no decode, no re-encode), and
//! the QoS each discovered writer offers, for the recorder.
//!
//! ros2-client's subscriptions always decode into a Rust type, so this sits on RustDDS's
//! lower-level API: a no-key `SimpleDataReader` with a [`RawAdapter`] that keeps the bytes.
//! RustDDS hands an adapter the payload's representation identifier and the body as it
//! arrived (with the up to 3 zero bytes some writers, e.g. Cyclone DDS, pad it with to a
//! multiple of 4; CDR readers ignore them). The two representation-option bytes of the
//! encapsulation header, where such writers count that padding, are not passed on, so they
//! are written as 0.

use anyhow::anyhow;
use futures::StreamExt as _;
use ros2_client::Node;
use rustdds::no_key::{DefaultDecoder, DeserializerAdapter, SimpleDataReader};
use rustdds::policy::{Durability, Liveliness, Reliability};
use rustdds::{QosPolicies, RepresentationIdentifier, GUID};

use crate::bag::QosProfile;

/// One sample as received: encapsulation header (identifier, options) then the body.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RawSample(pub Vec<u8>);

/// The pass-through "deserializer": accepts every CDR representation ROS 2 uses.
pub struct RawAdapter;

/// Decoder object of [`RawAdapter`].
#[derive(Debug, Clone, Copy)]
pub struct RawDecoder;

/// Never produced; RustDDS's traits want an error type.
#[derive(Debug)]
pub struct NoError;

impl std::fmt::Display for NoError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("no error")
    }
}
impl std::error::Error for NoError {}

const ENCODINGS: [RepresentationIdentifier; 6] = [
    RepresentationIdentifier::CDR_LE,
    RepresentationIdentifier::CDR_BE,
    RepresentationIdentifier::CDR2_LE,
    RepresentationIdentifier::CDR2_BE,
    RepresentationIdentifier::D_CDR2_LE,
    RepresentationIdentifier::D_CDR2_BE,
];

impl DeserializerAdapter<RawSample> for RawAdapter {
    type Error = NoError;
    type Decoded = RawSample;

    fn supported_encodings() -> &'static [RepresentationIdentifier] {
        &ENCODINGS
    }

    fn transform_decoded(decoded: RawSample) -> RawSample {
        decoded
    }
}

impl<'de> rustdds::no_key::Decode<'de, RawSample> for RawDecoder {
    type Error = NoError;

    fn decode_bytes(
        self,
        input_bytes: &'de [u8],
        encoding: RepresentationIdentifier,
    ) -> Result<RawSample, NoError> {
        let mut v = Vec::with_capacity(4 + input_bytes.len());
        v.extend_from_slice(&encoding.to_bytes());
        v.extend_from_slice(&[0, 0]);
        v.extend_from_slice(input_bytes);
        Ok(RawSample(v))
    }
}

impl DefaultDecoder<RawSample> for RawAdapter {
    type Decoder = RawDecoder;
    const DECODER: RawDecoder = RawDecoder;
}

/// A reader of raw samples on one topic.
pub struct RawReader {
    reader: SimpleDataReader<RawSample, RawAdapter>,
}

/// One received sample and the writer that sent it.
pub struct Received {
    pub writer: GUID,
    pub bytes: Vec<u8>,
}

impl RawReader {
    /// A reader on the ROS topic `name` (absolute) of DDS type `dds_type`
    /// (`pkg::msg::dds_::Type_`), with reader QoS `qos`.
    pub fn new(
        node: &Node,
        subscriber: &rustdds::Subscriber,
        name: &str,
        ros_type: &str,
        qos: &ros2_client::QosProfile,
    ) -> anyhow::Result<RawReader> {
        let n =
            ros2_client::Name::parse(name).map_err(|e| anyhow!("topic name '{name}': {e:?}"))?;
        let mut parts = ros_type.split('/');
        let (pkg, ty) = (
            parts.next().unwrap_or_default(),
            parts.next_back().unwrap_or_default(),
        );
        let topic = node
            .create_topic(&n, ros2_client::MessageTypeName::new(pkg, ty), qos)
            .map_err(|e| anyhow!("cannot create topic {name}: {e:?}"))?;
        let reader = subscriber
            .create_simple_datareader_no_key::<RawSample, RawAdapter>(
                &topic,
                Some(QosPolicies::from(qos.clone())),
            )
            .map_err(|e| anyhow!("subscribing {name}: {e:?}"))?;
        Ok(RawReader { reader })
    }

    /// The next sample, waiting for it. Takes first, which drains RustDDS's notification
    /// socket (see `dds::next`); cancel-safe.
    pub async fn next(&self) -> anyhow::Result<Received> {
        self.reader.drain_read_notifications();
        let dcc = match self.reader.try_take_one() {
            Ok(Some(dcc)) => dcc,
            Ok(None) => {
                let stream = self.reader.as_async_stream();
                futures::pin_mut!(stream);
                match stream.next().await {
                    Some(Ok(dcc)) => dcc,
                    Some(Err(e)) => return Err(anyhow!("{e:?}")),
                    None => return Err(anyhow!("reader closed")),
                }
            }
            Err(e) => return Err(anyhow!("{e:?}")),
        };
        Ok(Received {
            writer: dcc.writer_guid,
            bytes: dcc.sample.0,
        })
    }
}

/// rosbag2's value for an infinite duration (RMW_DURATION_INFINITE: i64::MAX ns).
const INFINITE: crate::bag::QosDuration = crate::bag::QosDuration {
    sec: 9_223_372_036,
    nsec: 854_775_807,
};

/// A DDS duration as rosbag2 writes it; DDS's 2^-32 s fraction is rounded to the
/// nanosecond the sender most likely meant.
fn duration(d: rustdds::Duration) -> crate::bag::QosDuration {
    if d == rustdds::Duration::INFINITE {
        return INFINITE;
    }
    let mut ns = d.to_nanoseconds();
    if rustdds::Duration::from_nanos(ns + 1) == d {
        ns += 1;
    }
    crate::bag::QosDuration {
        sec: ns.div_euclid(1_000_000_000),
        nsec: u64::try_from(ns.rem_euclid(1_000_000_000)).unwrap_or(0),
    }
}

/// The profile a discovered writer offers, in rosbag2's terms. DDS discovery does not carry
/// history or depth (they are local to the writer), so they are `unknown`/0, as rosbag2
/// records them for remote publishers; absent policies are the DDS defaults.
pub fn offered_profile(w: &rustdds::discovery::DiscoveredWriterData) -> QosProfile {
    let p = &w.publication_topic_data;
    let mut q = QosProfile::reliable(0);
    q.history = 3;
    q.reliability = match p.reliability {
        Some(Reliability::BestEffort) => 2,
        // A writer's default is reliable.
        Some(Reliability::Reliable { .. }) | None => 1,
    };
    q.durability = match p.durability {
        Some(Durability::TransientLocal) => 1,
        Some(Durability::Volatile) | None => 2,
        Some(Durability::Transient) | Some(Durability::Persistent) => 3,
    };
    q.deadline = p.deadline.map(|d| duration(d.0)).unwrap_or(INFINITE);
    q.lifespan = p.lifespan.map(|l| duration(l.duration)).unwrap_or(INFINITE);
    let (kind, lease) = match p.liveliness {
        Some(Liveliness::Automatic { lease_duration }) => (1, duration(lease_duration)),
        Some(Liveliness::ManualByParticipant { lease_duration }) => (2, duration(lease_duration)),
        Some(Liveliness::ManualByTopic { lease_duration }) => (3, duration(lease_duration)),
        None => (1, INFINITE),
    };
    q.liveliness = kind;
    q.liveliness_lease_duration = lease;
    q
}

/// `rt/foo/bar` → `/foo/bar` (None for non-ROS topics).
pub fn ros_topic_name(dds_name: &str) -> Option<String> {
    dds_name.strip_prefix("rt/").map(|n| format!("/{n}"))
}

/// `pkg::msg::dds_::Type_` → `pkg/msg/Type` (None for non-ROS types).
pub fn ros_type_name(dds_type: &str) -> Option<String> {
    let mut parts = dds_type.split("::");
    match (
        parts.next(),
        parts.next(),
        parts.next(),
        parts.next(),
        parts.next(),
    ) {
        (Some(pkg), Some(kind), Some("dds_"), Some(name), None) if name.ends_with('_') => Some(
            format!("{pkg}/{kind}/{}", name.strip_suffix('_').unwrap_or(name)),
        ),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dds_names_map_to_ros_names() {
        assert_eq!(
            ros_topic_name("rt/rover/wheel_state").as_deref(),
            Some("/rover/wheel_state")
        );
        assert_eq!(ros_topic_name("DCPSParticipant"), None);
        assert_eq!(
            ros_type_name("wheel_reconfig_msgs::msg::dds_::WheelState_").as_deref(),
            Some("wheel_reconfig_msgs/msg/WheelState")
        );
        assert_eq!(ros_type_name("Foo"), None);
    }

    #[test]
    fn dds_durations_round_to_the_nanosecond_sent() {
        for ns in [
            0i64,
            1,
            499_999_999,
            500_000_000,
            1_000_000_001,
            12_345_678_901,
        ] {
            let q = duration(rustdds::Duration::from_nanos(ns));
            assert_eq!(q.sec * 1_000_000_000 + q.nsec as i64, ns, "{ns}");
        }
        assert_eq!(duration(rustdds::Duration::INFINITE), INFINITE);
    }
}
