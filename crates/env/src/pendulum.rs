//! Gymnasium's `Pendulum-v1`, the learner's known-answer task.
//!
//! Dynamics, reward and limits follow Gymnasium 1.x exactly (`gymnasium/envs/classic_control/
//! pendulum.py` wrapped in a 200-step `TimeLimit`):
//!
//! * g = 10, m = 1, l = 1, dt = 0.05, max speed 8 rad/s, max torque 2 N·m;
//! * u = 2·clip(action, −1, 1) (our actions live in [−1, 1]; Gymnasium's in [−2, 2]);
//! * reward = −(norm(θ)² + 0.1·θ̇² + 0.001·u²) from the state *before* the step,
//!   norm(θ) wrapping θ into [−π, π);
//! * θ̇' = clip(θ̇ + (3g/(2l)·sin θ + 3/(m l²)·u)·dt, −8, 8), then θ' = θ + θ̇'·dt;
//! * start θ ∈ U[−π, π], θ̇ ∈ U[−1, 1] from a ChaCha8 generator seeded by `reset`'s seed
//!   (the same distribution as Gymnasium's; the numbers differ from NumPy's generator);
//! * observation [cos θ, sin θ, θ̇] (f32); the episode is *truncated* after 200 steps, never
//!   terminated.
//!
//! The state is kept in f64; `gravity` can be changed (e.g. lunar 1.62 m/s²) to make task
//! variants for the multitask machinery.

use crate::env::{Env, InfoEntry, Transition, check_action};
use crate::error::EnvError;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Gymnasium Pendulum-v1.
#[derive(Debug, Clone)]
pub struct Pendulum {
    /// Gravity (m/s²); 10 in Pendulum-v1.
    pub gravity: f64,
    /// Pendulum mass (kg).
    pub mass: f64,
    /// Pendulum length (m).
    pub length: f64,
    /// Control period (s).
    pub dt: f64,
    /// Angular speed limit (rad/s).
    pub max_speed: f64,
    /// Torque limit (N·m); action 1 maps to this torque.
    pub max_torque: f64,
    /// Steps after which an episode is truncated.
    pub max_episode_steps: u32,
    theta: f64,
    theta_dot: f64,
    steps: u32,
    started: bool,
    info: [InfoEntry; 2],
}

impl Default for Pendulum {
    fn default() -> Self {
        Self::new()
    }
}

/// Wrap an angle into [−π, π) as Gymnasium's `angle_normalize`: ((x + π) mod 2π) − π.
pub fn angle_normalize(x: f64) -> f64 {
    use std::f64::consts::PI;
    (x + PI).rem_euclid(2.0 * PI) - PI
}

impl Pendulum {
    /// Pendulum-v1 with Gymnasium's constants.
    pub fn new() -> Self {
        Self {
            gravity: 10.0,
            mass: 1.0,
            length: 1.0,
            dt: 0.05,
            max_speed: 8.0,
            max_torque: 2.0,
            max_episode_steps: 200,
            theta: 0.0,
            theta_dot: 0.0,
            steps: 0,
            started: false,
            info: [("theta", 0.0), ("torque", 0.0)],
        }
    }

    /// Pendulum-v1 with another gravity (a task variant).
    pub fn with_gravity(gravity: f64) -> Self {
        Self {
            gravity,
            ..Self::new()
        }
    }

    /// Current (θ, θ̇).
    pub fn state(&self) -> (f64, f64) {
        (self.theta, self.theta_dot)
    }

    /// Set (θ, θ̇) and restart the step counter (tests, demonstrations).
    pub fn set_state(&mut self, theta: f64, theta_dot: f64) {
        self.theta = theta;
        self.theta_dot = theta_dot;
        self.steps = 0;
        self.started = true;
    }

    fn write_obs(&self, obs: &mut [f32]) {
        obs[0] = self.theta.cos() as f32;
        obs[1] = self.theta.sin() as f32;
        obs[2] = self.theta_dot as f32;
    }

    fn check_obs(obs: &[f32]) -> Result<(), EnvError> {
        if obs.len() != 3 {
            return Err(EnvError::ObsSize {
                expected: 3,
                got: obs.len(),
            });
        }
        Ok(())
    }
}

impl Env for Pendulum {
    fn name(&self) -> &'static str {
        "pendulum"
    }

    fn obs_dim(&self) -> usize {
        3
    }

    fn act_dim(&self) -> usize {
        1
    }

    fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        Self::check_obs(obs)?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        use std::f64::consts::PI;
        self.theta = rng.random_range(-PI..=PI);
        self.theta_dot = rng.random_range(-1.0..=1.0);
        self.steps = 0;
        self.started = true;
        self.info = [("theta", self.theta), ("torque", 0.0)];
        self.write_obs(obs);
        Ok(())
    }

    fn step(&mut self, action: &[f32], obs: &mut [f32]) -> Result<Transition, EnvError> {
        check_action(action, 1)?;
        Self::check_obs(obs)?;
        if !self.started {
            return Err(EnvError::Task("step before reset".into()));
        }
        let (g, m, l, dt) = (self.gravity, self.mass, self.length, self.dt);
        let u = (action[0] as f64).clamp(-1.0, 1.0) * self.max_torque;
        let th = self.theta;
        let thdot = self.theta_dot;
        let cost = angle_normalize(th).powi(2) + 0.1 * thdot * thdot + 0.001 * u * u;
        let new_thdot = (thdot + (3.0 * g / (2.0 * l) * th.sin() + 3.0 / (m * l * l) * u) * dt)
            .clamp(-self.max_speed, self.max_speed);
        self.theta = th + new_thdot * dt;
        self.theta_dot = new_thdot;
        self.steps += 1;
        self.info = [("theta", self.theta), ("torque", u)];
        self.write_obs(obs);
        Ok(Transition {
            reward: -cost,
            terminated: false,
            truncated: self.steps >= self.max_episode_steps,
        })
    }

    fn info(&self) -> &[InfoEntry] {
        &self.info
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_step() {
        let mut p = Pendulum::new();
        p.set_state(1.0, 0.5);
        let mut obs = [0.0f32; 3];
        // action 0.25 -> u = 0.5 N·m
        let t = p.step(&[0.25], &mut obs).unwrap();
        // cost = 1 + 0.1*0.25 + 0.001*0.25 = 1.02525
        assert!((t.reward + 1.02525).abs() < 1e-12, "{}", t.reward);
        // thdot' = 0.5 + (15*sin(1) + 3*0.5)*0.05
        let thdot = 0.5 + (15.0 * 1.0f64.sin() + 1.5) * 0.05;
        let th = 1.0 + thdot * 0.05;
        let (a, b) = p.state();
        assert!((b - thdot).abs() < 1e-14 && (a - th).abs() < 1e-14);
        assert_eq!(obs, [th.cos() as f32, th.sin() as f32, thdot as f32]);
        assert!(!t.terminated && !t.truncated);
    }

    #[test]
    fn clips_action_speed_and_normalises_angle() {
        let mut p = Pendulum::new();
        p.set_state(2.0 * std::f64::consts::PI + 0.1, 7.9);
        let mut obs = [0.0f32; 3];
        let t = p.step(&[5.0], &mut obs).unwrap(); // clipped to u = 2
        let cost = 0.1f64.powi(2) + 0.1 * 7.9 * 7.9 + 0.001 * 4.0;
        assert!((t.reward + cost).abs() < 1e-9);
        assert_eq!(p.state().1, 8.0);
        assert!((angle_normalize(-4.0) - (2.0 * std::f64::consts::PI - 4.0)).abs() < 1e-12);
    }

    #[test]
    fn seeded_reset_and_truncation() {
        let mut a = Pendulum::new();
        let mut b = Pendulum::new();
        let (mut oa, mut ob) = ([0.0f32; 3], [0.0f32; 3]);
        a.reset(7, &mut oa).unwrap();
        b.reset(7, &mut ob).unwrap();
        assert_eq!(oa, ob);
        let (th, thd) = a.state();
        assert!(th.abs() <= std::f64::consts::PI && thd.abs() <= 1.0);
        b.reset(8, &mut ob).unwrap();
        assert_ne!(oa, ob);
        for i in 0..200 {
            let t = a.step(&[0.0], &mut oa).unwrap();
            assert_eq!(t.truncated, i == 199);
        }
        assert!(a.step(&[f32::NAN], &mut oa).is_err());
        assert!(a.step(&[0.0, 0.0], &mut oa).is_err());
        assert!(a.reset(0, &mut [0.0; 2]).is_err());
    }
}
