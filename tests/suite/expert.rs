//! The expert's behaviours in real SUMO: it stops at a red light, yields at a roundabout entry to
//! a circulating car, follows a slower leader without hitting it, keeps every corner on the road
//! through tight roundabout entries, and waits for a gap before changing lanes off an on-ramp.
use crate::common;

use common::{Spawn, drive, quiet, root};

use flowsim::geom::v2;
use flowsim::map::LineKind;
use flowsim::planner::Expert;
use flowsim::sim::runner::LoadedScenario;
use flowsim::sim::{EgoRoute, Observer, Outcome, StepRecord};
use flowsim::traffic::SumoTraffic;
use flowsim::vehicle::VehicleParams;

/// (id, x, y, speed) of an agent.
type AgentRow = (String, f64, f64, f64);
/// (step, ego progress, ego speed, agents).
type StepRow = (u64, f64, f64, Vec<AgentRow>);

#[derive(Default)]
struct Log {
    steps: Vec<StepRow>,
}

impl Observer for Log {
    fn on_step(&mut self, r: &StepRecord<'_>) {
        self.steps.push((
            r.step,
            r.progress_m,
            r.ego.speed_mps,
            r.traffic
                .agents
                .iter()
                .map(|a| (a.id.clone(), a.center.x, a.center.y, a.speed_mps))
                .collect(),
        ));
    }
}

/// Runs the expert from `s_m` along `route` at `speed_mps`, after `pre_steps` of traffic alone;
/// `each` runs before every step.
fn run(
    loaded: &LoadedScenario,
    route: &EgoRoute,
    spawn: Spawn,
    each: &mut dyn FnMut(&mut SumoTraffic, u64),
) -> (Option<Outcome>, Log) {
    let mut log = Log::default();
    let outcome = drive(
        loaded,
        route,
        spawn,
        &mut Expert::default(),
        &mut [&mut log],
        each,
    );
    (outcome, log)
}

/// The expert tests' seed, the ego spawning at once.
fn spawn(s_m: f64, speed_mps: f64, steps: u64) -> Spawn {
    Spawn {
        s_m,
        speed_mps,
        seed: 3,
        pre_steps: 0,
        steps,
    }
}

#[test]
fn the_expert_stops_at_a_red_light() {
    let loaded = quiet("parma_crossroad_05");
    let map = &loaded.map;
    let tl = map.tl_logics[0].sumo_id.clone();
    let n = map.tl_logics[0].phases[0].state.len();
    let red: String = "r".repeat(n);
    let route = common::route(&loaded, &loaded.scenario.routes[0].id);
    let (outcome, log) = run(&loaded, &route, spawn(20.0, 8.0, 600), &mut |t, _| {
        t.sumo().set_light_state(&tl, &red).expect("red")
    });
    assert!(outcome.is_none(), "{outcome:?}");
    let line = map
        .stop_lines()
        .into_iter()
        .find(|l| l.kind == LineKind::TrafficLight && route.lanes.lanes.contains(&l.lane))
        .expect("a light on the route");
    let s_line = route.centerline.project(line.center).s_m;
    let (_, progress, speed, _) = log.steps.last().expect("steps").clone();
    assert!(speed < 0.1, "stopped: {speed}");
    let front = progress + VehicleParams::mid_size_suv().length_m / 2.0;
    assert!(
        front < s_line && front > s_line - 6.0,
        "front {front:.1} m, line at {s_line:.1} m"
    );
}

/// Steps the circulating car drives alone before the ego spawns in the roundabout test.
const DELAY_STEPS: u64 = 20;

#[test]
fn the_expert_yields_at_a_roundabout_entry_to_a_circulating_car() {
    let loaded = quiet("parma_roundabout_03");
    let s = &loaded.scenario;
    let ego_route = s
        .routes
        .iter()
        .find(|r| r.entry == "e0")
        .expect("route from e0")
        .clone();
    let ego_r = EgoRoute::new(&loaded.map, &ego_route.edges).expect("ego route");
    // Where the ego joins the ring: the start of its first lane on a roundabout edge.
    let ring: Vec<_> = loaded
        .map
        .roundabouts
        .iter()
        .flat_map(|r| r.edges.iter().copied())
        .collect();
    let ring_lane = ego_r
        .lanes
        .lanes
        .iter()
        .copied()
        .find(|l| ring.contains(&loaded.map.lane(*l).edge))
        .expect("a ring lane on the route");
    let merge = loaded.map.lane(ring_lane).shape.points[0];
    // A car from another arm whose route passes that point on the ring.
    let car_route = s
        .routes
        .iter()
        .filter(|r| r.entry != "e0" && r.exit != ego_route.exit)
        .find(|r| {
            let er = EgoRoute::new(&loaded.map, &r.edges).expect("route");
            (0..(er.length_m() as usize))
                .any(|k| (er.centerline.point_at(k as f64) - merge).norm() < 2.0)
        })
        .expect("a route through the ego's merge point")
        .edges
        .clone();
    // The car starts first and the ego spawns DELAY_STEPS later, which brings both to the merge
    // at once (SUMO seed 3): with no delay the ego is through first, and from 60 steps on the car
    // is past the merge while the ego is still over 11 m short of it.
    let (outcome, log) = run(
        &loaded,
        &ego_r,
        Spawn {
            pre_steps: DELAY_STEPS,
            ..spawn(20.0, 5.0, 900)
        },
        &mut |t, k| {
            if k == 0 {
                t.sumo().add_route("ring_car", &car_route).expect("route");
                t.sumo()
                    .add_vehicle("ring_car", "ring_car", "DEFAULT_VEHTYPE")
                    .expect("car");
            }
        },
    );
    assert_eq!(outcome, Some(Outcome::Success), "it went on after yielding");
    let s_merge = ego_r.centerline.project(merge).s_m;
    let half_m = VehicleParams::mid_size_suv().length_m / 2.0;
    // (car's distance to the merge, ego front's distance before it, ego speed, step)
    let mut closest = (f64::INFINITY, 0.0, 0.0, 0u64);
    let mut waited_steps = 0;
    for (step, progress, speed, agents) in &log.steps {
        if let Some(c) = agents.iter().find(|a| a.0 == "ring_car") {
            let d = (v2(c.1, c.2) - merge).norm();
            let front_before_m = s_merge - (progress + half_m);
            if d < closest.0 {
                closest = (d, front_before_m, *speed, *step);
            }
            // The car is at our merge point while we wait short of it.
            if d < 6.0 && front_before_m > 3.0 && *speed < 2.0 {
                waited_steps += 1;
            }
        }
    }
    let (d, before, speed, step) = closest;
    assert!(
        waited_steps > 10,
        "the ego waited {waited_steps} steps for the circulating car: closest approach {d:.1} m \
         at step {step}, ego front {before:.1} m before the merge at {speed:.1} m/s"
    );
}

#[test]
fn the_expert_follows_a_slower_leader() {
    let loaded = quiet("parma_street_01");
    let edges = loaded.scenario.routes[0].edges.clone();
    let route = common::route(&loaded, &loaded.scenario.routes[0].id);
    let map = &loaded.map;
    let lane_index = map
        .edge(map.edge_by_name(&edges[0]).expect("edge"))
        .lanes
        .iter()
        .map(|l| map.lane(*l))
        .find(|l| l.for_vehicles)
        .expect("lane")
        .index;
    // A 3 m/s crawler 45 m ahead of the ego, which starts at 8 m/s.
    let (outcome, log) = run(&loaded, &route, spawn(15.0, 8.0, 500), &mut |t, k| {
        if k == 0 {
            t.sumo().add_route("lead", &edges).expect("route");
            t.sumo()
                .add_vehicle_at("leader", "lead", lane_index, 60.0, 3.0, 3.0)
                .expect("leader");
        }
    });
    assert!(
        !matches!(outcome, Some(Outcome::Collision { .. })),
        "{outcome:?}"
    );
    let seen: Vec<&StepRow> = log
        .steps
        .iter()
        .filter(|s| s.3.iter().any(|a| a.0 == "leader"))
        .collect();
    assert!(seen.len() > 200, "leader present for {} steps", seen.len());
    let (_, _, ego_speed, _) = seen[seen.len() - 1];
    assert!(
        *ego_speed < 3.5,
        "the ego slowed to the leader's pace: {ego_speed:.2} m/s"
    );
}

#[test]
fn the_expert_keeps_every_corner_on_the_road_through_tight_roundabout_entries() {
    let rt = flowsim::runtime::Runtime::discover().expect("venv");
    // Entries whose internal lanes bend tighter than the car's 0.2 1/m; the expert used to
    // swing its front corner over the central island in both.
    for (name, init) in [("parma_roundabout_02", 1), ("parma_roundabout_04", 0)] {
        let (scenario, _) = flowsim::scenario::Scenario::resolve(name).expect("scenario");
        let loaded = LoadedScenario::load(&root(), scenario).expect("load");
        let mut vehicle = flowsim::vehicle::by_kind(
            flowsim::vehicle::VehicleKind::Learned,
            &root().join("models/dynamics"),
        )
        .expect("dynamics model");
        let mut metrics =
            flowsim::metrics::MetricsObserver::new(flowsim::vehicle::VehicleParams::mid_size_suv());
        let summary = loaded
            .run(
                &rt,
                init,
                None,
                &mut Expert::default(),
                vehicle.as_mut(),
                &mut [&mut metrics],
            )
            .expect("episode");
        assert_eq!(summary.outcome, Outcome::Success, "{name} init {init}");
        assert!(
            metrics.result.as_ref().expect("metrics").dac_ok,
            "{name} init {init}: off the road at {:?}",
            metrics.first_off_drivable()
        );
    }
}

/// Ego x, ego y, and the fast car's (x, y) while it is there.
type PoseRow = (f64, f64, Option<(f64, f64)>);

#[derive(Default)]
struct Poses(Vec<PoseRow>);

impl Observer for Poses {
    fn on_step(&mut self, r: &StepRecord<'_>) {
        self.0.push((
            r.ego.x_m,
            r.ego.y_m,
            r.traffic
                .agents
                .iter()
                .find(|a| a.id == "fast")
                .map(|a| (a.center.x, a.center.y)),
        ));
    }
}

#[test]
fn the_expert_waits_for_a_gap_before_changing_lanes_off_an_on_ramp() {
    let loaded = quiet("parma_highway_03");
    let map = &loaded.map;
    // The route from the on-ramp: its acceleration lane and the lane it must move to, on one edge.
    let (spec, from, to) = loaded
        .scenario
        .routes
        .iter()
        .find_map(|r| {
            let er = EgoRoute::new(map, &r.edges).expect("route");
            er.lanes
                .lanes
                .windows(2)
                .find(|w| map.lane(w[0]).edge == map.lane(w[1]).edge)
                .map(|w| (r.clone(), w[0], w[1]))
        })
        .expect("a route with a lane change inside an edge");
    let route = EgoRoute::new(map, &spec.edges).expect("route");
    let edge = map.edge(map.lane(to).edge).sumo_id.clone();
    let s_edge = route
        .driven
        .iter()
        .find(|(l, _)| *l == to)
        .expect("target lane on the centreline")
        .1;
    let car_edges: Vec<String> = spec
        .edges
        .iter()
        .skip_while(|e| **e != edge)
        .cloned()
        .collect();
    let to_index = map.lane(to).index;
    // The ego 8 m into the edge at 8 m/s on the acceleration lane; a car at 13 m/s comes up the
    // target lane from 7 m behind.
    let params = VehicleParams::mid_size_suv();
    let mut poses = Poses::default();
    let outcome = drive(
        &loaded,
        &route,
        spawn(s_edge + 8.0, 8.0, 200),
        &mut Expert::default(),
        &mut [&mut poses],
        &mut |t, k| {
            if k == 0 {
                t.sumo().add_route("fast", &car_edges).expect("route");
                t.sumo()
                    .add_vehicle_at("fast", "fast", to_index, 1.0, 13.0, 13.0)
                    .expect("car");
            }
        },
    );
    assert!(
        !matches!(outcome, Some(Outcome::Collision { .. })),
        "{outcome:?}"
    );
    let target = &map.lane(to).shape;
    let half_lane = map.lane(to).width_m / 2.0;
    let mut passed = false;
    let mut seen = 0;
    for (x, y, car) in &poses.0 {
        let e = target.project(v2(*x, *y));
        if let Some((cx, cy)) = car {
            seen += 1;
            let c = target.project(v2(*cx, *cy));
            // Until the car is clear ahead, the ego's centre stays off the target lane.
            if c.s_m < e.s_m + params.length_m {
                assert!(
                    e.d_m.abs() > half_lane,
                    "ego moved into {} beside the car: lateral {:.2} m, car {:.1} m along vs ego {:.1} m",
                    map.lane(to).sumo_id,
                    e.d_m,
                    c.s_m,
                    e.s_m
                );
            } else {
                passed = true;
            }
        }
        if passed && e.d_m.abs() < 0.5 {
            return;
        }
    }
    panic!(
        "the ego never changed from {} to {} after the car passed (car seen {seen} steps, passed: {passed})",
        map.lane(from).sumo_id,
        map.lane(to).sumo_id
    );
}

/// Where the expert's obstacle test's agent stood and where the ego was, per step.
#[derive(Default)]
struct ObstacleLog {
    /// (ego progress, obstacle centre) per step where the obstacle was seen.
    seen: Vec<(f64, flowsim::geom::Vec2)>,
    steps: u64,
    id: String,
}

impl Observer for ObstacleLog {
    fn on_step(&mut self, r: &StepRecord<'_>) {
        self.steps += 1;
        if let Some(o) = r.traffic.agents.iter().find(|a| a.id == self.id) {
            self.seen.push((r.progress_m, o.center));
        }
    }
}

#[test]
fn a_fixed_initial_condition_with_an_obstacle_in_a_lane_of_the_route_has_the_expert_pass_it() {
    // Some fixed initial conditions carry an obstacle of their own; it joins the scenario's for
    // that episode only, as a SUMO vehicle standing in the lane the condition names.
    let (s, _) = flowsim::scenario::Scenario::resolve("parma_crossroad_02").expect("scenario");
    let ic = s
        .initial_conditions
        .iter()
        .find(|ic| ic.obstacle.is_some())
        .expect("parma_crossroad_02 has an initial condition with an obstacle")
        .clone();
    let o = ic.obstacle.clone().expect("obstacle");
    let id = format!("static{}", s.traffic.static_obstacles.len());
    let loaded = LoadedScenario::load(&root(), s).expect("load");
    let route = loaded.route(&ic.route).expect("route");
    let lane = loaded
        .map
        .lane_by_name(&o.lane)
        .expect("the obstacle's lane");
    assert!(
        !route.lanes.lanes.contains(&lane),
        "the obstacle stands beside the ego's lanes, not on them"
    );
    assert!(
        route
            .edges
            .contains(&loaded.map.edge(loaded.map.lane(lane).edge).sumo_id),
        "the obstacle stands on an edge of the route"
    );
    let rt = flowsim::runtime::Runtime::discover().expect("runtime");
    let mut log = ObstacleLog {
        id,
        ..Default::default()
    };
    let mut vehicle = flowsim::vehicle::Kinematic::new(&VehicleParams::mid_size_suv());
    let summary = loaded
        .run(
            &rt,
            ic.index as usize,
            None,
            &mut Expert::default(),
            &mut vehicle,
            &mut [&mut log],
        )
        .expect("episode");
    assert_eq!(
        summary.outcome.kind(),
        flowsim::sim::OutcomeKind::Success,
        "{:?}",
        summary.outcome
    );
    assert_eq!(
        log.seen.len() as u64,
        log.steps,
        "the obstacle stood all along"
    );
    let at = log.seen[0].1;
    let shape = &loaded.map.lane(lane).shape;
    let f = shape.project(at);
    assert!(
        (f.s_m - o.pos_m).abs() < 3.0 && f.d_m.abs() < 0.3,
        "the obstacle stands at {:.1} m, {:.2} m off the centre of {}, not at {} m",
        f.s_m,
        f.d_m,
        o.pos_m,
        o.lane
    );
    // The ego went by it: from behind it to beyond it along the route.
    let along = route.centerline.project(at).s_m;
    let (first, last) = (log.seen[0].0, log.seen[log.seen.len() - 1].0);
    assert!(
        first < along - 5.0 && last > along + 5.0,
        "the ego went from {first:.1} m to {last:.1} m, the obstacle stands at {along:.1} m"
    );
}
