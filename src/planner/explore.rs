//! Exploration for data collection (DART, Laskey et al. 2017): the executed control is the
//! demonstrator's plus temporally correlated noise, while the demonstrator's own control stays the
//! label (`Plan::intended`). The visited states leave the nominal path, so the data show how the
//! expert recovers from a drift; behaviour cloning on noise-free demonstrations never sees one,
//! and a cloned planner then drifts in closed loop without correcting.
use serde::{Deserialize, Serialize};

use crate::protocol::DT_SECS;
use crate::rng::SplitMix64;
use crate::sim::{Driver, DriverError, EpisodeStart, Observation, Plan};

/// Ornstein-Uhlenbeck noise on the executed acceleration and curvature.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Exploration {
    /// Stationary standard deviations.
    pub accel_sigma_mps2: f64,
    pub kappa_sigma_per_m: f64,
    /// Correlation time.
    pub tau_secs: f64,
}

impl Default for Exploration {
    /// About 0.5-1 m of lateral drift before the expert pulls back at urban speeds.
    fn default() -> Self {
        Self {
            accel_sigma_mps2: 0.3,
            kappa_sigma_per_m: 0.01,
            tau_secs: 1.0,
        }
    }
}

/// `inner` with exploration noise on what it executes.
#[derive(Debug)]
pub struct Exploring<D> {
    pub inner: D,
    pub cfg: Exploration,
    seed: u64,
    rng: SplitMix64,
    noise: (f64, f64),
}

impl<D: Driver> Exploring<D> {
    /// Each episode's noise comes from `seed`.
    pub fn new(inner: D, cfg: Exploration, seed: u64) -> Self {
        Self {
            inner,
            cfg,
            seed,
            rng: SplitMix64::new(seed),
            noise: (0.0, 0.0),
        }
    }
}

impl<D: Driver> Driver for Exploring<D> {
    fn name(&self) -> &str {
        self.inner.name()
    }

    fn begin_episode(&mut self, start: &EpisodeStart<'_>) -> Result<(), DriverError> {
        self.rng = SplitMix64::new(self.seed);
        self.noise = (0.0, 0.0);
        self.inner.begin_episode(start)
    }

    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError> {
        let mut p = self.inner.plan(obs)?;
        let decay = (-DT_SECS / self.cfg.tau_secs.max(1e-6)).exp();
        let kick = (1.0 - decay * decay).sqrt();
        self.noise.0 =
            decay * self.noise.0 + kick * self.cfg.accel_sigma_mps2 * self.rng.gaussian();
        self.noise.1 =
            decay * self.noise.1 + kick * self.cfg.kappa_sigma_per_m * self.rng.gaussian();
        if let Some(first) = p.controls.first_mut() {
            p.intended = Some(*first);
            first.accel_mps2 += self.noise.0;
            first.kappa_per_m += self.noise.1;
        }
        Ok(p)
    }
}
