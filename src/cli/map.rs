use super::*;

#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub struct Which {
    /// One scenario by name, e.g. parma_roundabout_03.
    #[arg(long)]
    pub(super) scenario: Option<String>,
    /// Every scenario under scenarios/.
    #[arg(long)]
    pub(super) all: bool,
}

#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub struct NewSource {
    /// An OSM XML file (or a .pbf) that covers the box.
    #[arg(long)]
    pub(super) osm: Option<PathBuf>,
    /// An OSM PBF file, e.g. a regional extract: only what lies in the box is read.
    #[arg(long)]
    pub(super) pbf: Option<PathBuf>,
}

#[derive(Debug, Subcommand)]
pub enum MapCommand {
    /// Crop the OSM extract to each scenario's bbox and run netconvert, writing
    /// sumo_nets/NAME.net.xml (reproducible byte for byte).
    Build {
        #[command(flatten)]
        which: Which,
        /// The OSM extract to crop [default: osm/parma.osm in the project root].
        #[arg(long)]
        osm: Option<PathBuf>,
    },
    /// A scenario's entries, exits and routes on its net: each with its edges and lanes, each
    /// route with its length and its tightest curvature against the car's limit (or why it
    /// cannot be driven); then the net's entry-to-exit routes that the scenario leaves out.
    Routes {
        /// The scenario, e.g. parma_roundabout_03, or a path to its .toml.
        #[arg(long)]
        scenario: String,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Lane, junction, traffic-light and route counts, the area and the total lane length of a
    /// scenario's net.
    Info {
        /// The scenario, e.g. parma_roundabout_03.
        #[arg(long)]
        scenario: String,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
}

pub(super) fn selected(which: &Which) -> Result<Vec<Scenario>> {
    Ok(match (&which.scenario, which.all) {
        (Some(name), _) => vec![Scenario::resolve(name)?.0],
        (None, _) => scenario::list(&scenario::project_root())?,
    })
}

pub(super) fn map(cmd: MapCommand) -> Result<()> {
    match cmd {
        MapCommand::Build { which, osm } => {
            let rt = Runtime::discover()?;
            let root = scenario::project_root();
            let default_osm = in_project(osm.as_deref(), "osm/parma.osm");
            let mut extracts = scenario::Extracts::default();
            let list = selected(&which)?;
            let started = std::time::Instant::now();
            let bar = progress(list.len(), "netconvert");
            let mut bytes = 0;
            for s in &list {
                bar.set_message(s.name.clone());
                let built = s.build_net(&rt, &root, &default_osm, &mut extracts)?;
                for w in &built.outcome.warnings {
                    bar.suspend(|| eprintln!("{}: warning: {w}", s.name));
                }
                if let Some(first) = built.map_warnings.first() {
                    bar.suspend(|| {
                        eprintln!(
                            "{}: {} warning(s), first: {first}",
                            s.name,
                            built.map_warnings.len()
                        )
                    });
                }
                bytes += built.outcome.bytes;
                bar.inc(1);
            }
            bar.finish_and_clear();
            eprintln!(
                "built {} net(s), {bytes} bytes, in {:.1} s",
                list.len(),
                started.elapsed().as_secs_f64()
            );
        }
        MapCommand::Routes { scenario, json } => {
            let (s, _) = Scenario::resolve(&scenario)?;
            let map = Map::load(&s.net_path(&scenario::project_root()))?;
            let l = crate::sim::route::RoutesListing::of(&s, &map);
            if json {
                println!("{}", serde_json::to_string_pretty(&l)?);
            } else {
                let ends = |title: &str, list: &[crate::sim::route::EndpointListing]| {
                    println!("{title}:");
                    for p in list {
                        match &p.error {
                            None => {
                                println!("  {:<4} {}  lanes {}", p.id, p.edge, p.lanes.join(" "))
                            }
                            Some(e) => println!("  {:<4} {}  ERROR {e}", p.id, p.edge),
                        }
                    }
                };
                let routes = |title: &str, list: &[crate::sim::route::RouteListing]| {
                    println!("{title}:");
                    for r in list {
                        let name = if r.id.is_empty() { "-" } else { r.id.as_str() };
                        match &r.error {
                            None => println!(
                                "  {name:<4} {} -> {}  {:.1} m, tightest {:.3} 1/m at {:.0} m{}\n       edges {}\n       lanes {}",
                                r.entry,
                                r.exit,
                                r.length_m,
                                r.tightest_kappa_per_m,
                                r.tightest_at_m,
                                if r.tightest_kappa_per_m > l.kappa_max_per_m {
                                    format!("  (beyond the car's {} 1/m)", l.kappa_max_per_m)
                                } else {
                                    String::new()
                                },
                                r.edges.join(" "),
                                r.lanes.join(" ")
                            ),
                            Some(e) => println!("  {name:<4} {} -> {}  ERROR {e}", r.entry, r.exit),
                        }
                    }
                };
                println!("{} ({})", l.scenario, map.path.display());
                ends("entries", &l.entries);
                ends("exits", &l.exits);
                routes("routes", &l.routes);
                routes("the net's other entry-to-exit routes", &l.unlisted);
            }
        }
        MapCommand::Info { scenario, json } => {
            let (s, _) = Scenario::resolve(&scenario)?;
            let root = scenario::project_root();
            let map = Map::load(&s.net_path(&root))?;
            let info = MapInfo::of(&s, &map);
            if json {
                println!("{}", serde_json::to_string_pretty(&info)?);
            } else {
                eprintln!(
                    "{}: {} vehicle lanes ({} internal), {} junctions, {} traffic lights, {} roundabouts, {} routes\narea: {:.0} m x {:.0} m net bounds, {:.0} m2 drivable; lane length {:.0} m",
                    info.scenario,
                    info.vehicle_lanes,
                    info.internal_lanes,
                    info.junctions,
                    info.traffic_lights,
                    info.roundabouts,
                    info.routes,
                    info.width_m,
                    info.height_m,
                    info.drivable_area_m2,
                    info.total_lane_length_m
                );
            }
        }
    }
    Ok(())
}

#[derive(Debug, serde::Serialize)]
pub(super) struct MapInfo {
    pub(super) scenario: String,
    pub(super) net: PathBuf,
    pub(super) vehicle_lanes: usize,
    pub(super) internal_lanes: usize,
    pub(super) junctions: usize,
    pub(super) traffic_lights: usize,
    pub(super) roundabouts: usize,
    pub(super) routes: usize,
    pub(super) width_m: f64,
    pub(super) height_m: f64,
    pub(super) drivable_area_m2: f64,
    pub(super) total_lane_length_m: f64,
}

impl MapInfo {
    pub(super) fn of(s: &Scenario, map: &Map) -> MapInfo {
        let c = map.counts();
        MapInfo {
            scenario: s.name.clone(),
            net: map.path.clone(),
            vehicle_lanes: c.vehicle_lanes,
            internal_lanes: c.internal_lanes,
            junctions: c.junctions,
            traffic_lights: c.traffic_lights,
            roundabouts: c.roundabouts,
            routes: s.routes.len(),
            width_m: c.width_m,
            height_m: c.height_m,
            drivable_area_m2: (map.drivable_area_m2() * 10.0).round() / 10.0,
            total_lane_length_m: (c.vehicle_lane_length_m * 10.0).round() / 10.0,
        }
    }
}
