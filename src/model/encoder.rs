//! The BEV encoder: raster `[B, 4, H, W]` (u8) -> tokens `[B, N, D]`.
//!
//! A stem (a patchify convolution on the CPU presets, so the first layer does not run at full
//! resolution) and stride-2 stages of a strided 3x3 convolution and a residual 3x3 convolution,
//! each with group norm and SiLU. The last grid (6 x 6 on the paper and small presets) is
//! projected to the token width and gets a learned positional embedding per cell.
use tch::{Kind, Tensor, nn, nn::Module};

use super::ModelConfig;
use super::rows::{self, Rows};

/// Group norm with at most 8 groups that divide `c`.
pub(crate) fn groups(c: i64) -> i64 {
    (1..=8).rev().find(|g| c % g == 0).unwrap_or(1)
}

#[derive(Debug)]
struct Stage {
    down: rows::Conv<[i64; 2]>,
    down_norm: nn::GroupNorm,
    res: rows::Conv<[i64; 2]>,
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
            down: rows::conv2d(p / "down", c_in, c_out, 3, down_cfg),
            down_norm: nn::group_norm(p / "down_norm", groups(c_out), c_out, Default::default()),
            res: rows::conv2d(p / "res", c_out, c_out, 3, res_cfg),
            res_norm: nn::group_norm(p / "res_norm", groups(c_out), c_out, Default::default()),
        }
    }

    fn forward(&self, x: &Tensor, rows: Rows) -> Tensor {
        let x = self.down_norm.forward(&self.down.forward(x, rows)).silu();
        let r = self.res_norm.forward(&self.res.forward(&x, rows)).silu();
        x + r
    }
}

/// Raster bytes -> the network's input in [0, 1]: v / 255, with the obstacle channel's lit pixels
/// lifted to at least `agent_floor` ([`super::EncoderConfig::agent_floor`]).
pub(crate) fn network_input(raster: &Tensor, agent_floor: f64) -> Tensor {
    let x = raster.to_kind(Kind::Float) / 255.0;
    if agent_floor <= 0.0 {
        return x;
    }
    let obstacles = x.narrow(1, 0, 1);
    let lifted =
        (&obstacles * (1.0 - agent_floor) + agent_floor) * obstacles.gt(0.0).to_kind(Kind::Float);
    Tensor::cat(&[lifted, x.narrow(1, 1, x.size()[1] - 1)], 1)
}

/// One stage's layers, for [`super::native::encoder`].
#[derive(Debug, Clone, Copy)]
pub(super) struct StageParts<'a> {
    pub down: &'a rows::Conv<[i64; 2]>,
    pub down_norm: &'a nn::GroupNorm,
    pub res: &'a rows::Conv<[i64; 2]>,
    pub res_norm: &'a nn::GroupNorm,
}

/// The encoder's layers, for [`super::native::encoder`].
#[derive(Debug, Clone)]
pub(super) struct EncoderParts<'a> {
    pub stem: &'a rows::Conv<[i64; 2]>,
    pub stem_norm: &'a nn::GroupNorm,
    pub stages: Vec<StageParts<'a>>,
    pub proj: &'a nn::Linear,
    pub pos: &'a Tensor,
    pub agent_floor: f64,
}

#[derive(Debug)]
pub struct BevEncoder {
    stem: rows::Conv<[i64; 2]>,
    stem_norm: nn::GroupNorm,
    stages: Vec<Stage>,
    proj: nn::Linear,
    /// `[N, D]`: one embedding per grid cell.
    pos: Tensor,
    agent_floor: f64,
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
        let stem = rows::conv2d(p / "stem", cfg.channels, e.stem_channels, k, stem_cfg);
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
            agent_floor: e.agent_floor,
        }
    }

    pub fn kind(&self) -> Kind {
        self.stem.kind()
    }

    /// The layers, for [`super::native::encoder`].
    pub(super) fn native_parts(&self) -> EncoderParts<'_> {
        EncoderParts {
            stem: &self.stem,
            stem_norm: &self.stem_norm,
            stages: self
                .stages
                .iter()
                .map(|s| StageParts {
                    down: &s.down,
                    down_norm: &s.down_norm,
                    res: &s.res,
                    res_norm: &s.res_norm,
                })
                .collect(),
            proj: &self.proj,
            pos: &self.pos,
            agent_floor: self.agent_floor,
        }
    }

    /// Raster `[B, C, H, W]` u8 (or float in [0, 255]) -> tokens `[B, N, D]`.
    pub fn forward_t(&self, raster: &Tensor, rows: Rows) -> Tensor {
        let x = network_input(raster, self.agent_floor).to_kind(self.stem.kind());
        let mut x = self.stem_norm.forward(&self.stem.forward(&x, rows)).silu();
        for s in &self.stages {
            x = s.forward(&x, rows);
        }
        // [B, C, h, w] -> [B, h*w, C] -> [B, N, D]
        let x = x.flatten(2, 3).transpose(1, 2);
        self.proj.forward(&x) + &self.pos
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(got: &[f32], want: &[f64]) -> bool {
        got.len() == want.len()
            && got
                .iter()
                .zip(want)
                .all(|(g, w)| (f64::from(*g) - w).abs() < 1e-6)
    }

    #[test]
    fn the_agent_floor_lifts_lit_obstacle_pixels_and_nothing_else() {
        // [1, 4, 1, 3]: per channel the values 0, 26 (a standing car) and 255 (the ego).
        let bytes: Vec<u8> = [0u8, 26, 255].repeat(4);
        let raster = Tensor::from_slice(&bytes).reshape([1, 4, 1, 3]);
        let got: Vec<f32> = Vec::try_from(network_input(&raster, 0.5).flatten(0, -1)).expect("f32");
        let (car, plain_car) = (0.5 + 0.5 * 26.0 / 255.0, 26.0 / 255.0);
        assert!(close(&got[..3], &[0.0, car, 1.0]), "{got:?}");
        for c in 1..4 {
            assert!(
                close(&got[3 * c..3 * c + 3], &[0.0, plain_car, 1.0]),
                "{got:?}"
            );
        }
        let plain: Vec<f32> =
            Vec::try_from(network_input(&raster, 0.0).flatten(0, -1)).expect("f32");
        assert!(close(&plain[..3], &[0.0, plain_car, 1.0]), "{plain:?}");
    }
}
