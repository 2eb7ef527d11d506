//! The importer on messy real-world OpenStreetMap data from ../shared/fixtures/real_osm/ (kept
//! outside the repository). Skips, saying so, where the fixtures are absent, except on CI (the
//! `CI` variable set), which has them: there their absence fails.
use crate::common;

use std::path::PathBuf;

use flowsim::map::Map;
use flowsim::osm::OsmData;
use flowsim::runtime::Runtime;

fn fixtures() -> Option<PathBuf> {
    common::real_osm_fixtures()
}

#[test]
fn real_osm_extracts_build_into_nets_that_pass_the_invariants() {
    let Some(dir) = fixtures() else { return };
    let rt = Runtime::discover().expect("venv");
    let work = tempfile::tempdir().expect("tempdir");
    for file in [
        "tiny_roundabout.osm",
        "kingsway_junction.osm",
        "seattle_slip_lane.osm",
        "frederiksted.osm.pbf",
    ] {
        let path = dir.join(file);
        let data = OsmData::read_roads(&path).unwrap_or_else(|e| panic!("{e}"));
        let bbox = data.extent().expect("extent");
        let name = file.split('.').next().expect("stem");
        let out = work.path().join(format!("{name}.net.xml"));
        flowsim::map::build::build_net(&rt, name, &data, &path, &bbox, &Default::default(), &out)
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        let map = Map::load(&out).unwrap_or_else(|e| panic!("{file}: {e}"));
        let vehicle_lanes = map.lanes.iter().filter(|l| l.for_vehicles).count();
        assert!(vehicle_lanes > 0, "{file}: no vehicle lanes");
        assert!(
            !map.all_routes().is_empty(),
            "{file}: no entry-to-exit route"
        );
        eprintln!(
            "{file}: {vehicle_lanes} vehicle lanes, {} junctions, {} routes, {} warning(s)",
            map.junctions.len(),
            map.all_routes().len(),
            map.warnings().len()
        );
    }
}

/// `scenarios new` on a real extract: one command to a scenario whose routes `map routes` lists
/// and whose episodes the expert runs; the same name again is refused and leaves the files as
/// they were; a box beside the extract names the extract's own box.
#[test]
fn scenarios_new_turns_a_real_extract_into_a_scenario_that_runs() {
    let Some(dir) = fixtures() else { return };
    let project = tempfile::tempdir().expect("tempdir");
    std::fs::create_dir_all(project.path().join("scenarios")).expect("scenarios/");
    std::fs::write(project.path().join("Cargo.toml"), "").expect("marker");
    let osm = dir.join("tiny_roundabout.osm");
    let data = OsmData::read_roads(&osm).expect("osm");
    let bbox = data.extent().expect("extent").to_string();
    let osm_arg = osm.display().to_string();
    let new = |name: &str, bbox: &str| {
        common::flowsim_in(
            project.path(),
            &[
                "scenarios",
                "new",
                "--osm",
                &osm_arg,
                "--bbox",
                bbox,
                "--name",
                name,
            ],
        )
    };
    let out = new("tiny_rb", &bbox);
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        text.contains("tiny_rb: roundabout (ood, category guessed)"),
        "{text}"
    );
    let toml = project.path().join("scenarios/tiny_rb.toml");
    let s = flowsim::scenario::Scenario::load(&toml).expect("the scenario loads");
    assert_eq!(s.initial_conditions.len(), 10);
    assert!(!s.routes.is_empty());
    assert_eq!(s.osm.as_deref(), Some("osm/tiny_rb.osm"));
    let listed = common::flowsim_in(
        project.path(),
        &["map", "routes", "--scenario", "tiny_rb", "--json"],
    );
    common::assert_success(&listed);
    let doc: serde_json::Value = serde_json::from_slice(&listed.stdout).expect("json");
    assert_eq!(doc["routes"].as_array().map(Vec::len), Some(s.routes.len()));
    assert!(
        doc["routes"][0]["lanes"]
            .as_array()
            .is_some_and(|l| !l.is_empty())
    );
    assert!(doc["routes"][0]["error"].is_null());
    let run = common::flowsim_in(
        project.path(),
        &[
            "run",
            "--scenario",
            "tiny_rb",
            "--init",
            "0",
            "--driver",
            "expert",
            "--vehicle",
            "plant",
            "--no-rerun",
            "--json",
        ],
    );
    common::assert_success(&run);
    let episode: serde_json::Value = serde_json::from_slice(&run.stdout).expect("json");
    assert!(episode["summary"]["steps"].as_u64().is_some_and(|n| n > 0));

    let before = std::fs::read(&toml).expect("toml");
    let again = new("tiny_rb", &bbox);
    assert!(!again.status.success());
    let err = String::from_utf8_lossy(&again.stderr).into_owned();
    assert!(
        err.contains("tiny_rb.toml exists") && err.contains("--replace"),
        "{err}"
    );
    assert_eq!(std::fs::read(&toml).expect("toml"), before);

    let beside = new("beside", "10.0,44.0,10.01,44.01");
    assert!(!beside.status.success());
    let err = String::from_utf8_lossy(&beside.stderr).into_owned();
    assert!(err.contains(&osm_arg) && err.contains(&bbox[..6]), "{err}");
    assert!(!project.path().join("scenarios/beside.toml").exists());
}
