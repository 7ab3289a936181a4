#!/usr/bin/env python3
"""Python overhead of the lunar_leap package, in one run: control steps per second of the plane
task stepped from Python (one Gymnasium env; the N = 16 vector env) next to the same stepped from
Rust alone (lunar_leap._lunar_leap.rust_steps_per_second: the same environments, no Python per
step), alternated --repeats times; prints the medians and the median back-to-back ratio.

    python scripts/bench/python_overhead.py [--steps 2000] [--num-envs 16] [--out FILE]

Targets (issue 23): vector env from Python >= 0.8x the Rust batched rate; a single step from
Python costs <= 1.3x the Rust step (i.e. Python's rate >= 1/1.3 = 0.77x Rust's).
"""

import argparse
import json
import os
import statistics
import time

import gymnasium as gym
import numpy as np

import lunar_leap
from lunar_leap import _lunar_leap


def python_single(steps):
    env = gym.make("LunarLeap/Plane-v0").unwrapped
    zero = np.zeros(env.action_space.shape, np.float32)
    env.reset(seed=0)
    t = time.perf_counter()
    for k in range(steps):
        _, _, term, trunc, _ = env.step(zero)
        if term or trunc:
            env.reset(seed=k + 1)
    return steps / (time.perf_counter() - t)


def python_vector(steps, n):
    venv = lunar_leap.LunarLeapVectorEnv("plane", n)
    zero = np.zeros((n, venv.single_action_space.shape[0]), np.float32)
    venv.reset(seed=0)
    t = time.perf_counter()
    for _ in range(steps):
        venv.step(zero)
    return steps * n / (time.perf_counter() - t)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=2000, help="control steps (per environment)")
    ap.add_argument("--num-envs", type=int, default=16)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", help="also write the JSON here")
    args = ap.parse_args()
    cfg = lunar_leap.envs.config_toml()
    rows = {"python_single": [], "rust_single": [], "python_vector": [], "rust_vector": []}
    pairs = {"single": [], "vector": []}
    for _ in range(args.repeats):
        ps = python_single(args.steps)
        rs = _lunar_leap.rust_steps_per_second(cfg, "plane", 1, args.steps)
        pv = python_vector(args.steps // 4, args.num_envs)
        rv = _lunar_leap.rust_steps_per_second(cfg, "plane", args.num_envs, args.steps // 4)
        for k, x in zip(rows, [ps, rs, pv, rv]):
            rows[k].append(x)
        pairs["single"].append(ps / rs)
        pairs["vector"].append(pv / rv)
    med = {k: statistics.median(v) for k, v in rows.items()}
    report = {
        "cores": os.cpu_count(),
        "steps": args.steps,
        "num_envs": args.num_envs,
        "repeats": args.repeats,
        "steps_per_second": med,
        "single_python_over_rust_rate": statistics.median(pairs["single"]),
        "single_step_cost_python_over_rust": 1.0 / statistics.median(pairs["single"]),
        "vector_python_over_rust_rate": statistics.median(pairs["vector"]),
        "pair_ratios": pairs,
        "targets": {"single_step_cost_at_most": 1.3, "vector_rate_at_least": 0.8},
    }
    for k, v in med.items():
        print(f"{k:14s} {v:9.0f} steps/s")
    print(f"single step: Python costs {report['single_step_cost_python_over_rust']:.3f}x the Rust step (target <= 1.3)")
    print(f"vector N={args.num_envs}: Python reaches {report['vector_python_over_rust_rate']:.3f}x the Rust batched rate (target >= 0.8)")
    if args.out:
        with open(args.out, "w") as f:
            json.dump(report, f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    main()
