//! A crash inside SUMO kills its process. `eval` records that one episode as a crash with a
//! bundle that replays it in plain SUMO, starts a fresh worker for the rest, exits non-zero, and
//! a rerun plays the crashed episode again; `collect` counts a crashed attempt as a failed one;
//! `run` says where it happened. The crash is raised
//! inside simulationStep by a test-only variable (`FLOWSIM_TEST_SIGSEGV`), and the Kingsway
//! fixture, where SUMO itself crashed, runs to an outcome.
use crate::common::{self, root};

use std::path::Path;
use std::process::Command;

use flowsim::traffic::crash::TEST_CRASH_ENV;

fn seed_of(scenario: &str, init: usize) -> u64 {
    flowsim::scenario::Scenario::resolve(scenario)
        .expect("scenario")
        .0
        .initial_conditions[init]
        .seed
}

fn records(out: &Path) -> Vec<flowsim::eval::EpisodeRecord> {
    std::fs::read_to_string(out.join("episodes.jsonl"))
        .expect("episodes.jsonl")
        .lines()
        .map(|l| serde_json::from_str(l).expect("record"))
        .collect()
}

#[test]
fn a_worker_that_dies_inside_sumo_costs_one_episode_and_a_rerun_plays_it() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("e");
    let crash = format!("parma_street_01:{}:100", seed_of("parma_street_01", 0));
    let eval = |with_crash: bool| {
        let mut c = common::street_eval(&out, "1");
        if with_crash {
            c.env(TEST_CRASH_ENV, &crash);
        }
        c.output().expect("flowsim eval")
    };
    // Inits 0 and 5 in one worker: init 0 dies at step 100, a fresh worker runs init 5.
    let o = eval(true);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{err}");
    assert!(
        err.contains("1 of 2 episodes did not finish (1 crashed")
            && err.contains("SUMO crashed (SIGSEGV) at step 100, sim time")
            && err.contains("in simulationStep"),
        "{err}"
    );
    let recs = records(&out);
    assert_eq!(recs.len(), 2);
    assert_eq!(recs[0].init, 0);
    assert_eq!(recs[0].metrics.outcome, flowsim::sim::OutcomeKind::Crash);
    assert_eq!(recs[1].init, 5);
    assert_eq!(recs[1].metrics.outcome, flowsim::sim::OutcomeKind::Success);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary"))
            .expect("json");
    assert_eq!(summary["expert"]["all"]["crash"].as_f64(), Some(0.5));
    // The bundle: the net and the demand beside the script of every call up to the crash.
    let bundle = out.join("crashes/expert/parma_street_01-init0");
    for f in [
        "replay.py",
        "parma_street_01.net.xml",
        "parma_street_01.rou.xml",
    ] {
        assert!(bundle.join(f).is_file(), "{f} missing from the bundle");
    }
    let replay = std::fs::read_to_string(bundle.join("replay.py")).expect("replay.py");
    assert!(replay.contains("ls.start(['sumo', '--net-file', 'parma_street_01.net.xml'"));
    assert!(
        replay
            .trim_end()
            .ends_with("ls.simulationStep()  # step 100, t 4.95 s")
    );
    // A rerun plays the crashed episode again, and only it.
    let kept = std::fs::metadata(out.join("episodes/expert/parma_street_01-init5.json"))
        .and_then(|m| m.modified())
        .expect("mtime");
    let o = eval(false);
    common::assert_success(&o);
    let recs = records(&out);
    assert!(
        recs.iter()
            .all(|r| r.metrics.outcome == flowsim::sim::OutcomeKind::Success)
    );
    assert_eq!(
        std::fs::metadata(out.join("episodes/expert/parma_street_01-init5.json"))
            .and_then(|m| m.modified())
            .expect("mtime"),
        kept
    );
}

/// collect: the crashed attempt is a failed attempt of the dataset, with its bundle; the worker's
/// successor runs the rest, the collection exits non-zero, and a rerun plays the crash again,
/// which gives the dataset of a collection that never crashed.
#[test]
fn a_crashed_collection_attempt_is_a_failed_attempt_and_a_rerun_plays_it() {
    use flowsim::dataset::manifest::{Manifest, Settings};
    let tmp = tempfile::tempdir().expect("tempdir");
    let (crashed, clean) = (tmp.path().join("crashed"), tmp.path().join("clean"));
    let settings = Settings {
        split: flowsim::scenario::Split::Id,
        categories: vec![flowsim::scenario::Category::Street],
        seed: 7,
        vehicle: flowsim::vehicle::VehicleKind::Learned,
        dynamics: root().join("models/dynamics"),
        shard_episodes: 1,
        exploration: None,
        supervision: None,
        build: flowsim::runtime::BUILD.to_owned(),
    };
    let scenarios = settings.scenarios(&root()).expect("scenarios");
    let d = flowsim::dataset::collect::draw(7, 1, &scenarios);
    let scenario = &scenarios[d.scenario].name;
    let o = crate::collect::collect_cmd(&crashed)
        .env(TEST_CRASH_ENV, format!("{scenario}:{}:60", d.ic.seed))
        .output()
        .expect("flowsim collect");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{err}");
    assert!(
        err.contains("SUMO crashed in 1 attempts of this collection")
            && err.contains(&format!(
                "attempt 1 ({scenario}): SUMO crashed (SIGSEGV) at step 60"
            )),
        "{err}"
    );
    let m = Manifest::load(&crashed).expect("manifest");
    assert_eq!(m.episodes.len(), 4);
    assert_eq!(m.outcomes.get(&flowsim::sim::OutcomeKind::Crash), Some(&1));
    assert!(m.episodes.iter().all(|(e, _)| e.info.attempt != 1));
    let bundle = crashed.join(format!("crashes/attempt-00000001-{scenario}"));
    assert!(bundle.join("replay.py").is_file());
    let o = crate::collect::collect_cmd(&crashed)
        .output()
        .expect("rerun");
    common::assert_success(&o);
    let o = crate::collect::collect_cmd(&clean).output().expect("clean");
    common::assert_success(&o);
    let (a, b) = (
        Manifest::load(&crashed).expect("manifest"),
        Manifest::load(&clean).expect("manifest"),
    );
    assert_eq!(
        crate::collect::episodes_of(&a),
        crate::collect::episodes_of(&b)
    );
    assert_eq!(a.outcomes, b.outcomes);
}

#[test]
fn run_says_where_sumo_crashed_and_leaves_a_bundle() {
    let seed = seed_of("parma_street_01", 0);
    let o = Command::new(env!("CARGO_BIN_EXE_flowsim"))
        .args([
            "run",
            "--scenario",
            "parma_street_01",
            "--init",
            "0",
            "--no-rerun",
        ])
        .env(TEST_CRASH_ENV, format!("parma_street_01:{seed}:50"))
        .current_dir(root())
        .output()
        .expect("flowsim run");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    let lines: Vec<&str> = err.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 1, "{err}");
    let bundle = root().join(format!("runs/crashes/parma_street_01-init0-seed{seed}"));
    assert!(
        lines[0].contains(&format!(
            "parma_street_01 init 0 seed {seed}: SUMO crashed (SIGSEGV) at step 50"
        )) && lines[0].contains(&bundle.display().to_string()),
        "{err}"
    );
    assert!(bundle.join("replay.py").is_file());
    std::fs::remove_dir_all(&bundle).expect("remove the bundle");
}
