//! `lunar-leap sim ...`: the reference drop protocol and standing under PD, with CSV, PNG and
//! a JSON summary (optionally compared with a peer's CSV).

use std::io::BufWriter;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Subcommand;
use lunar_model::Model;
use lunar_sim::{DropLog, DropOptions, SimSettings, drop_protocol, drop_world, quat_to_rpy};
use serde_json::json;

use crate::commands::common;
use crate::plot::{Series, line_plot};

/// `sim` subcommands.
#[derive(Debug, Subcommand)]
pub enum SimCommand {
    /// Drop the robot (trunk level, joints at the nominal pose, PD kp 100, kd 1/2/2) and log
    /// the trunk: the protocol and CSV columns of ../shared/reference/drop/.
    Drop {
        /// Initial trunk-origin height (m).
        #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
        height: f64,
        /// Coulomb friction coefficient μ.
        #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
        friction: f64,
        /// Simulated time (s).
        #[arg(long, default_value_t = 3.0, allow_negative_numbers = true)]
        duration: f64,
        /// Physics time step (s).
        #[arg(long, default_value_t = 1e-3, allow_negative_numbers = true)]
        dt: f64,
        /// Trajectory CSV to write (the PNG goes next to it, same name, `.png`).
        #[arg(long, default_value = "runs/drop/traj.csv")]
        out: PathBuf,
        /// A reference CSV with `t` and `z` columns (e.g. a PyBullet or MuJoCo drop) to plot
        /// against ours and to report the height error; repeat for several.
        #[arg(long)]
        compare: Vec<PathBuf>,
        /// Simulator settings TOML (gravity, integrator, contact, PD, terrain); defaults otherwise.
        #[arg(long)]
        settings: Option<PathBuf>,
        /// Robot URDF; default our bundled A1.
        #[arg(long)]
        urdf: Option<PathBuf>,
    },
    /// Stand under PD at the nominal pose and report the drift after settling.
    Stand {
        /// Simulated time (s).
        #[arg(long, default_value_t = 60.0, allow_negative_numbers = true)]
        duration: f64,
        /// Settling time excluded from the drift (s).
        #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
        settle: f64,
        /// Physics time step (s).
        #[arg(long, default_value_t = 1e-3, allow_negative_numbers = true)]
        dt: f64,
        /// Output directory (stand.csv, stand.png).
        #[arg(long, default_value = "runs/stand")]
        out: PathBuf,
        /// Simulator settings TOML; defaults otherwise.
        #[arg(long)]
        settings: Option<PathBuf>,
        /// Robot URDF; default our bundled A1.
        #[arg(long)]
        urdf: Option<PathBuf>,
    },
}

/// Logging interval of both commands (s), as in the reference CSVs.
const LOG_INTERVAL: f64 = 0.01;
/// Nominal standing height of the A1 trunk origin with the feet just touching (m): at the pose
/// (0, 0.9, −1.8) rad the foot is under the thigh joint, 0.2686 m below the trunk origin.
const STAND_HEIGHT: f64 = 0.2686;

/// Run one `sim` subcommand.
pub fn run(cmd: SimCommand) -> Result<()> {
    match cmd {
        SimCommand::Drop {
            height,
            friction,
            duration,
            dt,
            out,
            compare,
            settings,
            urdf,
        } => {
            positive("--height", height)?;
            positive("--duration", duration)?;
            let settings = load_settings(settings.as_deref(), dt)?;
            let model = common::robot(urdf.as_deref())?;
            // read the reference first: a bad file must fail before anything is written
            let references = compare
                .iter()
                .map(|p| read_tz(p))
                .collect::<Result<Vec<_>>>()?;
            let opts = DropOptions {
                height,
                friction,
                duration,
                dt,
                log_interval: LOG_INTERVAL,
                ..DropOptions::default()
            };
            let log = drop_protocol(&model, &settings, &opts).context("drop simulation")?;
            write_csv(&out, &log)?;
            let ours: Vec<(f64, f64)> = log.rows.iter().map(|r| (r.t, r.z)).collect();
            let mut series = vec![Series {
                label: "Lunar Leap".into(),
                points: ours.clone(),
            }];
            let mut cmp = Vec::new();
            for (path, reference) in compare.iter().zip(references) {
                let (rms, max, n) = height_error(&ours, &reference);
                cmp.push(json!({
                    "file": path.display().to_string(),
                    "samples": n,
                    "z_rms_mm": 1e3 * rms,
                    "z_max_mm": 1e3 * max,
                }));
                series.push(Series {
                    label: path
                        .file_stem()
                        .map(|s| s.to_string_lossy().into_owned())
                        .unwrap_or_else(|| "reference".into()),
                    points: reference,
                });
            }
            let png = out.with_extension("png");
            line_plot(
                &png,
                &format!(
                    "A1 drop from {height} m, μ {friction}, g {:.3} m/s²",
                    settings.gravity_magnitude()
                ),
                "t (s)",
                "trunk height z (m)",
                &series,
                &[],
            )?;
            let g = settings.gravity_magnitude();
            let toe0 = log.rows[0].toe_min_z;
            let last = log.rows.last().context("empty log")?;
            let summary = json!({
                "csv": out.display().to_string(),
                "png": png.display().to_string(),
                "touchdown_s": log.touchdown,
                "analytic_touchdown_s": if g > 0.0 { Some((2.0 * toe0 / g).sqrt()) } else { None },
                "max_penetration_mm": 1e3 * log.max_penetration,
                "max_nontactile_contacts": log.max_nontactile,
                "z_final": last.z,
                "normal_force_final": last.fn_total,
                "weight": model.total_mass() * g,
                "compare": cmp,
            });
            println!("{}", serde_json::to_string_pretty(&summary)?);
            Ok(())
        }
        SimCommand::Stand {
            duration,
            settle,
            dt,
            out,
            settings,
            urdf,
        } => {
            positive("--duration", duration)?;
            if !(settle.is_finite() && settle >= 0.0 && settle < duration) {
                bail!("--settle {settle}: must be >= 0 and below --duration {duration}");
            }
            let settings = load_settings(settings.as_deref(), dt)?;
            let model = common::robot(urdf.as_deref())?;
            stand(&model, &settings, duration, settle, dt, &out)
        }
    }
}

fn positive(flag: &str, x: f64) -> Result<()> {
    if !(x.is_finite() && x > 0.0) {
        bail!("{flag} {x}: must be a positive number");
    }
    Ok(())
}

/// Settings from TOML (or defaults) with `dt` applied, validated.
fn load_settings(path: Option<&Path>, dt: f64) -> Result<SimSettings> {
    let mut s = match path {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("cannot read settings {}", p.display()))?;
            SimSettings::from_toml(&text).with_context(|| format!("settings {}", p.display()))?
        }
        None => SimSettings::default(),
    };
    s.dt = dt;
    s.validate().context("--dt")?;
    Ok(s)
}

fn write_csv(out: &Path, log: &DropLog) -> Result<()> {
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        common::create_dir(dir)?;
    }
    let f =
        std::fs::File::create(out).with_context(|| format!("cannot write {}", out.display()))?;
    lunar_sim::write_drop_csv(log, BufWriter::new(f))
        .with_context(|| format!("cannot write {}", out.display()))
}

/// `(t, z)` columns of a CSV with a header naming `t` and `z`.
fn read_tz(path: &Path) -> Result<Vec<(f64, f64)>> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read --compare {}", path.display()))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines
        .next()
        .with_context(|| format!("--compare {}: empty file", path.display()))?
        .split(',')
        .map(str::trim)
        .collect();
    let col = |name: &str| {
        header.iter().position(|h| *h == name).with_context(|| {
            format!(
                "--compare {}: no column `{name}` in the header",
                path.display()
            )
        })
    };
    let (it, iz) = (col("t")?, col("z")?);
    let mut rows = Vec::new();
    for (k, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let cells: Vec<&str> = line.split(',').collect();
        let num = |i: usize| -> Result<f64> {
            let cell = cells.get(i).map(|c| c.trim()).unwrap_or("");
            cell.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .with_context(|| {
                    format!(
                        "--compare {}: line {}: `{cell}` is not a finite number",
                        path.display(),
                        k + 2
                    )
                })
        };
        rows.push((num(it)?, num(iz)?));
    }
    if rows.len() < 2 {
        bail!("--compare {}: needs at least two data rows", path.display());
    }
    if rows.windows(2).any(|w| w[1].0 <= w[0].0) {
        bail!(
            "--compare {}: times in column `t` must increase",
            path.display()
        );
    }
    Ok(rows)
}

/// RMS and max |z − z_ref| over our samples inside the reference's time span (reference
/// linearly interpolated), and the number of samples compared.
fn height_error(ours: &[(f64, f64)], reference: &[(f64, f64)]) -> (f64, f64, usize) {
    let (t0, t1) = (reference[0].0, reference[reference.len() - 1].0);
    let (mut se, mut max, mut n) = (0.0, 0.0f64, 0usize);
    let mut j = 0;
    for &(t, z) in ours
        .iter()
        .filter(|(t, _)| *t >= t0 - 1e-12 && *t <= t1 + 1e-12)
    {
        while j + 2 < reference.len() && reference[j + 1].0 < t {
            j += 1;
        }
        let (a, b) = (reference[j], reference[j + 1]);
        let s = ((t - a.0) / (b.0 - a.0)).clamp(0.0, 1.0);
        let d = z - (a.1 + s * (b.1 - a.1));
        se += d * d;
        max = max.max(d.abs());
        n += 1;
    }
    ((se / n.max(1) as f64).sqrt(), max, n)
}

/// Stands for `duration`, logs every 10 ms, reports drift after `settle`.
fn stand(
    model: &Model<f64>,
    settings: &SimSettings,
    duration: f64,
    settle: f64,
    dt: f64,
    out: &Path,
) -> Result<()> {
    let opts = DropOptions {
        height: STAND_HEIGHT,
        friction: settings.contact.friction,
        dt,
        ..DropOptions::default()
    };
    let (mut world, targets) = drop_world(model, settings, &opts).context("standing world")?;
    let n = (duration / dt).round() as usize;
    let n_settle = (settle / dt).round() as usize;
    let every = ((LOG_INTERVAL / dt).round() as usize).max(1);
    let mut csv = String::from("t,x,y,z,roll,pitch,yaw,feet_in_contact,fn_total\n");
    let mut z_series = Vec::with_capacity(n / every + 1);
    let mut p0 = [0.0; 3];
    let (mut drift, mut fn_sum, mut fn_n, mut max_pen) = (0.0f64, 0.0, 0usize, 0.0f64);
    let mut min_feet = usize::MAX;
    for k in 1..=n {
        let info = world.step(&targets).context("standing simulation")?;
        let q = world.q();
        if k == n_settle.max(1) {
            p0 = [q[0], q[1], q[2]];
        }
        if k > n_settle {
            let d =
                ((q[0] - p0[0]).powi(2) + (q[1] - p0[1]).powi(2) + (q[2] - p0[2]).powi(2)).sqrt();
            drift = drift.max(d);
            fn_sum += info.normal_force_total;
            fn_n += 1;
            max_pen = max_pen.max(info.max_penetration);
            min_feet = min_feet.min(info.feet_in_contact);
        }
        if k % every == 0 {
            let rpy = quat_to_rpy(q[3], q[4], q[5], q[6]);
            csv.push_str(&format!(
                "{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{},{:.6}\n",
                world.time(),
                q[0],
                q[1],
                q[2],
                rpy[0],
                rpy[1],
                rpy[2],
                info.feet_in_contact,
                info.normal_force_total
            ));
            z_series.push((world.time(), q[2]));
        }
    }
    common::create_dir(out)?;
    let csv_path = out.join("stand.csv");
    std::fs::write(&csv_path, csv)
        .with_context(|| format!("cannot write {}", csv_path.display()))?;
    let png = out.join("stand.png");
    line_plot(
        &png,
        &format!(
            "A1 standing under PD, g {:.3} m/s²",
            settings.gravity_magnitude()
        ),
        "t (s)",
        "trunk height z (m)",
        &[Series {
            label: "Lunar Leap".into(),
            points: z_series,
        }],
        &[],
    )?;
    let summary = json!({
        "csv": csv_path.display().to_string(),
        "png": png.display().to_string(),
        "settled_z": p0[2],
        "drift_after_settle_mm": 1e3 * drift,
        "mean_normal_force": fn_sum / fn_n.max(1) as f64,
        "weight": model.total_mass() * settings.gravity_magnitude(),
        "min_feet_in_contact": if fn_n > 0 { min_feet } else { 0 },
        "max_penetration_mm": 1e3 * max_pen,
    });
    println!("{}", serde_json::to_string_pretty(&summary)?);
    Ok(())
}
