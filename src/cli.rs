//! The command line: clap definitions, each subcommand turned into one library call. Human text
//! goes to stderr; `--json` prints one JSON document on stdout.
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};

use crate::map::Map;
use crate::osm::{BBox, OsmData};
use crate::runtime::Runtime;
use crate::scenario::{self, Scenario, Split};

#[derive(Debug, Parser)]
#[command(
    name = "flowsim",
    version,
    about = "SUMO co-simulation for learned flow-matching driving planners"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Report the versions of SUMO (libsumo, netconvert), libtorch (and CUDA) and rerun that this
    /// binary finds. Exits 2 with the fix when a part is missing.
    Doctor {
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// OpenStreetMap data: generate the shipped Parma extract, or import a real PBF.
    #[command(subcommand)]
    Osm(OsmCommand),
    /// SUMO networks: build them from the extract with netconvert, or describe one.
    #[command(subcommand)]
    Map(MapCommand),
    /// The scenario catalog.
    #[command(subcommand)]
    Scenarios(ScenariosCommand),
    /// Run one closed-loop episode: SUMO traffic around an ego driven by --driver, until
    /// success, out-of-route, timeout or collision. Prints the outcome, duration, route progress
    /// and collisions.
    Run(RunArgs),
    /// Speed measured side by side in one run, printed as ratios.
    #[command(subcommand)]
    Bench(BenchCommand),
    /// The bird's-eye-view raster.
    #[command(subcommand)]
    Bev(BevCommand),
    /// The ego's learned deep dynamics model.
    #[command(subcommand)]
    Dynamics(DynamicsCommand),
    /// Collect expert demonstrations: the expert on randomized initial conditions (not the fixed
    /// evaluation ones) in worker processes; successful episodes go to Parquet shards under
    /// OUT/shards, then curation and OUT/manifest.json. Interrupted (even by kill -9), the same
    /// command resumes where it stopped.
    Collect(CollectArgs),
    /// Datasets made by `collect`.
    #[command(subcommand)]
    Dataset(DatasetCommand),
    /// Train the flow-matching planner on a dataset made by `collect` (rasters drawn on the fly
    /// on worker threads). Writes OUT/config.json + OUT/model.safetensors (the latest weights),
    /// OUT/loss.csv, OUT/loss.png and OUT/checkpoints/. Killed, `--resume` continues from the
    /// last checkpoint with the same loss curve.
    Train(TrainArgs),
    /// The planner model's presets.
    #[command(subcommand)]
    Model(ModelCommand),
    /// Closed-loop evaluation: the driver on every fixed initial condition of the selection,
    /// for each configuration (the expert, or the model at each solver x NFE), in J worker
    /// processes. Writes OUT/episodes/<config>/*.json as episodes end (a rerun resumes),
    /// OUT/episodes.jsonl and OUT/summary.json (CR, at-fault CR, DAC, RP, J_seq, J_exec,
    /// outcome shares, comfort, plan consistency per configuration and split).
    Eval(EvalArgs),
    /// Merge evaluation folders (the shards of one `eval`, or evaluations of several
    /// configurations) into the paper's Table 3 layout (metrics x configuration x split, the
    /// paper's columns beside them), with breakdowns by category and by failure cause. Prints
    /// Markdown; with --out writes report.md, report.csv, report.json and the plots there
    /// (outcome shares per category for each configuration; CR, DAC, RP, J_seq and J_exec
    /// against NFE per solver and split when models were evaluated).
    ///
    /// Every rate (success, CR, at-fault CR, DAC, timeout, out of route) comes with its Wilson
    /// 95% interval. Every configuration after the first is paired with the first on the
    /// initial conditions both hold: the difference of each rate with Newcombe's 95% interval.
    Report {
        /// Folders written by `flowsim eval`; NAME=DIR names a folder, so that two models
        /// evaluated under one configuration (model-euler-nfe10) are told apart and paired:
        /// `report shipped=results/eval/flow_small_s2 new=runs/eval_new`. The first folder's
        /// first configuration is the reference of the paired differences.
        #[arg(required = true)]
        dirs: Vec<crate::report::Input>,
        /// Only the episodes of the stratified sample of K initial conditions of each folder's
        /// selection (`eval --sample`); `screen`: the screening set. A full evaluation then
        /// compares with a screening run on the same initial conditions.
        #[arg(long, value_parser = crate::eval::sample::parse_sample)]
        sample: Option<usize>,
        /// Also write the report files and PNG plots here. A folder that holds a report of
        /// other evaluations is refused unless --replace.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Overwrite a report of other evaluations in --out.
        #[arg(long)]
        replace: bool,
        /// Print the report as one JSON document on stdout instead of Markdown.
        #[arg(long)]
        json: bool,
    },
}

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
    split: SplitArg,
    /// Only these categories (comma-separated: street, tjunction, crossroad, roundabout,
    /// highway, heldout, highway_fast); default: all of the split.
    #[arg(long, value_delimiter = ',')]
    category: Vec<crate::scenario::Category>,
    /// Only these scenarios (comma-separated names).
    #[arg(long, value_delimiter = ',')]
    scenario: Vec<String>,
    /// expert or model.
    #[arg(long, default_value = "model")]
    driver: crate::eval::EvalDriver,
    /// The model's folder [default: models/flow_small in the project root].
    #[arg(long)]
    model: Option<PathBuf>,
    /// NFE values, comma-separated (model only).
    #[arg(long, value_delimiter = ',', default_value = "10")]
    nfe: Vec<usize>,
    /// Solvers, comma-separated (model only).
    #[arg(long, value_delimiter = ',', default_value = "euler")]
    solver: Vec<crate::model::Solver>,
    /// Planner latencies to sweep, ms, comma-separated: each plan applies only that long after
    /// the observation it came from, in simulated time, and the previous plan runs meanwhile.
    /// `auto` is the latency `bench planner` measured for the model's preset, solver and NFE on
    /// CPU (results/bench/planner.json; one solver and NFE only). Default: plans apply at once.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    latency_ms: Vec<String>,
    /// A stratified sample of K initial conditions of the selection: every category, scenario
    /// and init index in proportion, the same K and selection always the same items (part of
    /// the settings). `screen`: the screening set, 100 (with --split all: 100 of the 500).
    #[arg(long, value_parser = crate::eval::sample::parse_sample)]
    sample: Option<usize>,
    /// Run only shard I of N (every N-th episode); default: from SLURM_ARRAY_TASK_ID and
    /// SLURM_ARRAY_TASK_COUNT, or JOB_COMPLETION_INDEX with --shard-count, or all.
    #[arg(long)]
    shard: Option<crate::eval::Shard>,
    /// The shard count that goes with Kubernetes' JOB_COMPLETION_INDEX.
    #[arg(long)]
    shard_count: Option<usize>,
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Where the model plans (model only): cpu, or cuda (the first GPU). Part of the settings:
    /// the two round differently.
    #[arg(long, default_value = "cpu")]
    device: crate::eval::PlanDevice,
    /// The model plans in bf16 (model only; part of the settings).
    #[arg(long)]
    bf16: bool,
    /// libtorch's intra-op threads in each worker (and in a planner server). Part of the
    /// settings: each count gives its own bits.
    #[arg(long, default_value_t = 1)]
    threads: usize,
}

#[derive(Debug, Args)]
pub struct EvalArgs {
    #[command(flatten)]
    sel: EvalSelection,
    /// Worker processes.
    #[arg(long, default_value_t = 2)]
    jobs: usize,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// Print the summary as one JSON document on stdout.
    #[arg(long)]
    json: bool,
    /// One planner server in this process plans for every worker, in batches (model only):
    /// the workers render and simulate, and the episodes are the same bits as without it.
    #[arg(long)]
    planner_server: bool,
    #[command(flatten)]
    server: ServerArgs,
    /// Start over: delete what an earlier evaluation left in --out (eval.json, its records,
    /// traces, crash bundles and summaries) before running. Without it, an --out whose
    /// settings or inputs differ from these is refused.
    #[arg(long)]
    restart: bool,
    /// Internal: run as worker I of --jobs (started by the coordinator).
    #[arg(long, hide = true)]
    worker: Option<usize>,
    /// Internal: the planner server's socket (given by the coordinator to its workers).
    #[arg(long, hide = true)]
    planner_socket: Option<PathBuf>,
    /// Internal: the first item a worker may run (a crashed worker's successor's).
    #[arg(long, hide = true, default_value_t = 0)]
    from: usize,
}

#[derive(Debug, Args)]
pub struct ServerArgs {
    /// The planner server's batching: how long a batch waits, after its first request, for the
    /// workers that have not asked yet (a worker loading a scenario must not stall the rest), ms.
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    server_wait_ms: f64,
}

impl ServerArgs {
    fn wait(&self) -> Result<std::time::Duration> {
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

#[derive(Debug, Args)]
pub struct TrainArgs {
    /// The dataset folder (made by `collect`; its curated episodes are trained on), or several,
    /// comma-separated, trained on as one set (e.g. expert data and a supervised collection).
    #[arg(long, value_delimiter = ',', required = true)]
    data: Vec<PathBuf>,
    /// With several --data: the share of the training samples drawn from each, comma-separated
    /// (e.g. 0.5,0.5) [default: uniform over all frames].
    #[arg(long, value_delimiter = ',')]
    data_shares: Vec<f64>,
    /// Model preset: paper (768 px, ~15M parameters, for a GPU), small (the CPU model) or tiny.
    #[arg(long, default_value = "small")]
    preset: crate::model::ModelPreset,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// Total optimizer steps of the run [default: 10000, or the resumed run's own]; the cosine
    /// schedule spans them.
    #[arg(long)]
    steps: Option<u64>,
    /// Samples per step.
    #[arg(long, default_value_t = 32)]
    batch: usize,
    /// auto (CUDA where present), cpu or cuda.
    #[arg(long, default_value = "auto")]
    device: DeviceArg,
    /// Seed of the initialization, the batches, t and eps.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Continue the run in --out from its last checkpoint.
    #[arg(long)]
    resume: bool,
    /// Start a new run in --out even where a trained model lies there (a folder with a model
    /// and no checkpoints is refused without it: `train` never overwrites a result unasked).
    #[arg(long, conflicts_with = "resume")]
    replace: bool,
    /// Stop with a checkpoint after step N, the schedule still spanning --steps: a run in
    /// pieces (resume it with --resume).
    #[arg(long, value_name = "N")]
    stop_at: Option<u64>,
    /// libtorch threads [default: all cores; the loader's workers mostly wait on a full queue].
    #[arg(long)]
    threads: Option<usize>,
    /// Threads that draw rasters.
    #[arg(long, default_value_t = 1)]
    workers: usize,
    /// bf16 autocast (CUDA only).
    #[arg(long)]
    bf16: bool,
    /// Fine-tune: start this new run from the weights of the model in this folder (same
    /// preset) instead of a seeded initialization; a fresh optimizer and schedule.
    #[arg(long, value_name = "MODEL_DIR", conflicts_with = "resume")]
    init_from: Option<PathBuf>,
    /// The schedule's peak learning rate [default: the paper's 5e-4].
    #[arg(long, conflicts_with = "resume")]
    peak_lr: Option<f64>,
    /// The share of the training samples drawn from the frames in which the ego closes on a
    /// leader ahead on its route, or waits close behind one (within 40 m, more than 1 m/s
    /// faster, or nearer than 4 m plus a 1.5 s gap), a few percent of an expert's frames.
    /// 0: uniform.
    #[arg(long, default_value_t = 0.0)]
    leader_share: f64,
    /// The share of the training samples drawn from the frames in which the ego pulls away from
    /// a standstill (slower than 0.5 m/s, the label's first second accelerating by more than
    /// 0.3 m/s^2 on average), about 2% of an expert's frames: an expert waits at yield lines and
    /// lights far more often than it starts, and a model taught that learns to stay stopped.
    /// 0: uniform. With --leader-share, below 1 together.
    #[arg(long, default_value_t = 0.0)]
    start_share: f64,
    /// A checkpoint (and a validation loss) every N steps: what a kill can cost at most.
    #[arg(long, default_value_t = 250)]
    checkpoint_every: u64,
    /// Print one JSON report on stdout at the end.
    #[arg(long)]
    json: bool,
}

/// Where tensors live.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DeviceArg {
    Auto,
    Cpu,
    Cuda,
}

impl DeviceArg {
    fn device(self) -> Result<tch::Device> {
        Ok(match self {
            DeviceArg::Auto => crate::model::auto_device(),
            DeviceArg::Cpu => tch::Device::Cpu,
            DeviceArg::Cuda => crate::model::cuda_device().map_err(anyhow::Error::msg)?,
        })
    }
}

#[derive(Debug, Subcommand)]
pub enum ModelCommand {
    /// How a trained planner steers back to its route: the ego placed on a route's centreline,
    /// shifted sideways, with no other agents; prints the plan's mean curvature and acceleration
    /// over its first 0.5 s per offset. A planner that keeps its lane steers right from a left
    /// offset (negative curvature) and left from a right one.
    Probe {
        /// The model's folder [default: models/flow_small in the project root].
        #[arg(long)]
        model: Option<PathBuf>,
        /// The scenario.
        #[arg(long, default_value = "parma_street_01")]
        scenario: String,
        /// One of its routes.
        #[arg(long, default_value = "r00")]
        route: String,
        /// Arc lengths along the route, m.
        #[arg(long, value_delimiter = ',', default_value = "40,80")]
        at: Vec<f64>,
        /// Ego speeds, m/s.
        #[arg(long, value_delimiter = ',', default_value = "3,8")]
        speed: Vec<f64>,
        /// Lateral offsets, m (positive left).
        #[arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            default_value = "-2,-1,0,1,2"
        )]
        offset: Vec<f64>,
        /// Leader gaps, m centre to centre along the route: each probe is repeated with one car
        /// that far ahead on the centreline (none: the empty road only).
        #[arg(long, value_delimiter = ',')]
        leader_gap: Vec<f64>,
        /// The leader's speed, m/s.
        #[arg(long, default_value_t = 0.0)]
        leader_speed: f64,
        /// Network evaluations per plan (Euler).
        #[arg(long, default_value_t = 10)]
        nfe: usize,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Does the model brake for the traffic ahead? On frames of a dataset in which the ego
    /// closes on a leader (an agent ahead on its route, slower or near), the plan's first
    /// 0.5 s of acceleration with the frame as recorded and with those leaders taken out, beside
    /// the demonstrator's.
    Leaders {
        /// The model's folder [default: models/flow_small in the project root].
        #[arg(long)]
        model: Option<PathBuf>,
        /// A dataset made by `collect` (its curated episodes, held-out and training alike).
        #[arg(long)]
        data: PathBuf,
        /// At most this many frames, spread over the flagged ones.
        #[arg(long, default_value_t = 200)]
        frames: usize,
        /// Network evaluations per plan (Euler).
        #[arg(long, default_value_t = 10)]
        nfe: usize,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// A preset's raster, architecture and parameter counts (encoder, U-Net, total).
    Info {
        /// paper, small or tiny.
        #[arg(long)]
        preset: crate::model::ModelPreset,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
}

#[derive(Debug, Args)]
pub struct CollectArgs {
    /// Which scenarios: id (training), ood or extra.
    #[arg(long, default_value = "id")]
    split: Split,
    /// Successful episodes to collect: the first N successful attempts, whatever --jobs, all
    /// of them curated.
    #[arg(long, required_unless_present = "frames", conflicts_with = "frames")]
    episodes: Option<usize>,
    /// Or a training set of about N curated frames (the paper's: 2524298): the first
    /// successful attempts whose curation fills N frames in the --roundabout-share mix.
    #[arg(long)]
    frames: Option<u64>,
    /// With --frames: the share of the curated frames from roundabouts (the paper's: 0.377).
    #[arg(long, default_value_t = 0.377, requires = "frames")]
    roundabout_share: f64,
    /// The dataset folder.
    #[arg(long)]
    out: PathBuf,
    /// Worker processes (libsumo runs one simulation per process).
    #[arg(long, default_value_t = 2)]
    jobs: usize,
    /// Seed of the initial-condition draws (scenario, route, spawn time, speed, traffic seed).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Only these scenario categories (comma-separated: street, tjunction, crossroad,
    /// roundabout, ...); default: all of the split.
    #[arg(long, value_delimiter = ',')]
    category: Vec<crate::scenario::Category>,
    /// Successful episodes per shard: what an interruption can cost at most, per worker.
    #[arg(long, default_value_t = 8)]
    shard_episodes: usize,
    /// Explore (DART): execute the expert's control plus Ornstein-Uhlenbeck noise (0.3 m/s^2 and
    /// 0.01 1/m, 1 s correlation) and record the expert's own control as the action, so the data
    /// show recoveries from drifts. Recorded in `executed_*`.
    #[arg(long, conflicts_with = "supervise")]
    explore: bool,
    /// Supervised (HG-DAgger): the learned planner in this model folder drives, the expert
    /// plans alongside and is recorded as the action, and it takes the wheel for 1 s whenever
    /// the planner brakes more than 1 m/s^2 less than it would or steers more than 0.03 1/m
    /// apart. The data show the planner's own mistakes with the expert's recoveries. Recorded
    /// in `executed_*`.
    #[arg(long, value_name = "MODEL_DIR")]
    supervise: Option<PathBuf>,
    /// With --supervise: Euler steps per plan of the learner.
    #[arg(long, default_value_t = 1, requires = "supervise")]
    supervise_nfe: usize,
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Internal: run as worker I of --jobs (started by the coordinator).
    #[arg(long, hide = true)]
    worker: Option<usize>,
}

#[derive(Debug, Subcommand)]
pub enum DatasetCommand {
    /// The paper's Table 2 for a dataset (curated and as collected): frames (urban and
    /// roundabout), ego speed, acceleration and |curvature| as mean +/- std, the share of
    /// frames stopped, and the (a, kappa) bins before and after curation.
    Stats {
        /// The dataset folder (holds manifest.json).
        dir: PathBuf,
        /// Also write PNG histograms of acceleration, curvature and speed into this folder.
        #[arg(long)]
        plots: Option<PathBuf>,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
}

#[derive(Debug, Args, Clone)]
pub struct VehicleArgs {
    /// What moves the ego: the learned deep dynamics model (default, as in the paper), the
    /// reference plant it was trained on, or the kinematic bicycle.
    #[arg(long, default_value = "learned")]
    vehicle: crate::vehicle::VehicleKind,
    /// The learned model's folder (config.json + model.safetensors) [default: models/dynamics
    /// in the project root].
    #[arg(long)]
    dynamics: Option<PathBuf>,
}

fn vehicle_model(args: &VehicleArgs) -> Result<Box<dyn crate::vehicle::VehicleModel>> {
    Ok(crate::vehicle::by_kind(
        args.vehicle,
        &in_project(args.dynamics.as_deref(), "models/dynamics"),
    )?)
}

#[derive(Debug, Subcommand)]
pub enum DynamicsCommand {
    /// Train the deep dynamics model on fresh plant rollouts with rich excitation and write
    /// DIR/config.json and DIR/model.safetensors.
    Train {
        /// Output folder [default: models/dynamics in the project root].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Overwrite a trained model in --out (the shipped one, by default).
        #[arg(long)]
        replace: bool,
        /// Optimizer steps.
        #[arg(long, default_value_t = 24_000)]
        steps: usize,
        /// Plant rollouts of 30 s each.
        #[arg(long, default_value_t = 800)]
        sequences: usize,
        /// Seed of the rollouts, the initialization and the batches.
        #[arg(long, default_value_t = 1)]
        seed: u64,
    },
    /// One-step and 64-step open-loop errors (position, heading, speed) against the plant on
    /// held-out rollouts: the learned model and the kinematic bicycle.
    Eval {
        /// The model's folder [default: models/dynamics in the project root].
        #[arg(long)]
        model: Option<PathBuf>,
        /// Held-out rollout windows.
        #[arg(long, default_value_t = 500)]
        windows: usize,
        /// Seed of the held-out rollouts (the training used another).
        #[arg(long, default_value_t = 1_000_003)]
        seed: u64,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
}

#[derive(Debug, Subcommand)]
pub enum BevCommand {
    /// Run an episode to --time-secs after the ego's spawn and write
    /// the raster there: FILE is the colour composite, FILE_<channel>.png each channel.
    Render {
        /// The scenario, e.g. parma_roundabout_03.
        #[arg(long)]
        scenario: String,
        /// Its initial condition, 0-9.
        #[arg(long, default_value_t = 0)]
        init: usize,
        /// Seconds after the ego's spawn (the episode's last step if it ends first).
        #[arg(long, default_value_t = 5.0)]
        time_secs: f64,
        /// Raster preset: paper (768 px at 0.25 m/px), small (192 at 1.0) or tiny (64 at 2.0).
        #[arg(long, default_value = "paper")]
        preset: crate::bev::Preset,
        /// Where to write the composite PNG.
        #[arg(long)]
        png: PathBuf,
        #[command(flatten)]
        driver: DriverArgs,
        #[command(flatten)]
        vehicle: VehicleArgs,
    },
}

#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Per-frame raster time at 768 px (paper) and at the small preset, each with coverage
    /// edges and with snapped ones, beside a memset of an output buffer of the same size, on
    /// one core; and the time to draw the episode's static layers.
    Raster {
        /// The scenario whose map is drawn.
        #[arg(long, default_value = "parma_crossroad_07")]
        scenario: String,
        /// Other agents in each frame.
        #[arg(long, default_value_t = 40)]
        agents: usize,
        /// Frames per round (5 rounds; medians are reported).
        #[arg(long, default_value_t = 200)]
        frames: usize,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Plan latency of the flow-matching planner: the encoder (once per plan), the ODE (NFE
    /// U-Net calls) and the total, median and p95, for each solver and NFE, and the throughput
    /// of batched plans. On one libtorch thread unless --threads says otherwise.
    Planner {
        /// Model preset (an untrained model: latency does not depend on the weights).
        #[arg(long, default_value = "small")]
        preset: crate::model::ModelPreset,
        /// Or a trained model's folder (its preset is used).
        #[arg(long)]
        model: Option<PathBuf>,
        /// NFE values, comma-separated (a value a solver cannot divide is skipped for it).
        #[arg(long, value_delimiter = ',', default_value = "1,2,4,8,10")]
        nfe: Vec<usize>,
        /// Solvers, comma-separated.
        #[arg(long, value_delimiter = ',', default_value = "euler,heun,rk4")]
        solver: Vec<crate::model::Solver>,
        /// cpu, cuda or auto.
        #[arg(long, default_value = "cpu")]
        device: DeviceArg,
        /// Rasters per batched plan, for the throughput.
        #[arg(long, default_value_t = 8)]
        batch: usize,
        /// Timed plans per (solver, NFE).
        #[arg(long, default_value_t = 50)]
        plans: usize,
        /// libtorch threads.
        #[arg(long, default_value_t = 1)]
        threads: usize,
        /// Weights and activations in bf16.
        #[arg(long)]
        bf16: bool,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
        /// Also draw the paper's figure: the ODE's integration time against NFE per solver into
        /// FILE, and the ODE's share of the plan against NFE beside it (FILE's stem + _share.png).
        #[arg(long)]
        png: Option<PathBuf>,
    },
    /// The time of one training step (forward, backward, gradient clipping, AdamW) on synthetic
    /// data on the CPU: the tch side of `tools/bench-train-step`, which runs the same model in
    /// PyTorch eager beside it.
    TrainStep {
        /// Model preset.
        #[arg(long, default_value = "small")]
        preset: crate::model::ModelPreset,
        /// Samples per step.
        #[arg(long, default_value_t = 32)]
        batch: usize,
        /// Timed steps (after 3 warm-up steps).
        #[arg(long, default_value_t = 20)]
        steps: usize,
        /// libtorch threads.
        #[arg(long, default_value_t = 2)]
        threads: usize,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// This host's roof, measured now: fp32 GEMM GFLOP/s at 1024^3 and at the small preset's
    /// shapes for each thread count, bf16 at 512^3, and whether the CPU has bf16 units (AMX,
    /// AVX-512 BF16). `bench planner` and `bench train-step` measure it too, in their own run,
    /// and report their GFLOP/s as a ratio to it: a ratio compares across hosts, a time does not.
    Roof {
        /// libtorch thread counts, comma-separated.
        #[arg(long, value_delimiter = ',', default_value = "1,2")]
        threads: Vec<i32>,
        /// Seconds per GEMM shape (5 rounds; the median is reported).
        #[arg(long, default_value_t = 2.0)]
        secs: f64,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Sweep throughput in episodes per minute, without and with the planner server (`eval
    /// --planner-server`): the same model evaluation run twice, into OUT/without and OUT/with,
    /// one after the other. The two must write the same episodes, byte for byte.
    Sweep {
        #[command(flatten)]
        sel: EvalSelection,
        /// Worker processes (one SUMO simulation each).
        #[arg(long, default_value_t = 2)]
        jobs: usize,
        #[command(flatten)]
        server: ServerArgs,
        /// The folder for the two evaluations (both are rerun from scratch).
        #[arg(long)]
        out: PathBuf,
        /// Also write the result as JSON to FILE.
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Bare SUMO stepping against the full flowsim step without a model (traffic, observation,
    /// lane-following driver, ego update, outcome checks), same scenario, demand and seed.
    Sim {
        /// The scenario to time.
        #[arg(long, default_value = "parma_roundabout_09")]
        scenario: String,
        /// Its initial condition.
        #[arg(long, default_value_t = 0)]
        init: usize,
        /// At most this many closed-loop steps per round.
        #[arg(long, default_value_t = 2000)]
        steps: u64,
        /// Alternating rounds of each; medians are reported.
        #[arg(long, default_value_t = 3)]
        rounds: usize,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
}

#[derive(Debug, Args, Clone)]
pub struct DriverArgs {
    /// Who drives the ego: `expert` (privileged rules: IDM, lights, stop signs, yielding by
    /// predicted conflicts), `model` (the learned flow-matching planner in --model) or `lane`
    /// (pure pursuit + IDM along the route, no lights or yielding).
    #[arg(long, default_value = "expert")]
    driver: crate::planner::DriverKind,
    /// With --driver model: the model's folder (config.json + model.safetensors) [default:
    /// models/flow_small in the project root].
    #[arg(long)]
    model: Option<PathBuf>,
    /// With --driver model: network evaluations per plan (Euler 1 per step, Heun 2, RK4 4).
    #[arg(long, default_value_t = 10)]
    nfe: usize,
    /// With --driver model: the ODE solver, euler, heun or rk4.
    #[arg(long, default_value = "euler")]
    solver: crate::model::Solver,
    /// With --driver model: auto (CUDA where present), cpu or cuda.
    #[arg(long, default_value = "cpu")]
    device: DeviceArg,
    /// libtorch threads of this process.
    #[arg(long, default_value_t = 1)]
    threads: usize,
    /// The planner's latency, ms, or `auto` (what `bench planner` measured for the model's
    /// preset, solver and NFE on CPU, from results/bench/planner.json): each plan applies only
    /// that long after its observation, in simulated time, and the previous plan runs meanwhile.
    #[arg(long, allow_hyphen_values = true)]
    latency_ms: Option<String>,
}

impl DriverArgs {
    fn build(&self) -> Result<Box<dyn crate::sim::Driver>> {
        let driver = self.build_instant()?;
        Ok(match &self.latency_ms {
            Some(text) => {
                let model = (self.driver == crate::planner::DriverKind::Model).then(|| {
                    in_project(
                        self.model.as_deref(),
                        crate::planner::flow::DEFAULT_MODEL_DIR,
                    )
                });
                let us = latency_us(
                    &scenario::project_root(),
                    text,
                    model.as_deref(),
                    &[self.solver],
                    &[self.nfe],
                )?;
                Box::new(crate::planner::latency::Delayed::new(
                    driver,
                    us as f64 / 1000.0,
                ))
            }
            None => driver,
        })
    }

    fn build_instant(&self) -> Result<Box<dyn crate::sim::Driver>> {
        use crate::planner::DriverKind;
        Ok(match self.driver {
            DriverKind::Model => {
                let dir = in_project(
                    self.model.as_deref(),
                    crate::planner::flow::DEFAULT_MODEL_DIR,
                );
                Box::new(
                    crate::planner::flow::FlowPlanner::load(
                        &dir,
                        self.device.device()?,
                        self.solver,
                        self.nfe,
                    )
                    .with_context(|| format!("loading the planner in {}", dir.display()))?,
                )
            }
            DriverKind::Expert => Box::new(crate::planner::Expert::default()),
            DriverKind::Lane => Box::new(crate::planner::LaneFollower::default()),
        })
    }
}

#[derive(Debug, Args)]
pub struct RunArgs {
    /// A catalog name (e.g. parma_roundabout_03) or a path to a scenario .toml.
    #[arg(long)]
    scenario: String,
    #[command(flatten)]
    driver: DriverArgs,
    /// Which of the scenario's 10 fixed initial conditions, 0-9.
    #[arg(long, default_value_t = 0)]
    init: usize,
    /// Traffic seed; default: the initial condition's own seed.
    #[arg(long)]
    seed: Option<u64>,
    /// Print one JSON document on stdout instead of text.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    vehicle: VehicleArgs,
    /// Save the rerun recording here [default: runs/<scenario>-init<K>.rrd in the project root].
    #[arg(long, conflicts_with_all = ["rerun_spawn", "rerun_connect", "no_rerun"])]
    rerun_save: Option<PathBuf>,
    /// Stream to a newly spawned rerun viewer (the venv's) instead of a file.
    #[arg(long, conflicts_with_all = ["rerun_connect", "no_rerun"])]
    rerun_spawn: bool,
    /// Stream to a running rerun viewer at this gRPC address, e.g. rerun+http://127.0.0.1:9876/proxy.
    #[arg(long, conflicts_with = "no_rerun")]
    rerun_connect: Option<String>,
    /// Log nothing to rerun.
    #[arg(long)]
    no_rerun: bool,
    /// Log the BEV images every N steps (1 = every 50 ms step).
    #[arg(long, default_value_t = 10)]
    rerun_bev_every: u64,
    /// Raster preset of the logged BEV: paper, small or tiny.
    #[arg(long, default_value = "small")]
    rerun_bev_preset: crate::bev::Preset,
}

#[derive(Debug, Subcommand)]
pub enum OsmCommand {
    /// Regenerate the Parma extract (deterministic: the same bytes every time).
    Synth {
        /// Where to write the OSM XML [default: osm/parma.osm in the project root].
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Keep what lies in a bbox of a real OSM PBF (complete ways with all their nodes) and write
    /// it as OSM XML that `map build` accepts.
    Import {
        /// The OSM PBF file to read, e.g. a regional extract.
        #[arg(long)]
        pbf: PathBuf,
        /// West,South,East,North in degrees.
        #[arg(long, allow_hyphen_values = true)]
        bbox: BBox,
        /// Where to write the OSM XML.
        #[arg(long)]
        out: PathBuf,
    },
}

#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub struct Which {
    /// One scenario by name, e.g. parma_roundabout_03.
    #[arg(long)]
    scenario: Option<String>,
    /// Every scenario under scenarios/.
    #[arg(long)]
    all: bool,
}

#[derive(Debug, Args)]
#[group(required = true, multiple = false)]
pub struct NewSource {
    /// An OSM XML file (or a .pbf) that covers the box.
    #[arg(long)]
    osm: Option<PathBuf>,
    /// An OSM PBF file, e.g. a regional extract: only what lies in the box is read.
    #[arg(long)]
    pbf: Option<PathBuf>,
}

#[derive(Debug, Subcommand)]
pub enum MapCommand {
    /// Crop the OSM extract to each scenario's bbox and run netconvert, writing
    /// sumo_nets/NAME.net.xml (reproducible byte for byte).
    Build {
        #[command(flatten)]
        which: Which,
        /// The OSM extract to crop [default: osm/parma.osm in the project root].
        #[arg(long)]
        osm: Option<PathBuf>,
    },
    /// A scenario's entries, exits and routes on its net: each with its edges and lanes, each
    /// route with its length and its tightest curvature against the car's limit (or why it
    /// cannot be driven); then the net's entry-to-exit routes that the scenario leaves out.
    Routes {
        /// The scenario, e.g. parma_roundabout_03, or a path to its .toml.
        #[arg(long)]
        scenario: String,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Lane, junction, traffic-light and route counts, the area and the total lane length of a
    /// scenario's net.
    Info {
        /// The scenario, e.g. parma_roundabout_03.
        #[arg(long)]
        scenario: String,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
}

/// `scenarios new --lefthand`.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum LeftHand {
    Auto,
    Yes,
    No,
}

#[derive(Debug, Subcommand)]
pub enum ScenariosCommand {
    /// List the scenarios with their split, category and counts.
    List {
        /// Only this split: id (in-distribution) or ood (out-of-distribution).
        #[arg(long)]
        split: Option<Split>,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// A new scenario from real OpenStreetMap data: crop the extract to the box, build the net
    /// with netconvert, find the entries, exits and routes, set traffic from the net, draw 10
    /// initial conditions (seeded by the name), and write osm/NAME.osm (the crop, which `map
    /// build` rebuilds from), sumo_nets/NAME.net.xml and scenarios/NAME.toml. Prints the routes
    /// with their lengths and tightest curvature against the car's limit, and every warning.
    /// Nothing is written unless all of it works.
    New {
        #[command(flatten)]
        source: NewSource,
        /// West,South,East,North in degrees.
        #[arg(long, allow_hyphen_values = true)]
        bbox: BBox,
        /// The scenario's name ([a-z0-9_]+), as `run --scenario` will take it.
        #[arg(long)]
        name: String,
        /// The category [default: guessed from the net: a roundabout, else a lane of 90 km/h or
        /// more (highway), else the most arms at a junction (crossroad, tjunction), else street].
        #[arg(long)]
        category: Option<crate::scenario::Category>,
        /// ood (out of the training distribution: the default for a city the planner has not
        /// seen), id, or extra (outside the fixed 500).
        #[arg(long, default_value = "ood")]
        split: Split,
        /// Replace a scenario of the same name (its .toml, net and extract).
        #[arg(long)]
        replace: bool,
        /// Which side traffic drives on: auto (the roads' driving_side tags, else where the box
        /// lies: coarse boxes around the countries that drive on the left), yes (left-hand) or
        /// no (right-hand).
        #[arg(long, default_value = "auto")]
        lefthand: LeftHand,
    },
    /// Author the catalog: build every layout's net from the extract, compute all feasible
    /// routes, and (re)write scenarios/NAME.toml with traffic and 10 initial conditions each.
    Generate {
        /// The OSM extract [default: osm/parma.osm in the project root].
        #[arg(long)]
        osm: Option<PathBuf>,
    },
}

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    // libtorch's thread pool belongs to the process: set here once, never by a component. Episodes
    // run small models one sample at a time, where idle OpenMP threads spin-wait between steps
    // (they took 90% of a collect worker's CPU with two workers on two cores): one thread, unless
    // the command trains or asks for more.
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads = match &cli.command {
        Command::Train(a) => a.threads.unwrap_or(cores),
        Command::Dynamics(DynamicsCommand::Train { .. }) => cores,
        Command::Run(a) => a.driver.threads,
        Command::Bev(BevCommand::Render { driver, .. }) => driver.threads,
        Command::Bench(BenchCommand::Planner { threads, .. })
        | Command::Bench(BenchCommand::TrainStep { threads, .. }) => *threads,
        _ => 1,
    };
    tch::set_num_threads(threads.max(1) as i32);
    let result = match cli.command {
        Command::Doctor { json } => return doctor(json),
        Command::Osm(cmd) => osm(cmd),
        Command::Map(cmd) => map(cmd),
        Command::Scenarios(cmd) => scenarios(cmd),
        Command::Run(args) => run(args),
        Command::Bench(cmd) => bench(cmd),
        Command::Bev(cmd) => bev(cmd),
        Command::Dynamics(cmd) => dynamics(cmd),
        Command::Collect(args) => collect(args),
        Command::Dataset(cmd) => dataset(cmd),
        Command::Train(args) => train(args),
        Command::Model(cmd) => model(cmd),
        Command::Eval(args) => eval(args),
        Command::Report {
            dirs,
            sample,
            out,
            replace,
            json,
        } => report(&dirs, sample, out.as_deref(), replace, json),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => fail(&one_line_cause(&e), 1),
    }
}

/// The error's chain on one line, leaving out a cause that the message before already says (an
/// I/O error that its path-naming wrapper prints too).
fn one_line_cause(e: &anyhow::Error) -> String {
    let mut out = String::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if !out.contains(&text) {
            if !out.is_empty() {
                out.push_str(": ");
            }
            out.push_str(&text);
        }
    }
    out
}

fn doctor(json: bool) -> ExitCode {
    match crate::doctor::run() {
        Ok(report) => {
            if json {
                match serde_json::to_string_pretty(&report) {
                    Ok(text) => println!("{text}"),
                    Err(e) => return fail(&e.to_string(), 1),
                }
            } else {
                eprint!("{}", report.to_text());
            }
            ExitCode::SUCCESS
        }
        Err(e) => fail(&e.to_string(), 2),
    }
}

fn fail(message: &str, code: u8) -> ExitCode {
    eprintln!("flowsim: {message}");
    ExitCode::from(code)
}

/// `success 12, timeout 1`: attempts by outcome, in the map's order.
fn outcome_counts(counts: &std::collections::BTreeMap<crate::sim::OutcomeKind, u64>) -> String {
    counts
        .iter()
        .map(|(k, n)| format!("{k} {n}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A path the user gave (relative to the working directory, as everywhere on the command line),
/// or else `default` in the project root.
fn in_project(given: Option<&Path>, default: &str) -> PathBuf {
    match given {
        Some(p) => std::path::absolute(p).unwrap_or_else(|_| p.to_owned()),
        None => scenario::project_root().join(default),
    }
}

fn osm(cmd: OsmCommand) -> Result<()> {
    match cmd {
        OsmCommand::Synth { out } => {
            let out = in_project(out.as_deref(), "osm/parma.osm");
            let (data, catalog) = crate::scenario::synth::generate();
            let xml = data.to_xml();
            crate::fsutil::write_atomic(&out, xml.as_bytes())
                .with_context(|| format!("writing {}", out.display()))?;
            eprintln!(
                "wrote {} ({} nodes, {} ways, {} bytes) for {} scenario layouts",
                out.display(),
                data.nodes.len(),
                data.ways.len(),
                xml.len(),
                catalog.len()
            );
        }
        OsmCommand::Import { pbf, bbox, out } => {
            let data = crate::osm::pbf::read(&pbf, Some(&bbox))?;
            if data.road_count() == 0 {
                bail!(
                    "{}: no road (way tagged highway=*) in bbox {bbox}",
                    pbf.display()
                );
            }
            crate::fsutil::write_atomic(&out, data.to_xml().as_bytes())
                .with_context(|| format!("writing {}", out.display()))?;
            eprintln!(
                "wrote {} ({} nodes, {} ways, {} roads)",
                out.display(),
                data.nodes.len(),
                data.ways.len(),
                data.road_count()
            );
        }
    }
    Ok(())
}

fn selected(which: &Which) -> Result<Vec<Scenario>> {
    Ok(match (&which.scenario, which.all) {
        (Some(name), _) => vec![Scenario::resolve(name)?.0],
        (None, _) => scenario::list(&scenario::project_root())?,
    })
}

fn progress(len: usize, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{prefix:>12} [{bar:30}] {pos}/{len} {elapsed} {wide_msg}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar.set_prefix(what.to_owned());
    bar
}

fn map(cmd: MapCommand) -> Result<()> {
    match cmd {
        MapCommand::Build { which, osm } => {
            let rt = Runtime::discover()?;
            let root = scenario::project_root();
            let default_osm = in_project(osm.as_deref(), "osm/parma.osm");
            let mut extracts: std::collections::BTreeMap<PathBuf, OsmData> = Default::default();
            let list = selected(&which)?;
            let started = std::time::Instant::now();
            let bar = progress(list.len(), "netconvert");
            let mut bytes = 0;
            for s in &list {
                bar.set_message(s.name.clone());
                let bbox = s.bbox;
                // A scenario made by `scenarios new` keeps its own extract.
                let osm_path = s.osm_path(&root, &default_osm);
                if !extracts.contains_key(&osm_path) {
                    let data = OsmData::read_roads(&osm_path)?;
                    extracts.insert(osm_path.clone(), data);
                }
                let out = crate::map::build::build_net(
                    &rt,
                    &s.name,
                    &extracts[&osm_path],
                    &osm_path,
                    &bbox,
                    &s.netconvert,
                    &s.net_path(&root),
                )?;
                for w in &out.warnings {
                    bar.suspend(|| eprintln!("{}: warning: {w}", s.name));
                }
                let map = Map::load(&out.net_path)?;
                let warnings = map.warnings();
                if let Some(first) = warnings.first() {
                    bar.suspend(|| {
                        eprintln!("{}: {} warning(s), first: {first}", s.name, warnings.len())
                    });
                }
                bytes += out.bytes;
                bar.inc(1);
            }
            bar.finish_and_clear();
            eprintln!(
                "built {} net(s), {bytes} bytes, in {:.1} s",
                list.len(),
                started.elapsed().as_secs_f64()
            );
        }
        MapCommand::Routes { scenario, json } => {
            let (s, _) = Scenario::resolve(&scenario)?;
            let map = Map::load(&s.net_path(&scenario::project_root()))?;
            let l = crate::sim::route::RoutesListing::of(&s, &map);
            if json {
                println!("{}", serde_json::to_string_pretty(&l)?);
            } else {
                let ends = |title: &str, list: &[crate::sim::route::EndpointListing]| {
                    println!("{title}:");
                    for p in list {
                        match &p.error {
                            None => {
                                println!("  {:<4} {}  lanes {}", p.id, p.edge, p.lanes.join(" "))
                            }
                            Some(e) => println!("  {:<4} {}  ERROR {e}", p.id, p.edge),
                        }
                    }
                };
                let routes = |title: &str, list: &[crate::sim::route::RouteListing]| {
                    println!("{title}:");
                    for r in list {
                        let name = if r.id.is_empty() { "-" } else { r.id.as_str() };
                        match &r.error {
                            None => println!(
                                "  {name:<4} {} -> {}  {:.1} m, tightest {:.3} 1/m at {:.0} m{}\n       edges {}\n       lanes {}",
                                r.entry,
                                r.exit,
                                r.length_m,
                                r.tightest_kappa_per_m,
                                r.tightest_at_m,
                                if r.tightest_kappa_per_m > l.kappa_max_per_m {
                                    format!("  (beyond the car's {} 1/m)", l.kappa_max_per_m)
                                } else {
                                    String::new()
                                },
                                r.edges.join(" "),
                                r.lanes.join(" ")
                            ),
                            Some(e) => println!("  {name:<4} {} -> {}  ERROR {e}", r.entry, r.exit),
                        }
                    }
                };
                println!("{} ({})", l.scenario, map.path.display());
                ends("entries", &l.entries);
                ends("exits", &l.exits);
                routes("routes", &l.routes);
                routes("the net's other entry-to-exit routes", &l.unlisted);
            }
        }
        MapCommand::Info { scenario, json } => {
            let (s, _) = Scenario::resolve(&scenario)?;
            let root = scenario::project_root();
            let map = Map::load(&s.net_path(&root))?;
            let info = MapInfo::of(&s, &map);
            if json {
                println!("{}", serde_json::to_string_pretty(&info)?);
            } else {
                eprintln!(
                    "{}: {} vehicle lanes ({} internal), {} junctions, {} traffic lights, {} roundabouts, {} routes\narea: {:.0} m x {:.0} m net bounds, {:.0} m2 drivable; lane length {:.0} m",
                    info.scenario,
                    info.vehicle_lanes,
                    info.internal_lanes,
                    info.junctions,
                    info.traffic_lights,
                    info.roundabouts,
                    info.routes,
                    info.width_m,
                    info.height_m,
                    info.drivable_area_m2,
                    info.total_lane_length_m
                );
            }
        }
    }
    Ok(())
}

#[derive(Debug, serde::Serialize)]
struct MapInfo {
    scenario: String,
    net: PathBuf,
    vehicle_lanes: usize,
    internal_lanes: usize,
    junctions: usize,
    traffic_lights: usize,
    roundabouts: usize,
    routes: usize,
    width_m: f64,
    height_m: f64,
    drivable_area_m2: f64,
    total_lane_length_m: f64,
}

impl MapInfo {
    fn of(s: &Scenario, map: &Map) -> MapInfo {
        use crate::map::EdgeFunction;
        let normal = |l: &&crate::map::Lane| {
            l.for_vehicles && map.edge(l.edge).function == EdgeFunction::Normal
        };
        let b = map.location.conv_boundary;
        MapInfo {
            scenario: s.name.clone(),
            net: map.path.clone(),
            vehicle_lanes: map.lanes.iter().filter(normal).count(),
            internal_lanes: map
                .lanes
                .iter()
                .filter(|l| l.for_vehicles && map.edge(l.edge).function == EdgeFunction::Internal)
                .count(),
            junctions: map
                .junctions
                .iter()
                .filter(|j| j.kind != crate::map::JunctionKind::Internal)
                .count(),
            traffic_lights: map.tl_logics.len(),
            roundabouts: map.roundabouts.len(),
            routes: s.routes.len(),
            width_m: b[2] - b[0],
            height_m: b[3] - b[1],
            drivable_area_m2: (map.drivable_area_m2() * 10.0).round() / 10.0,
            total_lane_length_m: (map
                .lanes
                .iter()
                .filter(normal)
                .map(|l| l.length_m)
                .sum::<f64>()
                * 10.0)
                .round()
                / 10.0,
        }
    }
}

#[derive(Debug, serde::Serialize)]
struct ListedScenario<'a> {
    name: &'a str,
    split: Split,
    category: crate::scenario::Category,
    description: &'a str,
    routes: usize,
    initial_conditions: usize,
}

fn scenarios(cmd: ScenariosCommand) -> Result<()> {
    match cmd {
        ScenariosCommand::List { split, json } => {
            let (all, broken) = scenario::catalog(&scenario::project_root())?;
            let rows: Vec<ListedScenario<'_>> = all
                .iter()
                .filter(|s| split.is_none_or(|sp| s.split == sp))
                .map(|s| ListedScenario {
                    name: &s.name,
                    split: s.split,
                    category: s.category,
                    description: &s.description,
                    routes: s.routes.len(),
                    initial_conditions: s.initial_conditions.len(),
                })
                .collect();
            if json {
                println!("{}", serde_json::to_string_pretty(&rows)?);
            } else {
                for r in &rows {
                    eprintln!(
                        "{:<22} {:<4} {:<11} {:>3} routes  {}",
                        r.name,
                        r.split.as_str(),
                        r.category.as_str(),
                        r.routes,
                        r.description
                    );
                }
                eprintln!("{} scenario(s)", rows.len());
            }
            // The others are listed; a broken file is named, and the exit says something is wrong.
            for e in &broken {
                eprintln!("flowsim: {e}");
            }
            if !broken.is_empty() {
                bail!("{} scenario file(s) could not be read", broken.len());
            }
        }
        ScenariosCommand::New {
            source,
            bbox,
            name,
            category,
            split,
            replace,
            lefthand,
        } => {
            let rt = Runtime::discover()?;
            let root = scenario::project_root();
            let file = source.osm.or(source.pbf).context("give --osm or --pbf")?;
            let out = scenario::generate::new_scenario(
                &rt,
                &root,
                &scenario::generate::NewScenario {
                    name,
                    source: file,
                    bbox,
                    category,
                    split,
                    replace,
                    lefthand: match lefthand {
                        LeftHand::Auto => None,
                        LeftHand::Yes => Some(true),
                        LeftHand::No => Some(false),
                    },
                },
            )?;
            let s = &out.scenario;
            let map = Map::load(&out.net_path)?;
            let info = MapInfo::of(s, &map);
            println!(
                "{}: {} ({}{}), {} vehicle lanes, {} junctions, {} traffic lights, {} roundabouts, net {:.0} m x {:.0} m",
                s.name,
                s.category.as_str(),
                s.split.as_str(),
                if out.category_guessed {
                    ", category guessed"
                } else {
                    ""
                },
                info.vehicle_lanes,
                info.junctions,
                info.traffic_lights,
                info.roundabouts,
                info.width_m,
                info.height_m
            );
            println!("  {}", out.driving_side);
            let levels = map.levels();
            if levels.len() > 1 {
                let off_ground = map
                    .lanes
                    .iter()
                    .filter(|l| l.for_vehicles && !l.z.on_level(0))
                    .count();
                println!(
                    "  levels {:?} (bridges and tunnels): {off_ground} vehicle lanes off the ground; traffic on one level never meets the other",
                    levels
                );
            }
            let listing = crate::sim::route::RoutesListing::of(s, &map);
            let mut warnings = out.warnings.clone();
            for r in &listing.routes {
                match &r.error {
                    Some(e) => warnings.push(format!("route {}: {e}", r.id)),
                    None => {
                        println!(
                            "  route {} {} -> {}: {:.0} m, tightest curvature {:.3} 1/m at {:.0} m",
                            r.id,
                            r.entry,
                            r.exit,
                            r.length_m,
                            r.tightest_kappa_per_m,
                            r.tightest_at_m
                        );
                        if r.tightest_kappa_per_m > listing.kappa_max_per_m {
                            warnings.push(format!(
                                "route {} needs {:.3} 1/m at {:.0} m, more than the car's {} 1/m",
                                r.id,
                                r.tightest_kappa_per_m,
                                r.tightest_at_m,
                                listing.kappa_max_per_m
                            ));
                        }
                    }
                }
            }
            for w in &warnings {
                println!("  warning: {w}");
            }
            println!(
                "wrote {}, {} and {} ({} warning(s)); next: flowsim run --scenario {}",
                out.toml_path.display(),
                out.net_path.display(),
                out.osm_path.display(),
                warnings.len(),
                s.name
            );
        }
        ScenariosCommand::Generate { osm } => {
            let rt = Runtime::discover()?;
            let root = scenario::project_root();
            let osm_path = in_project(osm.as_deref(), "osm/parma.osm");
            let data = OsmData::read_roads(&osm_path)?;
            let (_, catalog) = crate::scenario::synth::generate();
            let bar = progress(catalog.len(), "generate");
            for entry in &catalog {
                bar.set_message(entry.name.clone());
                let s = scenario::generate::scenario_for(&rt, &root, &data, &osm_path, entry)?;
                let path = root.join("scenarios").join(format!("{}.toml", s.name));
                crate::fsutil::write_atomic(&path, s.to_toml().as_bytes())
                    .with_context(|| format!("writing {}", path.display()))?;
                bar.inc(1);
            }
            bar.finish_and_clear();
            eprintln!(
                "wrote {} scenarios under {}",
                catalog.len(),
                root.join("scenarios").display()
            );
        }
    }
    Ok(())
}

/// Set in the process that `run` starts for the episode: the folder where the episode keeps its
/// SUMO inputs and command log ([`crate::traffic::crash`]).
const RUN_EPISODE_ENV: &str = "FLOWSIM_RUN_EPISODE_DIR";

/// `run`: the episode runs in a child process, so that a crash inside SUMO (which takes its
/// process with it) is reported here: where it happened, and a bundle that replays it.
fn run(args: RunArgs) -> Result<()> {
    if let Some(dir) = std::env::var_os(RUN_EPISODE_ENV) {
        crate::traffic::crash::set_scratch_dir(Path::new(&dir));
        return run_episode(args);
    }
    use std::os::unix::process::ExitStatusExt;
    let root = scenario::project_root();
    let (s, _) = Scenario::resolve(&args.scenario)?;
    // A bad --init is the episode's process's to report.
    let seed = args
        .seed
        .or_else(|| s.initial_conditions.get(args.init).map(|ic| ic.seed))
        .map_or_else(|| "?".to_owned(), |v| v.to_string());
    let scratch = std::env::temp_dir().join(format!("flowsim-run-{}", std::process::id()));
    let exe = std::env::current_exe().context("locating this binary")?;
    let mut child = std::process::Command::new(exe);
    crate::pool::die_with_parent(&mut child);
    let status = child
        .args(std::env::args_os().skip(1))
        .env(RUN_EPISODE_ENV, &scratch)
        .status()
        .context("starting the episode's process")?;
    let crashed = status.signal().map(|sig| {
        let dest = root
            .join("runs")
            .join("crashes")
            .join(format!("{}-init{}-seed{seed}", s.name, args.init));
        crate::traffic::crash::bundle(&scratch, &dest, sig)
            .map(|c| c.describe())
            .unwrap_or_else(|e| {
                format!(
                    "the episode's process died ({}) and left no crash bundle: {e}",
                    crate::traffic::crash::signal_name(sig)
                )
            })
    });
    let _ = std::fs::remove_dir_all(&scratch);
    if let Some(what) = crashed {
        bail!("{} init {} seed {seed}: {what}", s.name, args.init);
    }
    if !status.success() {
        // The episode's process printed its own error.
        std::process::exit(status.code().unwrap_or(1));
    }
    Ok(())
}

fn run_episode(args: RunArgs) -> Result<()> {
    let rt = Runtime::discover()?;
    let root = scenario::project_root();
    let (s, _) = Scenario::resolve(&args.scenario)?;
    let loaded = crate::sim::runner::LoadedScenario::load(&root, s)?;
    let mut driver = args.driver.build()?;
    let mut vehicle = vehicle_model(&args.vehicle)?;
    let sink = if args.no_rerun {
        None
    } else if args.rerun_spawn {
        Some(crate::viz::Sink::Spawn)
    } else if let Some(addr) = &args.rerun_connect {
        Some(crate::viz::Sink::Connect(addr.clone()))
    } else {
        Some(crate::viz::Sink::Save(
            args.rerun_save.clone().unwrap_or_else(|| {
                root.join("runs")
                    .join(format!("{}-init{}.rrd", loaded.scenario.name, args.init))
            }),
        ))
    };
    // A recording that cannot be written (a full disk) costs the recording, not the episode: its
    // result is printed first, then what could not be saved.
    let mut save_error: Option<String> = None;
    let mut logger = match &sink {
        Some(sink) => {
            let (_, route) = loaded.initial(args.init)?;
            let layers = crate::bev::StaticLayers::build(
                &loaded.map,
                &route.lanes.lanes,
                crate::bev::RasterSpec::of(args.rerun_bev_preset),
                route.level_at(&loaded.map, 0.0),
            );
            crate::viz::RerunLogger::new(
                &rt,
                sink,
                &loaded.map,
                &route,
                layers,
                args.rerun_bev_every,
                crate::vehicle::VehicleParams::mid_size_suv(),
            )
            .map_err(|e| save_error = Some(crate::fsutil::one_line(&e.to_string())))
            .ok()
        }
        None => None,
    };
    let started = std::time::Instant::now();
    let mut metrics =
        crate::metrics::MetricsObserver::new(crate::vehicle::VehicleParams::mid_size_suv());
    let mut observers: Vec<&mut dyn crate::sim::Observer> = vec![&mut metrics];
    if let Some(l) = logger.as_mut() {
        observers.push(l);
    }
    let summary = loaded.run(
        &rt,
        args.init,
        args.seed,
        driver.as_mut(),
        vehicle.as_mut(),
        &mut observers,
    )?;
    drop(observers);
    let wall = started.elapsed().as_secs_f64();
    if let Some(l) = &logger {
        if let Err(e) = l.flush() {
            save_error.get_or_insert(crate::fsutil::one_line(&e.to_string()));
        }
        if let Some(e) = l.error() {
            save_error.get_or_insert(format!(
                "logging failed part-way: {}",
                crate::fsutil::one_line(e)
            ));
        }
    }
    let m = metrics
        .result
        .as_ref()
        .context("the metrics observer saw no end of the episode")?;
    if args.json {
        let (ic, route) = loaded.initial(args.init)?;
        let spec = loaded.scenario.route(&ic.route);
        let v = serde_json::json!({
            "summary": &summary,
            "metrics": m,
            "torch_threads": tch::get_num_threads(),
            "route": {
                "id": &ic.route,
                "entry": spec.map(|r| r.entry.as_str()),
                "exit": spec.map(|r| r.exit.as_str()),
                "edges": &route.edges,
                "length_m": route.length_m(),
            },
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        let with = match &summary.outcome {
            crate::sim::Outcome::Collision { with } => format!(" with {with}"),
            crate::sim::Outcome::Error { cause } => format!(": {cause}"),
            o => o
                .left_route_at()
                .map_or_else(String::new, |w| format!(": {w}")),
        };
        let dac = match metrics.first_off_drivable() {
            None => "ok".to_owned(),
            Some(o) => format!(
                "violated from step {} ({} corner {:.2} m beyond the lane)",
                o.step, o.corner, o.beyond_lane_m
            ),
        };
        eprintln!(
            "{} init {} seed {} driver {} vehicle {}: {}{with}\n  {:.1} s simulated in {:.1} s wall ({} steps), route progress {:.1}% of {:.0} m, DAC {dac}, J_exec {:.2} m/s3, up to {} agents, SUMO ego collisions {}",
            summary.scenario,
            summary.init,
            summary.seed,
            summary.driver,
            summary.vehicle,
            summary.outcome.label(),
            summary.duration_secs,
            wall,
            summary.steps,
            100.0 * m.route_progress,
            summary.route_length_m,
            m.j_exec.mean().unwrap_or(0.0),
            summary.max_agents,
            summary.sumo_ego_collisions
        );
    }
    if let Some(first) = summary.sumo_messages.first() {
        eprintln!(
            "  SUMO reported {} message(s) (all in --json's summary.sumo_messages), first: {first}",
            summary.sumo_messages.len()
        );
    }
    if let (Some(crate::viz::Sink::Save(path)), None) = (&sink, &save_error) {
        let size = std::fs::metadata(path).map_or(0, |m| m.len());
        eprintln!(
            "  rerun recording {} ({:.1} MB); open it with: {} {}",
            path.display(),
            size as f64 / 1e6,
            rt.venv_bin("rerun").display(),
            path.display()
        );
    }
    if let crate::sim::Outcome::Error { cause } = &summary.outcome {
        bail!(
            "{} init {}: episode error: {cause}",
            summary.scenario,
            summary.init
        );
    }
    if let Some(e) = save_error {
        let what = match &sink {
            Some(crate::viz::Sink::Save(path)) => format!("the rerun recording {}", path.display()),
            _ => "the rerun stream".to_owned(),
        };
        bail!("{what} could not be saved (the episode's result is above): {e}");
    }
    Ok(())
}

fn roof_text(r: &crate::bench::Roof) -> String {
    let mut out = format!(
        "  CPU {:?}: AMX bf16 {}, AVX-512 BF16 {}\n  {:<24} {:>16} {:>7} {:>6} {:>9}\n",
        r.cpu,
        if r.amx_bf16 { "yes" } else { "no" },
        if r.avx512_bf16 { "yes" } else { "no" },
        "shape",
        "M x K x N",
        "threads",
        "kind",
        "GFLOP/s"
    );
    for g in &r.rows {
        out.push_str(&format!(
            "  {:<24} {:>16} {:>7} {:>6} {:>9.1}\n",
            g.shape,
            format!("{}x{}x{}", g.m, g.k, g.n),
            g.threads,
            g.kind,
            g.gflops
        ));
    }
    out
}

fn bench(cmd: BenchCommand) -> Result<()> {
    match cmd {
        BenchCommand::Roof {
            threads,
            secs,
            json,
        } => {
            if !(secs.is_finite() && secs > 0.0) {
                bail!("--secs {secs}: give a positive number of seconds");
            }
            if let Some(t) = threads.iter().find(|t| **t < 1) {
                bail!("--threads {t}: give 1 or more");
            }
            let r = crate::bench::roof(&threads, secs);
            if json {
                println!("{}", serde_json::to_string_pretty(&r)?);
            } else {
                eprint!("bench roof:\n{}", roof_text(&r));
            }
        }
        BenchCommand::TrainStep {
            preset,
            batch,
            steps,
            threads: _,
            json,
        } => {
            crate::training::check_batch_fits(preset, batch).map_err(anyhow::Error::msg)?;
            let b = crate::bench::train_step(preset, batch.max(1), steps.max(1))?;
            if json {
                println!("{}", serde_json::to_string_pretty(&b)?);
            } else {
                eprintln!(
                    "bench train-step: {} preset, batch {}, {} libtorch thread(s): {:.1} ms per step (p95 {:.1}), {:.1} samples/s",
                    b.preset.as_str(),
                    b.batch,
                    b.threads,
                    b.step_ms.median,
                    b.step_ms.p95,
                    b.samples_per_sec
                );
                let a = &b.against_roof;
                eprintln!(
                    "  {:.3} GFLOP per sample, {:.1} GFLOP/s: {:.3} of this run's {}-thread fp32 roof ({:.1} GFLOP/s)",
                    a.flops / b.batch as f64 / 1e9,
                    a.gflops,
                    a.roof_ratio,
                    b.threads,
                    a.roof_gflops
                );
                let ph = &b.phase_ms;
                let share = |x: f64| 100.0 * x / b.step_ms.median;
                eprintln!(
                    "  phases (median ms, share of the step): data {:.1} ({:.0}%), forward {:.1} ({:.0}%; encoder and keys {:.1}, U-Net and loss {:.1}), backward {:.1} ({:.0}%), optimizer {:.1} ({:.0}%)",
                    ph.data,
                    share(ph.data),
                    ph.forward,
                    share(ph.forward),
                    b.encoder_forward_ms,
                    ph.forward - b.encoder_forward_ms,
                    ph.backward,
                    share(ph.backward),
                    ph.optimizer,
                    share(ph.optimizer)
                );
            }
        }
        BenchCommand::Planner {
            preset,
            model,
            nfe,
            solver,
            device,
            batch,
            plans,
            threads: _,
            bf16,
            json,
            png,
        } => {
            let device = device.device()?;
            crate::model::prepare_inference(device);
            let (mut vs, m) = match &model {
                Some(dir) => {
                    let l = crate::model::LoadedModel::load(dir, device)?;
                    (l.vs, l.model)
                }
                None => {
                    let vs = tch::nn::VarStore::new(device);
                    let m = crate::model::FlowModel::new(
                        &vs.root(),
                        crate::model::ModelConfig::preset(preset),
                    );
                    (vs, m)
                }
            };
            let params = crate::model::param_count(&vs);
            if bf16 {
                vs.bfloat16();
            }
            let b = crate::bench::planner(&m, params, device, &solver, &nfe, plans.max(1), batch)?;
            if let Some(path) = &png {
                for p in crate::bench::planner_pngs(&b, path)? {
                    eprintln!("wrote {}", p.display());
                }
            }
            if json {
                println!("{}", serde_json::to_string_pretty(&b)?);
            } else {
                eprintln!(
                    "bench planner: {} preset ({} parameters, {}), {}, {} libtorch thread(s), {} plans per row",
                    b.preset.as_str(),
                    b.params.total,
                    b.kind,
                    b.device,
                    b.threads,
                    b.plans
                );
                eprintln!(
                    "  solver  NFE   encoder med/p95 ms     ODE med/p95 ms   total med/p95 ms  ODE share  plans/s at batch {}  ODE uncached med ms (ratio)",
                    b.batch
                );
                for r in &b.rows {
                    eprintln!(
                        "  {:<6} {:>4}   {:>7.2} / {:>6.2}   {:>7.2} / {:>6.2}   {:>7.2} / {:>6.2}   {:>7.1}%  {:>10.1}          {:>7.2} ({:.3})",
                        r.solver.as_str(),
                        r.nfe,
                        r.encoder_ms.median,
                        r.encoder_ms.p95,
                        r.ode_ms.median,
                        r.ode_ms.p95,
                        r.total_ms.median,
                        r.total_ms.p95,
                        100.0 * r.ode_share,
                        r.batched_plans_per_sec,
                        r.ode_uncached_ms.median,
                        r.ode_ms.median / r.ode_uncached_ms.median
                    );
                }
                if b.roof.is_some() {
                    eprintln!(
                        "  solver  NFE   GFLOP per plan   GFLOP/s   ratio to this run's roof"
                    );
                    for r in &b.rows {
                        if let Some(a) = &r.against_roof {
                            eprintln!(
                                "  {:<6} {:>4}   {:>14.4}   {:>7.1}   {:>6.3} (of {:.1})",
                                r.solver.as_str(),
                                r.nfe,
                                a.flops / 1e9,
                                a.gflops,
                                a.roof_ratio,
                                a.roof_gflops
                            );
                        }
                    }
                }
            }
        }
        BenchCommand::Sweep {
            sel,
            jobs,
            server,
            out,
            json,
        } => {
            if sel.driver != crate::eval::EvalDriver::Model {
                bail!("bench sweep: --driver model (the planner server serves the model)");
            }
            crate::runtime::check_jobs(jobs).map_err(anyhow::Error::msg)?;
            let root = scenario::project_root();
            let wait = server.wait()?;
            let settings = eval_settings(&root, &sel)?;
            let exe = std::env::current_exe().context("locating this binary")?;
            let bar = progress(0, "without");
            let b =
                crate::bench::sweep(&root, &out, &settings, jobs, &exe, wait, &mut |with, p| {
                    bar.set_prefix(if with { "with server" } else { "without" });
                    bar.set_length(p.total as u64);
                    bar.set_position(p.done as u64);
                })?;
            bar.finish_and_clear();
            eprintln!(
                "bench sweep: {} episodes per arm, {} worker(s), the model on {:?}, batches wait {} ms",
                b.without.episodes, b.jobs, b.settings.device, b.server_wait_ms
            );
            eprintln!("  planner server   seconds   episodes/min   per worker   mean batch");
            for arm in [&b.without, &b.with] {
                eprintln!(
                    "  {:<14} {:>9.1}   {:>12.2}   {:>10.2}   {:>10}",
                    if arm.planner_server {
                        "with"
                    } else {
                        "without"
                    },
                    arm.secs,
                    arm.episodes_per_min,
                    arm.episodes_per_min_per_worker,
                    arm.server
                        .map_or("-".to_owned(), |s| format!("{:.2}", s.mean_batch()))
                );
            }
            eprintln!(
                "  with / without: {:.3} (the same episodes, byte for byte)",
                b.speedup
            );
            if let Some(path) = json {
                let text = serde_json::to_string_pretty(&b)?;
                crate::fsutil::write_atomic(&path, text.as_bytes())
                    .with_context(|| format!("writing {}", path.display()))?;
                eprintln!("wrote {}", path.display());
            }
        }
        BenchCommand::Raster {
            scenario,
            agents,
            frames,
            json,
        } => {
            let root = scenario::project_root();
            let (s, _) = Scenario::resolve(&scenario)?;
            let loaded = crate::sim::runner::LoadedScenario::load(&root, s)?;
            let rows = crate::bench::raster(
                &loaded,
                0,
                &[
                    crate::bev::RasterSpec::PAPER,
                    crate::bev::RasterSpec {
                        edges: crate::bev::RasterEdges::Snapped,
                        ..crate::bev::RasterSpec::PAPER
                    },
                    crate::bev::RasterSpec::SMALL,
                    crate::bev::RasterSpec {
                        edges: crate::bev::RasterEdges::Snapped,
                        ..crate::bev::RasterSpec::SMALL
                    },
                ],
                agents,
                frames.max(1),
            )?;
            if json {
                println!("{}", serde_json::to_string_pretty(&rows)?);
            } else {
                eprintln!(
                    "bench raster {scenario}: {agents} agents, {frames} frames x 5 rounds, one core"
                );
                for r in &rows {
                    eprintln!(
                        "  {:>4} px at {:.2} m/px, edges {:<8}: render {:7.3} ms/frame, memset {:6.3} ms, ratio {:5.1}x; static layers {:7.1} ms",
                        r.size_px,
                        r.m_per_px,
                        format!("{:?}", r.edges).to_lowercase(),
                        r.render_ms,
                        r.memset_ms,
                        r.ratio_to_memset,
                        r.build_ms
                    );
                }
            }
        }
        BenchCommand::Sim {
            scenario,
            init,
            steps,
            rounds,
            json,
        } => {
            let rt = Runtime::discover()?;
            let root = scenario::project_root();
            let (s, _) = Scenario::resolve(&scenario)?;
            let loaded = crate::sim::runner::LoadedScenario::load(&root, s)?;
            let b = crate::bench::sim(&rt, &root, &loaded, init, steps, rounds.max(1))?;
            if json {
                println!("{}", serde_json::to_string_pretty(&b)?);
            } else {
                eprintln!(
                    "bench sim {} init {}: {} steps x {} rounds, {:.1} agents on average\n  bare SUMO  {:8.1} us/step  {:7.0} steps/s\n  flowsim    {:8.1} us/step  {:7.0} steps/s\n  (SUMO + observation alone {:.1} us/step)\n  ratio      {:.2}x (goal <= 1.5x), peak RSS {:.0} MiB",
                    b.scenario,
                    b.init,
                    b.steps,
                    b.rounds,
                    b.mean_agents,
                    b.bare_sumo_step_us,
                    b.bare_sumo_steps_per_sec,
                    b.flowsim_step_us,
                    b.flowsim_steps_per_sec,
                    b.observe_step_us,
                    b.ratio,
                    b.peak_rss_mib
                );
            }
        }
    }
    Ok(())
}

fn bev(cmd: BevCommand) -> Result<()> {
    match cmd {
        BevCommand::Render {
            scenario,
            init,
            time_secs,
            preset,
            png,
            driver: driver_args,
            vehicle,
        } => {
            let rt = Runtime::discover()?;
            let root = scenario::project_root();
            let (s, _) = Scenario::resolve(&scenario)?;
            let loaded = crate::sim::runner::LoadedScenario::load(&root, s)?;
            let (_, route) = loaded.initial(init)?;
            let spec = crate::bev::RasterSpec::of(preset);
            // The level of the route's start: the step's progress is known only once it runs.
            let level = route.level_at(&loaded.map, 0.0);
            let layers =
                crate::bev::StaticLayers::build(&loaded.map, &route.lanes.lanes, spec, level);
            let at_step = (time_secs / crate::protocol::DT_SECS).round().max(1.0) as u64;
            let mut capture = crate::viz::capture::BevCapture::new(
                layers,
                crate::vehicle::VehicleParams::mid_size_suv(),
                at_step,
            );
            let mut driver = driver_args.build()?;
            let mut vehicle = vehicle_model(&vehicle)?;
            let summary = loaded.run(
                &rt,
                init,
                None,
                driver.as_mut(),
                vehicle.as_mut(),
                &mut [&mut capture],
            )?;
            let Some(step) = capture.captured_step else {
                bail!(
                    "{} init {init}: the episode ended before the ego drove ({})",
                    loaded.scenario.name,
                    summary.outcome.label()
                );
            };
            let written = crate::bev::png::write_all(&capture.bev, &png)
                .with_context(|| format!("writing {}", png.display()))?;
            eprintln!(
                "{} init {init}: raster at step {step} (t = {:.2} s), {} px at {} m/px",
                loaded.scenario.name, capture.captured_time_secs, spec.size_px, spec.m_per_px
            );
            for p in written {
                eprintln!("  wrote {}", p.display());
            }
        }
    }
    Ok(())
}

fn dynamics(cmd: DynamicsCommand) -> Result<()> {
    use crate::vehicle::learned;
    match cmd {
        DynamicsCommand::Train {
            out,
            replace,
            steps,
            sequences,
            seed,
        } => {
            let opts = learned::TrainOptions {
                seed,
                sequences,
                optimizer_steps: steps,
                ..Default::default()
            };
            // The rollouts are held whole, and their training windows beside them (about 4
            // copies), before the first step.
            let bytes = (sequences as u64)
                .saturating_mul(opts.steps_per_sequence as u64 + 1)
                .saturating_mul(4 * std::mem::size_of::<learned::Sample>() as u64);
            crate::runtime::check_fits("--sequences", sequences as u64, bytes, "its rollouts")
                .map_err(anyhow::Error::msg)?;
            let out = in_project(out.as_deref(), "models/dynamics");
            let _lock = crate::fsutil::FolderLock::acquire(&out)?;
            if out.join("model.safetensors").is_file() && !replace {
                bail!(
                    "{} holds a trained dynamics model: choose another --out, or pass --replace to overwrite it",
                    out.display()
                );
            }
            let bar = progress(steps, "train");
            let started = std::time::Instant::now();
            let cfg = learned::train(&opts, &out, |step, loss| {
                if step % 100 == 0 {
                    bar.set_position(step as u64);
                    bar.set_message(format!("loss {loss:.5}"));
                }
            })?;
            bar.finish_and_clear();
            eprintln!(
                "trained {} steps on {} rollouts in {:.0} s, final loss {:.5} (normalized MSE); wrote {}",
                steps,
                sequences,
                started.elapsed().as_secs_f64(),
                cfg.train.final_loss,
                out.display()
            );
        }
        DynamicsCommand::Eval {
            model,
            windows,
            seed,
            json,
        } => {
            let mut m =
                learned::LearnedDynamics::load(&in_project(model.as_deref(), "models/dynamics"))?;
            let e = learned::evaluate(&mut m, seed, windows)?;
            if json {
                println!("{}", serde_json::to_string_pretty(&e)?);
            } else {
                eprintln!(
                    "dynamics eval: {} held-out windows against the plant (median / p90)",
                    e.windows
                );
                for (name, m) in [("learned", &e.learned), ("kinematic", &e.kinematic)] {
                    eprintln!(
                        "  {name:<9} 1-step pos {:.4}/{:.4} m  head {:.5}/{:.5} rad  speed {:.4}/{:.4} m/s | 64-step pos {:.3}/{:.3} m  head {:.4}/{:.4} rad  speed {:.3}/{:.3} m/s",
                        m.one_step_position_m.median,
                        m.one_step_position_m.p90,
                        m.one_step_heading_rad.median,
                        m.one_step_heading_rad.p90,
                        m.one_step_speed_mps.median,
                        m.one_step_speed_mps.p90,
                        m.rollout64_position_m.median,
                        m.rollout64_position_m.p90,
                        m.rollout64_heading_rad.median,
                        m.rollout64_heading_rad.p90,
                        m.rollout64_speed_mps.median,
                        m.rollout64_speed_mps.p90
                    );
                }
                eprintln!("  by start speed, 64-step position (median / p90):");
                for b in &e.bands {
                    eprintln!(
                        "  {:>4.0}-{:<3.0} m/s {:>4} windows: learned {:.3}/{:.3} m, kinematic {:.3}/{:.3} m",
                        b.from_mps,
                        b.to_mps,
                        b.windows,
                        b.learned.rollout64_position_m.median,
                        b.learned.rollout64_position_m.p90,
                        b.kinematic.rollout64_position_m.median,
                        b.kinematic.rollout64_position_m.p90
                    );
                }
            }
        }
    }
    Ok(())
}

fn collect(args: CollectArgs) -> Result<()> {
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
    let settings = c::Settings {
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
                Some(c::Supervision {
                    model,
                    model_sha256: loaded.weights_sha256,
                    nfe: args.supervise_nfe,
                    takeover: crate::planner::supervise::Takeover::default(),
                })
            }
            None => None,
        },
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
        outcome_counts(&m.outcomes)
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

fn dataset(cmd: DatasetCommand) -> Result<()> {
    match cmd {
        DatasetCommand::Stats { dir, plots, json } => {
            let (s, written) = crate::dataset::stats::stats(&dir, plots.as_deref())?;
            if json {
                println!("{}", serde_json::to_string_pretty(&s)?);
            } else {
                eprint!("{}", stats_text(&s));
            }
            for p in written {
                eprintln!("wrote {}", p.display());
            }
        }
    }
    Ok(())
}

fn stats_text(s: &crate::dataset::stats::Stats) -> String {
    use crate::dataset::curate::{ACCEL_EDGES, Histogram, KAPPA_EDGES};
    use std::fmt::Write as _;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "dataset {} (schema {}): {} attempts, outcomes {}",
        s.dir.display(),
        s.schema_version,
        s.attempts,
        outcome_counts(&s.outcomes)
    );
    let _ = writeln!(
        o,
        "{:<26} {:>22} {:>22} {:>22}",
        "", "curated (training set)", "collected", "paper Table 2"
    );
    let row =
        |name: &str, a: String, b: String, p: &str| format!("{name:<26} {a:>22} {b:>22} {p:>22}\n");
    let (c, a) = (&s.curated, &s.collected);
    o += &row(
        "episodes",
        c.episodes.to_string(),
        a.episodes.to_string(),
        "~19k",
    );
    o += &row(
        "total frames",
        c.frames.to_string(),
        a.frames.to_string(),
        "2,524,298",
    );
    o += &row(
        "urban frames",
        format!("{} ({:.1}%)", c.urban_frames, c.urban_pct),
        format!("{} ({:.1}%)", a.urban_frames, a.urban_pct),
        "62.3%",
    );
    o += &row(
        "roundabout frames",
        format!("{} ({:.1}%)", c.roundabout_frames, c.roundabout_pct),
        format!("{} ({:.1}%)", a.roundabout_frames, a.roundabout_pct),
        "37.7%",
    );
    o += &row(
        "hours at 20 Hz",
        format!("{:.2}", c.hours),
        format!("{:.2}", a.hours),
        "~35",
    );
    let ms = |m: &crate::dataset::stats::MeanStd, d: usize| {
        format!("{:.*} +/- {:.*}", d, m.mean, d, m.std)
    };
    o += &row(
        "ego speed [m/s]",
        ms(&c.speed_mps, 2),
        ms(&a.speed_mps, 2),
        "6.36 +/- 3.71",
    );
    o += &row(
        "commanded accel [m/s^2]",
        ms(&c.accel_mps2, 3),
        ms(&a.accel_mps2, 3),
        "-0.177 +/- 1.012",
    );
    o += &row(
        "achieved accel [m/s^2]",
        ms(&c.achieved_accel_mps2, 3),
        ms(&a.achieved_accel_mps2, 3),
        "-0.177 +/- 1.012",
    );
    o += &row(
        "curvature [1/m]",
        ms(&c.kappa_per_m, 4),
        ms(&a.kappa_per_m, 4),
        "0.0026 +/- 0.0269",
    );
    o += &row(
        "|curvature| [1/m]",
        ms(&c.abs_kappa_per_m, 4),
        ms(&a.abs_kappa_per_m, 4),
        "",
    );
    o += &row(
        "frames stopped",
        format!("{:.1}%", c.stopped_pct),
        format!("{:.1}%", a.stopped_pct),
        "4.5%",
    );
    for (cat, pct) in &c.stopped_pct_by_category {
        let all = a.stopped_pct_by_category.get(cat).copied().unwrap_or(0.0);
        o += &row(
            &format!("  stopped, {cat}"),
            format!("{pct:.1}%"),
            format!("{all:.1}%"),
            "",
        );
    }
    let (before, after) = (
        Histogram {
            counts: s.bins_before.clone(),
        },
        Histogram {
            counts: s.bins_after.clone(),
        },
    );
    let _ = writeln!(o, "curation: {}", s.curation_rule);
    let _ = writeln!(o, "  acceleration bins [m/s^2]       before    after");
    for (i, (b, a)) in before
        .accel_marginal()
        .iter()
        .zip(after.accel_marginal())
        .enumerate()
    {
        let _ = writeln!(
            o,
            "  [{:>5.1}, {:>5.1})              {:>8} {:>8}",
            ACCEL_EDGES[i],
            ACCEL_EDGES[i + 1],
            b,
            a
        );
    }
    let _ = writeln!(o, "  curvature bins [1/m]            before    after");
    for (i, (b, a)) in before
        .kappa_marginal()
        .iter()
        .zip(after.kappa_marginal())
        .enumerate()
    {
        let _ = writeln!(
            o,
            "  [{:>6.3}, {:>6.3})            {:>8} {:>8}",
            KAPPA_EDGES[i],
            KAPPA_EDGES[i + 1],
            b,
            a
        );
    }
    o
}

fn train(a: TrainArgs) -> Result<()> {
    let workers = a.workers.max(1);
    let opts = crate::training::TrainOptions {
        data: a.data,
        out: a.out,
        preset: a.preset,
        steps: a.steps,
        batch: a.batch,
        device: a.device.device()?,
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

fn model(cmd: ModelCommand) -> Result<()> {
    match cmd {
        ModelCommand::Leaders {
            model,
            data,
            frames,
            nfe,
            json,
        } => {
            let dir = in_project(model.as_deref(), crate::planner::flow::DEFAULT_MODEL_DIR);
            let loaded = crate::model::LoadedModel::load(&dir, tch::Device::Cpu)
                .with_context(|| format!("loading the planner in {}", dir.display()))?;
            let mc = &loaded.model.config;
            let spec = crate::bev::RasterSpec {
                size_px: mc.raster_px as usize,
                m_per_px: mc.m_per_px,
                edges: mc.raster_edges,
            };
            let loader = crate::dataset::loader::Loader::open(
                std::slice::from_ref(&data),
                &[],
                Default::default(),
                &scenario::project_root(),
                spec,
                mc.norm,
                0,
                1,
                &mut |_, _| {},
            )
            .with_context(|| format!("reading {}", data.display()))?;
            let report = crate::dataset::loader::LeaderReport::measure(
                &loaded.model,
                &loader.leader_ablations(frames),
                nfe,
            )?;
            if json {
                let mut doc = serde_json::to_value(&report)?;
                doc["model"] = dir.display().to_string().into();
                doc["data"] = data.display().to_string().into();
                println!("{}", serde_json::to_string_pretty(&doc)?);
            } else {
                eprintln!(
                    "model leaders {}: {} frames of {} closing on a leader, mean acceleration over the first 0.5 s: demonstrator {:+.2} m/s^2, model {:+.2} with the leaders, {:+.2} without them",
                    dir.display(),
                    report.frames,
                    data.display(),
                    report.label_accel_mps2,
                    report.with_leader_accel_mps2,
                    report.without_leader_accel_mps2,
                );
            }
        }
        ModelCommand::Probe {
            model,
            scenario: name,
            route,
            at,
            speed,
            offset,
            leader_gap,
            leader_speed,
            nfe,
            json,
        } => {
            let dir = in_project(model.as_deref(), crate::planner::flow::DEFAULT_MODEL_DIR);
            let planner = crate::planner::flow::FlowPlanner::load(
                &dir,
                tch::Device::Cpu,
                crate::model::Solver::Euler,
                nfe,
            )
            .with_context(|| format!("loading the planner in {}", dir.display()))?;
            let (s, _) = Scenario::resolve(&name)?;
            let loaded = crate::sim::runner::LoadedScenario::load(&scenario::project_root(), s)?;
            let r = loaded.route(&route)?;
            let rows = crate::planner::flow::probe(
                &planner,
                &loaded.map,
                &r,
                &crate::planner::flow::ProbeGrid {
                    at_m: &at,
                    speeds_mps: &speed,
                    offsets_m: &offset,
                    leader_gaps_m: &leader_gap,
                    leader_speed_mps: leader_speed,
                },
            )?;
            let gains = crate::planner::flow::probe_gains(&rows);
            if json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&serde_json::json!({
                        "rows": rows,
                        "gains": gains,
                    }))?
                );
            } else {
                eprintln!(
                    "model probe {}: {name} {route}, mean of the first 10 controls",
                    dir.display()
                );
                for row in &rows {
                    let leader = row.leader_gap_m.map_or(String::new(), |g| {
                        format!("  leader {g:>5.1} m at {:>4.1} m/s", row.leader_speed_mps)
                    });
                    eprintln!(
                        "  s {:>6.1} m  v {:>4.1} m/s  offset {:>+6.2} m{leader}: kappa {:>+8.4} 1/m (route {:>+8.4}, correction {:>+8.4})  a {:>+6.2} m/s^2",
                        row.s_m,
                        row.speed_mps,
                        row.offset_m,
                        row.kappa_per_m,
                        row.route_kappa_per_m,
                        row.kappa_per_m - row.route_kappa_per_m,
                        row.accel_mps2
                    );
                }
                for g in &gains {
                    let leader = g
                        .leader_gap_m
                        .map_or(String::new(), |gap| format!("  leader {gap:>5.1} m"));
                    eprintln!(
                        "  gain at s {:>6.1} m  v {:>4.1} m/s{leader}: {:>+8.4} 1/m per m of offset (r^2 {:.2})",
                        g.s_m, g.speed_mps, g.gain_per_m2, g.r2
                    );
                }
            }
        }
        ModelCommand::Info { preset, json } => {
            let cfg = crate::model::ModelConfig::preset(preset);
            let vs = tch::nn::VarStore::new(tch::Device::Cpu);
            let _m = crate::model::FlowModel::new(&vs.root(), cfg.clone());
            let c = crate::model::param_count(&vs);
            if json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&serde_json::json!({
                        "preset": preset.as_str(),
                        "config": cfg,
                        "tokens": cfg.token_side() * cfg.token_side(),
                        "params": c,
                    }))?
                );
            } else {
                eprintln!(
                    "{} preset: raster {} px at {} m/px ({} m square), {} tokens of {}\n  encoder {:>10} parameters ({:.1}%): stem {}x{} stride {} -> {} channels, stages {:?}\n  U-Net   {:>10} parameters ({:.1}%): channels {:?}, time embedding {}, {} heads\n  total   {:>10} parameters",
                    preset.as_str(),
                    cfg.raster_px,
                    cfg.m_per_px,
                    cfg.raster_px as f64 * cfg.m_per_px,
                    cfg.token_side() * cfg.token_side(),
                    cfg.encoder.token_dim,
                    c.encoder,
                    100.0 * c.encoder as f64 / c.total as f64,
                    cfg.encoder.stem_stride.max(3),
                    cfg.encoder.stem_stride.max(3),
                    cfg.encoder.stem_stride,
                    cfg.encoder.stem_channels,
                    cfg.encoder.stages,
                    c.field,
                    100.0 * c.field as f64 / c.total as f64,
                    cfg.field.channels,
                    cfg.field.time_dim,
                    cfg.field.heads,
                    c.total
                );
            }
        }
    }
    Ok(())
}

/// Where `--latency-ms auto` reads the measured latency: `bench planner --json` output.
const PLANNER_BENCH: &str = "results/bench/planner.json";

/// A `--latency-ms` value in microseconds: a number of ms, or `auto` for the measured median
/// plan latency of the model's preset at this solver and NFE on CPU.
fn latency_us(
    root: &Path,
    text: &str,
    model: Option<&Path>,
    solvers: &[crate::model::Solver],
    nfes: &[usize],
) -> Result<u64> {
    if text.trim() != "auto" {
        let ms: f64 = text
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite() && *v >= 0.0)
            .with_context(|| {
                format!("--latency-ms {text:?}: give milliseconds (0 or more) or auto")
            })?;
        // A plan covers the horizon; a later one would leave the ego without controls (and
        // the delay line would grow without bound).
        let horizon_ms = 1000.0 * crate::protocol::HORIZON as f64 * crate::protocol::DT_SECS;
        if ms >= horizon_ms {
            bail!(
                "--latency-ms {text}: at least the plan's horizon ({horizon_ms:.0} ms), past its last control"
            );
        }
        return Ok((ms * 1000.0).round() as u64);
    }
    let model = model.context("--latency-ms auto needs --driver model")?;
    let ([solver], [nfe]) = (solvers, nfes) else {
        bail!("--latency-ms auto needs one --solver and one --nfe");
    };
    let config = crate::model::read_config(model)
        .with_context(|| format!("reading the planner in {}", model.display()))?;
    let path = root.join(PLANNER_BENCH);
    let text = std::fs::read_to_string(&path).with_context(|| {
        format!(
            "{}: --latency-ms auto reads it; make it with `flowsim bench planner --preset {} --json > {PLANNER_BENCH}`",
            path.display(),
            config.preset.as_str()
        )
    })?;
    let doc: serde_json::Value =
        serde_json::from_str(&text).with_context(|| format!("{}", path.display()))?;
    let docs: Vec<&serde_json::Value> = match doc.as_array() {
        Some(a) => a.iter().collect(),
        None => vec![&doc],
    };
    for d in docs {
        let cpu = d["device"]
            .as_str()
            .is_some_and(|s| s.eq_ignore_ascii_case("cpu"));
        if !cpu || d["preset"] != config.preset.as_str() {
            continue;
        }
        for row in d["rows"].as_array().into_iter().flatten() {
            if row["solver"] == solver.as_str()
                && row["nfe"] == *nfe as u64
                && let Some(ms) = row["total_ms"]["median"].as_f64()
            {
                return Ok((ms * 1000.0).round() as u64);
            }
        }
    }
    bail!(
        "{}: no CPU row for the {} preset at {} NFE {nfe}; rerun `flowsim bench planner --preset {} --nfe {nfe} --solver {} --json > {PLANNER_BENCH}`",
        path.display(),
        config.preset.as_str(),
        solver.as_str(),
        config.preset.as_str(),
        solver.as_str()
    )
}

/// The settings `eval` (and `bench sweep`) run: the selection checked, the model's weights
/// hashed, `auto` latencies looked up.
fn eval_settings(root: &Path, a: &EvalSelection) -> Result<crate::eval::EvalSettings> {
    let shard = match a.shard {
        Some(s) => s,
        None => crate::eval::Shard::from_env(a.shard_count)
            .map_err(anyhow::Error::msg)?
            .unwrap_or(crate::eval::Shard::ALL),
    };
    if a.device == crate::eval::PlanDevice::Cuda {
        crate::model::cuda_device().map_err(anyhow::Error::msg)?;
    }
    // Every solver must divide every NFE before anything loads or runs.
    if a.driver == crate::eval::EvalDriver::Model {
        for s in &a.solver {
            for n in &a.nfe {
                s.steps_for(*n)?;
            }
        }
    }
    let model = match a.driver {
        crate::eval::EvalDriver::Model => Some(
            std::path::absolute(in_project(
                a.model.as_deref(),
                crate::planner::flow::DEFAULT_MODEL_DIR,
            ))
            .context("the model folder")?,
        ),
        crate::eval::EvalDriver::Expert => None,
    };
    let model_sha256 = match &model {
        Some(dir) => Some(
            crate::model::LoadedModel::load(dir, tch::Device::Cpu)
                .with_context(|| format!("loading the planner in {}", dir.display()))?
                .weights_sha256,
        ),
        None => None,
    };
    let mut latencies_us = Vec::new();
    for text in &a.latency_ms {
        latencies_us.push(latency_us(root, text, model.as_deref(), &a.solver, &a.nfe)?);
    }
    latencies_us.sort_unstable();
    latencies_us.dedup();
    let settings = crate::eval::EvalSettings {
        split: match a.split {
            SplitArg::Id => Some(Split::Id),
            SplitArg::Ood => Some(Split::Ood),
            SplitArg::Extra => Some(Split::Extra),
            SplitArg::All => None,
        },
        categories: a.category.clone(),
        scenarios: {
            let mut v = a.scenario.clone();
            v.sort();
            v.dedup();
            v
        },
        driver: a.driver,
        model,
        model_sha256,
        nfes: a.nfe.clone(),
        solvers: a.solver.clone(),
        latencies_us,
        vehicle: a.vehicle.vehicle,
        dynamics: std::path::absolute(in_project(a.vehicle.dynamics.as_deref(), "models/dynamics"))
            .context("the dynamics folder")?,
        sample: a.sample,
        shard,
        device: match a.driver {
            crate::eval::EvalDriver::Model => a.device,
            crate::eval::EvalDriver::Expert => crate::eval::PlanDevice::Cpu,
        },
        bf16: a.bf16 && a.driver == crate::eval::EvalDriver::Model,
        torch_threads: a.threads,
        inputs: Default::default(),
        flowsim_version: String::new(),
    };
    Ok(settings)
}

fn eval(a: EvalArgs) -> Result<()> {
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
    if a.planner_server && a.sel.driver != crate::eval::EvalDriver::Model {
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
    let report = crate::eval::eval(
        &root,
        &a.out,
        &settings,
        a.jobs,
        &exe,
        server_wait,
        a.restart,
        &mut |p| {
            bar.set_length(p.total as u64);
            bar.set_position(p.done as u64);
        },
    )?;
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
    eprintln!(
        "  {:<22} {:>5} {:>5} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7} {:>7} {:>7} {:>7} {:>7}",
        "configuration",
        "split",
        "n",
        "success",
        "CR",
        "CR fault",
        "DAC",
        "RP",
        "J_seq",
        "J_exec",
        "comfort",
        "error",
        "crash"
    );
    let opt = |v: Option<f64>| v.map_or("-".to_owned(), |v| format!("{v:.2}"));
    for (label, by) in &report.summary {
        for (split, s) in by {
            eprintln!(
                "  {:<22} {:>5} {:>5} {:>7.1}% {:>7.1}% {:>7.1}% {:>7.1}% {:>7.1}% {:>7} {:>7} {:>6.1}% {:>6.1}% {:>6.1}%",
                label,
                split,
                s.episodes,
                100.0 * s.success,
                100.0 * s.collision_rate,
                100.0 * s.at_fault_collision_rate,
                100.0 * s.dac,
                100.0 * s.route_progress,
                opt(s.j_seq),
                opt(s.j_exec),
                100.0 * s.comfortable,
                100.0 * s.error,
                100.0 * s.crash
            );
        }
    }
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

fn report(
    dirs: &[crate::report::Input],
    sample: Option<usize>,
    out: Option<&Path>,
    replace: bool,
    json: bool,
) -> Result<()> {
    let root = scenario::project_root();
    let r = crate::report::read_inputs(dirs, sample.map(|k| (root.as_path(), k)))?;
    if let Some(dir) = out {
        let _lock = crate::fsutil::FolderLock::acquire(dir)?;
        // A report of the same evaluations is this command's to renew; another's is not.
        let earlier = dir.join("report.json");
        if earlier.is_file() && !replace {
            let dirs_then = std::fs::read_to_string(&earlier)
                .ok()
                .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
                .map(|v| v["dirs"].clone());
            let canonical = |d: &serde_json::Value| -> Vec<PathBuf> {
                d.as_array()
                    .into_iter()
                    .flatten()
                    .filter_map(|p| p.as_str())
                    .map(|p| std::fs::canonicalize(p).unwrap_or_else(|_| PathBuf::from(p)))
                    .collect()
            };
            let now: Vec<PathBuf> = r
                .dirs
                .iter()
                .map(|p| std::fs::canonicalize(p).unwrap_or_else(|_| p.clone()))
                .collect();
            if dirs_then.as_ref().map(canonical) != Some(now) {
                bail!(
                    "{} holds a report of other evaluations ({}): choose another --out, or pass --replace to overwrite it",
                    dir.display(),
                    dirs_then.map_or_else(|| "unreadable".to_owned(), |d| d.to_string())
                );
            }
        }
        let plots = r
            .write(dir)
            .with_context(|| format!("writing the report into {}", dir.display()))?;
        eprintln!(
            "wrote report.md, report.csv, report.json and {} plots into {}",
            plots.len(),
            dir.display()
        );
    }
    if json {
        println!("{}", serde_json::to_string_pretty(&r)?);
    } else {
        print!("{}", r.markdown());
    }
    Ok(())
}
