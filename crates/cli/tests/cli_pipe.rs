//! `lunar-leap … | head`: a command whose stdout is closed ends quietly (killed by SIGPIPE, as
//! any Unix tool), never with a panic in `println!`.

#![cfg(unix)]

mod common;

use std::os::unix::process::ExitStatusExt;
use std::process::Command;

/// SIGPIPE's number on Linux and the BSDs.
const SIGPIPE: i32 = 13;

#[test]
fn closed_stdout_is_no_panic() {
    // the read end is closed before the child starts: its first write meets a broken pipe
    let (reader, writer) = std::io::pipe().expect("a pipe");
    drop(reader);
    let a1 = common::repo("assets/a1/a1.urdf");
    let out = Command::new(env!("CARGO_BIN_EXE_lunar-leap"))
        .args(["model", "inspect", a1.to_str().unwrap()])
        .stdout(writer)
        .output()
        .expect("the binary runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "panicked: {err}");
    assert_eq!(
        out.status.signal(),
        Some(SIGPIPE),
        "{:?}: {err}",
        out.status
    );
}
