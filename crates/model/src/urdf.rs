//! URDF → [`Model<f64>`] (parsing by `urdf-rs` 0.10, then validation, fixed-link merging and
//! coordinate layout).
//!
//! Conventions, following the URDF XML spec (<http://wiki.ros.org/urdf/XML>):
//! - `<origin xyz rpy>` is `parent_from_child`; rpy are fixed-axis roll/pitch/yaw,
//!   `R = Rz(yaw)·Ry(pitch)·Rx(roll)` ([`rpy_to_rotation`](crate::rpy_to_rotation)).
//! - The child link frame coincides with the joint frame; `<axis>` is expressed in it and
//!   defaults to (1, 0, 0). We normalise it (a zero axis is an error).
//! - `<inertial><origin>` places the centre of mass and the axes of `<inertia>` in the link frame;
//!   the tensor is about the centre of mass. A link without `<inertial>` is massless (spec
//!   default; urdf-rs reports it as mass 0 with a zero tensor). Mass ≥ 0 and a positive
//!   semi-definite tensor satisfying the triangle inequality (both within
//!   [`INERTIA_TOLERANCE`]) are accepted: massless frames and point masses are real robot
//!   content. After fixed links are merged, a joint whose ABA pivot is zero (it moves no
//!   inertia along its motion) is an error naming it ([`crate::pivot`]).
//! - Cylinders and capsules are along the shape's z axis; `<box size>` is full extents.
//!
//! Limits: `continuous` joints get ±∞ positions. A `velocity` or `effort` of 0 (what urdf-rs
//! reports for an omitted `effort` before URDF 1.2) means "absent" and becomes +∞. A revolute
//! or prismatic joint with no `<limit>` (all four values 0) is unbounded, with a
//! [`ModelWarning::MissingLimit`]. `<dynamics>` absent → damping 0, friction 0.
//!
//! Layout: bodies are the root link and every link reached through a movable joint, in
//! depth-first pre-order (children in `<joint>` order), so `parent < child` and every subtree is
//! a contiguous index range. Coordinates follow the `<joint>` element order instead.
//! Frames follow the `<link>` element order.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use nalgebra::{Matrix3, Vector3};

use crate::error::{ModelError, ModelWarning};
use crate::mesh::{self, MeshPaths};
use crate::model::{
    BaseKind, Body, Collision, Frame, Inertia, JointLimits, JointType, LUNAR_GRAVITY, Model,
    Placement, Shape,
};
use crate::pivot::first_zero_pivot;

/// A loaded model together with the non-fatal findings of the loader.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The model.
    pub model: Model<f64>,
    /// Warnings (missing mesh files, missing limits, ...), in discovery order.
    pub warnings: Vec<ModelWarning>,
}

/// Loader options beyond the base kind.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// The directory `package://` mesh URIs resolve against (see [`crate::mesh::resolve`]);
    /// `None` leaves them unresolved (a [`ModelWarning::MissingMesh`] each).
    pub package_root: Option<PathBuf>,
}

impl Model<f64> {
    /// Parses a URDF document. Relative mesh paths are resolved against the current directory.
    pub fn from_urdf_str(xml: &str, base: BaseKind) -> Result<Loaded, ModelError> {
        Self::from_urdf_str_with(xml, base, &LoadOptions::default())
    }

    /// [`Model::from_urdf_str`] with options (a package root for meshes).
    pub fn from_urdf_str_with(
        xml: &str,
        base: BaseKind,
        options: &LoadOptions,
    ) -> Result<Loaded, ModelError> {
        let paths = MeshPaths {
            dir: None,
            package_root: options.package_root.as_deref(),
        };
        load(xml, base, &paths, None)
    }

    /// Reads and parses a URDF file; relative mesh paths are resolved against its directory.
    pub fn from_urdf_file(path: impl AsRef<Path>, base: BaseKind) -> Result<Loaded, ModelError> {
        Self::from_urdf_file_with(path, base, &LoadOptions::default())
    }

    /// [`Model::from_urdf_file`] with options (a package root for meshes).
    pub fn from_urdf_file_with(
        path: impl AsRef<Path>,
        base: BaseKind,
        options: &LoadOptions,
    ) -> Result<Loaded, ModelError> {
        let path = path.as_ref();
        let xml = std::fs::read_to_string(path).map_err(|source| ModelError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let paths = MeshPaths {
            dir: Some(path.parent().unwrap_or(Path::new(""))),
            package_root: options.package_root.as_deref(),
        };
        load(&xml, base, &paths, Some(path))
    }
}

fn v3(a: &[f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

/// Largest magnitude of a length (m), angle (rad), mass (kg), inertia (kg·m²) or size (m) the
/// loader accepts: no legged robot or arm comes near it, and the dynamics stay well conditioned
/// in `f64` (a 10⁶ m lever on a 1 kg link next to 0.01 kg·m² links makes ABA return NaN).
pub const MAX_MAGNITUDE: f64 = 1e4;

/// Every value is finite and at most [`MAX_MAGNITUDE`] in magnitude.
fn check_finite(
    values: &[f64],
    element: impl FnOnce() -> String,
    what: &'static str,
) -> Result<(), ModelError> {
    match values
        .iter()
        .find(|x| x.is_nan() || x.abs() > MAX_MAGNITUDE)
    {
        None => Ok(()),
        Some(&value) if value.is_finite() => Err(ModelError::Absurd {
            element: element(),
            what,
            value,
        }),
        Some(_) => Err(ModelError::NonFinite {
            element: element(),
            what,
        }),
    }
}

fn pose(p: &urdf_rs::Pose, element: &dyn Fn() -> String) -> Result<Placement<f64>, ModelError> {
    check_finite(&p.xyz.0, element, "origin xyz")?;
    check_finite(&p.rpy.0, element, "origin rpy")?;
    Ok(Placement::from_xyz_rpy(&v3(&p.xyz), &v3(&p.rpy)))
}

/// Relative tolerance of the inertia checks, as a fraction of the largest principal moment:
/// a smallest eigenvalue down to `−INERTIA_TOLERANCE · max` still counts as positive
/// semi-definite, and `a + b ≥ c − INERTIA_TOLERANCE · c` as the triangle inequality (URDF files
/// print inertias with 6–7 significant digits; a thin rod sits exactly on the boundary).
pub const INERTIA_TOLERANCE: f64 = 1e-6;

/// The link's inertia in its own frame (`None` when the link has no `<inertial>`, or a zero
/// one). Mass ≥ 0 and a positive semi-definite tensor (a point mass, a massless frame) are
/// accepted; whether every joint still moves some inertia is checked on the whole tree.
/// `physical`: check the tensor (PSD, triangle inequality); false for links welded to a fixed
/// base, whose inertia never enters the dynamics.
fn link_inertia(link: &urdf_rs::Link, physical: bool) -> Result<Option<Inertia<f64>>, ModelError> {
    let inl = &link.inertial;
    let i = &inl.inertia;
    let tensor = [i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz];
    let m = inl.mass.value;
    let element = || format!("link `{}` <inertial>", link.name);
    if !(m.is_finite() && m >= 0.0) {
        return Err(ModelError::InvalidMass {
            link: link.name.clone(),
            mass: m,
        });
    }
    check_finite(&[m], element, "mass")?;
    check_finite(&tensor, element, "inertia")?;
    let origin = pose(&inl.origin, &element)?;
    if m == 0.0 && tensor.iter().all(|&x| x == 0.0) {
        return Ok(None);
    }
    let local = Matrix3::new(
        i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
    );
    if physical {
        check_physical(&link.name, &local)?;
    }
    let r = origin.rotation;
    Ok(Some(Inertia {
        mass: m,
        com: origin.translation,
        inertia_com: r * local * r.transpose(),
    }))
}

/// A tensor is positive semi-definite and satisfies the triangle inequality (both within
/// [`INERTIA_TOLERANCE`] of its largest principal moment).
fn check_physical(link: &str, local: &Matrix3<f64>) -> Result<(), ModelError> {
    let eig = local.symmetric_eigenvalues();
    let mut e = [eig[0], eig[1], eig[2]];
    e.sort_by(f64::total_cmp);
    let (a, b, c) = (e[0], e[1], e[2]);
    let tol = INERTIA_TOLERANCE * c.abs().max(a.abs());
    if a.is_nan() || a < -tol {
        return Err(ModelError::InertiaNotPositiveSemidefinite {
            link: link.to_string(),
            min_eigenvalue: a,
        });
    }
    if a + b < c - tol {
        return Err(ModelError::InertiaTriangleInequality {
            link: link.to_string(),
            moments: [a, b, c],
        });
    }
    Ok(())
}

fn positive(link: &str, what: &str, x: f64) -> Result<f64, ModelError> {
    if x.is_finite() && x > 0.0 && x <= MAX_MAGNITUDE {
        Ok(x)
    } else {
        Err(ModelError::InvalidGeometry {
            link: link.to_string(),
            reason: format!("{what} {x} (must be finite, > 0 and <= {MAX_MAGNITUDE:e} m)"),
        })
    }
}

fn collision_shape(
    link: &str,
    g: &urdf_rs::Geometry,
    paths: &MeshPaths,
    warnings: &mut Vec<ModelWarning>,
) -> Result<Shape<f64>, ModelError> {
    Ok(match g {
        urdf_rs::Geometry::Sphere { radius } => Shape::Sphere {
            radius: positive(link, "sphere radius", *radius)?,
        },
        urdf_rs::Geometry::Box { size } => {
            for (k, s) in size.iter().enumerate() {
                positive(link, ["box size x", "box size y", "box size z"][k], *s)?;
            }
            Shape::Cuboid {
                half_extents: v3(size) * 0.5,
            }
        }
        urdf_rs::Geometry::Cylinder { radius, length } => Shape::Cylinder {
            radius: positive(link, "cylinder radius", *radius)?,
            length: positive(link, "cylinder length", *length)?,
        },
        urdf_rs::Geometry::Capsule { radius, length } => Shape::Capsule {
            radius: positive(link, "capsule radius", *radius)?,
            length: positive(link, "capsule length", *length)?,
        },
        urdf_rs::Geometry::Mesh { filename, scale } => {
            let scale = scale.map_or(Vector3::new(1.0, 1.0, 1.0), |s| v3(&s));
            check_finite(
                scale.as_slice(),
                || format!("link `{link}` collision mesh"),
                "scale",
            )?;
            let (path, found) = mesh::resolve(filename, paths);
            let path_str = path.to_string_lossy().into_owned();
            if !found {
                warnings.push(ModelWarning::MissingMesh {
                    link: link.to_string(),
                    path: path_str.clone(),
                });
                return Ok(Shape::Mesh {
                    path: path_str,
                    scale,
                });
            }
            match mesh::convex_hull(&path, &scale) {
                Ok(points) => Shape::ConvexHull {
                    path: path_str,
                    points,
                },
                Err(reason) => {
                    warnings.push(ModelWarning::UnreadableMesh {
                        link: link.to_string(),
                        path: path_str.clone(),
                        reason,
                    });
                    Shape::Mesh {
                        path: path_str,
                        scale,
                    }
                }
            }
        }
    })
}

/// Validates a movable joint and returns its model type and limits.
fn movable_joint(
    j: &urdf_rs::Joint,
    warnings: &mut Vec<ModelWarning>,
) -> Result<(JointType<f64>, JointLimits<f64>), ModelError> {
    let name = &j.name;
    let axis = v3(&j.axis.xyz);
    check_finite(axis.as_slice(), || format!("joint `{name}`"), "axis")?;
    let n = axis.norm();
    if n.is_nan() || n <= 0.0 {
        return Err(ModelError::ZeroAxis {
            joint: name.clone(),
        });
    }
    let axis = axis / n;
    let l = &j.limit;
    let invalid = |what: &'static str, value: f64| ModelError::InvalidLimit {
        joint: name.clone(),
        what,
        value,
    };
    for (what, v) in [("lower limit", l.lower), ("upper limit", l.upper)] {
        if v.is_nan() {
            return Err(invalid(what, v));
        }
        // ±∞ means unbounded; a finite position beyond MAX_MAGNITUDE is absurd
        if v.is_finite() && v.abs() > MAX_MAGNITUDE {
            return Err(ModelError::Absurd {
                element: format!("joint `{name}`"),
                what,
                value: v,
            });
        }
    }
    for (what, v) in [("velocity limit", l.velocity), ("effort limit", l.effort)] {
        if v.is_nan() || v < 0.0 {
            return Err(invalid(what, v));
        }
    }
    let absent_or = |x: f64| if x == 0.0 { f64::INFINITY } else { x };
    let (damping, friction) = j
        .dynamics
        .as_ref()
        .map_or((0.0, 0.0), |d| (d.damping, d.friction));
    for (what, v) in [("damping", damping), ("friction", friction)] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(invalid(what, v));
        }
    }
    let mut limits = JointLimits {
        lower: l.lower,
        upper: l.upper,
        velocity: absent_or(l.velocity),
        effort: absent_or(l.effort),
        damping,
        friction,
    };
    let no_limit = l.lower == 0.0 && l.upper == 0.0 && l.velocity == 0.0 && l.effort == 0.0;
    let ty = match j.joint_type {
        urdf_rs::JointType::Continuous => {
            limits.lower = f64::NEG_INFINITY;
            limits.upper = f64::INFINITY;
            return Ok((JointType::Continuous { axis }, limits));
        }
        urdf_rs::JointType::Revolute => JointType::Revolute { axis },
        urdf_rs::JointType::Prismatic => JointType::Prismatic { axis },
        _ => unreachable_type(j)?,
    };
    if no_limit {
        warnings.push(ModelWarning::MissingLimit {
            joint: name.clone(),
        });
        limits.lower = f64::NEG_INFINITY;
        limits.upper = f64::INFINITY;
    } else if l.lower > l.upper {
        return Err(ModelError::LimitOrder {
            joint: name.clone(),
            lower: l.lower,
            upper: l.upper,
        });
    }
    Ok((ty, limits))
}

/// Error for a type that was supposed to be filtered out earlier (never panics).
fn unreachable_type(j: &urdf_rs::Joint) -> Result<JointType<f64>, ModelError> {
    Err(ModelError::UnsupportedJoint {
        joint: j.name.clone(),
        kind: format!("{:?}", j.joint_type).to_lowercase(),
    })
}

fn parse(xml: &str, origin: Option<&Path>) -> Result<urdf_rs::Robot, ModelError> {
    let parse_err = |message: String| ModelError::Parse {
        origin: origin.map(Path::to_path_buf),
        message,
    };
    // urdf-rs is not documented to be panic-free on arbitrary input; contain it.
    match std::panic::catch_unwind(|| urdf_rs::read_from_string(xml)) {
        Ok(Ok(robot)) => Ok(robot),
        Ok(Err(e)) => Err(parse_err(e.to_string())),
        Err(_) => Err(parse_err(
            "the URDF parser panicked on this input".to_string(),
        )),
    }
}

fn load(
    xml: &str,
    base: BaseKind,
    paths: &MeshPaths,
    origin: Option<&Path>,
) -> Result<Loaded, ModelError> {
    let robot = parse(xml, origin)?;
    let mut warnings = Vec::new();
    let links = &robot.links;
    let joints = &robot.joints;
    if links.is_empty() {
        return Err(ModelError::NoLinks { robot: robot.name });
    }

    // --- Names and tree structure -------------------------------------------------------------
    let mut link_index: HashMap<&str, usize> = HashMap::with_capacity(links.len());
    for (i, l) in links.iter().enumerate() {
        if link_index.insert(l.name.as_str(), i).is_some() {
            return Err(ModelError::DuplicateLink {
                link: l.name.clone(),
            });
        }
    }
    let mut joint_seen: HashMap<&str, ()> = HashMap::with_capacity(joints.len());
    let mut parent_joint: Vec<Option<usize>> = vec![None; links.len()];
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
    for (ji, j) in joints.iter().enumerate() {
        if joint_seen.insert(j.name.as_str(), ()).is_some() {
            return Err(ModelError::DuplicateJoint {
                joint: j.name.clone(),
            });
        }
        match j.joint_type {
            urdf_rs::JointType::Revolute
            | urdf_rs::JointType::Continuous
            | urdf_rs::JointType::Prismatic
            | urdf_rs::JointType::Fixed => {}
            _ => {
                unreachable_type(j)?;
            }
        }
        let lookup = |role: &'static str, name: &str| {
            link_index
                .get(name)
                .copied()
                .ok_or_else(|| ModelError::UnknownLink {
                    joint: j.name.clone(),
                    role,
                    link: name.to_string(),
                })
        };
        let p = lookup("parent", &j.parent.link)?;
        let c = lookup("child", &j.child.link)?;
        if p == c {
            return Err(ModelError::Cycle {
                link: links[c].name.clone(),
                joint: j.name.clone(),
                loop_joints: vec![j.name.clone()],
            });
        }
        if let Some(first) = parent_joint[c] {
            return Err(ModelError::MultipleParents {
                link: links[c].name.clone(),
                first: joints[first].name.clone(),
                second: j.name.clone(),
            });
        }
        parent_joint[c] = Some(ji);
        children[p].push(ji);
    }
    let roots: Vec<usize> = (0..links.len())
        .filter(|&i| parent_joint[i].is_none())
        .collect();
    if roots.len() > 1 {
        return Err(ModelError::MultipleRoots {
            roots: roots.iter().map(|&i| links[i].name.clone()).collect(),
        });
    }
    let cycle_error = |start: usize| {
        // Every link has one parent here; walking up from `start` must revisit a link.
        let mut seen = vec![false; links.len()];
        let mut l = start;
        while !seen[l] {
            seen[l] = true;
            match parent_joint[l] {
                Some(j) => l = link_index[joints[j].parent.link.as_str()],
                None => break,
            }
        }
        // `l` is on the loop: walk it once more to name all of its joints
        let mut loop_joints = Vec::new();
        let mut k = l;
        while let Some(j) = parent_joint[k] {
            loop_joints.push(joints[j].name.clone());
            k = link_index[joints[j].parent.link.as_str()];
            if k == l || loop_joints.len() > links.len() {
                break;
            }
        }
        ModelError::Cycle {
            link: links[l].name.clone(),
            joint: parent_joint[l].map_or_else(String::new, |j| joints[j].name.clone()),
            loop_joints,
        }
    };
    let Some(&root) = roots.first() else {
        return Err(cycle_error(0));
    };

    // Depth-first pre-order over links, children in <joint> order (iterative: no recursion limit).
    let mut order = Vec::with_capacity(links.len());
    let mut stack = vec![root];
    while let Some(l) = stack.pop() {
        order.push(l);
        for &j in children[l].iter().rev() {
            stack.push(link_index[joints[j].child.link.as_str()]);
        }
    }
    if order.len() < links.len() {
        let mut reached = vec![false; links.len()];
        for &l in &order {
            reached[l] = true;
        }
        let start = (0..links.len()).find(|&l| !reached[l]).unwrap_or(0);
        return Err(cycle_error(start));
    }

    // --- Bodies --------------------------------------------------------------------------------
    let mut owner = vec![0usize; links.len()];
    let mut body_from_link = vec![Placement::<f64>::identity(); links.len()];
    let mut bodies: Vec<Body<f64>> = Vec::new();
    let mut body_of_joint: Vec<Option<usize>> = vec![None; joints.len()];
    let root_joint = match base {
        BaseKind::Floating => JointType::FreeFlyer,
        BaseKind::Fixed => JointType::Fixed,
    };
    for &l in &order {
        let link = &links[l];
        match parent_joint[l] {
            None => bodies.push(Body {
                name: link.name.clone(),
                parent: None,
                joint_name: "root".to_string(),
                joint: root_joint,
                parent_from_joint: Placement::identity(),
                inertia: Inertia::zero(),
                idx_q: 0,
                idx_v: 0,
                limits: JointLimits::unbounded(),
                collisions: Vec::new(),
            }),
            Some(ji) => {
                let j = &joints[ji];
                let parent_link = link_index[j.parent.link.as_str()];
                let origin = pose(&j.origin, &|| format!("joint `{}`", j.name))?;
                let parent_from_joint = body_from_link[parent_link].compose(&origin);
                if j.joint_type == urdf_rs::JointType::Fixed {
                    owner[l] = owner[parent_link];
                    body_from_link[l] = parent_from_joint;
                } else {
                    let (joint, limits) = movable_joint(j, &mut warnings)?;
                    owner[l] = bodies.len();
                    body_of_joint[ji] = Some(bodies.len());
                    bodies.push(Body {
                        name: link.name.clone(),
                        parent: Some(owner[parent_link]),
                        joint_name: j.name.clone(),
                        joint,
                        parent_from_joint,
                        inertia: Inertia::zero(),
                        idx_q: 0,
                        idx_v: 0,
                        limits,
                        collisions: Vec::new(),
                    });
                }
            }
        }
        let b = owner[l];
        let welded = b == 0 && base == BaseKind::Fixed;
        if let Some(inertia) = link_inertia(link, !welded)? {
            let merged = bodies[b]
                .inertia
                .merged(&inertia.transformed(&body_from_link[l]));
            bodies[b].inertia = merged;
        }
        for c in &link.collision {
            let shape = collision_shape(&link.name, &c.geometry, paths, &mut warnings)?;
            let placement = pose(&c.origin, &|| format!("link `{}` <collision>", link.name))?;
            bodies[b].collisions.push(Collision {
                link: link.name.clone(),
                shape,
                body_from_shape: body_from_link[l].compose(&placement),
            });
        }
    }

    // --- Coordinates: base first, then movable joints in <joint> order ----------------------------
    let (mut nq, mut nv) = (root_joint.nq(), root_joint.nv());
    let mut joint_names = Vec::new();
    for (ji, j) in joints.iter().enumerate() {
        if let Some(b) = body_of_joint[ji] {
            bodies[b].idx_q = nq;
            bodies[b].idx_v = nv;
            nq += bodies[b].joint.nq();
            nv += bodies[b].joint.nv();
            joint_names.push(j.name.clone());
        }
    }

    let frames = links
        .iter()
        .enumerate()
        .map(|(i, l)| Frame {
            name: l.name.clone(),
            body: owner[i],
            body_from_frame: body_from_link[i],
        })
        .collect();

    let model = Model {
        name: robot.name.clone(),
        base,
        bodies,
        frames,
        joint_names,
        nq,
        nv,
        gravity: Vector3::new(0.0, 0.0, -LUNAR_GRAVITY),
    };
    if let Some((b, joint)) = first_zero_pivot(&model) {
        return Err(ModelError::ZeroJointInertia {
            joint,
            link: model.bodies[b].name.clone(),
        });
    }
    Ok(Loaded { model, warnings })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::rpy_to_rotation;

    #[test]
    fn rpy_matches_axis_products() {
        let rpy = Vector3::new(0.3, -0.7, 1.1);
        let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), rpy.x);
        let ry = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), rpy.y);
        let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), rpy.z);
        let expected = (rz * ry * rx).into_inner();
        assert!((rpy_to_rotation(&rpy) - expected).abs().max() < 1e-15);
    }
}
