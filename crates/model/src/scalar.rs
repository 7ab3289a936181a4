//! The one scalar trait every generic algorithm in Lunar Leap is written against.

use nalgebra::RealField;

/// A real scalar: `f64`, `f32`, or a num-dual number whose derivative parts ride along.
///
/// `RealField + Copy` gives the arithmetic; the two methods add the conversions the
/// algorithms need (a literal in, the primal value out). Algorithms never branch on
/// anything but `val()`, so a dual number follows exactly the same code path as `f64`.
pub trait Scalar: RealField + Copy {
    /// The constant `x` as this scalar (derivative parts zero).
    fn of(x: f64) -> Self;
    /// The primal (real) part as `f64`.
    fn val(self) -> f64;
}

impl Scalar for f64 {
    #[inline(always)]
    fn of(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn val(self) -> f64 {
        self
    }
}

impl Scalar for f32 {
    #[inline(always)]
    fn of(x: f64) -> Self {
        x as f32
    }
    #[inline(always)]
    fn val(self) -> f64 {
        self as f64
    }
}

impl Scalar for num_dual::Dual64 {
    #[inline(always)]
    fn of(x: f64) -> Self {
        num_dual::Dual64::from_re(x)
    }
    #[inline(always)]
    fn val(self) -> f64 {
        self.re
    }
}

impl Scalar for num_dual::Dual2_64 {
    #[inline(always)]
    fn of(x: f64) -> Self {
        num_dual::Dual2_64::from_re(x)
    }
    #[inline(always)]
    fn val(self) -> f64 {
        self.re
    }
}

impl<const N: usize> Scalar for num_dual::DualSVec64<N> {
    #[inline(always)]
    fn of(x: f64) -> Self {
        num_dual::DualSVec64::<N>::from_re(x)
    }
    #[inline(always)]
    fn val(self) -> f64 {
        self.re
    }
}
