//! The command line: clap definitions, each subcommand turned into one library call. Human text
//! goes to stderr; `--json` prints one JSON document on stdout.
mod args;
mod bench;
mod bev;
mod choices;
mod collect;
mod dataset;
mod dynamics;
mod eval;
mod explain;
mod map;
mod model;
mod osm;
mod report;
mod run;
mod scenarios;
mod train;

use self::args::{DriverArgs, VehicleArgs, device, vehicle_model};
use self::bench::BenchCommand;
use self::bev::BevCommand;
use self::collect::CollectArgs;
use self::dataset::DatasetCommand;
use self::dynamics::DynamicsCommand;
use self::eval::EvalArgs;
use self::explain::ExplainArgs;
use self::map::MapCommand;
use self::model::ModelCommand;
use self::osm::OsmCommand;
use self::run::RunArgs;
use self::scenarios::ScenariosCommand;
use self::train::TrainArgs;

use crate::map::Map;
use crate::osm::BBox;
use crate::runtime::Runtime;
use crate::scenario::{self, Scenario, Split};
use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Debug, Parser)]
#[command(
    name = "flowsim",
    // The commit too: the build that evaluations and collections record.
    version = crate::runtime::BUILD,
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
    /// Explain how an episode ended: play it again with a read-only probe on SUMO and, for a
    /// collision, say where it happened and who knew what in the last seconds before contact
    /// (each party's lane, crossing or walking area; where SUMO held the ego against its
    /// footprint; whether SUMO listed the ego as the other's leader, junction foe or crossing
    /// foe; the ego against its stop line) and class its cause. Writes explain.txt,
    /// explain.json and explain.png (both footprints over the net). With --eval, every
    /// collision of an evaluation folder and causes.md, the table of causes.
    Explain(ExplainArgs),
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

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    // libtorch's thread pool belongs to the process: set here once, never by a component. Episodes
    // run small models one sample at a time, where idle OpenMP threads spin-wait between steps
    // (they took 90% of a collect worker's CPU with two workers on two cores): one thread, unless
    // the command trains or asks for more.
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads = match &cli.command {
        Command::Train(a) => a.torch_threads(cores),
        Command::Dynamics(c) => c.torch_threads(cores),
        Command::Run(a) => a.driver.threads,
        Command::Explain(a) => a.driver.threads,
        Command::Bev(c) => c.torch_threads(),
        Command::Bench(c) => c.torch_threads(),
        _ => 1,
    };
    tch::set_num_threads(threads.max(1) as i32);
    let result = match cli.command {
        Command::Doctor { json } => return doctor(json),
        Command::Osm(cmd) => osm::osm(cmd),
        Command::Map(cmd) => map::map(cmd),
        Command::Scenarios(cmd) => scenarios::scenarios(cmd),
        Command::Run(args) => run::run(args),
        Command::Explain(args) => explain::explain(args),
        Command::Bench(cmd) => bench::bench(cmd),
        Command::Bev(cmd) => bev::bev(cmd),
        Command::Dynamics(cmd) => dynamics::dynamics(cmd),
        Command::Collect(args) => collect::collect(args),
        Command::Dataset(cmd) => dataset::dataset(cmd),
        Command::Train(args) => train::train(args),
        Command::Model(cmd) => model::model(cmd),
        Command::Eval(args) => eval::eval(args),
        Command::Report {
            dirs,
            sample,
            out,
            replace,
            json,
        } => report::report(&dirs, sample, out.as_deref(), replace, json),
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

/// A path the user gave (relative to the working directory, as everywhere on the command line),
/// or else `default` in the project root.
fn in_project(given: Option<&Path>, default: &str) -> PathBuf {
    match given {
        Some(p) => std::path::absolute(p).unwrap_or_else(|_| p.to_owned()),
        None => scenario::project_root().join(default),
    }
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
