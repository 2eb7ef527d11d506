//! The ego vehicle: its parameters and the kinematic bicycle driven by (acceleration,
//! curvature). The reference point is the box centre; curvature is that of the centre's path.

use crate::geom::{Pose2, Vec2, v2};
use crate::protocol::{ACCEL_MAX_MPS2, ACCEL_MIN_MPS2, DT_SECS, KAPPA_MAX_PER_M};

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct VehicleParams {
    pub length_m: f64,
    pub width_m: f64,
    pub wheelbase_m: f64,
    pub mass_kg: f64,
    pub max_speed_mps: f64,
}

impl VehicleParams {
    /// A mid-size SUV like the paper's Lexus RX 350h.
    pub const fn mid_size_suv() -> Self {
        Self {
            length_m: 4.89,
            width_m: 1.90,
            wheelbase_m: 2.79,
            mass_kg: 2000.0,
            max_speed_mps: 40.0,
        }
    }
}

/// The ego's kinematic state.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EgoState {
    pub x_m: f64,
    pub y_m: f64,
    pub heading_rad: f64,
    pub speed_mps: f64,
}

impl EgoState {
    pub fn position(&self) -> Vec2 {
        v2(self.x_m, self.y_m)
    }

    pub fn pose(&self) -> Pose2 {
        Pose2 {
            x_m: self.x_m,
            y_m: self.y_m,
            heading_rad: self.heading_rad,
        }
    }
}

/// One control: longitudinal acceleration and path curvature.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Control {
    pub accel_mps2: f64,
    pub kappa_per_m: f64,
}

impl Control {
    /// Clamped to the paper's bounds; NaN becomes a full stop request with no steering.
    pub fn clamped(self) -> Control {
        let a = if self.accel_mps2.is_finite() {
            self.accel_mps2.clamp(ACCEL_MIN_MPS2, ACCEL_MAX_MPS2)
        } else {
            ACCEL_MIN_MPS2
        };
        let k = if self.kappa_per_m.is_finite() {
            self.kappa_per_m.clamp(-KAPPA_MAX_PER_M, KAPPA_MAX_PER_M)
        } else {
            0.0
        };
        Control {
            accel_mps2: a,
            kappa_per_m: k,
        }
    }
}

/// Advances the kinematic bicycle by `dt_secs`, exactly for constant (a, kappa) along an arc
/// (speed clipped at zero and at the maximum).
pub fn bicycle_step(s: &EgoState, c: Control, dt_secs: f64, max_speed_mps: f64) -> EgoState {
    let v1 = (s.speed_mps + c.accel_mps2 * dt_secs).clamp(0.0, max_speed_mps);
    // Distance travelled: the mean speed over the step (exact when no clipping happens).
    let ds = 0.5 * (s.speed_mps + v1) * dt_secs;
    let dtheta = c.kappa_per_m * ds;
    let (x, y) = if dtheta.abs() < 1e-9 {
        (
            s.x_m + ds * s.heading_rad.cos(),
            s.y_m + ds * s.heading_rad.sin(),
        )
    } else {
        let r = 1.0 / c.kappa_per_m;
        (
            s.x_m + r * ((s.heading_rad + dtheta).sin() - s.heading_rad.sin()),
            s.y_m - r * ((s.heading_rad + dtheta).cos() - s.heading_rad.cos()),
        )
    };
    EgoState {
        x_m: x,
        y_m: y,
        heading_rad: crate::geom::wrap_angle(s.heading_rad + dtheta),
        speed_mps: v1,
    }
}

/// The poses a plan of controls leads to (the predicted trajectory).
pub fn rollout(
    start: &EgoState,
    controls: &[Control],
    dt_secs: f64,
    max_speed_mps: f64,
) -> Vec<EgoState> {
    let mut out = Vec::with_capacity(controls.len());
    let mut s = *start;
    for c in controls {
        s = bicycle_step(&s, c.clamped(), dt_secs, max_speed_mps);
        out.push(s);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_curvature_traces_a_closed_form_circle() {
        let start = EgoState {
            x_m: 0.0,
            y_m: 0.0,
            heading_rad: 0.0,
            speed_mps: 10.0,
        };
        let kappa = 0.05; // radius 20 m
        let path = rollout(
            &start,
            &vec![
                Control {
                    accel_mps2: 0.0,
                    kappa_per_m: kappa
                };
                200
            ],
            DT_SECS,
            40.0,
        );
        for (i, s) in path.iter().enumerate() {
            let t = (i + 1) as f64 * DT_SECS;
            let theta = 10.0 * t * kappa;
            let (x, y) = (theta.sin() / kappa, (1.0 - theta.cos()) / kappa);
            assert!(
                (s.x_m - x).abs() < 1e-9 && (s.y_m - y).abs() < 1e-9,
                "step {i}: {s:?} vs ({x}, {y})"
            );
        }
    }

    #[test]
    fn braking_stops_at_zero_and_covers_v2_over_2a() {
        let start = EgoState {
            x_m: 0.0,
            y_m: 0.0,
            heading_rad: 0.0,
            speed_mps: 12.0,
        };
        let path = rollout(
            &start,
            &vec![
                Control {
                    accel_mps2: -3.0,
                    kappa_per_m: 0.0
                };
                100
            ],
            DT_SECS,
            40.0,
        );
        let last = path.last().expect("path");
        assert_eq!(last.speed_mps, 0.0);
        assert!((last.x_m - 12.0 * 12.0 / 6.0).abs() < 1e-9, "{}", last.x_m);
    }

    #[test]
    fn controls_are_clamped_and_nan_is_safe() {
        let c = Control {
            accel_mps2: 9.0,
            kappa_per_m: -1.0,
        }
        .clamped();
        assert_eq!(
            (c.accel_mps2, c.kappa_per_m),
            (ACCEL_MAX_MPS2, -KAPPA_MAX_PER_M)
        );
        let c = Control {
            accel_mps2: f64::NAN,
            kappa_per_m: f64::NAN,
        }
        .clamped();
        assert_eq!((c.accel_mps2, c.kappa_per_m), (ACCEL_MIN_MPS2, 0.0));
    }
}

pub mod learned;
pub mod plant;

/// What moves the ego in closed loop: the kinematic bicycle, the plant, or the learned model.
pub trait VehicleModel {
    fn name(&self) -> &str;
    /// Starts from `s` at rest in its dynamic states (no yaw rate, no slip, no pending command).
    fn reset(&mut self, s: &EgoState);
    /// Applies `c` for `dt_secs` and returns the new state.
    fn step(&mut self, c: Control, dt_secs: f64) -> Result<EgoState, VehicleError>;
}

#[derive(Debug, thiserror::Error)]
pub enum VehicleError {
    #[error("{model}: {cause}")]
    Model { model: String, cause: String },
}

/// The kinematic bicycle as a [`VehicleModel`].
#[derive(Debug, Clone)]
pub struct Kinematic {
    pub state: EgoState,
    pub max_speed_mps: f64,
}

impl Kinematic {
    pub fn new(params: &VehicleParams) -> Self {
        Self {
            state: EgoState {
                x_m: 0.0,
                y_m: 0.0,
                heading_rad: 0.0,
                speed_mps: 0.0,
            },
            max_speed_mps: params.max_speed_mps,
        }
    }
}

impl VehicleModel for Kinematic {
    fn name(&self) -> &str {
        "kinematic"
    }
    fn reset(&mut self, s: &EgoState) {
        self.state = *s;
    }
    fn step(&mut self, c: Control, dt_secs: f64) -> Result<EgoState, VehicleError> {
        self.state = bicycle_step(&self.state, c, dt_secs, self.max_speed_mps);
        Ok(self.state)
    }
}

impl VehicleModel for plant::Plant {
    fn name(&self) -> &str {
        "plant"
    }
    fn reset(&mut self, s: &EgoState) {
        *self = plant::Plant::new(self.params, s, DT_SECS);
    }
    fn step(&mut self, c: Control, dt_secs: f64) -> Result<EgoState, VehicleError> {
        plant::Plant::step(self, c, dt_secs);
        Ok(self.state())
    }
}

/// The ego's vehicle models: the deep dynamics model (as in the paper), the reference plant it
/// was trained on, or the kinematic bicycle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum VehicleKind {
    Learned,
    Plant,
    Kinematic,
}

names!(VehicleKind { Learned => "learned", Plant => "plant", Kinematic => "kinematic" });

/// The ego's vehicle model of `kind`; the learned one is loaded from `dynamics_dir`.
pub fn by_kind(
    kind: VehicleKind,
    dynamics_dir: &std::path::Path,
) -> Result<Box<dyn VehicleModel>, learned::DynamicsError> {
    let params = VehicleParams::mid_size_suv();
    Ok(match kind {
        VehicleKind::Kinematic => Box::new(Kinematic::new(&params)),
        VehicleKind::Plant => Box::new(plant::Plant::new(
            plant::PlantParams::suv(),
            &EgoState {
                x_m: 0.0,
                y_m: 0.0,
                heading_rad: 0.0,
                speed_mps: 0.0,
            },
            DT_SECS,
        )),
        VehicleKind::Learned => Box::new(learned::LearnedDynamics::load(dynamics_dir)?),
    })
}
