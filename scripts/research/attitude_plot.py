#!/usr/bin/env python3
"""Trunk pitch and height against time, a learned controller beside MPTG alone (issue 22,
"a plot of the attitude in flight against the prior's").

    python3 scripts/research/attitude_plot.py OUT.png LABEL=DIR [LABEL=DIR ...]

Each DIR is a `lunar-leap rollout --out DIR` (its `trajectory.csv`: t, stage, z, pitch, foot
forces). Stages are shaded from the first DIR's `stage` column (0 takeoff, 1 flight,
2 landing, 3 recovery). Needs matplotlib.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STAGE_COLOURS = {1: "#dfe9f7", 2: "#f7e3df"}


def read(path):
    """Columns t, z, pitch, stage of one trajectory.csv."""
    t, z, pitch, stage = [], [], [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            t.append(float(row["t"]))
            z.append(float(row["z"]))
            pitch.append(float(row["pitch"]))
            stage.append(int(float(row["stage"])) if row["stage"].lstrip("-").isdigit() else row["stage"])
    return t, z, pitch, stage


def stage_spans(t, stage):
    """(start, end, stage) of each run of one stage."""
    names = {"takeoff": 0, "flight": 1, "landing": 2, "recovery": 3}
    s = [names.get(x, x) for x in stage]
    spans, start = [], 0
    for i in range(1, len(s) + 1):
        if i == len(s) or s[i] != s[start]:
            spans.append((t[start], t[i - 1], s[start]))
            start = i
    return spans


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, runs = sys.argv[1], [a.split("=", 1) for a in sys.argv[2:]]
    fig, (ax_z, ax_p) = plt.subplots(2, 1, figsize=(12, 7), sharex=True)
    for k, (label, folder) in enumerate(runs):
        t, z, pitch, stage = read(f"{folder}/trajectory.csv")
        if k == 0:
            for a, b, s in stage_spans(t, stage):
                if s in STAGE_COLOURS:
                    for ax in (ax_z, ax_p):
                        ax.axvspan(a, b, color=STAGE_COLOURS[s], lw=0)
        ax_z.plot(t, z, color=f"C{k}", label=label)
        ax_p.plot(t, pitch, color=f"C{k}", label=label)
    ax_z.set_ylabel("trunk height z (m)")
    ax_p.set_ylabel("trunk pitch (rad)")
    ax_p.set_xlabel("time (s); shaded: flight (blue) and landing (red) of the first run")
    ax_p.axhline(0.0, color="k", lw=0.5)
    ax_z.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
