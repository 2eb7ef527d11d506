//! Background traffic: what the ego sees of the other participants, and the backend that moves
//! them. `sumo` wraps libsumo and is the only place that touches pyo3; `demand` turns a
//! scenario's traffic spec into SUMO demand.
pub mod crash;
pub mod demand;
pub mod sumo;

use std::path::PathBuf;

use crate::geom::{OrientedBox, Vec2, heading_vec, v2};
use crate::map::Map;
use crate::runtime::Runtime;
use crate::scenario::Scenario;
pub use sumo::{
    EgoView, PersonView, Sumo, SumoConfig, SumoError, SumoView, VehicleView, libsumo_version,
};

#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum AgentClass {
    Car,
    Truck,
    Bus,
    Motorcycle,
    Bicycle,
    Pedestrian,
    Static,
}

names!(AgentClass {
    Car => "car",
    Truck => "truck",
    Bus => "bus",
    Motorcycle => "motorcycle",
    Bicycle => "bicycle",
    Pedestrian => "pedestrian",
    Static => "static",
});

impl AgentClass {
    fn from_sumo(vclass: &str, type_id: &str) -> AgentClass {
        if type_id.starts_with(demand::STATIC_PREFIX) {
            return AgentClass::Static;
        }
        match vclass {
            "truck" | "trailer" | "delivery" => AgentClass::Truck,
            "bus" | "coach" => AgentClass::Bus,
            "motorcycle" | "moped" => AgentClass::Motorcycle,
            "bicycle" => AgentClass::Bicycle,
            "pedestrian" => AgentClass::Pedestrian,
            _ => AgentClass::Car,
        }
    }
}

/// One traffic participant, in the world frame, with its centre (not SUMO's front bumper).
#[derive(Debug, Clone, PartialEq)]
pub struct Agent {
    pub id: String,
    pub class: AgentClass,
    pub center: Vec2,
    pub heading_rad: f64,
    pub speed_mps: f64,
    pub length_m: f64,
    pub width_m: f64,
    /// Elevation, m: 0 on a flat net.
    pub z_m: f64,
}

impl Agent {
    pub fn footprint(&self) -> OrientedBox {
        OrientedBox {
            center: self.center,
            heading_rad: self.heading_rad,
            length_m: self.length_m,
            width_m: self.width_m,
        }
    }
}

/// How long a background car takes to move one lane across, s (SUMO's
/// `--lanechange.duration`).
pub const LANE_CHANGE_SECS: &str = "3";

/// How long a background vehicle may stand at the head of a lane, with no red light ahead,
/// before flowsim takes it out, s. A gridlock of SUMO's own making on a real junction otherwise
/// holds the ego for the whole episode. SUMO's own remedy, `--time-to-teleport`, is off: it
/// teleports the ego too when the ego waits at the head of a lane.
pub const GRIDLOCK_AFTER_SECS: f64 = 60.0;

/// How often flowsim looks for a gridlock, in steps (1 s).
const GRIDLOCK_CHECK_STEPS: u64 = 20;

/// SUMO's navigational angle (degrees, clockwise from north) as a heading (radians,
/// counter-clockwise from east).
pub fn heading_from_nav_deg(angle_deg: f64) -> f64 {
    let h = (90.0 - angle_deg).to_radians();
    h.sin().atan2(h.cos())
}

pub fn nav_deg_from_heading(heading_rad: f64) -> f64 {
    (90.0 - heading_rad.to_degrees()).rem_euclid(360.0)
}

/// A light's state for each controlled link (SUMO letters r y g G s u o O by linkIndex).
#[derive(Debug, Clone, PartialEq)]
pub struct LightState {
    pub tl_id: String,
    /// SUMO's state letters, one per link index.
    pub state: String,
}

impl LightState {
    /// The signal link `link_index` shows (dark past the end of the state string).
    pub fn signal(&self, link_index: usize) -> SignalState {
        self.state
            .chars()
            .nth(link_index)
            .map_or(SignalState::Dark, SignalState::from_letter)
    }
}

/// What a traffic light shows one link, grouped the way a driver (and the raster) reads SUMO's
/// letters: r/R red, u red-yellow and s (stop, then go) hold the car at the line; y/Y yellow;
/// G a protected green; g a permissive green (yield to oncoming traffic and crossers); o/O and
/// anything else, dark.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SignalState {
    Stop,
    Yellow,
    Green,
    PermissiveGreen,
    Dark,
}

impl SignalState {
    pub fn from_letter(letter: char) -> Self {
        match letter {
            'r' | 'R' | 's' | 'u' => SignalState::Stop,
            'y' | 'Y' => SignalState::Yellow,
            'G' => SignalState::Green,
            'g' => SignalState::PermissiveGreen,
            _ => SignalState::Dark,
        }
    }

    /// The state link `link_index` of light `tl_id` shows in `lights` (dark where the light is
    /// not reported).
    pub fn of(lights: &[LightState], tl_id: &str, link_index: usize) -> Self {
        lights
            .iter()
            .find(|l| l.tl_id == tl_id)
            .map_or(SignalState::Dark, |l| l.signal(link_index))
    }
}

/// What the traffic looks like after a step.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TrafficFrame {
    pub time_secs: f64,
    /// Everyone but the ego, sorted by id.
    pub agents: Vec<Agent>,
    /// The ego as SUMO placed it, once inserted.
    pub ego: Option<Agent>,
    pub lights: Vec<LightState>,
    /// SUMO's own collision records (collider, victim), kept for reference.
    pub sumo_collisions: Vec<(String, String)>,
}

impl TrafficFrame {
    /// The frame as a car at elevation `z_m` meets it: without those on a bridge above or a road
    /// below. Borrowed when nobody is on another level (always on a flat net).
    pub fn on_level(&self, z_m: f64) -> std::borrow::Cow<'_, TrafficFrame> {
        let meets = |a: &Agent| crate::map::same_level(a.z_m, z_m);
        if self.agents.iter().all(meets) {
            return std::borrow::Cow::Borrowed(self);
        }
        std::borrow::Cow::Owned(TrafficFrame {
            time_secs: self.time_secs,
            agents: self.agents.iter().filter(|a| meets(a)).cloned().collect(),
            ego: self.ego.clone(),
            lights: self.lights.clone(),
            sumo_collisions: self.sumo_collisions.clone(),
        })
    }
}

/// Where flowsim puts the ego before the next step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EgoPlacement {
    pub center: Vec2,
    pub heading_rad: f64,
    pub speed_mps: f64,
    pub length_m: f64,
    pub width_m: f64,
}

/// How far ahead a vehicle SUMO has just inserted may not reach the ego, s.
pub const INSERTION_REACH_SECS: f64 = 1.0;

/// Whether `a`, moving on at its speed along its heading, meets `ego` within
/// [`INSERTION_REACH_SECS`] (checked every 0.25 s, and where it stands).
pub fn reaches(a: &Agent, ego: &OrientedBox) -> bool {
    (0..=4).any(|k| {
        let t = INSERTION_REACH_SECS * k as f64 / 4.0;
        let mut b = a.footprint();
        b.center += heading_vec(a.heading_rad) * (a.speed_mps * t);
        b.intersects(ego)
    })
}

/// A traffic simulation the episode loop drives one 50 ms step at a time.
pub trait TrafficBackend {
    /// Adds the ego on its full route (SUMO edge ids) at `placement`.
    fn spawn_ego(&mut self, edges: &[String], placement: &EgoPlacement) -> Result<(), SumoError>;
    /// Moves the ego (if spawned) to `placement`, advances one step and observes.
    fn step(&mut self, ego: Option<&EgoPlacement>) -> Result<&TrafficFrame, SumoError>;
    fn frame(&self) -> &TrafficFrame;
    /// What the traffic simulation reported so far (SUMO's errors and warnings), oldest first.
    fn messages(&self) -> Vec<String> {
        Vec::new()
    }
}

pub const EGO_ID: &str = "ego";

/// Reads SUMO after each step, read-only: `explain`'s record of what SUMO knew.
pub trait SumoProbe {
    fn after_step(&mut self, sumo: &Sumo, frame: &TrafficFrame);
}

/// SUMO traffic with a probe that reads it after every step; the episode plays as without one.
pub struct Probed<'p> {
    pub traffic: SumoTraffic,
    pub probe: &'p mut dyn SumoProbe,
}

impl std::fmt::Debug for Probed<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Probed")
            .field("traffic", &self.traffic)
            .finish_non_exhaustive()
    }
}

impl TrafficBackend for Probed<'_> {
    fn spawn_ego(&mut self, edges: &[String], placement: &EgoPlacement) -> Result<(), SumoError> {
        self.traffic.spawn_ego(edges, placement)
    }

    fn step(&mut self, ego: Option<&EgoPlacement>) -> Result<&TrafficFrame, SumoError> {
        self.traffic.step(ego)?;
        self.probe
            .after_step(&self.traffic.sumo, &self.traffic.frame);
        Ok(&self.traffic.frame)
    }

    fn frame(&self) -> &TrafficFrame {
        self.traffic.frame()
    }

    fn messages(&self) -> Vec<String> {
        self.traffic.messages()
    }
}

/// SUMO through libsumo with a scenario's demand.
#[derive(Debug)]
pub struct SumoTraffic {
    sumo: Sumo,
    /// flowsim's own roadside obstacles, added to every frame.
    statics: Vec<Agent>,
    frame: TrafficFrame,
    ego_spawned: bool,
    /// The ego's footprint as last placed.
    ego_box: Option<OrientedBox>,
    /// Every agent id seen in an earlier frame: the others are this step's insertions.
    seen: std::collections::HashSet<String>,
    /// What flowsim took out of SUMO's insertions and what SUMO teleported, for the episode's
    /// messages.
    refused: Vec<String>,
    teleported: Vec<String>,
    steps: u64,
    /// The episode's SUMO inputs when no scratch folder is set ([`crash::set_scratch_dir`]).
    _demand_dir: Option<tempfile::TempDir>,
    pub demand_file: PathBuf,
    /// SUMO's messages (instead of stderr), for the episode's summary.
    error_log: PathBuf,
}

impl SumoTraffic {
    /// Starts SUMO on the scenario's net with the episode's demand (seeded) for `horizon_secs`.
    pub fn start(
        rt: &Runtime,
        root: &std::path::Path,
        scenario: &Scenario,
        map: &Map,
        seed: u64,
        horizon_secs: f64,
    ) -> Result<Self, SumoError> {
        let (temp, dir) = match crash::scratch_dir() {
            Some(d) => {
                // A new episode: the last one's inputs and log go.
                if d.exists() {
                    std::fs::remove_dir_all(&d)
                        .map_err(|e| SumoError::Sumo(format!("{}: {e}", d.display())))?;
                }
                std::fs::create_dir_all(&d)
                    .map_err(|e| SumoError::Sumo(format!("{}: {e}", d.display())))?;
                (None, d)
            }
            None => {
                let t = tempfile::Builder::new()
                    .prefix("flowsim-demand-")
                    .tempdir()
                    .map_err(|e| SumoError::Sumo(format!("temp dir: {e}")))?;
                let d = t.path().to_owned();
                (Some(t), d)
            }
        };
        let demand_file = dir.join(format!("{}.rou.xml", scenario.name));
        std::fs::write(
            &demand_file,
            demand::demand_xml(scenario, map, seed, horizon_secs),
        )
        .map_err(|e| SumoError::Sumo(format!("{}: {e}", demand_file.display())))?;
        let error_log = dir.join(crash::MESSAGES);
        let net_file = scenario.net_path(root);
        let episode = crash::ScratchEpisode {
            scenario: scenario.name.clone(),
            seed,
            net_file: std::path::absolute(&net_file).unwrap_or_else(|_| net_file.clone()),
        };
        std::fs::write(
            dir.join(crash::EPISODE),
            serde_json::to_string_pretty(&episode).expect("serializes"),
        )
        .map_err(|e| SumoError::Sumo(format!("{}: {e}", dir.display())))?;
        let mut config = SumoConfig::new(net_file, seed);
        config.route_files.push(demand_file.clone());
        config.message_log = Some(error_log.clone());
        config.command_log = Some(dir.join(crash::COMMANDS));
        config.extra_args.extend(
            [
                "--ignore-route-errors",
                "true",
                "--no-warnings",
                "true",
                // Without it SUMO moves a car a whole lane sideways in one step: cut-ins, the
                // paper's main failure mode, would arrive without warning.
                "--lanechange.duration",
                LANE_CHANGE_SECS,
                "--time-to-teleport",
                "-1",
            ]
            .map(str::to_owned),
        );
        let mut sumo = Sumo::start(rt, &config)?;
        if let Some(step) = crash::test_crash_step(&scenario.name, seed) {
            sumo.crash_at_step(step)?;
        }
        let statics = demand::roadside_obstacles(scenario, map);
        Ok(Self {
            sumo,
            statics,
            frame: TrafficFrame::default(),
            ego_spawned: false,
            ego_box: None,
            seen: std::collections::HashSet::new(),
            refused: Vec::new(),
            teleported: Vec::new(),
            steps: 0,
            _demand_dir: temp,
            demand_file,
            error_log,
        })
    }

    pub fn sumo(&mut self) -> &mut Sumo {
        &mut self.sumo
    }

    fn place(&mut self, p: &EgoPlacement) -> Result<(), SumoError> {
        self.ego_box = Some(OrientedBox {
            center: p.center,
            heading_rad: p.heading_rad,
            length_m: p.length_m,
            width_m: p.width_m,
        });
        let front = p.center + heading_vec(p.heading_rad) * (p.length_m / 2.0);
        self.sumo.move_ego(
            EGO_ID,
            front.x,
            front.y,
            nav_deg_from_heading(p.heading_rad),
            p.speed_mps,
        )
    }

    /// SUMO inserts a step's departures before flowsim's move of the ego takes effect, so in the
    /// ego's first steps, and wherever an entry lane meets the ego's, it could put a car onto
    /// the ego or close enough behind or beside it to hit it within a second. Such a vehicle is
    /// taken out again before anyone sees it, and the episode's messages say so.
    fn refuse_insertions_onto_ego(&mut self) -> Result<(), SumoError> {
        let Some(ego) = self.ego_box.filter(|_| self.ego_spawned) else {
            return Ok(());
        };
        let refused: Vec<String> = self
            .frame
            .agents
            .iter()
            .filter(|a| {
                a.class != AgentClass::Static
                    && a.class != AgentClass::Pedestrian
                    && !self.seen.contains(&a.id)
                    && reaches(a, &ego)
            })
            .map(|a| a.id.clone())
            .collect();
        for id in &refused {
            self.sumo.remove_vehicle(id)?;
            self.refused.push(format!(
                "flowsim removed {id}, which SUMO inserted at t={:.2} s where it would reach the ego within {INSERTION_REACH_SECS} s",
                self.frame.time_secs
            ));
        }
        self.frame.agents.retain(|a| !refused.contains(&a.id));
        Ok(())
    }

    /// Each teleport goes into the episode's messages. The ego is flowsim's to move: SUMO
    /// teleporting it would be a co-simulation fault, so the episode ends with an error.
    fn record_teleports(&mut self) -> Result<(), SumoError> {
        for id in std::mem::take(&mut self.teleported) {
            if id == EGO_ID {
                return Err(SumoError::Sumo(format!(
                    "SUMO teleported the ego at t={:.2} s; flowsim alone moves it",
                    self.frame.time_secs
                )));
            }
            self.refused.push(format!(
                "SUMO teleported {id} at t={:.2} s",
                self.frame.time_secs
            ));
        }
        Ok(())
    }

    fn clear_gridlock(&mut self) -> Result<(), SumoError> {
        self.steps += 1;
        if !self.steps.is_multiple_of(GRIDLOCK_CHECK_STEPS) {
            return Ok(());
        }
        let removed = self.sumo.clear_gridlock(EGO_ID, GRIDLOCK_AFTER_SECS)?;
        for (id, lane, waited_secs) in &removed {
            self.refused.push(format!(
                "flowsim removed {id} at t={:.2} s: it had stood {waited_secs:.1} s at the head of {lane} with no red light ahead (a gridlock)",
                self.frame.time_secs
            ));
        }
        self.frame
            .agents
            .retain(|a| !removed.iter().any(|(id, _, _)| *id == a.id));
        Ok(())
    }

    fn observe(&mut self) -> Result<(), SumoError> {
        let raw = self.sumo.observe()?;
        self.teleported = raw.teleported;
        let mut agents = Vec::with_capacity(raw.agents.len());
        let mut ego = None;
        for (id, m) in raw.agents {
            let Some(info) = self.sumo.agent_info(&id) else {
                continue;
            };
            let heading_rad = heading_from_nav_deg(m.angle_deg);
            let center =
                v2(m.front_x_m, m.front_y_m) - heading_vec(heading_rad) * (info.length_m / 2.0);
            let agent = Agent {
                class: AgentClass::from_sumo(&info.vclass, &info.type_id),
                id,
                center,
                heading_rad,
                speed_mps: m.speed_mps,
                length_m: info.length_m,
                width_m: info.width_m,
                z_m: m.z_m,
            };
            if agent.id == EGO_ID {
                ego = Some(agent);
            } else {
                agents.push(agent);
            }
        }
        agents.extend(self.statics.iter().cloned());
        agents.sort_by(|a, b| a.id.cmp(&b.id));
        self.frame = TrafficFrame {
            time_secs: raw.time_secs,
            agents,
            ego,
            lights: raw
                .tls
                .into_iter()
                .map(|(tl_id, state)| LightState { tl_id, state })
                .collect(),
            sumo_collisions: raw.collisions,
        };
        Ok(())
    }
}

impl TrafficBackend for SumoTraffic {
    fn spawn_ego(&mut self, edges: &[String], placement: &EgoPlacement) -> Result<(), SumoError> {
        self.sumo.add_ego(
            EGO_ID,
            "ego_route",
            edges,
            demand::EGO_TYPE,
            placement.speed_mps,
        )?;
        self.ego_spawned = true;
        self.place(placement)
    }

    fn step(&mut self, ego: Option<&EgoPlacement>) -> Result<&TrafficFrame, SumoError> {
        if let (true, Some(p)) = (self.ego_spawned, ego) {
            self.place(p)?;
        }
        self.sumo.step()?;
        self.observe()?;
        self.record_teleports()?;
        self.clear_gridlock()?;
        self.refuse_insertions_onto_ego()?;
        for a in &self.frame.agents {
            if !self.seen.contains(&a.id) {
                self.seen.insert(a.id.clone());
            }
        }
        Ok(&self.frame)
    }

    fn frame(&self) -> &TrafficFrame {
        &self.frame
    }

    fn messages(&self) -> Vec<String> {
        let mut out: Vec<String> = std::fs::read_to_string(&self.error_log)
            .map(|t| {
                t.lines()
                    .filter(|l| !l.trim().is_empty())
                    .map(str::to_owned)
                    .collect()
            })
            .unwrap_or_default();
        out.extend(self.refused.iter().cloned());
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agent_class_names_are_serdes_and_parse_back() {
        for c in AgentClass::ALL {
            let json = serde_json::to_string(&c).expect("json");
            assert_eq!(json, format!("\"{}\"", c.as_str()));
            assert_eq!(c.as_str().parse::<AgentClass>().ok(), Some(c));
        }
        assert!("tram".parse::<AgentClass>().is_err());
    }

    #[test]
    fn signal_letters_group_as_a_driver_reads_them() {
        let states: Vec<SignalState> = "rRsuyYGgoOx"
            .chars()
            .map(SignalState::from_letter)
            .collect();
        use SignalState::*;
        assert_eq!(
            states,
            [
                Stop,
                Stop,
                Stop,
                Stop,
                Yellow,
                Yellow,
                Green,
                PermissiveGreen,
                Dark,
                Dark,
                Dark
            ]
        );
        let light = LightState {
            tl_id: "j".into(),
            state: "rG".into(),
        };
        assert_eq!(light.signal(1), Green);
        assert_eq!(light.signal(5), Dark);
        assert_eq!(SignalState::of(&[light], "other", 0), Dark);
    }

    #[test]
    fn navigational_angles_convert_both_ways() {
        assert!(
            (heading_from_nav_deg(0.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-12,
            "north"
        );
        assert!(heading_from_nav_deg(90.0).abs() < 1e-12, "east");
        assert!(
            (nav_deg_from_heading(std::f64::consts::PI) - 270.0).abs() < 1e-9,
            "west"
        );
        for a in [0.0, 45.0, 170.0, 265.0, 359.0] {
            assert!((nav_deg_from_heading(heading_from_nav_deg(a)) - a).abs() < 1e-9);
        }
    }
}
