//! `flowsim bench ...`: speed measured side by side in one run, as ratios.
use std::path::Path;
use std::time::Instant;

use crate::planner::LaneFollower;
use crate::runtime::Runtime;
use crate::sim::runner::{LoadedScenario, RunError};
use crate::sim::{EpisodeContext, SimState, spawn_progress_m, spawn_state};
use crate::traffic::{SumoTraffic, TrafficBackend};
use crate::vehicle::VehicleParams;

#[derive(Debug, Clone, serde::Serialize)]
pub struct SimBench {
    pub scenario: String,
    pub init: usize,
    pub rounds: usize,
    /// Closed-loop steps timed per round (after the ego's spawn).
    pub steps: u64,
    pub mean_agents: f64,
    /// Median over rounds of the mean step time, microseconds.
    pub bare_sumo_step_us: f64,
    pub flowsim_step_us: f64,
    /// SUMO step plus the observation alone (where the rest of the flowsim step goes).
    pub observe_step_us: f64,
    /// flowsim step time over bare SUMO step time (goal: at most 1.5).
    pub ratio: f64,
    pub bare_sumo_steps_per_sec: f64,
    pub flowsim_steps_per_sec: f64,
    /// Peak resident set size of this process, MiB.
    pub peak_rss_mib: f64,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Bare SUMO stepping against the full flowsim step (traffic, observation, driver, ego update,
/// outcome checks) on the same scenario, demand and seed, alternating `rounds` times.
pub fn sim(
    rt: &Runtime,
    root: &Path,
    loaded: &LoadedScenario,
    init: usize,
    max_steps: u64,
    rounds: usize,
) -> Result<SimBench, RunError> {
    let s = &loaded.scenario;
    let (ic, route) = loaded.initial(init)?;
    let params = VehicleParams::mid_size_suv();
    let horizon = ic.spawn_time_secs + s.max_duration_secs + 30.0;
    let start = |what: &str| {
        SumoTraffic::start(rt, root, s, &loaded.map, ic.seed, horizon).map_err(|e| {
            RunError::Start {
                scenario: s.name.clone(),
                cause: format!("{what}: {e}"),
            }
        })
    };
    let warm_steps = (ic.spawn_time_secs / crate::protocol::DT_SECS).ceil() as u64;
    let (mut bare, mut full, mut observed) = (Vec::new(), Vec::new(), Vec::new());
    let mut steps = 0;
    let mut agents_sum = 0usize;
    for _ in 0..rounds {
        // flowsim: warm-up, spawn, then closed-loop steps until an outcome or max_steps.
        let mut traffic = start("flowsim run")?;
        for _ in 0..warm_steps {
            traffic.step(None).map_err(|e| RunError::Start {
                scenario: s.name.clone(),
                cause: e.to_string(),
            })?;
        }
        let ego = spawn_state(&route, &params, ic);
        let mut state = SimState::new(ego, spawn_progress_m(&params), traffic.frame().time_secs);
        traffic
            .spawn_ego(
                &route.edges,
                &crate::traffic::EgoPlacement {
                    center: ego.position(),
                    heading_rad: ego.heading_rad,
                    speed_mps: ego.speed_mps,
                    length_m: params.length_m,
                },
            )
            .map_err(|e| RunError::Start {
                scenario: s.name.clone(),
                cause: e.to_string(),
            })?;
        let ctx = EpisodeContext {
            scenario: s,
            map: &loaded.map,
            route: &route,
            params,
            drivable: &loaded.drivable,
        };
        let mut driver = LaneFollower::default();
        let mut vehicle = crate::vehicle::Kinematic::new(&params);
        crate::vehicle::VehicleModel::reset(&mut vehicle, &ego);
        let t0 = Instant::now();
        let mut n = 0;
        agents_sum = 0;
        while n < max_steps {
            let done = crate::sim::step(
                &mut state,
                &ctx,
                &mut traffic,
                &mut driver,
                &mut vehicle,
                &mut [],
            );
            n += 1;
            agents_sum += traffic.frame().agents.len();
            if done.is_some() {
                break;
            }
        }
        full.push(t0.elapsed().as_secs_f64() / n as f64);
        steps = n;
        drop(traffic);
        // Bare SUMO: the same warm-up, then the same number of plain simulation steps.
        let mut traffic = start("bare SUMO")?;
        let sumo = traffic.sumo();
        let err = |e: crate::traffic::SumoError| RunError::Start {
            scenario: s.name.clone(),
            cause: e.to_string(),
        };
        for _ in 0..warm_steps {
            sumo.step().map_err(err)?;
        }
        let t0 = Instant::now();
        for _ in 0..n {
            sumo.step().map_err(err)?;
        }
        bare.push(t0.elapsed().as_secs_f64() / n as f64);
        drop(traffic);
        let mut traffic = start("observation")?;
        for _ in 0..warm_steps {
            traffic.step(None).map_err(err)?;
        }
        let t0 = Instant::now();
        for _ in 0..n {
            traffic.step(None).map_err(err)?;
        }
        observed.push(t0.elapsed().as_secs_f64() / n as f64);
    }
    let (b, f, o) = (median(bare), median(full), median(observed));
    Ok(SimBench {
        scenario: s.name.clone(),
        init,
        rounds,
        steps,
        mean_agents: agents_sum as f64 / steps.max(1) as f64,
        bare_sumo_step_us: b * 1e6,
        flowsim_step_us: f * 1e6,
        observe_step_us: o * 1e6,
        ratio: f / b,
        bare_sumo_steps_per_sec: 1.0 / b,
        flowsim_steps_per_sec: 1.0 / f,
        peak_rss_mib: crate::runtime::peak_rss_mib(),
    })
}

#[derive(Debug, Clone, serde::Serialize)]
pub struct RasterBenchRow {
    pub size_px: usize,
    pub m_per_px: f64,
    pub agents: usize,
    pub frames: usize,
    /// Median over rounds of the mean per-frame time, milliseconds.
    pub render_ms: f64,
    /// A memset of an output buffer of the same size, milliseconds.
    pub memset_ms: f64,
    pub ratio_to_memset: f64,
}

/// Per-frame render time of the raster at each spec, beside a memset of the same buffer, on
/// one core. The frames sweep the ego along its route with `agents` agents around it.
pub fn raster(
    loaded: &LoadedScenario,
    init: usize,
    specs: &[crate::bev::RasterSpec],
    agents: usize,
    frames: usize,
) -> Result<Vec<RasterBenchRow>, RunError> {
    use crate::bev::{Bev, FrameInput, StaticLayers, render};
    use crate::traffic::{Agent, AgentClass, LightState};
    let (_, route) = loaded.initial(init)?;
    let params = VehicleParams::mid_size_suv();
    let len = route.length_m();
    let mut rng = crate::rng::SplitMix64::new(7);
    let agent_list: Vec<Agent> = (0..agents)
        .map(|i| {
            let s = rng.range(0.0, len);
            let p = route.centerline.point_at(s)
                + crate::geom::v2(rng.range(-20.0, 20.0), rng.range(-20.0, 20.0));
            Agent {
                id: format!("a{i}"),
                class: AgentClass::Car,
                center: p,
                heading_rad: rng.range(-3.1, 3.1),
                speed_mps: rng.range(0.0, 15.0),
                length_m: 4.5,
                width_m: 1.8,
            }
        })
        .collect();
    let lights: Vec<LightState> = loaded
        .map
        .tl_logics
        .iter()
        .map(|t| LightState {
            tl_id: t.sumo_id.clone(),
            state: t.phases[0].state.clone(),
        })
        .collect();
    let mut rows = Vec::new();
    for spec in specs {
        let layers = StaticLayers::build(&loaded.map, &route.lanes.lanes, *spec);
        let mut bev = Bev::new(*spec);
        let (mut render_times, mut memset_times) = (Vec::new(), Vec::new());
        for _round in 0..5 {
            let t0 = Instant::now();
            for k in 0..frames {
                let s = len * k as f64 / frames as f64;
                let p = route.centerline.point_at(s);
                let frame = FrameInput {
                    ego: crate::geom::Pose2 {
                        x_m: p.x,
                        y_m: p.y,
                        heading_rad: route.centerline.heading_at(s),
                    },
                    ego_speed_mps: 8.0,
                    ego_length_m: params.length_m,
                    ego_width_m: params.width_m,
                    agents: &agent_list,
                    lights: &lights,
                };
                render(&layers, &frame, &mut bev);
                std::hint::black_box(&bev.data);
            }
            render_times.push(t0.elapsed().as_secs_f64() / frames as f64);
            let t0 = Instant::now();
            for k in 0..frames {
                bev.data.fill((k & 0xff) as u8);
                std::hint::black_box(&bev.data);
            }
            memset_times.push(t0.elapsed().as_secs_f64() / frames as f64);
        }
        let (r, m) = (median(render_times), median(memset_times));
        rows.push(RasterBenchRow {
            size_px: spec.size_px,
            m_per_px: spec.m_per_px,
            agents,
            frames,
            render_ms: r * 1e3,
            memset_ms: m * 1e3,
            ratio_to_memset: r / m,
        });
    }
    Ok(rows)
}
