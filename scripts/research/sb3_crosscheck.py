#!/usr/bin/env python3
"""SB3 cross-check of our learners on the plane task from the splayed prior (issue 23).

SB3's SAC with the paper's hyperparameters (lr 3e-4, buffer 1e6, batch 256, gamma 0.99,
tau 0.005, fixed entropy coefficient 0.005, 2x256 ReLU) on the 3M-DRL recipe's plane
environment (assets/train/3m-drl.toml: splayed prior, residual bounds, reset noise), and SB3's
PPO with ppo-plane.toml's values (16 batched envs through lunar_leap.sb3_vec_env, 64-step
rollouts, 5 epochs, 4 minibatches, GAE 0.95, log std -1.5, observation normalisation) on
ppo-plane.toml's environment. Each trained policy is evaluated deterministically on unseen
seeds 1000.. with eval's 20-jump time limit, next to MPTG alone (zero residual) on the same
episodes and to our committed runs' returns on the same seeds (results/3m-drl/seedK/metrics.json,
results/ppo-plane/seedK/metrics.json, written by `lunar-leap reproduce` / `eval`).

    python scripts/research/sb3_crosscheck.py --algo sac --seed 0 --steps 80000 --out runs/sb3_crosscheck
    python scripts/research/sb3_crosscheck.py --table runs/sb3_crosscheck   # table.md from the rows

Each run writes OUT/ALGO-seedK.json. Needs torch and stable-baselines3 besides lunar_leap.
"""

import argparse
import json
import os
import statistics
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

import lunar_leap

ROOT = Path(__file__).resolve().parents[2]
RECIPES = {"sac": "assets/train/3m-drl.toml", "ppo": "assets/train/ppo-plane.toml"}
OURS = {"sac": "results/3m-drl/seed{}", "ppo": "results/ppo-plane/seed{}"}
OUR_BUDGET = {"sac": 80_000, "ppo": None}  # SAC: the plane's half of 160k; PPO: the run's total
EVAL_SEED = 1000


def episode(env, act, seed):
    obs, _ = env.reset(seed=seed)
    total, done, steps = 0.0, False, 0
    while not done:
        obs, r, term, trunc, info = env.step(act(obs))
        total += r
        steps += 1
        done = term or trunc
    return total, steps, bool(term)


def evaluate(act, recipe, episodes):
    env = gym.make("LunarLeap/Plane-v0", config=str(ROOT / recipe), jumps=20)
    rows = [episode(env, act, EVAL_SEED + i) for i in range(episodes)]
    return [r for r, _, _ in rows], [f for _, _, f in rows]


def train_sac(seed, steps):
    from stable_baselines3 import SAC

    env = gym.make("LunarLeap/Plane-v0", config=str(ROOT / RECIPES["sac"]))
    model = SAC("MlpPolicy", env, learning_rate=3e-4, buffer_size=1_000_000, batch_size=256,
                gamma=0.99, tau=0.005, ent_coef=0.005, learning_starts=min(5000, steps // 4),
                train_freq=1, gradient_steps=1, policy_kwargs={"net_arch": [256, 256]},
                device="cpu", seed=seed, verbose=0)
    t = time.perf_counter()
    model.learn(total_timesteps=steps)
    seconds = time.perf_counter() - t
    return seconds, lambda obs: model.predict(obs, deterministic=True)[0]


def train_ppo(seed, steps):
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecNormalize

    venv = lunar_leap.sb3_vec_env("plane", 16, seed=seed, config=str(ROOT / RECIPES["ppo"]))
    venv = VecNormalize(venv, norm_obs=True, norm_reward=False, gamma=0.99)
    model = PPO("MlpPolicy", venv, learning_rate=3e-4, n_steps=64, batch_size=256, n_epochs=5,
                gamma=0.99, gae_lambda=0.95, ent_coef=0.0, clip_range=0.2,
                policy_kwargs={"net_arch": {"pi": [256, 256], "vf": [256, 256]},
                               "activation_fn": torch.nn.ReLU, "log_std_init": -1.5},
                device="cpu", seed=seed, verbose=0)
    t = time.perf_counter()
    model.learn(total_timesteps=steps)
    seconds = time.perf_counter() - t
    venv.training = False
    return seconds, lambda obs: model.predict(venv.normalize_obs(obs), deterministic=True)[0]


def ours(algo, seed, episodes):
    d = ROOT / OURS[algo].format(seed)
    m = json.loads((d / "metrics.json").read_text())
    wall = float((d / "timing.csv").read_text().strip().splitlines()[-1].split(",")[2])
    steps = OUR_BUDGET[algo] or int(m["trained_steps"])
    return m["tasks"][0]["returns"][:episodes], wall, steps, int(m["trained_steps"])


def run(args):
    import stable_baselines3
    import torch

    torch.set_num_threads(1)
    os.chdir(ROOT)
    seconds, act = (train_sac if args.algo == "sac" else train_ppo)(args.seed, args.steps)
    sb3, sb3_falls = evaluate(act, RECIPES[args.algo], args.episodes)
    zero = np.zeros(12, np.float32)
    prior, prior_falls = evaluate(lambda _: zero, RECIPES[args.algo], args.episodes)
    our, our_wall, our_steps, our_trained = ours(args.algo, args.seed, args.episodes)
    row = dict(algo=args.algo, seed=args.seed, sb3_steps=args.steps, sb3_seconds=seconds,
               sb3_returns=sb3, sb3_falls=sum(sb3_falls), prior_returns=prior,
               prior_falls=sum(prior_falls), our_returns=our, our_wall_seconds=our_wall,
               our_plane_steps=our_steps, our_trained_steps=our_trained,
               eval_seeds=[EVAL_SEED + i for i in range(args.episodes)],
               sb3_version=stable_baselines3.__version__, torch_version=torch.__version__,
               load_average=os.getloadavg())
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{args.algo}-seed{args.seed}.json").write_text(json.dumps(row, indent=2) + "\n")
    rel = lambda xs: 100 * (statistics.mean(xs) / statistics.mean(prior) - 1)  # noqa: E731
    print(f"{args.algo} seed {args.seed}: SB3 {args.steps} steps in {seconds:.0f} s: "
          f"{rel(sb3):+.2f} % vs MPTG alone; ours {rel(our):+.2f} %", flush=True)


def table(d):
    rows = sorted((json.loads(p.read_text()) for p in Path(d).glob("*-seed*.json")),
                  key=lambda r: (r["algo"], r["seed"]))
    lines = ["| learner | seed | SB3 steps | SB3 wall (s) | SB3 return vs MPTG alone | SB3 falls | "
             "ours: steps (plane) | ours wall (s) | ours return vs MPTG alone |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        p = statistics.mean(r["prior_returns"])
        pct = lambda xs: f"{100 * (statistics.mean(xs) / p - 1):+.2f} %"  # noqa: E731
        lines.append(f"| {r['algo'].upper()} | {r['seed']} | {r['sb3_steps']:,} | {r['sb3_seconds']:.0f} | "
                     f"{pct(r['sb3_returns'])} | {r['sb3_falls']}/{len(r['sb3_returns'])} | "
                     f"{r['our_plane_steps']:,} | {r['our_wall_seconds']:.0f} | {pct(r['our_returns'])} |")
    text = "\n".join(lines) + "\n"
    (Path(d) / "table.md").write_text(text)
    print(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--algo", choices=["sac", "ppo"])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--steps", type=int, help="SB3 training steps (default: our run's budget)")
    ap.add_argument("--episodes", type=int, default=5, help="evaluation episodes (20 jumps each)")
    ap.add_argument("--out", default="runs/sb3_crosscheck")
    ap.add_argument("--table", metavar="DIR", help="write DIR/table.md from DIR's rows and stop")
    args = ap.parse_args()
    if args.table:
        return table(args.table)
    if args.algo is None:
        ap.error("--algo is required (or --table)")
    if args.steps is None:
        args.steps = OUR_BUDGET[args.algo] or 3_000_000
    run(args)


if __name__ == "__main__":
    main()
