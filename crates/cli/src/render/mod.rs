//! Motion snapshots (`lunar-leap render`, the paper's Figs. 6, 9, 12 and 14): the robot's
//! collision primitives seen from the side, at chosen moments of one rollout.
//!
//! - [`project`]: collision shapes at world placements → x–z outlines (pure geometry);
//! - [`times`]: the requested moments checked against the episode, and the default moments;
//! - [`strip`]: the outlines, terrain and time labels drawn on one world-scale PNG strip, or
//!   one pose per frame of an animation;
//! - [`animation`]: those frames encoded as an animated GIF.

pub mod animation;
pub mod project;
pub mod strip;
pub mod times;
