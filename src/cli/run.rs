use super::*;

#[derive(Debug, Args)]
pub struct RunArgs {
    /// A catalog name (e.g. parma_roundabout_03) or a path to a scenario .toml.
    #[arg(long)]
    pub(super) scenario: String,
    #[command(flatten)]
    pub(super) driver: DriverArgs,
    /// Which of the scenario's 10 fixed initial conditions, 0-9.
    #[arg(long, default_value_t = 0)]
    pub(super) init: usize,
    /// Traffic seed; default: the initial condition's own seed.
    #[arg(long)]
    pub(super) seed: Option<u64>,
    /// Print one JSON document on stdout instead of text.
    #[arg(long)]
    pub(super) json: bool,
    #[command(flatten)]
    pub(super) vehicle: VehicleArgs,
    /// Save the rerun recording here [default: runs/<scenario>-init<K>.rrd in the project root].
    #[arg(long, conflicts_with_all = ["rerun_spawn", "rerun_connect", "no_rerun"])]
    pub(super) rerun_save: Option<PathBuf>,
    /// Stream to a newly spawned rerun viewer (the venv's) instead of a file.
    #[arg(long, conflicts_with_all = ["rerun_connect", "no_rerun"])]
    pub(super) rerun_spawn: bool,
    /// Stream to a running rerun viewer at this gRPC address, e.g. rerun+http://127.0.0.1:9876/proxy.
    #[arg(long, conflicts_with = "no_rerun")]
    pub(super) rerun_connect: Option<String>,
    /// Log nothing to rerun.
    #[arg(long)]
    pub(super) no_rerun: bool,
    /// Log the BEV images every N steps (1 = every 50 ms step).
    #[arg(long, default_value_t = 10)]
    pub(super) rerun_bev_every: u64,
    /// Raster preset of the logged BEV.
    #[arg(long, default_value = "small")]
    pub(super) rerun_bev_preset: crate::protocol::Preset,
}

/// Set in the process that `run` starts for the episode: the folder where the episode keeps its
/// SUMO inputs and command log ([`crate::traffic::crash`]).
pub(super) const RUN_EPISODE_ENV: &str = "FLOWSIM_RUN_EPISODE_DIR";

/// `run`: the episode runs in a child process, so that a crash inside SUMO (which takes its
/// process with it) is reported here: where it happened, and a bundle that replays it.
pub(super) fn run(args: RunArgs) -> Result<()> {
    if let Some(dir) = std::env::var_os(RUN_EPISODE_ENV) {
        crate::traffic::crash::set_scratch_dir(Path::new(&dir));
        return run_episode(args);
    }
    let root = scenario::project_root();
    let (s, _) = Scenario::resolve(&args.scenario)?;
    // A bad --init is the episode's process's to report.
    let seed = args
        .seed
        .or_else(|| s.initial_conditions.get(args.init).map(|ic| ic.seed))
        .map_or_else(|| "?".to_owned(), |v| v.to_string());
    let dest = root
        .join("runs")
        .join("crashes")
        .join(format!("{}-init{}-seed{seed}", s.name, args.init));
    let status = crate::traffic::crash::run_guarded(RUN_EPISODE_ENV, &dest)
        .map_err(|what| anyhow::anyhow!("{} init {} seed {seed}: {what}", s.name, args.init))?;
    if !status.success() {
        // The episode's process printed its own error.
        std::process::exit(status.code().unwrap_or(1));
    }
    Ok(())
}

pub(super) fn run_episode(args: RunArgs) -> Result<()> {
    let rt = Runtime::discover()?;
    let root = scenario::project_root();
    let (s, _) = Scenario::resolve(&args.scenario)?;
    let loaded = crate::sim::runner::LoadedScenario::load(&root, s)?;
    let mut driver = args.driver.build()?;
    let mut vehicle = vehicle_model(&args.vehicle)?;
    let recording = recording(&args, &root, &loaded.scenario.name);
    let played = crate::viz::episode::play(
        &rt,
        &loaded,
        args.init,
        args.seed,
        driver.as_mut(),
        vehicle.as_mut(),
        recording.as_ref(),
    )?;
    let (summary, m) = (&played.summary, &played.metrics);
    if args.json {
        let (ic, route) = loaded.initial(args.init)?;
        let spec = loaded.scenario.route(&ic.route);
        let v = serde_json::json!({
            "summary": summary,
            "metrics": m,
            "torch_threads": tch::get_num_threads(),
            "route": {
                "id": &ic.route,
                "entry": spec.map(|r| r.entry.as_str()),
                "exit": spec.map(|r| r.exit.as_str()),
                "edges": &route.edges,
                "length_m": route.length_m(),
            },
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        print_episode(&played);
    }
    if let Some(first) = summary.sumo_messages.first() {
        eprintln!(
            "  SUMO reported {} message(s) (all in --json's summary.sumo_messages), first: {first}",
            summary.sumo_messages.len()
        );
    }
    if let (Some(path), None) = (
        recording.as_ref().and_then(|r| r.sink.file()),
        &played.recording_lost,
    ) {
        let size = std::fs::metadata(path).map_or(0, |m| m.len());
        eprintln!(
            "  rerun recording {} ({:.1} MB); open it with: {} {}",
            path.display(),
            size as f64 / 1e6,
            rt.venv_bin("rerun").display(),
            path.display()
        );
    }
    if let crate::sim::Outcome::Error { cause } = &summary.outcome {
        bail!(
            "{} init {}: episode error: {cause}",
            summary.scenario,
            summary.init
        );
    }
    if let Some(e) = played.recording_lost {
        bail!("{e}");
    }
    Ok(())
}

/// Where `run` logs its episode: nowhere, a spawned viewer, a gRPC address, or a file
/// (`runs/SCENARIO-initN.rrd` unless `--rerun-save` names one).
fn recording(
    args: &RunArgs,
    root: &std::path::Path,
    scenario: &str,
) -> Option<crate::viz::episode::Recording> {
    use crate::viz::Sink;
    let sink = if args.no_rerun {
        return None;
    } else if args.rerun_spawn {
        Sink::Spawn
    } else if let Some(addr) = &args.rerun_connect {
        Sink::Connect(addr.clone())
    } else if let Some(path) = &args.rerun_save {
        Sink::Save(path.clone())
    } else {
        Sink::default_file(root, scenario, args.init)
    };
    Some(crate::viz::episode::Recording {
        sink,
        bev_every: args.rerun_bev_every,
        bev_preset: args.rerun_bev_preset,
    })
}

/// The episode's one-paragraph result.
fn print_episode(played: &crate::viz::episode::Played) {
    let (summary, m) = (&played.summary, &played.metrics);
    let with = match &summary.outcome {
        crate::sim::Outcome::Collision { with } => format!(" with {with}"),
        crate::sim::Outcome::Error { cause } => format!(": {cause}"),
        o => o
            .left_route_at()
            .map_or_else(String::new, |w| format!(": {w}")),
    };
    let dac = match &played.first_off_drivable {
        None => "ok".to_owned(),
        Some(o) => format!(
            "violated from step {} ({} corner {:.2} m beyond the lane)",
            o.step, o.corner, o.beyond_lane_m
        ),
    };
    eprintln!(
        "{} init {} seed {} driver {} vehicle {}: {}{with}\n  {:.1} s simulated in {:.1} s wall ({} steps), route progress {:.1}% of {:.0} m, DAC {dac}, J_exec {:.2} m/s3, up to {} agents, SUMO ego collisions {}",
        summary.scenario,
        summary.init,
        summary.seed,
        summary.driver,
        summary.vehicle,
        summary.outcome.label(),
        summary.duration_secs,
        played.wall_secs,
        summary.steps,
        100.0 * m.route_progress,
        summary.route_length_m,
        m.j_exec.mean().unwrap_or(0.0),
        summary.max_agents,
        summary.sumo_ego_collisions
    );
}
