//! The BEV encoder: raster `[B, 4, H, W]` (u8) -> tokens `[B, N, D]`.
//!
//! A stem (a patchify convolution on the CPU presets, so the first layer does not run at full
//! resolution) and stride-2 stages of a strided 3x3 convolution and a residual 3x3 convolution,
//! each with group norm and SiLU. The last grid (6 x 6 on the paper and small presets) is
//! projected to the token width and gets a learned positional embedding per cell.
use tch::{Kind, Tensor, nn, nn::Module};

use super::ModelConfig;

/// Group norm with at most 8 groups that divide `c`.
pub(crate) fn groups(c: i64) -> i64 {
    (1..=8).rev().find(|g| c % g == 0).unwrap_or(1)
}

#[derive(Debug)]
struct Stage {
    down: nn::Conv2D,
    down_norm: nn::GroupNorm,
    res: nn::Conv2D,
    res_norm: nn::GroupNorm,
}

impl Stage {
    fn new(p: &nn::Path, c_in: i64, c_out: i64) -> Self {
        let down_cfg = nn::ConvConfig {
            stride: 2,
            padding: 1,
            ..Default::default()
        };
        let res_cfg = nn::ConvConfig {
            padding: 1,
            ..Default::default()
        };
        Self {
            down: nn::conv2d(p / "down", c_in, c_out, 3, down_cfg),
            down_norm: nn::group_norm(p / "down_norm", groups(c_out), c_out, Default::default()),
            res: nn::conv2d(p / "res", c_out, c_out, 3, res_cfg),
            res_norm: nn::group_norm(p / "res_norm", groups(c_out), c_out, Default::default()),
        }
    }

    fn forward(&self, x: &Tensor) -> Tensor {
        let x = self.down_norm.forward(&self.down.forward(x)).silu();
        let r = self.res_norm.forward(&self.res.forward(&x)).silu();
        x + r
    }
}

#[derive(Debug)]
pub struct BevEncoder {
    stem: nn::Conv2D,
    stem_norm: nn::GroupNorm,
    stages: Vec<Stage>,
    proj: nn::Linear,
    /// `[N, D]`: one embedding per grid cell.
    pos: Tensor,
}

impl BevEncoder {
    pub fn new(p: &nn::Path, cfg: &ModelConfig) -> Self {
        let e = &cfg.encoder;
        let k = e.stem_stride.max(3);
        let stem_cfg = nn::ConvConfig {
            stride: e.stem_stride,
            // A 3x3 stride-2 stem pads by 1; a patchify stem (kernel = stride) needs none.
            padding: if k > e.stem_stride { 1 } else { 0 },
            ..Default::default()
        };
        let stem = nn::conv2d(p / "stem", cfg.channels, e.stem_channels, k, stem_cfg);
        let stem_norm = nn::group_norm(
            p / "stem_norm",
            groups(e.stem_channels),
            e.stem_channels,
            Default::default(),
        );
        let mut stages = Vec::new();
        let mut c = e.stem_channels;
        for (i, c_out) in e.stages.iter().enumerate() {
            stages.push(Stage::new(&(p / format!("stage{i}")), c, *c_out));
            c = *c_out;
        }
        let proj = nn::linear(p / "proj", c, e.token_dim, Default::default());
        let n = cfg.token_side() * cfg.token_side();
        let pos = p.var(
            "pos",
            &[n, e.token_dim],
            nn::Init::Randn {
                mean: 0.0,
                stdev: 0.02,
            },
        );
        Self {
            stem,
            stem_norm,
            stages,
            proj,
            pos,
        }
    }

    /// Raster `[B, C, H, W]` u8 (or float in [0, 255]) -> tokens `[B, N, D]`.
    pub fn forward_t(&self, raster: &Tensor, _train: bool) -> Tensor {
        let x = raster.to_kind(Kind::Float) / 255.0;
        let mut x = self.stem_norm.forward(&self.stem.forward(&x)).silu();
        for s in &self.stages {
            x = s.forward(&x);
        }
        // [B, C, h, w] -> [B, h*w, C] -> [B, N, D]
        let x = x.flatten(2, 3).transpose(1, 2);
        self.proj.forward(&x) + &self.pos
    }
}
