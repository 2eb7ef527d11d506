//! The BEV encoder ([`crate::model::encoder::BevEncoder`]) on the native path: raster bytes ->
//! tokens, with the U-Net's convolution kernel ([`super::rows_times`]) and group norm.
//!
//! Why: libtorch runs the encoder of the small preset (about 71 MFLOP) in about 2.3 ms on one
//! thread, a third of a plan at NFE 10 once the ODE runs natively, at about a third of the
//! thread's roof; most of it goes to the per-operation dispatch, oneDNN's layout reorders and
//! the element-wise passes of the input and the norms.
//!
//! A stride-1 convolution reads its padded input at a shift per tap, as the U-Net's do: the
//! output is computed over the padded width and the pad columns are dropped, which costs a few
//! columns of arithmetic instead of an im2col copy. A strided one (the stem, the stages' down
//! convolutions) goes through an im2col buffer. Sums run in a fixed order on one thread, so a
//! plan is deterministic on one host; against libtorch it agrees within float rounding (tested,
//! with the whole plan, to 1e-4 of the control range on the shipped weights).
use super::{Conv, Linear, ModelError, Norm, RowMajor, bias_rows, floats, inside, rows_times};
use crate::model::encoder::EncoderParts;

/// A square 2D convolution: the 1D one's fields, with `w` `[c_out, c_in * k * k]`.
#[derive(Debug)]
struct Conv2d(Conv);

/// An image `[c, h, w]`, channel-major, in a buffer that may be longer.
#[derive(Debug, Clone, Copy)]
struct Image<'a> {
    data: &'a [f32],
    h: usize,
    w: usize,
}

/// The buffers of one encoder pass, kept across plans.
#[derive(Debug, Default)]
pub struct EncoderScratch {
    input: Vec<f32>,
    x: Vec<f32>,
    y: Vec<f32>,
    r: Vec<f32>,
    /// One per convolution, in the order they run.
    cols: Vec<Col>,
    wide: Vec<f32>,
    offs: Vec<usize>,
}

/// A convolution's padded input or im2col matrix, kept for the input size it was laid out for:
/// every call with that size writes the same positions, so the padding's zeros are written once.
#[derive(Debug, Default)]
struct Col {
    data: Vec<f32>,
    for_hw: (usize, usize),
}

impl Col {
    /// The buffer for an input of `hw` (`len` long: one convolution, one length per size),
    /// zeroed when the size differs from the last.
    fn for_input(&mut self, hw: (usize, usize), len: usize) -> &mut [f32] {
        if self.for_hw != hw {
            self.data.clear();
            self.data.resize(len, 0.0);
            self.for_hw = hw;
        }
        &mut self.data
    }
}

impl Conv2d {
    fn from(c: &crate::model::rows::Conv<[i64; 2]>) -> Result<Self, ModelError> {
        let size = c.weights().0.size();
        if size[2] != size[3] {
            return Err(ModelError::Torch(format!(
                "the native encoder runs square kernels, not {size:?}"
            )));
        }
        Ok(Self(Conv::from(c)?))
    }

    fn out_side(&self, side: usize) -> usize {
        self.0.out_len(side)
    }

    /// `x` -> `out` `[c_out, ho, wo]`; returns (ho, wo).
    #[inline(always)]
    fn forward(
        &self,
        x: Image<'_>,
        col: &mut Col,
        (wide, offs): &mut (&mut Vec<f32>, &mut Vec<usize>),
        out: &mut Vec<f32>,
    ) -> (usize, usize) {
        let (ho, wo) = (self.out_side(x.h), self.out_side(x.w));
        let c = &self.0;
        let (k, pad) = (c.k, c.pad);
        let w = RowMajor {
            w: &c.w,
            kn: c.c_in * k * k,
            rows: c.c_out,
        };
        offs.clear();
        if c.stride == 1 {
            // Padded once; tap (ci, kh, kw) is the padded image read from row kh, column kw on,
            // over rows of the padded width: outputs past wo in each row are the pad's, dropped.
            let (hp, wp) = (x.h + 2 * pad, x.w + 2 * pad);
            // k - 1 zeros past the end: the last tap's run reads that far.
            let col = col.for_input((x.h, x.w), c.c_in * hp * wp + k - 1);
            for ci in 0..c.c_in {
                for y in 0..x.h {
                    let src = &x.data[(ci * x.h + y) * x.w..][..x.w];
                    col[(ci * hp + y + pad) * wp + pad..][..x.w].copy_from_slice(src);
                }
            }
            offs.extend((0..c.c_in).flat_map(|ci| {
                (0..k).flat_map(move |kh| (0..k).map(move |kw| (ci * hp + kh) * wp + kw))
            }));
            let n = ho * wp;
            bias_rows(&c.b, n, wide);
            rows_times(w, col, offs, n, wide);
            out.clear();
            for row in wide.chunks_exact(wp) {
                out.extend_from_slice(&row[..wo]);
            }
        } else {
            let n = ho * wo;
            let st = c.stride;
            let col = col.for_input((x.h, x.w), c.c_in * k * k * n);
            for ci in 0..c.c_in {
                let src = &x.data[ci * x.h * x.w..][..x.h * x.w];
                for kh in 0..k {
                    // Output row oy reads input row oy * st + kh - pad: the rows inside [0, h)
                    // form one run, as do the columns; the rest stay zero (the padding).
                    let (y0, y1) = inside(kh, pad, st, x.h, ho);
                    for kw in 0..k {
                        let (x0, x1) = inside(kw, pad, st, x.w, wo);
                        if x0 == x1 {
                            continue;
                        }
                        let dst = &mut col[((ci * k + kh) * k + kw) * n..][..n];
                        for oy in y0..y1 {
                            let row = &src[(oy * st + kh - pad) * x.w..][..x.w];
                            let out = &mut dst[oy * wo..][..wo];
                            // A stepped iterator: no bounds check per element (the
                            // run's last input, (x1 - 1) st + kw - pad, lies inside the row).
                            let from = row[x0 * st + kw - pad..].iter().step_by(st);
                            for (d, &v) in out[x0..x1].iter_mut().zip(from) {
                                *d = v;
                            }
                        }
                    }
                }
            }
            offs.extend((0..c.c_in * k * k).map(|kk| kk * n));
            bias_rows(&c.b, n, out);
            rows_times(w, col, offs, n, out);
        }
        (ho, wo)
    }
}

#[derive(Debug)]
struct Stage {
    down: Conv2d,
    down_norm: Norm,
    res: Conv2d,
    res_norm: Norm,
}

/// The encoder's weights, copied out of a [`crate::model::encoder::BevEncoder`] in float.
#[derive(Debug)]
pub struct NativeEncoder {
    stem: Conv2d,
    stem_norm: Norm,
    stages: Vec<Stage>,
    proj: Linear,
    /// `[D, N]`: the positional embedding, transposed to the tokens' layout here.
    pos_dn: Vec<f32>,
    agent_floor: f32,
    channels: usize,
}

impl NativeEncoder {
    pub(in crate::model) fn new(parts: EncoderParts<'_>) -> Result<Self, ModelError> {
        let pos = floats(parts.pos, "the positional embedding")?;
        let size = parts.pos.size();
        let (n, d) = (size[0] as usize, size[1] as usize);
        let pos_dn = (0..d * n).map(|i| pos[(i % n) * d + i / n]).collect();
        let stem = Conv2d::from(parts.stem)?;
        Ok(Self {
            channels: stem.0.c_in,
            stem,
            stem_norm: Norm::from(parts.stem_norm)?,
            stages: parts
                .stages
                .iter()
                .map(|s| {
                    Ok(Stage {
                        down: Conv2d::from(s.down)?,
                        down_norm: Norm::from(s.down_norm)?,
                        res: Conv2d::from(s.res)?,
                        res_norm: Norm::from(s.res_norm)?,
                    })
                })
                .collect::<Result<_, ModelError>>()?,
            proj: Linear::from(parts.proj)?,
            pos_dn,
            agent_floor: parts.agent_floor as f32,
        })
    }

    /// One raster (u8 `[C, side, side]`) -> its tokens `[D, N]` (channel-major, as the
    /// U-Net's linear layers take a sequence) into `tokens`; returns N. Inlined into its
    /// caller, which picks the instruction set ([`super::NativeState::condition`]).
    #[inline(always)]
    pub(in crate::model) fn forward(
        &self,
        raster: &[u8],
        s: &mut EncoderScratch,
        tokens: &mut Vec<f32>,
    ) -> usize {
        let plane = raster.len() / self.channels;
        let side = (plane as f64).sqrt().round() as usize;
        assert_eq!(side * side * self.channels, raster.len(), "a square raster");
        // The network's input (`encoder::network_input`): v / 255, and the obstacle channel's
        // lit pixels lifted to at least the agent floor.
        s.input.clear();
        s.input
            .extend(raster.iter().map(|&v| f32::from(v) / 255.0f32));
        if self.agent_floor > 0.0 {
            let keep = 1.0 - self.agent_floor;
            for v in &mut s.input[..plane] {
                if *v > 0.0 {
                    *v = *v * keep + self.agent_floor;
                }
            }
        }
        let convs = 1 + 2 * self.stages.len();
        if s.cols.len() != convs {
            s.cols.resize_with(convs, Col::default);
        }
        let mut cols = s.cols.iter_mut();
        let mut col = || cols.next().expect("one buffer per convolution");
        let mut scratch = (&mut s.wide, &mut s.offs);
        let image = Image {
            data: &s.input,
            h: side,
            w: side,
        };
        let (mut h, mut w) = self.stem.forward(image, col(), &mut scratch, &mut s.y);
        self.stem_norm.forward(&s.y, h * w, &mut s.x, true);
        for stage in &self.stages {
            let image = Image { data: &s.x, h, w };
            (h, w) = stage.down.forward(image, col(), &mut scratch, &mut s.y);
            stage.down_norm.forward(&s.y, h * w, &mut s.x, true);
            let image = Image { data: &s.x, h, w };
            stage.res.forward(image, col(), &mut scratch, &mut s.y);
            stage.res_norm.forward(&s.y, h * w, &mut s.r, true);
            for (x, r) in s.x.iter_mut().zip(&s.r) {
                *x += *r;
            }
        }
        let n = h * w;
        // The projection's sums start from its bias plus the positional embedding.
        tokens.clear();
        for (&b, pos) in self.proj.b.iter().zip(self.pos_dn.chunks_exact(n)) {
            tokens.extend(pos.iter().map(|&p| p + b));
        }
        self.proj.accumulate_columns(&s.x, n, &mut s.offs, tokens);
        n
    }
}
