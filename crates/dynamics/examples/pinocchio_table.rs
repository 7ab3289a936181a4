//! Prints the worst relative error of every quantity against Pinocchio 4.1.0 on every fixture
//! robot (`tests/fixtures/pinocchio_*.json`), as a Markdown table.
//! Run: `cargo run --release -p lunar-dynamics --example pinocchio_table`
//! (output committed as `results/pinocchio_peer_coverage.md`).

#[path = "../tests/common/pinocchio.rs"]
mod pinocchio;

fn main() {
    println!(
        "| robot | base | nv | states × frames | M | nle | ABA | RNEA | kinetic | potential | placements | Jacobians |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    let mut worst = 0.0f64;
    for name in pinocchio::FIXTURES {
        let e = pinocchio::compare(name);
        worst = worst.max(e.worst());
        println!(
            "| {} | {} | {} | {} × {} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} |",
            e.name,
            e.base,
            e.nv,
            e.states,
            e.frames,
            e.mass_matrix,
            e.nle,
            e.aba,
            e.rnea,
            e.kinetic,
            e.potential,
            e.placement,
            e.jacobian
        );
    }
    println!();
    println!("worst over all robots and quantities: {worst:.1e} (test tolerance 1e-9)");
}
