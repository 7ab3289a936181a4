//! The robot state the jump tasks observe, reward and log (plain data, f64).

use serde::{Deserialize, Serialize};

/// Number of actuated joints of the A1.
pub const N_JOINTS: usize = 12;
/// Number of feet.
pub const N_FEET: usize = 4;

/// A snapshot of the robot after a physics step.
///
/// Frames: `pos`, `quat`, `rpy`, `lin_vel` are world-frame quantities of the trunk-frame
/// origin; `ang_vel` is the trunk angular velocity in the **trunk** frame (what an IMU gyro
/// reads). Joints in `Model::joint_names` order: FR, FL, RR, RL × (hip, thigh, knee); feet in
/// the same leg order.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobotState {
    /// Time since the episode start (s).
    pub t: f64,
    /// Trunk-origin position (m).
    pub pos: [f64; 3],
    /// Trunk orientation, unit quaternion `(x, y, z, w)` (world_from_trunk).
    pub quat: [f64; 4],
    /// Roll, pitch, yaw (rad, ZYX Euler; pitch > 0 is nose down).
    pub rpy: [f64; 3],
    /// Trunk-origin linear velocity, world frame (m/s).
    pub lin_vel: [f64; 3],
    /// Trunk angular velocity, trunk frame (rad/s).
    pub ang_vel: [f64; 3],
    /// Joint angles (rad).
    pub q: [f64; N_JOINTS],
    /// Joint velocities (rad/s).
    pub qd: [f64; N_JOINTS],
    /// PD joint torques applied over the last physics step (N·m, after clipping).
    pub tau: [f64; N_JOINTS],
    /// Normal force per foot (N).
    pub foot_forces: [f64; N_FEET],
    /// Foot contact flags (force above the stage machine's threshold).
    pub foot_contact: [bool; N_FEET],
    /// Foot-sphere centres, world frame (m).
    pub foot_pos: [[f64; 3]; N_FEET],
    /// Terrain height under the trunk origin (m).
    pub ground_height: f64,
    /// Non-foot contact points in the last physics step (without those inside a foot sphere
    /// under `JumpSettings::fall_ignores_feet_interior`).
    pub nontactile_contacts: usize,
}

impl Default for RobotState {
    fn default() -> Self {
        Self {
            t: 0.0,
            pos: [0.0; 3],
            quat: [0.0, 0.0, 0.0, 1.0],
            rpy: [0.0; 3],
            lin_vel: [0.0; 3],
            ang_vel: [0.0; 3],
            q: [0.0; N_JOINTS],
            qd: [0.0; N_JOINTS],
            tau: [0.0; N_JOINTS],
            foot_forces: [0.0; N_FEET],
            foot_contact: [false; N_FEET],
            foot_pos: [[0.0; 3]; N_FEET],
            ground_height: 0.0,
            nontactile_contacts: 0,
        }
    }
}

impl RobotState {
    /// Sum of the foot normal forces (N).
    pub fn total_foot_force(&self) -> f64 {
        self.foot_forces.iter().sum()
    }

    /// Centroid of the four foot centres (m).
    pub fn feet_centroid(&self) -> [f64; 3] {
        let mut c = [0.0; 3];
        for p in &self.foot_pos {
            for k in 0..3 {
                c[k] += p[k] / N_FEET as f64;
            }
        }
        c
    }
}
