//! Each committed net loads in SUMO through libsumo and steps 100 times without error.
use crate::common;

use flowsim::runtime::Runtime;
use flowsim::scenario;
use flowsim::traffic::{Sumo, SumoConfig};

#[test]
fn every_committed_net_steps_100_times_in_libsumo() {
    let rt = Runtime::discover().expect("venv");
    let root = common::root();
    for s in scenario::list(&root).expect("scenarios") {
        let mut sumo = Sumo::start(&rt, &SumoConfig::new(s.net_path(&root), 1))
            .unwrap_or_else(|e| panic!("{}: {e}", s.name));
        let route = &s.routes[0];
        sumo.add_route("probe", &route.edges)
            .unwrap_or_else(|e| panic!("{}: {e}", s.name));
        sumo.add_vehicle("probe0", "probe", "DEFAULT_VEHTYPE")
            .unwrap_or_else(|e| panic!("{}: {e}", s.name));
        for _ in 0..100 {
            sumo.step().unwrap_or_else(|e| panic!("{}: {e}", s.name));
        }
        assert!((sumo.time_secs().expect("time") - 5.0).abs() < 1e-9);
        sumo.close().expect("close");
    }
}

/// A route may be any connected lane path; the catalog's routes, made as shortest lane routes
/// between their ends, come out as the same lanes; a route through an edge that does not follow
/// its predecessor is refused with that edge's name and where its predecessor leads.
#[test]
fn a_route_is_any_connected_path_and_a_broken_one_names_its_edge() {
    use flowsim::map::Map;
    let root = common::root();
    let mut broken_checked = false;
    for s in scenario::list(&root).expect("scenarios") {
        let map = Map::load(&s.net_path(&root)).expect("net");
        for r in &s.routes {
            let via = map
                .route_via(&r.edges)
                .unwrap_or_else(|e| panic!("{} {}: {e}", s.name, r.id));
            let (first, last) = (
                map.edge_by_name(&r.edges[0]).expect("first"),
                map.edge_by_name(r.edges.last().expect("edges"))
                    .expect("last"),
            );
            assert_eq!(
                Some(&via),
                map.route(first, last).as_ref(),
                "{} {}",
                s.name,
                r.id
            );
            if !broken_checked && r.edges.len() >= 3 {
                // Drop the middle edge: the one after it no longer follows the first.
                let mut skip = r.edges.clone();
                let gone = skip.remove(1);
                let e = map.route_via(&skip).expect_err("a gap");
                assert!(
                    e.contains(&format!(
                        "edge 1 of the route, {:?}, does not follow {:?}",
                        skip[1], skip[0]
                    )) && e.contains(&gone),
                    "{e}"
                );
                let mut unknown = r.edges.clone();
                unknown[1] = "nope".to_owned();
                let e = map.route_via(&unknown).expect_err("unknown");
                assert!(
                    e.contains("edge 1 of the route, \"nope\", is not in the net"),
                    "{e}"
                );
                broken_checked = true;
            }
        }
    }
    assert!(broken_checked, "no route of 3 or more edges in the catalog");
}
