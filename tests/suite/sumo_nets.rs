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
