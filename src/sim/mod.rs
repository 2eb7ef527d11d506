//! The closed loop. One 50 ms step: the driver plans 64 controls from the observation, the ego
//! executes the first one through the vehicle model, the traffic backend moves the ego there and
//! advances everyone else, and the outcome checks run. State is passed in explicitly; observers
//! (metrics, recorders, the rerun logger) are told about each step and never called back into.
pub mod route;
pub mod runner;

use sha2::{Digest, Sha256};

use crate::geom::{OrientedBox, Vec2, heading_vec};
use crate::map::{DrivableArea, DrivableLevels, Map};
use crate::protocol::DT_SECS;
use crate::scenario::{InitialCondition, Scenario};
use crate::traffic::{EgoPlacement, TrafficBackend, TrafficFrame};
use crate::vehicle::{Control, EgoState, VehicleModel, VehicleParams};
pub use route::EgoRoute;

/// The episode succeeds when the ego's centre is this close to the end of its route.
pub const SUCCESS_MARGIN_M: f64 = 3.0;
/// Longest extra wait for free space at the spawn point after the spawn time.
pub const SPAWN_WAIT_SECS: f64 = 20.0;

/// What a driver sees each step.
#[derive(Debug)]
pub struct Observation<'a> {
    pub step: u64,
    pub time_secs: f64,
    pub ego: &'a EgoState,
    pub params: &'a VehicleParams,
    pub traffic: &'a TrafficFrame,
    pub route: &'a EgoRoute,
    pub progress_m: f64,
    pub map: &'a Map,
    /// What counts as on the road for DAC (drivers may keep their predicted footprint in it).
    pub drivable: &'a DrivableArea,
}

/// 64 future controls; the first is executed.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub controls: Vec<Control>,
    /// The raster a learned planner planned from, for observers to log (rerun shows what the
    /// planner saw, not a second render).
    pub raster: Option<std::sync::Arc<crate::bev::Bev>>,
    /// The control the driver meant, where `controls[0]` carries exploration noise on top of it
    /// (data collection records this one as the action).
    pub intended: Option<Control>,
}

impl Plan {
    pub fn new(controls: Vec<Control>) -> Self {
        Self {
            controls,
            raster: None,
            intended: None,
        }
    }
}

#[derive(Debug, thiserror::Error)]
#[error("driver {driver}: {cause}")]
pub struct DriverError {
    pub driver: String,
    pub cause: String,
}

/// What a driver learns when an episode starts, before its first plan.
#[derive(Debug, Clone, Copy)]
pub struct EpisodeStart<'a> {
    pub map: &'a Map,
    pub route: &'a EgoRoute,
    pub params: &'a VehicleParams,
}

/// Anything that turns an observation into a plan of 64 x (a, kappa).
pub trait Driver {
    fn name(&self) -> &str;
    /// A new episode starts: forget the last one, prepare for this map and route. An error
    /// ends the episode as `error` before any step.
    fn begin_episode(&mut self, start: &EpisodeStart<'_>) -> Result<(), DriverError>;
    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError>;
    /// A failure outside the episode that ended it (the planner server is gone): the episode's
    /// result says nothing about the driver, so it must not be recorded.
    fn broken(&self) -> Option<&str> {
        None
    }
    /// While the ego stands after the last plan: what the driver says holds it (a red light, a
    /// gap it waits for and whom it waits on), for `explain`. A learned driver cannot say.
    fn waiting_for(&self) -> Option<WaitFor> {
        None
    }
}

/// What a standing driver waits for ([`Driver::waiting_for`]): the kind of hold, and whom or
/// what it names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum WaitFor {
    Leader,
    RedLight,
    YellowLight,
    StopSign,
    /// A gap at a link that `who` crosses: on a permissive green, or at a link in `link_state`.
    Gap {
        who: String,
        permissive: bool,
        link_state: crate::map::LinkState,
    },
    RoomBeyondJunction,
    /// A gap on `lane`, to change onto it.
    LaneGap {
        lane: String,
    },
    StandingBeside,
}

impl WaitFor {
    /// Its words without the agent it names, which the waits of an episode add up under: every
    /// agent's gap of one kind is one wait.
    pub fn without_agent(&self) -> String {
        match self {
            WaitFor::Gap {
                permissive: true, ..
            } => "a gap (permissive green)".to_owned(),
            WaitFor::Gap { link_state, .. } => format!("a gap ({link_state:?} link)"),
            other => other.to_string(),
        }
    }
}

impl std::fmt::Display for WaitFor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            WaitFor::Leader => f.write_str("the vehicle ahead in its lane"),
            WaitFor::RedLight => f.write_str("a red light"),
            WaitFor::YellowLight => f.write_str("a yellow light"),
            WaitFor::StopSign => f.write_str("a stop sign"),
            WaitFor::Gap {
                who,
                permissive: true,
                ..
            } => write!(f, "a gap: {who} crosses its path (permissive green)"),
            WaitFor::Gap {
                who, link_state, ..
            } => {
                write!(f, "a gap: {who} crosses its path ({link_state:?} link)")
            }
            WaitFor::RoomBeyondJunction => f.write_str(
                "room beyond the junction: the queue there would leave it standing inside",
            ),
            WaitFor::LaneGap { lane } => write!(f, "a gap on lane {lane}"),
            WaitFor::StandingBeside => {
                f.write_str("room to pass something standing beside its path")
            }
        }
    }
}

impl<D: Driver + ?Sized> Driver for Box<D> {
    fn name(&self) -> &str {
        (**self).name()
    }
    fn broken(&self) -> Option<&str> {
        (**self).broken()
    }
    fn waiting_for(&self) -> Option<WaitFor> {
        (**self).waiting_for()
    }
    fn begin_episode(&mut self, start: &EpisodeStart<'_>) -> Result<(), DriverError> {
        (**self).begin_episode(start)
    }
    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError> {
        (**self).plan(obs)
    }
}

#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Outcome {
    Success,
    /// The ego's centre left the route's lanes: where, how far past their edges (the route's
    /// margin included), and how far along the route it had come.
    OutOfRoute {
        x_m: f64,
        y_m: f64,
        beyond_m: f64,
        progress_m: f64,
    },
    Timeout,
    Collision {
        with: String,
    },
    Error {
        cause: String,
    },
}

/// An [`Outcome`] without its details: what shards, tables and counts are keyed by.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
// Alphabetical, so that maps keyed by it sort as their JSON keys do.
pub enum OutcomeKind {
    Collision,
    /// The episode's process died (SUMO crashed inside libsumo): recorded by the process that
    /// started it ([`crate::traffic::crash`]); the loop itself never ends so.
    Crash,
    Error,
    OutOfRoute,
    Success,
    Timeout,
}

impl OutcomeKind {
    pub fn label(self) -> &'static str {
        match self {
            OutcomeKind::Success => "success",
            OutcomeKind::OutOfRoute => "out_of_route",
            OutcomeKind::Timeout => "timeout",
            OutcomeKind::Collision => "collision",
            OutcomeKind::Crash => "crash",
            OutcomeKind::Error => "error",
        }
    }
}

impl std::fmt::Display for OutcomeKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}

impl Outcome {
    /// Where an out-of-route episode left its route, in words; `None` for other outcomes.
    pub fn left_route_at(&self) -> Option<String> {
        match self {
            Outcome::OutOfRoute {
                x_m,
                y_m,
                beyond_m,
                progress_m,
            } => Some(format!(
                "left the route at ({x_m:.1}, {y_m:.1}), {beyond_m:.2} m past its lanes' margin, {progress_m:.0} m along"
            )),
            _ => None,
        }
    }

    pub fn kind(&self) -> OutcomeKind {
        match self {
            Outcome::Success => OutcomeKind::Success,
            Outcome::OutOfRoute { .. } => OutcomeKind::OutOfRoute,
            Outcome::Timeout => OutcomeKind::Timeout,
            Outcome::Collision { .. } => OutcomeKind::Collision,
            Outcome::Error { .. } => OutcomeKind::Error,
        }
    }

    pub fn label(&self) -> &'static str {
        self.kind().label()
    }
}

/// One step as observers see it.
#[derive(Debug)]
pub struct StepRecord<'a> {
    pub step: u64,
    pub time_secs: f64,
    pub ego: &'a EgoState,
    pub control: Control,
    pub plan: &'a Plan,
    pub traffic: &'a TrafficFrame,
    pub progress_m: f64,
    /// The ego corner farthest outside the drivable area this step, if one is outside.
    pub off_drivable: Option<OffDrivable>,
}

#[derive(Debug, Clone, serde::Serialize)]
pub struct EpisodeSummary {
    pub scenario: String,
    pub init: u32,
    pub seed: u64,
    pub driver: String,
    pub vehicle: String,
    pub outcome: Outcome,
    /// From the ego's spawn to the end.
    pub duration_secs: f64,
    pub steps: u64,
    pub route_length_m: f64,
    /// How far along the route's centreline the ego got.
    pub progress_m: f64,
    /// How the collision happened, if the episode ended in one.
    pub collision: Option<CollisionInfo>,
    /// Collisions SUMO recorded involving the ego (for reference; ours decide the outcome).
    pub sumo_ego_collisions: u64,
    /// SUMO's errors and warnings during the episode (at most [`MAX_SUMO_MESSAGES`], then a
    /// count of the rest).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub sumo_messages: Vec<String>,
    /// SHA-256 over every step's ego state and agents: equal for equal runs.
    pub trace_sha256: String,
    pub max_agents: usize,
}

/// The ego corner farthest outside the drivable area at one step.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct OffDrivable {
    pub step: u64,
    /// The corner outside, world frame.
    pub x_m: f64,
    pub y_m: f64,
    /// How far beyond the nearest vehicle lane's edge (tolerance included) it was.
    pub beyond_lane_m: f64,
    /// Which corner: `front_left`, `rear_left`, `rear_right` or `front_right`.
    pub corner: &'static str,
    pub ego_speed_mps: f64,
    /// The executed curvature, and the route centreline's over the 5 m around the ego, 1/m
    /// (positive left): a corner outside a turn sign-matching them swung wide.
    pub ego_kappa_per_m: f64,
    pub route_kappa_per_m: f64,
}

/// The geometry of a collision, for sorting failures.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CollisionInfo {
    pub with: String,
    pub class: crate::traffic::AgentClass,
    /// Where the other agent's centre was in the ego's frame: `front` (ahead of the ego's front
    /// bumper), `rear` (behind its rear bumper) or `side`.
    pub side: &'static str,
    pub ego_speed_mps: f64,
    pub other_speed_mps: f64,
}

/// Told about every step and the end; never called back into by the loop.
pub trait Observer {
    /// The ego is in the traffic: what the driver sees before its first step.
    fn on_start(&mut self, _ego: &EgoState, _frame: &TrafficFrame) {}
    fn on_step(&mut self, _rec: &StepRecord<'_>) {}
    fn on_end(&mut self, _summary: &EpisodeSummary) {}
}

/// The per-episode state the step function advances.
#[derive(Debug, Clone)]
pub struct SimState {
    pub step: u64,
    pub ego: EgoState,
    pub progress_m: f64,
    pub spawn_time_secs: f64,
    pub collision: Option<CollisionInfo>,
    pub sumo_ego_collisions: u64,
    pub max_agents: usize,
    hasher: Sha256,
}

impl SimState {
    /// A fresh state for an ego at `ego`, `progress_m` along its route, spawned at `spawn_time_secs`.
    pub fn new(ego: EgoState, progress_m: f64, spawn_time_secs: f64) -> Self {
        SimState {
            step: 0,
            ego,
            progress_m,
            spawn_time_secs,
            collision: None,
            sumo_ego_collisions: 0,
            max_agents: 0,
            hasher: Sha256::new(),
        }
    }
}

/// What stays fixed during an episode.
#[derive(Debug)]
pub struct EpisodeContext<'a> {
    pub scenario: &'a Scenario,
    pub map: &'a Map,
    pub route: &'a EgoRoute,
    pub params: VehicleParams,
    /// Level by level: the ego checks the one it drives on.
    pub drivable: &'a DrivableLevels,
}

fn hash_frame(h: &mut Sha256, step: u64, ego: &EgoState, frame: &TrafficFrame) {
    h.update(step.to_le_bytes());
    for v in [ego.x_m, ego.y_m, ego.heading_rad, ego.speed_mps] {
        h.update(v.to_bits().to_le_bytes());
    }
    for a in &frame.agents {
        h.update(a.id.as_bytes());
        for v in [a.center.x, a.center.y, a.heading_rad, a.speed_mps] {
            h.update(v.to_bits().to_le_bytes());
        }
    }
    for l in &frame.lights {
        h.update(l.state.as_bytes());
    }
}

/// In the order of [`OrientedBox::corners`].
const CORNER_NAMES: [&str; 4] = ["front_left", "rear_left", "rear_right", "front_right"];

/// The ego's box: what collides and what must stay on the drivable area.
pub fn footprint(ego: &EgoState, p: &VehicleParams) -> OrientedBox {
    OrientedBox {
        center: ego.position(),
        heading_rad: ego.heading_rad,
        length_m: p.length_m,
        width_m: p.width_m,
    }
}

/// Where SUMO is told the ego is.
pub fn placement(ego: &EgoState, p: &VehicleParams) -> EgoPlacement {
    EgoPlacement {
        center: ego.position(),
        heading_rad: ego.heading_rad,
        speed_mps: ego.speed_mps,
        length_m: p.length_m,
        width_m: p.width_m,
    }
}

/// The first agent whose footprint overlaps the ego's, by id order.
pub fn first_collision(ego: &OrientedBox, frame: &TrafficFrame) -> Option<String> {
    let reach = ego.length_m.hypot(ego.width_m);
    frame
        .agents
        .iter()
        .filter(|a| {
            (a.center - ego.center).norm() <= reach / 2.0 + a.length_m.hypot(a.width_m) / 2.0
        })
        .find(|a| a.footprint().intersects(ego))
        .map(|a| a.id.clone())
}

/// One closed-loop step, in stages: the driver plans on what the ego sees, the vehicle model
/// executes the plan's first control, SUMO steps with the ego placed, the ego's progress
/// advances, the step is checked (drivable area, SUMO's collisions) and recorded for the
/// observers, and the episode's end is decided. Returns the outcome when the episode ends.
pub fn step(
    state: &mut SimState,
    ctx: &EpisodeContext<'_>,
    traffic: &mut dyn TrafficBackend,
    driver: &mut dyn Driver,
    vehicle: &mut dyn VehicleModel,
    observers: &mut [&mut dyn Observer],
) -> Option<Outcome> {
    let error = |cause: String| Outcome::Error { cause };
    let plan = match plan_step(state, ctx, traffic, driver) {
        Ok(p) => p,
        Err(end) => return Some(end),
    };
    let control = plan.controls[0].clamped();
    state.ego = match vehicle.step(control, DT_SECS) {
        Ok(s) => s,
        Err(e) => return Some(error(e.to_string())),
    };
    let frame = match traffic.step(Some(&placement(&state.ego, &ctx.params))) {
        Ok(f) => f,
        Err(e) => return Some(error(e.to_string())),
    };
    state.step += 1;
    advance_progress(state, ctx);
    let ego_z_m = ctx.route.elevation_at(ctx.map, state.progress_m);
    let seen = frame.on_level(ego_z_m);
    let frame: &TrafficFrame = &seen;
    let ego_box = footprint(&state.ego, &ctx.params);
    let off_drivable = off_drivable(state, ctx, &ego_box, ctx.drivable.at(ego_z_m), control);
    tally(state, frame);
    let rec = StepRecord {
        step: state.step,
        time_secs: frame.time_secs,
        ego: &state.ego,
        control,
        plan: &plan,
        traffic: frame,
        progress_m: state.progress_m,
        off_drivable,
    };
    for o in observers.iter_mut() {
        o.on_step(&rec);
    }
    episode_end(state, ctx, &ego_box, frame)
}

/// The driver's plan on what the ego sees on its level; an empty plan or the driver's error
/// ends the episode.
fn plan_step(
    state: &SimState,
    ctx: &EpisodeContext<'_>,
    traffic: &mut dyn TrafficBackend,
    driver: &mut dyn Driver,
) -> Result<Plan, Outcome> {
    let ego_z_m = ctx.route.elevation_at(ctx.map, state.progress_m);
    let seen = traffic.frame().on_level(ego_z_m);
    let frame: &TrafficFrame = &seen;
    let obs = Observation {
        step: state.step,
        time_secs: frame.time_secs,
        ego: &state.ego,
        params: &ctx.params,
        traffic: frame,
        route: ctx.route,
        progress_m: state.progress_m,
        map: ctx.map,
        drivable: ctx.drivable.at(ego_z_m),
    };
    match driver.plan(&obs) {
        Ok(p) if !p.controls.is_empty() => Ok(p),
        Ok(_) => Err(Outcome::Error {
            cause: format!("driver {} returned an empty plan", driver.name()),
        }),
        Err(e) => Err(Outcome::Error {
            cause: e.to_string(),
        }),
    }
}

/// The ego's progress along its route: its centre projected within a window around the last
/// progress, never backwards.
fn advance_progress(state: &mut SimState, ctx: &EpisodeContext<'_>) {
    let center = state.ego.position();
    let lookahead = (state.ego.speed_mps * DT_SECS * 4.0).max(5.0);
    state.progress_m = ctx
        .route
        .centerline
        .project_window(center, state.progress_m - 2.0, state.progress_m + lookahead)
        .s_m
        .max(state.progress_m);
}

/// The corner of `ego_box` farthest outside the drivable area, if any, with what the car did
/// there.
fn off_drivable(
    state: &SimState,
    ctx: &EpisodeContext<'_>,
    ego_box: &crate::geom::OrientedBox,
    drivable: &crate::map::DrivableArea,
    control: Control,
) -> Option<OffDrivable> {
    // The corner farthest out, so that a step's overshoot is the worst of its corners'.
    let outside = ego_box
        .corners()
        .into_iter()
        .zip(CORNER_NAMES)
        .filter(|(c, _)| !drivable.contains(*c))
        .map(|(c, corner)| (c, corner, drivable.beyond_lane_m(c)))
        .fold(
            None,
            |worst: Option<(Vec2, &'static str, f64)>, x| match worst {
                Some(w) if w.2 >= x.2 => Some(w),
                _ => Some(x),
            },
        );
    outside.map(|(c, corner, beyond_lane_m)| OffDrivable {
        step: state.step,
        x_m: c.x,
        y_m: c.y,
        beyond_lane_m,
        corner,
        ego_speed_mps: state.ego.speed_mps,
        ego_kappa_per_m: control.kappa_per_m,
        route_kappa_per_m: ctx.route.centerline.curvature_at(state.progress_m, 2.5),
    })
}

/// What the episode's summary counts of each step: SUMO's collisions with the ego, the most
/// agents, and the trace's hash.
fn tally(state: &mut SimState, frame: &TrafficFrame) {
    state.sumo_ego_collisions += frame
        .sumo_collisions
        .iter()
        .filter(|(a, b)| a == crate::traffic::EGO_ID || b == crate::traffic::EGO_ID)
        .count() as u64;
    state.max_agents = state.max_agents.max(frame.agents.len());
    hash_frame(&mut state.hasher, state.step, &state.ego, frame);
}

/// Whether the episode ends after this step: a collision (recorded with its side and speeds),
/// the success line, out of the route's corridor, or out of time.
fn episode_end(
    state: &mut SimState,
    ctx: &EpisodeContext<'_>,
    ego_box: &crate::geom::OrientedBox,
    frame: &TrafficFrame,
) -> Option<Outcome> {
    let center = state.ego.position();
    if let Some(with) = first_collision(ego_box, frame) {
        if let Some(a) = frame.agents.iter().find(|a| a.id == with) {
            let ahead = (a.center - ego_box.center).dot(&heading_vec(state.ego.heading_rad));
            let side = if ahead > ego_box.length_m / 2.0 {
                "front"
            } else if ahead < -ego_box.length_m / 2.0 {
                "rear"
            } else {
                "side"
            };
            state.collision = Some(CollisionInfo {
                with: with.clone(),
                class: a.class,
                side,
                ego_speed_mps: state.ego.speed_mps,
                other_speed_mps: a.speed_mps,
            });
        }
        return Some(Outcome::Collision { with });
    }
    if state.progress_m >= ctx.route.length_m() - SUCCESS_MARGIN_M {
        return Some(Outcome::Success);
    }
    if !ctx.route.contains(center) {
        return Some(Outcome::OutOfRoute {
            x_m: center.x,
            y_m: center.y,
            beyond_m: ctx.route.beyond_m(center),
            progress_m: state.progress_m,
        });
    }
    if frame.time_secs - state.spawn_time_secs > ctx.scenario.max_duration_secs {
        return Some(Outcome::Timeout);
    }
    None
}

/// How many of SUMO's messages an episode's summary keeps.
pub const MAX_SUMO_MESSAGES: usize = 20;

fn capped(mut messages: Vec<String>) -> Vec<String> {
    if messages.len() > MAX_SUMO_MESSAGES {
        let rest = messages.len() - MAX_SUMO_MESSAGES;
        messages.truncate(MAX_SUMO_MESSAGES);
        messages.push(format!("... and {rest} more"));
    }
    messages
}

/// How far along its route the ego's centre starts: its rear 1 m past the route's start.
pub fn spawn_progress_m(params: &VehicleParams) -> f64 {
    params.length_m / 2.0 + 1.0
}

/// Where the ego starts: on its route's centreline at [`spawn_progress_m`].
pub fn spawn_state(route: &EgoRoute, params: &VehicleParams, ic: &InitialCondition) -> EgoState {
    let s = spawn_progress_m(params);
    let p = route.centerline.point_at(s);
    EgoState {
        x_m: p.x,
        y_m: p.y,
        heading_rad: route.centerline.heading_at(s),
        speed_mps: ic.initial_speed_mps,
    }
}

/// Runs one episode to its end: traffic warm-up until the spawn time, a wait for free space at
/// the spawn point, then closed-loop steps until an outcome.
pub fn run_episode(
    ctx: &EpisodeContext<'_>,
    ic: &InitialCondition,
    seed: u64,
    traffic: &mut dyn TrafficBackend,
    driver: &mut dyn Driver,
    vehicle: &mut dyn VehicleModel,
    observers: &mut [&mut dyn Observer],
) -> EpisodeSummary {
    let ego = spawn_state(ctx.route, &ctx.params, ic);
    vehicle.reset(&ego);
    let mut state = SimState::new(ego, spawn_progress_m(&ctx.params), 0.0);
    let outcome = (|| -> Outcome {
        let mut spawn_box = footprint(&ego, &ctx.params);
        spawn_box.length_m += 4.0;
        spawn_box.width_m += 1.0;
        let spawn_z_m = ctx.route.elevation_at(ctx.map, state.progress_m);
        loop {
            let frame = match traffic.step(None) {
                Ok(f) => f,
                Err(e) => {
                    return Outcome::Error {
                        cause: e.to_string(),
                    };
                }
            };
            if frame.time_secs + 1e-9 >= ic.spawn_time_secs
                && first_collision(&spawn_box, &frame.on_level(spawn_z_m)).is_none()
            {
                break;
            }
            if frame.time_secs > ic.spawn_time_secs + SPAWN_WAIT_SECS {
                return Outcome::Error {
                    cause: format!(
                        "spawn point blocked for {SPAWN_WAIT_SECS} s after t={} s",
                        ic.spawn_time_secs
                    ),
                };
            }
        }
        state.spawn_time_secs = traffic.frame().time_secs;
        if let Err(e) = traffic.spawn_ego(&ctx.route.edges, &placement(&state.ego, &ctx.params)) {
            return Outcome::Error {
                cause: e.to_string(),
            };
        }
        if let Err(e) = driver.begin_episode(&EpisodeStart {
            map: ctx.map,
            route: ctx.route,
            params: &ctx.params,
        }) {
            return Outcome::Error {
                cause: e.to_string(),
            };
        }
        for o in observers.iter_mut() {
            o.on_start(&state.ego, &traffic.frame().on_level(spawn_z_m));
        }
        loop {
            if let Some(o) = step(&mut state, ctx, traffic, driver, vehicle, observers) {
                return o;
            }
        }
    })();
    let summary = EpisodeSummary {
        scenario: ctx.scenario.name.clone(),
        init: ic.index,
        seed,
        driver: driver.name().to_owned(),
        vehicle: vehicle.name().to_owned(),
        outcome,
        duration_secs: state.step as f64 * DT_SECS,
        steps: state.step,
        route_length_m: ctx.route.length_m(),
        progress_m: state.progress_m,
        collision: state.collision.clone(),
        sumo_ego_collisions: state.sumo_ego_collisions,
        sumo_messages: capped(traffic.messages()),
        trace_sha256: format!("{:x}", state.hasher.clone().finalize()),
        max_agents: state.max_agents,
    };
    for o in observers.iter_mut() {
        o.on_end(&summary);
    }
    summary
}
