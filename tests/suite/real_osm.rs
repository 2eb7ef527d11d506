//! The importer on messy real-world OpenStreetMap data from ../shared/fixtures/real_osm/ (kept
//! outside the repository). Skips, saying so, where the fixtures are absent, except on CI (the
//! `CI` variable set), which has them: there their absence fails.
use crate::common;

use std::path::PathBuf;

use flowsim::map::Map;
use flowsim::osm::OsmData;
use flowsim::runtime::Runtime;

fn fixtures() -> Option<PathBuf> {
    let dir = common::root().join("../shared/fixtures/real_osm");
    if dir.is_dir() {
        return Some(dir);
    }
    if std::env::var_os("CI").is_some() {
        panic!(
            "{} is absent, and CI has it beside the clone",
            dir.display()
        );
    }
    eprintln!("SKIPPED: {} is absent", dir.display());
    None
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
        flowsim::map::build::build_net(&rt, name, &data, &path, &bbox, &out)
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
