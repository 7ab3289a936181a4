//! Issue 27: the loader accepts what Pinocchio accepts. Physical checks run on the merged
//! bodies; non-physical but harmless inertias and "unbounded" limits written as ±1e16 load with
//! one warning naming the culprit; `InertiaPolicy::Strict` refuses them and
//! `InertiaPolicy::Repair` balances them as MuJoCo does (moments to their mean); `<material>`
//! content urdf-rs cannot parse loads.

mod common;

use common::edge_cases::{inertial, joint, robot, solid, warned};
use lunar_model::physical::{is_physical, principal};
use lunar_model::{BaseKind, InertiaPolicy, LoadOptions, Model, ModelError, ModelWarning};

fn with(policy: InertiaPolicy) -> LoadOptions {
    LoadOptions {
        inertia: policy,
        ..Default::default()
    }
}

fn load(
    xml: &str,
    base: BaseKind,
    policy: InertiaPolicy,
) -> Result<lunar_model::Loaded, ModelError> {
    Model::from_urdf_str_with(xml, base, &with(policy))
}

#[test]
fn warned_descriptions_load_with_one_warning_naming_the_culprit() {
    for case in warned() {
        let loaded = load(&case.xml, case.base, InertiaPolicy::Warn)
            .unwrap_or_else(|e| panic!("{}: rejected: {e}", case.name));
        assert_eq!(
            loaded.warnings.len(),
            1,
            "{}: {:?}",
            case.name,
            loaded.warnings
        );
        let msg = loaded.warnings[0].to_string();
        assert!(msg.contains(case.culprit), "{}: `{msg}`", case.name);
    }
}

#[test]
fn strict_policy_refuses_the_inertia_findings_and_names_the_link() {
    for case in warned() {
        let r = load(&case.xml, case.base, InertiaPolicy::Strict);
        if !case.inertia {
            assert!(
                r.is_ok(),
                "{}: limits are not an inertia finding",
                case.name
            );
            continue;
        }
        let e = r
            .err()
            .unwrap_or_else(|| panic!("{}: strict accepted it", case.name));
        assert!(
            matches!(
                e,
                ModelError::InertiaTriangleInequality { .. }
                    | ModelError::InertiaNotPositiveSemidefinite { .. }
            ),
            "{}: {e:?}",
            case.name
        );
        assert!(e.to_string().contains(case.culprit), "{}: {e}", case.name);
    }
}

#[test]
fn repair_policy_makes_every_body_physical_and_keeps_mass_and_com() {
    for case in warned().into_iter().filter(|c| c.inertia) {
        let plain = load(&case.xml, case.base, InertiaPolicy::Warn)
            .unwrap()
            .model;
        let fixed = load(&case.xml, case.base, InertiaPolicy::Repair).unwrap();
        let [w] = &fixed.warnings[..] else {
            panic!("{}: {:?}", case.name, fixed.warnings)
        };
        assert!(
            matches!(
                w,
                ModelWarning::NonPhysicalInertia {
                    repaired: Some(_),
                    ..
                }
            ),
            "{}: {w:?}",
            case.name
        );
        assert!(w.to_string().contains("repaired to"), "{w}");
        for (b, p) in fixed.model.bodies.iter().zip(&plain.bodies) {
            assert_eq!(b.inertia.mass, p.inertia.mass);
            assert_eq!(b.inertia.com, p.inertia.com);
            if b.inertia.mass > 0.0 {
                let (m, _) = principal(&b.inertia.inertia_com);
                assert!(is_physical(m), "{}: {} {m:?}", case.name, b.name);
            }
        }
    }
}

/// The dummy root link of many legged descriptions (1e-6 kg, all six tensor entries 1e-6:
/// principal moments [0, 0, 3e-6]) welded to the real trunk was refused on its own; the merged
/// body the dynamics use is physical.
#[test]
fn dummy_root_welded_to_the_trunk_is_checked_merged() {
    let dummy = r#"<inertial><mass value="1e-6"/><inertia ixx="1e-6" ixy="1e-6" ixz="1e-6" iyy="1e-6" iyz="1e-6" izz="1e-6"/></inertial>"#;
    let xml = robot(
        &[
            ("base", dummy.to_string()),
            ("trunk", inertial(6.0, "0.01 0 0", [0.02, 0.06, 0.07])),
            ("thigh", inertial(1.0, "0 0 -0.1", [0.005, 0.005, 0.001])),
        ],
        &[
            joint("floating_base", "fixed", "base", "trunk", "0 0 0", "1 0 0"),
            joint("hip", "revolute", "trunk", "thigh", "0.2 0.1 0", "0 1 0"),
        ],
    );
    for base in [BaseKind::Floating, BaseKind::Fixed] {
        for policy in [InertiaPolicy::Warn, InertiaPolicy::Strict] {
            let l = load(&xml, base, policy).unwrap_or_else(|e| panic!("{base:?}: {e}"));
            assert!(l.warnings.is_empty(), "{:?}", l.warnings);
        }
    }
    // on its own (a movable joint) the same tensor is a warning
    let alone = xml.replace(r#"type="fixed""#, r#"type="continuous""#);
    let l = load(&alone, BaseKind::Floating, InertiaPolicy::Warn).unwrap();
    assert_eq!(l.warnings.len(), 1, "{:?}", l.warnings);
    assert!(l.warnings[0].to_string().contains("`base`"));
}

/// A 1e-6 kg antenna whose off-diagonals exceed its diagonal (smallest eigenvalue −3.5e-8),
/// welded to a head: refused on its own before, physical once merged.
#[test]
fn indefinite_antenna_welded_to_a_head_loads() {
    let antenna = r#"<inertial><origin xyz="0 0 0.05"/><mass value="1e-6"/><inertia ixx="1e-8" ixy="2.25e-8" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial>"#;
    let (m, _) = principal(&nalgebra::Matrix3::new(
        1e-8, 2.25e-8, 0.0, 2.25e-8, 1e-8, 0.0, 0.0, 0.0, 1e-8,
    ));
    assert!((m[0] + 1.25e-8).abs() < 1e-20 && m[0] < 0.0, "{m:?}");
    let xml = robot(
        &[
            ("torso", solid()),
            ("head", solid()),
            ("antenna", antenna.to_string()),
        ],
        &[
            joint("neck", "revolute", "torso", "head", "0 0 0.3", "0 0 1"),
            joint("mast", "fixed", "head", "antenna", "0 0 0.1", "1 0 0"),
        ],
    );
    let l = load(&xml, BaseKind::Floating, InertiaPolicy::Strict).unwrap();
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
}

/// A tensor indefinite beyond the tolerance stays an error naming the culprit link, under
/// every policy (repair does not hide it).
#[test]
fn clearly_indefinite_root_is_refused_under_every_policy() {
    let xml = robot(
        &[("trunk", inertial(5.0, "0 0 0", [-0.02, 0.05, 0.06]))],
        &[],
    );
    for policy in [
        InertiaPolicy::Warn,
        InertiaPolicy::Strict,
        InertiaPolicy::Repair,
    ] {
        let e = load(&xml, BaseKind::Floating, policy).unwrap_err();
        assert!(
            matches!(e, ModelError::InertiaNotPositiveSemidefinite { min_eigenvalue, .. } if min_eigenvalue == -0.02),
            "{e:?}"
        );
        assert!(e.to_string().contains("`trunk`"), "{e}");
    }
}

#[test]
fn zero_mass_subtree_names_the_joint_and_its_links() {
    let xml = robot(
        &[
            ("base", solid()),
            ("finger", String::new()),
            ("tip", String::new()),
        ],
        &[
            joint(
                "finger_joint",
                "revolute",
                "base",
                "finger",
                "0 0 0",
                "0 1 0",
            ),
            joint("tip_joint", "fixed", "finger", "tip", "0 0 0.1", "1 0 0"),
        ],
    );
    let e = load(&xml, BaseKind::Fixed, InertiaPolicy::Warn).unwrap_err();
    let ModelError::ZeroJointInertia { joint, subtree, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(joint, "finger_joint");
    assert_eq!(subtree, &["finger", "tip"]);
    assert!(e.to_string().contains("`finger`, `tip`"), "{e}");
}

#[test]
fn unbounded_limits_become_infinite() {
    let xml = robot(
        &[("base", String::new()), ("slider", solid())],
        &[String::from(
            r#"<joint name="rail" type="prismatic"><parent link="base"/><child link="slider"/><axis xyz="1 0 0"/><limit lower="-1e16" upper="1e16" effort="1" velocity="1"/></joint>"#,
        )],
    );
    let l = load(&xml, BaseKind::Fixed, InertiaPolicy::Warn).unwrap();
    let lim = &l.model.bodies[1].limits;
    assert_eq!((lim.lower, lim.upper), (f64::NEG_INFINITY, f64::INFINITY));
    assert_eq!(l.warnings.len(), 2, "{:?}", l.warnings);
    assert!(
        l.warnings[1].to_string().contains("upper limit 1e16"),
        "{}",
        l.warnings[1]
    );
}

/// urdf-rs 0.10 failed on a `<texture/>` without `filename` ("missing field `filename`");
/// urdfdom treats it as optional. Unknown tags inside materials load too.
#[test]
fn texture_without_filename_in_a_visual_material_loads() {
    let xml = r#"<robot name="r">
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/><texture/></material>
      <link name="base">
        <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
        <visual>
          <geometry><box size="0.1 0.1 0.1"/></geometry>
          <material name="skin"><texture/><shininess value="3"/></material>
        </visual>
        <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
      </link>
    </robot>"#;
    let l = Model::from_urdf_str(xml, BaseKind::Floating).unwrap_or_else(|e| panic!("{e}"));
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    assert_eq!(l.model.bodies[0].collisions.len(), 1);
    // the same document is still refused when something the model uses is malformed
    let bad = xml.replace(
        r#"<collision><geometry><box size="0.1 0.1 0.1"/>"#,
        r#"<collision><geometry><box size="0.1 0.1"/>"#,
    );
    assert!(matches!(
        Model::from_urdf_str(&bad, BaseKind::Floating),
        Err(ModelError::Parse { .. })
    ));
}

/// urdfdom drops a malformed `<visual>` (racecar_differential.urdf: a mesh scale of four
/// numbers); it loads here too, the visual left out with a warning naming the link.
#[test]
fn malformed_visual_loads() {
    let xml = robot(
        &[(
            "chassis",
            solid()
                + r#"<visual><geometry><mesh filename="c.stl" scale="1 1 1 1"/></geometry><material name="blue"/></visual>"#,
        )],
        &[],
    );
    let l = Model::from_urdf_str(&xml, BaseKind::Floating).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        matches!(&l.warnings[..], [ModelWarning::Visual { link, reason }]
            if link == "chassis" && reason.contains("mesh scale")),
        "{:?}",
        l.warnings
    );
    assert!(l.visuals.is_empty(), "{:?}", l.visuals);
}

/// spirit40newer.urdf repeats `<axis xyz="0 1 0"/>` in one joint: urdf-rs failed ("duplicate
/// field `axis`"); urdfdom reads the first. An identical repeat warns; different axes are an
/// error naming the joint.
#[test]
fn repeated_axis_warns_and_conflicting_axes_are_named() {
    let j = r#"<joint name="knee" type="revolute"><axis xyz="0 1 0"/><parent link="thigh"/><child link="shin"/><axis xyz="0 1 0"/><limit lower="0" upper="3" effort="1" velocity="1"/></joint>"#;
    let xml = robot(&[("thigh", solid()), ("shin", solid())], &[j.to_string()]);
    let l = Model::from_urdf_str(&xml, BaseKind::Floating).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        l.warnings,
        vec![ModelWarning::DuplicateAxis {
            joint: "knee".into()
        }]
    );
    let bad = xml.replacen(r#"<axis xyz="0 1 0"/>"#, r#"<axis xyz="1 0 0"/>"#, 1);
    let e = Model::from_urdf_str(&bad, BaseKind::Floating).unwrap_err();
    assert!(matches!(e, ModelError::Parse { .. }), "{e:?}");
    assert!(e.to_string().contains("`knee`"), "{e}");
}

/// racecar_differential.urdf gives a collision `<mesh scale="1 1 1 1">`: urdf-rs failed on the
/// whole file; urdfdom drops that collision. It is left out with a warning naming the link,
/// and the link's other collisions stay.
#[test]
fn collision_with_a_malformed_mesh_scale_is_left_out_with_a_warning() {
    let bad =
        r#"<collision><geometry><mesh filename="m.stl" scale="1 1 1 1"/></geometry></collision>"#;
    let good = r#"<collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>"#;
    let body = format!("{}{bad}{good}", solid());
    let xml = robot(&[("chassis", body)], &[]);
    let l = Model::from_urdf_str(&xml, BaseKind::Floating).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        l.warnings,
        vec![ModelWarning::MalformedCollision {
            link: "chassis".into(),
            reason: "mesh scale `1 1 1 1` is not three numbers".into(),
        }]
    );
    assert_eq!(l.model.bodies[0].collisions.len(), 1, "the box stays");
    assert!(l.warnings[0].to_string().contains("`chassis`"));
}

/// The A1 with `FR_upper`'s largest principal moment 4 % above the sum of the other two (as CAD
/// exports round; `scripts/reference/triangle_a1.py`): the default loads it with one warning
/// naming the link, strict refuses it naming the link, repair balances it as MuJoCo's
/// `balanceinertia` (all three moments their mean). Pinocchio's values on it:
/// crates/dynamics/tests/pinocchio_fixtures.rs `pinocchio_a1_triangle`.
#[test]
fn a1_with_a_4_percent_triangle_violation_warns_refuses_or_balances() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/fixtures/urdf/a1_triangle.urdf"
    );
    let xml = std::fs::read_to_string(path).unwrap();
    let loaded = Model::from_urdf_str(&xml, BaseKind::Floating).unwrap();
    let [w] = &loaded.warnings[..] else {
        panic!("{:?}", loaded.warnings)
    };
    let msg = w.to_string();
    assert!(
        msg.contains("`FR_upper`") && msg.contains("a + b < c"),
        "{msg}"
    );
    let body = |m: &Model<f64>| {
        m.bodies
            .iter()
            .find(|b| b.name == "FR_upper")
            .expect("FR_upper")
            .inertia
    };
    let (iyy, izz) = (0.005139339, 0.001367788);
    let written = [izz, iyy, 1.04 * (iyy + izz)];
    let (m, _) = principal(&body(&loaded.model).inertia_com);
    for k in 0..3 {
        assert!((m[k] - written[k]).abs() < 1e-11, "{m:?} vs {written:?}");
    }
    let e = load(&xml, BaseKind::Floating, InertiaPolicy::Strict).unwrap_err();
    assert!(
        matches!(e, ModelError::InertiaTriangleInequality { .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("`FR_upper`"), "{e}");
    let fixed = load(&xml, BaseKind::Floating, InertiaPolicy::Repair).unwrap();
    let mean = written.iter().sum::<f64>() / 3.0;
    let b = body(&fixed.model);
    let a = body(&loaded.model);
    assert!(
        (b.inertia_com - nalgebra::Matrix3::identity() * mean)
            .abs()
            .max()
            < 1e-15,
        "{}",
        b.inertia_com
    );
    assert_eq!((b.mass, b.com), (a.mass, a.com));
}
