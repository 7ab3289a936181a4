//! `policy.safetensors`: write → read gives bit-identical actors and deterministic actions (v1
//! and v2, one and two tasks), the same actors give the same bytes, the tensors are PyTorch's
//! `[out, in]` row-major layout, and every kind of bad file or bad write is refused with an
//! error naming the tensor or metadata key at fault.

use lunar_rl::nn::Mlp;
use lunar_rl::{
    Agent, Algo, POLICY_FILE, PendulumTasks, PolicyMeta, RlError, Rng, TrainConfig, load_policy,
    load_policy_safetensors, read_policy, write_agents, write_policy,
};
use safetensors::tensor::TensorView;
use safetensors::{Dtype, SafeTensors};
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

const OBS: usize = 7;
const ACT: usize = 3;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lunar-rl-policy-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn config(algo: Algo) -> TrainConfig {
    TrainConfig {
        algo,
        task: "both".into(),
        hidden: vec![16, 8],
        log_std_min: -5.0,
        log_std_max: 1.5,
        ..TrainConfig::default()
    }
}

fn agents(cfg: &TrainConfig, tasks: usize, seed: u64) -> Vec<Agent> {
    let mut rng = Rng::new(seed);
    (0..tasks)
        .map(|_| Agent::new(cfg, OBS, ACT, &mut rng).unwrap())
        .collect()
}

fn meta(cfg: &TrainConfig, tasks: usize) -> PolicyMeta<'_> {
    PolicyMeta {
        config: cfg,
        task_names: (0..tasks).map(|k| format!("task-{k}")).collect(),
        trained_steps: 12_345,
        task_steps: None,
    }
}

/// Deterministic actions of every agent on `n` random observations, as bits.
fn action_bits(agents: &mut [Agent], n: usize) -> Vec<u32> {
    let mut obs_rng = Rng::new(99);
    let (o, a) = (agents[0].obs_dim(), agents[0].act_dim());
    let (mut obs, mut act) = (vec![0.0f32; o], vec![0.0f32; a]);
    let mut bits = Vec::new();
    for _ in 0..n {
        obs_rng.fill_normal(&mut obs);
        obs.iter_mut().for_each(|x| *x *= 3.0);
        for ag in agents.iter_mut() {
            ag.act(&obs, &mut Rng::new(0), true, &mut act);
            bits.extend(act.iter().map(|a| a.to_bits()));
        }
    }
    bits
}

#[test]
fn round_trip_gives_bit_identical_actors_and_actions() {
    for algo in [Algo::V1, Algo::V2] {
        for tasks in [1, 2] {
            let dir = tmp(&format!("rt-{algo:?}-{tasks}"));
            let cfg = config(algo);
            let mut original = agents(&cfg, tasks, 3);
            write_agents(&dir.join(POLICY_FILE), &original, &meta(&cfg, tasks)).unwrap();
            let file = read_policy(&dir.join(POLICY_FILE)).unwrap();
            assert_eq!(file.config, cfg);
            assert_eq!(file.trained_steps, 12_345);
            assert_eq!(file.task_names, meta(&cfg, tasks).task_names);
            assert_eq!((file.obs_dim(), file.act_dim()), (OBS, ACT));
            for (a, m) in original.iter().zip(&file.actors) {
                assert_eq!(a.actor(), m, "{algo:?}, {tasks} tasks");
            }
            let (config, mut loaded, steps) = load_policy_safetensors(&dir).unwrap();
            assert_eq!((config, steps), (cfg, 12_345));
            let want = action_bits(&mut original, 200);
            assert_eq!(
                action_bits(&mut loaded, 200),
                want,
                "{algo:?}, {tasks} tasks"
            );
        }
    }
}

#[test]
fn task_steps_round_trip_and_default_to_trained_steps() {
    let dir = tmp("steps");
    let cfg = config(Algo::V1);
    let ag = agents(&cfg, 2, 4);
    let path = dir.join(POLICY_FILE);
    write_agents(&path, &ag, &meta(&cfg, 2)).unwrap();
    assert_eq!(read_policy(&path).unwrap().task_steps, vec![12_345; 2]);
    let per_task = PolicyMeta {
        task_steps: Some(vec![5000, 12_345]),
        ..meta(&cfg, 2)
    };
    write_agents(&path, &ag, &per_task).unwrap();
    let file = read_policy(&path).unwrap();
    assert_eq!(
        (file.trained_steps, file.task_steps),
        (12_345, vec![5000, 12_345])
    );
}

#[test]
fn same_actors_give_the_same_bytes() {
    let dir = tmp("bytes");
    let cfg = config(Algo::V1);
    let ag = agents(&cfg, 2, 5);
    let (a, b) = (dir.join("a.safetensors"), dir.join("b.safetensors"));
    write_agents(&a, &ag, &meta(&cfg, 2)).unwrap();
    write_agents(&b, &ag, &meta(&cfg, 2)).unwrap();
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    let other = agents(&cfg, 2, 6);
    write_agents(&b, &other, &meta(&cfg, 2)).unwrap();
    assert_ne!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

/// The weight tensor is PyTorch's `[out, in]`, row-major: element (i, j) multiplies input j
/// into output i, checked against a hand-computed forward pass of the file's tensors.
#[test]
fn tensors_follow_pytorch_layout() {
    let dir = tmp("layout");
    let cfg = config(Algo::V1);
    let ag = agents(&cfg, 1, 8);
    let path = dir.join(POLICY_FILE);
    write_agents(&path, &ag, &meta(&cfg, 1)).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let st = SafeTensors::deserialize(&bytes).unwrap();
    let tensor = |name: &str| -> (Vec<usize>, Vec<f32>) {
        let t = st.tensor(name).unwrap();
        assert_eq!(t.dtype(), Dtype::F32);
        let v = t.data().chunks_exact(4);
        (
            t.shape().to_vec(),
            v.map(|c| f32::from_le_bytes(c.try_into().unwrap()))
                .collect(),
        )
    };
    let obs: Vec<f32> = (0..OBS).map(|i| 0.3 * i as f32 - 1.0).collect();
    let mut x: Vec<f64> = obs.iter().map(|&v| v as f64).collect();
    for (l, relu) in [(0, true), (2, true), (4, false)] {
        let (shape, w) = tensor(&format!("task0.{l}.weight"));
        let (bshape, b) = tensor(&format!("task0.{l}.bias"));
        let (rows, cols) = (shape[0], shape[1]);
        assert_eq!((cols, bshape), (x.len(), vec![rows]));
        x = (0..rows)
            .map(|i| {
                let y = b[i] as f64
                    + (0..cols)
                        .map(|j| w[i * cols + j] as f64 * x[j])
                        .sum::<f64>();
                if relu { y.max(0.0) } else { y }
            })
            .collect();
    }
    assert_eq!(x.len(), 2 * ACT);
    let mut ours = ag;
    let mut act = [0.0f32; ACT];
    ours[0].act(&obs, &mut Rng::new(0), true, &mut act);
    for j in 0..ACT {
        assert!(
            (x[j].tanh() - act[j] as f64).abs() < 1e-6,
            "{j}: {} vs {}",
            x[j].tanh(),
            act[j]
        );
    }
}

/// The path the trainer and `eval` take: a trained run's agents (from `checkpoint.bin`)
/// written as `policy.safetensors` act exactly as the checkpoint's, and the config (with an
/// `[env]` table and main points) comes back equal.
#[test]
fn trained_run_written_and_read_back_acts_as_its_checkpoint() {
    let dir = tmp("trained");
    let mut env = toml::Table::new();
    env.insert("action_bound".into(), toml::Value::Float(0.07));
    let cfg = TrainConfig {
        total_steps: 400,
        learning_starts: 200,
        hidden: vec![32, 32],
        batch_size: 32,
        buffer_size: 1000,
        eval_every: 0,
        checkpoint_every: 0,
        main_points: Some("assets/mptg/some points.toml".into()),
        env: Some(env),
        ..TrainConfig::default()
    };
    lunar_rl::train(&cfg, &PendulumTasks::single(), &dir, false, &mut |_| {}).unwrap();
    let mut policy = load_policy(&dir).unwrap();
    let meta = PolicyMeta {
        config: &policy.config,
        task_names: vec!["pendulum".into()],
        trained_steps: policy.trained_steps,
        task_steps: None,
    };
    let sac: Vec<Agent> = policy
        .actors
        .iter()
        .map(|a| match a {
            lunar_rl::TaskPolicy::Sac(x) => x.clone(),
            lunar_rl::TaskPolicy::Ppo(_) => panic!("a SAC run"),
        })
        .collect();
    write_agents(&dir.join(POLICY_FILE), &sac, &meta).unwrap();
    let (config, mut agents, steps) = load_policy_safetensors(&dir).unwrap();
    assert_eq!((&config, steps), (&cfg, 400));
    let (obs, mut a, mut b) = ([0.3f32, -0.8, 1.7], [0.0f32], [0.0f32]);
    policy.act(0, &obs, &mut a);
    agents[0].act(&obs, &mut Rng::new(0), true, &mut b);
    assert!(a[0].abs() > 0.0);
    assert_eq!(a[0].to_bits(), b[0].to_bits());
    let mut ours = sac;
    assert_eq!(action_bits(&mut agents, 100), action_bits(&mut ours, 100));
}

/// The jump tasks' two 2×256 actors take well under a megabyte (the checkpoint with the
/// replay buffer: tens of MB).
#[test]
fn jump_sized_policy_file_is_small() {
    let dir = tmp("size");
    let cfg = TrainConfig::default();
    let mut rng = Rng::new(1);
    let two: Vec<Agent> = (0..2)
        .map(|_| Agent::new(&cfg, lunar_env::OBS_DIM, lunar_env::ACT_DIM, &mut rng).unwrap())
        .collect();
    write_agents(&dir.join(POLICY_FILE), &two, &meta(&cfg, 2)).unwrap();
    let len = std::fs::metadata(dir.join(POLICY_FILE)).unwrap().len();
    let params = two[0].actor().num_params() as u64;
    assert_eq!(params, 53 * 256 + 256 + 256 * 256 + 256 + 256 * 24 + 24);
    assert!(
        len > 2 * 4 * params && len < 2 * 4 * params + 8192,
        "{len} bytes"
    );
}

// ---------- bad input ----------

type Tensors = BTreeMap<String, (Dtype, Vec<usize>, Vec<u8>)>;

/// A valid two-task file, its tensors and metadata handed to `edit`, written to `name`.
fn edited(name: &str, edit: impl FnOnce(&mut Tensors, &mut HashMap<String, String>)) -> PathBuf {
    let dir = tmp(name);
    let cfg = config(Algo::V1);
    let good = dir.join("good.safetensors");
    write_agents(&good, &agents(&cfg, 2, 1), &meta(&cfg, 2)).unwrap();
    let bytes = std::fs::read(&good).unwrap();
    let st = SafeTensors::deserialize(&bytes).unwrap();
    let mut tensors: Tensors = st
        .tensors()
        .into_iter()
        .map(|(n, t)| (n, (t.dtype(), t.shape().to_vec(), t.data().to_vec())))
        .collect();
    let (_, header) = SafeTensors::read_metadata(&bytes).unwrap();
    let mut md = header.metadata().clone().unwrap();
    edit(&mut tensors, &mut md);
    let views: Vec<(String, TensorView)> = tensors
        .iter()
        .map(|(n, (d, s, b))| (n.clone(), TensorView::new(*d, s.clone(), b).unwrap()))
        .collect();
    let md = if md.is_empty() { None } else { Some(md) };
    let out = dir.join(POLICY_FILE);
    std::fs::write(&out, safetensors::serialize(views, md).unwrap()).unwrap();
    out
}

/// The culprit and reason of a policy-file error.
fn culprit(r: Result<impl std::fmt::Debug, RlError>) -> (String, String) {
    match r {
        Err(RlError::PolicyFile {
            culprit, reason, ..
        }) => (culprit, reason),
        other => panic!("expected a policy-file error, got {other:?}"),
    }
}

fn assert_culprit(path: &Path, want: &str, reason_has: &str) {
    let r = read_policy(path);
    let msg = r.as_ref().err().map(|e| e.to_string()).unwrap_or_default();
    let (c, reason) = culprit(r);
    assert_eq!(c, want, "{msg}");
    assert!(reason.contains(reason_has), "{msg}");
    assert!(msg.contains(want), "the message names the culprit: {msg}");
}

#[test]
fn missing_tensor_is_named() {
    let p = edited("missing", |t, _| {
        t.remove("task1.2.bias");
    });
    assert_culprit(&p, "task1.2.bias", "missing tensor");
}

#[test]
fn unexpected_tensor_is_named() {
    let p = edited("extra", |t, _| {
        let v = t["task0.0.bias"].clone();
        t.insert("task2.0.bias".into(), v);
    });
    assert_culprit(&p, "task2.0.bias", "unexpected tensor");
}

#[test]
fn wrong_shape_is_named() {
    // The transposed shape holds the same number of values: only the shape check catches it.
    let p = edited("shape", |t, _| {
        let e = t.get_mut("task1.0.weight").unwrap();
        e.1 = vec![e.1[1], e.1[0]];
    });
    assert_culprit(&p, "task1.0.weight", "shape [7, 16], expected [16, 7]");
}

#[test]
fn wrong_dtype_is_named() {
    let p = edited("dtype", |t, _| {
        let e = t.get_mut("task0.4.bias").unwrap();
        let f64s: Vec<u8> =
            e.2.chunks_exact(4)
                .flat_map(|c| (f32::from_le_bytes(c.try_into().unwrap()) as f64).to_le_bytes())
                .collect();
        *e = (Dtype::F64, e.1.clone(), f64s);
    });
    assert_culprit(&p, "task0.4.bias", "dtype F64");
}

#[test]
fn non_finite_weight_is_named() {
    let p = edited("nan", |t, _| {
        let e = t.get_mut("task1.4.weight").unwrap();
        e.2[8..12].copy_from_slice(&f32::NAN.to_le_bytes());
    });
    assert_culprit(&p, "task1.4.weight", "element 2 is NaN");
}

#[test]
fn obs_dim_disagreeing_with_the_tensors_names_the_tensor() {
    let p = edited("obsdim", |_, m| {
        m.insert("obs_dim".into(), "8".into());
    });
    assert_culprit(&p, "task0.0.weight", "expected [16, 8]");
}

#[test]
fn bad_metadata_values_are_named() {
    let cases: [(&str, &str, &str); 17] = [
        ("format", "safetensors", "expected \"lunar-leap-policy\""),
        ("format_version", "2", "expected \"1\""),
        ("activation", "tanh", "expected \"relu\""),
        ("output_layout", "log_std,mu", "expected \"mu,log_std\""),
        ("action_squash", "none", "expected \"tanh\""),
        ("obs_dim", "seven", "invalid digit"),
        ("act_dim", "0", "must be > 0"),
        ("tasks", "plane", "\"plane\""),
        ("tasks", "[]", "no task"),
        ("hidden_sizes", "[16, 9]", "config_toml has [16, 8]"),
        ("log_std_min", "-20", "config_toml has -5"),
        ("trained_steps", "-1", "invalid digit"),
        ("config_toml", "hidden = 3", "cannot parse config"),
        ("config_toml", "gamma = 2.0", "gamma"),
        ("task_steps", "[100]", "1 steps for 2 tasks"),
        (
            "task_steps",
            "[100, 12346]",
            "step 12346 is after trained_steps 12345",
        ),
        ("task_steps", "100", "invalid type"),
    ];
    for (i, (key, value, reason)) in cases.into_iter().enumerate() {
        let p = edited(&format!("meta-{i}"), |_, m| {
            m.insert(key.into(), value.into());
        });
        assert_culprit(&p, key, reason);
    }
}

#[test]
fn missing_metadata_keys_are_named() {
    for key in ["obs_dim", "config_toml", "log_std_max", "trained_steps"] {
        let p = edited(&format!("nokey-{key}"), |_, m| {
            m.remove(key);
        });
        assert_culprit(&p, key, "missing from __metadata__");
    }
    let p = edited("nometa", |_, m| m.clear());
    assert_culprit(&p, "format", "missing from __metadata__");
}

#[test]
fn truncated_or_garbage_file_names_the_header() {
    let good = edited("trunc", |_, _| {});
    let bytes = std::fs::read(&good).unwrap();
    for (i, cut) in [0, 5, 8, 100, bytes.len() - 1].into_iter().enumerate() {
        let p = good.with_file_name(format!("cut{i}.safetensors"));
        std::fs::write(&p, &bytes[..cut]).unwrap();
        assert_culprit(&p, "header", "");
    }
    let p = good.with_file_name("text.safetensors");
    std::fs::write(&p, b"not a safetensors file at all").unwrap();
    assert_culprit(&p, "header", "");
}

#[test]
fn missing_file_is_an_io_error() {
    let dir = tmp("nofile");
    match load_policy_safetensors(&dir) {
        Err(RlError::Io { path, .. }) => assert!(path.ends_with(POLICY_FILE), "{path}"),
        other => panic!("expected an I/O error, got {other:?}"),
    }
}

#[test]
fn bad_writes_are_refused_and_write_nothing() {
    let dir = tmp("badwrite");
    let path = dir.join(POLICY_FILE);
    let cfg = config(Algo::V1);
    let ag = agents(&cfg, 2, 2);
    let actors: Vec<&Mlp> = ag.iter().map(Agent::actor).collect();

    let (c, _) = culprit(write_policy(&path, &actors, &meta(&cfg, 1)));
    assert_eq!(c, "tasks");
    let (c, _) = culprit(write_policy(&path, &[], &meta(&cfg, 0)));
    assert_eq!(c, "tasks");

    let other_cfg = TrainConfig {
        hidden: vec![16, 9],
        ..cfg.clone()
    };
    let (c, _) = culprit(write_policy(&path, &actors, &meta(&other_cfg, 2)));
    assert_eq!(c, "hidden_sizes");

    let mut nan = ag[1].actor().clone();
    nan.params[5] = f32::INFINITY;
    let (c, reason) = culprit(write_policy(&path, &[actors[0], &nan], &meta(&cfg, 2)));
    assert_eq!(
        (c.as_str(), reason.as_str()),
        ("task1", "parameter 5 is inf")
    );

    let other = Mlp::new(&[OBS, 16, 8, 2 * ACT + 2], &mut Rng::new(0));
    let (c, _) = culprit(write_policy(&path, &[actors[0], &other], &meta(&cfg, 2)));
    assert_eq!(c, "task1");

    let steps = |task_steps: Vec<u64>| PolicyMeta {
        task_steps: Some(task_steps),
        ..meta(&cfg, 2)
    };
    let (c, reason) = culprit(write_policy(&path, &actors, &steps(vec![1, 2, 3])));
    assert_eq!(
        (c.as_str(), reason.as_str()),
        ("task_steps", "3 steps for 2 actors")
    );
    let (c, reason) = culprit(write_policy(&path, &actors, &steps(vec![1, 20_000])));
    assert_eq!(
        (c.as_str(), reason.as_str()),
        ("task_steps", "step 20000 is after trained_steps 12345")
    );

    let odd = Mlp::new(&[OBS, 16, 8, 5], &mut Rng::new(0));
    let (c, _) = culprit(write_policy(&path, &[&odd], &meta(&cfg, 1)));
    assert_eq!(c, "act_dim");

    assert!(!path.exists(), "a refused write leaves no file");
}
