//! `flowsim collect`: the expert on randomized initial conditions, in worker processes (libsumo
//! runs one simulation per process), successful episodes written to Parquet shards.
//!
//! Attempt k draws its scenario, route, spawn time, initial speed and traffic seed from
//! (seed, k) alone, and worker w of J runs attempts w, w + J, w + 2J, ... So the dataset, the
//! first N successful attempts in attempt order, does not depend on J or on interruptions.
//! Workers flush a shard every `shard_episodes` successes; a shard's footer records every attempt
//! it covers, failures included, so a restarted collection skips exactly the attempts on disk.
//! Workers stop (after flushing) when their stdin closes: when the coordinator asks, and when it
//! dies.
use std::collections::{BTreeMap, HashMap};
use std::io::Write;
use std::path::{Path, PathBuf};

use std::sync::atomic::{AtomicBool, Ordering};

use serde::{Deserialize, Serialize};

use super::curate::{Candidate, Curation, FrameBudget, curate_within};
use super::manifest::{CurationSummary, DatasetError, Manifest, Settings};
use super::shard::{self, Attempt, EpisodeMeta};
use super::{Episode, EpisodeInfo, Recorder, SCHEMA_VERSION};
use crate::planner::supervise::Supervised;
use crate::rng::SplitMix64;
use crate::runtime::Runtime;
use crate::scenario::{Category, InitialCondition, Scenario, StartDraw};
use crate::sim::OutcomeKind;
use crate::sim::runner::LoadedScenario;

/// A supervised collection's driver: the learned planner under the expert.
type Learner = Supervised<Box<dyn crate::sim::Driver>, crate::planner::Expert>;

#[derive(Debug, thiserror::Error)]
pub enum CollectError {
    #[error("{0}")]
    Settings(String),
    #[error(transparent)]
    Shard(#[from] shard::ShardError),
    #[error(transparent)]
    Dataset(#[from] DatasetError),
    #[error("{path}: {cause}")]
    Io { path: String, cause: String },
    #[error("worker {worker}: {cause}")]
    Worker { worker: usize, cause: String },
    #[error(
        "only {found} of {wanted} episodes succeeded in {attempts} attempts (the limit): see the outcomes in the shards' footers"
    )]
    Exhausted {
        found: usize,
        wanted: usize,
        attempts: u64,
    },
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> CollectError + '_ {
    move |e| CollectError::Io {
        path: path.display().to_string(),
        cause: e.to_string(),
    }
}

impl From<crate::pool::PoolError> for CollectError {
    fn from(e: crate::pool::PoolError) -> Self {
        CollectError::Worker {
            worker: e.worker,
            cause: e.cause,
        }
    }
}

impl Settings {
    fn path(out: &Path) -> PathBuf {
        out.join("collect.json")
    }

    /// The scenarios attempts draw from, by name.
    pub fn scenarios(&self, root: &Path) -> Result<Vec<Scenario>, CollectError> {
        let mut all: Vec<Scenario> = crate::scenario::list(root)
            .map_err(|e| CollectError::Settings(e.to_string()))?
            .into_iter()
            .filter(|s| {
                s.split == self.split
                    && (self.categories.is_empty() || self.categories.contains(&s.category))
            })
            .collect();
        all.sort_by(|a, b| a.name.cmp(&b.name));
        if all.is_empty() {
            return Err(CollectError::Settings(format!(
                "no {:?} scenarios in the categories {:?}",
                self.split, self.categories
            )));
        }
        Ok(all)
    }
}

/// One attempt's draw.
#[derive(Debug, Clone, PartialEq)]
pub struct Draw {
    pub scenario: usize,
    pub ic: InitialCondition,
    /// The initial speed is drawn as a share of the route's first speed limit.
    pub start: StartDraw,
    /// Seeds the lane-obstacle draw, which needs the scenario's map.
    pub obstacle_seed: u64,
}

/// Attempt `attempt`'s scenario and initial condition. Its traffic seed never equals one of the
/// scenario's fixed evaluation seeds.
pub fn draw(seed: u64, attempt: u64, scenarios: &[Scenario]) -> Draw {
    let mut rng =
        SplitMix64::new(seed ^ attempt.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let si = rng.below(scenarios.len());
    let s = &scenarios[si];
    let route = s.routes[rng.below(s.routes.len())].id.clone();
    let start = StartDraw::draw(&mut rng);
    let mut traffic_seed = rng.next_u64() >> 33;
    while s
        .initial_conditions
        .iter()
        .any(|ic| ic.seed == traffic_seed)
    {
        traffic_seed = rng.next_u64() >> 33;
    }
    let obstacle_seed = rng.next_u64();
    Draw {
        scenario: si,
        ic: InitialCondition {
            index: 0,
            seed: traffic_seed,
            route,
            spawn_time_secs: start.spawn_time_secs,
            initial_speed_mps: 0.0,
            obstacle: None,
        },
        start,
        obstacle_seed,
    }
}

impl Draw {
    /// The draw's obstacle in a lane of its route, if any: it needs the scenario's map.
    pub fn obstacle(&self, ls: &LoadedScenario) -> Option<crate::scenario::StaticObstacleSpec> {
        let route = ls.scenario.route(&self.ic.route)?;
        crate::scenario::draw_lane_obstacle(
            &mut SplitMix64::new(self.obstacle_seed),
            &ls.map,
            ls.scenario.category,
            &route.edges,
        )
    }
}

/// One JSON line on a worker's stdout.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum WorkerLine {
    /// Before an attempt runs: should SUMO kill this process, the coordinator knows which
    /// attempt it was.
    Starting { attempt: u64, scenario: String },
    /// After the attempt ended (written with its shard later): a death after it is no crash of
    /// that attempt.
    Finished { attempt: u64 },
    /// After each shard the worker writes.
    Shard(WorkerReport),
}

/// What a worker reports after each shard it writes.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct WorkerReport {
    pub worker: usize,
    pub shard: PathBuf,
    pub attempts: u64,
    pub episodes: u64,
    /// Frames recorded (successful episodes only).
    pub frames: u64,
    /// Steps simulated, failed attempts included.
    pub steps: u64,
    /// Worker wall time spent on this shard's attempts.
    pub wall_secs: f64,
    pub peak_rss_mib: f64,
}

/// Every attempt on disk, by attempt index: its record and its shard.
pub fn scan(out: &Path) -> Result<BTreeMap<u64, (Attempt, PathBuf)>, CollectError> {
    let dir = out.join("shards");
    let mut map = BTreeMap::new();
    let Ok(rd) = std::fs::read_dir(&dir) else {
        return Ok(map);
    };
    let mut paths: Vec<PathBuf> = rd
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "parquet"))
        .collect();
    paths.sort();
    for p in paths {
        for a in shard::footer(&p)?.attempts {
            if let Some((_, other)) = map.insert(a.attempt, (a, p.clone())) {
                return Err(CollectError::Settings(format!(
                    "attempt recorded twice: in {} and {}",
                    other.display(),
                    p.display()
                )));
            }
        }
    }
    Ok(map)
}

/// Removes temporary files a killed writer left behind, and the records of crashed attempts,
/// so that a rerun plays them again.
fn clean_temporaries(out: &Path) {
    if let Ok(rd) = std::fs::read_dir(out.join("shards")) {
        for e in rd.flatten() {
            let p = e.path();
            let crashed = p
                .file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with(CRASH_SHARD_PREFIX));
            if crashed || p.extension().is_none_or(|x| x != "parquet") {
                let _ = std::fs::remove_file(p);
            }
        }
    }
}

/// The first `n` successful attempts, if every attempt before the n-th success is on disk.
pub fn selection(done: &BTreeMap<u64, (Attempt, PathBuf)>, n: usize) -> Option<Vec<u64>> {
    let mut out = Vec::new();
    for (expect, (k, (a, _))) in done.iter().enumerate() {
        if *k != expect as u64 {
            return None;
        }
        if a.outcome == OutcomeKind::Success {
            out.push(*k);
            if out.len() == n {
                return Some(out);
            }
        }
    }
    if n == 0 { Some(out) } else { None }
}

/// The most attempts a collection of `n` episodes makes before it gives up.
pub fn max_attempts(n: usize) -> u64 {
    (n as u64) * 5 + 20
}

/// Which worker a process is, of how many, collecting how many episodes in all.
#[derive(Debug, Clone, Copy)]
pub struct WorkerRole {
    pub index: usize,
    pub jobs: usize,
    pub episodes: usize,
}

/// The attempts a worker has played since its last shard.
struct Unflushed {
    eps: Vec<Episode>,
    atts: Vec<Attempt>,
    steps: u64,
    started: std::time::Instant,
}

impl Unflushed {
    fn new() -> Self {
        Self {
            eps: Vec::new(),
            atts: Vec::new(),
            steps: 0,
            started: std::time::Instant::now(),
        }
    }

    /// Writes them as one shard named by the first attempt; `None` when there are none.
    fn flush(&mut self, out: &Path, worker: usize) -> Result<Option<WorkerReport>, CollectError> {
        let Some(first) = self.atts.first() else {
            return Ok(None);
        };
        let path = out
            .join("shards")
            .join(format!("shard-{:08}.parquet", first.attempt));
        shard::write(&path, &self.eps, &self.atts)?;
        let r = WorkerReport {
            worker,
            shard: path,
            attempts: self.atts.len() as u64,
            episodes: self.eps.len() as u64,
            frames: self.eps.iter().map(|e| e.frames.len() as u64).sum(),
            steps: self.steps,
            wall_secs: self.started.elapsed().as_secs_f64(),
            peak_rss_mib: crate::runtime::peak_rss_mib(),
        };
        *self = Self::new();
        Ok(Some(r))
    }
}

fn read_settings(out: &Path) -> Result<Settings, CollectError> {
    let path = Settings::path(out);
    serde_json::from_str(&std::fs::read_to_string(&path).map_err(io_err(&path))?)
        .map_err(|e| CollectError::Settings(format!("{}: {e}", path.display())))
}

/// The learner of a supervised collection, loaded once per worker (`begin_episode` resets it
/// for each attempt); `None` for an expert's collection.
fn supervised_driver(settings: &Settings) -> Result<Option<Learner>, CollectError> {
    let Some(s) = &settings.supervision else {
        return Ok(None);
    };
    let learner = crate::planner::DriverSpec::Model(crate::planner::ModelSpec {
        dir: s.model.clone(),
        device: tch::Device::Cpu,
        solver: crate::model::Solver::Euler,
        nfe: s.nfe,
        bf16: false,
        inference: s.inference,
        server: None,
    })
    .build(None)
    .map_err(|e| CollectError::Settings(e.to_string()))?;
    Ok(Some(Supervised::new(
        learner,
        crate::planner::Expert::default(),
        s.takeover,
    )))
}

/// One attempt played: its record, its episode when it succeeded, and the steps it ran.
fn play_attempt(
    rt: &Runtime,
    ls: &LoadedScenario,
    d: &Draw,
    k: u64,
    settings: &Settings,
    mut supervised: Option<&mut Learner>,
    vehicle: &mut dyn crate::vehicle::VehicleModel,
) -> (Attempt, Option<Episode>, u64) {
    let mut recorder = Recorder::default();
    let mut steps = 0;
    let (outcome, route_edges, route_lanes, ic) = match ls.route(&d.ic.route) {
        Ok(route) => {
            let ic = InitialCondition {
                initial_speed_mps: d.start.initial_speed_mps(route.speed_limit_at(0.0)),
                obstacle: d.obstacle(ls),
                ..d.ic.clone()
            };
            let mut owned: Box<dyn crate::sim::Driver>;
            let driver: &mut dyn crate::sim::Driver = match (settings.exploration, &mut supervised)
            {
                (_, Some(s)) => &mut **s,
                (Some(e), None) => {
                    owned = Box::new(crate::planner::explore::Exploring::new(
                        crate::planner::Expert::default(),
                        e,
                        d.obstacle_seed ^ 0xE5_97_10_8E,
                    ));
                    owned.as_mut()
                }
                (None, None) => {
                    owned = Box::new(crate::planner::Expert::default());
                    owned.as_mut()
                }
            };
            let summary = ls.run_ic(rt, &ic, &route, driver, vehicle, &mut [&mut recorder]);
            steps = summary.as_ref().map_or(0, |s| s.steps);
            let outcome = summary.map_or(OutcomeKind::Error, |s| s.outcome.kind());
            let lanes = route.lanes.lanes.iter();
            (
                outcome,
                route.edges.clone(),
                lanes.map(|l| ls.map.lane(*l).sumo_id.clone()).collect(),
                ic,
            )
        }
        Err(_) => (OutcomeKind::Error, Vec::new(), Vec::new(), d.ic.clone()),
    };
    let success = outcome == OutcomeKind::Success;
    let attempt = Attempt {
        attempt: k,
        scenario: ls.scenario.name.clone(),
        outcome,
        frames: if success {
            recorder.frames.len() as u64
        } else {
            0
        },
        takeovers: supervised.map(|s| s.tally().clone()),
    };
    let episode = success.then(|| Episode {
        info: EpisodeInfo {
            attempt: k,
            scenario: ls.scenario.name.clone(),
            category: ls.scenario.category,
            route: ic.route.clone(),
            route_edges,
            route_lanes,
            traffic_seed: ic.seed,
            spawn_time_secs: ic.spawn_time_secs,
            initial_speed_mps: ic.initial_speed_mps,
            obstacle: ic.obstacle.clone(),
        },
        frames: std::mem::take(&mut recorder.frames),
    });
    (attempt, episode, steps)
}

/// One worker: runs its share of the attempts not yet on disk until told to stop or out of
/// attempts, writing a shard every `shard_episodes` successes. Reports go to `report`.
pub fn worker(
    rt: &Runtime,
    root: &Path,
    out: &Path,
    role: WorkerRole,
    stop: &AtomicBool,
    report: &mut dyn Write,
) -> Result<(), CollectError> {
    let WorkerRole {
        index: worker,
        jobs,
        episodes,
    } = role;
    let settings = read_settings(out)?;
    let scenarios = settings.scenarios(root)?;
    let done = scan(out)?;
    let mut vehicle = crate::vehicle::by_kind(settings.vehicle, &settings.dynamics)
        .map_err(|e| CollectError::Settings(e.to_string()))?;
    let mut supervised = supervised_driver(&settings)?;
    let mut loaded: HashMap<usize, LoadedScenario> = HashMap::new();
    let mut pending = Unflushed::new();
    let mut k = worker as u64;
    while k < max_attempts(episodes) && !stop.load(Ordering::SeqCst) {
        if !done.contains_key(&k) {
            let d = draw(settings.seed, k, &scenarios);
            if let std::collections::hash_map::Entry::Vacant(v) = loaded.entry(d.scenario) {
                v.insert(
                    LoadedScenario::load(root, scenarios[d.scenario].clone())
                        .map_err(|e| CollectError::Settings(e.to_string()))?,
                );
            }
            let ls = &loaded[&d.scenario];
            let starting = WorkerLine::Starting {
                attempt: k,
                scenario: ls.scenario.name.clone(),
            };
            if !say(report, &starting) {
                return Ok(());
            }
            let (attempt, episode, steps) = play_attempt(
                rt,
                ls,
                &d,
                k,
                &settings,
                supervised.as_mut(),
                vehicle.as_mut(),
            );
            pending.steps += steps;
            pending.atts.push(attempt);
            if !say(report, &WorkerLine::Finished { attempt: k }) {
                return Ok(());
            }
            pending.eps.extend(episode);
            if pending.eps.len() >= settings.shard_episodes
                || pending.atts.len() >= 4 * settings.shard_episodes
            {
                let r = pending.flush(out, worker)?;
                if r.is_some_and(|r| !say(report, &WorkerLine::Shard(r))) {
                    return Ok(());
                }
            }
        }
        k += jobs as u64;
    }
    if let Some(r) = pending.flush(out, worker)? {
        say(report, &WorkerLine::Shard(r));
    }
    Ok(())
}

/// Writes one line to the coordinator; false when it is gone (a closed pipe), which stops the
/// worker.
fn say(report: &mut dyn Write, line: &WorkerLine) -> bool {
    let text = serde_json::to_string(line).expect("report serializes");
    writeln!(report, "{text}")
        .and_then(|_| report.flush())
        .is_ok()
}

/// Progress as the coordinator sees it.
#[derive(Debug, Clone, Default)]
pub struct Progress {
    /// Successful episodes on disk, of the `target_episodes` this round asks for.
    pub episodes: usize,
    pub target_episodes: usize,
    pub attempts: u64,
    pub frames: u64,
    /// Recorded frames per second of worker wall time, over the reports of this run.
    pub frames_per_sec_per_worker: f64,
    pub steps_per_sec_per_worker: f64,
    pub peak_rss_mib: f64,
    /// The attempts whose worker SUMO killed in this run, each with where it crashed and its
    /// bundle. They count as failed attempts; a rerun plays them again.
    pub crashes: Vec<String>,
}

/// How big a collection is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// The first N successful attempts, all of them curated.
    Episodes(usize),
    /// The first successful attempts whose curation, within a [`FrameBudget`] of `frames` with
    /// `roundabout_share` of them from roundabouts, fills both budgets: a training set of about
    /// `frames` curated frames in the paper's urban/roundabout mix.
    Frames { frames: u64, roundabout_share: f64 },
}

/// The whole collection: starts (or resumes) `jobs` workers until the first successful attempts
/// that `target` asks for are on disk, then curates and writes the manifest.
pub fn collect(
    root: &Path,
    out: &Path,
    settings: &Settings,
    target: Target,
    jobs: usize,
    exe: &Path,
    on_progress: &mut dyn FnMut(&Progress),
) -> Result<(Manifest, Progress), CollectError> {
    if let Target::Frames {
        frames,
        roundabout_share,
    } = target
    {
        if frames == 0 {
            return Err(CollectError::Settings(
                "--frames 0: nothing to collect".into(),
            ));
        }
        if !(0.0..=1.0).contains(&roundabout_share) {
            return Err(CollectError::Settings(format!(
                "--roundabout-share {roundabout_share} is not a share in [0, 1]"
            )));
        }
        let scenarios = settings.scenarios(root)?;
        let round = scenarios.iter().any(|s| s.category == Category::Roundabout);
        let urban = scenarios.iter().any(|s| s.category != Category::Roundabout);
        if (roundabout_share > 0.0 && !round) || (roundabout_share < 1.0 && !urban) {
            return Err(CollectError::Settings(format!(
                "a roundabout share of {roundabout_share} cannot be met from the categories {:?}",
                settings.categories
            )));
        }
    }
    // One coordinator per folder; the settings check and the collection run under its lock.
    let _lock = crate::fsutil::FolderLock::acquire(out)
        .map_err(|e| CollectError::Settings(e.to_string()))?;
    prepare(root, out, settings)?;
    let mut done = scan(out)?;
    let mut progress = Progress::default();
    match target {
        Target::Episodes(episodes) => {
            run_until(
                out,
                episodes,
                jobs,
                exe,
                &mut done,
                &mut progress,
                on_progress,
            )?;
            let selected = selected(&done, episodes)?;
            let (metas, list) = candidates(&done, &selected, out)?;
            let (curation, _) = curate_candidates(&list, None);
            let manifest = finalize(out, settings, &done, &selected, metas, curation, None)?;
            Ok((manifest, progress))
        }
        Target::Frames {
            frames,
            roundabout_share,
        } => {
            let budget = FrameBudget::new(frames, roundabout_share);
            // Rounds of more episodes until the curation of the first k fills both budgets.
            // k depends on the data alone, so the dataset does not depend on jobs or restarts.
            let mut k = (frames / 600).max(10) as usize;
            loop {
                run_until(out, k, jobs, exe, &mut done, &mut progress, on_progress)?;
                let sel = selected(&done, k)?;
                let (metas, list) = candidates(&done, &sel, out)?;
                let (curation, kept) = curate_candidates(&list, Some(budget));
                if kept[0] >= budget.frames[0] && kept[1] >= budget.frames[1] {
                    let manifest =
                        finalize(out, settings, &done, &sel, metas, curation, Some(budget))?;
                    return Ok((manifest, progress));
                }
                // Grow by the worse-filled budget's shortfall, with a margin.
                let fill = (0..2)
                    .filter(|g| budget.frames[*g] > 0)
                    .map(|g| kept[g] as f64 / budget.frames[g] as f64)
                    .fold(f64::INFINITY, f64::min)
                    .max(0.05);
                k = ((k as f64 * 1.15 / fill).ceil() as usize).max(k + 10);
            }
        }
    }
}

/// The first `episodes` successful attempts, or why there are not that many.
fn selected(
    done: &BTreeMap<u64, (Attempt, PathBuf)>,
    episodes: usize,
) -> Result<Vec<u64>, CollectError> {
    selection(done, episodes).ok_or_else(|| CollectError::Exhausted {
        found: done
            .values()
            .filter(|(a, _)| a.outcome == OutcomeKind::Success)
            .count(),
        wanted: episodes,
        attempts: done.len() as u64,
    })
}

/// Writes the settings on a first start; on a restart, checks that they are the same.
fn prepare(root: &Path, out: &Path, settings: &Settings) -> Result<(), CollectError> {
    let shards = out.join("shards");
    std::fs::create_dir_all(&shards).map_err(io_err(&shards))?;
    let sp = Settings::path(out);
    match std::fs::read_to_string(&sp) {
        Ok(text) => {
            let old: Settings = serde_json::from_str(&text)
                .map_err(|e| CollectError::Settings(format!("{}: {e}", sp.display())))?;
            if old.build != settings.build {
                let then = match old.build.as_str() {
                    "" => "a build that did not record itself".to_owned(),
                    b => format!("flowsim {b}"),
                };
                return Err(CollectError::Settings(format!(
                    "{} was collected by {then}, this is flowsim {}: resume it with that build (tools/flowsim runs one with FLOWSIM_BIN=PATH), or use a new --out",
                    out.display(),
                    settings.build
                )));
            }
            if &old != settings {
                return Err(CollectError::Settings(format!(
                    "{} was collected with other settings ({}); use the same options or a new --out",
                    out.display(),
                    text.trim()
                )));
            }
        }
        Err(_) => crate::fsutil::write_atomic(
            &sp,
            serde_json::to_string_pretty(settings)
                .expect("settings serialize")
                .as_bytes(),
        )
        .map_err(io_err(&sp))?,
    }
    settings.scenarios(root)?;
    clean_temporaries(out);
    Ok(())
}

/// Runs `jobs` workers until the first `episodes` successful attempts are on disk (or the
/// attempts run out), keeping `done` and `progress` current.
fn run_until(
    out: &Path,
    episodes: usize,
    jobs: usize,
    exe: &Path,
    done: &mut BTreeMap<u64, (Attempt, PathBuf)>,
    progress: &mut Progress,
    on_progress: &mut dyn FnMut(&Progress),
) -> Result<(), CollectError> {
    let count = |done: &BTreeMap<u64, (Attempt, PathBuf)>| {
        done.values()
            .filter(|(a, _)| a.outcome == OutcomeKind::Success)
            .count()
            .min(episodes)
    };
    progress.target_episodes = episodes;
    progress.episodes = count(done);
    progress.attempts = done.len() as u64;
    on_progress(progress);
    if selection(done, episodes).is_none() {
        let mut pool: crate::pool::Pool<WorkerLine> = crate::pool::Pool::spawn(exe, jobs, |w| {
            crate::pool::worker_args(
                "collect",
                w,
                jobs,
                out,
                &["--episodes".to_owned(), episodes.to_string()],
            )
        })?;
        let (mut frames, mut steps, mut wall) = (0u64, 0u64, 0f64);
        // Shared by both callbacks: the attempt each worker runs now, and the collection's state.
        let running = std::cell::RefCell::new(vec![None::<(u64, String)>; jobs]);
        let state = std::cell::RefCell::new((&mut *done, &mut *progress, &mut *on_progress));
        pool.drive_surviving(
            |worker, line: WorkerLine| -> Result<bool, CollectError> {
                let r = match line {
                    WorkerLine::Starting { attempt, scenario } => {
                        running.borrow_mut()[worker] = Some((attempt, scenario));
                        return Ok(false);
                    }
                    WorkerLine::Finished { attempt } => {
                        let mut r = running.borrow_mut();
                        if r[worker].as_ref().is_some_and(|(a, _)| *a == attempt) {
                            r[worker] = None;
                        }
                        return Ok(false);
                    }
                    WorkerLine::Shard(r) => r,
                };
                let (done, progress, on_progress) = &mut *state.borrow_mut();
                for a in shard::footer(&r.shard)?.attempts {
                    done.insert(a.attempt, (a, r.shard.clone()));
                }
                frames += r.frames;
                steps += r.steps;
                wall += r.wall_secs;
                progress.episodes = count(done);
                progress.attempts = done.len() as u64;
                progress.frames += r.frames;
                progress.frames_per_sec_per_worker = frames as f64 / wall.max(1e-9);
                progress.steps_per_sec_per_worker = steps as f64 / wall.max(1e-9);
                progress.peak_rss_mib = progress.peak_rss_mib.max(r.peak_rss_mib);
                on_progress(progress);
                // Closing stdin asks the workers to flush and stop.
                Ok(selection(done, episodes).is_some())
            },
            |worker, signal| {
                let Some((attempt, scenario)) = running.borrow_mut()[worker].take() else {
                    return Ok(crate::pool::AfterCrash::Fail);
                };
                let (done, progress, on_progress) = &mut *state.borrow_mut();
                if done.contains_key(&attempt) {
                    // On disk already: the process died after it, outside any attempt.
                    return Ok(crate::pool::AfterCrash::Fail);
                }
                let cause = record_crash(out, worker, attempt, &scenario, signal, done)?;
                progress
                    .crashes
                    .push(format!("attempt {attempt} ({scenario}): {cause}"));
                progress.attempts = done.len() as u64;
                on_progress(progress);
                // The fresh worker skips what is on disk (the crash among it) and runs again
                // what the dead one held unwritten.
                Ok(crate::pool::AfterCrash::Respawn(crate::pool::worker_args(
                    "collect",
                    worker,
                    jobs,
                    out,
                    &["--episodes".to_owned(), episodes.to_string()],
                )))
            },
        )?;
        drop(pool);
        *done = scan(out)?;
    }
    crate::traffic::crash::remove_worker_scratch(out).map_err(io_err(&out.join(".scratch")))?;
    Ok(())
}

/// Records `attempt`, whose worker died by `signal`, as a crashed attempt: a shard of its own
/// (`crash-K.parquet`, with no frames) and its crash bundle in `crashes/`. Returns the cause.
fn record_crash(
    out: &Path,
    worker: usize,
    attempt: u64,
    scenario: &str,
    signal: i32,
    done: &mut BTreeMap<u64, (Attempt, PathBuf)>,
) -> Result<String, CollectError> {
    let dest = out
        .join("crashes")
        .join(format!("attempt-{attempt:08}-{scenario}"));
    let cause = crate::traffic::crash::bundle_cause(
        &crate::traffic::crash::worker_scratch_dir(out, worker),
        &dest,
        signal,
    );
    let a = Attempt {
        attempt,
        scenario: scenario.to_owned(),
        outcome: OutcomeKind::Crash,
        frames: 0,
        takeovers: None,
    };
    let path = crash_shard(out, attempt);
    shard::write(&path, &[], std::slice::from_ref(&a))?;
    done.insert(attempt, (a, path));
    Ok(cause)
}

/// The shard that records a crashed attempt.
fn crash_shard(out: &Path, attempt: u64) -> PathBuf {
    out.join("shards")
        .join(format!("{CRASH_SHARD_PREFIX}{attempt:08}.parquet"))
}

const CRASH_SHARD_PREFIX: &str = "crash-";

/// Rewrites the shards that hold attempts past `last` (workers run ahead of the selection)
/// without them, so the shards hold exactly the dataset. Each rewrite is atomic; dropped attempts
/// are simply run again if a later collection asks for more episodes.
fn trim(done: &BTreeMap<u64, (Attempt, PathBuf)>, last: u64) -> Result<(), CollectError> {
    let shards: std::collections::BTreeSet<&PathBuf> =
        done.range(last + 1..).map(|(_, (_, p))| p).collect();
    for p in shards {
        let attempts: Vec<Attempt> = shard::footer(p)?
            .attempts
            .into_iter()
            .filter(|a| a.attempt <= last)
            .collect();
        if attempts.is_empty() {
            std::fs::remove_file(p).map_err(io_err(p))?;
            continue;
        }
        let episodes: Vec<Episode> = shard::read_episodes(p)?
            .into_iter()
            .filter(|e| e.info.attempt <= last)
            .collect();
        shard::write(p, &episodes, &attempts)?;
    }
    Ok(())
}

/// A selected episode's id, group (0 urban, 1 roundabout) and (a, kappa) per frame.
type OwnedCandidate = (u64, usize, Vec<(f64, f64)>);

/// The selection's episodes with their shards, and their candidates for curation.
type Candidates = (BTreeMap<u64, (EpisodeMeta, String)>, Vec<OwnedCandidate>);

fn candidates(
    done: &BTreeMap<u64, (Attempt, PathBuf)>,
    selected: &[u64],
    out: &Path,
) -> Result<Candidates, CollectError> {
    // Episode records and controls from the shards that hold the selection.
    let mut by_shard: BTreeMap<PathBuf, Vec<u64>> = BTreeMap::new();
    for k in selected {
        by_shard.entry(done[k].1.clone()).or_default().push(*k);
    }
    let mut metas: BTreeMap<u64, (EpisodeMeta, String)> = BTreeMap::new();
    let mut controls: BTreeMap<u64, Vec<(f64, f64)>> = BTreeMap::new();
    for (path, ks) in &by_shard {
        let rel = path.strip_prefix(out).unwrap_or(path).display().to_string();
        for m in shard::footer(path)?
            .episodes
            .into_iter()
            .filter(|m| ks.contains(&m.info.attempt))
        {
            metas.insert(m.info.attempt, (m, rel.clone()));
        }
        for f in shard::read_controls(path)? {
            if ks.contains(&f.episode) {
                controls
                    .entry(f.episode)
                    .or_default()
                    .push((f.accel_mps2, f.kappa_per_m));
            }
        }
    }
    let list = selected
        .iter()
        .map(|k| {
            let group = metas.get(k).map_or(0, |(m, _)| {
                usize::from(m.info.category == Category::Roundabout)
            });
            (*k, group, controls.remove(k).unwrap_or_default())
        })
        .collect();
    Ok((metas, list))
}

/// The curation of the candidates and its kept frames per group.
fn curate_candidates(list: &[OwnedCandidate], budget: Option<FrameBudget>) -> (Curation, [u64; 2]) {
    let view: Vec<Candidate<'_>> = list
        .iter()
        .map(|(k, g, c)| (*k, *g, c.as_slice()))
        .collect();
    curate_within(&view, budget)
}

fn finalize(
    out: &Path,
    settings: &Settings,
    done: &BTreeMap<u64, (Attempt, PathBuf)>,
    selected: &[u64],
    mut metas: BTreeMap<u64, (EpisodeMeta, String)>,
    c: Curation,
    budget: Option<FrameBudget>,
) -> Result<Manifest, CollectError> {
    // The candidates were read before the trim: it drops only attempts past the selection.
    let last = selected.last().copied().unwrap_or(0);
    trim(done, last)?;
    let mut outcomes = BTreeMap::new();
    let mut takeovers: Option<crate::planner::supervise::TakeoverTally> = None;
    for (a, _) in done.range(..=last).map(|(_, v)| v) {
        *outcomes.entry(a.outcome).or_insert(0) += 1;
        if let Some(t) = &a.takeovers {
            takeovers.get_or_insert_with(Default::default).add(t);
        }
    }
    let budget_rule = budget.map_or(String::new(), |b| {
        format!(
            "; and only while its group's kept frames are below the budget ({} urban, {} roundabout)",
            b.frames[0], b.frames[1]
        )
    });
    let manifest = Manifest {
        schema_version: SCHEMA_VERSION,
        settings: settings.clone(),
        attempts: done.range(..=last).count() as u64,
        outcomes,
        takeovers,
        frames: c.before.total(),
        episodes: selected.iter().filter_map(|k| metas.remove(k)).collect(),
        curation: CurationSummary {
            rule: format!(
                "visit episodes in attempt order; keep one when >= {:.0}% of its frames fall in (a, kappa) bins holding fewer than cap = ceil({} * frames / occupied bins) kept frames{budget_rule}",
                100.0 * super::curate::MIN_NOVEL_SHARE,
                super::curate::CAP_FACTOR
            ),
            cap_frames: c.cap_frames,
            kept_frames: c.after.total(),
            kept: c.kept,
            before: c.before.counts,
            after: c.after.counts,
        },
    };
    let p = Manifest::path(out);
    crate::fsutil::write_atomic(
        &p,
        serde_json::to_string_pretty(&manifest)
            .expect("manifest serializes")
            .as_bytes(),
    )
    .map_err(io_err(&p))?;
    Ok(manifest)
}

/// The worker process's entry: stops when stdin closes.
pub fn worker_main(
    rt: &Runtime,
    root: &Path,
    out: &Path,
    role: WorkerRole,
) -> Result<(), CollectError> {
    crate::traffic::crash::set_scratch_dir(&crate::traffic::crash::worker_scratch_dir(
        out, role.index,
    ));
    let stop = crate::pool::stop_on_stdin_close();
    let mut stdout = std::io::stdout();
    worker(rt, root, out, role, &stop, &mut stdout)
}
