//! `flowsim train`: a dataset made by `collect`, the loader, the trainer and the loss curve
//! (`loss.csv` and `loss.png` in the output directory).
use std::path::{Path, PathBuf};

use crate::dataset::loader::{Focus, FocusShares, Loader, LoaderSpec};
use crate::model::train::{Progress, TrainConfig, Trainer};
use crate::model::{ModelConfig, Preset};

#[derive(Debug, Clone)]
pub struct TrainOptions {
    /// One or more datasets made by `collect`, trained on as one set.
    pub data: Vec<PathBuf>,
    pub out: PathBuf,
    pub preset: Preset,
    /// The raster's resolution (`None`: the preset's): the preset's field of view at this many
    /// m/px ([`ModelConfig::at_resolution`]).
    pub m_per_px: Option<f64>,
    /// The run's total steps (`None`: the default, or the resumed run's own).
    pub steps: Option<u64>,
    pub batch: usize,
    pub device: tch::Device,
    pub seed: u64,
    pub resume: bool,
    /// Start a new run in `out` even where a trained model lies there (it is replaced).
    pub replace: bool,
    /// Rasterizing worker threads.
    pub workers: usize,
    pub bf16: crate::model::train::Bf16,
    pub checkpoint_every: u64,
    /// Stop with a checkpoint after this step, on the schedule of all `steps`.
    pub stop_at: Option<u64>,
    /// The share of each dataset in the training samples (empty: uniform over all frames).
    pub data_shares: Vec<f64>,
    /// Fine-tune: start a new run from this model's weights (same preset).
    pub init_from: Option<PathBuf>,
    /// The schedule's peak learning rate (`None`: the paper's 5e-4).
    pub peak_lr: Option<f64>,
    /// The share of the samples drawn from the frames that close on a leader
    /// ([`crate::dataset::loader::closes_on_leader`]); 0: uniform.
    pub leader_share: f64,
    /// The share of the samples drawn from the frames that start from a standstill
    /// ([`crate::dataset::loader::starts_from_standstill`]); 0: uniform.
    pub start_share: f64,
}

/// What a finished (or stopped) run reports.
#[derive(Debug, Clone, serde::Serialize)]
pub struct TrainReport {
    pub out: PathBuf,
    pub steps_done: u64,
    pub samples_seen: u64,
    pub train_secs: f64,
    pub samples_per_sec: f64,
    pub data_wait_share: f64,
    pub last_train_loss: Option<f64>,
    pub last_val_loss: Option<f64>,
    pub train_frames: u64,
    pub val_frames: u64,
}

/// What the progress callback hears.
#[derive(Debug, Clone)]
pub enum TrainEvent {
    Loading {
        shards_read: usize,
        shards: usize,
    },
    /// The training set is in memory: its frames, and those of each [`Focus`] with a share.
    Loaded {
        train_frames: u64,
        focus_frames: Vec<(Focus, usize)>,
    },
    Step(Progress),
}

/// The model a new run of these options builds: the preset, at `--m-per-px` where given.
pub fn model_config(preset: Preset, m_per_px: Option<f64>) -> Result<ModelConfig, String> {
    let cfg = ModelConfig::preset(preset);
    match m_per_px {
        Some(m) => cfg.at_resolution(m),
        None => Ok(cfg),
    }
}

/// Refuses a `--batch` of `cfg` whose input rasters alone (f32, the batch in use and the one
/// being filled) would not fit in this host's memory.
pub fn check_batch_fits(cfg: &ModelConfig, batch: usize) -> Result<(), String> {
    let px = cfg.raster_px as u64;
    let raster_bytes = crate::bev::CHANNELS as u64 * px * px * 4;
    crate::runtime::check_fits(
        "--batch",
        batch as u64,
        (batch as u64).saturating_mul(2 * raster_bytes),
        "its rasters",
    )
}

pub fn train(
    root: &Path,
    o: &TrainOptions,
    stop: &std::sync::atomic::AtomicBool,
    on: &mut dyn FnMut(TrainEvent),
) -> anyhow::Result<TrainReport> {
    use anyhow::{Context, bail};
    check_options(o)?;
    // One run per folder: a second `train` on it is refused while this one runs.
    let _lock = crate::fsutil::FolderLock::acquire(&o.out)?;
    let existing = Trainer::latest_checkpoint(&o.out);
    let mut trainer = match (&existing, o.resume) {
        (Some(_), true) => {
            let t = Trainer::resume(&o.out, o.device, o.steps)?;
            if t.model.config.preset != o.preset {
                bail!(
                    "{}: the run there trains the {} preset, not {}",
                    o.out.display(),
                    t.model.config.preset.as_str(),
                    o.preset.as_str()
                );
            }
            if let Some(m) = o.m_per_px.filter(|m| *m != t.model.config.m_per_px) {
                bail!(
                    "--m-per-px {m}: the run in {} draws its rasters at {} m/px",
                    o.out.display(),
                    t.model.config.m_per_px
                );
            }
            t
        }
        (Some(c), false) => bail!(
            "{} holds a run ({}): pass --resume to continue it, or choose another --out",
            o.out.display(),
            c.display()
        ),
        (None, _) => new_run(o)?,
    };
    if o.resume && existing.is_some() {
        check_resumed(o, &trainer)?;
    }
    let mc = &trainer.model.config;
    let spec = LoaderSpec {
        shares: o.data_shares.clone(),
        focus: FocusShares {
            leader: trainer.state.config.leader_share,
            start: trainer.state.config.start_share,
        },
        seed: trainer.state.config.seed,
        workers: o.workers,
        ..LoaderSpec::for_model(o.data.clone(), root, mc)
    };
    let mut loader = Loader::open(&spec, &mut |shards_read, shards| {
        on(TrainEvent::Loading {
            shards_read,
            shards,
        })
    })
    .with_context(|| {
        let dirs: Vec<String> = o.data.iter().map(|d| d.display().to_string()).collect();
        format!("reading the training set in {}", dirs.join(","))
    })?;
    on(TrainEvent::Loaded {
        train_frames: crate::model::train::BatchSource::frames(&loader).0,
        focus_frames: loader.focus_frames(),
    });
    trainer.run_until(&mut loader, stop, o.stop_at, &mut |p| {
        on(TrainEvent::Step(p))
    })?;
    write_loss_png(&o.out, &trainer.state.log)?;
    Ok(report(o, &trainer, &loader))
}

/// The options that no run takes, refused before any file is touched.
fn check_options(o: &TrainOptions) -> anyhow::Result<()> {
    use anyhow::bail;
    if o.steps == Some(0) {
        bail!("--steps 0: nothing to train");
    }
    if o.batch == 0 {
        bail!("--batch 0: a batch needs at least one sample");
    }
    let cfg = model_config(o.preset, o.m_per_px).map_err(anyhow::Error::msg)?;
    check_batch_fits(&cfg, o.batch).map_err(anyhow::Error::msg)?;
    if o.workers > crate::runtime::MAX_JOBS {
        bail!(
            "--workers {}: past the bound of {} loader threads",
            o.workers,
            crate::runtime::MAX_JOBS
        );
    }
    Ok(())
}

/// A fresh run in `o.out`: its settings checked, its model initialised (or `--init-from`).
fn new_run(o: &TrainOptions) -> anyhow::Result<Trainer> {
    use anyhow::{Context, bail};
    // A folder with a model and no run is someone's result: never overwritten unasked.
    let model = o.out.join("model.safetensors");
    if model.is_file() && !o.replace {
        bail!(
            "{} holds a trained model and no run to resume: choose another --out, or pass --replace to overwrite it",
            o.out.display()
        );
    }
    let mut cfg = TrainConfig {
        batch: o.batch,
        seed: o.seed,
        bf16: false,
        checkpoint_every: o.checkpoint_every,
        val_every: o.checkpoint_every,
        ..TrainConfig::default()
    };
    if let Some(s) = o.steps {
        cfg.steps = s;
    }
    (cfg.bf16, cfg.bf16_choice) = o.bf16.resolve(o.device);
    cfg.data_shares = o.data_shares.clone();
    for (flag, share, what) in [
        ("--leader-share", o.leader_share, "closing on a leader"),
        ("--start-share", o.start_share, "starting from a standstill"),
    ] {
        if !(0.0..1.0).contains(&share) {
            bail!("{flag} {share}: a share in [0, 1), of the samples drawn from frames {what}");
        }
    }
    if o.leader_share + o.start_share >= 1.0 {
        bail!(
            "--leader-share {} and --start-share {} add up to 1 or more: leave a share for the other frames",
            o.leader_share,
            o.start_share
        );
    }
    cfg.leader_share = o.leader_share;
    cfg.start_share = o.start_share;
    if let Some(lr) = o.peak_lr {
        if !(lr.is_finite() && lr > 0.0) {
            bail!("--peak-lr {lr}: a learning rate is a positive number");
        }
        cfg.peak_lr = lr;
    }
    let model_cfg = model_config(o.preset, o.m_per_px).map_err(anyhow::Error::msg)?;
    let init = match &o.init_from {
        Some(dir) => {
            let loaded = crate::model::LoadedModel::load(dir, tch::Device::Cpu)
                .with_context(|| format!("--init-from {}", dir.display()))?;
            let from = &loaded.model.config;
            if from.preset != o.preset {
                bail!(
                    "--init-from {}: that model is the {} preset, not {}",
                    dir.display(),
                    from.preset.as_str(),
                    o.preset.as_str()
                );
            }
            // A finer raster than the source's starts from its weights, the stem's spread over
            // the finer pixels: what the two rasters share (their block means) reads the same.
            let factor = if from.m_per_px == model_cfg.m_per_px {
                1
            } else {
                match model_cfg.finer_than(from) {
                    Some(f) => f,
                    None => bail!(
                        "--init-from {}: that model reads {} m/px and this run {} m/px; a run starts from a model only at its resolution or a whole-multiple finer one, with a patchify stem",
                        dir.display(),
                        from.m_per_px,
                        model_cfg.m_per_px
                    ),
                }
            };
            cfg.init_from = Some(crate::model::train::InitFrom {
                model: dir.display().to_string(),
                weights_sha256: loaded.weights_sha256,
                stem_spread: (factor > 1).then_some(factor),
            });
            Some((dir.join("model.safetensors"), factor))
        }
        None => None,
    };
    let mut t = Trainer::new(&o.out, model_cfg, cfg, o.device)?;
    if let Some((weights, factor)) = init {
        crate::model::load_weights_finer(&mut t.vs, &weights, factor)?;
    }
    Ok(t)
}

/// A resumed run keeps what it started with: refused when the options ask for other.
fn check_resumed(o: &TrainOptions, trainer: &Trainer) -> anyhow::Result<()> {
    use anyhow::bail;
    if o.init_from.is_some() || o.peak_lr.is_some() {
        bail!("--init-from and --peak-lr start a run; a resumed run keeps its own");
    }
    // A resumed run draws its batches from its own shares; others would change the curve.
    let c = &trainer.state.config;
    for (flag, run, given) in [
        (
            "--data-shares",
            format!("{:?}", c.data_shares),
            format!("{:?}", o.data_shares),
        ),
        (
            "--leader-share",
            c.leader_share.to_string(),
            o.leader_share.to_string(),
        ),
        (
            "--start-share",
            c.start_share.to_string(),
            o.start_share.to_string(),
        ),
    ] {
        if run != given {
            bail!(
                "{flag} {given}: the run in {} draws {run}; resume it with the same",
                o.out.display()
            );
        }
    }
    Ok(())
}

/// What the piece of training did.
fn report(o: &TrainOptions, trainer: &Trainer, loader: &Loader) -> TrainReport {
    let log = &trainer.state.log;
    let secs: f64 = log.iter().map(|r| r.secs).sum();
    let wait: f64 = log.iter().map(|r| r.secs * r.data_wait_share).sum();
    let (train_frames, val_frames) = crate::model::train::BatchSource::frames(loader);
    TrainReport {
        out: o.out.clone(),
        steps_done: trainer.state.step,
        samples_seen: trainer.state.samples_seen,
        train_secs: trainer.state.train_secs,
        samples_per_sec: trainer.state.samples_seen as f64 / trainer.state.train_secs.max(1e-9),
        data_wait_share: wait / secs.max(1e-9),
        last_train_loss: log.last().map(|r| r.train_loss),
        last_val_loss: log.iter().rev().find_map(|r| r.val_loss),
        train_frames,
        val_frames,
    }
}

/// One run's validation loss, for `model curves`.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Curve {
    pub name: String,
    pub dir: PathBuf,
    /// (step, samples seen, validation loss) at each validation.
    pub val: Vec<(u64, u64, f64)>,
    /// Wall seconds per training step over the whole log.
    pub secs_per_step: f64,
}

/// `model curves`: the validation loss of each run (`NAME`, its folder with `loss.csv`) against
/// samples seen on one PNG, log scale; the runs must log on the same steps to be compared.
pub fn curves(runs: &[(String, PathBuf)], png: &Path) -> anyhow::Result<Vec<Curve>> {
    use anyhow::{Context, bail};
    let mut out = Vec::new();
    for (name, dir) in runs {
        let path = dir.join("loss.csv");
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("reading {}", path.display()))?;
        let log = crate::model::train::read_loss_csv(&text, &path).map_err(anyhow::Error::msg)?;
        let val: Vec<(u64, u64, f64)> = log
            .iter()
            .filter_map(|r| r.val_loss.map(|v| (r.step, r.samples, v)))
            .collect();
        if val.is_empty() {
            bail!("{}: no validation loss logged yet", path.display());
        }
        let steps = log.last().map_or(0, |r| r.step).max(1);
        out.push(Curve {
            name: name.clone(),
            dir: dir.clone(),
            val,
            secs_per_step: log.iter().map(|r| r.secs).sum::<f64>() / steps as f64,
        });
    }
    let labels: Vec<&str> = out.iter().map(|c| c.name.as_str()).collect();
    let points: Vec<Vec<(f64, f64)>> = out
        .iter()
        .map(|c| c.val.iter().map(|(_, n, v)| (*n as f64, *v)).collect())
        .collect();
    crate::plot::line_png(
        png,
        "validation CFM loss",
        "training samples seen",
        "loss (log)",
        &crate::plot::palette_lines(&labels, &points),
        true,
    )?;
    Ok(out)
}

/// `loss.png`: train and validation loss against samples seen.
pub fn write_loss_png(out: &Path, log: &[crate::model::train::LossRow]) -> anyhow::Result<()> {
    let train: Vec<(f64, f64)> = log
        .iter()
        .map(|r| (r.samples as f64, r.train_loss))
        .collect();
    let val: Vec<(f64, f64)> = log
        .iter()
        .filter_map(|r| r.val_loss.map(|v| (r.samples as f64, v)))
        .collect();
    crate::plot::line_png(
        &out.join("loss.png"),
        "CFM loss",
        "training samples seen",
        "loss (log)",
        &[
            crate::plot::Line {
                label: "train",
                points: &train,
                color: [31, 119, 180],
            },
            crate::plot::Line {
                label: "validation",
                points: &val,
                color: [255, 127, 14],
            },
        ],
        true,
    )?;
    Ok(())
}
