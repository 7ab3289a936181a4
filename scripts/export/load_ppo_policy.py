#!/usr/bin/env python3
"""Load a Lunar Leap PPO policy (policy.safetensors, format lunar-leap-ppo-policy) in PyTorch
and check it against lunar-rl's actions.

The file holds, per task k: the mean network as the state_dict of
torch.nn.Sequential(Linear, ReLU, ..., Linear) under "task{k}." (weights [out, in], f32), and
"task{k}.log_std", "task{k}.obs_shift", "task{k}.obs_scale". The deterministic action is

    clip(mu(clip((s - obs_shift) * obs_scale, -obs_clip, obs_clip)), -1, 1)

(the environment multiplies it by its action bound); the policy samples N(mu, exp(log_std)^2).

    cargo run --release -p lunar-rl --example export_ppo_actions -- \
        results/ppo-plane/seed0/policy.safetensors /tmp/ppo_actions.json
    python3 scripts/export/load_ppo_policy.py results/ppo-plane/seed0/policy.safetensors \
        --check /tmp/ppo_actions.json [--backend numpy]

Exits non-zero unless every action is within --tol (1e-6) of lunar-rl's.
Needs: pip install -r scripts/requirements.txt (torch, safetensors, numpy).
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from safetensors import safe_open

FORMAT, FORMAT_VERSION = "lunar-leap-ppo-policy", "1"


def read(path):
    with safe_open(str(path), framework="np") as f:
        meta = f.metadata() or {}
        tensors = {k: f.get_tensor(k) for k in f.keys()}
    if (meta.get("format"), meta.get("format_version")) != (FORMAT, FORMAT_VERSION):
        sys.exit(f"{path}: not a {FORMAT} v{FORMAT_VERSION} file ({meta.get('format')!r})")
    return meta, tensors


def normalise(meta, t, k, obs):
    x = np.asarray(obs, dtype=np.float32)
    if meta["normalize_obs"] != "true":
        return x
    clip = np.float32(float(meta["obs_clip"]))
    return np.clip((x - t[f"task{k}.obs_shift"]) * t[f"task{k}.obs_scale"], -clip, clip)


def numpy_act(meta, t, k, obs):
    x = normalise(meta, t, k, obs)
    n = len(json.loads(meta["hidden_sizes"])) + 1
    for i in range(n):
        x = x @ t[f"task{k}.{2 * i}.weight"].T + t[f"task{k}.{2 * i}.bias"]
        if i < n - 1:
            x = np.maximum(x, np.float32(0.0))
    return np.clip(x, -1.0, 1.0)


def torch_act(meta, t, k, obs):
    import torch

    dims = [int(meta["obs_dim"]), *json.loads(meta["hidden_sizes"]), int(meta["act_dim"])]
    layers = []
    for i, (a, b) in enumerate(zip(dims[:-1], dims[1:])):
        layers.append(torch.nn.Linear(a, b))
        if i < len(dims) - 2:
            layers.append(torch.nn.ReLU())
    net = torch.nn.Sequential(*layers)
    prefix = f"task{k}."
    own = {n[len(prefix):]: torch.from_numpy(v) for n, v in t.items()
           if n.startswith(prefix) and n[len(prefix):].split(".")[0].isdigit()}
    net.load_state_dict(own, strict=True)
    with torch.no_grad():
        x = torch.from_numpy(normalise(meta, t, k, obs))
        return torch.clamp(net.eval()(x), -1.0, 1.0).numpy()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("policy", type=Path)
    ap.add_argument("--check", type=Path, required=True, help="actions.json of export_ppo_actions")
    ap.add_argument("--backend", choices=["torch", "numpy"], default="torch")
    ap.add_argument("--tol", type=float, default=1e-6)
    a = ap.parse_args()
    meta, t = read(a.policy)
    act = torch_act if a.backend == "torch" else numpy_act
    ref = json.loads(a.check.read_text())
    worst = 0.0
    for task in ref["tasks"]:
        k = task["task"]
        theirs = act(meta, t, k, task["observations"]).astype(np.float64)
        ours = np.asarray(task["actions"], dtype=np.float64)
        d = float(np.max(np.abs(theirs - ours)))
        worst = max(worst, d)
        print(f"task {k}: {len(ours)} observations, max |{a.backend} - lunar-rl| = {d:.3e}")
    ok = worst <= a.tol
    print(f"max abs difference {worst:.3e} {'<=' if ok else '>'} {a.tol:g}: {'OK' if ok else 'FAIL'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
