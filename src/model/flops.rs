//! FLOPs of the planner, counted from its config's layer shapes: what `bench planner` and
//! `bench train-step` divide by their time to give GFLOP/s against the host's roof.
//!
//! Only the multiply-adds of convolutions, linear layers and attention's two matrix products
//! count (2 FLOPs each): they are what a GEMM roof measures. Norms, activations, additions and
//! the sinusoidal time embedding are left out (well under 5% of the total on every preset).
use serde::Serialize;

use super::ModelConfig;

/// Forward FLOPs of one sample.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, serde::Deserialize)]
pub struct Flops {
    /// The BEV encoder, raster to tokens.
    pub encoder: f64,
    /// The keys and values of every attention site, once per plan.
    pub context: f64,
    /// One U-Net call with its time shift kept (inference).
    pub field_call: f64,
    /// The time MLP of one U-Net call (training computes it every call; inference keeps it).
    pub time_mlp: f64,
}

impl Flops {
    /// One plan at `nfe` U-Net calls.
    pub fn plan(&self, nfe: usize) -> f64 {
        self.encoder + self.context + nfe as f64 * self.field_call
    }

    /// One training sample: the forward of the encoder, the context and one U-Net call at a
    /// random t, and its backward at twice the forward.
    pub fn train_sample(&self) -> f64 {
        3.0 * (self.encoder + self.context + self.field_call + self.time_mlp)
    }
}

/// The output length of a convolution over `n` (kernel `k`, stride `s`, padding `p`).
fn out_len(n: i64, k: i64, s: i64, p: i64) -> i64 {
    (n + 2 * p - k) / s + 1
}

/// Multiply-adds of a 2D convolution on an `n` x `n` input: (output side, MACs).
fn conv2d(n: i64, c_in: i64, c_out: i64, k: i64, s: i64, p: i64) -> (i64, f64) {
    let o = out_len(n, k, s, p);
    (o, (o * o * c_out * c_in * k * k) as f64)
}

/// Multiply-adds of a 1D convolution over `l` steps: (output length, MACs).
fn conv1d(l: i64, c_in: i64, c_out: i64, k: i64, s: i64, p: i64) -> (i64, f64) {
    let o = out_len(l, k, s, p);
    (o, (o * c_out * c_in * k) as f64)
}

/// A residual block over `l` steps: two k3 convolutions and a 1x1 skip where widths differ.
fn res_block(l: i64, c_in: i64, c_out: i64) -> f64 {
    let skip = if c_in != c_out {
        (l * c_out * c_in) as f64
    } else {
        0.0
    };
    conv1d(l, c_in, c_out, 3, 1, 1).1 + conv1d(l, c_out, c_out, 3, 1, 1).1 + skip
}

/// Cross-attention of `l` queries of width `c` to `tokens` keys: q and out projections, the
/// scores and the weighted sum (the keys and values are the context's).
fn attention(l: i64, c: i64, tokens: i64) -> f64 {
    (2 * l * c * c + 2 * l * tokens * c) as f64
}

/// The forward FLOPs of one sample of `cfg` ([`Flops`]).
pub fn count(cfg: &ModelConfig) -> Flops {
    let e = &cfg.encoder;
    let k = e.stem_stride.max(3);
    let pad = if k > e.stem_stride { 1 } else { 0 };
    let (mut side, mut enc) = conv2d(
        cfg.raster_px,
        cfg.channels,
        e.stem_channels,
        k,
        e.stem_stride,
        pad,
    );
    let mut c = e.stem_channels;
    for &c_out in &e.stages {
        let (s, down) = conv2d(side, c, c_out, 3, 2, 1);
        let (_, res) = conv2d(s, c_out, c_out, 3, 1, 1);
        enc += down + res;
        side = s;
        c = c_out;
    }
    let tokens = side * side;
    enc += (tokens * c * e.token_dim) as f64;

    let f = &cfg.field;
    let [c0, c1] = f.channels;
    let d = e.token_dim;
    let context = (tokens * d * 2 * (c0 + 2 * c1)) as f64;
    let l = cfg.horizon;
    let (_, inp) = conv1d(l, 2, c0, 3, 1, 1);
    let (l2, ds1) = conv1d(l, c0, c1, 3, 2, 1);
    let (l4, ds2) = conv1d(l2, c1, c1, 3, 2, 1);
    let field_call = inp
        + res_block(l, c0, c0)
        + attention(l, c0, tokens)
        + ds1
        + res_block(l2, c1, c1)
        + attention(l2, c1, tokens)
        + ds2
        + 2.0 * res_block(l4, c1, c1)
        + attention(l4, c1, tokens)
        + res_block(l2, 2 * c1, c1)
        + res_block(l, c1 + c0, c0)
        + conv1d(l, c0, 2, 3, 1, 1).1;
    let t = f.time_dim;
    let shifts = 2 * c0 + 4 * c1;
    let time_mlp = (t * 2 * t + 2 * t * t + t * shifts) as f64;
    Flops {
        encoder: 2.0 * enc,
        context: 2.0 * context,
        field_call: 2.0 * field_call,
        time_mlp: 2.0 * time_mlp,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Preset;

    #[test]
    fn the_tiny_preset_counts_what_a_hand_count_of_its_layers_gives() {
        let f = count(&ModelConfig::preset(Preset::Tiny));
        // 64 px, patchify stem 4x4/4 (4 -> 8 channels, 16 x 16), then stages 16 and 16
        // (8 x 8, then 4 x 4: 16 tokens of 16).
        let stem = 16 * 16 * 8 * 4 * 16;
        let stage0 = 8 * 8 * 16 * 8 * 9 + 8 * 8 * 16 * 16 * 9;
        let stage1 = 4 * 4 * 16 * 16 * 9 + 4 * 4 * 16 * 16 * 9;
        let proj = 16 * 16 * 16;
        assert_eq!(f.encoder, 2.0 * f64::from(stem + stage0 + stage1 + proj));
        // Keys and values: 16 tokens of 16 -> 2 x 16 (attn1), 2 x 32 (attn2, mid).
        assert_eq!(f.context, 2.0 * f64::from(16 * 16 * (32 + 64 + 64)));
        // The U-Net, channels 16 and 32, over 64, 32 and 16 steps.
        let inp = 64 * 16 * 2 * 3;
        let down1 = 64 * 16 * 16 * 3 * 2;
        let attn1 = 2 * 64 * 16 * 16 + 2 * 64 * 16 * 16;
        let ds1 = 32 * 32 * 16 * 3;
        let down2 = 32 * 32 * 32 * 3 * 2;
        let attn2 = 2 * 32 * 32 * 32 + 2 * 32 * 16 * 32;
        let ds2 = 16 * 32 * 32 * 3;
        let mid = 2 * (16 * 32 * 32 * 3 * 2);
        let attn_mid = 2 * 16 * 32 * 32 + 2 * 16 * 16 * 32;
        let up2 = 32 * 32 * 64 * 3 + 32 * 32 * 32 * 3 + 32 * 32 * 64;
        let up1 = 64 * 16 * 48 * 3 + 64 * 16 * 16 * 3 + 64 * 16 * 48;
        let out = 64 * 2 * 16 * 3;
        let call =
            inp + down1 + attn1 + ds1 + down2 + attn2 + ds2 + mid + attn_mid + up2 + up1 + out;
        assert_eq!(f.field_call, 2.0 * f64::from(call));
        // time1 16 -> 32, time2 32 -> 16, shifts 16 -> 16 + 4 x 32 + 16.
        assert_eq!(f.time_mlp, 2.0 * f64::from(16 * 32 + 32 * 16 + 16 * 160));
        assert_eq!(f.plan(10), f.encoder + f.context + 10.0 * f.field_call);
        assert_eq!(
            f.train_sample(),
            3.0 * (f.encoder + f.context + f.field_call + f.time_mlp)
        );
    }

    #[test]
    fn the_small_preset_plan_is_a_third_of_a_gigaflop_at_nfe_10() {
        // The count from the layer shapes: encoder 0.071 GFLOP, 0.025 a U-Net call.
        let f = count(&ModelConfig::preset(Preset::Small));
        assert!((f.encoder / 1e9 - 0.071).abs() < 0.01, "{f:?}");
        assert!((f.field_call / 1e9 - 0.025).abs() < 0.005, "{f:?}");
    }
}
