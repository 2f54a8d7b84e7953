//! Running a Python peer (tests/py/*.py): its stdout lines go to `on_line` until the first
//! JSON object, which is its result; the peer is killed when it is done or the time is up.

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use serde_json::Value;

/// Runs `tests/py/<script>` with `args` and `env`; returns its JSON result line.
pub fn run_python_peer(
    script: &str,
    args: &[&str],
    env: &[(&str, &str)],
    timeout: Duration,
    mut on_line: impl FnMut(&str),
) -> Value {
    let mut child = Command::new("python3")
        .arg(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("tests/py")
                .join(script),
        )
        .args(args)
        .envs(env.iter().copied())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .unwrap();
    let stdout = child.stdout.take().unwrap();
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines() {
            if tx.send(line.unwrap_or_default()).is_err() {
                break;
            }
        }
    });
    let end = Instant::now() + timeout;
    let mut result = None;
    while Instant::now() < end {
        match rx.recv_timeout(Duration::from_millis(200)) {
            Ok(line) if line.starts_with('{') => {
                result = Some(serde_json::from_str(&line).unwrap());
                break;
            }
            Ok(line) => on_line(&line),
            Err(mpsc::RecvTimeoutError::Timeout) => {}
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
        }
    }
    let _ = child.kill();
    let _ = child.wait();
    result.unwrap_or_else(|| panic!("{script} {args:?} gave no result within {timeout:?}"))
}

/// Fails with the install hint when the `cyclonedds` Python package is missing.
pub fn require_cyclonedds() {
    let out = Command::new("python3")
        .args(["-c", "import cyclonedds"])
        .output()
        .expect("python3 must be installed");
    assert!(
        out.status.success(),
        "the cyclonedds Python package is required (pip install -r tests/requirements.txt): {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Waits for `child` to exit, for at most `timeout`: woken by the exit itself (SIGCHLD,
/// through `wait-timeout`), not by polling. `None` when it is still running.
pub fn wait_exit(
    child: &mut std::process::Child,
    timeout: Duration,
) -> Option<std::process::ExitStatus> {
    use wait_timeout::ChildExt;
    child.wait_timeout(timeout).ok().flatten()
}

/// A child process (and its log file) killed on drop: the tests never leave one behind.
pub struct Proc(pub std::process::Child, pub std::path::PathBuf);

impl Drop for Proc {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}
