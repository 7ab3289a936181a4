//! `lunar-leap mptg show <main-points.toml> --out DIR`: the MPTG of a main-point file
//! (3M-DRL Algorithm 1) sampled at Δt = T/n — foot path and joint angles as CSV and PNG.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Subcommand;
use lunar_mptg::{LegGeometry, MainPoints, Mptg};

use crate::commands::common;
use crate::plot::{Series, line_plot};

/// `mptg` subcommands.
#[derive(Debug, Subcommand)]
pub enum MptgCommand {
    /// Sample the trajectory of a main-point file: `mptg.csv` (t, x, z, thigh, knee; the hips
    /// hold `hip_splay`, printed), `foot_path.png` (x–z in the thigh-joint frame) and
    /// `joint_angles.png`.
    Show {
        /// Main points (TOML, the format of assets/mptg/default.toml).
        points: PathBuf,
        /// Output directory (created).
        #[arg(long)]
        out: PathBuf,
        /// Samples per period n (Δt = T/n).
        #[arg(long, default_value_t = 1000)]
        samples: usize,
    },
}

/// Run one `mptg` subcommand.
pub fn run(cmd: MptgCommand) -> Result<()> {
    match cmd {
        MptgCommand::Show {
            points,
            out,
            samples,
        } => show(&points, &out, samples),
    }
}

fn show(path: &Path, out: &Path, n: usize) -> Result<()> {
    if n < 2 {
        bail!("--samples {n}: need at least 2 samples per period");
    }
    let points = MainPoints::from_toml_file(path)?;
    let mptg = Mptg::new(points, LegGeometry::a1())
        .with_context(|| format!("main points {} rejected", path.display()))?;
    common::create_dir(out)?;
    let samples = mptg.sample(n);
    let csv = out.join("mptg.csv");
    let mut w = std::io::BufWriter::new(
        std::fs::File::create(&csv).with_context(|| format!("cannot create {}", csv.display()))?,
    );
    writeln!(w, "t,x,z,thigh,knee")?;
    for s in &samples {
        writeln!(
            w,
            "{:.6},{:.6},{:.6},{:.6},{:.6}",
            s.t, s.x, s.z, s.thigh, s.knee
        )?;
    }
    w.flush()
        .with_context(|| format!("cannot write {}", csv.display()))?;
    let mut path_pts: Vec<(f64, f64)> = samples.iter().map(|s| (s.x, s.z)).collect();
    path_pts.push(path_pts[0]);
    let main: Vec<(f64, f64)> = mptg.points().points.iter().map(|p| (p.x, p.z)).collect();
    line_plot(
        &out.join("foot_path.png"),
        &format!("MPTG foot path (T = {} s)", mptg.period()),
        "x forward (m, thigh-joint frame)",
        "z up (m)",
        &[
            Series {
                label: "spline".into(),
                points: path_pts,
            },
            Series {
                label: "main points (in order)".into(),
                points: main,
            },
        ],
        &[],
    )?;
    line_plot(
        &out.join("joint_angles.png"),
        &format!(
            "MPTG joint targets (all legs, hips ±{} rad)",
            mptg.points().hip_splay
        ),
        "t (s)",
        "angle (rad)",
        &[
            Series {
                label: "thigh".into(),
                points: samples.iter().map(|s| (s.t, s.thigh)).collect(),
            },
            Series {
                label: "knee".into(),
                points: samples.iter().map(|s| (s.t, s.knee)).collect(),
            },
        ],
        &[],
    )?;
    let (zmin, zmax) = samples
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| {
            (a.min(s.z), b.max(s.z))
        });
    println!(
        "mptg: T = {} s, {} samples (Δt = {:.4} s), foot z in [{zmin:.4}, {zmax:.4}] m, hips \
         {} rad outward (right −, left +) → {}",
        mptg.period(),
        n,
        mptg.period() / n as f64,
        mptg.points().hip_splay,
        out.display()
    );
    Ok(())
}
