use super::*;

#[derive(Debug, Args)]
pub struct CollectArgs {
    /// Which scenarios: id (training), ood or extra.
    #[arg(long, default_value_t = Split::Id)]
    pub(super) split: Split,
    /// Successful episodes to collect: the first N successful attempts, whatever --jobs, all
    /// of them curated.
    #[arg(long, required_unless_present = "frames", conflicts_with = "frames")]
    pub(super) episodes: Option<usize>,
    /// Or a training set of about N curated frames (the paper's: 2524298): the first
    /// successful attempts whose curation fills N frames in the --roundabout-share mix.
    #[arg(long)]
    pub(super) frames: Option<u64>,
    /// With --frames: the share of the curated frames from roundabouts (the paper's: 0.377).
    #[arg(long, default_value_t = 0.377, requires = "frames")]
    pub(super) roundabout_share: f64,
    /// The dataset folder.
    #[arg(long)]
    pub(super) out: PathBuf,
    /// Worker processes (libsumo runs one simulation per process).
    #[arg(long, default_value_t = 2)]
    pub(super) jobs: usize,
    /// Seed of the initial-condition draws (scenario, route, spawn time, speed, traffic seed).
    #[arg(long, default_value_t = 1)]
    pub(super) seed: u64,
    /// Only these scenario categories (comma-separated: street, tjunction, crossroad,
    /// roundabout, ...); default: all of the split.
    #[arg(long, value_delimiter = ',')]
    pub(super) category: Vec<crate::scenario::Category>,
    /// Successful episodes per shard: what an interruption can cost at most, per worker.
    #[arg(long, default_value_t = 8)]
    pub(super) shard_episodes: usize,
    /// Explore (DART): execute the expert's control plus Ornstein-Uhlenbeck noise (0.3 m/s^2 and
    /// 0.01 1/m, 1 s correlation) and record the expert's own control as the action, so the data
    /// show recoveries from drifts. Recorded in `executed_*`.
    #[arg(long, conflicts_with = "supervise")]
    pub(super) explore: bool,
    /// Supervised (HG-DAgger): the learned planner in this model folder drives, the expert
    /// plans alongside and is recorded as the action, and it takes the wheel for 1 s whenever
    /// the planner brakes more than 1 m/s^2 less than it would, steers more than 0.03 1/m
    /// apart, or stands (under 0.5 m/s) while the expert would accelerate 0.5 m/s^2 more. The
    /// data show the planner's own mistakes with the expert's recoveries. Recorded in
    /// `executed_*`.
    #[arg(long, value_name = "MODEL_DIR")]
    pub(super) supervise: Option<PathBuf>,
    /// With --supervise: Euler steps per plan of the learner.
    #[arg(long, default_value_t = 1, requires = "supervise")]
    pub(super) supervise_nfe: usize,
    /// With --supervise: which code runs the learner's encoder and U-Net, `native` (this crate's loops,
    /// within float rounding of libtorch, about twice as fast) or `tch` (libtorch). Part of the
    /// settings.
    #[arg(long, default_value = "native", requires = "supervise")]
    pub(super) supervise_inference: crate::model::InferencePath,
    #[command(flatten)]
    pub(super) vehicle: VehicleArgs,
    /// Internal: run as worker I of --jobs (started by the coordinator).
    #[arg(long, hide = true)]
    pub(super) worker: Option<usize>,
}

pub(super) fn collect(args: CollectArgs) -> Result<()> {
    use crate::dataset::collect as c;
    let rt = Runtime::discover()?;
    let root = scenario::project_root();
    let out = if args.out.is_absolute() {
        args.out.clone()
    } else {
        std::env::current_dir()?.join(&args.out)
    };
    crate::runtime::check_jobs(args.jobs).map_err(anyhow::Error::msg)?;
    if let Some(w) = args.worker {
        return Ok(c::worker_main(
            &rt,
            &root,
            &out,
            c::WorkerRole {
                index: w,
                jobs: args.jobs,
                episodes: args.episodes.unwrap_or(0),
            },
        )?);
    }
    if args.shard_episodes == 0 {
        bail!("--shard-episodes must be at least 1");
    }
    let mut categories = args.category.clone();
    categories.sort();
    categories.dedup();
    let settings = crate::dataset::manifest::Settings {
        split: args.split,
        categories,
        seed: args.seed,
        vehicle: args.vehicle.vehicle,
        dynamics: in_project(args.vehicle.dynamics.as_deref(), "models/dynamics"),
        shard_episodes: args.shard_episodes,
        exploration: args
            .explore
            .then(crate::planner::explore::Exploration::default),
        supervision: match &args.supervise {
            Some(dir) => {
                let model = std::path::absolute(dir).context("the --supervise folder")?;
                let loaded = crate::model::LoadedModel::load(&model, tch::Device::Cpu)
                    .with_context(|| format!("loading the planner in {}", model.display()))?;
                crate::model::Solver::Euler.steps_for(args.supervise_nfe)?;
                Some(crate::dataset::manifest::Supervision {
                    model,
                    model_sha256: loaded.weights_sha256,
                    nfe: args.supervise_nfe,
                    takeover: crate::planner::supervise::Takeover::default(),
                    inference: args.supervise_inference,
                })
            }
            None => None,
        },
        build: crate::runtime::BUILD.to_owned(),
    };
    let exe = std::env::current_exe()?;
    let target = match (args.episodes, args.frames) {
        (Some(n), _) => c::Target::Episodes(n),
        (None, Some(frames)) => c::Target::Frames {
            frames,
            roundabout_share: args.roundabout_share,
        },
        (None, None) => bail!("collect needs --episodes N or --frames N"),
    };
    let bar = progress(args.episodes.unwrap_or(0), "collect");
    let started = std::time::Instant::now();
    let (m, p) = c::collect(&root, &out, &settings, target, args.jobs, &exe, &mut |p| {
        bar.set_length(p.target_episodes as u64);
        bar.set_position(p.episodes as u64);
        bar.set_message(format!(
            "{} attempts, {:.0} frames/s/worker, RSS {:.0} MiB",
            p.attempts, p.frames_per_sec_per_worker, p.peak_rss_mib
        ));
    })?;
    bar.finish();
    let wall = started.elapsed().as_secs_f64();
    eprintln!(
        "collected {} episodes ({} frames) from {} attempts in {:.1} s with {} workers; outcomes {}",
        m.episodes.len(),
        m.frames,
        m.attempts,
        wall,
        args.jobs,
        crate::dataset::manifest::outcome_counts(&m.outcomes)
    );
    if p.frames > 0 {
        eprintln!(
            "  this run: {} frames recorded, {:.0} frames/s per worker ({:.0} simulated steps/s per worker, failures included), {:.0}x real time per worker; peak worker RSS {:.0} MiB",
            p.frames,
            p.frames_per_sec_per_worker,
            p.steps_per_sec_per_worker,
            p.frames_per_sec_per_worker * crate::protocol::DT_SECS,
            p.peak_rss_mib
        );
    }
    if let Some(t) = &m.takeovers {
        let began: Vec<String> = crate::planner::supervise::TakeoverReason::ALL
            .iter()
            .map(|r| format!("{} {}", r.as_str(), t.began.get(r).copied().unwrap_or(0)))
            .collect();
        eprintln!(
            "  expert takeovers: {} ({}); the expert drove {} of {} steps ({:.1}%)",
            t.began.values().sum::<u64>(),
            began.join(", "),
            t.expert_steps,
            t.steps,
            100.0 * t.expert_steps as f64 / t.steps.max(1) as f64
        );
    }
    eprintln!(
        "  curation keeps {} of {} episodes ({} of {} frames; bin cap {} frames); see `flowsim dataset stats {}`",
        m.curation.kept.len(),
        m.episodes.len(),
        m.curation.kept_frames,
        m.frames,
        m.curation.cap_frames,
        out.display()
    );
    if let Some(first) = p.crashes.first() {
        bail!(
            "SUMO crashed in {} attempts of this collection, each counted as a failed attempt (a rerun of the same command plays them again), the first: {first}",
            p.crashes.len()
        );
    }
    Ok(())
}
