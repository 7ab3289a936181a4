#!/usr/bin/env python3
"""How far the trunk turns in each jump, from a `lunar-leap rollout` trajectory.csv (columns
t, stage, roll, pitch, yaw; ZYX Euler angles, pitch > 0 nose down).

    python3 scripts/research/trunk_turns.py runs/rollout/trajectory.csv

ZYX pitch stays within ±90°: past the vertical, roll and yaw flip by π and pitch comes back. So
the trunk's attitude in the plane of the jump is read from its x axis instead, unwrapped from
row to row: its angle above the horizontal (nose up positive, degrees), and whether the trunk
has gone over. Per jump (from lift-off, the first `flight` row, to the next `recovery` row):
the largest nose-up and nose-down angle reached, and the net turn. The total is in turns (360°).
A net turn near 360° per jump is a backward somersault.
"""
import csv
import math
import sys


def nose_up(roll, pitch, yaw):
    """The trunk x axis's angle above the horizontal, toward the world's +x (rad): 0 level,
    π/2 nose straight up, π upside down facing back. Roll does not move the x axis."""
    del roll
    x = (math.cos(yaw) * math.cos(pitch), -math.sin(pitch))
    return math.atan2(x[1], x[0])


def unwrap(angles):
    """Angles (rad) made continuous: each step is taken as the shortest turn."""
    out = []
    for a in angles:
        if out:
            d = a - out[-1]
            d -= 2.0 * math.pi * round(d / (2.0 * math.pi))
            out.append(out[-1] + d)
        else:
            out.append(a)
    return out


def jumps(rows):
    """Per jump (max nose-up, max nose-down, net turn), degrees, and the total turns."""
    angle = unwrap([nose_up(float(r["roll"]), float(r["pitch"]), float(r["yaw"])) for r in rows])
    out, start, hi, lo = [], None, 0.0, 0.0
    for r, a in zip(rows, angle):
        if r["stage"] == "flight" and start is None:
            start, hi, lo = a, 0.0, 0.0
        if start is not None:
            hi, lo = max(hi, a - start), min(lo, a - start)
            if r["stage"] == "recovery":
                out.append(tuple(math.degrees(v) for v in (hi, lo, a - start)))
                start = None
    total = (angle[-1] - angle[0]) / (2.0 * math.pi) if angle else 0.0
    return out, total


def main(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    missing = {"t", "stage", "roll", "pitch", "yaw"} - set(rows[0] if rows else {})
    if missing:
        sys.exit(f"{path}: no column {', '.join(sorted(missing))} (a `lunar-leap rollout` trajectory.csv)")
    per, total = jumps(rows)
    print("jump | max nose-up (deg) | max nose-down (deg) | net turn (deg)")
    for k, (hi, lo, net) in enumerate(per, 1):
        print(f"{k} | {hi:.1f} | {lo:.1f} | {net:.1f}")
    print(f"total: {total:+.2f} turns over {len(per)} jumps")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: trunk_turns.py TRAJECTORY.csv")
    main(sys.argv[1])
