//! Loader errors ([`ModelError`]) and non-fatal findings ([`ModelWarning`]).
//!
//! Every message names the offending URDF element (link, joint or file) so that a user can find
//! it in the file without a debugger.

use std::fmt;
use std::path::PathBuf;

/// Why a URDF could not be turned into a [`Model`](crate::Model).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// The URDF file could not be read.
    #[error("cannot read URDF file `{}`: {source}", path.display())]
    Io {
        /// The path that was opened.
        path: PathBuf,
        /// The underlying I/O error.
        #[source]
        source: std::io::Error,
    },
    /// `urdf-rs` rejected the document (malformed XML, missing required element or attribute).
    #[error("malformed URDF{}: {message}", origin_suffix(origin))]
    Parse {
        /// The file name, if the document came from a file.
        origin: Option<PathBuf>,
        /// The urdf-rs message.
        message: String,
    },
    /// The robot has no `<link>` element.
    #[error("URDF robot `{robot}` has no <link> elements")]
    NoLinks {
        /// The `<robot name>`.
        robot: String,
    },
    /// Two `<link>` elements share a name.
    #[error("link `{link}` is defined twice")]
    DuplicateLink {
        /// The repeated link name.
        link: String,
    },
    /// Two `<joint>` elements share a name.
    #[error("joint `{joint}` is defined twice")]
    DuplicateJoint {
        /// The repeated joint name.
        joint: String,
    },
    /// A joint's `<parent link>` or `<child link>` names no `<link>`.
    #[error("joint `{joint}` names undefined {role} link `{link}`")]
    UnknownLink {
        /// The joint.
        joint: String,
        /// `"parent"` or `"child"`.
        role: &'static str,
        /// The undefined link name.
        link: String,
    },
    /// A link is the child of two joints.
    #[error("link `{link}` has two parents: it is the child of joints `{first}` and `{second}`")]
    MultipleParents {
        /// The link.
        link: String,
        /// The first joint naming it as child.
        first: String,
        /// The second joint naming it as child.
        second: String,
    },
    /// More than one link has no parent joint.
    #[error("URDF has {} root links (links without a parent joint): `{}`", roots.len(), roots.join("`, `"))]
    MultipleRoots {
        /// The parentless links, in URDF order.
        roots: Vec<String>,
    },
    /// The joints form a closed loop.
    #[error("kinematic cycle through link `{link}` and joint `{joint}` (joints on the loop: `{}`)", loop_joints.join("`, `"))]
    Cycle {
        /// A link on the cycle.
        link: String,
        /// The joint whose child is `link`.
        joint: String,
        /// Every joint on the loop, walking up from `link`.
        loop_joints: Vec<String>,
    },
    /// An `<inertial>` with a mass that is negative or not finite.
    #[error("link `{link}` has invalid mass {mass} (must be finite and >= 0)")]
    InvalidMass {
        /// The link.
        link: String,
        /// The mass read.
        mass: f64,
    },
    /// A body (a link and the links welded to it) whose merged inertia tensor has a negative
    /// eigenvalue beyond the tolerance ([`crate::urdf`]), or any negative one under
    /// [`InertiaPolicy::Strict`](crate::InertiaPolicy::Strict). `link` is the culprit: the
    /// welded link whose own tensor is the most indefinite.
    #[error(
        "link `{link}` has an inertia tensor that is not positive semi-definite (smallest eigenvalue {min_eigenvalue:e}); the body of links `{}` has smallest eigenvalue {body_min_eigenvalue:e}, beyond the tolerance {tolerance:e}", links.join("`, `")
    )]
    InertiaNotPositiveSemidefinite {
        /// The culprit link.
        link: String,
        /// The smallest eigenvalue of the culprit link's own 3×3 tensor.
        min_eigenvalue: f64,
        /// Every link of the body (the body's own link first).
        links: Vec<String>,
        /// The smallest eigenvalue of the body's merged tensor.
        body_min_eigenvalue: f64,
        /// The most negative eigenvalue accepted (0 under the strict policy).
        tolerance: f64,
    },
    /// Principal moments `a ≤ b ≤ c` of a body with `a + b < c` beyond the relative tolerance,
    /// refused under [`InertiaPolicy::Strict`](crate::InertiaPolicy::Strict) (the default
    /// policy loads it with a [`ModelWarning::NonPhysicalInertia`]).
    #[error(
        "link `{link}` (body of links `{}`) has principal moments of inertia {moments:?} that violate the triangle inequality a + b >= c (refused by the strict inertia policy)", links.join("`, `")
    )]
    InertiaTriangleInequality {
        /// The body's own link.
        link: String,
        /// Every link of the body.
        links: Vec<String>,
        /// The principal moments, ascending (kg·m²).
        moments: [f64; 3],
    },
    /// A movable joint (or the floating base, joint `root`) that moves no inertia along its
    /// motion once fixed links are merged: its ABA pivot is zero and forward dynamics singular.
    #[error(
        "joint `{joint}` (link `{link}`) moves no inertia along its motion: its subtree (links `{}`) is massless or carries only mass on the joint axis, so forward dynamics would divide by zero", subtree.join("`, `")
    )]
    ZeroJointInertia {
        /// The joint (`root` for the floating base).
        joint: String,
        /// The link carried by the joint.
        link: String,
        /// The links the joint moves (its subtree, at most [`MAX_NAMED`](crate::urdf::MAX_NAMED) of
        /// them, then `... (N more)`).
        subtree: Vec<String>,
    },
    /// A joint type the model cannot represent (`planar`, `floating`, `spherical`).
    #[error(
        "joint `{joint}` has unsupported type `{kind}` (supported: revolute, continuous, prismatic, fixed; a floating base is chosen with BaseKind::Floating)"
    )]
    UnsupportedJoint {
        /// The joint.
        joint: String,
        /// The URDF type attribute.
        kind: String,
    },
    /// A movable joint whose `<axis xyz>` is the zero vector.
    #[error("joint `{joint}` has a zero axis")]
    ZeroAxis {
        /// The joint.
        joint: String,
    },
    /// `<limit lower>` greater than `<limit upper>`.
    #[error("joint `{joint}` has lower limit {lower} > upper limit {upper}")]
    LimitOrder {
        /// The joint.
        joint: String,
        /// The lower limit read.
        lower: f64,
        /// The upper limit read.
        upper: f64,
    },
    /// A negative or NaN velocity/effort limit, damping or friction.
    #[error("joint `{joint}` has invalid {what} {value}")]
    InvalidLimit {
        /// The joint.
        joint: String,
        /// Which attribute (`"velocity"`, `"effort"`, `"damping"`, `"friction"`, ...).
        what: &'static str,
        /// The value read.
        value: f64,
    },
    /// A NaN or infinite number where a finite one is required.
    #[error("{element} has a non-finite {what}")]
    NonFinite {
        /// The element, e.g. ``joint `j1` `` or ``link `l2` ``.
        element: String,
        /// Which quantity, e.g. `"origin xyz"`.
        what: &'static str,
    },
    /// A finite number beyond [`MAX_MAGNITUDE`](crate::urdf::MAX_MAGNITUDE) (SI units).
    #[error("{element} has an absurd {what} {value:e} (|value| must be <= 1e4 in SI units)")]
    Absurd {
        /// The element, e.g. ``joint `j1` ``.
        element: String,
        /// Which quantity.
        what: &'static str,
        /// The value read.
        value: f64,
    },
    /// A collision primitive with a non-positive or non-finite dimension.
    #[error("link `{link}` has an invalid collision geometry: {reason}")]
    InvalidGeometry {
        /// The link.
        link: String,
        /// What is wrong.
        reason: String,
    },
}

fn origin_suffix(origin: &Option<PathBuf>) -> String {
    match origin {
        Some(p) => format!(" in `{}`", p.display()),
        None => String::new(),
    }
}

/// A non-fatal finding while loading; the model is still usable.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ModelWarning {
    /// A collision `<mesh>` whose file does not exist (the `Shape::Mesh` is kept anyway).
    MissingMesh {
        /// The link declaring the mesh.
        link: String,
        /// The resolved path (or the unresolved URI, e.g. `package://...`).
        path: String,
    },
    /// A collision mesh file that exists but gives no convex hull (unsupported format,
    /// unreadable, non-finite vertices, fewer than 4 vertices); the `Shape::Mesh` is kept.
    UnreadableMesh {
        /// The link declaring the mesh.
        link: String,
        /// The resolved path.
        path: String,
        /// Why.
        reason: String,
    },
    /// A revolute or prismatic joint without `<limit>`: treated as unbounded.
    MissingLimit {
        /// The joint.
        joint: String,
    },
    /// A `<collision>` whose `<mesh scale>` is not three numbers (urdfdom drops such a
    /// collision): left out of the contact model.
    MalformedCollision {
        /// The link declaring it.
        link: String,
        /// What is wrong.
        reason: String,
    },
    /// A `<visual>` left out of [`Loaded::visuals`](crate::Loaded::visuals) (malformed, or a
    /// size ≤ 0), or kept with nothing to draw (a mesh file missing or unreadable).
    Visual {
        /// The link declaring it.
        link: String,
        /// What is wrong.
        reason: String,
    },
    /// A joint whose `<axis>` element is repeated identically (urdfdom reads the first); the
    /// repeat is ignored.
    DuplicateAxis {
        /// The joint.
        joint: String,
    },
    /// A position limit beyond ±[`MAX_MAGNITUDE`](crate::MAX_MAGNITUDE) (files write
    /// "unbounded" as ±1e16): treated as ±∞.
    UnboundedLimit {
        /// The joint.
        joint: String,
        /// `"lower limit"` or `"upper limit"`.
        what: &'static str,
        /// The value read.
        value: f64,
    },
    /// A body whose merged inertia is not physical, but harmless to the dynamics: principal
    /// moments breaking the triangle inequality, or a negative eigenvalue within the tolerance
    /// scaled by the body's mass and size. Loaded as is, or repaired under
    /// [`InertiaPolicy::Repair`](crate::InertiaPolicy::Repair).
    NonPhysicalInertia {
        /// Every link of the body (the body's own link first).
        links: Vec<String>,
        /// The principal moments read, ascending (kg·m²).
        moments: [f64; 3],
        /// The moments after repair (`None`: loaded as is).
        repaired: Option<[f64; 3]>,
    },
}

impl fmt::Display for ModelWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelWarning::MissingMesh { link, path } => {
                write!(f, "link `{link}`: collision mesh file `{path}` not found")
            }
            ModelWarning::UnreadableMesh { link, path, reason } => write!(
                f,
                "link `{link}`: collision mesh `{path}` not used: {reason}"
            ),
            ModelWarning::MissingLimit { joint } => {
                write!(f, "joint `{joint}` has no <limit>: treated as unbounded")
            }
            ModelWarning::MalformedCollision { link, reason } => {
                write!(f, "link `{link}`: a <collision> left out: {reason}")
            }
            ModelWarning::Visual { link, reason } => {
                write!(f, "link `{link}`: <visual>: {reason}")
            }
            ModelWarning::DuplicateAxis { joint } => {
                write!(
                    f,
                    "joint `{joint}` repeats its <axis>: the repeat is ignored"
                )
            }
            ModelWarning::UnboundedLimit { joint, what, value } => write!(
                f,
                "joint `{joint}` has {what} {value:e} beyond ±{:e}: treated as unbounded",
                crate::MAX_MAGNITUDE
            ),
            ModelWarning::NonPhysicalInertia {
                links,
                moments: [a, b, c],
                repaired,
            } => {
                write!(f, "link `{}`", links[0])?;
                if links.len() > 1 {
                    write!(f, " (with welded links `{}`)", links[1..].join("`, `"))?;
                }
                write!(
                    f,
                    ": principal moments of inertia [{a:e}, {b:e}, {c:e}] kg·m² are not physical ("
                )?;
                if *a < 0.0 {
                    write!(f, "smallest negative")?;
                }
                if a + b < *c {
                    if *a < 0.0 {
                        write!(f, "; ")?;
                    }
                    write!(f, "a + b < c by {:e}", c - a - b)?;
                }
                match repaired {
                    None => write!(f, "); loaded as is"),
                    Some([a, b, c]) => {
                        write!(f, "); repaired to [{a:e}, {b:e}, {c:e}]")
                    }
                }
            }
        }
    }
}
