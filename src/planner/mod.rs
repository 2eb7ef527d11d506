//! Drivers: anything that turns an observation into 64 controls.
pub mod lane_follower;

pub use lane_follower::LaneFollower;
