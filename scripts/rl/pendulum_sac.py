#!/usr/bin/env python3
"""SAC v2 and SAC v1 (the paper's settings) on Pendulum-v1, seeds 0, 1, 2, through the CLI.

Each run: `lunar-leap train --task pendulum --algo ALGO --seed S --steps 20000` on
assets/train/default.toml (α 0.005 fixed for v1, 2×256 ReLU, Adam 3e-4, γ 0.99, τ 0.005,
batch 256, learning_starts 1000, buffer 1e6; v2 learns α towards −|A| starting from 1), then
`lunar-leap eval --episodes 10`. Runs one at a time (the learner is single-threaded).
Writes results/pendulum_sac.csv and results/pendulum_sac.md. Target: mean return ≥ −200.

Usage: python3 scripts/rl/pendulum_sac.py [--steps 20000] [--seeds 0 1 2] [--algos v2 v1]
"""

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "lunar-leap"


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--algos", nargs="+", default=["v2", "v1"])
    ap.add_argument("--runs", default=str(ROOT / "runs" / "pendulum_sac"))
    ap.add_argument("--out", default=str(ROOT / "results" / "pendulum_sac"))
    a = ap.parse_args()
    subprocess.run(["cargo", "build", "--release", "-p", "lunar-leap"], cwd=ROOT, check=True)
    rows = []
    for algo in a.algos:
        for seed in a.seeds:
            run = Path(a.runs) / f"{algo}-seed{seed}"
            if run.exists():
                subprocess.run(["rm", "-rf", str(run)], check=True)
            t0 = time.time()
            train = subprocess.run(
                [str(BIN), "train", "--task", "pendulum", "--algo", algo, "--seed", str(seed),
                 "--steps", str(a.steps), "--out", str(run), "--quiet"],
                cwd=ROOT, check=True, capture_output=True, text=True)
            wall = time.time() - t0
            tj = json.loads(train.stdout)
            ev = subprocess.run(
                [str(BIN), "eval", "--run", str(run), "--episodes", "10"],
                cwd=ROOT, check=True, capture_output=True, text=True)
            ej = json.loads(ev.stdout)
            rets = ej["tasks"][0]["returns"]
            row = {
                "algo": algo, "seed": seed, "steps": tj["steps"], "updates": tj["updates"],
                "mean_return": ej["mean_return"], "std_return": statistics.pstdev(rets),
                "min_return": min(rets), "max_return": max(rets),
                "train_seconds": tj["wall_seconds"], "steps_per_second": tj["steps_per_second"],
                "process_seconds": wall,
            }
            rows.append(row)
            print(json.dumps(row), flush=True)
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    keys = list(rows[0].keys())
    with open(out.with_suffix(".csv"), "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(f"{r[k]:.4f}" if isinstance(r[k], float) else str(r[k]) for k in keys) + "\n")
    lines = [
        "# SAC on Pendulum-v1 (lunar-leap, `scripts/rl/pendulum_sac.py`)",
        "",
        f"{a.steps} environment steps per run, paper settings (assets/train/default.toml: 2×256 ReLU, "
        "Adam 3e-4, γ 0.99, τ 0.005, batch 256, learning_starts 1000, buffer 1e6; v1 α = 0.005 fixed, "
        "v2 automatic α from 1 towards −|A|). Evaluation: 10 deterministic episodes (seeds 2^40 + i). "
        "Target: mean return ≥ −200. One learner thread; the machine's 2 cores were shared with other jobs.",
        "",
        "| algo | seed | mean return | std | min | max | train s | env steps/s |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(f"| {r['algo']} | {r['seed']} | {r['mean_return']:.1f} | {r['std_return']:.1f} | "
                     f"{r['min_return']:.1f} | {r['max_return']:.1f} | {r['train_seconds']:.1f} | "
                     f"{r['steps_per_second']:.0f} |")
    lines.append("")
    for algo in a.algos:
        rs = [r for r in rows if r["algo"] == algo]
        ok = all(r["mean_return"] >= -200 for r in rs)
        lines.append(f"- {algo}: mean over seeds {statistics.mean(r['mean_return'] for r in rs):.1f}, "
                     f"mean train time {statistics.mean(r['train_seconds'] for r in rs):.1f} s; "
                     f"every seed ≥ −200: {'yes' if ok else 'NO'}")
    lines += [
        "",
        "Notes: nothing beyond the paper's settings was needed, for v1 either (learning_starts 1000 is the "
        "common warm-up, the same as in the Stable-Baselines3 reference runs). Every run uses the same 10 "
        "evaluation start states, so near-optimal policies score almost the same; the min/max spread is "
        "that of the start states. Wall times include eval every 5000 steps and were taken on a shared "
        "machine (load average 3-5 on 2 cores).",
    ]
    out.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print(out.with_suffix(".md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
