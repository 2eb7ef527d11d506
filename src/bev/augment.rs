//! Training-time augmentation: seeded perturbation of the other agents' poses and speeds (the
//! ego and the map are left alone), as in the paper.
use crate::geom::v2;
use crate::rng::SplitMix64;
use crate::traffic::Agent;

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Augment {
    /// Standard deviation of the position noise, m (each axis).
    pub position_sigma_m: f64,
    /// Standard deviation of the heading noise, rad.
    pub heading_sigma_rad: f64,
    /// Standard deviation of the relative speed noise (0.1 = 10 %).
    pub speed_sigma_frac: f64,
}

impl Default for Augment {
    fn default() -> Self {
        Self {
            position_sigma_m: 0.3,
            heading_sigma_rad: 0.05,
            speed_sigma_frac: 0.1,
        }
    }
}

impl Augment {
    /// Perturbs `agents` in place; the same seed gives the same perturbation.
    pub fn apply(&self, agents: &mut [Agent], seed: u64) {
        let mut rng = SplitMix64::new(seed);
        for a in agents {
            a.center += v2(rng.gaussian(), rng.gaussian()) * self.position_sigma_m;
            a.heading_rad += rng.gaussian() * self.heading_sigma_rad;
            a.speed_mps = (a.speed_mps * (1.0 + rng.gaussian() * self.speed_sigma_frac)).max(0.0);
        }
    }
}
