//! Drivers: anything that turns an observation into 64 controls.
pub mod expert;
pub mod explore;
pub mod flow;
pub mod follow;
pub mod lane_follower;
pub mod latency;
pub mod server;
pub mod supervise;

pub use expert::Expert;
pub use lane_follower::LaneFollower;

/// The drivers `flowsim run` and `bev render` offer by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DriverKind {
    /// The privileged rule-based expert.
    Expert,
    /// The learned flow-matching planner (built from its model folder: [`flow::FlowPlanner`]).
    Model,
    /// Pure pursuit and IDM along the route, no lights or yielding.
    Lane,
}
