//! The reward broken down by term: each `reward/<stage>/<term>` of a jump task's `info`
//! summed over the control steps of its own stage, for `rollout`'s per-term table and
//! `eval`'s per-term comparison of a policy with MPTG alone.

use std::collections::BTreeMap;

use lunar_env::Stage;

/// Sums of the reward terms over the steps added, and the steps per stage.
#[derive(Debug, Default, Clone)]
pub struct RewardTerms {
    /// Control steps per stage (takeoff, flight, landing, recovery).
    steps: [usize; 4],
    /// (term, sum) in `info` order; a term `reward/<stage>/<name>` counts only in its stage.
    sums: Vec<(&'static str, f64)>,
}

impl RewardTerms {
    /// Adds one control step taken in `stage` with the environment's `info`.
    pub fn add(&mut self, stage: Stage, info: &[(&'static str, f64)]) {
        self.steps[stage.index()] += 1;
        for &(k, v) in info.iter().filter(|(k, _)| k.starts_with("reward/")) {
            match self.sums.iter_mut().find(|(n, _)| *n == k) {
                Some(e) => e.1 += v,
                None => self.sums.push((k, v)),
            }
        }
    }

    /// Each term's sum divided by `episodes`: its share of the mean episode return (the
    /// terms add up to the return).
    pub fn per_episode(&self, episodes: usize) -> BTreeMap<String, f64> {
        let n = episodes.max(1) as f64;
        self.sums
            .iter()
            .map(|&(k, sum)| (k.to_string(), sum / n))
            .collect()
    }

    /// One line per term: its mean per control step of its own stage, and its sum.
    pub fn table(&self) -> String {
        let mut out = String::new();
        for &(k, sum) in &self.sums {
            let stage = Stage::ALL
                .iter()
                .find(|s| k.split('/').nth(1) == Some(s.name()));
            let n = stage.map_or(self.steps.iter().sum(), |s| self.steps[s.index()]);
            let mean = if n > 0 { sum / n as f64 } else { 0.0 };
            out += &format!("  {k:<26} {mean:>9.4} | {sum:>9.2}  ({n} steps)\n");
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn terms_count_in_their_own_stage_and_sum_to_the_return() {
        let mut t = RewardTerms::default();
        let info = [
            ("reward/takeoff/velocity", 0.5),
            ("reward/flight/height", 0.0),
            ("reward/contact", 0.0),
            ("other", 9.0),
        ];
        t.add(Stage::Takeoff, &info);
        t.add(Stage::Takeoff, &info);
        t.add(
            Stage::Flight,
            &[
                ("reward/takeoff/velocity", 0.0),
                ("reward/flight/height", 0.25),
                ("reward/contact", -1.0),
            ],
        );
        assert_eq!(t.steps, [2, 1, 0, 0]);
        let per = t.per_episode(2);
        assert_eq!(per["reward/takeoff/velocity"], 0.5);
        assert_eq!(per["reward/flight/height"], 0.125);
        assert_eq!(per["reward/contact"], -0.5);
        assert!(!per.contains_key("other"));
        let table = t.table();
        // mean per step of its own stage: 1.0 / 2 takeoff steps; contact over all 3 steps
        assert!(table.contains("0.5000 |      1.00  (2 steps)"), "{table}");
        assert!(table.contains("-0.3333 |     -1.00  (3 steps)"), "{table}");
    }
}
