#!/usr/bin/env python3
"""Issue 9's check: the paper's SAC (v1) for 50k steps on the plane, its training curve next to
the old one. Deterministic evaluation return (`charts/eval_return` of each run's log.csv)
against the environment step, up to --steps, one line per run, each panel with the prior's
return (the first evaluation, before the actor moves) as a dashed line:

    python3 scripts/research/check_curves.py --out results/history/plane_sac/check_50k/curves.png \
        --panel "default prior, plane_short.toml" results/history/plane_sac/short_50k \
        --panel "splayed prior, plane_short.toml" results/history/plane_sac/short_50k_splay/seed0 results/history/plane_sac/short_50k_splay/seed1 \
        --panel "splayed prior, 3m-drl-splay.toml" results/history/3m-drl-splay/stance-s0 ...

Needs matplotlib and numpy (scripts/research/requirements.txt).
"""

import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def eval_curve(run, steps):
    """(step, return) of task 0's evaluations up to `steps`."""
    pts = []
    with open(os.path.join(run, "log.csv")) as f:
        for row in csv.DictReader(f):
            if row["key"] == "charts/eval_return" and row["task"] == "0":
                s = int(float(row["step"]))
                if s <= steps:
                    pts.append((s, float(row["value"])))
    return pts


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--steps", type=int, default=50000)
    ap.add_argument("--panel", nargs="+", action="append", required=True,
                    metavar=("TITLE", "RUN"), help="a panel: its title, then run directories")
    args = ap.parse_args()
    fig, axes = plt.subplots(1, len(args.panel), figsize=(4.2 * len(args.panel), 3.2),
                             sharey=True, squeeze=False)
    for ax, (title, *runs) in zip(axes[0], args.panel):
        for run in runs:
            pts = eval_curve(run, args.steps)
            if not pts:
                raise SystemExit(f"{run}: no charts/eval_return in log.csv")
            xs, ys = zip(*pts)
            line, = ax.plot(xs, ys, marker=".", label=os.path.basename(os.path.normpath(run)))
            ax.axhline(ys[0], color=line.get_color(), linestyle="--", linewidth=0.8)
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("environment step")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("evaluation return (plane)")
    fig.suptitle("SAC v1, 50k steps on the plane: deterministic evaluation return "
                 "(dashed: the first evaluation, the prior)", fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
