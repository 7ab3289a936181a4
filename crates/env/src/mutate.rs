//! Seeded line-level mutations of a TOML settings document, for robustness tests of the task
//! and training configuration loaders (a fuzzed input corpus): dropped or duplicated lines,
//! NaN / ±∞ / negative / absurd / wrongly typed values, unknown keys, truncation.
//!
//! Each mutation reports the key it touched and its 1-based line, so that a test can check
//! that a rejection names its culprit (the key, or the line for a TOML syntax error).

use rand::Rng;

/// What a mutation did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum TomlMutationKind {
    /// A `key = value` line or a `[table]` header was removed.
    DropLine,
    /// A line was repeated (a duplicate key or table).
    DuplicateLine,
    /// A value became `nan`, `inf`, `-inf`, `-1`, `0`, `1e300`, a string, an array or a bool.
    BadValue,
    /// A number was negated.
    NegateNumber,
    /// A number was scaled by 1e6 … 1e300.
    AbsurdNumber,
    /// A key was renamed to an unknown one.
    RenameKey,
    /// The document was cut at a random byte.
    Truncate,
}

impl TomlMutationKind {
    /// Every kind, in declaration order.
    pub const ALL: [TomlMutationKind; 7] = [
        TomlMutationKind::DropLine,
        TomlMutationKind::DuplicateLine,
        TomlMutationKind::BadValue,
        TomlMutationKind::NegateNumber,
        TomlMutationKind::AbsurdNumber,
        TomlMutationKind::RenameKey,
        TomlMutationKind::Truncate,
    ];
}

/// A mutated document.
#[derive(Clone, Debug, PartialEq)]
pub struct TomlMutation {
    /// The mutated text.
    pub text: String,
    /// What was done.
    pub kind: TomlMutationKind,
    /// The key (or table name) on the mutated line; empty for a blank or comment line.
    pub key: String,
    /// The enclosing table (the last `[table]` / `[[array]]` header above the line; empty at
    /// the top level).
    pub table: String,
    /// The 1-based line of the mutation.
    pub line: usize,
}

/// The key of a `key = value` line or the name of a `[table]` header (comments ignored).
fn key_of(line: &str) -> Option<String> {
    let t = line.trim();
    if let Some(h) = t.strip_prefix('[') {
        return Some(
            h.trim_start_matches('[')
                .split(']')
                .next()?
                .trim()
                .to_string(),
        );
    }
    let (k, _) = t.split_once('=')?;
    let k = k.trim().trim_matches('"');
    (!k.is_empty() && !k.starts_with('#')).then(|| k.to_string())
}

/// The header name of the last table opened at or above line `i`.
fn table_at(lines: &[&str], i: usize) -> String {
    lines[..=i.min(lines.len().saturating_sub(1))]
        .iter()
        .rev()
        .find(|l| l.trim_start().starts_with('['))
        .and_then(|l| key_of(l))
        .unwrap_or_default()
}

/// Lines carrying a key or header (the mutation targets).
fn keyed_lines(lines: &[&str]) -> Vec<usize> {
    (0..lines.len())
        .filter(|&i| key_of(lines[i]).is_some())
        .collect()
}

/// `line` with its value (after the first `=`, before any comment) replaced by `f(value)`.
fn with_value(line: &str, f: impl FnOnce(&str) -> Option<String>) -> Option<String> {
    let (k, rest) = line.split_once('=')?;
    let value = rest.split(" #").next()?.trim();
    Some(format!("{k}= {}", f(value)?))
}

fn scaled(value: &str, scale: f64) -> Option<String> {
    let x: f64 = value.parse().ok()?;
    Some(format!("{:e}", if x == 0.0 { scale } else { x * scale }))
}

/// One mutated line (`None`: the drawn kind does not apply to this line).
fn mutate_line<R: Rng + ?Sized>(line: &str, kind: TomlMutationKind, rng: &mut R) -> Option<String> {
    match kind {
        TomlMutationKind::BadValue => {
            let bad = [
                "nan", "inf", "-inf", "-1", "0", "1e300", "\"text\"", "[]", "true",
            ];
            let with = bad[rng.random_range(0..bad.len())];
            with_value(line, |_| Some(with.to_string()))
        }
        TomlMutationKind::NegateNumber => with_value(line, |v| scaled(v, -1.0)),
        TomlMutationKind::AbsurdNumber => {
            let scale = [1e6, 1e12, 1e300][rng.random_range(0..3)];
            with_value(line, |v| scaled(v, scale))
        }
        TomlMutationKind::RenameKey => {
            let k = key_of(line)?;
            Some(line.replacen(&k, &format!("{k}_unknown"), 1))
        }
        _ => None,
    }
}

/// One random mutation of `text` (`None` when the drawn kind found nothing to change).
pub fn mutate_toml<R: Rng + ?Sized>(text: &str, rng: &mut R) -> Option<TomlMutation> {
    let kind = TomlMutationKind::ALL[rng.random_range(0..TomlMutationKind::ALL.len())];
    mutate_toml_with(text, kind, rng)
}

/// One mutation of the given kind.
pub fn mutate_toml_with<R: Rng + ?Sized>(
    text: &str,
    kind: TomlMutationKind,
    rng: &mut R,
) -> Option<TomlMutation> {
    let lines: Vec<&str> = text.lines().collect();
    if kind == TomlMutationKind::Truncate {
        let mut cut = rng.random_range(0..text.len().max(1));
        while !text.is_char_boundary(cut) {
            cut -= 1;
        }
        let line = text[..cut].matches('\n').count();
        return Some(TomlMutation {
            text: text[..cut].to_string(),
            kind,
            key: lines.get(line).and_then(|l| key_of(l)).unwrap_or_default(),
            table: if lines.is_empty() {
                String::new()
            } else {
                table_at(&lines, line)
            },
            line: line + 1,
        });
    }
    let targets = keyed_lines(&lines);
    let i = *targets.get(rng.random_range(0..targets.len().max(1)))?;
    let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    match kind {
        TomlMutationKind::DropLine => {
            out.remove(i);
        }
        TomlMutationKind::DuplicateLine => out.insert(i, lines[i].to_string()),
        _ => out[i] = mutate_line(lines[i], kind, rng)?,
    }
    Some(TomlMutation {
        text: out.join("\n") + "\n",
        kind,
        key: key_of(lines[i]).unwrap_or_default(),
        table: table_at(&lines, i),
        line: i + 1,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    const DOC: &str = "a = 1.5 # comment\n[t]\nb = \"x\"\n";

    #[test]
    fn keys_and_values() {
        assert_eq!(key_of("a = 1.5 # c").as_deref(), Some("a"));
        assert_eq!(key_of("[sim.contact]").as_deref(), Some("sim.contact"));
        assert_eq!(key_of("# a = 1"), None);
        assert_eq!(
            with_value("a = 1.5 # c", |v| scaled(v, 2.0)).as_deref(),
            Some("a = 3e0")
        );
    }

    #[test]
    fn every_kind_mutates_and_is_deterministic() {
        for kind in TomlMutationKind::ALL {
            let m = (0..20)
                .find_map(|s| mutate_toml_with(DOC, kind, &mut ChaCha8Rng::seed_from_u64(s)))
                .unwrap_or_else(|| panic!("{kind:?} never applies"));
            assert_ne!(m.text, DOC, "{kind:?}");
            assert_eq!(m.kind, kind);
        }
    }
}
