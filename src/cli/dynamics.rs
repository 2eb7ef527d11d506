use super::*;

#[derive(Debug, Subcommand)]
pub enum DynamicsCommand {
    /// Train the deep dynamics model on fresh plant rollouts with rich excitation and write
    /// DIR/config.json and DIR/model.safetensors.
    Train {
        /// Output folder [default: models/dynamics in the project root].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Overwrite a trained model in --out (the shipped one, by default).
        #[arg(long)]
        replace: bool,
        /// Optimizer steps.
        #[arg(long, default_value_t = 24_000)]
        steps: usize,
        /// Plant rollouts of 30 s each.
        #[arg(long, default_value_t = 800)]
        sequences: usize,
        /// Seed of the rollouts, the initialization and the batches.
        #[arg(long, default_value_t = 1)]
        seed: u64,
    },
    /// One-step and 64-step open-loop errors (position, heading, speed) against the plant on
    /// held-out rollouts: the learned model and the kinematic bicycle.
    Eval {
        /// The model's folder [default: models/dynamics in the project root].
        #[arg(long)]
        model: Option<PathBuf>,
        /// Held-out rollout windows.
        #[arg(long, default_value_t = 500)]
        windows: usize,
        /// Seed of the held-out rollouts (the training used another).
        #[arg(long, default_value_t = 1_000_003)]
        seed: u64,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
}

pub(super) fn dynamics(cmd: DynamicsCommand) -> Result<()> {
    use crate::vehicle::learned;
    match cmd {
        DynamicsCommand::Train {
            out,
            replace,
            steps,
            sequences,
            seed,
        } => {
            let opts = learned::TrainOptions {
                seed,
                sequences,
                optimizer_steps: steps,
                ..Default::default()
            };
            // The rollouts are held whole, and their training windows beside them (about 4
            // copies), before the first step.
            let bytes = (sequences as u64)
                .saturating_mul(opts.steps_per_sequence as u64 + 1)
                .saturating_mul(4 * std::mem::size_of::<learned::Sample>() as u64);
            crate::runtime::check_fits("--sequences", sequences as u64, bytes, "its rollouts")
                .map_err(anyhow::Error::msg)?;
            let out = in_project(out.as_deref(), "models/dynamics");
            let _lock = crate::fsutil::FolderLock::acquire(&out)?;
            if out.join("model.safetensors").is_file() && !replace {
                bail!(
                    "{} holds a trained dynamics model: choose another --out, or pass --replace to overwrite it",
                    out.display()
                );
            }
            let bar = progress(steps, "train");
            let started = std::time::Instant::now();
            let cfg = learned::train(&opts, &out, |step, loss| {
                if step % 100 == 0 {
                    bar.set_position(step as u64);
                    bar.set_message(format!("loss {loss:.5}"));
                }
            })?;
            bar.finish_and_clear();
            eprintln!(
                "trained {} steps on {} rollouts in {:.0} s, final loss {:.5} (normalized MSE); wrote {}",
                steps,
                sequences,
                started.elapsed().as_secs_f64(),
                cfg.train.final_loss,
                out.display()
            );
        }
        DynamicsCommand::Eval {
            model,
            windows,
            seed,
            json,
        } => {
            let mut m =
                learned::LearnedDynamics::load(&in_project(model.as_deref(), "models/dynamics"))?;
            let e = learned::evaluate(&mut m, seed, windows)?;
            if json {
                println!("{}", serde_json::to_string_pretty(&e)?);
            } else {
                eprintln!(
                    "dynamics eval: {} held-out windows against the plant (median / p90)",
                    e.windows
                );
                for (name, m) in [("learned", &e.learned), ("kinematic", &e.kinematic)] {
                    eprintln!(
                        "  {name:<9} 1-step pos {:.4}/{:.4} m  head {:.5}/{:.5} rad  speed {:.4}/{:.4} m/s | 64-step pos {:.3}/{:.3} m  head {:.4}/{:.4} rad  speed {:.3}/{:.3} m/s",
                        m.one_step_position_m.median,
                        m.one_step_position_m.p90,
                        m.one_step_heading_rad.median,
                        m.one_step_heading_rad.p90,
                        m.one_step_speed_mps.median,
                        m.one_step_speed_mps.p90,
                        m.rollout64_position_m.median,
                        m.rollout64_position_m.p90,
                        m.rollout64_heading_rad.median,
                        m.rollout64_heading_rad.p90,
                        m.rollout64_speed_mps.median,
                        m.rollout64_speed_mps.p90
                    );
                }
                eprintln!("  by start speed, 64-step position (median / p90):");
                for b in &e.bands {
                    eprintln!(
                        "  {:>4.0}-{:<3.0} m/s {:>4} windows: learned {:.3}/{:.3} m, kinematic {:.3}/{:.3} m",
                        b.from_mps,
                        b.to_mps,
                        b.windows,
                        b.learned.rollout64_position_m.median,
                        b.learned.rollout64_position_m.p90,
                        b.kinematic.rollout64_position_m.median,
                        b.kinematic.rollout64_position_m.p90
                    );
                }
            }
        }
    }
    Ok(())
}

impl DynamicsCommand {
    /// libtorch's threads for this command: training takes every core.
    pub(super) fn torch_threads(&self, cores: usize) -> usize {
        match self {
            DynamicsCommand::Train { .. } => cores,
            _ => 1,
        }
    }
}
