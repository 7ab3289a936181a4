//! [`Scenario`]: one perturbed copy of the jump task for the expected objective, and
//! [`scenarios`], the seeded set of them (common random numbers: drawn once, so every
//! evaluation of `J` sees the same physics and the same noise sequences).
//!
//! The fields mirror `lunar_env`'s robustness trials (`Perturbation`: friction, Kp scale,
//! contact stiffness scale, per-control-step residual noise) and reset noise
//! (`ResetSettings`: joint offsets while settling, spawn roll/pitch, a trunk velocity kick).
//! `lunar-opt` sits beside `lunar-env` in the pipeline and may not depend on it, so the
//! scenario set is defined here, in the optimiser's own settings ([`RobustSettings`]); its
//! `apply` follows `Perturbation::apply` field by field. The reset's random start phase
//! (`phase_window`) is not mirrored: every scenario starts at τ = 0.

use lunar_mptg::N_JOINTS;
use lunar_sim::SimSettings;
use rand::{Rng, RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::settings::RobustSettings;

/// One scenario: physics changes, reset draws and the seed of its residual sequence.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Contact friction coefficient instead of the task's (`None`: unchanged).
    pub friction: Option<f64>,
    /// Factor on every PD gain `kp` (`kd` unchanged).
    pub kp_scale: f64,
    /// Factor on the contact stiffness and damping.
    pub stiffness_scale: f64,
    /// Residual amplitude (rad): uniform ± this per joint, held over each control period.
    pub residual_noise: f64,
    /// Seed of the residual sequence (the same sequence in every rollout).
    pub residual_seed: u64,
    /// Offsets (rad) of the posture held while settling (N_JOINTS, model joint order).
    pub joint_offsets: [f64; N_JOINTS],
    /// Trunk roll and pitch at spawn (rad).
    pub roll_pitch: [f64; 2],
    /// Trunk velocity added after settling: linear (world frame, m/s), angular (trunk
    /// frame, rad/s).
    pub kick: [f64; 6],
}

impl Scenario {
    /// The unperturbed task.
    pub fn nominal() -> Self {
        Self {
            friction: None,
            kp_scale: 1.0,
            stiffness_scale: 1.0,
            residual_noise: 0.0,
            residual_seed: 0,
            joint_offsets: [0.0; N_JOINTS],
            roll_pitch: [0.0; 2],
            kick: [0.0; 6],
        }
    }

    /// `sim` with this scenario's physics (as `lunar_env::Perturbation::apply`).
    pub fn apply(&self, sim: &SimSettings) -> SimSettings {
        let mut s = sim.clone();
        if let Some(mu) = self.friction {
            s.contact.friction = mu;
        }
        s.actuation.kp *= self.kp_scale;
        for g in s.actuation.gains.iter_mut() {
            g.kp *= self.kp_scale;
        }
        s.contact.stiffness *= self.stiffness_scale;
        s.contact.damping *= self.stiffness_scale;
        s
    }

    /// The residual sequence: one uniform `±residual_noise` draw per joint per control
    /// period, from `residual_seed` (call [`ResidualNoise::next`] at each period's start).
    pub fn residual(&self) -> ResidualNoise {
        ResidualNoise {
            amplitude: self.residual_noise,
            rng: ChaCha8Rng::seed_from_u64(self.residual_seed),
        }
    }
}

/// A scenario's residual sequence (deterministic from its seed).
#[derive(Clone, Debug)]
pub struct ResidualNoise {
    amplitude: f64,
    rng: ChaCha8Rng,
}

impl ResidualNoise {
    /// The next control period's residual into `out` (N_JOINTS, rad; zeros without noise).
    pub fn next(&mut self, out: &mut [f64; N_JOINTS]) {
        let a = self.amplitude;
        for u in out.iter_mut() {
            *u = if a > 0.0 {
                self.rng.random_range(-a..=a)
            } else {
                0.0
            };
        }
    }
}

fn uniform(rng: &mut ChaCha8Rng, r: [f64; 2]) -> f64 {
    if r[1] > r[0] {
        rng.random_range(r[0]..=r[1])
    } else {
        r[0]
    }
}

fn symmetric(rng: &mut ChaCha8Rng, bound: f64) -> f64 {
    if bound > 0.0 {
        rng.random_range(-bound..=bound)
    } else {
        0.0
    }
}

/// The scenario set of `robust` (validated by the caller): `robust.scenarios` scenarios, the
/// first the nominal task if `include_nominal`; scenario `i` draws from seed `seed + i`
/// (friction, Kp, stiffness (log-uniform), joint offsets, roll, pitch, kick, residual seed).
/// With `robust.enabled` false: the nominal scenario alone.
pub fn scenarios(robust: &RobustSettings) -> Vec<Scenario> {
    if !robust.enabled {
        return vec![Scenario::nominal()];
    }
    (0..robust.scenarios)
        .map(|i| {
            if i == 0 && robust.include_nominal {
                return Scenario::nominal();
            }
            let mut rng = ChaCha8Rng::seed_from_u64(robust.seed.wrapping_add(i as u64));
            let friction = Some(uniform(&mut rng, robust.friction));
            let kp_scale = uniform(&mut rng, robust.kp_scale);
            let [lo, hi] = robust.stiffness_scale;
            let stiffness_scale = uniform(&mut rng, [lo.ln(), hi.ln()]).exp();
            let mut joint_offsets = [0.0; N_JOINTS];
            for o in joint_offsets.iter_mut() {
                *o = symmetric(&mut rng, robust.joint_noise);
            }
            let roll_pitch = [
                symmetric(&mut rng, robust.attitude_noise),
                symmetric(&mut rng, robust.attitude_noise),
            ];
            let mut kick = [0.0; 6];
            for (k, c) in kick.iter_mut().enumerate() {
                *c = symmetric(
                    &mut rng,
                    if k < 3 {
                        robust.linear_velocity_noise
                    } else {
                        robust.angular_velocity_noise
                    },
                );
            }
            Scenario {
                friction,
                kp_scale,
                stiffness_scale,
                residual_noise: robust.residual_noise,
                residual_seed: rng.next_u64(),
                joint_offsets,
                roll_pitch,
                kick,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Common random numbers: the same settings give the same scenarios and residual
    /// sequences; another seed gives others; every draw lies in its range.
    #[test]
    fn scenarios_are_reproducible_and_in_range() {
        let r = RobustSettings {
            enabled: true,
            ..RobustSettings::default()
        };
        let (a, b) = (scenarios(&r), scenarios(&r));
        assert_eq!(a, b);
        assert_eq!(a.len(), r.scenarios);
        assert_eq!(a[0], Scenario::nominal());
        let (mut ua, mut ub) = ([0.0; N_JOINTS], [0.0; N_JOINTS]);
        let (mut na, mut nb) = (a[1].residual(), b[1].residual());
        for _ in 0..5 {
            na.next(&mut ua);
            nb.next(&mut ub);
            assert_eq!(ua, ub);
            assert!(ua.iter().all(|u| u.abs() <= r.residual_noise));
        }
        assert!(ua.iter().any(|&u| u != 0.0));
        for s in &a[1..] {
            let mu = s.friction.unwrap();
            assert!((r.friction[0]..=r.friction[1]).contains(&mu));
            assert!((r.kp_scale[0]..=r.kp_scale[1]).contains(&s.kp_scale));
            assert!(
                (r.stiffness_scale[0] * (1.0 - 1e-12)..=r.stiffness_scale[1] * (1.0 + 1e-12))
                    .contains(&s.stiffness_scale)
            );
        }
        let other = scenarios(&RobustSettings { seed: 7, ..r });
        assert_ne!(other[1], a[1]);
    }
}
