//! 10⁴ seeded URDF mutants (see `common/fuzz.rs`): no panic; every rejection names its culprit;
//! every accepted mutant passes the dynamics identities. The 10⁶-case run is the example
//! `fuzz_urdf` (output in `results/fuzz/`).

mod common;

use common::fuzz::{all_kinds_seen, run};

#[test]
fn ten_thousand_mutated_urdfs() {
    let t = run(12, 0, 10_000);
    println!("{t:#?}");
    assert_eq!(t.panics, 0, "panics");
    assert!(
        t.failures.is_empty(),
        "{} failures, first: {:?}",
        t.failures.len(),
        &t.failures[..t.failures.len().min(5)]
    );
    assert_eq!(t.cases, 10_000);
    assert!(all_kinds_seen(&t), "{:?}", t.kinds);
    // the corpus exercises both outcomes
    assert!(
        t.accepted > 500 && t.errors.values().sum::<usize>() > 1_000,
        "{t:?}"
    );
}
