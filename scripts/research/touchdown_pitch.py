#!/usr/bin/env python3
"""MPTG alone's first jump for each main-point set: apex, distance and the trunk pitch at its
touchdown (rad), one episode on a VALIDATION seed (default 3000) with the recipes' reset noise
(`lunar-leap rollout --jumps 1`). Used to pick a push whose spin a learned landing can take.

    python3 scripts/research/touchdown_pitch.py SETS.toml ... [--seed 3000] [--bin target/release/lunar-leap] > pitch.csv
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

RESET = """time_limit = 170.0

[reset]
joint_noise = 0.01
attitude_noise = 0.01
angular_velocity_noise = 0.05
phase_window = 0.1
"""


def first_jump(binary, points, seed, work):
    """(apex m, distance m, pitch at touchdown rad) of the first jump, or None without one."""
    settings = os.path.join(work, "reset.toml")
    with open(settings, "w") as f:
        f.write(RESET)
    out = os.path.join(work, "roll")
    subprocess.run([binary, "rollout", "--task", "plane", "--jumps", "1", "--seed", str(seed),
                    "--main-points", points, "--settings", settings, "--out", out],
                   check=True, capture_output=True)
    with open(os.path.join(out, "metrics.json")) as f:
        jumps = json.load(f)["jumps"]
    if not jumps:
        return None
    j = jumps[0]
    with open(os.path.join(out, "trajectory.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    td = min(rows, key=lambda r: abs(float(r["t"]) - j["touchdown_t"]))
    return j["apex_height"], j["distance"], float(td["pitch"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("sets", nargs="+")
    ap.add_argument("--seed", type=int, default=3000)
    ap.add_argument("--bin", default="target/release/lunar-leap")
    a = ap.parse_args()
    w = csv.writer(sys.stdout)
    w.writerow(["set", "apex", "distance", "touchdown_pitch"])
    with tempfile.TemporaryDirectory() as work:
        for p in a.sets:
            name = os.path.basename(p).removesuffix(".toml")
            try:
                r = first_jump(a.bin, p, a.seed, work)
            except subprocess.CalledProcessError:  # the set's IK leaves a joint's range
                w.writerow([name, "refused", "", ""])
                continue
            if r is None:
                w.writerow([name, "no jump", "", ""])
            else:
                w.writerow([name, f"{r[0]:.4f}", f"{r[1]:.4f}", f"{r[2]:+.4f}"])


if __name__ == "__main__":
    main()
