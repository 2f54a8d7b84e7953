//! Tables past one machine: a small grid built whole and as 3 shards + `table merge` gives the
//! same bytes; a merge refuses shards of another grid, rover or soil set, another code
//! version, a shard twice, a missing shard and an edited slice, naming the file; `--shard`
//! refuses K/N texts that are no shard.

use assert_cmd::Command;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// 2 soils × (flat, 1 slope, 1 obstacle) × 3 candidates, 2 s runs of the full plant; one
/// soil is a file (`soil.yaml` in `dir`) so a test can change it between shards.
fn grid(dir: &Path, name: &str, slope: f64) -> PathBuf {
    let soil = dir.join("soil.yaml");
    if !soil.exists() {
        std::fs::copy(format!("{ROOT}/config/soils/sandy_loam.yaml"), &soil).unwrap();
    }
    let text = format!(
        "soils: [dry_sand, {}]\nslopes_deg: [{slope}]\nobstacles_m: [0.1]\n\
         candidates: {{count: 3, radius_min_m: 0.13, radius_max_m: 0.17}}\n\
         run: {{duration_s: 2.0, dt_s: 0.005, duty_pct: 50.0}}\n",
        soil.display()
    );
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn cli(args: &[&str]) -> (bool, String) {
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr),
    )
}

fn ok(args: &[&str]) -> String {
    let (ok, out) = cli(args);
    assert!(ok, "wheel-reconfig {}: {out}", args.join(" "));
    out
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn build_shard(grid: &Path, k: usize, n: usize, out: &Path, extra: &[&str]) {
    let shard = format!("{k}/{n}");
    let mut args = vec![
        "table",
        "build",
        "--grid",
        s(grid),
        "--jobs",
        "2",
        "--shard",
        &shard,
        "--out",
        s(out),
    ];
    args.extend_from_slice(extra);
    ok(&args);
}

fn merge_err(shards: &[&Path], out: &Path) -> String {
    let mut args = vec!["table", "merge", "--out", s(out)];
    args.extend(shards.iter().map(|p| s(p)));
    let (ok, text) = cli(&args);
    assert!(!ok, "merge of {shards:?} should fail: {text}");
    assert!(!out.exists(), "a refused merge wrote {}", out.display());
    text
}

#[test]
fn three_shards_merge_to_the_bytes_of_one_build_and_bad_sets_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let g = grid(d, "grid.yaml", 10.0);
    let whole = d.join("whole.yaml");
    ok(&[
        "table",
        "build",
        "--grid",
        s(&g),
        "--jobs",
        "2",
        "--out",
        s(&whole),
    ]);
    let shards: Vec<PathBuf> = (1..=3).map(|k| d.join(format!("s{k}.yaml"))).collect();
    for (k, p) in shards.iter().enumerate() {
        build_shard(&g, k + 1, 3, p, &[]);
    }
    // 18 runs dealt round robin: 6 per shard.
    let one: serde_yaml::Value =
        serde_yaml::from_str(&std::fs::read_to_string(&shards[1]).unwrap()).unwrap();
    let runs: Vec<u64> = one["runs"]
        .as_sequence()
        .unwrap()
        .iter()
        .map(|r| r["run"].as_u64().unwrap())
        .collect();
    assert_eq!(runs, [1, 4, 7, 10, 13, 16]);

    let merged = d.join("merged.yaml");
    // Any order of the shard files.
    ok(&[
        "table",
        "merge",
        "--out",
        s(&merged),
        s(&shards[2]),
        s(&shards[0]),
        s(&shards[1]),
    ]);
    let a = std::fs::read(&whole).unwrap();
    let b = std::fs::read(&merged).unwrap();
    assert!(a == b, "merged table differs from the whole build");
    // And it is a table the loader takes.
    ok(&["table", "show", "--table", s(&merged)]);

    let out = d.join("refused.yaml");
    // A shard missing.
    let e = merge_err(&[&shards[0], &shards[2]], &out);
    assert!(e.contains("2/3 missing"), "{e}");
    // A shard twice.
    let copy = d.join("s1-copy.yaml");
    std::fs::copy(&shards[0], &copy).unwrap();
    let e = merge_err(&[&shards[0], &shards[1], &shards[2], &copy], &out);
    assert!(
        e.contains("given twice") && e.contains("s1-copy.yaml"),
        "{e}"
    );
    // A shard of another grid.
    let other_grid = grid(d, "grid15.yaml", 15.0);
    let foreign = d.join("foreign.yaml");
    build_shard(&other_grid, 2, 3, &foreign, &[]);
    let e = merge_err(&[&shards[0], &foreign, &shards[2]], &out);
    assert!(
        e.contains("foreign.yaml") && e.contains("grid differs"),
        "{e}"
    );
    // A shard for another rover.
    let rover = d.join("rover.yaml");
    let text = std::fs::read_to_string(format!("{ROOT}/config/rover.yaml")).unwrap();
    assert!(text.contains("chassis_kg: 30.0"));
    std::fs::write(&rover, text.replace("chassis_kg: 30.0", "chassis_kg: 31.0")).unwrap();
    let heavy = d.join("heavy.yaml");
    build_shard(&g, 2, 3, &heavy, &["--rover", s(&rover)]);
    let e = merge_err(&[&shards[0], &heavy, &shards[2]], &out);
    assert!(
        e.contains("heavy.yaml") && e.contains("rover differs"),
        "{e}"
    );
    // The same grid file, but the soil file changed between shards.
    let soil = d.join("soil.yaml");
    let text = std::fs::read_to_string(&soil).unwrap();
    assert!(text.contains("n: 0.7"));
    std::fs::write(&soil, text.replace("n: 0.7", "n: 0.8")).unwrap();
    let resoiled = d.join("resoiled.yaml");
    build_shard(&g, 2, 3, &resoiled, &[]);
    let e = merge_err(&[&shards[0], &resoiled, &shards[2]], &out);
    assert!(
        e.contains("resoiled.yaml") && e.contains("soil set differs"),
        "{e}"
    );
    // Another code version.
    let old = d.join("old.yaml");
    let text = std::fs::read_to_string(&shards[1]).unwrap();
    let made_by = format!("wheel-reconfig {}", env!("CARGO_PKG_VERSION"));
    assert!(text.contains(&made_by));
    std::fs::write(&old, text.replace(&made_by, "wheel-reconfig 0.0.9")).unwrap();
    let e = merge_err(&[&shards[0], &old, &shards[2]], &out);
    assert!(
        e.contains("old.yaml") && e.contains("made by wheel-reconfig 0.0.9"),
        "{e}"
    );
    // A slice that is not the shard's (a run renumbered).
    let edited = d.join("edited.yaml");
    std::fs::write(&edited, text.replacen("run: 4\n", "run: 5\n", 1)).unwrap();
    let e = merge_err(&[&shards[0], &edited, &shards[2]], &out);
    assert!(e.contains("edited.yaml") && e.contains("slice"), "{e}");
    // A whole table is not a shard.
    let e = merge_err(&[&whole], &out);
    assert!(e.contains("whole table, not a shard"), "{e}");
}

#[test]
fn shard_texts_that_are_no_shard_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let g = grid(dir.path(), "grid.yaml", 10.0);
    let out = dir.path().join("s.yaml");
    for (text, reason) in [
        ("0/3", "K counts from 1"),
        ("4/3", "greater than N"),
        ("1/0", "N must be at least 1"),
        ("a/b", "not a whole number"),
    ] {
        let (ok, e) = cli(&[
            "table",
            "build",
            "--grid",
            s(&g),
            "--shard",
            text,
            "--out",
            s(&out),
        ]);
        assert!(!ok && e.contains(reason) && e.contains(text), "{text}: {e}");
    }
    // A shard never overwrites the table at the default path.
    let (ok, e) = cli(&["table", "build", "--grid", s(&g), "--shard", "1/2"]);
    assert!(!ok && e.contains("give --out"), "{e}");
    assert!(!out.exists());
}
