//! Loader conformance (issue 27): every robot description the project can ship or install with a
//! free licence (assets/, and the pybullet_data URDFs copied under tests/fixtures/conformance/)
//! against Pinocchio 4.1 (`tests/fixtures/conformance/pinocchio_conformance.json`, written by
//! `scripts/reference/pinocchio_conformance.py`; floating base, lunar gravity).
//!
//! Every description Pinocchio builds must load here, unless its model is singular or
//! indefinite (then Pinocchio's own mass matrix shows it); each loaded one must equal Pinocchio
//! to ≤ 1e-9 on M, nle, ABA and RNEA (norm-wise relative). Refusals are counted by cause.
//! `cargo test --release -p lunar-dynamics --test conformance -- --nocapture` prints the table.

mod common;

use std::collections::BTreeMap;

use common::rel;
use lunar_dynamics::{Data, aba, crba, nonlinear_effects, rnea};
use lunar_model::{BaseKind, Model};
use nalgebra::Vector3;
use serde_json::Value;

const TOL: f64 = 1e-9;

/// Descriptions Pinocchio builds that we refuse on purpose, with the cause and why: Pinocchio
/// (urdfdom) drops a `<collision>` it cannot parse and ignores joint limits, while our
/// collisions drive the contact model and a lower limit above the upper one is a defect.
const DELIBERATE: [(&str, &str, &str); 3] = [
    (
        "pybullet_data/cube_no_rotation.urdf",
        "LimitOrder",
        "lower 1 > upper -1 (pybullet's 'no limit'); singular in Pinocchio too",
    ),
    (
        "pybullet_data/plane_implicit.urdf",
        "Parse",
        "collision <plane> (a pybullet extension); massless, singular in Pinocchio too",
    ),
    (
        "pybullet_data/toys/concave_box.urdf",
        "Parse",
        "collision <cdf> (a pybullet extension); massless, singular in Pinocchio too",
    ),
];

/// Pinocchio's mass matrix counts as singular or indefinite below this smallest eigenvalue
/// (relative to the largest).
const SINGULAR: f64 = 1e-9;

/// One description's outcome.
#[derive(Debug)]
struct Row {
    urdf: String,
    pinocchio: bool,
    /// `Ok(warnings by kind)` or `Err(cause)` (the error variant's name).
    ours: Result<BTreeMap<String, usize>, String>,
    /// Worst relative error over M, nle, ABA, RNEA (None when nothing was compared).
    worst: Option<f64>,
    /// Pinocchio's model is singular or indefinite at some state (ABA not finite, or M's
    /// smallest eigenvalue ≤ SINGULAR relative).
    singular: bool,
}

/// The variant name of an enum value from its `Debug` text.
fn variant(debug: String) -> String {
    debug
        .split(|c: char| !c.is_alphanumeric() && c != '_')
        .next()
        .unwrap_or_default()
        .to_string()
}

fn nums(v: &Value) -> Option<Vec<f64>> {
    v.as_array()?.iter().map(Value::as_f64).collect()
}

fn run() -> Vec<Row> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let path = format!("{root}/tests/fixtures/conformance/pinocchio_conformance.json");
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{path}: {e}; run scripts/reference/pinocchio_conformance.py"));
    let fx: Value = serde_json::from_str(&text).expect("valid JSON");
    let g = nums(&fx["gravity"]).expect("gravity");
    let robots = fx["robots"].as_array().expect("robots");
    let mut rows = Vec::new();
    for r in robots {
        let urdf = r["urdf"].as_str().expect("urdf").to_string();
        let pinocchio = r["pinocchio_loads"].as_bool().expect("pinocchio_loads");
        let states = r["states"].as_array().cloned().unwrap_or_default();
        let singular = states.iter().any(|s| {
            nums(&s["qdd"]).is_none() || s["m_min_eig_rel"].as_f64().is_none_or(|x| x <= SINGULAR)
        });
        let loaded = Model::from_urdf_file(format!("{root}/{urdf}"), BaseKind::Floating);
        let (ours, worst) = match loaded {
            Err(e) => (Err(variant(format!("{e:?}"))), None),
            Ok(l) => {
                let mut kinds = BTreeMap::new();
                for w in &l.warnings {
                    *kinds.entry(variant(format!("{w:?}"))).or_default() += 1;
                }
                let mut model = l.model;
                model.gravity = Vector3::new(g[0], g[1], g[2]);
                let worst = (!states.is_empty()).then(|| compare(&urdf, &model, r, &states));
                (Ok(kinds), worst)
            }
        };
        rows.push(Row {
            urdf,
            pinocchio,
            ours,
            worst,
            singular,
        });
    }
    rows
}

/// Worst relative error of M, nle, ABA and RNEA over the states (∞ where Pinocchio's value is
/// not finite but ours is).
fn compare(urdf: &str, model: &Model<f64>, r: &Value, states: &[Value]) -> f64 {
    let names: Vec<&str> = r["joint_names"]
        .as_array()
        .expect("joint_names")
        .iter()
        .map(|s| s.as_str().unwrap())
        .collect();
    assert_eq!(names, model.joint_names, "{urdf}: joint order");
    let mut data = Data::new(model);
    let mut worst = 0.0f64;
    let mut err = |ours: &[f64], theirs: &Value| {
        worst = worst.max(nums(theirs).map_or(f64::INFINITY, |t| rel(ours, &t)));
    };
    for s in states {
        let q = nums(&s["q"]).unwrap();
        let v = nums(&s["v"]).unwrap();
        let tau = nums(&s["tau"]).unwrap();
        let a = nums(&s["a"]).unwrap();
        let m = crba(model, &mut data, &q).unwrap().transpose(); // row-major
        err(m.as_slice(), &s["mass_matrix"]);
        let nle = nonlinear_effects(model, &mut data, &q, &v).unwrap().clone();
        err(nle.as_slice(), &s["nle"]);
        let qdd = aba(model, &mut data, &q, &v, &tau, &[]).unwrap().clone();
        err(qdd.as_slice(), &s["qdd"]);
        let t = rnea(model, &mut data, &q, &v, &a, &[]).unwrap().clone();
        err(t.as_slice(), &s["rnea"]);
    }
    worst
}

fn table(rows: &[Row]) -> String {
    let mut s = String::from(
        "| file | Pinocchio loads | ours loads | warnings | worst error |\n|---|---|---|---|---|\n",
    );
    for r in rows {
        let file = r.urdf.trim_start_matches("tests/fixtures/conformance/");
        let (ours, warnings) = match &r.ours {
            Ok(w) if w.is_empty() => ("yes".to_string(), "-".to_string()),
            Ok(w) => (
                "yes".to_string(),
                w.iter()
                    .map(|(k, n)| format!("{k} ×{n}"))
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
            Err(cause) => (format!("no: {cause}"), "-".to_string()),
        };
        let worst = r.worst.map_or("-".to_string(), |w| format!("{w:.1e}"));
        let pin = if r.pinocchio {
            if r.singular { "yes (singular)" } else { "yes" }
        } else {
            "no"
        };
        s += &format!("| {file} | {pin} | {ours} | {warnings} | {worst} |\n");
    }
    s
}

#[test]
fn every_description_pinocchio_builds_loads_here_unless_singular() {
    let rows = run();
    println!("{}", table(&rows));
    let mut refusals: BTreeMap<String, usize> = BTreeMap::new();
    let mut problems = Vec::new();
    for r in &rows {
        match (&r.ours, r.pinocchio) {
            (Ok(_), true) => match r.worst {
                None => problems.push(format!("{}: no states to compare", r.urdf)),
                Some(w) if w > TOL => {
                    problems.push(format!("{}: error {w:e} > {TOL:e}", r.urdf));
                }
                Some(_) if r.singular => {
                    problems.push(format!("{}: Pinocchio's model is singular", r.urdf));
                }
                Some(_) => {}
            },
            (Err(cause), true) => {
                *refusals.entry(cause.clone()).or_default() += 1;
                let justified = matches!(
                    cause.as_str(),
                    "ZeroJointInertia" | "InertiaNotPositiveSemidefinite"
                );
                let deliberate = DELIBERATE
                    .iter()
                    .any(|(f, c, _)| r.urdf.ends_with(f) && c == cause);
                if !(deliberate || (justified && r.singular)) {
                    problems.push(format!(
                        "{}: Pinocchio builds it (singular: {}), we refuse it ({cause})",
                        r.urdf, r.singular
                    ));
                }
            }
            (Err(cause), false) => {
                *refusals
                    .entry(format!("{cause} (Pinocchio too)"))
                    .or_default() += 1;
            }
            (Ok(_), false) => {
                *refusals
                    .entry("none (Pinocchio refuses)".into())
                    .or_default() += 1;
            }
        }
    }
    println!("refusals by cause: {refusals:?}");
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    // Before issue 27 (main at bd59723) the same run refused 30 of the 90 descriptions
    // Pinocchio builds: these 17, 10 for the triangle inequality and 3 more Parse errors (a
    // robot-level <material> urdf-rs cannot parse in racecar.urdf, a repeated <axis> in
    // spirit40newer.urdf, a collision mesh scale of four numbers in racecar_differential.urdf).
    let expected: BTreeMap<String, usize> = [
        ("ZeroJointInertia", 14),
        ("LimitOrder", 1),
        ("Parse", 2),
        ("Parse (Pinocchio too)", 5),
        ("NoLinks (Pinocchio too)", 1),
        ("UnsupportedJoint (Pinocchio too)", 1),
    ]
    .into_iter()
    .map(|(k, n)| (k.to_string(), n))
    .collect();
    assert_eq!(refusals, expected);
}
