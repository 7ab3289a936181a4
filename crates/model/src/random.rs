//! Random but valid URDF trees, for property tests of the dynamics (e.g. ABA vs CRBA).
//!
//! Deterministic: the same `(seed, n_links, opts)` always gives the same document (ChaCha8).
//! Numbers are printed with Rust's shortest round-trip `f64` formatting, so the loaded model
//! reproduces the generated values exactly.

use std::fmt::Write as _;

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Knobs for [`random_tree_urdf`]; `Default` gives a mixed tree suitable for dynamics tests.
#[derive(Clone, Debug, PartialEq)]
pub struct RandomTreeOptions {
    /// Probability that a joint is `fixed` (its child is merged into the parent body).
    pub fixed_prob: f64,
    /// Probability that a movable joint is `prismatic`.
    pub prismatic_prob: f64,
    /// Probability that a movable, non-prismatic joint is `continuous` (else `revolute`).
    pub continuous_prob: f64,
    /// Probability that a new link hangs off the previous link (a chain) rather than a uniformly
    /// random earlier link (a branch).
    pub chain_prob: f64,
    /// Probability that an axis is a coordinate axis (x, y or z, possibly negated) rather than a
    /// random direction.
    pub aligned_axis_prob: f64,
    /// Probability that a fixed-joint child link is massless (no `<inertial>`).
    pub massless_fixed_prob: f64,
    /// Probability that a link gets a collision primitive.
    pub collision_prob: f64,
    /// Maximum |component| of joint origin translations (m).
    pub max_offset: f64,
    /// Emit the `<joint>` elements in shuffled order, so that coordinate order (URDF joint
    /// order) differs from body order (depth-first).
    pub shuffle_joints: bool,
}

impl Default for RandomTreeOptions {
    fn default() -> Self {
        Self {
            fixed_prob: 0.15,
            prismatic_prob: 0.2,
            continuous_prob: 0.25,
            chain_prob: 0.5,
            aligned_axis_prob: 0.3,
            massless_fixed_prob: 0.3,
            collision_prob: 0.5,
            max_offset: 0.3,
            shuffle_joints: true,
        }
    }
}

fn sym(rng: &mut ChaCha8Rng, a: f64) -> f64 {
    rng.random_range(-a..=a)
}

fn vec3(v: Vector3<f64>) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

fn random_vec(rng: &mut ChaCha8Rng, a: f64) -> Vector3<f64> {
    Vector3::new(sym(rng, a), sym(rng, a), sym(rng, a))
}

fn random_rpy(rng: &mut ChaCha8Rng) -> Vector3<f64> {
    use std::f64::consts::PI;
    Vector3::new(sym(rng, PI), sym(rng, PI / 2.0), sym(rng, PI))
}

/// A random direction, not normalised (length 0.5–2): the loader must normalise it.
fn random_axis(rng: &mut ChaCha8Rng, aligned_prob: f64) -> Vector3<f64> {
    let dir = if rng.random_bool(aligned_prob.clamp(0.0, 1.0)) {
        let mut v = Vector3::zeros();
        v[rng.random_range(0..3)] = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
        v
    } else {
        loop {
            let v = random_vec(rng, 1.0);
            let n2 = v.norm_squared();
            if n2 > 0.01 && n2 <= 1.0 {
                break v / n2.sqrt();
            }
        }
    };
    dir * rng.random_range(0.5..2.0)
}

fn inertial(out: &mut String, rng: &mut ChaCha8Rng) {
    // Principal moments of a solid box of random size: SPD and satisfying the triangle inequality.
    let m: f64 = rng.random_range(0.1..3.0);
    let (a, b, c): (f64, f64, f64) = (
        rng.random_range(0.02..0.4),
        rng.random_range(0.02..0.4),
        rng.random_range(0.02..0.4),
    );
    let ixx = m / 12.0 * (b * b + c * c);
    let iyy = m / 12.0 * (a * a + c * c);
    let izz = m / 12.0 * (a * a + b * b);
    let com = random_vec(rng, 0.1);
    let rpy = random_rpy(rng);
    let _ = writeln!(
        out,
        "    <inertial>\n      <origin xyz=\"{}\" rpy=\"{}\"/>\n      <mass value=\"{m}\"/>\n      \
         <inertia ixx=\"{ixx}\" ixy=\"0\" ixz=\"0\" iyy=\"{iyy}\" iyz=\"0\" izz=\"{izz}\"/>\n    </inertial>",
        vec3(com),
        vec3(rpy)
    );
}

fn collision(out: &mut String, rng: &mut ChaCha8Rng) {
    let r = rng.random_range(0.01..0.1);
    let l = rng.random_range(0.02..0.3);
    let geometry = match rng.random_range(0..4) {
        0 => format!("<sphere radius=\"{r}\"/>"),
        1 => format!(
            "<box size=\"{} {} {}\"/>",
            rng.random_range(0.02..0.3),
            rng.random_range(0.02..0.3),
            rng.random_range(0.02..0.3)
        ),
        2 => format!("<cylinder radius=\"{r}\" length=\"{l}\"/>"),
        _ => format!("<capsule radius=\"{r}\" length=\"{l}\"/>"),
    };
    let xyz = random_vec(rng, 0.1);
    let rpy = random_rpy(rng);
    let _ = writeln!(
        out,
        "    <collision>\n      <origin xyz=\"{}\" rpy=\"{}\"/>\n      <geometry>{geometry}</geometry>\n    </collision>",
        vec3(xyz),
        vec3(rpy)
    );
}

/// A random, valid URDF tree of `n_links` links (`link0` is the root) joined by `joint1` ..
/// `joint{n_links-1}` (`joint{i}` carries `link{i}`).
///
/// Joint types are mixed (for `n_links ≥ 5` the first four joints are revolute, continuous,
/// prismatic and fixed, the rest drawn with `opts`' probabilities), axes random (not only
/// x/y/z) and unnormalised, origins random with rpy, inertias random SPD with random inertial
/// origins and rpy, parents random among earlier links (branching). Movable links always have
/// mass, so forward dynamics is regular. `n_links = 0` is treated as 1.
pub fn random_tree_urdf(seed: u64, n_links: usize, opts: &RandomTreeOptions) -> String {
    let n = n_links.max(1);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut links = String::new();
    let mut joints: Vec<String> = Vec::with_capacity(n - 1);
    for i in 0..n {
        // The joint carrying link i (none for the root).
        let kind = if i == 0 {
            None
        } else if n >= 5 && i <= 4 {
            Some(["revolute", "continuous", "prismatic", "fixed"][i - 1])
        } else if rng.random_bool(opts.fixed_prob.clamp(0.0, 1.0)) {
            Some("fixed")
        } else if rng.random_bool(opts.prismatic_prob.clamp(0.0, 1.0)) {
            Some("prismatic")
        } else if rng.random_bool(opts.continuous_prob.clamp(0.0, 1.0)) {
            Some("continuous")
        } else {
            Some("revolute")
        };

        let _ = writeln!(links, "  <link name=\"link{i}\">");
        let massless =
            kind == Some("fixed") && rng.random_bool(opts.massless_fixed_prob.clamp(0.0, 1.0));
        if !massless {
            inertial(&mut links, &mut rng);
        }
        if rng.random_bool(opts.collision_prob.clamp(0.0, 1.0)) {
            collision(&mut links, &mut rng);
        }
        let _ = writeln!(links, "  </link>");

        let Some(kind) = kind else { continue };
        let parent = if rng.random_bool(opts.chain_prob.clamp(0.0, 1.0)) {
            i - 1
        } else {
            rng.random_range(0..i)
        };
        let xyz = random_vec(&mut rng, opts.max_offset.abs());
        let rpy = random_rpy(&mut rng);
        let mut j = format!(
            "  <joint name=\"joint{i}\" type=\"{kind}\">\n    <origin xyz=\"{}\" rpy=\"{}\"/>\n    \
             <parent link=\"link{parent}\"/>\n    <child link=\"link{i}\"/>\n",
            vec3(xyz),
            vec3(rpy)
        );
        if kind != "fixed" {
            let axis = random_axis(&mut rng, opts.aligned_axis_prob);
            let _ = writeln!(j, "    <axis xyz=\"{}\"/>", vec3(axis));
            let (lo, hi) = if kind == "prismatic" {
                (rng.random_range(-0.5..-0.01), rng.random_range(0.01..0.5))
            } else {
                (rng.random_range(-3.0..-0.1), rng.random_range(0.1..3.0))
            };
            let effort = rng.random_range(1.0..100.0);
            let velocity = rng.random_range(1.0..30.0);
            let _ = writeln!(
                j,
                "    <limit lower=\"{lo}\" upper=\"{hi}\" effort=\"{effort}\" velocity=\"{velocity}\"/>"
            );
            if rng.random_bool(0.5) {
                let _ = writeln!(
                    j,
                    "    <dynamics damping=\"{}\" friction=\"{}\"/>",
                    rng.random_range(0.0..0.1),
                    rng.random_range(0.0..0.1)
                );
            }
        }
        j.push_str("  </joint>\n");
        joints.push(j);
    }
    if opts.shuffle_joints {
        // Fisher–Yates with the same generator.
        for k in (1..joints.len()).rev() {
            joints.swap(k, rng.random_range(0..=k));
        }
    }
    let mut out = format!(
        "<?xml version=\"1.0\"?>\n<!-- random_tree_urdf(seed {seed}, {n} links) -->\n<robot name=\"random_tree_{seed}\">\n"
    );
    out.push_str(&links);
    for j in &joints {
        out.push_str(j);
    }
    out.push_str("</robot>\n");
    out
}
