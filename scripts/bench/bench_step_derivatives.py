#!/usr/bin/env python3
"""Time Lunar Leap's step Jacobians against MuJoCo's mjd_transitionFD on the same A1 scene, in
the same run, print the ratios, and compare values where the two models agree.

Usage (from the repo root)
    pip install -r ../shared/reference/requirements-peers.txt
    python3 scripts/bench/bench_step_derivatives.py      # builds + runs ours, then MuJoCo
    Output: a table on stdout and runs/bench/bench_step_derivatives.json (--json PATH to change).

Scene (as scripts/bench/bench_sim.py): OUR assets/a1/a1.urdf, free-floating trunk, ground plane,
lunar gravity, dt 1 ms, standing on four feet at (0, 0.9, -1.8) under PD kp 100, kd (1, 2, 2),
clipped to the URDF efforts.

Ours    `cargo run --release -p lunar-sim --example step_derivatives_timing`: World::step and
        World::step_derivatives (one step plus A = dx+/dx, B = dx+/du, analytic, both integrators),
        best of 40 batches of 200 calls.
MuJoCo  the bench_sim.py model (PD as actuators, ctrl = targets), mj_step and
        mjd_transitionFD(m, d, eps=1e-6, centered) -> A, B, best of R repeats of N calls from the
        same state; forward differences (flg_centered = 0) timed too. The loop is Python (state reset
        + call), which adds a few us to every MuJoCo figure: negligible for mjd_transitionFD, not
        for mj_step (bench_sim.py times mj_step without Python in the loop).
        MuJoCo's A has the same shape (2nv x 2nv); its contact model differs (soft constraints),
        so values are compared only in FREE FLIGHT (no contact), semi-implicit Euler on both
        sides: the joint blocks d v+_joint / d (q_joint, v_joint, targets), in which the free
        joint's velocity conventions (MuJoCo: world linear velocity) play no part
        (`cargo run --release -p lunar-sim --example step_jacobian_flight` gives ours).
There is no speed target in the issue for this row; it is reported side by side.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import datetime  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import subprocess  # noqa: E402
import time  # noqa: E402

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
URDF = os.path.join(REPO, "assets", "a1", "a1.urdf")
G, DT, KP, KD = 1.633, 1e-3, 100.0, (1.0, 2.0, 2.0)
POSE = (0.0, 0.9, -1.8)
LEGS, PARTS = ("FR", "FL", "RR", "RL"), ("hip", "upper", "lower")
STAND_Z = 0.2686


def cargo_json(example):
    res = subprocess.run(["cargo", "run", "--release", "-q", "-p", "lunar-sim", "--example", example],
                         cwd=REPO, check=True, capture_output=True, text=True)
    for line in reversed(res.stdout.splitlines()):
        try:
            return json.loads(line)
        except json.JSONDecodeError:
            continue
    raise SystemExit(f"no JSON from {example}")


def build(integrator):
    spec = mujoco.MjSpec.from_file(URDF)
    spec.option.timestep = DT
    spec.option.gravity = [0, 0, -G]
    spec.option.integrator = integrator
    spec.body("trunk").add_freejoint()
    floor = spec.worldbody.add_geom()
    floor.type = mujoco.mjtGeom.mjGEOM_PLANE
    floor.size = [0, 0, 1]
    for leg in LEGS:
        for i, part in enumerate(PARTS):
            name = f"{leg}_{part}_joint"
            j = spec.joint(name)
            effort = j.actfrcrange[1] if j.actfrclimited else 0.0
            a = spec.add_actuator()
            a.name, a.target = name, name
            a.trntype = mujoco.mjtTrn.mjTRN_JOINT
            a.gaintype = mujoco.mjtGain.mjGAIN_FIXED
            a.gainprm[0] = KP
            a.biastype = mujoco.mjtBias.mjBIAS_AFFINE
            a.biasprm[0:3] = [0.0, -KP, -KD[i]]
            if effort > 0:
                a.forcelimited = True
                a.forcerange = [-effort, effort]
    m = spec.compile()
    jids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"{leg}_{part}_joint")
            for leg in LEGS for part in PARTS]
    return m, jids


def standing(m, jids):
    d = mujoco.MjData(m)
    d.qpos[:3] = [0, 0, STAND_Z]
    d.qpos[3:7] = [1, 0, 0, 0]
    for k, jid in enumerate(jids):
        d.qpos[m.jnt_qposadr[jid]] = POSE[k % 3]
        d.ctrl[k] = POSE[k % 3]
    mujoco.mj_step(m, d, nstep=2000)
    return d


def time_mujoco(m, d, n, repeats):
    nx = 2 * m.nv + m.na
    A, B = np.zeros((nx, nx)), np.zeros((nx, m.nu))
    q0, v0 = d.qpos.copy(), d.qvel.copy()
    out = {}
    for label, fn in (
        ("step", lambda: mujoco.mj_step(m, d)),
        ("transition_fd_centered", lambda: mujoco.mjd_transitionFD(m, d, 1e-6, 1, A, B, None, None)),
        ("transition_fd_forward", lambda: mujoco.mjd_transitionFD(m, d, 1e-6, 0, A, B, None, None)),
    ):
        best = float("inf")
        for _ in range(repeats):
            t = time.perf_counter()
            for _ in range(n):
                d.qpos[:], d.qvel[:] = q0, v0
                fn()
            best = min(best, (time.perf_counter() - t) / n)
        out[f"{label}_us"] = best * 1e6
    return out, int(d.ncon)


def flight_values(ours):
    m, jids = build(mujoco.mjtIntegrator.mjINT_EULER)
    d = mujoco.MjData(m)
    q, v, u = (np.array(ours[k]) for k in ("q", "v", "u"))
    d.qpos[:3], d.qpos[3:7] = q[:3], [q[6], q[3], q[4], q[5]]
    d.qvel[:6] = v[:6]  # identity orientation: base-frame and world linear velocity agree
    for k, jid in enumerate(jids):
        d.qpos[m.jnt_qposadr[jid]] = q[7 + k]
        d.qvel[m.jnt_dofadr[jid]] = v[6 + k]
    d.ctrl[:] = u
    mujoco.mj_forward(m, d)
    assert d.ncon == 0, "flight state must have no contact"
    nv = m.nv
    A, B = np.zeros((2 * nv, 2 * nv)), np.zeros((2 * nv, m.nu))
    mujoco.mjd_transitionFD(m, d, 1e-6, 1, A, B, None, None)
    dof = [m.jnt_dofadr[j] for j in jids]
    act = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"{leg}_{part}_joint")
           for leg in LEGS for part in PARTS]
    rows = [nv + i for i in dof]
    blocks = {"dvdq": A[np.ix_(rows, dof)], "dvdv": A[np.ix_(rows, [nv + i for i in dof])],
              "dvdu": B[np.ix_(rows, act)]}
    errs = {}
    for k, mj in blocks.items():
        o = np.array(ours[k])
        errs[k] = float(np.linalg.norm(o - mj) / np.linalg.norm(mj))
    return errs


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--calls", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=40)
    ap.add_argument("--json", default=os.path.join(REPO, "runs", "bench", "bench_step_derivatives.json"))
    args = ap.parse_args()

    runs = [cargo_json("step_derivatives_timing")]
    mj = {}
    for label, integ in (("implicit", mujoco.mjtIntegrator.mjINT_IMPLICITFAST),
                         ("euler", mujoco.mjtIntegrator.mjINT_EULER)):
        m, jids = build(integ)
        d = standing(m, jids)
        mj[label], ncon = time_mujoco(m, d, args.calls, args.repeats)
        mj[label]["ncon"] = ncon
    runs.append(cargo_json("step_derivatives_timing"))
    ours = {k: min(r[k] for r in runs) for k in runs[0]}
    errs = flight_values(cargo_json("step_jacobian_flight"))

    rows = []
    for ours_key, mj_key in (("implicit_damping", "implicit"), ("semi_implicit_euler", "euler")):
        o_step, o_der = ours[f"{ours_key}_step_us"], ours[f"{ours_key}_step_derivatives_us"]
        p = mj[mj_key]
        rows.append({
            "ours_integrator": ours_key, "mujoco_integrator": mj_key, "mujoco_contacts": p["ncon"],
            "ours_step_us": o_step, "ours_step_derivatives_us": o_der,
            "mujoco_step_us": p["step_us"],
            "mujoco_transition_fd_centered_us": p["transition_fd_centered_us"],
            "mujoco_transition_fd_forward_us": p["transition_fd_forward_us"],
            "ratio_vs_centered": o_der / p["transition_fd_centered_us"],
            "ratio_vs_forward": o_der / p["transition_fd_forward_us"],
            "ours_derivatives_over_step": o_der / o_step,
        })
    print(f"\nA1 standing on 4 feet, dt 1 ms, mujoco {mujoco.__version__}, single thread, "
          f"load {os.getloadavg()[0]:.2f}")
    hdr = (f"{'ours / mujoco':<32} {'ours step':>9} {'ours A,B':>9} {'mj step':>8} {'mj FD ctr':>10} "
           f"{'mj FD fwd':>10} {'ours/ctr':>9} {'ours/fwd':>9}")
    print(hdr)
    print("-" * len(hdr))
    for r in rows:
        print(f"{r['ours_integrator'] + ' / ' + r['mujoco_integrator']:<32} {r['ours_step_us']:9.2f} "
              f"{r['ours_step_derivatives_us']:9.2f} {r['mujoco_step_us']:8.2f} "
              f"{r['mujoco_transition_fd_centered_us']:10.2f} {r['mujoco_transition_fd_forward_us']:10.2f} "
              f"{r['ratio_vs_centered']:9.3f} {r['ratio_vs_forward']:9.3f}")
    print("free-flight joint blocks, ours (analytic) vs MuJoCo mjd_transitionFD (centered, eps 1e-6), "
          "relative Frobenius: " + ", ".join(f"{k} {v:.2e}" for k, v in errs.items()))
    result = {
        "generator": "scripts/bench/bench_step_derivatives.py",
        "date_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "host": {"machine": platform.machine(), "loadavg_1_5_15": list(os.getloadavg()),
                 "cpu_count": os.cpu_count(), "python": platform.python_version()},
        "mujoco_version": mujoco.__version__,
        "settings": {"calls": args.calls, "repeats": args.repeats, "dt": DT, "eps": 1e-6},
        "ours_runs": runs, "ours_min": ours, "mujoco": mj, "rows": rows,
        "flight_value_errors": errs,
    }
    os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
    with open(args.json, "w") as fh:
        json.dump(result, fh, indent=2)
        fh.write("\n")
    print(f"-> {os.path.relpath(args.json, REPO)}")


if __name__ == "__main__":
    main()
