#!/usr/bin/env python3
"""Generate Pinocchio reference fixtures for the Lunar Leap dynamics tests.

What
    For a URDF robot, draw seeded random states (q, v, tau) and compute with Pinocchio
    (pin 4.1.0):
      - joint-space mass matrix M(q)            (pin.crba, upper triangle symmetrised)
      - nonlinear effects   nle = C(q,v)v + g(q) (pin.nonLinearEffects)
      - forward dynamics    qdd = ABA(q,v,tau)   (pin.aba)
      - inverse dynamics    tau_rnea = RNEA(q,v,a) for a random a (pin.rnea)
      - kinetic energy      (pin.computeKineticEnergy)
      - potential energy    (pin.computePotentialEnergy) = -sum_i m_i g . c_i,
        i.e. m*|g|*z_com for g = (0,0,-g), zero at the world origin z = 0.
      - frame placements    world_from_frame of up to FRAMES_PER_ROBOT URDF links (the leaves
                            first, in document order), pin.updateFramePlacements: rotation
                            (3x3, row-major) and translation
      - frame Jacobians     6 x nv, LOCAL_WORLD_ALIGNED (rows [linear; angular] of the frame
                            origin, world axes; columns in our v order), pin.computeFrameJacobian
    Everything is written in OUR coordinate order (see crates/model/src/model.rs):
      floating base  q = [x y z qx qy qz qw, joints], v = [lin, ang (both in the BASE frame), joint rates]
                     -- identical to Pinocchio's free-flyer layout, base block first;
      fixed base     q = [joints], v = [joint rates];
      joints         = movable <joint> elements (revolute / continuous / prismatic) in URDF
                       DOCUMENT order. Pinocchio orders them depth-first by subtree (A1: FL, FR,
                       RL, RR instead of the file's FR, FL, RR, RL), so every joint is mapped by
                       NAME through model.getJointId(name) -> idx_q / idx_v.
      continuous     one coordinate (the angle) in our q; Pinocchio gets (cos, sin) (nq 2, nv 1).
    Rigid-body dynamics only: URDF <dynamics damping/friction> (arm7 has some) is NOT applied,
    as in Pinocchio's aba / nonLinearEffects; compare against our algorithms without passive terms.
    tau has nv entries; for a floating base the first 6 are a wrench applied on the base
    (force, torque; base frame, dual to v) -- drawn random too, so ABA's base block is exercised.
    The Rust tests read the committed JSON; CI needs no Python.

How to run (from the repo root)
    pip install -r ../shared/reference/requirements-peers.txt   # or scripts/reference/requirements.txt (same pins)
    python3 scripts/reference/pinocchio_fixtures.py             # both default robots
    python3 scripts/reference/pinocchio_fixtures.py --urdf assets/a1/a1.urdf --out tests/fixtures/pinocchio_a1.json
    Options: --urdf PATH (repeatable, with matching --out), --base floating|fixed|auto,
             --states N, --seed S, --mujoco / --no-mujoco (MuJoCo cross-check of qdd, print only; on by default).
    Defaults: assets/a1/a1.urdf  -> tests/fixtures/pinocchio_a1.json   (floating, 64 states, seed 1)
              assets/arm7/arm7.urdf -> tests/fixtures/pinocchio_arm7.json (fixed, 64 states, seed 2)

Robots (DEFAULTS): our assets (A1, arm7), URDFs copied verbatim from the pybullet_data package
(pybullet 3.2.7) into tests/fixtures/urdf/pybullet_data/ (see PROVENANCE.md there; --copy-urdfs
refreshes them from the installed package), and a humanoid-like tree this script writes itself
(tests/fixtures/urdf/humanoid_tree.urdf: massless frames, point-mass hands).

Seeds / sampling (numpy.random.default_rng(seed), drawn in this order per state)
    joint positions  U[lower, upper] from the URDF limits; U[-pi, pi] for continuous/unbounded
    base position    U[-1, 1]^3 (m)                     (floating only)
    base quaternion  normalised N(0, I4) (uniform on SO(3)), stored [qx qy qz qw], qw >= 0
    v                N(0, 1) * 1.0 (base linear, m/s), * 1.0 (base angular, rad/s), * 2.0 (joints)
    tau              N(0, 5^2) for all nv entries
    a                N(0, 1) for all nv entries (the RNEA acceleration)
    Gravity is lunar, (0, 0, -1.633) m/s^2, for every robot (written in the JSON).

Self-check: qdd = M^-1 (tau - nle) recomputed in our order must match ABA to 1e-10 relative
(max |diff| / max(1, max |qdd|)); the max error is printed and asserted.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
GENERATOR = "scripts/reference/pinocchio_fixtures.py"
GRAVITY = np.array([0.0, 0.0, -1.633])
MOVABLE = ("revolute", "continuous", "prismatic")
V_SCALE_LIN, V_SCALE_ANG, V_SCALE_JOINT = 1.0, 1.0, 2.0
TAU_STD = 5.0
SELF_CHECK_TOL = 1e-10
FRAMES_PER_ROBOT = 3

PB = "tests/fixtures/urdf/pybullet_data"
DEFAULTS = [
    # (urdf, out, base, seed, states)
    ("assets/a1/a1.urdf", "tests/fixtures/pinocchio_a1.json", "floating", 1, 8),
    ("assets/arm7/arm7.urdf", "tests/fixtures/pinocchio_arm7.json", "fixed", 2, 8),
    (f"{PB}/panda.urdf", "tests/fixtures/pinocchio_panda.json", "fixed", 3, 3),
    (f"{PB}/kuka_iiwa.urdf", "tests/fixtures/pinocchio_kuka_iiwa.json", "fixed", 4, 3),
    (f"{PB}/cartpole.urdf", "tests/fixtures/pinocchio_cartpole.json", "fixed", 5, 3),
    (f"{PB}/laikago_toes.urdf", "tests/fixtures/pinocchio_laikago.json", "floating", 6, 3),
    (f"{PB}/aliengo.urdf", "tests/fixtures/pinocchio_aliengo.json", "floating", 7, 3),
    (f"{PB}/minitaur.urdf", "tests/fixtures/pinocchio_minitaur.json", "floating", 8, 3),
    (f"{PB}/r2d2.urdf", "tests/fixtures/pinocchio_r2d2.json", "floating", 9, 3),
    ("tests/fixtures/urdf/humanoid_tree.urdf", "tests/fixtures/pinocchio_humanoid_tree.json", "floating", 10, 3),
]

# (file in the installed pybullet_data package, name under tests/fixtures/urdf/pybullet_data)
PYBULLET_URDFS = [
    ("franka_panda/panda.urdf", "panda.urdf"),
    ("franka_panda/LICENSE.txt", "panda.LICENSE.txt"),
    ("kuka_iiwa/model.urdf", "kuka_iiwa.urdf"),
    ("cartpole.urdf", "cartpole.urdf"),
    ("laikago/laikago_toes.urdf", "laikago_toes.urdf"),
    ("laikago/license.txt", "laikago.license.txt"),
    ("aliengo/aliengo.urdf", "aliengo.urdf"),
    ("quadruped/minitaur.urdf", "minitaur.urdf"),
    ("r2d2.urdf", "r2d2.urdf"),
]


# --------------------------------------------------------------------------------------------
# URDF parsing (our joint order)
# --------------------------------------------------------------------------------------------
def urdf_joints(path):
    """Movable joints in document order: list of dicts(name, type, lower, upper)."""
    root = ET.parse(path).getroot()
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


def urdf_links(path):
    """Link names in document order and the set of links that are some joint's parent."""
    root = ET.parse(path).getroot()
    links = [l.get("name") for l in root.iter("link")]
    parents = {j.find("parent").get("link") for j in root.iter("joint")}
    return links, parents


def pick_frames(path):
    """Up to FRAMES_PER_ROBOT links: leaves first (document order), then the other links."""
    links, parents = urdf_links(path)
    leaves = [l for l in links if l not in parents]
    rest = [l for l in reversed(links) if l in parents]
    return (leaves + rest)[:FRAMES_PER_ROBOT]


def rel_path(path):
    a = os.path.abspath(path)
    if a.startswith(REPO + os.sep):
        return os.path.relpath(a, REPO).replace(os.sep, "/")
    return path


# --------------------------------------------------------------------------------------------
# Coordinate maps between our order and Pinocchio's
# --------------------------------------------------------------------------------------------
class CoordMap:
    def __init__(self, model, joints, floating):
        self.model = model
        self.joints = joints
        self.floating = floating
        nb_q, nb_v = (7, 6) if floating else (0, 0)
        self.nb_q, self.nb_v = nb_q, nb_v
        self.nq = nb_q + len(joints)  # our nq (continuous = 1 coordinate)
        self.nv = nb_v + len(joints)
        assert self.nv == model.nv, f"nv mismatch: ours {self.nv}, pinocchio {model.nv}"
        # vperm[i] = Pinocchio v index of our v index i
        self.vperm = list(range(nb_v))
        self.pin_iq = []  # per joint (our order): pinocchio idx_q
        self.pin_nq = []
        for jd in joints:
            if not model.existJointName(jd["name"]):
                raise SystemExit(f"joint {jd['name']} not in the Pinocchio model")
            jm = model.joints[model.getJointId(jd["name"])]
            assert jm.nv == 1, (jd["name"], jm.nv)
            expected_nq = 2 if jd["type"] == "continuous" else 1
            assert jm.nq == expected_nq, (jd["name"], jm.shortname(), jm.nq)
            self.vperm.append(jm.idx_v)
            self.pin_iq.append(jm.idx_q)
            self.pin_nq.append(jm.nq)
        assert sorted(self.vperm) == list(range(model.nv))
        self.vperm = np.array(self.vperm)
        if floating:
            rj = model.joints[1]
            assert rj.shortname() == "JointModelFreeFlyer" and rj.idx_q == 0 and rj.idx_v == 0

    def q_to_pin(self, q):
        qp = np.zeros(self.model.nq)
        qp[: self.nb_q] = q[: self.nb_q]
        for k, (iq, nq) in enumerate(zip(self.pin_iq, self.pin_nq)):
            a = q[self.nb_q + k]
            if nq == 2:
                qp[iq], qp[iq + 1] = math.cos(a), math.sin(a)
            else:
                qp[iq] = a
        return qp

    def v_to_pin(self, v):
        vp = np.zeros(self.model.nv)
        vp[self.vperm] = v
        return vp

    def v_from_pin(self, vp):
        return np.asarray(vp)[self.vperm]

    def mat_from_pin(self, Mp):
        return np.asarray(Mp)[np.ix_(self.vperm, self.vperm)]


# --------------------------------------------------------------------------------------------
# Sampling
# --------------------------------------------------------------------------------------------
def sample_state(rng, cm):
    qj = np.empty(len(cm.joints))
    for k, jd in enumerate(cm.joints):
        if jd["lower"] is None:
            qj[k] = rng.uniform(-math.pi, math.pi)
        else:
            qj[k] = rng.uniform(jd["lower"], jd["upper"])
    if cm.floating:
        pos = rng.uniform(-1.0, 1.0, 3)
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        if quat[3] < 0:
            quat = -quat
        q = np.concatenate([pos, quat, qj])
    else:
        q = qj
    v = rng.normal(size=cm.nv)
    if cm.floating:
        v[0:3] *= V_SCALE_LIN
        v[3:6] *= V_SCALE_ANG
        v[6:] *= V_SCALE_JOINT
    else:
        v *= V_SCALE_JOINT
    tau = rng.normal(0.0, TAU_STD, cm.nv)
    a = rng.normal(size=cm.nv)
    return q, v, tau, a


def frame_values(model, data, cm, qp, frames):
    """world_from_frame and the LOCAL_WORLD_ALIGNED Jacobian (our column order) per frame."""
    pin.forwardKinematics(model, data, qp)
    pin.updateFramePlacements(model, data)
    out = []
    for name in frames:
        fid = model.getFrameId(name, pin.FrameType.BODY)
        assert fid < len(model.frames), f"no BODY frame {name}"
        oMf = data.oMf[fid]
        J = pin.computeFrameJacobian(model, data, qp, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        J = np.asarray(J)[:, cm.vperm]
        out.append(
            {
                "name": name,
                "rotation": [fl(row) for row in np.asarray(oMf.rotation)],
                "translation": fl(oMf.translation),
                "jacobian": [fl(row) for row in J],
            }
        )
    return out


def compute(model, data, cm, q, v, tau, a, frames):
    qp, vp, tp, ap = cm.q_to_pin(q), cm.v_to_pin(v), cm.v_to_pin(tau), cm.v_to_pin(a)
    Mp = pin.crba(model, data, qp).copy()
    Mp = np.triu(Mp) + np.triu(Mp, 1).T  # crba fills the upper triangle only
    nle = pin.nonLinearEffects(model, data, qp, vp).copy()
    qdd = pin.aba(model, data, qp, vp, tp).copy()
    ke = float(pin.computeKineticEnergy(model, data, qp, vp))
    pe = float(pin.computePotentialEnergy(model, data, qp))
    tau_rnea = pin.rnea(model, data, qp, vp, ap).copy()
    return {
        "mass_matrix": cm.mat_from_pin(Mp),
        "nle": cm.v_from_pin(nle),
        "qdd": cm.v_from_pin(qdd),
        "kinetic_energy": ke,
        "potential_energy": pe,
        "rnea": cm.v_from_pin(tau_rnea),
        "frames": frame_values(model, data, cm, qp, frames),
    }


# --------------------------------------------------------------------------------------------
# Output
# --------------------------------------------------------------------------------------------
def fl(x):
    return [float(a) for a in x]


def write_json(path, header, states):
    """One top-level key per line, one state per line; floats via repr (full precision)."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    lines = ["{"]
    for k, val in header.items():
        lines.append(f"  {json.dumps(k)}: {json.dumps(val)},")
    lines.append('  "states": [')
    for i, s in enumerate(states):
        lines.append("    " + json.dumps(s) + ("," if i + 1 < len(states) else ""))
    lines.append("  ]")
    lines.append("}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    # round-trip check: exact floats
    with open(path) as f:
        back = json.load(f)
    assert back["states"] == states


def generate(urdf, out, base, n_states, seed):
    joints = urdf_joints(urdf)
    frames = pick_frames(urdf)
    if base == "auto":
        base = "floating" if "a1" in os.path.basename(urdf) else "fixed"
    floating = base == "floating"
    if floating:
        model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    else:
        model = pin.buildModelFromUrdf(urdf)
    model.gravity.linear = GRAVITY.copy()
    data = model.createData()
    cm = CoordMap(model, joints, floating)

    rng = np.random.default_rng(seed)
    states, max_err, max_ke_err = [], 0.0, 0.0
    for _ in range(n_states):
        q, v, tau, a = sample_state(rng, cm)
        r = compute(model, data, cm, q, v, tau, a, frames)
        M = r["mass_matrix"]
        assert np.array_equal(M, M.T)
        qdd_solve = np.linalg.solve(M, tau - r["nle"])
        err = np.max(np.abs(qdd_solve - r["qdd"])) / max(1.0, np.max(np.abs(r["qdd"])))
        max_err = max(max_err, err)
        ke_err = abs(0.5 * v @ M @ v - r["kinetic_energy"]) / max(1.0, abs(r["kinetic_energy"]))
        max_ke_err = max(max_ke_err, ke_err)
        states.append(
            {
                "q": fl(q),
                "v": fl(v),
                "tau": fl(tau),
                "mass_matrix": [fl(row) for row in M],
                "nle": fl(r["nle"]),
                "qdd": fl(r["qdd"]),
                "kinetic_energy": r["kinetic_energy"],
                "potential_energy": r["potential_energy"],
                "a": fl(a),
                "rnea": fl(r["rnea"]),
                "frames": r["frames"],
            }
        )
    header = {
        "generator": GENERATOR,
        "pinocchio_version": pin.__version__,
        "urdf": rel_path(urdf),
        "base": base,
        "gravity": fl(GRAVITY),
        "joint_names": [j["name"] for j in joints],
        "conventions": {
            "q": ("[x y z qx qy qz qw, joints]" if floating else "[joints]")
            + "; joints in URDF <joint> document order; continuous joints as one angle",
            "v": ("[linear, angular (base frame), joint rates]" if floating else "[joint rates]"),
            "tau": "nv entries, dual to v" + ("; first 6 = base wrench (force, torque) in the base frame" if floating else ""),
            "qdd": "dv/dt (Pinocchio aba), same layout as v",
            "passive": "rigid-body dynamics only: URDF joint damping/friction NOT applied (as Pinocchio aba/nle)",
            "potential_energy": "-sum_i m_i g.c_i (Pinocchio computePotentialEnergy): m |g| z_com, zero at world z = 0",
            "rnea": "tau = RNEA(q, v, a) (Pinocchio rnea), no external forces, same layout as v",
            "frames": "per URDF link: world_from_frame rotation (row-major) and translation; jacobian 6 x nv LOCAL_WORLD_ALIGNED, rows [linear; angular], columns in our v order",
            "seed": seed,
        },
    }
    write_json(out, header, states)
    masses = sum(model.inertias[i].mass for i in range(model.njoints))
    print(
        f"{rel_path(urdf)}: {base}, nq {model.nq} (pin) / {cm.nq} (ours), nv {model.nv}, "
        f"mass {masses:.6g} kg, {n_states} states, seed {seed} -> {rel_path(out)}"
    )
    print(f"  joint order ours: {header['joint_names']}")
    print(f"  pinocchio v idx : {list(map(int, cm.vperm[cm.nb_v:]))}")
    print(f"  self-check max |M^-1(tau-nle) - aba| (relative): {max_err:.3e}")
    print(f"  self-check max |v^T M v / 2 - kinetic_energy| (relative): {max_ke_err:.3e}")
    assert max_err < SELF_CHECK_TOL, f"self-check failed: {max_err:.3e} >= {SELF_CHECK_TOL}"
    assert max_ke_err < SELF_CHECK_TOL, f"kinetic-energy check failed: {max_ke_err:.3e}"
    return model, data, cm, states


# --------------------------------------------------------------------------------------------
# MuJoCo cross-check (print only)
# --------------------------------------------------------------------------------------------
def quat_to_R(qx, qy, qz, qw):
    return pin.Quaternion(qw, qx, qy, qz).normalized().toRotationMatrix()


def mujoco_crosscheck(urdf, cm, states, n=20, root="trunk"):
    try:
        import mujoco
    except ImportError:
        print("  mujoco cross-check skipped: mujoco not installed")
        return None
    spec = mujoco.MjSpec.from_file(urdf)
    if cm.floating:
        spec.body(root).add_freejoint()
    mm = spec.compile()
    mm.opt.gravity[:] = GRAVITY
    mm.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT) | int(
        mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    )
    # Pinocchio's aba/crba/nle are pure rigid-body dynamics: URDF <dynamics damping/friction> is
    # not applied, so zero MuJoCo's copies of them (and check armature is zero).
    passive = (bool(np.any(mm.dof_damping)), bool(np.any(mm.dof_frictionloss)))
    mm.dof_damping[:] = 0.0
    mm.dof_frictionloss[:] = 0.0
    assert not np.any(mm.dof_armature), "unexpected MuJoCo armature"
    md = mujoco.MjData(mm)
    # map our joints to MuJoCo qpos/dof addresses by name
    jq, jv = [], []
    for jd in cm.joints:
        jid = mujoco.mj_name2id(mm, mujoco.mjtObj.mjOBJ_JOINT, jd["name"])
        assert jid >= 0, jd["name"]
        jq.append(mm.jnt_qposadr[jid])
        jv.append(mm.jnt_dofadr[jid])
    mass_mj = float(np.sum(mm.body_mass))
    worst = 0.0
    for s in states[:n]:
        q, v, tau, qdd = (np.array(s[k]) for k in ("q", "v", "tau", "qdd"))
        if not cm.floating:
            for k in range(len(cm.joints)):
                md.qpos[jq[k]], md.qvel[jv[k]], md.qfrc_applied[jv[k]] = q[k], v[k], tau[k]
            mujoco.mj_forward(mm, md)
            ours = qdd
            mj = np.array([md.qacc[jv[k]] for k in range(len(cm.joints))])
            worst = max(worst, np.max(np.abs(mj - ours)) / max(1.0, np.max(np.abs(ours))))
            continue
        R = quat_to_R(*q[3:7])
        md.qpos[0:3] = q[0:3]
        md.qpos[3:7] = [q[6], q[3], q[4], q[5]]  # w-first
        md.qvel[0:3] = R @ v[0:3]  # linear velocity: world frame in MuJoCo
        md.qvel[3:6] = v[3:6]  # angular: body frame in both
        md.qfrc_applied[0:3] = R @ tau[0:3]
        md.qfrc_applied[3:6] = tau[3:6]
        for k in range(len(cm.joints)):
            md.qpos[jq[k]] = q[7 + k]
            md.qvel[jv[k]] = v[6 + k]
            md.qfrc_applied[jv[k]] = tau[6 + k]
        mujoco.mj_forward(mm, md)
        a = np.array(md.qacc)
        ours = np.empty(cm.nv)
        # Pinocchio's dv/dt (base-frame linear) -> world-frame classical acceleration of the origin
        ours_lin_w = R @ (qdd[0:3] + np.cross(v[3:6], v[0:3]))
        ours[0:3], ours[3:6] = ours_lin_w, qdd[3:6]
        mj = np.empty(cm.nv)
        mj[0:3], mj[3:6] = a[0:3], a[3:6]
        for k in range(len(cm.joints)):
            ours[6 + k] = qdd[6 + k]
            mj[6 + k] = a[jv[k]]
        err = np.max(np.abs(mj - ours)) / max(1.0, np.max(np.abs(ours)))
        worst = max(worst, err)
    print(
        f"  mujoco {mujoco.__version__} cross-check ({min(n, len(states))} states, "
        + (f"free joint on '{root}', " if cm.floating else "fixed base, ")
        + ("URDF damping/friction zeroed, " if any(passive) else "")
        + f"no contacts, mass {mass_mj:.6g} kg, {mm.nbody - 1} bodies after fusing): "
        f"max relative |qacc_mj - aba| = {worst:.3e}"
    )
    return worst


def copy_pybullet_urdfs():
    """Copy the PYBULLET_URDFS verbatim from the installed pybullet_data package."""
    import shutil

    import pybullet_data

    src = pybullet_data.getDataPath()
    dst = os.path.join(REPO, PB)
    os.makedirs(dst, exist_ok=True)
    for rel, name in PYBULLET_URDFS:
        shutil.copyfile(os.path.join(src, rel), os.path.join(dst, name))
        print(f"copied pybullet_data/{rel} -> {PB}/{name}")


def write_humanoid_tree(path):
    """A floating humanoid-like tree: pelvis (massless root frame) -> torso -> head, 2 arms
    (shoulder pitch/roll, elbow; point-mass hands on fixed joints), 2 legs (hip yaw/roll/pitch,
    knee, ankle), a massless IMU frame: 18 movable joints. Deterministic; rewritten on every run."""

    def inertial(m, xyz, d):
        return (
            f'<inertial><origin xyz="{xyz}"/><mass value="{m}"/>'
            f'<inertia ixx="{d[0]}" ixy="0" ixz="0" iyy="{d[1]}" iyz="0" izz="{d[2]}"/></inertial>'
        )

    links = [("pelvis", ""), ("torso", inertial(8.0, "0 0 0.15", (0.12, 0.1, 0.05))),
             ("head", inertial(1.5, "0 0 0.1", (0.006, 0.006, 0.005))), ("imu", "")]
    joints = [
        ("waist", "revolute", "pelvis", "torso", "0 0 0.1", "0 0 1"),
        ("neck", "revolute", "torso", "head", "0 0 0.35", "0 1 0"),
        ("imu_joint", "fixed", "torso", "imu", "0.05 0 0.2", "1 0 0"),
    ]
    for side, s in (("l", 1), ("r", -1)):
        links += [
            (f"{side}_shoulder", ""),
            (f"{side}_upper_arm", inertial(1.2, "0 0 -0.13", (0.007, 0.007, 0.001))),
            (f"{side}_forearm", inertial(0.8, "0 0 -0.12", (0.004, 0.004, 0.0006))),
            (f"{side}_hand", inertial(0.4, "0 0 0", (0, 0, 0))),
            (f"{side}_hip", ""),
            (f"{side}_hip_roll_link", inertial(0.5, "0 0 -0.03", (0.0005, 0.0005, 0.0004))),
            (f"{side}_thigh", inertial(3.0, "0 0 -0.18", (0.03, 0.03, 0.005))),
            (f"{side}_shin", inertial(2.0, "0 0 -0.18", (0.02, 0.02, 0.003))),
            (f"{side}_foot", inertial(0.6, "0.04 0 -0.03", (0.0006, 0.002, 0.002))),
        ]
        joints += [
            (f"{side}_shoulder_pitch", "revolute", "torso", f"{side}_shoulder", f"0 {0.2 * s} 0.3", "0 1 0"),
            (f"{side}_shoulder_roll", "revolute", f"{side}_shoulder", f"{side}_upper_arm", "0 0 0", "1 0 0"),
            (f"{side}_elbow", "revolute", f"{side}_upper_arm", f"{side}_forearm", "0 0 -0.26", "0 1 0"),
            (f"{side}_wrist", "fixed", f"{side}_forearm", f"{side}_hand", "0 0 -0.25", "1 0 0"),
            (f"{side}_hip_yaw", "revolute", "pelvis", f"{side}_hip", f"0 {0.1 * s} -0.05", "0 0 1"),
            (f"{side}_hip_roll", "revolute", f"{side}_hip", f"{side}_hip_roll_link", "0 0 0", "1 0 0"),
            (f"{side}_hip_pitch", "revolute", f"{side}_hip_roll_link", f"{side}_thigh", "0 0 -0.05", "0 1 0"),
            (f"{side}_knee", "revolute", f"{side}_thigh", f"{side}_shin", "0 0 -0.38", "0 1 0"),
            (f"{side}_ankle", "revolute", f"{side}_shin", f"{side}_foot", "0 0 -0.38", "0 1 0"),
        ]
    lines = ['<?xml version="1.0"?>', "<!-- Written by scripts/reference/pinocchio_fixtures.py (write_humanoid_tree). -->",
             '<robot name="humanoid_tree">']
    for name, body in links:
        lines.append(f'  <link name="{name}">{body}</link>')
    for name, ty, parent, child, xyz, axis in joints:
        limit = '<limit lower="-1.5" upper="1.5" effort="50" velocity="10"/>' if ty == "revolute" else ""
        lines.append(
            f'  <joint name="{name}" type="{ty}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{xyz}"/><axis xyz="{axis}"/>{limit}</joint>'
        )
    lines.append("</robot>")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--urdf", action="append", help="URDF path (repeatable)")
    ap.add_argument("--out", action="append", help="output JSON (one per --urdf)")
    ap.add_argument("--base", choices=["floating", "fixed", "auto"], default=None)
    ap.add_argument("--states", type=int, default=None, help="states per robot (default: per robot, DEFAULTS)")
    ap.add_argument("--copy-urdfs", action="store_true", help="refresh the pybullet_data URDF copies first")
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--mujoco", dest="mujoco", action="store_true", default=True)
    ap.add_argument("--no-mujoco", dest="mujoco", action="store_false")
    args = ap.parse_args(argv)

    if args.copy_urdfs:
        copy_pybullet_urdfs()
    write_humanoid_tree(os.path.join(REPO, "tests/fixtures/urdf/humanoid_tree.urdf"))
    if args.urdf:
        outs = args.out or []
        if len(outs) != len(args.urdf):
            ap.error("give one --out per --urdf")
        jobs = []
        for u, o in zip(args.urdf, outs):
            d = next((d for d in DEFAULTS if os.path.basename(d[0]) == os.path.basename(u)), None)
            base = args.base or (d[2] if d else "auto")
            seed = args.seed if args.seed is not None else (d[3] if d else 0)
            jobs.append((u, o, base, seed, args.states or (d[4] if d else 8)))
    else:
        jobs = [
            (
                os.path.join(REPO, u),
                os.path.join(REPO, o),
                args.base or b,
                args.seed if args.seed is not None else s,
                args.states or n,
            )
            for (u, o, b, s, n) in DEFAULTS
        ]

    missing = 0
    for u, o, base, seed, n_states in jobs:
        if not os.path.exists(u):
            print(f"missing URDF {u}: skipped", file=sys.stderr)
            missing += 1
            continue
        model, data, cm, states = generate(u, o, base, n_states, seed)
        if args.mujoco:
            try:
                root = ET.parse(u).getroot().find("link").get("name")
                mujoco_crosscheck(u, cm, states, root=root)
            except Exception as e:  # print-only check: never block fixture generation
                print(f"  mujoco cross-check skipped: {type(e).__name__}: {e}")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
