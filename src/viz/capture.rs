//! An observer that renders the raster of one chosen step (for `flowsim bev render`).
use crate::bev::{Bev, FrameInput, RasterSpec, StaticLayers, render};
use crate::geom::Pose2;
use crate::sim::{EpisodeSummary, Observer, StepRecord};
use crate::traffic::{Agent, LightState};
use crate::vehicle::{EgoState, VehicleParams};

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
