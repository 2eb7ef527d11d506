use super::map::{MapInfo, NewSource};
use super::*;

/// `scenarios new --lefthand`.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum LeftHand {
    Auto,
    Yes,
    No,
}

#[derive(Debug, Subcommand)]
pub enum ScenariosCommand {
    /// List the scenarios with their split, category and counts.
    List {
        /// Only this split: id (in-distribution) or ood (out-of-distribution).
        #[arg(long)]
        split: Option<Split>,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// A new scenario from real OpenStreetMap data: crop the extract to the box, build the net
    /// with netconvert, find the entries, exits and routes, set traffic from the net, draw 10
    /// initial conditions (seeded by the name), and write osm/NAME.osm (the crop, which `map
    /// build` rebuilds from), sumo_nets/NAME.net.xml and scenarios/NAME.toml. Prints the routes
    /// with their lengths and tightest curvature against the car's limit, and every warning.
    /// Nothing is written unless all of it works.
    New {
        #[command(flatten)]
        source: NewSource,
        /// West,South,East,North in degrees.
        #[arg(long, allow_hyphen_values = true)]
        bbox: BBox,
        /// The scenario's name ([a-z0-9_]+), as `run --scenario` will take it.
        #[arg(long)]
        name: String,
        /// The category [default: guessed from the net: a roundabout, else a lane of 90 km/h or
        /// more (highway), else the most arms at a junction (crossroad, tjunction), else street].
        #[arg(long)]
        category: Option<crate::scenario::Category>,
        /// ood (out of the training distribution: the default for a city the planner has not
        /// seen), id, or extra (outside the fixed 500).
        #[arg(long, default_value_t = Split::Ood)]
        split: Split,
        /// Replace a scenario of the same name (its .toml, net and extract).
        #[arg(long)]
        replace: bool,
        /// Which side traffic drives on: auto (the roads' driving_side tags, else where the box
        /// lies: coarse boxes around the countries that drive on the left), yes (left-hand) or
        /// no (right-hand).
        #[arg(long, default_value = "auto")]
        lefthand: LeftHand,
    },
    /// Author the catalog: build every layout's net from the extract, compute all feasible
    /// routes, and (re)write scenarios/NAME.toml with traffic and 10 initial conditions each.
    Generate {
        /// The OSM extract [default: osm/parma.osm in the project root].
        #[arg(long)]
        osm: Option<PathBuf>,
    },
}

#[derive(Debug, serde::Serialize)]
pub(super) struct ListedScenario<'a> {
    pub(super) name: &'a str,
    pub(super) split: Split,
    pub(super) category: crate::scenario::Category,
    pub(super) description: &'a str,
    pub(super) routes: usize,
    pub(super) initial_conditions: usize,
}

pub(super) fn scenarios(cmd: ScenariosCommand) -> Result<()> {
    match cmd {
        ScenariosCommand::List { split, json } => {
            let (all, broken) = scenario::catalog(&scenario::project_root())?;
            let rows: Vec<ListedScenario<'_>> = all
                .iter()
                .filter(|s| split.is_none_or(|sp| s.split == sp))
                .map(|s| ListedScenario {
                    name: &s.name,
                    split: s.split,
                    category: s.category,
                    description: &s.description,
                    routes: s.routes.len(),
                    initial_conditions: s.initial_conditions.len(),
                })
                .collect();
            if json {
                println!("{}", serde_json::to_string_pretty(&rows)?);
            } else {
                for r in &rows {
                    eprintln!(
                        "{:<22} {:<4} {:<11} {:>3} routes  {}",
                        r.name,
                        r.split.as_str(),
                        r.category.as_str(),
                        r.routes,
                        r.description
                    );
                }
                eprintln!("{} scenario(s)", rows.len());
            }
            // The others are listed; a broken file is named, and the exit says something is wrong.
            for e in &broken {
                eprintln!("flowsim: {e}");
            }
            if !broken.is_empty() {
                bail!("{} scenario file(s) could not be read", broken.len());
            }
        }
        ScenariosCommand::New {
            source,
            bbox,
            name,
            category,
            split,
            replace,
            lefthand,
        } => {
            let rt = Runtime::discover()?;
            let root = scenario::project_root();
            let file = source.osm.or(source.pbf).context("give --osm or --pbf")?;
            let out = scenario::generate::new_scenario(
                &rt,
                &root,
                &scenario::generate::NewScenario {
                    name,
                    source: file,
                    bbox,
                    category,
                    split,
                    replace,
                    lefthand: match lefthand {
                        LeftHand::Auto => None,
                        LeftHand::Yes => Some(true),
                        LeftHand::No => Some(false),
                    },
                },
            )?;
            print_new(&out)?;
        }
        ScenariosCommand::Generate { osm } => {
            let rt = Runtime::discover()?;
            let root = scenario::project_root();
            let osm_path = in_project(osm.as_deref(), "osm/parma.osm");
            let bar = progress(0, "generate");
            let written = scenario::generate::write_catalog(
                &rt,
                &root,
                &osm_path,
                &mut |done, total, name: &str| {
                    bar.set_length(total as u64);
                    bar.set_position(done as u64);
                    bar.set_message(name.to_owned());
                },
            )?;
            bar.finish_and_clear();
            eprintln!(
                "wrote {written} scenarios under {}",
                root.join("scenarios").display()
            );
        }
    }
    Ok(())
}

/// What `scenarios new` made: the net's counts, its driving side and speed limits, its levels,
/// each route with its tightest curve, and the warnings.
fn print_new(out: &scenario::generate::NewScenarioOutcome) -> Result<()> {
    let s = &out.scenario;
    let map = Map::load(&out.net_path)?;
    let info = MapInfo::of(s, &map);
    println!(
        "{}: {} ({}{}), {} vehicle lanes, {} junctions, {} traffic lights, {} roundabouts, net {:.0} m x {:.0} m",
        s.name,
        s.category.as_str(),
        s.split.as_str(),
        if out.category_guessed {
            ", category guessed"
        } else {
            ""
        },
        info.vehicle_lanes,
        info.junctions,
        info.traffic_lights,
        info.roundabouts,
        info.width_m,
        info.height_m
    );
    println!("  {}", out.driving_side);
    println!("  {}", out.speed_limits);
    let levels = map.levels();
    if levels.len() > 1 {
        let off_ground = map
            .lanes
            .iter()
            .filter(|l| l.for_vehicles && !l.z.on_level(0))
            .count();
        println!(
            "  levels {:?} (bridges and tunnels): {off_ground} vehicle lanes off the ground; traffic on one level never meets the other",
            levels
        );
    }
    let listing = crate::sim::route::RoutesListing::of(s, &map);
    for r in listing.routes.iter().filter(|r| r.error.is_none()) {
        println!(
            "  route {} {} -> {}: {:.0} m, tightest curvature {:.3} 1/m at {:.0} m",
            r.id, r.entry, r.exit, r.length_m, r.tightest_kappa_per_m, r.tightest_at_m
        );
    }
    let mut warnings = out.warnings.clone();
    warnings.extend(listing.warnings());
    for w in &warnings {
        println!("  warning: {w}");
    }
    println!(
        "wrote {}, {} and {} ({} warning(s)); next: flowsim run --scenario {}",
        out.toml_path.display(),
        out.net_path.display(),
        out.osm_path.display(),
        warnings.len(),
        s.name
    );
    Ok(())
}
