//! [`JumpEnv`]: the A1 jumping under lunar gravity (3M-DRL's `plane` and `platform` tasks).
//!
//! # Control
//!
//! One [`Env::step`] holds the action for [`JumpSettings::control_dt`] (default 20 ms) over
//! physics steps of `sim.dt` (default 1 ms). The action (12 components, clipped to [−1, 1];
//! NaN/∞ or a wrong size is an error and changes nothing) becomes PD position targets at every
//! physics step:
//!
//! - [`ActionMode::Residual`] (3M-DRL eq. 8): `target_j(t) = a_MPTG,j(t) + b·action_j`, with
//!   `b` = [`JumpSettings::action_bound`] (rad) and the prior evaluated at each physics step's
//!   start at the prior's clock time `τ` ([`JumpSettings::clock`]: the episode time mod `T`
//!   in open loop, or held at the pre-landing point until touchdown). With
//!   [`JumpSettings::velocity_feedforward`] (default) the simulator receives
//!   `target + (Kd/Kp)·ȧ_MPTG(t)` so that its PD tracks the prior's velocity too;
//!   [`JumpEnv::targets`] reports what the simulator received;
//! - [`ActionMode::NoMptg`] (ablation): `target_j = mid_j + half_j·action_j` over each joint's
//!   URDF range.
//!
//! Joint order everywhere: `Model::joint_names` = FR, FL, RR, RL × (hip, thigh, knee).
//!
//! # Observation (f32, [`OBS_DIM`] = 53)
//!
//! | slots | what | frame / scaling |
//! |---|---|---|
//! | 0 | trunk-origin height above the surface the last jump left, `z − z_left` | m |
//! | 1..5 | trunk orientation quaternion `(x, y, z, w)` | world_from_trunk, sign with w ≥ 0 |
//! | 5..8 | trunk-origin linear velocity | world, × [`LIN_VEL_SCALE`] (m/s) |
//! | 8..11 | trunk angular velocity | trunk frame (IMU), × [`ANG_VEL_SCALE`] (rad/s) |
//! | 11..23 | joint angles | rad |
//! | 23..35 | joint velocities | × [`JOINT_VEL_SCALE`] (rad/s) |
//! | 35..47 | joint torques actually applied ([`World::applied_torques`]) | ÷ each joint's effort limit (20 / 55 / 55 N·m) |
//! | 47..51 | foot contact flags FR, FL, RR, RL | 1 when the normal force > `stages.contact_force` |
//! | 51..53 | prior phase φ = τ/T as `(sin 2πφ, cos 2πφ)` | — |
//!
//! The horizontal position is not observed: it grows without bound over an episode and says
//! nothing the task needs (the platform is reached through the height above the surface left
//! and the contacts).
//!
//! # Episode
//!
//! [`Env::reset`] places the robot at x = y = 0 in the prior's posture at its start time (feet
//! `spawn_clearance` above the ground; with [`JumpSettings::reset`]'s noise, drawn from the
//! seed: joint offsets, trunk roll and pitch, the start time in the standing segment), lets it
//! settle for `settle_time` holding that posture, adds the trunk velocity noise and starts the
//! episode (t = 0, stage takeoff). The episode is *terminated* by a fall (a physics step with
//! more than `fall_contacts` non-foot contact points) and *truncated* at `time_limit`. After
//! either (or a simulation failure) `step` returns [`EnvError::NeedsReset`].
//!
//! `info()` holds `t`, `stage` (0–3, [`Stage::index`]), `phase`, `jumps`, `nontactile`, `power`,
//! `reward` and the reward's breakdown (see [`crate::reward`]).

use lunar_model::{BaseKind, Model};
use lunar_mptg::{LEGS, LegGeometry, Mptg, PriorClock};
use lunar_sim::{SimError, SimSettings, StepInfo, World, quat_to_rpy};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::env::{Env, EpisodeStats, InfoEntry, Transition, check_action};
use crate::error::EnvError;
use crate::metrics::{JumpMetrics, JumpTracker, TrackSample};
use crate::randomiser::{EpisodeDraw, Randomiser};
use crate::reward::{Reward, RewardContext};
use crate::settings::{ActionMode, JumpSettings, Task, substeps};
use crate::stage::{Stage, StageMachine, StageSample};
use crate::state::{N_FEET, N_JOINTS, RobotState};

/// The A1 URDF bundled with the crate (`assets/a1/a1.urdf`).
pub const A1_URDF: &str = include_str!("../../../assets/a1/a1.urdf");

/// Observation size.
pub const OBS_DIM: usize = 53;
/// Action size (12 residual joint angles).
pub const ACT_DIM: usize = N_JOINTS;
/// Scale of the linear velocity in the observation (1/(2 m/s)).
pub const LIN_VEL_SCALE: f64 = 0.5;
/// Scale of the angular velocity in the observation (1/(4 rad/s)).
pub const ANG_VEL_SCALE: f64 = 0.25;
/// Scale of the joint velocities in the observation (1/(20 rad/s)).
pub const JOINT_VEL_SCALE: f64 = 0.05;

/// Fixed `info` entries before the reward breakdown.
const INFO_FIXED: [&str; 7] = [
    "t",
    "stage",
    "phase",
    "jumps",
    "nontactile",
    "power",
    "reward",
];

/// Rotation matrix (row-major) of a unit quaternion `(x, y, z, w)`.
fn rot(x: f64, y: f64, z: f64, w: f64) -> [[f64; 3]; 3] {
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
        ],
        [
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
        ],
        [
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// The jump environment (module doc). `Send`: it may be stepped on another thread.
#[derive(Debug)]
pub struct JumpEnv {
    settings: JumpSettings,
    world: World<f64>,
    mptg: Mptg,
    clock: PriorClock,
    reward: Box<dyn Reward>,
    breakdown: Vec<f64>,
    info: Vec<InfoEntry>,
    stages: StageMachine,
    tracker: JumpTracker,
    state: RobotState,
    substeps: usize,
    /// Physics steps of a control step that starts in each stage ([`Stage::index`] order).
    stage_substeps: [usize; 4],
    foot_index: [usize; N_FEET],
    mid: [f64; N_JOINTS],
    half: [f64; N_JOINTS],
    targets: [f64; N_JOINTS],
    t0: f64,
    xy0: [f64; 2],
    stand_height: f64,
    weight: f64,
    ground_left: f64,
    min_clearance: f64,
    active: bool,
    fell: bool,
    reward_total: f64,
    power: f64,
    /// The residual the last control step added to the prior (rad, (12)).
    residual: [f64; N_JOINTS],
    /// The stage whose first step's residual is being held (`hold_residual_in_stage`).
    held_in: Option<Stage>,
    /// Per-episode randomisation (off by default) and its observation delay line.
    randomiser: Randomiser,
    /// Scratch configuration and velocity for resets (nq), (nv): a reset allocates nothing.
    q_buf: Vec<f64>,
    v_buf: Vec<f64>,
}

impl JumpEnv {
    /// The task described by `settings` on the bundled A1, with the reward of
    /// `settings.reward`.
    pub fn new(settings: JumpSettings) -> Result<Self, EnvError> {
        let reward = settings.reward.build();
        let model = Model::from_urdf_str(A1_URDF, BaseKind::Floating)
            .map_err(|e| EnvError::Task(format!("bundled A1 URDF: {e}")))?
            .model;
        Self::with_model(model, settings, reward)
    }

    /// The task with a user reward (see [`Reward`]).
    pub fn with_reward(settings: JumpSettings, reward: Box<dyn Reward>) -> Result<Self, EnvError> {
        let model = Model::from_urdf_str(A1_URDF, BaseKind::Floating)
            .map_err(|e| EnvError::Task(format!("bundled A1 URDF: {e}")))?
            .model;
        Self::with_model(model, settings, reward)
    }

    /// The task on any A1-like model (12 joints, four `*_toe` foot spheres, the legs of
    /// [`LEGS`]).
    pub fn with_model(
        model: Model<f64>,
        settings: JumpSettings,
        reward: Box<dyn Reward>,
    ) -> Result<Self, EnvError> {
        settings.validate()?;
        let mptg = Mptg::new(settings.main_points.clone(), LegGeometry::a1())
            .map_err(|e| EnvError::Mptg(e.to_string()))?;
        let mut sim: SimSettings = settings.sim.clone();
        if settings.task == Task::Platform {
            sim.terrain.boxes.push(settings.platform.box_spec(0.0));
        }
        let weight = model.total_mass() * sim.gravity_magnitude();
        let world = World::new(model, sim).map_err(|e| EnvError::Sim(e.to_string()))?;
        if world.actuation().len() != N_JOINTS {
            return Err(EnvError::Task(format!(
                "the model has {} actuated joints, the jump tasks need {N_JOINTS}",
                world.actuation().len()
            )));
        }
        let mut foot_index = [0; N_FEET];
        for (leg, name) in LEGS.iter().enumerate() {
            foot_index[leg] = world
                .feet()
                .iter()
                .position(|f| f.link.starts_with(name))
                .ok_or_else(|| EnvError::Task(format!("no foot sphere on leg {name}")))?;
        }
        let mut mid = [0.0; N_JOINTS];
        let mut half = [0.0; N_JOINTS];
        for j in 0..N_JOINTS {
            let (lo, hi) = world.actuation().limits(j);
            mid[j] = 0.5 * (lo + hi);
            half[j] = 0.5 * (hi - lo);
        }
        let n_terms = reward.terms().len();
        let mut info = Vec::with_capacity(INFO_FIXED.len() + n_terms);
        for k in INFO_FIXED {
            info.push((k, 0.0));
        }
        for &k in reward.terms() {
            info.push((k, 0.0));
        }
        let sub = substeps(settings.control_dt, settings.sim.dt).unwrap_or(1);
        let stage_substeps = settings.stage_control_dt.map_or([sub; 4], |p| {
            p.map(|dt| substeps(dt, settings.sim.dt).unwrap_or(sub))
        });
        let stages = StageMachine::new(settings.stages);
        let clock = PriorClock::new(settings.clock, &settings.main_points);
        let tracker = JumpTracker::new(settings.stages.contact_force, settings.stages.liftoff_time);
        Ok(Self {
            mptg,
            clock,
            reward,
            breakdown: vec![0.0; n_terms],
            info,
            stages,
            tracker,
            state: RobotState::default(),
            substeps: sub,
            stage_substeps,
            foot_index,
            mid,
            half,
            targets: [0.0; N_JOINTS],
            t0: 0.0,
            xy0: [0.0; 2],
            stand_height: 0.0,
            weight,
            ground_left: 0.0,
            min_clearance: f64::INFINITY,
            active: false,
            fell: false,
            reward_total: 0.0,
            power: 0.0,
            residual: [0.0; N_JOINTS],
            held_in: None,
            randomiser: Randomiser::new(settings.randomisation),
            q_buf: vec![0.0; world.model().nq],
            v_buf: vec![0.0; world.model().nv],
            world,
            settings,
        })
    }

    /// The settings.
    pub fn settings(&self) -> &JumpSettings {
        &self.settings
    }
    /// The simulated world.
    pub fn world(&self) -> &World<f64> {
        &self.world
    }
    /// The MPTG prior.
    pub fn mptg(&self) -> &Mptg {
        &self.mptg
    }
    /// The prior's clock (its time `τ` is where the prior is read).
    pub fn clock(&self) -> &PriorClock {
        &self.clock
    }
    /// The prior `a_MPTG(τ)` now, at the clock's time, plus `takeoff_offset` in the takeoff
    /// stage (rad, joint order of [`RobotState::q`]); the joint range's centre in the no-MPTG
    /// ablation.
    pub fn prior(&self) -> [f64; N_JOINTS] {
        match self.settings.action_mode {
            ActionMode::Residual => self.with_offset(self.mptg.joint_targets(self.clock.tau())),
            ActionMode::NoMptg => self.mid,
        }
    }
    /// `q` plus `takeoff_offset` while the stage is takeoff.
    fn with_offset(&self, mut q: [f64; N_JOINTS]) -> [f64; N_JOINTS] {
        if self.stages.stage() == Stage::Takeoff {
            for (qj, o) in q.iter_mut().zip(self.settings.takeoff_offset) {
                *qj += o;
            }
        }
        q
    }
    /// Smallest gap between a non-foot collision probe and the terrain below it over the
    /// episode so far (m; [`World::nonfoot_clearance`] at every physics step).
    pub fn min_clearance(&self) -> f64 {
        self.min_clearance
    }
    /// The reward.
    pub fn reward(&self) -> &dyn Reward {
        self.reward.as_ref()
    }
    /// The robot after the last physics step.
    pub fn state(&self) -> &RobotState {
        &self.state
    }
    /// The current stage.
    pub fn stage(&self) -> Stage {
        self.stages.stage()
    }
    /// PD targets of the last physics step (rad).
    pub fn targets(&self) -> &[f64; N_JOINTS] {
        &self.targets
    }
    /// Episode time (s).
    pub fn time(&self) -> f64 {
        self.world.time() - self.t0
    }
    /// Physics steps per control step of `control_dt`.
    pub fn substeps(&self) -> usize {
        self.substeps
    }
    /// Physics steps of a control step that starts in `stage` (`stage_control_dt`, else
    /// those of `control_dt`).
    pub fn substeps_in(&self, stage: Stage) -> usize {
        self.stage_substeps[stage.index()]
    }
    /// Trunk-origin height above the ground standing in the initial posture (m).
    pub fn stand_height(&self) -> f64 {
        self.stand_height
    }
    /// The episode ended by a fall.
    pub fn fell(&self) -> bool {
        self.fell
    }
    /// The jump tracker of the episode.
    pub fn tracker(&self) -> &JumpTracker {
        &self.tracker
    }
    /// The episode's jump metrics (Table 2; with Table 3's checkpoints on the platform task).
    pub fn metrics(&self) -> JumpMetrics {
        let p = &self.settings.platform;
        let platform = (self.settings.task == Task::Platform).then_some((
            p.height,
            p.tolerance,
            p.ground_jumps_after,
        ));
        self.tracker.metrics(platform)
    }

    /// The residual bound of joint `j` (rad) for the next control step: `action_bound` × its
    /// joint type's `action_bound_scale` (joints are hip, thigh, knee per leg), × the
    /// `stance_bound_scale` when a foot touches the ground now, × the current stage's
    /// `stage_bound_scale`.
    pub fn joint_bound(&self, j: usize) -> f64 {
        self.type_bound(j) * self.phase_bound_scale()
    }

    /// This episode's randomisation draws (all 1 / 0 when `[randomisation]` is off).
    pub fn randomisation(&self) -> EpisodeDraw {
        self.randomiser.draw()
    }

    /// The residual the last control step added to the prior (rad, joint order of
    /// [`RobotState::q`]); zeros after a reset.
    pub fn residual(&self) -> &[f64; N_JOINTS] {
        &self.residual
    }

    /// `action_bound` × joint `j`'s type scale (rad).
    fn type_bound(&self, j: usize) -> f64 {
        self.settings.action_bound * self.settings.action_bound_scale[j % 3]
    }

    /// The bound's phase multiplier: `stance_bound_scale` with a foot on the ground (else 1)
    /// × the current stage's `stage_bound_scale`.
    fn phase_bound_scale(&self) -> f64 {
        let stage = self.stages.stage();
        let stance = if self.state.foot_contact.iter().any(|&c| c) {
            self.settings.stance_bound_scale.in_stage(stage)
        } else {
            1.0
        };
        stance * self.settings.stage_bound_scale[stage.index()]
    }

    /// The PD targets at prior time `t`: the prior plus this step's residual, or (no-MPTG) the
    /// joint range's point of the clipped action `a`.
    fn targets_at(&self, t: f64, a: &[f32]) -> [f64; N_JOINTS] {
        let mut q = [0.0; N_JOINTS];
        match self.settings.action_mode {
            ActionMode::Residual => {
                let prior = self.with_offset(self.mptg.joint_targets(t));
                for j in 0..N_JOINTS {
                    q[j] = prior[j] + self.residual[j];
                }
                if self.settings.velocity_feedforward {
                    let h = self.settings.sim.dt;
                    let ahead = self.mptg.joint_targets(t + h);
                    let behind = self.mptg.joint_targets(t - h);
                    let act = self.world.actuation();
                    for j in 0..N_JOINTS {
                        if act.kp[j] > 0.0 {
                            let qd = (ahead[j] - behind[j]) / (2.0 * h);
                            q[j] += act.kd[j] / act.kp[j] * qd;
                        }
                    }
                }
            }
            ActionMode::NoMptg => {
                for j in 0..N_JOINTS {
                    q[j] = self.mid[j] + self.half[j] * a[j].clamp(-1.0, 1.0) as f64;
                }
            }
        }
        q
    }

    /// Terrain height under `(x, y)` (0 where nothing is below).
    fn height_at(&self, x: f64, y: f64) -> f64 {
        self.world.terrain().height_at(x, y).unwrap_or(0.0)
    }

    /// Refreshes `self.state` from the world (after a physics step; the torques are the ones
    /// that step applied).
    fn read_state(&mut self, info: &StepInfo) {
        let nontactile = self.nontactile(info);
        let (q, v) = (self.world.q(), self.world.v());
        let s = &mut self.state;
        s.t = self.world.time() - self.t0;
        s.pos = [q[0], q[1], q[2]];
        s.quat = [q[3], q[4], q[5], q[6]];
        s.rpy = quat_to_rpy(q[3], q[4], q[5], q[6]);
        let r = rot(q[3], q[4], q[5], q[6]);
        for i in 0..3 {
            s.lin_vel[i] = (0..3).map(|k| r[i][k] * v[k]).sum();
            s.ang_vel[i] = v[3 + i];
        }
        let act = self.world.actuation();
        let tau = self.world.applied_torques();
        for j in 0..N_JOINTS {
            s.q[j] = q[act.idx_q[j]];
            s.qd[j] = v[act.idx_v[j]];
            s.tau[j] = tau[act.idx_v[j]];
        }
        let feet = self.world.feet();
        let data = self.world.data();
        for (leg, &fi) in self.foot_index.iter().enumerate() {
            s.foot_forces[leg] = feet[fi].normal_force;
            s.foot_contact[leg] = feet[fi].normal_force > self.settings.stages.contact_force;
            let p = &self.world.primitives()[feet[fi].primitive];
            let x = &data.world_from_body[p.body];
            let c = x.rotation * p.points[0] + x.translation;
            s.foot_pos[leg] = [c.x, c.y, c.z];
        }
        s.ground_height = self
            .world
            .terrain()
            .height_at(s.pos[0], s.pos[1])
            .unwrap_or(0.0);
        s.nontactile_contacts = nontactile;
    }

    /// The non-foot contact points of a physics step that count toward a fall and the
    /// reward's contact penalty ([`JumpSettings::fall_ignores_feet_interior`]).
    fn nontactile(&self, info: &StepInfo) -> usize {
        if self.settings.fall_ignores_feet_interior {
            info.nontactile_contacts - info.nontactile_inside_feet
        } else {
            info.nontactile_contacts
        }
    }

    /// Terrain height under the centroid of the feet in contact (or under the trunk).
    fn support_height(&self) -> f64 {
        let s = &self.state;
        let (mut x, mut y, mut n) = (0.0, 0.0, 0.0);
        for leg in 0..N_FEET {
            if s.foot_contact[leg] {
                x += s.foot_pos[leg][0];
                y += s.foot_pos[leg][1];
                n += 1.0;
            }
        }
        if n > 0.0 {
            self.height_at(x / n, y / n)
        } else {
            s.ground_height
        }
    }

    /// Places the robot at x = y = 0 in `pose` with trunk `roll`, `pitch` (rad), at rest, its
    /// lowest foot sphere `spawn_clearance` above the terrain; time 0.
    fn spawn(&mut self, pose: &[f64; N_JOINTS], roll: f64, pitch: f64) -> Result<(), SimError> {
        let (q, v) = (&mut self.q_buf, &mut self.v_buf);
        q.fill(0.0);
        v.fill(0.0);
        let (cr, sr) = ((0.5 * roll).cos(), (0.5 * roll).sin());
        let (cp, sp) = ((0.5 * pitch).cos(), (0.5 * pitch).sin());
        // q_y(pitch) · q_x(roll) as (x, y, z, w)
        q[3..7].copy_from_slice(&[cp * sr, sp * cr, -sp * sr, cp * cr]);
        q[2] = 1.0;
        for (j, &iq) in self.world.actuation().idx_q.iter().enumerate() {
            q[iq] = pose[j];
        }
        self.world.set_state(q, v, 0.0)?;
        self.world.update_kinematics()?;
        let mut lowest = f64::INFINITY;
        for f in self.world.feet() {
            let p = &self.world.primitives()[f.primitive];
            let x = &self.world.data().world_from_body[p.body];
            let c = x.rotation * p.points[0] + x.translation;
            let ground = self.world.terrain().height_at(c.x, c.y).unwrap_or(0.0);
            lowest = lowest.min(c.z - p.radius - ground);
        }
        q[2] += self.settings.spawn_clearance - lowest;
        self.world.set_state(q, v, 0.0)
    }

    /// Adds `kick` = (linear world-frame m/s, angular trunk-frame rad/s) to the trunk's
    /// velocity, keeping the time.
    fn add_base_velocity(&mut self, kick: &[f64; 6]) -> Result<(), SimError> {
        let (q, v) = (&mut self.q_buf, &mut self.v_buf);
        q.copy_from_slice(self.world.q().as_slice());
        v.copy_from_slice(self.world.v().as_slice());
        // v[0..3] is the base-frame linear velocity: rotate the world-frame kick into it.
        let r = rot(q[3], q[4], q[5], q[6]);
        for i in 0..3 {
            v[i] += (0..3).map(|k| r[k][i] * kick[k]).sum::<f64>();
            v[3 + i] += kick[3 + i];
        }
        let t = self.world.time();
        self.world.set_state(q, v, t)
    }

    fn write_obs(&self, obs: &mut [f32]) {
        let s = &self.state;
        let sign = if s.quat[3] < 0.0 { -1.0 } else { 1.0 };
        let phase = self.clock.phase() * std::f64::consts::TAU;
        let act = self.world.actuation();
        let mut k = 0;
        let mut put = |x: f64| {
            obs[k] = x as f32;
            k += 1;
        };
        put(s.pos[2] - self.ground_left);
        for c in s.quat {
            put(sign * c);
        }
        for c in s.lin_vel {
            put(c * LIN_VEL_SCALE);
        }
        for c in s.ang_vel {
            put(c * ANG_VEL_SCALE);
        }
        for j in 0..N_JOINTS {
            put(s.q[j]);
        }
        for j in 0..N_JOINTS {
            put(s.qd[j] * JOINT_VEL_SCALE);
        }
        for j in 0..N_JOINTS {
            let e = act.effort[j];
            put(if e.is_finite() && e > 0.0 {
                s.tau[j] / e
            } else {
                s.tau[j]
            });
        }
        for c in s.foot_contact {
            put(if c { 1.0 } else { 0.0 });
        }
        put(phase.sin());
        put(phase.cos());
    }

    fn check_obs(obs: &[f32]) -> Result<(), EnvError> {
        if obs.len() != OBS_DIM {
            return Err(EnvError::ObsSize {
                expected: OBS_DIM,
                got: obs.len(),
            });
        }
        Ok(())
    }

    fn update_info(&mut self) {
        let fixed = [
            self.state.t,
            self.stages.stage().index() as f64,
            self.clock.phase(),
            self.tracker.jumps().len() as f64,
            self.state.nontactile_contacts as f64,
            self.power,
            self.reward_total,
        ];
        for (k, v) in fixed.into_iter().enumerate() {
            self.info[k].1 = v;
        }
        for (k, v) in self.breakdown.iter().enumerate() {
            self.info[INFO_FIXED.len() + k].1 = *v;
        }
    }
}

impl Env for JumpEnv {
    fn name(&self) -> &'static str {
        self.settings.task.name()
    }

    fn episode_stats(&self) -> Option<EpisodeStats> {
        let m = self.metrics();
        let none = m.jumps.is_empty();
        Some(EpisodeStats {
            jumps: m.jumps.len(),
            mean_apex: if none { f64::NAN } else { m.apex.mean },
            mean_distance: if none { f64::NAN } else { m.distance.mean },
            fell: m.fell,
        })
    }

    fn obs_dim(&self) -> usize {
        OBS_DIM
    }

    fn act_dim(&self) -> usize {
        ACT_DIM
    }

    fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        Self::check_obs(obs)?;
        self.active = false;
        let sim_err = |e: lunar_sim::SimError| EnvError::Sim(e.to_string());
        if self.randomiser.is_on() {
            let d = self.randomiser.reset(seed);
            let c = &self.settings.sim.contact;
            self.world
                .set_contact_law(
                    c.stiffness * d.stiffness_scale,
                    c.damping * d.damping_scale,
                    c.friction * d.friction_scale,
                )
                .map_err(sim_err)?;
        }
        let r = self.settings.reset;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut draw = |bound: f64| {
            if bound > 0.0 {
                rng.random_range(-bound..=bound)
            } else {
                0.0
            }
        };
        let start = -draw(r.phase_window).abs();
        self.clock.reset(start);
        let mut pose = self.mptg.joint_targets(self.clock.tau());
        for p in pose.iter_mut() {
            *p += draw(r.joint_noise);
        }
        let (roll, pitch) = (draw(r.attitude_noise), draw(r.attitude_noise));
        let mut kick = [0.0; 6];
        for (k, c) in kick.iter_mut().enumerate() {
            *c = draw(if k < 3 {
                r.linear_velocity_noise
            } else {
                r.angular_velocity_noise
            });
        }
        self.spawn(&pose, roll, pitch).map_err(sim_err)?;
        let settle = (self.settings.settle_time / self.settings.sim.dt).round() as usize;
        let mut info = StepInfo::default();
        for _ in 0..settle {
            info = self.world.step(&pose).map_err(sim_err)?;
        }
        self.t0 = self.world.time();
        if kick.iter().any(|&c| c != 0.0) {
            self.add_base_velocity(&kick).map_err(sim_err)?;
        }
        self.world.update_kinematics().map_err(sim_err)?;
        self.targets = pose;
        self.read_state(&info);
        self.xy0 = [self.state.pos[0], self.state.pos[1]];
        self.ground_left = self.support_height();
        self.stand_height = self.state.pos[2] - self.ground_left;
        self.min_clearance = self.world.nonfoot_clearance();
        self.stages.reset(0.0);
        self.tracker.reset(0.0, self.xy0, self.ground_left);
        self.fell = false;
        self.power = 0.0;
        self.reward_total = 0.0;
        self.residual = [0.0; N_JOINTS];
        self.held_in = None;
        self.breakdown.fill(0.0);
        self.update_info();
        self.write_obs(obs);
        self.randomiser.delay(obs, true);
        self.active = true;
        Ok(())
    }

    fn step(&mut self, action: &[f32], obs: &mut [f32]) -> Result<Transition, EnvError> {
        check_action(action, ACT_DIM)?;
        Self::check_obs(obs)?;
        if !self.active {
            return Err(EnvError::NeedsReset);
        }
        let dt = self.settings.sim.dt;
        let (mut power, mut peak, mut nontactile) = (0.0, 0.0_f64, 0);
        let mut done_sub = 0;
        if self.settings.action_mode == ActionMode::Residual {
            let stage = self.stages.stage();
            let hold = self.settings.hold_residual_in_stage[stage.index()];
            // a held stage keeps the residual of its first step
            if !(hold && self.held_in == Some(stage)) {
                // the bounds of this step, from the contacts at its start, held over its substeps
                self.residual = std::array::from_fn(|j| {
                    self.joint_bound(j) * action[j].clamp(-1.0, 1.0) as f64
                });
                self.held_in = hold.then_some(stage);
            }
        }
        // the period of this step, from the stage at its start
        let n_sub = self.substeps_in(self.stages.stage());
        for _ in 0..n_sub {
            let targets = self.targets_at(self.clock.tau(), action);
            let info = match self.world.step(&targets) {
                Ok(info) => info,
                Err(e) => {
                    self.active = false;
                    return Err(EnvError::Sim(e.to_string()));
                }
            };
            done_sub += 1;
            self.targets = targets;
            self.read_state(&info);
            self.min_clearance = self.min_clearance.min(self.world.nonfoot_clearance());
            let s = &self.state;
            power += (0..N_JOINTS)
                .map(|j| (s.tau[j] * s.qd[j]).abs())
                .sum::<f64>();
            peak = peak.max(s.total_foot_force());
            nontactile = nontactile.max(self.state.nontactile_contacts);
            let touching = s.foot_contact.iter().any(|&c| c);
            let wrapped = self.clock.advance(dt, touching);
            let sample = StageSample {
                t: s.t,
                vz: s.lin_vel[2],
                foot_forces: s.foot_forces,
                cycle_wrapped: wrapped,
            };
            let support = self.support_height();
            let s = &self.state;
            let was_in_flight = self.tracker.in_flight();
            self.tracker.update(&TrackSample {
                t: s.t,
                pos: s.pos,
                foot_forces: s.foot_forces,
                support_height: support,
            });
            if !was_in_flight && self.tracker.in_flight() {
                self.ground_left = self
                    .tracker
                    .current_ground_left()
                    .unwrap_or(self.ground_left);
                // randomisation: one pitch-rate kick per flight, at the confirmed lift-off
                let kick = self.randomiser.pitch_kick();
                if kick != 0.0
                    && let Err(e) = self.add_base_velocity(&[0.0, 0.0, 0.0, 0.0, kick, 0.0])
                {
                    self.active = false;
                    return Err(EnvError::Sim(e.to_string()));
                }
            }
            self.stages.update(&sample);
            if self.state.nontactile_contacts > self.settings.fall_contacts {
                self.fell = true;
                self.tracker.fall(self.state.t);
                break;
            }
        }
        self.power = power / done_sub.max(1) as f64;
        let prior = self.prior();
        let ctx = RewardContext {
            state: &self.state,
            stage: self.stages.stage(),
            prior: &prior,
            power: self.power,
            peak_foot_force: peak,
            nontactile_contacts: nontactile,
            fell: self.fell,
            ground_left: self.ground_left,
            stand_height: self.stand_height,
            weight: self.weight,
            gravity: self.settings.sim.gravity_magnitude(),
            period_scale: n_sub as f64 / self.substeps as f64,
        };
        let reward = self.reward.compute(&ctx, &mut self.breakdown);
        self.reward_total = reward;
        self.update_info();
        self.write_obs(obs);
        self.randomiser.delay(obs, false);
        let terminated = self.fell;
        let truncated = !terminated && self.state.t >= self.settings.time_limit - 0.5 * dt;
        if terminated || truncated {
            self.active = false;
        }
        Ok(Transition {
            reward,
            terminated,
            truncated,
        })
    }

    fn info(&self) -> &[InfoEntry] {
        &self.info
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_send<T: Send>() {}

    #[test]
    fn jump_env_is_send() {
        assert_send::<JumpEnv>();
    }
}
