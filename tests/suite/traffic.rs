//! Background traffic in real SUMO: lane changes that take time, queues that crawl.
use crate::common;

use std::collections::BTreeMap;

use flowsim::geom::{Vec2, heading_vec};
use flowsim::runtime::Runtime;
use flowsim::sim::runner::LoadedScenario;
use flowsim::traffic::{SumoTraffic, TrafficBackend};

fn loaded(name: &str) -> LoadedScenario {
    let (s, _) = flowsim::scenario::Scenario::resolve(name).expect("scenario");
    LoadedScenario::load(&common::root(), s).expect("load")
}

#[test]
fn background_lane_changes_take_time() {
    // The 3-lane motorway with an on-ramp and an off-ramp, busy: cars change lanes often.
    let l = loaded("parma_highway_03");
    let rt = Runtime::discover().expect("runtime");
    let seed = l.scenario.initial_conditions[0].seed;
    let mut traffic =
        SumoTraffic::start(&rt, &common::root(), &l.scenario, &l.map, seed, 200.0).expect("SUMO");
    let mut last: BTreeMap<String, (Vec2, f64, Option<flowsim::map::LaneId>)> = BTreeMap::new();
    let (mut worst_m, mut worst_at) = (0.0f64, String::new());
    let mut lane_changes = 0;
    for k in 0..3000 {
        let frame = traffic.step(None).expect("step");
        let mut now = BTreeMap::new();
        for a in frame.agents.iter().filter(|a| a.speed_mps > 1.0) {
            let lane = l
                .map
                .nearest_lane(a.center)
                .filter(|(id, f)| f.d_m.abs() < l.map.lane(*id).width_m / 2.0)
                .map(|(id, _)| id);
            if let Some((p0, h0, lane0)) = last.get(&a.id) {
                let d = a.center - p0;
                let sideways = (d - heading_vec(*h0) * d.dot(&heading_vec(*h0))).norm();
                if sideways > worst_m {
                    (worst_m, worst_at) = (sideways, format!("{} at step {k}", a.id));
                }
                if let (Some(x), Some(y)) = (lane0, lane)
                    && x != &y
                    && l.map.lane(*x).edge == l.map.lane(y).edge
                {
                    lane_changes += 1;
                }
            }
            now.insert(a.id.clone(), (a.center, a.heading_rad, lane));
        }
        last = now;
    }
    assert!(lane_changes >= 5, "only {lane_changes} lane changes seen");
    assert!(
        worst_m <= 0.5,
        "{worst_at} moved {worst_m:.2} m sideways in one step"
    );
}

#[test]
fn a_slow_queue_crawls_to_the_junction() {
    let l = loaded("parma_crossroad_01");
    let q = &l.scenario.traffic.queues[0];
    assert!(
        q.speed_mps > 0.0,
        "parma_crossroad_01's queue is a slow one"
    );
    let crawl = q.speed_mps;
    let rt = Runtime::discover().expect("runtime");
    let mut traffic =
        SumoTraffic::start(&rt, &common::root(), &l.scenario, &l.map, 5, 120.0).expect("SUMO");
    // Per queue car: steps crawling (moving, no faster than the crawl), and its top speed.
    let mut seen: BTreeMap<String, (u32, f64)> = BTreeMap::new();
    for _ in 0..1600 {
        let frame = traffic.step(None).expect("step");
        for a in frame.agents.iter().filter(|a| a.id.starts_with("q0_")) {
            let e = seen.entry(a.id.clone()).or_default();
            e.0 += u32::from(a.speed_mps > 0.3 && a.speed_mps <= crawl + 0.2);
            e.1 = e.1.max(a.speed_mps);
        }
    }
    assert_eq!(seen.len(), q.vehicles as usize, "{seen:?}");
    for (id, (crawling, top)) in &seen {
        assert!(*crawling >= 100, "{id} crawled only {crawling} steps");
        assert!(*top > crawl + 2.0, "{id} never drove on (top {top:.1} m/s)");
    }
}

#[test]
fn an_obstacle_in_a_lane_stands_in_the_lane_it_names_and_sumo_drives_around_it() {
    let mut l = loaded("parma_highway_03");
    // The middle lane of the motorway's busiest edge: cars must change lanes to pass it.
    let lane = l
        .map
        .lanes
        .iter()
        .filter(|x| x.for_vehicles && x.index == 1 && x.length_m > 200.0)
        .filter(|x| l.map.edge(x.edge).lanes.len() == 3)
        .max_by(|a, b| a.length_m.total_cmp(&b.length_m))
        .expect("a 3-lane edge")
        .sumo_id
        .clone();
    l.scenario.traffic.static_obstacles = vec![flowsim::scenario::StaticObstacleSpec {
        lane: lane.clone(),
        pos_m: 120.0,
        placement: flowsim::scenario::ObstaclePlacement::Lane,
    }];
    let rt = Runtime::discover().expect("runtime");
    let seed = l.scenario.initial_conditions[0].seed;
    let mut traffic =
        SumoTraffic::start(&rt, &common::root(), &l.scenario, &l.map, seed, 200.0).expect("SUMO");
    let mut passed_by = 0;
    for k in 0..2400 {
        let frame = traffic.step(None).expect("step").clone();
        let Some(o) = frame.agents.iter().find(|a| a.id == "static0") else {
            assert!(k < 20, "the obstacle is gone at step {k}");
            continue;
        };
        let (on, _) = l.map.nearest_lane(o.center).expect("on a lane");
        assert_eq!(l.map.lane(on).sumo_id, lane, "step {k}");
        // It creeps the last 0.5 m to its stop at its top speed, 0.1 m/s.
        assert!(o.speed_mps <= 0.1 + 1e-9, "{} m/s", o.speed_mps);
        for a in frame.agents.iter().filter(|a| a.id != "static0") {
            assert!(
                !a.footprint().intersects(&o.footprint()),
                "{} drove through the obstacle at step {k}",
                a.id
            );
            passed_by += usize::from((a.center - o.center).norm() < 6.0 && a.speed_mps > 3.0);
        }
    }
    assert!(passed_by > 0, "no car passed the obstacle");
}

#[test]
fn pedestrians_cross_mid_block_where_nothing_is_marked_in_both_directions() {
    // The extract's streets have unmarked crossings (`crossing=unmarked`) mid-block: SUMO keeps
    // their junction ids, and pedestrians there have no priority (they wait for a gap).
    let osm = flowsim::osm::OsmData::read_xml(&common::root().join("osm/parma.osm")).expect("osm");
    let unmarked: std::collections::BTreeSet<String> = osm
        .nodes
        .iter()
        .filter(|(_, n)| n.tags.get("crossing").is_some_and(|v| v == "unmarked"))
        .map(|(id, _)| id.to_string())
        .collect();
    let mut l = loaded("parma_street_01");
    l.scenario.traffic.pedestrians_per_hour = 3000.0;
    let crossings: Vec<flowsim::map::LaneId> = l
        .map
        .edges
        .iter()
        .filter(|e| e.function == flowsim::map::EdgeFunction::Crossing)
        .filter(|e| {
            let junction = e.sumo_id[1..].rsplit_once("_c").map(|(j, _)| j);
            junction.is_some_and(|j| unmarked.contains(j))
        })
        .flat_map(|e| e.lanes.iter().copied())
        .collect();
    assert!(
        !crossings.is_empty(),
        "parma_street_01 has no unmarked crossing"
    );
    let rt = Runtime::discover().expect("runtime");
    let mut traffic =
        SumoTraffic::start(&rt, &common::root(), &l.scenario, &l.map, 11, 400.0).expect("SUMO");
    // Per (pedestrian, crossing lane): the first and last arc length seen on it.
    let mut walked: BTreeMap<(String, usize), (f64, f64)> = BTreeMap::new();
    for _ in 0..6000 {
        let frame = traffic.step(None).expect("step");
        for a in frame
            .agents
            .iter()
            .filter(|a| a.class == flowsim::traffic::AgentClass::Pedestrian)
        {
            for (i, c) in crossings.iter().enumerate() {
                let lane = l.map.lane(*c);
                let f = lane.shape.project(a.center);
                if f.d_m.abs() < lane.width_m / 2.0 && f.s_m > 0.5 && f.s_m < lane.length_m - 0.5 {
                    let e = walked.entry((a.id.clone(), i)).or_insert((f.s_m, f.s_m));
                    e.1 = f.s_m;
                }
            }
        }
    }
    let forward = walked.values().filter(|(a, b)| b - a > 2.0).count();
    let backward = walked.values().filter(|(a, b)| a - b > 2.0).count();
    assert!(
        forward >= 2 && backward >= 2,
        "{forward} crossed one way, {backward} the other: {walked:?}"
    );
}

#[test]
fn no_background_vehicle_drives_through_a_roadside_obstacle() {
    // A roadside obstacle stands half on the kerb, 0.3 m into the rightmost lane. SUMO does not
    // know it; its vehicles keep to their lane centres, which leaves room beside it (a truck,
    // 2.55 m wide in a 3.2 m lane, keeps 0.03 m). Pedestrians on the 3 m sidewalk may still
    // walk through its kerb half: SUMO's pedestrians have no static obstacles.
    let mut hits = BTreeMap::new();
    let mut near = 0;
    for name in [
        "parma_crossroad_02",
        "parma_roundabout_03",
        "parma_tjunction_02",
    ] {
        let mut l = loaded(name);
        for d in &mut l.scenario.traffic.density {
            d.vehicles_per_hour *= 2.0;
        }
        let rt = Runtime::discover().expect("runtime");
        let mut traffic =
            SumoTraffic::start(&rt, &common::root(), &l.scenario, &l.map, 5, 300.0).expect("SUMO");
        for k in 0..5000 {
            let frame = traffic.step(None).expect("step");
            let (statics, moving): (Vec<_>, Vec<_>) = frame
                .agents
                .iter()
                .partition(|a| a.class == flowsim::traffic::AgentClass::Static);
            assert!(!statics.is_empty(), "{name}: no roadside obstacle");
            for o in &statics {
                for a in moving
                    .iter()
                    .filter(|a| !matches!(a.class, flowsim::traffic::AgentClass::Pedestrian))
                {
                    near += usize::from((a.center - o.center).norm() < 6.0);
                    if a.footprint().intersects(&o.footprint()) {
                        hits.entry(format!("{name} {:?}", a.class))
                            .or_insert((k, a.id.clone()));
                    }
                }
            }
        }
    }
    assert!(near > 100, "only {near} vehicle steps beside the obstacles");
    assert!(hits.is_empty(), "{hits:?}");
}
