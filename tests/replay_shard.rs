//! `replay DIR --shard K/N`: the shards of a folder of bags together give exactly the
//! unsharded run — the same per-bag reports (bytes), the same summary rows — each bag in
//! exactly one shard; a shard of one bag is refused.

use assert_cmd::Command;
use serde_json::Value;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// A folder of three short bags written by the Python `rosbags` writer.
fn bag_folder(dir: &Path) -> PathBuf {
    let bags = dir.join("bags");
    std::fs::create_dir(&bags).unwrap();
    for (name, segs) in [
        ("a_sand", r#"[{"until_s":2,"soil":"dry_sand"}]"#),
        (
            "b_loam",
            r#"[{"until_s":2,"soil":"sandy_loam","slope_deg":10}]"#,
        ),
        ("c_clay", r#"[{"until_s":2,"soil":"clayey_soil"}]"#),
    ] {
        let out = std::process::Command::new("python3")
            .arg(format!("{ROOT}/tests/py/make_terrain_bag.py"))
            .arg(bags.join(name))
            .arg(segs)
            .output()
            .expect("python3 (tests/requirements.txt)");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    bags
}

fn replay(args: &[&str]) -> (bool, String) {
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .arg("replay")
        .args(args)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    (
        out.status.success(),
        text + &String::from_utf8_lossy(&out.stderr),
    )
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The summary's reports by bag name, and the report files of `dir` by name.
fn run(bags: &Path, report: &Path, shard: Option<&str>) -> (Vec<Value>, Vec<(String, Vec<u8>)>) {
    let mut args = vec![s(bags), "--json", "--jobs", "1", "--report", s(report)];
    if let Some(k) = shard {
        args.extend(["--shard", k]);
    }
    let (ok, out) = replay(&args);
    assert!(ok, "{out}");
    let v: Value = serde_json::Deserializer::from_str(&out)
        .into_iter::<Value>()
        .next()
        .unwrap()
        .unwrap();
    let reports = v["reports"].as_array().unwrap().clone();
    assert_eq!(v["bags"].as_u64(), Some(reports.len() as u64));
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(report)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect();
    files.sort();
    (reports, files)
}

#[test]
fn shards_of_a_folder_add_up_to_the_unsharded_run() {
    let dir = tempfile::tempdir().unwrap();
    let bags = bag_folder(dir.path());
    let (all, all_files) = run(&bags, &dir.path().join("all"), None);
    assert_eq!(all.len(), 3);

    let mut union = Vec::new();
    let mut union_files = Vec::new();
    let mut sizes = Vec::new();
    for k in ["1/2", "2/2"] {
        let d = dir.path().join(k.replace('/', "of"));
        let (r, f) = run(&bags, &d, Some(k));
        sizes.push(r.len());
        union.extend(r);
        union_files.extend(f);
    }
    // Sorted bags a, b, c dealt round robin: {a, c} and {b}.
    assert_eq!(sizes, [2, 1]);
    let name = |v: &Value| v["bag"].as_str().unwrap().to_string();
    union.sort_by_key(name);
    let mut all = all;
    all.sort_by_key(name);
    assert_eq!(union, all);
    union_files.sort();
    assert_eq!(union_files, all_files);
}

#[test]
fn a_shard_of_one_bag_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    // Refused before the bag is read: any file stands for one bag.
    let one = dir.path().join("one.mcap");
    std::fs::write(&one, b"").unwrap();
    let (ok, out) = replay(&[s(&one), "--shard", "1/2"]);
    assert!(!ok && out.contains("is one bag, not a folder"), "{out}");
    let (ok, out) = replay(&[s(dir.path()), "--shard", "0/2"]);
    assert!(!ok && out.contains("K counts from 1"), "{out}");
}
