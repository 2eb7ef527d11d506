//! An observer that renders the raster of one chosen step, and `capture_at`, the episode that
//! `flowsim bev render` plays with it.
use crate::bev::{Bev, FrameInput, RasterSpec, StaticLayers, render};
use crate::geom::Pose2;
use crate::protocol::Preset;
use crate::runtime::Runtime;
use crate::sim::runner::{LoadedScenario, RunError};
use crate::sim::{Driver, EpisodeSummary, Observer, StepRecord};
use crate::traffic::{Agent, LightState};
use crate::vehicle::{EgoState, VehicleModel, VehicleParams};

/// A step's raster inputs: step, sim time, ego, agents, light states.
type StepInputs = (u64, f64, EgoState, Vec<Agent>, Vec<LightState>);

#[derive(Debug)]
pub struct BevCapture {
    pub layers: StaticLayers,
    pub bev: Bev,
    pub params: VehicleParams,
    /// Render at this step, or at the last one if the episode ends first.
    pub at_step: u64,
    pub captured_step: Option<u64>,
    pub captured_time_secs: f64,
    /// The latest step's inputs, kept so the last step can be rendered when the episode ends early.
    last: Option<StepInputs>,
}

impl BevCapture {
    pub fn new(layers: StaticLayers, params: VehicleParams, at_step: u64) -> Self {
        let spec: RasterSpec = layers.spec();
        Self {
            layers,
            bev: Bev::new(spec),
            params,
            at_step,
            captured_step: None,
            captured_time_secs: 0.0,
            last: None,
        }
    }

    fn render_step(
        &mut self,
        step: u64,
        time_secs: f64,
        ego: &EgoState,
        agents: &[Agent],
        lights: &[LightState],
    ) {
        let frame = FrameInput {
            ego: Pose2 {
                x_m: ego.x_m,
                y_m: ego.y_m,
                heading_rad: ego.heading_rad,
            },
            ego_speed_mps: ego.speed_mps,
            ego_length_m: self.params.length_m,
            ego_width_m: self.params.width_m,
            agents,
            lights,
        };
        render(&self.layers, &frame, &mut self.bev);
        self.captured_step = Some(step);
        self.captured_time_secs = time_secs;
    }
}

impl Observer for BevCapture {
    fn on_step(&mut self, rec: &StepRecord<'_>) {
        if self.captured_step.is_some() {
            return;
        }
        if rec.step >= self.at_step {
            self.render_step(
                rec.step,
                rec.time_secs,
                rec.ego,
                &rec.traffic.agents,
                &rec.traffic.lights,
            );
            self.last = None;
        } else {
            self.last = Some((
                rec.step,
                rec.time_secs,
                *rec.ego,
                rec.traffic.agents.clone(),
                rec.traffic.lights.clone(),
            ));
        }
    }

    fn on_end(&mut self, _summary: &EpisodeSummary) {
        if let Some((step, time_secs, ego, agents, lights)) = self.last.take() {
            self.render_step(step, time_secs, &ego, &agents, &lights);
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum CaptureError {
    #[error(transparent)]
    Run(#[from] RunError),
    #[error("{scenario} init {init}: the episode ended before the ego drove ({outcome})")]
    EndedFirst {
        scenario: String,
        init: usize,
        outcome: String,
    },
}

/// One step's raster, as the planner of that preset would have seen it.
#[derive(Debug)]
pub struct Captured {
    pub bev: Bev,
    pub step: u64,
    pub time_secs: f64,
}

/// Plays initial condition `init` to `time_secs` after the ego's spawn (or to its last step, if
/// it ends first) and renders that step's raster in `preset`: `flowsim bev render`.
pub fn capture_at(
    rt: &Runtime,
    loaded: &LoadedScenario,
    init: usize,
    time_secs: f64,
    preset: Preset,
    driver: &mut dyn Driver,
    vehicle: &mut dyn VehicleModel,
) -> Result<Captured, CaptureError> {
    let (_, route) = loaded.initial(init)?;
    // The level of the route's start: the step's progress is known only once it runs.
    let layers = route.layers_at(&loaded.map, RasterSpec::of(preset), 0.0);
    let at_step = (time_secs / crate::protocol::DT_SECS).round().max(1.0) as u64;
    let mut capture = BevCapture::new(layers, VehicleParams::mid_size_suv(), at_step);
    let summary = loaded.run(rt, init, None, driver, vehicle, &mut [&mut capture])?;
    let Some(step) = capture.captured_step else {
        return Err(CaptureError::EndedFirst {
            scenario: loaded.scenario.name.clone(),
            init,
            outcome: summary.outcome.label().to_owned(),
        });
    };
    Ok(Captured {
        bev: capture.bev,
        step,
        time_secs: capture.captured_time_secs,
    })
}
