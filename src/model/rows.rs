//! Convolutions whose rows do not depend on the batch they are in.
//!
//! libtorch's CPU convolution picks its kernel from the input's shape, batch size included
//! (PyTorch 2.11, `ConvParams::use_mkldnn`): a small input of one row runs libtorch's own
//! im2col kernel, the same row in a batch of two runs oneDNN, and the two round differently. A
//! planner server's batch would then plan other bits than the worker alone, and an evaluation's
//! episodes would depend on which workers happened to ask together. [`Rows::Invariant`] runs a
//! batch through the kernel that one row alone would run: libtorch's own through
//! `slow_conv_dilated2d` (the same bits, tested at every layer of the CPU presets), oneDNN through
//! the plain call (whose rows do not depend on the batch, tested too). Training keeps
//! [`Rows::Fast`], libtorch's own choice.
use tch::{Device, Kind, Tensor, nn, nn::Module};

/// How a batch is convolved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rows {
    /// libtorch's choice: training and validation.
    Fast,
    /// Each row computes what it computes alone: inference.
    Invariant,
}

/// A 1D or 2D convolution (square kernel, symmetric padding, no dilation, one group) that can
/// run row-invariant. Its variables are the plain `nn::Conv`'s, under the same names.
#[derive(Debug)]
pub struct Conv<ND> {
    inner: nn::Conv<ND>,
    k: i64,
    stride: i64,
    padding: i64,
}

pub fn conv1d(p: nn::Path, c_in: i64, c_out: i64, k: i64, cfg: nn::ConvConfig) -> Conv<[i64; 1]> {
    Conv {
        inner: nn::conv1d(p, c_in, c_out, k, cfg),
        k,
        stride: cfg.stride,
        padding: cfg.padding,
    }
}

pub fn conv2d(p: nn::Path, c_in: i64, c_out: i64, k: i64, cfg: nn::ConvConfig) -> Conv<[i64; 2]> {
    Conv {
        inner: nn::conv2d(p, c_in, c_out, k, cfg),
        k,
        stride: cfg.stride,
        padding: cfg.padding,
    }
}

impl<ND> Conv<ND>
where
    nn::Conv<ND>: Module,
{
    /// Whether one row of `x` alone runs oneDNN: PyTorch 2.11's rule for a CPU float input of
    /// batch 1 (not transposed, one group, no dilation). 1D convolutions run as 2D ones of
    /// height 1.
    fn one_dnn_alone(&self, x: &Tensor, two_d: bool) -> bool {
        let (kh, kw) = if two_d { (self.k, self.k) } else { (1, self.k) };
        let row_numel: i64 = x.size()[1..].iter().product();
        let any_reason = self.stride > 1 || kh != 1 || kw != 1 || tch::get_num_threads() > 1;
        let worth_it = (kh > 3 && kw > 3) || row_numel > 20480;
        tch::utils::has_mkldnn() && any_reason && worth_it
    }

    fn forward_as(&self, x: &Tensor, rows: Rows, two_d: bool) -> Tensor {
        let plain = rows == Rows::Fast
            || x.size()[0] == 1
            || x.device() != Device::Cpu
            || x.kind() != Kind::Float
            || self.one_dnn_alone(x, two_d);
        if plain {
            return self.inner.forward(x);
        }
        let (s, p) = (self.stride, self.padding);
        if two_d {
            x.slow_conv_dilated2d(
                &self.inner.ws,
                [self.k, self.k],
                self.inner.bs.as_ref(),
                [s, s],
                [p, p],
                [1, 1],
            )
        } else {
            x.unsqueeze(2)
                .slow_conv_dilated2d(
                    &self.inner.ws.unsqueeze(2),
                    [1, self.k],
                    self.inner.bs.as_ref(),
                    [1, s],
                    [0, p],
                    [1, 1],
                )
                .squeeze_dim(2)
        }
    }
}

impl Conv<[i64; 1]> {
    pub fn forward(&self, x: &Tensor, rows: Rows) -> Tensor {
        self.forward_as(x, rows, false)
    }
}

impl Conv<[i64; 2]> {
    pub fn forward(&self, x: &Tensor, rows: Rows) -> Tensor {
        self.forward_as(x, rows, true)
    }
}
