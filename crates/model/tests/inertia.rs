//! Inertia edge cases (issue 12): every newly accepted description loads without warnings,
//! every newly rejected one fails with an error naming its culprit link or joint.

mod common;

use common::edge_cases::{accepted, rejected};
use lunar_model::{Model, ModelError};

#[test]
fn accepted_descriptions_load() {
    for case in accepted() {
        let loaded = Model::from_urdf_str(&case.xml, case.base)
            .unwrap_or_else(|e| panic!("{}: rejected: {e}", case.name));
        assert!(
            loaded.warnings.is_empty(),
            "{}: {:?}",
            case.name,
            loaded.warnings
        );
    }
}

#[test]
fn rejected_descriptions_name_the_culprit() {
    for case in rejected() {
        match Model::from_urdf_str(&case.xml, case.base) {
            Ok(_) => panic!("{}: accepted, expected an error", case.name),
            Err(e) => {
                let msg = e.to_string();
                assert!(
                    msg.contains(case.culprit),
                    "{}: `{msg}` should name {}",
                    case.name,
                    case.culprit
                );
            }
        }
    }
}

#[test]
fn zero_pivot_is_its_own_error_kind() {
    let kinds: Vec<(&str, bool)> = rejected()
        .iter()
        .map(|c| {
            let e = Model::from_urdf_str(&c.xml, c.base).unwrap_err();
            (c.name, matches!(e, ModelError::ZeroJointInertia { .. }))
        })
        .collect();
    for (name, zero_pivot) in kinds {
        let expect = !(name.starts_with("triangle")
            || name.starts_with("eigenvalue")
            || name.starts_with("negative")
            || name.starts_with("absurd"));
        assert_eq!(zero_pivot, expect, "{name}");
    }
}

#[test]
fn massless_links_merge_without_losing_rotor_inertia() {
    let case = accepted()
        .into_iter()
        .find(|c| c.name == "rotor_with_inertia_but_no_mass")
        .unwrap();
    let m = Model::from_urdf_str(&case.xml, case.base).unwrap().model;
    let rotor = &m.bodies[1].inertia;
    assert_eq!(rotor.mass, 0.0);
    assert_eq!(rotor.inertia_com[(2, 2)], 0.002);
}
