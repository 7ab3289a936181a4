#!/usr/bin/env python3
"""Time Lunar Leap's dynamics against Pinocchio in the same run and print the ratios.

Usage (from the repo root)
    pip install -r ../shared/reference/requirements-peers.txt   # same pins: scripts/reference/requirements.txt
    python3 scripts/bench/bench_dynamics.py                    # builds + runs ours, then Pinocchio
    python3 scripts/bench/bench_dynamics.py --urdf assets/a1/a1.urdf --states 1000 --repeats 7
    python3 scripts/bench/bench_dynamics.py --ours-json '{"aba_us":2.1,"rnea_us":1.2,"crba_us":1.0,"fk_us":0.4}'
    python3 scripts/bench/bench_dynamics.py --skip-ours        # Pinocchio side only
    Output: a table on stdout and runs/bench/bench_dynamics.json (--json PATH to change).

Ours
    `cargo run --release -p lunar-dynamics --example timing`, which prints one JSON line
    {"aba_us":..,"rnea_us":..,"crba_us":..,"fk_us":..} (f64, A1 free-flyer). The last stdout line
    that parses as JSON with those keys is used. It runs once before and (--ours-after, default 1)
    once after the Pinocchio side; the per-algorithm minimum is reported (all runs go in the JSON).

Pinocchio (pin, Python bindings; the C++ benchmark is not shipped in the pip wheel)
    (a) python loop: per-call time of pin.aba / pin.rnea / pin.crba / pin.forwardKinematics(q) called
        from a plain Python `for` loop over N pre-generated random A1 states (same sampler as
        scripts/reference/pinocchio_fixtures.py: joints within URDF limits, random base pose,
        v ~ N(0,1) scaled, tau ~ N(0,5^2); lunar gravity). Best of R repeats of the mean.
    (b) overhead-corrected ("C++-equivalent" estimate): (a) minus the binding overhead, measured as
        the IDENTICAL loop calling the SAME function with the same number of arguments on an empty
        pin.Model() (nq = nv = 0): Python loop + boost::python dispatch + eigenpy argument/return
        conversion, with ~no algorithmic work. pin.neutral(model) and `data.M` attribute access are
        timed too and reported for reference (the trivial-bound-call figures).
    ABA and CRBA exist in two conventions in Pinocchio 3+/4 (LOCAL, the default, and WORLD); both are
    timed and the FASTER one is the reference for the ratio (the conservative choice for us).
    RNEA has a single variant; FK is forwardKinematics(model, data, q, v) (placements + body
    velocities), matching ours, forward_kinematics(model, data, q, v).

Targets (ours / pinocchio-corrected): ABA <= 0.7, RNEA <= 1.0, CRBA <= 1.0; FK has no target.
Single thread: OMP/MKL/OPENBLAS/RAYON thread counts are forced to 1 before numpy/pinocchio load
(and passed to cargo).
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "RAYON_NUM_THREADS",
             "NUMEXPR_NUM_THREADS", "VECLIB_MAXIMUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import datetime  # noqa: E402
import importlib.util  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ALGOS = ["aba", "rnea", "crba", "fk"]
TARGETS = {"aba": 0.7, "rnea": 1.0, "crba": 1.0, "fk": None}
CARGO_CMD = ["cargo", "run", "--release", "-p", "lunar-dynamics", "--example", "timing"]
# Reference figures measured on this machine type (/work/shared/reference/NOTES.md), C++ -O3.
NOTES_CPP_US = {"aba": "3.45-3.64", "rnea": "1.6-1.7", "crba": "1.3-1.5", "fk": None}


def load_fixture_module():
    path = os.path.join(REPO, "scripts", "reference", "pinocchio_fixtures.py")
    spec = importlib.util.spec_from_file_location("pinocchio_fixtures", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# --------------------------------------------------------------------------------------------
# Ours
# --------------------------------------------------------------------------------------------
def run_ours(timeout):
    print(f"$ {' '.join(CARGO_CMD)}", flush=True)
    try:
        p = subprocess.run(CARGO_CMD, cwd=REPO, capture_output=True, text=True, timeout=timeout,
                           env=dict(os.environ))
    except FileNotFoundError:
        return None, "cargo not found"
    except subprocess.TimeoutExpired:
        return None, f"cargo timed out after {timeout} s"
    if p.returncode != 0:
        tail = "\n".join(p.stderr.strip().splitlines()[-5:])
        return None, f"cargo exited {p.returncode}:\n{tail}"
    for line in reversed(p.stdout.strip().splitlines()):
        try:
            d = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(d, dict) and all(f"{a}_us" in d for a in ALGOS):
            return d, None
    return None, "no JSON line with aba_us/rnea_us/crba_us/fk_us in the example's stdout"


# --------------------------------------------------------------------------------------------
# Pinocchio
# --------------------------------------------------------------------------------------------
def best_per_call_us(loop, n_calls, repeats, warm=True):
    """loop() runs n_calls calls; return min over repeats of the mean per-call time (us)."""
    if warm:
        loop()
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter_ns()
        loop()
        best = min(best, (time.perf_counter_ns() - t0) / n_calls / 1e3)
    return best


def make_loops(model, data, states, inner):
    """Per algorithm/variant: a loop over `states` (list of (q, v, x)) repeated `inner` times."""
    aba, rnea, crba, fk = pin.aba, pin.rnea, pin.crba, pin.forwardKinematics
    LOCAL, WORLD = pin.Convention.LOCAL, pin.Convention.WORLD
    m, d = model, data

    def aba_local():
        for _ in range(inner):
            for q, v, t in states:
                aba(m, d, q, v, t, LOCAL)

    def aba_world():
        for _ in range(inner):
            for q, v, t in states:
                aba(m, d, q, v, t, WORLD)

    def rnea_():
        for _ in range(inner):
            for q, v, a in states:
                rnea(m, d, q, v, a)

    def crba_local():
        for _ in range(inner):
            for q, _v, _a in states:
                crba(m, d, q, LOCAL)

    def crba_world():
        for _ in range(inner):
            for q, _v, _a in states:
                crba(m, d, q, WORLD)

    def fk_():
        for _ in range(inner):
            for q, v, _a in states:
                fk(m, d, q, v)

    return {
        ("aba", "LOCAL"): aba_local,
        ("aba", "WORLD"): aba_world,
        ("rnea", "-"): rnea_,
        ("crba", "LOCAL"): crba_local,
        ("crba", "WORLD"): crba_world,
        ("fk", "q,v"): fk_,
    }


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
        # third slot: tau for ABA, a random acceleration (same distribution) for RNEA
        states.append((cm.q_to_pin(q), cm.v_to_pin(v), cm.v_to_pin(tau)))

    empty = pin.Model()
    edata = empty.createData()
    z = np.zeros(0)
    empty_states = [(z, z, z)] * n_states
    n_calls = n_states * inner

    loops = make_loops(model, data, states, inner)
    oloops = make_loops(empty, edata, empty_states, inner)
    # Interleaved: every round times every (loop, overhead) pair once, so a burst of load from
    # elsewhere on the machine hits all algorithms alike; the best round per entry is kept.
    best = {key: [float("inf"), float("inf")] for key in loops}
    for key in loops:
        loops[key]()
        oloops[key]()
    for _ in range(repeats):
        for key in loops:
            best[key][0] = min(best[key][0], best_per_call_us(loops[key], n_calls, 1, warm=False))
            best[key][1] = min(best[key][1], best_per_call_us(oloops[key], n_calls, 1, warm=False))
    raw = {key: {"python_loop_us": t, "overhead_us": o, "corrected_us": t - o}
           for key, (t, o) in best.items()}

    # trivial bound calls, for reference
    def neutral_loop():
        f = pin.neutral
        for _ in range(inner):
            for _s in states:
                f(model)

    def data_m_loop():
        for _ in range(inner):
            for _s in states:
                data.M  # noqa: B018

    def empty_loop():
        for _ in range(inner):
            for _q, _v, _a in states:
                pass

    trivial = {
        "pin.neutral(model)": best_per_call_us(neutral_loop, n_calls, repeats),
        "data.M access": best_per_call_us(data_m_loop, n_calls, repeats),
        "empty python loop": best_per_call_us(empty_loop, n_calls, repeats),
    }
    return model, raw, trivial


# --------------------------------------------------------------------------------------------
def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--urdf", default=os.path.join(REPO, "assets", "a1", "a1.urdf"))
    ap.add_argument("--states", type=int, default=1000, help="random states per loop")
    ap.add_argument("--inner", type=int, default=20, help="passes over the states per timed loop")
    ap.add_argument("--repeats", type=int, default=15, help="timed loops; the best is kept")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--ours-json", help="use this JSON instead of running cargo")
    ap.add_argument("--skip-ours", action="store_true")
    ap.add_argument("--ours-after", type=int, default=1,
                    help="extra runs of ours after the Pinocchio side (min per algorithm is kept)")
    ap.add_argument("--cargo-timeout", type=float, default=1800.0)
    ap.add_argument("--json", default=os.path.join(REPO, "runs", "bench", "bench_dynamics.json"))
    args = ap.parse_args(argv)

    if not os.path.exists(args.urdf):
        print(f"missing URDF {args.urdf}", file=sys.stderr)
        return 1

    ours, ours_err = None, None
    if args.ours_json:
        ours = json.loads(args.ours_json)
    elif not args.skip_ours:
        ours, ours_err = run_ours(args.cargo_timeout)
        if ours_err:
            print(f"ours: not available ({ours_err})")
    else:
        ours_err = "skipped (--skip-ours)"

    model, raw, trivial = bench_pinocchio(args.urdf, args.states, args.repeats, args.inner, args.seed)

    # Run ours again after Pinocchio (already built, so fast) and keep the per-algorithm minimum:
    # both sides then see the same spread of machine load.
    ours_runs = [] if ours is None else [dict(ours)]
    if ours is not None and not args.ours_json:
        for _ in range(args.ours_after):
            again, err = run_ours(args.cargo_timeout)
            if again is not None:
                ours_runs.append(again)
        ours = {f"{a}_us": min(float(r[f"{a}_us"]) for r in ours_runs) for a in ALGOS}

    rows = []
    for algo in ALGOS:
        variants = {k[1]: v for k, v in raw.items() if k[0] == algo}
        var = min(variants, key=lambda k: variants[k]["corrected_us"])
        r = variants[var]
        o = None if ours is None else float(ours[f"{algo}_us"])
        ratio = None if o is None else o / r["corrected_us"]
        tgt = TARGETS[algo]
        status = "-" if tgt is None or ratio is None else ("PASS" if ratio <= tgt else "MISS")
        rows.append({
            "algorithm": algo, "pinocchio_variant": var, "ours_us": o,
            "pinocchio_python_loop_us": r["python_loop_us"], "binding_overhead_us": r["overhead_us"],
            "pinocchio_corrected_us": r["corrected_us"], "ratio_ours_over_corrected": ratio,
            "target": tgt, "status": status,
            "all_variants": {k: v for k, v in variants.items()},
            "notes_md_cpp_us": NOTES_CPP_US[algo],
        })

    def f(x, w=8, p=3):
        return f"{'n/a':>{w}}" if x is None else f"{x:>{w}.{p}f}"

    print()
    print(f"A1 free-flyer ({os.path.relpath(args.urdf, REPO)}, nq {model.nq}, nv {model.nv}), "
          f"pin {pin.__version__}, {args.states} states x {args.inner} passes, best of {args.repeats}, "
          f"single thread, load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} CPUs")
    hdr = (f"{'algorithm':<9} {'variant':<8} {'ours us':>8} {'pin py-loop us':>14} {'overhead us':>11} "
           f"{'pin corrected us':>16} {'ours/pin-corr':>13} {'target':>7} {'result':>6}")
    print(hdr)
    print("-" * len(hdr))
    for r in rows:
        print(f"{r['algorithm']:<9} {r['pinocchio_variant']:<8} {f(r['ours_us'])} "
              f"{f(r['pinocchio_python_loop_us'], 14)} {f(r['binding_overhead_us'], 11)} "
              f"{f(r['pinocchio_corrected_us'], 16)} {f(r['ratio_ours_over_corrected'], 13)} "
              f"{('<= ' + format(r['target'], '.1f')) if r['target'] is not None else '-':>7} {r['status']:>6}")
    print()
    print("all Pinocchio variants (python loop / overhead / corrected, us):")
    for (algo, var), v in raw.items():
        print(f"  {algo:<5} {var:<7} {v['python_loop_us']:7.3f} / {v['overhead_us']:6.3f} / {v['corrected_us']:7.3f}")
    print("trivial bound calls (per call, us, incl. loop): "
          + ", ".join(f"{k} {v:.3f}" for k, v in trivial.items()))
    print("method: 'pin corrected' = python-loop time minus the same loop calling the same binding on an "
          "empty pin.Model() (nq = nv = 0), i.e. a C++-equivalent ESTIMATE (the C++ benchmark is not in "
          "the pip wheel); variant = faster of Convention.LOCAL/WORLD where both exist.")
    print("NOTES.md C++ -O3 reference on this machine type: ABA 3.45-3.64, RNEA 1.6-1.7, CRBA 1.3-1.5 us.")
    if ours is None:
        print(f"ours: n/a -- {ours_err}")

    result = {
        "generator": "scripts/bench/bench_dynamics.py",
        "date_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "host": {"machine": platform.machine(), "processor": platform.processor(),
                 "loadavg_1_5_15": list(os.getloadavg()),
                 "cpu_count": os.cpu_count(), "python": platform.python_version()},
        "pinocchio_version": pin.__version__,
        "urdf": os.path.relpath(args.urdf, REPO),
        "nq": model.nq, "nv": model.nv,
        "settings": {"states": args.states, "inner": args.inner, "repeats": args.repeats,
                     "seed": args.seed, "threads": 1},
        "ours_command": " ".join(CARGO_CMD),
        "ours_min": ours, "ours_runs": ours_runs, "ours_error": ours_err,
        "method": ("pinocchio_python_loop_us: best-of-repeats mean per call from a Python for-loop; "
                   "binding_overhead_us: same loop, same function and argument count, on an empty "
                   "pin.Model(); pinocchio_corrected_us = difference (C++-equivalent estimate)."),
        "trivial_bound_calls_us": trivial,
        "rows": rows,
    }
    os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
    with open(args.json, "w") as fh:
        json.dump(result, fh, indent=2)
        fh.write("\n")
    print(f"wrote {os.path.relpath(args.json, REPO)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
