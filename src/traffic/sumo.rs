//! SUMO in-process through libsumo, driven from Rust with pyo3. This is the only file in flowsim
//! that touches pyo3: everything above it sees plain Rust types.
//!
//! libsumo allows one simulation per process and never releases the GIL, so parallel episodes
//! run in worker processes; [`Sumo::start`] refuses a second live simulation.
use std::path::{Path, PathBuf};
use std::sync::Once;
use std::sync::atomic::{AtomicBool, Ordering};

use pyo3::prelude::*;
use pyo3::types::PyList;

use crate::runtime::Runtime;

#[derive(Debug, thiserror::Error)]
pub enum SumoError {
    #[error("SUMO: {0}")]
    Sumo(String),
    #[error("a SUMO simulation is already running in this process (libsumo allows one)")]
    AlreadyRunning,
    #[error("the SUMO simulation is closed")]
    Closed,
}

impl From<PyErr> for SumoError {
    fn from(err: PyErr) -> Self {
        // One line: libsumo's exceptions carry the cause in their message.
        let msg = Python::attach(|py| err.value(py).to_string());
        SumoError::Sumo(
            msg.lines()
                .next()
                .unwrap_or("unknown libsumo error")
                .trim()
                .to_owned(),
        )
    }
}

/// How to start SUMO on a net.
#[derive(Debug, Clone)]
pub struct SumoConfig {
    pub net_file: PathBuf,
    pub route_files: Vec<PathBuf>,
    pub step_length_secs: f64,
    pub seed: u64,
    /// Further SUMO options, each already split into its own argument.
    pub extra_args: Vec<String>,
    /// Where SUMO's messages go instead of stderr (see [`Sumo::start`]); `None`: stderr.
    pub message_log: Option<PathBuf>,
    /// Where every call into libsumo is written as a Python script that replays the episode in
    /// plain SUMO, the net and route files named by their file names (see [`super::crash`]).
    pub command_log: Option<PathBuf>,
}

impl SumoConfig {
    pub fn new(net_file: impl Into<PathBuf>, seed: u64) -> Self {
        Self {
            net_file: net_file.into(),
            route_files: Vec::new(),
            step_length_secs: crate::protocol::DT_SECS,
            seed,
            extra_args: Vec::new(),
            message_log: None,
            command_log: None,
        }
    }

    /// The arguments with the net and route files named by their file names alone: what the
    /// command log starts SUMO with, from a folder that holds copies of them.
    fn portable_args(&self) -> Vec<String> {
        let name = |p: &Path| {
            p.file_name().map_or_else(
                || p.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            )
        };
        Self {
            net_file: PathBuf::from(name(&self.net_file)),
            route_files: self
                .route_files
                .iter()
                .map(|p| PathBuf::from(name(p)))
                .collect(),
            ..self.clone()
        }
        .args()
    }

    fn args(&self) -> Vec<String> {
        let mut args = vec![
            "sumo".to_owned(),
            "--net-file".to_owned(),
            self.net_file.display().to_string(),
            "--step-length".to_owned(),
            format!("{}", self.step_length_secs),
            "--seed".to_owned(),
            // SUMO's seed is a 32-bit int.
            (self.seed % i32::MAX as u64).to_string(),
            // Our own oriented-box check is the truth; SUMO's records are kept for reference.
            "--collision.action".to_owned(),
            "warn".to_owned(),
            "--collision.check-junctions".to_owned(),
            "true".to_owned(),
            "--collision.mingap-factor".to_owned(),
            "0".to_owned(),
            "--no-step-log".to_owned(),
            "true".to_owned(),
            "--duration-log.disable".to_owned(),
            "true".to_owned(),
        ];
        if !self.route_files.is_empty() {
            let files: Vec<String> = self
                .route_files
                .iter()
                .map(|p| p.display().to_string())
                .collect();
            args.push("--route-files".to_owned());
            args.push(files.join(","));
        }
        args.extend(self.extra_args.iter().cloned());
        args
    }
}

static PYTHON_READY: Once = Once::new();
static RUNNING: AtomicBool = AtomicBool::new(false);

/// Makes the venv importable in the embedded interpreter and points SUMO at its data.
fn prepare_python(rt: &Runtime) -> PyResult<()> {
    let mut result = Ok(());
    PYTHON_READY.call_once(|| {
        result = Python::attach(|py| {
            let sys = py.import("sys")?;
            let path = sys.getattr("path")?.cast_into::<PyList>()?;
            path.insert(0, rt.site_packages.display().to_string())?;
            let environ = py.import("os")?.getattr("environ")?;
            environ.set_item("SUMO_HOME", rt.sumo_home.display().to_string())?;
            Ok(())
        });
    });
    result
}

fn libsumo(py: Python<'_>) -> PyResult<Bound<'_, PyModule>> {
    py.import("libsumo")
}

static HELPER: std::sync::OnceLock<Py<PyModule>> = std::sync::OnceLock::new();

/// The per-step helper (`sumo_helper.py`), compiled once per process.
fn helper(py: Python<'_>) -> PyResult<Bound<'_, PyModule>> {
    if let Some(m) = HELPER.get() {
        return Ok(m.bind(py).clone());
    }
    let code = std::ffi::CString::new(include_str!("sumo_helper.py"))
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
    let module = PyModule::from_code(py, &code, c"flowsim_sumo_helper.py", c"flowsim_sumo_helper")?;
    let _ = HELPER.set(module.clone().unbind());
    Ok(module)
}

/// Facts about an agent that do not change: vClass, vType, length and width (m).
#[derive(Debug, Clone, PartialEq)]
pub struct AgentInfo {
    pub vclass: String,
    pub type_id: String,
    pub length_m: f64,
    pub width_m: f64,
}

/// One agent this step: front-bumper x, y and z (network frame, m), navigational angle (degrees
/// clockwise from north) and speed (m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RawMotion {
    pub front_x_m: f64,
    pub front_y_m: f64,
    pub z_m: f64,
    pub angle_deg: f64,
    pub speed_mps: f64,
}

/// Everything one step's observation needs, from one call.
#[derive(Debug, Clone, Default)]
pub struct RawFrame {
    pub time_secs: f64,
    /// Vehicles then persons, in SUMO's order.
    pub agents: Vec<(String, RawMotion)>,
    /// (tlLogic id, state letters by linkIndex), sorted by id.
    pub tls: Vec<(String, String)>,
    /// SUMO's own collision records this step: (collider, victim).
    pub collisions: Vec<(String, String)>,
    /// The vehicles SUMO began to teleport this step (out of a jam, sorted).
    pub teleported: Vec<String>,
}

/// What SUMO itself holds about the ego and the agents near it ([`Sumo::view`]): the record that
/// `explain` reads to say who knew what before a collision.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SumoView {
    pub time_secs: f64,
    /// `None` before the ego is inserted.
    pub ego: Option<EgoView>,
    /// Vehicles within the radius, sorted by id.
    pub vehicles: Vec<VehicleView>,
    /// Persons within the radius, sorted by id.
    pub persons: Vec<PersonView>,
}

/// Where SUMO holds the ego.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EgoView {
    /// SUMO's lane id (`:junction_k_i` inside a junction).
    pub lane: String,
    pub lane_pos_m: f64,
    /// SUMO's front-bumper centre, network frame.
    pub front_x_m: f64,
    pub front_y_m: f64,
    /// SUMO's lateral offset of the ego from its lane's centre (left positive), m: 0 without
    /// sublanes, whatever moveToXY was given.
    pub lateral_m: f64,
    /// The vehicles SUMO lists as the ego's junction foes within 60 m.
    pub junction_foes: Vec<String>,
}

/// A vehicle as SUMO drives it: its lane, its leader and its junction foes within 60 m.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct VehicleView {
    pub id: String,
    pub lane: String,
    pub lane_pos_m: f64,
    pub speed_mps: f64,
    pub waiting_secs: f64,
    /// (leader id, gap m): whom it follows.
    pub leader: Option<(String, f64)>,
    pub junction_foes: Vec<String>,
}

/// A person as SUMO walks it: on a sidewalk lane, a crossing (`:junction_cK_0`) or a walking
/// area (`:junction_wK_0`).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PersonView {
    pub id: String,
    pub lane: String,
    pub lane_pos_m: f64,
    pub speed_mps: f64,
    pub waiting_secs: f64,
    /// On an internal lane (a crossing): the internal lanes SUMO holds as its foes, the lanes
    /// whose vehicles the person waits for.
    pub lane_internal_foes: Option<Vec<String>>,
}

type NewInfo = Vec<(String, String, String, f64, f64)>;
type ObserveTuple = (
    f64,
    Vec<String>,
    Vec<f64>,
    NewInfo,
    Vec<String>,
    Vec<f64>,
    NewInfo,
    Vec<String>,
    Vec<String>,
    Vec<(String, String)>,
    Vec<String>,
);

fn motions(ids: Vec<String>, vals: &[f64], out: &mut Vec<(String, RawMotion)>) {
    for (id, v) in ids.into_iter().zip(vals.chunks_exact(5)) {
        out.push((
            id,
            RawMotion {
                front_x_m: v[0],
                front_y_m: v[1],
                z_m: v[2],
                angle_deg: v[3],
                speed_mps: v[4],
            },
        ));
    }
}

/// The SUMO version as libsumo reports it ("SUMO 1.28.0" -> "1.28.0"). Needs no simulation.
pub fn libsumo_version(rt: &Runtime) -> Result<String, SumoError> {
    prepare_python(rt)?;
    Python::attach(|py| {
        let (_api, text): (i64, String) = libsumo(py)?.call_method0("getVersion")?.extract()?;
        Ok(text.trim_start_matches("SUMO ").to_owned())
    })
}

/// One running SUMO simulation. Closed on drop.
#[derive(Debug)]
pub struct Sumo {
    open: bool,
    net_file: PathBuf,
    /// Static facts of every agent seen, sent once by the helper.
    info: std::collections::HashMap<String, AgentInfo>,
}

impl Sumo {
    pub fn start(rt: &Runtime, config: &SumoConfig) -> Result<Self, SumoError> {
        prepare_python(rt)?;
        if RUNNING.swap(true, Ordering::SeqCst) {
            return Err(SumoError::AlreadyRunning);
        }
        let started = Python::attach(|py| -> PyResult<()> {
            let h = helper(py)?;
            h.call_method0("reset")?;
            let log = config.message_log.as_ref().map(|p| p.display().to_string());
            h.call_method1("set_log", (log,))?;
            let record = config
                .command_log
                .as_ref()
                .map(|p| (p.display().to_string(), config.portable_args()));
            match record {
                Some((path, args)) => h.call_method1("record", (path, args))?,
                None => h.call_method1("record", (None::<String>, None::<Vec<String>>))?,
            };
            h.call_method1("start", (config.args(),))?;
            Ok(())
        });
        if let Err(err) = started {
            RUNNING.store(false, Ordering::SeqCst);
            // libsumo's exception says only "Process Error"; SUMO's reason is in its messages.
            let SumoError::Sumo(what) = SumoError::from(err) else {
                unreachable!("a Python error converts to SumoError::Sumo")
            };
            let said: Vec<String> = config
                .message_log
                .as_ref()
                .and_then(|p| std::fs::read_to_string(p).ok())
                .map(|log| {
                    log.lines()
                        .filter(|l| l.starts_with("Error:"))
                        .map(|l| l.trim().to_owned())
                        .collect()
                })
                .unwrap_or_default();
            let reason = if said.is_empty() {
                String::new()
            } else {
                format!("; SUMO said: {}", said.join(" / "))
            };
            return Err(SumoError::Sumo(format!(
                "{what} (net {}){reason}",
                config.net_file.display()
            )));
        }
        Ok(Self {
            open: true,
            net_file: config.net_file.clone(),
            info: std::collections::HashMap::new(),
        })
    }

    pub fn net_file(&self) -> &Path {
        &self.net_file
    }

    fn call<T>(
        &self,
        f: impl for<'py> FnOnce(&Bound<'py, PyModule>) -> PyResult<T>,
    ) -> Result<T, SumoError> {
        if !self.open {
            return Err(SumoError::Closed);
        }
        Python::attach(|py| f(&libsumo(py)?)).map_err(SumoError::from)
    }

    /// Advances the simulation by one step.
    pub fn step(&mut self) -> Result<(), SumoError> {
        self.helper_call("step", ())
    }

    pub fn time_secs(&self) -> Result<f64, SumoError> {
        self.call(|m| m.getattr("simulation")?.call_method0("getTime")?.extract())
    }

    /// Adds a route made of `edges` under `route_id`.
    pub fn add_route(&mut self, route_id: &str, edges: &[String]) -> Result<(), SumoError> {
        self.call(|m| {
            m.getattr("route")?
                .call_method1("add", (route_id, edges.to_vec()))
                .map(drop)
        })
    }

    /// Adds a vehicle that departs now on `route_id` (SUMO inserts it when there is room).
    pub fn add_vehicle(
        &mut self,
        vehicle_id: &str,
        route_id: &str,
        type_id: &str,
    ) -> Result<(), SumoError> {
        self.call(|m| {
            m.getattr("vehicle")?
                .call_method1("add", (vehicle_id, route_id, type_id, "now"))
                .map(drop)
        })
    }

    /// The vehicles in the network, sorted by id (SUMO's order is insertion order).
    pub fn vehicle_ids(&self) -> Result<Vec<String>, SumoError> {
        let mut ids: Vec<String> =
            self.call(|m| m.getattr("vehicle")?.call_method0("getIDList")?.extract())?;
        ids.sort();
        Ok(ids)
    }

    /// Front-bumper centre of a vehicle in SUMO's network frame, metres.
    pub fn vehicle_position_m(&self, vehicle_id: &str) -> Result<(f64, f64), SumoError> {
        self.call(|m| {
            m.getattr("vehicle")?
                .call_method1("getPosition", (vehicle_id,))?
                .extract()
        })
    }

    pub fn vehicle_speed_mps(&self, vehicle_id: &str) -> Result<f64, SumoError> {
        self.call(|m| {
            m.getattr("vehicle")?
                .call_method1("getSpeed", (vehicle_id,))?
                .extract()
        })
    }

    /// Positions and speeds of every vehicle and person, light states and collisions.
    pub fn observe(&mut self) -> Result<RawFrame, SumoError> {
        if !self.open {
            return Err(SumoError::Closed);
        }
        let t: ObserveTuple = Python::attach(|py| -> PyResult<ObserveTuple> {
            helper(py)?.call_method0("observe")?.extract()
        })
        .map_err(SumoError::from)?;
        let (
            time_secs,
            ids,
            vals,
            new,
            pids,
            pvals,
            pnew,
            tl_ids,
            tl_states,
            collisions,
            teleported,
        ) = t;
        for (id, vclass, type_id, length_m, width_m) in new.into_iter().chain(pnew) {
            self.info.insert(
                id,
                AgentInfo {
                    vclass,
                    type_id,
                    length_m,
                    width_m,
                },
            );
        }
        let mut agents = Vec::with_capacity(ids.len() + pids.len());
        motions(ids, &vals, &mut agents);
        motions(pids, &pvals, &mut agents);
        Ok(RawFrame {
            time_secs,
            agents,
            tls: tl_ids.into_iter().zip(tl_states).collect(),
            collisions,
            teleported,
        })
    }

    /// SUMO's own view of the ego (`ego_id`) and of every agent within `radius_m` of its front,
    /// read-only: a probed episode plays exactly as an unprobed one.
    pub fn view(&self, ego_id: &str, radius_m: f64) -> Result<SumoView, SumoError> {
        if !self.open {
            return Err(SumoError::Closed);
        }
        let json: String = Python::attach(|py| -> PyResult<String> {
            helper(py)?
                .call_method1("view", (ego_id, radius_m))?
                .extract()
        })
        .map_err(SumoError::from)?;
        serde_json::from_str(&json)
            .map_err(|e| SumoError::Sumo(format!("the helper's view does not parse: {e}")))
    }

    /// The static facts of an agent seen by [`observe`](Self::observe).
    pub fn agent_info(&self, id: &str) -> Option<&AgentInfo> {
        self.info.get(id)
    }

    /// Adds the ego on its full route, with SUMO's own speed and lane-change control off.
    pub fn add_ego(
        &mut self,
        ego_id: &str,
        route_id: &str,
        edges: &[String],
        type_id: &str,
        depart_speed_mps: f64,
    ) -> Result<(), SumoError> {
        self.helper_call(
            "add_ego",
            (ego_id, route_id, edges.to_vec(), type_id, depart_speed_mps),
        )
    }

    /// Places the ego: `front_x_m, front_y_m` is the front-bumper centre, `angle_deg` SUMO's
    /// navigational angle.
    pub fn move_ego(
        &mut self,
        ego_id: &str,
        front_x_m: f64,
        front_y_m: f64,
        angle_deg: f64,
        speed_mps: f64,
    ) -> Result<(), SumoError> {
        self.helper_call(
            "move_ego",
            (ego_id, front_x_m, front_y_m, angle_deg, speed_mps),
        )
    }

    /// Adds a vehicle that stands still on `edge`'s lane `lane_index` with its front at `pos_m`
    /// (a broken-down car, a test obstacle) on route `route_id`.
    pub fn add_stopped_vehicle(
        &mut self,
        vehicle_id: &str,
        route_id: &str,
        edge: &str,
        lane_index: u32,
        pos_m: f64,
    ) -> Result<(), SumoError> {
        self.helper_call(
            "add_stopped",
            (vehicle_id, route_id, edge, lane_index, pos_m),
        )
    }

    /// Adds a vehicle on lane `lane_index` of its route's first edge with its front at `pos_m`,
    /// moving at `speed_mps` and never faster than `max_speed_mps`.
    pub fn add_vehicle_at(
        &mut self,
        vehicle_id: &str,
        route_id: &str,
        lane_index: u32,
        pos_m: f64,
        speed_mps: f64,
        max_speed_mps: f64,
    ) -> Result<(), SumoError> {
        self.helper_call(
            "add_at",
            (
                vehicle_id,
                route_id,
                lane_index,
                pos_m,
                speed_mps,
                max_speed_mps,
            ),
        )
    }

    /// Takes a vehicle out of the simulation.
    pub fn remove_vehicle(&mut self, vehicle_id: &str) -> Result<(), SumoError> {
        self.helper_call("remove_vehicle", (vehicle_id,))
    }

    /// Removes every background vehicle that has stood more than `after_secs` at the head of its
    /// lane with no red or yellow light ahead: (id, lane, waited s), sorted by id.
    pub fn clear_gridlock(
        &mut self,
        ego_id: &str,
        after_secs: f64,
    ) -> Result<Vec<(String, String, f64)>, SumoError> {
        if !self.open {
            return Err(SumoError::Closed);
        }
        Python::attach(|py| {
            helper(py)?
                .call_method1("clear_gridlock", (ego_id, after_secs))?
                .extract()
        })
        .map_err(SumoError::from)
    }

    /// Overrides a traffic light's state letters (by linkIndex) until its program resumes.
    pub fn set_light_state(&mut self, tl_id: &str, state: &str) -> Result<(), SumoError> {
        self.helper_call("set_light_state", (tl_id, state))
    }

    /// Caps a vehicle's speed (a slow leader, a crawling queue).
    pub fn set_max_speed(&mut self, vehicle_id: &str, speed_mps: f64) -> Result<(), SumoError> {
        self.helper_call("set_max_speed", (vehicle_id, speed_mps))
    }

    fn helper_call<A: for<'py> pyo3::call::PyCallArgs<'py>>(
        &mut self,
        name: &str,
        args: A,
    ) -> Result<(), SumoError> {
        if !self.open {
            return Err(SumoError::Closed);
        }
        Python::attach(|py| helper(py)?.call_method1(name, args).map(drop)).map_err(SumoError::from)
    }

    /// Tests only: this process raises SIGSEGV inside simulationStep at `step` (1-based), as a
    /// crash inside SUMO would.
    pub fn crash_at_step(&mut self, step: u64) -> Result<(), SumoError> {
        self.helper_call("crash_at", (step,))
    }

    /// Closes the simulation; the process may start another one afterwards.
    pub fn close(&mut self) -> Result<(), SumoError> {
        if !self.open {
            return Ok(());
        }
        self.open = false;
        let closed = Python::attach(|py| -> PyResult<()> {
            let h = helper(py)?;
            h.call_method0("close")?;
            h.call_method1("set_log", (None::<String>,))?;
            Ok(())
        });
        RUNNING.store(false, Ordering::SeqCst);
        closed.map_err(SumoError::from)
    }
}

impl Drop for Sumo {
    fn drop(&mut self) {
        // A failed close leaves nothing to recover; the next start reports any real problem.
        let _ = self.close();
    }
}
