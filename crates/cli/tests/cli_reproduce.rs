//! `lunar-leap reproduce` and `eval` on a committed run directory that holds only the policy
//! (`policy.safetensors`, no checkpoint): the tiny two-task actor of `tests/fixtures/actor_check`.

mod common;

use common::{assert_fails_naming, repo, run};
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lunar-cli-repro-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn reproduce_writes_tables_2_and_3_beside_the_paper_and_mptg_alone() {
    let dir = tmp("tables");
    let table = dir.join("table.md");
    let fixture = repo("tests/fixtures/actor_check");
    let out = run(&[
        "reproduce",
        "--runs",
        fixture.to_str().unwrap(),
        "--episodes",
        "1",
        "--jumps",
        "1",
        "--table",
        table.to_str().unwrap(),
        "--out",
        dir.join("runs").to_str().unwrap(),
        "--no-plots",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let text = std::fs::read_to_string(&table).unwrap();
    for want in [
        "## Table 2 — plane",
        "## Table 3 — platform",
        "| 3M-DRL (paper) | one run | – | 20 | 2.0012 ± 0.0575 | 2.7421 ± 0.0705 | – | – |",
        "## The residual: where it acts and what it earns",
        "| actor_check | plane | ",
        "| actor_check | platform | ",
        "| 3M-DRL (ours) | actor_check (",
        "| MPTG alone | actor_check |",
    ] {
        assert!(text.contains(want), "missing `{want}` in\n{text}");
    }
    // The prior alone makes its one jump on the plane.
    let mptg = text
        .lines()
        .find(|l| l.starts_with("| MPTG alone"))
        .unwrap();
    assert!(mptg.contains("| 1/1 | 1.0 |"), "{mptg}");
    // The policy's return is set against MPTG alone's, per second of episode.
    let ours = text
        .lines()
        .find(|l| l.starts_with("| 3M-DRL (ours)"))
        .unwrap();
    assert!(ours.contains(" %) |"), "{ours}");
    // The run's own directory is left as committed; the metrics went under --out.
    assert!(!fixture.join("metrics.json").exists());
    let metrics = std::fs::read_to_string(dir.join("runs/actor_check/metrics.json")).unwrap();
    assert!(metrics.contains("\"residual_rms_rad\""), "{metrics}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn reproduce_names_a_missing_run_and_writes_no_table() {
    let dir = tmp("missing");
    let table = dir.join("table.md");
    let missing = dir.join("no-such-run");
    let out = run(&[
        "reproduce",
        "--runs",
        missing.to_str().unwrap(),
        "--table",
        table.to_str().unwrap(),
        "--no-plots",
    ]);
    assert_fails_naming(&out, "no-such-run");
    assert!(!table.exists());
}

#[test]
fn eval_best_needs_the_kept_best_policy() {
    let fixture = repo("tests/fixtures/actor_check");
    let dir = tmp("best");
    let out = run(&[
        "eval",
        "--run",
        fixture.to_str().unwrap(),
        "--best",
        "--episodes",
        "1",
        "--jumps",
        "1",
        "--no-plots",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_fails_naming(&out, "policy_best.safetensors");
    assert!(!dir.exists());
}

/// A headline spec naming a policy file that is not there: an error naming the key and the
/// file, before anything is evaluated or written.
#[test]
fn reproduce_names_a_bad_headline_spec_and_writes_nothing() {
    let dir = tmp("spec");
    std::fs::create_dir_all(&dir).unwrap();
    let root = repo(".");
    let root = root.display();
    let spec = dir.join("headline.toml");
    let text = std::fs::read_to_string(repo("results/3m-drl/headline.toml"))
        .unwrap()
        .replace("\"../", &format!("\"{root}/results/"))
        .replace(
            "land0.25-seed2/policy.safetensors\"   #",
            "land0.25-seed2/policy-0000000001.safetensors\"   #",
        );
    std::fs::write(&spec, text).unwrap();
    let out = dir.join("out");
    let table = dir.join("table.md");
    let (spec_s, out_s, table_s) = (
        spec.to_str().unwrap().to_string(),
        out.to_str().unwrap().to_string(),
        table.to_str().unwrap().to_string(),
    );
    let args = |extra: &[&str]| -> std::process::Output {
        let mut a = vec!["reproduce", "--headline", &spec_s, "--no-plots"];
        a.extend_from_slice(&["--out", &out_s, "--table", &table_s]);
        a.extend_from_slice(extra);
        run(&a)
    };
    let o = args(&[]);
    assert_fails_naming(&o, "seeds[2].plane_selected");
    assert_fails_naming(&o, "policy-0000000001.safetensors");
    assert!(!out.exists() && !table.exists());
    // --last belongs to --runs; --headline and --runs exclude each other (a usage error)
    std::fs::write(
        &spec,
        std::fs::read_to_string(repo("results/3m-drl/headline.toml"))
            .unwrap()
            .replace("\"../", &format!("\"{root}/results/")),
    )
    .unwrap();
    assert_fails_naming(&args(&["--last"]), "--last");
    let fixture = repo("tests/fixtures/actor_check");
    let o = args(&["--runs", fixture.to_str().unwrap()]);
    common::assert_exit_naming(&o, 2, "--runs");
    // validation seeds overlapping the test seeds are refused before any training
    let o = args(&["--train", "--seed", "3005"]);
    assert_fails_naming(&o, "overlap the test seeds");
    assert!(!out.exists() && !table.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// `reproduce --train` on a headline spec: a tiny chain (scratch → a copy resumed → a run
/// started from its learner with snapshots) and a platform run, the selection on the
/// validation seeds among the snapshots and the last policy, then the table of those runs. A
/// second call resumes every stage (a finished one by zero steps) and gives the same table.
#[test]
fn reproduce_train_runs_the_chain_selects_on_validation_and_resumes() {
    let dir = tmp("train");
    std::fs::create_dir_all(&dir).unwrap();
    let ppo = "algo = \"ppo\"\nnum_envs = 2\neval_every = 0\ncheckpoint_every = 0\n\
               [ppo]\nrollout_steps = 32\nminibatches = 2\n";
    let write = |name: &str, head: &str| {
        std::fs::write(dir.join(name), format!("{head}\n{ppo}")).unwrap();
    };
    write("a.toml", "task = \"plane\"\ntotal_steps = 64");
    write("b.toml", "task = \"plane\"\ntotal_steps = 128");
    write(
        "c.toml",
        "task = \"plane\"\ntotal_steps = 128\nsnapshot_every = 64",
    );
    write("p.toml", "task = \"platform\"\ntotal_steps = 64");
    let root = repo(".");
    let root = root.display();
    let committed = std::fs::read_to_string(repo("results/3m-drl/headline.toml")).unwrap();
    let head = &committed[..committed.find("[[seeds]]\nname = \"seed1\"").unwrap()];
    let spec = format!(
        "{}\n[train]\nplatform = \"p.toml\"\nvalidation_seed = 3000\nvalidation_episodes = 1\n\
         [[train.plane]]\nconfig = \"a.toml\"\nfrom = \"scratch\"\n\
         [[train.plane]]\nconfig = \"b.toml\"\nfrom = \"resume\"\n\
         [[train.plane]]\nconfig = \"c.toml\"\nfrom = \"init_from\"\n",
        head.replace("\"../", &format!("\"{root}/results/"))
    );
    std::fs::write(dir.join("headline.toml"), spec).unwrap();
    let out = dir.join("out");
    let table = dir.join("table.md");
    let go = || {
        let o = run(&[
            "reproduce",
            "--train",
            "--headline",
            dir.to_str().unwrap(),
            "--episodes",
            "1",
            "--jumps",
            "1",
            "--no-plots",
            "--out",
            out.to_str().unwrap(),
            "--table",
            table.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read_to_string(&table).unwrap()
    };
    let first = go();
    let seed = out.join("seed0");
    let steps = |run: &str| -> u64 {
        let m = std::fs::read_to_string(seed.join(run).join("timing.csv")).unwrap();
        let last = m.lines().last().unwrap().to_string();
        last.split(',').next().unwrap().parse().unwrap()
    };
    assert_eq!(steps("train-plane-0"), 64);
    assert_eq!(steps("train-plane-1"), 128, "the copy was continued to 128");
    assert_eq!(steps("train-plane-2"), 128);
    let cfg = std::fs::read_to_string(seed.join("train-plane-2/config.toml")).unwrap();
    assert!(
        cfg.contains("train-plane-1\""),
        "init_from the resumed stage:\n{cfg}"
    );
    assert!(seed.join("train-platform/policy.safetensors").exists());
    let sel: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(seed.join("selection/selection.json")).unwrap(),
    )
    .unwrap();
    let steps: Vec<u64> = sel["candidates"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["step"].as_u64().unwrap())
        .collect();
    assert_eq!(
        steps,
        [64, 128],
        "two snapshots, the last policy is the 128 one"
    );
    assert_eq!(sel["validation_seed"], 3000);
    let chosen = sel["selected"]["file"].as_str().unwrap();
    assert!(
        first.contains("| ours, selected | seed0, `policy-0000000"),
        "{first}"
    );
    assert!(
        chosen.contains("train-plane-2/policies/policy-0000000"),
        "a snapshot of the last stage: {chosen}"
    );
    assert!(
        first.contains("| MPTG alone, best sustained open loop |"),
        "{first}"
    );
    assert_eq!(
        go(),
        first,
        "a second call resumes every stage and changes nothing"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
