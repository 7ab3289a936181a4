#!/usr/bin/env python3
"""Select a PPO run's policy among its snapshots (`snapshot_every`) on validation seeds.

    python3 scripts/research/select_snapshot.py RUN_DIR [--settings S.toml] --seed 3000 \
        [--episodes 10] [--jumps 20] [--bin lunar-leap] --out DIR

Every `RUN_DIR/policies/policy-<step>.safetensors` and the last `policy.safetensors` is
evaluated with `lunar-leap eval --policy FILE --settings S --seed SEED` (the run is only read)
into `DIR/step-<step>/metrics.json`. The rule, the one height-blend-0.1-rebound-select.toml
declares: the most episodes that finish every jump without a fall, then the highest mean
return, then the later step. Writes `DIR/selection.json` (each candidate's figures and the
selected file) and prints one line per candidate. The validation seeds must be disjoint from
the test seeds; this script does not know the test seeds, so that is the caller's promise.
"""

import argparse
import json
import os
import subprocess
import sys


def candidates(run):
    """(step, path) of every snapshot and of the last policy, by step; the last policy is
    left out when a snapshot holds the same step."""
    snaps = []
    pdir = os.path.join(run, "policies")
    if os.path.isdir(pdir):
        for name in sorted(os.listdir(pdir)):
            if name.startswith("policy-") and name.endswith(".safetensors"):
                snaps.append((int(name[len("policy-"):-len(".safetensors")]), os.path.join(pdir, name)))
    last = os.path.join(run, "policy.safetensors")
    if not os.path.exists(last):
        raise SystemExit(f"{last}: no last policy (is {run} a finished run?)")
    return snaps, last


def summary(metrics):
    """The figures the rule reads from one eval's metrics.json (first task)."""
    t = metrics["tasks"][0]
    j = t.get("jump") or {}
    heights = t.get("jump_heights") or []
    return {
        "step": t["policy_step"],
        "completed": j.get("completed", 0),
        "episodes": j.get("episodes", 0),
        "mean_return": t["mean_return"],
        "mean_jumps": j.get("mean_jumps", 0.0),
        "mean_jump_height": j.get("mean_jump_height"),
        "jump_height_std": j.get("jump_height_std"),
        "full_jumps_per_episode": sum(1 for h in heights if h >= 5.0) / max(1, j.get("episodes", 1)),
    }


def select(rows):
    """The rule: most completed episodes, then the highest mean return, then the later step."""
    if not rows:
        raise ValueError("no candidate to select from")
    return max(rows, key=lambda r: (r["completed"], r["mean_return"], r["step"]))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--settings", help="eval --settings file (e.g. the pitch kick)")
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--jumps", type=int, default=20)
    ap.add_argument("--bin", default=os.environ.get("LUNAR_LEAP", "lunar-leap"))
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    snaps, last = candidates(a.run)
    steps = {s for s, _ in snaps}
    os.makedirs(a.out, exist_ok=True)
    rows = []
    todo = snaps + [(None, last)]
    for step, path in todo:
        name = f"step-{step}" if step is not None else "last"
        out = os.path.join(a.out, name)
        cmd = [a.bin, "eval", "--run", a.run, "--policy", path, "--seed", str(a.seed),
               "--episodes", str(a.episodes), "--jumps", str(a.jumps), "--no-plots", "--out", out]
        if a.settings:
            cmd += ["--settings", a.settings]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.stderr.write(r.stderr)
            raise SystemExit(f"eval of {path} failed (exit {r.returncode})")
        with open(os.path.join(out, "metrics.json")) as f:
            row = summary(json.load(f))
        row["file"] = path
        if step is None and row["step"] in steps:
            continue  # the last policy is also a snapshot: one candidate
        rows.append(row)
        print(f"{row['step']:>9} completed {row['completed']}/{row['episodes']} return {row['mean_return']:.0f} "
              f"jumps {row['mean_jumps']:.1f} full {row['full_jumps_per_episode']:.1f}")
    chosen = select(rows)
    doc = {
        "run": a.run,
        "rule": "most episodes finishing every jump without a fall, then the highest mean return, then the later step",
        "validation": {"seed": a.seed, "episodes": a.episodes, "jumps": a.jumps, "settings": a.settings},
        "candidates": rows,
        "selected": chosen,
    }
    with open(os.path.join(a.out, "selection.json"), "w") as f:
        json.dump(doc, f, indent=1)
    print(f"selected: step {chosen['step']} ({chosen['file']})")


if __name__ == "__main__":
    main()
