//! The replay page (`lunar-leap replay`): one self-contained HTML file that plays a rollout in
//! 3D from `file://`, with no network.
//!
//! - [`scene`]: what the page shows, as serialisable data: the robot's shapes per body, the
//!   terrain, and each rollout's sampled frames (link poses, stage, contact forces);
//! - [`page`]: the HTML around it, with the committed three.js bundle (`crates/cli/web`)
//!   inlined, and the check that the bundle matches its sources.

pub mod page;
pub mod scene;
