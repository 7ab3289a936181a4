//! End-to-end tests of `lunar-leap mptg show` and `lunar-leap rollout`: outputs, and one test
//! per bad-input case (non-zero exit, culprit named, no panic).

mod common;

use common::{assert_exit_naming as assert_fails_naming, repo, run};
use std::path::PathBuf;
use std::process::Output;

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lunar-leap-cli-jump-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn tmp_file(name: &str, text: &str) -> PathBuf {
    let p = tmp(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn default_points() -> String {
    std::fs::read_to_string(repo("assets/mptg/default.toml")).unwrap()
}

fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn nonempty(p: PathBuf) {
    let len = std::fs::metadata(&p)
        .unwrap_or_else(|e| panic!("{}: {e}", p.display()))
        .len();
    assert!(len > 1000, "{} is {len} bytes", p.display());
}

#[test]
fn mptg_show_writes_csv_and_plots() {
    let out = tmp("show");
    let o = run(&[
        "mptg",
        "show",
        repo("assets/mptg/default.toml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--samples",
        "500",
    ]);
    ok(&o);
    let csv = std::fs::read_to_string(out.join("mptg.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t,x,z,thigh,knee"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 500);
    // Starts on main point 1 at t = 0; IK round trip in the file's precision.
    let first = &rows[0];
    assert_eq!(first[0], 0.0);
    for r in &rows {
        let (th, kn) = (r[3], r[4]);
        let x = -0.2 * th.sin() - 0.2 * (th + kn).sin();
        let z = -0.2 * th.cos() - 0.2 * (th + kn).cos();
        assert!((x - r[1]).abs() < 1e-5 && (z - r[2]).abs() < 1e-5, "{r:?}");
    }
    nonempty(out.join("foot_path.png"));
    nonempty(out.join("joint_angles.png"));
}

#[test]
fn mptg_show_bad_toml_names_file_and_key() {
    let text = default_points().replacen("\nperiod = ", "\nperod = ", 1);
    let p = tmp_file("bad_key.toml", &text);
    let o = run(&[
        "mptg",
        "show",
        p.to_str().unwrap(),
        "--out",
        tmp("x").to_str().unwrap(),
    ]);
    assert_fails_naming(&o, 1, "bad_key.toml");
    assert_fails_naming(&o, 1, "perod");
    let p = tmp_file("not_toml.toml", "period = [\n");
    let o = run(&[
        "mptg",
        "show",
        p.to_str().unwrap(),
        "--out",
        tmp("x").to_str().unwrap(),
    ]);
    assert_fails_naming(&o, 1, "not_toml.toml");
}

#[test]
fn mptg_show_unreachable_point_is_named() {
    // Main point 3 (the bounce) 0.45 m below the thigh joint: beyond l_thigh + l_calf = 0.4 m.
    let mut text = String::new();
    let mut seen = 0;
    for line in default_points().lines() {
        if line.starts_with("z = ") {
            seen += 1;
            if seen == 3 {
                text.push_str("z = -0.45\n");
                continue;
            }
        }
        text.push_str(line);
        text.push('\n');
    }
    let p = tmp_file("unreachable.toml", &text);
    let o = run(&[
        "mptg",
        "show",
        p.to_str().unwrap(),
        "--out",
        tmp("x").to_str().unwrap(),
    ]);
    assert_fails_naming(&o, 1, "main point 3");
}

#[test]
fn mptg_show_missing_file_and_wrong_count() {
    let o = run(&[
        "mptg",
        "show",
        "/nonexistent/points.toml",
        "--out",
        "/tmp/x",
    ]);
    assert_fails_naming(&o, 1, "/nonexistent/points.toml");
    let cut = default_points();
    let cut = &cut[..cut.rfind("[[point]]").unwrap()];
    let p = tmp_file("five.toml", cut);
    let o = run(&[
        "mptg",
        "show",
        p.to_str().unwrap(),
        "--out",
        tmp("x").to_str().unwrap(),
    ]);
    assert_fails_naming(&o, 1, "5");
}

#[test]
fn rollout_plane_writes_trajectory_metrics_and_plots() {
    let out = tmp("roll_plane");
    let o = run(&[
        "rollout",
        "--task",
        "plane",
        "--policy",
        "mptg",
        "--jumps",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    ok(&o);
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(m["jumps"].as_array().unwrap().len(), 2, "{m}");
    assert_eq!(m["fell"], false);
    assert!(m["apex"]["mean"].as_f64().unwrap() > 0.5);
    assert!(m["checkpoints"].is_null());
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with("t,stage,x,y,z,"), "{header}");
    assert!(header.contains("tau_RL_knee") && header.ends_with(",reward"));
    let n_cols = header.split(',').count();
    let stages: std::collections::HashSet<&str> = csv
        .lines()
        .skip(1)
        .map(|l| {
            assert_eq!(l.split(',').count(), n_cols);
            l.split(',').nth(1).unwrap()
        })
        .collect();
    for s in ["takeoff", "flight", "landing", "recovery"] {
        assert!(stages.contains(s), "stage {s} never seen: {stages:?}");
    }
    nonempty(out.join("path_xz.png"));
    for leg in ["FR", "FL", "RR", "RL"] {
        nonempty(out.join(format!("torques_{leg}.png")));
    }
}

#[test]
fn rollout_platform_reports_checkpoints() {
    let out = tmp("roll_platform");
    let o = run(&[
        "rollout",
        "--task",
        "platform",
        "--jumps",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    ok(&o);
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    let c = &m["checkpoints"];
    assert!(c.is_object(), "{m}");
    assert!(c["landed_on_platform"].is_boolean());
}

#[test]
fn rollout_wrong_flags_are_usage_errors() {
    let o = run(&["rollout", "--task", "moon", "--out", "/tmp/x"]);
    assert_fails_naming(&o, 2, "moon");
    let o = run(&[
        "rollout", "--task", "plane", "--policy", "sac", "--out", "/tmp/x",
    ]);
    assert_fails_naming(&o, 2, "sac");
    let o = run(&[
        "rollout", "--task", "plane", "--jumps", "-3", "--out", "/tmp/x",
    ]);
    assert_fails_naming(&o, 2, "-3");
    let o = run(&[
        "rollout", "--task", "plane", "--jumpz", "3", "--out", "/tmp/x",
    ]);
    assert_fails_naming(&o, 2, "--jumpz");
    let o = run(&["rollout", "--task", "plane"]);
    assert_fails_naming(&o, 2, "--out");
}

#[test]
fn rollout_bad_settings_and_main_points_are_named() {
    let p = tmp_file("bad_settings.toml", "control_dt = 0.0015\n");
    let o = run(&[
        "rollout",
        "--task",
        "plane",
        "--settings",
        p.to_str().unwrap(),
        "--out",
        tmp("x").to_str().unwrap(),
    ]);
    assert_fails_naming(&o, 1, "control_dt");
    let text = default_points().replacen("t = 0.0\n", "t = -1.0\n", 1);
    let p = tmp_file("bad_time.toml", &text);
    let o = run(&[
        "rollout",
        "--task",
        "plane",
        "--main-points",
        p.to_str().unwrap(),
        "--out",
        tmp("x").to_str().unwrap(),
    ]);
    assert_fails_naming(&o, 1, "main point 1");
}

#[test]
fn rollout_trials_report_survival_clearance_return_and_terms() {
    let out = tmp("trials");
    let o = run(&[
        "rollout",
        "--task",
        "plane",
        "--policy",
        "mptg",
        "--jumps",
        "2",
        "--trials",
        "3",
        "--residual-noise",
        "0.003",
        "--friction",
        "0.9",
        "--kp-scale",
        "1.05",
        "--stiffness-scale",
        "1.5",
        "--seed",
        "11",
        "--out",
        out.to_str().unwrap(),
    ]);
    ok(&o);
    let text = String::from_utf8_lossy(&o.stdout);
    for stage in ["takeoff", "flight", "landing", "recovery"] {
        assert!(text.contains(&format!("reward/{stage}/")), "{text}");
    }
    assert!(text.contains("trials: "), "{text}");
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    let t = &m["trials"];
    assert_eq!(t["n"], 3);
    // the default (splayed) prior under these mild perturbations survives every trial, two jumps each
    // (measured: 3 of 3, 2 jumps, no fall, as the paper prior did; the bound was `survived <= 3`)
    assert_eq!(t["survived"], 3, "{t}");
    for p in t["per_trial"].as_array().unwrap() {
        assert_eq!(
            (p["fell"].as_bool(), p["jumps"].as_u64()),
            (Some(false), Some(2)),
            "{p}"
        );
    }
    assert!(
        t["apex"]["mean"].is_number() && t["distance"]["std"].is_number(),
        "{t}"
    );
    assert_eq!(t["per_trial"].as_array().unwrap().len(), 3);
    assert_eq!(t["per_trial"][2]["seed"], 13);
    assert_eq!(t["perturbation"]["friction"], 0.9);
    assert!(m["min_clearance_m"].as_f64().unwrap() < 1.0);
    assert!(m["return"].is_number());
    // A residual beyond the task's action bound would be clipped: refused, by name.
    let o = run(&[
        "rollout",
        "--task",
        "plane",
        "--residual-noise",
        "0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_fails_naming(&o, 1, "residual_noise");
    let o = run(&[
        "rollout",
        "--task",
        "plane",
        "--trials",
        "0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_fails_naming(&o, 1, "--trials");
}
