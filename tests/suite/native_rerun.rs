//! rerun, for real: log a few entities to an .rrd file, read it back with the venv's `rerun`.
use flowsim::runtime::Runtime;

#[test]
fn rrd_file_holds_the_logged_entity_paths() {
    let rt = Runtime::discover().expect("venv");
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("probe.rrd");
    {
        let rec = rerun::RecordingStreamBuilder::new("flowsim_probe")
            .save(&path)
            .expect("open rrd");
        rec.log_static(
            "world/lanes",
            &rerun::LineStrips2D::new([[[0.0f32, 0.0], [10.0, 0.0]]]),
        )
        .expect("log");
        for step in 0..5i64 {
            rec.set_time_sequence("step", step);
            let x = step as f32;
            rec.log(
                "world/ego",
                &rerun::Boxes2D::from_centers_and_sizes([(x, 0.0)], [(4.9, 1.9)]),
            )
            .expect("log");
            rec.log("scalars/speed_mps", &rerun::Scalars::new([f64::from(x)]))
                .expect("log");
        }
        rec.flush_blocking().expect("flush");
    }
    let out = std::process::Command::new(rt.venv_bin("rerun"))
        .args(["rrd", "print", "-v"])
        .arg(&path)
        .env("RERUN_ANALYTICS", "0")
        .output()
        .expect("run rerun rrd print");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "rerun rrd print failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    for entity in ["/world/lanes", "/world/ego", "/scalars/speed_mps"] {
        assert!(text.contains(entity), "{entity} not in the .rrd:\n{text}");
    }
}
