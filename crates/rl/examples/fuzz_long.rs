//! The long fuzz run (issue 12): `n` seeded mutants each (default 10⁶) of the jump-task
//! settings TOML and of the training configuration TOML (harness: the env crate's
//! `tests/common/toml_fuzz.rs`; the tests run 10⁴), then `steps` (default 10⁶) jump-task
//! control steps with uniform random actions in [−1, 1]¹² (20 physics steps each), resetting
//! at every episode end: counts steps, episodes, errors and non-finite observations/rewards.
//! Run: `nice cargo run --release -p lunar-rl --example fuzz_long -- [n] [steps]`
//! (output committed as `results/fuzz/settings_and_steps.txt`).

#[path = "../../env/tests/common/toml_fuzz.rs"]
mod toml_fuzz;

use std::time::Instant;

use lunar_env::{Env, EnvError, JumpEnv, JumpSettings, Task};
use lunar_rl::{RlError, TrainConfig};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn arg(k: usize, default: usize) -> usize {
    std::env::args()
        .nth(k)
        .map_or(Ok(default), |a| a.parse())
        .unwrap_or_else(|e| {
            eprintln!("usage: fuzz_long [toml cases] [env steps]: {e}");
            std::process::exit(2)
        })
}

fn report(name: &str, t: &toml_fuzz::Tally, secs: f64) {
    println!(
        "{name}: cases {}, accepted {}, parse errors {}, validation errors {}, panics {}, failures {} ({secs:.1} s)",
        t.cases,
        t.accepted,
        t.parse_errors,
        t.validation_errors,
        t.panics,
        t.failures.len()
    );
    for (k, c) in &t.kinds {
        println!("  {k}: {c}");
    }
    for (case, why) in t.failures.iter().take(10) {
        println!("  failure, case {case}: {why}");
    }
}

fn settings_fuzz(n: usize) {
    let start = Instant::now();
    let docs = vec![
        JumpSettings::default().to_toml_string(),
        JumpSettings::for_task(Task::Platform).to_toml_string(),
    ];
    let t = toml_fuzz::run(
        12,
        n,
        &docs,
        |s| JumpSettings::from_toml_str(s, "fuzz"),
        JumpSettings::to_toml_string,
        |e| matches!(e, EnvError::Parse { .. }),
    );
    report(
        "jump-task settings (JumpSettings::from_toml_str)",
        &t,
        start.elapsed().as_secs_f64(),
    );
    let start = Instant::now();
    let shipped = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/train/default.toml"
    );
    let docs = vec![
        std::fs::read_to_string(shipped).expect("assets/train/default.toml"),
        TrainConfig::default().to_toml(),
    ];
    let t = toml_fuzz::run(
        12,
        n,
        &docs,
        TrainConfig::from_toml_str,
        TrainConfig::to_toml,
        |e| matches!(e, RlError::ConfigParse(_)),
    );
    report(
        "training config (TrainConfig::from_toml_str)",
        &t,
        start.elapsed().as_secs_f64(),
    );
}

fn random_steps(steps: usize) -> Result<(), EnvError> {
    let start = Instant::now();
    let settings = JumpSettings::default();
    let substeps = (settings.control_dt / settings.sim.dt).round() as usize;
    let mut env = JumpEnv::new(settings)?;
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let mut obs = vec![0.0f32; env.obs_dim()];
    let mut action = vec![0.0f32; env.act_dim()];
    let (mut episodes, mut errors, mut non_finite) = (1usize, 0usize, 0usize);
    env.reset(0, &mut obs)?;
    for _ in 0..steps {
        for a in action.iter_mut() {
            *a = rng.random_range(-1.0..=1.0);
        }
        match env.step(&action, &mut obs) {
            Ok(t) => {
                if !t.reward.is_finite() || obs.iter().any(|x| !x.is_finite()) {
                    non_finite += 1;
                }
                if t.terminated || t.truncated {
                    env.reset(episodes as u64, &mut obs)?;
                    episodes += 1;
                }
            }
            Err(e) => {
                if errors < 10 {
                    println!("  step error: {e}");
                }
                errors += 1;
                env.reset(episodes as u64, &mut obs)?;
                episodes += 1;
            }
        }
    }
    println!(
        "random-action jump steps (plane task, A1): {steps} control steps = {} physics steps, {episodes} episodes, step errors {errors}, non-finite observation or reward {non_finite} ({:.1} s)",
        steps * substeps,
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

fn main() {
    let n = arg(1, 1_000_000);
    let steps = arg(2, 1_000_000);
    println!("fuzz_long: master seed 12, {n} TOML cases per loader, {steps} random-action steps");
    settings_fuzz(n);
    if let Err(e) = random_steps(steps) {
        println!("random-action steps stopped: {e}");
    }
}
