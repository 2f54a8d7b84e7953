//! The node's ROS 2 parameter services seen by independent clients on loopback:
//! - Eclipse Cyclone DDS (Python `cyclonedds`) speaking rmw_cyclonedds_cpp's service
//!   mapping, as `ros2 param` does on that middleware: list, get, describe (ranges), set and
//!   read back, bad values refused with a reason and nothing changed, atomic sets, the
//!   `/parameter_events` it publishes and the set's effect on the running controller;
//! - ros2-client's own service client in the "enhanced" mapping of rmw_fastrtps_cpp.
//!
//! Each test takes a DDS domain that no concurrent run can share (tests/common/domain.rs) and synchronises on discovery, not on sleeps.

mod common;

use common::peer::{require_cyclonedds, Proc};

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{json, Value};

/// A domain no concurrent run shares (tests/common/domain.rs) and the lock that keeps it ours.
fn domain() -> (u16, common::domain::Domain) {
    let d = common::domain::domain();
    (d.id, d)
}

fn start_node(dir: &Path, domain: u16, ns: &str) -> Proc {
    let table = dir.join("table.yaml");
    common::table().save(&table).unwrap();
    let log = dir.join("node.log");
    let args: Vec<String> = [
        "node",
        "--ros-args",
        "-r",
        &format!("__ns:={ns}"),
        "-p",
        &format!("table_file:={}", table.display()),
        "-p",
        "dwell_time_s:=0.3",
        "-p",
        "terrain_timeout_s:=60.0",
        "-p",
        "wheel_state_timeout_s:=60.0",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let child = Command::new(env!("CARGO_BIN_EXE_wheel-reconfig"))
        .args(&args)
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env("RUST_LOG", "info")
        .stdout(Stdio::null())
        .stderr(std::fs::File::create(&log).unwrap())
        .spawn()
        .unwrap();
    Proc(child, log)
}

fn run_peer(args: &[&str], env: &[(&str, &str)], timeout: Duration) -> Value {
    common::peer::run_python_peer("param_peer.py", args, env, timeout, |_| {})
}

#[test]
fn cyclone_client_lists_gets_sets_and_describes() {
    require_cyclonedds();
    let (d, _lock) = domain();
    let dir = tempfile::tempdir().unwrap();
    let node = start_node(dir.path(), d, "/rover");
    let out = run_peer(
        &["params", &d.to_string(), "/rover/wheel_reconfig", "/rover"],
        &[],
        Duration::from_secs(90),
    );
    let log = std::fs::read_to_string(&node.1).unwrap_or_default();
    assert_eq!(out["available"], true, "services not matched: {out}\n{log}");

    let names: Vec<&str> = out["list"]["names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    for n in [
        "dwell_time_s",
        "pi.kp",
        "motor.law",
        "qos.depth",
        "use_sim_time",
    ] {
        assert!(names.contains(&n), "{n} not listed: {names:?}");
    }
    let prefixes = &out["list"]["prefixes"];
    for p in ["pi", "motor", "qos"] {
        assert!(
            prefixes.as_array().unwrap().contains(&json!(p)),
            "{prefixes}"
        );
    }
    // Values as the node was started with (-p) and as the table declares.
    assert_eq!(
        out["get"],
        json!([
            0.3,
            [
                "front_left",
                "middle_left",
                "rear_left",
                "front_right",
                "middle_right",
                "rear_right"
            ],
            "stop",
            64
        ])
    );
    assert_eq!(out["get_undeclared"], json!([]), "rclcpp answers no values");
    assert_eq!(out["types"], json!([3, 2, 0]), "double, integer, not set");

    let desc = out["describe"].as_array().unwrap();
    assert_eq!(desc[0]["name"], "dwell_time_s");
    assert_eq!(desc[0]["type"], 3);
    assert_eq!(desc[0]["read_only"], false);
    assert_eq!(desc[0]["float_range"], json!([[0.0, 3600.0, 0.0]]));
    assert!(desc[0]["description"]
        .as_str()
        .unwrap()
        .contains("debounce"));
    assert_eq!(desc[1]["int_range"], json!([[1, 100000, 0]]));
    assert_eq!(desc[1]["read_only"], true);
    assert_eq!(desc[2]["read_only"], true);

    assert_eq!(out["set_ok"], json!([{"successful": true, "reason": ""}]));
    assert_eq!(out["after_set"], json!([2.5]));
    let bad = out["set_bad"].as_array().unwrap();
    assert_eq!(bad.len(), 4);
    assert!(bad.iter().all(|r| r["successful"] == false), "{bad:?}");
    let reason = |i: usize| bad[i]["reason"].as_str().unwrap().to_string();
    assert!(reason(0).contains("out of range") && reason(0).contains("from 0 to 3600"));
    assert!(reason(1).contains("expected double"), "{}", reason(1));
    assert!(reason(2).contains("read-only"), "{}", reason(2));
    assert!(reason(3).contains("not declared"), "{}", reason(3));
    assert_eq!(out["after_bad"][0], 2.5, "a refused set changes nothing");
    assert_eq!(out["after_bad"][1].as_array().unwrap().len(), 6);
    assert_eq!(out["atomic_bad"]["successful"], false);
    assert!(out["atomic_bad"]["reason"]
        .as_str()
        .unwrap()
        .contains("confidence_threshold"));
    assert_eq!(out["after_atomic"], json!([0.1, 0.6]), "all or nothing");

    // The set reached the controller: an hour's dwell holds a changed terrain back, a short
    // one lets it through.
    assert_eq!(out["flat"], true, "{out}\n{log}");
    assert_eq!(out["slope_during_long_dwell"], false, "{out}");
    assert_eq!(out["slope_after_short_dwell"], true, "{out}\n{log}");

    let events = out["events"].as_array().unwrap();
    assert!(
        events
            .iter()
            .any(|e| e["node"] == "/rover/wheel_reconfig" && e["changed"]["dwell_time_s"] == 2.5),
        "{events:?}"
    );
    assert!(
        !events.iter().any(|e| e["changed"]["dwell_time_s"] == -1.0),
        "refused sets are not published: {events:?}"
    );
}

/// Round trips of get and set from the Cyclone client; run by hand:
/// `cargo test --release --test param_services -- --ignored --nocapture`.
#[test]
#[ignore]
fn parameter_round_trip_latency() {
    require_cyclonedds();
    let (d, _lock) = domain();
    let dir = tempfile::tempdir().unwrap();
    let _node = start_node(dir.path(), d, "/");
    let out = run_peer(
        &["latency", &d.to_string(), "/wheel_reconfig"],
        &[("PARAM_SAMPLES", "1000")],
        Duration::from_secs(120),
    );
    println!("parameter round trips: {out}");
    assert_eq!(out["available"], true);
}

/// Values before, set results, values after, (name, read-only, range) descriptors.
type Seen = (
    Vec<f64>,
    Vec<(bool, String)>,
    Vec<f64>,
    Vec<(String, bool, Vec<f64>)>,
);

/// rmw_fastrtps_cpp's ("enhanced") mapping, spoken by ros2-client's own service client and
/// its own `rcl_interfaces` types: no header in the payload, the request id in the
/// related-sample-identity inline QoS.
#[test]
fn enhanced_mapping_client_gets_and_sets() {
    use ros2_client::rcl_interfaces as ri;
    use ros2_client::{
        Context, ContextOptions, Name, NodeName, NodeOptions, ServiceMapping, ServiceTypeName,
    };
    let (d, _lock) = domain();
    let dir = tempfile::tempdir().unwrap();
    let node = start_node(dir.path(), d, "/");
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    let out: Result<Seen, String> = rt.block_on(async {
        let ctx = Context::with_options(ContextOptions::new().domain_id(d)).unwrap();
        let mut n = ctx
            .new_node(
                NodeName::new("/", "enhanced_client").unwrap(),
                NodeOptions::new()
                    .enable_rosout(false)
                    .start_parameter_services(false),
            )
            .unwrap();
        let qos = wheel_reconfig::ros::qos::ros_default(10);
        let name = |s: &str| Name::new("/wheel_reconfig", s).unwrap();
        let get = n
            .create_client::<ri::GetParametersRequest, ri::GetParametersResponse>(
                ServiceMapping::Enhanced,
                &name("get_parameters"),
                &ServiceTypeName::new("rcl_interfaces", "GetParameters"),
                qos.clone(),
                qos.clone(),
            )
            .unwrap();
        let set = n
            .create_client::<ri::SetParametersRequest, ri::SetParametersResponse>(
                ServiceMapping::Enhanced,
                &name("set_parameters"),
                &ServiceTypeName::new("rcl_interfaces", "SetParameters"),
                qos.clone(),
                qos.clone(),
            )
            .unwrap();
        let describe = n
            .create_client::<ri::DescribeParametersRequest, ri::DescribeParametersResponse>(
                ServiceMapping::Enhanced,
                &name("describe_parameters"),
                &ServiceTypeName::new("rcl_interfaces", "DescribeParameters"),
                qos.clone(),
                qos,
            )
            .unwrap();
        let spinner = n.spinner().unwrap();
        tokio::spawn(spinner.spin());
        let wait = async {
            get.wait_for_service(&n).await;
            set.wait_for_service(&n).await;
            describe.wait_for_service(&n).await;
        };
        tokio::time::timeout(Duration::from_secs(30), wait)
            .await
            .map_err(|_| "services not discovered".to_string())?;
        let call_get = || async {
            let r = tokio::time::timeout(
                Duration::from_secs(5),
                get.async_call_service(ri::GetParametersRequest {
                    names: vec!["dwell_time_s".into(), "hysteresis".into()],
                }),
            )
            .await
            .map_err(|_| "get timed out".to_string())?
            .map_err(|e| format!("get: {e:?}"))?;
            Ok::<_, String>(r.values.iter().map(|v| v.double_value).collect::<Vec<_>>())
        };
        let before = call_get().await?;
        let double = |name: &str, x: f64| ros2_client::parameters::raw::Parameter {
            name: name.into(),
            value: ros2_client::parameters::raw::ParameterValue {
                ptype: 3,
                boolean_value: false,
                int_value: 0,
                double_value: x,
                string_value: String::new(),
                byte_array: vec![],
                bool_array: vec![],
                int_array: vec![],
                double_array: vec![],
                string_array: vec![],
            },
        };
        let r = tokio::time::timeout(
            Duration::from_secs(5),
            set.async_call_service(ri::SetParametersRequest {
                parameter: vec![double("dwell_time_s", 4.0), double("hysteresis", 0.7)],
            }),
        )
        .await
        .map_err(|_| "set timed out".to_string())?
        .map_err(|e| format!("set: {e:?}"))?;
        let results = r
            .results
            .into_iter()
            .map(|r| (r.successful, r.reason))
            .collect();
        let after = call_get().await?;
        let dr = tokio::time::timeout(
            Duration::from_secs(5),
            describe.async_call_service(ri::DescribeParametersRequest {
                names: vec!["hysteresis".into()],
            }),
        )
        .await
        .map_err(|_| "describe timed out".to_string())?
        .map_err(|e| format!("describe: {e:?}"))?;
        let desc = dr
            .values
            .into_iter()
            .map(|d| {
                let r = d
                    .floating_point_range
                    .first()
                    .map(|r| vec![r.from_value, r.to_value]);
                (d.name, d.read_only, r.unwrap_or_default())
            })
            .collect();
        Ok((before, results, after, desc))
    });
    let log = std::fs::read_to_string(&node.1).unwrap_or_default();
    let (before, results, after, desc) = out.unwrap_or_else(|e| panic!("{e}\n{log}"));
    assert_eq!(before, [0.3, 0.1]);
    assert!(results[0].0, "{results:?}");
    assert!(
        !results[1].0 && results[1].1.contains("from 0 to 0.5"),
        "{results:?}"
    );
    assert_eq!(after, [4.0, 0.1]);
    assert_eq!(desc, [("hysteresis".to_string(), false, vec![0.0, 0.5])]);
}

/// rmw_fastrtps_cpp's requests carry the client's reply-reader GUID as related sample
/// identity (sequence number unknown); the reply must carry back that GUID with the request
/// sample's own sequence number, which is how that client matches it.
#[test]
fn fast_dds_style_related_identity_is_answered_as_rmw_fastrtps_does() {
    use ros2_client::rcl_interfaces as ri;
    use rustdds::rpc::SampleIdentity;
    use rustdds::{no_key, DomainParticipant, QosPolicyBuilder, SequenceNumber, TopicKind};
    let (d, _lock) = domain();
    let dir = tempfile::tempdir().unwrap();
    let node = start_node(dir.path(), d, "/");
    let dp = DomainParticipant::new(d).unwrap();
    let qos = QosPolicyBuilder::new()
        .reliability(rustdds::policy::Reliability::Reliable {
            max_blocking_time: rustdds::Duration::from_millis(100),
        })
        .history(rustdds::policy::History::KeepLast { depth: 10 })
        .build();
    let rq = dp
        .create_topic(
            "rq/wheel_reconfig/get_parametersRequest".into(),
            "rcl_interfaces::srv::dds_::GetParameters_Request_".into(),
            &qos,
            TopicKind::NoKey,
        )
        .unwrap();
    let rr = dp
        .create_topic(
            "rr/wheel_reconfig/get_parametersReply".into(),
            "rcl_interfaces::srv::dds_::GetParameters_Response_".into(),
            &qos,
            TopicKind::NoKey,
        )
        .unwrap();
    let w: no_key::DataWriterCdr<ri::GetParametersRequest> = dp
        .create_publisher(&qos)
        .unwrap()
        .create_datawriter_no_key_cdr(&rq, None)
        .unwrap();
    let r: no_key::SimpleDataReaderCdr<ri::GetParametersResponse> = dp
        .create_subscriber(&qos)
        .unwrap()
        .create_simple_datareader_no_key(&rr, None)
        .unwrap();
    let poll = mio_06::Poll::new().unwrap();
    poll.register(
        &r,
        mio_06::Token(0),
        mio_06::Ready::readable(),
        mio_06::PollOpt::edge(),
    )
    .unwrap();
    let mut events = mio_06::Events::with_capacity(4);
    // RustDDS's no-key writer cannot tell when it is matched, and the node's reply writer
    // matches our reader independently: a request sent before both are matched is lost
    // (volatile), so send again until a reply comes, as a client's retry would.
    let end = Instant::now() + Duration::from_secs(30);
    let mut sent = Vec::new();
    let mut got = None;
    while got.is_none() && Instant::now() < end {
        let related = SampleIdentity {
            writer_guid: r.guid(),
            sequence_number: SequenceNumber::UNKNOWN,
        };
        let opts = rustdds::WriteOptionsBuilder::new()
            .related_sample_identity(related)
            .build();
        let id = w
            .write_with_options(
                ri::GetParametersRequest {
                    names: vec!["dwell_time_s".into()],
                },
                opts,
            )
            .unwrap();
        sent.push(id.sequence_number);
        let wait = Instant::now() + Duration::from_millis(500);
        loop {
            r.drain_read_notifications();
            if let Ok(Some(dcc)) = r.try_take_one() {
                got = Some((dcc.related_sample_identity(), dcc.into_value()));
                break;
            }
            let left = wait.saturating_duration_since(Instant::now());
            if left.is_zero() {
                break;
            }
            // Woken by the reader's data notification (or the time running out).
            poll.poll(&mut events, Some(left)).unwrap();
        }
    }
    let log = std::fs::read_to_string(&node.1).unwrap_or_default();
    let (related, reply) = got.unwrap_or_else(|| panic!("no reply\n{log}"));
    let related = related.expect("reply without related sample identity");
    assert_eq!(related.writer_guid, r.guid(), "the client's reply reader");
    assert!(
        sent.contains(&related.sequence_number),
        "the request's own number: {:?} not in {sent:?}",
        related.sequence_number
    );
    assert_eq!(reply.values.len(), 1);
    assert_eq!(reply.values[0].double_value, 0.3);
}
