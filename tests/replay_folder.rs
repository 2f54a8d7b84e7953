//! A folder of loose `.mcap` files is a folder of bags, one report each; only files named
//! as rosbag2 names the pieces of one split bag (`<folder>_0.mcap`, `<folder>_1.mcap`, …)
//! replay as that one bag when its metadata.yaml is missing.

use assert_cmd::Command;
use serde_json::Value;
use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const BAGS: [&str; 2] = ["dry_sand_slope.mcap", "sandy_loam_bump.mcap"];

fn replay_json(path: &Path) -> Value {
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .args(["replay", path.to_str().unwrap(), "--json", "--jobs", "1"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::Deserializer::from_str(&text)
        .into_iter::<Value>()
        .next()
        .unwrap()
        .unwrap()
}

fn copy_as(dir: &Path, names: [&str; 2]) {
    std::fs::create_dir(dir).unwrap();
    for (bag, name) in BAGS.iter().zip(names) {
        std::fs::copy(Path::new(ROOT).join("bags").join(bag), dir.join(name)).unwrap();
    }
}

fn messages_read(v: &Value) -> u64 {
    v["messages_read"].as_u64().unwrap()
}

#[test]
fn loose_bags_in_a_folder_are_separate_bags_and_split_pieces_are_one() {
    let tmp = tempfile::tempdir().unwrap();
    let alone: Vec<u64> = BAGS
        .iter()
        .map(|b| messages_read(&replay_json(&Path::new(ROOT).join("bags").join(b))))
        .collect();

    let loose = tmp.path().join("archive");
    copy_as(&loose, ["run_a.mcap", "run_b.mcap"]);
    let v = replay_json(&loose);
    let reports = v["reports"].as_array().expect("a folder summary");
    assert_eq!(v["bags"].as_u64(), Some(2));
    let read: Vec<u64> = reports.iter().map(messages_read).collect();
    assert_eq!(read, alone, "each loose file replayed as its own bag");

    let split = tmp.path().join("trip");
    copy_as(&split, ["trip_0.mcap", "trip_1.mcap"]);
    let v = replay_json(&split);
    assert!(v.get("reports").is_none(), "one bag, not a folder: {v}");
    assert_eq!(messages_read(&v), alone.iter().sum::<u64>());
}
