//! The vector field u(x_t, t | c): a 1D U-Net over the control sequence `[B, 2, 64]`.
//!
//! in conv -> down1 (64 steps, c0) -> down2 (32 steps, c1) -> mid (16 steps, c1) -> up2 (32)
//! -> up1 (64) -> out conv. Each level is one residual block with the time embedding added
//! between its two convolutions. The skips (after cross-attention to the BEV tokens) join the up
//! path by concatenation, and the mid-block attends to the tokens too. It runs NFE times per
//! plan, so it is kept to few operations: the tokens' keys and values for every attention site
//! are computed once per plan ([`VectorField::context`]), and one linear layer gives every
//! block's time shift.
use tch::{Tensor, nn, nn::Module};

use super::ModelConfig;
use super::encoder::groups;
use super::rows::{self, Rows};

/// The sinusoidal embedding of each t in [0, 1], `[B, dim]` (sin half, then cos half).
pub fn time_embedding(t: &[f32], dim: i64) -> Vec<f32> {
    let half = (dim / 2) as usize;
    let mut out = Vec::with_capacity(t.len() * dim as usize);
    for &ti in t {
        let row: Vec<f32> = (0..half)
            .map(|i| {
                let freq = (-(10_000f64.ln()) * i as f64 / half as f64).exp();
                (1000.0 * f64::from(ti) * freq) as f32
            })
            .collect();
        out.extend(row.iter().map(|a| a.sin()));
        out.extend(row.iter().map(|a| a.cos()));
    }
    out
}

#[derive(Debug)]
struct ResBlock {
    norm1: nn::GroupNorm,
    conv1: rows::Conv<[i64; 1]>,
    norm2: nn::GroupNorm,
    conv2: rows::Conv<[i64; 1]>,
    skip: Option<rows::Conv<[i64; 1]>>,
    /// Where this block's time shift sits in the shared projection.
    t_at: i64,
    c_out: i64,
}

impl ResBlock {
    fn new(p: &nn::Path, c_in: i64, c_out: i64, t_at: i64) -> Self {
        let k3 = nn::ConvConfig {
            padding: 1,
            ..Default::default()
        };
        Self {
            norm1: nn::group_norm(p / "norm1", groups(c_in), c_in, Default::default()),
            conv1: rows::conv1d(p / "conv1", c_in, c_out, 3, k3),
            norm2: nn::group_norm(p / "norm2", groups(c_out), c_out, Default::default()),
            conv2: rows::conv1d(p / "conv2", c_out, c_out, 3, k3),
            skip: (c_in != c_out)
                .then(|| rows::conv1d(p / "skip", c_in, c_out, 1, Default::default())),
            t_at,
            c_out,
        }
    }

    fn forward(&self, x: &Tensor, t_shift: &Tensor, rows: Rows) -> Tensor {
        let h = self.conv1.forward(&self.norm1.forward(x).silu(), rows);
        let h = h + t_shift.narrow(1, self.t_at, self.c_out).unsqueeze(-1);
        let h = self.conv2.forward(&self.norm2.forward(&h).silu(), rows);
        match &self.skip {
            Some(s) => h + s.forward(x, rows),
            None => h + x,
        }
    }
}

/// Cross-attention from the sequence to the BEV tokens, residual.
#[derive(Debug)]
struct CrossAttention {
    norm: nn::GroupNorm,
    q: nn::Linear,
    kv: nn::Linear,
    out: nn::Linear,
    heads: i64,
    c: i64,
}

impl CrossAttention {
    fn new(p: &nn::Path, c: i64, token_dim: i64, heads: i64) -> Self {
        Self {
            norm: nn::group_norm(p / "norm", groups(c), c, Default::default()),
            q: nn::linear(p / "q", c, c, Default::default()),
            kv: nn::linear(p / "kv", token_dim, 2 * c, Default::default()),
            out: nn::linear(p / "out", c, c, Default::default()),
            heads,
            c,
        }
    }

    /// Keys and values `[B, heads, N, c / heads]` of tokens `[B, N, D]`.
    fn keys_values(&self, tokens: &Tensor) -> (Tensor, Tensor) {
        let (b, n) = (tokens.size()[0], tokens.size()[1]);
        let kv = self
            .kv
            .forward(tokens)
            .view([b, n, 2, self.heads, self.c / self.heads])
            .permute([2, 0, 3, 1, 4]);
        (kv.get(0), kv.get(1))
    }

    /// `x` `[B, c, L]` attends to (k, v).
    fn forward(&self, x: &Tensor, kv: &(Tensor, Tensor)) -> Tensor {
        let (b, l) = (x.size()[0], x.size()[2]);
        let q = self
            .q
            .forward(&self.norm.forward(x).transpose(1, 2))
            .view([b, l, self.heads, self.c / self.heads])
            .transpose(1, 2);
        let a = Tensor::scaled_dot_product_attention::<Tensor>(
            &q, &kv.0, &kv.1, None, 0.0, false, None, false,
        );
        let a = a.transpose(1, 2).reshape([b, l, self.c]);
        x + self.out.forward(&a).transpose(1, 2)
    }
}

/// The conditioning of one batch: each attention site's keys and values.
#[derive(Debug)]
pub struct Context {
    skip1: (Tensor, Tensor),
    skip2: (Tensor, Tensor),
    mid: (Tensor, Tensor),
}

/// A residual block's layers, for [`super::native`].
#[derive(Debug, Clone, Copy)]
pub(super) struct ResParts<'a> {
    pub norm1: &'a nn::GroupNorm,
    pub conv1: &'a rows::Conv<[i64; 1]>,
    pub norm2: &'a nn::GroupNorm,
    pub conv2: &'a rows::Conv<[i64; 1]>,
    pub skip: Option<&'a rows::Conv<[i64; 1]>>,
    pub t_at: i64,
}

/// A cross-attention's layers, for [`super::native`]: `kv` runs once per plan (on the
/// tokens), the rest in every U-Net call.
#[derive(Debug, Clone, Copy)]
pub(super) struct AttnParts<'a> {
    pub norm: &'a nn::GroupNorm,
    pub q: &'a nn::Linear,
    pub kv: &'a nn::Linear,
    pub out: &'a nn::Linear,
    pub heads: i64,
}

/// Every layer of one U-Net call, for [`super::native`].
#[derive(Debug, Clone, Copy)]
pub(super) struct NativeParts<'a> {
    pub inp: &'a rows::Conv<[i64; 1]>,
    pub down1: ResParts<'a>,
    pub attn1: AttnParts<'a>,
    pub ds1: &'a rows::Conv<[i64; 1]>,
    pub down2: ResParts<'a>,
    pub attn2: AttnParts<'a>,
    pub ds2: &'a rows::Conv<[i64; 1]>,
    pub mid1: ResParts<'a>,
    pub attn_mid: AttnParts<'a>,
    pub mid2: ResParts<'a>,
    pub up2: ResParts<'a>,
    pub up1: ResParts<'a>,
    pub out_norm: &'a nn::GroupNorm,
    pub out: &'a rows::Conv<[i64; 1]>,
}

impl ResBlock {
    fn parts(&self) -> ResParts<'_> {
        ResParts {
            norm1: &self.norm1,
            conv1: &self.conv1,
            norm2: &self.norm2,
            conv2: &self.conv2,
            skip: self.skip.as_ref(),
            t_at: self.t_at,
        }
    }
}

impl CrossAttention {
    fn parts(&self) -> AttnParts<'_> {
        AttnParts {
            norm: &self.norm,
            q: &self.q,
            kv: &self.kv,
            out: &self.out,
            heads: self.heads,
        }
    }
}

#[derive(Debug)]
pub struct VectorField {
    time_dim: i64,
    time1: nn::Linear,
    time2: nn::Linear,
    /// Every residual block's time shift, concatenated.
    time_shift: nn::Linear,
    inp: rows::Conv<[i64; 1]>,
    down1: ResBlock,
    attn1: CrossAttention,
    ds1: rows::Conv<[i64; 1]>,
    down2: ResBlock,
    attn2: CrossAttention,
    ds2: rows::Conv<[i64; 1]>,
    mid1: ResBlock,
    attn_mid: CrossAttention,
    mid2: ResBlock,
    up2: ResBlock,
    up1: ResBlock,
    out_norm: nn::GroupNorm,
    out: rows::Conv<[i64; 1]>,
}

impl VectorField {
    pub fn new(p: &nn::Path, cfg: &ModelConfig) -> Self {
        let f = &cfg.field;
        let [c0, c1] = f.channels;
        let d = cfg.encoder.token_dim;
        let k3 = nn::ConvConfig {
            padding: 1,
            ..Default::default()
        };
        let k3s2 = nn::ConvConfig {
            padding: 1,
            stride: 2,
            ..Default::default()
        };
        // Time shifts: down1 c0, down2 c1, mid1 c1, mid2 c1, up2 c1, up1 c0.
        let widths = [c0, c1, c1, c1, c1, c0];
        let at: Vec<i64> = widths
            .iter()
            .scan(0, |s, w| {
                let a = *s;
                *s += w;
                Some(a)
            })
            .collect();
        let t_total: i64 = widths.iter().sum();
        Self {
            time_dim: f.time_dim,
            time1: nn::linear(p / "time1", f.time_dim, 2 * f.time_dim, Default::default()),
            time2: nn::linear(p / "time2", 2 * f.time_dim, f.time_dim, Default::default()),
            time_shift: nn::linear(p / "time_shift", f.time_dim, t_total, Default::default()),
            inp: rows::conv1d(p / "inp", 2, c0, 3, k3),
            down1: ResBlock::new(&(p / "down1"), c0, c0, at[0]),
            attn1: CrossAttention::new(&(p / "attn1"), c0, d, f.heads),
            ds1: rows::conv1d(p / "ds1", c0, c1, 3, k3s2),
            down2: ResBlock::new(&(p / "down2"), c1, c1, at[1]),
            attn2: CrossAttention::new(&(p / "attn2"), c1, d, f.heads),
            ds2: rows::conv1d(p / "ds2", c1, c1, 3, k3s2),
            mid1: ResBlock::new(&(p / "mid1"), c1, c1, at[2]),
            attn_mid: CrossAttention::new(&(p / "attn_mid"), c1, d, f.heads),
            mid2: ResBlock::new(&(p / "mid2"), c1, c1, at[3]),
            up2: ResBlock::new(&(p / "up2"), 2 * c1, c1, at[4]),
            up1: ResBlock::new(&(p / "up1"), c1 + c0, c0, at[5]),
            out_norm: nn::group_norm(p / "out_norm", groups(c0), c0, Default::default()),
            out: rows::conv1d(p / "out", c0, 2, 3, k3),
        }
    }

    /// The layers one call runs, for the native inference path.
    pub(super) fn native_parts(&self) -> NativeParts<'_> {
        NativeParts {
            inp: &self.inp,
            down1: self.down1.parts(),
            attn1: self.attn1.parts(),
            ds1: &self.ds1,
            down2: self.down2.parts(),
            attn2: self.attn2.parts(),
            ds2: &self.ds2,
            mid1: self.mid1.parts(),
            attn_mid: self.attn_mid.parts(),
            mid2: self.mid2.parts(),
            up2: self.up2.parts(),
            up1: self.up1.parts(),
            out_norm: &self.out_norm,
            out: &self.out,
        }
    }

    /// Keys and values of `tokens` `[B, N, D]` for every attention site.
    pub fn context(&self, tokens: &Tensor) -> Context {
        Context {
            skip1: self.attn1.keys_values(tokens),
            skip2: self.attn2.keys_values(tokens),
            mid: self.attn_mid.keys_values(tokens),
        }
    }

    /// u(x, t | c) for `x` `[B, 2, L]` (L = 64) and one t per sample.
    pub fn forward(&self, x: &Tensor, t_host: &[f32], ctx: &Context) -> Tensor {
        let shift = self.time_shift(t_host, x.device());
        self.forward_shifted(x, &shift, ctx, Rows::Fast)
    }

    /// Every residual block's time shift for these times (one per sample): it depends on t
    /// alone, so a sampler that visits the same times every plan can keep it.
    pub fn time_shift(&self, t_host: &[f32], device: tch::Device) -> Tensor {
        let temb = Tensor::from_slice(&time_embedding(t_host, self.time_dim))
            .view([t_host.len() as i64, self.time_dim])
            .to_device(device)
            .to_kind(self.time1.ws.kind());
        let temb = self.time2.forward(&self.time1.forward(&temb).silu());
        self.time_shift.forward(&temb.silu())
    }

    /// [`forward`](Self::forward) with the time shift already computed (`[B or 1, shifts]`);
    /// `rows` says whether each row must compute what it would alone ([`Rows`]).
    pub fn forward_shifted(&self, x: &Tensor, shift: &Tensor, ctx: &Context, rows: Rows) -> Tensor {
        let l = x.size()[2];
        let shift = shift.shallow_clone();
        let h = self.inp.forward(x, rows);
        let s1 = self
            .attn1
            .forward(&self.down1.forward(&h, &shift, rows), &ctx.skip1);
        let h = self.ds1.forward(&s1, rows);
        let s2 = self
            .attn2
            .forward(&self.down2.forward(&h, &shift, rows), &ctx.skip2);
        let h = self.ds2.forward(&s2, rows);
        let h = self.mid1.forward(&h, &shift, rows);
        let h = self.attn_mid.forward(&h, &ctx.mid);
        let h = self.mid2.forward(&h, &shift, rows);
        let h = h.upsample_nearest1d([l / 2], None::<f64>);
        let h = self.up2.forward(&Tensor::cat(&[h, s2], 1), &shift, rows);
        let h = h.upsample_nearest1d([l], None::<f64>);
        let h = self.up1.forward(&Tensor::cat(&[h, s1], 1), &shift, rows);
        self.out.forward(&self.out_norm.forward(&h).silu(), rows)
    }
}
