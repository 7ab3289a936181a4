#!/usr/bin/env python3
"""The randomisation study's table (issue 26, item 3): which randomisation buys what, per engine.

Reads a `results/transfer/randomisation`-shaped folder:
  grid/NAME-{pybullet,mujoco-sd,mujoco-elliptic}.json   the transfer harness's cells
  ours/NAME[-nominal]/kick-K.json                        our engine's `eval --settings` metrics
for NAME = RECIPE-seedK, and prints, per engine row and recipe column, the episodes (of 10)
that finish 20 jumps on each seed ("a / b / c") and their sum over the seeds, under our fall
rule with the plain rule in brackets where it differs. In ours, a run trained with contact,
friction or delay randomisation is read without it (the `-nominal` folder) when that exists.

    python3 scripts/research/randomisation_study.py results/transfer/randomisation \
        --recipes kick contact friction delay rand --seeds 0 1 2
"""
import argparse
import json
import os

ENGINES = [("pybullet", "pybullet"), ("mujoco-default", "mujoco-sd"),
           ("mujoco-elliptic", "mujoco-elliptic"), ("mujoco-stiff", "mujoco-sd")]
KICKS = ["0", "0.1", "0.2"]


def engine_cell(root, name, engine, group):
    """(survived under our rule, survived under the plain rule, episodes) or None."""
    path = os.path.join(root, "grid", f"{name}-{group}.json")
    if not os.path.exists(path):
        return None
    for cell in json.load(open(path))["cells"]:
        if cell["engine"] == engine:
            s = cell["summary"]
            return s["survived_ours"], s["survived_plain"], s["episodes"]
    return None


def ours_cell(root, name, kick):
    """(20-jump episodes, episodes) of our engine's eval at `kick`, or None."""
    for d in (f"{name}-nominal", name):
        path = os.path.join(root, "ours", d, f"kick-{kick}.json")
        if os.path.exists(path):
            task = json.load(open(path))["tasks"][0]
            return task["jump"]["completed"], len(task["returns"])
    return None


def fmt(cells):
    """'a / b / c (sum)' over seeds; '—' for a missing cell; plain rule in brackets."""
    parts, ours_sum, plain_sum, n = [], 0, 0, 0
    for c in cells:
        if c is None:
            parts.append("—")
            continue
        ours, plain = c[0], c[1]
        ours_sum, plain_sum, n = ours_sum + ours, plain_sum + plain, n + c[2]
        parts.append(f"{ours}" if plain == ours else f"{ours} ({plain})")
    total = f"{ours_sum}" if plain_sum == ours_sum else f"{ours_sum} ({plain_sum})"
    return " / ".join(parts) + (f" = **{total}** of {n}" if n else "")


def table(root, recipes, seeds):
    head = "| engine | " + " | ".join(recipes) + " |"
    lines = [head, "|---|" + "---|" * len(recipes)]
    for kick in KICKS:
        row = []
        for r in recipes:
            cells = []
            for s in seeds:
                c = ours_cell(root, f"{r}-seed{s}", kick)
                cells.append(None if c is None else (c[0], c[0], c[1]))
            row.append(fmt(cells))
        lines.append(f"| ours, kick ±{kick} rad/s | " + " | ".join(row) + " |")
    for engine, group in ENGINES:
        row = [fmt([engine_cell(root, f"{r}-seed{s}", engine, group) for s in seeds])
               for r in recipes]
        lines.append(f"| {engine} | " + " | ".join(row) + " |")
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("root")
    p.add_argument("--recipes", nargs="+", default=["kick", "contact", "friction", "delay", "rand"])
    p.add_argument("--seeds", nargs="+", default=["0", "1", "2"])
    a = p.parse_args()
    print(table(a.root, a.recipes, a.seeds), end="")


if __name__ == "__main__":
    main()
