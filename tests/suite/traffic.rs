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
