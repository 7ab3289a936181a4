//! Load-time check that every joint moves some inertia: the articulated-body pivots
//! `Dᵢ = Sᵢᵀ Iᵃᵢ Sᵢ` (RBDA eq. 7.40) of every movable joint, and the 6×6 articulated inertia of a
//! floating base, must be positive, or forward dynamics (ABA) divides by zero.
//!
//! A massless or point-mass link is fine as long as what its joint carries has inertia along
//! the joint's motion. Pivots depend on the configuration; a joint is rejected only when its
//! pivot vanishes both at the neutral configuration and at a fixed generic one (so a
//! coincidental alignment at q = 0 is not an error). A fixed base's root is never checked.
//!
//! Plain f64, world frame, 6×6 matrices `[angular; linear]` about the world origin: this runs
//! once per load, so clarity wins over speed.

use nalgebra::{Matrix3, Matrix6, Rotation3, Unit, Vector3, Vector6};

use crate::model::{Inertia, JointType, Model, Placement};

/// A pivot `D` with `D ≤ PIVOT_TOLERANCE · Sᵀ Iᶜ S` (the rigid composite inertia along the same
/// motion, an upper bound of `D`), or a floating base whose normalised articulated inertia has
/// its smallest eigenvalue below it, counts as zero.
pub const PIVOT_TOLERANCE: f64 = 1e-10;

/// A pivot at most `ROBOT_PIVOT_TOLERANCE` times the largest rigid pivot `Sᵀ Iᶜ S` of the
/// robot also counts as zero: an absurdly small inertia (1e-300 kg·m² on a wheel spinning
/// about its centre of mass) passes the relative test but makes ABA overflow to NaN.
pub const ROBOT_PIVOT_TOLERANCE: f64 = 1e-14;

/// A joint whose pivot is zero: `(body index, joint name)`.
pub(crate) type ZeroPivot = (usize, String);

/// The first joint (in body order) whose pivot is zero at both test configurations.
pub(crate) fn first_zero_pivot(model: &Model<f64>) -> Option<ZeroPivot> {
    let at_neutral = zero_pivots(model, &|_, _| 0.0);
    if at_neutral.is_empty() {
        return None;
    }
    let at_generic = zero_pivots(model, &generic_coordinate);
    at_neutral
        .into_iter()
        .find(|b| at_generic.contains(b))
        .map(|b| (b, model.bodies[b].joint_name.clone()))
}

/// A deterministic, non-special coordinate for body `b` (inside its limits when bounded).
fn generic_coordinate(b: usize, limits: (f64, f64)) -> f64 {
    let t = (0.31 + 0.618_033_988_749_895 * b as f64).fract();
    match limits {
        (lo, hi) if lo.is_finite() && hi.is_finite() => lo + (hi - lo) * (0.1 + 0.8 * t),
        _ => 0.4 + 2.0 * t,
    }
}

/// Bodies whose pivot is zero at the configuration given by `coordinate(body, limits)`.
fn zero_pivots(model: &Model<f64>, coordinate: &dyn Fn(usize, (f64, f64)) -> f64) -> Vec<usize> {
    let n = model.bodies.len();
    let mut world = vec![Placement::<f64>::identity(); n];
    let mut motion = vec![Vector6::<f64>::zeros(); n];
    let mut articulated = vec![Matrix6::<f64>::zeros(); n];
    for (i, b) in model.bodies.iter().enumerate() {
        let x = coordinate(i, (b.limits.lower, b.limits.upper));
        let joint_from_body = match b.joint {
            JointType::Revolute { axis } | JointType::Continuous { axis } => Placement::new(
                Rotation3::from_axis_angle(&Unit::new_normalize(axis), x).into_inner(),
                Vector3::zeros(),
            ),
            JointType::Prismatic { axis } => Placement::new(Matrix3::identity(), axis * x),
            JointType::FreeFlyer | JointType::Fixed => Placement::identity(),
        };
        let local = b.parent_from_joint.compose(&joint_from_body);
        world[i] = match b.parent {
            Some(p) => world[p].compose(&local),
            None => local,
        };
        motion[i] = world_motion(&b.joint, &world[i]);
        articulated[i] = spatial_matrix(&b.inertia.transformed(&world[i]));
    }
    let mut composite = articulated.clone();
    let mut zero = Vec::new();
    let mut pivots = Vec::new();
    for i in (1..n).rev() {
        let s = motion[i];
        let u = articulated[i] * s;
        let d = s.dot(&u);
        let rigid = s.dot(&(composite[i] * s));
        let mut projected = articulated[i];
        if d > PIVOT_TOLERANCE * rigid && d > 0.0 {
            projected -= u * u.transpose() / d;
            pivots.push((i, d, rigid));
        } else {
            zero.push(i);
        }
        if let Some(p) = model.bodies[i].parent {
            articulated[p] += projected;
            let c = composite[i];
            composite[p] += c;
        }
    }
    let largest = pivots.iter().map(|p| p.2).fold(0.0, f64::max);
    zero.extend(
        pivots
            .iter()
            .filter(|p| p.1 <= ROBOT_PIVOT_TOLERANCE * largest)
            .map(|p| p.0),
    );
    if matches!(model.bodies[0].joint, JointType::FreeFlyer) && !positive_definite(&articulated[0])
    {
        zero.push(0);
    }
    zero.sort_unstable();
    zero
}

/// World-frame motion subspace `[ω; v_O]` of a 1-dof joint (zero for the root joints).
fn world_motion(joint: &JointType<f64>, world_from_body: &Placement<f64>) -> Vector6<f64> {
    let (r, p) = (&world_from_body.rotation, &world_from_body.translation);
    match joint {
        JointType::Revolute { axis } | JointType::Continuous { axis } => {
            let w = r * axis;
            let v = p.cross(&w);
            Vector6::new(w.x, w.y, w.z, v.x, v.y, v.z)
        }
        JointType::Prismatic { axis } => {
            let v = r * axis;
            Vector6::new(0.0, 0.0, 0.0, v.x, v.y, v.z)
        }
        JointType::FreeFlyer | JointType::Fixed => Vector6::zeros(),
    }
}

/// The 6×6 spatial inertia `[[Ī + m c×c×ᵀ, m c×], [m c×ᵀ, m 1]]` about the frame origin.
fn spatial_matrix(inertia: &Inertia<f64>) -> Matrix6<f64> {
    let m = inertia.mass;
    let c = inertia.com;
    let cx = Matrix3::new(0.0, -c.z, c.y, c.z, 0.0, -c.x, -c.y, c.x, 0.0);
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(inertia.inertia_com + cx * cx.transpose() * m));
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(cx * m));
    out.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(cx.transpose() * m));
    out.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(Matrix3::identity() * m));
    out
}

/// Whether the root's articulated inertia `[[A, B], [Bᵀ, L]]` (angular, linear blocks) is
/// positive definite and well conditioned: `L` (mass-like) and the Schur complement
/// `A − B L⁻¹ Bᵀ` (rotational inertia about the effective centre of mass, free of the choice of
/// origin) each have their smallest eigenvalue above [`PIVOT_TOLERANCE`] times their largest.
fn positive_definite(ia: &Matrix6<f64>) -> bool {
    let a = ia.fixed_view::<3, 3>(0, 0).into_owned();
    let b = ia.fixed_view::<3, 3>(0, 3).into_owned();
    let l = ia.fixed_view::<3, 3>(3, 3).into_owned();
    let well_conditioned = |m: &Matrix3<f64>| {
        let e = m.symmetric_eigenvalues();
        e.min() > PIVOT_TOLERANCE * e.max() && e.max() > 0.0
    };
    if !well_conditioned(&l) {
        return false;
    }
    let Some(l_inv) = l.try_inverse() else {
        return false;
    };
    let schur = a - b * l_inv * b.transpose();
    well_conditioned(&((schur + schur.transpose()) * 0.5))
}
