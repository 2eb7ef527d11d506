//! Helpers shared by the integration tests: the checkout root, quiet scenarios, one
//! spawn-and-step harness for closed-loop episodes in real SUMO, and golden-file comparison.
// Each test binary compiles its own copy of this module and uses only part of it.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use flowsim::runtime::Runtime;
use flowsim::scenario::Scenario;
use flowsim::sim::runner::LoadedScenario;
use flowsim::sim::{Driver, EgoRoute, EpisodeContext, Observer, Outcome, SimState};
use flowsim::traffic::{EgoPlacement, SumoTraffic, TrafficBackend};
use flowsim::vehicle::{EgoState, Kinematic, VehicleModel, VehicleParams};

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

/// The ego route of one of the scenario's routes.
pub fn route(loaded: &LoadedScenario, route_id: &str) -> EgoRoute {
    let spec = loaded.scenario.route(route_id).expect("route id");
    EgoRoute::new(&loaded.map, &spec.edges).expect("ego route")
}

/// Where the ego enters an episode of [`drive`] and how long the episode may last.
#[derive(Debug, Clone, Copy)]
pub struct Spawn {
    /// Arc length along the route of the ego's centre.
    pub s_m: f64,
    pub speed_mps: f64,
    /// SUMO's seed: it draws the speed factors of the cars a test adds, so a test that times a
    /// meeting keeps the seed it was tuned with.
    pub seed: u64,
    /// Steps of traffic alone before the ego spawns, so that a car a test adds first can get
    /// ahead.
    pub pre_steps: u64,
    /// Closed-loop steps after the spawn, at most.
    pub steps: u64,
}

/// Starts SUMO on `loaded`, spawns the ego per `spawn` on `route`, and steps `driver` through
/// the exact kinematic bicycle (so expectations can be computed by hand) until an outcome or
/// `spawn.steps`. `each(traffic, k)` runs before every step k, the pre-spawn steps included (k
/// counts from 0 at the first of those), so a test adds its cars at k == 0.
pub fn drive(
    loaded: &LoadedScenario,
    route: &EgoRoute,
    spawn: Spawn,
    driver: &mut dyn Driver,
    observers: &mut [&mut dyn Observer],
    each: &mut dyn FnMut(&mut SumoTraffic, u64),
) -> Option<Outcome> {
    let rt = Runtime::discover().expect("venv");
    // The demand horizon only bounds background traffic, which quiet scenarios have none of.
    let horizon_secs = 300.0;
    let mut traffic = SumoTraffic::start(
        &rt,
        &loaded.root,
        &loaded.scenario,
        &loaded.map,
        spawn.seed,
        horizon_secs,
    )
    .expect("start SUMO");
    let params = VehicleParams::mid_size_suv();
    let p = route.centerline.point_at(spawn.s_m);
    let ego = EgoState {
        x_m: p.x,
        y_m: p.y,
        heading_rad: route.centerline.heading_at(spawn.s_m),
        speed_mps: spawn.speed_mps,
    };
    for k in 0..spawn.pre_steps {
        each(&mut traffic, k);
        traffic.step(None).expect("step");
    }
    // SUMO places a vehicle only after a first step.
    traffic.step(None).expect("first step");
    traffic
        .spawn_ego(
            &route.edges,
            &EgoPlacement {
                center: p,
                heading_rad: ego.heading_rad,
                speed_mps: spawn.speed_mps,
                length_m: params.length_m,
            },
        )
        .expect("spawn ego");
    let mut vehicle = Kinematic::new(&params);
    vehicle.reset(&ego);
    let mut state = SimState::new(ego, spawn.s_m, traffic.frame().time_secs);
    let ctx = EpisodeContext {
        scenario: &loaded.scenario,
        map: &loaded.map,
        route,
        params,
        drivable: &loaded.drivable,
    };
    driver
        .begin_episode(&flowsim::sim::EpisodeStart {
            map: ctx.map,
            route,
            params: &ctx.params,
        })
        .expect("begin episode");
    for k in spawn.pre_steps..spawn.pre_steps + spawn.steps {
        each(&mut traffic, k);
        if let Some(o) = flowsim::sim::step(
            &mut state,
            &ctx,
            &mut traffic,
            driver,
            &mut vehicle,
            observers,
        ) {
            return Some(o);
        }
    }
    None
}

/// `NAME.actual.EXT` beside `NAME.EXT`.
fn actual_path(golden: &Path) -> PathBuf {
    let stem = golden
        .file_stem()
        .and_then(|s| s.to_str())
        .expect("golden name");
    let name = match golden.extension().and_then(|e| e.to_str()) {
        Some(ext) => format!("{stem}.actual.{ext}"),
        None => format!("{stem}.actual"),
    };
    golden.with_file_name(name)
}

/// Compares `actual` with `tests/golden/REL`; `FLOWSIM_UPDATE_GOLDEN=1` rewrites the golden
/// instead. On a mismatch (or a missing golden) it writes `actual` to `NAME.actual.EXT` beside
/// the golden, so it can be inspected or copied over, and returns a message naming both files.
pub fn golden_mismatch(rel: &str, actual: &[u8]) -> Option<String> {
    let path = root().join("tests/golden").join(rel);
    let actual_file = actual_path(&path);
    if std::env::var_os("FLOWSIM_UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
        std::fs::write(&path, actual).expect("write golden");
        let _ = std::fs::remove_file(&actual_file);
        return None;
    }
    let kept = std::fs::read(&path).ok();
    if kept.as_deref() == Some(actual) {
        // A leftover from an earlier failure would pass for this run's output.
        let _ = std::fs::remove_file(&actual_file);
        return None;
    }
    std::fs::write(&actual_file, actual).expect("write actual");
    let what = match &kept {
        None => "is missing".to_owned(),
        Some(kept) => match (std::str::from_utf8(kept), std::str::from_utf8(actual)) {
            (Ok(k), Ok(a)) => {
                let (k, a): (Vec<&str>, Vec<&str>) = (k.lines().collect(), a.lines().collect());
                match (0..k.len().max(a.len())).find(|&i| k.get(i) != a.get(i)) {
                    Some(i) => format!(
                        "differs first at line {}: {:?}, actual {:?}",
                        i + 1,
                        k.get(i),
                        a.get(i)
                    ),
                    None => "differs in line endings".to_owned(),
                }
            }
            _ => "differs".to_owned(),
        },
    };
    Some(format!(
        "{} {what}; actual output in {} (FLOWSIM_UPDATE_GOLDEN=1 regenerates the golden)",
        path.display(),
        actual_file.display()
    ))
}

/// Panics with every mismatch of `goldens` (REL, actual), after writing each actual output.
#[track_caller]
pub fn assert_goldens(goldens: impl IntoIterator<Item = (String, Vec<u8>)>) {
    let bad: Vec<String> = goldens
        .into_iter()
        .filter_map(|(rel, actual)| golden_mismatch(&rel, &actual))
        .collect();
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
