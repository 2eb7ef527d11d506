//! Hand-built episodes with known answers.
use super::*;
use crate::sim::Plan;

fn summary(outcome: Outcome, route_length_m: f64) -> EpisodeSummary {
    EpisodeSummary {
        scenario: "s".into(),
        init: 0,
        seed: 0,
        driver: "test".into(),
        vehicle: "kinematic".into(),
        outcome,
        duration_secs: 0.0,
        steps: 0,
        route_length_m,
        progress_m: 0.0,
        collision: None,
        sumo_ego_collisions: 0,
        sumo_messages: Vec::new(),
        trace_sha256: String::new(),
        max_agents: 0,
    }
}

fn ego(x: f64, speed_mps: f64) -> EgoState {
    EgoState {
        x_m: x,
        y_m: 0.0,
        heading_rad: 0.0,
        speed_mps,
    }
}

fn c(a: f64) -> Control {
    Control {
        accel_mps2: a,
        kappa_per_m: 0.0,
    }
}

/// Steps `n` records: executed accel `exec(k)`, plan `plan(k)`, progress `progress(k)`, ego
/// speed 5 m/s, off the drivable area at the steps `off` lists.
fn drive(
    m: &mut MetricsObserver,
    n: u64,
    exec: impl Fn(u64) -> f64,
    plan: impl Fn(u64) -> Vec<Control>,
    progress: impl Fn(u64) -> f64,
    off: &[u64],
    agents: Vec<Agent>,
) {
    let frame = TrafficFrame {
        agents,
        ..Default::default()
    };
    m.on_start(&ego(0.0, 5.0), &frame);
    for k in 1..=n {
        let e = ego(k as f64 * 0.25, 5.0);
        let p = Plan::new(plan(k));
        m.on_step(&StepRecord {
            step: k,
            time_secs: k as f64 * 0.05,
            ego: &e,
            control: c(exec(k)),
            plan: &p,
            traffic: &frame,
            progress_m: progress(k),
            off_drivable: off.contains(&k).then_some(OffDrivable {
                step: k,
                x_m: e.x_m,
                y_m: 1.0,
                beyond_lane_m: 0.1 * k as f64,
                corner: "front_left",
                ego_speed_mps: e.speed_mps,
                ego_kappa_per_m: 0.0,
                route_kappa_per_m: 0.0,
            }),
        });
    }
}

#[test]
fn j_seq_and_j_exec_are_the_mean_absolute_change_of_acceleration_times_20_hz() {
    let mut m = MetricsObserver::new(VehicleParams::mid_size_suv());
    // Plans alternate 0, 1, 0, 1, ...: every change is 1 m/s^2, so J_seq = 20.
    // Executed: 0, 0.5, 1.0, 1.5: every change 0.5, so J_exec = 10.
    drive(
        &mut m,
        4,
        |k| 0.5 * (k - 1) as f64,
        |_| (0..64).map(|i| c((i % 2) as f64)).collect(),
        |k| 3.4 + k as f64,
        &[],
        vec![],
    );
    m.on_end(&summary(Outcome::Timeout, 100.0));
    let r = m.result.expect("result");
    assert_eq!(r.j_seq.count, 4 * 63);
    assert_eq!(r.j_seq.mean(), Some(20.0));
    assert_eq!(r.j_exec.count, 3);
    assert_eq!(r.j_exec.mean(), Some(10.0));
}

#[test]
fn route_progress_runs_from_the_spawn_to_the_success_line_and_success_scores_one() {
    let mut m = MetricsObserver::new(VehicleParams::mid_size_suv());
    // Spawned at 3.4 m on a 103.4 m route: the success line is at 100.4 m, 97 m on.
    drive(
        &mut m,
        2,
        |_| 0.0,
        |_| vec![c(0.0); 64],
        |k| if k == 1 { 3.4 } else { 3.4 + 48.5 },
        &[],
        vec![],
    );
    m.on_end(&summary(Outcome::Timeout, 103.4));
    let r = m.result.expect("result");
    assert!(
        (r.route_progress - 0.5).abs() < 1e-12,
        "{}",
        r.route_progress
    );
    assert!(r.dac_ok);

    let mut m = MetricsObserver::new(VehicleParams::mid_size_suv());
    drive(
        &mut m,
        2,
        |_| 0.0,
        |_| vec![c(0.0); 64],
        |k| 90.0 + k as f64,
        &[2],
        vec![],
    );
    m.on_end(&summary(Outcome::Success, 103.4));
    assert_eq!(m.first_off_drivable().map(|o| o.step), Some(2));
    assert_eq!(m.result.as_ref().map(|r| r.overshoot_m.count), Some(1));
    let r = m.result.expect("result");
    assert_eq!(r.route_progress, 1.0);
    assert!(!r.dac_ok, "one corner off the road at step 2");
}

#[test]
fn a_plan_that_keeps_to_the_previous_one_is_fully_consistent() {
    let mut m = MetricsObserver::new(VehicleParams::mid_size_suv());
    // Plan k is a ramp starting at k: plan k+1 is plan k shifted by one step.
    drive(
        &mut m,
        3,
        |_| 0.0,
        |k| (0..64).map(|i| c(0.01 * (k + i) as f64)).collect(),
        |k| k as f64,
        &[],
        vec![],
    );
    m.on_end(&summary(Outcome::Timeout, 100.0));
    let r = m.result.expect("result");
    assert_eq!(r.consistency_accel.count, 2 * 63);
    assert!(r.consistency_accel.mean().expect("mean") < 1e-12);
}

#[test]
fn at_fault_follows_the_documented_rules() {
    let p = VehicleParams::mid_size_suv();
    // 1. Stationary ego: never.
    let car = agent("a", AgentClass::Car, 4.0, 0.0, std::f64::consts::PI, 8.0);
    assert!(!at_fault(&ego(0.0, 0.2), &p, &car));
    // 2. Rear-ended: the other behind, faster, same way.
    let behind = agent("b", AgentClass::Car, -4.5, 0.3, 0.0, 9.0);
    assert!(!at_fault(&ego(0.0, 4.0), &p, &behind));
    // 3. Into a static obstacle ahead.
    let box_ = agent("static0", AgentClass::Static, 4.5, 0.0, 0.0, 0.0);
    assert!(at_fault(&ego(0.0, 4.0), &p, &box_));
    // 4. Side: a car cutting across into a slow ego is at fault; an ego driving into a slow
    //    car's side is.
    let cutting = agent(
        "c",
        AgentClass::Car,
        0.5,
        2.0,
        -std::f64::consts::FRAC_PI_2,
        6.0,
    );
    assert!(!at_fault(&ego(0.0, 1.0), &p, &cutting));
    let crossing = agent(
        "d",
        AgentClass::Car,
        4.0,
        0.0,
        std::f64::consts::FRAC_PI_2,
        1.0,
    );
    assert!(at_fault(&ego(0.0, 6.0), &p, &crossing));
}

#[test]
fn a_collision_is_classified_with_the_states_of_its_last_step() {
    let mut m = MetricsObserver::new(VehicleParams::mid_size_suv());
    let behind = agent("v1", AgentClass::Car, -4.0, 0.0, 0.0, 12.0);
    drive(
        &mut m,
        2,
        |_| 0.0,
        |_| vec![c(0.0); 64],
        |k| k as f64,
        &[],
        vec![behind],
    );
    m.on_end(&summary(
        Outcome::Collision {
            with: "v1".to_owned(),
        },
        100.0,
    ));
    let r = m.result.expect("result");
    assert!(r.collision);
    assert_eq!(r.at_fault, Some(false), "rear-ended");
    assert_eq!(r.cause.as_deref(), Some("v1"));
}

#[test]
fn comfort_flags_a_hard_brake_and_passes_a_steady_cruise() {
    let steady = comfort_of(&vec![10.0; 100], &vec![0.3; 100]);
    assert!(steady.comfortable, "{steady:?}");
    // 10 m/s down to 0 at 6 m/s^2.
    let speeds: Vec<f64> = (0..100)
        .map(|k| (10.0 - 6.0 * k as f64 * 0.05).max(0.0))
        .collect();
    let brake = comfort_of(&speeds, &vec![0.0; 100]);
    assert!(!brake.comfortable);
    assert!(
        brake.min_lon_accel_mps2 < comfort::MIN_LON_ACCEL_MPS2,
        "{brake:?}"
    );
}

fn ep(sum: f64, count: u64, outcome: OutcomeKind) -> EpisodeMetrics {
    EpisodeMetrics {
        outcome,
        cause: None,
        collision: outcome == OutcomeKind::Collision,
        at_fault: (outcome == OutcomeKind::Collision).then_some(false),
        dac_ok: outcome == OutcomeKind::Success,
        route_progress: if outcome == OutcomeKind::Success {
            1.0
        } else {
            0.5
        },
        j_seq: Pooled { sum, count },
        j_exec: Pooled { sum, count },
        consistency_accel: Pooled::default(),
        consistency_kappa: Pooled::default(),
        comfort: Comfort {
            comfortable: true,
            ..Default::default()
        },
        steps: count,
        ..EpisodeMetrics::not_run(outcome, None)
    }
}

#[test]
fn the_summary_pools_j_exec_over_all_steps_and_also_averages_per_episode() {
    // 3 steps of mean 1 and 1 step of mean 5: pooled (3 + 5) / 4 = 2, per episode (1 + 5) / 2 = 3.
    let s = Summary::of(&[
        ep(3.0, 3, OutcomeKind::Success),
        ep(5.0, 1, OutcomeKind::Collision),
    ]);
    assert_eq!(s.j_exec, Some(2.0));
    assert_eq!(s.j_exec_per_episode, Some(3.0));
    assert_eq!(s.collision_rate, 0.5);
    assert_eq!(s.at_fault_collision_rate, 0.0);
    assert_eq!(s.dac, 0.5);
    assert_eq!(s.route_progress, 0.75);
    assert_eq!(s.success, 0.5);
}

/// An episode that could not run has no metrics: null in its record (not true or 0), and left
/// out of every rate but its own.
#[test]
fn an_error_has_null_metrics_and_stays_out_of_the_rates() {
    let mut error = ep(0.0, 0, OutcomeKind::Error);
    error.dac_ok = true;
    error.cause = Some("NaN plan".to_owned());
    let json = serde_json::to_value(&error).expect("serializes");
    for k in [
        "collision",
        "at_fault",
        "dac_ok",
        "route_progress",
        "j_seq",
        "j_exec",
        "consistency_accel",
        "consistency_kappa",
        "comfort",
    ] {
        assert!(json[k].is_null(), "{k}: {json}");
    }
    assert_eq!(json["cause"], "NaN plan");
    let back: EpisodeMetrics = serde_json::from_value(json).expect("reads back");
    assert_eq!(back.outcome, OutcomeKind::Error);
    let ok = ep(3.0, 3, OutcomeKind::Success);
    assert_eq!(
        serde_json::from_value::<EpisodeMetrics>(serde_json::to_value(&ok).expect("ser"))
            .expect("de"),
        ok
    );
    let mut crash = ep(0.0, 0, OutcomeKind::Crash);
    crash.comfort.comfortable = true;
    let s = Summary::of(&[ok, error, crash, ep(5.0, 1, OutcomeKind::Collision)]);
    assert_eq!(s.episodes, 4);
    assert_eq!((s.error, s.crash), (0.25, 0.25));
    assert_eq!((s.success, s.collision_rate), (0.5, 0.5));
    assert_eq!(s.dac, 0.5);
    assert_eq!(s.comfortable, 1.0);
    assert_eq!(s.route_progress, 0.75);
    assert_eq!(s.intervals["success"].n, 2);
}

/// A record written before a metric existed still reads: the metric is absent, not an error.
#[test]
fn a_record_without_a_later_metric_still_reads() {
    let mut json = serde_json::to_value(ep(3.0, 3, OutcomeKind::Success)).expect("ser");
    json.as_object_mut().expect("object").remove("comfort");
    let back: EpisodeMetrics = serde_json::from_value(json).expect("reads without comfort");
    assert_eq!(back.comfort, Comfort::default());
    assert_eq!(back.j_exec, Pooled { sum: 3.0, count: 3 });
}

#[test]
fn the_overshoot_is_kept_per_step_off_the_drivable_area_and_summed_over_episodes() {
    // Off at steps 2 and 3 of 4, 0.2 and 0.3 m beyond the lane's edge.
    let mut m = MetricsObserver::new(VehicleParams::mid_size_suv());
    drive(
        &mut m,
        4,
        |_| 0.0,
        |_| vec![c(0.0); 64],
        |k| 3.4 + k as f64,
        &[2, 3],
        vec![],
    );
    m.on_end(&summary(Outcome::Timeout, 100.0));
    let off = m.result.expect("result");
    assert_eq!(off.overshoot_m.count, 2);
    assert!((off.overshoot_m.mean().expect("mean") - 0.25).abs() < 1e-12);
    assert!((off.overshoot_max_m - 0.3).abs() < 1e-12);
    let on = EpisodeMetrics {
        dac_ok: true,
        steps: 4,
        ..EpisodeMetrics::not_run(OutcomeKind::Success, None)
    };
    let s = Summary::of(&[off.clone(), on.clone()]);
    assert_eq!(s.off_drivable_steps, Some(2.0 / 8.0));
    assert!((s.overshoot_mean_m.expect("mean") - 0.25).abs() < 1e-12);
    assert!((s.overshoot_max_mean_m.expect("max") - 0.3).abs() < 1e-12);
    // A record from before the overshoot was kept: off the area with no step counted.
    let old = EpisodeMetrics {
        overshoot_m: Pooled::default(),
        overshoot_max_m: 0.0,
        ..off
    };
    let s = Summary::of(&[old, on]);
    assert_eq!(s.off_drivable_steps, None);
    assert_eq!(s.overshoot_max_mean_m, None);
}
