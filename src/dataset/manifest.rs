//! The dataset's manifest, the format that `collect` writes and that the loader and the
//! statistics read: what the collection was (its settings), its attempts by outcome, its
//! episodes and their shards, and the curated selection.
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::SCHEMA_VERSION;
use super::shard::{EpisodeMeta, ShardError};
use crate::scenario::{Category, Split};
use crate::sim::OutcomeKind;

/// Reading a dataset: its manifest, its shards, the files beside them.
#[derive(Debug, thiserror::Error)]
pub enum DatasetError {
    #[error("{path}: {cause}")]
    Io { path: String, cause: String },
    #[error("{0}")]
    Invalid(String),
    #[error(transparent)]
    Shard(#[from] ShardError),
}

/// What a collection is: fixed at its first start, checked on every restart.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    pub split: Split,
    /// Scenario categories to draw from; empty: all of the split.
    pub categories: Vec<Category>,
    pub seed: u64,
    pub vehicle: crate::vehicle::VehicleKind,
    pub dynamics: PathBuf,
    /// Successful episodes per shard.
    pub shard_episodes: usize,
    /// Exploration noise on the executed controls (the expert's own stay the labels).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub exploration: Option<crate::planner::explore::Exploration>,
    /// A learned planner drives under the expert's supervision (HG-DAgger); the expert's
    /// controls stay the labels.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub supervision: Option<Supervision>,
    /// The build that collects it ([`crate::runtime::BUILD`]): a restart by another is refused.
    /// Empty in collections made before it was recorded.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub build: String,
}

/// The learner of a supervised collection.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Supervision {
    /// The model folder (config.json + model.safetensors).
    pub model: PathBuf,
    /// Its SHA-256, so that a resumed collection cannot switch learners halfway.
    pub model_sha256: String,
    /// Euler steps per plan.
    pub nfe: usize,
    pub takeover: crate::planner::supervise::Takeover,
    /// Which code runs the learner's U-Net (libtorch where a manifest does not say).
    #[serde(default, skip_serializing_if = "crate::model::InferencePath::is_tch")]
    pub inference: crate::model::InferencePath,
}

/// The dataset's manifest.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Manifest {
    pub schema_version: u32,
    pub settings: Settings,
    pub attempts: u64,
    /// Attempts by outcome, up to the last selected episode.
    pub outcomes: BTreeMap<OutcomeKind, u64>,
    /// A supervised collection's expert takeovers over the same attempts, by reason.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub takeovers: Option<crate::planner::supervise::TakeoverTally>,
    pub frames: u64,
    /// The episodes, in attempt order, each with its shard (relative to the dataset folder).
    pub episodes: Vec<(EpisodeMeta, String)>,
    pub curation: CurationSummary,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CurationSummary {
    pub rule: String,
    pub cap_frames: u64,
    /// Attempt ids of the episodes curation keeps: the training set.
    pub kept: Vec<u64>,
    pub kept_frames: u64,
    pub before: Vec<u64>,
    pub after: Vec<u64>,
}

impl Manifest {
    pub fn path(dir: &Path) -> PathBuf {
        dir.join("manifest.json")
    }
    pub fn load(dir: &Path) -> Result<Manifest, DatasetError> {
        let p = Self::path(dir);
        let text = std::fs::read_to_string(&p).map_err(|e| DatasetError::Io {
            path: p.display().to_string(),
            cause: format!("{e} (is this a dataset made by `flowsim collect`?)"),
        })?;
        let m: Manifest = serde_json::from_str(&text)
            .map_err(|e| DatasetError::Invalid(format!("{}: {e}", p.display())))?;
        if m.schema_version != SCHEMA_VERSION {
            return Err(DatasetError::Invalid(format!(
                "{}: schema version {} (this flowsim reads {SCHEMA_VERSION})",
                p.display(),
                m.schema_version
            )));
        }
        Ok(m)
    }
}

/// `success 12, timeout 1`: attempts by outcome, in the map's order.
pub fn outcome_counts(counts: &std::collections::BTreeMap<crate::sim::OutcomeKind, u64>) -> String {
    counts
        .iter()
        .map(|(k, n)| format!("{k} {n}"))
        .collect::<Vec<_>>()
        .join(", ")
}
