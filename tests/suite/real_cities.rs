//! Real cities drive like Parma (the real-cities issue): for each class of failure that
//! `flowsim explain` found on the shared real fixtures, the expert's episode that showed it, with
//! the real SUMO on the real net that `scenarios new` makes of the fixture, as a new user would.
//! Skips, saying so, where the fixtures are absent, except on CI.
use crate::common;

use common::root;
use std::path::Path;

use flowsim::map::{EdgeFunction, Map};

/// `scenarios new` on one fixture with the box `tools/real-fixtures` gives it.
fn fixture_project(file: &str, bbox: &str, name: &str) -> Option<tempfile::TempDir> {
    let dir = common::real_osm_fixtures()?;
    let project = common::scratch_project();
    let source = if file.ends_with(".pbf") {
        "--pbf"
    } else {
        "--osm"
    };
    let path = dir.join(file).display().to_string();
    let bbox = format!("--bbox={bbox}");
    let out = common::flowsim_in(
        project.path(),
        &["scenarios", "new", source, &path, &bbox, "--name", name],
    );
    common::assert_success(&out);
    Some(project)
}

/// The expert's episode (with the learned dynamics, as `eval` drives it): its summary.
fn expert_episode(project: &Path, name: &str, init: u32) -> serde_json::Value {
    let dynamics = root().join("models/dynamics").display().to_string();
    let init = init.to_string();
    let run = common::flowsim_in(
        project,
        &[
            "run",
            "--scenario",
            name,
            "--init",
            &init,
            "--dynamics",
            &dynamics,
            "--no-rerun",
            "--json",
        ],
    );
    common::assert_success(&run);
    let doc: serde_json::Value = serde_json::from_slice(&run.stdout).expect("json");
    doc["summary"].clone()
}

fn assert_success(summary: &serde_json::Value, what: &str) {
    assert_eq!(
        summary["outcome"]["kind"].as_str(),
        Some("success"),
        "{what}: {}",
        summary["outcome"]
    );
}

fn messages(summary: &serde_json::Value) -> Vec<String> {
    summary["sumo_messages"]
        .as_array()
        .map(|m| {
            m.iter()
                .filter_map(|x| x.as_str().map(str::to_owned))
                .collect()
        })
        .unwrap_or_default()
}

/// netconvert's joined programs ran every approach of a junction complex in turn (cycles up to
/// 476 s; the ego waited out whole episodes at a red light): no program on the net is longer
/// than netconvert's own 90-s cycle.
fn assert_signal_cycles_at_most_90_s(net: &Path) {
    let map = Map::load(net).expect("net");
    assert!(!map.tl_logics.is_empty(), "{} has signals", net.display());
    for tl in &map.tl_logics {
        let cycle: f64 = tl.phases.iter().map(|p| p.duration_secs).sum();
        assert!(
            cycle <= 90.0 + 1e-9,
            "{}: {} cycles in {cycle} s",
            net.display(),
            tl.sumo_id
        );
    }
}

/// Kingsway: the ego had waited at a junction with its body on a crossing of the junction
/// behind, where a pedestrian walked into it (init 0), and had rolled back into the car behind
/// at a standstill (init 6). Now the expert keeps a junction clear while the queue beyond it
/// leaves no room, flowsim takes gridlocked background cars out (and says so), and SUMO
/// teleports nobody, the ego least of all.
#[test]
fn kingsway_junction_the_expert_keeps_junctions_clear_and_gridlocks_clear() {
    let name = "rc_kingsway_junction";
    let Some(project) = fixture_project(
        "kingsway_junction.osm",
        "-2.3167561,53.4366252,-2.3004917,53.4572083",
        name,
    ) else {
        return;
    };
    assert_signal_cycles_at_most_90_s(&project.path().join(format!("sumo_nets/{name}.net.xml")));
    let crossing = expert_episode(project.path(), name, 0);
    assert_success(&crossing, "init 0");
    let said = messages(&crossing);
    assert!(
        said.iter()
            .any(|m| m.starts_with("flowsim removed") && m.ends_with("(a gridlock)")),
        "{said:?}"
    );
    assert!(!said.iter().any(|m| m.contains("teleported")), "{said:?}");
    assert_success(&expert_episode(project.path(), name, 6), "init 6");
    // Where SUMO itself had crashed (SIGSEGV in simulationStep at step 848 of init 5, every time):
    // moveToXY with keepRoute 3 put the ego on a bus lane of another connection inside a
    // junction. With keepRoute 1 the episode runs to an outcome.
    assert!(
        expert_episode(project.path(), name, 5)["steps"]
            .as_u64()
            .is_some_and(|n| n > 0)
    );

    // Init 2 had stood 195 s behind a "roadside" car: the slip road it was parked beside leaves
    // from the offside lane of the left-hand trunk road, so its kerb side is the trunk road's
    // lane, and the car stood in the ego's lane. It now parks on the slip road's other side.
    let scenario =
        flowsim::scenario::Scenario::load(&project.path().join(format!("scenarios/{name}.toml")))
            .expect("scenario");
    let map = Map::load(&scenario.net_path(project.path())).expect("net");
    let trunk = map.edge(map.edge_by_name("1003081554").expect("the trunk road"));
    for car in flowsim::traffic::demand::roadside_obstacles(&scenario, &map) {
        for l in &trunk.lanes {
            let lane = map.lane(*l);
            assert!(
                lane.shape.project(car.center).d_m.abs() > lane.width_m / 2.0,
                "{} stands on {}",
                car.id,
                lane.sumo_id
            );
        }
    }
    assert_success(&expert_episode(project.path(), name, 2), "init 2");
    // Init 4 left its route 0.26 m past the margin, swung across its lane coming back at 8.6
    // m/s from a U-turn through a kink of the lane geometry that no car can follow. Off its
    // line, the expert now comes back at the speed of the curve it steers.
    assert_success(&expert_episode(project.path(), name, 4), "init 4");
}

/// Fremantle: where the expert still times out (init 9, behind a queue that crawls through
/// the junction beyond), `explain` says for how long it stood waiting for what.
#[test]
fn fremantle_explain_says_what_held_a_timed_out_ego() {
    let name = "rc_fremantle_placement";
    let Some(project) = fixture_project(
        "fremantle_placement.osm",
        "115.7533608,-32.0379908,115.7579319,-32.034321",
        name,
    ) else {
        return;
    };
    let out = project.path().join("explain-init9");
    let explained = common::flowsim_in(
        project.path(),
        &[
            "explain",
            "--scenario",
            name,
            "--init",
            "9",
            "--out",
            &out.display().to_string(),
        ],
    );
    common::assert_success(&explained);
    let text = std::fs::read_to_string(out.join("explain.txt")).expect("explain.txt");
    assert!(text.contains(": timeout\n"), "{text}");
    assert!(text.contains("  standing, the driver waited "), "{text}");
    let doc: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("explain.json")).expect("json"))
            .expect("explain.json");
    let waited = doc["stall"]["driver_waited"]
        .as_array()
        .expect("driver_waited");
    assert!(!waited.is_empty(), "{doc}");
    let secs: Vec<f64> = waited.iter().filter_map(|w| w[1].as_f64()).collect();
    assert!(
        secs.windows(2).all(|w| w[0] >= w[1]),
        "longest first: {secs:?}"
    );
    assert!(secs.iter().sum::<f64>() > 30.0, "{secs:?}");
}

/// Borough: the ego waited 196 s at a red light of a joined 307-s program (init 2); unjoined,
/// it got through and then swerved into the next lane on an edge 0.2 m long where its route
/// changed lanes. The route now changes lanes on a longer edge, and init 2 arrives, as does
/// init 3 (a truck side by side with it, over the lane's edge).
#[test]
fn borough_signals_cycle_in_90_s_and_routes_change_lanes_off_stub_edges() {
    let name = "rc_borough_sausage_links";
    let Some(project) = fixture_project(
        "borough_sausage_links.osm",
        "-0.2482626,51.3511068,-0.0862909,51.5087304",
        name,
    ) else {
        return;
    };
    let net = project.path().join(format!("sumo_nets/{name}.net.xml"));
    assert_signal_cycles_at_most_90_s(&net);
    let map = Map::load(&net).expect("net");
    let edges: Vec<String> = [
        "-539534590#2",
        "-539534590#1",
        "-539534590#0",
        "-1134995870",
        "1134995868",
        "539534592#0",
        "-150182429#3",
        "-150182429#0",
    ]
    .map(str::to_owned)
    .to_vec();
    let route = map.route_via(&edges).expect("the route resolves");
    for w in route.lanes.windows(2) {
        let (a, b) = (map.lane(w[0]), map.lane(w[1]));
        if a.edge == b.edge && map.edge(a.edge).function == EdgeFunction::Normal {
            assert!(
                a.length_m >= 10.0,
                "a lane change on {} ({:.2} m long)",
                a.sumo_id,
                a.length_m
            );
        }
    }
    assert_success(&expert_episode(project.path(), name, 2), "init 2");
    assert_success(&expert_episode(project.path(), name, 3), "init 3");
}

/// Frederiksted: SUMO inserted a motorcycle onto the ego (init 8), on town roads that carried
/// the typemap's 100 km/h for trunk roads without maxspeed. With the US Virgin Islands'
/// defaults and insertions near the ego refused, it arrives.
#[test]
fn frederiksted_nothing_is_inserted_onto_the_ego() {
    let name = "rc_frederiksted";
    let Some(project) = fixture_project(
        "frederiksted.osm.pbf",
        "-64.886,17.707,-64.876,17.717",
        name,
    ) else {
        return;
    };
    assert_success(&expert_episode(project.path(), name, 8), "init 8");
}

/// Northgate: the ego cut a corner inside a junction over a neighbouring connection's lane,
/// 0.02 m past its own lane's margin, and the episode ended out of route (init 3). A junction
/// the route crosses is road all over.
#[test]
fn northgate_a_corner_cut_inside_a_junction_stays_on_the_route() {
    let name = "rc_northgate_dual_carriageway";
    let Some(project) = fixture_project(
        "northgate_dual_carriageway.osm",
        "-122.3340341,47.6842513,-122.3198428,47.7474274",
        name,
    ) else {
        return;
    };
    assert_success(&expert_episode(project.path(), name, 3), "init 3");
}
