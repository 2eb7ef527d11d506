//! Learner-driven data collection with the expert as safety driver (HG-DAgger, Kelly et al.
//! 2019). Behaviour cloning on expert data never shows the states the learner drifts into: a
//! cloned planner that approaches a queue a little too fast is already outside the expert's
//! data, and it rear-ends the queue. Here the learner drives, the expert plans from the same
//! observation each step and is recorded as the label (`Plan::intended`), and it takes the wheel
//! when the learner brakes much less or steers much differently than it would, for a hold time
//! after the last disagreement, and when the learner stands still where the expert would drive
//! off. The data then hold the learner's own mistakes with the expert's recoveries from them.
use serde::{Deserialize, Serialize};

use crate::sim::{Driver, DriverError, EpisodeStart, Observation, Plan};
use crate::vehicle::Control;

/// When the expert takes over.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Takeover {
    /// The expert takes over when the learner's first acceleration exceeds its own by more than
    /// this: the learner brakes too little (a learner braking harder than needed is left alone,
    /// it is safe).
    pub accel_margin_mps2: f64,
    /// ... or when the two first curvatures differ by more than this.
    pub kappa_margin_per_m: f64,
    /// The expert keeps the wheel for this many steps after the last disagreement.
    pub hold_steps: u32,
    /// ... or when the ego stands (under 0.5 m/s) and the expert would accelerate by more than
    /// this above the learner: a learner that holds at a line where the expert goes waits for
    /// ever (the timeouts of the full schedule's checkpoints), and braking-only takeovers never
    /// collect those states. Absent in collections made before it: no such takeover.
    #[serde(default)]
    pub stall_accel_margin_mps2: Option<f64>,
}

/// Under this speed the ego stands, for [`Takeover::stall_accel_margin_mps2`], m/s.
pub const STALL_SPEED_MPS: f64 = 0.5;

impl Default for Takeover {
    /// 1 m/s^2 is about what separates the expert's braking for a stopped leader from the
    /// learner's coasting at the same distance; 0.03 1/m is a 1.5 m lateral offset after 10 m.
    fn default() -> Self {
        Self {
            accel_margin_mps2: 1.0,
            kappa_margin_per_m: 0.03,
            hold_steps: 20,
            stall_accel_margin_mps2: Some(0.5),
        }
    }
}

/// The learner drives under the expert's supervision; the expert's control is the label.
#[derive(Debug)]
pub struct Supervised<L, E> {
    pub learner: L,
    pub expert: E,
    pub cfg: Takeover,
    hold_left: u32,
}

impl<L: Driver, E: Driver> Supervised<L, E> {
    pub fn new(learner: L, expert: E, cfg: Takeover) -> Self {
        Self {
            learner,
            expert,
            cfg,
            hold_left: 0,
        }
    }

    /// Whether the expert drives this step, given both first controls and the ego's speed.
    fn expert_drives(&mut self, expert: Control, learner: Control, speed_mps: f64) -> bool {
        let stalls = self.cfg.stall_accel_margin_mps2.is_some_and(|m| {
            speed_mps < STALL_SPEED_MPS && expert.accel_mps2 - learner.accel_mps2 > m
        });
        let disagrees = learner.accel_mps2 - expert.accel_mps2 > self.cfg.accel_margin_mps2
            || (learner.kappa_per_m - expert.kappa_per_m).abs() > self.cfg.kappa_margin_per_m
            || stalls;
        if disagrees {
            self.hold_left = self.cfg.hold_steps.max(1);
        }
        if self.hold_left == 0 {
            return false;
        }
        self.hold_left -= 1;
        true
    }
}

impl<L: Driver, E: Driver> Driver for Supervised<L, E> {
    fn name(&self) -> &str {
        self.learner.name()
    }

    fn begin_episode(&mut self, start: &EpisodeStart<'_>) -> Result<(), DriverError> {
        self.hold_left = 0;
        self.expert.begin_episode(start)?;
        self.learner.begin_episode(start)
    }

    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError> {
        let expert = self.expert.plan(obs)?;
        let learner = self.learner.plan(obs)?;
        let (Some(e), Some(l)) = (expert.controls.first(), learner.controls.first()) else {
            return Err(DriverError {
                driver: self.name().to_owned(),
                cause: "an empty plan".to_owned(),
            });
        };
        let e = expert.intended.unwrap_or(*e);
        let mut plan = if self.expert_drives(e, *l, obs.ego.speed_mps) {
            Plan {
                // Keep the learner's raster for observers: it is what the learner saw.
                raster: learner.raster,
                ..expert
            }
        } else {
            learner
        };
        plan.intended = Some(e);
        Ok(plan)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Never planned from: the tests drive `expert_drives` directly.
    struct Unused;

    impl Driver for Unused {
        fn name(&self) -> &str {
            "unused"
        }
        fn begin_episode(&mut self, _: &EpisodeStart<'_>) -> Result<(), DriverError> {
            unreachable!("the tests call expert_drives only")
        }
        fn plan(&mut self, _: &Observation<'_>) -> Result<Plan, DriverError> {
            unreachable!("the tests call expert_drives only")
        }
    }

    fn c(accel_mps2: f64, kappa_per_m: f64) -> Control {
        Control {
            accel_mps2,
            kappa_per_m,
        }
    }

    #[test]
    fn the_expert_takes_over_for_the_hold_time_after_the_learner_brakes_too_little() {
        let cfg = Takeover {
            accel_margin_mps2: 1.0,
            kappa_margin_per_m: 0.03,
            hold_steps: 3,
            stall_accel_margin_mps2: None,
        };
        let mut s = Supervised::new(Unused, Unused, cfg);
        // The expert brakes at -2; the learner coasts at step 1 only and otherwise brakes
        // harder than the expert, which is left alone.
        let drives: Vec<bool> = (0..7)
            .map(|i| {
                let learner = if i == 1 { c(0.0, 0.0) } else { c(-2.5, 0.0) };
                s.expert_drives(c(-2.0, 0.0), learner, 5.0)
            })
            .collect();
        assert_eq!(drives, [false, true, true, true, false, false, false]);
        // A new disagreement while the expert holds restarts the hold.
        let mut s = Supervised::new(Unused, Unused, cfg);
        let drives: Vec<bool> = [0.0, -2.5, 0.0, -2.5, -2.5, -2.5, -2.5]
            .iter()
            .map(|&a| s.expert_drives(c(-2.0, 0.0), c(a, 0.0), 5.0))
            .collect();
        assert_eq!(drives, [true, true, true, true, true, false, false]);
    }

    #[test]
    fn a_learner_that_holds_where_the_expert_drives_off_hands_over() {
        let mut s = Supervised::new(Unused, Unused, Takeover::default());
        // Standing: the expert would go at +1.5, the learner holds at -0.5.
        assert!(s.expert_drives(c(1.5, 0.0), c(-0.5, 0.0), 0.0));
        // Rolling at 3 m/s the same gap is a learner braking harder than needed: left alone.
        let mut s = Supervised::new(Unused, Unused, Takeover::default());
        assert!(!s.expert_drives(c(1.5, 0.0), c(-0.5, 0.0), 3.0));
        // Standing, both about to go: no takeover.
        assert!(!s.expert_drives(c(1.5, 0.0), c(1.2, 0.0), 0.0));
        // Collections made before the trigger read without it, and it stays off there.
        let old: Takeover = serde_json::from_str(
            r#"{"accel_margin_mps2":1.0,"kappa_margin_per_m":0.03,"hold_steps":20}"#,
        )
        .expect("an old manifest's takeover");
        assert_eq!(old.stall_accel_margin_mps2, None);
        let mut s = Supervised::new(Unused, Unused, old);
        assert!(!s.expert_drives(c(1.5, 0.0), c(-0.5, 0.0), 0.0));
    }

    #[test]
    fn a_steering_disagreement_hands_over_and_a_small_one_does_not() {
        let mut s = Supervised::new(Unused, Unused, Takeover::default());
        assert!(!s.expert_drives(c(0.0, 0.0), c(0.0, 0.02), 5.0));
        assert!(s.expert_drives(c(0.0, 0.0), c(0.0, -0.04), 5.0));
    }
}
