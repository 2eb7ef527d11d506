use super::eval::{EvalSelection, ServerArgs, eval_settings};
use super::*;

#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Per-frame raster time at 768 px (paper) and at the small preset, each with coverage
    /// edges and with snapped ones, beside a memset of an output buffer of the same size, on
    /// one core; and the time to draw the episode's static layers.
    Raster {
        /// The scenario whose map is drawn.
        #[arg(long, default_value = "parma_crossroad_07")]
        scenario: String,
        /// Other agents in each frame.
        #[arg(long, default_value_t = 40)]
        agents: usize,
        /// Frames per round (5 rounds; medians are reported).
        #[arg(long, default_value_t = 200)]
        frames: usize,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Plan latency of the flow-matching planner: the encoder (once per plan), the ODE (NFE
    /// U-Net calls) and the total, median and p95, for each solver and NFE, and the throughput
    /// of batched plans. On one libtorch thread unless --threads says otherwise.
    Planner {
        /// Model preset (an untrained model: latency does not depend on the weights).
        #[arg(long, default_value = "small")]
        preset: crate::model::Preset,
        /// Or a trained model's folder (its preset is used).
        #[arg(long)]
        model: Option<PathBuf>,
        /// NFE values, comma-separated (a value a solver cannot divide is skipped for it).
        #[arg(long, value_delimiter = ',', default_value = "1,2,4,8,10")]
        nfe: Vec<usize>,
        /// Solvers, comma-separated.
        #[arg(long, value_delimiter = ',', default_value = "euler,heun,rk4")]
        solver: Vec<crate::model::Solver>,
        /// cpu, cuda or auto.
        #[arg(long, default_value = "cpu")]
        device: crate::model::DeviceChoice,
        /// Rasters per batched plan, for the throughput.
        #[arg(long, default_value_t = 8)]
        batch: usize,
        /// Timed plans per (solver, NFE).
        #[arg(long, default_value_t = 50)]
        plans: usize,
        /// libtorch threads.
        #[arg(long, default_value_t = 1)]
        threads: usize,
        /// Weights and activations in bf16.
        #[arg(long)]
        bf16: bool,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
        /// Also draw the paper's figure: the ODE's integration time against NFE per solver into
        /// FILE, and the ODE's share of the plan against NFE beside it (FILE's stem + _share.png).
        #[arg(long)]
        png: Option<PathBuf>,
    },
    /// The time of one training step (forward, backward, gradient clipping, AdamW) on synthetic
    /// data on the CPU: the tch side of `tools/bench-train-step`, which runs the same model in
    /// PyTorch eager beside it.
    TrainStep {
        /// Model preset.
        #[arg(long, default_value = "small")]
        preset: crate::model::Preset,
        /// Samples per step.
        #[arg(long, default_value_t = 32)]
        batch: usize,
        /// Timed steps (after 3 warm-up steps).
        #[arg(long, default_value_t = 20)]
        steps: usize,
        /// libtorch threads.
        #[arg(long, default_value_t = 2)]
        threads: usize,
        /// Also time the step with the forward pass under bf16 autocast (`train --bf16 on`),
        /// after the float one in the same run, and give the ratio; JSON: both, as an array.
        #[arg(long)]
        bf16: bool,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// This host's roof, measured now: fp32 GEMM GFLOP/s at 1024^3 and at the small preset's
    /// shapes for each thread count, bf16 at 512^3, and whether the CPU has bf16 units (AMX,
    /// AVX-512 BF16). `bench planner` and `bench train-step` measure it too, in their own run,
    /// and report their GFLOP/s as a ratio to it: a ratio compares across hosts, a time does not.
    Roof {
        /// libtorch thread counts, comma-separated.
        #[arg(long, value_delimiter = ',', default_value = "1,2")]
        threads: Vec<i32>,
        /// Seconds per GEMM shape (5 rounds; the median is reported).
        #[arg(long, default_value_t = 2.0)]
        secs: f64,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Sweep throughput in episodes per minute, without and with the planner server (`eval
    /// --planner-server`): the same model evaluation run twice, into OUT/without and OUT/with,
    /// one after the other. The two must write the same episodes, byte for byte.
    Sweep {
        #[command(flatten)]
        sel: EvalSelection,
        /// Worker processes (one SUMO simulation each).
        #[arg(long, default_value_t = 2)]
        jobs: usize,
        #[command(flatten)]
        server: ServerArgs,
        /// The folder for the two evaluations (both are rerun from scratch).
        #[arg(long)]
        out: PathBuf,
        /// Also write the result as JSON to FILE.
        #[arg(long)]
        json: Option<PathBuf>,
    },
    /// Bare SUMO stepping against the full flowsim step without a model (traffic, observation,
    /// lane-following driver, ego update, outcome checks), same scenario, demand and seed.
    Sim {
        /// The scenario to time.
        #[arg(long, default_value = "parma_roundabout_09")]
        scenario: String,
        /// Its initial condition.
        #[arg(long, default_value_t = 0)]
        init: usize,
        /// At most this many closed-loop steps per round.
        #[arg(long, default_value_t = 2000)]
        steps: u64,
        /// Alternating rounds of each; medians are reported.
        #[arg(long, default_value_t = 3)]
        rounds: usize,
        /// Print one JSON document on stdout instead of text.
        #[arg(long)]
        json: bool,
    },
}

pub(super) fn roof_text(r: &crate::bench::Roof) -> String {
    let mut out = format!(
        "  CPU {:?}: AMX bf16 {}, AVX-512 BF16 {}\n  {:<24} {:>16} {:>7} {:>6} {:>9}\n",
        r.cpu,
        if r.amx_bf16 { "yes" } else { "no" },
        if r.avx512_bf16 { "yes" } else { "no" },
        "shape",
        "M x K x N",
        "threads",
        "kind",
        "GFLOP/s"
    );
    for g in &r.rows {
        out.push_str(&format!(
            "  {:<24} {:>16} {:>7} {:>6} {:>9.1}\n",
            g.shape,
            format!("{}x{}x{}", g.m, g.k, g.n),
            g.threads,
            g.kind,
            g.gflops
        ));
    }
    out
}

pub(super) fn bench(cmd: BenchCommand) -> Result<()> {
    match cmd {
        BenchCommand::Roof {
            threads,
            secs,
            json,
        } => {
            if !(secs.is_finite() && secs > 0.0) {
                bail!("--secs {secs}: give a positive number of seconds");
            }
            if let Some(t) = threads.iter().find(|t| **t < 1) {
                bail!("--threads {t}: give 1 or more");
            }
            let r = crate::bench::roof(&threads, secs);
            if json {
                println!("{}", serde_json::to_string_pretty(&r)?);
            } else {
                eprint!("bench roof:\n{}", roof_text(&r));
            }
        }
        BenchCommand::TrainStep {
            preset,
            batch,
            steps,
            threads: _,
            bf16,
            json,
        } => {
            crate::training::check_batch_fits(&crate::model::ModelConfig::preset(preset), batch)
                .map_err(anyhow::Error::msg)?;
            let mut runs = vec![crate::bench::train_step(
                preset,
                batch.max(1),
                steps.max(1),
                false,
            )?];
            if bf16 {
                runs.push(crate::bench::train_step(
                    preset,
                    batch.max(1),
                    steps.max(1),
                    true,
                )?);
            }
            if json && bf16 {
                println!("{}", serde_json::to_string_pretty(&runs)?);
                return Ok(());
            }
            if json {
                println!("{}", serde_json::to_string_pretty(&runs[0])?);
            } else {
                for b in &runs {
                    print_train_step(b);
                }
                if let [float, half] = &runs[..] {
                    eprintln!(
                        "  bf16 autocast: {:.2}x the float step's samples/s (bf16 units on this CPU: {})",
                        half.samples_per_sec / float.samples_per_sec,
                        if float.roof.has_bf16_units() {
                            "yes"
                        } else {
                            "no"
                        }
                    );
                }
            }
        }
        BenchCommand::Planner {
            preset,
            model,
            nfe,
            solver,
            device,
            batch,
            plans,
            threads: _,
            bf16,
            json,
            png,
        } => {
            let device = super::args::device(device)?;
            crate::model::prepare_inference(device);
            let (mut vs, m) = crate::bench::planner_model(model.as_deref(), preset, device)?;
            let params = crate::model::param_count(&vs);
            if bf16 {
                vs.bfloat16();
            }
            let b = crate::bench::planner(&m, params, device, &solver, &nfe, plans.max(1), batch)?;
            if let Some(path) = &png {
                for p in crate::bench::planner_pngs(&b, path)? {
                    eprintln!("wrote {}", p.display());
                }
            }
            if json {
                println!("{}", serde_json::to_string_pretty(&b)?);
            } else {
                print_planner(&b);
            }
        }
        BenchCommand::Sweep {
            sel,
            jobs,
            server,
            out,
            json,
        } => sweep(&sel, jobs, &server, &out, json.as_deref())?,
        BenchCommand::Raster {
            scenario,
            agents,
            frames,
            json,
        } => {
            let root = scenario::project_root();
            let (s, _) = Scenario::resolve(&scenario)?;
            let loaded = crate::sim::runner::LoadedScenario::load(&root, s)?;
            let rows = crate::bench::raster(
                &loaded,
                0,
                &crate::bench::RASTER_SPECS,
                agents,
                frames.max(1),
            )?;
            if json {
                println!("{}", serde_json::to_string_pretty(&rows)?);
            } else {
                print_raster(&rows, &scenario, agents, frames);
            }
        }
        BenchCommand::Sim {
            scenario,
            init,
            steps,
            rounds,
            json,
        } => {
            let rt = Runtime::discover()?;
            let root = scenario::project_root();
            let (s, _) = Scenario::resolve(&scenario)?;
            let loaded = crate::sim::runner::LoadedScenario::load(&root, s)?;
            let b = crate::bench::sim(&rt, &root, &loaded, init, steps, rounds.max(1))?;
            if json {
                println!("{}", serde_json::to_string_pretty(&b)?);
            } else {
                print_sim(&b);
            }
        }
    }
    Ok(())
}

fn print_train_step(b: &crate::bench::TrainStepBench) {
    eprintln!(
        "bench train-step: {} preset{}, batch {}, {} libtorch thread(s): {:.1} ms per step (p95 {:.1}), {:.1} samples/s",
        b.preset.as_str(),
        if b.bf16 { " under bf16 autocast" } else { "" },
        b.batch,
        b.threads,
        b.step_ms.median,
        b.step_ms.p95,
        b.samples_per_sec
    );
    let a = &b.against_roof;
    eprintln!(
        "  {:.3} GFLOP per sample, {:.1} GFLOP/s: {:.3} of this run's {}-thread fp32 roof ({:.1} GFLOP/s)",
        a.flops / b.batch as f64 / 1e9,
        a.gflops,
        a.roof_ratio,
        b.threads,
        a.roof_gflops
    );
    let ph = &b.phase_ms;
    let share = |x: f64| 100.0 * x / b.step_ms.median;
    eprintln!(
        "  phases (median ms, share of the step): data {:.1} ({:.0}%), forward {:.1} ({:.0}%; encoder and keys {:.1}, U-Net and loss {:.1}), backward {:.1} ({:.0}%), optimizer {:.1} ({:.0}%)",
        ph.data,
        share(ph.data),
        ph.forward,
        share(ph.forward),
        b.encoder_forward_ms,
        ph.forward - b.encoder_forward_ms,
        ph.backward,
        share(ph.backward),
        ph.optimizer,
        share(ph.optimizer)
    );
}

fn print_planner(b: &crate::bench::PlannerBench) {
    eprintln!(
        "bench planner: {} preset ({} parameters, {}), {}, {} libtorch thread(s), {} plans per row",
        b.preset.as_str(),
        b.params.total,
        b.kind,
        b.device,
        b.threads,
        b.plans
    );
    eprintln!(
        "  solver  NFE   encoder med/p95 ms     ODE med/p95 ms   total med/p95 ms  ODE share  plans/s at batch {}  ODE uncached med ms (ratio)",
        b.batch
    );
    for r in &b.rows {
        eprintln!(
            "  {:<6} {:>4}   {:>7.2} / {:>6.2}   {:>7.2} / {:>6.2}   {:>7.2} / {:>6.2}   {:>7.1}%  {:>10.1}          {:>7.2} ({:.3})",
            r.solver.as_str(),
            r.nfe,
            r.encoder_ms.median,
            r.encoder_ms.p95,
            r.ode_ms.median,
            r.ode_ms.p95,
            r.total_ms.median,
            r.total_ms.p95,
            100.0 * r.ode_share,
            r.batched_plans_per_sec,
            r.ode_uncached_ms.median,
            r.ode_ms.median / r.ode_uncached_ms.median
        );
    }
    if b.rows.iter().any(|r| r.native.is_some()) {
        eprintln!(
            "  native path (side by side):\n  solver  NFE   encoder med ms   ODE med/p95 ms   total med/p95 ms   ODE speedup  plan speedup  ratio to roof"
        );
        for r in &b.rows {
            if let Some(n) = &r.native {
                eprintln!(
                    "  {:<6} {:>4}   {:>14}   {:>6.2} / {:>6.2}   {:>7.2} / {:>6.2}   {:>10.2}x  {:>11.2}x  {:>6}",
                    r.solver.as_str(),
                    r.nfe,
                    n.encoder_ms
                        .map_or_else(|| "-".to_owned(), |e| format!("{:.2}", e.median)),
                    n.ode_ms.median,
                    n.ode_ms.p95,
                    n.total_ms.median,
                    n.total_ms.p95,
                    n.ode_speedup,
                    n.plan_speedup,
                    n.against_roof
                        .map_or_else(|| "-".to_owned(), |a| format!("{:.3}", a.roof_ratio))
                );
            }
        }
    }
    if b.roof.is_some() {
        eprintln!("  solver  NFE   GFLOP per plan   GFLOP/s   ratio to this run's roof");
        for r in &b.rows {
            if let Some(a) = &r.against_roof {
                eprintln!(
                    "  {:<6} {:>4}   {:>14.4}   {:>7.1}   {:>6.3} (of {:.1})",
                    r.solver.as_str(),
                    r.nfe,
                    a.flops / 1e9,
                    a.gflops,
                    a.roof_ratio,
                    a.roof_gflops
                );
            }
        }
    }
}

fn print_raster(
    rows: &[crate::bench::RasterBenchRow],
    scenario: &str,
    agents: usize,
    frames: usize,
) {
    eprintln!("bench raster {scenario}: {agents} agents, {frames} frames x 5 rounds, one core");
    for r in rows {
        eprintln!(
            "  {:>4} px at {:.2} m/px, edges {:<8}: render {:7.3} ms/frame, memset {:6.3} ms, ratio {:5.1}x; static layers {:7.1} ms",
            r.size_px,
            r.m_per_px,
            format!("{:?}", r.edges).to_lowercase(),
            r.render_ms,
            r.memset_ms,
            r.ratio_to_memset,
            r.build_ms
        );
    }
}

fn print_sim(b: &crate::bench::SimBench) {
    eprintln!(
        "bench sim {} init {}: {} steps x {} rounds, {:.1} agents on average\n  bare SUMO  {:8.1} us/step  {:7.0} steps/s\n  flowsim    {:8.1} us/step  {:7.0} steps/s\n  (SUMO + observation alone {:.1} us/step)\n  ratio      {:.2}x (goal <= 1.5x), peak RSS {:.0} MiB",
        b.scenario,
        b.init,
        b.steps,
        b.rounds,
        b.mean_agents,
        b.bare_sumo_step_us,
        b.bare_sumo_steps_per_sec,
        b.flowsim_step_us,
        b.flowsim_steps_per_sec,
        b.observe_step_us,
        b.ratio,
        b.peak_rss_mib
    );
}

fn print_sweep(b: &crate::bench::SweepBench) {
    eprintln!(
        "bench sweep: {} episodes per arm, {} worker(s), the model on {:?}, batches wait {} ms",
        b.without.episodes, b.jobs, b.settings.device, b.server_wait_ms
    );
    eprintln!("  planner server   seconds   episodes/min   per worker   mean batch");
    for arm in [&b.without, &b.with] {
        eprintln!(
            "  {:<14} {:>9.1}   {:>12.2}   {:>10.2}   {:>10}",
            if arm.planner_server {
                "with"
            } else {
                "without"
            },
            arm.secs,
            arm.episodes_per_min,
            arm.episodes_per_min_per_worker,
            arm.server
                .map_or("-".to_owned(), |s| format!("{:.2}", s.mean_batch()))
        );
    }
    eprintln!(
        "  with / without: {:.3} (the same episodes, byte for byte)",
        b.speedup
    );
}

/// `bench sweep`: the same episodes without and with the planner server.
fn sweep(
    sel: &EvalSelection,
    jobs: usize,
    server: &ServerArgs,
    out: &std::path::Path,
    json: Option<&std::path::Path>,
) -> Result<()> {
    if sel.driver != crate::planner::DriverKind::Model {
        bail!("bench sweep: --driver model (the planner server serves the model)");
    }
    crate::runtime::check_jobs(jobs).map_err(anyhow::Error::msg)?;
    let root = scenario::project_root();
    let wait = server.wait()?;
    let settings = eval_settings(&root, sel)?;
    let exe = std::env::current_exe().context("locating this binary")?;
    let bar = progress(0, "without");
    let b = crate::bench::sweep(&root, out, &settings, jobs, &exe, wait, &mut |with, p| {
        bar.set_prefix(if with { "with server" } else { "without" });
        bar.set_length(p.total as u64);
        bar.set_position(p.done as u64);
    })?;
    bar.finish_and_clear();
    print_sweep(&b);
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(&b)?;
        crate::fsutil::write_atomic(path, text.as_bytes())
            .with_context(|| format!("writing {}", path.display()))?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

impl BenchCommand {
    /// libtorch's threads for this command: what --threads says for the planner and the
    /// train step; the roof sets its own per measurement.
    pub(super) fn torch_threads(&self) -> usize {
        match self {
            BenchCommand::Planner { threads, .. } | BenchCommand::TrainStep { threads, .. } => {
                *threads
            }
            _ => 1,
        }
    }
}
