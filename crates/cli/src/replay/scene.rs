//! The replay page's data: the robot's shapes, the terrain and the rollouts' frames, as the
//! JSON the page's script reads (`crates/cli/web/src/replay.js`).
//!
//! Frames are sampled from the recorded control steps (every `stride`-th, the last always
//! kept). Each frame stores the configuration q (base position, base quaternion
//! `[qx qy qz qw]`, joint angles), rounded to [`Q_QUANTUM`]; the page places the links by
//! forward kinematics over the tree given in [`BodyView`] (parent, joint placement, axis), as
//! `lunar_dynamics::forward_kinematics_placements` does. Contact points and forces are
//! rounded to [`FORCE_QUANTUM`] (m, N).

use lunar_model::{JointType, Model, Placement, Shape, Visual};
use nalgebra::{Rotation3, UnitQuaternion};
use serde::Serialize;

use crate::commands::render::Frame;

/// Rounding of the configuration (m, rad, quaternion components): small enough that every
/// link's position from the rounded q is within 1e-6 m of the exact one (levers < 1 m).
pub const Q_QUANTUM: f64 = 1e-7;
/// Rounding of the fixed placements of shapes and joints (m, quaternion components).
pub const PLACEMENT_QUANTUM: f64 = 1e-9;
/// Rounding of contact points (m) and forces (N).
pub const FORCE_QUANTUM: f64 = 1e-3;
/// Rounding of frame times (s).
pub const TIME_QUANTUM: f64 = 1e-4;

/// `x` rounded to a multiple of `quantum` (a power of ten ≤ 1): the nearest double to that
/// decimal, so JSON writes it in few digits.
fn round(x: f64, quantum: f64) -> f64 {
    let per_unit = (1.0 / quantum).round();
    (x * per_unit).round() / per_unit
}

/// One shape of a body, in the body frame.
#[derive(Clone, Debug, Serialize)]
pub struct ShapeView {
    /// `collision` or `visual`.
    pub role: &'static str,
    /// `box` (size: full extents x y z), `sphere` (radius), `cylinder` / `capsule` (radius,
    /// length along the shape's z), `hull` (points).
    pub kind: &'static str,
    pub size: Vec<f64>,
    /// Hull vertices (m, shape frame); empty for the other kinds.
    pub points: Vec<[f64; 3]>,
    /// `body_from_shape`: translation (m) and quaternion `[x y z w]`.
    pub p: [f64; 3],
    pub q: [f64; 4],
}

/// A body: its name, place in the tree, joint and shapes.
#[derive(Clone, Debug, Serialize)]
pub struct BodyView {
    pub name: String,
    /// Parent body index, -1 for the root.
    pub parent: i64,
    /// `free` (q: x y z qx qy qz qw), `fixed`, `revolute` or `prismatic` (q: one coordinate).
    pub joint: &'static str,
    /// Unit joint axis in the joint frame (revolute, prismatic).
    pub axis: [f64; 3],
    /// Offset of the joint's coordinates in q.
    pub idx_q: usize,
    /// `parent_from_joint`: translation (m) and quaternion `[x y z w]`.
    pub p: [f64; 3],
    pub q: [f64; 4],
    pub shapes: Vec<ShapeView>,
}

/// An axis-aligned terrain box: centre and full size (m).
#[derive(Clone, Debug, Serialize)]
pub struct BoxView {
    pub center: [f64; 3],
    pub size: [f64; 3],
}

/// The terrain: whether the ground `z ≤ 0` is there, and its boxes.
#[derive(Clone, Debug, Serialize)]
pub struct TerrainView {
    pub ground: bool,
    pub boxes: Vec<BoxView>,
}

/// One rollout's sampled frames.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Track {
    /// Who acted (shown on the page).
    pub label: String,
    /// Frame times (s), increasing.
    pub t: Vec<f64>,
    /// Stage index per frame (0 takeoff, 1 flight, 2 landing, 3 recovery).
    pub stage: Vec<u8>,
    /// Configuration per frame, flattened (frames × nq).
    pub q: Vec<f64>,
    /// Per frame: the active contacts, `[px py pz fx fy fz]` each, flattened (m, N).
    pub contacts: Vec<Vec<f64>>,
}

/// Everything the page shows.
#[derive(Clone, Debug, Serialize)]
pub struct ReplayScene {
    pub title: String,
    /// Configuration size.
    pub nq: usize,
    /// Stage names, by index.
    pub stages: [&'static str; 4],
    pub bodies: Vec<BodyView>,
    pub terrain: TerrainView,
    /// The rollout, then the ghost (if any).
    pub rollouts: Vec<Track>,
    /// Most contacts in any frame of any rollout (the page's arrow pool).
    pub max_contacts: usize,
    /// Arrow length per newton (m/N).
    pub force_scale_m_per_n: f64,
}

/// Translation and quaternion `[x y z w]` of a placement, rounded.
fn pose(x: &Placement<f64>) -> ([f64; 3], [f64; 4]) {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(x.rotation));
    let t = x.translation;
    let r = |v: f64| round(v, PLACEMENT_QUANTUM);
    ([r(t.x), r(t.y), r(t.z)], [r(q.i), r(q.j), r(q.k), r(q.w)])
}

/// The page's view of `shape` at `body_from_shape`; `None` for a mesh that was not loaded.
fn shape_view(
    role: &'static str,
    shape: &Shape<f64>,
    body_from_shape: &Placement<f64>,
) -> Option<ShapeView> {
    let (kind, size, points) = match shape {
        Shape::Sphere { radius } => ("sphere", vec![*radius], vec![]),
        Shape::Cuboid { half_extents: h } => ("box", vec![2.0 * h.x, 2.0 * h.y, 2.0 * h.z], vec![]),
        Shape::Cylinder { radius, length } => ("cylinder", vec![*radius, *length], vec![]),
        Shape::Capsule { radius, length } => ("capsule", vec![*radius, *length], vec![]),
        Shape::ConvexHull { points, .. } => (
            "hull",
            vec![],
            points.iter().map(|p| [p.x, p.y, p.z]).collect(),
        ),
        Shape::Mesh { .. } => return None,
    };
    let (p, q) = pose(body_from_shape);
    Some(ShapeView {
        role,
        kind,
        size,
        points,
        p,
        q,
    })
}

/// Every body's collision shapes, then the visuals of the links merged into it (placed
/// through `Model::frames`).
pub fn bodies(model: &Model<f64>, visuals: &[Visual]) -> Vec<BodyView> {
    let mut out: Vec<BodyView> = model
        .bodies
        .iter()
        .map(|b| {
            let (joint, axis) = match b.joint {
                JointType::FreeFlyer => ("free", [0.0; 3]),
                JointType::Fixed => ("fixed", [0.0; 3]),
                JointType::Revolute { axis } | JointType::Continuous { axis } => {
                    ("revolute", [axis.x, axis.y, axis.z])
                }
                JointType::Prismatic { axis } => ("prismatic", [axis.x, axis.y, axis.z]),
            };
            let (p, q) = pose(&b.parent_from_joint);
            BodyView {
                name: b.name.clone(),
                parent: b.parent.map_or(-1, |p| p as i64),
                joint,
                axis,
                idx_q: b.idx_q,
                p,
                q,
                shapes: b
                    .collisions
                    .iter()
                    .filter_map(|c| shape_view("collision", &c.shape, &c.body_from_shape))
                    .collect(),
            }
        })
        .collect();
    for v in visuals {
        let Some(f) = model.frames.iter().find(|f| f.name == v.link) else {
            continue;
        };
        let body_from_shape = f.body_from_frame.compose(&v.link_from_shape);
        if let Some(s) = shape_view("visual", &v.shape, &body_from_shape) {
            out[f.body].shapes.push(s);
        }
    }
    out
}

/// Frame indices kept: every `stride`-th from 0, and the last.
pub fn sample(n: usize, stride: usize) -> Vec<usize> {
    let stride = stride.max(1);
    let mut keep: Vec<usize> = (0..n).step_by(stride).collect();
    if n > 0 && keep.last() != Some(&(n - 1)) {
        keep.push(n - 1);
    }
    keep
}

/// The sampled frames of a rollout.
pub fn track(frames: &[Frame], stride: usize, label: String) -> Track {
    let keep = sample(frames.len(), stride);
    let mut tr = Track {
        label,
        t: Vec::with_capacity(keep.len()),
        stage: Vec::with_capacity(keep.len()),
        q: Vec::with_capacity(keep.len() * frames.first().map_or(0, |f| f.q.len())),
        contacts: Vec::with_capacity(keep.len()),
    };
    for &k in &keep {
        let f = &frames[k];
        tr.t.push(round(f.t, TIME_QUANTUM));
        tr.stage.push(f.stage.index() as u8);
        tr.q.extend(f.q.iter().map(|&x| round(x, Q_QUANTUM)));
        tr.contacts.push(
            f.contacts
                .iter()
                .flat_map(|c| c.iter().map(|&x| round(x, FORCE_QUANTUM)))
                .collect(),
        );
    }
    tr
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sampling_keeps_every_stride_th_frame_and_the_last() {
        assert_eq!(sample(7, 3), vec![0, 3, 6]);
        assert_eq!(sample(8, 3), vec![0, 3, 6, 7]);
        assert_eq!(sample(1, 2), vec![0]);
        assert!(sample(0, 2).is_empty());
    }

    #[test]
    fn rounding_keeps_positions_within_half_a_quantum() {
        for x in [0.123_456_789, -3.999_999_95, 1e-9, 2.5e-7] {
            let r = round(x, Q_QUANTUM);
            assert!((r - x).abs() <= 0.5 * Q_QUANTUM + 1e-15, "{x} → {r}");
            let text = serde_json::to_string(&r).unwrap();
            assert!(text.len() <= 11, "{x} → {text}");
        }
    }
}
