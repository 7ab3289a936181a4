//! Every quantity Pinocchio computes for us, on every fixture robot: M, nle, ABA, RNEA,
//! kinetic and potential energy, frame placements and LOCAL_WORLD_ALIGNED frame Jacobians
//! (`tests/fixtures/pinocchio_*.json`; measures in `common/pinocchio.rs`), all ≤ 1e-9.
//! The table of worst errors: `cargo run --release -p lunar-dynamics --example pinocchio_table`.

mod common;

use common::pinocchio::compare;

const TOL: f64 = 1e-9;

fn check(name: &str) {
    let e = compare(name);
    assert!(e.frames > 0, "{name}: no frames in the fixture");
    assert!(e.worst() <= TOL, "{name}: {e:?} exceeds {TOL:e}");
}

#[test]
fn pinocchio_a1() {
    check("a1");
}

/// The A1 with `FR_upper`'s inertia 4 % beyond the triangle inequality
/// (`scripts/reference/triangle_a1.py`): loaded as written with a warning, as Pinocchio does.
#[test]
fn pinocchio_a1_triangle() {
    check("a1_triangle");
}

#[test]
fn pinocchio_arm7() {
    check("arm7");
}

#[test]
fn pinocchio_panda_fixed_arm_with_massless_links() {
    check("panda");
}

#[test]
fn pinocchio_kuka_iiwa() {
    check("kuka_iiwa");
}

#[test]
fn pinocchio_cartpole_with_massless_rail() {
    check("cartpole");
}

#[test]
fn pinocchio_laikago() {
    check("laikago");
}

#[test]
fn pinocchio_aliengo() {
    check("aliengo");
}

#[test]
fn pinocchio_minitaur() {
    check("minitaur");
}

#[test]
fn pinocchio_r2d2() {
    check("r2d2");
}

#[test]
fn pinocchio_humanoid_tree() {
    check("humanoid_tree");
}

#[test]
fn every_fixture_has_a_test() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures");
    let mut found: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let n = e.unwrap().file_name().into_string().unwrap();
            n.strip_prefix("pinocchio_")
                .and_then(|n| n.strip_suffix(".json"))
                .map(str::to_string)
        })
        .collect();
    found.sort();
    // The derivatives fixture has its own test, which must read it.
    let derivatives = include_str!("pinocchio_derivatives.rs");
    assert!(derivatives.contains("pinocchio_derivatives.json"));
    found.retain(|n| n != "derivatives");
    let mut listed: Vec<String> = common::pinocchio::FIXTURES
        .iter()
        .map(|s| s.to_string())
        .collect();
    listed.sort();
    assert_eq!(found, listed);
}
