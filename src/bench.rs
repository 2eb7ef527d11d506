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
            .spawn_ego(&route.edges, &crate::sim::placement(&ego, &params))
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
    pub edges: crate::bev::RasterEdges,
    /// Drawing the episode's static layers once, milliseconds.
    pub build_ms: f64,
    pub agents: usize,
    pub frames: usize,
    /// Median over rounds of the mean per-frame time, milliseconds.
    pub render_ms: f64,
    /// A memset of an output buffer of the same size, milliseconds.
    pub memset_ms: f64,
    pub ratio_to_memset: f64,
}

/// What `bench raster` times: the paper's and the small preset, each with coverage edges and
/// with the snapped edges of the models trained before them.
pub const RASTER_SPECS: [crate::bev::RasterSpec; 4] = {
    use crate::bev::{RasterEdges, RasterSpec};
    [
        RasterSpec::PAPER,
        RasterSpec {
            edges: RasterEdges::Snapped,
            ..RasterSpec::PAPER
        },
        RasterSpec::SMALL,
        RasterSpec {
            edges: RasterEdges::Snapped,
            ..RasterSpec::SMALL
        },
    ]
};

/// The model `bench planner` times: the one in `dir`, or an untrained one of `preset`.
pub fn planner_model(
    dir: Option<&std::path::Path>,
    preset: crate::protocol::Preset,
    device: tch::Device,
) -> Result<(tch::nn::VarStore, crate::model::FlowModel), crate::model::ModelError> {
    Ok(match dir {
        Some(dir) => {
            let l = crate::model::LoadedModel::load(dir, device)?;
            (l.vs, l.model)
        }
        None => {
            let vs = tch::nn::VarStore::new(device);
            let m =
                crate::model::FlowModel::new(&vs.root(), crate::model::ModelConfig::preset(preset));
            (vs, m)
        }
    })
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
    use crate::bev::{Bev, FrameInput, render};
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
                z_m: 0.0,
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
        let t0 = Instant::now();
        let layers = route.layers_at(&loaded.map, *spec, 0.0);
        let build_ms = 1e3 * t0.elapsed().as_secs_f64();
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
            edges: spec.edges,
            build_ms,
            agents,
            frames,
            render_ms: r * 1e3,
            memset_ms: m * 1e3,
            ratio_to_memset: r / m,
        });
    }
    Ok(rows)
}

/// One (solver, NFE) row of `bench planner`: latencies of one plan, milliseconds.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct PlannerBenchRow {
    pub solver: crate::model::Solver,
    pub nfe: usize,
    pub encoder_ms: Percentiles,
    /// The planner's path: the U-Net's time shifts kept across plans.
    pub ode_ms: Percentiles,
    /// The same ODE computing the time shifts in every U-Net call, timed alternately with it
    /// (zero in files written before it was timed).
    #[serde(default)]
    pub ode_uncached_ms: Percentiles,
    pub total_ms: Percentiles,
    /// The native inference path ([`crate::model::native`], CPU float only): its ODE and its
    /// whole plan (the same libtorch encoder), timed alternately with the two above.
    #[serde(default)]
    pub native: Option<NativeBench>,
    /// Median ODE time over median total time.
    pub ode_share: f64,
    /// Plans per second when `batch` rasters are planned in one call.
    pub batched_plans_per_sec: f64,
    /// The median plan's GFLOP/s against this run's roof (CPU only).
    #[serde(default)]
    pub against_roof: Option<AgainstRoof>,
}

/// The native path's times in a [`PlannerBenchRow`], ms, and its median plan against the roof.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct NativeBench {
    /// Absent in a bench from before the native encoder (its plans ran libtorch's encoder).
    #[serde(default)]
    pub encoder_ms: Option<Percentiles>,
    /// libtorch's median encoder time over the native one's.
    #[serde(default)]
    pub encoder_speedup: Option<f64>,
    pub ode_ms: Percentiles,
    pub total_ms: Percentiles,
    /// libtorch's median ODE time over the native path's, measured side by side.
    pub ode_speedup: f64,
    /// libtorch's median plan over the native path's.
    pub plan_speedup: f64,
    #[serde(default)]
    pub against_roof: Option<AgainstRoof>,
}

impl PlannerBenchRow {
    /// The median plan on `path`, ms (libtorch's where the native path was not timed).
    pub fn plan_ms(&self, path: crate::model::InferencePath) -> f64 {
        match (path, &self.native) {
            (crate::model::InferencePath::Native, Some(n)) => n.total_ms.median,
            _ => self.total_ms.median,
        }
    }
}

#[derive(Debug, Clone, Copy, Default, serde::Serialize, serde::Deserialize)]
pub struct Percentiles {
    pub median: f64,
    pub p95: f64,
}

fn percentiles(mut v: Vec<f64>) -> Percentiles {
    v.sort_by(f64::total_cmp);
    let at = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
    Percentiles {
        median: at(0.5),
        p95: at(0.95),
    }
}

/// What `bench planner --json` writes, and what `--latency-ms auto` reads back
/// ([`measured_latency_ms`]). Fields added after the first files were written read as absent.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct PlannerBench {
    pub preset: crate::model::Preset,
    pub device: String,
    pub threads: i32,
    /// The weights' and activations' kind: float, or bf16 (`--bf16`).
    #[serde(default = "float_kind")]
    pub kind: String,
    pub params: crate::model::ParamCount,
    pub plans: usize,
    pub batch: usize,
    pub rows: Vec<PlannerBenchRow>,
    /// FLOPs per sample from the config ([`crate::model::flops`]).
    #[serde(default)]
    pub flops: crate::model::flops::Flops,
    /// The host's roof at this thread count, measured in this run (CPU only).
    #[serde(default)]
    pub roof: Option<Roof>,
}

fn float_kind() -> String {
    "float".to_owned()
}

/// Where `eval --latency-ms auto` reads the measured latency: `bench planner --json` output.
pub const PLANNER_BENCH: &str = "results/bench/planner.json";

/// `auto` latencies for [`crate::eval::EvalSettings::resolve`], microseconds: the CPU row of
/// [`PLANNER_BENCH`] under `root` for the model's preset, solver and NFE; an error says which
/// `bench planner` run makes the missing file or row.
pub fn auto_latency_us(
    root: &std::path::Path,
) -> impl Fn(
    &crate::model::ModelConfig,
    crate::model::Solver,
    usize,
    crate::model::InferencePath,
) -> Result<u64, String>
+ '_ {
    move |config, solver, nfe, inference| {
        let path = root.join(PLANNER_BENCH);
        let preset = config.preset.as_str();
        if !path.is_file() {
            return Err(format!(
                "{}: --latency-ms auto reads it; make it with `flowsim bench planner --preset {preset} --json > {PLANNER_BENCH}`",
                path.display()
            ));
        }
        match measured_latency_ms(&path, config.preset, solver, nfe, inference)? {
            Some(ms) => Ok((ms * 1000.0).round() as u64),
            None => Err(format!(
                "{}: no CPU row for the {preset} preset at {} NFE {nfe} on the {} inference path; rerun `flowsim bench planner --preset {preset} --nfe {nfe} --solver {} --json > {PLANNER_BENCH}` (it times both paths), or plan with --inference {}",
                path.display(),
                solver.as_str(),
                inference.as_str(),
                solver.as_str(),
                crate::model::InferencePath::Tch.as_str()
            )),
        }
    }
}

/// The median latency of one plan, ms, that `bench planner --json` measured on the CPU for
/// `preset` at `solver` and `nfe` on `inference`'s path, from `path` (one document or an array
/// of them). `None` where no such row is there (a file written before the native path was
/// timed has none for it); `Err` names the file that does not read.
pub fn measured_latency_ms(
    path: &std::path::Path,
    preset: crate::model::Preset,
    solver: crate::model::Solver,
    nfe: usize,
    inference: crate::model::InferencePath,
) -> Result<Option<f64>, String> {
    #[derive(serde::Deserialize)]
    #[serde(untagged)]
    enum Doc {
        Many(Vec<PlannerBench>),
        One(Box<PlannerBench>),
    }
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let docs = match serde_json::from_str::<Doc>(&text)
        .map_err(|e| format!("{}: not `bench planner --json` output: {e}", path.display()))?
    {
        Doc::Many(v) => v,
        Doc::One(b) => vec![*b],
    };
    Ok(docs
        .iter()
        .filter(|d| d.device.eq_ignore_ascii_case("cpu") && d.preset == preset)
        .flat_map(|d| &d.rows)
        .find(|r| r.solver == solver && r.nfe == nfe)
        .and_then(|r| match inference {
            crate::model::InferencePath::Tch => Some(r.total_ms.median),
            crate::model::InferencePath::Native => r.native.map(|n| n.total_ms.median),
        }))
}

/// The paper's latency figure from a [`PlannerBench`]: the ODE's median integration time
/// against NFE, one line per solver, into `path`; the ODE's share of the total against NFE into
/// `path`'s stem + `_share.png`. Returns both paths.
pub fn planner_pngs(
    b: &PlannerBench,
    path: &std::path::Path,
) -> std::io::Result<Vec<std::path::PathBuf>> {
    use crate::plot::line_png;
    let mut solvers: Vec<crate::model::Solver> = b.rows.iter().map(|r| r.solver).collect();
    solvers.sort_by_key(|s| s.as_str());
    solvers.dedup();
    let curve = |s: crate::model::Solver, f: &dyn Fn(&PlannerBenchRow) -> f64| -> Vec<(f64, f64)> {
        let mut p: Vec<(f64, f64)> = b
            .rows
            .iter()
            .filter(|r| r.solver == s)
            .map(|r| (r.nfe as f64, f(r)))
            .collect();
        p.sort_by(|a, b| a.0.total_cmp(&b.0));
        p
    };
    // PATH's siblings: the stem with a suffix.
    let sibling = |suffix: &str| {
        path.with_file_name(format!(
            "{}_{suffix}.png",
            path.file_stem()
                .map_or_else(|| "planner".into(), |s| s.to_string_lossy())
        ))
    };
    let share = sibling("share");
    let device = &b.device;
    let preset = b.preset.as_str();
    let mut written = Vec::new();
    for (file, title, y_label, f) in [
        (
            path.to_owned(),
            format!("ODE integration time, {preset} preset, {device}"),
            "median ODE time [ms]",
            &(|r: &PlannerBenchRow| r.ode_ms.median) as &dyn Fn(&PlannerBenchRow) -> f64,
        ),
        (
            share,
            format!("ODE share of the plan, {preset} preset, {device}"),
            "ODE share of the total [%]",
            &|r: &PlannerBenchRow| 100.0 * r.ode_share,
        ),
    ] {
        let points: Vec<Vec<(f64, f64)>> = solvers.iter().map(|s| curve(*s, f)).collect();
        let labels: Vec<&str> = solvers.iter().map(|s| s.as_str()).collect();
        let lines = crate::plot::palette_lines(&labels, &points);
        line_png(&file, &title, "NFE", y_label, &lines, false)?;
        written.push(file);
    }
    // The plan's arithmetic rate as a share of the roof measured in the same run: libtorch's
    // path (the only one before the native path) beside the native one, per solver.
    let ratio = |r: &PlannerBenchRow, native: bool| {
        let a = if native {
            r.native.as_ref().and_then(|n| n.against_roof)
        } else {
            r.against_roof
        };
        a.map(|a| 100.0 * a.roof_ratio)
    };
    let mut labels = Vec::new();
    let mut points = Vec::new();
    for s in &solvers {
        for (native, path_name) in [(false, "libtorch"), (true, "native")] {
            let mut p: Vec<(f64, f64)> = b
                .rows
                .iter()
                .filter(|r| r.solver == *s)
                .filter_map(|r| ratio(r, native).map(|v| (r.nfe as f64, v)))
                .collect();
            p.sort_by(|a, b| a.0.total_cmp(&b.0));
            if !p.is_empty() {
                labels.push(format!("{} {path_name}", s.as_str()));
                points.push(p);
            }
        }
    }
    if !points.is_empty() {
        let file = sibling("roof");
        let labels: Vec<&str> = labels.iter().map(String::as_str).collect();
        let lines = crate::plot::palette_lines(&labels, &points);
        let title = format!("one plan's GFLOP/s over this run's roof, {preset} preset, {device}");
        line_png(&file, &title, "NFE", "share of the roof [%]", &lines, false)?;
        written.push(file);
    }
    Ok(written)
}

/// Plan latency of `model` (encoder once, then the ODE), `plans` timed plans per (solver, NFE)
/// after 3 warm-up plans, on rasters of random bytes (latency does not depend on the content).
/// Also plans `batch` rasters at once for the throughput.
pub fn planner(
    model: &crate::model::FlowModel,
    params: crate::model::ParamCount,
    device: tch::Device,
    solvers: &[crate::model::Solver],
    nfes: &[usize],
    plans: usize,
    batch: usize,
) -> Result<PlannerBench, crate::model::ModelError> {
    use tch::{Kind, Tensor};
    let cfg = &model.config;
    let n = cfg.raster_px;
    let mut rng = crate::rng::SplitMix64::new(1);
    let bytes: Vec<u8> = (0..(4 * n * n * batch.max(1) as i64))
        .map(|_| if rng.unit() < 0.1 { 200 } else { 0 })
        .collect();
    let all = Tensor::from_slice(&bytes)
        .view([batch.max(1) as i64, 4, n, n])
        .to_device(device);
    let one = all.narrow(0, 0, 1);
    let sync = || {
        if let tch::Device::Cuda(i) = device {
            tch::Cuda::synchronize(i as i64);
        }
    };
    let mut rows = Vec::new();
    for &solver in solvers {
        for &nfe in nfes {
            let Ok(steps) = solver.steps_for(nfe) else {
                continue;
            };
            let (mut enc, mut ode, mut total) = (Vec::new(), Vec::new(), Vec::new());
            let mut ode_uncached = Vec::new();
            let (mut native_enc, mut native_ode, mut native_total) =
                (Vec::new(), Vec::new(), Vec::new());
            let one_bytes = &bytes[..(4 * n * n) as usize];
            let native_runs = device == tch::Device::Cpu && model.kind() == Kind::Float;
            let mut native_cache =
                crate::model::TimeShifts::new(crate::model::InferencePath::Native);
            // The planner's path keeps the time shifts across plans; the uncached one computes
            // them in every U-Net call; the native one runs the ODE without libtorch. Plans
            // alternate between the three, side by side.
            let mut shifts = crate::model::TimeShifts::default();
            for k in 0..plans + 3 {
                if native_runs {
                    let t0 = Instant::now();
                    let ctx = model.native_state(&mut native_cache)?.condition(one_bytes);
                    let t_enc = t0.elapsed().as_secs_f64();
                    let z = model.ode_native(&[ctx], solver, steps, &mut native_cache)?;
                    std::hint::black_box(&z);
                    let t = t0.elapsed().as_secs_f64();
                    if k >= 3 {
                        native_enc.push(1e3 * t_enc);
                        native_ode.push(1e3 * (t - t_enc));
                        native_total.push(1e3 * t);
                    }
                }
                for cached in [true, false] {
                    let t0 = Instant::now();
                    let (t_enc, z) = tch::no_grad(|| {
                        let ctx = model.condition(&one, crate::model::Rows::Invariant);
                        sync();
                        let t_enc = t0.elapsed().as_secs_f64();
                        let x0 = Tensor::zeros([1, 2, cfg.horizon], (model.kind(), device));
                        let z = solver.integrate(x0, steps, |x, t| {
                            if cached {
                                model.velocity_cached(x, t as f32, &ctx, &mut shifts)
                            } else {
                                model.velocity(x, &[t as f32], &ctx)
                            }
                        });
                        (t_enc, z.to_device(tch::Device::Cpu).to_kind(Kind::Float))
                    });
                    let _: Vec<f32> = Vec::<f32>::try_from(z.view([-1]))?;
                    let t = t0.elapsed().as_secs_f64();
                    if k < 3 {
                        continue;
                    }
                    if cached {
                        enc.push(1e3 * t_enc);
                        ode.push(1e3 * (t - t_enc));
                        total.push(1e3 * t);
                    } else {
                        ode_uncached.push(1e3 * (t - t_enc));
                    }
                }
            }
            let t0 = Instant::now();
            let z = model.sample(&all, solver, nfe)?;
            let _ = z.to_device(tch::Device::Cpu);
            let batched_plans_per_sec = batch.max(1) as f64 / t0.elapsed().as_secs_f64();
            let (e, o, t) = (percentiles(enc), percentiles(ode), percentiles(total));
            let native = native_runs.then(|| {
                let (no, nt) = (percentiles(native_ode), percentiles(native_total));
                let ne = percentiles(native_enc);
                NativeBench {
                    encoder_speedup: Some(e.median / ne.median),
                    encoder_ms: Some(ne),
                    ode_ms: no,
                    total_ms: nt,
                    ode_speedup: o.median / no.median,
                    plan_speedup: t.median / nt.median,
                    against_roof: None,
                }
            });
            rows.push(PlannerBenchRow {
                native,
                against_roof: None,
                solver,
                nfe,
                encoder_ms: e,
                ode_ms: o,
                ode_uncached_ms: percentiles(ode_uncached),
                ode_share: o.median / t.median,
                total_ms: t,
                batched_plans_per_sec,
            });
        }
    }
    let flops = crate::model::flops::count(cfg);
    let roof = (device == tch::Device::Cpu).then(|| roof(&[tch::get_num_threads()], 2.0));
    let kind = if model.kind() == Kind::BFloat16 {
        "bf16"
    } else {
        "float"
    };
    if let Some(gf) = roof
        .as_ref()
        .and_then(|r| r.gflops(tch::get_num_threads(), kind))
    {
        against_roof(&mut rows, &flops, gf);
    }
    Ok(PlannerBench {
        flops,
        roof,
        preset: cfg.preset,
        device: format!("{device:?}"),
        threads: tch::get_num_threads(),
        kind: format!("{:?}", model.kind()),
        params,
        plans,
        batch,
        rows,
    })
}

/// Each row's plans (libtorch's and the native one's) as a share of the roof of `gflops`.
fn against_roof(rows: &mut [PlannerBenchRow], flops: &crate::model::flops::Flops, gflops: f64) {
    for r in rows {
        let plan = flops.plan(r.nfe);
        r.against_roof = Some(AgainstRoof::new(plan, r.total_ms.median / 1e3, gflops));
        if let Some(n) = &mut r.native {
            n.against_roof = Some(AgainstRoof::new(plan, n.total_ms.median / 1e3, gflops));
        }
    }
}

/// Random rasters and smooth controls: a data source that costs nothing, so a training step is
/// timed alone.
#[derive(Debug)]
struct Synthetic {
    rasters: tch::Tensor,
    controls: tch::Tensor,
}

impl crate::model::train::BatchSource for Synthetic {
    fn train_batch(
        &mut self,
        _step: u64,
        _batch: usize,
    ) -> Result<crate::model::train::Batch, String> {
        Ok(crate::model::train::Batch {
            raster_u8: self.rasters.shallow_clone(),
            controls: self.controls.shallow_clone(),
        })
    }
    fn validation(&mut self, batch: usize) -> Result<Vec<crate::model::train::Batch>, String> {
        Ok(vec![self.train_batch(0, batch)?])
    }
    fn describe(&self) -> String {
        "synthetic".to_owned()
    }
    fn frames(&self) -> (u64, u64) {
        (0, 0)
    }
}

#[derive(Debug, Clone, serde::Serialize)]
pub struct TrainStepBench {
    pub preset: crate::model::Preset,
    /// The forward pass under bf16 autocast (`bench train-step --bf16` times both).
    pub bf16: bool,
    pub batch: usize,
    pub threads: i32,
    pub steps: usize,
    /// Median time of one optimizer step (forward, backward, clipping, AdamW), ms.
    pub step_ms: Percentiles,
    pub samples_per_sec: f64,
    /// FLOPs per sample from the config ([`crate::model::flops`]).
    pub flops: crate::model::flops::Flops,
    /// The host's roof at this thread count, measured in this run.
    pub roof: Roof,
    /// The median step's GFLOP/s against it.
    pub against_roof: AgainstRoof,
    /// The medians of each phase of a step, ms: data wait, forward, backward, optimizer.
    pub phase_ms: crate::model::train::PhaseSecs,
    /// Of the forward pass: the encoder and the attention keys and values alone (the rest is
    /// the U-Net and the loss), ms, median.
    pub encoder_forward_ms: f64,
}

/// The time of one training step of `preset` at `batch` on the CPU, on synthetic data, over
/// `steps` steps after 3 warm-up steps.
pub fn train_step(
    preset: crate::model::Preset,
    batch: usize,
    steps: usize,
    bf16: bool,
) -> Result<TrainStepBench, crate::model::ModelError> {
    use crate::model::train::{TrainConfig, Trainer};
    let cfg = crate::model::ModelConfig::preset(preset);
    let n = cfg.raster_px;
    let mut rng = crate::rng::SplitMix64::new(2);
    let bytes: Vec<u8> = (0..(4 * n * n * batch as i64))
        .map(|_| if rng.unit() < 0.1 { 200 } else { 0 })
        .collect();
    let controls: Vec<f32> = (0..batch * crate::protocol::HORIZON * 2)
        .map(|i| (i as f32 * 0.01).sin() * 0.5)
        .collect();
    let mut src = Synthetic {
        rasters: tch::Tensor::from_slice(&bytes).view([batch as i64, 4, n, n]),
        controls: tch::Tensor::from_slice(&controls).view([
            batch as i64,
            crate::protocol::HORIZON as i64,
            2,
        ]),
    };
    let dir = tempfile::tempdir().map_err(|err| crate::model::ModelError::Io {
        path: std::env::temp_dir(),
        err,
    })?;
    let run = TrainConfig {
        steps: (steps + 3) as u64,
        batch,
        val_every: u64::MAX,
        checkpoint_every: u64::MAX,
        bf16,
        ..TrainConfig::default()
    };
    let mut t = Trainer::new(dir.path(), cfg, run, tch::Device::Cpu)?;
    let mut times = Vec::new();
    let mut phases: [Vec<f64>; 4] = Default::default();
    let mut last = Instant::now();
    let never = std::sync::atomic::AtomicBool::new(false);
    t.run(&mut src, &never, &mut |p| {
        let now = Instant::now();
        if p.step > 3 {
            times.push(1e3 * (now - last).as_secs_f64());
            let ph = p.phase_secs;
            for (v, x) in phases
                .iter_mut()
                .zip([ph.data, ph.forward, ph.backward, ph.optimizer])
            {
                v.push(1e3 * x);
            }
        }
        last = now;
    })?;
    let step_ms = percentiles(times);
    let [data, forward, backward, optimizer] = phases.map(|v| percentiles(v).median);
    let mut encoder = Vec::new();
    for k in 0..steps + 3 {
        let t0 = Instant::now();
        let ctx = t.model.condition(&src.rasters, crate::model::Rows::Fast);
        drop(ctx);
        if k >= 3 {
            encoder.push(1e3 * t0.elapsed().as_secs_f64());
        }
    }
    let flops = crate::model::flops::count(&crate::model::ModelConfig::preset(preset));
    let threads = tch::get_num_threads();
    let roof = roof(&[threads], 2.0);
    let against_roof = AgainstRoof::new(
        flops.train_sample() * batch as f64,
        step_ms.median / 1e3,
        roof.gflops(threads, "float").unwrap_or(f64::NAN),
    );
    Ok(TrainStepBench {
        preset,
        bf16,
        batch,
        threads,
        steps,
        samples_per_sec: batch as f64 / (step_ms.median / 1e3),
        step_ms,
        flops,
        roof,
        against_roof,
        phase_ms: crate::model::train::PhaseSecs {
            data,
            forward,
            backward,
            optimizer,
        },
        encoder_forward_ms: percentiles(encoder).median,
    })
}

/// One arm of [`sweep`]: the same evaluation without or with the planner server.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SweepArm {
    pub planner_server: bool,
    pub episodes: usize,
    /// Wall-clock seconds from the first worker's start to the last record.
    pub secs: f64,
    pub episodes_per_min: f64,
    pub episodes_per_min_per_worker: f64,
    pub server: Option<crate::planner::server::ServerStats>,
}

#[derive(Debug, Clone, serde::Serialize)]
pub struct SweepBench {
    pub jobs: usize,
    pub server_wait_ms: f64,
    pub settings: crate::eval::EvalSettings,
    pub without: SweepArm,
    pub with: SweepArm,
    /// Episodes per minute with the server over without.
    pub speedup: f64,
}

#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    #[error(transparent)]
    Eval(#[from] crate::eval::EvalError),
    #[error("{0}")]
    Differ(String),
}

/// Sweep throughput without and with the planner server: the evaluation `settings` run into two
/// fresh folders under `scratch`, one after the other, in `jobs` workers. The two must write the
/// same `episodes.jsonl` bytes (the server batches, it changes no plan); that they differ is an
/// error naming the first episode that does.
pub fn sweep(
    root: &Path,
    scratch: &Path,
    settings: &crate::eval::EvalSettings,
    jobs: usize,
    exe: &Path,
    server_wait: std::time::Duration,
    on_progress: &mut dyn FnMut(bool, crate::eval::Progress),
) -> Result<SweepBench, SweepError> {
    let mut arms = Vec::new();
    let mut jsonl = Vec::new();
    for with_server in [false, true] {
        let out = scratch.join(if with_server { "with" } else { "without" });
        // A fresh arm: eval's restart clears what an earlier sweep left, under the folder's lock,
        // so a sweep running there already keeps its files.
        let run = crate::eval::EvalRun {
            jobs,
            exe,
            planner_server: with_server.then_some(server_wait),
            restart: true,
        };
        let r = crate::eval::eval(root, &out, settings, &run, &mut |p| {
            on_progress(with_server, p)
        })?;
        let (per_min, per_worker) = r.episodes_per_min();
        arms.push(SweepArm {
            planner_server: with_server,
            episodes: r.ran,
            secs: r.ran_secs,
            episodes_per_min: per_min,
            episodes_per_min_per_worker: per_worker,
            server: r.server,
        });
        let path = out.join("episodes.jsonl");
        jsonl.push(
            std::fs::read_to_string(&path).map_err(|e| crate::eval::EvalError::Io {
                path: path.display().to_string(),
                cause: e.to_string(),
            })?,
        );
    }
    if jsonl[0] != jsonl[1] {
        let first = jsonl[0]
            .lines()
            .zip(jsonl[1].lines())
            .find(|(a, b)| a != b)
            .map_or("a missing line".to_owned(), |(a, _)| {
                a.chars().take(160).collect::<String>()
            });
        return Err(SweepError::Differ(format!(
            "the planner server changed an episode: {first}"
        )));
    }
    let with = arms.pop().expect("two arms");
    let without = arms.pop().expect("two arms");
    Ok(SweepBench {
        jobs,
        server_wait_ms: server_wait.as_secs_f64() * 1000.0,
        settings: settings.clone(),
        speedup: with.episodes_per_min / without.episodes_per_min,
        without,
        with,
    })
}

/// One GEMM timing of `bench roof`.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct GemmRow {
    /// `large` (1024^3) or the model shape it stands for.
    pub shape: String,
    pub m: i64,
    pub k: i64,
    pub n: i64,
    pub threads: i32,
    /// float or bf16.
    pub kind: String,
    pub gflops: f64,
}

/// This host's peak, measured in the process that reports against it.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Roof {
    pub cpu: String,
    /// The CPU's bf16 units (from /proc/cpuinfo): AMX tiles, AVX-512 BF16.
    pub amx_bf16: bool,
    pub avx512_bf16: bool,
    pub rows: Vec<GemmRow>,
}

impl Roof {
    /// The fp32 (or bf16) roof for `threads`: the large GEMM's GFLOP/s.
    pub fn gflops(&self, threads: i32, kind: &str) -> Option<f64> {
        self.rows
            .iter()
            .find(|r| r.shape == "large" && r.threads == threads && r.kind == kind)
            .map(|r| r.gflops)
    }

    /// Whether bf16 has units of its own here (where `train --bf16 auto` picks it).
    pub fn has_bf16_units(&self) -> bool {
        self.amx_bf16 || self.avx512_bf16
    }
}

/// GFLOP/s of `[m, k] x [k, n]` on the CPU: the best of 5 rounds of at least `secs` / 5 each
/// (a roof is what the host can do; a shared host's slower rounds say nothing about it).
fn gemm_gflops(m: i64, k: i64, n: i64, kind: tch::Kind, secs: f64) -> f64 {
    use tch::{Device, Tensor};
    let a = Tensor::randn([m, k], (kind, Device::Cpu));
    let b = Tensor::randn([k, n], (kind, Device::Cpu));
    let mut c = a.matmul(&b);
    let flop = 2.0 * (m * k * n) as f64;
    let mut rates = Vec::new();
    for _ in 0..5 {
        let t0 = Instant::now();
        let mut reps = 0u64;
        while t0.elapsed().as_secs_f64() < secs / 5.0 || reps < 2 {
            c = a.matmul(&b);
            reps += 1;
        }
        rates.push(flop * reps as f64 / t0.elapsed().as_secs_f64() / 1e9);
    }
    drop(c);
    rates.into_iter().fold(0.0, f64::max)
}

/// The GEMM shapes of the small preset that stand beside the large one: its heaviest encoder
/// convolution at batch 32 as im2col (48 -> 48, 3x3 on 24 x 24), and a U-Net convolution of one
/// plan (96 -> 96, k3 over 32 steps).
pub const MODEL_GEMMS: [(&str, i64, i64, i64); 2] = [
    ("encoder conv, batch 32", 32 * 24 * 24, 48 * 9, 48),
    ("U-Net conv, one plan", 32, 96 * 3, 96),
];

/// `bench roof`: fp32 GEMM GFLOP/s at 1024^3 and at the model's shapes, for each thread count,
/// and bf16 at 512^3. Restores libtorch's thread count.
pub fn roof(threads: &[i32], secs: f64) -> Roof {
    let before = tch::get_num_threads();
    let (cpu, amx_bf16, avx512_bf16) = crate::runtime::cpu_bf16_units();
    let mut rows = Vec::new();
    for &t in threads {
        tch::set_num_threads(t.max(1));
        let mut shapes = vec![("large", 1024, 1024, 1024)];
        shapes.extend(MODEL_GEMMS);
        for (shape, m, k, n) in shapes {
            rows.push(GemmRow {
                shape: shape.to_owned(),
                m,
                k,
                n,
                threads: t,
                kind: "float".to_owned(),
                gflops: gemm_gflops(m, k, n, tch::Kind::Float, secs),
            });
        }
        // 512^3: a CPU without bf16 units emulates it a hundred times slower than fp32.
        rows.push(GemmRow {
            shape: "large".to_owned(),
            m: 512,
            k: 512,
            n: 512,
            threads: t,
            kind: "bf16".to_owned(),
            gflops: gemm_gflops(512, 512, 512, tch::Kind::BFloat16, secs),
        });
    }
    tch::set_num_threads(before);
    Roof {
        cpu,
        amx_bf16,
        avx512_bf16,
        rows,
    }
}

/// Achieved GFLOP/s against the same run's roof.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct AgainstRoof {
    /// FLOPs of one plan or one training sample ([`crate::model::flops`]).
    pub flops: f64,
    pub gflops: f64,
    /// The roof of this thread count and kind, measured in this run.
    pub roof_gflops: f64,
    pub roof_ratio: f64,
}

impl AgainstRoof {
    pub fn new(flops: f64, secs: f64, roof_gflops: f64) -> Self {
        let gflops = flops / secs / 1e9;
        AgainstRoof {
            flops,
            gflops,
            roof_gflops,
            roof_ratio: gflops / roof_gflops,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{InferencePath, Preset, Solver};

    #[test]
    fn the_committed_planner_bench_reads_typed_for_latency_auto() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("results/bench/planner.json");
        let at = |nfe, inference| {
            measured_latency_ms(&path, Preset::Small, Solver::Euler, nfe, inference)
        };
        assert_eq!(at(10, InferencePath::Tch), Ok(Some(14.486716)));
        assert_eq!(at(3, InferencePath::Tch), Ok(None));
        assert_eq!(at(10, InferencePath::Native), Ok(Some(6.998149000000001)));
        let both = Path::new(env!("CARGO_MANIFEST_DIR")).join("results/bench/planner_native.json");
        let ms = |inference| {
            measured_latency_ms(&both, Preset::Small, Solver::Euler, 10, inference)
                .expect("reads")
                .expect("a row")
        };
        let (n, t) = (ms(InferencePath::Native), ms(InferencePath::Tch));
        assert!(n < t, "native {n} ms against libtorch {t} ms");
        let dir = tempfile::tempdir().expect("tempdir");
        let bad = dir.path().join("planner.json");
        std::fs::write(&bad, "{\"preset\": 3}").expect("write");
        let err = measured_latency_ms(&bad, Preset::Small, Solver::Euler, 10, InferencePath::Tch)
            .expect_err("a file that is no bench output");
        assert!(err.contains(&bad.display().to_string()), "{err}");
    }
}
