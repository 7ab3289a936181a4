//! Comparison against the Pinocchio fixtures `tests/fixtures/pinocchio_*.json` (written by
//! `scripts/reference/pinocchio_fixtures.py`; q, v, Jacobian columns in our order). Shared by
//! the test `pinocchio_fixtures.rs` and the example `pinocchio_table`.
//!
//! Error measures (worst over the fixture's states, and over its frames):
//! - M, nle, ABA, RNEA, Jacobians: norm-wise relative, ‖ours − pin‖ / ‖pin‖ (Frobenius for
//!   matrices, 2-norm for vectors; ‖pin‖ floored at 1e-300);
//! - energies: |ours − pin| / max(|pin|, 1 J) (the potential energy crosses zero);
//! - placements: max(‖ΔR‖_max, ‖Δp‖ / max(‖p‖, 1 m)).
#![allow(dead_code)]

use lunar_dynamics::{
    Data, aba, crba, forward_kinematics, frame_jacobian, frame_placement, kinetic_energy,
    nonlinear_effects, potential_energy, rnea,
};
use lunar_model::{BaseKind, Model};
use nalgebra::{DMatrix, Vector3};
use serde_json::Value;

/// The worst errors of one robot against Pinocchio.
#[derive(Clone, Debug, Default)]
pub struct Errors {
    /// Robot (fixture) name.
    pub name: String,
    /// `"floating"` or `"fixed"`.
    pub base: String,
    /// Velocity dimension.
    pub nv: usize,
    /// Number of states compared.
    pub states: usize,
    /// Number of frames compared per state.
    pub frames: usize,
    /// Mass matrix.
    pub mass_matrix: f64,
    /// Nonlinear effects.
    pub nle: f64,
    /// ABA accelerations.
    pub aba: f64,
    /// RNEA torques.
    pub rnea: f64,
    /// Kinetic energy.
    pub kinetic: f64,
    /// Potential energy.
    pub potential: f64,
    /// Frame placements.
    pub placement: f64,
    /// Frame Jacobians.
    pub jacobian: f64,
}

impl Errors {
    /// The largest of all the errors.
    pub fn worst(&self) -> f64 {
        [
            self.mass_matrix,
            self.nle,
            self.aba,
            self.rnea,
            self.kinetic,
            self.potential,
            self.placement,
            self.jacobian,
        ]
        .into_iter()
        .fold(0.0, f64::max)
    }
}

/// Every fixture, in the order of the generator's DEFAULTS.
pub const FIXTURES: [&str; 11] = [
    "a1",
    "a1_triangle",
    "arm7",
    "panda",
    "kuka_iiwa",
    "cartpole",
    "laikago",
    "aliengo",
    "minitaur",
    "r2d2",
    "humanoid_tree",
];

fn nums(v: &Value, what: &str) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("{what} is not an array"))
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

fn rows(v: &Value, what: &str) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("{what} is not an array"))
        .iter()
        .flat_map(|row| nums(row, what))
        .collect()
}

fn rel(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let d: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    let n: f64 = b.iter().map(|y| y * y).sum();
    d.sqrt() / n.sqrt().max(1e-300)
}

fn energy_err(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1.0)
}

/// Loads `tests/fixtures/pinocchio_{name}.json` and its URDF, compares every quantity.
pub fn compare(name: &str) -> Errors {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let path = format!("{root}/tests/fixtures/pinocchio_{name}.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "Pinocchio fixture {path} is missing ({e}); run scripts/reference/pinocchio_fixtures.py"
        )
    });
    let fx: Value =
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: invalid JSON: {e}"));
    let urdf = format!("{root}/{}", fx["urdf"].as_str().expect("urdf"));
    let base_name = fx["base"].as_str().expect("base").to_string();
    let base = match base_name.as_str() {
        "floating" => BaseKind::Floating,
        "fixed" => BaseKind::Fixed,
        b => panic!("{path}: unknown base {b}"),
    };
    let g = nums(&fx["gravity"], "gravity");
    let mut model = Model::from_urdf_file(&urdf, base)
        .unwrap_or_else(|e| panic!("{urdf}: {e}"))
        .model;
    model.gravity = Vector3::new(g[0], g[1], g[2]);
    let names: Vec<String> = fx["joint_names"]
        .as_array()
        .expect("joint_names")
        .iter()
        .map(|s| s.as_str().unwrap().to_string())
        .collect();
    assert_eq!(
        names, model.joint_names,
        "{path}: joint order differs from the model's coordinate order"
    );
    let mut data = Data::new(&model);
    let states = fx["states"].as_array().expect("states");
    assert!(!states.is_empty(), "{path}: no states");
    let mut e = Errors {
        name: name.to_string(),
        base: base_name,
        nv: model.nv,
        states: states.len(),
        ..Errors::default()
    };
    let mut jac = DMatrix::zeros(6, model.nv);
    for s in states {
        let q = nums(&s["q"], "q");
        let v = nums(&s["v"], "v");
        let tau = nums(&s["tau"], "tau");
        let a = nums(&s["a"], "a");
        let m = crba(&model, &mut data, &q).unwrap().transpose(); // row-major compare
        e.mass_matrix = e
            .mass_matrix
            .max(rel(m.as_slice(), &rows(&s["mass_matrix"], "M")));
        let nle = nonlinear_effects(&model, &mut data, &q, &v).unwrap();
        e.nle = e.nle.max(rel(nle.as_slice(), &nums(&s["nle"], "nle")));
        let qdd = aba(&model, &mut data, &q, &v, &tau, &[]).unwrap();
        e.aba = e.aba.max(rel(qdd.as_slice(), &nums(&s["qdd"], "qdd")));
        let t = rnea(&model, &mut data, &q, &v, &a, &[]).unwrap();
        e.rnea = e.rnea.max(rel(t.as_slice(), &nums(&s["rnea"], "rnea")));
        let ke = kinetic_energy(&model, &mut data, &q, &v).unwrap();
        e.kinetic = e
            .kinetic
            .max(energy_err(ke, s["kinetic_energy"].as_f64().unwrap()));
        let pe = potential_energy(&model, &mut data, &q).unwrap();
        e.potential = e
            .potential
            .max(energy_err(pe, s["potential_energy"].as_f64().unwrap()));
        forward_kinematics(&model, &mut data, &q, &v).unwrap();
        let frames = s["frames"].as_array().expect("frames");
        e.frames = frames.len();
        for f in frames {
            let fname = f["name"].as_str().unwrap();
            let id = model
                .frame_index(fname)
                .unwrap_or_else(|| panic!("{path}: no frame {fname}"));
            let x = frame_placement(&model, &data, id).unwrap();
            let r_ref = rows(&f["rotation"], "rotation");
            let r = x.rotation.transpose(); // row-major
            let dr = r
                .as_slice()
                .iter()
                .zip(&r_ref)
                .fold(0.0f64, |w, (a, b)| w.max((a - b).abs()));
            let p_ref = nums(&f["translation"], "translation");
            let dp = (x.translation - Vector3::from_column_slice(&p_ref)).norm()
                / Vector3::from_column_slice(&p_ref).norm().max(1.0);
            e.placement = e.placement.max(dr.max(dp));
            frame_jacobian(&model, &data, id, &mut jac).unwrap();
            let j = jac.transpose();
            e.jacobian = e
                .jacobian
                .max(rel(j.as_slice(), &rows(&f["jacobian"], "jacobian")));
        }
    }
    e
}
