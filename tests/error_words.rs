//! Error messages in plain words: no "= NaN" where the error is not about a number, short
//! echoes of huge numbers, the option named when its file fails, no bare OS error codes.

use std::path::Path;
use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const BIN: &str = env!("CARGO_BIN_EXE_wheel-reconfig");

fn err_of(args: &[&str]) -> String {
    let o = Command::new(BIN)
        .args(args)
        .current_dir(ROOT)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{args:?} must fail");
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn errors_not_about_numbers_do_not_say_nan() {
    for args in [
        &["simulate", "--terrain", "slope:89"][..],
        &["replay", "bags/sandy_loam_bump.mcap", "--prefix", "/a b"],
        &["replay", "bags/sandy_loam_bump.mcap", "--remap", "nonsense"],
        &[
            "table",
            "score",
            "--metrics",
            "tests/data/thesis_table_4_4.csv",
            "--weights",
            "slip",
        ],
    ] {
        let e = err_of(args);
        assert!(!e.contains("NaN"), "{args:?}: {e}");
    }
}

#[test]
fn huge_numbers_are_echoed_short() {
    let e = err_of(&["replay", "bags/sandy_loam_bump.mcap", "--start", "1e308"]);
    assert!(e.contains("1e308") && !e.contains("000000000000"), "{e}");
    let e = err_of(&["simulate", "--duration", "1e300"]);
    assert!(!e.contains("000000000000"), "{e}");
}

#[test]
fn a_footer_pointing_past_the_end_is_named_not_an_os_error() {
    let dir = tempfile::tempdir().unwrap();
    let mut b = std::fs::read(Path::new(ROOT).join("bags/sandy_loam_bump.mcap")).unwrap();
    // Footer: opcode, length, summary_start (u64), summary_offset_start, crc; then the magic.
    let footer = b.len() - 8 - 29;
    b[footer + 9..footer + 17].copy_from_slice(&(u64::MAX - 7).to_le_bytes());
    let p = dir.path().join("footer.mcap");
    std::fs::write(&p, &b).unwrap();
    let e = err_of(&["bag", "info", p.to_str().unwrap()]);
    assert!(
        e.contains("footer.mcap") && !e.contains("os error 22"),
        "{e}"
    );
}

#[test]
fn a_device_as_a_bag_and_a_full_disk_are_named() {
    let e = err_of(&["replay", "/dev/null"]);
    assert!(
        e.contains("/dev/null") && e.contains("not a bag") && !e.contains("Not a directory"),
        "{e}"
    );
    if Path::new("/dev/full").exists() {
        let e = err_of(&["simulate", "--duration", "0.1", "--csv", "/dev/full"]);
        assert!(e.contains("--csv") && e.contains("/dev/full"), "{e}");
    }
}

#[test]
fn a_duplicated_key_is_reported_at_its_second_line() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("dup.yaml");
    std::fs::write(
        &f,
        "/**:\n  ros__parameters:\n    dwell_time_s: 1.0\n    hysteresis: 0.1\n    dwell_time_s: 2.0\n",
    )
    .unwrap();
    let e = err_of(&["node", "--params-file", f.to_str().unwrap(), "--check"]);
    assert!(
        e.contains("dup.yaml:5") && e.contains("dwell_time_s") && e.contains("first at line 3"),
        "{e}"
    );
    let rover = dir.path().join("rover.yaml");
    let text = std::fs::read_to_string(Path::new(ROOT).join("config/rover.yaml")).unwrap();
    let n = text.lines().count();
    std::fs::write(&rover, format!("{text}gravity_mps2: 9.81\n")).unwrap();
    let e = err_of(&[
        "simulate",
        "--rover",
        rover.to_str().unwrap(),
        "--duration",
        "1",
    ]);
    assert!(
        e.contains(&format!("rover.yaml:{}", n + 1)) && e.contains("gravity_mps2"),
        "{e}"
    );
}
