//! What every route-following driver needs: the leader in the route corridor, pure pursuit and
//! IDM. The lane follower and the expert share these so that they judge gaps alike.
use crate::geom::{Pose2, Vec2, wrap_angle};
use crate::protocol::ACCEL_MAX_MPS2;
use crate::sim::Observation;

/// An agent heading within this of the route's direction is merging into it, not crossing it.
const MERGE_ANGLE_RAD: f64 = 0.8;

/// The gap to the nearest agent ahead in the route corridor, and its speed along the route.
/// With `pass_static`, a static obstacle that only pokes a corner into the corridor (a car parked
/// half on the kerb, on a bend) is no leader: the caller's footprint check steers past it, or
/// stops short of it where nothing gets past.
pub fn leader_gap(
    obs: &Observation<'_>,
    look_m: f64,
    half_width_m: f64,
    pass_static: bool,
) -> Option<(f64, f64)> {
    let line = &obs.route.centerline;
    let ego = obs.ego.position();
    let mut best: Option<(f64, f64)> = None;
    for a in &obs.traffic.agents {
        if (a.center - ego).norm() > look_m + 10.0 {
            continue;
        }
        let f = line.project_window(a.center, obs.progress_m, obs.progress_m + look_m);
        if f.s_m <= obs.progress_m {
            continue;
        }
        // In the way when its near edge is within `half_width_m` of the route's centreline; or,
        // for one merging at an angle (cutting in, stopped half across from the next lane), when
        // a corner is, from the nearest such corner on.
        let route_heading = line.heading_at(f.s_m);
        let gap = if f.d_m.abs() - a.width_m / 2.0 <= half_width_m {
            f.s_m - obs.progress_m - obs.params.length_m / 2.0 - a.length_m / 2.0
        } else if pass_static && a.class == crate::traffic::AgentClass::Static {
            continue;
        } else if wrap_angle(a.heading_rad - route_heading).abs() > MERGE_ANGLE_RAD {
            // Crossing traffic (a car nosing up to its yield line) is the junction logic's
            // business: waiting for it here would deadlock with it.
            continue;
        } else {
            let corner_s = a
                .footprint()
                .corners()
                .into_iter()
                .map(|c| {
                    line.project_window(c, obs.progress_m - a.length_m, obs.progress_m + look_m)
                })
                .filter(|c| c.d_m.abs() <= half_width_m)
                .map(|c| c.s_m)
                .fold(f64::INFINITY, f64::min);
            if !corner_s.is_finite() {
                continue;
            }
            corner_s - obs.progress_m - obs.params.length_m / 2.0
        };
        let along = (a.heading_rad - route_heading).cos() * a.speed_mps;
        if best.is_none_or(|(g, _)| gap < g) {
            best = Some((gap, along.max(0.0)));
        }
    }
    best
}

/// The curvature that pure pursuit steers to reach `target` from the ego pose.
pub fn pursuit_kappa(ego: Vec2, heading_rad: f64, target: Vec2) -> f64 {
    let pose = Pose2 {
        x_m: ego.x,
        y_m: ego.y,
        heading_rad,
    };
    let d = pose.ego_from_world(target);
    let (x, y) = (d.x, d.y);
    let l2 = x * x + y * y;
    if l2 < 1e-6 { 0.0 } else { 2.0 * y / l2 }
}

/// The intelligent driver model's parameters (the acceleration is the paper's maximum).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Idm {
    pub headway_secs: f64,
    /// Standstill gap, m.
    pub min_gap_m: f64,
    pub comfortable_decel_mps2: f64,
}

impl Idm {
    /// The acceleration on a free road towards `v0_mps`.
    pub fn free_road_accel_mps2(v_mps: f64, v0_mps: f64) -> f64 {
        ACCEL_MAX_MPS2 * (1.0 - (v_mps / v0_mps).powi(4))
    }

    /// The acceleration towards `v0_mps` behind a leader `gap_m` ahead moving at `lead_mps`.
    pub fn accel_mps2(&self, v_mps: f64, v0_mps: f64, gap_m: f64, lead_mps: f64) -> f64 {
        let b = self.comfortable_decel_mps2;
        let s_star = self.min_gap_m
            + v_mps * self.headway_secs
            + v_mps * (v_mps - lead_mps) / (2.0 * (ACCEL_MAX_MPS2 * b).sqrt());
        ACCEL_MAX_MPS2
            * (1.0 - (v_mps / v0_mps).powi(4) - (s_star.max(0.0) / gap_m.max(0.1)).powi(2))
    }
}
