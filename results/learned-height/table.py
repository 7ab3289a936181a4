"""The rows of README.md's result table, from the eval JSONs:

  python3 results/learned-height/table.py results/learned-height/eval-*

Per policy and kick K: 20 jumps with no fall (of 10 episodes), jumps per episode (every
flight the jump counter counts, bounces included), full jumps (apex >= 5 m) per episode and
their mean apex, the mean apex and distance over every jump made, episode length, return,
MPTG alone on the same episodes, and the residual RMS in flight / landing (rad).
"""
import json
import sys
from pathlib import Path


def fmt(x, spec):
    return "—" if x is None else format(x, spec)


def row(name, kick, d):
    j, h, m = d["jump"], d["jump_heights"] or [], d["mptg_only"]
    full = [x for x in h if x >= 5.0]
    rms = d["residual_rms_by_stage_rad"]
    apex_full = f"{sum(full) / len(full):.3f}" if full else "—"
    return (f"| {name} | {kick} | {j['completed']}/10 | {j['mean_jumps']:.1f} | {len(full) / 10:.1f} | "
            f"{apex_full} | {fmt(j['mean_jump_height'], '.3f')} ± {fmt(j['jump_height_std'], '.3f')} | "
            f"{fmt(j['mean_jump_distance'], '.3f')} | {d['mean_episode_s']:.1f} | {d['mean_return']:.0f} | "
            f"{m['completed']}/10 | {m['mean_jumps']:.1f} | {rms['flight']:.2f} / {rms['landing']:.2f} |")


def main(folders):
    print("| policy (last) | K (rad/s) | 20 jumps, no fall | jumps / ep | ≥ 5 m / ep | apex of the ≥ 5 m jumps (m) "
          "| apex of all jumps (m) | distance (m) | episode (s) | return | MPTG alone: no fall | jumps / ep "
          "| residual RMS flight / landing (rad) |")
    print("|" + "---|" * 13)
    for folder in folders:
        files = sorted(Path(folder).glob("kick-*.json"), key=lambda f: float(f.stem.split("-", 1)[1]))
        for f in files:
            d = json.loads(f.read_text())["tasks"][0]
            print(row(Path(folder).name.removeprefix("eval-"), f.stem.split("-", 1)[1], d))


if __name__ == "__main__":
    main(sys.argv[1:])
