//! Wires a scenario into an episode: its map and route, SUMO with its demand, the driver.
use std::path::Path;

use super::{Driver, EgoRoute, EpisodeContext, EpisodeSummary, Observer, run_episode};
use crate::map::Map;
use crate::runtime::Runtime;
use crate::scenario::Scenario;
use crate::traffic::{SumoProbe, SumoTraffic};
use crate::vehicle::{VehicleModel, VehicleParams};

#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error("{scenario}: no initial condition {init}: it has {count}, give --init 0 to {}", count.saturating_sub(1))]
    NoInit {
        scenario: String,
        init: usize,
        count: usize,
    },
    #[error("{scenario}: {cause}")]
    Route { scenario: String, cause: String },
    #[error(transparent)]
    Map(#[from] crate::map::MapError),
    #[error("{scenario}: SUMO failed to start: {cause}")]
    Start { scenario: String, cause: String },
}

/// A scenario loaded for episodes: its map and drivable area, ready to run any initial condition.
#[derive(Debug)]
pub struct LoadedScenario {
    /// The project root it was loaded from (its net; SUMO is started there).
    pub root: std::path::PathBuf,
    pub scenario: Scenario,
    pub map: Map,
    /// Level by level (one level on a flat net).
    pub drivable: crate::map::DrivableLevels,
}

/// Who plays an episode and who watches it: the driver, the ego's vehicle model, the observers,
/// and, for `explain`, a probe that reads SUMO after every step.
pub struct Cast<'a, 'o> {
    pub driver: &'a mut dyn Driver,
    pub vehicle: &'a mut dyn VehicleModel,
    pub observers: &'a mut [&'o mut dyn Observer],
    pub probe: Option<&'a mut dyn SumoProbe>,
}

impl<'a, 'o> Cast<'a, 'o> {
    pub fn unprobed(
        driver: &'a mut dyn Driver,
        vehicle: &'a mut dyn VehicleModel,
        observers: &'a mut [&'o mut dyn Observer],
    ) -> Self {
        Self {
            driver,
            vehicle,
            observers,
            probe: None,
        }
    }
}

impl std::fmt::Debug for Cast<'_, '_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Cast")
            .field("observers", &self.observers.len())
            .field("probe", &self.probe.is_some())
            .finish_non_exhaustive()
    }
}

impl LoadedScenario {
    pub fn load(root: &Path, scenario: Scenario) -> Result<Self, RunError> {
        let net = scenario.net_path(root);
        let map = Map::load(&net)?;
        let drivable = map.drivable_levels();
        let ls = Self {
            root: root.to_owned(),
            scenario,
            map,
            drivable,
        };
        // An endpoint that the net lacks would make its traffic vanish without a word.
        for (kind, list) in [
            ("entry", &ls.scenario.entries),
            ("exit", &ls.scenario.exits),
        ] {
            for p in list.iter() {
                let usable = ls.map.edge_by_name(&p.edge).is_some_and(|e| {
                    ls.map
                        .edge(e)
                        .lanes
                        .iter()
                        .any(|l| ls.map.lane(*l).for_vehicles)
                });
                if !usable {
                    return Err(RunError::Route {
                        scenario: ls.scenario.name.clone(),
                        cause: format!(
                            "{kind} {} names edge {:?}, which is no edge with a vehicle lane in {} (see `flowsim map routes --scenario {}`)",
                            p.id,
                            p.edge,
                            net.display(),
                            ls.scenario.name
                        ),
                    });
                }
            }
        }
        for (i, o) in ls.scenario.traffic.static_obstacles.iter().enumerate() {
            ls.check_obstacle(o, &format!("static obstacle {i}"))?;
        }
        for ic in &ls.scenario.initial_conditions {
            if let Some(o) = &ic.obstacle {
                ls.check_obstacle(o, &format!("initial condition {}'s obstacle", ic.index))?;
            }
        }
        Ok(ls)
    }

    fn check_obstacle(
        &self,
        o: &crate::scenario::StaticObstacleSpec,
        what: &str,
    ) -> Result<(), RunError> {
        if self
            .map
            .lane_by_name(&o.lane)
            .is_some_and(|l| self.map.lane(l).for_vehicles)
        {
            return Ok(());
        }
        Err(RunError::Route {
            scenario: self.scenario.name.clone(),
            cause: format!(
                "{what} names lane {:?}, which is no vehicle lane of {}",
                o.lane,
                self.scenario.net_path(&self.root).display()
            ),
        })
    }

    /// Initial condition `init` and its ego route.
    pub fn initial(
        &self,
        init: usize,
    ) -> Result<(&crate::scenario::InitialCondition, EgoRoute), RunError> {
        let s = &self.scenario;
        let ic = s.initial_conditions.get(init).ok_or(RunError::NoInit {
            scenario: s.name.clone(),
            init,
            count: s.initial_conditions.len(),
        })?;
        Ok((ic, self.route(&ic.route)?))
    }

    /// Runs initial condition `init` with `seed` (the condition's own seed when `None`).
    pub fn run(
        &self,
        rt: &Runtime,
        init: usize,
        seed: Option<u64>,
        driver: &mut dyn Driver,
        vehicle: &mut dyn VehicleModel,
        observers: &mut [&mut dyn Observer],
    ) -> Result<EpisodeSummary, RunError> {
        let cast = Cast::unprobed(driver, vehicle, observers);
        self.run_init(rt, init, seed, cast)
    }

    fn run_init(
        &self,
        rt: &Runtime,
        init: usize,
        seed: Option<u64>,
        cast: Cast<'_, '_>,
    ) -> Result<EpisodeSummary, RunError> {
        let (ic, route) = self.initial(init)?;
        let ic = crate::scenario::InitialCondition {
            seed: seed.unwrap_or(ic.seed),
            ..ic.clone()
        };
        self.run_ic_probed(rt, &ic, &route, cast)
    }

    /// The ego route of one of this scenario's routes.
    pub fn route(&self, name: &str) -> Result<EgoRoute, RunError> {
        let s = &self.scenario;
        let spec = s.route(name).ok_or_else(|| RunError::Route {
            scenario: s.name.clone(),
            cause: format!("unknown route {name}"),
        })?;
        EgoRoute::new(&self.map, &spec.edges).map_err(|cause| RunError::Route {
            scenario: s.name.clone(),
            cause,
        })
    }

    /// Runs any initial condition (a fixed one, or one drawn for data collection) on `route`.
    pub fn run_ic(
        &self,
        rt: &Runtime,
        ic: &crate::scenario::InitialCondition,
        route: &EgoRoute,
        driver: &mut dyn Driver,
        vehicle: &mut dyn VehicleModel,
        observers: &mut [&mut dyn Observer],
    ) -> Result<EpisodeSummary, RunError> {
        let cast = Cast::unprobed(driver, vehicle, observers);
        self.run_ic_probed(rt, ic, route, cast)
    }

    /// [`run`](Self::run) with `cast`'s probe reading SUMO after every step (`explain`); the
    /// episode plays as it does unprobed.
    pub fn run_probed(
        &self,
        rt: &Runtime,
        init: usize,
        seed: Option<u64>,
        cast: Cast<'_, '_>,
    ) -> Result<EpisodeSummary, RunError> {
        self.run_init(rt, init, seed, cast)
    }

    fn run_ic_probed(
        &self,
        rt: &Runtime,
        ic: &crate::scenario::InitialCondition,
        route: &EgoRoute,
        cast: Cast<'_, '_>,
    ) -> Result<EpisodeSummary, RunError> {
        let Cast {
            driver,
            vehicle,
            observers,
            probe,
        } = cast;
        let root = self.root.as_path();
        // An initial condition's own obstacle joins the scenario's for this episode only.
        let with_obstacle;
        let s = match &ic.obstacle {
            Some(o) => {
                self.check_obstacle(o, "the initial condition's obstacle")?;
                let mut s = self.scenario.clone();
                s.traffic.static_obstacles.push(o.clone());
                with_obstacle = s;
                &with_obstacle
            }
            None => &self.scenario,
        };
        let seed = ic.seed;
        let horizon = ic.spawn_time_secs + super::SPAWN_WAIT_SECS + s.max_duration_secs + 5.0;
        let traffic = SumoTraffic::start(rt, root, s, &self.map, seed, horizon).map_err(|e| {
            RunError::Start {
                scenario: s.name.clone(),
                cause: e.to_string(),
            }
        })?;
        let ctx = EpisodeContext {
            scenario: s,
            map: &self.map,
            route,
            params: VehicleParams::mid_size_suv(),
            drivable: &self.drivable,
        };
        let summary = match probe {
            Some(probe) => {
                let mut probed = crate::traffic::Probed { traffic, probe };
                run_episode(&ctx, ic, seed, &mut probed, driver, vehicle, observers)
            }
            None => {
                let mut traffic = traffic;
                run_episode(&ctx, ic, seed, &mut traffic, driver, vehicle, observers)
            }
        };
        Ok(summary)
    }
}
