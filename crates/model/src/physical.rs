//! Physical-consistency checks of a body's inertia, run on the bodies the dynamics use (a link
//! and every link welded to it, merged), and MuJoCo's `balanceinertia` repair.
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
    /// Balance it as MuJoCo's `balanceinertia` does ([`balanced`]: every principal moment set
    /// to their mean; mass and centre of mass kept), with a warning giving both sets of moments.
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

/// MuJoCo's `balanceinertia` rule
/// (<https://mujoco.readthedocs.io/en/stable/XMLreference.html#compiler-balanceinertia>): a
/// body whose principal moments `[a, b, c]` break the triangle inequality gets all three set
/// to their mean `(a + b + c)/3`. The result is physical whenever the trace is non-negative;
/// it is not the nearest physical tensor, but it is what MuJoCo loads.
pub fn balanced([a, b, c]: [f64; 3]) -> [f64; 3] {
    [(a + b + c) / 3.0; 3]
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

    /// A1's thigh with its largest moment 4 % beyond the sum of the others (the fixture
    /// tests/fixtures/urdf/a1_triangle.urdf): balanced to the mean, physical, same trace.
    #[test]
    fn balancing_sets_the_mean_as_mujoco_does() {
        let m = [0.001367788, 0.005139339, 1.04 * (0.001367788 + 0.005139339)];
        assert!(!is_physical(m));
        let p = balanced(m);
        let mean = (m[0] + m[1] + m[2]) / 3.0;
        assert!(close(p, [mean; 3]), "{p:?}");
        assert!(is_physical(p));
        // the dummy root of many legged descriptions: [0, 0, 3e-6] → 1e-6 each
        assert!(close(balanced([0.0, 0.0, 3e-6]), [1e-6; 3]));
    }

    #[test]
    fn principal_axes_rebuild_the_tensor() {
        let t = Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.1);
        let (m, axes) = principal(&t);
        assert!(m[0] <= m[1] && m[1] <= m[2]);
        assert!((from_principal(m, &axes) - t).abs().max() < 1e-15);
    }
}
