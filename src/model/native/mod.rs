//! The planner's inference on the CPU without libtorch: the same encoder ([`encoder`]), keys
//! and values and U-Net ([`super::field::VectorField`]), their weights copied out of the
//! variable store once, run as plain loops, one register-blocked convolution kernel
//! ([`rows_times`]) and, for the attention products, `matrixmultiply` (which picks AVX2/FMA or
//! AVX-512 at run time and runs on one thread).
//!
//! Why: one U-Net call of the small preset is about 25 MFLOP in about 100 operations on tensors
//! of a few thousand numbers, and libtorch spends most of such a call dispatching and allocating
//! (`bench planner`: about 10 GFLOP/s against a roof of about 50 on one thread). Here an operation
//! costs what its arithmetic costs, and the buffers of a call are kept across calls.
//!
//! It matches the libtorch path within float rounding, not bit for bit (sums run in another
//! order; tested against the shipped weights to 1e-4 of the control range). It is
//! deterministic on one host: one thread, and a fixed order of every sum. Each plan is computed
//! alone, so a batch's rows plan what they would alone. libtorch stays the training path and the
//! reference ([`InferencePath::Tch`]).
pub mod encoder;

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

use super::ModelError;

/// Which code runs the vector field at inference on the CPU.
#[derive(
    Debug, Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum InferencePath {
    /// libtorch, the training path: the reference, and the only path on a GPU or in bf16.
    #[default]
    Tch,
    /// This module: the same numbers within float rounding, in about a third of the time.
    Native,
}

names!(InferencePath { Tch => "tch", Native => "native" });

impl InferencePath {
    /// The path a model plans on: `requested`, or where none is, the native path on the CPU in
    /// float and libtorch elsewhere. Native on a GPU or in bf16 is refused in one line.
    pub fn resolve(requested: Option<Self>, cpu: bool, bf16: bool) -> Result<Self, String> {
        match requested {
            Some(InferencePath::Native) if !cpu || bf16 => Err(format!(
                "--inference native plans float weights on the CPU, not {} on {}: use --inference tch",
                if bf16 { "bf16" } else { "float" },
                if cpu { "the CPU" } else { "a GPU" }
            )),
            Some(p) => Ok(p),
            None if cpu && !bf16 => Ok(InferencePath::Native),
            None => Ok(InferencePath::Tch),
        }
    }

    /// Settings are written without the path where it is libtorch's, as they were before the
    /// native path existed (and read back as libtorch's).
    pub fn is_tch(&self) -> bool {
        *self == InferencePath::Tch
    }
}

fn floats(t: &Tensor, what: &str) -> Result<Vec<f32>, ModelError> {
    if t.kind() != Kind::Float {
        return Err(ModelError::Torch(format!(
            "the native inference path runs float weights; {what} is {:?}",
            t.kind()
        )));
    }
    Ok(Vec::<f32>::try_from(
        t.to_device(tch::Device::Cpu).contiguous().view([-1]),
    )?)
}

/// A matrix in a slice, with its row and column strides.
#[derive(Debug, Clone, Copy)]
struct Strided<'a> {
    data: &'a [f32],
    rs: usize,
    cs: usize,
}

/// C (m x n, row stride `rsc`) = alpha A B + beta C, A m x k and B k x n.
fn gemm(
    (m, k, n): (usize, usize, usize),
    alpha: f32,
    a: Strided<'_>,
    b: Strided<'_>,
    beta: f32,
    (c, rsc): (&mut [f32], usize),
) {
    let Strided {
        data: a,
        rs: rsa,
        cs: csa,
    } = a;
    let Strided {
        data: b,
        rs: rsb,
        cs: csb,
    } = b;
    if m == 0 || n == 0 {
        return;
    }
    let last = |rs: usize, cs: usize, r: usize, c: usize| (r.max(1) - 1) * rs + (c.max(1) - 1) * cs;
    assert!(
        k == 0 || last(rsa, csa, m, k) < a.len(),
        "gemm: A too short"
    );
    assert!(
        k == 0 || last(rsb, csb, k, n) < b.len(),
        "gemm: B too short"
    );
    assert!(last(rsc, 1, m, n) < c.len(), "gemm: C too short");
    assert!(rsc >= n, "gemm: C's rows overlap");
    // SAFETY: every index the kernel reads or writes is inside the slices (asserted above), C's
    // elements do not alias (row stride at least n, column stride 1), and C is borrowed
    // mutably, so it does not overlap A or B.
    #[allow(unsafe_code)]
    unsafe {
        matrixmultiply::sgemm(
            m,
            k,
            n,
            alpha,
            a.as_ptr(),
            rsa as isize,
            csa as isize,
            b.as_ptr(),
            rsb as isize,
            csb as isize,
            beta,
            c.as_mut_ptr(),
            rsc as isize,
            1,
        );
    }
}

/// e^x in f32 within about 2 ulp, without a branch or a call, so that a loop of it runs in
/// vector registers (the library `exp` is a call per element: 60,000 of them per U-Net call).
/// Cody-Waite reduction x = n ln 2 + r, |r| <= ln 2 / 2, and e^r's Taylor polynomial to degree
/// 6 (its remainder is below 1.2e-7 relative there).
#[inline(always)]
fn exp_f32(x: f32) -> f32 {
    // Past these, e^x leaves f32's normal range (then 2^n below would need exponent 0 or 255).
    let x = x.clamp(-87.3, 88.3);
    // Round to the nearest integer by the float adder (2^23 + 2^22 shifts the fraction out).
    const ROUND: f32 = 12_582_912.0;
    let shifted = x * std::f32::consts::LOG2_E + ROUND;
    // n's bits sit in the low mantissa bits of `shifted`: read as an integer, not by a float to
    // int conversion (Rust's saturates, which keeps the loop out of vector registers).
    let n_int = shifted.to_bits().wrapping_sub(ROUND.to_bits()) as i32;
    let n = shifted - ROUND;
    let r = x - n * 0.693_145_75 - n * 1.428_606_8e-6;
    let p = 1.0
        + r * (1.0
            + r * (0.5
                + r * (0.166_666_67
                    + r * (0.041_666_668 + r * (0.008_333_334 + r * 0.001_388_889)))));
    // 2^n from the exponent bits: after the clamp n + 127 lies in 1..=254.
    let scale = f32::from_bits(((n_int + 127) as u32) << 23);
    p * scale
}

/// out[r, l] += sum over kk of w[r, kk] src[offs[kk] + l], for r < rows and l < n, with `w` row
/// major (`kn` columns) and each kk's source row given by its offset: a plain matrix (offset kk
/// n), a padded input read at a shift (a stride-1 convolution needs no im2col) or an im2col
/// buffer. Each sum runs in kk order from the value already in `out` (the bias), as fused
/// multiply-adds: the same bits with or without FMA units, only the speed differs.
///
/// Blocks of 6 (or 4) rows x 16 steps keep 12 (or 8) vector accumulators in registers where the
/// CPU has AVX2 ([`block_avx2`]), and neither operand is packed (matrixmultiply packs both on every
/// call, which at these sizes takes as long as the arithmetic).
#[inline(always)]
fn rows_times(w: RowMajor<'_>, src: &[f32], offs: &[usize], n: usize, out: &mut [f32]) {
    rows_times_on(*HAS_AVX2_FMA, w, src, offs, n, out);
}

mod taps {
    /// The source rows of [`super::rows_times`]: tap kk's row is `src[offs[kk]..][..n]`. Made
    /// only by [`Taps::new`], which checks that every row lies inside `src`, so the AVX2 blocks
    /// read at any step below n without checking each tap again (a per-block check of every
    /// offset took a fifth of the kernel's time).
    #[derive(Debug, Clone, Copy)]
    pub(super) struct Taps<'a> {
        src: &'a [f32],
        offs: &'a [usize],
        n: usize,
    }

    impl<'a> Taps<'a> {
        pub(super) fn new(src: &'a [f32], offs: &'a [usize], n: usize) -> Self {
            assert!(
                offs.iter().all(|&o| o + n <= src.len()),
                "rows_times: a source row past the end"
            );
            Self { src, offs, n }
        }

        pub(super) fn src(&self) -> &'a [f32] {
            self.src
        }

        pub(super) fn offs(&self) -> &'a [usize] {
            self.offs
        }

        pub(super) fn n(&self) -> usize {
            self.n
        }
    }
}

/// A row-major matrix of `rows` rows and `kn` columns.
#[derive(Debug, Clone, Copy)]
struct RowMajor<'a> {
    w: &'a [f32],
    kn: usize,
    rows: usize,
}

/// [`rows_times`] with the AVX2 blocks on (`simd`, where the CPU has them) or off: the two give
/// the same bits (tested).
#[inline(always)]
fn rows_times_on(
    simd: bool,
    RowMajor { w, kn, rows }: RowMajor<'_>,
    src: &[f32],
    offs: &[usize],
    n: usize,
    out: &mut [f32],
) {
    const R: usize = 4;
    const W: usize = 16;
    assert_eq!(offs.len(), kn);
    assert!(w.len() >= rows * kn && out.len() >= rows * n);
    let taps = taps::Taps::new(src, offs, n);
    let mut r0 = 0;
    while r0 < rows {
        // Blocks of 6 rows where they fit, then of 4.
        let rb = if simd && rows - r0 >= 6 {
            6
        } else {
            (rows - r0).min(R)
        };
        let mut l0 = 0;
        while l0 < n {
            let lb = (n - l0).min(W);
            #[cfg(target_arch = "x86_64")]
            if simd {
                let m = RowMajor { w, kn, rows };
                // SAFETY: the CPU has AVX2 and FMA (checked at run time); the bounds the kernels
                // read and write were asserted above (every source row holds n values past its
                // offset, `out` holds `rows` rows of n).
                #[allow(unsafe_code)]
                unsafe {
                    match (rb, lb == W) {
                        (6, true) => block_avx2::<6>(m, taps, (r0, l0), out),
                        (4, true) => block_avx2::<4>(m, taps, (r0, l0), out),
                        (_, true) => {
                            for r in r0..r0 + rb {
                                block_avx2::<1>(m, taps, (r, l0), out);
                            }
                        }
                        (6, false) => tail_rows_avx2::<6>(m, taps, (r0, l0, lb), out),
                        (4, false) => tail_rows_avx2::<4>(m, taps, (r0, l0, lb), out),
                        (_, false) => {
                            for r in r0..r0 + rb {
                                tail_rows_avx2::<1>(m, taps, (r, l0, lb), out);
                            }
                        }
                    }
                }
                l0 += lb;
                continue;
            }
            for r in r0..r0 + rb {
                let wr = &w[r * kn..][..kn];
                for l in l0..l0 + lb {
                    let mut a = out[r * n + l];
                    for (kk, &o) in offs.iter().enumerate() {
                        a = wr[kk].mul_add(src[o + l], a);
                    }
                    out[r * n + l] = a;
                }
            }
            l0 += lb;
        }
        r0 += rb;
    }
}

/// The R x 16 block of [`rows_times`] at (row r0, step l0) in AVX2 registers: 2 R
/// accumulators, two loads and R broadcasts per kk. `_mm256_fmadd_ps` rounds once, as `mul_add`
/// does, so it computes the bits of the portable loop. R = 6 (12 accumulators hide the FMA
/// latency), 4 where 6 rows do not fit, 1 for the rows left over.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[allow(unsafe_code)]
fn block_avx2<const R: usize>(
    m: RowMajor<'_>,
    taps: taps::Taps<'_>,
    (r0, l0): (usize, usize),
    out: &mut [f32],
) {
    use std::arch::x86_64::{
        __m256, _mm256_fmadd_ps, _mm256_loadu_ps, _mm256_set1_ps, _mm256_storeu_ps,
    };
    let (src, offs, n) = (taps.src(), taps.offs(), taps.n());
    // Every tap's row holds n values (checked once, when `taps` was made): steps l0..l0 + 16
    // lie inside each of them.
    assert!(out.len() >= (r0 + R) * n && l0 + 16 <= n);
    assert!(r0 + R <= m.rows && m.w.len() >= m.rows * m.kn && m.kn == offs.len());
    let w: [&[f32]; R] = std::array::from_fn(|r| &m.w[(r0 + r) * m.kn..][..m.kn]);
    let at = |r: usize, h: usize| (r0 + r) * n + l0 + 8 * h;
    // SAFETY: every pointer below is inside its slice by the asserts above and by `Taps`
    // (every tap's row holds n values).
    unsafe {
        let o = out.as_mut_ptr();
        let mut a: [[__m256; 2]; R] = std::array::from_fn(|r| {
            [
                _mm256_loadu_ps(o.add(at(r, 0))),
                _mm256_loadu_ps(o.add(at(r, 1))),
            ]
        });
        let s = src.as_ptr();
        for (kk, &off) in offs.iter().enumerate() {
            let x0 = _mm256_loadu_ps(s.add(off + l0));
            let x1 = _mm256_loadu_ps(s.add(off + l0 + 8));
            for (acc, w) in a.iter_mut().zip(&w) {
                let b = _mm256_set1_ps(*w.get_unchecked(kk));
                acc[0] = _mm256_fmadd_ps(b, x0, acc[0]);
                acc[1] = _mm256_fmadd_ps(b, x1, acc[1]);
            }
        }
        for (r, acc) in a.iter().enumerate() {
            _mm256_storeu_ps(o.add(at(r, 0)), acc[0]);
            _mm256_storeu_ps(o.add(at(r, 1)), acc[1]);
        }
    }
}

/// [`tail_avx2`] with one vector a row where the tail fits in 8 steps, else two.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn tail_rows_avx2<const R: usize>(
    m: RowMajor<'_>,
    taps: taps::Taps<'_>,
    at: (usize, usize, usize),
    out: &mut [f32],
) {
    if at.2 > 8 {
        tail_avx2::<R, 2>(m, taps, at, out);
    } else {
        tail_avx2::<R, 1>(m, taps, at, out);
    }
}

/// The last `lb` (< 16) steps of R rows of [`rows_times`] in AVX2 registers, H (1 or 2) vectors
/// of 8 steps a row: masked loads read and masked stores write only those steps, and each of
/// them gets the FMAs of the portable loop in the same order, so the same bits. Blocked like
/// [`block_avx2`]: a row at a time kept one accumulator, so each FMA waited on the last one's
/// latency (the encoder's stage-2 and stage-3 convolutions run 168 and 36 steps, tails of 8 and
/// 4; `bench planner`'s encoder took about 6% less time with R-row tails).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[allow(unsafe_code)]
fn tail_avx2<const R: usize, const H: usize>(
    m: RowMajor<'_>,
    taps: taps::Taps<'_>,
    (r0, l0, lb): (usize, usize, usize),
    out: &mut [f32],
) {
    use std::arch::x86_64::{
        __m256, _mm256_cmpgt_epi32, _mm256_fmadd_ps, _mm256_maskload_ps, _mm256_maskstore_ps,
        _mm256_set1_epi32, _mm256_set1_ps, _mm256_setr_epi32, _mm256_setzero_ps,
        _mm256_setzero_si256,
    };
    let (src, offs, n) = (taps.src(), taps.offs(), taps.n());
    // As in `block_avx2`: each tap's row holds n values, so steps l0..l0 + lb lie inside.
    assert!((1..=2).contains(&H) && lb > 8 * (H - 1) && lb <= 8 * H && l0 + lb <= n);
    assert!(out.len() >= (r0 + R) * n);
    assert!(r0 + R <= m.rows && m.w.len() >= m.rows * m.kn && m.kn == offs.len());
    let w: [&[f32]; R] = std::array::from_fn(|r| &m.w[(r0 + r) * m.kn..][..m.kn]);
    let lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let mut mask = [_mm256_setzero_si256(); H];
    for (h, mask) in mask.iter_mut().enumerate() {
        *mask = _mm256_cmpgt_epi32(_mm256_set1_epi32((lb - 8 * h) as i32), lane);
    }
    // SAFETY: the masks let through steps l0..l0 + lb only, inside every slice by the asserts
    // above and by `Taps`; masked-off lanes are neither read nor written.
    unsafe {
        let o = out.as_mut_ptr();
        let s = src.as_ptr();
        let mut a = [[_mm256_setzero_ps(); H]; R];
        for (r, acc) in a.iter_mut().enumerate() {
            for h in 0..H {
                acc[h] = _mm256_maskload_ps(o.add((r0 + r) * n + l0 + 8 * h), mask[h]);
            }
        }
        for (kk, &off) in offs.iter().enumerate() {
            let mut x: [__m256; H] = [_mm256_setzero_ps(); H];
            for h in 0..H {
                x[h] = _mm256_maskload_ps(s.add(off + l0 + 8 * h), mask[h]);
            }
            for (acc, w) in a.iter_mut().zip(&w) {
                let b = _mm256_set1_ps(*w.get_unchecked(kk));
                for h in 0..H {
                    acc[h] = _mm256_fmadd_ps(b, x[h], acc[h]);
                }
            }
        }
        for (r, acc) in a.iter().enumerate() {
            for h in 0..H {
                _mm256_maskstore_ps(o.add((r0 + r) * n + l0 + 8 * h), mask[h], acc[h]);
            }
        }
    }
}

/// x <- e^(x - by), eight at a time (vector instructions).
#[inline(always)]
fn exp_shifted(x: &mut [f32], by: f32) {
    let mut chunks = x.chunks_exact_mut(8);
    for c in &mut chunks {
        let c: &mut [f32; 8] = c.try_into().expect("8 wide");
        for v in c.iter_mut() {
            *v = exp_f32(*v - by);
        }
    }
    for v in chunks.into_remainder() {
        *v = exp_f32(*v - by);
    }
}

/// The sum of `x` in eight lanes, then the lanes and the tail in order: a fixed order, in
/// vector instructions.
#[inline(always)]
fn lane_sum(x: &[f32]) -> f32 {
    let mut acc = [0f32; 8];
    let mut chunks = x.chunks_exact(8);
    for c in &mut chunks {
        for (a, &v) in acc.iter_mut().zip(c) {
            *a += v;
        }
    }
    acc.iter().sum::<f32>() + chunks.remainder().iter().sum::<f32>()
}

#[inline(always)]
fn silu(x: &mut [f32]) {
    // Eight at a time, so that the loop is compiled to vector instructions (it was not).
    let mut chunks = x.chunks_exact_mut(8);
    for c in &mut chunks {
        let c: &mut [f32; 8] = c.try_into().expect("8 wide");
        let mut e = [0f32; 8];
        for (e, v) in e.iter_mut().zip(c.iter()) {
            *e = exp_f32(-*v);
        }
        for (v, e) in c.iter_mut().zip(&e) {
            *v /= 1.0 + e;
        }
    }
    for v in chunks.into_remainder() {
        *v /= 1.0 + exp_f32(-*v);
    }
}

#[derive(Debug)]
struct Norm {
    w: Vec<f32>,
    b: Vec<f32>,
    groups: usize,
    eps: f64,
}

impl Norm {
    fn from(n: &tch::nn::GroupNorm) -> Result<Self, ModelError> {
        let c = n.num_channels as usize;
        let ones = || vec![1f32; c];
        Ok(Self {
            w: n.ws
                .as_ref()
                .map_or_else(|| Ok(ones()), |w| floats(w, "a norm"))?,
            b: n.bs
                .as_ref()
                .map_or_else(|| Ok(vec![0f32; c]), |b| floats(b, "a norm"))?,
            groups: n.num_groups as usize,
            eps: 1e-5,
        })
    }

    /// Group norm of `x` `[C, L]` into `out`, then SiLU when `act`.
    #[inline(always)]
    fn forward(&self, x: &[f32], l: usize, out: &mut Vec<f32>, act: bool) {
        let c = self.w.len();
        let per = c / self.groups;
        out.clear();
        out.resize(c * l, 0.0);
        for g in 0..self.groups {
            let span = g * per * l..(g + 1) * per * l;
            let xs = &x[span.clone()];
            let n = xs.len() as f32;
            // Two passes, each summed in 8 lanes (a vector register) and the lanes in order.
            let mean = lane_sum(xs) / n;
            let mut acc = [0f32; 8];
            let mut chunks = xs.chunks_exact(8);
            for c in &mut chunks {
                for (a, &v) in acc.iter_mut().zip(c) {
                    *a += (v - mean) * (v - mean);
                }
            }
            let tail: f32 = chunks
                .remainder()
                .iter()
                .map(|&v| (v - mean) * (v - mean))
                .sum();
            let var = (acc.iter().sum::<f32>() + tail) / n;
            let inv = 1.0 / (f64::from(var) + self.eps).sqrt() as f32;
            for ch in g * per..(g + 1) * per {
                let scale = self.w[ch] * inv;
                let shift = self.b[ch] - mean * scale;
                let row = ch * l..(ch + 1) * l;
                let dst = &mut out[row.clone()];
                for (o, &v) in dst.iter_mut().zip(&x[row]) {
                    *o = v * scale + shift;
                }
                if act {
                    silu(dst);
                }
            }
        }
    }
}

/// `out` <- `bias` repeated `n` times per row: `[bias.len(), n]`, the start of each sum.
#[inline(always)]
fn bias_rows(bias: &[f32], n: usize, out: &mut Vec<f32>) {
    out.clear();
    for &b in bias {
        out.extend(std::iter::repeat_n(b, n));
    }
}

/// The outputs o < `len` whose input o * stride + tap - pad lies in [0, side): one run.
#[inline(always)]
fn inside(tap: usize, pad: usize, stride: usize, side: usize, len: usize) -> (usize, usize) {
    let first = pad.saturating_sub(tap).div_ceil(stride);
    let end = (side + pad).saturating_sub(tap).div_ceil(stride).min(len);
    (first, end.max(first))
}

#[derive(Debug)]
struct Conv {
    w: Vec<f32>,
    b: Vec<f32>,
    c_in: usize,
    c_out: usize,
    k: usize,
    stride: usize,
    pad: usize,
}

impl Conv {
    /// A 1D convolution's weights, or a square 2D one's `[c_out, c_in * k * k]` (k its side).
    fn from<ND>(c: &super::rows::Conv<ND>) -> Result<Self, ModelError> {
        let (ws, bs) = c.weights();
        let size = ws.size();
        let (c_out, c_in, k) = (size[0] as usize, size[1] as usize, size[2] as usize);
        let (stride, pad) = c.stride_padding();
        Ok(Self {
            w: floats(ws, "a convolution")?,
            b: bs.map_or_else(|| Ok(vec![0f32; c_out]), |b| floats(b, "a convolution"))?,
            c_in,
            c_out,
            k,
            stride: stride as usize,
            pad: pad as usize,
        })
    }

    fn out_len(&self, l_in: usize) -> usize {
        (l_in + 2 * self.pad - self.k) / self.stride + 1
    }

    /// `x` `[c_in, l_in]` -> `out` `[c_out, l_out]`; `col` and `offs` are scratch.
    #[inline(always)]
    fn forward(
        &self,
        x: &[f32],
        l_in: usize,
        col: &mut Vec<f32>,
        offs: &mut Vec<usize>,
        out: &mut Vec<f32>,
    ) -> usize {
        bias_rows(&self.b, self.out_len(l_in), out);
        self.accumulate(x, l_in, col, offs, out)
    }

    /// `out` `[c_out, l_out]` += the convolution of `x` without its bias: each sum starts from
    /// what `out` holds (the bias and whatever the caller adds to it, so that no pass adds it
    /// after).
    #[inline(always)]
    fn accumulate(
        &self,
        x: &[f32],
        l_in: usize,
        col: &mut Vec<f32>,
        offs: &mut Vec<usize>,
        out: &mut [f32],
    ) -> usize {
        let l_out = self.out_len(l_in);
        assert_eq!(
            out.len(),
            self.c_out * l_out,
            "a convolution's start values"
        );
        let rows = self.c_in * self.k;
        offs.clear();
        let input: &[f32] = if self.k == 1 && self.stride == 1 && self.pad == 0 {
            offs.extend((0..rows).map(|kk| kk * l_in));
            x
        } else if self.stride == 1 {
            // The input padded once; row (ci, j) of the im2col matrix is the padded row of ci
            // read from j on.
            let lp = l_in + 2 * self.pad;
            // Written in one pass: each row's padding, then the row.
            col.clear();
            for src in x.chunks_exact(l_in).take(self.c_in) {
                col.extend(std::iter::repeat_n(0.0, self.pad));
                col.extend_from_slice(src);
                col.extend(std::iter::repeat_n(0.0, self.pad));
            }
            offs.extend((0..self.c_in).flat_map(|ci| (0..self.k).map(move |j| ci * lp + j)));
            col
        } else {
            offs.extend((0..rows).map(|kk| kk * l_out));
            col.clear();
            col.resize(rows * l_out, 0.0);
            for ci in 0..self.c_in {
                let src = &x[ci * l_in..(ci + 1) * l_in];
                for j in 0..self.k {
                    let dst = &mut col[(ci * self.k + j) * l_out..][..l_out];
                    // Output l reads input l * stride + j - pad: the outputs whose input lies
                    // inside [0, l_in) form one run; the rest stay zero (the padding).
                    let (first, end) = inside(j, self.pad, self.stride, l_in, l_out);
                    if first < end {
                        let from = src[first * self.stride + j - self.pad..]
                            .iter()
                            .step_by(self.stride);
                        for (d, &v) in dst[first..end].iter_mut().zip(from) {
                            *d = v;
                        }
                    }
                }
            }
            col
        };
        let w = RowMajor {
            w: &self.w,
            kn: rows,
            rows: self.c_out,
        };
        rows_times(w, input, offs, l_out, out);
        l_out
    }
}

#[derive(Debug)]
struct Linear {
    w: Vec<f32>,
    b: Vec<f32>,
    c_in: usize,
    c_out: usize,
}

impl Linear {
    fn from(lin: &tch::nn::Linear) -> Result<Self, ModelError> {
        let size = lin.ws.size();
        let (c_out, c_in) = (size[0] as usize, size[1] as usize);
        Ok(Self {
            w: floats(&lin.ws, "a linear layer")?,
            b: lin
                .bs
                .as_ref()
                .map_or_else(|| Ok(vec![0f32; c_out]), |b| floats(b, "a linear layer"))?,
            c_in,
            c_out,
        })
    }

    /// Applied to each column of `x` `[c_in, L]` (a sequence, channel-major): `out` `[c_out, L]`.
    #[inline(always)]
    fn columns(&self, x: &[f32], l: usize, offs: &mut Vec<usize>, out: &mut Vec<f32>) {
        bias_rows(&self.b, l, out);
        self.accumulate_columns(x, l, offs, out);
    }

    /// [`columns`](Self::columns) onto `out` `[c_out, L]`, which holds the sums' start values
    /// (the bias and what the caller adds to it).
    #[inline(always)]
    fn accumulate_columns(&self, x: &[f32], l: usize, offs: &mut Vec<usize>, out: &mut [f32]) {
        assert_eq!(out.len(), self.c_out * l, "a linear layer's start values");
        offs.clear();
        offs.extend((0..self.c_in).map(|kk| kk * l));
        let w = RowMajor {
            w: &self.w,
            kn: self.c_in,
            rows: self.c_out,
        };
        rows_times(w, x, offs, l, out);
    }
}

/// The buffers of one U-Net call, kept across calls.
#[derive(Debug, Default)]
pub struct Scratch {
    a: Vec<f32>,
    b: Vec<f32>,
    c: Vec<f32>,
    col: Vec<f32>,
    offs: Vec<usize>,
    scores: Vec<f32>,
    s1: Vec<f32>,
    s2: Vec<f32>,
    h: Vec<f32>,
}

#[derive(Debug)]
struct ResBlock {
    norm1: Norm,
    conv1: Conv,
    norm2: Norm,
    conv2: Conv,
    skip: Option<Conv>,
    t_at: usize,
}

impl ResBlock {
    /// `x` `[c_in, l]` -> `out` `[c_out, l]`.
    #[inline(always)]
    fn forward(&self, x: &[f32], l: usize, shift: &[f32], s: &mut Scratch, out: &mut Vec<f32>) {
        self.norm1.forward(x, l, &mut s.a, true);
        // conv1's sums start from its bias plus the block's time shift, and conv2's from its
        // bias plus the skip path (the input, or its 1x1 convolution): no pass adds either after.
        s.b.clear();
        for (ch, &b) in self.conv1.b.iter().enumerate() {
            s.b.extend(std::iter::repeat_n(b + shift[self.t_at + ch], l));
        }
        self.conv1
            .accumulate(&s.a, l, &mut s.col, &mut s.offs, &mut s.b);
        self.norm2.forward(&s.b, l, &mut s.a, true);
        out.clear();
        match &self.skip {
            Some(skip) => {
                for (&b, &bs) in self.conv2.b.iter().zip(&skip.b) {
                    out.extend(std::iter::repeat_n(b + bs, l));
                }
                skip.accumulate(x, l, &mut s.col, &mut s.offs, out);
            }
            None => {
                for (&b, row) in self.conv2.b.iter().zip(x.chunks_exact(l)) {
                    out.extend(row.iter().map(|&v| v + b));
                }
            }
        }
        self.conv2.accumulate(&s.a, l, &mut s.col, &mut s.offs, out);
    }
}

#[derive(Debug)]
struct CrossAttention {
    norm: Norm,
    q: Linear,
    kv: Linear,
    out: Linear,
    heads: usize,
}

/// One attention site's keys and values of one row, `[heads, N, c / heads]` each.
#[derive(Debug, Clone)]
struct KeysValues {
    k: Vec<f32>,
    v: Vec<f32>,
    n: usize,
}

impl CrossAttention {
    /// The keys and values of tokens `[D, n]` (channel-major).
    #[inline(always)]
    fn keys_values(&self, tokens: &[f32], n: usize, s: &mut Scratch) -> KeysValues {
        let c = self.q.c_out;
        let dh = c / self.heads;
        self.kv.columns(tokens, n, &mut s.offs, &mut s.a);
        // Row j of `kv`'s output `[2c, n]` is (key or value, head, channel) = (j / c,
        // (j % c) / dh, j % dh), as libtorch's view of it; each head's block is laid out
        // `[n, dh]` for the attention products.
        let heads = |half: usize| {
            let mut out = vec![0f32; c * n];
            for (j, row) in s.a[half * c * n..][..c * n].chunks_exact(n).enumerate() {
                let (h, d) = (j / dh, j % dh);
                for (i, &v) in row.iter().enumerate() {
                    out[(h * n + i) * dh + d] = v;
                }
            }
            out
        };
        KeysValues {
            k: heads(0),
            v: heads(1),
            n,
        }
    }

    /// `x` `[c, l]` += attention to `kv`, in place.
    #[inline(always)]
    fn forward(&self, x: &mut [f32], l: usize, kv: &KeysValues, s: &mut Scratch) {
        let c = self.q.c_out;
        let dh = c / self.heads;
        let n = kv.n;
        self.norm.forward(x, l, &mut s.a, false);
        self.q.columns(&s.a, l, &mut s.offs, &mut s.b);
        s.c.clear();
        s.c.resize(c * l, 0.0);
        s.scores.clear();
        s.scores.resize(l * n, 0.0);
        let scale = 1.0 / (dh as f32).sqrt();
        for h in 0..self.heads {
            // scores [l, n] = q_h [l, dh] k_h^T [dh, n] / sqrt(dh)
            let q = Strided {
                data: &s.b[h * dh * l..],
                rs: 1,
                cs: l,
            };
            let k = Strided {
                data: &kv.k[h * n * dh..],
                rs: 1,
                cs: dh,
            };
            gemm((l, dh, n), scale, q, k, 0.0, (&mut s.scores, n));
            for row in s.scores.chunks_exact_mut(n) {
                let max = row.iter().copied().fold(f32::NEG_INFINITY, f32::max);
                exp_shifted(row, max);
                let inv = 1.0 / lane_sum(row);
                for v in row.iter_mut() {
                    *v *= inv;
                }
            }
            // a_h^T [dh, l] = v_h^T [dh, n] p^T [n, l]
            let v = Strided {
                data: &kv.v[h * n * dh..],
                rs: 1,
                cs: dh,
            };
            let p = Strided {
                data: &s.scores,
                rs: 1,
                cs: n,
            };
            gemm((dh, n, l), 1.0, v, p, 0.0, (&mut s.c[h * dh * l..], l));
        }
        // The output projection's sums start from x plus its bias: the residual in place.
        for (&b, row) in self.out.b.iter().zip(x.chunks_exact_mut(l)) {
            for v in row {
                *v += b;
            }
        }
        self.out.accumulate_columns(&s.c, l, &mut s.offs, x);
    }
}

/// The vector field's weights, copied out of a [`super::field::VectorField`] in float.
#[derive(Debug)]
pub struct NativeField {
    inp: Conv,
    down1: ResBlock,
    attn1: CrossAttention,
    ds1: Conv,
    down2: ResBlock,
    attn2: CrossAttention,
    ds2: Conv,
    mid1: ResBlock,
    attn_mid: CrossAttention,
    mid2: ResBlock,
    up2: ResBlock,
    up1: ResBlock,
    out_norm: Norm,
    out: Conv,
}

/// One plan's conditioning: each attention site's keys and values.
#[derive(Debug, Clone)]
pub struct NativeContext {
    skip1: KeysValues,
    skip2: KeysValues,
    mid: KeysValues,
}

/// Nearest upsampling of `x` `[c, l]` to `[c, 2 l]` (libtorch's `upsample_nearest1d` by 2
/// takes source index floor(i / 2)), appended to `out`.
#[inline(always)]
fn upsample2_into(x: &[f32], l: usize, out: &mut Vec<f32>) {
    for row in x.chunks_exact(l) {
        for &v in row {
            out.push(v);
            out.push(v);
        }
    }
}

impl NativeField {
    pub(super) fn new(parts: super::field::NativeParts<'_>) -> Result<Self, ModelError> {
        let res = |r: super::field::ResParts<'_>| -> Result<ResBlock, ModelError> {
            Ok(ResBlock {
                norm1: Norm::from(r.norm1)?,
                conv1: Conv::from(r.conv1)?,
                norm2: Norm::from(r.norm2)?,
                conv2: Conv::from(r.conv2)?,
                skip: r.skip.map(Conv::from).transpose()?,
                t_at: r.t_at as usize,
            })
        };
        let attn = |a: super::field::AttnParts<'_>| -> Result<CrossAttention, ModelError> {
            Ok(CrossAttention {
                norm: Norm::from(a.norm)?,
                q: Linear::from(a.q)?,
                kv: Linear::from(a.kv)?,
                out: Linear::from(a.out)?,
                heads: a.heads as usize,
            })
        };
        Ok(Self {
            inp: Conv::from(parts.inp)?,
            down1: res(parts.down1)?,
            attn1: attn(parts.attn1)?,
            ds1: Conv::from(parts.ds1)?,
            down2: res(parts.down2)?,
            attn2: attn(parts.attn2)?,
            ds2: Conv::from(parts.ds2)?,
            mid1: res(parts.mid1)?,
            attn_mid: attn(parts.attn_mid)?,
            mid2: res(parts.mid2)?,
            up2: res(parts.up2)?,
            up1: res(parts.up1)?,
            out_norm: Norm::from(parts.out_norm)?,
            out: Conv::from(parts.out)?,
        })
    }

    /// One plan's conditioning from its tokens `[D, n]` (channel-major).
    #[inline(always)]
    pub fn context(&self, tokens: &[f32], n: usize, s: &mut Scratch) -> NativeContext {
        NativeContext {
            skip1: self.attn1.keys_values(tokens, n, s),
            skip2: self.attn2.keys_values(tokens, n, s),
            mid: self.attn_mid.keys_values(tokens, n, s),
        }
    }

    /// u(x, t | c) for one plan: `x` `[2, l]` channel-major, `shift` every block's time shift
    /// at t, into `out` `[2, l]`.
    pub fn forward(
        &self,
        x: &[f32],
        l: usize,
        shift: &[f32],
        ctx: &NativeContext,
        s: &mut Scratch,
        out: &mut Vec<f32>,
    ) {
        #[cfg(target_arch = "x86_64")]
        if *HAS_AVX2_FMA {
            // SAFETY: the CPU has AVX2 and FMA (checked at run time above).
            #[allow(unsafe_code)]
            unsafe {
                self.forward_avx2(x, l, shift, ctx, s, out)
            };
            return;
        }
        self.forward_any(x, l, shift, ctx, s, out);
    }

    /// [`forward`](Self::forward) compiled for AVX2 and FMA: the same operations in the same
    /// order (no fast-math, fused multiply-adds only where `mul_add` asks), so the same bits.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn forward_avx2(
        &self,
        x: &[f32],
        l: usize,
        shift: &[f32],
        ctx: &NativeContext,
        s: &mut Scratch,
        out: &mut Vec<f32>,
    ) {
        self.forward_any(x, l, shift, ctx, s, out);
    }

    #[inline(always)]
    fn forward_any(
        &self,
        x: &[f32],
        l: usize,
        shift: &[f32],
        ctx: &NativeContext,
        s: &mut Scratch,
        out: &mut Vec<f32>,
    ) {
        let (mut s1, mut s2, mut h) = (
            std::mem::take(&mut s.s1),
            std::mem::take(&mut s.s2),
            std::mem::take(&mut s.h),
        );
        self.inp.forward(x, l, &mut s.col, &mut s.offs, &mut h);
        self.down1.forward(&h, l, shift, s, &mut s1);
        self.attn1.forward(&mut s1, l, &ctx.skip1, s);
        let l2 = self.ds1.forward(&s1, l, &mut s.col, &mut s.offs, &mut h);
        self.down2.forward(&h, l2, shift, s, &mut s2);
        self.attn2.forward(&mut s2, l2, &ctx.skip2, s);
        let l4 = self.ds2.forward(&s2, l2, &mut s.col, &mut s.offs, &mut h);
        self.mid1.forward(&h, l4, shift, s, out);
        self.attn_mid.forward(out, l4, &ctx.mid, s);
        self.mid2.forward(out, l4, shift, s, &mut h);
        out.clear();
        upsample2_into(&h, l4, out);
        out.extend_from_slice(&s2);
        self.up2.forward(out, l2, shift, s, &mut h);
        out.clear();
        upsample2_into(&h, l2, out);
        out.extend_from_slice(&s1);
        self.up1.forward(out, l, shift, s, &mut h);
        self.out_norm.forward(&h, l, &mut s.a, true);
        self.out.forward(&s.a, l, &mut s.col, &mut s.offs, out);
        (s.s1, s.s2, s.h) = (s1, s2, h);
    }
}

#[cfg(target_arch = "x86_64")]
static HAS_AVX2_FMA: std::sync::LazyLock<bool> = std::sync::LazyLock::new(|| {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
});
#[cfg(not(target_arch = "x86_64"))]
static HAS_AVX2_FMA: std::sync::LazyLock<bool> = std::sync::LazyLock::new(|| false);

/// The native path's state across plans: the weights (copied once), every visited t's time
/// shift, and the buffers. Build a new one when the weights change.
#[derive(Debug)]
pub struct NativeState {
    pub(super) encoder: encoder::NativeEncoder,
    pub(super) field: NativeField,
    pub(super) shifts: BTreeMap<u32, Vec<f32>>,
    pub(super) scratch: Scratch,
    pub(super) encoder_scratch: encoder::EncoderScratch,
    pub(super) tokens: Vec<f32>,
}

impl NativeState {
    pub(super) fn new(encoder: encoder::NativeEncoder, field: NativeField) -> Self {
        Self {
            encoder,
            field,
            shifts: BTreeMap::new(),
            scratch: Scratch::default(),
            encoder_scratch: encoder::EncoderScratch::default(),
            tokens: Vec::new(),
        }
    }

    /// One raster's conditioning (u8 `[C, side, side]`): the encoder, then each attention
    /// site's keys and values.
    pub fn condition(&mut self, raster: &[u8]) -> NativeContext {
        #[cfg(target_arch = "x86_64")]
        if *HAS_AVX2_FMA {
            // SAFETY: the CPU has AVX2 and FMA (checked at run time above).
            #[allow(unsafe_code)]
            return unsafe { self.condition_avx2(raster) };
        }
        self.condition_any(raster)
    }

    /// [`condition`](Self::condition) compiled for AVX2 and FMA: the same operations in the
    /// same order, so the same bits (and `mul_add` an instruction, not a call).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn condition_avx2(&mut self, raster: &[u8]) -> NativeContext {
        self.condition_any(raster)
    }

    #[inline(always)]
    fn condition_any(&mut self, raster: &[u8]) -> NativeContext {
        let n = self
            .encoder
            .forward(raster, &mut self.encoder_scratch, &mut self.tokens);
        self.field.context(&self.tokens, n, &mut self.scratch)
    }
}

/// [`super::Solver::integrate`] on one plan's numbers, with the same arithmetic in the same
/// order (steps of `h` in f64, times handed to `u` as f32, updates in f32): `u(x, t, out)`
/// writes the velocity at (x, t).
pub fn integrate(
    solver: super::Solver,
    steps: usize,
    x: &mut [f32],
    mut u: impl FnMut(&[f32], f32, &mut Vec<f32>) -> Result<(), ModelError>,
) -> Result<(), ModelError> {
    use super::Solver;
    let h = 1.0 / steps as f64;
    let (mut k1, mut k2, mut k3, mut k4) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut probe = Vec::new();
    let along = |x: &[f32], k: &[f32], by: f64, out: &mut Vec<f32>| {
        let by = by as f32;
        out.clear();
        out.extend(x.iter().zip(k).map(|(x, k)| x + k * by));
    };
    for i in 0..steps {
        let t = i as f64 * h;
        match solver {
            Solver::Euler => {
                u(x, t as f32, &mut k1)?;
                let h = h as f32;
                for (x, k) in x.iter_mut().zip(&k1) {
                    *x += k * h;
                }
            }
            Solver::Heun => {
                u(x, t as f32, &mut k1)?;
                along(x, &k1, h, &mut probe);
                u(&probe, (t + h) as f32, &mut k2)?;
                let half = (0.5 * h) as f32;
                for ((x, a), b) in x.iter_mut().zip(&k1).zip(&k2) {
                    *x += (a + b) * half;
                }
            }
            Solver::Rk4 => {
                u(x, t as f32, &mut k1)?;
                along(x, &k1, 0.5 * h, &mut probe);
                u(&probe, (t + 0.5 * h) as f32, &mut k2)?;
                along(x, &k2, 0.5 * h, &mut probe);
                u(&probe, (t + 0.5 * h) as f32, &mut k3)?;
                along(x, &k3, h, &mut probe);
                u(&probe, (t + h) as f32, &mut k4)?;
                let sixth = (h / 6.0) as f32;
                for (i, x) in x.iter_mut().enumerate() {
                    *x += (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * sixth;
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp_f32_is_within_3e_7_of_the_library_exp_over_the_range_it_meets() {
        let mut worst = 0f64;
        for i in -8700..=8800 {
            let x = i as f32 * 0.01;
            let want = f64::from(x).exp();
            let got = f64::from(exp_f32(x));
            worst = worst.max(((got - want) / want).abs());
        }
        assert!(worst < 3e-7, "largest relative error {worst:.2e}");
        assert!(exp_f32(-1000.0) > 0.0 && exp_f32(1000.0).is_finite());
    }

    #[test]
    fn the_native_path_is_the_default_on_the_cpu_in_float_and_refused_elsewhere() {
        use InferencePath::{Native, Tch};
        assert_eq!(InferencePath::resolve(None, true, false), Ok(Native));
        assert_eq!(InferencePath::resolve(None, false, false), Ok(Tch));
        assert_eq!(InferencePath::resolve(None, true, true), Ok(Tch));
        assert_eq!(InferencePath::resolve(Some(Tch), true, false), Ok(Tch));
        for (cpu, bf16) in [(false, false), (true, true)] {
            let e = InferencePath::resolve(Some(Native), cpu, bf16).expect_err("refused");
            assert!(e.contains("--inference tch"), "{e}");
        }
        // Settings written before the path existed read as libtorch's, and libtorch's is not
        // written, so their files stay as they were.
        #[derive(Serialize, Deserialize)]
        struct S {
            #[serde(default, skip_serializing_if = "InferencePath::is_tch")]
            inference: InferencePath,
        }
        let old: S = serde_json::from_str("{}").expect("old settings");
        assert_eq!(old.inference, Tch);
        assert_eq!(serde_json::to_string(&old).ok().as_deref(), Some("{}"));
    }

    #[test]
    fn the_avx2_blocks_compute_the_bits_of_the_portable_loop() {
        // Rows: 9 (a block of 6 and three rows), 10 (blocks of 6 and 4), 13 (two of 6 and a
        // row); steps: 40 (two blocks of 16 and a tail of 8), then tails of 4 and 13 (masked
        // AVX2 rows); 37 terms per sum, from a bias.
        for rows in [9, 10, 13] {
            for n in [40, 36, 45] {
                blocks_and_loop_agree(rows, 37, n);
            }
        }
    }

    fn blocks_and_loop_agree(rows: usize, kn: usize, n: usize) {
        let w: Vec<f32> = (0..rows * kn).map(|i| (i as f32 * 0.731).sin()).collect();
        let src: Vec<f32> = (0..kn * n + 5).map(|i| (i as f32 * 0.173).cos()).collect();
        // Every source row read at an odd shift, as a padded convolution reads it.
        let offs: Vec<usize> = (0..kn).map(|kk| kk * n + kk % 3).collect();
        let bias: Vec<f32> = (0..rows * n).map(|i| (i % 7) as f32 * 0.1).collect();
        let (mut simd, mut plain) = (bias.clone(), bias);
        let m = RowMajor { w: &w, kn, rows };
        rows_times_on(*HAS_AVX2_FMA, m, &src, &offs, n, &mut simd);
        rows_times_on(false, m, &src, &offs, n, &mut plain);
        let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&simd), bits(&plain));
    }

    #[test]
    fn padded_convolutions_of_every_stride_are_the_direct_sum() {
        // 2 -> 5 channels (a block of 4 rows and one left over), over 37 steps (two blocks of
        // 16 and a tail): k 3 with padding 1 at stride 1 and 2, and a 1x1 convolution.
        for (c_in, c_out, k, stride, pad, l_in) in [
            (2, 5, 3, 1, 1, 37),
            (2, 5, 3, 2, 1, 37),
            (3, 5, 1, 1, 0, 33),
        ] {
            let w: Vec<f32> = (0..c_out * c_in * k)
                .map(|i| (i as f32 * 0.37).sin())
                .collect();
            let x: Vec<f32> = (0..c_in * l_in).map(|i| (i as f32 * 0.11).cos()).collect();
            let conv = Conv {
                w: w.clone(),
                b: (0..c_out).map(|i| 0.5 - 0.25 * i as f32).collect(),
                c_in,
                c_out,
                k,
                stride,
                pad,
            };
            let (mut col, mut offs, mut out) = (Vec::new(), Vec::new(), Vec::new());
            let l_out = conv.forward(&x, l_in, &mut col, &mut offs, &mut out);
            assert_eq!(l_out, (l_in + 2 * pad - k) / stride + 1);
            for co in 0..c_out {
                for l in 0..l_out {
                    let mut want = f64::from(conv.b[co]);
                    for ci in 0..c_in {
                        for j in 0..k {
                            let at = (l * stride + j) as isize - pad as isize;
                            if (0..l_in as isize).contains(&at) {
                                want += f64::from(w[(co * c_in + ci) * k + j])
                                    * f64::from(x[ci * l_in + at as usize]);
                            }
                        }
                    }
                    let got = f64::from(out[co * l_out + l]);
                    assert!(
                        (got - want).abs() < 1e-5,
                        "k {k} stride {stride}: ({co}, {l}): {got} against {want}"
                    );
                }
            }
        }
    }
}
