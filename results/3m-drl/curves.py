"""The headline's plane chain, its four stages end to end: training's evaluations against steps.

  python3 results/3m-drl/curves.py results/3m-drl/curves.png

Per seed K: stages 1-2 are results/learned-height/b0.1L-seedK (height-blend-0.1 to 2M,
continued to 4M), stage 3 results/learned-height/b0.1S-seedK (the rebound penalty, 2M more from
the 4M learner), stage 4 results/learned-sustain/land0.25-seedK (1M more, the sustained open
loop, a quarter of the landing bound). Each stage's `log.csv` counts from its own start; the
stages are placed end to end. Every point is training's own evaluation (4 episodes on seeds
from 2^40, the +-0.05 rad/s kick, 170 s, no jump cap), not a test. Horizontal lines: MPTG
alone on the same 4 episodes, for each prior (results/learned-height/mptg-alone-train-seeds.json,
blend-0.1, stages 1-3; mptg-alone-train-seeds.json here, the sustained open loop, stage 4).
Needs matplotlib.
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
STAGES = [("results/learned-height/b0.1L-seed{k}", "stages 1-2: 6.05 m push"),
          ("results/learned-height/b0.1S-seed{k}", "stage 3: + rebound penalty"),
          ("results/learned-sustain/land0.25-seed{k}", "stage 4: sustained open loop, landing x0.25")]
KEYS = [("charts/eval_return", "evaluation return", "mean_return"),
        ("charts/eval_jumps", "jumps per episode (170 s)", "mean_jumps"),
        ("charts/eval_apex", "mean apex of the jumps made (m)", "mean_apex")]


def series(log):
    """{key: (steps, values)} of one run's log.csv, and its last step."""
    out, last = {k: ([], []) for k, _, _ in KEYS}, 0
    with open(log) as f:
        for row in csv.DictReader(f):
            last = max(last, int(row["step"]))
            if row["key"] in out:
                out[row["key"]][0].append(int(row["step"]))
                out[row["key"]][1].append(float(row["value"]))
    return out, last


def chain(k):
    """The seed's stages end to end: {key: (steps, values)} and the stage starts."""
    out, offset, starts = {key: ([], []) for key, _, _ in KEYS}, 0, []
    for pattern, _ in STAGES:
        s, last = series(ROOT / pattern.format(k=k) / "log.csv")
        starts.append(offset)
        for key in out:
            out[key][0].extend(offset + x for x in s[key][0])
            out[key][1].extend(s[key][1])
        offset += last
    return out, starts + [offset]


def main(out):
    old = json.loads((ROOT / "results/learned-height/mptg-alone-train-seeds.json").read_text())["blend-0.1"]
    new = json.loads((ROOT / "results/3m-drl/mptg-alone-train-seeds.json").read_text())["sustained"]
    fig, axes = plt.subplots(len(KEYS), 1, figsize=(11, 9), sharex=True)
    bounds = None
    for k in range(3):
        data, bounds = chain(k)
        for ax, (key, _, _) in zip(axes, KEYS):
            ax.plot(*data[key], marker=".", label=f"seed {k}")
    for ax, (_, label, field) in zip(axes, KEYS):
        ax.set_ylabel(label)
        ax.hlines(old[field], 0, bounds[2], colors="grey", linestyles="dashed",
                  label="MPTG alone, blend-0.1 (stages 1-3)")
        ax.hlines(new[field], bounds[2], bounds[3], colors="black", linestyles="dotted",
                  label="MPTG alone, sustained open loop (stage 4)")
        for b in bounds[1:-1]:
            ax.axvline(b, color="#bbbbbb", linewidth=0.8)
    axes[0].legend(fontsize=8, loc="lower right")
    axes[0].set_title("The headline's plane chain: training's evaluations (4 kicked episodes), stages end to end")
    axes[-1].set_xlabel("environment steps (stages 1-2 | 3 | 4)")
    fig.tight_layout()
    fig.savefig(out, dpi=90)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "curves.png")
