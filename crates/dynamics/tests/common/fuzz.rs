//! The URDF fuzz corpus: seeded mutations (`lunar_model::mutate_urdf`) of valid documents,
//! each loaded under `catch_unwind`. A case passes when the loader either returns an error
//! whose message names a culprit (a link or joint the mutation touched; XML-level parse errors
//! are counted apart, their message is urdf-rs'; a zero-pivot error names the joint whose pivot
//! vanishes, which may be an ancestor of the mutated link: counted apart too), or a model whose
//! dynamics satisfy
//! `M·ABA + nle = τ` and `RNEA(ABA) = τ` at two random states. Shared by the test
//! `fuzz_urdf.rs` (10⁴ cases) and the example `fuzz_urdf` (10⁶ cases).
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};

use lunar_dynamics::{Data, aba, crba, nonlinear_effects, random_configuration, rnea};
use lunar_model::{
    BaseKind, Model, ModelError, MutationKind, RandomTreeOptions, mutate_urdf, random_tree_urdf,
};
use nalgebra::DVector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Relative tolerance of the identities, against `‖τ‖ + ‖M‖‖q̈‖ + ‖nle‖`.
pub const IDENTITY_TOL: f64 = 1e-8;

/// Tallies of a corpus run.
#[derive(Clone, Debug, Default)]
pub struct Tally {
    /// Cases run.
    pub cases: usize,
    /// Mutants that loaded and passed the identities.
    pub accepted: usize,
    /// Rejections by error variant.
    pub errors: BTreeMap<String, usize>,
    /// Cases by mutation kind.
    pub kinds: BTreeMap<String, usize>,
    /// Zero-pivot rejections naming a joint other than the mutated elements (an ancestor).
    pub zero_pivot_elsewhere: usize,
    /// Panics (must be 0).
    pub panics: usize,
    /// Failures: (case, description) — an error not naming its culprit, or an accepted model
    /// failing the identities (must be empty).
    pub failures: Vec<(usize, String)>,
}

/// The valid seed documents: the A1 and arm7 assets, the humanoid tree and three pybullet_data
/// robots from the fixtures, and random trees.
pub fn seeds() -> Vec<(String, BaseKind)> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let mut out: Vec<(String, BaseKind)> = [
        ("assets/a1/a1.urdf", BaseKind::Floating),
        ("assets/arm7/arm7.urdf", BaseKind::Fixed),
        ("tests/fixtures/urdf/humanoid_tree.urdf", BaseKind::Floating),
        (
            "tests/fixtures/urdf/pybullet_data/panda.urdf",
            BaseKind::Fixed,
        ),
        (
            "tests/fixtures/urdf/pybullet_data/cartpole.urdf",
            BaseKind::Fixed,
        ),
        (
            "tests/fixtures/urdf/pybullet_data/r2d2.urdf",
            BaseKind::Floating,
        ),
    ]
    .iter()
    .map(|(p, b)| {
        let path = format!("{root}/{p}");
        let xml = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        (xml, *b)
    })
    .collect();
    for seed in 0..4 {
        let base = if seed % 2 == 0 {
            BaseKind::Floating
        } else {
            BaseKind::Fixed
        };
        out.push((
            random_tree_urdf(seed, 6 + 3 * seed as usize, &RandomTreeOptions::default()),
            base,
        ));
    }
    out
}

/// The variant name of an error (`"UnknownLink"`, ...).
fn variant(e: &ModelError) -> String {
    let d = format!("{e:?}");
    d.split(|c: char| !c.is_alphanumeric())
        .next()
        .unwrap_or("")
        .to_string()
}

/// `M·q̈ + nle = τ` and `RNEA(q̈) = τ` at two random states, or what failed.
fn identities(model: &Model<f64>, rng: &mut ChaCha8Rng) -> Result<(), String> {
    let mut data = Data::new(model);
    let mut q = vec![0.0; model.nq];
    for _ in 0..2 {
        random_configuration(model, rng, &mut q).map_err(|e| e.to_string())?;
        let v: Vec<f64> = (0..model.nv).map(|_| rng.random_range(-1.0..1.0)).collect();
        let tau: Vec<f64> = (0..model.nv).map(|_| rng.random_range(-1.0..1.0)).collect();
        let qdd = aba(model, &mut data, &q, &v, &tau, &[])
            .map_err(|e| e.to_string())?
            .clone();
        let m = crba(model, &mut data, &q)
            .map_err(|e| e.to_string())?
            .clone();
        let nle = nonlinear_effects(model, &mut data, &q, &v)
            .map_err(|e| e.to_string())?
            .clone();
        let t = DVector::from_column_slice(&tau);
        let scale = t.norm() + m.norm() * qdd.norm() + nle.norm();
        let r1 = (&m * &qdd + &nle - &t).norm();
        let r2 =
            (rnea(model, &mut data, &q, &v, qdd.as_slice(), &[]).map_err(|e| e.to_string())? - &t)
                .norm();
        if !(r1 <= IDENTITY_TOL * scale && r2 <= IDENTITY_TOL * scale) {
            return Err(format!(
                "identities fail: |M qdd + nle - tau| = {r1:e}, |RNEA(qdd) - tau| = {r2:e}, scale {scale:e}"
            ));
        }
    }
    Ok(())
}

/// Runs `n` cases (mutants; draws that find nothing to mutate are skipped) from draw `first`
/// on, with master seed `seed`.
pub fn run(seed: u64, first: usize, n: usize) -> Tally {
    let docs = seeds();
    let mut tally = Tally::default();
    let mut next = first;
    while tally.cases < n {
        let case = next;
        next += 1;
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ (case as u64).wrapping_mul(0x9E37_79B9));
        let (xml, base) = &docs[case % docs.len()];
        let mut m = match mutate_urdf(xml, &mut rng) {
            Some(m) => m,
            None => continue,
        };
        // a quarter of the cases stack a second mutation
        if rng.random_bool(0.25)
            && let Some(m2) = mutate_urdf(&m.xml, &mut rng)
        {
            m.culprits.extend(m2.culprits);
            m.xml = m2.xml;
        }
        tally.cases += 1;
        *tally.kinds.entry(format!("{:?}", m.kind)).or_default() += 1;
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            match Model::from_urdf_str(&m.xml, *base) {
                Err(e) => Err(e),
                Ok(l) => Ok(identities(&l.model, &mut rng)),
            }
        }));
        match outcome {
            Err(_) => tally.panics += 1,
            Ok(Ok(Ok(()))) => tally.accepted += 1,
            Ok(Ok(Err(why))) => tally.failures.push((case, why)),
            Ok(Err(e)) => {
                let msg = e.to_string();
                let named = matches!(e, ModelError::Parse { .. })
                    || m.culprits.iter().any(|c| msg.contains(&format!("`{c}`")));
                *tally.errors.entry(variant(&e)).or_default() += 1;
                if !named && matches!(e, ModelError::ZeroJointInertia { .. }) {
                    tally.zero_pivot_elsewhere += 1;
                } else if !named {
                    tally.failures.push((
                        case,
                        format!("{:?}: `{msg}` names none of {:?}", m.kind, m.culprits),
                    ));
                }
            }
        }
    }
    tally
}

/// Every mutation kind occurs in a run of `n ≥ 100` cases.
pub fn all_kinds_seen(t: &Tally) -> bool {
    MutationKind::ALL
        .iter()
        .all(|k| t.kinds.contains_key(&format!("{k:?}")))
}
