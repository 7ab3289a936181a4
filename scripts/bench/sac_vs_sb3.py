#!/usr/bin/env python3
"""Speed of our SAC against Stable-Baselines3's, same machine, same run, one thread each.

1. One gradient step at the jump task's sizes (obs 55, 12 actions, batch 256, 2×256 ReLU):
   ours (crates/rl/examples/update_timing.rs, v1 and v2) vs SB3's `SAC.train` (v2: twin Q,
   target Qs, automatic α), torch.set_num_threads(1).
2. A Pendulum-v1 training run of N env steps (acting + updates, learning_starts 1000):
   `lunar-leap train --task pendulum --algo v2` vs `SAC("MlpPolicy", "Pendulum-v1")`.
Prints JSON and the ratios (ours / SB3; < 1 is faster). Writes runs/bench/sac_vs_sb3.json (--json PATH).

Needs: pip install stable-baselines3 gymnasium   (PyTorch CPU comes with it)
Usage: python3 scripts/bench/sac_vs_sb3.py [--steps 4000] [--updates 200]
"""

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[2]
OBS, ACT = 55, 12  # lunar_env::OBS_DIM, ACT_DIM (the jump task)


def ours_update():
    subprocess.run(["cargo", "build", "--release", "-p", "lunar-rl", "--example", "update_timing"],
                   cwd=ROOT, check=True)
    out = subprocess.run([str(ROOT / "target/release/examples/update_timing"), str(OBS), str(ACT), "200"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def sb3_update(updates):
    import numpy as np
    import torch
    import gymnasium as gym
    from stable_baselines3 import SAC

    torch.set_num_threads(1)

    class Dummy(gym.Env):
        observation_space = gym.spaces.Box(-1, 1, (OBS,), np.float32)
        action_space = gym.spaces.Box(-1, 1, (ACT,), np.float32)

        def reset(self, seed=None, options=None):
            return self.observation_space.sample(), {}

        def step(self, a):
            return self.observation_space.sample(), -1.0, False, False, {}

    model = SAC("MlpPolicy", Dummy(), batch_size=256, learning_rate=3e-4, gamma=0.99, tau=0.005,
                policy_kwargs=dict(net_arch=[256, 256]), buffer_size=20000, learning_starts=0,
                device="cpu", verbose=0, seed=0)
    rb = model.replay_buffer
    n = 10000
    rng = np.random.default_rng(0)
    for _ in range(n):
        o = rng.uniform(-1, 1, (1, OBS)).astype(np.float32)
        a = rng.uniform(-1, 1, (1, ACT)).astype(np.float32)
        rb.add(o, o, a, np.array([-1.0]), np.array([False]), [{}])
    model._setup_learn(1, None)  # logger etc.
    model.train(gradient_steps=10, batch_size=256)
    t = time.perf_counter()
    model.train(gradient_steps=updates, batch_size=256)
    return (time.perf_counter() - t) / updates * 1e3


def ours_pendulum(steps):
    subprocess.run(["cargo", "build", "--release", "-p", "lunar-leap"], cwd=ROOT, check=True)
    run = ROOT / "runs" / "bench-pendulum-v2"
    subprocess.run(["rm", "-rf", str(run)], check=True)
    t = time.perf_counter()
    subprocess.run([str(ROOT / "target/release/lunar-leap"), "train", "--task", "pendulum", "--algo", "v2",
                    "--steps", str(steps), "--out", str(run), "--quiet"], check=True, capture_output=True)
    return time.perf_counter() - t


def sb3_pendulum(steps):
    import torch
    from stable_baselines3 import SAC

    torch.set_num_threads(1)
    model = SAC("MlpPolicy", "Pendulum-v1", learning_starts=1000, device="cpu", verbose=0, seed=0)
    t = time.perf_counter()
    model.learn(total_timesteps=steps)
    return time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=4000, help="Pendulum env steps of each training run")
    ap.add_argument("--updates", type=int, default=200, help="timed SB3 gradient steps")
    ap.add_argument("--json", default=str(ROOT / "runs" / "bench" / "sac_vs_sb3.json"),
                    help="where the JSON goes (the committed figures: results/bench/)")
    a = ap.parse_args()
    # The machine may be shared: alternate ours and SB3 twice and keep each side's best.
    ours = ours_update()
    res = {"threads": 1, "load_average_start": os.getloadavg()}
    try:
        import stable_baselines3
        import torch

        res["sb3_version"] = stable_baselines3.__version__
        res["torch_version"] = torch.__version__
        sb3_runs = [sb3_update(a.updates)]
        ours2 = ours_update()
        sb3_runs.append(sb3_update(a.updates))
        for r, r2 in zip(ours, ours2):
            r["ms_per_update"] = min(r["ms_per_update"], r2["ms_per_update"])
            r["gflops"] = r["gflop_per_update"] / r["ms_per_update"] * 1e3
        sb3_ms = min(sb3_runs)
        res["ours_update"] = ours
        res["sb3_ms_per_update_runs"] = sb3_runs
        res["sb3_ms_per_update"] = sb3_ms
        for r in ours:
            res[f"ratio_update_{r['algo']}_vs_sb3"] = r["ms_per_update"] / sb3_ms
        ours_s = ours_pendulum(a.steps)
        sb3_s = sb3_pendulum(a.steps)
        res["pendulum_steps"] = a.steps
        res["ours_pendulum_seconds"] = ours_s
        res["sb3_pendulum_seconds"] = sb3_s
        res["ours_env_steps_per_second"] = a.steps / ours_s
        res["sb3_env_steps_per_second"] = a.steps / sb3_s
        res["ratio_pendulum_wall_vs_sb3"] = ours_s / sb3_s
    except ImportError as e:
        res["ours_update"] = ours
        res["sb3"] = f"not installed ({e}); compare with the issue's SB3 figures: 11 ms per update, 80-90 env steps/s"
        for r in ours:
            res[f"ratio_update_{r['algo']}_vs_issue_sb3_11ms"] = r["ms_per_update"] / 11.0
    print(json.dumps(res, indent=2))
    Path(a.json).parent.mkdir(parents=True, exist_ok=True)
    Path(a.json).write_text(json.dumps(res, indent=2) + "\n")
    print(f"load average at the end: {os.getloadavg()}")


if __name__ == "__main__":
    sys.exit(main())
