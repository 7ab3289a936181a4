//! Checkpoint serialisation of a [`Trainer`] (everything needed to continue bit-identically)
//! and the checks a resume makes: same configuration but `total_steps`, same task sizes, and
//! an environment that replays the interrupted episode to the saved observation.

use crate::checkpoint::{Reader, Writer};
use crate::config::TrainConfig;
use crate::env_factory::EnvFactory;
use crate::error::RlError;
use crate::rng::Rng;
use crate::trainer::Trainer;
use lunar_env::VecEnv;
use std::path::Path;

impl Trainer {
    /// Serialise the whole state (call after [`Trainer::take_log`], so that the pending log
    /// is empty and `log_bytes` counts every row written).
    pub fn checkpoint_payload(&self) -> Vec<u8> {
        debug_assert!(self.log.is_empty(), "take_log before checkpointing");
        let mut w = Writer::default();
        w.bytes(serde_json::to_string(&self.config).unwrap().as_bytes());
        w.u64(self.num_tasks() as u64);
        w.u64(self.obs_dim as u64);
        w.u64(self.act_dim as u64);
        w.u64(self.step);
        for ag in &self.agents {
            ag.save(&mut w);
        }
        w.u64(self.updates);
        w.u64(self.episodes);
        w.u64(self.task as u64);
        w.u64(self.episodes_in_task);
        w.u64(self.needs_reset as u64);
        w.u64(self.episode_seed);
        w.f64(self.episode_return);
        w.u64(self.episode_len);
        w.f32s(&self.episode_actions);
        w.f32s(&self.obs);
        for s in self.loss_sums {
            w.f64(s);
        }
        w.u64(self.loss_count);
        w.opt_f64(self.last_episode_return);
        for e in &self.last_eval {
            w.opt_f64(*e);
        }
        w.u64(self.log_bytes);
        w.rng(&self.act_rng.state());
        w.rng(&self.update_rng.state());
        w.u64(self.buffers.len() as u64);
        for b in &self.buffers {
            b.save(&mut w);
        }
        // num_envs > 1: every batched environment's state (nothing for one environment: its
        // payload is as before)
        save_batches(&mut w, &self.vec_envs, &self.histories);
        w.buf
    }

    /// Rebuild a learner from a checkpoint payload. `config` may differ from the checkpoint's
    /// only in `total_steps` (anything else would change the run).
    pub fn from_checkpoint(
        config: &TrainConfig,
        factory: &dyn EnvFactory,
        payload: &[u8],
        path: &Path,
    ) -> Result<Self, RlError> {
        let corrupt = |reason: String| RlError::CorruptCheckpoint {
            path: path.display().to_string(),
            reason,
        };
        let mut r = Reader::new(payload);
        let saved = read_config(&mut r).map_err(corrupt)?;
        compare_configs(&saved, config)?;
        let mut tr = Trainer::new(config, factory)?;
        let (n, o, a) = read_dims(&mut r).map_err(corrupt)?;
        check_dims(&tr, n, o, a)?;
        let mut episodes = Vec::new();
        (|| -> Result<(), String> {
            tr.step = r.u64()?;
            for ag in &mut tr.agents {
                ag.load(&mut r)?;
            }
            tr.updates = r.u64()?;
            tr.episodes = r.u64()?;
            tr.task = r.u64()? as usize;
            if tr.task >= n {
                return Err("task index out of range".into());
            }
            tr.episodes_in_task = r.u64()?;
            tr.needs_reset = r.u64()? != 0;
            tr.episode_seed = r.u64()?;
            tr.episode_return = r.f64()?;
            tr.episode_len = r.u64()?;
            tr.episode_actions = r.f32_vec()?;
            if tr.episode_actions.len() as u64 != tr.episode_len * a as u64 {
                return Err("episode action record has the wrong length".into());
            }
            r.f32s_into(&mut tr.obs)?;
            for s in &mut tr.loss_sums {
                *s = r.f64()?;
            }
            tr.loss_count = r.u64()?;
            tr.last_episode_return = r.opt_f64()?;
            for e in &mut tr.last_eval {
                *e = r.opt_f64()?;
            }
            tr.log_bytes = r.u64()?;
            tr.act_rng = Rng::from_state(&r.rng()?);
            tr.update_rng = Rng::from_state(&r.rng()?);
            let nb = r.u64()? as usize;
            if nb != tr.buffers.len() {
                return Err(format!(
                    "{nb} replay buffers, the config needs {}",
                    tr.buffers.len()
                ));
            }
            for b in &mut tr.buffers {
                b.load_into(&mut r)?;
            }
            episodes = read_batches(&mut r, &mut tr.histories, a)?;
            if !r.finished() {
                return Err("trailing bytes after the payload".into());
            }
            Ok(())
        })()
        .map_err(corrupt)?;
        tr.log.clear();
        restore_batches(&mut tr.vec_envs, &episodes, &tr.histories)?;
        // Bring the environment back to the middle of the interrupted episode.
        if !tr.needs_reset {
            let t = tr.task;
            let mut obs = vec![0.0f32; o];
            tr.envs[t].reset(tr.episode_seed, &mut obs)?;
            for act in tr.episode_actions.chunks_exact(a) {
                tr.envs[t].step(act, &mut obs)?;
            }
            if obs
                .iter()
                .zip(&tr.obs)
                .any(|(x, y)| x.to_bits() != y.to_bits())
            {
                return Err(RlError::NonDeterministicEnv(format!(
                    "replaying {} recorded actions of task {t} did not reproduce the saved observation",
                    tr.episode_len
                )));
            }
        }
        Ok(tr)
    }
}

pub(crate) fn read_config(r: &mut Reader) -> Result<TrainConfig, String> {
    let json = r.bytes()?;
    serde_json::from_slice(json).map_err(|e| format!("config record: {e}"))
}

pub(crate) fn read_dims(r: &mut Reader) -> Result<(usize, usize, usize), String> {
    Ok((r.u64()? as usize, r.u64()? as usize, r.u64()? as usize))
}

fn check_dims(tr: &Trainer, n: usize, o: usize, a: usize) -> Result<(), RlError> {
    if n != tr.num_tasks() {
        return Err(RlError::config(
            "tasks",
            format!(
                "the checkpoint has {n} tasks, the factory gives {}",
                tr.num_tasks()
            ),
        ));
    }
    if o != tr.obs_dim {
        return Err(RlError::DimMismatch {
            what: "observation",
            task: 0,
            expected: o,
            got: tr.obs_dim,
        });
    }
    if a != tr.act_dim {
        return Err(RlError::DimMismatch {
            what: "action",
            task: 0,
            expected: a,
            got: tr.act_dim,
        });
    }
    Ok(())
}

/// Resuming may change only `total_steps`; any other difference is an error naming the field.
pub(crate) fn compare_configs(saved: &TrainConfig, given: &TrainConfig) -> Result<(), RlError> {
    let mut s = serde_json::to_value(saved).unwrap();
    let mut g = serde_json::to_value(given).unwrap();
    s["total_steps"] = 0.into();
    g["total_steps"] = 0.into();
    if let (Some(so), Some(go)) = (s.as_object(), g.as_object()) {
        for (k, sv) in so {
            let gv = go.get(k).cloned().unwrap_or_default();
            if *sv != gv {
                return Err(RlError::ResumeConfigMismatch {
                    field: k.clone(),
                    checkpoint: sv.to_string(),
                    given: gv.to_string(),
                });
            }
        }
    }
    Ok(())
}

/// Every batched environment's episode count and the actions of its current episode
/// (`histories`: task × environment), what [`restore_batches`] replays.
pub(crate) fn save_batches(w: &mut Writer, envs: &[VecEnv], histories: &[Vec<Vec<f32>>]) {
    for (venv, hist) in envs.iter().zip(histories) {
        for (i, h) in hist.iter().enumerate() {
            w.u64(venv.episodes(i));
            w.f32s(h);
        }
    }
}

/// Read what [`save_batches`] wrote into `histories` (sized task × environment already);
/// returns the episode counts in the same order.
pub(crate) fn read_batches(
    r: &mut Reader,
    histories: &mut [Vec<Vec<f32>>],
    act_dim: usize,
) -> Result<Vec<Vec<u64>>, String> {
    let mut episodes = Vec::with_capacity(histories.len());
    for (k, hist) in histories.iter_mut().enumerate() {
        let mut counts = Vec::with_capacity(hist.len());
        for (i, h) in hist.iter_mut().enumerate() {
            counts.push(r.u64()?);
            *h = r.f32_vec()?;
            if !h.len().is_multiple_of(act_dim) {
                return Err(format!(
                    "task {k} env {i}: action record of {} values",
                    h.len()
                ));
            }
        }
        episodes.push(counts);
    }
    Ok(episodes)
}

/// Bring every batched environment back into its episode by replaying its actions.
pub(crate) fn restore_batches(
    envs: &mut [VecEnv],
    episodes: &[Vec<u64>],
    histories: &[Vec<Vec<f32>>],
) -> Result<(), RlError> {
    for (k, ((venv, counts), hist)) in envs.iter_mut().zip(episodes).zip(histories).enumerate() {
        for (i, (&e, h)) in counts.iter().zip(hist).enumerate() {
            venv.restore(i, e, h)
                .map_err(|err| RlError::NonDeterministicEnv(format!("task {k}: {err}")))?;
        }
    }
    Ok(())
}
