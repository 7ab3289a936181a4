"""Curves of results/learned-landing: training's evaluations against steps, per seed.

  python results/learned-landing/curves.py results/learned-landing   # writes curves.png

Reads each `r3-seedK/log.csv` (top row, `landing-r3.toml`) and `pen-seedK/log.csv` (bottom row,
`landing-r3-penalty.toml`) (training's own `charts/eval_return`, and `charts/eval_jumps`,
`charts/eval_apex` where the run logged them; 4 episodes on training's evaluation seeds from
2^40, with the training pitch kick ±0.15 rad/s, not the test seeds) and draws MPTG alone on the
same 4 episodes as a horizontal line (`mptg-alone-train-seeds.json`). Needs matplotlib.
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KEYS = [("charts/eval_return", "evaluation return"), ("charts/eval_jumps", "jumps per episode (of 20)"),
        ("charts/eval_apex", "mean apex of the jumps made (m)")]


def series(log):
    out = {k: ([], []) for k, _ in KEYS}
    with open(log) as f:
        for row in csv.DictReader(f):
            if row["key"] in out:
                out[row["key"]][0].append(int(row["step"]))
                out[row["key"]][1].append(float(row["value"]))
    return out


def main(folder):
    folder = Path(folder)
    base = json.loads((folder / "mptg-alone-train-seeds.json").read_text())
    groups = [("r3-seed*", "landing-r3 (no action penalty, 3M steps)"),
              ("pen-seed*", "landing-r3-penalty (action penalty 0.3, 2M steps)")]
    fig, grid = plt.subplots(len(groups), 3, figsize=(15, 4 * len(groups)), squeeze=False)
    for axes, (pattern, title) in zip(grid, groups):
        for i, run in enumerate(sorted(folder.glob(f"{pattern}/log.csv"))):
            s = series(run)
            seed = int(run.parent.name.split("seed")[1])
            for ax, (k, _) in zip(axes, KEYS):
                if s[k][0]:
                    ax.plot([x / 1e6 for x in s[k][0]], s[k][1], marker="o", color=f"C{seed}",
                            label=run.parent.name)
        for ax, (k, label), line in zip(axes, KEYS, ["mean_return", "mean_jumps", "mean_apex"]):
            ax.axhline(base[line], color="k", ls="--", label="MPTG alone (sustained-r3)")
            ax.set_xlabel("environment steps (M)")
            ax.set_title(f"{label}\n{title}", fontsize=9)
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=8)
    grid[0][1].text(0.02, 0.95, "r3-seed0 logged returns only", transform=grid[0][1].transAxes,
                    fontsize=8, va="top")
    fig.tight_layout()
    fig.savefig(folder / "curves.png", dpi=80)


if __name__ == "__main__":
    main(sys.argv[1])
