//! The shipped learned dynamics model: it loads, it is deterministic, it tracks the plant better
//! than the kinematic bicycle, and a wrong checkpoint gets a clear error.
use crate::common;

use std::path::PathBuf;

use flowsim::protocol::DT_SECS;
use flowsim::vehicle::learned::{LearnedDynamics, evaluate};
use flowsim::vehicle::{Control, EgoState, VehicleModel};

fn model_dir() -> PathBuf {
    common::root().join("models/dynamics")
}

fn drive(m: &mut LearnedDynamics) -> Vec<EgoState> {
    m.reset(&EgoState {
        x_m: 10.0,
        y_m: -5.0,
        heading_rad: 0.3,
        speed_mps: 8.0,
    });
    (0..200)
        .map(|k| {
            let t = k as f64 * DT_SECS;
            m.step(
                Control {
                    accel_mps2: (0.7 * t).sin(),
                    kappa_per_m: 0.03 * (0.4 * t).sin(),
                },
                DT_SECS,
            )
            .expect("step")
        })
        .collect()
}

#[test]
fn learned_model_inference_is_deterministic() {
    let mut a = LearnedDynamics::load(&model_dir()).expect("load");
    let mut b = LearnedDynamics::load(&model_dir()).expect("load");
    let (ta, tb) = (drive(&mut a), drive(&mut b));
    for (x, y) in ta.iter().zip(&tb) {
        assert_eq!(
            (
                x.x_m.to_bits(),
                x.y_m.to_bits(),
                x.heading_rad.to_bits(),
                x.speed_mps.to_bits()
            ),
            (
                y.x_m.to_bits(),
                y.y_m.to_bits(),
                y.heading_rad.to_bits(),
                y.speed_mps.to_bits()
            )
        );
    }
    // And a reset replays the same trajectory.
    assert_eq!(drive(&mut a), ta);
}

#[test]
fn learned_model_beats_the_kinematic_bicycle_against_the_plant() {
    let mut m = LearnedDynamics::load(&model_dir()).expect("load");
    let e = evaluate(&mut m, 77, 100).expect("100 windows");
    assert!(
        e.learned.rollout64_position_m.median < 0.5,
        "{:?}",
        e.learned.rollout64_position_m
    );
    assert!(e.learned.rollout64_position_m.median < e.kinematic.rollout64_position_m.median);
    // Over the whole speed range the scenarios reach, highways above 25 m/s included.
    assert_eq!(e.bands.len(), 3, "{:?}", e.bands);
    for b in &e.bands {
        assert!(
            b.learned.rollout64_position_m.median < 0.5 && b.windows >= 20,
            "{}-{} m/s ({} windows): {:?}",
            b.from_mps,
            b.to_mps,
            b.windows,
            b.learned.rollout64_position_m
        );
    }
}

#[test]
fn a_wrong_checkpoint_is_refused_with_the_path() {
    let dir = tempfile::tempdir().expect("tempdir");
    let err = LearnedDynamics::load(dir.path())
        .expect_err("empty dir")
        .to_string();
    assert!(
        err.contains("config.json") && err.contains("flowsim dynamics train"),
        "{err}"
    );
    std::fs::copy(
        model_dir().join("config.json"),
        dir.path().join("config.json"),
    )
    .expect("copy");
    std::fs::write(
        dir.path().join("model.safetensors"),
        b"not a safetensors file",
    )
    .expect("write");
    let err = LearnedDynamics::load(dir.path())
        .expect_err("corrupt weights")
        .to_string();
    assert!(err.contains("model.safetensors"), "{err}");
}
