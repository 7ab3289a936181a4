//! The A1 in free flight (trunk 1 m up, no contact, PD kp 100 / kd 1,2,2 as `step_timing`,
//! semi-implicit Euler, dt 1 ms): one `World::step_derivatives`, printed as one JSON line with
//! the state, the targets and the joint blocks of `A`, `B` (rows `v⁺` of the 12 joints; columns
//! the joints' `q`, `v`, targets), in URDF joint order. Used by
//! scripts/bench/bench_step_derivatives.py to compare values with MuJoCo's mjd_transitionFD,
//! where the two models agree (rigid-body dynamics and the PD, no contact).
//! `cargo run --release -p lunar-sim --example step_jacobian_flight`

use lunar_model::{BaseKind, Model};
use lunar_sim::{Integrator, SimSettings, StepDerivatives, World, leg_pose_target};

fn main() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/a1/a1.urdf");
    let model = Model::from_urdf_file(path, BaseKind::Floating)
        .expect("A1 URDF")
        .model;
    let settings = SimSettings {
        integrator: Integrator::SemiImplicitEuler,
        ..SimSettings::default()
    };
    let mut w = World::new(model.clone(), settings).expect("world");
    let pose = [0.0, 0.9, -1.8];
    let mut q = vec![0.0; model.nq];
    q[2] = 1.0;
    q[6] = 1.0;
    let mut v = vec![0.0; model.nv];
    let mut u = Vec::new();
    for (j, n) in model.joint_names.iter().enumerate() {
        let b = model
            .bodies
            .iter()
            .find(|b| &b.joint_name == n)
            .expect("joint");
        let target = leg_pose_target(n, &pose);
        q[b.idx_q] = target + 0.05 * (j as f64 * 0.9).sin();
        v[b.idx_v] = 0.3 * (j as f64 * 1.7).cos();
        u.push(target);
    }
    w.set_state(&q, &v, 0.0).expect("state");
    let mut sd = StepDerivatives::new(&w);
    let info = w.step_derivatives(&u, &mut sd).expect("step");
    assert_eq!(info.contacts, 0, "free flight");
    let nv = model.nv;
    let idx: Vec<usize> = model
        .joint_names
        .iter()
        .map(|n| {
            model
                .bodies
                .iter()
                .find(|b| &b.joint_name == n)
                .unwrap()
                .idx_v
        })
        .collect();
    let block = |col: &dyn Fn(usize) -> usize, b: bool| -> Vec<Vec<f64>> {
        idx.iter()
            .map(|&r| {
                (0..idx.len())
                    .map(|j| {
                        if b {
                            sd.b[(nv + r, j)]
                        } else {
                            sd.a[(nv + r, col(j))]
                        }
                    })
                    .collect()
            })
            .collect()
    };
    let dvdq = block(&|j| idx[j], false);
    let dvdv = block(&|j| nv + idx[j], false);
    let dvdu = block(&|_| 0, true);
    let out = serde_json::json!({
        "q": q, "v": v, "u": u, "dvdq": dvdq, "dvdv": dvdv, "dvdu": dvdu,
    });
    println!("{out}");
}
