//! One test per reward term: each exponential term equals `w·exp(−α·u)` with the documented
//! error `u` and is maximal (= w) at zero error; the takeoff core is the paper's linear
//! `w·(v_z + v_x)/s_v`; only the active stage's terms are non-zero.

use lunar_env::reward::{GENERIC_TERMS, MULTISTAGE_TERMS};
use lunar_env::{
    GenericReward, MultistageReward, Reward, RewardContext, RewardSettings, RobotState, Stage,
};

const G: f64 = 1.633;
const WEIGHT: f64 = 12.458 * G;
const STAND: f64 = 0.27;

/// A context with zero error in every term of `stage` (see `zero_error_state`).
struct Case {
    state: RobotState,
    prior: [f64; 12],
    stage: Stage,
    power: f64,
    peak: f64,
    nontactile: usize,
    fell: bool,
}

impl Case {
    fn new(stage: Stage) -> Self {
        let s = RewardSettings::default();
        let mut state = RobotState::default();
        // Zero errors: at the target apex in flight, feet on the ground (landing impact).
        state.pos[2] = s.target_apex;
        state.foot_contact = [true; 4];
        Self {
            state,
            prior: [0.0; 12],
            stage,
            power: 0.0,
            peak: WEIGHT,
            nontactile: 0,
            fell: false,
        }
    }

    fn ctx(&self) -> RewardContext<'_> {
        RewardContext {
            state: &self.state,
            stage: self.stage,
            prior: &self.prior,
            power: self.power,
            peak_foot_force: self.peak,
            nontactile_contacts: self.nontactile,
            fell: self.fell,
            ground_left: 0.0,
            stand_height: STAND,
            weight: WEIGHT,
            gravity: G,
            period_scale: 1.0,
        }
    }

    fn eval(&self) -> (f64, [f64; MULTISTAGE_TERMS.len()]) {
        let r = MultistageReward::default();
        let mut out = [f64::NAN; MULTISTAGE_TERMS.len()];
        let total = r.compute(&self.ctx(), &mut out);
        (total, out)
    }
}

fn index(name: &str) -> usize {
    MULTISTAGE_TERMS.iter().position(|n| *n == name).unwrap()
}

/// Checks term `name`: at zero error it is its weight `w`; after `perturb` it is
/// `w·exp(−α·u)` with `u` as given; every other stage's terms stay 0.
fn check_term(stage: Stage, name: &str, w: f64, perturb: impl Fn(&mut Case), u: f64) {
    let alpha = RewardSettings::default().alpha;
    let k = index(name);
    let base = Case::new(stage);
    let (_, out) = base.eval();
    assert!(
        (out[k] - w).abs() < 1e-12,
        "{name} at zero error: {}",
        out[k]
    );
    let mut c = Case::new(stage);
    perturb(&mut c);
    let (total, out) = c.eval();
    let want = w * (-alpha * u).exp();
    assert!((out[k] - want).abs() < 1e-9, "{name}: {} vs {want}", out[k]);
    assert!(out[k] < w, "{name} must drop with the error");
    for (i, v) in out.iter().enumerate() {
        if i / 3 != stage.index() {
            assert_eq!(*v, 0.0, "{} active outside its stage", MULTISTAGE_TERMS[i]);
        }
    }
    assert!((total - out.iter().sum::<f64>()).abs() < 1e-12);
}

const W: (f64, f64, f64) = (0.6, 0.3, 0.1);
/// Take-off and flight weights (`StageWeights::jumping`).
const WJ: (f64, f64, f64) = (3.0, 0.3, 0.1);

/// The regression test of "the reward pays more for lower hops": the takeoff core term is
/// the paper's linear `(v_z + v_x)/s_v`, so a faster push always earns more, without bound.
#[test]
fn takeoff_velocity_core_is_linear() {
    let k = index("reward/takeoff/velocity");
    let s = RewardSettings::default().scales.velocity;
    let mut last = f64::NEG_INFINITY;
    for (vz, vx) in [(-0.2, 0.0), (0.0, 0.0), (1.0, 0.2), (2.4, 0.9), (3.0, 1.0)] {
        let mut c = Case::new(Stage::Takeoff);
        c.state.lin_vel = [vx, 0.0, vz];
        let (total, out) = c.eval();
        assert!((out[k] - WJ.0 * (vz + vx) / s).abs() < 1e-12, "{vz} {vx}");
        assert!(out[k] > last, "must grow with the take-off speed");
        last = out[k];
        for (i, v) in out.iter().enumerate() {
            if i / 3 != 0 && i != index("reward/contact") {
                assert_eq!(*v, 0.0, "{} active outside takeoff", MULTISTAGE_TERMS[i]);
            }
        }
        assert!((total - out.iter().sum::<f64>()).abs() < 1e-12);
    }
}

#[test]
fn takeoff_attitude_important() {
    // |roll| + |pitch| = 0.1 + 0.05 rad, scale 0.2 → u = 0.75.
    check_term(
        Stage::Takeoff,
        "reward/takeoff/attitude",
        W.1,
        |c| c.state.rpy = [0.1, -0.05, 1.0],
        0.75,
    );
}

#[test]
fn takeoff_energy_marginal() {
    check_term(
        Stage::Takeoff,
        "reward/takeoff/energy",
        W.2,
        |c| c.power = 40.0,
        0.4,
    );
}

#[test]
fn flight_height_core() {
    // 0.3 m below the target apex, scale 0.5 m → u = 0.6.
    check_term(
        Stage::Flight,
        "reward/flight/height",
        WJ.0,
        |c| c.state.pos[2] -= 0.3,
        0.6,
    );
}

/// The flight height term stays informative over a lunar jump's range: every 10 cm of apex
/// between 0.5 m and 2 m changes it by more than 1 %.
#[test]
fn flight_height_core_is_informative_from_half_a_metre_to_two() {
    let k = index("reward/flight/height");
    let at = |h: f64| {
        let mut c = Case::new(Stage::Flight);
        c.state.pos[2] = h;
        c.eval().1[k]
    };
    for i in 5..20 {
        let h = 0.1 * i as f64;
        assert!(
            at(h + 0.1) > 1.01 * at(h),
            "{h}: {} vs {}",
            at(h + 0.1),
            at(h)
        );
    }
}

#[test]
fn flight_attitude_important() {
    check_term(
        Stage::Flight,
        "reward/flight/attitude",
        W.1,
        |c| c.state.rpy[1] = 0.2,
        1.0,
    );
}

#[test]
fn flight_tracking_marginal() {
    // Two joints 0.1 rad off the prior: Σ = 0.02 rad², scale 0.1 → u = 0.2.
    check_term(
        Stage::Flight,
        "reward/flight/tracking",
        W.2,
        |c| {
            c.state.q[1] = 0.1;
            c.prior[2] = -0.1;
        },
        0.2,
    );
}

#[test]
fn landing_attitude_core() {
    check_term(
        Stage::Landing,
        "reward/landing/attitude",
        W.0,
        |c| c.state.rpy[0] = -0.15,
        0.75,
    );
}

#[test]
fn landing_impact_important() {
    // Peak 21 body weights → u = (21 − 1)/20 = 1; up to 1 body weight is no impact.
    check_term(
        Stage::Landing,
        "reward/landing/impact",
        W.1,
        |c| c.peak = 21.0 * WEIGHT,
        1.0,
    );
    let mut c = Case::new(Stage::Landing);
    c.peak = 0.5 * WEIGHT;
    assert!((c.eval().1[index("reward/landing/impact")] - W.1).abs() < 1e-12);
}

/// The regression test of "the landing-impact term is 0 at every real touchdown and pays
/// fully only in the air": a real lunar landing (12–22 body weights) earns a sizeable
/// share, and the air before touchdown earns nothing.
#[test]
fn landing_impact_pays_at_real_landings_not_in_the_air() {
    let k = index("reward/landing/impact");
    for bw in [12.0, 22.0] {
        let mut c = Case::new(Stage::Landing);
        c.peak = bw * WEIGHT;
        let v = c.eval().1[k];
        assert!(v > 0.5 * W.1, "{bw} body weights: {v}");
    }
    let mut air = Case::new(Stage::Landing);
    air.state.foot_contact = [false; 4];
    air.peak = 0.0;
    assert_eq!(air.eval().1[k], 0.0);
}

#[test]
fn landing_energy_marginal() {
    check_term(
        Stage::Landing,
        "reward/landing/energy",
        W.2,
        |c| c.power = 10.0,
        0.1,
    );
}

#[test]
fn recovery_descent_core() {
    // Sinking at 0.3 m/s, scale 1 → u = 0.3 (rising counts the same).
    check_term(
        Stage::Recovery,
        "reward/recovery/descent",
        W.0,
        |c| c.state.lin_vel[2] = -0.3,
        0.3,
    );
}

#[test]
fn recovery_attitude_important() {
    check_term(
        Stage::Recovery,
        "reward/recovery/attitude",
        W.1,
        |c| c.state.rpy = [0.05, 0.05, 0.0],
        0.5,
    );
}

#[test]
fn recovery_energy_marginal() {
    check_term(
        Stage::Recovery,
        "reward/recovery/energy",
        W.2,
        |c| c.power = 100.0,
        1.0,
    );
}

/// The regression test of "the −100 non-foot-contact penalty fires at one contact while
/// termination needs more than one": the penalty follows the fall (the env's rule), not the
/// bare contact count.
#[test]
fn contact_penalty_fires_with_the_fall_not_at_one_contact() {
    let k = index("reward/contact");
    for stage in Stage::ALL {
        let mut c = Case::new(stage);
        let (clean, out) = c.eval();
        assert_eq!(out[k], 0.0);
        c.nontactile = 1;
        let (one, out) = c.eval();
        assert_eq!(out[k], 0.0, "one contact is not a fall");
        assert_eq!(one, clean);
        c.nontactile = 2;
        c.fell = true;
        let (hit, out) = c.eval();
        assert_eq!(out[k], -100.0);
        assert!((hit - (clean - 100.0)).abs() < 1e-12);
    }
}

#[test]
fn weights_come_from_toml() {
    let text = "[flight]\ncore = 2.0\nimportant = 0.0\nmarginal = 0.0\n";
    let s: RewardSettings = toml::from_str(text).unwrap();
    s.validate().unwrap();
    let r = MultistageReward { settings: s };
    let c = Case::new(Stage::Flight);
    let mut out = [0.0; MULTISTAGE_TERMS.len()];
    let total = r.compute(&c.ctx(), &mut out);
    assert_eq!(total, 2.0);
    assert_eq!(
        RewardSettings::default().takeoff,
        lunar_env::StageWeights::jumping()
    );
    let bad: RewardSettings = toml::from_str("[landing]\ncore = -1.0\n").unwrap();
    assert!(
        bad.validate()
            .unwrap_err()
            .to_string()
            .contains("reward.landing.core")
    );
    assert!(toml::from_str::<RewardSettings>("[flight]\ncore_weight = 1.0\n").is_err());
}

#[test]
fn generic_speed_term() {
    let r = GenericReward::default();
    let mut c = Case::new(Stage::Flight);
    c.state.lin_vel[0] = 0.7;
    let mut out = [0.0; 2];
    let total = r.compute(&c.ctx(), &mut out);
    assert_eq!(GENERIC_TERMS[0], "reward/speed");
    assert!((out[0] - 0.7).abs() < 1e-12);
    assert!((total - 0.7).abs() < 1e-12);
}

#[test]
fn generic_energy_term() {
    let r = GenericReward::default();
    let mut c = Case::new(Stage::Landing);
    c.power = 200.0;
    c.nontactile = 5; // no contact penalty in the generic reward
    let mut out = [0.0; 2];
    let total = r.compute(&c.ctx(), &mut out);
    assert!((out[1] + 1.0).abs() < 1e-12, "{}", out[1]);
    assert!((total + 1.0).abs() < 1e-12);
    // Stage-independent.
    let mut c2 = Case::new(Stage::Takeoff);
    c2.power = 200.0;
    c2.state.lin_vel = c.state.lin_vel;
    let mut out2 = [0.0; 2];
    assert_eq!(r.compute(&c2.ctx(), &mut out2), total);
}

/// The rebound penalty (our addition): off by default; when set, it fires in a recovery period
/// that ends with every foot off the ground, and nowhere else (not in flight, not with one
/// foot down).
#[test]
fn rebound_penalty_fires_only_airborne_in_recovery() {
    let k = index("reward/rebound");
    let settings = RewardSettings {
        rebound_penalty: -2.0,
        ..RewardSettings::default()
    };
    let r = MultistageReward { settings };
    let eval = |c: &Case| {
        let mut out = [f64::NAN; MULTISTAGE_TERMS.len()];
        let total = r.compute(&c.ctx(), &mut out);
        (total, out)
    };
    for stage in Stage::ALL {
        let mut c = Case::new(stage);
        let (down, out) = eval(&c);
        assert_eq!(out[k], 0.0, "{stage}: feet down");
        c.state.foot_contact = [false, false, true, false];
        assert_eq!(eval(&c).1[k], 0.0, "{stage}: one foot down is no rebound");
        c.state.foot_contact = [false; 4];
        let (up, out) = eval(&c);
        if stage == Stage::Recovery {
            assert_eq!(out[k], -2.0);
            assert!((up - out.iter().sum::<f64>()).abs() < 1e-12);
            assert!(up < down);
        } else {
            assert_eq!(out[k], 0.0, "{stage}: airborne outside recovery");
        }
    }
    // Off by default: the same airborne recovery period earns nothing extra.
    let mut c = Case::new(Stage::Recovery);
    c.state.foot_contact = [false; 4];
    assert_eq!(c.eval().1[k], 0.0);
}

/// A positive rebound "penalty" or a NaN is refused by name; the default is not written out, so
/// a settings file without the key writes as before.
#[test]
fn rebound_penalty_is_validated_and_default_is_not_written() {
    for bad in [0.5, f64::NAN, f64::NEG_INFINITY] {
        let s = RewardSettings {
            rebound_penalty: bad,
            ..RewardSettings::default()
        };
        let err = s.validate().unwrap_err().to_string();
        assert!(err.contains("reward.rebound_penalty"), "{err}");
    }
    let text = toml::to_string(&RewardSettings::default()).unwrap();
    assert!(!text.contains("rebound_penalty"), "{text}");
    let s: RewardSettings = toml::from_str("rebound_penalty = -1.5\n").unwrap();
    s.validate().unwrap();
    assert_eq!(s.rebound_penalty, -1.5);
    let back: RewardSettings = toml::from_str(&toml::to_string(&s).unwrap()).unwrap();
    assert_eq!(back, s);
}
