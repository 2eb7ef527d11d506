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
//!
//! With a [`FrameBudget`] (`collect --frames`), episodes also count against their group's frames
//! (urban or roundabout): a group's episodes are kept only while its kept frames are below its
//! budget, so the bins' balance cannot invert the category mix, and the set stops at its size.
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

/// Kept frames per group (0 urban, 1 roundabout) at which curation stops keeping that group's
/// episodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FrameBudget {
    pub frames: [u64; 2],
}

impl FrameBudget {
    /// `frames` in all, `roundabout_share` of them from roundabouts.
    pub fn new(frames: u64, roundabout_share: f64) -> Self {
        let round = (frames as f64 * roundabout_share).round() as u64;
        FrameBudget {
            frames: [frames - round.min(frames), round.min(frames)],
        }
    }
}

/// The curation of candidate episodes without a budget (see [`curate_within`]).
pub fn curate(episodes: &[(u64, Vec<(f64, f64)>)]) -> Curation {
    let grouped: Vec<Candidate<'_>> = episodes
        .iter()
        .map(|(id, f)| (*id, 0, f.as_slice()))
        .collect();
    curate_within(&grouped, None).0
}

/// A candidate episode: its id, its group (0 urban, 1 roundabout) and its frames' (a, kappa).
pub type Candidate<'a> = (u64, usize, &'a [(f64, f64)]);

/// The curation of candidate episodes, each (id, group, its frames' (a, kappa)), visited in the
/// order given, and the kept frames per group. With a budget, a group's episodes are kept only
/// while the group is below its budget.
pub fn curate_within(
    episodes: &[Candidate<'_>],
    budget: Option<FrameBudget>,
) -> (Curation, [u64; 2]) {
    let mut before = Histogram::default();
    for (_, _, frames) in episodes {
        for (a, k) in frames.iter() {
            before.add(*a, *k);
        }
    }
    let cap = (CAP_FACTOR * before.total() as f64 / before.occupied().max(1) as f64).ceil() as u64;
    let mut after = Histogram::default();
    let mut kept = Vec::new();
    let mut kept_frames = [0u64; 2];
    for (id, group, frames) in episodes {
        if budget.is_some_and(|b| kept_frames[*group] >= b.frames[*group]) {
            continue;
        }
        let novel = frames
            .iter()
            .filter(|(a, k)| after.counts[bin_of(*a, *k)] < cap)
            .count();
        if !frames.is_empty() && novel as f64 >= MIN_NOVEL_SHARE * frames.len() as f64 {
            kept.push(*id);
            kept_frames[*group] += frames.len() as u64;
            for (a, k) in frames.iter() {
                after.add(*a, *k);
            }
        }
    }
    (
        Curation {
            cap_frames: cap,
            kept,
            before,
            after,
        },
        kept_frames,
    )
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

    #[test]
    fn a_budget_keeps_the_mix_and_stops_at_the_size() {
        // Roundabout episodes (group 1) are all turns and would win every bin; the budget keeps
        // 60/40 and stops at 1000 frames.
        let turn: Vec<(f64, f64)> = (0..100)
            .map(|j| (-2.5 + 0.05 * j as f64, 0.1 - 0.002 * j as f64))
            .collect();
        let straight: Vec<(f64, f64)> = (0..100).map(|j| (-2.5 + 0.05 * j as f64, 0.0)).collect();
        let eps: Vec<Candidate<'_>> = (0..60)
            .map(|i| {
                if i % 2 == 0 {
                    (i, 1, turn.as_slice())
                } else {
                    (i, 0, straight.as_slice())
                }
            })
            .collect();
        let budget = FrameBudget::new(1000, 0.4);
        assert_eq!(budget.frames, [600, 400]);
        let (c, kept) = curate_within(&eps, Some(budget));
        assert_eq!(kept, [600, 400]);
        assert_eq!(c.after.total(), 1000);
        let (unbudgeted, _) = curate_within(&eps, None);
        assert!(unbudgeted.kept.len() > c.kept.len());
    }
}
