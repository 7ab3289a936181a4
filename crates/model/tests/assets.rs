//! The shipped assets: the Unitree A1 (checked against the pybullet_data reference) and arm7.

use std::path::{Path, PathBuf};

use lunar_model::{BaseKind, JointType, LUNAR_GRAVITY, Model, Shape};
use nalgebra::{Matrix3, Vector3};
use num_dual::Dual64;

fn asset(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../assets")
        .join(rel)
}

fn a1(base: BaseKind) -> Model<f64> {
    let loaded = Model::from_urdf_file(asset("a1/a1.urdf"), base).expect("A1 asset loads");
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    loaded.model
}

const LEGS: [&str; 4] = ["FR", "FL", "RR", "RL"];

#[test]
fn a1_floating_layout() {
    let m = a1(BaseKind::Floating);
    assert_eq!((m.nq, m.nv), (19, 18));
    assert_eq!(m.nbodies(), 13);
    assert_eq!(m.frames.len(), 22);
    assert!((m.total_mass() - 12.458).abs() < 1e-9, "{}", m.total_mass());
    assert_eq!(m.gravity, Vector3::new(0.0, 0.0, -LUNAR_GRAVITY));
    let expected: Vec<String> = LEGS
        .iter()
        .flat_map(|l| ["hip", "upper", "lower"].map(|j| format!("{l}_{j}_joint")))
        .collect();
    assert_eq!(m.joint_names, expected);
    assert_eq!(m.bodies[0].name, "trunk");
    assert_eq!(m.bodies[0].joint, JointType::FreeFlyer);
    for (k, name) in m.joint_names.iter().enumerate() {
        let b = m.joint_index(name).unwrap();
        assert_eq!((m.bodies[b].idx_q, m.bodies[b].idx_v), (7 + k, 6 + k));
        assert!(m.bodies[b].parent.unwrap() < b);
    }
    // Hip axis x, thigh and knee axis y; nominal geometry.
    let fr_hip = &m.bodies[m.body_index("FR_hip").unwrap()];
    assert_eq!(fr_hip.joint, JointType::Revolute { axis: Vector3::x() });
    assert_eq!(
        fr_hip.parent_from_joint.translation,
        Vector3::new(0.183, -0.047, 0.0)
    );
    assert_eq!(fr_hip.limits.effort, 20.0);
    let rl_upper = &m.bodies[m.body_index("RL_upper").unwrap()];
    assert_eq!(rl_upper.joint, JointType::Revolute { axis: Vector3::y() });
    assert_eq!(
        rl_upper.parent_from_joint.translation,
        Vector3::new(0.0, 0.08505, 0.0)
    );
    // Collisions: trunk box; per leg hip + shoulder cylinders, thigh box, calf box + foot sphere.
    let ncoll: usize = m.bodies.iter().map(|b| b.collisions.len()).sum();
    assert_eq!(ncoll, 1 + 4 * 5);
}

#[test]
fn a1_fixed_base() {
    let m = a1(BaseKind::Fixed);
    assert_eq!((m.nq, m.nv), (12, 12));
    assert_eq!(m.bodies[0].joint, JointType::Fixed);
    assert_eq!(m.bodies[m.joint_index("FR_hip_joint").unwrap()].idx_q, 0);
    assert!((m.total_mass() - 12.458).abs() < 1e-9);
}

#[test]
fn a1_foot_frames() {
    let m = a1(BaseKind::Floating);
    for leg in LEGS {
        let f = &m.frames[m.frame_index(&format!("{leg}_toe")).unwrap()];
        assert_eq!(f.body, m.body_index(&format!("{leg}_lower")).unwrap());
        assert_eq!(f.body_from_frame.translation, Vector3::new(0.0, 0.0, -0.2));
        assert_eq!(f.body_from_frame.rotation, Matrix3::identity());
        let calf = &m.bodies[f.body];
        let foot = calf.collisions.iter().find(|c| c.link == f.name).unwrap();
        assert_eq!(foot.shape, Shape::Sphere { radius: 0.02 });
        assert_eq!(
            foot.body_from_shape.translation,
            Vector3::new(0.0, 0.0, -0.2)
        );
        // Merged: calf 0.166 + foot 0.06.
        assert!((calf.inertia.mass - 0.226).abs() < 1e-12);
    }
    // The collision-only shoulder sits 0.081 m outboard on the hip body.
    let f = &m.frames[m.frame_index("FL_upper_shoulder").unwrap()];
    assert_eq!(f.body, m.body_index("FL_hip").unwrap());
    assert_eq!(f.body_from_frame.translation, Vector3::new(0.0, 0.081, 0.0));
    assert_eq!(m.frames[m.frame_index("imu_link").unwrap()].body, 0);
    assert_eq!(m.frame_index("nope"), None);
}

fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-12
}

fn close_m<const R: usize, const C: usize>(
    a: &nalgebra::SMatrix<f64, R, C>,
    b: &nalgebra::SMatrix<f64, R, C>,
) -> bool {
    a.iter().zip(b.iter()).all(|(x, y)| close(*x, *y))
}

/// Our authored asset reproduces the pybullet_data A1 (the shared reference) to 1e-12.
#[test]
fn a1_matches_shared_reference() {
    // The shared reference sits beside the clone (`<dir>/shared` next to `<dir>/<clone>`), in
    // development as in CI; a missing copy is a failure, not a skip.
    let reference =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/reference/a1/a1.urdf");
    assert!(
        reference.is_file(),
        "reference A1 not found at {} (copy the shared reference directory beside the clone)",
        reference.display()
    );
    let r = Model::from_urdf_file(&reference, BaseKind::Floating).unwrap();
    // its visual meshes are not beside it: a visual warning each, nothing else
    let (visual, other): (Vec<_>, Vec<_>) = r
        .warnings
        .iter()
        .partition(|w| matches!(w, lunar_model::ModelWarning::Visual { .. }));
    assert!(other.is_empty(), "{other:?}");
    let meshes = r
        .visuals
        .iter()
        .filter(|v| matches!(v.shape, lunar_model::Shape::Mesh { .. }))
        .count();
    assert_eq!((visual.len(), meshes), (13, 13), "{visual:?}");
    let r = r.model;
    let m = a1(BaseKind::Floating);
    assert_eq!((m.nq, m.nv, m.nbodies()), (r.nq, r.nv, r.nbodies()));
    assert_eq!(m.joint_names, r.joint_names);
    assert!(close(m.total_mass(), r.total_mass()));
    for (a, b) in m.bodies.iter().zip(&r.bodies) {
        let ctx = &a.name;
        assert_eq!(
            (&a.name, a.parent, &a.joint_name),
            (&b.name, b.parent, &b.joint_name)
        );
        assert_eq!((a.idx_q, a.idx_v), (b.idx_q, b.idx_v), "{ctx}");
        assert_eq!(a.joint, b.joint, "{ctx}");
        assert!(
            close_m(&a.parent_from_joint.rotation, &b.parent_from_joint.rotation),
            "{ctx}"
        );
        assert!(
            close_m(
                &a.parent_from_joint.translation,
                &b.parent_from_joint.translation
            ),
            "{ctx}"
        );
        assert!(close(a.inertia.mass, b.inertia.mass), "{ctx}");
        assert!(close_m(&a.inertia.com, &b.inertia.com), "{ctx}");
        assert!(
            close_m(&a.inertia.inertia_com, &b.inertia.inertia_com),
            "{ctx}"
        );
        let (la, lb) = (a.limits, b.limits);
        for (x, y) in [
            (la.lower, lb.lower),
            (la.upper, lb.upper),
            (la.velocity, lb.velocity),
            (la.effort, lb.effort),
            (la.damping, lb.damping),
            (la.friction, lb.friction),
        ] {
            assert!(close(x, y), "{ctx}: {la:?} vs {lb:?}");
        }
        // The reference also has a 1 mm collision box on imu_link, left out of our asset.
        let rc: Vec<_> = b
            .collisions
            .iter()
            .filter(|c| c.link != "imu_link")
            .collect();
        assert_eq!(a.collisions.len(), rc.len(), "{ctx}");
        for (ca, cb) in a.collisions.iter().zip(rc) {
            assert_eq!((&ca.link, &ca.shape), (&cb.link, &cb.shape), "{ctx}");
            assert!(close_m(
                &ca.body_from_shape.rotation,
                &cb.body_from_shape.rotation
            ));
            assert!(close_m(
                &ca.body_from_shape.translation,
                &cb.body_from_shape.translation
            ));
        }
    }
    assert_eq!(m.frames.len(), r.frames.len());
    for (a, b) in m.frames.iter().zip(&r.frames) {
        assert_eq!((&a.name, a.body), (&b.name, b.body));
        assert!(close_m(
            &a.body_from_frame.rotation,
            &b.body_from_frame.rotation
        ));
        assert!(close_m(
            &a.body_from_frame.translation,
            &b.body_from_frame.translation
        ));
    }
}

#[test]
fn cast_to_dual_and_back() {
    let m = a1(BaseKind::Floating);
    let d: Model<Dual64> = m.cast();
    assert_eq!(d.total_mass().re, m.total_mass());
    assert_eq!(d.total_mass().eps, 0.0);
    assert_eq!(d.bodies[3].limits.lower.re, m.bodies[3].limits.lower);
    let back: Model<f64> = d.cast();
    assert_eq!(back, m);
    let f: Model<f32> = m.cast();
    assert!((f.total_mass() - 12.458f32).abs() < 1e-4);
    let g = m.clone().with_gravity(Vector3::new(0.0, 0.0, -9.81));
    assert_eq!(g.gravity.z, -9.81);
    assert_eq!(g.bodies, m.bodies);
}

#[test]
fn arm7_loads() {
    let loaded = Model::from_urdf_file(asset("arm7/arm7.urdf"), BaseKind::Fixed).unwrap();
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    let m = loaded.model;
    assert_eq!((m.nq, m.nv, m.nbodies()), (7, 7, 8));
    assert_eq!(
        m.joint_names,
        (1..=7).map(|i| format!("joint{i}")).collect::<Vec<_>>()
    );
    assert!((m.total_mass() - 15.7).abs() < 1e-12);
    let b3 = &m.bodies[m.joint_index("joint3").unwrap()];
    assert_eq!(
        b3.joint,
        JointType::Revolute {
            axis: Vector3::new(0.0, 0.6, 0.8)
        }
    );
    assert!(matches!(m.bodies[4].joint, JointType::Prismatic { .. }));
    assert!(matches!(m.bodies[5].joint, JointType::Continuous { .. }));
    assert_eq!(m.bodies[5].limits.lower, f64::NEG_INFINITY);
    let tool = &m.frames[m.frame_index("tool").unwrap()];
    let tcp = &m.frames[m.frame_index("tcp").unwrap()];
    assert_eq!((tool.body, tcp.body), (7, 7));
    assert!((m.bodies[7].inertia.mass - 0.7).abs() < 1e-12);
}
