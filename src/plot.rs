//! PNG charts on plotters: histograms (the dataset's Table 2 plots), line charts (loss curves,
//! metrics against NFE) and stacked bars (outcome shares per category). They are drawn into a
//! memory buffer and written with `fsutil`'s encoder and atomic write, so a chart is never half
//! on disk. The font (DejaVu Sans, `assets/fonts`) is compiled in: a chart looks the same on
//! every machine and needs no fontconfig.
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

const W: u32 = 900;
const H: u32 = 520;
const FONT: &str = "sans-serif";

static DEJAVU_SANS: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

fn register_font() -> std::io::Result<()> {
    static DONE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *DONE.get_or_init(|| {
        plotters::style::register_font(FONT, FontStyle::Normal, DEJAVU_SANS).is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(std::io::Error::other(
            "the compiled-in font assets/fonts/DejaVuSans.ttf does not parse",
        ))
    }
}

fn draw_err<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> std::io::Error {
    std::io::Error::other(format!("drawing a chart: {e}"))
}

/// Draws with `draw` on a white W x H canvas, then writes it as an RGB PNG at `path`.
fn render(
    path: &Path,
    draw: impl for<'b> FnOnce(
        &DrawingArea<BitMapBackend<'b>, Shift>,
    ) -> Result<
        (),
        DrawingAreaErrorKind<<BitMapBackend<'b> as DrawingBackend>::ErrorType>,
    >,
) -> std::io::Result<()> {
    register_font()?;
    let mut rgb = vec![255u8; (W * H * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (W, H)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        draw(&root).map_err(draw_err)?;
        root.present().map_err(draw_err)?;
    }
    let bytes = crate::fsutil::encode_png(W as usize, H as usize, png::ColorType::Rgb, &rgb)
        .map_err(std::io::Error::other)?;
    crate::fsutil::write_atomic(path, &bytes)
}

/// An axis label: as few digits as the value's size needs (plotters' own prints 0.7000000001).
fn tick(v: &f64) -> String {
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

fn rgb(c: [u8; 3]) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// One histogram series: a label, its bin counts and a colour.
#[derive(Debug)]
pub struct Series<'a> {
    pub label: &'a str,
    pub counts: &'a [u64],
    pub color: [u8; 3],
}

/// The floor of a log-scale share axis (%): empty bins sit on it.
const LOG_FLOOR_PCT: f64 = 1e-3;

/// Writes a histogram over uniform bins from `lo` to `hi` of each series as the share of its
/// frames (%), the series side by side in each bin. `log_y` uses a log axis.
pub fn histogram_png(
    path: &Path,
    title: &str,
    x_label: &str,
    lo: f64,
    hi: f64,
    series: &[Series<'_>],
    log_y: bool,
) -> std::io::Result<()> {
    let bins = series.first().map_or(0, |s| s.counts.len()).max(1);
    let shares: Vec<Vec<f64>> = series
        .iter()
        .map(|s| {
            let total = s.counts.iter().sum::<u64>().max(1) as f64;
            s.counts.iter().map(|n| 100.0 * *n as f64 / total).collect()
        })
        .collect();
    let y_max = shares.iter().flatten().copied().fold(0.0f64, f64::max);
    let bin_w = (hi - lo) / bins as f64;
    let n = series.len().max(1) as f64;
    let shares = &shares;
    let bars = |k: usize, floor: f64| -> Vec<Rectangle<(f64, f64)>> {
        (0..bins)
            .filter(|i| shares[k][*i] > 0.0)
            .map(|i| {
                let x0 = lo + i as f64 * bin_w + k as f64 * bin_w / n;
                Rectangle::new(
                    [(x0, floor), (x0 + bin_w / n, shares[k][i].max(floor))],
                    rgb(series[k].color).filled(),
                )
            })
            .collect()
    };
    render(path, |root| {
        let mut b = ChartBuilder::on(root);
        b.caption(title, (FONT, 24))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(72);
        // The two axes have different coordinate types, so one body serves both as a macro.
        macro_rules! draw_bars {
            ($chart:expr, $y_desc:expr, $floor:expr) => {{
                let chart = &mut $chart;
                chart
                    .configure_mesh()
                    .x_desc(x_label)
                    .y_desc($y_desc)
                    .x_label_formatter(&tick)
                    .y_label_formatter(&tick)
                    .y_labels(8)
                    .label_style((FONT, 14))
                    .draw()?;
                for (k, s) in series.iter().enumerate() {
                    chart
                        .draw_series(bars(k, $floor))?
                        .label(s.label)
                        .legend(legend_box(s.color));
                }
                legend(chart)
            }};
        }
        if log_y {
            let mut chart = b.build_cartesian_2d(
                lo..hi,
                (LOG_FLOOR_PCT..(y_max * 2.0).max(LOG_FLOOR_PCT * 10.0)).log_scale(),
            )?;
            draw_bars!(chart, "share of frames [%] (log)", LOG_FLOOR_PCT)
        } else {
            let mut chart = b.build_cartesian_2d(lo..hi, 0.0..(y_max * 1.05).max(1e-9))?;
            draw_bars!(chart, "share of frames [%]", 0.0)
        }
    })
}

fn legend_box(c: [u8; 3]) -> impl Fn((i32, i32)) -> Rectangle<(i32, i32)> {
    move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], rgb(c).filled())
}

fn legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .configure_series_labels()
        .label_font((FONT, 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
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

/// The colours of line series, in order (matplotlib's first six).
pub const PALETTE: [[u8; 3]; 6] = [
    [31, 119, 180],
    [255, 127, 14],
    [44, 160, 44],
    [214, 39, 40],
    [148, 103, 189],
    [140, 86, 75],
];

/// One series per label, coloured from [`PALETTE`] in order.
pub fn palette_lines<'a, S: AsRef<str>>(
    labels: &'a [S],
    points: &'a [Vec<(f64, f64)>],
) -> Vec<Line<'a>> {
    labels
        .iter()
        .zip(points)
        .enumerate()
        .map(|(i, (l, p))| Line {
            label: l.as_ref(),
            points: p,
            color: PALETTE[i % PALETTE.len()],
        })
        .collect()
}

/// One line series: a label, its (x, y) points in x order and a colour.
#[derive(Debug)]
pub struct Line<'a> {
    pub label: &'a str,
    pub points: &'a [(f64, f64)],
    pub color: [u8; 3],
}

/// The x or y range of `values`, padded by 5% (or by 1 when they are all equal).
fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !lo.is_finite() {
        (0.0, 1.0)
    } else if lo < hi {
        let pad = 0.05 * (hi - lo);
        (lo - pad, hi + pad)
    } else {
        (lo - 1.0, lo + 1.0)
    }
}

/// Writes a line chart of `lines` with a marker on every point (a loss curve, a metric against
/// NFE). `log_y` uses a log axis (values <= 0 are left out).
pub fn line_png(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    lines: &[Line<'_>],
    log_y: bool,
) -> std::io::Result<()> {
    let usable: Vec<Vec<(f64, f64)>> = lines
        .iter()
        .map(|l| {
            l.points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite() && (!log_y || *y > 0.0))
                .collect()
        })
        .collect();
    let all = || usable.iter().flatten();
    let (x_lo, x_hi) = padded_range(all().map(|p| p.0));
    // Dense curves (a loss curve) get no markers, which would hide the line.
    let markers = usable.iter().map(Vec::len).max().unwrap_or(0) <= 50;
    render(path, |root| {
        let mut b = ChartBuilder::on(root);
        b.caption(title, (FONT, 24))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(80);
        macro_rules! draw_lines {
            ($chart:expr) => {{
                let chart = &mut $chart;
                chart
                    .configure_mesh()
                    .x_desc(x_label)
                    .y_desc(y_label)
                    .x_label_formatter(&tick)
                    .y_label_formatter(&tick)
                    .y_labels(8)
                    .label_style((FONT, 14))
                    .draw()?;
                for (l, pts) in lines.iter().zip(&usable) {
                    let c = rgb(l.color);
                    chart
                        .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))?
                        .label(l.label)
                        .legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
                        });
                    if markers {
                        chart.draw_series(pts.iter().map(|p| Circle::new(*p, 4, c.filled())))?;
                    }
                }
                legend(chart)
            }};
        }
        if log_y {
            let (lo, hi) = all().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.1), b.max(p.1))
            });
            let (lo, hi) = if lo.is_finite() && lo < hi {
                (lo / 1.2, hi * 1.2)
            } else if lo.is_finite() {
                (lo / 2.0, lo * 2.0)
            } else {
                (0.1, 1.0)
            };
            // Every 1..9 x 10^k in the range: a range within one decade still gets labels.
            let mut keys = Vec::new();
            for k in lo.log10().floor() as i32..=hi.log10().ceil() as i32 {
                for m in 1..=9 {
                    let v = f64::from(m) * 10f64.powi(k);
                    if (lo..=hi).contains(&v) {
                        keys.push(v);
                    }
                }
            }
            let mut chart =
                b.build_cartesian_2d(x_lo..x_hi, (lo..hi).log_scale().with_key_points(keys))?;
            draw_lines!(chart)
        } else {
            let (y_lo, y_hi) = padded_range(all().map(|p| p.1));
            let mut chart = b.build_cartesian_2d(x_lo..x_hi, y_lo..y_hi)?;
            draw_lines!(chart)
        }
    })
}

/// One filled shape of a [`sketch_png`] panel, world frame (m), drawn in the order given.
#[derive(Debug, Clone)]
pub struct Shape {
    pub points: Vec<(f64, f64)>,
    pub color: [u8; 3],
    /// Outline only, this many pixels wide, instead of filled.
    pub outline_px: Option<u32>,
}

/// One square view of a [`sketch_png`]: `half_m` metres around `center` in every direction.
#[derive(Debug, Clone)]
pub struct Panel {
    pub title: String,
    pub center: (f64, f64),
    pub half_m: f64,
    pub shapes: Vec<Shape>,
}

/// Writes `panels` side by side at equal scale and aspect (a net with footprints over it: what
/// `explain` draws), under `title`, with a legend of (label, colour).
pub fn sketch_png(
    path: &Path,
    title: &str,
    panels: &[Panel],
    legend_entries: &[(&str, [u8; 3])],
) -> std::io::Result<()> {
    let n = panels.len().max(1);
    render(path, |root| {
        let (top, rest) = root.split_vertically(40);
        top.titled(title, (FONT, 20))?;
        let (body, foot) = rest.split_vertically(H as i32 - 40 - 36);
        let cells = body.split_evenly((1, n));
        for (cell, panel) in cells.iter().zip(panels) {
            let (cx, cy) = panel.center;
            let h = panel.half_m;
            // Equal scale on both axes: the taller side shows more metres.
            let (w_px, h_px) = cell.dim_in_pixel();
            let hy = h * (h_px as f64 - 36.0) / (w_px as f64 - 12.0).max(1.0);
            let mut chart = ChartBuilder::on(cell)
                .caption(&panel.title, (FONT, 15))
                .margin(6)
                .build_cartesian_2d(cx - h..cx + h, cy - hy..cy + hy)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .disable_x_axis()
                .disable_y_axis()
                .draw()?;
            for shape in &panel.shapes {
                let c = rgb(shape.color);
                match shape.outline_px {
                    Some(px) => {
                        let mut pts = shape.points.clone();
                        pts.extend(shape.points.first().copied());
                        chart.draw_series(std::iter::once(PathElement::new(
                            pts,
                            c.stroke_width(px),
                        )))?;
                    }
                    None => {
                        chart.draw_series(std::iter::once(plotters::element::Polygon::new(
                            shape.points.clone(),
                            c.filled(),
                        )))?;
                    }
                }
            }
        }
        let mut x = 16;
        for (label, color) in legend_entries {
            foot.draw(&Rectangle::new(
                [(x, 10), (x + 18, 26)],
                rgb(*color).filled(),
            ))?;
            foot.draw(&Text::new(label.to_string(), (x + 24, 10), (FONT, 14)))?;
            x += 34 + 8 * label.len() as i32;
        }
        Ok(())
    })
}

/// One layer of a stacked bar chart: a label, its value in each group and a colour.
#[derive(Debug)]
pub struct Stack<'a> {
    pub label: &'a str,
    pub values: &'a [f64],
    pub color: [u8; 3],
}

/// Writes one stacked bar per group (an outcome's share per scenario category): the layers in
/// order from the bottom, each group's bar summing its layers, the legend beside the plot.
pub fn stacked_bars_png(
    path: &Path,
    title: &str,
    y_label: &str,
    groups: &[String],
    layers: &[Stack<'_>],
) -> std::io::Result<()> {
    let totals: Vec<f64> = (0..groups.len())
        .map(|g| layers.iter().map(|l| l.values[g]).sum())
        .collect();
    let y_max = totals.iter().copied().fold(0.0f64, f64::max).max(1e-9) * 1.05;
    // plotters' integer ranges include their end: 0..n-1 holds n segments.
    let n = groups.len().max(1) as i32;
    const LEGEND_W: u32 = 150;
    render(path, |root| {
        let (plot_area, legend_area) = root.split_horizontally(W - LEGEND_W);
        let mut chart = ChartBuilder::on(&plot_area)
            .caption(title, (FONT, 24))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(72)
            .build_cartesian_2d((0..n - 1).into_segmented(), 0.0..y_max)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(groups.len())
            .x_label_formatter(&|v| match v {
                SegmentValue::CenterOf(g) => groups.get(*g as usize).cloned().unwrap_or_default(),
                _ => String::new(),
            })
            .y_label_formatter(&|v| format!("{v:.0}"))
            .y_desc(y_label)
            .label_style((FONT, 14))
            .draw()?;
        let mut base = vec![0.0; groups.len()];
        for l in layers {
            let c = rgb(l.color);
            let rects: Vec<_> = (0..groups.len())
                .map(|g| {
                    let mut r = Rectangle::new(
                        [
                            (SegmentValue::Exact(g as i32), base[g]),
                            (SegmentValue::Exact(g as i32 + 1), base[g] + l.values[g]),
                        ],
                        c.filled(),
                    );
                    r.set_margin(0, 0, 10, 10);
                    base[g] += l.values[g];
                    r
                })
                .collect();
            chart.draw_series(rects)?;
        }
        // The legend, top to bottom as the layers stack from the top.
        for (i, l) in layers.iter().rev().enumerate() {
            let y = 70 + 26 * i as i32;
            legend_area.draw(&Rectangle::new(
                [(8, y), (24, y + 14)],
                rgb(l.color).filled(),
            ))?;
            legend_area.draw(&Text::new(l.label, (32, y), (FONT, 15)))?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_png(p: &Path) -> (u32, u32, Vec<u8>) {
        let decoder = png::Decoder::new(std::io::BufReader::new(
            std::fs::File::open(p).expect("open"),
        ));
        let mut reader = decoder.read_info().expect("png header");
        let mut buf = vec![0; reader.output_buffer_size().expect("size")];
        let info = reader.next_frame(&mut buf).expect("png frame");
        buf.truncate(info.buffer_size());
        (info.width, info.height, buf)
    }

    /// Pixels of exactly this colour: a chart draws its series in their colours.
    fn count_color(rgb: &[u8], c: [u8; 3]) -> usize {
        rgb.chunks_exact(3).filter(|p| *p == c).count()
    }

    #[test]
    fn histogram_draws_each_series_in_its_colour() {
        let dir = tempfile::tempdir().expect("tempdir");
        let p = dir.path().join("h.png");
        let counts = bin_uniform([0.0, 0.5, 0.5, 0.9, 2.0].into_iter(), 0.0, 1.0, 4);
        assert_eq!(counts, vec![1, 0, 2, 2]);
        for log_y in [false, true] {
            histogram_png(
                &p,
                "test",
                "x [m]",
                0.0,
                1.0,
                &[
                    Series {
                        label: "a",
                        counts: &counts,
                        color: [40, 90, 200],
                    },
                    Series {
                        label: "b",
                        counts: &[0, 1, 0, 0],
                        color: [200, 60, 40],
                    },
                ],
                log_y,
            )
            .expect("write");
            let (w, h, rgb) = read_png(&p);
            assert_eq!((w, h), (W, H));
            assert!(count_color(&rgb, [40, 90, 200]) > 1000, "log_y {log_y}");
            assert!(count_color(&rgb, [200, 60, 40]) > 200, "log_y {log_y}");
            // Text was drawn: dark pixels beyond the axes.
            assert!(
                rgb.chunks_exact(3)
                    .filter(|p| p[0] < 60 && p[1] < 60)
                    .count()
                    > 500
            );
        }
    }

    #[test]
    fn lines_and_stacked_bars_draw_their_colours() {
        let dir = tempfile::tempdir().expect("tempdir");
        let p = dir.path().join("l.png");
        line_png(
            &p,
            "loss",
            "samples",
            "loss",
            &[Line {
                label: "train",
                points: &[(0.0, 1.0), (1.0, 0.5), (2.0, 0.25), (3.0, f64::NAN)],
                color: [31, 119, 180],
            }],
            true,
        )
        .expect("line");
        assert!(count_color(&read_png(&p).2, [31, 119, 180]) > 300);
        let q = dir.path().join("s.png");
        stacked_bars_png(
            &q,
            "outcomes",
            "share [%]",
            &["street".to_owned(), "roundabout".to_owned()],
            &[
                Stack {
                    label: "success",
                    values: &[90.0, 60.0],
                    color: [44, 160, 44],
                },
                Stack {
                    label: "collision",
                    values: &[10.0, 40.0],
                    color: [214, 39, 40],
                },
            ],
        )
        .expect("bars");
        let rgb = read_png(&q).2;
        let (green, red) = (
            count_color(&rgb, [44, 160, 44]),
            count_color(&rgb, [214, 39, 40]),
        );
        // 150 of 200 points are success: the green area is about 3x the red.
        let ratio = green as f64 / red as f64;
        assert!((2.5..3.5).contains(&ratio), "green {green} red {red}");
    }
}
