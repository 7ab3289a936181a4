//! Committed results are read-only to commands: `eval`, `render` and `reproduce` on committed
//! runs (the headline `results/3m-drl/headline.toml`, `results/history/3m-drl-sac/seed0`…)
//! leave `git status` of `results/` as it was, refuse a `--out` inside committed results with
//! an error naming it, and write where `--out` (or their default under `runs/`) says. Needs a git checkout: outside one the tests say so and pass,
//! except under `CI=true` (CI clones the repository), where they fail.

mod common;

use common::{assert_fails_naming, repo};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn git(dir: &Path, args: &[&str]) -> Option<String> {
    let out = Command::new("git")
        .arg("-C")
        .arg(dir)
        .args(args)
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// `git status --porcelain -- results` of the repository, or `None` outside a git checkout
/// (a failure under CI=true).
fn results_status() -> Option<String> {
    let status = git(&repo("."), &["status", "--porcelain", "--", "results"]);
    if status.is_none() {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "CI=true but {} is not a git checkout (or git is missing)",
            repo(".").display()
        );
        eprintln!("not a git checkout: the read-only checks need one");
    }
    status
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lunar-cli-ro-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the binary in `cwd`.
fn run_in(cwd: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lunar-leap"))
        .current_dir(cwd)
        .args(args)
        .output()
        .expect("the binary runs")
}

fn ok(o: &Output) {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

const SEED0: &str = "results/history/3m-drl-sac/seed0";

#[test]
fn eval_render_reproduce_leave_committed_results_untouched() {
    let Some(before) = results_status() else {
        return;
    };
    let root = repo(".");
    let short = ["--episodes", "1", "--jumps", "1"];
    // eval: the run directory itself is refused (no --out), then --out elsewhere works
    let mut args = vec!["eval", "--run", SEED0, "--best"];
    args.extend_from_slice(&short);
    let o = run_in(&root, &args);
    assert_fails_naming(&o, SEED0);
    assert!(String::from_utf8_lossy(&o.stderr).contains("--overwrite"));
    let out = tmp("eval");
    args.extend_from_slice(&["--out", out.to_str().unwrap()]);
    ok(&run_in(&root, &args));
    assert!(out.join("metrics.json").exists() && out.join("training_curve.png").exists());
    // render: a new file inside committed results is refused; elsewhere it is written
    let inside = format!("{SEED0}/snapshot.png");
    let render = |out: &str| {
        let args = ["render", "--run", SEED0, "--best", "--task", "plane"];
        run_in(
            &root,
            &[&args[..], &["--times", "0.5", "--out", out]].concat(),
        )
    };
    assert_fails_naming(&render(&inside), &inside);
    assert_fails_naming(
        &render("results/snapshots/mptg_plane.png"),
        "results/snapshots/mptg_plane.png",
    );
    let png = tmp("render").join("seed0.png");
    ok(&render(png.to_str().unwrap()));
    assert!(png.exists());
    // reproduce, on its defaults (the headline spec results/3m-drl/headline.toml), from a
    // directory whose results/ is the repository's: everything goes to its runs/reproduce
    let cwd = tmp("reproduce");
    std::os::unix::fs::symlink(repo("results"), cwd.join("results")).unwrap();
    let args = ["reproduce", "--no-plots", "--episodes", "1", "--jumps", "1"];
    ok(&run_in(&cwd, &args));
    let text = std::fs::read_to_string(cwd.join("runs/reproduce/table.md")).unwrap();
    for want in [
        "## Table 2 — plane (1 jumps per episode)",
        "| 3M-DRL (paper) | one run | – | 20 | 2.0012 ± 0.0575 | 2.7421 ± 0.0705 | – |",
        "| ours, selected | seed1, `policy.safetensors` (1000448 steps) | 1/1 |",
        "| ours, last | seed0, `policy.safetensors` (1000448 steps) = the selected | 1/1 |",
        "| **ours, selected** | mean over 3 seeds (every jump pooled) | 3/3 |",
        "| **ours, last** | mean over 3 seeds (every jump pooled) | 3/3 |",
        "| MPTG alone | the learners' prior (every seed) | 1/1 |",
        "| MPTG alone, best sustained open loop | `sustained.toml` | 1/1 |",
        // a further open loop with its own settings (kd 10, a takeoff offset) applied: without
        // them its first push reaches 6.669 m
        "| MPTG alone, best sustained backflip gait | `pick.toml` with `pick.settings.toml` | 1/1 | 1.0 | 6.646 ± 0.000",
        "against the best sustained open loop: apex ",
        "against the best sustained backflip gait: apex ",
        "## Table 2, under a ±0.05 rad/s pitch kick at every lift-off — plane (1 jumps per episode)",
        "## Table 3 — platform",
        "| 3M-DRL (paper) | one run | 1 m (the paper's) | ✓ | ✓ | ✓ | – | – |",
        "| 3M-DRL (paper) | – | 1.5 m | not in the paper |",
        "| ours | seed2, `policy.safetensors` (2000896 steps) | 1.5 m | 1/1 |",
        "| MPTG alone | the prior (every seed) | 1 m (the paper's) | 1/1 |",
        "## The residual: where it acts",
    ] {
        assert!(text.contains(want), "missing `{want}` in\n{text}");
    }
    // the block under the kick is its own evaluation: the same policy and episodes, another
    // return (the kick turns the trunk in the first flight)
    let (plain, kicked) = text.split_at(text.find("## Table 2, under").unwrap());
    let seed0 = |block: &str| -> String {
        let row = block
            .lines()
            .find(|l| l.starts_with("| ours, selected | seed0,"))
            .unwrap_or_else(|| panic!("no seed0 row in\n{block}"));
        row.trim_end_matches(" |")
            .rsplit("| ")
            .next()
            .unwrap()
            .to_string()
    };
    assert_ne!(
        seed0(plain),
        seed0(kicked),
        "the kick changed nothing:\n{text}"
    );
    // one evaluation per policy file: every seed's last policy is its selected one
    let dir = cwd.join("runs/reproduce");
    assert!(dir.join("seed2/plane-selected/metrics.json").exists());
    assert!(
        dir.join("seed2/plane-selected-stress/metrics.json")
            .exists()
    );
    assert!(!dir.join("seed1/plane-last").exists());
    assert!(dir.join("seed0/platform-1/metrics.json").exists());
    // the former headlines, each from its own spec (1 episode of 1 jump)
    let short_table = |given: &[&str], out: &str| -> String {
        let short = [
            "--no-plots",
            "--episodes",
            "1",
            "--jumps",
            "1",
            "--out",
            out,
        ];
        ok(&run_in(&cwd, &[&["reproduce"], given, &short[..]].concat()));
        std::fs::read_to_string(cwd.join(out).join("table.md")).unwrap()
    };
    // the lander (results/history/3m-drl-lander): seed 1's last policy evaluated apart from
    // its selected one
    let lander = short_table(
        &["--headline", "results/history/3m-drl-lander"],
        "runs/lander",
    );
    for want in [
        "| ours, selected | seed1, `policy-0001250304.safetensors` (1250304 steps) | 1/1 |",
        "| ours, last | seed1, `policy.safetensors` (2000896 steps) | 1/1 |",
    ] {
        assert!(lander.contains(want), "missing `{want}` in\n{lander}");
    }
    assert!(
        cwd.join("runs/lander/seed1/plane-last/metrics.json")
            .exists()
    );
    // the SAC headline, moved: its spec and its runs give the same rows
    let by_spec = short_table(&["--headline", "results/history/3m-drl-sac"], "runs/sac");
    assert!(by_spec.contains("| 3M-DRL (ours) | seed2 ("), "{by_spec}");
    let seeds = ["seed0", "seed1", "seed2"].map(|s| format!("results/history/3m-drl-sac/{s}"));
    let runs: Vec<&str> = ["--runs"]
        .into_iter()
        .chain(seeds.iter().map(String::as_str))
        .collect();
    assert_eq!(short_table(&runs, "runs/sac-runs"), by_spec);
    // into committed results: refused, naming the path, before any evaluation
    let o = run_in(&root, &["reproduce", "--out", "results/3m-drl"]);
    assert_fails_naming(&o, "results/3m-drl");
    let o = run_in(
        &root,
        &[
            "reproduce",
            "--runs",
            SEED0,
            "--out",
            "results/history/3m-drl-sac",
        ],
    );
    assert_fails_naming(&o, "results/history/3m-drl-sac");
    for table in [
        "results/3m-drl/table.md",
        "results/history/3m-drl-sac/table.md",
    ] {
        let o = run_in(&root, &["reproduce", "--table", table]);
        assert_fails_naming(&o, table);
    }
    assert_eq!(results_status().unwrap(), before, "results/ changed");
}

/// What is refused, in a scratch repository: a directory holding tracked files (and the top
/// level, which does); not a new directory, even under one, nor an untracked one.
#[test]
fn only_committed_paths_are_refused() {
    let dir = tmp("scratch");
    if git(&dir, &["init", "-q"]).is_none() {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "CI=true but git is missing"
        );
        return;
    }
    std::fs::create_dir_all(dir.join("results/run")).unwrap();
    std::fs::write(dir.join("results/run/config.toml"), "x = 1\n").unwrap();
    git(&dir, &["add", "results"]).unwrap();
    std::fs::create_dir_all(dir.join("scratch")).unwrap();
    let fixture = repo("tests/fixtures/actor_check");
    let eval_to = |out: &Path, overwrite: bool| {
        let mut args = vec!["eval", "--run", fixture.to_str().unwrap(), "--no-plots"];
        args.extend_from_slice(&["--episodes", "1", "--jumps", "1"]);
        args.extend_from_slice(&["--out", out.to_str().unwrap()]);
        if overwrite {
            args.push("--overwrite");
        }
        run_in(&dir, &args)
    };
    for refused in ["results/run", "results", "."] {
        let o = eval_to(Path::new(refused), false);
        assert_fails_naming(&o, refused);
        assert!(!dir.join(refused).join("metrics.json").exists());
    }
    for free in ["runs/a", "scratch", "scratch/b", "results/run/new"] {
        ok(&eval_to(Path::new(free), false));
        assert!(dir.join(free).join("metrics.json").exists(), "{free}");
    }
    // --overwrite writes into committed results on purpose
    ok(&eval_to(Path::new("results/run"), true));
    assert!(dir.join("results/run/metrics.json").exists());
}
