#!/usr/bin/env python3
"""Every peer comparison in one run, one table: ours against Pinocchio, MuJoCo, PyBullet and
Stable-Baselines3, each ratio timed side by side in the same run.

Usage (from the repo root)
    pip install -r scripts/bench/requirements.txt          # Pinocchio, MuJoCo, PyBullet (wheels)
    pip install -r scripts/bench/requirements-sb3.txt      # SB3 rows (torch: large)
    python3 scripts/bench/run_all.py                       # full sizes, into runs/bench/
    python3 scripts/bench/run_all.py --out results/bench   # refresh the committed table
    python3 scripts/bench/run_all.py --smoke               # tiny sizes, seconds: CI's check

Writes into --out (default runs/bench): one JSON per benchmark (`dynamics.json`, …, written by
the benchmark script itself), its log (`<name>.log`), `summary.json` (the table's rows) and
`table.md`. The benchmarks:

    dynamics           scripts/bench/bench_dynamics.py        ABA, RNEA, CRBA, FK vs Pinocchio
    derivatives        scripts/bench/bench_derivatives.py     ABA/RNEA derivatives vs Pinocchio
    sim                scripts/bench/bench_sim.py             one contact step vs MuJoCo, PyBullet
    step_derivatives   scripts/bench/bench_step_derivatives.py  step Jacobians vs MuJoCo (mjd_transitionFD)
    sac_update         scripts/bench/sac_vs_sb3.py            SAC gradient step and Pendulum wall clock vs SB3
    learners           scripts/bench/learners_vs_sb3.py       PPO and SAC on Pendulum vs SB3 (time, return)
    throughput         lunar-leap bench throughput --json     env and training steps/s (ours only)

--smoke runs each with tiny sizes (LUNAR_BENCH_SMOKE=1 shrinks our timing examples a
hundredfold) and leaves the SB3 rows out (torch is not installed in CI); the table says so. Its
figures check that every script runs, not the speed. A benchmark that fails makes the exit
status non-zero; the others still run. Ratios are ours / peer: below 1 we are faster.
"""

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BENCH = ROOT / "scripts" / "bench"
BIN = ROOT / "target" / "release" / "lunar-leap"


def jobs(smoke, sb3_python, seeds):
    """(name, argv, json file name, needs SB3) of every benchmark, sized for `smoke`."""
    py = sys.executable

    def size(full, tiny):
        return tiny if smoke else full

    return [
        ("dynamics", [py, BENCH / "bench_dynamics.py", *size([], ["--states", "20", "--inner", "1",
                                                                  "--repeats", "2", "--ours-after", "0"])],
         "--json", False),
        ("derivatives", [py, BENCH / "bench_derivatives.py",
                         *size([], ["--states", "20", "--repeats", "2", "--rounds", "1"])], "--json", False),
        ("sim", [py, BENCH / "bench_sim.py", *size([], ["--steps", "200", "--repeats", "2"])], "--json", False),
        ("step_derivatives", [py, BENCH / "bench_step_derivatives.py",
                              *size([], ["--calls", "5", "--repeats", "2"])], "--json", False),
        ("sac_update", [sb3_python, BENCH / "sac_vs_sb3.py"], "--json", True),
        ("learners", [sb3_python, BENCH / "learners_vs_sb3.py", "--seeds", str(seeds)], "--out", True),
        ("throughput", [BIN, "bench", "throughput", "--json",
                        *size([], ["--env-steps", "20", "--repeats", "1", "--num-envs", "2", "--sac-steps", "5",
                                   "--sac-num-envs", "2", "--sac-updates", "1", "--ppo-iterations", "1"])],
         "--out", False),
    ]


def run_job(name, argv, json_flag, out, timeout, env):
    """Runs one benchmark, its JSON into out/<name>.json and its output into out/<name>.log."""
    path = out / f"{name}.json"
    argv = [str(a) for a in argv] + [json_flag, str(path)]
    t0 = time.monotonic()
    log = out / f"{name}.log"
    with open(log, "w") as fh:
        fh.write("$ " + " ".join(argv) + "\n")
        fh.flush()
        try:
            p = subprocess.run(argv, cwd=ROOT, stdout=fh, stderr=subprocess.STDOUT, env=env, timeout=timeout)
            code = p.returncode
        except subprocess.TimeoutExpired:
            code = f"timed out after {timeout} s"
    seconds = time.monotonic() - t0
    if code != 0:
        tail = log.read_text()[-1500:]
        return None, f"{name} failed ({code}) after {seconds:.0f} s; the end of {log}:\n{tail}", seconds
    if not path.exists():
        return None, f"{name} wrote no {path}", seconds
    return json.loads(path.read_text()), None, seconds


def row(bench, what, ours, peer_name, peer, unit, target=None):
    """One table row; ratio ours / peer."""
    ratio = ours / peer if ours is not None and peer else None
    return {"bench": bench, "what": what, "ours": ours, "peer": peer_name, "peer_value": peer,
            "unit": unit, "ratio": ratio, "target": target}


def rows_dynamics(d):
    return [row("dynamics", r["algorithm"].upper(), r["ours_us"], "Pinocchio 4.1 (binding overhead removed)",
                r["pinocchio_corrected_us"], "µs/call", r.get("target")) for r in d["rows"]]


def rows_derivatives(d):
    return [row("derivatives", r["algorithm"].replace("_", " "), r["ours_us"],
                "Pinocchio 4.1 (overhead and matrix return removed)", r["pinocchio_conservative_us"],
                "µs/call", r.get("target")) for r in d["rows"]]


def rows_sim(d):
    mj = min(v["step_us"] for v in d["mujoco"].values())
    pb = d["pybullet"]["step_us"]
    t = d.get("targets", {})
    out = []
    for k, v in d["ours_us"].items():
        what = f"contact step, {k.removesuffix('_us').replace('_', ' ')}"
        out.append(row("sim", what, v, "MuJoCo 4.0 (faster of two solref)", mj, "µs/step", t.get("mujoco")))
        out.append(row("sim", what, v, "PyBullet 3.2.7 (stepSimulation alone)", pb, "µs/step", t.get("pybullet")))
    return out


def rows_step_derivatives(d):
    return [row("step_derivatives", f"step + Jacobians, {r['ours_integrator'].replace('_', ' ')}",
                r["ours_step_derivatives_us"], f"MuJoCo mjd_transitionFD forward ({r['mujoco_integrator']})",
                r["mujoco_transition_fd_forward_us"], "µs/call") for r in d["rows"]]


def rows_sac_update(d):
    if "sb3_ms_per_update" not in d:
        return []
    out = [row("sac_update", f"SAC {r['algo']} gradient step", r["ms_per_update"], "SB3 SAC (torch, 1 thread)",
               d["sb3_ms_per_update"], "ms/update") for r in d["ours_update"]]
    out.append(row("sac_update", f"SAC training, {d['pendulum_steps']} Pendulum steps", d["ours_pendulum_seconds"],
                   "SB3 SAC", d["sb3_pendulum_seconds"], "s"))
    return out


def rows_learners(d):
    out = []
    for k in ("ppo", "sac"):
        r = d[k]
        what = (f"{k.upper()} on Pendulum, {r['steps']} steps (return: ours {r['ours_mean_return']:.0f}, "
                f"SB3 {r['sb3_mean_return']:.0f})")
        out.append(row("learners", what, r["ours_seconds"], f"SB3 {k.upper()}", r["sb3_seconds"], "s"))
    return out


def rows_throughput(d):
    return [{"bench": "throughput", "what": r["what"], "ours": r["steps_per_second"], "peer": None,
             "peer_value": None, "unit": "steps/s", "ratio": None, "target": None} for r in d["rows"]]


EXTRACT = {"dynamics": rows_dynamics, "derivatives": rows_derivatives, "sim": rows_sim,
           "step_derivatives": rows_step_derivatives, "sac_update": rows_sac_update,
           "learners": rows_learners, "throughput": rows_throughput}


def fmt(x):
    if x is None:
        return "–"
    return f"{x:.4g}" if abs(x) < 1000 else f"{x:,.0f}"


def table(rows, notes, header):
    lines = [header, "", "| benchmark | what | ours | peer | peer's | unit | ours / peer | target |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['bench']} | {r['what']} | {fmt(r['ours'])} | {r['peer'] or '–'} | {fmt(r['peer_value'])} "
                     f"| {r['unit']} | {fmt(r['ratio'])} | {'≤ ' + fmt(r['target']) if r['target'] else '–'} |")
    if notes:
        lines += ["", *[f"- {n}" for n in notes]]
    return "\n".join(lines) + "\n"


def sb3_available(python):
    p = subprocess.run([str(python), "-c", "import stable_baselines3, torch"], capture_output=True)
    return p.returncode == 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(ROOT / "runs" / "bench"))
    ap.add_argument("--smoke", action="store_true", help="tiny sizes, no SB3 rows: checks that every script runs")
    ap.add_argument("--only", nargs="+", choices=list(EXTRACT), help="run only these benchmarks")
    ap.add_argument("--sb3-python", default=sys.executable, help="a Python with stable-baselines3 and torch")
    ap.add_argument("--seeds", type=int, default=3, help="training seeds of the learners' comparison")
    ap.add_argument("--timeout", type=float, default=7200.0, help="seconds per benchmark")
    ap.add_argument("--note", action="append", default=[], help="a line added under the table")
    a = ap.parse_args(argv)
    out = Path(a.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    if a.smoke:
        env["LUNAR_BENCH_SMOKE"] = "1"
    subprocess.run(["cargo", "build", "--release", "--bin", "lunar-leap"], cwd=ROOT, check=True)
    load_start = os.getloadavg()
    rows, notes, failures, seconds = [], list(a.note), [], {}
    for name, argv, flag, needs_sb3 in jobs(a.smoke, a.sb3_python, a.seeds):
        if a.only and name not in a.only:
            continue
        if needs_sb3 and (a.smoke or not sb3_available(a.sb3_python)):
            why = "--smoke (torch is not installed in CI)" if a.smoke else f"{a.sb3_python} has no stable_baselines3"
            notes.append(f"`{name}` (SB3) left out: {why}.")
            if not a.smoke:
                failures.append(f"{name}: {why}")
            continue
        print(f"== {name}", flush=True)
        data, err, seconds[name] = run_job(name, argv, flag, out, a.timeout, env)
        if err:
            print(err, file=sys.stderr)
            failures.append(err.split("\n")[0])
            notes.append(f"`{name}` failed: {err.splitlines()[0]}")
            continue
        got = EXTRACT[name](data)
        if not got:
            failures.append(f"{name}: no rows in its JSON")
        rows += got
        print(f"   {len(got)} rows in {seconds[name]:.0f} s", flush=True)
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    summary = {"generator": "scripts/bench/run_all.py", "smoke": a.smoke,
               "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
               "commit": commit.stdout.strip() or None, "cores": os.cpu_count(), "machine": platform.platform(),
               "load_average_start": load_start, "load_average_end": os.getloadavg(),
               "seconds": seconds, "rows": rows, "notes": notes, "failures": failures}
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    header = (f"# Benchmarks against the peers{' (--smoke: sizes too small to mean anything)' if a.smoke else ''}\n\n"
              f"Written by `python3 scripts/bench/run_all.py{' --smoke' if a.smoke else ''}` at commit "
              f"{summary['commit']} on {summary['date_utc']}, {summary['cores']} cores, load average "
              f"{load_start[0]:.1f} at the start and {summary['load_average_end'][0]:.1f} at the end. Every ratio "
              "is ours / the peer's, both timed in this run (below 1: we are faster); each benchmark's JSON "
              "beside this table holds its method and every raw figure.")
    md = table(rows, notes, header)
    (out / "table.md").write_text(md)
    print(md)
    if failures:
        print("failed: " + "; ".join(failures), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
