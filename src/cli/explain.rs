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
    let out = args.out.clone().unwrap_or_else(|| eval_dir.join("explain"));
    let bar = indicatif::ProgressBar::new(0).with_style(
        indicatif::ProgressStyle::with_template("explain {bar:30} {pos}/{len} {msg} [{elapsed}]")
            .expect("template"),
    );
    let md = crate::explain::explain_eval(
        &rt,
        &root,
        &crate::explain::EvalReplay {
            eval_dir,
            out: &out,
            not_at_fault: args.not_at_fault,
            window_secs: args.window_secs,
            command: std::env::args().skip(1).collect::<Vec<_>>().join(" "),
        },
        driver.as_mut(),
        vehicle.as_mut(),
        &mut |done, total, name| {
            bar.set_length(total as u64);
            bar.set_position(done as u64);
            bar.set_message(name.to_owned());
        },
    )?;
    bar.finish_and_clear();
    eprint!("{md}");
    eprintln!("  written to {}", out.display());
    Ok(())
}
