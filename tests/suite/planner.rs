//! The learned planner in the loop, through real SUMO and libtorch: train and serve see the same
//! raster, a NaN plan ends the episode as `error`, the planner leaves libtorch's threads alone,
//! and `flowsim train` killed with SIGKILL resumes the same loss curve.
use crate::common::{self, root};

use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::{Command, Stdio};

use flowsim::dataset::loader::Loader;
use flowsim::dataset::manifest::Manifest;
use flowsim::model::{ControlNorm, FlowModel, ModelConfig, Preset, Solver};
use flowsim::planner::Expert;
use flowsim::planner::flow::FlowPlanner;
use flowsim::runtime::Runtime;
use flowsim::scenario::InitialCondition;
use flowsim::sim::runner::LoadedScenario;
use flowsim::sim::{Driver, DriverError, EpisodeStart, Observation, OutcomeKind, Plan};

/// An untrained model of `preset` saved in `dir`.
fn untrained(dir: &Path, preset: Preset) {
    let vs = tch::nn::VarStore::new(tch::Device::Cpu);
    let cfg = ModelConfig::preset(preset);
    let _m = FlowModel::new(&vs.root(), cfg.clone());
    flowsim::model::save(dir, &vs, &cfg).expect("save");
}

/// `flowsim collect --episodes 1 --jobs 1` into `out` with `extra`, which must succeed.
fn collect(out: &Path, extra: &[&str]) {
    let status = Command::new(env!("CARGO_BIN_EXE_flowsim"))
        .args(["collect", "--episodes", "1", "--jobs", "1"])
        .args(extra)
        .arg("--out")
        .arg(out)
        .current_dir(root())
        .stderr(Stdio::null())
        .status()
        .expect("flowsim collect");
    assert!(status.success());
}

/// One small collected dataset (one roundabout episode) in `out`.
fn collect_one(out: &Path) {
    collect(out, &["--category", "roundabout", "--seed", "11"]);
}

/// The one episode of a dataset collected by [`collect`].
fn first_episode(out: &Path) -> flowsim::dataset::Episode {
    let m = Manifest::load(out).expect("manifest");
    let shard = out.join(&m.episodes[0].1);
    flowsim::dataset::shard::read_episodes(&shard)
        .expect("shard")
        .swap_remove(0)
}

/// The expert drives; the planner only draws its raster each step.
struct Probe {
    expert: Expert,
    planner: FlowPlanner,
    rasters: Vec<Vec<u8>>,
}

impl Driver for Probe {
    fn name(&self) -> &str {
        "expert"
    }
    fn begin_episode(&mut self, start: &EpisodeStart<'_>) -> Result<(), DriverError> {
        self.planner.begin_episode(start)?;
        self.expert.begin_episode(start)
    }
    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError> {
        self.rasters.push(self.planner.raster(obs)?.data.clone());
        self.expert.plan(obs)
    }
}

#[test]
fn the_loader_draws_a_recorded_frame_byte_for_byte_as_the_planner_saw_it_live() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let data = tmp.path().join("data");
    collect_one(&data);
    let m = Manifest::load(&data).expect("manifest");
    let info = m.episodes[0].0.info.clone();
    let model = tmp.path().join("model");
    untrained(&model, Preset::Small);
    let cfg = flowsim::model::read_config(&model).expect("config");
    let spec = flowsim::dataset::loader::LoaderSpec {
        norm: ControlNorm::default(),
        ..flowsim::dataset::loader::LoaderSpec::for_model(vec![data.clone()], &root(), &cfg)
    };
    let loader = Loader::open(&spec, &mut |_, _| {}).expect("loader");

    // The same episode again, live: the recorded initial condition, the expert at the wheel,
    // the learned dynamics (as `collect` drives).
    let (s, _) = flowsim::scenario::Scenario::resolve(&info.scenario).expect("scenario");
    let ls = LoadedScenario::load(&root(), s).expect("load");
    let route = ls.route(&info.route).expect("route");
    let ic = InitialCondition {
        index: 0,
        seed: info.traffic_seed,
        route: info.route.clone(),
        spawn_time_secs: info.spawn_time_secs,
        initial_speed_mps: info.initial_speed_mps,
        obstacle: info.obstacle.clone(),
    };
    let mut probe = Probe {
        expert: Expert::default(),
        planner: FlowPlanner::load(&model, tch::Device::Cpu, Solver::Euler, 1).expect("planner"),
        rasters: Vec::new(),
    };
    let mut vehicle = flowsim::vehicle::by_kind(
        flowsim::vehicle::VehicleKind::Learned,
        &root().join("models/dynamics"),
    )
    .expect("dynamics");
    let rt = Runtime::discover().expect("runtime");
    let summary = ls
        .run_ic(&rt, &ic, &route, &mut probe, vehicle.as_mut(), &mut [])
        .expect("episode");
    assert_eq!(summary.outcome.kind(), OutcomeKind::Success);
    let frames = m.episodes[0].0.frames as usize;
    assert_eq!(probe.rasters.len(), frames, "one plan per recorded frame");
    for (k, live) in probe.rasters.iter().enumerate() {
        let served = loader.raster_of(0, k).expect("frame");
        assert!(
            served == *live,
            "frame {k}: {} of {} bytes differ",
            served.iter().zip(live).filter(|(a, b)| a != b).count(),
            live.len()
        );
    }

    // `model steering` plans frames of the same episode binned by how hard the expert turned:
    // the shipped model turns the way the expert turned wherever it turned hard.
    let out = Command::new(env!("CARGO_BIN_EXE_flowsim"))
        .args(["model", "steering", "--frames", "40", "--json", "--data"])
        .arg(&data)
        .current_dir(root())
        .output()
        .expect("flowsim model steering");
    common::assert_success(&out);
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    let rows = doc["rows"].as_array().expect("rows");
    let all: u64 = rows
        .iter()
        .filter(|r| r["category"] == "all")
        .map(|r| r["frames"].as_u64().expect("frames"))
        .sum();
    assert!(
        all > 0 && all == doc["frames"].as_u64().expect("frames"),
        "{doc}"
    );
    assert!(rows.iter().any(|r| r["category"] == "roundabout"), "{doc}");
    for r in rows {
        let (lo, hi) = (r["bin_per_m"][0].as_f64(), r["bin_per_m"][1].as_f64());
        let label = r["label_abs_kappa_per_m"].as_f64().expect("label");
        let lo = lo.expect("a bin's lower bound");
        // The last bin's upper bound is infinite, which JSON writes as null.
        assert!(label >= lo && hi.is_none_or(|hi| label < hi), "{r}");
        if lo >= 0.03 {
            assert!(
                r["model_kappa_along_label_per_m"].as_f64().expect("model") > 0.0,
                "{r}"
            );
        }
    }
}

#[test]
fn a_plan_with_a_nan_ends_the_episode_as_an_error() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let dir = tmp.path();
    let vs = tch::nn::VarStore::new(tch::Device::Cpu);
    let cfg = ModelConfig::preset(Preset::Tiny);
    let _m = FlowModel::new(&vs.root(), cfg.clone());
    tch::no_grad(|| {
        let mut vars = vs.variables();
        let w = vars.get_mut("field.out.bias").expect("the output bias");
        let _ = w.fill_(f64::NAN);
    });
    flowsim::model::save(dir, &vs, &cfg).expect("save");
    let mut planner = FlowPlanner::load(dir, tch::Device::Cpu, Solver::Euler, 2).expect("load");
    let (s, _) = flowsim::scenario::Scenario::resolve("parma_roundabout_03").expect("scenario");
    let ls = LoadedScenario::load(&root(), s).expect("load");
    let mut vehicle =
        flowsim::vehicle::Kinematic::new(&flowsim::vehicle::VehicleParams::mid_size_suv());
    let rt = Runtime::discover().expect("runtime");
    let summary = ls
        .run(&rt, 0, None, &mut planner, &mut vehicle, &mut [])
        .expect("episode");
    assert_eq!(summary.steps, 0, "nothing was applied");
    let flowsim::sim::Outcome::Error { cause } = &summary.outcome else {
        panic!("expected an error, got {:?}", summary.outcome)
    };
    assert!(cause.contains("non-finite"), "{cause}");
}

#[test]
fn loading_and_running_the_planner_and_the_dynamics_leave_libtorchs_threads_alone() {
    tch::set_num_threads(2);
    let tmp = tempfile::tempdir().expect("tempdir");
    untrained(tmp.path(), Preset::Tiny);
    let mut planner =
        FlowPlanner::load(tmp.path(), tch::Device::Cpu, Solver::Heun, 4).expect("planner");
    let _dyn = flowsim::vehicle::by_kind(
        flowsim::vehicle::VehicleKind::Learned,
        &root().join("models/dynamics"),
    )
    .expect("dynamics");
    let (s, _) = flowsim::scenario::Scenario::resolve("parma_street_01").expect("scenario");
    let ls = LoadedScenario::load(&root(), s).expect("load");
    let mut vehicle =
        flowsim::vehicle::Kinematic::new(&flowsim::vehicle::VehicleParams::mid_size_suv());
    let rt = Runtime::discover().expect("runtime");
    let mut ls = ls;
    ls.scenario.max_duration_secs = 2.0;
    let summary = ls
        .run(&rt, 0, None, &mut planner, &mut vehicle, &mut [])
        .expect("episode");
    assert!(summary.steps > 0);
    assert_eq!(tch::get_num_threads(), 2);
}

fn train_cmd(data: &Path, out: &Path, extra: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_flowsim"));
    c.args([
        "train",
        "--preset",
        "tiny",
        "--batch",
        "4",
        "--threads",
        "1",
        "--data",
    ])
    .arg(data)
    .arg("--out")
    .arg(out)
    .args(extra)
    .current_dir(root())
    .stderr(Stdio::null());
    c
}

#[test]
fn training_killed_with_sigkill_resumes_to_the_same_loss_curve() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let data = tmp.path().join("data");
    collect_one(&data);
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    let args = ["--steps", "600", "--checkpoint-every", "20"];
    assert!(
        train_cmd(&data, &a, &args)
            .status()
            .expect("train")
            .success()
    );

    let mut child = train_cmd(&data, &b, &args)
        .process_group(0)
        .spawn()
        .expect("train");
    let first = b.join("checkpoints/step-0000020/trainer.json");
    let started = std::time::Instant::now();
    while !first.exists() {
        assert!(started.elapsed().as_secs() < 50, "no checkpoint in 50 s");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    Command::new("kill")
        .args(["-9", "--", &format!("-{}", child.id())])
        .status()
        .expect("kill");
    let _ = child.wait();
    let cut = flowsim::model::train::Trainer::latest_checkpoint(&b).expect("a checkpoint");
    assert!(
        cut < b.join("checkpoints/step-0000600"),
        "killed at {}, after the end",
        cut.display()
    );
    let refused = train_cmd(&data, &b, &args).output().expect("train");
    assert!(
        !refused.status.success(),
        "a second run over a first needs --resume"
    );
    let mut resume_args = args.to_vec();
    resume_args.push("--resume");
    assert!(
        train_cmd(&data, &b, &resume_args)
            .status()
            .expect("resume")
            .success()
    );
    let curve = |d: &Path| std::fs::read_to_string(d.join("loss.csv")).expect("loss.csv");
    let strip = |s: String| -> Vec<String> {
        // Wall-clock columns differ between runs; the rest is the curve.
        s.lines()
            .map(|l| l.split(',').take(6).collect::<Vec<_>>().join(","))
            .collect()
    };
    assert_eq!(strip(curve(&a)), strip(curve(&b)));
    assert!(a.join("loss.png").is_file() && b.join("model.safetensors").is_file());
}

#[test]
fn an_exploring_collection_executes_noisy_controls_and_records_the_experts_own() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("data");
    collect(&out, &["--category", "street", "--explore", "--seed", "4"]);
    let ep = &first_episode(&out);
    let differ = ep
        .frames
        .iter()
        .filter(|f| (f.executed.kappa_per_m - f.action.kappa_per_m).abs() > 1e-6)
        .count();
    assert!(
        differ * 10 > ep.frames.len() * 9,
        "{differ} of {} frames executed other than the action",
        ep.frames.len()
    );
    let worst = ep
        .frames
        .iter()
        .map(|f| (f.executed.kappa_per_m - f.action.kappa_per_m).abs())
        .fold(0.0, f64::max);
    // 0.01 1/m stationary: beyond 5 sigma (or the clamp) would be a wrong noise.
    assert!(worst < 0.05, "{worst}");
}

#[test]
fn a_supervised_collection_lets_the_planner_drive_and_fine_tuning_mixes_it_with_expert_data() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let supervised = tmp.path().join("supervised");
    collect(
        &supervised,
        &[
            "--category",
            "street",
            "--supervise",
            "models/flow_small",
            "--seed",
            "4",
        ],
    );
    let settings: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(supervised.join("collect.json")).expect("collect.json"),
    )
    .expect("json");
    let shipped =
        flowsim::model::LoadedModel::load(&root().join("models/flow_small"), tch::Device::Cpu)
            .expect("the shipped model");
    assert_eq!(
        settings["supervision"]["model_sha256"],
        shipped.weights_sha256.as_str()
    );
    let ep = &first_episode(&supervised);
    // The planner drives wherever it agrees with the expert: there its control, not the
    // expert's label, is executed.
    let learner_driven = ep.frames.iter().filter(|f| f.executed != f.action).count();
    assert!(
        learner_driven * 2 > ep.frames.len(),
        "the planner drove {learner_driven} of {} frames",
        ep.frames.len()
    );
    // The manifest counts the expert's takeovers over the attempts, and they add up: the
    // expert drove at most the steps it had.
    let m = Manifest::load(&supervised).expect("manifest");
    let t = m
        .takeovers
        .expect("a supervised collection counts its takeovers");
    assert!(
        t.steps >= ep.frames.len() as u64 && t.expert_steps <= t.steps,
        "{t:?}"
    );
    let began: u64 = t.began.values().sum();
    assert!(began <= t.expert_steps, "{t:?}");

    let expert = tmp.path().join("expert");
    collect_one(&expert);
    let init = tmp.path().join("init");
    untrained(&init, Preset::Tiny);
    let out = tmp.path().join("tuned");
    let data = format!("{},{}", expert.display(), supervised.display());
    let tune = |out: &Path, extra: &[&str]| {
        train_cmd(Path::new(&data), out, &[&["--steps", "2"], extra].concat())
            .stderr(Stdio::piped())
            .output()
            .expect("flowsim train")
    };
    let init_arg = init.display().to_string();
    let ok = tune(
        &out,
        &[
            "--init-from",
            &init_arg,
            "--peak-lr",
            "1e-12",
            "--data-shares",
            "0.25,0.75",
        ],
    );
    common::assert_success(&ok);
    let cfg: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("config.json")).expect("config.json"),
    )
    .expect("json");
    let from = flowsim::model::LoadedModel::load(&init, tch::Device::Cpu).expect("init");
    let train = &cfg["train"]["config"];
    assert_eq!(
        train["init_from"]["weights_sha256"],
        from.weights_sha256.as_str()
    );
    assert_eq!(train["data_shares"], serde_json::json!([0.25, 0.75]));
    assert_eq!(cfg["train"]["data"], data.as_str());
    // At a learning rate of 1e-12 the weights are still the initial model's.
    let tuned = flowsim::model::LoadedModel::load(&out, tch::Device::Cpu).expect("tuned");
    let (a, b) = (from.vs.variables(), tuned.vs.variables());
    assert_eq!(a.len(), b.len());
    for (name, t) in &a {
        let d = (t - &b[name]).abs().max().double_value(&[]);
        assert!(d < 1e-6, "{name} moved by {d}");
    }

    let bad = tune(&tmp.path().join("bad"), &["--data-shares", "1"]);
    common::assert_refused(&bad, &["dataset shares [1.0]"]);
    let share = tune(&tmp.path().join("share"), &["--leader-share", "1.5"]);
    common::assert_refused(&share, &["--leader-share 1.5: a share in [0, 1)"]);
    let both = tune(
        &tmp.path().join("both"),
        &["--leader-share", "0.6", "--start-share", "0.5"],
    );
    common::assert_refused(
        &both,
        &["--leader-share 0.6 and --start-share 0.5 add up to 1 or more"],
    );
    let small = root().join("models/flow_small").display().to_string();
    let wrong = tune(&tmp.path().join("wrong"), &["--init-from", &small]);
    common::assert_refused(&wrong, &["small preset, not tiny"]);

    // A finer raster (the tiny preset's 2 m/px halved) starts from the coarse model: its stem's
    // weights spread over 2 x 2 pixels, every other tensor as it was; it trains on the same
    // recorded frames, drawn at 1 m/px.
    let fine = tmp.path().join("fine");
    let ok = tune(
        &fine,
        &[
            "--init-from",
            &init_arg,
            "--peak-lr",
            "1e-12",
            "--m-per-px",
            "1",
        ],
    );
    common::assert_success(&ok);
    let tuned = flowsim::model::LoadedModel::load(&fine, tch::Device::Cpu).expect("fine");
    let c = &tuned.model.config;
    assert_eq!(
        (c.raster_px, c.m_per_px, c.encoder.stem_stride),
        (128, 1.0, 8)
    );
    let stem_spread = &c.train.as_ref().expect("trained").config.init_from;
    assert_eq!(stem_spread.as_ref().and_then(|i| i.stem_spread), Some(2));
    let b = tuned.vs.variables();
    for (name, t) in &a {
        let t = if name == "encoder.stem.weight" {
            t.repeat_interleave_self_int(2, 2, None)
                .repeat_interleave_self_int(2, 3, None)
                / 4.0
        } else {
            t.shallow_clone()
        };
        let d = (&t - &b[name]).abs().max().double_value(&[]);
        assert!(d < 1e-6, "{name} moved by {d}");
    }
    for (m, says) in [
        (
            "0.75",
            "--m-per-px 0.75: the tiny preset's 2 m/px must be a whole multiple of it",
        ),
        (
            "4",
            "--m-per-px 4: the tiny preset's 2 m/px must be a whole multiple of it",
        ),
    ] {
        let bad = tune(&tmp.path().join(format!("m{m}")), &["--m-per-px", m]);
        common::assert_refused(&bad, &[says]);
    }
    // A resumed run keeps its resolution.
    let other = tune(&fine, &["--resume", "--m-per-px", "2"]);
    common::assert_refused(
        &other,
        &["--m-per-px 2: the run in", "draws its rasters at 1 m/px"],
    );
}
