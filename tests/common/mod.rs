//! Helpers shared by the integration tests that drive SUMO.
use std::path::PathBuf;

use flowsim::scenario::Scenario;
use flowsim::sim::runner::LoadedScenario;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A catalog scenario with no background traffic, so a test places exactly the agents it needs.
pub fn quiet(name: &str) -> LoadedScenario {
    let (mut s, _) = Scenario::resolve(name).expect("scenario");
    for d in &mut s.traffic.density {
        d.vehicles_per_hour = 0.0;
    }
    s.traffic.pedestrians_per_hour = 0.0;
    s.traffic.cyclists_per_hour = 0.0;
    s.traffic.queues.clear();
    s.traffic.static_obstacles.clear();
    LoadedScenario::load(&root(), s).expect("load")
}
