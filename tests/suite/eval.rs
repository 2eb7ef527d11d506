//! `flowsim eval` through real SUMO: a shard run twice gives the same JSONL bytes, a rerun
//! resumes, and bad settings are refused before any episode runs.
use crate::common::{self, root};

use std::path::Path;
use std::process::Command;

fn eval(out: &Path, extra: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_flowsim"))
        .args(["eval", "--split", "id", "--category", "street", "--out"])
        .arg(out)
        .args(extra)
        .current_dir(root())
        .output()
        .expect("flowsim eval")
}

#[test]
fn a_shard_run_twice_gives_byte_identical_jsonl_and_a_rerun_resumes() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    let args = ["--driver", "expert", "--shard", "1/40", "--jobs", "2"];
    for dir in [&a, &b] {
        let o = eval(dir, &args);
        common::assert_success(&o);
    }
    let jsonl = |d: &Path| std::fs::read(d.join("episodes.jsonl")).expect("episodes.jsonl");
    assert_eq!(jsonl(&a), jsonl(&b));
    assert!(
        !a.join(".scratch").exists(),
        "the workers' scratch goes with them"
    );
    let lines = String::from_utf8(jsonl(&a)).expect("utf-8");
    assert_eq!(lines.lines().count(), 2, "80 street episodes, every 40th");
    // A rerun finds every record and runs nothing; the same settings are required.
    let before = std::fs::metadata(a.join("episodes/expert"))
        .and_then(|m| m.modified())
        .expect("mtime");
    let o = eval(&a, &args);
    assert!(o.status.success());
    assert_eq!(jsonl(&a), jsonl(&b));
    assert_eq!(
        std::fs::metadata(a.join("episodes/expert"))
            .and_then(|m| m.modified())
            .expect("mtime"),
        before
    );
    let other = eval(&a, &["--driver", "expert", "--shard", "2/40"]);
    assert!(!other.status.success(), "other settings in the same folder");
}

#[test]
fn bad_settings_are_refused_in_one_line_before_any_episode() {
    let tmp = tempfile::tempdir().expect("tempdir");
    for (extra, needle) in [
        (vec!["--driver", "expert", "--shard", "3/2"], "3/2"),
        (
            vec!["--driver", "model", "--solver", "heun", "--nfe", "3"],
            "--nfe 3",
        ),
        (
            vec!["--driver", "model", "--model", "/nonexistent/model"],
            "/nonexistent/model",
        ),
        (
            vec!["--driver", "expert", "--latency-ms", "auto"],
            "--latency-ms auto needs --driver model",
        ),
        (vec!["--driver", "expert", "--latency-ms", "-5"], "\"-5\""),
        (
            vec!["--planner-server", "--server-wait-ms", "-1"],
            "--server-wait-ms -1",
        ),
        (
            vec!["--driver", "expert", "--planner-server"],
            "--planner-server",
        ),
        (
            vec!["--driver", "expert", "--sample", "81"],
            "--sample 81: the selection holds only 80 initial conditions",
        ),
        (vec!["--driver", "expert", "--sample", "0"], "--sample 0"),
        (
            vec!["--driver", "model", "--latency-ms", "1e12"],
            "--latency-ms 1e12: at least the plan's horizon (3200 ms)",
        ),
        (
            vec!["--driver", "expert", "--sample", "all"],
            "--sample all",
        ),
    ] {
        let out = tmp.path().join("x");
        let o = eval(&out, &extra);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{extra:?}");
        assert!(err.contains(needle), "{extra:?}: {err}");
        // clap adds its "--help" hint after the one line of cause.
        let cause: Vec<&str> = err
            .lines()
            .filter(|l| !l.trim().is_empty() && !l.starts_with("For more information"))
            .collect();
        assert_eq!(cause.len(), 1, "{extra:?}: {err}");
        assert!(!out.join("episodes").exists(), "{extra:?} ran episodes");
    }
}

/// `--sample`: the stratified sample's items run, the same for every configuration, and a
/// report restricted to the same sample of a larger evaluation holds the same records.
#[test]
fn a_sample_runs_its_stratified_items_and_a_report_restricts_to_them() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let only = [
        "--scenario",
        "parma_street_01,parma_street_03",
        "--driver",
        "expert",
    ];
    let sampled = tmp.path().join("sampled");
    let o = eval(
        &sampled,
        &[&only[..], &["--sample", "2", "--jobs", "2"]].concat(),
    );
    common::assert_success(&o);
    let text = std::fs::read_to_string(sampled.join("episodes.jsonl")).expect("jsonl");
    let ran: Vec<(String, usize)> = text
        .lines()
        .map(|l| {
            let r: flowsim::eval::EpisodeRecord = serde_json::from_str(l).expect("record");
            (r.scenario, r.init)
        })
        .collect();
    // One of each street, at different init indices.
    let scenarios: Vec<flowsim::scenario::Scenario> = ["parma_street_01", "parma_street_03"]
        .iter()
        .map(|n| flowsim::scenario::Scenario::resolve(n).expect("scenario").0)
        .collect();
    let want: Vec<(String, usize)> = flowsim::eval::sample::stratified(&scenarios, 2)
        .expect("sample")
        .into_iter()
        .collect();
    assert_eq!(ran, want);
    assert_ne!(ran[0].0, ran[1].0);
    assert_ne!(ran[0].1, ran[1].1);
    // The report of a 1-in-5 shard, restricted to the sample, holds what the shard and the
    // sample share, with the same metrics.
    let shard = tmp.path().join("shard");
    let o = eval(
        &shard,
        &[&only[..], &["--shard", "0/5", "--jobs", "2"]].concat(),
    );
    common::assert_success(&o);
    let input = |d: &Path| flowsim::report::Input {
        name: None,
        dir: d.to_owned(),
    };
    let restricted =
        flowsim::report::read_inputs(&[input(&shard)], Some((&root(), 2))).expect("report");
    let shard_items: Vec<(String, usize)> = std::fs::read_to_string(shard.join("episodes.jsonl"))
        .expect("jsonl")
        .lines()
        .map(|l| {
            let r: flowsim::eval::EpisodeRecord = serde_json::from_str(l).expect("record");
            (r.scenario, r.init)
        })
        .collect();
    let shared = want.iter().filter(|w| shard_items.contains(w)).count();
    assert_eq!(restricted.episodes, shared);
    // Named, the two folders pair on what they share: the expert against itself, no difference.
    let named = |n: &str, d: &Path| flowsim::report::Input {
        name: Some(n.to_owned()),
        dir: d.to_owned(),
    };
    let both = flowsim::report::read_inputs(&[named("a", &sampled), named("b", &shard)], None)
        .expect("report");
    let all = both
        .paired
        .iter()
        .find(|p| p.split == "all")
        .expect("a paired row");
    assert_eq!(
        (all.reference.as_str(), all.candidate.as_str()),
        ("a-expert", "b-expert")
    );
    assert_eq!(all.episodes as usize, shared);
    assert!(all.differences.values().all(|d| d.diff == 0.0));
    assert!(both.markdown().contains("## Paired differences"));
}

#[test]
fn an_episodes_trace_recomputes_its_metrics() {
    use arrow_array::cast::AsArray;
    use arrow_array::types::Float32Type;
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("e");
    let o = eval(
        &out,
        &["--driver", "expert", "--shard", "7/40", "--jobs", "1"],
    );
    common::assert_success(&o);
    let text = std::fs::read_to_string(out.join("episodes.jsonl")).expect("jsonl");
    for line in text.lines() {
        let rec: flowsim::eval::EpisodeRecord = serde_json::from_str(line).expect("record");
        let item = flowsim::eval::Item {
            config: rec.config.clone(),
            scenario: rec.scenario.clone(),
            init: rec.init,
        };
        let file = std::fs::File::open(item.trace_path(&out)).expect("trace");
        let reader = parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(file)
            .expect("parquet")
            .build()
            .expect("reader");
        let (mut accel, mut off) = (Vec::new(), false);
        for b in reader {
            let b = b.expect("batch");
            let a = b
                .column_by_name("accel_mps2")
                .expect("accel")
                .as_primitive::<Float32Type>();
            accel.extend(a.values().iter().map(|v| f64::from(*v)));
            off |= b
                .column_by_name("off_drivable")
                .expect("off")
                .as_boolean()
                .true_count()
                > 0;
        }
        assert_eq!(accel.len() as u64, rec.metrics.steps);
        let jerk: Vec<f64> = accel
            .windows(2)
            .map(|w| (w[1] - w[0]).abs() * 20.0)
            .collect();
        let mean = jerk.iter().sum::<f64>() / jerk.len() as f64;
        let want = rec.metrics.j_exec.mean().expect("j_exec");
        assert!(
            (mean - want).abs() < 1e-3 * want.max(1.0),
            "{mean} vs {want}"
        );
        assert_eq!(off, !rec.metrics.dac_ok);
    }
}

#[test]
fn a_report_over_two_shards_equals_the_unsharded_run() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let only = [
        "--scenario",
        "parma_street_01,parma_street_03",
        "--driver",
        "expert",
    ];
    let whole = tmp.path().join("whole");
    let o = eval(&whole, &[&only[..], &["--jobs", "2"]].concat());
    common::assert_success(&o);
    let mut shards = Vec::new();
    for i in 0..2 {
        let d = tmp.path().join(format!("shard{i}"));
        let shard = format!("{i}/2");
        let o = eval(
            &d,
            &[&only[..], &["--shard", &shard, "--jobs", "1"]].concat(),
        );
        common::assert_success(&o);
        shards.push(d);
    }
    let merged = flowsim::report::read(&shards).expect("report");
    let unsharded = flowsim::report::read(std::slice::from_ref(&whole)).expect("report");
    assert_eq!(merged.episodes, 20);
    assert_eq!(merged.summary, unsharded.summary);
    assert_eq!(merged.markdown(), unsharded.markdown());
    assert!(merged.markdown().contains("paper NFE=10 ID"));
    // Nothing to report, and one configuration under two settings, are refused.
    let empty = tmp.path().join("empty");
    std::fs::create_dir_all(&empty).expect("mkdir");
    assert!(flowsim::report::read(std::slice::from_ref(&empty)).is_err());
    let other = tmp.path().join("other");
    let o = eval(
        &other,
        &[
            "--scenario",
            "parma_street_05",
            "--driver",
            "expert",
            "--shard",
            "0/10",
        ],
    );
    assert!(o.status.success());
    let e = flowsim::report::read(&[whole, other])
        .expect_err("same configuration, other settings")
        .to_string();
    assert!(e.contains("different settings"), "{e}");
}

/// A latency sweep: one configuration per latency, named by it; a late planner drives
/// differently from an instant one, and the report plots CR and DAC against the latency.
#[test]
fn a_latency_sweep_runs_one_configuration_per_latency_and_plots_them() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("lat");
    let o = eval(
        &out,
        &[
            "--driver",
            "expert",
            "--shard",
            "1/40",
            "--latency-ms",
            "0,200",
            "--jobs",
            "2",
        ],
    );
    common::assert_success(&o);
    let jsonl = std::fs::read_to_string(out.join("episodes.jsonl")).expect("episodes.jsonl");
    let recs: Vec<serde_json::Value> = jsonl
        .lines()
        .map(|l| serde_json::from_str(l).expect("json"))
        .collect();
    assert_eq!(recs.len(), 4, "2 episodes x 2 latencies");
    let sha = |lat: u64, init: u64| {
        recs.iter()
            .find(|r| r["config"]["latency_us"] == lat && r["init"] == init)
            .map(|r| r["trace_sha256"].clone())
            .expect("record")
    };
    let init = recs[0]["init"].as_u64().expect("init");
    assert_ne!(
        sha(0, init),
        sha(200_000, init),
        "the late expert drives differently"
    );
    assert!(out.join("episodes/expert-lat200ms").is_dir());
    let r = Command::new(env!("CARGO_BIN_EXE_flowsim"))
        .args(["report"])
        .arg(&out)
        .arg("--out")
        .arg(&out)
        .current_dir(root())
        .output()
        .expect("report");
    common::assert_success(&r);
    assert!(out.join("cr_dac_vs_latency.png").is_file());
}

/// `--planner-server`: one server in the coordinator plans for both workers, in batches, and
/// the episodes are the bytes the workers write when each plans for itself.
#[test]
fn the_planner_server_leaves_every_episode_as_it_is() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let (a, b) = (tmp.path().join("alone"), tmp.path().join("served"));
    let args = [
        "--driver", "model", "--nfe", "1", "--shard", "3/40", "--jobs", "2",
    ];
    let o = eval(&a, &args);
    common::assert_success(&o);
    let mut served = args.to_vec();
    served.push("--planner-server");
    let o = eval(&b, &served);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("the planner server planned") && err.contains("for 2 worker(s)"),
        "{err}"
    );
    let jsonl = |d: &Path| std::fs::read(d.join("episodes.jsonl")).expect("episodes.jsonl");
    assert_eq!(jsonl(&a), jsonl(&b));
    assert_eq!(
        String::from_utf8(jsonl(&a)).expect("utf-8").lines().count(),
        2
    );
}
