//! The planner's compute time, counted in simulated time: a plan made from the observation at
//! step k is ready only `latency` later, and until then the previous plan goes on. Over one
//! 50 ms step the executed control is the time-weighted mix of what was active: with a latency
//! of D whole steps plus a fraction f of one, the step runs plan k-D-1's control D+1 for the
//! first f of the step and plan k-D's control D for the rest. (The vehicle models step 50 ms at
//! a time, so the switch inside a step is applied as that mix.) The episode's first plan counts
//! as ready at its start.
use std::collections::VecDeque;

use crate::protocol::DT_SECS;
use crate::sim::{Driver, DriverError, EpisodeStart, Observation, Plan};
use crate::vehicle::Control;

/// `inner` whose plans arrive `latency_secs` after the observation they came from.
#[derive(Debug)]
pub struct Delayed<D> {
    pub inner: D,
    pub latency_secs: f64,
    /// The last plans made, newest last: as many as the latency reaches back, plus one.
    recent: VecDeque<Plan>,
}

impl<D: Driver> Delayed<D> {
    pub fn new(inner: D, latency_ms: f64) -> Self {
        Self {
            inner,
            latency_secs: latency_ms.max(0.0) / 1000.0,
            recent: VecDeque::new(),
        }
    }

    /// Whole steps of delay and the fraction of one more.
    fn split(&self) -> (usize, f64) {
        let steps = self.latency_secs / DT_SECS;
        // Round away float noise, so that 50 ms is one step and not 0.999....
        let steps = (steps * 1e9).round() / 1e9;
        (steps.floor() as usize, steps - steps.floor())
    }
}

fn control_at(plan: &Plan, i: usize) -> Control {
    plan.controls
        .get(i)
        .or(plan.controls.last())
        .copied()
        .unwrap_or(Control {
            accel_mps2: 0.0,
            kappa_per_m: 0.0,
        })
}

impl<D: Driver> Driver for Delayed<D> {
    fn name(&self) -> &str {
        self.inner.name()
    }

    fn broken(&self) -> Option<&str> {
        self.inner.broken()
    }

    fn begin_episode(&mut self, start: &EpisodeStart<'_>) -> Result<(), DriverError> {
        self.recent.clear();
        self.inner.begin_episode(start)
    }

    fn plan(&mut self, obs: &Observation<'_>) -> Result<Plan, DriverError> {
        let fresh = self.inner.plan(obs)?;
        let (d, f) = self.split();
        if self.recent.is_empty() {
            // The first plan stands in for those made before the episode began.
            self.recent
                .extend(std::iter::repeat_n(fresh.clone(), d + 1));
        }
        self.recent.push_back(fresh);
        while self.recent.len() > d + 2 {
            self.recent.pop_front();
        }
        let n = self.recent.len();
        // Plan k-D is the (D+1)-th newest, plan k-D-1 the one before it.
        let active = &self.recent[n - 1 - d];
        let before = &self.recent[n - 2 - d];
        let (late, now) = (control_at(before, d + 1), control_at(active, d));
        let mixed = Control {
            accel_mps2: f * late.accel_mps2 + (1.0 - f) * now.accel_mps2,
            kappa_per_m: f * late.kappa_per_m + (1.0 - f) * now.kappa_per_m,
        };
        let mut controls = vec![mixed];
        controls.extend(active.controls.iter().skip(d + 1).copied());
        Ok(Plan {
            controls,
            raster: active.raster.clone(),
            intended: None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Plans whose controls tell the step they were made at (acceleration) and the index
    /// (curvature).
    #[derive(Debug, Default)]
    struct Stamped(u64);

    impl Driver for Stamped {
        fn name(&self) -> &str {
            "stamped"
        }
        fn begin_episode(&mut self, _start: &EpisodeStart<'_>) -> Result<(), DriverError> {
            Ok(())
        }
        fn plan(&mut self, _obs: &Observation<'_>) -> Result<Plan, DriverError> {
            let k = self.0 as f64;
            self.0 += 1;
            Ok(Plan::new(
                (0..64)
                    .map(|i| Control {
                        accel_mps2: k,
                        kappa_per_m: i as f64,
                    })
                    .collect(),
            ))
        }
    }

    fn executed(latency_ms: f64, steps: usize) -> Vec<(f64, f64)> {
        let map = crate::map::Map::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("sumo_nets/parma_street_01.net.xml"),
        )
        .expect("net");
        let route = crate::sim::EgoRoute::new(&map, &map_route(&map)).expect("route");
        let drivable = map.drivable_area();
        let params = crate::vehicle::VehicleParams::mid_size_suv();
        let ego = crate::vehicle::EgoState {
            x_m: 0.0,
            y_m: 0.0,
            heading_rad: 0.0,
            speed_mps: 0.0,
        };
        let frame = crate::traffic::TrafficFrame::default();
        let mut d = Delayed::new(Stamped::default(), latency_ms);
        (0..steps)
            .map(|k| {
                let obs = Observation {
                    step: k as u64,
                    time_secs: 0.0,
                    ego: &ego,
                    params: &params,
                    traffic: &frame,
                    route: &route,
                    progress_m: 0.0,
                    map: &map,
                    drivable: &drivable,
                };
                let c = d.plan(&obs).expect("plan").controls[0];
                (c.accel_mps2, c.kappa_per_m)
            })
            .collect()
    }

    fn map_route(map: &crate::map::Map) -> Vec<String> {
        let (from, to, _) = map.all_routes()[0];
        let lanes = map.route(from, to).expect("a route");
        let mut edges: Vec<String> = Vec::new();
        for l in &lanes.lanes {
            let e = map.edge(map.lane(*l).edge);
            if e.function == crate::map::EdgeFunction::Normal && edges.last() != Some(&e.sumo_id) {
                edges.push(e.sumo_id.clone());
            }
        }
        edges
    }

    #[test]
    fn a_plan_takes_effect_after_its_latency_and_the_previous_plan_fills_the_gap() {
        // No latency: each step runs its own plan's first control.
        assert_eq!(executed(0.0, 3), vec![(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]);
        // 100 ms: step k runs plan k-2's third control (the first plan before that).
        assert_eq!(
            executed(100.0, 4),
            vec![(0.0, 2.0), (0.0, 2.0), (0.0, 2.0), (1.0, 2.0)]
        );
        // 25 ms: half of plan k-1's second control, half of plan k's first.
        let e = executed(25.0, 3);
        assert_eq!(e[2], (1.5, 0.5));
    }
}
