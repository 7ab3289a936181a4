//! Compliant contact: Hunt–Crossley normal force and regularised Coulomb friction.
//!
//! For a probe penetrating a terrain feature by `δ > 0` with unit normal `n` (out of the
//! terrain) and contact-point velocity `v_c` (world):
//!
//! - normal: `f_n = max(0, k·δ + λ·δ·δ̇)`, `δ̇ = −n·v_c`. The force is zero at `δ = 0`, so it is
//!   continuous at touchdown (no impulse), never pulls (`≥ 0`), and the dissipated energy grows
//!   with impact speed like a real coefficient of restitution (Hunt & Crossley 1975).
//!   Units: `k` N/m, `λ` N·s/m².
//! - friction: `f_t = −μ·f_n·v_t/√(|v_t|² + ε²)`, `v_t = v_c − n(n·v_c)`: smooth (C∞ in `v_t`),
//!   magnitude `< μ f_n`, Coulomb for `|v_t| ≫ ε`, viscous with slope `μ f_n/ε` near sticking.
//!
//! Everything is written in the generic scalar, branching only on primal values, so dual
//! numbers differentiate through contact exactly (the `max(0, ·)` clamp is the only kink; it
//! is active only at separation with `δ̇` large and negative).
//!
//! ## Choosing the parameters
//! - **Stiffness** from an allowed static penetration `δ_s` under the robot's weight `m·g` shared
//!   by `n` contacts: `k = m·g/(n·δ_s)` ([`stiffness_for_penetration`]). A1 (12.458 kg), lunar
//!   gravity, 4 feet: the default `k = 1.0e5 N/m` gives `δ_s ≈ 0.05 mm` (Earth: 0.3 mm); it
//!   was chosen (scan 2e4…3e5) as the value reproducing PyBullet's near-rigid contact in the
//!   drop protocol (0.16 mm RMS trunk height at 0.5 m); softer contact lets the feet sink and
//!   the trunk rebound differently (2e4: 1.7 mm RMS, 5.7 mm max).
//! - **Damping** from a coefficient of restitution `e` at impact speed `v⁻`:
//!   `λ = 3·k·(1 − e)/(2·v⁻)` (Hunt–Crossley / Marhefka–Orin, accurate for `e ≳ 0.5`, a lower
//!   bound for smaller `e`) ([`hunt_crossley_damping_from_restitution`]); or from a damping ratio
//!   `ζ` of the linearised contact at `δ_s` carrying mass `m_c`: the equivalent viscous damping
//!   is `λ·δ_s`, so `λ = 2ζ·√(k·m_c)/δ_s` ([`hunt_crossley_damping_from_ratio`]).
//!   Default `λ = 1.7e5 N·s/m²` = `3k/(2·0.87 m/s)`: `e = 0` at the 0.5 m drop's impact speed,
//!   like PyBullet's inelastic contact (results change < 0.05 mm between 1e5 and 2e5).
//! - **Friction regularisation** `ε`: sliding at `|f_t| = μ f_n` is reached within a few `ε`; a
//!   foot held by a tangential load `f_t < μ f_n` creeps at ≈ `ε·f_t/(μ f_n)`. With the implicit
//!   integrator `ε` = 1 mm/s is stable at 1–5 ms.

use lunar_model::Scalar;
use nalgebra::{Matrix3, Vector3};

use crate::settings::ContactSettings;
use crate::terrain::Feature;

/// `k = weight/(n·δ_s)` (N/m): stiffness giving static penetration `δ_s` (m) when `weight` (N)
/// is shared by `n` contact points.
pub fn stiffness_for_penetration(weight: f64, n_contacts: usize, static_penetration: f64) -> f64 {
    weight / (n_contacts as f64 * static_penetration)
}

/// `λ = 3k(1 − e)/(2 v⁻)` (N·s/m²): Hunt–Crossley damping for restitution `e` at impact speed
/// `v⁻` (m/s).
pub fn hunt_crossley_damping_from_restitution(
    stiffness: f64,
    restitution: f64,
    impact_speed: f64,
) -> f64 {
    1.5 * stiffness * (1.0 - restitution) / impact_speed
}

/// `λ = 2ζ√(k·m_c)/δ_s` (N·s/m²): damping ratio `ζ` of the contact linearised at static
/// penetration `δ_s` carrying mass `m_c` (kg).
pub fn hunt_crossley_damping_from_ratio(
    stiffness: f64,
    ratio: f64,
    mass: f64,
    static_penetration: f64,
) -> f64 {
    2.0 * ratio * (stiffness * mass).sqrt() / static_penetration
}

/// The force of one contact plus its derivatives for the implicit integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactForce<T: Scalar> {
    /// Total force on the robot (world, N).
    pub force: Vector3<T>,
    /// Normal force `f_n ≥ 0` (N).
    pub normal_force: T,
    /// `K = −∂f/∂x` (world 3×3, N/m) w.r.t. a displacement of the contact point.
    pub stiffness: Matrix3<T>,
    /// Damping for the implicit integrator (world 3×3, N·s/m): the normal part of
    /// `−∂f/∂v_c` plus the secant friction slope `μ f_n/√(|v_t|²+ε²)` in the tangent plane.
    pub damping: Matrix3<T>,
}

/// Evaluates the contact law for penetration `depth`, normal `n` and point velocity `vel`.
#[inline]
pub fn contact_force<T: Scalar>(
    p: &ContactSettings,
    depth: T,
    n: &Vector3<T>,
    vel: &Vector3<T>,
) -> ContactForce<T> {
    let zero = T::zero();
    let k = T::of(p.stiffness);
    let lam = T::of(p.damping);
    let vn = n.dot(vel);
    let ddot = -vn;
    let slope = k + lam * ddot; // ∂f_n/∂δ
    let fnorm = depth * slope;
    if depth <= zero || fnorm <= zero {
        return ContactForce {
            force: Vector3::zeros(),
            normal_force: zero,
            stiffness: Matrix3::zeros(),
            damping: Matrix3::zeros(),
        };
    }
    let vt = vel - n * vn;
    let eps = T::of(p.friction_velocity);
    let s2 = vt.norm_squared() + eps * eps;
    let s = s2.sqrt();
    let mu = T::of(p.friction);
    let g = mu * fnorm / s;
    let force = n * fnorm - vt * g;
    let nn = lunar_dynamics::spatial::outer(n, n);
    // Friction enters the implicit matrix through its *secant* slope `μ f_n/s · P`
    // (P = I − n nᵀ), not the exact Jacobian `μ f_n (P/s − v_t v_tᵀ/s³)`: the exact one is ~0
    // along a fast slip, leaving saturated Coulomb friction explicit, and a light foot then
    // overshoots and reverses (`dt·μ f_n/m ≫ |v_t|`) and gains energy. With the secant the
    // step `v_t⁺ = v_t·m/(m + dt·μ f_n/s)` can stop but never reverse a slip. Both agree for
    // `|v_t| ≪ ε` (sticking).
    let damping = nn * (lam * depth) + (Matrix3::identity() - nn) * g;
    ContactForce {
        force,
        normal_force: fnorm,
        stiffness: nn * slope,
        damping,
    }
}

/// One active contact of the current step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact<T: Scalar> {
    /// Body index in the model.
    pub body: usize,
    /// Index of the collision primitive in [`crate::World::primitives`].
    pub primitive: usize,
    /// Foot index (in [`crate::World::feet`]) when the primitive is a foot.
    pub foot: Option<usize>,
    /// Terrain feature touched.
    pub feature: Feature,
    /// Contact point (world, m).
    pub point: Vector3<T>,
    /// Unit normal out of the terrain (world).
    pub normal: Vector3<T>,
    /// Force on the robot (world, N).
    pub force: Vector3<T>,
    /// Normal force (N).
    pub normal_force: T,
    /// Penetration (m).
    pub depth: T,
    pub(crate) stiffness: Matrix3<T>,
    pub(crate) damping: Matrix3<T>,
}

/// Foot contact sensor (the paper's foot sensors).
#[derive(Clone, Debug, PartialEq)]
pub struct FootState<T: Scalar> {
    /// URDF link name of the foot (e.g. `FR_toe`).
    pub link: String,
    /// Index of its primitive in [`crate::World::primitives`].
    pub primitive: usize,
    /// In contact this step (normal force > 0).
    pub in_contact: bool,
    /// Sum of normal forces on this foot (N).
    pub normal_force: T,
    /// Deepest penetration of this foot (m, 0 when not in contact).
    pub penetration: T,
}
