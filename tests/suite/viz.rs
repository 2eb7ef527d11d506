//! rerun debugging: an episode saved to .rrd and read back with the venv's `rerun rrd print`
//! holds the expected entity paths and one ego row per step.
use crate::common;

use std::collections::BTreeMap;

use flowsim::bev::{RasterSpec, StaticLayers};
use flowsim::runtime::Runtime;
use flowsim::scenario::Scenario;
use flowsim::sim::runner::LoadedScenario;
use flowsim::vehicle::VehicleParams;
use flowsim::viz::{RerunLogger, Sink};

#[test]
fn an_episode_saved_to_rrd_reads_back_with_its_entities_and_steps() {
    let rt = Runtime::discover().expect("venv");
    let root = common::root();
    let (s, _) = Scenario::resolve("parma_crossroad_05").expect("scenario");
    let loaded = LoadedScenario::load(&root, s).expect("load");
    let (_, route) = loaded.initial(0).expect("route");
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("episode.rrd");
    let layers = StaticLayers::build(&loaded.map, &route.lanes.lanes, RasterSpec::TINY, 0);
    let bev_every = 20;
    let mut logger = RerunLogger::new(
        &rt,
        &Sink::Save(path.clone()),
        &loaded.map,
        &route,
        layers,
        bev_every,
        VehicleParams::mid_size_suv(),
    )
    .expect("logger");
    let summary = loaded
        .run(
            &rt,
            0,
            None,
            &mut flowsim::planner::LaneFollower::default(),
            &mut flowsim::vehicle::Kinematic::new(&VehicleParams::mid_size_suv()),
            &mut [&mut logger],
        )
        .expect("episode");
    logger.flush().expect("flush");
    assert!(logger.error().is_none(), "{:?}", logger.error());
    drop(logger);
    let out = std::process::Command::new(rt.venv_bin("rerun"))
        .args(["rrd", "print"])
        .arg(&path)
        .env("RERUN_ANALYTICS", "0")
        .output()
        .expect("rerun rrd print");
    common::assert_success(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    // "Chunk(...) with N rows (...) - /entity - data columns: [...]"
    let mut rows: BTreeMap<String, u64> = BTreeMap::new();
    for line in text.lines().filter(|l| l.starts_with("Chunk(")) {
        let n: u64 = line
            .split(" with ")
            .nth(1)
            .and_then(|r| r.split(' ').next())
            .and_then(|v| v.parse().ok())
            .expect("row count");
        let entity = line.split(" - ").nth(1).expect("entity").to_owned();
        *rows.entry(entity).or_default() += n;
    }
    for entity in [
        "/world/map/lanes",
        "/world/map/drivable",
        "/world/map/stop_lines",
        "/world/map/crossings",
        "/world/route",
        "/world/ego",
        "/world/agents",
        "/world/lights",
        "/world/plan",
        "/world/path",
        "/bev/composite",
        "/bev/obstacles",
        "/bev/drivable",
        "/bev/route",
        "/bev/regulations",
        "/scalars/speed_mps",
        "/scalars/accel_mps2",
        "/scalars/kappa_per_m",
        "/scalars/jerk_mps3",
        "/scalars/route_progress_m",
        "/events",
    ] {
        assert!(
            rows.contains_key(entity),
            "{entity} missing; have {:?}",
            rows.keys().collect::<Vec<_>>()
        );
    }
    assert!(summary.steps > 100, "{summary:?}");
    assert_eq!(rows["/world/ego"], summary.steps, "one ego row per step");
    assert_eq!(rows["/scalars/speed_mps"], summary.steps);
    assert_eq!(
        rows["/bev/composite"],
        summary.steps.div_ceil(bev_every),
        "BEV decimated to every {bev_every} steps"
    );
}

#[test]
fn with_the_learned_planner_rerun_logs_the_raster_it_planned_from_every_step() {
    let rt = Runtime::discover().expect("venv");
    let root = common::root();
    let (s, _) = Scenario::resolve("parma_street_01").expect("scenario");
    let mut loaded = LoadedScenario::load(&root, s).expect("load");
    loaded.scenario.max_duration_secs = 1.5;
    let (_, route) = loaded.initial(0).expect("route");
    let model = tempfile::tempdir().expect("tempdir");
    let vs = tch::nn::VarStore::new(tch::Device::Cpu);
    let cfg = flowsim::model::ModelConfig::preset(flowsim::model::Preset::Tiny);
    let _m = flowsim::model::FlowModel::new(&vs.root(), cfg.clone());
    flowsim::model::save(model.path(), &vs, &cfg).expect("save");
    let mut planner = flowsim::planner::flow::FlowPlanner::load(
        model.path(),
        tch::Device::Cpu,
        flowsim::model::Solver::Euler,
        1,
    )
    .expect("planner");
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("episode.rrd");
    // The logger's own layers (small preset, every 20 steps) go unused: the plans carry rasters.
    let layers = StaticLayers::build(&loaded.map, &route.lanes.lanes, RasterSpec::SMALL, 0);
    let mut logger = RerunLogger::new(
        &rt,
        &Sink::Save(path.clone()),
        &loaded.map,
        &route,
        layers,
        20,
        VehicleParams::mid_size_suv(),
    )
    .expect("logger");
    let summary = loaded
        .run(
            &rt,
            0,
            None,
            &mut planner,
            &mut flowsim::vehicle::Kinematic::new(&VehicleParams::mid_size_suv()),
            &mut [&mut logger],
        )
        .expect("episode");
    logger.flush().expect("flush");
    drop(logger);
    let out = std::process::Command::new(rt.venv_bin("rerun"))
        .args(["rrd", "print"])
        .arg(&path)
        .env("RERUN_ANALYTICS", "0")
        .output()
        .expect("rerun rrd print");
    let text = String::from_utf8_lossy(&out.stdout);
    let bev_rows: u64 = text
        .lines()
        .filter(|l| l.starts_with("Chunk(") && l.contains(" - /bev/composite"))
        .filter_map(|l| {
            l.split(" with ")
                .nth(1)?
                .split(' ')
                .next()?
                .parse::<u64>()
                .ok()
        })
        .sum();
    assert!(summary.steps >= 20, "{summary:?}");
    assert_eq!(bev_rows, summary.steps, "one planner raster per step");
}
