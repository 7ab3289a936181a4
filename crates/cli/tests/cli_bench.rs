//! `lunar-leap bench throughput` at tiny counts: every row measured, the JSON and the ratios
//! consistent with the rows, and bad counts refused.

mod common;

use common::{assert_fails_naming, repo};
use std::process::Command;

fn bench(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_lunar-leap"))
        .current_dir(repo("."))
        .args(["bench", "throughput"])
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn throughput_measures_every_row_in_one_run() {
    let out = bench(&[
        "--env-steps",
        "20",
        "--repeats",
        "3",
        "--num-envs",
        "3",
        "--sac-steps",
        "5",
        "--sac-num-envs",
        "2",
        "--sac-updates",
        "1",
        "--ppo-iterations",
        "1",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = r["rows"].as_array().unwrap();
    let names: Vec<&str> = rows.iter().map(|x| x["name"].as_str().unwrap()).collect();
    assert_eq!(
        names,
        [
            "env_single",
            "env_batched",
            "sac_v1_recipe",
            "sac_v1_batched",
            "ppo_recipe"
        ]
    );
    let rate = |i: usize| rows[i]["steps_per_second"].as_f64().unwrap();
    for i in 0..5 {
        assert!(rate(i) > 0.0 && rate(i).is_finite(), "{}", rows[i]);
    }
    assert_eq!(rows[0]["steps"], 20);
    assert_eq!(rows[1]["steps"], 60);
    assert_eq!(rows[2]["steps"], 5);
    // whole rounds of 2 environments: 6 steps
    assert_eq!(rows[3]["steps"], 6);
    // one PPO iteration of ppo-plane.toml: 16 envs × 64 steps
    assert_eq!(rows[4]["steps"], 1024);
    // the ratio is the median pair's, within the pairs' range
    let ratio = r["batched_over_single"].as_f64().unwrap();
    let range = r["batched_over_single_range"].as_array().unwrap();
    let (lo, hi) = (range[0].as_f64().unwrap(), range[1].as_f64().unwrap());
    assert!(
        lo > 0.0 && lo <= ratio && ratio <= hi,
        "{ratio} in [{lo}, {hi}]"
    );
}

#[test]
fn throughput_refuses_zero_counts() {
    let out = bench(&["--env-steps", "0"]);
    assert_fails_naming(&out, "--env-steps");
    let out = bench(&["--sac-updates", "0"]);
    assert_fails_naming(&out, "--sac-updates");
}
