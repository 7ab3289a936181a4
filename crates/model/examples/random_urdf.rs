//! Print `random_tree_urdf(seed, n_links, default options)` to stdout, e.g. to hand a random
//! tree to a peer engine (`scripts/reference/pinocchio_derivatives.py` uses
//! `tests/fixtures/random_tree_7_30.urdf`, written by this example).
//! Run: `cargo run --release -p lunar-model --example random_urdf -- SEED N_LINKS`.

use lunar_model::{RandomTreeOptions, random_tree_urdf};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let parse = |i: usize, what: &str| -> u64 {
        let s = args.get(i).unwrap_or_else(|| {
            eprintln!("usage: random_urdf SEED N_LINKS (missing {what})");
            std::process::exit(2)
        });
        s.parse().unwrap_or_else(|_| {
            eprintln!("{what} must be a non-negative integer, got {s:?}");
            std::process::exit(2)
        })
    };
    let (seed, n) = (parse(0, "SEED"), parse(1, "N_LINKS"));
    print!(
        "{}",
        random_tree_urdf(seed, n as usize, &RandomTreeOptions::default())
    );
}
