//! When SUMO crashes inside libsumo, it takes the process with it. What survives is on disk:
//! every episode's SUMO inputs, its messages and a script of every call flowsim made into
//! libsumo (`commands.py`, written before each call runs) lie in a scratch folder. The process
//! that started the crashed one (eval's coordinator, `run`'s parent) turns that folder into a
//! crash bundle, which reproduces the crash without flowsim, and reads from the script's last
//! lines where it happened.
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};

/// Where this process's episodes keep their SUMO inputs and command log; `None`: a temporary
/// folder per episode, gone with it.
static SCRATCH: Mutex<Option<PathBuf>> = Mutex::new(None);

/// Makes every episode of this process keep its SUMO inputs, messages and command log in `dir`
/// (emptied at each episode's start), where a crash leaves them for [`bundle`].
pub fn set_scratch_dir(dir: &Path) {
    *SCRATCH
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner) = Some(dir.to_owned());
}

/// Worker `w`'s scratch folder in a sweep's output folder `out` (eval's, collect's): its current
/// episode's SUMO inputs and command log.
pub fn worker_scratch_dir(out: &Path, w: usize) -> PathBuf {
    out.join(".scratch").join(format!("worker-{w}"))
}

/// Removes the workers' scratch of `out` once its pool is gone: it only serves a crash bundle
/// while an episode is in flight, and a finished folder keeps its results alone.
pub fn remove_worker_scratch(out: &Path) -> std::io::Result<()> {
    match std::fs::remove_dir_all(out.join(".scratch")) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    }
}

pub(crate) fn scratch_dir() -> Option<PathBuf> {
    SCRATCH
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
        .clone()
}

/// Tests only: `SCENARIO:SEED:STEP` makes the episode of that scenario and SUMO seed raise
/// SIGSEGV inside simulationStep at STEP, so that crash handling is tested without a SUMO bug.
pub const TEST_CRASH_ENV: &str = "FLOWSIM_TEST_SIGSEGV";

pub(crate) fn test_crash_step(scenario: &str, seed: u64) -> Option<u64> {
    let v = std::env::var(TEST_CRASH_ENV).ok()?;
    let mut parts = v.split(':');
    let (s, sd, st) = (parts.next()?, parts.next()?, parts.next()?);
    (s == scenario && sd.parse::<u64>().ok()? == seed).then_some(())?;
    st.parse().ok()
}

pub(crate) const COMMANDS: &str = "commands.py";
pub(crate) const MESSAGES: &str = "sumo-messages.log";
pub(crate) const EPISODE: &str = "episode.json";

/// What the scratch folder says of its episode (written when SUMO starts).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(crate) struct ScratchEpisode {
    pub scenario: String,
    pub seed: u64,
    pub net_file: PathBuf,
}

/// Where a crash happened, read from the command log.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Crash {
    /// The signal's name (SIGSEGV).
    pub signal: String,
    /// Steps SUMO had started, and the simulated time of the last one's start.
    pub step: u64,
    pub time_secs: f64,
    /// The libsumo call that never returned (`simulationStep`, `moveToXY`, ...), or `None` when
    /// the process died outside SUMO.
    pub call: Option<String>,
    /// SUMO's last messages before it.
    pub last_messages: Vec<String>,
    /// The crash bundle: the net, the demand, the messages and `replay.py`.
    pub bundle: PathBuf,
}

impl Crash {
    /// One line: "SUMO crashed (SIGSEGV) at step 412, sim time 20.55 s, in simulationStep".
    pub fn describe(&self) -> String {
        let whom = if self.call.is_some() {
            "SUMO"
        } else {
            "flowsim"
        };
        let place = match &self.call {
            Some(c) => format!("in {c}"),
            None => "outside SUMO".to_owned(),
        };
        format!(
            "{whom} crashed ({}) at step {}, sim time {:.2} s, {place}; bundle {} (python3 {})",
            self.signal,
            self.step,
            self.time_secs,
            self.bundle.display(),
            self.bundle.join("replay.py").display()
        )
    }
}

/// The name of a signal number.
pub fn signal_name(signal: i32) -> String {
    match signal {
        4 => "SIGILL".to_owned(),
        6 => "SIGABRT".to_owned(),
        7 => "SIGBUS".to_owned(),
        8 => "SIGFPE".to_owned(),
        9 => "SIGKILL".to_owned(),
        11 => "SIGSEGV".to_owned(),
        15 => "SIGTERM".to_owned(),
        n => format!("signal {n}"),
    }
}

/// The libsumo function of a recorded line (`ls.vehicle.moveToXY(...)` -> `moveToXY`).
fn call_name(line: &str) -> String {
    let head = line.split('(').next().unwrap_or(line);
    head.rsplit('.').next().unwrap_or(head).trim().to_owned()
}

/// Reads the command log: (steps started, time of the last, the call that never returned).
fn last_call(commands: &str) -> (u64, f64, Option<String>) {
    let (mut step, mut time) = (0, 0.0);
    let mut open: Option<String> = None;
    for line in commands.lines() {
        let line = line.trim();
        if line == "# returned" {
            open = None;
        } else if line.starts_with("ls.") {
            if let Some(rest) = line.split("# step ").nth(1) {
                let mut parts = rest.split(", t ");
                step = parts
                    .next()
                    .and_then(|s| s.trim().parse().ok())
                    .unwrap_or(step);
                time = parts
                    .next()
                    .and_then(|t| t.trim_end_matches(" s").trim().parse().ok())
                    .unwrap_or(time);
            }
            open = Some(call_name(line));
        }
    }
    (step, time, open)
}

/// Turns `scratch` (the crashed episode's folder) into a bundle in `dest`: the net and demand
/// copied beside `replay.py` (the command log) and SUMO's messages; returns where it happened.
pub fn bundle(scratch: &Path, dest: &Path, signal: i32) -> std::io::Result<Crash> {
    let err = |what: &str, p: &Path, e: std::io::Error| {
        std::io::Error::new(e.kind(), format!("{what} {}: {e}", p.display()))
    };
    let episode: ScratchEpisode = {
        let p = scratch.join(EPISODE);
        let text = std::fs::read_to_string(&p).map_err(|e| err("reading", &p, e))?;
        serde_json::from_str(&text).map_err(|e| {
            std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                format!("{}: {e}", p.display()),
            )
        })?
    };
    if dest.exists() {
        std::fs::remove_dir_all(dest).map_err(|e| err("removing", dest, e))?;
    }
    let tmp = dest.with_extension("tmp");
    if tmp.exists() {
        std::fs::remove_dir_all(&tmp).map_err(|e| err("removing", &tmp, e))?;
    }
    std::fs::create_dir_all(&tmp).map_err(|e| err("creating", &tmp, e))?;
    let mut names: Vec<PathBuf> = std::fs::read_dir(scratch)
        .map_err(|e| err("listing", scratch, e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .collect();
    names.sort();
    for p in names {
        let name = p.file_name().expect("a file has a name");
        let to = if name == COMMANDS {
            tmp.join("replay.py")
        } else {
            tmp.join(name)
        };
        std::fs::copy(&p, &to).map_err(|e| err("copying", &p, e))?;
    }
    let net_name = episode.net_file.file_name().expect("a net file has a name");
    std::fs::copy(&episode.net_file, tmp.join(net_name))
        .map_err(|e| err("copying", &episode.net_file, e))?;
    std::fs::rename(&tmp, dest).map_err(|e| err("renaming", &tmp, e))?;
    let commands = std::fs::read_to_string(dest.join("replay.py")).unwrap_or_default();
    let (step, time_secs, call) = last_call(&commands);
    let messages = std::fs::read_to_string(dest.join(MESSAGES)).unwrap_or_default();
    let lines: Vec<String> = messages
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(str::to_owned)
        .collect();
    let last_messages = lines[lines.len().saturating_sub(5)..].to_vec();
    Ok(Crash {
        signal: signal_name(signal),
        step,
        time_secs,
        call,
        last_messages,
        bundle: dest.to_owned(),
    })
}

/// The crash bundle of the episode in `scratch` made at `dest`, and the one-line cause a record
/// of it keeps: where SUMO crashed and its last message, or why no bundle could be made.
pub fn bundle_cause(scratch: &Path, dest: &Path, signal: i32) -> String {
    match bundle(scratch, dest, signal) {
        Ok(c) => {
            let mut text = c.describe();
            if let Some(last) = c.last_messages.last() {
                text.push_str(&format!("; SUMO's last message: {last}"));
            }
            text
        }
        Err(e) => format!(
            "the episode's process died ({}) and left no crash bundle: {e}",
            signal_name(signal)
        ),
    }
}

/// Plays this binary's command again in a child process with `env_var` naming a fresh scratch
/// folder (the child's episodes keep their SUMO inputs and command log there), so that a crash
/// inside SUMO, which takes its process with it, is reported by the parent: `Err` holds where it
/// happened and the bundle at `dest` that replays it. `Ok` holds the child's exit status.
pub fn run_guarded(env_var: &str, dest: &Path) -> Result<std::process::ExitStatus, String> {
    use std::os::unix::process::ExitStatusExt;
    let scratch = std::env::temp_dir().join(format!("flowsim-run-{}", std::process::id()));
    let exe = std::env::current_exe().map_err(|e| format!("locating this binary: {e}"))?;
    let mut child = std::process::Command::new(exe);
    crate::pool::die_with_parent(&mut child);
    let status = child
        .args(std::env::args_os().skip(1))
        .env(env_var, &scratch)
        .status()
        .map_err(|e| format!("starting the episode's process: {e}"));
    let crashed = status
        .as_ref()
        .ok()
        .and_then(|s| s.signal())
        .map(|sig| bundle_cause(&scratch, dest, sig));
    let _ = std::fs::remove_dir_all(&scratch);
    match crashed {
        Some(cause) => Err(cause),
        None => status,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_log_says_which_call_never_returned() {
        let log = "import libsumo as ls\nls.start(['sumo'])\n# returned\n\
                   ls.vehicle.moveToXY('ego', '', -1, 1.0, 2.0, 90.0, 3); ls.vehicle.setSpeed('ego', 3.0)\n# returned\n\
                   ls.simulationStep()  # step 7, t 0.30 s\n";
        assert_eq!(last_call(log), (7, 0.30, Some("simulationStep".to_owned())));
        let done = format!("{log}# returned\n");
        assert_eq!(last_call(&done), (7, 0.30, None));
        let in_move = format!("{done}ls.vehicle.moveToXY('ego', '', -1, 1.0, 2.0, 90.0, 3)\n");
        assert_eq!(last_call(&in_move), (7, 0.30, Some("moveToXY".to_owned())));
        assert_eq!(signal_name(11), "SIGSEGV");
    }
}
