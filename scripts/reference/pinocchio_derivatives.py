#!/usr/bin/env python3
"""Generate Pinocchio reference fixtures for the analytic RNEA / ABA derivatives.

What
    For three robots (A1 floating, arm7 fixed, a random 30-link tree floating), draw seeded
    random states (q, v, tau, a) and compute with Pinocchio (pin 4.1.0):
      - pin.computeABADerivatives(q, v, tau)  -> daba_dq, daba_dv, daba_dtau (= M^-1)
      - pin.computeRNEADerivatives(q, v, a)   -> drnea_dq, drnea_dv, drnea_da (= M)
    Pinocchio fills only the upper triangle of M and M^-1: both are symmetrised from it.
    Rows and columns are in OUR coordinate order (URDF joint document order, mapped by joint
    NAME; see scripts/reference/pinocchio_fixtures.py, whose CoordMap and sampler are reused).
    Columns of d/dq are tangent: Pinocchio's free-flyer convention q (+) dq, dq = [linear,
    angular] in the base frame; a continuous joint is one angle (Pinocchio: cos, sin; nv 1).
    Rigid-body dynamics only (no URDF damping/friction), no external forces, lunar gravity.

How to run (from the repo root)
    pip install -r ../shared/reference/requirements-peers.txt
    cargo run --release -p lunar-model --example random_urdf -- 7 30 > tests/fixtures/random_tree_7_30.urdf
    python3 scripts/reference/pinocchio_derivatives.py        # -> tests/fixtures/pinocchio_derivatives.json

Sampling: as pinocchio_fixtures.py (joints within limits, random base pose, v ~ N(0,1) scaled,
tau ~ N(0, 5^2)); a ~ N(0, 1). numpy default_rng(seed) per robot, seeds below.
urdfdom prints "Could not parse collision element" for the random tree's capsules: harmless, the
collision geometry plays no part in the dynamics.
Self-check: daba_dtau equals inv(M) and M daba_dq = -drnea_dq at a = aba(q, v, tau), to 1e-9.
"""

from __future__ import annotations

import json
import os
import sys

import numpy as np
import pinocchio as pin

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pinocchio_fixtures import GRAVITY, CoordMap, rel_path, sample_state, urdf_joints  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
OUT = os.path.join(REPO, "tests", "fixtures", "pinocchio_derivatives.json")
ROBOTS = [
    # (urdf, base, seed, states)
    ("assets/a1/a1.urdf", "floating", 11, 4),
    ("assets/arm7/arm7.urdf", "fixed", 12, 4),
    ("tests/fixtures/random_tree_7_30.urdf", "floating", 13, 2),
]


def sym_upper(m):
    m = np.asarray(m).copy()
    return np.triu(m) + np.triu(m, 1).T


def fl(x):
    return [float(a) for a in x]


def mat(m):
    return [fl(row) for row in m]


def robot(urdf, base, seed, n):
    path = os.path.join(REPO, urdf)
    floating = base == "floating"
    model = (
        pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer()) if floating else pin.buildModelFromUrdf(path)
    )
    model.gravity.linear = GRAVITY.copy()
    data = model.createData()
    joints = urdf_joints(path)
    cm = CoordMap(model, joints, floating)
    rng = np.random.default_rng(seed)
    states, worst = [], 0.0
    for _ in range(n):
        q, v, tau = sample_state(rng, cm)
        a = rng.normal(size=cm.nv)
        qp, vp, tp, ap = cm.q_to_pin(q), cm.v_to_pin(v), cm.v_to_pin(tau), cm.v_to_pin(a)
        dq, dv, dtau = (np.array(x) for x in pin.computeABADerivatives(model, data, qp, vp, tp))
        qdd = np.array(data.ddq)
        minv = sym_upper(dtau)
        M = sym_upper(pin.crba(model, data, qp))
        worst = max(worst, np.max(np.abs(minv @ M - np.eye(cm.nv))))
        rq, rv, _ = (np.array(x) for x in pin.computeRNEADerivatives(model, data, qp, vp, qdd))
        worst = max(worst, np.max(np.abs(M @ dq + rq)) / max(1.0, np.max(np.abs(rq))))
        rq, rv, ra = (np.array(x) for x in pin.computeRNEADerivatives(model, data, qp, vp, ap))
        mp = cm.mat_from_pin
        states.append(
            {
                "q": fl(q),
                "v": fl(v),
                "tau": fl(tau),
                "a": fl(a),
                "daba_dq": mat(mp(dq)),
                "daba_dv": mat(mp(dv)),
                "daba_dtau": mat(mp(minv)),
                "drnea_dq": mat(mp(rq)),
                "drnea_dv": mat(mp(rv)),
                "drnea_da": mat(mp(sym_upper(ra))),
            }
        )
    print(f"{urdf}: {base}, nv {cm.nv}, {n} states, seed {seed}; self-check max {worst:.2e}")
    assert worst < 1e-9, worst
    return {
        "urdf": rel_path(path),
        "base": base,
        "seed": seed,
        "joint_names": [j["name"] for j in joints],
        "states": states,
    }


def main():
    robots = [robot(*r) for r in ROBOTS]
    doc = {
        "generator": "scripts/reference/pinocchio_derivatives.py",
        "pinocchio_version": pin.__version__,
        "gravity": fl(GRAVITY),
        "conventions": "rows/cols in our coordinate order; d/dq columns tangent (free flyer: "
        "[linear, angular] base frame); M and M^-1 symmetrised from Pinocchio's upper triangle",
        "robots": robots,
    }
    with open(OUT, "w") as f:
        json.dump(doc, f, separators=(",", ":"))
        f.write("\n")
    print(f"-> {rel_path(OUT)} ({os.path.getsize(OUT) / 1024:.0f} KiB)")


if __name__ == "__main__":
    main()
