//! The pictures a replay leaves: `/replay/markers` and `/tf` in the output bag, decoded by
//! mcap-ros2-support (Python) with the wheel cylinders at the same-time plant radius and
//! width, the Foxglove layout's paths all on topics and fields the bag has, and `--html`
//! pages that name no outside address and carry the reconfigurations and the baseline diff.

use std::path::Path;
use std::process::Command;

use serde_json::Value;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const BIN: &str = env!("CARGO_BIN_EXE_wheel-reconfig");

fn run(args: &[&str]) -> Vec<u8> {
    let out = Command::new(BIN)
        .current_dir(ROOT)
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// No URL anywhere, no scripts, nothing loaded from elsewhere.
fn assert_self_contained(page: &str) {
    for bad in [
        "http://", "https://", "<script", "<link", "src=", "url(", "@import",
    ] {
        assert!(!page.contains(bad), "page contains {bad}");
    }
    assert!(page.starts_with("<!DOCTYPE html>"));
    assert!(page.trim_end().ends_with("</html>"));
}

#[test]
fn output_bag_draws_the_rover_and_html_shows_the_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.mcap");
    let page = dir.path().join("run.html");
    let json = run(&[
        "replay",
        "bags/sandy_loam_bump.mcap",
        "--json",
        "--out",
        out.to_str().unwrap(),
        "--html",
        page.to_str().unwrap(),
        "--baseline",
        "baseline/sandy_loam_bump.json",
    ]);
    let report: Value = serde_json::from_slice(&json).unwrap();

    let check = Command::new("python3")
        .arg(Path::new(ROOT).join("tests/py/viz_check.py"))
        .arg(&out)
        .arg(Path::new(ROOT).join("docs/foxglove_layout.json"))
        .output()
        .unwrap();
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
    let v: Value = serde_json::from_slice(&check.stdout).unwrap();
    assert_eq!(
        v["types"]["/replay/markers"],
        "visualization_msgs/msg/MarkerArray"
    );
    assert_eq!(v["types"]["/tf"], "tf2_msgs/msg/TFMessage");
    let markers = v["markers"].as_array().unwrap();
    assert!(markers.len() > 100, "{} marker arrays", markers.len());
    let mut idle_checked = 0;
    for m in markers {
        assert_eq!(m["types"], serde_json::json!([3]));
        assert_eq!(
            m["namespaces"],
            serde_json::json!(["bogie", "ground", "rocker", "wheels"])
        );
        let r = m["plant_radius"].as_f64().unwrap();
        let w = m["plant_width"].as_f64().unwrap();
        // (JSON numbers: equal to the last bits but for decimal parsing.)
        for d in m["diameters"].as_array().unwrap() {
            assert!((d[0].as_f64().unwrap() - 2.0 * r).abs() < 1e-12);
            assert!((d[1].as_f64().unwrap() - 2.0 * r).abs() < 1e-12);
        }
        for x in m["widths"].as_array().unwrap() {
            assert!((x.as_f64().unwrap() - w).abs() < 1e-12);
        }
        // The simulated wheel_state published at the same time says the same radius.
        if m["wheel_state_t"] == m["t"] {
            for ws in m["wheel_state_radius"].as_array().unwrap() {
                assert!((2.0 * ws.as_f64().unwrap() - 2.0 * r).abs() < 1e-12);
            }
            idle_checked += 1;
        }
    }
    assert!(idle_checked > 10, "{idle_checked} same-time wheel states");
    for t in v["tf"].as_array().unwrap() {
        let cg = t["cg"].as_array().unwrap();
        let close =
            |a: &Value, b: &Value| (a.as_f64().unwrap() - b.as_f64().unwrap()).abs() < 1e-12;
        assert!(
            close(&t["base"][0], &cg[0]) && close(&t["base"][2], &cg[1]),
            "{t}"
        );
        assert_eq!(t["frames"].as_array().unwrap().len(), 7);
    }
    // Every plotted path of the layout is on a topic of this bag and resolves.
    for p in v["layout"].as_array().unwrap() {
        assert_eq!(p["resolves"], true, "{p}");
    }
    for (t, present) in v["layout_3d_topics"].as_object().unwrap() {
        assert_eq!(present, &Value::Bool(true), "{t}");
    }

    let html = std::fs::read_to_string(&page).unwrap();
    assert_self_contained(&html);
    let recs = report["reconfigurations"].as_array().unwrap();
    assert!(!recs.is_empty());
    for r in recs {
        let row = format!(
            "<td class=\"num\">{:.3}</td>",
            r["time_s"].as_f64().unwrap()
        );
        assert!(html.contains(&row), "no row for {r}");
        assert!(html.contains(&format!("{:.4}", r["to_radius_m"].as_f64().unwrap())));
        assert!(html.contains(r["reason"].as_str().unwrap()));
    }
    assert_eq!(html.matches("<svg").count(), 4);
    assert!(html.contains("Against the baseline"));
    assert!(html.contains("within the baseline"));
    assert!(html.contains("<td>energy_j</td>") || html.contains("<td>energy</td>"));
}

#[test]
fn a_folder_gives_one_index_page_with_a_section_per_bag() {
    let dir = tempfile::tempdir().unwrap();
    let bags = dir.path().join("bags");
    std::fs::create_dir(&bags).unwrap();
    // A folder of bags: one rosbag2 folder and one loose file.
    std::fs::create_dir(bags.join("sandy")).unwrap();
    let src = Path::new(ROOT).join("bags");
    std::fs::copy(
        src.join("sandy_loam_bump.mcap"),
        bags.join("sandy/sandy_0.mcap"),
    )
    .unwrap();
    std::fs::copy(
        src.join("dry_sand_slope.mcap"),
        bags.join("dry_sand_slope.mcap"),
    )
    .unwrap();
    let page = dir.path().join("index.html");
    run(&[
        "replay",
        bags.to_str().unwrap(),
        "--json",
        "--jobs",
        "2",
        "--html",
        page.to_str().unwrap(),
    ]);
    let html = std::fs::read_to_string(&page).unwrap();
    assert_self_contained(&html);
    for i in 0..2 {
        assert!(html.contains(&format!("href=\"#run-{i}\"")));
        assert!(html.contains(&format!("<section id=\"run-{i}\">")));
    }
    assert!(!html.contains("run-2"));
    assert_eq!(html.matches("<svg").count(), 8);
    assert!(html.contains("/sandy</a>") && html.contains("/dry_sand_slope.mcap</a>"));
}
