//! `flowsim dataset stats`: the paper's Table 2 over a dataset, and histograms.
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::STOPPED_MPS;
use super::collect::{CollectError, Manifest};
use super::shard;
use crate::plot::{Series, bin_uniform, histogram_png};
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
    pub accel_mps2: MeanStd,
    pub abs_kappa_per_m: MeanStd,
    pub stopped_pct: f64,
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

/// (episode, is roundabout, speed, accel, kappa)
type Row = (u64, bool, f64, f64, f64);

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
    let round = rows.iter().filter(|r| r.1).count() as u64;
    let pct = |n: u64| {
        if frames == 0 {
            0.0
        } else {
            100.0 * n as f64 / frames as f64
        }
    };
    let speed: Vec<f64> = rows.iter().map(|r| r.2).collect();
    let accel: Vec<f64> = rows.iter().map(|r| r.3).collect();
    let kappa: Vec<f64> = rows.iter().map(|r| r.4.abs()).collect();
    Table {
        episodes,
        frames,
        urban_frames: frames - round,
        roundabout_frames: round,
        urban_pct: pct(frames - round),
        roundabout_pct: pct(round),
        hours: frames as f64 * crate::protocol::DT_SECS / 3600.0,
        speed_mps: mean_std(&speed),
        accel_mps2: mean_std(&accel),
        abs_kappa_per_m: mean_std(&kappa),
        stopped_pct: pct(rows.iter().filter(|r| r.2 < STOPPED_MPS).count() as u64),
    }
}

fn read_rows(dir: &Path, m: &Manifest) -> Result<Rows, CollectError> {
    let mut by_shard: BTreeMap<&str, BTreeSet<u64>> = BTreeMap::new();
    let mut round: BTreeMap<u64, bool> = BTreeMap::new();
    for (e, shard) in &m.episodes {
        by_shard
            .entry(shard.as_str())
            .or_default()
            .insert(e.info.attempt);
        round.insert(
            e.info.attempt,
            e.info.category == crate::scenario::Category::Roundabout,
        );
    }
    let mut rows = Vec::new();
    for (s, ks) in by_shard {
        for (ep, v, a, k) in shard::read_controls(&dir.join(s))? {
            if ks.contains(&ep) {
                rows.push((ep, round[&ep], v, a, k));
            }
        }
    }
    Ok(Rows { rows })
}

/// Reads the dataset at `dir`; with `plots`, writes acceleration, curvature and speed histograms
/// there (collected against curated).
pub fn stats(dir: &Path, plots: Option<&Path>) -> Result<(Stats, Vec<PathBuf>), CollectError> {
    let m = Manifest::load(dir)?;
    let rows = read_rows(dir, &m)?;
    let kept: BTreeSet<u64> = m.curation.kept.iter().copied().collect();
    let all: Vec<&Row> = rows.rows.iter().collect();
    let cur: Vec<&Row> = rows.rows.iter().filter(|r| kept.contains(&r.0)).collect();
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
        std::fs::create_dir_all(pd).map_err(|e| CollectError::Io {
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
                value: |r| r.3,
            },
            PlotSpec {
                file: "curvature.png",
                title: "Curvature",
                x_label: "kappa [1/m]",
                lo: -0.2,
                hi: 0.2,
                bins: 80,
                log_y: true,
                value: |r| r.4,
            },
            PlotSpec {
                file: "speed.png",
                title: "Ego speed",
                x_label: "v [m/s]",
                lo: 0.0,
                hi: 20.0,
                bins: 40,
                log_y: false,
                value: |r| r.2,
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
            .map_err(|e| CollectError::Io {
                path: p.display().to_string(),
                cause: e.to_string(),
            })?;
            written.push(p);
        }
    }
    Ok((stats, written))
}
