//! The trained actors of a run as `policy.safetensors`, loadable by PyTorch (the
//! `safetensors` format, f32, little-endian): small, without the replay buffer or the critics.
//!
//! Tensors, for each task k and each layer l of the actor MLP (ReLU between layers), named as
//! the `state_dict` of `torch.nn.Sequential(Linear, ReLU, …, Linear)` prefixed by `task{k}.`:
//! * `task{k}.{2l}.weight`: shape `[out, in]`, row-major (our [`Mlp`] stores it column-major);
//! * `task{k}.{2l}.bias`: shape `[out]`.
//!
//! The output layer gives `[μ; log σ]` (2·act_dim). The deterministic action is tanh(μ) in
//! [−1, 1]; the environment multiplies it by its action bound. The stochastic policy samples
//! tanh(μ + σ ε) with log σ clamped to [log_std_min, log_std_max].
//!
//! `__metadata__` (strings): `format`, `format_version`, `tasks` (JSON list of task names),
//! `obs_dim`, `act_dim`, `hidden_sizes` (JSON list), `activation` (`relu`), `output_layout`
//! (`mu,log_std`), `log_std_min`, `log_std_max`, `action_squash` (`tanh`), `action_scaling`,
//! `algo`, `trained_steps` and `config_toml` (the run's whole configuration).
//!
//! The header's keys are written sorted, so the same actors give the same bytes.

use crate::agent::Agent;
use crate::checkpoint::write_atomic;
use crate::config::TrainConfig;
use crate::error::RlError;
use crate::nn::Mlp;
use crate::rng::Rng;
use safetensors::tensor::TensorView;
use safetensors::{Dtype, SafeTensors};
use std::collections::{BTreeSet, HashMap};
use std::path::Path;

/// Policy file name inside a run directory.
pub const POLICY_FILE: &str = "policy.safetensors";
/// The policy of the run's best evaluation so far (mean `charts/eval_return` over the tasks,
/// on training's evaluation seeds), written by `train` when `keep_best` is on.
pub const BEST_POLICY_FILE: &str = "policy_best.safetensors";
/// Value of the `format` metadata key.
pub const FORMAT: &str = "lunar-leap-policy";
/// Value of the `format_version` metadata key this code writes and reads.
pub const FORMAT_VERSION: &str = "1";
/// Value of the `activation` metadata key.
pub const ACTIVATION: &str = "relu";
/// Value of the `output_layout` metadata key: rows 0..A are μ, rows A..2A the raw log σ.
pub const OUTPUT_LAYOUT: &str = "mu,log_std";
/// Value of the `action_squash` metadata key.
pub const ACTION_SQUASH: &str = "tanh";
/// Value of the `action_scaling` metadata key.
pub const ACTION_SCALING: &str = "the environment multiplies tanh(mu), in [-1, 1], by its action \
bound (jump tasks: [env] action_bound in config_toml, rad, a residual on the MPTG prior)";

/// What a policy file records besides the weights.
#[derive(Debug, Clone)]
pub struct PolicyMeta<'a> {
    /// The run's configuration.
    pub config: &'a TrainConfig,
    /// One name per task (the environments' names), in task order.
    pub task_names: Vec<String>,
    /// Environment steps trained.
    pub trained_steps: u64,
    /// The step each task's actor is from, when they differ (a per-task `keep_best` file);
    /// None: every actor is from `trained_steps`.
    pub task_steps: Option<Vec<u64>>,
}

/// A policy file's contents.
#[derive(Debug, Clone)]
pub struct PolicyFile {
    /// The run's configuration.
    pub config: TrainConfig,
    /// One name per task.
    pub task_names: Vec<String>,
    /// Environment steps trained.
    pub trained_steps: u64,
    /// The step each task's actor is from (the `task_steps` key; `trained_steps` for every
    /// task in a file without it).
    pub task_steps: Vec<u64>,
    /// One actor per task: obs → [μ; log σ].
    pub actors: Vec<Mlp>,
}

impl PolicyFile {
    /// Observation size.
    pub fn obs_dim(&self) -> usize {
        self.actors[0].input_dim()
    }

    /// Action size.
    pub fn act_dim(&self) -> usize {
        self.actors[0].output_dim() / 2
    }

    /// One agent per task with these actors (critics freshly initialised: for acting only).
    pub fn into_agents(self) -> Result<Vec<Agent>, RlError> {
        let (o, a) = (self.obs_dim(), self.act_dim());
        let config = self.config;
        self.actors
            .into_iter()
            .map(|actor| {
                let mut agent = Agent::new(&config, o, a, &mut Rng::new(0))?;
                match &mut agent {
                    Agent::V1(s) => s.actor = actor,
                    Agent::V2(s) => s.actor = actor,
                }
                Ok(agent)
            })
            .collect()
    }
}

/// The policies of the run in `run_dir` from its `policy.safetensors`: the configuration, one
/// agent per task (deterministic acting: tanh(μ)) and the steps trained.
pub fn load_policy_safetensors(run_dir: &Path) -> Result<(TrainConfig, Vec<Agent>, u64), RlError> {
    load_policy_file(&run_dir.join(POLICY_FILE))
}

/// [`load_policy_safetensors`] of any policy file (e.g. [`BEST_POLICY_FILE`]).
pub fn load_policy_file(path: &Path) -> Result<(TrainConfig, Vec<Agent>, u64), RlError> {
    let file = read_policy(path)?;
    let (config, steps) = (file.config.clone(), file.trained_steps);
    Ok((config, file.into_agents()?, steps))
}

/// Write the agents' actors to `path` (atomically); see [`write_policy`].
pub fn write_agents(path: &Path, agents: &[Agent], meta: &PolicyMeta) -> Result<(), RlError> {
    let actors: Vec<&Mlp> = agents.iter().map(Agent::actor).collect();
    write_policy(path, &actors, meta)
}

/// Write `actors` (one per task, in task order) and `meta` to `path` as safetensors
/// (atomically). Refuses actors that disagree with each other or with the config, or hold
/// non-finite weights, before touching the file.
pub fn write_policy(path: &Path, actors: &[&Mlp], meta: &PolicyMeta) -> Result<(), RlError> {
    check_actors(path, actors, meta)?;
    let tensors: Vec<(String, Vec<usize>, Vec<u8>)> = actors
        .iter()
        .enumerate()
        .flat_map(|(k, m)| actor_tensors(k, m))
        .collect();
    write_tensors(path, &tensors, metadata(actors[0], meta))
}

/// Write f32 `tensors` (name, shape, little-endian bytes) and `meta` to `path` as safetensors
/// with a sorted header (atomically): the same contents give the same bytes.
pub(crate) fn write_tensors(
    path: &Path,
    tensors: &[(String, Vec<usize>, Vec<u8>)],
    meta: HashMap<String, String>,
) -> Result<(), RlError> {
    let views = tensors
        .iter()
        .map(|(name, shape, bytes)| {
            TensorView::new(Dtype::F32, shape.clone(), bytes)
                .map(|view| (name.as_str(), view))
                .map_err(|e| bad(path, name.as_str(), e.to_string()))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let bad = |reason: String| bad(path, "header", reason);
    let bytes = safetensors::serialize(views, Some(meta)).map_err(|e| bad(e.to_string()))?;
    write_atomic(path, &sorted_header(bytes).map_err(bad)?)
}

/// Read and check a policy file: every tensor's presence, dtype, shape and finiteness, and
/// every metadata key; the error names the tensor or key at fault.
pub fn read_policy(path: &Path) -> Result<PolicyFile, RlError> {
    let bytes = std::fs::read(path).map_err(|e| RlError::io(path, e))?;
    let st = SafeTensors::deserialize(&bytes).map_err(|e| bad(path, "header", e.to_string()))?;
    let (_, header) =
        SafeTensors::read_metadata(&bytes).map_err(|e| bad(path, "header", e.to_string()))?;
    let empty = HashMap::new();
    let meta = Meta {
        path,
        map: header.metadata().as_ref().unwrap_or(&empty),
    };
    let (config, task_names, trained_steps, sizes) = meta.parse()?;
    let task_steps = meta.task_steps(task_names.len(), trained_steps)?;
    check_tensor_names(path, &st, task_names.len(), sizes.len() - 1)?;
    let actors = (0..task_names.len())
        .map(|k| read_actor(path, &st, k, &sizes))
        .collect::<Result<_, _>>()?;
    Ok(PolicyFile {
        config,
        task_names,
        trained_steps,
        task_steps,
        actors,
    })
}

pub(crate) fn bad(path: &Path, culprit: impl Into<String>, reason: impl Into<String>) -> RlError {
    RlError::PolicyFile {
        path: path.display().to_string(),
        culprit: culprit.into(),
        reason: reason.into(),
    }
}

fn weight_name(task: usize, layer: usize) -> String {
    format!("task{task}.{}.weight", 2 * layer)
}

fn bias_name(task: usize, layer: usize) -> String {
    format!("task{task}.{}.bias", 2 * layer)
}

/// The actors must share sizes (obs, config's hidden, 2·act), one per task name, finite.
fn check_actors(path: &Path, actors: &[&Mlp], meta: &PolicyMeta) -> Result<(), RlError> {
    let Some(first) = actors.first() else {
        return Err(bad(path, "tasks", "no actor to write"));
    };
    if let Some(steps) = &meta.task_steps
        && steps.len() != actors.len()
    {
        let reason = format!("{} steps for {} actors", steps.len(), actors.len());
        return Err(bad(path, "task_steps", reason));
    }
    if let Some(s) = meta
        .task_steps
        .iter()
        .flatten()
        .find(|&&s| s > meta.trained_steps)
    {
        let reason = format!("step {s} is after trained_steps {}", meta.trained_steps);
        return Err(bad(path, "task_steps", reason));
    }
    if meta.task_names.len() != actors.len() {
        let reason = format!(
            "{} names for {} actors",
            meta.task_names.len(),
            actors.len()
        );
        return Err(bad(path, "tasks", reason));
    }
    let sizes = first.sizes();
    let out = *sizes.last().unwrap();
    if out == 0 || !out.is_multiple_of(2) {
        let reason = format!("actor output size {out} is not 2·act_dim");
        return Err(bad(path, "act_dim", reason));
    }
    if sizes[1..sizes.len() - 1] != meta.config.hidden[..] {
        let reason = format!("actor {sizes:?}, config hidden {:?}", meta.config.hidden);
        return Err(bad(path, "hidden_sizes", reason));
    }
    for (k, m) in actors.iter().enumerate() {
        if m.sizes() != sizes {
            let reason = format!("sizes {:?}, task 0's {sizes:?}", m.sizes());
            return Err(bad(path, format!("task{k}"), reason));
        }
        if let Some(i) = m.params.iter().position(|x| !x.is_finite()) {
            let reason = format!("parameter {i} is {}", m.params[i]);
            return Err(bad(path, format!("task{k}"), reason));
        }
    }
    Ok(())
}

/// Layer tensors of task `k`'s actor: (name, shape, little-endian f32 bytes), weights
/// transposed from our column-major `out × in` to row-major `[out, in]`.
pub(crate) fn actor_tensors(k: usize, actor: &Mlp) -> Vec<(String, Vec<usize>, Vec<u8>)> {
    let sizes = actor.sizes();
    let mut out = Vec::with_capacity(2 * actor.num_layers());
    for l in 0..actor.num_layers() {
        let (inp, rows) = (sizes[l], sizes[l + 1]);
        let (w, b) = actor.layer(l);
        let row_major: Vec<f32> = (0..rows * inp)
            .map(|idx| w[(idx % inp) * rows + idx / inp])
            .collect();
        out.push((weight_name(k, l), vec![rows, inp], le_bytes(&row_major)));
        out.push((bias_name(k, l), vec![rows], le_bytes(b)));
    }
    out
}

pub(crate) fn le_bytes(xs: &[f32]) -> Vec<u8> {
    xs.iter().flat_map(|x| x.to_le_bytes()).collect()
}

fn metadata(actor: &Mlp, meta: &PolicyMeta) -> HashMap<String, String> {
    let sizes = actor.sizes();
    let cfg = meta.config;
    let algo = serde_json::to_value(cfg.algo).expect("algo serialises");
    let pairs = [
        ("format", FORMAT.to_string()),
        ("format_version", FORMAT_VERSION.to_string()),
        ("tasks", serde_json::to_string(&meta.task_names).unwrap()),
        ("obs_dim", sizes[0].to_string()),
        ("act_dim", (sizes[sizes.len() - 1] / 2).to_string()),
        ("hidden_sizes", serde_json::to_string(&cfg.hidden).unwrap()),
        ("activation", ACTIVATION.to_string()),
        ("output_layout", OUTPUT_LAYOUT.to_string()),
        ("log_std_min", cfg.log_std_min.to_string()),
        ("log_std_max", cfg.log_std_max.to_string()),
        ("action_squash", ACTION_SQUASH.to_string()),
        ("action_scaling", ACTION_SCALING.to_string()),
        ("algo", algo.as_str().unwrap_or_default().to_string()),
        ("trained_steps", meta.trained_steps.to_string()),
        ("config_toml", cfg.to_toml()),
    ];
    let mut map: HashMap<String, String> =
        pairs.into_iter().map(|(k, v)| (k.to_string(), v)).collect();
    if let Some(steps) = &meta.task_steps {
        map.insert("task_steps".into(), serde_json::to_string(steps).unwrap());
    }
    map
}

/// The same file with its JSON header's keys sorted (the crate writes the metadata map in
/// hash order); the header keeps its length, so the data offsets stay valid.
fn sorted_header(mut bytes: Vec<u8>) -> Result<Vec<u8>, String> {
    let n = u64::from_le_bytes(bytes[..8].try_into().unwrap()) as usize;
    let header: serde_json::Value =
        serde_json::from_slice(&bytes[8..8 + n]).map_err(|e| e.to_string())?;
    let mut sorted = serde_json::to_vec(&header).map_err(|e| e.to_string())?;
    if sorted.len() > n {
        return Err(format!("sorted header is {} bytes, not {n}", sorted.len()));
    }
    sorted.resize(n, b' ');
    bytes[8..8 + n].copy_from_slice(&sorted);
    Ok(bytes)
}

/// The metadata map of a file being read.
struct Meta<'a> {
    path: &'a Path,
    map: &'a HashMap<String, String>,
}

impl Meta<'_> {
    fn get(&self, key: &str) -> Result<&str, RlError> {
        self.map
            .get(key)
            .map(String::as_str)
            .ok_or_else(|| bad(self.path, key, "missing from __metadata__"))
    }

    fn expect(&self, key: &str, want: &str) -> Result<(), RlError> {
        let got = self.get(key)?;
        if got != want {
            return Err(bad(
                self.path,
                key,
                format!("is {got:?}, expected {want:?}"),
            ));
        }
        Ok(())
    }

    fn parse_as<T: std::str::FromStr>(&self, key: &str) -> Result<T, RlError>
    where
        T::Err: std::fmt::Display,
    {
        let s = self.get(key)?;
        s.trim()
            .parse()
            .map_err(|e| bad(self.path, key, format!("{s:?}: {e}")))
    }

    fn json<T: serde::de::DeserializeOwned>(&self, key: &str) -> Result<T, RlError> {
        let s = self.get(key)?;
        serde_json::from_str(s).map_err(|e| bad(self.path, key, format!("{s:?}: {e}")))
    }

    fn positive(&self, key: &str) -> Result<usize, RlError> {
        let n: usize = self.parse_as(key)?;
        if n == 0 {
            return Err(bad(self.path, key, "must be > 0"));
        }
        Ok(n)
    }

    /// Config, task names, trained steps and the actor's layer sizes (obs, hidden…, 2·act).
    fn parse(&self) -> Result<(TrainConfig, Vec<String>, u64, Vec<usize>), RlError> {
        self.expect("format", FORMAT)?;
        self.expect("format_version", FORMAT_VERSION)?;
        self.expect("activation", ACTIVATION)?;
        self.expect("output_layout", OUTPUT_LAYOUT)?;
        self.expect("action_squash", ACTION_SQUASH)?;
        let config = TrainConfig::from_toml_str(self.get("config_toml")?)
            .map_err(|e| bad(self.path, "config_toml", e.to_string()))?;
        let tasks: Vec<String> = self.json("tasks")?;
        if tasks.is_empty() {
            return Err(bad(self.path, "tasks", "no task"));
        }
        let (obs_dim, act_dim) = (self.positive("obs_dim")?, self.positive("act_dim")?);
        let hidden: Vec<usize> = self.json("hidden_sizes")?;
        if hidden != config.hidden {
            let reason = format!("{hidden:?}, config_toml has {:?}", config.hidden);
            return Err(bad(self.path, "hidden_sizes", reason));
        }
        self.same_as_config("log_std_min", config.log_std_min)?;
        self.same_as_config("log_std_max", config.log_std_max)?;
        let trained_steps: u64 = self.parse_as("trained_steps")?;
        let sizes = [&[obs_dim][..], &hidden, &[2 * act_dim]].concat();
        Ok((config, tasks, trained_steps, sizes))
    }

    /// The optional `task_steps` key: one step per task, none after `trained_steps`.
    fn task_steps(&self, tasks: usize, trained_steps: u64) -> Result<Vec<u64>, RlError> {
        if !self.map.contains_key("task_steps") {
            return Ok(vec![trained_steps; tasks]);
        }
        let steps: Vec<u64> = self.json("task_steps")?;
        if steps.len() != tasks {
            let reason = format!("{} steps for {tasks} tasks", steps.len());
            return Err(bad(self.path, "task_steps", reason));
        }
        if let Some(s) = steps.iter().find(|&&s| s > trained_steps) {
            let reason = format!("step {s} is after trained_steps {trained_steps}");
            return Err(bad(self.path, "task_steps", reason));
        }
        Ok(steps)
    }

    fn same_as_config(&self, key: &str, in_config: f64) -> Result<(), RlError> {
        let v: f64 = self.parse_as(key)?;
        if v != in_config {
            let reason = format!("{v}, config_toml has {in_config}");
            return Err(bad(self.path, key, reason));
        }
        Ok(())
    }
}

/// The file must hold exactly the tensors of `tasks` actors of `layers` layers.
fn check_tensor_names(
    path: &Path,
    st: &SafeTensors,
    tasks: usize,
    layers: usize,
) -> Result<(), RlError> {
    let expected: BTreeSet<String> = (0..tasks)
        .flat_map(|k| (0..layers).flat_map(move |l| [weight_name(k, l), bias_name(k, l)]))
        .collect();
    let present: BTreeSet<String> = st.names().into_iter().map(String::from).collect();
    if let Some(missing) = expected.difference(&present).next() {
        return Err(bad(path, missing.as_str(), "missing tensor"));
    }
    if let Some(extra) = present.difference(&expected).next() {
        let reason = format!("unexpected tensor ({tasks} tasks of {layers} layers expected)");
        return Err(bad(path, extra.as_str(), reason));
    }
    Ok(())
}

/// Task `k`'s actor of layer sizes `sizes` from the file's tensors.
pub(crate) fn read_actor(
    path: &Path,
    st: &SafeTensors,
    k: usize,
    sizes: &[usize],
) -> Result<Mlp, RlError> {
    let mut m = Mlp::new(sizes, &mut Rng::new(0));
    for l in 0..m.num_layers() {
        let (inp, rows) = (sizes[l], sizes[l + 1]);
        let w = read_f32(path, st, &weight_name(k, l), &[rows, inp])?;
        let b = read_f32(path, st, &bias_name(k, l), &[rows])?;
        let (mw, mb) = m.layer_mut(l);
        for (idx, x) in w.into_iter().enumerate() {
            mw[(idx % inp) * rows + idx / inp] = x;
        }
        mb.copy_from_slice(&b);
    }
    Ok(m)
}

/// Tensor `name` as f32 values (row-major), checked for dtype, shape and finiteness.
pub(crate) fn read_f32(
    path: &Path,
    st: &SafeTensors,
    name: &str,
    shape: &[usize],
) -> Result<Vec<f32>, RlError> {
    let t = st
        .tensor(name)
        .map_err(|e| bad(path, name, e.to_string()))?;
    if t.dtype() != Dtype::F32 {
        return Err(bad(
            path,
            name,
            format!("dtype {:?}, expected F32", t.dtype()),
        ));
    }
    if t.shape() != shape {
        let reason = format!("shape {:?}, expected {shape:?}", t.shape());
        return Err(bad(path, name, reason));
    }
    let xs: Vec<f32> = t
        .data()
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
        .collect();
    if let Some(i) = xs.iter().position(|x| !x.is_finite()) {
        return Err(bad(path, name, format!("element {i} is {}", xs[i])));
    }
    Ok(xs)
}
