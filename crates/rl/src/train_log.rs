//! The training log `log.csv` (`step,task,key,value`, one scalar per row): the one reader,
//! used by resume (the best policy's scores), `eval`'s curves and `reproduce`'s tables.
//!
//! Read with the `csv` crate: a row with another number of fields, or a step, task or value
//! that does not parse, is an error naming the file and the line (never skipped, so a
//! truncated or hand-edited log cannot pass unseen).

use std::path::Path;

use serde::Deserialize;

use crate::error::RlError;

/// One row of `log.csv`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub struct LogRow {
    /// Environment steps done when the value was logged.
    pub step: u64,
    /// Task index (0 for single-task runs).
    pub task: usize,
    /// Scalar name (`charts/episode_return`, `charts/eval_return`, `losses/…`).
    pub key: String,
    /// The value (may be NaN).
    pub value: f64,
}

/// The rows of a log's text; `origin` names it in errors.
pub fn parse_log(text: &str, origin: &str) -> Result<Vec<LogRow>, RlError> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .from_reader(text.as_bytes());
    let bad = |line: u64, reason: String| RlError::Log {
        path: origin.to_string(),
        line,
        reason,
    };
    let header = reader.headers().map_err(|e| bad(1, e.to_string()))?.clone();
    if header.iter().collect::<Vec<_>>() != ["step", "task", "key", "value"] {
        return Err(bad(
            1,
            format!(
                "header `{}`, expected `step,task,key,value`",
                header.as_slice()
            ),
        ));
    }
    let mut rows = Vec::new();
    for r in reader.deserialize::<LogRow>() {
        rows.push(r.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            bad(line, e.to_string())
        })?);
    }
    Ok(rows)
}

/// The rows of the log at `path` (an empty file has none).
pub fn read_log(path: &Path) -> Result<Vec<LogRow>, RlError> {
    let text = std::fs::read_to_string(path).map_err(|e| RlError::io(path, e))?;
    if text.is_empty() {
        return Ok(Vec::new());
    }
    parse_log(&text, &path.display().to_string())
}

/// Per task, the `(step, value)` points of `key` in log order.
pub fn series(rows: &[LogRow], key: &str) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    for r in rows.iter().filter(|r| r.key == key) {
        if out.len() <= r.task {
            out.resize(r.task + 1, Vec::new());
        }
        out[r.task].push((r.step as f64, r.value));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const LOG: &str = "step,task,key,value\n10,0,charts/eval_return,-3.5\n10,1,charts/eval_return,NaN\n20,0,charts/episode_return,1e2\n20,0,charts/eval_return,-1\n";

    #[test]
    fn rows_and_series() {
        let rows = parse_log(LOG, "log.csv").unwrap();
        assert_eq!(rows.len(), 4);
        assert!(rows[1].value.is_nan());
        let s = series(&rows, "charts/eval_return");
        assert_eq!(s[0], vec![(10.0, -3.5), (20.0, -1.0)]);
        assert_eq!(s[1].len(), 1);
        assert_eq!(
            series(&rows, "charts/episode_return")[0],
            vec![(20.0, 100.0)]
        );
    }

    /// Both former readers' cases: a short row (one skipped it, one refused it) and a value
    /// that does not parse are errors naming the file and the line.
    #[test]
    fn bad_rows_are_errors_naming_the_line() {
        for (text, line) in [
            ("step,task,key,value\n10,0,a,1\n20,0,a\n", 3),
            ("step,task,key,value\n10,0,a,1\n20,0,a,x\n", 3),
            ("step,task,key,value\n-1,0,a,1\n", 2),
            ("step,task,key,value\n10,0,a,1,2\n", 2),
        ] {
            let e = parse_log(text, "run/log.csv").unwrap_err().to_string();
            assert!(
                e.contains("run/log.csv") && e.contains(&format!("line {line}")),
                "{text:?}: {e}"
            );
        }
        let e = parse_log("a,b\n1,2\n", "log.csv").unwrap_err().to_string();
        assert!(e.contains("header"), "{e}");
    }
}
