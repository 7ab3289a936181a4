#!/usr/bin/env python3
"""Loader conformance fixtures (issue 27): does Pinocchio build each robot description we can
ship, and what does it compute on it?

What
    Every robot description the project can ship or install with a free licence:
      - the URDFs under assets/ (ours);
      - every URDF in the pybullet_data package that `pip install pybullet==3.2.7` installs
        (zlib, Bullet Physics; a few with their own licence file, copied beside them), except
        random_urdfs/ (1000 procedurally generated single-link objects: skipped, they add
        nothing a loader could get wrong that the others do not) and any file over
        MAX_BYTES (none at 3.2.7; skipped and listed, if any).
    The pybullet_data files are copied verbatim (no meshes) to tests/fixtures/conformance/
    pybullet_data/<same relative path>, so the Rust test needs no Python.
    Each is built with a free-flyer root, pin.buildModelFromUrdf(path, JointModelFreeFlyer())
    (pin 4.1.0), lunar gravity. Recorded per file: whether Pinocchio builds it (and urdfdom's
    last error line if not) and, when it does, STATES seeded random states (sampling and
    coordinate order of pinocchio_fixtures.py: our q / v order, continuous joints as one angle;
    limits beyond 1e4 in magnitude read as unbounded) with M (crba), nle, ABA and RNEA, plus
    the smallest eigenvalue of M relative to its largest (a singular or indefinite model shows
    here; non-finite numbers are written as null).
    Output: tests/fixtures/conformance/pinocchio_conformance.json, one robot per line.

How to run (from the repo root, in a venv with scripts/reference/requirements.txt)
    python3 scripts/reference/pinocchio_conformance.py            # copy the URDFs, write the JSON
    Options: --states N (default 2), --no-copy (use the copies already in tests/fixtures).
"""

from __future__ import annotations

import argparse
import glob
import json
import math
import os
import shutil
import sys
import tempfile
import zlib

import numpy as np
import pinocchio as pin

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pinocchio_fixtures import GRAVITY, MOVABLE, CoordMap, fl, sample_state  # noqa: E402
import xml.etree.ElementTree as ET  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
GENERATOR = "scripts/reference/pinocchio_conformance.py"
DEST = "tests/fixtures/conformance/pybullet_data"
OUT = "tests/fixtures/conformance/pinocchio_conformance.json"
MAX_BYTES = 200_000
UNBOUNDED = 1e4
SKIPPED_DIRS = ("random_urdfs/",)
LICENCES = ("laikago/license.txt", "domino/license.txt", "bicycle/LICENSE.txt", "franka_panda/LICENSE.txt")


def pybullet_files():
    import pybullet_data

    root = pybullet_data.getDataPath()
    files = sorted(os.path.relpath(f, root) for f in glob.glob(os.path.join(root, "**", "*.urdf"), recursive=True))
    return root, files


def build(path):
    """(model or None, last urdfdom error line) with urdfdom's stderr captured."""
    with tempfile.TemporaryFile(mode="w+") as tmp:
        saved = os.dup(2)
        os.dup2(tmp.fileno(), 2)
        try:
            model = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())
            err = None
        except Exception as e:  # pinocchio raises ValueError / RuntimeError
            model, err = None, str(e)
        finally:
            sys.stderr.flush()
            os.dup2(saved, 2)
            os.close(saved)
        tmp.seek(0)
        lines = [l.strip() for l in tmp.read().splitlines() if l.strip().startswith("Error:")]
    if model is None and lines:
        err = lines[0].removeprefix("Error:").strip()
    return model, err


def urdf_joints(path):
    """pinocchio_fixtures.urdf_joints, tolerating text before the XML declaration (as urdfdom
    does; cube_small.urdf starts with a blank line)."""
    with open(path) as f:
        root = ET.fromstring(f.read().lstrip())
    joints = []
    for j in root.iter("joint"):
        jtype = j.get("type")
        if jtype not in MOVABLE:
            continue
        lim = j.find("limit")
        lower = upper = None
        if jtype != "continuous" and lim is not None:
            lo, up = lim.get("lower"), lim.get("upper")
            if lo is not None and up is not None and float(up) > float(lo):
                lower, upper = float(lo), float(up)
        joints.append({"name": j.get("name"), "type": jtype, "lower": lower, "upper": upper})
    return joints


def finite_or_none(x):
    return [float(a) if math.isfinite(a) else None for a in np.asarray(x, dtype=float).ravel()]


def states_for(path, model, n, seed):
    joints = urdf_joints(path)
    for j in joints:
        if j["lower"] is not None and (abs(j["lower"]) > UNBOUNDED or abs(j["upper"]) > UNBOUNDED):
            j["lower"] = j["upper"] = None
    model.gravity.linear = GRAVITY.copy()
    data = model.createData()
    cm = CoordMap(model, joints, True)
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        q, v, tau, a = sample_state(rng, cm)
        qp, vp, tp, ap = cm.q_to_pin(q), cm.v_to_pin(v), cm.v_to_pin(tau), cm.v_to_pin(a)
        Mp = pin.crba(model, data, qp).copy()
        Mp = np.triu(Mp) + np.triu(Mp, 1).T
        nle = pin.nonLinearEffects(model, data, qp, vp).copy()
        with np.errstate(all="ignore"):
            qdd = pin.aba(model, data, qp, vp, tp).copy()
        rnea = pin.rnea(model, data, qp, vp, ap).copy()
        M = cm.mat_from_pin(Mp)
        eig = np.linalg.eigvalsh(M)
        out.append(
            {
                "q": fl(q),
                "v": fl(v),
                "tau": fl(tau),
                "a": fl(a),
                "mass_matrix": finite_or_none(M),
                "nle": finite_or_none(cm.v_from_pin(nle)),
                "qdd": finite_or_none(cm.v_from_pin(qdd)),
                "rnea": finite_or_none(cm.v_from_pin(rnea)),
                "m_min_eig_rel": float(eig[0] / max(abs(eig[-1]), 1e-300)),
            }
        )
    return [j["name"] for j in joints], out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--states", type=int, default=2)
    ap.add_argument("--no-copy", action="store_true")
    args = ap.parse_args(argv)

    src, files = pybullet_files()
    inputs, skipped = [], []
    for rel in files:
        if rel.startswith(SKIPPED_DIRS):
            continue
        if os.path.getsize(os.path.join(src, rel)) > MAX_BYTES:
            skipped.append({"file": f"pybullet_data/{rel}", "why": f"over {MAX_BYTES} bytes"})
            continue
        dst = os.path.join(REPO, DEST, rel)
        if not args.no_copy:
            os.makedirs(os.path.dirname(dst), exist_ok=True)
            shutil.copyfile(os.path.join(src, rel), dst)
        inputs.append(os.path.relpath(dst, REPO))
    if not args.no_copy:
        for rel in LICENCES:
            shutil.copyfile(os.path.join(src, rel), os.path.join(REPO, DEST, rel))
    n_random = sum(rel.startswith(SKIPPED_DIRS) for rel in files)
    skipped.insert(0, {"file": "pybullet_data/random_urdfs/*", "why": f"{n_random} procedurally generated single-link objects"})
    ours = sorted(os.path.relpath(p, REPO) for p in glob.glob(os.path.join(REPO, "assets", "**", "*.urdf"), recursive=True))

    robots = []
    for rel in ours + inputs:
        path = os.path.join(REPO, rel)
        model, err = build(path)
        entry = {"urdf": rel.replace(os.sep, "/"), "pinocchio_loads": model is not None}
        if model is None:
            entry["pinocchio_error"] = err
        else:
            seed = zlib.crc32(entry["urdf"].encode())
            try:
                names, states = states_for(path, model, args.states, seed)
                entry.update({"nq": model.nq, "nv": model.nv, "seed": seed, "joint_names": names, "states": states})
            except (AssertionError, SystemExit) as e:  # a joint our layout cannot map
                entry.update({"states": [], "note": f"no states: {e}"})
        robots.append(entry)
        status = "builds" if model is not None else f"refused: {err}"
        print(f"{entry['urdf']}: {status}")

    lines = ["{"]
    header = {
        "generator": GENERATOR,
        "pinocchio_version": pin.__version__,
        "base": "floating (free flyer)",
        "gravity": fl(GRAVITY),
        "conventions": "as tests/fixtures/pinocchio_*.json (scripts/reference/pinocchio_fixtures.py); mass_matrix row-major; null = not finite",
        "skipped": skipped,
    }
    for k, val in header.items():
        lines.append(f"  {json.dumps(k)}: {json.dumps(val)},")
    lines.append('  "robots": [')
    for i, r in enumerate(robots):
        lines.append("    " + json.dumps(r) + ("," if i + 1 < len(robots) else ""))
    lines += ["  ]", "}"]
    out = os.path.join(REPO, OUT)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    built = sum(r["pinocchio_loads"] for r in robots)
    print(f"{built} of {len(robots)} built by Pinocchio {pin.__version__} -> {OUT} ({os.path.getsize(out)} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
