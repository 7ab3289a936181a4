//! [`World<T>`]: model + dynamics data + terrain + settings + state, stepped by [`World::step`].
//!
//! `step` never allocates (all buffers are sized in [`World::new`]) and is transactional: the
//! next state is computed into scratch buffers and committed only if every entry is finite; on
//! error `q`, `v` and `t` are unchanged. Generic over [`Scalar`]: a rollout in `Dual64` carries
//! exact derivatives through contact.

use lunar_dynamics::spatial::{cross, mat_tr_vec, mat_vec};
use lunar_dynamics::{Data, Force, PlacementExt};
use lunar_model::{Model, Scalar, Shape};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix3xX, Vector3};

use crate::actuation::Actuation;
use crate::contact::{Contact, FootState, contact_force};
use crate::error::{SimError, first_non_finite};
use crate::settings::{Integrator, SimSettings, name_matches};
use crate::terrain::Terrain;

/// A collision primitive reduced to contact probes (body-frame spheres or points).
#[derive(Clone, Debug)]
pub struct Primitive<T: Scalar> {
    /// Body index.
    pub body: usize,
    /// URDF link that declared it.
    pub link: String,
    /// Foot index when this is a foot sphere.
    pub foot: Option<usize>,
    /// Probe centres, body frame (m).
    pub points: Vec<Vector3<T>>,
    /// Per probe of a non-foot primitive (points.len(); empty for a foot): the probe centre
    /// lies inside a foot sphere of the same body (a calf box's tip inside the foot), so it
    /// meets the ground only once that foot has sunk in.
    pub inside_foot: Vec<bool>,
    /// Probe radius (m): sphere/capsule radius, 0 for box corners and cylinder rim points.
    pub radius: T,
    /// Bounding sphere centre, body frame (primal, m).
    pub bound_center: Vector3<f64>,
    /// Bounding sphere radius (m).
    pub bound_radius: f64,
}

/// Summary of one step (primal values).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepInfo {
    /// Time after the step (s).
    pub time: f64,
    /// Number of contact points with a positive normal force.
    pub contacts: usize,
    /// Feet with a positive normal force.
    pub feet_in_contact: usize,
    /// Contact points on non-foot primitives ("nontactile contact"; > 1 means a fall).
    pub nontactile_contacts: usize,
    /// Of `nontactile_contacts`, the points whose probe lies inside a foot sphere of its body
    /// ([`Primitive::inside_foot`]).
    pub nontactile_inside_feet: usize,
    /// Sum of normal forces (N).
    pub normal_force_total: f64,
    /// Deepest penetration among the contacts (m, 0 without contact).
    pub max_penetration: f64,
}

/// Mechanical energy split (J).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Energy<T: Scalar> {
    /// Kinetic energy.
    pub kinetic: T,
    /// Gravitational potential energy (zero at z = 0).
    pub potential: T,
}

/// The simulated world.
#[derive(Debug)]
pub struct World<T: Scalar> {
    pub(crate) model: Model<T>,
    pub(crate) data: Data<T>,
    terrain: Terrain,
    pub(crate) settings: SimSettings,
    pub(crate) actuation: Actuation<T>,
    pub(crate) primitives: Vec<Primitive<T>>,
    feet: Vec<FootState<T>>,
    pub(crate) contacts: Vec<Contact<T>>,
    q: DVector<T>,
    v: DVector<T>,
    steps: u64,
    // scratch
    q_next: DVector<T>,
    pub(crate) v_next: DVector<T>,
    pub(crate) tau: DVector<T>,
    pub(crate) k_diag: DVector<T>,
    pub(crate) d_diag: DVector<T>,
    /// Implicit integrator: the solved acceleration `x` after a step (nv).
    pub(crate) rhs: DVector<T>,
    mat: DMatrix<T>,
    /// Parent of each velocity coordinate in the kinematic tree (nv; `usize::MAX` at a root):
    /// the branch-induced sparsity pattern of the mass matrix (Featherstone 2008, §6.5).
    dof_parent: Vec<usize>,
    /// Point Jacobian scratch (3×nv).
    jac: Matrix3xX<T>,
    fext: Vec<Force<T>>,
    last: StepInfo,
}

impl<T: Scalar> World<T> {
    /// Builds a world; the model's gravity is replaced by `settings.gravity`. The state starts
    /// at the model's neutral configuration (identity base at the origin, joints 0).
    pub fn new(mut model: Model<T>, settings: SimSettings) -> Result<Self, SimError> {
        settings.validate()?;
        model.gravity = Vector3::new(T::zero(), T::zero(), T::of(-settings.gravity_magnitude()));
        let data = Data::new(&model);
        let terrain = Terrain::new(&settings.terrain);
        let actuation = Actuation::new(&model, &settings.actuation)?;
        let mut primitives = Vec::new();
        let mut feet = Vec::new();
        for (bi, body) in model.bodies.iter().enumerate() {
            for col in &body.collisions {
                let x = &col.body_from_shape;
                let at = |p: Vector3<T>| x.rotation * p + x.translation;
                let (points, radius, local_bound): (Vec<Vector3<T>>, T, f64) = match &col.shape {
                    Shape::Sphere { radius } => (vec![at(Vector3::zeros())], *radius, radius.val()),
                    Shape::Capsule { radius, length } => {
                        let h = *length * T::of(0.5);
                        (
                            vec![
                                at(Vector3::new(T::zero(), T::zero(), h)),
                                at(Vector3::new(T::zero(), T::zero(), -h)),
                            ],
                            *radius,
                            radius.val() + h.val(),
                        )
                    }
                    Shape::Cuboid { half_extents: e } => {
                        let mut pts = Vec::with_capacity(8);
                        for s in 0..8 {
                            let sg = |bit: usize| if s & bit == 0 { T::one() } else { -T::one() };
                            pts.push(at(Vector3::new(e.x * sg(1), e.y * sg(2), e.z * sg(4))));
                        }
                        (pts, T::zero(), e.norm().val())
                    }
                    Shape::Cylinder { radius, length } => {
                        let n = settings.contact.cylinder_rim_points;
                        let h = *length * T::of(0.5);
                        let mut pts = Vec::with_capacity(2 * n);
                        for side in [h, -h] {
                            for k in 0..n {
                                let a = T::of(std::f64::consts::TAU * k as f64 / n as f64);
                                pts.push(at(Vector3::new(
                                    *radius * a.cos(),
                                    *radius * a.sin(),
                                    side,
                                )));
                            }
                        }
                        (
                            pts,
                            T::zero(),
                            (radius.val().powi(2) + h.val().powi(2)).sqrt(),
                        )
                    }
                    Shape::ConvexHull { points, .. } => (
                        points.iter().map(|p| at(*p)).collect(),
                        T::zero(),
                        points.iter().map(|p| p.norm().val()).fold(0.0, f64::max),
                    ),
                    Shape::Mesh { .. } => continue,
                };
                let is_foot = matches!(col.shape, Shape::Sphere { .. })
                    && settings
                        .foot_links
                        .iter()
                        .any(|p| name_matches(p, &col.link));
                let foot = if is_foot {
                    feet.push(FootState {
                        link: col.link.clone(),
                        primitive: primitives.len(),
                        in_contact: false,
                        normal_force: T::zero(),
                        penetration: T::zero(),
                    });
                    Some(feet.len() - 1)
                } else {
                    None
                };
                let c = x.translation;
                primitives.push(Primitive {
                    body: bi,
                    link: col.link.clone(),
                    foot,
                    inside_foot: Vec::new(),
                    points,
                    radius,
                    bound_center: Vector3::new(c.x.val(), c.y.val(), c.z.val()),
                    bound_radius: local_bound,
                });
            }
        }
        mark_probes_inside_feet(&mut primitives);
        let max_contacts: usize = primitives.iter().map(|p| p.points.len()).sum::<usize>()
            * terrain.max_hits_per_probe().max(1);
        let (nq, nv, nb) = (model.nq, model.nv, model.bodies.len());
        let dof_parent = dof_parents(&model);
        let mut q = DVector::zeros(nq);
        if matches!(model.bodies[0].joint, lunar_model::JointType::FreeFlyer) {
            q[6] = T::one();
        }
        Ok(World {
            data,
            terrain,
            settings,
            actuation,
            primitives,
            feet,
            contacts: Vec::with_capacity(max_contacts),
            q_next: q.clone(),
            q,
            v: DVector::zeros(nv),
            steps: 0,
            v_next: DVector::zeros(nv),
            tau: DVector::zeros(nv),
            k_diag: DVector::zeros(nv),
            d_diag: DVector::zeros(nv),
            rhs: DVector::zeros(nv),
            mat: DMatrix::zeros(nv, nv),
            dof_parent,
            jac: Matrix3xX::zeros(nv),
            fext: vec![Force::zero(); nb],
            last: StepInfo::default(),
            model,
        })
    }

    /// The model (gravity set from the settings).
    pub fn model(&self) -> &Model<T> {
        &self.model
    }
    /// Dynamics buffers (placements etc. of the last step's start state).
    pub fn data(&self) -> &Data<T> {
        &self.data
    }
    /// Settings.
    pub fn settings(&self) -> &SimSettings {
        &self.settings
    }
    /// Terrain.
    pub fn terrain(&self) -> &Terrain {
        &self.terrain
    }
    /// Actuation table (gains may be changed through [`World::actuation_mut`]).
    pub fn actuation(&self) -> &Actuation<T> {
        &self.actuation
    }
    /// Mutable actuation table (per-joint `kp`, `kd`, `effort`).
    pub fn actuation_mut(&mut self) -> &mut Actuation<T> {
        &mut self.actuation
    }
    /// Replaces the contact law's normal stiffness (N/m), Hunt–Crossley damping (N·s/m²) and
    /// friction coefficient, e.g. per episode under randomisation. Checked as
    /// [`SimSettings::validate`] checks them; on an error nothing changes.
    pub fn set_contact_law(
        &mut self,
        stiffness: f64,
        damping: f64,
        friction: f64,
    ) -> Result<(), SimError> {
        let bad = |field: &str, value: f64, reason: &'static str| SimError::InvalidSetting {
            field: field.to_string(),
            value: value.to_string(),
            reason,
        };
        if !(stiffness.is_finite() && stiffness > 0.0) {
            return Err(bad(
                "contact.stiffness",
                stiffness,
                "must be finite and > 0 N/m",
            ));
        }
        if !(damping.is_finite() && damping >= 0.0) {
            return Err(bad(
                "contact.damping",
                damping,
                "must be finite and >= 0 N·s/m²",
            ));
        }
        if !(friction.is_finite() && friction >= 0.0) {
            return Err(bad("contact.friction", friction, "must be finite and >= 0"));
        }
        let c = &mut self.settings.contact;
        c.stiffness = stiffness;
        c.damping = damping;
        c.friction = friction;
        Ok(())
    }
    /// Collision primitives as contact probes.
    pub fn primitives(&self) -> &[Primitive<T>] {
        &self.primitives
    }
    /// Foot sensors of the last step.
    pub fn feet(&self) -> &[FootState<T>] {
        &self.feet
    }
    /// Contacts of the last step (evaluated at the step's start state).
    pub fn contacts(&self) -> &[Contact<T>] {
        &self.contacts
    }
    /// Summary of the last step.
    pub fn last_step(&self) -> StepInfo {
        self.last
    }
    /// Generalised forces the actuators applied in the last step (nv; zero on the base):
    /// [`Actuation::compute`]'s PD (clipped to the effort), soft joint limits, damping and
    /// friction, at the step's start state. Joint `j` is at `actuation().idx_v[j]`.
    pub fn applied_torques(&self) -> &DVector<T> {
        &self.tau
    }
    /// Smallest vertical gap (m) between a non-foot collision probe and the terrain surface
    /// below it, at the placements in `data` (after a step: the step's start state, the one
    /// contact detection saw): `z − radius − height(x, y)` over every probe of every
    /// non-foot primitive (box corners, cylinder rim points, sphere centres) that lies outside
    /// the foot spheres of its own body. A probe inside a foot sphere (the A1's calf box ends
    /// at the toe centre, its corners 11 mm from it, inside the 20 mm sphere) cannot meet the
    /// ground before that foot has sunk `radius − distance` into it (9 mm there, twice the
    /// deepest penetration of a 2.5 m drop), so the foot shadows it. Negative when a probe is
    /// below the surface; `+∞` without non-foot primitives.
    pub fn nonfoot_clearance(&self) -> f64 {
        self.nonfoot_gap().val()
    }

    /// [`World::nonfoot_clearance`] in the scalar `T`: the probe with the smallest primal gap,
    /// its height computed in `T` (so a dual scalar carries its derivative; the terrain height
    /// below it is a constant). `+∞` without non-foot primitives.
    pub fn nonfoot_gap(&self) -> T {
        match self.lowest_nonfoot_probe() {
            None => T::of(f64::INFINITY),
            Some((ip, k, ground)) => {
                let prim = &self.primitives[ip];
                let x = &self.data.world_from_body[prim.body];
                let pw = x.rotation * prim.points[k] + x.translation;
                pw.z - prim.radius - T::of(ground)
            }
        }
    }

    /// `∂(nonfoot_gap)/∂q` (nv) in tangent coordinates (`q ⊕ δ`, free-flyer twist
    /// `[linear; angular]` in the base frame) into `out`, of the same probe and at the same
    /// placements as [`World::nonfoot_gap`], which it returns. Zero and `+∞` without non-foot
    /// primitives; errors if `out` is not nv long (nothing written).
    pub fn nonfoot_gap_gradient(&self, out: &mut [T]) -> Result<T, SimError> {
        if out.len() != self.model.nv {
            return Err(SimError::Dimension {
                what: "nonfoot_gap_gradient out",
                expected: self.model.nv,
                got: out.len(),
            });
        }
        out.fill(T::zero());
        let Some((ip, k, ground)) = self.lowest_nonfoot_probe() else {
            return Ok(T::of(f64::INFINITY));
        };
        let prim = &self.primitives[ip];
        let x = &self.data.world_from_body[prim.body];
        let p = x.rotation * prim.points[k] + x.translation;
        // column j: z of the world-frame motion subspace S_j moved to the probe
        let mut put = |col: usize, s: &lunar_dynamics::Motion<T>| {
            out[col] = s.linear.z + s.angular.x * p.y - s.angular.y * p.x;
        };
        let mut j = Some(prim.body);
        while let Some(b) = j {
            let body = &self.model.bodies[b];
            let om = &self.data.world_from_body[b];
            match self.data.joints[b] {
                lunar_dynamics::joint::JointKind::Free => {
                    for a in 0..6 {
                        let mut e = Vector3::zeros();
                        e[a % 3] = T::one();
                        let m = if a < 3 {
                            lunar_dynamics::Motion::new(Vector3::zeros(), e)
                        } else {
                            lunar_dynamics::Motion::new(e, Vector3::zeros())
                        };
                        put(body.idx_v + a, &om.act_motion(&m));
                    }
                }
                lunar_dynamics::joint::JointKind::Fixed => {}
                jk => put(body.idx_v, &om.act_motion(&jk.motion(T::one()))),
            }
            j = body.parent;
        }
        Ok(p.z - prim.radius - T::of(ground))
    }

    /// The non-foot probe of [`World::nonfoot_clearance`]: (primitive, point, terrain height
    /// below it), `None` without non-foot primitives.
    fn lowest_nonfoot_probe(&self) -> Option<(usize, usize, f64)> {
        let mut gap = f64::INFINITY;
        let mut lowest: Option<(usize, usize, f64)> = None;
        let top = self.terrain.max_height();
        for (ip, prim) in self.primitives.iter().enumerate() {
            if prim.foot.is_some() {
                continue;
            }
            let x = &self.data.world_from_body[prim.body];
            let rv = x.rotation.map(|e| e.val());
            let tv = x.translation.map(|e| e.val());
            let bc = rv * prim.bound_center + tv;
            if bc.z - prim.bound_radius - top >= gap {
                continue;
            }
            for (k, p) in prim.points.iter().enumerate() {
                if prim.inside_foot[k] {
                    continue;
                }
                let pb = p.map(|e| e.val());
                let pw = rv * pb + tv;
                let ground = self.terrain.height_at(pw.x, pw.y).unwrap_or(0.0);
                let g = pw.z - prim.radius.val() - ground;
                if g < gap {
                    gap = g;
                    lowest = Some((ip, k, ground));
                }
            }
        }
        lowest
    }

    /// Configuration `q` (nq).
    pub fn q(&self) -> &DVector<T> {
        &self.q
    }
    /// Velocity `v` (nv).
    pub fn v(&self) -> &DVector<T> {
        &self.v
    }
    /// Simulation time (s) = steps · dt.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.settings.dt
    }
    /// Number of steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Current joint positions (the actuated coordinates, `model.joint_names` order) into `out`.
    pub fn joint_positions(&self, out: &mut [T]) {
        for (j, &iq) in self.actuation.idx_q.iter().enumerate() {
            out[j] = self.q[iq];
        }
    }

    /// Sets the state (and resets time to `time`). Rejects wrong lengths and non-finite
    /// entries; the free-flyer quaternion is normalised.
    pub fn set_state(&mut self, q: &[T], v: &[T], time: f64) -> Result<(), SimError> {
        if q.len() != self.model.nq {
            return Err(SimError::Dimension {
                what: "q",
                expected: self.model.nq,
                got: q.len(),
            });
        }
        if v.len() != self.model.nv {
            return Err(SimError::Dimension {
                what: "v",
                expected: self.model.nv,
                got: v.len(),
            });
        }
        if let Some(index) = first_non_finite(q) {
            return Err(SimError::NonFinite {
                what: "state q",
                index,
                time,
            });
        }
        if let Some(index) = first_non_finite(v) {
            return Err(SimError::NonFinite {
                what: "state v",
                index,
                time,
            });
        }
        self.q.copy_from_slice(q);
        self.v.copy_from_slice(v);
        if matches!(
            self.model.bodies[0].joint,
            lunar_model::JointType::FreeFlyer
        ) {
            let n = (q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]).sqrt();
            for k in 3..7 {
                self.q[k] /= n;
            }
        }
        self.steps = (time / self.settings.dt).round() as u64;
        Ok(())
    }

    /// Recomputes `data` placements and velocities at the current state (after a step `data`
    /// holds the step's start state). The world sizes every buffer from its model, so the
    /// error ([`SimError::Dynamics`]) would be a bug of the world.
    pub fn update_kinematics(&mut self) -> Result<(), SimError> {
        lunar_dynamics::forward_kinematics(
            &self.model,
            &mut self.data,
            self.q.as_slice(),
            self.v.as_slice(),
        )?;
        Ok(())
    }

    /// Kinetic and gravitational potential energy of the current state (errors as
    /// [`World::update_kinematics`]).
    pub fn energy(&mut self) -> Result<Energy<T>, SimError> {
        let kinetic = lunar_dynamics::kinetic_energy(
            &self.model,
            &mut self.data,
            self.q.as_slice(),
            self.v.as_slice(),
        )?;
        let potential =
            lunar_dynamics::potential_energy(&self.model, &mut self.data, self.q.as_slice())?;
        Ok(Energy { kinetic, potential })
    }

    /// Advances one step with PD position targets `targets` (one per actuated joint, rad).
    /// Allocation-free. On error the state is unchanged.
    pub fn step(&mut self, targets: &[T]) -> Result<StepInfo, SimError> {
        let time = self.time();
        let nj = self.actuation.len();
        if targets.len() != nj {
            return Err(SimError::Dimension {
                what: "targets",
                expected: nj,
                got: targets.len(),
            });
        }
        if let Some(index) = first_non_finite(targets) {
            return Err(SimError::NonFinite {
                what: "target",
                index,
                time,
            });
        }
        if let Some(index) = first_non_finite(self.q.as_slice()) {
            return Err(SimError::NonFinite {
                what: "state q",
                index,
                time,
            });
        }
        if let Some(index) = first_non_finite(self.v.as_slice()) {
            return Err(SimError::NonFinite {
                what: "state v",
                index,
                time,
            });
        }
        let dt = T::of(self.settings.dt);
        let (model, data) = (&self.model, &mut self.data);
        let (q, v) = (self.q.as_slice(), self.v.as_slice());
        lunar_dynamics::forward_kinematics(model, data, q, v)?;
        let info = detect(
            &self.terrain,
            &self.settings,
            data,
            &self.primitives,
            &mut self.feet,
            &mut self.contacts,
            time + self.settings.dt,
        );
        self.tau.fill(T::zero());
        self.k_diag.fill(T::zero());
        self.d_diag.fill(T::zero());
        self.actuation.compute(
            q,
            v,
            targets,
            self.tau.as_mut_slice(),
            self.k_diag.as_mut_slice(),
            self.d_diag.as_mut_slice(),
        );
        match self.settings.integrator {
            Integrator::SemiImplicitEuler => {
                for f in self.fext.iter_mut() {
                    *f = Force::zero();
                }
                for c in &self.contacts {
                    let x = &data.world_from_body[c.body];
                    let r = c.point - x.translation;
                    let lin = mat_tr_vec(&x.rotation, &c.force);
                    let ang = mat_tr_vec(&x.rotation, &cross(&r, &c.force));
                    let f = &mut self.fext[c.body];
                    f.linear += lin;
                    f.angular += ang;
                }
                let qdd = lunar_dynamics::aba(model, data, q, v, self.tau.as_slice(), &self.fext)?;
                for i in 0..self.v_next.len() {
                    self.v_next[i] = v[i] + dt * qdd[i];
                }
            }
            Integrator::ImplicitDamping => {
                lunar_dynamics::crba(model, data, q)?;
                self.mat.copy_from(&data.mass_matrix);
                lunar_dynamics::nonlinear_effects(model, data, q, v)?;
                let dt2 = dt * dt;
                for i in 0..self.rhs.len() {
                    self.rhs[i] = self.tau[i] - data.nle[i] - dt * self.k_diag[i] * v[i];
                    self.mat[(i, i)] += dt * self.d_diag[i] + dt2 * self.k_diag[i];
                }
                for c in &self.contacts {
                    point_jacobian(model, data, c.body, &c.point, &mut self.jac);
                    let w: Matrix3<T> = c.damping * dt + c.stiffness * dt2;
                    // v_c = J v; rhs += Jᵀ (f − dt·K·v_c); mat += Jᵀ W J
                    let mut vc = Vector3::zeros();
                    for i in 0..self.jac.ncols() {
                        vc += self.jac.column(i) * v[i];
                    }
                    let g = c.force - mat_vec(&c.stiffness, &vc) * dt;
                    add_jt_w_j(&self.jac, &w, &g, &mut self.mat, &mut self.rhs);
                }
                if !ltl_solve_in_place(&mut self.mat, &self.dof_parent, &mut self.rhs) {
                    return Err(SimError::Singular { time });
                }
                for i in 0..self.v_next.len() {
                    self.v_next[i] = v[i] + dt * self.rhs[i];
                }
            }
        }
        lunar_dynamics::integrate(
            model,
            q,
            self.v_next.as_slice(),
            dt,
            self.q_next.as_mut_slice(),
        )?;
        if let Some(index) = first_non_finite(self.v_next.as_slice()) {
            return Err(SimError::NonFinite {
                what: "next v",
                index,
                time,
            });
        }
        if let Some(index) = first_non_finite(self.q_next.as_slice()) {
            return Err(SimError::NonFinite {
                what: "next q",
                index,
                time,
            });
        }
        std::mem::swap(&mut self.q, &mut self.q_next);
        std::mem::swap(&mut self.v, &mut self.v_next);
        self.steps += 1;
        self.last = info;
        Ok(info)
    }
}

/// Contact detection and forces at the current FK state; fills `contacts` and `feet`.
fn detect<T: Scalar>(
    terrain: &Terrain,
    settings: &SimSettings,
    data: &Data<T>,
    primitives: &[Primitive<T>],
    feet: &mut [FootState<T>],
    contacts: &mut Vec<Contact<T>>,
    time: f64,
) -> StepInfo {
    contacts.clear();
    for f in feet.iter_mut() {
        f.in_contact = false;
        f.normal_force = T::zero();
        f.penetration = T::zero();
    }
    let cs = &settings.contact;
    let margin = cs.margin;
    let mut info = StepInfo {
        time,
        ..StepInfo::default()
    };
    for (pi, prim) in primitives.iter().enumerate() {
        let x = &data.world_from_body[prim.body];
        let rv = x.rotation.map(|e| e.val());
        let tv = x.translation.map(|e| e.val());
        let bc = rv * prim.bound_center + tv;
        if !terrain.may_touch(&bc, prim.bound_radius, margin) {
            continue;
        }
        let ov = &data.ov[prim.body];
        for (k, p) in prim.points.iter().enumerate() {
            let inside_foot = prim.inside_foot.get(k).copied().unwrap_or(false);
            let pw = x.act_point(p);
            terrain.probe(&pw, prim.radius, margin, |hit| {
                if hit.depth <= T::zero() {
                    return;
                }
                let vel = ov.linear + cross(&ov.angular, &hit.point);
                let cf = contact_force(cs, hit.depth, &hit.normal, &vel);
                if cf.normal_force <= T::zero() || contacts.len() == contacts.capacity() {
                    return;
                }
                contacts.push(Contact {
                    body: prim.body,
                    primitive: pi,
                    foot: prim.foot,
                    feature: hit.feature,
                    point: hit.point,
                    normal: hit.normal,
                    force: cf.force,
                    normal_force: cf.normal_force,
                    depth: hit.depth,
                    stiffness: cf.stiffness,
                    damping: cf.damping,
                });
                info.contacts += 1;
                info.normal_force_total += cf.normal_force.val();
                info.max_penetration = info.max_penetration.max(hit.depth.val());
                match prim.foot {
                    Some(fi) => {
                        let f = &mut feet[fi];
                        f.in_contact = true;
                        f.normal_force += cf.normal_force;
                        if hit.depth > f.penetration {
                            f.penetration = hit.depth;
                        }
                    }
                    None => {
                        info.nontactile_contacts += 1;
                        info.nontactile_inside_feet += usize::from(inside_foot);
                    }
                }
            });
        }
    }
    info.feet_in_contact = feet.iter().filter(|f| f.in_contact).count();
    info
}

/// Marks each probe of a non-foot primitive whose centre lies inside a foot sphere of the
/// same body (`|p − c| < r_foot`, body frame).
fn mark_probes_inside_feet<T: Scalar>(primitives: &mut [Primitive<T>]) {
    let feet: Vec<(usize, Vector3<f64>, f64)> = primitives
        .iter()
        .filter(|p| p.foot.is_some())
        .map(|p| (p.body, p.points[0].map(|e| e.val()), p.radius.val()))
        .collect();
    for prim in primitives.iter_mut().filter(|p| p.foot.is_none()) {
        prim.inside_foot = prim
            .points
            .iter()
            .map(|p| {
                let p = p.map(|e| e.val());
                feet.iter()
                    .any(|(b, c, rf)| *b == prim.body && (p - c).norm() < *rf)
            })
            .collect();
    }
}

/// 3×nv Jacobian of the world velocity of the world point `p` fixed to body `b`
/// (requires FK and CRBA — `data.os` — at the current q).
fn point_jacobian<T: Scalar>(
    model: &Model<T>,
    data: &Data<T>,
    b: usize,
    p: &Vector3<T>,
    jac: &mut Matrix3xX<T>,
) {
    jac.fill(T::zero());
    let mut i = Some(b);
    while let Some(k) = i {
        let body = &model.bodies[k];
        match body.joint {
            lunar_model::JointType::FreeFlyer => {
                let x = &data.world_from_body[k];
                let r = p - x.translation;
                for a in 0..3 {
                    let col = x.rotation.column(a).into_owned();
                    jac.column_mut(body.idx_v + a).copy_from(&col);
                    jac.column_mut(body.idx_v + 3 + a)
                        .copy_from(&cross(&col, &r));
                }
            }
            lunar_model::JointType::Fixed => {}
            _ => {
                let s = &data.os[k];
                let col = s.linear + cross(&s.angular, p);
                jac.column_mut(body.idx_v).copy_from(&col);
            }
        }
        i = body.parent;
    }
}

/// `mat += Jᵀ W J` (lower triangle only, all the solver reads), `rhs += Jᵀ g` for a 3×nv `J`
/// (skipping its zero columns).
fn add_jt_w_j<T: Scalar>(
    jac: &Matrix3xX<T>,
    w: &Matrix3<T>,
    g: &Vector3<T>,
    mat: &mut DMatrix<T>,
    rhs: &mut DVector<T>,
) {
    let n = jac.ncols();
    for a in 0..n {
        let ja = jac.fixed_view::<3, 1>(0, a);
        if ja.iter().all(|x| x.val() == 0.0) {
            continue;
        }
        rhs[a] += ja.dot(g);
        let wa = mat_tr_vec(w, &Vector3::new(ja[0], ja[1], ja[2])); // (Jᵀ W)_a = (Wᵀ J_a)ᵀ
        for b in 0..=a {
            let jb = jac.fixed_view::<3, 1>(0, b);
            mat[(a, b)] += wa.dot(&jb);
        }
    }
}

/// Parent of each velocity coordinate (`usize::MAX` for none): within a multi-dof joint the
/// previous coordinate, else the last coordinate of the nearest ancestor with dofs.
fn dof_parents<T: Scalar>(model: &Model<T>) -> Vec<usize> {
    let mut parent = vec![usize::MAX; model.nv];
    let mut last = vec![usize::MAX; model.bodies.len()];
    for (k, body) in model.bodies.iter().enumerate() {
        let up = body.parent.map_or(usize::MAX, |p| last[p]);
        let n = body.joint.nv();
        for d in 0..n {
            parent[body.idx_v + d] = if d == 0 { up } else { body.idx_v + d - 1 };
        }
        last[k] = if n > 0 { body.idx_v + n - 1 } else { up };
    }
    parent
}

/// Solves `A x = b` in place for the symmetric positive-definite `A` whose sparsity follows the
/// tree `parent` (mass matrix plus contact terms `JᵀWJ`, which only couple coordinates on one
/// root path): the LTL factorisation `A = LᵀL` of Featherstone (2008, Table 6.3), which visits
/// only ancestor pairs, then `Lᵀy = b`, `Lx = y`. Reads the lower triangle; overwrites it with
/// `L`; `b` becomes `x`. Returns false if `A` is not positive definite.
fn ltl_solve_in_place<T: Scalar>(a: &mut DMatrix<T>, parent: &[usize], b: &mut DVector<T>) -> bool {
    let n = a.nrows();
    for k in (0..n).rev() {
        let d = a[(k, k)];
        if d.val() <= 0.0 || !d.val().is_finite() {
            return false;
        }
        let l = d.sqrt();
        a[(k, k)] = l;
        let mut i = parent[k];
        while i != usize::MAX {
            a[(k, i)] /= l;
            i = parent[i];
        }
        let mut i = parent[k];
        while i != usize::MAX {
            let lki = a[(k, i)];
            let mut j = i;
            while j != usize::MAX {
                let lkj = a[(k, j)];
                a[(i, j)] -= lki * lkj;
                j = parent[j];
            }
            i = parent[i];
        }
    }
    // Lᵀ y = b: y_k = b_k / L_kk, then remove L_ki y_k from the ancestors' rows.
    for k in (0..n).rev() {
        b[k] /= a[(k, k)];
        let yk = b[k];
        let mut i = parent[k];
        while i != usize::MAX {
            b[i] -= a[(k, i)] * yk;
            i = parent[i];
        }
    }
    // L x = y: x_k = (y_k − Σ_{i ancestor of k} L_ki x_i) / L_kk, roots first.
    for k in 0..n {
        let mut s = b[k];
        let mut i = parent[k];
        while i != usize::MAX {
            s -= a[(k, i)] * b[i];
            i = parent[i];
        }
        b[k] = s / a[(k, k)];
    }
    true
}
