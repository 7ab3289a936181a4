//! Programmatic test models (no URDF needed): seeded random trees and the repository's A1.
//! Test support only (it panics and compiles in repository paths): not part of the library.

use lunar_model::{
    BaseKind, Body, Frame, Inertia, JointLimits, JointType, LUNAR_GRAVITY, Model, Placement,
};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn limits(lower: f64, upper: f64) -> JointLimits<f64> {
    JointLimits {
        lower,
        upper,
        velocity: f64::INFINITY,
        effort: f64::INFINITY,
        damping: 0.0,
        friction: 0.0,
    }
}

fn frame(name: &str, body: usize, body_from_frame: Placement<f64>) -> Frame<f64> {
    Frame {
        name: name.into(),
        body,
        body_from_frame,
    }
}

fn placement(t: [f64; 3]) -> Placement<f64> {
    Placement {
        rotation: Matrix3::identity(),
        translation: Vector3::from(t),
    }
}

/// Assemble bodies (already with `parent`, `joint`, `parent_from_joint`, `inertia`) into a
/// model: fills `idx_q`, `idx_v`, `nq`, `nv`, `joint_names`, and a frame per body.
fn finish(
    name: &str,
    base: BaseKind,
    mut bodies: Vec<Body<f64>>,
    mut frames: Vec<Frame<f64>>,
) -> Model<f64> {
    let (mut nq, mut nv) = (0, 0);
    let mut joint_names = Vec::new();
    for (i, b) in bodies.iter_mut().enumerate() {
        b.idx_q = nq;
        b.idx_v = nv;
        nq += b.joint.nq();
        nv += b.joint.nv();
        if i > 0 && b.joint.nv() > 0 {
            joint_names.push(b.joint_name.clone());
        }
    }
    let mut all: Vec<Frame<f64>> = bodies
        .iter()
        .enumerate()
        .map(|(i, b)| {
            frame(
                &b.name,
                i,
                Placement {
                    rotation: Matrix3::identity(),
                    translation: Vector3::zeros(),
                },
            )
        })
        .collect();
    all.append(&mut frames);
    Model {
        name: name.into(),
        base,
        bodies,
        frames: all,
        joint_names,
        nq,
        nv,
        gravity: Vector3::new(0.0, 0.0, -LUNAR_GRAVITY),
    }
}

fn body(
    name: &str,
    parent: Option<usize>,
    joint: JointType<f64>,
    pj: Placement<f64>,
    inertia: Inertia<f64>,
    lim: JointLimits<f64>,
) -> Body<f64> {
    Body {
        name: name.into(),
        parent,
        joint_name: if parent.is_none() {
            "root".into()
        } else {
            format!("{name}_joint")
        },
        joint,
        parent_from_joint: pj,
        inertia,
        idx_q: 0,
        idx_v: 0,
        limits: lim,
        collisions: Vec::new(),
    }
}

/// A seeded random tree of `n_bodies` bodies (root included) with mixed joints (revolute
/// about x/y/z and about random axes, continuous, prismatic), random joint placements,
/// masses in [0.2, 2] kg and valid random inertias. One extra frame `tip_i` with a random
/// offset per body. Floating or fixed root.
pub fn random_tree(seed: u64, n_bodies: usize, base: BaseKind) -> Model<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let rand_vec = |rng: &mut ChaCha8Rng, s: f64| {
        Vector3::new(
            rng.random_range(-s..s),
            rng.random_range(-s..s),
            rng.random_range(-s..s),
        )
    };
    let rand_rot = |rng: &mut ChaCha8Rng| {
        let axis = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0f64),
        );
        UnitQuaternion::from_scaled_axis(axis * 2.0)
            .to_rotation_matrix()
            .into_inner()
    };
    let mut bodies = Vec::new();
    let mut frames = Vec::new();
    for i in 0..n_bodies {
        let m = rng.random_range(0.2..2.0);
        let s = Vector3::new(
            rng.random_range(0.001..0.05),
            rng.random_range(0.001..0.05),
            rng.random_range(0.001..0.05f64),
        );
        let r = rand_rot(&mut rng);
        // principal moments sᵢ + sⱼ satisfy the triangle inequality
        let d = Matrix3::from_diagonal(&Vector3::new(s.y + s.z, s.x + s.z, s.x + s.y)) * m;
        let inertia = Inertia {
            mass: m,
            com: rand_vec(&mut rng, 0.1),
            inertia_com: r * d * r.transpose(),
        };
        if i == 0 {
            let joint = match base {
                BaseKind::Floating => JointType::FreeFlyer,
                BaseKind::Fixed => JointType::Fixed,
            };
            bodies.push(body(
                "root",
                None,
                joint,
                placement([0.0; 3]),
                inertia,
                limits(f64::NEG_INFINITY, f64::INFINITY),
            ));
        } else {
            // bias towards chains: parent among the last few bodies
            let parent = rng.random_range(i.saturating_sub(4)..i);
            let axis = match rng.random_range(0..3) {
                0 => Vector3::x(),
                1 => Vector3::y(),
                _ => Vector3::z(),
            };
            let raxis = rand_vec(&mut rng, 1.0).normalize();
            let (joint, lim) = match rng.random_range(0..6) {
                0 | 1 => (JointType::Revolute { axis }, limits(-2.0, 2.0)),
                2 => (JointType::Revolute { axis: raxis }, limits(-2.0, 2.0)),
                3 => (
                    JointType::Continuous { axis: raxis },
                    limits(f64::NEG_INFINITY, f64::INFINITY),
                ),
                4 => (
                    JointType::Continuous { axis },
                    limits(f64::NEG_INFINITY, f64::INFINITY),
                ),
                _ => (JointType::Prismatic { axis: raxis }, limits(-0.3, 0.3)),
            };
            let pj = Placement {
                rotation: rand_rot(&mut rng),
                translation: rand_vec(&mut rng, 0.3),
            };
            bodies.push(body(
                &format!("link{i}"),
                Some(parent),
                joint,
                pj,
                inertia,
                lim,
            ));
        }
        let off = Placement {
            rotation: rand_rot(&mut rng),
            translation: rand_vec(&mut rng, 0.2),
        };
        frames.push(frame(&format!("tip{i}"), i, off));
    }
    finish(&format!("random_tree_{seed}"), base, bodies, frames)
}

/// Path of the A1 URDF in the repository (`assets/a1/a1.urdf`).
pub const A1_URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/a1/a1.urdf");
/// Path of the 7-dof arm URDF (`assets/arm7/arm7.urdf`).
pub const ARM7_URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/arm7/arm7.urdf");

/// The Unitree A1 (free flyer, 13 bodies, nq 19, nv 18) loaded from [`A1_URDF`].
/// Panics with the loader error if the file is missing or invalid.
pub fn a1() -> Model<f64> {
    match Model::from_urdf_file(A1_URDF, BaseKind::Floating) {
        Ok(l) => l.model,
        Err(e) => panic!("cannot load {A1_URDF}: {e}"),
    }
}
