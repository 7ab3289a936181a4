"""The README's tables of results/ablations-height, from the committed eval JSONs:

  python3 results/ablations-height/table.py results/ablations-height/runs

Reads runs/<variant>/plane/seed<k>/metrics.json (K = 0, the study's eval) and, where present,
kick-0.05.json (the same test with a +-0.05 rad/s pitch kick at every lift-off). Per variant and
K: episodes that did 20 jumps without a fall (over seeds x 10 episodes, and per seed), then
mean +- half-width of the 95 % t-interval over seeds of each seed's jumps per episode, full jumps
(apex >= 5 m) per episode, apex and distance over every jump made, episode length and return.
A seed with no jump has no apex: it is left out of that mean (named in the cell).
MPTG alone: the 3m-drl runs' `mptg_only` on the same episodes.
"""

import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts", "research"))

from interval import mean_interval  # noqa: E402

VARIANTS = [
    ("3m-drl", "3M-DRL (PPO)"),
    ("baseline", "Baseline (PPO)"),
    ("no-mptg", "Without MPTG"),
    ("no-multistage", "Without multistage reward"),
]
FULL_JUMP_M = 5.0  # the prior's push reaches 6.05 m; the bounces after a nose-up landing 0.3-0.4 m
EPISODES = 10


def ci(values, digits):
    iv = mean_interval(values)
    if iv["mean"] is None:
        return "—"
    half = "" if iv["half_width"] is None else f" ± {iv['half_width']:.{digits}f}"
    gone = len(values) - iv["n"]
    return f"{iv['mean']:.{digits}f}{half}" + (f" ({gone} seed(s) no jump)" if gone else "")


def figures(task):
    """One seed's figures from its metrics' task entry (`jump` or `mptg_only` block)."""
    j, h = task["jump"], task["jump_heights"] or []
    return {
        "completed": j["completed"],
        "jumps": j["mean_jumps"],
        "full": sum(1 for x in h if x >= FULL_JUMP_M) / EPISODES,
        "apex": j["mean_jump_height"],
        "distance": j["mean_jump_distance"],
        "episode": task["mean_episode_s"],
        "return": task["mean_return"],
    }


def mptg_figures(task):
    m = task["mptg_only"]
    return {
        "completed": m["completed"],
        "jumps": m["mean_jumps"],
        "full": None,
        "apex": m["mean_jump_height"],
        "distance": m["mean_jump_distance"],
        "episode": task["mptg_only_mean_episode_s"],
        "return": task["mptg_only_mean_return"],
    }


def row(label, kick, seeds):
    """`seeds`: [(seed, figures)]."""
    done = sum(f["completed"] for _, f in seeds)
    per = ", ".join(str(f["completed"]) for _, f in seeds)
    col = lambda k, d: ci([f[k] for _, f in seeds], d)  # noqa: E731
    full = "—" if seeds[0][1]["full"] is None else col("full", 1)
    names = ",".join(str(s) for s, _ in seeds)
    return (
        f"| {label} | {kick} | {names} | {done}/{EPISODES * len(seeds)} ({per}) | {col('jumps', 1)} | "
        f"{full} | {col('apex', 3)} | {col('distance', 3)} | {col('episode', 1)} | "
        f"{col('return', 0)} |"
    )


def load(path):
    with open(path) as f:
        return json.load(f)["tasks"][0]


def main(runs):
    print(
        "| variant (last policy) | K (rad/s) | seeds | 20 jumps, no fall (per seed) | jumps / ep | "
        "≥ 5 m jumps / ep | apex, all jumps (m) | distance (m) | episode (s) | return |"
    )
    print("|" + "---|" * 10)
    for kick, name in (("0", "metrics.json"), ("0.05", "kick-0.05.json")):
        mptg = []
        for variant, label in VARIANTS:
            seeds = []
            for k in (0, 1, 2):
                path = os.path.join(runs, variant, "plane", f"seed{k}", name)
                if os.path.isfile(path):
                    task = load(path)
                    seeds.append((k, figures(task)))
                    if variant == "3m-drl":
                        mptg.append((k, mptg_figures(task)))
            if seeds:
                print(row(label, kick, seeds))
        if mptg:
            print(row("MPTG alone (same episodes)", kick, mptg))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "runs"))
