//! The drop protocol of the book's chapter "Contact and simulation" (its PyBullet fixtures
//! `tests/fixtures/drop_pb_h*_mu*.csv`, `scripts/reference/pybullet_drop.py`): the robot starts
//! level with its trunk origin at `height`, joints at the nominal pose (0, 0.9, −1.8) rad, zero
//! velocity; PD holds the pose; logged every `log_interval` with the fixtures' columns.

use std::io::Write;

use lunar_model::Model;

use crate::error::SimError;
use crate::settings::SimSettings;
use crate::world::World;

/// Options of [`drop_protocol`].
#[derive(Clone, Debug, PartialEq)]
pub struct DropOptions {
    /// Initial trunk-origin height (m). Default 0.5.
    pub height: f64,
    /// Friction coefficient μ (overrides `settings.contact.friction`). Default 0.5.
    pub friction: f64,
    /// Simulated time (s). Default 3.
    pub duration: f64,
    /// Time step (s) (overrides `settings.dt`). Default 1e-3.
    pub dt: f64,
    /// Logging interval (s). Default 0.01.
    pub log_interval: f64,
    /// Nominal (hip, thigh, calf) pose (rad) applied to joints named `*_hip_joint`,
    /// `*_upper_joint`/`*_thigh_joint`, `*_lower_joint`/`*_calf_joint`. Default (0, 0.9, −1.8).
    pub leg_pose: [f64; 3],
    /// Initial vertical trunk velocity (m/s, + up). Default 0.
    pub vz0: f64,
}

impl Default for DropOptions {
    fn default() -> Self {
        DropOptions {
            height: 0.5,
            friction: 0.5,
            duration: 3.0,
            dt: 1e-3,
            log_interval: 0.01,
            leg_pose: [0.0, 0.9, -1.8],
            vz0: 0.0,
        }
    }
}

/// One logged row (the drop CSV columns).
#[derive(Clone, Debug, PartialEq)]
pub struct DropRow {
    /// Time (s).
    pub t: f64,
    /// Trunk-frame origin (m).
    pub x: f64,
    /// Trunk-frame origin (m).
    pub y: f64,
    /// Trunk-frame origin (m).
    pub z: f64,
    /// Trunk roll (rad, ZYX Euler as PyBullet's `getEulerFromQuaternion`).
    pub roll: f64,
    /// Trunk pitch (rad).
    pub pitch: f64,
    /// Trunk yaw (rad).
    pub yaw: f64,
    /// Lowest point of any foot sphere (m).
    pub toe_min_z: f64,
    /// Number of contact points.
    pub ncontact: usize,
    /// Total normal force (N).
    pub fn_total: f64,
    /// Joint angles in `model.joint_names` order (rad).
    pub joints: Vec<f64>,
}

/// Result of [`drop_protocol`].
#[derive(Clone, Debug, PartialEq)]
pub struct DropLog {
    /// Joint names (CSV column order).
    pub joint_names: Vec<String>,
    /// Logged rows.
    pub rows: Vec<DropRow>,
    /// First time the lowest foot point reaches z = 0 (linear interpolation between steps).
    pub touchdown: Option<f64>,
    /// Deepest penetration over the run (m).
    pub max_penetration: f64,
    /// Largest count of nontactile contact points in one step.
    pub max_nontactile: usize,
}

/// Default target for joint `name` under `leg_pose`.
pub fn leg_pose_target(name: &str, leg_pose: &[f64; 3]) -> f64 {
    if name.ends_with("_hip_joint") {
        leg_pose[0]
    } else if name.ends_with("_upper_joint") || name.ends_with("_thigh_joint") {
        leg_pose[1]
    } else if name.ends_with("_lower_joint") || name.ends_with("_calf_joint") {
        leg_pose[2]
    } else {
        0.0
    }
}

/// Roll, pitch, yaw (ZYX) of quaternion `(x, y, z, w)`.
pub fn quat_to_rpy(x: f64, y: f64, z: f64, w: f64) -> [f64; 3] {
    let roll = (2.0 * (w * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y));
    let pitch = (2.0 * (w * y - z * x)).clamp(-1.0, 1.0).asin();
    let yaw = (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
    [roll, pitch, yaw]
}

/// Lowest foot-sphere point (m) at the world's current `data` placements.
fn toe_min_z(world: &World<f64>) -> f64 {
    let data = world.data();
    world
        .feet()
        .iter()
        .map(|f| {
            let p = &world.primitives()[f.primitive];
            let x = &data.world_from_body[p.body];
            (x.rotation * p.points[0] + x.translation).z - p.radius
        })
        .fold(f64::INFINITY, f64::min)
}

/// Builds the initial drop world (state set, time 0).
pub fn drop_world(
    model: &Model<f64>,
    settings: &SimSettings,
    opts: &DropOptions,
) -> Result<(World<f64>, Vec<f64>), SimError> {
    let mut s = settings.clone();
    s.contact.friction = opts.friction;
    s.dt = opts.dt;
    let mut world = World::new(model.clone(), s)?;
    let targets: Vec<f64> = model
        .joint_names
        .iter()
        .map(|n| leg_pose_target(n, &opts.leg_pose))
        .collect();
    let mut q = world.q().clone();
    let mut v = world.v().clone();
    q[2] = opts.height;
    v[2] = opts.vz0;
    for (j, &iq) in world.actuation().idx_q.clone().iter().enumerate() {
        q[iq] = targets[j];
    }
    world.set_state(q.as_slice(), v.as_slice(), 0.0)?;
    world.update_kinematics()?;
    Ok((world, targets))
}

/// Runs the drop protocol and returns the logged rows.
pub fn drop_protocol(
    model: &Model<f64>,
    settings: &SimSettings,
    opts: &DropOptions,
) -> Result<DropLog, SimError> {
    let (mut world, targets) = drop_world(model, settings, opts)?;
    let n = (opts.duration / opts.dt).round() as usize;
    let every = ((opts.log_interval / opts.dt).round() as usize).max(1);
    let mut rows = Vec::with_capacity(n / every + 1);
    let mut joints = vec![0.0; targets.len()];
    let mut row = |world: &World<f64>, ncontact: usize, fn_total: f64, toe: f64| {
        let q = world.q();
        let rpy = quat_to_rpy(q[3], q[4], q[5], q[6]);
        world.joint_positions(&mut joints);
        DropRow {
            t: world.time(),
            x: q[0],
            y: q[1],
            z: q[2],
            roll: rpy[0],
            pitch: rpy[1],
            yaw: rpy[2],
            toe_min_z: toe,
            ncontact,
            fn_total,
            joints: joints.clone(),
        }
    };
    rows.push(row(&world, 0, 0.0, toe_min_z(&world)));
    let mut touchdown = None;
    let mut prev_toe = toe_min_z(&world);
    let mut max_penetration: f64 = 0.0;
    let mut max_nontactile = 0;
    for k in 1..=n {
        let info = world.step(&targets)?;
        max_penetration = max_penetration.max(info.max_penetration);
        max_nontactile = max_nontactile.max(info.nontactile_contacts);
        if k % every == 0 || touchdown.is_none() {
            world.update_kinematics()?;
            let toe = toe_min_z(&world);
            if touchdown.is_none() && toe <= 0.0 {
                let t1 = world.time();
                touchdown = Some(t1 - opts.dt * toe / (toe - prev_toe));
            }
            prev_toe = toe;
            if k % every == 0 {
                rows.push(row(&world, info.contacts, info.normal_force_total, toe));
            }
        }
    }
    Ok(DropLog {
        joint_names: model.joint_names.clone(),
        rows,
        touchdown,
        max_penetration,
        max_nontactile,
    })
}

/// Writes `rows` as CSV (6 decimals, header `t,x,y,z,roll,pitch,yaw,toe_min_z,ncontact,fn_total,<joints>`).
pub fn write_drop_csv(log: &DropLog, mut w: impl Write) -> std::io::Result<()> {
    write!(w, "t,x,y,z,roll,pitch,yaw,toe_min_z,ncontact,fn_total")?;
    for n in &log.joint_names {
        write!(w, ",{n}")?;
    }
    writeln!(w)?;
    for r in &log.rows {
        write!(
            w,
            "{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{},{:.6}",
            r.t, r.x, r.y, r.z, r.roll, r.pitch, r.yaw, r.toe_min_z, r.ncontact, r.fn_total
        )?;
        for q in &r.joints {
            write!(w, ",{q:.6}")?;
        }
        writeln!(w)?;
    }
    Ok(())
}
