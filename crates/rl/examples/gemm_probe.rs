//! Throughput of faer's f32 GEMM at the learner's small-dimension shapes on one thread, as
//! written (C = A·B) and as the transposed product (Cᵀ = Bᵀ·Aᵀ). A tuning probe.
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};

fn time(reps: usize, mut f: impl FnMut()) -> f64 {
    f();
    let t = std::time::Instant::now();
    for _ in 0..reps {
        f();
    }
    t.elapsed().as_secs_f64() / reps as f64 * 1e6
}

fn main() {
    for &(m, k, n) in &[
        (2usize, 256usize, 256usize),
        (1, 256, 256),
        (24, 256, 256),
        (256, 3, 256),
        (256, 4, 256),
        (256, 256, 3),
        (256, 2, 256),
    ] {
        let a = Mat::<f32>::from_fn(m, k, |i, j| ((i * 7 + j) % 13) as f32 * 0.1);
        let b = Mat::<f32>::from_fn(k, n, |i, j| ((i + j * 3) % 11) as f32 * 0.1);
        let mut c = Mat::<f32>::zeros(m, n);
        let direct = time(300, || {
            matmul(
                c.as_mut(),
                Accum::Replace,
                a.as_ref(),
                b.as_ref(),
                1.0f32,
                Par::Seq,
            )
        });
        let transposed = time(300, || {
            matmul(
                c.as_mut().transpose_mut(),
                Accum::Replace,
                b.as_ref().transpose(),
                a.as_ref().transpose(),
                1.0f32,
                Par::Seq,
            )
        });
        println!(
            "{m}x{k}x{n}: direct {direct:.1} us, transposed {transposed:.1} us ({:.1} GFLOP/s best)",
            2.0 * (m * k * n) as f64 / direct.min(transposed) / 1e3
        );
    }
}
