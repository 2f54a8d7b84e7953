//! Running a command in a test: assert it succeeded (its stderr in the failure) and parse
//! its standard output as JSON.
#![allow(dead_code)]

use assert_cmd::Command;
use serde::de::DeserializeOwned;
use std::ffi::OsStr;
use std::process::Output;

/// The JSON a finished command printed; `what` names the command when it failed.
pub fn json_stdout<T: DeserializeOwned>(out: &Output, what: &str) -> T {
    assert!(
        out.status.success(),
        "{what} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{what}: standard output is not JSON: {e}"))
}

/// `wheel-reconfig ARGS`, run in the project's directory, and the JSON it printed.
pub fn cli_json<I, S>(args: I) -> serde_json::Value
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    let args: Vec<S> = args.into_iter().collect();
    let what = format!(
        "wheel-reconfig {}",
        args.iter()
            .map(|a| a.as_ref().to_string_lossy().into_owned())
            .collect::<Vec<_>>()
            .join(" ")
    );
    let out = Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(&args)
        .output()
        .unwrap();
    json_stdout(&out, &what)
}

/// The third-party bags beside the checkout (`../shared/bags`), or `None` with a message
/// saying the test is skipped (a clone alone does not have them).
pub fn shared_bags() -> Option<std::path::PathBuf> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/bags");
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!(
            "skipped: {} is absent (the third-party bags are only beside the project checkout)",
            dir.display()
        );
        None
    }
}

/// The CDR payloads the Python `rosbags` encoder (tests/py/cdr_compare.py) writes for
/// `input`, a list of `{"type": ROS type, "value": message as JSON}`, in order.
pub fn rosbags_encode(input: &[serde_json::Value]) -> Vec<Vec<u8>> {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/py/cdr_compare.py");
    let mut child = Command::new("python3")
        .arg(script)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("python3 must be installed (tests/requirements.txt)");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(serde_json::to_string(input).unwrap().as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let list: Vec<serde_json::Value> = json_stdout(
        &out,
        "python rosbags encoder (pip install -r tests/requirements.txt)",
    );
    assert_eq!(list.len(), input.len(), "one payload per message");
    list.iter()
        .map(|v| unhex(v["hex"].as_str().expect("hex payload")))
        .collect()
}

/// Bytes of a hex string.
pub fn unhex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap())
        .collect()
}
