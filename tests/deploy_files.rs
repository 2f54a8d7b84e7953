//! The shipped scale-out files run as written: the Kubernetes Jobs parse as YAML (an Indexed
//! Job whose completions match its shard count), and their shell commands and the Slurm
//! scripts, run here with the Job's or Slurm's variables set on a tiny grid, build the shards
//! and merge them into the bytes of one `table build`. The example grid has the size the
//! README states.

use assert_cmd::Command;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn bin() -> PathBuf {
    assert_cmd::cargo::cargo_bin("wheel-reconfig")
}

/// 1 soil × (flat, 5°) × 2 candidates, 1 s runs.
fn tiny_grid(dir: &Path) -> PathBuf {
    let p = dir.join("tiny.yaml");
    std::fs::write(
        &p,
        "soils: [dry_sand]\nslopes_deg: [5]\nobstacles_m: []\n\
         candidates: {count: 2, radius_min_m: 0.13, radius_max_m: 0.17}\n\
         run: {duration_s: 1.0, dt_s: 0.005, duty_pct: 50.0}\n",
    )
    .unwrap();
    p
}

fn whole_table(grid: &Path, out: &Path) -> Vec<u8> {
    let o = Command::new(bin())
        .current_dir(ROOT)
        .args(["table", "build", "--jobs", "1", "--grid"])
        .arg(grid)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::read(out).unwrap()
}

fn sh(script: &str, cwd: &Path, env: &[(&str, &str)]) {
    let path = format!(
        "{}:{}",
        bin().parent().unwrap().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let o = std::process::Command::new("/bin/sh")
        .arg("-c")
        .arg(script)
        .current_dir(cwd)
        .env("PATH", path)
        .envs(env.iter().copied())
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{script}\n{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

fn docs(path: &str) -> Vec<serde_yaml::Value> {
    let text = std::fs::read_to_string(format!("{ROOT}/{path}")).unwrap();
    serde_yaml::Deserializer::from_str(&text)
        .map(|d| serde::Deserialize::deserialize(d).unwrap())
        .collect()
}

fn job<'a>(docs: &'a [serde_yaml::Value], name: &str) -> &'a serde_yaml::Value {
    docs.iter()
        .find(|d| d["kind"] == "Job" && d["metadata"]["name"] == name)
        .unwrap_or_else(|| panic!("no Job {name}"))
}

fn env_value(container: &serde_yaml::Value, name: &str) -> String {
    container["env"]
        .as_sequence()
        .unwrap()
        .iter()
        .find(|e| e["name"] == name)
        .and_then(|e| e["value"].as_str())
        .unwrap_or_else(|| panic!("no env {name}"))
        .to_string()
}

/// The container's shell text with the shared volume and the grid moved to `dir` and the
/// shard count to `shards`.
fn shell(container: &serde_yaml::Value, dir: &Path, grid: &Path, shards: &str) -> String {
    assert_eq!(container["command"][0], "/bin/sh");
    let text = container["args"][0].as_str().unwrap();
    text.replace("/shards", dir.to_str().unwrap())
        .replace("config/table_grid_large.yaml", grid.to_str().unwrap())
        .replace("-of-40.yaml", &format!("-of-{shards}.yaml"))
}

#[test]
fn kubernetes_jobs_build_and_merge_the_table_of_one_build() {
    let dir = tempfile::tempdir().unwrap();
    let grid = tiny_grid(dir.path());
    let want = whole_table(&grid, &dir.path().join("whole.yaml"));

    let build = docs("deploy/k8s/table-build-job.yaml");
    let b = job(&build, "wheel-reconfig-table-build");
    assert_eq!(b["spec"]["completionMode"], "Indexed");
    let c = &b["spec"]["template"]["spec"]["containers"][0];
    let n = env_value(c, "SHARDS");
    assert_eq!(b["spec"]["completions"].as_u64().unwrap().to_string(), n);
    assert!(build.iter().any(|d| d["kind"] == "PersistentVolumeClaim"
        && d["metadata"]["name"] == "wheel-reconfig-tables"));
    let merge = docs("deploy/k8s/table-merge-job.yaml");
    let m = job(&merge, "wheel-reconfig-table-merge");
    let init = &m["spec"]["template"]["spec"]["initContainers"][0];
    assert_eq!(env_value(init, "SHARDS"), n);
    let mc = &m["spec"]["template"]["spec"]["containers"][0];
    assert!(mc["args"][0]
        .as_str()
        .unwrap()
        .contains(&format!("-of-{n}.yaml")));

    // The pods' commands, 3 shards (index 0..2), then the wait and the merge.
    let shards = "3";
    let build_sh = shell(c, dir.path(), &grid, shards);
    for i in 0..3 {
        sh(
            &build_sh,
            Path::new(ROOT),
            &[("JOB_COMPLETION_INDEX", &i.to_string()), ("SHARDS", shards)],
        );
    }
    sh(
        &shell(init, dir.path(), &grid, shards),
        Path::new(ROOT),
        &[("SHARDS", shards)],
    );
    sh(&shell(mc, dir.path(), &grid, shards), Path::new(ROOT), &[]);
    let got = std::fs::read(dir.path().join("lookup_table_large.yaml")).unwrap();
    assert!(got == want, "the Jobs' table differs from one build");
}

#[test]
fn slurm_array_and_merge_build_the_table_of_one_build() {
    let dir = tempfile::tempdir().unwrap();
    let grid = tiny_grid(dir.path());
    let want = whole_table(&grid, &dir.path().join("whole.yaml"));
    let text = std::fs::read_to_string(format!("{ROOT}/deploy/slurm/table_build.sbatch")).unwrap();
    assert!(text.contains("#SBATCH --array=1-40"));
    let submit = std::fs::read_to_string(format!("{ROOT}/deploy/slurm/submit.sh")).unwrap();
    assert!(submit.contains("--dependency=\"afterok:"));
    let b = bin();
    let vars = [
        ("WHEEL_RECONFIG", b.to_str().unwrap()),
        ("GRID", grid.to_str().unwrap()),
    ];
    for k in ["1", "2"] {
        let mut env = vars.to_vec();
        env.extend([
            ("SLURM_ARRAY_TASK_ID", k),
            ("SLURM_ARRAY_TASK_COUNT", "2"),
            ("SLURM_CPUS_PER_TASK", "1"),
        ]);
        sh(
            &format!("bash {ROOT}/deploy/slurm/table_build.sbatch"),
            dir.path(),
            &env,
        );
    }
    let mut env = vars.to_vec();
    env.extend([("SHARDS", "2"), ("OUT", "merged.yaml")]);
    sh(
        &format!("bash {ROOT}/deploy/slurm/table_merge.sbatch"),
        dir.path(),
        &env,
    );
    let got = std::fs::read(dir.path().join("merged.yaml")).unwrap();
    assert!(got == want, "the Slurm jobs' table differs from one build");
}

#[test]
fn the_large_example_grid_has_the_stated_size() {
    let g = wheel_reconfig::table::Grid::from_file(Path::new(&format!(
        "{ROOT}/config/table_grid_large.yaml"
    )))
    .unwrap();
    assert_eq!(
        (
            g.soils.len(),
            g.slopes_deg.len(),
            g.obstacles_m.len(),
            g.candidates.count
        ),
        (10, 30, 10, 25)
    );
    // Soil files resolve from the repository root (cargo runs tests there).
    assert_eq!(wheel_reconfig::table::run_count(&g).unwrap(), 10 * 41 * 25);
}
