//! Checked entry point for user-supplied state vectors.

use lunar_model::{JointType, Model, Scalar};

/// What is wrong with a state vector.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StateError {
    /// A vector has the wrong length.
    #[error("{vector} has length {got}, expected {expected}")]
    WrongLength {
        /// `"q"`, `"v"` or `"tau"`.
        vector: &'static str,
        /// The model's size (nq or nv).
        expected: usize,
        /// The given length.
        got: usize,
    },
    /// An entry is NaN or infinite.
    #[error("{vector}[{index}] is not finite ({value})")]
    NotFinite {
        /// `"q"`, `"v"` or `"tau"`.
        vector: &'static str,
        /// Index of the first offending entry.
        index: usize,
        /// Its primal value.
        value: f64,
    },
    /// The free-flyer quaternion `q[index..index+4]` is not unit (tolerance 1e-6 on the norm).
    #[error("q[{index}..{}] (base quaternion) has norm {norm}, expected 1 ± 1e-6", index + 4)]
    QuaternionNotUnit {
        /// Offset of `qx` in q.
        index: usize,
        /// The norm found.
        norm: f64,
    },
}

/// Validate lengths (q: nq, v and tau: nv), finiteness, and unit base quaternions.
pub fn check_state<T: Scalar>(
    model: &Model<T>,
    q: &[T],
    v: &[T],
    tau: &[T],
) -> Result<(), StateError> {
    for (vector, x, expected) in [
        ("q", q, model.nq),
        ("v", v, model.nv),
        ("tau", tau, model.nv),
    ] {
        if x.len() != expected {
            return Err(StateError::WrongLength {
                vector,
                expected,
                got: x.len(),
            });
        }
        if let Some(index) = x.iter().position(|e| !e.val().is_finite()) {
            return Err(StateError::NotFinite {
                vector,
                index,
                value: x[index].val(),
            });
        }
    }
    for b in &model.bodies {
        if matches!(b.joint, JointType::FreeFlyer) {
            let index = b.idx_q + 3;
            let norm = q[index..index + 4]
                .iter()
                .map(|e| e.val() * e.val())
                .sum::<f64>()
                .sqrt();
            if (norm - 1.0).abs() > 1e-6 {
                return Err(StateError::QuaternionNotUnit { index, norm });
            }
        }
    }
    Ok(())
}
