//! [`SimSettings`]: every tunable number of the simulator, with documented defaults.
//!
//! Settings are plain data (serde, TOML-friendly). Algorithms read them; they contain no
//! constants of their own beyond the ones documented here. `validate()` checks every field and
//! names the first bad one by its TOML path (e.g. `contact.stiffness`).
//!
//! ```toml
//! gravity = "mars"          # or a number in m/s², e.g. gravity = 2.5
//! dt = 0.001
//! integrator = "implicit_damping"
//! [contact]
//! stiffness = 1.0e5
//! ```

use serde::{Deserialize, Serialize};

use crate::error::SimError;

/// Named gravity presets (surface gravity, m/s²).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GravityPreset {
    /// The Moon, 1.633 m/s² (the paper's setting). Alias `lunar`.
    #[serde(alias = "lunar")]
    Moon,
    /// Earth, 9.81 m/s².
    Earth,
    /// Mars, 3.721 m/s².
    Mars,
    /// Ceres, 0.28 m/s².
    Ceres,
}

impl GravityPreset {
    /// Magnitude in m/s².
    pub fn magnitude(self) -> f64 {
        match self {
            GravityPreset::Moon => lunar_model::LUNAR_GRAVITY,
            GravityPreset::Earth => 9.81,
            GravityPreset::Mars => 3.721,
            GravityPreset::Ceres => 0.28,
        }
    }
}

/// Gravity: a preset name or any magnitude (m/s², pointing along −z).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Gravity {
    /// `gravity = "earth"`.
    Preset(GravityPreset),
    /// `gravity = 2.5` (m/s², ≥ 0; 0 is weightlessness).
    Value(f64),
}

impl Default for Gravity {
    fn default() -> Self {
        Gravity::Preset(GravityPreset::Moon)
    }
}

impl Gravity {
    /// Magnitude in m/s² (the world gravity vector is `(0, 0, −magnitude)`).
    pub fn magnitude(self) -> f64 {
        match self {
            Gravity::Preset(p) => p.magnitude(),
            Gravity::Value(g) => g,
        }
    }
}

/// Time integrator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// Symplectic (semi-implicit) Euler: `a = ABA(q, v, τ, f_ext)`, `v⁺ = v + dt·a`,
    /// `q⁺ = q ⊕ dt·v⁺`. All forces explicit. Cheapest; stable as long as every stiffness and
    /// damping in the system satisfies `ω·dt < 2` / `c·dt/m < 2` for the lightest body it acts
    /// on. Regularised friction is the binding limit: its slope `μ·f_n/ε` acts as a viscous
    /// damper on the foot (effective mass ~0.1 kg on the A1), so at 1 ms it needs a large
    /// `friction_velocity`.
    SemiImplicitEuler,
    /// Linearly implicit Euler (MuJoCo `implicit`-style): the velocity derivatives of the PD
    /// damping, joint damping, soft-limit dampers and the contact forces (normal damping and
    /// the friction slope), and the position derivatives of PD, soft limits and contact
    /// springs (scaled by `dt`) enter the iteration matrix
    /// `A = M + dt·D + dt²·K` (`M` from CRBA; sparse LTL factorisation along the tree):
    /// `A·Δv = dt·(τ + Jᵀf − h(q, v) − dt·K·v)`, `v⁺ = v + Δv`, `q⁺ = q ⊕ dt·v⁺`.
    /// Stable with stiff contact, small friction regularisation and PD at 2–5 ms.
    #[default]
    ImplicitDamping,
}

/// Compliant contact parameters (see [`crate::contact`] for the law and how to choose them).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactSettings {
    /// Normal stiffness `k` (N/m) per contact point. Default 1.0e5 N/m: static penetration
    /// 0.05 mm per A1 foot on the Moon (0.3 mm on Earth), peak ≈ 1 mm in the 0.5 m drop; matches
    /// PyBullet's (near-rigid) contact best (0.16 mm RMS); see
    /// [`crate::contact::stiffness_for_penetration`].
    pub stiffness: f64,
    /// Hunt–Crossley damping `λ` (N·s/m²): `f_n = k·δ + λ·δ·δ̇`. Default 1.7e5 N·s/m²:
    /// `λ = 3k(1 − e)/(2v⁻)` with restitution `e = 0` at the 0.87 m/s impact speed of the 0.5 m
    /// drop (PyBullet's contacts are inelastic); see
    /// [`crate::contact::hunt_crossley_damping_from_restitution`].
    pub damping: f64,
    /// Coulomb friction coefficient μ (terrain–robot pair). Default 0.8.
    pub friction: f64,
    /// Friction regularisation velocity ε (m/s): `f_t = −μ f_n v_t / √(|v_t|² + ε²)`.
    /// Default 1e-3 m/s (needs the implicit integrator; see [`Integrator`]).
    pub friction_velocity: f64,
    /// Contact points are generated for signed distances below this margin (m, ≥ 0); the force
    /// is still zero until penetration. Default 0 (a positive value only widens the broad phase).
    pub margin: f64,
    /// Points sampled on each rim of a cylinder collision (≥ 3). Default 8: the deepest-point
    /// error on a flat rim is `r·(1 − cos(π/8)) ≈ 0.076·r`.
    pub cylinder_rim_points: usize,
}

impl Default for ContactSettings {
    fn default() -> Self {
        ContactSettings {
            stiffness: 1.0e5,
            damping: 1.7e5,
            friction: 0.8,
            friction_velocity: 1e-3,
            margin: 0.0,
            cylinder_rim_points: 8,
        }
    }
}

/// PD gains for joints whose name matches `joint` (exact, or `*suffix` / `prefix*`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointGains {
    /// Joint-name pattern: exact name, `*suffix`, or `prefix*`.
    pub joint: String,
    /// Proportional gain (N·m/rad or N/m), ≥ 0.
    pub kp: f64,
    /// Derivative gain (N·m·s/rad or N·s/m), ≥ 0.
    pub kd: f64,
}

/// Actuation: PD gains, soft joint limits, joint friction regularisation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ActuationSettings {
    /// Default proportional gain for every joint (N·m/rad). Default 100 (the drop protocol).
    pub kp: f64,
    /// Default derivative gain (N·m·s/rad). Default 2.
    pub kd: f64,
    /// Per-joint overrides, first match wins. Default: `*_hip_joint` kd 1 (the drop protocol's
    /// kd = (1, 2, 2) for hip, thigh, calf).
    pub gains: Vec<JointGains>,
    /// Clip PD torques to the URDF effort limits. Default true.
    pub clip_to_effort: bool,
    /// Soft position-limit stiffness (N·m/rad): beyond a limit the joint feels
    /// `τ = −k_lim·(q − q_lim) − d_lim·q̇`, one-sided (never pulls toward the limit). Default 500.
    pub limit_stiffness: f64,
    /// Soft position-limit damping `d_lim` (N·m·s/rad), active only beyond the limit. Default 1.
    pub limit_damping: f64,
    /// Regularisation velocity of URDF joint Coulomb friction (rad/s):
    /// `τ_f = −f·q̇/√(q̇² + ε²)`. Default 0.01 rad/s.
    pub friction_velocity: f64,
}

impl Default for ActuationSettings {
    fn default() -> Self {
        ActuationSettings {
            kp: 100.0,
            kd: 2.0,
            gains: vec![JointGains {
                joint: "*_hip_joint".into(),
                kp: 100.0,
                kd: 1.0,
            }],
            clip_to_effort: true,
            limit_stiffness: 500.0,
            limit_damping: 1.0,
            friction_velocity: 0.01,
        }
    }
}

/// An axis-aligned box obstacle (e.g. the 1 m platform).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    /// Centre (m).
    pub center: [f64; 3],
    /// Full edge lengths along x, y, z (m), > 0.
    pub size: [f64; 3],
}

impl BoxSpec {
    /// A platform of `height` (m) standing on the ground, top-face centre at `(x, y, height)`,
    /// footprint `length × width` (m). The paper's platform: `platform(x, 0, 1.0, 1.0, 1.0)`.
    pub fn platform(x: f64, y: f64, length: f64, width: f64, height: f64) -> Self {
        BoxSpec {
            center: [x, y, 0.5 * height],
            size: [length, width, height],
        }
    }
}

/// A regular heightfield: `heights[iy * nx + ix]` is the terrain height (m) at
/// `(origin[0] + ix·spacing[0], origin[1] + iy·spacing[1])`; each cell is split in two triangles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeightfieldSpec {
    /// Corner (min x, min y) of the grid (m).
    pub origin: [f64; 2],
    /// Grid spacing along x and y (m), > 0.
    pub spacing: [f64; 2],
    /// Number of samples along x (≥ 2).
    pub nx: usize,
    /// Number of samples along y (≥ 2).
    pub ny: usize,
    /// Heights, row-major in y (`nx·ny` values, m).
    pub heights: Vec<f64>,
}

/// Terrain layout.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TerrainSettings {
    /// The ground half-space `z ≤ 0`. Default true.
    pub ground: bool,
    /// Box obstacles. Default none.
    pub boxes: Vec<BoxSpec>,
    /// Optional heightfield (on top of, or instead of, the ground).
    pub heightfield: Option<HeightfieldSpec>,
}

impl Default for TerrainSettings {
    fn default() -> Self {
        TerrainSettings {
            ground: true,
            boxes: Vec::new(),
            heightfield: None,
        }
    }
}

/// All simulator settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimSettings {
    /// Gravity, default the Moon (1.633 m/s²). Overrides the model's gravity.
    pub gravity: Gravity,
    /// Time step (s), default 1e-3. Must be in (0, 0.05].
    pub dt: f64,
    /// Integrator, default [`Integrator::ImplicitDamping`].
    pub integrator: Integrator,
    /// Contact law parameters.
    pub contact: ContactSettings,
    /// PD, joint limits, joint friction.
    pub actuation: ActuationSettings,
    /// Terrain layout.
    pub terrain: TerrainSettings,
    /// Link-name patterns (`*suffix`, `prefix*`, exact) whose *sphere* collisions are feet
    /// (foot contact sensors). Default `["*_toe", "*foot"]`.
    pub foot_links: Vec<String>,
}

impl Default for SimSettings {
    fn default() -> Self {
        SimSettings {
            gravity: Gravity::default(),
            dt: 1e-3,
            integrator: Integrator::default(),
            contact: ContactSettings::default(),
            actuation: ActuationSettings::default(),
            terrain: TerrainSettings::default(),
            foot_links: vec!["*_toe".into(), "*foot".into()],
        }
    }
}

/// Largest accepted time step (s): beyond it no contact or PD setting in this crate is stable.
pub const MAX_DT: f64 = 0.05;

fn bad(field: impl Into<String>, value: impl std::fmt::Display, reason: &'static str) -> SimError {
    SimError::InvalidSetting {
        field: field.into(),
        value: value.to_string(),
        reason,
    }
}

fn check(field: &str, x: f64, ok: bool, reason: &'static str) -> Result<(), SimError> {
    if x.is_finite() && ok {
        Ok(())
    } else {
        Err(bad(field, x, reason))
    }
}

impl SimSettings {
    /// Parses TOML (missing fields take their defaults) and validates.
    pub fn from_toml(text: &str) -> Result<Self, SimError> {
        let s: SimSettings = toml::from_str(text).map_err(|e| SimError::Parse(e.to_string()))?;
        s.validate()?;
        Ok(s)
    }

    /// Serialises to TOML.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Gravity magnitude (m/s²).
    pub fn gravity_magnitude(&self) -> f64 {
        self.gravity.magnitude()
    }

    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), SimError> {
        let g = self.gravity.magnitude();
        check(
            "gravity",
            g,
            g >= 0.0,
            "must be finite and >= 0 (m/s², pointing down)",
        )?;
        check(
            "dt",
            self.dt,
            self.dt > 0.0 && self.dt <= MAX_DT,
            "must be in (0, 0.05] s",
        )?;
        let c = &self.contact;
        check(
            "contact.stiffness",
            c.stiffness,
            c.stiffness > 0.0,
            "must be finite and > 0 N/m",
        )?;
        check(
            "contact.damping",
            c.damping,
            c.damping >= 0.0,
            "must be finite and >= 0 N·s/m²",
        )?;
        check(
            "contact.friction",
            c.friction,
            c.friction >= 0.0,
            "must be finite and >= 0",
        )?;
        check(
            "contact.friction_velocity",
            c.friction_velocity,
            c.friction_velocity > 0.0,
            "must be finite and > 0 m/s",
        )?;
        check(
            "contact.margin",
            c.margin,
            c.margin >= 0.0,
            "must be finite and >= 0 m",
        )?;
        if c.cylinder_rim_points < 3 {
            return Err(bad(
                "contact.cylinder_rim_points",
                c.cylinder_rim_points,
                "must be >= 3",
            ));
        }
        let a = &self.actuation;
        check("actuation.kp", a.kp, a.kp >= 0.0, "must be finite and >= 0")?;
        check("actuation.kd", a.kd, a.kd >= 0.0, "must be finite and >= 0")?;
        for (i, jg) in a.gains.iter().enumerate() {
            check(
                &format!("actuation.gains[{i}].kp"),
                jg.kp,
                jg.kp >= 0.0,
                "must be >= 0",
            )?;
            check(
                &format!("actuation.gains[{i}].kd"),
                jg.kd,
                jg.kd >= 0.0,
                "must be >= 0",
            )?;
            if jg.joint.is_empty() {
                return Err(bad(
                    format!("actuation.gains[{i}].joint"),
                    "\"\"",
                    "must not be empty",
                ));
            }
        }
        check(
            "actuation.limit_stiffness",
            a.limit_stiffness,
            a.limit_stiffness >= 0.0,
            "must be >= 0",
        )?;
        check(
            "actuation.limit_damping",
            a.limit_damping,
            a.limit_damping >= 0.0,
            "must be >= 0",
        )?;
        check(
            "actuation.friction_velocity",
            a.friction_velocity,
            a.friction_velocity > 0.0,
            "must be finite and > 0 rad/s",
        )?;
        for (i, b) in self.terrain.boxes.iter().enumerate() {
            for k in 0..3 {
                check(
                    &format!("terrain.boxes[{i}].center[{k}]"),
                    b.center[k],
                    true,
                    "must be finite",
                )?;
                check(
                    &format!("terrain.boxes[{i}].size[{k}]"),
                    b.size[k],
                    b.size[k] > 0.0,
                    "must be > 0 m",
                )?;
            }
        }
        if let Some(h) = &self.terrain.heightfield {
            if h.nx < 2 || h.ny < 2 {
                return Err(bad(
                    "terrain.heightfield.nx",
                    format!("{}x{}", h.nx, h.ny),
                    "needs >= 2 samples per axis",
                ));
            }
            if h.heights.len() != h.nx * h.ny {
                return Err(bad(
                    "terrain.heightfield.heights",
                    h.heights.len(),
                    "must hold nx·ny values",
                ));
            }
            for k in 0..2 {
                check(
                    &format!("terrain.heightfield.spacing[{k}]"),
                    h.spacing[k],
                    h.spacing[k] > 0.0,
                    "must be > 0 m",
                )?;
                check(
                    &format!("terrain.heightfield.origin[{k}]"),
                    h.origin[k],
                    true,
                    "must be finite",
                )?;
            }
            if let Some(i) = h.heights.iter().position(|x| !x.is_finite()) {
                return Err(bad(
                    format!("terrain.heightfield.heights[{i}]"),
                    h.heights[i],
                    "must be finite",
                ));
            }
        }
        if self.foot_links.iter().any(|p| p.is_empty()) {
            return Err(bad("foot_links", "\"\"", "patterns must not be empty"));
        }
        Ok(())
    }
}

/// `*suffix`, `prefix*`, `*infix*` or exact match.
pub fn name_matches(pattern: &str, name: &str) -> bool {
    match (pattern.strip_prefix('*'), pattern.strip_suffix('*')) {
        (Some(rest), _) if rest.ends_with('*') => name.contains(&rest[..rest.len() - 1]),
        (Some(suffix), _) => name.ends_with(suffix),
        (None, Some(prefix)) => name.starts_with(prefix),
        (None, None) => name == pattern,
    }
}
