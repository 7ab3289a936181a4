//! End-to-end tests of `lunar-leap model inspect|dynamics`: output shape, agreement with the
//! committed Pinocchio fixture, and one test per bad-input case (non-zero exit, culprit named,
//! no panic).

mod common;

use common::{assert_fails_naming, repo, run};
use std::path::PathBuf;

fn tmp_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lunar-leap-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn inspect_json_has_the_contract_fields() {
    let a1 = repo("assets/a1/a1.urdf");
    let out = run(&["model", "inspect", a1.to_str().unwrap(), "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(j["nq"], 19);
    assert_eq!(j["nv"], 18);
    assert!((j["total_mass"].as_f64().unwrap() - 12.458).abs() < 1e-9);
    let names: Vec<&str> = j["joint_names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    assert_eq!(names.len(), 12);
    assert_eq!(
        &names[..3],
        &["FR_hip_joint", "FR_upper_joint", "FR_lower_joint"]
    );
    assert_eq!(names[3], "FL_hip_joint");
    assert_eq!(j["collision_shapes"].as_array().unwrap().len(), 21);
}

#[test]
fn inspect_text_and_fixed_base() {
    let arm = repo("assets/arm7/arm7.urdf");
    let out = run(&["model", "inspect", arm.to_str().unwrap(), "--base", "fixed"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("nq 7  nv 7"), "{text}");
}

fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    let num: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt();
    let den: f64 = b.iter().map(|y| y * y).sum::<f64>().sqrt().max(1e-300);
    num / den
}

/// The CLI path (JSON in, JSON out) reproduces Pinocchio's M, nle and qdd for the first
/// fixture states to 1e-9 relative (Euclidean / Frobenius norm).
#[test]
fn dynamics_matches_pinocchio_fixture() {
    let fixture: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(repo("tests/fixtures/pinocchio_a1.json")).unwrap(),
    )
    .unwrap();
    let g = -fixture["gravity"][2].as_f64().unwrap();
    let a1 = repo("assets/a1/a1.urdf");
    for (k, st) in fixture["states"]
        .as_array()
        .unwrap()
        .iter()
        .take(3)
        .enumerate()
    {
        let state = serde_json::json!({"q": st["q"], "v": st["v"], "tau": st["tau"]});
        let p = tmp_file(&format!("state{k}.json"), &state.to_string());
        let gs = g.to_string();
        let out = run(&[
            "model",
            "dynamics",
            a1.to_str().unwrap(),
            "--state",
            p.to_str().unwrap(),
            "--gravity",
            &gs,
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let vecf = |v: &serde_json::Value| -> Vec<f64> {
            v.as_array()
                .unwrap()
                .iter()
                .flat_map(|x| match x.as_array() {
                    Some(row) => row.iter().map(|y| y.as_f64().unwrap()).collect(),
                    None => vec![x.as_f64().unwrap()],
                })
                .collect()
        };
        for (ours, theirs) in [
            ("mass_matrix", "mass_matrix"),
            ("nonlinear_effects", "nle"),
            ("qdd_aba", "qdd"),
        ] {
            let e = rel_err(&vecf(&j[ours]), &vecf(&st[theirs]));
            assert!(e <= 1e-9, "state {k}: {ours} rel err {e:e} > 1e-9");
        }
    }
}

const GOOD_LINKS: &str = r#"
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>"#;

fn urdf_with(body: &str) -> String {
    format!(r#"<?xml version="1.0"?><robot name="bad">{body}</robot>"#)
}

fn inspect_fails(name: &str, xml: &str, culprit: &str) {
    let p = tmp_file(name, xml);
    assert_fails_naming(&run(&["model", "inspect", p.to_str().unwrap()]), culprit);
}

#[test]
fn missing_file_is_named() {
    assert_fails_naming(
        &run(&["model", "inspect", "/nonexistent/robot.urdf"]),
        "/nonexistent/robot.urdf",
    );
}

#[test]
fn malformed_xml_is_reported() {
    inspect_fails(
        "malformed.urdf",
        "<robot name='x'><link name='a'>",
        "malformed.urdf",
    );
}

#[test]
fn undefined_link_is_named() {
    let xml = urdf_with(&format!(
        r#"{GOOD_LINKS}<joint name="j" type="revolute"><parent link="base"/><child link="ghost"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#
    ));
    inspect_fails("undefined.urdf", &xml, "ghost");
}

#[test]
fn cycle_is_reported() {
    let xml = urdf_with(&format!(
        r#"{GOOD_LINKS}
        <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
        <joint name="j2" type="revolute"><parent link="arm"/><child link="base"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#
    ));
    let p = tmp_file("cycle.urdf", &xml);
    let out = run(&["model", "inspect", p.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("base") || err.contains("arm"), "{err}");
}

#[test]
fn negative_mass_is_named() {
    let xml = urdf_with(
        r#"<link name="heavy"><inertial><mass value="-2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>"#,
    );
    inspect_fails("mass.urdf", &xml, "heavy");
}

#[test]
fn non_positive_definite_inertia_is_named() {
    let xml = urdf_with(
        r#"<link name="flat"><inertial><mass value="1"/><inertia ixx="0.1" iyy="-0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>"#,
    );
    inspect_fails("inertia.urdf", &xml, "flat");
}

#[test]
fn planar_and_floating_joints_are_named() {
    for kind in ["planar", "floating"] {
        let xml = urdf_with(&format!(
            r#"{GOOD_LINKS}<joint name="odd_{kind}" type="{kind}"><parent link="base"/><child link="arm"/></joint>"#
        ));
        inspect_fails(&format!("{kind}.urdf"), &xml, &format!("odd_{kind}"));
    }
}

fn dynamics_fails(name: &str, state: &str, culprit: &str) {
    let p = tmp_file(name, state);
    let a1 = repo("assets/a1/a1.urdf");
    assert_fails_naming(
        &run(&[
            "model",
            "dynamics",
            a1.to_str().unwrap(),
            "--state",
            p.to_str().unwrap(),
        ]),
        culprit,
    );
}

fn zeros(n: usize) -> String {
    vec!["0"; n].join(",")
}

#[test]
fn wrong_length_state_is_named() {
    let q = format!("[0,0,0.3,0,0,0,1,{}]", zeros(12));
    dynamics_fails(
        "short_v.json",
        &format!(
            r#"{{"q": {q}, "v": [{}], "tau": [{}]}}"#,
            zeros(17),
            zeros(18)
        ),
        "v has length 17",
    );
}

#[test]
fn nan_in_state_is_named() {
    let q = format!("[0,0,0.3,0,0,0,1,{},NaN]", zeros(11));
    dynamics_fails(
        "nan_q.json",
        &format!(
            r#"{{"q": {q}, "v": [{}], "tau": [{}]}}"#,
            zeros(18),
            zeros(18)
        ),
        "q[18]",
    );
}

#[test]
fn unknown_flag_is_rejected_by_the_parser() {
    let out = run(&["model", "inspect", "--bogus"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--bogus"));
}

/// Issue 27: a floating trunk whose moments break the triangle inequality loads with one
/// warning, on stderr and in `inspect --json`; `--inertia strict` refuses it naming the link.
#[test]
fn non_physical_inertia_warns_once_and_strict_refuses_it() {
    let xml = urdf_with(
        r#"<link name="odd_trunk"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.3" ixy="0" ixz="0" iyz="0"/></inertial></link>"#,
    );
    let p = tmp_file("triangle.urdf", &xml);
    let out = run(&["model", "inspect", p.to_str().unwrap(), "--json"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert_eq!(err.matches("warning:").count(), 1, "{err}");
    assert!(err.contains("`odd_trunk`"), "{err}");
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let w = j["warnings"].as_array().unwrap();
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].as_str().unwrap().contains("`odd_trunk`"), "{w:?}");
    let strict = run(&[
        "model",
        "inspect",
        p.to_str().unwrap(),
        "--inertia",
        "strict",
    ]);
    assert_fails_naming(&strict, "odd_trunk");
    let repaired = run(&[
        "model",
        "inspect",
        p.to_str().unwrap(),
        "--inertia",
        "repair",
    ]);
    assert!(String::from_utf8_lossy(&repaired.stderr).contains("repaired to"));
}

/// `model dynamics` rejected an `a` field and printed no RNEA; it now returns
/// τ = RNEA(q, v, a), equal to Pinocchio's.
#[test]
fn dynamics_with_a_prints_rnea_matching_pinocchio() {
    let fixture: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(repo("tests/fixtures/pinocchio_a1.json")).unwrap(),
    )
    .unwrap();
    let g = (-fixture["gravity"][2].as_f64().unwrap()).to_string();
    let st = &fixture["states"][0];
    let state = serde_json::json!({"q": st["q"], "v": st["v"], "tau": st["tau"], "a": st["a"]});
    let p = tmp_file("state_a.json", &state.to_string());
    let a1 = repo("assets/a1/a1.urdf");
    let args = [
        "model",
        "dynamics",
        a1.to_str().unwrap(),
        "--state",
        p.to_str().unwrap(),
        "--gravity",
        &g,
    ];
    let out = run(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let f = |v: &serde_json::Value| -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let e = rel_err(&f(&j["tau_rnea"]), &f(&st["rnea"]));
    assert!(e <= 1e-9, "rnea rel err {e:e}");
    // without `a` there is no RNEA in the output
    let p0 = tmp_file(
        "state_no_a.json",
        &serde_json::json!({"q": st["q"], "v": st["v"], "tau": st["tau"]}).to_string(),
    );
    let out = run(&[
        "model",
        "dynamics",
        a1.to_str().unwrap(),
        "--state",
        p0.to_str().unwrap(),
    ]);
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(j.get("tau_rnea").is_none());
}

#[test]
fn wrong_length_acceleration_is_named() {
    let q = format!("[0,0,0.3,0,0,0,1,{}]", zeros(12));
    dynamics_fails(
        "short_a.json",
        &format!(
            r#"{{"q": {q}, "v": [{}], "tau": [{}], "a": [{}]}}"#,
            zeros(18),
            zeros(18),
            zeros(5)
        ),
        "a has length 5",
    );
}
