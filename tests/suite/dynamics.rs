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

/// The MLP's residuals at rest were a few mm per step backwards: a waiting ego crept back into
/// the car stopped behind it (`explain` on a Kingsway junction episode). Braked to a stop and
/// held there, the car must not move, and it never moves backwards.
#[test]
fn a_car_braked_to_rest_stays_put_and_never_rolls_back() {
    let mut m = LearnedDynamics::load(&model_dir()).expect("load");
    m.reset(&EgoState {
        x_m: 3.0,
        y_m: 4.0,
        heading_rad: 2.8,
        speed_mps: 2.0,
    });
    let brake = |accel_mps2| Control {
        accel_mps2,
        kappa_per_m: 0.0,
    };
    let fwd = flowsim::geom::heading_vec(2.8);
    let mut last = flowsim::geom::v2(3.0, 4.0);
    let mut rest: Option<EgoState> = None;
    for k in 0..600 {
        // Hard, then the light holding brakes planners give at a standstill.
        let s = m
            .step(brake(if k < 100 { -3.0 } else { -0.5 }), DT_SECS)
            .expect("step");
        let along = (s.position() - last).dot(&fwd);
        assert!(along >= -1e-6, "step {k}: moved {along} m backwards");
        last = s.position();
        if s.speed_mps == 0.0 {
            let r = *rest.get_or_insert(s);
            assert_eq!(
                (s.x_m, s.y_m, s.heading_rad),
                (r.x_m, r.y_m, r.heading_rad),
                "step {k}"
            );
        }
    }
    assert!(rest.is_some(), "the car never came to rest");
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
