//! URDF → [`Model<f64>`] (parsing by `urdf-rs` 0.10 after removing `<visual>` and `<material>`,
//! then validation, fixed-link merging and coordinate layout).
//!
//! Conventions, following the URDF XML spec (<http://wiki.ros.org/urdf/XML>):
//! - `<origin xyz rpy>` is `parent_from_child`; rpy are fixed-axis roll/pitch/yaw,
//!   `R = Rz(yaw)·Ry(pitch)·Rx(roll)` ([`rpy_to_rotation`](crate::rpy_to_rotation)).
//! - The child link frame coincides with the joint frame; `<axis>` is expressed in it and
//!   defaults to (1, 0, 0). We normalise it (a zero axis is an error).
//! - `<inertial><origin>` places the centre of mass and the axes of `<inertia>` in the link frame;
//!   the tensor is about the centre of mass. A link without `<inertial>` is massless (spec
//!   default; urdf-rs reports it as mass 0 with a zero tensor). Each link needs a finite mass
//!   ≥ 0 and finite numbers; massless frames and point masses are real robot content.
//!   The physical checks run on the bodies the dynamics use, after fixed links are merged
//!   ([`crate::physical`]; a fixed base's root body is never checked): a body breaking the
//!   triangle inequality, or indefinite within [`indefinite_tolerance`], loads with a
//!   [`ModelWarning::NonPhysicalInertia`] (or is refused / repaired, [`InertiaPolicy`]); a body
//!   indefinite beyond it is an error naming its most indefinite link. A joint whose ABA pivot
//!   is zero (it moves no inertia along its motion) is an error naming it and the links it
//!   moves ([`crate::pivot`]).
//! - `<visual>` and `<material>` elements never enter the model; they are removed before
//!   parsing, so what urdfdom accepts in them (a `<texture>` without `filename`, unknown tags, a
//!   malformed visual urdfdom drops) loads. The visual geometry is read by its own pass
//!   ([`crate::visual`], into [`Loaded::visuals`]): a non-finite origin or size is an error
//!   naming the link, a malformed or zero-size visual a [`ModelWarning::Visual`]. A joint's `<axis>` repeated identically loads with a
//!   [`ModelWarning::DuplicateAxis`] (urdfdom reads the first); two different ones are an error.
//! - Cylinders and capsules are along the shape's z axis; `<box size>` is full extents.
//!
//! Limits: `continuous` joints get ±∞ positions. A `velocity` or `effort` of 0 (what urdf-rs
//! reports for an omitted `effort` before URDF 1.2) means "absent" and becomes +∞. A revolute
//! or prismatic joint with no `<limit>` (all four values 0) is unbounded, with a
//! [`ModelWarning::MissingLimit`]. A lower limit below −[`MAX_MAGNITUDE`] or an upper limit
//! above it ("unbounded" written as ±1e16) becomes ∓∞ with a [`ModelWarning::UnboundedLimit`];
//! limits never enter the dynamics. `<dynamics>` absent → damping 0, friction 0.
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
use crate::physical::{
    INERTIA_TOLERANCE, InertiaPolicy, balanced, from_principal, indefinite_tolerance, is_physical,
    principal,
};
use crate::pivot::first_zero_pivot;
use crate::visual::{Visual, parse_visuals};

/// A loaded model together with the non-fatal findings of the loader.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The model.
    pub model: Model<f64>,
    /// Warnings (missing mesh files, missing limits, ...), in discovery order.
    pub warnings: Vec<ModelWarning>,
    /// Every link's `<visual>` geometry, in document order ([`crate::visual`]); never used by
    /// the dynamics.
    pub visuals: Vec<Visual>,
}

/// Loader options beyond the base kind.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// The directory `package://` mesh URIs resolve against (see [`crate::mesh::resolve`]);
    /// `None` leaves them unresolved (a [`ModelWarning::MissingMesh`] each).
    pub package_root: Option<PathBuf>,
    /// What to do with a non-physical but harmless body inertia (default: warn).
    pub inertia: InertiaPolicy,
}

/// How many link names an error lists before `... (N more)`.
pub const MAX_NAMED: usize = 8;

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
        load(xml, base, &paths, None, options.inertia)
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
        load(&xml, base, &paths, Some(path), options.inertia)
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
pub(crate) fn check_finite(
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

/// The link's inertia in its own frame (`None` when the link has no `<inertial>`, or a zero
/// one). Mass ≥ 0 and finite numbers are required; whether the tensor is physical is checked
/// on the merged body, and whether every joint still moves some inertia on the whole tree.
fn link_inertia(link: &urdf_rs::Link) -> Result<Option<Inertia<f64>>, ModelError> {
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
    let r = origin.rotation;
    Ok(Some(Inertia {
        mass: m,
        com: origin.translation,
        inertia_com: r * local * r.transpose(),
    }))
}

/// Names for a message: the first [`MAX_NAMED`], then `... (N more)`.
fn named(mut names: Vec<String>) -> Vec<String> {
    if names.len() > MAX_NAMED {
        let more = names.len() - MAX_NAMED;
        names.truncate(MAX_NAMED);
        names.push(format!("... ({more} more)"));
    }
    names
}

/// Checks the merged inertia of `body` (`links`: its links with their own inertias, the body's
/// own link first; `radius`: its size for [`indefinite_tolerance`]) and, under
/// [`InertiaPolicy::Repair`], repairs it.
fn check_body(
    body: &mut Body<f64>,
    links: &[(String, Option<Inertia<f64>>)],
    radius: f64,
    policy: InertiaPolicy,
    warnings: &mut Vec<ModelWarning>,
) -> Result<(), ModelError> {
    let (moments, axes) = principal(&body.inertia.inertia_com);
    if is_physical(moments) {
        return Ok(());
    }
    let [a, _, c] = moments;
    let names = || named(links.iter().map(|(n, _)| n.clone()).collect());
    let tolerance = match policy {
        InertiaPolicy::Strict => INERTIA_TOLERANCE * c.abs().max(a.abs()),
        _ => indefinite_tolerance(c, body.inertia.mass, radius),
    };
    if a.is_nan() || a < -tolerance {
        // Merged tensors of PSD links are PSD: some link's own tensor is indefinite.
        let (link, min_eigenvalue) = links
            .iter()
            .map(|(n, i)| {
                let own = i.as_ref().map_or(0.0, |i| principal(&i.inertia_com).0[0]);
                (n.clone(), own)
            })
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .unwrap_or((body.name.clone(), a));
        return Err(ModelError::InertiaNotPositiveSemidefinite {
            link,
            min_eigenvalue,
            links: names(),
            body_min_eigenvalue: a,
            tolerance,
        });
    }
    let repaired = match policy {
        // PSD within rounding here, so the triangle inequality is what fails
        InertiaPolicy::Strict => {
            return Err(ModelError::InertiaTriangleInequality {
                link: body.name.clone(),
                links: names(),
                moments,
            });
        }
        InertiaPolicy::Warn => None,
        InertiaPolicy::Repair => {
            let p = balanced(moments);
            body.inertia.inertia_com = from_principal(p, &axes);
            Some(p)
        }
    };
    warnings.push(ModelWarning::NonPhysicalInertia {
        links: names(),
        moments,
        repaired,
    });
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
    let continuous = j.joint_type == urdf_rs::JointType::Continuous;
    let mut bound = [l.lower, l.upper];
    for (k, (what, v, open)) in [
        ("lower limit", l.lower, f64::NEG_INFINITY),
        ("upper limit", l.upper, f64::INFINITY),
    ]
    .into_iter()
    .enumerate()
    {
        if v.is_nan() {
            return Err(invalid(what, v));
        }
        if v.is_infinite() || v.abs() <= MAX_MAGNITUDE {
            continue;
        }
        // "unbounded" written as a huge number on the open side (−1e16 lower, +1e16 upper)
        // reads as ±∞; a huge number on the other side (a lower limit of +1e16) is absurd
        if v.signum() != open.signum() {
            return Err(ModelError::Absurd {
                element: format!("joint `{name}`"),
                what,
                value: v,
            });
        }
        bound[k] = open;
        if !continuous {
            warnings.push(ModelWarning::UnboundedLimit {
                joint: name.clone(),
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
        lower: bound[0],
        upper: bound[1],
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
    } else if limits.lower > limits.upper {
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

fn parse(
    xml: &str,
    origin: Option<&Path>,
) -> Result<(urdf_rs::Robot, Vec<ModelWarning>), ModelError> {
    let parse_err = |message: String| ModelError::Parse {
        origin: origin.map(Path::to_path_buf),
        message,
    };
    let pre = preprocess(xml).map_err(|e| match e {
        ModelError::Parse { message, .. } => parse_err(message),
        e => e,
    })?;
    let xml = pre.xml.as_deref().unwrap_or(xml);
    // urdf-rs is not documented to be panic-free on arbitrary input; contain it.
    match std::panic::catch_unwind(|| urdf_rs::read_from_string(xml)) {
        Ok(Ok(robot)) => Ok((robot, pre.warnings)),
        Ok(Err(e)) => Err(parse_err(e.to_string())),
        Err(_) => Err(parse_err(
            "the URDF parser panicked on this input".to_string(),
        )),
    }
}

/// What [`preprocess`] removed: the text left, and the warnings to report.
struct Preprocessed {
    /// The document to hand to urdf-rs (`None`: unchanged).
    xml: Option<String>,
    warnings: Vec<ModelWarning>,
}

/// Removes what urdf-rs parses more strictly than urdfdom and the model never uses:
/// `<visual>` elements (urdfdom drops a malformed one; urdf-rs fails, e.g. on a `<texture>`
/// without `filename`) and robot-level `<material>` elements; and a repeated `<axis>` of a
/// joint when it repeats the first one exactly (urdfdom reads the first; urdf-rs fails on the
/// duplicate), with a warning; and a `<collision>` whose `<mesh scale>` is not three numbers
/// (urdfdom drops it; urdf-rs fails), with a warning naming the link. A joint with two
/// different axes is an error naming it. When the XML does not tokenize the document is left
/// unchanged and urdf-rs reports the error.
fn preprocess(xml: &str) -> Result<Preprocessed, ModelError> {
    use quick_xml::events::{BytesStart, Event};
    let unchanged = || Preprocessed {
        xml: None,
        warnings: Vec::new(),
    };
    let name_of = |e: &BytesStart| -> String {
        e.try_get_attribute("name")
            .ok()
            .flatten()
            .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
            .unwrap_or_default()
    };
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut cuts: Vec<(usize, usize)> = Vec::new();
    let mut warnings = Vec::new();
    let mut depth = 0usize; // element depth: <robot> is 1
    let mut open: Option<(usize, usize)> = None; // element being cut: (start offset, depth)
    let mut joint: Option<(String, Option<String>)> = None; // robot-level joint: (name, first axis)
    let mut link = String::new(); // the robot-level link being read
    let mut collision: Option<(usize, Option<String>)> = None; // (start offset, what is malformed)
    loop {
        let Ok(before) = usize::try_from(reader.buffer_position()) else {
            return Ok(unchanged());
        };
        let Ok(event) = reader.read_event() else {
            return Ok(unchanged());
        };
        let Ok(after) = usize::try_from(reader.buffer_position()) else {
            return Ok(unchanged());
        };
        let (start, empty) = match &event {
            Event::Eof => break,
            Event::Start(e) => (Some(e), false),
            Event::Empty(e) => (Some(e), true),
            Event::End(_) => {
                if depth == 3
                    && let Some((start, bad)) = collision.take()
                    && let Some(reason) = bad
                    && open.is_none()
                {
                    cuts.push((start, after));
                    warnings.push(ModelWarning::MalformedCollision {
                        link: link.clone(),
                        reason,
                    });
                }
                if open.is_some_and(|(_, d)| d == depth) {
                    cuts.push((open.map_or(before, |o| o.0), after));
                    open = None;
                }
                if depth == 2 {
                    joint = None;
                }
                depth = depth.saturating_sub(1);
                continue;
            }
            _ => continue,
        };
        let Some(e) = start else { continue };
        let d = depth + 1;
        if !empty {
            depth = d;
        }
        if open.is_some() {
            continue;
        }
        let tag = e.local_name();
        let tag = tag.as_ref();
        let cut = tag == b"visual" || (tag == b"material" && d == 2);
        if d == 2 && tag == b"joint" && !empty {
            joint = Some((name_of(e), None));
        }
        if d == 2 && tag == b"link" {
            link = name_of(e);
        }
        if d == 3 && tag == b"collision" && !empty {
            collision = Some((before, None));
        }
        if tag == b"mesh"
            && let Some((_, bad @ None)) = &mut collision
            && let Ok(Some(a)) = e.try_get_attribute("scale")
        {
            let text = a
                .unescape_value()
                .map(|v| v.into_owned())
                .unwrap_or_default();
            let n = text.split_whitespace().count();
            let numbers = text.split_whitespace().all(|x| x.parse::<f64>().is_ok());
            if n != 3 || !numbers {
                *bad = Some(format!("mesh scale `{text}` is not three numbers"));
            }
        }
        if d == 3 && tag == b"axis" {
            if let Some((name, first)) = &mut joint {
                let text = xml.get(before..after).unwrap_or_default().to_string();
                match first {
                    None => *first = Some(text),
                    Some(f) if *f == text => {
                        warnings.push(ModelWarning::DuplicateAxis {
                            joint: name.clone(),
                        });
                        if empty {
                            cuts.push((before, after));
                        } else {
                            open = Some((before, d));
                        }
                    }
                    Some(_) => {
                        return Err(ModelError::Parse {
                            origin: None,
                            message: format!("joint `{name}` has two different <axis> elements"),
                        });
                    }
                }
            }
            continue;
        }
        if cut {
            if empty {
                cuts.push((before, after));
            } else {
                open = Some((before, d));
            }
        }
    }
    if cuts.is_empty() || open.is_some() {
        return Ok(Preprocessed {
            xml: None,
            warnings,
        });
    }
    let mut out = String::with_capacity(xml.len());
    let mut at = 0;
    for (s, e) in cuts {
        out.push_str(xml.get(at..s).unwrap_or_default());
        at = e;
    }
    out.push_str(xml.get(at..).unwrap_or_default());
    Ok(Preprocessed {
        xml: Some(out),
        warnings,
    })
}

/// The link tree of a parsed robot: names, parents, children and a depth-first order.
struct Tree<'a> {
    link_index: HashMap<&'a str, usize>,
    /// The joint whose child each link is (`None`: the root).
    parent_joint: Vec<Option<usize>>,
    /// Depth-first pre-order over links, children in <joint> order.
    order: Vec<usize>,
}

/// Names and tree structure: unique names, known links, one parent per link, one root, no
/// cycle (the error names the loop's joints).
fn tree(robot: &urdf_rs::Robot) -> Result<Tree<'_>, ModelError> {
    let links = &robot.links;
    let link_index = link_indices(links)?;
    let (parent_joint, children) = parents(robot, &link_index)?;
    let roots: Vec<usize> = (0..links.len())
        .filter(|&i| parent_joint[i].is_none())
        .collect();
    if roots.len() > 1 {
        return Err(ModelError::MultipleRoots {
            roots: roots.iter().map(|&i| links[i].name.clone()).collect(),
        });
    }
    let tree = Tree {
        link_index,
        parent_joint,
        order: Vec::new(),
    };
    let Some(&root) = roots.first() else {
        return Err(tree.cycle_error(robot, 0));
    };
    let order = tree.depth_first(robot, &children, root);
    if order.len() < links.len() {
        let mut reached = vec![false; links.len()];
        for &l in &order {
            reached[l] = true;
        }
        let start = (0..links.len()).find(|&l| !reached[l]).unwrap_or(0);
        return Err(tree.cycle_error(robot, start));
    }
    Ok(Tree { order, ..tree })
}

/// Each link's index by name; a repeated name is an error naming it.
fn link_indices(links: &[urdf_rs::Link]) -> Result<HashMap<&str, usize>, ModelError> {
    let mut link_index: HashMap<&str, usize> = HashMap::with_capacity(links.len());
    for (i, l) in links.iter().enumerate() {
        if link_index.insert(l.name.as_str(), i).is_some() {
            return Err(ModelError::DuplicateLink {
                link: l.name.clone(),
            });
        }
    }
    Ok(link_index)
}

/// Each link's parent joint (`None`: a root) and each link's child joints, in <joint> order.
type Parents = (Vec<Option<usize>>, Vec<Vec<usize>>);

/// Each link's parent joint and each link's child joints (in <joint> order), checking that
/// joint names are unique, their types supported, their links known, and that no link is its
/// own parent or has two.
fn parents(
    robot: &urdf_rs::Robot,
    link_index: &HashMap<&str, usize>,
) -> Result<Parents, ModelError> {
    let (links, joints) = (&robot.links, &robot.joints);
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
    Ok((parent_joint, children))
}

impl Tree<'_> {
    /// The link of `joint`'s parent.
    fn parent_link(&self, robot: &urdf_rs::Robot, joint: usize) -> usize {
        self.link_index[robot.joints[joint].parent.link.as_str()]
    }

    /// Depth-first pre-order over the links reached from `root`, children in <joint> order
    /// (iterative: no recursion limit).
    fn depth_first(
        &self,
        robot: &urdf_rs::Robot,
        children: &[Vec<usize>],
        root: usize,
    ) -> Vec<usize> {
        let mut order = Vec::with_capacity(robot.links.len());
        let mut stack = vec![root];
        while let Some(l) = stack.pop() {
            order.push(l);
            for &j in children[l].iter().rev() {
                stack.push(self.link_index[robot.joints[j].child.link.as_str()]);
            }
        }
        order
    }

    /// The loop above `start` when every link has one parent but some are not reached from a
    /// root: the error names a link on it, its parent joint and all of the loop's joints.
    fn cycle_error(&self, robot: &urdf_rs::Robot, start: usize) -> ModelError {
        let (links, joints) = (&robot.links, &robot.joints);
        // Every link has one parent here; walking up from `start` must revisit a link.
        let mut seen = vec![false; links.len()];
        let mut l = start;
        while !seen[l] {
            seen[l] = true;
            match self.parent_joint[l] {
                Some(j) => l = self.parent_link(robot, j),
                None => break,
            }
        }
        // `l` is on the loop: walk it once more to name all of its joints
        let mut loop_joints = Vec::new();
        let mut k = l;
        while let Some(j) = self.parent_joint[k] {
            loop_joints.push(joints[j].name.clone());
            k = self.parent_link(robot, j);
            if k == l || loop_joints.len() > links.len() {
                break;
            }
        }
        ModelError::Cycle {
            link: links[l].name.clone(),
            joint: self.parent_joint[l].map_or_else(String::new, |j| joints[j].name.clone()),
            loop_joints,
        }
    }
}

/// The dynamics' bodies: every movable joint starts one, fixed joints weld their child into
/// the parent's body (inertias merged, collisions and frames re-expressed).
struct Bodies {
    bodies: Vec<Body<f64>>,
    /// The body each link belongs to, and the link's placement in it.
    owner: Vec<usize>,
    body_from_link: Vec<Placement<f64>>,
    /// The body each movable joint starts.
    body_of_joint: Vec<Option<usize>>,
    /// Each link's own inertia (before merging).
    link_inertias: Vec<Option<Inertia<f64>>>,
}

/// Builds the bodies in the tree's order with a `root_joint` at the root.
fn bodies(
    robot: &urdf_rs::Robot,
    tree: &Tree<'_>,
    root_joint: JointType<f64>,
    paths: &MeshPaths,
    warnings: &mut Vec<ModelWarning>,
) -> Result<Bodies, ModelError> {
    let (links, joints) = (&robot.links, &robot.joints);
    let Tree {
        link_index,
        parent_joint,
        order,
    } = tree;
    let mut owner = vec![0usize; links.len()];
    let mut body_from_link = vec![Placement::<f64>::identity(); links.len()];
    let mut bodies: Vec<Body<f64>> = Vec::new();
    let mut body_of_joint: Vec<Option<usize>> = vec![None; joints.len()];
    let mut link_inertias: Vec<Option<Inertia<f64>>> = vec![None; links.len()];
    for &l in order {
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
                    let (joint, limits) = movable_joint(j, warnings)?;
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
        let own = link_inertia(link)?;
        if let Some(inertia) = &own {
            let merged = bodies[b]
                .inertia
                .merged(&inertia.transformed(&body_from_link[l]));
            bodies[b].inertia = merged;
        }
        link_inertias[l] = own;
        for c in &link.collision {
            let shape = collision_shape(&link.name, &c.geometry, paths, warnings)?;
            let placement = pose(&c.origin, &|| format!("link `{}` <collision>", link.name))?;
            bodies[b].collisions.push(Collision {
                link: link.name.clone(),
                shape,
                body_from_shape: body_from_link[l].compose(&placement),
            });
        }
    }

    Ok(Bodies {
        bodies,
        owner,
        body_from_link,
        body_of_joint,
        link_inertias,
    })
}

/// The physical checks on the merged bodies (a fixed base's root never moves): each with its
/// links (its own first) and its size for the tolerance ([`check_body`]).
fn check_bodies(
    robot: &urdf_rs::Robot,
    tree: &Tree<'_>,
    b: &mut Bodies,
    base: BaseKind,
    policy: InertiaPolicy,
    warnings: &mut Vec<ModelWarning>,
) -> Result<(), ModelError> {
    let links = &robot.links;
    let Bodies {
        bodies,
        owner,
        body_from_link,
        link_inertias,
        ..
    } = b;
    let link_index = &tree.link_index;
    for b in 0..bodies.len() {
        if b == 0 && base == BaseKind::Fixed {
            continue;
        }
        // the body's links in document order, its own link first
        let mut members: Vec<(String, Option<Inertia<f64>>)> = vec![(
            bodies[b].name.clone(),
            link_index
                .get(bodies[b].name.as_str())
                .and_then(|&l| link_inertias[l]),
        )];
        let mut points = vec![Vector3::zeros()];
        for (l, link) in links.iter().enumerate() {
            if owner[l] == b && link.name != bodies[b].name {
                members.push((link.name.clone(), link_inertias[l]));
            }
            if owner[l] == b {
                points.push(body_from_link[l].translation);
            }
        }
        for c in bodies.iter() {
            if c.parent == Some(b) {
                points.push(c.parent_from_joint.translation);
            }
        }
        let com = bodies[b].inertia.com;
        let radius = points.iter().map(|p| (p - com).norm()).fold(0.0, f64::max);
        check_body(&mut bodies[b], &members, radius, policy, warnings)?;
    }

    Ok(())
}

/// Coordinates: the base first, then the movable joints in <joint> order; their names.
fn coordinates(
    joints: &[urdf_rs::Joint],
    b: &mut Bodies,
    root_joint: JointType<f64>,
) -> (usize, usize, Vec<String>) {
    let Bodies {
        bodies,
        body_of_joint,
        ..
    } = b;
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

    (nq, nv, joint_names)
}

/// A joint that moves no inertia (a zero pivot of the mass matrix): an error naming it and
/// its subtree's links.
fn check_zero_pivot(model: &Model<f64>) -> Result<(), ModelError> {
    if let Some((b, joint)) = first_zero_pivot(model) {
        // bodies are in pre-order: b's subtree is the contiguous range after it
        let end = (b + 1..model.bodies.len())
            .find(|&c| model.bodies[c].parent.is_none_or(|p| p < b))
            .unwrap_or(model.bodies.len());
        let subtree = model
            .frames
            .iter()
            .filter(|f| (b..end).contains(&f.body))
            .map(|f| f.name.clone())
            .collect();
        return Err(ModelError::ZeroJointInertia {
            joint,
            link: model.bodies[b].name.clone(),
            subtree: named(subtree),
        });
    }
    Ok(())
}

fn load(
    xml: &str,
    base: BaseKind,
    paths: &MeshPaths,
    origin: Option<&Path>,
    policy: InertiaPolicy,
) -> Result<Loaded, ModelError> {
    let (robot, mut warnings) = parse(xml, origin)?;
    let visuals = parse_visuals(xml, paths, &mut warnings)?;
    if robot.links.is_empty() {
        return Err(ModelError::NoLinks { robot: robot.name });
    }
    let tree = tree(&robot)?;
    let root_joint = match base {
        BaseKind::Floating => JointType::FreeFlyer,
        BaseKind::Fixed => JointType::Fixed,
    };
    let mut b = bodies(&robot, &tree, root_joint, paths, &mut warnings)?;
    check_bodies(&robot, &tree, &mut b, base, policy, &mut warnings)?;
    let (nq, nv, joint_names) = coordinates(&robot.joints, &mut b, root_joint);
    let frames = robot
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| Frame {
            name: l.name.clone(),
            body: b.owner[i],
            body_from_frame: b.body_from_link[i],
        })
        .collect();
    let model = Model {
        name: robot.name.clone(),
        base,
        bodies: b.bodies,
        frames,
        joint_names,
        nq,
        nv,
        gravity: Vector3::new(0.0, 0.0, -LUNAR_GRAVITY),
    };
    check_zero_pivot(&model)?;
    Ok(Loaded {
        model,
        warnings,
        visuals,
    })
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
