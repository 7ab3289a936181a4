#!/usr/bin/env python3
"""Load a Lunar Leap policy (policy.safetensors) in PyTorch and check it against our actor.

The file holds, per task k, the state_dict of a torch.nn.Sequential(Linear, ReLU, ..., Linear)
under the prefix "task{k}." (weights [out, in], f32). The output layer gives [mu; log_std]
(2 * act_dim); the deterministic action is tanh(mu) in [-1, 1], which the environment multiplies
by its action bound. The __metadata__ holds the sizes, the log_std clamp, the task names and the
run's config TOML.

    pip install -r scripts/requirements.txt
    python scripts/export/load_actor.py tests/fixtures/actor_check

With a run directory (or a .safetensors path) this builds the actors, and when the directory
holds actions.json (observations and lunar-rl's actions, as the fixture written by
`cargo run --release -p lunar-rl --example export_actor_fixture`) it computes tanh(mu) on those
observations and exits non-zero unless the max abs difference is <= --tol (1e-6).
`--backend numpy` runs the same check with numpy alone: no torch and no safetensors package
(the file is read by `read_safetensors` below, from the format's published layout); this is the
path .ci/run runs.
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np

FORMAT = "lunar-leap-policy"
FORMAT_VERSION = "1"


# safetensors dtype names -> numpy (little-endian, as the format stores them)
DTYPES = {"F32": "<f4", "F64": "<f8", "F16": "<f2", "I64": "<i8", "I32": "<i4", "U8": "u1"}


def read_safetensors(path):
    """(tensors, metadata) of a .safetensors file with numpy alone.

    Layout (https://github.com/huggingface/safetensors#format): an 8-byte little-endian header
    size N, N bytes of JSON {name: {dtype, shape, data_offsets: [begin, end]}, "__metadata__":
    {str: str}}, then the data buffer; offsets are relative to the buffer's start.
    """
    raw = Path(path).read_bytes()
    if len(raw) < 8:
        sys.exit(f"{path}: {len(raw)} bytes, shorter than the 8-byte header size")
    n = int.from_bytes(raw[:8], "little")
    if 8 + n > len(raw):
        sys.exit(f"{path}: header of {n} bytes runs past the end of the file ({len(raw)} bytes)")
    header = json.loads(raw[8 : 8 + n])
    meta = header.pop("__metadata__", {}) or {}
    data = raw[8 + n :]
    tensors = {}
    for name, info in header.items():
        if info["dtype"] not in DTYPES:
            sys.exit(f"{path}: tensor {name!r} has dtype {info['dtype']}, not one of {sorted(DTYPES)}")
        begin, end = info["data_offsets"]
        if not 0 <= begin <= end <= len(data):
            sys.exit(f"{path}: tensor {name!r} offsets [{begin}, {end}] outside the {len(data)}-byte buffer")
        a = np.frombuffer(data[begin:end], dtype=DTYPES[info["dtype"]])
        if a.size != int(np.prod(info["shape"], dtype=np.int64)):
            sys.exit(f"{path}: tensor {name!r} holds {a.size} values, shape {info['shape']}")
        tensors[name] = a.reshape(info["shape"])
    return tensors, meta


def read_metadata(path):
    """The file's __metadata__, checked for the format this script understands."""
    _, meta = read_safetensors(path)
    expected = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "activation": "relu",
        "output_layout": "mu,log_std",
        "action_squash": "tanh",
    }
    for key, want in expected.items():
        if meta.get(key) != want:
            sys.exit(f"{path}: metadata {key!r} is {meta.get(key)!r}, expected {want!r}")
    return meta


def sizes(meta):
    """Layer sizes of every actor: obs_dim, hidden..., 2 * act_dim."""
    hidden = json.loads(meta["hidden_sizes"])
    return [int(meta["obs_dim"]), *hidden, 2 * int(meta["act_dim"])]


def torch_actors(path, meta):
    """One torch.nn.Sequential per task, weights loaded strictly from the file."""
    import torch
    from safetensors.torch import load_file

    state = load_file(str(path))
    dims = sizes(meta)
    actors = []
    for k in range(len(json.loads(meta["tasks"]))):
        layers = []
        for i, (n_in, n_out) in enumerate(zip(dims[:-1], dims[1:])):
            layers.append(torch.nn.Linear(n_in, n_out))
            if i < len(dims) - 2:
                layers.append(torch.nn.ReLU())
        actor = torch.nn.Sequential(*layers)
        prefix = f"task{k}."
        own = {n[len(prefix):]: t for n, t in state.items() if n.startswith(prefix)}
        actor.load_state_dict(own, strict=True)
        actors.append(actor.eval())
    return actors


def torch_mean_action(actor, obs, act_dim):
    """tanh(mu(obs)) for a batch of observations (float32)."""
    import torch

    with torch.no_grad():
        out = actor(torch.as_tensor(obs, dtype=torch.float32))
        return torch.tanh(out[:, :act_dim]).numpy()


def numpy_actors(path, meta):
    """Per task, the list of (weight [out, in], bias) as float32 arrays."""
    state, _ = read_safetensors(path)
    n_layers = len(sizes(meta)) - 1
    return [
        [(state[f"task{k}.{2 * i}.weight"], state[f"task{k}.{2 * i}.bias"]) for i in range(n_layers)]
        for k in range(len(json.loads(meta["tasks"])))
    ]


def numpy_mean_action(layers, obs, act_dim):
    """tanh(mu(obs)) in float32 with numpy: x <- relu(x W^T + b), linear last layer."""
    x = np.asarray(obs, dtype=np.float32)
    for i, (w, b) in enumerate(layers):
        x = x @ w.T + b
        if i < len(layers) - 1:
            x = np.maximum(x, 0.0)
    return np.tanh(x[:, :act_dim])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", type=Path, help="run directory or policy.safetensors path")
    ap.add_argument("--check", type=Path, help="observations/actions JSON (default: RUN/actions.json)")
    ap.add_argument("--backend", choices=["torch", "numpy"], default="torch")
    ap.add_argument("--tol", type=float, default=1e-6, help="max abs difference allowed")
    args = ap.parse_args()

    path = args.run / "policy.safetensors" if args.run.is_dir() else args.run
    meta = read_metadata(path)
    tasks = json.loads(meta["tasks"])
    act_dim = int(meta["act_dim"])
    if args.backend == "torch":
        import torch

        torch.set_num_threads(1)
        actors, act = torch_actors(path, meta), torch_mean_action
        print(f"torch {torch.__version__}")
    else:
        actors, act = numpy_actors(path, meta), numpy_mean_action
        print(f"numpy {np.__version__}")
    print(
        f"{path}: tasks {tasks}, layers {sizes(meta)}, log_std in "
        f"[{meta['log_std_min']}, {meta['log_std_max']}], trained_steps {meta['trained_steps']}"
    )

    check = args.check or (path.parent / "actions.json")
    if not check.exists():
        print("no actions.json to check against: actors built")
        return 0
    ref = json.loads(check.read_text())
    if [t["task"] for t in ref["tasks"]] != tasks:
        sys.exit(f"{check}: tasks {[t['task'] for t in ref['tasks']]}, the policy has {tasks}")
    worst = 0.0
    for k, task in enumerate(ref["tasks"]):
        ours = np.asarray(task["actions"], dtype=np.float32).astype(np.float64)
        theirs = act(actors[k], task["observations"], act_dim).astype(np.float64)
        diff = float(np.max(np.abs(theirs - ours)))
        worst = max(worst, diff)
        print(f"task {k} ({task['task']}): {len(ours)} observations, max |{args.backend} - lunar-rl| = {diff:.3e}")
    ok = worst <= args.tol
    print(f"max abs difference {worst:.3e} {'<=' if ok else '>'} {args.tol:g}: {'OK' if ok else 'FAIL'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
