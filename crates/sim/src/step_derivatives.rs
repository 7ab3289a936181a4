//! [`StepDerivatives`]: the Jacobians of one [`World::step`], `A = ∂x⁺/∂x` and `B = ∂x⁺/∂u`,
//! for the state `x = (q, v)` in tangent coordinates (free flyer: Pinocchio's `q ⊕ δ`, twist
//! `[linear; angular]` in the base frame) and the PD targets `u`, through Hunt–Crossley
//! contact, regularised friction and the clipped PD.
//!
//! Both integrators solve `Φ(q, v, x, u) = 0` for the acceleration `x`, then
//! `v⁺ = v + dt·x`, `q⁺ = q ⊕ dt·v⁺`:
//! - semi-implicit: `Φ = RNEA(q, v, x) − τ(q, v, u) − Σ_c J_cᵀ f_c`;
//! - implicit damping: `Φ = RNEA(q, v, x) + dt·D x + dt²·K x − τ + dt·K v
//!   + Σ_c J_cᵀ (W_c J_c x − f_c + dt·K_c J_c v)`, `W_c = dt·D_c + dt²·K_c`.
//!
//! so `∂x = −(∂Φ/∂x)⁻¹ ∂Φ` with `∂RNEA` from [`lunar_dynamics::rnea_derivatives`] at `a = x`.
//! The contact terms are differentiated analytically in the world frame: the probe centre,
//! contact point and body twist move with the tree (`∂S_j/∂q_k = S_k × S_j`); the local
//! partials of the terrain probe (w.r.t. the probe centre) and of the contact law (w.r.t.
//! depth, normal and point velocity) come from small fixed-size dual numbers. Kinks are
//! handled as the primal does: the active contact set, the clipped joints (`∂τ/∂u = 0`) and
//! the one-sided soft limits are those of the step's start state.

use lunar_dynamics::aba_derivatives::{cholesky, lower_inverse};
use lunar_dynamics::spatial::{cross, mat_vec};
use lunar_dynamics::{DerivativesData, Force, Motion, difference, integrate, rnea_derivatives};
use lunar_model::{JointType, Model};
use nalgebra::{Const, DMatrix, DVector, Matrix3, U1, Vector3};
use num_dual::{Derivative, DualSVec64};

use crate::contact::{Contact, contact_force};
use crate::error::SimError;
use crate::settings::{ContactSettings, Integrator};
use crate::world::{StepInfo, World};

/// Local dual type for the probe partials (3 directions: the probe centre).
type D3 = DualSVec64<3>;
/// Local dual type for the contact-law partials (depth, normal, point velocity).
type D7 = DualSVec64<7>;
/// Local dual type for the free-flyer integration Jacobian `∂(q ⊕ w)/∂w`.
type D6 = DualSVec64<6>;

/// Output and work buffers of [`World::step_derivatives`], sized once by
/// [`StepDerivatives::new`].
#[derive(Debug)]
pub struct StepDerivatives {
    /// `A = ∂(q⁺, v⁺)/∂(q, v)` (2nv × 2nv), rows and columns `[tangent q; v]`.
    pub a: DMatrix<f64>,
    /// `B = ∂(q⁺, v⁺)/∂u` (2nv × n_joints), `u` = PD targets in `model.joint_names` order.
    pub b: DMatrix<f64>,
    /// `∂(Σ foot normal forces)/∂(q, v)` at the start state (2nv; the feet's contact sensors,
    /// [`World::feet`]).
    pub foot_force: DVector<f64>,
    /// `∂(Σ non-foot normal forces)/∂(q, v)` at the start state (2nv).
    pub non_foot_force: DVector<f64>,
    /// Dynamics derivatives at the step's start state and acceleration.
    pub dynamics: DerivativesData<f64>,
    /// `∂Φ/∂(q, v, u)` then `∂x/∂(q, v, u)` (nv × (2nv + n_joints)).
    rhs: DMatrix<f64>,
    phi: DMatrix<f64>,
    /// `∂Φ/∂x` (nv × nv), its Cholesky factor `L`, `L⁻¹` and `L⁻ᵀ`.
    solve: DMatrix<f64>,
    chol: DMatrix<f64>,
    chol_inv: DMatrix<f64>,
    inv: DMatrix<f64>,
    /// Last velocity coordinate of each body or of its nearest ancestor with one (nbodies).
    body_last_dof: Vec<Option<usize>>,
    /// Whether a velocity coordinate belongs to the free flyer (nv).
    is_root: Vec<bool>,
    /// Start state and acceleration of the step.
    q0: DVector<f64>,
    v0: DVector<f64>,
    x: DVector<f64>,
    gains: DVector<f64>,
    rate: DVector<f64>,
    /// Per contact along the body's root path (nv each): the path, point Jacobian columns at
    /// the contact point, contact point moves and force changes.
    chain: Vec<usize>,
    jp: Vec<Vector3<f64>>,
    dp: Vec<Vector3<f64>>,
    dyq: Vec<Vector3<f64>>,
    dyv: Vec<Vector3<f64>>,
    fq: Vec<Force<f64>>,
    fqr: Vec<Force<f64>>,
    fv: Vec<Force<f64>>,
    wjp: Vec<Vector3<f64>>,
    /// Integration Jacobians of the free flyer (6×6 each): `∂(q ⊕ w)/∂q`, `∂(q ⊕ w)/∂w`.
    int_q: DMatrix<f64>,
    int_w: DMatrix<f64>,
    dual_model: Model<D6>,
    root_q: usize,
    root_v: usize,
    dq_0: Vec<D6>,
    dq_a: Vec<D6>,
    dq_b: Vec<D6>,
    dq_1: Vec<D6>,
    dv_dual: Vec<D6>,
    d_out: Vec<D6>,
}

impl StepDerivatives {
    /// Buffers for `world`'s model.
    pub fn new(world: &World<f64>) -> Self {
        let model = &world.model;
        let (nv, nj, nb) = (model.nv, world.actuation.len(), model.bodies.len());
        let mut body_last_dof = vec![None; nb];
        let mut is_root = vec![false; nv];
        for (i, b) in model.bodies.iter().enumerate() {
            let up = b.parent.and_then(|p| body_last_dof[p]);
            let n = b.joint.nv();
            body_last_dof[i] = if n > 0 { Some(b.idx_v + n - 1) } else { up };
            if matches!(b.joint, JointType::FreeFlyer) {
                is_root[b.idx_v..b.idx_v + 6].fill(true);
            }
        }
        let z = D6::from_re(0.0);
        Self {
            a: DMatrix::zeros(2 * nv, 2 * nv),
            b: DMatrix::zeros(2 * nv, nj),
            foot_force: DVector::zeros(2 * nv),
            non_foot_force: DVector::zeros(2 * nv),
            dynamics: DerivativesData::new(model),
            rhs: DMatrix::zeros(nv, 2 * nv + nj),
            phi: DMatrix::zeros(nv, 2 * nv + nj),
            solve: DMatrix::zeros(nv, nv),
            chol: DMatrix::zeros(nv, nv),
            chol_inv: DMatrix::zeros(nv, nv),
            inv: DMatrix::zeros(nv, nv),
            body_last_dof,
            is_root,
            q0: DVector::zeros(model.nq),
            v0: DVector::zeros(nv),
            x: DVector::zeros(nv),
            gains: DVector::zeros(nj),
            rate: DVector::zeros(nv),
            chain: Vec::with_capacity(nv),
            jp: vec![Vector3::zeros(); nv],
            dp: vec![Vector3::zeros(); nv],
            dyq: vec![Vector3::zeros(); nv],
            dyv: vec![Vector3::zeros(); nv],
            fq: vec![Force::zero(); nv],
            fqr: vec![Force::zero(); nv],
            fv: vec![Force::zero(); nv],
            wjp: vec![Vector3::zeros(); nv],
            int_q: DMatrix::identity(6, 6),
            int_w: DMatrix::identity(6, 6),
            dual_model: root_model(model),
            root_q: model.bodies[0].idx_q,
            root_v: model.bodies[0].idx_v,
            dq_0: vec![z; 7],
            dq_a: vec![z; 7],
            dq_b: vec![z; 7],
            dq_1: vec![z; 7],
            dv_dual: vec![z; 6],
            d_out: vec![z; 6],
        }
    }
}

impl World<f64> {
    /// Takes one [`World::step`] with PD targets `targets` and writes its Jacobians at the
    /// start state into `sd.a = ∂x⁺/∂x`, `sd.b = ∂x⁺/∂u` (see [`StepDerivatives`]). On error
    /// the state is unchanged and `sd` is unspecified.
    pub fn step_derivatives(
        &mut self,
        targets: &[f64],
        sd: &mut StepDerivatives,
    ) -> Result<StepInfo, SimError> {
        sd.q0.copy_from(self.q());
        sd.v0.copy_from(self.v());
        let info = self.step(targets)?;
        let implicit = matches!(self.settings.integrator, Integrator::ImplicitDamping);
        match self.settings.integrator {
            Integrator::ImplicitDamping => sd.x.copy_from(&self.rhs),
            Integrator::SemiImplicitEuler => sd.x.copy_from(&self.data.qdd),
        }
        let (q0, v0) = (sd.q0.as_slice(), sd.v0.as_slice());
        rnea_derivatives(&self.model, &mut sd.dynamics, q0, v0, sd.x.as_slice());
        self.residual_jacobians(sd, targets, implicit);
        sd.foot_force.fill(0.0);
        sd.non_foot_force.fill(0.0);
        for c in 0..self.contacts.len() {
            let contact = self.contacts[c];
            self.contact_jacobians(sd, &contact, implicit);
        }
        solve_for_x(sd);
        self.assemble(sd)?;
        Ok(info)
    }

    /// `∂Φ/∂(q, v, u)` of the rigid body, the actuation and the implicit terms into `sd.rhs`,
    /// and `∂Φ/∂x` without contacts into `sd.solve`.
    fn residual_jacobians(&self, sd: &mut StepDerivatives, targets: &[f64], implicit: bool) {
        let nv = self.model.nv;
        let dt = self.settings.dt;
        let dd = &sd.dynamics;
        // column-major: the q and v column blocks are the first 2·nv² entries
        let (qv, u) = sd.rhs.as_mut_slice().split_at_mut(2 * nv * nv);
        qv[..nv * nv].copy_from_slice(dd.dtau_dq.as_slice());
        qv[nv * nv..].copy_from_slice(dd.dtau_dv.as_slice());
        u.fill(0.0);
        sd.solve
            .as_mut_slice()
            .copy_from_slice(dd.mass_matrix.as_slice());
        let (k, d) = (&self.k_diag, &self.d_diag);
        self.actuation
            .damping_rate(sd.v0.as_slice(), sd.rate.as_mut_slice());
        for i in 0..nv {
            // −∂τ/∂q = K, −∂τ/∂v = D (zero on the free flyer)
            sd.rhs[(i, i)] += k[i];
            sd.rhs[(i, nv + i)] += d[i];
            if implicit {
                sd.rhs[(i, nv + i)] += dt * k[i] + dt * sd.rate[i] * sd.x[i];
                sd.solve[(i, i)] += dt * d[i] + dt * dt * k[i];
            }
        }
        self.actuation.target_gains(
            sd.q0.as_slice(),
            sd.v0.as_slice(),
            targets,
            sd.gains.as_mut_slice(),
        );
        for (j, &iv) in self.actuation.idx_v.iter().enumerate() {
            sd.rhs[(iv, 2 * nv + j)] = -sd.gains[j];
        }
    }

    /// Adds one contact's `∂(J_cᵀ y_c)/∂(q, v)` to `sd.rhs` and `J_cᵀ W_c J_c` to `sd.solve`
    /// (`y_c = −f_c`, or `W_c J_c x − f_c + dt·K_c J_c v` for the implicit integrator).
    fn contact_jacobians(&self, sd: &mut StepDerivatives, c: &Contact<f64>, implicit: bool) {
        let nv = self.model.nv;
        let dt = self.settings.dt;
        let cs = &self.settings.contact;
        let Some((center, pc)) = self.probe_partials(sd, c) else {
            return;
        };
        // path from the root to the contact body, root first
        sd.chain.clear();
        let mut j = sd.body_last_dof[c.body];
        while let Some(k) = j {
            sd.chain.push(k);
            j = sd.dynamics.dof_parent[k];
        }
        sd.chain.reverse();
        let dd = &sd.dynamics;
        let p = c.point;
        // body twists under v and x, and their prefix sums along the path
        let (mut ov, mut ox) = (Motion::zero(), Motion::zero());
        for &k in &sd.chain {
            ov += dd.s[k] * sd.v0[k];
            ox += dd.s[k] * sd.x[k];
        }
        let at = |m: &Motion<f64>, pt: &Vector3<f64>| m.linear + cross(&m.angular, pt);
        let vel = at(&ov, &p);
        let xi = at(&ox, &p);
        let law = contact_law_partials(cs, c, &vel, &xi, dt, implicit);
        let (mut vpre, mut xpre) = (Motion::zero(), Motion::zero());
        for (i, &k) in sd.chain.iter().enumerate() {
            let s = dd.s[k];
            let jc = at(&s, &center);
            let jp = at(&s, &p);
            let dp = mat_vec(&pc.point, &jc);
            let dn = mat_vec(&pc.normal, &jc);
            let ddepth = pc.depth.dot(&jc);
            let (dov, dox) = if sd.is_root[k] {
                (s.cross(&ov), s.cross(&ox))
            } else {
                (s.cross(&(ov - vpre)), s.cross(&(ox - xpre)))
            };
            let dvel = at(&dov, &p) + cross(&ov.angular, &dp);
            let dxi = at(&dox, &p) + cross(&ox.angular, &dp);
            sd.dyq[i] = law.d_depth * ddepth
                + mat_vec(&law.d_normal, &dn)
                + mat_vec(&law.d_vel, &dvel)
                + mat_vec(&law.w, &dxi);
            sd.dyv[i] = mat_vec(&law.d_vel, &jp);
            let dfn_q = law.fn_depth * ddepth + law.fn_normal.dot(&dn) + law.fn_vel.dot(&dvel);
            let dfn_v = law.fn_vel.dot(&jp);
            let sensor = if c.foot.is_some() {
                &mut sd.foot_force
            } else {
                &mut sd.non_foot_force
            };
            sensor[k] += dfn_q;
            sensor[nv + k] += dfn_v;
            sd.jp[i] = jp;
            sd.dp[i] = dp;
            vpre += s * sd.v0[k];
            xpre += s * sd.x[k];
        }
        // per path coordinate k, the force-like vectors whose pairing with S_j gives the
        // entries: the moved point and force, plus the rotation of S_j when k moves it
        // ((S_k × S_j)·F = −S_j·(S_k ×* F))
        let y = law.y;
        let f = Force::new(cross(&p, &y), y);
        let m = sd.chain.len();
        for i in 0..m {
            let (dp, dy, dyv) = (sd.dp[i], sd.dyq[i], sd.dyv[i]);
            let fq = Force::new(cross(&dp, &y) + cross(&p, &dy), dy);
            sd.fq[i] = fq;
            sd.fqr[i] = fq - dd.s[sd.chain[i]].cross_force(&f);
            sd.fv[i] = Force::new(cross(&p, &dyv), dyv);
            sd.wjp[i] = mat_vec(&law.w, &sd.jp[i]);
        }
        for a in 0..m {
            let j = sd.chain[a];
            let sj = dd.s[j];
            for i in 0..m {
                let k = sd.chain[i];
                let fq = if sd.is_root[k] || i < a {
                    &sd.fqr[i]
                } else {
                    &sd.fq[i]
                };
                sd.rhs[(j, k)] += sj.dot(fq);
                sd.rhs[(j, nv + k)] += sj.dot(&sd.fv[i]);
                if implicit {
                    sd.solve[(j, k)] += sd.jp[a].dot(&sd.wjp[i]);
                }
            }
        }
    }

    /// World probe centre of contact `c` and the partials of its hit w.r.t. that centre.
    fn probe_partials(
        &self,
        sd: &StepDerivatives,
        c: &Contact<f64>,
    ) -> Option<(Vector3<f64>, ProbePartials)> {
        let prim = &self.primitives[c.primitive];
        let x = &sd.dynamics.world_from_body[c.body];
        let margin = self.settings.contact.margin;
        let mut best: Option<(f64, Vector3<f64>, ProbePartials)> = None;
        for pb in &prim.points {
            let cw = x.rotation * pb + x.translation;
            let cd = Vector3::from_fn(|i, _| {
                let mut e = nalgebra::SVector::<f64, 3>::zeros();
                e[i] = 1.0;
                D3::new(cw[i], Derivative::some(e))
            });
            self.terrain()
                .probe(&cd, D3::from_re(prim.radius), margin, |hit| {
                    if hit.feature != c.feature {
                        return;
                    }
                    let pt = hit.point.map(|e| e.re);
                    let dist = (pt - c.point).norm();
                    if best.as_ref().is_some_and(|b| b.0 <= dist) {
                        return;
                    }
                    let g = |e: D3| e.eps.unwrap_generic(Const::<3>, U1);
                    best = Some((
                        dist,
                        cw,
                        ProbePartials {
                            depth: g(hit.depth),
                            normal: Matrix3::from_rows(&[
                                g(hit.normal.x).transpose(),
                                g(hit.normal.y).transpose(),
                                g(hit.normal.z).transpose(),
                            ]),
                            point: Matrix3::from_rows(&[
                                g(hit.point.x).transpose(),
                                g(hit.point.y).transpose(),
                                g(hit.point.z).transpose(),
                            ]),
                        },
                    ));
                });
        }
        best.map(|(_, cw, pp)| (cw, pp))
    }

    /// `A` and `B` from `∂x/∂(q, v, u)` (in `sd.rhs`) and the integration Jacobians:
    /// `∂v⁺ = 1·δv + dt ∂x`, `∂q⁺ = I_q δq + I_w dt ∂v⁺` (`I_q`, `I_w` identity on 1-dof
    /// joints).
    fn assemble(&self, sd: &mut StepDerivatives) -> Result<(), SimError> {
        let nv = self.model.nv;
        let nj = self.actuation.len();
        let dt = self.settings.dt;
        let root = self.model.bodies[0].idx_v;
        let floating = matches!(self.model.bodies[0].joint, JointType::FreeFlyer);
        if floating {
            integration_jacobians(sd, dt)?;
        }
        let n2 = 2 * nv;
        for c in 0..n2 + nj {
            let x = &sd.rhs.as_slice()[c * nv..(c + 1) * nv];
            let col = if c < n2 {
                &mut sd.a.as_mut_slice()[c * n2..(c + 1) * n2]
            } else {
                &mut sd.b.as_mut_slice()[(c - n2) * n2..(c - n2 + 1) * n2]
            };
            let (qrows, vrows) = col.split_at_mut(nv);
            for r in 0..nv {
                vrows[r] = dt * x[r];
            }
            if (nv..n2).contains(&c) {
                vrows[c - nv] += 1.0;
            }
            for r in 0..nv {
                qrows[r] = dt * vrows[r];
            }
            if c < nv {
                qrows[c] += 1.0;
            }
            if floating {
                let mut base = [0.0; 6];
                for (r, b) in base.iter_mut().enumerate() {
                    for k in 0..6 {
                        *b += sd.int_w[(r, k)] * dt * vrows[root + k];
                    }
                    if (root..root + 6).contains(&c) {
                        *b += sd.int_q[(r, c - root)];
                    }
                }
                qrows[root..root + 6].copy_from_slice(&base);
            }
        }
        Ok(())
    }
}

/// `∂(depth, normal, point)` of a terrain hit w.r.t. the probe centre (world).
#[derive(Clone, Copy, Debug)]
struct ProbePartials {
    depth: Vector3<f64>,
    normal: Matrix3<f64>,
    point: Matrix3<f64>,
}

/// The contact's generalised-force vector `y` and its partials w.r.t. depth, normal and point
/// velocity (at fixed `ξ = J x`), with `W = ∂y/∂ξ`.
#[derive(Clone, Copy, Debug)]
struct LawPartials {
    y: Vector3<f64>,
    d_depth: Vector3<f64>,
    d_normal: Matrix3<f64>,
    d_vel: Matrix3<f64>,
    w: Matrix3<f64>,
    /// Partials of the normal force `f_n` w.r.t. depth, normal and point velocity.
    fn_depth: f64,
    fn_normal: Vector3<f64>,
    fn_vel: Vector3<f64>,
}

/// `y = −f` (semi-implicit) or `W ξ − f + dt·K vel` (implicit) by one 7-direction dual pass.
fn contact_law_partials(
    cs: &ContactSettings,
    c: &Contact<f64>,
    vel: &Vector3<f64>,
    xi: &Vector3<f64>,
    dt: f64,
    implicit: bool,
) -> LawPartials {
    let seed = |x: f64, k: usize| {
        let mut e = nalgebra::SVector::<f64, 7>::zeros();
        e[k] = 1.0;
        D7::new(x, Derivative::some(e))
    };
    let depth = seed(c.depth, 0);
    let n = Vector3::new(
        seed(c.normal.x, 1),
        seed(c.normal.y, 2),
        seed(c.normal.z, 3),
    );
    let vd = Vector3::new(seed(vel.x, 4), seed(vel.y, 5), seed(vel.z, 6));
    let cf = contact_force(cs, depth, &n, &vd);
    let (dt_d, xi_d) = (D7::from_re(dt), xi.map(D7::from_re));
    let (y, w) = if implicit {
        let w = cf.damping * dt_d + cf.stiffness * (dt_d * dt_d);
        (
            mat_vec(&w, &xi_d) - cf.force + mat_vec(&cf.stiffness, &vd) * dt_d,
            w.map(|e| e.re),
        )
    } else {
        (-cf.force, Matrix3::zeros())
    };
    let g = |e: D7| e.eps.unwrap_generic(Const::<7>, U1);
    let rows: [nalgebra::SVector<f64, 7>; 3] = [g(y.x), g(y.y), g(y.z)];
    let m = |c0: usize| Matrix3::from_fn(|r, k| rows[r][c0 + k]);
    let gn = g(cf.normal_force);
    LawPartials {
        fn_depth: gn[0],
        fn_normal: Vector3::new(gn[1], gn[2], gn[3]),
        fn_vel: Vector3::new(gn[4], gn[5], gn[6]),
        y: y.map(|e| e.re),
        d_depth: Vector3::new(rows[0][0], rows[1][0], rows[2][0]),
        d_normal: m(1),
        d_vel: m(4),
        w,
    }
}

/// `∂x/∂(q, v, u) = −(∂Φ/∂x)⁻¹ ∂Φ/∂(q, v, u)`, in place in `sd.rhs`: with `∂Φ/∂x = LLᵀ`
/// and `W = L⁻¹`, two dense products `X = −Wᵀ(WΦ)` (blocked gemm; no explicit inverse).
fn solve_for_x(sd: &mut StepDerivatives) {
    // the factorisation reads the lower triangle only
    cholesky(&sd.solve, &mut sd.chol);
    lower_inverse(&sd.chol, &mut sd.chol_inv);
    sd.chol_inv.transpose_to(&mut sd.inv);
    sd.phi.gemm(1.0, &sd.chol_inv, &sd.rhs, 0.0);
    sd.rhs.gemm(-1.0, &sd.inv, &sd.phi, 0.0);
}

/// Free-flyer blocks of `∂(q ⊕ w)/∂q` and `∂(q ⊕ w)/∂w` (tangent coordinates at `q ⊕ w`,
/// `w = dt·v⁺`): `∂/∂q = Ad(exp(w))⁻¹ = [Rᵀ, −Rᵀ[p]×; 0, Rᵀ]` with `exp(w) = (R, p)`, and
/// `∂/∂w` (the right Jacobian of the SE(3) exponential) by one 6-direction dual pass of
/// `integrate` and `difference` on the root body alone.
fn integration_jacobians(sd: &mut StepDerivatives, dt: f64) -> Result<(), SimError> {
    let md = &sd.dual_model;
    let (iq, iv) = (sd.root_q, sd.root_v);
    // exp(w) from the identity pose
    for i in 0..7 {
        sd.dq_0[i] = D6::from_re(if i == 6 { 1.0 } else { 0.0 });
    }
    for i in 0..6 {
        let w = dt * (sd.v0[iv + i] + dt * sd.x[iv + i]);
        let mut e = nalgebra::SVector::<f64, 6>::zeros();
        e[i] = 1.0;
        sd.dv_dual[i] = D6::new(w, Derivative::some(e));
    }
    integrate(md, &sd.dq_0, &sd.dv_dual, D6::from_re(1.0), &mut sd.dq_a)?;
    let re = |k: usize| sd.dq_a[k].re;
    let r = lunar_dynamics::joint::quat_to_matrix(re(3), re(4), re(5), re(6));
    let p = Vector3::new(re(0), re(1), re(2));
    let rt = r.transpose();
    let rtp = -rt * lunar_dynamics::spatial::skew(&p);
    sd.int_q.fill(0.0);
    for a in 0..3 {
        for b in 0..3 {
            sd.int_q[(a, b)] = rt[(a, b)];
            sd.int_q[(3 + a, 3 + b)] = rt[(a, b)];
            sd.int_q[(a, 3 + b)] = rtp[(a, b)];
        }
    }
    // ∂/∂w: q ⊕ (w + δw) against q ⊕ w
    for i in 0..7 {
        sd.dq_0[i] = D6::from_re(sd.q0[iq + i]);
    }
    integrate(md, &sd.dq_0, &sd.dv_dual, D6::from_re(1.0), &mut sd.dq_b)?;
    for (a, b) in sd.dq_1.iter_mut().zip(&sd.dq_b) {
        *a = D6::from_re(b.re);
    }
    difference(md, &sd.dq_1, &sd.dq_b, &mut sd.d_out)?;
    for r in 0..6 {
        let g = sd.d_out[r].eps.unwrap_generic(Const::<6>, U1);
        for k in 0..6 {
            sd.int_w[(r, k)] = g[k];
        }
    }
    Ok(())
}

/// The root body of `model` alone (a free flyer, nq 7, nv 6), in the dual scalar.
fn root_model(model: &Model<f64>) -> Model<D6> {
    let mut m = model.clone();
    m.bodies.truncate(1);
    m.bodies[0].idx_q = 0;
    m.bodies[0].idx_v = 0;
    m.frames.clear();
    m.joint_names.clear();
    m.nq = 7;
    m.nv = 6;
    m.cast()
}
