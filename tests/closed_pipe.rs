//! A closed pipe (`… | head -1`) ends a command quietly, as `ls | head` does (killed by
//! SIGPIPE, which a shell reports as 141), never with a panic (exit 101).

use std::os::unix::process::ExitStatusExt;
use std::process::{Command, Stdio};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const BIN: &str = env!("CARGO_BIN_EXE_wheel-reconfig");

/// Runs the command with stdout a pipe whose reading end is already closed (`| head -0`,
/// deterministic: the first write meets EPIPE).
fn head_1(args: &[&str]) {
    use std::os::fd::{FromRawFd, OwnedFd};
    let mut fds = [0; 2];
    // SAFETY: pipe(2) fills two new descriptors; each is owned exactly once below.
    let (read_end, write_end) = unsafe {
        assert_eq!(libc::pipe(fds.as_mut_ptr()), 0);
        (OwnedFd::from_raw_fd(fds[0]), OwnedFd::from_raw_fd(fds[1]))
    };
    drop(read_end);
    let out = Command::new(BIN)
        .args(args)
        .current_dir(ROOT)
        .stdout(Stdio::from(write_end))
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    assert!(
        out.status.success() || out.status.signal() == Some(libc::SIGPIPE),
        "{args:?}: {:?} {err}",
        out.status
    );
}

#[test]
fn table_show_bag_info_wheel_sweep_and_optimize_end_quietly() {
    head_1(&["table", "show"]);
    head_1(&["bag", "info", "bags/mixed_traverse.mcap"]);
    head_1(&["wheel", "--sweep", "-1:1:0.001"]);
    head_1(&["soils"]);
}

#[test]
fn optimize_ends_quietly() {
    head_1(&["optimize", "--scenario", "urc"]);
}

#[test]
fn record_duration_and_sweep_count_are_errors_not_panics() {
    let run = |args: &[&str]| {
        let o = Command::new(BIN)
            .args(args)
            .current_dir(ROOT)
            .env("ROS_DOMAIN_ID", "237")
            .output()
            .unwrap();
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        )
    };
    let (code, err) = run(&["record", "--out", "/tmp/never.mcap", "--duration", "1e20"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("--duration") && !err.contains("panicked"),
        "{err}"
    );
    let (code, err) = run(&["wheel", "--sweep", "-1:1:1e-20"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("--sweep") && err.contains("at most 10000"),
        "{err}"
    );
}
