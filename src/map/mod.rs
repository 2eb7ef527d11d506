//! The HD map: SUMO's `.net.xml` parsed into typed lanes, edges, junctions, connections, traffic
//! lights and roundabouts, with the queries the rest of flowsim needs: invariant checks,
//! lane-level routing, a spatial index, drivable-area polygons and stop/yield lines.
//!
//! Stages (each saved or checkable on its own): OSM crop -> netconvert (`build`) -> `.net.xml`
//! -> [`net::RawNet`] (a mirror of the XML) -> [`Map`] -> [`Map::check_invariants`].
use std::collections::{BTreeMap, BinaryHeap, HashMap};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::geom::{Band, Frenet, Polygon, Polyline, Vec2, parse_shape, parse_shape_z, v2};

pub mod build;
pub mod net;

use net::RawNet;

#[derive(Debug, thiserror::Error)]
pub enum MapError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: not a SUMO network: {cause}")]
    NotSumoNet { path: PathBuf, cause: String },
    #[error("{path}: {cause}")]
    Invalid { path: PathBuf, cause: String },
    #[error("{path}: {count} invariant violation(s): {}", all.join("; "))]
    Invariants {
        path: PathBuf,
        count: usize,
        all: Vec<String>,
    },
    #[error("{path} does not exist: build it with `flowsim map build --scenario {scenario}`")]
    Missing { path: PathBuf, scenario: String },
    #[error("scenario {scenario}: netconvert failed ({status}):\n{stderr}")]
    Netconvert {
        scenario: String,
        status: String,
        stderr: String,
    },
    /// A crop pass broke its invariant (a bug of flowsim's, not of the extract).
    #[error("scenario {scenario}: the crop pass {pass} {cause}")]
    CropPass {
        scenario: String,
        pass: String,
        cause: String,
    },
    #[error(transparent)]
    Osm(#[from] crate::osm::OsmError),
}

macro_rules! typed_id {
    ($name:ident) => {
        #[derive(
            Debug,
            Clone,
            Copy,
            PartialEq,
            Eq,
            PartialOrd,
            Ord,
            Hash,
            serde::Serialize,
            serde::Deserialize,
        )]
        pub struct $name(pub u32);
        impl $name {
            pub fn idx(self) -> usize {
                self.0 as usize
            }
        }
    };
}
typed_id!(LaneId);
typed_id!(EdgeId);
typed_id!(JunctionId);

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum EdgeFunction {
    Normal,
    Internal,
    Crossing,
    WalkingArea,
    Other,
}

#[derive(Debug, Clone)]
pub struct Edge {
    pub sumo_id: String,
    pub function: EdgeFunction,
    pub from: Option<JunctionId>,
    pub to: Option<JunctionId>,
    pub priority: i32,
    pub name: String,
    pub lanes: Vec<LaneId>,
}

#[derive(Debug, Clone)]
pub struct Lane {
    pub sumo_id: String,
    pub edge: EdgeId,
    pub index: u32,
    pub speed_mps: f64,
    pub length_m: f64,
    pub width_m: f64,
    pub allow: Vec<String>,
    pub disallow: Vec<String>,
    pub shape: Polyline,
    /// The elevation of each shape point, m; empty on a flat net.
    pub elevation_m: Vec<f64>,
    pub z: ZRange,
    /// Passenger cars may use it (SUMO's allow/disallow lists).
    pub for_vehicles: bool,
}

/// How far netconvert raises each OSM `layer` (`--osm.layer-elevation`), m: the height of one
/// level of a grade-separated net.
pub const LEVEL_HEIGHT_M: f64 = 6.0;

/// The level an elevation belongs to: level k holds z within half a level of k levels up.
pub fn level_at(z_m: f64) -> i32 {
    (z_m / LEVEL_HEIGHT_M).round() as i32
}

/// Whether two things at these elevations can meet: a car on a bridge and a car below it
/// cannot, two cars on the same ramp can.
pub fn same_level(a_z_m: f64, b_z_m: f64) -> bool {
    (a_z_m - b_z_m).abs() < LEVEL_HEIGHT_M / 2.0
}

/// The vertical extent of a lane or junction, m (0 to 0 on a flat net).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ZRange {
    pub min_m: f64,
    pub max_m: f64,
}

impl ZRange {
    pub fn of(z_m: &[f64]) -> ZRange {
        if z_m.is_empty() {
            return ZRange::default();
        }
        ZRange {
            min_m: z_m.iter().copied().fold(f64::INFINITY, f64::min),
            max_m: z_m.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// Whether it reaches into level `level`'s band: a ramp is on both levels it joins, a flat
    /// road on one.
    pub fn on_level(&self, level: i32) -> bool {
        let z0 = level as f64 * LEVEL_HEIGHT_M;
        self.min_m < z0 + LEVEL_HEIGHT_M / 2.0 && self.max_m >= z0 - LEVEL_HEIGHT_M / 2.0
    }

    pub fn levels(&self) -> std::ops::RangeInclusive<i32> {
        level_at(self.min_m)..=level_at(self.max_m)
    }
}

/// SUMO's junction types (`type` of `<junction>`); the rest keep their name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum JunctionKind {
    Priority,
    PriorityStop,
    TrafficLight,
    TrafficLightRightOnRed,
    RightBeforeLeft,
    LeftBeforeRight,
    AllwayStop,
    Unregulated,
    Zipper,
    DeadEnd,
    Internal,
    Other(String),
}

impl JunctionKind {
    pub fn parse(s: &str) -> Self {
        match s {
            "priority" => JunctionKind::Priority,
            "priority_stop" => JunctionKind::PriorityStop,
            "traffic_light" => JunctionKind::TrafficLight,
            "traffic_light_right_on_red" => JunctionKind::TrafficLightRightOnRed,
            "right_before_left" => JunctionKind::RightBeforeLeft,
            "left_before_right" => JunctionKind::LeftBeforeRight,
            "allway_stop" => JunctionKind::AllwayStop,
            "unregulated" => JunctionKind::Unregulated,
            "zipper" => JunctionKind::Zipper,
            "dead_end" => JunctionKind::DeadEnd,
            "internal" => JunctionKind::Internal,
            other => JunctionKind::Other(other.to_owned()),
        }
    }

    /// SUMO's name for it.
    pub fn as_str(&self) -> &str {
        match self {
            JunctionKind::Priority => "priority",
            JunctionKind::PriorityStop => "priority_stop",
            JunctionKind::TrafficLight => "traffic_light",
            JunctionKind::TrafficLightRightOnRed => "traffic_light_right_on_red",
            JunctionKind::RightBeforeLeft => "right_before_left",
            JunctionKind::LeftBeforeRight => "left_before_right",
            JunctionKind::AllwayStop => "allway_stop",
            JunctionKind::Unregulated => "unregulated",
            JunctionKind::Zipper => "zipper",
            JunctionKind::DeadEnd => "dead_end",
            JunctionKind::Internal => "internal",
            JunctionKind::Other(s) => s,
        }
    }
}

impl std::fmt::Display for JunctionKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

#[derive(Debug, Clone)]
pub struct Junction {
    pub sumo_id: String,
    pub kind: JunctionKind,
    pub center: Vec2,
    pub shape: Option<Polygon>,
    pub z: ZRange,
    pub inc_lanes: Vec<LaneId>,
    pub int_lanes: Vec<LaneId>,
}

/// SUMO's link state: who goes first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub enum LinkState {
    /// 'M': priority.
    Major,
    /// 'm': yield.
    Minor,
    /// '=': equal (right before left).
    Equal,
    /// 's': stop, then go.
    Stop,
    /// 'w': all-way stop.
    AllWayStop,
    /// 'o'/'O' and the traffic-light letters r y g G u.
    Signal(char),
    /// 'Z', '^', 'v', '<', '>' and others.
    Other(char),
}

impl LinkState {
    fn parse(s: &str) -> LinkState {
        match s.chars().next().unwrap_or('?') {
            'M' => LinkState::Major,
            'm' => LinkState::Minor,
            '=' => LinkState::Equal,
            's' => LinkState::Stop,
            'w' => LinkState::AllWayStop,
            c @ ('r' | 'y' | 'g' | 'G' | 'u' | 'o' | 'O') => LinkState::Signal(c),
            c => LinkState::Other(c),
        }
    }
    /// The ego must give way here: a yield, stop or all-way-stop link, or one of equal rank.
    pub fn is_minor(self) -> bool {
        matches!(
            self,
            LinkState::Minor | LinkState::Stop | LinkState::AllWayStop | LinkState::Equal
        )
    }

    pub fn letter(self) -> char {
        match self {
            LinkState::Major => 'M',
            LinkState::Minor => 'm',
            LinkState::Equal => '=',
            LinkState::Stop => 's',
            LinkState::AllWayStop => 'w',
            LinkState::Signal(c) | LinkState::Other(c) => c,
        }
    }
}

#[derive(Debug, Clone)]
pub struct Connection {
    pub from_lane: LaneId,
    pub to_lane: LaneId,
    pub via: Option<LaneId>,
    pub dir: String,
    pub state: LinkState,
    pub tl: Option<String>,
    pub link_index: Option<u32>,
}

#[derive(Debug, Clone)]
pub struct TlPhase {
    pub duration_secs: f64,
    pub state: String,
}

#[derive(Debug, Clone)]
pub struct TlLogic {
    pub sumo_id: String,
    pub program_id: String,
    pub kind: String,
    pub offset_secs: f64,
    pub phases: Vec<TlPhase>,
}

#[derive(Debug, Clone)]
pub struct Roundabout {
    pub edges: Vec<EdgeId>,
    pub junctions: Vec<JunctionId>,
}

#[derive(Debug, Clone, Default)]
pub struct Location {
    /// Added to projected coordinates to get network coordinates.
    pub net_offset: Vec2,
    /// Network-frame bounds: xmin, ymin, xmax, ymax.
    pub conv_boundary: [f64; 4],
    /// Source bounds (lon/lat degrees): W, S, E, N.
    pub orig_boundary: [f64; 4],
    pub proj_parameter: String,
}

/// What a vehicle must do at the end of a lane that enters a junction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub enum LineKind {
    Yield,
    Stop,
    AllWayStop,
    TrafficLight,
}

/// The shapes of one level that a raster draws, from [`Map::road_shapes`].
#[derive(Debug, Clone)]
pub struct RoadShapes {
    /// Every vehicle lane's drivable polygon with its speed limit, m/s.
    pub lanes: Vec<(Polygon, f64)>,
    pub junctions: Vec<Polygon>,
    pub walking: Vec<Polygon>,
    /// The route's lanes, each buffered to its width.
    pub route: Vec<Polygon>,
    /// The stop lines, each traffic light line with the link index whose signal it shows.
    pub lines: Vec<(StopLine, Option<u32>)>,
}

#[derive(Debug, Clone)]
pub struct StopLine {
    pub lane: LaneId,
    pub kind: LineKind,
    pub center: Vec2,
    /// Heading of travel on the lane at the line.
    pub heading_rad: f64,
    pub width_m: f64,
    /// For traffic lights: the tlLogic and the controlled link indices.
    pub tl: Option<String>,
    pub link_indices: Vec<u32>,
}

/// How far past a lane's edge a point still counts as on the lane. SUMO's junction outlines and
/// internal lane edges disagree by centimetres; this keeps that from reading as leaving the road.
pub const LANE_EDGE_TOLERANCE_M: f64 = 0.15;

/// Where vehicles may be: within half its width (plus [`LANE_EDGE_TOLERANCE_M`]) of a vehicle
/// lane's centreline (round caps, so consecutive lanes leave no gap at a bend), or in a
/// junction's area outside its walking areas.
#[derive(Debug, Clone)]
pub struct DrivableArea {
    /// Each vehicle lane's centreline and half width (tolerance included).
    pub lanes: Vec<Band>,
    pub junctions: Vec<Polygon>,
    pub walking: Vec<Polygon>,
}

/// The drivable area level by level (one level on a flat net).
#[derive(Debug, Clone)]
pub struct DrivableLevels {
    by_level: Vec<(i32, DrivableArea)>,
}

impl DrivableLevels {
    /// The area of the level that holds elevation `z_m` (the nearest level the net has).
    pub fn at(&self, z_m: f64) -> &DrivableArea {
        let k = level_at(z_m);
        &self
            .by_level
            .iter()
            .min_by_key(|(level, _)| (level - k).abs())
            .expect("a net has at least one level")
            .1
    }
}

impl DrivableArea {
    pub fn contains(&self, p: Vec2) -> bool {
        self.lanes.iter().any(|b| b.contains(p))
            || in_open_junction(&self.junctions, &self.walking, p)
    }

    /// Distance from `p` to the nearest vehicle lane's tolerated edge (negative inside a lane).
    pub fn beyond_lane_m(&self, p: Vec2) -> f64 {
        self.lanes
            .iter()
            .map(|b| b.beyond_m(p))
            .fold(f64::INFINITY, f64::min)
    }

    /// The parts within `radius_m` of `center`: for many queries in one neighbourhood (a
    /// driver checking predicted footprints).
    pub fn near(&self, center: Vec2, radius_m: f64) -> NearDrivable<'_> {
        let (lo, hi) = (
            center - Vec2::new(radius_m, radius_m),
            center + Vec2::new(radius_m, radius_m),
        );
        let meets =
            |p: &&Polygon| p.min.x <= hi.x && p.min.y <= hi.y && p.max.x >= lo.x && p.max.y >= lo.y;
        NearDrivable {
            lanes: self.lanes.iter().filter(|b| b.meets(lo, hi)).collect(),
            junctions: self.junctions.iter().filter(meets).collect(),
            walking: self.walking.iter().filter(meets).collect(),
        }
    }
}

/// In some junction's area and outside its walking areas.
fn in_open_junction<'a>(
    junctions: impl IntoIterator<Item = &'a Polygon>,
    walking: impl IntoIterator<Item = &'a Polygon>,
    p: Vec2,
) -> bool {
    junctions.into_iter().any(|j| j.contains(p)) && !walking.into_iter().any(|w| w.contains(p))
}

/// A neighbourhood of a [`DrivableArea`] (see [`DrivableArea::near`]).
#[derive(Debug)]
pub struct NearDrivable<'a> {
    lanes: Vec<&'a Band>,
    junctions: Vec<&'a Polygon>,
    walking: Vec<&'a Polygon>,
}

impl NearDrivable<'_> {
    /// How far `p` lies outside the drivable area, m, with lanes narrowed by `margin_m` on each
    /// side: 0 inside, else the distance beyond the nearest lane's narrowed edge.
    pub fn excess_m(&self, p: Vec2, margin_m: f64) -> f64 {
        // Most points lie well inside some lane: find one through the bounding boxes first.
        let pad = Vec2::new(margin_m.min(0.0), margin_m.min(0.0));
        if self
            .lanes
            .iter()
            .any(|b| b.meets(p + pad, p - pad) && b.beyond_m(p) + margin_m <= 0.0)
        {
            return 0.0;
        }
        if in_open_junction(
            self.junctions.iter().copied(),
            self.walking.iter().copied(),
            p,
        ) {
            return 0.0;
        }
        (self
            .lanes
            .iter()
            .map(|b| b.beyond_m(p))
            .fold(f64::INFINITY, f64::min)
            + margin_m)
            .max(0.0)
    }
}

/// A lane-level route: the lanes in driving order, internal lanes included.
#[derive(Debug, Clone, PartialEq)]
pub struct LaneRoute {
    pub lanes: Vec<LaneId>,
    pub length_m: f64,
}

/// A Dijkstra queue entry: the nearest first, ties broken by the smaller key, so that routes
/// are deterministic.
#[derive(PartialEq)]
struct Queued<K>(f64, K);
impl<K: Ord> Eq for Queued<K> {}
impl<K: Ord> PartialOrd for Queued<K> {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl<K: Ord> Ord for Queued<K> {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        other
            .0
            .total_cmp(&self.0)
            .then_with(|| other.1.cmp(&self.1))
    }
}

pub struct Map {
    pub path: PathBuf,
    pub lanes: Vec<Lane>,
    pub edges: Vec<Edge>,
    pub junctions: Vec<Junction>,
    pub connections: Vec<Connection>,
    pub tl_logics: Vec<TlLogic>,
    pub roundabouts: Vec<Roundabout>,
    pub location: Location,
    /// Built for left-hand traffic (netconvert's `--lefthand`): the kerb is on the left.
    pub lefthand: bool,
    lane_by_name: HashMap<String, LaneId>,
    edge_by_name: HashMap<String, EdgeId>,
    /// Connections leaving each lane, by index into `connections`.
    out_connections: Vec<Vec<usize>>,
    index: LaneIndex,
}

impl std::fmt::Debug for Map {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Map({}: {} lanes, {} junctions)",
            self.path.display(),
            self.lanes.len(),
            self.junctions.len()
        )
    }
}

impl Lane {
    /// The lane's drivable polygon: its shape buffered to its width, lengthened by 1 m at both
    /// ends so consecutive lanes leave no wedge-shaped gap at a bend.
    pub fn drivable_polygon(&self) -> Polygon {
        self.shape.extended(1.0).buffer(self.width_m)
    }

    /// The elevation at arc length `s_m`, m (0 on a flat net).
    pub fn elevation_at(&self, s_m: f64) -> f64 {
        let z = &self.elevation_m;
        let (i, t) = self.shape.segment_at(s_m);
        match (z.get(i), z.get(i + 1)) {
            (Some(a), Some(b)) => a + (b - a) * t,
            (Some(a), None) => *a,
            _ => 0.0,
        }
    }
}

/// The widest vehicle type flowsim's traffic draws (a bus or truck), m.
pub const WIDEST_VEHICLE_M: f64 = 2.55;

/// What a map holds, counted: vehicle lanes on normal edges and inside junctions, junctions
/// (without internal ones), signal programs, roundabouts, the net's extent, and the length of
/// its vehicle lanes on normal edges.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapCounts {
    pub vehicle_lanes: usize,
    pub internal_lanes: usize,
    pub junctions: usize,
    pub traffic_lights: usize,
    pub roundabouts: usize,
    pub width_m: f64,
    pub height_m: f64,
    pub vehicle_lane_length_m: f64,
}

/// A defect that real OSM data produces and SUMO tolerates ([`Map::warnings`]): its kind and
/// the object it names.
#[derive(Debug, Clone, PartialEq)]
pub enum MapWarning {
    /// A junction without an area (its area is not drivable).
    ShapelessJunction {
        junction: String,
        kind: JunctionKind,
    },
    /// A roundabout of fewer than two edges.
    TinyRoundabout { edges: Vec<String> },
    /// A vehicle lane narrower than the widest vehicle.
    NarrowLane { lane: String, width_m: f64 },
    /// A vehicle lane with no way out: no connection and no lane change.
    TrapLane { lane: String },
}

impl std::fmt::Display for MapWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MapWarning::ShapelessJunction { junction, kind } => write!(
                f,
                "junction {junction} ({kind}) has no shape: its area is not drivable"
            ),
            MapWarning::TinyRoundabout { edges } => write!(
                f,
                "roundabout of {} edge(s) ({}): too small to be a roundabout",
                edges.len(),
                edges.join(", ")
            ),
            MapWarning::NarrowLane { lane, width_m } => write!(
                f,
                "lane {lane} is {width_m:.2} m wide, narrower than the widest vehicle ({WIDEST_VEHICLE_M} m)"
            ),
            MapWarning::TrapLane { lane } => write!(
                f,
                "vehicle lane {lane} is a trap: no connection and no lane change"
            ),
        }
    }
}

/// Default lane width SUMO uses when a lane has none.
const DEFAULT_LANE_WIDTH_M: f64 = 3.2;

/// Map-building errors name the net's path.
fn invalid(path: &Path) -> impl Fn(String) -> MapError + '_ {
    move |cause| MapError::Invalid {
        path: path.to_owned(),
        cause,
    }
}

fn edge_function(function: &str) -> EdgeFunction {
    match function {
        "" | "normal" => EdgeFunction::Normal,
        "internal" => EdgeFunction::Internal,
        "crossing" => EdgeFunction::Crossing,
        "walkingarea" => EdgeFunction::WalkingArea,
        _ => EdgeFunction::Other,
    }
}

/// One lane of edge `edge_id`, whose function is `function`.
fn lane_from_raw(
    l: &net::RawLane,
    edge_id: EdgeId,
    function: EdgeFunction,
    path: &Path,
) -> Result<Lane, MapError> {
    let invalid = invalid(path);
    let shape = parse_shape(&l.shape).map_err(|c| invalid(format!("lane {}: {c}", l.id)))?;
    let elevation_m = parse_shape_z(&l.shape);
    let allow: Vec<String> = l.allow.split_whitespace().map(str::to_owned).collect();
    let disallow: Vec<String> = l.disallow.split_whitespace().map(str::to_owned).collect();
    let allows = |class: &str| {
        (allow.is_empty() || allow.iter().any(|a| a == class || a == "all"))
            && !disallow.iter().any(|d| d == class || d == "all")
    };
    let for_vehicles =
        matches!(function, EdgeFunction::Normal | EdgeFunction::Internal) && allows("passenger");
    Ok(Lane {
        sumo_id: l.id.clone(),
        edge: edge_id,
        index: l.index,
        speed_mps: l.speed_mps,
        length_m: l.length_m,
        width_m: l.width_m.unwrap_or(DEFAULT_LANE_WIDTH_M),
        allow,
        disallow,
        shape: Polyline::new(shape),
        z: ZRange::of(&elevation_m),
        elevation_m,
        for_vehicles,
    })
}

/// The map's lanes and edges, with their names.
struct LanesAndEdges {
    lanes: Vec<Lane>,
    edges: Vec<Edge>,
    lane_by_name: HashMap<String, LaneId>,
    edge_by_name: HashMap<String, EdgeId>,
}

fn lanes_and_edges(
    raw: &RawNet,
    junction_by_name: &HashMap<String, JunctionId>,
    path: &Path,
) -> Result<LanesAndEdges, MapError> {
    let mut le = LanesAndEdges {
        lanes: Vec::new(),
        edges: Vec::new(),
        lane_by_name: HashMap::new(),
        edge_by_name: HashMap::new(),
    };
    for (ei, e) in raw.edges.iter().enumerate() {
        let edge_id = EdgeId(ei as u32);
        let function = edge_function(&e.function);
        let mut lane_ids = Vec::new();
        for l in &e.lanes {
            let id = LaneId(le.lanes.len() as u32);
            le.lanes.push(lane_from_raw(l, edge_id, function, path)?);
            le.lane_by_name.insert(l.id.clone(), id);
            lane_ids.push(id);
        }
        le.edge_by_name.insert(e.id.clone(), edge_id);
        le.edges.push(Edge {
            sumo_id: e.id.clone(),
            function,
            from: junction_by_name.get(&e.from).copied(),
            to: junction_by_name.get(&e.to).copied(),
            priority: e.priority,
            name: e.name.clone(),
            lanes: lane_ids,
        });
    }
    Ok(le)
}

fn connections_from_raw(
    raw: &RawNet,
    lane_by_name: &HashMap<String, LaneId>,
    path: &Path,
) -> Result<Vec<Connection>, MapError> {
    let invalid = invalid(path);
    let lane_of = |edge: &str, index: u32| -> Result<LaneId, MapError> {
        lane_by_name
            .get(&format!("{edge}_{index}"))
            .copied()
            .ok_or_else(|| invalid(format!("connection names missing lane {edge}_{index}")))
    };
    let mut connections = Vec::with_capacity(raw.connections.len());
    for c in &raw.connections {
        let via = if c.via.is_empty() {
            None
        } else {
            Some(
                lane_by_name
                    .get(&c.via)
                    .copied()
                    .ok_or_else(|| invalid(format!("connection via missing lane {}", c.via)))?,
            )
        };
        connections.push(Connection {
            from_lane: lane_of(&c.from, c.from_lane)?,
            to_lane: lane_of(&c.to, c.to_lane)?,
            via,
            dir: c.dir.clone(),
            state: LinkState::parse(&c.state),
            tl: (!c.tl.is_empty()).then(|| c.tl.clone()),
            link_index: c.link_index,
        });
    }
    Ok(connections)
}

fn tl_logics_from_raw(raw: &RawNet) -> Vec<TlLogic> {
    raw.tl_logics
        .iter()
        .map(|t| TlLogic {
            sumo_id: t.id.clone(),
            program_id: t.program_id.clone(),
            kind: t.logic_type.clone(),
            offset_secs: t.offset_secs,
            phases: t
                .phases
                .iter()
                .map(|p| TlPhase {
                    duration_secs: p.duration_secs,
                    state: p.state.clone(),
                })
                .collect(),
        })
        .collect()
}

fn roundabouts_from_raw(
    raw: &RawNet,
    edge_by_name: &HashMap<String, EdgeId>,
    junction_by_name: &HashMap<String, JunctionId>,
) -> Vec<Roundabout> {
    raw.roundabouts
        .iter()
        .map(|r| Roundabout {
            edges: r
                .edges
                .split_whitespace()
                .filter_map(|e| edge_by_name.get(e).copied())
                .collect(),
            junctions: r
                .nodes
                .split_whitespace()
                .filter_map(|n| junction_by_name.get(n).copied())
                .collect(),
        })
        .collect()
}

fn location_from_raw(loc: &net::RawLocation) -> Location {
    let off: Vec<f64> = loc
        .net_offset
        .split(',')
        .filter_map(|p| p.trim().parse().ok())
        .collect();
    Location {
        net_offset: v2(
            off.first().copied().unwrap_or(0.0),
            off.get(1).copied().unwrap_or(0.0),
        ),
        conv_boundary: bounds4(&loc.conv_boundary),
        orig_boundary: bounds4(&loc.orig_boundary),
        proj_parameter: loc.proj_parameter.clone(),
    }
}

fn bounds4(text: &str) -> [f64; 4] {
    let v: Vec<f64> = text
        .split(',')
        .filter_map(|p| p.trim().parse().ok())
        .collect();
    v.try_into().unwrap_or([0.0; 4])
}

impl Map {
    /// Parses and checks a `.net.xml`.
    pub fn load(path: &Path) -> Result<Map, MapError> {
        if !path.exists() {
            let name = path
                .file_name()
                .map_or_else(String::new, |f| f.to_string_lossy().into_owned());
            return Err(MapError::Missing {
                path: path.to_owned(),
                scenario: name.strip_suffix(".net.xml").unwrap_or(&name).to_owned(),
            });
        }
        let raw = RawNet::read(path)?;
        let map = Map::from_raw(raw, path)?;
        map.check_invariants()?;
        Ok(map)
    }

    /// The typed map of `raw`, read from `path`, in stages: junction names, lanes and edges,
    /// junctions, connections, signals, roundabouts, location, and the lane index.
    pub fn from_raw(raw: RawNet, path: &Path) -> Result<Map, MapError> {
        if raw.edges.is_empty() {
            return Err(invalid(path)("no edges".to_owned()));
        }
        let mut junction_by_name = HashMap::new();
        for (i, j) in raw.junctions.iter().enumerate() {
            junction_by_name.insert(j.id.clone(), JunctionId(i as u32));
        }
        let LanesAndEdges {
            lanes,
            edges,
            lane_by_name,
            edge_by_name,
        } = lanes_and_edges(&raw, &junction_by_name, path)?;
        let lane_list = |text: &str| -> Vec<LaneId> {
            text.split_whitespace()
                .filter_map(|n| lane_by_name.get(n).copied())
                .collect()
        };
        let junctions = raw
            .junctions
            .iter()
            .map(|j| {
                let shape = parse_shape(&j.shape)
                    .ok()
                    .filter(|p| p.len() >= 3)
                    .map(Polygon::new);
                Junction {
                    sumo_id: j.id.clone(),
                    kind: JunctionKind::parse(&j.junction_type),
                    center: v2(j.x, j.y),
                    shape,
                    z: ZRange::of(&parse_shape_z(&j.shape)),
                    inc_lanes: lane_list(&j.inc_lanes),
                    int_lanes: lane_list(&j.int_lanes),
                }
            })
            .collect();
        let connections = connections_from_raw(&raw, &lane_by_name, path)?;
        let mut out_connections = vec![Vec::new(); lanes.len()];
        for (i, c) in connections.iter().enumerate() {
            out_connections[c.from_lane.idx()].push(i);
        }
        let tl_logics = tl_logics_from_raw(&raw);
        let roundabouts = roundabouts_from_raw(&raw, &edge_by_name, &junction_by_name);
        let location = location_from_raw(&raw.location);
        let index = LaneIndex::build(&lanes);
        Ok(Map {
            path: path.to_owned(),
            lanes,
            edges,
            junctions,
            connections,
            tl_logics,
            roundabouts,
            location,
            lefthand: raw.lefthand,
            lane_by_name,
            edge_by_name,
            out_connections,
            index,
        })
    }

    pub fn lane(&self, id: LaneId) -> &Lane {
        &self.lanes[id.idx()]
    }
    pub fn edge(&self, id: EdgeId) -> &Edge {
        &self.edges[id.idx()]
    }
    pub fn lane_by_name(&self, name: &str) -> Option<LaneId> {
        self.lane_by_name.get(name).copied()
    }
    pub fn edge_by_name(&self, name: &str) -> Option<EdgeId> {
        self.edge_by_name.get(name).copied()
    }
    pub fn outgoing(&self, lane: LaneId) -> impl Iterator<Item = &Connection> {
        self.out_connections[lane.idx()]
            .iter()
            .map(|i| &self.connections[*i])
    }

    /// Every structural violation (broken references, shapes, signal indices), in a stable order.
    pub fn violations(&self) -> Vec<String> {
        let mut v = Vec::new();
        for l in &self.lanes {
            let n = l.shape.points.len();
            if n < 2 {
                v.push(format!("lane {} has {n} shape point(s)", l.sumo_id));
            }
            if l.shape
                .points
                .iter()
                .any(|p| !p.x.is_finite() || !p.y.is_finite())
            {
                v.push(format!("lane {} has a non-finite shape point", l.sumo_id));
            }
            if !(l.width_m > 0.0 && l.speed_mps > 0.0 && l.length_m > 0.0) {
                v.push(format!(
                    "lane {} has width {} speed {} length {}",
                    l.sumo_id, l.width_m, l.speed_mps, l.length_m
                ));
            }
            let edge = self.edge(l.edge);
            if edge.function == EdgeFunction::Normal
                && l.for_vehicles
                && (l.shape.length_m() - l.length_m).abs() > 0.5 * l.length_m + 2.0
            {
                // SUMO's lane length is the edge's, so outer lanes of a bend are drawn longer than
                // it; only a gross gap means a broken geometry.
                v.push(format!(
                    "lane {} length {:.1} differs from its shape {:.1}",
                    l.sumo_id,
                    l.length_m,
                    l.shape.length_m()
                ));
            }
        }
        for e in &self.edges {
            if e.function == EdgeFunction::Normal && (e.from.is_none() || e.to.is_none()) {
                v.push(format!("edge {} lacks a from/to junction", e.sumo_id));
            }
            if e.lanes.is_empty() {
                v.push(format!("edge {} has no lanes", e.sumo_id));
            }
        }
        let tl_size: HashMap<&str, usize> = self
            .tl_logics
            .iter()
            .map(|t| {
                (
                    t.sumo_id.as_str(),
                    t.phases.first().map_or(0, |p| p.state.len()),
                )
            })
            .collect();
        for t in &self.tl_logics {
            if t.phases.is_empty()
                || t.phases
                    .iter()
                    .any(|p| p.state.len() != t.phases[0].state.len() || p.duration_secs <= 0.0)
            {
                v.push(format!(
                    "tlLogic {} has empty or inconsistent phases",
                    t.sumo_id
                ));
            }
        }
        for c in &self.connections {
            if let Some(tl) = &c.tl {
                match (tl_size.get(tl.as_str()), c.link_index) {
                    (Some(n), Some(k)) if (k as usize) < *n => {}
                    (None, _) => v.push(format!(
                        "connection {}->{} names unknown tl {tl}",
                        self.lane(c.from_lane).sumo_id,
                        self.lane(c.to_lane).sumo_id
                    )),
                    _ => v.push(format!(
                        "connection {}->{} has linkIndex {:?} outside tl {tl}",
                        self.lane(c.from_lane).sumo_id,
                        self.lane(c.to_lane).sumo_id,
                        c.link_index
                    )),
                }
            }
            if let Some(via) = c.via
                && self.edge(self.lane(via).edge).function != EdgeFunction::Internal
            {
                v.push(format!(
                    "connection via {} is not an internal lane",
                    self.lane(via).sumo_id
                ));
            }
        }
        v
    }

    /// Defects that real OSM data produces and SUMO tolerates (a lane with no way out, where
    /// turn restrictions or a bbox cut leave none). flowsim's own nets have none.
    pub fn warnings(&self) -> Vec<MapWarning> {
        let mut w = Vec::new();
        // Real nets have these, and still drive: netconvert gives some junctions a zero-area
        // shape, and guesses roundabouts of one edge.
        for j in &self.junctions {
            if j.kind != JunctionKind::DeadEnd
                && j.kind != JunctionKind::Internal
                && j.shape.as_ref().is_none_or(|s| s.area_m2() <= 0.0)
            {
                w.push(MapWarning::ShapelessJunction {
                    junction: j.sumo_id.clone(),
                    kind: j.kind.clone(),
                });
            }
        }
        for r in &self.roundabouts {
            if r.edges.len() < 2 {
                w.push(MapWarning::TinyRoundabout {
                    edges: r
                        .edges
                        .iter()
                        .map(|e| self.edge(*e).sumo_id.clone())
                        .collect(),
                });
            }
        }
        // A lane narrower than the widest vehicle cannot carry it: SUMO lets it drive there and
        // it overlaps whatever is beside it.
        for l in self
            .lanes
            .iter()
            .filter(|l| l.for_vehicles && self.edge(l.edge).function == EdgeFunction::Normal)
        {
            if l.width_m < WIDEST_VEHICLE_M {
                w.push(MapWarning::NarrowLane {
                    lane: l.sumo_id.clone(),
                    width_m: l.width_m,
                });
            }
        }
        // Vehicles can leave every vehicle lane unless it ends the network.
        for (i, l) in self.lanes.iter().enumerate() {
            let edge = self.edge(l.edge);
            if !l.for_vehicles || edge.function != EdgeFunction::Normal {
                continue;
            }
            let dead_end = edge
                .to
                .is_some_and(|j| self.junctions[j.idx()].kind == JunctionKind::DeadEnd);
            let leaves = self.out_connections[i]
                .iter()
                .any(|c| self.lane(self.connections[*c].to_lane).for_vehicles);
            let changes = edge
                .lanes
                .iter()
                .any(|o| o.idx() != i && self.lane(*o).for_vehicles);
            if !dead_end && !leaves && !changes {
                w.push(MapWarning::TrapLane {
                    lane: l.sumo_id.clone(),
                });
            }
        }
        w
    }

    /// Fails on structural violations ([`violations`](Self::violations)), naming every one;
    /// warnings do not fail.
    pub fn check_invariants(&self) -> Result<(), MapError> {
        let v = self.violations();
        if v.is_empty() {
            return Ok(());
        }
        Err(MapError::Invariants {
            path: self.path.clone(),
            count: v.len(),
            all: v,
        })
    }

    /// A lane route's length as routes report it: its lanes' lengths, and
    /// [`LANE_CHANGE_COST_M`] for each lane change (not the extra that steers the search off
    /// short edges).
    fn lane_route_length_m(&self, lanes: &[LaneId]) -> f64 {
        let mut length_m = lanes.first().map_or(0.0, |l| self.lane(*l).length_m);
        for w in lanes.windows(2) {
            length_m += if self.lane(w[0]).edge == self.lane(w[1]).edge {
                LANE_CHANGE_COST_M
            } else {
                self.lane(w[1]).length_m
            };
        }
        length_m
    }

    /// Lanes reachable from `lane` in one move: through a connection (into its via lane, or into
    /// its target) or by a lane change to a neighbour on the same normal edge.
    fn successors(&self, lane: LaneId, out: &mut Vec<(LaneId, f64)>) {
        out.clear();
        for c in self.outgoing(lane) {
            let next = c.via.unwrap_or(c.to_lane);
            if self.lane(next).for_vehicles {
                out.push((next, self.lane(next).length_m));
            }
        }
        let l = self.lane(lane);
        if self.edge(l.edge).function == EdgeFunction::Normal {
            for other in &self.edge(l.edge).lanes {
                let o = self.lane(*other);
                if o.for_vehicles && o.index.abs_diff(l.index) == 1 {
                    // A lane change costs more than staying, so routes change lanes only to turn;
                    // and much more on an edge too short to move across on (real junction
                    // clusters leave stubs of 0.2 m between them), so that it happens on a
                    // longer edge before or after wherever one will do.
                    let short = if l.length_m < LANE_CHANGE_MIN_EDGE_M {
                        SHORT_LANE_CHANGE_COST_M
                    } else {
                        0.0
                    };
                    out.push((*other, LANE_CHANGE_COST_M + short));
                }
            }
        }
    }

    /// The shortest lane-level route from any vehicle lane of `from` to any of `to` (Dijkstra on
    /// lane lengths; ties broken by lane id, so the answer is deterministic).
    pub fn route(&self, from: EdgeId, to: EdgeId) -> Option<LaneRoute> {
        let mut dist = vec![f64::INFINITY; self.lanes.len()];
        let mut prev: Vec<Option<LaneId>> = vec![None; self.lanes.len()];
        let mut heap = BinaryHeap::new();
        for l in &self.edge(from).lanes {
            if self.lane(*l).for_vehicles {
                dist[l.idx()] = self.lane(*l).length_m;
                heap.push(Queued(dist[l.idx()], *l));
            }
        }
        let mut succ = Vec::new();
        while let Some(Queued(d, lane)) = heap.pop() {
            if d > dist[lane.idx()] {
                continue;
            }
            if self.lane(lane).edge == to {
                let mut lanes = vec![lane];
                let mut cur = lane;
                while let Some(p) = prev[cur.idx()] {
                    lanes.push(p);
                    cur = p;
                }
                lanes.reverse();
                let length_m = self.lane_route_length_m(&lanes);
                return Some(LaneRoute { lanes, length_m });
            }
            self.successors(lane, &mut succ);
            for (next, cost) in succ.iter().copied() {
                let nd = d + cost;
                if nd < dist[next.idx()] {
                    dist[next.idx()] = nd;
                    prev[next.idx()] = Some(lane);
                    heap.push(Queued(nd, next));
                }
            }
        }
        None
    }

    /// The shortest lane-level route that drives exactly the normal edges `edges`, in order
    /// (internal junction lanes between them, lane changes within an edge), as Dijkstra over
    /// (lane, position in `edges`) with [`Map::route`]'s costs and tie-break. Any connected
    /// path is accepted, not only the shortest one between its ends. The error names the first
    /// edge that is unknown or cannot be reached from the one before it, and where that one's
    /// lanes lead instead.
    pub fn route_via(&self, edges: &[String]) -> Result<LaneRoute, String> {
        if edges.is_empty() {
            return Err("a route needs at least one edge".to_owned());
        }
        let mut ids = Vec::with_capacity(edges.len());
        for (k, name) in edges.iter().enumerate() {
            let Some(e) = self.edge_by_name(name) else {
                return Err(format!(
                    "edge {k} of the route, {name:?}, is not in the net"
                ));
            };
            if self.edge(e).function != EdgeFunction::Normal {
                return Err(format!(
                    "edge {k} of the route, {name:?}, is an internal junction edge: list only normal edges"
                ));
            }
            if !self
                .edge(e)
                .lanes
                .iter()
                .any(|l| self.lane(*l).for_vehicles)
            {
                return Err(format!(
                    "edge {k} of the route, {name:?}, has no lane that cars may use"
                ));
            }
            ids.push(e);
        }
        let mut dist: BTreeMap<(LaneId, usize), f64> = BTreeMap::new();
        let mut prev: BTreeMap<(LaneId, usize), (LaneId, usize)> = BTreeMap::new();
        let mut heap = BinaryHeap::new();
        for l in &self.edge(ids[0]).lanes {
            if self.lane(*l).for_vehicles {
                dist.insert((*l, 0), self.lane(*l).length_m);
                heap.push(Queued(self.lane(*l).length_m, (*l, 0)));
            }
        }
        let mut reached = 0;
        let mut succ = Vec::new();
        while let Some(Queued(d, (lane, k))) = heap.pop() {
            if dist.get(&(lane, k)).is_some_and(|best| d > *best) {
                continue;
            }
            reached = reached.max(k);
            if k + 1 == ids.len() && self.lane(lane).edge == ids[k] {
                let mut lanes = vec![lane];
                let mut cur = (lane, k);
                while let Some(p) = prev.get(&cur) {
                    lanes.push(p.0);
                    cur = *p;
                }
                lanes.reverse();
                let length_m = self.lane_route_length_m(&lanes);
                return Ok(LaneRoute { lanes, length_m });
            }
            self.successors(lane, &mut succ);
            let here = self.lane(lane).edge;
            for (next, cost) in succ.iter().copied() {
                let to = self.lane(next).edge;
                // Internal lanes keep the position; a normal edge is either this one (a lane
                // change) or the next on the list.
                let nk = if self.edge(to).function != EdgeFunction::Normal || to == here {
                    k
                } else if k + 1 < ids.len() && to == ids[k + 1] {
                    k + 1
                } else {
                    continue;
                };
                let nd = d + cost;
                if dist.get(&(next, nk)).is_none_or(|best| nd < *best) {
                    dist.insert((next, nk), nd);
                    prev.insert((next, nk), (lane, k));
                    heap.push(Queued(nd, (next, nk)));
                }
            }
        }
        let from = &edges[reached];
        let mut leads: Vec<String> = self
            .edge(ids[reached])
            .lanes
            .iter()
            .flat_map(|l| self.outgoing(*l))
            .map(|c| self.edge(self.lane(c.to_lane).edge).sumo_id.clone())
            .collect();
        leads.sort();
        leads.dedup();
        Err(format!(
            "edge {} of the route, {:?}, does not follow {from:?}: {}",
            reached + 1,
            edges[reached + 1],
            if leads.is_empty() {
                format!("{from:?} leads nowhere (a dead end)")
            } else {
                format!("{from:?} leads only to {}", leads.join(", "))
            }
        ))
    }

    /// The normal edges a lane route drives, in order (what SUMO's `route` wants).
    pub fn route_edges(&self, route: &LaneRoute) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for l in &route.lanes {
            let e = self.edge(self.lane(*l).edge);
            if e.function == EdgeFunction::Normal && out.last() != Some(&e.sumo_id) {
                out.push(e.sumo_id.clone());
            }
        }
        out
    }

    /// Edges where traffic can enter (start at a dead end) and leave (end at one), sorted by id.
    pub fn fringe_edges(&self) -> (Vec<EdgeId>, Vec<EdgeId>) {
        let is_dead = |j: Option<JunctionId>| {
            j.is_some_and(|j| self.junctions[j.idx()].kind == JunctionKind::DeadEnd)
        };
        let vehicle = |e: &Edge| {
            e.function == EdgeFunction::Normal && e.lanes.iter().any(|l| self.lane(*l).for_vehicles)
        };
        let mut entries: Vec<EdgeId> = (0..self.edges.len())
            .map(|i| EdgeId(i as u32))
            .filter(|e| vehicle(self.edge(*e)) && is_dead(self.edge(*e).from))
            .collect();
        let mut exits: Vec<EdgeId> = (0..self.edges.len())
            .map(|i| EdgeId(i as u32))
            .filter(|e| vehicle(self.edge(*e)) && is_dead(self.edge(*e).to))
            .collect();
        entries.sort_by(|a, b| self.edge(*a).sumo_id.cmp(&self.edge(*b).sumo_id));
        exits.sort_by(|a, b| self.edge(*a).sumo_id.cmp(&self.edge(*b).sumo_id));
        (entries, exits)
    }

    /// Every feasible entry-to-exit route, except U-turns back out of the arm one came in by.
    pub fn all_routes(&self) -> Vec<(EdgeId, EdgeId, LaneRoute)> {
        let (entries, exits) = self.fringe_edges();
        let mut out = Vec::new();
        for e in &entries {
            for x in &exits {
                if self.edge(*e).from == self.edge(*x).to {
                    continue;
                }
                if let Some(r) = self.route(*e, *x) {
                    out.push((*e, *x, r));
                }
            }
        }
        out
    }

    /// The nearest vehicle lane to `p` and where `p` falls along it.
    pub fn nearest_lane(&self, p: Vec2) -> Option<(LaneId, Frenet)> {
        self.index.nearest(self, p)
    }

    /// Drivable area as polygons: vehicle lanes (normal and internal) buffered to their width,
    /// and the shapes of junctions with vehicle links. Where a junction has walking areas
    /// (sidewalk corners inside its shape), [`DrivableArea`] subtracts them.
    pub fn drivable_polygons(&self) -> Vec<Polygon> {
        let mut polys: Vec<Polygon> = self
            .lanes
            .iter()
            .filter(|l| l.for_vehicles)
            .map(Lane::drivable_polygon)
            .collect();
        polys.extend(self.drivable_junction_shapes());
        polys
    }

    /// The shapes of junctions with vehicle links.
    pub fn drivable_junction_shapes(&self) -> Vec<Polygon> {
        self.drivable_junction_shapes_where(|_| true)
    }

    /// The shapes of junctions with vehicle links on one level.
    pub fn drivable_junction_shapes_on(&self, level: i32) -> Vec<Polygon> {
        self.drivable_junction_shapes_where(|z| z.on_level(level))
    }

    fn drivable_junction_shapes_where(&self, keep: impl Fn(&ZRange) -> bool) -> Vec<Polygon> {
        self.junctions
            .iter()
            .filter(|j| keep(&j.z))
            .filter(|j| j.int_lanes.iter().any(|l| self.lane(*l).for_vehicles))
            .filter_map(|j| j.shape.clone())
            .collect()
    }

    /// Walking areas: the sidewalk corners of junctions, never drivable.
    pub fn walking_areas(&self) -> Vec<Polygon> {
        self.walking_areas_where(|_| true)
    }

    /// The walking areas on one level.
    pub fn walking_areas_on(&self, level: i32) -> Vec<Polygon> {
        self.walking_areas_where(|z| z.on_level(level))
    }

    fn walking_areas_where(&self, keep: impl Fn(&ZRange) -> bool) -> Vec<Polygon> {
        self.edges
            .iter()
            .filter(|e| e.function == EdgeFunction::WalkingArea)
            .flat_map(|e| e.lanes.iter().map(|l| self.lane(*l)))
            .filter(|l| keep(&l.z))
            .map(|l| Polygon::new(l.shape.points.clone()))
            .filter(|p| p.points.len() >= 3)
            .collect()
    }

    /// Every level a vehicle lane reaches, sorted: `[0]` on a flat net.
    pub fn levels(&self) -> Vec<i32> {
        let mut levels: Vec<i32> = self
            .lanes
            .iter()
            .filter(|l| l.for_vehicles)
            .flat_map(|l| l.z.levels())
            .collect();
        levels.sort_unstable();
        levels.dedup();
        if levels.is_empty() {
            levels.push(0);
        }
        levels
    }

    pub fn drivable_area(&self) -> DrivableArea {
        self.drivable_area_where(|_| true)
    }

    /// The drivable area of one level: what a car there can drive on, without the bridge above
    /// it or the road below.
    pub fn drivable_area_on(&self, level: i32) -> DrivableArea {
        self.drivable_area_where(|z| z.on_level(level))
    }

    /// The drivable area of each level.
    pub fn drivable_levels(&self) -> DrivableLevels {
        DrivableLevels {
            by_level: self
                .levels()
                .into_iter()
                .map(|k| (k, self.drivable_area_on(k)))
                .collect(),
        }
    }

    fn drivable_area_where(&self, keep: impl Fn(&ZRange) -> bool) -> DrivableArea {
        DrivableArea {
            lanes: self
                .lanes
                .iter()
                .filter(|l| l.for_vehicles && keep(&l.z))
                .map(|l| Band::new(l.shape.clone(), l.width_m / 2.0 + LANE_EDGE_TOLERANCE_M))
                .collect(),
            junctions: self.drivable_junction_shapes_where(&keep),
            walking: self.walking_areas_where(&keep),
        }
    }

    /// The union of the drivable polygons, square metres.
    pub fn drivable_area_m2(&self) -> f64 {
        use geo::{Area, BooleanOps};
        let to_geo = |p: &Polygon| {
            geo::Polygon::new(
                geo::LineString::from(p.points.iter().map(|q| (q.x, q.y)).collect::<Vec<_>>()),
                vec![],
            )
        };
        let area = self.drivable_area();
        let lanes: Vec<geo::Polygon<f64>> = self
            .lanes
            .iter()
            .filter(|l| l.for_vehicles)
            .map(|l| to_geo(&l.drivable_polygon()))
            .collect();
        let junctions: Vec<geo::Polygon<f64>> = area.junctions.iter().map(to_geo).collect();
        let walking: Vec<geo::Polygon<f64>> = area.walking.iter().map(to_geo).collect();
        let open_junctions = geo::unary_union(&junctions).difference(&geo::unary_union(&walking));
        geo::unary_union(&lanes)
            .union(&open_junctions)
            .unsigned_area()
    }

    /// The lanes' buffered polygons for a route (what the route channel and metrics use).
    pub fn route_polygons(&self, route: &LaneRoute) -> Vec<Polygon> {
        route
            .lanes
            .iter()
            .map(|l| self.lane(*l).shape.buffer(self.lane(*l).width_m))
            .collect()
    }

    /// Stop, yield and traffic-light lines at the ends of lanes that enter junctions, sorted by lane.
    /// What a raster's static layers draw of `level`, gathered in one pass: every vehicle
    /// lane's drivable polygon, the junctions and walking areas, `route_lanes` buffered to their
    /// width, and the stop lines with the link each traffic light line shows.
    pub fn road_shapes(&self, route_lanes: &[LaneId], level: i32) -> RoadShapes {
        RoadShapes {
            lanes: self
                .lanes
                .iter()
                .filter(|l| l.for_vehicles && l.z.on_level(level))
                .map(|l| (l.drivable_polygon(), l.speed_mps))
                .collect(),
            junctions: self.drivable_junction_shapes_on(level),
            walking: self.walking_areas_on(level),
            route: route_lanes
                .iter()
                .map(|l| self.lane(*l))
                .filter(|lane| lane.z.on_level(level))
                .map(|lane| lane.shape.buffer(lane.width_m))
                .collect(),
            lines: self
                .stop_lines()
                .into_iter()
                .filter(|line| self.lane(line.lane).z.on_level(level))
                .map(|line| {
                    let link = match line.kind {
                        LineKind::TrafficLight => self.governing_link(route_lanes, &line),
                        _ => None,
                    };
                    (line, link)
                })
                .collect(),
        }
    }

    /// The link whose signal a traffic-light line shows (the raster's light lines): the one the
    /// route takes from the line's lane, else the lane's straight-on link, else its lowest link
    /// index.
    fn governing_link(&self, route_lanes: &[LaneId], line: &StopLine) -> Option<u32> {
        let signalled = |c: &&Connection| c.tl.is_some() && c.link_index.is_some();
        let next = route_lanes
            .iter()
            .position(|l| *l == line.lane)
            .and_then(|i| route_lanes.get(i + 1));
        if let Some(next) = next
            && let Some(c) = self
                .outgoing(line.lane)
                .filter(signalled)
                .find(|c| c.via == Some(*next) || c.to_lane == *next)
        {
            return c.link_index;
        }
        self.outgoing(line.lane)
            .filter(signalled)
            .filter(|c| c.dir == "s")
            .filter_map(|c| c.link_index)
            .min()
            .or_else(|| line.link_indices.first().copied())
    }

    pub fn stop_lines(&self) -> Vec<StopLine> {
        let mut out = Vec::new();
        for (i, l) in self.lanes.iter().enumerate() {
            if !l.for_vehicles || self.edge(l.edge).function != EdgeFunction::Normal {
                continue;
            }
            let mut kind: Option<LineKind> = None;
            let mut tl = None;
            let mut link_indices = Vec::new();
            for c in self.outgoing(LaneId(i as u32)) {
                let k = if let Some(t) = &c.tl {
                    tl = Some(t.clone());
                    link_indices.extend(c.link_index);
                    Some(LineKind::TrafficLight)
                } else {
                    match c.state {
                        LinkState::Stop => Some(LineKind::Stop),
                        LinkState::AllWayStop => Some(LineKind::AllWayStop),
                        LinkState::Minor => Some(LineKind::Yield),
                        _ => None,
                    }
                };
                kind = kind.max(k);
            }
            if let Some(kind) = kind {
                link_indices.sort_unstable();
                link_indices.dedup();
                let len = l.shape.length_m();
                out.push(StopLine {
                    lane: LaneId(i as u32),
                    kind,
                    center: l.shape.point_at(len),
                    heading_rad: l.shape.heading_at(len),
                    width_m: l.width_m,
                    tl,
                    link_indices,
                });
            }
        }
        out
    }

    /// The counts that `map info`, `scenarios new` and the golden summaries print.
    pub fn counts(&self) -> MapCounts {
        let vehicle_on =
            |l: &&Lane, f: EdgeFunction| l.for_vehicles && self.edge(l.edge).function == f;
        let normal = |l: &&Lane| vehicle_on(l, EdgeFunction::Normal);
        let b = self.location.conv_boundary;
        MapCounts {
            vehicle_lanes: self.lanes.iter().filter(normal).count(),
            internal_lanes: self
                .lanes
                .iter()
                .filter(|l| vehicle_on(l, EdgeFunction::Internal))
                .count(),
            junctions: self
                .junctions
                .iter()
                .filter(|j| j.kind != JunctionKind::Internal)
                .count(),
            traffic_lights: self.tl_logics.len(),
            roundabouts: self.roundabouts.len(),
            width_m: b[2] - b[0],
            height_m: b[3] - b[1],
            vehicle_lane_length_m: self.lanes.iter().filter(normal).map(|l| l.length_m).sum(),
        }
    }

    /// A text summary for golden tests: counts, junction types, connection states and routes.
    pub fn summary(&self) -> String {
        let mut s = String::new();
        let count = |f: EdgeFunction| self.edges.iter().filter(|e| e.function == f).count();
        let MapCounts {
            vehicle_lanes,
            internal_lanes,
            ..
        } = self.counts();
        let _ = writeln!(
            s,
            "edges: {} normal, {} internal, {} crossing, {} walkingarea",
            count(EdgeFunction::Normal),
            count(EdgeFunction::Internal),
            count(EdgeFunction::Crossing),
            count(EdgeFunction::WalkingArea)
        );
        let _ = writeln!(
            s,
            "lanes: {} total, {vehicle_lanes} vehicle, {internal_lanes} internal vehicle",
            self.lanes.len()
        );
        let mut jt: BTreeMap<&str, usize> = BTreeMap::new();
        for j in &self.junctions {
            *jt.entry(j.kind.as_str()).or_default() += 1;
        }
        let _ = writeln!(
            s,
            "junctions: {}",
            jt.iter()
                .map(|(k, v)| format!("{k}={v}"))
                .collect::<Vec<_>>()
                .join(" ")
        );
        let mut cs: BTreeMap<char, usize> = BTreeMap::new();
        for c in &self.connections {
            if self.lane(c.from_lane).for_vehicles {
                *cs.entry(c.state.letter()).or_default() += 1;
            }
        }
        let _ = writeln!(
            s,
            "vehicle connection states: {}",
            cs.iter()
                .map(|(k, v)| format!("{k}={v}"))
                .collect::<Vec<_>>()
                .join(" ")
        );
        let _ = writeln!(
            s,
            "traffic lights: {}, roundabouts: {}",
            self.tl_logics.len(),
            self.roundabouts.len()
        );
        let mut lk: BTreeMap<LineKind, usize> = BTreeMap::new();
        for l in self.stop_lines() {
            *lk.entry(l.kind).or_default() += 1;
        }
        let _ = writeln!(
            s,
            "stop lines: {}",
            lk.iter()
                .map(|(k, v)| format!("{k:?}={v}"))
                .collect::<Vec<_>>()
                .join(" ")
        );
        for (e, x, r) in self.all_routes() {
            let _ = writeln!(
                s,
                "route {} -> {}: {:.1} m via {}",
                self.edge(e).sumo_id,
                self.edge(x).sumo_id,
                r.length_m,
                self.route_edges(&r).join(" ")
            );
        }
        s
    }
}

const LANE_CHANGE_COST_M: f64 = 10.0;
/// Edges shorter than this are no place for a lane change, m; one there costs this much more.
const LANE_CHANGE_MIN_EDGE_M: f64 = 15.0;
const SHORT_LANE_CHANGE_COST_M: f64 = 50.0;

/// A uniform grid over lane segments for nearest-lane queries.
struct LaneIndex {
    origin: Vec2,
    cell_m: f64,
    cols: usize,
    rows: usize,
    cells: Vec<Vec<LaneId>>,
}

impl LaneIndex {
    const CELL_M: f64 = 20.0;

    fn build(lanes: &[Lane]) -> LaneIndex {
        let mut min = v2(f64::INFINITY, f64::INFINITY);
        let mut max = v2(f64::NEG_INFINITY, f64::NEG_INFINITY);
        for l in lanes.iter().filter(|l| l.for_vehicles) {
            for p in &l.shape.points {
                min = min.inf(p);
                max = max.sup(p);
            }
        }
        if !min.x.is_finite() {
            return LaneIndex {
                origin: v2(0.0, 0.0),
                cell_m: Self::CELL_M,
                cols: 0,
                rows: 0,
                cells: Vec::new(),
            };
        }
        let cols = ((max.x - min.x) / Self::CELL_M).floor() as usize + 1;
        let rows = ((max.y - min.y) / Self::CELL_M).floor() as usize + 1;
        let mut idx = LaneIndex {
            origin: min,
            cell_m: Self::CELL_M,
            cols,
            rows,
            cells: vec![Vec::new(); cols * rows],
        };
        for (i, l) in lanes.iter().enumerate().filter(|(_, l)| l.for_vehicles) {
            for seg in l.shape.points.windows(2) {
                let (a, b) = (seg[0].inf(&seg[1]), seg[0].sup(&seg[1]));
                let (c0, r0) = idx.cell(a);
                let (c1, r1) = idx.cell(b);
                for r in r0..=r1 {
                    for c in c0..=c1 {
                        let cell = &mut idx.cells[r * cols + c];
                        if cell.last() != Some(&LaneId(i as u32)) {
                            cell.push(LaneId(i as u32));
                        }
                    }
                }
            }
        }
        for c in &mut idx.cells {
            c.sort_unstable();
            c.dedup();
        }
        idx
    }

    fn cell(&self, p: Vec2) -> (usize, usize) {
        let c = ((p.x - self.origin.x) / self.cell_m)
            .floor()
            .clamp(0.0, (self.cols.max(1) - 1) as f64) as usize;
        let r = ((p.y - self.origin.y) / self.cell_m)
            .floor()
            .clamp(0.0, (self.rows.max(1) - 1) as f64) as usize;
        (c, r)
    }

    fn nearest(&self, map: &Map, p: Vec2) -> Option<(LaneId, Frenet)> {
        if self.cells.is_empty() {
            return None;
        }
        let (c, r) = self.cell(p);
        let mut best: Option<(f64, LaneId, Frenet)> = None;
        let max_ring = self.cols.max(self.rows);
        for ring in 0..=max_ring {
            // Anything in a farther ring is at least (ring - 1) cells away.
            if let Some((d, _, _)) = best
                && d < (ring as f64 - 1.0) * self.cell_m
            {
                break;
            }
            let (r0, r1) = (r.saturating_sub(ring), (r + ring).min(self.rows - 1));
            let (c0, c1) = (c.saturating_sub(ring), (c + ring).min(self.cols - 1));
            for rr in r0..=r1 {
                for cc in c0..=c1 {
                    if rr.abs_diff(r) != ring && cc.abs_diff(c) != ring {
                        continue;
                    }
                    for lane in &self.cells[rr * self.cols + cc] {
                        let f = map.lane(*lane).shape.project(p);
                        let better = best.as_ref().is_none_or(|(d, l, _)| {
                            f.d_m.abs() < *d || (f.d_m.abs() == *d && lane < l)
                        });
                        if better {
                            best = Some((f.d_m.abs(), *lane, f));
                        }
                    }
                }
            }
        }
        best.map(|(_, l, f)| (l, f))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_drivable_measures_how_far_a_point_strays_and_counts_open_junction_area_as_road() {
        // A straight lane along x (half width 1.75 m) running into a 10 m square junction with a
        // walking area in its far corner.
        let square = |x0: f64, y0: f64, a: f64| {
            Polygon::new(vec![
                v2(x0, y0),
                v2(x0 + a, y0),
                v2(x0 + a, y0 + a),
                v2(x0, y0 + a),
            ])
        };
        let area = DrivableArea {
            lanes: vec![Band::new(
                Polyline::new(vec![v2(0.0, 0.0), v2(50.0, 0.0)]),
                1.75,
            )],
            junctions: vec![square(50.0, -5.0, 10.0)],
            walking: vec![square(57.0, 2.0, 3.0)],
        };
        let near = area.near(v2(40.0, 0.0), 30.0);
        assert_eq!(near.excess_m(v2(20.0, 1.0), 0.0), 0.0);
        assert!((near.excess_m(v2(20.0, 2.0), 0.0) - 0.25).abs() < 1e-12);
        // The margin narrows the lane on both sides.
        assert!((near.excess_m(v2(20.0, -1.5), 0.5) - 0.25).abs() < 1e-12);
        assert_eq!(
            near.excess_m(v2(55.0, 4.0), 0.3),
            0.0,
            "inside the junction, away from the lane"
        );
        assert!(
            near.excess_m(v2(58.0, 4.0), 0.0) > 2.0,
            "in the walking area"
        );
        // Far from the query centre nothing is kept, so everything strays.
        assert_eq!(
            area.near(v2(500.0, 500.0), 10.0)
                .excess_m(v2(20.0, 0.0), 0.0),
            f64::INFINITY
        );
    }
}
