//! `flowsim dataset stats`: the paper's Table 2 over a dataset, and histograms.
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::STOPPED_MPS;
use super::manifest::{DatasetError, Manifest};
use super::shard;
use crate::plot::{Series, bin_uniform, histogram_png};
use crate::scenario::Category;
use crate::sim::OutcomeKind;

#[derive(Debug, Clone, Serialize)]
pub struct MeanStd {
    pub mean: f64,
    pub std: f64,
}

fn mean_std(xs: &[f64]) -> MeanStd {
    let n = xs.len().max(1) as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n;
    MeanStd {
        mean,
        std: var.sqrt(),
    }
}

/// Table 2 for one selection of episodes.
#[derive(Debug, Clone, Serialize)]
pub struct Table {
    pub episodes: usize,
    pub frames: u64,
    pub urban_frames: u64,
    pub roundabout_frames: u64,
    pub urban_pct: f64,
    pub roundabout_pct: f64,
    pub hours: f64,
    pub speed_mps: MeanStd,
    /// The commanded acceleration (the label) and what the car achieved with it.
    pub accel_mps2: MeanStd,
    pub achieved_accel_mps2: MeanStd,
    /// Signed curvature (the paper's figure is most likely this) and its magnitude.
    pub kappa_per_m: MeanStd,
    pub abs_kappa_per_m: MeanStd,
    pub stopped_pct: f64,
    /// The share of each category's frames in which the ego stands (waits at lights and yield
    /// lines), by category name.
    pub stopped_pct_by_category: BTreeMap<String, f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Stats {
    pub dir: PathBuf,
    pub schema_version: u32,
    /// The curated training set.
    pub curated: Table,
    /// Every collected episode.
    pub collected: Table,
    pub attempts: u64,
    pub outcomes: BTreeMap<OutcomeKind, u64>,
    pub curation_rule: String,
    /// (a, kappa) bin counts before and after curation, accel-major (see `dataset::curate`).
    pub bins_before: Vec<u64>,
    pub bins_after: Vec<u64>,
}

/// One frame with its episode's category.
struct Row {
    category: Category,
    f: shard::FrameScalars,
}

struct Rows {
    rows: Vec<Row>,
}

struct PlotSpec {
    file: &'static str,
    title: &'static str,
    x_label: &'static str,
    lo: f64,
    hi: f64,
    bins: usize,
    log_y: bool,
    value: fn(&Row) -> f64,
}

fn table(rows: &[&Row], episodes: usize) -> Table {
    let frames = rows.len() as u64;
    let round = rows
        .iter()
        .filter(|r| r.category == Category::Roundabout)
        .count() as u64;
    let pct = |n: u64, of: u64| {
        if of == 0 {
            0.0
        } else {
            100.0 * n as f64 / of as f64
        }
    };
    let col = |f: fn(&Row) -> f64| -> Vec<f64> { rows.iter().map(|r| f(r)).collect() };
    // Per category: frames, and frames standing.
    let mut by_category: BTreeMap<Category, (u64, u64)> = BTreeMap::new();
    for r in rows {
        let e = by_category.entry(r.category).or_default();
        e.0 += 1;
        e.1 += u64::from(r.f.speed_mps < STOPPED_MPS);
    }
    let stopped: u64 = by_category.values().map(|(_, s)| s).sum();
    Table {
        episodes,
        frames,
        urban_frames: frames - round,
        roundabout_frames: round,
        urban_pct: pct(frames - round, frames),
        roundabout_pct: pct(round, frames),
        hours: frames as f64 * crate::protocol::DT_SECS / 3600.0,
        speed_mps: mean_std(&col(|r| r.f.speed_mps)),
        accel_mps2: mean_std(&col(|r| r.f.accel_mps2)),
        achieved_accel_mps2: mean_std(&col(|r| r.f.achieved_accel_mps2)),
        kappa_per_m: mean_std(&col(|r| r.f.kappa_per_m)),
        abs_kappa_per_m: mean_std(&col(|r| r.f.kappa_per_m.abs())),
        stopped_pct: pct(stopped, frames),
        stopped_pct_by_category: by_category
            .into_iter()
            .map(|(c, (n, s))| (c.as_str().to_owned(), pct(s, n)))
            .collect(),
    }
}

fn read_rows(dir: &Path, m: &Manifest) -> Result<Rows, DatasetError> {
    let mut by_shard: BTreeMap<&str, BTreeSet<u64>> = BTreeMap::new();
    let mut category: BTreeMap<u64, Category> = BTreeMap::new();
    for (e, shard) in &m.episodes {
        by_shard
            .entry(shard.as_str())
            .or_default()
            .insert(e.info.attempt);
        category.insert(e.info.attempt, e.info.category);
    }
    let mut rows = Vec::new();
    for (s, ks) in by_shard {
        for f in shard::read_controls(&dir.join(s))? {
            if ks.contains(&f.episode) {
                rows.push(Row {
                    category: category[&f.episode],
                    f,
                });
            }
        }
    }
    Ok(Rows { rows })
}

/// Reads the dataset at `dir`; with `plots`, writes acceleration, curvature and speed histograms
/// there (collected against curated).
pub fn stats(dir: &Path, plots: Option<&Path>) -> Result<(Stats, Vec<PathBuf>), DatasetError> {
    let m = Manifest::load(dir)?;
    let rows = read_rows(dir, &m)?;
    let kept: BTreeSet<u64> = m.curation.kept.iter().copied().collect();
    let all: Vec<&Row> = rows.rows.iter().collect();
    let cur: Vec<&Row> = rows
        .rows
        .iter()
        .filter(|r| kept.contains(&r.f.episode))
        .collect();
    let stats = Stats {
        dir: dir.to_owned(),
        schema_version: m.schema_version,
        curated: table(&cur, kept.len()),
        collected: table(&all, m.episodes.len()),
        attempts: m.attempts,
        outcomes: m.outcomes.clone(),
        curation_rule: m.curation.rule.clone(),
        bins_before: m.curation.before.clone(),
        bins_after: m.curation.after.clone(),
    };
    let mut written = Vec::new();
    if let Some(pd) = plots {
        std::fs::create_dir_all(pd).map_err(|e| DatasetError::Io {
            path: pd.display().to_string(),
            cause: e.to_string(),
        })?;
        let specs = [
            PlotSpec {
                file: "accel.png",
                title: "Acceleration",
                x_label: "a [m/s^2]",
                lo: -3.0,
                hi: 2.0,
                bins: 50,
                log_y: false,
                value: |r| r.f.accel_mps2,
            },
            PlotSpec {
                file: "curvature.png",
                title: "Curvature",
                x_label: "kappa [1/m]",
                lo: -0.2,
                hi: 0.2,
                bins: 80,
                log_y: true,
                value: |r| r.f.kappa_per_m,
            },
            PlotSpec {
                file: "speed.png",
                title: "Ego speed",
                x_label: "v [m/s]",
                lo: 0.0,
                hi: 20.0,
                bins: 40,
                log_y: false,
                value: |r| r.f.speed_mps,
            },
        ];
        for sp in specs {
            let a = bin_uniform(all.iter().map(|r| (sp.value)(r)), sp.lo, sp.hi, sp.bins);
            let c = bin_uniform(cur.iter().map(|r| (sp.value)(r)), sp.lo, sp.hi, sp.bins);
            let p = pd.join(sp.file);
            histogram_png(
                &p,
                sp.title,
                sp.x_label,
                sp.lo,
                sp.hi,
                &[
                    Series {
                        label: "collected",
                        counts: &a,
                        color: [170, 170, 170],
                    },
                    Series {
                        label: "curated",
                        counts: &c,
                        color: [40, 90, 200],
                    },
                ],
                sp.log_y,
            )
            .map_err(|e| DatasetError::Io {
                path: p.display().to_string(),
                cause: e.to_string(),
            })?;
            written.push(p);
        }
    }
    Ok((stats, written))
}

impl Stats {
    /// The paper's Table 2 beside the curated and the collected set, and the curation's
    /// marginal bins before and after: what `flowsim dataset stats` prints.
    pub fn table_text(&self) -> String {
        let s = self;
        use super::curate::{ACCEL_EDGES, Histogram, KAPPA_EDGES};
        use std::fmt::Write as _;
        let mut o = String::new();
        let _ = writeln!(
            o,
            "dataset {} (schema {}): {} attempts, outcomes {}",
            s.dir.display(),
            s.schema_version,
            s.attempts,
            super::manifest::outcome_counts(&s.outcomes)
        );
        let _ = writeln!(
            o,
            "{:<26} {:>22} {:>22} {:>22}",
            "", "curated (training set)", "collected", "paper Table 2"
        );
        let row = |name: &str, a: String, b: String, p: &str| {
            format!("{name:<26} {a:>22} {b:>22} {p:>22}\n")
        };
        let (c, a) = (&s.curated, &s.collected);
        o += &row(
            "episodes",
            c.episodes.to_string(),
            a.episodes.to_string(),
            "~19k",
        );
        o += &row(
            "total frames",
            c.frames.to_string(),
            a.frames.to_string(),
            "2,524,298",
        );
        o += &row(
            "urban frames",
            format!("{} ({:.1}%)", c.urban_frames, c.urban_pct),
            format!("{} ({:.1}%)", a.urban_frames, a.urban_pct),
            "62.3%",
        );
        o += &row(
            "roundabout frames",
            format!("{} ({:.1}%)", c.roundabout_frames, c.roundabout_pct),
            format!("{} ({:.1}%)", a.roundabout_frames, a.roundabout_pct),
            "37.7%",
        );
        o += &row(
            "hours at 20 Hz",
            format!("{:.2}", c.hours),
            format!("{:.2}", a.hours),
            "~35",
        );
        let ms = |m: &MeanStd, d: usize| format!("{:.*} +/- {:.*}", d, m.mean, d, m.std);
        o += &row(
            "ego speed [m/s]",
            ms(&c.speed_mps, 2),
            ms(&a.speed_mps, 2),
            "6.36 +/- 3.71",
        );
        o += &row(
            "commanded accel [m/s^2]",
            ms(&c.accel_mps2, 3),
            ms(&a.accel_mps2, 3),
            "-0.177 +/- 1.012",
        );
        o += &row(
            "achieved accel [m/s^2]",
            ms(&c.achieved_accel_mps2, 3),
            ms(&a.achieved_accel_mps2, 3),
            "-0.177 +/- 1.012",
        );
        o += &row(
            "curvature [1/m]",
            ms(&c.kappa_per_m, 4),
            ms(&a.kappa_per_m, 4),
            "0.0026 +/- 0.0269",
        );
        o += &row(
            "|curvature| [1/m]",
            ms(&c.abs_kappa_per_m, 4),
            ms(&a.abs_kappa_per_m, 4),
            "",
        );
        o += &row(
            "frames stopped",
            format!("{:.1}%", c.stopped_pct),
            format!("{:.1}%", a.stopped_pct),
            "4.5%",
        );
        for (cat, pct) in &c.stopped_pct_by_category {
            let all = a.stopped_pct_by_category.get(cat).copied().unwrap_or(0.0);
            o += &row(
                &format!("  stopped, {cat}"),
                format!("{pct:.1}%"),
                format!("{all:.1}%"),
                "",
            );
        }
        let (before, after) = (
            Histogram {
                counts: s.bins_before.clone(),
            },
            Histogram {
                counts: s.bins_after.clone(),
            },
        );
        let _ = writeln!(o, "curation: {}", s.curation_rule);
        let _ = writeln!(o, "  acceleration bins [m/s^2]       before    after");
        for (i, (b, a)) in before
            .accel_marginal()
            .iter()
            .zip(after.accel_marginal())
            .enumerate()
        {
            let _ = writeln!(
                o,
                "  [{:>5.1}, {:>5.1})              {:>8} {:>8}",
                ACCEL_EDGES[i],
                ACCEL_EDGES[i + 1],
                b,
                a
            );
        }
        let _ = writeln!(o, "  curvature bins [1/m]            before    after");
        for (i, (b, a)) in before
            .kappa_marginal()
            .iter()
            .zip(after.kappa_marginal())
            .enumerate()
        {
            let _ = writeln!(
                o,
                "  [{:>6.3}, {:>6.3})            {:>8} {:>8}",
                KAPPA_EDGES[i],
                KAPPA_EDGES[i + 1],
                b,
                a
            );
        }
        o
    }
}
