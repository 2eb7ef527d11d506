//! `flowsim doctor`: which native parts this binary found, and their versions.
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::runtime::{Runtime, RuntimeError, SETUP_FIX};
use crate::traffic::libsumo_version;

#[derive(Debug, Serialize)]
pub struct Report {
    pub flowsim_version: String,
    pub venv: PathBuf,
    pub sumo: SumoReport,
    pub torch: TorchReport,
    pub rerun: RerunReport,
}

#[derive(Debug, Serialize)]
pub struct SumoReport {
    /// As libsumo reports it.
    pub libsumo_version: String,
    pub sumo_home: PathBuf,
    pub netconvert_path: PathBuf,
    pub netconvert_version: String,
}

#[derive(Debug, Serialize)]
pub struct TorchReport {
    /// The version of the libtorch this process loaded (read beside the loaded library).
    pub version: String,
    pub library_path: PathBuf,
    pub cuda_available: bool,
    pub cuda_device_count: i64,
    pub cuda_device_name: Option<String>,
    pub threads: i32,
}

#[derive(Debug, Serialize)]
pub struct RerunReport {
    /// The rerun crate compiled into this binary.
    pub sdk_version: String,
    /// The venv's viewer and `rerun rrd` tools.
    pub cli_version: String,
}

/// A missing or broken part, with the fix.
#[derive(Debug, thiserror::Error)]
pub enum DoctorError {
    #[error(transparent)]
    Runtime(#[from] RuntimeError),
    #[error("{part} is not usable ({cause}): {SETUP_FIX}")]
    Broken { part: &'static str, cause: String },
}

fn broken(part: &'static str, cause: impl ToString) -> DoctorError {
    DoctorError::Broken {
        part,
        cause: cause.to_string(),
    }
}

pub fn run() -> Result<Report, DoctorError> {
    let rt = Runtime::discover()?;
    let sumo = sumo_report(&rt)?;
    let torch = torch_report()?;
    let rerun = RerunReport {
        sdk_version: rerun::build_info().version.to_string(),
        cli_version: first_line_of(&rt.venv_bin("rerun"), &["--version"])
            .map_err(|e| broken("rerun", e))?
            .split_whitespace()
            .nth(1)
            .unwrap_or_default()
            .to_owned(),
    };
    Ok(Report {
        flowsim_version: crate::runtime::BUILD.to_owned(),
        venv: rt.venv.clone(),
        sumo,
        torch,
        rerun,
    })
}

fn sumo_report(rt: &Runtime) -> Result<SumoReport, DoctorError> {
    let netconvert_path = rt.sumo_tool("netconvert");
    let netconvert_version = first_line_of(&netconvert_path, &["--version"])
        .map_err(|e| broken("netconvert", e))?
        .rsplit(' ')
        .next()
        .unwrap_or_default()
        .to_owned();
    let libsumo_version = libsumo_version(rt).map_err(|e| broken("libsumo", e))?;
    Ok(SumoReport {
        libsumo_version,
        sumo_home: rt.sumo_home.clone(),
        netconvert_path,
        netconvert_version,
    })
}

fn torch_report() -> Result<TorchReport, DoctorError> {
    // Touch libtorch so that the library is certainly mapped before we look for it.
    let threads = tch::get_num_threads();
    let library_path = loaded_library("libtorch_cpu.so")
        .ok_or_else(|| broken("libtorch", "libtorch_cpu.so is not loaded"))?;
    let version_py = library_path
        .parent()
        .and_then(Path::parent)
        .map(|torch_dir| torch_dir.join("version.py"))
        .ok_or_else(|| broken("libtorch", "unexpected library location"))?;
    let text = std::fs::read_to_string(&version_py)
        .map_err(|e| broken("libtorch", format!("{}: {e}", version_py.display())))?;
    let version = text
        .lines()
        .find_map(|l| l.strip_prefix("__version__ = "))
        .map(|v| v.trim_matches(|c| c == '\'' || c == '"').to_owned())
        .ok_or_else(|| {
            broken(
                "libtorch",
                format!("no __version__ in {}", version_py.display()),
            )
        })?;
    let cuda_available = tch::Cuda::is_available();
    let cuda_device_count = tch::Cuda::device_count();
    let cuda_device_name = cuda_available.then(cuda_device_name).flatten();
    Ok(TorchReport {
        version,
        library_path,
        cuda_available,
        cuda_device_count,
        cuda_device_name,
        threads,
    })
}

/// libtorch's C API has no device-name call; nvidia-smi, shipped with the driver, does.
fn cuda_device_name() -> Option<String> {
    first_line_of(
        Path::new("nvidia-smi"),
        &["--query-gpu=name", "--format=csv,noheader", "--id=0"],
    )
    .ok()
}

/// The path of a shared library mapped into this process.
fn loaded_library(file_name: &str) -> Option<PathBuf> {
    let maps = std::fs::read_to_string("/proc/self/maps").ok()?;
    maps.lines()
        .filter_map(|l| l.split_whitespace().nth(5))
        .find(|p| Path::new(p).file_name().is_some_and(|f| f == file_name))
        .map(PathBuf::from)
}

fn first_line_of(program: &Path, args: &[&str]) -> Result<String, String> {
    let out = std::process::Command::new(program)
        .args(args)
        .output()
        .map_err(|e| format!("{}: {e}", program.display()))?;
    if !out.status.success() {
        return Err(format!("{} exited with {}", program.display(), out.status));
    }
    Ok(String::from_utf8_lossy(&out.stdout)
        .lines()
        .next()
        .unwrap_or_default()
        .trim()
        .to_owned())
}

impl Report {
    pub fn to_text(&self) -> String {
        let t = &self.torch;
        let cuda = match (&t.cuda_available, &t.cuda_device_name) {
            (true, Some(name)) => format!("yes ({} device(s), {name})", t.cuda_device_count),
            (true, None) => format!("yes ({} device(s))", t.cuda_device_count),
            (false, _) => "no".to_owned(),
        };
        format!(
            "flowsim     {}\nvenv        {}\nSUMO        {} (libsumo), SUMO_HOME {}\nnetconvert  {} at {}\nlibtorch    {} at {}\nCUDA        {}\nthreads     {}\nrerun       SDK {}, viewer {}\n",
            self.flowsim_version,
            self.venv.display(),
            self.sumo.libsumo_version,
            self.sumo.sumo_home.display(),
            self.sumo.netconvert_version,
            self.sumo.netconvert_path.display(),
            t.version,
            t.library_path.display(),
            cuda,
            t.threads,
            self.rerun.sdk_version,
            self.rerun.cli_version,
        )
    }
}
