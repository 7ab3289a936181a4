//! End-to-end tests of `lunar-leap replay`: the page's embedded trajectory equals the
//! rollout's, a 20-jump page stays small, the ghost, and bad input (culprit named, no panic).

mod common;

use common::{assert_exit_naming, assert_fails_naming, repo, run};
use lunar_dynamics::{Data, forward_kinematics_placements};
use lunar_env::{JumpEnv, JumpSettings, Task, time_for_jumps};
use lunar_mptg::MainPoints;
use lunar_rl::evaluate::{EVAL_MAX_STEPS, EVAL_SEED_BASE};
use lunar_rl::run_episode;
use serde_json::Value;
use std::path::PathBuf;

/// Largest page for a 20-jump episode with its ghost (bytes): "a few MB".
const MAX_PAGE_BYTES: usize = 2_500_000;

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lunar-leap-cli-replay-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Runs `replay` with `args` into `out`; its report and the page's scene JSON.
fn replay(out: &PathBuf, args: &[&str]) -> (Value, Value) {
    let mut all = vec!["replay", "--out", out.to_str().unwrap()];
    all.extend_from_slice(args);
    let o = run(&all);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: Value = serde_json::from_slice(&o.stdout).expect("replay prints JSON");
    let page = std::fs::read_to_string(out).unwrap();
    let start = page
        .find(r#"<script id="replay-data" type="application/json">"#)
        .expect("data element");
    let body = &page[start..];
    let body = &body[body.find('>').unwrap() + 1..];
    let json = &body[..body.find("</script>").unwrap()];
    (
        report,
        serde_json::from_str(json).expect("valid scene JSON"),
    )
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// MPTG alone on the default main points, 2 jumps: each kept frame's body positions equal a
/// rollout of the same episode here (its own loop, forward kinematics) within 1e-6 m.
#[test]
fn embedded_trajectory_equals_the_rollout() {
    let points = repo("assets/mptg/default.toml");
    let out = tmp("two.html");
    let (report, scene) = replay(
        &out,
        &[
            "--main-points",
            points.to_str().unwrap(),
            "--task",
            "plane",
            "--jumps",
            "2",
        ],
    );
    // the same episode, recorded every control step
    let mut settings = JumpSettings::for_task(Task::Plane);
    settings.main_points = MainPoints::from_toml_file(&points).unwrap();
    let probe = JumpEnv::new(settings.clone()).unwrap();
    settings.time_limit = settings
        .time_limit
        .max(time_for_jumps(2, probe.mptg().period()));
    let mut env = JumpEnv::new(settings).unwrap();
    let mut frames: Vec<(f64, Vec<f64>)> = Vec::new();
    run_episode(
        &mut env,
        EVAL_SEED_BASE,
        EVAL_MAX_STEPS,
        &mut |_: &[f32], a: &mut [f32]| a.fill(0.0),
        &mut |e: &JumpEnv, view| {
            frames.push((e.time(), e.world().q().as_slice().to_vec()));
            view.is_some() && e.tracker().jumps().len() >= 2
        },
    )
    .unwrap();
    let track = &scene["rollouts"][0];
    let t = nums(&track["t"]);
    let q = nums(&track["q"]);
    let model = env.world().model();
    let nq = model.nq;
    assert_eq!(scene["nq"].as_u64().unwrap() as usize, nq);
    assert_eq!(
        scene["bodies"].as_array().unwrap().len(),
        model.bodies.len()
    );
    assert_eq!(q.len(), t.len() * nq);
    assert_eq!(report["frames"].as_u64().unwrap() as usize, t.len());
    // 25 fps of a 50 Hz control: every second frame, and the last
    let want: Vec<usize> = (0..frames.len()).step_by(2).collect();
    assert!(t.len() == want.len() || t.len() == want.len() + 1);
    assert!((t.last().unwrap() - frames.last().unwrap().0).abs() < 1e-4);
    let (mut exact, mut page) = (Data::new(model), Data::new(model));
    let (mut worst_q, mut worst) = (0.0f64, 0.0f64);
    for (k, &i) in want.iter().enumerate() {
        assert!((t[k] - frames[i].0).abs() <= 5e-5, "frame {k}: t {}", t[k]);
        let qk = &q[k * nq..(k + 1) * nq];
        for (a, b) in qk.iter().zip(&frames[i].1) {
            worst_q = worst_q.max((a - b).abs());
        }
        // every link placed from the page's q, against the exact rollout's
        forward_kinematics_placements(model, &mut exact, &frames[i].1).unwrap();
        forward_kinematics_placements(model, &mut page, qk).unwrap();
        for (x, y) in exact.world_from_body.iter().zip(&page.world_from_body) {
            worst = worst.max((x.translation - y.translation).amax());
        }
    }
    println!("page vs rollout: q within {worst_q:e}, link positions within {worst:e} m");
    assert!(worst_q <= 1e-6, "largest q error {worst_q:e}");
    assert!(worst <= 1e-6, "largest position error {worst:e} m");
    // the stage and the contacts are there: the robot stands on its feet at t = 0
    let stages = nums(&track["stage"]);
    assert_eq!(stages.len(), t.len());
    assert!(stages.contains(&1.0), "no flight frame in two jumps");
    let c0 = nums(&track["contacts"][0]);
    assert!(c0.len() >= 4 * 6, "contacts at t = 0: {c0:?}");
    std::fs::remove_file(&out).ok();
}

/// A 20-jump episode with its MPTG ghost: the page's size (printed) stays under
/// [`MAX_PAGE_BYTES`].
#[test]
fn twenty_jump_page_with_a_ghost_stays_small() {
    let points = repo("assets/mptg/default.toml");
    let out = tmp("twenty.html");
    let (report, scene) = replay(
        &out,
        &[
            "--main-points",
            points.to_str().unwrap(),
            "--task",
            "platform",
            "--ghost-main-points",
            points.to_str().unwrap(),
        ],
    );
    let bytes = std::fs::metadata(&out).unwrap().len() as usize;
    println!(
        "20-jump page: {bytes} bytes, {} frames, ending {}",
        report["frames"], report["ending"]
    );
    assert_eq!(report["bytes"].as_u64().unwrap() as usize, bytes);
    assert!(bytes < MAX_PAGE_BYTES, "{bytes} bytes");
    assert_eq!(scene["rollouts"].as_array().unwrap().len(), 2);
    assert_eq!(report["jumps"], 20, "{report}");
    // the same episode twice: the ghost's frames equal the rollout's
    assert_eq!(scene["rollouts"][0]["q"], scene["rollouts"][1]["q"]);
    // the platform is in the terrain
    assert!(!scene["terrain"]["boxes"].as_array().unwrap().is_empty());
    std::fs::remove_file(&out).ok();
}

#[test]
fn a_tracked_out_path_is_refused() {
    let out = repo("README.md");
    let points = repo("assets/mptg/default.toml");
    let o = run(&[
        "replay",
        "--main-points",
        points.to_str().unwrap(),
        "--task",
        "plane",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_fails_naming(&o, "README.md");
}

#[test]
fn bad_input_is_named() {
    let points = repo("assets/mptg/default.toml");
    let p = points.to_str().unwrap();
    let out = tmp("bad.html");
    let o = out.to_str().unwrap();
    let fps = run(&[
        "replay",
        "--main-points",
        p,
        "--task",
        "plane",
        "--fps",
        "0",
        "--out",
        o,
    ]);
    assert_fails_naming(&fps, "--fps");
    let missing = run(&[
        "replay",
        "--main-points",
        "/nonexistent/points.toml",
        "--task",
        "plane",
        "--out",
        o,
    ]);
    assert_fails_naming(&missing, "/nonexistent/points.toml");
    let no_source = run(&["replay", "--task", "plane", "--out", o]);
    assert_exit_naming(&no_source, 2, "--run");
    let run_dir = run(&[
        "replay",
        "--run",
        "/nonexistent/run",
        "--task",
        "plane",
        "--out",
        o,
    ]);
    assert_fails_naming(&run_dir, "/nonexistent/run");
    assert!(!out.exists());
}
