#!/usr/bin/env python3
"""Our PPO and SAC against Stable-Baselines3's on Pendulum, same hyperparameters and step
budget, seeds 0..N-1, in one run: wall clock and the mean return of 10 deterministic episodes
on seeds training never used, side by side.

- PPO: assets/train/ppo_pendulum.toml (8 envs × 256 steps, 10 epochs × 8 minibatches,
  gamma 0.9, lambda 0.95, lr 1e-3, clip 0.2, no entropy bonus, value weight 1, grad norm 1,
  2×64 ReLU, observation normalisation clipped at 5, rewards × 0.1, log σ starting at 0).
  SB3's PPO with the same values (DummyVecEnv of 8, VecNormalize on observations only, a
  reward × 0.1 wrapper for training). One difference SB3 cannot follow: our rate adapts to the
  KL (rsl_rl's schedule, desired_kl 0.01); SB3's stays at 1e-3.
- SAC: `lunar-leap train --task pendulum --algo v2` on assets/train/default.toml's values
  against SB3's SAC defaults (both: twin Q, target Qs, automatic α, 2×256, batch 256, lr 3e-4,
  learning_starts 1000).

Ours: our Pendulum (lunar_env::Pendulum, Gymnasium's Pendulum-v1 dynamics and reward);
SB3: Gymnasium's Pendulum-v1. Evaluation: ours on seeds 5000 + i (never used in training), SB3's on
Pendulum-v1 reset with seeds 10_000 + i. torch on one thread (our updates run on one thread;
our PPO steps its environments on every core).

Needs: pip install stable-baselines3==2.9.2 gymnasium torch   (scripts/bench/requirements.txt)
Usage: python3 scripts/bench/learners_vs_sb3.py [--seeds 3] [--ppo-steps 300000]
       [--sac-steps 10000] [--out runs/bench/learners_vs_sb3.json]
(the committed figures: --out results/bench/learners_vs_sb3.json)
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "lunar-leap"
EVAL_EPISODES = 10


def ours(args_train, seed, steps):
    """Train with `lunar-leap train` and evaluate with `lunar-leap eval`: (seconds, mean)."""
    with tempfile.TemporaryDirectory() as tmp:
        run = Path(tmp) / "run"
        t = time.perf_counter()
        subprocess.run([str(BIN), "train", *args_train, "--seed", str(seed), "--steps", str(steps),
                        "--out", str(run), "--quiet"], check=True, capture_output=True)
        seconds = time.perf_counter() - t
        out = Path(tmp) / "eval"
        subprocess.run([str(BIN), "eval", "--run", str(run), "--episodes", str(EVAL_EPISODES),
                        "--seed", "5000", "--out", str(out), "--no-plots"], check=True, capture_output=True)
        metrics = json.loads((out / "metrics.json").read_text())
        return seconds, metrics["mean_return"]


def sb3_eval(model, norm=None):
    import gymnasium as gym

    env = gym.make("Pendulum-v1")
    total = 0.0
    for i in range(EVAL_EPISODES):
        obs, _ = env.reset(seed=10_000 + i)
        done = False
        while not done:
            o = norm.normalize_obs(obs) if norm is not None else obs
            a, _ = model.predict(o, deterministic=True)
            obs, r, term, trunc, _ = env.step(a)
            total += r
            done = term or trunc
    return total / EVAL_EPISODES


def sb3_ppo(seed, steps):
    import gymnasium as gym
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import VecNormalize

    torch.set_num_threads(1)
    venv = make_vec_env(lambda: gym.wrappers.TransformReward(gym.make("Pendulum-v1"), lambda r: 0.1 * r),
                        n_envs=8, seed=seed)
    venv = VecNormalize(venv, norm_obs=True, norm_reward=False, clip_obs=5.0, gamma=0.9)
    model = PPO("MlpPolicy", venv, n_steps=256, batch_size=256, n_epochs=10, gamma=0.9,
                gae_lambda=0.95, learning_rate=1e-3, clip_range=0.2, ent_coef=0.0, vf_coef=1.0,
                max_grad_norm=1.0, policy_kwargs=dict(net_arch=dict(pi=[64, 64], vf=[64, 64]),
                                                      activation_fn=torch.nn.ReLU, log_std_init=0.0),
                device="cpu", verbose=0, seed=seed)
    t = time.perf_counter()
    model.learn(total_timesteps=steps)
    seconds = time.perf_counter() - t
    venv.training = False
    return seconds, sb3_eval(model, venv)


def sb3_sac(seed, steps):
    import torch
    from stable_baselines3 import SAC

    torch.set_num_threads(1)
    model = SAC("MlpPolicy", "Pendulum-v1", learning_starts=1000, device="cpu", verbose=0, seed=seed)
    t = time.perf_counter()
    model.learn(total_timesteps=steps)
    return time.perf_counter() - t, sb3_eval(model)


def side_by_side(name, ours_fn, sb3_fn, seeds, steps):
    rows = []
    for s in range(seeds):
        o_s, o_r = ours_fn(s, steps)
        b_s, b_r = sb3_fn(s, steps)
        rows.append(dict(seed=s, ours_seconds=o_s, ours_return=o_r, sb3_seconds=b_s, sb3_return=b_r,
                         wall_ratio=o_s / b_s))
        print(f"{name} seed {s}: ours {o_r:.1f} in {o_s:.1f} s, SB3 {b_r:.1f} in {b_s:.1f} s "
              f"(wall ours/SB3 {o_s / b_s:.3f})", flush=True)
    mean = lambda k: sum(r[k] for r in rows) / len(rows)
    return dict(steps=steps, rows=rows, ours_mean_return=mean("ours_return"),
                sb3_mean_return=mean("sb3_return"), ours_seconds=mean("ours_seconds"),
                sb3_seconds=mean("sb3_seconds"), wall_ratio=mean("ours_seconds") / mean("sb3_seconds"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--ppo-steps", type=int, default=300_000)
    ap.add_argument("--sac-steps", type=int, default=10_000)
    ap.add_argument("--out", default=str(ROOT / "runs" / "bench" / "learners_vs_sb3.json"))
    a = ap.parse_args()
    subprocess.run(["cargo", "build", "--release", "--bin", "lunar-leap"], cwd=ROOT, check=True)
    import stable_baselines3
    import torch

    res = dict(sb3_version=stable_baselines3.__version__, torch_version=torch.__version__,
               torch_threads=1, cores=os.cpu_count(), eval_episodes=EVAL_EPISODES,
               load_average_start=os.getloadavg())
    ppo_cfg = ["--config", str(ROOT / "assets" / "train" / "ppo_pendulum.toml")]
    res["ppo"] = side_by_side("PPO", lambda s, n: ours(ppo_cfg, s, n), sb3_ppo, a.seeds, a.ppo_steps)
    sac_args = ["--task", "pendulum", "--algo", "v2"]
    res["sac"] = side_by_side("SAC", lambda s, n: ours(sac_args, s, n), sb3_sac, a.seeds, a.sac_steps)
    res["load_average_end"] = os.getloadavg()
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps({k: v for k, v in res.items() if k not in ("ppo", "sac")}, indent=2))
    for k in ("ppo", "sac"):
        r = res[k]
        print(f"{k}: ours {r['ours_mean_return']:.1f} in {r['ours_seconds']:.1f} s | SB3 "
              f"{r['sb3_mean_return']:.1f} in {r['sb3_seconds']:.1f} s | wall ratio {r['wall_ratio']:.3f}")


if __name__ == "__main__":
    sys.exit(main())
