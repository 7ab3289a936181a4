//! 10⁴ seeded mutants of the training configuration TOML (the shipped
//! `assets/train/default.toml` and the defaults' own TOML), parsed by
//! `TrainConfig::from_toml_str`: no panic; every rejection names its key or line; every
//! accepted mutant validates, round-trips and is finite (harness: the env crate's
//! `tests/common/toml_fuzz.rs`).

#[path = "../../env/tests/common/toml_fuzz.rs"]
mod toml_fuzz;

use lunar_rl::{RlError, TrainConfig};

#[test]
fn ten_thousand_mutated_training_configs() {
    let shipped = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/train/default.toml"
    );
    let docs = vec![
        std::fs::read_to_string(shipped).expect("assets/train/default.toml"),
        TrainConfig::default().to_toml(),
    ];
    let t = toml_fuzz::run(
        12,
        10_000,
        &docs,
        TrainConfig::from_toml_str,
        TrainConfig::to_toml,
        |e| matches!(e, RlError::ConfigParse(_)),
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
