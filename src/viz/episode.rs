//! An episode as `flowsim run` plays it: the paper's closed-loop metrics always, and a rerun
//! recording unless none is asked for. A recording that cannot be written (a full disk, a viewer
//! that went away) costs the recording, not the episode: its result comes back with the reason.
use std::path::Path;
use std::time::Instant;

use super::{RerunLogger, Sink};
use crate::metrics::{EpisodeMetrics, MetricsObserver};
use crate::protocol::Preset;
use crate::runtime::Runtime;
use crate::sim::runner::{LoadedScenario, RunError};
use crate::sim::{Driver, EpisodeSummary, Observer, OffDrivable};
use crate::vehicle::{VehicleModel, VehicleParams};

/// Where an episode's recording goes and what it logs.
#[derive(Debug, Clone)]
pub struct Recording {
    pub sink: Sink,
    /// The raster is logged every this many 50 ms steps.
    pub bev_every: u64,
    pub bev_preset: Preset,
}

impl Sink {
    /// `runs/SCENARIO-initK.rrd` under the project root: where `run` saves unless told otherwise.
    pub fn default_file(root: &Path, scenario: &str, init: usize) -> Sink {
        Sink::Save(root.join("runs").join(format!("{scenario}-init{init}.rrd")))
    }

    /// The file it saves to, if it saves to one.
    pub fn file(&self) -> Option<&Path> {
        match self {
            Sink::Save(path) => Some(path),
            Sink::Spawn | Sink::Connect(_) => None,
        }
    }

    fn describe(&self) -> String {
        match self {
            Sink::Save(path) => format!("the rerun recording {}", path.display()),
            Sink::Spawn | Sink::Connect(_) => "the rerun stream".to_owned(),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum EpisodeError {
    #[error(transparent)]
    Run(#[from] RunError),
    #[error("the metrics observer saw no end of the episode")]
    NoEnd,
}

/// A played episode: what the loop says, what the metrics say, and what became of its recording.
#[derive(Debug)]
pub struct Played {
    pub summary: EpisodeSummary,
    pub metrics: EpisodeMetrics,
    /// The first step an ego corner left the drivable area.
    pub first_off_drivable: Option<OffDrivable>,
    pub wall_secs: f64,
    /// Why the recording was lost (in one line, naming it), if it was.
    pub recording_lost: Option<String>,
}

/// Plays initial condition `init` (with `seed`, else the condition's own) and records it.
pub fn play(
    rt: &Runtime,
    loaded: &LoadedScenario,
    init: usize,
    seed: Option<u64>,
    driver: &mut dyn Driver,
    vehicle: &mut dyn VehicleModel,
    recording: Option<&Recording>,
) -> Result<Played, EpisodeError> {
    let params = VehicleParams::mid_size_suv();
    let mut lost: Option<String> = None;
    let mut logger = match recording {
        Some(r) => {
            let (_, route) = loaded.initial(init)?;
            let spec = crate::bev::RasterSpec::of(r.bev_preset);
            let layers = route.layers_at(&loaded.map, spec, 0.0);
            RerunLogger::new(
                rt,
                &r.sink,
                &loaded.map,
                &route,
                layers,
                r.bev_every,
                params,
            )
            .map_err(|e| lost = Some(crate::fsutil::one_line(&e.to_string())))
            .ok()
        }
        None => None,
    };
    let started = Instant::now();
    let mut metrics = MetricsObserver::new(params);
    let mut observers: Vec<&mut dyn Observer> = vec![&mut metrics];
    if let Some(l) = logger.as_mut() {
        observers.push(l);
    }
    let summary = loaded.run(rt, init, seed, driver, vehicle, &mut observers)?;
    drop(observers);
    let wall_secs = started.elapsed().as_secs_f64();
    if let Some(l) = &logger {
        if let Err(e) = l.flush() {
            lost.get_or_insert(crate::fsutil::one_line(&e.to_string()));
        }
        if let Some(e) = l.error() {
            lost.get_or_insert(format!(
                "logging failed part-way: {}",
                crate::fsutil::one_line(e)
            ));
        }
    }
    let recording_lost = match (lost, recording) {
        (Some(e), Some(r)) => Some(format!(
            "{} could not be saved (the episode's result is above): {e}",
            r.sink.describe()
        )),
        _ => None,
    };
    let first_off_drivable = metrics.first_off_drivable().copied();
    Ok(Played {
        summary,
        metrics: metrics.result.take().ok_or(EpisodeError::NoEnd)?,
        first_off_drivable,
        wall_secs,
        recording_lost,
    })
}
