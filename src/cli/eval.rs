use super::*;

/// Which split `eval` runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SplitArg {
    Id,
    Ood,
    Extra,
    All,
}

/// What an evaluation runs: `eval`'s settings, shared by `bench sweep`.
#[derive(Debug, Args)]
pub struct EvalSelection {
    /// id (in-distribution), ood (out-of-distribution), all (both: the paper's fixed 500), or
    /// extra (outside the fixed 500: the highways above 90 km/h, category highway_fast).
    #[arg(long, default_value = "all")]
    pub(super) split: SplitArg,
    /// Only these categories (comma-separated: street, tjunction, crossroad, roundabout,
    /// highway, heldout, highway_fast); default: all of the split.
    #[arg(long, value_delimiter = ',')]
    pub(super) category: Vec<crate::scenario::Category>,
    /// Only these scenarios (comma-separated names).
    #[arg(long, value_delimiter = ',')]
    pub(super) scenario: Vec<String>,
    /// Who drives: `model` (the learned planner in --model, at each --nfe and --solver),
    /// `expert` (the privileged rules) or `lane` (pure pursuit + IDM, no lights or yielding).
    #[arg(long, default_value = "model")]
    pub(super) driver: crate::planner::DriverKind,
    /// The model's folder [default: models/flow_small in the project root].
    #[arg(long)]
    pub(super) model: Option<PathBuf>,
    /// NFE values, comma-separated (model only).
    #[arg(long, value_delimiter = ',', default_value = "10")]
    pub(super) nfe: Vec<usize>,
    /// Solvers, comma-separated (model only).
    #[arg(long, value_delimiter = ',', default_value = "euler")]
    pub(super) solver: Vec<crate::model::Solver>,
    /// Planner latencies to sweep, ms, comma-separated: each plan applies only that long after
    /// the observation it came from, in simulated time, and the previous plan runs meanwhile.
    /// `auto` is the latency `bench planner` measured for the model's preset, solver and NFE on
    /// CPU (results/bench/planner.json; one solver and NFE only). Default: plans apply at once.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub(super) latency_ms: Vec<crate::eval::Latency>,
    /// A stratified sample of K initial conditions of the selection: every category, scenario
    /// and init index in proportion, the same K and selection always the same items (part of
    /// the settings). `screen`: the screening set, 100 (with --split all: 100 of the 500).
    #[arg(long, value_parser = crate::eval::sample::parse_sample)]
    pub(super) sample: Option<usize>,
    /// Run only shard I of N (every N-th episode); default: from SLURM_ARRAY_TASK_ID and
    /// SLURM_ARRAY_TASK_COUNT, or JOB_COMPLETION_INDEX with --shard-count, or all.
    #[arg(long)]
    pub(super) shard: Option<crate::eval::Shard>,
    /// The shard count that goes with Kubernetes' JOB_COMPLETION_INDEX.
    #[arg(long)]
    pub(super) shard_count: Option<usize>,
    #[command(flatten)]
    pub(super) vehicle: VehicleArgs,
    /// Where the model plans (model only): cpu, cuda (the first GPU) or auto (CUDA where
    /// present). Part of the settings, as the device it resolves to: the two round differently.
    #[arg(long, default_value = "cpu")]
    pub(super) device: crate::model::DeviceChoice,
    /// The model plans in bf16 (model only; part of the settings).
    #[arg(long)]
    pub(super) bf16: bool,
    /// Model only; part of the settings: which code runs the encoder and the U-Net, `native` (this crate's loops, within
    /// float rounding of libtorch and about twice as fast; CPU float only) or `tch` (libtorch,
    /// the reference and the training path) [default: native on the CPU, tch on a GPU or in
    /// bf16]. The two give other bits.
    #[arg(long)]
    pub(super) inference: Option<crate::model::InferencePath>,
    /// libtorch's intra-op threads in each worker (and in a planner server). Part of the
    /// settings: each count gives its own bits.
    #[arg(long, default_value_t = 1)]
    pub(super) threads: usize,
}

#[derive(Debug, Args)]
pub struct EvalArgs {
    #[command(flatten)]
    pub(super) sel: EvalSelection,
    /// Worker processes.
    #[arg(long, default_value_t = 2)]
    pub(super) jobs: usize,
    /// Output folder.
    #[arg(long)]
    pub(super) out: PathBuf,
    /// Print the summary as one JSON document on stdout.
    #[arg(long)]
    pub(super) json: bool,
    /// One planner server in this process plans for every worker, in batches (model only):
    /// the workers render and simulate, and the episodes are the same bits as without it.
    #[arg(long)]
    pub(super) planner_server: bool,
    #[command(flatten)]
    pub(super) server: ServerArgs,
    /// Start over: delete what an earlier evaluation left in --out (eval.json, its records,
    /// traces, crash bundles and summaries) before running. Without it, an --out whose
    /// settings or inputs differ from these is refused.
    #[arg(long)]
    pub(super) restart: bool,
    /// Internal: run as worker I of --jobs (started by the coordinator).
    #[arg(long, hide = true)]
    pub(super) worker: Option<usize>,
    /// Internal: the planner server's socket (given by the coordinator to its workers).
    #[arg(long, hide = true)]
    pub(super) planner_socket: Option<PathBuf>,
    /// Internal: the first item a worker may run (a crashed worker's successor's).
    #[arg(long, hide = true, default_value_t = 0)]
    pub(super) from: usize,
}

#[derive(Debug, Args)]
pub struct ServerArgs {
    /// The planner server's batching: how long a batch waits, after its first request, for the
    /// workers that have not asked yet (a worker loading a scenario must not stall the rest), ms.
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    pub(super) server_wait_ms: f64,
}

impl ServerArgs {
    pub(super) fn wait(&self) -> Result<std::time::Duration> {
        if !(self.server_wait_ms.is_finite() && self.server_wait_ms >= 0.0) {
            bail!(
                "--server-wait-ms {}: give a number of milliseconds, 0 or more",
                self.server_wait_ms
            );
        }
        Ok(std::time::Duration::from_secs_f64(
            self.server_wait_ms / 1000.0,
        ))
    }
}

/// The settings `eval` (and `bench sweep`) run, resolved by the library.
pub(super) fn eval_settings(root: &Path, a: &EvalSelection) -> Result<crate::eval::EvalSettings> {
    let sel = crate::eval::Selection {
        split: match a.split {
            SplitArg::Id => Some(Split::Id),
            SplitArg::Ood => Some(Split::Ood),
            SplitArg::Extra => Some(Split::Extra),
            SplitArg::All => None,
        },
        categories: a.category.clone(),
        scenarios: a.scenario.clone(),
        driver: a.driver,
        model: a.model.clone(),
        nfes: a.nfe.clone(),
        solvers: a.solver.clone(),
        latencies: a.latency_ms.clone(),
        sample: a.sample,
        shard: a.shard,
        shard_count: a.shard_count,
        vehicle: a.vehicle.vehicle,
        dynamics: a.vehicle.dynamics.clone(),
        device: a.device,
        bf16: a.bf16,
        inference: a.inference,
        threads: a.threads,
    };
    let auto = crate::bench::auto_latency_us(root);
    Ok(crate::eval::EvalSettings::resolve(root, &sel, &auto)?)
}

pub(super) fn eval(a: EvalArgs) -> Result<()> {
    let root = scenario::project_root();
    if let Some(w) = a.worker {
        let rt = Runtime::discover()?;
        let stop = crate::pool::stop_on_stdin_close();
        let mut stdout = std::io::stdout();
        crate::eval::worker(
            &rt,
            &root,
            &a.out,
            crate::eval::WorkerSlot {
                index: w,
                jobs: a.jobs.max(1),
                from: a.from,
                planner_socket: a.planner_socket.as_deref(),
            },
            &stop,
            &mut stdout,
        )?;
        return Ok(());
    }
    if a.planner_server && a.sel.driver != crate::planner::DriverKind::Model {
        bail!("--planner-server: the expert plans without a model, give --driver model");
    }
    let server_wait = match a.planner_server {
        true => Some(a.server.wait()?),
        false => None,
    };
    crate::runtime::check_jobs(a.jobs).map_err(anyhow::Error::msg)?;
    let settings = eval_settings(&root, &a.sel)?;
    let shard = settings.shard;
    let exe = std::env::current_exe().context("locating this binary")?;
    let bar = progress(0, "eval");
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{prefix:>12} [{bar:30}] {pos}/{len} episodes {elapsed} eta {eta}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    let run = crate::eval::EvalRun {
        jobs: a.jobs,
        exe: &exe,
        planner_server: server_wait,
        restart: a.restart,
    };
    let report = crate::eval::eval(&root, &a.out, &settings, &run, &mut |p| {
        bar.set_length(p.total as u64);
        bar.set_position(p.done as u64);
    })?;
    bar.finish_and_clear();
    if report.ran > 0 {
        let (per_min, per_worker) = report.episodes_per_min();
        eprintln!(
            "eval: ran {} episodes in {:.1} s with {} worker(s): {per_min:.2} episodes/min, {per_worker:.2} per worker",
            report.ran, report.ran_secs, report.workers
        );
    }
    if let Some(s) = &report.server {
        eprintln!(
            "eval: the planner server planned {} times in {} batches (mean {:.2}, largest {}) for {} worker(s), {:.1} s in the model",
            s.plans,
            s.batches,
            s.mean_batch(),
            s.largest_batch,
            s.workers,
            s.plan_secs
        );
    }
    eprintln!(
        "eval: {} episodes (shard {}/{}) in {}",
        report.episodes,
        shard.index,
        shard.count,
        report.out.display()
    );
    print_summary(&report.summary);
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report.summary)?);
    }
    if let Some(first) = report.unfinished.first() {
        bail!(
            "{} of {} episodes did not finish ({} crashed; a rerun of the same command plays them again), the first: {first}",
            report.unfinished.len(),
            report.episodes,
            report.crashed
        );
    }
    Ok(())
}

/// `eval`'s terminal table: one line per configuration and split, the columns of
/// [`crate::metrics::Summary::columns`] that have a short header.
fn print_summary(
    summary: &std::collections::BTreeMap<
        String,
        std::collections::BTreeMap<String, crate::metrics::Summary>,
    >,
) {
    use crate::metrics::Cell;
    let shown = |s: &crate::metrics::Summary| {
        let cols = s.columns();
        cols.into_iter()
            .filter_map(|c| c.short.map(|h| (h, c.cell)))
            .collect::<Vec<_>>()
    };
    let mut header = format!("  {:<22} {:>5}", "configuration", "split");
    for h in crate::metrics::Summary::headers()
        .into_iter()
        .filter_map(|(_, short)| short)
    {
        header.push_str(&format!(" {h:>9}"));
    }
    eprintln!("{header}");
    for (label, by) in summary {
        for (split, s) in by {
            let mut line = format!("  {label:<22} {split:>5}");
            for (_, cell) in shown(s) {
                let text = match cell {
                    Cell::Rate { share, .. } | Cell::Share(share) => {
                        format!("{:.1}%", 100.0 * share)
                    }
                    Cell::Mean(v) => v.map_or("-".to_owned(), |v| format!("{v:.2}")),
                    Cell::Count(n) => n.to_string(),
                };
                line.push_str(&format!(" {text:>9}"));
            }
            eprintln!("{line}");
        }
    }
}
