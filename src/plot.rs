//! Small PNG charts (histograms) with an 8x8 bitmap font: enough for the dataset's plots without
//! a plotting stack.
use std::path::Path;

const W: usize = 900;
const H: usize = 520;
const LEFT: usize = 90;
const RIGHT: usize = 30;
const TOP: usize = 60;
const BOTTOM: usize = 80;

struct Canvas {
    rgb: Vec<u8>,
}

impl Canvas {
    fn new() -> Self {
        Canvas {
            rgb: vec![255; W * H * 3],
        }
    }
    fn px(&mut self, x: usize, y: usize, c: [u8; 3]) {
        if x < W && y < H {
            self.rgb[(y * W + x) * 3..(y * W + x) * 3 + 3].copy_from_slice(&c);
        }
    }
    fn rect(&mut self, x0: usize, y0: usize, x1: usize, y1: usize, c: [u8; 3]) {
        for y in y0..y1.min(H) {
            for x in x0..x1.min(W) {
                self.px(x, y, c);
            }
        }
    }
    /// Text with its top-left corner at (x, y), `scale` pixels per font pixel.
    fn text(&mut self, x: usize, y: usize, s: &str, scale: usize) {
        for (i, ch) in s.chars().enumerate() {
            let glyph = font8x8::legacy::BASIC_LEGACY[(ch as usize).min(127)];
            for (row, bits) in glyph.iter().enumerate() {
                for col in 0..8 {
                    if bits >> col & 1 == 1 {
                        self.rect(
                            x + (i * 8 + col) * scale,
                            y + row * scale,
                            x + (i * 8 + col + 1) * scale,
                            y + (row + 1) * scale,
                            [30, 30, 30],
                        );
                    }
                }
            }
        }
    }
    fn text_width(s: &str, scale: usize) -> usize {
        s.chars().count() * 8 * scale
    }
}

/// One histogram series: a label, its bin counts and a colour.
#[derive(Debug)]
pub struct Series<'a> {
    pub label: &'a str,
    pub counts: &'a [u64],
    pub color: [u8; 3],
}

fn tick(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".to_owned()
    } else if a >= 10.0 {
        format!("{v:.0}")
    } else if a >= 1.0 {
        format!("{v:.1}")
    } else if a >= 0.01 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    }
}

/// Writes a histogram over uniform bins from `lo` to `hi` of each series as the share of its
/// frames (%), the series side by side in each bin. `log_y` plots log10 of the share.
pub fn histogram_png(
    path: &Path,
    title: &str,
    x_label: &str,
    lo: f64,
    hi: f64,
    series: &[Series<'_>],
    log_y: bool,
) -> std::io::Result<()> {
    let mut c = Canvas::new();
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let bins = series.first().map_or(0, |s| s.counts.len()).max(1);
    let shares: Vec<Vec<f64>> = series
        .iter()
        .map(|s| {
            let total = s.counts.iter().sum::<u64>().max(1) as f64;
            s.counts.iter().map(|n| 100.0 * *n as f64 / total).collect()
        })
        .collect();
    let floor = 1e-3;
    let y_of = |v: f64| {
        if log_y {
            (v.max(floor) / floor).log10()
        } else {
            v
        }
    };
    let y_max = shares
        .iter()
        .flatten()
        .map(|v| y_of(*v))
        .fold(0.0f64, f64::max)
        .max(1e-9)
        * 1.05;
    c.text((W - Canvas::text_width(title, 2)) / 2, 18, title, 2);
    // Axes.
    c.rect(LEFT, TOP, LEFT + 2, TOP + ph, [0, 0, 0]);
    c.rect(LEFT, TOP + ph, LEFT + pw, TOP + ph + 2, [0, 0, 0]);
    for (i, vals) in shares.iter().enumerate() {
        let bw = pw as f64 / bins as f64;
        let sub = bw / series.len() as f64;
        for (b, v) in vals.iter().enumerate() {
            if *v <= 0.0 {
                continue;
            }
            let hpx = (y_of(*v) / y_max * ph as f64).round() as usize;
            let x0 = LEFT + 2 + (b as f64 * bw + i as f64 * sub) as usize;
            let x1 = (LEFT + 2 + (b as f64 * bw + (i + 1) as f64 * sub) as usize).max(x0 + 1);
            c.rect(x0, TOP + ph - hpx.min(ph), x1, TOP + ph, series[i].color);
        }
    }
    // x ticks: 5 intervals.
    for t in 0..=5 {
        let v = lo + (hi - lo) * t as f64 / 5.0;
        let x = LEFT + (pw as f64 * t as f64 / 5.0) as usize;
        c.rect(x, TOP + ph, x + 2, TOP + ph + 8, [0, 0, 0]);
        let s = tick(v);
        c.text(
            x.saturating_sub(Canvas::text_width(&s, 1) / 2),
            TOP + ph + 12,
            &s,
            1,
        );
    }
    c.text(
        (W - Canvas::text_width(x_label, 1)) / 2,
        TOP + ph + 34,
        x_label,
        1,
    );
    // y ticks.
    for t in 0..=4 {
        let yv = y_max * t as f64 / 4.0;
        let v = if log_y { floor * 10f64.powf(yv) } else { yv };
        let y = TOP + ph - (ph as f64 * t as f64 / 4.0) as usize;
        c.rect(LEFT - 8, y, LEFT, y + 2, [0, 0, 0]);
        let s = tick(v);
        c.text(
            LEFT.saturating_sub(12 + Canvas::text_width(&s, 1)),
            y.saturating_sub(4),
            &s,
            1,
        );
    }
    c.text(
        8,
        TOP - 22,
        if log_y {
            "% of frames (log)"
        } else {
            "% of frames"
        },
        1,
    );
    // Legend.
    let mut lx = LEFT + 20;
    for s in series {
        c.rect(lx, H - 24, lx + 14, H - 10, s.color);
        c.text(lx + 20, H - 21, s.label, 1);
        lx += 40 + Canvas::text_width(s.label, 1);
    }
    let bytes = crate::fsutil::encode_png(W, H, png::ColorType::Rgb, &c.rgb)
        .map_err(std::io::Error::other)?;
    crate::fsutil::write_atomic(path, &bytes)
}

/// Counts of `values` in `bins` uniform bins over [lo, hi]; values outside go to the edge bins.
pub fn bin_uniform(values: impl Iterator<Item = f64>, lo: f64, hi: f64, bins: usize) -> Vec<u64> {
    let mut out = vec![0u64; bins];
    for v in values {
        let i = (((v - lo) / (hi - lo)) * bins as f64)
            .floor()
            .clamp(0.0, (bins - 1) as f64) as usize;
        out[i] += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn histogram_writes_a_png() {
        let dir = tempfile::tempdir().expect("tempdir");
        let p = dir.path().join("h.png");
        let counts = bin_uniform([0.0, 0.5, 0.5, 0.9, 2.0].into_iter(), 0.0, 1.0, 4);
        assert_eq!(counts, vec![1, 0, 2, 2]);
        histogram_png(
            &p,
            "test",
            "x [m]",
            0.0,
            1.0,
            &[Series {
                label: "a",
                counts: &counts,
                color: [40, 90, 200],
            }],
            false,
        )
        .expect("write");
        let bytes = std::fs::read(&p).expect("read");
        assert_eq!(&bytes[1..4], b"PNG");
    }
}

/// One line series: a label, its (x, y) points in x order and a colour.
#[derive(Debug)]
pub struct Line<'a> {
    pub label: &'a str,
    pub points: &'a [(f64, f64)],
    pub color: [u8; 3],
}

/// Writes a line chart of `lines` (a loss curve, a latency sweep). `log_y` plots log10 of y
/// (values <= 0 are left out).
pub fn line_png(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    lines: &[Line<'_>],
    log_y: bool,
) -> std::io::Result<()> {
    let mut c = Canvas::new();
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let fy = |y: f64| if log_y { y.log10() } else { y };
    let pts: Vec<(f64, f64)> = lines
        .iter()
        .flat_map(|l| l.points.iter().copied())
        .filter(|(x, y)| x.is_finite() && y.is_finite() && (!log_y || *y > 0.0))
        .collect();
    let (x_lo, x_hi) = pts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (x, _)| {
            (a.min(*x), b.max(*x))
        });
    let (y_lo, y_hi) = pts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (_, y)| {
            (a.min(fy(*y)), b.max(fy(*y)))
        });
    let (x_lo, x_hi) = if x_lo < x_hi {
        (x_lo, x_hi)
    } else {
        (x_lo - 1.0, x_lo + 1.0)
    };
    let (y_lo, y_hi) = if y_lo < y_hi {
        let pad = 0.05 * (y_hi - y_lo);
        (y_lo - pad, y_hi + pad)
    } else {
        (y_lo - 1.0, y_lo + 1.0)
    };
    let to_px = |x: f64, y: f64| {
        (
            LEFT as f64 + 2.0 + (x - x_lo) / (x_hi - x_lo) * (pw as f64 - 2.0),
            (TOP + ph) as f64 - (fy(y) - y_lo) / (y_hi - y_lo) * ph as f64,
        )
    };
    c.text((W - Canvas::text_width(title, 2)) / 2, 18, title, 2);
    c.rect(LEFT, TOP, LEFT + 2, TOP + ph, [0, 0, 0]);
    c.rect(LEFT, TOP + ph, LEFT + pw, TOP + ph + 2, [0, 0, 0]);
    for l in lines {
        let usable: Vec<(f64, f64)> = l
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite() && (!log_y || *y > 0.0))
            .collect();
        for w in usable.windows(2) {
            let (a, b) = (to_px(w[0].0, w[0].1), to_px(w[1].0, w[1].1));
            let n = ((b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil() as usize).max(1);
            for i in 0..=n {
                let f = i as f64 / n as f64;
                let (x, y) = (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1));
                c.rect(
                    x as usize,
                    y as usize,
                    x as usize + 2,
                    y as usize + 2,
                    l.color,
                );
            }
        }
        for p in &usable {
            let (x, y) = to_px(p.0, p.1);
            c.rect(
                (x as usize).saturating_sub(2),
                (y as usize).saturating_sub(2),
                x as usize + 3,
                y as usize + 3,
                l.color,
            );
        }
    }
    for t in 0..=5 {
        let v = x_lo + (x_hi - x_lo) * t as f64 / 5.0;
        let x = LEFT + (pw as f64 * t as f64 / 5.0) as usize;
        c.rect(x, TOP + ph, x + 2, TOP + ph + 8, [0, 0, 0]);
        let s = tick(v);
        c.text(
            x.saturating_sub(Canvas::text_width(&s, 1) / 2),
            TOP + ph + 12,
            &s,
            1,
        );
    }
    c.text(
        (W - Canvas::text_width(x_label, 1)) / 2,
        TOP + ph + 34,
        x_label,
        1,
    );
    for t in 0..=4 {
        let yv = y_lo + (y_hi - y_lo) * t as f64 / 4.0;
        let v = if log_y { 10f64.powf(yv) } else { yv };
        let y = TOP + ph - (ph as f64 * t as f64 / 4.0) as usize;
        c.rect(LEFT - 8, y, LEFT, y + 2, [0, 0, 0]);
        let s = tick(v);
        c.text(
            LEFT.saturating_sub(12 + Canvas::text_width(&s, 1)),
            y.saturating_sub(4),
            &s,
            1,
        );
    }
    c.text(8, TOP - 22, y_label, 1);
    let mut lx = LEFT + 20;
    for l in lines {
        c.rect(lx, H - 24, lx + 14, H - 10, l.color);
        c.text(lx + 20, H - 21, l.label, 1);
        lx += 40 + Canvas::text_width(l.label, 1);
    }
    let bytes = crate::fsutil::encode_png(W, H, png::ColorType::Rgb, &c.rgb)
        .map_err(std::io::Error::other)?;
    crate::fsutil::write_atomic(path, &bytes)
}
