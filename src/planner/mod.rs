//! Drivers: anything that turns an observation into 64 controls.
pub mod expert;
pub mod follow;
pub mod lane_follower;

pub use expert::Expert;
pub use lane_follower::LaneFollower;

/// The drivers `flowsim run` and `bev render` offer by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DriverKind {
    /// The privileged rule-based expert.
    Expert,
    /// Pure pursuit and IDM along the route, no lights or yielding.
    Lane,
}

impl DriverKind {
    pub fn build(self) -> Box<dyn crate::sim::Driver> {
        match self {
            DriverKind::Expert => Box::new(Expert::default()),
            DriverKind::Lane => Box::new(LaneFollower::default()),
        }
    }
}
