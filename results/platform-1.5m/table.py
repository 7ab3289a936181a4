"""The rows of README.md's learned-controller table, from the eval JSONs:

  python3 results/platform-1.5m/table.py results/platform-1.5m/eval-*

Each folder holds `h{H}-k{K}.json` (`lunar-leap eval --settings h{H}-k{K}.toml`: box H m high,
pitch kick K rad/s; 10 episodes of 20 jumps on seeds 1000-1009). Per policy, box and kick: the
three checkpoints and the falls (of 10), jumps per episode, the apex and distance over every
jump made (mean ± population σ), MPTG alone on the same episodes, and the residual RMS in
flight / landing (rad).
"""
import json
import re
import sys
from pathlib import Path


def fmt(x, spec):
    return "—" if x is None else format(x, spec)


def counts(j):
    return f"{j['landed_on_platform']} / {j['jumped_off']} / {j['kept_jumping']} | {j['falls']}/10"


def row(name, h, k, d):
    j, m = d["jump"], d["mptg_only"]
    rms = d["residual_rms_by_stage_rad"]
    return (f"| {name} | {h} | {k} | {counts(j)} | {j['mean_jumps']:.1f} | "
            f"{fmt(j['mean_jump_height'], '.3f')} ± {fmt(j['jump_height_std'], '.3f')} | "
            f"{fmt(j['mean_jump_distance'], '.3f')} | {counts(m)} | {m['mean_jumps']:.1f} | "
            f"{fmt(m['mean_jump_height'], '.3f')} | {rms['flight']:.3f} / {rms['landing']:.3f} |")


def key(f):
    h, k = re.fullmatch(r"h([\d.]+)-k([\d.]+)", f.stem).groups()
    return (-float(h), float(k))


def main(folders):
    print("| policy (last) | box (m) | K (rad/s) | landed / jumped off / kept jumping | falls | jumps / ep "
          "| apex (m) | distance (m) | MPTG alone: landed / jumped off / kept jumping | falls | jumps / ep "
          "| apex (m) | residual RMS flight / landing (rad) |")
    print("|" + "---|" * 13)
    for folder in folders:
        for f in sorted(Path(folder).glob("h*-k*.json"), key=key):
            h, k = key(f)
            d = json.loads(f.read_text())["tasks"][0]
            print(row(Path(folder).name.removeprefix("eval-"), -h, k, d))


if __name__ == "__main__":
    main(sys.argv[1:])
