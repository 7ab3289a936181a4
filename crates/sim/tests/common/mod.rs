#![allow(dead_code)]
//! Shared helpers for the lunar-sim integration tests.

use lunar_model::{BaseKind, Model};

pub const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

pub fn a1() -> Model<f64> {
    Model::from_urdf_file(format!("{ROOT}/assets/a1/a1.urdf"), BaseKind::Floating)
        .expect("A1 URDF")
        .model
}

/// A floating box link (`mass` kg, full size `sx × sy × sz` m) with one Cuboid collision.
pub fn box_model(mass: f64, sx: f64, sy: f64, sz: f64) -> Model<f64> {
    let (ixx, iyy, izz) = (
        mass * (sy * sy + sz * sz) / 12.0,
        mass * (sx * sx + sz * sz) / 12.0,
        mass * (sx * sx + sy * sy) / 12.0,
    );
    let urdf = format!(
        r#"<robot name="box"><link name="box">
             <inertial><origin xyz="0 0 0"/><mass value="{mass}"/>
               <inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{iyy}" iyz="0" izz="{izz}"/></inertial>
             <collision><origin xyz="0 0 0"/><geometry><box size="{sx} {sy} {sz}"/></geometry></collision>
           </link></robot>"#
    );
    Model::from_urdf_str(&urdf, BaseKind::Floating)
        .expect("box URDF")
        .model
}

/// `(t, z)` and full rows of a drop CSV fixture.
pub fn read_fixture(name: &str) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(format!("{ROOT}/tests/fixtures/{name}")).expect("fixture");
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().expect("number")).collect())
        .collect()
}
