//! End-to-end tests of `lunar-leap render`: the PNG and its size, the geometry chain (feet on
//! the ground at t = 0), and one test per bad-input case (culprit named, no panic).

mod common;

use common::{assert_exit_naming, assert_fails_naming, repo, run};
use std::path::{Path, PathBuf};
use std::process::Output;

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lunar-leap-cli-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn ok(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("render prints JSON")
}

/// (width, height) from a PNG's IHDR chunk.
fn png_size(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        bytes.len() > 10_000,
        "{} is {} bytes",
        path.display(),
        bytes.len()
    );
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "not a PNG");
    assert_eq!(&bytes[12..16], b"IHDR");
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    (be(&bytes[16..20]), be(&bytes[20..24]))
}

fn render(task: &str, times: &str, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "render",
        "--policy",
        "mptg",
        "--task",
        task,
        "--out",
        out.to_str().unwrap(),
    ];
    if !times.is_empty() {
        args.extend(["--times", times]);
    }
    args.extend(extra);
    run(&args)
}

#[test]
fn mptg_plane_writes_a_png_of_the_requested_width_at_equal_aspect() {
    let out = tmp("plane.png");
    let m = ok(&render("plane", "0,1.5,3", &out, &["--width", "1200"]));
    let (w, h) = png_size(&out);
    assert_eq!(w, 1200);
    assert_eq!(
        (w, h),
        (
            m["width_px"].as_u64().unwrap() as u32,
            m["height_px"].as_u64().unwrap() as u32
        )
    );
    assert!(h > 200 && h < w, "{w}×{h}: a strip wider than high");
    let snaps = m["snapshots"].as_array().unwrap();
    let t: Vec<f64> = snaps.iter().map(|s| s["t"].as_f64().unwrap()).collect();
    // shown at the nearest control step (20 ms)
    for (got, want) in t.iter().zip([0.0, 1.5, 3.0]) {
        assert!((got - want).abs() <= 0.01 + 1e-9, "{got} for {want}");
    }
}

#[test]
fn feet_are_on_the_ground_at_t0_and_off_it_at_the_apex() {
    // The geometry chain (recorded q → forward kinematics → collision shapes → projection):
    // after the reset's settling the lowest outline point is the foot spheres' bottom, within
    // a few mm of the ground (contact penetration), and 1.5 s into the first jump it is high up.
    for task in ["plane", "platform"] {
        let out = tmp(&format!("t0_{task}.png"));
        let m = ok(&render(task, "0,2", &out, &[]));
        let low: Vec<f64> = m["snapshots"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["lowest_z_m"].as_f64().unwrap())
            .collect();
        assert!(
            low[0].abs() < 3e-3,
            "{task}: lowest point {} m at t = 0",
            low[0]
        );
        assert!(low[1] > 0.5, "{task}: lowest point {} m at t = 2 s", low[1]);
    }
}

#[test]
fn default_moments_cover_two_jumps() {
    let out = tmp("default.png");
    let m = ok(&render("plane", "", &out, &[]));
    let labels: Vec<String> = m["snapshots"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["label"].as_str().unwrap().to_string())
        .collect();
    for what in ["squat", "apex", "touchdown"] {
        assert_eq!(
            labels.iter().filter(|l| l.starts_with(what)).count(),
            2,
            "{what} twice in {labels:?}"
        );
    }
    let t: Vec<f64> = m["snapshots"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["t"].as_f64().unwrap())
        .collect();
    assert!(t.windows(2).all(|w| w[0] < w[1]), "{t:?}");
    png_size(&out);
}

#[test]
fn a_time_past_a_fall_names_the_time_and_the_end() {
    // PD gains of 3 N·m/rad cannot hold the A1 up: the trunk reaches the ground, a fall.
    let settings = tmp("weak.toml");
    std::fs::write(&settings, "[sim.actuation]\nkp = 3.0\ngains = []\n").unwrap();
    let out = tmp("fall.png");
    let o = render(
        "plane",
        "0,30",
        &out,
        &["--settings", settings.to_str().unwrap()],
    );
    assert_fails_naming(&o, "time 30 s is past the episode's end");
    assert_fails_naming(&o, "(a fall)");
    assert!(!out.exists(), "no image on error");
    // the defaults need two jumps: they name the fall too
    let o = render(
        "plane",
        "",
        &out,
        &["--settings", settings.to_str().unwrap()],
    );
    assert_fails_naming(&o, "a fall");
}

#[test]
fn bad_times_are_errors_naming_the_entry() {
    let out = tmp("bad.png");
    assert_fails_naming(&render("plane", "0,2,1", &out, &[]), "entry 3 (1 s)");
    assert_fails_naming(&render("plane", "-1", &out, &[]), "negative");
    assert_fails_naming(
        &render("plane", "0,NaN", &out, &[]),
        "entry 2 `NaN` is not finite",
    );
    assert_fails_naming(&render("plane", "0,inf", &out, &[]), "not finite");
    assert_fails_naming(&render("plane", "0,a", &out, &[]), "`a` is not a number");
    assert!(!out.exists());
    assert_fails_naming(
        &render("plane", "0", &out, &["--width", "10"]),
        "--width 10 px",
    );
    assert_fails_naming(&render("plane", "0", &out, &["--best"]), "--best");
    assert!(!out.exists());
}

#[test]
fn run_and_policy_are_exclusive_and_run_must_hold_the_task() {
    let out = tmp("x.png");
    let o = run(&[
        "render",
        "--policy",
        "mptg",
        "--run",
        "results/history/3m-drl-sac/seed1",
        "--task",
        "plane",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_exit_naming(&o, 2, "--run");
    let o = run(&["render", "--task", "plane", "--out", out.to_str().unwrap()]);
    assert_exit_naming(&o, 2, "--run");
    let o = run(&[
        "render",
        "--run",
        tmp("no-such-run").to_str().unwrap(),
        "--task",
        "plane",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_fails_naming(&o, "no-such-run");
}

#[test]
fn the_committed_learned_policy_renders_both_tasks() {
    let run_dir = repo("results/history/3m-drl-sac/seed1");
    let kept = lunar_rl::read_policy(&run_dir.join(lunar_rl::BEST_POLICY_FILE)).unwrap();
    assert_ne!(
        kept.task_steps[0], kept.task_steps[1],
        "the committed run keeps each task's policy from its own evaluation"
    );
    for (k, task) in ["plane", "platform"].into_iter().enumerate() {
        let out = tmp(&format!("drl_{task}.png"));
        let o = run(&[
            "render",
            "--run",
            run_dir.to_str().unwrap(),
            "--best",
            "--task",
            task,
            "--times",
            "0,1",
            "--out",
            out.to_str().unwrap(),
        ]);
        let m = ok(&o);
        let label = m["policy"].as_str().unwrap();
        assert!(label.contains("best policy"), "{label}");
        let steps = format!("{} steps", kept.task_steps[k]);
        assert!(label.contains(&steps), "{label}: the task's own kept step");
        png_size(&out);
    }
}

/// `render --gif`: an animated GIF of the side view, 720 px wide, one frame per 50 ms of the
/// first two jumps, under 1 MB.
#[test]
fn gif_animates_the_first_two_jumps() {
    let out = tmp("mptg.gif");
    let o = run(&[
        "render",
        "--policy",
        "mptg",
        "--task",
        "plane",
        "--gif",
        "--out",
        out.to_str().unwrap(),
    ]);
    let report = ok(&o);
    let bytes = std::fs::read(&out).unwrap();
    assert_eq!(&bytes[..6], b"GIF89a");
    let width = u16::from_le_bytes([bytes[6], bytes[7]]);
    assert_eq!(width, 720);
    let frames = report["gif_frames"].as_u64().unwrap();
    let end = report["episode_end_s"].as_f64().unwrap();
    // 20 fps of episode time, from t = 0 to the second jump's touchdown
    assert!(
        frames as f64 >= 20.0 * 0.5 * end,
        "{frames} frames for {end} s"
    );
    assert!(bytes.len() < 1_000_000, "{} bytes", bytes.len());
    let bad = run(&[
        "render",
        "--policy",
        "mptg",
        "--task",
        "plane",
        "--gif",
        "--gif-fps",
        "0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_fails_naming(&bad, "--gif-fps");
}
