#!/usr/bin/env python3
"""Table of the SAC runs on the splayed prior (results/history/3m-drl-splay/): per run, the last and
the kept-best policy against MPTG alone on the same unseen episodes (eval --episodes 10 --jumps
20 --seed 1000), return per episode and per second of episode (episodes end at 20 jumps, so a
slower gait would collect more steps), apex, distance, falls, residual RMS.

    python3 scripts/research/splay_table.py results/history/3m-drl-splay > results/history/3m-drl-splay/table.md
"""
import json
import os
import sys


def row(name, which, m):
    t = m["tasks"][0]
    j, p = t["jump"], t["mptg_only"]
    ret, base = t["mean_return"], t["mptg_only_mean_return"]
    secs, base_secs = t["mean_episode_s"], t["mptg_only_mean_episode_s"]
    gain = 100.0 * (ret / secs) / (base / base_secs) - 100.0
    intact = j["episodes"] - j["falls"]
    return (f"| `{name}` | {which} ({m['trained_steps'] // 1000}k) | {intact}/{j['episodes']} | "
            f"{ret:.0f} | {base:.0f} | {gain:+.2f} % | {min(t['returns']):.0f} | "
            f"{j['mean_jump_height']:.3f} ({p['mean_jump_height']:.3f}) | "
            f"{j['mean_jump_distance']:.3f} ({p['mean_jump_distance']:.3f}) | "
            f"{t['residual_rms_rad']:.4f} |")


def main(root):
    print("| run | policy | intact | return | MPTG alone | per second vs MPTG | worst episode | "
          "apex, m (MPTG) | distance, m (MPTG) | residual RMS, rad |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name in sorted(os.listdir(root)):
        d = os.path.join(root, name)
        for which, f in (("last", "metrics.json"), ("best", "metrics_best.json")):
            path = os.path.join(d, f)
            if os.path.isfile(path):
                with open(path) as fh:
                    print(row(name, which, json.load(fh)))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/history/3m-drl-splay")
