use super::*;

pub(super) fn report(
    dirs: &[crate::report::Input],
    sample: Option<usize>,
    out: Option<&Path>,
    replace: bool,
    json: bool,
) -> Result<()> {
    let root = scenario::project_root();
    let r = crate::report::read_inputs(dirs, sample.map(|k| (root.as_path(), k)))?;
    if let Some(dir) = out {
        let _lock = crate::fsutil::FolderLock::acquire(dir)?;
        // A report of the same evaluations is this command's to renew; another's is not.
        let earlier = dir.join("report.json");
        if earlier.is_file() && !replace {
            let dirs_then = std::fs::read_to_string(&earlier)
                .ok()
                .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
                .map(|v| v["dirs"].clone());
            let canonical = |d: &serde_json::Value| -> Vec<PathBuf> {
                d.as_array()
                    .into_iter()
                    .flatten()
                    .filter_map(|p| p.as_str())
                    .map(|p| std::fs::canonicalize(p).unwrap_or_else(|_| PathBuf::from(p)))
                    .collect()
            };
            let now: Vec<PathBuf> = r
                .dirs
                .iter()
                .map(|p| std::fs::canonicalize(p).unwrap_or_else(|_| p.clone()))
                .collect();
            if dirs_then.as_ref().map(canonical) != Some(now) {
                bail!(
                    "{} holds a report of other evaluations ({}): choose another --out, or pass --replace to overwrite it",
                    dir.display(),
                    dirs_then.map_or_else(|| "unreadable".to_owned(), |d| d.to_string())
                );
            }
        }
        let plots = r
            .write(dir)
            .with_context(|| format!("writing the report into {}", dir.display()))?;
        eprintln!(
            "wrote report.md, report.csv, report.json and {} plots into {}",
            plots.len(),
            dir.display()
        );
    }
    if json {
        println!("{}", serde_json::to_string_pretty(&r)?);
    } else {
        print!("{}", r.markdown());
    }
    Ok(())
}
