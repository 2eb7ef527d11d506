use super::*;

#[derive(Debug, Args)]
pub struct TrainArgs {
    /// The dataset folder (made by `collect`; its curated episodes are trained on), or several,
    /// comma-separated, trained on as one set (e.g. expert data and a supervised collection).
    #[arg(long, value_delimiter = ',', required = true)]
    pub(super) data: Vec<PathBuf>,
    /// With several --data: the share of the training samples drawn from each, comma-separated
    /// (e.g. 0.5,0.5) [default: uniform over all frames].
    #[arg(long, value_delimiter = ',')]
    pub(super) data_shares: Vec<f64>,
    /// Model preset: paper (768 px, ~15M parameters, for a GPU), small (the CPU model) or tiny
    /// (for tests); `flowsim model info --preset P` gives its raster and layers.
    #[arg(long, default_value = "small")]
    pub(super) preset: crate::protocol::Preset,
    /// The raster's resolution [default: the preset's]: the preset's field of view at M m/px,
    /// a whole fraction of the preset's (small: 1, so 0.5 draws 384 px), with the stem's stride
    /// scaled alike so that every layer behind the stem stays the preset's. With --init-from a
    /// model at the preset's resolution, its stem's weights are spread over the finer pixels.
    #[arg(long, value_name = "M")]
    pub(super) m_per_px: Option<f64>,
    /// Output folder.
    #[arg(long)]
    pub(super) out: PathBuf,
    /// Total optimizer steps of the run [default: 10000, or the resumed run's own]; the cosine
    /// schedule spans them.
    #[arg(long)]
    pub(super) steps: Option<u64>,
    /// Samples per step.
    #[arg(long, default_value_t = 32)]
    pub(super) batch: usize,
    /// auto (CUDA where present), cpu or cuda.
    #[arg(long, default_value = "auto")]
    pub(super) device: crate::model::DeviceChoice,
    /// Seed of the initialization, the batches, t and eps.
    #[arg(long, default_value_t = 0)]
    pub(super) seed: u64,
    /// Continue the run in --out from its last checkpoint.
    #[arg(long)]
    pub(super) resume: bool,
    /// Start a new run in --out even where a trained model lies there (a folder with a model
    /// and no checkpoints is refused without it: `train` never overwrites a result unasked).
    #[arg(long, conflicts_with = "resume")]
    pub(super) replace: bool,
    /// Stop with a checkpoint after step N, the schedule still spanning --steps: a run in
    /// pieces (resume it with --resume).
    #[arg(long, value_name = "N")]
    pub(super) stop_at: Option<u64>,
    /// libtorch threads [default: all cores; the loader's workers mostly wait on a full queue].
    #[arg(long)]
    pub(super) threads: Option<usize>,
    /// Threads that draw rasters.
    #[arg(long, default_value_t = 1)]
    pub(super) workers: usize,
    /// bf16 autocast of the forward pass, fp32 master weights: auto uses it on CUDA and on a
    /// CPU with AMX or AVX-512 BF16 units (elsewhere libtorch emulates bf16, slower than float);
    /// on and off force it. The choice and why are kept in config.json (train.config.bf16_choice).
    #[arg(long, default_value = "auto", value_name = "auto|on|off")]
    pub(super) bf16: crate::model::train::Bf16,
    /// Fine-tune: start this new run from the weights of the model in this folder (same
    /// preset) instead of a seeded initialization; a fresh optimizer and schedule.
    #[arg(long, value_name = "MODEL_DIR", conflicts_with = "resume")]
    pub(super) init_from: Option<PathBuf>,
    /// The schedule's peak learning rate [default: the paper's 5e-4].
    #[arg(long, conflicts_with = "resume")]
    pub(super) peak_lr: Option<f64>,
    /// The share of the training samples drawn from the frames in which the ego closes on a
    /// leader ahead on its route, or waits close behind one (within 40 m, more than 1 m/s
    /// faster, or nearer than 4 m plus a 1.5 s gap), a few percent of an expert's frames.
    /// 0: uniform.
    #[arg(long, default_value_t = 0.0)]
    pub(super) leader_share: f64,
    /// The share of the training samples drawn from the frames in which the ego pulls away from
    /// a standstill (slower than 0.5 m/s, the label's first second accelerating by more than
    /// 0.3 m/s^2 on average), about 2% of an expert's frames: an expert waits at yield lines and
    /// lights far more often than it starts, and a model taught that learns to stay stopped.
    /// 0: uniform. With --leader-share, below 1 together.
    #[arg(long, default_value_t = 0.0)]
    pub(super) start_share: f64,
    /// A checkpoint (and a validation loss) every N steps: what a kill can cost at most.
    #[arg(long, default_value_t = 250)]
    pub(super) checkpoint_every: u64,
    /// Print one JSON report on stdout at the end.
    #[arg(long)]
    pub(super) json: bool,
}

pub(super) fn train(a: TrainArgs) -> Result<()> {
    let workers = a.workers.max(1);
    let opts = crate::training::TrainOptions {
        data: a.data,
        out: a.out,
        preset: a.preset,
        m_per_px: a.m_per_px,
        steps: a.steps,
        batch: a.batch,
        device: device(a.device)?,
        seed: a.seed,
        resume: a.resume,
        replace: a.replace,
        workers,
        bf16: a.bf16,
        checkpoint_every: a.checkpoint_every,
        stop_at: a.stop_at,
        init_from: a.init_from,
        peak_lr: a.peak_lr,
        data_shares: a.data_shares,
        leader_share: a.leader_share,
        start_share: a.start_share,
    };
    let stop = std::sync::atomic::AtomicBool::new(false);
    let bar = progress(0, "train");
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{prefix:>12} [{bar:30}] {pos}/{len} {elapsed} eta {eta} {wide_msg}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    let mut loading = true;
    let report =
        crate::training::train(&scenario::project_root(), &opts, &stop, &mut |e| match e {
            crate::training::TrainEvent::Loading {
                shards_read,
                shards,
            } => {
                bar.set_length(shards as u64);
                bar.set_position(shards_read as u64);
                bar.set_message("reading shards");
            }
            crate::training::TrainEvent::Loaded {
                train_frames,
                focus_frames,
            } => {
                for (kind, n) in focus_frames {
                    bar.suspend(|| {
                        eprintln!(
                            "{n} of {train_frames} training frames ({:.2}%) {}",
                            100.0 * n as f64 / train_frames.max(1) as f64,
                            kind.name()
                        )
                    });
                }
            }
            crate::training::TrainEvent::Step(p) => {
                if loading {
                    loading = false;
                    bar.reset();
                    bar.set_length(p.steps);
                }
                bar.set_position(p.step);
                bar.set_message(format!(
                    "loss {:.4}  {:.0} samples/s  data wait {:.0}%",
                    p.loss,
                    p.samples_per_sec,
                    100.0 * p.data_wait_share
                ));
            }
        })?;
    bar.finish_and_clear();
    eprintln!(
        "trained to step {} ({} samples, {:.0} s, {:.1} samples/s, {:.1}% of step time waiting for data); train loss {}, validation loss {}; {} training and {} validation frames; wrote {}",
        report.steps_done,
        report.samples_seen,
        report.train_secs,
        report.samples_per_sec,
        100.0 * report.data_wait_share,
        report
            .last_train_loss
            .map_or("-".to_owned(), |v| format!("{v:.4}")),
        report
            .last_val_loss
            .map_or("-".to_owned(), |v| format!("{v:.4}")),
        report.train_frames,
        report.val_frames,
        report.out.display()
    );
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    }
    Ok(())
}

impl TrainArgs {
    /// libtorch's threads for this command: all cores unless --threads.
    pub(super) fn torch_threads(&self, cores: usize) -> usize {
        self.threads.unwrap_or(cores)
    }
}
