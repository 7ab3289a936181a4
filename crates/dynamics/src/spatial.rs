//! Spatial algebra (RBDA ch. 2): motion and force vectors, their SE(3) actions and cross
//! products, rigid-body spatial inertia and 6×6 articulated inertia in 3×3 blocks.
//!
//! Ordering is Featherstone's `[angular; linear]` everywhere in this module. A motion
//! `(ω, v)` expressed in frame `a` has `v` = velocity of the body point at a's origin.
//! A force `(n, f)` has `n` = moment about a's origin. (The *coordinate vectors* `q, v, τ`
//! of the free flyer use Pinocchio's `[linear; angular]` order; algorithms convert.)

use core::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

use lunar_model::{Inertia, Placement, Scalar};
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Skew-symmetric cross-product matrix `[x]×` with `[x]× y = x × y`.
#[inline(always)]
pub fn skew<T: Scalar>(x: &Vector3<T>) -> Matrix3<T> {
    let z = T::zero();
    Matrix3::new(z, -x.z, x.y, x.z, z, -x.x, -x.y, x.x, z)
}

// Small fixed-size products written out. nalgebra's generic matrix product runs a gemv-style
// loop that the compiler does not flatten for dual numbers (it copies every dual through
// memmove); these explicit forms are as fast for f64 and several times faster for duals.

/// `m·v`.
#[inline(always)]
pub fn mat_vec<T: Scalar>(m: &Matrix3<T>, v: &Vector3<T>) -> Vector3<T> {
    Vector3::new(
        m[(0, 0)] * v.x + m[(0, 1)] * v.y + m[(0, 2)] * v.z,
        m[(1, 0)] * v.x + m[(1, 1)] * v.y + m[(1, 2)] * v.z,
        m[(2, 0)] * v.x + m[(2, 1)] * v.y + m[(2, 2)] * v.z,
    )
}

/// `mᵀ·v`.
#[inline(always)]
pub fn mat_tr_vec<T: Scalar>(m: &Matrix3<T>, v: &Vector3<T>) -> Vector3<T> {
    Vector3::new(
        m[(0, 0)] * v.x + m[(1, 0)] * v.y + m[(2, 0)] * v.z,
        m[(0, 1)] * v.x + m[(1, 1)] * v.y + m[(2, 1)] * v.z,
        m[(0, 2)] * v.x + m[(1, 2)] * v.y + m[(2, 2)] * v.z,
    )
}

/// `a·b`.
#[inline(always)]
pub fn mat_mat<T: Scalar>(a: &Matrix3<T>, b: &Matrix3<T>) -> Matrix3<T> {
    Matrix3::from_fn(|i, j| a[(i, 0)] * b[(0, j)] + a[(i, 1)] * b[(1, j)] + a[(i, 2)] * b[(2, j)])
}

/// `a·bᵀ`.
#[inline(always)]
pub fn mat_mat_tr<T: Scalar>(a: &Matrix3<T>, b: &Matrix3<T>) -> Matrix3<T> {
    Matrix3::from_fn(|i, j| a[(i, 0)] * b[(j, 0)] + a[(i, 1)] * b[(j, 1)] + a[(i, 2)] * b[(j, 2)])
}

/// `u·vᵀ`.
#[inline(always)]
pub fn outer<T: Scalar>(u: &Vector3<T>, v: &Vector3<T>) -> Matrix3<T> {
    Matrix3::from_fn(|i, j| u[i] * v[j])
}

/// `a × b`.
#[inline(always)]
pub fn cross<T: Scalar>(a: &Vector3<T>, b: &Vector3<T>) -> Vector3<T> {
    Vector3::new(
        a.y * b.z - a.z * b.y,
        a.z * b.x - a.x * b.z,
        a.x * b.y - a.y * b.x,
    )
}

/// A spatial motion vector (twist or acceleration) `[angular; linear]` (RBDA §2.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion<T: Scalar> {
    /// Angular part ω (rad/s or rad/s²).
    pub angular: Vector3<T>,
    /// Linear part: velocity of the point at the frame origin (m/s or m/s²).
    pub linear: Vector3<T>,
}

/// A spatial force vector (wrench) `[angular; linear]` (RBDA §2.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Force<T: Scalar> {
    /// Moment about the frame origin (N·m).
    pub angular: Vector3<T>,
    /// Force (N).
    pub linear: Vector3<T>,
}

macro_rules! spatial_vector_ops {
    ($ty:ident) => {
        impl<T: Scalar> $ty<T> {
            /// From angular and linear parts.
            #[inline(always)]
            pub fn new(angular: Vector3<T>, linear: Vector3<T>) -> Self {
                Self { angular, linear }
            }
            /// The zero vector.
            #[inline(always)]
            pub fn zero() -> Self {
                Self {
                    angular: Vector3::zeros(),
                    linear: Vector3::zeros(),
                }
            }
            /// As a 6-vector `[angular; linear]`.
            #[inline]
            pub fn to_vector6(&self) -> Vector6<T> {
                let (a, l) = (&self.angular, &self.linear);
                Vector6::new(a.x, a.y, a.z, l.x, l.y, l.z)
            }
            /// From a 6-vector `[angular; linear]`.
            #[inline]
            pub fn from_vector6(x: &Vector6<T>) -> Self {
                Self {
                    angular: Vector3::new(x[0], x[1], x[2]),
                    linear: Vector3::new(x[3], x[4], x[5]),
                }
            }
        }
        impl<T: Scalar> Add for $ty<T> {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                Self {
                    angular: self.angular + o.angular,
                    linear: self.linear + o.linear,
                }
            }
        }
        impl<T: Scalar> Sub for $ty<T> {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                Self {
                    angular: self.angular - o.angular,
                    linear: self.linear - o.linear,
                }
            }
        }
        impl<T: Scalar> Neg for $ty<T> {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                Self {
                    angular: -self.angular,
                    linear: -self.linear,
                }
            }
        }
        impl<T: Scalar> Mul<T> for $ty<T> {
            type Output = Self;
            #[inline(always)]
            fn mul(self, s: T) -> Self {
                Self {
                    angular: self.angular * s,
                    linear: self.linear * s,
                }
            }
        }
        impl<T: Scalar> AddAssign for $ty<T> {
            #[inline(always)]
            fn add_assign(&mut self, o: Self) {
                self.angular += o.angular;
                self.linear += o.linear;
            }
        }
        impl<T: Scalar> SubAssign for $ty<T> {
            #[inline(always)]
            fn sub_assign(&mut self, o: Self) {
                self.angular -= o.angular;
                self.linear -= o.linear;
            }
        }
    };
}
spatial_vector_ops!(Motion);
spatial_vector_ops!(Force);

impl<T: Scalar> Motion<T> {
    /// Motion cross product `self ×ᵐ m` (RBDA eq. 2.31).
    #[inline(always)]
    pub fn cross(&self, m: &Motion<T>) -> Motion<T> {
        Motion {
            angular: cross(&self.angular, &m.angular),
            linear: cross(&self.angular, &m.linear) + cross(&self.linear, &m.angular),
        }
    }
    /// Force cross product `self ×* f` (RBDA eq. 2.32).
    #[inline(always)]
    pub fn cross_force(&self, f: &Force<T>) -> Force<T> {
        Force {
            angular: cross(&self.angular, &f.angular) + cross(&self.linear, &f.linear),
            linear: cross(&self.angular, &f.linear),
        }
    }
    /// Power pairing `self · f` (RBDA eq. 2.10).
    #[inline(always)]
    pub fn dot(&self, f: &Force<T>) -> T {
        self.angular.dot(&f.angular) + self.linear.dot(&f.linear)
    }
}

/// SE(3) actions on spatial vectors for a placement `a_from_b` (RBDA §2.8, eqs. 2.24–2.25).
/// (`compose`, `inverse`, `identity` are inherent methods of `Placement`.)
pub trait PlacementExt<T: Scalar> {
    /// Point `p_b` → `p_a`.
    fn act_point(&self, p: &Vector3<T>) -> Vector3<T>;
    /// Motion in b → motion in a: `ω_a = Rω`, `v_a = Rv + p × Rω` (`ᵃX_b m`).
    fn act_motion(&self, m: &Motion<T>) -> Motion<T>;
    /// Motion in a → motion in b (`ᵇX_a m`).
    fn inv_act_motion(&self, m: &Motion<T>) -> Motion<T>;
    /// Force in b → force in a: `f_a = Rf`, `n_a = Rn + p × f_a` (`ᵃX*_b f`).
    fn act_force(&self, f: &Force<T>) -> Force<T>;
    /// Force in a → force in b (`ᵇX*_a f`).
    fn inv_act_force(&self, f: &Force<T>) -> Force<T>;
}

impl<T: Scalar> PlacementExt<T> for Placement<T> {
    #[inline(always)]
    fn act_point(&self, p: &Vector3<T>) -> Vector3<T> {
        mat_vec(&self.rotation, p) + self.translation
    }
    #[inline(always)]
    fn act_motion(&self, m: &Motion<T>) -> Motion<T> {
        let angular = mat_vec(&self.rotation, &m.angular);
        let linear = mat_vec(&self.rotation, &m.linear) + cross(&self.translation, &angular);
        Motion { angular, linear }
    }
    #[inline(always)]
    fn inv_act_motion(&self, m: &Motion<T>) -> Motion<T> {
        let r = &self.rotation;
        Motion {
            angular: mat_tr_vec(r, &m.angular),
            linear: mat_tr_vec(r, &(m.linear - cross(&self.translation, &m.angular))),
        }
    }
    #[inline(always)]
    fn act_force(&self, f: &Force<T>) -> Force<T> {
        let linear = mat_vec(&self.rotation, &f.linear);
        let angular = mat_vec(&self.rotation, &f.angular) + cross(&self.translation, &linear);
        Force { angular, linear }
    }
    #[inline(always)]
    fn inv_act_force(&self, f: &Force<T>) -> Force<T> {
        let r = &self.rotation;
        Force {
            angular: mat_tr_vec(r, &(f.angular - cross(&self.translation, &f.linear))),
            linear: mat_tr_vec(r, &f.linear),
        }
    }
}

/// Rigid-body spatial inertia about the frame origin (RBDA eq. 2.63):
/// `I = [Ī + m[c]×[c]×ᵀ, m[c]×; m[c]×ᵀ, m1]` stored as `(m, h = mc, I_o)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialInertia<T: Scalar> {
    /// Mass m (kg).
    pub mass: T,
    /// First moment h = m·c (kg·m), c the COM in this frame.
    pub h: Vector3<T>,
    /// Rotational inertia about the frame origin (kg·m², 3×3 symmetric).
    pub rotational: Matrix3<T>,
}

impl<T: Scalar> SpatialInertia<T> {
    /// The zero inertia.
    #[inline]
    pub fn zero() -> Self {
        Self {
            mass: T::zero(),
            h: Vector3::zeros(),
            rotational: Matrix3::zeros(),
        }
    }
    /// From mass, COM and inertia about the COM (parallel-axis theorem, RBDA eq. 2.63).
    pub fn from_inertia(i: &Inertia<T>) -> Self {
        let c = i.com;
        let m = i.mass;
        // I_o = Ī + m(cᵀc·1 − ccᵀ)
        let rotational = i.inertia_com + (Matrix3::identity() * c.dot(&c) - c * c.transpose()) * m;
        Self {
            mass: m,
            h: c * m,
            rotational,
        }
    }
    /// Centre of mass in this frame (h / m).
    #[inline]
    pub fn com(&self) -> Vector3<T> {
        self.h / self.mass
    }
    /// `I·v` → momentum: `f = m v − h × ω`, `n = I_o ω + h × v`.
    #[inline(always)]
    pub fn mul_motion(&self, m: &Motion<T>) -> Force<T> {
        Force {
            angular: mat_vec(&self.rotational, &m.angular) + cross(&self.h, &m.linear),
            linear: m.linear * self.mass - cross(&self.h, &m.angular),
        }
    }
    /// Express in frame a given `a_from_b` (`ᵃX*_b I ᵇX_a`, RBDA eq. 2.66), 10-parameter form:
    /// `h' = Rh + mp`, `I' = R I Rᵀ + (p·(Rh) + p·h')1 − (Rh)pᵀ − p h'ᵀ`.
    #[inline]
    pub fn transformed(&self, a_from_b: &Placement<T>) -> Self {
        let r = &a_from_b.rotation;
        let p = &a_from_b.translation;
        let rh = mat_vec(r, &self.h);
        let h = rh + p * self.mass;
        let rot = mat_mat_tr(&mat_mat(r, &self.rotational), r);
        let d = p.dot(&rh) + p.dot(&h);
        let mut out = rot - outer(&rh, p) - outer(p, &h);
        out[(0, 0)] += d;
        out[(1, 1)] += d;
        out[(2, 2)] += d;
        Self {
            mass: self.mass,
            h,
            rotational: out,
        }
    }
    /// Express in frame b given `a_from_b` (inverse of [`Self::transformed`]).
    #[inline]
    pub fn inv_transformed(&self, a_from_b: &Placement<T>) -> Self {
        self.transformed(&a_from_b.inverse())
    }
    /// Dense 6×6 `[angular; linear]` matrix.
    pub fn to_matrix6(&self) -> Matrix6<T> {
        ArticulatedInertia::from(*self).to_matrix6()
    }
}

impl<T: Scalar> Add for SpatialInertia<T> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self {
            mass: self.mass + o.mass,
            h: self.h + o.h,
            rotational: self.rotational + o.rotational,
        }
    }
}
impl<T: Scalar> AddAssign for SpatialInertia<T> {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        self.mass += o.mass;
        self.h += o.h;
        self.rotational += o.rotational;
    }
}

/// Symmetric 6×6 articulated-body inertia in 3×3 blocks (RBDA §7.1):
/// `I^A = [A, B; Bᵀ, C]` acting on `[ω; v]`, i.e. `n = Aω + Bv`, `f = Bᵀω + Cv`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArticulatedInertia<T: Scalar> {
    /// Angular–angular block A (3×3 symmetric).
    pub ang: Matrix3<T>,
    /// Angular–linear block B (3×3).
    pub cross: Matrix3<T>,
    /// Linear–linear block C (3×3 symmetric).
    pub lin: Matrix3<T>,
}

impl<T: Scalar> From<SpatialInertia<T>> for ArticulatedInertia<T> {
    #[inline(always)]
    fn from(i: SpatialInertia<T>) -> Self {
        Self {
            ang: i.rotational,
            cross: skew(&i.h),
            lin: Matrix3::identity() * i.mass,
        }
    }
}

impl<T: Scalar> ArticulatedInertia<T> {
    /// The zero matrix.
    #[inline]
    pub fn zero() -> Self {
        Self {
            ang: Matrix3::zeros(),
            cross: Matrix3::zeros(),
            lin: Matrix3::zeros(),
        }
    }
    /// `I^A · m`.
    #[inline(always)]
    pub fn mul_motion(&self, m: &Motion<T>) -> Force<T> {
        Force {
            angular: mat_vec(&self.ang, &m.angular) + mat_vec(&self.cross, &m.linear),
            linear: mat_tr_vec(&self.cross, &m.angular) + mat_vec(&self.lin, &m.linear),
        }
    }
    /// Rank-1 downdate `I^A − U Uᵀ / D` with `d_inv = 1/D` (RBDA eq. 7.40).
    #[inline(always)]
    pub fn sub_rank1(&mut self, u: &Force<T>, d_inv: T) {
        let un = u.angular * d_inv;
        let uf = u.linear * d_inv;
        self.ang -= outer(&un, &u.angular);
        self.cross -= outer(&un, &u.linear);
        self.lin -= outer(&uf, &u.linear);
    }
    /// Congruence to frame a given `a_from_b`: `ᵃX*_b I^A ᵇX_a` (RBDA eq. 2.66), in blocks:
    /// rotate `A' = RARᵀ, B' = RBRᵀ, C' = RCRᵀ`, then with `P = [p]×`:
    /// `A = A' − B'P − (B'P)ᵀ − PC'P`, `B = B' + PC'`, `C = C'`.
    #[inline]
    pub fn transformed(&self, a_from_b: &Placement<T>) -> Self {
        let r = &a_from_b.rotation;
        let a = mat_mat_tr(&mat_mat(r, &self.ang), r);
        let b = mat_mat_tr(&mat_mat(r, &self.cross), r);
        let c = mat_mat_tr(&mat_mat(r, &self.lin), r);
        let p = skew(&a_from_b.translation);
        let bp = mat_mat(&b, &p);
        let pc = mat_mat(&p, &c);
        Self {
            ang: a - bp - bp.transpose() - mat_mat(&pc, &p),
            cross: b + pc,
            lin: c,
        }
    }
    /// Dense 6×6 `[angular; linear]` matrix.
    pub fn to_matrix6(&self) -> Matrix6<T> {
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.ang);
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&self.cross);
        m.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&self.cross.transpose());
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.lin);
        m
    }
}

impl<T: Scalar> AddAssign for ArticulatedInertia<T> {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        self.ang += o.ang;
        self.cross += o.cross;
        self.lin += o.lin;
    }
}

impl<T: Scalar> AddAssign<SpatialInertia<T>> for ArticulatedInertia<T> {
    #[inline(always)]
    fn add_assign(&mut self, o: SpatialInertia<T>) {
        *self += ArticulatedInertia::from(o);
    }
}

/// Dense 6×6 motion transform `ᵃX_b` (RBDA eq. 2.24), for tests and reference.
pub fn motion_matrix<T: Scalar>(a_from_b: &Placement<T>) -> Matrix6<T> {
    let r = &a_from_b.rotation;
    let mut x = Matrix6::zeros();
    x.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
    x.fixed_view_mut::<3, 3>(3, 3).copy_from(r);
    x.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(skew(&a_from_b.translation) * r));
    x
}

/// Solve `A x = b` for a symmetric positive-definite 6×6 `A` by Cholesky `A = LLᵀ`
/// (no allocation; used for the free-flyer root in ABA, RBDA §9.3).
#[inline]
pub fn solve_spd6<T: Scalar>(a: &Matrix6<T>, b: &Vector6<T>) -> Vector6<T> {
    let mut l = Matrix6::<T>::zeros();
    for j in 0..6 {
        let mut d = a[(j, j)];
        for k in 0..j {
            d -= l[(j, k)] * l[(j, k)];
        }
        let d = d.sqrt();
        l[(j, j)] = d;
        let inv = T::one() / d;
        for i in j + 1..6 {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = s * inv;
        }
    }
    let mut y = *b;
    for i in 0..6 {
        for k in 0..i {
            let t = l[(i, k)] * y[k];
            y[i] -= t;
        }
        y[i] /= l[(i, i)];
    }
    for i in (0..6).rev() {
        for k in i + 1..6 {
            let t = l[(k, i)] * y[k];
            y[i] -= t;
        }
        y[i] /= l[(i, i)];
    }
    y
}

impl<T: Scalar> Force<T> {
    /// Power pairing `self · m`.
    #[inline(always)]
    pub fn dot_motion(&self, m: &Motion<T>) -> T {
        m.dot(self)
    }
}
