//! 10⁴ seeded mutants of jump-task settings TOML (see `common/toml_fuzz.rs`), parsed by
//! `JumpSettings::from_toml_str`: no panic; every rejection names its key or line; every
//! accepted mutant validates, round-trips and is finite.

mod common;

use lunar_env::{EnvError, JumpSettings, Task};

#[test]
fn ten_thousand_mutated_task_settings() {
    let docs = vec![
        JumpSettings::default().to_toml_string(),
        JumpSettings::for_task(Task::Platform).to_toml_string(),
    ];
    let t = common::toml_fuzz::run(
        12,
        10_000,
        &docs,
        |s| JumpSettings::from_toml_str(s, "fuzz"),
        JumpSettings::to_toml_string,
        |e| matches!(e, EnvError::Parse { .. }),
    );
    println!("{t:#?}");
    assert_eq!(t.panics, 0);
    assert!(
        t.failures.is_empty(),
        "{} failures, first: {:?}",
        t.failures.len(),
        &t.failures[..t.failures.len().min(8)]
    );
    assert!(t.cases == 10_000 && t.accepted > 100, "{t:?}");
}
