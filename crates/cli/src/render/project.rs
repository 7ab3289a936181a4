//! Side-view projection of collision primitives: the world x–z plane seen looking along +y
//! (x to the right, z up; the robot's right side, y < 0, faces the viewer).
//!
//! Every outline is a convex polygon, counter-clockwise in (x, z): a box is the hull of its 8
//! projected corners; a sphere the circle of its radius, sampled; a cylinder the hull of its two
//! end rims, sampled; a capsule the hull of its two end spheres' circles; a convex-hull shape
//! the hull of its projected vertices. A mesh that was not loaded has no geometry and no
//! outline (`None`).

use lunar_dynamics::Data;
use lunar_model::{Model, Placement, Shape};
use nalgebra::Vector3;

/// Points per sampled circle (sphere outline, cylinder rim): the polygon's largest gap to the
/// true circle is `r (1 − cos(π/n))`, 0.5 % of r at 32.
pub const CIRCLE_SAMPLES: usize = 32;

/// Hull vertices whose turn (cross product, m²) is at most this are collinear and dropped:
/// far below any real shape's (a 1 mm box turns by 10⁻⁶ m²), far above rounding (10⁻¹⁷).
const COLLINEAR: f64 = 1e-15;

/// Hull input is rounded to this grid (m) first: rounding noise (10⁻¹⁷ m) would otherwise
/// break the sweep's order along a vertical edge and drop its corners.
const SNAP: f64 = 1e-12;

/// A point of the side view: world (x, z) in metres.
pub type Point2 = [f64; 2];

/// One primitive's side-view outline.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// Convex polygon, counter-clockwise, world (x, z) (m).
    pub points: Vec<Point2>,
    /// World y of the primitive's origin (m): larger is farther from the viewer.
    pub depth: f64,
    /// Body index in the model.
    pub body: usize,
}

/// World (x, z) of a world point.
fn side(p: &Vector3<f64>) -> Point2 {
    [p.x, p.z]
}

/// The convex hull of `points`, counter-clockwise, no repeated or collinear vertices
/// (Andrew's monotone chain). Fewer than 3 distinct points come back as they are (deduplicated).
pub fn convex_hull(points: &[Point2]) -> Vec<Point2> {
    let snap = |v: f64| (v / SNAP).round() * SNAP;
    let mut p: Vec<Point2> = points
        .iter()
        .filter(|q| q[0].is_finite() && q[1].is_finite())
        .map(|q| [snap(q[0]), snap(q[1])])
        .collect();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let mut hull = half_hull(p.iter());
    hull.extend(half_hull(p.iter().rev()));
    hull
}

/// One chain of the monotone-chain hull over points in sweep order, its last point dropped
/// (it starts the other chain).
fn half_hull<'a>(points: impl Iterator<Item = &'a Point2>) -> Vec<Point2> {
    let cross = |o: Point2, a: Point2, b: Point2| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut chain: Vec<Point2> = Vec::new();
    for &q in points {
        while chain.len() >= 2
            && cross(chain[chain.len() - 2], chain[chain.len() - 1], q) <= COLLINEAR
        {
            chain.pop();
        }
        chain.push(q);
    }
    chain.pop();
    chain
}

/// `n` points of the circle of `radius` about `center` spanned by the unit vectors `u`, `v`.
fn rim(
    c: Vector3<f64>,
    u: Vector3<f64>,
    v: Vector3<f64>,
    radius: f64,
    n: usize,
) -> impl Iterator<Item = Vector3<f64>> {
    (0..n).map(move |k| {
        let a = std::f64::consts::TAU * k as f64 / n as f64;
        c + (u * a.cos() + v * a.sin()) * radius
    })
}

/// The side-view circle of a sphere of `radius` at world point `c`, sampled.
fn circle(c: &Vector3<f64>, radius: f64) -> impl Iterator<Item = Point2> {
    rim(*c, Vector3::x(), Vector3::z(), radius, CIRCLE_SAMPLES).map(|p| side(&p))
}

/// Outline of `shape` placed at `world_from_shape`; `None` for a mesh that was not loaded.
pub fn shape_outline(shape: &Shape<f64>, world_from_shape: &Placement<f64>) -> Option<Vec<Point2>> {
    let x = world_from_shape;
    let axis = x.rotation.column(2).into_owned();
    let ends = |length: f64| {
        let h = axis * (0.5 * length);
        (x.translation + h, x.translation - h)
    };
    let pts: Vec<Point2> = match shape {
        Shape::Sphere { radius } => circle(&x.translation, *radius).collect(),
        Shape::Cuboid { half_extents: h } => (0..8)
            .map(|k| {
                let s = |bit: usize| if k & bit == 0 { -1.0 } else { 1.0 };
                side(&x.act(&Vector3::new(s(1) * h.x, s(2) * h.y, s(4) * h.z)))
            })
            .collect(),
        Shape::Cylinder { radius, length } => {
            let (a, b) = ends(*length);
            let (u, v) = (
                x.rotation.column(0).into_owned(),
                x.rotation.column(1).into_owned(),
            );
            rim(a, u, v, *radius, CIRCLE_SAMPLES)
                .chain(rim(b, u, v, *radius, CIRCLE_SAMPLES))
                .map(|p| side(&p))
                .collect()
        }
        Shape::Capsule { radius, length } => {
            let (a, b) = ends(*length);
            circle(&a, *radius).chain(circle(&b, *radius)).collect()
        }
        Shape::ConvexHull { points, .. } => points.iter().map(|p| side(&x.act(p))).collect(),
        Shape::Mesh { .. } => return None,
    };
    Some(convex_hull(&pts))
}

/// Outlines of every collision primitive of `model` at the placements in `data` (after a
/// forward-kinematics pass), farthest (largest world y) first: the drawing order.
pub fn robot_outlines(model: &Model<f64>, data: &Data<f64>) -> Vec<Outline> {
    let mut out = Vec::new();
    for (i, body) in model.bodies.iter().enumerate() {
        for c in &body.collisions {
            let world_from_shape = data.world_from_body[i].compose(&c.body_from_shape);
            if let Some(points) = shape_outline(&c.shape, &world_from_shape) {
                out.push(Outline {
                    points,
                    depth: world_from_shape.translation.y,
                    body: i,
                });
            }
        }
    }
    out.sort_by(|a, b| b.depth.total_cmp(&a.depth));
    out
}

/// Side view of an axis-aligned terrain box of `center` and full `size` (m): its x–z rectangle.
pub fn terrain_box_outline(center: [f64; 3], size: [f64; 3]) -> Vec<Point2> {
    let (hx, hz) = (0.5 * size[0], 0.5 * size[2]);
    let (cx, cz) = (center[0], center[2]);
    vec![
        [cx - hx, cz - hz],
        [cx + hx, cz - hz],
        [cx + hx, cz + hz],
        [cx - hx, cz + hz],
    ]
}

/// Lowest z of any outline (m); `+∞` without outlines.
pub fn lowest_z(outlines: &[Outline]) -> f64 {
    outlines
        .iter()
        .flat_map(|o| o.points.iter().map(|p| p[1]))
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;

    fn rot_y(a: f64) -> Matrix3<f64> {
        let (c, s) = (a.cos(), a.sin());
        Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
    }

    fn close(a: Point2, b: Point2) -> bool {
        (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12
    }

    #[test]
    fn box_about_y_is_its_rotated_rectangle() {
        // 0.4 × 0.2 × 0.1 box at (1, 5, 2), turned 30° about y: the side view is the x–z
        // rectangle of half sizes (0.2, 0.05), turned by −30° in (x, z) (y is away from us).
        let a = 30f64.to_radians();
        let x = Placement::new(rot_y(a), Vector3::new(1.0, 5.0, 2.0));
        let shape = Shape::Cuboid {
            half_extents: Vector3::new(0.2, 0.1, 0.05),
        };
        let hull = shape_outline(&shape, &x).unwrap();
        assert_eq!(hull.len(), 4);
        let (c, s) = (a.cos(), a.sin());
        for (hx, hz) in [(0.2, 0.05), (0.2, -0.05), (-0.2, 0.05), (-0.2, -0.05)] {
            // R_y(a) (hx, 0, hz) = (c hx + s hz, 0, −s hx + c hz)
            let want = [1.0 + c * hx + s * hz, 2.0 - s * hx + c * hz];
            assert!(
                hull.iter().any(|&p| close(p, want)),
                "{want:?} not in {hull:?}"
            );
        }
    }

    #[test]
    fn box_turned_about_z_shows_its_footprint_diagonal() {
        // A cube of side 0.2 turned 45° about z: seen along y it is 0.2·√2 wide, 0.2 high.
        let (c, s) = (
            std::f64::consts::FRAC_1_SQRT_2,
            std::f64::consts::FRAC_1_SQRT_2,
        );
        let r = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
        let x = Placement::new(r, Vector3::zeros());
        let shape = Shape::Cuboid {
            half_extents: Vector3::new(0.1, 0.1, 0.1),
        };
        let hull = shape_outline(&shape, &x).unwrap();
        let w = 0.1 * 2f64.sqrt();
        assert_eq!(hull.len(), 4);
        for want in [[w, 0.1], [w, -0.1], [-w, 0.1], [-w, -0.1]] {
            assert!(
                hull.iter().any(|&p| close(p, want)),
                "{want:?} not in {hull:?}"
            );
        }
    }

    #[test]
    fn sphere_is_a_circle_about_its_projected_centre() {
        let x = Placement::new(rot_y(0.7), Vector3::new(-0.3, 2.0, 0.02));
        let hull = shape_outline(&Shape::Sphere { radius: 0.02 }, &x).unwrap();
        assert_eq!(hull.len(), CIRCLE_SAMPLES);
        for p in &hull {
            let d = ((p[0] + 0.3).powi(2) + (p[1] - 0.02).powi(2)).sqrt();
            assert!((d - 0.02).abs() < 1e-12, "{p:?} at {d}");
        }
        let low = hull.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
        assert!(low.abs() < 1e-12, "lowest point {low}");
    }

    #[test]
    fn cylinder_along_y_is_its_disc_and_along_x_its_rectangle() {
        // The A1's hip cylinders: axis along world y (rpy = (π/2, 0, 0)) → a circle.
        let rx =
            |a: f64| Matrix3::new(1.0, 0.0, 0.0, 0.0, a.cos(), -a.sin(), 0.0, a.sin(), a.cos());
        let shape = Shape::Cylinder {
            radius: 0.046,
            length: 0.04,
        };
        let x = Placement::new(rx(std::f64::consts::FRAC_PI_2), Vector3::new(0.5, 0.1, 0.3));
        let hull = shape_outline(&shape, &x).unwrap();
        let (xs, zs): (Vec<f64>, Vec<f64>) = hull.iter().map(|p| (p[0], p[1])).unzip();
        let span = |v: &[f64]| {
            v.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
                - v.iter().cloned().fold(f64::INFINITY, f64::min)
        };
        assert!((span(&xs) - 0.092).abs() < 1e-12 && (span(&zs) - 0.092).abs() < 1e-12);
        // Axis along world x (turned 90° about y) → a 0.04 × 0.092 rectangle.
        let x = Placement::new(rot_y(std::f64::consts::FRAC_PI_2), Vector3::zeros());
        let hull = shape_outline(&shape, &x).unwrap();
        assert_eq!(hull.len(), 4, "{hull:?}");
        let (xs, zs): (Vec<f64>, Vec<f64>) = hull.iter().map(|p| (p[0], p[1])).unzip();
        assert!((span(&xs) - 0.04).abs() < 1e-12 && (span(&zs) - 0.092).abs() < 1e-12);
    }

    #[test]
    fn capsule_spans_its_segment_plus_the_radius() {
        let shape = Shape::Capsule {
            radius: 0.05,
            length: 0.3,
        };
        let hull = shape_outline(&shape, &Placement::identity()).unwrap();
        let z: Vec<f64> = hull.iter().map(|p| p[1]).collect();
        let x: Vec<f64> = hull.iter().map(|p| p[0]).collect();
        let max = |v: &[f64]| v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        assert!((max(&z) - 0.2).abs() < 1e-12 && (max(&x) - 0.05).abs() < 1e-12);
    }

    #[test]
    fn unloaded_mesh_has_no_outline() {
        let shape = Shape::Mesh {
            path: "missing.stl".into(),
            scale: Vector3::new(1.0, 1.0, 1.0),
        };
        assert_eq!(shape_outline(&shape, &Placement::identity()), None);
    }

    #[test]
    fn hull_keeps_the_corners_of_an_edge_whose_x_has_rounding_noise() {
        // Regression: a cylinder seen side-on gave a hull without two of its corners, because
        // 10⁻¹⁸ m of noise in x put a vertical edge's points out of z order in the sweep.
        let e = 4e-18;
        let pts = [
            [-0.02 - e, 0.03],
            [-0.02 + e, -0.046],
            [-0.02 - e, -0.03],
            [-0.02 + e, 0.046],
            [0.02 + e, 0.03],
            [0.02 - e, -0.046],
            [0.02 + e, -0.03],
            [0.02 - e, 0.046],
        ];
        let hull = convex_hull(&pts);
        assert_eq!(hull.len(), 4, "{hull:?}");
        for c in [
            [-0.02, -0.046],
            [0.02, -0.046],
            [0.02, 0.046],
            [-0.02, 0.046],
        ] {
            assert!(hull.iter().any(|&p| close(p, c)), "{c:?} not in {hull:?}");
        }
    }

    #[test]
    fn hull_drops_interior_and_collinear_points_counter_clockwise() {
        let pts = [
            [0.0, 0.0],
            [1.0, 0.0],
            [0.5, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.5, 0.5],
            [0.0, 0.0],
        ];
        let hull = convex_hull(&pts);
        assert_eq!(hull, vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
    }
}
