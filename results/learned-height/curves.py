"""Curves of results/learned-height: training's evaluations against steps, per seed.

  python results/learned-height/curves.py results/learned-height   # writes curves.png

One row per recipe folder group (`b0.1L-seed*`: height-blend-0.1.toml to 2M and its
continuation height-blend-0.1-long.toml to 4M, one log; `b0.1s-seed*`: its
landing-stance variant, `b0.2-seed*`: height-blend-0.2.toml from scratch, `b0.2c-seed*`: the
curriculum height-blend-0.2-from-0.1.toml, whose steps continue its source's 2M). Each panel
reads the run's own `charts/eval_return`, `charts/eval_jumps`, `charts/eval_apex` (4 episodes
on training's evaluation seeds from 2^40, kick +-0.05 rad/s, 170 s, not the test seeds) and
draws MPTG alone on the same 4 episodes as horizontal lines (`mptg-alone-train-seeds.json`):
the row's own prior (dashed) and the best sustained open loop, blend-0.02 (dotted). Needs
matplotlib.
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KEYS = [("charts/eval_return", "evaluation return", "mean_return"),
        ("charts/eval_jumps", "jumps per episode (20 at most in the test; 170 s here)", "mean_jumps"),
        ("charts/eval_apex", "mean apex of the jumps made (m)", "mean_apex")]
GROUPS = [("b0.1L-seed*", "height-blend-0.1 (6.05 m push): 2M, continued to 4M (-long)", "blend-0.1", 0),
          ("b0.1s-seed*", "height-blend-0.1-stance (+-0.1 rad in the landing's stance)", "blend-0.1", 0),
          ("b0.2-seed*", "height-blend-0.2 from scratch (6.18 m push)", "blend-0.2", 0),
          ("b0.2c-seed*", "height-blend-0.2-from-0.1 (curriculum: starts at its source's 2M)", "blend-0.2", 2_000_896)]


def series(log):
    out = {k: ([], []) for k, _, _ in KEYS}
    with open(log) as f:
        for row in csv.DictReader(f):
            if row["key"] in out:
                out[row["key"]][0].append(int(row["step"]))
                out[row["key"]][1].append(float(row["value"]))
    return out


def main(folder):
    folder = Path(folder)
    base = json.loads((folder / "mptg-alone-train-seeds.json").read_text())
    groups = [g for g in GROUPS if list(folder.glob(f"{g[0]}/log.csv"))]
    fig, grid = plt.subplots(len(groups), 3, figsize=(15, 3.6 * len(groups)), squeeze=False)
    for axes, (pattern, title, prior, offset) in zip(grid, groups):
        for run in sorted(folder.glob(f"{pattern}/log.csv")):
            s = series(run)
            seed = int(run.parent.name.split("seed")[1])
            for ax, (k, _, _) in zip(axes, KEYS):
                if s[k][0]:
                    ax.plot([(x + offset) / 1e6 for x in s[k][0]], s[k][1], marker="o", ms=3,
                            color=f"C{seed}", label=run.parent.name)
        for ax, (k, label, line) in zip(axes, KEYS):
            ax.axhline(base[prior][line], color="k", ls="--", label=f"MPTG alone ({prior})")
            ax.axhline(base["blend-0.02"][line], color="k", ls=":", label="MPTG alone (blend-0.02)")
            ax.set_xlabel("environment steps (millions)")
            ax.set_ylabel(label, fontsize=8)
            ax.set_title(title, fontsize=9)
        axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(folder / "curves.png", dpi=100)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/learned-height")
