//! libsumo through pyo3, for real: a netgenerate grid, a few vehicles, 200 steps.
use flowsim::runtime::Runtime;
use flowsim::traffic::{Sumo, SumoConfig};

#[test]
fn libsumo_moves_vehicles_on_a_generated_grid() {
    let rt = Runtime::discover().expect("venv");
    let dir = tempfile::tempdir().expect("tempdir");
    let net = dir.path().join("grid.net.xml");
    let status = rt
        .sumo_command("netgenerate")
        .args([
            "--grid",
            "--grid.number",
            "3",
            "--grid.length",
            "100",
            "--default.lanenumber",
            "1",
        ])
        .arg("--output-file")
        .arg(&net)
        .status()
        .expect("run netgenerate");
    assert!(status.success(), "netgenerate failed");

    let mut sumo = Sumo::start(&rt, &SumoConfig::new(&net, 42)).expect("start SUMO");
    // A second simulation in the same process is refused, not silently shared.
    assert!(Sumo::start(&rt, &SumoConfig::new(&net, 42)).is_err());
    sumo.add_route("north", &["A0A1".to_owned(), "A1A2".to_owned()])
        .expect("route");
    for i in 0..3 {
        sumo.add_vehicle(&format!("veh{i}"), "north", "DEFAULT_VEHTYPE")
            .expect("vehicle");
    }
    let mut first_seen = std::collections::BTreeMap::new();
    let mut last_seen = std::collections::BTreeMap::new();
    for _ in 0..200 {
        sumo.step().expect("step");
        for id in sumo.vehicle_ids().expect("ids") {
            let pos = sumo.vehicle_position_m(&id).expect("position");
            first_seen.entry(id.clone()).or_insert(pos);
            last_seen.insert(id, pos);
        }
    }
    assert!(
        (sumo.time_secs().expect("time") - 10.0).abs() < 1e-9,
        "200 steps of 50 ms"
    );
    assert_eq!(
        first_seen.len(),
        3,
        "all three vehicles were inserted: {first_seen:?}"
    );
    for (id, (x0, y0)) in &first_seen {
        let (x1, y1) = last_seen[id];
        let moved_m = (x1 - x0).hypot(y1 - y0);
        assert!(moved_m > 20.0, "{id} moved only {moved_m:.1} m");
    }
    sumo.close().expect("close");
    // Closed cleanly: the process can start the next simulation.
    let mut again = Sumo::start(&rt, &SumoConfig::new(&net, 7)).expect("restart SUMO");
    again.step().expect("step after restart");
}
