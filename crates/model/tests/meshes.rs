//! Collision meshes as convex hulls (`tests/fixtures/meshes/mesh_robot.urdf`): a relative OBJ,
//! a `package://` STL resolved against a package root, and the warnings that name a missing
//! file, an unsupported format and a flat mesh.

use std::path::{Path, PathBuf};

use lunar_model::{BaseKind, LoadOptions, Model, ModelWarning, Shape};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/meshes")
}

fn load(package_root: Option<PathBuf>) -> lunar_model::Loaded {
    Model::from_urdf_file_with(
        fixtures().join("mesh_robot.urdf"),
        BaseKind::Floating,
        &LoadOptions {
            package_root,
            ..Default::default()
        },
    )
    .expect("mesh robot loads")
}

fn hull(m: &Model<f64>, k: usize) -> &[nalgebra::Vector3<f64>] {
    match &m.bodies[0].collisions[k].shape {
        Shape::ConvexHull { points, .. } => points,
        s => panic!("collision {k} is {s:?}, expected a convex hull"),
    }
}

#[test]
fn relative_obj_becomes_its_convex_hull() {
    let l = load(Some(fixtures()));
    let cube = hull(&l.model, 0);
    assert_eq!(cube.len(), 8);
    for p in cube {
        assert!(p.iter().all(|x| (x.abs() - 0.1).abs() < 1e-7), "{p}");
    }
}

#[test]
fn package_stl_resolves_against_the_root_and_is_scaled() {
    let l = load(Some(fixtures()));
    let wedge = hull(&l.model, 1);
    assert_eq!(wedge.len(), 6);
    let max_x = wedge.iter().map(|p| p.x).fold(f64::MIN, f64::max);
    assert!(
        (max_x - 0.1).abs() < 1e-7,
        "scale 0.5 of a 0.2 m wedge: {max_x}"
    );
    // the collision origin (0 0 0.1 in `tool`, tool at 0 0 0.1 in `body`) is in the placement
    let c = &l.model.bodies[0].collisions[1];
    assert!((c.body_from_shape.translation.z - 0.2).abs() < 1e-12);
    // the root can also be the package directory itself
    let l = load(Some(fixtures().join("pkg")));
    hull(&l.model, 1);
}

#[test]
fn unresolved_missing_unsupported_and_flat_meshes_are_warnings_naming_them() {
    let l = load(None);
    let text: Vec<String> = l.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(l.warnings.len(), 4, "{text:#?}");
    assert!(
        matches!(&l.warnings[0], ModelWarning::MissingMesh { path, .. } if path == "package://pkg/meshes/wedge.stl")
    );
    assert!(
        matches!(&l.warnings[1], ModelWarning::MissingMesh { path, link } if path.ends_with("meshes/not_there.stl") && link == "tool")
    );
    assert!(
        matches!(&l.warnings[2], ModelWarning::UnreadableMesh { path, reason, .. } if path.ends_with("cube.dae") && reason.contains("unsupported"))
    );
    assert!(
        matches!(&l.warnings[3], ModelWarning::UnreadableMesh { path, .. } if path.ends_with("flat.obj"))
    );
    for t in &text {
        assert!(t.contains("`tool`"), "{t}");
    }
    // the kept meshes stay as (unused) Shape::Mesh
    let meshes = l.model.bodies[0]
        .collisions
        .iter()
        .filter(|c| matches!(c.shape, Shape::Mesh { .. }))
        .count();
    assert_eq!(meshes, 4);
}
