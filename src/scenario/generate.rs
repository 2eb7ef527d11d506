//! Authoring the catalog: for each layout of the Parma extract, build its net, find every
//! feasible route, draw a traffic spec and 10 initial conditions from a generator seeded by the
//! scenario's name, and write `scenarios/NAME.toml`. Run by `flowsim scenarios generate`.
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use super::synth::CatalogEntry;
use super::{Category, ObstaclePlacement, StartDraw, draw_lane_obstacle, round};
use super::{
    Endpoint, EntryDensity, INITIAL_CONDITIONS, InitialCondition, QueueSpec, RouteSpec, Scenario,
    StaticObstacleSpec, TrafficSpec, VehicleMix,
};
use crate::map::{EdgeFunction, Map, MapError};
use crate::osm::OsmData;
use crate::rng::SplitMix64;
use crate::runtime::Runtime;

/// `scenarios generate`: every entry of the Parma catalog built from the extract at `osm_path`
/// and written to `root/scenarios/NAME.toml`; `each(done, total, name)` hears each name before
/// it is built. Returns how many were written.
pub fn write_catalog(
    rt: &Runtime,
    root: &Path,
    osm_path: &Path,
    each: &mut dyn FnMut(usize, usize, &str),
) -> Result<usize, MapError> {
    let data = OsmData::read_roads(osm_path)?;
    let (_, catalog) = super::synth::generate();
    for (done, entry) in catalog.iter().enumerate() {
        each(done, catalog.len(), &entry.name);
        let s = scenario_for(rt, root, &data, osm_path, entry)?;
        let path = root.join("scenarios").join(format!("{}.toml", s.name));
        crate::fsutil::write_atomic(&path, s.to_toml().as_bytes())
            .map_err(|source| MapError::Io { path, source })?;
    }
    Ok(catalog.len())
}

/// Builds the entry's net under `root/sumo_nets` and returns its scenario.
pub fn scenario_for(
    rt: &Runtime,
    root: &Path,
    osm: &OsmData,
    osm_path: &Path,
    entry: &CatalogEntry,
) -> Result<Scenario, MapError> {
    let net_path = root
        .join("sumo_nets")
        .join(format!("{}.net.xml", entry.name));
    crate::map::build::build_net(
        rt,
        &entry.name,
        osm,
        osm_path,
        &entry.bbox,
        &Default::default(),
        &net_path,
    )?;
    let map = Map::load(&net_path)?;
    from_map(entry, &map)
}

/// Entries, exits, and the routes between them.
type Endpoints = (Vec<Endpoint>, Vec<Endpoint>, Vec<RouteSpec>);

/// The entries and exits of every route the map has (each edge once, sorted), and the
/// routes between them; an error when there is none.
fn endpoints_and_routes(entry: &CatalogEntry, map: &Map) -> Result<Endpoints, MapError> {
    let routes_found = map.all_routes();
    let mut entry_edges: Vec<String> = routes_found
        .iter()
        .map(|(e, _, _)| map.edge(*e).sumo_id.clone())
        .collect();
    let mut exit_edges: Vec<String> = routes_found
        .iter()
        .map(|(_, x, _)| map.edge(*x).sumo_id.clone())
        .collect();
    entry_edges.sort();
    entry_edges.dedup();
    exit_edges.sort();
    exit_edges.dedup();
    let entries: Vec<Endpoint> = entry_edges
        .iter()
        .enumerate()
        .map(|(i, e)| Endpoint {
            id: format!("e{i}"),
            edge: e.clone(),
        })
        .collect();
    let exits: Vec<Endpoint> = exit_edges
        .iter()
        .enumerate()
        .map(|(i, e)| Endpoint {
            id: format!("x{i}"),
            edge: e.clone(),
        })
        .collect();
    let id_of = |list: &[Endpoint], edge: &str| {
        list.iter()
            .find(|p| p.edge == edge)
            .map(|p| p.id.clone())
            .unwrap_or_default()
    };
    let routes: Vec<RouteSpec> = routes_found
        .iter()
        .enumerate()
        .map(|(i, (e, x, r))| RouteSpec {
            id: format!("r{i:02}"),
            entry: id_of(&entries, &map.edge(*e).sumo_id),
            exit: id_of(&exits, &map.edge(*x).sumo_id),
            length_m: round(r.length_m, 1),
            edges: map.route_edges(r),
        })
        .collect();
    if routes.is_empty() {
        return Err(MapError::Invalid {
            path: map.path.clone(),
            cause: format!("scenario {}: no route from an entry to an exit", entry.name),
        });
    }
    Ok((entries, exits, routes))
}

/// The scenario's traffic, drawn from `rng` after nothing else.
fn traffic_spec(
    entry: &CatalogEntry,
    map: &Map,
    entries: &[Endpoint],
    routes: &[RouteSpec],
    rng: &mut SplitMix64,
) -> TrafficSpec {
    let highway = entry.category.is_highway();
    let base_rate = match entry.category {
        Category::Highway | Category::HighwayFast => 1400.0,
        Category::Street => 300.0,
        Category::Roundabout => 320.0,
        _ => 260.0,
    };
    let density = entries
        .iter()
        .map(|e| EntryDensity {
            entry: e.id.clone(),
            vehicles_per_hour: round(base_rate * rng.range(0.6, 1.2), 0),
            profile: [0.0, 60.0, 120.0, 180.0]
                .iter()
                .map(|t| [*t, round(rng.range(0.5, 1.4), 2)])
                .collect(),
        })
        .collect();
    let vehicle_mix = if highway {
        VehicleMix {
            car: 0.78,
            truck: 0.15,
            bus: 0.02,
            motorcycle: 0.05,
        }
    } else {
        VehicleMix {
            car: 0.82,
            truck: 0.05,
            bus: 0.04,
            motorcycle: 0.09,
        }
    };
    let junction = !(entry.category == Category::Street || highway);
    let queues = if junction && !routes.is_empty() {
        vec![QueueSpec {
            route: routes[rng.below(routes.len())].id.clone(),
            vehicles: 2 + rng.below(3) as u32,
            speed_mps: if rng.unit() < 0.5 { 0.0 } else { 1.5 },
        }]
    } else {
        Vec::new()
    };
    let normal_lanes: Vec<&crate::map::Lane> = map
        .lanes
        .iter()
        .filter(|l| {
            l.for_vehicles && map.edge(l.edge).function == EdgeFunction::Normal && l.length_m > 40.0
        })
        .collect();
    let mut normal_lanes = normal_lanes;
    normal_lanes.sort_by(|a, b| a.sumo_id.cmp(&b.sumo_id));
    let static_obstacles = if normal_lanes.is_empty() || highway {
        Vec::new()
    } else {
        let l = normal_lanes[rng.below(normal_lanes.len())];
        vec![StaticObstacleSpec {
            lane: l.sumo_id.clone(),
            pos_m: round(l.length_m * rng.range(0.3, 0.6), 1),
            placement: ObstaclePlacement::Roadside,
        }]
    };
    TrafficSpec {
        vehicle_mix,
        density,
        pedestrians_per_hour: if highway {
            0.0
        } else {
            round(rng.range(100.0, 260.0), 0)
        },
        cyclists_per_hour: if highway {
            0.0
        } else {
            round(rng.range(20.0, 70.0), 0)
        },
        driver_spread: round(rng.range(0.5, 1.0), 2),
        queues,
        static_obstacles,
    }
}

/// The 10 fixed initial conditions, drawn from `rng` after the traffic.
fn initial_conditions(
    entry: &CatalogEntry,
    map: &Map,
    routes: &[RouteSpec],
    rng: &mut SplitMix64,
) -> Vec<InitialCondition> {
    // Spread the 10 fixed starts over the routes: every route before any repeats.
    let mut order: Vec<usize> = (0..routes.len()).collect();
    for i in (1..order.len()).rev() {
        order.swap(i, rng.below(i + 1));
    }
    let mut obstacle_rng = SplitMix64::from_name(&format!("{}/obstacles", entry.name));
    (0..INITIAL_CONDITIONS)
        .map(|k| {
            let route = &routes[order[k % order.len().max(1)]];
            let first_lane_speed = map
                .edge_by_name(&route.edges[0])
                .and_then(|e| map.edge(e).lanes.first().map(|l| map.lane(*l).speed_mps))
                .unwrap_or(10.0);
            let seed = rng.next_u64() >> 33;
            let start = StartDraw::draw(rng);
            InitialCondition {
                index: k as u32,
                seed,
                route: route.id.clone(),
                spawn_time_secs: start.spawn_time_secs,
                initial_speed_mps: start.initial_speed_mps(first_lane_speed),
                obstacle: draw_lane_obstacle(&mut obstacle_rng, map, entry.category, &route.edges),
            }
        })
        .collect()
}

pub fn from_map(entry: &CatalogEntry, map: &Map) -> Result<Scenario, MapError> {
    let mut rng = SplitMix64::from_name(&entry.name);
    let (entries, exits, routes) = endpoints_and_routes(entry, map)?;
    let traffic = traffic_spec(entry, map, &entries, &routes, &mut rng);
    let initial_conditions = initial_conditions(entry, map, &routes, &mut rng);
    let longest = routes.iter().map(|r| r.length_m).fold(0.0, f64::max);
    Ok(Scenario {
        name: entry.name.clone(),
        split: entry.split,
        category: entry.category,
        description: entry.description.clone(),
        bbox: entry.bbox,
        osm: None,
        netconvert: Default::default(),
        max_duration_secs: round(40.0 + longest / 3.0, 0),
        entries,
        exits,
        routes,
        traffic,
        initial_conditions,
    })
}

/// How far past the box `scenarios new` keeps roads, m: room for the entry edges.
pub const CLIP_MARGIN_M: f64 = 20.0;

/// What `scenarios new` is given.
#[derive(Debug, Clone)]
pub struct NewScenario {
    pub name: String,
    /// OSM XML, or PBF by extension `.pbf` (read only within `bbox`).
    pub source: PathBuf,
    pub bbox: crate::osm::BBox,
    /// `None`: guessed from the net ([`guess_category`]).
    pub category: Option<Category>,
    pub split: super::Split,
    /// Replace a scenario of that name.
    pub replace: bool,
    /// Left-hand traffic; `None`: from the roads' `driving_side` tags, else from where the box
    /// lies ([`crate::osm::driving::left_hand_region`]).
    pub lefthand: Option<bool>,
}

/// What `scenarios new` wrote.
#[derive(Debug, Clone)]
pub struct NewScenarioOutcome {
    pub scenario: Scenario,
    pub toml_path: PathBuf,
    pub osm_path: PathBuf,
    pub net_path: PathBuf,
    pub category_guessed: bool,
    /// The net's warnings ([`Map::warnings`]) and the build's.
    pub warnings: Vec<String>,
    /// Which side traffic drives on, and why.
    pub driving_side: String,
    /// Which default speed limits roads without `maxspeed` got ([`crate::osm::speed`]).
    pub speed_limits: String,
}

/// A category from the net's shape: a roundabout, else a motorway-speed lane (90 km/h or more),
/// else the most arms at a junction (4 or more: a crossroad, 3: a T-junction), else a street.
pub fn guess_category(map: &Map) -> Category {
    if !map.roundabouts.is_empty() {
        return Category::Roundabout;
    }
    let normal = |e: &crate::map::Edge| e.function == EdgeFunction::Normal;
    if map
        .lanes
        .iter()
        .any(|l| l.for_vehicles && normal(map.edge(l.edge)) && l.speed_mps >= 25.0)
    {
        return Category::Highway;
    }
    // Arms: the other junctions a junction's normal edges lead to or come from.
    let mut arms: std::collections::BTreeMap<u32, BTreeSet<u32>> = Default::default();
    for e in map.edges.iter().filter(|e| normal(e)) {
        if let (Some(a), Some(b)) = (e.from, e.to) {
            arms.entry(a.0).or_default().insert(b.0);
            arms.entry(b.0).or_default().insert(a.0);
        }
    }
    match arms.values().map(BTreeSet::len).max().unwrap_or(0) {
        n if n >= 4 => Category::Crossroad,
        3 => Category::Tjunction,
        _ => Category::Street,
    }
}

/// `scenarios new`: crops the extract to the box, builds the net, finds the entries, exits and
/// routes, draws traffic and 10 initial conditions (seeded by the name), and writes
/// `osm/NAME.osm` (the crop, for `map build`), `sumo_nets/NAME.net.xml` and
/// `scenarios/NAME.toml` under `root`. Everything is built in a temporary folder first and
/// moved in only when it all worked, so a failure leaves nothing half-written and nothing
/// replaced.
pub fn new_scenario(
    rt: &Runtime,
    root: &Path,
    n: &NewScenario,
) -> Result<NewScenarioOutcome, super::ScenarioError> {
    use super::ScenarioError;
    super::check_name(&n.name)?;
    let toml_path = root.join("scenarios").join(format!("{}.toml", n.name));
    let osm_rel = format!("osm/{}.osm", n.name);
    let osm_path = root.join(&osm_rel);
    let net_path = root.join("sumo_nets").join(format!("{}.net.xml", n.name));
    let invalid = |field: &str, cause: String| ScenarioError::Invalid {
        path: n.source.clone(),
        field: field.to_owned(),
        cause,
    };
    if !n.replace {
        for p in [&toml_path, &osm_path, &net_path] {
            if p.exists() {
                return Err(invalid(
                    "name",
                    format!(
                        "{} exists: choose another --name, or pass --replace",
                        p.display()
                    ),
                ));
            }
        }
    }
    let map_err = |e: MapError| invalid("net", e.to_string());
    let osm_err = |e: crate::osm::OsmError| invalid("osm", e.to_string());
    let data = if n.source.extension().is_some_and(|e| e == "pbf") {
        crate::osm::pbf::read(&n.source, Some(&n.bbox)).map_err(osm_err)?
    } else {
        OsmData::read_roads(&n.source).map_err(osm_err)?
    };
    // Real extracts hold whole roads, kilometres past a small box: cut them at the box.
    let mut crop = data
        .crop_roads(&n.bbox, &n.source)
        .map_err(osm_err)?
        .clip(&n.bbox, CLIP_MARGIN_M);
    let work = tempfile::Builder::new()
        .prefix("flowsim-new-")
        .tempdir()
        .map_err(|source| ScenarioError::Io {
            path: std::env::temp_dir(),
            source,
        })?;
    let (osm_tmp, net_tmp) = (work.path().join("crop.osm"), work.path().join("net.xml"));
    let write = |path: &Path, bytes: &[u8]| {
        crate::fsutil::write_atomic(path, bytes).map_err(|source| ScenarioError::Io {
            path: path.to_owned(),
            source,
        })
    };
    let (lon, lat) = (
        (n.bbox.west_deg + n.bbox.east_deg) / 2.0,
        (n.bbox.south_deg + n.bbox.north_deg) / 2.0,
    );
    // In the crop itself, so that `map build` on osm/NAME.osm builds the same net.
    let speed_limits = match crate::osm::speed::fill_defaults(&mut crop, lon, lat) {
        Some(filled) => filled.describe(),
        None => "speed limits: no country defaults for this box; netconvert's typemap gives roads without maxspeed their type's speed".to_owned(),
    };
    write(&osm_tmp, crop.to_xml().as_bytes())?;
    let (lefthand, driving_side) = match (n.lefthand, crate::osm::driving::tagged_side(&crop)) {
        (Some(l), _) => (l, "as given (--lefthand)".to_owned()),
        (None, Some(side)) => (
            side == "left",
            format!("from the roads' driving_side={side}"),
        ),
        (None, None) => match crate::osm::driving::left_hand_region(lon, lat) {
            Some(region) => (true, format!("the box lies in {region}")),
            None => (
                false,
                "the box lies in no left-hand-traffic region".to_owned(),
            ),
        },
    };
    let driving_side = format!(
        "{}-hand traffic: {driving_side}",
        if lefthand { "left" } else { "right" }
    );
    let options = crate::map::build::NetOptions {
        lefthand,
        ..Default::default()
    };
    let built =
        crate::map::build::build_net(rt, &n.name, &crop, &osm_path, &n.bbox, &options, &net_tmp)
            .map_err(map_err)?;
    let map = Map::load(&net_tmp).map_err(map_err)?;
    let category_guessed = n.category.is_none();
    let category = n.category.unwrap_or_else(|| guess_category(&map));
    let entry = CatalogEntry {
        name: n.name.clone(),
        split: n.split,
        category,
        bbox: n.bbox,
        description: format!(
            "{} cropped to {}",
            n.source
                .file_name()
                .map_or_else(String::new, |f| f.to_string_lossy().into_owned()),
            n.bbox
        ),
    };
    let mut scenario = from_map(&entry, &map).map_err(map_err)?;
    scenario.osm = Some(osm_rel);
    scenario.netconvert = options;
    let mut warnings = crop.warnings.clone();
    warnings.extend(built.warnings);
    warnings.extend(map.warnings().iter().map(ToString::to_string));
    // All built: move the three files in, the scenario last, so that it never names a net that
    // is not there.
    let read = |p: &Path| {
        std::fs::read(p).map_err(|source| ScenarioError::Io {
            path: p.to_owned(),
            source,
        })
    };
    write(&osm_path, &read(&osm_tmp)?)?;
    write(&net_path, &read(&net_tmp)?)?;
    write(&toml_path, scenario.to_toml().as_bytes())?;
    Ok(NewScenarioOutcome {
        scenario,
        toml_path,
        osm_path,
        net_path,
        category_guessed,
        warnings,
        driving_side,
        speed_limits,
    })
}
