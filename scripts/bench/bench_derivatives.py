#!/usr/bin/env python3
"""Time Lunar Leap's analytic dynamics derivatives against Pinocchio in the same run; print ratios.

Usage (from the repo root)
    pip install -r ../shared/reference/requirements-peers.txt
    python3 scripts/bench/bench_derivatives.py          # builds + runs ours, then Pinocchio, then ours
    Output: a table on stdout and runs/bench/bench_derivatives.json (--json PATH to change).

Ours
    `cargo run --release -p lunar-dynamics --example derivatives_timing`: one JSON line
    {"aba_derivatives_us":..,"rnea_derivatives_us":..,"aba_us":..} (f64, A1 free flyer; best of
    20 batches of 500 calls, best of 10 random states). Run before and after each of --rounds Pinocchio
    rounds; the per-entry minimum over our runs and the best Pinocchio round are reported.

Pinocchio (pin 4.1, Python bindings), A1 free flyer, the sampler of
scripts/reference/pinocchio_fixtures.py: pin.computeABADerivatives(model, data, q, v, tau),
pin.computeRNEADerivatives(model, data, q, v, a) and pin.aba, from a Python loop over N states,
best of R repeats. Two corrections of the binding overhead (as scripts/bench/bench_dynamics.py):
    corrected     = loop time - the same call on an empty pin.Model() (nq = nv = 0);
    conservative  = corrected - the cost of handing back the returned 18x18 matrices (three for
                    ABA derivatives, three for RNEA, measured as reading data.M that many times),
                    in case the tuple conversion is not in the empty-model overhead.
The target (ours / Pinocchio <= 1.0 for ABA derivatives) is judged on the conservative figure,
the one least favourable to us.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "RAYON_NUM_THREADS",
             "NUMEXPR_NUM_THREADS", "VECLIB_MAXIMUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import datetime  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_dynamics import best_per_call_us, load_fixture_module  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CARGO_CMD = ["cargo", "run", "--release", "-p", "lunar-dynamics", "--example", "derivatives_timing"]
KEYS = ["aba_derivatives_us", "rnea_derivatives_us", "aba_us"]
TARGETS = {"aba_derivatives": 1.0, "rnea_derivatives": None, "aba": None}


def run_ours(timeout):
    print(f"$ {' '.join(CARGO_CMD)}", flush=True)
    p = subprocess.run(CARGO_CMD, cwd=REPO, capture_output=True, text=True, timeout=timeout)
    if p.returncode != 0:
        raise SystemExit(f"cargo exited {p.returncode}:\n{p.stderr[-2000:]}")
    for line in reversed(p.stdout.strip().splitlines()):
        try:
            d = json.loads(line)
        except json.JSONDecodeError:
            continue
        if all(k in d for k in KEYS):
            return d
    raise SystemExit("no JSON line with the timing keys in the example's stdout")


def bench_pinocchio(urdf, n_states, repeats, inner, seed):
    fx = load_fixture_module()
    model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    model.gravity.linear = fx.GRAVITY.copy()
    data = model.createData()
    cm = fx.CoordMap(model, fx.urdf_joints(urdf), floating=True)
    rng = np.random.default_rng(seed)
    states = []
    for _ in range(n_states):
        q, v, tau, _a = fx.sample_state(rng, cm)
        states.append((cm.q_to_pin(q), cm.v_to_pin(v), cm.v_to_pin(tau)))
    empty = pin.Model()
    edata = empty.createData()
    z = np.zeros(0)
    estates = [(z, z, z)] * n_states
    n_calls = n_states * inner

    def loop(f, m, d, st):
        def run():
            for _ in range(inner):
                for q, v, t in st:
                    f(m, d, q, v, t)
        return run

    fns = {"aba_derivatives": pin.computeABADerivatives, "rnea_derivatives": pin.computeRNEADerivatives,
           "aba": pin.aba}
    best = {k: [float("inf"), float("inf")] for k in fns}
    loops = {k: (loop(f, model, data, states), loop(f, empty, edata, estates)) for k, f in fns.items()}
    for k, (a, b) in loops.items():
        a()
        b()
    for _ in range(repeats):
        for k, (a, b) in loops.items():
            best[k][0] = min(best[k][0], best_per_call_us(a, n_calls, 1, warm=False))
            best[k][1] = min(best[k][1], best_per_call_us(b, n_calls, 1, warm=False))

    def mat_loop():
        for _ in range(inner):
            for _s in states:
                data.M  # noqa: B018

    def empty_loop():
        for _ in range(inner):
            for _s in states:
                pass

    mat_us = best_per_call_us(mat_loop, n_calls, repeats) - best_per_call_us(empty_loop, n_calls, repeats)
    returned = {"aba_derivatives": 3, "rnea_derivatives": 3, "aba": 0}
    out = {}
    for k, (t, o) in best.items():
        corr = t - o
        out[k] = {"python_loop_us": t, "overhead_us": o, "corrected_us": corr,
                  "conservative_us": corr - returned[k] * max(mat_us, 0.0)}
    return model, out, mat_us


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--urdf", default=os.path.join(REPO, "assets", "a1", "a1.urdf"))
    ap.add_argument("--states", type=int, default=500)
    ap.add_argument("--inner", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=40)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--rounds", type=int, default=2, help="Pinocchio rounds, each followed by ours")
    ap.add_argument("--cargo-timeout", type=float, default=1800.0)
    ap.add_argument("--json", default=os.path.join(REPO, "runs", "bench", "bench_derivatives.json"))
    args = ap.parse_args(argv)

    # ours, Pinocchio, ours, Pinocchio, ours: both sides see the same spread of machine load
    runs = [run_ours(args.cargo_timeout)]
    pins = []
    for _ in range(args.rounds):
        pins.append(bench_pinocchio(args.urdf, args.states, args.repeats, args.inner, args.seed))
        runs.append(run_ours(args.cargo_timeout))
    model, _, mat_us = pins[0]
    pinr = {k: min((p[1][k] for p in pins), key=lambda r: r["corrected_us"]) for k in pins[0][1]}
    ours = {k: min(float(r[k]) for r in runs) for k in KEYS}

    rows = []
    for k, p in pinr.items():
        o = ours[f"{k}_us"]
        r_corr, r_cons = o / p["corrected_us"], o / p["conservative_us"]
        tgt = TARGETS[k]
        status = "-" if tgt is None else ("PASS" if r_cons <= tgt else "MISS")
        rows.append({"algorithm": k, "ours_us": o, **{f"pinocchio_{a}": b for a, b in p.items()},
                     "ratio_ours_over_corrected": r_corr, "ratio_ours_over_conservative": r_cons,
                     "target": tgt, "status": status})

    print()
    print(f"A1 free flyer (nq {model.nq}, nv {model.nv}), pin {pin.__version__}, {args.states} states x "
          f"{args.inner} passes, best of {args.repeats}, single thread, load {os.getloadavg()[0]:.2f}")
    hdr = (f"{'algorithm':<17} {'ours us':>8} {'pin loop':>9} {'overhead':>9} {'pin corr':>9} "
           f"{'pin cons':>9} {'ours/corr':>9} {'ours/cons':>9} {'target':>7} {'result':>6}")
    print(hdr)
    print("-" * len(hdr))
    for r in rows:
        print(f"{r['algorithm']:<17} {r['ours_us']:8.3f} {r['pinocchio_python_loop_us']:9.3f} "
              f"{r['pinocchio_overhead_us']:9.3f} {r['pinocchio_corrected_us']:9.3f} "
              f"{r['pinocchio_conservative_us']:9.3f} {r['ratio_ours_over_corrected']:9.3f} "
              f"{r['ratio_ours_over_conservative']:9.3f} "
              f"{('<= ' + format(r['target'], '.1f')) if r['target'] else '-':>7} {r['status']:>6}")
    print(f"returned-matrix cost (data.M read, per matrix): {mat_us:.3f} us")
    result = {
        "generator": "scripts/bench/bench_derivatives.py",
        "date_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "host": {"machine": platform.machine(), "loadavg_1_5_15": list(os.getloadavg()),
                 "cpu_count": os.cpu_count(), "python": platform.python_version()},
        "pinocchio_version": pin.__version__,
        "urdf": os.path.relpath(args.urdf, REPO),
        "settings": {"states": args.states, "inner": args.inner, "repeats": args.repeats,
                     "seed": args.seed, "threads": 1},
        "ours_command": " ".join(CARGO_CMD), "ours_runs": runs, "ours_min": ours,
        "returned_matrix_us": mat_us, "rows": rows,
    }
    os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
    with open(args.json, "w") as fh:
        json.dump(result, fh, indent=2)
        fh.write("\n")
    print(f"-> {os.path.relpath(args.json, REPO)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
