//! The privileged rule-based expert that drives data collection. It sees everything: every
//! agent's pose, speed and (from the previous frame) yaw rate, the light states, the link
//! state of each of its own connections, and the drivable area.
//!
//! - Lateral: curvature feedforward from the route centreline plus feedback on heading and
//!   lateral error over a speed-dependent preview (a linearized pure pursuit that does not cut
//!   corners). Each step it rolls this law forward at least 15 m through a model of the car's
//!   steering (dead time, lag, rate limit, sideslip: the plant's data sheet) and checks the
//!   predicted footprint. Where a corner would leave the drivable area (the internal lanes of
//!   small roundabout entries bend tighter than the car can) or the body would meet something
//!   standing, it steers to the lateral offset from the centreline (near and far) that keeps
//!   clear, and stops short of a standing agent it cannot pass.
//! - Longitudinal: IDM towards the speed limit (and a curve speed), behind the tightest of: the
//!   leader in its route corridor; a red light, or a yellow one it can stop for; a stop sign until
//!   it has stopped; and, on minor links (yield, stop, roundabout entries) and permissive greens,
//!   the line while any agent's predicted path crosses its own path through the junction before
//!   it would clear it (just after a green comes on, oncoming cars standing at their line count
//!   as moving off).
//! - Output: (a, kappa) clamped to a in [-3, 2] m/s^2 and kappa in [-0.2, 0.2] 1/m, and a
//!   64-step plan: the accelerations of the same policy rolled forward against the frozen
//!   constraints and the curvatures of the footprint check.
use std::collections::HashMap;

use super::follow::{Idm, leader_gap};
use crate::geom::{OrientedBox, Polyline, Vec2, heading_vec, wrap_angle};
use crate::map::{EdgeFunction, LaneId, LinkState, Map, NearDrivable};

use crate::protocol::{DT_SECS, HORIZON, KAPPA_MAX_PER_M};
use crate::sim::{Driver, DriverError, EgoRoute, EpisodeStart, Observation, Plan, WaitFor};
use crate::traffic::{AgentClass, SignalState};
use crate::vehicle::Control;
use crate::vehicle::plant::PlantParams;

#[derive(Debug, Clone)]
pub struct ExpertParams {
    pub max_speed_mps: f64,
    pub headway_secs: f64,
    pub min_gap_m: f64,
    pub comfortable_decel_mps2: f64,
    pub lateral_accel_mps2: f64,
    /// Extra time the ego keeps clear of a predicted crossing, s.
    pub conflict_margin_secs: f64,
    /// An agent within this distance of the ego's junction path counts as crossing it, m.
    pub conflict_radius_m: f64,
    /// How far ahead the leader check looks, and how far beyond the ego's half-width an agent's
    /// near edge may be to count as in its way, m.
    pub leader_look_m: f64,
    pub leader_corridor_pad_m: f64,
    /// Route links (stop lines) farther ahead than this are ignored, m.
    pub link_window_m: f64,
    /// The ego stops with its front this far before a line it must stop at, m (the rear of the
    /// virtual car it stops behind is this far past the line, IDM adds its standstill gap).
    pub stop_past_line_m: f64,
    /// Yield lines are approached at this speed at most, from this distance before them on.
    pub yield_approach_mps: f64,
    pub yield_cap_from_m: f64,
    /// A stop sign counts as obeyed once the car stood within this distance of its line.
    pub stopped_within_m: f64,
    pub stopped_below_mps: f64,
    /// On a permissive green, crossing conflicts are checked within this distance of the line, m.
    pub permissive_look_m: f64,
    /// On minor links: within the comfortable stopping distance plus this, and at least this, m.
    pub minor_look_extra_m: f64,
    pub minor_look_min_m: f64,
    /// The footprint check assumes a start at this acceleration where the plan waits, m/s^2.
    pub lateral_check_start_accel_mps2: f64,
    /// Agents slower than this count as standing, m/s.
    pub standing_below_mps: f64,
    /// A standing agent this close to the centreline and this well aligned with it is a leader.
    pub in_lane_within_m: f64,
    pub along_within_rad: f64,
    /// The held offset's far end eases back to the centreline by this much each step (0.2 m/s).
    pub offset_ease_m_per_step: f64,
    /// Offset search costs: per metre of change of the offset, and for meeting a standing agent
    /// (the footprint's stray off the road costs its size in metres).
    pub offset_change_cost_per_m: f64,
    pub standing_hit_cost: f64,
    /// The car's path curvature is measured only over moves longer than this, m.
    pub steer_sync_min_travel_m: f64,
}

impl Default for ExpertParams {
    fn default() -> Self {
        Self {
            max_speed_mps: 36.0,
            headway_secs: 1.4,
            min_gap_m: 2.5,
            comfortable_decel_mps2: 2.5,
            lateral_accel_mps2: 2.0,
            conflict_margin_secs: 1.2,
            conflict_radius_m: 2.5,
            leader_look_m: 60.0,
            leader_corridor_pad_m: 0.3,
            link_window_m: 80.0,
            stop_past_line_m: 0.5,
            yield_approach_mps: 4.0,
            yield_cap_from_m: 0.5,
            stopped_within_m: 2.0,
            stopped_below_mps: 0.3,
            permissive_look_m: 30.0,
            minor_look_extra_m: 15.0,
            minor_look_min_m: 35.0,
            lateral_check_start_accel_mps2: 1.5,
            standing_below_mps: 0.5,
            in_lane_within_m: 1.0,
            along_within_rad: 0.5,
            offset_ease_m_per_step: 0.01,
            offset_change_cost_per_m: 0.05,
            standing_hit_cost: 10.0,
            steer_sync_min_travel_m: 0.05,
        }
    }
}

/// How fast the ego gets going from a stop when it judges a gap, m/s^2 (IDM's 2.0 through the
/// car's acceleration lag).
const FROM_STOP_ACCEL_MPS2: f64 = 1.8;

/// How fast an oncoming car standing at a shared green is taken to move off, m/s^2, and for how
/// long after the switch (later, one still standing waits for something else: a gap, a
/// pedestrian, or the ego itself).
const ONCOMING_START_ACCEL_MPS2: f64 = 2.0;
const FRESH_GREEN_SECS: f64 = 4.0;

/// A regulated point on the route: where the ego's lane meets a junction.
#[derive(Debug, Clone)]
struct RouteLink {
    /// Arc length of the stop line along the centreline.
    s_line_m: f64,
    /// Arc length where the ego is through the junction.
    s_clear_m: f64,
    state: LinkState,
    tl: Option<(String, usize)>,
}

#[derive(Debug, Default)]
pub struct Expert {
    pub params: ExpertParams,
    links: Vec<RouteLink>,
    last_headings: HashMap<String, (f64, f64)>,
    stopped_at: Vec<usize>,
    /// Per route link with a light: its last state and when it took it, s.
    light_since: HashMap<usize, (SignalState, f64)>,
    steer: SteerModel,
    /// The ego's pose at the previous step, to measure its path curvature.
    last_pose: Option<(Vec2, f64)>,
    /// The lateral offset from the centreline the car is steering to.
    offset: Offset,
    /// What holds the car, while it stands: see [`Driver::waiting_for`].
    waiting_for: Option<WaitFor>,
}

/// A leader slower than this beyond a junction is a queue that may not leave the car room, m/s.
const QUEUE_BELOW_MPS: f64 = 1.0;

/// [`RouteLink::s_clear_m`] is this far past the junction's last internal lane, m.
const JUNCTION_CLEAR_PAD_M: f64 = 5.0;

/// Below this speed the car stands, for [`Driver::waiting_for`], m/s.
const STANDING_MPS: f64 = 0.1;

/// A predicted footprint: see [`Expert::predict`].
struct Prediction {
    kappas: Vec<f64>,
    worst_m: f64,
    hit_at_m: Option<f64>,
}

/// Clearance kept to standing vehicles (and pedestrians) beside the predicted path, m.
const STANDING_CLEARANCE_M: f64 = 0.2;
const STANDING_PEDESTRIAN_CLEARANCE_M: f64 = 0.4;

/// A lateral offset from the centreline (positive left) that moves from `near_m` here to
/// `far_m` over [`OFFSET_RAMP_M`] of travel: entering a tight turn wide or tight and leaving it
/// on the other side are both of this shape.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Offset {
    near_m: f64,
    far_m: f64,
}

const OFFSET_RAMP_M: f64 = 8.0;

impl Offset {
    fn at(&self, travelled_m: f64) -> f64 {
        self.near_m + (self.far_m - self.near_m) * (travelled_m / OFFSET_RAMP_M).min(1.0)
    }
}

/// Lateral offsets the expert may steer to (near and far, see [`Offset`]) when the centreline
/// itself would take a corner of the car off the road (tight entries that the car's curvature
/// and steering rate cannot follow).
const OFFSETS_M: [f64; 5] = [0.0, -0.3, 0.3, -0.6, 0.6];

/// Commanded curvatures above this cap the speed (see [`Expert::steered_curve_caps`]), 1/m: the
/// curve speed at 2 m/s^2 is 10 m/s here.
const STEERED_CURVE_FROM_PER_M: f64 = 0.02;

/// Farther than this from the line it steers to, the car is off its line (it could not follow a
/// kink) and the speed holds for the curvatures it commands, m: on its line the curve speed of
/// the centreline does.
const OFF_LINE_M: f64 = 1.0;

/// The footprint check looks at least this far ahead, m: a car waiting at a yield line must
/// already be placed for the tight turn behind it.
const LATERAL_CHECK_M: f64 = 15.0;
/// How far inside the tolerated lane edge the predicted corners are kept, m: room for what the
/// steering model gets wrong about the car.
const FOOTPRINT_MARGIN_M: f64 = 0.1;

/// The expert's model of how the car answers curvature commands, from the car's data sheet (the
/// reference plant's parameters): dead time, then a lagged, rate-limited road-wheel angle; a
/// kinematic single track referenced at the centre, so the body yaws by `v tan(steer) / L` and
/// slips by `atan(lr tan(steer) / L)`. Run open loop on the commands the expert sends.
#[derive(Debug, Clone)]
struct SteerModel {
    car: PlantParams,
    queue: std::collections::VecDeque<f64>,
    steer_rad: f64,
}

impl Default for SteerModel {
    fn default() -> Self {
        let car = PlantParams::suv();
        let delay = (car.dead_time_secs / DT_SECS).round() as usize;
        Self {
            car,
            queue: std::iter::repeat_n(0.0, delay).collect(),
            steer_rad: 0.0,
        }
    }
}

impl SteerModel {
    /// Sends `kappa` and moves a car at `p`, `heading` by one step at speed `v`.
    fn advance(&mut self, kappa: f64, mut p: Vec2, mut heading: f64, v: f64) -> (Vec2, f64) {
        const SUB: usize = 5;
        let c = &self.car;
        self.queue.push_back(kappa);
        let k = self.queue.pop_front().unwrap_or(0.0);
        let cmd = (c.wheelbase_m() * k)
            .atan()
            .clamp(-c.steer_max_rad, c.steer_max_rad);
        let h = DT_SECS / SUB as f64;
        for _ in 0..SUB {
            self.steer_rad += ((cmd - self.steer_rad) / c.steer_lag_secs)
                .clamp(-c.steer_rate_max_rad_per_s, c.steer_rate_max_rad_per_s)
                * h;
            let t = self.steer_rad.tan() / c.wheelbase_m();
            let slip = (c.lr_m * t).atan();
            p += heading_vec(heading + slip) * (v * h);
            heading += v * t * h;
        }
        (p, heading)
    }
}

impl Expert {
    pub fn new(params: ExpertParams) -> Self {
        Self {
            params,
            ..Default::default()
        }
    }

    /// Whether the target lane `to` has room for the car beside it now: no vehicle on it within
    /// a time gap ahead or behind (1 s to one ahead that is slower, 1.5 s to one behind that is
    /// faster, plus a few metres either way).
    fn gap_on(obs: &Observation<'_>, to: LaneId) -> bool {
        let shape = &obs.map.lane(to).shape;
        let ego = obs.ego.position();
        let s_ego = shape.project(ego).s_m;
        let (v, half) = (obs.ego.speed_mps, obs.params.length_m / 2.0);
        obs.traffic
            .agents
            .iter()
            .filter(|a| !matches!(a.class, AgentClass::Pedestrian))
            .all(|a| {
                let f = shape.project(a.center);
                if f.d_m.abs() > obs.map.lane(to).width_m / 2.0 + 0.5
                    || (a.center - ego).norm() > 150.0
                {
                    return true;
                }
                let ahead = f.s_m - s_ego;
                let gap = ahead.abs() - half - a.length_m / 2.0;
                if ahead >= 0.0 {
                    gap > 3.0 + (v - a.speed_mps).max(0.0) * 1.0 + v * 0.3
                } else {
                    gap > 4.0 + (a.speed_mps - v).max(0.0) * 1.5 + a.speed_mps * 0.5
                }
            })
    }

    fn route_links(map: &Map, route: &EgoRoute) -> Vec<RouteLink> {
        let mut out = Vec::new();
        let lanes = &route.lanes.lanes;
        let start_of = |lane: crate::map::LaneId| {
            route
                .driven
                .iter()
                .find(|(l, _)| *l == lane)
                .map(|(_, s)| *s)
        };
        for w in lanes.windows(2) {
            let (from, next) = (w[0], w[1]);
            if map.edge(map.lane(from).edge).function != EdgeFunction::Normal
                || map.edge(map.lane(next).edge).function != EdgeFunction::Internal
            {
                continue;
            }
            let Some(c) = map.outgoing(from).find(|c| c.via == Some(next)) else {
                continue;
            };
            let Some(s0) = start_of(from) else { continue };
            let s_line_m = s0 + map.lane(from).shape.length_m();
            // Through the junction: the internal lanes that follow, then a car length.
            let mut s_clear_m = s_line_m;
            for l in lanes
                .iter()
                .skip_while(|l| **l != next)
                .take_while(|l| map.edge(map.lane(**l).edge).function == EdgeFunction::Internal)
            {
                s_clear_m += map.lane(*l).shape.length_m();
            }
            out.push(RouteLink {
                s_line_m,
                s_clear_m: s_clear_m + JUNCTION_CLEAR_PAD_M,
                state: c.state,
                tl: c.tl.clone().zip(c.link_index.map(|k| k as usize)),
            });
        }
        out
    }

    /// The lateral law: curvature feedforward from the route centreline plus feedback on heading
    /// and on the lateral error to `offset_m` (positive left) over a speed-dependent preview.
    /// Returns the curvature and where the car is along the centreline.
    fn kappa_law(
        line: &Polyline,
        p: Vec2,
        heading_rad: f64,
        v: f64,
        s_hint_m: f64,
        offset_m: f64,
    ) -> (f64, f64) {
        let preview = (3.0 + 0.6 * v).clamp(4.0, 15.0);
        let f = line.project_window(p, s_hint_m - 2.0, s_hint_m + 5.0);
        // Feedforward from where the car will be once the command acts (dead time and steering
        // lag of the real car: about 0.4 s).
        let s_ff = f.s_m + v * 0.4;
        let k_ref = line.curvature_at(s_ff, 2.5);
        let e_head = wrap_angle(line.heading_at(f.s_m + v * DT_SECS) - heading_rad);
        (
            k_ref + 2.0 * e_head / preview - 2.0 * (f.d_m - offset_m) / (preview * preview),
            f.s_m,
        )
    }

    /// Rolls the lateral law with `offset` forward over the speeds `speeds` through the car's
    /// steering (dead time, lag, rate limit, sideslip): the curvature commands, the farthest any
    /// footprint corner gets outside the drivable area, and how far the car gets before its
    /// footprint first meets one of the `standing` boxes. With `hold_lane` it follows that lane
    /// instead of the centreline.
    fn predict(
        &self,
        obs: &Observation<'_>,
        area: &NearDrivable<'_>,
        standing: &[OrientedBox],
        speeds: &[f64],
        offset: Offset,
        hold_lane: Option<LaneId>,
    ) -> Prediction {
        let held = hold_lane.map(|l| &obs.map.lane(l).shape);
        let line = held.unwrap_or(&obs.route.centerline);
        let mut car = self.steer.clone();
        let (mut p, mut heading) = (obs.ego.position(), obs.ego.heading_rad);
        let mut s = if held.is_some() {
            line.project(p).s_m
        } else {
            obs.progress_m
        };
        let mut out = Prediction {
            kappas: Vec::with_capacity(speeds.len()),
            worst_m: 0.0,
            hit_at_m: None,
        };
        // Past the end of the route the episode is over and the road may be cut off by the map.
        let s_end = if held.is_some() {
            f64::INFINITY
        } else {
            line.length_m() - crate::sim::SUCCESS_MARGIN_M
        };
        let mut travelled = 0.0;
        for &v in speeds {
            let (k, s_now) = Self::kappa_law(line, p, heading, v, s, offset.at(travelled));
            s = s_now;
            let k = k.clamp(-KAPPA_MAX_PER_M, KAPPA_MAX_PER_M);
            if s >= s_end && !out.kappas.is_empty() {
                out.kappas.resize(speeds.len(), k);
                break;
            }
            out.kappas.push(k);
            (p, heading) = car.advance(k, p, heading, v);
            let body = OrientedBox {
                center: p,
                heading_rad: heading,
                length_m: obs.params.length_m,
                width_m: obs.params.width_m,
            };
            for c in body.corners() {
                out.worst_m = out.worst_m.max(area.excess_m(c, FOOTPRINT_MARGIN_M));
            }
            if out.hit_at_m.is_none() && standing.iter().any(|b| b.intersects(&body)) {
                out.hit_at_m = Some(travelled);
            }
            travelled += v * DT_SECS;
        }
        out
    }

    fn desired_speed(&self, obs: &Observation<'_>, s_from: f64) -> f64 {
        let line = &obs.route.centerline;
        let mut v = self
            .params
            .max_speed_mps
            .min(obs.route.speed_limit_at(s_from));
        let mut s = s_from;
        while s < s_from + 40.0 {
            let k = line.curvature_at(s, 3.0).abs();
            let v_curve = if k > 1e-3 {
                (self.params.lateral_accel_mps2 / k).sqrt()
            } else {
                f64::INFINITY
            };
            // Slow in time for what lies ahead: v^2 = v_c^2 + 2 b d.
            let reach = (v_curve * v_curve
                + 2.0 * self.params.comfortable_decel_mps2 * (s - s_from))
                .sqrt();
            v = v.min(reach).min(
                obs.route.speed_limit_at(s).max(3.0)
                    + 2.0 * self.params.comfortable_decel_mps2 * (s - s_from) / 10.0,
            );
            s += 2.0;
        }
        v.max(2.0)
    }

    fn idm(&self) -> Idm {
        Idm {
            headway_secs: self.params.headway_secs,
            min_gap_m: self.params.min_gap_m,
            comfortable_decel_mps2: self.params.comfortable_decel_mps2,
        }
    }

    /// The first agent whose predicted path comes within reach of the ego's path through a link
    /// before the ego would be through it.
    /// Just after a permissive green comes on (`permissive`), oncoming cars standing at their
    /// line have the same green and are taken to move off at [`ONCOMING_START_ACCEL_MPS2`].
    fn conflict<'o>(
        &self,
        obs: &'o Observation<'_>,
        link: &RouteLink,
        yaw_rates: &HashMap<String, f64>,
        permissive: bool,
    ) -> Option<&'o str> {
        let v = obs.ego.speed_mps;
        // When the ego gets `x` metres on: from (nearly) a stop at the acceleration it gets going
        // with, moving at its current speed.
        let time_to = |x: f64| {
            let x = x.max(0.0);
            if v < 2.0 {
                (-v + (v * v + 2.0 * FROM_STOP_ACCEL_MPS2 * x).sqrt()) / FROM_STOP_ACCEL_MPS2
            } else {
                x / v
            }
        };
        let t_clear = time_to(link.s_clear_m - obs.progress_m) + self.params.conflict_margin_secs;
        // Each zone point with the window of time the ego's body covers it (plus the margin):
        // an agent conflicts only if it is near a point while the ego is there, not whenever it
        // crosses some part of the junction before the ego is through all of it.
        let half_body = obs.params.length_m / 2.0 + self.params.conflict_radius_m;
        let margin = self.params.conflict_margin_secs;
        let zone: Vec<(Vec2, f64, f64)> = {
            let mut pts = Vec::new();
            let mut s = link.s_line_m;
            while s <= link.s_clear_m {
                let d = s - obs.progress_m;
                pts.push((
                    obs.route.centerline.point_at(s),
                    time_to(d - half_body) - margin,
                    time_to(d + half_body) + margin,
                ));
                s += 1.5;
            }
            pts
        };
        let ego = obs.ego.position();
        let r = self.params.conflict_radius_m;
        let heading_at_line = obs.route.centerline.heading_at(link.s_line_m);
        for a in &obs.traffic.agents {
            if (a.center - ego).norm() > 120.0 {
                continue;
            }
            // Agents in our lane before the line or past the junction, going our way, are leaders
            // (the leader check handles them), not crossers; in the junction they are crossers.
            let f = obs.route.centerline.project_window(
                a.center,
                obs.progress_m - 30.0,
                link.s_clear_m + 30.0,
            );
            let along =
                wrap_angle(a.heading_rad - obs.route.centerline.heading_at(f.s_m)).abs() < 0.5;
            let outside_zone = f.s_m < link.s_line_m || f.s_m > link.s_clear_m;
            if f.d_m.abs() < 1.5 && along && outside_zone {
                continue;
            }
            let oncoming = wrap_angle(a.heading_rad - heading_at_line).abs() > 2.6;
            let vehicle = !matches!(a.class, AgentClass::Pedestrian | AgentClass::Bicycle);
            let moves_off = permissive
                && a.speed_mps < 0.5
                && oncoming
                && vehicle
                && (a.center - ego).norm() < 60.0;
            // A standing agent conflicts only if it already stands in our path.
            if a.speed_mps < 0.5 && !moves_off {
                if zone.iter().any(|(z, _, _)| {
                    (z - a.center).norm() < a.width_m / 2.0 + obs.params.width_m / 2.0 + 0.3
                }) {
                    return Some(&a.id);
                }
                continue;
            }
            let w = yaw_rates.get(&a.id).copied().unwrap_or(0.0);
            let (mut p, mut h) = (a.center, a.heading_rad);
            // Pedestrians and cyclists cross our path only on the roadway (a crossing, a lane);
            // walking the pavement beside our exit they are no conflict, however near.
            let vulnerable = matches!(a.class, AgentClass::Pedestrian | AgentClass::Bicycle);
            let reach = if vulnerable {
                obs.params.width_m / 2.0 + a.width_m / 2.0 + 0.5
            } else {
                r + a.length_m / 2.0
            };
            let on_roadway = |q: Vec2| {
                obs.map
                    .nearest_lane(q)
                    .is_some_and(|(l, f)| f.d_m.abs() <= obs.map.lane(l).width_m / 2.0)
            };
            let dt = 0.25;
            let mut t = 0.0;
            let mut speed = a.speed_mps;
            while t <= t_clear {
                if zone
                    .iter()
                    .any(|(z, t_in, t_out)| (*t_in..=*t_out).contains(&t) && (z - p).norm() < reach)
                    && (!vulnerable || on_roadway(p))
                {
                    return Some(&a.id);
                }
                p += heading_vec(h) * (speed * dt);
                h += w * dt;
                t += dt;
                if moves_off {
                    speed += ONCOMING_START_ACCEL_MPS2 * dt;
                }
            }
        }
        None
    }
}

/// The speed plan's inputs: virtual or real leaders, `(gap_m, speed_mps)` along the route from
/// the ego's front, and speed caps, `(distance_m, speed_mps)` to reach by then.
#[derive(Debug, Default)]
struct Constraints<'o> {
    leaders: Vec<(f64, f64)>,
    caps: Vec<(f64, f64)>,
    /// What each leader is, by its gap: what a standing expert says it waits for.
    why: Vec<(f64, Hold<'o>)>,
}

impl<'o> Constraints<'o> {
    fn push(&mut self, leader: (f64, f64), why: Hold<'o>) {
        self.leaders.push(leader);
        self.why.push((leader.0, why));
    }

    /// The nearest of the leaders: what holds the car when it stands.
    fn binding(&self) -> Option<Hold<'o>> {
        self.why
            .iter()
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, w)| *w)
    }
}

/// What a leader of the speed plan stands for, borrowed from the step's observation: put into
/// words only when the car stands ([`Driver::waiting_for`]), so that planning allocates nothing.
#[derive(Debug, Clone, Copy)]
enum Hold<'o> {
    Leader,
    RedLight,
    YellowLight,
    StopSign,
    /// A gap at a link: who crosses the path, on a permissive green or at a minor link.
    Gap {
        who: &'o str,
        permissive: bool,
        state: LinkState,
    },
    RoomBeyondJunction,
    LaneGap(&'o str),
    StandingBeside,
}

impl Hold<'_> {
    /// In the loop's words, owned: only when the car stands.
    fn to_wait(self) -> WaitFor {
        match self {
            Hold::Leader => WaitFor::Leader,
            Hold::RedLight => WaitFor::RedLight,
            Hold::YellowLight => WaitFor::YellowLight,
            Hold::StopSign => WaitFor::StopSign,
            Hold::Gap {
                who,
                permissive,
                state,
            } => WaitFor::Gap {
                who: who.to_owned(),
                permissive,
                link_state: state,
            },
            Hold::RoomBeyondJunction => WaitFor::RoomBeyondJunction,
            Hold::LaneGap(lane) => WaitFor::LaneGap {
                lane: lane.to_owned(),
            },
            Hold::StandingBeside => WaitFor::StandingBeside,
        }
    }
}

impl Expert {
    /// A new route (a new episode): forget everything about the previous one.
    /// Every agent's yaw rate from its heading in the previous frame.
    fn yaw_rates(&mut self, obs: &Observation<'_>) -> HashMap<String, f64> {
        let mut yaw_rates = HashMap::new();
        for a in &obs.traffic.agents {
            if let Some((h0, t0)) = self.last_headings.get(&a.id)
                && obs.time_secs > *t0
            {
                yaw_rates.insert(
                    a.id.clone(),
                    wrap_angle(a.heading_rad - h0) / (obs.time_secs - t0),
                );
            }
        }
        self.last_headings = obs
            .traffic
            .agents
            .iter()
            .map(|a| (a.id.clone(), (a.heading_rad, obs.time_secs)))
            .collect();
        yaw_rates
    }

    /// The car's steering as its path shows it: the model's estimate drifts from the real car.
    fn sync_steering(&mut self, obs: &Observation<'_>) {
        let pose = (obs.ego.position(), obs.ego.heading_rad);
        if let Some((p0, h0)) = self.last_pose {
            let ds = (pose.0 - p0).norm();
            if ds > self.params.steer_sync_min_travel_m {
                self.steer.steer_rad =
                    (self.steer.car.wheelbase_m() * wrap_angle(pose.1 - h0) / ds).atan();
            }
        }
        self.last_pose = Some(pose);
    }

    /// Stage 1, the route's regulations: the leader in the route corridor; red and yellow lights;
    /// stop signs until the car has stopped; and, on minor links and permissive greens, the line
    /// while a predicted crossing conflicts. Yield lines also cap the approach speed.
    fn link_constraints<'o>(
        &mut self,
        obs: &'o Observation<'_>,
        yaw_rates: &HashMap<String, f64>,
    ) -> Constraints<'o> {
        let p = &self.params;
        let v = obs.ego.speed_mps;
        let front = obs.progress_m + obs.params.length_m / 2.0;
        let mut out = Constraints {
            leaders: Vec::new(),
            why: Vec::new(),
            // Approach yield lines slowly enough to stop if a crossing shows up.
            caps: self
                .links
                .iter()
                .filter(|l| l.state.is_minor())
                .map(|l| (l.s_line_m - front, p.yield_approach_mps))
                .filter(|(d, _)| (p.yield_cap_from_m..p.link_window_m).contains(d))
                .collect(),
        };
        let leader = leader_gap(
            obs,
            p.leader_look_m,
            obs.params.width_m / 2.0 + p.leader_corridor_pad_m,
            true,
        );
        if let Some(l) = leader {
            out.push(l, Hold::Leader);
        }
        for i in 0..self.links.len() {
            let link = &self.links[i];
            let dist = link.s_line_m - front;
            if !(-1.0..=p.link_window_m).contains(&dist) {
                continue;
            }
            let stop_here = (self.stop_gap_m(dist), 0.0);
            let light = link
                .tl
                .as_ref()
                .map(|(tl, k)| SignalState::of(&obs.traffic.lights, tl, *k));
            if let Some(c) = light
                && self.light_since.get(&i).is_none_or(|(c0, _)| *c0 != c)
            {
                self.light_since.insert(i, (c, obs.time_secs));
            }
            // Just after the switch, oncoming cars standing at their line move off with us.
            let fresh_green = self
                .light_since
                .get(&i)
                .is_some_and(|(_, t0)| obs.time_secs - t0 < FRESH_GREEN_SECS);
            let link = &self.links[i];
            let p = &self.params;
            let stop_dist_m = v * v / (2.0 * p.comfortable_decel_mps2);
            // Keep the junction clear: behind a queue that stands beyond it, entering would leave
            // the car standing inside it, across its crossings, in the way of crossing traffic
            // and pedestrians. Wait at the line until the queue leaves room for the whole car.
            if dist > stop_dist_m
                && let Some((gap, lead_mps)) = leader
                && lead_mps < QUEUE_BELOW_MPS
            {
                // Only a queue whose tail stands at the junction's far side: a car still inside
                // it, or one moving off from this line, is followed as a leader.
                let exit_m = link.s_clear_m - JUNCTION_CLEAR_PAD_M - front;
                let tail_from_m = exit_m - obs.params.length_m / 2.0;
                if gap > dist.max(tail_from_m) && gap < exit_m + obs.params.length_m + p.min_gap_m {
                    out.push(stop_here, Hold::RoomBeyondJunction);
                    continue;
                }
            }
            match light {
                Some(SignalState::Stop) => {
                    if dist > -0.5 {
                        out.push(stop_here, Hold::RedLight);
                    }
                    continue;
                }
                Some(SignalState::Yellow) => {
                    // Stop for yellow only where a comfortable stop is still possible.
                    if dist > stop_dist_m {
                        out.push(stop_here, Hold::YellowLight);
                    }
                    continue;
                }
                Some(SignalState::Green | SignalState::PermissiveGreen) | None
                    if link.tl.is_some() =>
                {
                    if matches!(light, Some(SignalState::PermissiveGreen))
                        && dist < p.permissive_look_m
                        && dist > 0.0
                        && let Some(who) = self.conflict(obs, link, yaw_rates, fresh_green)
                    {
                        out.push(
                            stop_here,
                            Hold::Gap {
                                who,
                                permissive: true,
                                state: link.state,
                            },
                        );
                    }
                    continue;
                }
                _ => {}
            }
            let must_stop = matches!(link.state, LinkState::Stop | LinkState::AllWayStop);
            if must_stop && !self.stopped_at.contains(&i) {
                if dist < p.stopped_within_m && v < p.stopped_below_mps {
                    self.stopped_at.push(i);
                } else if dist > -0.5 {
                    out.push(stop_here, Hold::StopSign);
                    continue;
                }
            }
            let look = (stop_dist_m + p.minor_look_extra_m).max(p.minor_look_min_m);
            if link.state.is_minor()
                && dist > -0.5
                && dist < look
                && let Some(who) = self.conflict(obs, link, yaw_rates, false)
            {
                out.push(
                    stop_here,
                    Hold::Gap {
                        who,
                        permissive: false,
                        state: link.state,
                    },
                );
            }
        }
        out
    }

    /// The gap to a virtual standing car that brings the front to rest just before a line
    /// `dist_m` ahead: its rear is [`ExpertParams::stop_past_line_m`] past the line, and IDM
    /// keeps its standstill gap.
    fn stop_gap_m(&self, dist_m: f64) -> f64 {
        dist_m + self.params.min_gap_m - self.params.stop_past_line_m
    }

    /// Stage 2, a lane change within an edge: wait on the current lane, stopping before it ends
    /// if need be, until the target lane has a gap. Returns the lane to hold.
    fn lane_change_hold<'o>(
        &self,
        obs: &'o Observation<'_>,
        c: &mut Constraints<'o>,
    ) -> Option<LaneId> {
        let front = obs.progress_m + obs.params.length_m / 2.0;
        let mut hold_lane = None;
        if let Some((here, _)) = obs.map.nearest_lane(obs.ego.position()) {
            for (to, s_end) in &obs.route.lane_changes {
                if here != *to
                    && obs.map.lane(here).edge == obs.map.lane(*to).edge
                    && !Self::gap_on(obs, *to)
                {
                    hold_lane = Some(here);
                    c.push(
                        (self.stop_gap_m(s_end - front - 1.0), 0.0),
                        Hold::LaneGap(&obs.map.lane(*to).sumo_id),
                    );
                }
            }
        }
        hold_lane
    }

    /// Stage 3, the speed profile: the longitudinal policy (IDM towards `v0_mps` behind the
    /// tightest leader, braking to each cap) rolled forward against the frozen constraints.
    /// Returns the accelerations and the speeds at each step.
    fn speed_profile(&self, v_mps: f64, v0_mps: f64, c: &Constraints) -> (Vec<f64>, Vec<f64>) {
        let idm = self.idm();
        let accel_at = |v: f64, travelled: f64| -> f64 {
            let mut a = Idm::free_road_accel_mps2(v, v0_mps);
            for (gap, lead_v) in &c.leaders {
                a = a.min(idm.accel_mps2(v, v0_mps, gap - travelled, *lead_v));
            }
            for (dist, v_line) in &c.caps {
                let d = dist - travelled;
                if d > 0.5 && v > *v_line {
                    a = a.min((v_line * v_line - v * v) / (2.0 * d));
                }
            }
            a
        };
        let mut accels = Vec::with_capacity(HORIZON);
        let mut speeds = Vec::with_capacity(HORIZON);
        let (mut vk, mut sk) = (v_mps, 0.0);
        for _ in 0..HORIZON {
            let a = Control {
                accel_mps2: accel_at(vk, sk),
                kappa_per_m: 0.0,
            }
            .clamped()
            .accel_mps2;
            accels.push(a);
            speeds.push(vk);
            let v1 = (vk + a * DT_SECS).max(0.0);
            sk += 0.5 * (vk + v1) * DT_SECS;
            vk = v1;
        }
        (accels, speeds)
    }

    /// The speeds the footprint check assumes: the plan's or, where the plan waits (at a yield
    /// line), a start towards the desired speed, over at least [`LATERAL_CHECK_M`] so that it
    /// sees the turn ahead.
    fn lateral_speeds(&self, v_mps: f64, v0_mps: f64, speeds: &[f64]) -> (Vec<f64>, f64) {
        let a = self.params.lateral_check_start_accel_mps2;
        let mut lateral_speeds: Vec<f64> = speeds
            .iter()
            .enumerate()
            .map(|(k, vk)| vk.max((v_mps + a * k as f64 * DT_SECS).min(v0_mps)))
            .collect();
        let mut reach: f64 = lateral_speeds.iter().sum::<f64>() * DT_SECS;
        while reach < LATERAL_CHECK_M {
            let v_end = lateral_speeds.last().copied().unwrap_or(v0_mps).max(1.0);
            lateral_speeds.push(v_end);
            reach += v_end * DT_SECS;
        }
        (lateral_speeds, reach)
    }

    /// Speed caps for the curvatures the lateral law commands along the footprint check, where
    /// they are tighter than [`STEERED_CURVE_FROM_PER_M`]: `(distance, speed)` at the lateral
    /// acceleration of the curve speed.
    fn steered_curve_caps(&self, kappas: &[f64], speeds: &[f64]) -> Vec<(f64, f64)> {
        let mut out = Vec::new();
        let mut travelled = 0.0;
        for (k, v) in kappas.iter().zip(speeds) {
            if k.abs() > STEERED_CURVE_FROM_PER_M {
                out.push((travelled, (self.params.lateral_accel_mps2 / k.abs()).sqrt()));
            }
            travelled += v * DT_SECS;
        }
        out
    }

    /// What stands still near the path within `reach_m`: parked cars, a queue's tail, waiting
    /// pedestrians, padded by their clearance. The leader check sees only what is in the lane; a
    /// turn that swings wide sees more.
    fn standing_boxes(&self, obs: &Observation<'_>, reach_m: f64) -> Vec<OrientedBox> {
        let p = &self.params;
        let ego_at = obs.ego.position();
        obs.traffic
            .agents
            .iter()
            .filter(|a| {
                a.speed_mps < p.standing_below_mps
                    && (a.center - ego_at).norm() < reach_m + obs.params.length_m + a.length_m
            })
            .filter(|a| {
                // One standing in our lane the way we go is a leader: the leader check stops
                // behind it, and no offset gets past it.
                let f = obs.route.centerline.project_window(
                    a.center,
                    obs.progress_m,
                    obs.progress_m + reach_m + a.length_m,
                );
                !(f.d_m.abs() < p.in_lane_within_m
                    && wrap_angle(a.heading_rad - obs.route.centerline.heading_at(f.s_m)).abs()
                        < p.along_within_rad)
            })
            .map(|a| {
                let pad = if matches!(a.class, AgentClass::Pedestrian) {
                    STANDING_PEDESTRIAN_CLEARANCE_M
                } else {
                    STANDING_CLEARANCE_M
                };
                OrientedBox {
                    length_m: a.length_m + 2.0 * pad,
                    width_m: a.width_m + 2.0 * pad,
                    ..a.footprint()
                }
            })
            .collect()
    }

    /// Stage 4, footprint and offset search: track the centreline, or the nearest offset from
    /// it (the current one first) whose predicted footprint stays on the road and clear of
    /// standing agents, or else the one that strays least.
    fn choose_offset(
        &self,
        obs: &Observation<'_>,
        lateral_speeds: &[f64],
        reach_m: f64,
        hold_lane: Option<LaneId>,
    ) -> (Offset, Prediction) {
        let p = &self.params;
        let v = obs.ego.speed_mps;
        let area = obs
            .drivable
            .near(obs.ego.position(), reach_m + obs.params.length_m + 10.0);
        let standing = self.standing_boxes(obs, reach_m);
        let mut best: Option<(f64, Offset, Prediction)> = None;
        let mut tried = Vec::new();
        // The offset held so far, its far end easing back to the centreline.
        let far = self.offset.far_m;
        let held = Offset {
            near_m: self.offset.at(v * DT_SECS),
            far_m: far - far.signum() * far.abs().min(p.offset_ease_m_per_step),
        };
        let grid = OFFSETS_M.iter().flat_map(|n| {
            OFFSETS_M.iter().map(|f| Offset {
                near_m: *n,
                far_m: *f,
            })
        });
        for o in [held, Offset::default()].into_iter().chain(grid) {
            if tried.contains(&o) {
                continue;
            }
            tried.push(o);
            let pred = self.predict(obs, &area, &standing, lateral_speeds, o, hold_lane);
            // In centimetres, plus a cost per metre of change: smaller differences are no
            // reason to leave the centreline or to switch offsets. Meeting a standing agent
            // costs more than any stray.
            let cost = (pred.worst_m * 100.0).ceil() / 100.0
                + p.offset_change_cost_per_m
                    * ((o.near_m - held.near_m).abs() + (o.far_m - held.far_m).abs())
                + if pred.hit_at_m.is_some() {
                    p.standing_hit_cost
                } else {
                    0.0
                };
            if pred.worst_m == 0.0 && pred.hit_at_m.is_none() && tried.len() <= 2 {
                best = Some((0.0, o, pred));
                break;
            }
            if best.as_ref().is_none_or(|(c, _, _)| cost < *c) {
                best = Some((cost, o, pred));
            }
        }
        best.map_or_else(
            || {
                (
                    held,
                    self.predict(obs, &area, &standing, lateral_speeds, held, hold_lane),
                )
            },
            |(_, o, p)| (o, p),
        )
    }
}

impl Driver for Expert {
    fn name(&self) -> &str {
        "expert"
    }

    fn begin_episode(&mut self, start: &EpisodeStart<'_>) -> Result<(), DriverError> {
        self.links = Self::route_links(start.map, start.route);
        self.stopped_at.clear();
        self.light_since.clear();
        self.last_headings.clear();
        self.steer = SteerModel::default();
        self.offset = Offset::default();
        self.last_pose = None;
        self.waiting_for = None;
        Ok(())
    }

    fn waiting_for(&self) -> Option<WaitFor> {
        self.waiting_for.clone()
    }

    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError> {
        let yaw_rates = self.yaw_rates(obs);
        self.sync_steering(obs);
        let v = obs.ego.speed_mps;
        let v0 = self.desired_speed(obs, obs.progress_m);
        let mut constraints = self.link_constraints(obs, &yaw_rates);
        let hold_lane = self.lane_change_hold(obs, &mut constraints);
        let (mut accels, speeds) = self.speed_profile(v, v0, &constraints);
        let (lateral_speeds, reach_m) = self.lateral_speeds(v, v0, &speeds);
        let (offset, pred) = self.choose_offset(obs, &lateral_speeds, reach_m, hold_lane);
        // Off its line the car drives the curve it steers, not the centreline's: coming back
        // after a turn it could not follow (a kink of real lane geometry), the commands bend
        // tighter than the line, and at the line's speed the steering lag swings the car across
        // its lane and off its route.
        let off_line_m = obs
            .route
            .centerline
            .project_window(
                obs.ego.position(),
                obs.progress_m - 2.0,
                obs.progress_m + 5.0,
            )
            .d_m
            - offset.near_m;
        if off_line_m.abs() > OFF_LINE_M {
            constraints
                .caps
                .extend(self.steered_curve_caps(&pred.kappas, &lateral_speeds));
            accels = self.speed_profile(v, v0, &constraints).0;
        }
        let mut kappas = pred.kappas;
        kappas.resize(HORIZON, kappas.last().copied().unwrap_or(0.0));
        // No way past something standing: stop short of it, as behind a leader.
        if let Some(d) = pred.hit_at_m {
            constraints.push((self.stop_gap_m(d), 0.0), Hold::StandingBeside);
            accels = self.speed_profile(v, v0, &constraints).0;
        }
        self.offset = offset;
        self.waiting_for = (v < STANDING_MPS && accels[0] <= 0.0)
            .then(|| constraints.binding().map(Hold::to_wait))
            .flatten();
        let controls: Vec<Control> = accels
            .iter()
            .zip(&kappas)
            .map(|(a, k)| {
                Control {
                    accel_mps2: *a,
                    kappa_per_m: *k,
                }
                .clamped()
            })
            .collect();
        self.steer.advance(
            controls[0].kappa_per_m,
            obs.ego.position(),
            obs.ego.heading_rad,
            v,
        );
        Ok(Plan::new(controls))
    }
}
