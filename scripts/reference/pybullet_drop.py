#!/usr/bin/env python3
"""PyBullet reference for the Lunar Leap drop protocol (pinned pybullet==3.2.7).

Drops the A1 (OUR assets/a1/a1.urdf, inertia from file, zero link/joint damping) level from a
trunk-origin height h onto a plane, explicit PD (kp 100, kd (1, 2, 2) for hip/thigh/calf) through
TORQUE_CONTROL with torques clipped to the URDF efforts, dt 1 ms, lunar gravity, 3 s logged every
10 ms. Poses are reported for the TRUNK FRAME ORIGIN (PyBullet's base pose is the inertial frame;
we convert). Columns as /work/shared/reference/drop/ref_drop_pb_pd_1ms.csv.

Friction: Bullet combines friction as the product of the two bodies' coefficients, so the plane
gets mu and every robot link 1.0 (combined = mu).

usage: pybullet_drop.py [--urdf assets/a1/a1.urdf] [--out-dir tests/fixtures]
       [--heights 0.5 0.7 0.8] [--mus 0.5 0.8] [--compare /work/shared/reference/drop/ref_drop_pb_pd_1ms.csv]
"""
import argparse
import csv
import math
import os
import sys

import pybullet as p

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
POSE = (0.0, 0.9, -1.8)
KP = 100.0
KD = (1.0, 2.0, 2.0)
TOE_RADIUS = 0.02
LEGS = ("FR", "FL", "RR", "RL")
PARTS = ("hip", "upper", "lower")


def strip_visuals(urdf):
    """PyBullet refuses a URDF whose visual meshes are missing; visuals do not affect physics,
    so load a copy without <visual> elements (written next to nothing in the tree: a temp dir)."""
    import re
    import tempfile
    text = open(urdf).read()
    stripped = re.sub(r"<visual>.*?</visual>", "", text, flags=re.S)
    if stripped == text:
        return urdf
    fd, path = tempfile.mkstemp(suffix=".urdf")
    with os.fdopen(fd, "w") as f:
        f.write(stripped)
    return path


def build(urdf, g, dt, mu, h):
    cid = p.connect(p.DIRECT)
    p.resetSimulation(physicsClientId=cid)
    p.setGravity(0, 0, -g, physicsClientId=cid)
    p.setTimeStep(dt, physicsClientId=cid)
    plane_shape = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=cid)
    plane = p.createMultiBody(0, plane_shape, physicsClientId=cid)
    p.changeDynamics(plane, -1, lateralFriction=mu, physicsClientId=cid)
    robot = p.loadURDF(strip_visuals(urdf), [0, 0, h], [0, 0, 0, 1], flags=p.URDF_USE_INERTIA_FROM_FILE,
                       physicsClientId=cid)
    n = p.getNumJoints(robot, physicsClientId=cid)
    for link in range(-1, n):
        p.changeDynamics(robot, link, linearDamping=0, angularDamping=0, jointDamping=0,
                         lateralFriction=1.0, physicsClientId=cid)
    names = {p.getJointInfo(robot, j, physicsClientId=cid)[1].decode(): j for j in range(n)}
    links = {p.getJointInfo(robot, j, physicsClientId=cid)[12].decode(): j for j in range(n)}
    joints, kd, effort, target = [], [], [], []
    for leg in LEGS:
        for i, part in enumerate(PARTS):
            j = names[f"{leg}_{part}_joint"]
            joints.append(j)
            kd.append(KD[i])
            effort.append(p.getJointInfo(robot, j, physicsClientId=cid)[10])
            target.append(POSE[i])
    toes = [links[f"{leg}_toe"] for leg in LEGS]
    # base pose: PyBullet's base frame is the inertial frame; place the TRUNK origin at (0, 0, h).
    info = p.getDynamicsInfo(robot, -1, physicsClientId=cid)
    link_from_inertial = (info[3], info[4])
    pos, orn = p.multiplyTransforms([0, 0, h], [0, 0, 0, 1], *link_from_inertial)
    p.resetBasePositionAndOrientation(robot, pos, orn, physicsClientId=cid)
    p.resetBaseVelocity(robot, [0, 0, 0], [0, 0, 0], physicsClientId=cid)
    for j, q in zip(joints, target):
        p.resetJointState(robot, j, q, 0.0, physicsClientId=cid)
    p.setJointMotorControlArray(robot, joints, p.VELOCITY_CONTROL, forces=[0.0] * len(joints),
                                physicsClientId=cid)
    return dict(cid=cid, robot=robot, plane=plane, joints=joints, kd=kd, effort=effort,
                target=target, toes=toes, link_from_inertial=link_from_inertial)


def pd_step(s):
    cid, robot = s["cid"], s["robot"]
    states = p.getJointStates(robot, s["joints"], physicsClientId=cid)
    tau = []
    for (q, qd, _, _), qt, kd, e in zip(states, s["target"], s["kd"], s["effort"]):
        t = KP * (qt - q) - kd * qd
        tau.append(max(-e, min(e, t)))
    p.setJointMotorControlArray(robot, s["joints"], p.TORQUE_CONTROL, forces=tau,
                                physicsClientId=cid)
    p.stepSimulation(physicsClientId=cid)
    return states


def row(s, t):
    cid, robot = s["cid"], s["robot"]
    pos, orn = p.getBasePositionAndOrientation(robot, physicsClientId=cid)
    inv = p.invertTransform(*s["link_from_inertial"])
    tpos, torn = p.multiplyTransforms(pos, orn, *inv)  # world_from_trunk
    rpy = p.getEulerFromQuaternion(torn)
    toe_z = min(p.getLinkState(robot, l, computeForwardKinematics=True, physicsClientId=cid)[4][2]
                for l in s["toes"]) - TOE_RADIUS
    cps = p.getContactPoints(robot, s["plane"], physicsClientId=cid)
    fn = sum(c[9] for c in cps)
    qs = [st[0] for st in p.getJointStates(robot, s["joints"], physicsClientId=cid)]
    return [t, *tpos, *rpy, toe_z, len(cps), fn, *qs]


def run(urdf, h, mu, g=1.633, dt=1e-3, duration=3.0, every=10):
    s = build(urdf, g, dt, mu, h)
    rows = [row(s, 0.0)]
    n = int(round(duration / dt))
    for k in range(1, n + 1):
        pd_step(s)
        if k % every == 0:
            rows.append(row(s, k * dt))
    p.disconnect(s["cid"])
    return rows


HEADER = ["t", "x", "y", "z", "roll", "pitch", "yaw", "toe_min_z", "ncontact", "fn_total"] + [
    f"{leg}_{part}_joint" for leg in LEGS for part in PARTS]


def write(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(HEADER)
        for r in rows:
            w.writerow([f"{v:.6f}" if isinstance(v, float) else v for v in r])


def read(path):
    with open(path) as f:
        r = csv.DictReader(f)
        return [{k: float(v) for k, v in d.items()} for d in r]


def touchdown(rows):
    for r in rows:
        if r["ncontact"] > 0:
            return r["t"]
    return float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--urdf", default=os.path.join(ROOT, "assets", "a1", "a1.urdf"))
    ap.add_argument("--out-dir", default=os.path.join(ROOT, "tests", "fixtures"))
    ap.add_argument("--heights", type=float, nargs="+", default=[0.5, 0.7, 0.8])
    ap.add_argument("--mus", type=float, nargs="+", default=[0.5, 0.8])
    ap.add_argument("--compare", default="/work/shared/reference/drop/ref_drop_pb_pd_1ms.csv")
    a = ap.parse_args()
    print(f"pybullet {p.getAPIVersion()} urdf {a.urdf}", file=sys.stderr)
    os.makedirs(a.out_dir, exist_ok=True)
    for h in a.heights:
        for mu in a.mus:
            rows = run(a.urdf, h, mu)
            path = os.path.join(a.out_dir, f"drop_pb_h{h:g}_mu{mu:g}.csv")
            write(path, rows)
            print(f"wrote {path}: final z {rows[-1][3]:.5f} fn {rows[-1][9]:.3f}")
    if a.compare and os.path.exists(a.compare):
        ours = read(os.path.join(a.out_dir, "drop_pb_h0.5_mu0.5.csv"))
        ref = read(a.compare)
        n = min(len(ours), len(ref))
        dz = [ours[i]["z"] - ref[i]["z"] for i in range(n)]
        dp = [ours[i]["pitch"] - ref[i]["pitch"] for i in range(n)]
        dq = max(abs(ours[i][k] - ref[i][k]) for i in range(n) for k in HEADER[10:])
        rms = math.sqrt(sum(d * d for d in dz) / n)
        print(f"sanity vs {a.compare}: z max|diff| {1e3 * max(map(abs, dz)):.3f} mm, "
              f"rms {1e3 * rms:.3f} mm; pitch max|diff| {max(map(abs, dp)):.4f} rad; "
              f"joints max|diff| {dq:.4f} rad; x_final diff {1e3 * (ours[n-1]['x'] - ref[n-1]['x']):.2f} mm; "
              f"touchdown ours {touchdown(ours):.3f} s ref {touchdown(ref):.3f} s")


if __name__ == "__main__":
    main()
