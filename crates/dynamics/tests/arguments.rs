//! Checked inputs in release builds: every public algorithm refuses arguments that do not fit
//! the model with a `DynamicsError` naming the argument, and writes nothing.

mod common;

use common::models::{a1, random_tree};
use lunar_dynamics::{
    Data, DynamicsError, Force, aba, centroidal_momentum, crba, difference, forward_kinematics,
    forward_kinematics_placements, frame_jacobian, frame_placement, frame_velocity,
    gravity_torques, integrate, kinetic_energy, neutral, nonlinear_effects, potential_energy,
    random_configuration, rnea,
};
use lunar_model::BaseKind;
use nalgebra::DMatrix;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn names(e: DynamicsError, argument: &str) {
    let msg = e.to_string();
    assert!(
        msg.starts_with(argument),
        "`{msg}` should name `{argument}`"
    );
}

#[test]
fn short_and_long_slices_are_named() {
    let m = a1();
    let mut d = Data::new(&m);
    let q = vec![0.0; m.nq];
    let v = vec![0.0; m.nv];
    for bad in [m.nq - 1, m.nq + 1] {
        let bq = vec![0.0; bad];
        names(aba(&m, &mut d, &bq, &v, &v, &[]).unwrap_err(), "q");
        names(rnea(&m, &mut d, &bq, &v, &v, &[]).unwrap_err(), "q");
        names(crba(&m, &mut d, &bq).unwrap_err(), "q");
        names(nonlinear_effects(&m, &mut d, &bq, &v).unwrap_err(), "q");
        names(gravity_torques(&m, &mut d, &bq).unwrap_err(), "q");
        names(forward_kinematics(&m, &mut d, &bq, &v).unwrap_err(), "q");
        names(
            forward_kinematics_placements(&m, &mut d, &bq).unwrap_err(),
            "q",
        );
        names(kinetic_energy(&m, &mut d, &bq, &v).unwrap_err(), "q");
        names(potential_energy(&m, &mut d, &bq).unwrap_err(), "q");
        names(centroidal_momentum(&m, &mut d, &bq, &v).unwrap_err(), "q");
    }
    for bad in [m.nv - 1, m.nv + 1] {
        let bv = vec![0.0; bad];
        names(aba(&m, &mut d, &q, &bv, &v, &[]).unwrap_err(), "v");
        names(aba(&m, &mut d, &q, &v, &bv, &[]).unwrap_err(), "tau");
        names(rnea(&m, &mut d, &q, &bv, &v, &[]).unwrap_err(), "v");
        names(rnea(&m, &mut d, &q, &v, &bv, &[]).unwrap_err(), "a");
        names(nonlinear_effects(&m, &mut d, &q, &bv).unwrap_err(), "v");
        names(forward_kinematics(&m, &mut d, &q, &bv).unwrap_err(), "v");
        names(kinetic_energy(&m, &mut d, &q, &bv).unwrap_err(), "v");
    }
    let fext = vec![Force::zero(); 2];
    names(aba(&m, &mut d, &q, &v, &v, &fext).unwrap_err(), "fext");
    names(rnea(&m, &mut d, &q, &v, &v, &fext).unwrap_err(), "fext");
}

#[test]
fn configuration_helpers_check_lengths() {
    let m = a1();
    let q = vec![0.0; m.nq];
    let v = vec![0.0; m.nv];
    let mut out_q = vec![0.0; m.nq];
    let mut out_v = vec![0.0; m.nv];
    let mut short = vec![0.0; 3];
    names(
        integrate(&m, &q[1..], &v, 0.1, &mut out_q).unwrap_err(),
        "q",
    );
    names(
        integrate(&m, &q, &v[1..], 0.1, &mut out_q).unwrap_err(),
        "v",
    );
    names(integrate(&m, &q, &v, 0.1, &mut short).unwrap_err(), "q_out");
    names(difference(&m, &q[1..], &q, &mut out_v).unwrap_err(), "q0");
    names(difference(&m, &q, &q[1..], &mut out_v).unwrap_err(), "q1");
    names(difference(&m, &q, &q, &mut short).unwrap_err(), "v_out");
    names(neutral(&m, &mut short).unwrap_err(), "q_out");
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    names(
        random_configuration(&m, &mut rng, &mut short).unwrap_err(),
        "q_out",
    );
    assert_eq!(short, vec![0.0; 3], "nothing written on error");
}

#[test]
fn frames_outputs_and_foreign_data_are_refused() {
    let m = a1();
    let mut d = Data::new(&m);
    let mut q = vec![0.0; m.nq];
    neutral(&m, &mut q).unwrap();
    forward_kinematics_placements(&m, &mut d, &q).unwrap();
    let nf = m.frames.len();
    let e = frame_placement(&m, &d, nf).unwrap_err();
    assert_eq!(
        e,
        DynamicsError::FrameOutOfRange {
            frame: nf,
            nframes: nf
        }
    );
    assert!(frame_velocity(&m, &d, nf).is_err());
    let mut j = DMatrix::zeros(6, m.nv);
    assert!(frame_jacobian(&m, &d, nf, &mut j).is_err());
    let mut wrong = DMatrix::from_element(6, m.nv - 1, 7.0);
    names(frame_jacobian(&m, &d, 0, &mut wrong).unwrap_err(), "out");
    assert!(wrong.iter().all(|&x| x == 7.0), "out untouched on error");
    // a Data of another model
    let other = random_tree(3, 5, BaseKind::Floating);
    let mut od = Data::new(&other);
    let e = aba(&m, &mut od, &q, &vec![0.0; m.nv], &vec![0.0; m.nv], &[]).unwrap_err();
    assert!(matches!(e, DynamicsError::DataMismatch { .. }), "{e}");
    assert!(frame_placement(&m, &od, 0).is_err());
}

#[test]
fn nothing_is_written_on_error() {
    let m = a1();
    let mut d = Data::new(&m);
    let q = vec![0.0; m.nq];
    let v = vec![0.0; m.nv];
    d.qdd.fill(3.0);
    d.tau.fill(4.0);
    d.mass_matrix.fill(5.0);
    let before = d.world_from_body.clone();
    assert!(aba(&m, &mut d, &q, &v, &v[1..], &[]).is_err());
    assert!(rnea(&m, &mut d, &q, &v, &v[1..], &[]).is_err());
    assert!(crba(&m, &mut d, &q[1..]).is_err());
    assert!(d.qdd.iter().all(|&x| x == 3.0));
    assert!(d.tau.iter().all(|&x| x == 4.0));
    assert!(d.mass_matrix.iter().all(|&x| x == 5.0));
    assert_eq!(d.world_from_body, before);
}
