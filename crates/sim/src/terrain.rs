//! Terrain: the ground half-space `z ≤ 0`, axis-aligned boxes (the platform) and an optional
//! heightfield.
//!
//! Split of work: parry3d-f64 (in `f64`, on primal values) only decides *which terrain feature*
//! a probe touches (box face / edge / vertex via `Cuboid::project_local_point_and_get_feature`,
//! heightfield cell via `HeightField::cell_at_point`). The signed distance, normal and contact
//! point are then computed here in the generic scalar `T`, so dual numbers carry exact
//! derivatives through contact. Every test starts with a cheap bounding-sphere check; parry is
//! called only for probes that are near a box or above the heightfield.
//!
//! A probe is a sphere `(centre c, radius r)`; a point (box corner, cylinder rim point) is a
//! sphere of radius 0.

use lunar_model::Scalar;
use nalgebra::Vector3;
use parry3d_f64::math::Vector as PVec;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::{Cuboid, FeatureId, HeightField};
use parry3d_f64::utils::Array2;

use crate::settings::{HeightfieldSpec, TerrainSettings};

/// Which terrain feature a contact is against.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Feature {
    /// The ground plane `z = 0`.
    Ground,
    /// Face `face` of box `index` (parry numbering: 0..3 = +x,+y,+z; 3..6 = −x,−y,−z).
    BoxFace {
        /// Box index in [`TerrainSettings::boxes`].
        index: usize,
        /// Face id.
        face: u32,
    },
    /// An edge or vertex of box `index` (sphere probes only).
    BoxEdge {
        /// Box index.
        index: usize,
    },
    /// Heightfield triangle of cell `(ix, iy)`, `upper` = the triangle above the diagonal.
    Heightfield {
        /// Cell index along x.
        ix: usize,
        /// Cell index along y.
        iy: usize,
        /// Which of the two triangles.
        upper: bool,
    },
}

/// A probe touching (or within the margin of) a terrain feature.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit<T: Scalar> {
    /// Penetration depth δ (m), `r − distance(c, surface)`; > 0 means overlap.
    pub depth: T,
    /// Unit surface normal pointing out of the terrain (world).
    pub normal: Vector3<T>,
    /// Contact point: midway between the terrain surface and the deepest probe point (world).
    pub point: Vector3<T>,
    /// The feature.
    pub feature: Feature,
}

#[derive(Clone, Debug)]
struct TBox {
    center: Vector3<f64>,
    half: Vector3<f64>,
    /// Bounding-sphere radius of the box (half diagonal).
    radius: f64,
    shape: Cuboid,
}

#[derive(Clone, Debug)]
struct THeightfield {
    spec: HeightfieldSpec,
    min: [f64; 3],
    max: [f64; 3],
    /// parry's heightfield is y-up and centred: local (x, z) = our (x − cx, y − cy).
    shape: HeightField,
    center: [f64; 2],
}

/// The terrain of a world (immutable after construction).
#[derive(Clone, Debug)]
pub struct Terrain {
    ground: bool,
    boxes: Vec<TBox>,
    heightfield: Option<THeightfield>,
}

impl Terrain {
    /// Builds the terrain from (validated) settings.
    pub fn new(s: &TerrainSettings) -> Self {
        let boxes = s
            .boxes
            .iter()
            .map(|b| {
                let half = Vector3::new(b.size[0], b.size[1], b.size[2]) * 0.5;
                TBox {
                    center: Vector3::new(b.center[0], b.center[1], b.center[2]),
                    half,
                    radius: half.norm(),
                    shape: Cuboid::new(PVec::new(half.x, half.y, half.z)),
                }
            })
            .collect();
        let heightfield = s.heightfield.as_ref().map(|h| {
            let (nx, ny) = (h.nx, h.ny);
            // Array2 is column-major: element (i, j) at i + j·nrows; rows = our y, cols = our x.
            let mut data = vec![0.0; nx * ny];
            for iy in 0..ny {
                for ix in 0..nx {
                    data[iy + ix * ny] = h.heights[iy * nx + ix];
                }
            }
            let size = [
                h.spacing[0] * (nx - 1) as f64,
                h.spacing[1] * (ny - 1) as f64,
            ];
            let zmin = h.heights.iter().cloned().fold(f64::INFINITY, f64::min);
            let zmax = h.heights.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            THeightfield {
                spec: h.clone(),
                min: [h.origin[0], h.origin[1], zmin],
                max: [h.origin[0] + size[0], h.origin[1] + size[1], zmax],
                shape: HeightField::new(
                    Array2::new(ny, nx, data),
                    PVec::new(size[0], 1.0, size[1]),
                ),
                center: [h.origin[0] + 0.5 * size[0], h.origin[1] + 0.5 * size[1]],
            }
        });
        Terrain {
            ground: s.ground,
            boxes,
            heightfield,
        }
    }

    /// Highest point of the terrain (m): 0 for the ground alone, else the highest box top or
    /// heightfield sample; `−∞` for an empty terrain.
    pub fn max_height(&self) -> f64 {
        let mut top = if self.ground { 0.0 } else { f64::NEG_INFINITY };
        for b in &self.boxes {
            top = top.max(b.center.z + b.half.z);
        }
        if let Some(h) = &self.heightfield {
            top = top.max(h.max[2]);
        }
        top
    }

    /// Upper bound on the number of features one probe can touch at once.
    pub fn max_hits_per_probe(&self) -> usize {
        usize::from(self.ground) + self.boxes.len() + usize::from(self.heightfield.is_some())
    }

    /// Cheap rejection: can anything within `radius + margin` of `center` (primal values) touch
    /// the terrain?
    #[inline]
    pub fn may_touch(&self, center: &Vector3<f64>, radius: f64, margin: f64) -> bool {
        let reach = radius + margin;
        if self.ground && center.z - reach < 0.0 {
            return true;
        }
        if self
            .boxes
            .iter()
            .any(|b| aabb_sphere(&b.center, &b.half, center, reach))
        {
            return true;
        }
        if let Some(h) = &self.heightfield {
            return in_box3(&h.min, &h.max, center, reach);
        }
        false
    }

    /// Calls `f` for every feature within `margin` (m) of the probe sphere `(c, r)`.
    #[inline]
    pub fn probe<T: Scalar>(&self, c: &Vector3<T>, r: T, margin: f64, mut f: impl FnMut(Hit<T>)) {
        let cv = Vector3::new(c.x.val(), c.y.val(), c.z.val());
        let rv = r.val();
        if self.ground && cv.z - rv < margin {
            // signed distance of the centre: c.z; normal +z.
            let n = Vector3::z();
            f(plane_hit(c, r, c.z, n, Feature::Ground));
        }
        for (index, b) in self.boxes.iter().enumerate() {
            if !aabb_sphere(&b.center, &b.half, &cv, rv + margin)
                || (cv - b.center).norm() > b.radius + rv + margin
            {
                continue;
            }
            let local = cv - b.center;
            let (proj, feat) = b
                .shape
                .project_local_point_and_get_feature(PVec::new(local.x, local.y, local.z));
            match feat {
                FeatureId::Face(face) => {
                    let k = (face % 3) as usize;
                    let sign = if face < 3 { 1.0 } else { -1.0 };
                    // signed distance to the face plane, + outside.
                    let d = (c[k] - T::of(b.center[k])) * T::of(sign) - T::of(b.half[k]);
                    if d.val() - rv >= margin {
                        continue;
                    }
                    let mut n = Vector3::zeros();
                    n[k] = T::of(sign);
                    f(plane_hit(c, r, d, n, Feature::BoxFace { index, face }));
                }
                _ if !proj.is_inside && rv > 0.0 => {
                    // Edge or vertex region: closest point on the box by clamping (generic).
                    let mut q = *c;
                    for k in 0..3 {
                        let lo = T::of(b.center[k] - b.half[k]);
                        let hi = T::of(b.center[k] + b.half[k]);
                        q[k] = if q[k] < lo {
                            lo
                        } else if q[k] > hi {
                            hi
                        } else {
                            q[k]
                        };
                    }
                    let diff = c - q;
                    let d = diff.norm();
                    if d.val() <= 0.0 || d.val() - rv >= margin {
                        continue;
                    }
                    let n = diff / d;
                    f(plane_hit(c, r, d, n, Feature::BoxEdge { index }));
                }
                _ => {}
            }
        }
        if let Some(h) = &self.heightfield
            && in_box3(&h.min, &h.max, &cv, rv + margin)
        {
            let local = PVec::new(cv.x - h.center[0], 0.0, cv.y - h.center[1]);
            if let Some((iy, ix)) = h.shape.cell_at_point(local)
                && let Some(hit) = heightfield_hit(&h.spec, ix, iy, c, r, margin)
            {
                f(hit);
            }
        }
    }

    /// Terrain height under `(x, y)` (m): the highest of ground, box tops and heightfield
    /// containing the point; `None` when there is nothing below.
    pub fn height_at(&self, x: f64, y: f64) -> Option<f64> {
        let mut best: Option<f64> = if self.ground { Some(0.0) } else { None };
        let mut up = |z: f64| best = Some(best.map_or(z, |b| b.max(z)));
        for b in &self.boxes {
            if (x - b.center.x).abs() <= b.half.x && (y - b.center.y).abs() <= b.half.y {
                up(b.center.z + b.half.z);
            }
        }
        if let Some(h) = &self.heightfield {
            let p = Vector3::new(x, y, h.max[2] + 1.0);
            let local = PVec::new(x - h.center[0], 0.0, y - h.center[1]);
            if in_box3(&h.min, &h.max, &Vector3::new(x, y, h.min[2]), 0.0)
                && let Some((iy, ix)) = h.shape.cell_at_point(local)
                && let Some(hit) = heightfield_hit(&h.spec, ix, iy, &p, 0.0, f64::INFINITY)
            {
                // depth = −distance along the normal; project vertically.
                let nz = hit.normal.z;
                if nz > 0.0 {
                    up(p.z + hit.depth / nz);
                }
            }
        }
        best
    }
}

#[inline]
fn plane_hit<T: Scalar>(c: &Vector3<T>, r: T, d: T, n: Vector3<T>, feature: Feature) -> Hit<T> {
    let depth = r - d;
    // surface point s = c − d·n; deepest probe point = s − δ·n; contact point midway.
    let point = c - n * (d + depth * T::of(0.5));
    Hit {
        depth,
        normal: n,
        point,
        feature,
    }
}

#[inline]
fn aabb_sphere(center: &Vector3<f64>, half: &Vector3<f64>, p: &Vector3<f64>, reach: f64) -> bool {
    (0..3).all(|k| (p[k] - center[k]).abs() <= half[k] + reach)
}

#[inline]
fn in_box3(min: &[f64; 3], max: &[f64; 3], p: &Vector3<f64>, reach: f64) -> bool {
    (0..2).all(|k| p[k] >= min[k] - reach && p[k] <= max[k] + reach) && p.z - reach <= max[2]
}

fn heightfield_hit<T: Scalar>(
    h: &HeightfieldSpec,
    ix: usize,
    iy: usize,
    c: &Vector3<T>,
    r: T,
    margin: f64,
) -> Option<Hit<T>> {
    let ix = ix.min(h.nx - 2);
    let iy = iy.min(h.ny - 2);
    let vtx = |i: usize, j: usize| {
        Vector3::new(
            T::of(h.origin[0] + i as f64 * h.spacing[0]),
            T::of(h.origin[1] + j as f64 * h.spacing[1]),
            T::of(h.heights[j * h.nx + i]),
        )
    };
    let (p00, p10, p01, p11) = (
        vtx(ix, iy),
        vtx(ix + 1, iy),
        vtx(ix, iy + 1),
        vtx(ix + 1, iy + 1),
    );
    let u = (c.x.val() - p00.x.val()) / h.spacing[0];
    let v = (c.y.val() - p00.y.val()) / h.spacing[1];
    let upper = v > u;
    let (a, b, cc) = if upper {
        (p00, p11, p01)
    } else {
        (p00, p10, p11)
    };
    let nrm = (b - a).cross(&(cc - a));
    let n = nrm / nrm.norm();
    let d = n.dot(&(c - a));
    if d.val() - r.val() >= margin {
        return None;
    }
    Some(plane_hit(
        c,
        r,
        d,
        n,
        Feature::Heightfield { ix, iy, upper },
    ))
}
