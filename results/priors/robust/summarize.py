"""Writes summary.md: the robust SCP runs and the robustness tables before/after, from the
metrics.json of every run directory here and the robustness_table JSON files
(`cargo run --release -p lunar-env --example robustness_table -- - MAINPOINTS.toml 20 OUT.json`).
Usage: python3 summarize.py (in this directory)."""
import json
import os

RUNS = [  # (directory, start, config)
    ("default", "default", "defaults, --cycles 4 --iterations 12"),
    ("default_k2", "default", "robust.toml (K = 2, w_n = 10)"),
    ("default_clearance", "default", "robust_clearance.toml (K = 2, w_c = 10, w_s = 0)"),
    ("default_k2_s16", "default", "robust.toml, --scenarios 16"),
    ("default_k4_s24", "default", "defaults, --cycles 4 --iterations 10 --scenarios 24"),
    ("pchip", "pchip_best", "defaults, --cycles 4 --iterations 12"),
    ("pchip_k2", "pchip_best", "robust.toml (K = 2)"),
    ("pchip_k2_torque3", "pchip_best", "robust_torque3.toml (K = 2, r̄ = 3)"),
]
COLUMNS = [  # (label, robustness json)
    ("default before", "default_before.json"),
    ("default → K4", "default/robustness_after.json"),
    ("default → K2", "default_k2/robustness_after.json"),
    ("default → K2 clearance", "default_clearance/robustness_after.json"),
    ("default → K2 M16", "default_k2_s16/robustness_after.json"),
    ("default → K4 M24", "default_k4_s24/robustness_after.json"),
    ("pchip_best before", "pchip_before.json"),
    ("pchip → K4", "pchip/robustness_after.json"),
    ("pchip → K2", "pchip_k2/robustness_after.json"),
    ("pchip → K2 r̄=3", "pchip_k2_torque3/robustness_after.json"),
]
ROWS = ["nominal", "residual ±0.003", "residual ±0.006", "residual ±0.01", "residual ±0.02",
        "friction 0.6", "friction 1.0", "Kp −15 %", "Kp +15 %", "stiffness ×0.5", "stiffness ×2"]

out = ["| run | start | settings | M | K | iterations (accepted) | time (s) | mean J before → after "
       "| largest change of t / x,z | torque soft max |", "|---|---|---|---|---|---|---|---|---|---|"]
for d, start, cfg in RUNS:
    m = json.load(open(os.path.join(d, "metrics.json")))
    b, a = m["main_points"]["before"]["point"], m["main_points"]["after"]["point"]
    dt = max(abs(p["t"] - q["t"]) for p, q in zip(a, b))
    dp = max(max(abs(p["x"] - q["x"]), abs(p["z"] - q["z"])) for p, q in zip(a, b))
    ob, oa = m["objective"]["before"], m["objective"]["after"]
    out.append(f"| `{d}` | {start} | {cfg} | {m['scenarios']} | {m['cycles_objective']} | "
               f"{m['iterations']} ({m['accepted_steps']}) | {m['seconds']:.0f} | "
               f"{ob['objective']:.3f} → {oa['objective']:.3f} | {1e3 * dt:.2f} ms / {1e3 * dp:.2f} mm | "
               f"{ob['torque_ratio_soft_max']:.2f} → {oa['torque_ratio_soft_max']:.2f} |")
out.append("")
cols = [(l, json.load(open(f))) for l, f in COLUMNS if os.path.exists(f)]
out.append("| scenario | " + " | ".join(l for l, _ in cols) + " |")
out.append("|---|" + "---|" * len(cols))
for r in ROWS:
    out.append(f"| {r} | " + " | ".join(f"{t[r]['survived']}/{t[r]['n']}" for _, t in cols) + " |")
out.append("| apex, nominal (m) | " + " | ".join(
    f"{t['nominal']['apex']['mean']:.3f} ± {t['nominal']['apex']['std']:.3f}" for _, t in cols) + " |")
out.append("| distance, nominal (m) | " + " | ".join(
    f"{t['nominal']['distance']['mean']:.3f} ± {t['nominal']['distance']['std']:.3f}" for _, t in cols) + " |")
out.append("| min clearance, nominal (mm) | " + " | ".join(
    f"{1e3 * t['nominal']['min_clearance_m']:.1f}" for _, t in cols) + " |")
open("summary.md", "w").write("\n".join(out) + "\n")
print("\n".join(out))
