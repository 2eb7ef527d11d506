use super::*;

#[derive(Debug, Subcommand)]
pub enum BevCommand {
    /// Run an episode to --time-secs after the ego's spawn and write
    /// the raster there: FILE is the colour composite, FILE_<channel>.png each channel.
    Render {
        /// The scenario, e.g. parma_roundabout_03.
        #[arg(long)]
        scenario: String,
        /// Its initial condition, 0-9.
        #[arg(long, default_value_t = 0)]
        init: usize,
        /// Seconds after the ego's spawn (the episode's last step if it ends first).
        #[arg(long, default_value_t = 5.0)]
        time_secs: f64,
        /// Raster preset (`flowsim model info --preset P` gives its size and resolution).
        #[arg(long, default_value = "paper")]
        preset: crate::protocol::Preset,
        /// Where to write the composite PNG.
        #[arg(long)]
        png: PathBuf,
        #[command(flatten)]
        driver: DriverArgs,
        #[command(flatten)]
        vehicle: VehicleArgs,
    },
}

pub(super) fn bev(cmd: BevCommand) -> Result<()> {
    match cmd {
        BevCommand::Render {
            scenario,
            init,
            time_secs,
            preset,
            png,
            driver: driver_args,
            vehicle,
        } => {
            let rt = Runtime::discover()?;
            let root = scenario::project_root();
            let (s, _) = Scenario::resolve(&scenario)?;
            let loaded = crate::sim::runner::LoadedScenario::load(&root, s)?;
            let (_, route) = loaded.initial(init)?;
            let spec = crate::bev::RasterSpec::of(preset);
            // The level of the route's start: the step's progress is known only once it runs.
            let level = route.level_at(&loaded.map, 0.0);
            let layers =
                crate::bev::StaticLayers::build(&loaded.map, &route.lanes.lanes, spec, level);
            let at_step = (time_secs / crate::protocol::DT_SECS).round().max(1.0) as u64;
            let mut capture = crate::viz::capture::BevCapture::new(
                layers,
                crate::vehicle::VehicleParams::mid_size_suv(),
                at_step,
            );
            let mut driver = driver_args.build()?;
            let mut vehicle = vehicle_model(&vehicle)?;
            let summary = loaded.run(
                &rt,
                init,
                None,
                driver.as_mut(),
                vehicle.as_mut(),
                &mut [&mut capture],
            )?;
            let Some(step) = capture.captured_step else {
                bail!(
                    "{} init {init}: the episode ended before the ego drove ({})",
                    loaded.scenario.name,
                    summary.outcome.label()
                );
            };
            let written = crate::bev::png::write_all(&capture.bev, &png)
                .with_context(|| format!("writing {}", png.display()))?;
            eprintln!(
                "{} init {init}: raster at step {step} (t = {:.2} s), {} px at {} m/px",
                loaded.scenario.name, capture.captured_time_secs, spec.size_px, spec.m_per_px
            );
            for p in written {
                eprintln!("  wrote {}", p.display());
            }
        }
    }
    Ok(())
}

impl BevCommand {
    /// libtorch's threads for this command: the driver's.
    pub(super) fn torch_threads(&self) -> usize {
        let BevCommand::Render { driver, .. } = self;
        driver.threads
    }
}
