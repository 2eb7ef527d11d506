//! `flowsim collect` end to end with real SUMO and the learned dynamics: an uninterrupted
//! collection, and one killed with kill -9 (coordinator and workers) part-way and restarted, give
//! the same episodes; no episode is duplicated, every shard reads back, pyarrow reads the shards,
//! and `dataset stats` writes its table and plots.
use crate::common;

use common::root;
use std::collections::BTreeSet;
use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::{Command, Stdio};

use flowsim::dataset::collect::scan;
use flowsim::dataset::manifest::Manifest;
use flowsim::dataset::shard;
use flowsim::sim::OutcomeKind;

const EPISODES: &str = "4";

pub(crate) fn collect_cmd(out: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_flowsim"));
    c.args([
        "collect",
        "--episodes",
        EPISODES,
        "--jobs",
        "2",
        "--category",
        "street",
        "--shard-episodes",
        "1",
        "--seed",
        "7",
        "--out",
    ])
    .arg(out)
    .current_dir(root());
    c
}

pub(crate) fn episodes_of(m: &Manifest) -> Vec<(u64, u64, String)> {
    m.episodes
        .iter()
        .map(|(e, _)| (e.info.attempt, e.frames, e.info.scenario.clone()))
        .collect()
}

#[test]
fn collection_killed_with_sigkill_resumes_to_the_same_dataset() {
    let tmp = tempfile::tempdir().expect("ok");
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));

    let status = collect_cmd(&a).stderr(Stdio::null()).status().expect("ok");
    assert!(status.success());
    let ma = Manifest::load(&a).expect("ok");
    assert_eq!(ma.episodes.len(), 4);

    // Kill the whole process group (coordinator and workers) once a shard is on disk.
    let mut child = collect_cmd(&b)
        .stderr(Stdio::null())
        .process_group(0)
        .spawn()
        .expect("ok");
    let started = std::time::Instant::now();
    loop {
        let n = std::fs::read_dir(b.join("shards"))
            .map(|d| {
                d.filter_map(|e| e.ok())
                    .filter(|e| e.path().extension().is_some_and(|x| x == "parquet"))
                    .count()
            })
            .unwrap_or(0);
        if n >= 1 || started.elapsed().as_secs() > 120 {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let pgid = child.id();
    Command::new("kill")
        .args(["-9", "--", &format!("-{pgid}")])
        .status()
        .expect("ok");
    let _ = child.wait();
    assert!(
        !b.join("manifest.json").exists(),
        "killed before it finished"
    );
    let partial = scan(&b).expect("ok");
    assert!(!partial.is_empty());

    let status = collect_cmd(&b).stderr(Stdio::null()).status().expect("ok");
    assert!(status.success());
    let mb = Manifest::load(&b).expect("ok");
    assert!(
        !b.join(".scratch").exists(),
        "the workers' scratch goes with them"
    );
    assert_eq!(
        episodes_of(&mb),
        episodes_of(&ma),
        "same episodes whether interrupted or not"
    );
    assert_eq!(mb.curation.kept, ma.curation.kept);

    // Every shard reads whole; each episode appears once; the shards hold exactly the manifest's.
    let mut seen = BTreeSet::new();
    let mut frames = 0;
    for e in std::fs::read_dir(b.join("shards")).expect("ok") {
        let p = e.expect("ok").path();
        assert_eq!(
            p.extension().and_then(|x| x.to_str()),
            Some("parquet"),
            "no temporary left: {}",
            p.display()
        );
        for ep in shard::read_episodes(&p).expect("ok") {
            assert!(
                seen.insert(ep.info.attempt),
                "episode {} twice",
                ep.info.attempt
            );
            assert!(
                ep.frames
                    .iter()
                    .enumerate()
                    .all(|(i, f)| f.step as usize == i),
                "frames in step order"
            );
            // The achieved acceleration is the speed change to the next frame; the car's
            // resistances and lags make it differ from the command.
            for w in ep.frames.windows(2) {
                let achieved =
                    (w[1].ego.speed_mps - w[0].ego.speed_mps) / flowsim::protocol::DT_SECS;
                assert!(
                    (w[0].achieved_accel_mps2 - achieved).abs() < 1e-4,
                    "{} vs {achieved}",
                    w[0].achieved_accel_mps2
                );
            }
            assert!(
                ep.frames
                    .iter()
                    .any(|f| (f.achieved_accel_mps2 - f.action.accel_mps2).abs() > 0.01),
                "achieved is not a copy of the command"
            );
            frames += ep.frames.len() as u64;
        }
    }
    assert_eq!(
        seen,
        mb.episodes.iter().map(|(e, _)| e.info.attempt).collect()
    );
    assert_eq!(frames, mb.frames);

    // pyarrow reads the shards.
    let py = root().join(".venv/bin/python");
    let out = Command::new(py)
        .args(["-c", "import sys, pyarrow.dataset as ds; t = ds.dataset(sys.argv[1], format='parquet').to_table(); print(t.num_rows, len(set(t.column('episode').to_pylist())), t.column('agents').type)"])
        .arg(b.join("shards"))
        .output()
        .expect("ok");
    common::assert_success(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.starts_with(&format!("{frames} 4 list<item: struct<id: string")),
        "{text}"
    );

    // dataset stats: the table and three plots.
    let plots = tmp.path().join("plots");
    let out = Command::new(env!("CARGO_BIN_EXE_flowsim"))
        .args(["dataset", "stats", "--json", "--plots"])
        .arg(&plots)
        .arg(&b)
        .current_dir(root())
        .output()
        .expect("ok");
    common::assert_success(&out);
    let stats: serde_json::Value = serde_json::from_slice(&out.stdout).expect("ok");
    assert_eq!(stats["collected"]["frames"].as_u64(), Some(frames));
    assert!(
        stats["collected"]["speed_mps"]["mean"]
            .as_f64()
            .expect("ok")
            > 1.0
    );
    for key in [
        "accel_mps2",
        "achieved_accel_mps2",
        "kappa_per_m",
        "abs_kappa_per_m",
    ] {
        assert!(stats["curated"][key]["mean"].is_f64(), "{key}: {stats}");
    }
    assert!(stats["collected"]["stopped_pct_by_category"]["street"].is_f64());
    for f in ["accel.png", "curvature.png", "speed.png"] {
        assert!(
            std::fs::metadata(plots.join(f)).expect("ok").len() > 1000,
            "{f}"
        );
    }
}

#[test]
fn stats_on_a_folder_without_a_manifest_is_a_clear_error() {
    let tmp = tempfile::tempdir().expect("ok");
    let out = Command::new(env!("CARGO_BIN_EXE_flowsim"))
        .args(["dataset", "stats"])
        .arg(tmp.path())
        .current_dir(root())
        .output()
        .expect("ok");
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("manifest.json") && err.lines().count() <= 2,
        "{err}"
    );
}

#[test]
fn shard_round_trip_keeps_every_field() {
    use flowsim::dataset::{Episode, EpisodeInfo, Frame};
    use flowsim::traffic::{Agent, AgentClass, LightState};
    use flowsim::vehicle::{Control, EgoState};
    let frame = |i: u32| Frame {
        step: i,
        time_secs: 10.0 + i as f64 * 0.05,
        ego: EgoState {
            x_m: 1.0 + i as f64,
            y_m: 2.0,
            heading_rad: 0.3,
            speed_mps: 5.0,
        },
        progress_m: i as f64,
        agents: (0..i)
            .map(|k| Agent {
                id: format!("v{k}"),
                class: AgentClass::Bicycle,
                center: flowsim::geom::v2(k as f64, 1.0),
                heading_rad: 0.1,
                speed_mps: 3.0,
                length_m: 1.8,
                width_m: 0.6,
                z_m: 0.0,
            })
            .collect(),
        lights: vec![LightState {
            tl_id: "tl1".into(),
            state: "GgrR".into(),
        }],
        action: Control {
            accel_mps2: 0.5,
            kappa_per_m: -0.015625,
        },
        // Exact in the f32 column.
        executed: Control {
            accel_mps2: 0.75,
            kappa_per_m: 0.03125,
        },
        achieved_accel_mps2: 0.25 - i as f64 * 0.125,
    };
    let ep = |attempt: u64| Episode {
        info: EpisodeInfo {
            attempt,
            scenario: "s".into(),
            category: flowsim::scenario::Category::Street,
            route: "r01".into(),
            route_edges: vec!["e1".into()],
            route_lanes: vec!["e1_0".into()],
            traffic_seed: 9,
            spawn_time_secs: 5.5,
            initial_speed_mps: 1.5,
            obstacle: Some(flowsim::scenario::StaticObstacleSpec {
                lane: "e1_1".into(),
                pos_m: 42.5,
                placement: flowsim::scenario::ObstaclePlacement::Lane,
            }),
        },
        frames: (0..3).map(frame).collect(),
    };
    let tmp = tempfile::tempdir().expect("ok");
    let p = tmp.path().join("x.parquet");
    let attempts = vec![
        shard::Attempt {
            attempt: 3,
            scenario: "s".into(),
            outcome: OutcomeKind::Success,
            frames: 3,
            takeovers: None,
        },
        shard::Attempt {
            attempt: 5,
            scenario: "s".into(),
            outcome: OutcomeKind::Timeout,
            frames: 0,
            // A supervised attempt's takeovers ride in the footer too.
            takeovers: Some(flowsim::planner::supervise::TakeoverTally {
                began: [(flowsim::planner::supervise::TakeoverReason::Stands, 2)].into(),
                expert_steps: 40,
                steps: 300,
            }),
        },
    ];
    shard::write(&p, &[ep(3)], &attempts).expect("ok");
    assert_eq!(shard::read_episodes(&p).expect("ok"), vec![ep(3)]);
    assert_eq!(shard::footer(&p).expect("ok").attempts, attempts);
    // A truncated shard is refused with its path.
    let bytes = std::fs::read(&p).expect("ok");
    std::fs::write(&p, &bytes[..bytes.len() / 2]).expect("ok");
    let e = shard::footer(&p).expect_err("refused").to_string();
    assert!(e.contains("x.parquet"), "{e}");
}

#[test]
fn a_collection_by_frames_fills_its_budget_in_the_asked_mix() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("f");
    let run = |extra: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_flowsim"))
            .args(["collect", "--jobs", "2", "--seed", "3", "--out"])
            .arg(&out)
            .args(extra)
            .current_dir(root())
            .output()
            .expect("flowsim collect")
    };
    // Bad input: nothing on disk changes.
    let zero = run(&["--frames", "0"]);
    assert!(!zero.status.success());
    assert!(String::from_utf8_lossy(&zero.stderr).contains("--frames 0"));
    let unmet = run(&[
        "--frames",
        "3000",
        "--category",
        "street",
        "--roundabout-share",
        "0.5",
    ]);
    assert!(!unmet.status.success());
    let err = String::from_utf8_lossy(&unmet.stderr);
    assert!(
        err.contains("roundabout share of 0.5 cannot be met"),
        "{err}"
    );
    assert!(
        !out.join("collect.json").exists(),
        "refused before writing anything"
    );

    let ok = run(&[
        "--frames",
        "3000",
        "--category",
        "street,roundabout",
        "--roundabout-share",
        "0.4",
    ]);
    common::assert_success(&ok);
    let m = Manifest::load(&out).expect("manifest");
    let kept: BTreeSet<u64> = m.curation.kept.iter().copied().collect();
    let (mut urban, mut round) = (0u64, 0u64);
    for (e, _) in m
        .episodes
        .iter()
        .filter(|(e, _)| kept.contains(&e.info.attempt))
    {
        if e.info.category == flowsim::scenario::Category::Roundabout {
            round += e.frames;
        } else {
            urban += e.frames;
        }
    }
    assert!(
        urban >= 1800 && round >= 1200,
        "urban {urban}, roundabout {round}"
    );
    assert_eq!(urban + round, m.curation.kept_frames);
    assert!(
        m.curation.rule.contains("1800 urban, 1200 roundabout"),
        "{}",
        m.curation.rule
    );
}

#[test]
fn some_collection_draws_stand_an_obstacle_in_a_lane_beside_the_egos() {
    let (s, _) = flowsim::scenario::Scenario::resolve("parma_crossroad_02").expect("scenario");
    let ls = flowsim::sim::runner::LoadedScenario::load(&root(), s).expect("load");
    let scenarios = [ls.scenario.clone()];
    let (mut eligible, mut with) = (0, 0);
    for k in 0..400 {
        let d = flowsim::dataset::collect::draw(7, k, &scenarios);
        let route = ls.route(&d.ic.route).expect("route");
        let multi_lane = route.edges.iter().any(|e| {
            let e = ls.map.edge_by_name(e).expect("edge");
            ls.map.edge(e).lanes.len() >= 2
        });
        eligible += usize::from(multi_lane);
        let Some(o) = d.obstacle(&ls) else { continue };
        with += 1;
        let lane = ls.map.lane_by_name(&o.lane).expect("a lane of the net");
        assert!(!route.lanes.lanes.contains(&lane), "attempt {k}: {o:?}");
        assert!(
            route
                .edges
                .contains(&ls.map.edge(ls.map.lane(lane).edge).sumo_id)
        );
        assert_eq!(d.obstacle(&ls), Some(o), "the draw is repeatable");
    }
    let share = with as f64 / eligible as f64;
    assert!(
        eligible > 100 && (0.2..0.5).contains(&share),
        "{with} obstacles in {eligible} draws on multi-lane routes"
    );
}
