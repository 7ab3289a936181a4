//! One test per rejected input: each checks the error variant and that the message names the
//! culprit. Plus the non-fatal warnings (missing mesh, missing limit).

use std::path::PathBuf;

use lunar_model::{BaseKind, Model, ModelError, ModelWarning, Shape};

fn err(xml: &str) -> ModelError {
    match Model::from_urdf_str(xml, BaseKind::Floating) {
        Ok(l) => panic!(
            "expected an error, got a model with {} bodies",
            l.model.nbodies()
        ),
        Err(e) => e,
    }
}

fn assert_names(e: &ModelError, culprit: &str) {
    let msg = e.to_string();
    assert!(
        msg.contains(culprit),
        "message `{msg}` should name `{culprit}`"
    );
}

const GOOD_INERTIAL: &str = r#"<inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>"#;

/// A two-link robot `base` → `arm` through joint `j` with the given joint body / arm inertial.
fn two_links(joint_type: &str, joint_body: &str, arm_inertial: &str) -> String {
    format!(
        r#"<robot name="r">
          <link name="base">{GOOD_INERTIAL}</link>
          <link name="arm">{arm_inertial}</link>
          <joint name="j" type="{joint_type}">
            <parent link="base"/><child link="arm"/>{joint_body}
          </joint>
        </robot>"#
    )
}

fn arm_with_mass(mass: &str) -> String {
    two_links(
        "fixed",
        "",
        &format!(
            r#"<inertial><mass value="{mass}"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>"#
        ),
    )
}

fn tmp(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name)
}

#[test]
fn missing_file() {
    let e =
        Model::from_urdf_file("/definitely/not/here/robot.urdf", BaseKind::Floating).unwrap_err();
    assert!(matches!(e, ModelError::Io { .. }), "{e:?}");
    assert_names(&e, "/definitely/not/here/robot.urdf");
}

#[test]
fn malformed_xml() {
    let e = err(r#"<robot name="r"><link name="a"></robot>"#);
    assert!(matches!(e, ModelError::Parse { .. }), "{e:?}");
    assert!(e.to_string().starts_with("malformed URDF"), "{e}");
    // From a file, the message names the file.
    let path = tmp("lunar_model_malformed.urdf");
    std::fs::write(&path, "<robot name=\"r\"><link name=\"a\"><inertial>").unwrap();
    let e = Model::from_urdf_file(&path, BaseKind::Floating).unwrap_err();
    assert!(matches!(e, ModelError::Parse { .. }), "{e:?}");
    assert_names(&e, "lunar_model_malformed.urdf");
}

#[test]
fn missing_required_attribute() {
    // urdf-rs requires <mass value>; its message is passed through.
    let e = err(
        r#"<robot name="r"><link name="a"><inertial><mass/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>"#,
    );
    assert!(matches!(e, ModelError::Parse { .. }), "{e:?}");
}

#[test]
fn undefined_parent_link() {
    let e = err(&format!(
        r#"<robot name="r"><link name="a">{GOOD_INERTIAL}</link>
           <joint name="j_bad" type="fixed"><parent link="ghost"/><child link="a"/></joint></robot>"#
    ));
    assert!(
        matches!(e, ModelError::UnknownLink { role: "parent", .. }),
        "{e:?}"
    );
    assert_names(&e, "ghost");
    assert_names(&e, "j_bad");
}

#[test]
fn undefined_child_link() {
    let e = err(&format!(
        r#"<robot name="r"><link name="a">{GOOD_INERTIAL}</link>
           <joint name="j_bad" type="fixed"><parent link="a"/><child link="phantom"/></joint></robot>"#
    ));
    assert!(
        matches!(e, ModelError::UnknownLink { role: "child", .. }),
        "{e:?}"
    );
    assert_names(&e, "phantom");
    assert_names(&e, "j_bad");
}

#[test]
fn cycle_without_root() {
    let e = err(&format!(
        r#"<robot name="r"><link name="a">{GOOD_INERTIAL}</link><link name="b">{GOOD_INERTIAL}</link>
           <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
           <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>"#
    ));
    assert!(matches!(e, ModelError::Cycle { .. }), "{e:?}");
    assert!(
        e.to_string().contains("`a`") || e.to_string().contains("`b`"),
        "{e}"
    );
}

/// Regression (fuzzing): the cycle error names every joint on the loop, so the joint that
/// closed it is named wherever the walk enters the loop.
#[test]
fn cycle_names_every_joint_on_the_loop() {
    let e = err(&format!(
        r#"<robot name="r"><link name="root">{GOOD_INERTIAL}</link>
           <link name="a">{GOOD_INERTIAL}</link><link name="b">{GOOD_INERTIAL}</link><link name="c">{GOOD_INERTIAL}</link>
           <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
           <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
           <joint name="ca" type="fixed"><parent link="c"/><child link="a"/></joint></robot>"#
    ));
    let msg = e.to_string();
    for j in ["`ab`", "`bc`", "`ca`"] {
        assert!(msg.contains(j), "{msg}");
    }
}

#[test]
fn cycle_beside_a_root() {
    let e = err(&format!(
        r#"<robot name="r"><link name="root">{GOOD_INERTIAL}</link>
           <link name="p">{GOOD_INERTIAL}</link><link name="q">{GOOD_INERTIAL}</link>
           <joint name="pq" type="fixed"><parent link="p"/><child link="q"/></joint>
           <joint name="qp" type="fixed"><parent link="q"/><child link="p"/></joint></robot>"#
    ));
    assert!(matches!(e, ModelError::Cycle { .. }), "{e:?}");
    let msg = e.to_string();
    assert!(msg.contains("`p`") || msg.contains("`q`"), "{msg}");
}

#[test]
fn self_loop() {
    let e = err(&format!(
        r#"<robot name="r"><link name="a">{GOOD_INERTIAL}</link>
           <joint name="aa" type="fixed"><parent link="a"/><child link="a"/></joint></robot>"#
    ));
    assert!(matches!(e, ModelError::Cycle { .. }), "{e:?}");
    assert_names(&e, "aa");
}

#[test]
fn link_with_two_parents() {
    let e = err(&format!(
        r#"<robot name="r"><link name="a">{GOOD_INERTIAL}</link><link name="b">{GOOD_INERTIAL}</link>
           <link name="c">{GOOD_INERTIAL}</link>
           <joint name="ac" type="fixed"><parent link="a"/><child link="c"/></joint>
           <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
           <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint></robot>"#
    ));
    assert!(matches!(e, ModelError::MultipleParents { .. }), "{e:?}");
    assert_names(&e, "`c`");
    assert_names(&e, "ac");
    assert_names(&e, "bc");
}

#[test]
fn more_than_one_root() {
    let e = err(&format!(
        r#"<robot name="r"><link name="island1">{GOOD_INERTIAL}</link><link name="island2">{GOOD_INERTIAL}</link></robot>"#
    ));
    assert!(
        matches!(&e, ModelError::MultipleRoots { roots } if roots.len() == 2),
        "{e:?}"
    );
    assert_names(&e, "island1");
    assert_names(&e, "island2");
}

#[test]
fn no_links() {
    let e = err(r#"<robot name="empty_bot"></robot>"#);
    assert!(matches!(e, ModelError::NoLinks { .. }), "{e:?}");
    assert_names(&e, "empty_bot");
}

#[test]
fn negative_mass() {
    let e = err(&arm_with_mass("-2"));
    assert!(
        matches!(e, ModelError::InvalidMass { mass, .. } if mass == -2.0),
        "{e:?}"
    );
    assert_names(&e, "`arm`");
}

#[test]
fn non_finite_mass() {
    for bad in ["nan", "inf"] {
        let e = err(&arm_with_mass(bad));
        assert!(matches!(e, ModelError::InvalidMass { .. }), "{bad}: {e:?}");
        assert_names(&e, "`arm`");
    }
}

#[test]
fn inertia_not_positive_semidefinite() {
    // Diagonal 1, ixy 2: eigenvalues −1, 1, 3.
    let e = err(&two_links(
        "fixed",
        "",
        r#"<inertial><mass value="1"/><inertia ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>"#,
    ));
    assert!(
        matches!(e, ModelError::InertiaNotPositiveSemidefinite { min_eigenvalue, .. } if (min_eigenvalue + 1.0).abs() < 1e-12),
        "{e:?}"
    );
    assert_names(&e, "`arm`");
}

#[test]
fn unsupported_planar_joint() {
    let e = err(&two_links("planar", "", GOOD_INERTIAL));
    assert!(
        matches!(&e, ModelError::UnsupportedJoint { kind, .. } if kind == "planar"),
        "{e:?}"
    );
    assert_names(&e, "joint `j`");
}

#[test]
fn unsupported_floating_joint() {
    let e = err(&two_links("floating", "", GOOD_INERTIAL));
    assert!(
        matches!(&e, ModelError::UnsupportedJoint { kind, .. } if kind == "floating"),
        "{e:?}"
    );
    assert_names(&e, "joint `j`");
    assert_names(&e, "BaseKind::Floating");
}

#[test]
fn zero_axis() {
    let e = err(&two_links(
        "revolute",
        r#"<axis xyz="0 0 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/>"#,
        GOOD_INERTIAL,
    ));
    assert!(matches!(e, ModelError::ZeroAxis { .. }), "{e:?}");
    assert_names(&e, "joint `j`");
}

#[test]
fn lower_limit_above_upper() {
    let e = err(&two_links(
        "prismatic",
        r#"<axis xyz="0 0 1"/><limit lower="0.5" upper="-0.5" velocity="1" effort="1"/>"#,
        GOOD_INERTIAL,
    ));
    assert!(
        matches!(
            e,
            ModelError::LimitOrder {
                lower: 0.5,
                upper: -0.5,
                ..
            }
        ),
        "{e:?}"
    );
    assert_names(&e, "joint `j`");
}

#[test]
fn negative_effort_limit() {
    let e = err(&two_links(
        "revolute",
        r#"<limit lower="-1" upper="1" velocity="1" effort="-3"/>"#,
        GOOD_INERTIAL,
    ));
    assert!(
        matches!(
            e,
            ModelError::InvalidLimit {
                what: "effort limit",
                ..
            }
        ),
        "{e:?}"
    );
    assert_names(&e, "joint `j`");
}

#[test]
fn duplicate_link() {
    let e = err(&format!(
        r#"<robot name="r"><link name="twin">{GOOD_INERTIAL}</link><link name="twin">{GOOD_INERTIAL}</link></robot>"#
    ));
    assert!(matches!(e, ModelError::DuplicateLink { .. }), "{e:?}");
    assert_names(&e, "twin");
}

#[test]
fn duplicate_joint() {
    let e = err(&format!(
        r#"<robot name="r"><link name="a">{GOOD_INERTIAL}</link><link name="b">{GOOD_INERTIAL}</link>
           <link name="c">{GOOD_INERTIAL}</link>
           <joint name="jj" type="fixed"><parent link="a"/><child link="b"/></joint>
           <joint name="jj" type="fixed"><parent link="a"/><child link="c"/></joint></robot>"#
    ));
    assert!(matches!(e, ModelError::DuplicateJoint { .. }), "{e:?}");
    assert_names(&e, "jj");
}

#[test]
fn non_finite_origin() {
    let e = err(&two_links(
        "fixed",
        r#"<origin xyz="0 nan 0"/>"#,
        GOOD_INERTIAL,
    ));
    assert!(
        matches!(
            e,
            ModelError::NonFinite {
                what: "origin xyz",
                ..
            }
        ),
        "{e:?}"
    );
    assert_names(&e, "joint `j`");
}

#[test]
fn invalid_collision_geometry() {
    let link = format!(
        r#"{GOOD_INERTIAL}<collision><geometry><sphere radius="-0.1"/></geometry></collision>"#
    );
    let e = err(&two_links("fixed", "", &link));
    assert!(matches!(e, ModelError::InvalidGeometry { .. }), "{e:?}");
    assert_names(&e, "`arm`");
}

#[test]
fn missing_mesh_is_a_warning() {
    let link = format!(
        r#"{GOOD_INERTIAL}<collision><geometry><mesh filename="meshes/nowhere.stl" scale="2 2 2"/></geometry></collision>"#
    );
    let loaded = Model::from_urdf_str(&two_links("fixed", "", &link), BaseKind::Floating).unwrap();
    assert_eq!(
        loaded.warnings,
        vec![ModelWarning::MissingMesh {
            link: "arm".into(),
            path: "meshes/nowhere.stl".into()
        }]
    );
    let w = loaded.warnings[0].to_string();
    assert!(w.contains("arm") && w.contains("meshes/nowhere.stl"), "{w}");
    // The shape is kept, on the root body (arm is merged).
    assert!(
        matches!(&loaded.model.bodies[0].collisions[0].shape, Shape::Mesh { scale, .. } if scale.x == 2.0)
    );
    // package:// URIs cannot be resolved: also a warning.
    let link = format!(
        r#"{GOOD_INERTIAL}<collision><geometry><mesh filename="package://bot/m.stl"/></geometry></collision>"#
    );
    let loaded = Model::from_urdf_str(&two_links("fixed", "", &link), BaseKind::Floating).unwrap();
    assert!(
        matches!(&loaded.warnings[..], [ModelWarning::MissingMesh { path, .. }] if path == "package://bot/m.stl")
    );
}

#[test]
fn mesh_resolved_against_urdf_directory() {
    let dir = tmp("lunar_model_mesh_case");
    std::fs::create_dir_all(dir.join("meshes")).unwrap();
    let tetrahedron = [
        [0.0, 0.0, 0.0],
        [0.1, 0.0, 0.0],
        [0.0, 0.1, 0.0],
        [0.0, 0.0, 0.1],
    ];
    let mut stl = String::from("solid part\n");
    for t in [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]] {
        stl += "facet normal 0 0 0\nouter loop\n";
        for i in t {
            let [x, y, z] = tetrahedron[i];
            stl += &format!("vertex {x} {y} {z}\n");
        }
        stl += "endloop\nendfacet\n";
    }
    stl += "endsolid part\n";
    std::fs::write(dir.join("meshes/part.stl"), stl).unwrap();
    let link = format!(
        r#"{GOOD_INERTIAL}<collision><geometry><mesh filename="meshes/part.stl"/></geometry></collision>"#
    );
    std::fs::write(dir.join("robot.urdf"), two_links("fixed", "", &link)).unwrap();
    let loaded = Model::from_urdf_file(dir.join("robot.urdf"), BaseKind::Floating).unwrap();
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    let Shape::ConvexHull { path, points } = &loaded.model.bodies[0].collisions[0].shape else {
        panic!("expected the mesh's convex hull");
    };
    assert_eq!(PathBuf::from(path), dir.join("meshes/part.stl"));
    assert_eq!(points.len(), 4);
}

#[test]
fn missing_limit_is_a_warning() {
    let loaded =
        Model::from_urdf_str(&two_links("revolute", "", GOOD_INERTIAL), BaseKind::Fixed).unwrap();
    assert_eq!(
        loaded.warnings,
        vec![ModelWarning::MissingLimit { joint: "j".into() }]
    );
    let l = loaded.model.bodies[1].limits;
    assert_eq!(
        (l.lower, l.upper, l.effort),
        (f64::NEG_INFINITY, f64::INFINITY, f64::INFINITY)
    );
    // Default axis is x (URDF spec).
    assert_eq!(
        loaded.model.bodies[1].joint.axis(),
        Some(nalgebra::Vector3::x())
    );
}

/// Truncated and corrupted documents must give errors, never panics.
#[test]
fn never_panics_on_truncated_input() {
    let xml = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/arm7/arm7.urdf"
    ))
    .unwrap();
    let mut ok = 0;
    for cut in (0..xml.len()).step_by(97) {
        if !xml.is_char_boundary(cut) {
            continue;
        }
        if Model::from_urdf_str(&xml[..cut], BaseKind::Fixed).is_ok() {
            ok += 1;
        }
        let corrupted = xml.replacen("0.", "-", 1 + cut % 7);
        let _ = Model::from_urdf_str(&corrupted, BaseKind::Fixed);
    }
    assert!(
        ok < 3,
        "truncated documents should mostly fail ({ok} parsed)"
    );
}
