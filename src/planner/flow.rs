//! The learned planner as a driver: each step it draws the raster the model was trained on
//! (the episode's static layers once, at the model's own preset; agents and lights per step),
//! samples 64 controls from X0 = 0 in `nfe` network evaluations, and returns them. A plan with a
//! NaN or an infinity is an error (the episode ends as `error`, nothing is applied).
//!
//! It never changes libtorch's thread settings: the process's entry point owns them.
use std::path::Path;
use std::sync::Arc;

use crate::bev::{Bev, FrameInput, RasterSpec, StaticLayers};
use crate::model::{LoadedModel, ModelError, Solver};
use crate::sim::{Driver, DriverError, EpisodeStart, Observation, Plan};
use crate::vehicle::{Control, VehicleParams};

/// Where the shipped model lives under the project root.
pub const DEFAULT_MODEL_DIR: &str = "models/flow_small";

#[derive(Debug)]
pub struct FlowPlanner {
    pub model: LoadedModel,
    pub solver: Solver,
    pub nfe: usize,
    device: tch::Device,
    spec: RasterSpec,
    /// The episode's static layers, one per level the ego has driven on (one on a flat net).
    layers: Vec<(i32, StaticLayers)>,
    route_lanes: Option<Vec<crate::map::LaneId>>,
    params: VehicleParams,
    bev: Bev,
    /// The U-Net's time conditioning, kept across plans.
    shifts: crate::model::TimeShifts,
    /// Where plans come from when a planner server plans for this process
    /// ([`super::server`]); `None`: the model here.
    server: Option<super::server::PlannerClient>,
    /// Why the planner server can no longer be reached ([`Driver::broken`]).
    server_lost: Option<String>,
}

/// The raster a model reads, from its config.
pub fn raster_spec_of(config: &crate::model::ModelConfig) -> RasterSpec {
    RasterSpec {
        size_px: config.raster_px as usize,
        m_per_px: config.m_per_px,
        edges: config.raster_edges,
    }
}

impl FlowPlanner {
    /// Loads the model in `dir` on `device`; `nfe` must suit `solver`.
    pub fn load(
        dir: &Path,
        device: tch::Device,
        solver: Solver,
        nfe: usize,
    ) -> Result<Self, ModelError> {
        solver.steps_for(nfe)?;
        crate::model::prepare_inference(device);
        let model = LoadedModel::load(dir, device)?;
        let spec = raster_spec_of(&model.model.config);
        Ok(Self {
            model,
            solver,
            nfe,
            device,
            spec,
            layers: Vec::new(),
            route_lanes: None,
            params: VehicleParams::mid_size_suv(),
            bev: Bev::new(spec),
            shifts: Default::default(),
            server: None,
            server_lost: None,
        })
    }

    /// Runs the U-Net on `path` from now on ([`crate::model::InferencePath`]).
    pub fn use_inference(&mut self, path: crate::model::InferencePath) {
        self.shifts = crate::model::TimeShifts::new(path);
    }

    /// Plans in bf16 from now on ([`LoadedModel::to_bf16`]), on libtorch.
    pub fn to_bf16(&mut self) {
        self.model.to_bf16();
        self.shifts = Default::default();
    }

    /// Plans through the planner server at `socket` from now on, which must hold the same
    /// weights: the plans are the same bits, computed in the server's batches.
    pub fn use_server(&mut self, socket: &Path) -> Result<(), super::server::ServerError> {
        self.server = Some(super::server::PlannerClient::connect(
            socket,
            &self.model.weights_sha256,
        )?);
        Ok(())
    }

    /// The raster of this observation, as the model sees it.
    pub fn raster(&mut self, obs: &Observation<'_>) -> Result<&Bev, DriverError> {
        let route_lanes = self.route_lanes.as_ref().ok_or_else(|| DriverError {
            driver: "model".to_owned(),
            cause: "plan before begin_episode".to_owned(),
        })?;
        let level = obs.route.level_at(obs.map, obs.progress_m);
        let i = match self.layers.iter().position(|(k, _)| *k == level) {
            Some(i) => i,
            None => {
                let built = StaticLayers::build(obs.map, route_lanes, self.spec, level);
                self.layers.push((level, built));
                self.layers.len() - 1
            }
        };
        let layers = &self.layers[i].1;
        crate::bev::render(
            layers,
            &FrameInput {
                ego: obs.ego.pose(),
                ego_speed_mps: obs.ego.speed_mps,
                ego_length_m: self.params.length_m,
                ego_width_m: self.params.width_m,
                agents: &obs.traffic.agents,
                lights: &obs.traffic.lights,
            },
            &mut self.bev,
        );
        Ok(&self.bev)
    }
}

impl Driver for FlowPlanner {
    fn name(&self) -> &str {
        "model"
    }

    fn broken(&self) -> Option<&str> {
        self.server_lost.as_deref()
    }

    fn begin_episode(&mut self, start: &EpisodeStart<'_>) -> Result<(), DriverError> {
        let level = start
            .route
            .level_at(start.map, crate::sim::spawn_progress_m(start.params));
        self.layers = vec![(
            level,
            StaticLayers::build(start.map, &start.route.lanes.lanes, self.spec, level),
        )];
        self.route_lanes = Some(start.route.lanes.lanes.clone());
        self.params = *start.params;
        Ok(())
    }

    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError> {
        self.raster(obs)?;
        let err = |e: ModelError| DriverError {
            driver: "model".to_owned(),
            cause: e.to_string(),
        };
        let plan = match &mut self.server {
            Some(server) => match server.plan(&self.bev.data, self.solver, self.nfe) {
                Ok(p) => p,
                Err(e) => {
                    if matches!(e, super::server::ServerError::Io { .. }) {
                        self.server_lost = Some(e.to_string());
                    }
                    return Err(DriverError {
                        driver: "model".to_owned(),
                        cause: e.to_string(),
                    });
                }
            },
            None => self
                .model
                .model
                .plan_cached(
                    &self.bev.data,
                    self.solver,
                    self.nfe,
                    self.device,
                    &mut self.shifts,
                )
                .map_err(err)?,
        };
        let controls = plan
            .into_iter()
            .map(|(a, k)| Control {
                accel_mps2: a,
                kappa_per_m: k,
            })
            .collect();
        Ok(Plan {
            controls,
            raster: Some(Arc::new(self.bev.clone())),
            intended: None,
        })
    }
}

/// One row of [`probe`]: the plan's mean curvature and acceleration over its first 0.5 s
/// with the ego shifted sideways by `offset_m` (positive left) from the route centreline and, when
/// `leader_gap_m` is set, a car that far ahead (centre to centre, along the route) at
/// `leader_speed_mps`.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct ProbeRow {
    pub s_m: f64,
    pub speed_mps: f64,
    pub offset_m: f64,
    pub leader_gap_m: Option<f64>,
    pub leader_speed_mps: f64,
    /// The route centreline's own curvature at `s_m` (over 2.5 m either side), so that the
    /// plan's correction is `kappa_per_m - route_kappa_per_m`.
    pub route_kappa_per_m: f64,
    pub kappa_per_m: f64,
    pub accel_mps2: f64,
}

/// How hard the plan steers back per metre of offset: the least-squares slope of the correction
/// (`kappa_per_m - route_kappa_per_m`) against `offset_m` over rows that share their arc length,
/// speed and leader, 1/m per m. A planner that sees its offset has a negative gain; one that
/// cannot locate the lane edges has a gain near 0.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct ProbeGain {
    pub s_m: f64,
    pub speed_mps: f64,
    pub leader_gap_m: Option<f64>,
    pub route_kappa_per_m: f64,
    pub gain_per_m2: f64,
    /// How much of the correction's variance the line explains (1: all of it).
    pub r2: f64,
}

/// One [`ProbeGain`] per group of rows with the same arc length, speed and leader, in the rows'
/// order; groups of fewer than two distinct offsets are left out.
pub fn probe_gains(rows: &[ProbeRow]) -> Vec<ProbeGain> {
    let key = |r: &ProbeRow| {
        (
            r.s_m.to_bits(),
            r.speed_mps.to_bits(),
            r.leader_gap_m.map(f64::to_bits),
        )
    };
    let mut keys = Vec::new();
    for r in rows {
        if !keys.contains(&key(r)) {
            keys.push(key(r));
        }
    }
    keys.into_iter()
        .filter_map(|k| {
            let group: Vec<&ProbeRow> = rows.iter().filter(|r| key(r) == k).collect();
            let n = group.len() as f64;
            let mx = group.iter().map(|r| r.offset_m).sum::<f64>() / n;
            let corr = |r: &ProbeRow| r.kappa_per_m - r.route_kappa_per_m;
            let my = group.iter().map(|r| corr(r)).sum::<f64>() / n;
            let sxx: f64 = group.iter().map(|r| (r.offset_m - mx).powi(2)).sum();
            let sxy: f64 = group
                .iter()
                .map(|r| (r.offset_m - mx) * (corr(r) - my))
                .sum();
            let syy: f64 = group.iter().map(|r| (corr(r) - my).powi(2)).sum();
            if sxx <= 0.0 {
                return None;
            }
            let gain = sxy / sxx;
            let first = group[0];
            Some(ProbeGain {
                s_m: first.s_m,
                speed_mps: first.speed_mps,
                leader_gap_m: first.leader_gap_m,
                route_kappa_per_m: first.route_kappa_per_m,
                gain_per_m2: gain,
                r2: if syy > 0.0 { gain * sxy / syy } else { 1.0 },
            })
        })
        .collect()
}

/// The probe's grid: every combination of arc length, ego speed, lateral offset and leader gap.
/// An empty `leader_gaps_m` probes the empty road.
#[derive(Debug)]
pub struct ProbeGrid<'a> {
    pub at_m: &'a [f64],
    pub speeds_mps: &'a [f64],
    pub offsets_m: &'a [f64],
    pub leader_gaps_m: &'a [f64],
    pub leader_speed_mps: f64,
}

/// How the model steers back to the route and brakes for a leader: the ego placed on the
/// centreline of `route` at each arc length, shifted sideways by each offset, at each speed, with
/// no other agent or one car ahead on the centreline. A planner that keeps its lane answers a left
/// offset with a negative curvature and a right one with a positive curvature; one that keeps its
/// distance brakes harder the closer a slow leader is.
pub fn probe(
    planner: &FlowPlanner,
    map: &crate::map::Map,
    route: &crate::sim::EgoRoute,
    grid: &ProbeGrid,
) -> Result<Vec<ProbeRow>, ModelError> {
    // The probe's points lie on the route; it keeps to the level of the route's start.
    let layers = route.layers_at(map, planner.spec, 0.0);
    let mut bev = Bev::new(planner.spec);
    let gaps: Vec<Option<f64>> = if grid.leader_gaps_m.is_empty() {
        vec![None]
    } else {
        grid.leader_gaps_m.iter().map(|&g| Some(g)).collect()
    };
    let mut out = Vec::new();
    for &s_m in grid.at_m {
        let h = route.centerline.heading_at(s_m);
        let route_kappa_per_m = route.centerline.curvature_at(s_m, 2.5);
        for &speed_mps in grid.speeds_mps {
            for &offset_m in grid.offsets_m {
                for &gap in &gaps {
                    let c = route.centerline.point_at(s_m) + crate::geom::left_vec(h) * offset_m;
                    let agents: Vec<crate::traffic::Agent> = gap
                        .map(|g| crate::traffic::Agent {
                            id: "leader".to_owned(),
                            class: crate::traffic::AgentClass::Car,
                            center: route.centerline.point_at(s_m + g),
                            heading_rad: route.centerline.heading_at(s_m + g),
                            speed_mps: grid.leader_speed_mps,
                            length_m: planner.params.length_m,
                            width_m: planner.params.width_m,
                            z_m: 0.0,
                        })
                        .into_iter()
                        .collect();
                    crate::bev::render(
                        &layers,
                        &FrameInput {
                            ego: crate::geom::Pose2 {
                                x_m: c.x,
                                y_m: c.y,
                                heading_rad: h,
                            },
                            ego_speed_mps: speed_mps,
                            ego_length_m: planner.params.length_m,
                            ego_width_m: planner.params.width_m,
                            agents: &agents,
                            lights: &[],
                        },
                        &mut bev,
                    );
                    let plan = planner.model.model.plan(
                        &bev.data,
                        planner.solver,
                        planner.nfe,
                        planner.device,
                    )?;
                    let (accel_mps2, kappa_per_m) =
                        crate::protocol::short_term_mean(plan.iter().copied());
                    out.push(ProbeRow {
                        s_m,
                        speed_mps,
                        offset_m,
                        leader_gap_m: gap,
                        leader_speed_mps: grid.leader_speed_mps,
                        route_kappa_per_m,
                        kappa_per_m,
                        accel_mps2,
                    });
                }
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(s_m: f64, offset_m: f64, route_kappa_per_m: f64, kappa_per_m: f64) -> ProbeRow {
        ProbeRow {
            s_m,
            speed_mps: 5.0,
            offset_m,
            leader_gap_m: None,
            leader_speed_mps: 0.0,
            route_kappa_per_m,
            kappa_per_m,
            accel_mps2: 0.0,
        }
    }

    #[test]
    fn the_probe_gain_is_the_slope_of_the_correction_per_group() {
        // In the ring (route curvature 0.05) the plan corrects by -0.02 1/m per m; on the
        // straight it does not steer at all.
        let mut rows = Vec::new();
        for offset_m in [-1.0, -0.5, 0.0, 0.5, 1.0] {
            rows.push(row(10.0, offset_m, 0.05, 0.05 - 0.02 * offset_m));
            rows.push(row(90.0, offset_m, 0.0, 0.003));
        }
        let gains = probe_gains(&rows);
        assert_eq!(gains.len(), 2);
        assert_eq!(gains[0].s_m, 10.0);
        assert!((gains[0].gain_per_m2 + 0.02).abs() < 1e-12);
        assert!((gains[0].r2 - 1.0).abs() < 1e-12);
        assert_eq!(gains[1].s_m, 90.0);
        assert!(gains[1].gain_per_m2.abs() < 1e-12);
        // One offset alone has no slope.
        assert!(probe_gains(&rows[..1]).is_empty());
    }
}
