//! Outputs never destroy inputs, never replace a device or FIFO, and an interrupted command
//! leaves no temporary file behind (exit 130 on SIGINT, 143 on SIGTERM).

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const BIN: &str = env!("CARGO_BIN_EXE_wheel-reconfig");

fn run(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(BIN)
        .current_dir(ROOT)
        .args(args)
        .output()
        .unwrap()
}

fn copy_bag(dir: &Path) -> PathBuf {
    let p = dir.join("in.mcap");
    std::fs::copy(Path::new(ROOT).join("bags/sandy_loam_bump.mcap"), &p).unwrap();
    p
}

fn refused(o: &Output, names: &[&str]) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "must fail: {err}");
    for n in names {
        assert!(err.contains(n), "error names {n}: {err}");
    }
}

#[test]
fn an_output_that_is_an_input_or_another_output_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let bag = copy_bag(dir.path());
    let before = std::fs::read(&bag).unwrap();
    let b = bag.as_os_str();
    refused(
        &run(&["replay".as_ref(), b, "--out".as_ref(), b]),
        &["--out", "input"],
    );
    refused(
        &run(&["replay".as_ref(), b, "--report".as_ref(), b]),
        &["--report", "input"],
    );
    // Through another spelling of the same file and through a hard link.
    let other = dir.path().join(".").join("in.mcap");
    refused(
        &run(&["replay".as_ref(), b, "--out".as_ref(), other.as_os_str()]),
        &["--out"],
    );
    let link = dir.path().join("link.mcap");
    std::fs::hard_link(&bag, &link).unwrap();
    refused(
        &run(&["replay".as_ref(), b, "--out".as_ref(), link.as_os_str()]),
        &["--out"],
    );
    assert_eq!(
        std::fs::read(&bag).unwrap(),
        before,
        "the input is untouched"
    );
    let p = dir.path().join("p");
    refused(
        &run(&[
            "replay".as_ref(),
            b,
            "--out".as_ref(),
            p.as_os_str(),
            "--report".as_ref(),
            p.as_os_str(),
        ]),
        &["--out", "--report", "same file"],
    );
    // A bag folder as its own output.
    let folder = Path::new(ROOT).join("bags/soil_and_slope");
    let f = folder.as_os_str();
    refused(
        &run(&["replay".as_ref(), f, "--out".as_ref(), f]),
        &["--out"],
    );
    // table build over its own grid (refused before any simulation).
    let grid = dir.path().join("grid.yaml");
    std::fs::copy(Path::new(ROOT).join("config/table_grid.yaml"), &grid).unwrap();
    let g = grid.as_os_str();
    refused(
        &run(&[
            "table".as_ref(),
            "build".as_ref(),
            "--grid".as_ref(),
            g,
            "--out".as_ref(),
            g,
        ]),
        &["--out", "--grid"],
    );
    assert!(std::fs::read_to_string(&grid)
        .unwrap()
        .contains("slopes_deg"));
}

fn mkfifo(p: &Path) {
    let s = Command::new("mkfifo").arg(p).status().unwrap();
    assert!(s.success());
}

#[test]
fn a_fifo_output_is_written_through_not_replaced() {
    use std::os::unix::fs::FileTypeExt;
    let dir = tempfile::tempdir().unwrap();
    let bag = copy_bag(dir.path());
    let fifo = dir.path().join("out.fifo");
    mkfifo(&fifo);
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read(fifo).unwrap())
    };
    let o = run(&[
        "replay".as_ref(),
        bag.as_os_str(),
        "--json".as_ref(),
        "--out".as_ref(),
        fifo.as_os_str(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // Checked before joining: a replaced FIFO would leave the reader waiting.
    assert!(
        std::fs::metadata(&fifo).unwrap().file_type().is_fifo(),
        "still a FIFO"
    );
    let bytes = reader.join().unwrap();
    assert!(bytes.starts_with(b"\x89MCAP0\r\n") && bytes.ends_with(b"\x89MCAP0\r\n"));
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert_eq!(left.len(), 2, "no temporary file left: {left:?}");
}

fn interrupted(signal: &str, code: i32) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.mcap");
    let report = dir.path().join("report.json");
    let mut child = Command::new(BIN)
        .current_dir(ROOT)
        .args(["replay", "bags/mixed_traverse.mcap", "--json", "--out"])
        .arg(&out)
        .arg("--report")
        .arg(&report)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Signal once the temporary output exists (the replay is then under way).
    let part = loop {
        let found = std::fs::read_dir(dir.path())
            .unwrap()
            .flatten()
            .find(|e| e.file_name().to_string_lossy().ends_with(".part"));
        if let Some(e) = found {
            break e.path();
        }
        assert!(
            child.try_wait().unwrap().is_none(),
            "replay ended before its output appeared"
        );
        std::thread::yield_now();
    };
    let s = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(s.success());
    let o = child.wait_with_output().unwrap();
    assert_eq!(
        o.status.code(),
        Some(code),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!part.exists(), "{} left behind", part.display());
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert!(left.is_empty(), "nothing left behind: {left:?}");
}

#[test]
fn sigint_removes_temporary_files_and_exits_130() {
    interrupted("-INT", 130);
}

#[test]
fn sigterm_removes_temporary_files_and_exits_143() {
    interrupted("-TERM", 143);
}
