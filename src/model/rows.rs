//! Convolutions whose rows do not depend on the batch they are in.
//!
//! libtorch's CPU convolution picks its kernel from the input's shape, batch size included
//! (PyTorch 2.11, `ConvParams::use_mkldnn`): a small input of one row runs libtorch's own
//! im2col kernel, the same row in a batch of two runs oneDNN, and the two round differently. A
//! planner server's batch would then plan other bits than the worker alone, and an evaluation's
//! episodes would depend on which workers happened to ask together. [`Rows::Invariant`] runs a
//! CPU batch's convolutions row by row, each with the kernel it runs alone. At the CPU presets'
//! sizes batching a convolution saves nothing anyway (one core: a 96 -> 96 channel convolution
//! over 32 steps takes 161 us for one row alone and 339 us for two rows in oneDNN), while the
//! rest of the network (norms, attention, the many small element-wise operations) runs batched.
//! On a GPU the batch runs whole. Training keeps [`Rows::Fast`], libtorch's own choice.
use tch::{Device, Kind, Tensor, nn, nn::Module};

/// How a batch is convolved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rows {
    /// libtorch's choice: training and validation.
    Fast,
    /// Each row computes what it computes alone: inference.
    Invariant,
}

/// A 1D or 2D convolution that can run row-invariant. Its variables are the plain `nn::Conv`'s,
/// under the same names.
#[derive(Debug)]
pub struct Conv<ND> {
    inner: nn::Conv<ND>,
    /// The stride and padding it was built with (the same along every axis), which `nn::Conv`
    /// keeps to itself: the native inference path needs them.
    stride: i64,
    padding: i64,
}

pub fn conv1d(p: nn::Path, c_in: i64, c_out: i64, k: i64, cfg: nn::ConvConfig) -> Conv<[i64; 1]> {
    let (stride, padding) = (cfg.stride, cfg.padding);
    Conv {
        inner: nn::conv1d(p, c_in, c_out, k, cfg),
        stride,
        padding,
    }
}

pub fn conv2d(p: nn::Path, c_in: i64, c_out: i64, k: i64, cfg: nn::ConvConfig) -> Conv<[i64; 2]> {
    let (stride, padding) = (cfg.stride, cfg.padding);
    Conv {
        inner: nn::conv2d(p, c_in, c_out, k, cfg),
        stride,
        padding,
    }
}

impl<ND> Conv<ND> {
    /// The weights `[c_out, c_in, k...]` and the bias.
    pub(super) fn weights(&self) -> (&Tensor, Option<&Tensor>) {
        (&self.inner.ws, self.inner.bs.as_ref())
    }

    pub(super) fn stride_padding(&self) -> (i64, i64) {
        (self.stride, self.padding)
    }
}

impl<ND> Conv<ND>
where
    nn::Conv<ND>: Module,
{
    /// The weights' kind: the model's (float, or bf16 for inference).
    pub fn kind(&self) -> Kind {
        self.inner.ws.kind()
    }

    pub fn forward(&self, x: &Tensor, rows: Rows) -> Tensor {
        let b = x.size()[0];
        let plain = rows == Rows::Fast || b == 1 || x.device() != Device::Cpu;
        if plain {
            return self.inner.forward(x);
        }
        let each: Vec<Tensor> = x
            .split(1, 0)
            .iter()
            .map(|r| self.inner.forward(r))
            .collect();
        Tensor::cat(&each, 0)
    }
}
