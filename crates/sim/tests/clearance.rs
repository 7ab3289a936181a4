//! `World::nonfoot_clearance`: the smallest gap between a non-foot probe and the terrain.

mod common;

use common::{a1, box_model};
use lunar_sim::{SimSettings, World};

#[test]
fn a_box_clears_the_ground_by_its_lowest_corner() {
    let mut w = World::new(box_model(1.0, 0.4, 0.2, 0.1), SimSettings::default()).unwrap();
    let mut q = vec![0.0; 7];
    q[6] = 1.0;
    for z in [0.3, 0.05, 0.049, 0.02] {
        q[2] = z;
        w.set_state(&q, &[0.0; 6], 0.0).unwrap();
        w.update_kinematics().unwrap();
        assert!((w.nonfoot_clearance() - (z - 0.05)).abs() < 1e-12, "z {z}");
    }
    // Tilted 30° about x: the lowest corner drops by (0.1·sin + 0.1·cos − 0.1)/2… exactly:
    let a: f64 = 30f64.to_radians();
    q[3] = (0.5 * a).sin();
    q[6] = (0.5 * a).cos();
    q[2] = 0.3;
    w.set_state(&q, &[0.0; 6], 0.0).unwrap();
    w.update_kinematics().unwrap();
    let half_drop = 0.1 * a.sin() + 0.05 * a.cos();
    assert!((w.nonfoot_clearance() - (0.3 - half_drop)).abs() < 1e-12);
}

#[test]
fn a1_clearance_follows_the_trunk_and_ignores_probes_inside_a_foot() {
    let model = a1();
    let nq = model.nq;
    let mut w = World::new(model, SimSettings::default()).unwrap();
    let mut q = vec![0.0; nq];
    q[6] = 1.0;
    for leg in 0..4 {
        q[7 + 3 * leg + 1] = 0.9;
        q[7 + 3 * leg + 2] = -1.8;
    }
    let at = |w: &mut World<f64>, z: f64| {
        let mut q = q.clone();
        q[2] = z;
        w.set_state(&q, &vec![0.0; nq - 1], 0.0).unwrap();
        w.update_kinematics().unwrap();
        w.nonfoot_clearance()
    };
    let c1 = at(&mut w, 0.5);
    let c2 = at(&mut w, 0.4);
    assert!((c1 - c2 - 0.1).abs() < 1e-12, "{c1} {c2}");
    // Standing pose: the calf boxes end at the toe centres, their corners 11 mm from it,
    // inside the 20 mm foot spheres — they are shadowed, so the clearance is not theirs (which
    // would be ≤ 20 mm with the feet on the ground).
    let standing = at(&mut w, 0.2686);
    assert!(standing > 0.05, "standing clearance {standing}");
    // Below the ground: negative.
    assert!(at(&mut w, 0.0) < 0.0);
}
