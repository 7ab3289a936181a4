#!/usr/bin/env python3
"""The open loop with the push turned backwards (issue 22, item 1): blend
results/open-loop-frontier/sustained-r3.toml (0) toward single-r2.toml (1) by ALPHA, turn the
push's end point (main point 3, index 2: the leg extended, the knee near its limit) about the
thigh frame's origin by THETA (rad, keeping its distance from the origin; negative moves the
foot backwards, so the push points further forward), and test MPTG alone with
`open_loop_frontier validate` (the recipes' reset noise, single push and 20 jumps, 10 episodes).

    python3 scripts/research/push_angle_sweep.py OUT [--alphas ...] [--thetas ...]
        [--merge EARLIER_OUT ...] [--frontier target/release/examples/open_loop_frontier]

    python3 scripts/research/push_angle_sweep.py --table SWEEP_DIR [SWEEP_DIR ...] > table.md

--table prints the grid (blend x turn) of the sweeps' validation figures as markdown.
--merge pools an earlier sweep's validated sets (its sweep.csv and sets/) with this one's before
the picks, so that a grid extended after a first sweep is picked over the union by the same rule.

Why (measured before this script, a hand probe on the headline's prior blend-0.1, unseen seeds
1000-1009): turning its push end by -0.08 rad keeps the first apex (6.034 m against 6.052 m),
moves the distance per jump from 2.99 to 4.25 m, and MPTG alone then lands 20 jumps in 10/10
episodes (blend-0.1 as it is: 0/10, one jump). The random search of open_loop_frontier moves x
and z of a point independently, so at the knee limit most of its steps along this direction are
refused.

Selection rule, declared in this file before the sweep ran: every (ALPHA, THETA) is validated on
the VALIDATION seeds 3000-3009 (FRONTIER_TEST_SEED=3000; disjoint from the search seeds 0-3 and
from the test seeds 1000-1009 and 2000-2009). A set whose IK leaves a joint's range is refused
and recorded as such. The sustained pick is the set with the highest mean apex over all its
jumps among those landing 20 jumps in 10/10 validation episodes (ties: the smaller |THETA|, then
the smaller ALPHA); the single-push pick is the set with the highest mean first apex among those
whose single push lands in 10/10. Each pick is then tested on 1000-1009 and 2000-2009, and only
those tests are reported as its figures.

Writes OUT/sets/a{ALPHA}_t{THETA}.toml and .val.json, OUT/sweep.csv (one row per set),
OUT/picks.json (the picks and their tests) and OUT/sustained.toml, OUT/single.toml.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blend_main_points import blend, to_toml  # noqa: E402

FRONTIER = "results/open-loop-frontier"
PUSH_END = 2
VALIDATION_SEED = 3000
TEST_SEEDS = (1000, 2000)
ALPHAS = [0.0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0]
THETAS = [0.0, -0.02, -0.04, -0.06, -0.08, -0.1, -0.12, -0.14, -0.16, -0.18, -0.2]


def turn_point(points, index, theta):
    """The main points with point `index` turned by `theta` (rad) about the thigh frame's
    origin at its own distance: x = r sin(phi), z = -r cos(phi), phi += theta (a new dict)."""
    if not 0 <= index < len(points["point"]):
        raise ValueError(f"main point index {index} out of range (0..{len(points['point'])})")
    out = dict(points, point=[dict(p) for p in points["point"]])
    p = out["point"][index]
    r, phi = math.hypot(p["x"], p["z"]), math.atan2(p["x"], -p["z"])
    p["x"], p["z"] = r * math.sin(phi + theta), -r * math.cos(phi + theta)
    return out


def validate(frontier, toml_path, json_path, seed):
    """`open_loop_frontier validate` on seeds seed..seed+9: the parsed JSON, or None (refused)."""
    env = dict(os.environ, FRONTIER_TEST_SEED=str(seed))
    if os.path.exists(json_path):
        os.remove(json_path)
    r = subprocess.run([frontier, "validate", toml_path, json_path], env=env, capture_output=True, text=True)
    if not os.path.exists(json_path):
        return None, (r.stderr.strip().splitlines() or ["no output"])[-1]
    with open(json_path) as f:
        return json.load(f), r.stdout.strip()


def pick(rows, protocol):
    """The declared rule: `sustained` or `single` (module doc); None when no set qualifies."""
    if protocol == "sustained":
        ok = [r for r in rows if r["sustained"] == 10]
        key = lambda r: (-r["apex"], abs(r["theta"]), r["alpha"])  # noqa: E731
    else:
        ok = [r for r in rows if r["single_landed"] == 10]
        key = lambda r: (-r["single_first_apex"], abs(r["theta"]), r["alpha"])  # noqa: E731
    return min(ok, key=key) if ok else None


def read_sweep(directory):
    """An earlier sweep's rows (sweep.csv), typed as this script writes them, with their `dir`."""
    ints, floats = ("single_landed", "sustained"), ("alpha", "theta", "single_first_apex",
                                                     "jumps_per_episode", "apex", "apex_std", "distance")
    rows = []
    with open(os.path.join(directory, "sweep.csv"), newline="") as f:
        for r in csv.DictReader(f):
            r["valid"] = r["valid"] == "True"
            for k in ints:
                r[k] = int(r[k]) if r.get(k) else None
            for k in floats:
                r[k] = float(r[k]) if r.get(k) else None
            r["dir"] = directory
            rows.append(r)
    return rows


def table(rows):
    """Markdown grid: a row per ALPHA, a column per THETA; a cell is `S apex` (20 jumps in 10/10),
    `n/10 apex` (fewer), `refused` (IK out of range); later sweeps' cells replace earlier ones."""
    cells = {(r["alpha"], r["theta"]): r for r in rows}
    alphas = sorted({a for a, _ in cells})
    thetas = sorted({t for _, t in cells}, reverse=True)
    out = ["| blend \\ turn (rad) | " + " | ".join(f"{t:g}" for t in thetas) + " |",
           "|---|" + "---|" * len(thetas)]
    for a in alphas:
        line = []
        for t in thetas:
            r = cells.get((a, t))
            if r is None:
                line.append("")
            elif not r["valid"]:
                line.append("refused")
            elif r["sustained"] == 10:
                line.append(f"**S {r['apex']:.3f}**")
            else:
                line.append(f"{r['sustained']}/10, {r['jumps_per_episode']:.1f} j, {r['apex']:.2f}")
        out.append(f"| {a:g} | " + " | ".join(line) + " |")
    return "\n".join(out)


def load(path):
    with open(path, "rb") as f:
        return tomllib.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", nargs="?")
    ap.add_argument("--table", nargs="+", metavar="SWEEP_DIR", help="print the grid of these sweeps and exit")
    ap.add_argument("--alphas", type=float, nargs="+", default=ALPHAS)
    ap.add_argument("--thetas", type=float, nargs="+", default=THETAS)
    ap.add_argument("--merge", nargs="*", default=[], help="earlier sweep directories to pool")
    ap.add_argument("--frontier", default="target/release/examples/open_loop_frontier")
    a = ap.parse_args()
    if a.table:
        print(table([r for d in a.table for r in read_sweep(d)]))
        return
    if not a.out:
        ap.error("OUT is needed unless --table")
    sets = os.path.join(a.out, "sets")
    os.makedirs(sets, exist_ok=True)
    base_a, base_b = load(f"{FRONTIER}/sustained-r3.toml"), load(f"{FRONTIER}/single-r2.toml")
    rows = []
    for alpha in a.alphas:
        for theta in a.thetas:
            name = f"a{alpha:g}_t{theta:g}"
            pts = turn_point(blend(base_a, base_b, alpha), PUSH_END, theta)
            header = (f"push_angle_sweep: blend {alpha:g} of {FRONTIER}/sustained-r3.toml -> single-r2.toml, "
                      f"main point {PUSH_END + 1} turned by {theta:g} rad about the thigh frame's origin")
            tp = os.path.join(sets, name + ".toml")
            with open(tp, "w") as f:
                f.write(to_toml(pts, header))
            v, line = validate(a.frontier, tp, os.path.join(sets, name + ".val.json"), VALIDATION_SEED)
            row = {"name": name, "alpha": alpha, "theta": theta, "valid": v is not None, "dir": a.out}
            if v:
                row.update(single_landed=v["single_landed"], single_first_apex=v["single_first_apex"]["mean"],
                           sustained=v["sustained"], jumps_per_episode=v["jumps_per_episode"],
                           apex=v["apex"]["mean"], apex_std=v["apex"]["std"], distance=v["distance"]["mean"])
            rows.append(row)
            print(f"{name}: {line}", flush=True)
    fields = ["name", "alpha", "theta", "valid", "single_landed", "single_first_apex", "sustained",
              "jumps_per_episode", "apex", "apex_std", "distance"]
    with open(os.path.join(a.out, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    valid = [r for r in rows if r["valid"]] + [r for d in a.merge for r in read_sweep(d) if r["valid"]]
    picks = {"rule": "module doc of scripts/research/push_angle_sweep.py", "validation_seed": VALIDATION_SEED}
    for protocol in ("sustained", "single"):
        r = pick(valid, protocol)
        if r is None:
            picks[protocol] = None
            continue
        src = os.path.join(r["dir"], "sets", r["name"] + ".toml")
        dst = os.path.join(a.out, protocol + ".toml")
        with open(src) as f, open(dst, "w") as g:
            g.write(f.read())
        tests = {}
        for seed in TEST_SEEDS:
            v, line = validate(a.frontier, dst, os.path.join(a.out, f"{protocol}.test{seed}.json"), seed)
            tests[str(seed)] = v
            print(f"{protocol} pick {r['name']}, test seeds {seed}: {line}", flush=True)
        picks[protocol] = {"set": os.path.join(r["dir"], "sets", r["name"] + ".toml"), "validation": r,
                           "tests": tests}
    with open(os.path.join(a.out, "picks.json"), "w") as f:
        json.dump(picks, f, indent=2)


if __name__ == "__main__":
    main()
