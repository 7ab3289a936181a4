//! Helpers shared by the CLI end-to-end tests.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

/// A path in the repository.
pub fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
}

/// Runs the `lunar-leap` binary with `args`.
pub fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lunar-leap"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Exit code `code` (1: our error, 2: clap usage error), no panic, stderr names `culprit`.
pub fn assert_exit_naming(out: &Output, code: i32, culprit: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(code),
        "want exit {code}, stderr: {err}"
    );
    assert!(!err.contains("panicked"), "panicked: {err}");
    assert!(
        err.contains(culprit),
        "stderr should name `{culprit}`: {err}"
    );
}

/// The command fails cleanly: exit code 1 (not a panic's 101), and stderr names `culprit`.
pub fn assert_fails_naming(out: &Output, culprit: &str) {
    assert_exit_naming(out, 1, culprit);
}
