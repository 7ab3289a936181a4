#!/usr/bin/env python3
"""How much can a residual gain over the prior? The example `residual_headroom` (a direct search
over a 16-number residual family, scored by the task's return) on each row below, then one table.

    python3 scripts/research/headroom.py [--out results/priors/headroom] [--table-only] [--bin PATH]

Each row writes <out>/<name>.json (the example's --out) and its log; the table <out>/README.md
is built from the JSON files present (--table-only: rebuild it without running anything).
Standard library only; build the example first:
    cargo build --release -p lunar-env --example residual_headroom
"""

import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DEFAULT_BIN = os.path.join(ROOT, "target", "release", "examples", "residual_headroom")
DEFAULT_OUT = os.path.join(ROOT, "results", "priors", "headroom")

# the weaker prior's recipe (its main_points file: the default with the push at 0.6)
WEAK = ["--recipe", "assets/train/3m-drl-weak-prior.toml"]

# name, prior, arguments: flight bound, stance scale, task, recipe (default: the flight recipe)
ROWS = [
    ("plane_f0.05", "default", ["--bound", "0.05"]),
    ("plane_f0.1", "default", ["--bound", "0.1"]),
    ("plane_f0.05_s0.2", "default", ["--bound", "0.05", "--stance-scale", "0.2"]),
    ("plane_f0.05_s1", "default", ["--bound", "0.05", "--stance-scale", "1"]),
    ("platform_f0.05", "default", ["--task", "platform", "--bound", "0.05"]),
    ("platform_f0.05_s0.2", "default", ["--task", "platform", "--bound", "0.05", "--stance-scale", "0.2"]),
    ("weak_plane_f0.05_s1", "weak push", [*WEAK, "--bound", "0.05", "--stance-scale", "1"]),
    ("weak_plane_f0.2_s1", "weak push", [*WEAK, "--bound", "0.2", "--stance-scale", "1"]),
]


def run(binary, out, only=None):
    for name, _, args in ROWS:
        if only and name not in only:
            continue
        log = os.path.join(out, name + ".log")
        argv = [binary, *args, "--out", os.path.join(out, name + ".json")]
        print("+", " ".join(argv), flush=True)
        with open(log, "w") as f:
            if subprocess.run(argv, stdout=f, stderr=subprocess.STDOUT).returncode != 0:
                sys.exit(f"{name} failed: see {log}")


def table(out):
    rows, priors = [], {}
    for name, prior, _ in ROWS:
        path = os.path.join(out, name + ".json")
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            r = json.load(f)
        priors[(r["task"], prior)] = r["prior"].replace("prior: ", "")
        gain = r["eval_return_searched"] - r["eval_return_prior"]
        effort = r["eval_effort_searched"]
        rows.append(
            f"| {r['task']} | {prior} | ±{r['bound']:g} | ±{r['bound'] * r['stance_bound_scale']:g} | "
            f"{r['eval_return_prior']:.1f} | {r['eval_return_searched']:.1f} | "
            f"{r['paired_difference']:+.1f} ± {r['paired_half_width_95']:.1f} | {effort:.0f} | "
            f"{gain - effort:+.1f} | falls {r['searched'].split(', falls ')[1]} |"
        )
    text = [
        "# How much a residual can gain over the prior: a direct search",
        "",
        "The example `residual_headroom` (crates/env/examples/residual_headroom.rs): the "
        "cross-entropy method over a 16-number residual family (per leg pair: flight offsets on "
        "hip, thigh, knee and thigh/knee gains on the trunk pitch; stance offsets on hip, thigh, "
        "knee), scored by the task's return on 4 episodes (seeds 0–3, 1000 control steps, the "
        "reset noise of `assets/train/3m-drl-flight.toml`), 10 iterations × 16 candidates; then "
        "the prior and the best candidate on 20 unseen episodes (seeds 1000–1019). Prior: "
        "`default` is `assets/mptg/paper.toml`; `weak push` is `assets/mptg/weak-push.toml` (the "
        "default with the push shortened to 0.6, apex 0.81 m), through the recipe "
        "`assets/train/3m-drl-weak-prior.toml` (the same reset noise). Gain: the "
        "paired return difference per episode with its 95 % interval. Effort: Σ over the "
        "episode's control steps of mean_j a_j² (actions in units of the bound), what a "
        "learner's `action_penalty` multiplies; \"gain − effort\" is the searched residual's "
        "advantage in a learner's own objective with `action_penalty = 1` (the flight recipe's).",
        "",
        "Made by `python3 scripts/research/headroom.py` (after `cargo build --release -p "
        "lunar-env --example residual_headroom`); each row's JSON (θ, per-term returns, the "
        "search history) and log beside this file.",
        "",
        "| task | prior | flight bound (rad) | stance bound (rad) | prior return | searched return | "
        "gain | effort | gain − effort | searched, on the unseen episodes |",
        "|---|---|---|---|---|---|---|---|---|---|",
        *rows,
        "",
        *[
            f"The {k} prior alone on the same unseen {t} episodes: {p}."
            for (t, k), p in priors.items()
        ],
        "",
    ]
    with open(os.path.join(out, "README.md"), "w") as f:
        f.write("\n".join(text))
    print(f"wrote {os.path.join(out, 'README.md')} ({len(rows)} rows)")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", default=DEFAULT_OUT)
    p.add_argument("--bin", default=DEFAULT_BIN)
    p.add_argument("--table-only", action="store_true")
    p.add_argument("--rows", help="comma-separated row names to run (default: all)")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if not a.table_only:
        if not os.path.isfile(a.bin):
            sys.exit(f"{a.bin} not found: cargo build --release -p lunar-env --example residual_headroom")
        only = set(a.rows.split(",")) if a.rows else None
        unknown = (only or set()) - {n for n, _, _ in ROWS}
        if unknown:
            sys.exit(f"--rows: unknown row(s) {sorted(unknown)}")
        run(a.bin, a.out, only)
    table(a.out)


if __name__ == "__main__":
    main()
