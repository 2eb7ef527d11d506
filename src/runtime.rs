//! Where the native parts live at run time: the project venv, its site-packages, SUMO_HOME and
//! the SUMO command-line tools. Nothing here needs an exported variable: the venv is found from
//! `FLOWSIM_VENV`, else the repository that holds the running binary, else the checkout the
//! current directory is in, else the checkout the binary was built from.
use std::path::{Path, PathBuf};

/// The fix every "missing part" message names.
pub const SETUP_FIX: &str = "run tools/setup";

#[derive(Debug, thiserror::Error)]
pub enum RuntimeError {
    #[error("no Python venv at {0}: {SETUP_FIX}")]
    NoVenv(PathBuf),
    #[error("venv {venv} lacks {what} ({path}): {SETUP_FIX}")]
    Incomplete {
        venv: PathBuf,
        what: &'static str,
        path: PathBuf,
    },
}

/// Resolved locations of the venv and of SUMO inside it.
#[derive(Debug, Clone)]
pub struct Runtime {
    /// The venv as the user sees it (usually `<repo>/.venv`, a link into the pin-keyed cache).
    pub venv: PathBuf,
    pub site_packages: PathBuf,
    pub sumo_home: PathBuf,
}

impl Runtime {
    /// Locates the venv and checks that SUMO is in it.
    pub fn discover() -> Result<Self, RuntimeError> {
        let venv = venv_candidate();
        if !venv.join("bin").join("python").exists() {
            return Err(RuntimeError::NoVenv(venv));
        }
        let site_packages = venv.join("lib").join("python3.11").join("site-packages");
        let sumo_home = site_packages.join("sumo");
        let rt = Self {
            venv,
            site_packages,
            sumo_home,
        };
        for (what, path) in [
            ("site-packages", rt.site_packages.clone()),
            ("eclipse-sumo", rt.sumo_tool("netconvert")),
            ("libsumo", rt.site_packages.join("libsumo")),
        ] {
            if !path.exists() {
                return Err(RuntimeError::Incomplete {
                    venv: rt.venv.clone(),
                    what,
                    path,
                });
            }
        }
        Ok(rt)
    }

    /// A SUMO program shipped in the eclipse-sumo wheel: `netconvert`, `netgenerate`, `sumo`.
    pub fn sumo_tool(&self, name: &str) -> PathBuf {
        self.sumo_home.join("bin").join(name)
    }

    /// A console script installed in the venv, such as `rerun`.
    pub fn venv_bin(&self, name: &str) -> PathBuf {
        self.venv.join("bin").join(name)
    }

    /// A command for a SUMO tool with SUMO_HOME set, as the tools expect.
    pub fn sumo_command(&self, name: &str) -> std::process::Command {
        let mut cmd = std::process::Command::new(self.sumo_tool(name));
        cmd.env("SUMO_HOME", &self.sumo_home);
        // The wheel ships PROJ's database beside SUMO's data; without it projections warn.
        cmd.env("PROJ_DATA", self.sumo_home.join("data").join("proj"));
        cmd
    }
}

fn venv_candidate() -> PathBuf {
    if let Some(v) = std::env::var_os("FLOWSIM_VENV") {
        return PathBuf::from(v);
    }
    if let Some(root) = std::env::current_exe()
        .ok()
        .as_deref()
        .and_then(repo_root_above)
    {
        return root.join(".venv");
    }
    // A binary in a target directory shared between checkouts (tools/env.sh's cache) may have
    // been built from another checkout: the one the user runs it in comes first.
    if let Some(root) = std::env::current_dir()
        .ok()
        .as_deref()
        .and_then(repo_root_at_or_above)
    {
        return root.join(".venv");
    }
    repo_root().join(".venv")
}

/// This build: the crate's version and the commit checked out when it was compiled, as
/// `0.1.0+1a2b3c4d5e6f` (`+unknown` outside a git checkout; edits not yet committed do not
/// count). Evaluations, collections and training runs record it, and an evaluation or a
/// collection resumed by another build is refused: a commit that touches the native path or the
/// expert changes their bits, and one folder must not mix two builds' episodes.
pub const BUILD: &str = concat!(env!("CARGO_PKG_VERSION"), "+", env!("FLOWSIM_BUILD_COMMIT"));

/// The checkout this binary was built from.
pub fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The nearest folder above `path` that holds flowsim's Cargo.toml and a `tools/setup`.
fn repo_root_above(path: &Path) -> Option<PathBuf> {
    path.parent().and_then(repo_root_at_or_above)
}

/// `path` itself or the nearest folder above it that is a flowsim checkout.
fn repo_root_at_or_above(path: &Path) -> Option<PathBuf> {
    path.ancestors()
        .find(|dir| dir.join("Cargo.toml").is_file() && dir.join("tools").join("setup").is_file())
        .map(Path::to_path_buf)
}

/// Peak resident set size (VmHWM) of this process, MiB.
pub fn peak_rss_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<f64>().ok())
        })
        .map_or(0.0, |kb| kb / 1024.0)
}

/// This host's memory (MemTotal), bytes; `None` where /proc/meminfo does not say.
pub fn mem_total_bytes() -> Option<u64> {
    std::fs::read_to_string("/proc/meminfo").ok().and_then(|s| {
        s.lines()
            .find(|l| l.starts_with("MemTotal:"))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|kb| kb.parse::<u64>().ok())
            .map(|kb| kb * 1024)
    })
}

/// Refuses `flag value`, which would make this process hold `bytes`, when that is past this
/// host's memory: before the allocation, by value, rather than an abort inside it.
pub fn check_fits(flag: &str, value: u64, bytes: u64, what: &str) -> Result<(), String> {
    match mem_total_bytes() {
        Some(total) if bytes > total => Err(format!(
            "{flag} {value}: {what} alone would take {:.1} GiB, past this host's {:.1} GiB of memory",
            bytes as f64 / (1u64 << 30) as f64,
            total as f64 / (1u64 << 30) as f64
        )),
        _ => Ok(()),
    }
}

/// The most worker processes a command starts: far past any host's cores, and short of what
/// would exhaust its process table.
pub const MAX_JOBS: usize = 1024;

/// Refuses `--jobs` past [`MAX_JOBS`] or of 0.
pub fn check_jobs(jobs: usize) -> Result<(), String> {
    match jobs {
        0 => Err("--jobs 0: give 1 or more".to_owned()),
        j if j > MAX_JOBS => Err(format!(
            "--jobs {j}: past the bound of {MAX_JOBS} worker processes"
        )),
        _ => Ok(()),
    }
}

/// The CPU's model name and its bf16 flags, from /proc/cpuinfo (absent elsewhere: no flags).
pub fn cpu_bf16_units() -> (String, bool, bool) {
    let info = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let field = |name: &str| {
        info.lines()
            .find(|l| l.starts_with(name))
            .and_then(|l| l.split_once(':'))
            .map(|(_, v)| v.trim().to_owned())
            .unwrap_or_default()
    };
    let flags = field("flags");
    let has = |f: &str| flags.split_whitespace().any(|x| x == f);
    (field("model name"), has("amx_bf16"), has("avx512_bf16"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_checkout_is_found_from_inside_it_and_nothing_outside_one() {
        let tmp = tempfile::tempdir().expect("tempdir");
        let repo = tmp.path().join("clone");
        std::fs::create_dir_all(repo.join("tools")).expect("mkdir");
        std::fs::create_dir_all(repo.join("src/model")).expect("mkdir");
        std::fs::write(repo.join("Cargo.toml"), "").expect("write");
        std::fs::write(repo.join("tools/setup"), "").expect("write");
        assert_eq!(repo_root_at_or_above(&repo), Some(repo.clone()));
        assert_eq!(
            repo_root_at_or_above(&repo.join("src/model")),
            Some(repo.clone())
        );
        assert_eq!(
            repo_root_above(&repo.join("tools/setup")),
            Some(repo.clone())
        );
        assert_eq!(repo_root_at_or_above(tmp.path()), None);
    }
}
