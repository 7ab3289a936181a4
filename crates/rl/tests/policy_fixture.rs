//! The committed `tests/fixtures/actor_check` run cannot drift: its `policy.safetensors` holds
//! exactly the actors regenerated from the seed, its `actions.json` the regenerated
//! observations, and our actor (read back from the file) reproduces the file's actions. The
//! same file is what `scripts/export/load_actor.py` checks PyTorch against.

#[path = "support/actor_fixture.rs"]
mod actor_fixture;

use lunar_rl::{POLICY_FILE, TrainConfig, read_policy};

/// Our actions may differ from the committed ones by rounding only (matrix kernels are chosen
/// per CPU); a changed network or layout moves them by far more.
const TOL: f32 = 1e-6;

fn committed() -> actor_fixture::ActionsFile {
    let path = actor_fixture::dir().join(actor_fixture::ACTIONS_FILE);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    serde_json::from_str(&text).unwrap()
}

#[test]
fn fixture_policy_is_the_seeded_actors() {
    let file = read_policy(&actor_fixture::dir().join(POLICY_FILE)).unwrap();
    assert_eq!(file.config, actor_fixture::config());
    assert_eq!(file.task_names, actor_fixture::TASKS);
    assert_eq!(file.actors, actor_fixture::actors());
    let cfg_path = actor_fixture::dir().join("config.toml");
    assert_eq!(
        TrainConfig::load(&cfg_path).unwrap(),
        actor_fixture::config()
    );
}

#[test]
fn fixture_actions_are_our_actors_actions() {
    let file = read_policy(&actor_fixture::dir().join(POLICY_FILE)).unwrap();
    let check = committed();
    let fresh = actor_fixture::actions_file(&file.actors, &file.config);
    assert_eq!(
        (check.obs_dim, check.act_dim),
        (fresh.obs_dim, fresh.act_dim)
    );
    assert_eq!(check.about, fresh.about);
    assert_eq!(check.tasks.len(), fresh.tasks.len());
    let mut worst = 0.0f32;
    for (k, (old, new)) in check.tasks.iter().zip(&fresh.tasks).enumerate() {
        assert_eq!(old.task, new.task);
        assert_eq!(
            old.observations, new.observations,
            "task {k}'s observations"
        );
        assert_eq!(old.actions.len(), new.actions.len());
        for (a, b) in old
            .actions
            .iter()
            .flatten()
            .zip(new.actions.iter().flatten())
        {
            worst = worst.max((a - b).abs());
        }
        // The check is not trivial: the network is neither near zero nor saturated.
        let spread = old
            .actions
            .iter()
            .flatten()
            .fold(0.0f32, |m, a| m.max(a.abs()));
        assert!(
            spread > 0.1 && spread < 0.99,
            "task {k}: max |action| {spread}"
        );
    }
    assert!(worst <= TOL, "max |ours − committed| = {worst:e}");
}
