//! `<visual>` geometry is parsed and checked like the collision geometry (issue 24): every
//! primitive is read with its origin; a non-finite origin or size is an error naming the
//! link; a zero size (laikago's toes) and a missing mesh load with a warning naming the link.

mod common;

use common::edge_cases::{robot, solid};
use lunar_model::{BaseKind, Model, ModelError, ModelWarning, Shape};

/// One link `base` with `visual` inside it.
fn with_visual(visual: &str) -> String {
    robot(&[("base", solid() + visual)], &[])
}

fn load(xml: &str) -> Result<lunar_model::Loaded, ModelError> {
    Model::from_urdf_str(xml, BaseKind::Floating)
}

#[test]
fn primitives_are_read_with_their_origins() {
    let xml = with_visual(
        r#"<visual><origin xyz="0.1 0 0.2" rpy="0 0 1.5707963267948966"/><geometry><box size="0.2 0.4 0.6"/></geometry></visual>
           <visual><geometry><cylinder radius="0.05" length="0.3"/></geometry><material name="m"><color rgba="1 0 0 1"/></material></visual>
           <visual><geometry><sphere radius="0.02"/></geometry></visual>"#,
    );
    let l = load(&xml).unwrap_or_else(|e| panic!("{e}"));
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    assert_eq!(l.visuals.len(), 3);
    assert!(l.visuals.iter().all(|v| v.link == "base"));
    let v = &l.visuals[0];
    assert!(
        matches!(v.shape, Shape::Cuboid { half_extents } if (half_extents - nalgebra::Vector3::new(0.1, 0.2, 0.3)).norm() < 1e-15)
    );
    assert!((v.link_from_shape.translation - nalgebra::Vector3::new(0.1, 0.0, 0.2)).norm() < 1e-15);
    // yaw 90°: the shape's x axis is the link's y
    assert!((v.link_from_shape.rotation[(1, 0)] - 1.0).abs() < 1e-12);
    assert!(
        matches!(l.visuals[1].shape, Shape::Cylinder { radius, length } if radius == 0.05 && length == 0.3)
    );
    assert!(matches!(l.visuals[2].shape, Shape::Sphere { radius } if radius == 0.02));
    // the collision model is untouched
    assert!(l.model.bodies[0].collisions.is_empty());
}

#[test]
fn non_finite_visual_origin_is_an_error_naming_the_link() {
    for origin in [r#"xyz="nan 0 0""#, r#"rpy="0 inf 0""#] {
        let xml = with_visual(&format!(
            r#"<visual><origin {origin}/><geometry><sphere radius="0.1"/></geometry></visual>"#
        ));
        let e = load(&xml).unwrap_err();
        assert!(
            matches!(&e, ModelError::NonFinite { element, .. } if element.contains("link `base`")),
            "{e:?}"
        );
        assert!(e.to_string().contains("base"), "{e}");
    }
}

#[test]
fn non_finite_visual_size_is_an_error_naming_the_link() {
    for geometry in [
        r#"<box size="0.1 NaN 0.1"/>"#,
        r#"<cylinder radius="inf" length="0.1"/>"#,
        r#"<mesh filename="m.stl" scale="1 1 nan"/>"#,
    ] {
        let xml = with_visual(&format!("<visual><geometry>{geometry}</geometry></visual>"));
        let e = load(&xml).unwrap_err();
        assert!(e.to_string().contains("link `base` <visual>"), "{e}");
    }
    // an absurd size too, as for collisions
    let xml = with_visual(r#"<visual><geometry><sphere radius="1e9"/></geometry></visual>"#);
    assert!(matches!(load(&xml), Err(ModelError::Absurd { .. })));
}

/// laikago_toes.urdf has `<sphere radius="0.0"/>` visual toes: they load, left out with a
/// warning each.
#[test]
fn zero_size_visual_loads_with_a_warning() {
    let xml = with_visual(
        r#"<visual><geometry><sphere radius="0.0"/></geometry></visual>
           <visual><geometry><box size="0.1 0 0.1"/></geometry></visual>"#,
    );
    let l = load(&xml).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(l.warnings.len(), 2, "{:?}", l.warnings);
    for w in &l.warnings {
        assert!(
            matches!(w, ModelWarning::Visual { link, reason } if link == "base" && reason.contains("size 0")),
            "{w:?}"
        );
    }
    assert!(l.visuals.is_empty());
}

#[test]
fn laikago_loads_with_visual_warnings_only() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/fixtures/urdf/pybullet_data/laikago_toes.urdf"
    );
    let l = Model::from_urdf_file(path, BaseKind::Floating).unwrap_or_else(|e| panic!("{e}"));
    let toes = l
        .warnings
        .iter()
        .filter(|w| matches!(w, ModelWarning::Visual { reason, .. } if reason.contains("size 0")))
        .count();
    assert_eq!(toes, 4, "{:?}", l.warnings);
    // its meshes are not committed beside it: kept as unloaded meshes, one warning each
    let meshes = l
        .visuals
        .iter()
        .filter(|v| matches!(v.shape, Shape::Mesh { .. }))
        .count();
    assert!(meshes > 0);
    let missing = l
        .warnings
        .iter()
        .filter(
            |w| matches!(w, ModelWarning::Visual { reason, .. } if reason.contains("not found")),
        )
        .count();
    assert_eq!(missing, meshes);
}

#[test]
fn visual_mesh_found_becomes_its_hull() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/meshes");
    let xml = with_visual(&format!(
        r#"<visual><geometry><mesh filename="file://{dir}/cube.obj" scale="2 2 2"/></geometry></visual>"#
    ));
    let l = load(&xml).unwrap_or_else(|e| panic!("{e}"));
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    let Shape::ConvexHull { points, .. } = &l.visuals[0].shape else {
        panic!("{:?}", l.visuals[0].shape)
    };
    assert!(points.len() >= 8, "{points:?}");
}
