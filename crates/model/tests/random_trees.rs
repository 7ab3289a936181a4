//! Random URDF trees: valid, large enough, deterministic, mass-conserving.

use lunar_model::{BaseKind, JointType, Model, RandomTreeOptions, random_tree_urdf};

#[test]
fn random_trees_parse_with_at_least_20_bodies() {
    let opts = RandomTreeOptions::default();
    let mut counts = [0usize; 3];
    let mut order_differs = false;
    for seed in 0..12 {
        let xml = random_tree_urdf(seed, 32, &opts);
        let loaded = Model::from_urdf_str(&xml, BaseKind::Floating)
            .unwrap_or_else(|e| panic!("seed {seed}: {e}\n{xml}"));
        assert!(
            loaded.warnings.is_empty(),
            "seed {seed}: {:?}",
            loaded.warnings
        );
        let m = loaded.model;
        assert!(m.nbodies() >= 20, "seed {seed}: {} bodies", m.nbodies());
        assert_eq!(m.frames.len(), 32);
        assert_eq!(m.nq, 7 + m.nbodies() - 1);
        assert_eq!(m.nv, 6 + m.nbodies() - 1);
        for (i, b) in m.bodies.iter().enumerate().skip(1) {
            assert!(b.parent.unwrap() < i);
            let axis = b.joint.axis().unwrap();
            assert!((axis.norm() - 1.0).abs() < 1e-14);
            counts[match b.joint {
                JointType::Revolute { .. } => 0,
                JointType::Continuous { .. } => 1,
                _ => 2,
            }] += 1;
            let k = m
                .joint_names
                .iter()
                .position(|n| *n == b.joint_name)
                .unwrap();
            assert_eq!((b.idx_q, b.idx_v), (7 + k, 6 + k));
            order_differs |= k + 1 != i;
        }
        // Mass is conserved by fixed-link merging.
        let robot = urdf_rs::read_from_string(&xml).unwrap();
        let total: f64 = robot.links.iter().map(|l| l.inertial.mass.value).sum();
        assert!((m.total_mass() - total).abs() < 1e-12);
    }
    assert!(counts.iter().all(|&c| c > 0), "{counts:?}");
    assert!(order_differs, "shuffled joints should reorder coordinates");
}

#[test]
fn random_trees_are_deterministic() {
    let opts = RandomTreeOptions::default();
    assert_eq!(
        random_tree_urdf(7, 25, &opts),
        random_tree_urdf(7, 25, &opts)
    );
    assert_ne!(
        random_tree_urdf(7, 25, &opts),
        random_tree_urdf(8, 25, &opts)
    );
    let a = Model::from_urdf_str(&random_tree_urdf(3, 25, &opts), BaseKind::Fixed).unwrap();
    let b = Model::from_urdf_str(&random_tree_urdf(3, 25, &opts), BaseKind::Fixed).unwrap();
    assert_eq!(a.model, b.model);
}

#[test]
fn random_tree_edge_sizes() {
    let opts = RandomTreeOptions {
        shuffle_joints: false,
        ..Default::default()
    };
    for n in [0, 1, 2, 5] {
        let m = Model::from_urdf_str(&random_tree_urdf(1, n, &opts), BaseKind::Fixed)
            .unwrap()
            .model;
        assert_eq!(m.frames.len(), n.max(1));
    }
}
