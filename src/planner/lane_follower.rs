//! A simple non-learned driver: pure pursuit on the route centreline and IDM towards the speed
//! limit behind whatever occupies the route corridor ahead. It does not read lights or yield by
//! prediction; the privileged expert does. It serves tests and `--driver lane`.
use super::follow::{Idm, leader_gap, pursuit_kappa};
use crate::geom::wrap_angle;
use crate::protocol::HORIZON;
use crate::sim::{Driver, DriverError, EpisodeStart, Observation, Plan};
use crate::vehicle::Control;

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

    /// Nothing carries over between steps.
    fn begin_episode(&mut self, _start: &EpisodeStart<'_>) -> Result<(), DriverError> {
        Ok(())
    }

    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError> {
        let v = obs.ego.speed_mps;
        let lookahead = (4.0 + 0.8 * v).clamp(5.0, 25.0);
        let target = obs.route.centerline.point_at(obs.progress_m + lookahead);
        let kappa = pursuit_kappa(obs.ego.position(), obs.ego.heading_rad, target);
        let v0 = self.desired_speed(obs);
        let idm = Idm {
            headway_secs: self.headway_secs,
            min_gap_m: self.min_gap_m,
            comfortable_decel_mps2: 2.0,
        };
        let accel = match leader_gap(obs, 60.0, self.corridor_half_width_m, false) {
            Some((gap_m, lead_mps)) => idm.accel_mps2(v, v0, gap_m, lead_mps),
            None => Idm::free_road_accel_mps2(v, v0),
        };
        let c = Control {
            accel_mps2: accel,
            kappa_per_m: kappa,
        }
        .clamped();
        Ok(Plan::new(vec![c; HORIZON]))
    }
}
