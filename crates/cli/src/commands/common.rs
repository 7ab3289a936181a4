//! Helpers shared by several subcommands.

use std::path::Path;

use anyhow::{Context, Result};
use lunar_model::{BaseKind, Model};

/// Our A1 (assets/a1/a1.urdf), compiled into the binary so every command runs from any
/// directory on its defaults.
pub const A1_URDF: &str = include_str!("../../../../assets/a1/a1.urdf");

/// The robot for a simulation command: `urdf` when given, else our bundled A1; floating base.
/// Loader warnings (e.g. a collision mesh that could not be read) go to stderr.
pub fn robot(urdf: Option<&Path>) -> Result<Model<f64>> {
    let loaded = match urdf {
        Some(p) => Model::from_urdf_file(p, BaseKind::Floating)
            .with_context(|| format!("cannot load URDF {}", p.display()))?,
        None => Model::from_urdf_str(A1_URDF, BaseKind::Floating).context("bundled A1 URDF")?,
    };
    for w in &loaded.warnings {
        eprintln!("warning: {w}");
    }
    Ok(loaded.model)
}

/// Creates `dir` (and parents), naming it in the error.
pub fn create_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create directory {}", dir.display()))
}

/// Refuses to write into `dir` when it holds committed results: files git tracks, unless
/// `overwrite`. A directory not yet created, or outside a git checkout (or without git), is free.
/// The error names the directory and a tracked file in it.
pub fn refuse_tracked_dir(dir: &Path, overwrite: bool) -> Result<()> {
    match (overwrite, dir.is_dir()) {
        (false, true) => refuse(dir, tracked_in(dir, ".".as_ref())),
        _ => Ok(()),
    }
}

/// Refuses to write `file` when git tracks it, or when it is a new file in a directory holding
/// tracked files other than the repository's top level, unless `overwrite`.
pub fn refuse_tracked_file(file: &Path, overwrite: bool) -> Result<()> {
    let dir = match file.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if overwrite || !dir.is_dir() {
        return Ok(());
    }
    let name = file.file_name().unwrap_or(file.as_os_str());
    if let Some(f) = tracked_in(dir, name) {
        return refuse(file, Some(f));
    }
    let top = git_first_line(dir, &["rev-parse".as_ref(), "--show-toplevel".as_ref()]);
    let at_top = match (
        top.map(|t| Path::new(&t).canonicalize()),
        dir.canonicalize(),
    ) {
        (Some(Ok(t)), Ok(d)) => t == d,
        _ => false,
    };
    if at_top {
        return Ok(());
    }
    refuse(file, tracked_in(dir, ".".as_ref()))
}

/// The error for writing `path`, where git tracks `file`.
fn refuse(path: &Path, file: Option<String>) -> Result<()> {
    match file {
        Some(file) => anyhow::bail!(
            "refusing to write {}: committed results are read-only (git tracks {file}); \
             write elsewhere with --out (e.g. under runs/), or pass --overwrite to replace them",
            path.display()
        ),
        None => Ok(()),
    }
}

/// The first file git tracks at `name` in `dir` (a file, or a folder: `.` for `dir` itself),
/// as a path from `dir`'s parent view; none outside a checkout.
fn tracked_in(dir: &Path, name: &std::ffi::OsStr) -> Option<String> {
    let ls = [std::ffi::OsStr::new("ls-files"), "--".as_ref(), name];
    git_first_line(dir, &ls).map(|f| dir.join(f).display().to_string())
}
/// The first line of `git -C dir ARGS`'s output; none on failure or empty output.
fn git_first_line(dir: &Path, args: &[&std::ffi::OsStr]) -> Option<String> {
    let out = std::process::Command::new("git")
        .arg("-C")
        .arg(dir)
        .args(args)
        .stderr(std::process::Stdio::null())
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines()
        .next()
        .filter(|l| !l.is_empty())
        .map(str::to_string)
}
