//! The reference plant: a stand-in for the real test car (a mid-size SUV), against which the
//! learned dynamics model is trained and judged. A dynamic single-track model with saturating
//! linear tyres, blended into the kinematic model at walking speed; longitudinal actuator lag
//! and dead time; steering lag and rate limit; aerodynamic drag and rolling resistance; and
//! acceleration limits. Integrated in 5 ms substeps. The reference point is the centre of
//! gravity, taken as the box centre.
use std::collections::VecDeque;

use super::{Control, EgoState, VehicleParams};
use crate::geom::{Pose2, v2};

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlantParams {
    pub mass_kg: f64,
    pub yaw_inertia_kgm2: f64,
    /// CG to front and rear axle, m (they sum to the wheelbase).
    pub lf_m: f64,
    pub lr_m: f64,
    /// Cornering stiffness per axle, N/rad.
    pub cf_n_per_rad: f64,
    pub cr_n_per_rad: f64,
    /// Tyre-road friction: lateral forces saturate at mu * normal load.
    pub mu: f64,
    /// First-order lag of the delivered acceleration, s.
    pub accel_lag_secs: f64,
    /// Dead time before a command acts, s.
    pub dead_time_secs: f64,
    /// First-order lag of the road-wheel angle, s.
    pub steer_lag_secs: f64,
    pub steer_rate_max_rad_per_s: f64,
    pub steer_max_rad: f64,
    /// 0.5 * rho * Cd * A, kg/m.
    pub drag_coeff_kg_per_m: f64,
    pub rolling_coeff: f64,
    /// Limits of the delivered acceleration, m/s^2.
    pub accel_min_mps2: f64,
    pub accel_max_mps2: f64,
}

impl PlantParams {
    /// The ego (a 2000 kg SUV with a 2.79 m wheelbase, [`VehicleParams::mid_size_suv`]) with
    /// its centre of gravity 1.25 m behind the front axle.
    pub const fn suv() -> Self {
        const CAR: VehicleParams = VehicleParams::mid_size_suv();
        const LF_M: f64 = 1.25;
        Self {
            mass_kg: CAR.mass_kg,
            yaw_inertia_kgm2: 3800.0,
            lf_m: LF_M,
            lr_m: CAR.wheelbase_m - LF_M,
            cf_n_per_rad: 90_000.0,
            cr_n_per_rad: 110_000.0,
            mu: 0.9,
            accel_lag_secs: 0.25,
            dead_time_secs: 0.1,
            steer_lag_secs: 0.12,
            steer_rate_max_rad_per_s: 0.6,
            steer_max_rad: 0.6,
            drag_coeff_kg_per_m: 0.55,
            rolling_coeff: 0.012,
            accel_min_mps2: -8.0,
            accel_max_mps2: 3.0,
        }
    }
    pub fn wheelbase_m(&self) -> f64 {
        self.lf_m + self.lr_m
    }
}

const G: f64 = 9.81;
const SUBSTEPS: usize = 10;

/// The plant's full state.
#[derive(Debug, Clone, PartialEq)]
pub struct Plant {
    pub params: PlantParams,
    pub x_m: f64,
    pub y_m: f64,
    pub heading_rad: f64,
    /// Body-frame velocities and yaw rate.
    pub vx_mps: f64,
    pub vy_mps: f64,
    pub yaw_rate_rad_per_s: f64,
    pub steer_rad: f64,
    /// Delivered acceleration before resistances.
    pub accel_mps2: f64,
    /// Commands waiting out the dead time.
    queue: VecDeque<Control>,
}

impl Plant {
    pub fn new(params: PlantParams, s: &EgoState, dt_secs: f64) -> Self {
        let delay = (params.dead_time_secs / dt_secs).round() as usize;
        Self {
            params,
            x_m: s.x_m,
            y_m: s.y_m,
            heading_rad: s.heading_rad,
            vx_mps: s.speed_mps,
            vy_mps: 0.0,
            yaw_rate_rad_per_s: 0.0,
            steer_rad: 0.0,
            accel_mps2: 0.0,
            queue: std::iter::repeat_n(Control::default(), delay).collect(),
        }
    }

    pub fn state(&self) -> EgoState {
        EgoState {
            x_m: self.x_m,
            y_m: self.y_m,
            heading_rad: self.heading_rad,
            speed_mps: self.vx_mps.hypot(self.vy_mps),
        }
    }

    /// Applies `command` (after the dead time) for `dt_secs`.
    pub fn step(&mut self, command: Control, dt_secs: f64) {
        let p = self.params;
        self.queue.push_back(command);
        let c = self.queue.pop_front().unwrap_or_default();
        let steer_cmd = (p.wheelbase_m() * c.kappa_per_m)
            .atan()
            .clamp(-p.steer_max_rad, p.steer_max_rad);
        let h = dt_secs / SUBSTEPS as f64;
        let (fzf, fzr) = (
            p.mass_kg * G * p.lr_m / p.wheelbase_m(),
            p.mass_kg * G * p.lf_m / p.wheelbase_m(),
        );
        for _ in 0..SUBSTEPS {
            let dsteer = ((steer_cmd - self.steer_rad) / p.steer_lag_secs)
                .clamp(-p.steer_rate_max_rad_per_s, p.steer_rate_max_rad_per_s);
            self.steer_rad += dsteer * h;
            self.accel_mps2 += (c.accel_mps2 - self.accel_mps2) / p.accel_lag_secs * h;
            self.accel_mps2 = self.accel_mps2.clamp(p.accel_min_mps2, p.accel_max_mps2);
            let v = self.vx_mps;
            let resist = if v > 0.0 {
                (p.drag_coeff_kg_per_m * v * v) / p.mass_kg + p.rolling_coeff * G
            } else {
                0.0
            };
            let ax = self.accel_mps2 - resist;
            // Dynamic single-track above 3 m/s, kinematic below 1.5 m/s, blended between.
            let w = ((v - 1.5) / 1.5).clamp(0.0, 1.0);
            let (mut dvy_dyn, mut dr_dyn) = (0.0, 0.0);
            if w > 0.0 {
                let af = self.steer_rad
                    - ((self.vy_mps + p.lf_m * self.yaw_rate_rad_per_s) / v.max(0.1)).atan();
                let ar = -((self.vy_mps - p.lr_m * self.yaw_rate_rad_per_s) / v.max(0.1)).atan();
                let fyf = (p.cf_n_per_rad * af).clamp(-p.mu * fzf, p.mu * fzf);
                let fyr = (p.cr_n_per_rad * ar).clamp(-p.mu * fzr, p.mu * fzr);
                dvy_dyn =
                    (fyf * self.steer_rad.cos() + fyr) / p.mass_kg - v * self.yaw_rate_rad_per_s;
                dr_dyn = (p.lf_m * fyf * self.steer_rad.cos() - p.lr_m * fyr) / p.yaw_inertia_kgm2;
            }
            let vx_new = (v + (ax + self.vy_mps * self.yaw_rate_rad_per_s * w) * h).max(0.0);
            let r_kin = vx_new * self.steer_rad.tan() / p.wheelbase_m();
            let vy_kin = r_kin * p.lr_m;
            let vy_dyn = self.vy_mps + dvy_dyn * h;
            let r_dyn = self.yaw_rate_rad_per_s + dr_dyn * h;
            self.vy_mps = w * vy_dyn + (1.0 - w) * vy_kin;
            self.yaw_rate_rad_per_s = w * r_dyn + (1.0 - w) * r_kin;
            self.vx_mps = vx_new;
            let pose = Pose2 {
                x_m: self.x_m,
                y_m: self.y_m,
                heading_rad: self.heading_rad,
            };
            let v_world = pose.world_from_ego_dir(v2(self.vx_mps, self.vy_mps));
            self.x_m += v_world.x * h;
            self.y_m += v_world.y * h;
            self.heading_rad =
                crate::geom::wrap_angle(self.heading_rad + self.yaw_rate_rad_per_s * h);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::DT_SECS;

    #[test]
    fn the_plant_is_the_ego_vehicle() {
        let (plant, car) = (PlantParams::suv(), VehicleParams::mid_size_suv());
        assert_eq!(
            (plant.mass_kg, plant.wheelbase_m()),
            (car.mass_kg, car.wheelbase_m)
        );
        assert_eq!(plant.lr_m, 1.54);
    }

    fn run(start_speed: f64, c: Control, steps: usize) -> Plant {
        let mut p = Plant::new(
            PlantParams::suv(),
            &EgoState {
                x_m: 0.0,
                y_m: 0.0,
                heading_rad: 0.0,
                speed_mps: start_speed,
            },
            DT_SECS,
        );
        for _ in 0..steps {
            p.step(c, DT_SECS);
        }
        p
    }

    #[test]
    fn braking_from_20_mps_stops_in_a_bit_more_than_the_ideal_distance() {
        let p = run(
            20.0,
            Control {
                accel_mps2: -3.0,
                kappa_per_m: 0.0,
            },
            400,
        );
        assert_eq!(p.vx_mps, 0.0);
        // v^2 / 2a = 66.7 m; dead time and lag add about v * (0.1 + 0.25) = 7 m, drag and
        // rolling resistance take some back.
        assert!(
            (66.0..76.0).contains(&p.x_m),
            "stopped after {:.1} m",
            p.x_m
        );
    }

    #[test]
    fn steady_state_turning_matches_the_commanded_curvature_at_low_lateral_acceleration() {
        // 10 m/s on a 50 m radius: 2 m/s^2 lateral, well inside the tyres' linear range.
        let p = run(
            10.0,
            Control {
                accel_mps2: 0.3,
                kappa_per_m: 0.02,
            },
            300,
        );
        let kappa = p.yaw_rate_rad_per_s / p.vx_mps;
        assert!((kappa - 0.02).abs() < 0.004, "path curvature {kappa}");
        // Understeer: the SUV turns a little less than the kinematic command.
        assert!(kappa < 0.02);
    }

    #[test]
    fn commands_act_after_the_dead_time() {
        let mut p = Plant::new(
            PlantParams::suv(),
            &EgoState {
                x_m: 0.0,
                y_m: 0.0,
                heading_rad: 0.0,
                speed_mps: 10.0,
            },
            DT_SECS,
        );
        p.step(
            Control {
                accel_mps2: 2.0,
                kappa_per_m: 0.0,
            },
            DT_SECS,
        );
        p.step(
            Control {
                accel_mps2: 2.0,
                kappa_per_m: 0.0,
            },
            DT_SECS,
        );
        assert_eq!(p.accel_mps2, 0.0, "nothing delivered within 0.1 s");
        p.step(
            Control {
                accel_mps2: 2.0,
                kappa_per_m: 0.0,
            },
            DT_SECS,
        );
        assert!(p.accel_mps2 > 0.0);
    }
}
