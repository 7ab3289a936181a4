//! The headline spec of `lunar-leap reproduce` (`results/3m-drl/headline.toml`): which
//! committed runs and policy files make the paper's Tables 2 and 3. Two forms:
//!
//! - per seed, a plane run with its selected and last policy files and a platform run with its
//!   policy (`[plane]`, `[platform]`, `[[seeds]]`, and `[train]` for `reproduce --train`);
//! - `runs = [...]`: one run per seed trained on both tasks, evaluated with its kept best
//!   policy (the SAC headline of `results/history/3m-drl-sac/`).
//!
//! Paths are relative to the spec file's directory. [`Headline::read`] parses the file and
//! checks every path it names; an error names the file and the key.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use serde::Deserialize;

/// The spec file's name inside a headline directory (`--headline DIR`).
pub const HEADLINE_FILE: &str = "headline.toml";

/// A parsed and checked headline spec; every path is resolved against the spec's directory.
#[derive(Debug, Clone)]
pub enum Headline {
    /// Per seed, a plane run and a platform run.
    Split(Box<Split>),
    /// One run per seed on both tasks (the legacy form, `reproduce --runs`).
    Runs(Vec<PathBuf>),
}

/// The per-seed form of the headline.
#[derive(Debug, Clone)]
pub struct Split {
    /// The spec file.
    pub file: PathBuf,
    /// The plane table's settings.
    pub plane: PlaneSpec,
    /// The platform table's boxes.
    pub platform: PlatformSpec,
    /// The seeds, in table order.
    pub seeds: Vec<SeedSpec>,
    /// How `reproduce --train` makes these runs (none: `--train` is refused).
    pub train: Option<TrainSpec>,
}

/// `[plane]`: the plane evaluations' settings.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaneSpec {
    /// `eval --settings` of every plane evaluation (e.g. the recipe's reset noise, kick 0).
    pub settings: PathBuf,
    /// Main points of the best sustained open loop, run by MPTG alone on the same episodes.
    pub open_loop: PathBuf,
    /// More open loops run the same way, each a row of Table 2 with its own comparison (e.g.
    /// the best of another kind of gait); default none.
    #[serde(default)]
    pub more_open_loops: Vec<OpenLoopSpec>,
    /// Table 2 again under a perturbation (e.g. a pitch kick at every lift-off), for every
    /// policy and open loop: what the learned part adds where an open loop is fragile; default
    /// none.
    #[serde(default)]
    pub stress: Option<StressSpec>,
    /// The selection rule of `plane_selected`, in words, and where it was declared.
    pub selection: String,
}

/// `[[plane.more_open_loops]]`: one more open loop of Table 2.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OpenLoopSpec {
    /// Its row's name ("MPTG alone, NAME").
    pub name: String,
    /// Its main points.
    pub main_points: PathBuf,
    /// Task settings merged onto the plane runs' (e.g. its PD gains and takeoff offset), under
    /// the test's (`settings` or the stress's, which win where both set a key); none:
    /// the runs' own.
    #[serde(default)]
    pub settings: Option<PathBuf>,
}

/// `[plane.stress]`: the perturbation of Table 2's second block.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StressSpec {
    /// What it is, for the block's title (e.g. `a ±0.05 rad/s pitch kick at every lift-off`).
    pub name: String,
    /// `eval --settings` of its evaluations (in place of `plane.settings`).
    pub settings: PathBuf,
}

/// `[platform]`: the boxes the platform policies are tested on.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlatformSpec {
    /// One row block per box.
    pub boxes: Vec<BoxSpec>,
}

/// One platform box: a name for the table and the `eval --settings` that sets it.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    /// The table's name of the box (e.g. `1 m (the paper's)`).
    pub name: String,
    /// Whether the paper reports this box (its Table 3 claim row).
    pub paper: bool,
    /// `eval --settings` of this box.
    pub settings: PathBuf,
}

/// `[[seeds]]`: one seed's committed runs and policy files.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeedSpec {
    /// The table's name of the seed (`seed0`, …).
    pub name: String,
    /// The plane run directory (its config, log and prior copies).
    pub plane_run: PathBuf,
    /// The plane policy kept by the selection rule.
    pub plane_selected: PathBuf,
    /// The plane run's last policy.
    pub plane_last: PathBuf,
    /// The platform run directory.
    pub platform_run: PathBuf,
    /// The platform policy.
    pub platform_policy: PathBuf,
}

/// `[train]`: the recipes `reproduce --train` runs per seed.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainSpec {
    /// The plane chain, in order.
    pub plane: Vec<StageSpec>,
    /// The platform recipe (one run from scratch).
    pub platform: PathBuf,
    /// First validation seed of the snapshot selection (disjoint from the test seeds).
    pub validation_seed: u64,
    /// Validation episodes per snapshot.
    pub validation_episodes: u64,
}

/// One stage of the plane chain.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StageSpec {
    /// The stage's training config.
    pub config: PathBuf,
    /// How it starts: `scratch`, `resume` (a copy of the previous stage's run, continued) or
    /// `init_from` (a new run from the previous stage's learner).
    pub from: StageStart,
}

/// How a stage of the plane chain starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StageStart {
    /// A fresh run.
    Scratch,
    /// The previous stage's run copied and continued with `--resume`.
    Resume,
    /// A new run started from the previous stage's learner (`init_from`).
    InitFrom,
}

/// The file as written: both forms' keys, checked by [`Headline::read`].
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct HeadlineFile {
    runs: Option<Vec<PathBuf>>,
    plane: Option<PlaneSpec>,
    platform: Option<PlatformSpec>,
    seeds: Option<Vec<SeedSpec>>,
    train: Option<TrainSpec>,
}

impl Headline {
    /// Reads the spec at `path` (a file, or a directory holding [`HEADLINE_FILE`]), resolves
    /// its paths against its directory and checks that each exists.
    pub fn read(path: &Path) -> Result<Self> {
        let file = if path.is_dir() {
            path.join(HEADLINE_FILE)
        } else {
            path.to_path_buf()
        };
        let text = std::fs::read_to_string(&file)
            .with_context(|| format!("cannot read the headline spec {}", file.display()))?;
        let raw: HeadlineFile = toml::from_str(&text)
            .with_context(|| format!("the headline spec {} is not valid", file.display()))?;
        let base = file.parent().unwrap_or(Path::new("")).to_path_buf();
        raw.resolve(&file, &base)
            .with_context(|| format!("headline spec {}", file.display()))
    }
}

/// `base/p`, which must exist (a directory when `dir`), else an error naming `key`.
fn existing(base: &Path, p: &Path, key: &str, dir: bool) -> Result<PathBuf> {
    let full = base.join(p);
    let ok = if dir { full.is_dir() } else { full.is_file() };
    if !ok {
        let kind = if dir { "directory" } else { "file" };
        bail!("`{key}`: no {kind} {}", full.display());
    }
    Ok(full)
}

impl HeadlineFile {
    fn resolve(mut self, file: &Path, base: &Path) -> Result<Headline> {
        let split = self.plane.is_some() || self.platform.is_some() || self.seeds.is_some();
        match (self.runs.take(), split) {
            (Some(_), true) => bail!("give either `runs` or `[plane]`, `[platform]`, `[[seeds]]`"),
            (Some(runs), false) => {
                if runs.is_empty() {
                    bail!("`runs` is empty");
                }
                if self.train.is_some() {
                    bail!("`[train]` belongs to the per-seed form, not to `runs`");
                }
                let runs = runs
                    .iter()
                    .enumerate()
                    .map(|(k, r)| existing(base, r, &format!("runs[{k}]"), true))
                    .collect::<Result<_>>()?;
                Ok(Headline::Runs(runs))
            }
            (None, _) => Ok(Headline::Split(Box::new(self.split(file, base)?))),
        }
    }

    fn split(self, file: &Path, base: &Path) -> Result<Split> {
        let Some(mut plane) = self.plane else {
            bail!("missing `[plane]` (or `runs`)");
        };
        let Some(mut platform) = self.platform else {
            bail!("missing `[platform]`");
        };
        let Some(mut seeds) = self.seeds.filter(|s| !s.is_empty()) else {
            bail!("missing `[[seeds]]`: the headline needs at least one seed");
        };
        plane.settings = existing(base, &plane.settings, "plane.settings", false)?;
        plane.open_loop = existing(base, &plane.open_loop, "plane.open_loop", false)?;
        for (k, o) in plane.more_open_loops.iter_mut().enumerate() {
            let key = |f: &str| format!("plane.more_open_loops[{k}].{f}");
            o.main_points = existing(base, &o.main_points, &key("main_points"), false)?;
            if let Some(st) = &o.settings {
                o.settings = Some(existing(base, st, &key("settings"), false)?);
            }
        }
        if let Some(st) = &mut plane.stress {
            st.settings = existing(base, &st.settings, "plane.stress.settings", false)?;
        }
        if platform.boxes.is_empty() {
            bail!("`platform.boxes` is empty");
        }
        for (k, b) in platform.boxes.iter_mut().enumerate() {
            b.settings = existing(
                base,
                &b.settings,
                &format!("platform.boxes[{k}].settings"),
                false,
            )?;
        }
        let mut names = BTreeSet::new();
        for (k, s) in seeds.iter_mut().enumerate() {
            if !names.insert(s.name.clone()) {
                bail!("`seeds[{k}].name`: `{}` is given twice", s.name);
            }
            let key = |f: &str| format!("seeds[{k}].{f}");
            s.plane_run = existing(base, &s.plane_run, &key("plane_run"), true)?;
            s.plane_selected = existing(base, &s.plane_selected, &key("plane_selected"), false)?;
            s.plane_last = existing(base, &s.plane_last, &key("plane_last"), false)?;
            s.platform_run = existing(base, &s.platform_run, &key("platform_run"), true)?;
            s.platform_policy = existing(base, &s.platform_policy, &key("platform_policy"), false)?;
        }
        let train = self.train.map(|t| t.resolve(base)).transpose()?;
        Ok(Split {
            file: file.to_path_buf(),
            plane,
            platform,
            seeds,
            train,
        })
    }
}

impl TrainSpec {
    fn resolve(mut self, base: &Path) -> Result<Self> {
        match self.plane.first() {
            None => bail!("`train.plane` is empty"),
            Some(s) if s.from != StageStart::Scratch => {
                bail!("`train.plane[0].from`: the first stage starts from `scratch`")
            }
            Some(_) => {}
        }
        for (k, s) in self.plane.iter_mut().enumerate() {
            if k > 0 && s.from == StageStart::Scratch {
                bail!("`train.plane[{k}].from`: only the first stage starts from `scratch`");
            }
            s.config = existing(base, &s.config, &format!("train.plane[{k}].config"), false)?;
        }
        self.platform = existing(base, &self.platform, "train.platform", false)?;
        if self.validation_episodes == 0 {
            bail!("`train.validation_episodes` must be > 0");
        }
        Ok(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

    /// A scratch directory with a run-like tree the specs below point at.
    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("lunar-headline-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        for dir in ["plane", "platform"] {
            std::fs::create_dir_all(d.join(dir)).unwrap();
            std::fs::write(d.join(dir).join("policy.safetensors"), "x").unwrap();
        }
        std::fs::write(d.join("s.toml"), "").unwrap();
        std::fs::write(d.join("mp.toml"), "").unwrap();
        d
    }

    const GOOD: &str = r#"
[plane]
settings = "s.toml"
open_loop = "mp.toml"
selection = "the last"
[platform]
boxes = [{ name = "1 m", paper = true, settings = "s.toml" }]
[[seeds]]
name = "seed0"
plane_run = "plane"
plane_selected = "plane/policy.safetensors"
plane_last = "plane/policy.safetensors"
platform_run = "platform"
platform_policy = "platform/policy.safetensors"
"#;

    fn read(dir: &Path, text: &str) -> Result<Headline> {
        let file = dir.join("headline.toml");
        std::fs::write(&file, text).unwrap();
        Headline::read(dir)
    }

    fn error(dir: &Path, text: &str) -> String {
        format!("{:#}", read(dir, text).unwrap_err())
    }

    #[test]
    fn the_committed_headline_spec_is_the_default_and_parses() {
        let spec = Path::new(ROOT).join(crate::commands::reproduce::DEFAULT_HEADLINE);
        let Headline::Split(h) = Headline::read(&spec).unwrap() else {
            panic!("the default headline is the per-seed form");
        };
        let names: Vec<&str> = h.seeds.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, ["seed0", "seed1", "seed2"]);
        assert!(
            h.seeds[1]
                .plane_selected
                .ends_with("learned-sustain/land0.25-seed1/policy.safetensors")
        );
        let stress = h.plane.stress.as_ref().unwrap();
        assert!(stress.settings.ends_with("kick-0.05.toml"));
        assert_eq!(h.platform.boxes.len(), 2);
        let t = h.train.unwrap();
        let from: Vec<StageStart> = t.plane.iter().map(|s| s.from).collect();
        assert_eq!(
            from,
            [
                StageStart::Scratch,
                StageStart::Resume,
                StageStart::InitFrom,
                StageStart::InitFrom
            ]
        );
        assert_eq!((t.validation_seed, t.validation_episodes), (3000, 10));
        // the lander's headline, moved, in the per-seed form
        let lander = Path::new(ROOT).join("results/history/3m-drl-lander");
        let Headline::Split(l) = Headline::read(&lander).unwrap() else {
            panic!("the lander's headline is per seed");
        };
        assert!(
            l.seeds[1]
                .plane_selected
                .ends_with("policy-0001250304.safetensors")
        );
        assert_eq!(l.train.unwrap().plane.len(), 3);
        // the SAC headline, moved, in the `runs` form
        let sac = Path::new(ROOT).join("results/history/3m-drl-sac");
        let Headline::Runs(runs) = Headline::read(&sac).unwrap() else {
            panic!("the SAC headline lists its runs");
        };
        assert_eq!(runs.len(), 3);
        assert!(runs[2].join("policy_best.safetensors").is_file());
    }

    #[test]
    fn paths_resolve_against_the_spec_directory() {
        let d = scratch("good");
        let Headline::Split(h) = read(&d, GOOD).unwrap() else {
            panic!("split form");
        };
        assert_eq!(h.seeds[0].plane_run, d.join("plane"));
        assert!(h.train.is_none());
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_bad_spec_is_an_error_naming_the_key() {
        let d = scratch("bad");
        let cases = [
            (
                GOOD.replace(
                    "plane/policy.safetensors\"\nplane_last",
                    "plane/nope.safetensors\"\nplane_last",
                ),
                "seeds[0].plane_selected",
            ),
            (
                GOOD.replace("platform_run = \"platform\"", "platform_run = \"missing\""),
                "seeds[0].platform_run",
            ),
            (
                GOOD.replace("open_loop = \"mp.toml\"", "open_loop = \"no.toml\""),
                "plane.open_loop",
            ),
            (
                GOOD.replace(
                    "open_loop = \"mp.toml\"",
                    "open_loop = \"mp.toml\"\nmore_open_loops = [{ name = \"x\", main_points \
                     = \"mp.toml\", settings = \"none.toml\" }]",
                ),
                "plane.more_open_loops[0].settings",
            ),
            (
                GOOD.replace(
                    "open_loop = \"mp.toml\"",
                    "open_loop = \"mp.toml\"\nstress = { name = \"kick\", settings = \"gone.toml\" }",
                ),
                "plane.stress.settings",
            ),
            (
                GOOD.replace(
                    "selection = \"the last\"",
                    "selection = \"the last\"\nkick = 1",
                ),
                "kick",
            ),
            (
                GOOD.replace(
                    "[platform]\nboxes = [{ name = \"1 m\", paper = true, settings = \"s.toml\" }]",
                    "[platform]\nboxes = []",
                ),
                "platform.boxes",
            ),
            (
                format!(
                    "{GOOD}[[seeds]]\nname = \"seed0\"\nplane_run = \"plane\"\nplane_selected = \"plane/policy.safetensors\"\nplane_last = \"plane/policy.safetensors\"\nplatform_run = \"platform\"\nplatform_policy = \"platform/policy.safetensors\"\n"
                ),
                "seeds[1].name",
            ),
            (format!("runs = [\"plane\"]\n{GOOD}"), "either `runs`"),
            ("runs = []\n".to_string(), "`runs` is empty"),
            ("runs = [\"gone\"]\n".to_string(), "runs[0]"),
            (
                format!(
                    "{GOOD}[train]\nplatform = \"s.toml\"\nvalidation_seed = 3000\nvalidation_episodes = 10\n[[train.plane]]\nconfig = \"s.toml\"\nfrom = \"resume\"\n"
                ),
                "train.plane[0].from",
            ),
            (
                format!(
                    "{GOOD}[train]\nplatform = \"s.toml\"\nvalidation_seed = 3000\nvalidation_episodes = 10\n[[train.plane]]\nconfig = \"s.toml\"\nfrom = \"later\"\n"
                ),
                "later",
            ),
        ];
        for (text, culprit) in cases {
            let e = error(&d, &text);
            assert!(e.contains(culprit), "`{culprit}` not named in: {e}");
            assert!(e.contains("headline"), "{e}");
        }
        let e = format!("{:#}", Headline::read(&d.join("none.toml")).unwrap_err());
        assert!(e.contains("none.toml"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }
}
