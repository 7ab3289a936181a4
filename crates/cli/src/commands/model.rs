//! `lunar-leap model ...`: inspect a URDF and evaluate its dynamics at a given state.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Subcommand, ValueEnum};
use lunar_model::{
    BaseKind, InertiaPolicy, JointType, LUNAR_GRAVITY, LoadOptions, Loaded, Model, Shape,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// `model` subcommands.
#[derive(Debug, Subcommand)]
pub enum ModelCommand {
    /// Links, joints (type, axis, limits), nq, nv, total mass, collision shapes.
    Inspect {
        /// The URDF file.
        urdf: PathBuf,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
        /// Floating or fixed base.
        #[arg(long, value_enum, default_value_t = Base::Floating)]
        base: Base,
        /// Directory `package://` collision-mesh URIs resolve against (`root/rest`, or
        /// `root/rest-without-the-package-name`).
        #[arg(long)]
        package_root: Option<PathBuf>,
        /// What to do with a non-physical but harmless inertia (triangle inequality broken,
        /// tiny negative eigenvalue): load it with a warning, refuse it, or repair it.
        #[arg(long, value_enum, default_value_t = Inertia::Warn)]
        inertia: Inertia,
    },
    /// Mass matrix, nonlinear effects, ABA accelerations and energy at a state {q, v, tau}, and
    /// the RNEA torques when the state also has an acceleration `a`.
    Dynamics {
        /// The URDF file.
        urdf: PathBuf,
        /// JSON file with `q` (nq), `v` (nv), `tau` (nv) and optionally `a` (nv); our
        /// coordinate order.
        #[arg(long)]
        state: PathBuf,
        /// Floating or fixed base.
        #[arg(long, value_enum, default_value_t = Base::Floating)]
        base: Base,
        /// Gravity magnitude along −z (m/s²); default lunar.
        #[arg(long, default_value_t = LUNAR_GRAVITY, allow_negative_numbers = true)]
        gravity: f64,
        /// What to do with a non-physical but harmless inertia (triangle inequality broken,
        /// tiny negative eigenvalue): load it with a warning, refuse it, or repair it.
        #[arg(long, value_enum, default_value_t = Inertia::Warn)]
        inertia: Inertia,
    },
    /// Analytic ABA derivatives ∂q̈/∂q, ∂q̈/∂v, ∂q̈/∂τ at a state {q, v, tau} (JSON; nv×nv, rows
    /// = q̈ in our coordinate order, ∂/∂q columns in the free-flyer tangent space).
    Derivatives {
        /// The URDF file.
        urdf: PathBuf,
        /// JSON file with `q` (nq), `v` (nv) and `tau` (nv); our coordinate order.
        #[arg(long)]
        state: PathBuf,
        /// Floating or fixed base.
        #[arg(long, value_enum, default_value_t = Base::Floating)]
        base: Base,
        /// Gravity magnitude along −z (m/s²); default lunar.
        #[arg(long, default_value_t = LUNAR_GRAVITY, allow_negative_numbers = true)]
        gravity: f64,
        /// What to do with a non-physical but harmless inertia (triangle inequality broken,
        /// tiny negative eigenvalue): load it with a warning, refuse it, or repair it.
        #[arg(long, value_enum, default_value_t = Inertia::Warn)]
        inertia: Inertia,
    },
}

/// The base joint, as chosen on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum Base {
    /// 6-dof free flyer.
    Floating,
    /// Welded to the world.
    Fixed,
}

/// The inertia policy, as chosen on the command line ([`InertiaPolicy`]).
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum Inertia {
    /// Load as written, with a warning.
    Warn,
    /// Refuse, naming the link and the moments.
    Strict,
    /// Balance as MuJoCo's `balanceinertia` does (every moment their mean), with a warning.
    Repair,
}

impl From<Inertia> for InertiaPolicy {
    fn from(i: Inertia) -> Self {
        match i {
            Inertia::Warn => InertiaPolicy::Warn,
            Inertia::Strict => InertiaPolicy::Strict,
            Inertia::Repair => InertiaPolicy::Repair,
        }
    }
}

impl From<Base> for BaseKind {
    fn from(b: Base) -> Self {
        match b {
            Base::Floating => BaseKind::Floating,
            Base::Fixed => BaseKind::Fixed,
        }
    }
}

/// Run one `model` subcommand.
pub fn run(cmd: ModelCommand) -> Result<()> {
    match cmd {
        ModelCommand::Inspect {
            urdf,
            json,
            base,
            package_root,
            inertia,
        } => {
            let options = LoadOptions {
                package_root,
                inertia: inertia.into(),
            };
            inspect(&urdf, json, base.into(), &options)
        }
        ModelCommand::Dynamics {
            urdf,
            state,
            base,
            gravity,
            inertia,
        } => dynamics(&urdf, &state, base.into(), gravity, inertia.into()),
        ModelCommand::Derivatives {
            urdf,
            state,
            base,
            gravity,
            inertia,
        } => derivatives(&urdf, &state, base.into(), gravity, inertia.into()),
    }
}

/// Load a URDF, printing each of its warnings once to stderr.
pub fn load(urdf: &Path, base: BaseKind, options: &LoadOptions) -> Result<Loaded> {
    let loaded = Model::from_urdf_file_with(urdf, base, options)
        .with_context(|| format!("cannot load URDF {}", urdf.display()))?;
    for w in &loaded.warnings {
        eprintln!("warning: {w}");
    }
    Ok(loaded)
}

#[derive(Debug, Serialize)]
struct JointJson {
    name: String,
    body: String,
    parent: Option<String>,
    #[serde(rename = "type")]
    kind: &'static str,
    axis: Option<[f64; 3]>,
    idx_q: usize,
    idx_v: usize,
    lower: Option<f64>,
    upper: Option<f64>,
    velocity: Option<f64>,
    effort: Option<f64>,
    damping: f64,
    friction: f64,
}

#[derive(Debug, Serialize)]
struct ShapeJson {
    link: String,
    body: String,
    shape: String,
    translation: [f64; 3],
}

#[derive(Debug, Serialize)]
struct InspectJson {
    name: String,
    base: &'static str,
    nq: usize,
    nv: usize,
    nbodies: usize,
    total_mass: f64,
    joint_names: Vec<String>,
    links: Vec<String>,
    joints: Vec<JointJson>,
    collision_shapes: Vec<ShapeJson>,
    /// The loader's warnings, one line each (as printed on stderr).
    warnings: Vec<String>,
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

fn arr(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn describe_shape(s: &Shape<f64>) -> String {
    match s {
        Shape::Sphere { radius } => format!("sphere r={radius}"),
        Shape::Cuboid { half_extents: h } => {
            format!("box {}x{}x{}", 2.0 * h.x, 2.0 * h.y, 2.0 * h.z)
        }
        Shape::Cylinder { radius, length } => format!("cylinder r={radius} l={length}"),
        Shape::Capsule { radius, length } => format!("capsule r={radius} l={length}"),
        Shape::ConvexHull { path, points } => {
            format!("convex hull of {path} ({} vertices)", points.len())
        }
        Shape::Mesh { path, .. } => format!("mesh {path} (not loaded)"),
    }
}

fn inspect_json(loaded: &Loaded) -> InspectJson {
    let model = &loaded.model;
    let mut joints = Vec::new();
    let mut shapes = Vec::new();
    for body in &model.bodies {
        let (kind, axis) = match body.joint {
            JointType::FreeFlyer => ("free_flyer", None),
            JointType::Fixed => ("fixed", None),
            JointType::Revolute { axis } => ("revolute", Some(arr(&axis))),
            JointType::Continuous { axis } => ("continuous", Some(arr(&axis))),
            JointType::Prismatic { axis } => ("prismatic", Some(arr(&axis))),
        };
        let l = &body.limits;
        joints.push(JointJson {
            name: body.joint_name.clone(),
            body: body.name.clone(),
            parent: body.parent.map(|p| model.bodies[p].name.clone()),
            kind,
            axis,
            idx_q: body.idx_q,
            idx_v: body.idx_v,
            lower: finite(l.lower),
            upper: finite(l.upper),
            velocity: finite(l.velocity),
            effort: finite(l.effort),
            damping: l.damping,
            friction: l.friction,
        });
        for c in &body.collisions {
            shapes.push(ShapeJson {
                link: c.link.clone(),
                body: body.name.clone(),
                shape: describe_shape(&c.shape),
                translation: arr(&c.body_from_shape.translation),
            });
        }
    }
    InspectJson {
        name: model.name.clone(),
        base: match model.base {
            BaseKind::Floating => "floating",
            BaseKind::Fixed => "fixed",
        },
        nq: model.nq,
        nv: model.nv,
        nbodies: model.bodies.len(),
        total_mass: model.total_mass(),
        joint_names: model.joint_names.clone(),
        links: model.frames.iter().map(|f| f.name.clone()).collect(),
        joints,
        collision_shapes: shapes,
        warnings: loaded.warnings.iter().map(ToString::to_string).collect(),
    }
}

fn inspect(urdf: &Path, json: bool, base: BaseKind, options: &LoadOptions) -> Result<()> {
    let loaded = load(urdf, base, options)?;
    let info = inspect_json(&loaded);
    if json {
        println!("{}", serde_json::to_string_pretty(&info)?);
        return Ok(());
    }
    println!("robot {}  ({} base)", info.name, info.base);
    println!(
        "nq {}  nv {}  bodies {}  total mass {:.6} kg",
        info.nq, info.nv, info.nbodies, info.total_mass
    );
    println!("links ({}): {}", info.links.len(), info.links.join(", "));
    println!("joints (body order):");
    let fmt = |x: Option<f64>| x.map_or("-".to_string(), |x| format!("{x:.5}"));
    for j in &info.joints {
        let axis = j.axis.map_or("-".to_string(), |a| {
            format!("[{:.3} {:.3} {:.3}]", a[0], a[1], a[2])
        });
        println!(
            "  {:<22} {:<10} axis {:<22} q[{}] v[{}] limits [{}, {}] vel {} effort {}",
            j.name,
            j.kind,
            axis,
            j.idx_q,
            j.idx_v,
            fmt(j.lower),
            fmt(j.upper),
            fmt(j.velocity),
            fmt(j.effort)
        );
    }
    println!("collision shapes ({}):", info.collision_shapes.len());
    for s in &info.collision_shapes {
        println!("  {:<20} on body {:<12} {}", s.link, s.body, s.shape);
    }
    Ok(())
}

/// The state file of `model dynamics`. Entries may be `null` (or the non-standard `NaN`,
/// `Infinity` tokens Python writes): they load as NaN so `check_state` can name the index.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct StateJson {
    q: Vec<Option<f64>>,
    v: Vec<Option<f64>>,
    tau: Vec<Option<f64>>,
    /// Joint accelerations for RNEA (optional).
    #[serde(default)]
    a: Option<Vec<Option<f64>>>,
}

fn nan_for_null(x: &[Option<f64>]) -> Vec<f64> {
    x.iter().map(|v| v.unwrap_or(f64::NAN)).collect()
}

/// A state vector triple in our coordinate order.
#[derive(Debug)]
struct State {
    q: Vec<f64>,
    v: Vec<f64>,
    tau: Vec<f64>,
    a: Option<Vec<f64>>,
}

#[derive(Debug, Serialize)]
struct EnergyJson {
    kinetic: f64,
    potential: f64,
    total: f64,
}

#[derive(Debug, Serialize)]
struct DynamicsJson {
    joint_names: Vec<String>,
    mass_matrix: Vec<Vec<f64>>,
    nonlinear_effects: Vec<f64>,
    qdd_aba: Vec<f64>,
    /// τ = RNEA(q, v, a), when the state has `a`.
    #[serde(skip_serializing_if = "Option::is_none")]
    tau_rnea: Option<Vec<f64>>,
    energy: EnergyJson,
}

/// The model with gravity `(0, 0, −gravity)` and a checked state read from `state`.
fn model_and_state(
    urdf: &Path,
    state: &Path,
    base: BaseKind,
    gravity: f64,
    inertia: InertiaPolicy,
) -> Result<(Model<f64>, State)> {
    if !gravity.is_finite() {
        bail!("--gravity must be finite, got {gravity}");
    }
    let options = LoadOptions {
        inertia,
        ..LoadOptions::default()
    };
    let model = load(urdf, base, &options)?
        .model
        .with_gravity(Vector3::new(0.0, 0.0, -gravity));
    let text = std::fs::read_to_string(state)
        .with_context(|| format!("cannot read state file {}", state.display()))?;
    let text = text
        .replace("-Infinity", "null")
        .replace("Infinity", "null")
        .replace("NaN", "null");
    let s: StateJson = serde_json::from_str(&text).with_context(|| {
        format!(
            "state file {} is not {{q, v, tau[, a]}} JSON",
            state.display()
        )
    })?;
    let s = State {
        q: nan_for_null(&s.q),
        v: nan_for_null(&s.v),
        tau: nan_for_null(&s.tau),
        a: s.a.as_deref().map(nan_for_null),
    };
    lunar_dynamics::check_state(&model, &s.q, &s.v, &s.tau)
        .with_context(|| format!("bad state in {}", state.display()))?;
    if let Some(a) = &s.a {
        if a.len() != model.nv {
            bail!(
                "bad state in {}: a has length {}, expected {}",
                state.display(),
                a.len(),
                model.nv
            );
        }
        if let Some(i) = a.iter().position(|x| !x.is_finite()) {
            bail!(
                "bad state in {}: a[{i}] is not finite ({})",
                state.display(),
                a[i]
            );
        }
    }
    Ok((model, s))
}

fn dynamics(
    urdf: &Path,
    state: &Path,
    base: BaseKind,
    gravity: f64,
    inertia: InertiaPolicy,
) -> Result<()> {
    let (model, s) = model_and_state(urdf, state, base, gravity, inertia)?;
    let mut data = lunar_dynamics::Data::new(&model);
    let m = lunar_dynamics::crba(&model, &mut data, &s.q)?.clone();
    let nle = lunar_dynamics::nonlinear_effects(&model, &mut data, &s.q, &s.v)?.clone();
    let qdd = lunar_dynamics::aba(&model, &mut data, &s.q, &s.v, &s.tau, &[])?.clone();
    let kinetic = lunar_dynamics::kinetic_energy(&model, &mut data, &s.q, &s.v)?;
    let potential = lunar_dynamics::potential_energy(&model, &mut data, &s.q)?;
    let tau_rnea = match &s.a {
        Some(a) => Some(
            lunar_dynamics::rnea(&model, &mut data, &s.q, &s.v, a, &[])?
                .iter()
                .copied()
                .collect(),
        ),
        None => None,
    };
    let out = DynamicsJson {
        joint_names: model.joint_names.clone(),
        mass_matrix: (0..model.nv)
            .map(|i| (0..model.nv).map(|j| m[(i, j)]).collect())
            .collect(),
        nonlinear_effects: nle.iter().copied().collect(),
        qdd_aba: qdd.iter().copied().collect(),
        tau_rnea,
        energy: EnergyJson {
            kinetic,
            potential,
            total: kinetic + potential,
        },
    };
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}

#[derive(Debug, Serialize)]
struct DerivativesJson {
    joint_names: Vec<String>,
    qdd_aba: Vec<f64>,
    daba_dq: Vec<Vec<f64>>,
    daba_dv: Vec<Vec<f64>>,
    daba_dtau: Vec<Vec<f64>>,
}

fn rows(m: &nalgebra::DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

fn derivatives(
    urdf: &Path,
    state: &Path,
    base: BaseKind,
    gravity: f64,
    inertia: InertiaPolicy,
) -> Result<()> {
    let (model, s) = model_and_state(urdf, state, base, gravity, inertia)?;
    let mut data = lunar_dynamics::Data::new(&model);
    let mut dd = lunar_dynamics::DerivativesData::new(&model);
    lunar_dynamics::aba_derivatives(&model, &mut data, &mut dd, &s.q, &s.v, &s.tau)
        .context("invalid state for the ABA derivatives")?;
    let out = DerivativesJson {
        joint_names: model.joint_names.clone(),
        qdd_aba: dd.qdd.iter().copied().collect(),
        daba_dq: rows(&dd.daba_dq),
        daba_dv: rows(&dd.daba_dv),
        daba_dtau: rows(&dd.minv),
    };
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}
