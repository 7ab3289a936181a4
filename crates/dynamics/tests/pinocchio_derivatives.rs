//! Analytic RNEA / ABA derivatives against Pinocchio 4.1's `computeRNEADerivatives` /
//! `computeABADerivatives` (`tests/fixtures/pinocchio_derivatives.json`, written by
//! `scripts/reference/pinocchio_derivatives.py`): the A1 floating, the arm fixed and a random
//! 30-link tree floating. Norm-wise relative ‖ours − pinocchio‖_F / ‖pinocchio‖_F ≤ 1e-9.

use lunar_dynamics::{Data, DerivativesData, aba_derivatives, rnea_derivatives};
use lunar_model::{BaseKind, Model, RandomTreeOptions, random_tree_urdf};
use nalgebra::{DMatrix, Vector3};
use serde_json::Value;

const TOL: f64 = 1e-9;
const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

fn matrix(v: &Value) -> DMatrix<f64> {
    let rows: Vec<Vec<f64>> = v.as_array().expect("rows").iter().map(nums).collect();
    DMatrix::from_fn(rows.len(), rows.len(), |i, j| rows[i][j])
}

fn fixture() -> Value {
    let path = format!("{ROOT}/tests/fixtures/pinocchio_derivatives.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!("{path} is missing ({e}); run scripts/reference/pinocchio_derivatives.py")
    });
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: invalid JSON: {e}"))
}

#[test]
fn derivatives_match_pinocchio() {
    let fx = fixture();
    let g = nums(&fx["gravity"]);
    let mut worst = 0.0f64;
    let robots = fx["robots"].as_array().expect("robots");
    assert_eq!(robots.len(), 3, "A1, arm7 and a random tree");
    for r in robots {
        let urdf = format!("{ROOT}/{}", r["urdf"].as_str().expect("urdf"));
        let base = match r["base"].as_str().expect("base") {
            "floating" => BaseKind::Floating,
            _ => BaseKind::Fixed,
        };
        let mut model = Model::from_urdf_file(&urdf, base)
            .unwrap_or_else(|e| panic!("{urdf}: {e}"))
            .model;
        model.gravity = Vector3::new(g[0], g[1], g[2]);
        let names: Vec<String> = r["joint_names"]
            .as_array()
            .expect("joint_names")
            .iter()
            .map(|s| s.as_str().expect("name").to_string())
            .collect();
        assert_eq!(names, model.joint_names, "{urdf}: joint order differs");
        let mut data = Data::new(&model);
        let mut dd = DerivativesData::new(&model);
        for (k, s) in r["states"].as_array().expect("states").iter().enumerate() {
            let (q, v, tau, a) = (nums(&s["q"]), nums(&s["v"]), nums(&s["tau"]), nums(&s["a"]));
            aba_derivatives(&model, &mut data, &mut dd, &q, &v, &tau).unwrap();
            let mut check = |got: &DMatrix<f64>, key: &str| {
                let want = matrix(&s[key]);
                let e = (got - &want).norm() / want.norm().max(1e-300);
                worst = worst.max(e);
                assert!(e <= TOL, "{urdf} state {k}: {key} rel {e:.2e} > {TOL:e}");
            };
            check(&dd.daba_dq, "daba_dq");
            check(&dd.daba_dv, "daba_dv");
            check(&dd.minv, "daba_dtau");
            rnea_derivatives(&model, &mut dd, &q, &v, &a);
            check(&dd.dtau_dq, "drnea_dq");
            check(&dd.dtau_dv, "drnea_dv");
            check(&dd.mass_matrix, "drnea_da");
        }
    }
    eprintln!("worst relative error vs Pinocchio: {worst:.2e}");
}

/// The committed random tree is `random_tree_urdf(7, 30, default)`, so the fixture tests the
/// generator's tree and not a stale copy.
#[test]
fn committed_random_tree_is_the_generators() {
    let path = format!("{ROOT}/tests/fixtures/random_tree_7_30.urdf");
    let text = std::fs::read_to_string(&path).expect("random tree URDF");
    assert_eq!(
        text,
        random_tree_urdf(7, 30, &RandomTreeOptions::default()),
        "{path} differs from random_tree_urdf(7, 30); regenerate it with the random_urdf example"
    );
}
