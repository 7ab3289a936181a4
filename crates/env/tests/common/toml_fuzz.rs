//! The settings fuzz corpus: seeded mutations (`lunar_env::mutate_toml`) of valid TOML
//! documents, each parsed through the crate's public loading function under `catch_unwind`.
//! A case passes when the loader either returns an error naming the mutated key or a table on
//! its path (validation errors), or locating it by line (TOML syntax and type errors: the
//! parser names the line where the document stops making sense, e.g. the duplicate key that a
//! dropped `[table]` header creates further down), or settings that
//! validate, round-trip through their TOML form unchanged, and hold no NaN or infinity.
//! Shared by the env test `fuzz_settings.rs`, the rl test `fuzz_config.rs` and the rl example
//! `fuzz_long`.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::fmt::Display;
use std::panic::{AssertUnwindSafe, catch_unwind};

use lunar_env::{TomlMutation, mutate_toml};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Tallies of a corpus run.
#[derive(Clone, Debug, Default)]
pub struct Tally {
    /// Cases run.
    pub cases: usize,
    /// Mutants accepted (valid, round-tripping, finite).
    pub accepted: usize,
    /// Rejections: syntax/type errors (TOML parser) and validation errors.
    pub parse_errors: usize,
    /// Rejections by the settings' own validation.
    pub validation_errors: usize,
    /// Cases by mutation kind.
    pub kinds: BTreeMap<String, usize>,
    /// Panics (must be 0).
    pub panics: usize,
    /// Failures: (case, description) (must be empty).
    pub failures: Vec<(usize, String)>,
}

/// Whether an error message names the mutated key or a table on its path (`sim.contact` →
/// `sim` or `contact`), or, for a parse error, gives a line.
fn names(msg: &str, m: &TomlMutation, parse: bool) -> bool {
    let named = m
        .key
        .split('.')
        .chain(m.table.split('.'))
        .any(|k| !k.is_empty() && msg.contains(k));
    named || (parse && msg.contains("at line "))
}

/// Runs `n` cases (mutants; draws that find nothing to mutate are skipped) with master seed
/// `seed` over `docs`: `load` parses and validates,
/// `to_toml` serialises an accepted value, `is_parse_error` tells syntax errors apart.
pub fn run<T: PartialEq, E: Display>(
    seed: u64,
    n: usize,
    docs: &[String],
    load: impl Fn(&str) -> Result<T, E>,
    to_toml: impl Fn(&T) -> String,
    is_parse_error: impl Fn(&E) -> bool,
) -> Tally {
    let mut t = Tally::default();
    let mut next = 0;
    while t.cases < n {
        let case = next;
        next += 1;
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ (case as u64).wrapping_mul(0x9E37_79B9));
        let Some(m) = mutate_toml(&docs[case % docs.len()], &mut rng) else {
            continue;
        };
        t.cases += 1;
        *t.kinds.entry(format!("{:?}", m.kind)).or_default() += 1;
        let outcome = catch_unwind(AssertUnwindSafe(|| match load(&m.text) {
            Err(e) => Err((e.to_string(), is_parse_error(&e))),
            Ok(v) => {
                let text = to_toml(&v);
                let back = load(&text).map_err(|e| (format!("round trip: {e}"), false));
                Ok((back.map(|b| b == v), text))
            }
        }));
        match outcome {
            Err(_) => t.panics += 1,
            Ok(Err((msg, parse))) => {
                if parse {
                    t.parse_errors += 1;
                } else {
                    t.validation_errors += 1;
                }
                if !names(&msg, &m, parse) {
                    t.failures.push((
                        case,
                        format!(
                            "{:?} of `{}` in [{}] (line {}): `{msg}`",
                            m.kind, m.key, m.table, m.line
                        ),
                    ));
                }
            }
            Ok(Ok((Ok(true), text))) => {
                let non_finite = text
                    .split(|c: char| !(c.is_alphanumeric() || c == '-' || c == '+'))
                    .any(|w| matches!(w, "nan" | "inf" | "-inf" | "+inf" | "-nan"));
                if non_finite {
                    t.failures.push((
                        case,
                        format!("{:?} of `{}` accepted a non-finite value", m.kind, m.key),
                    ));
                } else {
                    t.accepted += 1;
                }
            }
            Ok(Ok((Ok(false), _))) => t.failures.push((
                case,
                format!(
                    "{:?} of `{}`: accepted but not round-tripping",
                    m.kind, m.key
                ),
            )),
            Ok(Ok((Err((why, _)), _))) => t.failures.push((
                case,
                format!("{:?} of `{}`: accepted, {why}", m.kind, m.key),
            )),
        }
    }
    t
}
