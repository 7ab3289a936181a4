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
