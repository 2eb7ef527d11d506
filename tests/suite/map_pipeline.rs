//! The Parma map pipeline: golden summaries, invariants on all 54 nets, routes that resolve,
//! byte-for-byte rebuilds, and the PBF import round trip.
use crate::common;

use common::root;
use std::path::Path;

use flowsim::map::Map;
use flowsim::osm::OsmData;
use flowsim::runtime::Runtime;
use flowsim::scenario::{self, Scenario, Split};

fn catalog() -> Vec<Scenario> {
    scenario::list(&root()).expect("scenarios load")
}

#[test]
fn golden_summaries_of_imported_nets() {
    let goldens = [
        "parma_roundabout_03",
        "parma_crossroad_04",
        "parma_crossroad_05",
        "parma_tjunction_02",
        "parma_highway_03",
        "parma_heldout_03",
    ]
    .map(|name| {
        let map =
            Map::load(&root().join("sumo_nets").join(format!("{name}.net.xml"))).expect("load");
        (format!("maps/{name}.txt"), map.summary().into_bytes())
    });
    common::assert_goldens(goldens);
}

#[test]
fn catalog_has_50_fixed_scenarios_and_4_extra_with_10_initial_conditions_each() {
    let all = catalog();
    assert_eq!(all.len(), 54);
    assert_eq!(all.iter().filter(|s| s.split == Split::Id).count(), 40);
    assert_eq!(all.iter().filter(|s| s.split == Split::Ood).count(), 10);
    assert_eq!(all.iter().filter(|s| s.split == Split::Extra).count(), 4);
    assert_eq!(all.iter().filter(|s| s.split.is_fixed()).count(), 50);
    assert!(all.iter().all(|s| s.initial_conditions.len() == 10));
    assert!(all.iter().any(|s| s.name == "parma_roundabout_03"));
    let id: Vec<&Scenario> = all.iter().filter(|s| s.split == Split::Id).collect();
    let roundabouts = id
        .iter()
        .filter(|s| s.category == flowsim::scenario::Category::Roundabout)
        .count();
    assert_eq!(
        roundabouts, 15,
        "15 of 40 in-distribution scenarios (37.5%) are roundabouts"
    );
}

#[test]
fn the_ood_highways_run_at_the_papers_speeds_and_the_faster_ones_are_extra() {
    use flowsim::scenario::Category;
    let fastest_kmh = |s: &Scenario| {
        let map = Map::load(&s.net_path(&root())).expect("net");
        map.lanes
            .iter()
            .filter(|l| l.for_vehicles)
            .map(|l| l.speed_mps * 3.6)
            .fold(0.0, f64::max)
    };
    let all = catalog();
    let highways: Vec<&Scenario> = all
        .iter()
        .filter(|s| s.category == Category::Highway)
        .collect();
    assert_eq!(highways.len(), 6);
    for s in &highways {
        assert_eq!(s.split, Split::Ood, "{}", s.name);
        let v = fastest_kmh(s);
        // The paper's highways run "up to 90 km/h"; 60 km/h and more: a highway still.
        assert!((60.0..=90.0 + 1e-6).contains(&v), "{}: {v} km/h", s.name);
    }
    let fast: Vec<&Scenario> = all
        .iter()
        .filter(|s| s.category == Category::HighwayFast)
        .collect();
    assert_eq!(fast.len(), 4);
    for s in &fast {
        assert_eq!(s.split, Split::Extra, "{}", s.name);
        let v = fastest_kmh(s);
        assert!(v > 90.0 + 1e-6, "{}: {v} km/h", s.name);
    }
}

#[test]
fn invariants_hold_and_every_route_resolves_on_all_54_nets() {
    for s in catalog() {
        let map = Map::load(&s.net_path(&root())).unwrap_or_else(|e| panic!("{}: {e}", s.name));
        assert!(
            map.violations().is_empty(),
            "{}: {:?}",
            s.name,
            map.violations()
        );
        assert!(
            map.warnings().is_empty(),
            "{}: {:?}",
            s.name,
            map.warnings()
        );
        s.check_routes(&map)
            .unwrap_or_else(|e| panic!("{}: {e}", s.name));
        for ic in &s.initial_conditions {
            let route = s.route(&ic.route).expect("route id");
            let first = map.edge_by_name(&route.edges[0]).expect("first edge");
            let last = map
                .edge_by_name(route.edges.last().expect("edges"))
                .expect("last edge");
            let lanes = map
                .route(first, last)
                .unwrap_or_else(|| panic!("{} ic {}: no lane route", s.name, ic.index));
            assert_eq!(
                map.route_edges(&lanes),
                route.edges,
                "{} ic {}",
                s.name,
                ic.index
            );
        }
        // Spatial queries agree with the geometry: a lane's midpoint is nearest to that lane.
        let lane = map
            .lanes
            .iter()
            .position(|l| l.for_vehicles)
            .expect("a vehicle lane");
        let l = &map.lanes[lane];
        let mid = l.shape.point_at(l.shape.length_m() / 2.0);
        let (_, frenet) = map.nearest_lane(mid).expect("nearest");
        assert!(frenet.d_m.abs() < 1e-6, "{}: {frenet:?}", s.name);
        assert!(
            map.drivable_area().contains(mid),
            "{}: lane midpoint is drivable",
            s.name
        );
    }
}

#[test]
fn map_build_regenerates_the_committed_extract_and_nets_byte_for_byte() {
    let rt = Runtime::discover().expect("venv");
    let (data, catalog) = flowsim::scenario::synth::generate();
    let committed = std::fs::read_to_string(root().join("osm/parma.osm")).expect("osm/parma.osm");
    assert!(
        data.to_xml() == committed,
        "osm synth differs from osm/parma.osm"
    );
    let dir = tempfile::tempdir().expect("tempdir");
    let osm_path = root().join("osm/parma.osm");
    for entry in catalog {
        let s = Scenario::resolve(&entry.name).expect("scenario").0;
        let out = dir.path().join(format!("{}.net.xml", s.name));
        flowsim::map::build::build_net(
            &rt,
            &s.name,
            &data,
            &osm_path,
            &s.bbox,
            &s.netconvert,
            &out,
        )
        .expect("build");
        let fresh = std::fs::read(&out).expect("fresh");
        let kept = std::fs::read(s.net_path(&root())).expect("committed");
        assert!(
            fresh == kept,
            "{}: rebuilt net differs from the committed one",
            s.name
        );
    }
}

#[test]
fn pbf_import_round_trips_through_osmium() {
    let osmium = Path::new("/usr/bin/osmium");
    assert!(osmium.exists(), "osmium-tool is missing: run tools/setup");
    let dir = tempfile::tempdir().expect("tempdir");
    let data = OsmData::read_xml(&root().join("osm/parma.osm")).expect("read");
    let s = Scenario::resolve("parma_roundabout_03")
        .expect("scenario")
        .0;
    let bbox = s.bbox;
    let crop = data.crop(&bbox);
    let xml = dir.path().join("crop.osm");
    let pbf = dir.path().join("crop.osm.pbf");
    std::fs::write(&xml, data.to_xml()).expect("write xml");
    let status = std::process::Command::new(osmium)
        .arg("cat")
        .arg(&xml)
        .arg("-o")
        .arg(&pbf)
        .arg("--overwrite")
        .status()
        .expect("osmium");
    assert!(status.success());
    let back = flowsim::osm::pbf::read(&pbf, Some(&bbox)).expect("pbf import");
    assert_eq!(back.ways, crop.ways, "complete ways in the bbox");
    assert_eq!(back.nodes.len(), crop.nodes.len());
    for (id, n) in &crop.nodes {
        let m = &back.nodes[id];
        assert!(
            (m.lat_deg - n.lat_deg).abs() < 1e-9
                && (m.lon_deg - n.lon_deg).abs() < 1e-9
                && m.tags == n.tags,
            "node {id}"
        );
    }
    // And through the CLI: the imported XML equals our own crop's XML.
    let out = dir.path().join("imported.osm");
    let cli = std::process::Command::new(env!("CARGO_BIN_EXE_flowsim"))
        .args(["osm", "import", "--pbf"])
        .arg(&pbf)
        .arg("--bbox")
        .arg(bbox.to_string())
        .arg("--out")
        .arg(&out)
        .output()
        .expect("flowsim osm import");
    common::assert_success(&cli);
    assert_eq!(
        std::fs::read_to_string(&out).expect("imported"),
        crop.to_xml()
    );
}
