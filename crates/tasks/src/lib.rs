//! The environments of a training configuration, one code path for `train`, `eval`, `render`,
//! `bench` and the Python bindings: a config's `[env]` table and main-point files become each
//! jump task's `JumpSettings` ([`jump_settings`]), and its task name the run's
//! [`EnvFactory`] ([`factory`]: Pendulum, plane, platform, or both).

use std::path::Path;

use anyhow::{Context, Result, bail};
use lunar_env::{Env, EnvError, JumpEnv, JumpSettings, Task};
use lunar_mptg::MainPoints;
use lunar_rl::{EnvFactory, PendulumTasks, TrainConfig};

/// The default configuration (`assets/train/default.toml`, compiled in).
pub const DEFAULT_CONFIG: &str = include_str!("../../../assets/train/default.toml");

/// Task names accepted by `--task` and the config's `task`.
pub const TASKS: [&str; 4] = ["pendulum", "plane", "platform", "both"];

/// The copy of the config's `main_points` file that a run directory keeps: the run holds the
/// prior it trained on even if the file it names changes later, and `eval`, `render` and
/// `--resume` read it from any working directory.
pub const MAIN_POINTS_COPY: &str = "main_points.toml";
/// The same for `platform_main_points`.
pub const PLATFORM_MAIN_POINTS_COPY: &str = "platform_main_points.toml";

/// The main-points file a run's config names for jump task `task`, with the config key that
/// names it and the name of its copy in a run directory: `platform_main_points` on the
/// platform if set, else `main_points`; none: the task's default points.
fn main_points_file(cfg: &TrainConfig, task: Task) -> Option<(&'static str, &str, &'static str)> {
    match (&cfg.platform_main_points, task) {
        (Some(p), Task::Platform) => Some((
            "platform_main_points",
            p.as_str(),
            PLATFORM_MAIN_POINTS_COPY,
        )),
        _ => cfg
            .main_points
            .as_deref()
            .map(|p| ("main_points", p, MAIN_POINTS_COPY)),
    }
}

/// The settings of jump task `task` in a run: the config's `[env]` table merged onto the
/// task's defaults (`JumpSettings::for_task`: the platform has its own main points), then the
/// main points the config names for the task, if any (`main_points`, or
/// `platform_main_points` on the platform): from the run directory's copy when `run` is given
/// and holds one, else from the file the config names. A run whose config names no plane
/// points trained on the default of its day: [`plane_default_of_run`]. Errors name the config
/// value.
pub fn jump_settings(cfg: &TrainConfig, task: Task, run: Option<&Path>) -> Result<JumpSettings> {
    let mut settings = match &cfg.env {
        Some(table) => JumpSettings::from_toml_table_for(table, task, "the config's [env] table")
            .context("invalid config value `env`")?,
        None => JumpSettings::for_task(task),
    };
    if let Some((key, p, copy)) = main_points_file(cfg, task) {
        let kept = run.map(|r| r.join(copy)).filter(|c| c.exists());
        settings.main_points = match kept {
            Some(c) => MainPoints::from_toml_file(&c).with_context(|| {
                format!(
                    "invalid copy of config value `{key}` in the run: {}",
                    c.display()
                )
            })?,
            None => MainPoints::from_toml_file(p)
                .with_context(|| format!("invalid config value `{key}`: {p}"))?,
        };
    } else if let (Task::Plane, Some(r)) = (task, run) {
        settings.main_points = plane_default_of_run(r)?;
    }
    settings
        .validate()
        .context("invalid config value `env` (with `main_points`)")?;
    Ok(settings)
}

/// The plane points of a run whose config names none: the copy [`keep_main_points`] wrote of
/// the default ([`MainPoints::default_a1`], the splayed prior) if the run holds one, else
/// [`MainPoints::paper_a1`], the default when the run was made (runs from before the splayed
/// default, e.g. `results/ablations/`, kept no copy of it).
fn plane_default_of_run(run: &Path) -> Result<MainPoints> {
    let copy = run.join(MAIN_POINTS_COPY);
    if !copy.exists() {
        return Ok(MainPoints::paper_a1());
    }
    MainPoints::from_toml_file(&copy).with_context(|| {
        format!(
            "invalid copy of the default main points: {}",
            copy.display()
        )
    })
}

/// Copies the main-point files a fresh run's config names into its directory
/// ([`MAIN_POINTS_COPY`], [`PLATFORM_MAIN_POINTS_COPY`]); a run of the plane whose config
/// names none keeps the default's points as [`MAIN_POINTS_COPY`], so that it still
/// evaluates on them once the default changes.
pub fn keep_main_points(cfg: &TrainConfig, out: &Path) -> Result<()> {
    if cfg.main_points.is_none() && matches!(cfg.task.as_str(), "plane" | "both") {
        std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
        let copy = out.join(MAIN_POINTS_COPY);
        std::fs::write(&copy, MainPoints::default_a1().to_toml_string())
            .with_context(|| format!("cannot write {}", copy.display()))?;
    }
    let files = [
        (&cfg.main_points, MAIN_POINTS_COPY),
        (&cfg.platform_main_points, PLATFORM_MAIN_POINTS_COPY),
    ];
    for (file, copy) in files {
        if let Some(p) = file {
            std::fs::create_dir_all(out)
                .with_context(|| format!("cannot create {}", out.display()))?;
            std::fs::copy(p, out.join(copy))
                .with_context(|| format!("cannot copy {p} into {}", out.display()))?;
        }
    }
    Ok(())
}

/// The environments of a run's task, with its `[env]` settings and main points for the jump
/// tasks (both checked here, before training starts).
pub fn factory(cfg: &TrainConfig, run: Option<&Path>) -> Result<Box<dyn EnvFactory>> {
    let task = cfg.task.as_str();
    if task == "pendulum" {
        let set = [
            ("env", cfg.env.is_some()),
            ("main_points", cfg.main_points.is_some()),
            ("platform_main_points", cfg.platform_main_points.is_some()),
            ("eval_time_limit", cfg.eval_time_limit.is_some()),
        ];
        if let Some((key, _)) = set.iter().find(|(_, is_set)| *is_set) {
            bail!("invalid config value `{key}`: the task `pendulum` is not a jump task");
        }
    }
    // `platform_main_points` on a plane-only run is left unread, like the platform's share of
    // `[env]`: one recipe serves the tasks trained together and each trained alone (the
    // ablation study's "separate" variants)
    let tasks: Vec<Task> = match task {
        "pendulum" => return Ok(Box::new(PendulumTasks::single())),
        "plane" => vec![Task::Plane],
        "platform" => vec![Task::Platform],
        "both" => vec![Task::Plane, Task::Platform],
        other => bail!(
            "invalid config value `task`: unknown task `{other}` (expected one of {})",
            TASKS.join(", ")
        ),
    };
    let settings = tasks
        .iter()
        .map(|&t| jump_settings(cfg, t, run))
        .collect::<Result<Vec<_>>>()?;
    Ok(Box::new(JumpTasks {
        settings,
        eval_time_limit: cfg.eval_time_limit,
    }))
}

/// A run's jump tasks: one settings per task (plane first in `both`), and training's
/// evaluation episodes' time limit if the config sets one.
struct JumpTasks {
    settings: Vec<JumpSettings>,
    eval_time_limit: Option<f64>,
}

impl JumpTasks {
    fn settings(&self, task: usize) -> Result<&JumpSettings, EnvError> {
        self.settings
            .get(task)
            .ok_or_else(|| EnvError::Task(format!("the run has no task {task}")))
    }
}

impl EnvFactory for JumpTasks {
    fn num_tasks(&self) -> usize {
        self.settings.len()
    }

    fn make(&self, task: usize) -> Result<Box<dyn Env>, EnvError> {
        Ok(Box::new(JumpEnv::new(self.settings(task)?.clone())?))
    }

    fn make_eval(&self, task: usize) -> Result<Box<dyn Env>, EnvError> {
        let mut s = self.settings(task)?.clone();
        if let Some(t) = self.eval_time_limit {
            s.time_limit = t;
        }
        Ok(Box::new(JumpEnv::new(s)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn asset(name: &str) -> String {
        format!("{}/../../assets/mptg/{name}", env!("CARGO_MANIFEST_DIR"))
    }

    fn points(path: &str) -> MainPoints {
        MainPoints::from_toml_file(path).unwrap()
    }

    fn jump_cfg(main: Option<&str>, platform: Option<&str>) -> TrainConfig {
        TrainConfig {
            task: "both".into(),
            main_points: main.map(asset),
            platform_main_points: platform.map(asset),
            ..TrainConfig::default()
        }
    }

    /// `main_points` used to be the only key, so `task = both` ran the platform on the plane's
    /// prior: `platform_main_points` gives the platform its own.
    #[test]
    fn platform_main_points_apply_to_the_platform_alone() {
        let cfg = jump_cfg(Some("splay.toml"), Some("platform.toml"));
        let plane = jump_settings(&cfg, Task::Plane, None).unwrap();
        let platform = jump_settings(&cfg, Task::Platform, None).unwrap();
        assert_eq!(plane.main_points, points(&asset("splay.toml")));
        assert_eq!(platform.main_points, points(&asset("platform.toml")));
        assert_ne!(plane.main_points, platform.main_points);
    }

    #[test]
    fn main_points_alone_still_apply_to_both_tasks_and_none_keeps_the_defaults() {
        let cfg = jump_cfg(Some("splay.toml"), None);
        for task in [Task::Plane, Task::Platform] {
            let s = jump_settings(&cfg, task, None).unwrap();
            assert_eq!(s.main_points, points(&asset("splay.toml")), "{task:?}");
        }
        let cfg = jump_cfg(None, None);
        for task in [Task::Plane, Task::Platform] {
            let s = jump_settings(&cfg, task, None).unwrap();
            assert_eq!(s.main_points, JumpSettings::for_task(task).main_points);
        }
        let cfg = jump_cfg(None, Some("platform.toml"));
        let plane = jump_settings(&cfg, Task::Plane, None).unwrap();
        assert_eq!(plane.main_points, MainPoints::default_a1());
    }

    /// The splayed prior became the default: a committed run that names no plane points (and
    /// kept no copy, e.g. `results/ablations/`) trained on the paper's, and still evaluates on
    /// it; a fresh run keeps a copy of the default it trained on.
    #[test]
    fn a_run_without_plane_points_keeps_the_default_of_its_day() {
        let old = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../results/ablations/runs/3m-drl/both/seed0");
        let old_cfg =
            TrainConfig::from_toml_str(&std::fs::read_to_string(old.join("config.toml")).unwrap())
                .unwrap();
        assert!(old_cfg.main_points.is_none() && !old.join(MAIN_POINTS_COPY).exists());
        let plane = jump_settings(&old_cfg, Task::Plane, Some(&old)).unwrap();
        assert_eq!(plane.main_points, MainPoints::paper_a1());
        let platform = jump_settings(&old_cfg, Task::Platform, Some(&old)).unwrap();
        assert_eq!(platform.main_points, MainPoints::platform_a1());

        let dir = std::env::temp_dir().join(format!("lunar-tasks-default-{}", std::process::id()));
        let cfg = jump_cfg(None, None);
        keep_main_points(&cfg, &dir).unwrap();
        let plane = jump_settings(&cfg, Task::Plane, Some(&dir)).unwrap();
        assert_eq!(plane.main_points, MainPoints::default_a1());
        let platform = jump_settings(&cfg, Task::Platform, Some(&dir)).unwrap();
        assert_eq!(platform.main_points, MainPoints::platform_a1());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// Episode length in control steps of an environment acting with zero residuals.
    fn steps(env: &mut dyn Env) -> u64 {
        let zero = |_: &[f32], a: &mut [f32]| a.fill(0.0);
        lunar_rl::run_episode(env, 0, 100_000, &mut { zero }, &mut |_, _| false)
            .unwrap()
            .steps
    }

    /// `keep_best` selected on 20-s evaluation episodes for 92-s final ones: training's
    /// evaluation environments take `eval_time_limit`, the training ones keep the task's.
    #[test]
    fn eval_time_limit_lengthens_only_the_evaluation_episodes() {
        let cfg = TrainConfig {
            task: "plane".into(),
            eval_time_limit: Some(1.0),
            env: Some(toml::from_str("time_limit = 2.0").unwrap()),
            ..TrainConfig::default()
        };
        let f = factory(&cfg, None).unwrap();
        assert_eq!(steps(f.make(0).unwrap().as_mut()), 100); // 2 s at 50 Hz
        assert_eq!(steps(f.make_eval(0).unwrap().as_mut()), 50);
        let cfg = TrainConfig {
            eval_time_limit: None,
            ..cfg
        };
        let f = factory(&cfg, None).unwrap();
        assert_eq!(steps(f.make_eval(0).unwrap().as_mut()), 100);
        let cfg = TrainConfig {
            task: "pendulum".into(),
            eval_time_limit: Some(1.0),
            ..TrainConfig::default()
        };
        let e = format!("{:#}", factory(&cfg, None).err().unwrap());
        assert!(e.contains("eval_time_limit"), "{e}");
        let bad = TrainConfig {
            eval_time_limit: Some(-1.0),
            ..TrainConfig::default()
        };
        assert!(format!("{}", bad.validate().unwrap_err()).contains("eval_time_limit"));
    }

    #[test]
    fn bad_platform_main_points_are_named() {
        let cfg = jump_cfg(None, Some("no-such-file.toml"));
        let e = format!(
            "{:#}",
            jump_settings(&cfg, Task::Platform, None).unwrap_err()
        );
        assert!(
            e.contains("platform_main_points") && e.contains("no-such-file.toml"),
            "{e}"
        );
        // the plane does not read it
        assert!(jump_settings(&cfg, Task::Plane, None).is_ok());
        // a plane-only run of a two-task recipe does not read it
        let cfg = TrainConfig {
            task: "plane".into(),
            ..jump_cfg(None, Some("no-such-file.toml"))
        };
        assert!(factory(&cfg, None).is_ok());
        let cfg = TrainConfig {
            task: "pendulum".into(),
            ..jump_cfg(None, Some("platform.toml"))
        };
        let e = format!("{:#}", factory(&cfg, None).err().unwrap());
        assert!(e.contains("platform_main_points"), "{e}");
    }
}

#[cfg(test)]
mod shipped_configs {
    use super::*;
    use std::path::PathBuf;

    /// Every training config under assets/train parses, validates and builds its tasks (main
    /// points resolved from the repository root, as the configs say to run them).
    #[test]
    fn every_shipped_training_config_builds_its_tasks() {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
        let mut n = 0;
        for entry in std::fs::read_dir(root.join("assets/train")).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_none_or(|e| e != "toml") {
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            let mut cfg = TrainConfig::from_toml_str(&text)
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            cfg.validate()
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let at_root = |p: &mut Option<String>| {
                if let Some(f) = p {
                    *f = root.join(&*f).display().to_string();
                }
            };
            at_root(&mut cfg.main_points);
            at_root(&mut cfg.platform_main_points);
            if let Err(e) = factory(&cfg, None) {
                panic!("{}: {e:#}", path.display());
            }
            n += 1;
        }
        assert!(n >= 10, "{n} configs");
    }
}
