use super::*;

#[derive(Debug, Subcommand)]
pub enum ModelCommand {
    /// How a trained planner steers back to its route: the ego placed on a route's centreline,
    /// shifted sideways, with no other agents; prints the plan's mean curvature and acceleration
    /// over its first 0.5 s per offset. A planner that keeps its lane steers right from a left
    /// offset (negative curvature) and left from a right one.
    Probe {
        /// The model's folder [default: models/flow_small in the project root].
        #[arg(long)]
        model: Option<PathBuf>,
        /// The scenario.
        #[arg(long, default_value = "parma_street_01")]
        scenario: String,
        /// One of its routes.
        #[arg(long, default_value = "r00")]
        route: String,
        /// Arc lengths along the route, m.
        #[arg(long, value_delimiter = ',', default_value = "40,80")]
        at: Vec<f64>,
        /// Ego speeds, m/s.
        #[arg(long, value_delimiter = ',', default_value = "3,8")]
        speed: Vec<f64>,
        /// Lateral offsets, m (positive left).
        #[arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            default_value = "-2,-1,0,1,2"
        )]
        offset: Vec<f64>,
        /// Leader gaps, m centre to centre along the route: each probe is repeated with one car
        /// that far ahead on the centreline (none: the empty road only).
        #[arg(long, value_delimiter = ',')]
        leader_gap: Vec<f64>,
        /// The leader's speed, m/s.
        #[arg(long, default_value_t = 0.0)]
        leader_speed: f64,
        /// Network evaluations per plan (Euler).
        #[arg(long, default_value_t = 10)]
        nfe: usize,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Does the model brake for the traffic ahead? On frames of a dataset in which the ego
    /// closes on a leader (an agent ahead on its route, slower or near), the plan's first
    /// 0.5 s of acceleration with the frame as recorded and with those leaders taken out, beside
    /// the demonstrator's.
    Leaders {
        /// The model's folder [default: models/flow_small in the project root].
        #[arg(long)]
        model: Option<PathBuf>,
        /// A dataset made by `collect` (its curated episodes, held-out and training alike).
        #[arg(long)]
        data: PathBuf,
        /// At most this many frames, spread over the flagged ones.
        #[arg(long, default_value_t = 200)]
        frames: usize,
        /// Network evaluations per plan (Euler).
        #[arg(long, default_value_t = 10)]
        nfe: usize,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Does the model turn as hard as its demonstrator? Frames of a dataset binned by
    /// the label's curvature over its first 0.5 s (straight, gentle, a roundabout's ring, tight),
    /// each planned once: per category and bin, the label's mean |curvature| beside the plan's
    /// curvature in the label's turn direction. A smaller plan curvature is under-steer, which
    /// drifts a car to the outside of every bend.
    Steering {
        /// The model's folder [default: models/flow_small in the project root].
        #[arg(long)]
        model: Option<PathBuf>,
        /// A dataset made by `collect` (its curated episodes, held-out and training alike).
        #[arg(long)]
        data: PathBuf,
        /// At most this many frames, a quarter from each curvature bin, spread over its frames.
        #[arg(long, default_value_t = 800)]
        frames: usize,
        /// Network evaluations per plan (Euler).
        #[arg(long, default_value_t = 10)]
        nfe: usize,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Training runs side by side: each run's validation loss against samples seen on one PNG
    /// (log scale) and as a table, step by step, with each run's seconds per step (a float and a
    /// bf16 run of the same seed and data, for example).
    Curves {
        /// Run folders with a loss.csv (`flowsim train --out`); NAME=DIR names one [default:
        /// the folder's name].
        #[arg(required = true, num_args = 1..)]
        runs: Vec<crate::report::Input>,
        /// Where to write the PNG.
        #[arg(long)]
        png: PathBuf,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// A preset's raster, architecture and parameter counts (encoder, U-Net, total).
    Info {
        /// The preset (its raster and its layers).
        #[arg(long)]
        preset: crate::protocol::Preset,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
}

/// A trained model and the curated frames of `data`, rendered with the model's raster.
fn model_and_data(
    model: Option<&std::path::Path>,
    data: &std::path::Path,
) -> Result<(
    PathBuf,
    crate::model::LoadedModel,
    crate::dataset::loader::Loader,
)> {
    let dir = in_project(model, crate::planner::flow::DEFAULT_MODEL_DIR);
    let loaded = crate::model::LoadedModel::load(&dir, tch::Device::Cpu)
        .with_context(|| format!("loading the planner in {}", dir.display()))?;
    let spec = crate::dataset::loader::LoaderSpec::for_model(
        vec![data.to_path_buf()],
        &scenario::project_root(),
        &loaded.model.config,
    );
    let loader = crate::dataset::loader::Loader::open(&spec, &mut |_, _| {})
        .with_context(|| format!("reading {}", data.display()))?;
    Ok((dir, loaded, loader))
}

pub(super) fn model(cmd: ModelCommand) -> Result<()> {
    match cmd {
        ModelCommand::Curves { runs, png, json } => curves(&runs, &png, json)?,
        ModelCommand::Leaders {
            model,
            data,
            frames,
            nfe,
            json,
        } => {
            let (dir, loaded, loader) = model_and_data(model.as_deref(), &data)?;
            let report = crate::dataset::loader::LeaderReport::measure(
                &loaded.model,
                &loader.leader_ablations(frames),
                nfe,
            )?;
            if json {
                print_model_data_json(&report, &dir, &data, None)?;
            } else {
                eprintln!(
                    "model leaders {}: {} frames of {} closing on a leader, mean acceleration over the first 0.5 s: demonstrator {:+.2} m/s^2, model {:+.2} with the leaders, {:+.2} without them",
                    dir.display(),
                    report.frames,
                    data.display(),
                    report.label_accel_mps2,
                    report.with_leader_accel_mps2,
                    report.without_leader_accel_mps2,
                );
            }
        }
        ModelCommand::Steering {
            model,
            data,
            frames,
            nfe,
            json,
        } => {
            let (dir, loaded, loader) = model_and_data(model.as_deref(), &data)?;
            let report = crate::dataset::loader::SteeringReport::measure(
                &loaded.model,
                &loader.steering_frames(frames),
                nfe,
            )?;
            if json {
                print_model_data_json(&report, &dir, &data, Some(nfe))?;
            } else {
                println!(
                    "model steering {} on {} frames of {} (NFE {nfe}): mean curvature over the first 0.5 s, 1/m",
                    dir.display(),
                    report.frames,
                    data.display(),
                );
                println!(
                    "{:<12} {:>13} {:>7} {:>9} {:>9} {:>6} {:>9}",
                    "category", "|label| bin", "frames", "label", "model", "ratio", "|error|"
                );
                for r in &report.rows {
                    println!(
                        "{:<12} {:>13} {:>7} {:>9.4} {:>9.4} {:>6.2} {:>9.4}",
                        r.category,
                        format!("{:.2}-{:.2}", r.bin_per_m.0, r.bin_per_m.1),
                        r.frames,
                        r.label_abs_kappa_per_m,
                        r.model_kappa_along_label_per_m,
                        r.model_kappa_along_label_per_m / r.label_abs_kappa_per_m.max(1e-9),
                        r.abs_error_per_m,
                    );
                }
            }
        }
        ModelCommand::Probe {
            model,
            scenario: name,
            route,
            at,
            speed,
            offset,
            leader_gap,
            leader_speed,
            nfe,
            json,
        } => {
            let dir = in_project(model.as_deref(), crate::planner::flow::DEFAULT_MODEL_DIR);
            let planner = crate::planner::flow::FlowPlanner::load(
                &dir,
                tch::Device::Cpu,
                crate::model::Solver::Euler,
                nfe,
            )
            .with_context(|| format!("loading the planner in {}", dir.display()))?;
            let (s, _) = Scenario::resolve(&name)?;
            let loaded = crate::sim::runner::LoadedScenario::load(&scenario::project_root(), s)?;
            let r = loaded.route(&route)?;
            let rows = crate::planner::flow::probe(
                &planner,
                &loaded.map,
                &r,
                &crate::planner::flow::ProbeGrid {
                    at_m: &at,
                    speeds_mps: &speed,
                    offsets_m: &offset,
                    leader_gaps_m: &leader_gap,
                    leader_speed_mps: leader_speed,
                },
            )?;
            let gains = crate::planner::flow::probe_gains(&rows);
            if json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&serde_json::json!({
                        "rows": rows,
                        "gains": gains,
                    }))?
                );
            } else {
                print_probe(&dir, &name, &route, &rows, &gains);
            }
        }
        ModelCommand::Info { preset, json } => {
            let cfg = crate::model::ModelConfig::preset(preset);
            let vs = tch::nn::VarStore::new(tch::Device::Cpu);
            let _m = crate::model::FlowModel::new(&vs.root(), cfg.clone());
            let c = crate::model::param_count(&vs);
            if json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&serde_json::json!({
                        "preset": preset.as_str(),
                        "config": cfg,
                        "tokens": cfg.token_side() * cfg.token_side(),
                        "params": c,
                    }))?
                );
            } else {
                eprintln!(
                    "{} preset: raster {} px at {} m/px ({} m square), {} tokens of {}\n  encoder {:>10} parameters ({:.1}%): stem {}x{} stride {} -> {} channels, stages {:?}\n  U-Net   {:>10} parameters ({:.1}%): channels {:?}, time embedding {}, {} heads\n  total   {:>10} parameters",
                    preset.as_str(),
                    cfg.raster_px,
                    cfg.m_per_px,
                    cfg.raster_px as f64 * cfg.m_per_px,
                    cfg.token_side() * cfg.token_side(),
                    cfg.encoder.token_dim,
                    c.encoder,
                    100.0 * c.encoder as f64 / c.total as f64,
                    cfg.encoder.stem_stride.max(3),
                    cfg.encoder.stem_stride.max(3),
                    cfg.encoder.stem_stride,
                    cfg.encoder.stem_channels,
                    cfg.encoder.stages,
                    c.field,
                    100.0 * c.field as f64 / c.total as f64,
                    cfg.field.channels,
                    cfg.field.time_dim,
                    cfg.field.heads,
                    c.total
                );
            }
        }
    }
    Ok(())
}

/// `model probe`'s table: each probe's mean control, then the fitted lateral gains.
fn print_probe(
    dir: &std::path::Path,
    name: &str,
    route: &str,
    rows: &[crate::planner::flow::ProbeRow],
    gains: &[crate::planner::flow::ProbeGain],
) {
    eprintln!(
        "model probe {}: {name} {route}, mean of the first 10 controls",
        dir.display()
    );
    for row in rows {
        let leader = row.leader_gap_m.map_or(String::new(), |g| {
            format!("  leader {g:>5.1} m at {:>4.1} m/s", row.leader_speed_mps)
        });
        eprintln!(
            "  s {:>6.1} m  v {:>4.1} m/s  offset {:>+6.2} m{leader}: kappa {:>+8.4} 1/m (route {:>+8.4}, correction {:>+8.4})  a {:>+6.2} m/s^2",
            row.s_m,
            row.speed_mps,
            row.offset_m,
            row.kappa_per_m,
            row.route_kappa_per_m,
            row.kappa_per_m - row.route_kappa_per_m,
            row.accel_mps2
        );
    }
    for g in gains {
        let leader = g
            .leader_gap_m
            .map_or(String::new(), |gap| format!("  leader {gap:>5.1} m"));
        eprintln!(
            "  gain at s {:>6.1} m  v {:>4.1} m/s{leader}: {:>+8.4} 1/m per m of offset (r^2 {:.2})",
            g.s_m, g.speed_mps, g.gain_per_m2, g.r2
        );
    }
}

/// A diagnostic's report as JSON on stdout, with the model and the data it read (and the NFE
/// it planned at, where it is not in the report).
fn print_model_data_json(
    report: &impl serde::Serialize,
    model: &Path,
    data: &Path,
    nfe: Option<usize>,
) -> Result<()> {
    let mut doc = serde_json::to_value(report)?;
    doc["model"] = model.display().to_string().into();
    doc["data"] = data.display().to_string().into();
    if let Some(nfe) = nfe {
        doc["nfe"] = nfe.into();
    }
    println!("{}", serde_json::to_string_pretty(&doc)?);
    Ok(())
}

/// `model curves`: the runs' validation losses on one PNG and as a table.
fn curves(runs: &[crate::report::Input], png: &Path, json: bool) -> Result<()> {
    let named: Vec<(String, PathBuf)> = runs
        .iter()
        .map(|r| {
            let name = r.name.clone().unwrap_or_else(|| {
                r.dir.file_name().map_or_else(
                    || r.dir.display().to_string(),
                    |f| f.to_string_lossy().into_owned(),
                )
            });
            (name, r.dir.clone())
        })
        .collect();
    let curves = crate::training::curves(&named, png)?;
    if json {
        println!("{}", serde_json::to_string_pretty(&curves)?);
    } else {
        print_curves(&curves);
    }
    eprintln!("wrote {}", png.display());
    Ok(())
}

/// The validation losses step by step, each run beside the first and as a ratio to it.
fn print_curves(curves: &[crate::training::Curve]) {
    let Some(first) = curves.first() else {
        return;
    };
    let mut header = format!("{:>8}", "step");
    for c in curves {
        header.push_str(&format!(" {:>12}", c.name));
    }
    for c in &curves[1..] {
        header.push_str(&format!(" {:>14}", format!("{}/{}", c.name, first.name)));
    }
    println!("{header}");
    for (step, _, v0) in &first.val {
        let mut line = format!("{step:>8}");
        let at: Vec<Option<f64>> = curves
            .iter()
            .map(|c| c.val.iter().find(|(s, _, _)| s == step).map(|r| r.2))
            .collect();
        for v in &at {
            line.push_str(&v.map_or(format!(" {:>12}", "-"), |v| format!(" {v:>12.5}")));
        }
        for v in &at[1..] {
            line.push_str(&v.map_or(format!(" {:>14}", "-"), |v| format!(" {:>14.4}", v / v0)));
        }
        println!("{line}");
    }
    for c in curves {
        println!(
            "{}: {:.3} s per step ({:.2}x the first's)",
            c.name,
            c.secs_per_step,
            c.secs_per_step / first.secs_per_step.max(1e-12)
        );
    }
}
