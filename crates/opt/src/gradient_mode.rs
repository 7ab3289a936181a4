//! [`GradientMode`]: how the SCP gets `∂J/∂θ` and `∂g_τ/∂θ` — adjoint, forward-mode dual
//! numbers or central finite differences — and [`Objective::evaluate`], which dispatches.

use serde::{Deserialize, Serialize};

use crate::error::OptError;
use crate::objective::{Evaluation, Objective};

/// The three ways to differentiate the rollout objective.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GradientMode {
    /// Backward pass over the stored trajectory ([`Objective::gradient_adjoint`]): one primal
    /// rollout plus one step Jacobian per step, nearly independent of the number of parameters.
    #[default]
    Adjoint,
    /// Forward-mode dual numbers ([`Objective::gradient`]): cost grows with the parameters.
    Dual,
    /// Central finite differences ([`Objective::gradient_fd`]): `2n + 1` rollouts, truncation
    /// and rounding error; the reference that needs no derivative code.
    Fd,
}

impl GradientMode {
    /// The command-line / TOML name.
    pub fn name(self) -> &'static str {
        match self {
            GradientMode::Adjoint => "adjoint",
            GradientMode::Dual => "dual",
            GradientMode::Fd => "fd",
        }
    }
}

impl Objective {
    /// `J`, `∂J/∂θ` and `∂g_τ/∂θ` by `mode` (`fd_step` is the central-difference step).
    pub fn evaluate(
        &self,
        theta: &[f64],
        mode: GradientMode,
        fd_step: f64,
    ) -> Result<Evaluation, OptError> {
        match mode {
            GradientMode::Adjoint => self.gradient_adjoint(theta),
            GradientMode::Dual => self.gradient(theta),
            GradientMode::Fd => self.gradient_fd(theta, fd_step),
        }
    }

    /// `∂J/∂θ`, `∂g_τ/∂θ` by central differences with step `h` (`2n + 1` primal rollouts). A
    /// coordinate whose `θ ± h` leaves the valid main points (e.g. `t_1 = 0`, where `t_1 − h`
    /// is outside the period) gets a one-sided difference on the valid side.
    pub fn gradient_fd(&self, theta: &[f64], h: f64) -> Result<Evaluation, OptError> {
        self.settings().params.check_len(theta.len())?;
        let terms = self.value(theta)?;
        let n = theta.len();
        let (mut gj, mut gg) = (vec![0.0; n], vec![0.0; n]);
        let mut p = theta.to_vec();
        for i in 0..n {
            p[i] = theta[i] + h;
            let up = self.value(&p);
            p[i] = theta[i] - h;
            let dn = self.value(&p);
            p[i] = theta[i];
            let (a, b, w) = match (up, dn) {
                (Ok(u), Ok(d)) => (u, d, 2.0 * h),
                (Ok(u), Err(_)) => (u, terms, h),
                (Err(_), Ok(d)) => (terms, d, h),
                (Err(e), Err(_)) => return Err(e),
            };
            gj[i] = (a.objective - b.objective) / w;
            gg[i] = (a.torque_ratio - b.torque_ratio) / w;
        }
        Ok(Evaluation {
            terms,
            grad_objective: gj,
            grad_torque_ratio: gg,
        })
    }
}
