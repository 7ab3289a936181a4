//! Cost of one exact gradient of `J` (dual numbers) as a multiple of one primal rollout.
//!
//! `cargo run --release -p lunar-opt --example gradient_cost -- [main_points.toml] [seconds] [reps]`
//! (defaults: `assets/mptg/default.toml`, one full cycle, 3 repetitions). Prints the ratio for
//! 6 (times) and 18 (times, x, z) parameters and several chunk sizes (directions per dual
//! rollout) and for the adjoint gradient; central finite differences cost `2n + 1` rollouts
//! (13× and 37×).
use std::time::Instant;

use lunar_model::{BaseKind, Model};
use lunar_mptg::{LegGeometry, MainPoints};
use lunar_opt::{Evaluation, Objective, ObjectiveSettings, OptError, ParamSet};
use lunar_sim::SimSettings;

/// A boxed gradient evaluation.
type GradFn<'a> = Box<dyn Fn() -> Result<Evaluation, OptError> + 'a>;

fn time<T>(reps: usize, mut f: impl FnMut() -> Result<T, OptError>) -> Result<f64, OptError> {
    f()?; // warm-up
    let t0 = Instant::now();
    for _ in 0..reps {
        std::hint::black_box(f()?);
    }
    Ok(t0.elapsed().as_secs_f64() / reps as f64)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let points = match args.get(1) {
        Some(p) => MainPoints::from_toml_file(p)?,
        None => MainPoints::from_toml_file(format!("{root}/assets/mptg/default.toml"))?,
    };
    let duration: Option<f64> = args.get(2).map(|s| s.parse()).transpose()?;
    let reps: usize = args
        .get(3)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(3)
        .max(1);
    let model =
        Model::from_urdf_file(format!("{root}/assets/a1/a1.urdf"), BaseKind::Floating)?.model;
    for set in [ParamSet::Times, ParamSet::TimesAndPositions] {
        let mut s = ObjectiveSettings {
            params: set,
            ..Default::default()
        };
        s.rollout.duration = duration;
        let obj = Objective::new(
            model.clone(),
            SimSettings::default(),
            s,
            points.clone(),
            LegGeometry::a1(),
        )?;
        let th = obj.theta0();
        let n = th.len();
        let primal = time(reps, || obj.value(&th))?;
        println!(
            "{} (n = {n}), {} steps: primal rollout {:.4} s; central FD = {}×",
            set.name(),
            obj.n_steps(),
            primal,
            2 * n + 1
        );
        let chunks: Vec<(usize, GradFn)> = vec![
            (3, Box::new(|| obj.gradient_chunked::<3>(&th))),
            (6, Box::new(|| obj.gradient_chunked::<6>(&th))),
            (9, Box::new(|| obj.gradient_chunked::<9>(&th))),
            (18, Box::new(|| obj.gradient_chunked::<18>(&th))),
        ];
        for (c, f) in chunks {
            if c > n {
                continue;
            }
            let g = time(reps, &f)?;
            println!(
                "  DualSVec64<{c:>2}> × {} rollouts: gradient {:.4} s = {:.1}× primal",
                n.div_ceil(c),
                g,
                g / primal
            );
        }
        let g = time(reps, || obj.gradient(&th))?;
        println!(
            "  Objective::gradient (dual, chunks of 6): {:.4} s = {:.1}× primal",
            g,
            g / primal
        );
        let g = time(reps, || obj.gradient_adjoint(&th))?;
        println!(
            "  Objective::gradient_adjoint: {:.4} s = {:.1}× primal",
            g,
            g / primal
        );
    }
    Ok(())
}
