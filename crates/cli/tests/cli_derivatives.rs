//! End-to-end tests of `lunar-leap model derivatives`: the JSON reproduces Pinocchio's
//! `computeABADerivatives` (committed fixture) for the A1 floating and the arm fixed, and a
//! bad state fails naming the culprit.

mod common;

use common::{assert_fails_naming, repo, run};
use serde_json::Value;
use std::path::PathBuf;

fn tmp_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lunar-leap-cli-deriv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn flat(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("rows")
        .iter()
        .flat_map(|r| {
            r.as_array()
                .expect("row")
                .iter()
                .map(|x| x.as_f64().unwrap())
        })
        .collect()
}

fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let num: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt();
    let den: f64 = b.iter().map(|y| y * y).sum::<f64>().sqrt().max(1e-300);
    num / den
}

/// The first state of each fixture robot, through the CLI, matches Pinocchio to 1e-9.
#[test]
fn derivatives_match_pinocchio_fixture() {
    let fx: Value = serde_json::from_str(
        &std::fs::read_to_string(repo("tests/fixtures/pinocchio_derivatives.json")).unwrap(),
    )
    .unwrap();
    let g = (-fx["gravity"][2].as_f64().unwrap()).to_string();
    for r in fx["robots"].as_array().unwrap().iter().take(2) {
        let st = &r["states"][0];
        let state = serde_json::json!({"q": st["q"], "v": st["v"], "tau": st["tau"]});
        let base = r["base"].as_str().unwrap();
        let p = tmp_file(&format!("{base}.json"), &state.to_string());
        let urdf = repo(r["urdf"].as_str().unwrap());
        let out = run(&[
            "model",
            "derivatives",
            urdf.to_str().unwrap(),
            "--state",
            p.to_str().unwrap(),
            "--base",
            base,
            "--gravity",
            &g,
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let j: Value = serde_json::from_slice(&out.stdout).unwrap();
        let nv = st["v"].as_array().unwrap().len();
        for key in ["daba_dq", "daba_dv", "daba_dtau"] {
            let ours = flat(&j[key]);
            assert_eq!(ours.len(), nv * nv, "{key} is not nv×nv");
            let e = rel_err(&ours, &flat(&st[key]));
            assert!(e <= 1e-9, "{base}: {key} rel err {e:e} > 1e-9");
        }
    }
}

#[test]
fn wrong_length_state_is_named() {
    let zeros = |n: usize| vec!["0"; n].join(",");
    let q = format!("[0,0,0.3,0,0,0,1,{}]", zeros(12));
    let p = tmp_file(
        "short_tau.json",
        &format!(
            r#"{{"q": {q}, "v": [{}], "tau": [{}]}}"#,
            zeros(18),
            zeros(16)
        ),
    );
    let a1 = repo("assets/a1/a1.urdf");
    assert_fails_naming(
        &run(&[
            "model",
            "derivatives",
            a1.to_str().unwrap(),
            "--state",
            p.to_str().unwrap(),
        ]),
        "tau has length 16",
    );
}
