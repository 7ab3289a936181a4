//! The residual learner's switches (issue "3M-DRL learns to jump"): the critic warm-up before
//! the actor moves (`actor_starts`) and its delayed updates (`actor_every`), the penalty on the residual's size (`action_penalty`),
//! and the critic-versus-Monte-Carlo check logged as `losses/q_minus_mc`.

use lunar_env::{Env, EnvError, Transition};
use lunar_rl::rng::Rng;
use lunar_rl::{Agent, Algo, PendulumTasks, RlError, TrainConfig, Trainer, q_check, run_episode};

fn small(algo: Algo) -> TrainConfig {
    TrainConfig {
        algo,
        total_steps: 2000,
        learning_starts: 300,
        hidden: vec![32, 32],
        batch_size: 64,
        buffer_size: 5000,
        eval_every: 0,
        log_every: 100,
        checkpoint_every: 0,
        ..TrainConfig::default()
    }
}

fn actor_params(tr: &Trainer) -> Vec<f32> {
    tr.agents[0].actor().params.clone()
}

fn critic_params(tr: &Trainer) -> Vec<f32> {
    tr.agents[0].critics().0.params.clone()
}

#[test]
fn the_actor_stays_put_before_actor_starts_while_the_critics_learn() {
    for algo in [Algo::V1, Algo::V2] {
        let cfg = TrainConfig {
            actor_starts: 600,
            ..small(algo)
        };
        let mut tr = Trainer::new(&cfg, &PendulumTasks::single()).unwrap();
        let (actor0, critic0) = (actor_params(&tr), critic_params(&tr));
        while tr.step < 600 {
            tr.step_once().unwrap();
        }
        assert!(tr.updates > 0, "{algo:?}: the critics took no step");
        assert_eq!(actor_params(&tr), actor0, "{algo:?}: the actor moved early");
        assert_ne!(
            critic_params(&tr),
            critic0,
            "{algo:?}: the critics did not learn"
        );
        while tr.step < 610 {
            tr.step_once().unwrap();
        }
        assert_ne!(
            actor_params(&tr),
            actor0,
            "{algo:?}: the actor never started"
        );
    }
}

#[test]
fn with_actor_every_the_actor_moves_on_one_update_in_k() {
    for algo in [Algo::V1, Algo::V2] {
        let cfg = TrainConfig {
            actor_every: 3,
            ..small(algo)
        };
        let mut tr = Trainer::new(&cfg, &PendulumTasks::single()).unwrap();
        while tr.updates == 0 {
            tr.step_once().unwrap();
        }
        // one update per step: the actor moved on update 0 (0 % 3 == 0), then on 3, 6, …
        let mut moved = Vec::new();
        let mut before = actor_params(&tr);
        for _ in 0..9 {
            let u = tr.updates;
            tr.step_once().unwrap();
            let now = actor_params(&tr);
            moved.push((u, now != before));
            before = now;
        }
        for (u, m) in moved {
            assert_eq!(m, u % 3 == 0, "{algo:?}: update {u}");
        }
    }
    let bad = TrainConfig {
        actor_every: 0,
        ..small(Algo::V1)
    };
    match bad.validate() {
        Err(RlError::Config { field, .. }) => assert_eq!(field, "actor_every"),
        other => panic!("actor_every 0: {other:?}"),
    }
}

#[test]
fn the_action_penalty_lowers_the_learning_reward_by_its_mean_square() {
    let cfg = TrainConfig {
        action_penalty: 0.5,
        ..small(Algo::V1)
    };
    let tr = Trainer::new(&cfg, &PendulumTasks::single()).unwrap();
    // Pendulum has one action: 2 − 0.5 · 0.6² = 1.82.
    assert!((tr.learning_reward(2.0, &[0.6]) - 1.82).abs() < 1e-6);
    let none = Trainer::new(&small(Algo::V1), &PendulumTasks::single()).unwrap();
    assert_eq!(none.learning_reward(2.0, &[0.6]), 2.0);
    for bad in [-0.1, f64::NAN, f64::INFINITY] {
        let cfg = TrainConfig {
            action_penalty: bad,
            ..small(Algo::V1)
        };
        match cfg.validate() {
            Err(RlError::Config { field, .. }) => assert_eq!(field, "action_penalty"),
            other => panic!("action_penalty {bad}: {other:?}"),
        }
    }
}

/// Reward 1 every step, a fall (termination) after `len` steps; observation = steps left.
struct Countdown {
    len: u64,
    t: u64,
}

impl Env for Countdown {
    fn name(&self) -> &'static str {
        "countdown"
    }
    fn obs_dim(&self) -> usize {
        1
    }
    fn act_dim(&self) -> usize {
        1
    }
    fn reset(&mut self, _seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        self.t = 0;
        obs[0] = self.len as f32;
        Ok(())
    }
    fn step(&mut self, _action: &[f32], obs: &mut [f32]) -> Result<Transition, EnvError> {
        self.t += 1;
        obs[0] = (self.len - self.t) as f32;
        Ok(Transition {
            reward: 1.0,
            terminated: self.t == self.len,
            truncated: false,
        })
    }
}

#[test]
fn q_check_compares_the_critic_with_the_discounted_return_of_the_same_states() {
    let cfg = TrainConfig {
        gamma: 0.9,
        hidden: vec![8],
        batch_size: 4,
        ..TrainConfig::default()
    };
    let mut env = Countdown { len: 10, t: 0 };
    let mut agent = Agent::new(&cfg, 1, 1, &mut Rng::new(7)).unwrap();
    let c = q_check(&mut agent, &mut env, 0, &cfg).unwrap().unwrap();
    // G_t = (1 − γ^(10 − t)) / (1 − γ), every state counts after a termination.
    let mc: f64 = (0..10)
        .map(|t| (1.0 - 0.9f64.powi(10 - t)) / 0.1)
        .sum::<f64>()
        / 10.0;
    assert_eq!(c.states, 10);
    assert!((c.mc_mean - mc).abs() < 1e-12, "{} vs {mc}", c.mc_mean);
    let obs: Vec<f32> = (0..10).map(|t| (10 - t) as f32).collect();
    let mut act = vec![0.0f32; 10];
    let mut rng = Rng::new(0);
    for (i, o) in obs.iter().enumerate() {
        agent.act(&[*o], &mut rng, true, &mut act[i..i + 1]);
    }
    let q: f64 = agent
        .q_min(&obs, &act, 10)
        .iter()
        .map(|&x| x as f64)
        .sum::<f64>()
        / 10.0;
    assert!((c.q_mean - q).abs() < 1e-6);
    assert!((c.q_minus_mc - (q - mc)).abs() < 1e-6);
}

#[test]
fn run_episode_stops_at_termination_and_counts_every_step() {
    let mut env = Countdown { len: 7, t: 0 };
    let mut seen = 0;
    let end = run_episode(&mut env, 0, 100, &mut |_, a| a[0] = 0.0, &mut |_, v| {
        seen += v.is_some() as u32;
        false
    })
    .unwrap();
    assert_eq!((end.steps, end.terminated, seen), (7, true, 7));
    assert_eq!(end.ret, 7.0);
    let capped = run_episode(&mut env, 0, 3, &mut |_, a| a[0] = 0.0, &mut |_, _| false).unwrap();
    assert_eq!((capped.steps, capped.terminated), (3, false));
}

#[test]
fn training_logs_q_minus_mc_at_each_evaluation() {
    let dir = std::env::temp_dir().join(format!("lunar-rl-qmc-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let cfg = TrainConfig {
        eval_every: 500,
        eval_episodes: 1,
        gamma: 0.9,
        total_steps: 1000,
        ..small(Algo::V1)
    };
    lunar_rl::train(&cfg, &PendulumTasks::single(), &dir, false, &mut |_| {}).unwrap();
    let log = std::fs::read_to_string(dir.join(lunar_rl::train::LOG_FILE)).unwrap();
    let rows = log
        .lines()
        .filter(|l| l.contains(",losses/q_minus_mc,"))
        .count();
    assert_eq!(rows, 2, "{log}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Mean min-Q of the agent over the first `n` stored transitions.
fn mean_q(tr: &Trainer, n: usize) -> f64 {
    let b = &tr.buffers[0];
    let (o, a) = (b.obs_dim(), b.act_dim());
    let mut batch = lunar_rl::Batch::new(o, a, n);
    b.sample(&mut Rng::new(7), &mut batch);
    let q = tr.agents[0].q_min(&batch.obs, &batch.act, n);
    q.iter().map(|&x| x as f64).sum::<f64>() / n as f64
}

#[test]
fn critic_init_return_starts_the_critics_at_the_mean_discounted_return() {
    for algo in [Algo::V1, Algo::V2] {
        let mut runs = Vec::new();
        for init in [false, true] {
            let cfg = TrainConfig {
                critic_init_return: init,
                reward_scale: 2.0,
                ..small(algo)
            };
            let mut tr = Trainer::new(&cfg, &PendulumTasks::single()).unwrap();
            while tr.updates == 0 {
                tr.step_once().unwrap();
            }
            let mean_r = tr.buffers[0].mean_reward(None).unwrap();
            runs.push((mean_q(&tr, 256), 2.0 * mean_r / (1.0 - cfg.gamma)));
        }
        let ((q_plain, g), (q_init, g_init)) = (runs[0], runs[1]);
        // Pendulum's rewards are negative: the discounted return is far from 0
        assert!(
            g < -50.0 && (g - g_init).abs() < 1e-9 * g.abs(),
            "{g} {g_init}"
        );
        // one gradient step after the offset, the critic sits at the return; without it, near 0
        assert!(
            (q_init - g).abs() < 0.05 * g.abs(),
            "{algo:?}: {q_init} vs {g}"
        );
        assert!(q_plain.abs() < 0.05 * g.abs(), "{algo:?}: {q_plain} vs {g}");
    }
}
