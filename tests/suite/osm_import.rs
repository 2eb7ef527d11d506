//! `scenarios new` on extracts the tests make: the driving side (detected, or given), ways cut
//! at the box, a two-way `lanes=1` road read as OSM means it, and bad extracts refused or
//! warned about by name.
use std::path::Path;

use flowsim::map::{Map, WIDEST_VEHICLE_M};
use flowsim::scenario::{ObstaclePlacement, Scenario, StaticObstacleSpec};

use crate::common;

/// London: a two-way main road from x = -200 to 200 m at y = 0 and a narrow two-way side road
/// (`lanes=1`, `width=3.2`) from the south meeting it at x = 0.
const LAT0: f64 = 51.5;
const LON0: f64 = -0.12;

fn tee_xml(side_road_nodes: &[i64]) -> String {
    common::osm_xml(
        LAT0,
        LON0,
        &[
            (1, -200.0, 0.0),
            (2, 0.0, 0.0),
            (3, 200.0, 0.0),
            (4, 0.0, -200.0),
        ],
        &[
            (
                100,
                &[1, 2, 3],
                &[
                    ("highway", "primary"),
                    ("lanes", "2"),
                    ("maxspeed", "30 mph"),
                ],
            ),
            (
                101,
                side_road_nodes,
                &[("highway", "residential"), ("lanes", "1"), ("width", "3.2")],
            ),
        ],
    )
}

fn new_scenario(project: &Path, xml: &str, name: &str, extra: &[&str]) -> std::process::Output {
    let osm = project.join(format!("{name}.osm"));
    std::fs::write(&osm, xml).expect("osm");
    let bbox = common::local_bbox(LAT0, LON0, -120.0, -120.0, 120.0, 60.0);
    let mut args = vec![
        "scenarios",
        "new",
        "--bbox",
        &bbox,
        "--name",
        name,
        "--category",
        "tjunction",
    ];
    let osm_arg = format!("--osm={}", osm.display());
    args.push(&osm_arg);
    args.extend(extra);
    common::flowsim_in(project, &args)
}

fn text(out: &std::process::Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

/// The y of the main road's eastbound and westbound vehicle lanes at the middle of each (their
/// headings tell them apart; the side road runs north-south).
fn main_road_lane_ys(map: &Map) -> (f64, f64) {
    let mut east = None;
    let mut west = None;
    for l in map.lanes.iter().filter(|l| {
        l.for_vehicles && map.edge(l.edge).function == flowsim::map::EdgeFunction::Normal
    }) {
        let mid = l.shape.point_at(l.shape.length_m() / 2.0);
        let h = l.shape.heading_at(l.shape.length_m() / 2.0);
        if h.sin().abs() > 0.3 {
            continue; // the side road
        }
        if h.cos() > 0.0 {
            east = Some(mid.y);
        } else {
            west = Some(mid.y);
        }
    }
    (
        east.expect("an eastbound lane"),
        west.expect("a westbound lane"),
    )
}

#[test]
fn a_london_extract_drives_on_the_left_unless_told_otherwise() {
    let project = common::scratch_project();
    let out = new_scenario(project.path(), &tee_xml(&[4, 2]), "tee", &[]);
    assert!(out.status.success(), "{}", text(&out));
    let said = text(&out);
    assert!(
        said.contains("left-hand traffic: the box lies in Great Britain"),
        "{said}"
    );
    assert!(
        said.contains("way 101: a two-way road with lanes=1 and width=3.2"),
        "{said}"
    );
    let s = Scenario::load(&project.path().join("scenarios/tee.toml")).expect("scenario");
    assert!(s.netconvert.lefthand);
    let map = Map::load(&s.net_path(project.path())).expect("net");
    assert!(map.lefthand);
    let (east, west) = main_road_lane_ys(&map);
    assert!(
        east > west,
        "eastbound keeps left (north): {east} vs {west}"
    );
    for l in map.lanes.iter().filter(|l| l.for_vehicles) {
        assert!(
            l.width_m >= WIDEST_VEHICLE_M
                || map.edge(l.edge).function != flowsim::map::EdgeFunction::Normal,
            "lane {} is {} m",
            l.sumo_id,
            l.width_m
        );
    }
    // A car parked at the kerb stands on the left of its lane.
    let lane = map
        .lanes
        .iter()
        .find(|l| {
            l.for_vehicles
                && map.edge(l.edge).function == flowsim::map::EdgeFunction::Normal
                && l.shape.heading_at(1.0).cos() > 0.9
        })
        .expect("an eastbound lane");
    let mut parked = s.clone();
    parked.traffic.static_obstacles = vec![StaticObstacleSpec {
        lane: lane.sumo_id.clone(),
        pos_m: lane.shape.length_m() / 2.0,
        placement: ObstaclePlacement::Roadside,
    }];
    let cars = flowsim::traffic::demand::roadside_obstacles(&parked, &map);
    let lane_y = lane.shape.point_at(lane.shape.length_m() / 2.0).y;
    assert!(
        cars[0].center.y > lane_y + 1.0,
        "{} vs lane {lane_y}",
        cars[0].center.y
    );

    // The expert drives it.
    let run = common::flowsim_in(
        project.path(),
        &[
            "run",
            "--scenario",
            "tee",
            "--init",
            "0",
            "--driver",
            "expert",
            "--no-rerun",
            "--json",
        ],
    );
    assert!(run.status.success(), "{}", text(&run));
    let episode: serde_json::Value = serde_json::from_slice(&run.stdout).expect("json");
    assert_eq!(
        episode["summary"]["outcome"]["kind"], "success",
        "{episode}"
    );
    assert_eq!(
        episode["route"]["id"],
        s.initial_conditions[0].route.as_str()
    );

    let out = new_scenario(
        project.path(),
        &tee_xml(&[4, 2]),
        "tee_right",
        &["--lefthand", "no"],
    );
    assert!(out.status.success(), "{}", text(&out));
    assert!(
        text(&out).contains("right-hand traffic: as given"),
        "{}",
        text(&out)
    );
    let s = Scenario::load(&project.path().join("scenarios/tee_right.toml")).expect("scenario");
    let map = Map::load(&s.net_path(project.path())).expect("net");
    let (east, west) = main_road_lane_ys(&map);
    assert!(
        east < west,
        "eastbound keeps right (south): {east} vs {west}"
    );
}

#[test]
fn ways_are_cut_at_the_box_and_bad_extracts_are_named() {
    let project = common::scratch_project();
    // The side road names a node the file lacks.
    let out = new_scenario(project.path(), &tee_xml(&[4, 999, 2]), "cut", &[]);
    assert!(out.status.success(), "{}", text(&out));
    assert!(
        text(&out).contains("way 101 references 1 node(s) the file lacks (first: 999)"),
        "{}",
        text(&out)
    );
    let s = Scenario::load(&project.path().join("scenarios/cut.toml")).expect("scenario");
    let map = Map::load(&s.net_path(project.path())).expect("net");
    // The roads run 200 m each way; the box reaches 120 m, plus the 20 m margin.
    let b = map.location.conv_boundary;
    assert!(
        b[2] - b[0] <= 2.0 * 140.0 + 5.0,
        "net {} m wide",
        b[2] - b[0]
    );
    assert!(b[3] - b[1] <= 200.0 + 5.0, "net {} m high", b[3] - b[1]);
    assert!(
        s.routes.iter().all(|r| r.length_m < 300.0),
        "{:?}",
        s.routes
    );

    // Cut off after a way: refused by name, and nothing written.
    let xml = tee_xml(&[4, 2]);
    let truncated = &xml[..xml.rfind("</osm>").expect("end")];
    let out = new_scenario(project.path(), truncated, "truncated", &[]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        err.contains("truncated.osm") && err.contains("cut off"),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(!project.path().join("scenarios/truncated.toml").exists());
}

/// A crossing mapped only by its markings, and a signal in the middle of a block, both of which
/// netconvert alone drops, reach the net: crossing edges and a traffic light.
#[test]
fn current_crossing_and_signal_tagging_reaches_the_net() {
    let project = common::scratch_project();
    let tagged = common::osm_xml_tagged(
        LAT0,
        LON0,
        &[
            (1, -150.0, 0.0),
            (2, -50.0, 0.0),
            (3, 50.0, 0.0),
            (4, 150.0, 0.0),
        ],
        &[
            (
                2,
                &[("crossing", "uncontrolled"), ("crossing:markings", "zebra")],
            ),
            (3, &[("highway", "traffic_signals")]),
        ],
        &[(
            100,
            &[1, 2, 3, 4],
            &[
                ("highway", "secondary"),
                ("lanes", "2"),
                ("sidewalk", "both"),
            ],
        )],
    );
    let out = new_scenario(project.path(), &tagged, "marked", &["--lefthand", "no"]);
    assert!(out.status.success(), "{}", text(&out));
    let s = Scenario::load(&project.path().join("scenarios/marked.toml")).expect("scenario");
    let map = Map::load(&s.net_path(project.path())).expect("net");
    let crossings = map
        .edges
        .iter()
        .filter(|e| e.function == flowsim::map::EdgeFunction::Crossing)
        .count();
    assert!(crossings >= 4, "{crossings} crossing edges");
    assert_eq!(map.tl_logics.len(), 1, "the mid-block signal");
}

/// Roads without `maxspeed` get their country's default by road type, named in the summary and
/// written into the crop (so `map build` rebuilds the same net): an Italian trunk road 110 km/h
/// (netconvert's typemap: 100), and in London a residential street 30 mph.
#[test]
fn roads_without_maxspeed_get_their_countrys_default_limits() {
    let project = common::scratch_project();
    let (lat, lon) = (44.80, 10.33);
    let xml = common::osm_xml(
        lat,
        lon,
        &[
            (1, -200.0, 0.0),
            (2, 0.0, 0.0),
            (3, 200.0, 0.0),
            (4, 0.0, -200.0),
        ],
        &[
            (100, &[1, 2, 3], &[("highway", "trunk"), ("lanes", "2")]),
            (
                101,
                &[4, 2],
                &[("highway", "residential"), ("maxspeed", "30")],
            ),
        ],
    );
    let osm = project.path().join("it.osm");
    std::fs::write(&osm, xml).expect("osm");
    let bbox = common::local_bbox(lat, lon, -120.0, -120.0, 120.0, 60.0);
    let osm_arg = format!("--osm={}", osm.display());
    let out = common::flowsim_in(
        project.path(),
        &[
            "scenarios",
            "new",
            "--bbox",
            &bbox,
            "--name",
            "it",
            "--category",
            "tjunction",
            &osm_arg,
        ],
    );
    let said = text(&out);
    assert!(out.status.success(), "{said}");
    assert!(
        said.contains(
            "speed limits: Italy's defaults where OSM has no maxspeed: trunk 110 km/h (1 ways)"
        ),
        "{said}"
    );
    let s = Scenario::load(&project.path().join("scenarios/it.toml")).expect("scenario");
    let map = Map::load(&s.net_path(project.path())).expect("net");
    let speeds = |east_west: bool| -> Vec<f64> {
        map.lanes
            .iter()
            .filter(|l| {
                l.for_vehicles
                    && map.edge(l.edge).function == flowsim::map::EdgeFunction::Normal
                    && (l.shape.heading_at(1.0).sin().abs() < 0.3) == east_west
            })
            .map(|l| l.speed_mps)
            .collect()
    };
    let (trunk, side) = (speeds(true), speeds(false));
    assert!(!trunk.is_empty() && !side.is_empty());
    for v in trunk {
        assert!((v - 110.0 / 3.6).abs() < 0.01, "trunk lane at {v} m/s");
    }
    for v in side {
        assert!(
            (v - 30.0 / 3.6).abs() < 0.01,
            "the tagged 30 km/h stays: {v} m/s"
        );
    }
    let crop = std::fs::read_to_string(project.path().join("osm/it.osm")).expect("crop");
    assert!(
        crop.contains(r#"k="maxspeed" v="110""#),
        "the crop keeps the default"
    );

    // London: the residential side road gets 30 mph; the tagged main road keeps its own.
    let out = new_scenario(project.path(), &tee_xml(&[4, 2]), "tee", &[]);
    let said = text(&out);
    assert!(out.status.success(), "{said}");
    assert!(
        said.contains(
            "speed limits: United Kingdom's defaults where OSM has no maxspeed: residential 48 km/h (1 ways)"
        ),
        "{said}"
    );
}
