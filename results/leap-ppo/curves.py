"""Curves of results/leap-ppo: evaluation return, apex per jump and jumps per episode vs steps.

  python results/leap-ppo/curves.py extract /work/runs-leap/snap > results/leap-ppo/curves.csv
  python results/leap-ppo/curves.py plot results/leap-ppo          # writes curves.png

`extract` reads the snapshot evaluations (`eval --episodes 3 --jumps 20` of each 100k-step
policy, training's evaluation seeds from 2^40, not the test seeds 1000–1009). `plot` draws them
with each seed's `charts/eval_return` from log.csv and the open-loop lines (matplotlib).
"""
import csv
import json
import sys
from pathlib import Path

SUSTAINED_APEX = 5.922  # MPTG alone, sustained-r3.toml, 20 jumps, 10/10 (open-loop frontier)
SUSTAINED_RETURN = 12709.1  # the same 10 episodes' mean return (README: rollout command)
TARGET_APEX = 6.51  # +10 % over the sustained open loop


def extract(snap_dir):
    w = csv.writer(sys.stdout)
    w.writerow(["seed", "step", "mean_return", "mean_jumps", "mean_apex", "completed",
                "mptg_mean_return", "mptg_mean_jumps", "mptg_mean_apex"])
    rows = []
    for d in Path(snap_dir).iterdir():
        m = d / "eval" / "metrics.json"
        if not m.exists():
            continue
        t = json.loads(m.read_text())["tasks"][0]
        seed = int(d.name.split("-")[0].removeprefix("seed"))
        j, b = t["jump"], t["mptg_only"]
        rows.append([seed, t["policy_step"], t["mean_return"], j["mean_jumps"],
                     j["mean_jump_height"], j["completed"], t["mptg_only_mean_return"],
                     b["mean_jumps"], b["mean_jump_height"]])
    for r in sorted(rows):
        w.writerow(r)


def eval_returns(log):
    pts = []
    with open(log) as f:
        for r in csv.reader(f):
            if len(r) == 4 and r[2] == "charts/eval_return":
                pts.append((int(r[0]), float(r[3])))
    return pts


def plot(folder):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    folder = Path(folder)
    rows = list(csv.DictReader(open(folder / "curves.csv")))
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    for seed, colour in [(0, "tab:blue"), (1, "tab:orange")]:
        rs = [r for r in rows if int(r["seed"]) == seed]
        steps = [int(r["step"]) / 1e6 for r in rs]
        ax[0].plot(steps, [float(r["mean_return"]) for r in rs], "o-", color=colour,
                   label=f"seed {seed}, snapshot eval (3 ep.)")
        log = folder / f"seed{seed}" / "log.csv"
        if log.exists():
            pts = eval_returns(log)
            ax[0].plot([p[0] / 1e6 for p in pts], [p[1] for p in pts], "x--", color=colour,
                       alpha=0.6, label=f"seed {seed}, charts/eval_return (3 ep.)")
        ax[1].plot(steps, [float(r["mean_apex"]) for r in rs], "o-", color=colour,
                   label=f"seed {seed}")
        ax[2].plot(steps, [float(r["mean_jumps"]) for r in rs], "o-", color=colour,
                   label=f"seed {seed}")
    prior = [r for r in rows if int(r["seed"]) == 0][:1]
    if prior:
        p = prior[0]
        ax[0].axhline(float(p["mptg_mean_return"]), color="grey", ls=":",
                      label="push prior alone (single-r2)")
        ax[1].axhline(float(p["mptg_mean_apex"]), color="grey", ls=":",
                      label="push prior alone (single-r2)")
        ax[2].axhline(float(p["mptg_mean_jumps"]), color="grey", ls=":",
                      label="push prior alone (single-r2)")
    ax[0].axhline(SUSTAINED_RETURN, color="k", ls="-.", label="sustained open loop (r3), 20 jumps")
    ax[1].axhline(SUSTAINED_APEX, color="k", ls="-.", label="sustained open loop 5.922 m")
    ax[1].axhline(TARGET_APEX, color="tab:red", ls="--", label="target 6.51 m sustained")
    ax[2].axhline(20, color="k", ls="-.", label="20 jumps")
    titles = ["evaluation return", "mean apex of the jumps made, up to the fall (m)", "jumps per episode (of 20)"]
    for a, t in zip(ax, titles):
        a.set_xlabel("environment steps (M)")
        a.set_title(t)
        a.legend(fontsize=7)
        a.grid(alpha=0.3)
    ax[0].set_yscale("log")
    fig.suptitle("PPO residual on the 6.74 m push (training's evaluation seeds)")
    fig.tight_layout()
    fig.savefig(folder / "curves.png", dpi=110)


if __name__ == "__main__":
    {"extract": extract, "plot": plot}[sys.argv[1]](sys.argv[2])
