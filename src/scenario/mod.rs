//! Scenarios: `scenarios/NAME.toml` -> [`Scenario`] (bbox, category, entries and exits with all
//! feasible routes, traffic spec, and exactly 10 fixed initial conditions), and the catalog: the
//! fixed 50 of the paper's protocol and the 4 of the extra split.
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::fsutil::one_line;
use crate::map::Map;
use crate::osm::BBox;
use crate::rng::SplitMix64;

/// The extracts a catalog's nets are built from, each read once.
#[derive(Debug, Default)]
pub struct Extracts(std::collections::BTreeMap<PathBuf, crate::osm::OsmData>);

/// A built net: what the build did differently from what was asked, and the net's defects.
#[derive(Debug)]
pub struct BuiltNet {
    pub outcome: crate::map::build::BuildOutcome,
    pub map_warnings: Vec<crate::map::MapWarning>,
}
pub mod generate;
pub mod synth;

/// Every scenario has this many fixed initial conditions (the paper's protocol).
pub const INITIAL_CONDITIONS: usize = 10;

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Split {
    Id,
    Ood,
    /// Outside the paper's protocol and the fixed 500 (`--split all`): scenarios that stress the
    /// planner beyond it, each category with its own row (the highways above 90 km/h).
    Extra,
}

#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum Category {
    Street,
    Tjunction,
    Crossroad,
    Roundabout,
    Highway,
    Heldout,
    /// Highways above the paper's 90 km/h, in the extra split.
    #[serde(rename = "highway_fast")]
    HighwayFast,
}

names!(Category {
    Street => "street",
    Tjunction => "tjunction",
    Crossroad => "crossroad",
    Roundabout => "roundabout",
    Highway => "highway",
    Heldout => "heldout",
    HighwayFast => "highway_fast",
});

names!(Split { Id => "id", Ood => "ood", Extra => "extra" });

impl Category {
    /// A highway of either speed range: highway traffic (rate and mix), no queues and no lane
    /// obstacles.
    pub fn is_highway(self) -> bool {
        matches!(self, Category::Highway | Category::HighwayFast)
    }
}

impl Split {
    /// Whether the split is part of the paper's protocol: the fixed 500 initial conditions
    /// (`--split all`) are those of the ID and OOD splits.
    pub fn is_fixed(self) -> bool {
        self != Split::Extra
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error("scenario name {0:?} is not an identifier ([a-z0-9_]+)")]
    BadName(String),
    #[error(
        "no scenario {name}: {path} does not exist; the closest names: {closest} (see `flowsim scenarios list`)"
    )]
    Unknown {
        name: String,
        path: PathBuf,
        closest: String,
    },
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: {cause}")]
    Parse { path: PathBuf, cause: String },
    #[error("{path}: field {field}: {cause}")]
    Invalid {
        path: PathBuf,
        field: String,
        cause: String,
    },
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    pub split: Split,
    pub category: Category,
    pub description: String,
    /// The crop of the OSM extract; in the file, `[W, S, E, N]` in degrees.
    #[serde(with = "bbox_array")]
    pub bbox: BBox,
    /// The OSM extract that `map build` crops, relative to the project root; absent: the
    /// shipped `osm/parma.osm`. `scenarios new` keeps a scenario's own extract there.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub osm: Option<String>,
    /// How `map build` runs netconvert for it: the driving side, options added or removed.
    #[serde(
        default,
        skip_serializing_if = "crate::map::build::NetOptions::is_default"
    )]
    pub netconvert: crate::map::build::NetOptions,
    /// Beyond this the episode ends as a timeout.
    pub max_duration_secs: f64,
    pub entries: Vec<Endpoint>,
    pub exits: Vec<Endpoint>,
    pub routes: Vec<RouteSpec>,
    pub traffic: TrafficSpec,
    pub initial_conditions: Vec<InitialCondition>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Endpoint {
    pub id: String,
    /// The SUMO edge where traffic enters or leaves.
    pub edge: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RouteSpec {
    pub id: String,
    pub entry: String,
    pub exit: String,
    pub length_m: f64,
    /// Normal SUMO edges in driving order.
    pub edges: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrafficSpec {
    /// Shares of vehicle classes; they sum to 1.
    pub vehicle_mix: VehicleMix,
    pub density: Vec<EntryDensity>,
    pub pedestrians_per_hour: f64,
    pub cyclists_per_hour: f64,
    /// Per-agent parameter spread: 0 gives identical drivers, 1 the full range.
    pub driver_spread: f64,
    pub queues: Vec<QueueSpec>,
    pub static_obstacles: Vec<StaticObstacleSpec>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleMix {
    pub car: f64,
    pub truck: f64,
    pub bus: f64,
    pub motorcycle: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EntryDensity {
    pub entry: String,
    pub vehicles_per_hour: f64,
    /// (time_secs, factor) pairs; the rate is `vehicles_per_hour * factor`, linear in between.
    pub profile: Vec<[f64; 2]>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QueueSpec {
    pub route: String,
    pub vehicles: u32,
    pub speed_mps: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StaticObstacleSpec {
    pub lane: String,
    pub pos_m: f64,
    pub placement: ObstaclePlacement,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialCondition {
    pub index: u32,
    pub seed: u64,
    pub route: String,
    pub spawn_time_secs: f64,
    pub initial_speed_mps: f64,
    /// An obstacle of this episode alone, standing in a lane of the route beside the ego's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub obstacle: Option<StaticObstacleSpec>,
}

/// A scenario file's bbox: `[W, S, E, N]`, checked when it is read.
mod bbox_array {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    use crate::osm::BBox;

    pub fn serialize<S: Serializer>(b: &BBox, s: S) -> Result<S::Ok, S::Error> {
        b.to_array().serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<BBox, D::Error> {
        BBox::from_array(<[f64; 4]>::deserialize(d)?).map_err(serde::de::Error::custom)
    }
}

/// Where a static obstacle stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ObstaclePlacement {
    /// Half on the kerb beside the edge's rightmost lane.
    Roadside,
    /// Blocking the lane.
    Lane,
}

/// The random part of an initial condition, drawn alike for the fixed ones (`generate`) and for
/// data collection: when the ego spawns, and how fast, as a share of the speed limit where its
/// route starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartDraw {
    pub spawn_time_secs: f64,
    pub speed_share: f64,
}

impl StartDraw {
    pub fn draw(rng: &mut SplitMix64) -> Self {
        let spawn_time_secs = round(rng.range(5.0, 40.0), 1);
        let speed_share = rng.range(0.0, 0.6);
        Self {
            spawn_time_secs,
            speed_share,
        }
    }

    pub fn initial_speed_mps(&self, speed_limit_mps: f64) -> f64 {
        round(speed_limit_mps * self.speed_share, 2)
    }
}

/// The share of initial conditions (fixed ones and collection draws) given an obstacle in a lane
/// of their route.
pub const LANE_OBSTACLE_SHARE: f64 = 0.35;

/// An obstacle standing in a lane of `edges` (a route), for one episode: a broken-down car that
/// the ego must pass, in a lane beside its own, on a normal edge of at least two vehicle lanes.
/// Highways get none (a stopped car in a 130 km/h lane is a scenario of its own). Drawn from its
/// own generator, so the rest of an initial condition does not depend on it. `None` for most
/// draws, and where the route has no such lane.
pub fn draw_lane_obstacle(
    rng: &mut SplitMix64,
    map: &Map,
    category: Category,
    edges: &[String],
) -> Option<StaticObstacleSpec> {
    if category.is_highway() || rng.unit() >= LANE_OBSTACLE_SHARE {
        return None;
    }
    let first = map.edge_by_name(edges.first()?)?;
    let last = map.edge_by_name(edges.last()?)?;
    let ego_lanes = map.route(first, last)?.lanes;
    let mut candidates: Vec<&crate::map::Lane> = edges
        .iter()
        .filter_map(|e| map.edge_by_name(e))
        .flat_map(|e| {
            let edge = map.edge(e);
            let vehicle_lanes = edge.lanes.iter().filter(|l| map.lane(**l).for_vehicles);
            let multi = vehicle_lanes.clone().count() >= 2;
            vehicle_lanes
                .filter(move |_| multi && edge.function == crate::map::EdgeFunction::Normal)
                .copied()
                .collect::<Vec<_>>()
        })
        .filter(|l| !ego_lanes.contains(l))
        .map(|l| map.lane(l))
        .filter(|l| l.length_m > 60.0)
        .collect();
    candidates.sort_by(|a, b| a.sumo_id.cmp(&b.sumo_id));
    if candidates.is_empty() {
        return None;
    }
    let lane = candidates[rng.below(candidates.len())];
    // Clear of the ego's spawn point and of the junctions at both ends.
    Some(StaticObstacleSpec {
        lane: lane.sumo_id.clone(),
        pos_m: round(rng.range(30.0, lane.length_m - 25.0), 1),
        placement: ObstaclePlacement::Lane,
    })
}

/// `v` rounded to `digits` decimals: what the scenario files store.
pub(crate) fn round(v: f64, digits: i32) -> f64 {
    let k = 10f64.powi(digits);
    (v * k).round() / k
}

/// Scenario names are identifiers, so a name can never escape the scenarios folder.
pub fn check_name(name: &str) -> Result<(), ScenarioError> {
    if name.is_empty()
        || !name
            .bytes()
            .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'_')
    {
        return Err(ScenarioError::BadName(name.to_owned()));
    }
    Ok(())
}

/// The folder that holds `scenarios/`, `sumo_nets/` and `osm/`: the current directory when it is
/// a flowsim checkout, else the checkout this binary was built from.
pub fn project_root() -> PathBuf {
    if let Ok(cwd) = std::env::current_dir()
        && cwd.join("scenarios").is_dir()
        && cwd.join("Cargo.toml").is_file()
    {
        return cwd;
    }
    crate::runtime::repo_root()
}

impl Scenario {
    /// A catalog name (`parma_roundabout_03`) or a path to a `.toml`.
    pub fn resolve(name_or_path: &str) -> Result<(Scenario, PathBuf), ScenarioError> {
        Self::resolve_in(&project_root(), name_or_path)
    }

    /// [`Scenario::resolve`] in the project at `root`: a name reads `scenarios/NAME.toml` alone,
    /// so a broken file of another scenario is no obstacle.
    pub fn resolve_in(
        root: &Path,
        name_or_path: &str,
    ) -> Result<(Scenario, PathBuf), ScenarioError> {
        let path = if name_or_path.ends_with(".toml") {
            PathBuf::from(name_or_path)
        } else {
            check_name(name_or_path)?;
            let path = root.join("scenarios").join(format!("{name_or_path}.toml"));
            if !path.is_file() {
                let closest = closest_names(root, name_or_path, 3);
                return Err(ScenarioError::Unknown {
                    name: name_or_path.to_owned(),
                    path,
                    closest: if closest.is_empty() {
                        "none, the folder holds no scenarios".to_owned()
                    } else {
                        closest.join(", ")
                    },
                });
            }
            path
        };
        Ok((Scenario::load(&path)?, path))
    }

    pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Io {
            path: path.to_owned(),
            source,
        })?;
        let s: Scenario = toml::from_str(&text).map_err(|e| ScenarioError::Parse {
            path: path.to_owned(),
            cause: one_line(&e.to_string()),
        })?;
        s.validate(path)?;
        Ok(s)
    }

    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Where the scenario's net lives under the project root.
    /// The OSM extract that `map build` crops for this scenario, or `default` (the shipped
    /// extract, or `--osm`) when the scenario names none.
    pub fn osm_path(&self, root: &Path, default: &Path) -> PathBuf {
        self.osm
            .as_ref()
            .map_or_else(|| default.to_owned(), |p| root.join(p))
    }

    pub fn net_path(&self, root: &Path) -> PathBuf {
        root.join("sumo_nets")
            .join(format!("{}.net.xml", self.name))
    }

    /// Builds this scenario's net (`map build`) from its extract, its own (`scenarios new`) or
    /// `default_osm`, read once into `extracts`, and loads it back for its warnings.
    pub fn build_net(
        &self,
        rt: &crate::runtime::Runtime,
        root: &Path,
        default_osm: &Path,
        extracts: &mut Extracts,
    ) -> Result<BuiltNet, crate::map::MapError> {
        let osm_path = self.osm_path(root, default_osm);
        if !extracts.0.contains_key(&osm_path) {
            let data = crate::osm::OsmData::read_roads(&osm_path)?;
            extracts.0.insert(osm_path.clone(), data);
        }
        let outcome = crate::map::build::build_net(
            rt,
            &self.name,
            &extracts.0[&osm_path],
            &osm_path,
            &self.bbox,
            &self.netconvert,
            &self.net_path(root),
        )?;
        let map_warnings = Map::load(&outcome.net_path)?.warnings();
        Ok(BuiltNet {
            outcome,
            map_warnings,
        })
    }

    pub fn route(&self, id: &str) -> Option<&RouteSpec> {
        self.routes.iter().find(|r| r.id == id)
    }

    fn validate(&self, path: &Path) -> Result<(), ScenarioError> {
        let bad = |field: &str, cause: String| ScenarioError::Invalid {
            path: path.to_owned(),
            field: field.to_owned(),
            cause,
        };
        check_name(&self.name).map_err(|e| bad("name", e.to_string()))?;
        if let Some(stem) = path.file_stem().and_then(|s| s.to_str())
            && stem != self.name
        {
            return Err(bad(
                "name",
                format!("{:?} differs from the file name {stem:?}", self.name),
            ));
        }
        if self.max_duration_secs.is_nan() || self.max_duration_secs <= 0.0 {
            return Err(bad(
                "max_duration_secs",
                format!("{} is not positive", self.max_duration_secs),
            ));
        }
        let entries: BTreeSet<&str> = self.entries.iter().map(|e| e.id.as_str()).collect();
        let exits: BTreeSet<&str> = self.exits.iter().map(|e| e.id.as_str()).collect();
        if self.routes.is_empty() {
            return Err(bad("routes", "no routes".to_owned()));
        }
        let mut route_ids = BTreeSet::new();
        for r in &self.routes {
            if !route_ids.insert(r.id.as_str()) {
                return Err(bad("routes", format!("duplicate id {}", r.id)));
            }
            if !entries.contains(r.entry.as_str()) || !exits.contains(r.exit.as_str()) {
                return Err(bad(
                    "routes",
                    format!(
                        "{} names unknown entry {} or exit {}",
                        r.id, r.entry, r.exit
                    ),
                ));
            }
            if r.edges.is_empty() {
                return Err(bad("routes", format!("{} has no edges", r.id)));
            }
        }
        let m = &self.traffic.vehicle_mix;
        let sum = m.car + m.truck + m.bus + m.motorcycle;
        if (sum - 1.0).abs() > 1e-6
            || [m.car, m.truck, m.bus, m.motorcycle]
                .iter()
                .any(|v| *v < 0.0)
        {
            return Err(bad(
                "traffic.vehicle_mix",
                format!("shares sum to {sum}, expected 1"),
            ));
        }
        for d in &self.traffic.density {
            if !entries.contains(d.entry.as_str()) {
                return Err(bad("traffic.density", format!("unknown entry {}", d.entry)));
            }
            if d.profile.is_empty()
                || d.profile.windows(2).any(|w| w[1][0] <= w[0][0])
                || d.profile.iter().any(|p| p[1] < 0.0)
            {
                return Err(bad(
                    "traffic.density",
                    format!(
                        "entry {}: profile times must increase and factors be >= 0",
                        d.entry
                    ),
                ));
            }
        }
        for q in &self.traffic.queues {
            if !route_ids.contains(q.route.as_str()) {
                return Err(bad("traffic.queues", format!("unknown route {}", q.route)));
            }
        }
        if self.initial_conditions.len() != INITIAL_CONDITIONS {
            return Err(bad(
                "initial_conditions",
                format!(
                    "{} given, exactly {INITIAL_CONDITIONS} required",
                    self.initial_conditions.len()
                ),
            ));
        }
        for (k, ic) in self.initial_conditions.iter().enumerate() {
            if ic.index as usize != k {
                return Err(bad(
                    "initial_conditions",
                    format!("entry {k} has index {}", ic.index),
                ));
            }
            if !route_ids.contains(ic.route.as_str()) {
                return Err(bad(
                    "initial_conditions",
                    format!("{k}: unknown route {}", ic.route),
                ));
            }
            if !(ic.initial_speed_mps >= 0.0 && ic.spawn_time_secs >= 0.0) {
                return Err(bad(
                    "initial_conditions",
                    format!("{k}: negative speed or spawn time"),
                ));
            }
        }
        Ok(())
    }

    /// Checks the routes against the map: every edge exists and each leads into the next.
    pub fn check_routes(&self, map: &Map) -> Result<(), String> {
        for r in &self.routes {
            for w in r.edges.windows(2) {
                let (a, b) = (map.edge_by_name(&w[0]), map.edge_by_name(&w[1]));
                let (Some(a), Some(b)) = (a, b) else {
                    return Err(format!("route {}: unknown edge {} or {}", r.id, w[0], w[1]));
                };
                let linked = map
                    .edge(a)
                    .lanes
                    .iter()
                    .any(|l| map.outgoing(*l).any(|c| map.lane(c.to_lane).edge == b));
                if !linked {
                    return Err(format!(
                        "route {}: no connection from {} to {}",
                        r.id, w[0], w[1]
                    ));
                }
            }
            if let Some(e) = r.edges.iter().find(|e| map.edge_by_name(e).is_none()) {
                return Err(format!("route {}: unknown edge {e}", r.id));
            }
        }
        Ok(())
    }
}

/// Every scenario under `root/scenarios`, sorted by name.
pub fn list(root: &Path) -> Result<Vec<Scenario>, ScenarioError> {
    let (scenarios, mut broken) = catalog(root)?;
    match broken.is_empty() {
        true => Ok(scenarios),
        false => Err(broken.remove(0)),
    }
}

/// Every scenario file of the project, sorted by path: those that load, and the errors of those
/// that do not (each names its file), so that one broken file stops only what needs it.
pub fn catalog(root: &Path) -> Result<(Vec<Scenario>, Vec<ScenarioError>), ScenarioError> {
    let (mut scenarios, mut broken) = (Vec::new(), Vec::new());
    for p in scenario_files(root)? {
        match Scenario::load(&p) {
            Ok(s) => scenarios.push(s),
            Err(e) => broken.push(e),
        }
    }
    Ok((scenarios, broken))
}

fn scenario_files(root: &Path) -> Result<Vec<PathBuf>, ScenarioError> {
    let dir = root.join("scenarios");
    let rd = std::fs::read_dir(&dir).map_err(|source| ScenarioError::Io {
        path: dir.clone(),
        source,
    })?;
    let mut paths: Vec<PathBuf> = rd
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    Ok(paths)
}

/// Up to `n` scenario names of the project nearest to `name` (edit distance, then name).
pub fn closest_names(root: &Path, name: &str, n: usize) -> Vec<String> {
    let mut names: Vec<(usize, String)> = scenario_files(root)
        .unwrap_or_default()
        .iter()
        .filter_map(|p| p.file_stem()?.to_str().map(str::to_owned))
        .map(|stem| (edit_distance(name, &stem), stem))
        .collect();
    names.sort();
    names.into_iter().take(n).map(|(_, s)| s).collect()
}

/// Levenshtein's distance between `a` and `b`, by characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diag = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let up = row[j + 1];
            row[j + 1] = (diag + usize::from(ca != *cb)).min(up + 1).min(row[j] + 1);
            diag = up;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_print_their_serde_names() {
        for s in Split::ALL {
            assert_eq!(serde_json::to_string(&s).ok(), Some(format!("\"{s}\"")));
        }
    }
}
