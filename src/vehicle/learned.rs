//! The deep dynamics model: an MLP that predicts the next step's body-frame motion from the
//! recent states and controls, trained on plant rollouts with rich excitation. Saved as
//! `config.json` (architecture, normalization, provenance) beside `model.safetensors`.
use std::collections::VecDeque;
use std::path::Path;

use serde::{Deserialize, Serialize};
use tch::nn::{self, Module, OptimizerConfig};
use tch::{Device, Tensor};

use super::plant::{Plant, PlantParams};
use super::{Control, EgoState, VehicleError, VehicleModel, bicycle_step};
use crate::geom::v2;
use crate::protocol::{DT_SECS, HORIZON};
use crate::rng::SplitMix64;

/// Per history entry: vx, vy, yaw rate, commanded a, commanded kappa.
pub const FEATURES: usize = 5;
/// Predicted per step: body-frame dx, dy, dheading, and the changes of vx, vy, yaw rate.
pub const OUTPUTS: usize = 6;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DynamicsConfig {
    pub format: String,
    /// Steps of (state, control) history in the input.
    pub history: usize,
    pub hidden: usize,
    pub layers: usize,
    pub dt_secs: f64,
    pub input_mean: Vec<f64>,
    pub input_std: Vec<f64>,
    pub output_mean: Vec<f64>,
    pub output_std: Vec<f64>,
    pub train: TrainInfo,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainInfo {
    pub seed: u64,
    pub sequences: usize,
    pub steps_per_sequence: usize,
    pub optimizer_steps: usize,
    pub batch: usize,
    pub final_loss: f64,
    pub plant: PlantParams,
}

pub const FORMAT: &str = "flowsim-dynamics-v1";

/// The network: `history * FEATURES` normalized inputs -> `layers` x (`hidden`, SiLU) ->
/// `OUTPUTS` normalized outputs.
#[derive(Debug)]
pub struct DynamicsNet {
    seq: nn::Sequential,
}

impl DynamicsNet {
    pub fn new(p: &nn::Path, cfg: &DynamicsConfig) -> Self {
        let mut seq = nn::seq();
        let mut width = cfg.history * FEATURES;
        for i in 0..cfg.layers {
            seq = seq
                .add(nn::linear(
                    p / format!("fc{i}"),
                    width as i64,
                    cfg.hidden as i64,
                    Default::default(),
                ))
                .add_fn(|x| x.silu());
            width = cfg.hidden;
        }
        seq = seq.add(nn::linear(
            p / "out",
            width as i64,
            OUTPUTS as i64,
            Default::default(),
        ));
        Self { seq }
    }
    /// [batch, history * FEATURES] -> [batch, OUTPUTS], both normalized.
    pub fn forward(&self, x: &Tensor) -> Tensor {
        self.seq.forward(x)
    }
}

/// The loaded model as a [`VehicleModel`].
pub struct LearnedDynamics {
    pub cfg: DynamicsConfig,
    _vs: nn::VarStore,
    net: DynamicsNet,
    pose: EgoState,
    vx: f64,
    vy: f64,
    r: f64,
    history: VecDeque<[f64; FEATURES]>,
    input: Vec<f32>,
}

impl std::fmt::Debug for LearnedDynamics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "LearnedDynamics(history {}, hidden {})",
            self.cfg.history, self.cfg.hidden
        )
    }
}

#[derive(Debug, thiserror::Error)]
pub enum DynamicsError {
    #[error("{path}: {cause}")]
    Load { path: String, cause: String },
    #[error("training: {0}")]
    Train(String),
    /// Nothing to take a median of: no windows were asked for, or none got that far.
    #[error("dynamics eval: no {metric} samples from {windows} held-out windows (need at least 1)")]
    NoSamples {
        metric: &'static str,
        windows: usize,
    },
}

impl LearnedDynamics {
    /// Loads `dir/config.json` and `dir/model.safetensors`. libtorch's threads are left as the
    /// process's entry point set them (`cli::main`: one, for stepping episodes).
    pub fn load(dir: &Path) -> Result<Self, DynamicsError> {
        let cfg_path = dir.join("config.json");
        let bad = |path: &Path, cause: String| DynamicsError::Load {
            path: path.display().to_string(),
            cause,
        };
        let text = std::fs::read_to_string(&cfg_path).map_err(|e| {
            bad(
                &cfg_path,
                format!("{e} (train one with `flowsim dynamics train`)"),
            )
        })?;
        let cfg: DynamicsConfig =
            serde_json::from_str(&text).map_err(|e| bad(&cfg_path, e.to_string()))?;
        if cfg.format != FORMAT {
            return Err(bad(
                &cfg_path,
                format!("format {:?}, expected {FORMAT:?}", cfg.format),
            ));
        }
        let n_in = cfg.history * FEATURES;
        if cfg.input_mean.len() != n_in
            || cfg.input_std.len() != n_in
            || cfg.output_mean.len() != OUTPUTS
            || cfg.output_std.len() != OUTPUTS
        {
            return Err(bad(
                &cfg_path,
                "normalization sizes do not match the architecture".to_owned(),
            ));
        }
        let mut vs = nn::VarStore::new(Device::Cpu);
        let net = DynamicsNet::new(&vs.root(), &cfg);
        let weights = dir.join("model.safetensors");
        vs.load(&weights)
            .map_err(|e| bad(&weights, e.to_string()))?;
        Ok(Self::from_parts(cfg, vs, net))
    }

    fn from_parts(cfg: DynamicsConfig, vs: nn::VarStore, net: DynamicsNet) -> Self {
        let h = cfg.history;
        Self {
            input: vec![0.0; h * FEATURES],
            cfg,
            _vs: vs,
            net,
            pose: EgoState {
                x_m: 0.0,
                y_m: 0.0,
                heading_rad: 0.0,
                speed_mps: 0.0,
            },
            vx: 0.0,
            vy: 0.0,
            r: 0.0,
            history: VecDeque::with_capacity(h),
        }
    }

    /// Seeds the history with an explicit past (oldest first), for evaluation on recorded data.
    pub fn reset_with_history(
        &mut self,
        pose: EgoState,
        past: &[[f64; FEATURES]],
        vy: f64,
        r: f64,
    ) {
        self.pose = pose;
        self.vx = pose.speed_mps;
        self.vy = vy;
        self.r = r;
        self.history.clear();
        self.history.extend(past.iter().copied());
    }

    /// One prediction: the normalized-space MLP on the history with `c` as the newest command.
    fn predict(&mut self, c: Control) -> Result<[f64; OUTPUTS], VehicleError> {
        let h = self.cfg.history;
        while self.history.len() >= h {
            self.history.pop_front();
        }
        self.history
            .push_back([self.vx, self.vy, self.r, c.accel_mps2, c.kappa_per_m]);
        while self.history.len() < h {
            let first = self.history[0];
            self.history
                .push_front([first[0], first[1], first[2], 0.0, 0.0]);
        }
        for (k, e) in self.history.iter().enumerate() {
            for (j, v) in e.iter().enumerate() {
                let i = k * FEATURES + j;
                self.input[i] = ((v - self.cfg.input_mean[i]) / self.cfg.input_std[i]) as f32;
            }
        }
        let x = Tensor::from_slice(&self.input).view([1, (h * FEATURES) as i64]);
        let y = tch::no_grad(|| self.net.forward(&x));
        let y: Vec<f32> = Vec::<f32>::try_from(y.view([-1])).map_err(|e| VehicleError::Model {
            model: "learned".into(),
            cause: e.to_string(),
        })?;
        let mut out = [0.0; OUTPUTS];
        for j in 0..OUTPUTS {
            out[j] = f64::from(y[j]) * self.cfg.output_std[j] + self.cfg.output_mean[j];
            if !out[j].is_finite() {
                return Err(VehicleError::Model {
                    model: "learned".into(),
                    cause: format!("non-finite output {j}"),
                });
            }
        }
        Ok(out)
    }
}

impl VehicleModel for LearnedDynamics {
    fn name(&self) -> &str {
        "learned"
    }
    fn reset(&mut self, s: &EgoState) {
        self.reset_with_history(*s, &[], 0.0, 0.0);
    }
    fn step(&mut self, c: Control, _dt_secs: f64) -> Result<EgoState, VehicleError> {
        let c = c.clamped();
        let d = self.predict(c)?;
        let was_at_rest = self.vx == 0.0;
        // The car has no reverse gear: it never moves backwards, and at rest under a brake it
        // does not move at all. The MLP's residuals there are a few mm per step, mostly
        // backwards, which crept a waiting ego 1-2 m back into the car stopped behind it.
        self.vx = if was_at_rest && c.accel_mps2 <= 0.0 {
            0.0
        } else {
            (self.vx + d[3]).max(0.0)
        };
        let (dx, dy, dh) = if was_at_rest && self.vx == 0.0 {
            (0.0, 0.0, 0.0)
        } else {
            (d[0].max(0.0), d[1], d[2])
        };
        let moved = self.pose.pose().world_from_ego_dir(v2(dx, dy));
        self.pose.x_m += moved.x;
        self.pose.y_m += moved.y;
        self.pose.heading_rad = crate::geom::wrap_angle(self.pose.heading_rad + dh);
        self.vy += d[4];
        self.r += d[5];
        if self.vx == 0.0 {
            self.vy = 0.0;
            self.r = 0.0;
        }
        self.pose.speed_mps = self.vx;
        Ok(self.pose)
    }
}

/// One recorded plant step: the state before, the command, and what followed.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    pub pose: EgoState,
    pub vx: f64,
    pub vy: f64,
    pub r: f64,
    pub command: Control,
}

/// The speeds the model is trained and judged over, m/s: beyond the fastest the expert drives
/// (36 m/s on the 130 km/h motorway).
pub const SPEED_RANGE_MPS: (f64, f64) = (0.0, 40.0);

/// Plant rollouts under rich excitation: piecewise-constant commands held 0.2-2.5 s, with
/// curvature kept to what the speed allows (lateral acceleration up to ~5 m/s^2), speed kept
/// in [`SPEED_RANGE_MPS`], and slow sinusoidal steering on a third of the segments. Starts are
/// spread over the whole range, so the fast end is as well covered as the slow one.
pub fn excitation_rollouts(
    plant: PlantParams,
    sequences: usize,
    steps: usize,
    seed: u64,
) -> Vec<Vec<Sample>> {
    let mut rng = SplitMix64::new(seed);
    (0..sequences)
        .map(|_| {
            let start = EgoState {
                x_m: 0.0,
                y_m: 0.0,
                heading_rad: rng.range(-std::f64::consts::PI, std::f64::consts::PI),
                speed_mps: rng.range(SPEED_RANGE_MPS.0, SPEED_RANGE_MPS.1 - 2.0),
            };
            let mut p = Plant::new(plant, &start, DT_SECS);
            let mut seq = Vec::with_capacity(steps + 1);
            let (mut hold, mut a, mut k, mut sine, mut phase) = (0usize, 0.0, 0.0, false, 0.0);
            for t in 0..=steps {
                if hold == 0 {
                    hold = (rng.range(0.2, 2.5) / DT_SECS) as usize;
                    a = rng.range(-3.0, 2.0);
                    let v = p.vx_mps.max(1.0);
                    let kmax = (5.0 / (v * v)).min(0.2);
                    k = rng.range(-kmax, kmax);
                    sine = rng.unit() < 0.33;
                    phase = rng.range(0.0, std::f64::consts::TAU);
                }
                hold -= 1;
                if p.vx_mps > SPEED_RANGE_MPS.1 - 1.0 {
                    a = a.min(-0.5);
                }
                if p.vx_mps < 0.5 && rng.unit() < 0.05 {
                    a = rng.range(0.5, 2.0);
                }
                let kappa = if sine {
                    k * (phase + t as f64 * DT_SECS * 1.5).sin()
                } else {
                    k
                };
                let c = Control {
                    accel_mps2: a,
                    kappa_per_m: kappa,
                }
                .clamped();
                seq.push(Sample {
                    pose: p.state(),
                    vx: p.vx_mps,
                    vy: p.vy_mps,
                    r: p.yaw_rate_rad_per_s,
                    command: c,
                });
                p.step(c, DT_SECS);
            }
            seq
        })
        .collect()
}

fn target(a: &Sample, b: &Sample) -> [f64; OUTPUTS] {
    let d = a.pose.pose().ego_from_world(b.pose.position());
    [
        d.x,
        d.y,
        crate::geom::wrap_angle(b.pose.heading_rad - a.pose.heading_rad),
        b.vx - a.vx,
        b.vy - a.vy,
        b.r - a.r,
    ]
}

fn features(seq: &[Sample], t: usize, h: usize) -> Vec<f64> {
    let mut x = Vec::with_capacity(h * FEATURES);
    for s in &seq[(t + 1 - h)..=t] {
        x.extend([s.vx, s.vy, s.r, s.command.accel_mps2, s.command.kappa_per_m]);
    }
    x
}

fn mean_std(rows: &[Vec<f64>], width: usize) -> (Vec<f64>, Vec<f64>) {
    let n = rows.len().max(1) as f64;
    let mut mean = vec![0.0; width];
    for r in rows {
        for j in 0..width {
            mean[j] += r[j] / n;
        }
    }
    let mut var = vec![0.0; width];
    for r in rows {
        for j in 0..width {
            var[j] += (r[j] - mean[j]).powi(2) / n;
        }
    }
    (mean, var.into_iter().map(|v| v.sqrt().max(1e-6)).collect())
}

#[derive(Debug, Clone, Copy)]
pub struct TrainOptions {
    pub seed: u64,
    pub sequences: usize,
    pub steps_per_sequence: usize,
    pub optimizer_steps: usize,
    pub batch: usize,
    pub history: usize,
    pub hidden: usize,
    pub layers: usize,
}

impl Default for TrainOptions {
    fn default() -> Self {
        Self {
            seed: 1,
            sequences: 800,
            steps_per_sequence: 600,
            optimizer_steps: 24_000,
            batch: 1024,
            history: 8,
            hidden: 128,
            layers: 2,
        }
    }
}

/// Trains a model on fresh plant rollouts and writes it to `dir` (temp files, then renames).
pub fn train(
    opts: &TrainOptions,
    dir: &Path,
    mut progress: impl FnMut(usize, f64),
) -> Result<DynamicsConfig, DynamicsError> {
    tch::manual_seed(opts.seed as i64);
    let plant = PlantParams::suv();
    let data = excitation_rollouts(plant, opts.sequences, opts.steps_per_sequence, opts.seed);
    let h = opts.history;
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for seq in &data {
        for t in (h - 1)..seq.len() - 1 {
            xs.push(features(seq, t, h));
            ys.push(target(&seq[t], &seq[t + 1]).to_vec());
        }
    }
    let (in_mean, in_std) = mean_std(&xs, h * FEATURES);
    let (out_mean, out_std) = mean_std(&ys, OUTPUTS);
    let norm = |rows: &[Vec<f64>], m: &[f64], s: &[f64]| -> Vec<f32> {
        rows.iter()
            .flat_map(|r| {
                r.iter()
                    .enumerate()
                    .map(|(j, v)| ((v - m[j]) / s[j]) as f32)
            })
            .collect()
    };
    let n = xs.len() as i64;
    let x_all = Tensor::from_slice(&norm(&xs, &in_mean, &in_std)).view([n, (h * FEATURES) as i64]);
    let y_all = Tensor::from_slice(&norm(&ys, &out_mean, &out_std)).view([n, OUTPUTS as i64]);
    let mut cfg = DynamicsConfig {
        format: FORMAT.to_owned(),
        history: h,
        hidden: opts.hidden,
        layers: opts.layers,
        dt_secs: DT_SECS,
        input_mean: in_mean,
        input_std: in_std,
        output_mean: out_mean,
        output_std: out_std,
        train: TrainInfo {
            seed: opts.seed,
            sequences: opts.sequences,
            steps_per_sequence: opts.steps_per_sequence,
            optimizer_steps: opts.optimizer_steps,
            batch: opts.batch,
            final_loss: 0.0,
            plant,
        },
    };
    let vs = nn::VarStore::new(Device::Cpu);
    let net = DynamicsNet::new(&vs.root(), &cfg);
    let mut opt = nn::AdamW::default()
        .build(&vs, 1e-3)
        .map_err(|e| DynamicsError::Train(e.to_string()))?;
    let mut rng = SplitMix64::new(opts.seed ^ 0xbeef);
    let mut recent = 0.0;
    for step in 0..opts.optimizer_steps {
        // Cosine decay from 1e-3 to 1e-5.
        let lr = 1e-5
            + 0.5
                * (1e-3 - 1e-5)
                * (1.0 + (std::f64::consts::PI * step as f64 / opts.optimizer_steps as f64).cos());
        opt.set_lr(lr);
        let idx: Vec<i64> = (0..opts.batch)
            .map(|_| rng.below(n as usize) as i64)
            .collect();
        let idx = Tensor::from_slice(&idx);
        let loss = net
            .forward(&x_all.index_select(0, &idx))
            .mse_loss(&y_all.index_select(0, &idx), tch::Reduction::Mean);
        opt.backward_step(&loss);
        let l = loss.double_value(&[]);
        if !l.is_finite() {
            return Err(DynamicsError::Train(format!(
                "loss became {l} at step {step}"
            )));
        }
        recent = if step == 0 {
            l
        } else {
            0.98 * recent + 0.02 * l
        };
        progress(step, recent);
    }
    cfg.train.final_loss = recent;
    std::fs::create_dir_all(dir)
        .map_err(|e| DynamicsError::Train(format!("{}: {e}", dir.display())))?;
    let tmp = dir.join(format!(
        "model.safetensors.{}.tmp.safetensors",
        std::process::id()
    ));
    vs.save(&tmp)
        .map_err(|e| DynamicsError::Train(e.to_string()))?;
    std::fs::rename(&tmp, dir.join("model.safetensors"))
        .map_err(|e| DynamicsError::Train(e.to_string()))?;
    let json =
        serde_json::to_string_pretty(&cfg).map_err(|e| DynamicsError::Train(e.to_string()))?;
    crate::fsutil::write_atomic(&dir.join("config.json"), json.as_bytes())
        .map_err(|e| DynamicsError::Train(e.to_string()))?;
    Ok(cfg)
}

#[derive(Debug, Clone, Serialize)]
pub struct ErrorStats {
    pub median: f64,
    pub p90: f64,
    pub mean: f64,
}

fn stats(
    metric: &'static str,
    windows: usize,
    mut v: Vec<f64>,
) -> Result<ErrorStats, DynamicsError> {
    if v.is_empty() {
        return Err(DynamicsError::NoSamples { metric, windows });
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Ok(ErrorStats {
        median: v[n / 2],
        p90: v[(n * 9 / 10).min(n - 1)],
        mean: v.iter().sum::<f64>() / n as f64,
    })
}

#[derive(Debug, Clone, Serialize)]
pub struct ModelErrors {
    pub one_step_position_m: ErrorStats,
    pub one_step_heading_rad: ErrorStats,
    pub one_step_speed_mps: ErrorStats,
    pub rollout64_position_m: ErrorStats,
    pub rollout64_heading_rad: ErrorStats,
    pub rollout64_speed_mps: ErrorStats,
}

/// Window start speeds by band, m/s: urban, fast roads, and the highways above 25 m/s.
pub const SPEED_BANDS_MPS: [(f64, f64); 3] = [(0.0, 10.0), (10.0, 25.0), (25.0, 40.0)];

/// The errors of the windows that start in one speed band.
#[derive(Debug, Clone, Serialize)]
pub struct BandErrors {
    pub from_mps: f64,
    pub to_mps: f64,
    pub windows: usize,
    pub learned: ModelErrors,
    pub kinematic: ModelErrors,
}

#[derive(Debug, Clone, Serialize)]
pub struct DynamicsEval {
    pub windows: usize,
    pub horizon_steps: usize,
    /// The same errors by the window's start speed ([`SPEED_BANDS_MPS`]).
    pub bands: Vec<BandErrors>,
    pub learned: ModelErrors,
    pub kinematic: ModelErrors,
}

/// One-step and 64-step open-loop errors against the plant on held-out rollouts (a seed the
/// training never saw): the learned model and the kinematic bicycle.
pub fn evaluate(
    model: &mut LearnedDynamics,
    seed: u64,
    windows: usize,
) -> Result<DynamicsEval, DynamicsError> {
    let h = model.cfg.history;
    let data = excitation_rollouts(model.cfg.train.plant, windows, h + HORIZON + 1, seed);
    // Per window: its start speed and, per model, the six errors.
    let mut rows: Vec<(f64, [[f64; 6]; 2])> = Vec::with_capacity(data.len());
    for seq in &data {
        let t0 = h - 1;
        let past: Vec<[f64; FEATURES]> = (0..t0)
            .map(|k| {
                [
                    seq[k].vx,
                    seq[k].vy,
                    seq[k].r,
                    seq[k].command.accel_mps2,
                    seq[k].command.kappa_per_m,
                ]
            })
            .collect();
        let start = seq[t0];
        let pose0 = EgoState {
            speed_mps: start.vx,
            ..start.pose
        };
        model.reset_with_history(pose0, &past, start.vy, start.r);
        let mut kin = start.pose;
        kin.speed_mps = start.vx;
        let mut row = [[f64::NAN; 6]; 2];
        for k in 0..HORIZON {
            let c = seq[t0 + k].command;
            let Ok(p) = model.step(c, DT_SECS) else { break };
            kin = bicycle_step(&kin, c, DT_SECS, SPEED_RANGE_MPS.1);
            let truth = seq[t0 + k + 1];
            for (m, s) in [(0usize, p), (1usize, kin)] {
                let pos = (s.x_m - truth.pose.x_m).hypot(s.y_m - truth.pose.y_m);
                let head = crate::geom::wrap_angle(s.heading_rad - truth.pose.heading_rad).abs();
                let speed = (s.speed_mps - truth.vx).abs();
                if k == 0 {
                    row[m][..3].copy_from_slice(&[pos, head, speed]);
                }
                if k == HORIZON - 1 {
                    row[m][3..].copy_from_slice(&[pos, head, speed]);
                }
            }
        }
        rows.push((start.vx, row));
    }
    let errs = |m: usize, keep: &dyn Fn(f64) -> bool| -> Result<ModelErrors, DynamicsError> {
        let column = |i: usize| -> Vec<f64> {
            rows.iter()
                .filter(|(v, _)| keep(*v))
                .map(|(_, r)| r[m][i])
                .filter(|x| !x.is_nan())
                .collect()
        };
        Ok(ModelErrors {
            one_step_position_m: stats("one-step position", windows, column(0))?,
            one_step_heading_rad: stats("one-step heading", windows, column(1))?,
            one_step_speed_mps: stats("one-step speed", windows, column(2))?,
            rollout64_position_m: stats("64-step position", windows, column(3))?,
            rollout64_heading_rad: stats("64-step heading", windows, column(4))?,
            rollout64_speed_mps: stats("64-step speed", windows, column(5))?,
        })
    };
    let all = |_: f64| true;
    let mut bands = Vec::new();
    for (lo, hi) in SPEED_BANDS_MPS {
        let inside = move |v: f64| v >= lo && v < hi;
        let n = rows.iter().filter(|(v, _)| inside(*v)).count();
        if n == 0 {
            continue;
        }
        bands.push(BandErrors {
            from_mps: lo,
            to_mps: hi,
            windows: n,
            learned: errs(0, &inside)?,
            kinematic: errs(1, &inside)?,
        });
    }
    Ok(DynamicsEval {
        windows: data.len(),
        horizon_steps: HORIZON,
        learned: errs(0, &all)?,
        kinematic: errs(1, &all)?,
        bands,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_of_no_samples_is_an_error_naming_the_window_count() {
        let err = stats("one-step position", 0, Vec::new())
            .expect_err("empty")
            .to_string();
        assert_eq!(
            err,
            "dynamics eval: no one-step position samples from 0 held-out windows (need at least 1)"
        );
        let s = stats("x", 3, vec![3.0, 1.0, 2.0]).expect("three samples");
        assert_eq!((s.median, s.p90, s.mean), (2.0, 3.0, 2.0));
    }
}
