//! Training: the paper's conditional flow matching, AdamW (0.9, 0.999, weight decay 0.1) with a
//! 5% linear warmup and a cosine decay, gradient-norm clipping, and checkpoints that resume
//! exactly.
//!
//! Every random draw of step k (the batch's samples, t and eps) comes from the seed and k alone,
//! and AdamW's moments are saved with the weights, so a run resumed from a checkpoint gives the
//! same loss curve as one that never stopped (on the CPU, bit for bit).
//!
//! An output directory holds the latest weights as a model (`config.json`,
//! `model.safetensors`), `loss.csv`, and `checkpoints/step-NNNNNNN/` (weights, AdamW's moments,
//! `trainer.json`), each written to a temp directory and renamed, so a killed run leaves
//! complete checkpoints only.
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use tch::{Device, Kind, Tensor, nn};

use super::{FlowModel, ModelConfig, ModelError};
use crate::rng::SplitMix64;

/// The optimizer and schedule; the paper's values by default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainConfig {
    pub steps: u64,
    pub batch: usize,
    pub peak_lr: f64,
    pub warmup_share: f64,
    pub weight_decay: f64,
    pub beta1: f64,
    pub beta2: f64,
    pub adam_eps: f64,
    /// Gradients are scaled down to this global norm.
    pub clip_norm: f64,
    pub seed: u64,
    /// Validation loss every this many steps (and at the end).
    pub val_every: u64,
    /// A checkpoint every this many steps (and at the end).
    pub checkpoint_every: u64,
    /// Checkpoints at multiples of this are kept; others only until the next one is written.
    pub keep_every: u64,
    /// bf16 autocast of the forward pass (fp32 master weights, optimizer and loss), as
    /// [`Bf16::resolve`] chose it.
    pub bf16: bool,
    /// What `--bf16` asked for and why it came to `bf16` on this device (absent from runs made
    /// before the choice was recorded).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub bf16_choice: String,
    /// Fine-tuning: the run started from these weights, not from the seeded initialization.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub init_from: Option<InitFrom>,
    /// The share of each dataset in the samples, in `--data` order (empty: uniform over all
    /// frames).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub data_shares: Vec<f64>,
    /// The share of the samples drawn from the frames that close on a leader (0: none singled
    /// out).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub leader_share: f64,
    /// The share of the samples drawn from the frames that start from a standstill (0: none
    /// singled out).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub start_share: f64,
    /// The fingerprint of the training data ([`BatchSource::fingerprint`]), set at the first
    /// step: a resumed run refuses data that differ (absent from runs started before it).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub data: String,
}

/// What `train --bf16` asks for: bf16 autocast where the device has the units for it, always, or
/// never.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Bf16 {
    Auto,
    On,
    Off,
}

names!(Bf16 { Auto => "auto", On => "on", Off => "off" });

impl Bf16 {
    /// Whether a run on `device` autocasts to bf16, and the line `config.json` keeps of why.
    /// `auto` picks it on CUDA and on a CPU with AMX or AVX-512 BF16 units; on a CPU without
    /// them libtorch emulates bf16, slower than float (`bench planner --bf16` measured 6.4 times
    /// slower here), so only `on` asks for that.
    pub fn resolve(self, device: Device) -> (bool, String) {
        let (_, amx, avx512) = crate::runtime::cpu_bf16_units();
        let units = match device {
            Device::Cpu if amx || avx512 => "this CPU has AMX or AVX-512 BF16 units",
            Device::Cpu => "this CPU has no AMX or AVX-512 BF16 units",
            _ => "CUDA autocast",
        };
        let on = match self {
            Bf16::On => true,
            Bf16::Off => false,
            Bf16::Auto => device != Device::Cpu || amx || avx512,
        };
        let what = if on { "bf16" } else { "float" };
        (on, format!("--bf16 {self}: {what} ({units})"))
    }
}

/// libtorch's CPU autocast, which tch does not expose (its `autocast` switches CUDA's alone, and
/// returns at once where no CUDA device is present).
#[allow(unsafe_code)]
mod cpu_autocast {
    // Functions of libtorch_cpu's `at::autocast` namespace, by their C++ names; `c10::DeviceType`
    // is an `int8_t` enum, CPU = 0.
    unsafe extern "C" {
        #[link_name = "_ZN2at8autocast20set_autocast_enabledEN3c1010DeviceTypeEb"]
        fn set_autocast_enabled(device: i8, enabled: bool);
        #[link_name = "_ZN2at8autocast17increment_nestingEv"]
        fn increment_nesting() -> i32;
        #[link_name = "_ZN2at8autocast17decrement_nestingEv"]
        fn decrement_nesting() -> i32;
        #[link_name = "_ZN2at8autocast11clear_cacheEv"]
        fn clear_cache();
    }

    const CPU: i8 = 0;

    /// Runs `f` with bf16 autocast on the CPU (libtorch's default CPU autocast type). libtorch
    /// caches the bf16 casts of the weights while autocast is nested; the cache is dropped when
    /// `f` ends, or the next step would run on the weights of the one before.
    pub fn bf16<T>(f: impl FnOnce() -> T) -> T {
        // SAFETY: setters of libtorch's thread-local autocast state, with the C++ signatures
        // above; the nesting count is brought back to where it was.
        unsafe {
            set_autocast_enabled(CPU, true);
            increment_nesting();
        }
        let out = f();
        // SAFETY: as above.
        unsafe {
            if decrement_nesting() == 0 {
                clear_cache();
            }
            set_autocast_enabled(CPU, false);
        }
        out
    }
}

/// The forward pass under bf16 autocast on `device` (CUDA's or the CPU's).
pub fn autocast_bf16<T>(device: Device, f: impl FnOnce() -> T) -> T {
    if device.is_cuda() {
        tch::autocast(true, f)
    } else {
        cpu_autocast::bf16(f)
    }
}

/// The first 12 hex digits of each fingerprint.
fn short(fingerprint: &str) -> String {
    fingerprint
        .split(',')
        .map(|f| &f[..f.len().min(12)])
        .collect::<Vec<_>>()
        .join(",")
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

/// The model a fine-tuning run started from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitFrom {
    pub model: String,
    pub weights_sha256: String,
    /// The source model's raster was this many times coarser: its stem's weights were spread
    /// over the finer pixels ([`super::load_weights_finer`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stem_spread: Option<i64>,
}

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            steps: 10_000,
            batch: 32,
            peak_lr: 5e-4,
            warmup_share: 0.05,
            weight_decay: 0.1,
            beta1: 0.9,
            beta2: 0.999,
            adam_eps: 1e-8,
            clip_norm: 1.0,
            seed: 0,
            val_every: 500,
            checkpoint_every: 500,
            keep_every: 2_500,
            bf16: false,
            bf16_choice: String::new(),
            init_from: None,
            data_shares: Vec::new(),
            leader_share: 0.0,
            start_share: 0.0,
            data: String::new(),
        }
    }
}

impl TrainConfig {
    /// The learning rate at `step` (0-based): linear warmup, then cosine to 0.
    pub fn lr_at(&self, step: u64) -> f64 {
        let warm = ((self.steps as f64 * self.warmup_share).ceil() as u64).max(1);
        if step < warm {
            return self.peak_lr * (step + 1) as f64 / warm as f64;
        }
        let span = (self.steps - warm).max(1) as f64;
        let f = ((step - warm) as f64 / span).min(1.0);
        0.5 * self.peak_lr * (1.0 + (std::f64::consts::PI * f).cos())
    }
}

/// Where the weights came from: stored in the model's config.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainInfo {
    pub data: String,
    /// Frames the data source trains on, and those it holds out for validation.
    pub train_frames: u64,
    pub val_frames: u64,
    pub config: TrainConfig,
    pub steps_done: u64,
    pub samples_seen: u64,
    pub train_secs: f64,
    pub last_train_loss: Option<f64>,
    pub last_val_loss: Option<f64>,
    pub device: String,
    pub flowsim_version: String,
}

/// One batch: rasters `[B, 4, H, W]` (u8) and normalized controls `[B, 64, 2]` (f32).
#[derive(Debug)]
pub struct Batch {
    pub raster_u8: Tensor,
    pub controls: Tensor,
}

/// Where batches come from. Batch `step` must depend only on the source's seed and `step`, so a
/// resumed run sees the batches an uninterrupted one would.
pub trait BatchSource {
    fn train_batch(&mut self, step: u64, batch: usize) -> Result<Batch, String>;
    /// The fixed validation batches.
    fn validation(&mut self, batch: usize) -> Result<Vec<Batch>, String>;
    /// A description for provenance (the data directory).
    fn describe(&self) -> String;
    /// What the data holds, so that a resumed run refuses other data ([`TrainConfig::data`]);
    /// empty: nothing to check (synthetic data).
    fn fingerprint(&self) -> String {
        String::new()
    }
    fn frames(&self) -> (u64, u64);
}

/// Standard normals from a generator (Box-Muller), so eps is reproducible without libtorch's
/// generator state.
pub fn normals(rng: &mut SplitMix64, n: usize) -> Vec<f32> {
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let u1 = rng.unit().max(1e-300);
        let u2 = rng.unit();
        let r = (-2.0 * u1.ln()).sqrt();
        out.push((r * (2.0 * std::f64::consts::PI * u2).cos()) as f32);
        out.push((r * (2.0 * std::f64::consts::PI * u2).sin()) as f32);
    }
    out.truncate(n);
    out
}

/// The CFM loss of a batch: x_t = t z + (1 - t) eps, target z - eps, mean squared error.
/// `draw` seeds t ~ U(0, 1) and eps ~ N(0, I).
pub fn cfm_loss(model: &FlowModel, batch: &Batch, draw: u64) -> Tensor {
    let dev = batch.raster_u8.device();
    let size = batch.controls.size();
    let (b, l) = (size[0], size[1]);
    let mut rng = SplitMix64::new(draw);
    let t: Vec<f32> = (0..b).map(|_| rng.unit() as f32).collect();
    let eps = Tensor::from_slice(&normals(&mut rng, (b * l * 2) as usize))
        .view([b, 2, l])
        .to_device(dev);
    let z = batch.controls.transpose(1, 2).to_kind(Kind::Float);
    let tt = Tensor::from_slice(&t).view([b, 1, 1]).to_device(dev);
    let x_t = &tt * &z + (1.0 - &tt) * &eps;
    let target = z - eps;
    // Training and validation keep libtorch's fastest kernels; only inference needs rows that
    // do not depend on the batch.
    let ctx = model.condition(&batch.raster_u8, super::Rows::Fast);
    let u = model.velocity(&x_t, &t, &ctx);
    (u.to_kind(Kind::Float) - target).square().mean(Kind::Float)
}

/// AdamW with its moments as named tensors (saved with the checkpoint).
#[derive(Debug)]
pub struct AdamW {
    names: Vec<String>,
    params: Vec<Tensor>,
    m: Vec<Tensor>,
    v: Vec<Tensor>,
    /// Steps taken (for bias correction).
    pub t: u64,
}

impl AdamW {
    pub fn new(vs: &nn::VarStore) -> Self {
        let mut vars: Vec<(String, Tensor)> = vs.variables().into_iter().collect();
        vars.sort_by(|a, b| a.0.cmp(&b.0));
        let m = vars.iter().map(|(_, p)| p.zeros_like()).collect();
        let v = vars.iter().map(|(_, p)| p.zeros_like()).collect();
        let (names, params) = vars.into_iter().unzip();
        Self {
            names,
            params,
            m,
            v,
            t: 0,
        }
    }

    /// Clips the global gradient norm to `clip`, takes one step at `lr`, zeroes the gradients,
    /// and returns the norm before clipping. Written in few in-place operations per tensor (9):
    /// on the CPU each operation's overhead, not its arithmetic, sets a small model's step time.
    pub fn step(&mut self, cfg: &TrainConfig, lr: f64) -> f64 {
        tch::no_grad(|| {
            let grads: Vec<Tensor> = self.params.iter().map(|p| p.grad()).collect();
            let norms: Vec<Tensor> = grads
                .iter()
                .filter(|g| g.defined())
                .map(|g| g.norm())
                .collect();
            let norm = if norms.is_empty() {
                0.0
            } else {
                Tensor::stack(&norms, 0).norm().double_value(&[])
            };
            let scale = if norm > cfg.clip_norm && norm.is_finite() {
                cfg.clip_norm / norm
            } else {
                1.0
            };
            self.t += 1;
            let bc1 = 1.0 - cfg.beta1.powi(self.t as i32);
            let bc2 = 1.0 - cfg.beta2.powi(self.t as i32);
            // p -= lr * (m / bc1) / (sqrt(v / bc2) + eps)
            //    = p + (m * -lr sqrt(bc2) / bc1) / (sqrt(v) + eps sqrt(bc2))
            let step = -lr * bc2.sqrt() / bc1;
            let eps = cfg.adam_eps * bc2.sqrt();
            for (i, (p, g)) in self.params.iter_mut().zip(&grads).enumerate() {
                if !g.defined() {
                    continue;
                }
                let g = if scale < 1.0 {
                    g * scale
                } else {
                    g.shallow_clone()
                };
                let _ = self.m[i].lerp_(&g, 1.0 - cfg.beta1);
                let _ = self.v[i].lerp_(&g.square(), 1.0 - cfg.beta2);
                let mut denom = self.v[i].sqrt();
                let _ = denom.g_add_scalar_(eps);
                let _ = p.g_mul_scalar_(1.0 - lr * cfg.weight_decay);
                let _ = p.addcdiv_(&(&self.m[i] * step), &denom);
            }
            for p in &mut self.params {
                let mut g = p.grad();
                if g.defined() {
                    let _ = g.zero_();
                }
            }
            norm
        })
    }

    fn state(&self) -> Vec<(String, Tensor)> {
        let mut out = Vec::new();
        for (i, n) in self.names.iter().enumerate() {
            out.push((format!("m.{n}"), self.m[i].to_device(Device::Cpu)));
            out.push((format!("v.{n}"), self.v[i].to_device(Device::Cpu)));
        }
        out
    }

    fn load_state(&mut self, path: &Path) -> Result<(), ModelError> {
        let stored: std::collections::HashMap<String, Tensor> = Tensor::read_safetensors(path)
            .map_err(|e| ModelError::Weights {
                path: path.to_owned(),
                cause: crate::fsutil::one_line(&e.to_string()),
            })?
            .into_iter()
            .collect();
        tch::no_grad(|| {
            for (i, n) in self.names.iter().enumerate() {
                for (prefix, dst) in [("m", &mut self.m[i]), ("v", &mut self.v[i])] {
                    let key = format!("{prefix}.{n}");
                    let src = stored.get(&key).ok_or_else(|| ModelError::Weights {
                        path: path.to_owned(),
                        cause: format!("tensor {key:?} is missing"),
                    })?;
                    if src.size() != dst.size() {
                        return Err(ModelError::Weights {
                            path: path.to_owned(),
                            cause: format!(
                                "tensor {key:?} has shape {:?}, the model has {:?}",
                                src.size(),
                                dst.size()
                            ),
                        });
                    }
                    dst.copy_(&src.to_device(dst.device()));
                }
            }
            Ok(())
        })
    }
}

/// What `trainer.json` records of a checkpoint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainerState {
    pub step: u64,
    pub samples_seen: u64,
    pub train_secs: f64,
    pub config: TrainConfig,
    /// Every logged row up to `step`.
    pub log: Vec<LossRow>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LossRow {
    pub step: u64,
    pub samples: u64,
    pub lr: f64,
    pub train_loss: f64,
    pub val_loss: Option<f64>,
    pub grad_norm: f64,
    /// Wall time of the steps since the last row, and the share of it spent waiting for data.
    pub secs: f64,
    pub data_wait_share: f64,
}

/// Progress after each step, for a progress bar.
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    pub step: u64,
    pub steps: u64,
    pub loss: f64,
    pub samples_per_sec: f64,
    pub data_wait_share: f64,
    /// Where the step's time went, seconds: waiting for the batch, the forward pass (encoder,
    /// U-Net, loss), the backward pass, the optimizer (clipping and AdamW).
    pub phase_secs: PhaseSecs,
}

/// A training step's time by phase, seconds.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct PhaseSecs {
    pub data: f64,
    pub forward: f64,
    pub backward: f64,
    pub optimizer: f64,
}

/// A training run in `out`.
#[derive(Debug)]
pub struct Trainer {
    pub out: PathBuf,
    pub vs: nn::VarStore,
    pub model: FlowModel,
    pub opt: AdamW,
    pub state: TrainerState,
    pub device: Device,
}

impl Trainer {
    /// A new run. The weights are initialised from the seed.
    pub fn new(
        out: &Path,
        model_cfg: ModelConfig,
        cfg: TrainConfig,
        device: Device,
    ) -> Result<Self, ModelError> {
        // libtorch's generator is the process's: hold it while seeding and initialising, so that
        // another thread building a model at the same time cannot draw from it in between.
        let (vs, model) = {
            let _held = super::INIT
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            tch::manual_seed(cfg.seed as i64);
            let vs = nn::VarStore::new(device);
            let model = FlowModel::new(&vs.root(), model_cfg);
            (vs, model)
        };
        let opt = AdamW::new(&vs);
        Ok(Self {
            out: out.to_owned(),
            vs,
            model,
            opt,
            state: TrainerState {
                step: 0,
                samples_seen: 0,
                train_secs: 0.0,
                config: cfg,
                log: Vec::new(),
            },
            device,
        })
    }

    /// The newest complete checkpoint under `out`, if any.
    pub fn latest_checkpoint(out: &Path) -> Option<PathBuf> {
        let dir = out.join("checkpoints");
        let mut found: Vec<PathBuf> = std::fs::read_dir(&dir)
            .ok()?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.starts_with("step-") && !n.ends_with(".tmp"))
                    && p.join("trainer.json").is_file()
            })
            .collect();
        found.sort();
        found.pop()
    }

    /// Resumes from the newest checkpoint in `out`. `steps` may extend the run (the schedule
    /// then spans the new total).
    pub fn resume(out: &Path, device: Device, steps: Option<u64>) -> Result<Self, ModelError> {
        let ckpt = Self::latest_checkpoint(out).ok_or_else(|| ModelError::Config {
            path: out.join("checkpoints"),
            cause: "no checkpoint to resume from".to_owned(),
        })?;
        let model_cfg = super::read_config(&ckpt)?;
        let state_path = ckpt.join("trainer.json");
        let text = std::fs::read_to_string(&state_path).map_err(|err| ModelError::Io {
            path: state_path.clone(),
            err,
        })?;
        let mut state: TrainerState =
            serde_json::from_str(&text).map_err(|e| ModelError::Config {
                path: state_path.clone(),
                cause: crate::fsutil::one_line(&e.to_string()),
            })?;
        if let Some(s) = steps {
            state.config.steps = s;
        }
        let mut vs = nn::VarStore::new(device);
        let model = FlowModel::new(&vs.root(), model_cfg);
        super::load_weights(&mut vs, &ckpt.join("model.safetensors"))?;
        let mut opt = AdamW::new(&vs);
        opt.load_state(&ckpt.join("optimizer.safetensors"))?;
        opt.t = state.step;
        Ok(Self {
            out: out.to_owned(),
            vs,
            model,
            opt,
            state,
            device,
        })
    }

    fn validate(&self, val: &[Batch]) -> f64 {
        let seed = self.state.config.seed ^ 0x7a11_da7e;
        let losses: Vec<f64> = tch::no_grad(|| {
            val.iter()
                .enumerate()
                .map(|(i, b)| {
                    cfm_loss(&self.model, b, seed.wrapping_add(i as u64)).double_value(&[])
                })
                .collect()
        });
        losses.iter().sum::<f64>() / losses.len().max(1) as f64
    }

    /// Trains to `config.steps`, checkpointing as configured, calling `progress` after each
    /// step. `stop` is polled between steps: a set flag checkpoints and returns.
    pub fn run(
        &mut self,
        source: &mut dyn BatchSource,
        stop: &std::sync::atomic::AtomicBool,
        progress: &mut dyn FnMut(Progress),
    ) -> Result<(), ModelError> {
        self.run_until(source, stop, None, progress)
    }

    /// [`Trainer::run`], stopping with a checkpoint after step `until` if it comes first: a
    /// run in budgeted pieces, each resumed on the same schedule and loss curve.
    pub fn run_until(
        &mut self,
        source: &mut dyn BatchSource,
        stop: &std::sync::atomic::AtomicBool,
        until: Option<u64>,
        progress: &mut dyn FnMut(Progress),
    ) -> Result<(), ModelError> {
        let cfg = self.state.config.clone();
        let last = until.map_or(cfg.steps, |u| u.min(cfg.steps));
        let data_err = |cause: String| ModelError::Torch(format!("data: {cause}"));
        let fingerprint = source.fingerprint();
        if self.state.config.data.is_empty() {
            self.state.config.data = fingerprint;
        } else if !fingerprint.is_empty() && fingerprint != self.state.config.data {
            return Err(ModelError::Torch(format!(
                "{}: the run was trained on other data (fingerprint {}, these give {}): regenerate the run's data with its committed command, or start another run",
                source.describe(),
                short(&self.state.config.data),
                short(&fingerprint)
            )));
        }
        let val = source.validation(cfg.batch).map_err(data_err)?;
        let (mut window_secs, mut window_wait, mut window_loss, mut window_n) =
            (0.0f64, 0.0f64, 0.0f64, 0u64);
        while self.state.step < last {
            if stop.load(std::sync::atomic::Ordering::SeqCst) {
                break;
            }
            let step = self.state.step;
            let started = std::time::Instant::now();
            let batch = source.train_batch(step, cfg.batch).map_err(data_err)?;
            let waited = started.elapsed().as_secs_f64();
            let batch = Batch {
                raster_u8: batch.raster_u8.to_device(self.device),
                controls: batch.controls.to_device(self.device),
            };
            let draw = cfg.seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ step;
            let t_forward = std::time::Instant::now();
            let loss = if cfg.bf16 {
                autocast_bf16(self.device, || cfm_loss(&self.model, &batch, draw))
            } else {
                cfm_loss(&self.model, &batch, draw)
            };
            let t_backward = std::time::Instant::now();
            loss.backward();
            let loss_v = loss.double_value(&[]);
            let t_optimizer = std::time::Instant::now();
            if !loss_v.is_finite() {
                return Err(ModelError::NonFinite {
                    what: "training loss",
                    step: step as usize,
                });
            }
            let last_norm = self.opt.step(&cfg, cfg.lr_at(step));
            let phase_secs = PhaseSecs {
                data: waited,
                forward: (t_backward - t_forward).as_secs_f64(),
                backward: (t_optimizer - t_backward).as_secs_f64(),
                optimizer: t_optimizer.elapsed().as_secs_f64(),
            };
            self.state.step += 1;
            self.state.samples_seen += cfg.batch as u64;
            let secs = started.elapsed().as_secs_f64();
            self.state.train_secs += secs;
            window_secs += secs;
            window_wait += waited;
            window_loss += loss_v;
            window_n += 1;
            progress(Progress {
                step: self.state.step,
                steps: cfg.steps,
                loss: loss_v,
                samples_per_sec: cfg.batch as f64 / secs.max(1e-9),
                data_wait_share: waited / secs.max(1e-9),
                phase_secs,
            });
            let s = self.state.step;
            let at_end = s == cfg.steps;
            let log_now = s.is_multiple_of(cfg.val_every.max(1)) || at_end;
            if log_now || s.is_multiple_of(50) {
                let val_loss = log_now.then(|| self.validate(&val));
                self.state.log.push(LossRow {
                    step: s,
                    samples: self.state.samples_seen,
                    lr: cfg.lr_at(step),
                    train_loss: window_loss / window_n.max(1) as f64,
                    val_loss,
                    grad_norm: last_norm,
                    secs: window_secs,
                    data_wait_share: window_wait / window_secs.max(1e-9),
                });
                (window_secs, window_wait, window_loss, window_n) = (0.0, 0.0, 0.0, 0);
            }
            if s.is_multiple_of(cfg.checkpoint_every.max(1)) || at_end || s == last {
                self.checkpoint(source)?;
            }
        }
        // Stopped by the flag between checkpoints.
        if self.state.step < last {
            self.checkpoint(source)?;
        }
        Ok(())
    }

    /// Writes `checkpoints/step-NNNNNNN/` (temp dir, then rename), prunes checkpoints that are not
    /// kept, and refreshes the model and `loss.csv` at the top of `out`.
    pub fn checkpoint(&mut self, source: &dyn BatchSource) -> Result<(), ModelError> {
        let io = |path: &Path| {
            let path = path.to_owned();
            move |err| ModelError::Io { path, err }
        };
        let dir = self.out.join("checkpoints");
        let name = format!("step-{:07}", self.state.step);
        let tmp = dir.join(format!("{name}.tmp"));
        let _ = std::fs::remove_dir_all(&tmp);
        std::fs::create_dir_all(&tmp).map_err(io(&tmp))?;
        let model_cfg = self.model_config(source);
        super::save(&tmp, &self.vs, &model_cfg)?;
        super::save_tensors(&tmp.join("optimizer.safetensors"), &self.opt.state())?;
        let json = serde_json::to_string_pretty(&self.state).expect("state serializes");
        crate::fsutil::write_atomic(&tmp.join("trainer.json"), json.as_bytes())
            .map_err(io(&tmp))?;
        let final_dir = dir.join(&name);
        let _ = std::fs::remove_dir_all(&final_dir);
        std::fs::rename(&tmp, &final_dir).map_err(io(&final_dir))?;
        // Older checkpoints that are not milestones go once a newer one is complete.
        let keep = self.state.config.keep_every.max(1);
        if let Ok(rd) = std::fs::read_dir(&dir) {
            let mut old: Vec<PathBuf> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
            old.sort();
            for p in old {
                let Some(step) = p
                    .file_name()
                    .and_then(|n| n.to_str())
                    .and_then(|n| n.strip_prefix("step-"))
                    .and_then(|n| n.parse::<u64>().ok())
                else {
                    continue;
                };
                if step < self.state.step && !step.is_multiple_of(keep) {
                    let _ = std::fs::remove_dir_all(&p);
                }
            }
        }
        super::save(&self.out, &self.vs, &model_cfg)?;
        crate::fsutil::write_atomic(
            &self.out.join("loss.csv"),
            loss_csv(&self.state.log).as_bytes(),
        )
        .map_err(io(&self.out))
    }

    /// The model's config with this run's provenance.
    pub fn model_config(&self, source: &dyn BatchSource) -> ModelConfig {
        let last = self.state.log.last();
        let (train_frames, val_frames) = source.frames();
        ModelConfig {
            train: Some(TrainInfo {
                data: source.describe(),
                train_frames,
                val_frames,
                config: self.state.config.clone(),
                steps_done: self.state.step,
                samples_seen: self.state.samples_seen,
                train_secs: (self.state.train_secs * 10.0).round() / 10.0,
                last_train_loss: last.map(|r| r.train_loss),
                last_val_loss: self.state.log.iter().rev().find_map(|r| r.val_loss),
                device: format!("{:?}", self.device),
                flowsim_version: crate::runtime::BUILD.to_owned(),
            }),
            ..self.model.config.clone()
        }
    }
}

/// Reads back what [`loss_csv`] wrote; `path` names the file in errors.
pub fn read_loss_csv(text: &str, path: &Path) -> Result<Vec<LossRow>, String> {
    let mut lines = text.lines();
    let header = lines.next().unwrap_or_default();
    if !header.starts_with("step,samples,lr,train_loss,val_loss") {
        return Err(format!(
            "{}: not a loss.csv (header {header:?})",
            path.display()
        ));
    }
    lines
        .enumerate()
        .map(|(i, line)| {
            let bad = |what: &str| format!("{} line {}: {what}: {line:?}", path.display(), i + 2);
            let f: Vec<&str> = line.split(',').collect();
            if f.len() != 8 {
                return Err(bad("8 fields expected"));
            }
            let num = |k: usize| f[k].parse::<f64>().map_err(|_| bad("not a number"));
            Ok(LossRow {
                step: f[0].parse().map_err(|_| bad("not a step"))?,
                samples: f[1].parse().map_err(|_| bad("not a sample count"))?,
                lr: num(2)?,
                train_loss: num(3)?,
                val_loss: if f[4].is_empty() { None } else { Some(num(4)?) },
                grad_norm: num(5)?,
                secs: num(6)?,
                data_wait_share: num(7)?,
            })
        })
        .collect()
}

/// The loss curve as CSV: one row per logged window.
pub fn loss_csv(rows: &[LossRow]) -> String {
    let mut s =
        String::from("step,samples,lr,train_loss,val_loss,grad_norm,secs,data_wait_share\n");
    for r in rows {
        s.push_str(&format!(
            "{},{},{:.6e},{:.6},{},{:.4},{:.3},{:.4}\n",
            r.step,
            r.samples,
            r.lr,
            r.train_loss,
            r.val_loss.map_or(String::new(), |v| format!("{v:.6}")),
            r.grad_norm,
            r.secs,
            r.data_wait_share
        ));
    }
    s
}
