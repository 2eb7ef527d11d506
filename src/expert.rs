//! The privileged rule-based expert that drives data collection. It sees everything: every
//! agent's pose, speed and (from the previous frame) yaw rate, the light states, and the link
//! state of each of its own connections.
//!
//! - Lateral: curvature feedforward from the route centreline plus feedback on heading and
//!   lateral error over a speed-dependent preview (a linearized pure pursuit that does not cut
//!   corners).
//! - Longitudinal: IDM towards the speed limit (and a curve speed), behind the tightest of: the
//!   leader in its route corridor; a red light, or a yellow one it can stop for; a stop sign until
//!   it has stopped; and, on minor links (yield, stop, roundabout entries), the line while any
//!   agent's predicted path crosses its own path through the junction before it would clear it.
//! - Output: (a, kappa) clamped to a in [-3, 2] m/s^2 and kappa in [-0.2, 0.2] 1/m, and a
//!   64-step plan from rolling the same policy forward against the frozen constraints.
use std::collections::HashMap;

use crate::geom::{Vec2, v2, wrap_angle};
use crate::map::{EdgeFunction, LinkState, Map};
use crate::planner::lane_follower::leader_gap;
use crate::sim::{Driver, DriverError, EgoRoute, HORIZON, Observation, Plan};
use crate::vehicle::{ACCEL_MAX_MPS2, Control, DT_SECS};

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
}

impl Default for ExpertParams {
    fn default() -> Self {
        Self { max_speed_mps: 36.0, headway_secs: 1.4, min_gap_m: 2.5, comfortable_decel_mps2: 2.5, lateral_accel_mps2: 2.0, conflict_margin_secs: 1.2, conflict_radius_m: 2.5 }
    }
}

/// How fast the ego gets going from a stop when it judges a gap, m/s^2 (IDM's 2.0 through the
/// car's acceleration lag).
const FROM_STOP_ACCEL_MPS2: f64 = 1.8;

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
    links_for: Option<(usize, f64)>,
    last_headings: HashMap<String, (f64, f64)>,
    stopped_at: Vec<usize>,
}

impl Expert {
    pub fn new(params: ExpertParams) -> Self {
        Self { params, ..Default::default() }
    }

    fn route_links(map: &Map, route: &EgoRoute) -> Vec<RouteLink> {
        let mut out = Vec::new();
        let lanes = &route.lanes.lanes;
        let start_of = |lane: crate::map::LaneId| route.driven.iter().find(|(l, _)| *l == lane).map(|(_, s)| *s);
        for w in lanes.windows(2) {
            let (from, next) = (w[0], w[1]);
            if map.edge(map.lane(from).edge).function != EdgeFunction::Normal || map.edge(map.lane(next).edge).function != EdgeFunction::Internal {
                continue;
            }
            let Some(c) = map.outgoing(from).find(|c| c.via == Some(next)) else { continue };
            let Some(s0) = start_of(from) else { continue };
            let s_line_m = s0 + map.lane(from).shape.length_m();
            // Through the junction: the internal lanes that follow, then a car length.
            let mut s_clear_m = s_line_m;
            for l in lanes.iter().skip_while(|l| **l != next).take_while(|l| map.edge(map.lane(**l).edge).function == EdgeFunction::Internal) {
                s_clear_m += map.lane(*l).shape.length_m();
            }
            out.push(RouteLink { s_line_m, s_clear_m: s_clear_m + 5.0, state: c.state, tl: c.tl.clone().zip(c.link_index.map(|k| k as usize)) });
        }
        out
    }

    fn kappa(&self, obs: &Observation<'_>) -> f64 {
        let line = &obs.route.centerline;
        let v = obs.ego.speed_mps;
        let preview = (3.0 + 0.6 * v).clamp(4.0, 15.0);
        let p = v2(obs.ego.x_m, obs.ego.y_m);
        let f = line.project_window(p, obs.progress_m - 2.0, obs.progress_m + 5.0);
        // Feedforward from where the car will be once the command acts (dead time and steering
        // lag of the real car: about 0.4 s).
        let s_ff = f.s_m + v * 0.4;
        let k_ref = wrap_angle(line.heading_at(s_ff + 2.5) - line.heading_at(s_ff - 2.5)) / 5.0;
        let e_head = wrap_angle(line.heading_at(f.s_m + v * DT_SECS) - obs.ego.heading_rad);
        k_ref + 2.0 * e_head / preview - 2.0 * f.d_m / (preview * preview)
    }

    fn desired_speed(&self, obs: &Observation<'_>, s_from: f64) -> f64 {
        let line = &obs.route.centerline;
        let mut v = self.params.max_speed_mps.min(obs.route.speed_limit_at(s_from));
        let mut s = s_from;
        while s < s_from + 40.0 {
            let k = wrap_angle(line.heading_at(s + 3.0) - line.heading_at(s - 3.0)).abs() / 6.0;
            let v_curve = if k > 1e-3 { (self.params.lateral_accel_mps2 / k).sqrt() } else { f64::INFINITY };
            // Slow in time for what lies ahead: v^2 = v_c^2 + 2 b d.
            let reach = (v_curve * v_curve + 2.0 * self.params.comfortable_decel_mps2 * (s - s_from)).sqrt();
            v = v.min(reach).min(obs.route.speed_limit_at(s).max(3.0) + 2.0 * self.params.comfortable_decel_mps2 * (s - s_from) / 10.0);
            s += 2.0;
        }
        v.max(2.0)
    }

    fn idm(&self, v: f64, v0: f64, gap_m: f64, lead_v: f64) -> f64 {
        let b = self.params.comfortable_decel_mps2;
        let s_star = self.params.min_gap_m + v * self.params.headway_secs + v * (v - lead_v) / (2.0 * (ACCEL_MAX_MPS2 * b).sqrt());
        ACCEL_MAX_MPS2 * (1.0 - (v / v0).powi(4) - (s_star.max(0.0) / gap_m.max(0.1)).powi(2))
    }

    /// Does any agent's predicted path come within reach of the ego's path through a link
    /// before the ego would be through it?
    fn conflict(&self, obs: &Observation<'_>, link: &RouteLink, yaw_rates: &HashMap<String, f64>) -> bool {
        let v = obs.ego.speed_mps;
        let to_clear = (link.s_clear_m - obs.progress_m).max(0.0);
        // From a stop, at 1.5 m/s^2: t = sqrt(2 d / a); moving, at the current speed.
        let t_clear = if v < 2.0 { (2.0 * to_clear / 1.5).sqrt() } else { to_clear / v } + self.params.conflict_margin_secs;
        // Each zone point with the window of time the ego's body covers it (plus the margin):
        // an agent conflicts only if it is near a point while the ego is there, not whenever it
        // crosses some part of the junction before the ego is through all of it.
        let time_to = |x: f64| {
            let x = x.max(0.0);
            if v < 2.0 { (-v + (v * v + 2.0 * FROM_STOP_ACCEL_MPS2 * x).sqrt()) / FROM_STOP_ACCEL_MPS2 } else { x / v }
        };
        let half_body = obs.params.length_m / 2.0 + self.params.conflict_radius_m;
        let margin = self.params.conflict_margin_secs;
        let zone: Vec<(Vec2, f64, f64)> = {
            let mut pts = Vec::new();
            let mut s = link.s_line_m;
            while s <= link.s_clear_m {
                let d = s - obs.progress_m;
                pts.push((obs.route.centerline.point_at(s), time_to(d - half_body) - margin, time_to(d + half_body) + margin));
                s += 1.5;
            }
            pts
        };
        let ego = v2(obs.ego.x_m, obs.ego.y_m);
        let r = self.params.conflict_radius_m;
        for a in &obs.traffic.agents {
            if (a.center - ego).norm() > 120.0 {
                continue;
            }
            // Agents in our lane before the line or past the junction, going our way, are leaders
            // (the leader check handles them), not crossers; in the junction they are crossers.
            let f = obs.route.centerline.project_window(a.center, obs.progress_m - 30.0, link.s_clear_m + 30.0);
            let along = wrap_angle(a.heading_rad - obs.route.centerline.heading_at(f.s_m)).abs() < 0.5;
            let outside_zone = f.s_m < link.s_line_m || f.s_m > link.s_clear_m;
            if f.d_m.abs() < 1.5 && along && outside_zone {
                continue;
            }
            // A standing agent conflicts only if it already stands in our path.
            if a.speed_mps < 0.5 {
                if zone.iter().any(|(z, _, _)| (z - a.center).norm() < a.width_m / 2.0 + obs.params.width_m / 2.0 + 0.3) {
                    return true;
                }
                continue;
            }
            let w = yaw_rates.get(&a.id).copied().unwrap_or(0.0);
            let (mut p, mut h) = (a.center, a.heading_rad);
            // Pedestrians and cyclists cross our path only on the roadway (a crossing, a lane);
            // walking the pavement beside our exit they are no conflict, however near.
            let vulnerable = matches!(a.class, crate::traffic::AgentClass::Pedestrian | crate::traffic::AgentClass::Bicycle);
            let reach = if vulnerable { obs.params.width_m / 2.0 + a.width_m / 2.0 + 0.5 } else { r + a.length_m / 2.0 };
            let on_roadway = |q: Vec2| obs.map.nearest_lane(q).is_some_and(|(l, f)| f.d_m.abs() <= obs.map.lane(l).width_m / 2.0);
            let dt = 0.25;
            let mut t = 0.0;
            while t <= t_clear {
                if zone.iter().any(|(z, t_in, t_out)| (*t_in..=*t_out).contains(&t) && (z - p).norm() < reach) && (!vulnerable || on_roadway(p)) {
                    return true;
                }
                p += v2(h.cos(), h.sin()) * (a.speed_mps * dt);
                h += w * dt;
                t += dt;
            }
        }
        false
    }
}

impl Driver for Expert {
    fn name(&self) -> &str {
        "expert"
    }

    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError> {
        let key = (obs.route.lanes.lanes.len(), obs.route.length_m());
        if self.links_for != Some(key) {
            self.links = Self::route_links(obs.map, obs.route);
            self.links_for = Some(key);
            self.stopped_at.clear();
            self.last_headings.clear();
        }
        // Yaw rates from the previous frame's headings.
        let mut yaw_rates = HashMap::new();
        for a in &obs.traffic.agents {
            if let Some((h0, t0)) = self.last_headings.get(&a.id)
                && obs.time_secs > *t0
            {
                yaw_rates.insert(a.id.clone(), wrap_angle(a.heading_rad - h0) / (obs.time_secs - t0));
            }
        }
        self.last_headings = obs.traffic.agents.iter().map(|a| (a.id.clone(), (a.heading_rad, obs.time_secs))).collect();

        let v = obs.ego.speed_mps;
        let v0 = self.desired_speed(obs, obs.progress_m);
        // Approach yield lines slowly enough to stop if a crossing shows up: at most 4 m/s at the
        // line (a speed cap: distance to the line, speed there).
        let front = obs.progress_m + obs.params.length_m / 2.0;
        let caps: Vec<(f64, f64)> = self
            .links
            .iter()
            .filter(|l| matches!(l.state, LinkState::Minor | LinkState::Stop | LinkState::AllWayStop | LinkState::Equal))
            .map(|l| (l.s_line_m - front, 4.0))
            .filter(|(d, _)| (0.5..80.0).contains(d))
            .collect();
        // Constraints: (gap to a virtual or real leader, its speed along the route).
        let mut constraints: Vec<(f64, f64)> = Vec::new();
        if let Some(l) = leader_gap(obs, 60.0, obs.params.width_m / 2.0 + 0.3) {
            constraints.push(l);
        }
        for (i, link) in self.links.iter().enumerate() {
            let dist = link.s_line_m - front;
            if !(-1.0..=80.0).contains(&dist) {
                continue;
            }
            // A virtual standing car whose rear is 0.5 m past the line: IDM's standstill gap then
            // brings the front to rest just before it.
            let stop_here = (dist + self.params.min_gap_m - 0.5, 0.0);
            let light = link.tl.as_ref().map(|(tl, k)| obs.traffic.lights.iter().find(|l| &l.tl_id == tl).and_then(|l| l.state.chars().nth(*k)).unwrap_or('O'));
            match light {
                Some('r' | 'R' | 's' | 'u') => {
                    if dist > -0.5 {
                        constraints.push(stop_here);
                    }
                    continue;
                }
                Some('y' | 'Y') => {
                    // Stop for yellow only where a comfortable stop is still possible.
                    if dist > v * v / (2.0 * self.params.comfortable_decel_mps2) {
                        constraints.push(stop_here);
                    }
                    continue;
                }
                Some('g' | 'G') | None if link.tl.is_some() => {
                    if matches!(light, Some('g')) && dist < 30.0 && dist > 0.0 && self.conflict(obs, link, &yaw_rates) {
                        constraints.push(stop_here);
                    }
                    continue;
                }
                _ => {}
            }
            let must_stop = matches!(link.state, LinkState::Stop | LinkState::AllWayStop);
            if must_stop && !self.stopped_at.contains(&i) {
                if dist < 2.0 && v < 0.3 {
                    self.stopped_at.push(i);
                } else if dist > -0.5 {
                    constraints.push(stop_here);
                    continue;
                }
            }
            let minor = matches!(link.state, LinkState::Minor | LinkState::Stop | LinkState::AllWayStop | LinkState::Equal);
            let look = (v * v / (2.0 * self.params.comfortable_decel_mps2) + 15.0).max(35.0);
            if minor && dist > -0.5 && dist < look && self.conflict(obs, link, &yaw_rates) {
                constraints.push(stop_here);
            }
        }
        let accel_at = |v: f64, travelled: f64| -> f64 {
            let mut a = ACCEL_MAX_MPS2 * (1.0 - (v / v0).powi(4));
            for (gap, lead_v) in &constraints {
                a = a.min(self.idm(v, v0, gap - travelled, *lead_v));
            }
            for (dist, v_line) in &caps {
                let d = dist - travelled;
                if d > 0.5 && v > *v_line {
                    a = a.min((v_line * v_line - v * v) / (2.0 * d));
                }
            }
            a
        };
        let a0 = accel_at(v, 0.0);
        let k0 = self.kappa(obs);
        let first = Control { accel_mps2: a0, kappa_per_m: k0 }.clamped();
        // The plan: the same policy rolled forward against the frozen constraints.
        let mut controls = Vec::with_capacity(HORIZON);
        controls.push(first);
        let (mut vk, mut sk) = (v, 0.0);
        let line = &obs.route.centerline;
        for _ in 1..HORIZON {
            let prev = controls[controls.len() - 1];
            let v1 = (vk + prev.accel_mps2 * DT_SECS).max(0.0);
            sk += 0.5 * (vk + v1) * DT_SECS;
            vk = v1;
            let s = obs.progress_m + sk;
            let k_ref = wrap_angle(line.heading_at(s + 2.0) - line.heading_at(s - 2.0)) / 4.0;
            controls.push(Control { accel_mps2: accel_at(vk, sk), kappa_per_m: k_ref }.clamped());
        }
        Ok(Plan { controls })
    }
}
