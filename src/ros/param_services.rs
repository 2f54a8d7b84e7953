//! The node's ROS 2 parameter services (`list_parameters`, `get_parameters`,
//! `get_parameter_types`, `set_parameters`, `set_parameters_atomically`,
//! `describe_parameters`) and `/parameter_events`, over the table in [`super::params`].
//!
//! Both ways ROS 2 middlewares put a service on DDS are answered on one reader and one
//! writer per service (topics `rq/<node>/<srv>Request`, `rr/<node>/<srv>Reply`, types
//! `rcl_interfaces::srv::dds_::<Srv>_Request_`/`_Response_`):
//! - rmw_cyclonedds_cpp: each sample starts with a 16-byte header `{uint64 client id;
//!   int64 sequence number}` that the reply repeats;
//! - rmw_fastrtps_cpp ("enhanced" RPC over DDS): no header; the request id travels as the
//!   `related_sample_identity` inline QoS, which the reply carries back.
//!
//! A request with a related sample identity is taken as the enhanced form, one without as
//! Cyclone's (falling back to the enhanced form when no header decodes). The readers and
//! writers are RustDDS's own: ros2-client's service types fix one mapping per server.
//!
//! A set is checked by the same rules as a parameter file ([`NodeConfig::try_set`]) and
//! refused with a reason, changing nothing, when it fails or names a read-only parameter;
//! an applied set is published on `/parameter_events` and sent to the node, which hands it
//! to the controller at its next step.

use std::convert::Infallible;
use std::pin::pin;
use std::time::{SystemTime, UNIX_EPOCH};

use anyhow::anyhow;
use futures::StreamExt;
use ros2_client::{Context, Node, Publisher};
use rustdds::no_key::{self, DeserializedCacheChange};
use rustdds::rpc::SampleIdentity;
use rustdds::{QosPolicies, RepresentationIdentifier, TopicKind};
use serde::{de::DeserializeOwned, Deserialize, Serialize};
use tokio::sync::mpsc;

use super::params::{Kind, NodeConfig, Param, ParamValue, Refusal, PARAMETERS};
use crate::msgs::parameter::{
    parameter_type as pt, service_dds_types, DescribeParametersResponse, FloatingPointRange,
    GetParameterTypesResponse, GetParametersResponse, IntegerRange, ListParametersRequest,
    ListParametersResponse, ListParametersResult, NamesRequest, Parameter, ParameterDescriptor,
    ParameterEvent, ParameterValue, SetParametersAtomicallyResponse, SetParametersRequest,
    SetParametersResponse, SetParametersResult, PARAMETER_SERVICES,
};
use crate::msgs::{decode_payload, encode, Time};

// ---------------------------------------------------------------------------------------
// Pure part: the services' answers over a configuration.

/// A ROS parameter value message for a table value.
pub fn to_msg(v: &ParamValue) -> ParameterValue {
    let mut m = ParameterValue::default();
    match v {
        ParamValue::Bool(b) => (m.kind, m.bool_value) = (pt::BOOL, *b),
        ParamValue::Integer(i) => (m.kind, m.integer_value) = (pt::INTEGER, *i),
        ParamValue::Double(x) => (m.kind, m.double_value) = (pt::DOUBLE, *x),
        ParamValue::String(s) => (m.kind, m.string_value) = (pt::STRING, s.clone()),
        ParamValue::StringArray(a) => {
            (m.kind, m.string_array_value) = (pt::STRING_ARRAY, a.clone())
        }
    }
    m
}

/// A table value from a message; `Err` names the unsupported type.
pub fn from_msg(m: &ParameterValue) -> Result<ParamValue, String> {
    Ok(match m.kind {
        pt::BOOL => ParamValue::Bool(m.bool_value),
        pt::INTEGER => ParamValue::Integer(m.integer_value),
        pt::DOUBLE => ParamValue::Double(m.double_value),
        pt::STRING => ParamValue::String(m.string_value.clone()),
        pt::STRING_ARRAY => ParamValue::StringArray(m.string_array_value.clone()),
        pt::NOT_SET => return Err("parameters of this node cannot be undeclared".into()),
        other => return Err(format!("parameter type {other} is not used by this node")),
    })
}

fn type_code(k: Kind) -> u8 {
    match k {
        Kind::Bool => pt::BOOL,
        Kind::Integer => pt::INTEGER,
        Kind::Double => pt::DOUBLE,
        Kind::String => pt::STRING,
        Kind::StringArray => pt::STRING_ARRAY,
    }
}

/// The ROS descriptor of a declared parameter (range, constraints, read-only).
pub fn descriptor(p: &Param) -> ParameterDescriptor {
    let mut d = ParameterDescriptor {
        name: p.name.to_string(),
        kind: type_code(p.kind),
        description: p.description.to_string(),
        read_only: p.read_only,
        ..Default::default()
    };
    if let Some(r) = p.range {
        match p.kind {
            Kind::Integer => d.integer_range.push(IntegerRange {
                from_value: r.min as i64,
                to_value: r.max as i64,
                step: 0,
            }),
            _ => d.floating_point_range.push(FloatingPointRange {
                from_value: r.min,
                to_value: r.max,
                step: 0.0,
            }),
        }
        if r.min_exclusive {
            d.additional_constraints = format!("greater than {}", r.min);
        }
    }
    if !p.choices.is_empty() {
        d.additional_constraints = format!("one of: {}", p.choices.join(", "));
    }
    if p.read_only {
        let note = "read-only while running (set it in a params file or with -p)";
        d.additional_constraints = if d.additional_constraints.is_empty() {
            note.to_string()
        } else {
            format!("{}; {note}", d.additional_constraints)
        };
    }
    d
}

/// `list_parameters` as rclcpp answers it: names under the prefixes (all when none) down
/// to `depth` dotted levels (0: all), and the prefixes of the names returned.
pub fn list(req: &ListParametersRequest) -> ListParametersResult {
    let dots = |s: &str| s.matches('.').count() as u64;
    let deep_enough = |s: &str| req.depth == 0 || dots(s) < req.depth;
    let mut out = ListParametersResult::default();
    for p in PARAMETERS {
        let name = p.name;
        let all = req.prefixes.is_empty() && deep_enough(name);
        let under = req.prefixes.iter().any(|pre| {
            name == pre
                || name
                    .strip_prefix(pre.as_str())
                    .and_then(|rest| rest.strip_prefix('.'))
                    .is_some_and(|rest| req.depth == 0 || dots(rest) + 1 < req.depth)
        });
        if all || under {
            out.names.push(name.to_string());
            if let Some((prefix, _)) = name.rsplit_once('.') {
                if !out.prefixes.iter().any(|x| x == prefix) {
                    out.prefixes.push(prefix.to_string());
                }
            }
        }
    }
    out
}

/// `get_parameters`: the values in order; empty when a name is not declared (rclcpp).
pub fn get(cfg: &NodeConfig, names: &[String]) -> GetParametersResponse {
    let values: Option<Vec<ParameterValue>> = names
        .iter()
        .map(|n| cfg.get(n).map(|v| to_msg(&v)))
        .collect();
    GetParametersResponse {
        values: values.unwrap_or_default(),
    }
}

/// `get_parameter_types`: type codes; NOT_SET for an undeclared name.
pub fn get_types(names: &[String]) -> GetParameterTypesResponse {
    GetParameterTypesResponse {
        types: names
            .iter()
            .map(|n| {
                PARAMETERS
                    .iter()
                    .find(|p| p.name == n)
                    .map_or(pt::NOT_SET, |p| type_code(p.kind))
            })
            .collect(),
    }
}

/// `describe_parameters`: descriptors in order; empty when a name is not declared (rclcpp).
pub fn describe(names: &[String]) -> DescribeParametersResponse {
    let d: Option<Vec<ParameterDescriptor>> = names
        .iter()
        .map(|n| PARAMETERS.iter().find(|p| p.name == n).map(descriptor))
        .collect();
    DescribeParametersResponse {
        descriptors: d.unwrap_or_default(),
    }
}

/// Applies one parameter as a live set would: read-only and invalid values refused.
fn set_one(cfg: &mut NodeConfig, p: &Parameter) -> Result<(), String> {
    let decl = PARAMETERS
        .iter()
        .find(|d| d.name == p.name)
        .ok_or_else(|| format!("parameter '{}' is not declared by this node", p.name))?;
    if decl.read_only {
        return Err(format!(
            "parameter '{}' is read-only while the node runs (set it in a params file or with -p)",
            p.name
        ));
    }
    let v = from_msg(&p.value).map_err(|e| format!("parameter '{}': {e}", p.name))?;
    cfg.try_set(&p.name, &v).map_err(|r| match r {
        Refusal::Undeclared => format!("parameter '{}' is not declared by this node", p.name),
        Refusal::Invalid(why) => format!("parameter '{}': {why}", p.name),
    })
}

fn result(r: Result<(), String>) -> SetParametersResult {
    match r {
        Ok(()) => SetParametersResult {
            successful: true,
            reason: String::new(),
        },
        Err(reason) => SetParametersResult {
            successful: false,
            reason,
        },
    }
}

/// `set_parameters`: each parameter on its own; the applied ones are returned.
pub fn set(
    cfg: &mut NodeConfig,
    req: &SetParametersRequest,
) -> (SetParametersResponse, Vec<Parameter>) {
    let mut applied = Vec::new();
    let results = req
        .parameters
        .iter()
        .map(|p| {
            let r = set_one(cfg, p);
            if r.is_ok() {
                applied.push(p.clone());
            }
            result(r)
        })
        .collect();
    (SetParametersResponse { results }, applied)
}

/// `set_parameters_atomically`: all or nothing.
pub fn set_atomically(
    cfg: &mut NodeConfig,
    req: &SetParametersRequest,
) -> (SetParametersAtomicallyResponse, Vec<Parameter>) {
    let mut next = cfg.clone();
    let r = req
        .parameters
        .iter()
        .try_for_each(|p| set_one(&mut next, p));
    let applied = if r.is_ok() {
        *cfg = next;
        req.parameters.clone()
    } else {
        Vec::new()
    };
    (
        SetParametersAtomicallyResponse { result: result(r) },
        applied,
    )
}

/// The event for parameters declared at start (`new`) or changed by a set.
pub fn event(cfg: &NodeConfig, new: Vec<Parameter>, changed: Vec<Parameter>) -> ParameterEvent {
    let ns = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| u64::try_from(d.as_nanos()).unwrap_or(u64::MAX))
        .unwrap_or(0);
    ParameterEvent {
        stamp: Time::from_nanos(ns),
        node: cfg.fqn(),
        new_parameters: new,
        changed_parameters: changed,
        deleted_parameters: Vec::new(),
    }
}

/// Every parameter with its current value.
pub fn all_parameters(cfg: &NodeConfig) -> Vec<Parameter> {
    PARAMETERS
        .iter()
        .map(|p| Parameter {
            name: p.name.to_string(),
            value: to_msg(&(p.get)(cfg)),
        })
        .collect()
}

// ---------------------------------------------------------------------------------------
// DDS part: raw samples, both request mappings, the serving task.

/// A serialized sample body (after the 4-byte encapsulation header).
#[derive(Debug, Clone)]
pub struct RawSample {
    body: Vec<u8>,
    big_endian: bool,
}

/// Passes bodies through; (de)coding happens once the mapping is known.
pub struct RawAdapter;

#[derive(Clone)]
pub struct RawDecoder;

impl no_key::DeserializerAdapter<RawSample> for RawAdapter {
    type Error = Infallible;
    type Decoded = RawSample;
    fn supported_encodings() -> &'static [RepresentationIdentifier] {
        &[
            RepresentationIdentifier::CDR_LE,
            RepresentationIdentifier::CDR_BE,
        ]
    }
    fn transform_decoded(decoded: RawSample) -> RawSample {
        decoded
    }
}

impl no_key::DefaultDecoder<RawSample> for RawAdapter {
    type Decoder = RawDecoder;
    const DECODER: RawDecoder = RawDecoder;
}

impl<'de> no_key::Decode<'de, RawSample> for RawDecoder {
    type Error = Infallible;
    fn decode_bytes(
        self,
        input: &'de [u8],
        encoding: RepresentationIdentifier,
    ) -> Result<RawSample, Infallible> {
        Ok(RawSample {
            body: input.to_vec(),
            big_endian: encoding == RepresentationIdentifier::CDR_BE,
        })
    }
}

impl no_key::SerializerAdapter<RawSample> for RawAdapter {
    type Error = Infallible;
    fn output_encoding() -> RepresentationIdentifier {
        RepresentationIdentifier::CDR_LE
    }
    fn to_bytes(value: &RawSample) -> Result<rustdds::bytes::Bytes, Infallible> {
        Ok(rustdds::bytes::Bytes::copy_from_slice(&value.body))
    }
}

/// rmw_cyclonedds_cpp's request/reply header.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct CycloneHeader {
    pub client: u64,
    pub sequence: i64,
}

/// How a request came, so that the reply goes back the same way.
#[derive(Debug, Clone, Copy)]
enum ReplyTo {
    Cyclone(CycloneHeader),
    Enhanced(SampleIdentity),
}

fn decode_body<T: DeserializeOwned>(s: &RawSample) -> Result<T, String> {
    let mut payload = Vec::with_capacity(s.body.len() + 4);
    payload.extend_from_slice(if s.big_endian {
        &[0, 0, 0, 0]
    } else {
        &[0, 1, 0, 0]
    });
    payload.extend_from_slice(&s.body);
    decode_payload::<T>(&payload).map_err(|e| e.to_string())
}

/// Decodes a request in whichever mapping it came.
fn unwrap_request<R: DeserializeOwned>(
    dcc: DeserializedCacheChange<RawSample>,
) -> Result<(ReplyTo, R), String> {
    tracing::debug!(
        "request from {:?}, related {:?}",
        dcc.writer_guid(),
        dcc.related_sample_identity()
    );
    let own = SampleIdentity {
        writer_guid: dcc.writer_guid(),
        sequence_number: dcc.sequence_number,
    };
    if let Some(related) = dcc.related_sample_identity() {
        // As rmw_fastrtps_cpp's server: the client's id from the related identity (Fast DDS
        // puts its reply reader there), the request sample's own sequence number.
        let id = SampleIdentity {
            writer_guid: if related.writer_guid == rustdds::GUID::GUID_UNKNOWN {
                own.writer_guid
            } else {
                related.writer_guid
            },
            sequence_number: own.sequence_number,
        };
        let sample = dcc.into_value();
        return decode_body::<R>(&sample).map(|r| (ReplyTo::Enhanced(id), r));
    }
    let sample = dcc.into_value();
    match decode_body::<(CycloneHeader, R)>(&sample) {
        // rmw_cyclonedds_cpp numbers requests from 1.
        Ok((h, r)) if h.sequence > 0 => Ok((ReplyTo::Cyclone(h), r)),
        Ok(_) => decode_body::<R>(&sample).map(|r| (ReplyTo::Enhanced(own), r)),
        Err(cyclone_err) => decode_body::<R>(&sample)
            .map(|r| (ReplyTo::Enhanced(own), r))
            .map_err(|_| cyclone_err),
    }
}

/// One service's request reader and reply writer.
struct Endpoint {
    name: String,
    requests: no_key::SimpleDataReader<RawSample, RawAdapter>,
    replies: no_key::DataWriter<RawSample, RawAdapter>,
}

impl Endpoint {
    fn reply<T: Serialize>(&self, to: ReplyTo, response: &T) {
        let sent = match to {
            ReplyTo::Cyclone(h) => {
                encode(&(h, response))
                    .map_err(|e| e.to_string())
                    .and_then(|body| {
                        self.replies
                            .write(
                                RawSample {
                                    body,
                                    big_endian: false,
                                },
                                None,
                            )
                            .map(|_| ())
                            .map_err(|e| format!("{e:?}"))
                    })
            }
            ReplyTo::Enhanced(id) => encode(response)
                .map_err(|e| e.to_string())
                .and_then(|body| {
                    let opts = rustdds::WriteOptionsBuilder::new()
                        .related_sample_identity(id)
                        .source_timestamp(rustdds::Timestamp::now())
                        .build();
                    self.replies
                        .write_with_options(
                            RawSample {
                                body,
                                big_endian: false,
                            },
                            opts,
                        )
                        .map(|_| ())
                        .map_err(|e| format!("{e:?}"))
                }),
        };
        if let Err(e) = sent {
            tracing::warn!("{}: reply not sent: {e}", self.name);
        }
    }
}

/// rclcpp's service QoS: reliable, volatile, keep-last 10.
fn service_qos() -> QosPolicies {
    rustdds::QosPolicyBuilder::new()
        .reliability(rustdds::policy::Reliability::Reliable {
            max_blocking_time: rustdds::Duration::from_millis(100),
        })
        .durability(rustdds::policy::Durability::Volatile)
        .history(rustdds::policy::History::KeepLast { depth: 10 })
        .build()
}

/// rclcpp's `/parameter_events` QoS: reliable, volatile, keep-last 1000.
fn events_qos() -> ros2_client::QosProfile {
    super::qos::ros_default(1000)
}

/// Creates the six services and the `/parameter_events` publisher for `cfg`'s node, and
/// starts serving them; applied configurations arrive on the returned channel.
pub fn spawn(
    context: &Context,
    node: &mut Node,
    cfg: &NodeConfig,
) -> anyhow::Result<mpsc::Receiver<NodeConfig>> {
    let dp = context.domain_participant();
    let subscriber = dp
        .create_subscriber(&service_qos())
        .map_err(|e| anyhow!("parameter services subscriber: {e:?}"))?;
    let publisher = dp
        .create_publisher(&service_qos())
        .map_err(|e| anyhow!("parameter services publisher: {e:?}"))?;
    let fqn = cfg.fqn();
    let mut endpoints = Vec::new();
    for (srv, srv_type) in PARAMETER_SERVICES {
        let (req_type, rep_type) = service_dds_types(srv_type);
        let base = format!("{}/{srv}", fqn.trim_start_matches('/'));
        let rq = dp
            .create_topic(
                format!("rq/{base}Request"),
                req_type,
                &service_qos(),
                TopicKind::NoKey,
            )
            .map_err(|e| anyhow!("topic rq/{base}Request: {e:?}"))?;
        let rr = dp
            .create_topic(
                format!("rr/{base}Reply"),
                rep_type,
                &service_qos(),
                TopicKind::NoKey,
            )
            .map_err(|e| anyhow!("topic rr/{base}Reply: {e:?}"))?;
        let requests = subscriber
            .create_simple_datareader_no_key::<RawSample, RawAdapter>(&rq, None)
            .map_err(|e| anyhow!("reader rq/{base}Request: {e:?}"))?;
        let replies = publisher
            .create_datawriter_no_key::<RawSample, RawAdapter>(&rr, None)
            .map_err(|e| anyhow!("writer rr/{base}Reply: {e:?}"))?;
        endpoints.push(Endpoint {
            name: format!("{fqn}/{srv}"),
            requests,
            replies,
        });
    }
    let events = node
        .create_publisher::<ParameterEvent>(
            &context.get_parameter_events_topic(),
            Some(events_qos()),
        )
        .map_err(|e| anyhow!("publishing /parameter_events: {e:?}"))?;
    let (tx, rx) = mpsc::channel(16);
    let cfg = cfg.clone();
    tokio::spawn(serve(endpoints, events, cfg, tx));
    Ok(rx)
}

fn publish_event(events: &Publisher<ParameterEvent>, e: ParameterEvent) {
    if let Err(err) = events.publish(e) {
        tracing::warn!("publishing /parameter_events: {err:?}");
    }
}

async fn serve(
    endpoints: Vec<Endpoint>,
    events: Publisher<ParameterEvent>,
    mut cfg: NodeConfig,
    tx: mpsc::Sender<NodeConfig>,
) {
    publish_event(&events, event(&cfg, all_parameters(&cfg), Vec::new()));
    tracing::debug!("parameter services of {} up", cfg.fqn());
    let [list_ep, get_ep, types_ep, set_ep, atomic_ep, describe_ep] = &endpoints[..] else {
        return;
    };
    let mut list_s = pin!(list_ep.requests.as_async_stream());
    let mut get_s = pin!(get_ep.requests.as_async_stream());
    let mut types_s = pin!(types_ep.requests.as_async_stream());
    let mut set_s = pin!(set_ep.requests.as_async_stream());
    let mut atomic_s = pin!(atomic_ep.requests.as_async_stream());
    let mut describe_s = pin!(describe_ep.requests.as_async_stream());
    let bad = |ep: &Endpoint, e: String| tracing::warn!("{}: undecodable request: {e}", ep.name);
    loop {
        let applied: Vec<Parameter> = tokio::select! {
            Some(r) = list_s.next() => {
                match r.map_err(|e| format!("{e:?}")).and_then(unwrap_request::<ListParametersRequest>) {
                    Ok((to, req)) => list_ep.reply(to, &ListParametersResponse { result: list(&req) }),
                    Err(e) => bad(list_ep, e),
                }
                Vec::new()
            }
            Some(r) = get_s.next() => {
                match r.map_err(|e| format!("{e:?}")).and_then(unwrap_request::<NamesRequest>) {
                    Ok((to, req)) => get_ep.reply(to, &get(&cfg, &req.names)),
                    Err(e) => bad(get_ep, e),
                }
                Vec::new()
            }
            Some(r) = types_s.next() => {
                match r.map_err(|e| format!("{e:?}")).and_then(unwrap_request::<NamesRequest>) {
                    Ok((to, req)) => types_ep.reply(to, &get_types(&req.names)),
                    Err(e) => bad(types_ep, e),
                }
                Vec::new()
            }
            Some(r) = describe_s.next() => {
                match r.map_err(|e| format!("{e:?}")).and_then(unwrap_request::<NamesRequest>) {
                    Ok((to, req)) => describe_ep.reply(to, &describe(&req.names)),
                    Err(e) => bad(describe_ep, e),
                }
                Vec::new()
            }
            Some(r) = set_s.next() => {
                match r.map_err(|e| format!("{e:?}")).and_then(unwrap_request::<SetParametersRequest>) {
                    Ok((to, req)) => {
                        let (resp, applied) = set(&mut cfg, &req);
                        set_ep.reply(to, &resp);
                        applied
                    }
                    Err(e) => { bad(set_ep, e); Vec::new() }
                }
            }
            Some(r) = atomic_s.next() => {
                match r.map_err(|e| format!("{e:?}")).and_then(unwrap_request::<SetParametersRequest>) {
                    Ok((to, req)) => {
                        let (resp, applied) = set_atomically(&mut cfg, &req);
                        atomic_ep.reply(to, &resp);
                        applied
                    }
                    Err(e) => { bad(atomic_ep, e); Vec::new() }
                }
            }
            else => break,
        };
        if applied.is_empty() {
            continue;
        }
        for p in &applied {
            tracing::info!("parameter {} set to {:?}", p.name, from_msg(&p.value));
        }
        publish_event(&events, event(&cfg, Vec::new(), applied));
        if tx.send(cfg.clone()).await.is_err() {
            break;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn list_follows_rclcpp_prefix_and_depth_rules() {
        let all = list(&ListParametersRequest::default());
        assert_eq!(all.names.len(), PARAMETERS.len());
        assert!(all.prefixes.contains(&"pi".to_string()));
        let top = list(&ListParametersRequest {
            prefixes: vec![],
            depth: 1,
        });
        assert!(top.names.iter().all(|n| !n.contains('.')));
        assert!(top.names.contains(&"dwell_time_s".to_string()));
        let pi = list(&ListParametersRequest {
            prefixes: vec!["pi".into()],
            depth: 0,
        });
        assert_eq!(
            pi.names,
            ["pi.enabled", "pi.kp", "pi.ki", "pi.trim_limit_pct"]
        );
        assert_eq!(pi.prefixes, ["pi"]);
    }

    #[test]
    fn atomic_set_is_all_or_nothing_and_read_only_is_refused() {
        let mut cfg = NodeConfig::defaults().unwrap();
        let p = |name: &str, v: ParamValue| Parameter {
            name: name.into(),
            value: to_msg(&v),
        };
        let req = SetParametersRequest {
            parameters: vec![
                p("hysteresis", ParamValue::Double(0.2)),
                p("confidence_threshold", ParamValue::Double(5.0)),
            ],
        };
        let (resp, applied) = set_atomically(&mut cfg, &req);
        assert!(!resp.result.successful && applied.is_empty());
        assert!(
            resp.result.reason.contains("confidence_threshold"),
            "{}",
            resp.result.reason
        );
        assert_eq!(cfg.controller.hysteresis, 0.1);
        let (resp, applied) = set(
            &mut cfg,
            &SetParametersRequest {
                parameters: vec![
                    p("hysteresis", ParamValue::Double(0.2)),
                    p("wheel_names", ParamValue::StringArray(vec!["a".into()])),
                ],
            },
        );
        assert!(resp.results[0].successful);
        assert!(!resp.results[1].successful && resp.results[1].reason.contains("read-only"));
        assert_eq!(applied.len(), 1);
        assert_eq!(cfg.controller.hysteresis, 0.2);
    }

    #[test]
    fn cyclone_header_then_body_round_trips() {
        let h = CycloneHeader {
            client: 0x0102_0304_0506_0708,
            sequence: 42,
        };
        let body = encode(&(
            h,
            NamesRequest {
                names: vec!["dwell_time_s".into()],
            },
        ))
        .unwrap();
        assert_eq!(&body[..8], &0x0102_0304_0506_0708u64.to_le_bytes());
        assert_eq!(&body[8..16], &42i64.to_le_bytes());
        let s = RawSample {
            body,
            big_endian: false,
        };
        let (h2, r): (CycloneHeader, NamesRequest) = decode_body(&s).unwrap();
        assert_eq!(h2, h);
        assert_eq!(r.names, ["dwell_time_s"]);
    }
}
