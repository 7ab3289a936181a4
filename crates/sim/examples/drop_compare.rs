//! Runs the drop protocol and compares it with the PyBullet fixtures in tests/fixtures.
//! `cargo run --release -p lunar-sim --example drop_compare -- [k] [lambda] [eps] [semi]`

use lunar_model::{BaseKind, Model};
use lunar_sim::{DropOptions, Integrator, SimSettings, drop_protocol};

fn read_z(path: &str) -> Vec<(f64, f64)> {
    let text = std::fs::read_to_string(path).expect("fixture");
    text.lines()
        .skip(1)
        .map(|l| {
            let f: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (f[0], f[3])
        })
        .collect()
}

fn main() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let model = Model::from_urdf_file(format!("{root}/assets/a1/a1.urdf"), BaseKind::Floating)
        .expect("urdf")
        .model;
    let args: Vec<String> = std::env::args().collect();
    let mut s = SimSettings::default();
    if let Some(k) = args.get(1) {
        s.contact.stiffness = k.parse().unwrap();
    }
    if let Some(l) = args.get(2) {
        s.contact.damping = l.parse().unwrap();
    }
    if let Some(e) = args.get(3) {
        s.contact.friction_velocity = e.parse().unwrap();
    }
    if args.get(4).is_some_and(|a| a == "semi") {
        s.integrator = Integrator::SemiImplicitEuler;
    }
    let hs: Vec<f64> = std::env::var("HS")
        .map(|s| s.split(',').map(|x| x.parse().unwrap()).collect())
        .unwrap_or(vec![0.5, 0.8]);
    let fixdir = std::env::var("FIXDIR").unwrap_or(format!("{root}/tests/fixtures"));
    for h in hs {
        for mu in [0.5, 0.8] {
            let t0 = std::time::Instant::now();
            let log = drop_protocol(
                &model,
                &s,
                &DropOptions {
                    height: h,
                    friction: mu,
                    ..DropOptions::default()
                },
            )
            .expect("drop");
            let el = t0.elapsed().as_secs_f64();
            let refz = read_z(&format!("{fixdir}/drop_pb_h{h}_mu{mu}.csv"));
            let n = refz.len().min(log.rows.len());
            let (mut se, mut mx, mut tmx) = (0.0, 0.0f64, 0.0);
            for i in 0..n {
                let d = log.rows[i].z - refz[i].1;
                se += d * d;
                if d.abs() > mx {
                    mx = d.abs();
                    tmx = refz[i].0;
                }
            }
            if std::env::var("TRACE").is_ok() {
                for i in (0..n).step_by(10) {
                    let r = &log.rows[i];
                    println!(
                        "  t {:.2} ours z {:.4} x {:.4} pitch {:.4} nc {} fn {:.1} | pb z {:.4}",
                        r.t, r.z, r.x, r.pitch, r.ncontact, r.fn_total, refz[i].1
                    );
                }
            }
            let last = log.rows.last().unwrap();
            println!(
                "h {h} mu {mu}: rms {:.3} mm max {:.3} mm at {tmx:.2}s touchdown {:.2} ms off; pen {:.3} mm; final z {:.5} x {:.4} pitch {:.4} fn {:.2}; {:.1} us/step",
                1e3 * (se / n as f64).sqrt(),
                1e3 * mx,
                1e3 * (log.touchdown.unwrap_or(f64::NAN)
                    - 0.5323 * if h == 0.5 { 1.0 } else { f64::NAN }),
                1e3 * log.max_penetration,
                last.z,
                last.x,
                last.pitch,
                last.fn_total,
                el / 3000.0 * 1e6
            );
        }
    }
}
