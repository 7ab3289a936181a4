//! `Model`: a URDF's rigid-body dynamics (`lunar_dynamics`) on numpy arrays, in Pinocchio's
//! coordinate order.
//!
//! Our models keep URDF document order; Pinocchio orders joints depth-first with siblings
//! sorted by joint name (urdfdom keeps a link's child joints in a name-sorted map), which puts
//! the A1's legs FL, FR, RL, RR. `Model` maps between the two at the boundary: q, v, τ, q̈ and
//! every matrix index in the order of [`Model::joint_names`]. The base's seven / six
//! coordinates are the same in both (`q = [x y z qx qy qz qw, joints]`, `v = [linear, angular
//! in the base frame, joint rates]`).

use lunar_dynamics::{
    Data, DerivativesData, aba, aba_derivatives, crba, forward_kinematics_placements,
    frame_jacobian, frame_placement, rnea, rnea_derivatives,
};
use lunar_model::{BaseKind, JointType};
use nalgebra::{DMatrix, Vector3};
use numpy::{PyArray1, PyArray2, PyReadonlyArray1};
use pyo3::prelude::*;

use crate::env::value_error;

type Matrix<'py> = Bound<'py, PyArray2<f64>>;
type Vector<'py> = Bound<'py, PyArray1<f64>>;

/// A robot model, its dynamics buffers and the map to Pinocchio's coordinate order.
#[pyclass(module = "lunar_leap._lunar_leap", unsendable)]
#[derive(Debug)]
pub struct Model {
    model: lunar_model::Model<f64>,
    data: Data<f64>,
    dd: DerivativesData<f64>,
    /// q index in our order of each q index in the exposed order (nq).
    q_of: Vec<usize>,
    /// v index in our order of each v index in the exposed order (nv).
    v_of: Vec<usize>,
    /// Joint names in the exposed order.
    names: Vec<String>,
}

/// Body indices of the movable joints depth-first from the root, siblings by joint name.
fn pinocchio_bodies(model: &lunar_model::Model<f64>) -> Vec<usize> {
    let n = model.bodies.len();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, b) in model.bodies.iter().enumerate() {
        if let Some(p) = b.parent {
            children[p].push(i);
        }
    }
    for c in &mut children {
        c.sort_by(|&a, &b| model.bodies[a].joint_name.cmp(&model.bodies[b].joint_name));
    }
    let mut order = Vec::with_capacity(n);
    let mut stack = vec![0];
    while let Some(i) = stack.pop() {
        order.push(i);
        stack.extend(children[i].iter().rev());
    }
    order.retain(|&i| model.bodies[i].parent.is_some());
    order
}

impl Model {
    /// The model with joints exposed in `names` order (default: Pinocchio's).
    fn build(
        model: lunar_model::Model<f64>,
        joint_order: Option<Vec<String>>,
    ) -> anyhow::Result<Self> {
        if let Some(b) = model
            .bodies
            .iter()
            .find(|b| matches!(b.joint, JointType::Continuous { .. }))
        {
            anyhow::bail!(
                "joint `{}` is continuous: Pinocchio gives it two coordinates (cos, sin), \
                 Lunar Leap one angle; this interface takes revolute and prismatic joints",
                b.joint_name
            );
        }
        let bodies: Vec<usize> = match &joint_order {
            None => pinocchio_bodies(&model),
            Some(names) => {
                let mut sorted = names.clone();
                sorted.sort();
                let mut ours = model.joint_names.clone();
                ours.sort();
                if sorted != ours {
                    anyhow::bail!(
                        "invalid argument `joint_order`: {names:?} is not an order of the \
                         model's joints {:?}",
                        model.joint_names
                    );
                }
                names
                    .iter()
                    .map(|n| {
                        model
                            .bodies
                            .iter()
                            .position(|b| &b.joint_name == n)
                            .ok_or_else(|| {
                                anyhow::anyhow!("invalid argument `joint_order`: no joint `{n}`")
                            })
                    })
                    .collect::<anyhow::Result<_>>()?
            }
        };
        let base = usize::from(model.base == BaseKind::Floating);
        let (mut q_of, mut v_of): (Vec<usize>, Vec<usize>) =
            ((0..7 * base).collect(), (0..6 * base).collect());
        for &i in &bodies {
            q_of.push(model.bodies[i].idx_q);
            v_of.push(model.bodies[i].idx_v);
        }
        let names = bodies
            .iter()
            .map(|&i| model.bodies[i].joint_name.clone())
            .collect();
        let data = Data::new(&model);
        let dd = DerivativesData::new(&model);
        Ok(Self {
            model,
            data,
            dd,
            q_of,
            v_of,
            names,
        })
    }

    /// An exposed-order configuration in our order (length checked).
    fn q_in(&self, q: &PyReadonlyArray1<f64>) -> PyResult<Vec<f64>> {
        Self::gather_in("q", q.as_slice()?, &self.q_of)
    }
    /// An exposed-order velocity-space vector (`what`: its name) in our order.
    fn v_in(&self, what: &str, x: &PyReadonlyArray1<f64>) -> PyResult<Vec<f64>> {
        Self::gather_in(what, x.as_slice()?, &self.v_of)
    }
    fn gather_in(what: &str, x: &[f64], of: &[usize]) -> PyResult<Vec<f64>> {
        if x.len() != of.len() {
            return Err(value_error(anyhow::anyhow!(
                "invalid argument `{what}`: {} values (the model takes {})",
                x.len(),
                of.len()
            )));
        }
        let mut out = vec![0.0; x.len()];
        for (k, &i) in of.iter().enumerate() {
            out[i] = x[k];
        }
        Ok(out)
    }
    /// A velocity-space vector of ours in the exposed order.
    fn v_out<'py>(&self, py: Python<'py>, x: &[f64]) -> Vector<'py> {
        PyArray1::from_vec(py, self.v_of.iter().map(|&i| x[i]).collect())
    }
    /// An nv × nv matrix of ours with rows and columns in the exposed order.
    fn m_out<'py>(&self, py: Python<'py>, m: &DMatrix<f64>) -> PyResult<Matrix<'py>> {
        let rows: Vec<Vec<f64>> = self
            .v_of
            .iter()
            .map(|&r| self.v_of.iter().map(|&c| m[(r, c)]).collect())
            .collect();
        Ok(PyArray2::from_vec2(py, &rows)?)
    }
    fn frame_id(&self, frame: &str) -> PyResult<usize> {
        self.model
            .frames
            .iter()
            .position(|f| f.name == frame)
            .ok_or_else(|| {
                value_error(anyhow::anyhow!(
                    "invalid argument `frame`: no frame `{frame}`"
                ))
            })
    }
}

#[pymethods]
impl Model {
    /// `Model(urdf, floating=True, joint_order=None)`: a URDF with a free-flyer root (or a
    /// fixed one); joints in Pinocchio's order unless `joint_order` lists them.
    #[new]
    #[pyo3(signature = (urdf, floating=true, joint_order=None))]
    fn new(urdf: &str, floating: bool, joint_order: Option<Vec<String>>) -> PyResult<Self> {
        let base = if floating {
            BaseKind::Floating
        } else {
            BaseKind::Fixed
        };
        let loaded = lunar_model::Model::from_urdf_file(urdf, base)
            .map_err(|e| value_error(anyhow::anyhow!("{urdf}: {e}")))?;
        Self::build(loaded.model, joint_order).map_err(value_error)
    }

    /// Configuration size.
    #[getter]
    fn nq(&self) -> usize {
        self.model.nq
    }
    /// Velocity size.
    #[getter]
    fn nv(&self) -> usize {
        self.model.nv
    }
    /// Movable joints in coordinate order.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.names.clone()
    }
    /// Every URDF link's frame name.
    #[getter]
    fn frame_names(&self) -> Vec<String> {
        self.model.frames.iter().map(|f| f.name.clone()).collect()
    }
    /// Gravity in the world frame (m/s²; default the Moon's (0, 0, −1.633), Pinocchio's is
    /// Earth's).
    #[getter]
    fn gravity(&self) -> [f64; 3] {
        let g = self.model.gravity;
        [g.x, g.y, g.z]
    }
    #[setter]
    fn set_gravity(&mut self, g: [f64; 3]) -> PyResult<()> {
        if g.iter().any(|x| !x.is_finite()) {
            return Err(value_error(anyhow::anyhow!(
                "invalid gravity {g:?}: not finite"
            )));
        }
        self.model.gravity = Vector3::new(g[0], g[1], g[2]);
        Ok(())
    }

    /// Forward dynamics q̈ (Pinocchio `aba`).
    fn aba<'py>(
        &mut self,
        py: Python<'py>,
        q: PyReadonlyArray1<f64>,
        v: PyReadonlyArray1<f64>,
        tau: PyReadonlyArray1<f64>,
    ) -> PyResult<Vector<'py>> {
        let (q, v, tau) = (self.q_in(&q)?, self.v_in("v", &v)?, self.v_in("tau", &tau)?);
        let qdd = aba(&self.model, &mut self.data, &q, &v, &tau, &[]).map_err(value_error)?;
        let qdd = qdd.as_slice().to_vec();
        Ok(self.v_out(py, &qdd))
    }

    /// Inverse dynamics τ (Pinocchio `rnea`).
    fn rnea<'py>(
        &mut self,
        py: Python<'py>,
        q: PyReadonlyArray1<f64>,
        v: PyReadonlyArray1<f64>,
        a: PyReadonlyArray1<f64>,
    ) -> PyResult<Vector<'py>> {
        let (q, v, a) = (self.q_in(&q)?, self.v_in("v", &v)?, self.v_in("a", &a)?);
        let tau = rnea(&self.model, &mut self.data, &q, &v, &a, &[]).map_err(value_error)?;
        let tau = tau.as_slice().to_vec();
        Ok(self.v_out(py, &tau))
    }

    /// The joint-space mass matrix M(q), both triangles (Pinocchio `crba` fills the upper).
    fn crba<'py>(&mut self, py: Python<'py>, q: PyReadonlyArray1<f64>) -> PyResult<Matrix<'py>> {
        let q = self.q_in(&q)?;
        let m = crba(&self.model, &mut self.data, &q)
            .map_err(value_error)?
            .clone();
        self.m_out(py, &m)
    }

    /// World placement of frame `frame` at `q` as a 4 × 4 homogeneous matrix (Pinocchio
    /// `forwardKinematics`, `updateFramePlacements`, `data.oMf[id].homogeneous`).
    fn frame_placement<'py>(
        &mut self,
        py: Python<'py>,
        q: PyReadonlyArray1<f64>,
        frame: &str,
    ) -> PyResult<Matrix<'py>> {
        let (q, id) = (self.q_in(&q)?, self.frame_id(frame)?);
        forward_kinematics_placements(&self.model, &mut self.data, &q).map_err(value_error)?;
        let p = frame_placement(&self.model, &self.data, id).map_err(value_error)?;
        let mut rows = vec![vec![0.0; 4]; 4];
        for r in 0..3 {
            for c in 0..3 {
                rows[r][c] = p.rotation[(r, c)];
            }
            rows[r][3] = p.translation[r];
        }
        rows[3][3] = 1.0;
        Ok(PyArray2::from_vec2(py, &rows)?)
    }

    /// The 6 × nv Jacobian of frame `frame` at `q` in LOCAL_WORLD_ALIGNED, rows [linear;
    /// angular] (Pinocchio `computeFrameJacobian(..., LOCAL_WORLD_ALIGNED)`).
    fn frame_jacobian<'py>(
        &mut self,
        py: Python<'py>,
        q: PyReadonlyArray1<f64>,
        frame: &str,
    ) -> PyResult<Matrix<'py>> {
        let (q, id) = (self.q_in(&q)?, self.frame_id(frame)?);
        forward_kinematics_placements(&self.model, &mut self.data, &q).map_err(value_error)?;
        let mut j = DMatrix::zeros(6, self.model.nv);
        frame_jacobian(&self.model, &self.data, id, &mut j).map_err(value_error)?;
        let rows: Vec<Vec<f64>> = (0..6)
            .map(|r| self.v_of.iter().map(|&c| j[(r, c)]).collect())
            .collect();
        Ok(PyArray2::from_vec2(py, &rows)?)
    }

    /// `(∂q̈/∂q, ∂q̈/∂v, ∂q̈/∂τ = M⁻¹)` of `aba` (Pinocchio `computeABADerivatives`; ∂/∂q
    /// columns in the tangent space).
    fn aba_derivatives<'py>(
        &mut self,
        py: Python<'py>,
        q: PyReadonlyArray1<f64>,
        v: PyReadonlyArray1<f64>,
        tau: PyReadonlyArray1<f64>,
    ) -> PyResult<(Matrix<'py>, Matrix<'py>, Matrix<'py>)> {
        let (q, v, tau) = (self.q_in(&q)?, self.v_in("v", &v)?, self.v_in("tau", &tau)?);
        aba_derivatives(&self.model, &mut self.data, &mut self.dd, &q, &v, &tau)
            .map_err(value_error)?;
        let dd = &self.dd;
        Ok((
            self.m_out(py, &dd.daba_dq)?,
            self.m_out(py, &dd.daba_dv)?,
            self.m_out(py, &dd.minv)?,
        ))
    }

    /// `(∂τ/∂q, ∂τ/∂v, ∂τ/∂a = M)` of `rnea` (Pinocchio `computeRNEADerivatives`).
    fn rnea_derivatives<'py>(
        &mut self,
        py: Python<'py>,
        q: PyReadonlyArray1<f64>,
        v: PyReadonlyArray1<f64>,
        a: PyReadonlyArray1<f64>,
    ) -> PyResult<(Matrix<'py>, Matrix<'py>, Matrix<'py>)> {
        let (q, v, a) = (self.q_in(&q)?, self.v_in("v", &v)?, self.v_in("a", &a)?);
        // the checks `aba_derivatives` makes through `aba` (rnea_derivatives only debug-asserts)
        rnea(&self.model, &mut self.data, &q, &v, &a, &[]).map_err(value_error)?;
        rnea_derivatives(&self.model, &mut self.dd, &q, &v, &a);
        let dd = &self.dd;
        Ok((
            self.m_out(py, &dd.dtau_dq)?,
            self.m_out(py, &dd.dtau_dv)?,
            self.m_out(py, &dd.mass_matrix)?,
        ))
    }
}
