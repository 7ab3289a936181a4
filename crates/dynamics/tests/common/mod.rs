//! Shared helpers for the dynamics tests (deterministic seeds everywhere).
#![allow(dead_code)]

pub mod fuzz;
pub mod models;
pub mod pinocchio;

use lunar_dynamics::{Force, Motion, random_configuration};
use lunar_model::{BaseKind, Model, RandomTreeOptions, random_tree_urdf};
use models as testing;
use nalgebra::{DMatrix, DVector, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// Norm-wise relative error ‖a − b‖₂ / ‖b‖₂ (‖b‖ floored at 1e-300).
pub fn rel(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let d: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt();
    let n: f64 = b.iter().map(|y| y * y).sum::<f64>().sqrt();
    d / n.max(1e-300)
}

/// The test models: the A1 URDF (floating), programmatic random trees of 24 bodies
/// (floating and fixed), and URDF random trees of 30 links (floating and fixed).
pub fn models() -> Vec<(String, Model<f64>)> {
    let mut out = vec![("a1".to_string(), testing::a1())];
    for seed in 0..2 {
        out.push((
            format!("tree{seed}_floating"),
            testing::random_tree(seed, 24, BaseKind::Floating),
        ));
        out.push((
            format!("tree{seed}_fixed"),
            testing::random_tree(100 + seed, 24, BaseKind::Fixed),
        ));
    }
    for (seed, base) in [(7, BaseKind::Floating), (8, BaseKind::Fixed)] {
        let xml = random_tree_urdf(seed, 30, &RandomTreeOptions::default());
        let m = Model::from_urdf_str(&xml, base)
            .expect("random URDF loads")
            .model;
        assert!(
            m.bodies.len() >= 20,
            "random URDF tree has {} bodies, want ≥ 20",
            m.bodies.len()
        );
        out.push((format!("urdf_tree{seed}_{base:?}"), m));
    }
    out
}

/// Random (q, v, tau): q by `random_configuration`, v and tau uniform in [−1, 1]·scale.
pub fn random_state(model: &Model<f64>, r: &mut ChaCha8Rng) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut q = vec![0.0; model.nq];
    random_configuration(model, r, &mut q).unwrap();
    let v = (0..model.nv).map(|_| r.random_range(-1.0..1.0)).collect();
    let tau = (0..model.nv).map(|_| r.random_range(-1.0..1.0)).collect();
    (q, v, tau)
}

pub fn random_fext(model: &Model<f64>, r: &mut ChaCha8Rng) -> Vec<Force<f64>> {
    (0..model.bodies.len())
        .map(|_| {
            let mut v3 = || {
                Vector3::new(
                    r.random_range(-1.0..1.0),
                    r.random_range(-1.0..1.0),
                    r.random_range(-1.0..1.0),
                )
            };
            Force::new(v3(), v3())
        })
        .collect()
}

pub fn dvec(x: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(x)
}

/// Solve M x = b with nalgebra's Cholesky (panics if M is not SPD).
pub fn solve_spd(m: &DMatrix<f64>, b: &DVector<f64>) -> DVector<f64> {
    m.clone()
        .cholesky()
        .expect("mass matrix must be SPD")
        .solve(b)
}

pub fn motion6(m: &Motion<f64>) -> [f64; 6] {
    [
        m.angular.x,
        m.angular.y,
        m.angular.z,
        m.linear.x,
        m.linear.y,
        m.linear.z,
    ]
}
