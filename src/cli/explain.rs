use super::*;

#[derive(Debug, Args)]
pub struct ExplainArgs {
    /// A catalog name (e.g. parma_roundabout_03) or a path to a scenario .toml (not with --eval).
    #[arg(long, required_unless_present = "eval", conflicts_with = "eval")]
    pub(super) scenario: Option<String>,
    /// Which of the scenario's fixed initial conditions, 0-9.
    #[arg(long, default_value_t = 0, conflicts_with = "eval")]
    pub(super) init: usize,
    /// Traffic seed; default: the initial condition's own seed.
    #[arg(long, conflicts_with = "eval")]
    pub(super) seed: Option<u64>,
    /// An evaluation folder: explain every collision and timeout its episodes.jsonl records
    /// (give the driver options it ran with; each replay says whether it matched the record's
    /// trace).
    #[arg(long)]
    pub(super) eval: Option<PathBuf>,
    /// With --eval: only the collisions the ego was not at fault for (no timeouts).
    #[arg(long, requires = "eval")]
    pub(super) not_at_fault: bool,
    #[command(flatten)]
    pub(super) driver: DriverArgs,
    #[command(flatten)]
    pub(super) vehicle: VehicleArgs,
    /// How long before contact the facts are kept and printed, s.
    #[arg(long, default_value_t = crate::explain::DEFAULT_WINDOW_SECS)]
    pub(super) window_secs: f64,
    /// Where explain.txt, explain.json and explain.png go (with --eval: one folder per episode
    /// and causes.md) [default: runs/explain/<scenario>-init<K> in the project root; with
    /// --eval: EVAL/explain].
    #[arg(long)]
    pub(super) out: Option<PathBuf>,
}

pub(super) fn explain(args: ExplainArgs) -> Result<()> {
    if !(args.window_secs > 0.0 && args.window_secs <= 30.0) {
        bail!(
            "--window-secs {} is outside (0, 30] seconds",
            args.window_secs
        );
    }
    let rt = Runtime::discover()?;
    let root = scenario::project_root();
    let mut driver = args.driver.build()?;
    let mut vehicle = vehicle_model(&args.vehicle)?;
    let Some(eval_dir) = &args.eval else {
        let name = args.scenario.as_deref().expect("clap requires --scenario");
        let (s, _) = Scenario::resolve(name)?;
        let loaded = crate::sim::runner::LoadedScenario::load(&root, s)?;
        let e = crate::explain::explain_episode(
            &rt,
            &loaded,
            args.init,
            args.seed,
            driver.as_mut(),
            vehicle.as_mut(),
            args.window_secs,
        )?;
        let out = args.out.clone().unwrap_or_else(|| {
            root.join("runs")
                .join("explain")
                .join(format!("{}-init{}", e.scenario, e.init))
        });
        crate::explain::write(&e, &loaded.map, &out)
            .with_context(|| format!("writing {}", out.display()))?;
        eprint!("{}", e.text());
        eprintln!("  written to {}", out.display());
        return Ok(());
    };
    let jsonl = eval_dir.join("episodes.jsonl");
    let text = std::fs::read_to_string(&jsonl)
        .with_context(|| format!("reading {} (is it an eval folder?)", jsonl.display()))?;
    let mut records = Vec::new();
    for (i, line) in text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
    {
        let r: crate::eval::EpisodeRecord = serde_json::from_str(line)
            .with_context(|| format!("{} line {}", jsonl.display(), i + 1))?;
        let timeout = r.metrics.outcome == crate::sim::OutcomeKind::Timeout;
        let collision =
            r.metrics.collision && !(args.not_at_fault && r.metrics.at_fault == Some(true));
        if collision || (timeout && !args.not_at_fault) {
            records.push(r);
        }
    }
    records.sort_by(|a, b| (&a.scenario, a.init).cmp(&(&b.scenario, b.init)));
    let out = args.out.clone().unwrap_or_else(|| eval_dir.join("explain"));
    let bar = indicatif::ProgressBar::new(records.len() as u64).with_style(
        indicatif::ProgressStyle::with_template("explain {bar:30} {pos}/{len} {msg} [{elapsed}]")
            .expect("template"),
    );
    let mut explained = Vec::new();
    let mut lines = Vec::new();
    for r in &records {
        bar.set_message(format!("{} init {}", r.scenario, r.init));
        let (s, _) = Scenario::resolve(&r.scenario)?;
        let loaded = crate::sim::runner::LoadedScenario::load(&root, s)?;
        let e = crate::explain::explain_episode(
            &rt,
            &loaded,
            r.init,
            Some(r.seed),
            driver.as_mut(),
            vehicle.as_mut(),
            args.window_secs,
        )?;
        let dir = out.join(format!("{}-init{}", e.scenario, e.init));
        crate::explain::write(&e, &loaded.map, &dir)
            .with_context(|| format!("writing {}", dir.display()))?;
        let same = e.trace_sha256 == r.trace_sha256;
        let cause = match (&e.contact, &e.stall) {
            (Some(c), _) => c.cause.label(),
            (None, Some(s)) => s.kind.label(),
            (None, None) => "neither a collision nor a timeout in the replay",
        };
        lines.push(format!(
            "| {} | {} | {} | {} | {} | {} |",
            e.scenario,
            e.init,
            e.contact.as_ref().map_or_else(
                || format!("- ({})", e.outcome),
                |c| format!("{} ({})", c.with, c.class.as_str())
            ),
            match r.metrics.at_fault {
                Some(true) => "yes",
                Some(false) => "no",
                None => "-",
            },
            cause,
            if same { "yes" } else { "no" }
        ));
        explained.push(e);
        bar.inc(1);
    }
    bar.finish_and_clear();
    let mut md = format!(
        "# Collisions and timeouts of {} explained\n\nCommand: `flowsim {}`\n\n| cause | class | collisions |\n|---|---|---|\n",
        eval_dir.display(),
        std::env::args().skip(1).collect::<Vec<_>>().join(" ")
    );
    for (c, n) in crate::explain::cause_counts(&explained) {
        md.push_str(&format!("| {} | {} | {n} |\n", c.label(), c.group()));
    }
    md.push_str("\n| timeout | episodes |\n|---|---|\n");
    for (k, n) in crate::explain::stall_counts(&explained) {
        md.push_str(&format!("| {} | {n} |\n", k.label()));
    }
    md.push_str(&format!(
        "\n| scenario | init | with | at fault | cause | replay = record |\n|---|---|---|---|---|---|\n{}\n",
        lines.join("\n")
    ));
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    crate::fsutil::write_atomic(&out.join("causes.md"), md.as_bytes())
        .with_context(|| format!("writing {}", out.join("causes.md").display()))?;
    eprint!("{md}");
    eprintln!("  written to {}", out.display());
    Ok(())
}
