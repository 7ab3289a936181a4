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

/// `World::nonfoot_gap_gradient` is the tangent-space gradient of the gap: against central
/// differences along every tangent direction `q ⊕ ±h e_i` (base twist and joints) of a tilted,
/// bent A1 whose lowest probe is a trunk or thigh corner; and a wrong-length buffer is refused.
#[test]
fn nonfoot_gap_gradient_matches_central_differences() {
    let model = a1();
    let (nq, nv) = (model.nq, model.nv);
    let mut w = World::new(model.clone(), SimSettings::default()).unwrap();
    let mut q = vec![0.0; nq];
    let (roll, pitch): (f64, f64) = (0.3, -0.2);
    let (cr, sr) = ((0.5 * roll).cos(), (0.5 * roll).sin());
    let (cp, sp) = ((0.5 * pitch).cos(), (0.5 * pitch).sin());
    q[3..7].copy_from_slice(&[cp * sr, sp * cr, -sp * sr, cp * cr]);
    q[2] = 0.25;
    for leg in 0..4 {
        q[7 + 3 * leg] = 0.1 * leg as f64 - 0.15;
        q[7 + 3 * leg + 1] = 0.7 + 0.1 * leg as f64;
        q[7 + 3 * leg + 2] = -1.5;
    }
    let gap = |w: &mut World<f64>, q: &[f64]| {
        w.set_state(q, &vec![0.0; nv], 0.0).unwrap();
        w.update_kinematics().unwrap();
        w.nonfoot_clearance()
    };
    gap(&mut w, &q);
    let mut grad = vec![0.0; nv];
    let g0 = w.nonfoot_gap_gradient(&mut grad).unwrap();
    assert!((g0 - w.nonfoot_clearance()).abs() < 1e-15);
    assert!(g0.is_finite() && g0 > 0.0, "gap {g0}");
    let h = 1e-6;
    let mut qp = vec![0.0; nq];
    let mut worst: f64 = 0.0;
    for i in 0..nv {
        let mut d = vec![0.0; nv];
        d[i] = 1.0;
        lunar_dynamics::integrate(&model, &q, &d, h, &mut qp).unwrap();
        let up = gap(&mut w, &qp);
        lunar_dynamics::integrate(&model, &q, &d, -h, &mut qp).unwrap();
        let dn = gap(&mut w, &qp);
        worst = worst.max(((up - dn) / (2.0 * h) - grad[i]).abs());
    }
    assert!(grad.iter().any(|g| g.abs() > 0.1), "{grad:?}");
    assert!(worst < 1e-7, "largest component error {worst:e}");
    let err = w.nonfoot_gap_gradient(&mut vec![0.0; nv - 1]).unwrap_err();
    assert!(err.to_string().contains("nonfoot_gap_gradient"), "{err}");
}

/// `Primitive::inside_foot` marks the A1's calf-box corners that lie in the foot sphere (the
/// probes `nonfoot_clearance` skips) and nothing else; a step with the feet sunk 18 mm (MuJoCo's default at a lunar landing) counts
/// their ground contacts as `nontactile_inside_feet`, every one of its non-foot contacts.
#[test]
fn a1_calf_tips_inside_the_feet_are_marked_and_counted_apart() {
    let model = a1();
    let nq = model.nq;
    let mut w = World::new(model, SimSettings::default()).unwrap();
    let mut marked = 0;
    for prim in w.primitives() {
        if prim.foot.is_some() {
            assert!(prim.inside_foot.is_empty(), "{}", prim.link);
            continue;
        }
        assert_eq!(prim.inside_foot.len(), prim.points.len(), "{}", prim.link);
        let n = prim.inside_foot.iter().filter(|&&m| m).count();
        if n > 0 {
            assert!(prim.link.ends_with("_lower"), "marked on {}", prim.link);
            let foot = w
                .primitives()
                .iter()
                .find(|f| f.foot.is_some() && f.body == prim.body)
                .unwrap();
            for (p, _) in prim
                .points
                .iter()
                .zip(&prim.inside_foot)
                .filter(|(_, m)| **m)
            {
                assert!((p - foot.points[0]).norm() < foot.radius, "{}", prim.link);
            }
        }
        marked += n;
    }
    assert_eq!(marked, 16, "four corners of each calf box");
    let mut q = vec![0.0; nq];
    q[6] = 1.0;
    for leg in 0..4 {
        q[7 + 3 * leg + 1] = 0.9;
        q[7 + 3 * leg + 2] = -1.8;
    }
    // the standing pose's feet touch at z 0.2686; 18 mm lower the calf tips are in the ground
    q[2] = 0.2686 - 0.018;
    w.set_state(&q, &vec![0.0; nq - 1], 0.0).unwrap();
    let targets: Vec<f64> = q[7..].to_vec();
    let info = w.step(&targets).unwrap();
    assert!(info.nontactile_contacts > 1, "{info:?}");
    assert_eq!(
        info.nontactile_inside_feet, info.nontactile_contacts,
        "{info:?}"
    );
    // standing on the surface: none
    q[2] = 0.2686;
    w.set_state(&q, &vec![0.0; nq - 1], 0.0).unwrap();
    let info = w.step(&targets).unwrap();
    assert_eq!(
        (info.nontactile_contacts, info.nontactile_inside_feet),
        (0, 0),
        "{info:?}"
    );
}
