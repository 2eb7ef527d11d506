//! Grade separation on a net the test makes itself: road A runs west-east on the ground, road B
//! runs south-north over it on a bridge (`bridge=yes`, `layer=1`) without meeting it. Traffic on
//! the bridge never collides with a car below it, and neither level is drawn into the other's
//! raster or drivable area.
use std::path::Path;

use flowsim::bev::{self, Bev, FrameInput, RasterSpec, StaticLayers};
use flowsim::geom::Pose2;
use flowsim::map::{LEVEL_HEIGHT_M, Map};
use flowsim::scenario::Scenario;
use flowsim::sim::runner::LoadedScenario;
use flowsim::sim::{Driver, DriverError, EpisodeStart, Observation, Observer, Plan, StepRecord};
use flowsim::traffic::TrafficBackend;
use flowsim::vehicle::Control;

use crate::common;

/// The overpass around 45 N 10 E: A from x = -200 to 200 m at y = 0; B from y = -250 to 250 m
/// at x = 0, its middle 120 m a bridge.
fn overpass_project() -> tempfile::TempDir {
    let road: &[(&str, &str)] = &[("highway", "primary"), ("lanes", "2"), ("maxspeed", "50")];
    let bridge: &[(&str, &str)] = &[
        ("highway", "primary"),
        ("lanes", "2"),
        ("maxspeed", "50"),
        ("bridge", "yes"),
        ("layer", "1"),
    ];
    let xml = common::osm_xml(
        45.0,
        10.0,
        &[
            (1, -200.0, 0.0),
            (2, 200.0, 0.0),
            (11, 0.0, -250.0),
            (12, 0.0, -60.0),
            (13, 0.0, 60.0),
            (14, 0.0, 250.0),
        ],
        &[
            (100, &[1, 2], road),
            (200, &[11, 12], road),
            (201, &[12, 13], bridge),
            (202, &[13, 14], road),
        ],
    );
    let project = common::scratch_project();
    let osm = project.path().join("overpass.osm");
    std::fs::write(&osm, xml).expect("osm");
    let bbox = common::local_bbox(45.0, 10.0, -210.0, -260.0, 210.0, 260.0);
    let out = common::flowsim_in(
        project.path(),
        &[
            "scenarios",
            "new",
            "--osm",
            &osm.display().to_string(),
            "--bbox",
            &bbox,
            "--name",
            "overpass",
            "--category",
            "street",
        ],
    );
    assert!(
        out.status.success(),
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        String::from_utf8_lossy(&out.stdout).contains("levels [0, 1]"),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    project
}

fn load(root: &Path) -> LoadedScenario {
    let s = Scenario::load(&root.join("scenarios/overpass.toml")).expect("scenario");
    LoadedScenario::load(root, s).expect("load")
}

/// Where B passes 30 m north of A: on the bridge, nowhere near road A.
fn on_the_bridge(map: &Map) -> flowsim::geom::Vec2 {
    let a = map
        .lanes
        .iter()
        .filter(|l| l.for_vehicles && l.z.max_m < 1.0)
        .map(|l| l.shape.point_at(l.shape.length_m() / 2.0))
        .next()
        .expect("a ground lane");
    let b = map
        .lanes
        .iter()
        .find(|l| l.for_vehicles && l.z.min_m > LEVEL_HEIGHT_M - 1.0)
        .expect("a bridge lane");
    let f = b.shape.project(a);
    b.shape.point_at(f.s_m + 30.0)
}

#[test]
fn a_bridge_is_its_own_level_in_the_net_the_drivable_area_and_the_raster() {
    let project = overpass_project();
    let loaded = load(project.path());
    let map = &loaded.map;
    assert_eq!(map.levels(), vec![0, 1]);
    let p = on_the_bridge(map);
    assert!(!map.drivable_area_on(0).contains(p));
    assert!(map.drivable_area_on(1).contains(p));
    assert!(loaded.drivable.at(LEVEL_HEIGHT_M).contains(p));
    assert!(!loaded.drivable.at(0.0).contains(p));
    assert!(
        map.drivable_area().contains(p),
        "the whole net still has it"
    );

    let spec = RasterSpec::SMALL;
    let drivable_under_ego = |level: i32| {
        let layers = StaticLayers::build(map, &[], spec, level);
        let mut out = Bev::new(spec);
        let frame = FrameInput {
            ego: Pose2 {
                x_m: p.x,
                y_m: p.y,
                heading_rad: std::f64::consts::FRAC_PI_2,
            },
            ego_speed_mps: 0.0,
            ego_length_m: 4.0,
            ego_width_m: 2.0,
            agents: &[],
            lights: &[],
        };
        bev::render(&layers, &frame, &mut out);
        out.at(bev::CH_DRIVABLE, spec.size_px / 2, spec.size_px / 2)
    };
    assert_eq!(drivable_under_ego(0), 0, "the bridge is not drawn below it");
    assert!(
        drivable_under_ego(1) > 0,
        "the bridge is drawn on its level"
    );

    // A car on the bridge, seen from below and from the bridge.
    let car = flowsim::traffic::Agent {
        id: "b".into(),
        class: flowsim::traffic::AgentClass::Car,
        center: p,
        heading_rad: 0.0,
        speed_mps: 10.0,
        length_m: 4.5,
        width_m: 1.8,
        z_m: LEVEL_HEIGHT_M,
    };
    let frame = flowsim::traffic::TrafficFrame {
        agents: vec![car],
        ..Default::default()
    };
    assert!(frame.on_level(0.0).agents.is_empty());
    assert_eq!(frame.on_level(LEVEL_HEIGHT_M).agents.len(), 1);
}

/// Holds the ego still: it waits under the bridge while traffic passes overhead.
struct Hold;

impl Driver for Hold {
    fn name(&self) -> &str {
        "hold"
    }
    fn begin_episode(&mut self, _start: &EpisodeStart<'_>) -> Result<(), DriverError> {
        Ok(())
    }
    fn plan(&mut self, _obs: &Observation<'_>) -> Result<Plan, DriverError> {
        Ok(Plan::new(vec![
            Control {
                accel_mps2: 0.0,
                kappa_per_m: 0.0,
            };
            64
        ]))
    }
}

/// The highest agent the ego was shown, m.
#[derive(Default)]
struct HighestSeen(f64);

impl Observer for HighestSeen {
    fn on_step(&mut self, rec: &StepRecord<'_>) {
        for a in &rec.traffic.agents {
            self.0 = self.0.max(a.z_m);
        }
    }
}

#[test]
fn traffic_on_a_bridge_passes_over_the_ego_without_a_collision() {
    let project = overpass_project();
    let mut loaded = load(project.path());
    let on_ground = |edge: &str| {
        let map = &loaded.map;
        let id = map.edge_by_name(edge).expect("edge");
        map.edge(id)
            .lanes
            .iter()
            .all(|l| map.lane(*l).z.max_m < 1.0)
    };
    let ground = loaded
        .scenario
        .routes
        .iter()
        .find(|r| r.edges.iter().all(|e| on_ground(e)))
        .expect("a route on road A")
        .clone();
    // Traffic only on the bridge, dense enough that cars pass over the ego.
    let bridge_entries: Vec<String> = loaded
        .scenario
        .entries
        .iter()
        .filter(|e| !on_ground(&e.edge))
        .map(|e| e.id.clone())
        .collect();
    assert!(!bridge_entries.is_empty());
    for d in &mut loaded.scenario.traffic.density {
        d.vehicles_per_hour = if bridge_entries.contains(&d.entry) {
            900.0
        } else {
            0.0
        };
    }
    loaded.scenario.traffic.pedestrians_per_hour = 0.0;
    loaded.scenario.traffic.cyclists_per_hour = 0.0;
    loaded.scenario.traffic.static_obstacles.clear();
    loaded.scenario.traffic.queues.clear();
    let route = common::route(&loaded, &ground.id);
    // Under the bridge: where A meets B's line.
    let under = route.length_m() / 2.0;
    let mut overhead_steps = 0;
    let mut highest = HighestSeen::default();
    let outcome = common::drive(
        &loaded,
        &route,
        common::Spawn {
            s_m: under,
            speed_mps: 0.0,
            seed: 1,
            pre_steps: 400,
            steps: 1200,
        },
        &mut Hold,
        &mut [&mut highest],
        &mut |traffic, _| {
            let frame = traffic.frame();
            let Some(ego) = &frame.ego else { return };
            overhead_steps +=
                frame.agents.iter().any(|a| {
                    a.z_m > LEVEL_HEIGHT_M / 2.0 && a.footprint().intersects(&ego.footprint())
                }) as usize;
        },
    );
    assert!(outcome.is_none(), "{outcome:?}");
    assert!(overhead_steps > 0, "no car passed over the ego");
    assert!(
        highest.0 < LEVEL_HEIGHT_M / 2.0,
        "the ego saw a car at {} m",
        highest.0
    );
}
