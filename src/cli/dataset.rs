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
                eprint!("{}", s.table_text());
            }
            for p in written {
                eprintln!("wrote {}", p.display());
            }
        }
    }
    Ok(())
}
