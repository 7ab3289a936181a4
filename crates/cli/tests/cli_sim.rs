//! End-to-end tests of `lunar-leap sim drop|stand`: the CSV has the reference columns, the
//! drop matches our PyBullet fixture through `--compare` (2 mm RMS / 5 mm max, as in the
//! lunar-sim tests), standing does not drift, and every bad flag fails naming itself without
//! writing anything.

mod common;

use common::{repo, run};
use std::path::{Path, PathBuf};
use std::process::Output;

fn tmp_dir(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("lunar-leap-cli-sim-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

/// Exit code 1 (not a panic's 101), stderr names `culprit`, and `never` was not created.
fn assert_fails_naming(out: &Output, culprit: &str, never: &Path) {
    common::assert_fails_naming(out, culprit);
    assert!(!never.exists(), "{} must not be written", never.display());
}

#[test]
fn drop_matches_pybullet_fixture_via_compare() {
    let dir = tmp_dir("drop");
    let csv = dir.join("traj.csv");
    let fixture = repo("tests/fixtures/drop_pb_h0.5_mu0.5.csv");
    let out = run(&[
        "sim",
        "drop",
        "--out",
        csv.to_str().unwrap(),
        "--compare",
        fixture.to_str().unwrap(),
    ]);
    let s = json(&out);
    let rms = s["compare"][0]["z_rms_mm"].as_f64().unwrap();
    let max = s["compare"][0]["z_max_mm"].as_f64().unwrap();
    assert_eq!(s["compare"][0]["samples"].as_u64(), Some(301));
    assert!(rms <= 2.0 && max <= 5.0, "rms {rms} mm, max {max} mm");
    let td = s["touchdown_s"].as_f64().unwrap();
    assert!((td - 0.5323).abs() <= 2e-3, "touchdown {td}");
    // same header as the reference CSVs
    let ours = std::fs::read_to_string(&csv).unwrap();
    let reference = std::fs::read_to_string(&fixture).unwrap();
    assert_eq!(ours.lines().next(), reference.lines().next());
    assert_eq!(ours.lines().count(), reference.lines().count());
    assert!(dir.join("traj.png").metadata().unwrap().len() > 1000);
}

#[test]
fn stand_short_run_does_not_drift() {
    let dir = tmp_dir("stand");
    let out = run(&[
        "sim",
        "stand",
        "--duration",
        "8",
        "--settle",
        "3",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let s = json(&out);
    let drift = s["drift_after_settle_mm"].as_f64().unwrap();
    assert!(drift <= 1.0, "drift {drift} mm");
    assert_eq!(s["min_feet_in_contact"].as_u64(), Some(4));
    let (f, w) = (
        s["mean_normal_force"].as_f64().unwrap(),
        s["weight"].as_f64().unwrap(),
    );
    assert!((f - w).abs() / w < 1e-3, "normal force {f} vs weight {w}");
    assert!(dir.join("stand.csv").exists() && dir.join("stand.png").exists());
}

#[test]
fn bad_flags_fail_naming_the_flag() {
    let dir = tmp_dir("bad");
    let csv = dir.join("traj.csv");
    let c = csv.to_str().unwrap();
    assert_fails_naming(
        &run(&["sim", "drop", "--height", "-1", "--out", c]),
        "--height",
        &csv,
    );
    assert_fails_naming(
        &run(&["sim", "drop", "--duration", "nan", "--out", c]),
        "--duration",
        &csv,
    );
    assert_fails_naming(&run(&["sim", "drop", "--dt", "0", "--out", c]), "dt", &csv);
    assert_fails_naming(
        &run(&["sim", "drop", "--friction", "-0.5", "--out", c]),
        "friction",
        &csv,
    );
    assert_fails_naming(
        &run(&[
            "sim",
            "drop",
            "--compare",
            "/nonexistent/ref.csv",
            "--out",
            c,
        ]),
        "/nonexistent/ref.csv",
        &csv,
    );
    let bad_ref =
        std::env::temp_dir().join(format!("lunar-leap-badref-{}.csv", std::process::id()));
    std::fs::write(&bad_ref, "t,x,y\n0,0,0\n0.01,0,0\n").unwrap();
    assert_fails_naming(
        &run(&[
            "sim",
            "drop",
            "--compare",
            bad_ref.to_str().unwrap(),
            "--out",
            c,
        ]),
        "no column `z`",
        &csv,
    );
    std::fs::write(&bad_ref, "t,z\n0,0.5\n0.01,oops\n").unwrap();
    assert_fails_naming(
        &run(&[
            "sim",
            "drop",
            "--compare",
            bad_ref.to_str().unwrap(),
            "--out",
            c,
        ]),
        "line 3",
        &csv,
    );
    let bad_settings =
        std::env::temp_dir().join(format!("lunar-leap-bad-{}.toml", std::process::id()));
    std::fs::write(&bad_settings, "dt = 0.001\n[contact]\nstiffnes = 1e5\n").unwrap();
    assert_fails_naming(
        &run(&[
            "sim",
            "drop",
            "--settings",
            bad_settings.to_str().unwrap(),
            "--out",
            c,
        ]),
        "stiffnes",
        &csv,
    );
    let stand_dir = dir.join("stand");
    assert_fails_naming(
        &run(&[
            "sim",
            "stand",
            "--settle",
            "70",
            "--out",
            stand_dir.to_str().unwrap(),
        ]),
        "--settle",
        &stand_dir,
    );
    let out = run(&["sim", "drop", "--no-such-flag"]);
    assert_eq!(out.status.code(), Some(2), "clap usage error");
    assert!(String::from_utf8_lossy(&out.stderr).contains("--no-such-flag"));
}
