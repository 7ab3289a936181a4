#!/usr/bin/env python3
"""SB3 cross-check of our learners on the plane task from the splayed prior (issue 23).

SAC: SB3's SAC with the paper's hyperparameters (lr 3e-4, buffer 1e6, batch 256, gamma 0.99,
tau 0.005, fixed entropy coefficient 0.005, 2x256 ReLU) on the 3M-DRL recipe's plane
environment (assets/train/3m-drl.toml: splayed prior, residual bounds, reset noise), at our plane
budget (80 000 steps: the plane's half of results/history/3m-drl-sac's 160 000-step two-task runs), against
those committed runs' policies (kept and last).

PPO: SB3's PPO with ppo-plane.toml's values (16 batched envs through lunar_leap.sb3_vec_env,
64-step rollouts, 5 epochs, 4 minibatches, GAE 0.95, log std -1.5, observation normalisation)
and our PPO (`lunar-leap train --config assets/train/ppo-plane.toml --steps N`, trained here by
`--ours-train`) at the SAME budget N, so both wall clocks are measured on this host.

Every policy is evaluated deterministically from Python on the unseen seeds 1000.. with eval's
20-jump episodes, next to MPTG alone (zero residual) on the same episodes; "per s" divides an
episode's return by its length in seconds (episodes end at their 20th jump), as
`lunar-leap reproduce` reports.

    python scripts/research/sb3_crosscheck.py --algo sac --seed 0 --out runs/sb3_crosscheck
    python scripts/research/sb3_crosscheck.py --algo sac --seed 0 --resume --out runs/sb3_crosscheck
    python scripts/research/sb3_crosscheck.py --algo ppo --seed 0 --steps 204800 --ours-train \
        --out runs/sb3_crosscheck
    python scripts/research/sb3_crosscheck.py --table runs/sb3_crosscheck   # table.md from the rows

SAC writes a checkpoint (OUT/sac-seedK.ckpt/: model, the filled part of the replay buffer,
progress) every --checkpoint-every steps; --resume continues from it (the training episode in
progress restarts, so a resumed run is not the uninterrupted one bit for bit). Each finished run
writes OUT/ALGO-seedK.json. Needs torch and stable-baselines3 besides lunar_leap.
"""

import argparse
import json
import os
import statistics
import subprocess
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

import lunar_leap

ROOT = Path(__file__).resolve().parents[2]
RECIPES = {"sac": "assets/train/3m-drl.toml", "ppo": "assets/train/ppo-plane.toml"}
COMMITTED = {"sac": "results/history/3m-drl-sac/seed{}", "ppo": "results/ppo-plane/seed{}"}
DEFAULT_STEPS = {"sac": 80_000, "ppo": 204_800}
EVAL_SEED = 1000
BUFFER_FIELDS = ["observations", "next_observations", "actions", "rewards", "dones", "timeouts"]


def episode(env, act, seed):
    """One deterministic 20-jump episode: (return, seconds, jumps, fell)."""
    obs, _ = env.reset(seed=seed)
    total, done, info = 0.0, False, {}
    while not done:
        obs, r, term, trunc, info = env.step(act(obs))
        total += r
        done = term or trunc
    return total, float(info["t"]), int(info["jumps"]), bool(term)


def evaluate(act, recipe, episodes, run=None):
    """`episodes` episodes on seeds EVAL_SEED.. of the recipe's plane environment."""
    env = gym.make("LunarLeap/Plane-v0", config=str(ROOT / recipe), run=run, jumps=20)
    rows = [episode(env, act, EVAL_SEED + i) for i in range(episodes)]
    keys = ["returns", "seconds", "jumps", "falls"]
    out = {k: [r[j] for r in rows] for j, k in enumerate(keys)}
    out["falls"] = sum(out["falls"])
    return out


def our_policy(run_dir, best, recipe, episodes):
    """Our run's policy (kept with `best`, else last) evaluated as SB3's is."""
    policy = lunar_leap.Policy(str(run_dir), best=best)
    ev = evaluate(lambda obs: policy.act(obs, task=0), recipe, episodes, run=str(run_dir))
    ev["trained_steps"] = int(policy.trained_steps)
    return ev


def sac_model(seed, env, learning_starts):
    from stable_baselines3 import SAC

    return SAC("MlpPolicy", env, learning_rate=3e-4, buffer_size=1_000_000, batch_size=256,
               gamma=0.99, tau=0.005, ent_coef=0.005, learning_starts=learning_starts,
               train_freq=1, gradient_steps=1, policy_kwargs={"net_arch": [256, 256]},
               device="cpu", seed=seed, verbose=0)


def save_sac(model, ckpt, seconds, progress):
    """Model (networks, optimisers, step count) and the filled part of the replay buffer."""
    ckpt.mkdir(parents=True, exist_ok=True)
    model.save(ckpt / "model.zip")
    rb = model.replay_buffer
    np.savez(ckpt / "buffer.tmp.npz", **{f: getattr(rb, f)[: rb.pos] for f in BUFFER_FIELDS})
    os.replace(ckpt / "buffer.tmp.npz", ckpt / "buffer.npz")
    meta = dict(num_timesteps=int(model.num_timesteps), seconds=seconds, progress=progress)
    (ckpt / "meta.tmp.json").write_text(json.dumps(meta, indent=1) + "\n")
    os.replace(ckpt / "meta.tmp.json", ckpt / "meta.json")


def load_sac(ckpt, env):
    from stable_baselines3 import SAC

    meta = json.loads((ckpt / "meta.json").read_text())
    model = SAC.load(ckpt / "model.zip", env=env, device="cpu")
    data = np.load(ckpt / "buffer.npz")
    rb, n = model.replay_buffer, len(data["rewards"])
    for f in BUFFER_FIELDS:
        getattr(rb, f)[:n] = data[f]
    rb.pos, rb.full = n, False
    if model.num_timesteps != meta["num_timesteps"] or n != meta["num_timesteps"]:
        raise ValueError(f"{ckpt}: model at {model.num_timesteps} steps, buffer {n}, meta {meta}")
    return model, meta["seconds"], meta["progress"]


def train_sac(args, out):
    """SB3 SAC for args.steps steps, checkpointed every args.checkpoint_every."""
    env = gym.make("LunarLeap/Plane-v0", config=str(ROOT / RECIPES["sac"]))
    ckpt = out / f"sac-seed{args.seed}.ckpt"
    if args.resume:
        model, seconds, progress = load_sac(ckpt, env)
        print(f"resumed {ckpt} at {model.num_timesteps} steps ({seconds:.0f} s)", flush=True)
    else:
        model, seconds, progress = sac_model(args.seed, env, min(5000, args.steps // 4)), 0.0, []
    while model.num_timesteps < args.steps:
        chunk = min(args.checkpoint_every, args.steps - model.num_timesteps)
        t = time.perf_counter()
        model.learn(total_timesteps=chunk, reset_num_timesteps=False)
        seconds += time.perf_counter() - t
        recent = [e["r"] for e in model.ep_info_buffer]
        progress.append(dict(step=int(model.num_timesteps), seconds=seconds,
                             recent_episode_return=statistics.mean(recent) if recent else None,
                             load_average=os.getloadavg()[0]))
        save_sac(model, ckpt, seconds, progress)
        print(f"sac seed {args.seed}: {model.num_timesteps} steps, {seconds:.0f} s", flush=True)
    return seconds, lambda obs: model.predict(obs, deterministic=True)[0], progress


def train_ppo(args, out):
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecNormalize

    venv = lunar_leap.sb3_vec_env("plane", 16, seed=args.seed, config=str(ROOT / RECIPES["ppo"]))
    venv = VecNormalize(venv, norm_obs=True, norm_reward=False, gamma=0.99)
    model = PPO("MlpPolicy", venv, learning_rate=3e-4, n_steps=64, batch_size=256, n_epochs=5,
                gamma=0.99, gae_lambda=0.95, ent_coef=0.0, clip_range=0.2,
                policy_kwargs={"net_arch": {"pi": [256, 256], "vf": [256, 256]},
                               "activation_fn": torch.nn.ReLU, "log_std_init": -1.5},
                device="cpu", seed=args.seed, verbose=0)
    t = time.perf_counter()
    model.learn(total_timesteps=args.steps)
    seconds = time.perf_counter() - t
    venv.training = False
    return seconds, lambda obs: model.predict(venv.normalize_obs(obs), deterministic=True)[0], []


def train_ours_ppo(args, out):
    """Our PPO at the same budget: `lunar-leap train` of ppo-plane.toml with --steps N."""
    run = out / f"ours-ppo-seed{args.seed}"
    exe = os.environ.get("LUNAR_LEAP", str(ROOT / "target/release/lunar-leap"))
    cmd = [exe, "train", "--config", RECIPES["ppo"], "--seed", str(args.seed),
           "--steps", str(args.steps), "--out", str(run), "--quiet"]
    t = time.perf_counter()
    subprocess.run(cmd, check=True, cwd=ROOT, env=dict(os.environ, RAYON_NUM_THREADS="1"))
    return run, time.perf_counter() - t


def run(args):
    import stable_baselines3
    import torch

    torch.set_num_threads(1)
    os.chdir(ROOT)
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    recipe = RECIPES[args.algo]
    seconds, act, progress = (train_sac if args.algo == "sac" else train_ppo)(args, out)
    row = dict(algo=args.algo, seed=args.seed, sb3_steps=args.steps, sb3_seconds=seconds,
               sb3=evaluate(act, recipe, args.episodes), sb3_progress=progress,
               prior=evaluate(lambda _: np.zeros(12, np.float32), recipe, args.episodes))
    committed = ROOT / COMMITTED[args.algo].format(args.seed)
    if args.algo == "ppo" and args.ours_train:
        ours_run, ours_seconds = train_ours_ppo(args, out)
        row["ours_last"] = our_policy(ours_run, False, recipe, args.episodes)
        row.update(ours_run=str(ours_run.relative_to(ROOT)) if ours_run.is_relative_to(ROOT)
                   else str(ours_run), ours_seconds=ours_seconds)
    else:
        row["ours_last"] = our_policy(committed, False, recipe, args.episodes)
        row["ours_run"] = str(committed.relative_to(ROOT))
        row["ours_seconds"] = float((committed / "timing.csv").read_text().strip()
                                    .splitlines()[-1].split(",")[2])
    if args.algo == "sac":
        row["ours_kept"] = our_policy(committed, True, recipe, args.episodes)
        row["ours_plane_steps"] = 80_000  # the plane's half of the 160 000-step two-task run
    row.update(eval_seeds=[EVAL_SEED + i for i in range(args.episodes)],
               sb3_version=stable_baselines3.__version__, torch_version=torch.__version__,
               load_average=os.getloadavg())
    (out / f"{args.algo}-seed{args.seed}.json").write_text(json.dumps(row, indent=1) + "\n")
    p = row["prior"]
    for k in ["sb3", "ours_last", "ours_kept"]:
        if k in row:
            print(f"{args.algo} seed {args.seed} {k}: {vs_prior(row[k], p)[0]:+.2f} % "
                  f"({vs_prior(row[k], p)[1]:+.2f} % per s) vs MPTG alone, "
                  f"falls {row[k]['falls']}/{args.episodes}", flush=True)


def vs_prior(ev, prior):
    """Mean return and mean return per second of `ev` against MPTG alone's, in %."""
    m = statistics.mean
    ret = 100 * (m(ev["returns"]) / m(prior["returns"]) - 1)
    per_s = 100 * ((m(ev["returns"]) / m(ev["seconds"])) / (m(prior["returns"]) / m(prior["seconds"])) - 1)
    return ret, per_s


def cell(r, k):
    if k not in r:
        return "–"
    ret, per_s = vs_prior(r[k], r["prior"])
    return f"{ret:+.2f} % / {per_s:+.2f} % ({r[k]['falls']}/{len(r[k]['returns'])})"


def table(d):
    rows = sorted((json.loads(p.read_text()) for p in Path(d).glob("*-seed*.json")),
                  key=lambda r: (r["algo"], r["seed"]))
    lines = ["| learner | seed | steps (SB3 / ours) | wall s (SB3 / ours) | MPTG alone return | "
             "SB3 | ours (last) | ours (kept) |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        ours_steps = r.get("ours_plane_steps", r["ours_last"]["trained_steps"])
        lines.append(
            f"| {r['algo'].upper()} | {r['seed']} | {r['sb3_steps']:,} / {ours_steps:,} | "
            f"{r['sb3_seconds']:.0f} / {r['ours_seconds']:.0f} | "
            f"{statistics.mean(r['prior']['returns']):.1f} | {cell(r, 'sb3')} | "
            f"{cell(r, 'ours_last')} | {cell(r, 'ours_kept')} |")
    lines.append("")
    lines.append("Cells: mean return vs MPTG alone / return per second vs MPTG alone (falls / "
                 "episodes), seeds 1000–1009, 20-jump episodes.")
    text = "\n".join(lines) + "\n"
    (Path(d) / "table.md").write_text(text)
    print(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--algo", choices=["sac", "ppo"])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--steps", type=int, help="training steps (default: SAC 80 000, PPO 204 800)")
    ap.add_argument("--episodes", type=int, default=10, help="evaluation episodes (20 jumps each)")
    ap.add_argument("--checkpoint-every", type=int, default=10_000, help="SAC checkpoint period")
    ap.add_argument("--resume", action="store_true", help="SAC: continue from OUT/sac-seedK.ckpt")
    ap.add_argument("--ours-train", action="store_true",
                    help="PPO: train our PPO at the same --steps here (else the committed run)")
    ap.add_argument("--out", default="runs/sb3_crosscheck")
    ap.add_argument("--table", metavar="DIR", help="write DIR/table.md from DIR's rows and stop")
    args = ap.parse_args()
    if args.table:
        return table(args.table)
    if args.algo is None:
        ap.error("--algo is required (or --table)")
    if args.steps is None:
        args.steps = DEFAULT_STEPS[args.algo]
    if args.steps <= 0 or args.checkpoint_every <= 0 or args.episodes <= 0:
        ap.error("--steps, --checkpoint-every and --episodes must be positive")
    run(args)


if __name__ == "__main__":
    main()
