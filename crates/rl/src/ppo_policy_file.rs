//! A PPO run's policies as `policy.safetensors`, loadable by PyTorch (f32, little-endian).
//!
//! Tensors, for each task k:
//! * `task{k}.{2l}.weight` `[out, in]` and `task{k}.{2l}.bias` `[out]`: the mean network μ as
//!   `torch.nn.Sequential(Linear, ReLU, …, Linear)` (as SAC's actor file);
//! * `task{k}.log_std` `[act_dim]`: the state-independent log σ;
//! * `task{k}.obs_shift`, `task{k}.obs_scale` `[obs_dim]`: the observation normalisation,
//!   `ŝ = clip((s − shift) · scale, ±obs_clip)` (shift = mean, scale = 1/√(var + 1e-8)).
//!
//! The deterministic action is `clip(μ(ŝ), −1, 1)`; the environment multiplies it by its
//! action bound. `__metadata__`: `format` (`lunar-leap-ppo-policy`), `format_version`,
//! `tasks`, `obs_dim`, `act_dim`, `hidden_sizes`, `activation` (`relu`), `normalize_obs`,
//! `obs_clip`, `action` (the formula), `algo` (`ppo`), `trained_steps`, `config_toml`.

use crate::config::{Algo, TrainConfig};
use crate::error::RlError;
use crate::obs_norm::ObsNorm;
use crate::policy_file::{actor_tensors, bad, le_bytes, read_actor, read_f32, write_tensors};
use crate::ppo::PpoPolicy;
use safetensors::SafeTensors;
use std::collections::HashMap;
use std::path::Path;

/// Value of the `format` metadata key.
pub const PPO_FORMAT: &str = "lunar-leap-ppo-policy";
/// Value of the `format_version` key this code writes and reads.
pub const PPO_FORMAT_VERSION: &str = "1";

/// Write `policies` (one per task, named `tasks`) of a run of `config` trained `steps`.
pub fn write_ppo_policy(
    path: &Path,
    policies: &[PpoPolicy],
    config: &TrainConfig,
    tasks: &[&str],
    steps: u64,
) -> Result<(), RlError> {
    let Some(first) = policies.first() else {
        return Err(bad(path, "tasks", "no policy to write"));
    };
    if policies.len() != tasks.len() {
        return Err(bad(path, "tasks", "one name per policy"));
    }
    let mut tensors = Vec::new();
    for (k, p) in policies.iter().enumerate() {
        if let Some(i) = p
            .mean
            .params
            .iter()
            .chain(&p.log_std)
            .position(|x| !x.is_finite())
        {
            return Err(bad(
                path,
                format!("task{k}"),
                format!("parameter {i} is not finite"),
            ));
        }
        tensors.extend(actor_tensors(k, &p.mean));
        let (o, a) = (p.obs_dim(), p.act_dim());
        tensors.push((format!("task{k}.log_std"), vec![a], le_bytes(&p.log_std)));
        tensors.push((
            format!("task{k}.obs_shift"),
            vec![o],
            le_bytes(p.norm.shift()),
        ));
        tensors.push((
            format!("task{k}.obs_scale"),
            vec![o],
            le_bytes(p.norm.scale()),
        ));
    }
    let pairs = [
        ("format", PPO_FORMAT.to_string()),
        ("format_version", PPO_FORMAT_VERSION.to_string()),
        ("tasks", serde_json::to_string(tasks).unwrap_or_default()),
        ("obs_dim", first.obs_dim().to_string()),
        ("act_dim", first.act_dim().to_string()),
        (
            "hidden_sizes",
            serde_json::to_string(&config.hidden).unwrap_or_default(),
        ),
        ("activation", "relu".to_string()),
        ("normalize_obs", config.ppo.normalize_obs.to_string()),
        ("obs_clip", config.ppo.obs_clip.to_string()),
        (
            "action",
            "clip(mu((s - obs_shift) * obs_scale clipped to +-obs_clip), -1, 1)".into(),
        ),
        ("algo", "ppo".to_string()),
        ("trained_steps", steps.to_string()),
        ("config_toml", config.to_toml()),
    ];
    let meta: HashMap<String, String> = pairs.into_iter().map(|(k, v)| (k.into(), v)).collect();
    write_tensors(path, &tensors, meta)
}

/// Whether the policy file at `path` is a PPO one (its `format` key).
pub fn is_ppo_policy(path: &Path) -> Result<bool, RlError> {
    let bytes = std::fs::read(path).map_err(|e| RlError::io(path, e))?;
    let (_, header) =
        SafeTensors::read_metadata(&bytes).map_err(|e| bad(path, "header", e.to_string()))?;
    Ok(header
        .metadata()
        .as_ref()
        .and_then(|m| m.get("format"))
        .is_some_and(|f| f == PPO_FORMAT))
}

/// Read a PPO policy file: (the run's config, one policy per task, trained steps).
pub fn read_ppo_policy(path: &Path) -> Result<(TrainConfig, Vec<PpoPolicy>, u64), RlError> {
    let bytes = std::fs::read(path).map_err(|e| RlError::io(path, e))?;
    let st = SafeTensors::deserialize(&bytes).map_err(|e| bad(path, "header", e.to_string()))?;
    let (_, header) =
        SafeTensors::read_metadata(&bytes).map_err(|e| bad(path, "header", e.to_string()))?;
    let empty = HashMap::new();
    let map = header.metadata().as_ref().unwrap_or(&empty);
    let get = |k: &str| {
        map.get(k)
            .ok_or_else(|| bad(path, k, "missing metadata key"))
    };
    if get("format")? != PPO_FORMAT || get("format_version")? != PPO_FORMAT_VERSION {
        return Err(bad(
            path,
            "format",
            format!("not a {PPO_FORMAT} v{PPO_FORMAT_VERSION} file"),
        ));
    }
    let config = TrainConfig::from_toml_str(get("config_toml")?)?;
    if config.algo != Algo::Ppo {
        return Err(bad(path, "config_toml", "algo is not \"ppo\""));
    }
    let tasks: Vec<String> =
        serde_json::from_str(get("tasks")?).map_err(|e| bad(path, "tasks", e.to_string()))?;
    let num = |k: &str| -> Result<usize, RlError> {
        get(k)?
            .parse()
            .map_err(|e: std::num::ParseIntError| bad(path, k, e.to_string()))
    };
    let (o, a) = (num("obs_dim")?, num("act_dim")?);
    let steps = get("trained_steps")?
        .parse::<u64>()
        .map_err(|e| bad(path, "trained_steps", e.to_string()))?;
    let sizes = [&[o][..], &config.hidden, &[a]].concat();
    let clip = config.ppo.obs_clip as f32;
    let policies = (0..tasks.len())
        .map(|k| {
            let mean = read_actor(path, &st, k, &sizes)?;
            let log_std = read_f32(path, &st, &format!("task{k}.log_std"), &[a])?;
            let shift = read_f32(path, &st, &format!("task{k}.obs_shift"), &[o])?;
            let scale = read_f32(path, &st, &format!("task{k}.obs_scale"), &[o])?;
            let norm = ObsNorm::from_shift_scale(&shift, &scale, config.ppo.normalize_obs, clip);
            Ok(PpoPolicy {
                mean,
                log_std,
                norm,
            })
        })
        .collect::<Result<Vec<_>, RlError>>()?;
    if policies.is_empty() {
        return Err(bad(path, "tasks", "no task"));
    }
    Ok((config, policies, steps))
}
