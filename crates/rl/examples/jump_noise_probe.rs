//! How robust is the MPTG gait to residual noise? Plane task, one episode per noise level:
//! actions uniform in [−s, s] (residual s·action_bound rad), or constant s; prints jumps and
//! whether it fell. A diagnostic for residual learning (no learning involved).
use lunar_env::{Env, JumpEnv, JumpSettings, Task};
use lunar_rl::rng::Rng;

fn main() {
    let mut env = JumpEnv::new(JumpSettings::for_task(Task::Plane)).expect("env");
    let mut obs = vec![0.0f32; env.obs_dim()];
    let mut rng = Rng::new(0);
    for constant in [false, true] {
        for s in [0.0f32, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0] {
            env.reset(0, &mut obs).expect("reset");
            let mut action = vec![0.0f32; env.act_dim()];
            let (mut ret, mut steps) = (0.0, 0);
            loop {
                for a in &mut action {
                    *a = if constant { s } else { rng.uniform_f32(-s, s) };
                }
                let t = env.step(&action, &mut obs).expect("step");
                ret += t.reward;
                steps += 1;
                if t.terminated || t.truncated {
                    break;
                }
            }
            println!(
                "{} s={s:<5} steps {steps:4} jumps {:2} fell {} return {ret:8.1}",
                if constant { "constant" } else { "uniform " },
                env.tracker().jumps().len(),
                env.fell()
            );
        }
    }
}
