//! Argument errors of the public algorithms ([`DynamicsError`]): O(1) checks of slice lengths,
//! frame indices and buffer shapes against the model, in release builds too. Values (NaN,
//! unit quaternions) are checked separately by [`check_state`](crate::check_state), which is
//! O(n) and meant for user input at the boundary.

use lunar_model::{Model, Scalar};

use crate::data::Data;

/// Which argument of a dynamics call does not fit the model. Nothing is written when a call
/// returns one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum DynamicsError {
    /// A slice has the wrong length.
    #[error("{argument} has length {got}, expected {expected}")]
    WrongLength {
        /// The argument: `"q"` (nq), `"v"`, `"a"`, `"tau"` (nv) or `"fext"` (0 or nbodies).
        argument: &'static str,
        /// The length the model requires.
        expected: usize,
        /// The given length.
        got: usize,
    },
    /// A frame index past `model.frames`.
    #[error("frame index {frame} out of range (the model has {nframes} frames)")]
    FrameOutOfRange {
        /// The index given.
        frame: usize,
        /// `model.frames.len()`.
        nframes: usize,
    },
    /// An output matrix of the wrong shape.
    #[error("{argument} is {}×{}, expected {}×{}", got.0, got.1, expected.0, expected.1)]
    WrongShape {
        /// The argument, e.g. `"out"`.
        argument: &'static str,
        /// Rows and columns the model requires.
        expected: (usize, usize),
        /// Rows and columns given.
        got: (usize, usize),
    },
    /// The `Data` was built for a model with another number of bodies or dofs.
    #[error(
        "data was built for another model ({got_bodies} bodies, nv {got_nv}; expected {expected_bodies} bodies, nv {expected_nv})"
    )]
    DataMismatch {
        /// `model.nbodies()`.
        expected_bodies: usize,
        /// `model.nv`.
        expected_nv: usize,
        /// Bodies in the data.
        got_bodies: usize,
        /// nv of the data.
        got_nv: usize,
    },
}

/// `x.len() == expected`, or the error naming `argument`.
#[inline(always)]
pub(crate) fn length<T>(
    argument: &'static str,
    x: &[T],
    expected: usize,
) -> Result<(), DynamicsError> {
    if x.len() == expected {
        Ok(())
    } else {
        Err(DynamicsError::WrongLength {
            argument,
            expected,
            got: x.len(),
        })
    }
}

/// `data` fits `model` (same bodies and nv).
#[inline(always)]
pub(crate) fn data_fits<T: Scalar>(model: &Model<T>, data: &Data<T>) -> Result<(), DynamicsError> {
    let (got_bodies, got_nv) = (data.joints.len(), data.qdd.len());
    if got_bodies == model.bodies.len() && got_nv == model.nv {
        Ok(())
    } else {
        Err(DynamicsError::DataMismatch {
            expected_bodies: model.bodies.len(),
            expected_nv: model.nv,
            got_bodies,
            got_nv,
        })
    }
}

/// `q` (nq) and `data` fit the model.
#[inline(always)]
pub(crate) fn configuration<T: Scalar>(
    model: &Model<T>,
    data: &Data<T>,
    q: &[T],
) -> Result<(), DynamicsError> {
    data_fits(model, data)?;
    length("q", q, model.nq)
}

/// `q` (nq), `v` (nv) and `data` fit the model.
#[inline(always)]
pub(crate) fn state<T: Scalar>(
    model: &Model<T>,
    data: &Data<T>,
    q: &[T],
    v: &[T],
) -> Result<(), DynamicsError> {
    configuration(model, data, q)?;
    length("v", v, model.nv)
}

/// `fext` is empty or has one force per body.
#[inline(always)]
pub(crate) fn external_forces<T>(nbodies: usize, fext: &[T]) -> Result<(), DynamicsError> {
    if fext.is_empty() {
        Ok(())
    } else {
        length("fext", fext, nbodies)
    }
}

/// `frame < model.frames.len()`.
#[inline(always)]
pub(crate) fn frame<T: Scalar>(model: &Model<T>, frame: usize) -> Result<(), DynamicsError> {
    if frame < model.frames.len() {
        Ok(())
    } else {
        Err(DynamicsError::FrameOutOfRange {
            frame,
            nframes: model.frames.len(),
        })
    }
}
