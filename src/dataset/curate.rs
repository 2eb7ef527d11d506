//! Curation: (a, kappa) bins, and the rule that keeps episodes that fill under-represented bins.
//!
//! Bins: acceleration in 10 bins of 0.5 m/s^2 over [-3, 2]; curvature in 12 bins, finer near
//! zero (edges 0, +-0.005, +-0.01, +-0.02, +-0.05, +-0.1, +-0.2 1/m), so 120 bins. Values outside
//! the range fall in the edge bins.
//!
//! Rule: a bin is full once it holds `cap = ceil(CAP_FACTOR * frames / occupied bins)` kept
//! frames, where frames and occupied bins count every candidate episode. Episodes are visited in
//! attempt order; one is kept when at least [`MIN_NOVEL_SHARE`] of its frames land in bins that
//! are not full yet, and its frames then count towards the bins. Straight cruising fills its
//! bins first, so later episodes that add nothing but cruising are dropped, and turns, stops and
//! hard braking keep their episodes.
use serde::Serialize;

pub const ACCEL_EDGES: [f64; 11] = [-3.0, -2.5, -2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0];
pub const KAPPA_EDGES: [f64; 13] = [
    -0.2, -0.1, -0.05, -0.02, -0.01, -0.005, 0.0, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2,
];
pub const BINS: usize = (ACCEL_EDGES.len() - 1) * (KAPPA_EDGES.len() - 1);
pub const CAP_FACTOR: f64 = 2.0;
pub const MIN_NOVEL_SHARE: f64 = 0.3;

fn index(edges: &[f64], x: f64) -> usize {
    // The first edge above x, minus one; clamped into the bins.
    edges
        .partition_point(|e| *e <= x)
        .saturating_sub(1)
        .min(edges.len() - 2)
}

pub fn bin_of(accel_mps2: f64, kappa_per_m: f64) -> usize {
    index(&ACCEL_EDGES, accel_mps2) * (KAPPA_EDGES.len() - 1) + index(&KAPPA_EDGES, kappa_per_m)
}

/// Frame counts per bin, accel-major.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Histogram {
    pub counts: Vec<u64>,
}

impl Default for Histogram {
    fn default() -> Self {
        Histogram {
            counts: vec![0; BINS],
        }
    }
}

impl Histogram {
    pub fn add(&mut self, a: f64, k: f64) {
        self.counts[bin_of(a, k)] += 1;
    }
    pub fn total(&self) -> u64 {
        self.counts.iter().sum()
    }
    pub fn occupied(&self) -> usize {
        self.counts.iter().filter(|c| **c > 0).count()
    }
    /// Counts per acceleration bin (summed over curvature).
    pub fn accel_marginal(&self) -> Vec<u64> {
        self.counts
            .chunks(KAPPA_EDGES.len() - 1)
            .map(|r| r.iter().sum())
            .collect()
    }
    /// Counts per curvature bin (summed over acceleration).
    pub fn kappa_marginal(&self) -> Vec<u64> {
        let nk = KAPPA_EDGES.len() - 1;
        (0..nk)
            .map(|j| self.counts.iter().skip(j).step_by(nk).sum())
            .collect()
    }
}

/// The curation of a set of candidate episodes, each (id, its frames' (a, kappa)), visited in
/// the order given.
#[derive(Debug, Clone, Serialize)]
pub struct Curation {
    pub cap_frames: u64,
    pub kept: Vec<u64>,
    pub before: Histogram,
    pub after: Histogram,
}

pub fn curate(episodes: &[(u64, Vec<(f64, f64)>)]) -> Curation {
    let mut before = Histogram::default();
    for (_, frames) in episodes {
        for (a, k) in frames {
            before.add(*a, *k);
        }
    }
    let cap = (CAP_FACTOR * before.total() as f64 / before.occupied().max(1) as f64).ceil() as u64;
    let mut after = Histogram::default();
    let mut kept = Vec::new();
    for (id, frames) in episodes {
        let novel = frames
            .iter()
            .filter(|(a, k)| after.counts[bin_of(*a, *k)] < cap)
            .count();
        if !frames.is_empty() && novel as f64 >= MIN_NOVEL_SHARE * frames.len() as f64 {
            kept.push(*id);
            for (a, k) in frames {
                after.add(*a, *k);
            }
        }
    }
    Curation {
        cap_frames: cap,
        kept,
        before,
        after,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_cover_the_control_range() {
        assert_eq!(bin_of(-3.0, -0.2), 0);
        assert_eq!(bin_of(2.0, 0.2), BINS - 1);
        assert_eq!(bin_of(-9.0, -1.0), 0);
        assert_eq!(bin_of(0.1, 0.001), 6 * 12 + 6);
        assert_eq!(bin_of(0.1, -0.001), 6 * 12 + 5);
    }

    #[test]
    fn cruising_duplicates_are_dropped_and_turns_kept() {
        // A turn: half cruising, half spread over ten curvature/braking bins.
        let mut turn = vec![(0.1, 0.0); 50];
        for j in 0..10 {
            turn.extend(vec![(-2.5 + 0.5 * j as f64, 0.03 + 0.01 * j as f64); 5]);
        }
        let eps: Vec<(u64, Vec<(f64, f64)>)> = (0..20)
            .map(|i| {
                (
                    i,
                    if i % 5 == 4 {
                        turn.clone()
                    } else {
                        vec![(0.1, 0.0); 100]
                    },
                )
            })
            .collect();
        let c = curate(&eps);
        assert_eq!(c.before.total(), 2000);
        for i in [4, 9, 14, 19] {
            assert!(c.kept.contains(&i), "turn episode {i} kept: {:?}", c.kept);
        }
        assert!(c.kept.len() < 12, "late cruising dropped: {:?}", c.kept);
        assert!(c.after.counts[bin_of(0.1, 0.0)] < c.before.counts[bin_of(0.1, 0.0)]);
        assert_eq!(curate(&eps).kept, c.kept, "deterministic");
    }
}
