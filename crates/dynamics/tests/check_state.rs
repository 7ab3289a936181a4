//! check_state names the offending vector and index.

mod common;

use common::models as testing;
use lunar_dynamics::{StateError, check_state, neutral};

#[test]
fn check_state_reports_vector_and_index() {
    let model = testing::a1();
    let mut q = vec![0.0; model.nq];
    neutral(&model, &mut q).unwrap();
    let v = vec![0.0; model.nv];
    let tau = vec![0.0; model.nv];
    assert_eq!(check_state(&model, &q, &v, &tau), Ok(()));

    let e = check_state(&model, &q[..5], &v, &tau).unwrap_err();
    assert_eq!(
        e,
        StateError::WrongLength {
            vector: "q",
            expected: 19,
            got: 5
        }
    );
    assert!(
        e.to_string().contains("q has length 5, expected 19"),
        "message: {e}"
    );
    let e = check_state(&model, &q, &v[..17], &tau).unwrap_err();
    assert_eq!(
        e,
        StateError::WrongLength {
            vector: "v",
            expected: 18,
            got: 17
        }
    );
    let long = vec![0.0; 20];
    let e = check_state(&model, &q, &v, &long).unwrap_err();
    assert_eq!(
        e,
        StateError::WrongLength {
            vector: "tau",
            expected: 18,
            got: 20
        }
    );

    let mut vn = v.clone();
    vn[9] = f64::NAN;
    let e = check_state(&model, &q, &vn, &tau).unwrap_err();
    assert!(
        matches!(
            e,
            StateError::NotFinite {
                vector: "v",
                index: 9,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(
        e.to_string().starts_with("v[9] is not finite"),
        "message: {e}"
    );
    let mut tn = tau.clone();
    tn[3] = f64::INFINITY;
    assert!(matches!(
        check_state(&model, &q, &v, &tn),
        Err(StateError::NotFinite {
            vector: "tau",
            index: 3,
            ..
        })
    ));
    let mut qn = q.clone();
    qn[12] = f64::NAN;
    assert!(matches!(
        check_state(&model, &qn, &v, &tau),
        Err(StateError::NotFinite {
            vector: "q",
            index: 12,
            ..
        })
    ));

    let mut qq = q.clone();
    qq[6] = 2.0;
    let e = check_state(&model, &qq, &v, &tau).unwrap_err();
    assert_eq!(
        e,
        StateError::QuaternionNotUnit {
            index: 3,
            norm: 2.0
        }
    );
    assert!(e.to_string().contains("q[3..7]"), "message: {e}");
}
