//! The co-simulation through real SUMO: followers brake for the ego, minor-road cars yield to it,
//! our collision check fires at the right step, steering off the road shows in the drivable-area
//! record, same seeds give the same trace, and SUMO refusing something ends only that episode.
use crate::common;

use common::{Spawn, drive, quiet, root};

use flowsim::geom::v2;
use flowsim::planner::follow::pursuit_kappa;
use flowsim::protocol::HORIZON;
use flowsim::runtime::Runtime;
use flowsim::scenario::Scenario;
use flowsim::sim::runner::LoadedScenario;
use flowsim::sim::{
    Driver, DriverError, EpisodeStart, Observation, Observer, Outcome, Plan, StepRecord,
};
use flowsim::traffic::{EgoPlacement, SumoTraffic, TrafficBackend};
use flowsim::vehicle::{Control, VehicleParams};

/// Holds a speed along the route (pure pursuit), or with `kappa_bias` set, a fixed curvature.
struct Cruise {
    speed_mps: f64,
    kappa_bias: f64,
}

impl Driver for Cruise {
    fn name(&self) -> &str {
        "cruise"
    }
    fn begin_episode(&mut self, _start: &EpisodeStart<'_>) -> Result<(), DriverError> {
        Ok(())
    }
    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError> {
        let target = obs.route.centerline.point_at(obs.progress_m + 8.0);
        let pursuit = if self.kappa_bias == 0.0 {
            pursuit_kappa(obs.ego.position(), obs.ego.heading_rad, target)
        } else {
            0.0
        };
        let kappa = pursuit + self.kappa_bias;
        let accel = (self.speed_mps - obs.ego.speed_mps) * 2.0;
        Ok(Plan::new(vec![
            Control {
                accel_mps2: accel,
                kappa_per_m: kappa
            };
            HORIZON
        ]))
    }
}

/// (id, x, y, speed) of each agent.
type AgentRow = (String, f64, f64, f64);

/// Records what the tests look at: (step, ego progress, agents) per step.
#[derive(Default)]
struct Trace {
    steps: Vec<(u64, f64, Vec<AgentRow>)>,
    off_drivable: u64,
}

impl Observer for Trace {
    fn on_step(&mut self, rec: &StepRecord<'_>) {
        let agents = rec
            .traffic
            .agents
            .iter()
            .map(|a| (a.id.clone(), a.center.x, a.center.y, a.speed_mps))
            .collect();
        self.steps.push((rec.step, rec.progress_m, agents));
        self.off_drivable += u64::from(rec.off_drivable.is_some());
    }
}

/// Where the cosim tests' seed puts a cruising ego.
fn spawn(s_m: f64, speed_mps: f64, steps: u64) -> Spawn {
    Spawn {
        s_m,
        speed_mps,
        seed: 7,
        pre_steps: 0,
        steps,
    }
}

#[test]
fn a_sumo_follower_brakes_behind_a_slow_ego_and_does_not_hit_it() {
    let loaded = quiet("parma_street_01");
    let route = common::route(&loaded, "r00");
    let edges = route.edges.clone();
    let mut trace = Trace::default();
    let mut added = false;
    let outcome = drive(
        &loaded,
        &route,
        spawn(60.0, 3.0, 500),
        &mut Cruise {
            speed_mps: 3.0,
            kappa_bias: 0.0,
        },
        &mut [&mut trace],
        &mut |t, _| {
            if !added {
                t.sumo().add_route("follow", &edges).expect("route");
                t.sumo()
                    .add_vehicle("follower", "follow", "DEFAULT_VEHTYPE")
                    .expect("follower");
                added = true;
            }
        },
    );
    assert!(
        outcome.is_none() || outcome == Some(Outcome::Success),
        "{outcome:?}"
    );
    let speeds: Vec<f64> = trace
        .steps
        .iter()
        .filter_map(|(_, _, a)| a.iter().find(|x| x.0 == "follower").map(|x| x.3))
        .collect();
    assert!(
        speeds.len() > 300,
        "the follower was in the network: {}",
        speeds.len()
    );
    let peak = speeds.iter().copied().fold(0.0, f64::max);
    let last = speeds[speeds.len() - 1];
    assert!(
        peak > 5.0,
        "it drove faster than the ego first: peak {peak:.1}"
    );
    assert!(last < 3.5, "then it slowed to the ego's 3 m/s: {last:.2}");
}

#[test]
fn a_car_on_the_minor_arm_yields_to_the_ego_on_the_priority_road() {
    // parma_tjunction_01: r04 drives east on the priority road; r02 comes north from the
    // give-way arm and turns left (west) across the ego's lane.
    let loaded = quiet("parma_tjunction_01");
    let route = common::route(&loaded, "r04");
    let minor_edges = loaded.scenario.route("r02").expect("r02").edges.clone();
    let junction = loaded
        .map
        .junctions
        .iter()
        .find(|j| j.kind.as_str().starts_with("priority"))
        .expect("junction")
        .center;
    let mut trace = Trace::default();
    let outcome = drive(
        &loaded,
        &route,
        spawn(20.0, 6.0, 700),
        &mut Cruise {
            speed_mps: 6.0,
            kappa_bias: 0.0,
        },
        &mut [&mut trace],
        &mut |t, k| {
            if k == 0 {
                t.sumo().add_route("minor", &minor_edges).expect("route");
                t.sumo()
                    .add_vehicle("minor_car", "minor", "DEFAULT_VEHTYPE")
                    .expect("car");
            }
        },
    );
    assert!(
        !matches!(outcome, Some(Outcome::Collision { .. })),
        "{outcome:?}"
    );
    let ego_s_at_junction = route.centerline.project(junction).s_m;
    // While the ego had not yet passed the junction, the minor car stopped short of it.
    let mut waited_steps = 0;
    let mut log = String::new();
    for (step, progress, agents) in &trace.steps {
        if let Some(m) = agents.iter().find(|a| a.0 == "minor_car") {
            let d = (v2(m.1, m.2) - junction).norm();
            if *step % 20 == 0 {
                log.push_str(&format!(
                    "step {step}: ego {:.1} m to junction, car {d:.1} m at {:.1} m/s\n",
                    ego_s_at_junction - progress,
                    m.3
                ));
            }
            if m.3 < 0.3 && d < 25.0 && *progress < ego_s_at_junction + 3.0 {
                waited_steps += 1;
            }
        }
    }
    assert!(
        waited_steps > 10,
        "the minor-road car should wait for the ego:\n{log}"
    );
}

#[test]
fn driving_into_a_stopped_car_is_a_collision_at_the_right_step() {
    let loaded = quiet("parma_street_01");
    let route = common::route(&loaded, "r01");
    let first = route.edges[0].clone();
    let map = &loaded.map;
    let lane = map
        .edge(map.edge_by_name(&first).expect("edge"))
        .lanes
        .iter()
        .map(|l| map.lane(*l))
        .find(|l| l.for_vehicles)
        .expect("vehicle lane");
    let lane_index = lane.index;
    // A car standing in the lane with its front 120 m along the route's first edge (the one
    // the street's mid-block crossing leaves long); the ego's centre starts at 20 m and it
    // cruises at 10 m/s (0.5 m a step) without braking.
    let front_m = (lane.length_m - 2.0).floor().min(120.0);
    assert!(front_m > 60.0, "{first} is {} m long", lane.length_m);
    let mut trace = Trace::default();
    let outcome = drive(
        &loaded,
        &route,
        spawn(20.0, 10.0, 400),
        &mut Cruise {
            speed_mps: 10.0,
            kappa_bias: 0.0,
        },
        &mut [&mut trace],
        &mut |t, k| {
            if k == 0 {
                t.sumo()
                    .add_route("block", std::slice::from_ref(&first))
                    .expect("route");
                t.sumo()
                    .add_stopped_vehicle("blocker", "block", &first, lane_index, front_m)
                    .expect("add");
            }
        },
    );
    let Some(Outcome::Collision { with }) = outcome else {
        panic!("expected a collision, got {outcome:?}")
    };
    assert_eq!(with, "blocker");
    // DEFAULT_VEHTYPE is 5 m long, so the blocker's rear is 5 m behind its front: contact when the
    // ego's front (its centre plus half its length, 0.5 m further each step) reaches it.
    let half_m = VehicleParams::mid_size_suv().length_m / 2.0;
    let contact = ((front_m - 5.0 - 20.0 - half_m) / 0.5).ceil() as u64;
    let (last_step, _, _) = trace.steps.last().expect("steps");
    assert!(
        (contact - 1..=contact + 1).contains(last_step),
        "collision at step {last_step}, contact at {contact}"
    );
}

#[test]
fn steering_off_the_road_records_drivable_area_violations() {
    // Steering right, towards the kerb: corners leave the drivable area before the centre leaves
    // the route corridor.
    let loaded = quiet("parma_street_03");
    let route = common::route(&loaded, "r00");
    let mut trace = Trace::default();
    let outcome = drive(
        &loaded,
        &route,
        spawn(30.0, 8.0, 400),
        &mut Cruise {
            speed_mps: 8.0,
            kappa_bias: -0.08,
        },
        &mut [&mut trace],
        &mut |_, _| {},
    );
    assert!(
        trace.off_drivable > 0,
        "no off-drivable step recorded ({outcome:?})"
    );
    match outcome {
        Some(Outcome::OutOfRoute {
            beyond_m,
            progress_m,
            ..
        }) => {
            // It ends at the first step past the margin: just past it, and after some progress.
            assert!((0.0..0.5).contains(&beyond_m), "{beyond_m} m");
            assert!(progress_m > 0.0);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn same_seed_same_trace_and_sumo_errors_end_only_the_episode() {
    let rt = Runtime::discover().expect("venv");
    let (s, _) = Scenario::resolve("parma_roundabout_03").expect("scenario");
    let loaded = LoadedScenario::load(&root(), s).expect("load");
    let run = |seed: Option<u64>| {
        loaded
            .run(
                &rt,
                0,
                seed,
                &mut flowsim::planner::LaneFollower::default(),
                &mut flowsim::vehicle::Kinematic::new(&VehicleParams::mid_size_suv()),
                &mut [],
            )
            .expect("episode")
    };
    let a = run(None);
    let b = run(None);
    assert!(a.steps > 100, "{a:?}");
    assert_eq!(a.trace_sha256, b.trace_sha256, "same seed, same trace");
    assert_eq!(a.steps, b.steps);
    let c = run(Some(a.seed + 1));
    assert_ne!(
        a.trace_sha256, c.trace_sha256,
        "another seed, another trace"
    );

    // SUMO refuses an ego whose route is not connected: that episode's error, not the process's.
    let mut traffic =
        SumoTraffic::start(&rt, &root(), &loaded.scenario, &loaded.map, 1, 60.0).expect("start");
    traffic.step(None).expect("step");
    let bogus = vec![
        loaded.scenario.routes[0].edges[0].clone(),
        "no_such_edge".to_owned(),
    ];
    let err = traffic.spawn_ego(
        &bogus,
        &EgoPlacement {
            center: v2(0.0, 0.0),
            heading_rad: 0.0,
            speed_mps: 0.0,
            length_m: VehicleParams::mid_size_suv().length_m,
            width_m: VehicleParams::mid_size_suv().width_m,
        },
    );
    assert!(err.is_err(), "SUMO accepted a bogus route");
    drop(traffic);
    let again = run(None);
    assert_eq!(
        again.trace_sha256, a.trace_sha256,
        "the next episode runs as before"
    );
}
