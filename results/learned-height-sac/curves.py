"""Training's evaluation curves (4 episodes of 170 s on the default evaluation seeds, every
`eval_every` steps) of SAC and PPO runs side by side, as markdown:

  python3 results/learned-height-sac/curves.py results/learned-height-sac/seed0 ... \
      --ppo results/learned-height/b0.1-seed0 ...

One row per run: the mean evaluation return (and jumps per episode, bounces included) at each
step of the union of their evaluation steps, rounded to the nearest 50k ("—": none there).
"""
import argparse
import csv
from pathlib import Path


def evals(run):
    """{step rounded to 50k: (return, jumps)} from a run's log.csv."""
    ret, jumps = {}, {}
    with open(Path(run) / "log.csv", newline="") as f:
        for r in csv.DictReader(f):
            if r["key"] == "charts/eval_return":
                ret[int(r["step"])] = float(r["value"])
            elif r["key"] == "charts/eval_jumps":
                jumps[int(r["step"])] = float(r["value"])
    return {round(s / 50000) * 50000: (v, jumps.get(s)) for s, v in ret.items()}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sac", nargs="+")
    ap.add_argument("--ppo", nargs="*", default=[])
    a = ap.parse_args()
    runs = [("SAC v1", r) for r in a.sac] + [("PPO", r) for r in a.ppo]
    curves = [(kind, r, evals(r)) for kind, r in runs]
    steps = sorted({s for _, _, c in curves for s in c if s <= 1_000_000})
    print("| run | " + " | ".join(f"{s // 1000}k" for s in steps) + " |")
    print("|---|" + "---|" * len(steps))
    for kind, r, c in curves:
        cells = [f"{c[s][0]:.0f} ({c[s][1]:g})" if s in c else "—" for s in steps]
        print(f"| {kind} `{Path(r).name}` | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
