//! An observer that renders the raster of one chosen step (for `flowsim bev render`).
use super::{Bev, FrameInput, RasterSpec, StaticLayers, render};
use crate::geom::Pose2;
use crate::sim::{Observer, StepRecord};
use crate::vehicle::VehicleParams;

#[derive(Debug)]
pub struct BevCapture {
    pub layers: StaticLayers,
    pub bev: Bev,
    pub params: VehicleParams,
    /// Render at this step, or at the last one if the episode ends first.
    pub at_step: u64,
    pub captured_step: Option<u64>,
    pub captured_time_secs: f64,
}

impl BevCapture {
    pub fn new(layers: StaticLayers, params: VehicleParams, at_step: u64) -> Self {
        let spec: RasterSpec = layers.spec();
        Self { layers, bev: Bev::new(spec), params, at_step, captured_step: None, captured_time_secs: 0.0 }
    }
}

impl Observer for BevCapture {
    fn on_step(&mut self, rec: &StepRecord<'_>) {
        if self.captured_step.is_some_and(|s| s >= self.at_step) {
            return;
        }
        let frame = FrameInput {
            ego: Pose2 { x_m: rec.ego.x_m, y_m: rec.ego.y_m, heading_rad: rec.ego.heading_rad },
            ego_speed_mps: rec.ego.speed_mps,
            ego_length_m: self.params.length_m,
            ego_width_m: self.params.width_m,
            agents: &rec.traffic.agents,
            lights: &rec.traffic.lights,
        };
        render(&self.layers, &frame, &mut self.bev);
        self.captured_step = Some(rec.step);
        self.captured_time_secs = rec.time_secs;
    }
}
