//! Analytic derivatives of forward dynamics, `∂q̈/∂q`, `∂q̈/∂v`, `∂q̈/∂τ` (Carpentier &
//! Mansard, RSS 2018): differentiating `RNEA(q, v, ABA(q, v, τ)) = τ` gives
//! `∂q̈/∂x = −M⁻¹ ∂τ/∂x` at `a = q̈`, and `∂q̈/∂τ = M⁻¹`, with `M⁻¹` from a Cholesky
//! factorisation of the `M` that [`rnea_derivatives`] returns alongside.

use lunar_model::{Model, Scalar};
use nalgebra::DMatrix;

use crate::DynamicsError;
use crate::aba::aba;
use crate::data::Data;
use crate::derivatives_data::DerivativesData;
use crate::rnea_derivatives::rnea_derivatives;

/// `∂q̈/∂q`, `∂q̈/∂v`, `∂q̈/∂τ = M⁻¹` of [`crate::aba`] without external forces at
/// `(q, v, τ)` into `dd.daba_dq`, `dd.daba_dv`, `dd.minv`; `q̈` into `dd.qdd` (and
/// `data.qdd`). Rows are `q̈` in our coordinate order; `∂/∂q` columns are tangent.
/// Also leaves `dd.dtau_dq`, `dd.dtau_dv` (at `a = q̈`) and `dd.mass_matrix`. Slice lengths
/// are checked as [`crate::aba`] checks them; on error nothing is written.
pub fn aba_derivatives<T: Scalar>(
    model: &Model<T>,
    data: &mut Data<T>,
    dd: &mut DerivativesData<T>,
    q: &[T],
    v: &[T],
    tau: &[T],
) -> Result<(), DynamicsError> {
    aba(model, data, q, v, tau, &[])?;
    rnea_derivatives(model, dd, q, v, data.qdd.as_slice());
    dd.qdd.copy_from(&data.qdd);
    cholesky(&dd.mass_matrix, &mut dd.chol);
    lower_inverse(&dd.chol, &mut dd.chol_inv);
    // M⁻¹ = L⁻ᵀ L⁻¹ by one blocked gemm (L is no longer needed: its buffer takes L⁻ᵀ)
    dd.chol_inv.transpose_to(&mut dd.chol);
    dd.minv.gemm(T::one(), &dd.chol, &dd.chol_inv, T::zero());
    // dense: a blocked f64 gemm beats skipping the structural zeros at this size
    dd.daba_dq.gemm(-T::one(), &dd.minv, &dd.dtau_dq, T::zero());
    dd.daba_dv.gemm(-T::one(), &dd.minv, &dd.dtau_dv, T::zero());
    Ok(())
}

/// Lower Cholesky factor `L` of a symmetric positive-definite `m = LLᵀ` (left-looking,
/// column axpys; the strict upper triangle of `l` is zeroed).
pub fn cholesky<T: Scalar>(m: &DMatrix<T>, l: &mut DMatrix<T>) {
    let n = m.nrows();
    l.copy_from(m);
    let s = l.as_mut_slice();
    for j in 0..n {
        for k in 0..j {
            let ljk = s[k * n + j];
            if ljk == T::zero() {
                continue; // tree sparsity: unrelated joints
            }
            let (left, right) = s.split_at_mut(j * n);
            let ck = &left[k * n + j..k * n + n];
            let cj = &mut right[j..n];
            for (x, &y) in cj.iter_mut().zip(ck) {
                *x -= ljk * y;
            }
        }
        let d = s[j * n + j].sqrt();
        let inv = T::one() / d;
        s[j * n + j] = d;
        for x in &mut s[j * n + j + 1..j * n + n] {
            *x *= inv;
        }
        for x in &mut s[j * n..j * n + j] {
            *x = T::zero();
        }
    }
}

/// `w = l⁻¹` for a lower-triangular `l` (column-oriented forward substitution; the
/// reciprocals of the diagonal are parked on `w`'s diagonal until their column is reached, so
/// the dependent chain multiplies instead of dividing).
pub fn lower_inverse<T: Scalar>(l: &DMatrix<T>, w: &mut DMatrix<T>) {
    let n = l.nrows();
    w.fill(T::zero());
    let ls = l.as_slice();
    let ws = w.as_mut_slice();
    for k in 0..n {
        ws[k * n + k] = T::one() / ls[k * n + k];
    }
    for c in 0..n {
        for k in c..n {
            let x = if k == c {
                ws[c * n + c]
            } else {
                ws[c * n + k] * ws[k * n + k]
            };
            ws[c * n + k] = x;
            if x != T::zero() {
                let lk = &ls[k * n + k + 1..k * n + n];
                let col = &mut ws[c * n + k + 1..c * n + n];
                for (ci, &li) in col.iter_mut().zip(lk) {
                    *ci -= li * x;
                }
            }
        }
    }
}
