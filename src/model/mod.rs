//! The paper's planner: a conditional flow-matching model that turns the 4-channel BEV raster into
//! 64 controls (acceleration, curvature) at 20 Hz.
//!
//! - [`encoder::BevEncoder`]: a CNN from the raster to a grid of spatial tokens with learned
//!   positional embeddings. It runs once per plan.
//! - [`field::VectorField`]: a 1D U-Net over the 2 x 64 control sequence (2 down-blocks, a
//!   mid-block, 2 up-blocks), conditioned on t by a sinusoidal embedding and on the tokens by
//!   cross-attention at the skip connections and in the mid-block. It runs NFE times per plan.
//! - [`solver`]: Euler, Heun and RK4 from X0 = 0 (deterministic, as in the paper).
//! - [`train`]: the CFM objective, AdamW with warmup and cosine decay, checkpoints that resume
//!   exactly.
//!
//! A model directory holds `config.json` ([`ModelConfig`]: architecture, raster, control
//! normalization, provenance) beside `model.safetensors`. Nothing here knows the simulator: the
//! raster arrives as bytes, the plan leaves as numbers.
pub mod encoder;
pub mod field;
pub mod flops;
pub mod native;
pub mod rows;
pub mod solver;
pub mod train;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use tch::{Device, Kind, Tensor, nn};

use crate::protocol::{ACCEL_MAX_MPS2, ACCEL_MIN_MPS2, HORIZON, KAPPA_MAX_PER_M};
pub use rows::Rows;

pub use native::InferencePath;
pub use solver::Solver;

pub const FORMAT: &str = "flowsim-flow-v1";

/// Held while libtorch's process-wide generator seeds and initialises a model.
pub(crate) static INIT: std::sync::Mutex<()> = std::sync::Mutex::new(());

pub use crate::protocol::Preset;

/// Maps controls between physical units and the model's [-1, 1]: a in [-3, 2] m/s^2 and kappa
/// in [-0.2, 0.2] 1/m by default. Stored in the checkpoint's config.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlNorm {
    pub accel_min_mps2: f64,
    pub accel_max_mps2: f64,
    pub kappa_max_per_m: f64,
}

impl Default for ControlNorm {
    fn default() -> Self {
        Self {
            accel_min_mps2: ACCEL_MIN_MPS2,
            accel_max_mps2: ACCEL_MAX_MPS2,
            kappa_max_per_m: KAPPA_MAX_PER_M,
        }
    }
}

impl ControlNorm {
    /// (a, kappa) in physical units -> the model's [-1, 1] (values outside the bounds map
    /// outside it).
    pub fn normalize(&self, accel_mps2: f64, kappa_per_m: f64) -> [f32; 2] {
        let mid = 0.5 * (self.accel_max_mps2 + self.accel_min_mps2);
        let half = 0.5 * (self.accel_max_mps2 - self.accel_min_mps2);
        [
            ((accel_mps2 - mid) / half) as f32,
            (kappa_per_m / self.kappa_max_per_m) as f32,
        ]
    }

    /// The inverse of [`ControlNorm::normalize`].
    pub fn denormalize(&self, z: [f32; 2]) -> (f64, f64) {
        let mid = 0.5 * (self.accel_max_mps2 + self.accel_min_mps2);
        let half = 0.5 * (self.accel_max_mps2 - self.accel_min_mps2);
        (
            mid + half * f64::from(z[0]),
            self.kappa_max_per_m * f64::from(z[1]),
        )
    }
}

/// What the encoder looks like: a stem, then stride-2 stages.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EncoderConfig {
    /// The stem's kernel and stride (a patchify convolution when > 2).
    pub stem_stride: i64,
    pub stem_channels: i64,
    /// Output channels of each stride-2 stage (a strided conv and a residual conv).
    pub stages: Vec<i64>,
    /// Token width: the stages' output is projected to it, and the U-Net attends to it.
    pub token_dim: i64,
    /// The obstacle channel's lowest lit value: a pixel of value v > 0 enters the network as
    /// `agent_floor + (1 - agent_floor) * v / 255`, so that a standing car (v = 26) is not a
    /// tenth of the ego's box. 0: v / 255, as in the models trained before it existed.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub agent_floor: f64,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

/// What the presets lift the obstacle channel to (see [`EncoderConfig::agent_floor`]). A model
/// trained on v / 255 ignored the cars ahead of it: a standing car 8 m ahead of the ego at 8 m/s
/// changed its planned acceleration by less than 0.02 m/s^2.
pub const AGENT_FLOOR: f64 = 0.5;

/// What the U-Net looks like.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FieldConfig {
    /// Channels at full length (64) and at the two coarser levels (32, 16 steps).
    pub channels: [i64; 2],
    /// Width of the time embedding.
    pub time_dim: i64,
    /// Attention heads of every cross-attention.
    pub heads: i64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelConfig {
    pub format: String,
    pub preset: Preset,
    /// The raster the model reads: `raster_px` square at `m_per_px`, 4 channels.
    pub raster_px: i64,
    pub m_per_px: f64,
    /// How the raster draws the map's edges (absent from configs written before it: snapped).
    #[serde(default = "crate::protocol::RasterEdges::legacy")]
    pub raster_edges: crate::protocol::RasterEdges,
    pub channels: i64,
    /// Controls per plan (64 at 20 Hz).
    pub horizon: i64,
    pub encoder: EncoderConfig,
    pub field: FieldConfig,
    pub norm: ControlNorm,
    /// How the weights were trained; `None` for an untrained model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub train: Option<train::TrainInfo>,
}

impl ModelConfig {
    pub fn preset(p: Preset) -> Self {
        let (encoder, field) = match p {
            // 768 -> 384 -> ... -> 6: 36 tokens.
            Preset::Paper => (
                EncoderConfig {
                    stem_stride: 2,
                    stem_channels: 32,
                    stages: vec![64, 128, 256, 384, 512, 512],
                    token_dim: 256,
                    agent_floor: AGENT_FLOOR,
                },
                FieldConfig {
                    channels: [96, 192],
                    time_dim: 128,
                    heads: 4,
                },
            ),
            // 192 -> 48 (patchify) -> 24 -> 12 -> 6: 36 tokens.
            Preset::Small => (
                EncoderConfig {
                    stem_stride: 4,
                    stem_channels: 24,
                    stages: vec![48, 64, 96],
                    token_dim: 96,
                    agent_floor: AGENT_FLOOR,
                },
                FieldConfig {
                    channels: [48, 96],
                    time_dim: 64,
                    heads: 4,
                },
            ),
            // 64 -> 16 -> 8 -> 4: 16 tokens.
            Preset::Tiny => (
                EncoderConfig {
                    stem_stride: 4,
                    stem_channels: 8,
                    stages: vec![16, 16],
                    token_dim: 16,
                    agent_floor: AGENT_FLOOR,
                },
                FieldConfig {
                    channels: [16, 32],
                    time_dim: 16,
                    heads: 2,
                },
            ),
        };
        Self {
            format: FORMAT.to_owned(),
            preset: p,
            raster_px: p.raster_px() as i64,
            m_per_px: p.m_per_px(),
            raster_edges: crate::protocol::RasterEdges::Coverage,
            channels: 4,
            horizon: HORIZON as i64,
            encoder,
            field,
            norm: ControlNorm::default(),
            train: None,
        }
    }

    /// This config at `m_per_px`: the same field of view, with the raster's side and the stem's
    /// stride scaled by the whole factor `self.m_per_px / m_per_px`, so that the grid behind the
    /// stem and every layer after it stay as they are. The stem's weights grow with the factor
    /// squared; the rest of the model, its compute after the stem and its parameters do not.
    pub fn at_resolution(mut self, m_per_px: f64) -> Result<Self, String> {
        let f = self.m_per_px / m_per_px;
        let whole = f.round();
        if !(m_per_px.is_finite() && m_per_px > 0.0 && whole >= 1.0 && (f - whole).abs() < 1e-9) {
            return Err(format!(
                "--m-per-px {m_per_px}: the {} preset's {} m/px must be a whole multiple of it (e.g. {})",
                self.preset.as_str(),
                self.m_per_px,
                self.m_per_px / 2.0
            ));
        }
        let whole = whole as i64;
        self.raster_px *= whole;
        self.m_per_px = m_per_px;
        self.encoder.stem_stride *= whole;
        Ok(self)
    }

    /// How many times finer this config's raster is than `coarse`'s, where the two differ in
    /// nothing but the resolution (see [`at_resolution`](Self::at_resolution)) and the stems
    /// are patchify convolutions (kernel = stride), so that `coarse`'s stem, each weight spread
    /// over the factor's square of finer pixels, computes the same on a raster whose blocks
    /// average to the coarse one. `None` where the two differ otherwise.
    pub fn finer_than(&self, coarse: &ModelConfig) -> Option<i64> {
        let (s, c) = (self.encoder.stem_stride, coarse.encoder.stem_stride);
        if c < 3 || s % c != 0 || s == c {
            return None;
        }
        let f = s / c;
        let same = coarse
            .clone()
            .at_resolution(coarse.m_per_px / f as f64)
            .ok()
            .is_some_and(|mut scaled| {
                scaled.train = self.train.clone();
                scaled.m_per_px = self.m_per_px;
                scaled == *self
            });
        same.then_some(f)
    }

    /// The token grid's side: the raster after the stem and every stage.
    pub fn token_side(&self) -> i64 {
        let mut s = self.raster_px / self.encoder.stem_stride;
        for _ in &self.encoder.stages {
            s = (s + 1) / 2;
        }
        s
    }

    fn check(&self, path: &Path) -> Result<(), ModelError> {
        let bad = |cause: String| ModelError::Config {
            path: path.to_owned(),
            cause,
        };
        if self.format != FORMAT {
            return Err(bad(format!(
                "format {:?}, this flowsim reads {FORMAT:?}",
                self.format
            )));
        }
        if self.horizon != HORIZON as i64 {
            return Err(bad(format!(
                "horizon {} (flowsim plans {HORIZON})",
                self.horizon
            )));
        }
        if self.raster_px < 16 || self.raster_px % self.encoder.stem_stride != 0 {
            return Err(bad(format!(
                "raster_px {} does not divide by stem_stride {}",
                self.raster_px, self.encoder.stem_stride
            )));
        }
        let f = &self.field;
        for c in f.channels {
            if c <= 0 || c % f.heads != 0 || c % 8 != 0 {
                return Err(bad(format!(
                    "U-Net width {c} must be a positive multiple of 8 and of {} heads",
                    f.heads
                )));
            }
        }
        Ok(())
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    #[error("{path}: {err}", path = path.display())]
    Io { path: PathBuf, err: std::io::Error },
    #[error("{path}: {cause}", path = path.display())]
    Config { path: PathBuf, cause: String },
    #[error("{path}: {cause}", path = path.display())]
    Weights { path: PathBuf, cause: String },
    #[error("{0}")]
    Torch(String),
    #[error("the plan has a non-finite value ({what}) at step {step}")]
    NonFinite { what: &'static str, step: usize },
}

impl From<tch::TchError> for ModelError {
    fn from(e: tch::TchError) -> Self {
        ModelError::Torch(crate::fsutil::one_line(&e.to_string()))
    }
}

/// The whole model: encoder and vector field, built under one `nn::Path`.
#[derive(Debug)]
pub struct FlowModel {
    pub config: ModelConfig,
    pub encoder: encoder::BevEncoder,
    pub field: field::VectorField,
}

impl FlowModel {
    pub fn new(p: &nn::Path, config: ModelConfig) -> Self {
        let encoder = encoder::BevEncoder::new(&(p / "encoder"), &config);
        let field = field::VectorField::new(&(p / "field"), &config);
        Self {
            config,
            encoder,
            field,
        }
    }

    /// The weights' kind: float, or bf16 after [`LoadedModel::to_bf16`] (inference only).
    pub fn kind(&self) -> Kind {
        self.encoder.kind()
    }

    /// The conditioning of a batch of rasters `[B, 4, H, W]` (u8): tokens and each attention
    /// site's keys and values, computed once per plan.
    pub fn condition(&self, raster_u8: &Tensor, rows: Rows) -> field::Context {
        let tokens = self.encoder.forward_t(raster_u8, rows);
        self.field.context(&tokens)
    }

    /// The velocity at `x` `[B, 2, 64]` and times `t_host` (one per sample).
    pub fn velocity(&self, x: &Tensor, t_host: &[f32], ctx: &field::Context) -> Tensor {
        self.field.forward(x, t_host, ctx)
    }

    /// The velocity at `x` with the time shift of `t` from `shifts` (computed there on the
    /// first visit of `t`, for one row: a linear layer's rows depend on the batch, and every row
    /// shares t), each row computing what it would alone ([`Rows::Invariant`]). For one raster,
    /// bit for bit what [`velocity`](Self::velocity) gives. For inference only: the cache does
    /// not follow the weights.
    pub fn velocity_cached(
        &self,
        x: &Tensor,
        t: f32,
        ctx: &field::Context,
        shifts: &mut TimeShifts,
    ) -> Tensor {
        if shifts.device != Some(x.device()) {
            shifts.by_time.clear();
            shifts.device = Some(x.device());
        }
        let shift = shifts
            .by_time
            .entry(t.to_bits())
            .or_insert_with(|| self.field.time_shift(&[t], x.device()));
        self.field.forward_shifted(x, shift, ctx, Rows::Invariant)
    }

    /// Plans for a batch of rasters: integrates from X0 = 0 with `solver` in `nfe` network
    /// evaluations and returns `[B, 64, 2]` normalized controls. Records no gradients.
    pub fn sample(
        &self,
        raster_u8: &Tensor,
        solver: Solver,
        nfe: usize,
    ) -> Result<Tensor, ModelError> {
        self.sample_cached(raster_u8, solver, nfe, &mut TimeShifts::default())
    }

    /// [`sample`](Self::sample) keeping the time shifts in `shifts` for the next plan: a
    /// planner visits the same times every plan.
    pub fn sample_cached(
        &self,
        raster_u8: &Tensor,
        solver: Solver,
        nfe: usize,
        shifts: &mut TimeShifts,
    ) -> Result<Tensor, ModelError> {
        let steps = solver.steps_for(nfe)?;
        if shifts.path == InferencePath::Native {
            return self.sample_native(raster_u8, solver, steps, shifts);
        }
        Ok(tch::no_grad(|| {
            let ctx = self.condition(raster_u8, Rows::Invariant);
            let b = raster_u8.size()[0];
            let x0 = Tensor::zeros(
                [b, 2, self.config.horizon],
                (self.kind(), raster_u8.device()),
            );
            let x1 = solver.integrate(x0, steps, |x, t| {
                self.velocity_cached(x, t as f32, &ctx, shifts)
            });
            x1.transpose(1, 2).to_kind(Kind::Float).contiguous()
        }))
    }

    /// [`sample_cached`](Self::sample_cached) on the native path ([`native`]): the encoder, the
    /// keys and values and the ODE's U-Net calls in plain loops, row by row.
    fn sample_native(
        &self,
        raster_u8: &Tensor,
        solver: Solver,
        steps: usize,
        cache: &mut TimeShifts,
    ) -> Result<Tensor, ModelError> {
        if raster_u8.device() != Device::Cpu || self.kind() != Kind::Float {
            return Err(ModelError::Torch(format!(
                "the native inference path plans float weights on the CPU, not {:?} on {:?}: use --inference tch",
                self.kind(),
                raster_u8.device()
            )));
        }
        if raster_u8.kind() != Kind::Uint8 {
            return Err(ModelError::Torch(format!(
                "the native inference path plans on raster bytes, not {:?}",
                raster_u8.kind()
            )));
        }
        let b = raster_u8.size()[0];
        let bytes = Vec::<u8>::try_from(raster_u8.contiguous().view([-1]))?;
        let rasters: Vec<&[u8]> = bytes
            .chunks_exact(bytes.len() / b.max(1) as usize)
            .collect();
        let plans = self.plans_native(&rasters, solver, steps, cache)?;
        Ok(Tensor::from_slice(&plans).view([b, self.config.horizon, 2]))
    }

    /// The native path's plans of raster bytes, each `[C, side, side]`: `[b, L, 2]` normalized
    /// controls, flat. The planner's per-step path: no tensor on the way.
    fn plans_native(
        &self,
        rasters: &[&[u8]],
        solver: Solver,
        steps: usize,
        cache: &mut TimeShifts,
    ) -> Result<Vec<f32>, ModelError> {
        let state = self.native_state(cache)?;
        let contexts: Vec<native::NativeContext> = rasters
            .iter()
            .map(|raster| state.condition(raster))
            .collect();
        self.ode_native(&contexts, solver, steps, cache)
    }

    /// The native path's state in `cache`, built (the weights copied out) on the first call.
    pub fn native_state<'c>(
        &self,
        cache: &'c mut TimeShifts,
    ) -> Result<&'c mut native::NativeState, ModelError> {
        if cache.native.is_none() {
            cache.native = Some(native::NativeState::new(
                native::encoder::NativeEncoder::new(self.encoder.native_parts())?,
                native::NativeField::new(self.field.native_parts())?,
            ));
        }
        Ok(cache.native.as_mut().expect("built above"))
    }

    /// The native path's ODE for each plan's conditioning: `[b, L, 2]` normalized controls,
    /// flat.
    pub fn ode_native(
        &self,
        contexts: &[native::NativeContext],
        solver: Solver,
        steps: usize,
        cache: &mut TimeShifts,
    ) -> Result<Vec<f32>, ModelError> {
        let native::NativeState {
            field,
            shifts,
            scratch,
            ..
        } = self.native_state(cache)?;
        let l = self.config.horizon as usize;
        let mut plans = Vec::with_capacity(contexts.len() * 2 * l);
        for ctx in contexts {
            let mut x = vec![0f32; 2 * l];
            native::integrate(solver, steps, &mut x, |x, t, out| {
                let shift = match shifts.entry(t.to_bits()) {
                    std::collections::btree_map::Entry::Occupied(e) => e.into_mut(),
                    std::collections::btree_map::Entry::Vacant(e) => {
                        let shift = tch::no_grad(|| self.field.time_shift(&[t], Device::Cpu));
                        e.insert(Vec::<f32>::try_from(shift.view([-1]))?)
                    }
                };
                field.forward(x, l, shift, ctx, scratch, out);
                Ok(())
            })?;
            // [2, L] channel-major -> [L, 2], as the tch path returns it.
            for i in 0..l {
                plans.push(x[i]);
                plans.push(x[l + i]);
            }
        }
        Ok(plans)
    }

    /// One plan in physical units, (a m/s^2, kappa 1/m) per step, from one raster (u8,
    /// channel-major, `4 * raster_px^2` bytes). A non-finite value is an error.
    pub fn plan(
        &self,
        raster: &[u8],
        solver: Solver,
        nfe: usize,
        device: Device,
    ) -> Result<Vec<(f64, f64)>, ModelError> {
        self.plan_cached(raster, solver, nfe, device, &mut TimeShifts::default())
    }

    /// [`plan`](Self::plan) keeping the time shifts in `shifts` across plans.
    pub fn plan_cached(
        &self,
        raster: &[u8],
        solver: Solver,
        nfe: usize,
        device: Device,
        shifts: &mut TimeShifts,
    ) -> Result<Vec<(f64, f64)>, ModelError> {
        let mut plans = self.plan_batch(&[raster], solver, nfe, device, shifts)?;
        plans.pop().expect("one raster, one plan")
    }

    /// One plan per raster, batched: row i plans the same bits as `rasters[i]` alone would
    /// (tested), so a planner server's batches leave every episode as it is. A plan with a
    /// non-finite value is an error of its own row.
    pub fn plan_batch(
        &self,
        rasters: &[&[u8]],
        solver: Solver,
        nfe: usize,
        device: Device,
        shifts: &mut TimeShifts,
    ) -> Result<Vec<PlanResult>, ModelError> {
        let n = self.config.raster_px;
        let len = (self.config.channels * n * n) as usize;
        if let Some(bad) = rasters.iter().find(|r| r.len() != len) {
            return Err(ModelError::Torch(format!(
                "a raster of {} bytes: this model takes {len} ({} channels of {n}x{n})",
                bad.len(),
                self.config.channels
            )));
        }
        let native = shifts.path == InferencePath::Native;
        let flat: Vec<f32> = if native && device == Device::Cpu && self.kind() == Kind::Float {
            self.plans_native(rasters, solver, solver.steps_for(nfe)?, shifts)?
        } else {
            // libtorch's path, and the native path's refusal of a GPU or bf16 weights.
            let b = rasters.len() as i64;
            let x = Tensor::from_slice(&rasters.concat())
                .view([b, self.config.channels, n, n])
                .to_device(device);
            let z = self
                .sample_cached(&x, solver, nfe, shifts)?
                .to_device(Device::Cpu);
            Vec::<f32>::try_from(z.view([-1]))?
        };
        let per = 2 * self.config.horizon as usize;
        Ok(flat
            .chunks_exact(per)
            .map(|plan| {
                plan.chunks_exact(2)
                    .enumerate()
                    .map(|(i, c)| {
                        if !c[0].is_finite() {
                            return Err(ModelError::NonFinite {
                                what: "acceleration",
                                step: i,
                            });
                        }
                        if !c[1].is_finite() {
                            return Err(ModelError::NonFinite {
                                what: "curvature",
                                step: i,
                            });
                        }
                        Ok(self.config.norm.denormalize([c[0], c[1]]))
                    })
                    .collect()
            })
            .collect())
    }
}

/// One row of [`FlowModel::plan_batch`]: (a m/s^2, kappa 1/m) per step, or why not.
pub type PlanResult = Result<Vec<(f64, f64)>, ModelError>;

/// What an inference path keeps across plans: which path runs ([`InferencePath`]), and the
/// U-Net's time conditioning for each time a sampler visits, by t's bits, for one row (every
/// row of a plan shares t), on one device (the solvers visit the same times every plan); on the
/// native path also its copy of the weights and its buffers. Build a new one when the weights
/// change. The default runs libtorch.
#[derive(Debug, Default)]
pub struct TimeShifts {
    path: InferencePath,
    device: Option<Device>,
    by_time: std::collections::BTreeMap<u32, Tensor>,
    native: Option<native::NativeState>,
}

impl TimeShifts {
    pub fn new(path: InferencePath) -> Self {
        Self {
            path,
            ..Default::default()
        }
    }

    pub fn path(&self) -> InferencePath {
        self.path
    }
}

/// Parameter counts: the encoder's, the U-Net's and the total.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ParamCount {
    pub encoder: i64,
    pub field: i64,
    pub total: i64,
}

pub fn param_count(vs: &nn::VarStore) -> ParamCount {
    let mut c = ParamCount {
        encoder: 0,
        field: 0,
        total: 0,
    };
    for (name, t) in vs.variables() {
        let n = t.numel() as i64;
        c.total += n;
        if name.starts_with("encoder.") {
            c.encoder += n;
        } else {
            c.field += n;
        }
    }
    c
}

/// A trained (or freshly built) model and its weights, ready to plan.
#[derive(Debug)]
pub struct LoadedModel {
    pub dir: PathBuf,
    pub vs: nn::VarStore,
    pub model: FlowModel,
    /// SHA-256 of `model.safetensors`, hex: which weights produced a result.
    pub weights_sha256: String,
}

impl LoadedModel {
    /// Plans in bf16 from now on: the weights rounded to bf16, the activations bf16 (inference
    /// only). On a GPU with bf16 units the fast path; on a CPU without them, slower (measured
    /// by `bench planner --bf16`).
    pub fn to_bf16(&mut self) {
        self.vs.bfloat16();
    }

    /// Loads `dir/config.json` and `dir/model.safetensors` onto `device`. Only JSON and
    /// safetensors are read: nothing in the directory can run code. A tensor the config does not
    /// expect, one it expects that is missing, or one of the wrong shape is a one-line error
    /// naming the tensor.
    pub fn load(dir: &Path, device: Device) -> Result<Self, ModelError> {
        let config = read_config(dir)?;
        let mut vs = nn::VarStore::new(device);
        let model = FlowModel::new(&vs.root(), config);
        let weights = dir.join("model.safetensors");
        load_weights(&mut vs, &weights)?;
        let bytes = std::fs::read(&weights).map_err(|err| ModelError::Io {
            path: weights.clone(),
            err,
        })?;
        Ok(Self {
            dir: dir.to_owned(),
            vs,
            model,
            weights_sha256: crate::fsutil::sha256_hex(&bytes),
        })
    }
}

pub fn read_config(dir: &Path) -> Result<ModelConfig, ModelError> {
    let path = dir.join("config.json");
    let text = std::fs::read_to_string(&path).map_err(|err| ModelError::Io {
        path: path.clone(),
        err,
    })?;
    let config: ModelConfig = serde_json::from_str(&text).map_err(|e| ModelError::Config {
        path: path.clone(),
        cause: crate::fsutil::one_line(&e.to_string()),
    })?;
    config.check(&path)?;
    Ok(config)
}

/// Copies the tensors of a safetensors file into `vs`, checking names and shapes first.
pub fn load_weights(vs: &mut nn::VarStore, path: &Path) -> Result<(), ModelError> {
    load_weights_finer(vs, path, 1)
}

/// The name of the stem's weights `[c_out, c_in, k, k]`.
const STEM_WEIGHT: &str = "encoder.stem.weight";

/// [`load_weights`] from a model whose raster is `factor` times coarser
/// ([`ModelConfig::finer_than`]): each stem weight is spread evenly over the `factor` x `factor`
/// finer pixels it now covers, so that the stem gives on a fine raster what the coarse stem gave
/// on that raster's block means. Every other tensor loads as it is.
pub fn load_weights_finer(
    vs: &mut nn::VarStore,
    path: &Path,
    factor: i64,
) -> Result<(), ModelError> {
    let bad = |cause: String| ModelError::Weights {
        path: path.to_owned(),
        cause,
    };
    if !path.is_file() {
        return Err(bad("no such file".to_owned()));
    }
    let mut stored =
        Tensor::read_safetensors(path).map_err(|e| bad(crate::fsutil::one_line(&e.to_string())))?;
    if factor > 1 {
        for (name, t) in stored.iter_mut() {
            if name == STEM_WEIGHT {
                let [o, c, kh, kw] = t.size()[..] else {
                    return Err(bad(format!("tensor {name:?} has shape {:?}", t.size())));
                };
                *t = t
                    .view([o, c, kh, 1, kw, 1])
                    .expand([o, c, kh, factor, kw, factor], false)
                    .reshape([o, c, kh * factor, kw * factor])
                    / (factor * factor) as f64;
            }
        }
    }
    let mut vars = vs.variables();
    let mut seen = std::collections::BTreeSet::new();
    for (name, t) in &stored {
        let Some(v) = vars.get_mut(name) else {
            return Err(bad(format!(
                "tensor {name:?} is not part of a {} model",
                "this config's"
            )));
        };
        if v.size() != t.size() {
            return Err(bad(format!(
                "tensor {name:?} has shape {:?}, the config makes {:?}",
                t.size(),
                v.size()
            )));
        }
        seen.insert(name.clone());
    }
    let mut missing: Vec<&String> = vars.keys().filter(|k| !seen.contains(*k)).collect();
    missing.sort();
    if let Some(m) = missing.first() {
        return Err(bad(format!("tensor {m:?} is missing")));
    }
    tch::no_grad(|| {
        for (name, t) in &stored {
            if let Some(v) = vars.get_mut(name) {
                v.copy_(&t.to_kind(v.kind()).to_device(v.device()));
            }
        }
    });
    Ok(())
}

/// Writes `config.json` and `model.safetensors` into `dir` atomically (each a temp file, then
/// a rename), weights first.
pub fn save(dir: &Path, vs: &nn::VarStore, config: &ModelConfig) -> Result<(), ModelError> {
    std::fs::create_dir_all(dir).map_err(|err| ModelError::Io {
        path: dir.to_owned(),
        err,
    })?;
    save_tensors(&dir.join("model.safetensors"), &sorted_variables(vs))?;
    let json = serde_json::to_string_pretty(config).expect("config serializes");
    crate::fsutil::write_atomic(&dir.join("config.json"), format!("{json}\n").as_bytes()).map_err(
        |err| ModelError::Io {
            path: dir.join("config.json"),
            err,
        },
    )
}

/// The variables by name, so files list them in one order.
pub fn sorted_variables(vs: &nn::VarStore) -> Vec<(String, Tensor)> {
    let mut v: Vec<(String, Tensor)> = vs
        .variables()
        .into_iter()
        .map(|(k, t)| (k, t.to_device(Device::Cpu)))
        .collect();
    v.sort_by(|a, b| a.0.cmp(&b.0));
    v
}

/// Writes named tensors as safetensors, atomically.
pub fn save_tensors(path: &Path, tensors: &[(String, Tensor)]) -> Result<(), ModelError> {
    let tmp = path.with_extension("safetensors.tmp");
    Tensor::write_safetensors(tensors, &tmp).map_err(|e| ModelError::Weights {
        path: tmp.clone(),
        cause: crate::fsutil::one_line(&e.to_string()),
    })?;
    std::fs::rename(&tmp, path).map_err(|err| ModelError::Io {
        path: path.to_owned(),
        err,
    })
}

/// The device `auto` picks: CUDA where present, else the CPU.
/// Readies `device` for planning: on CUDA, cuDNN's benchmark mode, which times the convolution
/// algorithms for each new input shape once and keeps the fastest (a planner sees one shape per
/// batch size). A no-op on the CPU.
pub fn prepare_inference(device: Device) {
    if device.is_cuda() {
        tch::Cuda::cudnn_set_benchmark(true);
    }
}

pub fn auto_device() -> Device {
    cuda_device().unwrap_or(Device::Cpu)
}

/// Where tensors live, as every command's `--device` names it and an evaluation's settings
/// record it (CUDA and the CPU round differently).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DeviceChoice {
    /// CUDA where libtorch finds a device, else the CPU.
    Auto,
    #[default]
    Cpu,
    /// The first GPU.
    Cuda,
}

names!(DeviceChoice { Auto => "auto", Cpu => "cpu", Cuda => "cuda" });

impl DeviceChoice {
    /// The device this stands for: `Auto` picks, and `Cuda` without a GPU is refused in one line.
    pub fn resolve(self) -> Result<DeviceChoice, String> {
        Ok(match self {
            DeviceChoice::Auto if tch::Cuda::is_available() => DeviceChoice::Cuda,
            DeviceChoice::Auto | DeviceChoice::Cpu => DeviceChoice::Cpu,
            DeviceChoice::Cuda => {
                cuda_device()?;
                DeviceChoice::Cuda
            }
        })
    }

    /// libtorch's device (`Auto` picks as [`auto_device`] does).
    pub fn tch(self) -> Device {
        match self {
            DeviceChoice::Auto => auto_device(),
            DeviceChoice::Cpu => Device::Cpu,
            DeviceChoice::Cuda => Device::Cuda(0),
        }
    }

    pub fn is_cpu(&self) -> bool {
        *self == DeviceChoice::Cpu
    }
}

/// The first CUDA device, or the one-line refusal of `--device cuda` where libtorch finds none.
pub fn cuda_device() -> Result<Device, String> {
    match tch::Cuda::is_available() {
        true => Ok(Device::Cuda(0)),
        false => {
            Err("--device cuda: libtorch finds no CUDA device (run `flowsim doctor`)".to_owned())
        }
    }
}

/// Held by the tests that build, load or train a model: building one draws its initial weights
/// from libtorch's global generator, so a seeded run's weights would depend on what another test
/// thread drew meanwhile.
#[cfg(test)]
pub(crate) fn torch_rng_lock() -> std::sync::MutexGuard<'static, ()> {
    static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

#[cfg(test)]
mod tests {
    use super::train::{Batch, BatchSource, TrainConfig, Trainer};
    use super::*;

    /// A handful of fixed samples: random rasters, smooth control sequences.
    struct Fixed {
        rasters: Vec<u8>,
        controls: Vec<f32>,
        n: usize,
        px: i64,
    }

    impl Fixed {
        fn new(cfg: &ModelConfig, n: usize) -> Self {
            let mut rng = crate::rng::SplitMix64::new(5);
            let px = cfg.raster_px;
            let rasters = (0..n * 4 * (px * px) as usize)
                .map(|_| if rng.unit() < 0.1 { 200 } else { 0 })
                .collect();
            let mut controls = Vec::new();
            for i in 0..n {
                for k in 0..HORIZON {
                    let s = (k as f32 / 64.0 + i as f32).sin();
                    controls.extend([0.5 * s, -0.3 * s]);
                }
            }
            Self {
                rasters,
                controls,
                n,
                px,
            }
        }
    }

    impl BatchSource for Fixed {
        fn train_batch(&mut self, step: u64, batch: usize) -> Result<Batch, String> {
            let idx: Vec<i64> = (0..batch as i64)
                .map(|i| (i + step as i64) % self.n as i64)
                .collect();
            let idx = Tensor::from_slice(&idx);
            let r = Tensor::from_slice(&self.rasters)
                .view([self.n as i64, 4, self.px, self.px])
                .index_select(0, &idx);
            let c = Tensor::from_slice(&self.controls)
                .view([self.n as i64, HORIZON as i64, 2])
                .index_select(0, &idx);
            Ok(Batch {
                raster_u8: r,
                controls: c,
            })
        }
        fn validation(&mut self, batch: usize) -> Result<Vec<Batch>, String> {
            Ok(vec![self.train_batch(0, batch)?])
        }
        fn describe(&self) -> String {
            "fixed".to_owned()
        }
        fn fingerprint(&self) -> String {
            format!("fixed{}", self.n)
        }
        fn frames(&self) -> (u64, u64) {
            (self.n as u64, 0)
        }
    }

    fn quick(steps: u64) -> TrainConfig {
        TrainConfig {
            steps,
            batch: 4,
            peak_lr: 3e-3,
            val_every: 1_000,
            checkpoint_every: 1_000,
            seed: 3,
            ..Default::default()
        }
    }

    fn never() -> std::sync::atomic::AtomicBool {
        std::sync::atomic::AtomicBool::new(false)
    }

    #[test]
    fn cpu_autocast_runs_the_layers_in_bf16_inside_and_float_after() {
        let _rng = super::torch_rng_lock();
        let vs = nn::VarStore::new(Device::Cpu);
        let conv = nn::conv2d(vs.root(), 4, 8, 3, Default::default());
        let x = Tensor::randn([1, 4, 8, 8], (Kind::Float, Device::Cpu));
        let inside = train::autocast_bf16(Device::Cpu, || x.apply(&conv));
        assert_eq!(inside.kind(), Kind::BFloat16);
        assert_eq!(
            x.apply(&conv).kind(),
            Kind::Float,
            "autocast ends with the closure"
        );
        let (on, why) = train::Bf16::Auto.resolve(Device::Cpu);
        let (_, amx, avx512) = crate::runtime::cpu_bf16_units();
        assert_eq!(on, amx || avx512, "{why}");
        assert!(why.starts_with("--bf16 auto: "), "{why}");
        assert!(train::Bf16::On.resolve(Device::Cpu).0);
        assert!(!train::Bf16::Off.resolve(Device::Cpu).0);
    }

    #[test]
    fn a_bf16_run_learns_what_the_float_run_learns_on_the_same_steps() {
        let _rng = super::torch_rng_lock();
        tch::set_num_threads(1);
        let cfg = ModelConfig::preset(Preset::Tiny);
        let mut curves = Vec::new();
        for bf16 in [false, true] {
            let mut src = Fixed::new(&cfg, 4);
            let dir = tempfile::tempdir().expect("tempdir");
            let run = TrainConfig { bf16, ..quick(200) };
            let mut t = Trainer::new(dir.path(), cfg.clone(), run, Device::Cpu).expect("trainer");
            let mut losses = Vec::new();
            t.run(&mut src, &never(), &mut |p| losses.push(p.loss))
                .expect("train");
            curves.push(losses);
        }
        let mean = |l: &[f64]| l.iter().sum::<f64>() / l.len() as f64;
        let (float, half) = (&curves[0], &curves[1]);
        assert_ne!(float, half, "bf16 rounds differently");
        // The same draws: both curves fall alike, and the last 40 steps agree within 15%.
        let (f_end, h_end) = (mean(&float[160..]), mean(&half[160..]));
        assert!(mean(&float[..20]) / f_end >= 4.0, "float {f_end:.4}");
        assert!(mean(&half[..20]) / h_end >= 4.0, "bf16 {h_end:.4}");
        assert!(
            (h_end / f_end - 1.0).abs() <= 0.15,
            "float {f_end:.4}, bf16 {h_end:.4}"
        );
    }

    #[test]
    fn a_finer_raster_started_from_a_coarse_model_plans_what_it_planned_on_the_block_means() {
        let _rng = super::torch_rng_lock();
        tch::set_num_threads(1);
        let coarse = ModelConfig::preset(Preset::Tiny);
        let fine = coarse.clone().at_resolution(1.0).expect("2 m/px halves");
        assert_eq!((fine.raster_px, fine.encoder.stem_stride), (128, 8));
        assert_eq!(fine.token_side(), coarse.token_side());
        assert_eq!(fine.finer_than(&coarse), Some(2));
        assert_eq!(coarse.finer_than(&coarse), None);
        let other = ModelConfig {
            horizon: 32,
            ..coarse.clone()
        };
        assert_eq!(
            fine.finer_than(&other),
            None,
            "differs beyond the resolution"
        );
        let err = coarse
            .clone()
            .at_resolution(0.75)
            .expect_err("2 / 0.75 is not whole");
        assert!(
            err.contains("--m-per-px 0.75") && err.contains("e.g. 1"),
            "{err}"
        );
        assert!(
            coarse.clone().at_resolution(4.0).is_err(),
            "coarser is refused"
        );

        let dir = tempfile::tempdir().expect("tempdir");
        let vs = nn::VarStore::new(Device::Cpu);
        let a = FlowModel::new(&vs.root(), coarse.clone());
        save(dir.path(), &vs, &coarse).expect("save");
        let mut fine_vs = nn::VarStore::new(Device::Cpu);
        let b = FlowModel::new(&fine_vs.root(), fine.clone());
        let weights = dir.path().join("model.safetensors");
        assert!(
            load_weights(&mut fine_vs, &weights).is_err(),
            "the stem's shape differs"
        );
        load_weights_finer(&mut fine_vs, &weights, 2).expect("spread stem");
        // Every coarse pixel drawn as 2 x 2 fine ones: their mean is the coarse pixel.
        let (pc, pf) = (coarse.raster_px as usize, fine.raster_px as usize);
        let raster = &Fixed::new(&coarse, 1).rasters;
        let mut up = vec![0u8; 4 * pf * pf];
        for (i, v) in up.iter_mut().enumerate() {
            let (c, r, col) = (i / (pf * pf), (i / pf) % pf, i % pf);
            *v = raster[(c * pc + r / 2) * pc + col / 2];
        }
        let want = a.plan(raster, Solver::Euler, 4, Device::Cpu).expect("plan");
        let got = b.plan(&up, Solver::Euler, 4, Device::Cpu).expect("plan");
        let worst = want
            .iter()
            .zip(&got)
            .map(|(x, y)| (x.0 - y.0).abs().max((x.1 - y.1).abs()))
            .fold(0f64, f64::max);
        assert!(worst < 1e-4, "plans differ by {worst:.2e}");
    }

    #[test]
    fn the_tiny_preset_overfits_a_handful_of_samples() {
        let _rng = super::torch_rng_lock();
        tch::set_num_threads(1);
        let cfg = ModelConfig::preset(Preset::Tiny);
        let mut src = Fixed::new(&cfg, 4);
        let dir = tempfile::tempdir().expect("tempdir");
        let mut t = Trainer::new(dir.path(), cfg, quick(400), Device::Cpu).expect("trainer");
        let mut losses = Vec::new();
        t.run(&mut src, &never(), &mut |p| losses.push(p.loss))
            .expect("train");
        let first: f64 = losses[..20].iter().sum::<f64>() / 20.0;
        let last: f64 = losses[losses.len() - 20..].iter().sum::<f64>() / 20.0;
        assert!(first / last >= 10.0, "loss {first:.4} -> {last:.4}");
    }

    #[test]
    fn the_same_raster_gives_bit_identical_plans_and_a_checkpoint_round_trip_keeps_them() {
        let _rng = super::torch_rng_lock();
        tch::set_num_threads(1);
        let cfg = ModelConfig::preset(Preset::Tiny);
        let mut src = Fixed::new(&cfg, 2);
        let dir = tempfile::tempdir().expect("tempdir");
        let mut t = Trainer::new(dir.path(), cfg.clone(), quick(5), Device::Cpu).expect("trainer");
        t.run(&mut src, &never(), &mut |_| {}).expect("train");
        let n = (4 * cfg.raster_px * cfg.raster_px) as usize;
        let raster = &src.rasters[..n];
        let a = t
            .model
            .plan(raster, Solver::Euler, 10, Device::Cpu)
            .expect("plan");
        let b = t
            .model
            .plan(raster, Solver::Euler, 10, Device::Cpu)
            .expect("plan");
        assert_eq!(a, b);
        assert_eq!(a.len(), HORIZON);
        let loaded = LoadedModel::load(dir.path(), Device::Cpu).expect("load");
        let c = loaded
            .model
            .plan(raster, Solver::Euler, 10, Device::Cpu)
            .expect("plan");
        assert_eq!(a, c, "the saved model plans what the trained one did");
        for s in [Solver::Heun, Solver::Rk4] {
            assert!(loaded.model.plan(raster, s, 4, Device::Cpu).is_ok());
        }
        // The planner's path keeps the time shifts across plans, and plans the same bits,
        // the first time and the next, for every solver.
        let mut shifts = TimeShifts::default();
        for (s, nfe) in [(Solver::Euler, 10), (Solver::Heun, 4), (Solver::Rk4, 8)] {
            let plain = loaded
                .model
                .plan(raster, s, nfe, Device::Cpu)
                .expect("plan");
            for _ in 0..2 {
                let kept = loaded
                    .model
                    .plan_cached(raster, s, nfe, Device::Cpu, &mut shifts)
                    .expect("plan");
                assert_eq!(plain, kept, "{s:?}");
            }
        }
    }

    /// The shipped weights: building a model draws from libtorch's global generator, which the
    /// tests that seed it and train share.
    fn shipped() -> LoadedModel {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/flow_small");
        LoadedModel::load(&dir, Device::Cpu).expect("shipped model")
    }

    #[test]
    fn a_row_of_a_batch_plans_the_bits_it_plans_alone() {
        let _rng = super::torch_rng_lock();
        tch::set_num_threads(1);
        // The shipped weights: building a model draws from libtorch's global generator, which
        // the tests that seed it and train share.
        let loaded = shipped();
        let model = &loaded.model;
        let cfg = model.config.clone();
        let src = Fixed::new(&cfg, 5);
        let n = (4 * cfg.raster_px * cfg.raster_px) as usize;
        let rasters: Vec<&[u8]> = src.rasters.chunks_exact(n).collect();
        let mut shifts = TimeShifts::default();
        for (s, nfe) in [(Solver::Euler, 10), (Solver::Heun, 4)] {
            let alone: Vec<_> = rasters
                .iter()
                .map(|r| model.plan(r, s, nfe, Device::Cpu).expect("plan"))
                .collect();
            for b in 1..=rasters.len() {
                let batched: Vec<_> = model
                    .plan_batch(&rasters[..b], s, nfe, Device::Cpu, &mut shifts)
                    .expect("plan")
                    .into_iter()
                    .map(|p| p.expect("finite"))
                    .collect();
                assert_eq!(batched, alone[..b], "{s:?}, batch {b}");
            }
        }
        let raster = [0u8; 10];
        let short = &raster[..];
        let e = model
            .plan_batch(&[short], Solver::Euler, 1, Device::Cpu, &mut shifts)
            .expect_err("a short raster");
        assert!(e.to_string().contains("10 bytes"), "{e}");
    }

    #[test]
    fn the_native_path_plans_within_1e4_of_the_range_of_libtorch_and_the_same_bits_each_time() {
        let _rng = super::torch_rng_lock();
        tch::set_num_threads(1);
        let loaded = shipped();
        let model = &loaded.model;
        let cfg = model.config.clone();
        let mut all = Fixed::new(&cfg, 3).rasters;
        all.extend(structured_rasters(cfg.raster_px as usize));
        let n = (4 * cfg.raster_px * cfg.raster_px) as usize;
        let rasters: Vec<&[u8]> = all.chunks_exact(n).collect();
        let accel_range = cfg.norm.accel_max_mps2 - cfg.norm.accel_min_mps2;
        let kappa_range = 2.0 * cfg.norm.kappa_max_per_m;
        let mut worst = (0f64, 0f64);
        for (s, nfe) in [
            (Solver::Euler, 1),
            (Solver::Euler, 10),
            (Solver::Heun, 4),
            (Solver::Rk4, 8),
        ] {
            let mut tch_cache = TimeShifts::new(InferencePath::Tch);
            let mut native = TimeShifts::new(InferencePath::Native);
            let reference = model
                .plan_batch(&rasters, s, nfe, Device::Cpu, &mut tch_cache)
                .expect("tch plans");
            let got = model
                .plan_batch(&rasters, s, nfe, Device::Cpu, &mut native)
                .expect("native plans");
            // Again with the same cache, and each raster alone with a fresh one: the same bits.
            let again = model
                .plan_batch(&rasters, s, nfe, Device::Cpu, &mut native)
                .expect("native plans");
            for (i, raster) in rasters.iter().enumerate() {
                let alone = model
                    .plan_cached(
                        raster,
                        s,
                        nfe,
                        Device::Cpu,
                        &mut TimeShifts::new(InferencePath::Native),
                    )
                    .expect("native plan");
                let want = reference[i].as_ref().expect("finite");
                let have = got[i].as_ref().expect("finite");
                assert_eq!(
                    have,
                    again[i].as_ref().expect("finite"),
                    "{s:?} {nfe}: row {i} again"
                );
                assert_eq!(have, &alone, "{s:?} {nfe}: row {i} alone");
                for ((a, k), (na, nk)) in want.iter().zip(have) {
                    worst.0 = worst.0.max((a - na).abs() / accel_range);
                    worst.1 = worst.1.max((k - nk).abs() / kappa_range);
                }
            }
        }
        // Printed so that a run with --no-capture shows the margin, not only a pass.
        eprintln!(
            "native against libtorch: acceleration {:.2e}, curvature {:.2e} of the range",
            worst.0, worst.1
        );
        assert!(
            worst.0 < 1e-4 && worst.1 < 1e-4,
            "native against libtorch, largest difference as a share of the range: acceleration {:.2e}, curvature {:.2e}",
            worst.0,
            worst.1
        );
    }

    /// Rasters with the structure of real ones: a road band, a route line, cars at the agent
    /// floor's low values and the ego at 255, a light's stop line.
    fn structured_rasters(px: usize) -> Vec<u8> {
        let mut all = Vec::new();
        for k in 0..3usize {
            let mut r = vec![0u8; 4 * px * px];
            let at = |c: usize, y: usize, x: usize| (c * px + y) * px + x;
            for y in 0..px {
                for x in 0..px {
                    let across =
                        (x as f64 - px as f64 / 2.0 - 10.0 * (y as f64 / 30.0 + k as f64).sin())
                            .abs();
                    if across < 12.0 {
                        r[at(1, y, x)] = 255;
                    } else if across < 13.0 {
                        r[at(1, y, x)] = 128;
                    }
                    if across < 0.7 {
                        r[at(2, y, x)] = 255;
                    }
                }
            }
            for (cy, cx, v) in [
                (px / 2, px / 2, 255u8),
                (px / 3, px / 2 + 3, 26),
                (px / 5 + 7 * k, px / 2 - 4, 90),
            ] {
                for y in cy - 2..cy + 3 {
                    for x in cx - 1..cx + 2 {
                        r[at(0, y, x)] = v;
                    }
                }
            }
            for x in px / 2 - 10..px / 2 + 10 {
                r[at(3, px / 4, x)] = 200;
            }
            all.extend(r);
        }
        all
    }

    #[test]
    fn the_native_encoder_gives_libtorchs_tokens_within_float_rounding() {
        let _rng = super::torch_rng_lock();
        tch::set_num_threads(1);
        let loaded = shipped();
        let model = &loaded.model;
        let cfg = model.config.clone();
        let px = cfg.raster_px as usize;
        let n = 4 * px * px;
        let mut rasters = Fixed::new(&cfg, 2).rasters;
        rasters.extend(structured_rasters(px));
        let mut cache = TimeShifts::new(InferencePath::Native);
        let mut worst = 0f64;
        for raster in rasters.chunks_exact(n) {
            let t = Tensor::from_slice(raster).view([1, 4, px as i64, px as i64]);
            // [1, N, D] -> [D, N], the native layout.
            let want: Vec<f32> = tch::no_grad(|| {
                Vec::try_from(
                    model
                        .encoder
                        .forward_t(&t, Rows::Invariant)
                        .get(0)
                        .transpose(0, 1)
                        .contiguous()
                        .view([-1]),
                )
            })
            .expect("f32 tokens");
            let state = model.native_state(&mut cache).expect("native state");
            let mut tokens = Vec::new();
            let count = state
                .encoder
                .forward(raster, &mut state.encoder_scratch, &mut tokens);
            assert_eq!(count * cfg.encoder.token_dim as usize, want.len());
            let scale = want.iter().fold(0f32, |m, v| m.max(v.abs()));
            for (a, b) in want.iter().zip(&tokens) {
                worst = worst.max(f64::from((a - b).abs() / scale));
            }
        }
        eprintln!("native tokens against libtorch: {worst:.2e} of the largest token");
        assert!(
            worst < 1e-5,
            "largest token difference, as a share of the largest token: {worst:.2e}"
        );
    }

    #[test]
    fn the_native_path_refuses_bf16_weights_in_one_line() {
        let _rng = super::torch_rng_lock();
        let LoadedModel { mut vs, model, .. } = shipped();
        vs.bfloat16();
        let raster = vec![0u8; (4 * model.config.raster_px * model.config.raster_px) as usize];
        let e = model
            .plan_cached(
                &raster,
                Solver::Euler,
                1,
                Device::Cpu,
                &mut TimeShifts::new(InferencePath::Native),
            )
            .expect_err("bf16 on the native path");
        assert!(e.to_string().contains("--inference tch"), "{e}");
    }

    #[test]
    fn a_bf16_model_plans_finite_controls_near_the_float_ones() {
        let _rng = super::torch_rng_lock();
        tch::set_num_threads(1);
        // The shipped weights: an untrained network's outputs depend on the global seed, and
        // bf16 may take them anywhere.
        let LoadedModel { mut vs, model, .. } = shipped();
        let cfg = model.config.clone();
        let src = Fixed::new(&cfg, 1);
        let float = model
            .plan(&src.rasters, Solver::Euler, 4, Device::Cpu)
            .expect("plan");
        vs.bfloat16();
        assert_eq!(model.kind(), Kind::BFloat16);
        let half = model
            .plan(&src.rasters, Solver::Euler, 4, Device::Cpu)
            .expect("bf16 plan");
        assert_eq!(half.len(), HORIZON);
        let accel_range = cfg.norm.accel_max_mps2 - cfg.norm.accel_min_mps2;
        let kappa_range = 2.0 * cfg.norm.kappa_max_per_m;
        // bf16 keeps 8 bits of mantissa: the shipped model's plan moved by at most 0.016 m/s^2
        // and 0.0006 1/m on this raster when this test was written.
        for ((a, k), (ha, hk)) in float.iter().zip(&half) {
            assert!(
                (a - ha).abs() < 0.02 * accel_range,
                "accel {a} in float, {ha} in bf16"
            );
            assert!(
                (k - hk).abs() < 0.01 * kappa_range,
                "kappa {k} in float, {hk} in bf16"
            );
        }
        assert_ne!(float, half, "bf16 rounds differently");
    }

    #[test]
    fn a_resumed_run_continues_the_same_loss_curve() {
        let _rng = super::torch_rng_lock();
        tch::set_num_threads(1);
        let cfg = ModelConfig::preset(Preset::Tiny);
        let whole = tempfile::tempdir().expect("tempdir");
        let mut src = Fixed::new(&cfg, 3);
        let mut straight = Vec::new();
        let mut t = Trainer::new(whole.path(), cfg.clone(), quick(8), Device::Cpu).expect("t");
        t.run(&mut src, &never(), &mut |p| straight.push(p.loss))
            .expect("train");

        // In budgeted pieces: stopped after step 5 (run_until), resumed to the end.
        let pieces = tempfile::tempdir().expect("tempdir");
        let mut pieced = Vec::new();
        let mut t = Trainer::new(pieces.path(), cfg.clone(), quick(8), Device::Cpu).expect("t");
        t.run_until(&mut src, &never(), Some(5), &mut |p| pieced.push(p.loss))
            .expect("to step 5");
        assert_eq!(pieced.len(), 5);
        drop(t);
        let mut t = Trainer::resume(pieces.path(), Device::Cpu, None).expect("resume");
        assert_eq!(t.state.step, 5);
        t.run(&mut src, &never(), &mut |p| pieced.push(p.loss))
            .expect("the rest");
        assert_eq!(straight, pieced);

        let split = tempfile::tempdir().expect("tempdir");
        let mut resumed = Vec::new();
        let mut t = Trainer::new(split.path(), cfg, quick(8), Device::Cpu).expect("t");
        let stop = never();
        t.run(&mut src, &stop, &mut |p| {
            resumed.push(p.loss);
            if p.step == 3 {
                stop.store(true, std::sync::atomic::Ordering::SeqCst);
            }
        })
        .expect("first half");
        assert_eq!(resumed.len(), 3);
        drop(t);
        let mut t = Trainer::resume(split.path(), Device::Cpu, None).expect("resume");
        assert_eq!(t.state.step, 3);
        t.run(&mut src, &never(), &mut |p| resumed.push(p.loss))
            .expect("second half");
        assert_eq!(straight, resumed);
    }

    #[test]
    fn a_resumed_run_refuses_other_data_in_one_line() {
        let _rng = super::torch_rng_lock();
        tch::set_num_threads(1);
        let cfg = ModelConfig::preset(Preset::Tiny);
        let dir = tempfile::tempdir().expect("tempdir");
        let mut t = Trainer::new(dir.path(), cfg, quick(4), Device::Cpu).expect("t");
        t.run_until(
            &mut Fixed::new(&t.model.config, 3),
            &never(),
            Some(2),
            &mut |_| {},
        )
        .expect("to step 2");
        drop(t);
        let mut t = Trainer::resume(dir.path(), Device::Cpu, None).expect("resume");
        assert_eq!(t.state.config.data, "fixed3");
        let other = Fixed::new(&t.model.config, 4);
        let e = t
            .run(&mut { other }, &never(), &mut |_| {})
            .expect_err("other data")
            .to_string();
        assert!(
            e.contains("trained on other data") && !e.contains('\n'),
            "{e}"
        );
        assert_eq!(t.state.step, 2);
        // The same data resume.
        t.run(&mut Fixed::new(&t.model.config, 3), &never(), &mut |_| {})
            .expect("the same data");
        assert_eq!(t.state.step, 4);
    }

    #[test]
    fn a_checkpoint_whose_tensors_do_not_match_its_config_names_the_tensor() {
        let _rng = super::torch_rng_lock();
        let dir = tempfile::tempdir().expect("tempdir");
        let _held = INIT
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let vs = nn::VarStore::new(Device::Cpu);
        let cfg = ModelConfig::preset(Preset::Tiny);
        let _m = FlowModel::new(&vs.root(), cfg.clone());
        save(dir.path(), &vs, &cfg).expect("save");
        // The same weights under a config with a wider U-Net.
        let mut wider = cfg.clone();
        wider.field.channels = [16, 48];
        let json = serde_json::to_string(&wider).expect("json");
        std::fs::write(dir.path().join("config.json"), json).expect("write");
        let e = LoadedModel::load(dir.path(), Device::Cpu)
            .expect_err("refused")
            .to_string();
        assert!(
            e.contains("model.safetensors") && e.contains("tensor \"field."),
            "{e}"
        );
        assert_eq!(e.lines().count(), 1);
    }

    #[test]
    fn the_paper_preset_runs_a_few_training_steps_on_the_cpu() {
        let _rng = super::torch_rng_lock();
        let cfg = ModelConfig::preset(Preset::Paper);
        let mut src = Fixed::new(&cfg, 2);
        let dir = tempfile::tempdir().expect("tempdir");
        let mut run = quick(2);
        run.batch = 2;
        let mut t = Trainer::new(dir.path(), cfg, run, Device::Cpu).expect("trainer");
        let mut losses = Vec::new();
        t.run(&mut src, &never(), &mut |p| losses.push(p.loss))
            .expect("train");
        assert_eq!(losses.len(), 2);
        assert!(losses.iter().all(|l| l.is_finite()), "{losses:?}");
    }

    #[test]
    fn the_presets_have_the_papers_shape() {
        let _rng = super::torch_rng_lock();
        for (p, lo, hi) in [
            (Preset::Paper, 13_500_000, 16_500_000),
            (Preset::Small, 200_000, 3_000_000),
        ] {
            let _held = INIT
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            let vs = nn::VarStore::new(Device::Cpu);
            let cfg = ModelConfig::preset(p);
            let _m = FlowModel::new(&vs.root(), cfg);
            let c = param_count(&vs);
            assert!((lo..=hi).contains(&c.total), "{p:?}: {c:?}");
            if p == Preset::Paper {
                let share = c.encoder as f64 / c.total as f64;
                assert!(
                    (0.80..=0.90).contains(&share),
                    "{c:?}: CNN share {share:.3}"
                );
            }
        }
    }
}
