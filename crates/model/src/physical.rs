//! Physical-consistency checks of a body's inertia, run on the bodies the dynamics use (a link
//! and every link welded to it, merged), and the repair that projects a tensor onto the nearest
//! physical one.
//!
//! A rigid body's rotational inertia about its centre of mass is physical when its principal
//! moments `a ≤ b ≤ c` are non-negative (positive semi-definite) and satisfy the triangle
//! inequality `a + b ≥ c`. Real descriptions break both slightly (CAD exports, dummy links);
//! the mass matrix stays positive definite and ABA finite, so the default [`InertiaPolicy`]
//! loads them with a warning. What the dynamics cannot survive (a tensor clearly indefinite,
//! a joint moving no inertia) stays an error.

use nalgebra::{Matrix3, Vector3};

/// What the loader does with a body whose inertia is not physical but harmless to the
/// dynamics: principal moments breaking the triangle inequality, or a negative eigenvalue
/// within [`indefinite_tolerance`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum InertiaPolicy {
    /// Load the tensor as written, with a
    /// [`ModelWarning::NonPhysicalInertia`](crate::ModelWarning::NonPhysicalInertia).
    #[default]
    Warn,
    /// Refuse it with an error naming the link and the moments.
    Strict,
    /// Replace it by the nearest physical tensor ([`nearest_physical`]; same principal axes,
    /// mass and centre of mass), with a warning giving both sets of moments.
    Repair,
}

/// Relative tolerance of the inertia checks, as a fraction of the largest principal moment:
/// a smallest eigenvalue down to `−INERTIA_TOLERANCE · c` still counts as positive
/// semi-definite, and `a + b ≥ c − INERTIA_TOLERANCE · c` as the triangle inequality, without
/// a warning (URDF files print inertias with 6–7 significant digits; a thin rod sits exactly on
/// the boundary).
pub const INERTIA_TOLERANCE: f64 = 1e-6;

/// The most negative eigenvalue accepted (with a warning) for a body of mass `mass` (kg) and
/// radius `radius` (m, the largest distance from its centre of mass to one of its frames or
/// child joints), whose largest principal moment is `c`:
/// `INERTIA_TOLERANCE · max(c, mass · radius²)`. The absolute floor `mass · radius²` is the
/// inertia the body's own mass would have at its own size: a point mass whose `ixz` is
/// 1e-20 is within it, a tensor indefinite by a thousandth of its largest moment is not.
pub fn indefinite_tolerance(c: f64, mass: f64, radius: f64) -> f64 {
    INERTIA_TOLERANCE * c.abs().max(mass * radius * radius)
}

/// Principal moments (ascending) and the matching unit axes (columns) of a symmetric tensor.
pub fn principal(tensor: &Matrix3<f64>) -> ([f64; 3], Matrix3<f64>) {
    let eig = tensor.symmetric_eigen();
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let moments = idx.map(|i| eig.eigenvalues[i]);
    let axes = Matrix3::from_columns(&idx.map(|i| eig.eigenvectors.column(i).into_owned()));
    (moments, axes)
}

/// Whether ascending moments `[a, b, c]` are physical within [`INERTIA_TOLERANCE`].
pub fn is_physical([a, b, c]: [f64; 3]) -> bool {
    let tol = INERTIA_TOLERANCE * c.abs().max(a.abs());
    a >= -tol && a + b >= c - tol
}

/// The physical moments nearest (Euclidean distance) to ascending moments `[a, b, c]`: the
/// projection onto the convex cone `{a ≥ 0, a + b ≥ c}` (for sorted moments the other two
/// triangle inequalities follow). With the principal axes kept this is also the nearest
/// physical tensor in the Frobenius norm. (MuJoCo's `balanceinertia` instead sets all three
/// moments to their mean, which is physical but not nearest.)
pub fn nearest_physical(m: [f64; 3]) -> [f64; 3] {
    let [a, b, c] = m;
    // feasible up to rounding of the candidates' own arithmetic
    let slack = 8.0 * f64::EPSILON * (a.abs() + b.abs() + c.abs());
    let feasible = |x: &[f64; 3]| {
        x.iter().all(|&v| v >= 0.0)
            && x[0] + x[1] >= x[2] - slack
            && x[1] + x[2] >= x[0] - slack
            && x[0] + x[2] >= x[1] - slack
    };
    let dist = |x: &[f64; 3]| (0..3).map(|k| (x[k] - m[k]).powi(2)).sum::<f64>();
    // The projection is the nearest of the feasible candidates, one per set of active
    // constraints: none, the triangle face, the a = 0 face, and their edge a = 0, b = c.
    let t = (c - a - b) / 3.0;
    let candidates = [
        m,
        [a + t, b + t, c - t],
        [0.0, b, c],
        [0.0, 0.5 * (b + c), 0.5 * (b + c)],
        [0.0; 3],
    ];
    candidates
        .into_iter()
        .filter(feasible)
        .min_by(|x, y| dist(x).total_cmp(&dist(y)))
        .unwrap_or([0.0; 3])
}

/// The tensor with principal `axes` (columns) and `moments`.
pub fn from_principal(moments: [f64; 3], axes: &Matrix3<f64>) -> Matrix3<f64> {
    axes * Matrix3::from_diagonal(&Vector3::from(moments)) * axes.transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(x: [f64; 3], y: [f64; 3]) -> bool {
        (0..3).all(|k| (x[k] - y[k]).abs() < 1e-15)
    }

    #[test]
    fn physical_moments_are_kept() {
        for m in [[0.1, 0.2, 0.3], [0.0, 0.08, 0.08], [0.01, 0.01, 0.01]] {
            assert_eq!(nearest_physical(m), m);
        }
    }

    #[test]
    fn triangle_violation_moves_onto_the_face() {
        // the dummy root of many legged descriptions: [0, 0, 3e-6]
        let p = nearest_physical([0.0, 0.0, 3e-6]);
        assert!(close(p, [1e-6, 1e-6, 2e-6]), "{p:?}");
        let p = nearest_physical([0.1, 0.1, 0.3]);
        assert!(close(
            p,
            [0.1 + 0.1 / 3.0, 0.1 + 0.1 / 3.0, 0.3 - 0.1 / 3.0]
        ));
        assert!(is_physical(p));
    }

    #[test]
    fn negative_moment_is_clipped_when_that_is_nearest() {
        let p = nearest_physical([-1e-9, 0.1, 0.1]);
        assert!(close(p, [0.0, 0.1, 0.1]), "{p:?}");
    }

    #[test]
    fn projection_is_no_farther_than_balancing() {
        // balanceinertia's mean is physical; the projection must be at least as near
        for m in [[0.0, 0.0, 3e-6], [-0.01, 0.02, 0.2], [0.001, 0.002, 0.5]] {
            let p = nearest_physical(m);
            let mean = (m[0] + m[1] + m[2]) / 3.0;
            let d = |x: [f64; 3]| (0..3).map(|k| (x[k] - m[k]).powi(2)).sum::<f64>();
            assert!(is_physical(p), "{m:?} -> {p:?}");
            assert!(d(p) <= d([mean; 3]) + 1e-30, "{m:?}");
        }
    }

    #[test]
    fn principal_axes_rebuild_the_tensor() {
        let t = Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.1);
        let (m, axes) = principal(&t);
        assert!(m[0] <= m[1] && m[1] <= m[2]);
        assert!((from_principal(m, &axes) - t).abs().max() < 1e-15);
    }
}
