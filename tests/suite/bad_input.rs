//! Bad input gets a one-line error naming the file and the field, and a non-zero exit.
use crate::common;

use common::root;
use std::process::Command;

use flowsim::map::Map;
use flowsim::osm::OsmData;
use flowsim::scenario::Scenario;

fn flowsim(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_flowsim"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("run flowsim");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `flowsim run --scenario` on `text` saved as `file` in a temporary folder, at `init`.
fn run_scenario_text(file: &str, text: &str, init: &str) -> (i32, String) {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join(file);
    std::fs::write(&path, text).expect("write");
    flowsim(&[
        "run",
        "--scenario",
        path.to_str().expect("utf-8"),
        "--init",
        init,
        "--no-rerun",
    ])
}

fn scenario_text() -> String {
    std::fs::read_to_string(root().join("scenarios/parma_roundabout_03.toml")).expect("scenario")
}

#[test]
fn scenario_with_unknown_key_or_missing_field_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("parma_roundabout_03.toml");
    std::fs::write(&path, format!("colour = \"red\"\n{}", scenario_text())).expect("write");
    let err = Scenario::load(&path).expect_err("unknown key").to_string();
    assert!(
        err.contains("parma_roundabout_03.toml") && err.contains("colour") && !err.contains('\n'),
        "{err}"
    );
    let text = scenario_text();
    let line = text
        .lines()
        .find(|l| l.starts_with("max_duration_secs = "))
        .expect("the field in the scenario");
    std::fs::write(&path, text.replace(&format!("{line}\n"), "")).expect("write");
    let err = Scenario::load(&path)
        .expect_err("missing field")
        .to_string();
    assert!(
        err.contains("parma_roundabout_03.toml")
            && err.contains("missing field `max_duration_secs`")
            && !err.contains('\n'),
        "{err}"
    );
    let mut ics = scenario_text();
    let cut = ics.rfind("[[initial_conditions]]").expect("ic");
    ics.truncate(cut);
    std::fs::write(&path, ics).expect("write");
    let err = Scenario::load(&path)
        .expect_err("9 initial conditions")
        .to_string();
    assert!(
        err.contains("initial_conditions") && err.contains("exactly 10"),
        "{err}"
    );
}

#[test]
fn scenario_names_cannot_escape_the_folder() {
    assert!(Scenario::resolve("../etc/passwd").is_err());
    assert!(Scenario::resolve("Parma").is_err());
    let (code, err) = flowsim(&["map", "info", "--scenario", "no_such_scenario"]);
    assert_ne!(code, 0);
    assert!(
        err.contains("no_such_scenario") && err.trim().lines().count() == 1,
        "{err}"
    );
}

#[test]
fn bbox_outside_the_extract_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("parma_roundabout_03.toml");
    let text = scenario_text();
    let start = text.find("bbox = [").expect("bbox");
    let end = start + text[start..].find(']').expect("]") + 1;
    std::fs::write(
        &path,
        format!(
            "{}bbox = [11.0, 45.0, 11.01, 45.01]{}",
            &text[..start],
            &text[end..]
        ),
    )
    .expect("write");
    let s = Scenario::load(&path).expect("valid toml");
    let osm_path = root().join("osm/parma.osm");
    let data = OsmData::read_roads(&osm_path).expect("osm");
    let err = data
        .crop_roads(&s.bbox, &osm_path)
        .expect_err("outside")
        .to_string();
    assert!(
        err.contains("parma.osm") && err.contains("outside"),
        "{err}"
    );
}

#[test]
fn a_file_that_is_not_sumo_xml_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("bogus.net.xml");
    std::fs::write(&path, "<osm version=\"0.6\"></osm>").expect("write");
    let err = Map::load(&path).expect_err("not a net").to_string();
    assert!(
        err.contains("bogus.net.xml") && err.contains("not a SUMO network"),
        "{err}"
    );
    std::fs::write(&path, "this is not xml <<<").expect("write");
    assert!(Map::load(&path).is_err());
}

/// A net cut short (no `</net>`) is refused by flowsim's parser, naming the file; SUMO, handed
/// the same file, refuses to start, and its own reason and the file reach the user.
#[test]
fn a_net_cut_short_is_refused_by_the_parser_and_by_sumo_with_its_reason() {
    let dir = tempfile::tempdir().expect("tempdir");
    let whole = std::fs::read_to_string(root().join("sumo_nets/parma_street_01.net.xml"))
        .expect("a shipped net");
    let cut = &whole[..whole.rfind("</net>").expect("closing element")];
    let path = dir.path().join("cut.net.xml");
    std::fs::write(&path, cut).expect("write");
    let err = Map::load(&path).expect_err("cut short").to_string();
    assert!(
        err.contains("cut.net.xml") && err.contains("without </net>") && err.lines().count() == 1,
        "{err}"
    );
    // Without its edges: a part is missing.
    let (head, _) = whole.split_once("<edge ").expect("edges");
    let junctions_only = format!("{head}</net>\n");
    std::fs::write(&path, junctions_only).expect("write");
    let err = Map::load(&path).expect_err("no edges").to_string();
    assert!(err.contains("a net needs edges and junctions"), "{err}");

    std::fs::write(&path, cut).expect("write");
    let rt = flowsim::runtime::Runtime::discover().expect("venv");
    let mut config = flowsim::traffic::SumoConfig::new(&path, 1);
    config.message_log = Some(dir.path().join("sumo.log"));
    let Err(err) = flowsim::traffic::Sumo::start(&rt, &config) else {
        panic!("SUMO started on a net cut short");
    };
    let err = err.to_string();
    assert!(
        err.contains(&path.display().to_string()) && err.contains("SUMO said: Error:"),
        "{err}"
    );
}

#[test]
fn an_osm_file_with_no_roads_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("empty.osm");
    std::fs::write(&path, "<osm version=\"0.6\"><node id=\"1\" lat=\"44.8\" lon=\"10.3\"/><way id=\"2\"><nd ref=\"1\"/><nd ref=\"1\"/><tag k=\"building\" v=\"yes\"/></way></osm>").expect("write");
    let err = OsmData::read_roads(&path)
        .expect_err("no roads")
        .to_string();
    assert!(
        err.contains("empty.osm") && err.contains("no roads"),
        "{err}"
    );
    let (code, err) = flowsim(&[
        "map",
        "build",
        "--scenario",
        "parma_roundabout_03",
        "--osm",
        path.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("empty.osm"), "{err}");
}

#[test]
fn dynamics_eval_over_zero_windows_is_refused() {
    let (code, err) = flowsim(&["dynamics", "eval", "--windows", "0"]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("no one-step position samples from 0 held-out windows")
            && err.trim().lines().count() == 1,
        "{err}"
    );
}

#[test]
fn an_obstacle_on_a_lane_the_net_lacks_is_refused_with_the_lane() {
    let text = scenario_text();
    let lane = text
        .lines()
        .skip_while(|l| *l != "[[traffic.static_obstacles]]")
        .find(|l| l.starts_with("lane = "))
        .expect("an obstacle in the scenario");
    refused_for_lane_nope(&text.replace(lane, "lane = \"nope_0\""), "9");
}

#[test]
fn an_initial_conditions_obstacle_on_a_lane_the_net_lacks_is_refused_with_the_lane() {
    // A sub-table after the last `[[initial_conditions]]` belongs to that condition.
    let text = scenario_text();
    assert!(!text.contains("[initial_conditions.obstacle]"));
    let text = format!(
        "{text}\n[initial_conditions.obstacle]\nlane = \"nope_0\"\npos_m = 40.0\nplacement = \"lane\"\n"
    );
    refused_for_lane_nope(&text, "9");
}

/// `flowsim run` on scenario `text` (parma_roundabout_03 with a bad lane) fails with one line
/// naming the scenario, the lane and the net.
fn refused_for_lane_nope(text: &str, init: &str) {
    let (code, err) = run_scenario_text("parma_roundabout_03.toml", text, init);
    assert_ne!(code, 0);
    let line = err.lines().last().unwrap_or_default();
    assert!(
        line.contains("parma_roundabout_03")
            && line.contains("\"nope_0\"")
            && line.contains("parma_roundabout_03.net.xml"),
        "{err}"
    );
}

/// A scenario whose net was never built says how to build it, once; an initial condition past
/// the last says which ones there are.
#[test]
fn a_missing_net_names_the_build_command_and_a_bad_init_the_range() {
    let text = scenario_text().replacen("name = \"parma_roundabout_03\"", "name = \"ghost\"", 1);
    assert!(text.contains("name = \"ghost\""));
    let (code, err) = run_scenario_text("ghost.toml", &text, "0");
    assert_ne!(code, 0);
    assert!(
        err.contains(
            "ghost.net.xml does not exist: build it with `flowsim map build --scenario ghost`"
        ) && err.trim().lines().count() == 1
            && err.matches("No such file").count() == 0,
        "{err}"
    );
    let (code, err) = flowsim(&[
        "run",
        "--scenario",
        "parma_roundabout_03",
        "--init",
        "10",
        "--no-rerun",
    ]);
    assert_ne!(code, 0);
    assert!(
        err.contains("no initial condition 10: it has 10, give --init 0 to 9"),
        "{err}"
    );
}

/// An entry on an edge the net lacks would make its traffic vanish: it is refused by name.
#[test]
fn an_entry_on_an_edge_the_net_lacks_is_refused_with_the_edge() {
    let text = scenario_text().replacen(
        "id = \"e0\"\nedge = \"-1270001#1\"",
        "id = \"e0\"\nedge = \"nope\"",
        1,
    );
    assert!(text.contains("edge = \"nope\""));
    let (code, err) = run_scenario_text("parma_roundabout_03.toml", &text, "0");
    assert_ne!(code, 0);
    assert!(
        err.contains("entry e0 names edge \"nope\"") && err.trim().lines().count() == 1,
        "{err}"
    );
}

/// `train --out` on a folder that holds a trained model (and no run) refuses, in one line, and
/// leaves the model as it was; `--replace` is how to overwrite it.
#[test]
fn train_never_overwrites_a_trained_model_unasked() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let model = tmp.path().join("flow_small");
    std::fs::create_dir_all(&model).expect("mkdir");
    for f in ["config.json", "model.safetensors"] {
        std::fs::copy(
            common::root().join("models/flow_small").join(f),
            model.join(f),
        )
        .expect("copy the shipped model");
    }
    let before = std::fs::read(model.join("model.safetensors")).expect("weights");
    let out = model.display().to_string();
    let (code, err) = flowsim(&[
        "train",
        "--data",
        "/nonexistent/data",
        "--preset",
        "tiny",
        "--steps",
        "1",
        "--out",
        &out,
    ]);
    assert_ne!(code, 0);
    assert!(
        err.contains("holds a trained model and no run to resume")
            && err.contains("--replace")
            && err.trim().lines().count() == 1,
        "{err}"
    );
    assert_eq!(
        std::fs::read(model.join("model.safetensors")).expect("weights"),
        before
    );
}

/// The PIDs of the processes whose command line names `needle`.
fn processes_naming(needle: &str) -> Vec<u32> {
    let mut pids = Vec::new();
    for e in std::fs::read_dir("/proc").expect("/proc").flatten() {
        let Some(pid) = e.file_name().to_str().and_then(|n| n.parse::<u32>().ok()) else {
            continue;
        };
        let Ok(cmd) = std::fs::read(e.path().join("cmdline")) else {
            continue;
        };
        if String::from_utf8_lossy(&cmd)
            .replace('\0', " ")
            .contains(needle)
        {
            pids.push(pid);
        }
    }
    pids.sort_unstable();
    pids
}

/// Every file under `dir` with its size, sorted.
fn files_under(dir: &std::path::Path) -> Vec<(String, u64)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_owned()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if let Ok(m) = p.metadata() {
                out.push((p.display().to_string(), m.len()));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn workers_die_with_a_coordinator_killed_by_sigkill_and_write_nothing_after() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("e");
    let needle = format!("--worker 0 --jobs 2 --out {}", out.display());
    let mut coordinator = common::street_eval(&out, "2")
        .spawn()
        .expect("flowsim eval");
    // Both workers are inside their first episode once each has written its replay script.
    let t0 = std::time::Instant::now();
    while !(0..2).all(|w| {
        out.join(format!(".scratch/worker-{w}/commands.py"))
            .is_file()
    }) {
        assert!(t0.elapsed().as_secs() < 60, "the workers never started");
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    assert_eq!(processes_naming(&needle).len(), 1, "worker 0 runs");
    coordinator.kill().expect("SIGKILL");
    coordinator.wait().expect("reaped");
    let killed = std::time::Instant::now();
    let killed_at = std::time::SystemTime::now();
    while !processes_naming(&format!("--jobs 2 --out {}", out.display())).is_empty() {
        assert!(
            killed.elapsed().as_millis() < 1000,
            "workers outlived their coordinator by a second"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let after = files_under(&out);
    std::thread::sleep(std::time::Duration::from_secs(2));
    assert_eq!(
        files_under(&out),
        after,
        "something was written after the kill"
    );
    // A worker may finish an episode before the kill (one slow to start leaves the other time
    // for a whole episode); none may finish one after it. The kernel stamps files with a coarse
    // clock that lags the real one, so a file written before the kill never reads as later.
    let late: Vec<_> = after
        .iter()
        .filter(|(p, _)| p.contains("/episodes/"))
        .filter(|(p, _)| {
            let written = std::fs::metadata(p).and_then(|m| m.modified());
            written.map_or(true, |t| t > killed_at)
        })
        .collect();
    assert!(late.is_empty(), "episodes ended after the kill: {late:?}");
}

#[test]
fn a_second_writer_of_an_output_folder_is_refused_with_the_holders_pid() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("e");
    // This process holds the lock, so the refusal cannot race a first writer that finishes
    // before the second one starts (two expert episodes end in about a second on a fast host).
    let held = flowsim::fsutil::FolderLock::acquire(&out).expect("lock");
    let second = common::street_eval(&out, "1")
        .output()
        .expect("flowsim eval");
    let err = String::from_utf8_lossy(&second.stderr);
    assert!(!second.status.success());
    assert!(
        err.contains(&format!(
            "{} is being written by PID {}",
            out.display(),
            std::process::id()
        )) && err.trim().lines().count() == 1,
        "{err}"
    );
    drop(held);
    // The kernel drops a dead holder's lock: an eval killed mid-episode leaves the folder free.
    let mut first = common::street_eval(&out, "1")
        .spawn()
        .expect("flowsim eval");
    let t0 = std::time::Instant::now();
    while !out.join(".scratch/worker-0/commands.py").is_file() {
        assert!(t0.elapsed().as_secs() < 60, "the eval never started");
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    first.kill().expect("SIGKILL");
    first.wait().expect("reaped");
    flowsim::fsutil::FolderLock::acquire(&out).expect("the lock is free");
}

#[test]
fn an_out_that_is_a_file_or_cannot_be_made_says_so() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let file = tmp.path().join("a-file");
    std::fs::write(&file, b"x").expect("write");
    let o = common::street_eval(&file, "1")
        .output()
        .expect("flowsim eval");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        err.contains(&format!("{} is a file, not a folder", file.display())),
        "{err}"
    );
    let o = common::street_eval(std::path::Path::new("/proc/flowsim-x"), "1")
        .output()
        .expect("flowsim eval");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        err.contains("cannot create the folder /proc/flowsim-x"),
        "{err}"
    );
}

#[test]
fn a_full_disk_costs_the_recording_and_the_episodes_result_is_printed() {
    let (code, err) = flowsim(&[
        "run",
        "--scenario",
        "parma_street_01",
        "--init",
        "0",
        "--driver",
        "expert",
        "--rerun-save",
        "/dev/full",
    ]);
    assert_ne!(code, 0);
    let lines: Vec<&str> = err.lines().filter(|l| !l.trim().is_empty()).collect();
    assert!(
        lines[0].starts_with("parma_street_01 init 0 seed") && lines[0].ends_with(": success"),
        "{err}"
    );
    assert!(
        lines.last().is_some_and(|l| l.contains(
            "the rerun recording /dev/full could not be saved (the episode's result is above)"
        ) && l.contains("No space left on device")),
        "{err}"
    );
}

#[test]
fn an_unknown_scenario_is_named_with_the_closest_names() {
    let (code, err) = flowsim(&[
        "eval",
        "--scenario",
        "parma_stret_01",
        "--driver",
        "expert",
        "--out",
        "/nonexistent/never-written",
    ]);
    assert_ne!(code, 0);
    assert!(
        err.contains("no scenario parma_stret_01")
            && err.contains("the closest names: parma_street_01")
            && err.trim().lines().count() == 1,
        "{err}"
    );
}

/// A broken scenario file stops only what needs it: the list shows the others and names it, an
/// eval of another scenario runs, and an eval of the whole split (which might need it) stops.
#[test]
fn a_broken_scenario_file_stops_only_the_commands_that_need_it() {
    let project = common::scratch_project();
    let p = project.path();
    std::fs::copy(
        root().join("scenarios/parma_street_01.toml"),
        p.join("scenarios/parma_street_01.toml"),
    )
    .expect("copy a scenario");
    std::os::unix::fs::symlink(root().join("sumo_nets"), p.join("sumo_nets")).expect("nets");
    std::fs::write(p.join("scenarios/broken.toml"), "name = = \"x\"\n").expect("broken");
    let list = common::flowsim_in(p, &["scenarios", "list"]);
    let err = String::from_utf8_lossy(&list.stderr);
    assert!(!list.status.success());
    assert!(
        err.contains("parma_street_01") && err.contains("scenarios/broken.toml"),
        "{err}"
    );
    let out = p.join("e").display().to_string();
    let eval = |extra: &[&str]| {
        let mut args = vec!["eval", "--driver", "expert", "--jobs", "1", "--out", &out];
        args.extend_from_slice(extra);
        common::flowsim_in(p, &args)
    };
    let one = eval(&["--scenario", "parma_street_01", "--shard", "0/10"]);
    common::assert_success(&one);
    let whole = eval(&["--split", "id"]);
    let err = String::from_utf8_lossy(&whole.stderr);
    assert!(!whole.status.success());
    assert!(err.contains("scenarios/broken.toml"), "{err}");
}

/// eval.json fingerprints every input (each scenario's TOML, net and extract, the dynamics
/// model) and the thread count: a rerun after one changed names it and refuses to mix, and
/// `--restart` starts over.
#[test]
fn a_rerun_after_an_input_changed_names_it_and_restart_starts_over() {
    let project = common::scratch_project();
    let p = project.path();
    let toml = p.join("scenarios/parma_street_01.toml");
    std::fs::copy(root().join("scenarios/parma_street_01.toml"), &toml).expect("scenario");
    std::fs::create_dir_all(p.join("sumo_nets")).expect("nets");
    std::fs::copy(
        root().join("sumo_nets/parma_street_01.net.xml"),
        p.join("sumo_nets/parma_street_01.net.xml"),
    )
    .expect("net");
    std::os::unix::fs::symlink(root().join("osm"), p.join("osm")).expect("extract");
    let out = p.join("e").display().to_string();
    let eval = |extra: &[&str]| {
        let mut args = vec![
            "eval",
            "--driver",
            "expert",
            "--scenario",
            "parma_street_01",
            "--shard",
            "0/10",
            "--jobs",
            "1",
            "--out",
            &out,
        ];
        args.extend_from_slice(extra);
        common::flowsim_in(p, &args)
    };
    let ok = common::assert_success;
    ok(&eval(&[]));
    let settings: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(p.join("e/eval.json")).expect("eval.json"))
            .expect("json");
    for input in [
        "scenarios/parma_street_01.toml",
        "sumo_nets/parma_street_01.net.xml",
        "osm/parma.osm",
    ] {
        assert!(settings["inputs"][input].is_string(), "{input}: {settings}");
    }
    assert_eq!(settings["torch_threads"].as_u64(), Some(1));
    let record = std::fs::read_to_string(p.join("e/episodes.jsonl")).expect("records");
    assert!(record.contains("\"torch_threads\":1"), "{record}");

    let mut text = std::fs::read_to_string(&toml).expect("read");
    text.push_str("\n# edited\n");
    std::fs::write(&toml, text).expect("edit");
    let refused = eval(&[]);
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(!refused.status.success());
    assert!(
        err.contains("scenarios/parma_street_01.toml changed since")
            && err.contains("--restart")
            && err.trim().lines().count() == 1,
        "{err}"
    );
    ok(&eval(&["--restart"]));
    let refused = eval(&["--threads", "2"]);
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(!refused.status.success());
    assert!(
        err.contains("it ran on 1 libtorch threads, this on 2"),
        "{err}"
    );
}

#[test]
fn dynamics_train_never_overwrites_a_trained_model_unasked() {
    let tmp = tempfile::tempdir().expect("tempdir");
    for f in ["config.json", "model.safetensors"] {
        std::fs::copy(root().join("models/dynamics").join(f), tmp.path().join(f))
            .expect("copy the shipped dynamics");
    }
    let before = std::fs::read(tmp.path().join("model.safetensors")).expect("weights");
    let out = tmp.path().display().to_string();
    let (code, err) = flowsim(&[
        "dynamics",
        "train",
        "--out",
        &out,
        "--steps",
        "1",
        "--sequences",
        "1",
    ]);
    assert_ne!(code, 0);
    assert!(
        err.contains("holds a trained dynamics model")
            && err.contains("--replace")
            && err.trim().lines().count() == 1,
        "{err}"
    );
    assert_eq!(
        std::fs::read(tmp.path().join("model.safetensors")).expect("weights"),
        before
    );
}

/// Numeric flags that size an allocation or a process count are refused by value before it.
#[test]
fn flags_that_size_allocations_are_bounded_before_the_allocation() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = |n: &str| tmp.path().join(n).display().to_string();
    let (code, err) = flowsim(&[
        "train",
        "--data",
        "/nonexistent/data",
        "--preset",
        "paper",
        "--batch",
        "1000000",
        "--steps",
        "1",
        "--out",
        &out("t"),
    ]);
    assert_ne!(code, 0);
    assert!(
        err.contains("--batch 1000000: its rasters alone would take") && err.contains("of memory"),
        "{err}"
    );
    let (code, err) = flowsim(&[
        "collect",
        "--jobs",
        "100000",
        "--episodes",
        "1",
        "--out",
        &out("c"),
    ]);
    assert_ne!(code, 0);
    assert!(
        err.contains("--jobs 100000: past the bound of 1024"),
        "{err}"
    );
    let (code, err) = flowsim(&[
        "eval",
        "--driver",
        "expert",
        "--jobs",
        "5000",
        "--out",
        &out("e"),
    ]);
    assert_ne!(code, 0);
    assert!(err.contains("--jobs 5000: past the bound of 1024"), "{err}");
    assert!(!tmp.path().join("c").exists() && !tmp.path().join("e").exists());
    let (code, err) = flowsim(&[
        "dynamics",
        "train",
        "--sequences",
        "1000000000",
        "--out",
        &out("d"),
    ]);
    assert_ne!(code, 0);
    assert!(
        err.contains("--sequences 1000000000: its rollouts alone would take"),
        "{err}"
    );
    assert!(!tmp.path().join("d").exists());
}

/// `report --out` renews its own report of the same evaluations, and refuses to overwrite a
/// report of others unless --replace.
#[test]
fn report_never_overwrites_a_report_of_other_evaluations_unasked() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().display().to_string();
    let report = |args: &[&str]| {
        let mut a = vec!["report"];
        a.extend_from_slice(args);
        a.extend_from_slice(&["--out", &out]);
        flowsim(&a)
    };
    assert_eq!(report(&["results/eval/expert"]).0, 0);
    assert_eq!(report(&["results/eval/expert"]).0, 0, "its own report");
    let before = std::fs::read(tmp.path().join("report.json")).expect("report.json");
    let (code, err) = report(&["results/eval/flow_small"]);
    assert_ne!(code, 0);
    assert!(
        err.contains("holds a report of other evaluations") && err.contains("--replace"),
        "{err}"
    );
    assert_eq!(
        std::fs::read(tmp.path().join("report.json")).expect("report.json"),
        before
    );
    assert_eq!(report(&["results/eval/flow_small", "--replace"]).0, 0);
}

/// `flowsim collect` of one street episode on one worker at `seed` into `out`.
fn collect_one_street(out: &std::path::Path, seed: &str) -> (i32, String) {
    let out = out.display().to_string();
    flowsim(&[
        "collect",
        "--episodes",
        "1",
        "--jobs",
        "1",
        "--category",
        "street",
        "--seed",
        seed,
        "--out",
        &out,
    ])
}

/// `collect` continues only its own collection: another's folder is refused before any attempt.
#[test]
fn collect_refuses_a_folder_collected_with_other_settings() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let (code, err) = collect_one_street(tmp.path(), "3");
    assert_eq!(code, 0, "{err}");
    let manifest = std::fs::read(tmp.path().join("manifest.json")).expect("manifest");
    let (code, err) = collect_one_street(tmp.path(), "4");
    assert_ne!(code, 0);
    assert!(
        err.contains("was collected with other settings") && err.contains("a new --out"),
        "{err}"
    );
    assert_eq!(
        std::fs::read(tmp.path().join("manifest.json")).expect("manifest"),
        manifest
    );
}

#[test]
fn a_collection_restarted_by_another_build_is_refused_naming_both_builds() {
    // Another commit's native path plans other bits: one folder must not mix two builds.
    let tmp = tempfile::tempdir().expect("tempdir");
    let other = "0.1.0+0123456789ab";
    let settings = serde_json::json!({
        "split": "id",
        "categories": ["street"],
        "seed": 4,
        "vehicle": "learned",
        "dynamics": root().join("models/dynamics"),
        "shard_episodes": 8,
        "build": other,
    });
    std::fs::write(tmp.path().join("collect.json"), settings.to_string()).expect("settings");
    let (code, err) = collect_one_street(tmp.path(), "4");
    assert_ne!(code, 0);
    let this = format!("this is flowsim {}", flowsim::runtime::BUILD);
    assert!(
        err.contains(&format!("collected by flowsim {other}"))
            && err.contains(&this)
            && err.contains("FLOWSIM_BIN")
            && err.trim().lines().count() == 1,
        "{err}"
    );
    let shards = tmp.path().join("shards");
    assert!(
        std::fs::read_dir(&shards).map_or(true, |mut d| d.next().is_none()),
        "nothing collected"
    );
}
