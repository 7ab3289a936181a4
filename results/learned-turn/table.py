"""The rows of README.md's result tables, from the test JSONs (`lunar-leap eval` metrics):

  python3 results/learned-turn/table.py results/learned-turn/*/test-*.json

Per policy: episodes finishing 20 jumps with no fall (of 10), jumps per episode (every flight
the counter counts, bounces included), full jumps (apex >= 5 m) per episode, their apex (mean
± population σ) and distance, MPTG alone on the same episodes, and the residual RMS in flight /
landing (rad).
"""
import json
import statistics
import sys
from pathlib import Path


def row(path):
    d = json.loads(Path(path).read_text())["tasks"][0]
    j, m = d["jump"], d["mptg_only"]
    pairs = [(h, x) for h, x in zip(d["jump_heights"] or [], d["jump_distances"] or []) if h >= 5.0]
    full = [h for h, _ in pairs]
    apex = f"{statistics.mean(full):.3f} ± {statistics.pstdev(full):.3f}" if full else "—"
    dist = f"{statistics.mean(x for _, x in pairs):.2f}" if pairs else "—"
    rms = d["residual_rms_by_stage_rad"]
    name = f"{Path(path).parent.name}/{Path(path).name}"
    return (f"| {name} | {d['policy_step']} | {j['completed']}/10 | {j['mean_jumps']:.1f} | "
            f"{len(full) / 10:.1f} | {apex} | {dist} | {m['completed']}/10, {m['mean_jumps']:.1f} | "
            f"{rms['flight']:.2f} / {rms['landing']:.2f} |")


def main(paths):
    print("| policy, test | step | 20 jumps, no fall | jumps / ep | full jumps / ep | full apex (m) "
          "| full distance (m) | MPTG alone | residual RMS flight / landing (rad) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for p in paths:
        print(row(p))


if __name__ == "__main__":
    main(sys.argv[1:])
