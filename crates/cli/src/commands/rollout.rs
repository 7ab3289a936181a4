//! `lunar-leap rollout --task plane|platform --policy mptg [--jumps 20] --out DIR`: one episode
//! of a jump task with the MPTG prior alone (zero residual), written as
//!
//! - `trajectory.csv`: one row per control step (t, stage, trunk pose and velocity, foot forces,
//!   joint angles and torques, reward);
//! - `metrics.json`: the jump metrics (3M-DRL Table 2; Table 3's checkpoints on `platform`);
//! - `path_xz.png`: the trunk's x–z path (the paper's Fig. 7);
//! - `torques_<leg>.png`: hip/thigh/knee torques per leg over the first `--torque-cycles` (2)
//!   MPTG cycles with the stages as coloured bands (Fig. 8: takeoff, flight, landing,
//!   recovery = palette colours 0–3).
//!
//! The episode ends after `--jumps` jumps, on a fall, or at the time limit (`--jumps` periods
//! of the prior plus one, unless the settings file sets a longer one).

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use lunar_env::{Env, JumpEnv, JumpSettings, OBS_DIM, Stage, Task};
use lunar_mptg::{LEGS, MainPoints};

use crate::commands::common;
use crate::plot::{Band, Series, line_plot};

/// The task, as chosen on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum TaskArg {
    /// Continuous jumping on flat ground.
    Plane,
    /// Onto the 1 m box ahead, off it, and on.
    Platform,
}

/// The policy (only the prior alone for now; trained policies: `lunar-leap eval`).
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum PolicyArg {
    /// MPTG alone: residual 0, target = a_MPTG(t).
    Mptg,
}

/// `rollout` arguments.
#[derive(Debug, Args)]
pub struct RolloutArgs {
    /// Which task.
    #[arg(long, value_enum)]
    pub task: TaskArg,
    /// Which policy.
    #[arg(long, value_enum, default_value_t = PolicyArg::Mptg)]
    pub policy: PolicyArg,
    /// Stop after this many jumps.
    #[arg(long, default_value_t = 20)]
    pub jumps: usize,
    /// Output directory (created).
    #[arg(long)]
    pub out: PathBuf,
    /// Task settings (TOML, `lunar_env::JumpSettings`); default: the task's defaults.
    #[arg(long)]
    pub settings: Option<PathBuf>,
    /// Main points (TOML) replacing the settings' ones.
    #[arg(long)]
    pub main_points: Option<PathBuf>,
    /// Reset seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The torque plots show the first this many MPTG cycles (0: the whole episode).
    #[arg(long, default_value_t = 2)]
    pub torque_cycles: usize,
}

/// One logged control step.
struct Row {
    t: f64,
    stage: Stage,
    pos: [f64; 3],
    rpy: [f64; 3],
    vel: [f64; 3],
    forces: [f64; 4],
    q: [f64; 12],
    tau: [f64; 12],
    reward: f64,
}

/// Run `rollout`.
pub fn run(args: RolloutArgs) -> Result<()> {
    let task = match args.task {
        TaskArg::Plane => Task::Plane,
        TaskArg::Platform => Task::Platform,
    };
    let mut settings = match &args.settings {
        Some(p) => {
            let mut s = JumpSettings::from_toml_file(p)?;
            s.task = task;
            s
        }
        None => JumpSettings::for_task(task),
    };
    if let Some(p) = &args.main_points {
        settings.main_points = MainPoints::from_toml_file(p)?;
    }
    let period = settings.main_points.period;
    let needed = (args.jumps as f64 + 1.0) * period;
    if args.settings.is_none() || settings.time_limit < needed {
        settings.time_limit = needed;
    }
    let mut env = JumpEnv::new(settings).context("cannot build the task")?;
    let mut obs = [0.0f32; OBS_DIM];
    env.reset(args.seed, &mut obs)?;
    let action = [0.0f32; 12];
    let mut rows = Vec::new();
    let mut ret = 0.0;
    loop {
        let tr = match args.policy {
            PolicyArg::Mptg => env.step(&action, &mut obs)?,
        };
        ret += tr.reward;
        let s = env.state();
        rows.push(Row {
            t: s.t,
            stage: env.stage(),
            pos: s.pos,
            rpy: s.rpy,
            vel: s.lin_vel,
            forces: s.foot_forces,
            q: s.q,
            tau: s.tau,
            reward: tr.reward,
        });
        if tr.terminated || tr.truncated || env.tracker().jumps().len() >= args.jumps {
            break;
        }
    }
    common::create_dir(&args.out)?;
    write_csv(&args.out.join("trajectory.csv"), &rows)?;
    let metrics = env.metrics();
    let json = args.out.join("metrics.json");
    std::fs::write(&json, serde_json::to_string_pretty(&metrics)?)
        .with_context(|| format!("cannot write {}", json.display()))?;
    plots(&args.out, &rows, task, args.torque_cycles as f64 * period)?;
    println!(
        "rollout {}: {} jumps in {:.2} s{}, apex {:.3} ± {:.3} m, distance {:.3} ± {:.3} m, return {:.1} → {}",
        task.name(),
        metrics.jumps.len(),
        metrics.duration,
        if metrics.fell { " (fell)" } else { "" },
        metrics.apex.mean,
        metrics.apex.std,
        metrics.distance.mean,
        metrics.distance.std,
        ret,
        args.out.display()
    );
    if let Some(c) = metrics.checkpoints {
        println!(
            "platform: landed on {}, jumped off {}, kept jumping {} ({} ground jumps after)",
            c.landed_on_platform, c.jumped_off, c.kept_jumping, c.ground_jumps_after
        );
    }
    Ok(())
}

fn write_csv(path: &Path, rows: &[Row]) -> Result<()> {
    let mut w = std::io::BufWriter::new(
        std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?,
    );
    write!(
        w,
        "t,stage,x,y,z,roll,pitch,yaw,vx,vy,vz,f_FR,f_FL,f_RR,f_RL"
    )?;
    for kind in ["q", "tau"] {
        for leg in LEGS {
            for j in ["hip", "thigh", "knee"] {
                write!(w, ",{kind}_{leg}_{j}")?;
            }
        }
    }
    writeln!(w, ",reward")?;
    for r in rows {
        write!(w, "{:.4},{}", r.t, r.stage.name())?;
        for v in r.pos.iter().chain(&r.rpy).chain(&r.vel).chain(&r.forces) {
            write!(w, ",{v:.6}")?;
        }
        for v in r.q.iter().chain(&r.tau) {
            write!(w, ",{v:.6}")?;
        }
        writeln!(w, ",{:.6}", r.reward)?;
    }
    w.flush()
        .with_context(|| format!("cannot write {}", path.display()))
}

/// Stage bands: one per maximal run of control steps in the same stage.
fn bands(rows: &[Row]) -> Vec<Band> {
    let mut out: Vec<Band> = Vec::new();
    let mut t_prev = 0.0;
    for r in rows {
        match out.last_mut() {
            Some(b) if b.color == r.stage.index() => b.x1 = r.t,
            _ => out.push(Band {
                x0: t_prev,
                x1: r.t,
                color: r.stage.index(),
            }),
        }
        t_prev = r.t;
    }
    out
}

fn plots(out: &Path, rows: &[Row], task: Task, window: f64) -> Result<()> {
    line_plot(
        &out.join("path_xz.png"),
        &format!(
            "Trunk path, {} task, MPTG alone (cf. 3M-DRL Fig. 7)",
            task.name()
        ),
        "x (m)",
        "z (m)",
        &[Series {
            label: "trunk origin".into(),
            points: rows.iter().map(|r| (r.pos[0], r.pos[2])).collect(),
        }],
        &[],
    )?;
    let shown: &[Row] = if window > 0.0 {
        let n = rows.iter().take_while(|r| r.t <= window).count();
        &rows[..n.max(1).min(rows.len())]
    } else {
        rows
    };
    let bands = bands(shown);
    for (leg, name) in LEGS.iter().enumerate() {
        let series: Vec<Series> = ["hip", "thigh", "knee"]
            .iter()
            .enumerate()
            .map(|(k, j)| Series {
                label: (*j).into(),
                points: shown.iter().map(|r| (r.t, r.tau[3 * leg + k])).collect(),
            })
            .collect();
        line_plot(
            &out.join(format!("torques_{name}.png")),
            &format!(
                "{name} joint torques; bands: takeoff, flight, landing, recovery (cf. Fig. 8)"
            ),
            "t (s)",
            "torque (N·m)",
            &series,
            &bands,
        )?;
    }
    Ok(())
}
