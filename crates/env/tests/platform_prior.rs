//! The platform task's own prior (`JumpSettings::for_task(Task::Platform)`: the main points
//! `MainPoints::platform_a1`): MPTG alone (zero residual, reset noise as in training) lands on
//! the platform top well inside its edges, jumps off, and keeps jumping on the ground — the
//! three checkpoints of 3M-DRL Table 3 — without a fall; and every path that builds a task's
//! settings from defaults starts from that task's. Release mode: about 0.5 s of runtime.

use lunar_env::{
    JumpEnv, JumpSettings, Perturbation, ResetSettings, Task, merge_tables, noisy_episode,
    run_trials, time_for_jumps,
};
use lunar_mptg::MainPoints;

/// Onto the platform, off it, two ground jumps.
const JUMPS: usize = 4;

fn noisy_platform() -> JumpSettings {
    let mut s = JumpSettings {
        reset: ResetSettings {
            joint_noise: 0.01,
            attitude_noise: 0.01,
            angular_velocity_noise: 0.05,
            phase_window: 0.1,
            ..ResetSettings::default()
        },
        ..JumpSettings::for_task(Task::Platform)
    };
    s.time_limit = time_for_jumps(JUMPS, s.main_points.period);
    s
}

#[test]
fn platform_prior_alone_passes_the_three_checkpoints() {
    let settings = noisy_platform();
    let p = settings.platform;
    let mut env = JumpEnv::new(settings).unwrap();
    for seed in [3, 11] {
        let (m, _) = noisy_episode(&mut env, seed, 0.0, JUMPS, |_, _| {}).unwrap();
        let c = m.checkpoints.expect("platform checkpoints");
        assert!(!m.fell, "seed {seed}: fell at {:?} s", m.fall_t);
        assert!(c.landed_on_platform, "seed {seed}: {c:?}");
        assert!(c.jumped_off, "seed {seed}: {c:?}");
        assert!(c.kept_jumping, "seed {seed}: {c:?}");
        // The trunk lands at least 0.35 m inside both edges of the top (feet span ±0.2 m).
        let x = m.jumps[0].touchdown_xy[0];
        let (near, far) = (p.distance, p.distance + p.length);
        assert!(
            x - near >= 0.35 && far - x >= 0.35,
            "seed {seed}: landing x {x:.3} m, top {near}..{far} m"
        );
        assert!(
            env.min_clearance() >= 0.03,
            "seed {seed}: non-foot clearance {:.4} m",
            env.min_clearance()
        );
    }
}

#[test]
fn for_task_gives_each_task_its_main_points() {
    assert_eq!(JumpSettings::for_task(Task::Plane), JumpSettings::default());
    let platform = JumpSettings::for_task(Task::Platform);
    assert_eq!(platform.task, Task::Platform);
    assert_eq!(platform.main_points, MainPoints::platform_a1());
    assert_ne!(platform.main_points, MainPoints::default_a1());
    platform.validate().unwrap();
    // Every other field is the plane's.
    let plane_like = JumpSettings {
        task: Task::Plane,
        main_points: MainPoints::default_a1(),
        ..platform
    };
    assert_eq!(plane_like, JumpSettings::default());
}

/// Regression: a TOML table naming `task = "platform"` and one other key was merged onto the
/// plane's defaults, so the platform task ran the plane's main points (3.4 m per jump, over the
/// platform).
#[test]
fn platform_table_with_one_other_key_keeps_the_platform_main_points() {
    let text = "task = \"platform\"\naction_bound = 0.02\n";
    let s = JumpSettings::from_toml_str(text, "test").unwrap();
    assert_eq!(s.task, Task::Platform);
    assert_eq!(s.action_bound, 0.02);
    assert_eq!(s.main_points, MainPoints::platform_a1());
    // Without a task key: the plane.
    let s = JumpSettings::from_toml_str("action_bound = 0.02\n", "test").unwrap();
    assert_eq!(s.main_points, MainPoints::default_a1());
    // A training config's `[env]` (no task key) for each task of the run.
    let table: toml::Table =
        toml::from_str("action_bound = 0.02\n[reset]\njoint_noise = 0.01\n").unwrap();
    for (task, points) in [
        (Task::Plane, MainPoints::default_a1()),
        (Task::Platform, MainPoints::platform_a1()),
    ] {
        let s = JumpSettings::from_toml_table_for(&table, task, "[env]").unwrap();
        assert_eq!((s.task, &s.main_points), (task, &points));
        assert_eq!((s.action_bound, s.reset.joint_noise), (0.02, 0.01));
    }
    // Main points given explicitly still override the task's.
    let mut table = table;
    let mut explicit = toml::Table::new();
    explicit.insert(
        "main_points".into(),
        toml::Value::Table(toml::Table::try_from(MainPoints::default_a1()).unwrap()),
    );
    merge_tables(&mut table, &explicit);
    let s = JumpSettings::from_toml_table_for(&table, Task::Platform, "[env]").unwrap();
    assert_eq!(s.main_points, MainPoints::default_a1());
}

#[test]
fn a_bad_task_name_is_a_clear_error() {
    let e = JumpSettings::from_toml_str("task = \"moon\"\n", "test").unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("task") && msg.contains("moon"), "{msg}");
}

#[test]
fn trials_count_the_checkpoints_on_the_platform_only() {
    let settings = noisy_platform();
    let r = run_trials(&settings, &Perturbation::default(), 1, JUMPS, 7).unwrap();
    let c = r.checkpoints.expect("platform counts");
    assert_eq!(r.trials[0].checkpoints.map(|c| c.kept_jumping), Some(true));
    assert_eq!(
        (c.landed_on_platform, c.jumped_off, c.kept_jumping),
        (1, 1, 1)
    );
    let plane = run_trials(&JumpSettings::default(), &Perturbation::default(), 1, 1, 7).unwrap();
    assert_eq!(plane.checkpoints, None);
    assert_eq!(plane.trials[0].checkpoints, None);
}
