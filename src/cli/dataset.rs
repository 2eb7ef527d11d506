use super::*;

#[derive(Debug, Subcommand)]
pub enum DatasetCommand {
    /// The paper's Table 2 for a dataset (curated and as collected): frames (urban and
    /// roundabout), ego speed, acceleration and |curvature| as mean +/- std, the share of
    /// frames stopped, and the (a, kappa) bins before and after curation.
    Stats {
        /// The dataset folder (holds manifest.json).
        dir: PathBuf,
        /// Also write PNG histograms of acceleration, curvature and speed into this folder.
        #[arg(long)]
        plots: Option<PathBuf>,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
}

pub(super) fn dataset(cmd: DatasetCommand) -> Result<()> {
    match cmd {
        DatasetCommand::Stats { dir, plots, json } => {
            let (s, written) = crate::dataset::stats::stats(&dir, plots.as_deref())?;
            if json {
                println!("{}", serde_json::to_string_pretty(&s)?);
            } else {
                eprint!("{}", stats_text(&s));
            }
            for p in written {
                eprintln!("wrote {}", p.display());
            }
        }
    }
    Ok(())
}

pub(super) fn stats_text(s: &crate::dataset::stats::Stats) -> String {
    use crate::dataset::curate::{ACCEL_EDGES, Histogram, KAPPA_EDGES};
    use std::fmt::Write as _;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "dataset {} (schema {}): {} attempts, outcomes {}",
        s.dir.display(),
        s.schema_version,
        s.attempts,
        outcome_counts(&s.outcomes)
    );
    let _ = writeln!(
        o,
        "{:<26} {:>22} {:>22} {:>22}",
        "", "curated (training set)", "collected", "paper Table 2"
    );
    let row =
        |name: &str, a: String, b: String, p: &str| format!("{name:<26} {a:>22} {b:>22} {p:>22}\n");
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
    let ms = |m: &crate::dataset::stats::MeanStd, d: usize| {
        format!("{:.*} +/- {:.*}", d, m.mean, d, m.std)
    };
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
