//! The ROS 2 packaging, checked without colcon or ROS: both `package.xml` files against the
//! format-3 rules, the launch files parsed (Python by `ast`, XML by ElementTree), the files
//! they name present, colcon's discovery rule over a workspace, and the command line
//! launch_ros builds from the launch file accepted by the node.

use std::path::Path;
use std::process::Command;

use serde_json::Value;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn report() -> Value {
    let out = Command::new("python3")
        .arg(Path::new(ROOT).join("tests/py/ros_package_check.py"))
        .output()
        .expect("python3 must be installed");
    assert!(
        out.status.success(),
        "ros_package_check.py failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// `$(find-pkg-share wheel_reconfig)/x` or `os.path.join(share, …)` → the repo file `x`.
fn exists_in_share(rel: &str) {
    assert!(
        Path::new(ROOT).join(rel).is_file(),
        "launch file names missing {rel}"
    );
}

#[test]
fn packages_follow_format_3_and_colcon_finds_both() {
    let r = report();
    let node = &r["packages"]["package.xml"];
    let msgs = &r["packages"]["msg/package.xml"];
    assert_eq!(node["errors"], serde_json::json!([]), "{node}");
    assert_eq!(msgs["errors"], serde_json::json!([]), "{msgs}");
    assert_eq!(node["name"], "wheel_reconfig");
    assert_eq!(node["build_type"], "ament_cargo");
    assert!(node["deps"]["exec_depend"]
        .as_array()
        .unwrap()
        .contains(&"wheel_reconfig_msgs".into()));
    assert_eq!(msgs["name"], "wheel_reconfig_msgs");
    assert_eq!(msgs["build_type"], "ament_cmake");
    // colcon-ros-cargo installs the launch files and configuration with the package.
    let share = r["install_to_share"].as_array().unwrap();
    assert!(share.contains(&"launch".into()) && share.contains(&"config".into()));
    // colcon does not descend into a package: msg/ is found only when linked beside it.
    assert_eq!(
        r["crawl_plain"],
        serde_json::json!({"wheel_reconfig": "wheel_reconfig"})
    );
    assert_eq!(
        r["crawl_linked"],
        serde_json::json!({"wheel_reconfig": "wheel_reconfig",
                           "wheel_reconfig_msgs": "wheel_reconfig_msgs"})
    );
}

#[test]
fn launch_files_start_our_executable_with_our_files() {
    let r = report();
    let py = r["launch_py"].as_object().unwrap();
    let xml = r["launch_xml"].as_object().unwrap();
    for f in ["node.launch.py", "hil.launch.py"] {
        let l = &py[f];
        assert_eq!(
            l["functions"],
            serde_json::json!(["generate_launch_description"]),
            "{f}"
        );
        let nodes = l["nodes"].as_array().unwrap();
        let modes: Vec<&str> = nodes
            .iter()
            .map(|n| {
                assert_eq!(n["package"], "wheel_reconfig", "{f}");
                assert_eq!(
                    n["executable"],
                    env!("CARGO_PKG_NAME"),
                    "{f}: the Cargo binary"
                );
                n["arguments"][0].as_str().unwrap()
            })
            .collect();
        let want: &[&str] = if f.starts_with("hil") {
            &["node", "plant"]
        } else {
            &["node"]
        };
        assert_eq!(modes, want, "{f}");
        let the_node = &nodes[0];
        assert_eq!(the_node["parameters"][0]["args"][0], "params_file", "{f}");
        for a in l["arguments"].as_array().unwrap() {
            if let Some(parts) = a["default_value"]["args"].as_array() {
                let rel: Vec<&str> = parts.iter().skip(1).map(|p| p.as_str().unwrap()).collect();
                exists_in_share(&rel.join("/"));
            }
        }
    }
    for f in ["node.launch.xml", "hil.launch.xml"] {
        let l = &xml[f];
        assert_eq!(l["root"], "launch", "{f}");
        let nodes = l["nodes"].as_array().unwrap();
        for n in nodes {
            assert_eq!(n["pkg"], "wheel_reconfig", "{f}");
            assert_eq!(n["exec"], env!("CARGO_PKG_NAME"), "{f}");
        }
        let modes: Vec<&str> = nodes
            .iter()
            .map(|n| n["args"].as_str().unwrap().split(' ').next().unwrap())
            .collect();
        let want: &[&str] = if f.starts_with("hil") {
            &["node", "plant"]
        } else {
            &["node"]
        };
        assert_eq!(modes, want, "{f}");
        assert_eq!(
            nodes[0]["params"],
            serde_json::json!(["$(var params_file)"]),
            "{f}"
        );
        for (_, default) in l["args"].as_object().unwrap() {
            if let Some(rel) = default
                .as_str()
                .and_then(|d| d.strip_prefix("$(find-pkg-share wheel_reconfig)/"))
            {
                exists_in_share(rel);
            }
        }
    }
}

#[test]
fn the_command_line_launch_ros_builds_is_accepted() {
    // launch_ros: executable, arguments, then --ros-args with name, namespace, params file.
    let out = assert_cmd::Command::cargo_bin("wheel-reconfig")
        .unwrap()
        .env_remove("ROS_DOMAIN_ID")
        .args([
            "node",
            "--check",
            "--json",
            "--ros-args",
            "-r",
            "__node:=wheel_reconfig",
        ])
        .args(["-r", "__ns:=/rover", "--params-file"])
        .arg(Path::new(ROOT).join("config/node.yaml"))
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v["namespace"], "/rover");
    assert_eq!(v["topics"]["wheel_reconfig"], "/rover/wheel_reconfig");
    assert_eq!(
        v["warnings"],
        serde_json::json!([]),
        "the shipped file applies in a namespace"
    );
}
