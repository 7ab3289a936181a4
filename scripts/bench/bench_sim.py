#!/usr/bin/env python3
"""Time one simulation step of the standing A1 in Lunar Leap, MuJoCo and PyBullet in the same run
and print the ratios.

Usage (from the repo root)
    pip install -r scripts/reference/requirements.txt      # pybullet 3.2.7, mujoco 4.0.1
    python3 scripts/bench/bench_sim.py                     # builds + runs ours, then the peers
    Output: a table on stdout and runs/bench/bench_sim.json (--json PATH to change).

The same scene everywhere: OUR assets/a1/a1.urdf, free-floating trunk, a ground plane, lunar
gravity 1.633 m/s^2, dt 1 ms, standing on four feet at the nominal pose (0, 0.9, -1.8) held by a
PD kp 100, kd (1, 2, 2) for (hip, thigh, calf) clipped to the URDF efforts; 2 s of settling, then
N steps timed, best of R repeats.

Ours      `cargo run --release -p lunar-sim --example step_timing` (one JSON line; World::step with
          FK, contact detection, Hunt-Crossley + friction, PD, ABA or the implicit solve).
MuJoCo    MjSpec from the URDF + a free joint on the trunk + a floor plane; the PD is a MuJoCo
          actuator (gain kp, bias -kp q - kd qdot, forcerange = effort), so mj_step does all the work
          in C; timed as mujoco.mj_step(m, d, nstep=N) - no Python in the loop. Default solver
          (Newton), default contact (solref 0.02) and solref 0.005 (the stiff variant that matches
          PyBullet on the drop) are both timed; the faster is the reference.
PyBullet  loadURDF with URDF_USE_INERTIA_FROM_FILE, zero damping, explicit PD as TORQUE_CONTROL.
          Timed twice: stepSimulation() alone with the torques held (the engine's cost; the
          reference for the ratio, the conservative choice) and the full Python loop (read joint
          states, PD, set torques, step) that a PyBullet user actually runs.

Targets (ours / peer): <= 0.5 x MuJoCo, <= 0.04 x PyBullet (for the default integrator,
implicit damping). Single thread everywhere.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "RAYON_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import datetime  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import subprocess  # noqa: E402
import time  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
URDF = os.path.join(REPO, "assets", "a1", "a1.urdf")
G = 1.633
DT = 1e-3
KP = 100.0
KD = (1.0, 2.0, 2.0)
POSE = (0.0, 0.9, -1.8)
LEGS = ("FR", "FL", "RR", "RL")
PARTS = ("hip", "upper", "lower")
STAND_Z = 0.2686
TARGETS = {"mujoco": 0.5, "pybullet": 0.04}


def ours(runs: int) -> list[dict]:
    out = []
    for _ in range(runs):
        res = subprocess.run(
            ["cargo", "run", "--release", "-q", "-p", "lunar-sim", "--example", "step_timing"],
            cwd=REPO, check=True, capture_output=True, text=True)
        for line in reversed(res.stdout.splitlines()):
            try:
                out.append(json.loads(line))
                break
            except json.JSONDecodeError:
                continue
    return out


def mujoco_step(n: int, repeats: int) -> dict:
    import mujoco
    res = {}
    for label, solref in (("default", None), ("solref_0.005", 0.005)):
        spec = mujoco.MjSpec.from_file(URDF)
        spec.option.timestep = DT
        spec.option.gravity = [0, 0, -G]
        trunk = spec.body("trunk")
        trunk.add_freejoint()
        floor = spec.worldbody.add_geom()
        floor.type = mujoco.mjtGeom.mjGEOM_PLANE
        floor.size = [0, 0, 1]
        if solref is not None:
            for g in spec.geoms:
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
        m = spec.compile()
        d = mujoco.MjData(m)
        d.qpos[:3] = [0, 0, STAND_Z]
        d.qpos[3:7] = [1, 0, 0, 0]
        ctrl = []
        for leg in LEGS:
            for i, part in enumerate(PARTS):
                jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"{leg}_{part}_joint")
                d.qpos[m.jnt_qposadr[jid]] = POSE[i]
                ctrl.append(POSE[i])
        d.ctrl[:] = ctrl
        mujoco.mj_step(m, d, nstep=2000)
        ncon = int(d.ncon)
        z = float(d.qpos[2])
        best = float("inf")
        for _ in range(repeats):
            t = time.perf_counter()
            mujoco.mj_step(m, d, nstep=n)
            best = min(best, (time.perf_counter() - t) / n)
        res[label] = {"step_us": best * 1e6, "ncon": ncon, "trunk_z": z}
    return res


def pybullet_step(n: int, repeats: int) -> dict:
    import pybullet as p
    cid = p.connect(p.DIRECT)
    p.setGravity(0, 0, -G, physicsClientId=cid)
    p.setTimeStep(DT, physicsClientId=cid)
    plane_col = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=cid)
    p.createMultiBody(0, plane_col, physicsClientId=cid)
    robot = p.loadURDF(URDF, [0, 0, STAND_Z], flags=p.URDF_USE_INERTIA_FROM_FILE,
                       physicsClientId=cid)
    nj = p.getNumJoints(robot, physicsClientId=cid)
    for link in range(-1, nj):
        p.changeDynamics(robot, link, linearDamping=0, angularDamping=0, jointDamping=0,
                         physicsClientId=cid)
    names = {p.getJointInfo(robot, j, physicsClientId=cid)[1].decode(): j for j in range(nj)}
    joints, kd, effort, target = [], [], [], []
    for leg in LEGS:
        for i, part in enumerate(PARTS):
            j = names[f"{leg}_{part}_joint"]
            joints.append(j)
            kd.append(KD[i])
            effort.append(p.getJointInfo(robot, j, physicsClientId=cid)[10])
            target.append(POSE[i])
            p.resetJointState(robot, j, POSE[i], 0.0, physicsClientId=cid)
    p.setJointMotorControlArray(robot, joints, p.VELOCITY_CONTROL, forces=[0.0] * 12,
                                physicsClientId=cid)

    def pd():
        states = p.getJointStates(robot, joints, physicsClientId=cid)
        tau = [max(-e, min(e, KP * (qt - s[0]) - k * s[1]))
               for s, qt, k, e in zip(states, target, kd, effort)]
        p.setJointMotorControlArray(robot, joints, p.TORQUE_CONTROL, forces=tau,
                                    physicsClientId=cid)
        p.stepSimulation(physicsClientId=cid)

    for _ in range(2000):
        pd()
    ncon = len(p.getContactPoints(robot, physicsClientId=cid))
    best_step = best_loop = float("inf")
    m = max(n // 10, 1000)
    for _ in range(repeats):
        t = time.perf_counter()
        for _ in range(m):
            p.stepSimulation(physicsClientId=cid)
        best_step = min(best_step, (time.perf_counter() - t) / m)
        t = time.perf_counter()
        for _ in range(m):
            pd()
        best_loop = min(best_loop, (time.perf_counter() - t) / m)
    p.disconnect(cid)
    return {"step_us": best_step * 1e6, "python_pd_loop_us": best_loop * 1e6, "ncon": ncon}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--json", default=os.path.join(REPO, "runs", "bench", "bench_sim.json"))
    args = ap.parse_args()
    before = ours(1)
    mj = mujoco_step(args.steps, args.repeats)
    pb = pybullet_step(args.steps, args.repeats)
    after = ours(1)
    runs = before + after
    mine = {k: min(r[k] for r in runs) for k in runs[0]}
    mj_ref = min(v["step_us"] for v in mj.values())
    pb_ref = pb["step_us"]
    print(f"{'engine':34s} {'µs/step':>9s}")
    for k, v in mine.items():
        print(f"{'lunar-leap ' + k.removesuffix('_us'):34s} {v:9.2f}")
    for k, v in mj.items():
        print(f"{'mujoco 4.0.1 (' + k + ')':34s} {v['step_us']:9.2f}   contacts {v['ncon']}")
    print(f"{'pybullet stepSimulation':34s} {pb['step_us']:9.2f}   contacts {pb['ncon']}")
    print(f"{'pybullet python PD loop':34s} {pb['python_pd_loop_us']:9.2f}")
    ratios = {}
    for k, v in mine.items():
        ratios[k.removesuffix("_us")] = {"vs_mujoco": v / mj_ref, "vs_pybullet": v / pb_ref}
        print(f"ratio {k.removesuffix('_us')}: {v / mj_ref:.3f} x MuJoCo (target <= {TARGETS['mujoco']}),"
              f" {v / pb_ref:.4f} x PyBullet (target <= {TARGETS['pybullet']})")
    result = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "machine": {"platform": platform.platform(), "processor": platform.processor(),
                    "cpus": os.cpu_count()},
        "ours_us": mine, "ours_runs": runs, "mujoco": mj, "pybullet": pb, "ratios": ratios,
        "targets": TARGETS,
    }
    os.makedirs(os.path.dirname(args.json), exist_ok=True)
    with open(args.json, "w") as f:
        json.dump(result, f, indent=2)
    print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
