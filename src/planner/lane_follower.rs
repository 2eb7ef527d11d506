//! A simple non-learned driver: pure pursuit on the route centreline and IDM towards the speed
//! limit behind whatever occupies the route corridor ahead. It does not read lights or yield by
//! prediction; the privileged expert does. It serves tests and `--driver lane`.
use crate::geom::{Vec2, v2, wrap_angle};
use crate::sim::{Driver, DriverError, HORIZON, Observation, Plan};
use crate::vehicle::{ACCEL_MAX_MPS2, Control};

#[derive(Debug, Clone)]
pub struct LaneFollower {
    /// Cap on the desired speed, m/s (the speed limit applies below it).
    pub max_speed_mps: f64,
    /// IDM time headway, s.
    pub headway_secs: f64,
    /// IDM standstill gap, m.
    pub min_gap_m: f64,
    /// Comfortable lateral acceleration for curve speeds, m/s^2.
    pub lateral_accel_mps2: f64,
    /// Half-width of the corridor in which an agent counts as ahead, m.
    pub corridor_half_width_m: f64,
}

impl Default for LaneFollower {
    fn default() -> Self {
        Self {
            max_speed_mps: 14.0,
            headway_secs: 1.5,
            min_gap_m: 2.5,
            lateral_accel_mps2: 2.0,
            corridor_half_width_m: 1.25,
        }
    }
}

/// The gap to the nearest agent ahead in the route corridor, and its speed along the route.
pub fn leader_gap(obs: &Observation<'_>, look_m: f64, half_width_m: f64) -> Option<(f64, f64)> {
    let line = &obs.route.centerline;
    let ego = v2(obs.ego.x_m, obs.ego.y_m);
    let mut best: Option<(f64, f64)> = None;
    for a in &obs.traffic.agents {
        if (a.center - ego).norm() > look_m + 10.0 {
            continue;
        }
        let f = line.project_window(a.center, obs.progress_m, obs.progress_m + look_m);
        // In the way when its near edge is within `half_width_m` of the route's centreline.
        if f.s_m <= obs.progress_m || f.d_m.abs() - a.width_m / 2.0 > half_width_m {
            continue;
        }
        let gap = f.s_m - obs.progress_m - obs.params.length_m / 2.0 - a.length_m / 2.0;
        let along = (a.heading_rad - line.heading_at(f.s_m)).cos() * a.speed_mps;
        if best.is_none_or(|(g, _)| gap < g) {
            best = Some((gap, along.max(0.0)));
        }
    }
    best
}

/// The curvature that pure pursuit steers to reach `target` from the ego pose.
pub fn pursuit_kappa(ego: Vec2, heading_rad: f64, target: Vec2) -> f64 {
    let d = target - ego;
    let (c, s) = (heading_rad.cos(), heading_rad.sin());
    let (x, y) = (c * d.x + s * d.y, -s * d.x + c * d.y);
    let l2 = x * x + y * y;
    if l2 < 1e-6 { 0.0 } else { 2.0 * y / l2 }
}

impl LaneFollower {
    fn desired_speed(&self, obs: &Observation<'_>) -> f64 {
        let line = &obs.route.centerline;
        let mut v = self
            .max_speed_mps
            .min(obs.route.speed_limit_at(obs.progress_m));
        // Slow for the sharpest bend within the next 30 m.
        let mut s = obs.progress_m;
        while s < obs.progress_m + 30.0 {
            let k = wrap_angle(line.heading_at(s + 5.0) - line.heading_at(s)).abs() / 5.0;
            if k > 1e-3 {
                v = v.min((self.lateral_accel_mps2 / k).sqrt());
            }
            v = v.min(obs.route.speed_limit_at(s).max(3.0));
            s += 2.5;
        }
        v.max(2.0)
    }
}

impl Driver for LaneFollower {
    fn name(&self) -> &str {
        "lane"
    }

    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError> {
        let v = obs.ego.speed_mps;
        let lookahead = (4.0 + 0.8 * v).clamp(5.0, 25.0);
        let target = obs.route.centerline.point_at(obs.progress_m + lookahead);
        let kappa = pursuit_kappa(v2(obs.ego.x_m, obs.ego.y_m), obs.ego.heading_rad, target);
        let v0 = self.desired_speed(obs);
        let b = 2.0;
        let mut accel = ACCEL_MAX_MPS2 * (1.0 - (v / v0).powi(4));
        if let Some((gap, lead_v)) = leader_gap(obs, 60.0, self.corridor_half_width_m) {
            let s_star = self.min_gap_m
                + v * self.headway_secs
                + v * (v - lead_v) / (2.0 * (ACCEL_MAX_MPS2 * b).sqrt());
            accel -= ACCEL_MAX_MPS2 * (s_star.max(0.0) / gap.max(0.1)).powi(2);
        }
        let c = Control {
            accel_mps2: accel,
            kappa_per_m: kappa,
        }
        .clamped();
        Ok(Plan {
            controls: vec![c; HORIZON],
        })
    }
}
