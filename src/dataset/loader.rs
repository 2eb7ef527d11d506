//! The training data loader: the curated episodes of a dataset made by `collect`, rasterized on
//! the fly on worker threads.
//!
//! Each sample is one recorded frame: its raster is drawn from the frame's ego pose, agents and
//! lights over the static layers of the episode's scenario net and route (the same
//! [`StaticLayers`] and [`bev::render`](crate::bev::render) that the planner uses live, so that
//! train and serve see the same bytes), and its label is the next 64 executed controls
//! ([`super::label`]), normalized. Other agents are perturbed by [`Augment`] with a seed of the
//! step and the sample. Batch k's samples depend only on the seed and k, so resumed training
//! sees the same batches. Episodes whose attempt id hashes into 1 of `VAL_EVERY` are held out
//! for the validation loss.
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};

use tch::Tensor;

use super::manifest::Manifest;
use super::{Frame, shard};
use crate::bev::augment::Augment;
use crate::bev::{Bev, FrameInput, RasterSpec, StaticLayers};
use crate::map::Map;
use crate::model::ControlNorm;
use crate::model::train::{Batch, BatchSource};
use crate::protocol::HORIZON;
use crate::rng::SplitMix64;
use crate::vehicle::{Control, VehicleParams};

/// One episode in 50 goes to validation.
pub const VAL_EVERY: u64 = 50;
/// Validation batches in the validation loss.
pub const VAL_BATCHES: usize = 8;

#[derive(Debug, thiserror::Error)]
pub enum LoaderError {
    #[error("{0}")]
    Dataset(#[from] super::manifest::DatasetError),
    #[error(transparent)]
    Shard(#[from] shard::ShardError),
    #[error(transparent)]
    Map(#[from] crate::map::MapError),
    #[error("{dir}: {cause}", dir = dir.display())]
    Data { dir: PathBuf, cause: String },
}

/// One curated episode, with only what rendering and labels need.
#[derive(Debug)]
struct EpisodeData {
    layers: usize,
    category: crate::scenario::Category,
    frames: Vec<Frame>,
    actions: Vec<Control>,
}

/// Everything the workers share.
#[derive(Debug)]
struct Shared {
    episodes: Vec<EpisodeData>,
    layers: Vec<StaticLayers>,
    train: Vec<(u32, u32)>,
    /// With dataset shares: each dataset's run of `train` (they are contiguous) and the
    /// cumulative share up to it. Without, samples are uniform over all training frames.
    mix: Option<Vec<(std::ops::Range<usize>, f64)>>,
    /// For each [`Focus`] with a share: the positions in `train` of its frames, and the
    /// cumulative share of samples up to and including it.
    focus: Vec<(Focus, Vec<u32>, f64)>,
    val: Vec<(u32, u32)>,
    spec: RasterSpec,
    norm: ControlNorm,
    augment: Augment,
    seed: u64,
}

/// Raw bytes of one batch, before they become tensors.
#[derive(Debug)]
struct RawBatch {
    rasters: Vec<u8>,
    controls: Vec<f32>,
    n: usize,
}

impl Shared {
    /// Renders sample `(e, f)` into `bev`, augmented with `augment_seed` when given, and appends
    /// its normalized label to `controls`.
    fn sample(
        &self,
        (e, f): (u32, u32),
        augment_seed: Option<u64>,
        bev: &mut Bev,
        controls: &mut Vec<f32>,
    ) {
        let ep = &self.episodes[e as usize];
        let frame = &ep.frames[f as usize];
        let mut agents = frame.agents.clone();
        if let Some(seed) = augment_seed {
            self.augment.apply(&mut agents, seed);
        }
        render_frame(&self.layers[ep.layers], frame, &agents, bev);
        let label = super::label(&ep.actions, f as usize).expect("an episode has frames");
        for c in label {
            controls.extend(self.norm.normalize(c.accel_mps2, c.kappa_per_m));
        }
    }

    fn batch(&self, picks: &[((u32, u32), Option<u64>)]) -> RawBatch {
        let mut bev = Bev::new(self.spec);
        let mut rasters = Vec::with_capacity(picks.len() * bev.data.len());
        let mut controls = Vec::with_capacity(picks.len() * HORIZON * 2);
        for (idx, seed) in picks {
            self.sample(*idx, *seed, &mut bev, &mut controls);
            rasters.extend_from_slice(&bev.data);
        }
        RawBatch {
            rasters,
            controls,
            n: picks.len(),
        }
    }

    /// Batch `step`'s samples: uniform over the training frames, each with its augmentation seed.
    fn picks(&self, step: u64, batch: usize) -> Vec<((u32, u32), Option<u64>)> {
        let mut rng = SplitMix64::new(self.seed ^ step.wrapping_mul(0xD1B5_4A32_D192_ED03));
        (0..batch)
            .map(|_| {
                // One draw decides the focus, so that a run with only a leader share sees the
                // batches it saw before start shares existed.
                if !self.focus.is_empty() {
                    let u = rng.unit();
                    if let Some((_, frames, _)) = self.focus.iter().find(|(_, _, cum)| u < *cum) {
                        let i = frames[rng.below(frames.len())] as usize;
                        return (self.train[i], Some(rng.next_u64()));
                    }
                }
                let i = match &self.mix {
                    None => rng.below(self.train.len()),
                    Some(mix) => {
                        let u = rng.unit();
                        let (run, _) = mix
                            .iter()
                            .find(|(_, cum)| u < *cum)
                            .unwrap_or(&mix[mix.len() - 1]);
                        run.start + rng.below(run.len())
                    }
                };
                (self.train[i], Some(rng.next_u64()))
            })
            .collect()
    }
}

/// A kind of frame that training can draw more often than its share of the data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Focus {
    /// The ego closes on a leader ahead on its route ([`closes_on_leader`]).
    Leader,
    /// The ego starts from a standstill ([`starts_from_standstill`]).
    Start,
}

impl Focus {
    pub fn name(self) -> &'static str {
        match self {
            Focus::Leader => "close on a leader",
            Focus::Start => "start from a standstill",
        }
    }
}

/// The share of the samples drawn from each [`Focus`]'s frames; the rest are uniform (or in
/// the datasets' shares).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FocusShares {
    pub leader: f64,
    pub start: f64,
}

impl FocusShares {
    fn each(self) -> [(Focus, f64); 2] {
        [(Focus::Leader, self.leader), (Focus::Start, self.start)]
    }
}

/// Below this speed a frame can be a start from a standstill.
pub const START_BELOW_MPS: f64 = 0.5;
/// A start's label accelerates by more than this over its first second, on average.
pub const START_ACCEL_MPS2: f64 = 0.3;

/// Whether the ego of a frame at `speed_mps` with `label` (its next controls) pulls away from
/// a standstill: slower than [`START_BELOW_MPS`], with a mean acceleration above
/// [`START_ACCEL_MPS2`] over the label's first second. An expert that stops at a yield line or
/// a light waits there for most of its frames (about 88% of the stopped frames in an expert's
/// data), so a model that sees a standstill learns to stay in it, even with the way clear.
pub fn starts_from_standstill(speed_mps: f64, label: &[Control]) -> bool {
    let first_s = label.len().min(crate::protocol::STEP_HZ as usize);
    speed_mps < START_BELOW_MPS
        && first_s > 0
        && label[..first_s].iter().map(|c| c.accel_mps2).sum::<f64>() / first_s as f64
            > START_ACCEL_MPS2
}

/// Whether the ego closes on an agent ahead on its route, or waits close behind it: one whose
/// centre is on the route (`on_route`, the route channel's lanes), within 40 m ahead and heading
/// the same way (within 45 degrees), that is more than 1 m/s slower than the ego or nearer
/// (bumper to bumper) than 4 m plus a 1.5 s gap. These frames teach braking for traffic, and an
/// expert that brakes early makes few of them. Standing and crawling frames count too: a model
/// that learns to pull away from a standstill must also learn to stay behind a car standing
/// close ahead. The broken-down cars that the ego passes stand beside its route, so they do
/// not count.
pub fn closes_on_leader(frame: &Frame, on_route: impl Fn(crate::geom::Vec2) -> bool) -> bool {
    frame
        .agents
        .iter()
        .any(|a| is_closed_on(frame, a, &on_route))
}

/// Whether the ego of `frame` closes on `a` ([`closes_on_leader`]).
fn is_closed_on(
    frame: &Frame,
    a: &crate::traffic::Agent,
    on_route: &impl Fn(crate::geom::Vec2) -> bool,
) -> bool {
    const AHEAD_M: f64 = 40.0;
    let ego = frame.ego.pose();
    let speed = frame.ego.speed_mps;
    let p = ego.ego_from_world(a.center);
    let aligned = (a.heading_rad - ego.heading_rad).cos() > std::f64::consts::FRAC_1_SQRT_2;
    if !(p.x > 0.0 && p.x < AHEAD_M && aligned && on_route(a.center)) {
        return false;
    }
    let gap_m = p.x - 0.5 * (VehicleParams::mid_size_suv().length_m + a.length_m);
    speed - a.speed_mps > 1.0 || gap_m < 4.0 + 1.5 * speed
}

/// Whether frame `f` of `ep` is one of `kind`'s.
fn is_focus(kind: Focus, ep: &EpisodeData, layers: &StaticLayers, f: usize) -> bool {
    let frame = &ep.frames[f];
    match kind {
        Focus::Leader => closes_on_leader(frame, |p| layers.on_route(p)),
        Focus::Start => {
            let label = super::label(&ep.actions, f).expect("an episode has frames");
            starts_from_standstill(frame.ego.speed_mps, &label)
        }
    }
}

/// One frame that closes on a leader, for [`Loader::leader_ablations`].
#[derive(Debug)]
pub struct LeaderAblation {
    /// The frame's raster as recorded, and with the agents it closes on taken out.
    pub with_leader: Vec<u8>,
    pub without_leader: Vec<u8>,
    pub speed_mps: f64,
    /// The label's mean acceleration over its short term ([`crate::protocol::short_term_mean`]).
    pub label_accel_mps2: f64,
}

/// One row of [`LeaderReport`]: a frame's speed, and the short-term mean acceleration of its
/// label and of the model's plans with and without the leaders.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct LeaderRow {
    pub speed_mps: f64,
    pub label_accel_mps2: f64,
    pub with_leader_accel_mps2: f64,
    pub without_leader_accel_mps2: f64,
}

/// `model leaders`: does a model brake for the leaders that its demonstrator braked for?
#[derive(Debug, Clone, serde::Serialize)]
pub struct LeaderReport {
    pub frames: usize,
    pub label_accel_mps2: f64,
    pub with_leader_accel_mps2: f64,
    pub without_leader_accel_mps2: f64,
    pub rows: Vec<LeaderRow>,
}

impl LeaderReport {
    /// Plans each of `ablations` with and without its leaders (Euler, `nfe`, on the CPU).
    pub fn measure(
        model: &crate::model::FlowModel,
        ablations: &[LeaderAblation],
        nfe: usize,
    ) -> Result<Self, crate::model::ModelError> {
        let accel = |raster: &[u8]| -> Result<f64, crate::model::ModelError> {
            let plan = model.plan(raster, crate::model::Solver::Euler, nfe, tch::Device::Cpu)?;
            Ok(crate::protocol::short_term_mean(plan).0)
        };
        let rows = ablations
            .iter()
            .map(|ab| {
                Ok(LeaderRow {
                    speed_mps: ab.speed_mps,
                    label_accel_mps2: ab.label_accel_mps2,
                    with_leader_accel_mps2: accel(&ab.with_leader)?,
                    without_leader_accel_mps2: accel(&ab.without_leader)?,
                })
            })
            .collect::<Result<Vec<_>, crate::model::ModelError>>()?;
        let n = rows.len().max(1) as f64;
        let mean = |f: fn(&LeaderRow) -> f64| rows.iter().map(f).sum::<f64>() / n;
        Ok(Self {
            frames: rows.len(),
            label_accel_mps2: mean(|r| r.label_accel_mps2),
            with_leader_accel_mps2: mean(|r| r.with_leader_accel_mps2),
            without_leader_accel_mps2: mean(|r| r.without_leader_accel_mps2),
            rows,
        })
    }
}

/// The bins of [`SteeringReport`]: upper bounds of the label's short-term |curvature|, 1/m.
/// Straight driving, gentle bends, a roundabout's ring (radius 15-35 m) and tight turns.
pub const STEERING_BINS_PER_M: [f64; 4] = [0.01, 0.03, 0.06, f64::INFINITY];

fn steering_bin(kappa_per_m: f64) -> usize {
    STEERING_BINS_PER_M
        .iter()
        .position(|&hi| kappa_per_m.abs() < hi)
        .unwrap_or(STEERING_BINS_PER_M.len() - 1)
}

/// One recorded frame for [`SteeringReport`].
#[derive(Debug)]
pub struct SteeringFrame {
    pub raster: Vec<u8>,
    pub category: crate::scenario::Category,
    /// The label's mean curvature over its short term ([`crate::protocol::short_term_mean`]).
    pub label_kappa_per_m: f64,
}

/// One row of [`SteeringReport`]: the frames of one category (or all) in one curvature bin.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SteeringRow {
    /// A category's name, or "all".
    pub category: String,
    /// The bin's |curvature| range, 1/m.
    pub bin_per_m: (f64, f64),
    pub frames: usize,
    /// Mean |curvature| of the labels.
    pub label_abs_kappa_per_m: f64,
    /// Mean of the plans' curvature in the label's turn direction (sign(label) x plan): equal to
    /// the row above when the model turns as hard as its demonstrator, smaller when it
    /// under-steers.
    pub model_kappa_along_label_per_m: f64,
    /// Mean |plan - label| curvature.
    pub abs_error_per_m: f64,
}

/// `model steering`: does a model turn as hard as its demonstrator? Recorded frames binned by
/// how hard the label turns, each planned once: a model that under-steers where the road bends
/// drifts to the outside of a roundabout's ring at every step, and a few decimetres of drift
/// there cost the episode its DAC.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SteeringReport {
    pub frames: usize,
    pub rows: Vec<SteeringRow>,
}

impl SteeringReport {
    /// Plans each of `frames` once (Euler, `nfe`, on the CPU).
    pub fn measure(
        model: &crate::model::FlowModel,
        frames: &[SteeringFrame],
        nfe: usize,
    ) -> Result<Self, crate::model::ModelError> {
        let planned = frames
            .iter()
            .map(|f| {
                let plan = model.plan(
                    &f.raster,
                    crate::model::Solver::Euler,
                    nfe,
                    tch::Device::Cpu,
                )?;
                Ok((f, crate::protocol::short_term_mean(plan).1))
            })
            .collect::<Result<Vec<_>, crate::model::ModelError>>()?;
        let mut cats: Vec<_> = frames.iter().map(|f| f.category).collect();
        cats.sort_unstable();
        cats.dedup();
        let groups = cats.into_iter().map(Some).chain(std::iter::once(None));
        let mut rows = Vec::new();
        for cat in groups {
            for (b, &hi) in STEERING_BINS_PER_M.iter().enumerate() {
                let lo = if b == 0 {
                    0.0
                } else {
                    STEERING_BINS_PER_M[b - 1]
                };
                let cell: Vec<(f64, f64)> = planned
                    .iter()
                    .filter(|(f, _)| cat.is_none_or(|c| c == f.category))
                    .filter(|(f, _)| steering_bin(f.label_kappa_per_m) == b)
                    .map(|(f, k)| (f.label_kappa_per_m, *k))
                    .collect();
                if cell.is_empty() {
                    continue;
                }
                let n = cell.len() as f64;
                let mean = |g: &dyn Fn(f64, f64) -> f64| {
                    cell.iter().map(|&(l, k)| g(l, k)).sum::<f64>() / n
                };
                rows.push(SteeringRow {
                    category: cat.map_or("all", |c| c.as_str()).to_owned(),
                    bin_per_m: (lo, hi),
                    frames: cell.len(),
                    label_abs_kappa_per_m: mean(&|l, _| l.abs()),
                    model_kappa_along_label_per_m: mean(&|l, k| k * l.signum()),
                    abs_error_per_m: mean(&|l, k| (k - l).abs()),
                });
            }
        }
        Ok(Self {
            frames: planned.len(),
            rows,
        })
    }
}

/// The raster of a recorded frame with `agents` (the frame's own, or perturbed ones): what the
/// planner saw at that step.
pub fn render_frame(
    layers: &StaticLayers,
    frame: &Frame,
    agents: &[crate::traffic::Agent],
    out: &mut Bev,
) {
    let params = VehicleParams::mid_size_suv();
    crate::bev::render(
        layers,
        &FrameInput {
            ego: frame.ego.pose(),
            ego_speed_mps: frame.ego.speed_mps,
            ego_length_m: params.length_m,
            ego_width_m: params.width_m,
            agents,
            lights: &frame.lights,
        },
        out,
    );
}

/// A dataset ready to train on.
#[derive(Debug)]
pub struct Loader {
    dirs: Vec<PathBuf>,
    /// SHA-256 of what each dataset holds ([`fingerprint`]), in `--data` order.
    fingerprint: String,
    shared: Arc<Shared>,
    workers: usize,
    /// Started on the first training batch, from that step on.
    prefetch: Option<Prefetch>,
}

#[derive(Debug)]
struct Prefetch {
    next: u64,
    batch: usize,
    rx: Receiver<(u64, RawBatch)>,
    ahead: BTreeMap<u64, RawBatch>,
    stop: Arc<std::sync::atomic::AtomicBool>,
    handles: Vec<std::thread::JoinHandle<()>>,
}

impl Drop for Prefetch {
    fn drop(&mut self) {
        self.stop.store(true, std::sync::atomic::Ordering::SeqCst);
        // Unblock senders waiting on a full channel.
        while self.rx.try_recv().is_ok() {}
        for h in self.handles.drain(..) {
            while !h.is_finished() {
                while self.rx.try_recv().is_ok() {}
                std::thread::yield_now();
            }
            let _ = h.join();
        }
    }
}

/// What a [`Loader`] reads and how it samples: one or more `collect` folders, trained on as one
/// set, for rasters of `spec`.
#[derive(Debug, Clone)]
pub struct LoaderSpec {
    pub dirs: Vec<PathBuf>,
    /// Empty: training samples are uniform over all frames. Else one share per dataset: each
    /// dataset's share of the samples.
    pub shares: Vec<f64>,
    /// The share of the samples drawn from the frames of each [`Focus`].
    pub focus: FocusShares,
    /// The project root, where the scenarios' nets are.
    pub root: PathBuf,
    pub spec: RasterSpec,
    pub norm: ControlNorm,
    pub seed: u64,
    /// Rasterizing threads.
    pub workers: usize,
}

impl LoaderSpec {
    /// `dirs` read for the model of `config` (its raster and its control norm), uniform, seed 0,
    /// one worker.
    pub fn for_model(dirs: Vec<PathBuf>, root: &Path, config: &crate::model::ModelConfig) -> Self {
        Self {
            dirs,
            shares: Vec::new(),
            focus: FocusShares::default(),
            root: root.to_owned(),
            spec: crate::planner::flow::raster_spec_of(config),
            norm: config.norm,
            seed: 0,
            workers: 1,
        }
    }
}

/// The datasets' curated shards, each with its dataset's index, sorted within a dataset; the
/// attempts each dataset kept; and each dataset's fingerprint.
struct Listing {
    shards: Vec<(usize, String)>,
    kept: Vec<std::collections::BTreeSet<u64>>,
    fingerprints: Vec<String>,
}

fn read_manifests(dirs: &[PathBuf]) -> Result<Listing, LoaderError> {
    let mut l = Listing {
        shards: Vec::new(),
        kept: Vec::new(),
        fingerprints: Vec::new(),
    };
    for (di, dir) in dirs.iter().enumerate() {
        let manifest = Manifest::load(dir)?;
        l.fingerprints.push(fingerprint(&manifest));
        let kept: std::collections::BTreeSet<u64> =
            manifest.curation.kept.iter().copied().collect();
        let mut shards: Vec<String> = manifest
            .episodes
            .iter()
            .filter(|(e, _)| kept.contains(&e.info.attempt))
            .map(|(_, s)| s.clone())
            .collect();
        shards.sort();
        shards.dedup();
        l.shards.extend(shards.into_iter().map(|s| (di, s)));
        l.kept.push(kept);
    }
    Ok(l)
}

/// The static layers of each (scenario, route) the episodes drive, built once each.
struct LayerCache<'a> {
    root: &'a Path,
    spec: RasterSpec,
    maps: HashMap<String, Map>,
    keys: HashMap<(String, Vec<String>), usize>,
    layers: Vec<StaticLayers>,
}

impl LayerCache<'_> {
    /// The index in `layers` of the route of `info`, read in `dir`.
    fn index(&mut self, dir: &Path, info: &super::EpisodeInfo) -> Result<usize, LoaderError> {
        let key = (info.scenario.clone(), info.route_lanes.clone());
        if let Some(li) = self.keys.get(&key) {
            return Ok(*li);
        }
        let data = |cause: String| LoaderError::Data {
            dir: dir.to_owned(),
            cause,
        };
        if !self.maps.contains_key(&info.scenario) {
            let (sc, _) = crate::scenario::Scenario::resolve(&info.scenario)
                .map_err(|e| data(e.to_string()))?;
            self.maps
                .insert(info.scenario.clone(), Map::load(&sc.net_path(self.root))?);
        }
        let map = &self.maps[&info.scenario];
        let lanes = route_lanes(map, &info.route_lanes)
            .map_err(|cause| data(format!("episode {}: {cause}", info.attempt)))?;
        // One level per route: the nets flowsim collects on are flat, and a route that climbs
        // onto a bridge would need the level of every frame.
        let level = lanes
            .first()
            .map_or(0, |l| crate::map::level_at(map.lane(*l).elevation_at(0.0)));
        if let Some(l) = lanes.iter().find(|l| !map.lane(**l).z.on_level(level)) {
            return Err(data(format!(
                "episode {}: its route leaves level {level} at lane {} (a ramp to a bridge or tunnel); the loader draws one level per route",
                info.attempt,
                map.lane(*l).sumo_id
            )));
        }
        self.layers
            .push(StaticLayers::build(map, &lanes, self.spec, level));
        self.keys.insert(key, self.layers.len() - 1);
        Ok(self.layers.len() - 1)
    }
}

/// Every kept episode of the listed shards, keyed by (dataset, attempt) and sorted by it, and
/// the static layers they index.
type Episodes = Vec<((usize, u64), EpisodeData)>;

fn read_episodes(
    ls: &LoaderSpec,
    listing: &Listing,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(Episodes, Vec<StaticLayers>), LoaderError> {
    let mut cache = LayerCache {
        root: &ls.root,
        spec: ls.spec,
        maps: HashMap::new(),
        keys: HashMap::new(),
        layers: Vec::new(),
    };
    let mut episodes = Vec::new();
    let reach = ls.spec.extent_m() * std::f64::consts::FRAC_1_SQRT_2 + 20.0;
    let n = listing.shards.len();
    for (i, (di, s)) in listing.shards.iter().enumerate() {
        progress(i, n);
        let (dir, kept) = (&ls.dirs[*di], &listing.kept[*di]);
        for ep in shard::read_episodes(&dir.join(s))? {
            if !kept.contains(&ep.info.attempt) || ep.frames.is_empty() {
                continue;
            }
            let layers = cache.index(dir, &ep.info)?;
            let actions = ep.frames.iter().map(|f| f.action).collect();
            // Agents beyond the raster's corners never show: drop them (and their ids) to keep
            // the set in memory.
            let frames = ep
                .frames
                .into_iter()
                .map(|mut f| {
                    let at = f.ego.position();
                    f.agents.retain(|a| (a.center - at).norm() < reach);
                    for a in &mut f.agents {
                        a.id = String::new();
                    }
                    f
                })
                .collect();
            episodes.push((
                (*di, ep.info.attempt),
                EpisodeData {
                    layers,
                    category: ep.info.category,
                    frames,
                    actions,
                },
            ));
        }
    }
    progress(n, n);
    episodes.sort_by_key(|(a, _)| *a);
    Ok((episodes, cache.layers))
}

/// (episode, frame) of the training and the held-out frames, and each dataset's run of the
/// training frames (they are contiguous).
type HeldOut = (
    Vec<(u32, u32)>,
    Vec<(u32, u32)>,
    Vec<std::ops::Range<usize>>,
);

fn hold_out(episodes: &Episodes, datasets: usize) -> HeldOut {
    let (mut train, mut val) = (Vec::new(), Vec::new());
    let mut runs = vec![0..0; datasets];
    for (i, ((di, attempt), ep)) in episodes.iter().enumerate() {
        if runs[*di].is_empty() {
            runs[*di] = train.len()..train.len();
        }
        // The first dataset's split is the one it has alone; the others' attempts are mixed
        // with their position so that equal attempt numbers split independently.
        let key = attempt ^ (*di as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        let to = if SplitMix64::new(key ^ 0x05ee_d0f7_a1a1)
            .next_u64()
            .is_multiple_of(VAL_EVERY)
        {
            &mut val
        } else {
            &mut train
        };
        to.extend((0..ep.frames.len() as u32).map(|f| (i as u32, f)));
        runs[*di].end = train.len();
    }
    (train, val, runs)
}

/// The datasets' runs with their cumulative shares, `None` without shares.
type Mix = Option<Vec<(std::ops::Range<usize>, f64)>>;

fn dataset_mix(ls: &LoaderSpec, runs: &[std::ops::Range<usize>]) -> Result<Mix, LoaderError> {
    let shares = &ls.shares;
    if shares.is_empty() {
        return Ok(None);
    }
    if shares.len() != ls.dirs.len()
        || shares.iter().any(|w| !(w.is_finite() && *w >= 0.0))
        || shares.iter().sum::<f64>() <= 0.0
    {
        return Err(LoaderError::Data {
            dir: ls.dirs[0].to_owned(),
            cause: format!(
                "dataset shares {shares:?}: give one non-negative share per dataset ({}), not all 0",
                ls.dirs.len()
            ),
        });
    }
    let total: f64 = shares.iter().sum();
    let mut cum = 0.0;
    let mut mix = Vec::new();
    for (di, (run, w)) in runs.iter().zip(shares).enumerate() {
        if *w == 0.0 {
            continue;
        }
        if run.is_empty() {
            return Err(LoaderError::Data {
                dir: ls.dirs[di].clone(),
                cause: format!("share {w} but no curated training frames"),
            });
        }
        cum += w / total;
        mix.push((run.clone(), cum));
    }
    Ok(Some(mix))
}

/// For each [`Focus`] with a share, the positions in `train` of its frames and the cumulative
/// share up to it.
fn focus_sets(
    ls: &LoaderSpec,
    train: &[(u32, u32)],
    episodes: &Episodes,
    layers: &[StaticLayers],
) -> Result<Vec<(Focus, Vec<u32>, f64)>, LoaderError> {
    let mut focused = Vec::new();
    let mut cum = 0.0;
    for (kind, share) in ls.focus.each() {
        if share <= 0.0 {
            continue;
        }
        let frames: Vec<u32> = train
            .iter()
            .enumerate()
            .filter(|(_, (e, f))| {
                let ep = &episodes[*e as usize].1;
                is_focus(kind, ep, &layers[ep.layers], *f as usize)
            })
            .map(|(i, _)| i as u32)
            .collect();
        if frames.is_empty() {
            return Err(LoaderError::Data {
                dir: ls.dirs[0].to_owned(),
                cause: format!(
                    "a share {share} of frames that {} but no training frame does",
                    kind.name()
                ),
            });
        }
        cum += share;
        focused.push((kind, frames, cum));
    }
    if cum >= 1.0 {
        return Err(LoaderError::Data {
            dir: ls.dirs[0].to_owned(),
            cause: format!(
                "focus shares {:?} add up to {cum}: leave room for the rest",
                ls.focus
            ),
        });
    }
    Ok(focused)
}

impl Loader {
    /// Reads the curated episodes of the datasets of `ls`, in stages: the manifests, the
    /// episodes with their routes' static layers, the held-out split, the datasets' mix and
    /// the focus sets. `progress` gets (shards read, shards).
    pub fn open(
        ls: &LoaderSpec,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Self, LoaderError> {
        if ls.dirs.is_empty() {
            return Err(LoaderError::Data {
                dir: PathBuf::new(),
                cause: "no dataset folder given".to_owned(),
            });
        }
        let listing = read_manifests(&ls.dirs)?;
        let (episodes, layers) = read_episodes(ls, &listing, progress)?;
        let (train, mut val, runs) = hold_out(&episodes, ls.dirs.len());
        let mix = dataset_mix(ls, &runs)?;
        if train.is_empty() {
            return Err(LoaderError::Data {
                dir: ls.dirs[0].to_owned(),
                cause: "no curated frames to train on".to_owned(),
            });
        }
        let focus = focus_sets(ls, &train, &episodes, &layers)?;
        if val.is_empty() {
            // A tiny dataset: validate on its first episode rather than on nothing.
            val.extend((0..episodes[0].1.frames.len() as u32).map(|f| (0, f)));
        }
        Ok(Self {
            dirs: ls.dirs.clone(),
            fingerprint: listing.fingerprints.join(","),
            shared: Arc::new(Shared {
                episodes: episodes.into_iter().map(|(_, e)| e).collect(),
                layers,
                train,
                mix,
                focus,
                val,
                spec: ls.spec,
                norm: ls.norm,
                augment: Augment::default(),
                seed: ls.seed,
            }),
            workers: ls.workers.max(1),
            prefetch: None,
        })
    }

    /// Up to `max` frames that close on a leader, spread evenly over all of them (held-out and
    /// training episodes alike: an expert's held-out episodes hold few), each rendered with and
    /// without the agents it closes on: does a model brake for them?
    pub fn leader_ablations(&self, max: usize) -> Vec<LeaderAblation> {
        let s = &self.shared;
        let mut all: Vec<(u32, u32)> = s.val.iter().chain(&s.train).copied().collect();
        all.sort_unstable();
        let flagged: Vec<(u32, u32)> = all
            .into_iter()
            .filter(|(e, f)| {
                let ep = &s.episodes[*e as usize];
                is_focus(Focus::Leader, ep, &s.layers[ep.layers], *f as usize)
            })
            .collect();
        let stride = flagged.len().div_ceil(max.max(1)).max(1);
        let mut bev = Bev::new(s.spec);
        flagged
            .iter()
            .step_by(stride)
            .map(|(e, f)| {
                let ep = &s.episodes[*e as usize];
                let (layers, frame) = (&s.layers[ep.layers], &ep.frames[*f as usize]);
                render_frame(layers, frame, &frame.agents, &mut bev);
                let with_leader = bev.data.clone();
                let on_route = |p| layers.on_route(p);
                let others: Vec<_> = frame
                    .agents
                    .iter()
                    .filter(|a| !is_closed_on(frame, a, &on_route))
                    .cloned()
                    .collect();
                render_frame(layers, frame, &others, &mut bev);
                let label = super::label(&ep.actions, *f as usize).expect("an episode has frames");
                LeaderAblation {
                    with_leader,
                    without_leader: bev.data.clone(),
                    speed_mps: frame.ego.speed_mps,
                    label_accel_mps2: crate::protocol::short_term_mean(
                        label.iter().map(|c| (c.accel_mps2, c.kappa_per_m)),
                    )
                    .0,
                }
            })
            .collect()
    }

    /// Frames for [`SteeringReport`], held-out and training alike: up to `max / 4` of each
    /// curvature bin ([`STEERING_BINS_PER_M`]), spread evenly over the bin's frames in episode
    /// order.
    pub fn steering_frames(&self, max: usize) -> Vec<SteeringFrame> {
        let s = &self.shared;
        let mut all: Vec<(u32, u32)> = s.val.iter().chain(&s.train).copied().collect();
        all.sort_unstable();
        let label_kappa = |(e, f): (u32, u32)| {
            let ep = &s.episodes[e as usize];
            let label = super::label(&ep.actions, f as usize).expect("an episode has frames");
            crate::protocol::short_term_mean(label.iter().map(|c| (c.accel_mps2, c.kappa_per_m))).1
        };
        let per_bin = max.div_ceil(STEERING_BINS_PER_M.len()).max(1);
        let labelled: Vec<((u32, u32), f64)> =
            all.iter().map(|&ef| (ef, label_kappa(ef))).collect();
        let mut bev = Bev::new(s.spec);
        let mut out = Vec::new();
        for b in 0..STEERING_BINS_PER_M.len() {
            let in_bin: Vec<((u32, u32), f64)> = labelled
                .iter()
                .copied()
                .filter(|(_, k)| steering_bin(*k) == b)
                .collect();
            let stride = in_bin.len().div_ceil(per_bin).max(1);
            for &((e, f), k) in in_bin.iter().step_by(stride) {
                let ep = &s.episodes[e as usize];
                let frame = &ep.frames[f as usize];
                render_frame(&s.layers[ep.layers], frame, &frame.agents, &mut bev);
                out.push(SteeringFrame {
                    raster: bev.data.clone(),
                    category: ep.category,
                    label_kappa_per_m: k,
                });
            }
        }
        out
    }

    /// For each [`Focus`] with a share: how many training frames it holds.
    pub fn focus_frames(&self) -> Vec<(Focus, usize)> {
        self.shared
            .focus
            .iter()
            .map(|(kind, frames, _)| (*kind, frames.len()))
            .collect()
    }

    /// The raster of training frame `i` (episode order, then frame order) without augmentation,
    /// and its recorded frame: for the train/serve equality check.
    pub fn raster_of(&self, episode: usize, frame: usize) -> Option<Vec<u8>> {
        let s = &self.shared;
        let ep = s.episodes.get(episode)?;
        let f = ep.frames.get(frame)?;
        let mut bev = Bev::new(s.spec);
        render_frame(&s.layers[ep.layers], f, &f.agents, &mut bev);
        Some(bev.data)
    }

    fn start(&mut self, from: u64, batch: usize) {
        let (tx, rx): (SyncSender<(u64, RawBatch)>, _) = sync_channel(2 * self.workers);
        let stop = Arc::new(std::sync::atomic::AtomicBool::new(false));
        let handles = (0..self.workers)
            .map(|w| {
                let (tx, stop, shared) = (tx.clone(), stop.clone(), self.shared.clone());
                let workers = self.workers as u64;
                std::thread::spawn(move || {
                    let mut step = from + w as u64;
                    while !stop.load(std::sync::atomic::Ordering::SeqCst) {
                        let raw = shared.batch(&shared.picks(step, batch));
                        if tx.send((step, raw)).is_err() {
                            return;
                        }
                        step += workers;
                    }
                })
            })
            .collect();
        self.prefetch = Some(Prefetch {
            next: from,
            batch,
            rx,
            ahead: BTreeMap::new(),
            stop,
            handles,
        });
    }

    fn to_batch(&self, raw: RawBatch) -> Batch {
        let px = self.shared.spec.size_px as i64;
        Batch {
            raster_u8: Tensor::from_slice(&raw.rasters).view([raw.n as i64, 4, px, px]),
            controls: Tensor::from_slice(&raw.controls).view([raw.n as i64, HORIZON as i64, 2]),
        }
    }
}

/// The map's lanes for the recorded SUMO lane ids of a route.
fn route_lanes(map: &Map, ids: &[String]) -> Result<Vec<crate::map::LaneId>, String> {
    ids.iter()
        .map(|id| {
            map.lane_by_name(id)
                .ok_or_else(|| format!("route lane {id} is not in {}", map.path.display()))
        })
        .collect()
}

impl BatchSource for Loader {
    fn train_batch(&mut self, step: u64, batch: usize) -> Result<Batch, String> {
        let restart = self
            .prefetch
            .as_ref()
            .is_none_or(|p| p.next != step || p.batch != batch);
        if restart {
            self.prefetch = None;
            self.start(step, batch);
        }
        let p = self.prefetch.as_mut().expect("started");
        loop {
            if let Some(raw) = p.ahead.remove(&step) {
                p.next = step + 1;
                return Ok(self.to_batch(raw));
            }
            let (s, raw) =
                p.rx.recv()
                    .map_err(|_| "the loader's workers stopped".to_owned())?;
            p.ahead.insert(s, raw);
        }
    }

    fn validation(&mut self, batch: usize) -> Result<Vec<Batch>, String> {
        let s = self.shared.clone();
        let mut rng = SplitMix64::new(s.seed ^ 0x0a11_da7a);
        let n = (s.val.len() / batch).clamp(1, VAL_BATCHES);
        Ok((0..n)
            .map(|_| {
                let picks: Vec<_> = (0..batch)
                    .map(|_| (s.val[rng.below(s.val.len())], None))
                    .collect();
                self.to_batch(s.batch(&picks))
            })
            .collect())
    }

    fn describe(&self) -> String {
        let dirs: Vec<String> = self.dirs.iter().map(|d| d.display().to_string()).collect();
        dirs.join(",")
    }

    fn fingerprint(&self) -> String {
        self.fingerprint.clone()
    }

    fn frames(&self) -> (u64, u64) {
        (self.shared.train.len() as u64, self.shared.val.len() as u64)
    }
}

/// What a dataset holds, independent of where it lies and of how its collection was split
/// into jobs or interrupted: the SHA-256 of its episodes (attempt, scenario, route, seed and
/// frames) and of the attempts its curation keeps. A regenerated collection gives the same.
pub fn fingerprint(m: &Manifest) -> String {
    use sha2::{Digest, Sha256};
    let episodes: Vec<&shard::EpisodeMeta> = m.episodes.iter().map(|(e, _)| e).collect();
    let text = serde_json::to_string(&(m.frames, episodes, &m.curation.kept))
        .expect("a manifest serializes");
    format!("{:x}", Sha256::digest(text.as_bytes()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::v2;
    use crate::traffic::{Agent, AgentClass};
    use crate::vehicle::EgoState;

    fn frame(speed_mps: f64, agents: Vec<Agent>) -> Frame {
        let still = Control {
            accel_mps2: 0.0,
            kappa_per_m: 0.0,
        };
        Frame {
            step: 0,
            time_secs: 0.0,
            // Heading north: ahead is +y, the ego's left is -x.
            ego: EgoState {
                x_m: 10.0,
                y_m: 20.0,
                heading_rad: std::f64::consts::FRAC_PI_2,
                speed_mps,
            },
            progress_m: 0.0,
            agents,
            lights: Vec::new(),
            action: still,
            executed: still,
            achieved_accel_mps2: 0.0,
        }
    }

    fn car(ahead_m: f64, left_m: f64, heading_rad: f64, speed_mps: f64) -> Agent {
        Agent {
            id: "v".to_owned(),
            class: AgentClass::Car,
            center: v2(10.0 - left_m, 20.0 + ahead_m),
            heading_rad,
            speed_mps,
            length_m: 4.5,
            width_m: 1.8,
            z_m: 0.0,
        }
    }

    #[test]
    fn a_start_needs_a_standstill_and_a_label_that_pulls_away() {
        let label = |first_s_mps2: f64, then_mps2: f64| -> Vec<Control> {
            (0..HORIZON)
                .map(|k| Control {
                    accel_mps2: if k < 20 { first_s_mps2 } else { then_mps2 },
                    kappa_per_m: 0.0,
                })
                .collect()
        };
        assert!(starts_from_standstill(0.0, &label(0.8, 0.0)));
        assert!(starts_from_standstill(0.4, &label(0.31, -1.0)));
        // Waiting (braking at a standstill), or pulling away only after the first second.
        assert!(!starts_from_standstill(0.0, &label(-0.2, 0.0)));
        assert!(!starts_from_standstill(0.0, &label(0.0, 1.5)));
        // Already rolling.
        assert!(!starts_from_standstill(0.6, &label(1.0, 1.0)));
        assert!(!starts_from_standstill(0.0, &[]));
    }

    #[test]
    fn closing_on_a_leader_needs_a_slower_or_near_car_ahead_on_the_route() {
        let north = std::f64::consts::FRAC_PI_2;
        // The route: the ego's lane, 3.2 m wide, along x = 10.
        let on_route = |p: crate::geom::Vec2| (p.x - 10.0).abs() < 1.6;
        let closes_on_leader = |f: &Frame| closes_on_leader(f, on_route);
        // A stopped car 30 m ahead at 8 m/s: closing.
        assert!(closes_on_leader(&frame(
            8.0,
            vec![car(30.0, 0.0, north, 0.0)]
        )));
        // The same car at the ego's speed, 30 m ahead (bumper gap 25.3 m > 4 + 12 m): not.
        assert!(!closes_on_leader(&frame(
            8.0,
            vec![car(30.0, 0.0, north, 8.0)]
        )));
        // At the ego's speed but 12 m ahead (bumper gap 7.3 m < 16 m): too near.
        assert!(closes_on_leader(&frame(
            8.0,
            vec![car(12.0, 0.0, north, 8.0)]
        )));
        // Behind, beside (the next lane, off the route), beyond 40 m, or oncoming: none of them
        // is a leader.
        for a in [
            car(-10.0, 0.0, north, 0.0),
            car(15.0, 3.5, north, 0.0),
            car(45.0, 0.0, north, 0.0),
            car(15.0, 0.0, -north, 0.0),
        ] {
            assert!(!closes_on_leader(&frame(8.0, vec![a])));
        }
        // A crawling ego behind a standing car 8 m ahead (bumper gap 3.4 m < 4 + 0.75 m) must
        // stay behind it; 20 m ahead it may still roll up.
        assert!(closes_on_leader(&frame(
            0.5,
            vec![car(8.0, 0.0, north, 0.0)]
        )));
        assert!(!closes_on_leader(&frame(
            0.5,
            vec![car(20.0, 0.0, north, 0.0)]
        )));
    }
}
