//! `flowsim eval`: a driver in closed loop on every fixed initial condition of a selection, for
//! each configuration (the expert, or the model at each solver x NFE), in J worker processes.
//!
//! Layout of OUT:
//! - `eval.json`: the settings. A rerun must ask for the same ones (it resumes), or fails.
//! - `episodes/<config>/<scenario>-init<K>.json`: one episode's record, written atomically when it
//!   ends. A rerun skips the episodes that have one, so kill -9 loses the episodes in flight only;
//!   it plays again those that crashed or could not run (outcome `crash` or `error`).
//! - `crashes/<config>/<scenario>-init<K>/`: when a worker dies inside SUMO, the coordinator
//!   records the episode as a crash (where, and SUMO's last messages), keeps the bundle that
//!   replays it without flowsim ([`crate::traffic::crash`]), and starts a fresh worker for the
//!   rest; eval then exits non-zero.
//! - `.scratch/worker-W/`: each worker's current episode's SUMO inputs and command log, while
//!   the workers run (removed when they are done).
//! - `traces/<config>/<scenario>-init<K>.parquet`: the episode's per-step trace ([`trace`]),
//!   written before its record.
//! - `episodes.jsonl`: every record of this shard, sorted by configuration, scenario and initial
//!   condition, rewritten at the end. It holds no wall-clock time, so rerunning a shard gives the
//!   same bytes.
//! - `summary.json`: the metrics table ([`crate::metrics::Summary`]) per configuration and split.
//!
//! `--sample K` keeps a stratified sample of K initial conditions of the selection ([`sample`]),
//! the same for every configuration; `--sample screen` is the screening set.
//!
//! `--shard I/N` runs the items (of the sample, if any) whose index is I modulo N; it also comes from Slurm's
//! `SLURM_ARRAY_TASK_ID` and `SLURM_ARRAY_TASK_COUNT`, or from Kubernetes'
//! `JOB_COMPLETION_INDEX` with `--shard-count`.
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

use serde::{Deserialize, Serialize};

pub mod sample;
pub mod select;
pub mod trace;

use crate::metrics::{EpisodeMetrics, MetricsObserver, Summary};
use crate::model::DeviceChoice;
use crate::model::Solver;
/// The drivers an evaluation runs, by name (the planner's own names).
pub use crate::planner::DriverKind;
use crate::runtime::Runtime;
use crate::scenario::{Category, Scenario, Split};
use crate::sim::runner::LoadedScenario;
pub use select::{Latency, Selection};

#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    #[error("{0}")]
    Settings(String),
    #[error("{path}: {cause}")]
    Io { path: String, cause: String },
    #[error(transparent)]
    Worker(#[from] crate::pool::PoolError),
    #[error(transparent)]
    Server(#[from] crate::planner::server::ServerError),
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> EvalError + '_ {
    move |e| EvalError::Io {
        path: path.display().to_string(),
        cause: e.to_string(),
    }
}

/// One shard's part of a 1-in-N split of the items.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let (i, n) = s
            .split_once('/')
            .ok_or_else(|| format!("--shard {s}: expected I/N, e.g. 0/4"))?;
        let parse = |v: &str| {
            v.trim()
                .parse::<usize>()
                .map_err(|_| format!("--shard {s}: {v:?} is not a whole number"))
        };
        Shard::new(parse(i)?, parse(n)?).map_err(|e| format!("--shard {s}: {e}"))
    }
}

impl Shard {
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    pub fn new(index: usize, count: usize) -> Result<Self, String> {
        if count == 0 || index >= count {
            return Err(format!(
                "shard {index} of {count} does not exist (0 <= I < N)"
            ));
        }
        Ok(Shard { index, count })
    }

    /// The shard the environment names: Slurm's array task, or Kubernetes' completion index with
    /// `k8s_count`.
    pub fn from_env(k8s_count: Option<usize>) -> Result<Option<Self>, String> {
        let var = |k: &str| std::env::var(k).ok().filter(|v| !v.is_empty());
        let num = |k: &str, v: String| {
            v.parse::<usize>()
                .map_err(|_| format!("{k}={v:?} is not a whole number"))
        };
        if let (Some(i), Some(n)) = (var("SLURM_ARRAY_TASK_ID"), var("SLURM_ARRAY_TASK_COUNT")) {
            let (i, n) = (
                num("SLURM_ARRAY_TASK_ID", i)?,
                num("SLURM_ARRAY_TASK_COUNT", n)?,
            );
            // Arrays may start at 1 (--array=1-4): take the id relative to the first.
            let first = var("SLURM_ARRAY_TASK_MIN")
                .map(|v| num("SLURM_ARRAY_TASK_MIN", v))
                .transpose()?
                .unwrap_or(0);
            return Shard::new(i.saturating_sub(first), n).map(Some);
        }
        if let Some(i) = var("JOB_COMPLETION_INDEX") {
            let n = k8s_count.ok_or("JOB_COMPLETION_INDEX is set: give --shard-count N")?;
            return Shard::new(num("JOB_COMPLETION_INDEX", i)?, n).map(Some);
        }
        Ok(None)
    }
}

/// What an evaluation runs; `eval.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvalSettings {
    /// `None`: the fixed catalog, both of the paper's splits (ID and OOD, not the extra one).
    pub split: Option<Split>,
    /// Empty: every category of the split.
    pub categories: Vec<Category>,
    /// Only these scenarios (empty: all of the selection).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub scenarios: Vec<String>,
    pub driver: DriverKind,
    /// The model's folder (driver model).
    pub model: Option<PathBuf>,
    /// The model's weights, SHA-256: a result names what produced it.
    pub model_sha256: Option<String>,
    pub nfes: Vec<usize>,
    pub solvers: Vec<Solver>,
    /// Planner latencies to sweep, microseconds (empty: plans apply at once).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub latencies_us: Vec<u64>,
    pub vehicle: crate::vehicle::VehicleKind,
    pub dynamics: PathBuf,
    /// A stratified sample of this many initial conditions of the selection ([`sample`]);
    /// `None`: all of them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sample: Option<usize>,
    pub shard: Shard,
    /// Where the model plans (model only).
    #[serde(default, skip_serializing_if = "DeviceChoice::is_cpu")]
    pub device: DeviceChoice,
    /// The model plans in bf16 (model only).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub bf16: bool,
    /// Which code runs the model's U-Net (model only): the two give other bits.
    #[serde(default, skip_serializing_if = "crate::model::InferencePath::is_tch")]
    pub inference: crate::model::InferencePath,
    /// libtorch's intra-op threads in each worker: another count gives other bits.
    #[serde(default = "one_thread")]
    pub torch_threads: usize,
    /// Every file an episode reads, by its path (relative to the project where it lies there),
    /// with its SHA-256: each scenario's TOML, net and OSM extract, the dynamics model, the
    /// planner's config. Filled in by [`eval`]; a rerun after any of them changed refuses to mix.
    #[serde(default)]
    pub inputs: BTreeMap<String, String>,
    /// The binary that ran it.
    #[serde(default)]
    pub flowsim_version: String,
}

fn one_thread() -> usize {
    1
}

/// What the settings of `root`'s evaluation of `scenarios` read, by path: see
/// [`EvalSettings::inputs`].
fn input_digests(
    root: &Path,
    settings: &EvalSettings,
    scenarios: &[Scenario],
) -> Result<BTreeMap<String, String>, EvalError> {
    let mut files: Vec<PathBuf> = Vec::new();
    let default_osm = root.join("osm").join("parma.osm");
    for s in scenarios {
        files.push(root.join("scenarios").join(format!("{}.toml", s.name)));
        files.push(s.net_path(root));
        files.push(s.osm_path(root, &default_osm));
    }
    if settings.vehicle == crate::vehicle::VehicleKind::Learned {
        files.push(settings.dynamics.join("config.json"));
        files.push(settings.dynamics.join("model.safetensors"));
    }
    if let Some(m) = &settings.model {
        files.push(m.join("config.json"));
    }
    let mut out = BTreeMap::new();
    for f in files {
        let name = f.strip_prefix(root).unwrap_or(&f).display().to_string();
        if out.contains_key(&name) {
            continue;
        }
        // A scenario whose net was never built says so when its episode runs.
        let digest = match std::fs::read(&f) {
            Ok(bytes) => crate::fsutil::sha256_hex(&bytes),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => "missing".to_owned(),
            Err(e) => return Err(io(&f)(e)),
        };
        out.insert(name, digest);
    }
    Ok(out)
}

/// `s` without what only records where it came from (its inputs' digests and the binary).
fn without_provenance(s: &EvalSettings) -> EvalSettings {
    EvalSettings {
        inputs: BTreeMap::new(),
        flowsim_version: String::new(),
        ..s.clone()
    }
}

/// Whether two settings evaluate the same thing: equal, or equal but for the provenance that
/// one of them predates (an `eval.json` written before it recorded its inputs).
pub fn same_settings(a: &EvalSettings, b: &EvalSettings) -> bool {
    a == b
        || ((a.inputs.is_empty() || b.inputs.is_empty())
            && without_provenance(a) == without_provenance(b))
}

/// Why `old` settings (on disk) and `new` ones differ, naming the input or setting that changed.
fn settings_change(old: &EvalSettings, new: &EvalSettings) -> String {
    if old.torch_threads != new.torch_threads {
        return format!(
            "it ran on {} libtorch threads, this on {}",
            old.torch_threads, new.torch_threads
        );
    }
    if without_provenance(old) != without_provenance(new) {
        return "other settings".to_owned();
    }
    for (k, v) in &new.inputs {
        match old.inputs.get(k) {
            Some(o) if o != v => {
                return format!("{k} changed since (SHA-256 {o:.12} then, {v:.12} now)");
            }
            None if !old.inputs.is_empty() => return format!("{k} was not an input then"),
            _ => {}
        }
    }
    if let Some(k) = old.inputs.keys().find(|k| !new.inputs.contains_key(*k)) {
        return format!("{k} is no longer an input");
    }
    if old.flowsim_version != new.flowsim_version {
        return format!(
            "flowsim {} made it, this is {} (resume it with that build: tools/flowsim runs one with FLOWSIM_BIN=PATH)",
            old.flowsim_version, new.flowsim_version
        );
    }
    "other settings".to_owned()
}

/// One configuration: the expert, or the model with one solver and NFE.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Config {
    pub driver: DriverKind,
    pub solver: Option<Solver>,
    pub nfe: Option<usize>,
    /// The planner's latency in simulated time, microseconds ([`crate::planner::latency`]);
    /// `None`: plans apply at once.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub latency_us: Option<u64>,
}

impl Config {
    /// The folder name: `expert` or `model-euler-nfe10`.
    pub fn label(&self) -> String {
        let base = match (self.driver, self.solver, self.nfe) {
            (DriverKind::Model, Some(s), Some(n)) => format!("model-{}-nfe{n}", s.as_str()),
            (DriverKind::Model, _, _) => "model".to_owned(),
            (DriverKind::Expert, _, _) => "expert".to_owned(),
            (DriverKind::Lane, _, _) => "lane".to_owned(),
        };
        match self.latency_us {
            Some(us) => format!("{base}-lat{}ms", latency_ms_text(us)),
            None => base,
        }
    }

    pub fn latency_ms(&self) -> Option<f64> {
        self.latency_us.map(|us| us as f64 / 1000.0)
    }
}

/// Milliseconds without trailing zeros: 25000 us -> "25", 9310 us -> "9.31".
pub fn latency_ms_text(us: u64) -> String {
    let text = format!("{:.3}", us as f64 / 1000.0);
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}

impl Config {}

impl EvalSettings {
    pub fn path(out: &Path) -> PathBuf {
        out.join("eval.json")
    }

    /// The configurations, sorted; an NFE a solver cannot divide is an error.
    pub fn configs(&self) -> Result<Vec<Config>, EvalError> {
        let latencies: Vec<Option<u64>> = if self.latencies_us.is_empty() {
            vec![None]
        } else {
            self.latencies_us.iter().map(|l| Some(*l)).collect()
        };
        if self.driver != DriverKind::Model {
            return Ok(latencies
                .into_iter()
                .map(|latency_us| Config {
                    driver: self.driver,
                    solver: None,
                    nfe: None,
                    latency_us,
                })
                .collect());
        }
        let mut out = Vec::new();
        for s in &self.solvers {
            for n in &self.nfes {
                s.steps_for(*n)
                    .map_err(|e| EvalError::Settings(e.to_string()))?;
                for latency_us in &latencies {
                    out.push(Config {
                        driver: DriverKind::Model,
                        solver: Some(*s),
                        nfe: Some(*n),
                        latency_us: *latency_us,
                    });
                }
            }
        }
        out.sort();
        out.dedup();
        if out.is_empty() {
            return Err(EvalError::Settings("no --nfe or no --solver".to_owned()));
        }
        Ok(out)
    }

    /// The scenarios of the selection, by name. Named scenarios are read alone, so a broken
    /// file of another scenario stops only a selection that needs it.
    pub fn scenarios(&self, root: &Path) -> Result<Vec<Scenario>, EvalError> {
        let split = self.split.map_or("any", |s| s.as_str());
        let categories = match self.categories.is_empty() {
            true => "any".to_owned(),
            false => self
                .categories
                .iter()
                .map(|c| c.as_str())
                .collect::<Vec<_>>()
                .join(", "),
        };
        let wanted = |s: &Scenario| {
            self.split.map_or(s.split.is_fixed(), |sp| s.split == sp)
                && (self.categories.is_empty() || self.categories.contains(&s.category))
        };
        let settings = |e: crate::scenario::ScenarioError| EvalError::Settings(e.to_string());
        let mut all: Vec<Scenario> = if self.scenarios.is_empty() {
            crate::scenario::list(root).map_err(settings)?
        } else {
            let mut named = Vec::new();
            for n in &self.scenarios {
                crate::scenario::check_name(n).map_err(settings)?;
                let (s, _) = Scenario::resolve_in(root, n).map_err(settings)?;
                if !wanted(&s) {
                    return Err(EvalError::Settings(format!(
                        "scenario {n} is a {} scenario of split {}, outside the selection (split {split}, categories {categories})",
                        s.category.as_str(),
                        s.split.as_str()
                    )));
                }
                named.push(s);
            }
            named
        };
        all.retain(|s| wanted(s));
        all.sort_by(|a, b| a.name.cmp(&b.name));
        all.dedup_by(|a, b| a.name == b.name);
        if all.is_empty() {
            return Err(EvalError::Settings(format!(
                "no scenarios in split {split} and categories {categories}"
            )));
        }
        Ok(all)
    }

    /// The (scenario, init) pairs of the sample; `None` without `--sample`.
    pub fn sampled(
        &self,
        scenarios: &[Scenario],
    ) -> Result<Option<std::collections::BTreeSet<(String, usize)>>, EvalError> {
        self.sample
            .map(|k| sample::stratified(scenarios, k).map_err(EvalError::Settings))
            .transpose()
    }

    /// This shard's items: (configuration, scenario, initial condition), in one fixed order.
    pub fn items(&self, scenarios: &[Scenario]) -> Result<Vec<Item>, EvalError> {
        let sampled = self.sampled(scenarios)?;
        let mut items = Vec::new();
        for c in self.configs()? {
            for s in scenarios {
                for k in 0..s.initial_conditions.len() {
                    if sampled
                        .as_ref()
                        .is_some_and(|set| !set.contains(&(s.name.clone(), k)))
                    {
                        continue;
                    }
                    items.push(Item {
                        config: c.clone(),
                        scenario: s.name.clone(),
                        init: k,
                    });
                }
            }
        }
        items.sort();
        Ok(items
            .into_iter()
            .enumerate()
            .filter(|(i, _)| i % self.shard.count == self.shard.index)
            .map(|(_, it)| it)
            .collect())
    }
}

#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Item {
    pub config: Config,
    pub scenario: String,
    pub init: usize,
}

impl Item {
    pub fn record_path(&self, out: &Path) -> PathBuf {
        out.join("episodes")
            .join(self.config.label())
            .join(format!("{}-init{}.json", self.scenario, self.init))
    }

    pub fn trace_path(&self, out: &Path) -> PathBuf {
        out.join("traces")
            .join(self.config.label())
            .join(format!("{}-init{}.parquet", self.scenario, self.init))
    }
}

/// One episode's result: what `episodes.jsonl` holds per line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeRecord {
    pub config: Config,
    pub scenario: String,
    pub split: Split,
    pub category: Category,
    pub init: usize,
    pub seed: u64,
    /// Simulated time from the spawn to the end.
    pub duration_secs: f64,
    pub metrics: EpisodeMetrics,
    pub trace_sha256: String,
    pub flowsim_version: String,
    pub model_sha256: Option<String>,
    /// libtorch's intra-op threads of the process that ran it.
    #[serde(default = "one_thread")]
    pub torch_threads: usize,
}

/// What a worker reports per episode: that it starts it (`outcome` `None`), and how it ended.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct WorkerReport {
    pub worker: usize,
    pub item: usize,
    pub outcome: Option<crate::sim::OutcomeKind>,
}

/// Whether `item` has a record that a rerun keeps: an episode that crashed or could not run is
/// played again.
pub fn finished(item: &Item, out: &Path) -> bool {
    let Ok(text) = std::fs::read_to_string(item.record_path(out)) else {
        return false;
    };
    serde_json::from_str::<EpisodeRecord>(&text).is_ok_and(|r| {
        !matches!(
            r.metrics.outcome,
            crate::sim::OutcomeKind::Error | crate::sim::OutcomeKind::Crash
        )
    })
}

/// Runs one item: the episode with a metrics observer, and its record.
fn run_item(
    rt: &Runtime,
    ls: &LoadedScenario,
    item: &Item,
    driver: &mut dyn crate::sim::Driver,
    vehicle: &mut dyn crate::vehicle::VehicleModel,
    model_sha256: Option<String>,
    trace: &mut trace::TraceRecorder,
) -> EpisodeRecord {
    let mut m = MetricsObserver::new(crate::vehicle::VehicleParams::mid_size_suv());
    let seed = ls.scenario.initial_conditions[item.init].seed;
    let summary = ls.run(rt, item.init, None, driver, vehicle, &mut [&mut m, trace]);
    let (duration_secs, trace_sha256, metrics) = match summary {
        Ok(s) => (
            s.duration_secs,
            s.trace_sha256.clone(),
            m.result
                .unwrap_or_else(|| error_metrics("no metrics".to_owned())),
        ),
        Err(e) => (0.0, String::new(), error_metrics(e.to_string())),
    };
    EpisodeRecord {
        config: item.config.clone(),
        scenario: ls.scenario.name.clone(),
        split: ls.scenario.split,
        category: ls.scenario.category,
        init: item.init,
        seed,
        duration_secs,
        metrics,
        trace_sha256,
        flowsim_version: crate::runtime::BUILD.to_owned(),
        model_sha256,
        torch_threads: tch::get_num_threads().max(1) as usize,
    }
}

/// The metrics of an episode that could not run.
fn error_metrics(cause: String) -> EpisodeMetrics {
    EpisodeMetrics::not_run(crate::sim::OutcomeKind::Error, Some(cause))
}

/// Which worker a process is, and where it plans.
#[derive(Debug, Clone, Copy)]
pub struct WorkerSlot<'a> {
    pub index: usize,
    pub jobs: usize,
    /// The first item this worker may run: a crashed worker's successor starts after the
    /// episode that crashed.
    pub from: usize,
    /// The planner server's socket; `None`: the worker plans itself.
    pub planner_socket: Option<&'a Path>,
}

/// A worker: runs items `index`, `index + jobs`, ... that have no record yet, until done or
/// told to stop.
pub fn worker(
    rt: &Runtime,
    root: &Path,
    out: &Path,
    slot: WorkerSlot<'_>,
    stop: &AtomicBool,
    report: &mut dyn std::io::Write,
) -> Result<(), EvalError> {
    let WorkerSlot {
        index: worker,
        jobs,
        from,
        planner_socket,
    } = slot;
    crate::traffic::crash::set_scratch_dir(&crate::traffic::crash::worker_scratch_dir(out, worker));
    let settings = read_settings(out)?
        .ok_or_else(|| EvalError::Settings(format!("{}: no eval.json", out.display())))?;
    // The process's thread pool is eval.json's, set before any model runs.
    tch::set_num_threads(settings.torch_threads.max(1) as i32);
    let scenarios = settings.scenarios(root)?;
    let items = settings.items(&scenarios)?;
    let mut vehicle = crate::vehicle::by_kind(settings.vehicle, &settings.dynamics)
        .map_err(|e| EvalError::Settings(e.to_string()))?;
    let mut loaded: HashMap<String, LoadedScenario> = HashMap::new();
    let mut planners: BTreeMap<String, Box<dyn crate::sim::Driver>> = BTreeMap::new();
    for (i, item) in items.iter().enumerate() {
        if i % jobs != worker || i < from || finished(item, out) {
            continue;
        }
        if stop.load(Ordering::SeqCst) {
            break;
        }
        if !loaded.contains_key(&item.scenario) {
            let s = scenarios
                .iter()
                .find(|s| s.name == item.scenario)
                .expect("items come from these scenarios")
                .clone();
            let ls =
                LoadedScenario::load(root, s).map_err(|e| EvalError::Settings(e.to_string()))?;
            loaded.insert(item.scenario.clone(), ls);
        }
        let label = item.config.label();
        if !planners.contains_key(&label) {
            planners.insert(
                label.clone(),
                build_driver(&settings, &item.config, planner_socket)?,
            );
        }
        let driver = planners.get_mut(&label).expect("inserted");
        // The coordinator must know what runs, should this process die inside SUMO.
        let line = serde_json::to_string(&WorkerReport {
            worker,
            item: i,
            outcome: None,
        })
        .expect("report serializes");
        if writeln!(report, "{line}")
            .and_then(|_| report.flush())
            .is_err()
        {
            break;
        }
        let mut tr = trace::TraceRecorder::default();
        let rec = run_item(
            rt,
            &loaded[&item.scenario],
            item,
            driver.as_mut(),
            vehicle.as_mut(),
            settings.model_sha256.clone(),
            &mut tr,
        );
        if let Some(cause) = driver.broken() {
            // The coordinator (and its planner server) is gone: a rerun plays this episode.
            return Err(EvalError::Settings(format!(
                "{}-init{}: not recorded: {cause}",
                item.scenario, item.init
            )));
        }
        tr.write(&item.trace_path(out))
            .map_err(|cause| EvalError::Io {
                path: item.trace_path(out).display().to_string(),
                cause,
            })?;
        let path = item.record_path(out);
        let json = serde_json::to_string(&rec).expect("record serializes");
        crate::fsutil::write_atomic(&path, json.as_bytes()).map_err(io(&path))?;
        let line = serde_json::to_string(&WorkerReport {
            worker,
            item: i,
            outcome: Some(rec.metrics.outcome),
        })
        .expect("report serializes");
        if writeln!(report, "{line}")
            .and_then(|_| report.flush())
            .is_err()
        {
            break;
        }
    }
    Ok(())
}

/// The configuration's driver; the model plans through the planner server at `planner_socket`
/// when one is given.
fn build_driver(
    settings: &EvalSettings,
    config: &Config,
    planner_socket: Option<&Path>,
) -> Result<Box<dyn crate::sim::Driver>, EvalError> {
    use crate::planner::{DriverSpec, ModelSpec};
    let spec = match (config.driver, config.solver, config.nfe) {
        (DriverKind::Model, Some(solver), Some(nfe)) => DriverSpec::Model(ModelSpec {
            dir: settings
                .model
                .clone()
                .ok_or_else(|| EvalError::Settings("--driver model needs --model".to_owned()))?,
            device: settings.device.tch(),
            solver,
            nfe,
            bf16: settings.bf16,
            inference: settings.inference,
            server: planner_socket.map(Path::to_path_buf),
        }),
        (DriverKind::Model, solver, nfe) => {
            return Err(EvalError::Settings(format!(
                "--driver model needs a solver and an NFE (got {solver:?} and {nfe:?})"
            )));
        }
        (DriverKind::Expert, _, _) => DriverSpec::Expert,
        (DriverKind::Lane, _, _) => DriverSpec::Lane,
    };
    spec.build(config.latency_ms()).map_err(|e| match e {
        crate::planner::DriverBuildError::Server(s) => EvalError::Server(s),
        other => EvalError::Settings(other.to_string()),
    })
}

pub fn read_settings(out: &Path) -> Result<Option<EvalSettings>, EvalError> {
    let p = EvalSettings::path(out);
    if !p.is_file() {
        return Ok(None);
    }
    let text = std::fs::read_to_string(&p).map_err(io(&p))?;
    serde_json::from_str(&text)
        .map(Some)
        .map_err(|e| EvalError::Settings(format!("{}: {e}", p.display())))
}

/// Progress for a bar.
#[derive(Debug, Clone, Copy, Default)]
pub struct Progress {
    pub done: usize,
    pub total: usize,
}

/// What a finished evaluation wrote.
#[derive(Debug, Clone, Serialize)]
pub struct EvalReport {
    pub out: PathBuf,
    pub episodes: usize,
    /// The episodes this call ran (the rest were on disk) and the wall-clock seconds they took:
    /// the sweep's throughput. Kept out of every file, which stay the same bytes on a rerun.
    pub ran: usize,
    pub ran_secs: f64,
    /// The worker processes that ran them (`jobs`, at most one per missing episode).
    pub workers: usize,
    /// What the planner server did, when there was one.
    pub server: Option<crate::planner::server::ServerStats>,
    /// Per configuration label, per split (`id`, `ood`, `all`).
    pub summary: BTreeMap<String, BTreeMap<String, Summary>>,
    /// The episodes that crashed or could not run, `config/scenario-initK: cause`, in item
    /// order: a rerun plays them again.
    pub unfinished: Vec<String>,
    /// How many of them crashed.
    pub crashed: usize,
}

impl EvalReport {
    /// The episodes this call ran per wall-clock minute: in all, and per worker.
    pub fn episodes_per_min(&self) -> (f64, f64) {
        let all = self.ran as f64 / (self.ran_secs / 60.0);
        (all, all / self.workers.max(1) as f64)
    }
}

/// How an evaluation runs, beside what it evaluates ([`EvalSettings`]): none of it changes an
/// episode.
#[derive(Debug, Clone, Copy)]
pub struct EvalRun<'a> {
    /// Worker processes.
    pub jobs: usize,
    /// The binary the workers run (this one).
    pub exe: &'a Path,
    /// With a planner server: how long a batch waits for stragglers.
    pub planner_server: Option<std::time::Duration>,
    /// Start over: what an earlier run left in the folder is removed first.
    pub restart: bool,
}

/// The coordinator: checks the settings (the model loads, every NFE suits its solver), writes or
/// checks `eval.json`, runs the missing items in `jobs` workers, then writes `episodes.jsonl` and
/// `summary.json`.
/// With `planner_server` (how long a batch waits for stragglers), one planner server in this
/// process plans for every worker ([`crate::planner::server`]): the same episodes, in batches.
pub fn eval(
    root: &Path,
    out: &Path,
    settings: &EvalSettings,
    run: &EvalRun<'_>,
    on_progress: &mut dyn FnMut(Progress),
) -> Result<EvalReport, EvalError> {
    let EvalRun {
        jobs,
        exe,
        planner_server,
        restart,
    } = *run;
    if settings.torch_threads == 0 {
        return Err(EvalError::Settings(
            "--threads 0: give 1 or more".to_owned(),
        ));
    }
    // A planner server plans in this process, on the settings' threads, as the workers do.
    tch::set_num_threads(settings.torch_threads as i32);
    let scenarios = settings.scenarios(root)?;
    let mut settings = settings.clone();
    settings.inputs = input_digests(root, &settings, &scenarios)?;
    settings.flowsim_version = crate::runtime::BUILD.to_owned();
    let settings = &settings;
    let configs = settings.configs()?;
    if settings.driver == DriverKind::Model {
        let c = &configs[0];
        build_driver(settings, c, None)?;
    }
    let items = settings.items(&scenarios)?;
    // One coordinator per folder; the settings check and the sweep run under its lock.
    let _lock =
        crate::fsutil::FolderLock::acquire(out).map_err(|e| EvalError::Settings(e.to_string()))?;
    if restart {
        for made in [
            "eval.json",
            "episodes",
            "traces",
            "crashes",
            "summary.json",
            "episodes.jsonl",
            ".scratch",
        ] {
            let p = out.join(made);
            let gone = match p.is_dir() {
                true => std::fs::remove_dir_all(&p),
                false => std::fs::remove_file(&p),
            };
            match gone {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(io(&p)(e)),
                _ => {}
            }
        }
    }
    match read_settings(out)? {
        // An eval.json from before the inputs were recorded is adopted: it gains them now.
        Some(old) if old.inputs.is_empty() && same_settings(&old, settings) => {
            let json = serde_json::to_string_pretty(settings).expect("settings serialize");
            crate::fsutil::write_atomic(&EvalSettings::path(out), json.as_bytes())
                .map_err(io(out))?;
        }
        Some(old) if &old != settings => {
            return Err(EvalError::Settings(format!(
                "{} holds an evaluation that cannot be continued: {} ({}); use another --out, or --restart to start over",
                out.display(),
                settings_change(&old, settings),
                EvalSettings::path(out).display()
            )));
        }
        Some(_) => {}
        None => {
            let json = serde_json::to_string_pretty(settings).expect("settings serialize");
            crate::fsutil::write_atomic(&EvalSettings::path(out), json.as_bytes())
                .map_err(io(out))?;
        }
    }
    let mut progress = Progress {
        done: items.iter().filter(|i| finished(i, out)).count(),
        total: items.len(),
    };
    on_progress(progress);
    let started = std::time::Instant::now();
    let first_done = progress.done;
    let mut server_stats = None;
    let mut workers = 0;
    if progress.done < progress.total {
        let jobs = jobs.clamp(1, progress.total - progress.done);
        workers = jobs;
        let server = match (planner_server, &settings.model) {
            (Some(wait), Some(dir)) if settings.driver == DriverKind::Model => {
                Some(crate::planner::server::PlannerServer::start(
                    dir,
                    settings.device.tch(),
                    settings.bf16,
                    settings.inference,
                    wait,
                )?)
            }
            _ => None,
        };
        let extra: Vec<String> = match &server {
            Some(s) => vec![
                "--planner-socket".to_owned(),
                s.socket().display().to_string(),
            ],
            None => Vec::new(),
        };
        let mut pool: crate::pool::Pool<WorkerReport> = crate::pool::Pool::spawn(exe, jobs, |w| {
            crate::pool::worker_args("eval", w, jobs, out, &extra)
        })?;
        let sweep = Sweep {
            out,
            items: &items,
            scenarios: &scenarios,
            settings,
        };
        let driven = drive(&mut pool, &sweep, jobs, &extra, &mut |done| {
            progress.done += done;
            on_progress(progress);
        });
        drop(pool);
        server_stats = server.map(|s| s.finish());
        driven?;
        crate::traffic::crash::remove_worker_scratch(out).map_err(io(&out.join(".scratch")))?;
    }
    let mut report = finish(out, &items)?;
    report.ran = progress.done - first_done;
    report.ran_secs = started.elapsed().as_secs_f64();
    report.workers = workers;
    report.server = server_stats;
    Ok(report)
}

/// The episodes a pool plays: its items of `scenarios` under `settings`, recorded in `out`.
#[derive(Clone, Copy)]
struct Sweep<'a> {
    out: &'a Path,
    items: &'a [Item],
    scenarios: &'a [Scenario],
    settings: &'a EvalSettings,
}

/// Runs the pool to its end. A worker that dies by a signal while it runs an episode (SUMO
/// crashing inside libsumo) costs that episode alone: it is recorded as a crash with its bundle,
/// and a fresh worker takes the rest of the dead one's items. Any other failure stops them all.
fn drive(
    pool: &mut crate::pool::Pool<WorkerReport>,
    sweep: &Sweep<'_>,
    jobs: usize,
    extra: &[String],
    on_done: &mut dyn FnMut(usize),
) -> Result<(), EvalError> {
    use crate::pool::AfterCrash;
    let Sweep {
        out,
        items,
        scenarios,
        settings,
    } = *sweep;
    // Shared by both callbacks: what each worker runs now.
    let running = std::cell::RefCell::new(vec![None::<usize>; jobs]);
    let on_done = std::cell::RefCell::new(on_done);
    pool.drive_surviving(
        |worker, report: WorkerReport| {
            running.borrow_mut()[worker] = match report.outcome {
                None => Some(report.item),
                Some(_) => {
                    (on_done.borrow_mut())(1);
                    None
                }
            };
            Ok(false)
        },
        |worker, signal| {
            let Some(i) = running.borrow_mut()[worker].take() else {
                return Ok(AfterCrash::Fail);
            };
            record_crash(out, &items[i], scenarios, settings, worker, signal)?;
            (on_done.borrow_mut())(1);
            Ok(if (i + 1..items.len()).any(|k| k % jobs == worker) {
                let mut args = extra.to_vec();
                args.extend(["--from".to_owned(), (i + 1).to_string()]);
                AfterCrash::Respawn(crate::pool::worker_args("eval", worker, jobs, out, &args))
            } else {
                AfterCrash::Retire
            })
        },
    )
}

/// The record of an episode whose worker died by `signal`, and its crash bundle.
fn record_crash(
    out: &Path,
    item: &Item,
    scenarios: &[Scenario],
    settings: &EvalSettings,
    worker: usize,
    signal: i32,
) -> Result<(), EvalError> {
    let s = scenarios
        .iter()
        .find(|s| s.name == item.scenario)
        .expect("items come from these scenarios");
    let dest = out
        .join("crashes")
        .join(item.config.label())
        .join(format!("{}-init{}", item.scenario, item.init));
    let cause = crate::traffic::crash::bundle_cause(
        &crate::traffic::crash::worker_scratch_dir(out, worker),
        &dest,
        signal,
    );
    let rec = EpisodeRecord {
        config: item.config.clone(),
        scenario: item.scenario.clone(),
        split: s.split,
        category: s.category,
        init: item.init,
        seed: s.initial_conditions[item.init].seed,
        duration_secs: 0.0,
        metrics: EpisodeMetrics::not_run(crate::sim::OutcomeKind::Crash, Some(cause)),
        trace_sha256: String::new(),
        flowsim_version: crate::runtime::BUILD.to_owned(),
        model_sha256: settings.model_sha256.clone(),
        torch_threads: settings.torch_threads,
    };
    let path = item.record_path(out);
    let json = serde_json::to_string(&rec).expect("record serializes");
    crate::fsutil::write_atomic(&path, json.as_bytes()).map_err(io(&path))
}

/// Reads every record of `items` (in their order) and writes `episodes.jsonl` and
/// `summary.json`.
pub fn finish(out: &Path, items: &[Item]) -> Result<EvalReport, EvalError> {
    let mut lines = String::new();
    let mut records = Vec::new();
    let (mut unfinished, mut crashed) = (Vec::new(), 0);
    for it in items {
        let p = it.record_path(out);
        let text = std::fs::read_to_string(&p).map_err(io(&p))?;
        let rec: EpisodeRecord = serde_json::from_str(&text)
            .map_err(|e| EvalError::Settings(format!("{}: {e}", p.display())))?;
        lines.push_str(text.trim_end());
        lines.push('\n');
        if matches!(
            rec.metrics.outcome,
            crate::sim::OutcomeKind::Error | crate::sim::OutcomeKind::Crash
        ) {
            unfinished.push(format!(
                "{}/{}-init{}: {}",
                it.config.label(),
                it.scenario,
                it.init,
                rec.metrics.cause.as_deref().unwrap_or("no cause")
            ));
            crashed += usize::from(rec.metrics.outcome == crate::sim::OutcomeKind::Crash);
        }
        records.push(rec);
    }
    let jsonl = out.join("episodes.jsonl");
    crate::fsutil::write_atomic(&jsonl, lines.as_bytes()).map_err(io(&jsonl))?;
    let summary = summarize(&records);
    let json = serde_json::to_string_pretty(&summary).expect("summary serializes");
    let sp = out.join("summary.json");
    crate::fsutil::write_atomic(&sp, json.as_bytes()).map_err(io(&sp))?;
    Ok(EvalReport {
        out: out.to_owned(),
        episodes: records.len(),
        ran: 0,
        ran_secs: 0.0,
        workers: 0,
        server: None,
        summary,
        unfinished,
        crashed,
    })
}

/// The table per configuration label and split (`id`, `ood`, `all`).
pub fn summarize(records: &[EpisodeRecord]) -> BTreeMap<String, BTreeMap<String, Summary>> {
    summarize_labelled(records.iter().map(|r| (r.config.label(), r)))
}

/// [`summarize`] under labels of the caller's (`report` names the folders it compares).
pub fn summarize_labelled<'a>(
    records: impl IntoIterator<Item = (String, &'a EpisodeRecord)>,
) -> BTreeMap<String, BTreeMap<String, Summary>> {
    let mut groups: BTreeMap<String, BTreeMap<String, Vec<EpisodeMetrics>>> = BTreeMap::new();
    for (label, r) in records {
        let g = groups.entry(label).or_default();
        g.entry(r.split.as_str().to_owned())
            .or_default()
            .push(r.metrics.clone());
        g.entry("all".to_owned())
            .or_default()
            .push(r.metrics.clone());
    }
    groups
        .into_iter()
        .map(|(label, by)| {
            (
                label,
                by.into_iter().map(|(k, v)| (k, Summary::of(&v))).collect(),
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_are_checked_and_split_the_items_one_in_n() {
        assert!("3/2".parse::<Shard>().is_err());
        assert!("1/0".parse::<Shard>().is_err());
        assert!("a/2".parse::<Shard>().is_err());
        assert_eq!("1/3".parse::<Shard>(), Ok(Shard { index: 1, count: 3 }));
    }

    #[test]
    fn split_all_is_the_fixed_500_and_the_extra_split_stands_apart() {
        let root = crate::scenario::project_root();
        let settings = |split: serde_json::Value| -> EvalSettings {
            serde_json::from_value(serde_json::json!({
                "split": split, "categories": [], "driver": "expert", "model": null,
                "model_sha256": null, "nfes": [10], "solvers": ["euler"], "vehicle": "kinematic",
                "dynamics": "models/dynamics", "shard": {"index": 0, "count": 1},
            }))
            .expect("settings")
        };
        let all = settings(serde_json::Value::Null)
            .scenarios(&root)
            .expect("all");
        assert_eq!(all.len(), 50);
        assert!(all.iter().all(|s| s.split.is_fixed()));
        let extra = settings("extra".into()).scenarios(&root).expect("extra");
        assert_eq!(extra.len(), 4);
        assert!(extra.iter().all(|s| s.category == Category::HighwayFast));
    }

    /// Every driver `run` offers evaluates under its own name, with one configuration, and
    /// builds into the driver it names (before, a driver eval missed ran as the expert).
    #[test]
    fn every_driver_but_the_model_is_one_configuration_under_its_own_name() {
        for (name, kind) in [("expert", DriverKind::Expert), ("lane", DriverKind::Lane)] {
            let settings: EvalSettings = serde_json::from_value(serde_json::json!({
                "split": null, "categories": [], "driver": name, "model": null,
                "model_sha256": null, "nfes": [1, 10], "solvers": ["euler"],
                "vehicle": "kinematic", "dynamics": "models/dynamics",
                "shard": {"index": 0, "count": 1},
            }))
            .expect("settings");
            let configs = settings.configs().expect("configs");
            assert_eq!(configs.len(), 1, "{name}");
            assert_eq!(configs[0].driver, kind);
            assert_eq!(configs[0].label(), name);
            let driver = build_driver(&settings, &configs[0], None).expect("driver");
            assert_eq!(driver.name(), name);
        }
    }
}
