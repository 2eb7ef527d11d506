//! The paper's closed-loop metrics, computed by an [`Observer`] from what each step records:
//! nothing in the step function accumulates them.
//!
//! Per episode ([`EpisodeMetrics`]):
//! - **collision** (CR) and whether the ego was **at fault** ([`at_fault`]);
//! - **DAC**: no corner of the ego box ever left the drivable area;
//! - **RP**: the fraction of the route completed, from the spawn point to the success line
//!   (3 m before the route's end), so a successful episode scores 1;
//! - **J_seq**: |a_{i+1} - a_i| * 20 Hz over every predicted sequence (for the expert, its
//!   64-step plan), and **J_exec**: the same over the executed first controls; both kept as sums
//!   and counts, so a sweep can pool them over all timesteps as the paper does;
//! - **plan consistency**: how far each plan departs from the previous plan's remaining
//!   controls, |da| and |dkappa| averaged over the 63 shared steps;
//! - **comfort**: nuPlan's thresholds on longitudinal acceleration, lateral acceleration, yaw
//!   rate and acceleration, and longitudinal jerk, on the ego's states smoothed over 0.75 s.
//!
//! [`Summary::of`] turns episodes into the paper's table: CR, at-fault CR, DAC, RP, J_seq,
//! J_exec (pooled, and the mean of per-episode values), outcome shares.
use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

pub mod interval;

use crate::geom::{heading_vec, v2};
use crate::protocol::STEP_HZ;
use crate::sim::{
    EpisodeSummary, Observer, OffDrivable, Outcome, OutcomeKind, SUCCESS_MARGIN_M, StepRecord,
};
use crate::traffic::{Agent, AgentClass, TrafficFrame};
use crate::vehicle::{Control, EgoState, VehicleParams};

/// A mean kept as its sum and count, so that means pool across episodes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Pooled {
    pub sum: f64,
    pub count: u64,
}

impl Pooled {
    pub fn add(&mut self, v: f64) {
        self.sum += v;
        self.count += 1;
    }
    pub fn merge(&mut self, o: &Pooled) {
        self.sum += o.sum;
        self.count += o.count;
    }
    /// `None` when nothing was added.
    pub fn mean(&self) -> Option<f64> {
        (self.count > 0).then(|| self.sum / self.count as f64)
    }
}

/// nuPlan's comfort thresholds (its `ego_is_comfortable` metric).
pub mod comfort {
    pub const MIN_LON_ACCEL_MPS2: f64 = -4.05;
    pub const MAX_LON_ACCEL_MPS2: f64 = 2.40;
    pub const MAX_ABS_LAT_ACCEL_MPS2: f64 = 4.89;
    pub const MAX_ABS_YAW_RATE_RADPS: f64 = 0.95;
    pub const MAX_ABS_YAW_ACCEL_RADPS2: f64 = 1.93;
    pub const MAX_ABS_LON_JERK_MPS3: f64 = 4.13;
    /// The centred moving average applied to the ego's speed, acceleration and yaw rate before
    /// each difference, steps (0.75 s: nuPlan filters over a window of the same length).
    pub const SMOOTH_STEPS: usize = 15;
}

/// The extremes of the ego's motion and whether they stay within nuPlan's thresholds.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Comfort {
    pub min_lon_accel_mps2: f64,
    pub max_lon_accel_mps2: f64,
    pub max_abs_lat_accel_mps2: f64,
    pub max_abs_yaw_rate_radps: f64,
    pub max_abs_yaw_accel_radps2: f64,
    pub max_abs_lon_jerk_mps3: f64,
    pub comfortable: bool,
}

/// What an episode scored. An episode that could not run (an error, a crash) scored nothing:
/// its record keeps the outcome, the cause and the steps, and null for every metric.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(into = "MetricsRecord", from = "MetricsRecord")]
pub struct EpisodeMetrics {
    pub outcome: OutcomeKind,
    /// The colliding agent, or the error's cause.
    pub cause: Option<String>,
    pub collision: bool,
    /// For a collision: whether the ego caused it ([`at_fault`]).
    pub at_fault: Option<bool>,
    pub dac_ok: bool,
    pub route_progress: f64,
    pub j_seq: Pooled,
    pub j_exec: Pooled,
    /// |da| (m/s^2) and |dkappa| (1/m) between consecutive plans' shared steps.
    pub consistency_accel: Pooled,
    pub consistency_kappa: Pooled,
    pub comfort: Comfort,
    /// How far the ego's farthest corner was beyond the nearest lane's edge, over the steps it
    /// was off the drivable area (count: those steps), m.
    pub overshoot_m: Pooled,
    /// The worst step's overshoot (0 for an episode that stayed on the drivable area), m.
    pub overshoot_max_m: f64,
    pub steps: u64,
}

impl EpisodeMetrics {
    /// The metrics of an episode that did not run to an outcome of the drive (an error, a
    /// crash): nothing scored.
    pub fn not_run(outcome: OutcomeKind, cause: Option<String>) -> EpisodeMetrics {
        EpisodeMetrics {
            outcome,
            cause,
            collision: false,
            at_fault: None,
            dac_ok: false,
            route_progress: 0.0,
            j_seq: Pooled::default(),
            j_exec: Pooled::default(),
            consistency_accel: Pooled::default(),
            consistency_kappa: Pooled::default(),
            comfort: Comfort::default(),
            overshoot_m: Pooled::default(),
            overshoot_max_m: 0.0,
            steps: 0,
        }
    }

    /// Whether the episode ran to an outcome of the drive (not an error or a crash): only
    /// those have metrics, and only those enter the rates.
    pub fn ran(&self) -> bool {
        !matches!(self.outcome, OutcomeKind::Error | OutcomeKind::Crash)
    }
}

/// [`EpisodeMetrics`] as a record holds them: null where the episode did not run. Every metric
/// reads as absent where a record lacks it, so a metric added later leaves the committed
/// `episodes.jsonl` files readable.
#[derive(Serialize, Deserialize)]
#[serde(default)]
struct MetricsRecord {
    outcome: OutcomeKind,
    cause: Option<String>,
    collision: Option<bool>,
    at_fault: Option<bool>,
    dac_ok: Option<bool>,
    route_progress: Option<f64>,
    j_seq: Option<Pooled>,
    j_exec: Option<Pooled>,
    consistency_accel: Option<Pooled>,
    consistency_kappa: Option<Pooled>,
    comfort: Option<Comfort>,
    overshoot_m: Option<Pooled>,
    overshoot_max_m: Option<f64>,
    steps: u64,
}

impl Default for MetricsRecord {
    fn default() -> Self {
        EpisodeMetrics::not_run(OutcomeKind::Error, None).into()
    }
}

impl From<EpisodeMetrics> for MetricsRecord {
    fn from(m: EpisodeMetrics) -> Self {
        let ran = m.ran();
        let kept = |v| ran.then_some(v);
        MetricsRecord {
            outcome: m.outcome,
            cause: m.cause,
            collision: ran.then_some(m.collision),
            at_fault: m.at_fault.filter(|_| ran),
            dac_ok: ran.then_some(m.dac_ok),
            route_progress: ran.then_some(m.route_progress),
            j_seq: kept(m.j_seq),
            j_exec: kept(m.j_exec),
            consistency_accel: kept(m.consistency_accel),
            consistency_kappa: kept(m.consistency_kappa),
            comfort: ran.then_some(m.comfort),
            overshoot_m: kept(m.overshoot_m),
            overshoot_max_m: ran.then_some(m.overshoot_max_m),
            steps: m.steps,
        }
    }
}

impl From<MetricsRecord> for EpisodeMetrics {
    fn from(r: MetricsRecord) -> Self {
        EpisodeMetrics {
            outcome: r.outcome,
            cause: r.cause,
            collision: r.collision.unwrap_or(false),
            at_fault: r.at_fault,
            dac_ok: r.dac_ok.unwrap_or(false),
            route_progress: r.route_progress.unwrap_or(0.0),
            j_seq: r.j_seq.unwrap_or_default(),
            j_exec: r.j_exec.unwrap_or_default(),
            consistency_accel: r.consistency_accel.unwrap_or_default(),
            consistency_kappa: r.consistency_kappa.unwrap_or_default(),
            comfort: r.comfort.unwrap_or_default(),
            overshoot_m: r.overshoot_m.unwrap_or_default(),
            overshoot_max_m: r.overshoot_max_m.unwrap_or(0.0),
            steps: r.steps,
        }
    }
}

/// Whether the ego caused a collision with `other`, from the states at contact. The rules
/// (after nuPlan's at-fault collisions):
/// 1. A stationary ego (under 0.5 m/s) is never at fault.
/// 2. An ego hit from behind is not at fault: the other's centre lies behind the ego's rear axle
///    line, within the ego's width plus a metre, and it closes in faster than the ego moves.
/// 3. A static obstacle hit is the ego's fault.
/// 4. Otherwise the one who closes in faster along the line between the centres is at fault.
pub fn at_fault(ego: &EgoState, params: &VehicleParams, other: &Agent) -> bool {
    if ego.speed_mps < 0.5 {
        return false;
    }
    let fwd = heading_vec(ego.heading_rad);
    let d = other.center - ego.position();
    let (along, across) = (d.dot(&fwd), d.x * -fwd.y + d.y * fwd.x);
    let other_v = heading_vec(other.heading_rad) * other.speed_mps;
    let ego_v = fwd * ego.speed_mps;
    if along < -params.length_m / 4.0
        && across.abs() < params.width_m / 2.0 + 1.0
        && other_v.dot(&fwd) > ego.speed_mps
    {
        return false;
    }
    if other.class == AgentClass::Static {
        return true;
    }
    let n = d.norm();
    if n < 1e-9 {
        return true;
    }
    let u = d / n;
    ego_v.dot(&u) >= -other_v.dot(&u)
}

/// The observer: one per episode (or reset by `on_start`).
#[derive(Debug, Default)]
pub struct MetricsObserver {
    params: Option<VehicleParams>,
    start_progress_m: Option<f64>,
    last_progress_m: f64,
    dac_ok: bool,
    first_off_drivable: Option<OffDrivable>,
    j_seq: Pooled,
    j_exec: Pooled,
    consistency_accel: Pooled,
    consistency_kappa: Pooled,
    overshoot_m: Pooled,
    overshoot_max_m: f64,
    last_control: Option<Control>,
    last_plan: Option<Vec<Control>>,
    /// The ego and the other agents at the last step: a collision's states.
    last_ego: Option<EgoState>,
    last_agents: Vec<Agent>,
    speeds: Vec<f64>,
    headings: Vec<f64>,
    steps: u64,
    /// Filled by `on_end`.
    pub result: Option<EpisodeMetrics>,
}

impl MetricsObserver {
    pub fn new(params: VehicleParams) -> Self {
        Self {
            params: Some(params),
            ..Default::default()
        }
    }

    /// Where the ego first left the drivable area (for a failure's diagnosis), if it did.
    pub fn first_off_drivable(&self) -> Option<&OffDrivable> {
        self.first_off_drivable.as_ref()
    }
}

impl Observer for MetricsObserver {
    fn on_start(&mut self, ego: &EgoState, frame: &TrafficFrame) {
        *self = Self {
            params: self.params,
            dac_ok: true,
            last_ego: Some(*ego),
            last_agents: frame.agents.clone(),
            speeds: vec![ego.speed_mps],
            headings: vec![ego.heading_rad],
            ..Default::default()
        };
    }

    fn on_step(&mut self, r: &StepRecord<'_>) {
        self.steps += 1;
        if self.start_progress_m.is_none() {
            self.start_progress_m = Some(r.progress_m);
        }
        self.last_progress_m = r.progress_m;
        if let (Some(off), None) = (r.off_drivable, self.first_off_drivable) {
            self.first_off_drivable = Some(off);
        }
        self.dac_ok &= r.off_drivable.is_none();
        if let Some(off) = r.off_drivable {
            // A corner outside the lanes' union can still lie within a tolerated edge (in a
            // junction's mouth): it counts as off, at 0 m.
            let beyond_m = off.beyond_lane_m.max(0.0);
            self.overshoot_m.add(beyond_m);
            self.overshoot_max_m = self.overshoot_max_m.max(beyond_m);
        }
        for w in r.plan.controls.windows(2) {
            self.j_seq
                .add((w[1].accel_mps2 - w[0].accel_mps2).abs() * STEP_HZ);
        }
        if let Some(prev) = self.last_control {
            self.j_exec
                .add((r.control.accel_mps2 - prev.accel_mps2).abs() * STEP_HZ);
        }
        self.last_control = Some(r.control);
        if let Some(prev) = &self.last_plan {
            for (a, b) in prev.iter().skip(1).zip(&r.plan.controls) {
                self.consistency_accel
                    .add((a.accel_mps2 - b.accel_mps2).abs());
                self.consistency_kappa
                    .add((a.kappa_per_m - b.kappa_per_m).abs());
            }
        }
        self.last_plan = Some(r.plan.controls.clone());
        self.last_ego = Some(*r.ego);
        self.last_agents = r.traffic.agents.clone();
        self.speeds.push(r.ego.speed_mps);
        self.headings.push(r.ego.heading_rad);
    }

    fn on_end(&mut self, s: &EpisodeSummary) {
        let params = self.params.unwrap_or_else(VehicleParams::mid_size_suv);
        let kind = s.outcome.kind();
        let (cause, at_fault) = match &s.outcome {
            Outcome::Collision { with } => {
                let fault = self
                    .last_agents
                    .iter()
                    .find(|a| &a.id == with)
                    .zip(self.last_ego.as_ref())
                    .map(|(a, e)| at_fault(e, &params, a));
                (Some(with.clone()), fault.or(Some(true)))
            }
            Outcome::Error { cause } => (Some(cause.clone()), None),
            _ => (s.outcome.left_route_at(), None),
        };
        let start = self.start_progress_m.unwrap_or(self.last_progress_m);
        let goal = (s.route_length_m - SUCCESS_MARGIN_M).max(start + 1e-9);
        let route_progress = if kind == OutcomeKind::Success {
            1.0
        } else {
            ((self.last_progress_m - start) / (goal - start)).clamp(0.0, 1.0)
        };
        self.result = Some(EpisodeMetrics {
            outcome: kind,
            cause,
            collision: kind == OutcomeKind::Collision,
            at_fault,
            dac_ok: self.dac_ok,
            route_progress,
            j_seq: self.j_seq,
            j_exec: self.j_exec,
            consistency_accel: self.consistency_accel,
            consistency_kappa: self.consistency_kappa,
            comfort: comfort_of(&self.speeds, &self.headings),
            overshoot_m: self.overshoot_m,
            overshoot_max_m: self.overshoot_max_m,
            steps: self.steps,
        });
    }
}

fn smooth(v: &[f64], k: usize) -> Vec<f64> {
    let h = k / 2;
    (0..v.len())
        .map(|i| {
            let (lo, hi) = (i.saturating_sub(h), (i + h + 1).min(v.len()));
            v[lo..hi].iter().sum::<f64>() / (hi - lo) as f64
        })
        .collect()
}

fn diff(v: &[f64]) -> Vec<f64> {
    v.windows(2).map(|w| (w[1] - w[0]) * STEP_HZ).collect()
}

/// The ego's comfort from its speeds and headings at 20 Hz.
pub fn comfort_of(speeds: &[f64], headings: &[f64]) -> Comfort {
    use comfort::*;
    let unwrapped: Vec<f64> = headings
        .iter()
        .scan(None::<f64>, |prev, h| {
            let h = match *prev {
                Some(p) => p + crate::geom::wrap_angle(h - p),
                None => *h,
            };
            *prev = Some(h);
            Some(h)
        })
        .collect();
    let v = smooth(speeds, SMOOTH_STEPS);
    let lon = smooth(&diff(&v), SMOOTH_STEPS);
    let jerk = diff(&lon);
    let yaw_rate = smooth(&diff(&unwrapped), SMOOTH_STEPS);
    let yaw_accel = diff(&yaw_rate);
    let lat: Vec<f64> = yaw_rate.iter().zip(&v).map(|(w, s)| w * s).collect();
    let max_abs = |x: &[f64]| x.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let c = Comfort {
        min_lon_accel_mps2: lon.iter().copied().fold(0.0, f64::min),
        max_lon_accel_mps2: lon.iter().copied().fold(0.0, f64::max),
        max_abs_lat_accel_mps2: max_abs(&lat),
        max_abs_yaw_rate_radps: max_abs(&yaw_rate),
        max_abs_yaw_accel_radps2: max_abs(&yaw_accel),
        max_abs_lon_jerk_mps3: max_abs(&jerk),
        comfortable: false,
    };
    Comfort {
        comfortable: c.min_lon_accel_mps2 >= MIN_LON_ACCEL_MPS2
            && c.max_lon_accel_mps2 <= MAX_LON_ACCEL_MPS2
            && c.max_abs_lat_accel_mps2 <= MAX_ABS_LAT_ACCEL_MPS2
            && c.max_abs_yaw_rate_radps <= MAX_ABS_YAW_RATE_RADPS
            && c.max_abs_yaw_accel_radps2 <= MAX_ABS_YAW_ACCEL_RADPS2
            && c.max_abs_lon_jerk_mps3 <= MAX_ABS_LON_JERK_MPS3,
        ..c
    }
}

/// A rate over episodes: its name in tables and whether an episode counts for it.
pub type RateOf = (&'static str, fn(&EpisodeMetrics) -> bool);

/// The rates that get a 95% interval and a paired difference, in table order: the one place
/// that says which episodes each counts.
pub const RATES: [RateOf; 6] = [
    ("success", |e| e.outcome == OutcomeKind::Success),
    ("CR", |e| e.collision),
    ("at-fault CR", |e| e.collision && e.at_fault == Some(true)),
    ("DAC", |e| e.dac_ok),
    ("timeout", |e| e.outcome == OutcomeKind::Timeout),
    ("out of route", |e| e.outcome == OutcomeKind::OutOfRoute),
];

/// The paper's table over a set of episodes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub episodes: u64,
    /// Each of [`RATES`] with its Wilson 95% interval (absent from summaries written before).
    #[serde(default)]
    pub intervals: BTreeMap<String, interval::Rate>,
    /// Shares in [0, 1].
    pub success: f64,
    pub collision_rate: f64,
    pub at_fault_collision_rate: f64,
    pub out_of_route: f64,
    pub timeout: f64,
    pub error: f64,
    /// Episodes whose process died (absent from summaries written before it).
    #[serde(default)]
    pub crash: f64,
    pub dac: f64,
    pub route_progress: f64,
    /// Pooled over every predicted sequence / executed step of every episode.
    pub j_seq: Option<f64>,
    pub j_exec: Option<f64>,
    /// The mean of the episodes' own J_exec.
    pub j_exec_per_episode: Option<f64>,
    pub comfortable: f64,
    pub consistency_accel_mps2: Option<f64>,
    pub consistency_kappa_per_m: Option<f64>,
    /// The share of all steps that had a corner off the drivable area (absent from summaries
    /// written before it, and from records without it).
    #[serde(default)]
    pub off_drivable_steps: Option<f64>,
    /// How far beyond the lane edge, pooled over those steps, m.
    #[serde(default)]
    pub overshoot_mean_m: Option<f64>,
    /// The mean of the episodes' worst overshoot, over the episodes that left the drivable
    /// area, m.
    #[serde(default)]
    pub overshoot_max_mean_m: Option<f64>,
}

impl Summary {
    /// The summary of `all` episodes: the error and crash shares are of them all; every other
    /// rate and metric is of the episodes that ran ([`EpisodeMetrics::ran`]).
    pub fn of(all: &[EpisodeMetrics]) -> Summary {
        let n_all = all.len().max(1) as f64;
        let failed = |f: &dyn Fn(&EpisodeMetrics) -> bool| {
            all.iter().filter(|e| f(e)).count() as f64 / n_all
        };
        let eps: Vec<EpisodeMetrics> = all.iter().filter(|e| e.ran()).cloned().collect();
        let eps = eps.as_slice();
        let n = eps.len().max(1) as f64;
        let share =
            |f: &dyn Fn(&EpisodeMetrics) -> bool| eps.iter().filter(|e| f(e)).count() as f64 / n;
        let pooled = |f: &dyn Fn(&EpisodeMetrics) -> Pooled| {
            let mut p = Pooled::default();
            for e in eps {
                p.merge(&f(e));
            }
            p.mean()
        };
        let per_ep: Vec<f64> = eps.iter().filter_map(|e| e.j_exec.mean()).collect();
        // Records written before the overshoot was kept read as 0 steps off: leave it absent.
        let with_overshoot = eps.iter().all(|e| e.dac_ok || e.overshoot_m.count > 0);
        let steps: u64 = eps.iter().map(|e| e.steps).sum();
        let off: Vec<f64> = eps
            .iter()
            .filter(|e| !e.dac_ok)
            .map(|e| e.overshoot_max_m)
            .collect();
        // Each rate's share is its interval's: one count per rate.
        let intervals: BTreeMap<String, interval::Rate> = RATES
            .iter()
            .map(|(name, f)| {
                let hits = eps.iter().filter(|e| f(e)).count() as u64;
                ((*name).to_owned(), interval::wilson(hits, eps.len() as u64))
            })
            .collect();
        let rate = |name: &str| intervals[name].share;
        Summary {
            episodes: all.len() as u64,
            success: rate("success"),
            collision_rate: rate("CR"),
            at_fault_collision_rate: rate("at-fault CR"),
            out_of_route: rate("out of route"),
            timeout: rate("timeout"),
            error: failed(&|e| e.outcome == OutcomeKind::Error),
            crash: failed(&|e| e.outcome == OutcomeKind::Crash),
            dac: rate("DAC"),
            intervals,
            route_progress: eps.iter().map(|e| e.route_progress).sum::<f64>() / n,
            j_seq: pooled(&|e| e.j_seq),
            j_exec: pooled(&|e| e.j_exec),
            j_exec_per_episode: (!per_ep.is_empty())
                .then(|| per_ep.iter().sum::<f64>() / per_ep.len() as f64),
            comfortable: share(&|e| e.comfort.comfortable),
            consistency_accel_mps2: pooled(&|e| e.consistency_accel),
            consistency_kappa_per_m: pooled(&|e| e.consistency_kappa),
            off_drivable_steps: (with_overshoot && steps > 0).then(|| {
                eps.iter().map(|e| e.overshoot_m.count).sum::<u64>() as f64 / steps as f64
            }),
            overshoot_mean_m: pooled(&|e| e.overshoot_m).filter(|_| with_overshoot),
            overshoot_max_mean_m: (with_overshoot && !off.is_empty())
                .then(|| off.iter().sum::<f64>() / off.len() as f64),
        }
    }
}

/// One cell of the closed-loop table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Cell {
    /// One of [`RATES`], by its name there: its share, with its interval where the summary
    /// holds one.
    Rate {
        name: &'static str,
        share: f64,
    },
    /// A share in [0, 1], printed in percent.
    Share(f64),
    /// A mean, absent where there was nothing to pool.
    Mean(Option<f64>),
    Count(u64),
}

/// A column of the closed-loop table: its name with its unit, the short header of `eval`'s
/// terminal table (`None`: not there), and its cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Column {
    pub name: &'static str,
    pub short: Option<&'static str>,
    pub cell: Cell,
}

impl Summary {
    /// The columns' names and short headers, whatever the values: a table's header row.
    pub fn headers() -> Vec<(&'static str, Option<&'static str>)> {
        Summary::of(&[])
            .columns()
            .into_iter()
            .map(|c| (c.name, c.short))
            .collect()
    }

    /// The closed-loop table's columns, in the order the report and `eval` print them: the one
    /// list that both read. It destructures the summary, so a field added to [`Summary`] does
    /// not compile until it has a column here (or is named as left out).
    pub fn columns(&self) -> Vec<Column> {
        let Summary {
            episodes,
            intervals: _,
            success,
            collision_rate,
            at_fault_collision_rate,
            out_of_route,
            timeout,
            error,
            crash,
            dac,
            route_progress,
            j_seq,
            j_exec,
            j_exec_per_episode,
            comfortable,
            consistency_accel_mps2,
            // The curvature's consistency is kept in summary.json; the table shows the
            // acceleration's, which the paper's consistency metric is read by.
            consistency_kappa_per_m: _,
            off_drivable_steps,
            overshoot_mean_m,
            overshoot_max_mean_m,
        } = *self;
        let rate = |name, share| Cell::Rate { name, share };
        let col = |name, short, cell| Column { name, short, cell };
        vec![
            col("CR (%)", Some("CR"), rate("CR", collision_rate)),
            col("DAC (%)", Some("DAC"), rate("DAC", dac)),
            col("RP (%)", Some("RP"), Cell::Share(route_progress)),
            col("J_seq", Some("J_seq"), Cell::Mean(j_seq)),
            col("J_exec", Some("J_exec"), Cell::Mean(j_exec)),
            col("success (%)", Some("success"), rate("success", success)),
            col(
                "at-fault CR (%)",
                Some("CR fault"),
                rate("at-fault CR", at_fault_collision_rate),
            ),
            col(
                "out of route (%)",
                Some("off route"),
                rate("out of route", out_of_route),
            ),
            col("timeout (%)", Some("timeout"), rate("timeout", timeout)),
            col("error (%)", Some("error"), Cell::Share(error)),
            col("crash (%)", Some("crash"), Cell::Share(crash)),
            col("J_exec per episode", None, Cell::Mean(j_exec_per_episode)),
            col("comfortable (%)", Some("comfort"), Cell::Share(comfortable)),
            col(
                "plan consistency, mean abs da",
                None,
                Cell::Mean(consistency_accel_mps2),
            ),
            col(
                "off-drivable steps (%)",
                None,
                off_drivable_steps.map_or(Cell::Mean(None), Cell::Share),
            ),
            col(
                "overshoot per off step (m)",
                None,
                Cell::Mean(overshoot_mean_m),
            ),
            col(
                "worst overshoot, episodes off (m)",
                None,
                Cell::Mean(overshoot_max_mean_m),
            ),
            col("episodes", Some("n"), Cell::Count(episodes)),
        ]
    }
}

/// An agent at `(x, y)` heading `heading_rad` at `speed_mps`: for tests and hand-built scenes.
pub fn agent(
    id: &str,
    class: AgentClass,
    x: f64,
    y: f64,
    heading_rad: f64,
    speed_mps: f64,
) -> Agent {
    Agent {
        id: id.to_owned(),
        class,
        center: v2(x, y),
        heading_rad,
        speed_mps,
        length_m: 4.5,
        width_m: 1.8,
        z_m: 0.0,
    }
}

#[cfg(test)]
mod tests;
