//! Cost of one exact gradient of `J` as a multiple of one primal rollout, for the three
//! gradient modes (adjoint, forward-mode dual numbers, central finite differences).
//!
//! `cargo run --release -p lunar-opt --example gradient_cost -- [main_points.toml] [seconds] [reps]`
//! (defaults: `assets/mptg/paper.toml`, the default K = 5 cycles, 2 repetitions; `seconds`
//! overrides the horizon). Prints a table per parameter set (6 = times; 18 = times, x, z; 72 =
//! each leg its own times, x and z, `ParamSet::PerLeg`), the dual chunk sizes for reference
//! (6 and 18 parameters), and one JSON line with every figure.
use std::time::Instant;

use lunar_model::{BaseKind, Model};
use lunar_mptg::{LegGeometry, MainPoints};
use lunar_opt::{Evaluation, Objective, ObjectiveSettings, OptError, ParamSet};
use lunar_sim::SimSettings;

/// A boxed gradient evaluation.
type GradFn<'a> = Box<dyn Fn() -> Result<Evaluation, OptError> + 'a>;

fn time<T>(reps: usize, mut f: impl FnMut() -> Result<T, OptError>) -> Result<f64, OptError> {
    f()?; // warm-up
    let mut best = f64::INFINITY;
    for _ in 0..reps {
        let t0 = Instant::now();
        std::hint::black_box(f()?);
        best = best.min(t0.elapsed().as_secs_f64());
    }
    Ok(best)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let points = match args.get(1) {
        Some(p) => MainPoints::from_toml_file(p)?,
        None => MainPoints::from_toml_file(format!("{root}/assets/mptg/paper.toml"))?,
    };
    let duration: Option<f64> = args.get(2).map(|s| s.parse()).transpose()?;
    let reps: usize = args
        .get(3)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(2)
        .max(1);
    let model =
        Model::from_urdf_file(format!("{root}/assets/a1/a1.urdf"), BaseKind::Floating)?.model;
    let mut json = Vec::new();
    for set in [
        ParamSet::Times,
        ParamSet::TimesAndPositions,
        ParamSet::PerLeg,
    ] {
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
        let adjoint = time(reps, || obj.gradient_adjoint(&th))?;
        let dual = time(reps, || obj.gradient(&th))?;
        let fd = time(1, || obj.gradient_fd(&th, 1e-7))?;
        println!(
            "{} (n = {n}), {} steps: primal rollout {primal:.4} s",
            set.name(),
            obj.n_steps()
        );
        println!("  mode     | time (s) | × primal");
        for (mode, t) in [("adjoint", adjoint), ("dual", dual), ("fd", fd)] {
            println!("  {mode:<8} | {t:8.4} | {:8.1}", t / primal);
        }
        let chunks: Vec<(usize, GradFn)> = vec![
            (3, Box::new(|| obj.gradient_chunked::<3>(&th))),
            (9, Box::new(|| obj.gradient_chunked::<9>(&th))),
        ];
        for (c, f) in chunks {
            if c > n || set == ParamSet::PerLeg {
                continue;
            }
            let g = time(1, &f)?;
            println!(
                "  (dual, DualSVec64<{c}> × {}: {:.1}× primal)",
                n.div_ceil(c),
                g / primal
            );
        }
        json.push(format!(
            "{{\"params\":{n},\"steps\":{},\"primal_s\":{primal:.6},\"adjoint_x\":{:.3},\"dual_x\":{:.3},\"fd_x\":{:.3}}}",
            obj.n_steps(),
            adjoint / primal,
            dual / primal,
            fd / primal
        ));
    }
    println!("[{}]", json.join(","));
    Ok(())
}
