//! The replay regression gate end to end: a baseline made by this build (the documented
//! `replay DIR --report BASELINE/` command) passes; one metric perturbed beyond its
//! tolerance fails with exit code 3 and that metric named in the table, the JSON diff and
//! the JUnit file (parsed by Python's xml.etree); folders give byte-identical results with
//! --jobs 1 and --jobs 2.

use assert_cmd::Command;
use serde_json::Value;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn py(script: &str, args: &[&str]) -> Vec<u8> {
    let out = std::process::Command::new("python3")
        .arg(format!("{ROOT}/tests/py/{script}"))
        .args(args)
        .output()
        .expect("python3 (tests/requirements.txt)");
    assert!(
        out.status.success(),
        "{script}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// A folder of three short bags written by the Python `rosbags` writer.
fn bag_folder(dir: &Path) -> PathBuf {
    let bags = dir.join("bags");
    std::fs::create_dir(&bags).unwrap();
    for (name, segs) in [
        (
            "flat_sand",
            r#"[{"until_s":4,"soil":"dry_sand"},{"until_s":8,"soil":"mars_simulant"}]"#,
        ),
        (
            "loam_slope",
            r#"[{"until_s":8,"soil":"sandy_loam","slope_deg":10}]"#,
        ),
        (
            "clay",
            r#"[{"until_s":3,"soil":"clayey_soil"},{"until_s":6,"soil":"dry_sand"}]"#,
        ),
    ] {
        py(
            "make_terrain_bag.py",
            &[bags.join(name).to_str().unwrap(), segs],
        );
    }
    bags
}

fn replay(args: &[&str]) -> (i32, String) {
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(ROOT)
        .arg("replay")
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr),
    )
}

fn junit(path: &Path) -> Value {
    serde_json::from_slice(&py("junit_check.py", &[path.to_str().unwrap()])).unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn gate_passes_on_its_own_baseline_and_names_a_perturbed_metric() {
    let dir = tempfile::tempdir().unwrap();
    let bags = bag_folder(dir.path());
    let base = dir.path().join("baseline");
    let (code, out) = replay(&[s(&bags), "--report", s(&base)]);
    assert_eq!(code, 0, "{out}");

    let j = dir.path().join("junit.xml");
    let (code, out) = replay(&[s(&bags), "--baseline", s(&base), "--junit", s(&j)]);
    assert_eq!(code, 0, "{out}");
    assert!(
        out.contains("gate: 3 bag(s) within the tolerances"),
        "{out}"
    );
    let x = junit(&j);
    assert_eq!(
        (x["tests"].as_u64(), x["failures"].as_u64()),
        (Some(3), Some(0))
    );

    // mean_slip + 0.05 is beyond the default 0.02.
    let f = base.join("loam_slope.json");
    let mut r: Value = serde_json::from_slice(&std::fs::read(&f).unwrap()).unwrap();
    let slip = r["mean_slip"].as_f64().unwrap();
    r["mean_slip"] = (slip + 0.05).into();
    std::fs::write(&f, serde_json::to_vec_pretty(&r).unwrap()).unwrap();

    let (code, out) = replay(&[s(&bags), "--baseline", s(&base), "--junit", s(&j)]);
    assert_eq!(code, 3, "{out}");
    let row = out
        .lines()
        .find(|l| l.starts_with("loam_slope") && l.contains("mean_slip"))
        .unwrap_or_else(|| panic!("no table row: {out}"));
    assert!(row.contains("FAIL") && row.contains("0.02"), "{row}");
    assert_eq!(
        out.lines().filter(|l| l.contains("FAIL")).count(),
        1,
        "{out}"
    );
    let x = junit(&j);
    assert_eq!(
        (x["tests"].as_u64(), x["failures"].as_u64()),
        (Some(3), Some(1))
    );
    let case = x["cases"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "loam_slope")
        .unwrap();
    assert!(case["failure"]
        .as_str()
        .unwrap()
        .starts_with("mean_slip: baseline"));

    // --json carries the same diff.
    let (code, out) = replay(&[s(&bags), "--baseline", s(&base), "--json"]);
    assert_eq!(code, 3);
    let v: Value = serde_json::Deserializer::from_str(&out)
        .into_iter::<Value>()
        .next()
        .unwrap()
        .unwrap();
    let g = &v["gate"];
    assert_eq!(
        (g["passed"].as_bool(), g["failed"].as_u64()),
        (Some(false), Some(1))
    );
    let verdict = g["verdicts"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["bag"] == "loam_slope")
        .unwrap();
    let m = verdict["metrics"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["metric"] == "mean_slip")
        .unwrap();
    assert_eq!(m["passed"], false);
    assert!((m["baseline"].as_f64().unwrap() - (slip + 0.05)).abs() < 1e-12);
    assert!((m["now"].as_f64().unwrap() - slip).abs() < 1e-12);
    assert_eq!(m["limit"].as_f64(), Some(0.02));

    // A wider tolerance lets it pass; a bad one is an error naming it (exit 1).
    let (code, out) = replay(&[
        s(&bags),
        "--baseline",
        s(&base),
        "--tolerance",
        "mean_slip=0.06",
    ]);
    assert_eq!(code, 0, "{out}");
    let (code, out) = replay(&[
        s(&bags),
        "--baseline",
        s(&base),
        "--tolerance",
        "mean_slip=lots",
    ]);
    assert_eq!(code, 1);
    assert!(
        out.contains("--tolerance mean_slip") && out.contains("lots"),
        "{out}"
    );

    // The baseline is an input: a report folder on top of it is refused, nothing written.
    let before = std::fs::read(&f).unwrap();
    let (code, out) = replay(&[s(&bags), "--baseline", s(&base), "--report", s(&base)]);
    assert_eq!(code, 1);
    assert!(
        out.contains("--report") && out.contains("--baseline"),
        "{out}"
    );
    assert_eq!(std::fs::read(&f).unwrap(), before);

    // A bag without a baseline fails the gate.
    std::fs::remove_file(base.join("clay.json")).unwrap();
    std::fs::remove_file(&f).unwrap();
    let (code, out) = replay(&[s(&bags), "--baseline", s(&base)]);
    assert_eq!(code, 3, "{out}");
    assert!(out.contains("no baseline report for this bag"), "{out}");

    // One bag against its report file.
    let one = bags.join("flat_sand");
    let (code, out) = replay(&[s(&one), "--baseline", s(&base.join("flat_sand.json"))]);
    assert_eq!(code, 0, "{out}");
}

#[test]
fn jobs_do_not_change_the_results() {
    let dir = tempfile::tempdir().unwrap();
    let bags = bag_folder(dir.path());
    let mut trees = Vec::new();
    // The same output paths (reports name them), emptied between the runs.
    let o = dir.path().join("out");
    for jobs in ["1", "2"] {
        let _ = std::fs::remove_dir_all(&o);
        let (code, out) = replay(&[
            s(&bags),
            "--jobs",
            jobs,
            "--report",
            s(&o.join("reports")),
            "--out",
            s(&o.join("bags")),
        ]);
        assert_eq!(code, 0, "{out}");
        let mut files = Vec::new();
        for sub in ["reports", "bags"] {
            let mut names: Vec<_> = std::fs::read_dir(o.join(sub))
                .unwrap()
                .map(|e| e.unwrap().path())
                .collect();
            names.sort();
            for p in names {
                files.push((
                    p.file_name().unwrap().to_owned(),
                    std::fs::read(&p).unwrap(),
                ));
            }
        }
        trees.push(files);
    }
    assert_eq!(trees[0].len(), 6);
    assert!(trees[0] == trees[1], "--jobs 1 and --jobs 2 differ");
}

/// The README's CI jobs (GitHub Actions and GitLab) are valid YAML and their replay command,
/// run as written from a checkout, passes against the committed baseline (`baseline/`,
/// regenerated with `cargo run --release -- replay bags/ --report baseline/`) and leaves the
/// JUnit file and plots it publishes.
#[test]
fn readme_ci_jobs_gate_the_shipped_bags_against_the_committed_baseline() {
    let readme = std::fs::read_to_string(format!("{ROOT}/README.md")).unwrap();
    let section = readme
        .split("## Replay in CI")
        .nth(1)
        .unwrap()
        .split("\n## ")
        .next()
        .unwrap();
    let blocks: Vec<&str> = section
        .split("```yaml\n")
        .skip(1)
        .map(|b| b.split("```").next().unwrap())
        .collect();
    assert_eq!(blocks.len(), 2, "GitHub Actions and GitLab jobs");
    let mut commands = Vec::new();
    for b in &blocks {
        let y: serde_yaml::Value = serde_yaml::from_str(b).unwrap();
        let text = serde_yaml::to_string(&y).unwrap();
        assert!(text.contains("replay-junit.xml"), "{text}");
        // the folded (>-) replay command
        fn find(v: &serde_yaml::Value, out: &mut Vec<String>) {
            match v {
                serde_yaml::Value::String(s) if s.contains("wheel-reconfig replay") => {
                    out.push(s.clone())
                }
                serde_yaml::Value::Sequence(a) => a.iter().for_each(|x| find(x, out)),
                serde_yaml::Value::Mapping(m) => m.values().for_each(|x| find(x, out)),
                _ => {}
            }
        }
        find(&y, &mut commands);
    }
    assert_eq!(commands.len(), 2, "{commands:?}");
    assert_eq!(commands[0], commands[1], "both jobs run the same gate");
    let words: Vec<&str> = commands[0].split_whitespace().collect();
    assert_eq!(words[..2], ["./target/release/wheel-reconfig", "replay"]);
    // A checkout: the bags, baseline and config it reads; outputs land beside them.
    let dir = tempfile::tempdir().unwrap();
    for d in ["bags", "baseline", "config"] {
        std::os::unix::fs::symlink(format!("{ROOT}/{d}"), dir.path().join(d)).unwrap();
    }
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(dir.path())
        .args(&words[1..])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "the shipped bags left the committed baseline's tolerances; if the change is \
         intended, regenerate it: rm -rf baseline && cargo run --release -- replay bags/ \
         --report baseline/\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let x = junit(&dir.path().join("replay-junit.xml"));
    let baseline_files = std::fs::read_dir(format!("{ROOT}/baseline"))
        .unwrap()
        .count();
    assert_eq!(x["tests"].as_u64(), Some(baseline_files as u64));
    assert_eq!(x["failures"].as_u64(), Some(0));
    assert!(dir
        .path()
        .join("replay-out/plots/mixed_traverse/slip.svg")
        .exists());
}
