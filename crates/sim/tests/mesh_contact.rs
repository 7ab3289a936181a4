//! A robot whose only collision geometry is meshes touches the ground: the mesh robot of
//! `tests/fixtures/meshes` (a 0.2 m cube OBJ as a convex hull, plus a wedge STL on top) dropped
//! from 0.3 m comes to rest on its hull's vertices with the cube's bottom at the ground
//! (within 1 mm, the soft contact's sink) and no NaN.

use std::path::Path;

use lunar_model::{BaseKind, LoadOptions, Model};
use lunar_sim::{SimSettings, World};

#[test]
fn mesh_only_robot_rests_on_its_convex_hull() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/meshes");
    let model = Model::from_urdf_file_with(
        dir.join("mesh_robot.urdf"),
        BaseKind::Floating,
        &LoadOptions {
            package_root: Some(dir.clone()),
            ..Default::default()
        },
    )
    .unwrap()
    .model;
    let mut w = World::new(model, SimSettings::default()).unwrap();
    let mut q = w.q().clone();
    q[2] = 0.3;
    w.set_state(q.as_slice(), w.v().clone().as_slice(), 0.0)
        .unwrap();
    for _ in 0..4000 {
        w.step(&[]).unwrap();
    }
    let z = w.q()[2];
    assert!(w.q().iter().chain(w.v().iter()).all(|x| x.is_finite()));
    assert!(
        (z - 0.1).abs() < 1e-3,
        "cube centre at {z} m, expected 0.1 m"
    );
    assert!(w.v().norm() < 1e-2, "at rest: |v| = {}", w.v().norm());
    assert_eq!(
        w.last_step().contacts,
        4,
        "resting on the 4 bottom vertices"
    );
}
