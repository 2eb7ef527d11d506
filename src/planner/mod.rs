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

/// The drivers by name, as every command offers them.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum DriverKind {
    /// The privileged rule-based expert.
    Expert,
    /// The learned flow-matching planner (built from its model folder: [`flow::FlowPlanner`]).
    Model,
    /// Pure pursuit and IDM along the route, no lights or yielding.
    Lane,
}

names!(DriverKind { Expert => "expert", Model => "model", Lane => "lane" });

/// A driver and what it takes to build it: the one factory behind `run`, `bev render`, `explain`
/// and `eval`, so that a driver a command misses is a compile error, not the expert.
#[derive(Debug, Clone, PartialEq)]
pub enum DriverSpec {
    Expert,
    Lane,
    Model(ModelSpec),
}

/// The learned planner of a [`DriverSpec`].
#[derive(Debug, Clone, PartialEq)]
pub struct ModelSpec {
    /// The model's folder (config.json + model.safetensors).
    pub dir: std::path::PathBuf,
    pub device: tch::Device,
    pub solver: crate::model::Solver,
    pub nfe: usize,
    /// Weights and activations in bf16 (CPU hosts with bf16 units).
    pub bf16: bool,
    /// Which code runs the U-Net ([`crate::model::InferencePath::resolve`] picks it).
    pub inference: crate::model::InferencePath,
    /// Plan through the planner server at this socket: the weights here only render.
    pub server: Option<std::path::PathBuf>,
}

#[derive(Debug, thiserror::Error)]
pub enum DriverBuildError {
    #[error("{dir}: {source}", dir = dir.display())]
    Model {
        dir: std::path::PathBuf,
        source: crate::model::ModelError,
    },
    #[error(transparent)]
    Server(#[from] server::ServerError),
}

impl DriverSpec {
    pub fn kind(&self) -> DriverKind {
        match self {
            DriverSpec::Expert => DriverKind::Expert,
            DriverSpec::Lane => DriverKind::Lane,
            DriverSpec::Model(_) => DriverKind::Model,
        }
    }

    /// The driver; with `latency_ms`, each plan applies only that long after its observation
    /// ([`latency::Delayed`]).
    pub fn build(
        &self,
        latency_ms: Option<f64>,
    ) -> Result<Box<dyn crate::sim::Driver>, DriverBuildError> {
        let driver: Box<dyn crate::sim::Driver> = match self {
            DriverSpec::Expert => Box::new(Expert::default()),
            DriverSpec::Lane => Box::new(LaneFollower::default()),
            DriverSpec::Model(m) => {
                // With a server this copy only renders: it plans nothing, so the CPU serves.
                let device = if m.server.is_some() {
                    tch::Device::Cpu
                } else {
                    m.device
                };
                let mut planner = flow::FlowPlanner::load(&m.dir, device, m.solver, m.nfe)
                    .map_err(|source| DriverBuildError::Model {
                        dir: m.dir.clone(),
                        source,
                    })?;
                match &m.server {
                    Some(socket) => planner.use_server(socket)?,
                    None if m.bf16 => planner.to_bf16(),
                    None => planner.use_inference(m.inference),
                }
                Box::new(planner)
            }
        };
        Ok(match latency_ms {
            Some(ms) => Box::new(latency::Delayed::new(driver, ms)),
            None => driver,
        })
    }
}
