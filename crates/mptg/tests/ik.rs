//! Two-link IK/FK: round trip, A1 sign conventions, nominal pose, reach errors, model reading.

use lunar_model::{
    BaseKind, Body, Frame, Inertia, JointLimits, JointType, Model, Placement, Scalar,
};
use lunar_mptg::{Culprit, LegGeometry, LegJoint, MptgError};
use nalgebra::Vector3;

#[test]
fn round_trip_over_the_reachable_workspace() {
    let g = LegGeometry::a1();
    let (lo, hi) = g.reach();
    let mut n = 0;
    let mut worst: f64 = 0.0;
    // Annulus: distances from just outside the folded leg to just inside the straight leg,
    // all directions; keep the poses within the A1 joint limits.
    for i in 0..=60 {
        let d = lo + 1e-4 + (hi - lo - 2e-4) * i as f64 / 60.0;
        for j in 0..360 {
            let a = std::f64::consts::TAU * j as f64 / 360.0;
            let p = (d * a.sin(), -d * a.cos());
            let (thigh, knee) = g.ik(p).unwrap();
            assert!(
                (-std::f64::consts::PI..=0.0).contains(&knee),
                "knee branch {knee}"
            );
            let (x, z) = g.fk(thigh, knee);
            worst = worst.max((x - p.0).hypot(z - p.1));
            if g.check_limits(thigh, knee, Culprit::Query).is_ok() {
                n += 1;
            }
        }
    }
    assert!(worst <= 1e-9, "FK(IK(p)) error {worst:e} m");
    assert!(n > 5000, "only {n} grid poses within the joint limits");
}

#[test]
fn round_trip_within_joint_limits_from_joint_space() {
    // Sample joint space inside the limits: IK(FK(q)) = q on the knee-backward branch.
    let g = LegGeometry::a1();
    for i in 0..=40 {
        let knee = g.knee_limits.0 + (g.knee_limits.1 - g.knee_limits.0) * i as f64 / 40.0;
        for j in 0..=40 {
            let thigh = -1.0 + 3.0 * j as f64 / 40.0;
            let p = g.fk(thigh, knee);
            let (t2, k2) = g.ik(p).unwrap();
            assert!(
                (t2 - thigh).abs() < 1e-9 && (k2 - knee).abs() < 1e-9,
                "{thigh} {knee}"
            );
        }
    }
}

#[test]
fn a1_sign_conventions() {
    let g = LegGeometry::a1();
    // (0, 0): straight down.
    let (x, z) = g.fk(0.0, 0.0);
    assert!(x.abs() < 1e-15 && (z + 0.4).abs() < 1e-15);
    // A positive thigh angle swings the straight leg toward −x.
    let (x, _) = g.fk(0.3, 0.0);
    assert!(x < 0.0);
    // Nominal pose: foot directly under the thigh joint at z = −0.4 cos 0.9.
    let (x, z) = g.fk(0.9, -1.8);
    assert!(x.abs() < 1e-15);
    assert!((z + 0.4 * 0.9f64.cos()).abs() < 1e-15);
    assert!((z + 0.2486).abs() < 1e-4);
}

#[test]
fn nominal_ik() {
    let g = LegGeometry::a1();
    let z = -0.4 * 0.9f64.cos();
    let (thigh, knee) = g.ik((0.0, z)).unwrap();
    assert!(
        (thigh - 0.9).abs() < 1e-12 && (knee + 1.8).abs() < 1e-12,
        "{thigh} {knee}"
    );
    let (thigh, knee) = g.ik((0.0, -0.2486)).unwrap();
    assert!(
        (thigh - 0.9).abs() < 1e-3 && (knee + 1.8).abs() < 1e-3,
        "{thigh} {knee}"
    );
}

#[test]
fn ik_out_of_reach_and_nan() {
    let g = LegGeometry::a1();
    for p in [(0.0, -0.41), (0.3, -0.3), (f64::NAN, -0.2)] {
        match g.ik(p) {
            Err(MptgError::OutOfReach {
                at: Culprit::Query,
                max,
                ..
            }) => assert_eq!(max, 0.4),
            other => panic!("{p:?}: {other:?}"),
        }
    }
    // The exact boundary is fine (straight leg).
    let (thigh, knee) = g.ik((0.0, -0.4)).unwrap();
    assert!(thigh.abs() < 1e-12 && knee.abs() < 1e-6);
}

#[test]
fn limit_check_names_the_joint() {
    let g = LegGeometry::a1();
    let err = g
        .check_limits(0.9, -0.5, Culprit::Sample { t: 0.25 })
        .unwrap_err();
    match &err {
        MptgError::JointLimit { joint, value, .. } => {
            assert_eq!(*joint, LegJoint::Knee);
            assert_eq!(*value, -0.5);
        }
        other => panic!("{other:?}"),
    }
    let msg = err.to_string();
    assert!(msg.contains("knee") && msg.contains("t = 0.25"), "{msg}");
    let err = g.check_limits(-1.2, -1.8, Culprit::Query).unwrap_err();
    assert!(err.to_string().contains("thigh"), "{err}");
}

fn revolute(axis: Vector3<f64>) -> JointType<f64> {
    JointType::Revolute { axis }
}

fn body(
    name: &str,
    parent: Option<usize>,
    joint_name: &str,
    joint: JointType<f64>,
    xyz: Vector3<f64>,
    idx: usize,
    limits: (f64, f64),
) -> Body<f64> {
    let mut l = JointLimits::unbounded();
    l.lower = limits.0;
    l.upper = limits.1;
    Body {
        name: name.into(),
        parent,
        joint_name: joint_name.into(),
        joint,
        parent_from_joint: Placement::new(nalgebra::Matrix3::identity(), xyz),
        inertia: Inertia::zero(),
        idx_q: idx,
        idx_v: idx,
        limits: l,
        collisions: vec![],
    }
}

#[test]
fn geometry_from_the_a1_urdf() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/a1/a1.urdf");
    let loaded = Model::from_urdf_file(&path, BaseKind::Floating).unwrap();
    for leg in lunar_mptg::LEGS {
        let g = LegGeometry::from_model(&loaded.model, leg).unwrap();
        assert_eq!(g, LegGeometry::a1(), "{leg}");
    }
}

/// A one-leg A1-like model (trunk, FR hip, thigh, calf, toe frame) built by hand.
#[allow(clippy::approx_constant)] // the URDF's literal −1.0471975512
fn one_leg(knee_xyz: Vector3<f64>, toe_xyz: Vector3<f64>, knee_axis: Vector3<f64>) -> Model<f64> {
    let bodies = vec![
        body(
            "trunk",
            None,
            "root",
            JointType::FreeFlyer,
            Vector3::zeros(),
            0,
            (0.0, 0.0),
        ),
        body(
            "FR_hip",
            Some(0),
            "FR_hip_joint",
            revolute(Vector3::x()),
            Vector3::new(0.183, -0.047, 0.0),
            7,
            (-0.802851455917, 0.802851455917),
        ),
        body(
            "FR_upper",
            Some(1),
            "FR_upper_joint",
            revolute(Vector3::y()),
            Vector3::new(0.0, -0.08505, 0.0),
            8,
            (-1.0471975512, 4.18879020479),
        ),
        body(
            "FR_lower",
            Some(2),
            "FR_lower_joint",
            revolute(knee_axis),
            knee_xyz,
            9,
            (-2.69653369433, -0.916297857297),
        ),
    ];
    let frames = vec![Frame {
        name: "FR_toe".into(),
        body: 3,
        body_from_frame: Placement::new(nalgebra::Matrix3::identity(), toe_xyz),
    }];
    Model {
        name: "a1_leg".into(),
        base: BaseKind::Floating,
        bodies,
        frames,
        joint_names: vec![
            "FR_hip_joint".into(),
            "FR_upper_joint".into(),
            "FR_lower_joint".into(),
        ],
        nq: 10,
        nv: 9,
        gravity: Vector3::new(0.0, 0.0, -1.633),
    }
}

#[test]
fn geometry_from_model() {
    let down = Vector3::new(0.0, 0.0, -0.2);
    let m = one_leg(down, down, Vector3::y());
    let g = LegGeometry::from_model(&m, "FR").unwrap();
    assert_eq!(g, LegGeometry::a1());
    // Wrong leg name, wrong axis, off-axis foot: Geometry errors naming the leg.
    let e = LegGeometry::from_model(&m, "RL").unwrap_err();
    assert!(
        matches!(&e, MptgError::Geometry { leg, .. } if leg == "RL"),
        "{e}"
    );
    assert!(e.to_string().contains("RL_lower_joint"), "{e}");
    let m = one_leg(down, down, -Vector3::y());
    let e = LegGeometry::from_model(&m, "FR").unwrap_err();
    assert!(
        e.to_string().contains("FR_lower_joint") && e.to_string().contains("+y"),
        "{e}"
    );
    let m = one_leg(down, Vector3::new(0.01, 0.0, -0.2), Vector3::y());
    let e = LegGeometry::from_model(&m, "FR").unwrap_err();
    assert!(e.to_string().contains("foot"), "{e}");
}

#[test]
fn ik_is_generic_over_scalar() {
    // f32 path compiles and agrees roughly with f64.
    let g = LegGeometry::a1();
    let (t32, k32) = g.ik_scalar((0.0f32, -0.2486f32)).unwrap();
    let (t64, k64) = g.ik((0.0, -0.2486)).unwrap();
    assert!((t32.val() - t64).abs() < 1e-5 && (k32.val() - k64).abs() < 1e-5);
}
