//! The long URDF fuzz run: `n` seeded mutants (default 10⁶) of the corpus in
//! `tests/common/fuzz.rs` (the test `fuzz_urdf.rs` runs the first 10⁴), printing the tallies:
//! cases, accepted, errors by kind, panics, failures.
//! Run: `nice cargo run --release -p lunar-dynamics --example fuzz_urdf -- 1000000`
//! (output committed as `results/fuzz/urdf.txt`).

#[path = "../tests/common/fuzz.rs"]
mod fuzz;

use std::time::Instant;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .map_or(Ok(1_000_000), |a| a.parse())
        .unwrap_or_else(|e| {
            eprintln!("usage: fuzz_urdf [cases]: {e}");
            std::process::exit(2)
        });
    let start = Instant::now();
    let t = fuzz::run(12, 0, n);
    println!("URDF fuzz corpus, master seed 12, cases 0..{n}");
    println!("cases run: {}", t.cases);
    println!("accepted (dynamics identities hold): {}", t.accepted);
    println!("rejected: {}", t.errors.values().sum::<usize>());
    for (k, c) in &t.errors {
        println!("  {k}: {c}");
    }
    println!(
        "zero-pivot rejections naming an ancestor joint: {}",
        t.zero_pivot_elsewhere
    );
    println!("mutations by kind:");
    for (k, c) in &t.kinds {
        println!("  {k}: {c}");
    }
    println!("panics: {}", t.panics);
    println!(
        "failures (unnamed culprit or identities broken): {}",
        t.failures.len()
    );
    for (case, why) in t.failures.iter().take(20) {
        println!("  case {case}: {why}");
    }
    println!("wall time: {:.1} s", start.elapsed().as_secs_f64());
}
