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

/// A child's stderr copied line by line into a log file by a thread of its own, which
/// signals each line: a test waits for a line without polling the file. The file is
/// complete once the child has closed its stderr (it has exited).
#[allow(dead_code)]
pub struct StderrLog {
    path: std::path::PathBuf,
    /// Everything read so far, whether the stream has ended, and the signal of each line.
    seen: std::sync::Arc<(std::sync::Mutex<(String, bool)>, std::sync::Condvar)>,
}

#[allow(dead_code)]
impl StderrLog {
    /// Takes `child`'s piped stderr (`Stdio::piped()`) and copies it into `path`.
    pub fn tee(child: &mut std::process::Child, path: &Path) -> StderrLog {
        use std::io::Write;
        let stderr = child
            .stderr
            .take()
            .expect("the child's stderr must be piped");
        let mut file = std::fs::File::create(path).unwrap();
        let seen = std::sync::Arc::new((
            std::sync::Mutex::new((String::new(), false)),
            std::sync::Condvar::new(),
        ));
        let shared = seen.clone();
        std::thread::spawn(move || {
            let mut reader = BufReader::new(stderr);
            let mut line = String::new();
            loop {
                line.clear();
                let n = reader.read_line(&mut line).unwrap_or(0);
                if n > 0 {
                    let _ = file.write_all(line.as_bytes());
                }
                let (lock, cv) = &*shared;
                let mut s = lock.lock().unwrap();
                s.0.push_str(&line);
                s.1 = n == 0;
                cv.notify_all();
                if n == 0 {
                    break;
                }
            }
        });
        StderrLog {
            path: path.to_path_buf(),
            seen,
        }
    }

    /// Waits until a line contains `needle`; panics with the log after `timeout` or when the
    /// stream ends without it.
    pub fn wait_for(&self, needle: &str, timeout: Duration) {
        self.wait_for_count(needle, 1, timeout)
    }

    /// Waits until `count` lines contain `needle`; panics as [`StderrLog::wait_for`].
    pub fn wait_for_count(&self, needle: &str, count: usize, timeout: Duration) {
        let end = Instant::now() + timeout;
        let (lock, cv) = &*self.seen;
        let mut s = lock.lock().unwrap();
        loop {
            if s.0.lines().filter(|l| l.contains(needle)).count() >= count {
                return;
            }
            let left = end.saturating_duration_since(Instant::now());
            if s.1 || left.is_zero() {
                panic!(
                    "not {count} lines with '{needle}' in {} within {timeout:?}{}:\n{}",
                    self.path.display(),
                    if s.1 { " (the stream ended)" } else { "" },
                    s.0
                );
            }
            s = cv.wait_timeout(s, left).unwrap().0;
        }
    }

    /// Waits until the child has closed its stderr (it has exited) and every line is in
    /// the file; false after `timeout`.
    pub fn wait_closed(&self, timeout: Duration) -> bool {
        let (lock, cv) = &*self.seen;
        let s = lock.lock().unwrap();
        let (s, _) = cv.wait_timeout_while(s, timeout, |s| !s.1).unwrap();
        s.1
    }
}
