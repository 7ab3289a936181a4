//! Terrain features: a probe against each box face / edge and a heightfield gets the right
//! depth and normal (closed-form geometry, 1e-12 m), `height_at` sees ground, platform and
//! heightfield, and the A1 stands on the paper's 1 m platform (settles 1 m above its
//! ground height, feet on the top face, no other contact).

mod common;

use lunar_sim::{
    BoxSpec, DropOptions, Feature, HeightfieldSpec, SimSettings, Terrain, TerrainSettings,
    drop_world,
};
use nalgebra::Vector3;

const TOL: f64 = 1e-12;

fn hits(t: &Terrain, c: [f64; 3], r: f64) -> Vec<lunar_sim::Hit<f64>> {
    let mut out = Vec::new();
    t.probe(&Vector3::from(c), r, 0.0, |h| out.push(h));
    out.retain(|h| h.depth > 0.0);
    out
}

#[test]
fn box_faces_edges_and_ground() {
    let t = Terrain::new(&TerrainSettings {
        ground: true,
        boxes: vec![BoxSpec::platform(2.0, 0.0, 1.0, 1.0, 1.0)],
        heightfield: None,
    });
    // on the top face, 5 mm deep
    let h = hits(&t, [2.1, 0.2, 1.015], 0.02);
    assert_eq!(h.len(), 1);
    assert!((h[0].depth - 0.005).abs() < TOL);
    assert!((h[0].normal - Vector3::z()).norm() < TOL);
    assert!(matches!(h[0].feature, Feature::BoxFace { index: 0, .. }));
    // against the −x side face (the platform's front), 3 mm deep
    let h = hits(&t, [1.483, 0.0, 0.5], 0.02);
    assert_eq!(h.len(), 1);
    assert!((h[0].depth - 0.003).abs() < TOL, "side {:?}", h[0]);
    assert!((h[0].normal + Vector3::x()).norm() < TOL);
    // at the front top edge: normal along the diagonal, depth r − distance to the edge
    let (d, r) = (0.01, 0.02);
    let c = [1.5 - d / 2f64.sqrt(), 0.0, 1.0 + d / 2f64.sqrt()];
    let h = hits(&t, c, r);
    assert_eq!(h.len(), 1);
    assert!(
        (h[0].depth - (r - d)).abs() < 1e-9,
        "edge depth {}",
        h[0].depth
    );
    let n = Vector3::new(-1.0, 0.0, 1.0).normalize();
    assert!((h[0].normal - n).norm() < 1e-9);
    // on the ground next to the platform: ground only
    let h = hits(&t, [0.5, 0.0, 0.01], 0.02);
    assert_eq!(h.len(), 1);
    assert_eq!(h[0].feature, Feature::Ground);
    assert!((h[0].depth - 0.01).abs() < TOL);
    // in the air: nothing
    assert!(hits(&t, [2.0, 0.0, 1.5], 0.02).is_empty());
    assert_eq!(t.height_at(2.0, 0.0), Some(1.0));
    assert_eq!(t.height_at(0.0, 0.0), Some(0.0));
}

#[test]
fn heightfield_slope() {
    // a ramp z = 0.1·x over [0, 2] × [−1, 1]
    let (nx, ny) = (5, 3);
    let heights: Vec<f64> = (0..ny)
        .flat_map(|_| (0..nx).map(|ix| 0.1 * 0.5 * ix as f64))
        .collect();
    let t = Terrain::new(&TerrainSettings {
        ground: false,
        boxes: vec![],
        heightfield: Some(HeightfieldSpec {
            origin: [0.0, -1.0],
            spacing: [0.5, 1.0],
            nx,
            ny,
            heights,
        }),
    });
    let ht = t.height_at(1.2, 0.3).expect("over the heightfield");
    assert!((ht - 0.12).abs() < 1e-9, "height {ht}");
    // a sphere of radius r whose centre is at distance d from the ramp plane
    let n = Vector3::new(-0.1, 0.0, 1.0).normalize();
    let (r, d) = (0.02, 0.015);
    let foot = Vector3::new(1.2, 0.3, 0.12);
    let c = foot + n * d;
    let h = hits(&t, [c.x, c.y, c.z], r);
    assert_eq!(h.len(), 1);
    assert!((h[0].depth - (r - d)).abs() < 1e-9, "depth {}", h[0].depth);
    assert!((h[0].normal - n).norm() < 1e-9, "normal {:?}", h[0].normal);
    assert!(matches!(h[0].feature, Feature::Heightfield { .. }));
    assert_eq!(t.height_at(3.0, 0.0), None, "outside the grid, no ground");
}

#[test]
fn a1_stands_on_the_platform() {
    let model = common::a1();
    let settings = SimSettings {
        terrain: TerrainSettings {
            ground: true,
            boxes: vec![BoxSpec::platform(0.0, 0.0, 1.0, 1.0, 1.0)],
            heightfield: None,
        },
        ..SimSettings::default()
    };
    let opts = DropOptions {
        height: 1.2686,
        ..DropOptions::default()
    };
    let (mut w, targets) = drop_world(&model, &settings, &opts).unwrap();
    for _ in 0..3000 {
        w.step(&targets).unwrap();
    }
    let info = w.last_step();
    assert_eq!(info.feet_in_contact, 4);
    assert_eq!(info.nontactile_contacts, 0);
    assert!(
        w.contacts()
            .iter()
            .all(|c| matches!(c.feature, Feature::BoxFace { index: 0, .. })),
        "every contact on the platform's top face"
    );
    let z = w.q()[2];
    // the ground stand settles at 0.2672 m (book, "Contact and simulation": `sim stand`); 1 m
    // higher on the platform
    assert!((z - 1.2672).abs() < 1e-3, "trunk at {z}");
    let weight = model.total_mass() * lunar_model::LUNAR_GRAVITY;
    assert!((info.normal_force_total - weight).abs() / weight < 1e-3);
}
