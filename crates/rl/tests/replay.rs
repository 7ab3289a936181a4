//! Replay ring buffer: wrap-around, seeded sampling, memory figures.

use lunar_rl::rng::Rng;
use lunar_rl::{Batch, ReplayBuffer};

fn push_numbered(buf: &mut ReplayBuffer, i: usize) {
    let o = buf.obs_dim();
    let a = buf.act_dim();
    let s: Vec<f32> = (0..o).map(|k| (i * 10 + k) as f32).collect();
    let act: Vec<f32> = (0..a).map(|k| -((i * 10 + k) as f32)).collect();
    let s2: Vec<f32> = (0..o).map(|k| (i * 10 + k) as f32 + 0.5).collect();
    buf.push(&s, &act, i as f32, &s2, i.is_multiple_of(3), (i % 2) as u32);
}

#[test]
fn ring_buffer_wraps_and_overwrites_the_oldest() {
    let mut buf = ReplayBuffer::new(2, 1, 4);
    assert!(buf.is_empty());
    for i in 0..3 {
        push_numbered(&mut buf, i);
    }
    assert_eq!((buf.len(), buf.pos()), (3, 3));
    for i in 3..6 {
        push_numbered(&mut buf, i);
    }
    // capacity 4: slots hold transitions 4, 5, 2, 3
    assert_eq!((buf.len(), buf.pos()), (4, 2));
    assert_eq!(buf.task_at(0), 0); // transition 4
    assert_eq!(buf.task_at(1), 1); // transition 5
    // every sample is one of the four stored transitions, whole and consistent
    let mut rng = Rng::new(1);
    let mut batch = Batch::new(2, 1, 64);
    buf.sample(&mut rng, &mut batch);
    let mut seen = [false; 6];
    for k in 0..64 {
        let i = batch.rew[k] as usize;
        assert!((2..6).contains(&i), "sampled overwritten transition {i}");
        seen[i] = true;
        assert_eq!(batch.obs[2 * k], (i * 10) as f32);
        assert_eq!(batch.obs[2 * k + 1], (i * 10 + 1) as f32);
        assert_eq!(batch.act[k], -((i * 10) as f32));
        assert_eq!(batch.next_obs[2 * k + 1], (i * 10 + 1) as f32 + 0.5);
        assert_eq!(batch.done[k], if i.is_multiple_of(3) { 1.0 } else { 0.0 });
        assert_eq!(batch.task[k], (i % 2) as u32);
    }
    assert!(
        seen[2..6].iter().all(|&s| s),
        "uniform sampling of 64 draws missed a slot"
    );
}

#[test]
fn sampling_is_seeded_and_uniform() {
    let mut buf = ReplayBuffer::new(3, 1, 100);
    for i in 0..100 {
        push_numbered(&mut buf, i);
    }
    let draw = |seed| {
        let mut b = Batch::new(3, 1, 256);
        buf.sample(&mut Rng::new(seed), &mut b);
        b.rew
    };
    assert_eq!(draw(7), draw(7));
    assert_ne!(draw(7), draw(8));
    // uniform: 100 slots, 100·256 draws, every count within ±35 % of 256
    let mut counts = [0u32; 100];
    let mut rng = Rng::new(3);
    let mut b = Batch::new(3, 1, 256);
    for _ in 0..100 {
        buf.sample(&mut rng, &mut b);
        for r in &b.rew {
            counts[*r as usize] += 1;
        }
    }
    assert!(
        counts.iter().all(|&c| (166..=346).contains(&c)),
        "{counts:?}"
    );
}

#[test]
fn bytes_per_transition_and_full_buffer_memory() {
    // 4·(2·obs + act + 3): s, a, s', r, done, task id
    assert_eq!(ReplayBuffer::bytes_per_transition(3, 1), 40);
    assert_eq!(ReplayBuffer::bytes_per_transition(60, 12), 540);
    assert_eq!(
        ReplayBuffer::bytes_per_transition(lunar_env::OBS_DIM, lunar_env::ACT_DIM),
        484
    );
    let buf = ReplayBuffer::new(60, 12, 1000);
    assert_eq!(buf.full_bytes(), 540_000);
    // the paper's 1e6 buffer and shared 1.5e6 buffer at the jump task's sizes
    assert_eq!(
        ReplayBuffer::bytes_per_transition(60, 12) * 1_000_000,
        540_000_000
    );
    assert_eq!(
        ReplayBuffer::bytes_per_transition(60, 12) * 1_500_000,
        810_000_000
    );
}
