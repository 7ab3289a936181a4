//! What the harness-tracing examples share: a committed plane run's settings.

use lunar_env::{JumpSettings, Task};
use lunar_mptg::MainPoints;
use std::path::Path;

/// The plane task as `run` trained it: its `config.toml`'s `[env]` merged onto the plane's
/// defaults, with the run's own `main_points.toml` (not validated: callers adjust first).
pub fn plane_run_settings(run: &Path) -> Result<JumpSettings, Box<dyn std::error::Error>> {
    let config: toml::Table = toml::from_str(&std::fs::read_to_string(run.join("config.toml"))?)?;
    let env_table = config
        .get("env")
        .and_then(|v| v.as_table())
        .cloned()
        .unwrap_or_default();
    let mut settings = JumpSettings::from_toml_table_for(&env_table, Task::Plane, "[env]")?;
    settings.main_points = MainPoints::from_toml_file(run.join("main_points.toml"))?;
    Ok(settings)
}
