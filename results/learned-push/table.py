"""The rows of README.md's result tables, from the eval JSONs:

  python3 results/learned-push/table.py results/learned-push/eval-*

Per run: the policy the declared rule selected on the validation seeds (3000-3009) and the last
one, on the test seeds 1000-1009 and 2000-2009 at K = 0, and the selected one at K = 0.05 rad/s:
episodes that finish 20 jumps with no fall (of 10), jumps per episode, full jumps (apex >= 5 m)
per episode, the mean apex and distance over every jump made, the return, MPTG alone (the same
prior, offset included) on the same episodes, and the residual RMS per stage (rad).
"""
import json
import sys
from pathlib import Path

CELLS = [
    ("selected", "selected-kick-0", "1000", "0"),
    ("selected", "selected-seeds2000-kick-0", "2000", "0"),
    ("selected", "selected-kick-0.05", "1000", "0.05"),
    ("last", "last-kick-0", "1000", "0"),
    ("last", "last-seeds2000-kick-0", "2000", "0"),
]


def fmt(x, spec):
    return "—" if x is None else format(x, spec)


def row(run, which, seeds, kick, d):
    j, h, m = d["jump"], d["jump_heights"] or [], d["mptg_only"]
    full = [x for x in h if x >= 5.0]
    r = d["residual_rms_by_stage_rad"]
    return (f"| {run} | {which} ({d['policy_step']}) | {seeds} | {kick} | {j['completed']}/10 | "
            f"{j['mean_jumps']:.1f} | {len(full) / 10:.1f} | "
            f"{fmt(j['mean_jump_height'], '.3f')} ± {fmt(j['jump_height_std'], '.3f')} | "
            f"{fmt(j['mean_jump_distance'], '.3f')} | {d['mean_return']:.0f} | "
            f"{m['completed']}/10, {m['mean_jumps']:.1f} | "
            f"{r['takeoff']:.3f} / {r['flight']:.2f} / {r['landing']:.2f} |")


def main(folders):
    print("| run | policy (step) | seeds | K (rad/s) | 20 jumps, no fall | jumps / ep | ≥ 5 m / ep "
          "| apex, all jumps (m) | distance (m) | return | MPTG alone: no fall, jumps / ep "
          "| residual RMS takeoff / flight / landing (rad) |")
    print("|" + "---|" * 12)
    for folder in folders:
        for which, stem, seeds, kick in CELLS:
            f = Path(folder) / f"{stem}.json"
            if f.exists():
                d = json.loads(f.read_text())["tasks"][0]
                print(row(Path(folder).name.removeprefix("eval-"), which, seeds, kick, d))


if __name__ == "__main__":
    main(sys.argv[1:])
