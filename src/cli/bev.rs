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
            let mut driver = driver_args.build()?;
            let mut vehicle = vehicle_model(&vehicle)?;
            let captured = crate::viz::capture::capture_at(
                &rt,
                &loaded,
                init,
                time_secs,
                preset,
                driver.as_mut(),
                vehicle.as_mut(),
            )?;
            let spec = captured.bev.spec;
            let written = crate::bev::png::write_all(&captured.bev, &png)
                .with_context(|| format!("writing {}", png.display()))?;
            eprintln!(
                "{} init {init}: raster at step {} (t = {:.2} s), {} px at {} m/px",
                loaded.scenario.name,
                captured.step,
                captured.time_secs,
                spec.size_px,
                spec.m_per_px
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
