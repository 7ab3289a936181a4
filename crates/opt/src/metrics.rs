//! Open-loop jump metrics of an `f64` trace, per prior-clock cycle: apex height (largest trunk-origin
//! z in the cycle; the robot starts on flat ground at z = 0, so this is Table 2's apex height
//! above the surface left), forward distance (trunk x at the end minus at the start of the
//! cycle), airborne time (no foot force), largest |pitch|, and whether the robot fell
//! (more than one non-foot contact point, the paper's fall criterion).

use serde::Serialize;

use crate::objective::TraceRow;

/// One cycle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CycleMetrics {
    /// 1-based cycle index.
    pub cycle: usize,
    /// Largest trunk-origin height (m).
    pub apex_height: f64,
    /// Forward trunk travel over the cycle (m).
    pub distance: f64,
    /// Time with zero foot force (s).
    pub airborne: f64,
    /// Largest |pitch| (rad).
    pub max_abs_pitch: f64,
}

/// All cycles of a rollout.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OpenLoopMetrics {
    /// Per cycle.
    pub cycles: Vec<CycleMetrics>,
    /// Mean apex height (m).
    pub apex_mean: f64,
    /// Population std of the apex height (m).
    pub apex_std: f64,
    /// Mean distance (m).
    pub distance_mean: f64,
    /// Population std of the distance (m).
    pub distance_std: f64,
    /// More than one non-foot contact point at some step.
    pub fell: bool,
    /// Time of the first such step (s).
    pub fall_t: Option<f64>,
}

fn mean_std(xs: &[f64]) -> (f64, f64) {
    if xs.is_empty() {
        return (0.0, 0.0);
    }
    let n = xs.len() as f64;
    let m = xs.iter().sum::<f64>() / n;
    let v = xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / n;
    (m, v.sqrt())
}

impl OpenLoopMetrics {
    /// Metrics of `trace` (rows after each step, `dt` apart), one cycle per turn of the prior
    /// clock (a new cycle starts where τ wraps back); `x0` is the trunk x before the first
    /// step.
    pub fn from_trace(trace: &[TraceRow], dt: f64, x0: f64) -> Self {
        let mut cycles = Vec::new();
        let mut start_x = x0;
        let mut chunks: Vec<&[TraceRow]> = Vec::new();
        let mut begin = 0;
        for k in 1..trace.len() {
            if trace[k].tau < trace[k - 1].tau {
                chunks.push(&trace[begin..k]);
                begin = k;
            }
        }
        if begin < trace.len() {
            chunks.push(&trace[begin..]);
        }
        for (c, chunk) in chunks.into_iter().enumerate() {
            let apex_height = chunk.iter().map(|r| r.z).fold(f64::NEG_INFINITY, f64::max);
            let end_x = chunk.last().map_or(start_x, |r| r.x);
            cycles.push(CycleMetrics {
                cycle: c + 1,
                apex_height,
                distance: end_x - start_x,
                airborne: chunk.iter().filter(|r| r.foot_force <= 0.0).count() as f64 * dt,
                max_abs_pitch: chunk.iter().map(|r| r.pitch.abs()).fold(0.0, f64::max),
            });
            start_x = end_x;
        }
        let fall_t = trace.iter().find(|r| r.non_foot_contacts > 1).map(|r| r.t);
        let (apex_mean, apex_std) =
            mean_std(&cycles.iter().map(|c| c.apex_height).collect::<Vec<_>>());
        let (distance_mean, distance_std) =
            mean_std(&cycles.iter().map(|c| c.distance).collect::<Vec<_>>());
        Self {
            cycles,
            apex_mean,
            apex_std,
            distance_mean,
            distance_std,
            fell: fall_t.is_some(),
            fall_t,
        }
    }
}
