//! `flowsim explain`: an episode played again with a read-only probe on SUMO. For a collision it
//! says where it happened and who knew what in the last seconds before contact:
//! - the lane, junction lane, crossing or walking area of each party;
//! - the lane and position SUMO held for the ego, against the ego's own footprint and route;
//! - whether SUMO listed the ego as the other vehicle's leader or junction foe, or the ego's lane
//!   as a foe of the pedestrian's crossing;
//! - where the ego stood against the stop line of its route.
//!
//! From these facts each collision gets one [`Cause`]. Episodes are deterministic, so the replay
//! is the episode; its trace hash, beside the record's, says so.
use std::collections::{BTreeSet, HashMap, VecDeque};
use std::path::Path;

use serde::Serialize;

use crate::geom::{OrientedBox, Polygon, Vec2, v2};
use crate::map::{EdgeFunction, LaneId, Map};
use crate::sim::runner::{LoadedScenario, RunError};
use crate::sim::{Driver, EgoRoute, EpisodeSummary, Observer, Outcome, StepRecord};
use crate::traffic::{Agent, AgentClass, EGO_ID, Sumo, SumoProbe, SumoView, TrafficFrame};
use crate::vehicle::{EgoState, VehicleModel, VehicleParams};

/// How long before contact the facts are kept, s (the "last 2 s").
pub const DEFAULT_WINDOW_SECS: f64 = 2.0;
/// Agents farther than this from the ego are not probed, m.
const RADIUS_M: f64 = 40.0;
/// SUMO's ego counts as somewhere else when its front is this far from ours, m.
const MISPLACED_M: f64 = 1.5;
/// An agent that entered the simulation this shortly before contact was inserted onto the ego, s.
const INSERTED_SECS: f64 = 1.0;

/// Why a collision happened, from the facts of its last seconds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Cause {
    /// The ego drove into it (the metrics' at-fault rule).
    EgoAtFault,
    /// Contact within a second of the ego's spawn: the ego was put where the other was.
    SpawnedIntoIt,
    /// SUMO inserted the other less than a second before contact, onto or beside the ego.
    InsertedOntoEgo,
    /// The ego rolled backwards into it while standing (a vehicle model without a standstill).
    EgoRolledBack,
    /// SUMO held the ego on a lane off its route, or more than 1.5 m from where it was.
    SumoHeldEgoElsewhere,
    /// Side by side on neighbouring lanes with a footprint over the lane's edge: SUMO's lanes
    /// hold each car at its lane's centre, so neither sees the other.
    NeighbourLaneOverlap,
    /// A vehicle that never listed the ego as its leader or junction foe in the window.
    VehicleDidNotSeeEgo,
    /// A vehicle that listed the ego as its leader or junction foe and still drove into it.
    VehicleSawEgo,
    /// A pedestrian on a crossing or walking area whose foes never held the ego's lane: nothing
    /// in SUMO made it wait for the ego.
    PedestrianNotWarned,
    /// A pedestrian whose crossing held the ego's lane as a foe, and walked into it anyway.
    PedestrianWarned,
    /// Something else: a static obstacle, a bicycle on a sidewalk, ...
    Other,
}

impl Cause {
    pub const ALL: [Cause; 11] = [
        Cause::EgoAtFault,
        Cause::SpawnedIntoIt,
        Cause::InsertedOntoEgo,
        Cause::EgoRolledBack,
        Cause::SumoHeldEgoElsewhere,
        Cause::NeighbourLaneOverlap,
        Cause::VehicleDidNotSeeEgo,
        Cause::VehicleSawEgo,
        Cause::PedestrianNotWarned,
        Cause::PedestrianWarned,
        Cause::Other,
    ];

    pub fn label(self) -> &'static str {
        match self {
            Cause::EgoAtFault => "the ego drove into it",
            Cause::SpawnedIntoIt => "spawned into it",
            Cause::InsertedOntoEgo => "SUMO inserted it onto the ego",
            Cause::EgoRolledBack => "the ego rolled back into it",
            Cause::SumoHeldEgoElsewhere => "SUMO held the ego elsewhere",
            Cause::NeighbourLaneOverlap => "side by side, over the lane's edge",
            Cause::VehicleDidNotSeeEgo => "the vehicle never saw the ego",
            Cause::VehicleSawEgo => "the vehicle saw the ego and hit it",
            Cause::PedestrianNotWarned => "nothing made the pedestrian wait for the ego",
            Cause::PedestrianWarned => "the pedestrian's crossing knew the ego",
            Cause::Other => "other",
        }
    }

    /// The classes: whether SUMO knew where the ego was.
    pub fn group(self) -> &'static str {
        match self {
            Cause::EgoAtFault => "the ego's fault",
            Cause::SpawnedIntoIt | Cause::InsertedOntoEgo => "insertion",
            Cause::EgoRolledBack => "the ego's vehicle model",
            Cause::SumoHeldEgoElsewhere
            | Cause::NeighbourLaneOverlap
            | Cause::VehicleDidNotSeeEgo
            | Cause::PedestrianNotWarned => "SUMO did not know where the ego was",
            Cause::VehicleSawEgo | Cause::PedestrianWarned => "SUMO knew, and still hit it",
            Cause::Other => "other",
        }
    }
}

/// How SUMO's lane for the ego relates to the ego's route.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LaneMatch {
    /// The lane the route drives there.
    RouteLane,
    /// Another lane of one of the route's edges (a neighbour lane of the same road).
    RouteEdge,
    /// A lane of an edge the route never takes.
    OffRoute,
}

/// One step of the window before contact.
#[derive(Debug, Clone, Serialize)]
pub struct StepFacts {
    /// Seconds before contact (0 at contact).
    pub before_contact_secs: f64,
    pub ego_speed_mps: f64,
    pub other_speed_mps: Option<f64>,
    /// The lane the ego's route drives at the ego's front.
    pub ego_route_lane: String,
    /// Where SUMO held the ego (after flowsim's move), and how that lane relates to the route.
    pub ego_sumo_lane: Option<String>,
    pub ego_sumo_lane_match: Option<LaneMatch>,
    pub ego_sumo_lane_pos_m: Option<f64>,
    /// SUMO's ego front against ours, m.
    pub ego_sumo_offset_m: Option<f64>,
    /// The ego's front off its SUMO lane's centreline (left positive), ours and SUMO's, m:
    /// SUMO without sublanes holds every car at its lane's centre.
    pub ego_lateral_m: Option<f64>,
    pub ego_sumo_lateral_m: Option<f64>,
    /// How far the ego's footprint reaches past its SUMO lane's edge, m (negative: inside).
    pub ego_over_lane_edge_m: Option<f64>,
    /// How far the ego's front moved along its heading since the window began, m.
    pub ego_travel_m: f64,
    /// The crossings and walking areas the ego's footprint covers.
    pub ego_covers: Vec<String>,
    /// The ego's front past the stop line of its route (negative: before it), m.
    pub ego_past_stop_line_m: Option<f64>,
    pub other_lane: Option<String>,
    /// How far the other vehicle reaches past its lane's edge, m (negative: inside).
    pub other_over_lane_edge_m: Option<f64>,
    pub other_leader: Option<(String, f64)>,
    pub ego_is_others_leader: bool,
    pub ego_is_others_junction_foe: bool,
    pub other_is_egos_junction_foe: bool,
    /// A pedestrian on a junction's lane: whether SUMO holds the ego's lane among its foes.
    pub egos_lane_is_crossing_foe: Option<bool>,
}

/// The route's stop line nearest the contact.
#[derive(Debug, Clone, Serialize)]
pub struct StopLineFacts {
    pub lane: String,
    pub kind: String,
    pub junction: Option<String>,
}

/// A collision and what SUMO knew before it.
#[derive(Debug, Clone, Serialize)]
pub struct Contact {
    pub with: String,
    pub class: AgentClass,
    /// Where the other was in the ego's frame: front, rear or side.
    pub side: String,
    /// From the ego's spawn, s.
    pub time_secs: f64,
    pub ego_speed_mps: f64,
    pub other_speed_mps: f64,
    pub at_fault: Option<bool>,
    /// Seconds the other had been in the simulation at contact (from the ego's spawn at most).
    pub other_age_secs: Option<f64>,
    pub cause: Cause,
    pub stop_line: Option<StopLineFacts>,
    /// Oldest first; the last is the contact step.
    pub steps: Vec<StepFacts>,
}

/// What kept a timed-out ego from finishing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StallKind {
    /// The ego kept moving, slower than the route needed.
    Slow,
    /// It stood while half or more of the agents near it moved: the gap it waited for never came.
    NoGap,
    /// It stood among agents that stood too: a jam or a gridlock of SUMO's traffic.
    Jam,
}

impl StallKind {
    pub const ALL: [StallKind; 3] = [StallKind::Slow, StallKind::NoGap, StallKind::Jam];

    pub fn label(self) -> &'static str {
        match self {
            StallKind::Slow => "moving, too slowly",
            StallKind::NoGap => "standing while the traffic near it moved (no gap came)",
            StallKind::Jam => "standing in traffic that stood too (a jam)",
        }
    }
}

/// A timeout: where the ego stood and what moved around it.
#[derive(Debug, Clone, Serialize)]
pub struct Stall {
    pub progress_m: f64,
    pub route_length_m: f64,
    /// Since the ego last moved faster than 0.1 m/s, s.
    pub stood_secs: f64,
    /// The agents within 30 m of the ego in the episode's last 30 s, and how many of them moved
    /// faster than 0.5 m/s at some point.
    pub near_agents: usize,
    pub near_moving: usize,
    pub kind: StallKind,
    /// Where SUMO held the ego at the end, and its front against the route's stop line.
    pub ego_sumo_lane: Option<String>,
    pub ego_past_stop_line_m: Option<f64>,
    pub ego_covers: Vec<String>,
    /// At the end: the agents in the ego's path up to [`HOLD_LOOK_M`] ahead, nearest first.
    pub held_by: Vec<Holder>,
    /// What the driver said it waited for at the end ([`Driver::waiting_for`]).
    pub driver_waits_for: Option<String>,
    /// Over the whole episode: how long the driver said it waited for each thing, s, longest
    /// first (the whom of a gap left out, so that a gap's waits add up).
    pub driver_waited: Vec<(String, f64)>,
}

/// How far ahead of the ego's front a standing ego's path is searched for what holds it, m.
const HOLD_LOOK_M: f64 = 30.0;

/// An agent in a standing ego's path, with what SUMO holds about it: what a user reads to tell
/// a gap that never comes (it moves across), a gridlock (it stands, waiting), or a deadlock
/// (it waits for the ego while the ego waits for it).
#[derive(Debug, Clone, Serialize)]
pub struct Holder {
    pub id: String,
    pub class: AgentClass,
    /// From the ego's front to the agent's nearest point along the route, m.
    pub ahead_m: f64,
    pub speed_mps: f64,
    pub sumo_lane: Option<String>,
    pub waiting_secs: Option<f64>,
    pub leader: Option<String>,
    /// Whether SUMO has the ego as this vehicle's leader or junction foe.
    pub waits_for_ego: bool,
}
#[derive(Debug, Clone, Serialize)]
pub struct Explanation {
    pub scenario: String,
    pub init: u32,
    pub seed: u64,
    pub driver: String,
    pub outcome: String,
    pub trace_sha256: String,
    pub contact: Option<Contact>,
    pub stall: Option<Stall>,
    /// Why SUMO could not be probed, if it could not (the facts from SUMO are then missing).
    pub probe_error: Option<String>,
    /// What ended an episode in an error.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    #[serde(skip)]
    pub frames: Vec<FrameSketch>,
}

/// What the PNG draws of one step: both footprints and the agents around them.
#[derive(Debug, Clone)]
pub struct FrameSketch {
    pub before_contact_secs: f64,
    pub ego: OrientedBox,
    pub sumo_front: Option<Vec2>,
    pub other: Option<OrientedBox>,
    pub agents: Vec<OrientedBox>,
}

struct Probe {
    keep: usize,
    views: VecDeque<SumoView>,
    error: Option<String>,
}

impl SumoProbe for Probe {
    fn after_step(&mut self, sumo: &Sumo, _frame: &TrafficFrame) {
        if self.error.is_some() {
            return;
        }
        match sumo.view(EGO_ID, RADIUS_M) {
            Ok(v) => {
                if self.views.len() == self.keep {
                    self.views.pop_front();
                }
                self.views.push_back(v);
            }
            Err(e) => self.error = Some(e.to_string()),
        }
    }
}

#[derive(Clone)]
struct PoseStep {
    time_secs: f64,
    ego: EgoState,
    progress_m: f64,
    agents: Vec<Agent>,
}

struct Poses {
    keep: usize,
    steps: VecDeque<PoseStep>,
    spawn_time_secs: f64,
    /// Simulation time each agent was first seen (at the ego's spawn for those already there).
    first_seen: HashMap<String, f64>,
    /// When the ego last moved faster than 0.1 m/s.
    last_moving_secs: f64,
    /// Once a second, for the last 30 s: each agent within 30 m and whether it moved.
    near: VecDeque<(f64, Vec<(String, bool)>)>,
}

impl Observer for Poses {
    fn on_start(&mut self, _ego: &EgoState, frame: &TrafficFrame) {
        self.spawn_time_secs = frame.time_secs;
        for a in &frame.agents {
            self.first_seen.insert(a.id.clone(), frame.time_secs);
        }
    }

    fn on_step(&mut self, rec: &StepRecord<'_>) {
        let t = rec.traffic.time_secs;
        if rec.ego.speed_mps > 0.1 {
            self.last_moving_secs = t;
        }
        if rec.step.is_multiple_of(20) {
            let at = rec.ego.position();
            self.near.push_back((
                t,
                rec.traffic
                    .agents
                    .iter()
                    .filter(|a| a.class != AgentClass::Static && (a.center - at).norm() <= 30.0)
                    .map(|a| (a.id.clone(), a.speed_mps > 0.5))
                    .collect(),
            ));
            while self.near.front().is_some_and(|(t0, _)| t - t0 > 30.0) {
                self.near.pop_front();
            }
        }
        for a in &rec.traffic.agents {
            self.first_seen.entry(a.id.clone()).or_insert(t);
        }
        if self.steps.len() == self.keep {
            self.steps.pop_front();
        }
        let at = rec.ego.position();
        self.steps.push_back(PoseStep {
            time_secs: t,
            ego: *rec.ego,
            progress_m: rec.progress_m,
            agents: rec
                .traffic
                .agents
                .iter()
                .filter(|a| (a.center - at).norm() <= RADIUS_M)
                .cloned()
                .collect(),
        });
    }
}

/// The driver as the episode sees it, adding up after each plan what it says holds it.
struct Told<'a> {
    inner: &'a mut dyn Driver,
    waited_secs: std::collections::BTreeMap<String, f64>,
}

impl Driver for Told<'_> {
    fn name(&self) -> &str {
        self.inner.name()
    }
    fn begin_episode(
        &mut self,
        start: &crate::sim::EpisodeStart<'_>,
    ) -> Result<(), crate::sim::DriverError> {
        self.inner.begin_episode(start)
    }
    fn plan(
        &mut self,
        obs: &crate::sim::Observation<'_>,
    ) -> Result<crate::sim::Plan, crate::sim::DriverError> {
        let plan = self.inner.plan(obs)?;
        if let Some(w) = self.inner.waiting_for() {
            *self.waited_secs.entry(w.without_agent()).or_insert(0.0) += crate::protocol::DT_SECS;
        }
        Ok(plan)
    }
    fn broken(&self) -> Option<&str> {
        self.inner.broken()
    }
    fn waiting_for(&self) -> Option<crate::sim::WaitFor> {
        self.inner.waiting_for()
    }
}

/// Plays `init` of `loaded` (with `seed`, the condition's own when `None`) and explains its end.
pub fn explain_episode(
    rt: &crate::runtime::Runtime,
    loaded: &LoadedScenario,
    init: usize,
    seed: Option<u64>,
    driver: &mut dyn Driver,
    vehicle: &mut dyn VehicleModel,
    window_secs: f64,
) -> Result<Explanation, RunError> {
    let keep = (window_secs / crate::protocol::DT_SECS).round() as usize + 1;
    let params = VehicleParams::mid_size_suv();
    let mut probe = Probe {
        keep,
        views: VecDeque::new(),
        error: None,
    };
    let mut poses = Poses {
        keep,
        steps: VecDeque::new(),
        spawn_time_secs: 0.0,
        first_seen: HashMap::new(),
        last_moving_secs: 0.0,
        near: VecDeque::new(),
    };
    let mut metrics = crate::metrics::MetricsObserver::new(params);
    let mut told = Told {
        inner: driver,
        waited_secs: Default::default(),
    };
    let summary = {
        let mut observers: Vec<&mut dyn Observer> = vec![&mut metrics, &mut poses];
        let cast = crate::sim::runner::Cast {
            driver: &mut told,
            vehicle,
            observers: &mut observers,
            probe: Some(&mut probe),
        };
        loaded.run_probed(rt, init, seed, cast)?
    };
    let mut driver_waited: Vec<(String, f64)> = told
        .waited_secs
        .iter()
        .map(|(w, t)| (w.clone(), round3(*t)))
        .collect();
    driver_waited.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
    let driver = told.inner;
    let (_, route) = loaded.initial(init)?;
    let at_fault = metrics.result.as_ref().and_then(|m| m.at_fault);
    let facts = Facts::new(&loaded.map, &route, &params);
    let (contact, frames) = match &summary.outcome {
        Outcome::Collision { with } => {
            let (c, f) = facts.contact(&summary, with, at_fault, &poses, &probe);
            (Some(c), f)
        }
        _ => (None, Vec::new()),
    };
    let stall = matches!(summary.outcome, Outcome::Timeout).then(|| Stall {
        driver_waits_for: driver.waiting_for().map(|w| w.to_string()),
        driver_waited,
        ..facts.stall(&summary, &poses, &probe)
    });
    Ok(Explanation {
        scenario: summary.scenario.clone(),
        init: summary.init,
        seed: summary.seed,
        driver: summary.driver.clone(),
        outcome: summary.outcome.label().to_owned(),
        trace_sha256: summary.trace_sha256.clone(),
        contact,
        stall,
        probe_error: probe.error,
        error: match &summary.outcome {
            Outcome::Error { cause } => Some(cause.clone()),
            _ => None,
        },
        frames,
    })
}

/// The map-side facts: route lanes, crossings and stop lines near the route.
struct Facts<'a> {
    map: &'a Map,
    route: &'a EgoRoute,
    params: &'a VehicleParams,
    route_lanes: BTreeSet<LaneId>,
    route_edges: BTreeSet<crate::map::EdgeId>,
    /// (SUMO lane id, outline) of every crossing and walking area.
    pedestrian_areas: Vec<(String, Polygon)>,
    /// (arc length on the route, the line) of the route's stop lines.
    stop_lines: Vec<(f64, crate::map::StopLine)>,
}

impl<'a> Facts<'a> {
    fn new(map: &'a Map, route: &'a EgoRoute, params: &'a VehicleParams) -> Self {
        let route_lanes: BTreeSet<LaneId> = route.lanes.lanes.iter().copied().collect();
        let route_edges = route_lanes.iter().map(|l| map.lane(*l).edge).collect();
        let pedestrian_areas = map
            .lanes
            .iter()
            .filter_map(|l| match map.edge(l.edge).function {
                EdgeFunction::Crossing => Some((l.sumo_id.clone(), l.shape.buffer(l.width_m))),
                EdgeFunction::WalkingArea if l.shape.points.len() >= 3 => {
                    Some((l.sumo_id.clone(), Polygon::new(l.shape.points.clone())))
                }
                _ => None,
            })
            .collect();
        let stop_lines = map
            .stop_lines()
            .into_iter()
            .filter(|s| route_lanes.contains(&s.lane))
            .map(|s| (route.centerline.project(s.center).s_m, s))
            .collect();
        Facts {
            map,
            route,
            params,
            route_lanes,
            route_edges,
            pedestrian_areas,
            stop_lines,
        }
    }

    /// The lane the route drives at arc length `s_m`.
    fn route_lane_at(&self, s_m: f64) -> &str {
        let lane = self
            .route
            .driven
            .iter()
            .take_while(|(_, start)| *start <= s_m)
            .last()
            .or(self.route.driven.first())
            .map(|(l, _)| *l);
        lane.map_or("", |l| self.map.lane(l).sumo_id.as_str())
    }

    /// `p`'s offset from `sumo_lane`'s centreline (left positive) and the lane's width, m. SUMO
    /// places a car by its front bumper, so `p` is a front: it lies on the lane.
    fn lateral(&self, sumo_lane: &str, p: Vec2) -> Option<(f64, f64)> {
        let lane = self.map.lane(self.map.lane_by_name(sumo_lane)?);
        Some((lane.shape.project(p).d_m, lane.width_m))
    }

    fn lane_match(&self, sumo_lane: &str) -> LaneMatch {
        match self.map.lane_by_name(sumo_lane) {
            Some(l) if self.route_lanes.contains(&l) => LaneMatch::RouteLane,
            Some(l) if self.route_edges.contains(&self.map.lane(l).edge) => LaneMatch::RouteEdge,
            _ => LaneMatch::OffRoute,
        }
    }

    /// The crossings and walking areas `b` covers (a 5 x 3 grid of its points inside).
    fn covers(&self, b: &OrientedBox) -> Vec<String> {
        let fwd = crate::geom::heading_vec(b.heading_rad);
        let left = crate::geom::left_vec(b.heading_rad);
        let pts: Vec<Vec2> = (0..5)
            .flat_map(|i| {
                (0..3).map(move |j| {
                    b.center
                        + fwd * (b.length_m * (i as f64 / 4.0 - 0.5))
                        + left * (b.width_m * (j as f64 / 2.0 - 0.5))
                })
            })
            .collect();
        self.pedestrian_areas
            .iter()
            .filter(|(_, poly)| pts.iter().any(|p| poly.contains(*p)))
            .map(|(id, _)| id.clone())
            .collect()
    }

    /// The route's stop line nearest the ego's front at `front_s_m`: the first one not more
    /// than 10 m behind it, with the front's signed distance past it.
    fn stop_line(&self, front_s_m: f64) -> Option<(f64, &crate::map::StopLine)> {
        self.stop_lines
            .iter()
            .filter(|(s, _)| *s >= front_s_m - 10.0)
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(s, l)| (front_s_m - s, l))
    }

    fn stall(&self, summary: &EpisodeSummary, poses: &Poses, probe: &Probe) -> Stall {
        let end = poses.steps.back();
        let t_end = end.map_or(0.0, |p| p.time_secs);
        let mut moved: std::collections::BTreeMap<&str, bool> = Default::default();
        for (_, agents) in &poses.near {
            for (id, m) in agents {
                *moved.entry(id.as_str()).or_insert(false) |= *m;
            }
        }
        let near_agents = moved.len();
        let near_moving = moved.values().filter(|m| **m).count();
        let stood_secs = t_end - poses.last_moving_secs.max(poses.spawn_time_secs);
        let ego_view = probe.views.back().and_then(|v| v.ego.as_ref());
        let held_by = end.map_or_else(Vec::new, |p| self.holders(p, probe.views.back()));
        Stall {
            progress_m: summary.progress_m,
            route_length_m: summary.route_length_m,
            stood_secs: round3(stood_secs),
            near_agents,
            near_moving,
            kind: stall_kind(stood_secs, near_agents, near_moving),
            ego_sumo_lane: ego_view.map(|e| e.lane.clone()),
            ego_past_stop_line_m: end
                .and_then(|p| self.stop_line(p.progress_m + self.params.length_m / 2.0))
                .map(|(d, _)| d),
            ego_covers: end.map_or_else(Vec::new, |p| {
                self.covers(&crate::sim::footprint(&p.ego, self.params))
            }),
            held_by,
            driver_waits_for: None,
            driver_waited: Vec::new(),
        }
    }

    /// The agents whose footprint reaches into the ego's path (its width plus 0.5 m either
    /// side) within [`HOLD_LOOK_M`] of its front.
    fn holders(&self, p: &PoseStep, view: Option<&SumoView>) -> Vec<Holder> {
        let line = &self.route.centerline;
        let front_s = p.progress_m + self.params.length_m / 2.0;
        let half = self.params.width_m / 2.0 + 0.5;
        let mut out: Vec<Holder> = p
            .agents
            .iter()
            .filter_map(|a| {
                let pts = a.footprint().corners();
                let mut ahead = f64::INFINITY;
                for c in pts.iter().copied().chain([a.center]) {
                    let f = line.project_window(c, front_s - 5.0, front_s + HOLD_LOOK_M + 5.0);
                    let d = f.s_m - front_s;
                    if f.d_m.abs() <= half && (-1.0..=HOLD_LOOK_M).contains(&d) {
                        ahead = ahead.min(d);
                    }
                }
                if !ahead.is_finite() {
                    return None;
                }
                let v = view.and_then(|v| v.vehicles.iter().find(|o| o.id == a.id));
                let person = view.and_then(|v| v.persons.iter().find(|o| o.id == a.id));
                Some(Holder {
                    id: a.id.clone(),
                    class: a.class,
                    ahead_m: round3(ahead.max(0.0)),
                    speed_mps: round3(a.speed_mps),
                    sumo_lane: v
                        .map(|o| o.lane.clone())
                        .or_else(|| person.map(|o| o.lane.clone())),
                    waiting_secs: v
                        .map(|o| round3(o.waiting_secs))
                        .or_else(|| person.map(|o| round3(o.waiting_secs))),
                    leader: v.and_then(|o| o.leader.as_ref().map(|(id, _)| id.clone())),
                    waits_for_ego: v.is_some_and(|o| {
                        o.leader.as_ref().is_some_and(|(id, _)| id == EGO_ID)
                            || o.junction_foes.iter().any(|f| f == EGO_ID)
                    }),
                })
            })
            .collect();
        out.sort_by(|a, b| a.ahead_m.total_cmp(&b.ahead_m).then(a.id.cmp(&b.id)));
        out
    }

    fn contact(
        &self,
        summary: &EpisodeSummary,
        with: &str,
        at_fault: Option<bool>,
        poses: &Poses,
        probe: &Probe,
    ) -> (Contact, Vec<FrameSketch>) {
        let info = summary.collision.as_ref();
        let contact_t = poses.steps.back().map_or(0.0, |s| s.time_secs);
        let view_at = |t: f64| probe.views.iter().find(|v| (v.time_secs - t).abs() < 1e-6);
        let mut steps = Vec::new();
        let mut frames = Vec::new();
        let first_front = poses.steps.front().map(|p| {
            p.ego.position()
                + crate::geom::heading_vec(p.ego.heading_rad) * (self.params.length_m / 2.0)
        });
        for p in &poses.steps {
            let before = contact_t - p.time_secs;
            let other = p.agents.iter().find(|a| a.id == with);
            let ego_box = crate::sim::footprint(&p.ego, self.params);
            let front = p.ego.position()
                + crate::geom::heading_vec(p.ego.heading_rad) * (self.params.length_m / 2.0);
            let front_s = p.progress_m + self.params.length_m / 2.0;
            let view = view_at(p.time_secs);
            let ego_view = view.and_then(|v| v.ego.as_ref());
            let sumo_front = ego_view.map(|e| v2(e.front_x_m, e.front_y_m));
            let other_vehicle = view.and_then(|v| v.vehicles.iter().find(|o| o.id == with));
            let other_person = view.and_then(|v| v.persons.iter().find(|o| o.id == with));
            let ego_lane = ego_view.map(|e| e.lane.clone());
            let ego_lat = ego_lane.as_deref().and_then(|l| self.lateral(l, front));
            let (ego_lateral, ego_lane_width) = (ego_lat.map(|x| x.0), ego_lat.map(|x| x.1));
            steps.push(StepFacts {
                before_contact_secs: round3(before),
                ego_speed_mps: p.ego.speed_mps,
                other_speed_mps: other.map(|a| a.speed_mps),
                ego_route_lane: self.route_lane_at(front_s).to_owned(),
                ego_sumo_lane_match: ego_lane.as_deref().map(|l| self.lane_match(l)),
                ego_sumo_lane: ego_lane.clone(),
                ego_sumo_lane_pos_m: ego_view.map(|e| e.lane_pos_m),
                ego_sumo_offset_m: sumo_front.map(|f| (f - front).norm()),
                ego_lateral_m: ego_lateral,
                ego_sumo_lateral_m: ego_view.map(|e| e.lateral_m),
                ego_over_lane_edge_m: ego_lateral
                    .zip(ego_lane_width)
                    .map(|(d, w)| d.abs() + self.params.width_m / 2.0 - w / 2.0),
                ego_travel_m: first_front.map_or(0.0, |f0| {
                    (front - f0).dot(&crate::geom::heading_vec(p.ego.heading_rad))
                }),
                ego_covers: self.covers(&ego_box),
                ego_past_stop_line_m: self.stop_line(front_s).map(|(d, _)| d),
                other_lane: other_vehicle
                    .map(|o| o.lane.clone())
                    .or_else(|| other_person.map(|o| o.lane.clone())),
                other_over_lane_edge_m: other_vehicle.zip(other).and_then(|(o, a)| {
                    let a_front =
                        a.center + crate::geom::heading_vec(a.heading_rad) * (a.length_m / 2.0);
                    let (d, w) = self.lateral(&o.lane, a_front)?;
                    Some(d.abs() + a.width_m / 2.0 - w / 2.0)
                }),
                other_leader: other_vehicle.and_then(|o| o.leader.clone()),
                ego_is_others_leader: other_vehicle
                    .and_then(|o| o.leader.as_ref())
                    .is_some_and(|(id, _)| id == EGO_ID),
                ego_is_others_junction_foe: other_vehicle
                    .is_some_and(|o| o.junction_foes.iter().any(|f| f == EGO_ID)),
                other_is_egos_junction_foe: ego_view
                    .is_some_and(|e| e.junction_foes.iter().any(|f| f == with)),
                egos_lane_is_crossing_foe: other_person.and_then(|o| {
                    let foes = o.lane_internal_foes.as_ref()?;
                    Some(ego_lane.as_ref().is_some_and(|l| foes.contains(l)))
                }),
            });
            frames.push(FrameSketch {
                before_contact_secs: before,
                ego: ego_box,
                sumo_front,
                other: other.map(Agent::footprint),
                agents: p
                    .agents
                    .iter()
                    .filter(|a| a.id != with)
                    .map(Agent::footprint)
                    .collect(),
            });
        }
        let class = info.map_or(AgentClass::Car, |c| c.class);
        let other_age_secs = poses
            .first_seen
            .get(with)
            .map(|t0| round3(contact_t - t0.max(poses.spawn_time_secs)));
        let cause = classify(
            &steps,
            class,
            at_fault,
            contact_t - poses.spawn_time_secs,
            poses
                .first_seen
                .get(with)
                .map(|t0| contact_t - t0)
                .filter(|_| {
                    poses
                        .first_seen
                        .get(with)
                        .is_some_and(|t0| *t0 > poses.spawn_time_secs + 1e-9)
                }),
        );
        let stop_line = poses.steps.back().and_then(|p| {
            let (_, l) = self.stop_line(p.progress_m + self.params.length_m / 2.0)?;
            let lane = self.map.lane(l.lane);
            Some(StopLineFacts {
                lane: lane.sumo_id.clone(),
                kind: format!("{:?}", l.kind).to_lowercase(),
                junction: self
                    .map
                    .edge(lane.edge)
                    .to
                    .map(|j| self.map.junctions[j.idx()].sumo_id.clone()),
            })
        });
        let contact = Contact {
            with: with.to_owned(),
            class,
            side: info.map_or("?", |c| c.side).to_owned(),
            time_secs: round3(contact_t - poses.spawn_time_secs),
            ego_speed_mps: info.map_or(0.0, |c| c.ego_speed_mps),
            other_speed_mps: info.map_or(0.0, |c| c.other_speed_mps),
            at_fault,
            other_age_secs,
            cause,
            stop_line,
            steps,
        };
        (contact, frames)
    }
}

/// A timeout's kind: moving in its last 5 s, else whether half of the agents near it moved.
fn stall_kind(stood_secs: f64, near_agents: usize, near_moving: usize) -> StallKind {
    if stood_secs < 5.0 {
        StallKind::Slow
    } else if near_agents > 0 && 2 * near_moving >= near_agents {
        StallKind::NoGap
    } else {
        StallKind::Jam
    }
}

fn round3(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

/// The cause from the window's facts, first rule that holds:
/// 1. the ego at fault; 2. contact within a second of the spawn; 3. the other inserted within a
///    second of contact; 4. SUMO's ego off the route or 1.5 m off ours in any step;
/// 5. a vehicle: whether it ever listed the ego as leader or junction foe;
/// 6. a pedestrian on a junction's lane: whether the ego's lane was ever among its foes.
fn classify(
    steps: &[StepFacts],
    class: AgentClass,
    at_fault: Option<bool>,
    since_spawn_secs: f64,
    inserted_secs_before: Option<f64>,
) -> Cause {
    if at_fault == Some(true) {
        return Cause::EgoAtFault;
    }
    if since_spawn_secs < INSERTED_SECS {
        return Cause::SpawnedIntoIt;
    }
    if inserted_secs_before.is_some_and(|s| s < INSERTED_SECS) {
        return Cause::InsertedOntoEgo;
    }
    let last = steps.last();
    if last.is_some_and(|s| s.ego_speed_mps < 0.1 && s.ego_travel_m < -0.05) {
        return Cause::EgoRolledBack;
    }
    let misplaced = steps.iter().any(|s| {
        s.ego_sumo_lane_match == Some(LaneMatch::OffRoute)
            || s.ego_sumo_offset_m.is_some_and(|d| d > MISPLACED_M)
    });
    if misplaced {
        return Cause::SumoHeldEgoElsewhere;
    }
    match class {
        AgentClass::Pedestrian => {
            if steps
                .iter()
                .any(|s| s.egos_lane_is_crossing_foe == Some(true))
            {
                Cause::PedestrianWarned
            } else {
                Cause::PedestrianNotWarned
            }
        }
        AgentClass::Static => Cause::Other,
        _ => {
            let seen = steps
                .iter()
                .any(|s| s.ego_is_others_leader || s.ego_is_others_junction_foe);
            let beside = last.is_some_and(|s| {
                s.other_lane.is_some()
                    && s.other_lane != s.ego_sumo_lane
                    && !s.ego_is_others_leader
                    && (s.ego_over_lane_edge_m.is_some_and(|m| m > 0.0)
                        || s.other_over_lane_edge_m.is_some_and(|m| m > 0.0))
            });
            if steps.iter().all(|s| s.other_lane.is_none()) {
                Cause::Other
            } else if beside {
                Cause::NeighbourLaneOverlap
            } else if seen {
                Cause::VehicleSawEgo
            } else {
                Cause::VehicleDidNotSeeEgo
            }
        }
    }
}

impl Explanation {
    /// The explanation as text: a headline, the cause, then one line per half second.
    pub fn text(&self) -> String {
        let mut out = format!(
            "{} init {} seed {} driver {}: {}\n",
            self.scenario, self.init, self.seed, self.driver, self.outcome
        );
        if let Some(e) = &self.probe_error {
            out.push_str(&format!("  SUMO could not be probed: {e}\n"));
        }
        if let Some(e) = &self.error {
            out.push_str(&format!("  the episode failed: {e}\n"));
        }
        if let Some(st) = &self.stall {
            out.push_str(&format!(
                "  the ego got {:.0} of {:.0} m; it stood the last {:.1} s{}{}{}\n  within 30 m in the last 30 s: {} agents, {} of them moving: {}\n",
                st.progress_m,
                st.route_length_m,
                st.stood_secs,
                st.ego_sumo_lane
                    .as_ref()
                    .map_or_else(String::new, |l| format!(", SUMO holding it on {l}")),
                st.ego_past_stop_line_m.map_or_else(String::new, |d| if d >= 0.0 {
                    format!(", its front {d:.2} m past the stop line")
                } else {
                    format!(", its front {:.2} m before the stop line", -d)
                }),
                if st.ego_covers.is_empty() {
                    String::new()
                } else {
                    format!(", covering {}", st.ego_covers.join(", "))
                },
                st.near_agents,
                st.near_moving,
                st.kind.label()
            ));
            if let Some(w) = &st.driver_waits_for {
                out.push_str(&format!("  the driver waits for {w}\n"));
            }
            if !st.driver_waited.is_empty() {
                let parts: Vec<String> = st
                    .driver_waited
                    .iter()
                    .map(|(w, t)| format!("{t:.1} s for {w}"))
                    .collect();
                out.push_str(&format!(
                    "  standing, the driver waited {}\n",
                    parts.join(", ")
                ));
            }
            for h in &st.held_by {
                out.push_str(&format!(
                    "  in its path {:.1} m ahead: {} ({}) at {:.1} m/s{}{}{}{}\n",
                    h.ahead_m,
                    h.id,
                    h.class.as_str(),
                    h.speed_mps,
                    h.sumo_lane
                        .as_ref()
                        .map_or_else(String::new, |l| format!(" on {l}")),
                    h.waiting_secs
                        .map_or_else(String::new, |w| format!(", waiting {w:.1} s")),
                    h.leader
                        .as_ref()
                        .map_or_else(String::new, |l| format!(", behind {l}")),
                    if h.waits_for_ego {
                        ", and SUMO has it wait for the ego"
                    } else {
                        ""
                    },
                ));
            }
        }
        let Some(c) = &self.contact else {
            if self.stall.is_none() {
                out.push_str("  no collision: nothing to explain\n");
            }
            return out;
        };
        let fault = match c.at_fault {
            Some(true) => "ego at fault",
            Some(false) => "ego not at fault",
            None => "fault unknown",
        };
        out.push_str(&format!(
            "  contact with {} ({}, {}) at {:.2} s after the spawn: ego {:.2} m/s, other {:.2} m/s, {fault}; the other had been in the simulation {}\n",
            c.with,
            c.class.as_str(),
            c.side,
            c.time_secs,
            c.ego_speed_mps,
            c.other_speed_mps,
            c.other_age_secs
                .map_or_else(|| "?".to_owned(), |a| format!("{a:.2} s"))
        ));
        out.push_str(&format!(
            "  cause: {} ({})\n",
            c.cause.label(),
            c.cause.group()
        ));
        if let Some(l) = &c.stop_line {
            out.push_str(&format!(
                "  the route's stop line: {} line of lane {}{}\n",
                l.kind,
                l.lane,
                l.junction
                    .as_ref()
                    .map_or_else(String::new, |j| format!(" (junction {j})"))
            ));
        }
        let n = c.steps.len();
        for (i, s) in c.steps.iter().enumerate() {
            // Every half second, and the contact step.
            let ticks = (s.before_contact_secs / 0.5).round();
            if i + 1 != n && ((s.before_contact_secs - ticks * 0.5).abs() > 1e-6) {
                continue;
            }
            out.push_str(&format!(
                "  t-{:.2} s: {}\n",
                s.before_contact_secs,
                s.line()
            ));
        }
        out
    }
}

impl StepFacts {
    fn line(&self) -> String {
        let mut parts = vec![format!(
            "ego {:.2} m/s on route lane {}",
            self.ego_speed_mps, self.ego_route_lane
        )];
        match (&self.ego_sumo_lane, self.ego_sumo_lane_match) {
            (Some(l), Some(m)) => parts.push(format!(
                "SUMO holds it on {l} ({}) at {:.1} m, front {:.2} m from ours",
                match m {
                    LaneMatch::RouteLane => "the route's lane",
                    LaneMatch::RouteEdge => "a lane of a route edge",
                    LaneMatch::OffRoute => "off the route",
                },
                self.ego_sumo_lane_pos_m.unwrap_or(f64::NAN),
                self.ego_sumo_offset_m.unwrap_or(f64::NAN)
            )),
            _ => parts.push("SUMO holds no ego".to_owned()),
        }
        if let Some(m) = self.ego_over_lane_edge_m
            && m > 0.0
        {
            parts.push(format!(
                "its footprint {m:.2} m over the lane's edge ({:+.2} m off the centre; SUMO: {:+.2} m)",
                self.ego_lateral_m.unwrap_or(f64::NAN),
                self.ego_sumo_lateral_m.unwrap_or(f64::NAN)
            ));
        }
        if self.ego_travel_m.abs() >= 0.01 {
            parts.push(format!(
                "front moved {:+.2} m since the window began",
                self.ego_travel_m
            ));
        }
        if !self.ego_covers.is_empty() {
            parts.push(format!("covers {}", self.ego_covers.join(", ")));
        }
        if let Some(d) = self.ego_past_stop_line_m {
            parts.push(if d >= 0.0 {
                format!("front {d:.2} m past the stop line")
            } else {
                format!("front {:.2} m before the stop line", -d)
            });
        }
        match (&self.other_lane, self.other_speed_mps) {
            (Some(l), v) => parts.push(format!(
                "other on {l}{}",
                v.map_or_else(String::new, |v| format!(" at {v:.2} m/s"))
            )),
            (None, Some(v)) => parts.push(format!("other at {v:.2} m/s, not probed")),
            (None, None) => parts.push("other not within reach".to_owned()),
        }
        if let Some(m) = self.other_over_lane_edge_m
            && m > 0.0
        {
            parts.push(format!("the other {m:.2} m over its lane's edge"));
        }
        if let Some((id, gap)) = &self.other_leader {
            parts.push(format!("its leader {id} at {gap:.1} m"));
        }
        if self.ego_is_others_junction_foe {
            parts.push("the ego is its junction foe".to_owned());
        }
        if self.other_is_egos_junction_foe {
            parts.push("it is the ego's junction foe".to_owned());
        }
        if let Some(f) = self.egos_lane_is_crossing_foe {
            parts.push(if f {
                "its lane holds the ego's lane as a foe".to_owned()
            } else {
                "its lane does not hold the ego's lane as a foe".to_owned()
            });
        }
        parts.join("; ")
    }
}

/// Writes `explain.txt`, `explain.json` and `explain.png` (the ego's and the other's footprints
/// over the net at up to four moments of the window) into `dir`.
pub fn write(e: &Explanation, map: &Map, dir: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    crate::fsutil::write_atomic(&dir.join("explain.txt"), e.text().as_bytes())?;
    let json = serde_json::to_string_pretty(e).map_err(std::io::Error::other)?;
    crate::fsutil::write_atomic(&dir.join("explain.json"), json.as_bytes())?;
    if e.contact.is_some() && !e.frames.is_empty() {
        sketch(e, map, &dir.join("explain.png"))?;
    }
    Ok(())
}

const GREY: [u8; 3] = [190, 190, 190];
const WALK: [u8; 3] = [236, 222, 196];
const CROSSING: [u8; 3] = [120, 170, 230];
const EGO: [u8; 3] = [30, 60, 200];
const OTHER: [u8; 3] = [220, 40, 40];
const AGENT: [u8; 3] = [90, 90, 90];
const SUMO_FRONT: [u8; 3] = [250, 150, 0];

fn sketch(e: &Explanation, map: &Map, path: &Path) -> std::io::Result<()> {
    let last = e.frames.last().expect("frames");
    let center = match &last.other {
        Some(o) => (last.ego.center + o.center) / 2.0,
        None => last.ego.center,
    };
    let half_m = 20.0;
    let near = |p: &Polygon| {
        p.max.x >= center.x - half_m
            && p.min.x <= center.x + half_m
            && p.max.y >= center.y - half_m
            && p.min.y <= center.y + half_m
    };
    let pts = |p: &[Vec2]| p.iter().map(|q| (q.x, q.y)).collect::<Vec<_>>();
    let fill = |points: Vec<(f64, f64)>, color| crate::plot::Shape {
        points,
        color,
        outline_px: None,
    };
    let mut net = Vec::new();
    for j in &map.junctions {
        if let Some(s) = &j.shape
            && near(s)
        {
            net.push(fill(pts(&s.points), GREY));
        }
    }
    for l in &map.lanes {
        let function = map.edge(l.edge).function;
        let (poly, color) = match function {
            EdgeFunction::Normal | EdgeFunction::Internal if l.for_vehicles => {
                (l.shape.buffer(l.width_m), GREY)
            }
            EdgeFunction::Crossing => (l.shape.buffer(l.width_m), CROSSING),
            EdgeFunction::WalkingArea if l.shape.points.len() >= 3 => {
                (Polygon::new(l.shape.points.clone()), WALK)
            }
            _ => continue,
        };
        if near(&poly) {
            net.push(fill(pts(&poly.points), color));
        }
    }
    // Up to four moments: the window's start, 1 s and 0.5 s before, the contact.
    let wanted = [2.0, 1.0, 0.5, 0.0];
    let mut chosen: Vec<&FrameSketch> = Vec::new();
    for w in wanted {
        if let Some(f) = e
            .frames
            .iter()
            .min_by(|a, b| {
                (a.before_contact_secs - w)
                    .abs()
                    .total_cmp(&(b.before_contact_secs - w).abs())
            })
            .filter(|f| (f.before_contact_secs - w).abs() < 0.3)
            && !chosen.iter().any(|c| std::ptr::eq(*c, f))
        {
            chosen.push(f);
        }
    }
    let panels: Vec<crate::plot::Panel> = chosen
        .iter()
        .map(|f| {
            let mut shapes = net.clone();
            for a in &f.agents {
                shapes.push(fill(pts(&a.corners()), AGENT));
            }
            if let Some(o) = &f.other {
                shapes.push(fill(pts(&o.corners()), OTHER));
            }
            shapes.push(fill(pts(&f.ego.corners()), EGO));
            if let Some(s) = f.sumo_front {
                let d = 0.5;
                shapes.push(fill(
                    vec![
                        (s.x - d, s.y - d),
                        (s.x + d, s.y - d),
                        (s.x + d, s.y + d),
                        (s.x - d, s.y + d),
                    ],
                    SUMO_FRONT,
                ));
            }
            crate::plot::Panel {
                title: format!("t-{:.1} s", f.before_contact_secs),
                center: (center.x, center.y),
                half_m,
                shapes,
            }
        })
        .collect();
    let title = match &e.contact {
        Some(c) => format!(
            "{} init {}: {} with {} ({}): {}",
            e.scenario,
            e.init,
            e.outcome,
            c.with,
            c.class.as_str(),
            c.cause.label()
        ),
        None => format!("{} init {}", e.scenario, e.init),
    };
    crate::plot::sketch_png(
        path,
        &title,
        &panels,
        &[
            ("ego", EGO),
            ("other", OTHER),
            ("SUMO's ego front", SUMO_FRONT),
            ("crossing", CROSSING),
            ("walking area", WALK),
            ("agents", AGENT),
        ],
    )
}

/// The table of timeouts over explained episodes: (kind, count), every kind listed.
pub fn stall_counts(explained: &[Explanation]) -> Vec<(StallKind, usize)> {
    StallKind::ALL
        .iter()
        .map(|k| {
            (
                *k,
                explained
                    .iter()
                    .filter(|e| e.stall.as_ref().is_some_and(|s| s.kind == *k))
                    .count(),
            )
        })
        .collect()
}

/// The table of causes over explained episodes: (cause, count), every cause listed.
pub fn cause_counts(explained: &[Explanation]) -> Vec<(Cause, usize)> {
    Cause::ALL
        .iter()
        .map(|c| {
            (
                *c,
                explained
                    .iter()
                    .filter(|e| e.contact.as_ref().is_some_and(|k| k.cause == *c))
                    .count(),
            )
        })
        .collect()
}

/// What `explain --eval` replays: every collision and timeout an evaluation folder recorded (or,
/// with `not_at_fault`, only the collisions the ego was not at fault for).
#[derive(Debug, Clone)]
pub struct EvalReplay<'a> {
    pub eval_dir: &'a Path,
    /// One folder per episode goes here, and `causes.md`.
    pub out: &'a Path,
    pub not_at_fault: bool,
    pub window_secs: f64,
    /// The command line that `causes.md` names.
    pub command: String,
}

#[derive(Debug, thiserror::Error)]
pub enum ExplainError {
    #[error("reading {path} (is it an eval folder?): {source}")]
    Read {
        path: std::path::PathBuf,
        source: std::io::Error,
    },
    #[error("{path} line {line}: {cause}")]
    Record {
        path: std::path::PathBuf,
        line: usize,
        cause: String,
    },
    #[error("{0}")]
    Scenario(String),
    #[error(transparent)]
    Run(#[from] RunError),
    #[error("writing {path}: {source}")]
    Write {
        path: std::path::PathBuf,
        source: std::io::Error,
    },
}

/// `explain --eval`: replays each recorded collision and timeout of `replay.eval_dir` in scenario
/// and init order, writes each one's explanation and `causes.md` (the causes counted, the
/// timeouts by kind, and one row per episode with whether the replay's trace is the record's),
/// and returns `causes.md`'s text. `each(done, total, name)` hears each episode before it runs.
pub fn explain_eval(
    rt: &crate::runtime::Runtime,
    root: &Path,
    replay: &EvalReplay<'_>,
    driver: &mut dyn Driver,
    vehicle: &mut dyn VehicleModel,
    each: &mut dyn FnMut(usize, usize, &str),
) -> Result<String, ExplainError> {
    let jsonl = replay.eval_dir.join("episodes.jsonl");
    let text = std::fs::read_to_string(&jsonl).map_err(|source| ExplainError::Read {
        path: jsonl.clone(),
        source,
    })?;
    let mut records = Vec::new();
    for (i, line) in text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
    {
        let r: crate::eval::EpisodeRecord =
            serde_json::from_str(line).map_err(|e| ExplainError::Record {
                path: jsonl.clone(),
                line: i + 1,
                cause: e.to_string(),
            })?;
        let timeout = r.metrics.outcome == crate::sim::OutcomeKind::Timeout;
        let collision =
            r.metrics.collision && !(replay.not_at_fault && r.metrics.at_fault == Some(true));
        if collision || (timeout && !replay.not_at_fault) {
            records.push(r);
        }
    }
    records.sort_by(|a, b| (&a.scenario, a.init).cmp(&(&b.scenario, b.init)));
    let mut explained = Vec::new();
    let mut lines = Vec::new();
    for (done, r) in records.iter().enumerate() {
        each(
            done,
            records.len(),
            &format!("{} init {}", r.scenario, r.init),
        );
        let (s, _) = crate::scenario::Scenario::resolve(&r.scenario)
            .map_err(|e| ExplainError::Scenario(e.to_string()))?;
        let loaded = LoadedScenario::load(root, s)?;
        let e = explain_episode(
            rt,
            &loaded,
            r.init,
            Some(r.seed),
            driver,
            vehicle,
            replay.window_secs,
        )?;
        let dir = replay.out.join(format!("{}-init{}", e.scenario, e.init));
        write(&e, &loaded.map, &dir).map_err(|source| ExplainError::Write {
            path: dir.clone(),
            source,
        })?;
        let same = e.trace_sha256 == r.trace_sha256;
        let cause = match (&e.contact, &e.stall) {
            (Some(c), _) => c.cause.label(),
            (None, Some(s)) => s.kind.label(),
            (None, None) => "neither a collision nor a timeout in the replay",
        };
        lines.push(format!(
            "| {} | {} | {} | {} | {} | {} |",
            e.scenario,
            e.init,
            e.contact.as_ref().map_or_else(
                || format!("- ({})", e.outcome),
                |c| format!("{} ({})", c.with, c.class.as_str())
            ),
            match r.metrics.at_fault {
                Some(true) => "yes",
                Some(false) => "no",
                None => "-",
            },
            cause,
            if same { "yes" } else { "no" }
        ));
        explained.push(e);
    }
    let mut md = format!(
        "# Collisions and timeouts of {} explained\n\nCommand: `flowsim {}`\n\n| cause | class | collisions |\n|---|---|---|\n",
        replay.eval_dir.display(),
        replay.command
    );
    for (c, n) in cause_counts(&explained) {
        md.push_str(&format!("| {} | {} | {n} |\n", c.label(), c.group()));
    }
    md.push_str("\n| timeout | episodes |\n|---|---|\n");
    for (k, n) in stall_counts(&explained) {
        md.push_str(&format!("| {} | {n} |\n", k.label()));
    }
    md.push_str(&format!(
        "\n| scenario | init | with | at fault | cause | replay = record |\n|---|---|---|---|---|---|\n{}\n",
        lines.join("\n")
    ));
    let causes = replay.out.join("causes.md");
    std::fs::create_dir_all(replay.out)
        .and_then(|()| crate::fsutil::write_atomic(&causes, md.as_bytes()))
        .map_err(|source| ExplainError::Write {
            path: causes.clone(),
            source,
        })?;
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn step(before: f64) -> StepFacts {
        StepFacts {
            before_contact_secs: before,
            ego_speed_mps: 0.0,
            other_speed_mps: Some(3.0),
            ego_route_lane: "a_0".into(),
            ego_sumo_lane: Some("a_0".into()),
            ego_sumo_lane_match: Some(LaneMatch::RouteLane),
            ego_sumo_lane_pos_m: Some(10.0),
            ego_sumo_offset_m: Some(0.1),
            ego_lateral_m: Some(0.1),
            ego_sumo_lateral_m: Some(0.0),
            ego_over_lane_edge_m: Some(-0.5),
            ego_travel_m: 0.0,
            ego_covers: Vec::new(),
            ego_past_stop_line_m: None,
            other_lane: Some("b_0".into()),
            other_over_lane_edge_m: Some(-0.4),
            other_leader: None,
            ego_is_others_leader: false,
            ego_is_others_junction_foe: false,
            other_is_egos_junction_foe: false,
            egos_lane_is_crossing_foe: None,
        }
    }

    #[test]
    fn causes_follow_the_rules_in_order() {
        let plain = vec![step(0.05), step(0.0)];
        let car = AgentClass::Car;
        assert_eq!(
            classify(&plain, car, Some(true), 30.0, None),
            Cause::EgoAtFault
        );
        assert_eq!(
            classify(&plain, car, Some(false), 0.3, None),
            Cause::SpawnedIntoIt
        );
        assert_eq!(
            classify(&plain, car, Some(false), 30.0, Some(0.4)),
            Cause::InsertedOntoEgo
        );
        assert_eq!(
            classify(&plain, car, Some(false), 30.0, Some(5.0)),
            Cause::VehicleDidNotSeeEgo
        );
        let mut seen = plain.clone();
        seen[0].ego_is_others_leader = true;
        assert_eq!(
            classify(&seen, car, Some(false), 30.0, None),
            Cause::VehicleSawEgo
        );
        let mut off = seen.clone();
        off[1].ego_sumo_lane_match = Some(LaneMatch::OffRoute);
        assert_eq!(
            classify(&off, car, Some(false), 30.0, None),
            Cause::SumoHeldEgoElsewhere
        );
        let mut far = seen.clone();
        far[0].ego_sumo_offset_m = Some(2.0);
        assert_eq!(
            classify(&far, car, Some(false), 30.0, None),
            Cause::SumoHeldEgoElsewhere
        );
        let mut beside = plain.clone();
        beside[1].other_over_lane_edge_m = Some(0.3);
        assert_eq!(
            classify(&beside, car, Some(false), 30.0, None),
            Cause::NeighbourLaneOverlap
        );
        let mut back = seen.clone();
        back[1].ego_travel_m = -0.5;
        assert_eq!(
            classify(&back, car, Some(false), 30.0, None),
            Cause::EgoRolledBack
        );
        let mut ped = plain.clone();
        ped[1].egos_lane_is_crossing_foe = Some(false);
        let walker = AgentClass::Pedestrian;
        assert_eq!(
            classify(&ped, walker, Some(false), 30.0, None),
            Cause::PedestrianNotWarned
        );
        ped[0].egos_lane_is_crossing_foe = Some(true);
        assert_eq!(
            classify(&ped, walker, Some(false), 30.0, None),
            Cause::PedestrianWarned
        );
        for c in Cause::ALL {
            assert!(!c.label().is_empty() && !c.group().is_empty());
        }
    }

    #[test]
    fn a_timeout_is_slow_no_gap_or_a_jam_by_what_moved_around_the_ego() {
        assert_eq!(stall_kind(2.0, 10, 0), StallKind::Slow);
        assert_eq!(stall_kind(120.0, 10, 5), StallKind::NoGap);
        assert_eq!(stall_kind(120.0, 10, 4), StallKind::Jam);
        assert_eq!(stall_kind(120.0, 0, 0), StallKind::Jam);
    }
}
