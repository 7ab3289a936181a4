"""The A1 on a plane in PyBullet 3.2.7 and MuJoCo 4.0.1, from OUR assets/a1/a1.urdf, behind
`jumping.Engine`'s interface (explicit PD at every physics step, joint order FR, FL, RR, RL ×
(hip, thigh, knee), trunk-FRAME origin, not an inertial frame).

MuJoCo contact settings (`CONTACTS`): `default` (pyramidal cone, solref 0.02), `elliptic`
(elliptic cone), `stiff` (pyramidal, solref 0.005), and two probes of the pyramidal cone that
the default grid (`ENGINES`) leaves out: `noslip` (pyramidal with MuJoCo's no-slip
post-solver, 10 iterations) and `mu1.41` (pyramidal with μ × √2, the circumscribed pyramid's
friction on the diagonals). MuJoCo combines friction by the maximum, so every geom gets μ;
PyBullet multiplies, so the plane gets μ and every link 1.0.
"""
import math

import numpy as np

from jumping import LEGS, PARTS, TOE_RADIUS, URDF, joint_limits, quat_from_roll_pitch, quat_matrix, quat_to_rpy, strip_visuals

CONTACTS = {
    "default": dict(cone="pyramidal", solref=None),
    "elliptic": dict(cone="elliptic", solref=None),
    "stiff": dict(cone="pyramidal", solref=0.005),
    "noslip": dict(cone="pyramidal", solref=None, noslip_iterations=10),
    "mu1.41": dict(cone="pyramidal", solref=None, friction_scale=math.sqrt(2.0)),
}


class PyBulletA1:
    """PyBullet: inertia from file, link and joint damping 0, default motors off (TORQUE_CONTROL)."""

    def __init__(self, s, urdf=URDF):
        import pybullet as p
        self.p = p
        self.cid = p.connect(p.DIRECT)
        c = self.c = dict(physicsClientId=self.cid)
        p.resetSimulation(**c)
        p.setGravity(0, 0, -s["gravity"], **c)
        p.setTimeStep(s["dt"], **c)
        self.plane = p.createMultiBody(0, p.createCollisionShape(p.GEOM_PLANE, **c), **c)
        p.changeDynamics(self.plane, -1, lateralFriction=s["friction"], **c)
        self.robot = p.loadURDF(strip_visuals(urdf), [0, 0, 1], [0, 0, 0, 1],
                                flags=p.URDF_USE_INERTIA_FROM_FILE, **c)
        n = p.getNumJoints(self.robot, **c)
        for link in range(-1, n):
            p.changeDynamics(self.robot, link, linearDamping=0, angularDamping=0, jointDamping=0,
                             lateralFriction=1.0, **c)
        info = [p.getJointInfo(self.robot, j, **c) for j in range(n)]
        names = {i[1].decode(): i[0] for i in info}
        links = {i[12].decode(): i[0] for i in info}
        self.joints = [names[f"{leg}_{part}_joint"] for leg in LEGS for part in PARTS]
        self.effort = np.array([info[j][10] for j in self.joints])
        self.toes = [links[f"{leg}_toe"] for leg in LEGS]
        # each leg's calf link -> its toe (the foot sphere fixed to the calf)
        self.toe_of_link = {links[f"{leg}_lower"]: links[f"{leg}_toe"] for leg in LEGS}
        # trunk, hips and their fixed shoulders: the plain fall rule's bodies
        self.body_links = {-1} | {links[f"{leg}_hip"] for leg in LEGS} | {
            links[f"{leg}_upper_shoulder"] for leg in LEGS if f"{leg}_upper_shoulder" in links}
        d = p.getDynamicsInfo(self.robot, -1, **c)
        self.link_from_inertial = (d[3], d[4])
        self.inertial_from_link = p.invertTransform(*self.link_from_inertial)
        p.setJointMotorControlArray(self.robot, self.joints, p.VELOCITY_CONTROL,
                                    forces=[0.0] * len(self.joints), **c)
        self.tau = np.zeros(12)
        self.forces = [0.0] * 4

    def close(self):
        self.p.disconnect(self.cid)

    def place(self, pose, roll, pitch, clearance):
        p, c = self.p, self.c
        orn = quat_from_roll_pitch(roll, pitch)
        for z in (1.0, None):
            if z is None:
                z = 1.0 + clearance - min(p.getLinkState(self.robot, l, computeForwardKinematics=True,
                                                         **c)[4][2] - TOE_RADIUS for l in self.toes)
            pos, o = p.multiplyTransforms([0, 0, z], orn, *self.link_from_inertial)
            p.resetBasePositionAndOrientation(self.robot, pos, o, **c)
            p.resetBaseVelocity(self.robot, [0, 0, 0], [0, 0, 0], **c)
            for j, q in zip(self.joints, pose):
                p.resetJointState(self.robot, j, float(q), 0.0, **c)

    def _trunk(self):
        p, c = self.p, self.c
        pos, orn = p.getBasePositionAndOrientation(self.robot, **c)
        return p.multiplyTransforms(pos, orn, *self.inertial_from_link), pos

    def kick(self, linear, angular):
        p, c = self.p, self.c
        (tpos, torn), com = self._trunk()
        v, w = p.getBaseVelocity(self.robot, **c)
        w_add = quat_matrix(*torn) @ np.asarray(angular)
        w_new = np.asarray(w) + w_add
        # the COM moves with the origin's added velocity plus ω_add × (com − origin)
        v_new = np.asarray(v) + np.asarray(linear) + np.cross(w_add, np.asarray(com) - np.asarray(tpos))
        p.resetBaseVelocity(self.robot, v_new.tolist(), w_new.tolist(), **c)

    def step(self, targets, kp, kd):
        p, c = self.p, self.c
        js = p.getJointStates(self.robot, self.joints, **c)
        q = np.array([j[0] for j in js])
        qd = np.array([j[1] for j in js])
        self.tau = np.clip(kp * (np.asarray(targets) - q) - kd * qd, -self.effort, self.effort)
        p.setJointMotorControlArray(self.robot, self.joints, p.TORQUE_CONTROL, forces=self.tau.tolist(), **c)
        p.stepSimulation(**c)
        return self.tau

    def state(self):
        p, c = self.p, self.c
        (tpos, torn), com = self._trunk()
        v, w = p.getBaseVelocity(self.robot, **c)
        r = quat_matrix(*torn)
        w = np.asarray(w)
        lin = np.asarray(v) + np.cross(w, np.asarray(tpos) - np.asarray(com))
        js = p.getJointStates(self.robot, self.joints, **c)
        return dict(pos=tpos, quat=torn, rpy=quat_to_rpy(*torn), lin_vel=lin, ang_vel=r.T @ w,
                    q=[j[0] for j in js], qd=[j[1] for j in js], tau=self.tau,
                    foot_forces=self.forces)

    def contacts(self):
        """(foot normal forces (4), non-foot contact points, of which inside a foot sphere,
        trunk or hip down). Bullet also lists manifold points up to its contact threshold above
        the ground: only a penetrating point (distance < 0) counts as a non-foot contact, as in
        our simulator; "inside a foot sphere": the point on the robot lies within the foot
        sphere of its own leg (a calf box's tip, our `Primitive::inside_foot`)."""
        forces, other, inside, body = [0.0] * 4, 0, 0, False
        for cp in self.p.getContactPoints(self.robot, self.plane, **self.c):
            if cp[3] in self.toes:
                forces[self.toes.index(cp[3])] += cp[9]
            elif cp[8] < 0.0:
                other += 1
                inside += self._inside_foot(cp[3], cp[5])
                body |= cp[3] in self.body_links
        self.forces = forces
        return forces, other, inside, body

    def _inside_foot(self, link, point):
        """Whether world `point` on `link` lies inside the foot sphere of that link's leg."""
        toe = self.toe_of_link.get(link)
        if toe is None:
            return False
        c = self.p.getLinkState(self.robot, toe, computeForwardKinematics=True, **self.c)[4]
        return float(np.linalg.norm(np.asarray(point) - np.asarray(c))) < TOE_RADIUS


def mujoco_model(s, contact="default", urdf=URDF):
    """The MjModel of the A1 from `urdf` with a free joint on the trunk and a plane; `contact`
    one of `CONTACTS`. Returns (model, spec)."""
    import mujoco
    spec = mujoco.MjSpec.from_file(strip_visuals(urdf))
    spec.body("trunk").add_freejoint()
    cfg = CONTACTS[contact]
    spec.option.timestep = s["dt"]
    spec.option.gravity = [0, 0, -s["gravity"]]
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_EULER
    spec.option.cone = (mujoco.mjtCone.mjCONE_ELLIPTIC if cfg["cone"] == "elliptic"
                        else mujoco.mjtCone.mjCONE_PYRAMIDAL)
    spec.option.noslip_iterations = cfg.get("noslip_iterations", 0)
    mu = s["friction"] * cfg.get("friction_scale", 1.0)
    for g in spec.geoms:
        g.friction = [mu, g.friction[1], g.friction[2]]
        g.contype, g.conaffinity = 1, 2  # robot–robot pairs never collide (as ours)
        if cfg["solref"] is not None:
            g.solref = [cfg["solref"], 1.0]
    floor = spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 1], name="floor")
    floor.friction = [mu, 0.005, 0.0001]
    floor.contype, floor.conaffinity = 2, 1
    if cfg["solref"] is not None:
        floor.solref = [cfg["solref"], 1.0]
    return spec.compile(), spec


class MuJoCoA1:
    """MuJoCo: the URDF through MjSpec (fixed links fused), a free joint, Euler at `dt`, PD
    torques through `qfrc_applied`."""

    def __init__(self, s, contact="default", urdf=URDF):
        import mujoco
        self.mj = mujoco
        self.m, _ = mujoco_model(s, contact, urdf)
        self.d = mujoco.MjData(self.m)
        m = self.m
        self.qadr = np.array([m.joint(f"{leg}_{part}_joint").qposadr[0] for leg in LEGS for part in PARTS])
        self.vadr = np.array([m.joint(f"{leg}_{part}_joint").dofadr[0] for leg in LEGS for part in PARTS])
        self.effort = joint_limits(urdf)["effort"]
        self.trunk = m.body("trunk").id
        calves = [m.body(f"{leg}_lower").id for leg in LEGS]
        self.floor = m.geom("floor").id
        self.foot_geom = {}
        for g in range(m.ngeom):
            if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE and m.geom_bodyid[g] in calves:
                self.foot_geom[g] = calves.index(m.geom_bodyid[g])
        if sorted(self.foot_geom.values()) != [0, 1, 2, 3]:
            raise RuntimeError(f"MuJoCo model: foot spheres {self.foot_geom}")
        self.foot_of_body = {int(m.geom_bodyid[g]): g for g in self.foot_geom}
        body_ids = {self.trunk} | {m.body(f"{leg}_hip").id for leg in LEGS}
        self.body_geoms = {g for g in range(m.ngeom) if m.geom_bodyid[g] in body_ids}
        self.tau = np.zeros(12)
        self.forces = [0.0] * 4
        self._f6 = np.zeros(6)

    def close(self):
        pass

    def place(self, pose, roll, pitch, clearance):
        mj, m, d = self.mj, self.m, self.d
        mj.mj_resetData(m, d)
        x, y, z, w = quat_from_roll_pitch(roll, pitch)
        d.qpos[0:3] = [0, 0, 1.0]
        d.qpos[3:7] = [w, x, y, z]
        d.qpos[self.qadr] = pose
        mj.mj_kinematics(m, d)
        lowest = min(d.geom_xpos[g][2] - TOE_RADIUS for g in self.foot_geom)
        d.qpos[2] += clearance - lowest
        mj.mj_forward(m, d)

    def kick(self, linear, angular):
        self.d.qvel[0:3] += np.asarray(linear)  # world frame (free joint)
        self.d.qvel[3:6] += np.asarray(angular)  # body frame (free joint)
        self.mj.mj_forward(self.m, self.d)

    def step(self, targets, kp, kd):
        d = self.d
        q, qd = d.qpos[self.qadr], d.qvel[self.vadr]
        self.tau = np.clip(kp * (np.asarray(targets) - q) - kd * qd, -self.effort, self.effort)
        d.qfrc_applied[self.vadr] = self.tau
        self.mj.mj_step(self.m, d)
        return self.tau

    def state(self):
        d = self.d
        w, x, y, z = d.qpos[3:7]
        quat = (x, y, z, w)
        return dict(pos=d.qpos[0:3].copy(), quat=quat, rpy=quat_to_rpy(*quat),
                    lin_vel=d.qvel[0:3].copy(), ang_vel=d.qvel[3:6].copy(),
                    q=d.qpos[self.qadr].copy(), qd=d.qvel[self.vadr].copy(), tau=self.tau,
                    foot_forces=self.forces)

    def contacts(self):
        """(foot normal forces (4), penetrating non-foot contact points, of which inside a foot
        sphere of the same body (the contact's point within the sphere: a calf box's tip, our
        `Primitive::inside_foot`), trunk or hip down)."""
        m, d = self.m, self.d
        forces, other, inside, body = [0.0] * 4, 0, 0, False
        for i in range(d.ncon):
            c = d.contact[i]
            g = c.geom2 if c.geom1 == self.floor else c.geom1
            if g in self.foot_geom:
                self.mj.mj_contactForce(m, d, i, self._f6)
                forces[self.foot_geom[g]] += self._f6[0]
            elif c.dist < 0.0:
                other += 1
                foot = self.foot_of_body.get(int(m.geom_bodyid[g]))
                inside += foot is not None and float(np.linalg.norm(c.pos - d.geom_xpos[foot])) < TOE_RADIUS
                body |= g in self.body_geoms
        self.forces = forces
        return forces, other, inside, body


def make_engine(name, s):
    """`pybullet`, or `mujoco-<contact>` with a contact of `CONTACTS`."""
    if name == "pybullet":
        return PyBulletA1(s)
    if name.startswith("mujoco-") and name[len("mujoco-"):] in CONTACTS:
        return MuJoCoA1(s, name[len("mujoco-"):])
    raise ValueError(f"unknown engine {name!r}: pybullet or mujoco-{{{', '.join(CONTACTS)}}}")


# the default grid: PyBullet and MuJoCo's three settings (the probes are run by name)
ENGINES = ["pybullet", "mujoco-default", "mujoco-elliptic", "mujoco-stiff"]
