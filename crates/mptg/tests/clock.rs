//! The prior's clock: open loop is the paper's `τ = t mod T`; the touchdown clock holds at the
//! pre-landing point while airborne and runs on at touchdown.

use lunar_mptg::{ClockMode, MainPoints, PRE_LANDING_POINT, PriorClock};

const DT: f64 = 1e-3;

fn run(clock: &mut PriorClock, steps: usize, touching: bool) -> usize {
    (0..steps).filter(|_| clock.advance(DT, touching)).count()
}

#[test]
fn open_loop_is_time_mod_period() {
    let mp = MainPoints::default_a1();
    let mut c = PriorClock::new(ClockMode::OpenLoop, &mp);
    let n = (2.5 * mp.period / DT) as usize;
    let wraps = run(&mut c, n, false);
    assert_eq!(wraps, 2);
    assert_eq!(c.cycles(), 2);
    let t = n as f64 * DT;
    assert!(
        (c.tau() - t.rem_euclid(mp.period)).abs() < 1e-9,
        "{}",
        c.tau()
    );
    assert!((c.unwrapped() - t).abs() < 1e-9);
    assert!(!c.holding());
}

#[test]
fn touchdown_clock_holds_at_pre_landing_while_airborne() {
    let mp = MainPoints::default_a1();
    let hold = mp.points[PRE_LANDING_POINT].t;
    let mut c = PriorClock::new(ClockMode::Touchdown, &mp);
    // On the ground up to just before the hold point: runs like open loop.
    let before = ((hold - 0.1) / DT) as usize;
    run(&mut c, before, true);
    assert!((c.tau() - before as f64 * DT).abs() < 1e-9);
    // Airborne: reaches the hold point and stays there, however long the flight.
    run(&mut c, 3000, false);
    assert_eq!(c.tau(), hold);
    assert!(c.holding());
    assert_eq!(c.cycles(), 0);
    // Touchdown: runs on from the hold point.
    run(&mut c, 10, true);
    assert!((c.tau() - (hold + 10.0 * DT)).abs() < 1e-9);
    assert!(!c.holding());
    // Airborne after the hold point (a bounce in the landing): no second hold.
    run(&mut c, 100, false);
    assert!((c.tau() - (hold + 110.0 * DT)).abs() < 1e-9);
    // The cycle completes and the next one starts at 0.
    let rest = ((mp.period - c.tau()) / DT).ceil() as usize;
    assert_eq!(run(&mut c, rest, true), 1);
    assert_eq!(c.cycles(), 1);
    assert!(c.tau() < 2.0 * DT);
}

#[test]
fn touchdown_before_the_hold_point_is_not_advanced() {
    let mp = MainPoints::default_a1();
    let hold = mp.points[PRE_LANDING_POINT].t;
    let mut c = PriorClock::new(ClockMode::Touchdown, &mp);
    let steps = ((hold - 0.3) / DT) as usize;
    run(&mut c, steps / 2, false);
    run(&mut c, steps - steps / 2, true);
    assert!((c.tau() - steps as f64 * DT).abs() < 1e-9);
}

#[test]
fn reset_wraps_the_start_time() {
    let mp = MainPoints::default_a1();
    let mut c = PriorClock::new(ClockMode::Touchdown, &mp);
    c.reset(-0.05);
    assert!((c.tau() - (mp.period - 0.05)).abs() < 1e-12);
    assert!((c.phase() - c.tau() / mp.period).abs() < 1e-15);
    assert_eq!(c.cycles(), 0);
    assert_eq!(c.mode(), ClockMode::Touchdown);
    assert_eq!(
        ClockMode::default(),
        ClockMode::OpenLoop,
        "the paper's clock by default"
    );
}
