//! Property tests of every decoder a file or the network can reach: the CDR decoders of every
//! message type, the MCAP/rosbag2 reader (and `bag recover`), and the YAML/CSV loaders. Inputs
//! are random bytes and mutations (flipped, cut, spliced bytes; edited lines) of real seeds
//! from `bags/` and `config/`. The property: an error or a value, never a panic or a hang.

use proptest::prelude::*;
use std::path::Path;
use wheel_reconfig::bag::{BagReader, BagWriter, QosProfile, WriterOptions};
use wheel_reconfig::msgs::*;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn cfg(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A byte-level mutation: flips, a cut, a splice of random bytes.
#[derive(Debug, Clone)]
enum Edit {
    Flip(usize, u8),
    Cut(usize),
    Insert(usize, Vec<u8>),
    Set(usize, u32),
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    prop::collection::vec(
        prop_oneof![
            (any::<usize>(), 1u8..=255).prop_map(|(i, x)| Edit::Flip(i, x)),
            any::<usize>().prop_map(Edit::Cut),
            (any::<usize>(), prop::collection::vec(any::<u8>(), 1..16))
                .prop_map(|(i, v)| Edit::Insert(i, v)),
            (
                any::<usize>(),
                prop_oneof![Just(u32::MAX), Just(0x7fff_ffff), any::<u32>()]
            )
                .prop_map(|(i, v)| Edit::Set(i, v)),
        ],
        1..6,
    )
}

fn apply(seed: &[u8], edits: &[Edit]) -> Vec<u8> {
    let mut b = seed.to_vec();
    for e in edits {
        let n = b.len().max(1);
        match e {
            Edit::Flip(i, x) => {
                if let Some(v) = b.get_mut(i % n) {
                    *v ^= x;
                }
            }
            Edit::Cut(i) => b.truncate(i % n),
            Edit::Insert(i, v) => {
                let at = i % (b.len() + 1);
                b.splice(at..at, v.iter().copied());
            }
            Edit::Set(i, v) => {
                let at = i % n;
                if at + 4 <= b.len() {
                    b[at..at + 4].copy_from_slice(&v.to_le_bytes());
                }
            }
        }
    }
    b
}

/// Seeds: the default and a filled message of every type, encoded.
fn cdr_seeds() -> Vec<(&'static str, Vec<u8>)> {
    let h = Header::at(1_500_000_000, "base_link");
    let ws = WheelState {
        header: h.clone(),
        name: vec!["front_left".into(), "rear_right".into()],
        radius_m: vec![0.15, 0.15],
        width_m: vec![0.2, 0.2],
        angular_velocity_rad_s: vec![1.0, 1.0],
        motor_current_a: vec![2.0, 2.0],
        duty_cycle: vec![50.0, 50.0],
        actuator_status: vec![0, 1],
    };
    let tc = TerrainClass {
        header: h.clone(),
        soil: "dry_sand".into(),
        confidence: 0.9,
        slope_deg: 10.0,
        has_soil_parameters: true,
        ..Default::default()
    };
    let rc = WheelReconfig {
        header: h.clone(),
        name: vec!["a".into()],
        radius_m: vec![0.15],
        width_m: vec![0.2],
        terrain_key: "dry_sand/flat".into(),
        reason: "table".into(),
        ..Default::default()
    };
    let pwm = PwmSetpoint {
        header: h.clone(),
        name: vec!["a".into(), "b".into()],
        duty_cycle: vec![10.0, -10.0],
    };
    let diag = DiagnosticArray {
        header: h.clone(),
        status: vec![DiagnosticStatus {
            name: "wheel_reconfig".into(),
            message: "ok".into(),
            values: vec![KeyValue {
                key: "k".into(),
                value: "v".into(),
            }],
            ..Default::default()
        }],
    };
    let e = |r: Result<Vec<u8>, CdrError>| r.unwrap();
    vec![
        ("WheelState", e(encode_payload(&ws))),
        ("TerrainClass", e(encode_payload(&tc))),
        ("WheelReconfig", e(encode_payload(&rc))),
        ("PwmSetpoint", e(encode_payload(&pwm))),
        ("DiagnosticArray", e(encode_payload(&diag))),
        ("PlantState", e(encode_payload(&PlantState::default()))),
        ("Clock", e(encode_payload(&Clock::default()))),
        ("Header", e(encode_payload(&h))),
    ]
}

/// Decodes `bytes` as every message type (and validates what decodes).
fn decode_all(bytes: &[u8]) {
    if let Ok(m) = decode_payload::<WheelState>(bytes) {
        let _ = m.validate();
    }
    if let Ok(m) = decode_payload::<TerrainClass>(bytes) {
        let _ = m.validate();
    }
    if let Ok(m) = decode_payload::<WheelReconfig>(bytes) {
        let _ = m.validate();
    }
    if let Ok(m) = decode_payload::<PwmSetpoint>(bytes) {
        let _ = m.validate();
    }
    let _ = decode_payload::<DiagnosticArray>(bytes);
    let _ = decode_payload::<PlantState>(bytes);
    let _ = decode_payload::<Clock>(bytes);
    let _ = decode_payload::<Header>(bytes);
}

proptest! {
    #![proptest_config(cfg(600))]

    #[test]
    fn cdr_decoders_take_random_bytes(bytes in prop::collection::vec(any::<u8>(), 0..300)) {
        decode_all(&bytes);
        let mut with_header = ENCAPSULATION_CDR_LE.to_vec();
        with_header.extend_from_slice(&bytes);
        decode_all(&with_header);
    }

    #[test]
    fn cdr_decoders_take_mutated_messages(which in 0usize..8, e in edits()) {
        let seeds = cdr_seeds();
        let (_, seed) = &seeds[which % seeds.len()];
        decode_all(&apply(seed, &e));
    }
}

fn small_bag(path: &Path) {
    let mut w = BagWriter::create(
        path,
        WriterOptions {
            chunk_size: 2048,
            ..WriterOptions::default()
        },
    )
    .unwrap();
    let t = w
        .add_topic_for::<TerrainClass>("/terrain_class", &[QosProfile::reliable(10)])
        .unwrap();
    let s = w
        .add_topic_for::<WheelState>("/wheel_state", &[QosProfile::reliable(10)])
        .unwrap();
    for i in 0..40u64 {
        let ns = 1_000_000_000 + i * 100_000_000;
        let m = TerrainClass {
            header: Header::at(ns, "base_link"),
            soil: "dry_sand".into(),
            confidence: 0.9,
            ..Default::default()
        };
        w.write(t, ns, &m).unwrap();
        w.write(
            s,
            ns,
            &WheelState {
                name: vec!["a".into()],
                radius_m: vec![0.15],
                ..Default::default()
            },
        )
        .unwrap();
    }
    w.finish().unwrap();
}

fn read_whole(path: &Path) {
    if let Ok(mut r) = BagReader::open(path) {
        let mut n = 0;
        while let Ok(Some(m)) = r.next_message() {
            let _ = m.decode::<TerrainClass>();
            n += 1;
            assert!(
                n < 10_000,
                "a mutated 80-message bag yields endless messages"
            );
        }
    }
}

#[test]
fn mcap_reader_and_recover_take_mutated_bags() {
    let dir = tempfile::tempdir().unwrap();
    let seed_path = dir.path().join("seed.mcap");
    small_bag(&seed_path);
    let seeds = [
        std::fs::read(&seed_path).unwrap(),
        std::fs::read(Path::new(ROOT).join("bags/bump_and_flicker/bump_and_flicker.mcap")).unwrap(),
    ];
    let p = dir.path().join("m.mcap");
    let out = dir.path().join("r.mcap");
    let mut runner = proptest::test_runner::TestRunner::new(cfg(300));
    runner
        .run(&(0usize..2, edits()), |(which, e)| {
            std::fs::write(&p, apply(&seeds[which], &e)).unwrap();
            read_whole(&p);
            if wheel_reconfig::bag::recover::recover(&p, &out).is_ok() {
                // What recover writes is a valid bag.
                let mut r = BagReader::open(&out).unwrap();
                while r.next_message().unwrap().is_some() {}
            }
            Ok(())
        })
        .unwrap();
}

/// A text mutation: a line edited, deleted, duplicated, or a hostile token put in.
fn text_edits() -> impl Strategy<Value = Vec<(usize, u8, usize)>> {
    prop::collection::vec((any::<usize>(), 0u8..6, any::<usize>()), 1..4)
}

const TOKENS: [&str; 8] = [".nan", "1e308", "-1", "[", "", "~", "- x", "{a: 1}"];

fn apply_text(seed: &str, edits: &[(usize, u8, usize)]) -> String {
    let mut lines: Vec<String> = seed.lines().map(String::from).collect();
    for (i, kind, t) in edits {
        if lines.is_empty() {
            break;
        }
        let at = i % lines.len();
        let token = TOKENS[t % TOKENS.len()];
        match kind {
            0 => {
                lines.remove(at);
            }
            1 => {
                let l = lines[at].clone();
                lines.insert(at, l);
            }
            2 => {
                // Replace the value after the first ':'.
                if let Some(c) = lines[at].find(':') {
                    lines[at] = format!("{} {token}", &lines[at][..=c]);
                }
            }
            3 => lines[at].push_str(token),
            4 => {
                let cut = t % (lines[at].len() + 1);
                if lines[at].is_char_boundary(cut) {
                    lines[at].truncate(cut);
                }
            }
            _ => lines.insert(at, format!("x{t}: {token}")),
        }
    }
    lines.join("\n")
}

#[test]
fn yaml_and_csv_loaders_take_mutated_configs() {
    use wheel_reconfig::plant::RoverConfig;
    use wheel_reconfig::table::{metrics_csv, Grid, Table};
    let read = |p: &str| std::fs::read_to_string(Path::new(ROOT).join(p)).unwrap();
    let rover = read("config/rover.yaml");
    let grid = read("config/table_grid.yaml");
    let soil = read("config/soils/dry_sand.yaml");
    let course = read("config/courses/mixed_traverse.yaml");
    let csv = read("tests/data/thesis_table_4_4.csv");
    let origin = Path::new("fuzz.yaml");
    let mut runner = proptest::test_runner::TestRunner::new(cfg(400));
    runner
        .run(&(0usize..5, text_edits()), |(which, e)| {
            match which {
                0 => drop(RoverConfig::from_yaml_str(&apply_text(&rover, &e), origin)),
                1 => drop(Grid::from_yaml_str(&apply_text(&grid, &e), origin)),
                2 => drop(wheel_reconfig::physics::Soil::from_yaml_str(
                    &apply_text(&soil, &e),
                    origin,
                )),
                3 => drop(wheel_reconfig::plant::Terrain::from_course_str(
                    &apply_text(&course, &e),
                    origin,
                )),
                _ => drop(metrics_csv::parse(&apply_text(&csv, &e), origin)),
            }
            Ok(())
        })
        .unwrap();
    // The table (large: fewer cases); whatever loads is validated, so its winners are inside
    // the actuator's range.
    let table = read("config/lookup_table.yaml");
    let act = RoverConfig::builtin().unwrap().actuator;
    let mut runner = proptest::test_runner::TestRunner::new(cfg(60));
    runner
        .run(&text_edits(), |e| {
            if let Ok(t) = Table::from_yaml(&apply_text(&table, &e), "fuzz.yaml", None) {
                for c in &t.candidates {
                    prop_assert!(c.radius_m >= act.radius_min_m && c.radius_m <= act.radius_max_m);
                }
            }
            Ok(())
        })
        .unwrap();
}
