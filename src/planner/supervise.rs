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

/// Why the expert took the wheel, in the order they matter. A learner that brakes too little
/// closes on a leader, a queue or a stop line too fast: the rear-end collisions that are most of
/// the learned planner's at-fault crashes. One that steers apart leaves its lane: the drivable
/// area it misses. One that stands where the expert would drive off times out. When one step
/// trips several, the first of these names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TakeoverReason {
    /// The learner's first acceleration exceeds the expert's by more than the margin.
    BrakesTooLittle,
    /// The two first curvatures differ by more than the margin.
    SteersApart,
    /// The ego stands and the expert would accelerate by more than the margin above it.
    Stands,
}

names!(TakeoverReason {
    BrakesTooLittle => "brakes_too_little",
    SteersApart => "steers_apart",
    Stands => "stands",
});

/// How often the expert took over in one attempt or a whole collection: the takeovers that began
/// (the expert was not driving the step before) by the reason that began them, and the steps the
/// expert drove, of all steps.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct TakeoverTally {
    pub began: std::collections::BTreeMap<TakeoverReason, u64>,
    pub expert_steps: u64,
    pub steps: u64,
}

impl TakeoverTally {
    pub fn add(&mut self, other: &TakeoverTally) {
        for (r, n) in &other.began {
            *self.began.entry(*r).or_insert(0) += n;
        }
        self.expert_steps += other.expert_steps;
        self.steps += other.steps;
    }
}

/// The learner drives under the expert's supervision; the expert's control is the label.
#[derive(Debug)]
pub struct Supervised<L, E> {
    pub learner: L,
    pub expert: E,
    pub cfg: Takeover,
    hold_left: u32,
    tally: TakeoverTally,
}

impl<L: Driver, E: Driver> Supervised<L, E> {
    pub fn new(learner: L, expert: E, cfg: Takeover) -> Self {
        Self {
            learner,
            expert,
            cfg,
            hold_left: 0,
            tally: TakeoverTally::default(),
        }
    }

    /// The takeovers of the episode so far ([`Driver::begin_episode`] starts a new one).
    pub fn tally(&self) -> &TakeoverTally {
        &self.tally
    }

    /// Why the expert would take over at these first controls and speed, if it would.
    fn reason(&self, expert: Control, learner: Control, speed_mps: f64) -> Option<TakeoverReason> {
        let stalls = self.cfg.stall_accel_margin_mps2.is_some_and(|m| {
            speed_mps < STALL_SPEED_MPS && expert.accel_mps2 - learner.accel_mps2 > m
        });
        if learner.accel_mps2 - expert.accel_mps2 > self.cfg.accel_margin_mps2 {
            Some(TakeoverReason::BrakesTooLittle)
        } else if (learner.kappa_per_m - expert.kappa_per_m).abs() > self.cfg.kappa_margin_per_m {
            Some(TakeoverReason::SteersApart)
        } else if stalls {
            Some(TakeoverReason::Stands)
        } else {
            None
        }
    }

    /// Whether the expert drives this step, given both first controls and the ego's speed.
    fn expert_drives(&mut self, expert: Control, learner: Control, speed_mps: f64) -> bool {
        self.tally.steps += 1;
        if let Some(reason) = self.reason(expert, learner, speed_mps) {
            if self.hold_left == 0 {
                *self.tally.began.entry(reason).or_insert(0) += 1;
            }
            self.hold_left = self.cfg.hold_steps.max(1);
        }
        if self.hold_left == 0 {
            return false;
        }
        self.hold_left -= 1;
        self.tally.expert_steps += 1;
        true
    }
}

impl<L: Driver, E: Driver> Driver for Supervised<L, E> {
    fn name(&self) -> &str {
        self.learner.name()
    }

    fn begin_episode(&mut self, start: &EpisodeStart<'_>) -> Result<(), DriverError> {
        self.hold_left = 0;
        self.tally = TakeoverTally::default();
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
        // One takeover began (the second disagreement fell inside the hold), for 5 of 7 steps.
        let t = s.tally();
        assert_eq!(t.began.get(&TakeoverReason::BrakesTooLittle), Some(&1));
        assert_eq!((t.expert_steps, t.steps), (5, 7));
    }

    #[test]
    fn each_takeover_is_named_by_the_first_reason_it_trips() {
        let mut s = Supervised::new(Unused, Unused, Takeover::default());
        let steps = [
            // Coasting and steering apart at once: braking too little names it.
            (c(-2.0, 0.0), c(0.0, 0.1), 5.0),
            (c(0.0, 0.0), c(0.0, 0.0), 5.0),
        ];
        for (e, l, v) in steps {
            s.expert_drives(e, l, v);
        }
        for _ in 0..30 {
            s.expert_drives(c(0.0, 0.0), c(0.0, 0.0), 5.0);
        }
        s.expert_drives(c(0.0, 0.0), c(0.0, -0.04), 5.0);
        for _ in 0..30 {
            s.expert_drives(c(0.0, 0.0), c(0.0, 0.0), 5.0);
        }
        s.expert_drives(c(1.5, 0.0), c(-0.5, 0.0), 0.0);
        let mut want = std::collections::BTreeMap::new();
        want.insert(TakeoverReason::BrakesTooLittle, 1);
        want.insert(TakeoverReason::SteersApart, 1);
        want.insert(TakeoverReason::Stands, 1);
        assert_eq!(s.tally().began, want);
        // Two full holds of 20 steps, and the last takeover's first step.
        assert_eq!(s.tally().expert_steps, 2 * 20 + 1);
        let mut sum = s.tally().clone();
        sum.add(s.tally());
        assert_eq!(sum.began.get(&TakeoverReason::Stands), Some(&2));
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
