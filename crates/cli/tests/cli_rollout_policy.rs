//! `lunar-leap rollout --policy RUN`: a trained run's policy rolled out on its own task settings
//! is the episode `eval` evaluates (same seed, same return to the bit), differs from MPTG
//! alone, and bad combinations are named.

mod common;

use common::{assert_exit_naming, repo, run};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lunar-leap-cli-rp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn json(path: PathBuf) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

fn rollout(policy: &str, extra: &[&str], out: &Path) -> serde_json::Value {
    let mut args = vec!["rollout", "--task", "plane", "--policy", policy];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--jumps", "2", "--seed", "1000"]);
    args.extend_from_slice(&["--out", out.to_str().unwrap()]);
    let o = run(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    json(out.join("metrics.json"))
}

#[test]
fn rollout_of_a_run_directory_is_evals_episode() {
    let seed0 = repo("results/history/3m-drl-sac/seed0");
    let r = rollout(seed0.to_str().unwrap(), &["--best"], &tmp("run"));
    let e = tmp("eval");
    let o = run(&[
        "eval",
        "--run",
        seed0.to_str().unwrap(),
        "--best",
        "--episodes",
        "1",
        "--jumps",
        "2",
        "--seed",
        "1000",
        "--no-plots",
        "--out",
        e.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let ev = json(e.join("metrics.json"));
    let plane = &ev["tasks"][0];
    assert_eq!(plane["name"], "plane");
    // the same episode through both code paths: equal to the bit
    assert_eq!(r["first_trial_return"], plane["returns"][0], "{r}");
    assert_eq!(r["jumps"].as_array().unwrap().len(), 2);
    // and not the prior alone: eval's MPTG-alone return on that seed differs
    let prior = rollout("mptg", &[], &tmp("mptg"));
    assert_ne!(prior["first_trial_return"], r["first_trial_return"]);
    assert!(r["policy"].as_str().unwrap().contains("seed0"), "{r}");
}

#[test]
fn rollout_policy_errors_are_named() {
    // neither `mptg` nor a directory: a usage error naming the value
    let o = run(&[
        "rollout", "--task", "plane", "--policy", "nowhere", "--out", "/tmp/x",
    ]);
    assert_exit_naming(&o, 2, "nowhere");
    // a directory without a policy
    let empty = tmp("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let o = run(&[
        "rollout",
        "--task",
        "plane",
        "--policy",
        empty.to_str().unwrap(),
        "--out",
        tmp("x").to_str().unwrap(),
    ]);
    assert_exit_naming(&o, 1, "empty");
    // --best without a run
    let o = run(&["rollout", "--task", "plane", "--best", "--out", "/tmp/x"]);
    assert_exit_naming(&o, 1, "--best");
    // --settings cannot replace a run's settings
    let seed0 = repo("results/history/3m-drl-sac/seed0");
    let o = run(&[
        "rollout",
        "--task",
        "plane",
        "--policy",
        seed0.to_str().unwrap(),
        "--settings",
        repo("assets/mptg/default.toml").to_str().unwrap(),
        "--out",
        tmp("x").to_str().unwrap(),
    ]);
    assert_exit_naming(&o, 1, "--settings");
}

fn eval_with(settings: Option<&str>, name: &str) -> std::process::Output {
    let seed0 = repo("results/history/3m-drl-sac/seed0");
    let out = tmp(name);
    let mut args = vec![
        "eval".to_string(),
        "--run".into(),
        seed0.to_str().unwrap().into(),
        "--best".into(),
        "--episodes".into(),
        "1".into(),
        "--jumps".into(),
        "2".into(),
        "--seed".into(),
        "1000".into(),
        "--no-plots".into(),
        "--out".into(),
        out.to_str().unwrap().into(),
    ];
    if let Some(text) = settings {
        let file = tmp(&format!("{name}.toml"));
        std::fs::write(&file, text).unwrap();
        args.push("--settings".into());
        args.push(file.to_str().unwrap().into());
    }
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    run(&refs)
}

#[test]
fn eval_settings_change_the_conditions_not_the_policy() {
    let ret = |o: &std::process::Output, name: &str| {
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        json(tmp(name).join("metrics.json"))["tasks"][0]["returns"][0].clone()
    };
    let plain = eval_with(None, "plain");
    // restating the run's own setting changes nothing, to the bit
    let same = eval_with(Some("[randomisation]\npitch_kick = 0.0\n"), "same");
    assert_eq!(ret(&plain, "plain"), ret(&same, "same"));
    // a pitch kick at every lift-off changes the episode
    let kicked = eval_with(Some("[randomisation]\npitch_kick = 0.3\n"), "kicked");
    assert_ne!(ret(&plain, "plain"), ret(&kicked, "kicked"));
    // an unknown key is named, and nothing is written
    let bad = eval_with(Some("nonsense_key = 1\n"), "bad");
    assert!(!bad.status.success());
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(err.contains("nonsense_key"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(!tmp("bad").join("metrics.json").exists());
}
