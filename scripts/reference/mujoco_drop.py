#!/usr/bin/env python3
"""MuJoCo reference for the Lunar Leap drop protocol (pinned mujoco==4.0.1).

The protocol of scripts/reference/pybullet_drop.py: OUR assets/a1/a1.urdf dropped level from a
trunk-origin height h onto a plane, PD kp 100, kd (1, 2, 2) for hip/thigh/calf clipped to the
URDF efforts, dt 1 ms, lunar gravity, 3 s logged every 10 ms, columns as
tests/fixtures/drop_pb_h0.5_mu0.5.csv. The model is scripts/bench/bench_sim.py's: MjSpec from
the URDF, a free joint on the trunk, a floor plane, the PD as MuJoCo actuators (gain kp, bias
-kp q - kd qdot, forcerange = effort), default solver. Friction mu on every geom (MuJoCo takes
the larger of two geoms' coefficients). Two contact variants: MuJoCo's default (solref 0.02) and
the stiffer solref 0.005, written as drop_mj_h{h}_mu{mu}.csv and drop_mj_stiff_h{h}_mu{mu}.csv.

usage: mujoco_drop.py [--out-dir tests/fixtures] [--height 0.5] [--mu 0.5]

`lunar-leap sim drop --compare tests/fixtures/drop_pb_h0.5_mu0.5.csv --compare
tests/fixtures/drop_mj_h0.5_mu0.5.csv --compare tests/fixtures/drop_mj_stiff_h0.5_mu0.5.csv`
draws the book's figure and prints the height error against each.
"""
import argparse
import csv
import math
import os

import mujoco
import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
URDF = os.path.join(ROOT, "assets", "a1", "a1.urdf")
G = 1.633
DT = 1e-3
DURATION = 3.0
LOG_EVERY = 10  # steps (10 ms)
KP = 100.0
KD = (1.0, 2.0, 2.0)
POSE = (0.0, 0.9, -1.8)
LEGS = ("FR", "FL", "RR", "RL")
PARTS = ("hip", "upper", "lower")


def build(solref, mu):
    """The bench_sim.py scene with friction `mu` and contact `solref` (None: MuJoCo's default)."""
    spec = mujoco.MjSpec.from_file(URDF)
    spec.option.timestep = DT
    spec.option.gravity = [0, 0, -G]
    spec.body("trunk").add_freejoint()
    floor = spec.worldbody.add_geom()
    floor.type = mujoco.mjtGeom.mjGEOM_PLANE
    floor.size = [0, 0, 1]
    for g in spec.geoms:
        g.friction = [mu, g.friction[1], g.friction[2]]
        if solref is not None:
            g.solref = [solref, 1.0]
    for leg in LEGS:
        for i, part in enumerate(PARTS):
            name = f"{leg}_{part}_joint"
            j = spec.joint(name)
            effort = j.actfrcrange[1] if j.actfrclimited else 0.0
            a = spec.add_actuator()
            a.name = name
            a.target = name
            a.trntype = mujoco.mjtTrn.mjTRN_JOINT
            a.gaintype = mujoco.mjtGain.mjGAIN_FIXED
            a.gainprm[0] = KP
            a.biastype = mujoco.mjtBias.mjBIAS_AFFINE
            a.biasprm[0:3] = [0.0, -KP, -KD[i]]
            if effort > 0:
                a.forcelimited = True
                a.forcerange = [-effort, effort]
    return spec.compile()


def rpy(qw, qx, qy, qz):
    """Roll, pitch, yaw (ZYX) of a unit quaternion."""
    roll = math.atan2(2 * (qw * qx + qy * qz), 1 - 2 * (qx * qx + qy * qy))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (qw * qy - qz * qx))))
    yaw = math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
    return roll, pitch, yaw


def drop(m, h):
    """The logged rows of one drop from trunk height `h`."""
    d = mujoco.MjData(m)
    d.qpos[:3] = [0, 0, h]
    d.qpos[3:7] = [1, 0, 0, 0]
    adr, ctrl = [], []
    for leg in LEGS:
        for i, part in enumerate(PARTS):
            jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"{leg}_{part}_joint")
            adr.append(m.jnt_qposadr[jid])
            d.qpos[m.jnt_qposadr[jid]] = POSE[i]
            ctrl.append(POSE[i])
    d.ctrl[:] = ctrl
    mujoco.mj_forward(m, d)
    spheres = [g for g in range(m.ngeom) if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE]
    force = np.zeros(6)
    rows = []
    for step in range(int(round(DURATION / DT)) + 1):
        if step % LOG_EVERY == 0:
            fn = 0.0
            for c in range(d.ncon):
                mujoco.mj_contactForce(m, d, c, force)
                fn += force[0]
            toe = min(d.geom_xpos[g][2] - m.geom_size[g][0] for g in spheres) if spheres else float("nan")
            x, y, z = d.qpos[:3]
            rows.append([step * DT, x, y, z, *rpy(*d.qpos[3:7]), toe, int(d.ncon), fn,
                         *[d.qpos[a] for a in adr]])
        mujoco.mj_step(m, d)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out-dir", default=os.path.join(ROOT, "tests", "fixtures"))
    ap.add_argument("--height", type=float, default=0.5)
    ap.add_argument("--mu", type=float, default=0.5)
    a = ap.parse_args()
    header = ["t", "x", "y", "z", "roll", "pitch", "yaw", "toe_min_z", "ncontact", "fn_total"]
    header += [f"{leg}_{part}_joint" for leg in LEGS for part in PARTS]
    for name, solref in (("mj", None), ("mj_stiff", 0.005)):
        rows = drop(build(solref, a.mu), a.height)
        path = os.path.join(a.out_dir, f"drop_{name}_h{a.height}_mu{a.mu}.csv")
        with open(path, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(header)
            for r in rows:
                w.writerow([f"{v:.6f}" if isinstance(v, float) else v for v in r])
        z = [r[3] for r in rows]
        print(f"{path}: {len(rows)} rows, z final {z[-1]:.4f} m, min {min(z):.4f} m")


if __name__ == "__main__":
    main()
