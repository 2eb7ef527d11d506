use super::*;

/// `--device` resolved to libtorch's device, or its one-line refusal.
pub(super) fn device(choice: crate::model::DeviceChoice) -> Result<tch::Device> {
    Ok(choice.resolve().map_err(anyhow::Error::msg)?.tch())
}

#[derive(Debug, Args, Clone)]
pub struct VehicleArgs {
    /// What moves the ego: the learned deep dynamics model (default, as in the paper), the
    /// reference plant it was trained on, or the kinematic bicycle.
    #[arg(long, default_value = "learned")]
    pub(super) vehicle: crate::vehicle::VehicleKind,
    /// The learned model's folder (config.json + model.safetensors) [default: models/dynamics
    /// in the project root].
    #[arg(long)]
    pub(super) dynamics: Option<PathBuf>,
}

pub(super) fn vehicle_model(args: &VehicleArgs) -> Result<Box<dyn crate::vehicle::VehicleModel>> {
    Ok(crate::vehicle::by_kind(
        args.vehicle,
        &in_project(args.dynamics.as_deref(), "models/dynamics"),
    )?)
}

#[derive(Debug, Args, Clone)]
pub struct DriverArgs {
    /// Who drives the ego: `expert` (privileged rules: IDM, lights, stop signs, yielding by
    /// predicted conflicts), `model` (the learned flow-matching planner in --model) or `lane`
    /// (pure pursuit + IDM along the route, no lights or yielding).
    #[arg(long, default_value = "expert")]
    pub(super) driver: crate::planner::DriverKind,
    /// With --driver model: the model's folder (config.json + model.safetensors) [default:
    /// models/flow_small in the project root].
    #[arg(long)]
    pub(super) model: Option<PathBuf>,
    /// With --driver model: network evaluations per plan (Euler 1 per step, Heun 2, RK4 4).
    #[arg(long, default_value_t = 10)]
    pub(super) nfe: usize,
    /// With --driver model: which code runs the encoder and the U-Net, `native` (this crate's loops, within
    /// float rounding of libtorch and about twice as fast; CPU float only) or `tch` (libtorch,
    /// the reference and the training path) [default: native on the CPU, tch on a GPU or in
    /// bf16]. The two give other bits.
    #[arg(long)]
    pub(super) inference: Option<crate::model::InferencePath>,
    /// With --driver model: the ODE solver, euler, heun or rk4.
    #[arg(long, default_value = "euler")]
    pub(super) solver: crate::model::Solver,
    /// With --driver model: auto (CUDA where present), cpu or cuda.
    #[arg(long, default_value = "cpu")]
    pub(super) device: crate::model::DeviceChoice,
    /// libtorch threads of this process.
    #[arg(long, default_value_t = 1)]
    pub(super) threads: usize,
    /// The planner's latency, ms, or `auto` (what `bench planner` measured for the model's
    /// preset, solver and NFE on CPU, from results/bench/planner.json): each plan applies only
    /// that long after its observation, in simulated time, and the previous plan runs meanwhile.
    #[arg(long, allow_hyphen_values = true)]
    pub(super) latency_ms: Option<crate::eval::Latency>,
}

impl DriverArgs {
    /// The driver these arguments name, as the library builds it.
    pub(super) fn spec(&self) -> Result<crate::planner::DriverSpec> {
        use crate::planner::{DriverKind, DriverSpec, ModelSpec};
        Ok(match self.driver {
            DriverKind::Model => DriverSpec::Model(ModelSpec {
                dir: in_project(
                    self.model.as_deref(),
                    crate::planner::flow::DEFAULT_MODEL_DIR,
                ),
                device: device(self.device)?,
                solver: self.solver,
                nfe: self.nfe,
                bf16: false,
                inference: crate::model::InferencePath::resolve(
                    self.inference,
                    self.device.resolve().map_err(anyhow::Error::msg)?.is_cpu(),
                    false,
                )
                .map_err(anyhow::Error::msg)?,
                server: None,
            }),
            DriverKind::Expert => DriverSpec::Expert,
            DriverKind::Lane => DriverSpec::Lane,
        })
    }

    pub(super) fn build(&self) -> Result<Box<dyn crate::sim::Driver>> {
        let spec = self.spec()?;
        let latency_ms = match self.latency_ms {
            Some(latency) => {
                let (config, inference) = match (&spec, latency) {
                    (crate::planner::DriverSpec::Model(m), crate::eval::Latency::Auto) => (
                        Some(crate::model::read_config(&m.dir).with_context(|| {
                            format!("reading the planner in {}", m.dir.display())
                        })?),
                        m.inference,
                    ),
                    _ => (None, crate::model::InferencePath::Tch),
                };
                let root = scenario::project_root();
                let auto = crate::bench::auto_latency_us(&root);
                let us = latency
                    .us(
                        config.as_ref(),
                        &[self.solver],
                        &[self.nfe],
                        inference,
                        &auto,
                    )
                    .map_err(anyhow::Error::msg)?;
                Some(us as f64 / 1000.0)
            }
            None => None,
        };
        spec.build(latency_ms).context("loading the planner")
    }
}
