//! Preallocated ring buffer of f32 transitions (s, a, r, s', done, task id) with uniform,
//! seeded sampling.
//!
//! Memory: every transition holds `2·obs_dim + act_dim` f32 (s, a, s'), one f32 reward, one
//! f32 done flag and one u32 task id, i.e. **4·(2·obs_dim + act_dim + 3) bytes**
//! ([`ReplayBuffer::bytes_per_transition`]). Pendulum (3, 1): 40 B, 1e6 transitions 40 MB.
//! The jump task (obs 55, act 12): 500 B per transition, 500 MB for the paper's 1e6 buffer and
//! 750 MB for the shared 1.5e6 one. The storage is allocated zeroed once at construction
//! (the OS maps pages lazily, so an unfilled buffer costs little resident memory).

use crate::rng::Rng;

/// Ring buffer of transitions; when full, the oldest is overwritten.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplayBuffer {
    obs_dim: usize,
    act_dim: usize,
    capacity: usize,
    len: usize,
    pos: usize,
    obs: Vec<f32>,
    act: Vec<f32>,
    rew: Vec<f32>,
    next_obs: Vec<f32>,
    done: Vec<f32>,
    task: Vec<u32>,
}

/// A sampled minibatch, column-major (`dim × batch`: one sample per contiguous column).
#[derive(Debug, Clone)]
pub struct Batch {
    /// Batch size.
    pub size: usize,
    /// s (`obs_dim × size`).
    pub obs: Vec<f32>,
    /// a (`act_dim × size`).
    pub act: Vec<f32>,
    /// r.
    pub rew: Vec<f32>,
    /// s' (`obs_dim × size`).
    pub next_obs: Vec<f32>,
    /// 1 if s' is terminal (no bootstrap), else 0.
    pub done: Vec<f32>,
    /// Task id of each transition.
    pub task: Vec<u32>,
}

impl Batch {
    /// Zeroed batch buffers.
    pub fn new(obs_dim: usize, act_dim: usize, size: usize) -> Self {
        Self {
            size,
            obs: vec![0.0; obs_dim * size],
            act: vec![0.0; act_dim * size],
            rew: vec![0.0; size],
            next_obs: vec![0.0; obs_dim * size],
            done: vec![0.0; size],
            task: vec![0; size],
        }
    }
}

impl ReplayBuffer {
    /// A buffer for `capacity` transitions, allocated now.
    pub fn new(obs_dim: usize, act_dim: usize, capacity: usize) -> Self {
        assert!(capacity > 0);
        Self {
            obs_dim,
            act_dim,
            capacity,
            len: 0,
            pos: 0,
            obs: vec![0.0; obs_dim * capacity],
            act: vec![0.0; act_dim * capacity],
            rew: vec![0.0; capacity],
            next_obs: vec![0.0; obs_dim * capacity],
            done: vec![0.0; capacity],
            task: vec![0; capacity],
        }
    }

    /// Bytes of storage per transition: 4·(2·obs_dim + act_dim + 3).
    pub fn bytes_per_transition(obs_dim: usize, act_dim: usize) -> usize {
        4 * (2 * obs_dim + act_dim + 3)
    }

    /// Bytes of a full buffer.
    pub fn full_bytes(&self) -> usize {
        Self::bytes_per_transition(self.obs_dim, self.act_dim) * self.capacity
    }

    /// Observation size.
    pub fn obs_dim(&self) -> usize {
        self.obs_dim
    }
    /// Action size.
    pub fn act_dim(&self) -> usize {
        self.act_dim
    }
    /// Capacity.
    pub fn capacity(&self) -> usize {
        self.capacity
    }
    /// Transitions stored.
    pub fn len(&self) -> usize {
        self.len
    }
    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// Next write slot.
    pub fn pos(&self) -> usize {
        self.pos
    }

    /// Store one transition.
    pub fn push(
        &mut self,
        obs: &[f32],
        act: &[f32],
        rew: f32,
        next_obs: &[f32],
        done: bool,
        task: u32,
    ) {
        let (o, a, i) = (self.obs_dim, self.act_dim, self.pos);
        self.obs[i * o..(i + 1) * o].copy_from_slice(obs);
        self.act[i * a..(i + 1) * a].copy_from_slice(act);
        self.rew[i] = rew;
        self.next_obs[i * o..(i + 1) * o].copy_from_slice(next_obs);
        self.done[i] = if done { 1.0 } else { 0.0 };
        self.task[i] = task;
        self.pos = (self.pos + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
    }

    /// Mean reward of the stored transitions of `task` (every task's when None); None when
    /// there are none.
    pub fn mean_reward(&self, task: Option<u32>) -> Option<f64> {
        let (mut sum, mut n) = (0.0f64, 0usize);
        for i in 0..self.len {
            if task.is_none_or(|t| self.task[i] == t) {
                sum += self.rew[i] as f64;
                n += 1;
            }
        }
        (n > 0).then(|| sum / n as f64)
    }

    /// Task id stored in slot `i`.
    pub fn task_at(&self, i: usize) -> u32 {
        self.task[i]
    }

    /// Fill `batch` with `batch.size` transitions drawn uniformly with replacement.
    /// Panics if the buffer is empty.
    pub fn sample(&self, rng: &mut Rng, batch: &mut Batch) {
        assert!(self.len > 0, "sampling an empty replay buffer");
        let (o, a) = (self.obs_dim, self.act_dim);
        for k in 0..batch.size {
            let i = rng.index(self.len);
            batch.obs[k * o..(k + 1) * o].copy_from_slice(&self.obs[i * o..(i + 1) * o]);
            batch.act[k * a..(k + 1) * a].copy_from_slice(&self.act[i * a..(i + 1) * a]);
            batch.rew[k] = self.rew[i];
            batch.next_obs[k * o..(k + 1) * o].copy_from_slice(&self.next_obs[i * o..(i + 1) * o]);
            batch.done[k] = self.done[i];
            batch.task[k] = self.task[i];
        }
    }

    /// Serialise the filled part.
    pub(crate) fn save(&self, w: &mut crate::checkpoint::Writer) {
        let n = self.len;
        let (o, a) = (self.obs_dim, self.act_dim);
        w.u64(self.obs_dim as u64);
        w.u64(self.act_dim as u64);
        w.u64(self.capacity as u64);
        w.u64(n as u64);
        w.u64(self.pos as u64);
        w.f32s(&self.obs[..n * o]);
        w.f32s(&self.act[..n * a]);
        w.f32s(&self.rew[..n]);
        w.f32s(&self.next_obs[..n * o]);
        w.f32s(&self.done[..n]);
        w.u32s(&self.task[..n]);
    }

    /// Restore what [`ReplayBuffer::save`] wrote into this buffer, which must have the saved
    /// shape (no second allocation of the storage).
    pub(crate) fn load_into(&mut self, r: &mut crate::checkpoint::Reader) -> Result<(), String> {
        let o = r.u64()? as usize;
        let a = r.u64()? as usize;
        let cap = r.u64()? as usize;
        let n = r.u64()? as usize;
        let pos = r.u64()? as usize;
        if (o, a, cap) != (self.obs_dim, self.act_dim, self.capacity) {
            return Err(format!(
                "replay buffer of shape (obs {o}, act {a}, capacity {cap}), the config needs \
                 (obs {}, act {}, capacity {})",
                self.obs_dim, self.act_dim, self.capacity
            ));
        }
        if n > cap || pos >= cap || (n < cap && pos != n) {
            return Err("replay buffer header is inconsistent".into());
        }
        r.f32s_into(&mut self.obs[..n * o])?;
        r.f32s_into(&mut self.act[..n * a])?;
        r.f32s_into(&mut self.rew[..n])?;
        r.f32s_into(&mut self.next_obs[..n * o])?;
        r.f32s_into(&mut self.done[..n])?;
        r.u32s_into(&mut self.task[..n])?;
        self.len = n;
        self.pos = pos;
        Ok(())
    }
}
