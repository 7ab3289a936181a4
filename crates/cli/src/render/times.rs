//! The moments of a render: requested times checked and matched to the rollout's control
//! steps, or the default moments of the first jumps found in the rollout.
//!
//! A rollout is a list of frames, one per observed control step (the reset, then every step),
//! each with its episode time and the prior clock's `τ`. A requested time is shown at the
//! frame nearest to it (the control step, 20 ms by default, is the rollout's resolution); a
//! time past the episode's last frame is an error, never clamped.

use anyhow::{Result, bail};
use lunar_env::JumpRecord;
use lunar_mptg::MainPoints;

/// Main point (0-based) of the squat, the path's lowest point (3M-DRL Algorithm 1, point 2).
pub const SQUAT_POINT: usize = 1;
/// Jumps the default moments cover.
pub const DEFAULT_JUMPS: usize = 2;

/// One moment to draw: the frame shown and its label lines.
#[derive(Clone, Debug, PartialEq)]
pub struct Moment {
    /// Index into the rollout's frames.
    pub frame: usize,
    /// Label lines under the pose (e.g. `["apex", "1.62 s"]`).
    pub label: Vec<String>,
    /// A fill-in between the main moments, dropped by [`drop_crowded`] when it crowds another.
    pub fill: bool,
}

/// A fill-in moment whose trunk is nearer than this (m, about the A1 trunk's length) to
/// another moment's is left out of the default moments.
pub const CROWD_GAP: f64 = 0.3;

/// `moments` without the fill-ins whose trunk position (`trunk[i]`, world x–z, m) is within
/// `gap` of another kept moment's: main moments always stay, fill-ins in time order.
pub fn drop_crowded(moments: &[Moment], trunk: &[[f64; 2]], gap: f64) -> Vec<usize> {
    let near = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]) < gap;
    let mut keep: Vec<usize> = (0..moments.len()).filter(|&i| !moments[i].fill).collect();
    for i in (0..moments.len()).filter(|&i| moments[i].fill) {
        if !keep.iter().any(|&k| near(trunk[k], trunk[i])) {
            keep.push(i);
        }
    }
    keep.sort_unstable();
    keep
}

/// Parses `--times` (`t1,t2,...`, seconds): every entry finite, ≥ 0 and later than the one
/// before it; errors name the entry.
pub fn parse_times(text: &str) -> Result<Vec<f64>> {
    let mut out: Vec<f64> = Vec::new();
    for (i, field) in text.split(',').enumerate() {
        let field = field.trim();
        let Ok(t) = field.parse::<f64>() else {
            bail!("--times entry {} `{field}` is not a number", i + 1);
        };
        if !t.is_finite() {
            bail!("--times entry {} `{field}` is not finite", i + 1);
        }
        if t < 0.0 {
            bail!("--times entry {} ({t} s) is negative", i + 1);
        }
        if let Some(&prev) = out.last()
            && t <= prev
        {
            bail!(
                "--times must increase: entry {} ({t} s) is not after entry {} ({prev} s)",
                i + 1,
                i
            );
        }
        out.push(t);
    }
    Ok(out)
}

/// How the episode ended, for the error of a time past it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ending {
    /// The robot fell.
    Fall,
    /// The episode's time limit (or step cap).
    Limit,
    /// Stopped by the render after its last moment.
    Stopped,
    /// Ended after this many jumps, as `eval`'s episodes.
    Jumps(usize),
}

impl Ending {
    fn why(self) -> String {
        match self {
            Ending::Fall => "a fall".into(),
            Ending::Limit => "its time limit".into(),
            Ending::Stopped => "stopped after the last moment".into(),
            Ending::Jumps(n) => format!("{n} jumps, as eval's episodes"),
        }
    }

    /// A one-word name (the summary's `ending`).
    pub fn name(self) -> &'static str {
        match self {
            Ending::Fall => "fall",
            Ending::Limit => "time_limit",
            Ending::Stopped => "stopped",
            Ending::Jumps(_) => "jumps",
        }
    }
}

/// `f64` seconds with 2 decimals and a unit.
pub fn seconds(t: f64) -> String {
    format!("{t:.2} s")
}

/// The frame (index into `frame_t`, increasing episode times) nearest to each of `times`
/// (checked by [`parse_times`]). A time past the last frame is an error naming it and the
/// episode's end.
pub fn pick(frame_t: &[f64], times: &[f64], ending: Ending) -> Result<Vec<Moment>> {
    let Some(&last) = frame_t.last() else {
        bail!("the rollout has no frame");
    };
    let mut out = Vec::with_capacity(times.len());
    for &t in times {
        if t > last {
            bail!(
                "time {t} s is past the episode's end at {} ({})",
                seconds(last),
                ending.why()
            );
        }
        let k = frame_t.partition_point(|&f| f < t);
        let frame = if k > 0 && (k == frame_t.len() || t - frame_t[k - 1] <= frame_t[k] - t) {
            k - 1
        } else {
            k
        };
        out.push(Moment {
            frame,
            label: vec![seconds(frame_t[frame])],
            fill: false,
        });
    }
    Ok(out)
}

/// Whether the prior clock passed cycle time `at` (s) between two successive frames with
/// clock times `prev` and `now` (`τ` wraps from the period back to 0).
pub fn crossed(prev: f64, now: f64, at: f64) -> bool {
    if now >= prev {
        prev < at && at <= now
    } else {
        prev < at || at <= now
    }
}

/// The default moments, found in the rollout: for each of the first [`DEFAULT_JUMPS`] jumps
/// the squat (the prior passes main point 2), then from the episode's jump records `jumps` the
/// rise (halfway in time from liftoff to apex), the apex, the descent (halfway from apex to
/// touchdown: the legs reaching for the ground) and the touchdown, each at the first frame at
/// or after its time (a touchdown frame shows the contact). Rise and descent are
/// fill-ins (see [`drop_crowded`]). Liftoff itself is left out: it follows the squat by a few
/// control steps at the same place. `frame_t` and `frame_tau` are each
/// frame's episode time and clock `τ`.
pub fn default_moments(
    frame_t: &[f64],
    frame_tau: &[f64],
    points: &MainPoints,
    jumps: &[JumpRecord],
    ending: Ending,
) -> Result<Vec<Moment>> {
    let end = frame_t.last().copied().unwrap_or(0.0);
    if jumps.len() < DEFAULT_JUMPS {
        bail!(
            "the episode ended at {} ({}) after {} jump(s): the default moments need {DEFAULT_JUMPS}; \
             give --times within the episode",
            seconds(end),
            ending.why(),
            jumps.len()
        );
    }
    let Some(squat) = points.points.get(SQUAT_POINT).map(|p| p.t) else {
        bail!("the main points have no squat point: give --times");
    };
    let at = |t: f64| frame_t.partition_point(|&f| f < t).min(frame_t.len() - 1);
    let mut out = Vec::new();
    let mut after = f64::NEG_INFINITY;
    for j in jumps.iter().take(DEFAULT_JUMPS) {
        // the last frame before liftoff at which the prior passes the squat point
        let passing = (1..frame_t.len()).rev().find(|&k| {
            frame_t[k] > after
                && frame_t[k] <= j.liftoff_t
                && crossed(frame_tau[k - 1], frame_tau[k], squat)
        });
        if let Some(k) = passing {
            out.push((k, "squat", false));
        }
        out.push((at(0.5 * (j.liftoff_t + j.apex_t)), "rise", true));
        out.push((at(j.apex_t), "apex", false));
        out.push((at(0.5 * (j.apex_t + j.touchdown_t)), "descent", true));
        out.push((at(j.touchdown_t), "touchdown", false));
        after = j.touchdown_t;
    }
    Ok(out
        .into_iter()
        .map(|(frame, what, fill)| Moment {
            frame,
            label: vec![what.to_string(), seconds(frame_t[frame])],
            fill,
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_must_be_numbers_finite_non_negative_increasing() {
        assert_eq!(parse_times("0, 0.5,2").unwrap(), vec![0.0, 0.5, 2.0]);
        let err = |s: &str| parse_times(s).unwrap_err().to_string();
        assert!(err("0,x").contains("entry 2 `x`"), "{}", err("0,x"));
        assert!(err("0,inf").contains("not finite"));
        assert!(err("NaN").contains("not finite"));
        assert!(err("-0.1").contains("negative"));
        let e = err("0,2,1");
        assert!(
            e.contains("entry 3 (1 s)") && e.contains("entry 2 (2 s)"),
            "{e}"
        );
        assert!(err("1,1").contains("must increase"));
    }

    #[test]
    fn pick_takes_the_nearest_frame_and_refuses_past_the_end() {
        let t = [0.0, 0.02, 0.04, 0.06];
        let m = pick(&t, &[0.0, 0.029, 0.031, 0.06], Ending::Limit).unwrap();
        let frames: Vec<usize> = m.iter().map(|m| m.frame).collect();
        assert_eq!(frames, vec![0, 1, 2, 3]);
        assert_eq!(m[1].label, vec!["0.02 s".to_string()]);
        let e = pick(&t, &[0.0, 0.07], Ending::Fall)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("time 0.07 s") && e.contains("0.06 s") && e.contains("a fall"),
            "{e}"
        );
    }

    #[test]
    fn crowded_fill_ins_are_dropped_main_moments_kept() {
        let m = |fill| Moment {
            frame: 0,
            label: vec![],
            fill,
        };
        let moments = [m(false), m(true), m(false), m(true), m(false)];
        // fill-in 1 is 0.1 m from main 0; fill-in 3 is clear; main 4 sits on main 2
        let trunk = [[0.0, 0.0], [0.1, 0.0], [1.0, 1.0], [2.0, 1.0], [1.0, 1.05]];
        assert_eq!(drop_crowded(&moments, &trunk, CROWD_GAP), vec![0, 2, 3, 4]);
    }

    #[test]
    fn crossing_handles_the_wrap() {
        assert!(crossed(0.49, 0.51, 0.5));
        assert!(!crossed(0.5, 0.52, 0.5));
        assert!(crossed(2.95, 0.01, 0.0));
        assert!(crossed(2.95, 0.01, 2.96));
        assert!(!crossed(2.95, 0.01, 0.5));
    }
}
