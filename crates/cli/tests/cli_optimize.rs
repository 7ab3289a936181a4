//! End-to-end tests of `lunar-leap optimize`: a tiny run (two SCP iterations, two evaluation
//! cycles) writes loadable main points, the iteration log, the metrics and the plots, and never
//! ends with a higher merit than it started; bad input fails with exit 1 naming the culprit.

mod common;

use common::{assert_fails_naming, repo, run};
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lunar-leap-opt-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn tiny_run_writes_every_output() {
    let out = tmp("tiny");
    let mp = repo("assets/mptg/paper.toml");
    let r = run(&[
        "optimize",
        "--main-points",
        mp.to_str().unwrap(),
        "--task",
        "plane",
        "--out",
        out.to_str().unwrap(),
        "--iterations",
        "2",
        "--eval-cycles",
        "2",
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let refined = lunar_mptg::MainPoints::from_toml_file(out.join("main_points.toml")).unwrap();
    lunar_mptg::Mptg::new(refined, lunar_mptg::LegGeometry::a1()).unwrap();
    let csv = std::fs::read_to_string(out.join("iterations.csv")).unwrap();
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    for col in [
        "objective",
        "grad_norm",
        "step",
        "trust_radius",
        "violation",
        "status",
    ] {
        assert!(
            header.split(',').any(|h| h == col),
            "missing column {col}: {header}"
        );
    }
    let rows: Vec<&str> = lines.collect();
    assert!((1..=2).contains(&rows.len()), "{csv}");
    assert!(rows[0].contains("Solved"), "{csv}");
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    // the SCP accepts a step only if the exact-penalty merit J + μ·max(0, g_τ − r̄) falls; J
    // alone may rise when the start violates the torque constraint (the paper prior does:
    // soft maximum 1.65 > 1)
    let scp = &m["config"]["scp"];
    let (mu, rbar) = (
        scp["constraint_penalty"].as_f64().unwrap(),
        scp["torque_ratio_limit"].as_f64().unwrap(),
    );
    let merit = |side: &str| {
        let t = &m["objective"][side];
        t["objective"].as_f64().unwrap()
            + mu * (t["torque_ratio_soft_max"].as_f64().unwrap() - rbar).max(0.0)
    };
    let (before, after) = (merit("before"), merit("after"));
    assert!(after <= before, "the merit went up: {before} → {after}");
    for side in ["before", "after"] {
        assert!(m["jump_metrics"][side]["apex"]["mean"].is_number());
        assert!(m["jump_metrics"][side]["fell"].is_boolean());
    }
    for png in ["objective.png", "trunk_height.png", "foot_trajectory.png"] {
        assert!(
            std::fs::metadata(out.join(png)).unwrap().len() > 1000,
            "{png}"
        );
    }
}

#[test]
fn missing_main_points_file_is_named() {
    let out = tmp("missing");
    let r = run(&[
        "optimize",
        "--main-points",
        "no/such/points.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_fails_naming(&r, "no/such/points.toml");
}

/// `--task platform`: the rollout has the platform's box, the metrics score Table 3's
/// checkpoints; one SCP iteration on one cycle from the platform prior, two evaluation jumps.
/// The platform prior's first jump lands on the 1 m box (Table 3's first checkpoint).
#[test]
fn platform_task_runs_on_the_platform() {
    let out = tmp("platform");
    let mp = repo("assets/mptg/platform.toml");
    let r = run(&[
        "optimize",
        "--main-points",
        mp.to_str().unwrap(),
        "--task",
        "platform",
        "--out",
        out.to_str().unwrap(),
        "--iterations",
        "1",
        "--cycles",
        "1",
        "--eval-cycles",
        "2",
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(m["task"], "platform");
    let before = &m["jump_metrics"]["before"];
    let jumps = before["jumps"].as_array().expect("jumps");
    assert!(!jumps.is_empty(), "{before}");
    let landed = jumps[0]["ground_landed"].as_f64().unwrap();
    assert!(
        (landed - 1.0).abs() < 0.05,
        "first jump landed on {landed} m: {before}"
    );
    assert_eq!(
        before["checkpoints"]["landed_on_platform"], true,
        "{before}"
    );
}

#[test]
fn unknown_task_is_named() {
    let out = tmp("task");
    let r = run(&["optimize", "--task", "moon", "--out", out.to_str().unwrap()]);
    assert_fails_naming(&r, "--task `moon`");
}

#[test]
fn infeasible_min_gap_fails_before_any_solve() {
    let out = tmp("gap");
    let cfg = out.join("opt.toml");
    std::fs::write(&cfg, "[scp]\nmin_gap = 0.6\n").unwrap();
    let mp = repo("assets/mptg/paper.toml");
    let r = run(&[
        "optimize",
        "--main-points",
        mp.to_str().unwrap(),
        "--out",
        out.join("run").to_str().unwrap(),
        "--config",
        cfg.to_str().unwrap(),
    ]);
    assert_fails_naming(&r, "exceeds the period");
    assert!(
        !out.join("run").exists(),
        "nothing may be written before the check"
    );
}

#[test]
fn bad_params_and_unknown_config_keys_are_named() {
    let out = tmp("bad");
    let mp = repo("assets/mptg/paper.toml");
    let r = run(&[
        "optimize",
        "--main-points",
        mp.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--params",
        "everything",
    ]);
    assert_fails_naming(&r, "--params `everything`");
    let cfg = out.join("opt.toml");
    std::fs::write(&cfg, "[weights]\napexx = 2.0\n").unwrap();
    let r = run(&[
        "optimize",
        "--main-points",
        mp.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--config",
        cfg.to_str().unwrap(),
    ]);
    assert_fails_naming(&r, "apexx");
}

/// `--robust --scenarios 2`: the expected objective over two scenarios, 18 parameters by
/// default; `metrics.json` lists both scenarios' terms before and after, and the last
/// accepted main points are checkpointed.
#[test]
fn robust_tiny_run_reports_every_scenario() {
    let out = tmp("robust");
    let mp = repo("assets/mptg/paper.toml");
    let r = run(&[
        "optimize",
        "--main-points",
        mp.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--robust",
        "--scenarios",
        "2",
        "--iterations",
        "1",
        "--cycles",
        "1",
        "--eval-cycles",
        "1",
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(m["scenarios"], 2);
    assert_eq!(m["params"], "times_and_positions");
    let per = m["per_scenario"].as_array().unwrap();
    assert_eq!(per.len(), 2);
    assert!(
        per[0]["friction"].is_null(),
        "scenario 0 is the nominal task"
    );
    assert!(per[1]["friction"].as_f64().unwrap() >= 0.6);
    let mean = |side: &str| {
        per.iter()
            .map(|s| s[side]["objective"].as_f64().unwrap())
            .sum::<f64>()
            / 2.0
    };
    let before = m["objective"]["before"]["objective"].as_f64().unwrap();
    assert!((before - mean("before")).abs() <= 1e-9 * before.abs().max(1.0));
    let accepted = m["accepted_steps"].as_u64().unwrap();
    assert_eq!(
        out.join("checkpoint_main_points.toml").exists(),
        accepted > 0
    );
}

#[test]
fn scenarios_without_robust_is_refused() {
    let out = tmp("scenarios");
    let mp = repo("assets/mptg/paper.toml");
    let r = run(&[
        "optimize",
        "--main-points",
        mp.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--scenarios",
        "4",
    ]);
    assert_fails_naming(&r, "--scenarios needs --robust");
}

/// `--gradient adjoint` and `--gradient dual` see the same first gradient (its norm in
/// `iterations.csv`, to 1e-8 relative) and record the mode in `metrics.json`.
#[test]
fn gradient_modes_agree() {
    let mp = repo("assets/mptg/paper.toml");
    let grad_norm = |mode: &str| -> f64 {
        let out = tmp(&format!("grad-{mode}"));
        let r = run(&[
            "optimize",
            "--main-points",
            mp.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--iterations",
            "1",
            "--cycles",
            "1",
            "--eval-cycles",
            "1",
            "--gradient",
            mode,
        ]);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        let m: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap())
                .unwrap();
        assert_eq!(m["gradient_mode"], mode);
        let csv = std::fs::read_to_string(out.join("iterations.csv")).unwrap();
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let col = header.iter().position(|h| *h == "grad_norm").unwrap();
        csv.lines()
            .nth(1)
            .unwrap()
            .split(',')
            .nth(col)
            .unwrap()
            .parse()
            .unwrap()
    };
    let (a, d) = (grad_norm("adjoint"), grad_norm("dual"));
    assert!(
        (a - d).abs() <= 1e-8 * d.abs(),
        "grad_norm adjoint {a} vs dual {d}"
    );
}

#[test]
fn unknown_gradient_mode_is_rejected_by_the_parser() {
    let mp = repo("assets/mptg/paper.toml");
    let out = tmp("grad-bogus");
    let r = run(&[
        "optimize",
        "--main-points",
        mp.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--gradient",
        "backprop",
    ]);
    common::assert_exit_naming(&r, 2, "backprop");
}
