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
                width_m: params.width_m,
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

/// A way of [`osm_xml`]: id, node ids, tags.
pub type OsmWay<'a> = (i64, &'a [i64], &'a [(&'a str, &'a str)]);

/// An OSM XML extract from local coordinates: nodes `(id, x_m east, y_m north)` around
/// (`lat0_deg`, `lon0_deg`), and ways `(id, node ids, tags)`. Tests make their own extracts.
pub fn osm_xml(
    lat0_deg: f64,
    lon0_deg: f64,
    nodes: &[(i64, f64, f64)],
    ways: &[OsmWay<'_>],
) -> String {
    osm_xml_tagged(lat0_deg, lon0_deg, nodes, &[], ways)
}

/// [`osm_xml`] with tags on some nodes: `(node id, tags)`.
pub fn osm_xml_tagged(
    lat0_deg: f64,
    lon0_deg: f64,
    nodes: &[(i64, f64, f64)],
    node_tags: &[(i64, &[(&str, &str)])],
    ways: &[OsmWay<'_>],
) -> String {
    let m_per_deg_lat = flowsim::osm::M_PER_DEG_LAT;
    let m_per_deg_lon = m_per_deg_lat * lat0_deg.to_radians().cos();
    let mut xml =
        String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<osm version=\"0.6\">\n");
    for (id, x, y) in nodes {
        xml.push_str(&format!(
            "<node id=\"{id}\" lat=\"{:.7}\" lon=\"{:.7}\">",
            lat0_deg + y / m_per_deg_lat,
            lon0_deg + x / m_per_deg_lon
        ));
        for (_, tags) in node_tags.iter().filter(|(n, _)| n == id) {
            for (k, v) in tags.iter() {
                xml.push_str(&format!("<tag k=\"{k}\" v=\"{v}\"/>"));
            }
        }
        xml.push_str("</node>\n");
    }
    for (id, refs, tags) in ways {
        xml.push_str(&format!("<way id=\"{id}\">"));
        for r in refs.iter() {
            xml.push_str(&format!("<nd ref=\"{r}\"/>"));
        }
        for (k, v) in tags.iter() {
            xml.push_str(&format!("<tag k=\"{k}\" v=\"{v}\"/>"));
        }
        xml.push_str("</way>\n");
    }
    xml.push_str("</osm>\n");
    xml
}

/// The box `[x0, y0] .. [x1, y1]` m around (`lat0_deg`, `lon0_deg`) as `W,S,E,N`.
pub fn local_bbox(lat0_deg: f64, lon0_deg: f64, x0: f64, y0: f64, x1: f64, y1: f64) -> String {
    let m_per_deg_lat = flowsim::osm::M_PER_DEG_LAT;
    let m_per_deg_lon = m_per_deg_lat * lat0_deg.to_radians().cos();
    format!(
        "{:.6},{:.6},{:.6},{:.6}",
        lon0_deg + x0 / m_per_deg_lon,
        lat0_deg + y0 / m_per_deg_lat,
        lon0_deg + x1 / m_per_deg_lon,
        lat0_deg + y1 / m_per_deg_lat
    )
}

/// A project root of its own (`scenarios/` and the `Cargo.toml` marker), so that what
/// `scenarios new` writes stays out of the repository; the shipped models are linked in.
pub fn scratch_project() -> tempfile::TempDir {
    let project = tempfile::tempdir().expect("tempdir");
    std::fs::create_dir_all(project.path().join("scenarios")).expect("scenarios/");
    std::fs::write(project.path().join("Cargo.toml"), "").expect("marker");
    std::os::unix::fs::symlink(root().join("models"), project.path().join("models"))
        .expect("models link");
    project
}

/// Fails the test with the command's stderr unless it exited 0.
#[track_caller]
pub fn assert_success(out: &std::process::Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Fails the test unless the command failed with every one of `says` in its stderr.
#[track_caller]
pub fn assert_refused(out: &std::process::Output, says: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "exited 0: {err}");
    for s in says {
        assert!(err.contains(s), "no {s:?} in: {err}");
    }
}

/// Runs the binary in `dir` with `args`.
pub fn flowsim_in(dir: &Path, args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_flowsim"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("flowsim runs")
}

/// An expert eval of parma_street_01's inits 0 and 5 (shard 0/5) in `out` with `jobs` workers,
/// its stdout discarded and its stderr piped.
pub fn street_eval(out: &Path, jobs: &str) -> std::process::Command {
    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_flowsim"));
    c.args([
        "eval",
        "--split",
        "id",
        "--scenario",
        "parma_street_01",
        "--driver",
        "expert",
        "--shard",
        "0/5",
        "--jobs",
        jobs,
        "--out",
    ])
    .arg(out)
    .current_dir(root())
    .stdout(std::process::Stdio::null())
    .stderr(std::process::Stdio::piped());
    c
}

/// `../shared/fixtures/real_osm`, the real extracts kept outside the repository; `None` (saying
/// SKIPPED) where they are absent, except on CI (the `CI` variable set), which has them.
pub fn real_osm_fixtures() -> Option<PathBuf> {
    let dir = root().join("../shared/fixtures/real_osm");
    if dir.is_dir() {
        return Some(dir);
    }
    if std::env::var_os("CI").is_some() {
        panic!(
            "{} is absent, and CI has it beside the clone",
            dir.display()
        );
    }
    eprintln!("SKIPPED: {} is absent", dir.display());
    None
}
