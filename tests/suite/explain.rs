//! `flowsim explain` on real SUMO: a collision played again with the probe says where each party
//! was, what SUMO held for the ego and who listed whom, classes the cause and draws it; over an
//! eval folder it replays each recorded collision bit for bit and tables the causes.
use crate::common;

fn json(path: &std::path::Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).expect("explain.json");
    serde_json::from_str(&text).expect("json")
}

/// The lane follower (no yielding) enters parma_roundabout_01's ring in front of a car at 25.95 s
/// after its spawn: a junction conflict that SUMO knew of from both sides.
#[test]
fn explain_says_who_knew_what_before_a_collision_and_draws_it() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("x");
    let args = [
        "explain",
        "--scenario",
        "parma_roundabout_01",
        "--init",
        "2",
        "--driver",
        "lane",
        "--vehicle",
        "kinematic",
        "--out",
    ];
    let run = |out: &std::path::Path| {
        let mut a: Vec<&str> = args.to_vec();
        let o = out.to_str().expect("utf-8");
        a.push(o);
        common::flowsim_in(&common::root(), &a)
    };
    let o = run(&out);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("collision")
            && err.contains("contact with v00000 (car, front)")
            && err.contains("cause: the ego drove into it"),
        "{err}"
    );
    let e = json(&out.join("explain.json"));
    let c = &e["contact"];
    assert_eq!(c["with"], "v00000");
    assert_eq!(c["cause"], "ego_at_fault");
    assert_eq!(c["at_fault"], true);
    let steps = c["steps"].as_array().expect("steps");
    // 2 s at 20 Hz and the contact step.
    assert_eq!(steps.len(), 41);
    assert_eq!(steps[40]["before_contact_secs"], 0.0);
    for s in steps {
        // SUMO held the ego on its route's lane, where the ego was, all along.
        assert_eq!(s["ego_sumo_lane_match"], "route_lane", "{s}");
        assert!(
            s["ego_sumo_offset_m"].as_f64().expect("offset") < 1.0,
            "{s}"
        );
        // And it listed the ego as the car's junction foe, and the car as the ego's.
        assert_eq!(s["ego_is_others_junction_foe"], true, "{s}");
        assert_eq!(s["other_is_egos_junction_foe"], true, "{s}");
    }
    // The ego's front crossed the yield line of its entry in the last second.
    let past: Vec<f64> = steps
        .iter()
        .map(|s| s["ego_past_stop_line_m"].as_f64().expect("stop line"))
        .collect();
    assert!(past[0] < -5.0 && past[40] > 0.0, "{past:?}");
    assert_eq!(c["stop_line"]["kind"], "yield");
    // The sketch: four panels with the ego in blue and the other in red.
    let png = std::fs::read(out.join("explain.png")).expect("explain.png");
    let decoder = png::Decoder::new(std::io::Cursor::new(png));
    let mut reader = decoder.read_info().expect("png");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("frame");
    let rgb = &buf[..info.buffer_size()];
    let count = |c: [u8; 3]| rgb.chunks_exact(3).filter(|p| *p == c).count();
    assert!(count([30, 60, 200]) > 100, "ego pixels");
    assert!(count([220, 40, 40]) > 100, "other pixels");
    // The same episode explained again says the same, byte for byte.
    let again = tmp.path().join("y");
    assert!(run(&again).status.success());
    assert_eq!(
        std::fs::read(out.join("explain.json")).expect("first"),
        std::fs::read(again.join("explain.json")).expect("second")
    );
}

/// The expert's one OOD collision (parma_highway_03 init 2, at fault at 11.0 s) from an eval
/// folder: the replay's trace is the record's, and causes.md tables it.
#[test]
fn explain_over_an_eval_folder_replays_each_collision_and_tables_its_cause() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let ev = tmp.path().join("ev");
    let ev_s = ev.to_str().expect("utf-8");
    let o = common::flowsim_in(
        &common::root(),
        &[
            "eval",
            "--split",
            "ood",
            "--scenario",
            "parma_highway_03",
            "--driver",
            "expert",
            "--shard",
            "2/10",
            "--jobs",
            "1",
            "--out",
            ev_s,
        ],
    );
    common::assert_success(&o);
    let o = common::flowsim_in(&common::root(), &["explain", "--eval", ev_s]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let md = std::fs::read_to_string(ev.join("explain/causes.md")).expect("causes.md");
    assert!(
        md.contains("| the ego drove into it | the ego's fault | 1 |"),
        "{md}"
    );
    assert!(
        md.contains("| parma_highway_03 | 2 | v00080 (car) | yes | the ego drove into it | yes |"),
        "{md}"
    );
    let e = json(&ev.join("explain/parma_highway_03-init2/explain.json"));
    assert_eq!(e["contact"]["cause"], "ego_at_fault");
    // Only the collisions the ego was not at fault for: none here.
    let o = common::flowsim_in(
        &common::root(),
        &[
            "explain",
            "--eval",
            ev_s,
            "--not-at-fault",
            "--out",
            tmp.path().join("nf").to_str().expect("utf-8"),
        ],
    );
    assert!(o.status.success());
    let md = std::fs::read_to_string(tmp.path().join("nf/causes.md")).expect("causes.md");
    assert!(
        md.contains("| the ego drove into it | the ego's fault | 0 |"),
        "{md}"
    );
    // A folder that is no evaluation says so.
    let o = common::flowsim_in(&common::root(), &["explain", "--eval", "/nonexistent/ev"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        err.contains("/nonexistent/ev/episodes.jsonl") && err.trim().lines().count() == 1,
        "{err}"
    );
}
