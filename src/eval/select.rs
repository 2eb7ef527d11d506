//! What an evaluation is asked for ([`Selection`], as the command line gives it) and its
//! resolution into the [`EvalSettings`] that `eval.json` records: the shard from the scheduler's
//! environment, the device, the model's folder and weights, the latencies.
use std::path::{Path, PathBuf};

use super::{EvalError, EvalSettings, Shard};
use crate::model::{DeviceChoice, Solver};
use crate::planner::DriverKind;
use crate::scenario::{Category, Split};

/// A planner latency: a number of milliseconds, or `auto`, the median plan latency that
/// `bench planner --json` measured for the model's preset at its solver and NFE on the CPU.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Latency {
    Auto,
    Ms(f64),
}

impl std::str::FromStr for Latency {
    type Err = String;
    fn from_str(text: &str) -> Result<Self, String> {
        if text.trim() == "auto" {
            return Ok(Latency::Auto);
        }
        let ms: f64 = text
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| {
                format!("--latency-ms {text:?}: give milliseconds (0 or more) or auto")
            })?;
        // A plan covers the horizon; a later one would leave the ego without controls (and the
        // delay line would grow without bound).
        let horizon_ms = 1000.0 * crate::protocol::HORIZON as f64 * crate::protocol::DT_SECS;
        if ms >= horizon_ms {
            return Err(format!(
                "--latency-ms {text}: at least the plan's horizon ({horizon_ms:.0} ms), past its last control"
            ));
        }
        Ok(Latency::Ms(ms))
    }
}

/// Looks up an `auto` latency, microseconds: the model's config, its solver and NFE, and the
/// path its U-Net runs on.
pub type AutoLatency<'a> = &'a dyn Fn(
    &crate::model::ModelConfig,
    Solver,
    usize,
    crate::model::InferencePath,
) -> Result<u64, String>;

impl Latency {
    /// Microseconds; `auto` needs the model (`None` for another driver) and one solver and NFE.
    pub fn us(
        self,
        model: Option<&crate::model::ModelConfig>,
        solvers: &[Solver],
        nfes: &[usize],
        inference: crate::model::InferencePath,
        auto: AutoLatency<'_>,
    ) -> Result<u64, String> {
        match self {
            Latency::Ms(ms) => Ok((ms * 1000.0).round() as u64),
            Latency::Auto => {
                let config = model.ok_or("--latency-ms auto needs --driver model")?;
                let ([solver], [nfe]) = (solvers, nfes) else {
                    return Err("--latency-ms auto needs one --solver and one --nfe".to_owned());
                };
                auto(config, *solver, *nfe, inference)
            }
        }
    }
}

/// What `eval` (and `bench sweep`) are asked to run, before [`EvalSettings::resolve`].
#[derive(Debug, Clone)]
pub struct Selection {
    /// `None`: the paper's fixed 500 (ID and OOD).
    pub split: Option<Split>,
    pub categories: Vec<Category>,
    pub scenarios: Vec<String>,
    pub driver: DriverKind,
    /// The model's folder; `None`: the shipped model.
    pub model: Option<PathBuf>,
    pub nfes: Vec<usize>,
    pub solvers: Vec<Solver>,
    pub latencies: Vec<Latency>,
    pub sample: Option<usize>,
    /// `None`: from the scheduler's environment (Slurm, or Kubernetes with `shard_count`), or
    /// everything.
    pub shard: Option<Shard>,
    pub shard_count: Option<usize>,
    pub vehicle: crate::vehicle::VehicleKind,
    /// The learned dynamics' folder; `None`: `models/dynamics`.
    pub dynamics: Option<PathBuf>,
    pub device: DeviceChoice,
    pub bf16: bool,
    /// `None`: [`crate::model::InferencePath::resolve`]'s choice.
    pub inference: Option<crate::model::InferencePath>,
    pub threads: usize,
}

impl EvalSettings {
    /// The settings of `sel` in the project at `root`: every solver checked against every NFE,
    /// the model's weights hashed, the latencies in microseconds (`auto` looked up), the
    /// scenarios sorted; the device, bf16 and the model only where the model drives.
    pub fn resolve(root: &Path, sel: &Selection, auto: AutoLatency<'_>) -> Result<Self, EvalError> {
        let bad = EvalError::Settings;
        let shard = match sel.shard {
            Some(s) => s,
            None => Shard::from_env(sel.shard_count)
                .map_err(bad)?
                .unwrap_or(Shard::ALL),
        };
        let plans = sel.driver == DriverKind::Model;
        let device = if plans {
            sel.device.resolve().map_err(bad)?
        } else {
            DeviceChoice::Cpu
        };
        // Every solver must divide every NFE before anything loads or runs.
        if plans {
            for s in &sel.solvers {
                for n in &sel.nfes {
                    s.steps_for(*n).map_err(|e| bad(e.to_string()))?;
                }
            }
        }
        let absolute = |given: Option<&Path>, default: &str, what: &str| {
            let p = given.map_or_else(|| root.join(default), Path::to_owned);
            std::path::absolute(&p).map_err(|e| bad(format!("{what} {}: {e}", p.display())))
        };
        let model = if plans {
            let dir = absolute(
                sel.model.as_deref(),
                crate::planner::flow::DEFAULT_MODEL_DIR,
                "the model folder",
            )?;
            Some(dir)
        } else {
            None
        };
        let loaded = match &model {
            Some(dir) => Some(
                crate::model::LoadedModel::load(dir, tch::Device::Cpu)
                    .map_err(|e| bad(format!("loading the planner in {}: {e}", dir.display())))?,
            ),
            None => None,
        };
        let config = loaded.as_ref().map(|m| &m.model.config);
        let model_sha256 = loaded.as_ref().map(|m| m.weights_sha256.clone());
        let inference = if plans {
            crate::model::InferencePath::resolve(sel.inference, device.is_cpu(), sel.bf16)
                .map_err(bad)?
        } else {
            crate::model::InferencePath::Tch
        };
        let mut latencies_us = Vec::new();
        for l in &sel.latencies {
            latencies_us.push(
                l.us(config, &sel.solvers, &sel.nfes, inference, auto)
                    .map_err(bad)?,
            );
        }
        latencies_us.sort_unstable();
        latencies_us.dedup();
        let mut scenarios = sel.scenarios.clone();
        scenarios.sort();
        scenarios.dedup();
        Ok(EvalSettings {
            split: sel.split,
            categories: sel.categories.clone(),
            scenarios,
            driver: sel.driver,
            model,
            model_sha256,
            nfes: sel.nfes.clone(),
            solvers: sel.solvers.clone(),
            latencies_us,
            vehicle: sel.vehicle,
            dynamics: absolute(
                sel.dynamics.as_deref(),
                "models/dynamics",
                "the dynamics folder",
            )?,
            sample: sel.sample,
            shard,
            device,
            bf16: sel.bf16 && plans,
            inference,
            torch_threads: sel.threads,
            inputs: Default::default(),
            flowsim_version: String::new(),
        })
    }
}
