//! Expert demonstrations: a recorder observer, Parquet shards, curation bins, the manifest and the
//! Table 2 statistics.
//!
//! A dataset folder holds `shards/*.parquet` (one row per frame, written by collect workers) and
//! `manifest.json` (schema version, the collection's settings, the episodes in the dataset and the
//! curated selection). The shards are the source of truth: each carries, in its footer, the list
//! of collection attempts it covers (successful or not), so a collection rebuilds its progress
//! from the shards alone after any interruption.
//!
//! A frame is what the driver saw when it decided, and what it decided: the ego state and every
//! agent before the step, the light states, and the executed control (a, kappa). The 64-step
//! training label of frame t is the executed controls of frames t..t+63 of the same episode;
//! past the episode's last frame it repeats the last executed control ([`label`]).
pub mod collect;
pub mod curate;
pub mod loader;
pub mod manifest;
pub mod shard;
pub mod stats;

use crate::sim::{EpisodeSummary, Observer, StepRecord};
use crate::traffic::{Agent, LightState, TrafficFrame};

use crate::protocol::DT_SECS;
use crate::vehicle::{Control, EgoState};

/// Bumped whenever a column or footer field is added, removed or changes meaning (3:
/// `achieved_accel_mps2`; 4: the episode's lane obstacle; 5: `executed_*`, the action being the
/// demonstrator's intended control).
pub const SCHEMA_VERSION: u32 = 5;

/// One recorded frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// The step at which the driver decided, from 0 at the ego's spawn.
    pub step: u32,
    pub time_secs: f64,
    pub ego: EgoState,
    pub progress_m: f64,
    pub agents: Vec<Agent>,
    pub lights: Vec<LightState>,
    /// The target action: the control the demonstrator chose from this state (its plan's
    /// first). It is also what was executed, unless collection explored.
    pub action: Control,
    /// What was executed: the action plus the exploration noise, if any (clamped to the bounds).
    pub executed: Control,
    /// What the car did with it: the change of its speed over the step, m/s^2. The plant's lags,
    /// rolling resistance and drag make it differ from the command.
    pub achieved_accel_mps2: f64,
}

/// What identifies an episode and where it drove: the footer and the manifest carry it.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EpisodeInfo {
    /// The collection attempt it came from: unique within a dataset.
    pub attempt: u64,
    pub scenario: String,
    pub category: crate::scenario::Category,
    pub route: String,
    /// SUMO edge ids of the ego's route, in order.
    pub route_edges: Vec<String>,
    /// SUMO lane ids the ego's route follows (internal lanes included).
    pub route_lanes: Vec<String>,
    pub traffic_seed: u64,
    pub spawn_time_secs: f64,
    pub initial_speed_mps: f64,
    /// The episode's own obstacle in a lane of its route, if it drew one.
    pub obstacle: Option<crate::scenario::StaticObstacleSpec>,
}

/// One episode's frames and what identifies it.
#[derive(Debug, Clone, PartialEq)]
pub struct Episode {
    pub info: EpisodeInfo,
    pub frames: Vec<Frame>,
}

/// Records the frames of one episode. An episode's last state has no action (the episode ended
/// on it), so it is not a frame.
#[derive(Debug, Default)]
pub struct Recorder {
    /// The state the driver decides from next; its action arrives with the next step.
    pending: Option<Frame>,
    pub frames: Vec<Frame>,
}

impl Recorder {
    fn hold(&mut self, step: u64, ego: &EgoState, progress_m: f64, frame: &TrafficFrame) {
        self.pending = Some(Frame {
            step: step as u32,
            time_secs: frame.time_secs,
            ego: *ego,
            progress_m,
            agents: frame.agents.clone(),
            lights: frame.lights.clone(),
            action: Control::default(),
            executed: Control::default(),
            achieved_accel_mps2: 0.0,
        });
    }
}

impl Observer for Recorder {
    fn on_start(&mut self, ego: &EgoState, frame: &TrafficFrame) {
        self.frames.clear();
        self.hold(0, ego, 0.0, frame);
    }

    fn on_step(&mut self, rec: &StepRecord<'_>) {
        if let Some(f) = self.pending.take() {
            self.frames.push(Frame {
                action: rec.plan.intended.unwrap_or(rec.control),
                executed: rec.control,
                achieved_accel_mps2: (rec.ego.speed_mps - f.ego.speed_mps) / DT_SECS,
                ..f
            });
        }
        self.hold(rec.step, rec.ego, rec.progress_m, rec.traffic);
    }

    fn on_end(&mut self, _summary: &EpisodeSummary) {
        self.pending = None;
    }
}

/// An episode has no control to repeat past its end when it has no frames at all.
#[derive(Debug, thiserror::Error)]
pub enum LabelError {
    #[error("label of frame {t}: the episode has 0 actions")]
    EmptyEpisode { t: usize },
}

/// The 64-step label of frame `t`: the executed controls from `t` on, the last one repeated past
/// the episode's end.
pub fn label(
    actions: &[Control],
    t: usize,
) -> Result<[Control; crate::protocol::HORIZON], LabelError> {
    let Some(&last) = actions.last() else {
        return Err(LabelError::EmptyEpisode { t });
    };
    Ok(std::array::from_fn(|k| {
        actions.get(t + k).copied().unwrap_or(last)
    }))
}

/// Below this speed a frame counts as stopped (Table 2's "% frames stopped").
pub const STOPPED_MPS: f64 = 0.1;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn label_repeats_the_last_action_past_the_end() {
        let actions: Vec<Control> = (0..70)
            .map(|i| Control {
                accel_mps2: i as f64,
                kappa_per_m: 0.0,
            })
            .collect();
        let l = label(&actions, 0).expect("70 actions");
        assert_eq!(l[63].accel_mps2, 63.0);
        let l = label(&actions, 60).expect("70 actions");
        assert_eq!(l[0].accel_mps2, 60.0);
        assert_eq!(l[9].accel_mps2, 69.0);
        assert!(l[10..].iter().all(|c| c.accel_mps2 == 69.0));
    }

    #[test]
    fn the_label_of_an_empty_episode_is_an_error() {
        let err = label(&[], 0).expect_err("no actions").to_string();
        assert_eq!(err, "label of frame 0: the episode has 0 actions");
    }
}
