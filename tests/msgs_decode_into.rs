//! The hand-written CDR decoders of the replay's hot message types (`WheelState`,
//! `TerrainClass`, `msgs::DecodeInto`): on payloads encoded by the Python `rosbags` library
//! they give every field the serde decoder gives (also compared by re-encoding, so -0.0 and
//! NaN count), into buffers that held other messages; on truncated, bit-flipped, padded and
//! big-endian payloads they take nothing serde refuses, and `decode_payload_into` gives
//! serde's value or serde's error.

mod cli_support;

use wheel_reconfig::msgs::*;

fn header(frame: &str) -> Header {
    Header {
        stamp: Time {
            sec: 1_700_000_123,
            nanosec: 987_654_321,
        },
        frame_id: frame.into(),
    }
}

fn wheel_state(names: &[&str], v: f64) -> WheelState {
    let n = names.len();
    let f = |k: f64| (0..n).map(|i| v * k + i as f64 * 0.25).collect::<Vec<_>>();
    WheelState {
        header: header("base_link"),
        name: names.iter().map(|s| s.to_string()).collect(),
        radius_m: f(1.0),
        width_m: f(0.5),
        angular_velocity_rad_s: f(-3.0),
        motor_current_a: f(2.0),
        duty_cycle: f(10.0),
        actuator_status: (0..n).map(|i| (i % 3) as u8).collect(),
    }
}

fn wheel_states() -> Vec<WheelState> {
    let six = &DEFAULT_WHEEL_NAMES[..];
    let mut odd = wheel_state(&["räder_front", "", "middle_ü"], 0.1);
    odd.header.frame_id = String::new();
    odd.angular_velocity_rad_s = vec![1e300, -2.5e-300, -0.0];
    let many: Vec<String> = (0..13).map(|i| format!("rear_{}", "x".repeat(i))).collect();
    let many: Vec<&str> = many.iter().map(String::as_str).collect();
    vec![
        wheel_state(six, 0.15),
        wheel_state(&six[..1], 0.2),
        WheelState::default(),
        odd,
        wheel_state(&many, 1e-9),
        wheel_state(six, -7.5),
    ]
}

fn terrains() -> Vec<TerrainClass> {
    let soil = SoilParameters {
        header: header("map"),
        n: 1.1,
        kc: 0.9e3,
        kphi: 1523.4e3,
        cohesion_pa: 1040.0,
        friction_angle_deg: 28.0,
        shear_modulus_m: 0.025,
        unit_weight_n_m3: 15696.0,
    };
    vec![
        TerrainClass {
            header: header("odom"),
            soil: "dry_sand".into(),
            confidence: 0.85,
            slope_deg: -12.5,
            obstacle_height_m: 0.07,
            has_soil_parameters: true,
            soil_parameters: soil.clone(),
        },
        TerrainClass {
            soil: "unknown".into(),
            ..Default::default()
        },
        TerrainClass {
            header: header("base_link_with_a_longer_frame"),
            soil: "mars_simulant".into(),
            confidence: 0.9,
            slope_deg: 10.0,
            obstacle_height_m: 0.0,
            has_soil_parameters: false,
            soil_parameters: SoilParameters { n: -0.0, ..soil },
        },
    ]
}

/// Payloads of `values` as the Python `rosbags` encoder writes them (tests/py/cdr_compare.py).
fn rosbags<T: RosMessage>(values: &[T]) -> Vec<Vec<u8>> {
    let input: Vec<serde_json::Value> = values
        .iter()
        .map(|v| serde_json::json!({"type": T::ros_type(), "value": v}))
        .collect();
    cli_support::rosbags_encode(&input)
}

/// Decodes every rosbags payload of `values` into one reused buffer (that held the previous
/// sample, or `dirty` first), field for field as serde does.
fn matches_rosbags<T: RosMessage + DecodeInto>(values: &[T], dirty: T) {
    let py = rosbags(values);
    assert_eq!(py.len(), values.len());
    let mut buf = dirty;
    // Forwards then backwards: buffers grow and shrink.
    let order: Vec<usize> = (0..values.len()).chain((0..values.len()).rev()).collect();
    for i in order {
        let bytes = &py[i];
        assert_eq!(
            &encode_payload(&values[i]).unwrap(),
            bytes,
            "{} #{i}: Rust vs rosbags",
            T::ros_type()
        );
        assert!(
            read_payload_into(bytes, &mut buf).is_some(),
            "{} #{i}: the hand-written decoder deferred on rosbags bytes",
            T::ros_type()
        );
        let serde = decode_payload::<T>(bytes).unwrap();
        // Re-encoded byte for byte (NaN and -0.0 included), and equal field for field.
        assert_eq!(&encode_payload(&buf).unwrap(), bytes, "#{i}");
        assert_eq!(
            encode_payload(&serde).unwrap(),
            encode_payload(&buf).unwrap()
        );
        assert_eq!(serde, buf, "{} #{i}", T::ros_type());
    }
}

#[test]
fn hand_written_decoders_give_serdes_fields_on_rosbags_payloads() {
    let mut dirty = wheel_state(&DEFAULT_WHEEL_NAMES[..], 3.0);
    dirty.name.iter_mut().for_each(|n| n.push_str("_old"));
    matches_rosbags(&wheel_states(), dirty);
    let dirty = TerrainClass {
        soil: "a previous soil".into(),
        has_soil_parameters: true,
        ..terrains()[0].clone()
    };
    matches_rosbags(&terrains(), dirty);
}

/// Every truncation, single-byte corruption (xor 0x01, 0x80, 0xff), trailing padding and
/// the big-endian form of `value`: where the hand-written decoder takes a payload serde
/// takes it with the same value; `decode_payload_into` always answers as serde does.
fn takes_nothing_serde_refuses<T: RosMessage + DecodeInto + Default>(value: &T) -> usize {
    let good = encode_payload(value).unwrap();
    let mut payloads: Vec<Vec<u8>> = (0..good.len()).map(|n| good[..n].to_vec()).collect();
    for i in 0..good.len() {
        for x in [0x01u8, 0x80, 0xff] {
            let mut p = good.clone();
            p[i] ^= x;
            payloads.push(p);
        }
    }
    for extra in 1..=8 {
        let mut p = good.clone();
        p.extend(std::iter::repeat_n(0u8, extra));
        payloads.push(p);
    }
    let mut be = vec![0, 0, 0, 0];
    be.extend(cdr_encoding::to_vec::<T, byteorder::BigEndian>(value).unwrap());
    payloads.push(be);
    let mut fast_taken = 0;
    let mut buf = T::default();
    let mut into = T::default();
    for p in &payloads {
        let serde = decode_payload::<T>(p);
        if read_payload_into(p, &mut buf).is_some() {
            fast_taken += 1;
            let s = serde
                .as_ref()
                .unwrap_or_else(|e| panic!("taken by the hand-written decoder only: {e}"));
            assert_eq!(encode_payload(s).unwrap(), encode_payload(&buf).unwrap());
        }
        match (decode_payload_into(p, &mut into), &serde) {
            (Ok(()), Ok(s)) => {
                assert_eq!(encode_payload(s).unwrap(), encode_payload(&into).unwrap())
            }
            (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string()),
            (a, b) => panic!("decode_payload_into {a:?} but serde {b:?}"),
        }
    }
    fast_taken
}

#[test]
fn hand_written_decoders_take_nothing_serde_refuses() {
    let mut taken = 0;
    // Non-finite values (JSON cannot carry them to rosbags) decode too.
    let mut non_finite = wheel_state(&DEFAULT_WHEEL_NAMES[..2], 0.3);
    non_finite.radius_m = vec![f64::NAN, f64::NEG_INFINITY];
    for w in wheel_states().iter().chain([&non_finite]) {
        taken += takes_nothing_serde_refuses(w);
    }
    for t in terrains() {
        taken += takes_nothing_serde_refuses(&t);
    }
    // Many corrupted payloads still decode (flipped value bits): the fast path was exercised.
    assert!(taken > 500, "{taken}");
}

#[test]
fn reused_wheel_state_equals_a_clone() {
    let states = wheel_states();
    let mut buf = WheelState::default();
    for s in states.iter().chain(states.iter().rev()) {
        buf.assign_from(s);
        assert_eq!(format!("{buf:?}"), format!("{s:?}"));
    }
}

#[test]
fn reused_terrain_class_equals_a_clone() {
    let all = terrains();
    let mut buf = TerrainClass::default();
    for t in all.iter().chain(all.iter().rev()) {
        buf.assign_from(t);
        assert_eq!(&buf, t);
    }
}
