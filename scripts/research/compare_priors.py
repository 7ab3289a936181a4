#!/usr/bin/env python3
"""Compare open-loop and SAC-residual controllers on hand vs optimised MPTG priors.

Drives the `lunar-leap` CLI only (no Python dependencies beyond the standard library):

1. `lunar-leap optimize` refines the main points of ``--main-points`` (default
   assets/mptg/paper.toml) on the plane task;
2. `lunar-leap rollout --policy mptg --jumps 20` runs the prior alone (open loop, zero residual)
   with the hand and with the optimised main points: Table 2's apex height and distance
   (mean ± std over the jumps of the episode), jumps completed and falls;
3. SAC residual on the hand / optimised prior: `lunar-leap train` + `lunar-leap eval` with a
   short budget (``--sac-steps``), run only when the CLI supports it (`train` exists; for the
   optimised prior `train` must accept `--main-points`); otherwise the row is marked pending.

Writes into ``--out`` (default results/priors/): table.csv, table.md, apex_distance.svg,
apex_per_jump.svg, and the per-controller run directories.

    python3 scripts/research/compare_priors.py [--iterations 20] [--cycles 5]
        [--params times] [--sac-steps 0] [--keep-checkpoints] [--no-build]
"""

import argparse
import csv
import json
import os
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.path.join(ROOT, "target", "release", "lunar-leap")


def sh(args, **kw):
    print("+", " ".join(args), flush=True)
    return subprocess.run(args, cwd=ROOT, check=True, **kw)


def cli_help(*sub):
    r = subprocess.run([BIN, *sub, "--help"], cwd=ROOT, capture_output=True, text=True)
    return r.stdout if r.returncode == 0 else None


def rollout_row(name, metrics_path):
    m = json.load(open(metrics_path))
    return {
        "controller": name,
        "jumps": len(m["jumps"]),
        "apex_mean_m": m["apex"]["mean"],
        "apex_std_m": m["apex"]["std"],
        "distance_mean_m": m["distance"]["mean"],
        "distance_std_m": m["distance"]["std"],
        "fell": m["fell"],
        "fall_t_s": m["fall_t"] if m["fall_t"] is not None else "",
        "apex_per_jump": [j["apex_height"] for j in m["jumps"]],
        "status": "ok",
    }


def pending(name, why):
    return {"controller": name, "jumps": "", "apex_mean_m": "", "apex_std_m": "",
            "distance_mean_m": "", "distance_std_m": "", "fell": "", "fall_t_s": "",
            "apex_per_jump": [], "status": "pending: " + why}


def sac_row(name, out, steps, main_points, keep_checkpoints=False):
    train = cli_help("train")
    if train is None or cli_help("eval") is None:
        return pending(name, "`lunar-leap train`/`eval` not available")
    if steps <= 0:
        return pending(name, "skipped (--sac-steps 0)")
    args = [BIN, "train", "--task", "plane", "--steps", str(steps), "--out", out, "--quiet"]
    if main_points is not None:
        if "--main-points" not in train:
            return pending(name, "`lunar-leap train` has no --main-points yet")
        args += ["--main-points", main_points]
    try:
        sh(args)
        sh([BIN, "eval", "--run", out, "--episodes", "1", "--jumps", "20", "--no-plots"])
    except subprocess.CalledProcessError as e:
        return pending(name, f"train/eval failed ({e.returncode})")
    if not keep_checkpoints:
        ck = os.path.join(out, "checkpoint.bin")
        if os.path.exists(ck):
            os.remove(ck)  # megabytes of weights do not belong in results/
    p = os.path.join(out, "metrics.json")
    if os.path.exists(p):
        m = json.load(open(p))
        for task in m.get("tasks", []):
            j = task.get("jump")
            if task.get("name") == "plane" and j:
                return {"controller": name, "jumps": j["mean_jumps"],
                        "apex_mean_m": j["mean_jump_height"], "apex_std_m": j["jump_height_std"],
                        "distance_mean_m": j["mean_jump_distance"], "distance_std_m": float("nan"),
                        "fell": j["falls"] > 0, "fall_t_s": "", "apex_per_jump": [],
                        "status": f"ok (SAC {m.get('algo', '')}, {steps} steps; eval reports no distance std)"}
    return pending(name, "eval wrote no jump metrics")


def nz(v):
    return 0.0 if v != v else v


def svg_bars(path, rows, title):
    rows = [r for r in rows if r["status"].startswith("ok")]
    w, h, pad = 760, 420, 60
    groups = [("apex height (m)", "apex_mean_m", "apex_std_m"),
              ("distance (m)", "distance_mean_m", "distance_std_m")]
    top = max([r[m] + nz(r[s]) for r in rows for _, m, s in groups] + [0.1]) * 1.15
    colors = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"]
    gw = (w - 2 * pad) / len(groups)
    bw = gw / (len(rows) + 1)
    y = lambda v: h - pad - (h - 2 * pad) * v / top
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
           f'font-family="sans-serif" font-size="13">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<text x="{w/2}" y="24" text-anchor="middle" font-size="16">{title}</text>',
           f'<line x1="{pad}" y1="{h-pad}" x2="{w-pad}" y2="{h-pad}" stroke="black"/>',
           f'<line x1="{pad}" y1="{pad}" x2="{pad}" y2="{h-pad}" stroke="black"/>']
    for k in range(6):
        v = top * k / 5
        out.append(f'<text x="{pad-6}" y="{y(v)+4}" text-anchor="end">{v:.2f}</text>')
        out.append(f'<line x1="{pad}" y1="{y(v)}" x2="{w-pad}" y2="{y(v)}" stroke="#ddd"/>')
    for g, (label, m, s) in enumerate(groups):
        x0 = pad + g * gw + bw / 2
        out.append(f'<text x="{pad + g*gw + gw/2}" y="{h-pad+20}" text-anchor="middle">{label}</text>')
        for i, r in enumerate(rows):
            x = x0 + i * bw
            out.append(f'<rect x="{x}" y="{y(r[m])}" width="{bw*0.8}" height="{y(0)-y(r[m])}" '
                       f'fill="{colors[i % 4]}"/>')
            cx = x + bw * 0.4
            out.append(f'<line x1="{cx}" y1="{y(r[m]-nz(r[s]))}" x2="{cx}" y2="{y(r[m]+nz(r[s]))}" stroke="black"/>')
    for i, r in enumerate(rows):
        out.append(f'<rect x="{w-pad-250}" y="{pad+18*i}" width="12" height="12" fill="{colors[i % 4]}"/>')
        fell = " (fell)" if r["fell"] else ""
        out.append(f'<text x="{w-pad-232}" y="{pad+11+18*i}">{r["controller"]}: {r["jumps"]} jumps{fell}</text>')
    out.append("</svg>")
    open(path, "w").write("\n".join(out))


def svg_lines(path, rows, title):
    rows = [r for r in rows if r["apex_per_jump"]]
    w, h, pad = 760, 420, 60
    n = max([len(r["apex_per_jump"]) for r in rows] + [1])
    top = max([v for r in rows for v in r["apex_per_jump"]] + [0.1]) * 1.15
    colors = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"]
    x = lambda i: pad + (w - 2 * pad) * (i / max(n - 1, 1))
    y = lambda v: h - pad - (h - 2 * pad) * v / top
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
           f'font-family="sans-serif" font-size="13">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<text x="{w/2}" y="24" text-anchor="middle" font-size="16">{title}</text>',
           f'<line x1="{pad}" y1="{h-pad}" x2="{w-pad}" y2="{h-pad}" stroke="black"/>',
           f'<line x1="{pad}" y1="{pad}" x2="{pad}" y2="{h-pad}" stroke="black"/>',
           f'<text x="{w/2}" y="{h-pad+36}" text-anchor="middle">jump</text>']
    for k in range(6):
        v = top * k / 5
        out.append(f'<text x="{pad-6}" y="{y(v)+4}" text-anchor="end">{v:.2f}</text>')
    for i in range(n):
        out.append(f'<text x="{x(i)}" y="{h-pad+16}" text-anchor="middle">{i+1}</text>')
    for c, r in enumerate(rows):
        pts = " ".join(f"{x(i)},{y(v)}" for i, v in enumerate(r["apex_per_jump"]))
        out.append(f'<polyline points="{pts}" fill="none" stroke="{colors[c % 4]}" stroke-width="2"/>')
        for i, v in enumerate(r["apex_per_jump"]):
            out.append(f'<circle cx="{x(i)}" cy="{y(v)}" r="3" fill="{colors[c % 4]}"/>')
        out.append(f'<text x="{w-pad-200}" y="{pad+14+18*c}" fill="{colors[c % 4]}">{r["controller"]}</text>')
    out.append("</svg>")
    open(path, "w").write("\n".join(out))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--main-points", default="assets/mptg/paper.toml")
    ap.add_argument("--out", default="results/priors")
    ap.add_argument("--iterations", type=int, default=20)
    ap.add_argument("--cycles", type=int, default=None, help="objective cycles K (default: the optimiser's)")
    ap.add_argument("--params", default="times", choices=["times", "times_and_positions"])
    ap.add_argument("--config", default=None, help="optimiser settings TOML")
    ap.add_argument("--jumps", type=int, default=20)
    ap.add_argument("--sac-steps", type=int, default=0,
                    help="SAC training budget per SAC row (0: skip the SAC rows)")
    ap.add_argument("--keep-checkpoints", action="store_true",
                    help="keep the SAC checkpoint.bin files (removed by default)")
    ap.add_argument("--no-build", action="store_true")
    a = ap.parse_args()
    if not a.no_build:
        sh(["cargo", "build", "--release", "-p", "lunar-leap"])
    out = os.path.join(ROOT, a.out)
    os.makedirs(out, exist_ok=True)
    opt_dir = os.path.join(out, "optimize")
    cmd = [BIN, "optimize", "--main-points", a.main_points, "--task", "plane", "--out", opt_dir,
           "--iterations", str(a.iterations), "--params", a.params, "--eval-cycles", str(a.jumps)]
    if a.cycles is not None:
        cmd += ["--cycles", str(a.cycles)]
    if a.config:
        cmd += ["--config", a.config]
    sh(cmd)
    refined = os.path.join(opt_dir, "main_points.toml")
    rows = []
    for name, pts in [("hand MPTG (open loop)", a.main_points),
                      ("optimised MPTG (open loop)", refined)]:
        d = os.path.join(out, "open_loop_" + ("hand" if pts == a.main_points else "optimised"))
        sh([BIN, "rollout", "--task", "plane", "--policy", "mptg", "--jumps", str(a.jumps),
            "--out", d, "--main-points", pts])
        rows.append(rollout_row(name, os.path.join(d, "metrics.json")))
    rows.append(sac_row("SAC residual on hand MPTG", os.path.join(out, "sac_hand"), a.sac_steps,
                        None, a.keep_checkpoints))
    rows.append(sac_row("SAC residual on optimised MPTG", os.path.join(out, "sac_optimised"),
                        a.sac_steps, refined, a.keep_checkpoints))
    cols = ["controller", "jumps", "apex_mean_m", "apex_std_m", "distance_mean_m",
            "distance_std_m", "fell", "fall_t_s", "status"]
    with open(os.path.join(out, "table.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        wr.writeheader()
        wr.writerows(rows)
    fmt = lambda v: ("–" if v != v else f"{v:.3f}") if isinstance(v, float) else str(v)
    opt = json.load(open(os.path.join(opt_dir, "metrics.json")))
    md = [f"# Hand vs optimised MPTG prior (plane, {a.jumps} jumps max)", "",
          f"Optimiser: {opt['params']}, K = {opt['cycles_objective']} cycles, "
          f"{opt['iterations']} iterations ({opt['accepted_steps']} accepted), "
          f"termination {opt['termination']}; J {opt['objective']['before']['objective']:.4f} → "
          f"{opt['objective']['after']['objective']:.4f}.", "",
          "| controller | jumps | apex height (m) | distance (m) | fell | status |",
          "|---|---|---|---|---|---|"]
    for r in rows:
        if r["status"].startswith("ok"):
            md.append(f"| {r['controller']} | {r['jumps']} | {fmt(r['apex_mean_m'])} ± {fmt(r['apex_std_m'])} "
                      f"| {fmt(r['distance_mean_m'])} ± {fmt(r['distance_std_m'])} | {r['fell']} | {r['status']} |")
        else:
            md.append(f"| {r['controller']} | – | – | – | – | {r['status']} |")
    open(os.path.join(out, "table.md"), "w").write("\n".join(md) + "\n")
    svg_bars(os.path.join(out, "apex_distance.svg"), rows, "Table 2 metrics: mean ± std over the jumps")
    svg_lines(os.path.join(out, "apex_per_jump.svg"), rows, "Apex height per jump")
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())
