//! End-to-end tests of `lunar-leap train` and `lunar-leap eval` at tiny step counts: outputs,
//! bit-identical reruns and resume, and one test per bad-input case (exit 1, culprit named,
//! nothing overwritten).

mod common;

use common::{assert_fails_naming, run};
use std::path::{Path, PathBuf};
use std::process::Output;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "lunar-leap-cli-train-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// A small, fast configuration; `extra` lines replace the defaults of the same key.
fn config(dir: &Path, extra: &str) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let p = dir.join("cfg.toml");
    let base = [
        "algo = \"v2\"",
        "learning_starts = 100",
        "hidden = [32, 32]",
        "batch_size = 32",
        "buffer_size = 2000",
        "eval_every = 200",
        "eval_episodes = 2",
        "log_every = 100",
        "checkpoint_every = 150",
    ];
    let key = |l: &str| l.split('=').next().unwrap_or("").trim().to_string();
    let extra: Vec<&str> = extra.lines().filter(|l| !l.trim().is_empty()).collect();
    let mut lines: Vec<&str> = base
        .iter()
        .copied()
        .filter(|b| !extra.iter().any(|e| key(e) == key(b)))
        .collect();
    lines.extend(extra);
    std::fs::write(&p, lines.join("\n") + "\n").unwrap();
    p
}

fn ok(out: &Output) -> String {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "failed: {err}");
    String::from_utf8(out.stdout.clone()).unwrap()
}

fn p(x: &Path) -> &str {
    x.to_str().unwrap()
}

#[test]
fn train_then_eval_pendulum_writes_logs_checkpoint_metrics_and_plots() {
    let d = tmp("basic");
    let cfg = config(&d, "");
    let runp = d.join("run");
    let out = ok(&run(&[
        "train",
        "--config",
        p(&cfg),
        "--task",
        "pendulum",
        "--seed",
        "3",
        "--steps",
        "400",
        "--out",
        p(&runp),
    ]));
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["steps"], 400);
    assert_eq!(j["episodes"], 2);
    for f in ["config.toml", "log.csv", "timing.csv", "checkpoint.bin"] {
        assert!(runp.join(f).exists(), "{f} missing");
    }
    let log = std::fs::read_to_string(runp.join("log.csv")).unwrap();
    assert!(log.starts_with("step,task,key,value\n"));
    assert!(log.contains(",charts/episode_return,") && log.contains(",losses/q0,"));
    let out = ok(&run(&["eval", "--run", p(&runp), "--episodes", "3"]));
    let e: serde_json::Value = serde_json::from_str(&out).unwrap();
    let mean = e["mean_return"].as_f64().unwrap();
    assert!(mean < 0.0 && mean > -2000.0, "{mean}");
    assert_eq!(e["tasks"][0]["returns"].as_array().unwrap().len(), 3);
    assert_eq!(e["trained_steps"], 400);
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(runp.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(m, e);
    for f in ["training_curve.png", "trajectory.png", "torques.png"] {
        let bytes = std::fs::read(runp.join(f)).unwrap();
        assert!(bytes.starts_with(b"\x89PNG"), "{f} is not a PNG");
    }
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn same_seed_is_bit_identical_and_resume_continues_it() {
    let d = tmp("determinism");
    let cfg = config(&d, "");
    let (a, b, c) = (d.join("a"), d.join("b"), d.join("c"));
    for r in [&a, &b] {
        ok(&run(&[
            "train",
            "--config",
            p(&cfg),
            "--seed",
            "1",
            "--steps",
            "500",
            "--out",
            p(r),
            "--quiet",
        ]));
    }
    let read = |r: &Path, f: &str| std::fs::read(r.join(f)).unwrap();
    assert_eq!(read(&a, "log.csv"), read(&b, "log.csv"));
    assert_eq!(read(&a, "checkpoint.bin"), read(&b, "checkpoint.bin"));
    // interrupted at 270 steps (mid-episode), resumed to 500 from the run's own config.toml
    ok(&run(&[
        "train",
        "--config",
        p(&cfg),
        "--seed",
        "1",
        "--steps",
        "270",
        "--out",
        p(&c),
        "--quiet",
    ]));
    ok(&run(&[
        "train",
        "--out",
        p(&c),
        "--resume",
        "--steps",
        "500",
        "--quiet",
    ]));
    assert_eq!(read(&a, "log.csv"), read(&c, "log.csv"));
    assert_eq!(read(&a, "checkpoint.bin"), read(&c, "checkpoint.bin"));
    // resuming under another seed is refused, naming the field, and changes nothing
    let before = read(&c, "checkpoint.bin");
    let e = run(&[
        "train",
        "--out",
        p(&c),
        "--resume",
        "--seed",
        "2",
        "--steps",
        "600",
    ]);
    assert_fails_naming(&e, "seed");
    assert_eq!(read(&c, "checkpoint.bin"), before);
    // a fresh run into an existing run directory is refused
    let e = run(&[
        "train",
        "--config",
        p(&cfg),
        "--steps",
        "500",
        "--out",
        p(&a),
    ]);
    assert_fails_naming(&e, "already holds a run");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn bad_config_values_are_named_and_nothing_is_written() {
    let d = tmp("badcfg");
    for (extra, culprit) in [
        ("gamma = 1.5\n", "gamma"),
        ("batch_size = 0\n", "batch_size"),
        ("hidden = []\n", "hidden"),
        ("lr = -1.0\n", "lr"),
        ("gama = 0.9\n", "gama"),
        ("task = \"moon\"\n", "moon"),
    ] {
        let cfg = config(&d, extra);
        let out_dir = d.join("never");
        let e = run(&[
            "train",
            "--config",
            p(&cfg),
            "--steps",
            "100",
            "--out",
            p(&out_dir),
        ]);
        assert_fails_naming(&e, culprit);
        assert!(
            !out_dir.exists(),
            "{culprit}: the run directory was created"
        );
    }
    let e = run(&[
        "train",
        "--config",
        "/nonexistent/cfg.toml",
        "--out",
        p(&d.join("x")),
    ]);
    assert_fails_naming(&e, "/nonexistent/cfg.toml");
    let e = run(&["train", "--steps", "0", "--out", p(&d.join("x"))]);
    assert_fails_naming(&e, "total_steps");
    let _ = std::fs::remove_dir_all(d);
}

/// FNV-1a over 8-byte words then the tail (the checkpoint checksum), to craft a checkpoint.
fn checksum(data: &[u8]) -> u64 {
    let mut h: u64 = 0xCBF2_9CE4_8422_2325;
    let mut chunks = data.chunks_exact(8);
    for c in &mut chunks {
        h = (h ^ u64::from_le_bytes(c.try_into().unwrap())).wrapping_mul(0x100_0000_01B3);
    }
    for &b in chunks.remainder() {
        h = (h ^ b as u64).wrapping_mul(0x100_0000_01B3);
    }
    h
}

#[test]
fn missing_corrupt_and_mismatched_checkpoints_are_errors() {
    let d = tmp("ckpt");
    let e = run(&["eval", "--run", p(&d.join("nothing"))]);
    assert_fails_naming(&e, "no checkpoint");
    let e = run(&["train", "--out", p(&d.join("nothing")), "--resume"]);
    assert_fails_naming(&e, "config.toml");

    let cfg = config(&d, "");
    let r = d.join("run");
    ok(&run(&[
        "train",
        "--config",
        p(&cfg),
        "--steps",
        "300",
        "--out",
        p(&r),
        "--quiet",
    ]));
    let ck = r.join("checkpoint.bin");
    let good = std::fs::read(&ck).unwrap();
    let mut bad = good.clone();
    let n = bad.len();
    bad[n - 100] ^= 1;
    std::fs::write(&ck, &bad).unwrap();
    let log = std::fs::read(r.join("log.csv")).unwrap();
    assert_fails_naming(&run(&["eval", "--run", p(&r)]), "corrupt checkpoint");
    assert_fails_naming(
        &run(&["train", "--out", p(&r), "--resume", "--steps", "400"]),
        "corrupt checkpoint",
    );
    assert_eq!(
        std::fs::read(&ck).unwrap(),
        bad,
        "the corrupt checkpoint was overwritten"
    );
    assert_eq!(std::fs::read(r.join("log.csv")).unwrap(), log);
    assert!(!r.join("metrics.json").exists());

    // a checkpoint that claims the platform task for a pendulum-sized policy: eval refuses
    // it, naming the size (the config record is JSON inside the payload; same-length edit)
    let mut crafted = good.clone();
    let at = crafted
        .windows(10)
        .position(|w| w == b"\"pendulum\"")
        .expect("task in the record");
    crafted[at + 1..at + 9].copy_from_slice(b"platform");
    let sum = checksum(&crafted[28..]);
    crafted[20..28].copy_from_slice(&sum.to_le_bytes());
    std::fs::write(&ck, &crafted).unwrap();
    let e = run(&["eval", "--run", p(&r), "--episodes", "1", "--jumps", "1"]);
    assert_fails_naming(&e, "observation size mismatch");
    assert!(!r.join("metrics.json").exists());
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn plane_task_trains_and_evaluates_with_jump_metrics() {
    let d = tmp("plane");
    let cfg = config(
        &d,
        "learning_starts = 40\nbatch_size = 16\neval_every = 0\ncheckpoint_every = 0\n",
    );
    let r = d.join("run");
    let out = ok(&run(&[
        "train",
        "--config",
        p(&cfg),
        "--task",
        "plane",
        "--steps",
        "60",
        "--out",
        p(&r),
        "--quiet",
    ]));
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["task"], "plane");
    let out = ok(&run(&[
        "eval",
        "--run",
        p(&r),
        "--episodes",
        "1",
        "--jumps",
        "2",
        "--no-plots",
    ]));
    let e: serde_json::Value = serde_json::from_str(&out).unwrap();
    let t = &e["tasks"][0];
    assert_eq!(t["name"], "plane");
    for k in [
        "mean_jump_height",
        "mean_jump_distance",
        "falls",
        "mean_jumps",
    ] {
        assert!(t["jump"][k].is_number(), "{k} missing: {t}");
        assert!(
            t["mptg_only"][k].is_number(),
            "{k} missing from the baseline: {t}"
        );
    }
    // episodes end at 2 jumps (or a fall) within the limit 2 (2 + 1) T; the prior's 2 jumps
    // take more than one period
    let period = lunar_mptg::MainPoints::default_a1().period;
    let secs = |k: &str| t[k].as_f64().unwrap_or_else(|| panic!("{k} missing: {t}"));
    let (policy, prior) = (secs("mean_episode_s"), secs("mptg_only_mean_episode_s"));
    assert!(
        policy > 0.0 && policy <= 6.0 * period + 1e-9,
        "{policy}: {t}"
    );
    assert!(
        prior > period && prior <= 6.0 * period + 1e-9,
        "{prior}: {t}"
    );
    // the per-jump lists are the jumps the summary pools: same count, same mean
    let jumps = t["jump"]["jumps"].as_u64().unwrap() as usize;
    for (list, mean) in [
        ("jump_heights", "mean_jump_height"),
        ("jump_distances", "mean_jump_distance"),
    ] {
        let xs: Vec<f64> = t[list]
            .as_array()
            .unwrap_or_else(|| panic!("{list} missing: {t}"))
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(xs.len(), jumps, "{list}: {t}");
        let m = xs.iter().sum::<f64>() / xs.len().max(1) as f64;
        assert!(
            (m - t["jump"][mean].as_f64().unwrap()).abs() < 1e-9,
            "{list}: {t}"
        );
    }
    // the return broken down by reward term adds up to the return, for the policy and the
    // prior; the residual's RMS per stage covers the four stages
    for (terms, ret) in [
        ("reward_terms", "mean_return"),
        ("mptg_only_reward_terms", "mptg_only_mean_return"),
    ] {
        let m = t[terms]
            .as_object()
            .unwrap_or_else(|| panic!("{terms} missing: {t}"));
        assert!(m.contains_key("reward/takeoff/velocity"), "{terms}: {t}");
        let sum: f64 = m.values().map(|v| v.as_f64().unwrap()).sum();
        let r = t[ret].as_f64().unwrap();
        assert!(
            (sum - r).abs() < 1e-6 * r.abs().max(1.0),
            "{terms}: {sum} vs {r}"
        );
    }
    let stages = t["residual_rms_by_stage_rad"].as_object().unwrap();
    assert_eq!(stages.len(), 4, "{t}");
    let overall = t["residual_rms_rad"].as_f64().unwrap();
    let top = stages
        .values()
        .map(|v| v.as_f64().unwrap())
        .fold(0.0, f64::max);
    assert!(top >= overall - 1e-12, "{top} < {overall}");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn the_shipped_default_config_is_the_learners_default() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/train/default.toml");
    let text = std::fs::read_to_string(path).unwrap();
    let cfg = lunar_rl::TrainConfig::from_toml_str(&text).unwrap();
    assert_eq!(cfg, lunar_rl::TrainConfig::default());
}

#[test]
fn train_runs_on_the_defaults() {
    let d = tmp("defaults");
    let r = d.join("run");
    // no --config: the compiled-in assets/train/default.toml (the paper's settings)
    let out = ok(&run(&["train", "--steps", "50", "--out", p(&r), "--quiet"]));
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        (j["task"].as_str(), j["steps"].as_u64()),
        (Some("pendulum"), Some(50))
    );
    let saved = std::fs::read_to_string(r.join("config.toml")).unwrap();
    let cfg = lunar_rl::TrainConfig::from_toml_str(&saved).unwrap();
    assert_eq!(
        cfg,
        lunar_rl::TrainConfig {
            total_steps: 50,
            ..Default::default()
        }
    );
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn main_points_go_into_the_run_and_eval_uses_them() {
    let d = tmp("points");
    let cfg = config(
        &d,
        "learning_starts = 20\nbatch_size = 16\neval_every = 0\ncheckpoint_every = 0\n",
    );
    let pts = d.join("points.toml");
    let default = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/mptg/default.toml");
    std::fs::copy(&default, &pts).unwrap();
    let r = d.join("run");
    ok(&run(&[
        "train",
        "--config",
        p(&cfg),
        "--task",
        "plane",
        "--steps",
        "30",
        "--out",
        p(&r),
        "--main-points",
        p(&pts),
        "--quiet",
    ]));
    let saved = std::fs::read_to_string(r.join("config.toml")).unwrap();
    assert!(saved.contains("main_points"), "config.toml: {saved}");
    // the run keeps a copy of the file: eval rebuilds the environment from it even when the
    // file the config names is gone (a run whose asset later changed used to change prior)
    let copy = r.join("main_points.toml");
    assert_eq!(
        std::fs::read_to_string(&copy).unwrap(),
        std::fs::read_to_string(&pts).unwrap()
    );
    std::fs::remove_file(&pts).unwrap();
    let eval = |r: &Path| {
        run(&[
            "eval",
            "--run",
            p(r),
            "--episodes",
            "1",
            "--jumps",
            "1",
            "--no-plots",
        ])
    };
    ok(&eval(&r));
    // --resume reads the copy too
    ok(&run(&[
        "train",
        "--out",
        p(&r),
        "--resume",
        "--steps",
        "40",
        "--quiet",
    ]));
    // a corrupt copy is named; without the copy (runs written before copies were kept) eval
    // reads the file the config names, and names it when it is missing
    std::fs::write(&copy, "period = \"x\"\n").unwrap();
    assert_fails_naming(&eval(&r), "main_points.toml");
    std::fs::remove_file(&copy).unwrap();
    assert_fails_naming(&eval(&r), "points.toml");
    // bad inputs: a missing file, and main points for a task without an MPTG prior
    let r2 = d.join("run2");
    let out = run(&[
        "train",
        "--config",
        p(&cfg),
        "--task",
        "plane",
        "--steps",
        "30",
        "--out",
        p(&r2),
        "--main-points",
        "/nonexistent/pts.toml",
        "--quiet",
    ]);
    assert_fails_naming(&out, "/nonexistent/pts.toml");
    assert!(!r2.exists(), "nothing written");
    let out = run(&[
        "train",
        "--config",
        p(&cfg),
        "--task",
        "pendulum",
        "--steps",
        "30",
        "--out",
        p(&r2),
        "--main-points",
        p(&default),
        "--quiet",
    ]);
    assert_fails_naming(&out, "main_points");
    assert!(!r2.exists(), "nothing written");
    let _ = std::fs::remove_dir_all(d);
}

/// `train` took no task settings (so every reset was identical and a run could not set its
/// reward, PD or noise): the config's `[env]` table now goes into the run, and `eval --seed`
/// picks the evaluation seeds.
#[test]
fn env_table_goes_into_the_run_and_eval_takes_a_seed() {
    let d = tmp("env");
    let cfg = config(
        &d,
        "learning_starts = 20\nbatch_size = 16\neval_every = 0\ncheckpoint_every = 0\n\
         [env]\naction_bound = 0.1\ntime_limit = 4.0\n[env.reset]\njoint_noise = 0.03\n\
         angular_velocity_noise = 0.2\n",
    );
    let r = d.join("run");
    ok(&run(&[
        "train",
        "--config",
        p(&cfg),
        "--task",
        "plane",
        "--steps",
        "30",
        "--out",
        p(&r),
        "--quiet",
    ]));
    let saved = std::fs::read_to_string(r.join("config.toml")).unwrap();
    let back = lunar_rl::TrainConfig::from_toml_str(&saved).unwrap();
    let env = back.env.expect("the [env] table is kept");
    assert_eq!(env["action_bound"].as_float(), Some(0.1), "{saved}");
    let eval = |seed: &str| -> serde_json::Value {
        let out = ok(&run(&[
            "eval",
            "--run",
            p(&r),
            "--episodes",
            "2",
            "--jumps",
            "1",
            "--seed",
            seed,
            "--no-plots",
        ]));
        serde_json::from_str(&out).unwrap()
    };
    let (a, b, c) = (eval("5"), eval("5"), eval("1000"));
    let ret = |v: &serde_json::Value| v["tasks"][0]["returns"].clone();
    assert_eq!(ret(&a), ret(&b), "same seeds, same episodes");
    assert_ne!(ret(&a), ret(&c), "other seeds, other resets");
    let rs = ret(&a);
    assert_ne!(rs[0], rs[1], "episodes within one evaluation differ");
    // A bad [env] value is named and nothing is written.
    let bad = config(&d, "[env]\naction_bound = -1.0\n");
    let r2 = d.join("run2");
    let out = run(&[
        "train",
        "--config",
        p(&bad),
        "--task",
        "plane",
        "--steps",
        "30",
        "--out",
        p(&r2),
        "--quiet",
    ]);
    assert_fails_naming(&out, "action_bound");
    assert!(!r2.exists(), "nothing written");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn init_from_flag_starts_a_ppo_run_from_another_and_refuses_sac() {
    let d = tmp("initfrom");
    let cfg = config(
        &d,
        "algo = \"ppo\"\nnum_envs = 2\neval_every = 0\ncheckpoint_every = 0\n[ppo]\nrollout_steps = 32\nminibatches = 2\n",
    );
    // `train` on the tiny PPO config into `out`, with `extra` flags
    let train = |out: &Path, extra: &[&str]| {
        let mut args = vec!["train", "--config", p(&cfg), "--steps", "128", "--quiet"];
        args.extend(["--out", p(out)]);
        args.extend(extra);
        run(&args)
    };
    let (src, warm) = (d.join("src"), d.join("warm"));
    ok(&train(&src, &[]));
    ok(&train(&warm, &["--init-from", p(&src)]));
    let saved = std::fs::read_to_string(warm.join("config.toml")).unwrap();
    assert!(
        saved.contains(&format!("init_from = \"{}\"", p(&src))),
        "the run's config names its source:\n{saved}"
    );
    let never = d.join("never");
    let missing = d.join("missing");
    assert_fails_naming(&train(&never, &["--init-from", p(&missing)]), "missing");
    assert_fails_naming(
        &train(&never, &["--algo", "v2", "--init-from", p(&src)]),
        "init_from",
    );
    assert!(!never.exists(), "a refused run makes no directory");
    let _ = std::fs::remove_dir_all(d);
}

/// `snapshot_every` writes `policies/policy-<step>.safetensors`, and `eval --policy FILE`
/// evaluates that snapshot (its step in the report), not the run's last policy; `--policy`
/// with `--best` and a missing file are refused by name.
#[test]
fn eval_policy_flag_evaluates_a_snapshot() {
    let d = tmp("snapshot");
    let cfg = config(
        &d,
        "algo = \"ppo\"\nnum_envs = 2\neval_every = 0\ncheckpoint_every = 0\nsnapshot_every = 64\n[ppo]\nrollout_steps = 32\nminibatches = 2\n",
    );
    let r = d.join("run");
    ok(&run(&[
        "train",
        "--config",
        p(&cfg),
        "--steps",
        "192",
        "--quiet",
        "--out",
        p(&r),
    ]));
    let snap = r.join("policies").join("policy-0000000064.safetensors");
    assert!(snap.exists(), "{}", snap.display());
    assert!(r.join("policies/policy-0000000128.safetensors").exists());
    let eval = |extra: &[&str], out: &str| {
        let o = d.join(out);
        let mut args = vec!["eval", "--run", p(&r), "--episodes", "1", "--no-plots"];
        args.extend(["--out", p(&o)]);
        args.extend(extra);
        run(&args)
    };
    let step_of = |out: &str| -> u64 {
        let m: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(d.join(out).join("metrics.json")).unwrap(),
        )
        .unwrap();
        m["trained_steps"].as_u64().unwrap()
    };
    ok(&eval(&["--policy", p(&snap)], "e64"));
    assert_eq!(step_of("e64"), 64);
    ok(&eval(&[], "elast"));
    assert_eq!(step_of("elast"), 192);
    assert_fails_naming(&eval(&["--policy", p(&snap), "--best"], "x"), "--best");
    assert_fails_naming(
        &eval(&["--policy", p(&d.join("none.safetensors"))], "y"),
        "none.safetensors",
    );
    let _ = std::fs::remove_dir_all(d);
}
