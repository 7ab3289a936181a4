#!/usr/bin/env python3
"""The open loop with a damped landing and a levelled push (issue 22, item 1): MPTG alone on a
blend of results/open-loop-frontier/sustained-r3.toml (0) toward single-r2.toml (1) by ALPHA,
with the PD's derivative gain KD on every joint (the recipes' is 6 N·m·s/rad) and an open-loop
offset DELTA (rad) on both front thighs in every takeoff (`takeoff_offset`), tested with
`lunar-leap rollout` (the recipes' reset noise, 10 episodes of 20 jumps, 170 s).

    python3 scripts/research/damped_push_sweep.py OUT [--alphas ...] [--kds ...] [--deltas ...]
        [--bin target/release/lunar-leap]

    python3 scripts/research/damped_push_sweep.py --table SWEEP_DIR > table.md

Why (measured before this script, example `stride_feedback`, validation seeds 3000-3003;
results/learned-push/stride_feedback-blend-0.8.md): on blend 0.8 with DELTA = -0.075 the
6.75 m push touches down level, then the robot rebounds 0.3 m and the bounce falls (9 of 10
episodes at KD 6). A hand probe at KD 8-10 removed the rebound, and KD 10 with DELTA -0.095 made
20 jumps at 6.61 m in 4 of 4 episodes.

Selection rule, declared in this file before the sweep ran: every (ALPHA, KD, DELTA) is run on
the VALIDATION seeds 3000-3009 (disjoint from the test seeds 1000-1009 and 2000-2009). A set
the environment refuses (an IK target out of range) is recorded as refused. The pick is the set
with the highest mean apex over all its jumps among those landing 20 jumps in 10/10 validation
episodes (ties: KD nearer the recipes' 6, then the smaller |DELTA|, then the smaller ALPHA).
The pick is then tested on 1000-1009 and 2000-2009 (no kick), and on 1000-1009 with the
training's pitch kick (+-0.05 rad/s at each lift-off); only those tests are reported as its
figures.

Writes OUT/sets/NAME.toml (main points) and NAME.settings.toml, OUT/runs/NAME/ (rollout's
output), OUT/sweep.csv, OUT/pick.json, and the pick as OUT/pick.toml + OUT/pick.settings.toml.
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blend_main_points import blend, to_toml  # noqa: E402
from push_angle_sweep import load  # noqa: E402

FRONTIER = "results/open-loop-frontier"
RECIPE_KD = 6.0
KP = 105.0
FRONT_THIGHS = (1, 4)
VALIDATION_SEED = 3000
TEST_SEEDS = (1000, 2000)
KICK = 0.05
EPISODES = 10
JUMPS = 20
TIME_LIMIT = 170.0
ALPHAS = [0.6, 0.8, 1.0]
KDS = [6.0, 8.0, 9.0, 10.0, 11.0, 12.0, 14.0]
DELTAS = [-0.06, -0.07, -0.08, -0.085, -0.09, -0.095, -0.1, -0.105, -0.11, -0.12]
FIELDS = ["name", "alpha", "kd", "delta", "valid", "sustained", "jumps_per_episode", "apex",
          "apex_std", "distance"]


def name_of(alpha, kd, delta):
    return f"a{alpha:g}_kd{kd:g}_d{delta:g}"


def settings_toml(kd, delta, kick=0.0):
    """The rollout settings of one set: the recipes' reset noise, KD on every joint (KP kept),
    DELTA on both front thighs in the takeoff stage, and an optional lift-off pitch kick."""
    if not (kd >= 0.0 and abs(delta) < 0.5):
        raise ValueError(f"kd must be >= 0 and |delta| < 0.5 rad, got kd {kd}, delta {delta}")
    offset = [0.0] * 12
    for j in FRONT_THIGHS:
        offset[j] = delta
    lines = [
        f"# damped_push_sweep: kd {kd:g}, front-thigh takeoff offset {delta:g} rad",
        f"time_limit = {TIME_LIMIT}",
        "takeoff_offset = [" + ", ".join(f"{v:g}" for v in offset) + "]",
        "[reset]",
        "joint_noise = 0.01",
        "attitude_noise = 0.01",
        "angular_velocity_noise = 0.05",
        "phase_window = 0.1",
        "[randomisation]",
        f"pitch_kick = {kick:g}",
        "[sim.actuation]",
        f"kp = {KP:g}",
        f"kd = {kd:g}",
        f'gains = [{{ joint = "*_hip_joint", kp = {KP:g}, kd = {kd:g} }}]',
    ]
    return "\n".join(lines) + "\n"


def summarise(metrics):
    """rollout's metrics.json → episodes with JUMPS jumps and no fall, jumps per episode, and the
    apex (mean, population σ) and distance over all jumps."""
    t = metrics["trials"]
    per = t["per_trial"]
    return {
        "sustained": sum(1 for p in per if p["jumps"] >= JUMPS and not p["fell"]),
        "jumps_per_episode": sum(p["jumps"] for p in per) / len(per),
        "apex": t["apex"]["mean"],
        "apex_std": t["apex"]["std"],
        "distance": t["distance"]["mean"],
    }


def run(binary, points, settings, seed, out):
    """`lunar-leap rollout` of MPTG alone: the summary, or None with the error's last line."""
    if os.path.exists(out):
        shutil.rmtree(out)
    r = subprocess.run([binary, "rollout", "--task", "plane", "--settings", settings, "--main-points", points,
                        "--seed", str(seed), "--trials", str(EPISODES), "--jumps", str(JUMPS), "--out", out],
                       capture_output=True, text=True)
    path = os.path.join(out, "metrics.json")
    if r.returncode != 0 or not os.path.exists(path):
        return None, (r.stderr.strip().splitlines() or ["no output"])[-1]
    with open(path) as f:
        return summarise(json.load(f)), "ok"


def pick(rows):
    """The declared rule (module doc); None when no set lands 20 jumps in 10/10."""
    ok = [r for r in rows if r["valid"] and r["sustained"] == EPISODES]
    key = lambda r: (-r["apex"], abs(r["kd"] - RECIPE_KD), abs(r["delta"]), r["alpha"])  # noqa: E731
    return min(ok, key=key) if ok else None


def read_sweep(directory):
    """A sweep's rows (sweep.csv), typed as this script writes them."""
    rows = []
    with open(os.path.join(directory, "sweep.csv"), newline="") as f:
        for r in csv.DictReader(f):
            r["valid"] = r["valid"] == "True"
            r["sustained"] = int(r["sustained"]) if r["sustained"] else None
            for k in ("alpha", "kd", "delta", "jumps_per_episode", "apex", "apex_std", "distance"):
                r[k] = float(r[k]) if r.get(k) else None
            rows.append(r)
    return rows


def table(rows):
    """Markdown: per ALPHA a grid, a row per KD, a column per DELTA; a cell is `**S apex**`
    (20 jumps in 10/10), `n/10, jumps per episode` (fewer) or `refused`."""
    out = []
    for alpha in sorted({r["alpha"] for r in rows}):
        cells = {(r["kd"], r["delta"]): r for r in rows if r["alpha"] == alpha}
        deltas = sorted({d for _, d in cells}, reverse=True)
        out += [f"blend {alpha:g}:", "", "| KD \\ front-thigh offset (rad) | " +
                " | ".join(f"{d:g}" for d in deltas) + " |", "|---|" + "---|" * len(deltas)]
        for kd in sorted({k for k, _ in cells}):
            line = []
            for d in deltas:
                r = cells.get((kd, d))
                if r is None:
                    line.append("")
                elif not r["valid"]:
                    line.append("refused")
                elif r["sustained"] == EPISODES:
                    line.append(f"**S {r['apex']:.3f}**")
                else:
                    line.append(f"{r['sustained']}/10, {r['jumps_per_episode']:.1f} j")
            out.append(f"| {kd:g} | " + " | ".join(line) + " |")
        out.append("")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", nargs="?")
    ap.add_argument("--table", metavar="SWEEP_DIR", help="print the grids of this sweep and exit")
    ap.add_argument("--alphas", type=float, nargs="+", default=ALPHAS)
    ap.add_argument("--kds", type=float, nargs="+", default=KDS)
    ap.add_argument("--deltas", type=float, nargs="+", default=DELTAS)
    ap.add_argument("--bin", default="target/release/lunar-leap")
    a = ap.parse_args()
    if a.table:
        print(table(read_sweep(a.table)))
        return
    if not a.out:
        ap.error("OUT is needed unless --table")
    sets, runs = os.path.join(a.out, "sets"), os.path.join(a.out, "runs")
    os.makedirs(sets, exist_ok=True)
    base_a, base_b = load(f"{FRONTIER}/sustained-r3.toml"), load(f"{FRONTIER}/single-r2.toml")
    rows = []
    for alpha in a.alphas:
        pts = os.path.join(sets, f"a{alpha:g}.toml")
        with open(pts, "w") as f:
            f.write(to_toml(blend(base_a, base_b, alpha),
                            f"damped_push_sweep: blend {alpha:g} of {FRONTIER}/sustained-r3.toml -> single-r2.toml"))
        for kd in a.kds:
            for delta in a.deltas:
                name = name_of(alpha, kd, delta)
                st = os.path.join(sets, name + ".settings.toml")
                with open(st, "w") as f:
                    f.write(settings_toml(kd, delta))
                v, line = run(a.bin, pts, st, VALIDATION_SEED, os.path.join(runs, name))
                row = {"name": name, "alpha": alpha, "kd": kd, "delta": delta, "valid": v is not None}
                row.update(v or {})
                rows.append(row)
                print(f"{name}: {v if v else line}", flush=True)
                with open(os.path.join(a.out, "sweep.csv"), "w", newline="") as f:
                    w = csv.DictWriter(f, fieldnames=FIELDS, extrasaction="ignore")
                    w.writeheader()
                    w.writerows(rows)
    r = pick(rows)
    result = {"rule": "module doc of scripts/research/damped_push_sweep.py", "validation_seed": VALIDATION_SEED,
              "pick": r}
    if r is not None:
        pts, st = os.path.join(a.out, "pick.toml"), os.path.join(a.out, "pick.settings.toml")
        shutil.copy(os.path.join(sets, f"a{r['alpha']:g}.toml"), pts)
        shutil.copy(os.path.join(sets, r["name"] + ".settings.toml"), st)
        kicked = os.path.join(a.out, "pick.kick.settings.toml")
        with open(kicked, "w") as f:
            f.write(settings_toml(r["kd"], r["delta"], KICK))
        tests = {}
        for seed in TEST_SEEDS:
            tests[str(seed)], _ = run(a.bin, pts, st, seed, os.path.join(a.out, f"test-{seed}"))
        tests[f"1000-kick-{KICK:g}"], _ = run(a.bin, pts, kicked, 1000, os.path.join(a.out, "test-1000-kick"))
        result["tests"] = tests
        print(f"pick {r['name']}: {json.dumps(tests)}", flush=True)
    with open(os.path.join(a.out, "pick.json"), "w") as f:
        json.dump(result, f, indent=2)


if __name__ == "__main__":
    main()
