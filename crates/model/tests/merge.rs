//! Fixed-link merging against a hand-computed result.

use std::f64::consts::FRAC_PI_2;

use lunar_model::{BaseKind, Model, Shape};
use nalgebra::{Matrix3, Vector3};

/// Root `a` (1 kg, com (0.1,0,0), principal (0.01,0.02,0.03) yawed 90° → diag(0.02,0.01,0.03)),
/// fixed child `b` at (0,0,1) rolled 90° (3 kg, com (0,0.2,0) in b → (0,0,1.2) in a; principal
/// (0.04,0.05,0.06) → diag(0.04,0.06,0.05) in a), a massless fixed child `d`, and a revolute
/// child `c` of `b` at (0.5,0,0) in b.
const URDF: &str = r#"
<robot name="merge">
  <link name="a">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <link name="b">
    <inertial>
      <origin xyz="0 0.2 0"/>
      <mass value="3"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.06"/>
    </inertial>
    <collision>
      <origin xyz="0 0.1 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <link name="c">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="d"/>
  <joint name="ab" type="fixed">
    <origin xyz="0 0 1" rpy="1.5707963267948966 0 0"/>
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="bc" type="revolute">
    <origin xyz="0.5 0 0"/>
    <parent link="b"/>
    <child link="c"/>
    <axis xyz="0 0 2"/>
    <limit lower="-1" upper="1" velocity="3"/>
  </joint>
  <joint name="ad" type="fixed">
    <origin xyz="5 5 5"/>
    <parent link="a"/>
    <child link="d"/>
  </joint>
</robot>"#;

#[test]
fn merged_inertia_matches_hand_computation() {
    let loaded = Model::from_urdf_str(URDF, BaseKind::Fixed).unwrap();
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    let m = loaded.model;
    assert_eq!(m.nbodies(), 2);
    let i = &m.bodies[0].inertia;
    assert!((i.mass - 4.0).abs() < 1e-15);
    assert!((i.com - Vector3::new(0.025, 0.0, 0.9)).norm() < 1e-14);
    // Σ I_i + m_i (|d_i|² E − d_i d_iᵀ), d_1 = (0.075,0,−0.9), d_2 = (−0.025,0,0.3).
    let expected = Matrix3::new(1.14, 0.0, 0.09, 0.0, 1.1575, 0.0, 0.09, 0.0, 0.0875);
    assert!(
        (i.inertia_com - expected).abs().max() < 1e-14,
        "{}",
        i.inertia_com
    );
}

#[test]
fn merged_placements_compose() {
    let m = Model::from_urdf_str(URDF, BaseKind::Fixed).unwrap().model;
    let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), FRAC_PI_2).into_inner();
    // Frame b on body 0.
    let fb = &m.frames[m.frame_index("b").unwrap()];
    assert_eq!(fb.body, 0);
    assert!((fb.body_from_frame.rotation - rx).abs().max() < 1e-15);
    assert_eq!(fb.body_from_frame.translation, Vector3::new(0.0, 0.0, 1.0));
    // Massless d is a frame only.
    let fd = &m.frames[m.frame_index("d").unwrap()];
    assert_eq!(
        (fd.body, fd.body_from_frame.translation),
        (0, Vector3::new(5.0, 5.0, 5.0))
    );
    // b's collision moved to body 0: (0,0.1,0) in b → (0,0,1.1).
    let col = &m.bodies[0].collisions[0];
    assert_eq!(
        (col.link.as_str(), &col.shape),
        ("b", &Shape::Sphere { radius: 0.05 })
    );
    assert!((col.body_from_shape.translation - Vector3::new(0.0, 0.0, 1.1)).norm() < 1e-15);
    // c's joint frame: R_x(90)·(0.5,0,0) + (0,0,1); axis normalised.
    let c = &m.bodies[1];
    assert_eq!((c.parent, c.joint_name.as_str()), (Some(0), "bc"));
    assert!((c.parent_from_joint.translation - Vector3::new(0.5, 0.0, 1.0)).norm() < 1e-15);
    assert!((c.parent_from_joint.rotation - rx).abs().max() < 1e-15);
    assert_eq!(c.joint.axis(), Some(Vector3::z()));
    assert_eq!(
        (c.limits.lower, c.limits.upper, c.limits.velocity),
        (-1.0, 1.0, 3.0)
    );
    // Omitted effort (0 in urdf-rs) means "no limit".
    assert_eq!(c.limits.effort, f64::INFINITY);
    assert_eq!(m.nq, 1);
}
